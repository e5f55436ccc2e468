"""The Python package of the master (co-sim-python, the acts_cosim wheel), run from a fresh venv that
holds only the wheel and numpy (ACTS_WHEEL_PYTHON, made by `cargo xtask test`; wheel_runs.py is what
it runs): the closed loop equals the `cosim` CLI's CSV bit for bit, single FMUs equal fmpy's
simulate_fmu, errors carry cosim's exit codes, the progress callback sees the run and can stop it,
the GIL is released while the FMUs step, and Ctrl-C stops a run."""

import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import dist_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
RUNS = pathlib.Path(__file__).with_name("wheel_runs.py")


def env(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set: run the suite through `cargo xtask test`")
    return value


def in_wheel_venv(*args):
    """wheel_runs.py ARGS in the fresh venv; its stdout."""
    done = subprocess.run(
        [env("ACTS_WHEEL_PYTHON"), str(RUNS), *map(str, args)],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_fresh_venv_holds_only_the_wheel_and_numpy():
    out = subprocess.run(
        [env("ACTS_WHEEL_PYTHON"), "-m", "pip", "list", "--format=json"],
        capture_output=True,
        text=True,
        check=True,
    )
    names = {p["name"].lower() for p in json.loads(out.stdout)} - {"pip", "setuptools"}
    assert names == {"acts-cosim", "numpy"}


def read_csv(path):
    """(header without time, {column: float64 array}) of a cosim result CSV; Python's float()
    reads cosim's shortest round-trip numbers back to the same doubles."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    values = np.array([[float(x) for x in r] for r in rows[1:]], dtype=np.float64)
    return header[1:], {name: values[:, j] for j, name in enumerate(header)}


def test_the_closed_loop_equals_the_cli_csv_bit_for_bit(tmp_path):
    ssd = pathlib.Path(env("ACTS_DIST")) / "ClosedLoop" / "ClosedLoop.ssd"
    script = ROOT / "operator-scripts" / "translate-and-yaw.csv"
    cli_csv = tmp_path / "cli.csv"
    subprocess.run(
        [env("ACTS_COSIM"), "-q", "run", ssd, "--algorithm", "gauss-seidel", "--stop-time", "4",
         "--input", script, "-o", cli_csv],
        check=True,
    )
    out = tmp_path / "wheel.npy"
    in_wheel_venv("system", ssd, out, 4, "gauss-seidel", script)
    result = np.load(out, max_header_size=10**7)
    header, columns = read_csv(cli_csv)
    assert list(result.dtype.names) == ["time", *header]
    assert len(result) == 2001  # t = 0, 2 ms, ..., 4 s
    for name in result.dtype.names:
        ours = result[name].astype(np.float64)
        # Bit patterns, so that -0.0 and NaN count too.
        assert np.array_equal(ours.view(np.uint64), columns[name].view(np.uint64)), name
    kinds = {result.dtype[n].kind for n in result.dtype.names}
    assert kinds == {"f", "i", "b"}, "the loop records Reals, Integers and Booleans"


def fmpy_layout(result):
    return [(n, result.dtype[n].str) for n in result.dtype.names]


@pytest.mark.parametrize("model, stop", [("InputShaper", 3.0), ("CablePlant", 0.5)])
def test_single_fmus_equal_fmpy(tmp_path, model, stop):
    """Same columns, dtypes (float64, int32, bool) and rows as fmpy.simulate_fmu; InputShaper with an
    input ramp, which both interpolate linearly."""
    fmu = dist_fmu(model)
    inputs = None
    if model == "InputShaper":
        inputs = np.array(
            [(0.0, 0.0, 0.0), (1.0, 0.3, 0.0), (2.0, 0.3, -0.2), (3.0, 0.0, 0.0)],
            dtype=[("time", np.float64), ("v_cmd[1]", np.float64), ("eta_dot_cmd", np.float64)],
        )
        np.save(tmp_path / "input.npy", inputs)
    out = tmp_path / "wheel.npy"
    args = ["fmu", fmu, out, stop] + ([tmp_path / "input.npy"] if inputs is not None else [])
    in_wheel_venv(*args)
    ours = np.load(out, max_header_size=10**7)
    theirs = simulate_fmu(str(fmu), stop_time=stop, input=inputs)
    assert fmpy_layout(ours) == fmpy_layout(theirs)
    assert len(ours) == len(theirs)
    for name in ours.dtype.names:
        a, b = ours[name], theirs[name]
        if a.dtype.kind == "f":
            # fmpy steps t + h, cosim t0 + k h: the FMUs see times 1e-16 apart.
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12, err_msg=name)
        else:
            assert np.array_equal(a, b), name
    if model == "InputShaper":
        assert np.ptp(ours["x_ref[1]"]) > 0.1, "the input moved the shaper"


def test_errors_carry_cosim_exit_codes():
    ssd = pathlib.Path(env("ACTS_DIST")) / "ClosedLoop" / "ClosedLoop.ssd"
    lines = in_wheel_venv("errors", dist_fmu("InputShaper"), ssd).splitlines()
    cases = {c["case"]: c for c in map(json.loads, lines)}
    expected = {
        "missing FMU": (3, "fmu-refused", "No such file"),
        "stop before start": (2, "usage", "is before the start time"),
        "unknown output": (4, "system-refused", "has no variable \"no_such\""),
        "unknown start value": (4, "system-refused", "no_such"),
    }
    for case, (code, kind, text) in expected.items():
        c = cases[case]
        assert c["raised"] == "CosimError", c
        assert (c["exit_code"], c["kind"]) == (code, kind), c
        assert text in c["message"], c
    assert cases["bad algorithm"]["raised"] == "ValueError"


def test_progress_sees_the_run_and_can_stop_it():
    p = json.loads(in_wheel_venv("progress", dist_fmu("InputShaper")))
    # 1 s at InputShaper's 10 ms: 101 rows, the callback on every 10th row after t0.
    assert p["rows"] == 101
    assert p["seen"] == p["times"][10::10]
    assert p["stopped"] is not None and p["stopped"].startswith("enough at 0.5")


def test_the_gil_is_released_while_stepping():
    ssd = pathlib.Path(env("ACTS_DIST")) / "ClosedLoop" / "ClosedLoop.ssd"
    g = json.loads(in_wheel_venv("gil", ssd))
    # A Python thread counts millions a second when it can run; with the GIL held by the run it
    # would not count at all until the run ends.
    assert g["during"] > 10_000 * max(g["wall"], 0.01), g


def test_ctrl_c_stops_a_run():
    ssd = pathlib.Path(env("ACTS_DIST")) / "ClosedLoop" / "ClosedLoop.ssd"
    i = json.loads(in_wheel_venv("interrupt", ssd))
    assert i["outcome"] == "KeyboardInterrupt", i
    assert i["wall"] < 5.0, i  # the whole run takes about 10 s here (1000 s at about 110x)
