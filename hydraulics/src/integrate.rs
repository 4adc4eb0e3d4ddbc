//! Fixed-step classical Runge-Kutta (RK4) over a state array `[f64; N]`: the plants' fixed
//! mode (`adaptive = false`, their default). The error-controlled mode is in
//! [`crate::adaptive`]; what follows is why the fixed one was written first and still is the
//! default.
//!
//! # Why a hand-written fixed-step integrator and not an ODE crate
//!
//! - **Deterministic.** The result of a communication step depends only on the state, the
//!   inputs, `t` and `h`. There is no error controller choosing step sizes from the history,
//!   so the same call always takes the same sub-steps.
//! - **No hidden state, so a restored FMU state reproduces bit for bit.** An adaptive solver
//!   keeps its last step size, error estimates, Nordsieck history or FSAL stage between calls;
//!   after `fmi2SetFMUstate` that memory would either be lost (a different trajectory) or have
//!   to be serialised as well. Here the plant's state array is the entire integrator state, so
//!   a clone or a deserialised copy continues exactly as the original did.
//! - **Allocation-free.** The stages are stack arrays of the const size `N`; nothing is
//!   allocated per step, which matters for masters that step at 10 kHz.
//! - **Sized from the physics.** Hydraulic plants are mildly stiff: the oil column under a
//!   mass gives a lightly damped mode at the hydraulic natural frequency
//!   `ω_h = sqrt(4 βe A² / (V_t m))`, and orifice linearisations give real poles
//!   `-4 βe (∂Q/∂p) / V_t`. RK4 is stable for `|λ dt| < 2.78` on the negative real axis and for
//!   `ω dt < 2.83` on the imaginary axis, and accurate to about 1e-6 per period for
//!   `ω dt < 0.1`. Each plant computes these numbers from its parameters and chooses its
//!   default `max_substep` well below them; [`SubSteps`] then splits any communication step
//!   into equal sub-steps no longer than that, whatever step the master uses.
//! - **Inputs are held over the communication step** (FMI co-simulation semantics), so the
//!   right-hand side is smooth within a step and a fourth-order method keeps its order.

use crate::adaptive::{advance, StepMemory, Substeps};

/// Most sub-steps one communication step may take: 10^6, which bounds the work of one
/// `fmi2DoStep` to about a second (4 right-hand sides per sub-step). A master asking for a
/// longer step than `MAX_SUBSTEPS` sub-steps cover gets an error naming the largest step
/// accepted (the plants turn it into `fmi2Discard`; the master may retry shorter steps), instead
/// of a call that cannot be cancelled and seems never to return.
pub const MAX_SUBSTEPS: u64 = 1_000_000;

/// A communication step `h` split into `count` equal sub-steps of length `dt`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubSteps {
    pub count: u64,
    pub dt: f64,
}

impl SubSteps {
    /// `count = ceil(h / max_substep)` (at least 1) and `dt = h / count`.
    ///
    /// The quotient is reduced by a relative 1e-12 before rounding up, so that a step that is
    /// an exact multiple of `max_substep` in decimal (1e-3 / 1e-5 = 100.00000000000001 in
    /// binary) is not split into one sub-step more than intended.
    /// The longest communication step that [`SubSteps::new`] accepts with sub-steps of at
    /// most `max_substep`: [`MAX_SUBSTEPS`] of them.
    pub fn largest_step(max_substep: f64) -> f64 {
        MAX_SUBSTEPS as f64 * max_substep
    }

    /// # Errors
    /// A message when `h` or `max_substep` is not positive and finite, or when `h` needs more
    /// than [`MAX_SUBSTEPS`] sub-steps (it names the largest step accepted).
    pub fn new(h: f64, max_substep: f64) -> Result<SubSteps, String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "the communication step must be positive and finite, got {h} s"
            ));
        }
        if !(max_substep.is_finite() && max_substep > 0.0) {
            return Err(format!(
                "max_substep must be positive and finite, got {max_substep} s"
            ));
        }
        let n = (h / max_substep * (1.0 - 1e-12)).ceil().max(1.0);
        if n > MAX_SUBSTEPS as f64 {
            return Err(format!(
                "a step of {h} s needs {n:e} sub-steps of at most {max_substep:e} s, more than \
                 the {MAX_SUBSTEPS} one step may take; the largest step accepted now is {:.3e} s",
                Self::largest_step(max_substep)
            ));
        }
        // In range by the check above: 1 <= n <= MAX_SUBSTEPS, an integer-valued float.
        let count = n as u64;
        Ok(SubSteps { count, dt: h / n })
    }
}

/// One classical RK4 step of `dx/dt = f(t, x)` from `(t, x)` over `dt`.
pub fn rk4_step<const N: usize, F>(f: &F, t: f64, x: &[f64; N], dt: f64) -> [f64; N]
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
{
    let half = 0.5 * dt;
    let k1 = f(t, x);
    let x2: [f64; N] = core::array::from_fn(|i| x[i] + half * k1[i]);
    let k2 = f(t + half, &x2);
    let x3: [f64; N] = core::array::from_fn(|i| x[i] + half * k2[i]);
    let k3 = f(t + half, &x3);
    let x4: [f64; N] = core::array::from_fn(|i| x[i] + dt * k3[i]);
    let k4 = f(t + dt, &x4);
    core::array::from_fn(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// Integrates `dx/dt = f(t, x)` from `t` to `t + h` in equal RK4 sub-steps of at most
/// `max_substep`. Sub-step start times are `t + i·dt` (computed, not accumulated), so the
/// result does not depend on how earlier steps were cut. A result that is not finite is an
/// error (the caller keeps its state and discards the step). It is
/// [`crate::adaptive::advance`] in fixed mode without a projection.
pub fn integrate<const N: usize, F>(
    f: &F,
    t: f64,
    x: &[f64; N],
    h: f64,
    max_substep: f64,
) -> Result<[f64; N], String>
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
{
    let how = Substeps::Fixed { max_substep };
    advance(
        f,
        &|_: &mut [f64; N]| {},
        t,
        x,
        h,
        &how,
        StepMemory::default(),
    )
    .map(|r| r.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substeps_count_is_ceil_of_the_ratio() {
        assert_eq!(SubSteps::new(1e-3, 1e-5).unwrap().count, 100);
        assert_eq!(SubSteps::new(1e-3, 3e-4).unwrap().count, 4);
        assert_eq!(SubSteps::new(1e-6, 1e-5).unwrap().count, 1);
        let s = SubSteps::new(1e-2, 1e-5).unwrap();
        assert_eq!(s.count, 1000);
        assert!((s.dt * s.count as f64 - 1e-2).abs() < 1e-15);
    }

    #[test]
    fn substeps_reject_bad_steps() {
        assert!(SubSteps::new(0.0, 1e-5).is_err());
        assert!(SubSteps::new(-1e-3, 1e-5).is_err());
        assert!(SubSteps::new(f64::NAN, 1e-5).is_err());
        assert!(SubSteps::new(1e-3, 0.0).is_err());
        assert!(SubSteps::new(1e-3, f64::INFINITY).is_err());
        assert!(SubSteps::new(1e6, 1e-8).is_err());
    }

    /// One step takes at most 10^6 sub-steps; beyond, the message names the largest step.
    #[test]
    fn substeps_are_capped_at_a_million() {
        assert_eq!(MAX_SUBSTEPS, 1_000_000);
        assert_eq!(SubSteps::new(10.0, 1e-5).unwrap().count, 1_000_000);
        for (h, dt) in [(10.001, 1e-5), (1000.0, 1e-5), (1e20, 1e-4), (1.0, 1e-8)] {
            let e = SubSteps::new(h, dt).unwrap_err();
            let largest = format!("the largest step accepted now is {:.3e} s", 1e6 * dt);
            assert!(e.contains(&largest), "{h} / {dt}: {e}");
        }
        assert!((SubSteps::largest_step(1e-5) - 10.0).abs() < 1e-12);
    }

    /// dx/dt = λ x, x(0) = 1: the global error at t = 1 must fall as dt⁴.
    #[test]
    fn rk4_has_order_four_on_an_exponential() {
        let lambda = -2.0;
        let f = |_t: f64, x: &[f64; 1]| [lambda * x[0]];
        let exact = (lambda * 1.0f64).exp();
        let err = |n: u32| {
            let x = integrate(&f, 0.0, &[1.0], 1.0, 1.0 / f64::from(n)).unwrap();
            (x[0] - exact).abs()
        };
        let (e1, e2, e3) = (err(16), err(32), err(64));
        let order1 = (e1 / e2).log2();
        let order2 = (e2 / e3).log2();
        assert!((order1 - 4.0).abs() < 0.1, "observed order {order1}");
        assert!((order2 - 4.0).abs() < 0.1, "observed order {order2}");
    }

    /// A time-dependent right-hand side exercises the stage times: dx/dt = cos t.
    #[test]
    fn rk4_uses_the_stage_times() {
        let f = |t: f64, _x: &[f64; 1]| [t.cos()];
        let x = integrate(&f, 0.5, &[0.0], 1.0, 0.01).unwrap();
        let exact = 1.5f64.sin() - 0.5f64.sin();
        assert!((x[0] - exact).abs() < 1e-10);
    }

    /// An undamped oscillator at ω dt = 0.05 over 10 periods: RK4 loses energy as
    /// (ω dt)⁶/72 per step (1e-9 here) and its phase error is (ω dt)⁵/120 per step.
    #[test]
    fn rk4_on_an_oscillator() {
        let w = 2.0 * core::f64::consts::PI;
        let f = |_t: f64, x: &[f64; 2]| [x[1], -w * w * x[0]];
        let x = integrate(&f, 0.0, &[1.0, 0.0], 10.0, 0.05 / w).unwrap();
        let energy = x[0] * x[0] + (x[1] / w).powi(2);
        let phase = (x[1] / w).atan2(x[0]);
        assert!((energy - 1.0).abs() < 1e-6, "{energy}");
        assert!(phase.abs() < 1e-5, "{phase}");
        assert!(energy < 1.0, "RK4 is dissipative on the imaginary axis");
    }

    /// Splitting a run into several calls gives the same bits as one call with the same
    /// sub-steps: the integrator carries nothing between calls.
    #[test]
    fn no_hidden_state_between_calls() {
        let f = |t: f64, x: &[f64; 2]| [x[1], -x[0] + t.sin()];
        let once = integrate(&f, 0.0, &[1.0, 0.0], 0.2, 0.01).unwrap();
        let a = integrate(&f, 0.0, &[1.0, 0.0], 0.1, 0.01).unwrap();
        let replay = integrate(&f, 0.0, &[1.0, 0.0], 0.1, 0.01).unwrap();
        assert_eq!(a, replay);
        let b = integrate(&f, 0.1, &a, 0.1, 0.01).unwrap();
        assert!((b[0] - once[0]).abs() < 1e-14 && (b[1] - once[1]).abs() < 1e-14);
    }

    #[test]
    fn a_non_finite_result_is_an_error() {
        let blow_up = |_t: f64, x: &[f64; 1]| [x[0] * x[0] * 1e300];
        let e = integrate(&blow_up, 0.0, &[1e10], 1e-3, 1e-4).unwrap_err();
        assert!(e.contains("non-finite"), "{e}");
        assert!(integrate(&|_t, x: &[f64; 1]| [-x[0]], 0.0, &[1.0], 1e-3, 1e-4).is_ok());
    }
}
