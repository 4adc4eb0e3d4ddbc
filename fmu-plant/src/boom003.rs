//! Seed 003: the boom of a Sunward SWE85 excavator on its boom cylinder and an LUDV valve
//! section, "Modeling and controlling for hydraulic excavator's arm" (Zhang, He, Hao, Zhang),
//! eqs. (4)-(14).
//!
//! State `x = [θ2, θ̇2, P1, P2, x_v]`: boom angle from the horizontal (rad), its rate, the cap-
//! and rod-side pressures (Pa) and the spool position (normalised, after the pilot stage).
//!
//! ```text
//! (4)  (D_c + m_L l_e²) θ̈2 + G_c(θ2) + m_L g l_g(θ2) = ∂y/∂θ2 (P1 A1 − P2 A2) − T(θ̇2)
//! (10) Ṗ1 = βe/V1 [Q1 − C_ic (P1 − P2) − A1 ∂y/∂θ2 θ̇2]              V1 = V01 + A1 y   (8)
//! (11) Ṗ2 = βe/V2 [C_ic (P1 − P2) − Q2 + A2 ∂y/∂θ2 θ̇2]              V2 = V02 − A2 y
//! (12)-(13) Q1, Q2: LUDV flows (hydraulics::ludv): compensated meter-in, meter-out to tank
//! (14) x_nav: symmetric dead band x_d;  Fig. 6: two-segment flow gain;  τ_p ẋ_v = u − x_v
//! ```
//!
//! The stick and the bucket are held at fixed joint angles (`q_stick`, `q_bucket`), so `D_c`
//! and `G_c` of eq. (4) are the boom-joint entry of the three-link arm's inertia matrix and
//! gravity vector (`hydraulics::arm`, the same Lagrange mechanics as seed 000; with the other
//! joints locked `D_c` does not depend on θ2 and there is no Coriolis term). The payload m_L is
//! a point mass at the bucket tip: `l_e` is the tip's distance from the boom foot and `l_g` its
//! horizontal lever (eq. (4)'s definitions). `∂y/∂θ2` comes from the boom cylinder's pins
//! (`hydraulics::hinge::Direct`), the chambers from `hydraulics::cylinder`, with eqs. (10)-(11)
//! extended by the internal leakage `C_ic` (external leakage neglected, as the paper does).
//! `T` is viscous plus regularised Coulomb joint friction.
//!
//! Parameter set: the paper gives no numbers. The defaults are SWE85 estimates
//! (`docs/modeling.md#seed-003-swe85-estimates`: boom/stick/bucket ≈ 3.7/1.7/0.85 m, 420/200/180
//! kg, boom cylinder 110/65 mm × 0.85 m, relief 24.5–27 MPa, A10VO 63–71 cm³/rev, ΔP 1.5–2.5 MPa,
//! dead band 20–30 %, pilot lag 50–100 ms, C_ic 1e-12…1e-11, βe 7e8), not excavator000's geometry
//! (a larger machine: 4.24 m, 762 kg boom). The cylinder's pins are chosen (no drawing is given) so
//! that the 0.85 m stroke spans the boom's −48…+41° (the paper's test needs −42…+38°) with
//! 0.45–0.60 m of lever. Everything is an estimate that needs a spec sheet.
//!
//! # Work per communication step
//!
//! One `fmi2DoStep` takes at most `hydraulics::MAX_SUBSTEPS` = 10^6 RK4 sub-steps (about a
//! second of work), each of the sub-step actually taken (`max_substep`, shorter when the
//! stiffest mode asks for it). With the default `max_substep = 1e-4 s` the largest step is
//! therefore 100 s, or less. A longer step is refused with `fmi2Discard` and a message that
//! names the largest step accepted at that state; the instance keeps its state at `t`, so the
//! master can retry with shorter steps.

use crate::substeps::Numerics;
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use hydraulics::boom003::{self as nominal, Boom, Nominal};
use hydraulics::cylinder::EndStops;
use hydraulics::ludv::Ludv;
use hydraulics::valve::limit_rate;
use hydraulics::{advance, lag_rate, saturate, StepMemory};
use serde::{Deserialize, Serialize};

#[cfg(test)]
const DEG: f64 = core::f64::consts::PI / 180.0;

/// Gravitational acceleration (m/s²).
pub use hydraulics::boom003::GRAVITY;

variables! {
    /// Variables of the seed-003 boom plant.
    pub enum V {
        // ----- inputs --------------------------------------------------------------------
        /// Normalised valve command u (1), the pilot current over its rated value: +1 opens
        /// the boom-up edges fully (supply to the cap side), -1 the boom-down edges.
        u = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),

        // ----- outputs -------------------------------------------------------------------
        /// Boom angle theta2 from the horizontal (rad), counter-clockwise (up) positive.
        theta = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Boom angular rate dtheta2/dt (rad/s).
        theta_dot = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Cap-side (head) pressure P1 (Pa).
        p1 = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Rod-side pressure P2 (Pa).
        p2 = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Valve flow into the cap side Q1 of eq. (12) (m3/s).
        q1 = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Valve flow out of the rod side Q2 of eq. (13) (m3/s), positive when extending.
        q2 = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Cylinder stroke y from full retraction (m).
        y_cyl = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Hydraulic force P1 A1 - P2 A2 (N).
        f_cyl = Var::REAL.output().unit(&units::N).nominal(1e5),
        /// Load-sensing pump pressure (Pa).
        p_pump = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Spool position x_v after the pilot stage (1).
        x_v = Var::REAL.output().unit(&units::ONE),
        /// Boom-joint inertia with the payload, D_c + m_L l_e^2 (kg.m2).
        inertia = Var::REAL.output().unit(&units::KG_M2).nominal(1e4),
        /// Gravity torque with the payload, G_c + m_L g l_g (N.m).
        gravity_torque = Var::REAL.output().unit(&units::N_M).nominal(1e4),

        // ----- parameters: payload -------------------------------------------------------
        // Eq. (4)'s unknown load in the bucket. 0 by default; the scenarios set one the
        // controllers do not know.
        /// Payload m_L at the bucket tip (kg).
        m_payload = Var::real(0.0).parameter().unit(&units::KG).range(0.0, 5000.0),

        // ----- parameters: links (SWE85 estimates, docs/modeling.md#seed-003-swe85-estimates) ---
        /// Boom length l2, boom foot to stick joint (m). SWE85 estimate: about 3.7 m.
        l_boom = Var::real(nominal::L_BOOM).parameter().unit(&units::M).range(0.1, 20.0),
        /// Stick length l3 (m). SWE85 estimate: about 1.7 m.
        l_stick = Var::real(nominal::L_STICK).parameter().unit(&units::M).range(0.1, 20.0),
        /// Bucket length l4, bucket joint to tip (m). SWE85 estimate: about 0.85 m.
        l_bucket = Var::real(nominal::L_BUCKET).parameter().unit(&units::M).range(0.05, 10.0),
        /// Boom mass m2 (kg). SWE85 estimate: about 420 kg.
        m_boom = Var::real(nominal::M_BOOM).parameter().unit(&units::KG).range(1.0, 1e5),
        /// Stick mass m3 (kg). SWE85 estimate: about 200 kg.
        m_stick = Var::real(nominal::M_STICK).parameter().unit(&units::KG).range(1.0, 1e5),
        /// Bucket mass m4 (kg). SWE85 estimate: about 180 kg.
        m_bucket = Var::real(nominal::M_BUCKET).parameter().unit(&units::KG).range(1.0, 1e5),
        // Not given: slender rods about their centres, m L^2 / 12 (479, 48, 10.8 kg.m2).
        /// Boom inertia I2 about its centre of mass (kg.m2).
        i_boom = Var::real(nominal::I_BOOM).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Stick inertia I3 about its centre of mass (kg.m2).
        i_stick = Var::real(nominal::I_STICK).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Bucket inertia I4 about its centre of mass (kg.m2).
        i_bucket = Var::real(nominal::I_BUCKET).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        // Not given: centres of mass at mid-link (r_i = l_i / 2, alpha_i = 0), as excavator000.
        /// Centres of mass along each link as a fraction of its length (1).
        com_fraction = Var::real(nominal::COM_FRACTION).parameter().unit(&units::ONE).range(0.0, 1.0),
        // The paper's test moves the boom only. Held at -100 deg (stick hanging down and a
        // little back) and -60 deg (bucket curled): a digging-ready pose, the tip 2.61 m ahead
        // of and 1.96 m below the boom foot at theta2 = 0 (hydraulics::boom003's test).
        /// Fixed stick joint angle theta3, relative to the boom (rad).
        q_stick = Var::real(nominal::Q_STICK).parameter().unit(&units::RAD).range(-3.2, 3.2),
        /// Fixed bucket joint angle theta4, relative to the stick (rad).
        q_bucket = Var::real(nominal::Q_BUCKET).parameter().unit(&units::RAD).range(-3.2, 3.2),
        // Not given: viscous joint friction (cylinder seals and pins), an estimate.
        /// Viscous boom-joint friction B (N.m.s/rad).
        b_joint = Var::real(500.0).parameter().unit(&units::N_M_S_PER_RAD).range(0.0, 1e7),
        // Not given: about 1 kN of seal friction on a 0.5 m lever.
        /// Coulomb boom-joint friction torque T_c (N.m), regularised by tanh(theta_dot/w_c).
        t_coulomb = Var::real(500.0).parameter().unit(&units::N_M).range(0.0, 1e6),
        /// Coulomb friction regularisation rate w_c (rad/s).
        w_coulomb = Var::real(0.01).parameter().unit(&units::RAD_PER_S).range(1e-4, 1.0),

        // ----- parameters: boom cylinder (docs/modeling.md#seed-003-swe85-estimates) -----
        // SWE85 estimate: 110 mm bore: pi/4 0.11^2 = 9.503e-3 m2.
        /// Cap-side area A1 (m2).
        a1 = Var::real(nominal::A1).parameter().unit(&units::M2).range(1e-5, 1.0),
        // SWE85 estimate: 65 mm rod: 9.503e-3 - pi/4 0.065^2 = 6.185e-3 m2.
        /// Rod-side annulus area A2 (m2).
        a2 = Var::real(nominal::A2).parameter().unit(&units::M2).range(1e-5, 1.0),
        // SWE85 estimate: 0.85 m stroke.
        /// Cylinder stroke (m).
        stroke = Var::real(nominal::STROKE).parameter().unit(&units::M).range(0.01, 10.0),
        // Chosen with the pins below: the test's -42..+38 deg stay 49 and 27 mm from the ends.
        /// Pin-to-pin length fully retracted (m).
        retracted = Var::real(nominal::RETRACTED).parameter().unit(&units::M).range(0.05, 20.0),
        // No drawing: cap pin 0.05 m ahead of and 0.60 m below the boom foot; rod eye 1.70 m
        // along the boom, 0.20 m below its axis. Gives dy/dtheta = 0.45..0.60 m/rad.
        /// Cap pin x in the base frame (m).
        base_pin_x = Var::real(nominal::BASE_PIN[0]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Cap pin z in the base frame (m).
        base_pin_z = Var::real(nominal::BASE_PIN[1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Rod-eye pin along the boom (m).
        rod_pin_along = Var::real(nominal::ROD_PIN[0]).parameter().unit(&units::M).range(-10.0, 20.0),
        /// Rod-eye pin across the boom, counter-clockwise normal (m).
        rod_pin_across = Var::real(nominal::ROD_PIN[1]).parameter().unit(&units::M).range(-10.0, 10.0),
        // About 3 m of 3/4" hose per side (0.85 L) plus the end clearance: 1 L.
        /// Cap-side dead volume V01 at full retraction (m3).
        v_dead1 = Var::real(nominal::V_DEAD1).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Rod-side dead volume at full extension (m3).
        v_dead2 = Var::real(nominal::V_DEAD2).parameter().unit(&units::M3).range(1e-6, 1.0),
        // SWE85 estimate: 1e-12..1e-11; the low end (a good piston seal: 0.6 L/min at 10 MPa).
        /// Internal leakage coefficient C_ic (m3/(s.Pa)).
        c_ic = Var::real(nominal::C_IC).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-9),
        // SWE85 estimate: 7e8 Pa.
        /// Effective bulk modulus beta_e (Pa).
        beta_e = Var::real(nominal::BETA_E).parameter().unit(&units::PA).range(1e8, 2.5e9),
        // Stiff contact at the stroke ends: 1e8 N/m (against 2e7 N/m of oil stiffness).
        /// End-stop stiffness (N/m); 0 = no end stops.
        k_stop = Var::real(1e8).parameter().unit(&units::N_PER_M).range(0.0, 1e11),
        /// End-stop damping (N.s/m).
        d_stop = Var::real(5e5).parameter().unit(&units::N_S_PER_M).range(0.0, 1e9),

        // ----- parameters: LUDV valve and pump (docs/modeling.md#seed-003-swe85-estimates) ---
        // Sized from the flow: the 20 s, 40 deg sine needs 0.22 rad/s x 0.6 m/rad x A1 =
        // 75 L/min; 120 L/min at full opening and the 2 MPa margin leaves reserve:
        // k = 2e-3 / sqrt(2e6).
        /// Orifice gain at full live opening, Q = k sqrt(dp) (m3/(s.Pa0.5)).
        k_valve = Var::real(nominal::K_VALVE).parameter().unit(&units::ORIFICE_GAIN).range(0.0, 1e-4),
        // SWE85 estimate: 20-30 % of the spool stroke; the middle.
        /// Dead band x_d of eq. (14), fraction of the spool stroke (1).
        dead_band = Var::real(nominal::DEAD_BAND).parameter().unit(&units::ONE).range(0.0, 0.9),
        // Fig. 6's two lines (no numbers printed; a choice,
        // docs/modeling.md#seed-003-swe85-estimates): fine metering up to 30 % of the live stroke
        // passes 15 % of the full area, the second line the rest.
        /// Knee of the two-segment flow gain: live opening (1).
        knee_opening = Var::real(0.3).parameter().unit(&units::ONE).range(0.01, 0.99),
        /// Knee of the two-segment flow gain: area fraction there (1).
        knee_area = Var::real(0.15).parameter().unit(&units::ONE).range(0.01, 0.99),
        // SWE85 estimate: pilot lag 50-100 ms; the middle.
        /// Pilot-stage time constant tau_p (s); 0 = static spool.
        tau_pilot = Var::real(0.075).parameter().unit(&units::S).range(0.0, 1.0),
        // SWE85 estimate: 1.5-2.5 MPa; the middle.
        /// Load-sensing margin dP (Pa).
        margin = Var::real(nominal::MARGIN).parameter().unit(&units::PA).range(1e5, 1e7),
        // SWE85 estimate: 24.5-27 MPa.
        /// Pump relief (pressure cut-off) (Pa).
        p_relief = Var::real(25e6).parameter().unit(&units::PA).range(1e6, 1e8),
        // SWE85 estimate: A10VO 63 cm3/rev at an assumed 2000 rpm: 126 L/min.
        /// Largest pump flow (m3/s).
        q_pump_max = Var::real(2.1e-3).parameter().unit(&units::M3_PER_S).range(1e-6, 1.0),
        /// Return pressure P_r (Pa, gauge).
        p_tank = Var::real(nominal::P_TANK).parameter().unit(&units::PA).range(0.0, 1e7),
        // Secondary (port) relief valves above the pump relief, as on every boom section.
        /// Port relief pressure (Pa).
        p_port_relief = Var::real(28e6).parameter().unit(&units::PA).range(1e6, 1e8),
        // 1e-9 m3/(s.Pa): 60 L/min per MPa over the setting.
        /// Port relief conductance (m3/(s.Pa)).
        g_port_relief = Var::real(1e-9).parameter().unit(&units::M3_PER_S_PA).range(1e-12, 1e-7),
        // Numerical: laminar below 1 bar, as the other plants.
        /// Orifice regularisation pressure (Pa).
        dp_reg = Var::real(1e5).parameter().unit(&units::PA).range(1e3, 1e6),

        // ----- parameters: start and numerics ----------------------------------------------
        /// Initial boom angle (rad).
        theta_start = Var::real(0.0).parameter().unit(&units::RAD).range(-1.5, 1.5),
        // P1 starts at the static holding pressure for this P2 (see `holding_pressure`).
        /// Initial rod-side pressure P2 (Pa); P1 starts where it holds the boom.
        p2_start = Var::real(1e6).parameter().unit(&units::PA).range(0.0, 1e8),
        // The stiffest mode of the defaults is the orifices' laminar slope on the dead volume,
        // beta/V0 * 2 k/sqrt(dp_reg) = 6.3e3 1/s: 1e-4 s keeps |lambda dt| <= 0.63.
        /// Largest internal RK4 sub-step of the fixed mode (s).
        max_substep = Var::real(1e-4).parameter().unit(&units::S).range(1e-7, 1e-2),
        /// Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps.
        adaptive = Var::boolean(false).parameter(),
        /// Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|).
        rel_tol = Var::real(crate::substeps::REL_TOL).parameter().unit(&units::ONE).range(1e-12, 1e-2),
    }
}

/// The plant's physics, built once per call from the parameters.
#[derive(Debug, Clone, Copy)]
struct Plant {
    /// The linkage and the boom cylinder (`hydraulics::boom003`).
    boom: Boom,
    stops: EndStops,
    valve: Ludv,
    m_payload: f64,
    b_joint: f64,
    t_coulomb: f64,
    w_coulomb: f64,
    c_ic: f64,
    beta: f64,
    tau_pilot: f64,
    p_port_relief: f64,
    g_port_relief: f64,
}

/// The boom-joint mechanics at one angle.
#[derive(Debug, Clone, Copy)]
struct Mechanics {
    /// D_c + m_L l_e² (kg m²).
    inertia: f64,
    /// G_c + m_L g l_g (N m).
    gravity: f64,
    /// Cylinder stroke from full retraction y (m).
    y: f64,
    /// ∂y/∂θ2 (m/rad).
    jac: f64,
}

impl Plant {
    fn read(v: &Values<V>) -> Plant {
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
        Plant {
            boom: linkage.boom(),
            stops: EndStops {
                stiffness: v.real(V::k_stop),
                damping: v.real(V::d_stop),
            },
            valve: Ludv {
                k: v.real(V::k_valve),
                dead_band: v.real(V::dead_band),
                knee_opening: v.real(V::knee_opening),
                knee_area: v.real(V::knee_area),
                margin: v.real(V::margin),
                p_relief: v.real(V::p_relief),
                q_pump_max: v.real(V::q_pump_max),
                p_tank: v.real(V::p_tank),
                dp_reg: v.real(V::dp_reg),
            },
            m_payload: v.real(V::m_payload),
            b_joint: v.real(V::b_joint),
            t_coulomb: v.real(V::t_coulomb),
            w_coulomb: v.real(V::w_coulomb),
            c_ic: v.real(V::c_ic),
            beta: v.real(V::beta_e),
            tau_pilot: v.real(V::tau_pilot),
            p_port_relief: v.real(V::p_port_relief),
            g_port_relief: v.real(V::g_port_relief),
        }
    }

    /// Eq. (4)'s coefficients and the cylinder geometry at the boom angle `theta`: the
    /// linkage's (`hydraulics::boom003::Boom::mechanics`) with the payload at the tip,
    /// `D_c + m_L l_e²` and `G_c + m_L g l_g`.
    fn mechanics(&self, theta: f64) -> Result<Mechanics, String> {
        let c = self.boom.mechanics(theta)?;
        Ok(Mechanics {
            inertia: c.d_c + self.m_payload * c.l_e2,
            gravity: c.g_c + self.m_payload * GRAVITY * c.l_g,
            y: c.y,
            jac: c.jac,
        })
    }

    /// The pressure P1 (Pa) that holds the boom at rest at `theta` with the rod side at `p2`:
    /// `∂y/∂θ2 (P1 A1 − P2 A2) = G_c + m_L g l_g` (eq. (4) with θ̇2 = θ̈2 = 0, no friction).
    fn holding_pressure(&self, theta: f64, p2: f64) -> Result<f64, String> {
        let m = self.mechanics(theta)?;
        Ok((m.gravity / m.jac + p2 * self.boom.cyl.a2) / self.boom.cyl.a1)
    }

    /// Flows into the chambers from the port reliefs (negative: bled to tank).
    fn relief(&self, p: f64) -> f64 {
        -self.g_port_relief * (p - self.p_port_relief).max(0.0)
    }

    /// The state derivative of eqs. (4), (10), (11) and the pilot stage.
    fn derivatives(&self, x: &[f64; 5], u: f64) -> Result<[f64; 5], String> {
        let [theta, theta_dot, p1, p2, x_v] = *x;
        let m = self.mechanics(theta)?;
        let y_dot = m.jac * theta_dot;
        let f_stop = self.stops.force(m.y, y_dot, self.boom.cyl.stroke);
        let friction =
            self.b_joint * theta_dot + self.t_coulomb * (theta_dot / self.w_coulomb).tanh();
        // Eq. (4) solved for θ̈2.
        let theta_ddot =
            (m.jac * (self.boom.cyl.force(p1, p2) + f_stop) - m.gravity - friction) / m.inertia;
        // Eqs. (12)-(14).
        let s = self.valve.live_opening(x_v);
        let (q1, q2) = self.valve.flows(s, p1, p2);
        let leak = self.c_ic * (p1 - p2);
        // Eqs. (10)-(11), the chamber equations of hydraulics::cylinder with these inflows.
        let (r1, r2) = self.boom.cyl.pressure_rates(
            self.beta,
            m.y,
            y_dot,
            q1 - leak + self.relief(p1),
            leak - q2 + self.relief(p2),
        );
        // Anti-cavitation: the chambers refill from tank rather than fall below it.
        let p_min = self.valve.p_tank;
        let x_v_dot = lag_rate(x_v, u, self.tau_pilot);
        Ok([
            theta_dot,
            theta_ddot,
            limit_rate(p1, r1, p_min, f64::INFINITY),
            limit_rate(p2, r2, p_min, f64::INFINITY),
            x_v_dot,
        ])
    }

    /// An upper estimate of the stiffest rate |λ| (1/s): the orifices' laminar slopes, the
    /// leakage and the port relief on the smallest volume; the oil spring and the end stop on the
    /// reflected inertia; friction; the pilot stage.
    fn stiffest_rate(&self, theta: f64) -> Result<f64, String> {
        let m = self.mechanics(theta)?;
        let v_min = self.boom.cyl.dead1.min(self.boom.cyl.dead2);
        let pressure = self.beta / v_min
            * (2.0 * self.valve.max_conductance() + 2.0 * self.c_ic + self.g_port_relief);
        let j2 = m.jac * m.jac;
        let spring = ((self.boom.cyl.max_stiffness(self.beta) + self.stops.stiffness) * j2
            / m.inertia)
            .sqrt();
        let friction =
            (self.b_joint + self.t_coulomb / self.w_coulomb + self.stops.damping * j2) / m.inertia;
        let pilot = if self.tau_pilot > 0.0 {
            1.0 / self.tau_pilot
        } else {
            0.0
        };
        Ok(pressure + spring + friction + pilot)
    }
}

/// The seed-003 boom plant. The state array is the whole model state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Boom003 {
    /// `[θ2 (rad), θ̇2 (rad/s), P1 (Pa), P2 (Pa), x_v (1)]`.
    x: [f64; 5],
    /// The adaptive sub-step proposed for the next communication step.
    memory: StepMemory,
}

impl Boom003 {
    /// The state `[θ2, θ̇2, P1, P2, x_v]`.
    pub fn state(&self) -> [f64; 5] {
        self.x
    }

    fn write_outputs(&self, values: &mut Values<V>, p: &Plant) -> Result<(), String> {
        let [theta, theta_dot, p1, p2, x_v] = self.x;
        let m = p.mechanics(theta)?;
        let s = p.valve.live_opening(x_v);
        let (q1, q2) = p.valve.flows(s, p1, p2);
        values.set_real(V::theta, theta);
        values.set_real(V::theta_dot, theta_dot);
        values.set_real(V::p1, p1);
        values.set_real(V::p2, p2);
        values.set_real(V::q1, q1);
        values.set_real(V::q2, q2);
        values.set_real(V::y_cyl, m.y);
        values.set_real(V::f_cyl, p.boom.cyl.force(p1, p2));
        values.set_real(V::p_pump, p.valve.pump_pressure(s, p1, p2));
        values.set_real(V::x_v, x_v);
        values.set_real(V::inertia, m.inertia);
        values.set_real(V::gravity_torque, m.gravity);
        Ok(())
    }
}

fn command(values: &Values<V>) -> f64 {
    saturate(values.real(V::u), -1.0, 1.0)
}

impl Model for Boom003 {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "boom003",
        name: "Seed 003 excavator boom on an LUDV valve",
        description: "SWE85 excavator boom of seed 003, eqs. (4)-(14): Lagrange boom dynamics \
                      with an unknown payload, boom cylinder with internal leakage, LUDV \
                      pressure-compensated valve with dead band, two-segment flow gain and \
                      pilot lag, load-sensing pump with margin and relief",
        seed: "003",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation: "The boom of a Sunward SWE85 excavator with the stick and bucket held at \
            fixed joint angles and a payload m_L at the bucket tip. Boom: (D_c + m_L l_e^2) \
            theta'' + G_c + m_L g l_g = dy/dtheta (P1 A1 - P2 A2) - T (4), with D_c and G_c \
            from the three-link Lagrange model and T viscous plus regularised Coulomb friction. \
            Chambers: P1' = beta/V1 (Q1 - C_ic (P1 - P2) - A1 y'), P2' = beta/V2 (C_ic (P1 - \
            P2) - Q2 + A2 y') (10)-(11). LUDV valve: the spool follows the command through a \
            first-order pilot lag tau_pilot; a symmetric dead band (14); a two-segment \
            piecewise-linear metering area (Fig. 6); the meter-in edge passes Q = k a \
            sqrt(dP) at the load-sensing margin dP (load independent) unless the pump relief \
            leaves less, the meter-out edge Q = k a sqrt(P - P_r) (12)-(13); the pump flow is \
            capped at q_pump_max. Port reliefs bleed above p_port_relief, anti-cavitation \
            keeps the chambers above P_r, end stops at both ends of the stroke. No numbers are \
            given in the paper: the defaults are SWE85-class estimates of docs/modeling.md, seed 003 \
            (boom 3.7 m / 420 kg, stick 1.7 m / 200 kg, bucket 0.85 m / 180 kg, cylinder \
            110/65 mm x 0.85 m, margin 2 MPa, relief 25 MPa, dead band 25 %, pilot lag 75 ms, \
            C_ic 1e-12 m3/(s.Pa), beta 0.7 GPa). P1 starts at the holding pressure for \
            p2_start. Integrated with fixed-step RK4 in sub-steps of at most max_substep. One step takes at most \
            10^6 sub-steps (at most 100 s with the default max_substep); a longer step is \
            discarded with a message naming the largest step accepted. With adaptive = true \
            the sub-steps are Bogacki-Shampine 3(2) under error control at rel_tol instead \
            (their step-size memory is part of the FMU state).",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Boom003 {
            x: [0.0; 5],
            memory: StepMemory::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, _ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Plant::read(values);
        let theta = values.real(V::theta_start);
        let p2 = values.real(V::p2_start);
        let p1 = p.holding_pressure(theta, p2)?;
        if p1.is_nan() || p1 < 0.0 {
            return Err(format!(
                "boom003: no positive cap pressure holds the boom at theta_start = {theta} rad \
                 with p2_start = {p2} Pa (P1 = {p1} Pa)"
            ));
        }
        self.x = [theta, 0.0, p1, p2, command(values)];
        self.memory = StepMemory::default();
        self.write_outputs(values, &p)
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        StepError::check_interval("boom003", t, h)?;
        let p = Plant::read(values);
        let u = command(values);
        let mut x0 = self.x;
        if p.tau_pilot <= 0.0 {
            x0[4] = u;
        }
        // The derivative fails only off the linkage's reach; such a stage is reported as NaN
        // and the step discarded below.
        let rhs = |_t: f64, x: &[f64; 5]| p.derivatives(x, u).unwrap_or([f64::NAN; 5]);
        let scale = [1.0, 1.0, p.p_port_relief, p.p_port_relief, 1.0];
        let (mut x1, memory, _) = Numerics::read(values, V::adaptive, V::rel_tol, V::max_substep)
            .rule(self.memory, || p.stiffest_rate(x0[0]), scale)
            .and_then(|how| advance(&rhs, &|_: &mut [f64; 5]| {}, t, &x0, h, &how, self.memory))
            .map_err(|e| StepError::Discard(format!("boom003: {e}")))?;
        // RK4 may step a refilling chamber a little below tank; the check valve holds it.
        x1[2] = x1[2].max(p.valve.p_tank);
        x1[3] = x1[3].max(p.valve.p_tank);
        self.x = x1;
        self.memory = memory;
        self.write_outputs(values, &p)
            .map_err(|e| StepError::Discard(format!("boom003: {e}")))
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let p = Plant::read(values);
        let m = p.mechanics(values.real(V::theta_start))?;
        if m.y < 0.0 || m.y > p.boom.cyl.stroke {
            return Err(format!(
                "theta_start = {} rad puts the boom cylinder at y = {} m, outside its stroke \
                 [0, {}] m",
                values.real(V::theta_start),
                m.y,
                p.boom.cyl.stroke
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type Run = fmu_core::testing::Run<Boom003>;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Boom003>().unwrap();
    }

    /// The declared start values are the linkage of `hydraulics::boom003` (one source: the
    /// declarations read its constants; this catches a parameter read into the wrong field).
    #[test]
    fn start_values_are_the_hydraulics_nominal() {
        let p = Plant::read(&Values::<V>::start());
        assert_eq!(p.boom, Nominal::default().boom());
        assert_eq!(
            (p.c_ic, p.beta, p.valve.k, p.valve.dead_band),
            (
                nominal::C_IC,
                nominal::BETA_E,
                nominal::K_VALVE,
                nominal::DEAD_BAND
            )
        );
        assert_eq!(
            (p.valve.margin, p.valve.p_tank),
            (nominal::MARGIN, nominal::P_TANK)
        );
    }

    /// The comment's geometry: the stroke spans the test's −42…+38°, lever 0.45–0.60 m.
    #[test]
    fn geometry_covers_the_test() {
        let p = Plant::read(&Values::<V>::start());
        for deg in [-42.0, -2.0, 38.0] {
            let m = p.mechanics(deg * DEG).unwrap();
            assert!(m.y > 0.02 && m.y < 0.83, "{deg}: y = {}", m.y);
            assert!(m.jac > 0.43 && m.jac < 0.61, "{deg}: jac = {}", m.jac);
        }
        // Default valve: 120 L/min at full opening and the margin.
        let q = p.valve.flows(1.0, 5e6, 1e6).0 * 6e4;
        assert!((q - 120.0).abs() < 0.5, "{q}");
    }

    /// Static holding pressure by hand at θ2 = 0 (stick −100°, bucket −160° absolute), with a
    /// 300 kg payload: G = g Σ m_i x_ci + m_L g x_tip; ∂y/∂θ2 from the pins; P1 = (G/J + P2
    /// A2)/A1. The plant starts there and, valve in its dead band, stays there.
    #[test]
    fn static_holding_pressure_by_hand() {
        let m_l = 300.0;
        let mut r = Run::new(|v| {
            v.set_real(V::m_payload, m_l);
            v.set_real(V::u, 0.2);
            v.set_real(V::c_ic, 0.0);
        });
        let g = GRAVITY;
        let (c3, c4) = ((-100.0 * DEG).cos(), (-160.0 * DEG).cos());
        let x_stick = 3.7 + 0.85 * c3;
        let x_bucket = 3.7 + 1.7 * c3 + 0.425 * c4;
        let x_tip = 3.7 + 1.7 * c3 + 0.85 * c4;
        let torque = g * (420.0 * 1.85 + 200.0 * x_stick + 180.0 * x_bucket + m_l * x_tip);
        // Pins at θ2 = 0: cap (0.05, −0.60), rod (1.70, −0.20); e = unit vector cap → rod;
        // ∂p_rod/∂θ = ẑ × p_rod = (0.20, 1.70).
        let (ex, ez) = (1.65, 0.40);
        let len = f64::hypot(ex, ez);
        let jac = (ex * 0.20 + ez * 1.70) / len;
        let p1 = (torque / jac + 1e6 * 6.185e-3) / 9.503e-3;
        println!("hand: G = {torque} N.m, J = {jac} m/rad, P1 = {p1} Pa");
        assert!((r.get(V::gravity_torque) - torque).abs() < 1e-9 * torque);
        assert!(
            (r.get(V::p1) - p1).abs() < 1e-9 * p1,
            "{} vs {p1}",
            r.get(V::p1)
        );
        assert!((r.get(V::y_cyl) - (len - 1.23)).abs() < 1e-12);
        for _ in 0..2000 {
            r.step(1e-3);
        }
        // Without leakage it stays exactly there (the leaking case: the test below).
        let (theta, p1_end) = (r.get(V::theta), r.get(V::p1));
        println!("after 2 s: theta = {} deg, P1 = {p1_end} Pa", theta / DEG);
        assert!(theta.abs() < 1e-9, "{theta}");
        assert!((p1_end - p1).abs() < 1e-6 * p1, "{p1_end}");
        assert_eq!(r.get(V::q1), 0.0);
    }

    /// With the command anywhere in the dead band and no internal leakage the boom holds at
    /// any pose, payload or not; with the default C_ic it sinks no faster than the leakage
    /// C_ic (P1 − P2) can move the smaller (rod-side) area: |Δθ| <= C_ic ΔP t / (A2 ∂y/∂θ).
    #[test]
    fn holds_position_with_valve_in_dead_band() {
        for (theta0, m_l, u) in [(-40.0, 0.0, 0.24), (30.0, 400.0, -0.24), (0.0, 100.0, 0.0)] {
            for c_ic in [0.0, 1e-12] {
                let mut r = Run::new(|v| {
                    v.set_real(V::theta_start, theta0 * DEG);
                    v.set_real(V::m_payload, m_l);
                    v.set_real(V::u, u);
                    v.set_real(V::c_ic, c_ic);
                });
                let dp = r.get(V::p1) - r.get(V::p2);
                let p = Plant::read(&r.values);
                let jac = p.mechanics(theta0 * DEG).unwrap().jac;
                for _ in 0..2000 {
                    r.step(1e-3);
                }
                let drift = (r.get(V::theta) - theta0 * DEG).abs();
                let bound = c_ic * dp * 2.0 / (p.boom.cyl.a2 * jac);
                println!(
                    "{theta0} deg, {m_l} kg, u = {u}, C_ic = {c_ic}: drift {} deg in 2 s \
                     (leakage bound {} deg)",
                    drift / DEG,
                    bound / DEG
                );
                assert!(drift <= bound + 1e-6 * DEG, "{theta0}: drift {drift} rad");
                assert_eq!(r.get(V::q1), 0.0);
            }
        }
    }

    /// Open loop: u = +0.8 raises the boom at the rate the load-independent flow gives,
    /// Q1 = A1 ∂y/∂θ θ̇ (+ leakage), the same with and without payload; u = −0.8 lowers it.
    #[test]
    fn open_loop_rate_is_load_independent() {
        let rate = |m_l: f64, u: f64| {
            let mut r = Run::new(|v| {
                v.set_real(V::m_payload, m_l);
                v.set_real(V::theta_start, -20.0 * u.signum() * DEG);
            });
            r.values.set_real(V::u, u);
            for _ in 0..1500 {
                r.step(1e-3);
            }
            let p = Plant::read(&r.values);
            let m = p.mechanics(r.get(V::theta)).unwrap();
            (r.get(V::theta_dot), r.get(V::q1), m.jac * p.boom.cyl.a1)
        };
        let (w0, q0, a0) = rate(0.0, 0.8);
        let (w1, _, _) = rate(500.0, 0.8);
        println!("up: {w0} rad/s empty, {w1} rad/s with 500 kg");
        assert!(w0 > 0.1);
        assert!((w0 - w1).abs() < 0.03 * w0, "{w0} vs {w1}");
        assert!((q0 - a0 * w0).abs() < 0.03 * q0, "{q0} vs {}", a0 * w0);
        let (wd, _, _) = rate(0.0, -0.8);
        assert!(wd < -0.1, "{wd}");
    }

    /// Communication steps of 0.1, 1 and 10 ms, full command up into the end stop and down:
    /// finite, pressures below the port relief plus margin, angle within the stroke's range.
    #[test]
    fn stable_for_communication_steps_from_0_1_to_10_ms() {
        for &h in &[1e-4, 1e-3, 1e-2] {
            let mut r = Run::new(|_| {});
            let n = (12.0_f64 / h).round() as usize;
            let mut max_p = 0.0f64;
            for k in 0..n {
                let t = k as f64 * h;
                let u = if t < 6.0 { 1.0 } else { -1.0 };
                r.values.set_real(V::u, u);
                r.step(h);
                let th = r.get(V::theta);
                assert!(th.is_finite() && th.abs() < 60.0 * DEG, "h = {h}: {th}");
                max_p = max_p.max(r.get(V::p1)).max(r.get(V::p2));
            }
            println!(
                "h = {h}: max pressure {max_p} Pa, end angle {}",
                r.get(V::theta)
            );
            assert!(max_p < 29e6, "h = {h}: {max_p}");
            assert!(max_p > 20e6, "h = {h}: the stop must load the cylinder");
        }
    }

    /// A sampled sine command: θ converges as h shrinks (d(h/2, h/4) < 0.7 d(h, h/2)).
    #[test]
    fn converges_as_the_communication_step_shrinks() {
        let run = |h: f64| -> Vec<f64> {
            let mut r = Run::new(|v| v.set_real(V::m_payload, 200.0));
            let n = (2.0_f64 / h).round() as usize;
            let every = (8e-3_f64 / h).round() as usize;
            let mut out = Vec::new();
            for k in 0..n {
                let t = k as f64 * h;
                r.values
                    .set_real(V::u, 0.7 * (2.0 * core::f64::consts::PI * 1.0 * t).sin());
                r.step(h);
                if (k + 1) % every == 0 {
                    out.push(r.get(V::theta));
                }
            }
            out
        };
        let h = 8e-3;
        let (a, b, c) = (run(h), run(h / 2.0), run(h / 4.0));
        let diff = |x: &[f64], y: &[f64]| {
            x.iter()
                .zip(y)
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max)
        };
        let (d1, d2) = (diff(&a, &b), diff(&b, &c));
        println!("theta differences: d(h, h/2) = {d1:e}, d(h/2, h/4) = {d2:e} rad");
        assert!(d1 > 0.0 && d2 < 0.7 * d1, "{d1} {d2}");
    }

    /// A clone taken mid-run continues bit for bit.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let mut r = Run::new(|v| v.set_real(V::u, 0.6));
        for _ in 0..100 {
            r.step(1e-3);
        }
        let bytes = serde_json::to_string(&r.model).unwrap();
        let (values, t) = (r.values.clone(), r.t);
        for _ in 0..100 {
            r.step(1e-3);
        }
        let mut s = Run::new(|_| {});
        s.model = serde_json::from_str(&bytes).unwrap();
        s.values = values;
        s.t = t;
        for _ in 0..100 {
            s.step(1e-3);
        }
        assert_eq!(s.model.state(), r.model.state());
    }
}
