//! The seed-001 loop by hand, for what a scenario run cannot show: the controllers' states
//! across a serialisation, and `nominal_test`'s bit-for-bit digests (the closed-loop claims
//! run the scenario files in-process: fmu-pack/tests/closed_loops.rs). The loop has the
//! scenarios' timing (controller, then plant; h = 10 ms, the controllers' sample time), the Sec. 5
//! reference `q_d = [10 sin(0.2 t + 8) + 25, 25 sin(0.2 t + 10.5) − 59.8]` deg and the 20 kg
//! payload (the plant's default). Metrics are the paper's: Me = max |e|, μ = mean |e|,
//! σ = standard deviation of |e| (Table 2), in degrees.

use crate::manip001_pi::{self, Manip001Pi};
use crate::manip001_ppc::{self, Manip001Ppc};
use fmu_core::{Ctx, Model, Value, Values, VariableSet};
use fmu_plant::manip001::{Manip001, V as P};

const DEG: f64 = core::f64::consts::PI / 180.0;
/// Communication step (s); `MANIP001_H` overrides it (a tuning aid).
fn h() -> f64 {
    std::env::var("MANIP001_H")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.01)
}

/// The Sec. 5 reference `[q, q̇, q̈]` per joint (rad).
pub fn reference(t: f64) -> [[f64; 3]; 2] {
    let w = 0.2;
    let one = |a: f64, phase: f64, centre: f64| {
        let (s, c) = (w * t + phase).sin_cos();
        [
            (centre + a * s) * DEG,
            a * w * c * DEG,
            -a * w * w * s * DEG,
        ]
    };
    [one(10.0, 8.0, 25.0), one(25.0, 10.5, -59.8)]
}

/// Me, μ, σ of |e| per joint (deg).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    pub me: [f64; 2],
    pub mean: [f64; 2],
    pub std: [f64; 2],
}

fn metrics(errors: &[[f64; 2]]) -> Metrics {
    let n = errors.len() as f64;
    let mut m = Metrics {
        me: [0.0; 2],
        mean: [0.0; 2],
        std: [0.0; 2],
    };
    for j in 0..2 {
        let a: Vec<f64> = errors.iter().map(|e| e[j].abs() / DEG).collect();
        m.me[j] = a.iter().cloned().fold(0.0, f64::max);
        m.mean[j] = a.iter().sum::<f64>() / n;
        m.std[j] = (a.iter().map(|x| (x - m.mean[j]).powi(2)).sum::<f64>() / n).sqrt();
    }
    m
}

/// Sets real parameters from `MANIP001_SET="name=value,..."` (a tuning aid).
pub fn overrides<W: VariableSet>(values: &mut Values<W>, var: &str) {
    if let Ok(set) = std::env::var(var) {
        for kv in set.split(',').filter(|s| !s.is_empty()) {
            let (k, x) = kv.split_once('=').unwrap();
            let i = W::DECLS.iter().position(|d| d.name == k).unwrap();
            let slot = values.get_mut(i).unwrap();
            *slot = match (x, &*slot) {
                ("true", _) => Value::Boolean(true),
                ("false", _) => Value::Boolean(false),
                (_, Value::Integer(_)) => Value::Integer(x.parse().unwrap()),
                _ => Value::Real(x.parse().unwrap()),
            };
        }
    }
}

/// A controller of the interface in a closed loop.
pub trait Loop {
    /// Initialises (first call) or steps the controller at `t` with the plant's measurements
    /// `meas = [q1, q2, q1_dot, q2_dot, p11, p12, p21, p22]` and returns `[u1, u2]`.
    fn control(&mut self, t: f64, r: [[f64; 3]; 2], meas: [f64; 8], first: bool) -> [f64; 2];
}

/// Runs the loop to `stop`; returns the metrics of the measured errors and the errors.
pub fn run(c: &mut dyn Loop, stop: f64, set_plant: impl FnOnce(&mut Values<P>)) -> Metrics {
    let mut events = Vec::new();
    let mut ctx = Ctx::new(None, 0.0, &mut events);
    let mut pv = Values::<P>::start();
    set_plant(&mut pv);
    overrides(&mut pv, "MANIP001_PLANT");
    let r0 = reference(0.0);
    pv.set_real(P::q1_start, r0[0][0]);
    pv.set_real(P::q2_start, r0[1][0]);
    let mut plant = Manip001::instantiate(&pv, &mut ctx).unwrap();
    plant.initialize(&mut pv, &mut ctx).unwrap();
    let n = (stop / h()).round() as usize;
    let mut errors = Vec::with_capacity(n);
    let delayed = std::env::var("MANIP001_DELAY").is_ok();
    let mut u_last = [0.0; 2];
    for k in 0..n {
        let t = k as f64 * h();
        let r = reference(t);
        let meas = [
            pv.real(P::q1),
            pv.real(P::q2),
            pv.real(P::q1_dot),
            pv.real(P::q2_dot),
            pv.real(P::p11),
            pv.real(P::p12),
            pv.real(P::p21),
            pv.real(P::p22),
        ];
        errors.push([meas[0] - r[0][0], meas[1] - r[1][0]]);
        let u = c.control(t, r, meas, k == 0);
        if std::env::var("MANIP001_TRACE").is_ok() && k.is_multiple_of(trace_every()) {
            println!(
                "t {t:.2} e {:.3} {:.3} deg u {:.3} {:.3} p {:.2} {:.2} {:.2} {:.2} MPa",
                errors[k][0] / DEG,
                errors[k][1] / DEG,
                u[0],
                u[1],
                meas[4] * 1e-6,
                meas[5] * 1e-6,
                meas[6] * 1e-6,
                meas[7] * 1e-6
            );
        }
        // MANIP001_DELAY (a tuning aid): the command reaches the plant one step late, as in a
        // Jacobi master (libcosim).
        let u = if delayed {
            std::mem::replace(&mut u_last, u)
        } else {
            u
        };
        pv.set_real(P::u1, u[0]);
        pv.set_real(P::u2, u[1]);
        plant.step(&mut pv, t, h(), &mut ctx).unwrap();
    }
    metrics(&errors)
}

/// Writes the interface inputs of any manip001 controller.
macro_rules! set_inputs {
    ($v:expr, $C:ident, $r:expr, $m:expr) => {
        for (var, x) in [
            ($C::q1_d, $r[0][0]),
            ($C::q1_d_dot, $r[0][1]),
            ($C::q1_d_ddot, $r[0][2]),
            ($C::q2_d, $r[1][0]),
            ($C::q2_d_dot, $r[1][1]),
            ($C::q2_d_ddot, $r[1][2]),
            ($C::q1, $m[0]),
            ($C::q2, $m[1]),
            ($C::q1_dot, $m[2]),
            ($C::q2_dot, $m[3]),
            ($C::p11, $m[4]),
            ($C::p12, $m[5]),
            ($C::p21, $m[6]),
            ($C::p22, $m[7]),
        ] {
            $v.set_real(var, x);
        }
    };
}

pub struct Pi {
    c: Manip001Pi,
    pub v: Values<manip001_pi::V>,
}

impl Pi {
    pub fn new() -> Pi {
        let mut v = Values::<manip001_pi::V>::start();
        overrides(&mut v, "MANIP001_PI");
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        Pi {
            c: Manip001Pi::instantiate(&v, &mut ctx).unwrap(),
            v,
        }
    }
}

impl Loop for Pi {
    fn control(&mut self, t: f64, r: [[f64; 3]; 2], m: [f64; 8], first: bool) -> [f64; 2] {
        use manip001_pi::V as C;
        set_inputs!(self.v, C, r, m);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        if first {
            self.c.initialize(&mut self.v, &mut ctx).unwrap();
        }
        self.c.step(&mut self.v, t, h(), &mut ctx).unwrap();
        [self.v.real(C::u1), self.v.real(C::u2)]
    }
}

pub struct Ppc {
    c: Manip001Ppc,
    pub v: Values<manip001_ppc::V>,
    /// Samples where |e_i| >= k_a1 (checked at every step).
    pub outside: usize,
}

impl Ppc {
    pub fn new(set: impl FnOnce(&mut Values<manip001_ppc::V>)) -> Ppc {
        let mut v = Values::<manip001_ppc::V>::start();
        set(&mut v);
        overrides(&mut v, "MANIP001_PPC");
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        Ppc {
            c: Manip001Ppc::instantiate(&v, &mut ctx).unwrap(),
            v,
            outside: 0,
        }
    }
}

impl Loop for Ppc {
    fn control(&mut self, t: f64, r: [[f64; 3]; 2], m: [f64; 8], first: bool) -> [f64; 2] {
        use manip001_ppc::V as C;
        set_inputs!(self.v, C, r, m);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        if first {
            self.c.initialize(&mut self.v, &mut ctx).unwrap();
        }
        self.c.step(&mut self.v, t, h(), &mut ctx).unwrap();
        let kb = self.v.real(C::k_a1);
        if self.v.real(C::e1).abs() >= kb || self.v.real(C::e2).abs() >= kb {
            self.outside += 1;
        }
        if std::env::var("MANIP001_TRACE").is_ok()
            && ((t / h()).round() as usize).is_multiple_of(trace_every())
        {
            println!(
                "  ppc z2 {:.4} {:.4} deg/s z3 {:.0} {:.0} N f1 {:.3} {:.3} f2 {:.0} {:.0}",
                self.v.real(C::z2_1) / DEG,
                self.v.real(C::z2_2) / DEG,
                self.v.real(C::z3_1),
                self.v.real(C::z3_2),
                self.v.real(C::f1_hat_1),
                self.v.real(C::f1_hat_2),
                self.v.real(C::f2_hat_1),
                self.v.real(C::f2_hat_2)
            );
        }
        [self.v.real(C::u1), self.v.real(C::u2)]
    }
}

/// Samples between trace lines (`MANIP001_EVERY`, default 100).
fn trace_every() -> usize {
    std::env::var("MANIP001_EVERY")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100)
}

/// C2's adaptive weights are part of its state: serialised (postcard, as the FMU state payload)
/// after 3 s of adaptation and restored into a fresh instance, the copy continues with the same
/// commands and weights as the original.
#[test]
fn ppc_weights_survive_a_state_round_trip() {
    let mut c = Ppc::new(|_| {});
    let mut events = Vec::new();
    let mut ctx = Ctx::new(None, 0.0, &mut events);
    let mut pv = Values::<P>::start();
    let r0 = reference(0.0);
    pv.set_real(P::q1_start, r0[0][0]);
    pv.set_real(P::q2_start, r0[1][0]);
    let mut plant = Manip001::instantiate(&pv, &mut ctx).unwrap();
    plant.initialize(&mut pv, &mut ctx).unwrap();
    let meas = |pv: &Values<P>| {
        [
            P::q1,
            P::q2,
            P::q1_dot,
            P::q2_dot,
            P::p11,
            P::p12,
            P::p21,
            P::p22,
        ]
        .map(|v| pv.real(v))
    };
    let h = 0.01;
    for k in 0..300 {
        let t = k as f64 * h;
        let u = c.control(t, reference(t), meas(&pv), k == 0);
        pv.set_real(P::u1, u[0]);
        pv.set_real(P::u2, u[1]);
        plant.step(&mut pv, t, h, &mut ctx).unwrap();
    }
    let bytes = postcard::to_allocvec(&c.c).unwrap();
    let restored: Manip001Ppc = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(restored, c.c);
    let mut copy = Ppc::new(|_| {});
    copy.c = restored;
    copy.v = c.v.clone();
    let adapted = c.v.real(manip001_ppc::V::f1_hat_1);
    assert!(adapted.abs() > 1e-3, "the weights moved: {adapted}");
    let t = 3.0;
    let m = meas(&pv);
    let a = c.control(t, reference(t), m, false);
    let b = copy.control(t, reference(t), m, false);
    assert_eq!(a, b);
    assert_eq!(copy.c, c.c);
}

/// C3 (`manip001_ac`) in the loop, with the shipped offline weights.
pub struct Ac {
    c: crate::manip001_ac::Manip001Ac,
    pub v: Values<crate::manip001_ac::V>,
    /// Samples where |e_i| >= k_a1 (checked at every step).
    pub outside: usize,
}

fn ac_resources() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/manip001_ac")
}

impl Ac {
    pub fn new(set: impl FnOnce(&mut Values<crate::manip001_ac::V>)) -> Ac {
        let mut v = Values::<crate::manip001_ac::V>::start();
        set(&mut v);
        overrides(&mut v, "MANIP001_AC");
        let mut events = Vec::new();
        let res = ac_resources();
        let mut ctx = Ctx::new(Some(&res), 0.0, &mut events);
        Ac {
            c: crate::manip001_ac::Manip001Ac::instantiate(&v, &mut ctx).unwrap(),
            v,
            outside: 0,
        }
    }
}

impl Loop for Ac {
    fn control(&mut self, t: f64, r: [[f64; 3]; 2], m: [f64; 8], first: bool) -> [f64; 2] {
        use crate::manip001_ac::V as C;
        set_inputs!(self.v, C, r, m);
        let mut events = Vec::new();
        let res = ac_resources();
        let mut ctx = Ctx::new(Some(&res), 0.0, &mut events);
        if first {
            self.c.initialize(&mut self.v, &mut ctx).unwrap();
        }
        self.c.step(&mut self.v, t, h(), &mut ctx).unwrap();
        let kb = self.v.real(C::k_a1);
        if self.v.real(C::e1).abs() >= kb || self.v.real(C::e2).abs() >= kb {
            self.outside += 1;
        }
        if std::env::var("MANIP001_TRACE").is_ok()
            && ((t / h()).round() as usize).is_multiple_of(trace_every())
        {
            println!(
                "  ac fd {:.4} {:.4} V q_hat {:.4} delta {:.5}",
                self.v.real(C::fd1),
                self.v.real(C::fd2),
                self.v.real(C::q_hat),
                self.v.real(C::stage_cost)
            );
        }
        [self.v.real(C::u1), self.v.real(C::u2)]
    }
}
