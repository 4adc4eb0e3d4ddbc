"""Scenario families: the comparison checks on synthetic metrics, and the written family files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.harness.family import (
    Family,
    FamilyRun,
    Ordering,
    Ratio,
    check_orderings,
    check_ratios,
    load_family,
    markdown,
    run_family,
)


def fam(orderings: list[Ordering], ratios: list[Ratio]) -> Family:
    return Family(id="f", seed="002", title="t", scenarios=[], paper_source="p", paper={},
                  orderings=orderings, ratios=ratios)


def metrics(**mean: float) -> dict[str, dict[str, dict[str, float]]]:
    return {s: {"y": {"mean_abs_error": v}} for s, v in mean.items()}


def test_ordering_strictly_ascending() -> None:
    f = fam([Ordering("mean_abs_error", "y", ["a", "b", "c"], "paper")], [])
    assert check_orderings(f, metrics(a=1.0, b=2.0, c=3.0)) == []
    [msg] = check_orderings(f, metrics(a=1.0, b=3.0, c=2.0))
    assert "does not hold" in msg and "paper" in msg
    assert check_orderings(f, metrics(a=1.0, b=1.0, c=2.0)) != []  # a tie is not "better"


def test_ordering_on_the_mean_over_several_axes() -> None:
    """``a+b`` ranks by the mean of the metric over both axes (seed 000's mean over joints)."""
    f = fam([Ordering("error_range", "j1+j2", ["x", "y"], "paper")], [])

    def m(x: tuple[float, float], y: tuple[float, float]) -> dict[str, dict[str, dict[str, float]]]:
        return {s: {"j1": {"error_range": v[0]}, "j2": {"error_range": v[1]}}
                for s, v in (("x", x), ("y", y))}

    # x is worse on j1 but better on the mean
    assert check_orderings(f, m((3.0, 1.0), (2.5, 2.0))) == []
    assert check_orderings(f, m((3.0, 2.0), (2.5, 2.0))) != []


def test_ratio_band() -> None:
    r = Ratio("mean_abs_error", "y", "a", "base", 0.38, (0.25, 0.57), "Table 2")
    f = fam([], [r])
    assert check_ratios(f, metrics(a=0.4, base=1.0)) == []
    [msg] = check_ratios(f, metrics(a=0.6, base=1.0))
    assert "0.600" in msg and "paper 0.380" in msg and "Table 2" in msg
    assert check_ratios(f, metrics(a=0.2, base=1.0)) != []
    assert check_ratios(f, metrics(a=0.3, base=0.0)) != []  # a zero baseline is no pass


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

# Strict expected failures: (family, check) -> the reason. A check listed here must fail (else
# the test fails: remove the mark); a failing check not listed fails the test. Checks are
# "<scenario>:bands" (the scenario's own bands), "ordering:<metric>" and "ratio:<scenario>".
AC_SLOW = ("the AC with the paper's gains (k01 2, k02 3, k03 3 1/s) is slower than the PID on "
           "this plant: on the sine its mean |e| beats the PID's but its max and spread do not; "
           "on the multi-sine x 0.1 its mean and spread miss Table 3 (0.45 / 0.28 mm against "
           "0.22 / 0.26); see fmu-controller/src/servo002_ac.rs")
BLBAC_BETTER = ("BLBAC's model-based discretisation makes it far better relative to the PID than "
                "the paper's (mean |e| 6 % and 1.5 % of the PID's against 38 % and 27 %); it is "
                "below the band, never above")
EXPECTED_FAILURES: dict[tuple[str, str], str] = {
    ("servo_sine", "ordering:max_abs_error"): AC_SLOW,
    ("servo_sine", "ordering:std_abs_error"): AC_SLOW,
    ("servo_sine", "ratio:servo_sine_blbac"): BLBAC_BETTER,
    ("servo_multisine", "servo_multisine_ac:bands"): AC_SLOW,
    ("servo_multisine", "ordering:mean_abs_error"): AC_SLOW,
    ("servo_multisine", "ordering:std_abs_error"): AC_SLOW,
    ("servo_multisine", "ratio:servo_multisine_ac"): AC_SLOW,
    ("servo_multisine", "ratio:servo_multisine_blbac"): BLBAC_BETTER,
}

# Seed 004 (measured with the harness master; see the README's seed-004 table).
NN_PAPER = ("the paper's appendix network is 0.48-1.40 x the analytic b^-1 of the simulated "
            "cylinder, outside the paper's own +/-25 % margin, so FL-neural with the paper's "
            "weights tracks about twice as badly as on the rig (fmu-controller/src/cyl004_fl.rs)")
FL_EXACT = ("the simulated cylinder is FL-analytic's nominal model (exactly at 30 C, up to the oil "
            "model at 20/40 C) and has none of the rig's unmodelled effects, so FL-analytic gains "
            "far more over the PID than on the rig")
PID_RIG = ("PID and PID+FF with the paper's gains land 1-20 % (sine) and up to 1.8x (polynomial, "
           "PID+FF at 20/30 C) above the rig's figures on this plant model")
RT_20C = ("the retrained network, fitted on Table 2's P-controlled sines, misses RMSE by 8-15 % "
          "at 20 C (and the 40 C sine)")
_T = ("poly", "sine")
_C = (20, 30, 40)
EXPECTED_FAILURES.update({
    **{(f"cyl004_{t}_{c}c", f"cyl004_{t}_{c}c_fl_nn:bands"): NN_PAPER for t in _T for c in _C},
    **{(f"cyl004_{t}_{c}c", f"ratio:cyl004_{t}_{c}c_fl_nn"): NN_PAPER for t in _T for c in _C},
    **{(f"cyl004_{t}_{c}c", "ordering:rmse"): "FL-neural is not the best: " + NN_PAPER
       for t in _T for c in _C},
    **{(f"cyl004_{t}_{c}c", f"ratio:cyl004_{t}_{c}c_fl"): FL_EXACT
       for t, c in [("poly", 20), ("poly", 30), ("sine", 20), ("sine", 30), ("sine", 40)]},
    **{(f"cyl004_sine_{c}c", f"cyl004_sine_{c}c_{k}:bands"): PID_RIG
       for c in _C for k in ("pid", "pidff")},
    **{(f"cyl004_poly_{c}c", f"cyl004_poly_{c}c_pidff:bands"): PID_RIG for c in (20, 30)},
    ("cyl004_poly_20c", "ratio:cyl004_poly_20c_pidff"): PID_RIG,
    **{(f, f"{f}_fl_nn_rt:bands"): RT_20C
       for f in ("cyl004_poly_20c", "cyl004_sine_20c", "cyl004_sine_40c")},
})


# Seed 000 (measured with the harness master on the disturbed ISSA trench; README's seed-000
# table). All three controllers keep e1 inside F1 at every sample, but the ranking is not the
# paper's.
CROSS_TERM = ("the barrier laws cancel the step-2 cross term with b2 K e3 / b3, which for small "
              "errors scales the velocity error into the force loop by (F3/F2)^2, about 120 at "
              "steady state with e3 in 10 MPa: it drives the stick's and bucket's valves into "
              "saturation (bang-bang at about 8 Hz); the unbounded SMC's cross term is about 120 "
              "times smaller, so its error range is the lowest: transient 0.0103 / 0.0097 / "
              "0.0088 rad, steady 0.0101 / 0.0073 / 0.0060 rad (TSBLF / TLBLF / SMC)")
BUCKET_OVERSHOOT = ("the bucket's overshoot is a tie: 0.177 % (TSBLF) against 0.174 % (TLBLF) of "
                    "its 1.44 rad stroke")
SETTLED = ("the error starts inside the harness's settling band (2 % of the joint's range) and "
           "stays there, so both settling times are 0; the paper's settling criterion is not "
           "given")
NN_TRACK = ("the networks (one input each, phi(q_i) for f1_hat and phi(q_dot_i) for f2_hat, "
            "adaptation gains cut to 0.1 / 0.2 for stability) absorb every mismatch of the loop "
            "(valve-lag residual, valve saturation), not only the unmodelled terms, and start at "
            "W0 = 0.2 (f1_hat(0) = 0.36 rad/s2 against a true term near 0): RMS error 0.5 to 11 "
            "times the true term's RMS")
BUCKET_BACK = ("the bucket's held chamber swings between 0.1 and 8 MPa while its active valve "
               "saturates bang-bang (about 8 Hz): mean |P - 2 MPa| 1.2 MPa (TSBLF, TLBLF) and "
               "0.5 MPa (SMC)")
_ALL_NN = ("f1_boom", "f2_boom", "f1_stick", "f2_stick", "f1_bucket", "f2_bucket")
_NN_FAILS = {  # (family, scenario) -> the network axes that miss the band
    ("excavator000_trench", "excavator000_trench_tsblf"): _ALL_NN,
    ("excavator000_trench", "excavator000_trench_tlblf"): _ALL_NN[1:],
    ("excavator000_trench", "excavator000_trench_smc"): _ALL_NN,
    ("excavator000_planners", "excavator000_trench_tsblf"): _ALL_NN,
    ("excavator000_planners", "excavator000_trench_ssa_tsblf"): _ALL_NN,
}
EXPECTED_FAILURES.update({
    **{(f, f"{sc}:bands:{a}"): NN_TRACK for (f, sc), axes in _NN_FAILS.items() for a in axes},
    **{(f, f"{sc}:bands:p_back_bucket"): BUCKET_BACK for f, sc in _NN_FAILS},
    **{("excavator000_trench_nominal", f"excavator000_trench_{c}_nominal:bands:p_back_bucket"):
       BUCKET_BACK for c in ("tsblf", "tlblf", "smc")},
    **{("excavator000_trench",
        f"ordering:q_boom_{p}+q_stick_{p}+q_bucket_{p}.error_range"): CROSS_TERM
       for p in ("transient", "steady")},
    ("excavator000_trench", "ordering:q_bucket.overshoot"): BUCKET_OVERSHOOT,
    ("excavator000_trench", "ordering:q_stick.settling_time"): SETTLED,
    ("excavator000_trench", "ordering:q_bucket.settling_time"): SETTLED,
})


# Seed 001 (measured with the harness master; README's seed-001 table). Noise-free
# (manip001_sine) the plant has none of the rig's unmodelled effects (valve dynamics and dead
# band, seal friction, sensor noise: all off or absent), and C2's nominal model is the plant's
# geometry less the payload, which its RBF and theta estimates learn within the first seconds.
# With the rig's sensor noise (manip001_rig) every check holds in the harness master.
PPC_EXACT = ("noise-free, C2 is far better relative to C1 than on the rig: mean |e| 3.6 % (boom) "
             "and 12.2 % (arm) of the PI's against the paper's 38.7 % and 38.2 %, spread 12.5 % "
             "and 20.8 % against 40.3 % and 39.2 %; below the band, never above. With the rig's "
             "sensor noise (manip001_rig) all four ratios are inside their bands")
EXPECTED_FAILURES.update({
    ("manip001_sine", f"ratio:manip001_sine_ppc:{a}.{m}"): PPC_EXACT
    for a in ("q1", "q2") for m in ("mean_abs_error", "std_abs_error")
})
# C3 (the shipped weights.json of scripts/train-001, JAX). Its compensator is bounded at
# 0.02 V (0.05 V diverges with the rig's noise) and noise-free C2 leaves it almost nothing to
# compensate: C3 is within 0.5 % .. 8 % of C2, better on Me and the boom's sigma, worse on both
# means and the arm's sigma.
C3_VS_C1 = ("noise-free, C3 is far better relative to C1 than on the rig, as C2 is: mean |e| "
            "3.9 % (boom) and 12.3 % (arm) of the PI's against the paper's 35.0 % and 35.3 %; "
            "spread 12.3 % and 22.0 % against 37.0 % and 37.2 %; below the band, never above")
C3_MEAN = ("noise-free, C3 does not beat C2 on the mean error: boom 0.0069 against 0.0064 deg "
           "(C3/C2 1.079; libcosim 2.682), arm 0.0206 against 0.0205 deg (1.005; libcosim "
           "2.423); paper 0.904 and 0.925")
C3_ARM_SIGMA = ("noise-free, C3's arm spread is above C2's: 0.0254 against 0.0240 deg (C3/C2 "
                "1.059; libcosim 1.688); paper 0.948")
_AC, _PPC, _PI = "manip001_sine_ac", "manip001_sine_ppc", "manip001_sine_pi"
EXPECTED_FAILURES.update({
    **{("manip001_sine", f"ratio:{_AC}:{a}.{m}/{_PI}"): C3_VS_C1
       for a in ("q1", "q2") for m in ("mean_abs_error", "std_abs_error")},
    ("manip001_sine", f"ratio:{_AC}:q1.mean_abs_error/{_PPC}"): C3_MEAN,
    ("manip001_sine", f"ratio:{_AC}:q2.mean_abs_error/{_PPC}"): C3_MEAN,
    ("manip001_sine", f"ratio:{_AC}:q2.std_abs_error/{_PPC}"): C3_ARM_SIGMA,
    ("manip001_sine", f"ordering:q1.mean_abs_error:{_AC}<{_PPC}<{_PI}"): C3_MEAN,
    ("manip001_sine", f"ordering:q2.mean_abs_error:{_AC}<{_PPC}<{_PI}"): C3_MEAN,
    ("manip001_sine", f"ordering:q2.std_abs_error:{_AC}<{_PPC}<{_PI}"): C3_ARM_SIGMA,
})
# Where libcosim (a Jacobi master: one more step of loop delay) differs from the harness master
# on manip001_sine: a reason for a check that fails only there, None for a listed one that
# holds there (tests/test_manip001.py).
C3_BOOM_SIGMA_LIBCOSIM = ("in libcosim C3's boom spread is above C2's: 0.0246 against 0.0167 "
                          "deg (C3/C2 1.478; the harness master 0.988); paper 0.918")
LIBCOSIM_DIFFERENCES: dict[tuple[str, str], str | None] = {
    ("manip001_sine", f"ordering:q1.std_abs_error:{_AC}<{_PPC}<{_PI}"): C3_BOOM_SIGMA_LIBCOSIM,
    ("manip001_sine", f"ratio:{_AC}:q1.std_abs_error/{_PPC}"): C3_BOOM_SIGMA_LIBCOSIM,
    ("manip001_sine", f"ratio:{_AC}:q2.mean_abs_error/{_PI}"): None,
    ("manip001_sine", f"ratio:{_AC}:q2.std_abs_error/{_PI}"): None,
}


def check_results(run: FamilyRun) -> dict[str, list[str]]:
    """Every check of a family run, with its failure messages (empty: it holds)."""
    fam = run.family
    out: dict[str, list[str]] = {}
    for sc in fam.scenarios:
        axes = list(run.metrics.get(sc.id, {}))
        if len(axes) > 1:
            # Several axes (seed 000: joints, back pressures, network estimates): one key per
            # axis, so that an expected failure on one axis hides no other.
            for axis in axes:
                out[f"{sc.id}:bands:{axis}"] = [f for f in run.band_failures[sc.id]
                                                if f.startswith(f"{axis}.")]
        else:
            out[f"{sc.id}:bands"] = run.band_failures[sc.id]
    single = Family(**{**fam.__dict__, "orderings": [], "ratios": []})
    # One key per metric when a family ranks a single axis; with several axes (seed 000's
    # joints) the key names the axis too, so that no ordering hides another.
    several_axes = len({o.axis for o in fam.orderings}) > 1
    for o in fam.orderings:
        key = f"ordering:{o.axis}.{o.metric}" if several_axes else f"ordering:{o.metric}"
        # Several orderings of one metric and axis (seed 001: C2 < C1 and C3 < C2 < C1): the
        # key names the scenarios too.
        if sum(1 for p in fam.orderings if (p.axis, p.metric) == (o.axis, o.metric)) > 1:
            key += ":" + "<".join(o.ascending)
        out[key] = check_orderings(
            Family(**{**single.__dict__, "orderings": [o]}), run.metrics)
    for r in fam.ratios:
        # A scenario with several ratios (seed 001: mu and sigma of two joints) gets one key per
        # ratio, so that no ratio hides another.
        several = sum(1 for o in fam.ratios if o.scenario == r.scenario) > 1
        key = f"ratio:{r.scenario}:{r.axis}.{r.metric}" if several else f"ratio:{r.scenario}"
        # Ratios of one scenario against several baselines (seed 001: C3 / C1 and C3 / C2).
        if sum(1 for o in fam.ratios if (o.scenario, o.axis, o.metric) == (r.scenario, r.axis,
                                                                         r.metric)) > 1:
            key += f"/{r.baseline}"
        out[key] = check_ratios(
            Family(**{**single.__dict__, "ratios": [r]}), run.metrics)
    return out


def _family_ids(dist_dir: Path) -> list[str]:
    return sorted(p.name.removesuffix(".family.json") for p in dist_dir.glob("*.family.json"))


@pytest.fixture(scope="module")
def family_runs(dist: Path) -> dict[str, FamilyRun]:
    return {fid: run_family(load_family(dist / f"{fid}.family.json"))
            for fid in _family_ids(dist)}


@pytest.mark.fmu
def test_family_bands_orderings_and_ratios(family_runs: dict[str, FamilyRun]) -> None:
    """Every scenario's own bands, every ordering and every ratio band of every family, with
    the strict expected failures above."""
    assert family_runs
    problems = []
    for fid, run in family_runs.items():
        print(markdown(run))
        for key, failures in check_results(run).items():
            reason = EXPECTED_FAILURES.get((fid, key))
            if failures and reason is None:
                problems += [f"{fid} {key}: {f}" for f in failures]
            elif not failures and reason is not None:
                problems.append(f"{fid} {key}: XPASS, remove the expected failure ({reason})")
            elif failures:
                print(f"XFAIL {fid} {key}: {reason}")
    unknown = {k for k in EXPECTED_FAILURES if k[0] not in family_runs}
    assert not unknown, f"expected failures of families not built: {unknown}"
    assert problems == []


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
