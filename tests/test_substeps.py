"""The plants' adaptive sub-steps (``adaptive = true``, default tolerance) against their fixed
RK4 sub-steps on every scenario, by the rule of ``python/excavator_fmu/substeps.py``: each
metric within ``max(0.5 %, 2 d)`` of the refined fixed run, ``d`` the fixed reference's own
movement under a finer sub-step and a 1e-12 s longer communication step.

The metrics outside that rule are recorded below, each with its measured difference and the
reason, and each must still be outside it (a record that no longer holds is stale). The
committed reference must be the one the current plants give (``scripts/substep-reference``
rewrites it)."""

from __future__ import annotations

import json
import math

import pytest
from excavator_fmu import substeps

from tests.conformance.test_third_master import fmu_pack_binary
from tests.conftest import REPO, in_ci

REFERENCE = REPO / "results" / "substeps" / "reference.json"

_CHATTER = ("the paper-condition barrier-law trench: its loops chatter at the 0.1 ms sample "
            "and the held bucket pressure and the network estimates part between masters too "
            "(docs/interop.md); any change in the plant's last digits moves them")
_FL_NN = ("seed 004's network-compensated feedback linearisation: its command follows the "
          "plant's state errors of 1e-7 (the default tolerance; the fixed RK4 sub-steps are "
          "accurate to about 1e-12 there); at rel_tol 1e-11 it is back within 1e-3 of the "
          "fixed run")

# (scenario, metric prefix): (largest measured relative difference, reason). Measured with
# the default rel_tol 1e-7 on 25 Dec 2026.
_LOST = ("C3 with the Sec. 5 sensor noise loses the loop (manip001_sine_noise's records, "
         "docs/controllers.md, 'Seed 001 C3'): the metrics of a lost loop follow the sub-steps' "
         "rounding")
RECORDED: dict[tuple[str, str], tuple[float, str]] = {
    ("cyl004_sine_20c_fl_nn", "y.command_"): (0.60, _FL_NN),
    ("cyl004_sine_20c_fl_nn", "y.relative_rmse"): (0.0052, _FL_NN),
    ("cyl004_sine_20c_fl_nn", "y.rmse"): (0.0052, _FL_NN),
    ("cyl004_sine_20c_fl_nn", "y.std_abs_error"): (0.0104, _FL_NN),
    ("swap_cyl004_fl_nn_on_servo_multisine", "y.max_abs_error"): (0.0126, _FL_NN),
    ("excavator000_trench_paper_pose2_tlblf", "p_back_bucket."): (0.28, _CHATTER),
    ("excavator000_trench_paper_pose2_tlblf", "q_stick"): (0.0068, _CHATTER),
    ("excavator000_trench_paper_pose2_tsblf", "q_boom"): (0.023, _CHATTER),
    ("excavator000_trench_paper_tlblf", "f1_bucket.overshoot"): (math.inf, _CHATTER),
    ("excavator000_trench_paper_tlblf", "p_back_bucket."): (0.44, _CHATTER),
    ("excavator000_trench_paper_tlblf", "q_stick_transient.overshoot"): (0.0091, _CHATTER),
    ("excavator000_trench_paper_tsblf", "f1_"): (math.inf, _CHATTER),
    ("excavator000_trench_paper_tsblf", "q_boom"): (0.013, _CHATTER),
    ("excavator000_trench_paper_tsblf", "q_bucket_transient.command_reversals"): (0.0087,
                                                                                 _CHATTER),
    ("manip001_rig_ac", "q2.mean_abs_error"): (0.0079, _LOST),
    ("manip001_rig_ac", "q2.std_error"): (0.0067, _LOST),
    ("manip001_rig_ac_frozen", "q1.error_range"): (0.022, _LOST),
    ("excavator000_trench_tsblf_nominal", "q_bucket_transient.command_variation"): (
        0.0051, ("the rig TSBLF on the nominal plant: its valve commands' variation in the "
                 "transient moves 0.50 % against the 0.5 % floor (the boom's transient "
                 "reversals move 50 % under the finer fixed sub-step)")),
}

pytestmark = pytest.mark.fmu


def _binary():
    binary = fmu_pack_binary()
    if not binary.exists():
        if in_ci():
            pytest.fail(f"{binary} is missing (scripts/build-fmus builds it)")
        pytest.skip(f"{binary} not built")
    return binary


@pytest.fixture(scope="module")
def reference() -> dict:
    return json.loads(REFERENCE.read_text())


@pytest.fixture(scope="module")
def adaptive(reference: dict) -> dict:
    """A fresh adaptive run of every scenario at the default tolerance."""
    return substeps.run(_binary(), sorted(reference["fixed"]), ["plant.adaptive=true"])


def _recorded(sid: str, metric: str) -> tuple[float, str] | None:
    for (s, prefix), rec in RECORDED.items():
        if s == sid and metric.startswith(prefix):
            return rec
    return None


def test_the_committed_reference_is_the_current_plants(reference: dict) -> None:
    fresh = substeps.run(_binary(), sorted(reference["fixed"]), ["plant.adaptive=false"])
    assert sorted(fresh) == sorted(substeps.scenarios(REPO)), "a scenario is missing"
    stale = [f"{sid} {axis}.{name}" for sid, axes in fresh.items()
             for axis, metrics in axes.items() for name, v in metrics.items()
             if substeps.relative(v, reference["fixed"][sid][axis][name]) > 1e-12]
    assert not stale, f"run scripts/substep-reference: {stale[:10]}"


def test_adaptive_sub_steps_agree_with_the_fixed_reference(reference: dict,
                                                           adaptive: dict) -> None:
    misses = substeps.misses(reference, adaptive)
    unrecorded = [m for m in misses if _recorded(m[0], m[1]) is None]
    assert not unrecorded, "\n".join(f"{s} {k}: {r:.3g} > {a:.3g}" for s, k, r, a in unrecorded)
    over = [(s, k, r) for s, k, r, _ in misses
            if (rec := _recorded(s, k)) is not None and r > 1.5 * rec[0]]
    assert not over, f"recorded differences grew by more than half: {over}"
    still = {(s, p) for (s, p) in RECORDED
             if any(m[0] == s and m[1].startswith(p) for m in misses)}
    assert still == set(RECORDED), f"stale records: {set(RECORDED) - still}"


def test_the_page_is_generated_from_the_reference(reference: dict) -> None:
    doc = (REPO / substeps.DOC).read_text()
    assert substeps.block(reference) in doc, "docs/numerics.md is stale: run scripts/substep-reference"
    assert substeps.rewrite(doc, reference) == doc


def test_the_committed_adaptive_run_is_the_current_one(reference: dict, adaptive: dict) -> None:
    stale = [f"{sid} {axis}.{name}" for sid, axes in adaptive.items()
             for axis, metrics in axes.items() for name, v in metrics.items()
             if substeps.relative(v, reference["adaptive"][sid][axis][name]) > 1e-12]
    assert not stale, f"run scripts/substep-reference: {stale[:10]}"


def test_the_rule_can_fail(reference: dict) -> None:
    """The comparison sees a 1 % change of one metric that the reference holds steady."""
    sid = "servo_sine_pid"
    moved = json.loads(json.dumps(reference["refined"]))
    moved[sid]["y"]["mean_abs_error"] *= 1.01
    assert (sid, "y.mean_abs_error") in {(s, k) for s, k, _, _ in
                                         substeps.misses(reference, moved)}
    assert not [m for m in substeps.misses(reference, reference["refined"])]
