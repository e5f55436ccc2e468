"""One run of a sweep: the seeded disturbance table, one `cosim run`, its figures.

A run never raises: whatever fails (a tool missing, cosim refusing a start value, an unreadable
result) comes back as status "failed" with the message, so one bad run cannot lose the others.
Everything a run writes is in its own temporary directory, removed afterwards (the CSV is moved to
`keep` when given), so runs on the same machine do not meet.
"""

import dataclasses
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import tempfile
import time

from . import figures

REPO = pathlib.Path(__file__).resolve().parent.parent


@dataclasses.dataclass(frozen=True)
class Tools:
    """The binaries a run calls: paths valid on every worker (a shared file system on a cluster)."""

    cosim: str
    disturbances: str

    @staticmethod
    def find(cosim=None, disturbances=None):
        """The given paths, else ACTS_COSIM / ACTS_DISTURBANCES, else the repository's
        target/release/ (`cargo build --release -p co-sim-master -p acts-interface`)."""
        release = REPO / "target" / "release"
        return Tools(
            cosim=str(cosim or os.environ.get("ACTS_COSIM") or release / "cosim"),
            disturbances=str(disturbances or os.environ.get("ACTS_DISTURBANCES") or release / "disturbances"),
        )


class RunFailed(Exception):
    pass


def _call(argv, what):
    try:
        done = subprocess.run(argv, capture_output=True, text=True)
    except OSError as e:
        raise RunFailed(f"{what}: cannot start {argv[0]}: {e}") from e
    if done.returncode != 0:
        lines = [line for line in done.stderr.splitlines() if line.strip()]
        said = [line for line in lines if line.startswith("error")] or lines[-10:]
        raise RunFailed(f"{what} exited {done.returncode}: " + " | ".join(s.strip() for s in said))
    return done.stdout


def schedule(tools, spec, run, out):
    """Writes the run's disturbance table to `out`; returns its timing (m, stop_time, sequences)."""
    argv = [tools.disturbances, "--seed", str(run.seed), "--out", str(out)]
    if spec.only:
        argv += ["--only", ",".join(spec.only)]
    return json.loads(_call(argv, "disturbances"))


def cosim_argv(tools, spec, run, stop_time, inputs, csv, summary, m):
    argv = [tools.cosim, "run", spec.system, "--algorithm", spec.algorithm, "--stop-time", repr(float(stop_time))]
    if spec.step is not None:
        argv += ["--step", repr(float(spec.step))]
    for name, value in run.values:
        argv += ["--set", f"{name}={value}"]
    if inputs is not None:
        argv += ["--input", str(inputs)]
    argv += ["--output", str(csv), "--summary", str(summary), "-q"]
    return argv + ["--output-variables", ",".join(figures.variables(m))]


def _execute(tools, spec, run, work, keep):
    timing = schedule(tools, spec, run, work / "disturbances.csv")
    sequences = [tuple(s) for s in timing["sequences"]] if spec.only else []
    stop_time = spec.stop_time if spec.stop_time is not None else timing["stop_time"]
    inputs = work / "disturbances.csv" if spec.only else None
    csv, summary = work / "run.csv", work / "summary.json"
    _call(cosim_argv(tools, spec, run, stop_time, inputs, csv, summary, timing["m"]), "cosim run")
    try:
        values = figures.summary(csv, timing["m"], sequences, stop_time)
        rtf = json.loads(summary.read_text()).get("real_time_factor")
    except (OSError, ValueError, KeyError, IndexError) as e:
        raise RunFailed(f"reading the result: {e}") from e
    digest = hashlib.sha256(csv.read_bytes()).hexdigest()
    if keep is not None:
        pathlib.Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.move(str(csv), str(pathlib.Path(keep) / f"run-{run.index:04d}.csv"))
    return {"figures": values, "csv_sha256": digest, "real_time_factor": rtf, "stop_time": stop_time}


def failed(run, message, wall_s):
    """The record of a run that did not end well."""
    return {
        "index": run.index, "seed": run.seed, "values": run.start_values(), "status": "failed",
        "message": message, "figures": {}, "csv_sha256": "", "real_time_factor": None, "wall_s": wall_s,
    }


def execute(tools, spec, run, keep=None):
    """The run's record: index, seed, values, status ("ok" or "failed"), message, figures
    ({window: {figure: value}}), the SHA-256 of its result CSV, its wall time (s) and real-time factor."""
    started = time.monotonic()
    work = pathlib.Path(tempfile.mkdtemp(prefix=f"sweep-run-{run.index:04d}-"))
    try:
        record = {"index": run.index, "seed": run.seed, "values": run.start_values(), "status": "ok", "message": ""}
        record.update(_execute(tools, spec, run, work, keep))
    except RunFailed as e:
        record = failed(run, str(e), 0.0)
    except (OSError, ValueError, KeyError) as e:  # the disturbances binary's answer, keeping the CSV
        record = failed(run, f"{type(e).__name__}: {e}", 0.0)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    record["wall_s"] = time.monotonic() - started
    return record
