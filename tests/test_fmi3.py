"""The FMI 3.0 FMUs in dist/fmi3/ through fmpy: every one validates and simulates, its outputs
are bit-identical to its FMI 2.0 twin's in dist/, and every scenario of dist/, stepped by a small
in-test master for its first communication steps, gives bit-identical signals with the FMI 3.0
and the FMI 2.0 FMUs (the harness master itself with FMI 3.0: tests/test_fmi3_harness.py)."""

from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.model_description import ModelDescription
from fmpy.validation import validate_fmu

from tests.conftest import dist_dir, require

pytestmark = pytest.mark.fmu

STEPS = 20  # communication steps of each open-loop simulation


def fmi3_fmus() -> list[Path]:
    d = dist_dir() / "fmi3"
    return sorted(d.glob("*.fmu")) if d.is_dir() else []


def test_every_fmu_has_an_fmi3_twin(dist: Path) -> None:
    fmi2 = sorted(p.name for p in dist.glob("*.fmu"))
    fmi3 = sorted(p.name for p in require(dist / "fmi3").glob("*.fmu"))
    assert fmi2 and fmi3 == fmi2


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def differing_columns(r2: np.ndarray, r3: np.ndarray) -> list[str]:
    """Names of the columns of two fmpy results whose values differ in any bit."""
    assert r2.dtype.names == r3.dtype.names
    return [n for n in r2.dtype.names or () if not same_bits(r2[n], r3[n])]


def test_differing_columns_sees_one_ulp() -> None:
    a = np.array([(0.0, 1.0)], dtype=[("time", "f8"), ("y", "f8")])
    b = a.copy()
    assert differing_columns(a, b) == []
    b["y"][0] = np.nextafter(1.0, 2.0)
    assert differing_columns(a, b) == ["y"]


FMI3_PARAMS: list[Path | None] = [*fmi3_fmus()] or [None]


@pytest.mark.parametrize("fmu3", FMI3_PARAMS, ids=[p.stem if p else "none" for p in FMI3_PARAMS])
def test_validates_and_simulates_like_fmi2(dist: Path, fmu3: Path | None) -> None:
    assert fmu3 is not None, "no FMUs in dist/fmi3"
    problems = validate_fmu(str(fmu3))
    assert problems == [], f"{fmu3.name}: " + "; ".join(problems)
    md = read_model_description(str(fmu3))
    assert md.fmiVersion == "3.0"
    twin = require(dist / fmu3.name)
    assert md.guid == read_model_description(str(twin)).guid
    de = md.defaultExperiment
    h = float(de.stepSize)
    start = float(de.startTime or 0.0)
    kwargs = {"start_time": start, "stop_time": start + STEPS * h, "step_size": h,
              "output_interval": h, "fmi_type": "CoSimulation"}
    r3 = simulate_fmu(str(fmu3), **kwargs)
    r2 = simulate_fmu(str(twin), **kwargs)
    assert len(r3) == STEPS + 1
    assert differing_columns(r2, r3) == []


# --- a closed loop, FMI 3.0 against FMI 2.0 ---------------------------------------------------

CLOSED_LOOP_STEPS = 300  # communication steps of each scenario, from its start


def scenario_ids() -> list[str]:
    """Every scenario in dist/ (a ``<id>.json`` with components and connections)."""
    d = dist_dir()
    ids = []
    for p in sorted(d.glob("*.json")) if d.is_dir() else []:
        data = json.loads(p.read_text())
        if "fmus" in data and "connections" in data:
            ids.append(data["id"])
    return ids


class Component:
    """One FMU of a scenario through fmpy, FMI 2.0 or 3.0, with typed set and Float64 get."""

    def __init__(self, name: str, fmu: Path, version: int, start: float) -> None:
        self.dir = extract(str(fmu), tempfile.mkdtemp(prefix=f"fmu{version}-{name}-"))
        self.md: ModelDescription = read_model_description(self.dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.kind = {v.name: v.type for v in self.md.modelVariables}
        args = {"guid": self.md.guid, "unzipDirectory": self.dir, "instanceName": name,
                "modelIdentifier": self.md.coSimulation.modelIdentifier}
        self.version = version
        if version == 3:
            self.slave: FMU2Slave | FMU3Slave = FMU3Slave(**args)
            self.slave.instantiate()
            self.slave.enterInitializationMode(startTime=start)
        else:
            self.slave = FMU2Slave(**args)
            self.slave.instantiate()
            self.slave.setupExperiment(startTime=start)
            self.slave.enterInitializationMode()

    def set(self, name: str, value: float | str) -> None:
        vr, kind, s = [self.vr[name]], self.kind[name], self.slave
        if kind in ("Real", "Float64"):
            (s.setFloat64 if self.version == 3 else s.setReal)(vr, [float(value)])
        elif kind in ("Integer", "Int32"):
            (s.setInt32 if self.version == 3 else s.setInteger)(vr, [int(value)])
        elif kind == "Boolean":
            s.setBoolean(vr, [bool(value)])
        elif kind == "String":
            s.setString(vr, [str(value)])
        else:
            raise AssertionError(f"{name}: {kind} parameters are not used here")

    def get(self, name: str) -> float:
        s = self.slave
        get = s.getFloat64 if self.version == 3 else s.getReal
        return float(get([self.vr[name]])[0])

    def step(self, t: float, h: float) -> None:
        self.slave.doStep(t, h)

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run_scenario(sc: dict, dist: Path, version: int, steps: int) -> np.ndarray:
    """Gauss-Seidel in the scenario's coupling order, every connected source value recorded
    after each of ``steps`` communication steps."""
    folder = dist / "fmi3" if version == 3 else dist
    start, h = float(sc["start_time"]), float(sc["step"])
    comps = {n: Component(n, require(folder / f), version, start) for n, f in sc["fmus"].items()}
    try:
        for comp, values in sc["parameters"].items():
            for name, value in values.items():
                comps[comp].set(name, value)
        for c in comps.values():
            c.slave.exitInitializationMode()
        links = [(s.split(".", 1), t.split(".", 1)) for s, t in sc["connections"]]
        rows = []
        t = start
        for _ in range(steps):
            for name in sc["coupling_order"]:
                for (sc_, sv), (tc, tv) in links:
                    if tc == name:
                        comps[tc].set(tv, comps[sc_].get(sv))
                comps[name].step(t, h)
            t += h
            rows.append([comps[c].get(v) for (c, v), _ in links])
        return np.array(rows)
    finally:
        for c in comps.values():
            c.close()


def test_every_scenario_is_found(dist: Path) -> None:
    assert len(scenario_ids()) >= 2 and "servo_sine_pid" in scenario_ids()


@pytest.mark.parametrize("sid", scenario_ids() or ["none"])
def test_closed_loop_is_bit_identical_to_fmi2(dist: Path, sid: str) -> None:
    sc = json.loads(require(dist / f"{sid}.json").read_text())
    fmi2 = run_scenario(sc, dist, 2, CLOSED_LOOP_STEPS)
    fmi3 = run_scenario(sc, dist, 3, CLOSED_LOOP_STEPS)
    assert fmi2.shape == fmi3.shape == (CLOSED_LOOP_STEPS, len(sc["connections"]))
    # The loop moves (a constant trajectory would compare equal for the wrong reason).
    assert np.all(np.isfinite(fmi2)) and np.ptp(fmi2, axis=0).max() > 0
    assert same_bits(fmi2, fmi3), np.argwhere(fmi2 != fmi3)[:5]


# Whole runs, start to stop time: the same signals, so the same metrics.
FULL_RUNS = ("servo_sine_pid", "boom003_sine_pid")


@pytest.mark.parametrize("sid", FULL_RUNS)
def test_whole_run_is_bit_identical_to_fmi2(dist: Path, sid: str) -> None:
    sc = json.loads(require(dist / f"{sid}.json").read_text())
    steps = round((float(sc["stop_time"]) - float(sc["start_time"])) / float(sc["step"]))
    fmi2 = run_scenario(sc, dist, 2, steps)
    fmi3 = run_scenario(sc, dist, 3, steps)
    assert fmi2.shape[0] == steps > CLOSED_LOOP_STEPS
    assert same_bits(fmi2, fmi3), np.argwhere(fmi2 != fmi3)[:5]
