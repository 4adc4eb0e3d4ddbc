//! Seed-001 scenarios: the two-joint manipulator `manip001` under C1 (PI, `manip001_pi`), C2
//! (prescribed performance + RBF, `manip001_ppc`) and C3 (C2 + actor-critic compensator,
//! `manip001_ac`, online and frozen) on the sinusoidal references of Sec. 5 with the 20 kg
//! sandbag at the bucket teeth.
//!
//! Ids: `manip001_sine_pi`, `manip001_sine_ppc`, `manip001_sine_ac` (C3, online adaptation)
//! and `manip001_sine_ac_frozen` (C3 with `adapt_online` = false: the ablation), noise-free;
//! the same four as `manip001_rig_*` with the rig's sensor noise.
//!
//! - Reference (Sec. 5, as the text copy reads): `q_d = [10 sin(0.2 t + 8) + 25,
//!   25 sin(0.2 t + 10.5) − 59.8]` deg. With these signs the boom swings over 15..35 deg and
//!   the arm over −84.8..−34.8 deg (relative to the boom), inside both cylinders' strokes with
//!   the notes' hinges; a lost minus sign on a 25 or 59.8 would put the arm above the boom or
//!   beyond its stroke, so the printed signs are kept. Two instances of the project's reference
//!   generator in its sine mode (`offset + a sin(ω t + φ)`), amplitudes and offsets in rad
//!   (the generator declares m; the controllers' reference inputs are unit-less, rad).
//! - Length: [`STOP`] = 62.8 s, two periods of the 0.2 rad/s sine (the paper's run length is
//!   not stated). The plant starts at rest on the reference's t = 0 pose, held.
//! - Step: 10 ms, the controllers' sample time (Sec. 5); the plant integrates inside the step.
//! - Payload: the plant's default 20 kg at the teeth; the controllers' models carry none.
//! - Sensor noise: off in `manip001_sine_*` (the plant's default); on in `manip001_rig_*`,
//!   the rig's ±0.5 mm on the cylinder displacements and ±0.07 MPa on the pressures (Sec. 5),
//!   seed 1. The errors are the controller's, from the measured angles, as on the rig: they
//!   carry the sensor noise.
//!
//! Bands: Table 2 of the paper (Me, μ, σ of |e| in deg) as upper limits per controller, stated
//! before tuning, and for C2 and C3 no sample outside the prescribed band `q_d ± k_a1(t)`. The
//! ratios C2/C1, C3/C1 and C3/C2 are the families `manip001_sine` and `manip001_rig`
//! (families.rs).

use crate::scenario::{boolean, integer, real, Bound, Limit, Metric, Scenario};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
/// Length of the runs (s): two periods of the reference.
pub const STOP: f64 = 62.8;
/// Communication step (s): the controllers' 10 ms sample.
pub const STEP: f64 = 0.01;
/// Reference angular frequency (rad/s).
pub const OMEGA: f64 = 0.2;
/// `(offset, amplitude (deg), phase (rad))` of the boom and arm references.
pub const REFERENCE: [(f64, f64, f64); 2] = [(25.0, 10.0, 8.0), (-59.8, 25.0, 10.5)];
/// Table 2 of seed 001: `(Me, μ, σ)` in deg, rows C1, C2, C3, columns boom, arm.
pub const TABLE2: [[[f64; 3]; 2]; 3] = [
    [[1.6104, 0.6107, 0.5701], [1.6073, 0.6046, 0.5658]],
    [[0.7913, 0.2364, 0.2296], [0.7924, 0.2309, 0.2217]],
    [[0.7026, 0.2136, 0.2108], [0.7043, 0.2136, 0.2102]],
];
/// The joints' axis names.
pub const JOINTS: [&str; 2] = ["q1", "q2"];

/// Every seed-001 scenario: noise-free and with the rig's sensor noise.
pub fn all() -> Vec<Scenario> {
    [false, true]
        .into_iter()
        .flat_map(|noise| {
            [
                scenario("pi", "manip001_pi", 0, true, noise),
                scenario("ppc", "manip001_ppc", 1, true, noise),
                scenario("ac", "manip001_ac", 2, true, noise),
                scenario("ac_frozen", "manip001_ac", 2, false, noise),
            ]
        })
        .collect()
}

/// The scenario id of controller `suffix` ("pi", "ppc", "ac", "ac_frozen"), noise-free
/// (`manip001_sine_*`) or with the rig's sensor noise (`manip001_rig_*`).
pub fn scenario_id(suffix: &str, noise: bool) -> String {
    format!("manip001_{}_{suffix}", if noise { "rig" } else { "sine" })
}

/// `adapt`: C3's `adapt_online` (the ablation runs it off: the offline weights frozen);
/// `noise`: the plant's sensor noise on.
fn scenario(suffix: &str, model: &str, row: usize, adapt: bool, noise: bool) -> Scenario {
    let id = scenario_id(suffix, noise);
    let label = [
        "C1 (PI)",
        "C2 (prescribed performance + RBF)",
        if adapt {
            "C3 (C2 + actor-critic compensator, online adaptation)"
        } else {
            "C3 (C2 + actor-critic compensator, frozen at the offline weights)"
        },
    ][row];
    let mut s = Scenario::new(&id, "001");
    for (j, (offset, amplitude, phase)) in REFERENCE.iter().enumerate() {
        s = s.component(
            &format!("reference{}", j + 1),
            "reference",
            [
                ("mode", integer(0)),
                ("offset", real(offset * DEG)),
                ("amplitude1", real(amplitude * DEG)),
                ("omega1", real(OMEGA)),
                ("phase1", real(*phase)),
            ],
        );
    }
    let q_start = |j: usize| {
        let (o, a, p) = REFERENCE[j];
        (o + a * p.sin()) * DEG
    };
    s = s
        .component(
            "controller",
            model,
            if row == 2 {
                vec![("adapt_online", boolean(adapt))]
            } else {
                vec![]
            },
        )
        .component(
            "plant",
            "manip001",
            [
                ("q1_start", real(q_start(0))),
                ("q2_start", real(q_start(1))),
                ("noise_on", boolean(noise)),
            ],
        )
        .plant("plant")
        .controller("controller");
    for j in 1..=2 {
        s = s
            .connect(&format!("reference{j}.r"), &format!("controller.q{j}_d"))
            .connect(
                &format!("reference{j}.r_dot"),
                &format!("controller.q{j}_d_dot"),
            )
            .connect(
                &format!("reference{j}.r_ddot"),
                &format!("controller.q{j}_d_ddot"),
            )
            .connect(&format!("plant.q{j}"), &format!("controller.q{j}"))
            .connect(&format!("plant.q{j}_dot"), &format!("controller.q{j}_dot"))
            .connect(&format!("controller.u{j}"), &format!("plant.u{j}"));
    }
    for p in ["p11", "p12", "p21", "p22"] {
        s = s.connect(&format!("plant.{p}"), &format!("controller.{p}"));
    }
    s = s.time(0.0, STOP, STEP).coupling_order(&[
        "controller",
        "plant",
        "reference1",
        "reference2",
    ]);
    for (j, axis) in JOINTS.iter().enumerate() {
        s = s.axis(
            axis,
            &format!("controller.{axis}_ref"),
            &format!("controller.{axis}_meas"),
            "rad",
        );
        if row >= 1 {
            s = s.barriers(
                Some(Bound::Signal(format!("controller.{axis}_lower"))),
                Some(Bound::Signal(format!("controller.{axis}_upper"))),
            );
        }
        // Beside the tracking (Figs. 9, 10): the valve command, C3's compensation F_D (Fig. 11)
        // and C2's network estimate of the unmodelled error (Fig. 12).
        let k = j + 1;
        s = s.plot(&format!("controller.u{k}"));
        if row == 2 {
            s = s.plot(&format!("controller.fd{k}"));
        }
        if row >= 1 {
            s = s.plot(&format!("controller.f1_hat_{k}"));
        }
        let joint = ["boom", "arm"][j];
        let [me, mu, sigma] = TABLE2[row][j];
        for (metric, value, name) in [
            (Metric::MaxAbsError, me, "Me"),
            (Metric::MeanAbsError, mu, "mu"),
            (Metric::StdAbsError, sigma, "sigma"),
        ] {
            s = s.paper_band(
                metric,
                axis,
                value * DEG,
                &format!(
                    "seed 001, Table 2, {} {joint}: {name} = {value} deg",
                    ["C1", "C2", "C3"][row]
                ),
            );
        }
        if row >= 1 {
            s = s.band(
                Metric::BarrierViolations,
                axis,
                Limit::Max(0.0),
                "seed 001, eq. (10)-(11): the error stays inside k_a1(t) at every sample",
            );
        }
    }
    s.notes(&format!(
        "Seed 001, {label} ({model}) on the manip001 boom and arm with the 20 kg sandbag at \
         the teeth (unknown to the controller). Reference q_d = [10 sin(0.2 t + 8) + 25, \
         25 sin(0.2 t + 10.5) - 59.8] deg as printed (Sec. 5), two periods (62.8 s), the arm \
         at rest on the reference at t = 0; h = 10 ms = the controllers' sample time. {} \
         Two reference generators in sine mode carry rad (declared m) into the \
         controller's unit-less reference inputs; the axes are the controller's sampled \
         reference and measurement (rad). Bands: Table 2 (Me, mu, sigma in deg) as upper \
         limits{}; the ratios between the controllers are the family manip001_{}.{}",
        if noise {
            "Sensor noise on (Sec. 5: +/-0.5 mm on the cylinder displacements, +/-0.07 MPa on \
             the pressures, seed 1); the errors are from the measured angles, as on the rig."
        } else {
            "Sensor noise off."
        },
        if row >= 1 {
            ", and no sample outside q_d +/- k_a1(t)"
        } else {
            ""
        },
        if noise { "rig" } else { "sine" },
        if row == 2 {
            format!(
                " C3's offline weights: resources/manip001_ac/weights.json (scripts/train-001); \
                 adapt_online = {adapt}."
            )
        } else {
            String::new()
        }
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry;

    #[test]
    fn every_seed_001_scenario_validates() {
        let models = registry::models();
        let s = all();
        assert_eq!(s.len(), 8);
        for sc in &s {
            sc.validate(&models).unwrap();
        }
        // The rig's runs differ from the noise-free ones only in the plant's noise switch.
        for (clean, rig) in s[..4].iter().zip(&s[4..]) {
            assert_eq!(rig.id, clean.id.replace("_sine_", "_rig_"));
            let noise = |sc: &Scenario| {
                sc.find_component("plant")
                    .and_then(|c| c.parameters.iter().find(|(n, _)| n == "noise_on"))
                    .map(|(_, v)| v.clone())
            };
            assert_eq!(noise(clean), Some(boolean(false)));
            assert_eq!(noise(rig), Some(boolean(true)));
            assert_eq!(rig.bands, clean.bands);
        }
        // The bands are Table 2's printed decimals.
        assert_eq!(s[0].bands[0].limit, Limit::Max(1.6104 * DEG));
        assert_eq!(s[1].bands[2].limit, Limit::Max(0.2296 * DEG));
        assert_eq!(s[1].bands[3].metric, Metric::BarrierViolations);
    }

    /// The reference's t = 0 pose is the plant's start (34.894, -81.793 deg).
    #[test]
    fn the_plant_starts_on_the_reference() {
        let (o, a, p) = REFERENCE[1];
        assert!(((o + a * p.sin()) - -81.793).abs() < 1e-3);
        let (o, a, p) = REFERENCE[0];
        assert!(((o + a * p.sin()) - 34.894).abs() < 1e-3);
    }
}
