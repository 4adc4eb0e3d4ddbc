//! The harness's tracking-error metrics (`python/excavator_fmu/metrics.py`, where each is
//! defined), computed the same way over a recorded run, for the in-process master
//! ([`crate::master`]). e_i = measured_i − reference_i over every recorded point of the axis's
//! window, t0 included.
//!
//! Sums are plain left-to-right sums; numpy's are pairwise, so the two agree to rounding
//! (about 1e-15 relative), not bit for bit.

use crate::scenario::{Axis, Bound, Metric};
use std::collections::BTreeMap;

/// Dead band of a direction reversal, in command units (metrics.py `REVERSAL_DEADBAND`).
pub const REVERSAL_DEADBAND: f64 = 0.02;
/// The settling band as a fraction of the reference's range (metrics.py `settle_fraction`).
pub const SETTLE_FRACTION: f64 = 0.02;

fn mean(x: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for v in x {
        sum += v;
        n += 1;
    }
    sum / n as f64
}

/// μ of |e|.
pub fn mean_abs_error(e: &[f64]) -> f64 {
    mean(e.iter().map(|x| x.abs()))
}

/// sqrt(mean(e²)).
pub fn rmse(e: &[f64]) -> f64 {
    mean(e.iter().map(|x| x * x)).sqrt()
}

/// Percent of the step by which `measured` passes the final reference; NaN without a step
/// (|step| <= 1e-12, or <= 1e-3 of the reference's range).
pub fn overshoot(reference: &[f64], measured: &[f64]) -> f64 {
    let (r0, rf) = (reference[0], reference[reference.len() - 1]);
    let step = rf - r0;
    let span = max(reference) - min(reference);
    if step.abs() <= 1e-12 || step.abs() <= 1e-3 * span {
        return f64::NAN;
    }
    let s = step.signum();
    let peak = measured
        .iter()
        .map(|y| s * (y - rf))
        .fold(f64::NEG_INFINITY, f64::max);
    100.0 * peak.max(0.0) / step.abs()
}

/// Time from `time[0]` after which |e| <= band at every later sample (0: always inside;
/// infinity: the last sample is outside).
pub fn settling_time(time: &[f64], e: &[f64], band: f64) -> f64 {
    match e.iter().rposition(|x| x.abs() > band) {
        None => 0.0,
        Some(last) if last == e.len() - 1 => f64::INFINITY,
        Some(last) => time[last + 1] - time[0],
    }
}

/// Direction reversals of `u` with hysteresis `deadband` (metrics.py `reversals`).
pub fn reversals(u: &[f64], deadband: f64) -> usize {
    let Some((&first, rest)) = u.split_first() else {
        return 0;
    };
    let (mut direction, mut extreme, mut count) = (0i8, first, 0usize);
    for &x in rest {
        match direction {
            0 => {
                if (x - extreme).abs() > deadband {
                    direction = if x > extreme { 1 } else { -1 };
                    extreme = x;
                }
            }
            1 => {
                if x > extreme {
                    extreme = x;
                } else if extreme - x > deadband {
                    (direction, extreme, count) = (-1, x, count + 1);
                }
            }
            _ => {
                if x < extreme {
                    extreme = x;
                } else if x - extreme > deadband {
                    (direction, extreme, count) = (1, x, count + 1);
                }
            }
        }
    }
    count
}

fn max(x: &[f64]) -> f64 {
    x.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

fn min(x: &[f64]) -> f64 {
    x.iter().copied().fold(f64::INFINITY, f64::min)
}

/// The recorded signals of a run, by `component.variable`, and its time points.
pub trait Signals {
    fn time(&self) -> &[f64];
    fn signal(&self, name: &str) -> Option<&[f64]>;
}

/// Every metric of one axis, by name, as metrics.py `axis_metrics` computes them: the command
/// metrics only for an axis that names its commands, `barrier_violations` only for one with a
/// bound.
pub fn axis_metrics(run: &dyn Signals, axis: &Axis) -> Result<BTreeMap<String, f64>, String> {
    let get = |name: &str| {
        run.signal(name)
            .ok_or_else(|| format!("axis {}: {name} was not recorded", axis.name))
    };
    let time_all = run.time();
    let keep: Vec<bool> = match axis.window {
        None => vec![true; time_all.len()],
        Some((from, to)) => {
            let tol = 1e-9 * time_all.iter().fold(1.0f64, |m, t| m.max(t.abs()));
            time_all
                .iter()
                .map(|&t| t >= from - tol && t <= to + tol)
                .collect()
        }
    };
    if !keep.iter().any(|&k| k) {
        return Err(format!(
            "axis {}: no sample in its window {:?}",
            axis.name, axis.window
        ));
    }
    let cut = |x: &[f64]| -> Vec<f64> {
        x.iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .map(|(v, _)| *v)
            .collect()
    };
    let (r, y, time) = (
        cut(get(&axis.reference)?),
        cut(get(&axis.measured)?),
        cut(time_all),
    );
    let e: Vec<f64> = y.iter().zip(&r).map(|(y, r)| y - r).collect();
    let mu = mean_abs_error(&e);
    let mut out = BTreeMap::new();
    let mut put = |m: Metric, v: f64| {
        out.insert(m.name().to_owned(), v);
    };
    put(
        Metric::MaxAbsError,
        e.iter().fold(0.0f64, |m, x| m.max(x.abs())),
    );
    put(Metric::MeanAbsError, mu);
    put(Metric::ErrorRange, max(&e) - min(&e));
    put(
        Metric::StdError,
        mean(e.iter().map(|x| (x - mu).powi(2))).sqrt(),
    );
    put(
        Metric::StdAbsError,
        mean(e.iter().map(|x| (x.abs() - mu).powi(2))).sqrt(),
    );
    let rms_e = rmse(&e);
    put(Metric::Rmse, rms_e);
    let scale = rmse(&r);
    put(
        Metric::RelativeRmse,
        if scale == 0.0 {
            if rms_e > 0.0 {
                f64::INFINITY
            } else {
                0.0
            }
        } else {
            rms_e / scale
        },
    );
    put(Metric::Overshoot, overshoot(&r, &y));
    let band = SETTLE_FRACTION * (max(&r) - min(&r));
    put(Metric::SettlingTime, settling_time(&time, &e, band));
    let duration = time[time.len() - 1] - time[0];
    if !axis.commands.is_empty() {
        let (mut variation, mut reversal) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        for c in &axis.commands {
            let u = cut(get(c)?);
            let (tv, rv) = if duration <= 0.0 {
                (0.0, 0.0)
            } else {
                let total: f64 = u.windows(2).map(|w| (w[1] - w[0]).abs()).sum();
                (
                    if u.len() < 2 { 0.0 } else { total / duration },
                    reversals(&u, axis.command_deadband.unwrap_or(REVERSAL_DEADBAND)) as f64
                        / duration,
                )
            };
            variation = variation.max(tv);
            reversal = reversal.max(rv);
        }
        put(Metric::CommandVariation, variation);
        put(Metric::CommandReversals, reversal);
    }
    if axis.lower.is_some() || axis.upper.is_some() {
        let bound = |b: &Option<Bound>| -> Result<Option<Vec<f64>>, String> {
            Ok(match b {
                None => None,
                Some(Bound::Constant(c)) => Some(vec![*c; y.len()]),
                Some(Bound::Signal(s)) => Some(cut(get(s)?)),
            })
        };
        let (lower, upper) = (bound(&axis.lower)?, bound(&axis.upper)?);
        let violations = (0..y.len())
            .filter(|&i| {
                lower.as_ref().is_some_and(|l| y[i] < l[i])
                    || upper.as_ref().is_some_and(|u| y[i] > u[i])
            })
            .count();
        put(Metric::BarrierViolations, violations as f64);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_metrics_of_metrics_py_on_small_cases() {
        // The cases of tests/test_metrics.py that fix each definition.
        assert_eq!(reversals(&[0.0, 0.5, 0.0, 0.5, 0.0], REVERSAL_DEADBAND), 3);
        // A slow ramp and moves inside the dead band count none.
        let ramp: Vec<f64> = (0..100).map(|i| i as f64 * 1e-3).collect();
        assert_eq!(reversals(&ramp, REVERSAL_DEADBAND), 0);
        assert_eq!(reversals(&[0.0, 0.01, 0.0, 0.01], REVERSAL_DEADBAND), 0);
        let t = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(settling_time(&t, &[1.0, 0.5, 0.0, 0.0], 0.1), 2.0);
        assert_eq!(settling_time(&t, &[0.0, 0.0, 0.0, 1.0], 0.1), f64::INFINITY);
        assert_eq!(settling_time(&t, &[0.0; 4], 0.1), 0.0);
        assert!((overshoot(&[0.0, 1.0, 1.0], &[0.0, 1.2, 1.0]) - 20.0).abs() < 1e-12);
        assert!(overshoot(&[0.0, 1.0, 0.0], &[0.0, 1.0, 0.0]).is_nan());
        assert_eq!(mean_abs_error(&[1.0, -3.0]), 2.0);
        assert_eq!(rmse(&[3.0, -4.0, 0.0, 0.0]), 2.5);
    }
}
