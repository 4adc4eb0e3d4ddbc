"""Probes of the FMUs in dist/ that might hang or exhaust memory in a defective build; each runs
in a child process (``tests/conformance/test_probes.py`` starts it with a timeout and a memory
limit) through the bare ctypes host of ``ffi.py``.

    python -m tests.conformance.probes huge-step <fmu> <h>
    python -m tests.conformance.probes resource <fmu> <parameter> <value>

Each prints one JSON line: ``{"status": int, "seconds": float, "messages": [str, ...]}`` with
the status and duration of the probed call (``fmi2DoStep`` from t = 0 over ``h`` after a plain
initialisation; ``fmi2ExitInitializationMode`` after setting the String ``parameter`` to
``value`` before initialisation) and the messages logged at fmi2Discard or above.
"""

from __future__ import annotations

import ctypes as C
import json
import sys
import tempfile
import time
from pathlib import Path

from tests.conformance import ffi

# The parameter that makes a model read its file, where another one selects that.
FILE_MODE = {"reference": ("mode", 2)}


def _finish(inst: ffi.Instance, status: int, seconds: float) -> dict[str, object]:
    messages = [r.message for r in inst.take_log() if r.status >= ffi.DISCARD]
    return {"status": int(status), "seconds": seconds, "messages": messages}


def huge_step(fmu_path: str, h: float, unzip_dir: str) -> dict[str, object]:
    fmu = ffi.unpack(fmu_path, unzip_dir)
    inst = ffi.Instance(ffi.Library(fmu), b"probe")
    assert inst.c, inst.take_log()
    lib = inst.lib
    assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) == ffi.OK, inst.take_log()
    assert lib.fmi2EnterInitializationMode(inst.c) == ffi.OK, inst.take_log()
    assert lib.fmi2ExitInitializationMode(inst.c) == ffi.OK, inst.take_log()
    inst.take_log()
    t0 = time.monotonic()
    st = lib.fmi2DoStep(inst.c, 0.0, h, 1)
    out = _finish(inst, st, time.monotonic() - t0)
    inst.free()
    return out


def resource(fmu_path: str, param: str, value: str, unzip_dir: str) -> dict[str, object]:
    fmu = ffi.unpack(fmu_path, unzip_dir)
    by_name = {v.name: v for v in fmu.variables}
    inst = ffi.Instance(ffi.Library(fmu), b"probe")
    assert inst.c, inst.take_log()
    lib = inst.lib
    assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) == ffi.OK
    if fmu.identifier in FILE_MODE:
        name, mode = FILE_MODE[fmu.identifier]
        assert lib.fmi2SetInteger(inst.c, ffi.vrs([by_name[name].vr]), 1, ffi.ints([mode])) == 0
    text = (C.c_char_p * 1)(value.encode())
    assert lib.fmi2SetString(inst.c, ffi.vrs([by_name[param].vr]), 1, text) == ffi.OK, \
        inst.take_log()
    assert lib.fmi2EnterInitializationMode(inst.c) == ffi.OK, inst.take_log()
    t0 = time.monotonic()
    st = lib.fmi2ExitInitializationMode(inst.c)
    out = _finish(inst, st, time.monotonic() - t0)
    inst.free()
    return out


def main(argv: list[str]) -> int:
    if len(argv) == 3 and argv[0] == "huge-step":
        with tempfile.TemporaryDirectory(prefix="probe-") as d:
            print(json.dumps(huge_step(argv[1], float(argv[2]), d)))
        return 0
    if len(argv) == 4 and argv[0] == "resource":
        with tempfile.TemporaryDirectory(prefix="probe-") as d:
            print(json.dumps(resource(argv[1], argv[2], argv[3], d)))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    sys.exit(main(sys.argv[1:]))
