"""Tracking-error metrics per axis, and band checks.

For an axis, e(t_i) = measured(t_i) - reference(t_i) over every recorded communication point
i = 1..N (t0 included). Metric names (used by the sidecar's ``bands``):

max_abs_error    M_e = max_i |e_i|                                   (eq. 40 of seed 002)
mean_abs_error   mu  = (1/N) sum_i |e_i|                             (eq. 40)
error_range      max_i e_i - min_i e_i (seed 000's "error extremum")
std_error        sigma = sqrt((1/N) sum_i (e_i - mu)^2)              (eq. 40, literally)
std_abs_error    sqrt((1/N) sum_i (|e_i| - mu)^2), the spread of |e| about mu
rmse             sqrt((1/N) sum_i e_i^2)
relative_rmse    rmse / sqrt((1/N) sum_i reference_i^2): how closely an estimate follows the
                 signal it estimates (inf when the reference is identically 0)
overshoot        % of the step by which measured passes the final reference (step references)
settling_time    time from start after which |e| stays within the settling band
barrier_violations  number of samples with measured outside [lower, upper]
command_variation   valve activity: max over the axis's commands u of sum_i |u_i - u_(i-1)| / T,
                 T the duration of the axis's window (the command's unit per s; a command
                 in [-1, 1] moving once from one end to the other adds 2)
command_reversals   valve activity: max over the axis's commands of the number of direction
                 reversals / T (1/s). A reversal is counted with a dead band d
                 (the axis's command_deadband, in the command's unit; by default
                 REVERSAL_DEADBAND = 0.02, 1 % of the [-1, 1] stroke): the command's
                 direction is the sign of its last move of more than d away from its last
                 extreme; a reversal is a change of that direction. Moves smaller than d
                 (numerical dither, a sample-and-hold ripple) never count, and a slow monotone
                 ramp counts none however its increments are sampled.
The two command metrics are computed only for an axis that names its commands.

About sigma: eq. (40) subtracts mu (the mean of |e|) from the *signed* e_i. That is what
``std_error`` computes. It is not a standard deviation of anything: for a zero-mean error it is
about sqrt(rmse^2 + mu^2) >= sqrt(2) mu. The paper's Table 2 has sigma < mu (PID: mu 3.1881,
sigma 1.5330 mm, ratio 0.48 = the ratio of std|e| to mean|e| of a sine), so its numbers were
computed as ``std_abs_error``. Bands taken from the tables should use ``std_abs_error``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np

from .result import SimResult
from .scenario import Axis, Band, Scenario

METRICS = (
    "max_abs_error", "mean_abs_error", "error_range", "std_error", "std_abs_error", "rmse",
    "relative_rmse", "overshoot", "settling_time", "barrier_violations", "command_variation",
    "command_reversals",
)
# Dead band of a direction reversal, in command units (commands are fractions of the stroke).
REVERSAL_DEADBAND = 0.02
Signal = np.ndarray | float


def max_abs_error(e: np.ndarray) -> float:
    return float(np.max(np.abs(e)))


def error_range(e: np.ndarray) -> float:
    return float(np.max(e) - np.min(e))


def mean_abs_error(e: np.ndarray) -> float:
    return float(np.mean(np.abs(e)))


def std_error(e: np.ndarray) -> float:
    """sigma of eq. (40) of seed 002, literally: sqrt(mean((e_i - mu)^2)), mu = mean(|e|).

    The signed error minus the mean *absolute* error; see the module docstring for why the
    paper's tables match ``std_abs_error`` instead."""
    mu = mean_abs_error(e)
    return float(np.sqrt(np.mean((np.asarray(e) - mu) ** 2)))


def std_abs_error(e: np.ndarray) -> float:
    """Population standard deviation of |e| about its mean: sqrt(mean((|e_i| - mu)^2))."""
    a = np.abs(e)
    return float(np.sqrt(np.mean((a - a.mean()) ** 2)))


def rmse(e: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.asarray(e) ** 2)))


def relative_rmse(e: np.ndarray, reference: np.ndarray) -> float:
    scale = float(np.sqrt(np.mean(np.square(reference))))
    if scale == 0.0:
        return math.inf if rmse(e) > 0.0 else 0.0
    return rmse(e) / scale


def overshoot(reference: np.ndarray, measured: np.ndarray, min_step: float = 1e-12,
              min_step_fraction: float = 1e-3) -> float:
    """Overshoot in percent of the step, for a step-like reference.

    step = reference[-1] - reference[0]; s = sign(step). The overshoot is
    100 * max(0, max_i s * (measured_i - reference[-1])) / |step|: how far the response passes
    the *final* reference in the direction of the step. NaN when there is no step: |step| <=
    min_step, or |step| <= min_step_fraction of the reference's range (a periodic reference
    that ends where it started, whose rounding residue would give a meaningless percentage).
    """
    r0, rf = float(reference[0]), float(reference[-1])
    step = rf - r0
    span = float(np.max(reference) - np.min(reference))
    if abs(step) <= min_step or abs(step) <= min_step_fraction * span:
        return math.nan
    s = 1.0 if step > 0 else -1.0
    peak = float(np.max(s * (np.asarray(measured) - rf)))
    return 100.0 * max(0.0, peak) / abs(step)


def settling_time(time: np.ndarray, e: np.ndarray, band: float) -> float:
    """Time from time[0] after which |e| <= band at every later sample.

    0 when |e| is within the band throughout; inf when the last sample is outside it. The
    settling instant is the first sample of the final run of in-band samples."""
    if band < 0:
        raise ValueError("band must be >= 0")
    outside = np.flatnonzero(np.abs(e) > band)
    if outside.size == 0:
        return 0.0
    last = int(outside[-1])
    if last == len(e) - 1:
        return math.inf
    return float(time[last + 1] - time[0])


def barrier_violations(measured: np.ndarray, lower: Signal | None, upper: Signal | None) -> int:
    """Number of samples with measured < lower or measured > upper (bounds: arrays or scalars;
    None means unbounded on that side)."""
    m = np.asarray(measured)
    bad = np.zeros(m.shape, dtype=bool)
    if lower is not None:
        bad |= m < np.asarray(lower)
    if upper is not None:
        bad |= m > np.asarray(upper)
    return int(np.count_nonzero(bad))


def total_variation_rate(time: np.ndarray, u: np.ndarray) -> float:
    """sum |u_i - u_(i-1)| over the samples, divided by the duration time[-1] - time[0]."""
    u = np.asarray(u, dtype=float)
    duration = float(time[-1] - time[0])
    if len(u) < 2 or duration <= 0.0:
        return 0.0
    return float(np.sum(np.abs(np.diff(u)))) / duration


def reversals(u: np.ndarray, deadband: float = REVERSAL_DEADBAND) -> int:
    """Number of direction reversals of ``u`` with hysteresis ``deadband``.

    Walks the samples keeping the current direction (+1, -1 or not yet known) and the extreme
    reached in it: a move of more than ``deadband`` against the direction from that extreme is
    a reversal (the direction flips and the extreme restarts there); until a direction is
    known, a move of more than ``deadband`` from the first sample sets it."""
    if deadband <= 0.0:
        raise ValueError("deadband must be > 0")
    u = np.asarray(u, dtype=float)
    if len(u) == 0:
        return 0
    direction = 0
    extreme = float(u[0])
    count = 0
    for x in u[1:]:
        x = float(x)
        if direction == 0:
            if abs(x - extreme) > deadband:
                direction = 1 if x > extreme else -1
                extreme = x
        elif direction > 0:
            if x > extreme:
                extreme = x
            elif extreme - x > deadband:
                direction, extreme, count = -1, x, count + 1
        else:
            if x < extreme:
                extreme = x
            elif x - extreme > deadband:
                direction, extreme, count = 1, x, count + 1
    return count


def reversal_rate(time: np.ndarray, u: np.ndarray, deadband: float = REVERSAL_DEADBAND) -> float:
    """Direction reversals of ``u`` (see :func:`reversals`) per second of ``time``."""
    duration = float(time[-1] - time[0])
    if duration <= 0.0:
        return 0.0
    return reversals(u, deadband) / duration


def _bound(result: SimResult, b: str | float | None) -> Signal | None:
    if b is None:
        return None
    if isinstance(b, str):
        return result[b]
    return float(b)


def axis_metrics(result: SimResult, axis: Axis, settle_fraction: float = 0.02) -> dict[str, float]:
    """All metrics of one axis. The settling band is ``settle_fraction`` of the reference's
    range (max - min over the run)."""
    r, y = result[axis.reference], result[axis.measured]
    time = result.time
    keep = np.ones(len(time), dtype=bool)
    if axis.window is not None:
        # Inclusive, with a tolerance of a small fraction of a step for the float grid.
        tol = 1e-9 * max(1.0, float(np.max(np.abs(time))))
        keep = (time >= axis.window[0] - tol) & (time <= axis.window[1] + tol)
        if not np.any(keep):
            raise ValueError(f"axis {axis.name}: no sample in its window {axis.window}")
        r, y, time = r[keep], y[keep], time[keep]
    e = y - r
    band = settle_fraction * float(np.max(r) - np.min(r))
    out = {
        "max_abs_error": max_abs_error(e),
        "mean_abs_error": mean_abs_error(e),
        "error_range": error_range(e),
        "std_error": std_error(e),
        "std_abs_error": std_abs_error(e),
        "rmse": rmse(e),
        "relative_rmse": relative_rmse(e, r),
        "overshoot": overshoot(r, y),
        "settling_time": settling_time(time, e, band),
    }
    if axis.commands:
        us = [np.asarray(result[c])[keep] for c in axis.commands]
        out["command_variation"] = max(total_variation_rate(time, u) for u in us)
        d = REVERSAL_DEADBAND if axis.command_deadband is None else axis.command_deadband
        out["command_reversals"] = max(reversal_rate(time, u, d) for u in us)
    if axis.lower is not None or axis.upper is not None:
        def cut(b: Signal | None) -> Signal | None:
            return b[keep] if isinstance(b, np.ndarray) else b
        out["barrier_violations"] = float(barrier_violations(
            y, cut(_bound(result, axis.lower)), cut(_bound(result, axis.upper))))
    return out


def compute_metrics(result: SimResult, sc: Scenario,
                    settle_fraction: float = 0.02) -> dict[str, dict[str, float]]:
    """{axis name: {metric: value}} for every axis of the scenario."""
    return {ax.name: axis_metrics(result, ax, settle_fraction) for ax in sc.axes}


def check_band(value: float | None, band: Band) -> str | None:
    """None when ``value`` is inside the band, else a message."""
    where = f"{band.axis}.{band.metric}"
    if value is None:
        return f"{where}: metric not computed (known: {', '.join(METRICS)})"
    if math.isnan(value):
        return f"{where}: value is NaN, band {band.describe()}"
    ok = True
    if band.range is not None:
        ok = band.range[0] <= value <= band.range[1]
    if band.min is not None:
        ok = ok and value >= band.min
    if band.max is not None:
        ok = ok and value <= band.max
    if ok:
        return None
    src = f" (source: {band.source})" if band.source else ""
    return f"{where} = {value:.6g}, band {band.describe()}{src}"


def check_bands(metrics: Mapping[str, Mapping[str, float]], bands: Iterable[Band]) -> list[str]:
    """Failure messages for every band not held (empty list: all hold)."""
    failures = []
    for b in bands:
        msg = check_band(metrics.get(b.axis, {}).get(b.metric), b)
        if msg is not None:
            failures.append(msg)
    return failures
