"""The libcosim contender of `cargo xtask bench`: the SSD run unmodified by libcosim (libcosimpy's
`CosimExecution.from_ssp_file`, its fixed-step algorithm at the SSD's osp step), the `--record`
signals observed by a time-series observer (buffered for every step).

    python bench_libcosim.py SYSTEM.ssd --stop-time 10 --step 0.002 [--record plant.payload.p[1],...]

Timed: `execution.step(n)`, which initializes the execution and runs every step (not loading or
instantiating the FMUs, done by from_ssp_file). `--step` is the SSD's step (s): the run fails unless
libcosim, stepping by the SSD's own step, reaches the stop time in stop / step steps. Prints one
JSON object: wall_seconds, steps, final (each recorded signal at the stop time).
"""

import argparse
import json
import time

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

NANOSECONDS = 1_000_000_000


def observed(execution, observer, record):
    """[(qualified name, slave index, value reference)] of the recorded signals, observed."""
    slaves = {i.name.decode(): i.index for i in execution.slave_infos()}
    found = []
    for qualified in record:
        comp, var = qualified.split(".", 1)
        index = slaves[comp]
        refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
        if not observer.start_time_series(index, refs[var], CosimVariableType.REAL):
            raise RuntimeError(f"libcosim cannot observe {qualified}")
        found.append((qualified, index, refs[var]))
    return found


def run(ssd, stop_time, step, record):
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssd)
    h_ns = round(step * NANOSECONDS)
    steps = round(stop_time * NANOSECONDS / h_ns)
    observer = CosimObserver.create_time_series(buffer_size=steps + 1)
    if not execution.add_observer(observer):
        raise RuntimeError("libcosim refused the observer")
    signals = observed(execution, observer, record)
    started = time.perf_counter()
    if not execution.step(steps):
        raise RuntimeError("libcosim failed to step")
    wall = time.perf_counter() - started
    now = execution.status().current_time
    if now != steps * h_ns:
        raise RuntimeError(f"libcosim stopped at {now} ns, not {steps * h_ns}")
    final = {}
    for qualified, index, vr in signals:
        _, step_numbers, values = observer.time_series_real_samples(index, vr, from_step=steps,
                                                                    sample_count=1)
        if step_numbers != [steps]:
            raise RuntimeError(f"{qualified}: no sample at step {steps} ({step_numbers})")
        final[qualified] = values[0]
    return {"wall_seconds": wall, "steps": steps, "final": final}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("ssd")
    parser.add_argument("--stop-time", type=float, required=True)
    parser.add_argument("--step", type=float, required=True)
    parser.add_argument("--record", default="", help="comma-separated component.variable names")
    args = parser.parse_args()
    record = [r for r in args.record.split(",") if r]
    print(json.dumps(run(args.ssd, args.stop_time, args.step, record)))


if __name__ == "__main__":
    main()
