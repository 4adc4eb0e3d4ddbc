//! The scenarios: the files `scenarios/<seed>/<id>.toml` (format: `docs/scenarios.md`), read
//! and checked against the model declarations by [`crate::scenario_file`].
//!
//! They were exported once from the Rust builders that defined them before (the builders and
//! the exporter are in the history of issue 18), the SSPs and sidecars staying byte-identical. The tests below hold the files to what the builders' tests held them to.
//!
//! Conventions: component `reference` produces the reference signal and its derivatives,
//! `controller` the command, `plant` the measurements. The coupling order is the one the papers'
//! sampled loops imply: at `t_k` the controller samples `r(t_k)` and `y(t_k)` and holds `u_k`;
//! the plant then integrates `[t_k, t_k + h]` with `u_k`; the reference then advances.

use crate::registry::Entry;
use crate::scenario::Scenario;

/// Every scenario: the files under `scenarios/`, read and checked against the registry.
pub fn load(models: &[Entry]) -> crate::Result<Vec<Scenario>> {
    crate::scenario_file::load_dir(&crate::scenario_file::default_dir(), models)
}

/// Every scenario (tests: the files must load).
#[cfg(test)]
pub fn all() -> Vec<Scenario> {
    load(&crate::registry::models()).unwrap_or_else(|e| panic!("{e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::papers::{seed000, seed001, seed003, seed004};
    use crate::registry;
    use crate::scenario::{boolean, Bound, Limit, Metric, Param};
    use std::f64::consts::PI;

    const DEG: f64 = PI / 180.0;

    fn find<'a>(all: &'a [Scenario], id: &str) -> &'a Scenario {
        all.iter()
            .find(|s| s.id == id)
            .unwrap_or_else(|| panic!("no scenario {id}"))
    }

    fn real(s: &Scenario, comp: &str, name: &str) -> f64 {
        let c = s.find_component(comp).unwrap();
        match c.parameters.iter().find(|(n, _)| n == name) {
            Some((_, Param::Real(x))) => *x,
            other => panic!("{}: {comp}.{name} is {other:?}", s.id),
        }
    }

    #[test]
    fn every_scenario_validates_against_the_models() {
        let models = registry::models();
        let scenarios = all();
        for s in &scenarios {
            s.validate(&models).unwrap();
        }
        let count = |seed: &str| scenarios.iter().filter(|s| s.seed == seed).count();
        // 000: 3 controllers x (disturbed, nominal) + SSA + 3 x 2 paper poses; 001: 4 x 2 and
        // the disturbed loop's 3; 002: 6 servo + 8 swaps; 003: 3; 004: 2 x 3 x 5 + 6 swaps.
        assert_eq!(
            ["000", "001", "002", "003", "004"].map(count),
            [13, 11, 14, 3, 36]
        );
        assert_eq!(scenarios.len(), 77);
    }

    /// The scaling rule of the seed-002 multi-sine (see its file): the largest power of ten
    /// keeping the peak force m |x_d''| + B |x_d'| within 2/3 of A P_s, with the plant's
    /// default m, B, A, P_s.
    #[test]
    fn servo002_references_follow_the_scaling_rule() {
        let all = all();
        let sines = |id: &str| -> Vec<(f64, f64)> {
            let s = find(&all, id);
            (1..=3)
                .filter_map(|i| {
                    let c = s.find_component("reference").unwrap();
                    let get = |n: String| {
                        c.parameters
                            .iter()
                            .find(|(p, _)| *p == n)
                            .map(|(_, v)| match v {
                                Param::Real(x) => *x,
                                _ => f64::NAN,
                            })
                    };
                    Some((get(format!("amplitude{i}"))?, get(format!("omega{i}"))?))
                })
                .collect()
        };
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
        let sine = peak(&sines("servo_sine_pid"));
        assert!(sine < authority && 10.0 * sine > authority, "{sine} N");
        let multi = sines("servo_multisine_pid");
        assert_eq!(multi.len(), 3);
        let scaled = peak(&multi);
        let printed: Vec<_> = multi.iter().map(|(a, w)| (a * 10.0, *w)).collect();
        assert!(
            scaled < authority && peak(&printed) > authority,
            "{scaled} N"
        );
        assert!((scaled - 3186.5).abs() < 1.0 && (sine - 3107.3).abs() < 1.0);
        // The plant starts on the reference with the pressure that carries its friction.
        let s = find(&all, "servo_multisine_pid");
        let v0: f64 = multi.iter().map(|(a, w)| a * w).sum();
        assert!((real(s, "plant", "y_dot_start") - v0).abs() < 1e-12);
        assert!((real(s, "plant", "p_load_start") - 1000.0 * v0 / 3.12e-4).abs() < 1e-3);
    }

    /// The table bands are the printed decimals, exactly; the scaled ones too.
    #[test]
    fn servo002_bands_are_the_tables() {
        let all = all();
        let pid = find(&all, "servo_sine_pid");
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
        let blbac = find(&all, "servo_multisine_blbac");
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
            let s = find(&all, id);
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

    /// A phase window must lie inside the run; the transient and steady windows do.
    #[test]
    fn seed000_phase_windows_lie_inside_the_run() {
        let models = registry::models();
        let mut sc = find(&all(), "excavator000_trench_tsblf").clone();
        let windows: Vec<_> = sc.axes.iter().filter_map(|a| a.window).collect();
        let end = sc.stop_time;
        assert_eq!(end, 6.253);
        assert_eq!(
            windows,
            [(0.0, seed000::TRANSIENT_END), (seed000::TRANSIENT_END, end)].repeat(3)
        );
        sc.axes[1].window = Some((seed000::TRANSIENT_END, end + 1.0));
        let p = sc.problems(&models);
        assert!(p.iter().any(|m| m.contains("window")), "{p:?}");
    }

    #[test]
    fn seed001_rig_runs_differ_only_in_the_noise_and_bands_are_table2() {
        let all = all();
        for suffix in ["pi", "ppc", "ac", "ac_frozen"] {
            let clean = find(&all, &seed001::scenario_id(suffix, false));
            let rig = find(&all, &seed001::scenario_id(suffix, true));
            let noise = |sc: &Scenario| {
                sc.find_component("plant")
                    .and_then(|c| c.parameters.iter().find(|(n, _)| n == "noise_on"))
                    .map(|(_, v)| v.clone())
            };
            assert_eq!(noise(clean), Some(boolean(false)));
            assert_eq!(noise(rig), Some(boolean(true)));
            assert_eq!(rig.bands.len(), clean.bands.len());
            for (a, b) in rig.bands.iter().zip(&clean.bands) {
                assert_eq!((a.metric, &a.axis, a.limit), (b.metric, &b.axis, b.limit));
            }
        }
        let pi = find(&all, "manip001_sine_pi");
        assert_eq!(
            pi.bands[0].limit,
            Limit::Max(seed001::TABLE2[0][0][0] * DEG)
        );
        let ppc = find(&all, "manip001_sine_ppc");
        assert_eq!(ppc.bands[2].limit, Limit::Max(0.2296 * DEG));
        assert_eq!(ppc.bands[3].metric, Metric::BarrierViolations);
        // The plant starts on the reference's t = 0 pose (34.894, -81.793 deg).
        assert!((real(pi, "plant", "q1_start") / DEG - 34.894).abs() < 1e-3);
        assert!((real(pi, "plant", "q2_start") / DEG - -81.793).abs() < 1e-3);
    }

    #[test]
    fn seed003_band_is_the_papers_peak_error() {
        let s = find(&all(), "boom003_sine_arc").clone();
        assert_eq!(s.bands[0].limit, Limit::Max(seed003::PEAK_ERROR));
        // The boom starts at rest at the sine's trough.
        assert!((real(&s, "plant", "theta_start") / DEG - -42.0).abs() < 1e-9);
    }

    /// The bands are the paper's numbers, e.g. 30 °C Neural Temp on the sine: 1.26e-4 / 2.8e-4 m.
    #[test]
    fn seed004_bands_are_the_tables() {
        let s = all();
        let b = &find(&s, "cyl004_sine_30c_fl_nn").bands;
        assert_eq!(b[0].limit, Limit::Max(1.26e-4));
        assert_eq!(b[1].limit, Limit::Max(2.8e-4));
        assert_eq!(seed004::TABLE8[1][3], (1.26, 2.8));
        let b = &find(&s, "cyl004_poly_20c_pid").bands;
        assert_eq!(b[0].limit, Limit::Max(11.0e-4));
        assert_eq!(b[1].limit, Limit::Max(47.6e-4));
        let b = &find(&s, "cyl004_poly_40c_fl").bands;
        assert!(matches!(b[1].limit, Limit::Max(x) if (x - 4.46e-4).abs() < 1e-15));
    }
}
