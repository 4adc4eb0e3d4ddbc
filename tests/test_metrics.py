"""Metrics on synthetic signals with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from excavator_fmu import metrics as m
from excavator_fmu.result import SimResult
from excavator_fmu.scenario import Axis, Band


def full_period_sine(a: float, n: int = 100_000) -> np.ndarray:
    # n samples over exactly one period, endpoint excluded: sums are exact to rounding
    t = np.arange(n) / n
    return a * np.sin(2 * np.pi * t)


def test_constant_error() -> None:
    e = np.full(50, -2.0)
    assert m.max_abs_error(e) == 2.0
    assert m.mean_abs_error(e) == 2.0
    assert m.rmse(e) == 2.0
    assert m.std_abs_error(e) == 0.0
    # eq. (40) literally: e_i - mu = -2 - 2 = -4
    assert m.std_error(e) == pytest.approx(4.0)
    assert m.std_error(-e) == pytest.approx(0.0)


def test_sine_error_known_values() -> None:
    a = 3.0
    e = full_period_sine(a)
    mu = 2 * a / math.pi
    assert m.max_abs_error(e) == pytest.approx(a, rel=1e-8)
    assert m.mean_abs_error(e) == pytest.approx(mu, rel=1e-6)
    assert m.rmse(e) == pytest.approx(a / math.sqrt(2), rel=1e-9)
    assert m.std_abs_error(e) == pytest.approx(math.sqrt(a * a / 2 - mu * mu), rel=1e-5)
    # literal sigma with mean(e) = 0: sqrt(mean(e^2) + mu^2)
    assert m.std_error(e) == pytest.approx(math.sqrt(a * a / 2 + mu * mu), rel=1e-6)


def test_paper_table2_sigma_matches_std_of_abs_error() -> None:
    """Seed 002 Table 2, PID: mu 3.1881, sigma 1.5330 mm. For a sinusoidal error the ratio
    sigma/mu is 0.483 with std_abs_error and 1.49 with eq. (40) read literally."""
    e = full_period_sine(1.0)
    paper = 1.5330 / 3.1881
    assert m.std_abs_error(e) / m.mean_abs_error(e) == pytest.approx(paper, abs=0.01)
    assert m.std_error(e) / m.mean_abs_error(e) > 1.4


def test_overshoot_up_and_down() -> None:
    r = np.r_[0.0, np.ones(9)]
    y = np.array([0, 0.5, 1.1, 1.2, 1.05, 0.98, 1.0, 1.0, 1.0, 1.0])
    assert m.overshoot(r, y) == pytest.approx(20.0)
    # downward step of 2 with an undershoot to -0.1 below the final value 0
    r2 = np.r_[2.0, np.zeros(5)]
    y2 = np.array([2.0, 1.0, -0.1, 0.05, 0.0, 0.0])
    assert m.overshoot(r2, y2) == pytest.approx(5.0)


def test_overshoot_none_and_undefined() -> None:
    r = np.r_[0.0, np.ones(5)]
    assert m.overshoot(r, np.array([0, 0.2, 0.6, 0.9, 0.99, 1.0])) == 0.0
    assert math.isnan(m.overshoot(np.zeros(6), np.linspace(0, 1, 6)))


def test_settling_time() -> None:
    t = np.arange(11) * 0.1
    e = np.array([1.0, 0.5, 0.3, -0.2, 0.05, 0.15, 0.01, -0.01, 0.0, 0.005, 0.0])
    # last sample outside 0.1 is index 5 (0.15): settled from t[6] = 0.6
    assert m.settling_time(t, e, 0.1) == pytest.approx(0.6)
    assert m.settling_time(t, e, 2.0) == 0.0
    assert m.settling_time(t, np.r_[e[:-1], 0.5], 0.1) == math.inf
    with pytest.raises(ValueError):
        m.settling_time(t, e, -1.0)


def test_settling_time_counts_from_start_time() -> None:
    t = 5.0 + np.arange(4) * 0.5
    assert m.settling_time(t, np.array([1.0, 1.0, 0.0, 0.0]), 0.5) == pytest.approx(1.0)


def test_barrier_violations() -> None:
    y = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    lower = np.array([0.5, 0.5, 0.5, 0.5, 0.5])
    assert m.barrier_violations(y, lower, 3.5) == 2  # 0.0 below, 4.0 above
    assert m.barrier_violations(y, None, 2.0) == 2
    assert m.barrier_violations(y, -1.0, None) == 0
    assert m.barrier_violations(y, None, None) == 0
    assert m.barrier_violations(y, 3.0, 3.0) == 4  # only y == 3.0 is on the (closed) band


def _result() -> SimResult:
    t = np.linspace(0.0, 1.0, 11)
    r = np.sin(t)
    return SimResult("test", t, {"ref.r": r, "plant.y": r + 0.1, "ref.lo": r - 0.05})


def test_axis_metrics_and_barriers_from_signals() -> None:
    res = _result()
    ms = m.axis_metrics(res, Axis("x", "ref.r", "plant.y", "m", lower="ref.lo", upper=1.0))
    assert ms["max_abs_error"] == pytest.approx(0.1)
    assert ms["rmse"] == pytest.approx(0.1)
    assert ms["std_abs_error"] == pytest.approx(0.0, abs=1e-15)
    # y = sin(t) + 0.1 > 1.0 from t = 1.12.. : no sample; lower never violated
    assert ms["barrier_violations"] == 0
    ms2 = m.axis_metrics(res, Axis("x", "ref.r", "plant.y", "m", upper=0.5))
    assert ms2["barrier_violations"] == np.count_nonzero(res["plant.y"] > 0.5)
    assert "barrier_violations" not in m.axis_metrics(res, Axis("x", "ref.r", "plant.y"))


def test_check_bands() -> None:
    metrics = {"x": {"max_abs_error": 0.2, "rmse": 0.1, "overshoot": math.nan}}
    bands = [
        Band("max_abs_error", "x", max=0.3),
        Band("max_abs_error", "x", max=0.1, source="Table 2"),
        Band("rmse", "x", min=0.2),
        Band("rmse", "x", range=(0.05, 0.15)),
        Band("rmse", "x", range=(0.11, 0.15)),
        Band("overshoot", "x", max=5.0),
        Band("settling_time", "x", max=1.0),
        Band("rmse", "y", max=1.0),
    ]
    failures = m.check_bands(metrics, bands)
    assert len(failures) == 6
    assert "x.max_abs_error = 0.2" in failures[0] and "Table 2" in failures[0]
    assert failures[1].startswith("x.rmse = 0.1, band >= 0.2")
    assert "in [0.11, 0.15]" in failures[2]
    assert "NaN" in failures[3]
    assert "not computed" in failures[4] and "not computed" in failures[5]
    assert m.check_bands(metrics, bands[:1] + bands[3:4]) == []


def test_overshoot_of_a_periodic_reference_is_undefined() -> None:
    t = np.linspace(0.0, 2.0, 2001)
    r = np.sin(np.pi * t)  # ends at 2.4e-16, not a step
    assert math.isnan(m.overshoot(r, r + 0.01))


def test_error_range_and_relative_rmse() -> None:
    e = np.array([-1.0, 0.5, 3.0])
    assert m.error_range(e) == 4.0
    r = full_period_sine(2.0)
    # an estimate off by a constant 0.2 of a sine of RMS sqrt(2)
    assert m.relative_rmse(np.full_like(r, 0.2), r) == pytest.approx(0.2 / math.sqrt(2), rel=1e-9)
    assert m.relative_rmse(np.zeros(3), np.zeros(3)) == 0.0
    assert m.relative_rmse(np.ones(3), np.zeros(3)) == math.inf


def test_window_restricts_every_metric_and_the_barriers() -> None:
    t = np.arange(11) * 0.1
    ref = np.zeros(11)
    meas = np.where(t < 0.45, 1.0, 0.1)  # large error before 0.45 s, small after
    hi = np.full(11, 0.5)
    res = SimResult("fmpy", t, {"c.r": ref, "p.y": meas, "c.hi": hi})
    whole = m.axis_metrics(res, Axis("y", "c.r", "p.y", upper="c.hi"))
    late = m.axis_metrics(res, Axis("y", "c.r", "p.y", upper="c.hi", window=(0.5, 1.0)))
    early = m.axis_metrics(res, Axis("y", "c.r", "p.y", upper="c.hi", window=(0.0, 0.4)))
    assert whole["max_abs_error"] == 1.0 and whole["barrier_violations"] == 5.0
    assert late["max_abs_error"] == pytest.approx(0.1) and late["barrier_violations"] == 0.0
    assert late["error_range"] == pytest.approx(0.0)
    assert early["mean_abs_error"] == 1.0 and early["barrier_violations"] == 5.0
    with pytest.raises(ValueError, match="no sample"):
        m.axis_metrics(res, Axis("y", "c.r", "p.y", window=(2.0, 3.0)))


def test_reversals_count_turning_points_beyond_the_dead_band() -> None:
    t = np.linspace(0.0, 1.0, 10_001)
    # A 4 Hz square wave between -1 and 1: 8 half periods, 7 moves; the first sets the
    # direction, the other 6 reverse it.
    sq = np.where(np.floor(8 * t) % 2 == 0, 1.0, -1.0)[:-1]
    assert m.reversals(sq) == 6
    assert m.reversal_rate(t[:-1], sq) == pytest.approx(6 / t[-2])
    # The same wave sampled at 10x fewer points: the count does not depend on the sampling.
    assert m.reversals(sq[::10]) == 6
    # A 3 Hz sine of amplitude 0.5: 6 turning points in 1 s.
    assert m.reversals(0.5 * np.sin(2 * np.pi * 3 * t)) == 6
    # Dither below the dead band on a slow ramp counts none; the ramp reverses once.
    ramp = np.concatenate([np.linspace(-0.5, 0.5, 500), np.linspace(0.5, 0.0, 500)])
    dither = 0.009 * np.where(np.arange(1000) % 2 == 0, 1.0, -1.0)
    assert m.reversals(ramp + dither) == 1
    # Dither beyond the dead band counts at every sample after the first move.
    assert m.reversals(0.05 * np.where(np.arange(101) % 2 == 0, 1.0, -1.0)) == 99
    assert m.reversals(np.zeros(10)) == 0
    assert m.reversals(np.array([])) == 0
    with pytest.raises(ValueError):
        m.reversals(sq, deadband=0.0)


def test_total_variation_rate() -> None:
    t = np.linspace(0.0, 2.0, 2001)
    # Once from -1 to 1 and back in 2 s: variation 4, 2 per second.
    u = np.interp(t, [0.0, 1.0, 2.0], [-1.0, 1.0, -1.0])
    assert m.total_variation_rate(t, u) == pytest.approx(2.0)
    assert m.total_variation_rate(t, np.full_like(t, 0.3)) == 0.0


def test_axis_valve_activity_needs_named_commands() -> None:
    t = np.linspace(0.0, 1.0, 1001)
    sig = {"ref.r": np.zeros_like(t), "plant.y": np.zeros_like(t),
           "c.u1": np.where(np.floor(20 * t) % 2 == 0, 1.0, -1.0),  # 10 Hz square
           "c.u2": 0.1 * np.sin(2 * np.pi * t)}
    res = SimResult("test", t, sig)
    ms = m.axis_metrics(res, Axis("x", "ref.r", "plant.y", commands=("c.u1", "c.u2")))
    # The worse of the two commands: u1 moves 20 times by 2 (the sample at t = 1 s starts a
    # 21st half period), 19 of them reversals, in 1 s.
    assert ms["command_reversals"] == pytest.approx(19.0)
    assert ms["command_variation"] == pytest.approx(40.0)
    win = m.axis_metrics(res, Axis("x", "ref.r", "plant.y", window=(0.5, 1.0),
                                   commands=("c.u2",)))
    assert win["command_reversals"] == pytest.approx(1 / 0.5)
    assert "command_reversals" not in m.axis_metrics(res, Axis("x", "ref.r", "plant.y"))
