"""Every shipped binary loads on glibc 2.17 (RHEL 7/8, Ubuntu 20.04, manylinux2014): the highest
GLIBC_x.y symbol version each FMU library and the wheel's extension need is at most 2.17."""

import os
import pathlib
import shutil
import subprocess
import zipfile

import pytest

from conftest import dist_fmus
from elf_glibc import glibc_versions, highest_glibc

BASELINE = (2, 17)


def libraries(archive):
    """(name, bytes) of every .so in a zip archive (an FMU or a wheel)."""
    with zipfile.ZipFile(archive) as z:
        return [(n, z.read(n)) for n in z.namelist() if n.endswith(".so")]


def shown(version):
    return ".".join(map(str, version))


@pytest.mark.parametrize("fmu", dist_fmus(), ids=lambda p: p.stem)
def test_fmu_binaries_need_glibc_2_17_at_most(fmu):
    libs = libraries(fmu)
    assert [n for n, _ in libs] == [f"binaries/linux64/{n}" for n in [libs[0][0].split("/")[-1]]]
    for name, data in libs:
        highest = highest_glibc(data)
        # A reader that finds nothing would pass any binary: every Rust cdylib needs some GLIBC_.
        assert highest is not None, f"{fmu.name}:{name}: no GLIBC version needs found"
        assert highest <= BASELINE, f"{fmu.name}:{name} needs GLIBC_{shown(highest)}"


def test_the_wheel_is_manylinux2014_and_needs_glibc_2_17_at_most():
    wheel = pathlib.Path(os.environ["ACTS_WHEEL"])
    assert "manylinux2014_x86_64" in wheel.name or "manylinux_2_17_x86_64" in wheel.name, wheel.name
    libs = libraries(wheel)
    assert libs, f"{wheel.name} holds no extension module"
    for name, data in libs:
        highest = highest_glibc(data)
        assert highest is not None and highest <= BASELINE, f"{name} needs {highest}"


@pytest.mark.skipif(shutil.which("objdump") is None, reason="binutils' objdump is not installed")
def test_the_reader_agrees_with_objdump(tmp_path):
    """The same versions as `objdump -T` lists (binutils, where present) on the controller's library."""
    (name, data) = libraries(next(f for f in dist_fmus() if f.stem == "SharedController"))[0]
    path = tmp_path / pathlib.Path(name).name
    path.write_bytes(data)
    dump = subprocess.run(["objdump", "-T", path], check=True, capture_output=True, text=True)
    listed = {
        tuple(int(p) for p in word[len("GLIBC_"):].split("."))
        for word in dump.stdout.replace("(", " ").replace(")", " ").split()
        if word.startswith("GLIBC_") and word[len("GLIBC_"):].replace(".", "").isdigit()
    }
    assert glibc_versions(data) == listed
