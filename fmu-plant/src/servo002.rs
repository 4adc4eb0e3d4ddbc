//! Seed 002: 1-DOF valve-controlled hydraulic servo (a mass on a symmetric cylinder fed by a
//! four-way servo valve), "Barrier Lyapunov Based Adaptive Control for Hydraulic Servo Systems
//! with Parametrical Nonlinearities and Modeling Uncertainties", eqs. (1)-(6).
//!
//! State `x = [y, ẏ, P_L, u_v]`: the paper's `[x1, x2, x3]` of eq. (6) plus `u_v`, the spool
//! position of an optional first-order valve lag, in volts of command (the paper has none:
//! `x_v = k_i·u` is static, which is the default `tau_valve = 0`).
//!
//! ```text
//! (1)  m ÿ = A P_L − B ẏ − K y + f                       f = f_ext + F_stop (end stops)
//! (2)  (V_t / 4βe) Ṗ_L = −A ẏ − C_t P_L + Q_L + Q_lim      Q_lim: pressure limit, below
//! (5)  Q_L = k u_v sqrt(P_s − sign(u_v) P_L)             sign per eq. (4): sign(0) = 0
//!      τ_v u̇_v = u − u_v                                 (u_v = u when τ_v = 0)
//! ```
//!
//! Parameter set: Table 1 of the paper cannot track its own references (the sine needs
//! P_L ≈ 10 MPa against P_s = 4 MPa) and three entries are garbled; the defaults below follow
//! `docs/modeling.md#seed-002-table-1-cannot-track-its-references` and the sections after it,
//! except where the paper's PID gains force a change, and each default says what the print says and
//! why it is kept or changed.
//!
//! Numbers derived from the defaults (used in the comments below):
//! - hydraulic natural frequency `ω_h = sqrt(4 βe A² / (V_t m)) = 139.5 rad/s` (22.2 Hz);
//! - damping of that mode `ζ_h = (B/4A)·sqrt(V_t/(βe m)) + (C_t/A)·sqrt(βe m/V_t)
//!   = 0.018 + 1.43` — overdamped by the leakage: open-loop poles at −63 and −342 rad/s;
//! - the 002 sine `x_d = 60 sin(5πt)` mm needs 0.94 m/s (17.6 L/min) and at most 3.1 kN
//!   (P_L = 10 MPa); the valve passes 55 L/min at 10 V with no load.
//!
//! # Work per communication step
//!
//! One `fmi2DoStep` takes at most `hydraulics::MAX_SUBSTEPS` = 10^6 RK4 sub-steps (about a
//! second of work), each of the sub-step actually taken (`max_substep`, shorter when the
//! stiffest mode asks for it). With the default `max_substep = 1e-5 s` the largest step is
//! therefore 10 s, or less. A longer step is refused with `fmi2Discard` and a message that
//! names the largest step accepted at that state; the instance keeps its state at `t`, so the
//! master can retry with shorter steps.

use crate::substeps::Numerics;
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use hydraulics::{advance, dead_zone, orifice_flow, saturate, sign, StepMemory};
use serde::{Deserialize, Serialize};

/// Rated valve command (V). The input `u` is declared on ±10 V, and `k_valve` is defined as the
/// gain over that range; a command beyond it would be clipped by the spool stop of a real valve,
/// so the plant saturates `u` here as well (a master cannot set more: the range is declared).
pub const U_RATED: f64 = 10.0;

variables! {
    /// Variables of the seed-002 servo plant.
    pub enum V {
        // ----- inputs --------------------------------------------------------------------
        /// Servo-valve command voltage u (V), ±10 V rated.
        u = Var::real(0.0).input().unit(&units::V).range(-U_RATED, U_RATED),
        /// External force on the load, the paper's unmodelled disturbance f (N), positive
        /// along +y.
        f_ext = Var::real(0.0).input().unit(&units::N),

        // ----- outputs -------------------------------------------------------------------
        /// Load position y (m), x1 of eq. (6).
        y = Var::REAL.output().unit(&units::M).nominal(0.01),
        /// Load velocity dy/dt (m/s), x2 of eq. (6).
        y_dot = Var::REAL.output().unit(&units::M_PER_S).nominal(0.1),
        /// Load pressure P_L = P1 - P2 (Pa), x3 of eq. (6).
        p_load = Var::REAL.output().unit(&units::PA).nominal(1e7),
        /// Load flow Q_L of eq. (5) through the valve (m3/s).
        q_load = Var::REAL.output().unit(&units::M3_PER_S).nominal(1e-4),
        /// Hydraulic force A*P_L on the load (N).
        force = Var::REAL.output().unit(&units::N).nominal(1e3),

        // ----- locals --------------------------------------------------------------------
        /// Valve spool position in volts of command, u_v (V): equals u when tau_valve = 0.
        u_valve = Var::REAL.local().unit(&units::V),

        // ----- parameters ----------------------------------------------------------------
        // Table 1: m = 200 kg. Kept.
        /// Moving mass m (kg).
        m = Var::real(200.0).parameter().unit(&units::KG).range(1e-3, 1e6),
        // Table 1: A = 3.12e-4 m2 (a 20 mm-diameter equivalent ram area). Kept.
        /// Effective ram area A (m2).
        area = Var::real(3.12e-4).parameter().unit(&units::M2).range(1e-6, 1.0),
        // Table 1: V_t = 7e-5 m3. Kept. With A it allows V_t/(2A) = 112 mm of travel from the
        // centre before a chamber empties, which is what sizes the end stops below.
        // Range: from 1 cm3 (a miniature actuator with its lines); the former 1e-8 m3 (0.01 cm3)
        // holds no cylinder and made the pressure equation's gain 4βe/V_t reach 4e18 1/(Pa.s).
        /// Total actuator volume V_t, both chambers and lines (m3). Taken constant (eq. (2)).
        v_t = Var::real(7e-5).parameter().unit(&units::M3).range(1e-6, 1.0),
        // Table 1: βe = 7e8 Pa. Kept.
        // Range: 0.1 GPa (oil with much entrained air, soft hoses) to 2.5 GPa (above degassed
        // mineral oil, about 1.8 GPa, and water, 2.2 GPa). The former 1e7..1e10 Pa went from a
        // foam to a liquid four times stiffer than steel-walled oil can be.
        /// Effective bulk modulus βe (Pa).
        beta_e = Var::real(7e8).parameter().unit(&units::PA).range(1e8, 2.5e9),
        // Table 1: B = 1000 N.s/m. Kept.
        /// Viscous friction coefficient B (N.s/m).
        b_visc = Var::real(1000.0).parameter().unit(&units::N_S_PER_M).range(0.0, 1e7),
        // Table 1 prints "K = 8e-7 m/V", a spool gain's unit on the spring's symbol: as a spool
        // gain ±10 V would move the spool 8 µm, as a lumped flow gain it gives 960 L/min; it is
        // neither. The paper's references are centred on 0 with no preload, so the load spring
        // is taken as absent: K = 0 (docs/modeling.md#seed-002-garbled-entries-of-table-1).
        /// Load spring stiffness K (N/m).
        k_spring = Var::real(0.0).parameter().unit(&units::N_PER_M).range(0.0, 1e10),
        // Table 1 prints "C_t = 5e-3" with no unit: an exponent is lost; 5e-13 m3/(s.Pa) is one
        // reading. CHANGED to 1e-11 (Hopsan's cylinder default, the top of the plausible
        // 1e-13..1e-11, docs/modeling.md#seed-002-garbled-entries-of-table-1): with 5e-13 the
        // hydraulic mode has ζ_h = 0.09 and the paper's PID (kp = 2 V/mm, kd = 0.021 V.s/mm) is
        // unstable when linearised at rest (a 58 Hz pair at |z| = 1.08 with ts = 1 ms): it
        // limit-cycles at ±2.7 V, P_L swinging ±P_s, whenever the reference is small; the large
        // sine only hides it through the valve's flow-pressure damping. 1e-11 (6 L/min at 10 MPa)
        // gives ζ_h = 1.45 and closed-loop damping 0.26 at rest; 5e-12 would leave the loop on the
        // stability limit.
        /// Internal (cross-port) leakage coefficient C_t of eq. (2) (m3/(s.Pa)).
        c_t = Var::real(1e-11).parameter().unit(&units::M3_PER_S_PA).range(0.0, 1e-8),
        // Table 1 prints "k_v = 3.12e-4 m2" (a copy of A). Sized from the flow: the 002 sine
        // needs 17.6 L/min at P_L = 3 MPa; k = 2e-8 gives 55 L/min at 10 V with no load and
        // 31.7 L/min at 70 bar valve drop (a common servo-valve rating), so the sine needs
        // about 3.5 V and the PID keeps authority in reserve
        // (docs/modeling.md#seed-002-garbled-entries-of-table-1).
        // Range: up to 1e-6, which passes 2700 L/min at 10 V and 21 MPa, more than the largest
        // servo valves; the former 1e-4 (10 m3/s at 10 V and 100 MPa) is no valve.
        /// Valve flow gain k of eq. (5), Q = k*u*sqrt(dp) (m3/(s.V.Pa0.5)).
        k_valve = Var::real(2e-8).parameter().unit(&units::ORIFICE_GAIN_PER_V).range(0.0, 1e-6),
        // Table 1: P_s = 4 MPa. CHANGED to 21 MPa: the sine needs P_L up to 10 MPa (3.1 kN on
        // A), and flow must still pass when P_L is near its peak; 21 MPa is a standard
        // industrial supply (docs/modeling.md#seed-002-table-1-cannot-track-its-references).
        /// Supply pressure P_s (Pa); return at 0 Pa.
        p_s = Var::real(21e6).parameter().unit(&units::PA).range(1e5, 1e8),
        // Not in the paper (static valve, x_v = k_i u). A lag of up to 5 ms would be plausible,
        // but with the paper's PID this plant loses stability at rest above τ_v ≈ 2.5 ms
        // (closed-loop damping 0.26 at 0 ms, 0.11 at 1 ms, 0.03 at 2 ms), so the default is
        // the paper's static valve (docs/modeling.md#seed-002-units-sampling-and-valve).
        /// Valve spool time constant tau_v (s); 0 = static valve as in the paper.
        tau_valve = Var::real(0.0).parameter().unit(&units::S).range(0.0, 1.0),
        // Numerical: laminar/turbulent transition of the orifice root (hydraulics::orifice).
        // 1 bar against drops of 3..21 MPa leaves the flow within 1e-4 of the square-root law;
        // the laminar slope it gives at u = 10 V is a pole at 2.5e4 1/s, inside the sub-step.
        // Range: 0.1 to 10 bar, where real orifices turn laminar; below, the laminar slope
        // k u / sqrt(dp_reg) makes the pressure equation as stiff as the square root's infinite
        // slope the regularisation exists to remove (1 Pa gave poles beyond 1e12 1/s).
        /// Orifice regularisation pressure: laminar below about this drop (Pa).
        dp_reg = Var::real(1e5).parameter().unit(&units::PA).range(1e4, 1e6),
        // Keeps |P_L| <= P_s: with P1 + P2 = P_s (eq. (3)'s symmetric valve), |P_L| > P_s means
        // a chamber below 0 Pa, i.e. cavitation; with the valve closed and the load coasting the
        // compressibility equation alone would drive P_L far beyond. Beyond ±P_s a flow
        // g_limit*(|P_L| - P_s) is bled back (anti-cavitation check plus cross-port relief):
        // 1e-9 passes 60 L/min at 1 MPa over P_s, and its pole 4βe g/V_t = 4e4 1/s is inside
        // the sub-step.
        // Range: 1e-12 (0.06 L/min per MPa) to 1e-8 (600 L/min per MPa). 0 is excluded: without
        // the bleed nothing bounds |P_L| (a chamber below vacuum), and above 1e-8 the bleed
        // alone is a pole beyond 1e8 1/s in a small actuator.
        /// Conductance bleeding pressure beyond +/-P_s (cavitation and relief) (m3/(s.Pa)).
        g_limit = Var::real(1e-9).parameter().unit(&units::M3_PER_S_PA).range(1e-12, 1e-8),
        // Not in the paper. The cylinder cannot travel more than V_t/(2A) = 112 mm from the
        // centre before a chamber empties; the paper's reference peaks at 60 mm and its
        // constraint bounds reach -100/+120 mm. Stops at ±100 mm.
        /// Half stroke: end stops at y = +/-y_stop (m).
        y_stop = Var::real(0.1).parameter().unit(&units::M).range(1e-4, 10.0),
        // A stiff contact: 1e8 N/m deflects 65 µm under the full force A*P_s and rings at
        // sqrt(k/m) = 707 rad/s, well inside the sub-step. 0 disables the stops.
        /// End-stop contact stiffness (N/m); 0 = no end stops.
        k_stop = Var::real(1e8).parameter().unit(&units::N_PER_M).range(0.0, 1e11),
        // Damping ratio 0.35 at m = 200 kg: d = 2*0.35*sqrt(k m). The stop only pushes, never
        // pulls, so the load does not stick to it.
        /// End-stop contact damping (N.s/m).
        d_stop = Var::real(1e5).parameter().unit(&units::N_S_PER_M).range(0.0, 1e9),
        /// Initial position (m).
        y_start = Var::real(0.0).parameter().unit(&units::M).range(-10.0, 10.0),
        /// Initial velocity (m/s).
        y_dot_start = Var::real(0.0).parameter().unit(&units::M_PER_S).range(-100.0, 100.0),
        /// Initial load pressure (Pa).
        p_load_start = Var::real(0.0).parameter().unit(&units::PA).range(-1e8, 1e8),
        // RK4 stability needs |λ dt| < 2.78: the stiffest poles of the defaults are the
        // pressure limit (4e4 1/s) and the orifice's laminar slope (2.5e4 1/s); ω_h = 139.5
        // rad/s and the stop at 707 rad/s are slow. 1e-5 s puts the worst at λ dt = 0.4 and
        // ω_h dt at 1.4e-3 (accurate to ~1e-12 per period); 100 sub-steps per 1 ms step.
        // The sub-step actually taken is at most 1/λ_max, λ_max the plant's stiffest-mode
        // estimate (`Params::stiffest_rate`), so that a larger max_substep or stiffer parameters
        // never leave RK4's stability region; for the defaults 1/λ_max = 15 µs and this cap
        // rules.
        /// Largest internal RK4 sub-step of the fixed mode (s).
        max_substep = Var::real(1e-5).parameter().unit(&units::S).range(1e-8, 1e-3),
        /// Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps.
        adaptive = Var::boolean(false).parameter(),
        /// Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|).
        rel_tol = Var::real(crate::substeps::REL_TOL).parameter().unit(&units::ONE).range(1e-12, 1e-2),
    }
}

/// Parameter sets whose stiffest mode is beyond this rate (1/s) are refused at initialisation:
/// a fixed-step RK4 would need more than 1e5 sub-steps per 1 ms communication step. No
/// hydraulic servo has a mode near 16 MHz; such a set is a combination of extremes (a gram of
/// mass on a large ram, a tiny volume behind a huge valve).
pub const MAX_STIFFEST_RATE: f64 = 1e8;

/// The parameters, read once per call.
#[derive(Debug, Clone, Copy)]
struct Params {
    m: f64,
    area: f64,
    v_t: f64,
    beta_e: f64,
    b: f64,
    k_spring: f64,
    c_t: f64,
    k_v: f64,
    p_s: f64,
    tau_v: f64,
    dp_reg: f64,
    g_limit: f64,
    y_stop: f64,
    k_stop: f64,
    d_stop: f64,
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
            area: v.real(V::area),
            v_t: v.real(V::v_t),
            beta_e: v.real(V::beta_e),
            b: v.real(V::b_visc),
            k_spring: v.real(V::k_spring),
            c_t: v.real(V::c_t),
            k_v: v.real(V::k_valve),
            p_s: v.real(V::p_s),
            tau_v: v.real(V::tau_valve),
            dp_reg: v.real(V::dp_reg),
            g_limit: v.real(V::g_limit),
            y_stop: v.real(V::y_stop),
            k_stop: v.real(V::k_stop),
            d_stop: v.real(V::d_stop),
        }
    }

    /// Eq. (5): `Q_L = k u_v sqrt(P_s − sign(u_v) P_L)`, with the root regularised and signed
    /// (`hydraulics::orifice`). The paper's root would be imaginary for `P_L > P_s`; a real
    /// orifice then passes flow backwards, and the signed root does exactly that, which also
    /// pulls `P_L` back below `P_s` whenever the valve is open. Near a zero drop the flow is
    /// laminar, so the slope stays finite. `sign(0) = 0` per eq. (4); `Q_L` is continuous in
    /// `u_v` because it vanishes at `u_v = 0` from both sides.
    fn load_flow(&self, u_v: f64, p_l: f64) -> f64 {
        orifice_flow(self.k_v, u_v, self.p_s - sign(u_v) * p_l, self.dp_reg)
    }

    /// End-stop force (N): a spring-damper beyond ±`y_stop` that only pushes the load back.
    fn stop_force(&self, y: f64, y_dot: f64) -> f64 {
        let depth = dead_zone(y, self.y_stop);
        if self.k_stop <= 0.0 || depth == 0.0 {
            return 0.0;
        }
        let f = -(self.k_stop * depth + self.d_stop * y_dot);
        // Above the upper stop the force may only be negative, below the lower only positive.
        if depth > 0.0 {
            f.min(0.0)
        } else {
            f.max(0.0)
        }
    }

    /// An upper estimate of the plant's stiffest rate |λ| (1/s), from the Jacobian of
    /// [`Params::derivatives`]: the pressure equation's own rate `4βe/V_t (C_t + g_limit +
    /// k U_rated / sqrt(dp_reg))` (leakage, bleed beyond ±P_s, and the orifice's steepest
    /// slope, its laminar one at zero drop), the mass's real rates `(B + d_stop)/m`, its
    /// oscillations `sqrt((K + k_stop)/m)` and the hydraulic mode `ω_h = sqrt(4βe A²/(V_t m))`,
    /// and the valve lag `1/τ_v`; summed, so that no combination is underestimated.
    pub fn stiffest_rate(&self) -> f64 {
        let gain = 4.0 * self.beta_e / self.v_t;
        let pressure = gain * (self.c_t + self.g_limit + self.k_v * U_RATED / self.dp_reg.sqrt());
        let friction = (self.b + self.d_stop) / self.m;
        let spring = ((self.k_spring + self.k_stop) / self.m).sqrt();
        let hydraulic = (gain * self.area * self.area / self.m).sqrt();
        let valve = if self.tau_v > 0.0 {
            1.0 / self.tau_v
        } else {
            0.0
        };
        pressure + friction + spring + hydraulic + valve
    }

    /// The state derivative of eq. (6), extended by the valve lag.
    fn derivatives(&self, x: &[f64; 4], u: f64, f_ext: f64) -> [f64; 4] {
        let [y, y_dot, p_l, u_v] = *x;
        let q_l = self.load_flow(u_v, p_l);
        // Eq. (1), with the paper's disturbance f = f_ext plus the end-stop force.
        let f = f_ext + self.stop_force(y, y_dot);
        let y_ddot = (self.area * p_l - self.b * y_dot - self.k_spring * y + f) / self.m;
        // Pressure limit (see `g_limit`): bleed what lies beyond ±P_s.
        let q_lim = -self.g_limit * dead_zone(p_l, self.p_s);
        // Eq. (2) solved for dP_L/dt.
        let p_dot =
            4.0 * self.beta_e / self.v_t * (-self.area * y_dot - self.c_t * p_l + q_l + q_lim);
        // Valve lag; with tau_v = 0 the step sets u_v = u and its rate is zero.
        let u_v_dot = hydraulics::lag_rate(u_v, u, self.tau_v);
        [y_dot, y_ddot, p_dot, u_v_dot]
    }
}

/// The seed-002 servo plant. The state array is the whole model state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Servo002 {
    /// `[y (m), ẏ (m/s), P_L (Pa), u_v (V)]`.
    x: [f64; 4],
    /// Whether the load was on an end stop after the last step (for the contact events).
    at_stop: bool,
    /// The adaptive sub-step proposed for the next communication step.
    memory: StepMemory,
}

impl Servo002 {
    /// The state `[y (m), ẏ (m/s), P_L (Pa), u_v (V)]`.
    pub fn state(&self) -> [f64; 4] {
        self.x
    }

    fn write_outputs(&self, values: &mut Values<V>, p: &Params) {
        let [y, y_dot, p_l, u_v] = self.x;
        values.set_real(V::y, y);
        values.set_real(V::y_dot, y_dot);
        values.set_real(V::p_load, p_l);
        values.set_real(V::q_load, p.load_flow(u_v, p_l));
        values.set_real(V::force, p.area * p_l);
        values.set_real(V::u_valve, u_v);
    }
}

fn command(values: &Values<V>) -> f64 {
    saturate(values.real(V::u), -U_RATED, U_RATED)
}

impl Model for Servo002 {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "servo002",
        name: "Seed 002 hydraulic servo (valve-controlled 1-DOF mass)",
        description: "1-DOF valve-controlled hydraulic servo of seed 002, eqs. (1)-(6): mass, \
                      symmetric cylinder with leakage, four-way servo valve",
        seed: "002",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 2,
        documentation: "A mass m on a symmetric cylinder of area A driven by a four-way servo \
            valve. Load: m y'' = A P_L - B y' - K y + f (1). Pressure: (V_t/4 beta_e) P_L' = \
            -A y' - C_t P_L + Q_L (2). Valve: Q_L = k u sqrt(P_s - sign(u) P_L) (5), with the \
            root signed and regularised below dp_reg so that flow reverses when P_L exceeds \
            P_s, and an optional spool lag tau_valve (0: static valve as in the paper). \
            Pressure beyond +/-P_s is bled through g_limit (cavitation), and end stops at \
            +/-y_stop act as a stiff spring-damper. Table 1 of the paper is not self-consistent \
            (P_s = 4 MPa cannot produce the force its sine needs; K, C_t and k_v are garbled): \
            the defaults use P_s = 21 MPa, k = 2e-8 m3/(s.V.Pa0.5), K = 0 and C_t = 1e-11 \
            m3/(s.Pa), which the paper's PID gains need to be stable at rest. Integrated with \
            fixed-step RK4 in sub-steps of at most max_substep, inputs held over each \
            communication step. One step takes at most \
            10^6 sub-steps (at most 10 s with the default max_substep); a longer step is \
            discarded with a message naming the largest step accepted. With adaptive = true \
            the sub-steps are Bogacki-Shampine 3(2) under error control at rel_tol instead \
            (their step-size memory is part of the FMU state).",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Servo002 {
            x: [0.0; 4],
            at_stop: false,
            memory: StepMemory::default(),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, _ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Params::read(values);
        let rate = p.stiffest_rate();
        if rate.is_nan() || rate > MAX_STIFFEST_RATE {
            return Err(format!(
                "the parameters give a stiffest mode of {rate:e} 1/s (m, area, v_t, beta_e, \
                 b_visc, k_spring, c_t, k_valve, dp_reg, g_limit, k_stop, d_stop, tau_valve), \
                 beyond the {MAX_STIFFEST_RATE:e} 1/s a fixed-step RK4 plant can follow; no \
                 hydraulic servo is that stiff"
            ));
        }
        // The valve starts at rest at the commanded position (the lag's equilibrium).
        self.x = [
            values.real(V::y_start),
            values.real(V::y_dot_start),
            values.real(V::p_load_start),
            command(values),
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
        let f_ext = values.real(V::f_ext);
        let mut x0 = self.x;
        if p.tau_v <= 0.0 {
            // Static valve: the spool is where the command puts it.
            x0[3] = u;
        }
        let rhs = |_t: f64, x: &[f64; 4]| p.derivatives(x, u, f_ext);
        let scale = [0.01, 0.1, p.p_s, U_RATED];
        let (x1, memory, _) = Numerics::read(values, V::adaptive, V::rel_tol, V::max_substep)
            .rule(self.memory, || Ok(p.stiffest_rate()), scale)
            .and_then(|how| advance(&rhs, &|_: &mut [f64; 4]| {}, t, &x0, h, &how, self.memory))
            // On an error nothing is committed: the instance keeps its state at t.
            .map_err(|e| StepError::Discard(format!("servo002: {e}")))?;
        self.x = x1;
        self.memory = memory;
        self.at_stop = p
            .stops()
            .report(ctx, "servo002", "load", self.at_stop, x1[0], t + h);
        self.write_outputs(values, &p);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let p = Params::read(values);
        p.stops().check_start(values.real(V::y_start))?;
        let p0 = values.real(V::p_load_start);
        if p0.abs() > p.p_s {
            return Err(format!(
                "p_load_start = {p0} Pa exceeds the supply pressure p_s = {} Pa",
                p.p_s
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type Run = fmu_core::testing::Run<Servo002>;

    /// What these tests read and set on a [`Run`] beyond `get`.
    trait RunExt {
        fn y(&self) -> f64;
    }

    impl RunExt for Run {
        fn y(&self) -> f64 {
            self.values.real(V::y)
        }
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Servo002>().unwrap();
    }

    /// The paper's numbers quoted in the comments follow from the defaults.
    #[test]
    fn derived_numbers_in_the_comments() {
        let p = Params::read(&Values::<V>::start());
        let w_h = (4.0 * p.beta_e * p.area * p.area / (p.v_t * p.m)).sqrt();
        assert!((w_h - 139.5).abs() < 0.1, "{w_h}");
        let no_load = p.k_v * U_RATED * p.p_s.sqrt() * 6e4;
        assert!((no_load - 55.0).abs() < 0.1, "{no_load} L/min");
        assert!((p.v_t / (2.0 * p.area) - 0.112).abs() < 1e-3);
    }

    #[test]
    fn zero_input_rest_stays_at_rest() {
        let mut r = Run::new(|_| {});
        for _ in 0..1000 {
            r.step(1e-3);
        }
        for v in [V::y, V::y_dot, V::p_load, V::q_load, V::force] {
            assert_eq!(r.values.real(v), 0.0, "{v:?}");
        }
    }

    /// Open loop, u = 1 V: the load accelerates in +y and settles at the velocity where the
    /// valve flow feeds the ram, the leakage and the friction load:
    /// A v + C_t P_L = k u sqrt(P_s - P_L), P_L = B v / A.
    #[test]
    fn positive_command_gives_the_steady_velocity() {
        let mut r = Run::new(|v| v.set_real(V::u, 1.0));
        for _ in 0..200 {
            r.step(1e-3);
        }
        let p = Params::read(&r.values);
        let v = r.values.real(V::y_dot);
        assert!(v > 0.0 && r.y() > 0.0);
        let p_l = p.b * v / p.area;
        let balance = p.area * v + p.c_t * p_l - p.k_v * 1.0 * (p.p_s - p_l).sqrt();
        assert!(
            balance.abs() < 1e-3 * p.area * v,
            "flow balance off by {balance} m3/s"
        );
        assert!((r.values.real(V::p_load) - p_l).abs() < 1e-3 * p_l);
        // And the mirror image for u = -1 V.
        let mut n = Run::new(|v| v.set_real(V::u, -1.0));
        for _ in 0..200 {
            n.step(1e-3);
        }
        assert!((n.values.real(V::y_dot) + v).abs() < 1e-9 * v);
    }

    /// Communication steps of 0.1, 1 and 10 ms with a command that drives the load into both
    /// end stops: finite, within the stroke, pressure within the supply.
    #[test]
    fn stable_for_communication_steps_from_0_1_to_10_ms() {
        for &h in &[1e-4, 1e-3, 1e-2] {
            let mut r = Run::new(|_| {});
            let n = (2.0_f64 / h).round() as usize;
            let mut max_p = 0.0f64;
            for k in 0..n {
                let t = k as f64 * h;
                // 10 V square wave of period 1 s: full speed into a stop and back.
                let u = if (t % 1.0) < 0.5 { 10.0 } else { -10.0 };
                r.values.set_real(V::u, u);
                r.step(h);
                let (y, p_l) = (r.y(), r.values.real(V::p_load));
                assert!(y.is_finite() && p_l.is_finite(), "h = {h}, t = {t}");
                // An impact at about 2 m/s pushes the 1e8 N/m stop in by about 1 mm.
                assert!(y.abs() < 0.1 + 2e-3, "h = {h}: y = {y}");
                max_p = max_p.max(p_l.abs());
            }
            assert!(max_p < 1.05 * 21e6, "h = {h}: |P_L| reached {max_p} Pa");
            assert!(
                max_p > 0.9 * 21e6,
                "h = {h}: the stop must load the cylinder"
            );
            assert!(
                r.events.iter().any(|e| e.contains("end stop")),
                "{:?}",
                r.events
            );
        }
    }

    /// With a command sampled and held at each communication point, y(t) converges as the
    /// communication step shrinks: the h/2-vs-h/4 difference is smaller than h-vs-h/2
    /// (first order: the hold error halves).
    #[test]
    fn converges_as_the_communication_step_shrinks() {
        let run = |h: f64| -> Vec<f64> {
            let mut r = Run::new(|_| {});
            let n = (0.4_f64 / h).round() as usize;
            let every = (4e-3_f64 / h).round() as usize;
            let mut out = Vec::new();
            for k in 0..n {
                let t = k as f64 * h;
                r.values
                    .set_real(V::u, 3.0 * (2.0 * core::f64::consts::PI * 5.0 * t).sin());
                r.values.set_real(
                    V::f_ext,
                    500.0 * (2.0 * core::f64::consts::PI * 3.0 * t).cos(),
                );
                r.step(h);
                if (k + 1) % every == 0 {
                    out.push(r.y());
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
    }

    /// A clone taken mid-run (what fmi2GetFMUstate stores) continues bit for bit.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let mut r = Run::new(|v| v.set_real(V::tau_valve, 2e-3));
        r.values.set_real(V::u, 4.0);
        for _ in 0..50 {
            r.step(1e-3);
        }
        let saved = (r.model.clone(), r.values.clone(), r.t);
        let bytes = serde_json::to_string(&r.model).unwrap();
        for _ in 0..50 {
            r.step(1e-3);
        }
        let mut s = Run::new(|_| {});
        s.model = serde_json::from_str(&bytes).unwrap();
        assert_eq!(s.model, saved.0);
        s.values = saved.1;
        s.t = saved.2;
        for _ in 0..50 {
            s.step(1e-3);
        }
        assert_eq!(s.model.state(), r.model.state());
    }

    /// The valve lag delays the spool: after one time constant it has covered 63 %.
    #[test]
    fn valve_lag_is_first_order() {
        let mut r = Run::new(|v| v.set_real(V::tau_valve, 5e-3));
        r.values.set_real(V::u, 2.0);
        for _ in 0..5 {
            r.step(1e-3);
        }
        let u_v = r.values.real(V::u_valve);
        assert!((u_v - 2.0 * (1.0 - (-1.0f64).exp())).abs() < 1e-9, "{u_v}");
    }

    /// On the end stop at full command the load rests where the stop balances A*P_L, and P_L
    /// sits where the valve flow equals the leakage: Q_L(u, P_L) = C_t P_L (about 1.1 MPa below
    /// P_s with the default leakage).
    #[test]
    fn end_stop_holds_against_full_command() {
        let mut r = Run::new(|v| v.set_real(V::u, 10.0));
        for _ in 0..1000 {
            r.step(1e-3);
        }
        let p = Params::read(&r.values);
        let p_l = r.values.real(V::p_load);
        let balance = p.load_flow(10.0, p_l) - p.c_t * p_l;
        assert!(balance.abs() < 1e-6 * p.c_t * p_l, "{balance}");
        assert!(p_l > 0.9 * p.p_s && p_l < p.p_s);
        let deflection = p.area * p_l / p.k_stop;
        assert!((r.y() - (p.y_stop + deflection)).abs() < 1e-9, "{}", r.y());
        assert!(r.values.real(V::y_dot).abs() < 1e-9);
    }

    /// The stiffness guard leaves the defaults alone (their 1/λ_max = 15 µs is above the
    /// 10 µs max_substep, so the sub-steps, and every result, are as before), keeps a coarse
    /// max_substep stable, and refuses parameter sets no fixed-step plant can follow.
    #[test]
    fn sub_step_follows_the_stiffest_mode() {
        let p = Params::read(&Values::<V>::start());
        let rate = p.stiffest_rate();
        assert!((6e4..7e4).contains(&rate), "{rate}");
        assert_eq!(
            Numerics::fixed(1e-5).rule(StepMemory::default(), || Ok(rate), [1.0; 4]),
            Ok(hydraulics::Substeps::Fixed { max_substep: 1e-5 })
        );
        // max_substep = 1 ms alone would be RK4-unstable (λ dt = 67 for the pressure bleed).
        let mut r = Run::new(|v| {
            v.set_boolean(V::adaptive, false);
            v.set_real(V::max_substep, 1e-3);
        });
        for k in 0..500 {
            r.values
                .set_real(V::u, if (k / 100) % 2 == 0 { 10.0 } else { -10.0 });
            r.step(1e-3);
            let (y, p_l) = (r.y(), r.values.real(V::p_load));
            assert!(
                y.is_finite() && p_l.abs() < 1.05 * 21e6,
                "k = {k}: y {y}, P_L {p_l}"
            );
        }
        let mut v = Values::<V>::start();
        v.set_real(V::v_t, 1e-6);
        v.set_real(V::m, 1e-3);
        v.set_real(V::b_visc, 1e7);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut model = Servo002::instantiate(&v, &mut ctx).unwrap();
        let e = model.initialize(&mut v, &mut ctx).unwrap_err();
        assert!(e.contains("stiffest mode"), "{e}");
    }

    #[test]
    fn validate_rejects_inconsistent_starts() {
        let mut v = Values::<V>::start();
        v.set_real(V::y_start, 0.2);
        assert!(Servo002::validate(&v).unwrap_err().contains("y_start"));
        v.set_real(V::k_stop, 0.0);
        assert!(Servo002::validate(&v).is_ok());
        v.set_real(V::p_load_start, 3e7);
        assert!(Servo002::validate(&v).unwrap_err().contains("p_load_start"));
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
