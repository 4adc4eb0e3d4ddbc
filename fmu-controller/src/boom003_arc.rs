//! Seed 003: the adaptive robust controller (ARC) with discontinuous projection of Sec. IV,
//! eqs. (17)-(26), for the excavator boom on an LUDV valve (`fmu_plant::boom003`).
//!
//! Boom-family interface (shared with `boom003_pid`, declared by [`boom003_variables`]):
//! inputs `theta_d`, `theta_d_dot`, `theta_d_ddot` (reference angle and derivatives, rad, rad/s,
//! rad/s²), `theta`, `theta_dot` (measured, rad, rad/s), `p1`, `p2` (chamber pressures, Pa);
//! outputs `u` (normalised valve command, [-1, 1]) and `e = theta − theta_d` (rad).
//!
//! Units of the reference inputs. The project's reference generator declares its outputs in
//! m, m/s, m/s², m/s³ (the servo controllers' unit) and a connection must join equal units, so
//! the three reference inputs are declared without a unit (their descriptions say rad): a
//! connection to a unit-less input is accepted, while declaring an angle in metres would be
//! wrong in every tool that reads the unit. The generator is unit-agnostic, so its amplitude
//! parameters are given in rad. The scenarios' axes are the controller's `theta_ref` and
//! `theta_meas` (rad): the reference and measurement of one sample.
//!
//! Design (the paper's notation; `J = ∂y/∂θ2`, `P_L = P1 A1 − P2 A2` a force, `gl = g l_g/l_e²`):
//!
//! ```text
//! (17) θ̈2 = q1 [(J P_L − G_c)/D_c + gl] + q2 − gl + T̃       (the printed form, rearranged)
//!      Ṗ_L = q3 [−(A1²/V1 + A2²/V2) J θ̇2 − C_ic (P1 − P2)(A1/V1 + A2/V2) + Q_L]
//!      Q_L = (A1/V1) Q1M + (A2/V2) Q2M        (the paper's (17) prints Q1M in Ṗ2: Q2M is meant)
//! q = [q1, q2, q3] = [1/(1 + m_L l_e²/D_c), −T_n/(D_c + m_L l_e²), βe]   (l_e², not l_e, in q1)
//! (18) q̂̇ = Proj(Γ τ)                         discontinuous projection onto [q_min, q_max]
//! (19) z1 = θ2 − θ2d, θ̇2r = θ̇2d − k1 z1, z2 = θ̇2 − θ̇2r
//!      P_Lda = (D_c/J)[(θ̈2r + gl − q̂2)/q̂1 − gl] + G_c/J
//!      P_Lds = −D_c/(q1min J) (k2 + k2s1) z2,  k2s1 = ½‖Γ φ2‖²        (26)
//! (21)-(22) z3 = P_L − P_Ld
//!      Q_Lda = (A1²/V1 + A2²/V2) J θ̇2 + leakage + [Ṗ_Ldc − c23 q̂1 (D_c/J) z2] / q̂3
//!      Q_Lds = −(k3 + k3s1) z3 / q3min,  k3s1 = ½‖Γ φ2‖²
//!      τ = φ2 z2 + w φ3 z3,  w = J²/(c23 D_c²)   (the weight that cancels the z2-z3 cross term)
//!      φ2 = [(J P_L − G_c)/D_c + gl, 1, 0],  φ3 = [−∂P_Ld/∂θ̇2 φ2,1, −∂P_Ld/∂θ̇2, X],
//!      X = −(A1²/V1 + A2²/V2) J θ̇2 − leakage + Q_L
//! (24) x_nav = Q_Ld / [(A1/V1) k f1 + (A2/V2) k f2]     f = sqrt of the edge drops (LUDV:
//!      the compensated margin on the meter-in edge, P − P_r on the meter-out edge)
//! (25) u = x_d + (1 − x_d) x_nav (x_nav > 0), 0 (x_nav = 0), −x_d + (1 − x_d) x_nav (< 0)
//! ```
//!
//! `x_nav` is normalised to the live stroke (as in `hydraulics::ludv`), so `u = (1 − x_d) x_nav`
//! without the dead-band inverse (`dead_band_inverse = false`, the ablation). The flow map of
//! eq. (16) is linear (one `C_d`): the two-segment gain of Fig. 6 and the pilot lag are left to
//! the robust feedback, as the paper says of `Q̃`. `Ṗ_Ldc` uses the partial derivatives of
//! `P_Ld` (central differences) along θ̇2, the model's θ̈2, and the reference's θ̇2d and θ̈2d;
//! the reference jerk (not on the interface) is neglected: for the 20 s, 40° sine it is 0.02
//! rad/s³. The robust gains follow eq. (26) with `Γ` in the φ2 term for both steps (the paper's
//! `‖∂P_Ld/∂q̂‖²` term has units of N² and no stated weight). Estimates and their bounds are
//! outputs; the discrete update is clamped to the bounds, so every sample lies inside them.

use crate::sampling::SampleClock;
use crate::servo::{report_saturation, saturation_side};
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use hydraulics::boom003::{self as nominal, Boom, Nominal};
use hydraulics::saturate;
use serde::{Deserialize, Serialize};

/// Gravitational acceleration (m/s²), the plant's (`hydraulics::boom003`).
pub use hydraulics::boom003::GRAVITY;

/// Declares a boom controller's variables: the shared interface (inputs `theta_d`,
/// `theta_d_dot`, `theta_d_ddot`, `theta`, `theta_dot`, `p1`, `p2`; outputs `u`, `e`; locals
/// `theta_ref`, `theta_meas`), then the entries given, with the syntax of `fmu_core::variables!`.
macro_rules! boom003_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($body:tt)* }
    ) => {
        ::fmu_core::variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- inputs (shared boom-controller interface) -------------------------------
                /// Reference boom angle theta_d (rad; declared unit-less, see the module docs).
                theta_d = ::fmu_core::Var::real(0.0).input().nominal(1.0),
                /// Reference boom rate (rad/s; declared unit-less).
                theta_d_dot = ::fmu_core::Var::real(0.0).input().nominal(0.1),
                /// Reference boom acceleration (rad/s2; declared unit-less).
                theta_d_ddot = ::fmu_core::Var::real(0.0).input().nominal(0.1),
                /// Measured boom angle theta (rad).
                theta = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::RAD),
                /// Measured boom rate (rad/s).
                theta_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::RAD_PER_S)
                    .nominal(0.1),
                /// Cap-side pressure P1 (Pa).
                p1 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::PA).nominal(1e7),
                /// Rod-side pressure P2 (Pa).
                p2 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::PA).nominal(1e7),

                // ----- outputs (shared interface) --------------------------------------------
                /// Normalised valve command u (1), the command for the communication step that
                /// starts at the current communication point.
                u = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::ONE)
                    .range(-1.0, 1.0),
                /// Tracking error e = theta - theta_d (rad) at the last sample.
                e = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::RAD)
                    .nominal(0.01),
                /// The reference angle of the last sample (rad), for the scenarios' axes.
                theta_ref = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::RAD),
                /// The measured angle of the last sample (rad), for the scenarios' axes.
                theta_meas = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::RAD),

                $($body)*
            }
        }
    };
}
pub(crate) use boom003_variables;

/// The interface inputs at one communication point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoomInputs {
    /// Reference angle, rate, acceleration (rad, rad/s, rad/s²).
    pub r: [f64; 3],
    pub theta: f64,
    pub theta_dot: f64,
    pub p1: f64,
    pub p2: f64,
}

boom003_variables! {
    /// Variables of the seed-003 ARC (after the shared interface).
    pub enum V {
        // ----- outputs: estimates and bounds ---------------------------------------------
        /// Estimate of q1 = 1/(1 + m_L l_e^2/D_c) (1).
        q1_hat = Var::REAL.output().discrete().unit(&units::ONE),
        /// Estimate of q2, the lumped disturbance acceleration (rad/s2).
        q2_hat = Var::REAL.output().discrete().unit(&units::RAD_PER_S2),
        /// Estimate of q3 = beta_e (Pa).
        q3_hat = Var::REAL.output().discrete().unit(&units::PA).nominal(1e9),
        /// Payload implied by q1_hat, m_L = (1/q1 - 1) D_c / l_e^2 (kg).
        m_payload_hat = Var::REAL.output().discrete().unit(&units::KG).nominal(100.0),
        /// Desired load force P_Ld (N).
        p_ld = Var::REAL.output().discrete().unit(&units::N).nominal(1e5),
        /// Load-force error z3 = P_L - P_Ld (N).
        z3 = Var::REAL.output().discrete().unit(&units::N).nominal(1e3),
        /// Net valve opening x_nav of eq. (24), normalised to the live stroke (1).
        x_nav = Var::REAL.output().discrete().unit(&units::ONE),

        // ----- parameters: gains ---------------------------------------------------------
        // Not in the paper (no gains printed). Tuned on boom003 with the scenario (payload
        // 400 kg, 20 s sine; then a hand-written loop, now fmu-pack/tests/closed_loops.rs), from a
        // small grid:
        // k3 = 8 /s leaves the force loop far too slow against the 33 rad/s oil spring (12 deg
        // peak), k3 = 50..100 with k1 = 4, k2 = 8 tracks to 0.5..0.7 deg; k3 = 200 starts to
        // ring with the unmodelled 75 ms pilot stage.
        /// Position-error gain k1 (1/s).
        k1 = Var::real(4.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// Velocity-error gain k2 (1/s).
        k2 = Var::real(8.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// Force-error gain k3 (1/s).
        k3 = Var::real(100.0).tunable().unit(&units::PER_S).range(0.0, 1e5),
        // c23 = 1 weights z3 so heavily (w = J^2/D_c^2) that the adaptation follows the valve
        // model's force error (5 deg peak); 30..300 gives 0.5..0.7 deg.
        /// Cross-term weight c23 (1/s): w = J^2/(c23 D_c^2) weights z3^2 in the Lyapunov function.
        c23 = Var::real(100.0).tunable().unit(&units::PER_S).range(1e-6, 1e6),
        // Slow adaptation: with 5x these rates the estimates run into their bounds within the
        // first period (the pilot lag and Fig. 6's gain are not in the regressor).
        /// Adaptation rate Gamma_1 for q1.
        gamma1 = Var::real(0.1).tunable().range(0.0, 1e6),
        /// Adaptation rate Gamma_2 for q2.
        gamma2 = Var::real(0.5).tunable().range(0.0, 1e6),
        /// Adaptation rate Gamma_3 for q3 = beta_e.
        gamma3 = Var::real(1e14).tunable().range(0.0, 1e20),
        // ----- parameters: projection bounds -----------------------------------------------
        // q1 in (0, 1]: 1 is no payload; 0.3 is about 860 kg at the tip of the default arm
        // (D_c = 7.3e3 kg.m2, l_e = 4.1 m), above the SWE85's 0.3 m3 bucket of wet soil.
        /// Lower bound of q1 (1).
        q1_min = Var::real(0.3).parameter().unit(&units::ONE).range(1e-3, 1.0),
        /// Upper bound of q1 (1).
        q1_max = Var::real(1.0).parameter().unit(&units::ONE).range(1e-3, 10.0),
        // The friction torque of the plant (about 500 N.m Coulomb) over D_c is 0.07 rad/s2;
        // +/-2 rad/s2 leaves room for unmodelled loads.
        /// Lower bound of q2 (rad/s2).
        q2_min = Var::real(-2.0).parameter().unit(&units::RAD_PER_S2).range(-1e3, 1e3),
        /// Upper bound of q2 (rad/s2).
        q2_max = Var::real(2.0).parameter().unit(&units::RAD_PER_S2).range(-1e3, 1e3),
        // SWE85 estimate (docs/modeling.md#seed-003-swe85-estimates): beta_e 7e8; 0.3..1.5 GPa
        // spans aerated to stiff oil.
        /// Lower bound of q3 = beta_e (Pa).
        q3_min = Var::real(3e8).parameter().unit(&units::PA).range(1e6, 1e10),
        /// Upper bound of q3 = beta_e (Pa).
        q3_max = Var::real(1.5e9).parameter().unit(&units::PA).range(1e6, 1e10),
        /// Initial estimate of q1 (1): 1 = the nominal empty bucket.
        q1_start = Var::real(1.0).parameter().unit(&units::ONE).range(1e-3, 10.0),
        /// Initial estimate of q2 (rad/s2).
        q2_start = Var::real(0.0).parameter().unit(&units::RAD_PER_S2).range(-1e3, 1e3),
        /// Initial estimate of q3 (Pa).
        q3_start = Var::real(nominal::BETA_E).parameter().unit(&units::PA).range(1e6, 1e10),
        /// Dead-band inverse of eq. (25); false for the ablation (u = (1 - x_d) x_nav).
        dead_band_inverse = Var::boolean(true).parameter(),
        /// Sample time ts (s); 0 = sample at every communication point.
        ts = Var::real(1e-3).parameter().unit(&units::S).range(0.0, 1.0),

        // ----- parameters: the controller's nominal model (no payload) ----------------------
        // Start values: the plant's defaults, hydraulics::boom003 (SWE85 estimates,
        // docs/modeling.md#seed-003-swe85-estimates).
        /// Boom length (m).
        l_boom = Var::real(nominal::L_BOOM).parameter().unit(&units::M).range(0.1, 20.0),
        /// Stick length (m).
        l_stick = Var::real(nominal::L_STICK).parameter().unit(&units::M).range(0.1, 20.0),
        /// Bucket length (m).
        l_bucket = Var::real(nominal::L_BUCKET).parameter().unit(&units::M).range(0.05, 10.0),
        /// Boom mass (kg).
        m_boom = Var::real(nominal::M_BOOM).parameter().unit(&units::KG).range(1.0, 1e5),
        /// Stick mass (kg).
        m_stick = Var::real(nominal::M_STICK).parameter().unit(&units::KG).range(1.0, 1e5),
        /// Bucket mass (kg).
        m_bucket = Var::real(nominal::M_BUCKET).parameter().unit(&units::KG).range(1.0, 1e5),
        /// Boom inertia about its centre of mass (kg.m2).
        i_boom = Var::real(nominal::I_BOOM).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Stick inertia (kg.m2).
        i_stick = Var::real(nominal::I_STICK).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Bucket inertia (kg.m2).
        i_bucket = Var::real(nominal::I_BUCKET).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Centres of mass along each link, fraction of its length (1).
        com_fraction = Var::real(nominal::COM_FRACTION).parameter().unit(&units::ONE).range(0.0, 1.0),
        /// Stick joint angle (rad).
        q_stick = Var::real(nominal::Q_STICK).parameter().unit(&units::RAD).range(-3.2, 3.2),
        /// Bucket joint angle (rad).
        q_bucket = Var::real(nominal::Q_BUCKET).parameter().unit(&units::RAD).range(-3.2, 3.2),
        /// Cap-side area A1 (m2).
        a1 = Var::real(nominal::A1).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Rod-side area A2 (m2).
        a2 = Var::real(nominal::A2).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Cylinder stroke (m).
        stroke = Var::real(nominal::STROKE).parameter().unit(&units::M).range(0.01, 10.0),
        /// Pin-to-pin length fully retracted (m).
        retracted = Var::real(nominal::RETRACTED).parameter().unit(&units::M).range(0.05, 20.0),
        /// Cap pin x in the base frame (m).
        base_pin_x = Var::real(nominal::BASE_PIN[0]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Cap pin z in the base frame (m).
        base_pin_z = Var::real(nominal::BASE_PIN[1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Rod-eye pin along the boom (m).
        rod_pin_along = Var::real(nominal::ROD_PIN[0]).parameter().unit(&units::M).range(-10.0, 20.0),
        /// Rod-eye pin across the boom (m).
        rod_pin_across = Var::real(nominal::ROD_PIN[1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Cap-side dead volume (m3).
        v_dead1 = Var::real(nominal::V_DEAD1).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Rod-side dead volume (m3).
        v_dead2 = Var::real(nominal::V_DEAD2).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Internal leakage C_ic (m3/(s.Pa)).
        c_ic = Var::real(nominal::C_IC).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-9),
        /// Valve orifice gain at full live opening (m3/(s.Pa0.5)): the linear Q_M of eq. (16).
        k_valve = Var::real(nominal::K_VALVE).parameter().unit(&units::ORIFICE_GAIN).range(1e-9, 1e-4),
        /// Valve dead band x_d (fraction of the spool stroke).
        dead_band = Var::real(nominal::DEAD_BAND).parameter().unit(&units::ONE).range(0.0, 0.9),
        /// Load-sensing margin dP (Pa).
        margin = Var::real(nominal::MARGIN).parameter().unit(&units::PA).range(1e5, 1e7),
        /// Return pressure P_r (Pa).
        p_tank = Var::real(nominal::P_TANK).parameter().unit(&units::PA).range(0.0, 1e7),
    }
}

/// Step for the central differences of P_Ld: angle (rad) and rates (rad/s, rad/s²).
const FD: f64 = 1e-6;

/// The controller's nominal model of the boom.
#[derive(Debug, Clone, Copy)]
pub struct BoomModel {
    /// The linkage and the boom cylinder, built as the plant builds its own
    /// (`hydraulics::boom003`).
    pub boom: Boom,
    pub c_ic: f64,
    pub k_valve: f64,
    pub dead_band: f64,
    pub margin: f64,
    pub p_tank: f64,
}

/// The model's coefficients at one angle.
#[derive(Debug, Clone, Copy)]
pub struct Coefficients {
    /// D_c (kg m²).
    pub d_c: f64,
    /// G_c (N m).
    pub g_c: f64,
    /// g l_g / l_e² (rad/s²).
    pub gl: f64,
    /// l_e² (m²).
    pub l_e2: f64,
    /// ∂y/∂θ2 (m/rad).
    pub jac: f64,
    /// Cylinder stroke y (m).
    pub y: f64,
}

impl BoomModel {
    fn read(v: &Values<V>) -> BoomModel {
        let linkage = Nominal {
            lengths: [v.real(V::l_boom), v.real(V::l_stick), v.real(V::l_bucket)],
            masses: [v.real(V::m_boom), v.real(V::m_stick), v.real(V::m_bucket)],
            inertias: [v.real(V::i_boom), v.real(V::i_stick), v.real(V::i_bucket)],
            com_fraction: v.real(V::com_fraction),
            q_locked: [v.real(V::q_stick), v.real(V::q_bucket)],
            base_pin: [v.real(V::base_pin_x), v.real(V::base_pin_z)],
            rod_pin: [v.real(V::rod_pin_along), v.real(V::rod_pin_across)],
            a1: v.real(V::a1),
            a2: v.real(V::a2),
            retracted: v.real(V::retracted),
            stroke: v.real(V::stroke),
            v_dead: [v.real(V::v_dead1), v.real(V::v_dead2)],
        };
        BoomModel {
            boom: linkage.boom(),
            c_ic: v.real(V::c_ic),
            k_valve: v.real(V::k_valve),
            dead_band: v.real(V::dead_band),
            margin: v.real(V::margin),
            p_tank: v.real(V::p_tank),
        }
    }

    /// Eq. (4)'s coefficients without payload: the plant's linkage
    /// (`hydraulics::boom003::Boom::mechanics`), with `gl = g l_g / l_e²`.
    pub fn coefficients(&self, theta: f64) -> Result<Coefficients, String> {
        let m = self.boom.mechanics(theta)?;
        Ok(Coefficients {
            d_c: m.d_c,
            g_c: m.g_c,
            gl: GRAVITY * m.l_g / m.l_e2,
            l_e2: m.l_e2,
            jac: m.jac,
            y: m.y,
        })
    }
}

/// Gains, bounds and switches, read once per call.
#[derive(Debug, Clone, Copy)]
struct Params {
    k1: f64,
    k2: f64,
    k3: f64,
    c23: f64,
    gamma: [f64; 3],
    q_min: [f64; 3],
    q_max: [f64; 3],
    dbi: bool,
    ts: f64,
}

impl Params {
    fn read(v: &Values<V>) -> Params {
        Params {
            k1: v.real(V::k1),
            k2: v.real(V::k2),
            k3: v.real(V::k3),
            c23: v.real(V::c23),
            gamma: [v.real(V::gamma1), v.real(V::gamma2), v.real(V::gamma3)],
            q_min: [v.real(V::q1_min), v.real(V::q2_min), v.real(V::q3_min)],
            q_max: [v.real(V::q1_max), v.real(V::q2_max), v.real(V::q3_max)],
            dbi: v.boolean(V::dead_band_inverse),
            ts: v.real(V::ts),
        }
    }
}

/// Eq. (18)'s discontinuous projection of one component: the rate `r` is zeroed where it
/// would push the estimate `q` out of `[lo, hi]`.
pub fn project(q: f64, r: f64, lo: f64, hi: f64) -> f64 {
    if (q >= hi && r > 0.0) || (q <= lo && r < 0.0) {
        0.0
    } else {
        r
    }
}

/// Eq. (25): the spool command (normalised stroke) for the live opening `x_nav`, with or
/// without the dead-band inverse.
pub fn dead_band_inverse(x_nav: f64, dead_band: f64, on: bool) -> f64 {
    let live = (1.0 - dead_band) * x_nav;
    if !on || x_nav == 0.0 {
        live
    } else if x_nav > 0.0 {
        dead_band + live
    } else {
        -dead_band + live
    }
}

/// The result of one ARC evaluation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ArcTerms {
    pub p_ld: f64,
    pub z2: f64,
    pub z3: f64,
    pub q_ld: f64,
    pub x_nav: f64,
    pub u_unsat: f64,
    pub u: f64,
    /// Γτ, the unprojected adaptation rate.
    pub rate: [f64; 3],
}

/// Step 1, eq. (19): `(P_Ld, z2)` at the state and reference, for the estimates `q`.
fn desired_force(
    model: &BoomModel,
    p: &Params,
    q: &[f64; 3],
    theta: f64,
    theta_dot: f64,
    r: &[f64; 3],
) -> Result<(f64, f64), String> {
    let c = model.coefficients(theta)?;
    let z1 = theta - r[0];
    let theta_r_dot = r[1] - p.k1 * z1;
    let theta_r_ddot = r[2] - p.k1 * (theta_dot - r[1]);
    let z2 = theta_dot - theta_r_dot;
    let p_lda = c.d_c / c.jac * ((theta_r_ddot + c.gl - q[1]) / q[0] - c.gl) + c.g_c / c.jac;
    let phi2 = [(c.jac * p_lda - c.g_c) / c.d_c + c.gl, 1.0, 0.0];
    let k2s1 = 0.5 * norm2(&phi2, &p.gamma);
    let p_lds = -c.d_c / (p.q_min[0] * c.jac) * (p.k2 + k2s1) * z2;
    Ok((p_lda + p_lds, z2))
}

/// `‖Γ φ‖²`.
fn norm2(phi: &[f64; 3], gamma: &[f64; 3]) -> f64 {
    (0..3).map(|i| (gamma[i] * phi[i]).powi(2)).sum()
}

/// The whole control law at one sample: `q_l_prev` is the previous sample's `Q_Ld` (the
/// regressor's `Q_L`).
fn control(
    model: &BoomModel,
    p: &Params,
    q: &[f64; 3],
    inp: &BoomInputs,
    q_l_prev: f64,
) -> Result<ArcTerms, String> {
    let (th, w, r) = (inp.theta, inp.theta_dot, inp.r);
    let c = model.coefficients(th)?;
    let (p_ld, z2) = desired_force(model, p, q, th, w, &r)?;
    let f = |th: f64, w: f64, r: [f64; 3]| desired_force(model, p, q, th, w, &r).map(|x| x.0);
    let central = |a: f64, b: f64| (a - b) / (2.0 * FD);
    let d_theta = central(f(th + FD, w, r)?, f(th - FD, w, r)?);
    let d_omega = central(f(th, w + FD, r)?, f(th, w - FD, r)?);
    let d_r0 = central(
        f(th, w, [r[0] + FD, r[1], r[2]])?,
        f(th, w, [r[0] - FD, r[1], r[2]])?,
    );
    let d_r1 = central(
        f(th, w, [r[0], r[1] + FD, r[2]])?,
        f(th, w, [r[0], r[1] - FD, r[2]])?,
    );

    let cyl = &model.boom.cyl;
    let p_l = cyl.force(inp.p1, inp.p2);
    let z3 = p_l - p_ld;
    let phi2 = [(c.jac * p_l - c.g_c) / c.d_c + c.gl, 1.0, 0.0];
    let theta_ddot_hat = q[0] * phi2[0] + q[1] - c.gl;
    let p_ldc_dot = d_theta * w + d_omega * theta_ddot_hat + d_r0 * r[1] + d_r1 * r[2];

    let (v1, v2) = cyl.volumes(c.y);
    let a_k = cyl.a1 * cyl.a1 / v1 + cyl.a2 * cyl.a2 / v2;
    let leak = model.c_ic * (inp.p1 - inp.p2) * (cyl.a1 / v1 + cyl.a2 / v2);
    let k3s1 = 0.5 * norm2(&phi2, &p.gamma);
    let q_lda = a_k * c.jac * w + leak + (p_ldc_dot - p.c23 * q[0] * c.d_c / c.jac * z2) / q[2];
    let q_lds = -(p.k3 + k3s1) * z3 / p.q_min[2];
    let q_ld = q_lda + q_lds;

    // Eq. (24): the LUDV edges' drops for the direction Q_Ld asks for.
    let pos = |x: f64| x.max(1e5).sqrt();
    let (f1, f2) = if q_ld >= 0.0 {
        (model.margin.sqrt(), pos(inp.p2 - model.p_tank))
    } else {
        (pos(inp.p1 - model.p_tank), model.margin.sqrt())
    };
    let denom = model.k_valve * (cyl.a1 / v1 * f1 + cyl.a2 / v2 * f2);
    let x_nav = saturate(q_ld / denom, -1.0, 1.0);
    let u_unsat = dead_band_inverse(q_ld / denom, model.dead_band, p.dbi);
    let u = dead_band_inverse(x_nav, model.dead_band, p.dbi);

    // Adaptation function τ = φ2 z2 + w φ3 z3.
    let weight = c.jac * c.jac / (p.c23 * c.d_c * c.d_c);
    let x3 = -a_k * c.jac * w - leak + q_l_prev;
    let phi3 = [-d_omega * phi2[0], -d_omega, x3];
    let mut rate = [0.0; 3];
    for i in 0..3 {
        rate[i] = p.gamma[i] * (phi2[i] * z2 + weight * phi3[i] * z3);
    }
    Ok(ArcTerms {
        p_ld,
        z2,
        z3,
        q_ld,
        x_nav,
        u_unsat,
        u,
        rate,
    })
}

/// The seed-003 ARC. The struct is the whole controller state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Boom003Arc {
    clock: SampleClock,
    /// Time of the last sample, `None` before the first.
    last_t: Option<f64>,
    /// The estimates q̂ = [q̂1, q̂2, q̂3].
    q: [f64; 3],
    /// The last sample's adaptation rate Γτ (applied over the hold interval that follows it).
    rate: [f64; 3],
    terms: ArcTerms,
    e: f64,
    r0: f64,
    theta: f64,
    saturated: i8,
}

impl Boom003Arc {
    fn fresh(t0: f64, v: &Values<V>) -> Boom003Arc {
        Boom003Arc {
            clock: SampleClock::new(t0),
            last_t: None,
            q: [
                v.real(V::q1_start),
                v.real(V::q2_start),
                v.real(V::q3_start),
            ],
            rate: [0.0; 3],
            terms: ArcTerms::default(),
            e: 0.0,
            r0: 0.0,
            theta: 0.0,
            saturated: 0,
        }
    }

    /// The estimates q̂.
    pub fn estimates(&self) -> [f64; 3] {
        self.q
    }

    fn sample(
        &mut self,
        model: &BoomModel,
        p: &Params,
        inp: &BoomInputs,
        t: f64,
    ) -> Result<(), String> {
        // Eq. (18): the previous sample's rate over the hold interval, projected, then clamped
        // so that the discrete estimate never leaves the bounds.
        if let Some(dt) = self.last_t.map(|s| t - s).filter(|dt| *dt > 0.0) {
            for i in 0..3 {
                let r = project(self.q[i], self.rate[i], p.q_min[i], p.q_max[i]);
                self.q[i] = saturate(self.q[i] + dt * r, p.q_min[i], p.q_max[i]);
            }
        }
        let terms = control(model, p, &self.q, inp, self.terms.q_ld)?;
        self.rate = terms.rate;
        self.terms = terms;
        self.e = inp.theta - inp.r[0];
        self.r0 = inp.r[0];
        self.theta = inp.theta;
        self.last_t = Some(t);
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values<V>, model: &BoomModel) {
        values.set_real(V::u, self.terms.u);
        values.set_real(V::e, self.e);
        values.set_real(V::theta_ref, self.r0);
        values.set_real(V::theta_meas, self.theta);
        values.set_real(V::q1_hat, self.q[0]);
        values.set_real(V::q2_hat, self.q[1]);
        values.set_real(V::q3_hat, self.q[2]);
        if let Ok(c) = model.coefficients(self.theta) {
            values.set_real(V::m_payload_hat, (1.0 / self.q[0] - 1.0) * c.d_c / c.l_e2);
        }
        values.set_real(V::p_ld, self.terms.p_ld);
        values.set_real(V::z3, self.terms.z3);
        values.set_real(V::x_nav, self.terms.x_nav);
    }
}

fn read_inputs(v: &Values<V>) -> BoomInputs {
    BoomInputs {
        r: [
            v.real(V::theta_d),
            v.real(V::theta_d_dot),
            v.real(V::theta_d_ddot),
        ],
        theta: v.real(V::theta),
        theta_dot: v.real(V::theta_dot),
        p1: v.real(V::p1),
        p2: v.real(V::p2),
    }
}

impl Model for Boom003Arc {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "boom003_arc",
        name: "Seed 003 adaptive robust boom controller",
        description: "Adaptive robust control with discontinuous projection of seed 003, Sec. \
                      IV, eqs. (17)-(26): backstepping on boom angle and load force, estimates \
                      of q = [q1 (payload), q2 (disturbance), beta_e], LUDV flow inverse and \
                      dead-band inverse (switchable)",
        seed: "003",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "Adaptive robust controller of seed 003 for the boom003 plant. Step 1: \
            z1 = theta - theta_d, z2 = theta_dot - theta_dot_d + k1 z1; the desired load force \
            P_Ld = P_Lda + P_Lds (19) from the model of eq. (17) with the estimates q1_hat \
            (payload), q2_hat (lumped disturbance acceleration). Step 2: z3 = P1 A1 - P2 A2 - \
            P_Ld; the desired load flow Q_Ld = Q_Lda + Q_Lds (22) with q3_hat = beta_e; the \
            net opening x_nav from the LUDV flow map (24), then the dead-band inverse (25) \
            (dead_band_inverse = false: u = (1 - x_d) x_nav, the ablation). Adaptation q_hat' \
            = Proj(Gamma tau), tau = phi2 z2 + w phi3 z3, with the discontinuous projection \
            onto [q_min, q_max] (18); the discrete update is clamped, so the estimates stay \
            inside the bounds at every sample. Robust gains per eq. (26). The reference \
            inputs theta_d, theta_d_dot, theta_d_ddot are in rad, rad/s, rad/s2 but declared \
            without a unit, because the project's reference generator declares metres. \
            theta_ref and theta_meas echo the sampled reference and measurement (rad).",
    };

    fn instantiate(values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Boom003Arc::fresh(ctx.start_time, values))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let model = BoomModel::read(values);
        let p = Params::read(values);
        let inp = read_inputs(values);
        let fresh = Boom003Arc::fresh(ctx.start_time, values);
        let mut preview = fresh.clone();
        preview.sample(&model, &p, &inp, ctx.start_time)?;
        preview.write_outputs(values, &model);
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
        StepError::check_interval("boom003_arc", t, h)?;
        let model = BoomModel::read(values);
        let p = Params::read(values);
        let inp = read_inputs(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let mut next = self.clone();
            next.sample(&model, &p, &inp, t)
                .map_err(|e| StepError::Discard(format!("boom003_arc: {e}")))?;
            next.clock.take(due);
            if !(next.terms.u.is_finite() && next.q.iter().all(|q| q.is_finite())) {
                return Err(StepError::Discard(format!(
                    "boom003_arc: the command became non-finite at t = {t} s"
                )));
            }
            next.saturated = report_saturation(
                "boom003_arc",
                self.saturated,
                saturation_side(next.terms.u_unsat, -1.0, 1.0),
                next.terms.u,
                next.terms.u_unsat,
                t,
                ctx,
            );
            *self = next;
        }
        self.write_outputs(values, &model);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let p = Params::read(values);
        for i in 0..3 {
            if p.q_min[i] >= p.q_max[i] {
                return Err(format!(
                    "q{}_min = {} must be below q{}_max = {}",
                    i + 1,
                    p.q_min[i],
                    i + 1,
                    p.q_max[i]
                ));
            }
        }
        let start = [
            values.real(V::q1_start),
            values.real(V::q2_start),
            values.real(V::q3_start),
        ];
        for (i, q) in start.iter().enumerate() {
            if *q < p.q_min[i] || *q > p.q_max[i] {
                return Err(format!(
                    "q{}_start = {q} lies outside [{}, {}]",
                    i + 1,
                    p.q_min[i],
                    p.q_max[i]
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Boom003Arc>().unwrap();
    }

    /// Eq. (25) and its ablation; eq. (18)'s projection.
    #[test]
    fn dead_band_inverse_and_projection() {
        assert_eq!(dead_band_inverse(0.0, 0.25, true), 0.0);
        assert!((dead_band_inverse(0.4, 0.25, true) - 0.55).abs() < 1e-15);
        assert!((dead_band_inverse(-0.4, 0.25, true) + 0.55).abs() < 1e-15);
        assert!((dead_band_inverse(0.4, 0.25, false) - 0.3).abs() < 1e-15);
        assert_eq!(project(1.0, 0.5, 0.3, 1.0), 0.0);
        assert_eq!(project(1.0, -0.5, 0.3, 1.0), -0.5);
        assert_eq!(project(0.3, -0.5, 0.3, 1.0), 0.0);
        assert_eq!(project(0.5, 0.5, 0.3, 1.0), 0.5);
    }

    /// The nominal-model parameters start at `hydraulics::boom003`'s defaults.
    #[test]
    fn start_values_are_the_hydraulics_nominal() {
        let model = BoomModel::read(&Values::<V>::start());
        assert_eq!(model.boom, Nominal::default().boom());
        assert_eq!(
            (model.c_ic, model.k_valve, model.dead_band),
            (nominal::C_IC, nominal::K_VALVE, nominal::DEAD_BAND)
        );
        assert_eq!(
            (model.margin, model.p_tank),
            (nominal::MARGIN, nominal::P_TANK)
        );
    }

    /// The model's coefficients are the plant's (same Lagrange model, no payload).
    #[test]
    fn nominal_model_matches_the_plant() {
        use fmu_plant::boom003::{Boom003, V as P};
        let model = BoomModel::read(&Values::<V>::start());
        let mut pv = Values::<P>::start();
        pv.set_real(P::theta_start, 0.3);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut plant = Boom003::instantiate(&pv, &mut ctx).unwrap();
        plant.initialize(&mut pv, &mut ctx).unwrap();
        let c = model.coefficients(0.3).unwrap();
        assert!((c.d_c - pv.real(P::inertia)).abs() < 1e-9 * c.d_c);
        assert!((c.g_c - pv.real(P::gravity_torque)).abs() < 1e-9 * c.g_c.abs());
        assert!((c.y - pv.real(P::y_cyl)).abs() < 1e-12);
    }
}
