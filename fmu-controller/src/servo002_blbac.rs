//! Seed 002: the barrier Lyapunov based adaptive backstepping controller (BLBAC) of eqs. (9)-(39),
//! with the gains of Sec. 4 (k1 = 2, k2 = 3, β1 = 5, β2 = 7, p = 2, Γ = diag(3, 2)) and the
//! time-varying asymmetric position constraint of Fig. 2,
//! `k_c^l(t) = −60 + 40 sin(5πt) mm < y < k_c^u(t) = 80 + 40 sin(5πt) mm`.
//! The backstepping itself is shared with the AC ([`crate::servo002_backstep`]); this module is
//! the barrier design, its parameters and the FMU.
//!
//! # Design (the derivation the print garbles)
//!
//! Model (6)-(8) with `x = [y, ẏ, P_L]`, `f2 = −(K x1 + B x2)/m`, `g2 = A/m` (the print's
//! `(A + f)/m` is a typo: `A` is an area and `f` a force, so they cannot add), `f3 = −(4βe/V_t)(A x2 + C_t x3)`,
//! `g3 = (4βe k/V_t) √(P_s − sign(u) x3)` (the print multiplies `g3` by `u` once too often).
//! Uncertainty (9), `f_i = φ_iᵀθ`: the print does not say which parameters; here the uncertain
//! part of `f2` beyond the nominal `K, B` (Remark 1 names both uncertain),
//!
//! ```text
//! ẋ2 = f2 + g2 x3 + ω2ᵀθ,   ω2 = −[x1, x2],   θ = [ΔK/m (1/s2), ΔB/m (1/s)]
//! ```
//!
//! which is what the two entries of Γ = diag(3, 2) and the `−θ̂ᵀω2` of (29)-(30) fit; θ̂ starts at
//! 0, the nominal model.
//!
//! Barriers (10)-(13), (15)-(17): for each error `z_i` with widths `k_ai, k_bi` (the side's
//! width `k_i = k_bi` for `z_i > 0`, `k_ai` otherwise), `ξ_i = z_i/k_i`, `ν_i = 1/(1 − ξ_i^2p)`,
//! `W_i = (1/2p) log ν_i`, and `G_i = ∂W_i/∂z_i = ν_i ξ_i^(2p−1)/k_i` (the print's
//! `μ_i z_i^(2p−1)`, `μ_i = ν_i/k_i^2p` of (12)). With
//! `k_i^u = √((k̇_ai/k_ai)² + (k̇_bi/k_bi)² + β_i)` (13), `dW_i/dt = G_i (ż_i − z_i k̇_i/k_i)`
//! (18), and `−(k_i^u + k̇_i/k_i) G_i z_i ≤ 0` (the "note that" after (21)).
//!
//! Step 1 (14)-(25). `z1 = x1 − x_d`, `k_a1 = x_d − k_c^l`, `k_b1 = k_c^u − x_d` (16), so the
//! barrier `−k_a1 < z1 < k_b1` is the constraint `k_c^l < y < k_c^u`.
//!
//! ```text
//! (19)  α1 = ẋ_d − (k1 + k1^u(t)) z1 + Φ1,   Φ1 = −((2p−1)/2p)(k_2/k_1) z1
//! (22)  dW1/dt ≤ G1 z2 − k1 ν1 ξ1^2p + G1 Φ1
//! (24)  G1 z2 = (k_2/k_1) ν1 ξ1^(2p−1) ξ2 ≤ (k_2/k_1) ν1 [((2p−1)/2p) ξ1^2p + ξ2^2p/2p]
//! (25)  dW1/dt ≤ −k1 ν1 ξ1^2p + (k_2/k_1) ν1 ξ2^2p/2p
//! ```
//!
//! (k_2 = z2's barrier width.) The print's `Φ1 = −lg(x1) z1` is garbled; (22)→(25) only hold
//! with `Φ1` cancelling the `(2p−1)/2p` half of Young's bound (24), which gives the `Φ1` above.
//!
//! Departure: Young's inequality (23) is applied to the normalised errors `ξ_i`, not to `z_i`
//! as (24) prints it. `z1^(2p−1) z2 ≤ ((2p−1)/2p) z1^2p + z2^2p/2p` adds m⁴ to (m/s)⁴: it is a
//! valid inequality in one unit system only, and the controller built on it changes with the
//! unit of length (the print's `μ1 z2/(2p μ2)` term of (29) scales as (k_b2/k_b1)⁴, in s⁻⁴ as a
//! gain in s⁻¹). In `ξ` the bound is dimensionless and the design is the same in mm and m, so
//! every gain of Sec. 4 has a unit free of length and pressure (k_i in 1/s, β_i in 1/s²,
//! Γ in 1/s⁴ and 1/s²) and the paper's values apply to the SI plant as they are: NO gain is
//! rescaled.
//!
//! Step 2 (26)-(34). `z2 = x2 − α1`, `ż2 = f2 + g2 x3 + ω2ᵀθ − α̇1`, and
//!
//! ```text
//! (29)  α2 = (1/g2) [−f2 − θ̂ᵀω2 + α̇1 − (k2 + k2^u) z2 + Φ2 + Y12]
//!       Φ2  = −((2p−1)/2p)(g2 k_3/k_2) z2          (the z2-z3 cross term, as Φ1)
//!       Y12 = −(k_2/k_1)(ν1/ν2) z2/2p              (cancels the ξ2^2p/2p of (25))
//! (30)  ż2 = g2 z3 − (k2 + k2^u) z2 + Φ2 + Y12 − θ̃ᵀω2,   θ̃ = θ̂ − θ
//! (34)  dW12/dt ≤ −Σ_{j≤2} k_j ν_j ξ_j^2p + (g2 k_3/k_2) ν2 ξ3^2p/2p − G2 θ̃ᵀω2
//! ```
//!
//! The print's `∂α1/∂x1 x2 + Σ_j ∂α1/∂ζ1^(j) ζ1^(j+1)` (ζ1 = [x_d, k_a1, k_b1]) is `α̇1`, exact
//! because α1 depends on `x1` (whose rate `x2` is measured) and the reference and constraint
//! only; the print's `∂α1/∂θ̂ Γτ2` is zero, α1 has no θ̂; its `−μ1 z2/(2pμ2)` is `Y12` in the
//! normalised form. The print sets the last terms outside the `1/g2` bracket; they are
//! accelerations and belong inside.
//!
//! Step 3 (35)-(39): `z3 = x3 − α2`, `ż3 = f3 + g3 u − α̇2`, with `α̇2` split into its value
//! along the estimated flow (`ẋ2` with θ̂, `dθ̂/dt` the law) and `−∂α2/∂x2 ω2ᵀθ̃`:
//!
//! ```text
//! (35)  u  = (1/g3) [−f3 + α̇2 − (k3 + k3^u) z3 + Y23],   Y23 = −(g2 k_3/k_2)(ν2/ν3) z3/2p
//! (36)  dθ̂/dt = Γ τ3,   τ3 = G2 ω2 − G3 ∂α2/∂x2 ω2         (tuning function)
//! (37)  V  = W1 + W2 + W3 + ½ θ̃ᵀ Γ⁻¹ θ̃
//! (39)  dV/dt ≤ −Σ_{j=1..3} k_j ν_j ξ_j^2p ≤ 0
//! ```
//!
//! ((37) prints `θ̃ᵀθ̃/2` but (38) uses `Γ⁻¹`: Γ⁻¹ here, without which (36) would not cancel
//! the θ̃ terms. (38) is garbled beyond use; the above is what (36) must be for (39).) `g3 > 0`,
//! so `sign(u)` in `g3` is the sign of the bracket.
//!
//! Parameters Sec. 4 does not give: k3 = k2 = 3, β3 = β2 = 7 (the paper's last step gains); the
//! barriers of z2 and z3 (the theory has one in every step; Sec. 4 only constrains the
//! position): constant and symmetric, so `k_i^u = √β_i`, with half-widths z2_max = 1 m/s (about
//! the sine's peak velocity 0.94 m/s) and z3_max = P_s = 21 MPa. With them the cross-term
//! cancellations add gains of (3/4)(k_2/k_1) = 7.5..19 1/s on z1, (3/4) g2 k_3/k_2 = 25 1/s on
//! z2 and (1/4) g2 k_3/k_2 = 8 1/s on z3 to the paper's `k_i + k_i^u`.
//!
//! Adaptation: (36) is projected onto `|θ̂_i| ≤ theta_max_i` (not in the paper; see the shared
//! module). With p = 2 the law is cubic in the errors (`G_i ∝ ξ_i³`): for errors of a few per
//! cent of the barrier widths θ̂ moves very little, in any unit system.
//!
//! # Implementation
//!
//! Sampled like the PID (ts = 1 ms; `u` from the inputs at `t` in `step(t, h)`); the estimate
//! integrates `Γτ3` by forward Euler over each hold interval. The held command is the
//! model-based discretisation of the continuous law described in
//! [`crate::servo002_backstep`] ("Discretisation"): evaluated and held as printed, the law
//! tracks the sine with 12 mm of error instead of 0.15 mm. `t_delay` (default 0) is for a
//! master that passes u on one step late (libcosim: set it to h). `α̇1`, `α̇2`, `∂α2/∂x2` are exact
//! derivatives by dual numbers (the jerk input `x_d_dddot` and the constraint's third
//! derivative enter `α̇2`). Outputs: `u`, `e`, `z1`, the constraint `kcl`, `kcu` (known functions
//! of time, given at the end of each step, `t + h`, where the master reads them together with
//! the plant's `y(t + h)`), `barrier` = W1 and `theta_hat1`, `theta_hat2`.
//!
//! Leaving the barrier: if `|z_i/k_i| ≥ 1` (or the reference itself leaves the constraint,
//! `k_a1` or `k_b1 < 0.1 mm`), the log barrier is singular. The controller then evaluates it at
//! `ξ_i = ±0.99` (and the width at 0.1 mm): `u` stays finite and pushes back with the barrier's
//! largest gain, `barrier_flags` (bit i: z_(i+1)) says which, and an event is logged on leaving
//! and on returning. It never produces NaN and never panics; a command that would still not be
//! finite discards the step (`fmi2Discard`) with the state unchanged.

use crate::dual::Scalar;
use crate::servo002_backstep::{
    backstep_variables, config, validate_common, Backstep, Barrier, Config, Nominal, Regressor,
    Shaping, Sinusoid, SnapEstimate,
};
use crate::units::PER_S4;
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

backstep_variables! {
    /// Variables of the seed-002 BLBAC (after the shared interface and the backstepping's
    /// common variables).
    pub enum V {
        // ----- outputs -------------------------------------------------------------------
        /// Lower position constraint k_c^l(t) = kcl_a + kcl_b sin(kc_omega t) at the end of
        /// the last step (m).
        kcl = Var::REAL.output().unit(&units::M).nominal(0.01),
        /// Upper position constraint k_c^u(t) = kcu_a + kcu_b sin(kc_omega t) at the end of
        /// the last step (m).
        kcu = Var::REAL.output().unit(&units::M).nominal(0.01),
        /// Barrier value W1 = log(1/(1 - (z1/k)^2p))/2p of eq. (17) at the last sample (1);
        /// grows without bound as z1 nears a constraint.
        barrier = Var::REAL.output().discrete().unit(&units::ONE),
        /// Estimate of theta1 = dK/m, the spring stiffness beyond the nominal per unit mass
        /// (1/s2).
        theta_hat1 = Var::REAL.output().discrete().unit(&units::PER_S2),
        /// Estimate of theta2 = dB/m, the viscous friction beyond the nominal per unit mass
        /// (1/s).
        theta_hat2 = Var::REAL.output().discrete().unit(&units::PER_S),

        // ----- locals --------------------------------------------------------------------
        /// Barriers left at the last sample: bit 0 z1 (or the reference outside the
        /// constraint), bit 1 z2, bit 2 z3; 0 = all inside.
        barrier_flags = Var::INTEGER.local().discrete(),

        // ----- parameters: gains (Sec. 4) ------------------------------------------------
        /// Step-1 gain k1 (1/s).
        k1 = Var::real(2.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// Step-2 gain k2 (1/s).
        k2 = Var::real(3.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        // Not in Sec. 4 (which gives the gains of steps 1 and 2 only): k2's value.
        /// Step-3 gain k3 (1/s).
        k3 = Var::real(3.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// beta1 of k1^u(t) = sqrt((dk_a1/k_a1)^2 + (dk_b1/k_b1)^2 + beta1), eq. (13) (1/s2).
        beta1 = Var::real(5.0).parameter().unit(&units::PER_S2).range(1e-6, 1e8),
        /// beta2 of k2^u, eq. (13) (1/s2).
        beta2 = Var::real(7.0).parameter().unit(&units::PER_S2).range(1e-6, 1e8),
        // Not in Sec. 4: beta2's value.
        /// beta3 of k3^u, eq. (13) (1/s2).
        beta3 = Var::real(7.0).parameter().unit(&units::PER_S2).range(1e-6, 1e8),
        /// Barrier exponent p of eq. (15), a positive integer.
        p = Var::integer(2).parameter().range(1.0, 4.0),
        /// Adaptation gain Gamma_11 for theta1 (1/s4).
        gamma1 = Var::real(3.0).tunable().unit(&PER_S4).range(0.0, 1e12),
        /// Adaptation gain Gamma_22 for theta2 (1/s2).
        gamma2 = Var::real(2.0).tunable().unit(&units::PER_S2).range(0.0, 1e12),
        // Not in the paper. dK up to 2 MN/m, dB up to 5 kN.s/m on the 200 kg load.
        /// Projection bound |theta_hat1| <= theta1_max (1/s2).
        theta1_max = Var::real(1e4).parameter().unit(&units::PER_S2).range(0.0, 1e12),
        /// Projection bound |theta_hat2| <= theta2_max (1/s).
        theta2_max = Var::real(25.0).parameter().unit(&units::PER_S).range(0.0, 1e9),

        // ----- parameters: barriers ------------------------------------------------------
        // Fig. 2 of seed 002: k_c^l = -60 + 40 sin(5 pi t) mm, k_c^u = 80 + 40 sin(5 pi t) mm.
        /// Constant part a of the lower constraint k_c^l(t) = a + b sin(w t) (m).
        kcl_a = Var::real(-0.06).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Amplitude b of the lower constraint (m).
        kcl_b = Var::real(0.04).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Constant part a of the upper constraint k_c^u(t) = a + b sin(w t) (m).
        kcu_a = Var::real(0.08).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Amplitude b of the upper constraint (m).
        kcu_b = Var::real(0.04).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Angular frequency w of both constraints (rad/s).
        kc_omega = Var::real(5.0 * PI).parameter().unit(&units::RAD_PER_S).range(0.0, 1e5),
        // Not in Sec. 4 (it constrains the position only): about the sine's peak velocity.
        /// Half-width of the barrier on z2 = y_dot - alpha1 (m/s).
        z2_max = Var::real(1.0).parameter().unit(&units::M_PER_S).range(1e-6, 1e3),
        // Not in Sec. 4: the supply pressure.
        /// Half-width of the barrier on z3 = p_load - alpha2 (Pa).
        z3_max = Var::real(21e6).parameter().unit(&units::PA).range(1.0, 1e9),
    }
}

/// The BLBAC's uncertainty: `ω2 = −[x1, x2]`, `θ = [ΔK/m, ΔB/m]`.
#[derive(Debug, Clone, Copy)]
pub struct SpringAndFriction;

impl Regressor<2> for SpringAndFriction {
    fn omega2<S: Scalar>(&self, x1: S, x2: S) -> [S; 2] {
        [-x1, -x2]
    }
    fn omega3(&self, _: &Nominal, _: f64, _: f64, _: f64) -> [f64; 2] {
        [0.0; 2]
    }
}

/// The constraint functions k_c^l, k_c^u.
fn constraint(v: &Values<V>) -> (Sinusoid, Sinusoid) {
    let omega = v.real(V::kc_omega);
    (
        Sinusoid {
            a: v.real(V::kcl_a),
            b: v.real(V::kcl_b),
            omega,
        },
        Sinusoid {
            a: v.real(V::kcu_a),
            b: v.real(V::kcu_b),
            omega,
        },
    )
}

/// `k_c^u − k_c^l = (a_u − a_l) + (b_u − b_l) sin(ω t) > 0` for every t. Checked at
/// initialisation, not in `validate`: a master sets the four parameters one at a time, and the
/// constraint may be empty between two of those calls.
fn check_constraint(v: &Values<V>) -> Result<(), String> {
    let (lower, upper) = constraint(v);
    let gap = upper.a - lower.a;
    if gap <= (upper.b - lower.b).abs() {
        return Err(format!(
            "the constraint is empty at some time: kcu_a - kcl_a = {gap} m must exceed \
             |kcu_b - kcl_b| = {} m",
            (upper.b - lower.b).abs()
        ));
    }
    Ok(())
}

fn read_config(v: &Values<V>) -> Config<2, SpringAndFriction> {
    let (lower, upper) = constraint(v);
    let shaping = Shaping::Barrier(Barrier {
        p: v.integer(V::p),
        beta: [v.real(V::beta1), v.real(V::beta2), v.real(V::beta3)],
        width2: v.real(V::z2_max),
        width3: v.real(V::z3_max),
        lower,
        upper,
    });
    config(
        v,
        shaping,
        [v.real(V::k1), v.real(V::k2), v.real(V::k3)],
        [v.real(V::gamma1), v.real(V::gamma2)],
        [v.real(V::theta1_max), v.real(V::theta2_max)],
        SpringAndFriction,
    )
}

/// The seed-002 BLBAC. The struct is the whole controller state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Servo002Blbac {
    core: Backstep<2>,
    /// The reference's fourth derivative for the sampled law (`Config::snap`).
    snap: SnapEstimate,
}

impl Servo002Blbac {
    /// The held command u (V).
    pub fn command(&self) -> f64 {
        self.core.held().u
    }
    /// The estimate [θ̂1 (1/s2), θ̂2 (1/s)].
    pub fn estimate(&self) -> [f64; 2] {
        self.core.theta()
    }

    /// The BLBAC's own outputs; the constraint at `t_end`, the end of the step.
    fn write_outputs(&self, values: &mut Values<V>, t_end: f64) {
        let (lower, upper) = constraint(values);
        values.set_real(V::kcl, lower.value(t_end));
        values.set_real(V::kcu, upper.value(t_end));
        let held = self.core.held();
        values.set_real(V::barrier, held.barrier);
        values.set_integer(V::barrier_flags, i32::from(held.outside));
        let [a, b] = self.core.theta();
        values.set_real(V::theta_hat1, a);
        values.set_real(V::theta_hat2, b);
    }
}

impl Model for Servo002Blbac {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "servo002_blbac",
        name: "Seed 002 BLBAC position controller",
        description: "Time-varying asymmetric barrier Lyapunov based adaptive backstepping \
                      controller of seed 002 (k1 = 2, k2 = 3 1/s, beta1 = 5, beta2 = 7 1/s2, p = \
                      2, Gamma = diag(3, 2)), position constrained to k_c^l(t) < y < k_c^u(t)",
        seed: "002",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation:
            "The BLBAC of seed 002, eqs. (9)-(39): three-step adaptive backstepping on the model \
            x = [y, y_dot, P_L] with a log-type barrier Lyapunov function W_i = log(1/(1 - \
            xi_i^2p))/2p on each error, xi_i = z_i/k_i. Step 1 constrains the position to \
            k_c^l(t) < y < k_c^u(t) (k_c = a + b sin(w t); default the paper's -60 + 40 sin(5 pi \
            t) and 80 + 40 sin(5 pi t) mm) through the time-varying asymmetric widths k_a1 = x_d \
            - k_c^l, k_b1 = k_c^u - x_d; z2 = y_dot - alpha1 and z3 = P_L - alpha2 have \
            constant barriers z2_max, z3_max. Gains k_i + k_i^u(t), k_i^u = sqrt((dk_a/k_a)^2 + \
            (dk_b/k_b)^2 + beta_i) (eq. (13)); the cross terms are cancelled through Young's \
            inequality on the normalised errors xi_i, which makes every gain independent of \
            the length and pressure units, so the paper's gains are used unchanged. The \
            adaptive law (tuning function, projected onto |theta_hat_i| <= theta_max_i) \
            estimates theta = [dK/m, dB/m], the spring and friction beyond the nominal model \
            (parameters m, area, b_visc, k_spring, v_t, beta_e, c_t, k_valve, p_s, defaults \
            those of the servo002 plant). Not in the paper: k3 = 3, beta3 = 7, z2_max = 1 m/s, \
            z3_max = 21 MPa, the projection.\n\n\
            Sampling as the seed-002 PID: the command is computed in doStep(t, h) from the \
            inputs at t and held; sample time ts (0 = every communication point); the estimate \
            is integrated by forward Euler between samples. The derivatives of the virtual \
            controls are exact (automatic differentiation), using x_d_dot, x_d_ddot and \
            x_d_dddot. Outputs kcl and kcu are the constraint at the end of each step (t + h). \
            The law assumes the plant applies u from the sample on (Gauss-Seidel master, \
            controller before plant); t_delay is the delay of a master that passes u on later \
            (one step for a Jacobi master such as libcosim), predicted across.\n\n\
            Guards: when an error leaves its barrier (|xi| >= 1, or the reference leaves the \
            constraint) the barrier is evaluated at |xi| = 0.99 and the width at 0.1 mm or \
            more, so u stays finite and pushes back; barrier_flags says which, and events \
            report leaving and returning. Inputs are limited to +/-1e9 before use, the valve \
            root argument to at least 1 % of P_s. Saturation of u to [u_min, u_max] is \
            reported as events.",
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Servo002Blbac {
            core: Backstep::fresh(ctx.start_time),
            snap: SnapEstimate::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        check_constraint(values)?;
        let cfg = read_config(values);
        self.core.initialize(&cfg, values, ctx.start_time);
        self.write_outputs(values, ctx.start_time);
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
        self.write_outputs(values, t + h);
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
    use fmu_core::VariableSet;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Servo002Blbac>().unwrap();
    }

    /// The paper's gains and constraint, in SI.
    #[test]
    fn defaults_are_the_papers() {
        let v = Values::<V>::start();
        let c = read_config(&v);
        assert_eq!(c.gains, [2.0, 3.0, 3.0]);
        assert_eq!(c.gamma, [3.0, 2.0]);
        let Shaping::Barrier(b) = c.shaping else {
            panic!("a barrier design")
        };
        assert_eq!((b.p, b.beta[0], b.beta[1]), (2, 5.0, 7.0));
        assert_eq!(
            (b.lower.a, b.lower.b, b.upper.a, b.upper.b),
            (-0.06, 0.04, 0.08, 0.04)
        );
        assert_eq!(b.lower.omega, 5.0 * PI);
        // The nominal model is the plant's default.
        let plant = Values::<fmu_plant::servo002::V>::start();
        use fmu_plant::servo002::V as P;
        let n = c.nominal;
        for (mine, theirs) in [
            (n.m, P::m),
            (n.area, P::area),
            (n.b, P::b_visc),
            (n.k_spring, P::k_spring),
            (n.v_t, P::v_t),
            (n.beta_e, P::beta_e),
            (n.c_t, P::c_t),
            (n.k_v, P::k_valve),
            (n.p_s, P::p_s),
        ] {
            assert_eq!(mine, plant.real(theirs), "{theirs:?}");
        }
        assert_eq!((c.u_min, c.u_max, c.ts), (-10.0, 10.0, 1e-3));
        // The outputs the scenario's barriers read.
        for n in ["kcl", "kcu", "z1", "barrier", "theta_hat1", "theta_hat2"] {
            assert!(V::DECLS.iter().any(|d| d.name == n), "{n}");
        }
    }

    /// A clone taken mid-run (what fmi2GetFMUstate stores) and a serialised copy continue bit
    /// for bit.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let drive = |m: &mut Servo002Blbac, v: &mut Values<V>, ev: &mut Vec<String>, k: usize| {
            let t = k as f64 * 1e-3;
            let w = 5.0 * PI;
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
        v.set_real(V::gamma2, 1e6);
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Blbac::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        for k in 0..51 {
            drive(&mut m, &mut v, &mut events, k);
        }
        let saved = (m.clone(), v.clone());
        // postcard: the FMU state format (serde_json does not round-trip every f64 exactly).
        let bytes = postcard::to_allocvec(&m).unwrap();
        let mut tail = Vec::new();
        for k in 51..301 {
            drive(&mut m, &mut v, &mut events, k);
            tail.push(v.clone());
        }
        assert!(m.estimate()[1] != 0.0);
        let from_postcard: Servo002Blbac = postcard::from_bytes(&bytes).unwrap();
        for restored in [saved.0.clone(), from_postcard] {
            assert_eq!(restored, saved.0);
            let (mut r, mut rv) = (restored, saved.1.clone());
            for (k, expected) in (51..301).zip(&tail) {
                drive(&mut r, &mut rv, &mut events, k);
                assert_eq!(&rv, expected, "k = {k}");
            }
            assert_eq!(r, m);
        }
    }

    /// Extreme inputs: finite, saturated outputs, events for the barrier, never NaN.
    #[test]
    fn no_nan_on_extreme_inputs() {
        type Case = (&'static str, fn(&mut Values<V>));
        let cases: [Case; 7] = [
            ("y far above the barrier", |v| v.set_real(V::y, 1.0)),
            ("y far below the barrier", |v| v.set_real(V::y, -5.0)),
            ("p_load = +P_s", |v| v.set_real(V::p_load, 21e6)),
            ("p_load = -P_s", |v| v.set_real(V::p_load, -21e6)),
            ("x_d_dddot huge", |v| v.set_real(V::x_d_dddot, 1e12)),
            ("everything huge", |v| {
                v.set_real(V::x_d_dddot, 1e300);
                v.set_real(V::x_d_ddot, -1e300);
                v.set_real(V::y_dot, 1e300);
                v.set_real(V::p_load, -1e300);
            }),
            ("reference outside the constraint", |v| {
                v.set_real(V::x_d, 0.5);
                v.set_real(V::y, 0.5);
            }),
        ];
        for (name, set) in cases {
            let mut events = Vec::new();
            let mut v = Values::<V>::start();
            let mut ctx = Ctx::new(None, 0.0, &mut events);
            let mut m = Servo002Blbac::instantiate(&v, &mut ctx).unwrap();
            m.initialize(&mut v, &mut ctx).unwrap();
            for k in 0..20 {
                set(&mut v);
                m.step(&mut v, k as f64 * 1e-3, 1e-3, &mut ctx).unwrap();
                assert_eq!(non_finite(&v), Vec::<String>::new(), "{name}");
                assert!(v.real(V::u).abs() <= 10.0);
            }
            if name.contains("barrier") || name.contains("constraint") {
                assert_ne!(v.integer(V::barrier_flags) & 1, 0, "{name}");
                assert!(
                    events.iter().any(|e| e.contains("left its barrier")),
                    "{name}: {events:?}"
                );
                // Pushes back: y too high gives a negative command, too low a positive one.
                match name {
                    "y far above the barrier" => assert!(v.real(V::u) < 0.0),
                    "y far below the barrier" => assert!(v.real(V::u) > 0.0),
                    _ => {}
                }
            }
        }
    }

    /// Back inside after leaving: the flag clears and an event says so.
    #[test]
    fn leaving_and_returning_are_events() {
        let mut events = Vec::new();
        let mut v = Values::<V>::start();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Blbac::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        for (k, y) in [0.0, 0.2, 0.2, 0.0].into_iter().enumerate() {
            v.set_real(V::y, y);
            m.step(&mut v, k as f64 * 1e-3, 1e-3, &mut ctx).unwrap();
        }
        assert_eq!(v.integer(V::barrier_flags), 0);
        let left = events
            .iter()
            .filter(|e| e.contains("z1") && e.contains("left"))
            .count();
        let back = events
            .iter()
            .filter(|e| e.contains("z1 back inside"))
            .count();
        assert_eq!((left, back), (1, 1), "{events:?}");
    }

    /// An empty constraint fails the initialisation; setting the parameters one at a time
    /// through an empty one (as a master does) is accepted.
    #[test]
    fn an_empty_constraint_fails_the_initialisation() {
        let mut v = Values::<V>::start();
        v.set_real(V::kcu_a, 0.0);
        v.set_real(V::kcl_a, 0.0);
        assert!(Servo002Blbac::validate(&v).is_ok());
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Blbac::instantiate(&v, &mut ctx).unwrap();
        assert!(m
            .initialize(&mut v, &mut ctx)
            .unwrap_err()
            .contains("constraint"));
        let mut v = Values::<V>::start();
        v.set_real(V::u_min, 5.0);
        v.set_real(V::u_max, 4.0);
        assert!(Servo002Blbac::validate(&v).unwrap_err().contains("u_min"));
    }

    #[test]
    fn bad_step_is_discarded_not_panicking() {
        let mut events = Vec::new();
        let mut v = Values::<V>::start();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Blbac::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        let before = m.clone();
        let e = m.step(&mut v, 0.0, -1.0, &mut ctx).unwrap_err();
        assert!(matches!(e, StepError::Discard(_)));
        assert_eq!(m, before);
    }

    /// Initialisation gives the first sample's outputs without taking it.
    #[test]
    fn initialize_is_idempotent() {
        let mut events = Vec::new();
        let mut v = Values::<V>::start();
        v.set_real(V::y, 0.002);
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Servo002Blbac::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        let u0 = v.real(V::u);
        assert!(u0 < 0.0, "2 mm ahead: pull back, u = {u0}");
        let before = (m.clone(), v.clone());
        m.initialize(&mut v, &mut ctx).unwrap();
        assert_eq!((m.clone(), v.clone()), before);
        m.step(&mut v, 0.0, 1e-3, &mut ctx).unwrap();
        assert_eq!(v.real(V::u), u0);
        assert_eq!(v.real(V::kcl), -0.06 + 0.04 * (5.0 * PI * 1e-3).sin());
    }
}
