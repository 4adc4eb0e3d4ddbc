//! Seed 001, controller C1: the PI of Sec. 5, `k_P = diag(55, 85)`, `k_I = diag(35, 75)`, on the
//! manipulator interface of [`crate::manip001`]:
//!
//! ```text
//! e = q − q_d                                   (rad, per joint)
//! u_i = −s_i (k_P,i e_i + k_I,i Σ e_i,j−1 (t_j − t_j−1)),  u_i ∈ [−10, 10] V
//! ```
//!
//! The paper does not state the units of its gains. Read as V/rad and V/(rad·s) they give a
//! position loop of k_P k_v √ΔP / (A_1 J_ha) ≈ 5 1/s on the boom, well inside what a 10 ms
//! sample allows; read per degree the loop would be 57 times faster (about 300 1/s), unstable
//! at 10 ms. `s_i` is the sign of the joint's cylinder lever (`+1`: extending the boom cylinder
//! raises the boom; `−1`: extending the arm cylinder folds the arm, q2 falls), which the paper
//! leaves in its definition of u. Integration: forward Euler over the time actually elapsed
//! between samples, frozen while the command is saturated and the error would wind it further.

use crate::manip001::{
    manip001_inputs, manip001_outputs, manip001_variables, report_joint_saturation, Inputs, U_MAX,
};
use crate::sampling::SampleClock;
use fmu_core::units::Unit;
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use hydraulics::saturate;
use serde::{Deserialize, Serialize};

/// Proportional gain unit, V/rad.
pub const V_PER_RAD: Unit = Unit {
    name: "V/rad",
    base: [1, 2, -3, -1, 0, 0, 0, -1],
    display: &[],
};
/// Integral gain unit, V/(rad.s).
pub const V_PER_RAD_S: Unit = Unit {
    name: "V/(rad.s)",
    base: [1, 2, -4, -1, 0, 0, 0, -1],
    display: &[],
};

manip001_variables! {
    /// Variables of the seed-001 PI (after the shared interface).
    pub enum V {
        /// Integral part of the boom command (V).
        u_i1 = Var::REAL.local().discrete().unit(&units::V),
        /// Integral part of the arm command (V).
        u_i2 = Var::REAL.local().discrete().unit(&units::V),
        /// Boom proportional gain k_P,1 (V/rad), Sec. 5.
        kp1 = Var::real(55.0).tunable().unit(&V_PER_RAD).range(0.0, 1e6),
        /// Arm proportional gain k_P,2 (V/rad), Sec. 5.
        kp2 = Var::real(85.0).tunable().unit(&V_PER_RAD).range(0.0, 1e6),
        /// Boom integral gain k_I,1 (V/(rad.s)), Sec. 5.
        ki1 = Var::real(35.0).tunable().unit(&V_PER_RAD_S).range(0.0, 1e6),
        /// Arm integral gain k_I,2 (V/(rad.s)), Sec. 5.
        ki2 = Var::real(75.0).tunable().unit(&V_PER_RAD_S).range(0.0, 1e6),
        /// Sign of the boom cylinder's lever (+1: a positive command raises q1).
        sign1 = Var::integer(1).parameter().range(-1.0, 1.0),
        /// Sign of the arm cylinder's lever (-1: a positive command lowers q2).
        sign2 = Var::integer(-1).parameter().range(-1.0, 1.0),
        /// Sample time ts (s), Sec. 5: 10 ms; 0 = every communication point.
        ts = Var::real(0.01).parameter().unit(&units::S).range(0.0, 1.0),
        /// Anti-windup by conditional integration.
        anti_windup = Var::boolean(true).tunable(),
    }
}

#[derive(Debug, Clone, Copy)]
struct Params {
    kp: [f64; 2],
    ki: [f64; 2],
    sign: [f64; 2],
    ts: f64,
    anti_windup: bool,
}

impl Params {
    fn read(v: &Values<V>) -> Params {
        Params {
            kp: [v.real(V::kp1), v.real(V::kp2)],
            ki: [v.real(V::ki1), v.real(V::ki2)],
            sign: [v.integer(V::sign1) as f64, v.integer(V::sign2) as f64],
            ts: v.real(V::ts),
            anti_windup: v.boolean(V::anti_windup),
        }
    }
}

/// The seed-001 PI. The struct is the whole controller state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manip001Pi {
    clock: SampleClock,
    /// Time, errors and unsaturated commands of the last sample.
    last: Option<(f64, [f64; 2], [f64; 2])>,
    u_i: [f64; 2],
    u: [f64; 2],
    /// Reference and measurement of the last sample, `[q1_d, q1, q2_d, q2]`.
    seen: [f64; 4],
    saturated: [i8; 2],
}

impl Manip001Pi {
    fn fresh(t0: f64) -> Manip001Pi {
        Manip001Pi {
            clock: SampleClock::new(t0),
            last: None,
            u_i: [0.0; 2],
            u: [0.0; 2],
            seen: [0.0; 4],
            saturated: [0; 2],
        }
    }

    /// One sample; returns the unsaturated commands.
    fn sample(&mut self, p: &Params, inp: &Inputs, t: f64) -> [f64; 2] {
        let e = [inp.q[0] - inp.r[0][0], inp.q[1] - inp.r[1][0]];
        let mut u_unsat = [0.0; 2];
        for i in 0..2 {
            if let Some((t_prev, e_prev, u_prev)) = self.last {
                let dt = t - t_prev;
                if dt > 0.0 {
                    let du = -p.sign[i] * p.ki[i] * e_prev[i] * dt;
                    let winding =
                        (u_prev[i] >= U_MAX && du > 0.0) || (u_prev[i] <= -U_MAX && du < 0.0);
                    if !(p.anti_windup && winding) {
                        self.u_i[i] += du;
                    }
                }
            }
            u_unsat[i] = -p.sign[i] * p.kp[i] * e[i] + self.u_i[i];
            self.u[i] = saturate(u_unsat[i], -U_MAX, U_MAX);
        }
        self.last = Some((t, e, u_unsat));
        self.seen = [inp.r[0][0], inp.q[0], inp.r[1][0], inp.q[1]];
        u_unsat
    }

    fn write_outputs(&self, values: &mut Values<V>) {
        let inp = Inputs {
            r: [[self.seen[0], 0.0, 0.0], [self.seen[2], 0.0, 0.0]],
            q: [self.seen[1], self.seen[3]],
            qd: [0.0; 2],
            p: [0.0; 4],
        };
        manip001_outputs!(values, V, self.u, &inp);
        values.set_real(V::u_i1, self.u_i[0]);
        values.set_real(V::u_i2, self.u_i[1]);
    }
}

impl Model for Manip001Pi {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "manip001_pi",
        name: "Seed 001 PI manipulator controller (C1)",
        description: "Controller C1 of seed 001: a sampled PI per joint, kP = diag(55, 85) \
                      V/rad, kI = diag(35, 75) V/(rad.s), +/-10 V, conditional-integration \
                      anti-windup, 10 ms sampling",
        seed: "001",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "u_i = sat(-s_i (kP_i e_i + kI_i integral(e_i)), -10, 10) V with e = q - \
            q_d (rad), s_i the sign of joint i's cylinder lever (+1 boom, -1 arm), sampled every \
            ts (10 ms) and held; forward-Euler integral frozen while saturated and winding. \
            Gains per rad (the paper states no unit; per degree the loop is unstable at 10 ms). \
            Reference inputs in rad, declared unit-less.",
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Manip001Pi::fresh(ctx.start_time))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        let p = Params::read(values);
        let inp = manip001_inputs!(values, V);
        let fresh = Manip001Pi::fresh(ctx.start_time);
        let mut preview = fresh.clone();
        preview.sample(&p, &inp, ctx.start_time);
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
        StepError::check_interval("manip001_pi", t, h)?;
        let p = Params::read(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let inp = manip001_inputs!(values, V);
            let mut next = self.clone();
            let u_unsat = next.sample(&p, &inp, t);
            next.clock.take(due);
            if !u_unsat.iter().chain(next.u_i.iter()).all(|x| x.is_finite()) {
                return Err(StepError::Discard(format!(
                    "manip001_pi: the command became non-finite at t = {t} s"
                )));
            }
            next.saturated =
                report_joint_saturation("manip001_pi", self.saturated, next.u, u_unsat, t, ctx);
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
        fmu_core::describe::check_declarations::<Manip001Pi>().unwrap();
    }

    /// A constant error: the proportional part at once, the integral growing by kI e ts per
    /// sample, with the joints' signs; saturation stops the integral.
    #[test]
    fn proportional_and_integral_parts() {
        let mut values = Values::<V>::start();
        values.set_real(V::q1_d, 0.5);
        values.set_real(V::q1, 0.49);
        values.set_real(V::q2_d, -1.0);
        values.set_real(V::q2, -0.99);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut c = Manip001Pi::instantiate(&values, &mut ctx).unwrap();
        c.initialize(&mut values, &mut ctx).unwrap();
        let mut t = 0.0;
        for _ in 0..10 {
            c.step(&mut values, t, 1e-3, &mut ctx).unwrap();
            t += 1e-3;
        }
        // Ten steps of 1 ms: only the sample at t = 0 (P only); the second is taken by the
        // step that starts at 10 ms.
        assert!((values.real(V::u1) - 55.0 * 0.01).abs() < 1e-12);
        assert!((values.real(V::u2) - 85.0 * 0.01).abs() < 1e-12);
        c.step(&mut values, t, 1e-3, &mut ctx).unwrap();
        assert!((values.real(V::u1) - (0.55 + 35.0 * 0.01 * 0.01)).abs() < 1e-12);
        assert!((values.real(V::u2) - (0.85 + 75.0 * 0.01 * 0.01)).abs() < 1e-12);
        assert!((values.real(V::e1) + 0.01).abs() < 1e-12);
        // A large error saturates, and the integral stops growing.
        values.set_real(V::q1, 0.0);
        let mut last = 0.0;
        for k in 0..200 {
            c.step(&mut values, t, 1e-3, &mut ctx).unwrap();
            t += 1e-3;
            if k == 100 {
                last = values.real(V::u_i1);
            }
        }
        assert_eq!(values.real(V::u1), 10.0);
        assert_eq!(values.real(V::u_i1), last);
    }
}
