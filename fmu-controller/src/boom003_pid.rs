//! Seed 003 baseline: a sampled PID on the boom angle, on the boom-family interface of
//! [`crate::boom003_arc`] (inputs `theta_d`, `theta_d_dot`, `theta_d_ddot`, `theta`,
//! `theta_dot`, `p1`, `p2`; outputs `u` (normalised valve command) and `e`). The paper has no
//! PID; this is the baseline the ARC is compared with, the seed-002 PID's structure with the
//! angle and the normalised command:
//!
//! ```text
//! e   = θ − θ_d                                  (rad)
//! u_p = −k_p e,  u_i = −Σ k_i e_{j−1} (t_j − t_{j−1}),  u_d = −k_d (θ̇ − θ̇_d)
//! u   = sat(u_p + u_i + u_d, −1, 1)              conditional-integration anti-windup
//! ```
//!
//! It shares the seed-002 PID's pieces: the sampling grid ([`crate::sampling`]), the saturation
//! events ([`crate::servo`]), the clamping anti-windup rule. No dead-band compensation: that is
//! what the ARC's eq. (25) adds (the `boom003_sine_arc_nodbi` ablation removes it from the ARC).

use crate::boom003_arc::boom003_variables;
use crate::sampling::SampleClock;
use crate::servo::{report_saturation, saturation_side};
use fmu_core::units::Unit;
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use hydraulics::saturate;
use serde::{Deserialize, Serialize};

/// Proportional gain, command (1) per rad of error.
pub const PER_RAD: Unit = Unit {
    name: "1/rad",
    base: [0, 0, 0, 0, 0, 0, 0, -1],
    display: &[],
};
/// Integral gain, per (rad·s).
pub const PER_RAD_S: Unit = Unit {
    name: "1/(rad.s)",
    base: [0, 0, -1, 0, 0, 0, 0, -1],
    display: &[],
};
/// Derivative gain, s per rad.
pub const S_PER_RAD: Unit = Unit {
    name: "s/rad",
    base: [0, 0, 1, 0, 0, 0, 0, -1],
    display: &[],
};

boom003_variables! {
    /// Variables of the seed-003 PID (after the shared boom interface).
    pub enum V {
        /// Integral part u_i (1).
        u_i = Var::REAL.local().discrete().unit(&units::ONE),
        // Tuned on boom003 with the scenario (payload 400 kg, 20 s sine; then a hand-written loop,
        // now fmu-pack/tests/closed_loops.rs), the best of a small grid (peak error, deg): kp 8 / ki 4: 4.78; kp 15: 3.63; kp 25: 3.42;
        // kp 25 / ki 20: 2.87; kp 20 / ki 40: 2.66; kp 25 / ki 80: 3.37; kp 40 or more rings
        // with the 75 ms pilot stage. The valve passes 0.36 rad/s of boom rate per unit of
        // live opening, so kp = 20 /rad is a 7 rad/s loop outside the dead band.
        /// Proportional gain kp (1/rad).
        kp = Var::real(20.0).tunable().unit(&PER_RAD).range(0.0, 1e6),
        /// Integral gain ki (1/(rad.s)).
        ki = Var::real(40.0).tunable().unit(&PER_RAD_S).range(0.0, 1e6),
        /// Derivative gain kd (s/rad).
        kd = Var::real(0.3).tunable().unit(&S_PER_RAD).range(0.0, 1e4),
        /// Sample time ts (s); 0 = sample at every communication point.
        ts = Var::real(1e-3).parameter().unit(&units::S).range(0.0, 1.0),
        /// Anti-windup by conditional integration.
        anti_windup = Var::boolean(true).tunable(),
    }
}

#[derive(Debug, Clone, Copy)]
struct Params {
    kp: f64,
    ki: f64,
    kd: f64,
    ts: f64,
    anti_windup: bool,
}

impl Params {
    fn read(v: &Values<V>) -> Params {
        Params {
            kp: v.real(V::kp),
            ki: v.real(V::ki),
            kd: v.real(V::kd),
            ts: v.real(V::ts),
            anti_windup: v.boolean(V::anti_windup),
        }
    }
}

/// The seed-003 PID. The struct is the whole controller state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Boom003Pid {
    clock: SampleClock,
    /// Time, error and unsaturated command of the last sample.
    last: Option<(f64, f64, f64)>,
    u_i: f64,
    u: f64,
    r0: f64,
    theta: f64,
    saturated: i8,
}

impl Boom003Pid {
    fn fresh(t0: f64) -> Boom003Pid {
        Boom003Pid {
            clock: SampleClock::new(t0),
            last: None,
            u_i: 0.0,
            u: 0.0,
            r0: 0.0,
            theta: 0.0,
            saturated: 0,
        }
    }

    /// Returns the unsaturated command.
    fn sample(&mut self, p: &Params, v: &Values<V>, t: f64) -> f64 {
        let (r0, r1) = (v.real(V::theta_d), v.real(V::theta_d_dot));
        let (th, w) = (v.real(V::theta), v.real(V::theta_dot));
        let e = th - r0;
        if let Some((t_prev, e_prev, u_prev)) = self.last {
            let dt = t - t_prev;
            if dt > 0.0 {
                let du = -p.ki * e_prev * dt;
                let winding = (u_prev >= 1.0 && du > 0.0) || (u_prev <= -1.0 && du < 0.0);
                if !(p.anti_windup && winding) {
                    self.u_i += du;
                }
            }
        }
        let u_unsat = -p.kp * e + self.u_i - p.kd * (w - r1);
        self.u = saturate(u_unsat, -1.0, 1.0);
        self.last = Some((t, e, u_unsat));
        self.r0 = r0;
        self.theta = th;
        u_unsat
    }

    fn write_outputs(&self, values: &mut Values<V>) {
        values.set_real(V::u, self.u);
        values.set_real(V::e, self.theta - self.r0);
        values.set_real(V::theta_ref, self.r0);
        values.set_real(V::theta_meas, self.theta);
        values.set_real(V::u_i, self.u_i);
    }
}

impl Model for Boom003Pid {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "boom003_pid",
        name: "Seed 003 PID boom controller (baseline)",
        description: "Sampled PID on the boom angle with a normalised valve command, \
                      saturation and conditional-integration anti-windup: the baseline of the \
                      seed-003 ARC, on the same interface",
        seed: "003",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "u = sat(-kp e - ki integral(e) - kd (theta_dot - theta_d_dot), -1, 1) \
            with e = theta - theta_d (rad), sampled every ts and held, forward-Euler integral \
            frozen while saturated and winding further. No dead-band compensation. The \
            reference inputs are in rad (declared unit-less, see boom003_arc).",
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Boom003Pid::fresh(ctx.start_time))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        let p = Params::read(values);
        let fresh = Boom003Pid::fresh(ctx.start_time);
        let mut preview = fresh.clone();
        preview.sample(&p, values, ctx.start_time);
        preview.write_outputs(values);
        *self = fresh;
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        StepError::check_interval("boom003_pid", t, h)?;
        let p = Params::read(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let mut next = self.clone();
            let u_unsat = next.sample(&p, values, t);
            next.clock.take(due);
            if !(u_unsat.is_finite() && next.u_i.is_finite()) {
                return Err(StepError::Discard(format!(
                    "boom003_pid: the command became non-finite at t = {t} s"
                )));
            }
            next.saturated = report_saturation(
                "boom003_pid",
                self.saturated,
                saturation_side(u_unsat, -1.0, 1.0),
                next.u,
                u_unsat,
                t,
                ctx,
            );
            *self = next;
        }
        self.write_outputs(values);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Boom003Pid>().unwrap();
    }

    /// The interface is the ARC's, in the same order (same value references).
    #[test]
    fn same_interface_as_the_arc() {
        use fmu_core::VariableSet;
        let a: Vec<_> = crate::boom003_arc::V::DECLS[..11]
            .iter()
            .map(|d| (d.name, d.causality))
            .collect();
        let b: Vec<_> = V::DECLS[..11]
            .iter()
            .map(|d| (d.name, d.causality))
            .collect();
        assert_eq!(a, b);
    }
}
