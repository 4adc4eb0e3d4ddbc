//! The scenarios, one function per scenario family; [`all`] lists every scenario.
//!
//! Each is checked against the model declarations by [`Scenario::validate`] before anything is
//! written (and by this module's test), so a renamed variable fails the build.
//!
//! Conventions: component `reference` produces the reference signal and its derivatives,
//! `controller` the command, `plant` the measurements. The coupling order is the one the papers'
//! sampled loops imply: at `t_k` the controller samples `r(t_k)` and `y(t_k)` and holds `u_k`;
//! the plant then integrates `[t_k, t_k + h]` with `u_k`; the reference then advances.

use crate::scenario::{integer, real, Bound, Limit, Metric, Param, Scenario};
use std::f64::consts::PI;

/// Every scenario: the files under `scenarios/`, read and checked against the registry.
pub fn load(models: &[crate::registry::Entry]) -> crate::Result<Vec<Scenario>> {
    crate::scenario_file::load_dir(&crate::scenario_file::default_dir(), models)
}

/// Every scenario (tests: the files must load).
#[cfg(test)]
pub fn all() -> Vec<Scenario> {
    load(&crate::registry::models()).unwrap_or_else(|e| panic!("{e}"))
}

/// Every scenario as the Rust builders make it (what the files were exported from).
pub fn built() -> Vec<Scenario> {
    let mut v = Vec::new();
    v.extend(servo_sine());
    v.extend(servo_multisine());
    v.extend(crate::scenarios000::all());
    v.extend(crate::scenarios001::all());
    v.extend(crate::scenarios003::all());
    v.extend(crate::scenarios004::all());
    v.extend(crate::scenarios_swap::all());
    // The bands known to miss, with their recorded side, figure and reason.
    crate::known::apply_to_scenarios(v, crate::known::BANDS)
}

/// Amplitude of the seed-002 sine reference `x_d = 60 sin(5 pi t) mm`, in metres (the plant
/// works in SI units, unscaled).
pub const SERVO002_AMPLITUDE: f64 = 0.06;
/// Angular frequency of the seed-002 sine reference, rad/s.
pub const SERVO002_OMEGA: f64 = 5.0 * PI;

/// Initial velocity of the plant on the 002 sine: `x_d_dot(0) = 60 mm * 5 pi /s = 0.9425 m/s`.
pub const SERVO002_V0: f64 = SERVO002_AMPLITUDE * SERVO002_OMEGA;
/// Initial load pressure that carries the viscous force at that velocity with zero
/// acceleration (`x_d_ddot(0) = 0`): `P_L = B v0 / A = 1000 * 0.9425 / 3.12e-4 = 3.02 MPa`
/// with the plant's default B and A.
pub const SERVO002_P0: f64 = 1000.0 * SERVO002_V0 / 3.12e-4;

/// Seed 002: the electro-hydraulic servo tracking `x_d = 60 sin(5 pi t) mm` over 2 s.
///
/// Initial state (the paper gives none): the plant starts ON the reference, moving at
/// `x_d_dot(0)` with the pressure that carries its friction. From rest, no controller limited to
/// the valve's ±10 V can follow: a constant +10 V from t = 0 lags the sine by 14.9 mm at its
/// worst (the ram's force A*P_s accelerates the 200 kg load at 33 m/s2 at most), so a
/// standing start would measure the plant's authority, not the controller; Table 2's PID
/// error (Me = 5.95 mm) is below that bound, so the paper's run cannot have started at rest on
/// a plant that can follow the sine at all.
pub fn servo_sine() -> Vec<Scenario> {
    let sine = [(SERVO002_AMPLITUDE, SERVO002_OMEGA)];
    // Table 2 of seed 002 (sine). The paper's sigma is the spread of |e| (see
    // tests/harness/metrics.py), hence std_abs_error. The plant here is not the paper's (Table 1
    // cannot follow its own sine; see fmu-plant/src/servo002.rs), so the table's figures are
    // upper bounds: each controller on this plant must do at least as well as the paper reports.
    let row = |s: Scenario, i: usize| servo002_paper_bands(s, 2, SERVO002_TABLE2[i], 0);
    vec![
        row(
            servo002_loop("servo_sine_pid", "servo002_pid", vec![], &sine),
            0,
        )
        .notes(
            "Seed 002, PID (kp 2 V/mm, ki 3 V/(mm s), kd 0.021 V s/mm, ts 1 ms): sine \
             reference x_d = 60 sin(5 pi t) mm, 2 s, h = 1 ms; the plant starts on the \
             reference (y_dot_start = 0.9425 m/s, p_load_start = 3.02 MPa). Bands: the PID row \
             of Table 2 as upper bounds.",
        ),
        row(
            jacobi_delay(servo002_loop("servo_sine_ac", "servo002_ac", vec![], &sine)),
            1,
        )
        .notes(
            "Seed 002, AC (k01 2, k02 3, k03 3 1/s: the paper's, unchanged; Gamma diag(3, 2, 1) \
             and the projection are not in the paper), ts 1 ms with the model-based \
             discretisation of fmu-controller/src/servo002_backstep.rs: the loop of \
             servo_sine_pid with this controller. Bands: the AC row of Table 2 as upper \
             bounds; with the paper's gains the AC does not hold them on this plant (see \
             fmu-controller/src/servo002_ac.rs).",
        ),
        row(
            jacobi_delay(servo002_loop(
                "servo_sine_blbac",
                "servo002_blbac",
                vec![],
                &sine,
            ))
            .barriers(
                Some(Bound::Signal("controller.kcl".into())),
                Some(Bound::Signal("controller.kcu".into())),
            ),
            2,
        )
        .band(
            Metric::BarrierViolations,
            "y",
            Limit::Max(0.0),
            "seed 002, Sec. 4 and Fig. 2: the state constraint k_c^l(t) < y < k_c^u(t) is \
             never violated",
        )
        .notes(
            "Seed 002, BLBAC (k1 2, k2 3 1/s, beta1 5, beta2 7 1/s2, p 2, Gamma diag(3, 2): \
             the paper's, unchanged, none rescaled for SI (in the normalised design every gain \
             is free of length and pressure units); not in the paper: k3 3, beta3 7, z2_max \
             1 m/s, z3_max 21 MPa, the projection), ts 1 ms with the model-based \
             discretisation of fmu-controller/src/servo002_backstep.rs; position constraint of \
             Fig. 2, k_c^l = -60 + 40 sin(5 pi t) mm, k_c^u = 80 + 40 sin(5 pi t) mm (the \
             controller's defaults, output as controller.kcl/kcu). The loop of servo_sine_pid \
             with this controller. Bands: the BLBAC row of Table 2 as upper bounds, and no \
             sample of y outside the constraint.",
        ),
    ]
}

/// Seed 002's Tables 2 (sine) and 3 (multi-sine): the controller and its M_e, mu, sigma of
/// |e| in units of 0.1 um, i.e. the printed mm with their four decimals (integers, so that a
/// limit in metres is the decimal number exactly: one correctly rounded division).
pub const SERVO002_TABLE2: [(&str, [u32; 3]); 3] = [
    ("PID", [59463, 31881, 15330]),
    ("AC", [46490, 23758, 11622]),
    ("BLBAC", [36420, 12018, 6657]),
];
/// See [`SERVO002_TABLE2`].
pub const SERVO002_TABLE3: [(&str, [u32; 3]); 3] = [
    ("PID", [164590, 55832, 53801]),
    ("AC", [103410, 21917, 26114]),
    ("BLBAC", [74530, 15223, 16674]),
];

/// The M_e, mu and sigma bands of one table row, as upper bounds, for a reference scaled by
/// 10^-`scale_exp` (the errors' bounds scale with it).
fn servo002_paper_bands(
    s: Scenario,
    table: u8,
    (controller, values): (&str, [u32; 3]),
    scale_exp: i32,
) -> Scenario {
    let metrics = [
        (Metric::MaxAbsError, "Me", ""),
        (Metric::MeanAbsError, "mu", ""),
        (Metric::StdAbsError, "sigma", " (spread of |e|)"),
    ];
    metrics
        .into_iter()
        .zip(values)
        .fold(s, |s, ((metric, name, what), v)| {
            let mm = f64::from(v) / 1e4;
            let limit = f64::from(v) / 10f64.powi(7 + scale_exp);
            let scaled = match scale_exp {
                0 => String::new(),
                k => format!(
                    ", x 1e-{k} with the reference: {:.prec$} mm",
                    limit * 1e3,
                    prec = 4 + k as usize
                ),
            };
            s.paper_band(
                metric,
                "y",
                limit,
                &format!(
                    "seed 002, Table {table}, {controller}: {name} = {mm:.4} mm{scaled}{what}"
                ),
            )
        })
}

/// The names of the reference generator's sine channels.
const SINE_CHANNELS: [(&str, &str); 4] = [
    ("amplitude1", "omega1"),
    ("amplitude2", "omega2"),
    ("amplitude3", "omega3"),
    ("amplitude4", "omega4"),
];

/// The seed-002 loop: the reference generator (a sum of `sines`, amplitude in m and angular
/// frequency in rad/s), the controller with its parameters, and the plant starting on the
/// reference, moving at `x_d_dot(0)` with the pressure `B x_d_dot(0) / A` that carries its
/// friction (`x_d(0) = x_d_ddot(0) = 0` for sines); 2 s, h = 1 ms.
fn servo002_loop(
    id: &str,
    controller: &str,
    controller_parameters: Vec<(&str, Param)>,
    sines: &[(f64, f64)],
) -> Scenario {
    let mut reference = vec![("mode", integer(0))];
    for ((amplitude, omega), (a, w)) in SINE_CHANNELS.iter().zip(sines) {
        reference.push((amplitude, real(*a)));
        reference.push((omega, real(*w)));
    }
    let v0 = sines.iter().fold(0.0, |v, (a, w)| v + a * w);
    Scenario::new(id, "002")
        .component("reference", "reference", reference)
        .component("controller", controller, controller_parameters)
        .component(
            "plant",
            "servo002",
            [
                ("y_dot_start", real(v0)),
                ("p_load_start", real(1000.0 * v0 / 3.12e-4)),
            ],
        )
        .plant("plant")
        .controller("controller")
        .connect("reference.r", "controller.x_d")
        .connect("reference.r_dot", "controller.x_d_dot")
        .connect("reference.r_ddot", "controller.x_d_ddot")
        .connect("reference.r_dddot", "controller.x_d_dddot")
        .connect("plant.y", "controller.y")
        .connect("plant.y_dot", "controller.y_dot")
        .connect("plant.p_load", "controller.p_load")
        .connect("controller.u", "plant.u")
        .time(0.0, 2.0, 1e-3)
        .coupling_order(&["controller", "plant", "reference"])
        .axis("y", "reference.r", "plant.y", "m")
}

/// A model-based servo controller (AC, BLBAC) under a Jacobi master: libcosim passes `u` to the
/// plant one communication step after the controller computed it, so the command acts on a
/// state one step older than in the Gauss-Seidel order of the SSP; `t_delay = h` tells the
/// controller to predict over that step (fmu-controller/src/servo002_backstep.rs). The PID
/// has no model to predict with and runs unchanged.
fn jacobi_delay(s: Scenario) -> Scenario {
    let h = s.step;
    s.jacobi_parameter("controller", "t_delay", real(h))
}

/// The seed-002 multi-sine `x_d = 50 sin(5 pi t) + 40 sin(10 pi t) + 20 sin(25 pi t)` mm,
/// scaled by 0.1: amplitudes (m) and angular frequencies (rad/s).
///
/// Scaling rule (for every seed-002 reference): the largest power of ten for which the peak
/// force the reference needs, `max_t (m |x_d''| + B |x_d'|)`, stays within 2/3 of what the ram
/// can give, `A P_s = 6.55 kN` (the rest is the valve's pressure drop at speed and the
/// controller's authority). The sine needs 3.11 kN (47 %): x 1. The multi-sine as printed
/// needs 31.9 kN (487 %, about 100 MPa of load pressure against P_s = 21 MPa), x 0.1 needs
/// 3.19 kN (49 %): x 0.1 (MODELING-NOTES, seed 002, "multi-sine scaled x 0.1").
pub const SERVO002_MULTISINE: [(f64, f64); 3] =
    [(0.005, 5.0 * PI), (0.004, 10.0 * PI), (0.002, 25.0 * PI)];

/// Seed 002: the multi-sine of Table 3 and Figs. 7-9, scaled by 0.1 ([`SERVO002_MULTISINE`]),
/// 2 s, with the three controllers. As for the sine, the plant starts on the reference
/// (`y_dot_start = x_d_dot(0) = 0.3613 m/s`, `p_load_start = 1.158 MPa`). Bands: Table 3's row
/// of each controller scaled by 0.1 with the reference, as upper bounds; for the BLBAC also no
/// sample of y outside its constraint.
///
/// The BLBAC's constraint: the paper gives none for the multi-sine (Fig. 7 shows none), so it is
/// chosen: constant, asymmetric as the sine's, -12.5 mm < y < 15 mm. The reference peaks at
/// +/-7.59 mm, which leaves 4.9 mm below and 7.4 mm above it, about 2/3 and 1 times the peak, as
/// the sine's constraint leaves 40 and 60 mm at its 60 mm peaks.
pub fn servo_multisine() -> Vec<Scenario> {
    let sines = SERVO002_MULTISINE;
    let v0 = sines.iter().fold(0.0, |v, (a, w)| v + a * w);
    let p0 = 1000.0 * v0 / 3.12e-4;
    let notes = |row: &str, controller: &str| {
        format!(
            "Seed 002, multi-sine x_d = 50 sin(5 pi t) + 40 sin(10 pi t) + 20 sin(25 pi t) mm \
             scaled x 0.1 (5, 4, 2 mm: unscaled it needs 31.9 kN against A P_s = 6.55 kN; see \
             servo_multisine), 2 s, h = 1 ms; the plant starts on the reference (y_dot_start \
             = {v0:.4} m/s, p_load_start = {:.3} MPa). Controller: {controller} Bands: Table \
             3's {row} row x 0.1 (the reference is scaled, so are the bounds of its errors) as \
             upper bounds.",
            p0 * 1e-6
        )
    };
    let row = |s: Scenario, i: usize| servo002_paper_bands(s, 3, SERVO002_TABLE3[i], 1);
    let constraint = vec![
        ("kcl_a", real(-0.0125)),
        ("kcl_b", real(0.0)),
        ("kcu_a", real(0.015)),
        ("kcu_b", real(0.0)),
    ];
    vec![
        row(
            servo002_loop("servo_multisine_pid", "servo002_pid", vec![], &sines),
            0,
        )
        .notes(&notes(
            "PID",
            "the PID of servo_sine_pid (kp 2 V/mm, ki 3 V/(mm s), kd 0.021 V s/mm, ts 1 ms).",
        )),
        row(
            jacobi_delay(servo002_loop(
                "servo_multisine_ac",
                "servo002_ac",
                vec![],
                &sines,
            )),
            1,
        )
        .notes(&notes(
            "AC",
            "the AC of servo_sine_ac, the paper's gains (k01 2, k02 3, k03 3 1/s).",
        )),
        row(
            jacobi_delay(servo002_loop(
                "servo_multisine_blbac",
                "servo002_blbac",
                constraint,
                &sines,
            ))
            .barriers(
                Some(Bound::Signal("controller.kcl".into())),
                Some(Bound::Signal("controller.kcu".into())),
            ),
            2,
        )
        .band(
            Metric::BarrierViolations,
            "y",
            Limit::Max(0.0),
            "seed 002, Sec. 3: the state constraint is never violated (the multi-sine's \
             constraint is not in the paper: -12.5 mm < y < 15 mm, see servo_multisine)",
        )
        .notes(&notes(
            "BLBAC",
            "the BLBAC of servo_sine_blbac, the paper's gains, with the constant constraint \
             -12.5 mm < y < 15 mm (kcl_a, kcu_a; not in the paper, which gives none for the \
             multi-sine: 4.9 and 7.4 mm from the reference's +/-7.59 mm peaks, about 2/3 and \
             1 times the peak as the sine's constraint leaves 40 and 60 mm at its 60 mm).",
        )),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry;

    /// The scaling rule of servo_multisine: the largest power of ten keeping the peak force
    /// m |x_d''| + B |x_d'| within 2/3 of A P_s, with the plant's default m, B, A, P_s.
    #[test]
    fn servo002_references_follow_the_scaling_rule() {
        let peak = |sines: &[(f64, f64)]| {
            (0..=40_000)
                .map(|k| {
                    let t = k as f64 * 1e-5;
                    let (v, a) = sines.iter().fold((0.0, 0.0), |(v, a), (amp, w)| {
                        (v + amp * w * (w * t).cos(), a - amp * w * w * (w * t).sin())
                    });
                    200.0 * a.abs() + 1000.0 * v.abs()
                })
                .fold(0.0, f64::max)
        };
        let authority = 2.0 / 3.0 * 3.12e-4 * 21e6;
        let sine = peak(&[(SERVO002_AMPLITUDE, SERVO002_OMEGA)]);
        assert!(sine < authority && 10.0 * sine > authority, "{sine} N");
        let scaled = peak(&SERVO002_MULTISINE);
        let printed: Vec<_> = SERVO002_MULTISINE
            .iter()
            .map(|(a, w)| (a * 10.0, *w))
            .collect();
        assert!(
            scaled < authority && peak(&printed) > authority,
            "{scaled} N"
        );
        assert!((scaled - 3186.5).abs() < 1.0 && (sine - 3107.3).abs() < 1.0);
    }

    /// The table bands are the printed decimals, exactly; the scaled ones too.
    #[test]
    fn servo002_bands_are_the_tables() {
        let pid = all()
            .into_iter()
            .find(|s| s.id == "servo_sine_pid")
            .unwrap();
        let limits: Vec<_> = pid.bands.iter().map(|b| b.limit).collect();
        assert_eq!(
            limits,
            [
                Limit::Max(5.9463e-3),
                Limit::Max(3.1881e-3),
                Limit::Max(1.5330e-3)
            ]
        );
        assert_eq!(
            pid.bands[2].source,
            "seed 002, Table 2, PID: sigma = 1.5330 mm (spread of |e|)"
        );
        let blbac = all()
            .into_iter()
            .find(|s| s.id == "servo_multisine_blbac")
            .unwrap();
        let limits: Vec<_> = blbac.bands.iter().map(|b| b.limit).collect();
        assert_eq!(
            limits,
            [
                Limit::Max(0.7453e-3),
                Limit::Max(0.15223e-3),
                Limit::Max(0.16674e-3),
                Limit::Max(0.0)
            ]
        );
        assert!(blbac.bands[0]
            .source
            .contains("Me = 7.4530 mm, x 1e-1 with the reference: 0.74530 mm"));
        for id in ["servo_sine_blbac", "servo_multisine_blbac"] {
            let s = all().into_iter().find(|s| s.id == id).unwrap();
            assert_eq!(
                s.axes[0].lower,
                Some(Bound::Signal("controller.kcl".into()))
            );
            assert_eq!(
                s.axes[0].upper,
                Some(Bound::Signal("controller.kcu".into()))
            );
        }
    }

    /// The files are the builders' scenarios, field for field.
    #[test]
    fn the_files_are_the_built_scenarios() {
        let files = all();
        let built = built();
        assert_eq!(files.len(), built.len());
        for b in &built {
            let f = files.iter().find(|f| f.id == b.id).unwrap();
            assert_eq!(f, b, "{}", b.id);
        }
    }

    #[test]
    fn every_scenario_validates_against_the_models() {
        let models = registry::models();
        let scenarios = all();
        assert!(!scenarios.is_empty());
        for s in &scenarios {
            s.validate(&models).unwrap();
        }
        for (i, s) in scenarios.iter().enumerate() {
            assert!(
                scenarios[..i].iter().all(|o| o.id != s.id),
                "scenario id {} twice",
                s.id
            );
        }
    }
}
