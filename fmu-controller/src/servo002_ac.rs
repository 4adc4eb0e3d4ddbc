//! Seed 002: the adaptive backstepping controller "AC" the paper compares the BLBAC against
//! (Sec. 4, item 2), gains k01 = 2, k02 = 3, k03 = 3, with the backstepping of
//! [`crate::servo002_backstep`] and a quadratic Lyapunov function instead of barriers.
//!
//! The print:
//!
//! ```text
//! u  = −â0 y − â1 ẏ − â2 ÿ + α̇2 − k01 e3,   α2 = −k02 ẋ − α1 + α̇1 − e2,
//! α1 = −k03 e1 + ẏ,   α0 = −k01 e1,   e2 = ẏ − α1,   e3 = ÿ − α2
//! ```
//!
//! is the textbook adaptive backstepping of a third-order model
//! `y⃛ = −a0 y − a1 ẏ − a2 ÿ + b(P_L, u) u` in the coordinates (y, ẏ, ÿ) with
//! `V = ½(e1² + e2² + e3²) + ½ ãᵀΓ⁻¹ã`, garbled in places. Read (and implemented) as
//!
//! ```text
//! e1 = y − x_d,   α1 = ẋ_d − k03 e1                      (the print's "+ ẏ" is ẋ_d)
//! e2 = ẏ − α1,    α2 = α̇1 − k02 e2 − e1                  (the print's "−k02 ẋ − α1 ... − e2")
//! e3 = ÿ − α2,    u: y⃛ = α̇2 − k01 e3 − e2                 (the print drops "− e2")
//! ```
//!
//! (`α0 = −k01 e1` is not used anywhere: dropped.) The −e1 and −e2 cancel the cross terms of
//! `V`; they carry an implied 1/s², so the design does not depend on the unit of length and the
//! gains in 1/s are the paper's as they are.
//!
//! Implementation in the pressure coordinates of the plant, shared with the BLBAC: the seed-002
//! model (6) in `(y, ẏ, ÿ)` coordinates *is* that third-order model, with
//! `ÿ = f2 + g2 P_L`, `a0 = (4βe C_t/V_t)(K/m)`, `a1 = 4βe A²/(V_t m) + (4βe C_t/V_t)(B/m) + K/m`,
//! `a2 = 4βe C_t/V_t + B/m` and `b = (4βe A k/(V_t m)) √(P_s − sign(u) P_L)`. So `z1 = e1`,
//! `z2 = e2`, and `g2 z3 = g2 (P_L − α2_P) = e3` when α2_P is the pressure whose acceleration is
//! the print's α2: the shared steps with the quadratic shaping
//! `V = ½(z1²/s² + z2² + g2² s² z3²)` (s = 1 second) are the print's AC exactly. The
//! adaptation: θ = [Δa0, Δa1, Δa2], the deviations of a0, a1, a2 from the nominal model's
//! (the print's â0, â1, â2 as corrections of the known nominal values), entering
//! `ẋ3` as `ω3ᵀθ` with `ω3 = −[y, ẏ, ÿ]/g2` (ÿ from the measured P_L by the nominal model), so
//! `τ = G3 ω3 = −e3 [y, ẏ, ÿ]`, the print's law `dâ/dt = −Γ e3 [y, ẏ, ÿ]` (its sign
//! convention for â). The paper gives no Γ for the AC: defaults Γ = diag(3, 2, 1) in
//! 1/(m²s⁴), 1/(m²s²), 1/m² (the BLBAC's 3 and 2 for the first two; see the parameters), with a
//! box projection as the BLBAC (not in the paper).
//!
//! Sampling, timing, the discretisation, `t_delay`, guards and events are the shared ones: see
//! [`crate::servo002_backstep`], with one addition: the AC extrapolates the reference over the
//! hold interval to its fourth derivative (`Config::snap`), estimated by the backward
//! difference of `x_d_dddot` over the last step. The law needs the jerk at the middle of the
//! interval (`α̇2` contains `x⃛_d/g2`); held at its sampled value it is off by `(T/2) x_d''''`,
//! which makes the pressure increment of every interval wrong by `T²/2 · x_d''''/g2` (a jerk
//! disturbance `(T/2) x_d''''`, first order in T; its integral starts at `−(T/2) x⃛_d(0)`, an
//! acceleration error of 0.56 m/s² on the multi-sine, 0.12 m/s² on the sine). The
//! design's own loops (poles near −2, −3 1/s) leave such a disturbance uncorrected for
//! seconds: that, not the gains as such, gave max / mean |e| = 6.89 / 3.34 mm on the sine and
//! 21.8 / 12.6 mm on the multi-sine x 0.1 (a one-sided 2 s transient, mean |e| above the
//! reference's amplitude). Evidence (closed loop on the controller's own nominal model, exact
//! integration, adaptation on): without the snap max |e| = 7.3 / 1.6 / 0.49 mm (sine) and
//! 22.6 / 6.1 / 2.0 mm (multi-sine) at T = 1 / 0.3 / 0.1 ms, first order in T; with it 2.6 /
//! 0.30 / 0.036 mm and 1.02 / 0.10 / 0.012 mm, second order; adaptation off changes the 1 ms
//! figures by under 10 %, and the continuous design started on the reference keeps e = 0. The
//! BLBAC shares the discretisation and the estimate ([`SnapEstimate`]); its barrier and Young
//! terms make its loops an order of magnitude faster, which hid most of the same error (0.15 /
//! 0.19 mm with the jerk held, 0.14 / 0.17 mm with the snap).
//!
//! The gains are the paper's, unchanged (1/s: no unit to scale). Measured on the servo002
//! plant at h = ts = 1 ms (max / mean / std |e|): sine 3.13 / 1.17 / 0.94 mm, better than the
//! paper's Table 2 AC row (4.649 / 2.376 / 1.162); multi-sine x 0.1 0.91 / 0.45 / 0.28 mm
//! against Table 3 x 0.1 (1.034 / 0.219 / 0.261). What remains at 1 ms is second order in T:
//! the pressure under a held valve curves within the interval (ram flow `4βeA/V_t · ẏ`,
//! leakage `λ = 400 1/s`, `λT = 0.4`), which the slow loops still turn into millimetres on the
//! sine (gains x 3: 1.01 / 0.50 mm; at ts = h = 0.1 ms: 0.42 / 0.19 mm, mostly the plant's
//! difference from the nominal model).

use crate::dual::Scalar;
use crate::servo002_backstep::{
    backstep_variables, config, validate_common, Backstep, Config, Nominal, Regressor, Shaping,
    SnapEstimate,
};
use crate::units::{PER_M2, PER_M2_S2, PER_M2_S4, PER_S3};
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use serde::{Deserialize, Serialize};

backstep_variables! {
    /// Variables of the seed-002 AC (after the shared interface and the backstepping's common
    /// variables).
    pub enum V {
        // ----- outputs -------------------------------------------------------------------
        /// Estimate of theta1 = da0, the correction of the nominal a0 (1/s3).
        theta_hat1 = Var::REAL.output().discrete().unit(&PER_S3),
        /// Estimate of theta2 = da1, the correction of the nominal a1 (1/s2).
        theta_hat2 = Var::REAL.output().discrete().unit(&units::PER_S2),
        /// Estimate of theta3 = da2, the correction of the nominal a2 (1/s).
        theta_hat3 = Var::REAL.output().discrete().unit(&units::PER_S),

        // ----- parameters: gains (Sec. 4) ------------------------------------------------
        /// Gain k03 of alpha1 = x_d_dot - k03 e1 (1/s).
        k03 = Var::real(3.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// Gain k02 of alpha2 = d(alpha1)/dt - k02 e2 - e1 (1/s).
        k02 = Var::real(3.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// Gain k01 of the last step, y''' = d(alpha2)/dt - k01 e3 - e2 (1/s).
        k01 = Var::real(2.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        // Not in the paper (no Gamma for the AC).
        /// Adaptation gain Gamma_11 for da0 (1/(m2.s4)).
        gamma1 = Var::real(3.0).tunable().unit(&PER_M2_S4).range(0.0, 1e15),
        /// Adaptation gain Gamma_22 for da1 (1/(m2.s2)).
        gamma2 = Var::real(2.0).tunable().unit(&PER_M2_S2).range(0.0, 1e15),
        /// Adaptation gain Gamma_33 for da2 (1/m2).
        gamma3 = Var::real(1.0).tunable().unit(&PER_M2).range(0.0, 1e15),
        // Not in the paper. Nominal a1 = 2.1e4 1/s2, a2 = 405 1/s; a0 = 0 (K = 0), its bound
        // that of a spring of 2 MN/m through the leakage pole.
        /// Projection bound |theta_hat1| <= theta1_max (1/s3).
        theta1_max = Var::real(4e6).parameter().unit(&PER_S3).range(0.0, 1e15),
        /// Projection bound |theta_hat2| <= theta2_max (1/s2).
        theta2_max = Var::real(1e4).parameter().unit(&units::PER_S2).range(0.0, 1e12),
        /// Projection bound |theta_hat3| <= theta3_max (1/s).
        theta3_max = Var::real(200.0).parameter().unit(&units::PER_S).range(0.0, 1e9),
    }
}

/// The AC's uncertainty: the coefficients of the third-order model, `ω3 = −[y, ẏ, ÿ]/g2`.
#[derive(Debug, Clone, Copy)]
pub struct ThirdOrderModel;

impl Regressor<3> for ThirdOrderModel {
    fn omega2<S: Scalar>(&self, _x1: S, _x2: S) -> [S; 3] {
        [S::cst(0.0); 3]
    }
    fn omega3(&self, nominal: &Nominal, x1: f64, x2: f64, x3: f64) -> [f64; 3] {
        let g2 = nominal.g2();
        let y_ddot = nominal.acceleration(x1, x2, x3);
        [-x1 / g2, -x2 / g2, -y_ddot / g2]
    }
}

fn read_config(v: &Values<V>) -> Config<3, ThirdOrderModel> {
    config(
        v,
        Shaping::Quadratic,
        [v.real(V::k03), v.real(V::k02), v.real(V::k01)],
        [v.real(V::gamma1), v.real(V::gamma2), v.real(V::gamma3)],
        [
            v.real(V::theta1_max),
            v.real(V::theta2_max),
            v.real(V::theta3_max),
        ],
        ThirdOrderModel,
    )
}

/// The seed-002 AC. The struct is the whole controller state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Servo002Ac {
    core: Backstep<3>,
    /// The reference's fourth derivative for the sampled law (`Config::snap`).
    snap: SnapEstimate,
}

impl Servo002Ac {
    /// The held command u (V).
    pub fn command(&self) -> f64 {
        self.core.held().u
    }
    /// The estimate [Δa0 (1/s3), Δa1 (1/s2), Δa2 (1/s)].
    pub fn estimate(&self) -> [f64; 3] {
        self.core.theta()
    }

    fn write_outputs(&self, values: &mut Values<V>) {
        for (v, th) in [V::theta_hat1, V::theta_hat2, V::theta_hat3]
            .into_iter()
            .zip(self.core.theta())
        {
            values.set_real(v, th);
        }
    }
}

impl Model for Servo002Ac {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "servo002_ac",
        name: "Seed 002 adaptive backstepping position controller (AC)",
        description: "Adaptive backstepping controller AC of seed 002 (k01 = 2, k02 = 3, k03 = 3 \
                      1/s) on the third-order servo model, adapting its coefficients",
        seed: "002",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation:
            "The AC of seed 002 (Sec. 4): adaptive backstepping with V = (e1^2 + e2^2 + e3^2)/2 \
            on e1 = y - x_d, e2 = y_dot - alpha1, e3 = y_ddot - alpha2: alpha1 = x_d_dot - k03 \
            e1, alpha2 = d(alpha1)/dt - k02 e2 - e1, and u such that y''' = d(alpha2)/dt - k01 \
            e3 - e2 on the model y''' = -a0 y - a1 y_dot - a2 y_ddot + b(P_L, u) u, which is the \
            seed-002 plant model (6) in these coordinates (y_ddot from the measured p_load). \
            The adaptive law d(theta_hat)/dt = -Gamma e3 [y, y_dot, y_ddot] estimates theta = \
            [da0, da1, da2], the corrections of the nominal model's coefficients (parameters \
            m, area, b_visc, k_spring, v_t, beta_e, c_t, k_valve, p_s, defaults those of the \
            servo002 plant), projected onto |theta_hat_i| <= theta_max_i. Not in the paper: \
            Gamma = diag(3, 2, 1), the projection.\n\n\
            Implemented with the BLBAC's backstepping (pressure coordinates, exact derivatives \
            of the virtual controls by automatic differentiation, using x_d_dot, x_d_ddot and \
            x_d_dddot) and its sampling: the command is computed in doStep(t, h) from the \
            inputs at t and held; sample time ts (0 = every communication point); the estimate \
            is integrated by forward Euler between samples; t_delay as for the BLBAC (the \
            delay of a master that passes u on after the step). Inputs are limited to +/-1e9 \
            before use, the valve root argument to at least 1 % of P_s. Saturation of u to \
            [u_min, u_max] is reported as events.",
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Servo002Ac {
            core: Backstep::fresh(ctx.start_time),
            snap: SnapEstimate::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let cfg = read_config(values);
        self.core.initialize(&cfg, values, ctx.start_time);
        self.write_outputs(values);
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        let mut cfg = read_config(values);
        let jerk = values.real(V::x_d_dddot);
        cfg.snap = self.snap.at(t, jerk);
        self.core
            .step(Self::INFO.identifier, &cfg, values, t, h, ctx)?;
        self.snap.commit(t, jerk);
        self.write_outputs(values);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        validate_common(values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_core::testing::non_finite;

    /// The seed-002 multi-sine 50 sin(5 pi t) + 40 sin(10 pi t) + 20 sin(25 pi t) mm, scaled by
    /// 0.1 as the scenario `servo_multisine_*` runs it (amplitude m, angular frequency rad/s).
    const MULTISINE: &[(f64, f64)] = &[
        (0.005, 5.0 * std::f64::consts::PI),
        (0.004, 10.0 * std::f64::consts::PI),
        (0.002, 25.0 * std::f64::consts::PI),
    ];

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Servo002Ac>().unwrap();
    }

    #[test]
    fn defaults_are_the_papers() {
        let c = read_config(&Values::<V>::start());
        // Steps 1, 2, 3: k03, k02, k01.
        assert_eq!(c.gains, [3.0, 3.0, 2.0]);
        assert_eq!(c.shaping, Shaping::Quadratic);
        assert_eq!((c.u_min, c.u_max, c.ts), (-10.0, 10.0, 1e-3));
    }

    /// The print's AC in (y, y_dot, y_ddot): with the model exact, u makes the jerk
    /// y''' = d(alpha2)/dt - k01 e3 - e2, checked at a point off the reference.
    /// (The continuous law: ts = 0 leaves no hold interval at initialisation.)
    #[test]
    fn the_command_is_the_prints_law() {
        let mut events = Vec::new();
        let mut v = Values::<V>::start();
        v.set_real(V::ts, 0.0);
        v.set_real(V::x_d, 0.01);
        v.set_real(V::x_d_dot, 0.2);
        v.set_real(V::x_d_ddot, -3.0);
        v.set_real(V::x_d_dddot, 40.0);
        v.set_real(V::y, 0.011);
        v.set_real(V::y_dot, 0.17);
        v.set_real(V::p_load, 1.5e6);
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Ac::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        let cfg = read_config(&v);
        let n = cfg.nominal;
        let (y, yd, p) = (0.011, 0.17, 1.5e6);
        let u = v.real(V::u_unsat);
        // The plant's jerk under u: d/dt (f2 + g2 P_L) with the true (= nominal) model.
        let ydd = n.acceleration(y, yd, p);
        let p_dot = n.f3(yd, p) + n.g3(p, u.signum()) * u;
        let jerk = -(n.b / n.m) * ydd + n.g2() * p_dot;
        // The print's quantities.
        let e1 = y - 0.01;
        let a1 = 0.2 - 3.0 * e1;
        let e2 = yd - a1;
        let a1_dot = -3.0 - 3.0 * (yd - 0.2);
        let a2 = a1_dot - 3.0 * e2 - e1;
        let e3 = ydd - a2;
        // d(alpha2)/dt = d(alpha1_dot)/dt - k02 (ydd - a1_dot) - (yd - x_d_dot)
        let a1_ddot = 40.0 - 3.0 * (ydd + 3.0);
        let a2_dot = a1_ddot - 3.0 * (ydd - a1_dot) - (yd - 0.2);
        let expect = a2_dot - 2.0 * e3 - e2;
        assert!(
            (jerk - expect).abs() < 1e-9 * expect.abs().max(1.0),
            "{jerk} vs {expect}"
        );
    }

    /// The sampled law's local error over one hold interval T from a point of the design
    /// trajectory (z = 0) of the multi-sine at t = 0.3 s, on the nominal model (RK4): with the
    /// reference extrapolated to its fourth derivative the pressure error z3 at the end is
    /// third order in T (second order globally); with the jerk held (snap = 0) it is
    /// T²/2 · x_d''''/g2, second order (first order globally).
    #[test]
    fn the_snap_makes_the_sampled_law_second_order() {
        let mut cfg = read_config(&Values::<V>::start());
        let n = cfg.nominal;
        let t0 = 0.3;
        let jet = |t: f64, k: i32| -> f64 {
            // d^k/dt^k of sum a sin(w t).
            MULTISINE
                .iter()
                .map(|(a, w)| {
                    a * w.powi(k) * (w * t + f64::from(k) * std::f64::consts::FRAC_PI_2).sin()
                })
                .sum()
        };
        let reference = |t: f64| [jet(t, 0), jet(t, 1), jet(t, 2), jet(t, 3)];
        let snap = jet(t0, 4);
        let f = |x: &[f64; 3], u: f64| {
            [
                x[1],
                n.acceleration(x[0], x[1], x[2]),
                n.f3(x[1], x[2]) + n.g3(x[2], u.signum()) * u,
            ]
        };
        let r0 = reference(t0);
        let x0 = [r0[0], r0[1], (n.m * r0[2] + n.b * r0[1]) / n.area];
        let mut z3_after = |hold: f64, snap: f64| {
            cfg.snap = snap;
            let inp = crate::servo::ServoInputs {
                x_d: r0,
                y: x0[0],
                y_dot: x0[1],
                p_load: x0[2],
            };
            let u = cfg.sample(&inp, [0.0; 3], t0, hold, 0.0).u_unsat;
            let (mut x, k) = (x0, 1000);
            let dt = hold / f64::from(k);
            let add = |x: &[f64; 3], d: &[f64; 3], s: f64| -> [f64; 3] {
                std::array::from_fn(|i| x[i] + s * d[i])
            };
            for _ in 0..k {
                let k1 = f(&x, u);
                let k2 = f(&add(&x, &k1, dt / 2.0), u);
                let k3 = f(&add(&x, &k2, dt / 2.0), u);
                let k4 = f(&add(&x, &k3, dt), u);
                x = std::array::from_fn(|i| {
                    x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
            }
            let end = crate::servo::ServoInputs {
                x_d: reference(t0 + hold),
                y: x[0],
                y_dot: x[1],
                p_load: x[2],
            };
            cfg.compute(&end, [0.0; 3], t0 + hold).z[2]
        };
        let (held_1ms, held_01ms) = (z3_after(1e-3, 0.0), z3_after(1e-4, 0.0));
        let (snap_1ms, snap_01ms) = (z3_after(1e-3, snap), z3_after(1e-4, snap));
        println!(
            "z3 after T = 1, 0.1 ms: jerk held {held_1ms:e}, {held_01ms:e} Pa; \
             with the snap {snap_1ms:e}, {snap_01ms:e} Pa"
        );
        let predicted = 1e-6 / 2.0 * snap.abs() / n.g2();
        assert!(
            (held_1ms.abs() / predicted - 1.0).abs() < 0.1,
            "{held_1ms} vs {predicted}"
        );
        let ratio = held_1ms / held_01ms;
        assert!((80.0..125.0).contains(&ratio), "{ratio}");
        let ratio = snap_1ms / snap_01ms;
        assert!(
            ratio > 400.0 && snap_1ms.abs() < 0.05 * held_1ms.abs(),
            "{ratio}"
        );
    }

    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let drive = |m: &mut Servo002Ac, v: &mut Values<V>, ev: &mut Vec<String>, k: usize| {
            let t = k as f64 * 1e-3;
            let w = 5.0 * std::f64::consts::PI;
            v.set_real(V::x_d, 0.06 * (w * t).sin());
            v.set_real(V::x_d_dot, 0.06 * w * (w * t).cos());
            v.set_real(V::x_d_ddot, -0.06 * w * w * (w * t).sin());
            v.set_real(V::x_d_dddot, -0.06 * w * w * w * (w * t).cos());
            v.set_real(V::y, 0.06 * (w * t).sin() + 0.003 * (13.0 * t).sin());
            v.set_real(V::y_dot, 0.06 * w * (w * t).cos() + 0.02);
            v.set_real(V::p_load, 3e6 * (w * t).cos());
            let mut ctx = Ctx::new(None, 0.0, ev);
            m.step(v, t, 1e-3, &mut ctx).unwrap();
        };
        let mut events = Vec::new();
        let mut v = Values::<V>::start();
        v.set_real(V::ts, 2e-3);
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Ac::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        for k in 0..51 {
            drive(&mut m, &mut v, &mut events, k);
        }
        let saved = (m.clone(), v.clone());
        let bytes = postcard::to_allocvec(&m).unwrap();
        let mut tail = Vec::new();
        for k in 51..301 {
            drive(&mut m, &mut v, &mut events, k);
            tail.push(v.clone());
        }
        assert!(m.estimate().iter().all(|t| *t != 0.0));
        let restored: Servo002Ac = postcard::from_bytes(&bytes).unwrap();
        for r0 in [saved.0.clone(), restored] {
            assert_eq!(r0, saved.0);
            let (mut r, mut rv) = (r0, saved.1.clone());
            for (k, expected) in (51..301).zip(&tail) {
                drive(&mut r, &mut rv, &mut events, k);
                assert_eq!(&rv, expected, "k = {k}");
            }
            assert_eq!(r, m);
        }
    }

    #[test]
    fn no_nan_on_extreme_inputs() {
        type Case = (&'static str, fn(&mut Values<V>));
        let cases: [Case; 5] = [
            ("y far away", |v| v.set_real(V::y, 5.0)),
            ("p_load = +P_s", |v| v.set_real(V::p_load, 21e6)),
            ("p_load = -P_s", |v| v.set_real(V::p_load, -21e6)),
            ("x_d_dddot huge", |v| v.set_real(V::x_d_dddot, 1e12)),
            ("everything huge", |v| {
                v.set_real(V::x_d_dddot, 1e300);
                v.set_real(V::y_dot, -1e300);
                v.set_real(V::p_load, 1e300);
            }),
        ];
        for (name, set) in cases {
            let mut events = Vec::new();
            let mut v = Values::<V>::start();
            let mut ctx = Ctx::new(None, 0.0, &mut events);
            let mut m = Servo002Ac::instantiate(&v, &mut ctx).unwrap();
            m.initialize(&mut v, &mut ctx).unwrap();
            for k in 0..20 {
                set(&mut v);
                m.step(&mut v, k as f64 * 1e-3, 1e-3, &mut ctx).unwrap();
                assert_eq!(non_finite(&v), Vec::<String>::new(), "{name}");
                assert!(v.real(V::u).abs() <= 10.0);
            }
        }
    }
}
