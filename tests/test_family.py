"""Scenario families: the checks and their recorded expectations on fabricated metrics (each
kind of expectation can fail), the written family files, and every family run in the harness
master with every check as recorded where it is declared (fmu-pack, ``expect`` fields)."""

from __future__ import annotations

import json
import re
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

from excavator_fmu import checks
from excavator_fmu.checks import Check, Expect, judge
from excavator_fmu.family import (
    Family,
    FamilyRun,
    Ordering,
    Ratio,
    family_checks,
    load_family,
    markdown,
    ordering_checks,
    ratio_checks,
    run_family,
)
from excavator_fmu.scenario import Band

REPO = Path(__file__).resolve().parent.parent


def fam(orderings: list[Ordering], ratios: list[Ratio]) -> Family:
    return Family(id="f", seed="002", title="t", scenarios=[], paper_source="p", paper={},
                  orderings=orderings, ratios=ratios)


def metrics(**mean: float) -> dict[str, dict[str, dict[str, float]]]:
    return {s: {"y": {"mean_abs_error": v}} for s, v in mean.items()}


def fail(side: str, value: float, tol: float = 0.05) -> dict[str | None, Expect]:
    return {None: Expect("fail", "a recorded reason", side, value, tol)}


def test_ordering_strictly_ascending() -> None:
    f = fam([Ordering("mean_abs_error", "y", ["a", "b", "c"], "paper")], [])
    [c] = ordering_checks(f, metrics(a=1.0, b=2.0, c=3.0))
    assert c.holds and c.value == pytest.approx(2.0 / 3.0)
    [c] = ordering_checks(f, metrics(a=1.0, b=3.0, c=2.0))
    assert not c.holds and c.side == "above" and c.value == pytest.approx(1.5)
    assert "does not hold" in c.detail and "paper" in c.detail
    [c] = ordering_checks(f, metrics(a=1.0, b=1.0, c=2.0))
    assert not c.holds and c.value == 1.0  # a tie is not "better"
    [c] = ordering_checks(f, metrics(a=0.0, b=0.0, c=2.0))
    assert not c.holds and c.value == 1.0  # 0 against 0 is a tie too
    assert c.key == "ordering:y.mean_abs_error:a<b<c"


def test_ordering_on_the_mean_over_several_axes() -> None:
    """``a+b`` ranks by the mean of the metric over both axes (seed 000's mean over joints)."""
    f = fam([Ordering("error_range", "j1+j2", ["x", "y"], "paper")], [])

    def m(x: tuple[float, float], y: tuple[float, float]) -> dict[str, dict[str, dict[str, float]]]:
        return {s: {"j1": {"error_range": v[0]}, "j2": {"error_range": v[1]}}
                for s, v in (("x", x), ("y", y))}

    # x is worse on j1 but better on the mean
    assert ordering_checks(f, m((3.0, 1.0), (2.5, 2.0)))[0].holds
    assert not ordering_checks(f, m((3.0, 2.0), (2.5, 2.0)))[0].holds


def test_ratio_band() -> None:
    r = Ratio("mean_abs_error", "y", "a", "base", 0.38, (0.25, 0.57), "Table 2")
    f = fam([], [r])
    assert ratio_checks(f, metrics(a=0.4, base=1.0))[0].holds
    [c] = ratio_checks(f, metrics(a=0.6, base=1.0))
    assert not c.holds and c.side == "above"
    assert "0.6" in c.detail and "paper 0.38" in c.detail and "Table 2" in c.detail
    [c] = ratio_checks(f, metrics(a=0.2, base=1.0))
    assert c.side == "below"
    assert not ratio_checks(f, metrics(a=0.3, base=0.0))[0].holds  # a zero baseline is no pass
    assert r.key == "ratio:a/base:y.mean_abs_error"


# --- each kind of expectation can fail: passed, the other way, moved ----------------------------

def _band_check(value: float, expect: dict[str | None, Expect], **limit: float) -> Check:
    band = Band("mean_abs_error", "y", expect=expect, **limit)  # type: ignore[arg-type]
    return checks.band_check("s", band, {"y": {"mean_abs_error": value}})


def test_a_band_expected_to_miss_above_fails_when_it_passes_goes_below_or_moves() -> None:
    exp = fail("above", 2.0)
    assert judge(_band_check(2.05, exp, max=1.0), "fmpy").status == "expected failure"
    assert judge(_band_check(0.5, exp, max=1.0), "fmpy").status == "XPASS"
    assert judge(_band_check(2.5, exp, max=1.0), "fmpy").status == "MOVED"
    assert judge(_band_check(1.5, exp, max=1.0), "fmpy").status == "MOVED"
    # A range band, expected above, that misses below: went the other way.
    v = judge(_band_check(0.1, exp, range=(0.5, 1.0)), "fmpy")
    assert v.status == "OTHER SIDE" and not v.ok
    # Without an expectation a miss is a failure, and the message names the band.
    v = judge(_band_check(2.0, {}, max=1.0), "fmpy")
    assert v.status == "FAILED" and "s:y.mean_abs_error = 2" in v.text


def test_t1_better_than_the_paper_cannot_hide_worse_than_the_paper() -> None:
    """T1: BLBAC_BETTER, PPC_EXACT, FL_EXACT said "below the band, never above", but any miss read
    XFAIL. Recorded below, a ratio that regresses above the band now fails."""
    r = Ratio("mean_abs_error", "y", "a", "base", 0.38, (0.25, 0.57), "Table 2",
              expect=fail("below", 0.06, 0.1))
    f = fam([], [r])
    [c] = ratio_checks(f, metrics(a=0.06, base=1.0))
    assert judge(c, "fmpy").ok
    [c] = ratio_checks(f, metrics(a=0.9, base=1.0))  # worse than the paper
    assert judge(c, "fmpy").status == "OTHER SIDE"
    [c] = ratio_checks(f, metrics(a=0.2, base=1.0))  # still below, but 3x the recorded figure
    assert judge(c, "fmpy").status == "MOVED"
    [c] = ratio_checks(f, metrics(a=0.4, base=1.0))
    assert judge(c, "fmpy").status == "XPASS"


def test_t2_one_key_per_metric_and_axis() -> None:
    """T2: ``servo_multisine_ac:bands`` hid Me behind mu. Each band is its own check: with mu
    recorded as an expected failure, a failing Me is still reported."""
    from excavator_fmu.scenario import Scenario

    bands = [Band("max_abs_error", "y", max=1.0),
             Band("mean_abs_error", "y", max=1.0, expect=fail("above", 2.0))]
    sc = Scenario(id="s", seed="002", plant="p", controller="c", ssp=Path("x.ssp"),
                  components={}, parameters={}, connections=[], coupling_order=[],
                  start_time=0.0, stop_time=1.0, step=0.1, axes=[], bands=bands)
    cs = checks.scenario_checks(sc, {"y": {"max_abs_error": 3.0, "mean_abs_error": 2.0}})
    assert [c.key for c in cs] == ["s:y.max_abs_error", "s:y.mean_abs_error"]
    problems = checks.problems(checks.verdicts(cs, "fmpy"))
    assert len(problems) == 1 and "s:y.max_abs_error" in problems[0]


def test_t3_no_whole_test_expected_failures_nor_hand_kept_lists() -> None:
    """T3: a whole-test xfail passed for any exception (a broken FMU, a KeyError). No test may
    mark itself as an expected failure; the expectations live with the checks."""
    offenders = []
    for path in sorted([*(REPO / "tests").rglob("*.py"), *(REPO / "python").rglob("*.py")]):
        text = path.read_text()
        for pattern in (r"pytest\.xfail\(", r"mark\.xfail", r"EXPECTED_FAILURES\s*[:=]",
                        r"LIBCOSIM_DIFFERENCES\s*[:=]"):
            if path.name != "test_family.py" and re.search(pattern, text):
                offenders.append(f"{path.relative_to(REPO)}: {pattern}")
    assert offenders == []
    # And a missing metric is an error, not a failed (hence "expected") check.
    with pytest.raises(KeyError):
        checks.band_check("s", Band("rmse", "y", max=1.0), {"y": {}})


def test_t4_a_figure_far_better_than_the_paper_is_flagged() -> None:
    """T4: every per-scenario band is an upper bound at the paper's figure, so an ideal plant
    passes them all. Ours over the paper's is reported, and below 1/5 flagged."""
    band = Band("mean_abs_error", "y", max=1.0, paper=1.0)
    ideal = checks.band_check("s", band, {"y": {"mean_abs_error": 0.1}})
    assert ideal.holds and ideal.paper_ratio == pytest.approx(0.1) and ideal.far_better
    near = checks.band_check("s", band, {"y": {"mean_abs_error": 0.5}})
    assert near.holds and not near.far_better
    lines = checks.expected_failures_markdown(checks.verdicts([ideal, near], "fmpy"))
    text = "\n".join(lines)
    assert "s:y.mean_abs_error" in text and "not ideal" in text and text.count("`s:") == 1


def test_t5_an_improvement_ratio_excludes_no_change(dist: Path) -> None:
    """T5: "C3 improves on C2" passed for a C3 identical to C2 (the band reached 1). Every
    improvement band of every family now caps strictly below 1, and a ratio of 1 fails it."""
    n = 0
    for p in sorted(dist.glob("*.family.json")):
        f = load_family(p)
        for r in f.ratios:
            if r.paper < 1.0:
                n += 1
                assert r.range[1] < 1.0, (p.name, r.key, r.range)
                [c] = ratio_checks(fam([], [r]), {r.scenario: {r.axis: {r.metric: 1.0}},
                                                  r.baseline: {r.axis: {r.metric: 1.0}}})
                assert not c.holds and c.side == "above", r.key
    assert n > 0


def test_an_expectation_for_another_master_applies_only_there() -> None:
    exp = {"libcosim": Expect("fail", "Jacobi delay", "above", 2.0, 0.05)}
    c = _band_check(2.0, exp, max=1.0)
    assert judge(c, "libcosim").ok and judge(c, "fmpy").status == "FAILED"
    # A pass recorded for one master overrides a failure expected in every other.
    exp = {**fail("above", 2.0), "libcosim": Expect("pass", "holds with the delay")}
    assert judge(_band_check(0.5, exp, max=1.0), "libcosim").ok
    assert judge(_band_check(2.0, exp, max=1.0), "libcosim").status == "FAILED"


def test_bad_expectation_records_are_refused() -> None:
    with pytest.raises(ValueError, match="side"):
        checks.parse_expect({"outcome": "fail", "side": "left", "value": 1, "tolerance": 0.1,
                             "reason": "r"}, "b")
    with pytest.raises(ValueError, match="reason"):
        checks.parse_expect({"outcome": "fail", "side": "above", "value": 1, "tolerance": 0.1},
                            "b")
    with pytest.raises(ValueError, match="tolerance"):
        checks.parse_expect({"outcome": "fail", "side": "above", "value": 1, "tolerance": 0,
                             "reason": "r"}, "b")
    with pytest.raises(ValueError, match="master"):
        checks.parse_expectations({"expect_by_master": {"ecos": {"outcome": "pass",
                                                                 "reason": "r"}}}, "b")


def test_written_families_load(dist: Path) -> None:
    paths = sorted(dist.glob("*.family.json"))
    assert paths, "the packager writes no family"
    for p in paths:
        f = load_family(p)
        assert len(f.scenarios) >= 2, p
        for o in f.orderings:
            assert set(o.ascending) <= {s.id for s in f.scenarios}
        for r in f.ratios:
            lo, hi = r.range
            assert 0 < lo <= r.paper <= hi, (p.name, r)
        raw = json.loads(p.read_text())
        assert raw["paper"]["rows"], p


# --- the families in dist/, run in the harness master ---------------------------------------

def _family_ids(dist_dir: Path) -> list[str]:
    """The families decided by one run: a rig family is decided over its draws
    (tests/test_rig.py judges its committed full result), not by its nominal run."""
    return sorted(p.name.removesuffix(".family.json") for p in dist_dir.glob("*.family.json")
                  if load_family(p).condition != "rig")


def _run_one(path: Path) -> FamilyRun:
    return run_family(load_family(path))


@pytest.fixture(scope="module")
def family_runs(dist: Path) -> dict[str, FamilyRun]:
    """Every paper family's run, two families at a time (the runs are independent processes'
    work; the suite has two cores)."""
    ids = _family_ids(dist)
    with ProcessPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(_run_one, [dist / f"{fid}.family.json" for fid in ids]))
    return dict(zip(ids, runs))


@pytest.mark.fmu
def test_family_checks_are_as_recorded(family_runs: dict[str, FamilyRun]) -> None:
    """Every scenario's bands, every ordering and every ratio of every family: each holds, or
    misses on its recorded side within the tolerance of its recorded figure."""
    assert family_runs
    problems = []
    n_expected = 0
    for fid, run in family_runs.items():
        print(markdown(run))
        assert family_checks(run.family, run.metrics) == run.checks
        problems += [f"{fid} {p}" for p in run.failures]
        n_expected += sum(v.status == "expected failure" for v in run.verdicts)
    assert problems == []
    assert n_expected > 0


@pytest.mark.fmu
def test_the_family_report_lists_each_expected_failure(family_runs: dict[str, FamilyRun]) -> None:
    """The Markdown of a family names each expected failure with its side, figure and reason."""
    for run in family_runs.values():
        text = markdown(run)
        for v in run.verdicts:
            e = v.check.expected(run.master)
            if e is not None and e.outcome == "fail":
                row = next(line for line in text.splitlines()
                           if line.startswith(f"| `{v.check.key}` |"))
                assert f"| {e.side} |" in row and e.reason in row, row


@pytest.mark.fmu
def test_control_inputs_stay_within_the_valve_range(dist: Path,
                                                    family_runs: dict[str, FamilyRun]) -> None:
    """Every controller's command is finite and inside its declared range (the valve's) at every
    sample, in every scenario of every family."""
    import math
    import re

    import fmpy
    import numpy as np

    checked = 0
    for run in family_runs.values():
        for sc in run.family.scenarios:
            comp = sc.controller  # the component name; its model is sc.components[comp]
            md = fmpy.read_model_description(str(dist / f"{sc.components[comp]}.fmu"))
            # The commands: `u`, or one per joint or valve edge (`u1`, `u2`; `u1_boom`, ...).
            commands = [v for v in md.modelVariables if v.causality == "output"
                        and re.fullmatch(r"u(\d+(_\w+)?)?", v.name)]
            assert commands, f"{sc.controller} has no command output"
            for var in commands:
                lo = float(var.min) if var.min is not None else -math.inf
                hi = float(var.max) if var.max is not None else math.inf
                assert math.isfinite(lo) and math.isfinite(hi), f"{comp}.{var.name} has no range"
                u = run.results[sc.id][f"{comp}.{var.name}"]
                assert np.all(np.isfinite(u)), sc.id
                assert lo <= u.min() and u.max() <= hi, (sc.id, var.name, u.min(), u.max(), lo, hi)
                checked += 1
    assert checked > 0
