"""libcosim runs the packaged closed loop, dist/ClosedLoop/ClosedLoop.ssd, unmodified: it reads the one
world both components bind from ClosedLoop.ssv (libcosim reads component-level bindings only), and the
loop holds its hover for 0.5 s, as in our master. Changing the world in that one file changes it for
both components."""

import os
import pathlib
import shutil

import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

STEPS = 250  # 0.5 s at the system's 2 ms


def run(ssd):
    """0.5 s of the loop in libcosim: (execution, observer, {component: slave index})."""
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(ssd))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    slaves = {i.name.decode(): i.index for i in execution.slave_infos()}
    assert execution.step(STEPS)
    return execution, observer, slaves


@pytest.fixture(scope="module")
def loop():
    ssd = pathlib.Path(os.environ["ACTS_DIST"]) / "ClosedLoop" / "ClosedLoop.ssd"
    assert ssd.exists(), f"{ssd} is missing: cargo xtask dist writes it"
    return run(ssd)


def world_of(execution, observer, index):
    vr = variables(execution, index)["world"]
    return observer.last_string_values(index, [vr])[0].decode()


def payload(execution, observer, index):
    names = variables(execution, index)
    return observer.last_real_values(index, [names[f"payload.p[{k}]"] for k in (1, 2, 3)])


def variables(execution, index):
    return {v.name.decode(): v.reference for v in execution.slave_variables(index)}


def test_both_components_read_the_one_world(loop):
    execution, observer, slaves = loop
    assert sorted(slaves) == ["controller", "plant"]
    for name, index in slaves.items():
        assert world_of(execution, observer, index) == "default.json", name


def test_the_loop_holds_its_hover(loop):
    execution, observer, slaves = loop
    assert execution.status().current_time == STEPS * 2_000_000
    p = payload(execution, observer, slaves["plant"])
    # default.json starts the payload at rest at (15, 0, 4); the anchors sit 5 cm below the
    # quadrotors' centres of mass the controller tracks, so it settles a few cm low (README).
    assert abs(p[0] - 15.0) < 0.01 and abs(p[1]) < 0.01, p
    assert abs(p[2] - 4.0) < 0.05, p


def test_the_one_file_gives_another_world_to_both(tmp_path):
    dist = pathlib.Path(os.environ["ACTS_DIST"])
    (tmp_path / "ClosedLoop").mkdir()
    for fmu in ("CablePlant.fmu", "SharedController.fmu"):
        (tmp_path / fmu).symlink_to(dist / fmu)
    shutil.copy(dist / "ClosedLoop" / "ClosedLoop.ssd", tmp_path / "ClosedLoop")
    ssv = (dist / "ClosedLoop" / "ClosedLoop.ssv").read_text()
    assert ssv.count('value="default.json"') == 1
    (tmp_path / "ClosedLoop" / "ClosedLoop.ssv").write_text(ssv.replace("default.json", "columns.json"))
    execution, observer, slaves = run(tmp_path / "ClosedLoop" / "ClosedLoop.ssd")
    for name, index in slaves.items():
        assert world_of(execution, observer, index) == "columns.json", name
    # columns.json starts the payload at (0, 0, 4), among its columns: the plant was built there.
    p = payload(execution, observer, slaves["plant"])
    assert abs(p[0]) < 0.01 and abs(p[1]) < 0.01 and abs(p[2] - 4.0) < 0.05, p
