"""Every FMI 2.0 Co-Simulation function of InputShaper.fmu, driven through ctypes.

A legal life cycle first, then illegal calls one by one (each on a fresh instance): every status is
checked, and every error must reach the importer's logger with a non-empty message that names the
function. The messages' stable parts come from fmi-export (instance.rs, abi.rs).
"""

import ctypes
import math
import pathlib
import types

import fmpy
import pytest

import fmi2
from conftest import dist_fmu
from fmi2 import DISCARD, ERROR, OK

MODEL = "InputShaper"


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    """The unpacked FMU (in a directory with a space, so the resource URI is percent-encoded)."""
    path = dist_fmu(MODEL)
    root = tmp_path_factory.mktemp("fmi api") / "Input Shaper"
    fmpy.extract(str(path), str(root))
    md = fmpy.read_model_description(str(path))
    cs = md.coSimulation
    lib = fmi2.Library(root / "binaries" / "linux64" / f"{cs.modelIdentifier}.so")
    by = lambda pred: [v for v in md.modelVariables if pred(v)]
    return types.SimpleNamespace(
        md=md, cs=cs, lib=lib, guid=md.guid, resources=root / "resources",
        uri=(root / "resources").as_uri(), h=float(md.defaultExperiment.stepSize),
        inputs=by(lambda v: v.causality == "input" and v.type == "Real"),
        outputs=by(lambda v: v.causality == "output" and v.type == "Real"),
        fixed=by(lambda v: v.causality == "parameter" and v.variability == "fixed"),
        all_vrs={(v.type, v.valueReference) for v in md.modelVariables},
    )


@pytest.fixture
def new(fmu):
    """Makes instances that are freed after the test, whatever state they are left in."""
    made = []

    def make(name="under_test", guid=None, uri=None, fmu_type=fmi2.CO_SIMULATION):
        inst = fmi2.Instance(fmu.lib, name, fmu.guid if guid is None else guid,
                             fmu.uri if uri is None else uri, fmu_type)
        made.append(inst)
        return inst

    yield make
    for inst in made:
        inst.free()


def initialized(inst, stop=None):
    assert inst.setup(0.0, stop) == OK
    assert inst.enter_init() == OK
    assert inst.exit_init() == OK
    return inst


def vrs(variables):
    return [v.valueReference for v in variables]


def input_values(fmu, fraction):
    """A value for every Real input inside its declared [min, max] (`fraction` of the range)."""
    values = []
    for v in fmu.inputs:
        lo = float(v.min) if v.min is not None else -1.0
        hi = float(v.max) if v.max is not None else 1.0
        lo, hi = max(lo, -1.0), min(hi, 1.0)
        values.append(lo + fraction * (hi - lo))
    return values


def run(inst, fmu, steps, t0=0.0):
    """`steps` doSteps from t0 (time as t0 + k h, never accumulated); returns the outputs after each."""
    trajectory = []
    for k in range(steps):
        assert inst.do_step(t0 + k * fmu.h, fmu.h) == OK
        status, y = inst.get_real(vrs(fmu.outputs))
        assert status == OK
        trajectory.append(y)
    return trajectory


def assert_error(inst, status, function, fragment, expected=ERROR):
    """The call returned `expected` and logged a message naming `function` and containing `fragment`."""
    assert status == expected, f"{function} returned {status}, messages: {inst.log.messages}"
    logged = [m for m in inst.log.messages if m[1] == expected]
    assert logged, f"{function}: status {status} but nothing was logged"
    name, _, category, message = logged[-1]
    assert message, f"{function}: empty log message"
    assert function in message, message
    assert fragment in message, message
    assert category == ("logStatusDiscard" if expected == DISCARD else "logStatusError")
    assert name == "under_test"


# ---------------------------------------------------------------------------------------------------
# The legal life cycle


def test_the_fmu_has_what_these_tests_drive(fmu):
    assert fmu.inputs and fmu.outputs and fmu.fixed
    assert fmu.h > 0


def test_platform_and_version(fmu):
    assert fmu.lib.fmi2GetTypesPlatform() == b"default"
    assert fmu.lib.fmi2GetVersion() == b"2.0"


def test_a_legal_life_cycle_logs_no_error(fmu, new):
    inst = new()
    assert inst
    names = [c.name.encode() for c in fmu.md.logCategories]
    categories = (ctypes.c_char_p * len(names))(*names)
    assert fmu.lib.fmi2SetDebugLogging(inst.c, 1, len(names), categories) == OK
    assert inst.setup(0.0, 10.0) == OK
    assert inst.set_real(vrs(fmu.inputs), input_values(fmu, 0.75)) == OK
    assert inst.enter_init() == OK
    status, y0 = inst.get_real(vrs(fmu.outputs))
    assert status == OK and all(math.isfinite(x) for x in y0)
    assert inst.exit_init() == OK
    trajectory = run(inst, fmu, 100)
    assert all(math.isfinite(x) for y in trajectory for x in y)
    assert trajectory[-1] != y0, "100 steps of a non-zero input changed no output"
    t = 100 * fmu.h
    last = ctypes.c_double()
    assert fmu.lib.fmi2GetRealStatus(inst.c, fmi2.LAST_SUCCESSFUL_TIME, ctypes.byref(last)) == OK
    assert last.value == pytest.approx(t, abs=1e-12)
    terminated = ctypes.c_int(7)
    assert fmu.lib.fmi2GetBooleanStatus(inst.c, fmi2.TERMINATED, ctypes.byref(terminated)) == OK
    assert terminated.value == 0
    assert inst.terminate() == OK
    status, y_end = inst.get_real(vrs(fmu.outputs))
    assert status == OK and y_end == trajectory[-1]
    assert inst.reset() == OK
    initialized(inst)
    assert run(inst, fmu, 1)
    assert inst.log.errors() == []
    assert any(m[2] == "logCalls" for m in inst.log.messages), "logCalls was enabled but never used"


def test_set_and_get_every_type(fmu, new):
    inst = new()
    assert inst.setup() == OK
    settable = [v for v in fmu.md.modelVariables
                if v.causality in ("parameter", "input") and v.start is not None]
    setters = {"Real": (inst.set_real, inst.get_real, float), "Integer": (inst.set_integer, inst.get_integer, int),
               "Boolean": (inst.set_boolean, inst.get_boolean, lambda s: s == "true"),
               "String": (inst.set_string, inst.get_string, str)}
    for kind, (set_, _, parse) in setters.items():
        mine = [v for v in settable if v.type == kind]
        assert set_(vrs(mine), [parse(v.start) for v in mine]) == OK, kind
    assert inst.enter_init() == OK
    for kind, (_, get, parse) in setters.items():
        mine = [v for v in settable if v.type == kind]
        status, values = get(vrs(mine))
        assert status == OK, kind
        assert values == [parse(v.start) for v in mine], kind
    # Types this FMU has no variable of are still served (n = 0 is legal).
    for kind, (_, get, _) in setters.items():
        assert get([])[0] == OK, kind
    assert inst.log.errors() == []


def test_fmu_state_get_set_serialize_deserialize(fmu, new):
    inst = new()
    initialized(inst)
    assert inst.set_real(vrs(fmu.inputs), input_values(fmu, 0.8)) == OK
    run(inst, fmu, 20)
    if not fmu.cs.canGetAndSetFMUstate:
        status, _ = inst.get_state()
        assert_error(inst, status, "fmi2GetFMUstate", "canGetAndSetFMUstate")
        return
    status, state = inst.get_state()
    assert status == OK and state
    ahead = run(inst, fmu, 30, t0=20 * fmu.h)
    assert inst.set_state(state) == OK
    assert run(inst, fmu, 30, t0=20 * fmu.h) == ahead, "restoring a state did not reproduce the steps"
    if fmu.cs.canSerializeFMUstate:
        status, data = inst.serialize(state)
        assert status == OK and data
        status, restored = inst.deserialize(data)
        assert status == OK and restored
        assert inst.set_state(restored) == OK
        assert run(inst, fmu, 30, t0=20 * fmu.h) == ahead, "a deserialized state differs"
        status, restored = inst.free_state(restored)
        assert status == OK and restored is None
    status, state = inst.free_state(state)
    assert status == OK and state is None
    assert inst.log.errors() == [], inst.log.errors()
    if fmu.cs.canSerializeFMUstate:
        status, _ = inst.deserialize(b"\0" * 8)
        assert_error(inst, status, "fmi2DeSerializeFMUstate", "not an FMU state")


def test_two_instances_are_independent(fmu, new):
    a, b = new("a"), new("b")
    initialized(a)
    initialized(b)
    assert a.set_real(vrs(fmu.inputs), input_values(fmu, 0.9)) == OK
    assert b.set_real(vrs(fmu.inputs), input_values(fmu, 0.1)) == OK
    ya = run(a, fmu, 50)
    status, yb_before = b.get_real(vrs(fmu.outputs))
    assert status == OK
    run(a, fmu, 50, t0=50 * fmu.h)
    assert b.get_real(vrs(fmu.outputs)) == (OK, yb_before), "stepping a changed b"
    yb = run(b, fmu, 50)
    assert ya[-1] != yb[-1], "different inputs gave the same outputs"
    # A third instance with a's inputs repeats a exactly: nothing is shared between instances.
    c = new("c")
    initialized(c)
    assert c.set_real(vrs(fmu.inputs), input_values(fmu, 0.9)) == OK
    assert run(c, fmu, 50) == ya


@pytest.mark.parametrize("form", ["file:///", "file:/", "file://localhost/", None])
def test_resource_location_forms(fmu, new, form):
    """Every spelling of a file URI (percent-encoded: the path has a space), and NULL, as libcosim passes."""
    uri = None if form is None else form + fmu.uri.removeprefix("file:///")
    inst = new(uri=uri)
    assert inst, f"fmi2Instantiate refused {uri!r}: {inst.log.messages}"
    initialized(inst)
    assert inst.log.errors() == []


# ---------------------------------------------------------------------------------------------------
# Illegal calls


def test_wrong_guid_refused(new):
    inst = new(guid="{00000000-0000-0000-0000-000000000000}")
    assert not inst
    assert_error(inst, ERROR, "fmi2Instantiate", "GUID")


def test_empty_instance_name_refused(fmu):
    inst = fmi2.Instance(fmu.lib, "", fmu.guid, fmu.uri)
    assert not inst
    message = inst.log.errors()[-1][3]
    assert "fmi2Instantiate" in message and "instance name" in message


def test_model_exchange_refused(new):
    inst = new(fmu_type=fmi2.MODEL_EXCHANGE)
    assert not inst
    assert_error(inst, ERROR, "fmi2Instantiate", "fmuType")


def test_null_instance_is_an_error_for_every_function(fmu, capfd):
    lib, null = fmu.lib, None
    vr, real, integer = (ctypes.c_uint * 1)(0), (ctypes.c_double * 1)(), (ctypes.c_int * 1)()
    calls = {
        "fmi2SetDebugLogging": lambda: lib.fmi2SetDebugLogging(null, 0, 0, None),
        "fmi2SetupExperiment": lambda: lib.fmi2SetupExperiment(null, 0, 0.0, 0.0, 0, 0.0),
        "fmi2EnterInitializationMode": lambda: lib.fmi2EnterInitializationMode(null),
        "fmi2ExitInitializationMode": lambda: lib.fmi2ExitInitializationMode(null),
        "fmi2Terminate": lambda: lib.fmi2Terminate(null),
        "fmi2Reset": lambda: lib.fmi2Reset(null),
        "fmi2GetReal": lambda: lib.fmi2GetReal(null, vr, 1, real),
        "fmi2SetReal": lambda: lib.fmi2SetReal(null, vr, 1, real),
        "fmi2GetInteger": lambda: lib.fmi2GetInteger(null, vr, 1, integer),
        "fmi2SetInteger": lambda: lib.fmi2SetInteger(null, vr, 1, integer),
        "fmi2GetBoolean": lambda: lib.fmi2GetBoolean(null, vr, 1, integer),
        "fmi2SetBoolean": lambda: lib.fmi2SetBoolean(null, vr, 1, integer),
        "fmi2DoStep": lambda: lib.fmi2DoStep(null, 0.0, 0.1, 1),
        "fmi2CancelStep": lambda: lib.fmi2CancelStep(null),
        "fmi2GetFMUstate": lambda: lib.fmi2GetFMUstate(null, ctypes.byref(ctypes.c_void_p())),
        "fmi2GetRealStatus": lambda: lib.fmi2GetRealStatus(null, 2, real),
    }
    for function, call in calls.items():
        assert call() == ERROR, function
        # No instance, no logger: the layer reports on stderr instead.
        err = capfd.readouterr().err
        assert function in err and "NULL" in err, (function, err)
    lib.fmi2FreeInstance(null)  # must not crash


def test_null_array_with_n_above_zero(fmu, new):
    inst = initialized(new())
    out = (ctypes.c_double * 1)()
    status = fmu.lib.fmi2GetReal(inst.c, None, 1, out)
    assert_error(inst, status, "fmi2GetReal", "is NULL with 1 elements")
    vr = (ctypes.c_uint * 1)(fmu.outputs[0].valueReference)
    status = fmu.lib.fmi2GetReal(inst.c, vr, 1, None)
    assert_error(inst, status, "fmi2GetReal", "is NULL with 1 elements")
    status = fmu.lib.fmi2SetReal(inst.c, None, 1, None)
    assert_error(inst, status, "fmi2SetReal", "is NULL with 1 elements")


def test_unknown_value_reference(fmu, new):
    inst = initialized(new())
    unknown = max(vr for _, vr in fmu.all_vrs) + 1000
    status, _ = inst.get_real([unknown])
    assert_error(inst, status, "fmi2GetReal", "unknown value reference")
    status = inst.set_real([unknown], [0.0])
    assert_error(inst, status, "fmi2SetReal", "unknown value reference")


def test_fixed_parameter_after_initialization(fmu, new):
    inst = initialized(new())
    p = fmu.fixed[0]
    status = inst.set_real([p.valueReference], [float(p.start)]) if p.type == "Real" else \
        inst.set_integer([p.valueReference], [int(p.start)])
    assert_error(inst, status, "fmi2Set", "fixed parameter")


def test_setting_an_output(fmu, new):
    inst = initialized(new())
    status = inst.set_real([fmu.outputs[0].valueReference], [0.0])
    assert_error(inst, status, "fmi2SetReal", "cannot be set")


def test_do_step_before_initialization(fmu, new):
    inst = new()
    assert_error(inst, inst.do_step(0.0, fmu.h), "fmi2DoStep", "Illegal call sequence")
    assert inst.setup() == OK and inst.enter_init() == OK
    assert_error(inst, inst.do_step(0.0, fmu.h), "fmi2DoStep", "Illegal call sequence")


def test_do_step_at_the_wrong_communication_point(fmu, new):
    inst = initialized(new())
    run(inst, fmu, 3)
    assert_error(inst, inst.do_step(5 * fmu.h, fmu.h), "fmi2DoStep", "does not match")
    assert_error(inst, inst.do_step(0.0, fmu.h), "fmi2DoStep", "does not match")
    assert run(inst, fmu, 1, t0=3 * fmu.h), "the instance should still step from the right point"


@pytest.mark.parametrize("h", [0.0, -0.01, float("nan")])
def test_do_step_with_non_positive_step(fmu, new, h):
    inst = initialized(new())
    assert_error(inst, inst.do_step(0.0, h), "fmi2DoStep", "must be > 0")


@pytest.mark.parametrize("x", [float("nan"), float("inf"), float("-inf")])
def test_non_finite_input(fmu, new, x):
    inst = initialized(new())
    status = inst.set_real([fmu.inputs[0].valueReference], [x])
    assert_error(inst, status, "fmi2SetReal", "not finite")
    assert run(inst, fmu, 1), "a refused input must not break the instance"


def test_calls_after_terminate(fmu, new):
    inst = initialized(new())
    run(inst, fmu, 2)
    assert inst.terminate() == OK
    assert_error(inst, inst.do_step(2 * fmu.h, fmu.h), "fmi2DoStep", "Illegal call sequence")
    assert_error(inst, inst.set_real([fmu.inputs[0].valueReference], [0.0]), "fmi2SetReal",
                 "Illegal call sequence")
    assert_error(inst, inst.enter_init(), "fmi2EnterInitializationMode", "Illegal call sequence")
    assert_error(inst, inst.terminate(), "fmi2Terminate", "Illegal call sequence")
    assert inst.get_real(vrs(fmu.outputs))[0] == OK


def test_functions_this_fmu_does_not_provide(fmu, new):
    inst = initialized(new())
    lib, vr, order, value = fmu.lib, (ctypes.c_uint * 1)(0), (ctypes.c_int * 1)(1), (ctypes.c_double * 1)()
    assert_error(inst, lib.fmi2GetDirectionalDerivative(inst.c, vr, 1, vr, 1, value, value),
                 "fmi2GetDirectionalDerivative", "not supported")
    assert_error(inst, lib.fmi2SetRealInputDerivatives(inst.c, vr, 1, order, value),
                 "fmi2SetRealInputDerivatives", "not supported")
    assert_error(inst, lib.fmi2GetRealOutputDerivatives(inst.c, vr, 1, order, value),
                 "fmi2GetRealOutputDerivatives", "not supported")
    assert_error(inst, lib.fmi2CancelStep(inst.c), "fmi2CancelStep", "Illegal call sequence")
    status = ctypes.c_int()
    assert_error(inst, lib.fmi2GetStatus(inst.c, fmi2.DO_STEP_STATUS, ctypes.byref(status)),
                 "fmi2GetStatus", "not available", expected=DISCARD)
    unknown = (ctypes.c_char_p * 1)(b"noSuchCategory")
    assert_error(inst, lib.fmi2SetDebugLogging(inst.c, 1, 1, unknown), "fmi2SetDebugLogging",
                 "unknown log category")


STATES = {
    "instantiated": lambda inst, fmu: None,
    "setup": lambda inst, fmu: inst.setup(),
    "initialization mode": lambda inst, fmu: (inst.setup(), inst.enter_init()),
    "step complete": lambda inst, fmu: (initialized(inst), run(inst, fmu, 2)),
    "terminated": lambda inst, fmu: (initialized(inst), inst.terminate()),
    "after an error": lambda inst, fmu: (initialized(inst), inst.do_step(1.0, fmu.h)),
}


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("last_call", ["terminate", "reset", "free"])
def test_terminate_reset_free_in_every_state_never_crash(fmu, new, state, last_call):
    inst = new()
    STATES[state](inst, fmu)
    if last_call == "terminate":
        assert inst.terminate() in (OK, ERROR)
    elif last_call == "reset":
        assert inst.reset() == OK
        initialized(inst)
        assert run(inst, fmu, 1), "a reset instance must work again"
    inst.free()
