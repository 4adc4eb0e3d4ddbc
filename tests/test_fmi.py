"""FMI 2.0 behaviour of the FMUs in dist/, through fmpy's FMU2Slave (statuses are read back
from fmpy's exceptions with ``status_of``; fmi2Instantiate is called directly)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import fmpy
from fmpy.validation import validate_fmu
import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error, fmi2OK

from tests.conftest import IDENTIFIERS, PLANT, REPO
from tests.fmi_support import (
    H,
    default_drive,
    drive,
    instance,
    names_variable,
    real_inputs,
    real_outputs,
)
from excavator_fmu.fmu import Instance, LogCollector, UnpackedFmu, status_of

pytestmark = pytest.mark.fmu


@pytest.fixture(scope="module")
def unpacked(fmu_paths: dict[str, Path]) -> Iterator[dict[str, UnpackedFmu]]:
    fmus = {ident: UnpackedFmu(p) for ident, p in fmu_paths.items()}
    yield fmus
    for f in fmus.values():
        f.cleanup()


def error_messages(inst: Instance) -> list[str]:
    return inst.messages(min_status=fmi2Error)


# --- validation --------------------------------------------------------------------------------

def test_expected_fmus_are_built(fmu_paths: dict[str, Path]) -> None:
    assert sorted(fmu_paths) == sorted(IDENTIFIERS)


def test_validate_fmu_reports_no_problem(dist: Path, dist_fmu: Path | None) -> None:
    assert dist_fmu is not None
    problems = validate_fmu(str(dist_fmu))
    assert problems == [], f"{dist_fmu.name}: " + "; ".join(problems)


def test_capability_flags(unpacked: dict[str, UnpackedFmu]) -> None:
    for ident, f in unpacked.items():
        cs = f.md.coSimulation
        assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate, ident
        assert cs.canHandleVariableCommunicationStepSize, ident


# --- illegal call sequences --------------------------------------------------------------------

@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_do_step_before_exit_initialization_mode(unpacked: dict[str, UnpackedFmu],
                                                  ident: str) -> None:
    with instance(unpacked[ident], init=False) as inst:
        assert status_of(lambda: inst.slave.doStep(0.0, H)) == fmi2Error
        inst.setup(0.0)
        assert status_of(lambda: inst.slave.doStep(0.0, H)) == fmi2Error
        inst.enter_init()
        assert status_of(lambda: inst.slave.doStep(0.0, H)) == fmi2Error
        msgs = error_messages(inst)
        assert len(msgs) >= 3 and all("dostep" in m.lower() for m in msgs[-3:]), msgs
        inst.exit_init()
        out = drive(inst, 0, 5)  # usable: steps from t = 0 as if nothing had happened
        assert np.all(np.isfinite(out))


@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_get_real_before_enter_initialization_mode(unpacked: dict[str, UnpackedFmu],
                                                   ident: str) -> None:
    f = unpacked[ident]
    vr = f.var(real_outputs(f)[0]).valueReference
    with instance(f, init=False) as inst:
        assert status_of(lambda: inst.slave.getReal([vr])) == fmi2Error
        assert any("getreal" in m.lower() for m in error_messages(inst)), inst.messages()
        inst.setup(0.0)
        inst.enter_init()
        assert status_of(lambda: inst.slave.getReal([vr])) == fmi2OK
        inst.exit_init()
        assert np.all(np.isfinite(drive(inst, 0, 5)))


def _fixed_real_parameters(f: UnpackedFmu) -> list[str]:
    return [v.name for v in f.md.modelVariables
            if v.causality == "parameter" and v.variability == "fixed" and v.type == "Real"]


def test_set_fixed_parameter_after_initialization(unpacked: dict[str, UnpackedFmu]) -> None:
    tested = 0
    for ident, f in unpacked.items():
        for name in _fixed_real_parameters(f)[:3]:
            with instance(f) as inst:
                before = inst.get(name)
                assert isinstance(before, float)
                st = status_of(lambda: inst.slave.setReal([inst.vr(name)], [before * 1.5 + 1.0]))
                assert st == fmi2Error, f"{ident}.{name}"
                assert any(names_variable(m, name) for m in error_messages(inst)), inst.messages()
                assert inst.get(name) == before  # unchanged
                assert np.all(np.isfinite(drive(inst, 0, 3)))
                tested += 1
    assert tested > 0, "no FMU has a fixed Real parameter"


# --- rejected values ---------------------------------------------------------------------------

@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_nan_input_is_rejected(unpacked: dict[str, UnpackedFmu], ident: str) -> None:
    """NaN into every Real input, after initialisation; a source without inputs (the
    reference generator) gets NaN into every Real parameter in initialisation mode instead."""
    f = unpacked[ident]
    inputs = real_inputs(f)
    params = [v.name for v in f.md.modelVariables
              if v.type == "Real" and v.causality == "parameter"]
    names = inputs or params
    assert names, f"{ident}: nothing to test"
    for name in names:
        with instance(f, init=bool(inputs)) as inst:
            if inputs:
                drive(inst, 0, 2)
            else:
                inst.setup(0.0)
                inst.enter_init()
            before = inst.get(name)
            st = status_of(lambda: inst.slave.setReal([inst.vr(name)], [math.nan]))
            assert st == fmi2Error, f"{ident}.{name}: NaN accepted"
            assert any(names_variable(m, name) for m in error_messages(inst)), \
                f"{ident}.{name}: {inst.messages()}"
            assert inst.get(name) == before
            if not inputs:
                inst.exit_init()
            assert np.all(np.isfinite(drive(inst, 2 if inputs else 0, 3)))


def _out_of_range(v: object) -> float | None:
    lo, hi = getattr(v, "min", None), getattr(v, "max", None)
    if hi is not None and math.isfinite(float(hi)):
        return float(hi) + abs(float(hi)) + 1.0
    if lo is not None and math.isfinite(float(lo)):
        return float(lo) - abs(float(lo)) - 1.0
    return None


def test_out_of_range_parameter_is_rejected(unpacked: dict[str, UnpackedFmu]) -> None:
    tested = []
    for ident, f in unpacked.items():
        for v in f.md.modelVariables:
            if v.causality != "parameter" or v.type not in ("Real", "Integer"):
                continue
            bad = _out_of_range(v)
            if bad is None:
                continue
            value = bad if v.type == "Real" else int(math.floor(bad))
            with instance(f, init=False) as inst:
                setter = inst.slave.setReal if v.type == "Real" else inst.slave.setInteger
                st = status_of(lambda: setter([v.valueReference], [value]))
                if st == fmi2OK:  # accepted at set time: initialisation must refuse it
                    inst.setup(0.0)
                    st = status_of(inst.slave.enterInitializationMode)
                    if st == fmi2OK:
                        st = status_of(inst.slave.exitInitializationMode)
                assert st == fmi2Error, f"{ident}.{v.name} = {value} accepted"
                assert any(names_variable(m, v.name) for m in error_messages(inst)), \
                    f"{ident}.{v.name}: {inst.messages()}"
            tested.append(f"{ident}.{v.name}")
    assert tested, "no parameter declares min or max"


# --- FMU state ---------------------------------------------------------------------------------

@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_get_set_state_round_trip_is_bit_exact(unpacked: dict[str, UnpackedFmu],
                                               ident: str) -> None:
    with instance(unpacked[ident]) as inst:
        drive(inst, 0, 50)
        state = inst.slave.getFMUstate()
        first = drive(inst, 50, 40)
        inst.slave.setFMUstate(state)
        again = drive(inst, 50, 40)
        inst.slave.freeFMUstate(state)
    assert first.tobytes() == again.tobytes()
    assert not np.all(first == first[0]), "outputs do not change: the test would prove nothing"


@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_serialized_state_continues_in_a_fresh_instance(unpacked: dict[str, UnpackedFmu],
                                                        ident: str) -> None:
    f = unpacked[ident]
    with instance(f, "a") as a:
        drive(a, 0, 50)
        state = a.slave.getFMUstate()
        data = a.slave.serializeFMUstate(state)
        a.slave.freeFMUstate(state)
        expected = drive(a, 50, 40)
    assert len(data) > 0
    with instance(f, "b") as b:
        restored = b.slave.deSerializeFMUstate(data)
        b.slave.setFMUstate(restored)
        b.slave.freeFMUstate(restored)
        got = drive(b, 50, 40)
    assert got.tobytes() == expected.tobytes()


@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_damaged_serialized_state_is_an_error_not_a_crash(fmu_paths: dict[str, Path],
                                                          ident: str) -> None:
    other = fmu_paths[PLANT if ident != PLANT else IDENTIFIERS[1]]
    proc = subprocess.run(
        [sys.executable, "-m", "tests.fmi_support", "corrupt-state", str(fmu_paths[ident]),
         str(other)],
        cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"child died ({proc.returncode}): {proc.stderr[-2000:]}"
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    assert res.pop("intact") == fmi2OK
    statuses = {k: v for k, v in res.items() if not k.endswith(":log")}
    assert statuses and all(st == fmi2Error for st in statuses.values()), statuses
    assert all(res[k + ":log"] for k in statuses), "no error message logged: " + str(res)


# --- instances -------------------------------------------------------------------------------

def test_two_instances_run_independently(unpacked: dict[str, UnpackedFmu]) -> None:
    f = unpacked[PLANT]
    base = default_drive(f)
    other = dict(base)
    other["u"] = lambda k: -0.3 * math.cos(0.021 * k)
    with instance(f, "alone_a") as a:
        alone_a = drive(a, 0, 200, base)
    with instance(f, "alone_b") as b:
        alone_b = drive(b, 0, 200, other)
    with instance(f, "a") as a, instance(f, "b") as b:
        rows_a, rows_b = [], []
        for k in range(0, 200, 10):  # interleaved
            rows_a.append(drive(a, k, 10, base))
            rows_b.append(drive(b, k, 10, other))
    assert np.vstack(rows_a).tobytes() == alone_a.tobytes()
    assert np.vstack(rows_b).tobytes() == alone_b.tobytes()
    assert alone_a.tobytes() != alone_b.tobytes()


@pytest.mark.parametrize("ident", IDENTIFIERS)
def test_wrong_guid_returns_null(unpacked: dict[str, UnpackedFmu], ident: str) -> None:
    log = LogCollector()
    inst = Instance(unpacked[ident], "wrong_guid", log)
    try:
        assert inst.instantiate(guid="{00000000-0000-0000-0000-000000000000}") is False
        assert any("guid" in m.lower() for m in log.messages(min_status=fmi2Error)), log.records
        assert inst.instantiate() is True  # the right GUID still works
    finally:
        inst.free()
