//! Seed 004: a differential cylinder driven by a symmetric four-way servo valve through lossy
//! lines, "A neural network-based inversion method of a feedback linearization controller
//! applied to a hydraulic actuator", eqs. (1)-(5) with Table 1, plus the 200 mm stroke with end
//! stops and the oil temperature as an input.
//!
//! State `x = [y, ẏ, p1, p2, x_v, ẋ_v]`: the paper's position, velocity and chamber pressures,
//! plus the spool position `x_v` (in volts of command) of an optional second-order valve and its
//! rate (the paper's valve is ideal, `x_v = u`: the default `f_valve = 0`).
//!
//! ```text
//! (1)  M ÿ + F_A = F_H − F_D + F_stop        F_H = p1 A1 − p2 A2
//! (4)  F_A = B ẏ
//! (2)  ṗ1 =  β/(V10 + A1 y) (Q1 − A1 ẏ)       (+ anti-cavitation inflow below p_cav)
//! (3)  ṗ2 = −β/(V20 − A2 y) (Q2 − A2 ẏ)       (+ anti-cavitation inflow below p_cav)
//! (5)  u ≥ 0:  Q1 = K_v1 u sqrt(p_s − p1 − l1),   Q2 = K_v2 u sqrt(p2 − l4)
//!      u < 0:  Q1 = K_v1 u sqrt(p1 − l3),         Q2 = K_v2 u sqrt(p_s − p2 − l2)
//!      l1 = R1 |Q1|, l2 = R2 |Q2|, l3 = R3 |Q1|, l4 = R4 |Q2|   (Table 1: l_i = R_i Q)
//! ```
//!
//! Sign of the flows (eq. (5)): `Q1` is the flow into chamber 1, `Q2` the flow out of chamber 2;
//! both are positive when the piston extends (u > 0, y increasing).
//!
//! **Line losses.** Table 1 gives l1..l4 as linear in the flow: resistances in series with each
//! valve edge, which take part of the edge's pressure drop. With `|Q|` the loss always opposes
//! the flow (`docs/modeling.md#seed-004-line-losses`: with `Q` itself, l3 and l4 would change
//! sign on retraction). The flow equation is then implicit in `Q`; it is solved in closed form by
//! `hydraulics::orifice_line_flow` (`Q = 2aΔp / (aR + sqrt(a²R² + 4Δp))`, `a = K_v|u|`), the
//! exact solution of `Q = a sqrt(Δp − R|Q|)`, regularised like every orifice of the project at a
//! zero pressure drop and signed so that the flow reverses when the drop does.
//!
//! **Position origin.** `y` is measured from mid-stroke: Table 1 puts `y0 = 0.1 m` "(center)"
//! and Table 9 normalises `y` over ±0.1 m. `V10 − A1·0.1 m = V20 − A2·0.1 m = 75.36 cm³`: the two
//! chambers' dead volumes (lines plus the chamber at its end) come out equal, which is what
//! reading V10 and V20 as the volumes at mid-stroke predicts. Stroke 200 mm: end stops at ±0.1 m.
//!
//! **Temperature** (input `t_oil`; Table 1 is taken to hold at `t_ref` = 30 °C, the validation
//! temperature of Table 3 and the middle of the paper's 20-40 °C tests). The paper gives no
//! temperature law ("Variations in the hydraulic fluid temperature affect strongly all the
//! parameters listed in Table 1 [35]"), so each affected parameter follows a published model of
//! a mineral oil (`hydraulics::oil`):
//! - oil: ISO VG 46 (the grade the power units of such rigs are usually filled with; the paper
//!   does not name its oil): ν from the ASTM D341 Walther equation through 46 mm²/s at 40 °C
//!   (ISO 3448) and 6.8 mm²/s at 100 °C (an HLP 46 of viscosity index ≈ 100): 134 mm²/s at 20 °C,
//!   75 at 30 °C, 37 at 45 °C; density with a cubical expansion of 7e-4 1/K;
//! - bulk modulus `β(T) = β exp(−c_β (T − t_ref))`, c_β = 5e-3 1/K (about −0.5 %/K, the slope
//!   of mineral oils' bulk modulus near room temperature in the fluid handbooks);
//! - valve gains `K_v(T) = K_v sqrt(ρ(t_ref)/ρ(T)) (1 + c_kv (T − t_ref))`: the turbulent orifice
//!   law `Q = C_d A sqrt(2Δp/ρ)` with a constant discharge coefficient (Merritt, *Hydraulic
//!   Control Systems*, 1967, ch. 3) gives the density factor (+0.35 %/10 K); the laminar drop of
//!   C_d at very small openings is not modelled, `c_kv` (default 0) adds a linear term for a
//!   measured valve;
//! - viscous friction `B(T) = B (μ(T)/μ(t_ref))^n_friction`, n_friction = 0.5: the friction of
//!   a lubricated reciprocating seal is the shear of its oil film, `μ u / h`, and the film of
//!   such a seal grows as `h ∝ sqrt(μ u)` (Blok's inverse hydrodynamic theory of reciprocating
//!   seals, as used by Müller & Nau, *Fluid Sealing Technology*, 1998), so the viscous force
//!   scales with `sqrt(μ)`: ×1.33 at 20 °C, ×0.78 at 40 °C;
//! - line resistances `R_i(T) = R_i (μ(T)/μ(t_ref))^n_line`, n_line = 0: Table 1 calls l1..l4 the
//!   losses of the line couplers. A laminar hose (Hagen-Poiseuille) would have n_line = 1, but
//!   then the full-command retraction speed at 20 °C would fall to 0.049 m/s, below the 0.06 m/s
//!   of the paper's sine, which the rig tracked at 20 °C with errors of a few tenths of a
//!   millimetre (Table 8): the paper's own measurements exclude a strongly viscous loss, so the
//!   couplers are taken as viscosity-independent minor losses. `n_line` is a parameter.
//!
//! **The rig's unmodelled effects** (Sec. 3.2; all off by default, so the default plant is
//! eqs. (1)-(5) as printed; the rig condition of docs/conditions.md switches them on with the
//! values of [`rig`]):
//! - (a) command-dependent valve gain and (a) dead zone ("landings slightly wider than the
//!   orifices"; "the relation between the voltage input applied to the valve and its
//!   corresponding orifice areas can be rather specific for each given valve"; Fig. 3: the gain
//!   is "highly variable, especially for smaller inputs"): the orifices see the opening
//!   `x_eff(x) = sign(x) k± a (1 + κ± min(a, u_rise))` with `a = max(|x| − u_dz, 0)` (V), i.e.
//!   a dead zone `u_dz` and a secant gain `k±` that rises by `κ±` per volt up to `u_rise`, each
//!   for the extending (+) and retracting (−) spool edges. Units: `u_dz`, `u_rise` in V,
//!   `kv_pos`, `kv_neg` in 1, `kv_rise_pos`, `kv_rise_neg` in 1/V.
//! - (c) internal valve leakage ("significant in common-quality equipment"): each chamber is
//!   connected to supply and to tank through the closed lands, laminar, `Q_leak,i = c_leak
//!   ((p_s − p_i) − (p_i − p_t))` into chamber i (m³/s; c_leak in m³/(s·Pa), 0..1e-10).
//! - friction (Sec. 2: F_D stands for "a generic disturbance force such as dry friction";
//!   Sec. 7 names dry friction as not addressed): Coulomb with a Stribeck peak, on top of
//!   eq. (4)'s viscous `B ẏ`: `F_fr = F_C (1 + (k_brk − 1) exp(−(ẏ/v_s)²)) tanh(ẏ/v_reg)`
//!   (N; F_C 0..1e5 N, k_brk 1..5, v_s and v_reg in m/s).
//! - Sec. 3.2 (b) (line losses uncertain) and (d) (temperature) are the existing `r1..r4`
//!   and the oil model; the bulk modulus `beta` and the valve gains `k_v1`, `k_v2` are
//!   parameters of the plant only: the controllers keep their own nominal copies.
//!
//! The rig values ([`rig`]) were fixed before any controller was run on them. The valve curve
//! is calibrated against the paper's appendix network Ω, which the paper trained on its rig:
//! fitted (least squares of log(Ω b_rig)) so that Ω comes out as the rig plant's inverse
//! `1/b` within the paper's own δ = ±25 % (eq. (28)) on states of steady motion, 20-40 °C;
//! 90 % of those states are inside (the nominal valve: 59 %), the rest are retraction at 20
//! and 40 °C, mostly fast, where the network's temperature dependence is beyond the plant's
//! oil model
//! (the test `rig_valve_against_the_paper_network` of `fmu_controller::cyl004_fl`). Friction
//! and leakage are engineering estimates (docs/conditions.md); the paper gives no figures.
//!
//! Numbers derived from the defaults (tested below):
//! - hydraulic natural frequency at mid-stroke `ω_h = sqrt(β/M (A1²/V10 + A2²/V20))` = 415 rad/s
//!   (66 Hz), `docs/modeling.md#seed-004-speeds-and-natural-frequency`;
//! - full-command steady speeds (30 °C) 0.125 m/s extending and 0.079 m/s retracting, against
//!   0.49/0.27 m/s without the line losses; with the valve wide open the lines alone allow
//!   0.127/0.081 m/s. The lines and B act as a linear damper of 19.3 kN·s/m (extending) and
//!   14.7 kN·s/m (retracting) against the stall forces A1 p_s = 2455 N and A2 p_s = 1185 N.
//!
//! # Work per communication step
//!
//! One `fmi2DoStep` takes at most `hydraulics::MAX_SUBSTEPS` = 10^6 RK4 sub-steps (about a
//! second of work), each of the sub-step actually taken (`max_substep`, shorter when the
//! stiffest mode asks for it). With the default `max_substep = 2e-5 s` the largest step is
//! therefore 20 s, or less. A longer step is refused with `fmi2Discard` and a message that
//! names the largest step accepted at that state; the instance keeps its state at `t`, so the
//! master can retry with shorter steps.

use crate::substeps::Numerics;
use crate::units::{M2_PER_S, PA_S_PER_M3, PER_K, PER_V};
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use hydraulics::friction::Stribeck;
use hydraulics::oil::{self, ZERO_CELSIUS};
use hydraulics::{advance, dead_zone, orifice_line_flow, saturate, StepMemory};
use serde::{Deserialize, Serialize};

/// Rated valve command (V): the 4WRPEH 6 takes ±10 V, and K_v is defined over that range.
pub const U_RATED: f64 = 10.0;

/// The valve gain of Table 1, `sqrt(2)·15.11e-9 m3/(s.V.Pa0.5)`: 24 L/min per control edge at
/// 35 bar and 10 V, the 4WRPEH 6 "24 L/min" rating (`docs/modeling.md#seed-004-table-1-readings`).
pub const K_V_TABLE1: f64 = core::f64::consts::SQRT_2 * 15.11e-9;

/// Rest pressures for a slow extension from rest (Pa): with the valve just opened, the flows
/// `Q1 = K sqrt(p_s − p1)` and `Q2 = K sqrt(p2)` must be in the ratio A1/A2 of the piston's
/// displacements while F_H = 0, which gives `p1 = p_s / (1 + (A1/A2)³)` and `p2 = p1 A1/A2`
/// (0.505 and 1.047 MPa for Table 1). The defaults of `p1_start`/`p2_start`.
pub const P1_REST: f64 = 5.0546e5;
/// See [`P1_REST`].
pub const P2_REST: f64 = 1.04718e6;

/// 30 °C in K: the reference temperature of the Table 1 values.
pub const T_REF: f64 = ZERO_CELSIUS + 30.0;
/// The declared range of the oil-temperature input `t_oil` (K): 10..70 °C.
pub const T_OIL_MIN: f64 = ZERO_CELSIUS + 10.0;
/// See [`T_OIL_MIN`].
pub const T_OIL_MAX: f64 = ZERO_CELSIUS + 70.0;

/// The rig condition's values of the unmodelled effects (docs/conditions.md): the centres of
/// the ranges the `cyl004_*_rig` families draw. Fixed before any controller ran on them.
pub mod rig {
    /// Dead zone half-width (V), 0.1 % of the rated command: the network does not resolve a
    /// dead zone below 0.02 V (the fit is 89-90 % inside either way), so the middle of that.
    pub const U_DZ: f64 = 0.01;
    /// Secant gain of the extending edges at the dead zone's end (1), fitted to the network.
    pub const KV_POS: f64 = 0.90;
    /// Its rise per volt of command, up to [`U_RISE`] (1/V), fitted to the network.
    pub const KV_RISE_POS: f64 = 0.71;
    /// Secant gain of the retracting edges (1), fitted to the network (no rise: its fit is 0).
    pub const KV_NEG: f64 = 1.38;
    /// Command (beyond the dead zone) up to which the gain rises (V): the fit's states reach
    /// 1.4 V extending; held above so that a full command is not over-rated.
    pub const U_RISE: f64 = 2.0;
    /// Internal leakage conductance per land (m³/(s·Pa)): 60 cm³/min from supply to tank
    /// through the centred spool at 5 MPa (2 c p_s), an estimate for "common-quality
    /// equipment" (Sec. 3.2 c gives no figure).
    pub const C_LEAK: f64 = 1e-13;
    /// Coulomb seal friction (N): about 1 % of the stall force A1 p_s = 2455 N (the ratio of
    /// Simscape excavator example's cylinder friction, 1e-4 N/Pa on about 1e-2 m²; docs/modeling.md,
    /// "Rig effects").
    pub const F_COULOMB: f64 = 25.0;
    /// Breakaway ratio and Stribeck velocity (k_brk 1.2, v_s 0.01 m/s; docs/modeling.md, "Rig
    /// effects").
    pub const K_BREAKAWAY: f64 = 1.2;
    /// See [`K_BREAKAWAY`].
    pub const V_STRIBECK: f64 = 0.01;
}

/// Parameter sets whose stiffest mode is beyond this rate (1/s) are refused at initialisation:
/// a fixed-step RK4 would need more than 1e5 sub-steps per 1 ms communication step (the same
/// guard as the seed-002 plant's). No hydraulic cylinder has a mode near 16 MHz; such a set is
/// a combination of extremes (a gram of mass on a stiff stop, a drop of oil behind a big valve).
pub const MAX_STIFFEST_RATE: f64 = 1e8;

variables! {
    /// Variables of the seed-004 cylinder plant.
    pub enum V {
        // ----- inputs --------------------------------------------------------------------
        /// Servo-valve command voltage u (V), +/-10 V rated (valve input E1).
        u = Var::real(0.0).input().unit(&units::V).range(-U_RATED, U_RATED),
        // Table 9 normalises the temperature over 10-70 °C: the range the paper's model covers.
        /// Oil temperature T (K, display degC), held over each communication step.
        t_oil = Var::real(T_REF).input().unit(&units::K).range(T_OIL_MIN, T_OIL_MAX),
        /// Disturbance force F_D of eq. (1) (N), positive against +y (the paper's sign).
        f_d = Var::real(0.0).input().unit(&units::N),

        // ----- outputs -------------------------------------------------------------------
        /// Piston position y from mid-stroke (m), +y = extending.
        y = Var::REAL.output().unit(&units::M).nominal(0.1),
        /// Piston velocity dy/dt (m/s).
        y_dot = Var::REAL.output().unit(&units::M_PER_S).nominal(0.1),
        /// Pressure p1 of chamber 1, the cap side (Pa).
        p1 = Var::REAL.output().unit(&units::PA).nominal(1e6),
        /// Pressure p2 of chamber 2, the rod side (Pa).
        p2 = Var::REAL.output().unit(&units::PA).nominal(1e6),
        /// Hydraulic force F_H = p1 A1 - p2 A2 (N).
        f_h = Var::REAL.output().unit(&units::N).nominal(1e3),
        /// Valve flow Q1 into chamber 1 (m3/s), eq. (5).
        q1 = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Valve flow Q2 out of chamber 2 (m3/s), eq. (5).
        q2 = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Measured oil temperature (K): the tank sensor S4, equal to the input t_oil.
        temperature = Var::REAL.output().unit(&units::K).nominal(300.0),

        // ----- locals: the temperature-dependent parameters in force ------------------------
        /// Spool position in volts of command x_v (V); equals u with the static valve.
        x_valve = Var::REAL.local().unit(&units::V),
        /// Bulk modulus at the current oil temperature (Pa).
        beta_eff = Var::REAL.local().unit(&units::PA),
        /// Viscous friction coefficient at the current oil temperature (N.s/m).
        b_eff = Var::REAL.local().unit(&units::N_S_PER_M),
        /// Valve gain K_v1 at the current oil temperature (m3/(s.V.Pa0.5)).
        k_v1_eff = Var::REAL.local().unit(&units::ORIFICE_GAIN_PER_V),
        /// Kinematic viscosity of the oil at the current temperature (m2/s).
        nu_oil = Var::REAL.local().unit(&M2_PER_S),

        // ----- parameters: Table 1 (at t_ref) ------------------------------------------------
        // Table 1: M = 14.54 kg (direct measurement).
        /// Total moving mass M (kg).
        m = Var::real(14.54).parameter().unit(&units::KG).range(1e-3, 1e5),
        // Table 1: A1 = 4.91e-4 m2 (a 25 mm bore: pi/4 0.025^2 = 4.909e-4).
        /// Piston area A1, chamber 1 (m2).
        a1 = Var::real(4.91e-4).parameter().unit(&units::M2).range(1e-7, 1.0),
        // Table 1: A2 = 2.37e-4 m2 (25/18 mm: 4.909e-4 - 2.545e-4 = 2.364e-4).
        /// Annulus area A2, chamber 2 (m2).
        a2 = Var::real(2.37e-4).parameter().unit(&units::M2).range(1e-7, 1.0),
        // Table 1: V10 = 1.2446e-4 m3 (direct measurement), volume of side 1 at y = 0.
        /// Volume of chamber 1 and its line at mid-stroke V10 (m3).
        v10 = Var::real(1.2446e-4).parameter().unit(&units::M3).range(1e-8, 1.0),
        // Table 1: V20 = 9.906e-5 m3, volume of side 2 at y = 0.
        /// Volume of chamber 2 and its line at mid-stroke V20 (m3).
        v20 = Var::real(9.906e-5).parameter().unit(&units::M3).range(1e-8, 1.0),
        // Table 1: K_v1 = K_v2 = sqrt(2)*15.11e-9 (manufacturer catalogue).
        /// Valve flow gain of the edges of port 1, K_v1 (m3/(s.V.Pa0.5)) at t_ref.
        k_v1 = Var::real(K_V_TABLE1).parameter().unit(&units::ORIFICE_GAIN_PER_V).range(0.0, 1e-4),
        /// Valve flow gain of the edges of port 2, K_v2 (m3/(s.V.Pa0.5)) at t_ref.
        k_v2 = Var::real(K_V_TABLE1).parameter().unit(&units::ORIFICE_GAIN_PER_V).range(0.0, 1e-4),
        // Table 1: l1 = 5.68e10 Q1 Pa ("interactive simulation").
        /// Line resistance R1 of l1, supply to chamber 1 (Pa.s/m3) at t_ref.
        r1 = Var::real(5.68e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        // Table 1: l2 = 4.35e10 Q2 Pa.
        /// Line resistance R2 of l2, supply to chamber 2 (Pa.s/m3) at t_ref.
        r2 = Var::real(4.35e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        // Table 1: l3 = 3.59e10 Q1 Pa.
        /// Line resistance R3 of l3, chamber 1 to tank (Pa.s/m3) at t_ref.
        r3 = Var::real(3.59e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        // Table 1: l4 = 3.59e10 Q2 Pa.
        /// Line resistance R4 of l4, chamber 2 to tank (Pa.s/m3) at t_ref.
        r4 = Var::real(3.59e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        // Table 1: beta = 1e9 N/m2 ("typical value").
        /// Effective bulk modulus beta at t_ref (Pa).
        beta = Var::real(1e9).parameter().unit(&units::PA).range(1e7, 1e10),
        // Table 1 prints "O_s = 50e5 Pa, input choice": the supply pressure p_s (a typo).
        /// Supply pressure p_s (Pa).
        p_s = Var::real(5e6).parameter().unit(&units::PA).range(1e4, 1e8),
        // Not in Table 1; eq. (5) drains to 0 Pa (sqrt(p1 - l3)).
        /// Tank (return) pressure p_t (Pa).
        p_t = Var::real(0.0).parameter().unit(&units::PA).range(0.0, 1e7),
        // Table 1: B = 3600 N.s/m ("experimental measurement").
        /// Viscous friction coefficient B at t_ref (N.s/m).
        b_visc = Var::real(3600.0).parameter().unit(&units::N_S_PER_M).range(0.0, 1e7),

        // ----- parameters: temperature model -------------------------------------------------
        // 30 °C: see the module documentation.
        /// Reference temperature t_ref at which the Table 1 values hold (K).
        t_ref = Var::real(T_REF).parameter().unit(&units::K).range(ZERO_CELSIUS - 40.0, ZERO_CELSIUS + 150.0),
        // ISO 3448 VG 46: 46 mm2/s at 40 °C by definition of the grade.
        /// Kinematic viscosity of the oil at 40 °C (m2/s).
        nu_40 = Var::real(46e-6).parameter().unit(&M2_PER_S).range(2e-6, 1e-3),
        // HLP 46 of viscosity index about 100: 6.8 mm2/s at 100 °C.
        /// Kinematic viscosity of the oil at 100 °C (m2/s).
        nu_100 = Var::real(6.8e-6).parameter().unit(&M2_PER_S).range(2e-6, 1e-3),
        // Mineral oils: 6.5e-4 to 7.5e-4 1/K.
        /// Cubical thermal expansion coefficient of the oil (1/K).
        alpha_oil = Var::real(7e-4).parameter().unit(&PER_K).range(0.0, 1e-2),
        // About -0.5 %/K (see the module documentation).
        /// Relative decrease of the bulk modulus per kelvin c_beta (1/K).
        c_beta = Var::real(5e-3).parameter().unit(&PER_K).range(0.0, 0.1),
        // 0: the orifice law's density factor only. Range +/-1 %/K, i.e. up to a factor 2
        // over 100 K.
        /// Extra linear temperature coefficient of the valve gains c_kv (1/K).
        c_kv = Var::real(0.0).parameter().unit(&PER_K).range(-0.01, 0.01),
        // 0.5: seal film friction ~ sqrt(viscosity) (module documentation); 0 = constant B.
        /// Exponent of the dynamic-viscosity ratio in B(T) (1).
        n_friction = Var::real(0.5).parameter().unit(&units::ONE).range(0.0, 2.0),
        // 0: coupler losses independent of viscosity (module documentation); 1 = laminar hose.
        /// Exponent of the dynamic-viscosity ratio in the line resistances R_i(T) (1).
        n_line = Var::real(0.0).parameter().unit(&units::ONE).range(0.0, 2.0),

        // ----- parameters: valve dynamics, limits, numerics ---------------------------------
        // Eq. (5) has an ideal valve; 60-100 Hz is an estimate for a 4WRPEH 6
        // (docs/modeling.md#seed-004-valve-dynamics-and-temperature). The
        // default is the paper's model; set e.g. 80 Hz / 0.7 to study the valve lag.
        /// Natural frequency of a second-order valve spool f_v (Hz); 0 = ideal valve (eq. (5)).
        f_valve = Var::real(0.0).parameter().unit(&units::HZ).range(0.0, 1e4),
        /// Damping ratio of the second-order valve spool (1).
        zeta_valve = Var::real(0.7).parameter().unit(&units::ONE).range(0.05, 10.0),
        // 0.1 bar: four decades below p_s, so every edge with more than 10 bar across it is the
        // square-root law to 1e-5; the line resistances already bound the slope at zero drop by
        // 1/R (371 1/s in the pressure equation), and with R = 0 this keeps the pole at
        // beta/V * K_v*10 V/sqrt(dp_reg) = 2.8e4 1/s, inside the sub-step.
        /// Orifice regularisation pressure: laminar below about this drop (Pa).
        dp_reg = Var::real(1e4).parameter().unit(&units::PA).range(1.0, 1e6),
        // A chamber cannot go below its vapour/air-release pressure; 0 Pa (absolute 1 bar is
        // the tank's 0 Pa gauge, the model's pressures being gauge like eq. (5)'s).
        /// Cavitation pressure: below it oil is drawn in through g_cav (Pa).
        p_cav = Var::real(0.0).parameter().unit(&units::PA).range(-1e5, 1e6),
        // 1e-9 m3/(s.Pa): the retraction flow A1*0.08 m/s = 3.9e-5 m3/s enters at 0.4 bar below
        // p_cav; its pole beta/V_min * g = 1.3e4 1/s is inside the sub-step.
        /// Anti-cavitation conductance (m3/(s.Pa)).
        g_cav = Var::real(1e-9).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-6),
        // 200 mm stroke (CDT3 ME5, 25/18 x 200) centred on y = 0.
        /// Half stroke: end stops at y = +/-y_stop (m).
        y_stop = Var::real(0.1).parameter().unit(&units::M).range(1e-4, 10.0),
        // 1e8 N/m deflects 25 µm under the stall force A1 p_s and rings at sqrt(k/M) = 2622
        // rad/s (ω dt = 0.05 with the default sub-step). 0 disables the stops.
        /// End-stop contact stiffness (N/m); 0 = no end stops.
        k_stop = Var::real(1e8).parameter().unit(&units::N_PER_M).range(0.0, 1e11),
        // Damping ratio 0.35 at M = 14.54 kg: 2*0.35*sqrt(1e8*14.54). The stop only pushes.
        /// End-stop contact damping (N.s/m).
        d_stop = Var::real(2.67e4).parameter().unit(&units::N_S_PER_M).range(0.0, 1e9),
        /// Initial position (m).
        y_start = Var::real(0.0).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Initial velocity (m/s).
        y_dot_start = Var::real(0.0).parameter().unit(&units::M_PER_S).range(-100.0, 100.0),
        // Slow-extension rest pressures (P1_REST); F_H = 0 at rest.
        /// Initial pressure of chamber 1 (Pa).
        p1_start = Var::real(P1_REST).parameter().unit(&units::PA).range(-1e5, 1e8),
        /// Initial pressure of chamber 2 (Pa).
        p2_start = Var::real(P2_REST).parameter().unit(&units::PA).range(-1e5, 1e8),
        // RK4 needs |λ dt| < 2.78: the stiffest defaults are the cavitation inflow (1.3e4 1/s)
        // and the stop's ω = 2622 rad/s; ω_h = 415-502 rad/s (mid-stroke to end). 2e-5 s puts
        // the worst at λ dt = 0.27 and ω_h dt at 0.01; 25 sub-steps per 0.5 ms step.
        // The sub-step actually taken is at most 1/λ_max, λ_max the plant's stiffest-mode
        // estimate at the current oil temperature (`Plant::stiffest_rate`), so that a larger
        // max_substep or stiffer parameters never leave RK4's stability region; for the
        // defaults 1/λ_max = 29 µs and this cap rules.
        /// Largest internal RK4 sub-step of the fixed mode (s).
        max_substep = Var::real(2e-5).parameter().unit(&units::S).range(1e-8, 1e-3),
        /// Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps.
        adaptive = Var::boolean(false).parameter(),
        /// Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|).
        rel_tol = Var::real(crate::substeps::REL_TOL).parameter().unit(&units::ONE).range(1e-12, 1e-2),

        // ----- parameters: the rig's unmodelled effects (Sec. 3.2 a-c, Sec. 2/7 friction) ----
        // All off by default (the paper's model, eqs. (1)-(5)); docs/conditions.md and the
        // module documentation give the rig values and their sources.
        // Sec. 3.2 (a): overlapped landings give a dead zone near zero command.
        /// Valve dead zone: half-width in command volts, no flow for |x_v| below it (V).
        u_dz = Var::real(0.0).parameter().unit(&units::V).range(0.0, 2.0),
        // Sec. 3.2 (a), Fig. 3: the gain depends on the command and on the spool edge.
        /// Secant gain of the opening for extending commands, at the dead zone's end (1).
        kv_pos = Var::real(1.0).parameter().unit(&units::ONE).range(0.2, 5.0),
        /// Secant gain of the opening for retracting commands, at the dead zone's end (1).
        kv_neg = Var::real(1.0).parameter().unit(&units::ONE).range(0.2, 5.0),
        /// Rise of the extending secant gain per volt beyond the dead zone, up to u_rise (1/V).
        kv_rise_pos = Var::real(0.0).parameter().unit(&PER_V).range(0.0, 5.0),
        /// Rise of the retracting secant gain per volt beyond the dead zone, up to u_rise (1/V).
        kv_rise_neg = Var::real(0.0).parameter().unit(&PER_V).range(0.0, 5.0),
        /// Command beyond the dead zone up to which the secant gain rises (V).
        u_rise = Var::real(2.0).parameter().unit(&units::V).range(0.1, 10.0),
        // Sec. 3.2 (c): internal leakage of the valve, laminar, each port to supply and tank.
        /// Internal valve leakage conductance per port and land (m3/(s.Pa)); 0 = none.
        c_leak = Var::real(0.0).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-10),
        // Sec. 2 (F_D "such as dry friction") and Sec. 7 (future work): seal friction.
        /// Coulomb seal friction F_C (N); 0 = none (the paper's F_A = B y' only).
        f_coulomb = Var::real(0.0).parameter().unit(&units::N).range(0.0, 1e5),
        /// Breakaway-to-Coulomb friction ratio of the Stribeck curve (1).
        k_breakaway = Var::real(1.2).parameter().unit(&units::ONE).range(1.0, 5.0),
        /// Stribeck velocity v_s of the breakaway peak (m/s).
        v_stribeck = Var::real(0.01).parameter().unit(&units::M_PER_S).range(1e-5, 1.0),
        /// Velocity of the friction's tanh regularisation at zero speed (m/s).
        v_friction_reg = Var::real(1e-3).parameter().unit(&units::M_PER_S).range(1e-6, 0.1),
    }
}

/// The parameters, read once per call.
#[derive(Debug, Clone, Copy)]
struct Params {
    m: f64,
    a1: f64,
    a2: f64,
    v10: f64,
    v20: f64,
    k_v1: f64,
    k_v2: f64,
    r: [f64; 4],
    beta: f64,
    p_s: f64,
    p_t: f64,
    b: f64,
    t_ref: f64,
    nu_40: f64,
    nu_100: f64,
    alpha: f64,
    c_beta: f64,
    c_kv: f64,
    n_friction: f64,
    n_line: f64,
    f_valve: f64,
    zeta_valve: f64,
    dp_reg: f64,
    p_cav: f64,
    g_cav: f64,
    y_stop: f64,
    k_stop: f64,
    d_stop: f64,
    rig: RigEffects,
}

/// The rig's unmodelled effects (all off by default): the valve's dead zone and command-
/// dependent gain, its internal leakage, and Coulomb/Stribeck seal friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigEffects {
    pub u_dz: f64,
    pub kv_pos: f64,
    pub kv_neg: f64,
    pub kv_rise_pos: f64,
    pub kv_rise_neg: f64,
    pub u_rise: f64,
    pub c_leak: f64,
    /// Seal friction on top of eq. (4)'s viscous B.
    pub friction: Stribeck,
}

impl RigEffects {
    /// Reads the effects' parameters.
    pub fn read(v: &Values<V>) -> RigEffects {
        RigEffects {
            u_dz: v.real(V::u_dz),
            kv_pos: v.real(V::kv_pos),
            kv_neg: v.real(V::kv_neg),
            kv_rise_pos: v.real(V::kv_rise_pos),
            kv_rise_neg: v.real(V::kv_rise_neg),
            u_rise: v.real(V::u_rise),
            c_leak: v.real(V::c_leak),
            friction: Stribeck {
                f_coulomb: v.real(V::f_coulomb),
                k_breakaway: v.real(V::k_breakaway),
                v_stribeck: v.real(V::v_stribeck),
                v_reg: v.real(V::v_friction_reg),
            },
        }
    }

    /// True when the valve curve is the ideal one (`x_eff = x`).
    fn ideal_valve(&self) -> bool {
        self.u_dz == 0.0
            && self.kv_pos == 1.0
            && self.kv_neg == 1.0
            && self.kv_rise_pos == 0.0
            && self.kv_rise_neg == 0.0
    }

    /// The effective valve opening (V of an ideal valve) at spool position `x` (V): zero inside
    /// the dead zone, then `k± a (1 + κ± min(a, u_rise))` with `a = |x| − u_dz`, odd in `x`.
    /// With the defaults exactly `x`.
    pub fn opening(&self, x: f64) -> f64 {
        if self.ideal_valve() {
            return x;
        }
        let a = dead_zone(x, self.u_dz).abs();
        let (k, rise) = if x >= 0.0 {
            (self.kv_pos, self.kv_rise_pos)
        } else {
            (self.kv_neg, self.kv_rise_neg)
        };
        (k * (1.0 + rise * a.min(self.u_rise)) * a).copysign(x)
    }

    /// The largest effective opening over the command range (V): what the stiffness estimate
    /// uses for the steepest orifice. `U_RATED` for the ideal valve.
    pub fn max_opening(&self) -> f64 {
        if self.ideal_valve() {
            return U_RATED;
        }
        self.opening(U_RATED)
            .abs()
            .max(self.opening(-U_RATED).abs())
    }

    /// Internal leakage into chamber `i` at pressure `p` (m³/s): laminar through the closed
    /// lands, `c_leak (p_s − p) − c_leak (p − p_t)`.
    pub fn leak(&self, p: f64, p_s: f64, p_t: f64) -> f64 {
        self.c_leak * ((p_s - p) - (p - p_t))
    }
}

impl Params {
    fn stops(&self) -> crate::stops::Stops {
        crate::stops::Stops {
            k_stop: self.k_stop,
            y_stop: self.y_stop,
        }
    }

    fn read(v: &Values<V>) -> Params {
        Params {
            m: v.real(V::m),
            a1: v.real(V::a1),
            a2: v.real(V::a2),
            v10: v.real(V::v10),
            v20: v.real(V::v20),
            k_v1: v.real(V::k_v1),
            k_v2: v.real(V::k_v2),
            r: [v.real(V::r1), v.real(V::r2), v.real(V::r3), v.real(V::r4)],
            beta: v.real(V::beta),
            p_s: v.real(V::p_s),
            p_t: v.real(V::p_t),
            b: v.real(V::b_visc),
            t_ref: v.real(V::t_ref),
            nu_40: v.real(V::nu_40),
            nu_100: v.real(V::nu_100),
            alpha: v.real(V::alpha_oil),
            c_beta: v.real(V::c_beta),
            c_kv: v.real(V::c_kv),
            n_friction: v.real(V::n_friction),
            n_line: v.real(V::n_line),
            f_valve: v.real(V::f_valve),
            zeta_valve: v.real(V::zeta_valve),
            dp_reg: v.real(V::dp_reg),
            p_cav: v.real(V::p_cav),
            g_cav: v.real(V::g_cav),
            y_stop: v.real(V::y_stop),
            k_stop: v.real(V::k_stop),
            d_stop: v.real(V::d_stop),
            rig: RigEffects::read(v),
        }
    }

    /// Kinematic viscosity (m²/s) at `t` (K).
    fn nu(&self, t: f64) -> f64 {
        oil::walther_viscosity(
            self.nu_40,
            ZERO_CELSIUS + 40.0,
            self.nu_100,
            ZERO_CELSIUS + 100.0,
            t,
        )
    }

    /// The parameters in force at the oil temperature `t` (K).
    fn at(&self, t: f64) -> Hot {
        // ρ(T)/ρ(t_ref) and μ(T)/μ(t_ref) = (ν(T)/ν(t_ref)) (ρ(T)/ρ(t_ref)).
        let rho_ratio = oil::density(1.0, self.t_ref, self.alpha, t);
        let mu_ratio = self.nu(t) / self.nu(self.t_ref) * rho_ratio;
        // Never negative: a steep c_kv far from t_ref would otherwise reverse the valve.
        let k_factor = (1.0 / rho_ratio).sqrt() * (1.0 + self.c_kv * (t - self.t_ref)).max(0.0);
        let line = mu_ratio.powf(self.n_line);
        Hot {
            beta: oil::bulk_modulus(self.beta, self.t_ref, self.c_beta, t),
            b: self.b * mu_ratio.powf(self.n_friction),
            k_v1: self.k_v1 * k_factor,
            k_v2: self.k_v2 * k_factor,
            r: self.r.map(|r| r * line),
            nu: self.nu(t),
        }
    }
}

/// The temperature-dependent parameters at one oil temperature.
#[derive(Debug, Clone, Copy)]
struct Hot {
    beta: f64,
    b: f64,
    k_v1: f64,
    k_v2: f64,
    r: [f64; 4],
    nu: f64,
}

/// One evaluation of the model at a state: everything the derivatives and outputs need.
struct Plant<'a> {
    p: &'a Params,
    hot: Hot,
}

impl Plant<'_> {
    /// Eq. (5) with the line losses: `(Q1 into chamber 1, Q2 out of chamber 2)` (m³/s) at spool
    /// position `x_v` (V).
    fn flows(&self, x_v: f64, p1: f64, p2: f64) -> (f64, f64) {
        let (p, h) = (self.p, &self.hot);
        // The rig's dead zone and command-dependent gain (identity by default).
        let x_v = p.rig.opening(x_v);
        let (a1, a2) = (h.k_v1 * x_v.abs(), h.k_v2 * x_v.abs());
        let [r1, r2, r3, r4] = h.r;
        if x_v >= 0.0 {
            (
                orifice_line_flow(a1, p.p_s - p1, r1, p.dp_reg),
                orifice_line_flow(a2, p2 - p.p_t, r4, p.dp_reg),
            )
        } else {
            (
                -orifice_line_flow(a1, p1 - p.p_t, r3, p.dp_reg),
                -orifice_line_flow(a2, p.p_s - p2, r2, p.dp_reg),
            )
        }
    }

    /// End-stop force (N): a spring-damper beyond ±`y_stop` that only pushes the piston back.
    fn stop_force(&self, y: f64, y_dot: f64) -> f64 {
        let p = self.p;
        let depth = dead_zone(y, p.y_stop);
        if p.k_stop <= 0.0 || depth == 0.0 {
            return 0.0;
        }
        let f = -(p.k_stop * depth + p.d_stop * y_dot);
        if depth > 0.0 {
            f.min(0.0)
        } else {
            f.max(0.0)
        }
    }

    /// Chamber volumes (m³) at `y`; never below a thousandth of the mid-stroke volume, which
    /// only matters far beyond a stop (validate() checks the volumes at the stops).
    fn volumes(&self, y: f64) -> (f64, f64) {
        let p = self.p;
        (
            (p.v10 + p.a1 * y).max(1e-3 * p.v10),
            (p.v20 - p.a2 * y).max(1e-3 * p.v20),
        )
    }

    /// An upper estimate of the plant's stiffest rate |λ| (1/s) from the Jacobian of
    /// [`Plant::derivatives`], at the smallest chamber volumes of the stroke: per chamber
    /// `β/V_min (s_edge + g_cav)` with the steepest edge slope `s = min(K_v U_rated /
    /// sqrt(dp_reg), 1/R)` (the regularised orifice's laminar slope, bounded by its line), the
    /// mass's real rates `(B + d_stop)/M`, the stop's `sqrt(k_stop/M)`, the hydraulic mode
    /// `sqrt(β/M (A1²/V1 + A2²/V2))` and the valve's `ω (ζ + sqrt(ζ² − 1))`; summed, so that no
    /// combination is underestimated.
    fn stiffest_rate(&self) -> f64 {
        let (p, h) = (self.p, &self.hot);
        let (v1, v2) = (
            (p.v10 - p.a1 * p.y_stop).max(1e-3 * p.v10),
            (p.v20 - p.a2 * p.y_stop).max(1e-3 * p.v20),
        );
        let slope = |k: f64, r: f64| {
            let laminar = k * p.rig.max_opening() / p.dp_reg.sqrt();
            if r > 0.0 {
                laminar.min(1.0 / r)
            } else {
                laminar
            }
        };
        let [r1, r2, r3, r4] = h.r;
        let s1 = slope(h.k_v1, r1).max(slope(h.k_v1, r3));
        let s2 = slope(h.k_v2, r2).max(slope(h.k_v2, r4));
        let pressure = h.beta / v1 * (s1 + p.g_cav) + h.beta / v2 * (s2 + p.g_cav);
        let friction = (h.b + p.d_stop) / p.m;
        let stop = (p.k_stop / p.m).sqrt();
        let hydraulic = (h.beta / p.m * (p.a1 * p.a1 / v1 + p.a2 * p.a2 / v2)).sqrt();
        let valve = if p.f_valve > 0.0 {
            let w = 2.0 * core::f64::consts::PI * p.f_valve;
            let z = p.zeta_valve;
            // The spool's poles have magnitude w when underdamped (z < 1) and w (z + sqrt(z^2
            // - 1)) at most when overdamped: RK4's stability depends on the magnitude.
            w * (z + (z * z - 1.0).max(0.0).sqrt()).max(1.0)
        } else {
            0.0
        };
        // Every term is a rate magnitude; |.| keeps a degenerate set (a negative product of
        // extreme parameters) from cancelling another term.
        // The rig's effects (0 when off, so the defaults' sub-step is unchanged): the friction's
        // steepest slope at zero speed over the mass, and the leakage's pressure pole.
        let rig = &p.rig;
        let dry = rig.friction.max_slope() / p.m;
        let leak = 2.0 * rig.c_leak * (h.beta / v1 + h.beta / v2);
        [pressure, friction, stop, hydraulic, valve, dry, leak]
            .iter()
            .map(|x| x.abs())
            .sum()
    }

    fn derivatives(&self, x: &[f64; 6], u: f64, f_d: f64) -> [f64; 6] {
        let (p, h) = (self.p, &self.hot);
        let [y, y_dot, p1, p2, x_v, x_v_dot] = *x;
        let (q1, q2) = self.flows(x_v, p1, p2);
        let (v1, v2) = self.volumes(y);
        // Eqs. (1), (4).
        let f_h = p1 * p.a1 - p2 * p.a2;
        let mut y_ddot = (f_h - h.b * y_dot - f_d + self.stop_force(y, y_dot)) / p.m;
        if p.rig.friction.f_coulomb != 0.0 {
            y_ddot -= p.rig.friction.force(y_dot) / p.m;
        }
        // Eqs. (2), (3), with the anti-cavitation inflow below p_cav.
        let cav = |pi: f64| p.g_cav * (p.p_cav - pi).max(0.0);
        let mut p1_dot = h.beta / v1 * (q1 - p.a1 * y_dot + cav(p1));
        let mut p2_dot = h.beta / v2 * (-q2 + p.a2 * y_dot + cav(p2));
        if p.rig.c_leak != 0.0 {
            p1_dot += h.beta / v1 * p.rig.leak(p1, p.p_s, p.p_t);
            p2_dot += h.beta / v2 * p.rig.leak(p2, p.p_s, p.p_t);
        }
        // Second-order spool; the static valve keeps x_v = u (set by the step).
        let x_v_ddot = if p.f_valve > 0.0 {
            let w = 2.0 * core::f64::consts::PI * p.f_valve;
            w * w * (u - x_v) - 2.0 * p.zeta_valve * w * x_v_dot
        } else {
            0.0
        };
        [y_dot, y_ddot, p1_dot, p2_dot, x_v_dot, x_v_ddot]
    }
}

/// The seed-004 cylinder plant. The state array is the whole model state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cyl004 {
    /// `[y (m), ẏ (m/s), p1 (Pa), p2 (Pa), x_v (V), ẋ_v (V/s)]`.
    x: [f64; 6],
    /// Whether the piston was on an end stop after the last step (for the contact events).
    at_stop: bool,
    /// The adaptive sub-step proposed for the next communication step.
    memory: StepMemory,
}

fn command(values: &Values<V>) -> f64 {
    saturate(values.real(V::u), -U_RATED, U_RATED)
}

impl Cyl004 {
    /// The state `[y (m), ẏ (m/s), p1 (Pa), p2 (Pa), x_v (V), ẋ_v (V/s)]`.
    pub fn state(&self) -> [f64; 6] {
        self.x
    }

    fn write_outputs(&self, values: &mut Values<V>, p: &Params) {
        let t = values.real(V::t_oil);
        let plant = Plant { p, hot: p.at(t) };
        let [y, y_dot, p1, p2, x_v, _] = self.x;
        let (q1, q2) = plant.flows(x_v, p1, p2);
        values.set_real(V::y, y);
        values.set_real(V::y_dot, y_dot);
        values.set_real(V::p1, p1);
        values.set_real(V::p2, p2);
        values.set_real(V::f_h, p1 * p.a1 - p2 * p.a2);
        values.set_real(V::q1, q1);
        values.set_real(V::q2, q2);
        values.set_real(V::temperature, t);
        values.set_real(V::x_valve, x_v);
        values.set_real(V::beta_eff, plant.hot.beta);
        values.set_real(V::b_eff, plant.hot.b);
        values.set_real(V::k_v1_eff, plant.hot.k_v1);
        values.set_real(V::nu_oil, plant.hot.nu);
    }
}

impl Model for Cyl004 {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "cyl004",
        name: "Seed 004 differential cylinder with servo valve and line losses",
        description: "Differential cylinder (25/18 x 200 mm) on a 4-way servo valve with line \
                      losses in series with each edge, seed 004 eqs. (1)-(5), Table 1; end \
                      stops; oil temperature input acting on bulk modulus, valve gain and \
                      friction",
        seed: "004",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 8.0,
            step_size: 5e-4,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation: "Piston and load: M y'' + B y' = p1 A1 - p2 A2 - F_D (1), (4), y from \
            mid-stroke, end stops at +/-y_stop as a stiff spring-damper that only pushes. \
            Chambers: p1' = beta/(V10 + A1 y) (Q1 - A1 y') (2), p2' = -beta/(V20 - A2 y) (Q2 - \
            A2 y') (3). Valve (5): for u >= 0 Q1 = K_v1 u sqrt(p_s - p1 - l1) and Q2 = K_v2 u \
            sqrt(p2 - l4), for u < 0 Q1 = K_v1 u sqrt(p1 - l3) and Q2 = K_v2 u sqrt(p_s - p2 - \
            l2); Q1 flows into chamber 1, Q2 out of chamber 2. The line losses l_i = R_i |Q| \
            (Table 1) make the flow implicit; it is solved in closed form, Q = 2 a dp / (a R + \
            sqrt(a^2 R^2 + 4 dp)) with a = K_v |u|, signed so that flow reverses with the drop \
            and regularised below dp_reg. Below p_cav oil is drawn into a chamber through \
            g_cav. Optional second-order spool (f_valve, zeta_valve; 0 Hz = the paper's ideal \
            valve).\n\n\
            Temperature: the Table 1 values hold at t_ref (30 C). The oil (ISO VG 46 by \
            default) follows the ASTM D341 Walther equation through nu_40 and nu_100 and a \
            constant expansion alpha_oil; beta(T) = beta exp(-c_beta (T - t_ref)); K_v(T) = \
            K_v sqrt(rho(t_ref)/rho(T)) (1 + c_kv (T - t_ref)) (turbulent orifice law); B(T) = \
            B (mu/mu_ref)^n_friction (seal film friction, n = 0.5); R_i(T) = R_i \
            (mu/mu_ref)^n_line (n = 0: coupler losses independent of viscosity, which the \
            paper's 20 C sine requires). The parameters in force are the locals beta_eff, \
            b_eff, k_v1_eff, nu_oil. Integrated with fixed-step RK4 in sub-steps of at most \
            max_substep, inputs held over each communication step. One step takes at most \
            10^6 sub-steps (at most 20 s with the default max_substep); a longer step is \
            discarded with a message naming the largest step accepted. With adaptive = true \
            the sub-steps are Bogacki-Shampine 3(2) under error control at rel_tol instead \
            (their step-size memory is part of the FMU state).",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Cyl004 {
            x: [0.0; 6],
            at_stop: false,
            memory: StepMemory::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, _ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Params::read(values);
        let rate = Plant {
            p: &p,
            hot: p.at(values.real(V::t_oil)),
        }
        .stiffest_rate();
        if rate.is_nan() || rate > MAX_STIFFEST_RATE {
            return Err(format!(
                "the parameters give a stiffest mode of {rate:e} 1/s (m, a1, a2, v10, v20, \
                 beta, k_v1, k_v2, r1..r4, dp_reg, g_cav, b_visc, k_stop, d_stop, f_valve), \
                 beyond the {MAX_STIFFEST_RATE:e} 1/s a fixed-step RK4 plant can follow; no \
                 hydraulic cylinder is that stiff"
            ));
        }
        // The spool starts at rest at the commanded position.
        self.x = [
            values.real(V::y_start),
            values.real(V::y_dot_start),
            values.real(V::p1_start),
            values.real(V::p2_start),
            command(values),
            0.0,
        ];
        self.memory = StepMemory::default();
        self.at_stop = p.stops().on(self.x[0]);
        self.write_outputs(values, &p);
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
        let u = command(values);
        let f_d = values.real(V::f_d);
        let plant = Plant {
            p: &p,
            hot: p.at(values.real(V::t_oil)),
        };
        let mut x0 = self.x;
        if p.f_valve <= 0.0 {
            // Ideal valve: the spool is where the command puts it.
            x0[4] = u;
            x0[5] = 0.0;
        }
        let rhs = |_t: f64, x: &[f64; 6]| plant.derivatives(x, u, f_d);
        // Scales: the stroke, 0.1 m/s, the supply pressure, the rated command and its rate at
        // the valve's bandwidth.
        let spool_rate = U_RATED * 2.0 * core::f64::consts::PI * p.f_valve.max(1.0);
        let scale = [p.y_stop, 0.1, p.p_s, p.p_s, U_RATED, spool_rate];
        let (x1, memory, _) = Numerics::read(values, V::adaptive, V::rel_tol, V::max_substep)
            .rule(self.memory, || Ok(plant.stiffest_rate()), scale)
            .and_then(|how| advance(&rhs, &|_: &mut [f64; 6]| {}, t, &x0, h, &how, self.memory))
            .map_err(|e| StepError::Discard(format!("cyl004: {e}")))?;
        self.x = x1;
        self.memory = memory;
        self.at_stop = p
            .stops()
            .report(ctx, "cyl004", "piston", self.at_stop, x1[0], t + h);
        self.write_outputs(values, &p);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let p = Params::read(values);
        p.stops().check_start(values.real(V::y_start))?;
        if p.v10 - p.a1 * p.y_stop <= 0.0 || p.v20 - p.a2 * p.y_stop <= 0.0 {
            return Err(format!(
                "a chamber would vanish before the end stop: V10 - A1 y_stop = {} m3, V20 - A2 \
                 y_stop = {} m3 must be positive",
                p.v10 - p.a1 * p.y_stop,
                p.v20 - p.a2 * p.y_stop
            ));
        }
        if p.p_t >= p.p_s {
            return Err(format!(
                "the tank pressure p_t = {} Pa must be below the supply p_s = {} Pa",
                p.p_t, p.p_s
            ));
        }
        // The density model rho(T) = rho_ref / (1 + alpha (T - t_ref)) must stay positive over
        // the whole declared oil-temperature range, or the valve gain turns NaN when a later
        // temperature input reaches that corner (found by the random-parameter test).
        let (t_low, t_high) = (T_OIL_MIN, T_OIL_MAX);
        let alpha = values.real(V::alpha_oil);
        let t_ref = values.real(V::t_ref);
        let worst = (1.0 + alpha * (t_low - t_ref)).min(1.0 + alpha * (t_high - t_ref));
        if worst < 0.1 {
            return Err(format!(
                "alpha_oil = {alpha} 1/K with t_ref = {t_ref} K makes the oil density model \
                 rho_ref / (1 + alpha_oil (T - t_ref)) degenerate inside the oil-temperature \
                 range {t_low}..{t_high} K"
            ));
        }
        if p.nu_100 >= p.nu_40 {
            return Err(format!(
                "nu_100 = {} m2/s must be below nu_40 = {} m2/s (the viscosity falls with \
                 temperature)",
                p.nu_100, p.nu_40
            ));
        }
        Ok(())
    }
}

/// Steady piston speed (m/s) at a constant command `u` (V) with the parameters at oil
/// temperature `t` (K), solved from eqs. (1)-(5) in steady state (ṗ = 0, so Q1 = A1 ẏ and
/// Q2 = A2 ẏ), ignoring the regularisation: used by the tests and by the documentation's
/// numbers. Extending (u > 0): `A1 p_s − (R1 A1² + R4 A2² + B) v − (A1³ + A2³) v²/a² = 0`;
/// retracting: `A2 p_s − (R2 A2² + R3 A1² + B) v − (A1³ + A2³) v²/a² = 0`, `a = K_v |u|`
/// (K_v1 = K_v2, p_t = 0).
pub fn steady_speed(values: &Values<V>, u: f64, t: f64) -> f64 {
    let p = Params::read(values);
    let h = p.at(t);
    let a = h.k_v1 * u.abs();
    let [r1, r2, r3, r4] = h.r;
    let (force, damping) = if u >= 0.0 {
        (p.a1 * p.p_s, r1 * p.a1 * p.a1 + r4 * p.a2 * p.a2 + h.b)
    } else {
        (p.a2 * p.p_s, r2 * p.a2 * p.a2 + r3 * p.a1 * p.a1 + h.b)
    };
    if a == 0.0 {
        return 0.0;
    }
    let quad = (p.a1.powi(3) + p.a2.powi(3)) / (a * a);
    // quad v² + damping v − force = 0.
    let v = 2.0 * force / (damping + (damping * damping + 4.0 * quad * force).sqrt());
    v * u.signum()
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: f64 = ZERO_CELSIUS;

    type Run = fmu_core::testing::Run<Cyl004>;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Cyl004>().unwrap();
    }

    /// The numbers of the module documentation and of the constants follow from the defaults.
    #[test]
    fn derived_numbers_in_the_comments() {
        let v = Values::<V>::start();
        let p = Params::read(&v);
        let w_h = (p.beta / p.m * (p.a1 * p.a1 / p.v10 + p.a2 * p.a2 / p.v20)).sqrt();
        assert!((w_h - 415.0).abs() < 1.0, "{w_h}");
        // Equal dead volumes at the ends.
        let (d1, d2) = (p.v10 - p.a1 * 0.1, p.v20 - p.a2 * 0.1);
        assert!((d1 - 7.536e-5).abs() < 1e-8 && (d2 - 7.536e-5).abs() < 1e-8);
        // 24 L/min per edge at 35 bar and 10 V.
        assert!((K_V_TABLE1 * 10.0 * 3.5e6f64.sqrt() * 6e4 - 24.0).abs() < 0.05);
        // Full-command speeds at 30 °C, with and without the lines.
        let ext = steady_speed(&v, 10.0, T_REF);
        let ret = steady_speed(&v, -10.0, T_REF);
        assert!((ext - 0.125).abs() < 1e-3, "{ext}");
        assert!((ret + 0.079).abs() < 1e-3, "{ret}");
        let mut no_lines = v.clone();
        for r in [V::r1, V::r2, V::r3, V::r4] {
            no_lines.set_real(r, 0.0);
        }
        assert!((steady_speed(&no_lines, 10.0, T_REF) - 0.49).abs() < 0.01);
        assert!((steady_speed(&no_lines, -10.0, T_REF) + 0.27).abs() < 0.01);
        let wide = steady_speed(&v, 1e6, T_REF);
        assert!((wide - 0.127).abs() < 1e-3, "{wide}");
        // Rest pressures: F_H = 0 and the slow-extension flow ratio.
        assert!((P1_REST * p.a1 - P2_REST * p.a2).abs() < 0.01);
        let ratio = ((p.p_s - P1_REST) / P2_REST).sqrt();
        assert!((ratio - p.a1 / p.a2).abs() < 1e-4, "{ratio}");
        // Temperature factors quoted in the documentation.
        let (cold, warm) = (p.at(C + 20.0), p.at(C + 40.0));
        assert!((cold.b / p.b - 1.33).abs() < 0.01, "{}", cold.b / p.b);
        assert!((warm.b / p.b - 0.78).abs() < 0.01, "{}", warm.b / p.b);
        assert!((p.at(C + 40.0).k_v1 / p.k_v1 - 1.0035).abs() < 2e-4);
        assert_eq!(p.at(T_REF).b, p.b);
        assert_eq!(p.at(T_REF).beta, p.beta);
        // A laminar-hose line (n_line = 1) would make the 0.06 m/s sine infeasible at 20 °C.
        let mut laminar = v.clone();
        laminar.set_real(V::n_line, 1.0);
        let slow = steady_speed(&laminar, -10.0, C + 20.0);
        assert!((slow + 0.049).abs() < 2e-3, "{slow}");
    }

    #[test]
    fn zero_command_rest_stays_at_rest() {
        let mut r = Run::new(|_| {});
        for _ in 0..2000 {
            r.step(5e-4);
        }
        // The rounded rest pressures leave F_H = -0.8 mN: a creep of 1e-10 m in a second.
        assert!(r.get(V::y).abs() < 1e-9, "{}", r.get(V::y));
        assert!(r.get(V::y_dot).abs() < 1e-9);
        assert!((r.get(V::p1) - P1_REST).abs() < 10.0);
        assert!((r.get(V::p2) - P2_REST).abs() < 10.0);
        assert_eq!(r.get(V::q1), 0.0);
        assert_eq!(r.get(V::temperature), T_REF);
    }

    /// Open loop at constant commands: the piston settles at the steady speed of the flow and
    /// force balance, for both directions and at three temperatures; Q1 = A1 ẏ and Q2 = A2 ẏ
    /// once the pressures have settled.
    #[test]
    fn constant_command_gives_the_steady_speed() {
        for &t in &[C + 20.0, T_REF, C + 45.0] {
            for &u in &[10.0, 2.0, 0.5, -0.5, -2.0, -10.0] {
                let mut r = Run::new(|v| {
                    v.set_real(V::u, u);
                    v.set_real(V::t_oil, t);
                    v.set_real(V::y_start, -0.09 * u.signum());
                });
                // 0.15 s: many hydraulic time constants, less than the remaining stroke.
                for _ in 0..300 {
                    r.step(5e-4);
                }
                let v = r.get(V::y_dot);
                let expect = steady_speed(&r.values, u, t);
                assert!(
                    (v - expect).abs() < 2e-3 * expect.abs(),
                    "T = {t}, u = {u}: {v} vs {expect}"
                );
                let p = Params::read(&r.values);
                assert!((r.get(V::q1) - p.a1 * v).abs() < 1e-3 * (p.a1 * v).abs());
                assert!((r.get(V::q2) - p.a2 * v).abs() < 1e-3 * (p.a2 * v).abs());
                // The line losses take their share: l1 = R1 Q1 below the edge drop.
                assert!(r.get(V::f_h) * v.signum() > 0.0);
            }
            // Cold oil is slower at full command (more friction).
        }
        let v = Values::<V>::start();
        assert!(steady_speed(&v, 10.0, C + 20.0) < steady_speed(&v, 10.0, C + 40.0));
    }

    /// Communication steps of 0.1, 0.5, 1 and 10 ms with a command that drives the piston into
    /// both end stops: finite, within the stroke, pressures bounded.
    #[test]
    fn stable_for_communication_steps_from_0_1_to_10_ms() {
        for &h in &[1e-4, 5e-4, 1e-3, 1e-2] {
            let mut r = Run::new(|v| v.set_real(V::t_oil, C + 20.0));
            let n = (6.0_f64 / h).round() as usize;
            let (mut max_p, mut min_p) = (0.0f64, f64::INFINITY);
            for k in 0..n {
                let t = k as f64 * h;
                // 10 V square wave of period 4 s: full speed into a stop and back.
                let u = if (t % 4.0) < 2.0 { 10.0 } else { -10.0 };
                r.values.set_real(V::u, u);
                r.step(h);
                let (y, p1, p2) = (r.get(V::y), r.get(V::p1), r.get(V::p2));
                assert!(y.is_finite() && p1.is_finite() && p2.is_finite(), "h = {h}");
                assert!(y.abs() < 0.1 + 1e-3, "h = {h}: y = {y}");
                max_p = max_p.max(p1).max(p2);
                min_p = min_p.min(p1).min(p2);
            }
            assert!(max_p < 1.05 * 5e6, "h = {h}: p reached {max_p} Pa");
            assert!(min_p > -1e5, "h = {h}: p fell to {min_p} Pa");
            assert!(r.events.iter().any(|e| e.contains("end stop")), "h = {h}");
        }
    }

    /// With a command sampled and held at each communication point, y(t) converges as the
    /// communication step shrinks: d(h/2, h/4) < 0.7 d(h, h/2) (first order, the hold error),
    /// and the smallest difference is tiny.
    #[test]
    fn converges_as_the_communication_step_shrinks() {
        let run = |h: f64| -> Vec<f64> {
            let mut r = Run::new(|v| v.set_real(V::t_oil, C + 25.0));
            let n = (0.8_f64 / h).round() as usize;
            let every = (8e-3_f64 / h).round() as usize;
            let mut out = Vec::new();
            for k in 0..n {
                let t = k as f64 * h;
                r.values
                    .set_real(V::u, 3.0 * (2.0 * core::f64::consts::PI * 2.0 * t).sin());
                r.values.set_real(
                    V::f_d,
                    200.0 * (2.0 * core::f64::consts::PI * 3.0 * t).cos(),
                );
                r.step(h);
                if (k + 1) % every == 0 {
                    out.push(r.get(V::y));
                }
            }
            out
        };
        let h = 4e-3;
        let (a, b, c) = (run(h), run(h / 2.0), run(h / 4.0));
        assert_eq!(a.len(), 100);
        let diff = |x: &[f64], y: &[f64]| {
            x.iter()
                .zip(y)
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max)
        };
        let (d1, d2) = (diff(&a, &b), diff(&b, &c));
        println!("y differences: d(h, h/2) = {d1:e} m, d(h/2, h/4) = {d2:e} m");
        assert!(
            d1 > 0.0 && d2 < 0.7 * d1,
            "d(h, h/2) = {d1}, d(h/2, h/4) = {d2}"
        );
        assert!(d2 < 1e-4, "{d2}");
    }

    /// The second-order valve: a step settles at the command with the overshoot of its damping
    /// ratio; the static valve follows at once.
    #[test]
    fn valve_dynamics() {
        let mut r = Run::new(|v| {
            v.set_real(V::f_valve, 80.0);
            v.set_real(V::zeta_valve, 0.5);
        });
        r.values.set_real(V::u, 2.0);
        let mut peak = 0.0f64;
        for _ in 0..200 {
            r.step(1e-4);
            peak = peak.max(r.get(V::x_valve));
        }
        // Overshoot of a second-order system: exp(-zeta pi / sqrt(1 - zeta^2)) = 16.3 %.
        assert!((peak / 2.0 - 1.163).abs() < 0.01, "{peak}");
        assert!((r.get(V::x_valve) - 2.0).abs() < 0.01);
        let mut s = Run::new(|_| {});
        s.values.set_real(V::u, -3.0);
        s.step(1e-3);
        assert_eq!(s.get(V::x_valve), -3.0);
    }

    /// The temperature input reaches the outputs and the parameters in force.
    #[test]
    fn temperature_input() {
        let mut r = Run::new(|v| v.set_real(V::t_oil, C + 20.0));
        assert_eq!(r.get(V::temperature), C + 20.0);
        let beta20 = r.get(V::beta_eff);
        assert!((beta20 / 1e9 - 0.05f64.exp()).abs() < 1e-12);
        r.values.set_real(V::t_oil, C + 45.0);
        r.step(1e-3);
        assert_eq!(r.get(V::temperature), C + 45.0);
        assert!(r.get(V::beta_eff) < 1e9 && r.get(V::b_eff) < 3600.0);
        assert!((r.get(V::nu_oil) * 1e6 - 36.9).abs() < 0.5);
    }

    /// A clone taken mid-run (what fmi2GetFMUstate stores) continues bit for bit.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let mut r = Run::new(|v| v.set_real(V::f_valve, 60.0));
        r.values.set_real(V::u, 4.0);
        for _ in 0..50 {
            r.step(1e-3);
        }
        let saved = (r.model.clone(), r.values.clone(), r.t);
        let bytes = serde_json::to_string(&r.model).unwrap();
        for _ in 0..50 {
            r.step(1e-3);
        }
        // The serialised form keeps the state (to the last bit of serde_json's float parser).
        let parsed: Cyl004 = serde_json::from_str(&bytes).unwrap();
        for (a, b) in parsed.x.iter().zip(&saved.0.x) {
            assert!((a - b).abs() <= 1e-15 * b.abs());
        }
        let mut s = Run::new(|_| {});
        s.model = saved.0;
        s.values = saved.1;
        s.t = saved.2;
        for _ in 0..50 {
            s.step(1e-3);
        }
        assert_eq!(s.model.state(), r.model.state());
    }

    /// The stiffness guard leaves the defaults alone (1/λ_max = 29 µs is above the 20 µs
    /// max_substep, so the sub-steps and every result are as before), keeps a coarse
    /// max_substep stable, and refuses parameter sets no fixed-step plant can follow.
    #[test]
    fn sub_step_follows_the_stiffest_mode() {
        let v = Values::<V>::start();
        let p = Params::read(&v);
        let plant = Plant {
            p: &p,
            hot: p.at(ZERO_CELSIUS + 10.0),
        };
        let rate = plant.stiffest_rate();
        assert!(1.0 / rate > 2.5e-5 && 1.0 / rate < 3.5e-5, "{}", 1.0 / rate);
        assert_eq!(
            Numerics::fixed(2e-5).rule(StepMemory::default(), || Ok(rate), [1.0; 6]),
            Ok(hydraulics::Substeps::Fixed { max_substep: 2e-5 })
        );
        // max_substep = 1 ms: the guard takes over and the run stays bounded.
        let mut r = Run::new(|v| {
            v.set_boolean(V::adaptive, false);
            v.set_real(V::max_substep, 1e-3);
        });
        r.values.set_real(V::u, 10.0);
        for _ in 0..1000 {
            r.step(1e-3);
            assert!(r.get(V::y).abs() < 0.1 + 1e-3 && r.get(V::p1) < 6e6);
        }
        // A gram on a stiff, heavily damped stop.
        let mut values = Values::<V>::start();
        values.set_real(V::m, 1e-3);
        values.set_real(V::d_stop, 1e9);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = Cyl004::instantiate(&values, &mut ctx).unwrap();
        let e = m.initialize(&mut values, &mut ctx).unwrap_err();
        assert!(e.contains("stiffest mode"), "{e}");
    }

    /// The defaults leave every rig effect off, and a run with them set explicitly to their
    /// "off" values is bit for bit the same as before the effects existed (same state after a
    /// closed sequence of commands and forces).
    #[test]
    fn rig_effects_off_by_default_bit_identical() {
        let v = Values::<V>::start();
        let e = RigEffects::read(&v);
        assert_eq!(
            (e.u_dz, e.kv_pos, e.kv_neg, e.kv_rise_pos, e.kv_rise_neg),
            (0.0, 1.0, 1.0, 0.0, 0.0)
        );
        assert_eq!(
            (e.c_leak, e.friction.f_coulomb, e.max_opening()),
            (0.0, 0.0, U_RATED)
        );
        for x in [-10.0, -3.7, -1e-9, 0.0, 2e-3, 0.5, 9.99, 10.0] {
            assert_eq!(e.opening(x).to_bits(), x.to_bits());
        }
        assert_eq!(e.friction.force(0.03), 0.0);
        let run = |set: &dyn Fn(&mut Values<V>)| {
            let mut r = Run::new(|v| {
                v.set_real(V::y_start, -0.05);
                set(v);
            });
            for k in 0..400 {
                let t = k as f64 * 5e-4;
                r.values.set_real(V::u, 2.0 * (9.0 * t).sin());
                r.values.set_real(V::f_d, 30.0 * (5.0 * t).cos());
                r.step(5e-4);
            }
            r.model.state()
        };
        let base = run(&|_| {});
        // Only the "off" switches matter: the other rig parameters may be anything.
        let other = run(&|v| {
            v.set_real(V::u_rise, 5.0);
            v.set_real(V::k_breakaway, 2.0);
            v.set_real(V::v_stribeck, 0.05);
        });
        assert_eq!(base.map(f64::to_bits), other.map(f64::to_bits));
        let on = run(&|v| v.set_real(V::f_coulomb, 25.0));
        assert_ne!(base, on);
    }

    /// Dead zone: no valve flow inside the band (either sign), flow beyond it; the opening is
    /// continuous, its secant gain is k± at the band's edge, rises by κ± per volt up to u_rise
    /// and is the edge's own on each side.
    #[test]
    fn dead_zone_and_command_dependent_gain() {
        let mut r = Run::new(|v| {
            v.set_real(V::u_dz, 0.5);
            v.set_real(V::kv_pos, 0.9);
            v.set_real(V::kv_neg, 1.4);
            v.set_real(V::kv_rise_pos, 0.7);
        });
        for u in [0.49, -0.49, 0.2] {
            r.values.set_real(V::u, u);
            r.step(5e-4);
            assert_eq!(r.get(V::q1), 0.0, "u = {u}");
            assert_eq!(r.get(V::q2), 0.0, "u = {u}");
        }
        r.values.set_real(V::u, 0.6);
        r.step(5e-4);
        assert!(r.get(V::q1) > 0.0);
        let e = RigEffects::read(&r.values);
        // a = 0.1 V beyond the band: 0.9 (1 + 0.07) 0.1 extending, 1.4 * 0.1 retracting.
        assert!((e.opening(0.6) - 0.9 * 1.07 * 0.1).abs() < 1e-12);
        assert!((e.opening(-0.6) + 0.14).abs() < 1e-12);
        assert_eq!(e.opening(0.5), 0.0);
        assert!(e.opening(0.5 + 1e-9) < 1e-8);
        // The rise stops at u_rise = 2 V beyond the band: the secant gain is then constant.
        let at = |a: f64| e.opening(0.5 + a) / a;
        assert!((at(2.0) - 0.9 * 2.4).abs() < 1e-12);
        assert!((at(5.0) - 0.9 * (1.0 + 0.7 * 2.0)).abs() < 1e-12);
        assert!(at(1.0) < at(2.0));
        // Monotone in the command on both sides.
        let mut last = f64::NEG_INFINITY;
        for k in -100..=100 {
            let o = e.opening(0.1 * k as f64);
            assert!(o >= last, "{k}");
            last = o;
        }
        assert!((e.max_opening() - 0.9 * 2.4 * 9.5).abs() < 1e-9);
    }

    /// Leakage: with the valve closed (u = 0) and the piston blocked at a stop, chamber 1's
    /// pressure rate is beta/V c_leak ((p_s - p) - (p - p_t)): proportional to the pressure
    /// differences, zero at p = (p_s + p_t)/2, where both chambers settle.
    #[test]
    fn leakage_flow_is_proportional_to_the_pressure_difference() {
        let rate = |p1: f64, c: f64| {
            let mut v = Values::<V>::start();
            v.set_real(V::c_leak, c);
            let p = Params::read(&v);
            let plant = Plant {
                p: &p,
                hot: p.at(T_REF),
            };
            plant.derivatives(&[0.0, 0.0, p1, 1e6, 0.0, 0.0], 0.0, 0.0)[2]
        };
        let c = 1e-12;
        let k = 1e9 / 1.2446e-4 * c;
        for p1 in [0.0, 1e6, 2.5e6, 4e6] {
            let expect = k * ((5e6 - p1) - p1);
            assert!((rate(p1, c) - expect).abs() < 1e-9 * k * 5e6, "{p1}");
            assert_eq!(rate(p1, 0.0), 0.0);
        }
        assert!(rate(2.5e6, c).abs() < 1e-6);
        // Doubling the conductance doubles the flow.
        assert!((rate(1e6, 2.0 * c) / rate(1e6, c) - 2.0).abs() < 1e-12);
    }

    /// Friction (`hydraulics::friction` tests its shape): the parameters reach it, and in a
    /// run the piston at a constant small command moves slower with it.
    #[test]
    fn seal_friction_slows_the_piston() {
        let mut v = Values::<V>::start();
        v.set_real(V::f_coulomb, 25.0);
        let e = RigEffects::read(&v);
        assert_eq!(
            e.friction,
            Stribeck {
                f_coulomb: 25.0,
                k_breakaway: 1.2,
                v_stribeck: 0.01,
                v_reg: 1e-3
            }
        );
        // In a run: the piston at a constant small command moves slower with friction.
        let speed = |fc: f64| {
            let mut r = Run::new(|v| {
                v.set_real(V::f_coulomb, fc);
                v.set_real(V::y_start, -0.05);
            });
            r.values.set_real(V::u, 0.3);
            for _ in 0..400 {
                r.step(5e-4);
            }
            r.get(V::y_dot)
        };
        assert!(speed(25.0) < speed(0.0));
    }

    #[test]
    fn validate_rejects_a_degenerate_density_model() {
        let mut v = Values::<V>::start();
        v.set_real(V::alpha_oil, 0.0076);
        v.set_real(V::t_ref, 422.9);
        assert!(Cyl004::validate(&v).unwrap_err().contains("alpha_oil"));
        v.set_real(V::alpha_oil, 7e-4);
        assert!(Cyl004::validate(&v).is_ok());
    }

    #[test]
    fn validate_rejects_inconsistent_parameters() {
        let mut v = Values::<V>::start();
        v.set_real(V::y_start, 0.2);
        assert!(Cyl004::validate(&v).unwrap_err().contains("y_start"));
        let mut v = Values::<V>::start();
        v.set_real(V::v20, 1e-5);
        assert!(Cyl004::validate(&v).unwrap_err().contains("vanish"));
        let mut v = Values::<V>::start();
        v.set_real(V::p_t, 6e6);
        assert!(Cyl004::validate(&v).unwrap_err().contains("p_t"));
        let mut v = Values::<V>::start();
        v.set_real(V::nu_100, 50e-6);
        assert!(Cyl004::validate(&v).unwrap_err().contains("nu_100"));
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
