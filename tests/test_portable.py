"""The shipped libraries load on old Linux systems and are stripped (docs/interop.md,
"Platforms").

Every ``binaries/linux64/*.so`` inside every FMU in dist/ is read with binutils: no versioned
symbol may need a glibc newer than ``GLIBC_MAX`` (``objdump -T``), and no symbol table or
debug section may be left (``readelf -S``).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.fmu

GLIBC_MAX = (2, 17)


def _tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} (binutils) is not installed")
    return path


def _libraries(fmu: Path, into: Path) -> list[Path]:
    out = []
    with zipfile.ZipFile(fmu) as z:
        for name in z.namelist():
            if name.startswith("binaries/linux64/") and name.endswith(".so"):
                target = into / fmu.stem / Path(name).name
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(z.read(name))
                out.append(target)
    return out


def glibc_versions(lib: Path) -> set[tuple[int, ...]]:
    """The GLIBC_x.y versions ``lib``'s dynamic symbols require."""
    text = subprocess.run([_tool("objdump"), "-T", str(lib)], capture_output=True, text=True,
                          check=True).stdout
    return {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", text)}


def sections(lib: Path) -> set[str]:
    text = subprocess.run([_tool("readelf"), "-S", "--wide", str(lib)], capture_output=True,
                          text=True, check=True).stdout
    return set(re.findall(r"\]\s+(\.\S+)", text))


def test_libraries_need_at_most_glibc_2_17(dist: Path, dist_fmu: Path | None,
                                           tmp_path: Path) -> None:
    assert dist_fmu is not None
    libs = _libraries(dist_fmu, tmp_path)
    assert libs, f"{dist_fmu.name} has no linux64 library"
    for lib in libs:
        versions = glibc_versions(lib)
        assert versions, f"{lib.name}: no GLIBC versioned symbol at all (not linked to glibc?)"
        too_new = sorted(v for v in versions if v > GLIBC_MAX)
        assert too_new == [], (f"{dist_fmu.name}/{lib.name} needs GLIBC "
                               + ", ".join(".".join(map(str, v)) for v in too_new))


def test_libraries_are_stripped(dist: Path, dist_fmu: Path | None, tmp_path: Path) -> None:
    assert dist_fmu is not None
    for lib in _libraries(dist_fmu, tmp_path):
        found = sections(lib)
        assert ".dynsym" in found and ".text" in found, found  # the parse works
        left = sorted(s for s in found if s == ".symtab" or s.startswith(".debug"))
        assert left == [], f"{dist_fmu.name}/{lib.name} is not stripped: {left}"


def test_the_checks_can_fail(tmp_path: Path) -> None:
    """On a library built here without care (the Python interpreter's own libpython or, failing
    that, libc itself) the version parse finds versions above 2.17."""
    import sys
    import sysconfig

    candidates = [Path(sysconfig.get_config_var("LIBDIR") or "") / str(
        sysconfig.get_config_var("LDLIBRARY") or ""), Path(sys.executable)]
    libc = subprocess.run(["ldd", sys.executable], capture_output=True, text=True).stdout
    candidates += [Path(p) for p in re.findall(r"=> (\S*libc\.so\.6)", libc)]
    versions = set()
    for c in candidates:
        if c.is_file():
            versions |= glibc_versions(c)
    assert max(versions) > GLIBC_MAX, versions
