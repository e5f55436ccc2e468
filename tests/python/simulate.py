"""Simulate FMUs with the two outside importers, fmpy and libcosim (libcosimpy).

Used by the pytest suite (test_validate.py) and by ``cargo xtask demo``, which runs it as a script:

    python tests/python/simulate.py --stop 10 --out results dist/*.fmu

writes ``results/<modelName>_fmpy.csv`` and ``results/<modelName>_libcosim.csv`` (time first, then every
output; FMI Cross-Check style: comma separated, quoted header) and prints one summary line per run.
Inputs stay at their start values unless ``--constant-inputs`` holds every Real input at half its
declared max (else 0.5). The last line per FMU compares the two tools' trajectories.
"""

import argparse
import csv
import math
import os
import sys

import fmpy
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

NANOSECONDS = 1_000_000_000

# libcosim logs every FMI call at debug level by default; keep warnings and errors only.
log_output_level(CosimLogLevel.WARNING)


def outputs(md):
    """The Real, Integer and Boolean outputs of a model description, in description order."""
    return [v for v in md.modelVariables
            if v.causality == "output" and v.type in ("Real", "Integer", "Boolean")]


def step_size(md):
    """The fixed communication step of the FMU's DefaultExperiment, s."""
    de = md.defaultExperiment
    if de is None or de.stepSize is None:
        raise ValueError(f"{md.modelName}: no DefaultExperiment stepSize")
    return float(de.stepSize)


def constant_inputs(md):
    """A constant for every Real input: half its declared max (clipped to its min), else 0.5."""
    values = {}
    for v in md.modelVariables:
        if v.causality == "input" and v.type == "Real":
            x = 0.5 * float(v.max) if v.max is not None else 0.5
            values[v] = max(x, float(v.min)) if v.min is not None else x
    return values


def run_fmpy(fmu, stop_time, inputs=None):
    """Simulate with fmpy's fixed-step Co-Simulation master, `inputs` ({variable: value}) held
    constant; returns (names, rows)."""
    md = fmpy.read_model_description(fmu)
    h = step_size(md)
    names = [v.name for v in outputs(md)]
    start = {v.name: x for v, x in (inputs or {}).items()}
    result = fmpy.simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop_time, step_size=h,
                               output_interval=h, output=names, start_values=start)
    rows = [[float(r["time"])] + [float(r[n]) for n in names] for r in result]
    return names, rows


def run_libcosim(fmu, stop_time, inputs=None, instance_name="model"):
    """Simulate with libcosim's fixed-step master, one step at a time, `inputs` ({variable: value})
    held constant; returns (names, rows)."""
    md = fmpy.read_model_description(fmu)
    h_ns = round(step_size(md) * NANOSECONDS)
    execution = CosimExecution.from_step_size(step_size=h_ns)
    slave = CosimLocalSlave(fmu_path=os.path.abspath(fmu), instance_name=instance_name)
    index = execution.add_local_slave(slave)
    if index < 0:
        raise RuntimeError(f"libcosim refused {fmu}")
    for v, x in (inputs or {}).items():
        if not execution.real_initial_value(index, v.valueReference, x):
            raise RuntimeError(f"libcosim could not set {v.name} = {x}")
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    outs = outputs(md)
    rows = []
    steps = round(stop_time * NANOSECONDS / h_ns)
    for _ in range(steps):
        if not execution.step():
            raise RuntimeError(f"libcosim failed to step {fmu} at t = {execution.status().current_time} ns")
        t = execution.status().current_time / NANOSECONDS
        rows.append([t] + read_values(observer, index, outs))
    return [v.name for v in outs], rows


def read_values(observer, index, variables):
    """The last values of `variables` as floats, read through libcosim's last-value observer
    (one call per type, so that wide FMUs stay fast)."""
    readers = {"Real": observer.last_real_values, "Integer": observer.last_integer_values,
               "Boolean": observer.last_boolean_values}
    values = {}
    for kind, read in readers.items():
        mine = [v for v in variables if v.type == kind]
        if mine:
            got = read(index, [v.valueReference for v in mine])
            values.update({id(v): float(x) for v, x in zip(mine, got)})
    return [values[id(v)] for v in variables]


def write_csv(path, names, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f, quoting=csv.QUOTE_NONNUMERIC)
        writer.writerow(["time"] + names)
        writer.writerows(rows)


def summary(model, tool, names, rows, path):
    last = rows[-1] if rows else [math.nan]
    finals = ", ".join(f"{n}={x:.6g}" for n, x in zip(names[:4], last[1:5]))
    more = f", ... ({len(names)} outputs)" if len(names) > 4 else ""
    return f"{model} [{tool}]: t_end={last[0]:g} s, {len(rows)} rows, {finals}{more} -> {path}"


def max_difference(rows_fmpy, rows_libcosim):
    """max |fmpy - libcosim| over all outputs and common steps (fmpy also records t = 0)."""
    return max((abs(a - b) for ra, rb in zip(rows_fmpy[1:], rows_libcosim) for a, b in zip(ra[1:], rb[1:])),
               default=0.0)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop", type=float, default=10.0, help="stop time, s")
    parser.add_argument("--out", default="results", help="directory for the CSV files")
    parser.add_argument("--constant-inputs", action="store_true",
                        help="hold every Real input at half its max (else 0.5) instead of its start value")
    parser.add_argument("fmus", nargs="+")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    for fmu in args.fmus:
        md = fmpy.read_model_description(fmu)
        model = md.modelName
        inputs = constant_inputs(md) if args.constant_inputs else {}
        rows = {}
        for tool, simulate in (("fmpy", run_fmpy), ("libcosim", run_libcosim)):
            names, rows[tool] = simulate(fmu, args.stop, inputs)
            path = os.path.join(args.out, f"{model}_{tool}.csv")
            write_csv(path, names, rows[tool])
            print(summary(model, tool, names, rows[tool], path), flush=True)
        diff = max_difference(rows["fmpy"], rows["libcosim"])
        print(f"{model}: fmpy and libcosim differ by at most {diff:.3g} over {args.stop:g} s", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
