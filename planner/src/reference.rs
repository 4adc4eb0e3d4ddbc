//! Reference optima: the true minimum of the fitness the optimisers minimise, found by a
//! deterministic local solver (Nelder–Mead, written here) from many seeded starts, so that every
//! SSA/ISSA result can be reported as a gap to it.
//!
//! # The scale-optimal form
//!
//! Stretching every interval by `s` (`h → s h`) stretches the whole trajectory in time: `T`
//! scales as `s`, velocity, acceleration and jerk as `s⁻¹`, `s⁻²`, `s⁻³`, so `F2` and `F3` as
//! `s⁻²` and `s⁻³`. For a given *shape* `h` the best scale is therefore a one-dimensional
//! convex problem with a closed feasible range:
//!
//! ```text
//! φ(s) = A s + B s⁻² + C s⁻³,   A = w1 T(h)/T_u,  B = w2 F2(h)/F2_u,  C = w3 F3(h)/F3_u
//! s ≥ stretch_to_limits(h)  (every limit met),   h_min ≤ s h_i ≤ h_max  (the search box)
//! ```
//!
//! `φ` is convex for `s > 0`; its unconstrained minimiser solves `A s⁴ = 2 B s + 3 C`
//! (bisection), and the constrained one is that root clamped to the feasible range. The
//! function `g(shape) = min_s φ(s)` is then minimised over shapes by Nelder–Mead in
//! log-coordinates with the last interval fixed to 1 (the scale is not a free direction), with
//! no penalty: every point it evaluates is feasible by construction. This is what makes the
//! time-dominant weighting `(1, 0, 0)` tractable: there the optimum sits on three limits at
//! once, where a penalised fitness has a kink that stalls a simplex search (the plain
//! Nelder–Mead on the penalised fitness is run as a cross-check and reported).
//!
//! # Nelder–Mead
//!
//! The adaptive coefficients for dimension `n` (reflection 1, expansion `1 + 2/n`, contraction
//! `0.75 − 1/(2n)`, shrink `1 − 1/n`), an axis-aligned initial simplex of step 0.25 (in log
//! coordinates, about ±28 % per interval), stopped when the simplex's fitness spread is below
//! `1e-13` relative and its size below `1e-9`, and restarted from its best point with a fresh
//! simplex until a restart gains less than `1e-13` relative (a collapsed simplex is the usual
//! way Nelder–Mead stalls away from a minimum).

use crate::problem::{stretch_to_limits, Problem};
use crate::rng::Rng;
use serde_json::{json, Value};

/// Settings of one Nelder–Mead run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NmOptions {
    /// Initial simplex step along each axis.
    pub step: f64,
    /// Relative spread of the simplex's values at which it stops.
    pub ftol: f64,
    /// Size of the simplex (max-norm distance to the best vertex) at which it stops.
    pub xtol: f64,
    /// Evaluations per run (restarts included).
    pub max_evaluations: usize,
    /// Restarts from the best point at most.
    pub max_restarts: usize,
}

impl Default for NmOptions {
    fn default() -> Self {
        NmOptions {
            step: 0.25,
            ftol: 1e-13,
            xtol: 1e-9,
            max_evaluations: 40_000,
            max_restarts: 30,
        }
    }
}

/// A Nelder–Mead result.
#[derive(Debug, Clone, PartialEq)]
pub struct NmResult {
    /// Best point.
    pub x: Vec<f64>,
    /// Its value.
    pub f: f64,
    /// Evaluations spent.
    pub evaluations: usize,
    /// Restarts done.
    pub restarts: usize,
}

fn nm_once<F: FnMut(&[f64]) -> f64>(
    f: &mut F,
    x0: &[f64],
    o: &NmOptions,
    budget: usize,
) -> (Vec<f64>, f64, usize) {
    let n = x0.len();
    let nf = n as f64;
    let (alpha, gamma, rho, sigma) = (1.0, 1.0 + 2.0 / nf, 0.75 - 0.5 / nf, 1.0 - 1.0 / nf);
    let mut evals = 0usize;
    let mut ev = |x: &[f64], evals: &mut usize| {
        *evals += 1;
        let v = f(x);
        if v.is_nan() {
            f64::INFINITY
        } else {
            v
        }
    };
    let mut sx: Vec<Vec<f64>> = vec![x0.to_vec()];
    for k in 0..n {
        let mut p = x0.to_vec();
        p[k] += o.step;
        sx.push(p);
    }
    let mut sf: Vec<f64> = sx.iter().map(|p| ev(p, &mut evals)).collect();
    loop {
        // Order, ties by index (deterministic).
        let mut idx: Vec<usize> = (0..=n).collect();
        idx.sort_by(|&a, &b| sf[a].total_cmp(&sf[b]).then(a.cmp(&b)));
        sx = idx.iter().map(|&i| sx[i].clone()).collect();
        sf = idx.iter().map(|&i| sf[i]).collect();
        let spread = sf[n] - sf[0];
        let size = sx[1..]
            .iter()
            .flat_map(|p| p.iter().zip(&sx[0]).map(|(a, b)| (a - b).abs()))
            .fold(0.0f64, f64::max);
        if (spread <= o.ftol * sf[0].abs().max(1e-300) && size <= o.xtol) || evals >= budget {
            break;
        }
        let mut c = vec![0.0; n];
        for p in &sx[..n] {
            for k in 0..n {
                c[k] += p[k] / nf;
            }
        }
        let lerp = |t: f64, from: &[f64]| -> Vec<f64> {
            (0..n).map(|k| c[k] + t * (from[k] - c[k])).collect()
        };
        let xr = lerp(-alpha, &sx[n]);
        let fr = ev(&xr, &mut evals);
        if fr < sf[0] {
            let xe = lerp(-alpha * gamma, &sx[n]);
            let fe = ev(&xe, &mut evals);
            if fe < fr {
                sx[n] = xe;
                sf[n] = fe;
            } else {
                sx[n] = xr;
                sf[n] = fr;
            }
            continue;
        }
        if fr < sf[n - 1] {
            sx[n] = xr;
            sf[n] = fr;
            continue;
        }
        let (xc, fc) = if fr < sf[n] {
            let xc = lerp(-alpha * rho, &sx[n]);
            let fc = ev(&xc, &mut evals);
            (xc, fc)
        } else {
            let xc = lerp(rho, &sx[n]);
            let fc = ev(&xc, &mut evals);
            (xc, fc)
        };
        if fc < fr.min(sf[n]) {
            sx[n] = xc;
            sf[n] = fc;
            continue;
        }
        // Shrink towards the best vertex.
        for i in 1..=n {
            let p: Vec<f64> = (0..n)
                .map(|k| sx[0][k] + sigma * (sx[i][k] - sx[0][k]))
                .collect();
            sf[i] = ev(&p, &mut evals);
            sx[i] = p;
        }
    }
    let b = (0..=n).fold(0, |b, i| if sf[i] < sf[b] { i } else { b });
    (sx[b].clone(), sf[b], evals)
}

/// Minimises `f` from `x0` by Nelder–Mead with restarts (see the module docs).
pub fn nelder_mead<F: FnMut(&[f64]) -> f64>(mut f: F, x0: &[f64], o: &NmOptions) -> NmResult {
    let (mut x, mut fx, mut evals) = nm_once(&mut f, x0, o, o.max_evaluations);
    let mut restarts = 0;
    while restarts < o.max_restarts && evals < o.max_evaluations {
        let (x2, f2, e2) = nm_once(&mut f, &x, o, o.max_evaluations - evals);
        evals += e2;
        restarts += 1;
        let gain = fx - f2;
        if f2 < fx {
            x = x2;
            fx = f2;
        }
        if gain.is_nan() || gain <= 1e-13 * fx.abs().max(1e-300) {
            break;
        }
    }
    NmResult {
        x,
        f: fx,
        evaluations: evals,
        restarts,
    }
}

/// Penalty per unit of `ln(s_lo / s_hi)` when no scale of a shape fits the box.
const BOX_PENALTY: f64 = 1000.0;

/// The best scale of a shape (see the module docs): `(value, s)`. When no scale meets both
/// the limits and the box, `s` meets the limits and the value carries a penalty for the box;
/// `(∞, NaN)` when the spline cannot be built.
pub fn best_scale(problem: &Problem, shape: &[f64]) -> (f64, f64) {
    let Ok(e) = problem.evaluate(shape) else {
        return (f64::INFINITY, f64::NAN);
    };
    let c = &problem.config;
    let (w, b) = (c.weights, &problem.baseline);
    let a1 = w.time * e.f1 / b.f1;
    let b2 = w.energy * e.f2 / b.f2;
    let c3 = w.smoothness * e.f3 / b.f3;
    let hmin = shape.iter().copied().fold(f64::INFINITY, f64::min);
    let hmax = shape.iter().copied().fold(0.0f64, f64::max);
    let s_lo = stretch_to_limits(&e.peaks, &c.limits).max(c.h_min / hmin);
    let s_hi = c.h_max / hmax;
    if !(s_lo.is_finite() && s_hi.is_finite()) {
        return (f64::INFINITY, f64::NAN);
    }
    // No scale meets both the limits and the box: the limits are met (s = s_lo) and the box
    // violation is penalised, continuously, so that the simplex is led back.
    let box_excess = if s_lo > s_hi {
        BOX_PENALTY * libm::log(s_lo / s_hi)
    } else {
        0.0
    };
    // Root of A s⁴ − 2 B s − 3 C (increasing past its minimum, negative at 0).
    let psi = |s: f64| a1 * s * s * s * s - 2.0 * b2 * s - 3.0 * c3;
    let s_u = if b2 == 0.0 && c3 == 0.0 {
        0.0
    } else if a1 == 0.0 {
        f64::INFINITY
    } else {
        let mut hi = 1.0;
        while psi(hi) <= 0.0 {
            hi *= 2.0;
        }
        let mut lo = 0.0;
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if psi(mid) <= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let s = if box_excess > 0.0 {
        s_lo
    } else {
        s_u.max(s_lo).min(s_hi)
    };
    (a1 * s + b2 / (s * s) + c3 / (s * s * s) + box_excess, s)
}

/// Shape of log-coordinates `u` (the last interval is 1).
fn shape_of(u: &[f64]) -> Vec<f64> {
    let mut h: Vec<f64> = u.iter().map(|&v| libm::exp(v)).collect();
    h.push(1.0);
    h
}

/// One start's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    /// Intervals (s) of the optimum found.
    pub h: Vec<f64>,
    /// The penalised fitness the optimisers minimise, at `h`.
    pub fitness: f64,
    /// Evaluations.
    pub evaluations: usize,
}

/// Runs the scale-optimal Nelder–Mead from `u0` (log-shape, last interval fixed).
pub fn solve_from(problem: &Problem, u0: &[f64], o: &NmOptions) -> Start {
    let r = nelder_mead(|u| best_scale(problem, &shape_of(u)).0, u0, o);
    let shape = shape_of(&r.x);
    let (_, s) = best_scale(problem, &shape);
    let h: Vec<f64> = shape.iter().map(|x| x * s).collect();
    Start {
        fitness: problem.fitness(&h),
        h,
        evaluations: r.evaluations,
    }
}

/// Runs plain Nelder–Mead on the penalised fitness (log-intervals; outside the box the
/// fitness plus 1000 per unit of log-distance to the box) from `h0`.
pub fn solve_plain_from(problem: &Problem, h0: &[f64], o: &NmOptions) -> Start {
    let (lo, hi) = (
        libm::log(problem.config.h_min),
        libm::log(problem.config.h_max),
    );
    let f = |v: &[f64]| {
        let mut out = 0.0;
        let h: Vec<f64> = v
            .iter()
            .map(|&y| {
                out += (lo - y).max(0.0) + (y - hi).max(0.0);
                libm::exp(y.max(lo).min(hi))
            })
            .collect();
        problem.fitness(&h) + 1000.0 * out
    };
    let v0: Vec<f64> = h0.iter().map(|&h| libm::log(h)).collect();
    let r = nelder_mead(f, &v0, o);
    let h: Vec<f64> = r.x.iter().map(|&y| libm::exp(y.max(lo).min(hi))).collect();
    Start {
        fitness: problem.fitness(&h),
        h,
        evaluations: r.evaluations,
    }
}

/// The seeded starting intervals: the uniform shape, then log-uniform in the box.
pub fn starts(problem: &Problem, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let d = problem.dim();
    let (lo, hi) = (
        libm::log(problem.config.h_min),
        libm::log(problem.config.h_max),
    );
    let mut rng = Rng::new(seed, 10);
    (0..count)
        .map(|k| {
            if k == 0 {
                vec![1.0; d]
            } else {
                (0..d)
                    .map(|_| libm::exp(lo + (hi - lo) * rng.uniform()))
                    .collect()
            }
        })
        .collect()
}

/// Log-shape coordinates of intervals `h` (relative to the last one).
pub fn log_shape(h: &[f64]) -> Vec<f64> {
    let last = h[h.len() - 1];
    h[..h.len() - 1]
        .iter()
        .map(|&x| libm::log(x / last))
        .collect()
}

/// The reference optimum of a problem: the best of the scale-optimal starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// Every scale-optimal start, in order.
    pub starts: Vec<Start>,
    /// Every plain (penalised) start, in order.
    pub plain: Vec<Start>,
    /// Index of the best scale-optimal start.
    pub best: usize,
}

impl Reference {
    /// f* (the penalised fitness at the best point).
    pub fn f_star(&self) -> f64 {
        self.starts[self.best].fitness
    }

    /// Number of starts within `rel` of f*.
    pub fn agreeing(v: &[Start], f_star: f64, rel: f64) -> usize {
        v.iter()
            .filter(|s| s.fitness <= f_star * (1.0 + rel))
            .count()
    }
}

/// Multi-start reference optimum: `count` starts of the scale-optimal solver and of the plain
/// one (same starting points).
pub fn reference(problem: &Problem, count: usize, seed: u64, o: &NmOptions) -> Reference {
    let h0 = starts(problem, count, seed);
    let starts: Vec<Start> = h0
        .iter()
        .map(|h| solve_from(problem, &log_shape(h), o))
        .collect();
    let plain: Vec<Start> = h0.iter().map(|h| solve_plain_from(problem, h, o)).collect();
    let best = (0..starts.len()).fold(0, |b, i| {
        if starts[i].fitness < starts[b].fitness {
            i
        } else {
            b
        }
    });
    Reference {
        starts,
        plain,
        best,
    }
}

/// The JSON record of a reference optimum.
pub fn reference_json(problem: &Problem, r: &Reference, seed: u64) -> Value {
    let best = &r.starts[r.best];
    let e = problem
        .evaluate(&best.h)
        .expect("the optimum is a valid spline");
    let terms = problem.terms(&e);
    let l = &problem.config.limits;
    let mut active = Vec::new();
    let mut margins = serde_json::Map::new();
    for (j, name) in crate::problem::JOINTS.iter().enumerate() {
        let m: Vec<f64> = (0..3)
            .map(|i| {
                let lim = [l.velocity[j], l.acceleration[j], l.jerk[j]][i];
                1.0 - e.peaks[j][i] / lim
            })
            .collect();
        for (i, kind) in ["velocity", "acceleration", "jerk"].iter().enumerate() {
            if m[i].abs() < 1e-6 {
                active.push(format!("{name} {kind}"));
            }
        }
        margins.insert(
            (*name).into(),
            json!({"velocity": m[0], "acceleration": m[1], "jerk": m[2]}),
        );
    }
    let f_star = r.f_star();
    let uniform = best_scale(problem, &vec![1.0; problem.dim()]);
    let box_active = best.h.iter().any(|&h| {
        h <= problem.config.h_min * (1.0 + 1e-9) || h >= problem.config.h_max * (1.0 - 1e-9)
    });
    json!({
        "f_star": f_star,
        "objective": terms[0] + terms[1] + terms[2],
        "violation": e.violation,
        "T_s": e.f1,
        "F2_rad_s2": e.f2,
        "F3_rad_s3": e.f3,
        "objective_terms": {"time": terms[0], "energy": terms[1], "smoothness": terms[2]},
        "intervals_s": best.h,
        "active_limits": active,
        "relative_margins": margins,
        "box_active": box_active,
        "solver": {
            "method": "scale-optimal Nelder-Mead with restarts (planner/src/reference.rs)",
            "starts": r.starts.len(),
            "start_seed": seed,
            "starts_within_1e-9": Reference::agreeing(&r.starts, f_star, 1e-9),
            "starts_within_1e-6": Reference::agreeing(&r.starts, f_star, 1e-6),
            "evaluations": r.starts.iter().map(|s| s.evaluations).sum::<usize>(),
            "worst_start_fitness": r.starts.iter().map(|s| s.fitness).fold(f64::NEG_INFINITY, f64::max),
        },
        "plain_nelder_mead_on_penalised_fitness": {
            "best_fitness": r.plain.iter().map(|s| s.fitness).fold(f64::INFINITY, f64::min),
            "starts_within_1e-6": Reference::agreeing(&r.plain, f_star, 1e-6),
            "starts_within_1e-3": Reference::agreeing(&r.plain, f_star, 1e-3),
            "median_fitness": crate::stats::median(&r.plain.iter().map(|s| s.fitness).collect::<Vec<_>>()),
            "evaluations": r.plain.iter().map(|s| s.evaluations).sum::<usize>(),
        },
        "best_uniform_spline": {
            "scale_vs_baseline": uniform.1 / problem.baseline.h[0],
            "T_s": uniform.1 * problem.dim() as f64,
            "objective": uniform.0,
        },
    })
}
