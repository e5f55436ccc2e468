"""libcosim runs the packaged closed loop, dist/ClosedLoop/ClosedLoop.ssd, unmodified: it reads the one
world both components bind from ClosedLoop.ssv (libcosim reads component-level bindings only), and the
loop holds its hover for 0.5 s, as in our master."""

import os
import pathlib

import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

STEPS = 250  # 0.5 s at the system's 2 ms


@pytest.fixture(scope="module")
def loop():
    ssd = pathlib.Path(os.environ["ACTS_DIST"]) / "ClosedLoop" / "ClosedLoop.ssd"
    assert ssd.exists(), f"{ssd} is missing: cargo xtask dist writes it"
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(ssd))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    slaves = {i.name.decode(): i.index for i in execution.slave_infos()}
    assert execution.step(STEPS)
    return execution, observer, slaves


def variables(execution, index):
    return {v.name.decode(): v.reference for v in execution.slave_variables(index)}


def test_both_components_read_the_one_world(loop):
    execution, observer, slaves = loop
    assert sorted(slaves) == ["controller", "plant"]
    for name, index in slaves.items():
        vr = variables(execution, index)["world"]
        assert observer.last_string_values(index, [vr]) == [b"default.json"], name


def test_the_loop_holds_its_hover(loop):
    execution, observer, slaves = loop
    assert execution.status().current_time == STEPS * 2_000_000
    plant = slaves["plant"]
    names = variables(execution, plant)
    p = observer.last_real_values(plant, [names[f"payload.p[{k}]"] for k in (1, 2, 3)])
    # default.json starts the payload at rest at (15, 0, 4); the anchors sit 5 cm below the
    # quadrotors' centres of mass the controller tracks, so it settles a few cm low (README).
    assert abs(p[0] - 15.0) < 0.01 and abs(p[1]) < 0.01, p
    assert abs(p[2] - 4.0) < 0.05, p
