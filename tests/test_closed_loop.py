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
from excavator_fmu import checks, cosim, master, metrics
from excavator_fmu.result import SimResult
from excavator_fmu.scenario import Scenario, load_scenario
from excavator_fmu.ssp import SystemStructure, consistency_problems, extracted_ssp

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
    from excavator_fmu import plots

    assert plots.control_signal(scenario, fmpy_run) == "controller.u"
    [png] = plots.plot_all(scenario, fmpy_run, tmp_path)
    assert png.stat().st_size > 10_000


def test_libcosim_holds_the_bands(scenario: Scenario, cosim_run: SimResult) -> None:
    m = metrics.compute_metrics(cosim_run, scenario)
    print(m)
    assert metrics.check_bands(m, scenario.bands) == []
    assert not any(b.expect for b in scenario.bands), "the PID's bands hold in both masters"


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


def _bands_as_recorded(sc: Scenario, res: SimResult, which: str) -> list[checks.Verdict]:
    """Every band of ``sc`` judged against its record for master ``which``."""
    return checks.verdicts(checks.scenario_checks(sc, metrics.compute_metrics(res, sc)), which)


@pytest.mark.parametrize("scenario_id", _servo_scenarios() or ["none"])
def test_every_servo_scenario_holds_its_bands_in_libcosim(dist: Path, scenario_id: str) -> None:
    """libcosim is a Jacobi master: the scenario's ``jacobi_parameters`` (the model-based
    controllers' ``t_delay = h``) are applied, the bands are the same as in the harness; each
    band holds or misses exactly as recorded for libcosim (side and figure)."""
    assert scenario_id != "none", "no seed-002 scenario in dist/"
    sc = load_scenario(dist / f"{scenario_id}.json")
    with extracted_ssp(sc.ssp) as system:
        res = cosim.run(sc, system)
    assert checks.problems(_bands_as_recorded(sc, res, "libcosim")) == []


# --- the seed-000 trench in libcosim -------------------------------------------------------------

TRENCH = "excavator000_trench_tsblf"
@pytest.fixture(scope="module")
def trench_runs(dist: Path) -> tuple[Scenario, SimResult, SimResult]:
    sc = load_scenario(dist / f"{TRENCH}.json")
    with extracted_ssp(sc.ssp) as system:
        return sc, master.run(sc, system), cosim.run(sc, system)


def test_trench_agrees_in_both_masters(
        trench_runs: tuple[Scenario, SimResult, SimResult]) -> None:
    """libcosim runs the excavator SSP (three FMUs, 30 connections) and agrees with the harness
    master on every joint, in the transient and the steady phase, within ``AGREEMENT`` (the
    valve-bandwidth rule; with the paper's full cancellation libcosim's run left F1 from about
    2.5 s, docs/seed000.md)."""
    sc, ours, theirs = trench_runs
    a, b = metrics.compute_metrics(ours, sc), metrics.compute_metrics(theirs, sc)
    for joint in ("boom", "stick", "bucket"):
        for axis in (f"q_{joint}", f"q_{joint}_transient", f"q_{joint}_steady"):
            for k in COMPARED:
                assert b[axis][k] == pytest.approx(a[axis][k], rel=AGREEMENT), (axis, k)


def test_trench_bands_are_as_recorded_in_libcosim(
        trench_runs: tuple[Scenario, SimResult, SimResult]) -> None:
    """Exactly the bands recorded for each master miss there, each on its side at its figure,
    and in both masters every barrier and valve-activity band holds."""
    sc, ours, theirs = trench_runs
    for res, name in ((theirs, "libcosim"), (ours, "fmpy")):
        verdicts = _bands_as_recorded(sc, res, name)
        assert checks.problems(verdicts) == []
        assert all(v.check.holds for v in verdicts
                   if v.check.key.endswith(("barrier_violations", "command_reversals"))), name
