"""libcosim runs the loop with the person in it, dist/PersonInTheLoop/PersonInTheLoop.ssd, unmodified:
five components (Operator, HapticDevice, PassivityLayer, SharedController, CablePlant), the world bound once in
PersonInTheLoop.ssv for the three that read it. In 12 s of libcosim's Jacobi stepping the modelled person pushes
the stylus towards the task's first waypoint and the payload follows, as in our master."""

import math
import os
import pathlib

import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

STEPS = 6000  # 12 s at the system's 2 ms


@pytest.fixture(scope="module")
def loop():
    ssd = pathlib.Path(os.environ["ACTS_DIST"]) / "PersonInTheLoop" / "PersonInTheLoop.ssd"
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


def reals(loop, component, names):
    execution, observer, slaves = loop
    index = slaves[component]
    refs = variables(execution, index)
    return observer.last_real_values(index, [refs[n] for n in names])


def test_the_five_components_read_one_world(loop):
    execution, observer, slaves = loop
    assert sorted(slaves) == ["controller", "device", "operator", "passivity", "plant"]
    for name in ("operator", "controller", "plant"):
        index = slaves[name]
        vr = variables(execution, index)["world"]
        assert observer.last_string_values(index, [vr])[0].decode() == "default.json", name


def test_the_person_pushes_and_the_payload_follows(loop):
    execution, observer, slaves = loop
    assert execution.status().current_time == STEPS * 2_000_000
    # default.json: from (15, 0, 4) towards the waypoint (-7, 0, 4); the person holds the stylus near
    # its -x stop (80 mm: 0.4 m/s), the payload cruises at about that speed after the shaper's ramp.
    q = reals(loop, "device", ["q[1]", "q[2]", "q[3]"])
    assert -0.081 <= q[0] < -0.06 and abs(q[1]) < 0.005 and abs(q[2]) < 0.005, q
    v = reals(loop, "device", ["hmn.v[1]"])[0]
    assert v < -0.3, v
    p = reals(loop, "plant", ["payload.p[1]", "payload.p[2]", "payload.p[3]"])
    assert 15.0 - p[0] > 2.5, p
    assert abs(p[1]) < 0.05 and abs(p[2] - 4.0) < 0.1, p
    f = reals(loop, "operator", ["hand.f[1]", "hand.f[2]", "hand.f[3]"])
    assert all(math.isfinite(x) for x in f) and f[0] < 0.0, f
