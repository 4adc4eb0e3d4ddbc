//! The scenario families: one per comparison table of a paper, each a file
//! `scenarios/<seed>/families/<id>.toml` (format: `docs/scenarios.md`, "Family files"), read by
//! [`crate::family_file`] and checked against the scenarios with [`Family::problems`].
//!
//! They were exported once from the Rust builders that defined them before (the builders, the
//! records of `known.rs` and the exporter are in the history of issue 18), the family JSON
//! staying byte-identical. The tests below hold the files to what the builders guaranteed by
//! construction: a rig family is its paper family's comparison, the seed-000 trench families
//! rank the same way, and the figures are the papers' tables.

use crate::family::Family;
use crate::scenario::Scenario;

/// Every family: the files under `scenarios/*/families/`, read and checked against
/// `scenarios`.
pub fn load(scenarios: &[Scenario]) -> crate::Result<Vec<Family>> {
    crate::family_file::load_dir(&crate::scenario_file::default_dir(), scenarios)
}

/// Every family (tests: the files must load).
#[cfg(test)]
pub fn all() -> Vec<Family> {
    load(&crate::scenarios::all()).unwrap_or_else(|e| panic!("{e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::family::{Condition, Ordering, Ratio};
    use crate::family_file::within_factor;
    use crate::papers::{seed001, seed003, seed004};
    use crate::scenario::{Limit, Metric};

    fn find<'a>(all: &'a [Family], id: &str) -> &'a Family {
        all.iter()
            .find(|f| f.id == id)
            .unwrap_or_else(|| panic!("no family {id}"))
    }

    /// `x` and `y` equal up to the rounding of a unit conversion.
    fn close(x: f64, y: f64) -> bool {
        (x - y).abs() <= 1e-12 * x.abs().max(y.abs())
    }

    #[test]
    fn every_family_validates_against_the_scenarios() {
        let scenarios = crate::scenarios::all();
        let families = all();
        for f in &families {
            f.validate(&scenarios).unwrap();
        }
        for (i, f) in families.iter().enumerate() {
            assert!(
                families[..i].iter().all(|o| o.id != f.id),
                "family {} twice",
                f.id
            );
        }
        let count = |seed: &str| families.iter().filter(|f| f.seed == seed).count();
        // 000: rig (one run), rig (draws), paper, pose 2, nominal, planners; 001: sine, its rig
        // condition, the one-run noise family manip001_sine_noise, and the disturbed loop
        // manip001_dist with its draws; 002: 2 x (paper, rig);
        // 003: paper, rig; 004: 2 trajectories x 3 temperatures x (paper, rig).
        assert_eq!(
            ["000", "001", "002", "003", "004"].map(count),
            [6, 5, 4, 2, 12]
        );
    }

    /// The ratio bands are the paper's ratios within a factor 1.5 (the figures: sine
    /// 0.38 and 0.75, multi-sine 0.27 and 0.39), and every band of an improvement caps below 1.
    #[test]
    fn ratio_bands_are_the_papers_within_a_factor_1_5() {
        let families = all();
        let ratios: Vec<&Ratio> = families.iter().flat_map(|f| &f.ratios).collect();
        let expect = [
            ("servo_sine_ac", 0.745),
            ("servo_sine_blbac", 0.377),
            ("servo_multisine_ac", 0.393),
            ("servo_multisine_blbac", 0.273),
        ];
        for (id, paper) in expect {
            let r = ratios.iter().find(|r| r.scenario == id).unwrap();
            assert!((r.paper - paper).abs() < 1e-3, "{id}: {}", r.paper);
        }
        for r in &ratios {
            assert_eq!(r.limit, within_factor(r.paper, 1.5), "{}", r.key());
            let Limit::Range(_, hi) = r.limit else {
                unreachable!()
            };
            assert!(r.paper < 1.0 && hi < 1.0, "{}: {hi}", r.key());
        }
        assert_eq!(
            within_factor(0.377, 1.5),
            Limit::Range(0.377 / 1.5, 0.377 * 1.5)
        );
        assert_eq!(
            within_factor(0.745, 1.5),
            Limit::Range(0.745 / 1.5, 0.5 * (1.0 + 0.745))
        );
        // "C3 improves on C2" (paper 0.904): a C3 identical to C2 (ratio 1) fails it.
        let Limit::Range(_, hi) = within_factor(0.904, 1.5) else {
            unreachable!()
        };
        assert!(hi < 1.0 && hi > 0.904, "{hi}");
    }

    /// A ratio's paper figure is the ratio of the two scenarios' table figures, where the table
    /// rows carry them (seed 001's rows carry the boom only: its ratios are Table 2's, per joint).
    #[test]
    fn ratios_are_the_tables_figures() {
        let families = all();
        let mut checked = 0;
        for f in &families {
            let figure = |id: &str, m: Metric| {
                f.paper
                    .iter()
                    .find(|r| r.scenario == id)
                    .and_then(|r| r.values.iter().find(|(n, _)| *n == m))
                    .map(|(_, x)| *x)
            };
            for r in &f.ratios {
                if f.seed == "001" {
                    let j = ["q1", "q2"].iter().position(|a| *a == r.axis).unwrap();
                    let k = [
                        Metric::MaxAbsError,
                        Metric::MeanAbsError,
                        Metric::StdAbsError,
                    ]
                    .iter()
                    .position(|m| *m == r.metric)
                    .unwrap();
                    let row = |id: &str| {
                        ["_pi", "_ppc", "_ac"]
                            .iter()
                            .position(|s| id.ends_with(s))
                            .unwrap()
                    };
                    let t = seed001::TABLE2;
                    let paper = t[row(&r.scenario)][j][k] / t[row(&r.baseline)][j][k];
                    assert_eq!(r.paper, paper, "{}", r.key());
                } else {
                    let (x, y) = (figure(&r.scenario, r.metric), figure(&r.baseline, r.metric));
                    let (x, y) = (x.unwrap(), y.unwrap());
                    assert!(
                        close(r.paper, x / y),
                        "{}: {} vs {x} / {y}",
                        r.key(),
                        r.paper
                    );
                }
                checked += 1;
            }
        }
        // 002: 2 x 2 (paper and rig each); 004: 6 x 3 (paper and rig each); 001: 3 families
        // (paper, rig, noise) x 2 joints x 2 metrics x 3, and the disturbed loop's 2 families x
        // 2 joints x 2 metrics (C3 / C2).
        assert_eq!(checked, 8 + 2 * 18 + 36 + 8);
    }

    /// The table rows are the papers' tables: seed 001's Table 2 (boom, deg), seed 003's peak
    /// error, seed 004's Tables 7 and 8 (1e-4 m) with the retrained network under FL-neural's
    /// figures.
    #[test]
    fn paper_rows_are_the_tables() {
        let families = all();
        let deg = std::f64::consts::PI / 180.0;
        for (id, rows) in [
            ("manip001_sine", &[0, 1, 2, 2][..]),
            ("manip001_sine_rig", &[0, 1, 2, 2]),
            ("manip001_sine_noise", &[0, 1, 2, 2]),
            ("manip001_dist", &[1, 2, 2]),
            ("manip001_dist_rig", &[1, 2, 2]),
        ] {
            let f = find(&families, id);
            assert_eq!(f.paper.len(), rows.len(), "{id}");
            for (&row, r) in rows.iter().zip(&f.paper) {
                let want: Vec<f64> = seed001::TABLE2[row][0].iter().map(|x| x * deg).collect();
                let got: Vec<f64> = r.values.iter().map(|(_, x)| *x).collect();
                assert_eq!(got, want, "{id} {}", r.scenario);
            }
        }
        let boom = find(&families, "boom003_sine");
        assert_eq!(
            boom.paper[0].values,
            [(Metric::MaxAbsError, seed003::PEAK_ERROR)]
        );
        for (traj, table) in [("poly", seed004::TABLE7), ("sine", seed004::TABLE8)] {
            for (t, row) in ["20c", "30c", "40c"].iter().zip(table) {
                let f = find(&families, &format!("cyl004_{traj}_{t}"));
                for (i, r) in f.paper.iter().enumerate() {
                    let (rmse, peak) = row[i.min(3)];
                    assert_eq!(
                        r.values,
                        [
                            (Metric::Rmse, rmse * 1e-4),
                            (Metric::MaxAbsError, peak * 1e-4)
                        ],
                        "{}",
                        r.scenario
                    );
                }
            }
        }
    }

    /// Seed 004 ranks by the table's RMSE: FL-neural < FL-analytic < PID+FF < PID, except the
    /// 20 C sine, where the paper has PID+FF < FL-analytic.
    #[test]
    fn seed004_orderings_are_the_tables_ranking() {
        let families = all();
        for f in families.iter().filter(|f| f.seed == "004") {
            assert_eq!(f.orderings.len(), 1, "{}", f.id);
            let o = &f.orderings[0];
            let paper = f.id.strip_suffix("_rig").unwrap_or(&f.id);
            let suffixes: Vec<&str> = o
                .ascending
                .iter()
                .map(|s| s.strip_prefix(&format!("{paper}_")).unwrap())
                .collect();
            let want = if paper == "cyl004_sine_20c" {
                ["fl_nn", "pidff", "fl", "pid"]
            } else {
                ["fl_nn", "fl", "pidff", "pid"]
            };
            assert_eq!(suffixes, want, "{}", f.id);
        }
    }

    /// A rig family is its paper family's comparison (scenarios, table, orderings, ratios), with
    /// its own records, 20 draws from seed 19 and a 5 % margin; seed 002's two rig families
    /// draw the same quantities.
    #[test]
    fn rig_families_are_their_paper_families_comparisons() {
        let families = all();
        let strip = |f: &Family| {
            let mut f = f.clone();
            for o in &mut f.orderings {
                o.expect = Default::default();
            }
            for r in &mut f.ratios {
                r.expect = Default::default();
            }
            (f.scenarios, f.paper, f.paper_source, f.orderings, f.ratios)
        };
        for (paper, rig) in [
            ("servo_sine", "servo_sine_rig"),
            ("servo_multisine", "servo_multisine_rig"),
            ("boom003_sine", "boom003_sine_rig"),
            ("cyl004_poly_20c", "cyl004_poly_20c_rig"),
            ("cyl004_poly_30c", "cyl004_poly_30c_rig"),
            ("cyl004_poly_40c", "cyl004_poly_40c_rig"),
            ("cyl004_sine_20c", "cyl004_sine_20c_rig"),
            ("cyl004_sine_30c", "cyl004_sine_30c_rig"),
            ("cyl004_sine_40c", "cyl004_sine_40c_rig"),
            ("manip001_sine", "manip001_sine_rig"),
            ("manip001_dist", "manip001_dist_rig"),
        ] {
            let (p, r) = (find(&families, paper), find(&families, rig));
            assert_eq!(p.condition, Condition::Paper);
            assert_eq!(
                (r.condition, r.draws, r.draw_seed, r.margin),
                (Condition::Rig, 20, 19, 0.05),
                "{rig}"
            );
            assert_eq!(strip(p), strip(r), "{rig}");
            assert!(r.title.starts_with(&format!("{} (rig: ", p.title)), "{rig}");
            assert!(r.notes.starts_with("Condition rig: "), "{rig}");
        }
        assert_eq!(
            find(&families, "servo_sine_rig").uncertainty,
            find(&families, "servo_multisine_rig").uncertainty
        );
        // Seed 000: the trench's rig draws are the paper family's comparison, named as its
        // paper family, with the draws declared in docs/seed000.md (20 from seed 20).
        let (p, r) = (
            find(&families, "excavator000_trench_paper"),
            find(&families, "excavator000_trench_rig"),
        );
        assert_eq!(r.paper_id().as_deref(), Some(p.id.as_str()));
        assert_eq!(p.paper_id(), None);
        assert_eq!(
            (r.condition, r.draws, r.draw_seed, r.margin),
            (Condition::Rig, 20, 20, 0.05)
        );
        assert_eq!(strip(p), strip(r));
        assert!(r.notes.starts_with("Condition rig: "));
        // Seed 004: one declaration of the rig at every trajectory and temperature.
        let first = &find(&families, "cyl004_poly_20c_rig").uncertainty;
        for t in ["poly_30c", "poly_40c", "sine_20c", "sine_30c", "sine_40c"] {
            let id = format!("cyl004_{t}_rig");
            assert_eq!(&find(&families, &id).uncertainty, first, "{id}");
        }
    }

    /// The seed-000 trench families rank as Sec. V-B: the mean over the joints of the error
    /// range in each phase over TSBLF < TLBLF < SMC, and per joint the TSBLF's overshoot and
    /// settling time below the TLBLF's; the three conditions' families differ only in their
    /// scenarios, titles and records.
    #[test]
    fn seed000_trench_families_rank_as_the_paper() {
        let families = all();
        let shape = |f: &Family| -> Vec<(Metric, String, Vec<usize>, String)> {
            f.orderings
                .iter()
                .map(|o: &Ordering| {
                    let at = |id: &String| f.scenarios.iter().position(|s| s == id).unwrap();
                    let idx = o.ascending.iter().map(at).collect();
                    (o.metric, o.axis.clone(), idx, o.source.clone())
                })
                .collect()
        };
        let rig = find(&families, "excavator000_trench");
        let want = shape(rig);
        let mut expect = Vec::new();
        for phase in ["transient", "steady"] {
            let axis = format!("q_boom_{phase}+q_stick_{phase}+q_bucket_{phase}");
            expect.push((Metric::ErrorRange, axis, vec![0, 1, 2]));
        }
        for j in ["boom", "stick", "bucket"] {
            for m in [Metric::Overshoot, Metric::SettlingTime] {
                expect.push((m, format!("q_{j}"), vec![0, 1]));
            }
        }
        let got: Vec<_> = want
            .iter()
            .map(|(m, a, i, _)| (*m, a.clone(), i.clone()))
            .collect();
        assert_eq!(got, expect);
        for id in [
            "excavator000_trench_paper",
            "excavator000_trench_paper_pose2",
        ] {
            let f = find(&families, id);
            assert_eq!(shape(f), want, "{id}");
            let labels: Vec<&str> = f.paper.iter().map(|r| r.label.as_str()).collect();
            assert_eq!(labels, ["TSBLF", "TLBLF", "SMC"]);
            for (s, c) in f.scenarios.iter().zip(["tsblf", "tlblf", "smc"]) {
                assert!(s.starts_with(id) && s.ends_with(c), "{id}: {s}");
            }
            assert_eq!(f.paper_source, rig.paper_source);
        }
    }
}
