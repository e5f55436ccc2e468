"""The layout of every FMU archive `cargo xtask dist` wrote: the FMI 2.0 entries, reproducible zip
metadata, and a modelDescription.xml that is byte for byte what the packaged library itself serves."""

import ctypes
import html
import re
import zipfile

import fmpy
import pytest

from conftest import dist_fmus

FMUS = dist_fmus()


@pytest.fixture(params=FMUS, ids=[f.stem for f in FMUS])
def fmu(request):
    return request.param


def test_entries_are_the_fmi_layout_sorted_and_reproducible(fmu):
    md = fmpy.read_model_description(str(fmu))
    identifier = md.coSimulation.modelIdentifier
    with zipfile.ZipFile(fmu) as z:
        infos = z.infolist()
    names = [i.filename for i in infos]
    assert names == sorted(names)
    for required in ("modelDescription.xml", f"binaries/linux64/{identifier}.so", "resources/",
                     "documentation/index.html"):
        assert required in names, required
    assert fmu.name == f"{md.modelName}.fmu"
    for info in infos:
        assert info.date_time == (1980, 1, 1, 0, 0, 0), info.filename
        mode = (info.external_attr >> 16) & 0o777
        if info.is_dir() or info.filename.endswith(".so"):
            assert mode == 0o755, info.filename
        else:
            assert mode == 0o644, info.filename
            assert info.compress_type == zipfile.ZIP_DEFLATED, info.filename


def test_the_description_is_the_one_the_library_serves(fmu, tmp_path):
    md = fmpy.read_model_description(str(fmu))
    with zipfile.ZipFile(fmu) as z:
        packaged = z.read("modelDescription.xml")
        z.extract(f"binaries/linux64/{md.coSimulation.modelIdentifier}.so", tmp_path)
    lib = ctypes.CDLL(str(tmp_path / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"))
    describe = lib.fmiExportModelDescription
    describe.restype = ctypes.c_size_t
    describe.argtypes = [ctypes.c_char_p, ctypes.c_size_t]
    n = describe(None, 0)
    buffer = ctypes.create_string_buffer(n)
    assert describe(buffer, n) == n
    served = buffer.raw
    assert served.endswith(b"\0") and b"\0" not in served[:-1]
    # The archive is the served description stamped with when it was packaged (the commit's time),
    # which the library cannot know; not a byte more or less.
    stamp = re.search(rb' generationDateAndTime="[^"]*"', packaged)
    assert stamp, "the packaged description carries its packaging time"
    assert stamp.group(0) not in served
    assert packaged[: stamp.start()] + packaged[stamp.end() :] + b"\0" == served
    # Too small a buffer is left alone and the needed length still comes back.
    small = ctypes.create_string_buffer(b"x" * 8, 8)
    assert describe(small, 8) == n
    assert small.raw == b"x" * 8


def test_the_documentation_lists_every_variable(fmu):
    md = fmpy.read_model_description(str(fmu))
    with zipfile.ZipFile(fmu) as z:
        page = z.read("documentation/index.html").decode()
    assert page.startswith("<!DOCTYPE html>")
    for v in md.modelVariables:
        assert f"<td>{html.escape(v.name)}</td>" in page, v.name
