"""Rig families: the decision over seeded draws on fabricated samples (it can fail on the side
that matters), a quick run of a real rig family (matched draws), and the committed full results
against the current declarations and records, with the generated results page."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from excavator_fmu import checks, conditions, rig
from excavator_fmu.checks import Expect
from excavator_fmu.family import Family, Ordering, Ratio, load_family
from excavator_fmu.overrides import OverrideError
from excavator_fmu.studies import montecarlo

REPO = Path(__file__).resolve().parent.parent
COMMITTED = REPO / "results" / "conditions"


def fam(orderings: list[Ordering], ratios: list[Ratio], margin: float = 0.05) -> Family:
    return Family(id="f_rig", seed="002", title="t", scenarios=[], paper_source="p", paper={},
                  orderings=orderings, ratios=ratios, condition="rig", draws=20,
                  draw_seed=1, margin=margin)


def samples(**per_draw: list[float]) -> rig.Samples:
    return {s: {"y.mean_abs_error": list(v)} for s, v in per_draw.items()}


RNG = np.random.default_rng(5)
BASE = list(1.0 + 0.2 * RNG.random(20))


def test_an_ordering_holds_only_with_significance_and_margin() -> None:
    o = Ordering("mean_abs_error", "y", ["a", "b"], "paper")
    f = fam([o], [])
    # a is 20 % better in every draw: significant and past the 5 % margin.
    [c], [st] = rig.rig_checks(f, samples(a=[0.8 * x for x in BASE], b=BASE))
    assert c.holds and st.p_value is not None and st.p_value < 1e-4
    assert c.value == pytest.approx(0.8 / 0.95)
    # 2 % better in every draw: significant, but inside the margin.
    [c], [st] = rig.rig_checks(f, samples(a=[0.98 * x for x in BASE], b=BASE))
    assert not c.holds and c.side == "above" and st.p_value < 1e-4 and c.value > 1.0
    # 20 % better on the median, but only in 11 of 20 draws (seed luck): not significant.
    mixed = [0.8 * x if i % 2 else 1.3 * x for i, x in enumerate(BASE)]
    mixed[0] = 0.8 * BASE[0]
    [c], [st] = rig.rig_checks(f, samples(a=mixed, b=BASE))
    assert not c.holds and st.p_value > 0.05
    # The reverse order fails.
    [c], _ = rig.rig_checks(f, samples(a=BASE, b=[0.8 * x for x in BASE]))
    assert not c.holds


def test_a_failed_run_is_the_worst_result() -> None:
    o = Ordering("mean_abs_error", "y", ["a", "b"], "paper")
    a = [0.5 * x for x in BASE]
    a[3] = math.inf  # a's run diverged in draw 3
    [c], [st] = rig.rig_checks(fam([o], []), samples(a=a, b=BASE))
    assert c.holds  # one loss in 20 still leaves a significant, large gain
    a = [math.inf] * 12 + a[12:]
    [c], _ = rig.rig_checks(fam([o], []), samples(a=a, b=BASE))
    assert not c.holds


def test_equal_infinite_figures_are_ties() -> None:
    """Two runs that never settle (settling time inf in both) tie: their ratio is 1, not NaN,
    so an ordering over such draws misses at a figure, and a record of an infinite figure
    matches only an infinite one."""
    assert list(rig.paired_ratios([math.inf, 0.0, 2.0], [math.inf, 0.0, 0.0])) == \
        [1.0, 1.0, math.inf]
    o = Ordering("mean_abs_error", "y", ["a", "b"], "paper")
    [c], [st] = rig.rig_checks(fam([o], []), samples(a=[math.inf] * 20, b=[math.inf] * 20))
    assert not c.holds and c.side == "above" and c.value == pytest.approx(1 / 0.95)
    assert st.p_value == 1.0
    assert checks._close(math.inf, math.inf, 1e-3)
    assert not checks._close(1e300, math.inf, 1e-3)
    assert not checks._close(math.inf, 1.0, 1e-3)


def test_a_ratio_is_decided_by_its_median_and_keeps_its_record() -> None:
    r = Ratio("mean_abs_error", "y", "a", "b", 0.38, (0.25, 0.57), "Table 2",
              expect={None: Expect("fail", "why", "above", 30.0, 0.05)})
    ratios = [0.3] * 9 + [0.4] * 11  # median 0.4
    [c], [st] = rig.rig_checks(fam([], [r]), samples(a=ratios, b=[1.0] * 20))
    assert c.holds and c.value == pytest.approx(0.4)
    assert st.ratio is not None and st.ratio.p05 == pytest.approx(0.3)
    assert checks.judge(c, "fmpy").status == "XPASS"  # the record said it misses above
    [c], _ = rig.rig_checks(fam([], [r]), samples(a=[30.0] * 20, b=[1.0] * 20))
    assert checks.judge(c, "fmpy").status == "expected failure"


def test_draws_are_seeded_matched_and_typed() -> None:
    specs = [rig.Uncertain("plant.m", "uniform", {"lo": 1.0, "hi": 2.0}, "s"),
             rig.Uncertain("plant.seed", "seed", {"base": 7.0}, "s"),
             rig.Uncertain("plant.b", "normal", {"mean": 1.0, "sd": 0.5, "lo": 0.5, "hi": 1.5},
                           "s")]
    a, b = rig.draw_table(specs, 20, 3), rig.draw_table(specs, 20, 3)
    assert a == b and rig.draw_table(specs, 20, 4) != a
    assert [d["plant.seed"] for d in a] == list(range(7, 27))
    assert all(isinstance(d["plant.seed"], int) for d in a)
    assert all(1.0 <= d["plant.m"] <= 2.0 and 0.5 <= d["plant.b"] <= 1.5 for d in a)
    with pytest.raises(ValueError):
        rig.draw_table(specs, 0, 3)


@pytest.mark.fmu
def test_a_quick_rig_run_matches_its_draws_across_controllers(dist: Path) -> None:
    """servo_sine_rig on 3 draws: every controller runs the same draws, the draws change the
    plant (the PID's error differs between draws), and the nominal run is the paper's."""
    f = load_family(dist / "servo_sine_rig.family.json")
    assert f.condition == "rig" and f.draws >= 20 and f.uncertainty
    run = rig.run_rig(f, n=3, workers=1)
    assert run.failed_runs == 0
    targets = [u["target"] for u in f.uncertainty]
    by_draw: dict[int, list[tuple[float, ...]]] = {}
    for row in run.rows:
        by_draw.setdefault(int(row["draw"]), []).append(tuple(row[t] for t in targets))
    assert sorted(by_draw) == [0, 1, 2]
    assert all(len(set(v)) == 1 and len(v) == len(f.scenarios) for v in by_draw.values())
    pid = run.samples["servo_sine_pid"]["y.mean_abs_error"]
    assert len(set(pid)) == 3
    paper = load_family(dist / "servo_sine.family.json")
    assert run.nominal is not None
    assert {s.id for s in paper.scenarios} == set(run.nominal.metrics)
    text = rig.markdown(run)
    assert "Claims over the draws" in text and "plant.tau_valve" in text


@pytest.mark.fmu
def test_a_drawn_target_is_checked_against_the_model(dist: Path) -> None:
    f = load_family(dist / "servo_sine_rig.family.json")
    sc = f.scenarios[0]
    bad = [rig.Uncertain("plant.nope", "uniform", {"lo": 0.0, "hi": 1.0}, "s"),
           rig.Uncertain("plant.m", "uniform", {"lo": -1.0, "hi": 1.0}, "s"),
           rig.Uncertain("plant.u", "uniform", {"lo": -1.0, "hi": 1.0}, "s"),
           rig.Uncertain("plant.m", "seed", {"base": 1.0}, "s")]
    p = rig.target_problems(sc, bad)
    assert any("plant.nope is not declared" in x for x in p), p
    assert any("plant.m drawn in [-1, 1]" in x for x in p), p
    assert any("plant.u is driven" in x for x in p), p
    assert any("plant.m is Real, drawn as Integer" in x for x in p), p


def _rig_families(dist: Path) -> list[Family]:
    return [f for p in sorted(dist.glob("*.family.json"))
            if (f := load_family(p)).condition == "rig"]


@pytest.mark.fmu
def test_committed_rig_results_are_current_and_as_recorded(dist: Path) -> None:
    """Every rig family has its full result committed (scripts/conditions), computed for its
    current declaration, and each claim in it holds or misses as its record says."""
    fams = [f for f in _rig_families(dist) if (COMMITTED / f"{f.id}.json").exists()
            or f.paper_family in {p.id for p, _ in conditions.pairs(dist)}]
    assert fams
    problems = []
    for f in fams:
        path = COMMITTED / f"{f.id}.json"
        assert path.exists(), f"{path} is missing: run scripts/conditions"
        res = json.loads(path.read_text())
        assert res["declaration"] == rig.declaration(f), f"{path} is stale"
        assert res["draws"] == f.draws >= 20
        problems += checks.problems(checks.verdicts(rig.committed_checks(f, res), "fmpy"))
    assert problems == []


@pytest.mark.fmu
def test_the_results_page_is_generated_from_the_committed_results(dist: Path) -> None:
    """docs/results.md is the generator's output from results/conditions/, never typed."""
    assert (REPO / "docs" / "results.md").read_text() == conditions.page(dist, COMMITTED)


@pytest.mark.fmu
def test_the_readme_summary_is_generated_from_the_committed_results(dist: Path) -> None:
    """The README's table of which claims hold in which condition is the generator's output,
    one row per paper / rig pair, and each row counts every claim of the rig family."""
    readme = (REPO / "README.md").read_text()
    table = conditions.summary(dist, COMMITTED)
    assert conditions.with_summary(readme, table) == readme
    claims, by_how_much = table.split("\n\n", 1)
    rows = [r for r in claims.splitlines()[2:] if r]
    assert len(rows) == len(conditions.pairs(dist))
    for (paper, rigf), row in zip(conditions.pairs(dist), rows):
        n = len(rigf.orderings) + len(rigf.ratios)
        assert row.startswith(f"| `{paper.id}` / `{rigf.id}` |")
        assert row.count(f" of {n}") == 2, row
    # The second table: one row per ratio claim, with the paper's figure as the family has it.
    ratio_rows = [r for r in by_how_much.splitlines() if r.startswith("| `")]
    want = [(paper.id, conditions.claim_name(paper, r.key), f"{r.paper:.3g}")
            for paper, _ in conditions.pairs(dist) for r in paper.ratios]
    got = [tuple(c.strip(" `") for c in row.split("|")[1:4]) for row in ratio_rows]
    assert got == want


def test_the_readme_summary_needs_its_markers() -> None:
    with pytest.raises(ValueError, match="no lines"):
        conditions.with_summary("# README\n", "| t |\n")
    text = f"a\n{conditions.README_BEGIN}\nold\n{conditions.README_END}\nb\n"
    assert conditions.with_summary(text, "new\n") == \
        f"a\n{conditions.README_BEGIN}\nnew\n{conditions.README_END}\nb\n"


@pytest.mark.fmu
@pytest.mark.parametrize("family", ["boom003_sine_rig", "cyl004_sine_30c_rig", "manip001_sine_rig"])
def test_a_quick_rig_run_of_seeds_001_003_004(dist: Path, family: str) -> None:
    """The quick version of one rig family of seeds 001, 003 and 004 (2 draws; seed 002 above):
    matched draws, the drawn effects reach the plant (a controller's error differs between the
    draws), and the family's fixed settings are in every run and in the nominal run."""
    f = load_family(dist / f"{family}.family.json")
    run = rig.run_rig(f, n=2, workers=1)
    assert run.failed_runs == 0
    targets = [u["target"] for u in f.uncertainty]
    for d in (0, 1):
        rows = [r for r in run.rows if int(r["draw"]) == d]
        assert len(rows) == len(f.scenarios)
        assert len({tuple(r[t] for t in targets) for r in rows}) == 1
    first = f.scenarios[0].id
    metric = f"{f.scenarios[0].axes[0].name}.rmse"
    assert len(set(run.samples[first][metric])) == 2
    assert run.nominal is not None
    fixed = rig.fixed_values(f)
    assert run.nominal.overrides == montecarlo.overrides_of(fixed)
    if family.startswith("manip001"):
        assert fixed == {"plant.noise_on": True}
    else:
        assert fixed == {}


@pytest.mark.fmu
def test_a_fixed_setting_is_checked_like_a_set(dist: Path) -> None:
    """A fixed setting of a rig family is checked against every scenario's model description
    before anything runs: a Boolean given a number, or an unknown variable, is refused."""
    f = load_family(dist / "manip001_sine_rig.family.json")
    for bad in ({"target": "plant.noise_on", "value": 5, "source": "s"},
                {"target": "plant.nope", "value": 1.0, "source": "s"}):
        with pytest.raises(OverrideError):
            rig.run_rig(dataclasses.replace(f, fixed=[bad]), n=1)


@pytest.mark.fmu
def test_a_family_run_with_its_rig_writes_both_conditions_side_by_side(dist: Path,
                                                                       tmp_path: Path) -> None:
    """``excavator-fmu family X X_rig`` (scripts/family) writes ``X_conditions.md``: the
    paper's figures, ours under the paper's assumptions and ours on the rig, per claim."""
    from excavator_fmu import family

    rc = family.main([str(dist / "servo_sine.family.json"),
                      str(dist / "servo_sine_rig.family.json"), "--draws", "2", "--no-plot",
                      "--results", str(tmp_path)])
    assert rc == 0
    text = (tmp_path / "servo_sine_conditions.md").read_text()
    assert "rig family `servo_sine_rig` (2 draws" in text
    assert "| claim | paper condition | rig condition (over the draws) |" in text
    assert text.count("`ordering:") == 3 and text.count("`ratio:") == 2
    # Run alone, a family gets no side-by-side page.
    other = tmp_path / "alone"
    assert family.main([str(dist / "servo_sine.family.json"), "--no-plot", "--results",
                        str(other)]) == 0
    assert not (other / "servo_sine_conditions.md").exists()
