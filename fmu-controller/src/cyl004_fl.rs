//! Seed 004: the cascade controller of Sec. 3 — a computed-force outer loop on the mechanics
//! (eqs. (10)-(11)) and a feedback-linearisation inner loop on the hydraulic force (eq. (15)) —
//! with two inversions of the hydraulic subsystem sharing all the rest of the code:
//!
//! - **FL-analytic** (`cyl004_fl`, [`Cyl004Fl`]): `b⁻¹` of eq. (15) from the model at the
//!   nominal parameters (Table 1);
//! - **FL-neural** (`cyl004_fl_nn`, [`Cyl004FlNn`]): `b⁻¹` replaced by the network
//!   `Ω(y, ẏ, p1, p2, T)` of eq. (17), weights from a JSON file in the FMU's resources
//!   (the paper's appendix by default).
//!
//! ```text
//! (10)  ỹ = y − y_d,  ẏ_r = ẏ_d − λ ỹ,  z = ỹ' + λ ỹ
//! (11)  F_Hd = M ÿ_r − K_d z + B ẏ                                  ÿ_r = ÿ_d − λ ỹ'
//!       Ḟ_Hd = M y⃛_r − K_d ż + B ÿ                                  y⃛_r = y⃛_d − λ ỹ''
//! (13)  f = (A1² f1 + A2² f2) ẏ,  b = A1 f1 K_v g1 + A2 f2 K_v g2,   f1 = β/(V10 + A1 y),
//!                                                                    f2 = β/(V20 − A2 y)
//! (15)  u = b⁻¹ [Ḟ_Hd − K_p F̃_H + f],   F̃_H = F_H − F_Hd,  F_H = p1 A1 − p2 A2
//! (17)  u = Ω(y, ẏ, p1, p2, T) [Ḟ_Hd − K_p F̃_H + f]
//! ```
//!
//! With perfect inversion the closed loop is `M ż = −K_d z + F̃_H` (23) and
//! `dF̃_H/dt = −K_p F̃_H` (24): the force error decays at K_p, z at K_d/M = 344 1/s, and the
//! position error follows `ỹ' = −λ ỹ + z`.
//!
//! **Gains and their units** (Sec. 6 prints "K_d = 5000 s⁻¹, λ = 150 s⁻¹, K_p = 200 s⁻¹"):
//! K_d multiplies the velocity-like error z (m/s) and gives a force, so it is 5000 N·s/m;
//! λ = 150 1/s; K_p multiplies a force error to give a force rate, 200 1/s.
//!
//! **What the paper leaves open, and the choices made here** (each also beside its code):
//! - The acceleration ÿ in Ḟ_Hd (and in ż, y⃛_r) is not measured: it is taken from eq. (1) with
//!   the measured force and the nominal mechanics, `ÿ = (F_H − B ẏ)/M` (F_D = 0). The paper
//!   assumes the mechanical parameters known (Sec. 5), so this adds no new uncertainty.
//! - The g of eq. (15) depend on the line losses `l = R|Q|`, i.e. on the flow the command is
//!   about to cause. b must be a function of the state (eq. (15); the network that replaces it
//!   has no u input), so the flows are the ones the velocity implies, `Q1 = A1 ẏ`,
//!   `Q2 = A2 ẏ` (exact in steady motion): `g1 = sqrt(p_s − p1 − R1 A1 |ẏ|)` for a positive
//!   command, etc. The branch of eq. (5) is the sign of the command, which is the sign of
//!   `[Ḟ_Hd − K_p F̃_H + f]` because b > 0. Root arguments are floored at `dp_min` so that b⁻¹
//!   stays finite (the command saturates at ±10 V anyway).
//! - The network's branch is the sign of ẏ (appendix: "Tables 10-13 when ẏ ≥ 0"). Its output
//!   is floored at `omega_min` > 0 so that it can never reverse the command's sign.
//! - Sampling: every `ts` (0.5 ms, the paper's control period) with the shared
//!   [`SampleClock`]; the command is held in between and saturated at [u_min, u_max].

use crate::cyl004::{cyl004_variables, Cyl004Inputs, Cyl004Vars, U_RATED};
use crate::mlp::WeightsFile;
use crate::sampling::SampleClock;
use crate::servo::{report_saturation, saturation_side};
use fmu_core::units::{self, DisplayUnit, Unit};
use fmu_core::{Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use hydraulics::oil::ZERO_CELSIUS;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Force rate, N/s.
pub const N_PER_S: Unit = Unit {
    name: "N/s",
    base: [1, 1, -3, 0, 0, 0, 0, 0],
    display: &[DisplayUnit {
        name: "kN/s",
        factor: 1e-3,
        offset: 0.0,
    }],
};
/// The inverse b⁻¹ and Ω: volts per force rate, V/(N/s) = V.s/N = m/A.
pub const V_PER_N_PER_S: Unit = Unit {
    name: "V/(N/s)",
    base: [0, 1, 0, -1, 0, 0, 0, 0],
    display: &[],
};
/// Linear line resistance, Pa.s/m3.
pub const PA_S_PER_M3: Unit = Unit {
    name: "Pa.s/m3",
    base: [1, -4, -1, 0, 0, 0, 0, 0],
    display: &[],
};

/// The Table 1 valve gain `sqrt(2)·15.11e-9 m3/(s.V.Pa0.5)`.
pub const K_V_TABLE1: f64 = core::f64::consts::SQRT_2 * 15.11e-9;

/// Declares an FL controller's variables: the cyl004 interface, the cascade's gains, sampling,
/// limits and nominal mechanics/volumes (shared by both inversions), then the entries given;
/// implements [`FlVars`].
macro_rules! fl_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($body:tt)* }
    ) => {
        cyl004_variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- locals (values of the last sample) ------------------------------------
                /// Desired hydraulic force F_Hd of eq. (11) (N).
                f_hd = Var::REAL.local().discrete().unit(&units::N),
                /// Its time derivative dF_Hd/dt (N/s).
                f_hd_dot = Var::REAL.local().discrete().unit(&N_PER_S),
                /// Force error F_H - F_Hd (N).
                f_h_error = Var::REAL.local().discrete().unit(&units::N),
                /// Auxiliary error z = dy~/dt + lambda y~ of eq. (10) (m/s).
                z = Var::REAL.local().discrete().unit(&units::M_PER_S),
                /// The bracket of eq. (15), dF_Hd/dt - K_p F~_H + f (N/s).
                w = Var::REAL.local().discrete().unit(&N_PER_S),
                /// The inverse used: b^-1 (eq. (15)) or Omega (eq. (17)) (V/(N/s)).
                inverse = Var::REAL.local().discrete().unit(&V_PER_N_PER_S),
                /// Command before saturation (V).
                u_unsat = Var::REAL.local().discrete().unit(&units::V),

                // ----- parameters: gains (Sec. 6) -------------------------------------------
                // Paper: "K_d = 5000 s^-1"; as the gain on z (m/s) giving a force: N.s/m.
                /// Outer-loop gain K_d of eq. (11) (N.s/m).
                k_d = Var::real(5000.0).tunable().unit(&units::N_S_PER_M).range(0.0, 1e8),
                // Paper: lambda = 150 s^-1.
                /// Sliding-surface slope lambda of eq. (10) (1/s).
                lambda = Var::real(150.0).tunable().unit(&units::PER_S).range(0.0, 1e5),
                // Paper: "K_p = 200 s^-1" on the force error: 1/s.
                /// Inner-loop force gain K_p of eq. (15) (1/s).
                k_p = Var::real(200.0).tunable().unit(&units::PER_S).range(0.0, 1e6),
                // Paper Sec. 2: "Processing sample time for the control loop is 0.5 ms".
                /// Sample time ts (s); 0 = sample at every communication point.
                ts = Var::real(5e-4).parameter().unit(&units::S).range(0.0, 10.0),
                /// Lower command limit u_min (V).
                u_min = Var::real(-U_RATED).tunable().unit(&units::V).range(-U_RATED, U_RATED),
                /// Upper command limit u_max (V).
                u_max = Var::real(U_RATED).tunable().unit(&units::V).range(-U_RATED, U_RATED),

                // ----- parameters: nominal plant (Table 1) ----------------------------------
                /// Nominal moving mass M (kg).
                m_nom = Var::real(14.54).parameter().unit(&units::KG).range(1e-3, 1e5),
                /// Nominal viscous friction B (N.s/m).
                b_nom = Var::real(3600.0).parameter().unit(&units::N_S_PER_M).range(0.0, 1e7),
                /// Nominal piston area A1 (m2).
                a1 = Var::real(4.91e-4).parameter().unit(&units::M2).range(1e-7, 1.0),
                /// Nominal annulus area A2 (m2).
                a2 = Var::real(2.37e-4).parameter().unit(&units::M2).range(1e-7, 1.0),
                /// Nominal volume of side 1 at mid-stroke V10 (m3).
                v10 = Var::real(1.2446e-4).parameter().unit(&units::M3).range(1e-8, 1.0),
                /// Nominal volume of side 2 at mid-stroke V20 (m3).
                v20 = Var::real(9.906e-5).parameter().unit(&units::M3).range(1e-8, 1.0),
                /// Nominal bulk modulus beta (Pa).
                beta_nom = Var::real(1e9).parameter().unit(&units::PA).range(1e7, 1e10),

                $($body)*
            }
        }

        impl FlVars for $name {
            const K_D: Self = $name::k_d;
            const LAMBDA: Self = $name::lambda;
            const K_P: Self = $name::k_p;
            const TS: Self = $name::ts;
            const U_MIN: Self = $name::u_min;
            const U_MAX: Self = $name::u_max;
            const M_NOM: Self = $name::m_nom;
            const B_NOM: Self = $name::b_nom;
            const A1: Self = $name::a1;
            const A2: Self = $name::a2;
            const V10: Self = $name::v10;
            const V20: Self = $name::v20;
            const BETA_NOM: Self = $name::beta_nom;
            const F_HD: Self = $name::f_hd;
            const F_HD_DOT: Self = $name::f_hd_dot;
            const F_H_ERROR: Self = $name::f_h_error;
            const Z: Self = $name::z;
            const W: Self = $name::w;
            const INVERSE: Self = $name::inverse;
            const U_UNSAT: Self = $name::u_unsat;
        }
    };
}

/// The shared variables of an FL controller, by role.
pub trait FlVars: Cyl004Vars {
    const K_D: Self;
    const LAMBDA: Self;
    const K_P: Self;
    const TS: Self;
    const U_MIN: Self;
    const U_MAX: Self;
    const M_NOM: Self;
    const B_NOM: Self;
    const A1: Self;
    const A2: Self;
    const V10: Self;
    const V20: Self;
    const BETA_NOM: Self;
    const F_HD: Self;
    const F_HD_DOT: Self;
    const F_H_ERROR: Self;
    const Z: Self;
    const W: Self;
    const INVERSE: Self;
    const U_UNSAT: Self;
}

/// Gains, limits and the nominal mechanics and volumes of the cascade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CascadeParams {
    pub k_d: f64,
    pub lambda: f64,
    pub k_p: f64,
    pub ts: f64,
    pub u_min: f64,
    pub u_max: f64,
    pub m: f64,
    pub b: f64,
    pub a1: f64,
    pub a2: f64,
    pub v10: f64,
    pub v20: f64,
    pub beta: f64,
}

impl CascadeParams {
    pub fn read<V: FlVars>(v: &Values<V>) -> CascadeParams {
        CascadeParams {
            k_d: v.real(V::K_D),
            lambda: v.real(V::LAMBDA),
            k_p: v.real(V::K_P),
            ts: v.real(V::TS),
            u_min: v.real(V::U_MIN),
            u_max: v.real(V::U_MAX),
            m: v.real(V::M_NOM),
            b: v.real(V::B_NOM),
            a1: v.real(V::A1),
            a2: v.real(V::A2),
            v10: v.real(V::V10),
            v20: v.real(V::V20),
            beta: v.real(V::BETA_NOM),
        }
    }

    /// `(f1, f2)` of eq. (12) at position `y` (Pa/m³); the volumes are floored at 1e-3 of their
    /// mid-stroke value so that a measurement beyond the stroke cannot divide by zero.
    pub fn f12(&self, y: f64) -> (f64, f64) {
        (
            self.beta / (self.v10 + self.a1 * y).max(1e-3 * self.v10),
            self.beta / (self.v20 - self.a2 * y).max(1e-3 * self.v20),
        )
    }
}

/// The terms of one evaluation of the cascade.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Cascade {
    /// F_Hd (N), dF_Hd/dt (N/s), F_H − F_Hd (N), z (m/s).
    pub f_hd: f64,
    pub f_hd_dot: f64,
    pub f_h_error: f64,
    pub z: f64,
    /// `f` of eq. (13) (N/s) and the bracket `w = Ḟ_Hd − K_p F̃_H + f` of eq. (15) (N/s).
    pub f: f64,
    pub w: f64,
}

/// Eqs. (10)-(15) up to the inversion: everything but `b⁻¹`.
pub fn cascade(p: &CascadeParams, inp: &Cyl004Inputs) -> Cascade {
    let [x_d, x_d_dot, x_d_ddot, x_d_dddot] = inp.x_d;
    let f_h = inp.p1 * p.a1 - inp.p2 * p.a2;
    // The acceleration from eq. (1) with the measured force and the nominal mechanics (F_D = 0).
    let y_ddot = (f_h - p.b * inp.y_dot) / p.m;
    let (e, e_dot, e_ddot) = (inp.y - x_d, inp.y_dot - x_d_dot, y_ddot - x_d_ddot);
    // Eq. (10) and its derivatives.
    let y_r_ddot = x_d_ddot - p.lambda * e_dot;
    let y_r_dddot = x_d_dddot - p.lambda * e_ddot;
    let z = e_dot + p.lambda * e;
    let z_dot = e_ddot + p.lambda * e_dot;
    // Eq. (11) and its derivative.
    let f_hd = p.m * y_r_ddot - p.k_d * z + p.b * inp.y_dot;
    let f_hd_dot = p.m * y_r_dddot - p.k_d * z_dot + p.b * y_ddot;
    let f_h_error = f_h - f_hd;
    // Eqs. (12)-(13).
    let (f1, f2) = p.f12(inp.y);
    let f = (p.a1 * p.a1 * f1 + p.a2 * p.a2 * f2) * inp.y_dot;
    Cascade {
        f_hd,
        f_hd_dot,
        f_h_error,
        z,
        f,
        w: f_hd_dot - p.k_p * f_h_error + f,
    }
}

/// The valve and line parameters of the analytic inverse (Table 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValveParams {
    pub k_v: f64,
    pub p_s: f64,
    /// Line resistances R1..R4 of l1..l4 (Pa·s/m³).
    pub r: [f64; 4],
    /// Floor of the root arguments (Pa).
    pub dp_min: f64,
}

/// `b` of eq. (13)/(15) (N/(s·V)) at the state of `inp`, for a command of sign `positive`, with
/// the line losses of the flows the velocity implies (see the module documentation).
pub fn analytic_b(
    p: &CascadeParams,
    valve: &ValveParams,
    inp: &Cyl004Inputs,
    positive: bool,
) -> f64 {
    let (f1, f2) = p.f12(inp.y);
    let (q1, q2) = (p.a1 * inp.y_dot.abs(), p.a2 * inp.y_dot.abs());
    let [r1, r2, r3, r4] = valve.r;
    let root = |dp: f64| dp.max(valve.dp_min).sqrt();
    let (g1, g2) = if positive {
        (root(valve.p_s - inp.p1 - r1 * q1), root(inp.p2 - r4 * q2))
    } else {
        (root(inp.p1 - r3 * q1), root(valve.p_s - inp.p2 - r2 * q2))
    };
    p.a1 * f1 * valve.k_v * g1 + p.a2 * f2 * valve.k_v * g2
}

/// The last sample: the cascade's terms, the inverse used and the command.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
struct Terms {
    cascade: Cascade,
    inverse: f64,
    u_unsat: f64,
    u: f64,
}

/// What both FL controllers keep between samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlCore {
    clock: SampleClock,
    terms: Terms,
    /// −1 at u_min, +1 at u_max, 0 inside (for the events).
    saturated: i8,
}

impl FlCore {
    fn fresh(t0: f64) -> FlCore {
        FlCore {
            clock: SampleClock::new(t0),
            terms: Terms::default(),
            saturated: 0,
        }
    }

    /// The held command (V).
    pub fn command(&self) -> f64 {
        self.terms.u
    }

    fn compute(
        p: &CascadeParams,
        inp: &Cyl004Inputs,
        inverse: &dyn Fn(&Cyl004Inputs, &Cascade) -> f64,
    ) -> Terms {
        let c = cascade(p, inp);
        let inv = inverse(inp, &c);
        let u_unsat = inv * c.w;
        Terms {
            cascade: c,
            inverse: inv,
            u_unsat,
            u: u_unsat.clamp(p.u_min, p.u_max),
        }
    }

    fn write<V: FlVars>(&self, values: &mut Values<V>, e: f64) {
        let t = &self.terms;
        values.set_real(V::U, t.u);
        values.set_real(V::E, e);
        values.set_real(V::F_HD, t.cascade.f_hd);
        values.set_real(V::F_HD_DOT, t.cascade.f_hd_dot);
        values.set_real(V::F_H_ERROR, t.cascade.f_h_error);
        values.set_real(V::Z, t.cascade.z);
        values.set_real(V::W, t.cascade.w);
        values.set_real(V::INVERSE, t.inverse);
        values.set_real(V::U_UNSAT, t.u_unsat);
    }

    /// `initialize`: the outputs are the command the first sample would give with the initial
    /// inputs; the state stays before that sample (which the step at t_start takes), so calling
    /// it again gives the same result.
    fn initialize<V: FlVars>(
        &mut self,
        values: &mut Values<V>,
        t0: f64,
        inverse: &dyn Fn(&Cyl004Inputs, &Cascade) -> f64,
    ) -> Result<(), String> {
        validate_limits(values)?;
        let p = CascadeParams::read(values);
        let inp = Cyl004Inputs::read(values);
        *self = FlCore::fresh(t0);
        let mut preview = self.clone();
        preview.terms = Self::compute(&p, &inp, inverse);
        preview.write(values, inp.error());
        Ok(())
    }

    fn step<V: FlVars>(
        &mut self,
        name: &str,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
        inverse: &dyn Fn(&Cyl004Inputs, &Cascade) -> f64,
    ) -> Result<(), StepError> {
        StepError::check_interval(name, t, h)?;
        let p = CascadeParams::read(values);
        let inp = Cyl004Inputs::read(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let terms = Self::compute(&p, &inp, inverse);
            if !terms.u_unsat.is_finite() {
                return Err(StepError::Discard(format!(
                    "{name}: the command became non-finite at t = {t} s ({:?})",
                    terms
                )));
            }
            self.clock.take(due);
            self.terms = terms;
            let side = saturation_side(terms.u_unsat, p.u_min, p.u_max);
            self.saturated =
                report_saturation(name, self.saturated, side, terms.u, terms.u_unsat, t, ctx);
        }
        self.write(values, inp.error());
        Ok(())
    }
}

fn validate_limits<V: FlVars>(values: &Values<V>) -> Result<(), String> {
    let (lo, hi) = (values.real(V::U_MIN), values.real(V::U_MAX));
    if lo >= hi {
        return Err(format!("u_min = {lo} V must be below u_max = {hi} V"));
    }
    Ok(())
}

// -------------------------------------------------------------------------------------------
// FL-analytic
// -------------------------------------------------------------------------------------------

fl_variables! {
    /// Variables of the seed-004 FL controller with the analytic inverse.
    pub enum V {
        // Table 1: K_v1 = K_v2 = sqrt(2)*15.11e-9.
        /// Nominal valve flow gain K_v (m3/(s.V.Pa0.5)).
        k_v = Var::real(K_V_TABLE1).parameter().unit(&units::ORIFICE_GAIN_PER_V).range(1e-12, 1e-4),
        // Table 1: "O_s" = 50e5 Pa.
        /// Nominal supply pressure p_s (Pa).
        p_s = Var::real(5e6).parameter().unit(&units::PA).range(1e4, 1e8),
        // Table 1: l1 = 5.68e10 Q1, l2 = 4.35e10 Q2, l3 = l4 = 3.59e10 Q.
        /// Nominal line resistance R1 of l1 (Pa.s/m3).
        r1 = Var::real(5.68e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        /// Nominal line resistance R2 of l2 (Pa.s/m3).
        r2 = Var::real(4.35e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        /// Nominal line resistance R3 of l3 (Pa.s/m3).
        r3 = Var::real(3.59e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        /// Nominal line resistance R4 of l4 (Pa.s/m3).
        r4 = Var::real(3.59e10).parameter().unit(&PA_S_PER_M3).range(0.0, 1e14),
        // 0.1 bar: below the 0.33 bar left across the tank edge at full-speed retraction, so
        // the floor only acts where b would otherwise vanish.
        /// Floor of the root arguments of g1, g2 (Pa).
        dp_min = Var::real(1e4).parameter().unit(&units::PA).range(1.0, 1e7),
    }
}

fn valve_params(v: &Values<V>) -> ValveParams {
    ValveParams {
        k_v: v.real(V::k_v),
        p_s: v.real(V::p_s),
        r: [v.real(V::r1), v.real(V::r2), v.real(V::r3), v.real(V::r4)],
        dp_min: v.real(V::dp_min),
    }
}

/// The FL controller with the analytic inverse at nominal parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cyl004Fl {
    core: FlCore,
}

impl Cyl004Fl {
    /// The held command u (V).
    pub fn command(&self) -> f64 {
        self.core.command()
    }
}

fn analytic_inverse(values: &Values<V>) -> impl Fn(&Cyl004Inputs, &Cascade) -> f64 {
    let p = CascadeParams::read(values);
    let valve = valve_params(values);
    move |inp, c| 1.0 / analytic_b(&p, &valve, inp, c.w >= 0.0)
}

impl Model for Cyl004Fl {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "cyl004_fl",
        name: "Seed 004 feedback-linearisation cascade, analytic inverse",
        description: "Cascade of seed 004 Sec. 3: computed-force outer loop (eqs. (10)-(11)) \
                      and feedback-linearisation inner loop (eq. (15)) with the analytic \
                      inverse b^-1 at the nominal parameters of Table 1 (K_d 5000 N.s/m, \
                      lambda 150 1/s, K_p 200 1/s, ts 0.5 ms)",
        seed: "004",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 8.0,
            step_size: 5e-4,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: FL_DOC,
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Cyl004Fl {
            core: FlCore::fresh(ctx.start_time),
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        let inverse = analytic_inverse(values);
        self.core.initialize(values, ctx.start_time, &inverse)
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        let inverse = analytic_inverse(values);
        self.core.step("cyl004_fl", values, t, h, ctx, &inverse)
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        validate_limits(values)
    }
}

const FL_DOC: &str = "Cascade controller of seed 004 (Sec. 3). Outer loop, computed force: \
    y~ = y - y_d, z = dy~/dt + lambda y~ (10), F_Hd = M y_r'' - K_d z + B y' with y_r' = y_d' - \
    lambda y~ (11). Inner loop, feedback linearisation of the force dynamics dF_H/dt = -f + b u \
    (14): u = b^-1 [dF_Hd/dt - K_p (F_H - F_Hd) + f] (15), f = (A1^2 f1 + A2^2 f2) y', f1 = \
    beta/(V10 + A1 y), f2 = beta/(V20 - A2 y), F_H = p1 A1 - p2 A2 from the measured pressures. \
    The acceleration in dF_Hd/dt is taken from eq. (1) with the measured force and the nominal \
    M and B. Gains (Sec. 6): K_d = 5000 N.s/m, lambda = 150 1/s, K_p = 200 1/s. Sampled every ts \
    (0.5 ms, the paper's control period) and held; saturated to [u_min, u_max] with an event on \
    entering and leaving a limit.\n\n\
    cyl004_fl: b = A1 f1 K_v g1 + A2 f2 K_v g2 at the nominal parameters of Table 1 (no \
    temperature dependence: the temperature input is not used), with g from eq. (5) and the \
    line losses of the flows the velocity implies (Q1 = A1 y', Q2 = A2 y'); the branch is the \
    sign of the command; root arguments floored at dp_min.\n\n\
    cyl004_fl_nn: b^-1 replaced by Omega(y, y', p1, p2, T) (eq. (17)), a logistic MLP (5-10-10-1 \
    for y' >= 0, 5-10-1 for y' < 0) on the inputs normalised by Table 9 (eq. (33)), output \
    denormalised by eq. (34), T in degC. Weights from the JSON file weights_file in the FMU's \
    resources (paper.json: the appendix, Tables 10-15; retrained.json: scripts/train-004 on \
    this project's cyl004 plant), read at initialisation and kept in the FMU state. Omega is \
    floored at omega_min so that it cannot reverse the command.";

// -------------------------------------------------------------------------------------------
// FL-neural
// -------------------------------------------------------------------------------------------

/// The weights file shipped by default: the paper's appendix.
pub const PAPER_WEIGHTS: &str = "paper.json";
/// The weights written by `scripts/train-004` on this project's plant.
pub const RETRAINED_WEIGHTS: &str = "retrained.json";

fl_variables! {
    /// Variables of the seed-004 FL controller with the neural-network inverse.
    pub enum NnV {
        // The paper's appendix by default; "retrained.json" for scripts/train-004's weights.
        /// Weights file of Omega, relative to the FMU's resources folder (or absolute).
        weights_file = Var::string(PAPER_WEIGHTS).parameter(),
        // Table 9 puts Omega in [0, 4e-5]; 1e-8 is 0.2 % of the smallest b^-1 of the rig
        // (5.6e-6 V/(N/s) at 30 C, mid-stroke), so it only ever keeps the sign.
        /// Floor of Omega (V/(N/s)).
        omega_min = Var::real(1e-8).parameter().unit(&V_PER_N_PER_S).range(0.0, 1e-3),
    }
}

/// Reads and checks the weights file `file` (relative to `resources`, or absolute).
pub fn load_weights(file: &str, resources: Option<&Path>) -> Result<WeightsFile, String> {
    let r = fmu_core::resource::read_resource("weights_file", file, resources)?;
    WeightsFile::parse(&r.text, &r.source)
}

/// Ω at the measured state (T converted to °C), floored at `omega_min`.
pub fn omega(w: &WeightsFile, inp: &Cyl004Inputs, omega_min: f64) -> f64 {
    let t_c = inp.temperature - ZERO_CELSIUS;
    w.omega([inp.y, inp.y_dot, inp.p1, inp.p2, t_c])
        .max(omega_min)
}

/// The FL controller with the neural-network inverse Ω of eq. (17).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cyl004FlNn {
    core: FlCore,
    /// The weights, read at initialisation (kept in the state: a restored copy needs no file),
    /// with the name they were read under.
    weights: Option<(String, WeightsFile)>,
}

impl Cyl004FlNn {
    /// The loaded weights.
    pub fn weights(&self) -> Option<&WeightsFile> {
        self.weights.as_ref().map(|(_, w)| w)
    }
    /// The held command u (V).
    pub fn command(&self) -> f64 {
        self.core.command()
    }
}

impl Model for Cyl004FlNn {
    type Var = NnV;
    const INFO: ModelInfo = ModelInfo {
        identifier: "cyl004_fl_nn",
        name: "Seed 004 feedback-linearisation cascade, neural-network inverse",
        description: "Cascade of seed 004 Sec. 3 with the inverse b^-1 replaced by the MLP \
                      Omega(y, y_dot, p1, p2, T) of eq. (17): 5-10-10-1 (y_dot >= 0) and 5-10-1 \
                      (y_dot < 0), logistic, Table 9 normalisation; weights from a JSON file in \
                      the resources (the appendix's by default)",
        seed: "004",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 8.0,
            step_size: 5e-4,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: FL_DOC,
    };

    fn instantiate(_values: &Values<NnV>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Cyl004FlNn {
            core: FlCore::fresh(ctx.start_time),
            weights: None,
        })
    }

    fn initialize(&mut self, values: &mut Values<NnV>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        let file = values.string(NnV::weights_file).to_owned();
        if self.weights.as_ref().map(|(f, _)| f) != Some(&file) {
            let w = load_weights(&file, ctx.resources)?;
            self.weights = Some((file, w));
        }
        let (_, w) = self.weights.as_ref().expect("loaded above");
        let floor = values.real(NnV::omega_min);
        let inverse = |inp: &Cyl004Inputs, _: &Cascade| omega(w, inp, floor);
        self.core.initialize(values, ctx.start_time, &inverse)
    }

    fn step(
        &mut self,
        values: &mut Values<NnV>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        let Some((_, w)) = self.weights.as_ref() else {
            return Err(StepError::Error(
                "cyl004_fl_nn: no weights loaded (initialise first)".to_owned(),
            ));
        };
        let floor = values.real(NnV::omega_min);
        let inverse = |inp: &Cyl004Inputs, _: &Cascade| omega(w, inp, floor);
        self.core.step("cyl004_fl_nn", values, t, h, ctx, &inverse)
    }

    fn validate(values: &Values<NnV>) -> Result<(), String> {
        validate_limits(values)
    }
}

/// The analytic `b⁻¹` of the nominal plant (Table 1, p_s = 5 MPa) at a state, with the branch
/// of the sign of ẏ (as Ω chooses its network): what Ω approximates.
pub fn nominal_b_inverse(inp: &Cyl004Inputs) -> f64 {
    let v = Values::<V>::start();
    let p = CascadeParams::read(&v);
    1.0 / analytic_b(&p, &valve_params(&v), inp, inp.y_dot >= 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn resources() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/cyl004_fl_nn")
    }

    fn paper() -> WeightsFile {
        load_weights(PAPER_WEIGHTS, Some(&resources())).unwrap()
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Cyl004Fl>().unwrap();
        fmu_core::describe::check_declarations::<Cyl004FlNn>().unwrap();
    }

    /// The appendix weights as shipped: the shapes of Table 5 and spot values of Tables 10-15
    /// exactly as printed in the paper.
    #[test]
    fn paper_weights_shapes_and_spot_values() {
        let w = paper();
        let (pos, neg) = (&w.networks.positive, &w.networks.negative);
        assert_eq!(pos.shape(), [5, 10, 10, 1]);
        assert_eq!(neg.shape(), [5, 10, 1]);
        // Table 10: N1 input 1, N6 input 2, N10 threshold.
        assert_eq!(pos.layers[0].weights[0][0], -6.36597341310150);
        assert_eq!(pos.layers[0].weights[5][1], 28.0409574736910);
        assert_eq!(pos.layers[0].biases[9], -0.943139460065714);
        // Table 11: layer-3 N8 from layer-2 N5; Table 12: N1 from N7 (printed ".373..."), N3
        // threshold.
        assert_eq!(pos.layers[1].weights[7][4], -0.753589571052748);
        assert_eq!(pos.layers[1].weights[0][6], 0.373295396644175);
        assert_eq!(pos.layers[1].weights[9][9], 0.151885215143812);
        assert_eq!(pos.layers[1].biases[2], -0.206963275665140);
        // Table 13: the fourth row (printed "N3") and the threshold.
        assert_eq!(pos.layers[2].weights[0][3], -0.171373895519672);
        assert_eq!(pos.layers[2].weights[0][9], -0.172473858679202);
        assert_eq!(pos.layers[2].biases[0], -0.125522864338090);
        // Table 14: N2 input 2 and threshold, N10 input 5; Table 15: N2 and the threshold.
        assert_eq!(neg.layers[0].weights[1][1], 49.1290075678509);
        assert_eq!(neg.layers[0].biases[1], -5.07872856447161);
        assert_eq!(neg.layers[0].weights[9][4], 1.22005337430874);
        assert_eq!(neg.layers[1].weights[0][1], -0.698319822137451);
        assert_eq!(neg.layers[1].biases[0], 1.26790601121090);
        // Table 9.
        let r: Vec<(f64, f64)> = w.inputs.iter().map(|r| (r.min, r.max)).collect();
        assert_eq!(
            r,
            [
                (-0.1, 0.1),
                (-0.1, 0.15),
                (1e4, 2.5e6),
                (1e4, 5e6),
                (10.0, 70.0)
            ]
        );
        assert_eq!((w.output.min, w.output.max), (0.0, 4e-5));
        assert_eq!(w.scaled_range, [0.1, 0.9]);
        for l in pos.layers.iter().chain(&neg.layers) {
            assert_eq!(l.activation, crate::mlp::Activation::Logistic);
        }
    }

    /// A state of steady motion of the nominal plant at speed `v` (m/s) and position `y`:
    /// pressures from eqs. (1)-(5) with ṗ = 0 (Q1 = A1 v, Q2 = A2 v) at the valve opening that
    /// balances the friction and line losses (fmu_plant::cyl004::steady_speed inverted).
    fn steady_state(y: f64, v: f64, t_c: f64) -> Cyl004Inputs {
        let (a1, a2, p_s, b) = (4.91e-4, 2.37e-4, 5e6, 3600.0);
        let [r1, r2, r3, r4] = [5.68e10, 4.35e10, 3.59e10, 3.59e10];
        let w = v.abs();
        let cubes = a1 * a1 * a1 + a2 * a2 * a2;
        let (p1, p2) = if v >= 0.0 {
            let s = r1 * a1 * a1 + r4 * a2 * a2 + b;
            let a2sq = cubes * w * w / (a1 * p_s - s * w);
            (
                p_s - r1 * a1 * w - (a1 * w).powi(2) / a2sq,
                r4 * a2 * w + (a2 * w).powi(2) / a2sq,
            )
        } else {
            let s = r2 * a2 * a2 + r3 * a1 * a1 + b;
            let a2sq = cubes * w * w / (a2 * p_s - s * w);
            (
                r3 * a1 * w + (a1 * w).powi(2) / a2sq,
                p_s - r2 * a2 * w - (a2 * w).powi(2) / a2sq,
            )
        };
        Cyl004Inputs {
            x_d: [0.0; 4],
            y,
            y_dot: v,
            p1,
            p2,
            temperature: ZERO_CELSIUS + t_c,
        }
    }

    /// Ω with the appendix weights stays within Table 9's output range (0, 4e-5] V/(N/s) on a
    /// grid over the whole input box of Table 9 (not only reachable states) for oil at 10-45 °C
    /// (not at 70 °C, see below), and on the states
    /// of steady motion of the nominal plant it agrees with the analytic b⁻¹ within a factor of
    /// 2.5 either way. Measured on this plant: Ω/b⁻¹ from 0.48 (extending at 0.08 m/s near the
    /// cap end, 40 °C) to 1.40 (retracting at 0.075 m/s, 20 °C); the network is systematically
    /// lower than b⁻¹ when extending fast and when warm, i.e. it asks for down to half the
    /// command the nominal model does. That is outside the paper's own stability margin
    /// (δ = ±25 %, eq. (28)): the paper's network does not suit this simulated rig closely
    /// (retrained weights: `retrained_weights_load`).
    #[test]
    fn paper_network_against_the_analytic_inverse() {
        let w = paper();
        let mut range = (f64::INFINITY, 0.0f64);
        for iy in 0..=4 {
            for iv in 0..=10 {
                for i1 in 0..=5 {
                    for i2 in 0..=5 {
                        for t_c in [10.0, 20.0, 30.0, 40.0, 45.0] {
                            let x = [
                                -0.1 + 0.05 * iy as f64,
                                -0.1 + 0.025 * iv as f64,
                                1e4 + (2.5e6 - 1e4) * i1 as f64 / 5.0,
                                1e4 + (5e6 - 1e4) * i2 as f64 / 5.0,
                                t_c,
                            ];
                            let o = w.omega(x);
                            range = (range.0.min(o), range.1.max(o));
                            assert!(o > 0.0 && o <= 4e-5, "Omega{x:?} = {o}");
                        }
                    }
                }
            }
        }
        println!(
            "Omega over the Table 9 box, 10-45 C: [{:e}, {:e}] V/(N/s)",
            range.0, range.1
        );
        // Beyond the training temperatures (20-45 C, Table 2) the network leaves Table 9's
        // range: at 70 C, the top of Table 9's temperature scale, it turns negative at a corner
        // of the box (cap end, slow retraction, both chambers at 0.01 MPa). omega_min keeps the
        // command's sign there.
        let corner = w.omega([-0.1, -0.025, 1e4, 1e4, 70.0]);
        assert!(corner < 0.0, "{corner}");
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for t_c in [20.0, 30.0, 40.0] {
            for v in [0.01, 0.03, 0.06, 0.08, -0.01, -0.03, -0.06, -0.075] {
                for y in [-0.08, 0.0, 0.08] {
                    let s = steady_state(y, v, t_c);
                    let ratio = omega(&w, &s, 0.0) / nominal_b_inverse(&s);
                    lo = lo.min(ratio);
                    hi = hi.max(ratio);
                }
            }
        }
        println!("Omega / b^-1 on steady motion, 20-40 C: [{lo:.3}, {hi:.3}]");
        assert!(
            lo > 0.4 && hi < 2.5,
            "the paper's network does not match this plant's b^-1 within a factor 2.5: \
             Omega/b^-1 in [{lo}, {hi}]"
        );
    }

    /// The rig plant's valve curve (`fmu_plant::cyl004::rig`) against the paper's network: on
    /// the states of steady motion at 20-40 °C, Ω times the rig's secant gain `b_rig` (the
    /// analytic `b` at the command the rig valve needs for that motion) lies within the paper's
    /// δ = ±25 % (eq. (28)) in at least 85 % of the states (measured 90 %; the nominal valve
    /// 59 %), and every state outside is a retraction: 8 of the 9 fast (>= 0.06 m/s) at 20 and
    /// 40 °C, where the network's dependence on temperature (nominal Ω b from 1.40 at 20 °C to
    /// 0.48 at 40 °C) is beyond the plant's oil model, and one slow one at the cap end, 40 °C. This is the calibration the rig values were fitted by (least squares of
    /// log(Ω b_rig) over these states, docs/conditions.md); it does not involve any controller.
    #[test]
    fn rig_valve_against_the_paper_network() {
        use fmu_plant::cyl004::{rig, RigEffects};
        let w = paper();
        let v = Values::<V>::start();
        let (cp, vp) = (CascadeParams::read(&v), valve_params(&v));
        let valve = RigEffects {
            u_dz: rig::U_DZ,
            kv_pos: rig::KV_POS,
            kv_neg: rig::KV_NEG,
            kv_rise_pos: rig::KV_RISE_POS,
            kv_rise_neg: 0.0,
            u_rise: rig::U_RISE,
            c_leak: 0.0,
            friction: hydraulics::friction::Stribeck {
                f_coulomb: 0.0,
                k_breakaway: rig::K_BREAKAWAY,
                v_stribeck: rig::V_STRIBECK,
                v_reg: 1e-3,
            },
        };
        // The command (V) whose rig opening is `opening` (bisection; the opening is monotone).
        let command = |opening: f64| {
            let (mut lo, mut hi) = (0.0, U_MAX_TEST);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if valve.opening(m.copysign(opening)).abs() < opening.abs() {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            hi
        };
        let (mut inside_rig, mut inside_nominal, mut n) = (0, 0, 0);
        let mut outside = Vec::new();
        for t_c in [20.0, 30.0, 40.0] {
            for speed in [
                0.005, 0.01, 0.03, 0.06, 0.08, -0.005, -0.01, -0.03, -0.06, -0.075,
            ] {
                for y in [-0.08, 0.0, 0.08] {
                    let s = steady_state(y, speed, t_c);
                    let b = analytic_b(&cp, &vp, &s, speed >= 0.0);
                    let nominal = omega(&w, &s, 0.0) * b;
                    // The nominal valve's command for this motion: Q1 = K_v u g1 (eq. (5)).
                    let q1 = cp.a1 * speed.abs();
                    let g1 = if speed >= 0.0 {
                        vp.p_s - s.p1 - vp.r[0] * q1
                    } else {
                        s.p1 - vp.r[2] * q1
                    }
                    .sqrt();
                    let u_nominal = q1 / (vp.k_v * g1);
                    let u_rig = command(u_nominal.copysign(speed));
                    let ratio = nominal * u_nominal / u_rig;
                    n += 1;
                    inside_nominal += usize::from((nominal - 1.0).abs() <= 0.25);
                    if (ratio - 1.0).abs() <= 0.25 {
                        inside_rig += 1;
                    } else {
                        outside.push((t_c, speed, y, ratio));
                    }
                }
            }
        }
        let (f_rig, f_nominal) = (
            inside_rig as f64 / n as f64,
            inside_nominal as f64 / n as f64,
        );
        println!("inside +/-25 %: rig valve {f_rig:.3}, nominal valve {f_nominal:.3}");
        println!("outside: {outside:?}");
        assert!(f_rig >= 0.85, "{f_rig}: {outside:?}");
        assert!(f_nominal < 0.65, "{f_nominal}");
        for (t_c, speed, y, ratio) in &outside {
            assert!(*speed < 0.0, "{t_c} C, {speed} m/s, y {y}: {ratio}");
        }
    }

    /// The command range of the calibration's bisection (V).
    const U_MAX_TEST: f64 = 10.0;

    #[test]
    fn missing_or_malformed_weights_fail_initialisation_clearly() {
        let run = |file: &str, dir: Option<&Path>| {
            let mut values = Values::<NnV>::start();
            values.set_string(NnV::weights_file, file);
            let mut events = Vec::new();
            let mut ctx = Ctx::new(dir, 0.0, &mut events);
            let mut m = Cyl004FlNn::instantiate(&values, &mut ctx).unwrap();
            m.initialize(&mut values, &mut ctx).map(|_| m)
        };
        let e = run("none.json", Some(&resources())).unwrap_err();
        assert!(e.contains("cannot read weights_file 'none.json'"), "{e}");
        let e = run(PAPER_WEIGHTS, None).unwrap_err();
        assert!(e.contains("no resource location"), "{e}");
        let dir = std::env::temp_dir().join(format!("cyl004_fl_nn_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut bad: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(resources().join(PAPER_WEIGHTS)).unwrap(),
        )
        .unwrap();
        bad["networks"]["positive"]["layers"][1]["weights"][3] = serde_json::json!([1.0, 2.0]);
        std::fs::write(dir.join("bad.json"), bad.to_string()).unwrap();
        let e = run("bad.json", Some(&dir)).unwrap_err();
        assert!(
            e.contains("bad.json") && e.contains("layer 2: neuron 4 has 2 weights"),
            "{e}"
        );
        // An absolute path needs no resources; a loaded network is kept in the state.
        let abs = resources().join(PAPER_WEIGHTS);
        let m = run(abs.to_str().unwrap(), None).unwrap();
        assert_eq!(m.weights().unwrap(), &paper());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The retrained weights shipped beside the paper's load, have the paper's shapes, and say
    /// which command wrote them.
    #[test]
    fn retrained_weights_load() {
        let w = load_weights(RETRAINED_WEIGHTS, Some(&resources())).unwrap();
        assert_eq!(w.networks.positive.shape(), [5, 10, 10, 1]);
        assert_eq!(w.networks.negative.shape(), [5, 10, 1]);
        assert!(w.command.contains("scripts/train-004"), "{}", w.command);
        // Trained on this plant, it is close to this plant's b^-1 at the nominal temperature.
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for v in [0.01, 0.03, 0.06, 0.08, -0.01, -0.03, -0.06, -0.075] {
            for y in [-0.08, 0.0, 0.08] {
                let s = steady_state(y, v, 30.0);
                let ratio = omega(&w, &s, 0.0) / nominal_b_inverse(&s);
                lo = lo.min(ratio);
                hi = hi.max(ratio);
            }
        }
        println!("retrained Omega / b^-1 on steady motion at 30 C: [{lo:.3}, {hi:.3}]");
        assert!(lo > 0.75 && hi < 1.33, "[{lo}, {hi}]");
        // Its closed loop (scenario cyl004_sine_30c_fl_nn_rt) is inside the paper's figure:
        // fmu-pack/tests/closed_loops.rs.
    }

    /// The cascade's algebra: at rest on a resting reference every term is zero but f; with an
    /// error the outer loop asks for a restoring force.
    #[test]
    fn cascade_terms() {
        let v = Values::<V>::start();
        let p = CascadeParams::read(&v);
        let rest = Cyl004Inputs {
            x_d: [0.0; 4],
            y: 0.0,
            y_dot: 0.0,
            p1: 2.37e-4,
            p2: 4.91e-4,
            temperature: 303.15,
        };
        let c = cascade(&p, &rest);
        assert!(
            c.f_hd.abs() < 1e-12 && c.f_hd_dot.abs() < 1e-9 && c.w.abs() < 1e-9,
            "{c:?}"
        );
        // 1 mm behind the reference: z = -lambda 1 mm, F_Hd = K_d lambda 1 mm = 750 N.
        let behind = Cyl004Inputs {
            x_d: [0.001, 0.0, 0.0, 0.0],
            ..rest
        };
        let c = cascade(&p, &behind);
        assert!((c.z + 0.15).abs() < 1e-12);
        assert!((c.f_hd - 750.0).abs() < 1e-9, "{}", c.f_hd);
        assert!(c.w > 0.0, "the command must extend the piston");
        // b > 0 in both branches, and b^-1 of the nominal plant at mid-stroke.
        let s = Cyl004Inputs {
            p1: 2.5e6,
            p2: 1e6,
            ..rest
        };
        let valve = valve_params(&v);
        assert!(analytic_b(&p, &valve, &s, true) > 0.0 && analytic_b(&p, &valve, &s, false) > 0.0);
        let expect = 4.91e-4 * 1e9 / 1.2446e-4 * K_V_TABLE1 * 2.5e6f64.sqrt()
            + 2.37e-4 * 1e9 / 9.906e-5 * K_V_TABLE1 * 1e6f64.sqrt();
        assert!((analytic_b(&p, &valve, &s, true) - expect).abs() < 1e-9 * expect);
    }

    /// The default gains are the paper's, in the stated units.
    #[test]
    fn default_gains_are_the_papers() {
        let p = CascadeParams::read(&Values::<V>::start());
        assert_eq!((p.k_d, p.lambda, p.k_p, p.ts), (5000.0, 150.0, 200.0, 5e-4));
        assert_eq!((p.m, p.b), (14.54, 3600.0));
        let q = CascadeParams::read(&Values::<NnV>::start());
        assert_eq!(p, q);
    }

    /// A clone and a serialised copy continue bit for bit (the weights travel with the state).
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let mut values = Values::<NnV>::start();
        let res = resources();
        let mut events = Vec::new();
        let mut ctx = Ctx::new(Some(&res), 0.0, &mut events);
        let mut m = Cyl004FlNn::instantiate(&values, &mut ctx).unwrap();
        m.initialize(&mut values, &mut ctx).unwrap();
        let drive = |m: &mut Cyl004FlNn, v: &mut Values<NnV>, k: usize, ctx: &mut Ctx<'_>| {
            let t = k as f64 * 5e-4;
            v.set_real(NnV::x_d, 0.05 * (t * 3.0).sin());
            v.set_real(NnV::x_d_dot, 0.15 * (t * 3.0).cos());
            v.set_real(NnV::y, 0.049 * (t * 3.0).sin());
            v.set_real(NnV::y_dot, 0.14 * (t * 3.0).cos());
            m.step(v, t, 5e-4, ctx).unwrap();
        };
        for k in 0..20 {
            drive(&mut m, &mut values, k, &mut ctx);
        }
        let saved = (m.clone(), values.clone());
        let json = serde_json::to_string(&m).unwrap();
        for k in 20..40 {
            drive(&mut m, &mut values, k, &mut ctx);
        }
        let (mut s, mut sv) = saved;
        let parsed: Cyl004FlNn = serde_json::from_str(&json).unwrap();
        assert_eq!(
            parsed.weights().unwrap().networks.positive.shape(),
            s.weights().unwrap().networks.positive.shape()
        );
        for k in 20..40 {
            drive(&mut s, &mut sv, k, &mut ctx);
        }
        assert_eq!(sv, values);
    }
}
