//! Bit-for-bit pins of the seed-001 and seed-003 closed loops, run from their scenario files
//! in the in-process master (2 s): a digest of every Real and Integer variable of plant and
//! controller at every communication point. A change of any bit of either model's behaviour
//! changes the digest. Each loop runs once as its scenario declares it and once with the
//! geometry parameters of plant and controller perturbed (the k-th by 1 + 1e-3 (k + 1)), so
//! that a parameter read into the wrong field shows too.
//!
//! The digests were recorded at bd3bcc0, after the nominal models moved into `hydraulics`
//! (issue 18, item 8); that move itself was pinned bit for bit by the model-level loop these
//! replace (fmu-controller's nominal_test, against digests recorded before it at 4626f56). A
//! model change that is meant to change behaviour re-records them (the test prints them).
//! The seed-001 digests were re-recorded when manip001 gained its rig parameters (seal
//! friction, spool lag; issue 19): the digest over the variables it had before was first
//! checked to be the one recorded at bd3bcc0, so with those effects off the loops are
//! unchanged bit for bit; the new digests only add the new parameters' values. They were
//! re-recorded once more when the plants gained their numerics parameters `adaptive` and
//! `rel_tol` (issue 25): the digest without `rel_tol` was first checked to be the one recorded
//! before, so the fixed-mode loops are unchanged bit for bit. And again when the plant gained
//! `dist_ramp` and C3 its retrained compensator (issue 21): with `dist_ramp` left out, the PI's
//! and C2's digests were first checked to be the ones recorded before (their loops are
//! unchanged bit for bit); C3's change, as its weights and inputs did.
//!
//! The digest is FNV-1a over the values' bits (it guards against accidents, not adversaries).

use fmu_core::{Kind, Value};
use fmu_pack::master::{self, Setup};
use fmu_pack::registry;
use fmu_pack::scenario::Param;

fn fnv1a(words: impl Iterator<Item = u64>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for w in words {
        for b in w.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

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
const MANIP001_CONTROLLER: &[&str] = &["p_supply", "beta_e", "kv", "b1", "b2"];

/// The overrides that multiply `names` of `component` (model `model`) from their start values.
fn perturbed(setup: Setup, component: &str, model: &str, names: &[&str]) -> Setup {
    let models = registry::models();
    let entry = registry::find(&models, model).unwrap();
    names.iter().enumerate().fold(setup, |s, (k, name)| {
        let d = entry
            .var(name)
            .unwrap_or_else(|| panic!("{model} has no {name}"));
        let Value::Real(x) = Value::initial(d) else {
            panic!("{model}.{name} is not real")
        };
        s.with(
            component,
            name,
            Param::Real(x * (1.0 + 1e-3 * (k + 1) as f64)),
        )
    })
}

/// The digest of scenario `id` run to 2 s as `setup` says.
fn digest(id: &str, setup: Setup) -> u64 {
    let models = registry::models();
    let sc = fmu_pack::scenarios::load(&models)
        .unwrap()
        .into_iter()
        .find(|s| s.id == id)
        .unwrap();
    let mut names = Vec::new();
    for comp in ["plant", "controller"] {
        let model = &sc.components.iter().find(|c| c.name == comp).unwrap().model;
        let entry = registry::find(&models, model).unwrap();
        names.extend(
            entry
                .decls
                .iter()
                .filter(|d| matches!(d.kind, Kind::Real | Kind::Integer))
                .map(|d| format!("{comp}.{}", d.name)),
        );
    }
    let setup = Setup {
        extra: names.clone(),
        ..setup.until(2.0)
    };
    let run = master::run_with(&sc, &models, &fmu_pack::default_root(), &setup).unwrap();
    let steps = run.time.len();
    fnv1a(
        (0..steps)
            .flat_map(|k| names.iter().map(move |n| (n, k)))
            .map(|(n, k)| run.signal(n)[k].to_bits()),
    )
}

const RECORDED: &[(&str, u64)] = &[
    ("boom003_sine_arc as declared", 0x42acfb63377f463e),
    ("boom003_sine_arc_nodbi as declared", 0xfeb1d29f71ec80ab),
    ("boom003_sine_pid as declared", 0x8da3ccca189ae0d2),
    ("manip001_sine_pi as declared", 0x531568fc81d5b800),
    ("manip001_sine_ppc as declared", 0x871389f0834db89e),
    ("manip001_sine_ac as declared", 0xe9cbf32b59ba78fe),
    ("boom003_sine_arc perturbed", 0x707e8ae58b0ae6dd),
    ("boom003_sine_arc_nodbi perturbed", 0x514cea2b0a73c5a7),
    ("boom003_sine_pid perturbed", 0x217d310d86fc23ae),
    ("manip001_sine_pi perturbed", 0x7f8e9dfb2769cc17),
    ("manip001_sine_ppc perturbed", 0x7709cffdb5cf00db),
    ("manip001_sine_ac perturbed", 0xad9b5b4cd0e38b3f),
];

#[test]
fn closed_loops_are_bit_identical_to_the_recorded_ones() {
    let mut got = Vec::new();
    for perturb in [false, true] {
        let tag = if perturb { "perturbed" } else { "as declared" };
        for (id, controller, names) in [
            ("boom003_sine_arc", "boom003_arc", BOOM003_ARC),
            ("boom003_sine_arc_nodbi", "boom003_arc", BOOM003_ARC),
            ("boom003_sine_pid", "boom003_pid", &[][..]),
        ] {
            let mut s = Setup::default();
            if perturb {
                s = perturbed(s, "plant", "boom003", BOOM003_PLANT);
                s = perturbed(s, "controller", controller, names);
            }
            got.push((format!("{id} {tag}"), digest(id, s)));
        }
        for (id, controller) in [
            ("manip001_sine_pi", None),
            ("manip001_sine_ppc", Some("manip001_ppc")),
            ("manip001_sine_ac", Some("manip001_ac")),
        ] {
            let mut s = Setup::default();
            if perturb {
                s = perturbed(s, "plant", "manip001", MANIP001_PLANT);
                if let Some(c) = controller {
                    s = perturbed(s, "controller", c, MANIP001_CONTROLLER).with(
                        "controller",
                        "m_payload_nominal",
                        Param::Real(5.0),
                    );
                }
            }
            got.push((format!("{id} {tag}"), digest(id, s)));
        }
    }
    for (name, d) in &got {
        println!("    (\"{name}\", {d:#018x}),");
    }
    let got: Vec<(&str, u64)> = got.iter().map(|(n, d)| (n.as_str(), *d)).collect();
    assert_eq!(got, RECORDED);
}
