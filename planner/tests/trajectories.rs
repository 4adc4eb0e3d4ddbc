//! The output: every 1 ms sample meets the limits, the CSV is what the reference FMU reads, the
//! committed data is reproduced bit for bit, and the command line works.

mod common;

use common::{data_dir, parse_csv, temp_dir, Csv};
use planner::plan::{csv_columns, csv_comments, csv_text, plan, summary, Optimizer, Plan};
use planner::problem::{trench_key_points, Config, Limits, Problem, JOINTS};
use planner::sparrow::{Issa, Settings};
use serde_json::Value;
use std::process::Command;
use std::sync::OnceLock;

fn quick() -> Settings {
    Settings {
        population: 40,
        iterations: 15,
        ..Settings::default()
    }
}

/// Every row of a parsed CSV meets `limits` (velocity, acceleration, jerk columns).
fn assert_rows_within(csv: &Csv, limits: &Limits, what: &str) {
    for (j, name) in JOINTS.iter().enumerate() {
        let cols = [
            (csv.col(&format!("{name}_dot")), limits.velocity[j]),
            (csv.col(&format!("{name}_ddot")), limits.acceleration[j]),
            (csv.col(&format!("{name}_dddot")), limits.jerk[j]),
        ];
        for row in &csv.rows {
            for &(c, lim) in &cols {
                assert!(
                    row[c].abs() <= lim,
                    "{what}: t = {} s, {} = {} beyond {lim}",
                    row[0],
                    csv.names[c],
                    row[c]
                );
            }
        }
    }
}

/// Shape of a 1 ms table of the trench: header, time grid, end rows at the key points.
fn assert_table_shape(csv: &Csv, t_end: f64, dt: f64, what: &str) {
    assert_eq!(csv.names, csv_columns(), "{what}");
    let n = csv.rows.len();
    assert_eq!(csv.rows[0][0], 0.0);
    for (k, row) in csv.rows[..n - 1].iter().enumerate() {
        assert!(
            (row[0] - k as f64 * dt).abs() < 1e-9,
            "{what}: row {k} at {}",
            row[0]
        );
    }
    let gap = csv.rows[n - 1][0] - csv.rows[n - 2][0];
    assert!(
        gap >= 0.5 * dt - 1e-6 && gap <= 1.5 * dt + 1e-6,
        "{what}: last gap {gap}"
    );
    assert!(
        (csv.rows[n - 1][0] - t_end).abs() <= 5e-7,
        "{what}: ends at {}",
        csv.rows[n - 1][0]
    );
    let kp = trench_key_points();
    for j in 0..3 {
        let c = csv.col(JOINTS[j]);
        assert!(
            (csv.rows[0][c] - kp[0][j]).abs() < 1e-12,
            "{what}: start {j}"
        );
        assert!(
            (csv.rows[n - 1][c] - kp[7][j]).abs() < 1e-12,
            "{what}: end {j}"
        );
        for order in ["_dot", "_ddot"] {
            let c = csv.col(&format!("{}{order}", JOINTS[j]));
            assert!(csv.rows[0][c].abs() < 1e-12 && csv.rows[n - 1][c].abs() < 1e-12);
        }
    }
}

/// The uniform plan and quick-mode ISSA and SSA plans of seeds 1–3 (computed once).
fn quick_plans() -> &'static (Problem, Vec<Plan>) {
    static PLANS: OnceLock<(Problem, Vec<Plan>)> = OnceLock::new();
    PLANS.get_or_init(|| {
        let p = Problem::new(Config::default()).unwrap();
        let mut plans = vec![plan(&p, Optimizer::Uniform, &quick(), 0).unwrap()];
        for seed in 1..=3 {
            for o in [Optimizer::Issa, Optimizer::Ssa] {
                plans.push(plan(&p, o, &quick(), seed).unwrap());
            }
        }
        (p, plans)
    })
}

#[test]
fn every_1ms_sample_of_every_trajectory_meets_the_limits() {
    let (p, plans) = quick_plans();
    for pl in plans {
        let what = format!("{} seed {}", pl.optimizer.name(), pl.seed);
        assert!(pl.eval.feasible(), "{what}");
        let (text, rows) = csv_text(&pl.eval.traj, 0.001, &["test".to_owned()]);
        let csv = parse_csv(&text).unwrap();
        assert_eq!(csv.rows.len(), rows);
        assert_eq!(csv.comments, ["test"]);
        assert_rows_within(&csv, &p.config.limits, &what);
        assert_table_shape(&csv, pl.eval.f1, 0.001, &what);
        // The exact peaks bound the samples and are close to them.
        for (j, name) in JOINTS.iter().enumerate() {
            let c = csv.col(&format!("{name}_dot"));
            let sampled = csv.rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
            assert!(sampled <= pl.eval.peaks[j][0]);
            assert!(sampled > 0.999 * pl.eval.peaks[j][0], "{what} {name}");
        }
    }
}

#[test]
fn optimised_trajectories_beat_the_uniform_one_in_quick_mode() {
    let (p, plans) = quick_plans();
    let uniform = p.objective(&plans[0].eval);
    assert!(
        (uniform - 1.0).abs() < 1e-12,
        "normalised baseline: {uniform}"
    );
    for pl in &plans[1..] {
        let f = p.objective(&pl.eval);
        assert!(f < uniform, "{} seed {}: {f}", pl.optimizer.name(), pl.seed);
    }
}

#[test]
fn the_baseline_is_the_shortest_feasible_uniform_spline() {
    let p = Problem::new(Config::default()).unwrap();
    let b = &p.baseline;
    assert!(b.feasible());
    assert!(b.h.windows(2).all(|w| w[0] == w[1]));
    // One limit is active (to 1e-9), and 0.1 % faster breaks it.
    let tightest = b
        .peaks
        .iter()
        .enumerate()
        .flat_map(|(j, pk)| {
            let l = &p.config.limits;
            [
                pk[0] / l.velocity[j],
                pk[1] / l.acceleration[j],
                pk[2] / l.jerk[j],
            ]
        })
        .fold(0.0, f64::max);
    assert!(tightest > 1.0 - 1e-8 && tightest <= 1.0, "{tightest}");
    let faster: Vec<f64> = b.h.iter().map(|h| h * 0.999).collect();
    assert!(!p.evaluate(&faster).unwrap().feasible());
}

fn committed(name: &str) -> (Value, Csv, String) {
    let dir = data_dir();
    let json: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join(format!("trench_{name}.json"))).unwrap(),
    )
    .unwrap();
    let text = std::fs::read_to_string(dir.join(format!("trench_{name}.csv"))).unwrap();
    (json, parse_csv(&text).unwrap(), text)
}

fn limits_of(json: &Value) -> Limits {
    let l = &json["problem"]["limits"];
    let v = |k: &str| -> Vec<f64> {
        l[k].as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    Limits {
        velocity: v("velocity_rad_s"),
        acceleration: v("acceleration_rad_s2"),
        jerk: v("jerk_rad_s3"),
    }
}

#[test]
fn committed_tables_are_readable_and_within_their_limits() {
    for name in ["issa", "ssa", "uniform"] {
        let (json, csv, _) = committed(name);
        let cmd = json["command"].as_str().unwrap();
        assert!(
            cmd.starts_with("cargo run -p planner --release -- plan --optimizer ")
                && cmd.contains(&format!("planner/data/trench_{name}.csv")),
            "{cmd}"
        );
        assert_eq!(json["optimizer"], name);
        assert_eq!(
            json["csv"]["rows"].as_u64().unwrap() as usize,
            csv.rows.len()
        );
        assert!(csv.comments.iter().any(|c| c.contains(cmd)));
        let t_end = json["result"]["T_s"].as_f64().unwrap();
        assert_table_shape(&csv, t_end, 0.001, name);
        assert_rows_within(&csv, &limits_of(&json), name);
        assert_eq!(json["result"]["feasible"], true);
    }
}

/// The committed trajectories (made by a release build) come out of this build byte for byte:
/// the whole JSON summary and the whole CSV. (ISSA and uniform; SSA's file is made by the same
/// code, and a full SSA run would add two seconds to the suite.)
#[test]
fn committed_trajectories_are_reproduced_byte_for_byte() {
    let p = Problem::new(Config::default()).unwrap();
    for (name, o) in [("issa", Optimizer::Issa), ("uniform", Optimizer::Uniform)] {
        let (json, _, text) = committed(name);
        // The committed ISSA trench keeps the reading it was first made with (one Cauchy τ
        // per coordinate), so that the tables shipped in the joint-reference FMU stay valid.
        let settings = if o == Optimizer::Issa {
            assert!(json["command"]
                .as_str()
                .unwrap()
                .contains("--cauchy-tau per-coordinate"));
            assert_eq!(
                json["optimiser"]["settings"]["issa"]["cauchy_tau"],
                "per-coordinate"
            );
            Settings {
                issa: Issa::per_coordinate_tau(),
                ..Settings::default()
            }
        } else {
            Settings::default()
        };
        let pl = plan(&p, o, &settings, 1).unwrap();
        let command = json["command"].as_str().unwrap();
        let (fresh_csv, rows) = csv_text(&pl.eval.traj, 0.001, &csv_comments(&pl, command));
        assert!(
            fresh_csv == text,
            "{name}: the CSV differs from the committed one"
        );
        let path = json["csv"]["path"].as_str().unwrap();
        let fresh = summary(&p, &pl, command, Some((path, rows, 0.001)));
        let fresh = serde_json::to_string_pretty(&fresh).unwrap() + "\n";
        let committed_json =
            std::fs::read_to_string(data_dir().join(format!("trench_{name}.json"))).unwrap();
        assert!(
            fresh == committed_json,
            "{name}: the JSON summary differs from the committed one"
        );
    }
}

fn planner(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_planner"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn command_line_plan_and_compare() {
    let dir = temp_dir("cli");
    let (csv, json) = (dir.join("t.csv"), dir.join("t.json"));
    let out = planner(&[
        "plan",
        "--optimizer",
        "issa",
        "--seed",
        "9",
        "--population",
        "12",
        "--iterations",
        "3",
        "--vmax",
        "0.5,0.5,0.6",
        "--weights",
        "0.5,0.25,0.25",
        "--out-csv",
        csv.to_str().unwrap(),
        "--out-json",
        json.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(j["command"]
        .as_str()
        .unwrap()
        .contains("plan --optimizer issa --seed 9 --population 12"));
    assert_eq!(j["seed"], 9);
    assert_eq!(j["optimiser"]["settings"]["population"], 12);
    assert_eq!(j["problem"]["limits"]["velocity_rad_s"][2], 0.6);
    assert_eq!(j["problem"]["weights"]["time"], 0.5);
    let t = parse_csv(&std::fs::read_to_string(&csv).unwrap()).unwrap();
    assert_eq!(t.rows.len(), j["csv"]["rows"].as_u64().unwrap() as usize);

    let (cj, cm) = (dir.join("c.json"), dir.join("c.md"));
    let out = planner(&[
        "compare",
        "--seeds",
        "2",
        "--population",
        "12",
        "--iterations",
        "3",
        "--out-json",
        cj.to_str().unwrap(),
        "--out-md",
        cm.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let c: Value = serde_json::from_str(&std::fs::read_to_string(&cj).unwrap()).unwrap();
    assert_eq!(c["issa"].as_array().unwrap().len(), 2);
    assert_eq!(c["seeds"], serde_json::json!([1, 2]));
    assert!(std::fs::read_to_string(&cm).unwrap().contains("| T |"));

    for bad in [
        &["plan"][..],
        &["plan", "--optimizer", "pso"],
        &["plan", "--optimizer", "ssa", "--vmax", "1,2"],
        &["compare", "--seeds", "0"],
        &["compare", "--optimizer", "ssa"],
        &["frobnicate"],
    ] {
        let out = planner(bad);
        assert!(!out.status.success(), "{bad:?} succeeded");
        assert!(!out.stderr.is_empty());
    }
    let _ = std::fs::remove_dir_all(&dir);
}
