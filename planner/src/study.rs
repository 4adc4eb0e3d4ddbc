//! The studies of issue 22: SSA, ISSA and random search against the reference optimum, per
//! iteration and per evaluation, over seeds; a budget sweep with rank tests at equal
//! iterations and at equal evaluations; the operator readings and the ablation.
//!
//! # Gap
//!
//! `gap = 100 (f − f*) / f*` (%), `f` the best penalised fitness a run has found, `f*` the
//! reference optimum of the same weighting ([`crate::reference`], committed in
//! `data/reference_optima.json`). It is ≥ 0 up to the reference's own accuracy.
//!
//! The best-so-far fitness counts every point evaluated (the usual anytime convention of
//! optimiser benchmarks), read from the run's trace, at the end of each iteration or after
//! any number of evaluations. It can be below the fitness of the point the algorithm returns:
//! in SSA an alerter's move replaces the position an individual got as producer or scrounger
//! in the same iteration before the memory update, so a better point can be evaluated and
//! dropped. The final trajectory time `T` is that of the returned point.
//!
//! # Equal iterations, equal evaluations
//!
//! * *Equal iterations*: both run with the same population and iterations (the paper's
//!   comparison). ISSA then spends more evaluations: `2n` at the start (opposition) and about
//!   `0.35 n` per iteration (mutation).
//! * *Equal evaluations*, two ways: (a) *truncated*: each run's best after SSA's evaluation
//!   count `E = n + iter (n + 0.2 n)`, read from the run's best-so-far trace (the same as
//!   stopping it there: nothing after `E` affects the first `E` evaluations); (b) *matched*:
//!   ISSA re-run with fewer iterations, `k = ⌊(E − 2n) / (1.55 n)⌋`, so that its adaptive
//!   schedule completes within about `E`, and read at `E` too (or at its end if earlier).
//!
//! # Random search
//!
//! `n` uniform points per "iteration" (so iteration `t` has seen `n (t + 1)` points); against
//! evaluations it is the natural baseline.
//!
//! # Runs in parallel
//!
//! The runs are independent and each is deterministic; they are spread over `threads` worker
//! threads (std only) and collected by index, so the results do not depend on the thread count.

use crate::plan::problem_json;
use crate::problem::{Config, Problem, Weights};
use crate::sparrow::{best_at, optimize, Counters, Issa, Settings, Variant};
use crate::stats::{mann_whitney_less, mean, median, quantile};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// The paper's single-pair claim: ISSA's time −9.1 % against SSA's.
pub const PAPER_T_CHANGE_PCT: f64 = -9.1;

/// The two weightings of the studies: the project's default and the time-dominant one.
pub fn weightings() -> Vec<(&'static str, Weights)> {
    vec![
        ("default", Weights::default()),
        (
            "time-dominant",
            Weights {
                time: 1.0,
                energy: 0.0,
                smoothness: 0.0,
            },
        ),
    ]
}

/// The problem of a weighting (default limits, penalty and box).
pub fn problem_of(w: Weights) -> Problem {
    Problem::new(Config {
        weights: w,
        ..Config::default()
    })
    .expect("the default problem is valid")
}

/// One optimiser run reduced to what the studies need.
#[derive(Debug, Clone, PartialEq)]
pub struct Rec {
    /// Seed.
    pub seed: u64,
    /// Best fitness of every point evaluated (the last value of the trace).
    pub best_f: f64,
    /// The fitness of the point the algorithm returns (its best memory; can be above
    /// `best_f` when an alerter's move overwrote a better producer/scrounger position before
    /// the memory update).
    pub returned_f: f64,
    /// Evaluations.
    pub evaluations: usize,
    /// Best-so-far fitness (every point evaluated) at the end of the initialisation and of
    /// each iteration.
    pub history: Vec<f64>,
    /// Best-so-far trace `(evaluations, fitness)`.
    pub trace: Vec<(usize, f64)>,
    /// Operator counts.
    pub counters: Counters,
    /// T of the final best, made feasible (s).
    pub t: f64,
}

/// One job: algorithm, settings, seed.
pub type Job = (Variant, Settings, u64);

/// Runs `jobs` on `problem` over `threads` threads; results in job order.
pub fn run_jobs(problem: &Problem, jobs: &[Job], threads: usize) -> Result<Vec<Rec>, String> {
    let d = problem.dim();
    let lo = vec![problem.config.h_min; d];
    let hi = vec![problem.config.h_max; d];
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Result<Rec, String>>>> = Mutex::new(vec![None; jobs.len()]);
    let work = || loop {
        let k = next.fetch_add(1, Ordering::SeqCst);
        if k >= jobs.len() {
            break;
        }
        let (v, s, seed) = jobs[k];
        let r = optimize(v, &s, &lo, &hi, seed, |h| problem.fitness(h)).and_then(|r| {
            let (e, _) = problem.repair(problem.evaluate(&r.best_x)?)?;
            let history = r
                .evaluations_at
                .iter()
                .map(|&e| best_at(&r.trace, e))
                .collect();
            Ok(Rec {
                seed,
                best_f: best_at(&r.trace, r.evaluations),
                returned_f: r.best_f,
                evaluations: r.evaluations,
                history,
                trace: r.trace,
                counters: r.counters,
                t: e.f1,
            })
        });
        out.lock().unwrap()[k] = Some(r);
    };
    std::thread::scope(|sc| {
        for _ in 1..threads.max(1) {
            sc.spawn(work);
        }
        work();
    });
    out.into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}

/// The gap (%) of fitness `f` to `f_star`.
pub fn gap(f: f64, f_star: f64) -> f64 {
    100.0 * (f - f_star) / f_star
}

/// Mean, p10, p50, p90 of `v`.
pub fn summary4(v: &[f64]) -> [f64; 4] {
    [
        mean(v),
        quantile(v, 0.1),
        quantile(v, 0.5),
        quantile(v, 0.9),
    ]
}

/// f* of a weighting from the committed reference file.
pub fn f_star_of(reference: &Value, weighting: &str) -> Result<f64, String> {
    reference["weightings"]
        .as_array()
        .and_then(|a| a.iter().find(|w| w["name"] == weighting))
        .and_then(|w| w["optimum"]["f_star"].as_f64())
        .ok_or_else(|| format!("no f_star for weighting '{weighting}' in the reference file"))
}

fn seeds(count: usize) -> Vec<u64> {
    (1..=count as u64).collect()
}

/// Three significant digits, plain decimal from 1e-3 up, scientific below (markdown tables).
fn sig3(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a == 0.0 {
        "0".into()
    } else if a >= 100.0 {
        format!("{x:.0}")
    } else if a >= 1e-3 {
        let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.2e}")
    }
}

fn short(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.3e}")
    } else {
        String::new()
    }
}

/// The evaluation grid of the convergence curves: 200, 400, 800, …, 16 000.
pub fn evaluation_grid() -> Vec<usize> {
    let mut g = vec![200];
    g.extend((1..=40).map(|k| 400 * k));
    g
}

/// Convergence study: SSA, ISSA and random search at the paper's budget, `count` seeds, both
/// weightings. Returns (JSON summary, iterations CSV, evaluations CSV, markdown).
pub fn convergence(
    reference: &Value,
    count: usize,
    threads: usize,
    command: &str,
) -> Result<(Value, String, String, String), String> {
    let s = Settings::default();
    let grid = evaluation_grid();
    let rand_iters = grid[grid.len() - 1] / s.population - 1;
    let mut csv_it = String::from("weighting,algorithm,seed");
    for t in 0..=s.iterations {
        let _ = write!(csv_it, ",it{t}");
    }
    csv_it.push('\n');
    let mut csv_ev = String::from("weighting,algorithm,seed");
    for e in &grid {
        let _ = write!(csv_ev, ",e{e}");
    }
    csv_ev.push('\n');
    let mut md = format!(
        "# Convergence: gap to the reference optimum, SSA / ISSA / random search\n\nMade by `{command}`.\n\n\
         Population {}, {} iterations (random search: {} points per iteration, {} evaluations), seeds 1..{count}. \
         Gap = 100 (f − f*)/f* % of the best fitness so far; mean [p10, p90] over seeds. \
         Per-seed curves: `convergence_iterations.csv`, `convergence_evaluations.csv`; plots: \
         `convergence_<weighting>.png` (`planner/scripts/plot_convergence.py`).\n",
        s.population,
        s.iterations,
        s.population,
        s.population * (rand_iters + 1)
    );
    let mut wj = Vec::new();
    for (wname, w) in weightings() {
        let problem = problem_of(w);
        let f_star = f_star_of(reference, wname)?;
        let algos: [(&str, Variant, Settings); 3] = [
            ("ssa", Variant::Ssa, s),
            ("issa", Variant::Issa, s),
            (
                "random",
                Variant::Random,
                Settings {
                    iterations: rand_iters,
                    ..s
                },
            ),
        ];
        let mut jobs = Vec::new();
        for (_, v, st) in &algos {
            for seed in seeds(count) {
                jobs.push((*v, *st, seed));
            }
        }
        let recs = run_jobs(&problem, &jobs, threads)?;
        let mut aj = serde_json::Map::new();
        let _ = write!(
            md,
            "\n## {wname} weighting ({:?}), f* = {f_star:.9}\n\n",
            (w.time, w.energy, w.smoothness)
        );
        let its = [0usize, 1, 3, 5, 10, 20, 30, 40, 50];
        let evs = [200usize, 1200, 2000, 4000, 8000, 12000, 16000];
        let mut t_it = String::from("| iteration |");
        for t in its {
            let _ = write!(t_it, " {t} |");
        }
        t_it.push_str("\n|---|");
        t_it.push_str(&"---|".repeat(its.len()));
        t_it.push('\n');
        let mut t_ev = String::from("| evaluations |");
        for e in evs {
            let _ = write!(t_ev, " {e} |");
        }
        t_ev.push_str("\n|---|");
        t_ev.push_str(&"---|".repeat(evs.len()));
        t_ev.push('\n');
        for (a, (aname, _, st)) in algos.iter().enumerate() {
            let rs = &recs[a * count..(a + 1) * count];
            let per_it: Vec<Vec<f64>> = (0..=s.iterations)
                .map(|t| rs.iter().map(|r| gap(r.history[t], f_star)).collect())
                .collect();
            let per_ev: Vec<Vec<f64>> = grid
                .iter()
                .map(|&e| {
                    rs.iter()
                        .filter(|r| r.evaluations >= e)
                        .map(|r| gap(best_at(&r.trace, e), f_star))
                        .collect()
                })
                .collect();
            for r in rs {
                let _ = write!(csv_it, "{wname},{aname},{}", r.seed);
                for t in 0..=s.iterations {
                    let _ = write!(csv_it, ",{}", short(gap(r.history[t], f_star)));
                }
                csv_it.push('\n');
                let _ = write!(csv_ev, "{wname},{aname},{}", r.seed);
                for &e in &grid {
                    let g = if r.evaluations >= e {
                        gap(best_at(&r.trace, e), f_star)
                    } else {
                        f64::NAN
                    };
                    let _ = write!(csv_ev, ",{}", short(g));
                }
                csv_ev.push('\n');
            }
            let mut counters = Counters::default();
            for r in rs {
                counters.add(&r.counters);
            }
            let finals: Vec<f64> = rs.iter().map(|r| gap(r.best_f, f_star)).collect();
            let cell = |v: &[f64]| {
                if v.len() == rs.len() {
                    let q = summary4(v);
                    format!("{} [{}, {}]", sig3(q[0]), sig3(q[1]), sig3(q[3]))
                } else {
                    "–".into()
                }
            };
            let _ = write!(t_it, "| {aname} |");
            for t in its {
                let _ = write!(t_it, " {} |", cell(&per_it[t]));
            }
            t_it.push('\n');
            let _ = write!(t_ev, "| {aname} |");
            for e in evs {
                let k = grid.iter().position(|&g| g == e).unwrap();
                let _ = write!(t_ev, " {} |", cell(&per_ev[k]));
            }
            t_ev.push('\n');
            aj.insert(
                (*aname).into(),
                json!({
                    "settings": st,
                    "evaluations": rs.iter().map(|r| r.evaluations).collect::<Vec<_>>(),
                    "final_gap_pct": summary4(&finals),
                    "final_T_s": rs.iter().map(|r| r.t).collect::<Vec<_>>(),
                    "per_iteration_gap_pct_mean_p10_p50_p90": per_it.iter().map(|v| summary4(v)).collect::<Vec<_>>(),
                    "per_evaluation_gap_pct_mean_p10_p50_p90": per_ev.iter().map(|v| if v.len() == rs.len() { Value::from(summary4(v).to_vec()) } else { Value::Null }).collect::<Vec<_>>(),
                    "counters_summed_over_seeds": counters,
                    "runs_returning_a_point_worse_than_their_best_so_far": rs.iter().filter(|r| r.returned_f > r.best_f).count(),
                }),
            );
        }
        let _ = write!(md, "Against iterations:\n\n{t_it}\nAgainst evaluations (– where a method has stopped):\n\n{t_ev}");
        wj.push(json!({"name": wname, "weights": w, "f_star": f_star, "algorithms": aj}));
    }
    let v = json!({
        "command": command,
        "seeds": seeds(count),
        "evaluation_grid": grid,
        "gap": "100 (f - f*)/f* in %, f the best fitness so far",
        "statistics": "mean, p10, p50, p90 over seeds (linear interpolation)",
        "random_search": "n uniform points per iteration; iteration t has seen n (t + 1) points",
        "weightings": wj,
    });
    Ok((v, csv_it, csv_ev, md))
}

/// One-sided p-values `(p ISSA lower, p ISSA higher)` of the Mann–Whitney U test.
fn p_both(x: &[f64], y: &[f64]) -> (f64, f64) {
    (
        mann_whitney_less(x, y).p_less,
        mann_whitney_less(y, x).p_less,
    )
}

/// Fraction of the `x × y` pairs with `x/y − 1 ≤ pct/100` (`pct < 0`) or `≥` (`pct > 0`).
pub fn pair_odds(x: &[f64], y: &[f64], pct: f64) -> f64 {
    let mut k = 0usize;
    for a in x {
        for b in y {
            let c = 100.0 * (a / b - 1.0);
            if (pct < 0.0 && c <= pct) || (pct > 0.0 && c >= pct) {
                k += 1;
            }
        }
    }
    k as f64 / (x.len() * y.len()) as f64
}

/// Matched iterations: ISSA's iterations that fit SSA's evaluation count.
pub fn matched_iterations(s: &Settings) -> usize {
    let n = s.population as f64;
    let e = s.ssa_evaluations() as f64;
    (((e - 2.0 * n) / (1.55 * n)).floor() as usize).max(1)
}

/// The budget sweep: populations × iterations, SSA / ISSA / ISSA at matched iterations, both
/// weightings. Returns (JSON, per-run CSV, markdown).
pub fn sweep(
    reference: &Value,
    pops: &[usize],
    iters: &[usize],
    count: usize,
    threads: usize,
    command: &str,
) -> Result<(Value, String, String), String> {
    let mut csv = String::from(
        "weighting,population,iterations,algorithm,run_iterations,seed,evaluations,gap_pct,gap_at_ssa_evaluations_pct,T_s\n",
    );
    let mut md = format!(
        "# Budget sweep: ISSA vs SSA at equal iterations and at equal evaluations\n\nMade by `{command}`.\n\n\
         Seeds 1..{count} per cell. Gap = 100 (f − f*)/f* %, median over seeds. p = one-sided Mann–Whitney U \
         (normal approximation with tie correction when there are ties), \"ISSA lower\" / \"ISSA higher\", on the best \
         fitness. Equal evaluations: (trunc.) ISSA's best after SSA's evaluation count; (matched) ISSA run with \
         the iterations that fit SSA's evaluations, read at the same count. ΔT = ISSA/SSA − 1 of the final \
         trajectory time at equal iterations (mean of T, median of T); odds = fraction of the {count}×{count} \
         ISSA/SSA pairs with ΔT ≤ {PAPER_T_CHANGE_PCT} % (the paper's single pair) and with ΔT ≥ +9.1 %.\n"
    );
    let mut wj = Vec::new();
    for (wname, w) in weightings() {
        let problem = problem_of(w);
        let f_star = f_star_of(reference, wname)?;
        let mut jobs = Vec::new();
        let mut cells = Vec::new();
        for &n in pops {
            for &it in iters {
                let s = Settings {
                    population: n,
                    iterations: it,
                    ..Settings::default()
                };
                let sm = Settings {
                    iterations: matched_iterations(&s),
                    ..s
                };
                cells.push((s, sm));
                for (v, st) in [(Variant::Ssa, s), (Variant::Issa, s), (Variant::Issa, sm)] {
                    for seed in seeds(count) {
                        jobs.push((v, st, seed));
                    }
                }
            }
        }
        let recs = run_jobs(&problem, &jobs, threads)?;
        let _ = write!(
            md,
            "\n## {wname} weighting ({:?}), f* = {f_star:.9}\n\n\
             | pop × iter | SSA evals | SSA gap | ISSA gap | p lower / higher (equal iter.) | ISSA gap (trunc.) | p lower / higher (trunc.) | ISSA iter. (matched) | gap (matched) | p lower / higher (matched) | ΔT mean / median | odds ΔT ≤ −9.1 % / ≥ +9.1 % |\n\
             |---|---|---|---|---|---|---|---|---|---|---|---|\n",
            (w.time, w.energy, w.smoothness)
        );
        let mut cj = Vec::new();
        for (c, (s, sm)) in cells.iter().enumerate() {
            let base = c * 3 * count;
            let ssa = &recs[base..base + count];
            let issa = &recs[base + count..base + 2 * count];
            let issm = &recs[base + 2 * count..base + 3 * count];
            let e = s.ssa_evaluations();
            let g = |r: &Rec| gap(r.best_f, f_star);
            let gt = |r: &Rec| gap(best_at(&r.trace, e), f_star);
            let g_ssa: Vec<f64> = ssa.iter().map(g).collect();
            let g_issa: Vec<f64> = issa.iter().map(g).collect();
            let g_trunc: Vec<f64> = issa.iter().map(gt).collect();
            let g_match: Vec<f64> = issm.iter().map(gt).collect();
            let t_ssa: Vec<f64> = ssa.iter().map(|r| r.t).collect();
            let t_issa: Vec<f64> = issa.iter().map(|r| r.t).collect();
            let p_it = p_both(&g_issa, &g_ssa);
            let p_tr = p_both(&g_trunc, &g_ssa);
            let p_ma = p_both(&g_match, &g_ssa);
            let dt_mean = 100.0 * (mean(&t_issa) / mean(&t_ssa) - 1.0);
            let dt_med = 100.0 * (median(&t_issa) / median(&t_ssa) - 1.0);
            let odds_lo = pair_odds(&t_issa, &t_ssa, PAPER_T_CHANGE_PCT);
            let odds_hi = pair_odds(&t_issa, &t_ssa, -PAPER_T_CHANGE_PCT);
            let _ = writeln!(
                md,
                "| {}×{} | {e} | {} | {} | {:.3} / {:.3} | {} | {:.3} / {:.3} | {} | {} | {:.3} / {:.3} | {:+.2} % / {:+.2} % | {:.3} / {:.3} |",
                s.population,
                s.iterations,
                sig3(median(&g_ssa)),
                sig3(median(&g_issa)),
                p_it.0,
                p_it.1,
                sig3(median(&g_trunc)),
                p_tr.0,
                p_tr.1,
                sm.iterations,
                sig3(median(&g_match)),
                p_ma.0,
                p_ma.1,
                dt_mean,
                dt_med,
                odds_lo,
                odds_hi
            );
            for (name, rs, st) in [
                ("ssa", ssa, s),
                ("issa", issa, s),
                ("issa-matched", issm, sm),
            ] {
                for r in rs {
                    let _ = writeln!(
                        csv,
                        "{wname},{},{},{name},{},{},{},{},{},{:.9}",
                        s.population,
                        s.iterations,
                        st.iterations,
                        r.seed,
                        r.evaluations,
                        short(g(r)),
                        short(gt(r)),
                        r.t
                    );
                }
            }
            cj.push(json!({
                "population": s.population,
                "iterations": s.iterations,
                "ssa_evaluations": e,
                "issa_mean_evaluations": mean(&issa.iter().map(|r| r.evaluations as f64).collect::<Vec<_>>()),
                "matched_iterations": sm.iterations,
                "issa_matched_mean_evaluations": mean(&issm.iter().map(|r| r.evaluations as f64).collect::<Vec<_>>()),
                "median_gap_pct": {"ssa": median(&g_ssa), "issa": median(&g_issa), "issa_truncated": median(&g_trunc), "issa_matched": median(&g_match)},
                "equal_iterations": {"p_issa_lower": p_it.0, "p_issa_higher": p_it.1},
                "equal_evaluations_truncated": {"p_issa_lower": p_tr.0, "p_issa_higher": p_tr.1},
                "equal_evaluations_matched": {"p_issa_lower": p_ma.0, "p_issa_higher": p_ma.1},
                "T_s_median": {"ssa": median(&t_ssa), "issa": median(&t_issa)},
                "T_change_pct": {"of_means": dt_mean, "of_medians": dt_med},
                "pair_odds": {"T_change_le_minus_9.1_pct": odds_lo, "T_change_ge_plus_9.1_pct": odds_hi},
            }));
        }
        wj.push(json!({"name": wname, "weights": w, "f_star": f_star, "cells": cj}));
    }
    let v = json!({
        "command": command,
        "seeds": seeds(count),
        "populations": pops,
        "iterations": iters,
        "per_run_csv": "sweep_runs.csv",
        "weightings": wj,
    });
    Ok((v, csv, md))
}

/// A named algorithm of the readings and ablation tables.
#[derive(Debug, Clone)]
pub struct Named {
    /// Label.
    pub label: &'static str,
    /// Algorithm.
    pub variant: Variant,
    /// ISSA components and readings (ignored by SSA).
    pub issa: Issa,
}

/// The operator readings: ISSA with its defaults and each alternative reading alone.
pub fn readings_set() -> Vec<Named> {
    let d = Issa::default();
    vec![
        Named {
            label: "SSA",
            variant: Variant::Ssa,
            issa: d,
        },
        Named {
            label: "ISSA (defaults: single tau, tent over the box, opposition clamped)",
            variant: Variant::Issa,
            issa: d,
        },
        Named {
            label: "ISSA, Cauchy tau per coordinate",
            variant: Variant::Issa,
            issa: Issa {
                cauchy_tau: crate::sparrow::CauchyTau::PerCoordinate,
                ..d
            },
        },
        Named {
            label: "ISSA, tent over the population's range",
            variant: Variant::Issa,
            issa: Issa {
                tent_range: crate::sparrow::TentRange::Population,
                ..d
            },
        },
        Named {
            label: "ISSA, opposition reflected",
            variant: Variant::Issa,
            issa: Issa {
                opposition_bounds: crate::sparrow::OppositionBounds::Reflect,
                ..d
            },
        },
        Named {
            label: "ISSA, opposition redrawn",
            variant: Variant::Issa,
            issa: Issa {
                opposition_bounds: crate::sparrow::OppositionBounds::Resample,
                ..d
            },
        },
    ]
}

/// The ablation: SSA, each ISSA component alone on SSA, all of them (ISSA).
pub fn ablation_set() -> Vec<Named> {
    let none = Issa::none();
    vec![
        Named {
            label: "SSA",
            variant: Variant::Ssa,
            issa: none,
        },
        Named {
            label: "SSA (ISSA code, no component; another random stream)",
            variant: Variant::Issa,
            issa: none,
        },
        Named {
            label: "SSA + chaotic start",
            variant: Variant::Issa,
            issa: Issa {
                chaotic_init: true,
                ..none
            },
        },
        Named {
            label: "SSA + opposition",
            variant: Variant::Issa,
            issa: Issa {
                opposition: true,
                ..none
            },
        },
        Named {
            label: "SSA + tent and Cauchy",
            variant: Variant::Issa,
            issa: Issa {
                mutation: true,
                ..none
            },
        },
        Named {
            label: "SSA + adaptive share",
            variant: Variant::Issa,
            issa: Issa {
                adaptive_share: true,
                ..none
            },
        },
        Named {
            label: "ISSA (all four)",
            variant: Variant::Issa,
            issa: Issa::default(),
        },
    ]
}

/// A table of algorithms (the first is the SSA reference) at budgets `(n, iterations)`, both
/// weightings: gaps at equal iterations and at SSA's evaluation count, rank tests against the
/// first row, operator counters. Returns (JSON, markdown).
pub fn variants_table(
    title: &str,
    set: &[Named],
    reference: &Value,
    budgets: &[(usize, usize)],
    count: usize,
    threads: usize,
    command: &str,
) -> Result<(Value, String), String> {
    let mut md = format!(
        "# {title}\n\nMade by `{command}`.\n\nSeeds 1..{count}. Gap = 100 (f − f*)/f* %, median [p10, p90] over seeds. \
         \"equal evals\" = each run's best after SSA's evaluation count; p = one-sided Mann–Whitney U against the SSA row \
         at equal evaluations (\"lower\" / \"higher\"). Counters summed over seeds: applied / accepted / new global best \
         (opposition and chaotic start: points made / kept among the initial n / initial best).\n"
    );
    let mut out = Vec::new();
    for (wname, w) in weightings() {
        let problem = problem_of(w);
        let f_star = f_star_of(reference, wname)?;
        for &(n, it) in budgets {
            let base = Settings {
                population: n,
                iterations: it,
                ..Settings::default()
            };
            let e = base.ssa_evaluations();
            let mut jobs = Vec::new();
            for a in set {
                for seed in seeds(count) {
                    jobs.push((
                        a.variant,
                        Settings {
                            issa: a.issa,
                            ..base
                        },
                        seed,
                    ));
                }
            }
            let recs = run_jobs(&problem, &jobs, threads)?;
            let _ = write!(
                md,
                "\n## {wname} weighting, {n} × {it} (SSA: {e} evaluations), f* = {f_star:.9}\n\n\
                 | algorithm | evaluations (mean) | gap, equal iter. | gap, equal evals | p lower / higher (equal evals) | median T (s) | Cauchy | tent | opposition (out of box) | chaotic | adaptive (switched) |\n\
                 |---|---|---|---|---|---|---|---|---|---|---|\n"
            );
            let g_ref: Vec<f64> = recs[..count]
                .iter()
                .map(|r| gap(best_at(&r.trace, e), f_star))
                .collect();
            let mut rows = Vec::new();
            for (a, named) in set.iter().enumerate() {
                let rs = &recs[a * count..(a + 1) * count];
                let g_it: Vec<f64> = rs.iter().map(|r| gap(r.best_f, f_star)).collect();
                let g_ev: Vec<f64> = rs
                    .iter()
                    .map(|r| gap(best_at(&r.trace, e), f_star))
                    .collect();
                let p = p_both(&g_ev, &g_ref);
                let mut c = Counters::default();
                for r in rs {
                    c.add(&r.counters);
                }
                let ev = mean(&rs.iter().map(|r| r.evaluations as f64).collect::<Vec<_>>());
                let tm = median(&rs.iter().map(|r| r.t).collect::<Vec<_>>());
                let q = |v: &[f64]| {
                    format!(
                        "{} [{}, {}]",
                        sig3(median(v)),
                        sig3(quantile(v, 0.1)),
                        sig3(quantile(v, 0.9))
                    )
                };
                let oc = |o: &crate::sparrow::OperatorCount| {
                    format!("{} / {} / {}", o.applied, o.accepted, o.new_best)
                };
                let _ = writeln!(
                    md,
                    "| {} | {ev:.0} | {} | {} | {} | {tm:.4} | {} | {} | {} ({}) | {} | {} |",
                    named.label,
                    q(&g_it),
                    q(&g_ev),
                    if a == 0 {
                        "–".to_string()
                    } else {
                        format!("{:.3} / {:.3}", p.0, p.1)
                    },
                    oc(&c.cauchy),
                    oc(&c.tent),
                    oc(&c.opposition),
                    c.opposition_out_of_box,
                    oc(&c.chaotic_init),
                    oc(&c.adaptive_switched),
                );
                rows.push(json!({
                    "label": named.label,
                    "variant": named.variant,
                    "issa": named.issa,
                    "mean_evaluations": ev,
                    "gap_pct_equal_iterations_p10_p50_p90": [quantile(&g_it, 0.1), median(&g_it), quantile(&g_it, 0.9)],
                    "gap_pct_equal_evaluations_p10_p50_p90": [quantile(&g_ev, 0.1), median(&g_ev), quantile(&g_ev, 0.9)],
                    "vs_first_row_equal_evaluations": {"p_lower": p.0, "p_higher": p.1},
                    "median_T_s": tm,
                    "counters_summed_over_seeds": c,
                    "final_gap_pct_per_seed": g_it.iter().map(|&x| short(x)).collect::<Vec<_>>(),
                }));
            }
            out.push(json!({
                "weighting": wname, "weights": w, "f_star": f_star,
                "population": n, "iterations": it, "ssa_evaluations": e, "rows": rows,
            }));
        }
    }
    Ok((
        json!({"command": command, "seeds": seeds(count), "tables": out}),
        md,
    ))
}

/// The reference optima of both weightings. Returns (JSON, markdown).
pub fn reference_study(
    count: usize,
    seed: u64,
    threads: usize,
    command: &str,
) -> Result<(Value, String), String> {
    let o = crate::reference::NmOptions::default();
    let mut wj = Vec::new();
    let mut md = format!(
        "# Reference optima (multi-start Nelder–Mead, scale-optimal form)\n\nMade by `{command}`.\n\n\
         Method: `planner/src/reference.rs` (for each shape of the intervals the best uniform time scale is solved \
         exactly, limits and box included; Nelder–Mead over the shapes, with restarts). {count} starts: the uniform \
         shape and {} log-uniform random ones (seed {seed}). Cross-check: plain Nelder–Mead on the penalised fitness \
         from the same starts.\n",
        count - 1
    );
    let ws = weightings();
    let results: Vec<Value> = {
        let next = AtomicUsize::new(0);
        let out: Mutex<Vec<Option<Value>>> = Mutex::new(vec![None; ws.len()]);
        let work = || loop {
            let k = next.fetch_add(1, Ordering::SeqCst);
            if k >= ws.len() {
                break;
            }
            let p = problem_of(ws[k].1);
            let r = crate::reference::reference(&p, count, seed, &o);
            out.lock().unwrap()[k] = Some(crate::reference::reference_json(&p, &r, seed));
        };
        std::thread::scope(|sc| {
            for _ in 1..threads.clamp(1, ws.len()) {
                sc.spawn(work);
            }
            work();
        });
        out.into_inner()
            .unwrap()
            .into_iter()
            .map(|v| v.unwrap())
            .collect()
    };
    for ((wname, w), opt) in ws.iter().zip(results) {
        let p = problem_of(*w);
        let _ = write!(
            md,
            "\n## {wname} weighting (time, energy, smoothness) = ({}, {}, {})\n\n\
             * f* = {:.10} (objective {:.10}), T* = {:.6} s, intervals {} s\n\
             * limits at their bound: {}; box bound active: {}\n\
             * {} of {} starts within 1e-9 of f* ({} within 1e-6); worst start {:.6}\n\
             * plain Nelder–Mead on the penalised fitness: best {:.10}, {} of {} starts within 1e-6 of f*, {} within 1e-3; median {:.6}\n\
             * best uniform spline (equal intervals, best time scale): T = {:.4} s, objective {:.6} (the baseline, at the shortest feasible time, scores {:.6})\n",
            w.time,
            w.energy,
            w.smoothness,
            opt["f_star"].as_f64().unwrap_or(f64::NAN),
            opt["objective"].as_f64().unwrap_or(f64::NAN),
            opt["T_s"].as_f64().unwrap_or(f64::NAN),
            opt["intervals_s"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| format!("{:.4}", x.as_f64().unwrap_or(f64::NAN)))
                .collect::<Vec<_>>()
                .join(", "),
            {
                let a = opt["active_limits"].as_array().unwrap();
                if a.is_empty() {
                    "none".to_string()
                } else {
                    a.iter().map(|x| x.as_str().unwrap().to_string()).collect::<Vec<_>>().join(", ")
                }
            },
            opt["box_active"],
            opt["solver"]["starts_within_1e-9"],
            count,
            opt["solver"]["starts_within_1e-6"],
            opt["solver"]["worst_start_fitness"].as_f64().unwrap_or(f64::NAN),
            opt["plain_nelder_mead_on_penalised_fitness"]["best_fitness"].as_f64().unwrap_or(f64::NAN),
            opt["plain_nelder_mead_on_penalised_fitness"]["starts_within_1e-6"],
            count,
            opt["plain_nelder_mead_on_penalised_fitness"]["starts_within_1e-3"],
            opt["plain_nelder_mead_on_penalised_fitness"]["median_fitness"].as_f64().unwrap_or(f64::NAN),
            opt["best_uniform_spline"]["T_s"].as_f64().unwrap_or(f64::NAN),
            opt["best_uniform_spline"]["objective"].as_f64().unwrap_or(f64::NAN),
            p.objective(&p.baseline),
        );
        wj.push(json!({"name": wname, "weights": w, "problem": problem_json(&p), "optimum": opt}));
    }
    Ok((json!({"command": command, "weightings": wj}), md))
}
