"""Every FMU of dist/ as the outside tools see it: fmpy validates and simulates it, libcosim (FMI
Library's strict parser) loads and simulates it, both for 10 s at the FMU's own DefaultExperiment step."""

import math
import pathlib
import re

import fmpy
import fmpy.validation
import pytest

import simulate
from conftest import dist_fmus

STOP_TIME = 10.0  # s
FMUS = dist_fmus()


@pytest.fixture(params=FMUS, ids=[f.stem for f in FMUS])
def fmu(request):
    return str(request.param)


def test_fmpy_validate_reports_no_problem(fmu):
    problems = fmpy.validation.validate_fmu(fmu)
    assert problems == [], "\n".join(problems)


def test_fmpy_reads_who_made_it_and_when(fmu):
    """What `fmpy info` prints in its header: version, author, license, copyright from the workspace's
    Cargo manifest, the packaging time from the commit (xs:dateTime, UTC)."""
    md = fmpy.read_model_description(fmu)
    cargo = (pathlib.Path(__file__).parents[2] / "Cargo.toml").read_text()
    version = next(
        line.split('"')[1] for line in cargo.splitlines() if line.startswith("version = ")
    )
    assert md.version == version
    assert md.license == "MIT OR Apache-2.0"
    assert md.author and md.copyright and md.author in md.copyright
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", md.generationDateAndTime or "")


def test_fmpy_simulates_10_s(fmu):
    names, rows = simulate.run_fmpy(fmu, STOP_TIME)
    assert names, "the FMU has no output to watch"
    md = fmpy.read_model_description(fmu)
    h = simulate.step_size(md)
    assert rows[0][0] == pytest.approx(0.0)
    assert rows[-1][0] == pytest.approx(STOP_TIME, abs=1e-9)
    assert len(rows) == round(STOP_TIME / h) + 1
    assert all(math.isfinite(x) for row in rows for x in row)


def test_libcosim_simulates_10_s_and_reads_an_output(fmu):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    md = fmpy.read_model_description(fmu)
    h_ns = round(simulate.step_size(md) * simulate.NANOSECONDS)
    execution = CosimExecution.from_step_size(step_size=h_ns)
    slave = CosimLocalSlave(fmu_path=fmu, instance_name="under_test")
    index = execution.add_local_slave(slave)
    assert index >= 0, "libcosim refused the FMU"
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    assert execution.simulate_until(target_time=round(STOP_TIME * simulate.NANOSECONDS)) is True
    assert execution.status().current_time == round(STOP_TIME * simulate.NANOSECONDS)
    outputs = simulate.outputs(md)
    assert outputs, "the FMU has no output to read"
    values = simulate.read_values(observer, index, outputs)
    assert all(math.isfinite(x) for x in values), values


def test_fmpy_and_libcosim_agree(fmu):
    """Two independent masters, same FMU, same step, same constant inputs: the same trajectory."""
    inputs = simulate.constant_inputs(fmpy.read_model_description(fmu))
    names_f, rows_f = simulate.run_fmpy(fmu, 1.0, inputs)
    names_c, rows_c = simulate.run_libcosim(fmu, 1.0, inputs)
    assert names_f == names_c
    for tool, rows in (("fmpy", rows_f), ("libcosim", rows_c)):
        bad = sorted({n for row in rows for n, x in zip(names_f, row[1:]) if not math.isfinite(x)})
        assert not bad, f"{tool}: non-finite outputs with inputs {[(v.name, x) for v, x in inputs.items()]}: {bad}"
    # fmpy records t = 0 too; libcosim's rows start after the first step.
    assert len(rows_f) == len(rows_c) + 1
    # Not bit-equal: fmpy passes t = k h, libcosim t = (k h in integer ns) / 1e9, which differ in the
    # last bits; a physics plant integrating many steps turns that into ~1e-9 differences.
    for a, b in zip(rows_f[1:], rows_c):
        assert a == pytest.approx(b, rel=1e-6, abs=1e-9)
