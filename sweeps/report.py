"""The sweep's table: one row per run (runs.csv), the same with the distribution's statistics and
the failures (summary.json), and the distribution figure (distribution.svg)."""

import csv
import json

import numpy as np

from . import histogram
from .figures import FIGURES

QUANTILES = (("min", 0.0), ("p05", 0.05), ("median", 0.5), ("p95", 0.95), ("max", 1.0))


def windows(records):
    """The figures' windows in the order the runs give them ("disturbed" first)."""
    for r in records:
        if r["status"] == "ok":
            return list(r["figures"])
    return []


def statistics(records):
    """{window: {figure: {min, p05, median, p95, max, mean}}} over the runs that ended well."""
    ok = [r for r in records if r["status"] == "ok"]
    out = {}
    for w in windows(records):
        out[w] = {}
        for f in FIGURES:
            x = np.array([r["figures"][w][f] for r in ok])
            stats = {name: float(np.quantile(x, q)) for name, q in QUANTILES}
            stats["mean"] = float(np.mean(x))
            out[w][f] = stats
    return out


def write_table(path, spec, records):
    ws = windows(records)
    varied = spec.varied()
    columns = ["index", "seed", *varied, "status", "message"]
    columns += [f"{w}.{f}" for w in ws for f in FIGURES]
    columns += ["csv_sha256", "real_time_factor", "wall_s"]
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(columns)
        for r in records:
            row = [r["index"], r["seed"], *(r["values"].get(v, "") for v in varied), r["status"], r["message"]]
            row += [repr(r["figures"][w][fig]) if r["figures"] else "" for w in ws for fig in FIGURES]
            row += [r["csv_sha256"], r["real_time_factor"] or "", f"{r['wall_s']:.3f}"]
            out.writerow(row)


def write(out_dir, spec, spec_path, records, engine):
    """Writes runs.csv, summary.json and distribution.svg into out_dir; returns the summary."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_table(out_dir / "runs.csv", spec, records)
    failed = [{k: r[k] for k in ("index", "seed", "values", "message")} for r in records if r["status"] != "ok"]
    summary = {
        "spec": str(spec_path),
        "system": spec.system,
        "sequences": list(spec.only or []),
        "runs": len(records),
        "ok": len(records) - len(failed),
        "failed": failed,
        "engine": engine,
        "statistics": statistics(records),
        "records": records,
    }
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1))
    ok = [r for r in records if r["status"] == "ok"]
    if ok:
        title = f"{len(ok)} runs of {spec_path.name}" + (f" ({'+'.join(spec.only)})" if spec.only else "")
        (out_dir / "distribution.svg").write_text(histogram.svg(ok, "disturbed", title))
    return summary
