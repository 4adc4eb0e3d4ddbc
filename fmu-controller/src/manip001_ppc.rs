//! Seed 001, controller C2: prescribed-performance backstepping with time-varying log barriers
//! and RBF compensation, eqs. (7)-(29), on the manipulator interface of [`crate::manip001`].
//!
//! State of the design (per joint i = boom, arm; the paper's vectors, barriers taken per
//! joint since both joints share the same bounds):
//!
//! ```text
//! (11) k_a(t) = (k_a0 − k_a∞) e^(−n t) + k_a∞ :  k_a1 = 0.8 e^−0.7t + 0.8,
//!      k_a2 = 1.3 e^−0.8t + 1.6,  k_a3 = 1.8 e^−0.4t + 2.1
//! (12) z1 = x1 − x1d,  z2 = x2 − α1,  z3 = x3 − α2          (x3 = A1 P1 − A2 P2)
//!      L_j = ln(k_aj² / (k_aj² − z_j²)),  Φ_j(z) = (k_aj² − z²)/z · (k_j1 L_j^γ1 + k_j2 L_j^γ2)
//! (15) α1 = ẋ1d + (k̇_a1/k_a1) z1 − Φ_1(z1)
//! (19) α2 = (M J⁻¹)[−f̂1 + M⁻¹ N1 + (k̇_a2/k_a2) z2 − Φ_2(z2)]
//! (27) u  = g1⁻¹ [g2 − f̂2 + (k̇_a3/k_a3) z3 − Φ_3(z3)]
//! (6)  g1 = βe k_v (A1 R1/V1 + A2 R2/V2),  g2 = βe J (A1²/V1 + A2²/V2) q̇   (R1, R2 by sign u)
//! (21) Ŵ̇1 = η_w φ(X1) z2/(k_a2² − z2²) − σ_w Ŵ1,  ϑ̂̇1 = η_ϑ z2/(k_a2² − z2²) − σ_ϑ ϑ̂1
//! (29) Ŵ̇2, ϑ̂̇2 the same with z3, k_a3, φ(X2)
//!      f̂1 = Ŵ1ᵀ φ(X1) + ϑ̂1,  X1 = [q, q̇, q_d, q̇_d, α1];  f̂2 likewise with X2 = [.., α2]
//! ```
//!
//! **Units.** The bounds are the paper's numbers in degrees (z1, deg), deg/s (z2) and kN (z3):
//! Table 2's C2 peak error of 0.79 deg sits just inside k_a1(∞) = 0.8, which is what the
//! barrier promises if z1 is in degrees, and a force bound of 2.1 means something only in kN
//! (x3 is about 15 kN on the boom). The barrier algebra, the gains (1/s), the adaptation rates
//! and the estimates therefore work in deg, deg/s, deg/s² and kN, kN/s; every FMU variable is
//! declared in SI (rad, rad/s, N) and converted. The RBF inputs are in rad and rad/s (they fit
//! the centres' [−1.5, 1.5]), α2 in units of 10 kN.
//!
//! **γ1.** The paper prints γ1 = 1.2 against its own condition 0 < γ1 < 1 (eq. (15)); the
//! default is 0.9, `gamma1` takes 1.2 for the printed variant. γ1 trades accuracy for
//! tolerance of the rig's sensor noise (Sec. 5: ±0.5 mm on the cylinders, ±0.07 MPa) and of a
//! Jacobi master's extra step of delay (libcosim), measured on `manip001` with the scenario's
//! sine (fmu-pack/tests/closed_loops.rs; tests/test_manip001.py):
//!
//! - 0.8 (seed 000's value): the most accurate noise-free (mean |e| 0.0025 / 0.0073 deg over
//!   two periods), holds in libcosim, diverges with the rig's noise whatever the observer below;
//! - 0.9 with `tau_q` = 0.04 s: holds in libcosim noise-free and holds the rig's noise in the
//!   harness master for 10 of the noise seeds 1-12 (3 and 8 diverge, 3 s each; with the
//!   noise drawn per sensor sample, fmu-pack/tests/closed_loops.rs); 1.5 times the noise
//!   diverges;
//! - 0.95 (`tau_q` = 0.05 s): holds 11 of those 12 seeds and 1.5 times the noise, but
//!   diverges in libcosim even noise-free.
//!
//! (The 1.5-times-noise and 0.95 figures were measured with the earlier noise draws, keyed by
//! the bits of t; they were not re-measured when the draws moved to the sample index.)
//!
//! **Angle observer** (not in the paper): the angles are computed from the cylinder sensors,
//! whose noise the barriers' steep Φ near zero error amplifies. `tau_q` = 0.04 s: the angle is
//! predicted with the measured rate and corrected by the measured angle (a complementary
//! filter, no lag for a smooth motion). Without it (`tau_q` = 0) the rig's noise makes every
//! γ1 < 1 diverge; with γ1 = 0.9, `tau_q` from 0.03 to 0.08 s holds seed 1.
//!
//! **Deviations needed at the 10 ms sample** (each a parameter; measured on `manip001` with
//! the scenario, fmu-pack/tests/closed_loops.rs): k11 = 4 instead of 16 (with γ1 < 1 the step-1 gain is
//! unbounded near z1 = 0: 16 diverges), and the backstepping cross terms off
//! (`cross_terms`). With the printed γ1 = 1.2 and k11 = 16 the loop holds its bounds only
//! with the force-level ϑ2 adaptation off (`eta_v2` = 0); with η_ϑ2 = 210 it diverges.
//!
//! **What f̂ estimates.** As printed, f1 = N2/M + d/M − α̇1 + (k_a2² − z2²) z1/(k_a1² − z1²)
//! and f2 = −α̇2 + the z2-z3 cross term: the networks would also have to learn α̇1, α̇2 and the
//! backstepping cross terms, which are known. With `analytic_terms` (default) the controller
//! computes those — α̇1 and α̇2 by filtered backward differences over the sample (for γ1 < 1
//! the exact ∂α1/∂z1 is infinite at z1 = 0), the cross terms from the barriers — and the
//! networks estimate the rest (the
//! payload, friction and model errors of N2 and d). Off, the networks carry f1 and f2 whole.
//!
//! **Not printed:** the RBF width (2.0, so that the 10-dimensional inputs reach several
//! centres), σ_w (taken = σ_ϑ = 0.16), the centres' arrangement (32 points on the diagonal of
//! the input space, evenly over [−1.5, 1.5]). The nominal model is the plant's Table 1 /
//! estimated geometry (`docs/modeling.md#seed-001-hinge-geometry`) without the payload
//! (`m_payload_nominal` = 0): the sandbag is the uncertainty the networks compensate. Barrier
//! safety: a z at or beyond its bound is counted in `violations` and evaluated at 0.999 of the
//! bound so the law stays finite.

use crate::manip001::{manip001_inputs, manip001_outputs, report_joint_saturation, Inputs, U_MAX};
use crate::sampling::SampleClock;
use fmu_core::{Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values};
use hydraulics::manipulator::{Manipulator, Nominal};
use hydraulics::saturate;
use nalgebra::{Matrix2, SMatrix, Vector2};
use serde::{Deserialize, Serialize};

/// Radians per degree.
pub const DEG: f64 = core::f64::consts::PI / 180.0;
/// Degrees per radian: the barriers' angle unit.
const S1: f64 = 180.0 / core::f64::consts::PI;
/// Newtons per kN: the barriers' force unit.
const KN: f64 = 1000.0;
/// Force rate, N/s.
pub const N_PER_S: fmu_core::units::Unit = fmu_core::units::Unit {
    name: "N/s",
    base: [1, 1, -3, 0, 0, 0, 0, 0],
    display: &[],
};
/// RBF hidden nodes (Sec. 5: 32).
pub const NODES: usize = 32;
/// RBF inputs: q, q̇, q_d, q̇_d, α (two joints each).
const INPUTS: usize = 10;

/// Declares a controller with C2's variables: the shared interface, C2's outputs and
/// parameters in this order (same value references as `manip001_ppc`), then `$extra`. C3
/// (`manip001_ac`) declares its own variables after these, so that its values' first
/// [`V::DECLS`] entries are C2's and C2's core runs on them unchanged.
macro_rules! ppc_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($extra:tt)* }
    ) => {
        $crate::manip001::manip001_variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- outputs: bounds, errors, estimates -------------------------------------------
                /// Bound k_a1(t) of the angle errors |e| (rad).
                k_a1 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::RAD).nominal(0.01),
                /// Bound k_a2(t) of the rate errors |z2| (rad/s).
                k_a2 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::RAD_PER_S).nominal(0.01),
                /// Bound k_a3(t) of the force errors |z3| (N).
                k_a3 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::N).nominal(1e3),
                /// Boom rate error z2 = q1_dot - alpha1 (rad/s).
                z2_1 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::RAD_PER_S).nominal(0.01),
                /// Arm rate error z2 (rad/s).
                z2_2 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::RAD_PER_S).nominal(0.01),
                /// Boom force error z3 = x3 - alpha2 (N).
                z3_1 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::N).nominal(1e3),
                /// Arm force error z3 (N).
                z3_2 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::N).nominal(1e3),
                /// Network part of f1_hat, boom (rad/s2): the unmodelled-error estimate of Fig. 12.
                f1_hat_1 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::RAD_PER_S2),
                /// Network part of f1_hat, arm (rad/s2).
                f1_hat_2 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::RAD_PER_S2),
                /// Network part of f2_hat, boom (N/s).
                f2_hat_1 = ::fmu_core::Var::REAL.output().discrete().unit(&$crate::manip001_ppc::N_PER_S).nominal(1e4),
                /// Network part of f2_hat, arm (N/s).
                f2_hat_2 = ::fmu_core::Var::REAL.output().discrete().unit(&$crate::manip001_ppc::N_PER_S).nominal(1e4),
                /// Lower edge q1_d - k_a1 of the boom's prescribed band (rad), for the scenarios' axes.
                q1_lower = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Upper edge q1_d + k_a1 of the boom's band (rad).
                q1_upper = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Lower edge q2_d - k_a1 of the arm's band (rad).
                q2_lower = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Upper edge q2_d + k_a1 of the arm's band (rad).
                q2_upper = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Samples so far with an error at or beyond its bound (any joint, z1).
                violations = ::fmu_core::Var::INTEGER.output().discrete(),

                // ----- inputs: an external compensation (C3's F_D from outside) ---------------------
                /// Boom compensation (V) added to the command before saturation, as eq. (30) adds C3's F_D; 0 = C2.
                u1_comp = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::V),
                /// Arm compensation (V) added to the command before saturation; 0 = C2.
                u2_comp = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::V),

                // ----- parameters: bounds (Sec. 5; declared in SI, the paper's deg, deg/s, kN) -------
                /// k_a1 at t = 0 minus its final value (rad): 0.8 deg.
                ka1_decay = ::fmu_core::Var::real(0.8 * $crate::manip001_ppc::DEG).parameter().unit(&::fmu_core::units::RAD).range(0.0, 10.0),
                /// Final k_a1 (rad): 0.8 deg.
                ka1_final = ::fmu_core::Var::real(0.8 * $crate::manip001_ppc::DEG).parameter().unit(&::fmu_core::units::RAD).range(1e-6, 10.0),
                /// Decay rate of k_a1 (1/s).
                ka1_rate = ::fmu_core::Var::real(0.7).parameter().unit(&::fmu_core::units::PER_S).range(0.0, 100.0),
                /// k_a2 at t = 0 minus its final value (rad/s): 1.3 deg/s.
                ka2_decay = ::fmu_core::Var::real(1.3 * $crate::manip001_ppc::DEG).parameter().unit(&::fmu_core::units::RAD_PER_S).range(0.0, 10.0),
                /// Final k_a2 (rad/s): 1.6 deg/s.
                ka2_final = ::fmu_core::Var::real(1.6 * $crate::manip001_ppc::DEG).parameter().unit(&::fmu_core::units::RAD_PER_S).range(1e-6, 10.0),
                /// Decay rate of k_a2 (1/s).
                ka2_rate = ::fmu_core::Var::real(0.8).parameter().unit(&::fmu_core::units::PER_S).range(0.0, 100.0),
                /// k_a3 at t = 0 minus its final value (N): 1.8 kN.
                ka3_decay = ::fmu_core::Var::real(1.8e3).parameter().unit(&::fmu_core::units::N).range(0.0, 1e7),
                /// Final k_a3 (N): 2.1 kN.
                ka3_final = ::fmu_core::Var::real(2.1e3).parameter().unit(&::fmu_core::units::N).range(1e-3, 1e7),
                /// Decay rate of k_a3 (1/s).
                ka3_rate = ::fmu_core::Var::real(0.4).parameter().unit(&::fmu_core::units::PER_S).range(0.0, 100.0),

                // ----- parameters: gains (Sec. 5) -----------------------------------------------------
                // Sec. 5 prints 16. With gamma1 < 1 the step-1 gain grows without bound as z1 -> 0
                // (Phi ~ z^(2 gamma1 - 1)). Grid on manip001 with the scenario's sine, one period:
                // gamma1 0.8: k11 = 1 mean |e| 0.014/0.064 deg, 4: 0.0025/0.0073, 8 and 16 diverge;
                // gamma1 0.95: 8 holds noise-free (0.006/0.015) but not with the rig's noise, 12
                // and 16 diverge (measured in the seed-001 closed loop). Lower force-loop gains
                // (k21 = k31 = 12, or k31 = 8) diverge with the noise for every seed.
                /// k11 (1/s): step 1's gain of the L^gamma1 term (Sec. 5: 16).
                k11 = ::fmu_core::Var::real(4.0).tunable().unit(&::fmu_core::units::PER_S).range(0.0, 1e5),
                /// k21 (1/s): step 2's gain of the L^gamma1 term, Sec. 5 diag(16, 16).
                k21 = ::fmu_core::Var::real(16.0).tunable().unit(&::fmu_core::units::PER_S).range(0.0, 1e5),
                /// k31 (1/s): step 3's gain of the L^gamma1 term, Sec. 5 diag(16, 16).
                k31 = ::fmu_core::Var::real(16.0).tunable().unit(&::fmu_core::units::PER_S).range(0.0, 1e5),
                /// k12 = k22 = k32 (1/s): the gain of the L^gamma2 terms, Sec. 5 (24, 24).
                k_2 = ::fmu_core::Var::real(24.0).tunable().unit(&::fmu_core::units::PER_S).range(0.0, 1e5),
                // The printed 1.2 violates 0 < gamma1 < 1 (eq. (15)); 0.9 satisfies it, holds the
                // rig's noise and libcosim's delay (module documentation).
                /// Exponent gamma1, 0 < gamma1 < 1 (printed 1.2).
                gamma1 = ::fmu_core::Var::real(0.9).tunable().unit(&::fmu_core::units::ONE).range(0.01, 5.0),
                /// Exponent gamma2 > 1, Sec. 5: 3.
                gamma2 = ::fmu_core::Var::real(3.0).tunable().unit(&::fmu_core::units::ONE).range(1.0, 10.0),

                // ----- parameters: RBF networks (Sec. 5; rates in the paper's units) -----------------
                /// Initial value of every network weight W1, W2 (Sec. 5: 0.2).
                w0 = ::fmu_core::Var::real(0.2).parameter().range(-1e3, 1e3),
                /// Weight adaptation rate eta_w (Sec. 5: 1).
                eta_w = ::fmu_core::Var::real(1.0).tunable().range(0.0, 1e6),
                /// Approximation-error adaptation rate eta_theta1 of f1 (Sec. 5: 210).
                eta_v = ::fmu_core::Var::real(210.0).tunable().range(0.0, 1e6),
                /// Approximation-error adaptation rate eta_theta2 of f2 (Sec. 5: 210).
                eta_v2 = ::fmu_core::Var::real(210.0).tunable().range(0.0, 1e6),
                /// Weight adaptation rate eta_w2 of f2 (Sec. 5: 1).
                eta_w2 = ::fmu_core::Var::real(1.0).tunable().range(0.0, 1e6),
                /// Leakage sigma_theta (1/s) (Sec. 5: 0.16).
                sigma_v = ::fmu_core::Var::real(0.16).tunable().unit(&::fmu_core::units::PER_S).range(0.0, 1e3),
                // Not printed: taken equal to sigma_theta.
                /// Weight leakage sigma_w (1/s).
                sigma_w = ::fmu_core::Var::real(0.16).tunable().unit(&::fmu_core::units::PER_S).range(0.0, 1e3),
                /// Lowest RBF centre (Sec. 5: -1.5).
                centre_min = ::fmu_core::Var::real(-1.5).parameter().range(-1e3, 1e3),
                /// Highest RBF centre (Sec. 5: 1.5).
                centre_max = ::fmu_core::Var::real(1.5).parameter().range(-1e3, 1e3),
                // Not printed: wide enough that the 10-dimensional input reaches several centres.
                /// RBF width b: phi = exp(-|X - mu|^2 / b^2).
                rbf_width = ::fmu_core::Var::real(2.0).parameter().range(1e-3, 1e3),
                /// Compute the known parts of f1, f2 (alpha dots, cross terms) instead of learning them.
                analytic_terms = ::fmu_core::Var::boolean(true).parameter(),
                // Off: the z2-z3 cross term (k_a3^2 - z3^2)(Bm^T a2) is about 1.7e3 kN/s at the start
                // (the barriers' units make it large) and its one-sample delay at 10 ms destabilises
                // the force loop (measured in the seed-001 closed loop: on, every run diverges).
                /// Include the backstepping cross terms in the computed parts of f1, f2.
                cross_terms = ::fmu_core::Var::boolean(false).parameter(),
                // 10 ms sampling: the backward differences of alpha1, alpha2 smoothed over two samples.
                /// Filter time constant of the alpha1 and alpha2 rates (s); 0 = raw backward difference.
                tau_alpha2 = ::fmu_core::Var::real(0.02).parameter().unit(&::fmu_core::units::S).range(0.0, 10.0),
                // Not in the paper: the rig's angle sensors carry the cylinder sensors' noise
                // (Sec. 5: +/-0.5 mm), which Phi amplifies near zero error; 0.04 s is inside the
                // range 0.03-0.08 s that holds it (module documentation).
                /// Time constant of the angle observer (s), which predicts q with the measured rate and corrects it by the measured angle; 0 = the raw measured angle.
                tau_q = ::fmu_core::Var::real(0.04).parameter().unit(&::fmu_core::units::S).range(0.0, 10.0),

                // ----- parameters: nominal model -------------------------------------------------------
                // The sandbag is the uncertainty: the nominal model carries none.
                /// Payload of the nominal model (kg).
                m_payload_nominal = ::fmu_core::Var::real(0.0).parameter().unit(&::fmu_core::units::KG).range(0.0, 1000.0),
                /// Nominal supply pressure (Pa), as the plant's default.
                p_supply = ::fmu_core::Var::real(11e6).parameter().unit(&::fmu_core::units::PA).range(1e5, 1e8),
                /// Nominal bulk modulus (Pa), Table 1.
                beta_e = ::fmu_core::Var::real(1e9).parameter().unit(&::fmu_core::units::PA).range(1e7, 1e10),
                /// Nominal valve gain k_v (m3/(s.V.Pa0.5)), Table 1 (both valves).
                kv = ::fmu_core::Var::real(3.3e-8).parameter().unit(&::fmu_core::units::ORIFICE_GAIN_PER_V).range(1e-12, 1e-5),
                /// Nominal viscous friction of the boom joint (N.m.s/rad), the plant's default.
                b1 = ::fmu_core::Var::real(200.0).parameter().unit(&::fmu_core::units::N_M_S_PER_RAD).range(0.0, 1e6),
                /// Nominal viscous friction of the arm joint (N.m.s/rad), the plant's default.
                b2 = ::fmu_core::Var::real(100.0).parameter().unit(&::fmu_core::units::N_M_S_PER_RAD).range(0.0, 1e6),
                /// Sample time ts (s), Sec. 5: 10 ms; 0 = every communication point.
                ts = ::fmu_core::Var::real(0.01).parameter().unit(&::fmu_core::units::S).range(0.0, 1.0),
                $($extra)*
            }
        }
    };
}
pub(crate) use ppc_variables;

ppc_variables! {
    /// Variables of the seed-001 prescribed-performance controller (after the interface).
    pub enum V {}
}

/// The external compensation inputs `[u1_comp, u2_comp]` (V).
pub(crate) fn compensation(v: &Values<V>) -> [f64; 2] {
    [v.real(V::u1_comp), v.real(V::u2_comp)]
}

/// Controller parameters of one sample.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Params {
    /// `[decay, final, rate]` of k_a1 (deg), k_a2 (deg/s), k_a3 (kN).
    ka: [[f64; 3]; 3],
    /// `[k11, k21, k31]` and `k_j2`.
    k1: [f64; 3],
    k2: f64,
    gamma: [f64; 2],
    eta_w: [f64; 2],
    eta_v: [f64; 2],
    sigma_w: f64,
    sigma_v: f64,
    centres: [f64; 2],
    width: f64,
    analytic: bool,
    cross: bool,
    tau_alpha2: f64,
    tau_q: f64,
    pub(crate) ts: f64,
    pub(crate) man: Manipulator,
}

impl Params {
    pub(crate) fn read(v: &Values<V>) -> Params {
        // The nominal model: the plant's geometry (hydraulics::manipulator's defaults, the
        // plant's start values) with this controller's payload, supply, bulk modulus, valve
        // gain and friction.
        let nominal = Nominal {
            m_payload: v.real(V::m_payload_nominal),
            p_supply: v.real(V::p_supply),
            beta_e: v.real(V::beta_e),
            kv: [v.real(V::kv), v.real(V::kv)],
            b: [v.real(V::b1), v.real(V::b2)],
            ..Nominal::default()
        };
        Params {
            ka: [
                [
                    v.real(V::ka1_decay) * S1,
                    v.real(V::ka1_final) * S1,
                    v.real(V::ka1_rate),
                ],
                [
                    v.real(V::ka2_decay) * S1,
                    v.real(V::ka2_final) * S1,
                    v.real(V::ka2_rate),
                ],
                [
                    v.real(V::ka3_decay) / KN,
                    v.real(V::ka3_final) / KN,
                    v.real(V::ka3_rate),
                ],
            ],
            k1: [v.real(V::k11), v.real(V::k21), v.real(V::k31)],
            k2: v.real(V::k_2),
            gamma: [v.real(V::gamma1), v.real(V::gamma2)],
            eta_w: [v.real(V::eta_w), v.real(V::eta_w2)],
            eta_v: [v.real(V::eta_v), v.real(V::eta_v2)],
            sigma_w: v.real(V::sigma_w),
            sigma_v: v.real(V::sigma_v),
            centres: [v.real(V::centre_min), v.real(V::centre_max)],
            width: v.real(V::rbf_width),
            analytic: v.boolean(V::analytic_terms),
            cross: v.boolean(V::cross_terms),
            tau_alpha2: v.real(V::tau_alpha2),
            tau_q: v.real(V::tau_q),
            ts: v.real(V::ts),
            man: nominal.manipulator(),
        }
    }

    /// `k_a(t)` and `k̇_a(t)` of bound `j` (0, 1, 2) at time `tau` since the start (eq. (11)).
    fn bound(&self, j: usize, tau: f64) -> (f64, f64) {
        let [d, f, n] = self.ka[j];
        let e = (-n * tau).exp();
        (d * e + f, -n * d * e)
    }

    /// `Φ(z) = (k² − z²)/z (k_j1 L^γ1 + k_j2 L^γ2)` of step `step` (0, 1, 2), `L = ln(k²/(k² − z²))`, for `|z| < k`
    /// (0 at z = 0, where it tends to 0 for γ1 > 1/2).
    fn phi(&self, step: usize, z: f64, kb: f64) -> f64 {
        if z == 0.0 {
            return 0.0;
        }
        let r = z * z / (kb * kb);
        let l = -(-r).ln_1p();
        (kb * kb - z * z) / z
            * (self.k1[step] * l.powf(self.gamma[0]) + self.k2 * l.powf(self.gamma[1]))
    }

    /// Eq. (15): α1 (deg/s) of one joint at `tau` for the error `z1` (deg) and reference
    /// rate `rd` (deg/s).
    fn alpha1(&self, tau: f64, z1: f64, rd: f64) -> f64 {
        let (kb, kbd) = self.bound(0, tau);
        rd + kbd / kb * z1 - self.phi(0, limit(z1, kb), kb)
    }

    /// The Gaussian activations of the input `x`.
    fn activations(&self, x: &[f64; INPUTS]) -> SMatrix<f64, NODES, 1> {
        let [lo, hi] = self.centres;
        SMatrix::<f64, NODES, 1>::from_fn(|j, _| {
            let c = lo + (hi - lo) * j as f64 / (NODES - 1) as f64;
            let d2: f64 = x.iter().map(|xi| (xi - c) * (xi - c)).sum();
            (-d2 / (self.width * self.width)).exp()
        })
    }
}

/// `z` kept inside 0.999 of its bound (the barrier's domain).
fn limit(z: f64, kb: f64) -> f64 {
    saturate(z, -0.999 * kb, 0.999 * kb)
}

/// The seed-001 C2 controller. The struct is the whole controller state, the network weights
/// included.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manip001Ppc {
    pub(crate) clock: SampleClock,
    pub(crate) t0: f64,
    /// Time of the last sample.
    pub(crate) t_last: Option<f64>,
    /// Network weights W1, W2 (column i: joint i), row-major `NODES × 2`.
    pub(crate) w1: Vec<[f64; 2]>,
    pub(crate) w2: Vec<[f64; 2]>,
    /// Approximation-error estimates ϑ1 (deg/s²), ϑ2 (kN/s).
    v1: [f64; 2],
    v2: [f64; 2],
    /// α1 of the last sample (deg/s) and its filtered rate (deg/s²).
    alpha1: Option<[f64; 2]>,
    alpha1_dot: [f64; 2],
    /// α2 of the last sample (kN) and its filtered rate (kN/s).
    alpha2: Option<[f64; 2]>,
    alpha2_dot: [f64; 2],
    pub(crate) u: [f64; 2],
    /// Reference and measurement of the last sample, `[q1_d, q1, q2_d, q2]`.
    pub(crate) seen: [f64; 4],
    /// Last sample's diagnostics: bounds (SI), z2 (rad/s), z3 (N), network parts (SI).
    pub(crate) diag: [f64; 11],
    violations: i32,
    pub(crate) saturated: [i8; 2],
    /// The angle observer's estimate (rad) and the measured rate (rad/s) of the last sample.
    q_obs: Option<([f64; 2], [f64; 2])>,
}

impl Manip001Ppc {
    pub(crate) fn fresh(t0: f64, w0: f64) -> Manip001Ppc {
        Manip001Ppc {
            clock: SampleClock::new(t0),
            t0,
            t_last: None,
            w1: vec![[w0; 2]; NODES],
            w2: vec![[w0; 2]; NODES],
            v1: [0.0; 2],
            v2: [0.0; 2],
            alpha1: None,
            alpha1_dot: [0.0; 2],
            alpha2: None,
            alpha2_dot: [0.0; 2],
            u: [0.0; 2],
            seen: [0.0; 4],
            diag: [0.0; 11],
            violations: 0,
            saturated: [0; 2],
            q_obs: None,
        }
    }

    /// The angle observer (`tau_q` > 0) at the sample `t`: a complementary filter that
    /// predicts q with the trapezoid of the measured rates over the sample and corrects the
    /// prediction by `1 − e^(−dt/τ_q)` of its distance to the measured angle. Without lag for a
    /// smooth q (the prediction carries the motion), it low-passes the angle sensor's noise at
    /// 1/(2π τ_q). The measured angle at the first sample. [`Manip001Ppc::sample`] commits it.
    pub(crate) fn observed_angles(&self, p: &Params, inp: &Inputs, t: f64) -> [f64; 2] {
        let dt = self.t_last.map_or(0.0, |tl| t - tl);
        match self.q_obs {
            Some((q_prev, qd_prev)) if p.tau_q > 0.0 && dt > 0.0 => {
                let gain = -(-dt / p.tau_q).exp_m1();
                core::array::from_fn(|i| {
                    let pred = q_prev[i] + 0.5 * dt * (qd_prev[i] + inp.qd[i]);
                    pred + gain * (inp.q[i] - pred)
                })
            }
            _ => inp.q,
        }
    }

    /// One sample at `t` with an additive command `comp` (V) per joint, eq. (30)'s
    /// `u = g1⁻¹[..] + F_D` (C3's disturbance compensator plus the `u*_comp` inputs; for C2
    /// the inputs alone); returns the unsaturated commands (V).
    pub(crate) fn sample(
        &mut self,
        p: &Params,
        inp: &Inputs,
        t: f64,
        comp: [f64; 2],
    ) -> Result<[f64; 2], String> {
        let tau = t - self.t0;
        let dt = self.t_last.map_or(0.0, |tl| t - tl);
        let measured = *inp;
        let q_obs = self.observed_angles(p, inp, t);
        self.q_obs = Some((q_obs, inp.qd));
        let inp = &Inputs {
            q: q_obs,
            ..measured
        };
        let man = &p.man;
        let k = man.kinematics(inp.q, inp.qd)?;
        let minv = k
            .two
            .m
            .try_inverse()
            .ok_or("the nominal inertia matrix is singular")?;
        // N1 = C q̇ + B q̇ + G (N m), eq. (6).
        let n1 = k.two.c_qd + Vector2::new(man.b[0] * inp.qd[0], man.b[1] * inp.qd[1]) + k.two.g;
        let (kb1, _) = p.bound(0, tau);
        let (kb2, kbd2) = p.bound(1, tau);
        let (kb3, kbd3) = p.bound(2, tau);
        // ----- step 1: angles (deg) --------------------------------------------------------
        let mut z1 = [0.0; 2];
        let mut alpha1 = [0.0; 2];
        let mut alpha1_dot = self.alpha1_dot;
        let mut z2 = Vector2::zeros();
        let mut violated = false;
        for i in 0..2 {
            let [r, rd, _] = inp.r[i];
            z1[i] = (inp.q[i] - r) * S1;
            violated |= z1[i].abs() >= kb1;
            alpha1[i] = p.alpha1(tau, z1[i], rd * S1);
            z2[i] = inp.qd[i] * S1 - alpha1[i];
        }
        if violated {
            self.violations = self.violations.saturating_add(1);
        }
        // α̇1 by a filtered backward difference over the sample: for γ1 < 1 the exact
        // ∂α1/∂z1 is infinite at z1 = 0 (Φ ∝ z^(2γ1−1)), so the derivative of eq. (15) cannot be
        // evaluated where the error is smallest; the secant over a sample stays finite.
        let gain = if dt > 0.0 && p.tau_alpha2 > 0.0 {
            -(-dt / p.tau_alpha2).exp_m1()
        } else {
            1.0
        };
        if let (Some(prev), true) = (self.alpha1, dt > 0.0) {
            for i in 0..2 {
                let raw = (alpha1[i] - prev[i]) / dt;
                alpha1_dot[i] = self.alpha1_dot[i] + gain * (raw - self.alpha1_dot[i]);
            }
        }
        // ----- step 2: rates (deg/s) → force demand α2 (kN) -------------------------------
        // ẋ2 (deg/s²) = Bm x3 (kN) + ...,  Bm = S1 KN M⁻¹ diag(J).
        let bm = S1 * KN * minv * Matrix2::from_diagonal(&Vector2::new(k.j[0], k.j[1]));
        let bm_inv = bm.try_inverse().ok_or("a cylinder has no lever")?;
        // The barrier gradient z/(k² − z²) that drives the adaptation (z inside its domain).
        let grad = |z: f64, kb: f64| {
            let z = limit(z, kb);
            z / (kb * kb - z * z)
        };
        let a2 = Vector2::from_fn(|i, _| grad(z2[i], kb2));
        let x1 = [
            inp.q[0],
            inp.q[1],
            inp.qd[0],
            inp.qd[1],
            inp.r[0][0],
            inp.r[1][0],
            inp.r[0][1],
            inp.r[1][1],
            alpha1[0] / S1,
            alpha1[1] / S1,
        ];
        let phi1 = p.activations(&x1);
        let mut net1 = [0.0; 2];
        let mut known1 = [0.0; 2];
        for i in 0..2 {
            net1[i] = (0..NODES).map(|j| self.w1[j][i] * phi1[j]).sum::<f64>() + self.v1[i];
            if p.analytic {
                let z = limit(z1[i], kb1);
                known1[i] = -alpha1_dot[i];
                if p.cross {
                    known1[i] += (kb2 * kb2 - limit(z2[i], kb2).powi(2)) * z / (kb1 * kb1 - z * z);
                }
            }
        }
        let mn1 = S1 * minv * n1;
        let rhs2 = Vector2::from_fn(|i, _| {
            -(known1[i] + net1[i]) + mn1[i] + kbd2 / kb2 * z2[i] - p.phi(1, limit(z2[i], kb2), kb2)
        });
        let alpha2 = bm_inv * rhs2;
        // ----- step 3: forces (kN) → valve commands (V) -------------------------------------
        let x3 = [
            man.cyls[0].force(inp.p[0], inp.p[1]) / KN,
            man.cyls[1].force(inp.p[2], inp.p[3]) / KN,
        ];
        let z3 = Vector2::new(x3[0] - alpha2[0], x3[1] - alpha2[1]);
        // α̇2 by a filtered backward difference over the sample.
        let mut alpha2_dot = self.alpha2_dot;
        if let (Some(prev), true) = (self.alpha2, dt > 0.0) {
            for i in 0..2 {
                let raw = (alpha2[i] - prev[i]) / dt;
                alpha2_dot[i] += gain * (raw - alpha2_dot[i]);
            }
        }
        let a3 = Vector2::from_fn(|i, _| grad(z3[i], kb3));
        // The z2-z3 cross term of V̇2, moved into step 3: (k_a3² − z3²) (Bmᵀ a2)_i.
        let cross = bm.transpose() * a2;
        let x2 = [
            x1[0],
            x1[1],
            x1[2],
            x1[3],
            x1[4],
            x1[5],
            x1[6],
            x1[7],
            alpha2[0] / 10.0,
            alpha2[1] / 10.0,
        ];
        let phi2 = p.activations(&x2);
        let mut u_unsat = [0.0; 2];
        let mut net2 = [0.0; 2];
        for i in 0..2 {
            net2[i] = (0..NODES).map(|j| self.w2[j][i] * phi2[j]).sum::<f64>() + self.v2[i];
            let z = limit(z3[i], kb3);
            let known2 = if p.analytic {
                -alpha2_dot[i]
                    + if p.cross {
                        (kb3 * kb3 - z * z) * cross[i]
                    } else {
                        0.0
                    }
            } else {
                0.0
            };
            let c = &man.cyls[i];
            let (v1, v2) = c.volumes(k.x[i]);
            let g2 = man.beta * (c.a1 * c.a1 / v1 + c.a2 * c.a2 / v2) * k.j[i] * inp.qd[i] / KN;
            let num = g2 - (known2 + net2[i]) + kbd3 / kb3 * z3[i] - p.phi(2, z, kb3);
            // Eq. (6)'s R1, R2 for the sign the command will have (g1 > 0 either way).
            let (p1, p2) = (inp.p[2 * i], inp.p[2 * i + 1]);
            let root = |x: f64| x.max(1e4).sqrt();
            let (r1, r2) = if num >= 0.0 {
                (root(man.p_supply - p1), root(p2 - man.p_tank))
            } else {
                (root(p1 - man.p_tank), root(man.p_supply - p2))
            };
            let kv = man.valves[i].k / man.u_max;
            let g1 = man.beta * kv * (c.a1 * r1 / v1 + c.a2 * r2 / v2) / KN;
            // Eq. (27) for C2; eq. (30) adds C3's compensator F_D (V) outside g1⁻¹, and so
            // does the external `comp` (u1_comp, u2_comp).
            u_unsat[i] = num / g1 + comp[i];
            self.u[i] = saturate(u_unsat[i], -U_MAX, U_MAX);
        }
        // ----- adaptation, eqs. (21) and (29), forward Euler over the elapsed time -----------
        if dt > 0.0 {
            for i in 0..2 {
                for j in 0..NODES {
                    self.w1[j][i] +=
                        dt * (p.eta_w[0] * phi1[j] * a2[i] - p.sigma_w * self.w1[j][i]);
                    self.w2[j][i] +=
                        dt * (p.eta_w[1] * phi2[j] * a3[i] - p.sigma_w * self.w2[j][i]);
                }
                self.v1[i] += dt * (p.eta_v[0] * a2[i] - p.sigma_v * self.v1[i]);
                self.v2[i] += dt * (p.eta_v[1] * a3[i] - p.sigma_v * self.v2[i]);
            }
        }
        self.alpha1 = Some(alpha1);
        self.alpha1_dot = alpha1_dot;
        self.alpha2 = Some([alpha2[0], alpha2[1]]);
        self.alpha2_dot = alpha2_dot;
        self.t_last = Some(t);
        self.seen = [inp.r[0][0], measured.q[0], inp.r[1][0], measured.q[1]];
        self.diag = [
            kb1 / S1,
            kb2 / S1,
            kb3 * KN,
            z2[0] / S1,
            z2[1] / S1,
            z3[0] * KN,
            z3[1] * KN,
            net1[0] / S1,
            net1[1] / S1,
            net2[0] * KN,
            net2[1] * KN,
        ];
        Ok(u_unsat)
    }

    pub(crate) fn write_outputs(&self, values: &mut Values<V>) {
        let inp = Inputs {
            r: [[self.seen[0], 0.0, 0.0], [self.seen[2], 0.0, 0.0]],
            q: [self.seen[1], self.seen[3]],
            qd: [0.0; 2],
            p: [0.0; 4],
        };
        manip001_outputs!(values, V, self.u, &inp);
        let d = self.diag;
        for (var, x) in [
            (V::k_a1, d[0]),
            (V::k_a2, d[1]),
            (V::k_a3, d[2]),
            (V::z2_1, d[3]),
            (V::z2_2, d[4]),
            (V::z3_1, d[5]),
            (V::z3_2, d[6]),
            (V::f1_hat_1, d[7]),
            (V::f1_hat_2, d[8]),
            (V::f2_hat_1, d[9]),
            (V::f2_hat_2, d[10]),
        ] {
            values.set_real(var, x);
        }
        values.set_integer(V::violations, self.violations);
        values.set_real(V::q1_lower, self.seen[0] - d[0]);
        values.set_real(V::q1_upper, self.seen[0] + d[0]);
        values.set_real(V::q2_lower, self.seen[2] - d[0]);
        values.set_real(V::q2_upper, self.seen[2] + d[0]);
    }
}

impl Model for Manip001Ppc {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "manip001_ppc",
        name: "Seed 001 prescribed-performance + RBF manipulator controller (C2)",
        description: "Controller C2 of seed 001, eqs. (10)-(29): backstepping with time-varying \
                      log barriers on the angle, rate and force errors (fixed-time gains), RBF \
                      networks with adaptive weights for the unmodelled terms, 10 ms sampling",
        seed: "001",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation: "z1 = q - q_d, alpha1 = q_d' + (ka1'/ka1) z1 - Phi1(z1) (15); z2 = q' - \
            alpha1, alpha2 = M J^-1 [-f1_hat + M^-1 N1 + (ka2'/ka2) z2 - Phi2(z2)] (19); z3 = \
            A1 P1 - A2 P2 - alpha2, u = [g2 - f2_hat + (ka3'/ka3) z3 - Phi3(z3)] / g1 (27), with \
            Phi(z) = (ka^2 - z^2)/z (k1 L^gamma1 + k2 L^gamma2), L = ln(ka^2/(ka^2 - z^2)), \
            ka1 = 0.8 e^-0.7t + 0.8 deg, ka2 = 1.3 e^-0.8t + 1.6 deg/s, ka3 = 1.8 e^-0.4t + 2.1 \
            kN, k21 = k31 = 16, k_j2 = 24, gamma1 = 0.9 (printed 1.2 violates 0 < gamma1 < 1), gamma2 = \
            3. f_hat = W^T phi(X) + theta with 32 Gaussian nodes (centres on [-1.5, 1.5], width \
            2), W0 = 0.2, eta_w = 1, eta_theta = 210, sigma = 0.16 (21), (29); with \
            analytic_terms the known parts of f1, f2 (alpha1', alpha2', cross terms) are \
            computed (cross terms optional, off) and the networks learn the rest. k11 = 4 \
            (printed 16 diverges at 10 ms with gamma1 < 1). The angles pass an observer \
            (tau_q = 0.04 s: predicted with the measured rate, corrected by the measured angle) \
            that keeps the rig's sensor noise out of Phi1. Barrier algebra in deg, deg/s, kN; \
            variables in SI. Nominal model: the manip001 geometry without the payload. Weights \
            are part of the FMU state.",
    };

    fn instantiate(values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Manip001Ppc::fresh(ctx.start_time, values.real(V::w0)))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        let p = Params::read(values);
        if p.centres[0] >= p.centres[1] {
            return Err("manip001_ppc: centre_min must be below centre_max".into());
        }
        let inp = manip001_inputs!(values, V);
        let fresh = Manip001Ppc::fresh(ctx.start_time, values.real(V::w0));
        let mut preview = fresh.clone();
        preview
            .sample(&p, &inp, ctx.start_time, compensation(values))
            .map_err(|e| format!("manip001_ppc: {e}"))?;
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
        StepError::check_interval("manip001_ppc", t, h)?;
        let p = Params::read(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let inp = manip001_inputs!(values, V);
            let mut next = self.clone();
            let u_unsat = next
                .sample(&p, &inp, t, compensation(values))
                .map_err(|e| StepError::Discard(format!("manip001_ppc: {e}")))?;
            next.clock.take(due);
            let finite = u_unsat
                .iter()
                .chain(next.diag.iter())
                .all(|x| x.is_finite())
                && next
                    .w1
                    .iter()
                    .chain(next.w2.iter())
                    .all(|w| w[0].is_finite() && w[1].is_finite());
            if !finite {
                return Err(StepError::Discard(format!(
                    "manip001_ppc: the command or the estimates became non-finite at t = {t} s"
                )));
            }
            next.saturated =
                report_joint_saturation("manip001_ppc", self.saturated, next.u, u_unsat, t, ctx);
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
        fmu_core::describe::check_declarations::<Manip001Ppc>().unwrap();
    }

    /// The interface is the PI's, in the same order (same value references).
    #[test]
    fn same_interface_as_the_pi() {
        use fmu_core::VariableSet;
        let n = crate::manip001::INTERFACE_LEN;
        let a: Vec<_> = crate::manip001_pi::V::DECLS[..n]
            .iter()
            .map(|d| (d.name, d.causality, d.unit.map(|u| u.name)))
            .collect();
        let b: Vec<_> = V::DECLS[..n]
            .iter()
            .map(|d| (d.name, d.causality, d.unit.map(|u| u.name)))
            .collect();
        assert_eq!(a, b);
    }

    /// The bounds of Sec. 5 at t = 0 and late, and Φ: odd, zero at 0, eq. (16)'s identity,
    /// and for small z the k1 term's power z^(2γ1 − 1).
    #[test]
    fn bounds_and_barrier_terms() {
        let p = Params::read(&Values::<V>::start());
        let (k0, kd0) = p.bound(0, 0.0);
        assert!((k0 - 1.6).abs() < 1e-12 && (kd0 + 0.7 * 0.8).abs() < 1e-12);
        assert!((p.bound(1, 0.0).0 - 2.9).abs() < 1e-12);
        assert!((p.bound(2, 0.0).0 - 3.9).abs() < 1e-12);
        assert!((p.bound(2, 100.0).0 - 2.1).abs() < 1e-12);
        let kb: f64 = 0.8;
        assert_eq!(p.phi(0, 0.0, kb), 0.0);
        for z in [1e-4, 0.01, 0.3, 0.79] {
            assert!((p.phi(0, z, kb) + p.phi(0, -z, kb)).abs() < 1e-12);
            assert!(p.phi(0, z, kb) > 0.0);
        }
        // Eq. (16): the barrier's gradient times Φ is k1 L^γ1 + k2 L^γ2, which grows without
        // bound at the barrier (Φ itself does not: the gradient does).
        for z in [0.1, 0.6, 0.79, 0.7999] {
            let l = (kb * kb / (kb * kb - z * z)).ln();
            let lhs = z / (kb * kb - z * z) * p.phi(0, z, kb);
            let rhs = p.k1[0] * l.powf(p.gamma[0]) + 24.0 * l.powi(3);
            assert!((lhs / rhs - 1.0).abs() < 1e-9, "{z}: {lhs} {rhs}");
        }
        // Small z: Φ ≈ k1 kb^(2 − 2γ1) z^(2γ1 − 1).
        let z: f64 = 1e-4;
        let g1 = p.gamma[0];
        let expect = p.k1[0] * kb.powf(2.0 - 2.0 * g1) * z.powf(2.0 * g1 - 1.0);
        assert!(
            (p.phi(0, z, kb) / expect - 1.0).abs() < 1e-3,
            "{} {expect}",
            p.phi(0, z, kb)
        );
    }

    /// C2's adaptive weights are part of its state: after 3 s of adaptation on a tracking
    /// error (inputs driven open loop: the Sec. 5 reference and a measurement that lags it by a
    /// small oscillation), serialised with postcard (the FMU state payload) and restored into a
    /// fresh instance, the copy continues with the same commands and weights as the original.
    #[test]
    fn weights_survive_a_state_round_trip() {
        const DEG: f64 = core::f64::consts::PI / 180.0;
        let drive = |c: &mut Manip001Ppc, v: &mut Values<V>, k: usize, init: bool| {
            let t = k as f64 * 0.01;
            let w = 0.2;
            let joint = |a: f64, phase: f64, centre: f64| {
                let (s, c) = (w * t + phase).sin_cos();
                [
                    (centre + a * s) * DEG,
                    a * w * c * DEG,
                    -a * w * w * s * DEG,
                ]
            };
            let (r1, r2) = (joint(10.0, 8.0, 25.0), joint(25.0, 10.5, -59.8));
            let wobble = 0.2 * DEG * (3.0 * t).sin();
            for (var, x) in [
                (V::q1_d, r1[0]),
                (V::q1_d_dot, r1[1]),
                (V::q1_d_ddot, r1[2]),
                (V::q2_d, r2[0]),
                (V::q2_d_dot, r2[1]),
                (V::q2_d_ddot, r2[2]),
                (V::q1, r1[0] + wobble),
                (V::q2, r2[0] - wobble),
                (V::q1_dot, r1[1] + 0.6 * DEG * (3.0 * t).cos()),
                (V::q2_dot, r2[1] - 0.6 * DEG * (3.0 * t).cos()),
                (V::p11, 6e6),
                (V::p12, 2e6),
                (V::p21, 3e6),
                (V::p22, 4e6),
            ] {
                v.set_real(var, x);
            }
            let mut events = Vec::new();
            let mut ctx = Ctx::new(None, 0.0, &mut events);
            if init {
                c.initialize(v, &mut ctx).unwrap();
            }
            c.step(v, t, 0.01, &mut ctx).unwrap();
            [v.real(V::u1), v.real(V::u2)]
        };
        let mut v = Values::<V>::start();
        let mut events = Vec::new();
        let mut c = Manip001Ppc::instantiate(&v, &mut Ctx::new(None, 0.0, &mut events)).unwrap();
        for k in 0..300 {
            drive(&mut c, &mut v, k, k == 0);
        }
        let adapted = v.real(V::f1_hat_1);
        assert!(adapted.abs() > 1e-3, "the weights moved: {adapted}");
        let bytes = postcard::to_allocvec(&c).unwrap();
        let mut copy: Manip001Ppc = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(copy, c);
        let mut copy_v = v.clone();
        for k in 300..320 {
            assert_eq!(
                drive(&mut c, &mut v, k, false),
                drive(&mut copy, &mut copy_v, k, false)
            );
        }
        assert_eq!(copy, c);
    }
}
