//! Issue 22: the reference optima, the operator counters and the paper's −9.1 % claim against
//! the committed studies (`data/reference_optima.json`, `data/sweep.json`,
//! `data/sweep_runs.csv`, `data/convergence_iterations.csv`; the commands that made them are
//! recorded in each). Quick: small budgets, a few seeds, one full-budget re-run per method.

mod common;

use planner::reference::{best_scale, log_shape, solve_from, NmOptions};
use planner::sparrow::{optimize, Counters, Issa, RunResult, Settings, Variant};
use planner::study::{self, problem_of, weightings, PAPER_T_CHANGE_PCT};
use serde_json::Value;
use std::sync::OnceLock;

fn load(name: &str) -> Value {
    let path = common::data_dir().join(name);
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn reference() -> &'static Value {
    static V: OnceLock<Value> = OnceLock::new();
    V.get_or_init(|| load("reference_optima.json"))
}

fn sweep() -> &'static Value {
    static V: OnceLock<Value> = OnceLock::new();
    V.get_or_init(|| load("sweep.json"))
}

fn optimum(weighting: &str) -> &'static Value {
    reference()["weightings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["name"] == weighting)
        .map(|w| &w["optimum"])
        .unwrap_or_else(|| panic!("{weighting} missing from reference_optima.json"))
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The recorded optima are reproduced by the solver from the uniform shape alone (one start
/// of the 60 recorded): f* within 1e-9 relative, every interval within 1 ms. The recorded
/// time-optimal T* is the review's 4.1458 s (±0.5 ms), not the 4.25 s the docs used to call
/// time-optimal, and three limits are active there; at the default weights none is.
#[test]
fn the_recorded_optima_are_reproduced_by_the_solver() {
    for (name, w) in weightings() {
        let p = problem_of(w);
        let rec = optimum(name);
        let f_star = rec["f_star"].as_f64().unwrap();
        let h_star = floats(&rec["intervals_s"]);
        let s = solve_from(&p, &log_shape(&vec![1.0; p.dim()]), &NmOptions::default());
        assert!(
            (s.fitness - f_star).abs() <= 1e-9 * f_star,
            "{name}: solver {} against recorded {f_star}",
            s.fitness
        );
        for (a, b) in s.h.iter().zip(&h_star) {
            assert!((a - b).abs() < 1e-3, "{name}: h {:?} vs {h_star:?}", s.h);
        }
        // The point is what the optimisers minimise, feasible.
        assert!((p.fitness(&h_star) - f_star).abs() <= 1e-12 * f_star);
        assert!(rec["violation"].as_f64().unwrap() < 1e-12);
        assert!(rec["solver"]["starts_within_1e-6"].as_u64().unwrap() >= 50);
    }
    let t = optimum("time-dominant");
    let t_star = t["T_s"].as_f64().unwrap();
    assert!((t_star - 4.1458).abs() < 5e-4, "T* = {t_star}");
    assert!(t_star < 4.25 * 0.99);
    assert_eq!(t["active_limits"].as_array().unwrap().len(), 3);
    assert!(optimum("default")["active_limits"]
        .as_array()
        .unwrap()
        .is_empty());
}

/// The scale-optimal form is exact: for a non-uniform shape, the penalised fitness of every
/// uniform stretch on a fine grid is not below the computed best, and the best's stretch has
/// that value (so minimising over shapes minimises over all intervals).
#[test]
fn the_best_scale_of_a_shape_is_the_minimum_over_stretches() {
    for (name, w) in weightings() {
        let p = problem_of(w);
        let shape = [1.3, 0.45, 0.8, 2.1, 0.6, 1.05, 0.7];
        let (v, s) = best_scale(&p, &shape);
        let at = |k: f64| p.fitness(&shape.iter().map(|h| h * k).collect::<Vec<_>>());
        assert!((at(s) - v).abs() < 1e-9 * v, "{name}: {} vs {v}", at(s));
        let mut lowest = f64::INFINITY;
        let grid = (0..4000)
            .map(|i| 0.5 + 3.0 * i as f64 / 4000.0)
            .chain((0..2001).map(|i| s * (1.0 + (i as f64 - 1000.0) * 1e-6)));
        for k in grid {
            if shape
                .iter()
                .all(|h| h * k >= p.config.h_min && h * k <= p.config.h_max)
            {
                lowest = lowest.min(at(k));
            }
        }
        assert!(lowest >= v * (1.0 - 1e-12), "{name}: grid {lowest} < {v}");
        assert!(lowest <= v * (1.0 + 1e-5), "{name}: grid {lowest} vs {v}");
    }
}

/// No recorded run is below the reference optimum (which would make it no optimum): every gap
/// in the committed sweep and convergence data is >= −1e-9 %.
#[test]
fn no_recorded_run_beats_the_reference_optimum() {
    let dir = common::data_dir();
    let mut n = 0;
    let sweep = std::fs::read_to_string(dir.join("sweep_runs.csv")).unwrap();
    for line in sweep.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        for k in [7, 8] {
            let g: f64 = f[k].parse().unwrap();
            assert!(g >= -1e-9, "{line}");
            n += 1;
        }
    }
    let conv = std::fs::read_to_string(dir.join("convergence_iterations.csv")).unwrap();
    for line in conv.lines().skip(1) {
        for v in line.split(',').skip(3).filter(|v| !v.is_empty()) {
            assert!(v.parse::<f64>().unwrap() >= -1e-9, "{line}");
            n += 1;
        }
    }
    assert!(n > 10_000, "{n}");
}

fn run(issa: Issa, variant: Variant, n: usize, it: usize, seed: u64) -> RunResult {
    let p = problem_of(weightings()[0].1);
    let d = p.dim();
    let s = Settings {
        population: n,
        iterations: it,
        issa,
        ..Settings::default()
    };
    optimize(
        variant,
        &s,
        &vec![p.config.h_min; d],
        &vec![p.config.h_max; d],
        seed,
        |h| p.fitness(h),
    )
    .unwrap()
}

fn summed(issa: Issa, variant: Variant) -> (Counters, Vec<RunResult>) {
    let mut c = Counters::default();
    let runs: Vec<RunResult> = (1..=4)
        .map(|seed| run(issa, variant, 40, 15, seed))
        .collect();
    for r in &runs {
        c.add(&r.counters);
    }
    (c, runs)
}

/// Every ISSA operator, when enabled, is applied and accepted at a non-zero rate, measured by
/// the run's own counters (4 seeds, 40 × 15, default weights); the counters count what was
/// evaluated (the evaluation total is SSA's plus the opposition's n plus the mutations); an
/// operator that is off is never applied.
#[test]
fn each_issa_operator_is_applied_and_accepted_when_enabled() {
    let (c, runs) = summed(Issa::default(), Variant::Issa);
    for (name, o) in [
        ("chaotic start", c.chaotic_init),
        ("opposition", c.opposition),
        ("Cauchy", c.cauchy),
        ("tent", c.tent),
        ("adaptive share", c.adaptive_switched),
    ] {
        assert!(o.applied > 0 && o.accepted > 0, "{name}: {o:?}");
        assert!(o.accepted <= o.applied, "{name}: {o:?}");
    }
    assert_eq!(c.opposition.applied, 4 * 40);
    assert_eq!(c.chaotic_init.accepted + c.opposition.accepted, 4 * 40);
    let s = Settings {
        population: 40,
        iterations: 15,
        ..Settings::default()
    };
    for r in &runs {
        let k = &r.counters;
        assert_eq!(
            r.evaluations,
            s.ssa_evaluations() + 40 + k.cauchy.applied + k.tent.applied
        );
        assert_eq!(k.discoverers_first_last[1], 1);
        // The tangent schedule: about the fixed share at the start, one at the end.
        let first = k.discoverers_first_last[0];
        assert!(
            first > 1 && first.abs_diff(s.fixed_discoverers()) <= 2,
            "{first}"
        );
    }
    // Each component alone: only its own counter moves.
    let none = Issa::none();
    let alone = [
        Issa {
            chaotic_init: true,
            ..none
        },
        Issa {
            opposition: true,
            ..none
        },
        Issa {
            mutation: true,
            ..none
        },
        Issa {
            adaptive_share: true,
            ..none
        },
    ];
    for (k, issa) in alone.iter().enumerate() {
        let (c, _) = summed(*issa, Variant::Issa);
        let active = [
            c.chaotic_init.applied > 0,
            c.opposition.applied > 0,
            c.cauchy.applied + c.tent.applied > 0,
            c.adaptive_switched.applied > 0,
        ];
        let expected: Vec<bool> = (0..4).map(|i| i == k).collect();
        assert_eq!(active.to_vec(), expected, "{issa:?}: {c:?}");
        let accepted = [
            c.chaotic_init.accepted,
            c.opposition.accepted,
            c.cauchy.accepted.min(c.tent.accepted),
            c.adaptive_switched.accepted,
        ];
        assert!(accepted[k] > 0, "{issa:?}: {c:?}");
    }
    let (c, _) = summed(Issa::default(), Variant::Ssa);
    assert_eq!(c, Counters::default());
}

/// The readings are options that change what happens: with a single τ (the default, eq. (12))
/// the Cauchy mutation is accepted far more often than with one τ per coordinate (the review
/// counted 93 against 5 of about 2,500 at 200 × 50, seed 1; here 4 seeds at 40 × 15); the
/// alternative opposition bounds leave no coordinate clamped to the bound.
#[test]
fn the_readings_are_options_with_measurable_effects() {
    let (single, _) = summed(Issa::default(), Variant::Issa);
    let (per, _) = summed(Issa::per_coordinate_tau(), Variant::Issa);
    let rate = |o: planner::sparrow::OperatorCount| o.accepted as f64 / o.applied as f64;
    assert!(
        rate(single.cauchy) > 2.0 * rate(per.cauchy),
        "single {:?} per-coordinate {:?}",
        single.cauchy,
        per.cauchy
    );
    for b in [
        planner::sparrow::OppositionBounds::Reflect,
        planner::sparrow::OppositionBounds::Resample,
    ] {
        let r = run(
            Issa {
                opposition_bounds: b,
                ..Issa::default()
            },
            Variant::Issa,
            40,
            2,
            1,
        );
        assert!(r.counters.opposition_out_of_box > 0);
    }
    // The seed-1 counts of the review at the paper's budget, old reading.
    let r = run(Issa::per_coordinate_tau(), Variant::Issa, 200, 50, 1);
    assert_eq!(
        (r.counters.cauchy.accepted, r.counters.cauchy.applied),
        (5, 2512)
    );
    assert_eq!(
        (r.counters.tent.accepted, r.counters.tent.applied),
        (74, 956)
    );
    assert_eq!(r.counters.opposition.accepted, 26);
}

fn cell(weighting: &str, n: u64, it: u64) -> &'static Value {
    sweep()["weightings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["name"] == weighting)
        .unwrap()["cells"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["population"] == n && c["iterations"] == it)
        .unwrap_or_else(|| panic!("no {n} x {it} cell"))
}

/// Per-seed final T of a sweep cell, from the committed CSV.
fn sweep_t(weighting: &str, n: usize, it: usize, algorithm: &str) -> Vec<(u64, f64)> {
    let text = std::fs::read_to_string(common::data_dir().join("sweep_runs.csv")).unwrap();
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0] == weighting
                && f[1] == n.to_string()
                && f[2] == it.to_string()
                && f[3] == algorithm)
                .then(|| (f[5].parse().unwrap(), f[9].parse().unwrap()))
        })
        .collect()
}

/// The measured ISSA-vs-SSA change of the mean trajectory time at the paper's budget
/// (200 × 50, 30 seeds, equal iterations; `data/sweep.json`), per weighting, and the
/// tolerance within which a regenerated study must reproduce it.
const MEASURED_T_CHANGE_PCT: [(&str, f64); 2] = [("default", 0.0320), ("time-dominant", 0.1663)];
const MEASURED_TOLERANCE_PCT: f64 = 0.05;

/// Strict expected failure: `check` must panic; if it passes, this panics (XPASS).
fn expected_failure(reason: &str, check: impl FnOnce() + std::panic::UnwindSafe) {
    match std::panic::catch_unwind(check) {
        Err(_) => println!("XFAIL (expected): {reason}"),
        Ok(()) => panic!("XPASS: the paper's claim now holds; remove the mark ({reason})"),
    }
}

/// The paper's claim, ISSA's time −9.1 % against SSA's (one run each, population 200, 50
/// iterations), against the 30-seed study at that budget: the measured change of the mean T
/// is above −9.1 % (less improvement) under both weightings: a strict expected failure. The
/// measured figures are pinned (`MEASURED_T_CHANGE_PCT` ± `MEASURED_TOLERANCE_PCT`), recomputed
/// from the per-seed times of `sweep_runs.csv`, and seed 1 of both methods is re-run here to
/// show that the committed times are what the code computes.
#[test]
fn paper_issa_time_minus_9_1_pct_at_the_papers_budget() {
    for (name, measured) in MEASURED_T_CHANGE_PCT {
        let c = cell(name, 200, 50);
        let change = c["T_change_pct"]["of_means"].as_f64().unwrap();
        assert!(
            (change - measured).abs() <= MEASURED_TOLERANCE_PCT,
            "{name}: the measured T change moved: {change:+.4} % (pinned {measured:+.4} % ± {MEASURED_TOLERANCE_PCT})"
        );
        let ti = sweep_t(name, 200, 50, "issa");
        let ts = sweep_t(name, 200, 50, "ssa");
        assert_eq!((ti.len(), ts.len()), (30, 30));
        let m = |v: &[(u64, f64)]| v.iter().map(|x| x.1).sum::<f64>() / v.len() as f64;
        let recomputed = 100.0 * (m(&ti) / m(&ts) - 1.0);
        assert!(
            (recomputed - change).abs() < 1e-6,
            "{recomputed} vs {change}"
        );
        let reason = format!(
            "not reproduced ({name} weighting): at 200 x 50 over 30 seeds ISSA's mean T is \
             {change:+.3} % against SSA's (the paper: {PAPER_T_CHANGE_PCT} % from one run each); \
             odds that one random ISSA/SSA pair shows <= -9.1 %: {}",
            c["pair_odds"]["T_change_le_minus_9.1_pct"]
        );
        expected_failure(&reason, move || {
            assert!(
                change <= PAPER_T_CHANGE_PCT,
                "{name}: ISSA vs SSA mean T change {change:+.3} %, the paper {PAPER_T_CHANGE_PCT} %"
            )
        });
    }
    // Seed 1 of the default-weighting cell, re-run.
    let p = problem_of(weightings()[0].1);
    let jobs = [
        (Variant::Ssa, Settings::default(), 1),
        (Variant::Issa, Settings::default(), 1),
    ];
    let recs = study::run_jobs(&p, &jobs, 1).unwrap();
    for (rec, alg) in recs.iter().zip(["ssa", "issa"]) {
        let t = sweep_t("default", 200, 50, alg)[0];
        assert_eq!(t.0, 1);
        assert!((rec.t - t.1).abs() < 1e-8, "{alg}: {} vs {}", rec.t, t.1);
    }
}

/// The study commands in quick mode write their files, with the command that made them, and
/// bad arguments are one-line errors.
#[test]
fn study_commands_write_their_files() {
    let dir = common::temp_dir("studies");
    let bin = env!("CARGO_BIN_EXE_planner");
    let reference = common::data_dir().join("reference_optima.json");
    let run = |args: &[&str]| std::process::Command::new(bin).args(args).output().unwrap();
    let d = dir.to_str().unwrap();
    let r = reference.to_str().unwrap();
    for (args, files) in [
        (
            vec![
                "sweep",
                "--seeds",
                "2",
                "--populations",
                "8",
                "--iterations-list",
                "3",
            ],
            vec!["sweep.json", "sweep.md", "sweep_runs.csv"],
        ),
        (
            vec!["readings", "--seeds", "2", "--budgets", "8x3"],
            vec!["readings.json", "readings.md"],
        ),
        (
            vec![
                "ablation",
                "--seeds",
                "2",
                "--budgets",
                "8x3",
                "--threads",
                "1",
            ],
            vec!["ablation.json", "ablation.md"],
        ),
    ] {
        let mut a = args.clone();
        a.extend(["--out-dir", d, "--reference", r]);
        let out = run(&a);
        assert!(
            out.status.success(),
            "{a:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        for f in files {
            let text = std::fs::read_to_string(dir.join(f)).unwrap();
            if f.ends_with(".json") {
                let v: Value = serde_json::from_str(&text).unwrap();
                assert!(v["command"]
                    .as_str()
                    .unwrap()
                    .starts_with(&format!("cargo run -p planner --release -- {}", args[0])));
            }
        }
    }
    // 8 x 3 ablation: one SSA row and six others per weighting and budget.
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("ablation.json")).unwrap()).unwrap();
    assert_eq!(v["tables"].as_array().unwrap().len(), 2);
    assert_eq!(v["tables"][0]["rows"].as_array().unwrap().len(), 7);
    for bad in [
        &["sweep", "--seeds", "1"][..],
        &["ablation", "--budgets", "10x"],
        &["readings", "--populations", "10"],
        &["convergence", "--reference", "/nonexistent.json"],
        &["sweep", "--populations", "2"],
    ] {
        let out = run(bad);
        assert!(!out.status.success(), "{bad:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("planner: "), "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
