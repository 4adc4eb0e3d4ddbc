//! Seed 000: the boom, stick and bucket of a hydraulic excavator driven by three differential
//! cylinders on independent metering valves, "Research on High-Precision Control of Hydraulic
//! Excavator Based on Optimal Trajectory Planning", eqs. (1), (2), (54)-(57), Tables 1 and 2.
//!
//! State (19): `q` (3, rad), `q̇` (3, rad/s), `P1`, `P2` of each cylinder (6, Pa), the six valve
//! openings `s` (the lag states, 1) and the energy the pump has delivered (J).
//!
//! ```text
//! (1)  (1+δ)[M(q) q̈ + C(q,q̇) q̇ + B q̇ + G(q)] = J_haᵀ(q) F + d1    (δ: eq. (56))
//!      F_i = P_i1 A_i1 − P_i2 A_i2 + F_stop,i(x_i, ẋ_i) − b_cyl,i ẋ_i
//! (2)  Ṗ_i1 = βe (−A_i1 ẋ_i − D_i1 + Q_i1 − Q_leak,i) / V_i1 + Δ_i1
//!      Ṗ_i2 = βe ( A_i2 ẋ_i + D_i2 − Q_i2 + Q_leak,i) / V_i2 + Δ_i2
//!      V_i1 = V_dead1 + A_i1 x_i,   V_i2 = V_dead2 + A_i2 (stroke_i − x_i)
//! (56) D_i1 = δ_h (A_i1 ẋ_i − Q_i1),  D_i2 = δ_h (A_i2 ẋ_i − Q_i2),
//!      N_2 = −δ (M q̈ + C q̇ + B q̇ + G)
//! (57) d1 = [2e4, 4e3, 4e2] sin t N m,  d2 = A1 Δ1 − A2 Δ2 = [1e5, 2e4, 1e4] sin t N/s
//!      valves: Q = k s sqrt(P_s − P) for s > 0, k s sqrt(P − P_t) for s < 0;  τ_v ṡ = u − s
//! ```
//!
//! `x_i = x_iha` is the stroke of cylinder i from full retraction, `J_ha = ∂x_ha/∂q` from the
//! hinge geometry (`hydraulics::hinge`: the boom and stick cylinders pinned directly, the bucket
//! cylinder through its four-bar linkage), `Q_i1` the flow into the cap side, `Q_i2` the flow out
//! of the rod side (the paper's inlet and return flows; the outputs `flow1_*`, `flow2_*` are both
//! *into* their chamber, so `flow2 = −Q_i2`). `M`, `C`, `G` come from the Lagrange method
//! (`hydraulics::arm`, eq. (54)): `M = Σ m_i J_vᵀJ_v + I_i J_ωᵀJ_ω`, `C` from the Christoffel
//! symbols (so that `Ṁ − 2C` is skew-symmetric; eq. (54)'s printed `C` gives the same `C q̇` but
//! not that property), `G = ∂P/∂q`.
//!
//! **The paper's model and what this plant adds.** Eq. (1)-(2) with Table 1 are the physics;
//! the plant's inputs are the six valve openings, not the paper's commanded flows `Q1M`, `Q2M`
//! (that abstraction, and the orifice inversion behind it, belong to the controllers). Added,
//! each a parameter: the valves (orifice law, first-order lag, saturation), a supply at a set
//! pressure with a load-holding check per supply edge, a tank pressure, ideal relief valves and a
//! vapour floor on every chamber (pressures stay in `[p_vapour, p_relief]`), end stops, optional
//! internal leakage and cylinder friction.
//!
//! **Uncertainty, as in the paper's simulation.** `unmodelled_on` switches on eq. (56) with
//! `delta_mech`, `delta_hyd` (5 %): the true mechanics are `1+δ` times the nominal (inertia,
//! Coriolis, friction and gravity alike), so `M q̈ = J_haᵀF + d1 − N1 + N2` with
//! `N2 = −δ/(1+δ)·(J_haᵀF + d1)`, and the chambers see `D_i1`, `D_i2`. `disturbance_on` switches
//! on eq. (57): `d1` on the joints, `d2` as pressure-rate disturbances `Δ1 = σ d2/A1`,
//! `Δ2 = −(1−σ) d2/A2` (`σ = d2_split`; the paper gives only `d2 = A1Δ1 − A2Δ2`). Both are off
//! by default. The true terms are outputs (`n2_*`, `d1_*`, `dq1_*`, `dq2_*`, `d2_*` and their sum
//! in the force-rate equation, `dx3_unmod_*`), for comparing the controllers' network estimates.
//! Every physical parameter is settable, so the plant's "true" values may differ from the
//! nominal ones a controller uses.
//!
//! **Table 2 and the lengths.** The joint angles of Table 2 are the reference (the paper's
//! initial state 29°, −71.6°, −11° matches its first row); the link lengths stay Table 1's. With
//! them the bucket tip misses Table 2's (x, z) by 0.33-0.47 m
//! (`docs/modeling.md#seed-000-table-2-angles-and-the-link-lengths`: the angles fit lengths of
//! 4.24/2.81/1.145 m): `tip_x`, `tip_z` are the tip of *this* arm and are not meant to reproduce
//! Table 2's points.
//!
//! **Hinge geometry** (not in the paper; estimates scaled from open models to Table 1's lengths,
//! `docs/modeling.md#seed-000-hinge-geometry-and-strokes`): boom and stick cylinders from
//! `OpenHydraulics`'s excavator (`MechanicsBody_noFriction.mo`, boom ×0.596 = 4.24/7.11, stick
//! ×0.846 = 3.09/3.654), bucket four-bar from `KennyVilella/excavator_simulator_mujoco`
//! (`model/excavator/README.md`, ×1.548 = 3.09/1.996). Strokes: OpenHydraulics's cylinders scaled
//! the same way (boom 2.48 m closed, 1.25 m stroke; arm 2.26/1.64 m, `HydraulicsSubSyst.mo`), the
//! bucket's 0.5 m stroke of the MuJoCo model ×1.548. Joint ranges they give (tested): boom
//! −16.7…54.1°, stick −145.8…−22.4°, bucket −97.7…−5.1°; every Table 2 row lies inside, at least
//! 4.5° from a stop.
//!
//! Numbers derived from the defaults (tested below), at the initial pose 29°, −71.6°, −11°:
//! - `J_ha` = 0.604, −0.779, −0.288 m/rad; strokes x = 0.506, 0.484, 0.024 m;
//! - static holding: boom 186.3 kN (P1 = 22.78 MPa with P2 = 2 MPa), stick −34.8 kN and bucket
//!   −4.66 kN in tension (P2 = 10.83 and 4.55 MPa with P1 = 2 MPa);
//! - hydraulic stiffness βe(A1²/V1 + A2²/V2) = 3.17e7, 2.15e7, 1.52e8 N/m; masses seen at
//!   the pins `1/(J M⁻¹ Jᵀ)_ii` = 1.02e5, 7850, 1860 kg; oil-column modes with the valves
//!   closed 13.4, 45.2, 287.5 rad/s (2.1, 7.2, 45.8 Hz), lightly damped: B = 15 N·m·s/rad is
//!   all the paper's arm has;
//! - valve gain k = 2.5e-3/sqrt(3.5e6) = 1.336e-6 m³/(s·Pa^0.5); its laminar slope at zero drop
//!   into the smallest chamber, βe k/(sqrt(dp_reg) V_dead) = 1.41e4 1/s, is the stiffest mode.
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
use fmu_core::units::{self, DisplayUnit, Unit};
use fmu_core::{variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use hydraulics::arm::{Arm, Link, Vec2};
use hydraulics::cylinder::{Cylinder, EndStops};
use hydraulics::hinge::{Anchor, Direct, FourBar, Mount};
use hydraulics::valve::{self, MeteringValve};
use hydraulics::{lag_rate, saturate, StepMemory, Work};
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// Force rate, N/s (eq. (57)'s "Pa·m²/s").
pub const N_PER_S: Unit = Unit {
    name: "N/s",
    base: [1, 1, -3, 0, 0, 0, 0, 0],
    display: &[DisplayUnit {
        name: "kN/s",
        factor: 1e-3,
        offset: 0.0,
    }],
};
/// Energy, J.
pub const JOULE: Unit = Unit {
    name: "J",
    base: [1, 2, -2, 0, 0, 0, 0, 0],
    display: &[DisplayUnit {
        name: "kJ",
        factor: 1e-3,
        offset: 0.0,
    }],
};
/// Cylinder stroke per joint angle, m/rad (the entries of J_ha).
pub const M_PER_RAD: Unit = Unit {
    name: "m/rad",
    base: [0, 1, 0, 0, 0, 0, 0, -1],
    display: &[],
};

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Names of the joints, for messages.
pub const JOINTS: [&str; 3] = ["boom", "stick", "bucket"];

/// Length of the state array.
pub const NX: usize = 19;
const IQ: usize = 0;
const IQD: usize = 3;
const IP1: usize = 6;
const IP2: usize = 9;
/// Valve openings: `IS + 2i` the cap-side valve of cylinder i, `IS + 2i + 1` the rod-side one.
const IS: usize = 12;
const IE: usize = 18;

variables! {
    /// Variables of the seed-000 excavator plant.
    pub enum V {
        // ----- inputs: the six valve openings ---------------------------------------------
        /// Boom cap-side valve opening s (1): +1 fully open to supply, -1 fully open to tank.
        u1_boom = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),
        /// Boom rod-side valve opening s (1): +1 fully open to supply, -1 fully open to tank.
        u2_boom = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),
        /// Stick cap-side valve opening s (1): +1 fully open to supply, -1 fully open to tank.
        u1_stick = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),
        /// Stick rod-side valve opening s (1): +1 fully open to supply, -1 fully open to tank.
        u2_stick = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),
        /// Bucket cap-side valve opening s (1): +1 fully open to supply, -1 fully open to tank.
        u1_bucket = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),
        /// Bucket rod-side valve opening s (1): +1 fully open to supply, -1 fully open to tank.
        u2_bucket = Var::real(0.0).input().unit(&units::ONE).range(-1.0, 1.0),

        // ----- outputs per joint ---------------------------------------------------------
        /// Boom angle q1 from the horizontal (rad), counter-clockwise positive.
        q_boom = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Stick angle q2 relative to the boom (rad).
        q_stick = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Bucket angle q3 relative to the stick (rad).
        q_bucket = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Boom angular velocity dq1/dt (rad/s).
        q_dot_boom = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Stick angular velocity dq2/dt (rad/s).
        q_dot_stick = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Bucket angular velocity dq3/dt (rad/s).
        q_dot_bucket = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Boom cylinder cap-side (rodless) pressure P11 (Pa).
        p1_boom = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Boom cylinder rod-side pressure P12 (Pa).
        p2_boom = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Stick cylinder cap-side pressure P21 (Pa).
        p1_stick = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Stick cylinder rod-side pressure P22 (Pa).
        p2_stick = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Bucket cylinder cap-side pressure P31 (Pa).
        p1_bucket = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Bucket cylinder rod-side pressure P32 (Pa).
        p2_bucket = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Boom cylinder stroke x1ha from full retraction (m).
        x_boom = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Stick cylinder stroke x2ha from full retraction (m).
        x_stick = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Bucket cylinder stroke x3ha from full retraction (m).
        x_bucket = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Boom cylinder velocity dx1ha/dt (m/s).
        x_dot_boom = Var::REAL.output().unit(&units::M_PER_S).nominal(0.1),
        /// Stick cylinder velocity dx2ha/dt (m/s).
        x_dot_stick = Var::REAL.output().unit(&units::M_PER_S).nominal(0.1),
        /// Bucket cylinder velocity dx3ha/dt (m/s).
        x_dot_bucket = Var::REAL.output().unit(&units::M_PER_S).nominal(0.1),
        /// Boom entry of J_ha = dx_ha/dq, dx1ha/dq1 (m/rad).
        jac_boom = Var::REAL.output().unit(&M_PER_RAD).nominal(0.5),
        /// Stick entry of J_ha, dx2ha/dq2 (m/rad).
        jac_stick = Var::REAL.output().unit(&M_PER_RAD).nominal(0.5),
        /// Bucket entry of J_ha, dx3ha/dq3 (m/rad).
        jac_bucket = Var::REAL.output().unit(&M_PER_RAD).nominal(0.5),
        /// Boom cylinder hydraulic force x3 = P11 A11 - P12 A12 (N).
        f_boom = Var::REAL.output().unit(&units::N).nominal(1e5),
        /// Stick cylinder hydraulic force P21 A21 - P22 A22 (N).
        f_stick = Var::REAL.output().unit(&units::N).nominal(1e5),
        /// Bucket cylinder hydraulic force P31 A31 - P32 A32 (N).
        f_bucket = Var::REAL.output().unit(&units::N).nominal(1e4),
        /// Hydraulic torque on the boom joint, (J_ha^T (P1 A1 - P2 A2))_1 (N.m).
        tau_boom = Var::REAL.output().unit(&units::N_M).nominal(1e5),
        /// Hydraulic torque on the stick joint (N.m).
        tau_stick = Var::REAL.output().unit(&units::N_M).nominal(1e4),
        /// Hydraulic torque on the bucket joint (N.m).
        tau_bucket = Var::REAL.output().unit(&units::N_M).nominal(1e3),
        /// Valve flow into the boom cap side Q11 (m3/s).
        flow1_boom = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Valve flow into the boom rod side, -Q12 (m3/s).
        flow2_boom = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Valve flow into the stick cap side Q21 (m3/s).
        flow1_stick = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Valve flow into the stick rod side, -Q22 (m3/s).
        flow2_stick = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Valve flow into the bucket cap side Q31 (m3/s).
        flow1_bucket = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Valve flow into the bucket rod side, -Q32 (m3/s).
        flow2_bucket = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// True unmodelled joint torque N2 of eq. (3)/(56) on the boom (N.m).
        n2_boom = Var::REAL.output().unit(&units::N_M).nominal(1e4),
        /// True unmodelled joint torque N2 on the stick (N.m).
        n2_stick = Var::REAL.output().unit(&units::N_M).nominal(1e3),
        /// True unmodelled joint torque N2 on the bucket (N.m).
        n2_bucket = Var::REAL.output().unit(&units::N_M).nominal(1e2),
        /// Disturbance torque d11 of eq. (57) on the boom (N.m).
        d1_boom = Var::REAL.output().unit(&units::N_M).nominal(1e4),
        /// Disturbance torque d12 on the stick (N.m).
        d1_stick = Var::REAL.output().unit(&units::N_M).nominal(1e3),
        /// Disturbance torque d13 on the bucket (N.m).
        d1_bucket = Var::REAL.output().unit(&units::N_M).nominal(1e2),
        /// Unmodelled flow D11 of eqs. (2)/(56), boom cap side (m3/s).
        dq1_boom = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Unmodelled flow D12, boom rod side (m3/s).
        dq2_boom = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Unmodelled flow D21, stick cap side (m3/s).
        dq1_stick = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Unmodelled flow D22, stick rod side (m3/s).
        dq2_stick = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Unmodelled flow D31, bucket cap side (m3/s).
        dq1_bucket = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Unmodelled flow D32, bucket rod side (m3/s).
        dq2_bucket = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Force-rate disturbance d21 = A11 Delta11 - A12 Delta12 of eq. (57), boom (N/s).
        d2_boom = Var::REAL.output().unit(&N_PER_S).nominal(1e5),
        /// Force-rate disturbance d22, stick (N/s).
        d2_stick = Var::REAL.output().unit(&N_PER_S).nominal(1e4),
        /// Force-rate disturbance d23, bucket (N/s).
        d2_bucket = Var::REAL.output().unit(&N_PER_S).nominal(1e4),
        /// All unmodelled terms of dx3/dt for the boom cylinder,
        /// -beta_e (A1 D1/V1 + A2 D2/V2) + d2 (N/s).
        dx3_unmod_boom = Var::REAL.output().unit(&N_PER_S).nominal(1e5),
        /// All unmodelled terms of dx3/dt for the stick cylinder (N/s).
        dx3_unmod_stick = Var::REAL.output().unit(&N_PER_S).nominal(1e4),
        /// All unmodelled terms of dx3/dt for the bucket cylinder (N/s).
        dx3_unmod_bucket = Var::REAL.output().unit(&N_PER_S).nominal(1e4),
        // What the seed-000 controllers' networks estimate, in their units (Figs. 13-14): the
        // joint acceleration the nominal model does not know, M^-1 (N2 + d1), and the force
        // rate it does not know per cap area, dx3_unmod / A1.
        /// Unmodelled joint acceleration of the boom, (M^-1 (N2 + d1))_1 (rad/s2).
        qdd_unmod_boom = Var::REAL.output().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Unmodelled joint acceleration of the stick (rad/s2).
        qdd_unmod_stick = Var::REAL.output().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Unmodelled joint acceleration of the bucket (rad/s2).
        qdd_unmod_bucket = Var::REAL.output().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Unmodelled force rate of the boom cylinder per cap area, dx3_unmod / A1 (Pa/s).
        dp_unmod_boom = Var::REAL.output().unit(&units::PA_PER_S).nominal(1e6),
        /// Unmodelled force rate of the stick cylinder per cap area (Pa/s).
        dp_unmod_stick = Var::REAL.output().unit(&units::PA_PER_S).nominal(1e6),
        /// Unmodelled force rate of the bucket cylinder per cap area (Pa/s).
        dp_unmod_bucket = Var::REAL.output().unit(&units::PA_PER_S).nominal(1e6),

        // ----- outputs of the whole machine -------------------------------------------------
        /// Bucket-tip position x, forward from the boom foot (m).
        tip_x = Var::REAL.output().unit(&units::M).nominal(5.0),
        /// Bucket-tip position z, up from the boom foot (m).
        tip_z = Var::REAL.output().unit(&units::M).nominal(1.0),
        /// Flow delivered by the supply (pump) into the valves (m3/s).
        q_supply = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-3),
        /// Energy delivered by the pump since the start, integral of p_supply * q_supply (J).
        e_pump = Var::REAL.output().unit(&JOULE).nominal(1e5),

        // ----- locals ------------------------------------------------------------------------
        /// Mechanical energy of the arm T + V, V zero at the boom-foot height (J).
        e_mech = Var::REAL.local().unit(&JOULE),
        /// Boom cap-side valve opening after the valve lag (1).
        s1_boom = Var::REAL.local().unit(&units::ONE),
        /// Boom rod-side valve opening after the valve lag (1).
        s2_boom = Var::REAL.local().unit(&units::ONE),
        /// Stick cap-side valve opening after the valve lag (1).
        s1_stick = Var::REAL.local().unit(&units::ONE),
        /// Stick rod-side valve opening after the valve lag (1).
        s2_stick = Var::REAL.local().unit(&units::ONE),
        /// Bucket cap-side valve opening after the valve lag (1).
        s1_bucket = Var::REAL.local().unit(&units::ONE),
        /// Bucket rod-side valve opening after the valve lag (1).
        s2_bucket = Var::REAL.local().unit(&units::ONE),
        /// Sub-steps taken in the last communication step.
        n_substeps = Var::INTEGER.local(),

        // ----- parameters: links (Table 1) ---------------------------------------------------
        // Table 1: L1 = 4.240 m, L2 = 3.090 m, L3 = 1.340 m. Kept (the lengths of the dynamics;
        // the angles of Table 2 fit other lengths, see the module docs).
        /// Boom length L1, boom foot to stick joint (m).
        l_boom = Var::real(4.24).parameter().unit(&units::M).range(0.1, 50.0),
        /// Stick length L2, stick joint to bucket joint (m).
        l_stick = Var::real(3.09).parameter().unit(&units::M).range(0.1, 50.0),
        /// Bucket length L3, bucket joint to tip (m).
        l_bucket = Var::real(1.34).parameter().unit(&units::M).range(0.05, 20.0),
        // Table 1: m1 = 762 kg, m2 = 1621 kg, m3 = 344 kg. Kept (a stick heavier than its boom
        // is atypical, docs/modeling.md#seed-000-masses-and-centres-of-mass; it is the paper's
        // machine).
        /// Boom mass m1 (kg).
        m_boom = Var::real(762.0).parameter().unit(&units::KG).range(1.0, 1e6),
        /// Stick mass m2 (kg).
        m_stick = Var::real(1621.0).parameter().unit(&units::KG).range(1.0, 1e6),
        /// Bucket mass m3 (kg).
        m_bucket = Var::real(344.0).parameter().unit(&units::KG).range(0.1, 1e6),
        // Table 1: I1 = 1336, I2 = 2052, I3 = 83 kg.m2, read as the inertias about the centres
        // of mass (eq. (54) pairs I_i with the angular-velocity Jacobian, m_i with the
        // centre-of-mass velocity).
        /// Boom inertia I1 about its centre of mass (kg.m2).
        i_boom = Var::real(1336.0).parameter().unit(&units::KG_M2).range(0.0, 1e8),
        /// Stick inertia I2 about its centre of mass (kg.m2).
        i_stick = Var::real(2052.0).parameter().unit(&units::KG_M2).range(0.0, 1e8),
        /// Bucket inertia I3 about its centre of mass (kg.m2).
        i_bucket = Var::real(83.0).parameter().unit(&units::KG_M2).range(0.0, 1e8),
        // Not in the paper: mid-link (docs/modeling.md#seed-000-masses-and-centres-of-mass;
        // OpenHydraulics puts the boom's at 0.48 L with a 0.09 L offset, the arm's at 0.32 L with
        // 0.08 L).
        /// Boom centre of mass along the link, as a fraction of L1 (1).
        com_along_boom = Var::real(0.5).parameter().unit(&units::ONE).range(-1.0, 2.0),
        /// Stick centre of mass along the link, as a fraction of L2 (1).
        com_along_stick = Var::real(0.5).parameter().unit(&units::ONE).range(-1.0, 2.0),
        /// Bucket centre of mass along the link, as a fraction of L3 (1).
        com_along_bucket = Var::real(0.5).parameter().unit(&units::ONE).range(-1.0, 2.0),
        /// Boom centre of mass across the link (counter-clockwise normal), fraction of L1 (1).
        com_across_boom = Var::real(0.0).parameter().unit(&units::ONE).range(-1.0, 1.0),
        /// Stick centre of mass across the link, fraction of L2 (1).
        com_across_stick = Var::real(0.0).parameter().unit(&units::ONE).range(-1.0, 1.0),
        /// Bucket centre of mass across the link, fraction of L3 (1).
        com_across_bucket = Var::real(0.0).parameter().unit(&units::ONE).range(-1.0, 1.0),
        // Table 1: B_i = 15 N.m.s/rad for every joint. Kept.
        /// Boom joint viscous friction B1 (N.m.s/rad).
        b_boom = Var::real(15.0).parameter().unit(&units::N_M_S_PER_RAD).range(0.0, 1e8),
        /// Stick joint viscous friction B2 (N.m.s/rad).
        b_stick = Var::real(15.0).parameter().unit(&units::N_M_S_PER_RAD).range(0.0, 1e8),
        /// Bucket joint viscous friction B3 (N.m.s/rad).
        b_bucket = Var::real(15.0).parameter().unit(&units::N_M_S_PER_RAD).range(0.0, 1e8),
        /// Gravitational acceleration g, along -z (m/s2).
        gravity = Var::real(9.81).parameter().unit(&units::M_PER_S2).range(0.0, 30.0),

        // ----- parameters: cylinders ---------------------------------------------------------
        // Table 1: A1 = 8.6e-3 m2, A2 = 4.8e-3 m2 (a 105/70 mm cylinder), one set for all
        // three cylinders. Kept for each.
        /// Boom cylinder cap-side area A11 (m2).
        a1_boom = Var::real(8.6e-3).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Boom cylinder rod-side area A12 (m2).
        a2_boom = Var::real(4.8e-3).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Stick cylinder cap-side area A21 (m2).
        a1_stick = Var::real(8.6e-3).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Stick cylinder rod-side area A22 (m2).
        a2_stick = Var::real(4.8e-3).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Bucket cylinder cap-side area A31 (m2).
        a1_bucket = Var::real(8.6e-3).parameter().unit(&units::M2).range(1e-5, 1.0),
        /// Bucket cylinder rod-side area A32 (m2).
        a2_bucket = Var::real(4.8e-3).parameter().unit(&units::M2).range(1e-5, 1.0),
        // OpenHydraulics boomCyl closedLength 2.48 m, strokeLength 1.25 m, x0.596.
        /// Boom cylinder pin-to-pin length fully retracted (m).
        retracted_boom = Var::real(1.478).parameter().unit(&units::M).range(0.05, 20.0),
        /// Boom cylinder stroke (m).
        stroke_boom = Var::real(0.745).parameter().unit(&units::M).range(0.01, 10.0),
        // OpenHydraulics armCyl closedLength 2.26 m, strokeLength 1.64 m, x0.846.
        /// Stick cylinder pin-to-pin length fully retracted (m).
        retracted_stick = Var::real(1.912).parameter().unit(&units::M).range(0.05, 20.0),
        /// Stick cylinder stroke (m).
        stroke_stick = Var::real(1.387).parameter().unit(&units::M).range(0.01, 10.0),
        // Stroke: the MuJoCo model's 0.5 m x1.548. Retracted length CHOSEN, not scaled: the
        // MuJoCo range (1.573 m closed) reaches below the linkage's stationary point (the
        // cylinder in line with the rocker, q3 = +0.6 deg, l = 1.667 m), where J_ha falls to 0
        // and the bucket could not be driven back; 1.676 m puts the stop 5.7 deg before it, at
        // q3 = -5.1 deg, and the extended stop at q3 = -97.7 deg: Table 2 (-10.5 to -93.2 deg)
        // lies inside with 5.4 and 4.5 deg to spare.
        /// Bucket cylinder pin-to-pin length fully retracted (m).
        retracted_bucket = Var::real(1.676).parameter().unit(&units::M).range(0.05, 20.0),
        /// Bucket cylinder stroke (m).
        stroke_bucket = Var::real(0.774).parameter().unit(&units::M).range(0.01, 10.0),
        // Dead volumes (hoses, end clearance): 3e-4 m3, Hopsan's cylinder default
        // (HydraulicCylinderC.hpp;
        // docs/modeling.md#seed-000-bulk-modulus-volumes-friction-and-stops). Table 1's V01 =
        // 1.29e-3 m3, V02 = 3.12e-3 m3 are the volumes at the paper's (unstated) origin of x_ha;
        // with this geometry the boom's cap side alone holds A1 x = 4.35e-3 m3 at the initial pose,
        // so they cannot be its volumes at t = 0. The paper's form V1 = V01 + A1 x, V2 = V02 - A2 x
        // holds with V01 = dead1 and V02 = dead2 + A2 stroke.
        /// Boom cylinder cap-side dead volume (at full retraction) (m3).
        v_dead1_boom = Var::real(3e-4).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Boom cylinder rod-side dead volume (at full extension) (m3).
        v_dead2_boom = Var::real(3e-4).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Stick cylinder cap-side dead volume (m3).
        v_dead1_stick = Var::real(3e-4).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Stick cylinder rod-side dead volume (m3).
        v_dead2_stick = Var::real(3e-4).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Bucket cylinder cap-side dead volume (m3).
        v_dead1_bucket = Var::real(3e-4).parameter().unit(&units::M3).range(1e-6, 1.0),
        /// Bucket cylinder rod-side dead volume (m3).
        v_dead2_bucket = Var::real(3e-4).parameter().unit(&units::M3).range(1e-6, 1.0),
        // Not in the paper (its leakage is the unmodelled D_i). 0 = tight piston seal.
        /// Boom cylinder internal (cap to rod side) leakage coefficient (m3/(s.Pa)).
        c_leak_boom = Var::real(0.0).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-9),
        /// Stick cylinder internal leakage coefficient (m3/(s.Pa)).
        c_leak_stick = Var::real(0.0).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-9),
        /// Bucket cylinder internal leakage coefficient (m3/(s.Pa)).
        c_leak_bucket = Var::real(0.0).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-9),
        // Not in the paper (its only friction is the joints' B_i). 0 by default; a seal's
        // viscous friction is of order 1e3-1e4 N.s/m (Simscape cylinder,
        // docs/modeling.md#shared-hydraulics).
        /// Boom cylinder viscous friction (N.s/m).
        b_cyl_boom = Var::real(0.0).parameter().unit(&units::N_S_PER_M).range(0.0, 1e8),
        /// Stick cylinder viscous friction (N.s/m).
        b_cyl_stick = Var::real(0.0).parameter().unit(&units::N_S_PER_M).range(0.0, 1e8),
        /// Bucket cylinder viscous friction (N.s/m).
        b_cyl_bucket = Var::real(0.0).parameter().unit(&units::N_S_PER_M).range(0.0, 1e8),
        // 1e9 N/m: Simscape and OpenHydraulics stops (docs/modeling.md#shared-hydraulics). It
        // deflects 0.3 mm under the full force A1 (p_relief - p_tank) and rings at most at
        // sqrt(k/m_eff) = 733 rad/s (the bucket, whose pin sees m_eff = 1860 kg). 0 disables the
        // stops.
        /// End-stop contact stiffness of every cylinder (N/m); 0 = no end stops.
        k_stop = Var::real(1e9).parameter().unit(&units::N_PER_M).range(0.0, 1e11),
        // Damping ratio 0.37 on the bucket (1e6/(2*sqrt(1e9*1860))); the stop only pushes.
        /// End-stop contact damping (N.s/m).
        d_stop = Var::real(1e6).parameter().unit(&units::N_S_PER_M).range(0.0, 1e9),

        // ----- parameters: hinge geometry (see the module docs) --------------------------------
        // OpenHydraulics boom1Link (0.819, -0.725) from the boom pivot, x0.596.
        /// Boom cylinder cap pin, base frame x (m).
        boom_cyl_base_x = Var::real(0.488).parameter().unit(&units::M).range(-50.0, 50.0),
        /// Boom cylinder cap pin, base frame z (m).
        boom_cyl_base_z = Var::real(-0.432).parameter().unit(&units::M).range(-50.0, 50.0),
        // OpenHydraulics boom2Link (2.85, 1.18), x0.596.
        /// Boom cylinder rod pin, boom frame x (along the boom) (m).
        boom_cyl_rod_x = Var::real(1.700).parameter().unit(&units::M).range(-50.0, 50.0),
        /// Boom cylinder rod pin, boom frame z (normal to the boom) (m).
        boom_cyl_rod_z = Var::real(0.704).parameter().unit(&units::M).range(-50.0, 50.0),
        // OpenHydraulics boom3Link (4.22, 1.33): 2.89 m behind the arm pivot, scaled with the
        // stick's x0.846 about the stick joint (the stick cylinder's lever belongs to the stick
        // mechanism): (4.24 - 0.846*2.89, 0.846*1.33).
        /// Stick cylinder cap pin, boom frame x (m).
        stick_cyl_base_x = Var::real(1.796).parameter().unit(&units::M).range(-50.0, 50.0),
        /// Stick cylinder cap pin, boom frame z (m).
        stick_cyl_base_z = Var::real(1.125).parameter().unit(&units::M).range(-50.0, 50.0),
        // OpenHydraulics boom4Link (-0.920, 0.217) in the arm frame, x0.846.
        /// Stick cylinder rod pin, stick frame x (m).
        stick_cyl_rod_x = Var::real(-0.778).parameter().unit(&units::M).range(-50.0, 50.0),
        /// Stick cylinder rod pin, stick frame z (m).
        stick_cyl_rod_z = Var::real(0.184).parameter().unit(&units::M).range(-50.0, 50.0),
        // MuJoCo model, x1.548: arm point I (0.240, 0.378).
        /// Bucket cylinder cap pin, stick frame x (m).
        bucket_cyl_base_x = Var::real(0.3715).parameter().unit(&units::M).range(-50.0, 50.0),
        /// Bucket cylinder cap pin, stick frame z (m).
        bucket_cyl_base_z = Var::real(0.5851).parameter().unit(&units::M).range(-50.0, 50.0),
        // MuJoCo model, x1.548: arm point K (1.522, 0.065), the H-link pivot.
        /// Bucket linkage rocker pivot on the stick, stick frame x (m).
        rocker_pivot_x = Var::real(2.3561).parameter().unit(&units::M).range(-50.0, 50.0),
        /// Bucket linkage rocker pivot on the stick, stick frame z (m).
        rocker_pivot_z = Var::real(0.1006).parameter().unit(&units::M).range(-50.0, 50.0),
        // MuJoCo model, x1.548: H link J-K 0.454 m, side link L-J 0.449 m.
        /// Bucket linkage rocker length, pivot to the cylinder's rod pin (m).
        rocker_length = Var::real(0.7028).parameter().unit(&units::M).range(0.01, 10.0),
        /// Bucket linkage coupler length, rod pin to the bucket pin (m).
        coupler_length = Var::real(0.6951).parameter().unit(&units::M).range(0.01, 10.0),
        // MuJoCo model, x1.548: bucket point L at 0.379 m from the bucket joint, 0.5867 m. Its
        // angle from the bucket's tip line is not in the source (a mesh property); 145 deg
        // CHOSEN to centre Table 2's bucket range in the linkage's range (the joint range
        // comment at retracted_bucket): (0.5867 cos 145, 0.5867 sin 145).
        /// Bucket linkage pin on the bucket, bucket frame x (along the tip line) (m).
        bucket_pin_x = Var::real(-0.4806).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Bucket linkage pin on the bucket, bucket frame z (m).
        bucket_pin_z = Var::real(0.3365).parameter().unit(&units::M).range(-10.0, 10.0),
        // The MuJoCo model's assembly: the rod pin J above (left of) the line from K to L.
        /// Assembly branch of the bucket linkage: rod pin left of the rocker-pivot-to-bucket-pin
        /// line (true) or right.
        coupler_pin_left = Var::boolean(true).parameter(),

        // ----- parameters: valves and supply ----------------------------------------------
        // 150 L/min per edge (docs/modeling.md#seed-000-valves-supply-and-relief), rated at 35 bar
        // per control edge, the rating drop of proportional and servo valves (ISO 10770-1),
        // so k = 2.5e-3/sqrt(3.5e6). The trench's fastest cylinder needs about 80 L/min.
        /// Boom valves: flow of one edge fully open at dp_rated (m3/s).
        q_rated_boom = Var::real(2.5e-3).parameter().unit(&units::M3_PER_S).range(1e-6, 1.0),
        /// Stick valves: flow of one edge fully open at dp_rated (m3/s).
        q_rated_stick = Var::real(2.5e-3).parameter().unit(&units::M3_PER_S).range(1e-6, 1.0),
        /// Bucket valves: flow of one edge fully open at dp_rated (m3/s).
        q_rated_bucket = Var::real(2.5e-3).parameter().unit(&units::M3_PER_S).range(1e-6, 1.0),
        /// Pressure drop at which q_rated is rated (Pa).
        dp_rated = Var::real(3.5e6).parameter().unit(&units::PA).range(1e4, 1e8),
        // A first-order lag of 20-50 ms is usual; the faster end
        // (docs/modeling.md#seed-000-valves-supply-and-relief). 0 = static valve.
        /// Valve opening time constant tau_v (s); 0 = the opening follows the command.
        tau_valve = Var::real(0.02).parameter().unit(&units::S).range(0.0, 1.0),
        // Load-holding checks in the supply edges, standard in independent-metering blocks.
        /// Check valve in every supply edge (no flow back into the supply).
        supply_check = Var::boolean(true).parameter(),
        // 31.5 MPa: the top of the usual 28-31.5 MPa
        // (docs/modeling.md#seed-000-valves-supply-and-relief). Holding the boom at the initial
        // pose needs P1 = 22.8 MPa; with the paper's 5 % unmodelled part and d11 = 2e4 N.m it needs
        // 27.6 MPa, which 28 MPa would leave no margin to lift against.
        /// Supply pressure P_s, held by the pump's pressure compensator (Pa).
        p_supply = Var::real(31.5e6).parameter().unit(&units::PA).range(1e5, 1e8),
        // Tank at atmospheric pressure: all pressures are gauge.
        /// Tank pressure P_t (Pa, gauge).
        p_tank = Var::real(0.0).parameter().unit(&units::PA).range(-1e5, 1e7),
        // 35 MPa: the Simscape excavator's 350 bar relief
        // (docs/modeling.md#seed-000-valves-supply-and-relief); ideal, on every chamber (the port
        // reliefs a load can drive a closed chamber against).
        /// Relief pressure of every chamber: no chamber pressure exceeds it (Pa).
        p_relief = Var::real(35e6).parameter().unit(&units::PA).range(1e5, 1e8),
        // -1 bar gauge, i.e. about 0 Pa absolute: a liquid column holds no less; mineral oil's
        // vapour pressure is far below 1 kPa.
        /// Vapour floor: no chamber pressure falls below it (Pa, gauge).
        p_vapour = Var::real(-1e5).parameter().unit(&units::PA).range(-1.01325e5, 1e6),
        // 1e5 Pa as in servo002: against metering drops of 2-30 MPa the flow is the turbulent
        // root to 1e-4; its laminar slope is the stiffest mode (module docs).
        /// Orifice regularisation pressure: laminar below about this drop (Pa).
        dp_reg = Var::real(1e5).parameter().unit(&units::PA).range(1e3, 1e6),
        // 1e9 Pa (seeds 001 and 004 and Hopsan, docs/modeling.md#shared-hydraulics); the paper
        // gives none.
        /// Effective bulk modulus beta_e (Pa).
        beta_e = Var::real(1e9).parameter().unit(&units::PA).range(1e8, 2.5e9),

        // ----- parameters: the paper's uncertainty and disturbance, eqs. (56), (57) ----------
        /// Switch on the unmodelled dynamics of eq. (56) (delta_mech, delta_hyd).
        unmodelled_on = Var::boolean(false).parameter(),
        // Eq. (56): 5 % of the nominal values.
        /// Unmodelled fraction of the mechanics, N2 = -delta (M q'' + C q' + B q' + G) (1).
        delta_mech = Var::real(0.05).parameter().unit(&units::ONE).range(-0.5, 1.0),
        /// Unmodelled fraction of the chamber flows, D_i1 = delta (A_i1 x' - Q_i1) (1).
        delta_hyd = Var::real(0.05).parameter().unit(&units::ONE).range(-0.5, 1.0),
        /// Switch on the sinusoidal disturbances of eq. (57).
        disturbance_on = Var::boolean(false).parameter(),
        // Eq. (57): d11 = 2e4 sin t, d12 = 4e3 sin t, d13 = 4e2 sin t N.m.
        /// Amplitude of the boom disturbance torque d11 (N.m).
        d1_amp_boom = Var::real(2e4).parameter().unit(&units::N_M).range(-1e7, 1e7),
        /// Amplitude of the stick disturbance torque d12 (N.m).
        d1_amp_stick = Var::real(4e3).parameter().unit(&units::N_M).range(-1e7, 1e7),
        /// Amplitude of the bucket disturbance torque d13 (N.m).
        d1_amp_bucket = Var::real(4e2).parameter().unit(&units::N_M).range(-1e7, 1e7),
        // Eq. (57), the three printed "d2i": 1e5, 2e4, 1e4 sin t Pa.m2/s (= N/s).
        /// Amplitude of the boom force-rate disturbance d21 (N/s).
        d2_amp_boom = Var::real(1e5).parameter().unit(&N_PER_S).range(-1e8, 1e8),
        /// Amplitude of the stick force-rate disturbance d22 (N/s).
        d2_amp_stick = Var::real(2e4).parameter().unit(&N_PER_S).range(-1e8, 1e8),
        /// Amplitude of the bucket force-rate disturbance d23 (N/s).
        d2_amp_bucket = Var::real(1e4).parameter().unit(&N_PER_S).range(-1e8, 1e8),
        // Eq. (57): sin t, i.e. 1 rad/s.
        /// Angular frequency of the disturbances (rad/s).
        dist_omega = Var::real(1.0).parameter().unit(&units::RAD_PER_S).range(0.0, 1e4),
        // Not in the paper (it gives only d2 = A1 Delta1 - A2 Delta2): half on each chamber.
        /// Share sigma of d2 put on the cap side: Delta1 = sigma d2/A1, Delta2 = -(1-sigma) d2/A2.
        d2_split = Var::real(0.5).parameter().unit(&units::ONE).range(0.0, 1.0),

        // ----- parameters: initial state -----------------------------------------------------
        // The paper's initial state x10 = 29 deg, x20 = -71.6 deg, x30 = -11 deg (Sec. V-B).
        /// Initial boom angle (rad).
        q_start_boom = Var::real(29.0 * DEG).parameter().unit(&units::RAD).range(-3.2, 3.2),
        /// Initial stick angle (rad).
        q_start_stick = Var::real(-71.6 * DEG).parameter().unit(&units::RAD).range(-3.2, 3.2),
        /// Initial bucket angle (rad).
        q_start_bucket = Var::real(-11.0 * DEG).parameter().unit(&units::RAD).range(-3.2, 3.2),
        /// Start at rest with the pressures that hold the arm (true), or from p1/p2_start.
        start_in_equilibrium = Var::boolean(true).parameter(),
        // The paper's return-side set pressure P2d = 2 MPa (Sec. IV-B, Fig. 11).
        /// Pressure of the lower chamber of each cylinder in the equilibrium start (Pa).
        p_low_start = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial boom cap-side pressure, if not starting in equilibrium (Pa).
        p1_start_boom = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial boom rod-side pressure, if not starting in equilibrium (Pa).
        p2_start_boom = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial stick cap-side pressure, if not starting in equilibrium (Pa).
        p1_start_stick = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial stick rod-side pressure, if not starting in equilibrium (Pa).
        p2_start_stick = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial bucket cap-side pressure, if not starting in equilibrium (Pa).
        p1_start_bucket = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial bucket rod-side pressure, if not starting in equilibrium (Pa).
        p2_start_bucket = Var::real(2e6).parameter().unit(&units::PA).range(-1e5, 1e8),

        // ----- numerics ----------------------------------------------------------------------
        // An accuracy cap: the oil-column modes (13-288 rad/s) at omega dt <= 0.029 and the
        // valve lag at dt/tau = 0.005. The sub-step taken is at most 1/lambda_max, lambda_max
        // the estimate of the stiffest mode (`Params::stiffest_rate`): for the defaults about
        // 60 us (1.6e4-1.7e4 1/s, 90 % of it the orifice's laminar slope), so that one is what
        // rules: 16-18 sub-steps, 64-72 right-hand sides per 1 ms step. RK4 is stable to
        // |lambda dt| = 2.78, the estimate keeps every mode at or below 1.
        /// Largest internal RK4 sub-step of the fixed mode (s).
        max_substep = Var::real(1e-4).parameter().unit(&units::S).range(1e-8, 1e-2),
        /// Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps.
        adaptive = Var::boolean(false).parameter(),
        /// Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|).
        rel_tol = Var::real(crate::substeps::REL_TOL).parameter().unit(&units::ONE).range(1e-12, 1e-2),
    }
}

/// Parameter sets whose stiffest mode is beyond this rate (1/s) are refused at initialisation
/// (more than 1e5 sub-steps per 1 ms step).
pub const MAX_STIFFEST_RATE: f64 = 1e8;

const Q_START: [V; 3] = [V::q_start_boom, V::q_start_stick, V::q_start_bucket];
/// The six valve commands, cap and rod side per joint (boom, stick, bucket).
pub const U_IN: [V; 6] = [
    V::u1_boom,
    V::u2_boom,
    V::u1_stick,
    V::u2_stick,
    V::u1_bucket,
    V::u2_bucket,
];

/// The parameters, read once per call.
#[derive(Debug, Clone, Copy)]
pub struct Params {
    pub arm: Arm<3>,
    pub b_joint: SVector<f64, 3>,
    pub cyl: [Cylinder; 3],
    pub mount: [Mount; 3],
    pub b_cyl: [f64; 3],
    pub c_leak: [f64; 3],
    pub valve: [MeteringValve; 3],
    pub stops: EndStops,
    pub beta: f64,
    pub p_supply: f64,
    pub p_tank: f64,
    pub p_relief: f64,
    pub p_vapour: f64,
    pub tau_valve: f64,
    /// δ of eq. (56) for the mechanics and the chambers (0 when switched off).
    pub delta_mech: f64,
    pub delta_hyd: f64,
    /// Disturbance amplitudes of eq. (57) (0 when switched off).
    pub d1_amp: [f64; 3],
    pub d2_amp: [f64; 3],
    pub omega: f64,
    pub d2_split: f64,
    /// False only in tests: the arm alone, no cylinder force at all.
    pub coupled: bool,
}

/// Everything one evaluation of the model at `(t, x)` computes.
#[derive(Debug, Clone, Copy)]
pub struct Eval {
    /// The state derivative.
    pub dx: [f64; NX],
    pub x_ha: [f64; 3],
    pub x_dot: [f64; 3],
    /// `J_ha` (row i: `∂x_ih/∂q`).
    pub jac: SMatrix<f64, 3, 3>,
    /// `P1 A1 − P2 A2` per cylinder (N).
    pub force: [f64; 3],
    /// `J_haᵀ (P1 A1 − P2 A2)` (N m).
    pub tau: SVector<f64, 3>,
    pub flow1: [f64; 3],
    pub flow2: [f64; 3],
    pub q_supply: f64,
    pub n2: SVector<f64, 3>,
    pub d1: [f64; 3],
    pub dq1: [f64; 3],
    pub dq2: [f64; 3],
    pub d2: [f64; 3],
    pub dx3_unmod: [f64; 3],
    /// `M⁻¹ (N2 + d1)` (rad/s²).
    pub qdd_unmod: [f64; 3],
}

impl Params {
    pub fn read(v: &Values<V>) -> Params {
        let link = |l: V, m: V, i: V, along: V, across: V| {
            let length = v.real(l);
            Link {
                length,
                mass: v.real(m),
                inertia: v.real(i),
                com: [v.real(along) * length, v.real(across) * length],
            }
        };
        let arm = Arm {
            links: [
                link(
                    V::l_boom,
                    V::m_boom,
                    V::i_boom,
                    V::com_along_boom,
                    V::com_across_boom,
                ),
                link(
                    V::l_stick,
                    V::m_stick,
                    V::i_stick,
                    V::com_along_stick,
                    V::com_across_stick,
                ),
                link(
                    V::l_bucket,
                    V::m_bucket,
                    V::i_bucket,
                    V::com_along_bucket,
                    V::com_across_bucket,
                ),
            ],
            gravity: v.real(V::gravity),
        };
        let cyl = |a1: V, a2: V, r: V, s: V, d1: V, d2: V| Cylinder {
            a1: v.real(a1),
            a2: v.real(a2),
            retracted_length: v.real(r),
            stroke: v.real(s),
            dead1: v.real(d1),
            dead2: v.real(d2),
        };
        let pt = |x: V, z: V| [v.real(x), v.real(z)];
        let boom = Mount::Direct(Direct {
            base: Anchor {
                body: 0,
                point: pt(V::boom_cyl_base_x, V::boom_cyl_base_z),
            },
            rod: Anchor {
                body: 1,
                point: pt(V::boom_cyl_rod_x, V::boom_cyl_rod_z),
            },
        });
        let stick = Mount::Direct(Direct {
            base: Anchor {
                body: 1,
                point: pt(V::stick_cyl_base_x, V::stick_cyl_base_z),
            },
            rod: Anchor {
                body: 2,
                point: pt(V::stick_cyl_rod_x, V::stick_cyl_rod_z),
            },
        });
        let bucket = Mount::FourBar(FourBar {
            joint: 3,
            cylinder_base: pt(V::bucket_cyl_base_x, V::bucket_cyl_base_z),
            rocker_pivot: pt(V::rocker_pivot_x, V::rocker_pivot_z),
            rocker_length: v.real(V::rocker_length),
            coupler_length: v.real(V::coupler_length),
            output_pin: pt(V::bucket_pin_x, V::bucket_pin_z),
            pin_left: v.boolean(V::coupler_pin_left),
        });
        let dp_rated = v.real(V::dp_rated);
        let valve = |q: V| MeteringValve {
            k: MeteringValve::gain(v.real(q), dp_rated),
            dp_transition: v.real(V::dp_reg),
            supply_check: v.boolean(V::supply_check),
        };
        let unmod = v.boolean(V::unmodelled_on);
        let dist = v.boolean(V::disturbance_on);
        let amp = |x: V| if dist { v.real(x) } else { 0.0 };
        Params {
            arm,
            b_joint: SVector::<f64, 3>::new(
                v.real(V::b_boom),
                v.real(V::b_stick),
                v.real(V::b_bucket),
            ),
            cyl: [
                cyl(
                    V::a1_boom,
                    V::a2_boom,
                    V::retracted_boom,
                    V::stroke_boom,
                    V::v_dead1_boom,
                    V::v_dead2_boom,
                ),
                cyl(
                    V::a1_stick,
                    V::a2_stick,
                    V::retracted_stick,
                    V::stroke_stick,
                    V::v_dead1_stick,
                    V::v_dead2_stick,
                ),
                cyl(
                    V::a1_bucket,
                    V::a2_bucket,
                    V::retracted_bucket,
                    V::stroke_bucket,
                    V::v_dead1_bucket,
                    V::v_dead2_bucket,
                ),
            ],
            mount: [boom, stick, bucket],
            b_cyl: [
                v.real(V::b_cyl_boom),
                v.real(V::b_cyl_stick),
                v.real(V::b_cyl_bucket),
            ],
            c_leak: [
                v.real(V::c_leak_boom),
                v.real(V::c_leak_stick),
                v.real(V::c_leak_bucket),
            ],
            valve: [
                valve(V::q_rated_boom),
                valve(V::q_rated_stick),
                valve(V::q_rated_bucket),
            ],
            stops: EndStops {
                stiffness: v.real(V::k_stop),
                damping: v.real(V::d_stop),
            },
            beta: v.real(V::beta_e),
            p_supply: v.real(V::p_supply),
            p_tank: v.real(V::p_tank),
            p_relief: v.real(V::p_relief),
            p_vapour: v.real(V::p_vapour),
            tau_valve: v.real(V::tau_valve),
            delta_mech: if unmod { v.real(V::delta_mech) } else { 0.0 },
            delta_hyd: if unmod { v.real(V::delta_hyd) } else { 0.0 },
            d1_amp: [
                amp(V::d1_amp_boom),
                amp(V::d1_amp_stick),
                amp(V::d1_amp_bucket),
            ],
            d2_amp: [
                amp(V::d2_amp_boom),
                amp(V::d2_amp_stick),
                amp(V::d2_amp_bucket),
            ],
            omega: v.real(V::dist_omega),
            d2_split: v.real(V::d2_split),
            coupled: true,
        }
    }

    fn q(x: &[f64; NX]) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(x[IQ], x[IQ + 1], x[IQ + 2])
    }

    fn qd(x: &[f64; NX]) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(x[IQD], x[IQD + 1], x[IQD + 2])
    }

    /// `J_ha` and the pin-to-pin lengths at `q`.
    pub fn jacobian(&self, q: &SVector<f64, 3>) -> Result<(SMatrix<f64, 3, 3>, [f64; 3]), String> {
        let pose = self.arm.pose(q);
        let mut jac = SMatrix::<f64, 3, 3>::zeros();
        let mut len = [0.0; 3];
        for i in 0..3 {
            let s = self.mount[i].stroke(&pose).map_err(|e| {
                format!(
                    "{} cylinder: {e} (q = [{:.4}, {:.4}, {:.4}] rad)",
                    JOINTS[i], q[0], q[1], q[2]
                )
            })?;
            jac.set_row(i, &s.jacobian.transpose());
            len[i] = s.length;
        }
        Ok((jac, len))
    }

    /// Eq. (57) at time `t`: `(d1 (N m), d2 (N/s))`.
    fn disturbances(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let s = (self.omega * t).sin();
        (self.d1_amp.map(|a| a * s), self.d2_amp.map(|a| a * s))
    }

    /// The model at `(t, x)` with the openings' commands `u`: eqs. (1), (2), (56), (57).
    pub fn eval(&self, t: f64, x: &[f64; NX], u: &[f64; 6]) -> Result<Eval, String> {
        let q = Self::q(x);
        let qd = Self::qd(x);
        let pose = self.arm.pose(&q);
        let (d1, d2) = self.disturbances(t);
        let mut e = Eval {
            dx: [0.0; NX],
            x_ha: [0.0; 3],
            x_dot: [0.0; 3],
            jac: SMatrix::zeros(),
            force: [0.0; 3],
            tau: SVector::zeros(),
            flow1: [0.0; 3],
            flow2: [0.0; 3],
            q_supply: 0.0,
            n2: SVector::zeros(),
            d1,
            dq1: [0.0; 3],
            dq2: [0.0; 3],
            d2,
            dx3_unmod: [0.0; 3],
            qdd_unmod: [0.0; 3],
        };
        // All cylinder forces on the joints: hydraulic, end stops, cylinder friction.
        let mut tau_cyl = SVector::<f64, 3>::zeros();
        let beta = self.beta;
        for i in 0..3 {
            let (p1, p2) = (x[IP1 + i], x[IP2 + i]);
            let (s1, s2) = (x[IS + 2 * i], x[IS + 2 * i + 1]);
            let c = &self.cyl[i];
            if self.tau_valve > 0.0 {
                e.dx[IS + 2 * i] = lag_rate(s1, u[2 * i], self.tau_valve);
                e.dx[IS + 2 * i + 1] = lag_rate(s2, u[2 * i + 1], self.tau_valve);
            }
            if !self.coupled {
                continue;
            }
            let st = self.mount[i].stroke(&pose).map_err(|err| {
                format!(
                    "{} cylinder: {err} (q = [{:.4}, {:.4}, {:.4}] rad)",
                    JOINTS[i], q[0], q[1], q[2]
                )
            })?;
            let xi = c.position(st.length);
            let vi = st.jacobian.dot(&qd);
            let fh = c.force(p1, p2);
            let f = fh + self.stops.force(xi, vi, c.stroke) - self.b_cyl[i] * vi;
            tau_cyl += st.jacobian * f;
            e.tau += st.jacobian * fh;
            e.jac.set_row(i, &st.jacobian.transpose());
            // Valve flows into each chamber; supply flow only from edges open to supply.
            let v = &self.valve[i];
            let q1 = v.flow(s1, p1, self.p_supply, self.p_tank);
            let q2 = v.flow(s2, p2, self.p_supply, self.p_tank);
            e.q_supply += if s1 > 0.0 { q1 } else { 0.0 } + if s2 > 0.0 { q2 } else { 0.0 };
            // Eq. (56) with Q_i1 = q1 (inlet) and Q_i2 = -q2 (return flow).
            let dq1 = self.delta_hyd * (c.a1 * vi - q1);
            let dq2 = self.delta_hyd * (c.a2 * vi + q2);
            let leak = self.c_leak[i] * (p1 - p2);
            // Eq. (2) (cylinder::pressure_rates takes the net inflows), plus Δ of eq. (57).
            let (r1, r2) = c.pressure_rates(beta, xi, vi, q1 - dq1 - leak, q2 + dq2 + leak);
            let delta1 = self.d2_split * d2[i] / c.a1;
            let delta2 = -(1.0 - self.d2_split) * d2[i] / c.a2;
            e.dx[IP1 + i] = valve::limit_rate(p1, r1 + delta1, self.p_vapour, self.p_relief);
            e.dx[IP2 + i] = valve::limit_rate(p2, r2 + delta2, self.p_vapour, self.p_relief);
            let (v1, v2) = c.volumes(xi);
            e.x_ha[i] = xi;
            e.x_dot[i] = vi;
            e.force[i] = fh;
            e.flow1[i] = q1;
            e.flow2[i] = q2;
            e.dq1[i] = dq1;
            e.dq2[i] = dq2;
            e.dx3_unmod[i] = -beta * (c.a1 * dq1 / v1 + c.a2 * dq2 / v2) + d2[i];
        }
        // Eq. (1) with eq. (56): (1+δ)(M q̈ + C q̇ + B q̇ + G) = τ + d1.
        let applied = tau_cyl + SVector::<f64, 3>::from(d1);
        let scale = 1.0 + self.delta_mech;
        e.n2 = -self.delta_mech / scale * applied;
        let m = self.arm.mass_matrix(&pose);
        let rhs = applied / scale
            - self.arm.velocity_torques(&pose, &qd)
            - self.b_joint.component_mul(&qd)
            - self.arm.gravity_torques(&pose);
        let chol = m
            .cholesky()
            .ok_or_else(|| "the inertia matrix is not positive definite".to_owned())?;
        let qdd = chol.solve(&rhs);
        let unmod = chol.solve(&(e.n2 + SVector::<f64, 3>::from(d1)));
        e.qdd_unmod = [unmod[0], unmod[1], unmod[2]];
        for k in 0..3 {
            e.dx[IQ + k] = qd[k];
            e.dx[IQD + k] = qdd[k];
        }
        e.dx[IE] = self.p_supply * e.q_supply;
        Ok(e)
    }

    /// An upper estimate of the stiffest rate |λ| (1/s) of the model's Jacobian at `x`:
    /// - pressures: `βe (1+δ_h) / V_dead,min · (k/sqrt(dp_reg) + 2 c_leak)`, the orifice's
    ///   laminar slope at zero drop (its steepest) into the smallest chamber;
    /// - the cylinders' oil columns and end stops as springs on the arm:
    ///   `ω² ≤ (max βe(A1²/V_d1 + A2²/V_d2) + k_stop) · tr(J M⁻¹ Jᵀ)` (`J M⁻¹ Jᵀ` is the inverse
    ///   mass seen at the pins; its trace bounds its largest eigenvalue);
    /// - their real damping rates `(d_stop + b_cyl) tr(J M⁻¹ Jᵀ) + B tr(M⁻¹)`;
    /// - the valve lag `1/τ_v`;
    ///
    /// summed, so that no combination is underestimated. Evaluated at the start of every
    /// communication step (the pose changes little within one).
    pub fn stiffest_rate(&self, x: &[f64; NX]) -> Result<f64, String> {
        let beta = self.beta * (1.0 + self.delta_hyd.max(0.0));
        let mut pressure: f64 = 0.0;
        let mut k_max: f64 = 0.0;
        let mut b_max: f64 = 0.0;
        for i in 0..3 {
            let c = &self.cyl[i];
            let v_min = c.dead1.min(c.dead2);
            pressure = pressure
                .max(beta / v_min * (self.valve[i].max_conductance() + 2.0 * self.c_leak[i]));
            k_max = k_max.max(c.max_stiffness(beta));
            b_max = b_max.max(self.b_cyl[i]);
        }
        let valve = if self.tau_valve > 0.0 {
            1.0 / self.tau_valve
        } else {
            0.0
        };
        let q = Self::q(x);
        let minv = self
            .arm
            .mass_matrix(&self.arm.pose(&q))
            .try_inverse()
            .ok_or_else(|| "the inertia matrix is singular".to_owned())?;
        let joint = self.b_joint.max() * minv.trace();
        if !self.coupled {
            return Ok(pressure + valve + joint);
        }
        let (jac, _) = self.jacobian(&q)?;
        let w = (jac * minv * jac.transpose()).trace();
        let spring = ((k_max + self.stops.stiffness) * w).sqrt();
        let damping = (self.stops.damping + b_max) * w + joint;
        Ok(pressure + spring + damping + valve)
    }

    /// Chamber pressures limited to `[p_vapour, p_relief]` (after each RK4 sub-step: the
    /// stages may overshoot a limit the rates respect).
    fn clamp_pressures(&self, x: &mut [f64; NX]) {
        for p in &mut x[IP1..IP2 + 3] {
            *p = valve::clamp(*p, self.p_vapour, self.p_relief);
        }
    }

    /// The magnitude of each state in its unit, for the adaptive error norm: 1 rad, 1 rad/s,
    /// the supply pressure, the full valve opening, and 1 kJ of pump work.
    fn scales(&self) -> [f64; NX] {
        let mut scale = [1.0; NX];
        scale[IP1..IP2 + 3].fill(self.p_supply);
        scale[IE] = 1e3;
        scale
    }

    /// Integrates `[t, t + h]` with the commands `u` held, by `numerics`
    /// ([`crate::substeps`]), with the pressure clamps after every sub-step. The fixed
    /// sub-step is no longer than `max_substep` nor `1/λ_max`. Returns the new state, the
    /// step-size memory for the next call and the work done.
    pub fn advance(
        &self,
        x0: &[f64; NX],
        u: &[f64; 6],
        t: f64,
        h: f64,
        numerics: &Numerics,
        memory: StepMemory,
    ) -> Result<([f64; NX], StepMemory, Work), String> {
        let how = numerics.rule(memory, || self.stiffest_rate(x0), self.scales())?;
        let rhs = |tt: f64, x: &[f64; NX]| match self.eval(tt, x, u) {
            Ok(e) => e.dx,
            Err(_) => [f64::NAN; NX],
        };
        hydraulics::advance(&rhs, &|x| self.clamp_pressures(x), t, x0, h, &how, memory)
    }

    /// The cylinder pressures that hold the arm at rest at `q` at time `t0`: `J_haᵀ F =
    /// (1+δ) G(q) − d1(t0)`, each cylinder with its lower chamber at `p_low`.
    pub fn equilibrium_pressures(
        &self,
        q: &SVector<f64, 3>,
        t0: f64,
        p_low: f64,
    ) -> Result<[(f64, f64); 3], String> {
        let pose = self.arm.pose(q);
        let (d1, _) = self.disturbances(t0);
        let tau =
            self.arm.gravity_torques(&pose) * (1.0 + self.delta_mech) - SVector::<f64, 3>::from(d1);
        let (jac, _) = self.jacobian(q)?;
        let f = jac
            .transpose()
            .lu()
            .solve(&tau)
            .ok_or_else(|| "J_ha is singular at the start pose".to_owned())?;
        let mut out = [(0.0, 0.0); 3];
        for i in 0..3 {
            let c = &self.cyl[i];
            let p1 = (f[i] + p_low * c.a2) / c.a1;
            out[i] = if p1 >= p_low {
                (p1, p_low)
            } else {
                (p_low, (p_low * c.a1 - f[i]) / c.a2)
            };
            let (p1, p2) = out[i];
            for p in [p1, p2] {
                if !(p <= self.p_relief && p >= self.p_vapour) {
                    return Err(format!(
                        "holding the {} at the start pose needs {p:.4e} Pa (force {:.4e} N), \
                         outside [p_vapour, p_relief] = [{}, {}] Pa",
                        JOINTS[i], f[i], self.p_vapour, self.p_relief
                    ));
                }
            }
        }
        Ok(out)
    }
}

/// The seed-000 excavator plant. The state array is the whole model state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Excavator000 {
    /// `[q (3), q̇ (3), P1 (3), P2 (3), s (6: cap, rod per cylinder), E_pump]`.
    x: [f64; NX],
    /// Whether each cylinder was on an end stop after the last step (contact events).
    at_stop: [bool; 3],
    /// Whether each chamber (`2i`: cap, `2i + 1`: rod) was at a pressure limit.
    at_limit: [bool; 6],
    /// The adaptive sub-step proposed for the next communication step.
    memory: StepMemory,
}

fn commands(values: &Values<V>) -> [f64; 6] {
    U_IN.map(|v| saturate(values.real(v), -1.0, 1.0))
}

impl Excavator000 {
    /// The state `[q (rad), q̇ (rad/s), P1 (Pa), P2 (Pa), s (1), E_pump (J)]`.
    pub fn state(&self) -> [f64; NX] {
        self.x
    }

    fn contacts(&self, p: &Params, e: &Eval) -> ([bool; 3], [bool; 6]) {
        let mut stop = [false; 3];
        let mut limit = [false; 6];
        for i in 0..3 {
            stop[i] = p.stops.stiffness > 0.0
                && (e.x_ha[i] < 0.0 || e.x_ha[i] > p.cyl[i].stroke)
                && p.coupled;
            for (k, pr) in [self.x[IP1 + i], self.x[IP2 + i]].into_iter().enumerate() {
                limit[2 * i + k] = pr >= p.p_relief || pr <= p.p_vapour;
            }
        }
        (stop, limit)
    }

    fn write_outputs(&self, values: &mut Values<V>, p: &Params, e: &Eval, substeps: u64) {
        use V::*;
        let x = &self.x;
        let per_joint: [[V; 19]; 3] = [
            [
                q_boom,
                q_dot_boom,
                p1_boom,
                p2_boom,
                x_boom,
                x_dot_boom,
                jac_boom,
                f_boom,
                tau_boom,
                flow1_boom,
                flow2_boom,
                n2_boom,
                d1_boom,
                dq1_boom,
                dq2_boom,
                d2_boom,
                dx3_unmod_boom,
                qdd_unmod_boom,
                dp_unmod_boom,
            ],
            [
                q_stick,
                q_dot_stick,
                p1_stick,
                p2_stick,
                x_stick,
                x_dot_stick,
                jac_stick,
                f_stick,
                tau_stick,
                flow1_stick,
                flow2_stick,
                n2_stick,
                d1_stick,
                dq1_stick,
                dq2_stick,
                d2_stick,
                dx3_unmod_stick,
                qdd_unmod_stick,
                dp_unmod_stick,
            ],
            [
                q_bucket,
                q_dot_bucket,
                p1_bucket,
                p2_bucket,
                x_bucket,
                x_dot_bucket,
                jac_bucket,
                f_bucket,
                tau_bucket,
                flow1_bucket,
                flow2_bucket,
                n2_bucket,
                d1_bucket,
                dq1_bucket,
                dq2_bucket,
                d2_bucket,
                dx3_unmod_bucket,
                qdd_unmod_bucket,
                dp_unmod_bucket,
            ],
        ];
        for (i, vars) in per_joint.iter().enumerate() {
            let vals = [
                x[IQ + i],
                x[IQD + i],
                x[IP1 + i],
                x[IP2 + i],
                e.x_ha[i],
                e.x_dot[i],
                e.jac[(i, i)],
                e.force[i],
                e.tau[i],
                e.flow1[i],
                e.flow2[i],
                e.n2[i],
                e.d1[i],
                e.dq1[i],
                e.dq2[i],
                e.d2[i],
                e.dx3_unmod[i],
                e.qdd_unmod[i],
                e.dx3_unmod[i] / p.cyl[i].a1,
            ];
            for (var, val) in vars.iter().zip(vals) {
                values.set_real(*var, val);
            }
        }
        let q = Params::q(x);
        let pose = p.arm.pose(&q);
        values.set_real(tip_x, pose.tip.x);
        values.set_real(tip_z, pose.tip.y);
        values.set_real(q_supply, e.q_supply);
        values.set_real(e_pump, x[IE]);
        values.set_real(
            e_mech,
            p.arm.kinetic_energy(&pose, &Params::qd(x)) + p.arm.potential_energy(&pose),
        );
        for (k, v) in [s1_boom, s2_boom, s1_stick, s2_stick, s1_bucket, s2_bucket]
            .into_iter()
            .enumerate()
        {
            values.set_real(v, x[IS + k]);
        }
        values.set_integer(n_substeps, i32::try_from(substeps).unwrap_or(i32::MAX));
    }

    /// The tip of the arm at `q` (m).
    pub fn tip(p: &Params, q: &SVector<f64, 3>) -> Vec2 {
        p.arm.pose(q).tip
    }
}

impl Model for Excavator000 {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "excavator000",
        name: "Seed 000 hydraulic excavator (boom, stick, bucket; independent metering)",
        description: "3-DOF planar excavator arm of seed 000, eqs. (1), (2), (54)-(57): \
                      Lagrange mechanics from Table 1, three differential cylinders on hinge \
                      geometry (bucket four-bar), one proportional valve per chamber, supply, \
                      tank, relief and vapour limits, the paper's unmodelled dynamics and \
                      disturbances as switches",
        seed: "000",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 7.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation: "Boom, stick and bucket as a planar 3-link arm, (1+delta)(M q'' + C q' + \
            B q' + G) = J_ha^T F + d1 (1), with M, C (Christoffel symbols) and G by the Lagrange \
            method from Table 1 (lengths 4.24/3.09/1.34 m, masses 762/1621/344 kg, inertias \
            1336/2052/83 kg.m2 about the centres of mass, which are parameters, mid-link by \
            default; joint friction 15 N.m.s/rad). Joint angles: q1 from the horizontal, q2 and \
            q3 relative, counter-clockwise positive; Table 2's angles are the reference, the \
            lengths stay Table 1's, so the tip does not reproduce Table 2's (x, z). Each joint \
            is driven by a 105/70 mm cylinder (Table 1's A1, A2): F = P1 A1 - P2 A2 plus end \
            stops and optional friction, x_ha and J_ha = dx_ha/dq from hinge points scaled from \
            OpenHydraulics (boom, stick) and the bucket four-bar of the MuJoCo excavator model. \
            Chambers: P1' = beta_e (Q1 - A1 x' - D1 - Q_leak)/V1, P2' = beta_e (A2 x' + D2 + Q2 + \
            Q_leak)/V2 (2) with Q2 the flow into the rod side, V1 = V_dead1 + A1 x, V2 = \
            V_dead2 + A2 (stroke - x), beta_e = 1e9 Pa. Inputs: six valve openings in [-1, 1] \
            (+ to supply, - to tank), orifice flow k s sqrt(dp), first-order lag tau_valve, \
            check valves in the supply edges, supply at p_supply, ideal relief p_relief and \
            vapour floor p_vapour on every chamber. unmodelled_on enables eq. (56) (5 %), \
            disturbance_on eq. (57) (d1 = 2e4/4e3/4e2 sin t N.m, d2 = 1e5/2e4/1e4 sin t N/s, \
            split between the chambers by d2_split); the true terms are outputs. Integrated \
            with fixed-step RK4 in sub-steps sized from the stiffest mode (at most \
            max_substep), inputs held over each communication step; pressures are clamped to \
            their limits after every sub-step. One step takes at most \
            10^6 sub-steps (at most 100 s with the default max_substep); a longer step is \
            discarded with a message naming the largest step accepted. With adaptive = true \
            the sub-steps are Bogacki-Shampine 3(2) under error control at rel_tol instead \
            (their step-size memory is part of the FMU state).",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Excavator000 {
            x: [0.0; NX],
            at_stop: [false; 3],
            at_limit: [false; 6],
            memory: StepMemory::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Params::read(values);
        let q = SVector::<f64, 3>::from(Q_START.map(|v| values.real(v)));
        let (_, len) = p.jacobian(&q)?;
        for i in 0..3 {
            let x = p.cyl[i].position(len[i]);
            if !(0.0..=p.cyl[i].stroke).contains(&x) {
                return Err(format!(
                    "the start pose puts the {} cylinder at x = {x:.4} m, outside its stroke \
                     [0, {}] m",
                    JOINTS[i], p.cyl[i].stroke
                ));
            }
        }
        let pressures = if values.boolean(V::start_in_equilibrium) {
            p.equilibrium_pressures(&q, ctx.start_time, values.real(V::p_low_start))?
        } else {
            [
                (values.real(V::p1_start_boom), values.real(V::p2_start_boom)),
                (
                    values.real(V::p1_start_stick),
                    values.real(V::p2_start_stick),
                ),
                (
                    values.real(V::p1_start_bucket),
                    values.real(V::p2_start_bucket),
                ),
            ]
        };
        let u = commands(values);
        let mut x = [0.0; NX];
        for i in 0..3 {
            x[IQ + i] = q[i];
            x[IP1 + i] = pressures[i].0;
            x[IP2 + i] = pressures[i].1;
        }
        // The valves start at rest at the commanded opening (the lag's equilibrium).
        x[IS..IS + 6].copy_from_slice(&u);
        let rate = p.stiffest_rate(&x)?;
        if rate.is_nan() || rate > MAX_STIFFEST_RATE {
            return Err(format!(
                "the parameters give a stiffest mode of {rate:e} 1/s (volumes, valve sizes, \
                 dp_reg, end stops, masses), beyond the {MAX_STIFFEST_RATE:e} 1/s a fixed-step \
                 RK4 plant can follow"
            ));
        }
        self.x = x;
        self.memory = StepMemory::default();
        let e = p.eval(ctx.start_time, &self.x, &u)?;
        (self.at_stop, self.at_limit) = self.contacts(&p, &e);
        self.write_outputs(values, &p, &e, 0);
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        let p = Params::read(values);
        let u = commands(values);
        let mut x0 = self.x;
        if p.tau_valve <= 0.0 {
            // Static valves: the openings are where the commands put them.
            x0[IS..IS + 6].copy_from_slice(&u);
        }
        let numerics = Numerics::read(values, V::adaptive, V::rel_tol, V::max_substep);
        let (x1, memory, work) = p
            .advance(&x0, &u, t, h, &numerics, self.memory)
            .map_err(|e| {
                // Say why, if the model cannot be evaluated where the step started.
                let cause = p.eval(t, &x0, &u).err().unwrap_or_default();
                StepError::Discard(format!("excavator000: {e} {cause}"))
            })?;
        let e = p
            .eval(t + h, &x1, &u)
            .map_err(|e| StepError::Discard(format!("excavator000: {e}")))?;
        // Nothing was committed before this point: a discarded step leaves the state at t.
        self.x = x1;
        self.memory = memory;
        let (stop, limit) = self.contacts(&p, &e);
        for i in 0..3 {
            if stop[i] != self.at_stop[i] {
                ctx.event(format!(
                    "excavator000: {} cylinder {} its end stop at t = {} s (x = {:.4} m)",
                    JOINTS[i],
                    if stop[i] { "on" } else { "left" },
                    t + h,
                    e.x_ha[i]
                ));
            }
            for k in 0..2 {
                let j = 2 * i + k;
                if limit[j] != self.at_limit[j] {
                    let pr = self.x[if k == 0 { IP1 } else { IP2 } + i];
                    ctx.event(format!(
                        "excavator000: {} {} chamber {} a pressure limit at t = {} s ({pr:.4e} Pa)",
                        JOINTS[i],
                        if k == 0 { "cap-side" } else { "rod-side" },
                        if limit[j] { "at" } else { "left" },
                        t + h
                    ));
                }
            }
        }
        self.at_stop = stop;
        self.at_limit = limit;
        self.write_outputs(values, &p, &e, work.accepted);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let (pv, pt) = (values.real(V::p_vapour), values.real(V::p_tank));
        let (ps, pr) = (values.real(V::p_supply), values.real(V::p_relief));
        if !(pv < pt && pt < ps && ps <= pr) {
            return Err(format!(
                "the pressures must satisfy p_vapour < p_tank < p_supply <= p_relief, got \
                 {pv} < {pt} < {ps} <= {pr} Pa"
            ));
        }
        let starts: &[V] = if values.boolean(V::start_in_equilibrium) {
            &[V::p_low_start]
        } else {
            &[
                V::p1_start_boom,
                V::p2_start_boom,
                V::p1_start_stick,
                V::p2_start_stick,
                V::p1_start_bucket,
                V::p2_start_bucket,
            ]
        };
        for &v in starts {
            let x = values.real(v);
            if !(pv..=pr).contains(&x) {
                return Err(format!(
                    "{:?} = {x} Pa lies outside [p_vapour, p_relief] = [{pv}, {pr}] Pa",
                    v
                ));
            }
        }
        for (a1, a2) in [
            (V::a1_boom, V::a2_boom),
            (V::a1_stick, V::a2_stick),
            (V::a1_bucket, V::a2_bucket),
        ] {
            if values.real(a2) >= values.real(a1) {
                return Err(format!(
                    "{a2:?} = {} m2 must be smaller than {a1:?} = {} m2 (the rod takes area)",
                    values.real(a2),
                    values.real(a1)
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type Run = fmu_core::testing::Run<Excavator000>;

    /// What these tests read and set on a [`Run`] beyond `get`.
    trait RunExt {
        fn set_u(&mut self, u: [f64; 6]);
        fn q(&self) -> [f64; 3];
    }

    impl RunExt for Run {
        fn set_u(&mut self, u: [f64; 6]) {
            for (v, x) in U_IN.iter().zip(u) {
                self.values.set_real(*v, x);
            }
        }
        fn q(&self) -> [f64; 3] {
            [V::q_boom, V::q_stick, V::q_bucket].map(|v| self.values.real(v))
        }
    }

    /// Table 2: (boom, stick, bucket) joint angles of the eight trench key points (deg).
    const TABLE2: [[f64; 3]; 8] = [
        [28.75, -71.84, -10.53],
        [25.87, -74.45, -19.72],
        [24.01, -79.05, -31.81],
        [23.38, -84.35, -42.00],
        [22.79, -88.86, -55.8],
        [24.67, -96.76, -61.86],
        [26.48, -104.25, -78.44],
        [29.62, -110.49, -93.18],
    ];
    /// Table 2's tip points (x, z) (m).
    const TABLE2_TIP: [[f64; 2]; 8] = [
        [6.45, -0.80],
        [6.10, -1.32],
        [5.55, -1.72],
        [5.00, -1.90],
        [4.45, -1.90],
        [3.90, -1.72],
        [3.35, -1.32],
        [3.00, -0.80],
    ];

    fn at(deg: [f64; 3]) -> impl FnOnce(&mut Values<V>) {
        move |v: &mut Values<V>| {
            for (var, d) in Q_START.iter().zip(deg) {
                v.set_real(*var, d * DEG);
            }
        }
    }

    fn max_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Excavator000>().unwrap();
    }

    /// The numbers quoted in the module docs and the parameter comments follow from the
    /// defaults: lever arms, strokes, holding forces, stiffnesses, valve gain, the stiffest
    /// mode, and the joint ranges the cylinder strokes allow.
    #[test]
    fn derived_numbers_in_the_comments() {
        let r = Run::new(|_| {});
        let p = Params::read(&r.values);
        let get = |v: V| r.values.real(v);
        let close = |x: f64, want: f64, tol: f64| assert!((x - want).abs() <= tol, "{x} vs {want}");
        close(get(V::jac_boom), 0.604, 1e-3);
        close(get(V::jac_stick), -0.779, 1e-3);
        close(get(V::jac_bucket), -0.288, 1e-3);
        close(get(V::x_boom), 0.506, 1e-3);
        close(get(V::x_stick), 0.484, 1e-3);
        close(get(V::x_bucket), 0.024, 1e-3);
        close(get(V::f_boom), 186.3e3, 0.1e3);
        close(get(V::f_stick), -34.8e3, 0.1e3);
        close(get(V::f_bucket), -4.66e3, 0.01e3);
        close(get(V::p1_boom), 22.78e6, 0.01e6);
        close(get(V::p2_stick), 10.83e6, 0.01e6);
        close(get(V::p2_bucket), 4.55e6, 0.01e6);
        for (i, want) in [3.17e7, 2.15e7, 1.52e8].into_iter().enumerate() {
            let x = get([V::x_boom, V::x_stick, V::x_bucket][i]);
            close(p.cyl[i].stiffness(p.beta, x), want, 0.01 * want);
        }
        close(p.valve[0].k, 1.336e-6, 1e-9);
        let laminar = p.beta * p.valve[0].max_conductance() / 3e-4;
        close(laminar, 1.41e4, 0.01e4);
        let rate = p.stiffest_rate(&r.model.x).unwrap();
        assert!(rate > laminar && rate < 1.2 * laminar, "{rate}");
        // 1/λ_max ≈ 63 µs < max_substep: the estimate rules.
        assert!(1.0 / rate < r.values.real(V::max_substep));
        // Joint ranges: the angles where each cylinder reaches 0 and its stroke.
        let x_of = |i: usize, a: f64| {
            let mut q = SVector::<f64, 3>::from(Q_START.map(|v| r.values.real(v)));
            q[i] = a;
            let (_, len) = p.jacobian(&q).unwrap();
            p.cyl[i].position(len[i])
        };
        let solve = |i: usize, target: f64, lo: f64, hi: f64| {
            let (mut a, mut b) = (lo * DEG, hi * DEG);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if (x_of(i, a) - target) * (x_of(i, m) - target) <= 0.0 {
                    b = m;
                } else {
                    a = m;
                }
            }
            0.5 * (a + b) / DEG
        };
        let ranges = [
            (
                solve(0, 0.0, -40.0, 20.0),
                solve(0, p.cyl[0].stroke, 20.0, 80.0),
            ),
            (
                solve(1, p.cyl[1].stroke, -170.0, -80.0),
                solve(1, 0.0, -80.0, 0.0),
            ),
            (
                solve(2, p.cyl[2].stroke, -130.0, -50.0),
                solve(2, 0.0, -50.0, -1.0),
            ),
        ];
        println!("joint ranges (deg): {ranges:?}");
        for (got, want) in ranges
            .iter()
            .zip([(-16.7, 54.1), (-145.8, -22.4), (-97.7, -5.1)])
        {
            close(got.0, want.0, 0.1);
            close(got.1, want.1, 0.1);
        }
        for row in TABLE2 {
            for i in 0..3 {
                assert!(
                    row[i] > ranges[i].0 + 4.5 && row[i] < ranges[i].1 - 4.5,
                    "{row:?}"
                );
            }
        }
        // The bucket linkage's stationary point (J_ha = 0): the shortest cylinder, near
        // q3 = +0.6 deg, l = 1.667 m, past the retracted stop.
        let (mut best, mut at) = (f64::MAX, 0.0);
        for k in 0..=2000 {
            let a = (-10.0 + 20.0 * k as f64 / 2000.0) * DEG;
            let x = x_of(2, a);
            if x < best {
                (best, at) = (x, a);
            }
        }
        close(at / DEG, 0.6, 0.1);
        close(best + p.cyl[2].retracted_length, 1.667, 1e-3);
        // The oil-column modes with the valves closed: ω² the eigenvalues of
        // K^½ J M⁻¹ Jᵀ K^½, K = diag(k_h); and the inverse masses at the pins.
        let x = &r.model.x;
        let (jac, _) = p.jacobian(&Params::q(x)).unwrap();
        let minv = p
            .arm
            .mass_matrix(&p.arm.pose(&Params::q(x)))
            .try_inverse()
            .unwrap();
        let w = jac * minv * jac.transpose();
        let xs = [V::x_boom, V::x_stick, V::x_bucket].map(get);
        let k = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::<f64, 3>::from(
            [0, 1, 2].map(|i| p.cyl[i].stiffness(p.beta, xs[i]).sqrt()),
        ));
        let mut omega: Vec<f64> = (k * w * k)
            .symmetric_eigen()
            .eigenvalues
            .iter()
            .map(|e| e.sqrt())
            .collect();
        omega.sort_by(f64::total_cmp);
        let m_eff = [0, 1, 2].map(|i| 1.0 / w[(i, i)]);
        println!("oil-column modes {omega:?} rad/s, pin masses {m_eff:?} kg");
        close(omega[0], 13.4, 0.05);
        close(omega[1], 45.2, 0.05);
        close(omega[2], 287.5, 0.5);
        close(m_eff[0], 1.02e5, 0.01e5);
        close(m_eff[2], 1860.0, 10.0);
        close((p.stops.stiffness / m_eff[2]).sqrt(), 733.0, 1.0);
        // The supply: with eq. (56)'s 5 % and d11 = -2e4 N.m (sin t = -1) the boom needs
        // 27.7 MPa to hold, under the 31.5 MPa supply.
        let mut v = r.values.clone();
        v.set_boolean(V::unmodelled_on, true);
        v.set_boolean(V::disturbance_on, true);
        let pp = Params::read(&v);
        let hold = pp
            .equilibrium_pressures(&Params::q(x), 1.5 * core::f64::consts::PI, 2e6)
            .unwrap();
        close(hold[0].0, 27.7e6, 0.05e6);
    }

    /// Table 2's angles with Table 1's lengths: the tip is Σ L_i (cos, sin)(θ_i), (6.77, −1.15)
    /// for row 1, and misses Table 2's own points by 0.33-0.47 m
    /// (docs/modeling.md#seed-000-table-2-angles-and-the-link-lengths): the plant keeps the angles
    /// as the reference, not the points.
    #[test]
    fn tip_of_the_table2_angles_with_table1_lengths() {
        let r = Run::new(|_| {});
        let p = Params::read(&r.values);
        let mut misses = Vec::new();
        for (row, pt) in TABLE2.iter().zip(TABLE2_TIP) {
            let q = SVector::<f64, 3>::from(row.map(|d| d * DEG));
            let tip = Excavator000::tip(&p, &q);
            let (t1, t2, t3) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
            let hand_x = 4.24 * t1.cos() + 3.09 * t2.cos() + 1.34 * t3.cos();
            let hand_z = 4.24 * t1.sin() + 3.09 * t2.sin() + 1.34 * t3.sin();
            assert!((tip.x - hand_x).abs() < 1e-12 && (tip.y - hand_z).abs() < 1e-12);
            misses.push(((tip.x - pt[0]).powi(2) + (tip.y - pt[1]).powi(2)).sqrt());
        }
        let q1 = SVector::<f64, 3>::from(TABLE2[0].map(|d| d * DEG));
        let tip = Excavator000::tip(&p, &q1);
        assert!(
            (tip.x - 6.77).abs() < 0.01 && (tip.y + 1.15).abs() < 0.01,
            "{tip}"
        );
        println!("tip misses Table 2 by {misses:.3?} m");
        assert!(
            misses.iter().all(|m| (0.32..0.48).contains(m)),
            "{misses:?}"
        );
    }

    /// M(q) is symmetric positive definite and Ṁ − 2C skew-symmetric over the joint ranges
    /// (a 7×7×7 grid of the strokes' ranges, with velocities of ±1 rad/s).
    #[test]
    fn inertia_matrix_over_the_joint_ranges() {
        let p = Params::read(&Values::<V>::start());
        let (lo, hi) = ([-16.7, -145.8, -97.7], [54.1, -22.4, -5.1]);
        let mut min_eig = f64::INFINITY;
        for a in 0..7 {
            for b in 0..7 {
                for c in 0..7 {
                    let f = |i: usize, k: usize| (lo[i] + (hi[i] - lo[i]) * k as f64 / 6.0) * DEG;
                    let q = SVector::<f64, 3>::new(f(0, a), f(1, b), f(2, c));
                    let qd = SVector::<f64, 3>::new(
                        if a % 2 == 0 { 1.0 } else { -0.7 },
                        if b % 2 == 0 { -1.0 } else { 0.4 },
                        if c % 2 == 0 { 0.9 } else { -1.0 },
                    );
                    let pose = p.arm.pose(&q);
                    let m = p.arm.mass_matrix(&pose);
                    assert_eq!(m, m.transpose());
                    min_eig = min_eig.min(m.symmetric_eigen().eigenvalues.min());
                    let s = p.arm.mass_matrix_rate(&pose, &qd)
                        - 2.0 * p.arm.coriolis_matrix(&pose, &qd);
                    assert!(
                        (s + s.transpose()).abs().max() < 1e-9 * m.abs().max(),
                        "{s}"
                    );
                }
            }
        }
        println!("smallest eigenvalue of M over the ranges: {min_eig} kg.m2");
        assert!(min_eig > 100.0, "{min_eig}");
    }

    /// Static holding pressures in Table 2's eight poses, by hand (no code of the plant):
    /// with the centres of mass mid-link and θ_i the absolute angles, the weights' moments are
    ///
    /// ```text
    /// G3 = m3 g (L3/2) cos θ3
    /// G2 = m2 g (L2/2) cos θ2 + m3 g (L2 cos θ2 + (L3/2) cos θ3)
    /// G1 = m1 g (L1/2) cos θ1 + m2 g (L1 cos θ1 + (L2/2) cos θ2)
    ///      + m3 g (L1 cos θ1 + L2 cos θ2 + (L3/2) cos θ3)
    /// ```
    ///
    /// The lever arms: a cylinder from pin `a` to pin `R(q) r` about a joint has
    /// `ℓ² = |R(q) r − a|²`, so `J = dℓ/dq = (a × R(q) r)/ℓ` (boom: a = (0.488, −0.432),
    /// r = (1.700, 0.704); stick, about the stick joint in the boom frame: a = (1.796 − 4.24,
    /// 1.125), r = (−0.778, 0.184)); the bucket's by the triangle K–P–B of its linkage
    /// (B = (L2, 0) + R(q3) b, P = K + r_K e(∠(B − K) + γ), γ from the law of cosines) and a
    /// central difference of ℓ = |P − E|. Then `F = G/J`, and the lower chamber at 2 MPa:
    /// `P1 = (F + 2 MPa A2)/A1` if that is at least 2 MPa, else `P1 = 2 MPa`,
    /// `P2 = (2 MPa A1 − F)/A2`.
    ///
    /// Row 1 (28.75°, −71.84°, −10.53°): G = 112.45, 26.90, 1.34 kN·m; J = 0.605, −0.780,
    /// −0.280 m; F = 186.0, −34.5, −4.79 kN: boom P1 = 22.75 MPa, stick P2 = 10.77 MPa, bucket
    /// P2 = 4.58 MPa. Over the trench the boom needs 18.2-22.8 MPa.
    ///
    /// The plant's equilibrium start must match, and it must be a true rest state of the
    /// simulated dynamics: valves closed, the arm does not move.
    #[test]
    fn holding_pressures_in_the_trench_poses() {
        let (m, l, g) = ([762.0, 1621.0, 344.0], [4.24, 3.09, 1.34], 9.81);
        let (a1, a2, p_low) = (8.6e-3, 4.8e-3, 2e6);
        let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
        let rot = |q: f64, r: [f64; 2]| {
            [
                q.cos() * r[0] - q.sin() * r[1],
                q.sin() * r[0] + q.cos() * r[1],
            ]
        };
        let lever = |q: f64, a: [f64; 2], r: [f64; 2]| {
            let b = rot(q, r);
            let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
            cross(a, b) / len
        };
        let bucket_len = |q3: f64| {
            let (k, e) = ([2.3561, 0.1006], [0.3715, 0.5851]);
            let (r_k, r_c) = (0.7028, 0.6951);
            let b0 = rot(q3, [-0.4806, 0.3365]);
            let b = [l[1] + b0[0], b0[1]];
            let d = ((b[0] - k[0]).powi(2) + (b[1] - k[1]).powi(2)).sqrt();
            let phi = (b[1] - k[1]).atan2(b[0] - k[0]);
            let gamma = ((r_k * r_k + d * d - r_c * r_c) / (2.0 * r_k * d)).acos();
            let pin = [
                k[0] + r_k * (phi + gamma).cos(),
                k[1] + r_k * (phi + gamma).sin(),
            ];
            ((pin[0] - e[0]).powi(2) + (pin[1] - e[1]).powi(2)).sqrt()
        };
        let mut boom_p1 = Vec::new();
        for (n, row) in TABLE2.iter().enumerate() {
            let q = row.map(|d| d * DEG);
            let th = [q[0], q[0] + q[1], q[0] + q[1] + q[2]];
            let c = th.map(f64::cos);
            let g3 = m[2] * g * l[2] / 2.0 * c[2];
            let g2 = m[1] * g * l[1] / 2.0 * c[1] + m[2] * g * (l[1] * c[1] + l[2] / 2.0 * c[2]);
            let g1 = m[0] * g * l[0] / 2.0 * c[0]
                + m[1] * g * (l[0] * c[0] + l[1] / 2.0 * c[1])
                + m[2] * g * (l[0] * c[0] + l[1] * c[1] + l[2] / 2.0 * c[2]);
            let h = 1e-7;
            let j = [
                lever(q[0], [0.488, -0.432], [1.700, 0.704]),
                lever(q[1], [1.796 - 4.24, 1.125], [-0.778, 0.184]),
                (bucket_len(q[2] + h) - bucket_len(q[2] - h)) / (2.0 * h),
            ];
            let hand: Vec<(f64, f64)> = [g1, g2, g3]
                .iter()
                .zip(j)
                .map(|(gi, ji)| {
                    let f = gi / ji;
                    let p1 = (f + p_low * a2) / a1;
                    if p1 >= p_low {
                        (p1, p_low)
                    } else {
                        (p_low, (p_low * a1 - f) / a2)
                    }
                })
                .collect();
            if n == 0 {
                let want = [(22.75e6, 2e6), (2e6, 10.77e6), (2e6, 4.58e6)];
                for (h, w) in hand.iter().zip(want) {
                    assert!(
                        (h.0 - w.0).abs() < 0.01e6 && (h.1 - w.1).abs() < 0.01e6,
                        "{h:?}"
                    );
                }
            }
            boom_p1.push(hand[0].0);
            let mut r = Run::new(at(*row));
            let pv = [
                V::p1_boom,
                V::p2_boom,
                V::p1_stick,
                V::p2_stick,
                V::p1_bucket,
                V::p2_bucket,
            ];
            let got: Vec<f64> = pv.iter().map(|&v| r.values.real(v)).collect();
            for i in 0..3 {
                for (x, y) in [(got[2 * i], hand[i].0), (got[2 * i + 1], hand[i].1)] {
                    assert!(
                        (x - y).abs() < 1e-6 * y.abs().max(1e6),
                        "row {n} {i}: {x} vs {y}"
                    );
                }
            }
            let q0 = r.q();
            for _ in 0..20 {
                r.step(1e-2);
            }
            let drift = max_diff(&r.q(), &q0);
            let dp = max_diff(&pv.map(|v| r.values.real(v)), &got);
            assert!(
                drift < 1e-9 && dp < 1.0,
                "row {n}: drift {drift} rad, {dp} Pa"
            );
        }
        println!("boom holding P1 over the trench: {boom_p1:?} Pa");
        let (lo, hi) = boom_p1
            .iter()
            .fold((f64::MAX, 0.0f64), |a, &x| (a.0.min(x), a.1.max(x)));
        assert!(
            (lo - 18.2e6).abs() < 0.1e6 && (hi - 22.8e6).abs() < 0.1e6,
            "{lo} {hi}"
        );
    }

    /// With all valves closed the cylinders are oil springs: started 1 MPa above the holding
    /// pressure in every cap side, each cylinder extends by Δx = ΔF/k_h with ΔF = 1 MPa·A1 and
    /// k_h = βe(A1²/V1 + A2²/V2) (boom 8600 N / 3.17e7 N/m = 0.27 mm), and its pressures settle
    /// where the new force balances the load. Undamped (the paper's plant: only 15 N·m·s/rad at
    /// the joints) the arm rings about that pose with at most 2Δx; with seal friction
    /// (b_cyl = 2e6 N·s/m) it settles. Either way the arm holds its position: the cylinders
    /// within a millimetre, the tip within a few.
    #[test]
    fn holds_position_while_pressures_settle() {
        let equilibrium = Run::new(|_| {});
        let pv = [
            V::p1_boom,
            V::p2_boom,
            V::p1_stick,
            V::p2_stick,
            V::p1_bucket,
            V::p2_bucket,
        ];
        let p0 = pv.map(|v| equilibrium.values.real(v));
        let xv = [V::x_boom, V::x_stick, V::x_bucket];
        let x0 = xv.map(|v| equilibrium.values.real(v));
        let p = Params::read(&equilibrium.values);
        let dx_hand: Vec<f64> = (0..3)
            .map(|i| 1e6 * p.cyl[i].a1 / p.cyl[i].stiffness(p.beta, x0[i]))
            .collect();
        assert!((dx_hand[0] - 2.71e-4).abs() < 0.01e-4, "{dx_hand:?}");
        let start = |b_cyl: f64| {
            move |v: &mut Values<V>| {
                v.set_boolean(V::start_in_equilibrium, false);
                let ps = [
                    V::p1_start_boom,
                    V::p2_start_boom,
                    V::p1_start_stick,
                    V::p2_start_stick,
                    V::p1_start_bucket,
                    V::p2_start_bucket,
                ];
                for (k, var) in ps.iter().enumerate() {
                    v.set_real(*var, p0[k] + if k % 2 == 0 { 1e6 } else { 0.0 });
                }
                for var in [V::b_cyl_boom, V::b_cyl_stick, V::b_cyl_bucket] {
                    v.set_real(var, b_cyl);
                }
            }
        };
        // Undamped: bounded ringing.
        let mut r = Run::new(start(0.0));
        let mut peak = [0.0f64; 3];
        for _ in 0..500 {
            r.step(1e-3);
            for i in 0..3 {
                peak[i] = peak[i].max((r.values.real(xv[i]) - x0[i]).abs());
            }
        }
        // The undamped arm conserves the energy of its oil springs about the new equilibrium
        // (gravity's stiffness is 1 % of the oil's): ½ Σ k_j (x_j − x_eq,j)² ≤ ½ Σ k_j Δx_j², so
        // |x_i − x0_i| ≤ Δx_i + sqrt(Σ_j k_j Δx_j² / k_i). The joints are coupled through M, so
        // one cylinder can swing beyond 2Δx_i on another's energy, never beyond that bound.
        let k: Vec<f64> = (0..3).map(|i| p.cyl[i].stiffness(p.beta, x0[i])).collect();
        let energy: f64 = (0..3).map(|j| k[j] * dx_hand[j] * dx_hand[j]).sum();
        println!("undamped peak dx {peak:?} m, hand dx {dx_hand:?} m");
        for i in 0..3 {
            let bound = dx_hand[i] + (energy / k[i]).sqrt();
            assert!(
                peak[i] > dx_hand[i] && peak[i] < 1.02 * bound,
                "{i}: {peak:?} vs {bound}"
            );
        }
        // Damped: settles at Δx, with the pressures the oil spring predicts.
        let mut r = Run::new(start(2e6));
        let mut before = [0.0; 6];
        for k in 0..1500 {
            if k == 1400 {
                before = pv.map(|v| r.values.real(v));
            }
            r.step(1e-3);
        }
        let after = pv.map(|v| r.values.real(v));
        for i in 0..3 {
            let dx = r.values.real(xv[i]) - x0[i];
            assert!(
                (dx - dx_hand[i]).abs() < 0.03 * dx_hand[i],
                "{i}: {dx} vs {}",
                dx_hand[i]
            );
            let (v1, _) = p.cyl[i].volumes(x0[i]);
            let p1_hand = p0[2 * i] + 1e6 - p.beta * p.cyl[i].a1 * dx_hand[i] / v1;
            assert!(
                (after[2 * i] - p1_hand).abs() < 0.03e6,
                "{i}: {} vs {p1_hand}",
                after[2 * i]
            );
        }
        let settle = max_diff(&after, &before);
        println!("pressure change over the last 0.1 s: {settle} Pa");
        assert!(settle < 1e3, "{settle}");
        // The tip moves with the joints: Δq_i = Δx_i/J_i (boom 0.45 mrad), a few millimetres.
        let tip = |r: &Run| Vec2::new(r.values.real(V::tip_x), r.values.real(V::tip_z));
        let moved = (tip(&r) - tip(&equilibrium)).norm();
        println!("tip moved {moved} m");
        assert!(moved < 5e-3, "{moved}");
    }

    /// With no cylinder force and no friction the arm is a conservative system: from the
    /// initial pose with 0.2/−0.5/1.0 rad/s it swings for 1 s under gravity and T + V stays
    /// within 1e-9 of the arm's weight times a metre (27 kN·m) — i.e. to 3e-5 J.
    #[test]
    fn energy_is_conserved_without_hydraulic_force() {
        let r = Run::new(|_| {});
        let mut p = Params::read(&r.values);
        p.coupled = false;
        p.b_joint = SVector::zeros();
        let mut x = r.model.x;
        x[IQD] = 0.2;
        x[IQD + 1] = -0.5;
        x[IQD + 2] = 1.0;
        let energy = |x: &[f64; NX]| {
            let pose = p.arm.pose(&Params::q(x));
            p.arm.kinetic_energy(&pose, &Params::qd(x)) + p.arm.potential_energy(&pose)
        };
        let e0 = energy(&x);
        let u = [0.0; 6];
        let mut worst: f64 = 0.0;
        for k in 0..100 {
            x = p
                .advance(
                    &x,
                    &u,
                    k as f64 * 1e-2,
                    1e-2,
                    &Numerics::fixed(1e-4),
                    StepMemory::default(),
                )
                .unwrap()
                .0;
            worst = worst.max((energy(&x) - e0).abs());
        }
        let scale = (762.0 + 1621.0 + 344.0) * 9.81;
        println!("energy drift {worst:e} J of {e0} J");
        assert!(worst < 1e-9 * scale, "{worst}");
        assert!(
            (x[IQ + 2] - r.model.x[IQ + 2]).abs() > 0.1,
            "the arm must swing"
        );
    }

    /// The pressure band holds whatever the valves do, for communication steps of 0.1, 1 and
    /// 10 ms: the boom dropped fast with its cap side open to tank and then stopped dead drives
    /// the cap side to the relief pressure, the rod side below the supply to the vapour floor;
    /// cylinders pushed into their stops. The commands change on a 10 ms grid, so all three
    /// step sizes see the same inputs and must agree, with fixed and with adaptive sub-steps.
    #[test]
    fn pressures_stay_within_limits_for_steps_from_0_1_to_10_ms() {
        let plan = |t: f64| -> [f64; 6] {
            if t < 0.1 {
                [-1.0, 0.0, 1.0, -1.0, 1.0, -1.0] // boom falls, stick and bucket extend
            } else if t < 0.3 {
                [0.0; 6] // stop dead
            } else if t < 0.6 {
                [1.0, -1.0, -1.0, 1.0, 1.0, -1.0] // boom up, stick back, bucket into its stop
            } else {
                [0.0; 6]
            }
        };
        let mut finals = Vec::new();
        for (adaptive, h) in [false, true]
            .into_iter()
            .flat_map(|a| [(a, 1e-4), (a, 1e-3), (a, 1e-2)])
        {
            // The bucket starts 0.07 m from its extended stop.
            let mut r = Run::new(|v| {
                v.set_real(V::q_start_bucket, -85.0 * DEG);
                v.set_boolean(V::adaptive, adaptive);
            });
            let p = Params::read(&r.values);
            let n = (0.8_f64 / h).round() as usize;
            for k in 0..n {
                let t = k as f64 * h;
                r.set_u(plan(t + 1e-9));
                r.step(h);
                for v in [
                    V::p1_boom,
                    V::p2_boom,
                    V::p1_stick,
                    V::p2_stick,
                    V::p1_bucket,
                    V::p2_bucket,
                ] {
                    let x = r.values.real(v);
                    assert!(
                        x >= p.p_vapour && x <= p.p_relief,
                        "h {h} t {t}: {v:?} = {x}"
                    );
                }
                assert!(r.q().iter().all(|q| q.is_finite()));
            }
            let ev = r.events.join("\n");
            assert!(
                ev.contains("cap-side chamber at a pressure limit"),
                "h {h}: {ev}"
            );
            assert!(
                ev.contains("bucket cylinder on its end stop"),
                "h {h}: {ev}"
            );
            finals.push(r.model.x);
        }
        // Against the fixed sub-steps at 0.1 ms: the fixed ones at 10 ms, and the adaptive ones
        // (error control at the default tolerance through the stops and the limits) at every
        // step size.
        for (k, run) in finals.iter().enumerate().skip(2) {
            let dq = max_diff(&finals[0][..6], &run[..6]);
            let dp = max_diff(&finals[0][IP1..IE], &run[IP1..IE]);
            println!("run {k} against the fixed 0.1 ms one: {dq:e} in q, q_dot; {dp:e} in P");
            assert!(dq < 1e-4 && dp < 1e4, "run {k}: {dq} {dp}");
        }
    }

    /// With commands sampled and held at each communication point (a multi-sine on every
    /// valve), the trajectory converges as the step shrinks: the h/2-vs-h/4 difference is
    /// clearly smaller than h-vs-h/2 (first order in h: the hold error halves).
    #[test]
    fn converges_as_the_communication_step_shrinks() {
        let run = |h: f64| -> Vec<f64> {
            let mut r = Run::new(|_| {});
            let n = (0.3_f64 / h).round() as usize;
            let every = (4e-3_f64 / h).round() as usize;
            let mut out = Vec::new();
            for k in 0..n {
                let t = k as f64 * h;
                let w = 2.0 * core::f64::consts::PI;
                let s = (w * 3.0 * t).sin();
                let c = (w * 5.0 * t).cos();
                r.set_u([0.15 * s, -0.3, -0.2 * c, 0.2 * s, 0.2 * s, -0.2 * c]);
                r.step(h);
                if (k + 1) % every == 0 {
                    out.extend(r.q());
                }
            }
            out
        };
        let h = 4e-3;
        let (a, b, c) = (run(h), run(h / 2.0), run(h / 4.0));
        assert_eq!(a.len(), 3 * 75);
        let (d1, d2) = (max_diff(&a, &b), max_diff(&b, &c));
        println!("q differences: d(h, h/2) = {d1:e} rad, d(h/2, h/4) = {d2:e} rad");
        assert!(
            d1 > 0.0 && d2 < 0.7 * d1,
            "d(h, h/2) = {d1}, d(h/2, h/4) = {d2}"
        );
    }

    /// A clone taken mid-run (what fmi2GetFMUstate stores) and its serialised copy (the layer's
    /// versioned postcard format of fmi2SerializeFMUstate) continue bit for bit.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let mut r = Run::new(|v| v.set_boolean(V::disturbance_on, true));
        r.set_u([0.3, -0.5, 0.2, -0.4, -0.3, 0.3]);
        for _ in 0..30 {
            r.step(1e-3);
        }
        let guid = "excavator000-test";
        let saved = (r.model.clone(), r.values.clone(), r.t);
        let bytes = fmu_core::state::encode(&saved, guid, 1).unwrap();
        for _ in 0..30 {
            r.step(1e-3);
        }
        let mut s = Run::new(|_| {});
        let restored: (Excavator000, Values<V>, f64) =
            fmu_core::state::decode(&bytes, guid, 1).unwrap();
        assert_eq!(restored, saved);
        (s.model, s.values, s.t) = restored;
        for _ in 0..30 {
            s.step(1e-3);
        }
        assert_eq!(s.model.state(), r.model.state());
        assert_eq!(s.values, r.values);
        // The clone alone, too.
        let mut c = Run::new(|_| {});
        (c.model, c.values, c.t) = saved;
        for _ in 0..30 {
            c.step(1e-3);
        }
        assert_eq!(c.model.state(), r.model.state());
    }

    /// The valve opening lags the command by a first-order τ_v: 63 % after one time constant.
    #[test]
    fn valve_lag_is_first_order() {
        let mut r = Run::new(|_| {});
        r.set_u([0.5, 0.0, 0.0, 0.0, 0.0, -0.8]);
        for _ in 0..20 {
            r.step(1e-3);
        }
        let e1 = 1.0 - (-1.0f64).exp();
        assert!((r.values.real(V::s1_boom) - 0.5 * e1).abs() < 1e-9);
        assert!((r.values.real(V::s2_bucket) + 0.8 * e1).abs() < 1e-9);
    }

    /// The pump's energy is the integral of p_s·Q_supply (a trapezoid over the outputs agrees),
    /// and it exceeds the mechanical energy the boom gains: lifting costs more than the work
    /// done on the arm (the meter-in and meter-out throttling).
    #[test]
    fn pump_energy_balances() {
        let mut r = Run::new(|_| {});
        let e_mech0 = r.values.real(V::e_mech);
        r.set_u([0.4, -0.6, 0.0, 0.0, 0.0, 0.0]);
        let ps = r.values.real(V::p_supply);
        let mut trapezoid = 0.0;
        let mut q_prev = r.values.real(V::q_supply);
        for _ in 0..400 {
            r.step(1e-3);
            let q = r.values.real(V::q_supply);
            trapezoid += 0.5 * (q + q_prev) * ps * 1e-3;
            q_prev = q;
        }
        let e_pump = r.values.real(V::e_pump);
        let gain = r.values.real(V::e_mech) - e_mech0;
        println!("pump {e_pump} J, trapezoid {trapezoid} J, mechanical gain {gain} J");
        assert!((e_pump - trapezoid).abs() < 0.01 * e_pump);
        assert!(gain > 0.0 && e_pump > gain, "{e_pump} {gain}");
        assert!(r.values.real(V::q_boom) > 29.0 * DEG + 0.01);
    }

    /// Eq. (56): with `unmodelled_on` the true plant is 5 % heavier than the nominal one: the
    /// holding forces grow by 1.05, the unmodelled torque at rest is N2 = −0.05 G (the nominal
    /// model's gravity), a closed chamber is 5 % stiffer (D1 = 0.05 A1 ẋ), and the equilibrium
    /// start still rests.
    #[test]
    fn unmodelled_dynamics_scale_the_true_plant() {
        let nominal = Run::new(|_| {});
        let mut r = Run::new(|v| v.set_boolean(V::unmodelled_on, true));
        let p = Params::read(&r.values);
        let pose = p.arm.pose(&Params::q(&r.model.x));
        let g = p.arm.gravity_torques(&pose);
        for (i, (f, n2)) in [
            (V::f_boom, V::n2_boom),
            (V::f_stick, V::n2_stick),
            (V::f_bucket, V::n2_bucket),
        ]
        .into_iter()
        .enumerate()
        {
            let ratio = r.values.real(f) / nominal.values.real(f);
            assert!((ratio - 1.05).abs() < 1e-12, "{ratio}");
            assert!(
                (r.values.real(n2) + 0.05 * g[i]).abs() < 1e-9 * g[i].abs(),
                "{i}"
            );
        }
        let mut x = r.model.x;
        x[IQD] = 0.01;
        let e = p.eval(0.0, &x, &[0.0; 6]).unwrap();
        let e0 = nominal_eval(&nominal, &x);
        assert!((e.dx[IP1] / e0.dx[IP1] - 1.05).abs() < 1e-12);
        assert!((e.dq1[0] - 0.05 * 8.6e-3 * e.x_dot[0]).abs() < 1e-15);
        let q0 = r.q();
        for _ in 0..10 {
            r.step(1e-2);
        }
        assert!(max_diff(&r.q(), &q0) < 1e-9);
    }

    fn nominal_eval(r: &Run, x: &[f64; NX]) -> Eval {
        Params::read(&r.values).eval(0.0, x, &[0.0; 6]).unwrap()
    }

    /// Eq. (57): a boom disturbance torque d11 = A sin ωt, quasi-static (ω = 2 rad/s against
    /// the boom's 13.4 rad/s oil-column mode) and with the valves closed, is taken by the oil
    /// spring: at ωt = π/2 the boom cylinder has moved by d11/(J1 k_h) (2e4 N·m / (0.604 m ·
    /// 3.17e7 N/m) = 1.04 mm), and the outputs report d1 = A sin ωt (d2 is switched off here).
    #[test]
    fn disturbance_torque_is_taken_by_the_oil_spring() {
        let mut r = Run::new(|v| {
            v.set_boolean(V::disturbance_on, true);
            v.set_real(V::dist_omega, 2.0);
            for var in [
                V::d1_amp_stick,
                V::d1_amp_bucket,
                V::d2_amp_boom,
                V::d2_amp_stick,
                V::d2_amp_bucket,
            ] {
                v.set_real(var, 0.0);
            }
            for var in [V::b_cyl_boom, V::b_cyl_stick, V::b_cyl_bucket] {
                v.set_real(var, 2e6);
            }
        });
        let p = Params::read(&r.values);
        let x0 = r.values.real(V::x_boom);
        let j1 = r.values.real(V::jac_boom);
        let hand = 2e4 / (j1 * p.cyl[0].stiffness(p.beta, x0));
        assert!((hand - 1.04e-3).abs() < 0.01e-3, "{hand}");
        let n = (core::f64::consts::FRAC_PI_4 / 1e-3).round() as usize;
        for _ in 0..n {
            r.step(1e-3);
        }
        let dx = r.values.real(V::x_boom) - x0;
        println!("boom cylinder moved {dx} m, hand {hand} m");
        assert!((dx - hand).abs() < 0.05 * hand, "{dx} vs {hand}");
        assert!((r.values.real(V::d1_boom) - 2e4 * (2.0 * r.t).sin()).abs() < 1e-6);
        assert_eq!(r.values.real(V::d2_boom), 0.0);
    }

    #[test]
    fn inconsistent_parameters_are_refused() {
        let mut v = Values::<V>::start();
        assert!(Excavator000::validate(&v).is_ok());
        v.set_real(V::p_supply, 40e6);
        assert!(Excavator000::validate(&v).unwrap_err().contains("p_supply"));
        let mut v = Values::<V>::start();
        v.set_real(V::a2_stick, 9e-3);
        assert!(Excavator000::validate(&v).unwrap_err().contains("a2_stick"));
        // A start pose beyond a cylinder's stroke.
        let mut v = Values::<V>::start();
        v.set_real(V::q_start_boom, 70.0 * DEG);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Excavator000::instantiate(&v, &mut ctx).unwrap();
        let e = m.initialize(&mut v, &mut ctx).unwrap_err();
        assert!(e.contains("boom cylinder"), "{e}");
        // A load the relief pressure cannot hold.
        let mut v = Values::<V>::start();
        v.set_real(V::m_stick, 2e4);
        let mut m = Excavator000::instantiate(&v, &mut ctx).unwrap();
        let e = m.initialize(&mut v, &mut ctx).unwrap_err();
        assert!(e.contains("holding the boom"), "{e}");
    }

    #[test]
    fn bad_step_is_discarded_not_panicking() {
        let mut r = Run::new(|_| {});
        let mut ctx = Ctx::new(None, 0.0, &mut r.events);
        let before = r.model.clone();
        let e = r
            .model
            .step(&mut r.values, 0.0, -1.0, &mut ctx)
            .unwrap_err();
        assert!(matches!(e, StepError::Discard(_)));
        assert_eq!(r.model, before);
    }
}
#[cfg(test)]
mod adaptive_substeps {
    use super::*;
    use fmu_core::testing::Run;

    /// 3 s of valve commands swinging at 2 rad/s through the valve lag, at 1 ms: the
    /// adaptive sub-steps at the default tolerance follow the fixed ones within 1e-6 rad on
    /// every joint with at most a fifth of the sub-steps (about one per communication step
    /// against 16-18); restoring a copy taken halfway, step-size memory included, continues
    /// bit for bit.
    #[test]
    fn adaptive_sub_steps_follow_the_fixed_ones_with_fewer_steps_and_restore_exactly() {
        let drive = |r: &mut Run<Excavator000>, from: usize, to: usize| {
            let mut n = 0i64;
            let mut q = Vec::new();
            for k in from..to {
                let a = 0.3 * (2.0 * k as f64 * 1e-3).sin();
                for (i, v) in U_IN.iter().enumerate() {
                    r.values.set_real(*v, if i % 2 == 0 { a } else { -a });
                }
                r.step(1e-3);
                n += i64::from(r.values.integer(V::n_substeps));
                q.push([V::q_boom, V::q_stick, V::q_bucket].map(|v| r.values.real(v)));
            }
            (n, q)
        };
        let new = |adaptive: bool| {
            Run::<Excavator000>::new(|v| {
                v.set_boolean(V::adaptive, adaptive);
                v.set_real(V::tau_valve, 0.02);
            })
        };
        let (n_fixed, q_fixed) = drive(&mut new(false), 0, 3000);
        let mut r = new(true);
        let (n1, mut q) = drive(&mut r, 0, 1500);
        assert!(r.model.memory.next > 0.0, "{:?}", r.model.memory);
        let (model, values, t) = (r.model.clone(), r.values.clone(), r.t);
        let (n2, rest) = drive(&mut r, 1500, 3000);
        q.extend(rest.iter().copied());
        let worst = q
            .iter()
            .zip(&q_fixed)
            .flat_map(|(a, b)| (0..3).map(move |i| (a[i] - b[i]).abs()))
            .fold(0.0, f64::max);
        println!(
            "sub-steps {} against {n_fixed}, worst |dq| {worst:e} rad",
            n1 + n2
        );
        assert!(worst < 1e-6, "{worst}");
        assert!(5 * (n1 + n2) <= n_fixed, "{} against {n_fixed}", n1 + n2);
        // A serialised copy continues exactly: the memory is part of the state.
        let bytes = serde_json::to_vec(&model).unwrap();
        let mut copy = Run::<Excavator000>::new(|_| {});
        copy.model = serde_json::from_slice(&bytes).unwrap();
        (copy.values, copy.t) = (values, t);
        let (n3, replay) = drive(&mut copy, 1500, 3000);
        assert_eq!(n3, n2);
        assert_eq!(replay, rest);
    }
}
