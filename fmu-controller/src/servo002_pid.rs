//! Seed 002: the PID position controller the paper compares BLBAC and AC against ("PID: ... the
//! gains of controller are tuned by intelligent optimization algorithm ..., k_p = 2, k_i = 3,
//! k_d = 0.021"), as a sampled controller with output saturation and anti-windup.
//!
//! ```text
//! e   = y − x_d                                   tracking error (m), lib.rs sign convention
//! u_p = −k_p e                                    (V)
//! u_i = −Σ k_i e_{j−1} (t_j − t_{j−1})            forward Euler over each hold interval (V)
//! u_d = −k_d ė_f,   τ_d ė_f' = ė − ė_f            ė = ẏ − ẋ_d by default (V)
//! u   = sat(u_p + u_i + u_d, u_min, u_max)        held until the next sample (V)
//! ```
//!
//! Units: the paper works in mm and V (`docs/modeling.md#seed-002-units-sampling-and-valve`), so
//! its gains 2 / 3 / 0.021 are V/mm, V/(mm.s) and V.s/mm: 2000 V/m, 3000 V/(m.s) and 21 V.s/m here.
//! The signs follow from `e = y − x_d` and the plant's convention that a positive command moves the
//! load in +y.
//!
//! Timing. The scenario master steps the controller first (coupling order controller, plant,
//! reference): at a communication point `t` it sets `x_d(t)`, `y(t)`, ... , calls
//! `doStep(t, h)` here, then hands `u` to the plant for `[t, t + h]`. So `step(t, h)` computes
//! `u` from the inputs at `t`, and the `u` it leaves is the command for `[t, t + h]`: a "direct"
//! sampled controller with no extra step of delay. (A master that reads `u` after the step and
//! applies it to the next interval adds one communication step of delay; that is the master's
//! choice, not the model's.) `initialize` computes the same `u` from the initial inputs, so the
//! outputs after initialisation are valid, without taking the sample: the step at the start time
//! takes it, with the inputs the master has set by then.
//!
//! Sampling ([`crate::sampling`], shared with the BLBAC and AC). With `ts = 0` the controller
//! samples at every communication point. With `ts > 0`
//! the sampling instants are `t_k = t_start + k ts` (`t_start` from `fmi2SetupExperiment`); a
//! step `[t, t + h)` that contains one or more instants not yet taken samples once, at `t`, with
//! the inputs at `t` (they are all the master gives), and otherwise holds `u`. When `h` divides
//! `ts` this is exact sample-and-hold at `t = k ts` (ts = 2 ms, h = 1 ms: a new `u` every other
//! step). When it does not, the sample moves to the last communication point at or before its
//! instant, so the command is never applied later than the sampled controller would apply it;
//! several instants inside one step collapse into one sample (the inputs have one value per
//! step), and the integral uses the time actually elapsed between samples, so its gain per
//! second stays `k_i` whatever the grid. The controller cannot sample faster than the
//! communication grid: `ts < h` behaves as `ts = h`.

use crate::sampling::SampleClock;
use crate::servo::{report_saturation, saturation_side, servo_variables};
use crate::units::{V_PER_M, V_PER_M_S, V_S_PER_M};
use fmu_core::{units, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use hydraulics::{lag_step, saturate};
use serde::{Deserialize, Serialize};

pub use crate::servo::U_RATED;

/// `derivative_source`: ė = ẏ − ẋ_d from the measured and reference velocities.
pub const DERIVATIVE_FROM_VELOCITIES: i32 = 0;
/// `derivative_source`: ė = (e_k − e_{k−1}) / (t_k − t_{k−1}), the backward difference of the
/// sampled error.
pub const DERIVATIVE_FROM_DIFFERENCE: i32 = 1;
/// `derivative_source`: ė = ẏ, derivative on the measurement only (no reference feed-through).
pub const DERIVATIVE_ON_MEASUREMENT: i32 = 2;

servo_variables! {
    /// Variables of the seed-002 PID controller (after the shared interface: inputs x_d,
    /// x_d_dot, x_d_ddot, x_d_dddot, y, y_dot, p_load; outputs u, e). The PID uses x_d, x_d_dot
    /// (default derivative source), y and y_dot.
    pub enum V {
        // ----- locals (values of the last sample) ----------------------------------------
        /// Proportional part -kp*e (V).
        u_p = Var::REAL.local().discrete().unit(&units::V),
        /// Integral part, the integrator state -sum(ki*e*dt) (V).
        u_i = Var::REAL.local().discrete().unit(&units::V),
        /// Derivative part -kd*e_rate (V).
        u_d = Var::REAL.local().discrete().unit(&units::V),
        /// Command before saturation u_p + u_i + u_d (V).
        u_unsat = Var::REAL.local().discrete().unit(&units::V),
        /// Error rate used by the derivative part, after the tau_d filter (m/s).
        e_rate = Var::REAL.local().discrete().unit(&units::M_PER_S),

        // ----- parameters ----------------------------------------------------------------
        // Paper: k_p = 2 (V/mm) = 2000 V/m.
        /// Proportional gain kp (V/m).
        kp = Var::real(2000.0).tunable().unit(&V_PER_M).range(0.0, 1e8),
        // Paper: k_i = 3 (V/(mm.s)) = 3000 V/(m.s). The integrator state is kept in volts
        // (u_i), so retuning ki between steps changes only the future growth: bumpless.
        /// Integral gain ki (V/(m.s)).
        ki = Var::real(3000.0).tunable().unit(&V_PER_M_S).range(0.0, 1e9),
        // Paper: k_d = 0.021 (V.s/mm) = 21 V.s/m.
        /// Derivative gain kd (V.s/m).
        kd = Var::real(21.0).tunable().unit(&V_S_PER_M).range(0.0, 1e6),
        // Not in the paper (its PID is continuous). 1 ms is the project's communication step
        // and a usual servo-loop rate: 45 samples per period of the 22 Hz hydraulic mode.
        /// Sample time ts (s); 0 = sample at every communication point.
        ts = Var::real(1e-3).parameter().unit(&units::S).range(0.0, 10.0),
        /// Lower command limit u_min (V).
        u_min = Var::real(-U_RATED).tunable().unit(&units::V).range(-U_RATED, U_RATED),
        /// Upper command limit u_max (V).
        u_max = Var::real(U_RATED).tunable().unit(&units::V).range(-U_RATED, U_RATED),
        // Not in the paper. Conditional integration (clamping) rather than back-calculation:
        // it needs no tracking time constant, which the paper does not give and which would
        // be a second tuning knob interacting with ki; it cannot destabilise the loop (it only
        // ever skips an integration step); and with a 1 ms sample it stops the growth within
        // one sample of the saturation. It stops the integral from growing, it does not unwind
        // it: the unwinding is left to the error itself, as in the unsaturated loop.
        /// Anti-windup by conditional integration: the integral is frozen while the command is
        /// saturated and the error would drive it further into the limit.
        anti_windup = Var::boolean(true).tunable(),
        // Default 0: the plant measures the velocity (the paper's x2 is a state it feeds back),
        // so ė = ẏ − ẋ_d is the exact derivative of the error, with no differentiation noise
        // and no half-sample lag; it is what a continuous PID on e would use. 1 is for
        // position-only measurement; 2 avoids the reference feed-through of ẋ_d (a smooth
        // reference has no kick to avoid, so that costs tracking here).
        /// Derivative source: 0 = y_dot - x_d_dot, 1 = backward difference of the sampled error,
        /// 2 = y_dot only (derivative on the measurement).
        derivative_source = Var::integer(DERIVATIVE_FROM_VELOCITIES).parameter().range(0.0, 2.0),
        // Paper: no filter (continuous derivative). With velocities there is nothing to filter
        // in simulation; with the difference quotient a filter of a few samples tames it.
        /// Time constant of the first-order filter on the error rate tau_d (s); 0 = no filter.
        tau_d = Var::real(0.0).tunable().unit(&units::S).range(0.0, 10.0),
    }
}

/// The parameters, read once per call.
#[derive(Debug, Clone, Copy)]
struct Params {
    kp: f64,
    ki: f64,
    kd: f64,
    ts: f64,
    u_min: f64,
    u_max: f64,
    anti_windup: bool,
    derivative_source: i32,
    tau_d: f64,
}

impl Params {
    fn read(v: &Values<V>) -> Params {
        Params {
            kp: v.real(V::kp),
            ki: v.real(V::ki),
            kd: v.real(V::kd),
            ts: v.real(V::ts),
            u_min: v.real(V::u_min),
            u_max: v.real(V::u_max),
            anti_windup: v.boolean(V::anti_windup),
            derivative_source: v.integer(V::derivative_source),
            tau_d: v.real(V::tau_d),
        }
    }
}

/// The inputs the PID uses, at one communication point.
#[derive(Debug, Clone, Copy)]
struct Inputs {
    x_d: f64,
    x_d_dot: f64,
    y: f64,
    y_dot: f64,
}

impl Inputs {
    fn read(v: &Values<V>) -> Inputs {
        Inputs {
            x_d: v.real(V::x_d),
            x_d_dot: v.real(V::x_d_dot),
            y: v.real(V::y),
            y_dot: v.real(V::y_dot),
        }
    }
    /// The tracking error e = y − x_d (m).
    fn error(&self) -> f64 {
        self.y - self.x_d
    }
}

/// What the controller remembers of its last sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Sample {
    /// Time of the sample (s).
    t: f64,
    /// Error at the sample (m): integrated over the hold interval that follows it.
    e: f64,
    /// Command before saturation (V): decides whether the next integration step is skipped.
    u_unsat: f64,
}

/// The parts of the command of the last sample (V), and the error rate it used (m/s).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
struct Terms {
    u_p: f64,
    u_d: f64,
    u_unsat: f64,
    u: f64,
    e_rate: f64,
}

/// The seed-002 PID controller. The struct is the whole controller state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Servo002Pid {
    /// The sampling grid (origin t_start, next instant not taken).
    clock: SampleClock,
    /// The last sample; `None` before the first.
    last: Option<Sample>,
    /// Integrator state, the integral part u_i (V).
    u_i: f64,
    /// Filtered error rate (m/s): the state of the tau_d filter.
    e_rate: f64,
    /// The last sample's command and its parts.
    terms: Terms,
    /// Saturation of the last sample: −1 at u_min, +1 at u_max, 0 inside (for the events).
    saturated: i8,
}

impl Servo002Pid {
    /// The state before the first sample, with the sampling grid starting at `t0`.
    fn fresh(t0: f64) -> Servo002Pid {
        Servo002Pid {
            clock: SampleClock::new(t0),
            last: None,
            u_i: 0.0,
            e_rate: 0.0,
            terms: Terms::default(),
            saturated: 0,
        }
    }

    /// The held command u (V).
    pub fn command(&self) -> f64 {
        self.terms.u
    }

    /// The integrator state u_i (V).
    pub fn integral(&self) -> f64 {
        self.u_i
    }

    /// Takes a sample at `t`: integrates the previous sample's error over the interval it was
    /// held, updates the derivative filter, and computes the new command.
    fn sample(&mut self, p: &Params, inp: &Inputs, t: f64) {
        let e = inp.error();
        // Time since the previous sample: the hold interval of its command.
        let dt = self.last.map(|s| t - s.t).filter(|dt| *dt > 0.0);

        // Integral, forward Euler: the error of the previous sample over its hold interval.
        if let (Some(prev), Some(dt)) = (self.last, dt) {
            let du_i = -p.ki * prev.e * dt;
            // Conditional integration: skip the step when the previous command was already in
            // a limit and the step would push it further in.
            let winding =
                (prev.u_unsat >= p.u_max && du_i > 0.0) || (prev.u_unsat <= p.u_min && du_i < 0.0);
            if !(p.anti_windup && winding) {
                self.u_i += du_i;
            }
        }

        // Error rate.
        let raw = match p.derivative_source {
            DERIVATIVE_FROM_DIFFERENCE => match (self.last, dt) {
                (Some(prev), Some(dt)) => (e - prev.e) / dt,
                // No previous sample: no difference yet.
                _ => 0.0,
            },
            DERIVATIVE_ON_MEASUREMENT => inp.y_dot,
            _ => inp.y_dot - inp.x_d_dot,
        };
        self.e_rate = match dt {
            // Exact discretisation of τ_d ė_f' = ė − ė_f with ė held over the interval.
            Some(dt) => lag_step(self.e_rate, raw, p.tau_d, dt),
            // First sample: the filter starts in equilibrium with the rate it sees.
            None => raw,
        };

        let u_p = -p.kp * e;
        let u_d = -p.kd * self.e_rate;
        let u_unsat = u_p + self.u_i + u_d;
        let u = saturate(u_unsat, p.u_min, p.u_max);
        self.terms = Terms {
            u_p,
            u_d,
            u_unsat,
            u,
            e_rate: self.e_rate,
        };
        self.last = Some(Sample { t, e, u_unsat });
    }

    fn write_outputs(&self, values: &mut Values<V>, e: f64) {
        values.set_real(V::u, self.terms.u);
        values.set_real(V::e, e);
        values.set_real(V::u_p, self.terms.u_p);
        values.set_real(V::u_i, self.u_i);
        values.set_real(V::u_d, self.terms.u_d);
        values.set_real(V::u_unsat, self.terms.u_unsat);
        values.set_real(V::e_rate, self.terms.e_rate);
    }
}

impl Model for Servo002Pid {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "servo002_pid",
        name: "Seed 002 PID position controller",
        description: "Sampled PID position controller of seed 002 (kp = 2 V/mm, ki = 3 V/(mm.s), \
                      kd = 0.021 V.s/mm) with output saturation and conditional-integration \
                      anti-windup",
        seed: "002",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation:
            "The PID baseline of seed 002. Error e = y - x_d (m); command u = sat(-kp e \
            - ki integral(e) - kd e_rate, u_min, u_max) (V), where e_rate = y_dot - x_d_dot by \
            default (the exact error rate, since the plant measures the velocity), optionally \
            the backward difference of the sampled error or y_dot alone, through an optional \
            first-order filter tau_d. The paper's gains 2 / 3 / 0.021 are per mm: 2000 V/m, \
            3000 V/(m.s), 21 V.s/m.\n\n\
            Sampling: the controller samples at t = t_start + k ts (ts = 0: at every \
            communication point) and holds u in between. A communication step [t, t + h) that \
            contains a sampling instant samples once at t with the inputs at t. The integral is \
            forward Euler over the time elapsed between samples. The u computed in doStep(t, h) \
            is the command for [t, t + h]: the scenario master steps the controller before the \
            plant (coupling order controller, plant, reference). After initialisation u is \
            already computed from the initial inputs.\n\n\
            Anti-windup (anti_windup = true): conditional integration, the integral does not \
            grow while the command is saturated and the error would drive it further into the \
            limit. An event is logged whenever the command enters or leaves a limit. Tunable \
            parameters (gains, limits, tau_d, anti_windup) set between steps take effect at the \
            next sample; the integral is kept in volts, so a change of ki is bumpless. Inputs \
            x_d_ddot, x_d_dddot and p_load belong to the shared servo-controller interface and \
            are not used by the PID.",
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Servo002Pid::fresh(ctx.start_time))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Params::read(values);
        let inp = Inputs::read(values);
        let t0 = ctx.start_time;
        // The outputs are the command the first sample would give with the initial inputs; the
        // state stays before that sample, which the step at t_start takes (with the inputs the
        // master has set by then). Calling this again therefore gives the same result.
        let fresh = Servo002Pid::fresh(t0);
        let mut preview = fresh.clone();
        preview.sample(&p, &inp, t0);
        preview.write_outputs(values, inp.error());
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
        StepError::check_interval("servo002_pid", t, h)?;
        let p = Params::read(values);
        let inp = Inputs::read(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let mut next = self.clone();
            next.sample(&p, &inp, t);
            next.clock.take(due);
            if !(next.terms.u_unsat.is_finite() && next.u_i.is_finite()) {
                // Nothing is committed: the instance keeps its state at t.
                return Err(StepError::Discard(format!(
                    "servo002_pid: the command became non-finite at t = {t} s \
                     (u_p = {} V, u_i = {} V, u_d = {} V)",
                    next.terms.u_p, next.u_i, next.terms.u_d
                )));
            }
            next.saturated = report_saturation(
                "servo002_pid",
                self.saturated,
                saturation_side(next.terms.u_unsat, p.u_min, p.u_max),
                next.terms.u,
                next.terms.u_unsat,
                t,
                ctx,
            );
            *self = next;
        }
        self.write_outputs(values, inp.error());
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let (lo, hi) = (values.real(V::u_min), values.real(V::u_max));
        if lo >= hi {
            return Err(format!("u_min = {lo} V must be below u_max = {hi} V"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type Run = fmu_core::testing::Run<Servo002Pid>;

    /// What these tests read and set on a [`Run`] beyond `get`.
    trait RunExt {
        fn set_error(&mut self, e: f64);
        fn u(&self) -> f64;
    }

    impl RunExt for Run {
        fn set_error(&mut self, e: f64) {
            self.values.set_real(V::x_d, 0.0);
            self.values.set_real(V::y, e);
        }
        fn u(&self) -> f64 {
            self.values.real(V::u)
        }
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Servo002Pid>().unwrap();
    }

    /// The shared interface of lib.rs, with the names the scenarios connect.
    #[test]
    fn shared_interface() {
        use fmu_core::{Causality, VariableSet};
        let decl = |n: &str| V::DECLS.iter().find(|d| d.name == n).unwrap();
        for n in [
            "x_d",
            "x_d_dot",
            "x_d_ddot",
            "x_d_dddot",
            "y",
            "y_dot",
            "p_load",
        ] {
            assert_eq!(decl(n).causality, Causality::Input, "{n}");
        }
        for n in ["u", "e"] {
            assert_eq!(decl(n).causality, Causality::Output, "{n}");
        }
        assert_eq!(decl("u").unit.unwrap().name, "V");
        assert_eq!(decl("e").unit.unwrap().name, "m");
    }

    /// The paper's gains, converted from per-mm to per-m.
    #[test]
    fn default_gains_are_the_papers() {
        let p = Params::read(&Values::<V>::start());
        // 2 V/mm, 3 V/(mm.s), 0.021 V.s/mm in the display unit of each gain.
        assert_eq!(p.kp * V_PER_M.display[0].factor, 2.0);
        assert_eq!(p.ki * V_PER_M_S.display[0].factor, 3.0);
        assert!((p.kd * V_S_PER_M.display[0].factor - 0.021).abs() < 1e-15);
        assert_eq!((p.u_min, p.u_max, p.ts), (-10.0, 10.0, 1e-3));
    }

    /// P only: u = −kp e, the sign driving the load towards the reference, at initialisation
    /// already and after each sample.
    #[test]
    fn proportional_only() {
        let mut r = Run::new(|v| {
            v.set_real(V::ki, 0.0);
            v.set_real(V::kd, 0.0);
            v.set_real(V::x_d, 0.003);
        });
        // Load 3 mm behind the reference: e = -3 mm, u = +6 V (moves the load in +y).
        assert_eq!(r.values.real(V::e), -0.003);
        assert!((r.u() - 6.0).abs() < 1e-12, "{}", r.u());
        for k in 0..5 {
            let e = 1e-3 * (k as f64 - 2.0);
            r.set_error(e);
            r.step(1e-3);
            assert!((r.u() + 2000.0 * e).abs() < 1e-12, "e = {e}: u = {}", r.u());
            assert_eq!(r.values.real(V::e), e);
        }
        // Beyond the limits: saturated, with the unsaturated value visible.
        r.set_error(-0.02);
        r.step(1e-3);
        assert_eq!(r.u(), 10.0);
        assert_eq!(r.values.real(V::u_unsat), 40.0);
        r.set_error(0.02);
        r.step(1e-3);
        assert_eq!(r.u(), -10.0);
    }

    /// Initialisation computes u from the initial inputs without taking the sample: calling it
    /// twice changes nothing, and the first step's sample starts the integral from zero.
    #[test]
    fn initialize_is_idempotent_and_does_not_integrate() {
        let mut r = Run::new(|v| v.set_real(V::y, 0.001));
        let u0 = r.u();
        assert!((u0 + 2.0).abs() < 1e-12, "{u0}");
        let before = (r.model.clone(), r.values.clone());
        let mut ctx = Ctx::new(None, 0.0, &mut r.events);
        r.model.initialize(&mut r.values, &mut ctx).unwrap();
        assert_eq!((r.model.clone(), r.values.clone()), before);
        r.step(1e-3);
        assert_eq!(r.u(), u0);
        assert_eq!(r.values.real(V::u_i), 0.0);
        r.step(1e-3);
        // Now one sample of e = 1 mm integrated over 1 ms: -3000 * 1e-3 * 1e-3 V.
        assert!((r.values.real(V::u_i) + 3e-3).abs() < 1e-15);
    }

    /// A constant error ramps the integral by ki e ts per sample (forward Euler).
    #[test]
    fn integral_accumulates() {
        let mut r = Run::new(|v| {
            v.set_real(V::kp, 0.0);
            v.set_real(V::kd, 0.0);
            v.set_real(V::y, -0.001);
        });
        for k in 0..100 {
            r.step(1e-3);
            // After the sample at t = k ms: k samples of 3000 * 1e-3 V/s * 1 ms.
            let expect = 3.0 * 1e-3 * k as f64;
            assert!((r.u() - expect).abs() < 1e-12, "k = {k}: {}", r.u());
        }
        // 1 mm behind for 0.1 s at 3 V/(mm.s): 0.3 V (less the last interval, not yet summed).
        assert!((r.model.integral() - 0.297).abs() < 1e-12);
    }

    /// Held in saturation by a large error for 1 s, the integral stops growing with
    /// anti-windup and winds up by ki e T without; after the error reverses the command with
    /// anti-windup leaves the limit at once, the wound-up one stays saturated.
    #[test]
    fn anti_windup_stops_the_integral_under_saturation() {
        let run = |anti_windup: bool| {
            let mut r = Run::new(|v| v.set_boolean(V::anti_windup, anti_windup));
            let mut saturated_after_reversal = 0;
            let mut u_i_peak = 0.0f64;
            for k in 0..1500 {
                // 10 mm behind for 1 s (kp e = 20 V: saturated), then 1 mm ahead.
                r.set_error(if k < 1000 { -0.01 } else { 0.001 });
                r.step(1e-3);
                u_i_peak = u_i_peak.max(r.values.real(V::u_i));
                if k >= 1000 && r.u() == 10.0 {
                    saturated_after_reversal += 1;
                }
            }
            (u_i_peak, saturated_after_reversal, r.events)
        };
        let (with, sat_with, events) = run(true);
        let (without, sat_without, _) = run(false);
        // Without: 3000 V/(m.s) * 10 mm * 1 s = 30 V (samples 1..1000 each integrate the
        // error held over the 1 ms before them).
        assert!((without - 30.0).abs() < 1e-9, "{without}");
        // With: the first sample is already saturated, so nothing is ever integrated.
        assert_eq!(with, 0.0);
        assert_eq!(sat_with, 0);
        // Wound up: -2 V proportional against 30 V of integral stays at the limit until the
        // integral is down to 12 V, (30 - 12) V / (3 V/s) = 6 s: the whole remaining 0.5 s.
        assert_eq!(sat_without, 500);
        assert!(events[0].contains("saturated at u_max"), "{events:?}");
        assert!(events[1].contains("left saturation"), "{events:?}");
    }

    /// Anti-windup does not freeze the integral when the error pulls out of the limit.
    #[test]
    fn anti_windup_lets_the_integral_unwind() {
        let mut r = Run::new(|v| {
            v.set_real(V::kp, 0.0);
            v.set_real(V::kd, 0.0);
            v.set_real(V::u_max, 0.5);
        });
        r.set_error(-0.001);
        for _ in 0..400 {
            r.step(1e-3);
        }
        // Growing at 3 V/s it stops within one sample of the 0.5 V limit.
        let peak = r.values.real(V::u_i);
        assert!((0.5..0.5 + 3.1e-3).contains(&peak), "{peak}");
        r.set_error(0.001);
        r.step(1e-3);
        r.step(1e-3);
        assert!(r.values.real(V::u_i) < peak);
        assert!(r.u() < 0.5);
    }

    /// ts = 2 ms with h = 1 ms: a new command at t = 0, 2, 4, ... ms, held for two steps.
    #[test]
    fn sample_and_hold_on_a_coarser_grid() {
        let mut r = Run::new(|v| {
            v.set_real(V::ts, 2e-3);
            v.set_real(V::ki, 0.0);
            v.set_real(V::kd, 0.0);
        });
        let mut us = Vec::new();
        for k in 0..10 {
            // The error changes every step; only every other one is sampled.
            r.set_error(-1e-4 * k as f64);
            r.step(1e-3);
            us.push(r.u());
            // e follows the inputs at every step.
            assert_eq!(r.values.real(V::e), -1e-4 * k as f64);
        }
        for k in 0..10 {
            let sampled = (k / 2 * 2) as f64;
            assert!((us[k] - 0.2 * sampled).abs() < 1e-12, "k = {k}: {us:?}");
        }
        // The integral sees the 2 ms hold interval: e = 1 mm held for 2 ms.
        let mut r = Run::new(|v| {
            v.set_real(V::ts, 2e-3);
            v.set_real(V::kp, 0.0);
            v.set_real(V::kd, 0.0);
            v.set_real(V::y, -0.001);
        });
        for _ in 0..3 {
            r.step(1e-3);
        }
        assert!((r.u() - 3000.0 * 1e-3 * 2e-3).abs() < 1e-15, "{}", r.u());
    }

    /// Steps that are not a divisor of ts: the sample is taken at the step that contains its
    /// instant, never later; instants sharing a step give one sample; the integral keeps its
    /// rate per second.
    #[test]
    fn sampling_on_a_grid_that_does_not_divide_ts() {
        let mut r = Run::new(|v| {
            v.set_real(V::ts, 1e-3);
            v.set_real(V::kp, 0.0);
            v.set_real(V::kd, 0.0);
            v.set_real(V::y, -0.001);
        });
        // 0.7 ms steps: the instants 0, 1, 2, 3 ms fall in the steps from 0, 0.7, 1.4, 2.8 ms.
        let mut sampled = Vec::new();
        for _ in 0..5 {
            let before = r.model.last.map(|s| s.t);
            r.step(7e-4);
            sampled.push(r.model.last.map(|s| s.t) != before);
        }
        assert_eq!(sampled, [true, true, true, false, true]);
        // 3 ms steps: every step samples once, the integral grows by ki e * 3 ms.
        let mut r = Run::new(|v| {
            v.set_real(V::kp, 0.0);
            v.set_real(V::kd, 0.0);
            v.set_real(V::y, -0.001);
        });
        for _ in 0..4 {
            r.step(3e-3);
        }
        assert!((r.model.integral() - 3.0 * 9e-3).abs() < 1e-12);
        // ts = 0: every communication point.
        let mut r = Run::new(|v| v.set_real(V::ts, 0.0));
        for k in 0..4 {
            r.set_error(1e-4 * k as f64);
            r.step(0.5e-3 * (k + 1) as f64);
            assert!((r.values.real(V::u_p) + 0.2 * k as f64).abs() < 1e-12);
        }
    }

    /// The three derivative sources, and the filter.
    #[test]
    fn derivative_sources_and_filter() {
        let set = |v: &mut Values<V>| {
            v.set_real(V::kp, 0.0);
            v.set_real(V::ki, 0.0);
            v.set_real(V::x_d_dot, 0.1);
            v.set_real(V::y_dot, 0.04);
        };
        // Velocities: e_rate = 0.04 - 0.1, u = 21 * 0.06 V.
        let r = Run::new(set);
        assert!((r.u() - 21.0 * 0.06).abs() < 1e-12);
        // Measurement only: -21 * 0.04 V.
        let r = Run::new(|v| {
            set(v);
            v.set_integer(V::derivative_source, DERIVATIVE_ON_MEASUREMENT);
        });
        assert!((r.u() + 21.0 * 0.04).abs() < 1e-12);
        // Difference: 0 at the first sample, then (e_k - e_k-1) / ts.
        let mut r = Run::new(|v| {
            set(v);
            v.set_integer(V::derivative_source, DERIVATIVE_FROM_DIFFERENCE);
        });
        assert_eq!(r.u(), 0.0);
        r.step(1e-3);
        r.set_error(2e-5);
        r.step(1e-3);
        assert!((r.values.real(V::e_rate) - 0.02).abs() < 1e-12);
        // Filter: after a rate step the filtered rate follows 1 - exp(-t/tau_d) per sample.
        let mut r = Run::new(|v| v.set_real(V::tau_d, 5e-3));
        r.step(1e-3);
        r.values.set_real(V::y_dot, 0.1);
        for _ in 0..5 {
            r.step(1e-3);
        }
        let expect = 0.1 * (1.0 - (-1.0f64).exp());
        assert!((r.values.real(V::e_rate) - expect).abs() < 1e-12);
    }

    #[test]
    fn validate_rejects_crossed_limits() {
        let mut v = Values::<V>::start();
        v.set_real(V::u_min, 5.0);
        v.set_real(V::u_max, 4.0);
        assert!(Servo002Pid::validate(&v).unwrap_err().contains("u_min"));
    }

    #[test]
    fn bad_step_is_discarded_not_panicking() {
        let mut r = Run::new(|_| {});
        let before = r.model.clone();
        let mut ctx = Ctx::new(None, 0.0, &mut r.events);
        let e = r
            .model
            .step(&mut r.values, 0.0, -1.0, &mut ctx)
            .unwrap_err();
        assert!(matches!(e, StepError::Discard(_)));
        assert_eq!(r.model, before);
    }

    /// A clone taken mid-run (what fmi2GetFMUstate stores) and a serialised copy continue bit
    /// for bit, on a grid where the hold matters (ts = 2 ms, h = 1 ms).
    #[test]
    fn restored_state_reproduces_bit_for_bit() {
        let drive = |r: &mut Run, k: usize| {
            let t = k as f64 * 1e-3;
            r.set_error(0.01 * (13.0 * t).sin());
            r.values.set_real(V::y_dot, 0.13 * (13.0 * t).cos() + 0.02);
            r.step(1e-3);
        };
        let mut r = Run::new(|v| {
            v.set_real(V::ts, 2e-3);
            v.set_real(V::tau_d, 3e-3);
            v.set_real(V::u_max, 3.0);
        });
        for k in 0..51 {
            drive(&mut r, k);
        }
        let saved = (r.model.clone(), r.values.clone(), r.t);
        let bytes = serde_json::to_string(&r.model).unwrap();
        let mut tail = Vec::new();
        for k in 51..301 {
            drive(&mut r, k);
            tail.push(r.values.clone());
        }
        assert!(
            r.events.len() >= 2,
            "the run should saturate: {:?}",
            r.events
        );
        // The clone, and a copy through the serialised form.
        let restored: Servo002Pid = serde_json::from_str(&bytes).unwrap();
        assert_eq!(restored, saved.0);
        let mut s = Run::new(|_| {});
        s.model = restored;
        s.values = saved.1;
        s.t = saved.2;
        for (k, expected) in (51..301).zip(&tail) {
            drive(&mut s, k);
            assert_eq!(&s.values, expected, "k = {k}");
        }
        assert_eq!(s.model, r.model);
    }
}
