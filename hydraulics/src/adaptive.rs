//! Error-controlled sub-stepping with the Bogacki–Shampine 3(2) pair, beside the fixed RK4
//! sub-steps of [`crate::integrate`].
//!
//! # Why an embedded pair, and why this one
//!
//! The fixed sub-step of each plant is sized for its stiffest effects (the orifice's laminar
//! slope at zero valve drop, the pressure bleed past a limit, an end stop) as if they were
//! active all the time. Most of a trajectory runs with none of them active, and then the
//! sub-step is ten to a hundred times shorter than the trajectory needs. An embedded pair
//! estimates the local error of every sub-step from the stages it computes anyway, and the
//! controller takes the longest sub-step whose estimate is within the stated tolerance. When a
//! stiff mode becomes active, its growth shows in the estimate and the sub-step shrinks: an
//! explicit method under error control stays stable, at the cost of short steps while the mode
//! lasts.
//!
//! Bogacki–Shampine 3(2) (MATLAB's `ode23`) has four stages, of which the last is the first of
//! the next sub-step ("first same as last"), so an accepted sub-step costs three evaluations of
//! the right-hand side. Third order suits tolerances of 1e-4..1e-7 on hydraulic states; a
//! higher-order pair (Dormand–Prince 5(4), seven stages) pays off only at tighter tolerances
//! than the plants' parameters are known to.
//!
//! # Why not a crate
//!
//! The ODE crates looked at (`ode_solvers`' `Dopri5`, `differential-equations`' `DOPRI5`)
//! solve one interval from a solver object built for it and collect the solution in vectors.
//! Here an interval is one communication step: the controller's proposal has to survive
//! between calls and be serialised with the FMU state, the plants clamp pressures after every
//! sub-step, and nothing may allocate in a step. Carrying all that around a crate would take
//! more code than the pair itself.
//!
//! # Deterministic and restorable
//!
//! The only memory is the sub-step the controller proposes for the next communication step,
//! [`StepMemory`]. The plants keep it in their state, so it is serialised with the FMU state,
//! and a restored instance continues bit for bit. Nothing else is carried between calls: the
//! first stage of each communication step is evaluated afresh (the inputs changed), and the
//! result of a call depends only on the state, the memory, the inputs, `t` and `h`. A call
//! that fails commits nothing: the memory is returned, not written.
//!
//! # Error norm
//!
//! The estimate of state `i` is weighed against `rel · (scale_i + max(|x_i|, |x̃_i|))`, with
//! `scale_i` a magnitude the plant states for that state (a supply pressure for a pressure, a
//! stroke for a position): `rel` is a relative tolerance for states far from zero and
//! `rel · scale_i` an absolute one near zero. A sub-step is accepted when the largest weighed
//! estimate is at most 1.
//!
//! Sources: P. Bogacki, L. F. Shampine, "A 3(2) pair of Runge-Kutta formulas", Appl. Math.
//! Lett. 2 (1989) 321-325; E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary
//! Differential Equations I*, Sec. II.4 (the step-size controller and its safety factors).

use crate::integrate::{rk4_step, SubSteps, MAX_SUBSTEPS};
use serde::{Deserialize, Serialize};

/// Safety factor on the proposed sub-step (Hairer et al., II.4: 0.8-0.9).
const SAFETY: f64 = 0.9;
/// Largest growth of the sub-step from one sub-step to the next.
const MAX_GROWTH: f64 = 5.0;
/// Largest shrink on a rejection.
const MIN_SHRINK: f64 = 0.2;
/// A sub-step shorter than this fraction of the communication step ends the call with an
/// error: the controller cannot meet the tolerance (a singularity, or a state that blows up).
const MIN_FRACTION: f64 = 1e-12;

/// How a plant splits a communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Substeps<const N: usize> {
    /// Equal RK4 sub-steps of at most `max_substep` (s), as [`crate::integrate`].
    Fixed {
        /// The longest sub-step (s).
        max_substep: f64,
    },
    /// Bogacki–Shampine 3(2) sub-steps under error control.
    Adaptive {
        /// Relative tolerance of every state.
        rel: f64,
        /// Each state's magnitude, in its own unit: `rel · scale` is its absolute tolerance.
        scale: [f64; N],
        /// The first trial sub-step (s) when the memory holds none (the plant's stiff bound).
        first: f64,
    },
}

/// The sub-step the controller proposes for the next call (s); 0 when there is none yet
/// (after initialisation, or after a call in fixed mode).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepMemory {
    /// The proposal (s), 0 for none.
    pub next: f64,
}

/// The work of one call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Work {
    /// Sub-steps taken.
    pub accepted: u64,
    /// Sub-steps tried and rejected (adaptive only).
    pub rejected: u64,
    /// Evaluations of the right-hand side.
    pub evaluations: u64,
}

/// Integrates `dx/dt = f(t, x)` from `t` to `t + h`, applying `project` to the state after
/// every sub-step (the plants' clamps of pressures to their physical limits; `|_| {}` for
/// none). Returns the state at `t + h`, the memory for the next call and the work done.
///
/// In fixed mode this is [`crate::integrate`]'s loop, bit for bit, and the memory returned is
/// empty.
///
/// # Errors
/// A message when `h` or the settings are not positive and finite, when the state is not
/// finite at the end, or (adaptive) when the controller needs more than [`MAX_SUBSTEPS`]
/// sub-steps or a sub-step below 1e-12 of `h`.
pub fn advance<const N: usize, F, P>(
    f: &F,
    project: &P,
    t: f64,
    x: &[f64; N],
    h: f64,
    how: &Substeps<N>,
    memory: StepMemory,
) -> Result<([f64; N], StepMemory, Work), String>
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
    P: Fn(&mut [f64; N]),
{
    let (state, memory, work) = match *how {
        Substeps::Fixed { max_substep } => {
            let s = SubSteps::new(h, max_substep)?;
            let mut state = *x;
            for i in 0..s.count {
                state = rk4_step(f, t + i as f64 * s.dt, &state, s.dt);
                project(&mut state);
            }
            let work = Work {
                accepted: s.count,
                rejected: 0,
                evaluations: 4 * s.count,
            };
            (state, StepMemory::default(), work)
        }
        Substeps::Adaptive { rel, scale, first } => {
            controlled(f, project, t, x, h, rel, &scale, first, memory)?
        }
    };
    if state.iter().all(|v| v.is_finite()) {
        Ok((state, memory, work))
    } else {
        Err(format!(
            "the state became non-finite in the step from t = {t} s over {h} s ({} sub-steps); \
             retry with a smaller step",
            work.accepted
        ))
    }
}

/// One Bogacki–Shampine sub-step from `(t, x)` with first stage `k1 = f(t, x)`: the
/// third-order solution, its last stage `k4 = f(t + dt, x̃)` and the error estimate
/// `x̃ − x̂` against the embedded second-order solution.
fn bs32<const N: usize, F>(
    f: &F,
    t: f64,
    x: &[f64; N],
    k1: &[f64; N],
    dt: f64,
) -> ([f64; N], [f64; N], [f64; N])
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
{
    let x2: [f64; N] = core::array::from_fn(|i| x[i] + 0.5 * dt * k1[i]);
    let k2 = f(t + 0.5 * dt, &x2);
    let x3: [f64; N] = core::array::from_fn(|i| x[i] + 0.75 * dt * k2[i]);
    let k3 = f(t + 0.75 * dt, &x3);
    // x̃ = x + dt (2/9 k1 + 1/3 k2 + 4/9 k3)
    let xn: [f64; N] = core::array::from_fn(|i| {
        x[i] + dt * (2.0 / 9.0 * k1[i] + 1.0 / 3.0 * k2[i] + 4.0 / 9.0 * k3[i])
    });
    let k4 = f(t + dt, &xn);
    // x̂ = x + dt (7/24 k1 + 1/4 k2 + 1/3 k3 + 1/8 k4); x̃ − x̂:
    let err: [f64; N] = core::array::from_fn(|i| {
        dt * (-5.0 / 72.0 * k1[i] + 1.0 / 12.0 * k2[i] + 1.0 / 9.0 * k3[i] - 0.125 * k4[i])
    });
    (xn, k4, err)
}

/// The largest weighed error estimate (see the module documentation); infinite when the
/// sub-step produced a non-finite value.
fn error_norm<const N: usize>(
    x: &[f64; N],
    xn: &[f64; N],
    err: &[f64; N],
    rel: f64,
    scale: &[f64; N],
) -> f64 {
    let mut norm = 0.0f64;
    for i in 0..N {
        let w = rel * (scale[i] + x[i].abs().max(xn[i].abs()));
        let r = (err[i] / w).abs();
        if !r.is_finite() || !xn[i].is_finite() {
            return f64::INFINITY;
        }
        norm = norm.max(r);
    }
    norm
}

#[allow(clippy::too_many_arguments)]
fn controlled<const N: usize, F, P>(
    f: &F,
    project: &P,
    t: f64,
    x: &[f64; N],
    h: f64,
    rel: f64,
    scale: &[f64; N],
    first: f64,
    memory: StepMemory,
) -> Result<([f64; N], StepMemory, Work), String>
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
    P: Fn(&mut [f64; N]),
{
    if !(h.is_finite() && h > 0.0) {
        return Err(format!(
            "the communication step must be positive and finite, got {h} s"
        ));
    }
    if !(rel.is_finite() && rel > 0.0) || scale.iter().any(|s| !(s.is_finite() && *s >= 0.0)) {
        return Err(format!(
            "the tolerance must be positive and finite, got rel = {rel}, scales {scale:?}"
        ));
    }
    if !(first.is_finite() && first > 0.0) {
        return Err(format!(
            "the first sub-step must be positive and finite, got {first} s"
        ));
    }
    let end = t + h;
    let mut tc = t;
    let mut state = *x;
    let mut dt = if memory.next.is_finite() && memory.next > 0.0 {
        memory.next
    } else {
        first
    };
    let mut k1 = f(tc, &state);
    let mut work = Work {
        evaluations: 1,
        ..Work::default()
    };
    let mut rejected_last = false;
    loop {
        let remaining = end - tc;
        // The last sub-step lands on t + h exactly; a proposal within 1e-9 of the rest is
        // stretched to it rather than leaving a sliver.
        let last = dt >= remaining * (1.0 - 1e-9);
        let step = if last { remaining } else { dt };
        let (xn, k4, err) = bs32(f, tc, &state, &k1, step);
        work.evaluations += 3;
        let norm = error_norm(&state, &xn, &err, rel, scale);
        // dt_new = dt · 0.9 · norm^(−1/3), limited to [0.2, 5]·dt (Hairer et al., II.4).
        let factor = if norm == 0.0 {
            MAX_GROWTH
        } else if norm.is_finite() {
            (SAFETY * norm.powf(-1.0 / 3.0)).clamp(MIN_SHRINK, MAX_GROWTH)
        } else {
            MIN_SHRINK
        };
        if norm <= 1.0 {
            work.accepted += 1;
            let mut next = xn;
            project(&mut next);
            // After a rejection the proposal does not grow at once. A last sub-step shortened
            // to land on t + h says little about longer ones: the proposal it leaves is no
            // longer than the one it was shortened from.
            let grown = step
                * if rejected_last {
                    factor.min(1.0)
                } else {
                    factor
                };
            dt = if step < dt { grown.min(dt) } else { grown };
            rejected_last = false;
            if last {
                return Ok((next, StepMemory { next: dt }, work));
            }
            tc += step;
            // First same as last, unless the projection moved the state.
            k1 = if next == xn {
                k4
            } else {
                work.evaluations += 1;
                f(tc, &next)
            };
            state = next;
        } else {
            work.rejected += 1;
            dt = step * factor;
            rejected_last = true;
        }
        if dt < MIN_FRACTION * h || work.accepted + work.rejected > MAX_SUBSTEPS {
            return Err(format!(
                "the error control cannot meet the tolerance {rel:e} after t = {tc} s (sub-step \
                 {dt:e} s, {} sub-steps, {} rejected); the state may be singular, or the \
                 tolerance too tight",
                work.accepted, work.rejected
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::integrate;

    fn adaptive<const N: usize>(rel: f64, scale: [f64; N], first: f64) -> Substeps<N> {
        Substeps::Adaptive { rel, scale, first }
    }

    fn none<const N: usize>(_: &mut [f64; N]) {}

    /// The pair's third order: the local error of one sub-step falls as dt⁴, the estimate
    /// (the second-order difference) as dt³.
    #[test]
    fn bs32_has_order_three_and_its_estimate_order_two() {
        let f = |_t: f64, x: &[f64; 1]| [-2.0 * x[0]];
        let local = |dt: f64| {
            let k1 = f(0.0, &[1.0]);
            let (xn, _, err) = bs32(&f, 0.0, &[1.0], &k1, dt);
            ((xn[0] - (-2.0 * dt).exp()).abs(), err[0].abs())
        };
        let (a, b) = (local(0.02), local(0.01));
        assert!(((a.0 / b.0).log2() - 4.0).abs() < 0.1, "{a:?} {b:?}");
        assert!(((a.1 / b.1).log2() - 3.0).abs() < 0.1, "{a:?} {b:?}");
    }

    /// Fixed mode is `integrate`'s loop, bit for bit.
    #[test]
    fn fixed_mode_is_integrate() {
        let f = |t: f64, x: &[f64; 2]| [x[1], -x[0] + t.sin()];
        let how = Substeps::Fixed { max_substep: 0.01 };
        let (x, m, w) = advance(
            &f,
            &none,
            0.0,
            &[1.0, 0.0],
            0.2,
            &how,
            StepMemory::default(),
        )
        .unwrap();
        assert_eq!(x, integrate(&f, 0.0, &[1.0, 0.0], 0.2, 0.01).unwrap());
        assert_eq!(m, StepMemory::default());
        assert_eq!((w.accepted, w.evaluations), (20, 80));
    }

    /// The global error follows the tolerance: tighter tolerances, smaller errors, more
    /// sub-steps; at 1e-6 the oscillator after ten periods is within 1e-3.
    #[test]
    fn the_error_follows_the_tolerance() {
        let w = 2.0 * core::f64::consts::PI;
        let f = |_t: f64, x: &[f64; 2]| [x[1], -w * w * x[0]];
        let run = |rel: f64| {
            let (mut x, mut m, mut steps) = ([1.0, 0.0], StepMemory::default(), 0);
            for k in 0..100 {
                let how = adaptive(rel, [1.0, w], 1e-3);
                let r = advance(&f, &none, 0.1 * f64::from(k), &x, 0.1, &how, m).unwrap();
                (x, m, steps) = (r.0, r.1, steps + r.2.accepted);
            }
            (((x[0] - 1.0).powi(2) + (x[1] / w).powi(2)).sqrt(), steps)
        };
        let (e4, n4) = run(1e-4);
        let (e6, n6) = run(1e-6);
        assert!(e6 < 1e-3, "{e6}");
        assert!(e6 < e4 / 10.0, "{e4} {e6}");
        assert!(n6 > 3 * n4, "{n4} {n6}");
    }

    /// A stiff decay (λ = −1e5) under a slow forcing: the explicit pair stays stable on its
    /// own, by shrinking the sub-step near its stability limit, and is accurate.
    #[test]
    fn a_stiff_mode_stays_stable_and_accurate() {
        let lambda = -1e5;
        let f = |t: f64, x: &[f64; 1]| [lambda * (x[0] - t.sin())];
        let (mut x, mut m) = ([0.0], StepMemory::default());
        let mut work = 0;
        for k in 0..1000 {
            let how = adaptive(1e-6, [1.0], 1e-3);
            let r = advance(&f, &none, 1e-3 * f64::from(k), &x, 1e-3, &how, m).unwrap();
            (x, m, work) = (r.0, r.1, work + r.2.evaluations);
        }
        // x follows sin t with the lag 1/|λ|: x(1) ≈ sin(1 − 1e-5).
        assert!((x[0] - (1.0f64 - 1e-5).sin()).abs() < 1e-5, "{}", x[0]);
        // Near the limit |λ dt| ≈ 2.5 the pair takes about 40 sub-steps per ms, not 1000.
        assert!(work < 1000 * 200, "{work}");
    }

    /// The memory carries the proposal; a second call from a copied memory gives the same
    /// bits as a continued run.
    #[test]
    fn the_memory_is_the_only_state() {
        let f = |t: f64, x: &[f64; 2]| [x[1], -x[0] + t.sin()];
        let how = adaptive(1e-6, [1.0, 1.0], 1e-4);
        let (a, m, _) = advance(
            &f,
            &none,
            0.0,
            &[1.0, 0.0],
            0.1,
            &how,
            StepMemory::default(),
        )
        .unwrap();
        assert!(m.next > 1e-4, "the sub-step grew: {m:?}");
        let b1 = advance(&f, &none, 0.1, &a, 0.1, &how, m).unwrap();
        let b2 = advance(&f, &none, 0.1, &a, 0.1, &how, m).unwrap();
        assert_eq!(b1, b2);
        // Without the memory the same call starts from `first` and differs in the last bits.
        let fresh = advance(&f, &none, 0.1, &a, 0.1, &how, StepMemory::default()).unwrap();
        assert_ne!(fresh.2, b1.2);
    }

    /// The projection runs after every sub-step (here a floor at 0 on a decay that would
    /// overshoot it).
    #[test]
    fn the_projection_runs_after_every_sub_step() {
        let f = |_t: f64, _x: &[f64; 1]| [-1.0];
        let floor = |x: &mut [f64; 1]| x[0] = x[0].max(0.0);
        let how = adaptive(1e-6, [1.0], 1e-3);
        let (x, _, _) = advance(&f, &floor, 0.0, &[0.5], 1.0, &how, StepMemory::default()).unwrap();
        assert_eq!(x, [0.0]);
    }

    #[test]
    fn bad_settings_and_blow_ups_are_errors() {
        let f = |_t: f64, x: &[f64; 1]| [-x[0]];
        let m = StepMemory::default();
        for how in [
            adaptive(0.0, [1.0], 1e-3),
            adaptive(f64::NAN, [1.0], 1e-3),
            adaptive(1e-6, [-1.0], 1e-3),
            adaptive(1e-6, [1.0], 0.0),
        ] {
            assert!(
                advance(&f, &none, 0.0, &[1.0], 1e-3, &how, m).is_err(),
                "{how:?}"
            );
        }
        let how = adaptive(1e-6, [1.0], 1e-3);
        assert!(advance(&f, &none, 0.0, &[1.0], 0.0, &how, m).is_err());
        let blow_up = |_t: f64, x: &[f64; 1]| [x[0] * x[0] * 1e300];
        let e = advance(&blow_up, &none, 0.0, &[1e10], 1e-3, &how, m).unwrap_err();
        assert!(e.contains("cannot meet the tolerance"), "{e}");
    }
}
