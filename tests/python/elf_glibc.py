"""The glibc symbol versions an ELF shared library asks for, read from its .gnu.version_r section
(the Verneed entries the dynamic loader checks), with no tool beyond Python's struct module.

    highest_glibc(data) -> (2, 17)   # the highest GLIBC_x.y the library needs
"""

import re
import struct

SHT_GNU_VERNEED = 0x6FFFFFFE
GLIBC = re.compile(r"^GLIBC_(\d+(?:\.\d+)*)$")


def needed_versions(data):
    """{library: [version names]} of the Verneed entries of a 64-bit little-endian ELF image."""
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise ValueError("not a 64-bit little-endian ELF file")
    (shoff,) = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    sections = [
        struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)
    ]
    found = {}
    for _name, kind, _flags, _addr, offset, _size, link, info, _align, _entsize in sections:
        if kind != SHT_GNU_VERNEED:
            continue
        strings = sections[link][4]

        def text(at):
            end = data.index(b"\0", strings + at)
            return data[strings + at : end].decode()

        entry = offset
        for _ in range(info):  # sh_info: the number of Verneed entries
            _version, count, file, aux, next_entry = struct.unpack_from("<HHIII", data, entry)
            names = found.setdefault(text(file), [])
            at = entry + aux
            for _ in range(count):
                _hash, _flags, _other, name, next_aux = struct.unpack_from("<IHHII", data, at)
                names.append(text(name))
                at += next_aux
            entry += next_entry
    return found


def glibc_versions(data):
    """Every GLIBC_x.y the library needs, as tuples of ints."""
    versions = set()
    for names in needed_versions(data).values():
        for n in names:
            m = GLIBC.match(n)
            if m:
                versions.add(tuple(int(p) for p in m.group(1).split(".")))
    return versions


def highest_glibc(data):
    """The highest GLIBC version the library needs, e.g. (2, 17); None if it needs none."""
    versions = glibc_versions(data)
    return max(versions) if versions else None
