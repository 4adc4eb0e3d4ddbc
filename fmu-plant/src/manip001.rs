//! Seed 001: the boom and arm of a hydraulic manipulator converted from an excavator, "Research
//! on Motion Control of Hydraulic Manipulator Based on Prescribed Performance and Reinforcement
//! Learning" (Li, Qi), eqs. (1)-(6), Table 1, Sec. 5.
//!
//! State (8): `q = [q1, q2]` (boom angle from the horizontal, arm angle relative to the boom,
//! rad), `q̇` (rad/s), and the chamber pressures `P11, P12, P21, P22` (Pa; `Pi1` cap side of
//! cylinder i, `Pi2` rod side).
//!
//! ```text
//! (1)  M(q) q̈ + C(q, q̇) q̇ + B q̇ + G(q) = τ + τ_d           (the paper's ΔM, ΔC, ΔB, ΔG: the
//!                                                           plant is the truth, the controllers'
//!                                                           nominal models lack the payload)
//! (2)  ẋ_ha = ∂x_ha/∂q q̇ = diag(J_ha1, J_ha2) q̇              (each cylinder drives one joint)
//! (3)  τ = J_ha (A1 P1 − A2 P2)                            (+ end-stop forces)
//! (4)  Ṗ1 = βe (−A1 ẋ_ha + Q1) / V1,   Ṗ2 = βe (A2 ẋ_ha − Q2) / V2
//!      V1 = V01 + A1 x_ha,  V2 = V02 − A2 x_ha              (hydraulics::cylinder)
//! (5)  Q1 = k_v u [s(u) √(Ps − P1) + s(−u) √(P1 − Pr)]
//!      Q2 = k_v u [s(u) √(P2 − Pr) + s(−u) √(Ps − P2)]      (hydraulics::valve, u in V)
//! (6)  the same as a state equation in x3 = A1 P1 − A2 P2 (the controllers use that form)
//! ```
//!
//! `M`, `C q̇`, `G` are the Lagrange mechanics of the project's planar arm (`hydraulics::arm`,
//! three links, the bucket joint locked at `q_bucket`); the payload is a point mass at the
//! bucket tip merged into the bucket link. Table 1 prints "M ∈ R^{3×3}" and three links and
//! inertias, but the manipulator moves two joints: the bucket is a rigid part of the arm here.
//!
//! **Not in the paper (estimates, `docs/modeling.md#seed-001-cylinders-supply-and-relief` and the
//! sections after it; every one a parameter):**
//! - supply pressure: 10–12 MPa proposed (static holding needs 3.8–4.9 MPa on the boom cap side
//!   and 0.7–4.6 MPa on the arm rod side); the default is the middle, 11 MPa;
//! - hinge geometry (the paper's L_AE, L_AF, ∠EAN, … have no numbers): OpenHydraulics's
//!   excavator hinges scaled (boom ×0.254, arm ×0.315): boom cylinder from the base point
//!   (0.208, −0.184) m to (0.724, 0.300) m in the boom frame, J_ha1 ≈ 0.25–0.27 m/rad over the
//!   reference; arm cylinder from (L1 − 0.910, 0.419) = (0.896, 0.419) m in the boom frame to
//!   (−0.290, 0.068) m in the arm frame, J_ha2 ≈ −0.16…−0.30 m/rad (the estimate gives the boom pin
//!   relative to the arm joint: only that reading reproduces that J_ha2 range);
//! - dead volumes: V0 = A·x0 + 3e-4 m³ (`docs/modeling.md#shared-hydraulics`), i.e. 3e-4 m³ at each
//!   end of the stroke;
//! - bucket angle: −30° relative to the arm (not stated);
//! - centres of mass at mid-link, viscous joint friction B (not in Table 1: an estimate);
//! - strokes and retracted lengths chosen so the strokes cover the reference with margin.
//!
//! **Disturbance and sensors (Sec. 5).** `tau_d1`, `tau_d2` are external torque inputs; an
//! internal irregular disturbance (a sum of four sines of seeded frequencies 0.1–1.5 rad/s and
//! phases, peak `dist_amp*`, off by default, optionally built up from zero over `dist_ramp`)
//! stands for the paper's Fig. 6, which the text copy lacks. Sensor noise (off by default, `noise_on`): uniform ±`noise_x` (0.5 mm) on each
//! cylinder displacement sensor and ±`noise_p` (0.07 MPa) on each pressure sensor, from a
//! counter-based generator keyed by (`noise_seed`, sensor sample, channel), so a restored FMU
//! state gives the same noise. The sensors sample every `noise_period` (10 ms, Sec. 5's
//! sampling) and hold each reading until the next sample; the sample is the index
//! `floor(t / noise_period + 1e-6)`, not the bits of `t`, so that a master that sums its
//! steps (ecos) and one that counts them (libcosim) draw the same noise. The joint angles are what the paper's controller
//! computes from the cylinder lengths (Sec. 5's conversion), so the position noise reaches
//! `q` as `n_x / J_ha` (the first-order inverse of the hinge). The 10 ms sampling belongs to
//! the controllers.
//!
//! **Rig effects (off by default; the rig condition of docs/conditions.md draws them).** The
//! paper's eq. (5) valve is static and its friction only the joint term B: on a real machine
//! each cylinder has seal friction (Coulomb with a Stribeck peak, `hydraulics::friction`,
//! `f_coulomb1`, `f_coulomb2` with the shared `k_breakaway`, `v_stribeck`, `v_friction_reg`;
//! the force opposes the piston's velocity `J_ha q̇`), and each proportional valve's spool
//! lags its command, `ẋ_v = (sat(u) − x_v)/τ` (`tau_valve`; the valves then open to `x_v`,
//! two more states). With `f_coulomb* = 0` and `tau_valve = 0` the plant is the paper's, bit
//! for bit (`fmu-pack/tests/digests.rs`). Errors on βe and k_v are the parameters `beta_e`,
//! `kv1`, `kv2`, which the controllers keep at their nominal values.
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
use hydraulics::cylinder::EndStops;
use hydraulics::friction::Stribeck;
use hydraulics::manipulator::{self as nominal, Nominal};
pub use hydraulics::manipulator::{Kinematics, Manipulator};
use hydraulics::signal::saturate;
use hydraulics::valve::{clamp, limit_rate};
use hydraulics::{advance, uniform_noise, StepMemory};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Gravitational acceleration (m/s²), Table 1.
pub use hydraulics::manipulator::GRAVITY;

variables! {
    /// Variables of the seed-001 manipulator plant.
    pub enum V {
        // ----- inputs --------------------------------------------------------------------
        /// Boom proportional-valve command u1 (V): + extends the boom cylinder (raises the
        /// boom).
        u1 = Var::real(0.0).input().unit(&units::V).range(-10.0, 10.0),
        /// Arm proportional-valve command u2 (V): + extends the arm cylinder (folds the arm in,
        /// q2 falls).
        u2 = Var::real(0.0).input().unit(&units::V).range(-10.0, 10.0),
        /// External disturbance torque on the boom joint (N.m), added to the internal one.
        tau_d1 = Var::real(0.0).input().unit(&units::N_M).nominal(100.0),
        /// External disturbance torque on the arm joint (N.m), added to the internal one.
        tau_d2 = Var::real(0.0).input().unit(&units::N_M).nominal(100.0),

        // ----- outputs: measurements (noisy when noise_on) ---------------------------------
        /// Boom angle q1 from the horizontal (rad), from the cylinder sensor.
        q1 = Var::REAL.output().unit(&units::RAD),
        /// Arm angle q2 relative to the boom (rad), from the cylinder sensor.
        q2 = Var::REAL.output().unit(&units::RAD),
        /// Boom angular rate (rad/s).
        q1_dot = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Arm angular rate (rad/s).
        q2_dot = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Boom cylinder cap-side pressure P11 (Pa).
        p11 = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Boom cylinder rod-side pressure P12 (Pa).
        p12 = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Arm cylinder cap-side pressure P21 (Pa).
        p21 = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Arm cylinder rod-side pressure P22 (Pa).
        p22 = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Boom cylinder stroke x_ha1 from full retraction (m), as the sensor reads it.
        x_ha1 = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Arm cylinder stroke x_ha2 from full retraction (m), as the sensor reads it.
        x_ha2 = Var::REAL.output().unit(&units::M).nominal(0.1),

        // ----- outputs: true values ----------------------------------------------------------
        /// True boom angle (rad), without sensor noise.
        q1_true = Var::REAL.output().unit(&units::RAD),
        /// True arm angle (rad), without sensor noise.
        q2_true = Var::REAL.output().unit(&units::RAD),
        /// Boom cylinder force x3 = A11 P11 - A12 P12 (N), true pressures.
        f1 = Var::REAL.output().unit(&units::N).nominal(1e4),
        /// Arm cylinder force x3 = A21 P21 - A22 P22 (N), true pressures.
        f2 = Var::REAL.output().unit(&units::N).nominal(1e4),
        /// Boom cylinder lever J_ha1 = dx_ha1/dq1 (m/rad).
        j_ha1 = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Arm cylinder lever J_ha2 = dx_ha2/dq2 (m/rad).
        j_ha2 = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Disturbance torque on the boom joint, internal plus input (N.m).
        tau_dist1 = Var::REAL.output().unit(&units::N_M).nominal(100.0),
        /// Disturbance torque on the arm joint, internal plus input (N.m).
        tau_dist2 = Var::REAL.output().unit(&units::N_M).nominal(100.0),
        /// Bucket tip x, forward from the boom foot (m).
        tip_x = Var::REAL.output().unit(&units::M),
        /// Bucket tip z, up from the boom foot (m).
        tip_z = Var::REAL.output().unit(&units::M),

        // ----- parameters: links (Table 1) -----------------------------------------------
        /// Boom length L1 (m), Table 1.
        l1 = Var::real(nominal::L1).parameter().unit(&units::M).range(0.05, 20.0),
        /// Arm length L2 (m), Table 1.
        l2 = Var::real(nominal::L2).parameter().unit(&units::M).range(0.05, 20.0),
        /// Bucket length L3, bucket joint to teeth (m), Table 1.
        l3 = Var::real(nominal::L3).parameter().unit(&units::M).range(0.01, 10.0),
        /// Boom mass m1 (kg), Table 1.
        m1 = Var::real(nominal::M1).parameter().unit(&units::KG).range(0.1, 1e5),
        /// Arm mass m2 (kg), Table 1.
        m2 = Var::real(nominal::M2).parameter().unit(&units::KG).range(0.1, 1e5),
        /// Bucket mass m3 (kg), Table 1.
        m3 = Var::real(nominal::M3).parameter().unit(&units::KG).range(0.1, 1e5),
        /// Boom inertia I1 about its centre of mass (kg.m2), Table 1.
        i1 = Var::real(nominal::I1).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Arm inertia I2 about its centre of mass (kg.m2), Table 1.
        i2 = Var::real(nominal::I2).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        /// Bucket inertia I3 about its centre of mass (kg.m2), Table 1.
        i3 = Var::real(nominal::I3).parameter().unit(&units::KG_M2).range(0.0, 1e6),
        // Not given: mid-link centres of mass, as the other plants.
        /// Centres of mass along each link as a fraction of its length (1).
        com_fraction = Var::real(nominal::COM_FRACTION).parameter().unit(&units::ONE).range(0.0, 1.0),
        // Not stated in the paper: -30 deg (docs/modeling.md#seed-001-bucket-payload-and-friction).
        /// Bucket angle relative to the arm, held fixed (rad).
        q_bucket = Var::real(nominal::Q_BUCKET).parameter().unit(&units::RAD).range(-3.2, 3.2),
        // Sec. 5: a 20 kg sandbag at the bucket teeth.
        /// Payload mass at the bucket tip (kg).
        m_payload = Var::real(nominal::M_PAYLOAD).parameter().unit(&units::KG).range(0.0, 1000.0),
        // Not in Table 1 (the paper's B): an estimate, seals and pins (a 5e3 N.s/m seal friction
        // of cylinder friction times J_ha^2 is about 340 N.m.s/rad). Light: 0.3 % and 0.4 % of
        // critical damping of the oil-column modes at the start pose (boom 42.6 rad/s on
        // 709 kg.m2, arm 72.6 rad/s on 170 kg.m2); under the PI the boom's mode runs in a
        // 7 Hz limit cycle (measured in the seed-001 closed loop), B1 = 4000 halves the PI's error
        // (docs/modeling.md#seed-001-bucket-payload-and-friction).
        /// Viscous friction of the boom joint B1 (N.m.s/rad).
        b1 = Var::real(nominal::B[0]).parameter().unit(&units::N_M_S_PER_RAD).range(0.0, 1e6),
        /// Viscous friction of the arm joint B2 (N.m.s/rad).
        b2 = Var::real(nominal::B[1]).parameter().unit(&units::N_M_S_PER_RAD).range(0.0, 1e6),

        // ----- parameters: cylinders (Table 1 areas; docs/modeling.md#seed-001-hinge-geometry) ---
        /// Boom cylinder cap-side area A11 (m2), Table 1 (63 mm bore).
        a11 = Var::real(nominal::A11).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Boom cylinder rod-side area A12 (m2), Table 1 (printed 2.4e-3; 63/30 mm gives 2.41e-3).
        a12 = Var::real(nominal::A12).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Arm cylinder cap-side area A21 (m2), Table 1 (55 mm bore).
        a21 = Var::real(nominal::A21).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Arm cylinder rod-side area A22 (m2), Table 1 (55/30 mm).
        a22 = Var::real(nominal::A22).parameter().unit(&units::M2).range(1e-5, 1.0),
        // The boom cylinder is 0.756..0.967 m pin to pin over q1 = 10..60 deg: fully retracted
        // at 0.70 m (q1 = -2.5 deg) with a 0.30 m stroke (q1 = 74 deg).
        /// Boom cylinder pin-to-pin length fully retracted (m).
        retracted1 = Var::real(nominal::RETRACTED[0]).parameter().unit(&units::M).range(0.01, 20.0),
        /// Boom cylinder stroke (m).
        stroke1 = Var::real(nominal::STROKES[0]).parameter().unit(&units::M).range(0.01, 10.0),
        // The arm cylinder is 0.725..1.132 m over q2 = -30..-120 deg: 0.68 m retracted
        // (q2 = -17 deg), 0.50 m stroke (beyond -130 deg).
        /// Arm cylinder pin-to-pin length fully retracted (m).
        retracted2 = Var::real(nominal::RETRACTED[1]).parameter().unit(&units::M).range(0.01, 20.0),
        /// Arm cylinder stroke (m).
        stroke2 = Var::real(nominal::STROKES[1]).parameter().unit(&units::M).range(0.01, 10.0),
        /// Boom cylinder cap pin x in the base frame (m). Estimate: OpenHydraulics x0.254.
        pin1_base_x = Var::real(nominal::PINS1[0][0]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Boom cylinder cap pin z in the base frame (m).
        pin1_base_z = Var::real(nominal::PINS1[0][1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Boom cylinder rod pin along the boom (m).
        pin1_rod_x = Var::real(nominal::PINS1[1][0]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Boom cylinder rod pin across the boom (m).
        pin1_rod_z = Var::real(nominal::PINS1[1][1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Arm cylinder cap pin along the boom (m). Estimate: L1 - 0.910 (OpenHydraulics x0.315).
        pin2_base_x = Var::real(nominal::PINS2[0][0]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Arm cylinder cap pin across the boom (m).
        pin2_base_z = Var::real(nominal::PINS2[0][1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Arm cylinder rod pin along the arm (m), behind the arm joint.
        pin2_rod_x = Var::real(nominal::PINS2[1][0]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Arm cylinder rod pin across the arm (m).
        pin2_rod_z = Var::real(nominal::PINS2[1][1]).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Dead volume at each end of either cylinder, hoses included (m3). Estimate: 3e-4.
        v_dead = Var::real(nominal::V_DEAD).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Effective bulk modulus beta_e (Pa), Table 1.
        beta_e = Var::real(nominal::BETA_E).parameter().unit(&units::PA).range(1e7, 1e10),
        // Stiff contact beyond each end of the stroke.
        /// End-stop stiffness (N/m); 0 = no end stops.
        k_stop = Var::real(1e8).parameter().unit(&units::N_PER_M).range(0.0, 1e11),
        /// End-stop damping (N.s/m).
        d_stop = Var::real(2e5).parameter().unit(&units::N_S_PER_M).range(0.0, 1e9),

        // ----- parameters: valves and supply (eq. (5)) --------------------------------------
        /// Boom valve flow gain k_v1 (m3/(s.V.Pa0.5)), Table 1.
        kv1 = Var::real(nominal::KV).parameter().unit(&units::ORIFICE_GAIN_PER_V).range(0.0, 1e-5),
        /// Arm valve flow gain k_v2 (m3/(s.V.Pa0.5)), Table 1.
        kv2 = Var::real(nominal::KV).parameter().unit(&units::ORIFICE_GAIN_PER_V).range(0.0, 1e-5),
        // Not given: 10-12 MPa estimated; the middle
        // (docs/modeling.md#seed-001-cylinders-supply-and-relief).
        /// Supply pressure P_s (Pa).
        p_supply = Var::real(nominal::P_SUPPLY).parameter().unit(&units::PA).range(1e5, 1e8),
        /// Return pressure P_r (Pa, gauge), Table 1.
        p_tank = Var::real(nominal::P_TANK).parameter().unit(&units::PA).range(0.0, 1e7),
        // Not given: the port relief of a public mini-excavator script (270 bar;
        // docs/modeling.md#seed-001-cylinders-supply-and-relief).
        /// Chamber relief pressure (Pa): pressures stay at or below it.
        p_relief = Var::real(27e6).parameter().unit(&units::PA).range(1e5, 1e8),
        // Numerical: laminar below 1 bar, as the other plants.
        /// Orifice regularisation pressure (Pa).
        dp_reg = Var::real(nominal::DP_REG).parameter().unit(&units::PA).range(1e2, 1e6),

        // ----- parameters: disturbance and sensor noise (Sec. 5) ----------------------------
        /// Peak of the internal irregular disturbance torque on the boom (N.m); 0 = off.
        dist_amp1 = Var::real(0.0).parameter().unit(&units::N_M).range(0.0, 1e6),
        /// Peak of the internal irregular disturbance torque on the arm (N.m); 0 = off.
        dist_amp2 = Var::real(0.0).parameter().unit(&units::N_M).range(0.0, 1e6),
        /// Seed of the irregular disturbance's frequencies and phases.
        dist_seed = Var::integer(1).parameter().range(0.0, 2147483647.0),
        /// Time constant (s) of the disturbance's build-up 1 - exp(-t / dist_ramp) from t = 0
        /// (the payload taken up); 0 = none, the sines at full size from the start.
        dist_ramp = Var::real(0.0).parameter().unit(&units::S).range(0.0, 1e3),
        /// Sensor noise on (position and pressure sensors).
        noise_on = Var::boolean(false).parameter(),
        /// Seed of the sensor noise.
        noise_seed = Var::integer(1).parameter().range(0.0, 2147483647.0),
        /// Half-width of the uniform displacement-sensor noise (m). Sec. 5: about 0.5 mm.
        noise_x = Var::real(0.5e-3).parameter().unit(&units::M).range(0.0, 0.1),
        /// Half-width of the uniform pressure-sensor noise (Pa). Sec. 5: about 0.07 MPa.
        noise_p = Var::real(0.07e6).parameter().unit(&units::PA).range(0.0, 1e7),
        /// Sample period of the sensors (s): one noise draw per period, held. Sec. 5: 10 ms.
        noise_period = Var::real(0.01).parameter().unit(&units::S).range(1e-6, 10.0),

        // ----- parameters: the rig's effects (issue 19; off by default: the paper's model) ---
        // Seal friction of each cylinder (hydraulics::friction), on top of the joints' B, and a
        // first-order lag of each proportional valve's spool; docs/conditions.md, seed 001.
        /// Coulomb seal friction F_C of the boom cylinder (N); 0 = none.
        f_coulomb1 = Var::real(0.0).parameter().unit(&units::N).range(0.0, 1e6),
        /// Coulomb seal friction F_C of the arm cylinder (N); 0 = none.
        f_coulomb2 = Var::real(0.0).parameter().unit(&units::N).range(0.0, 1e6),
        /// Breakaway-to-Coulomb ratio of both cylinders' Stribeck friction (1).
        k_breakaway = Var::real(1.2).parameter().unit(&units::ONE).range(1.0, 5.0),
        /// Stribeck velocity v_s of the breakaway peak (m/s).
        v_stribeck = Var::real(0.01).parameter().unit(&units::M_PER_S).range(1e-5, 1.0),
        /// Velocity of the friction's tanh regularisation at zero speed (m/s).
        v_friction_reg = Var::real(1e-3).parameter().unit(&units::M_PER_S).range(1e-6, 0.1),
        /// Time constant of both valves' spools (s): x_v' = (u - x_v) / tau; 0 = static (eq. (5)).
        tau_valve = Var::real(0.0).parameter().unit(&units::S).range(0.0, 1.0),

        // ----- parameters: start and numerics ----------------------------------------------
        // Default: the Sec. 5 reference at t = 0, 25 + 10 sin 8 = 34.894 deg and
        // -59.8 + 25 sin 10.5 = -81.793 deg.
        /// Initial boom angle (rad).
        q1_start = Var::real(34.894 * DEG).parameter().unit(&units::RAD).range(-1.6, 1.6),
        /// Initial arm angle (rad).
        q2_start = Var::real(-81.793 * DEG).parameter().unit(&units::RAD).range(-3.2, 3.2),
        // At rest and held: the chamber that does not carry the load starts here, the other at
        // the pressure that holds the arm (see `holding_pressures`).
        /// Initial pressure of the unloaded chamber of each cylinder (Pa).
        p_low_start = Var::real(1e6).parameter().unit(&units::PA).range(0.0, 1e8),
        // Stiffest mode of the defaults: the orifice's laminar slope on the dead volume,
        // beta/V_dead k_v u_max/sqrt(dp_reg) 2 = 7.0e3 1/s: 1e-4 s keeps |lambda dt| < 0.7.
        /// Largest internal RK4 sub-step of the fixed mode (s).
        max_substep = Var::real(1e-4).parameter().unit(&units::S).range(1e-7, 1e-2),
        /// Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps.
        adaptive = Var::boolean(false).parameter(),
        /// Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|).
        rel_tol = Var::real(crate::substeps::REL_TOL).parameter().unit(&units::ONE).range(1e-12, 1e-2),
    }
}

/// Largest valve command (V): the 4WREE-10's ±10 V.
pub use hydraulics::manipulator::U_MAX;

/// The plant's parameters beyond the shared physics.
#[derive(Debug, Clone, Copy)]
struct Plant {
    man: Manipulator,
    stops: EndStops,
    p_relief: f64,
    dist_amp: [f64; 2],
    dist_seed: u64,
    /// The disturbance's build-up time constant (s); 0: none.
    dist_ramp: f64,
    /// Each cylinder's seal friction (off when F_C = 0).
    friction: [Stribeck; 2],
    /// The spools' time constant (s); 0: the valve is static, x_v = u.
    tau_valve: f64,
}

/// Reads the manipulator of the plant's parameters (`hydraulics::manipulator`, whose defaults
/// are these parameters' start values; the controllers build their nominal model from them).
fn manipulator(v: &Values<V>) -> Manipulator {
    Nominal {
        lengths: [v.real(V::l1), v.real(V::l2), v.real(V::l3)],
        masses: [v.real(V::m1), v.real(V::m2), v.real(V::m3)],
        inertias: [v.real(V::i1), v.real(V::i2), v.real(V::i3)],
        com_fraction: v.real(V::com_fraction),
        q_bucket: v.real(V::q_bucket),
        m_payload: v.real(V::m_payload),
        b: [v.real(V::b1), v.real(V::b2)],
        areas: [
            [v.real(V::a11), v.real(V::a12)],
            [v.real(V::a21), v.real(V::a22)],
        ],
        retracted: [v.real(V::retracted1), v.real(V::retracted2)],
        strokes: [v.real(V::stroke1), v.real(V::stroke2)],
        pins: [
            [
                [v.real(V::pin1_base_x), v.real(V::pin1_base_z)],
                [v.real(V::pin1_rod_x), v.real(V::pin1_rod_z)],
            ],
            [
                [v.real(V::pin2_base_x), v.real(V::pin2_base_z)],
                [v.real(V::pin2_rod_x), v.real(V::pin2_rod_z)],
            ],
        ],
        v_dead: v.real(V::v_dead),
        beta_e: v.real(V::beta_e),
        kv: [v.real(V::kv1), v.real(V::kv2)],
        p_supply: v.real(V::p_supply),
        p_tank: v.real(V::p_tank),
        dp_reg: v.real(V::dp_reg),
    }
    .manipulator()
}

impl Plant {
    fn read(v: &Values<V>) -> Plant {
        Plant {
            man: manipulator(v),
            stops: EndStops {
                stiffness: v.real(V::k_stop),
                damping: v.real(V::d_stop),
            },
            p_relief: v.real(V::p_relief),
            dist_amp: [v.real(V::dist_amp1), v.real(V::dist_amp2)],
            dist_seed: v.integer(V::dist_seed) as u64,
            dist_ramp: v.real(V::dist_ramp),
            friction: [V::f_coulomb1, V::f_coulomb2].map(|f| Stribeck {
                f_coulomb: v.real(f),
                k_breakaway: v.real(V::k_breakaway),
                v_stribeck: v.real(V::v_stribeck),
                v_reg: v.real(V::v_friction_reg),
            }),
            tau_valve: v.real(V::tau_valve),
        }
    }

    /// The internal irregular disturbance (N m) at `t`: `amp Σ a_k sin(ω_k t + φ_k) / Σ a_k`,
    /// four sines with weights in [0.5, 1], frequencies in [0.1, 1.5] rad/s and phases drawn
    /// from the seed (Fig. 6 is missing from the text; its magnitude is the scenario's choice),
    /// built up by `1 − e^(−t/dist_ramp)` from t = 0 when `dist_ramp` > 0: a seed whose sines
    /// start near their peak would otherwise put a torque step on the arm at t = 0.
    fn disturbance(&self, t: f64) -> [f64; 2] {
        let build_up = if self.dist_ramp > 0.0 {
            -(-t.max(0.0) / self.dist_ramp).exp_m1()
        } else {
            1.0
        };
        let mut d = [0.0; 2];
        for (i, di) in d.iter_mut().enumerate() {
            if self.dist_amp[i] == 0.0 {
                continue;
            }
            let (mut sum, mut norm) = (0.0, 0.0);
            for k in 0..4u64 {
                let key = 16 * i as u64 + 4 * k;
                let a = 0.75 + 0.25 * uniform_noise(self.dist_seed, key, 1);
                let w = 0.8 + 0.7 * uniform_noise(self.dist_seed, key + 1, 1);
                let phi = core::f64::consts::PI * uniform_noise(self.dist_seed, key + 2, 1);
                sum += a * (w * t + phi).sin();
                norm += a;
            }
            *di = build_up * self.dist_amp[i] * sum / norm;
        }
        d
    }

    /// Eqs. (1)-(5): the state derivative for the commands `u` (V) and disturbance torques
    /// `d` (N m). With a spool lag the valves open to the spool states `x[8..10]` (V), which
    /// follow the commands, clamped to ±U_MAX, with the time constant `tau_valve`; without,
    /// to the commands themselves.
    fn derivatives(&self, x: &[f64; 10], u: [f64; 2], d: [f64; 2]) -> Result<[f64; 10], String> {
        let m = &self.man;
        let (q, qd) = ([x[0], x[1]], [x[2], x[3]]);
        let k = m.kinematics(q, qd)?;
        let mut tau = Vector2::zeros();
        let mut dp = [0.0; 4];
        for i in 0..2 {
            let c = &m.cyls[i];
            let (p1, p2) = (x[4 + 2 * i], x[5 + 2 * i]);
            let x_dot = k.j[i] * qd[i];
            // Eq. (3) plus the end stops, less the seal friction (0 when off).
            let f = c.force(p1, p2) + self.stops.force(k.x[i], x_dot, c.stroke)
                - self.friction[i].force(x_dot);
            tau[i] = k.j[i] * f + d[i] - m.b[i] * qd[i];
            // Eqs. (4)-(5): inflows Q1 and −Q2, through the spool's opening.
            let spool = if self.tau_valve > 0.0 { x[8 + i] } else { u[i] };
            let (q1, q2) = m.valve_flows(i, spool, p1, p2);
            let (r1, r2) = c.pressure_rates(m.beta, k.x[i], x_dot, q1, -q2);
            // Relief above, cavitation floor at the return pressure below.
            dp[2 * i] = limit_rate(p1, r1, m.p_tank, self.p_relief);
            dp[2 * i + 1] = limit_rate(p2, r2, m.p_tank, self.p_relief);
        }
        // Eq. (1): M q̈ = τ − C q̇ − G (B q̇ is in τ above).
        let qdd = k
            .two
            .m
            .cholesky()
            .ok_or("the inertia matrix is not positive definite")?
            .solve(&(tau - k.two.c_qd - k.two.g));
        let lag = |i: usize| {
            if self.tau_valve > 0.0 {
                (saturate(u[i], -U_MAX, U_MAX) - x[8 + i]) / self.tau_valve
            } else {
                0.0
            }
        };
        Ok([
            qd[0],
            qd[1],
            qdd[0],
            qdd[1],
            dp[0],
            dp[1],
            dp[2],
            dp[3],
            lag(0),
            lag(1),
        ])
    }

    /// An upper estimate of the stiffest rate |λ| (1/s): the orifices' laminar slopes on the
    /// dead volumes, and the oil spring and end stop of each cylinder on the joint inertia.
    fn stiffest_rate(&self, q: [f64; 2]) -> Result<f64, String> {
        let m = &self.man;
        let k = m.kinematics(q, [0.0; 2])?;
        let mut rate: f64 = 0.0;
        for i in 0..2 {
            let c = &m.cyls[i];
            let v_min = c.dead1.min(c.dead2);
            let pressure = m.beta / v_min * 2.0 * m.valves[i].max_conductance();
            let j2 = k.j[i] * k.j[i];
            // The smallest inertia a joint can see is below M_ii; use the inverse's diagonal.
            let inv = k.two.m.try_inverse().ok_or("singular inertia matrix")?;
            let spring =
                ((c.max_stiffness(m.beta) + self.stops.stiffness) * j2 * inv[(i, i)]).sqrt();
            let damping =
                (m.b[i] + (self.stops.damping + self.friction[i].max_slope()) * j2) * inv[(i, i)];
            rate = rate.max(pressure + spring + damping);
        }
        if self.tau_valve > 0.0 {
            rate = rate.max(1.0 / self.tau_valve);
        }
        Ok(rate)
    }
}

/// The index of the sensor sample that holds at time `t` (s) for a sample period `period` (s):
/// `floor(t / period + 1e-6)`. The 1e-6 of a period absorbs the rounding of a time that a master
/// sums step by step (a few 1e-12 s after an hour of 10 ms steps), so every master that reaches
/// the same communication point gets the same sample.
fn sample_index(t: f64, period: f64) -> u64 {
    // Negative times (a start before 0) wrap to distinct keys; the key only has to be a function
    // of the sample.
    (t / period + 1e-6).floor() as i64 as u64
}

/// The seed-001 manipulator plant. The state array is the whole model state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manip001 {
    /// `[q1, q2 (rad), q̇1, q̇2 (rad/s), P11, P12, P21, P22 (Pa), x_v1, x_v2 (V)]`; the spools
    /// are the commands when the valve is static (`tau_valve` = 0).
    x: [f64; 10],
    /// The adaptive sub-step proposed for the next communication step.
    memory: StepMemory,
}

impl Manip001 {
    /// The mechanical and hydraulic state `[q1, q2, q̇1, q̇2, P11, P12, P21, P22]`.
    pub fn state(&self) -> [f64; 8] {
        let x = self.x;
        [x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]]
    }

    /// The spool positions `[x_v1, x_v2]` (V).
    pub fn spools(&self) -> [f64; 2] {
        [self.x[8], self.x[9]]
    }

    fn write_outputs(&self, values: &mut Values<V>, p: &Plant, t: f64) -> Result<(), String> {
        let x = self.x;
        let k = p.man.kinematics([x[0], x[1]], [x[2], x[3]])?;
        let d = p.disturbance(t);
        // Sensor noise, keyed by the sensor sample's index (stateless, see the module docs);
        // channels 0-1 positions, 2-5 pressures.
        let noise = values.boolean(V::noise_on);
        let seed = values.integer(V::noise_seed) as u64;
        let sample = sample_index(t, values.real(V::noise_period));
        let n = |ch: u64, amp: f64| {
            if noise {
                amp * uniform_noise(seed, sample, ch)
            } else {
                0.0
            }
        };
        let (nx, np) = (values.real(V::noise_x), values.real(V::noise_p));
        let nx1 = n(0, nx);
        let nx2 = n(1, nx);
        values.set_real(V::q1, x[0] + nx1 / k.j[0]);
        values.set_real(V::q2, x[1] + nx2 / k.j[1]);
        values.set_real(V::x_ha1, k.x[0] + nx1);
        values.set_real(V::x_ha2, k.x[1] + nx2);
        values.set_real(V::q1_dot, x[2]);
        values.set_real(V::q2_dot, x[3]);
        values.set_real(V::p11, x[4] + n(2, np));
        values.set_real(V::p12, x[5] + n(3, np));
        values.set_real(V::p21, x[6] + n(4, np));
        values.set_real(V::p22, x[7] + n(5, np));
        values.set_real(V::q1_true, x[0]);
        values.set_real(V::q2_true, x[1]);
        values.set_real(V::f1, p.man.cyls[0].force(x[4], x[5]));
        values.set_real(V::f2, p.man.cyls[1].force(x[6], x[7]));
        values.set_real(V::j_ha1, k.j[0]);
        values.set_real(V::j_ha2, k.j[1]);
        values.set_real(V::tau_dist1, d[0] + values.real(V::tau_d1));
        values.set_real(V::tau_dist2, d[1] + values.real(V::tau_d2));
        values.set_real(V::tip_x, k.two.pose.tip.x);
        values.set_real(V::tip_z, k.two.pose.tip.y);
        Ok(())
    }
}

impl Model for Manip001 {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "manip001",
        name: "Seed 001 two-joint hydraulic manipulator",
        description: "Boom and arm of the excavator-derived manipulator of seed 001, eqs. \
                      (1)-(6) with Table 1: Lagrange mechanics with the bucket locked and a \
                      payload at the teeth, two differential cylinders on proportional valves \
                      (eq. (5)), irregular disturbance torques, seeded sensor noise",
        seed: "001",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 3,
        documentation: "M(q) q'' + C q' + B q' + G = J_ha (A1 P1 - A2 P2) + tau_d (1)-(3), with \
            M, C, G of the three-link planar arm (Table 1: L 1.806/1.151/0.535 m, m 86.6/64/43 \
            kg, I 28/10.2/1.95 kg.m2) and the bucket locked at q_bucket; the payload (20 kg) a \
            point mass at the teeth. Per cylinder P1' = beta (Q1 - A1 x') / V1, P2' = beta \
            (A2 x' - Q2) / V2 (4) and Q1 = kv u [s(u) sqrt(Ps - P1) + s(-u) sqrt(P1 - Pr)], Q2 = \
            kv u [s(u) sqrt(P2 - Pr) + s(-u) sqrt(Ps - P2)] (5), u in V (+/-10 V), kv = 3.3e-8. \
            Not in the paper (estimates, all parameters; docs/modeling.md, seed 001): supply 11 MPa, \
            hinge pins scaled from OpenHydraulics (J_ha 0.25-0.27 and -0.16..-0.30 m/rad), dead \
            volumes 3e-4 m3, bucket at -30 deg, viscous joint friction, strokes. Internal \
            irregular disturbance (four seeded sines, peak dist_amp, off by default) plus the \
            inputs tau_d1, tau_d2. Sensor noise (noise_on, off by default): uniform +/-0.5 mm on \
            each cylinder's displacement (reaching q as n/J_ha) and +/-0.07 MPa on each \
            pressure. Rig effects, off by default: Stribeck seal friction per cylinder \
            (f_coulomb1, f_coulomb2) and a first-order spool lag tau_valve. Chamber pressures \
            stay in [P_r, p_relief]; end stops at both stroke ends. \
            Starts at rest at q1_start, q2_start with holding pressures. RK4 in sub-steps of at \
            most max_substep. One step takes at most \
            10^6 sub-steps (at most 100 s with the default max_substep); a longer step is \
            discarded with a message naming the largest step accepted. With adaptive = true \
            the sub-steps are Bogacki-Shampine 3(2) under error control at rel_tol instead \
            (their step-size memory is part of the FMU state).",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Manip001 {
            x: [0.0; 10],
            memory: StepMemory::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Plant::read(values);
        let q = [values.real(V::q1_start), values.real(V::q2_start)];
        let pr = p.man.holding_pressures(q, values.real(V::p_low_start))?;
        let (lo, hi) = (p.man.p_tank, p.p_relief);
        if pr.iter().any(|x| !(x.is_finite() && *x >= lo && *x <= hi)) {
            return Err(format!(
                "manip001: holding the start pose needs pressures {pr:?} Pa, outside [p_tank, \
                 p_relief] = [{lo}, {hi}] Pa"
            ));
        }
        // The spools start where the commands are (closed for the usual u = 0).
        let spool = |v: V| saturate(values.real(v), -U_MAX, U_MAX);
        self.x = [
            q[0],
            q[1],
            0.0,
            0.0,
            pr[0],
            pr[1],
            pr[2],
            pr[3],
            spool(V::u1),
            spool(V::u2),
        ];
        self.memory = StepMemory::default();
        self.write_outputs(values, &p, ctx.start_time)
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        StepError::check_interval("manip001", t, h)?;
        let p = Plant::read(values);
        let u = [values.real(V::u1), values.real(V::u2)];
        let ext = [values.real(V::tau_d1), values.real(V::tau_d2)];
        // A stage off the linkage's reach is reported as NaN and the step discarded below.
        let rhs = |s: f64, x: &[f64; 10]| {
            let d = p.disturbance(s);
            p.derivatives(x, u, [d[0] + ext[0], d[1] + ext[1]])
                .unwrap_or([f64::NAN; 10])
        };
        let scale = [
            1.0, 1.0, 1.0, 1.0, p.p_relief, p.p_relief, p.p_relief, p.p_relief, U_MAX, U_MAX,
        ];
        let x0 = self.x;
        let (mut x1, memory, _) = Numerics::read(values, V::adaptive, V::rel_tol, V::max_substep)
            .rule(self.memory, || p.stiffest_rate([x0[0], x0[1]]), scale)
            .and_then(|how| advance(&rhs, &|_: &mut [f64; 10]| {}, t, &x0, h, &how, self.memory))
            .map_err(|e| StepError::Discard(format!("manip001: {e}")))?;
        // RK4 may step a limited pressure a little past its limit; the limit holds it.
        for xi in x1.iter_mut().skip(4).take(4) {
            *xi = clamp(*xi, p.man.p_tank, p.p_relief);
        }
        if p.tau_valve == 0.0 {
            // The static valve: the spool is the (clamped) command of this step.
            x1[8] = saturate(u[0], -U_MAX, U_MAX);
            x1[9] = saturate(u[1], -U_MAX, U_MAX);
        }
        self.x = x1;
        self.memory = memory;
        self.write_outputs(values, &p, t + h)
            .map_err(|e| StepError::Discard(format!("manip001: {e}")))
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let p = Plant::read(values);
        let q = [values.real(V::q1_start), values.real(V::q2_start)];
        let k = p.man.kinematics(q, [0.0; 2])?;
        for i in 0..2 {
            let stroke = p.man.cyls[i].stroke;
            if k.x[i] < 0.0 || k.x[i] > stroke {
                return Err(format!(
                    "the start pose puts cylinder {} at x = {} m, outside its stroke [0, {stroke}] m",
                    i + 1,
                    k.x[i]
                ));
            }
            if k.j[i].abs() < 1e-3 {
                return Err(format!(
                    "cylinder {} has no lever at the start pose (J_ha = {} m/rad)",
                    i + 1,
                    k.j[i]
                ));
            }
        }
        if values.real(V::p_supply) <= values.real(V::p_tank) {
            return Err("p_supply must be above p_tank".into());
        }
        Ok(())
    }
}

/// Reads the [`Manipulator`] of a value set of this plant (for tests and for controllers'
/// tests that want the plant's own geometry).
pub fn plant_manipulator(values: &Values<V>) -> Manipulator {
    manipulator(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    type Run = fmu_core::testing::Run<Manip001>;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Manip001>().unwrap();
    }

    /// The declared start values are `hydraulics::manipulator`'s nominal model (one source:
    /// the declarations read its constants; this catches a parameter read into the wrong
    /// field).
    #[test]
    fn start_values_are_the_hydraulics_nominal() {
        assert_eq!(
            manipulator(&Values::<V>::start()),
            Nominal::default().manipulator()
        );
    }

    /// The estimated levers (docs/modeling.md#seed-001-hinge-geometry) over the Sec. 5 reference
    /// (boom 15..35 deg, arm -84.8..-34.8 deg):
    /// J_ha1 0.24..0.28 m/rad, J_ha2 -0.31..-0.15 m/rad, and both strokes at least 20 mm from
    /// their ends.
    #[test]
    fn geometry_covers_the_reference() {
        let m = manipulator(&Values::<V>::start());
        for q1 in [15.0, 25.0, 35.0] {
            for q2 in [-84.8, -60.0, -34.8] {
                let k = m.kinematics([q1 * DEG, q2 * DEG], [0.0; 2]).unwrap();
                assert!(k.j[0] > 0.24 && k.j[0] < 0.28, "{q1}: J1 = {}", k.j[0]);
                assert!(k.j[1] > -0.31 && k.j[1] < -0.15, "{q2}: J2 = {}", k.j[1]);
                for i in 0..2 {
                    let s = m.cyls[i].stroke;
                    assert!(
                        k.x[i] > 0.02 && k.x[i] < s - 0.02,
                        "{q1} {q2}: x = {:?}",
                        k.x
                    );
                }
            }
        }
    }

    /// Gravity torques by hand (centres of mass mid-link, payload at the teeth) and the
    /// holding pressures from them; with the valves closed the arm stays where it starts.
    #[test]
    fn holds_the_start_pose_with_valves_closed() {
        let mut r = Run::new(|_| {});
        let (q1, q2, q3) = (34.894 * DEG, -81.793 * DEG, -30.0 * DEG);
        let (t1, t2, t3) = (q1, q1 + q2, q1 + q2 + q3);
        let (l1, l2, l3) = (1.806, 1.151, 0.535);
        let g = GRAVITY;
        let g2 = g
            * (64.0 * l2 / 2.0 * t2.cos()
                + 43.0 * (l2 * t2.cos() + l3 / 2.0 * t3.cos())
                + 20.0 * (l2 * t2.cos() + l3 * t3.cos()));
        let g1 = g2 + g * (86.6 * l1 / 2.0 + (64.0 + 43.0 + 20.0) * l1) * t1.cos();
        let m = manipulator(&r.values);
        let k = m.kinematics([q1, q2], [0.0; 2]).unwrap();
        assert!(
            (k.two.g[0] - g1).abs() < 1e-9 * g1.abs(),
            "{} {g1}",
            k.two.g[0]
        );
        assert!(
            (k.two.g[1] - g2).abs() < 1e-9 * g2.abs(),
            "{} {g2}",
            k.two.g[1]
        );
        let f1 = g1 / k.j[0];
        let f2 = g2 / k.j[1];
        println!(
            "G = ({g1:.1}, {g2:.1}) N.m, J = ({:.4}, {:.4}) m/rad, x3 = ({f1:.0}, {f2:.0}) N",
            k.j[0], k.j[1]
        );
        assert!((r.get(V::f1) - f1).abs() < 1e-6 * f1.abs());
        assert!((r.get(V::f2) - f2).abs() < 1e-6 * f2.abs());
        // The boom is carried on its cap side, the arm (hanging forward of its joint) too.
        assert!(f1 > 0.0 && r.get(V::p12) == 1e6);
        for _ in 0..2000 {
            r.step(1e-3);
        }
        assert!(
            (r.get(V::q1_true) - q1).abs() < 1e-9,
            "{}",
            r.get(V::q1_true)
        );
        assert!(
            (r.get(V::q2_true) - q2).abs() < 1e-9,
            "{}",
            r.get(V::q2_true)
        );
        // Noise off: the measurement is the truth.
        assert_eq!(r.get(V::q1), r.get(V::q1_true));
    }

    /// Open loop, u1 = +2 V: the boom rises, and in quasi-steady motion the valve flow of
    /// eq. (5) fills the cap side, Q1 = A11 J_ha1 q̇1 within a few per cent (compressibility);
    /// the flow is kv u sqrt(Ps - P1) at the measured pressure.
    #[test]
    fn open_loop_flow_balance() {
        let mut r = Run::new(|v| v.set_real(V::u1, 2.0));
        for _ in 0..1000 {
            r.step(1e-3);
        }
        let w = r.get(V::q1_dot);
        let j = r.get(V::j_ha1);
        let p1 = r.get(V::p11);
        let q1 = 3.3e-8 * 2.0 * (11e6 - p1).sqrt();
        println!(
            "q1_dot = {w} rad/s, Q1 = {q1} m3/s, A J w = {}",
            3.12e-3 * j * w
        );
        assert!(w > 0.01, "{w}");
        assert!((q1 - 3.12e-3 * j * w).abs() < 0.05 * q1);
        let mut r = Run::new(|v| v.set_real(V::u2, 2.0));
        for _ in 0..1000 {
            r.step(1e-3);
        }
        // Extending the arm cylinder folds the arm: q2 falls.
        assert!(r.get(V::q2_dot) < -0.01, "{}", r.get(V::q2_dot));
    }

    /// Sensor noise: within its half-widths (0.5 mm, 0.07 MPa), not zero, not the same on
    /// every channel, reproducible from the seed and different for another seed.
    #[test]
    fn sensor_noise_is_bounded_and_seeded() {
        let run = |seed: i32| {
            let mut r = Run::new(|v| {
                v.set_boolean(V::noise_on, true);
                v.set_integer(V::noise_seed, seed);
            });
            let mut out = Vec::new();
            let (mut max_x, mut max_p) = (0.0f64, 0.0f64);
            for _ in 0..500 {
                r.step(1e-2);
                let ex = (r.get(V::q1) - r.get(V::q1_true)) * r.get(V::j_ha1);
                let ep = r.get(V::p11) - r.model.state()[4];
                max_x = max_x.max(ex.abs());
                max_p = max_p.max(ep.abs());
                out.push((ex, ep));
            }
            (out, max_x, max_p)
        };
        let (a, max_x, max_p) = run(3);
        println!("max position noise {max_x} m, pressure noise {max_p} Pa");
        assert!(max_x <= 0.5e-3 * (1.0 + 1e-9) && max_x > 0.45e-3);
        assert!(max_p <= 0.07e6 && max_p > 0.06e6);
        assert!(a.iter().any(|(x, p)| (x / 0.5e-3 - p / 0.07e6).abs() > 0.1));
        let (b, _, _) = run(3);
        assert_eq!(a, b);
        let (c, _, _) = run(4);
        assert_ne!(a, c);
    }

    /// One noise draw per sensor sample, held between samples, and the same draw at a time
    /// that a master reached by summing its steps as at the one it reached by counting them.
    #[test]
    fn sensor_noise_is_sampled_by_index_not_by_the_bits_of_time() {
        let period = 0.01;
        let mut summed = 0.0f64;
        let mut differing_bits = 0;
        for k in 0..6281u32 {
            let counted = f64::from(k) * period;
            differing_bits += usize::from(summed.to_bits() != counted.to_bits());
            assert_eq!(
                sample_index(summed, period),
                u64::from(k),
                "{summed} vs {counted}"
            );
            assert_eq!(sample_index(counted, period), u64::from(k));
            // Held between samples.
            assert_eq!(sample_index(counted + 0.4 * period, period), u64::from(k));
            assert_eq!(sample_index(counted + 0.999 * period, period), u64::from(k));
            summed += period;
        }
        // The case this guards against: summed and counted times do differ in their bits.
        assert!(differing_bits > 1000, "{differing_bits}");
        let run = |h: f64, steps: usize| {
            let mut r = Run::new(|v| v.set_boolean(V::noise_on, true));
            let mut out = Vec::new();
            for _ in 0..steps {
                r.step(h);
                out.push(r.get(V::p11) - r.model.state()[4]);
            }
            out
        };
        // At 1 ms the reading changes every tenth step (0.01, 0.02, ..., 0.1 s); at 10 ms,
        // every step. (A held reading minus the true pressure is the same draw up to the
        // pressure's last bits.)
        let changed = |w: &[f64]| (w[0] - w[1]).abs() > 1e-3;
        let fine = run(1e-3, 100);
        assert_eq!(
            fine.windows(2).filter(|w| changed(w)).count(),
            10,
            "{fine:?}"
        );
        let coarse = run(1e-2, 10);
        assert!(coarse.windows(2).all(changed), "{coarse:?}");
    }

    /// The internal disturbance stays within its peak, reaches a good part of it, and moves
    /// the arm; the input torque adds to it.
    #[test]
    fn irregular_disturbance() {
        let p = Plant::read(&{
            let mut v = Values::<V>::start();
            v.set_real(V::dist_amp1, 300.0);
            v.set_real(V::dist_amp2, 100.0);
            v
        });
        let mut peak = [0.0f64; 2];
        for k in 0..6000 {
            let d = p.disturbance(k as f64 * 0.01);
            peak[0] = peak[0].max(d[0].abs());
            peak[1] = peak[1].max(d[1].abs());
        }
        println!("disturbance peaks over 60 s: {peak:?} N.m");
        assert!(peak[0] <= 300.0 && peak[0] > 150.0);
        assert!(peak[1] <= 100.0 && peak[1] > 50.0);
        let mut r = Run::new(|v| {
            v.set_real(V::dist_amp1, 300.0);
            v.set_real(V::tau_d2, 50.0);
        });
        for _ in 0..500 {
            r.step(1e-3);
        }
        let d = p.disturbance(0.5);
        assert!((r.get(V::tau_dist1) - d[0]).abs() < 1e-9);
        assert_eq!(r.get(V::tau_dist2), 50.0);
        assert!(r.get(V::q1_true) != 34.894 * DEG);
        // The build-up: zero at t = 0, 1 - 1/e of the sines at t = dist_ramp, the sines later.
        let ramped = Plant {
            dist_ramp: 2.0,
            ..p
        };
        assert_eq!(ramped.disturbance(0.0), [0.0, 0.0]);
        let (a, b) = (ramped.disturbance(2.0), p.disturbance(2.0));
        assert!((a[0] - (1.0 - (-1.0f64).exp()) * b[0]).abs() < 1e-12 * b[0].abs().max(1.0));
        let (a, b) = (ramped.disturbance(60.0), p.disturbance(60.0));
        assert!((a[1] - b[1]).abs() < 1e-10 * b[1].abs().max(1.0));
    }

    /// Communication steps of 1 and 10 ms, full commands into the end stops and back: finite,
    /// pressures within [P_r, p_relief], joints within their strokes' range.
    #[test]
    fn stable_into_the_end_stops() {
        for &h in &[1e-3, 1e-2] {
            let mut r = Run::new(|_| {});
            let n = (8.0_f64 / h).round() as usize;
            let (mut max_p, mut min_p) = (0.0f64, f64::INFINITY);
            for k in 0..n {
                let t = k as f64 * h;
                let u = if t < 4.0 { 10.0 } else { -10.0 };
                r.values.set_real(V::u1, u);
                r.values.set_real(V::u2, -u);
                r.step(h);
                for (i, x) in r.model.state().iter().enumerate().skip(4) {
                    assert!(x.is_finite(), "h = {h}, t = {t}: state {i} = {x}");
                    max_p = max_p.max(*x);
                    min_p = min_p.min(*x);
                }
                let q1 = r.get(V::q1_true);
                assert!(
                    q1 > -10.0 * DEG && q1 < 80.0 * DEG,
                    "h = {h}, t = {t}: q1 = {q1}"
                );
            }
            println!(
                "h = {h}: pressures {min_p}..{max_p} Pa, q = {:?}",
                r.model.state()
            );
            assert!(max_p <= 27e6 && min_p >= 0.0);
        }
    }

    /// A copy of the state taken mid-run continues bit for bit, noise and disturbance included.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let set = |v: &mut Values<V>| {
            v.set_real(V::u1, 1.0);
            v.set_real(V::u2, -1.0);
            v.set_real(V::dist_amp1, 200.0);
            v.set_boolean(V::noise_on, true);
            v.set_real(V::tau_valve, 0.02);
            v.set_real(V::f_coulomb1, 500.0);
        };
        let mut r = Run::new(set);
        for _ in 0..100 {
            r.step(1e-3);
        }
        let saved = r.model.clone();
        let (values, t) = (r.values.clone(), r.t);
        for _ in 0..100 {
            r.step(1e-3);
        }
        let mut s = Run::new(set);
        s.model = saved;
        s.values = values;
        s.t = t;
        for _ in 0..100 {
            s.step(1e-3);
        }
        assert_eq!(s.model.state(), r.model.state());
        assert_eq!(s.model.spools(), r.model.spools());
        assert_eq!(s.get(V::q1), r.get(V::q1));
    }

    /// The spool lag: after a command step the spools follow `u (1 - exp(-t/tau))` (RK4 on a
    /// linear lag, to 1e-6), clamped at ±U_MAX, and the boom starts later than on the static
    /// valve; with tau = 0 the spool is the clamped command at once.
    #[test]
    fn valve_spool_lag() {
        let run = |tau: f64, u: f64, n: usize| {
            let mut r = Run::new(|v| v.set_real(V::tau_valve, tau));
            r.values.set_real(V::u1, u);
            r.values.set_real(V::u2, -u);
            for _ in 0..n {
                r.step(1e-3);
            }
            r
        };
        let r = run(0.02, 2.0, 20);
        let want = 2.0 * (1.0 - (-1.0f64).exp());
        let [s1, s2] = r.model.spools();
        assert!(
            (s1 - want).abs() < 1e-6 && (s2 + want).abs() < 1e-6,
            "{s1} {s2}"
        );
        let r = run(0.02, 25.0, 200);
        assert!((r.model.spools()[0] - U_MAX).abs() < 1e-3);
        assert_eq!(run(0.0, 25.0, 1).model.spools(), [U_MAX, -U_MAX]);
        // 10 ms after the step the lagged boom has moved less.
        let moved = |tau: f64| (run(tau, 2.0, 10).get(V::q1_true) - 34.894 * DEG).abs();
        assert!(
            moved(0.02) < 0.5 * moved(0.0),
            "{} {}",
            moved(0.02),
            moved(0.0)
        );
    }

    /// Seal friction reaches each cylinder and slows it: the same command moves the boom less
    /// with 2 kN of Coulomb friction on its cylinder, and only the boom's cylinder has it.
    #[test]
    fn seal_friction_slows_its_cylinder() {
        let p = Plant::read(&Values::<V>::start());
        assert_eq!(p.friction.map(|f| f.f_coulomb), [0.0, 0.0]);
        let run = |f1: f64| {
            let mut r = Run::new(|v| v.set_real(V::f_coulomb1, f1));
            r.values.set_real(V::u1, 1.0);
            for _ in 0..300 {
                r.step(1e-3);
            }
            r
        };
        let (free, stuck) = (run(0.0), run(2000.0));
        let dq = |r: &Run| (r.get(V::q1_true) - 34.894 * DEG).abs();
        assert!(dq(&stuck) < dq(&free), "{} {}", dq(&stuck), dq(&free));
        let p = Plant::read(&stuck.values);
        assert_eq!(
            (p.friction[0].f_coulomb, p.friction[1].f_coulomb),
            (2000.0, 0.0)
        );
    }

    /// Bad start poses and supply pressures are refused at initialisation, not panics.
    #[test]
    fn rejects_bad_parameters() {
        let mut v = Values::<V>::start();
        v.set_real(V::q1_start, 1.5);
        assert!(Manip001::validate(&v).is_err());
        let mut v = Values::<V>::start();
        v.set_real(V::p_supply, 1e5);
        v.set_real(V::p_tank, 2e5);
        assert!(Manip001::validate(&v).is_err());
        assert!(Manip001::validate(&Values::<V>::start()).is_ok());
        // Start pressures outside [p_tank, p_relief] are refused at initialisation.
        for (name, x) in [(V::p_tank, 2e6), (V::p_relief, 3e6)] {
            let mut v = Values::<V>::start();
            v.set_real(name, x);
            let mut events = Vec::new();
            let mut ctx = Ctx::new(None, 0.0, &mut events);
            let mut m = Manip001::instantiate(&v, &mut ctx).unwrap();
            let e = m.initialize(&mut v, &mut ctx).unwrap_err();
            assert!(e.contains("outside [p_tank, p_relief]"), "{e}");
        }
    }
}
