"""The first closed loop: the seed-002 sine scenario in both masters.

- The harness's own fixed-step master on fmpy (coupling order from the sidecar: controller,
  plant, reference, each given the outputs of the components before it at t_k).
- libcosim, loading the same SSP file.

Both must hold the scenario's bands, and their metrics must agree within ``AGREEMENT`` (relative).
libcosim passes every connection after all components have stepped (Jacobi), so the controller
sees the plant one step later than in the harness master: that lag is the whole difference.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import SCENARIO
from tests.harness import cosim, master, metrics
from tests.harness.result import SimResult
from tests.harness.scenario import Scenario, load_scenario
from tests.harness.ssp import SystemStructure, consistency_problems, extracted_ssp

pytestmark = pytest.mark.fmu

# Relative agreement of max|e|, mean|e| and RMSE between the two masters. The one-step (1 ms)
# extra loop delay of a Jacobi master on a PID loop at 2.5 Hz changes the error by a few per
# cent; 15 % leaves room for that and would still catch a master that loses a connection,
# a parameter or the coupling order (those change the error by far more; see the test below).
AGREEMENT = 0.15
COMPARED = ("max_abs_error", "mean_abs_error", "rmse")


@pytest.fixture(scope="module")
def scenario(scenario_json: Path) -> Scenario:
    return load_scenario(scenario_json)


@pytest.fixture(scope="module")
def system(scenario: Scenario) -> Iterator[SystemStructure]:
    with extracted_ssp(scenario.ssp) as s:
        yield s


@pytest.fixture(scope="module")
def fmpy_run(scenario: Scenario, system: SystemStructure) -> SimResult:
    return master.run(scenario, system, ["controller.u", "plant.p_load"])


@pytest.fixture(scope="module")
def cosim_run(scenario: Scenario, system: SystemStructure) -> SimResult:
    return cosim.run(scenario, system, ["controller.u"])


def test_sidecar_names_the_loop(scenario: Scenario, system: SystemStructure) -> None:
    assert scenario.id == SCENARIO
    assert scenario.seed == "002"
    assert consistency_problems(scenario, system) == []
    assert [a.name for a in scenario.axes] == ["y"]
    assert scenario.bands, "a scenario without bands checks nothing"


def test_fmpy_master_holds_the_bands(scenario: Scenario, fmpy_run: SimResult) -> None:
    m = metrics.compute_metrics(fmpy_run, scenario)
    print(m)
    assert metrics.check_bands(m, scenario.bands) == []


def test_the_loop_really_tracks(scenario: Scenario, fmpy_run: SimResult) -> None:
    """Not only within the bands: the plant follows the sine (correlated, same amplitude),
    the command stays inside the valve's rating, and the pressure inside the supply."""
    ax = scenario.axis("y")
    r, y = fmpy_run[ax.reference], fmpy_run[ax.measured]
    assert np.max(np.abs(r)) == pytest.approx(0.06, rel=1e-3)
    assert np.corrcoef(r, y)[0, 1] > 0.98
    assert np.max(np.abs(y)) == pytest.approx(0.06, rel=0.2)
    u = fmpy_run["controller.u"]
    assert np.all(np.abs(u) <= 10.0) and np.max(np.abs(u)) > 0.5
    assert np.max(np.abs(fmpy_run["plant.p_load"])) < 21e6


def test_plots_show_the_control_input(scenario: Scenario, fmpy_run: SimResult,
                                      tmp_path: Path) -> None:
    from tests.harness import plots

    assert plots.control_signal(scenario, fmpy_run) == "controller.u"
    [png] = plots.plot_all(scenario, fmpy_run, tmp_path)
    assert png.stat().st_size > 10_000


def test_libcosim_holds_the_bands(scenario: Scenario, cosim_run: SimResult) -> None:
    m = metrics.compute_metrics(cosim_run, scenario)
    print(m)
    assert metrics.check_bands(m, scenario.bands) == []


def test_masters_agree(scenario: Scenario, fmpy_run: SimResult, cosim_run: SimResult) -> None:
    assert np.allclose(fmpy_run.time, cosim_run.time, atol=1e-9)
    a = metrics.compute_metrics(fmpy_run, scenario)["y"]
    b = metrics.compute_metrics(cosim_run, scenario)["y"]
    for name in COMPARED:
        assert b[name] == pytest.approx(a[name], rel=AGREEMENT), (name, a[name], b[name])
    # The trajectories themselves agree to a small fraction of the amplitude.
    ax = scenario.axis("y")
    assert np.max(np.abs(fmpy_run[ax.measured] - cosim_run[ax.measured])) < 0.05 * 0.06


def test_agreement_check_can_fail(scenario: Scenario, system: SystemStructure,
                                  fmpy_run: SimResult) -> None:
    """The tolerance is tight enough to see a broken loop: with the PID's proportional gain
    halved the metrics move by more than ``AGREEMENT``."""
    weak = master.run(scenario, system, overrides={"controller": {"kp": 1000.0}})
    a = metrics.compute_metrics(fmpy_run, scenario)["y"]
    b = metrics.compute_metrics(weak, scenario)["y"]
    assert abs(b["max_abs_error"] / a["max_abs_error"] - 1.0) > AGREEMENT


# --- every seed-002 scenario in libcosim ------------------------------------------------------

def _servo_scenarios() -> list[str]:
    from tests.conftest import dist_dir

    return sorted(p.stem for p in dist_dir().glob("servo_*.json")
                  if not p.name.endswith(".family.json"))


LIBCOSIM_EXPECTED_FAILURES = {
    "servo_sine_ac": "with libcosim's extra step of delay the AC's spread of |e| is 1.177 mm "
                     "against Table 2's 1.162 (max and mean hold; all three hold in the "
                     "harness master)",
    "servo_multisine_ac": "the AC with the paper's gains misses Table 3's mean and spread in any "
                          "master",
}


@pytest.mark.parametrize("scenario_id", _servo_scenarios() or ["none"])
def test_every_servo_scenario_holds_its_bands_in_libcosim(dist: Path, scenario_id: str) -> None:
    """libcosim is a Jacobi master: the scenario's ``jacobi_parameters`` (the model-based
    controllers' ``t_delay = h``) are applied, the bands are the same as in the harness."""
    assert scenario_id != "none", "no seed-002 scenario in dist/"
    sc = load_scenario(dist / f"{scenario_id}.json")
    with extracted_ssp(sc.ssp) as system:
        res = cosim.run(sc, system)
    failures = metrics.check_bands(metrics.compute_metrics(res, sc), sc.bands)
    reason = LIBCOSIM_EXPECTED_FAILURES.get(scenario_id)
    if reason is not None:
        assert failures, f"XPASS: remove the expected failure ({reason})"
        pytest.xfail(reason)
    assert failures == []


# --- the seed-000 trench in libcosim -------------------------------------------------------------

TRENCH = "excavator000_trench_tsblf"
TRENCH_JACOBI = ("libcosim's extra step of loop delay (a Jacobi master) leaves the TSBLF's narrow "
                 "margin: the transient agrees with the harness master, then the boom and stick "
                 "oscillate and leave F1 from about 2.5 s (2570 / 2287 / 138 samples outside). "
                 "The controller's valve-lag compensation has the same margin in the Rust tests "
                 "(tau_close 5 ms and 15 ms both leave F1), and a delay compensation would have "
                 "to predict the plant one step ahead")


@pytest.fixture(scope="module")
def trench_runs(dist: Path) -> tuple[Scenario, SimResult, SimResult]:
    sc = load_scenario(dist / f"{TRENCH}.json")
    with extracted_ssp(sc.ssp) as system:
        return sc, master.run(sc, system), cosim.run(sc, system)


def test_trench_transient_agrees_in_both_masters(
        trench_runs: tuple[Scenario, SimResult, SimResult]) -> None:
    """libcosim runs the excavator SSP (three FMUs, 30 connections) and agrees with the harness
    master on every joint's transient within ``AGREEMENT``."""
    sc, ours, theirs = trench_runs
    a, b = metrics.compute_metrics(ours, sc), metrics.compute_metrics(theirs, sc)
    for joint in ("boom", "stick", "bucket"):
        axis = f"q_{joint}_transient"
        for k in COMPARED:
            assert b[axis][k] == pytest.approx(a[axis][k], rel=AGREEMENT), (axis, k)


def test_trench_holds_its_barrier_bands_in_libcosim(
        trench_runs: tuple[Scenario, SimResult, SimResult]) -> None:
    sc, _, theirs = trench_runs
    m = metrics.compute_metrics(theirs, sc)
    failures = metrics.check_bands(m, [b for b in sc.bands if b.metric == "barrier_violations"])
    assert failures, f"XPASS: remove the expected failure ({TRENCH_JACOBI})"
    pytest.xfail(TRENCH_JACOBI)
