"""Controller swap matrix: the pressure adapter inside the cross-family loops, the interface
check, and the matrix of one condition (every controller of both families on the servo sine)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tests.conftest import require
from excavator_fmu import master
from excavator_fmu.scenario import load_scenario
from excavator_fmu.ssp import extracted_ssp
from excavator_fmu.studies import montecarlo, swap


def run_all_outputs(path: Path):
    sc = load_scenario(require(path))
    with extracted_ssp(sc.ssp) as system:
        return sc, master.run(sc, system, master.all_outputs(system))


def test_adapter_splits_the_servo_load_pressure(dist: Path) -> None:
    sc, r = run_all_outputs(dist / "swap_cyl004_pid_on_servo_sine.json")
    p_s = sc.parameters["adapter"]["p_s"]
    pa, pb, pl = r["adapter.pa"], r["adapter.pb"], r["plant.p_load"]
    # The adapter steps before the plant: recorded at t_k+1 it holds the plant's output at t_k
    # (what the controller read at t_k); at t0 both are the initial values.
    assert np.allclose(pa[1:] - pb[1:], pl[:-1], rtol=0, atol=1e-6 * p_s)
    assert abs(pa[0] - pb[0] - pl[0]) < 1e-6 * p_s
    assert np.allclose(pa + pb, p_s, rtol=0, atol=1e-6 * p_s)
    assert np.ptp(pl) > 1e5  # the load pressure does move
    e = r["plant.y"] - r["reference.r"]
    assert np.isfinite(e).all() and np.abs(e).max() < 0.06  # tracks, if loosely


def test_adapter_gives_the_cylinder_load_pressure(dist: Path) -> None:
    sc, r = run_all_outputs(dist / "swap_servo002_pid_on_cyl004_sine_30c.json")
    ratio = sc.parameters["adapter"]["area_ratio"]
    assert 0.3 < ratio < 0.7  # A2/A1 of the differential cylinder
    want = r["plant.p1"] - ratio * r["plant.p2"]
    assert np.allclose(r["adapter.p_load"][1:], want[:-1], rtol=1e-12, atol=1e-3)
    assert np.ptp(want) > 1e5


def test_missing_measurements(dist: Path) -> None:
    assert swap.missing_measurements(dist / "servo002_pid.fmu", dist / "cyl004.fmu") == ["p_load"]
    assert swap.missing_measurements(dist / "cyl004_pid.fmu", dist / "servo002.fmu") == \
        ["p1", "p2"]
    boom_on_servo = swap.missing_measurements(dist / "boom003_pid.fmu", dist / "servo002.fmu")
    assert "theta" in boom_on_servo and "y" not in boom_on_servo
    assert swap.missing_measurements(dist / "cyl004_fl.fmu", dist / "cyl004.fmu") == []


def test_matrix_of_the_servo_sine(dist: Path) -> None:
    pairs = swap.pairings(dist, ["servo_sine"])
    natives = [p for p in pairs if not p.swapped]
    swapped = [p for p in pairs if p.swapped]
    assert {p.controller for p in natives} == {"servo002_pid", "servo002_ac", "servo002_blbac"}
    assert {p.controller for p in swapped} >= {"cyl004_pid", "cyl004_fl"}
    tasks = [montecarlo.Task(str(p.scenario.path), p.scenario.id, 0, {}) for p in pairs]
    rows = montecarlo.run_serial(tasks)
    md = swap.markdown(pairs, rows, dist)
    table = [ln for ln in md.splitlines() if ln.startswith("| ") and "`" in ln]
    assert len(table) == len({p.controller for p in pairs})
    for p, r in zip(pairs, rows):
        assert r["status"] == "ok", r
        line = next(ln for ln in table if ln.startswith(f"| {p.controller} |"))
        shown = f"{r['y.rmse'] * 1e3:.3g} / {r['y.max_abs_error'] * 1e3:.3g}"
        assert f"{'⇄ ' if p.swapped else ''}{shown}" in line and f"`{p.scenario.id}`" in line


def test_swapped_model_based_controller_gets_the_new_plant_data(dist: Path) -> None:
    import fmpy

    sc = load_scenario(require(dist / "swap_cyl004_fl_on_servo_sine.json"))
    plant = {v.name: v.start for v in
             fmpy.read_model_description(str(dist / "servo002.fmu")).modelVariables}
    ctrl = sc.parameters["controller"]
    assert ctrl["m_nom"] == float(plant["m"]) and ctrl["b_nom"] == float(plant["b_visc"])
    assert ctrl["a1"] == ctrl["a2"] == float(plant["area"])
