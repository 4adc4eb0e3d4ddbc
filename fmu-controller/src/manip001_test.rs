//! Closed-loop tests of the seed-001 controllers on the `manip001` plant, with the scenarios'
//! timing (controller, then plant; h = 10 ms, the controllers' sample time), the Sec. 5
//! reference `q_d = [10 sin(0.2 t + 8) + 25, 25 sin(0.2 t + 10.5) − 59.8]` deg and the 20 kg
//! payload (the plant's default). Metrics are the paper's: Me = max |e|, μ = mean |e|,
//! σ = standard deviation of |e| (Table 2), in degrees.

use crate::manip001_pi::{self, Manip001Pi};
use crate::manip001_ppc::{self, Manip001Ppc};
use fmu_core::{Ctx, Model, Value, Values, VariableSet};
use fmu_plant::manip001::{Manip001, V as P};

const DEG: f64 = core::f64::consts::PI / 180.0;
/// The comparison's length here (s): one period of the 0.2 rad/s reference (the tests run
/// unoptimised in the suite; the scenarios' two periods, 62.8 s, are run through the FMUs by
/// tests/test_manip001.py).
pub const PERIOD: f64 = 31.4;
/// Length of the runs that only need to show convergence or divergence (s).
pub const SHORT: f64 = 10.0;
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

fn show(name: &str, m: &Metrics) {
    println!(
        "{name}: boom Me {:.4} mean {:.4} std {:.4}; arm Me {:.4} mean {:.4} std {:.4} (deg)",
        m.me[0], m.mean[0], m.std[0], m.me[1], m.mean[1], m.std[1]
    );
}

/// C2 on the plant: no error outside k_a1(t) at any sample, and better than C1 on every
/// metric of both joints (the paper's Table 2 ordering; the figures are printed); C1 tracks
/// within a few degrees (Table 2: Me 1.61 deg). `MANIP001_STOP` sets the length (a tuning aid;
/// the scenarios' 62.8 s gives the figures `scripts/family manip001_sine` reports).
#[test]
fn ppc_tracks_within_its_bounds_and_beats_pi() {
    let stop = std::env::var("MANIP001_STOP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(PERIOD);
    let mut c = Ppc::new(|_| {});
    let noise = std::env::var("MANIP001_NOISE").is_ok();
    let m = run(&mut c, stop, |v| v.set_boolean(P::noise_on, noise));
    show("C2 PPC", &m);
    let pi = run(&mut Pi::new(), stop, |v| v.set_boolean(P::noise_on, noise));
    show("C1 PI", &pi);
    for j in 0..2 {
        assert!(pi.me[j] < 5.0 && pi.mean[j] > 0.01, "{pi:?}");
    }
    println!(
        "C2 samples outside k_a1: {} (controller count {})",
        c.outside,
        c.v.integer(manip001_ppc::V::violations)
    );
    assert_eq!(c.outside, 0);
    assert_eq!(c.v.integer(manip001_ppc::V::violations), 0);
    for j in 0..2 {
        assert!(m.me[j] < pi.me[j] && m.mean[j] < pi.mean[j] && m.std[j] < pi.std[j]);
    }
}

/// The printed γ1 = 1.2 (which breaks 0 < γ1 < 1) with the printed k11 = 16: it diverges with
/// the printed η_ϑ2 = 210 and holds its bounds with the force-level ϑ2 adaptation off. Both
/// are asserted so that a change in the controller that alters either shows here.
#[test]
fn ppc_with_the_printed_gamma1() {
    let printed = |v: &mut Values<manip001_ppc::V>| {
        v.set_real(manip001_ppc::V::gamma1, 1.2);
        v.set_real(manip001_ppc::V::k11, 16.0);
    };
    let mut c = Ppc::new(printed);
    let m = run(&mut c, PERIOD, |_| {});
    show("C2 PPC, gamma1 = 1.2, k11 = 16", &m);
    assert!(c.outside > 100, "{}", c.outside);
    let mut c = Ppc::new(|v| {
        printed(v);
        v.set_real(manip001_ppc::V::eta_v2, 0.0);
    });
    let m = run(&mut c, SHORT, |_| {});
    show("C2 PPC, gamma1 = 1.2, k11 = 16, eta_theta2 = 0", &m);
    assert_eq!(c.outside, 0);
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

/// The rig's sensor noise (Sec. 5: ±0.5 mm on the cylinder displacements, ±0.07 MPa on the
/// pressures): C1 still tracks (within 20 % of its noise-free mean |e|), and so does C2 with
/// its defaults (γ1 = 0.9, angle observer τ_q = 0.04 s) on the scenarios' noise seed 1, inside
/// k_a1(t) at every sample and better than C1 on the mean. Without the observer, with γ1 = 0.8
/// (seed 000's value), or on noise seed 3 (one of the two of seeds 1-12, 3 and 8, whose
/// start-up transient it does not survive; measured when the noise came to be drawn per sensor
/// sample, which moved the failing seeds from 7 and two others) C2 diverges. Asserted both ways, so that a change that
/// breaks, or makes unneeded, the observer or the choice of γ1, or that fixes the start-up,
/// shows here.
#[test]
fn sensor_noise_needs_c2s_observer_and_gamma1() {
    let noisy = |v: &mut Values<P>| v.set_boolean(P::noise_on, true);
    let clean = run(&mut Pi::new(), SHORT, |_| {});
    let pi = run(&mut Pi::new(), SHORT, noisy);
    show("C1 PI, rig noise", &pi);
    for j in 0..2 {
        assert!(
            (pi.mean[j] / clean.mean[j] - 1.0).abs() < 0.2,
            "{pi:?} {clean:?}"
        );
    }
    let mut c = Ppc::new(|_| {});
    let m = run(&mut c, PERIOD, noisy);
    show("C2 PPC, rig noise", &m);
    assert_eq!(c.outside, 0);
    for j in 0..2 {
        assert!(m.mean[j] < 0.6 * pi.mean[j], "{m:?} {pi:?}");
    }
    type Set = fn(&mut Values<manip001_ppc::V>);
    for (what, set, seed) in [
        (
            "no observer",
            (|v| v.set_real(manip001_ppc::V::tau_q, 0.0)) as Set,
            1,
        ),
        (
            "gamma1 = 0.8",
            |v| v.set_real(manip001_ppc::V::gamma1, 0.8),
            1,
        ),
        ("noise seed 3", |_| {}, 3),
    ] {
        let mut c = Ppc::new(set);
        let m = run(&mut c, 3.0, |v| {
            noisy(v);
            v.set_integer(P::noise_seed, seed);
        });
        show(&format!("C2 PPC, rig noise, {what}"), &m);
        assert!(
            c.outside > 200,
            "{what}: {} of 300 samples outside",
            c.outside
        );
    }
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

/// C3 with F_D held at zero (`fd_max` tiny, adaptation off) is C2: the same commands sample
/// by sample (C2's code runs on C3's values). And C3 with the shipped weights, online and
/// frozen, stays inside k_a1(t) over a short run (2 s, cheap in debug; `MANIP001_STOP` sets
/// the length; `scripts/family manip001_sine` reports the scenarios' 62.8 s through the
/// FMUs).
#[test]
fn ac_reduces_to_c2_and_holds_its_bounds() {
    use crate::manip001_ac::V as A;
    let short = 0.5;
    let mut c2 = Ppc::new(|_| {});
    let m2 = run(&mut c2, short, |_| {});
    let mut c3 = Ac::new(|v| {
        v.set_real(A::fd_max, 1e-6);
        v.set_boolean(A::adapt_online, false);
    });
    let m3 = run(&mut c3, short, |_| {});
    for j in 0..2 {
        assert!(
            (m2.mean[j] - m3.mean[j]).abs() < 1e-4 * m2.mean[j],
            "{m2:?} {m3:?}"
        );
    }
    let stop = std::env::var("MANIP001_STOP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0);
    for adapt in [true, false] {
        let mut c = Ac::new(|v| v.set_boolean(A::adapt_online, adapt));
        let m = run(&mut c, stop, |_| {});
        show(&format!("C3 adapt_online = {adapt}"), &m);
        assert_eq!(c.outside, 0);
        assert_eq!(c.v.integer(A::violations), 0);
        assert!(c.v.real(A::fd1).abs() <= 0.05 && c.v.real(A::fd2).abs() <= 0.05);
    }
}
