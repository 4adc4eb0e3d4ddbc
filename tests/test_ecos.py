"""A third SSP master: ecos (pip ``ecospy``), running the shipped ``.ssp`` files unmodified,
against libcosim. Both are fixed-step Jacobi masters with the same sample instants, so their
metrics must agree within ``AGREEMENT``; so must the in-process Rust master in its Jacobi
coupling (``fmu-pack run --jacobi``). The harness's own master (Gauss-Seidel) is compared with
libcosim in test_closed_loop.py.

Every scenario in dist/ runs in both. Measured relative differences of max|e|, mean|e| and RMSE
(ecos against libcosim): 1e-14 to 1e-9 for most, 5e-8 and 4e-7 for seed 003, 3e-4 for the
seed-000 SMC trench, 7e-4 for the servo PID on the cylinder's poly reference; the scenarios
that part further are in ``DISAGREE``, each with why and by how much: the test asserts that
they still part, by about that much. ecos adds up its time (t += h), libcosim
counts steps, so the communication points differ by about 1e-13 s; the loops amplify that by
their sensitivity. ``AGREEMENT`` = 1e-3 leaves room for that and is far below what a lost
parameter set does (cyl004_sine_30c_pid without its sets: mean |e| 0.040 m against 0.00033 m;
tested below).
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from excavator_fmu import cosim, ecos, metrics
from excavator_fmu.result import SimResult
from excavator_fmu.scenario import Scenario, load_scenario
from excavator_fmu.ssp import extracted_ssp
from tests.conformance.test_third_master import fmu_pack_binary
from tests.conftest import REPO, dist_dir, in_ci

pytestmark = pytest.mark.fmu

AGREEMENT = 1e-3
TSBLF = "excavator000_trench_tsblf"
COMPARED = ("max_abs_error", "mean_abs_error", "rmse")

# The scenarios whose ecos run does not agree with libcosim's, and why. Measured worst relative
# difference of max|e|, mean|e| or RMSE over the axes, ecos against libcosim. The other
# scenarios agree within 1e-7, except the seed-003 PID (4e-7), the seed-000 SMC trench
# (3e-4, nominal and not) and the servo-PID-on-cylinder swap on the poly reference (7e-4).
BLF_TRENCH = ("under the paper condition (static valves, 0.1 ms) the barrier laws' stick and "
              "bucket commands chatter at the sample (hundreds of reversals per second, "
              "docs/seed000.md) and the held bucket chamber's pressure follows the chatter: "
              "what parts between the two masters is that pressure (p_back_bucket, up to 65 % "
              "for the TSBLF) and the bucket's network estimate; the joints agree to 2e-4 rad "
              "(measured on excavator000_trench_paper_tsblf and _pose2_tlblf)")
RULE_TRENCH = ("under the valve-bandwidth rule the rig TSBLF's joints agree between the two "
               "masters to 2e-6 rad over the whole run, but its estimate of the boom's force "
               "rate (axis f2_boom) integrates the force error and parts by 0.1-0.3 % (cause "
               "not found out; see test_rig_tsblf_trench_joints_agree_over_the_whole_run)")
# (reason, measured worst relative difference). A scenario here must still part, by about its
# recorded figure (within a factor FACTOR: the parting is an amplified last-bit difference,
# so its size is known to an order of magnitude, not to a digit).
C3_LOST = ("seed 001's C3 loses the loop in a Jacobi master (one step of delay on every "
           "connection: on the disturbed sines mean |e| 0.19 / 0.49 rad in libcosim, measured "
           "after its retraining) and with the Sec. 5 sensor noise (docs/controllers.md, 'Seed "
           "001 C3'); lost loops part between masters")
DISAGREE: dict[str, tuple[str, float]] = {
    "manip001_dist_ac": (C3_LOST, 0.0043),
    "manip001_rig_ac": (C3_LOST, 0.024),
    # The rig trench under the valve-bandwidth rule (issue 20): the TLBLF and SMC agree; the
    # TSBLF's network estimate of the boom's force rate parts by a few 1e-3 (measured after the
    # rule, which made the runs agree to 2e-6 rad on every joint).
    "excavator000_trench_tsblf": (RULE_TRENCH, 0.0027),
    "excavator000_trench_tsblf_nominal": (RULE_TRENCH, 0.0011),
    "excavator000_trench_ssa_tsblf": (RULE_TRENCH, 0.0015),
    # The paper-condition trench (static valves, 0.1 ms), both start poses: measured once
    # after the families of issue 20 were added; which axes part, measured again with the
    # valve-bandwidth rule (inactive there).
    "excavator000_trench_paper_tlblf": (BLF_TRENCH, 0.0015),
    "excavator000_trench_paper_tsblf": (BLF_TRENCH, 0.65),
    "excavator000_trench_paper_pose2_tlblf": (BLF_TRENCH, 0.098),
    "excavator000_trench_paper_pose2_tsblf": (BLF_TRENCH, 0.10),
}
FACTOR = 3.0

# The in-process Rust master in Jacobi coupling (``fmu-pack run --jacobi``: t = start + k h, the
# scenario's jacobi_parameters), a third Jacobi master, against libcosim on every scenario,
# within AGREEMENT; the same loops part as between ecos and libcosim. Measured worst relative
# difference, as above.
IN_PROCESS_DISAGREE: dict[str, tuple[str, float]] = {
    "manip001_dist_ac": (C3_LOST, 0.0065),
    "manip001_rig_ac": (C3_LOST, 0.0039),
    "excavator000_trench_tsblf_nominal": (RULE_TRENCH, 0.0013),
    "excavator000_trench_ssa_tsblf": (RULE_TRENCH, 0.0013),
    "excavator000_trench_paper_tlblf": (BLF_TRENCH, 0.0065),
    "excavator000_trench_paper_tsblf": (BLF_TRENCH, 0.48),
    "excavator000_trench_paper_pose2_tlblf": (BLF_TRENCH, 0.067),
    "excavator000_trench_paper_pose2_tsblf": (BLF_TRENCH, 0.071),
}
# libcosim's metrics per scenario, kept by _runs for the in-process comparison (one libcosim
# run per scenario for both tests).
_LIBCOSIM: dict[str, dict[str, dict[str, float]]] = {}


def _scenario_ids() -> list[str | None]:
    """Every scenario in dist/."""
    ids = sorted(p.name[: -len(".json")] for p in dist_dir().glob("*.json")
                 if not p.name.endswith(".family.json")) if dist_dir().is_dir() else []
    return ids or [None]


def _runs(dist: Path, scenario_id: str) -> tuple[Scenario, SimResult, SimResult]:
    sc = load_scenario(dist / f"{scenario_id}.json")
    with extracted_ssp(sc.ssp) as system:
        a, b = cosim.run(sc, system), ecos.run(sc, system)
    _LIBCOSIM[scenario_id] = metrics.compute_metrics(a, sc)
    return sc, a, b


def _libcosim_metrics(dist: Path, scenario_id: str) -> dict[str, dict[str, float]]:
    if scenario_id not in _LIBCOSIM:
        sc = load_scenario(dist / f"{scenario_id}.json")
        with extracted_ssp(sc.ssp) as system:
            _LIBCOSIM[scenario_id] = metrics.compute_metrics(cosim.run(sc, system), sc)
    return _LIBCOSIM[scenario_id]


def _differences(sc: Scenario, a: SimResult, b: SimResult,
                 axes: list[str] | None = None) -> dict[str, tuple[float, float, float]]:
    """{axis.metric: (libcosim, ecos, relative difference)}."""
    ma, mb = metrics.compute_metrics(a, sc), metrics.compute_metrics(b, sc)
    return {f"{ax}.{name}": (ma[ax][name], mb[ax][name],
                             abs(mb[ax][name] - ma[ax][name]) / abs(ma[ax][name]))
            for ax in axes or list(ma) for name in COMPARED}


def _disagreements(sc: Scenario, a: SimResult, b: SimResult,
                   axes: list[str] | None = None) -> list[str]:
    return [f"{k}: libcosim {x:.6g}, ecos {y:.6g}"
            for k, (x, y, d) in _differences(sc, a, b, axes).items()
            if not d <= AGREEMENT]


def _parts_as_recorded(scenario_id: str, worst: float, record: tuple[str, float]) -> None:
    """A recorded disagreement still parts, by its figure within FACTOR."""
    reason, recorded = record
    assert worst > AGREEMENT, f"{scenario_id} agrees now ({worst:.3g}): remove it ({reason})"
    assert recorded / FACTOR <= worst <= recorded * FACTOR, \
        f"{scenario_id} parts by {worst:.3g}, recorded {recorded:g} ({reason})"


def test_ecos_loads():
    ecos.load()
    assert ecos.version() == "0.7.2"


@pytest.mark.parametrize("scenario_id", _scenario_ids())
def test_ecos_agrees_with_libcosim(dist: Path, scenario_id: str | None) -> None:
    """Every scenario agrees within AGREEMENT, except those in DISAGREE, which must still part
    by about their recorded figure (the test fails when one starts to agree, or moves)."""
    assert scenario_id is not None
    sc, a, b = _runs(dist, scenario_id)
    assert len(a.time) == len(b.time) == sc.n_steps + 1
    assert np.max(np.abs(a.time - b.time)) < 1e-9
    if scenario_id not in DISAGREE:
        assert _disagreements(sc, a, b) == []
        return
    _parts_as_recorded(scenario_id, max(d for _, _, d in _differences(sc, a, b).values()),
                       DISAGREE[scenario_id])


@pytest.mark.parametrize("scenario_id", _scenario_ids())
def test_the_in_process_jacobi_master_agrees_with_libcosim(dist: Path,
                                                           scenario_id: str | None) -> None:
    """``fmu-pack run --jacobi`` (the models in-process, no FMU, libcosim's coupling) against
    libcosim's run of the shipped SSP: within AGREEMENT, except IN_PROCESS_DISAGREE, which must
    still part by about its figure."""
    assert scenario_id is not None
    binary = fmu_pack_binary()
    if not binary.is_file():
        if in_ci():
            pytest.fail(f"{binary} is missing: scripts/build-fmus builds it")
        pytest.skip(f"{binary} is missing: run scripts/build-fmus")
    ma = _libcosim_metrics(dist, scenario_id)
    proc = subprocess.run([str(binary), "run", scenario_id, "--jacobi"], cwd=REPO,
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    mb: dict[str, Any] = json.loads(proc.stdout)[scenario_id]["metrics"]
    diffs = {f"{ax}.{k}": abs(float(mb[ax][k]) - ma[ax][k]) / abs(ma[ax][k])
             for ax in ma for k in COMPARED}
    worst = max(diffs.values())
    if scenario_id not in IN_PROCESS_DISAGREE:
        assert worst <= AGREEMENT, {k: d for k, d in diffs.items() if not d <= AGREEMENT}
        return
    _parts_as_recorded(scenario_id, worst, IN_PROCESS_DISAGREE[scenario_id])


def test_ecos_without_the_parameter_set_disagrees(dist: Path) -> None:
    """The agreement check sees a master that applies no parameter set (ecos's default when it
    is not told a set name; what it did when each component's set had its own name)."""
    sc = load_scenario(dist / "cyl004_sine_30c_pid.json")
    with extracted_ssp(sc.ssp) as system:
        a = cosim.run(sc, system)
        with pytest.raises(ecos.EcosError, match="did not apply parameters"):
            ecos.run(sc, system, parameter_set="plant")
        # Read back nothing (no set named): the run itself shows the lost parameters.
        b = ecos.run(sc, system, parameter_set=None)
    assert _disagreements(sc, a, b)
    mean = metrics.compute_metrics(b, sc)["y"]["mean_abs_error"]
    assert mean > 10 * metrics.compute_metrics(a, sc)["y"]["mean_abs_error"]


def test_rig_tsblf_trench_joints_agree_over_the_whole_run(dist: Path) -> None:
    """The main job's scenario, the rig TSBLF trench under the valve-bandwidth rule: ecos and
    libcosim agree on every joint to 1e-5 rad at every communication point, the steady phase
    included (with the paper's full cancellation libcosim's run grew an oscillation from about
    1.5 s and left F1, and ecos's did not; docs/seed000.md)."""
    sc, a, b = _runs(dist, TSBLF)
    joints = [ax.measured for ax in sc.axes if ax.name in ("q_boom", "q_stick", "q_bucket")]
    assert len(joints) == 3
    for q in joints:
        assert np.max(np.abs(a[q] - b[q])) < 1e-5, q
    steady = [ax.name for ax in sc.axes if ax.name.endswith("_steady")]
    assert len(steady) == 3 and _disagreements(sc, a, b, steady) == []
