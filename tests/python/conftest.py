"""Shared pieces of the pytest suite: where `cargo xtask test` put the FMUs under test.

The suite tests the real packaged FMUs, so it refuses to run without them: ACTS_DIST must name a
directory holding at least one .fmu (set by `cargo xtask test`, which runs `cargo xtask dist` first).
"""

import os
import pathlib
import sys

# simulate.py and fmi2.py sit beside the tests.
sys.path.insert(0, str(pathlib.Path(__file__).parent))


def env_path(variable, is_kind, kind, make):
    """The path in environment variable `variable`; raises unless it is set and `is_kind` holds."""
    value = os.environ.get(variable)
    if not value:
        raise RuntimeError(f"{variable} is not set: run the suite through `cargo xtask test`")
    path = pathlib.Path(value)
    if not is_kind(path):
        raise RuntimeError(f"{variable}={value} is not a {kind}: {make}")
    return path


def dist_fmus():
    """Every FMU in ACTS_DIST, sorted; raises (failing collection) when there is none."""
    path = env_path("ACTS_DIST", pathlib.Path.is_dir, "directory", "run `cargo xtask dist`")
    dist = str(path)
    fmus = sorted(path.glob("*.fmu"))
    if not fmus:
        raise RuntimeError(f"ACTS_DIST={dist} holds no .fmu: run `cargo xtask dist`")
    return fmus


def dist_fmu(model_name):
    """The FMU called `<model_name>.fmu` in ACTS_DIST; raises when it is missing."""
    for fmu in dist_fmus():
        if fmu.stem == model_name:
            return fmu
    raise RuntimeError(f"{model_name}.fmu is not in ACTS_DIST={os.environ.get('ACTS_DIST')}")
