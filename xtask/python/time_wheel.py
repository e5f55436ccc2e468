"""The loop timed from Python: the acts_cosim wheel beside fmpy, in one process, rounds interleaved.

    cargo xtask wheel --install && target/py-venv/bin/python xtask/python/time_wheel.py [--rounds 5]

1. The closed loop `dist/ClosedLoop/ClosedLoop.ssd`, 10 s at h = 2 ms, Gauss-Seidel, the 11 signals
   (payload position, 8 tensions): `acts_cosim.simulate_system`, the whole call (loading, unzipping,
   initialization, the loop, the array), against bench_fmpy.py's Gauss-Seidel master over fmpy's
   FMU2Slave (`cargo xtask bench`'s contender), timed from initialization to the last step only
   (loading not counted: in fmpy's favour), with fmpy's API calls and on raw buffers.
2. One FMU: `dist/CablePlant.fmu`, 10 s at its 2 ms, every output: `acts_cosim.simulate_fmu` against
   `fmpy.simulate_fmu`, both whole calls.

Prints one JSON object: per case the wall times (s) of each round, and the ratio fmpy / acts_cosim
(how many times faster the wheel is) per round and its median.
"""

import argparse
import json
import pathlib
import statistics
import sys
import time

import fmpy

import acts_cosim

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import bench_fmpy  # noqa: E402

ROOT = HERE.parents[1]
SIGNALS = ["plant.truth.payload.p[%d]" % i for i in (1, 2, 3)] + [
    "plant.cable[%d].tension" % k for k in range(1, 9)
]


def timed(call):
    started = time.perf_counter()
    call()
    return time.perf_counter() - started


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--dist", type=pathlib.Path, default=ROOT / "dist")
    args = parser.parse_args()
    ssd = args.dist / "ClosedLoop" / "ClosedLoop.ssd"
    plant = str(args.dist / "CablePlant.fmu")
    cases = {
        "closed loop: acts_cosim.simulate_system": lambda: timed(lambda: acts_cosim.simulate_system(
            ssd, stop_time=10.0, algorithm="gauss-seidel", output=SIGNALS)),
        "closed loop: fmpy master (getReal/setReal)": lambda: bench_fmpy.run(
            ssd, 10.0, 0.002, SIGNALS, raw=False)["wall_seconds"],
        "closed loop: fmpy master (raw buffers)": lambda: bench_fmpy.run(
            ssd, 10.0, 0.002, SIGNALS, raw=True)["wall_seconds"],
        "CablePlant: acts_cosim.simulate_fmu": lambda: timed(
            lambda: acts_cosim.simulate_fmu(plant, stop_time=10.0)),
        "CablePlant: fmpy.simulate_fmu": lambda: timed(
            lambda: fmpy.simulate_fmu(plant, stop_time=10.0)),
    }
    walls = {name: [] for name in cases}
    for _ in range(args.rounds):
        for name, case in cases.items():
            walls[name].append(case())
    ours = {"closed loop": "closed loop: acts_cosim.simulate_system",
            "CablePlant": "CablePlant: acts_cosim.simulate_fmu"}
    ratios = {}
    for name, w in walls.items():
        base = ours[name.split(":")[0]]
        if name != base:
            per_round = [theirs / mine for theirs, mine in zip(w, walls[base])]
            ratios[f"{name} / {base}"] = {"median": statistics.median(per_round), "rounds": per_round}
    print(json.dumps({"wall_seconds": walls, "ratios": ratios}, indent=1))


if __name__ == "__main__":
    main()
