"""Third-party descriptions (pythonfmu's) after our reader and writer: fmpy must read the rewritten
XML and find the same model in it (`cargo xtask test` writes ACTS_THIRDPARTY_FMUS/roundtrip/*.xml)."""

import os
import pathlib

import fmpy
import pytest


def thirdparty():
    """(original FMU, rewritten XML) pairs; raises when the directory or a rewrite is missing."""
    root = os.environ.get("ACTS_THIRDPARTY_FMUS")
    if not root:
        raise RuntimeError("ACTS_THIRDPARTY_FMUS is not set: run the suite through `cargo xtask test`")
    fmus = sorted(pathlib.Path(root).glob("*.fmu"))
    if not fmus:
        raise RuntimeError(f"ACTS_THIRDPARTY_FMUS={root} holds no .fmu")
    return [(f, pathlib.Path(root) / "roundtrip" / f"{f.stem}.xml") for f in fmus]


PAIRS = thirdparty()


def value(v, text):
    """An attribute value as a number (fmpy keeps the XML text: "0" and "0.0" are the same start)."""
    if text is None:
        return None
    if v.type == "Real":
        return float(text)
    if v.type in ("Integer", "Enumeration"):
        return int(text)
    if v.type == "Boolean":
        return text in ("true", "1")
    return text


def summary(md):
    """What an importer relies on, in comparable form."""
    cs = md.coSimulation
    return {
        "header": (md.fmiVersion, md.modelName, md.guid, md.description, md.author,
                   md.generationTool, md.variableNamingConvention),
        "co-simulation": (cs.modelIdentifier, cs.needsExecutionTool, cs.canHandleVariableCommunicationStepSize,
                          cs.canGetAndSetFMUstate, cs.canSerializeFMUstate),
        "experiment": None if md.defaultExperiment is None else
        (md.defaultExperiment.startTime, md.defaultExperiment.stopTime, md.defaultExperiment.stepSize),
        "variables": [(v.name, v.valueReference, v.type, v.causality, v.variability, v.initial,
                       value(v, v.start), v.unit, value(v, v.min), value(v, v.max), v.description)
                      for v in md.modelVariables],
        "outputs": [(u.variable.name, [d.name for d in u.dependencies or []]) for u in md.outputs],
    }


@pytest.mark.parametrize("fmu, xml", PAIRS, ids=[f.stem for f, _ in PAIRS])
def test_fmpy_reads_our_rewrite_and_finds_the_same_model(fmu, xml):
    assert xml.is_file(), f"{xml} was not written"
    original = fmpy.read_model_description(str(fmu))
    rewritten = fmpy.read_model_description(str(xml))
    assert summary(rewritten) == summary(original)
