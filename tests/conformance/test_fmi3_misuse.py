"""A subset of the misuse matrix and the FMU-state round trips, carried over to the FMI 3.0
functions of every FMU in dist/fmi3/, through the bare ctypes host of ``ffi3`` (no fmpy):
illegal call sequences, unknown value references, NaN inputs, unsupported functions, and
get/set/serialise/deserialise of the FMU state with bit-identical continuations."""

from __future__ import annotations

import ctypes as C
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.conformance.conftest import record
from tests.conformance.ffi3 import ERROR, OK, Fmu3, Instance3, Library3, unpack
from tests.conftest import dist_dir

pytestmark = pytest.mark.fmu

STEPS = 5


def fmi3_fmus() -> list[Path]:
    d = dist_dir() / "fmi3"
    return sorted(d.glob("*.fmu")) if d.is_dir() else []


FMI3_PARAMS: list[Path | None] = [*fmi3_fmus()] or [None]


@pytest.fixture(scope="module", params=FMI3_PARAMS,
                ids=[p.stem if p else "none" for p in FMI3_PARAMS])
def lib(request: pytest.FixtureRequest, dist: Path) -> Iterator[Library3]:
    path = request.param
    assert path is not None, f"no FMUs in {dist / 'fmi3'}"
    fmu = unpack(path)
    yield Library3(fmu)
    shutil.rmtree(fmu.unzip_dir, ignore_errors=True)


def time_vr(fmu: Fmu3) -> int:
    return next(v.vr for v in fmu.variables if v.causality == "independent")


def outputs(fmu: Fmu3) -> list[int]:
    return [v.vr for v in fmu.where("Float64", "output")]


def running(lib: Library3) -> Instance3:
    inst = Instance3(lib)
    assert inst.c, inst.log()
    assert inst.enter() == OK, inst.errors()
    assert inst.exit() == OK, inst.errors()
    return inst


def steps(inst: Instance3, t: float, n: int) -> tuple[float, list[list[str]]]:
    """n steps from t; the Float64 outputs after each, as exact hex strings."""
    h = inst.lib.fmu.step
    out = []
    for _ in range(n):
        status, last = inst.do_step(t, h)
        assert status == OK, inst.errors()
        t += h
        assert last == t
        status, values = inst.get_f64(outputs(inst.lib.fmu))
        assert status == OK
        out.append([v.hex() for v in values])
    return t, out


def test_version_and_token(lib: Library3) -> None:
    assert lib.fmi3GetVersion() == b"3.0"
    bad = Instance3(lib, token="{00000000-0000-0000-0000-000000000000}")
    assert not bad.c
    assert any("instantiation token" in m for m in bad.errors()), bad.log()
    bad.free()


def test_illegal_call_sequences(lib: Library3) -> None:
    inst = Instance3(lib)
    h = lib.fmu.step
    tried = failed = 0
    for label, call in [
        ("doStep before init", lambda: inst.do_step(0.0, h)[0]),
        ("exit before enter", inst.exit),
        ("terminate before init", lambda: int(lib.fmi3Terminate(inst.c))),
    ]:
        tried += 1
        status = call()
        failed += status != ERROR
        assert status == ERROR, label
    assert sum("illegal call sequence" in m for m in inst.errors()) >= 3, inst.log()
    assert inst.enter() == OK and inst.exit() == OK, inst.errors()
    assert int(lib.fmi3EnterEventMode(inst.c)) == ERROR
    assert any("not supported" in m for m in inst.errors())
    assert int(lib.fmi3Terminate(inst.c)) == OK
    assert inst.do_step(0.0, h)[0] == ERROR
    assert int(lib.fmi3Reset(inst.c)) == OK
    assert inst.enter() == OK and inst.exit() == OK, inst.errors()
    steps(inst, 0.0, 2)
    inst.free()
    record("fmi3 illegal sequences", lib.fmu.identifier, tried, failed)


def test_bad_value_references_and_nan_inputs(lib: Library3) -> None:
    inst = running(lib)
    fmu = lib.fmu
    assert inst.get_f64([10**6])[0] == ERROR
    assert any("unknown value reference 1000000" in m for m in inst.errors())
    assert inst.get_f64([time_vr(fmu)]) == (OK, [0.0])
    assert inst.set_f64([time_vr(fmu)], [1.0]) == ERROR
    for v in fmu.where("Float64", "input"):
        before = inst.get_f64([v.vr])
        assert inst.set_f64([v.vr], [float("nan")]) == ERROR, v.name
        assert inst.get_f64([v.vr]) == before, v.name
    ints = fmu.where("Int32", "output") + fmu.where("Int32", "local")
    if ints:
        # An Int32 variable read through fmi3GetFloat64.
        assert inst.get_f64([ints[0].vr])[0] == ERROR
    t, _ = steps(inst, 0.0, 2)
    assert inst.get_f64([time_vr(fmu)]) == (OK, [t])
    inst.free()


def test_fmu_state_round_trips_bit_for_bit(lib: Library3) -> None:
    inst = running(lib)
    t, _ = steps(inst, 0.0, STEPS)
    state = C.c_void_p()
    assert int(lib.fmi3GetFMUState(inst.c, C.byref(state))) == OK
    t_end, first = steps(inst, t, STEPS)
    assert int(lib.fmi3SetFMUState(inst.c, state)) == OK
    assert inst.get_f64([time_vr(lib.fmu)]) == (OK, [t])
    assert steps(inst, t, STEPS) == (t_end, first)
    size = C.c_size_t()
    assert int(lib.fmi3SerializedFMUStateSize(inst.c, state, C.byref(size))) == OK
    buf = (C.c_uint8 * size.value)()
    assert int(lib.fmi3SerializeFMUState(inst.c, state, buf, size.value)) == OK
    assert bytes(buf[:8]) == b"HXFMUST\0"
    assert int(lib.fmi3FreeFMUState(inst.c, C.byref(state))) == OK
    inst.free()
    # Into a fresh instance, which continues exactly.
    fresh = Instance3(lib)
    assert fresh.c
    restored = C.c_void_p()
    assert int(lib.fmi3DeserializeFMUState(fresh.c, buf, size.value, C.byref(restored))) == OK
    assert int(lib.fmi3SetFMUState(fresh.c, restored)) == OK
    assert steps(fresh, t, STEPS) == (t_end, first)
    # Corrupted bytes are refused.
    bad = (C.c_uint8 * size.value)(*buf)
    bad[size.value // 2] ^= 0x20
    other = C.c_void_p()
    assert int(lib.fmi3DeserializeFMUState(fresh.c, bad, size.value, C.byref(other))) == ERROR
    assert int(lib.fmi3FreeFMUState(fresh.c, C.byref(restored))) == OK
    fresh.free()
    record("fmi3 state round trips", lib.fmu.identifier, 2, 0)
