//! One planned trajectory: optimiser run, feasibility check, CSV samples and JSON summary.
//!
//! # CSV (for the reference FMU's table mode, `mode = 2`)
//!
//! ```text
//! # comment lines (what made the file, units)
//! time,boom,stick,bucket,boom_dot,stick_dot,bucket_dot,boom_ddot,…,bucket_dddot
//! 0.000000,0.5017…,…
//! ```
//!
//! One row per `dt` (1 ms by default) from 0, plus a last row at `T` (the last grid row is
//! dropped when it is within `dt/2` of `T`, so times increase strictly by at least `dt/2`).
//! Time in s with 6 decimals; everything else in Rust's shortest round-trip notation (scientific
//! below 1e-4), since the FMU differentiates the position column itself and rounded positions
//! would show up as noise in its jerk. Units: `<joint>` rad, `<joint>_dot` rad/s, `<joint>_ddot` rad/s², `<joint>_dddot`
//! rad/s³ (the exact derivatives of the spline, not finite differences).
//!
//! What `fmu-controller/src/reference.rs` reads: comment lines `#…` and blank lines are
//! skipped, the first other line is the header, the first column is time (strictly
//! increasing), and ONE data column is chosen by name (`table_column = "stick"`) or number; it
//! is scaled by `table_scale` and interpolated (natural cubic spline by default), and `r_dot`,
//! `r_ddot`, `r_dddot` are the interpolant's derivatives. It does not read derivative columns:
//! the `_dot`/`_ddot`/`_dddot` columns are there for checks and plots (a scenario may still
//! select one of them as a signal of its own). The natural spline's zero end acceleration
//! matches this trajectory's, and at 1 ms its derivatives agree closely with the exact ones.
//! Note that the FMU declares its outputs in m, m/s, …; for these columns they are rad, rad/s, ….

use crate::bspline::Piecewise;
use crate::problem::{Evaluation, Problem, JOINTS};
use crate::sparrow::{optimize, Counters, RunResult, Settings, Variant};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// The three cases of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Optimizer {
    /// The paper's improved sparrow search.
    Issa,
    /// Standard sparrow search.
    Ssa,
    /// Unoptimised: uniform intervals at the shortest feasible time.
    Uniform,
}

impl Optimizer {
    /// Parses `issa`, `ssa`, `uniform`.
    pub fn parse(s: &str) -> Result<Optimizer, String> {
        match s {
            "issa" => Ok(Optimizer::Issa),
            "ssa" => Ok(Optimizer::Ssa),
            "uniform" => Ok(Optimizer::Uniform),
            other => Err(format!(
                "optimizer '{other}' is not one of issa, ssa, uniform"
            )),
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Optimizer::Issa => "issa",
            Optimizer::Ssa => "ssa",
            Optimizer::Uniform => "uniform",
        }
    }
}

/// A planned trajectory.
#[derive(Debug, Clone)]
pub struct Plan {
    /// How it was made.
    pub optimizer: Optimizer,
    /// Seed (unused by `uniform`).
    pub seed: u64,
    /// Optimiser settings (unused by `uniform`).
    pub settings: Settings,
    /// The (feasible) trajectory and its measures.
    pub eval: Evaluation,
    /// The optimiser's own best fitness (before any repair); the baseline's for `uniform`.
    pub raw_fitness: f64,
    /// The uniform stretch applied to make the optimiser's best feasible (1 = none).
    pub repair_scale: f64,
    /// Fitness evaluations.
    pub evaluations: usize,
    /// Best fitness per iteration (empty for `uniform`).
    pub history: Vec<f64>,
    /// `(evaluations, best-so-far fitness)` at every improvement (empty for `uniform`).
    pub trace: Vec<(usize, f64)>,
    /// Operator counts (zero for `uniform` and for operators that are off).
    pub counters: Counters,
}

/// Plans with `optimizer`.
pub fn plan(
    problem: &Problem,
    optimizer: Optimizer,
    settings: &Settings,
    seed: u64,
) -> Result<Plan, String> {
    let variant = match optimizer {
        Optimizer::Uniform => {
            let eval = problem.baseline.clone();
            let raw = problem.objective(&eval);
            return Ok(Plan {
                optimizer,
                seed,
                settings: *settings,
                eval,
                raw_fitness: raw,
                repair_scale: 1.0,
                evaluations: 0,
                history: Vec::new(),
                trace: Vec::new(),
                counters: Counters::default(),
            });
        }
        Optimizer::Issa => Variant::Issa,
        Optimizer::Ssa => Variant::Ssa,
    };
    let d = problem.dim();
    let lo = vec![problem.config.h_min; d];
    let hi = vec![problem.config.h_max; d];
    let RunResult {
        best_x,
        best_f,
        evaluations,
        history,
        trace,
        counters,
        ..
    } = optimize(variant, settings, &lo, &hi, seed, |h| problem.fitness(h))?;
    let (eval, repair_scale) = problem.repair(problem.evaluate(&best_x)?)?;
    Ok(Plan {
        optimizer,
        seed,
        settings: *settings,
        eval,
        raw_fitness: best_f,
        repair_scale,
        evaluations,
        history,
        trace,
        counters,
    })
}

/// Sample times: `k·dt` for `k·dt < T − dt/2`, then `T`.
pub fn sample_times(duration: f64, dt: f64) -> Vec<f64> {
    let mut t = Vec::new();
    let mut k = 0u64;
    loop {
        let tk = k as f64 * dt;
        if tk >= duration - 0.5 * dt {
            break;
        }
        t.push(tk);
        k += 1;
    }
    t.push(duration);
    t
}

/// The comment lines the command writes at the top of a plan's CSV.
pub fn csv_comments(p: &Plan, command: &str) -> Vec<String> {
    vec![
        format!(
            "planner: seed-000 Table-2 trench, optimizer {}, seed {}",
            p.optimizer.name(),
            p.seed
        ),
        format!("made by: {command}"),
        "units: time s; <joint> rad; <joint>_dot rad/s; <joint>_ddot rad/s2; <joint>_dddot rad/s3"
            .to_owned(),
        format!("T = {} s; summary in the JSON of the same run", p.eval.f1),
    ]
}

/// The CSV text (see the module docs); `comments` are written first, each prefixed with `# `.
pub fn csv_text(traj: &Piecewise, dt: f64, comments: &[String]) -> (String, usize) {
    let mut out = String::new();
    for c in comments {
        let _ = writeln!(out, "# {c}");
    }
    out.push_str("time");
    for suffix in ["", "_dot", "_ddot", "_dddot"] {
        for j in JOINTS {
            let _ = write!(out, ",{j}{suffix}");
        }
    }
    out.push('\n');
    let times = sample_times(traj.duration(), dt);
    for &t in &times {
        let vals: Vec<[f64; 5]> = (0..traj.joints()).map(|j| traj.eval(j, t)).collect();
        let _ = write!(out, "{t:.6}");
        for order in 0..4 {
            for v in &vals {
                out.push(',');
                out.push_str(&number(v[order]));
            }
        }
        out.push('\n');
    }
    (out, times.len())
}

/// Shortest round-trip text of `x`: plain decimal for `|x| >= 1e-4` (and 0), scientific below
/// (so that 1e-16 is not written as 0.0000000000000001).
pub fn number(x: f64) -> String {
    let x = x + 0.0; // −0 → 0
    if x == 0.0 || x.abs() >= 1e-4 {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn per_joint(v: impl Fn(usize) -> f64) -> Value {
    let mut map = serde_json::Map::new();
    for (j, name) in JOINTS.iter().enumerate() {
        map.insert((*name).to_owned(), json!(v(j)));
    }
    Value::Object(map)
}

/// The measures of an evaluation as JSON (shared by the plan summary and the comparison).
pub fn measures(problem: &Problem, e: &Evaluation) -> Value {
    let l = &problem.config.limits;
    let terms = problem.terms(e);
    let kinds = [
        ("velocity_rad_s", &l.velocity, 0usize),
        ("acceleration_rad_s2", &l.acceleration, 1),
        ("jerk_rad_s3", &l.jerk, 2),
    ];
    let mut peaks = serde_json::Map::new();
    let mut margins = serde_json::Map::new();
    let mut rel = serde_json::Map::new();
    for (name, lim, i) in kinds {
        peaks.insert(name.into(), per_joint(|j| e.peaks[j][i]));
        margins.insert(name.into(), per_joint(|j| lim[j] - e.peaks[j][i]));
        rel.insert(name.into(), per_joint(|j| 1.0 - e.peaks[j][i] / lim[j]));
    }
    json!({
        "T_s": e.f1,
        "F1_s": e.f1,
        "F2_rad_s2": e.f2,
        "F3_rad_s3": e.f3,
        "objective": terms[0] + terms[1] + terms[2],
        "objective_terms": { "time": terms[0], "energy": terms[1], "smoothness": terms[2] },
        "intervals_s": e.h,
        "key_times_s": e.traj.times,
        "peaks": peaks,
        "margins": margins,
        "relative_margins": rel,
        "feasible": e.feasible(),
    })
}

/// The problem definition as JSON (limits, weights, penalty, bounds, key points).
pub fn problem_json(problem: &Problem) -> Value {
    let c = &problem.config;
    json!({
        "joints": JOINTS,
        "key_points_rad": c.key_points,
        "key_points_source": "Table 2 joint angles (deg -> rad); the (x, y, z, xi) columns are not used (docs/modeling.md, seed 000: Table 2 angles and the link lengths)",
        "limits": {
            "velocity_rad_s": c.limits.velocity,
            "acceleration_rad_s2": c.limits.acceleration,
            "jerk_rad_s3": c.limits.jerk,
        },
        "weights": c.weights,
        "penalty": c.penalty,
        "h_bounds_s": [c.h_min, c.h_max],
        "degree": crate::bspline::DEGREE,
        "knot_vector": "clamped: key time 0 six times, interior key times once each, T six times",
        "baseline_uniform": {
            "T_s": problem.baseline.f1,
            "F1_s": problem.baseline.f1,
            "F2_rad_s2": problem.baseline.f2,
            "F3_rad_s3": problem.baseline.f3,
        },
    })
}

/// The JSON summary of a plan; `command` is what made it, `csv` the CSV's path and row count.
pub fn summary(
    problem: &Problem,
    p: &Plan,
    command: &str,
    csv: Option<(&str, usize, f64)>,
) -> Value {
    let s = &p.settings;
    let optimiser = match p.optimizer {
        Optimizer::Uniform => json!({
            "name": "uniform",
            "description": "equal intervals, stretched to the shortest time that meets every limit",
        }),
        _ => json!({
            "name": p.optimizer.name(),
            "seed": p.seed,
            "settings": s,
            "evaluations": p.evaluations,
            "best_fitness": p.raw_fitness,
            "history": p.history,
            "trace_evaluations_best": p.trace,
            "counters": p.counters,
            "repair_scale": p.repair_scale,
        }),
    };
    let mut v = json!({
        "command": command,
        "optimizer": p.optimizer.name(),
        "seed": p.seed,
        "optimiser": optimiser,
        "problem": problem_json(problem),
        "knot_vector_s": crate::bspline::knot_vector(&p.eval.traj.times),
        "result": measures(problem, &p.eval),
    });
    if let Some((path, rows, dt)) = csv {
        v["csv"] = json!({
            "path": path,
            "rows": rows,
            "dt_s": dt,
            "columns": csv_columns(),
            "units": {"time": "s", "<joint>": "rad", "<joint>_dot": "rad/s", "<joint>_ddot": "rad/s2", "<joint>_dddot": "rad/s3"},
            "reference_fmu": "mode = 2, table_file = <this file>, table_column = boom | stick | bucket; derivative columns are not read by the FMU",
        });
    }
    v
}

/// The CSV header's column names.
pub fn csv_columns() -> Vec<String> {
    let mut c = vec!["time".to_owned()];
    for suffix in ["", "_dot", "_ddot", "_dddot"] {
        for j in JOINTS {
            c.push(format!("{j}{suffix}"));
        }
    }
    c
}
