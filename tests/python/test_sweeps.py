"""The sweeps on Dask (sweeps/): a 2-worker LocalCluster gives, bit for bit, what the same runs give
one after the other without Dask; a seed changes a run; a failed run is reported with cosim's
message and loses none of the others. Real runs of the packaged loop (ACTS_DIST) through the cosim
and disturbances binaries of target/release (or ACTS_COSIM, ACTS_DISTURBANCES)."""

import json
import os
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from sweeps import engine, spec as specs  # noqa: E402
from sweeps.run import Tools  # noqa: E402

SEEDS = list(range(8))
STOP = 6.0  # s: the 5 s hover and the first second of D3


def system():
    dist = os.environ.get("ACTS_DIST")
    if not dist:
        raise RuntimeError("ACTS_DIST is not set: run the suite through `cargo xtask test`")
    ssd = pathlib.Path(dist) / "ClosedLoop" / "ClosedLoop.ssd"
    if not ssd.is_file():
        raise RuntimeError(f"{ssd} is missing: run `cargo xtask dist`")
    return str(ssd)


def tools():
    found = Tools.find()
    for path in (found.cosim, found.disturbances):
        if not pathlib.Path(path).is_file():
            raise RuntimeError(f"{path} is missing: cargo build --release -p co-sim-master -p acts-interface")
    return found


def short_spec(**more):
    raw = {"system": system(), "disturbances": {"only": ["D3", "D4"]}, "stop_time": STOP, "seeds": SEEDS}
    raw.update(more)
    return specs.parse(raw, pathlib.Path("."))


def reproducible(record):
    """What a run's result is: everything but its wall time and real-time factor."""
    return {k: v for k, v in record.items() if k not in ("wall_s", "real_time_factor")}


@pytest.fixture(scope="module")
def both():
    spec = short_spec()
    runs = spec.runs()
    alone = engine.sequential(tools(), spec, runs)
    clustered, described = engine.distributed(tools(), spec, runs, workers=2)
    return alone, clustered, described


def test_a_two_worker_local_cluster_gives_the_sequential_results_bit_for_bit(both):
    alone, clustered, described = both
    assert described["local"] and described["workers"] == 2
    assert [r["status"] for r in alone] == ["ok"] * len(SEEDS), [r["message"] for r in alone]
    assert [reproducible(r) for r in clustered] == [reproducible(r) for r in alone]
    for r in alone:
        assert r["stop_time"] == STOP
        assert set(r["figures"]) == {"disturbed", "D3"}
        assert 0.0 < r["figures"]["disturbed"]["displacement_m"] < 0.5
        assert 0.1 < r["figures"]["disturbed"]["tension_min_N"] <= r["figures"]["disturbed"]["tension_peak_N"] < 10.0


def test_a_seed_changes_the_run(both):
    alone, _, _ = both
    assert len({r["csv_sha256"] for r in alone}) == len(SEEDS)
    assert len({r["figures"]["D3"]["displacement_m"] for r in alone}) == len(SEEDS)


def test_a_failed_run_is_reported_and_loses_none_of_the_others(tmp_path):
    sweep = tmp_path / "sweep.json"
    sweep.write_text(json.dumps({
        "system": system(), "disturbances": {"only": ["D3"]}, "stop_time": STOP,
        "seeds": [3], "grid": {"plant.cable.model": [0, 7, 1]},
    }))
    env = dict(os.environ, ACTS_COSIM=tools().cosim, ACTS_DISTURBANCES=tools().disturbances)
    done = subprocess.run(
        [sys.executable, "-m", "sweeps", "run", str(sweep), "--workers", "2", "--out", str(tmp_path / "out")],
        cwd=REPO, env=env, capture_output=True, text=True,
    )
    assert done.returncode == 1, done.stderr
    assert "cable.model must be 0 (rigid) or 1 (elastic), got 7" in done.stdout
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [r["status"] for r in summary["records"]] == ["ok", "failed", "ok"]
    assert summary["failed"][0]["values"] == {"plant.cable.model": "7"}
    assert "got 7" in summary["failed"][0]["message"]
    rigid, elastic = summary["records"][0], summary["records"][2]
    assert rigid["csv_sha256"] != elastic["csv_sha256"]
    table = (tmp_path / "out" / "runs.csv").read_text().splitlines()
    assert len(table) == 4 and table[2].split(",")[3] == "failed"
    figure = ET.parse(tmp_path / "out" / "distribution.svg").getroot()
    titles = [t.text for t in figure.iter("{http://www.w3.org/2000/svg}text")]
    assert "largest payload displacement from hover (cm)" in titles
    assert sum(1 for _ in figure.iter("{http://www.w3.org/2000/svg}rect")) > 5


def test_a_bad_spec_names_its_key():
    with pytest.raises(specs.SpecError, match="seeds"):
        short_spec(seeds=[])
    with pytest.raises(specs.SpecError, match="unknown key.*sede"):
        short_spec(sede=1)
    with pytest.raises(specs.SpecError, match="disturbances"):
        short_spec(disturbances={"only": ["D7"]})
