//! Bit-for-bit pins of the seed-001 and seed-003 closed loops (plant and controller, 2 s): a
//! digest of every variable of both models at every communication point, compared with
//! digests recorded before the nominal models moved into `hydraulics` (issue 18, item 8).
//! A change of any output bit of either model changes the digest. Each loop runs once with
//! the declared defaults and once with the geometry parameters perturbed (each by its own
//! factor), so that a parameter read into the wrong field shows too.
//!
//! The digest is FNV-1a over the values' bits (no cryptographic hash needed: it guards
//! against accidents, not adversaries).

use crate::boom003_arc::{self, Boom003Arc};
use crate::boom003_pid::{self, Boom003Pid};
use crate::manip001_test::{self as m, Loop};
use fmu_core::{Ctx, Model, Value, Values, VariableSet};
use fmu_plant::boom003::{Boom003, V as BP};
use fmu_plant::manip001::V as MP;

/// FNV-1a over 64-bit words.
#[derive(Debug, Clone, Copy)]
struct Digest(u64);

impl Digest {
    fn new() -> Digest {
        Digest(0xcbf2_9ce4_8422_2325)
    }

    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn real(&mut self, x: f64) {
        self.word(x.to_bits());
    }

    /// Every variable of a value set, in value-reference order.
    fn values<W: VariableSet>(&mut self, v: &Values<W>) {
        for i in 0..W::DECLS.len() {
            match v.get(i).unwrap() {
                Value::Real(x) => self.real(*x),
                Value::Integer(x) => self.word(*x as u64),
                Value::Boolean(x) => self.word(u64::from(*x)),
                Value::String(s) => s.bytes().for_each(|b| self.word(u64::from(b))),
            }
        }
    }
}

/// Multiplies the named real variables, the k-th by `1 + 1e-3 (k + 1)`.
fn perturb<W: VariableSet>(v: &mut Values<W>, names: &[&str]) {
    for (k, name) in names.iter().enumerate() {
        let i = W::DECLS.iter().position(|d| d.name == *name).unwrap();
        match v.get_mut(i).unwrap() {
            Value::Real(x) => *x *= 1.0 + 1e-3 * (k + 1) as f64,
            other => panic!("{name}: {other:?} is not real"),
        }
    }
}

/// The boom003 plant's linkage, cylinder and valve parameters.
const BOOM003_PLANT: &[&str] = &[
    "l_boom",
    "l_stick",
    "l_bucket",
    "m_boom",
    "m_stick",
    "m_bucket",
    "i_boom",
    "i_stick",
    "i_bucket",
    "com_fraction",
    "q_stick",
    "q_bucket",
    "b_joint",
    "t_coulomb",
    "a1",
    "a2",
    "stroke",
    "retracted",
    "base_pin_x",
    "base_pin_z",
    "rod_pin_along",
    "rod_pin_across",
    "v_dead1",
    "v_dead2",
    "c_ic",
    "beta_e",
    "k_valve",
    "dead_band",
    "margin",
];

/// The ARC's nominal model parameters (the same names, in a different order).
const BOOM003_ARC: &[&str] = &[
    "margin",
    "dead_band",
    "k_valve",
    "c_ic",
    "v_dead2",
    "v_dead1",
    "rod_pin_across",
    "rod_pin_along",
    "base_pin_z",
    "base_pin_x",
    "retracted",
    "stroke",
    "a2",
    "a1",
    "q_bucket",
    "q_stick",
    "com_fraction",
    "i_bucket",
    "i_stick",
    "i_boom",
    "m_bucket",
    "m_stick",
    "m_boom",
    "l_bucket",
    "l_stick",
    "l_boom",
];

#[derive(Debug, Clone, Copy, PartialEq)]
enum Boom {
    Arc,
    ArcNoDbi,
    Pid,
}

/// 2 s of the boom003 scenario (payload 400 kg, the 20 s sine, h = 1 ms; controller, then
/// plant), digesting both models' variables at every step.
fn boom003_digest(which: Boom, perturbed: bool) -> u64 {
    let h = 1e-3;
    let reference = |t: f64| {
        let w = 2.0 * core::f64::consts::PI / 20.0;
        let (a, c0) = (40f64.to_radians(), -2f64.to_radians());
        let (s, c) = (w * t).sin_cos();
        [c0 - a * c, a * w * s, a * w * w * c]
    };
    let mut events = Vec::new();
    let mut ctx = Ctx::new(None, 0.0, &mut events);
    let mut pv = Values::<BP>::start();
    pv.set_real(BP::m_payload, 400.0);
    pv.set_real(BP::theta_start, reference(0.0)[0]);
    let mut av = Values::<boom003_arc::V>::start();
    av.set_boolean(boom003_arc::V::dead_band_inverse, which != Boom::ArcNoDbi);
    if perturbed {
        perturb(&mut pv, BOOM003_PLANT);
        perturb(&mut av, BOOM003_ARC);
    }
    let mut cv = Values::<boom003_pid::V>::start();
    let mut plant = Boom003::instantiate(&pv, &mut ctx).unwrap();
    plant.initialize(&mut pv, &mut ctx).unwrap();
    let mut arc = Boom003Arc::instantiate(&av, &mut ctx).unwrap();
    let mut pid = Boom003Pid::instantiate(&cv, &mut ctx).unwrap();
    let mut d = Digest::new();
    for k in 0..2000 {
        let t = k as f64 * h;
        let r = reference(t);
        let meas = [
            pv.real(BP::theta),
            pv.real(BP::theta_dot),
            pv.real(BP::p1),
            pv.real(BP::p2),
        ];
        let u = if which == Boom::Pid {
            use boom003_pid::V as C;
            let inputs = [C::theta_d, C::theta_d_dot, C::theta_d_ddot];
            for (var, x) in inputs.into_iter().zip(r) {
                cv.set_real(var, x);
            }
            for (var, x) in [C::theta, C::theta_dot, C::p1, C::p2].into_iter().zip(meas) {
                cv.set_real(var, x);
            }
            if k == 0 {
                pid.initialize(&mut cv, &mut ctx).unwrap();
            }
            pid.step(&mut cv, t, h, &mut ctx).unwrap();
            d.values(&cv);
            cv.real(C::u)
        } else {
            use boom003_arc::V as C;
            let inputs = [C::theta_d, C::theta_d_dot, C::theta_d_ddot];
            for (var, x) in inputs.into_iter().zip(r) {
                av.set_real(var, x);
            }
            for (var, x) in [C::theta, C::theta_dot, C::p1, C::p2].into_iter().zip(meas) {
                av.set_real(var, x);
            }
            if k == 0 {
                arc.initialize(&mut av, &mut ctx).unwrap();
            }
            arc.step(&mut av, t, h, &mut ctx).unwrap();
            d.values(&av);
            av.real(C::u)
        };
        pv.set_real(BP::u, u);
        plant.step(&mut pv, t, h, &mut ctx).unwrap();
        d.values(&pv);
    }
    d.0
}

/// The manip001 plant's link, cylinder and valve parameters (not the payload).
const MANIP001_PLANT: &[&str] = &[
    "l1",
    "l2",
    "l3",
    "m1",
    "m2",
    "m3",
    "i1",
    "i2",
    "i3",
    "com_fraction",
    "q_bucket",
    "b1",
    "b2",
    "a11",
    "a12",
    "a21",
    "a22",
    "retracted1",
    "stroke1",
    "retracted2",
    "stroke2",
    "pin1_base_x",
    "pin1_base_z",
    "pin1_rod_x",
    "pin1_rod_z",
    "pin2_base_x",
    "pin2_base_z",
    "pin2_rod_x",
    "pin2_rod_z",
    "v_dead",
    "beta_e",
    "kv1",
    "kv2",
    "p_supply",
    "dp_reg",
];

/// A manip001 controller in the loop, digesting its variables and the measurements at every
/// step.
struct Digested<L> {
    inner: L,
    digest: Digest,
    values: fn(&L, &mut Digest),
}

impl<L: Loop> Loop for Digested<L> {
    fn control(&mut self, t: f64, r: [[f64; 3]; 2], meas: [f64; 8], first: bool) -> [f64; 2] {
        let u = self.inner.control(t, r, meas, first);
        meas.iter().for_each(|x| self.digest.real(*x));
        (self.values)(&self.inner, &mut self.digest);
        u
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Manip {
    Pi,
    Ppc,
    Ac,
}

/// 2 s of the manip001 scenario (the Sec. 5 sine, 20 kg payload, h = 10 ms).
fn manip001_digest(which: Manip, perturbed: bool) -> u64 {
    let set_plant = |v: &mut Values<MP>| {
        if perturbed {
            perturb(v, MANIP001_PLANT);
        }
    };
    let stop = 2.0;
    match which {
        Manip::Pi => {
            let mut c = Digested {
                inner: m::Pi::new(),
                digest: Digest::new(),
                values: |c, d| d.values(&c.v),
            };
            m::run(&mut c, stop, set_plant);
            c.digest.0
        }
        Manip::Ppc => {
            let mut c = Digested {
                inner: m::Ppc::new(|v| {
                    use crate::manip001_ppc::V as C;
                    if perturbed {
                        v.set_real(C::m_payload_nominal, 5.0);
                        perturb(v, &["p_supply", "beta_e", "kv", "b1", "b2"]);
                    }
                }),
                digest: Digest::new(),
                values: |c, d| d.values(&c.v),
            };
            m::run(&mut c, stop, set_plant);
            c.digest.0
        }
        Manip::Ac => {
            let mut c = Digested {
                inner: m::Ac::new(|v| {
                    use crate::manip001_ac::V as C;
                    if perturbed {
                        v.set_real(C::m_payload_nominal, 5.0);
                        perturb(v, &["b2", "b1", "kv", "beta_e", "p_supply"]);
                    }
                }),
                digest: Digest::new(),
                values: |c, d| d.values(&c.v),
            };
            m::run(&mut c, stop, set_plant);
            c.digest.0
        }
    }
}

/// The digests recorded at 4626f56, before the refactor (`cargo test --release -p
/// fmu-controller nominal_test -- --nocapture` prints them).
const RECORDED: &[(&str, u64)] = &[
    ("boom003_arc defaults", 0xedae3d91fe87728a),
    ("boom003_arc_nodbi defaults", 0xf866a5308915e527),
    ("boom003_pid defaults", 0xc696f893c52e1311),
    ("manip001_pi defaults", 0xeb8870e0f598fcec),
    ("manip001_ppc defaults", 0xcb801a0b2070976c),
    ("manip001_ac defaults", 0x6c7af798dd3f966c),
    ("boom003_arc perturbed", 0x3e261760b6b95f9e),
    ("boom003_arc_nodbi perturbed", 0x142298b7452cbd9e),
    ("boom003_pid perturbed", 0xb0c6d5b02e89b39b),
    ("manip001_pi perturbed", 0xef33ced66a96fcaf),
    ("manip001_ppc perturbed", 0xbdcad77148d3dad3),
    ("manip001_ac perturbed", 0xd92a1981be5e58e4),
];

#[test]
fn closed_loops_are_bit_identical_to_the_recorded_ones() {
    let mut got = Vec::new();
    for perturbed in [false, true] {
        let tag = if perturbed { "perturbed" } else { "defaults" };
        for (name, which) in [
            ("boom003_arc", Boom::Arc),
            ("boom003_arc_nodbi", Boom::ArcNoDbi),
            ("boom003_pid", Boom::Pid),
        ] {
            got.push((format!("{name} {tag}"), boom003_digest(which, perturbed)));
        }
        for (name, which) in [
            ("manip001_pi", Manip::Pi),
            ("manip001_ppc", Manip::Ppc),
            ("manip001_ac", Manip::Ac),
        ] {
            got.push((format!("{name} {tag}"), manip001_digest(which, perturbed)));
        }
    }
    for (name, d) in &got {
        println!("    (\"{name}\", {d:#018x}),");
    }
    let got: Vec<(&str, u64)> = got.iter().map(|(n, d)| (n.as_str(), *d)).collect();
    assert_eq!(got, RECORDED);
}
