"""`python -m sweeps run SPEC.json`: the command line of the sweeps (see __init__.py)."""

import argparse
import pathlib
import sys
import time

from . import engine, report, spec as specs
from .run import REPO, Tools


def _progress(record, done, total):
    what = "ok" if record["status"] == "ok" else f"FAILED: {record['message']}"
    print(f"  run {record['index']} (seed {record['seed']}) {done}/{total}: {what} [{record['wall_s']:.1f} s]", flush=True)


def _print_statistics(summary):
    """The distribution of each figure over the runs' whole disturbed window."""
    stats = summary["statistics"].get("disturbed")
    if not stats:
        return
    print(f"  over the {summary['ok']} runs (from the first sequence's start to the end): min / median / p95 / max")
    for figure, s in stats.items():
        print(f"  {figure:<16} {s['min']:>9.4g} {s['median']:>9.4g} {s['p95']:>9.4g} {s['max']:>9.4g}")


def _arguments(argv):
    parser = argparse.ArgumentParser(prog="python -m sweeps", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="run every run of a sweep spec and write its table and figure")
    run.add_argument("spec", type=pathlib.Path, help="the sweep spec (JSON; format in sweeps/spec.py)")
    run.add_argument("--out", type=pathlib.Path, help="output folder (default: results/<spec name>/)")
    run.add_argument("--scheduler", help="a running Dask scheduler (tcp://host:port); default: a LocalCluster")
    run.add_argument("--workers", type=int, help="LocalCluster worker processes (default: the cores)")
    run.add_argument("--sequential", action="store_true", help="no Dask: every run in this process, in order")
    run.add_argument("--cosim", help="the cosim binary (default: $ACTS_COSIM, else target/release/cosim)")
    run.add_argument("--disturbances", help="the disturbances binary (default: $ACTS_DISTURBANCES, else target/release/disturbances)")
    run.add_argument("--quiet", action="store_true", help="no line per run")
    return parser.parse_args(argv)


def main(argv=None):
    args = _arguments(argv)
    try:
        spec = specs.load(args.spec)
    except specs.SpecError as e:
        print(f"sweeps: {e}", file=sys.stderr)
        return 2
    tools = Tools.find(args.cosim, args.disturbances)
    out = args.out or REPO / "results" / args.spec.stem
    runs = spec.runs()
    keep = out / "runs" if spec.keep_csv else None
    progress = None if args.quiet else _progress
    where = "sequentially" if args.sequential else (args.scheduler or "on a LocalCluster")
    print(f"sweeps: {len(runs)} runs of {spec.system} {where}", flush=True)
    started = time.monotonic()
    if args.sequential:
        records = engine.sequential(tools, spec, runs, keep, progress)
        described = {"scheduler": None, "workers": 1, "local": True}
    else:
        records, described = engine.distributed(tools, spec, runs, args.scheduler, args.workers, keep, progress)
    described["total_wall_s"] = time.monotonic() - started
    summary = report.write(out, spec, args.spec, records, described)
    print(f"sweeps: {summary['ok']} of {summary['runs']} runs ok in {described['total_wall_s']:.1f} s; wrote {out}/runs.csv, summary.json, distribution.svg")
    _print_statistics(summary)
    for f in summary["failed"]:
        print(f"  run {f['index']} (seed {f['seed']}, {f['values']}) failed: {f['message']}")
    return 1 if summary["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
