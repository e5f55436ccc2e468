"""Runs of the acts_cosim wheel for tests/python/test_wheel.py, executed by the interpreter of a fresh
venv that holds only the wheel and numpy (ACTS_WHEEL_PYTHON): this file imports nothing else.

    python wheel_runs.py system SSD OUT.npy STOP ALGORITHM [INPUT.csv]
    python wheel_runs.py fmu FMU OUT.npy STOP [INPUT.npy]
    python wheel_runs.py errors FMU SSD          (prints one JSON line per case)
    python wheel_runs.py progress FMU            (prints JSON)
    python wheel_runs.py gil SSD                 (prints JSON)
    python wheel_runs.py interrupt SSD           (prints JSON)
"""

import csv
import json
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np

import acts_cosim


def read_input(path):
    """An fmpy input array from a cosim input CSV: 'time' first, every column float64."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    dtype = [(n, np.float64) for n in names]
    return np.array([tuple(float(x) for x in r) for r in rows[1:] if r], dtype=dtype)


def system(ssd, out, stop, algorithm, input_csv=None):
    inputs = read_input(input_csv) if input_csv else None
    r = acts_cosim.simulate_system(ssd, stop_time=float(stop), algorithm=algorithm, input=inputs)
    np.save(out, r)


def fmu(path, out, stop, input_npy=None):
    inputs = np.load(input_npy) if input_npy else None
    np.save(out, acts_cosim.simulate_fmu(path, stop_time=float(stop), input=inputs))


def errors(path, ssd):
    """Each refusal as (exit_code, kind, the message's first line)."""
    cases = {
        "missing FMU": lambda: acts_cosim.simulate_fmu(path + ".missing"),
        "stop before start": lambda: acts_cosim.simulate_fmu(path, start_time=1.0, stop_time=0.5),
        "unknown output": lambda: acts_cosim.simulate_fmu(path, stop_time=0.1, output=["no_such"]),
        "unknown start value": lambda: acts_cosim.simulate_system(
            ssd, stop_time=0.1, start_values={"plant.no_such": 1.0}
        ),
    }
    for name, call in cases.items():
        try:
            call()
            print(json.dumps({"case": name, "raised": None}))
        except acts_cosim.CosimError as e:
            line = {"case": name, "raised": "CosimError", "exit_code": e.exit_code}
            line.update(kind=e.kind, message=str(e), has_result=e.result is not None)
            print(json.dumps(line))
    try:
        acts_cosim.simulate_fmu(path, algorithm="runge-kutta")
    except ValueError as e:
        print(json.dumps({"case": "bad algorithm", "raised": "ValueError", "message": str(e)}))


class Stop(Exception):
    pass


def progress(path):
    """Times seen every 10 rows; then a callback that raises at t >= 0.5 s."""
    seen = []
    r = acts_cosim.simulate_fmu(path, stop_time=1.0, progress=seen.append, progress_every=10)

    def stop_halfway(t):
        if t >= 0.5:
            raise Stop(f"enough at {t}")

    try:
        acts_cosim.simulate_fmu(path, stop_time=1.0, progress=stop_halfway, progress_every=1)
        stopped = None
    except Stop as e:
        stopped = str(e)
    print(json.dumps({"rows": len(r), "times": list(r["time"]), "seen": seen, "stopped": stopped}))


def gil(ssd):
    """How far a Python thread counts while the loop runs (0 if the GIL were held by the run)."""
    count = [0]
    done = threading.Event()

    def counter():
        while not done.is_set():
            count[0] += 1

    t = threading.Thread(target=counter)
    t.start()
    time.sleep(0.05)
    before = count[0]
    started = time.perf_counter()
    acts_cosim.simulate_system(ssd, stop_time=1.0, output=["plant.truth.payload.p[1]"])
    wall = time.perf_counter() - started
    during = count[0] - before
    done.set()
    t.join()
    print(json.dumps({"during": during, "wall": wall}))


def interrupt(ssd):
    """Ctrl-C (a real SIGINT to this process) 0.3 s into a run of 1000 s simulated (about 10 s at 110x).

    The signal comes from another process, as a terminal's does. Python's own handler is put back
    first: a process started as a background job of a non-interactive shell (`.ci/run &`) inherits
    SIGINT ignored, and Python then installs no KeyboardInterrupt handler at all."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    subprocess.Popen(["sh", "-c", f"sleep 0.3; kill -INT {os.getpid()}"])
    started = time.perf_counter()
    try:
        acts_cosim.simulate_system(ssd, stop_time=1000.0, output=["plant.truth.payload.p[1]"])
        outcome = "completed"
    except KeyboardInterrupt:
        outcome = "KeyboardInterrupt"
    print(json.dumps({"outcome": outcome, "wall": time.perf_counter() - started}))


if __name__ == "__main__":
    globals()[sys.argv[1]](*sys.argv[2:])
