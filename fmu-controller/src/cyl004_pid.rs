//! Seed 004: the PID baseline and the PID with velocity feed-forward, eqs. (31)-(32):
//!
//! ```text
//! (31)  u = K_p e + K_i ∫e dt + K_d de/dt + ẏ_d F_f,   e = y_d − y
//! (32)  F_f = K_fp for ẏ_d ≥ 0,  K_fn for ẏ_d < 0
//! ```
//!
//! with the paper's gains K_p = 420, K_i = 2018, K_d = 0.9, K_fp = 14, K_fn = 40. The paper
//! gives no units; they are read as SI with the command in volts: 420 V/m, 2018 V/(m·s),
//! 0.9 V·s/m, 14 and 40 V/(m/s). The feed-forward confirms the reading: on the cyl004 plant a
//! steady 0.0875 m/s extension needs 1.2 V and a 0.07 m/s retraction 3.4 V, i.e. 14 and
//! 48 V/(m/s); in mm the gains would be a thousand times too small.
//!
//! `cyl004_pid` and `cyl004_pidff` are one model with two sets of defaults: the PID's
//! feed-forward gains are 0. Both share the seed-002 PID ([`Servo002Pid`]) for the feedback
//! part — its forward-Euler integral over the hold interval, conditional-integration
//! anti-windup and derivative from the measured velocities (ė = ẏ − ẋ_d, exact, as the plant
//! measures the velocity; the paper differentiates the position numerically). This module adds
//! eq. (32)'s feed-forward inside the saturation: the PID's limits are shifted by the
//! feed-forward, `sat(u_pid, lo − u_ff, hi − u_ff) + u_ff = sat(u_pid + u_ff, lo, hi)`, so the
//! anti-windup sees the total command. Sampling every `ts` (0.5 ms, the paper's control period)
//! with the shared [`SampleClock`].

use crate::cyl004::{cyl004_variables, Cyl004Inputs, Cyl004Vars, U_RATED};
use crate::sampling::SampleClock;
use crate::servo::{report_saturation, saturation_side};
use crate::servo002_pid::{self as pid, Servo002Pid};
use crate::units::{V_PER_M, V_PER_M_S, V_S_PER_M};
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use serde::{Deserialize, Serialize};

/// Declares a PID controller's variables: the cyl004 interface, the locals, the PID gains
/// (eq. (31)) and the feed-forward gains (eq. (32)) with the given defaults; implements
/// [`PidVars`].
macro_rules! pid_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { k_fp = $kfp:expr, k_fn = $kfn:expr $(,)? }
    ) => {
        cyl004_variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- locals (values of the last sample) ------------------------------------
                /// Feedback part K_p e + K_i int(e) + K_d de/dt, after the shifted saturation (V).
                u_pid = Var::REAL.local().discrete().unit(&units::V),
                /// Feed-forward part x_d_dot F_f of eq. (32) (V).
                u_ff = Var::REAL.local().discrete().unit(&units::V),
                /// Integral part K_i int(e) (V).
                u_i = Var::REAL.local().discrete().unit(&units::V),
                /// Command before saturation (V).
                u_unsat = Var::REAL.local().discrete().unit(&units::V),

                // ----- parameters --------------------------------------------------------------
                // Paper: K_p = 420 (V/m, see the module documentation).
                /// Proportional gain K_p (V/m).
                kp = Var::real(420.0).tunable().unit(&V_PER_M).range(0.0, 1e8),
                // Paper: K_i = 2018 (V/(m.s)).
                /// Integral gain K_i (V/(m.s)).
                ki = Var::real(2018.0).tunable().unit(&V_PER_M_S).range(0.0, 1e9),
                // Paper: K_d = 0.9 (V.s/m).
                /// Derivative gain K_d (V.s/m).
                kd = Var::real(0.9).tunable().unit(&V_S_PER_M).range(0.0, 1e6),
                /// Feed-forward gain K_fp for x_d_dot >= 0 (V/(m/s)).
                k_fp = Var::real($kfp).tunable().unit(&V_S_PER_M).range(0.0, 1e4),
                /// Feed-forward gain K_fn for x_d_dot < 0 (V/(m/s)).
                k_fn = Var::real($kfn).tunable().unit(&V_S_PER_M).range(0.0, 1e4),
                // Paper Sec. 2: "Processing sample time for the control loop is 0.5 ms".
                /// Sample time ts (s); 0 = sample at every communication point.
                ts = Var::real(5e-4).parameter().unit(&units::S).range(0.0, 10.0),
                /// Lower command limit u_min (V).
                u_min = Var::real(-U_RATED).tunable().unit(&units::V).range(-U_RATED, U_RATED),
                /// Upper command limit u_max (V).
                u_max = Var::real(U_RATED).tunable().unit(&units::V).range(-U_RATED, U_RATED),
                // Not in the paper; the seed-002 PID's conditional integration.
                /// Anti-windup by conditional integration (see servo002_pid).
                anti_windup = Var::boolean(true).tunable(),
            }
        }

        impl PidVars for $name {
            const U_PID: Self = $name::u_pid;
            const U_FF: Self = $name::u_ff;
            const U_I: Self = $name::u_i;
            const U_UNSAT: Self = $name::u_unsat;
            const KP: Self = $name::kp;
            const KI: Self = $name::ki;
            const KD: Self = $name::kd;
            const K_FP: Self = $name::k_fp;
            const K_FN: Self = $name::k_fn;
            const TS: Self = $name::ts;
            const U_MIN: Self = $name::u_min;
            const U_MAX: Self = $name::u_max;
            const ANTI_WINDUP: Self = $name::anti_windup;
        }
    };
}

/// The variables of a cyl004 PID, by role.
pub trait PidVars: Cyl004Vars {
    const U_PID: Self;
    const U_FF: Self;
    const U_I: Self;
    const U_UNSAT: Self;
    const KP: Self;
    const KI: Self;
    const KD: Self;
    const K_FP: Self;
    const K_FN: Self;
    const TS: Self;
    const U_MIN: Self;
    const U_MAX: Self;
    const ANTI_WINDUP: Self;
}

pid_variables! {
    /// Variables of the seed-004 PID (eq. (31) without feed-forward: K_fp = K_fn = 0).
    pub enum V { k_fp = 0.0, k_fn = 0.0 }
}

pid_variables! {
    /// Variables of the seed-004 PID with velocity feed-forward (eqs. (31)-(32)).
    pub enum FfV { k_fp = 14.0, k_fn = 40.0 }
}

/// The feed-forward `ẏ_d F_f` of eq. (32) (V).
pub fn feed_forward(x_d_dot: f64, k_fp: f64, k_fn: f64) -> f64 {
    x_d_dot * if x_d_dot >= 0.0 { k_fp } else { k_fn }
}

/// What both PIDs keep: the wrapped seed-002 PID with its values, the sampling grid, and the
/// last sample's feed-forward and saturation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PidCore {
    clock: SampleClock,
    inner: Servo002Pid,
    inner_values: Values<pid::V>,
    u_ff: f64,
    saturated: i8,
}

impl PidCore {
    fn fresh(t0: f64) -> PidCore {
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, t0, &mut events);
        let inner_values = Values::<pid::V>::start();
        let inner = Servo002Pid::instantiate(&inner_values, &mut ctx)
            .expect("the seed-002 PID instantiates from its start values");
        PidCore {
            clock: SampleClock::new(t0),
            inner,
            inner_values,
            u_ff: 0.0,
            saturated: 0,
        }
    }

    /// The held command u (V).
    pub fn command(&self) -> f64 {
        self.inner_values.real(pid::V::u) + self.u_ff
    }

    /// Loads the inputs, the gains and the shifted limits into the wrapped PID; returns the
    /// feed-forward.
    fn load<V: PidVars>(&mut self, values: &Values<V>, inp: &Cyl004Inputs) -> f64 {
        let u_ff = feed_forward(inp.x_d[1], values.real(V::K_FP), values.real(V::K_FN));
        let iv = &mut self.inner_values;
        iv.set_real(pid::V::x_d, inp.x_d[0]);
        iv.set_real(pid::V::x_d_dot, inp.x_d[1]);
        iv.set_real(pid::V::y, inp.y);
        iv.set_real(pid::V::y_dot, inp.y_dot);
        iv.set_real(pid::V::kp, values.real(V::KP));
        iv.set_real(pid::V::ki, values.real(V::KI));
        iv.set_real(pid::V::kd, values.real(V::KD));
        // This module keeps the sampling grid; the PID samples whenever it is stepped.
        iv.set_real(pid::V::ts, 0.0);
        iv.set_real(pid::V::u_min, values.real(V::U_MIN) - u_ff);
        iv.set_real(pid::V::u_max, values.real(V::U_MAX) - u_ff);
        iv.set_boolean(pid::V::anti_windup, values.boolean(V::ANTI_WINDUP));
        iv.set_integer(pid::V::derivative_source, pid::DERIVATIVE_FROM_VELOCITIES);
        iv.set_real(pid::V::tau_d, 0.0);
        u_ff
    }

    fn write<V: PidVars>(&self, values: &mut Values<V>, u_ff: f64, e: f64) {
        let iv = &self.inner_values;
        values.set_real(V::U, iv.real(pid::V::u) + u_ff);
        values.set_real(V::E, e);
        values.set_real(V::U_PID, iv.real(pid::V::u));
        values.set_real(V::U_FF, u_ff);
        values.set_real(V::U_I, iv.real(pid::V::u_i));
        values.set_real(V::U_UNSAT, iv.real(pid::V::u_unsat) + u_ff);
    }

    fn initialize<V: PidVars>(&mut self, values: &mut Values<V>, t0: f64) -> Result<(), String> {
        validate_limits(values)?;
        let inp = Cyl004Inputs::read(values);
        *self = PidCore::fresh(t0);
        // The wrapped PID's initialisation computes the first command from the initial inputs
        // without taking the sample (its state stays fresh), so calling this again gives the
        // same outputs.
        let u_ff = self.load(values, &inp);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, t0, &mut events);
        self.inner.initialize(&mut self.inner_values, &mut ctx)?;
        self.write(values, u_ff, inp.error());
        Ok(())
    }

    fn step<V: PidVars>(
        &mut self,
        name: &str,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        StepError::check_interval(name, t, h)?;
        let inp = Cyl004Inputs::read(values);
        if let Some(due) = self.clock.due(values.real(V::TS), t, h)? {
            let mut next = self.clone();
            let u_ff = next.load(values, &inp);
            // The wrapped PID's events name it; this module reports its own.
            let mut events = Vec::new();
            let mut inner_ctx = Ctx::new(None, ctx.start_time, &mut events);
            next.inner
                .step(&mut next.inner_values, t, h, &mut inner_ctx)
                .map_err(|e| match e {
                    StepError::Discard(m) => StepError::Discard(format!("{name}: {m}")),
                    StepError::Error(m) => StepError::Error(format!("{name}: {m}")),
                })?;
            next.clock.take(due);
            next.u_ff = u_ff;
            let u = next.command();
            let u_unsat = next.inner_values.real(pid::V::u_unsat) + u_ff;
            let side = saturation_side(u_unsat, values.real(V::U_MIN), values.real(V::U_MAX));
            next.saturated = report_saturation(name, next.saturated, side, u, u_unsat, t, ctx);
            *self = next;
        }
        self.write(values, self.u_ff, inp.error());
        Ok(())
    }
}

fn validate_limits<V: PidVars>(values: &Values<V>) -> Result<(), String> {
    let (lo, hi) = (values.real(V::U_MIN), values.real(V::U_MAX));
    if lo >= hi {
        return Err(format!("u_min = {lo} V must be below u_max = {hi} V"));
    }
    Ok(())
}

const PID_DOC: &str = "PID of seed 004, eq. (31): u = K_p e + K_i int(e) dt + K_d de/dt + \
    y_d' F_f with e = y_d - y (this interface's output e is y - x_d, the opposite sign), F_f = \
    K_fp for y_d' >= 0 and K_fn otherwise (32). Gains in SI units with u in volts: K_p = 420 \
    V/m, K_i = 2018 V/(m.s), K_d = 0.9 V.s/m; cyl004_pid has K_fp = K_fn = 0, cyl004_pidff K_fp \
    = 14 and K_fn = 40 V/(m/s). The feedback part is the seed-002 PID (servo002_pid): forward \
    Euler integral over the hold interval, conditional-integration anti-windup, de/dt = x_d' - \
    y' from the measured velocity. The feed-forward is added inside the saturation (the PID's \
    limits are shifted by it), so the anti-windup acts on the total command. Sampled every ts \
    (0.5 ms, the paper's control period) and held; an event is logged on entering and leaving \
    a limit. Inputs x_d_ddot, x_d_dddot, p1, p2 and temperature belong to the cyl004 \
    controller interface and are not used.";

const EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 8.0,
    step_size: 5e-4,
    tolerance: 1e-6,
};

/// The seed-004 PID (eq. (31), no feed-forward).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cyl004Pid {
    core: PidCore,
}

/// The seed-004 PID with velocity feed-forward (eqs. (31)-(32)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cyl004PidFf {
    core: PidCore,
}

macro_rules! pid_model {
    ($model:ident, $var:ident, $id:literal, $name:literal, $description:literal) => {
        impl $model {
            /// The held command u (V).
            pub fn command(&self) -> f64 {
                self.core.command()
            }
        }

        impl Model for $model {
            type Var = $var;
            const INFO: ModelInfo = ModelInfo {
                identifier: $id,
                name: $name,
                description: $description,
                seed: "004",
                default_experiment: EXPERIMENT,
                state_version: 1,
                documentation: PID_DOC,
            };

            fn instantiate(_values: &Values<$var>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
                Ok($model {
                    core: PidCore::fresh(ctx.start_time),
                })
            }

            fn initialize(
                &mut self,
                values: &mut Values<$var>,
                ctx: &mut Ctx<'_>,
            ) -> Result<(), String> {
                self.core.initialize(values, ctx.start_time)
            }

            fn step(
                &mut self,
                values: &mut Values<$var>,
                t: f64,
                h: f64,
                ctx: &mut Ctx<'_>,
            ) -> Result<(), StepError> {
                self.core.step($id, values, t, h, ctx)
            }

            fn validate(values: &Values<$var>) -> Result<(), String> {
                validate_limits(values)
            }
        }
    };
}

pid_model!(
    Cyl004Pid,
    V,
    "cyl004_pid",
    "Seed 004 PID position controller",
    "PID of seed 004, eq. (31): K_p 420 V/m, K_i 2018 V/(m.s), K_d 0.9 V.s/m, sampled at 0.5 ms, \
     saturated with conditional-integration anti-windup"
);

pid_model!(
    Cyl004PidFf,
    FfV,
    "cyl004_pidff",
    "Seed 004 PID position controller with velocity feed-forward",
    "PID of seed 004 with the velocity feed-forward of eqs. (31)-(32): K_p 420 V/m, K_i 2018 \
     V/(m.s), K_d 0.9 V.s/m, K_fp 14 and K_fn 40 V/(m/s), sampled at 0.5 ms"
);

#[cfg(test)]
mod tests {
    use super::*;

    struct Run<M: Model> {
        model: M,
        values: Values<M::Var>,
        events: Vec<String>,
        t: f64,
    }

    impl<M: Model> Run<M> {
        fn new(set: impl FnOnce(&mut Values<M::Var>)) -> Run<M> {
            let mut values = Values::<M::Var>::start();
            set(&mut values);
            let mut events = Vec::new();
            let mut ctx = Ctx::new(None, 0.0, &mut events);
            let mut model = M::instantiate(&values, &mut ctx).unwrap();
            model.initialize(&mut values, &mut ctx).unwrap();
            Run {
                model,
                values,
                events,
                t: 0.0,
            }
        }
        fn step(&mut self, h: f64) {
            let mut ctx = Ctx::new(None, 0.0, &mut self.events);
            self.model
                .step(&mut self.values, self.t, h, &mut ctx)
                .unwrap();
            self.t += h;
        }
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Cyl004Pid>().unwrap();
        fmu_core::describe::check_declarations::<Cyl004PidFf>().unwrap();
    }

    /// The paper's gains (Sec. 6) as defaults; the PID has no feed-forward.
    #[test]
    fn default_gains_are_the_papers() {
        let v = Values::<FfV>::start();
        let g = |x| v.real(x);
        assert_eq!(
            [
                g(FfV::kp),
                g(FfV::ki),
                g(FfV::kd),
                g(FfV::k_fp),
                g(FfV::k_fn),
                g(FfV::ts)
            ],
            [420.0, 2018.0, 0.9, 14.0, 40.0, 5e-4]
        );
        let p = Values::<V>::start();
        assert_eq!((p.real(V::k_fp), p.real(V::k_fn)), (0.0, 0.0));
        assert_eq!(p.real(V::kp), 420.0);
    }

    /// Eq. (31)'s signs: 1 mm behind the reference gives +0.42 V (extend); eq. (32)'s
    /// feed-forward by the direction of x_d_dot; the integral grows by K_i e dt.
    #[test]
    fn proportional_feed_forward_and_integral() {
        let mut r = Run::<Cyl004PidFf>::new(|v| {
            v.set_real(FfV::x_d, 0.001);
            v.set_real(FfV::kd, 0.0);
        });
        assert!((r.values.real(FfV::u) - 0.42).abs() < 1e-12);
        assert_eq!(r.values.real(FfV::e), -0.001);
        r.values.set_real(FfV::x_d_dot, 0.05);
        r.values.set_real(FfV::y_dot, 0.05);
        r.step(5e-4);
        assert!((r.values.real(FfV::u_ff) - 0.7).abs() < 1e-12);
        r.values.set_real(FfV::x_d_dot, -0.05);
        r.values.set_real(FfV::y_dot, -0.05);
        r.step(5e-4);
        assert!((r.values.real(FfV::u_ff) + 2.0).abs() < 1e-12);
        // Integral of the previous sample's error over its hold: 2018 * 1 mm * 0.5 ms.
        assert!((r.values.real(FfV::u_i) - 2018.0 * 0.001 * 5e-4).abs() < 1e-12);
        let total = r.values.real(FfV::u_pid) + r.values.real(FfV::u_ff);
        assert!((r.values.real(FfV::u) - total).abs() < 1e-15);
        // The derivative: de/dt = x_d_dot - y_dot.
        let mut d = Run::<Cyl004Pid>::new(|v| {
            v.set_real(V::x_d_dot, 0.01);
            v.set_real(V::ki, 0.0);
        });
        d.step(5e-4);
        assert!((d.values.real(V::u) - 0.9 * 0.01).abs() < 1e-12);
        assert_eq!(d.values.real(V::u_ff), 0.0);
    }

    /// The feed-forward is inside the saturation: the total command never leaves the limits and
    /// the integral stops growing while it is saturated.
    #[test]
    fn saturation_includes_the_feed_forward() {
        let mut r = Run::<Cyl004PidFf>::new(|v| {
            v.set_real(FfV::x_d, 0.03);
            v.set_real(FfV::x_d_dot, 0.1);
        });
        for _ in 0..20 {
            r.step(5e-4);
            assert!((r.values.real(FfV::u) - 10.0).abs() < 1e-12);
        }
        // 12.6 V from K_p e, 1.4 V feed-forward, 0.09 V from K_d: saturated from the start,
        // the integral frozen.
        assert_eq!(r.values.real(FfV::u_i), 0.0);
        assert!((r.values.real(FfV::u_unsat) - (12.6 + 1.4 + 0.09)).abs() < 1e-9);
        assert!(r
            .events
            .iter()
            .any(|e| e.starts_with("cyl004_pidff: command saturated")));
    }

    /// A clone and a serialised copy of the state continue bit for bit.
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let drive = |r: &mut Run<Cyl004PidFf>, k: usize| {
            let t = k as f64 * 5e-4;
            r.values.set_real(FfV::x_d, 0.05 * (2.0 * t).sin());
            r.values.set_real(FfV::x_d_dot, 0.1 * (2.0 * t).cos());
            r.values.set_real(FfV::y, 0.049 * (2.0 * t).sin());
            r.step(5e-4);
        };
        let mut r = Run::<Cyl004PidFf>::new(|_| {});
        for k in 0..100 {
            drive(&mut r, k);
        }
        let saved = (r.model.clone(), r.values.clone(), r.t);
        let bytes = serde_json::to_string(&r.model).unwrap();
        let mut tail = Vec::new();
        for k in 100..300 {
            drive(&mut r, k);
            tail.push(r.values.clone());
        }
        let restored: Cyl004PidFf = serde_json::from_str(&bytes).unwrap();
        assert_eq!(restored.core.clock, saved.0.core.clock);
        let mut s = Run::<Cyl004PidFf>::new(|_| {});
        (s.model, s.values, s.t) = saved;
        for (k, expected) in (100..300).zip(&tail) {
            drive(&mut s, k);
            assert_eq!(&s.values, expected, "k = {k}");
        }
    }
}
