//! The planning problem: Table-2 key points, kinematic limits (eq. (14)), objectives (eq. (13))
//! and how they are combined into the one fitness the optimisers minimise.
//!
//! # Key points
//!
//! Table 2's joint angles (boom, stick, bucket) are the reference, in degrees, converted to rad.
//! The end positions (x, y, z, ξ) are not used: with Table-1 lengths the tip misses them by
//! 0.33–0.47 m and row 7's ξ is a typo (−53.39 printed, −156.21 = q1+q2+q3); see
//! `docs/modeling.md#seed-000-table-2-angles-and-the-link-lengths`. The joint angles are consistent
//! (the initial state of Sec. V-B, 29°/−71.6°/−11°, matches row 1).
//!
//! # Limits (eq. (14)) — not given by the paper; our estimates
//!
//! | joint | V_max (rad/s) | A_max (rad/s²) | R_max (rad/s³) |
//! |---|---|---|---|
//! | boom   | 0.40 | 0.8 | 4.0 |
//! | stick  | 0.35 | 1.0 | 5.0 |
//! | bucket | 0.50 | 1.5 | 7.5 |
//!
//! Velocity: the flow-limited joint speed with the estimated valve saturation (≈150 L/min into the
//! 8.6e-3 m² head side, 0.29 m/s of cylinder) over the estimated moment arms (boom J≈0.60–0.63 m,
//! stick 0.73–0.80 m, bucket up to 0.56 m) is ≈0.46 / 0.36–0.40 / ≥0.52 rad/s; the limits sit just
//! below. Acceleration: about 1 rad/s², lower for the boom (it carries the whole arm: ≈6e4 kg·m²
//! about its pivot, so 0.8 rad/s² already asks ≈50 kN·m on top of gravity), higher for the light
//! bucket. Jerk: 5 × the acceleration limit, i.e. the full acceleration is built up in no less
//! than 0.2 s, several times the usual 20–50 ms valve lag
//! (`docs/modeling.md#seed-000-valves-supply-and-relief`). All are parameters of the
//! command (`--vmax`, `--amax`, `--jmax`).
//!
//! # Combined objective — not given by the paper; our choice
//!
//! ```text
//! f(h) = w1 F1/F1u + w2 F2/F2u + w3 F3/F3u + ρ Σ_joints Σ_{v,a,j} max(0, peak/limit − 1)
//! ```
//!
//! * `F1 = T`, `F2 = Σ_m √(1/T ∫ q̈_m² dt)`, `F3 = Σ_m √(1/T ∫ q⃛_m² dt)` (eq. (13); the paper's
//!   "M = number of key points" is the number of joints, 3).
//! * `F·u` are the values of the unoptimised spline (uniform intervals, stretched to the shortest
//!   time that meets every limit), so each term is dimensionless and `f = w1 + w2 + w3 = 1` for
//!   that baseline: `f < 1` means "better than uniform". Normalising by a feasible reference
//!   keeps the weights meaningful whatever the units and the limits.
//! * Weights `(w1, w2, w3) = (0.6, 0.2, 0.2)`, chosen before any run: time is the paper's
//!   headline objective. Under a uniform time stretch `s` the three terms go as `s`, `s⁻²`,
//!   `s⁻³`, so at the baseline the marginal effects are +0.6 (time) against −0.4 (energy) and
//!   −0.6 (jerk): time is weighed against the pair (energy, jerk), neither side dominating.
//!   What that gives: the optimum (`data/reference_optima.md`, multi-start Nelder–Mead) has
//!   f* = 0.845033 at T = 6.262 s, close to the baseline's 6.28 s; the non-uniform allocation
//!   is spent on energy and jerk (F2 −28 %, F3 −48 %); it is interior, no limit is active
//!   (smallest relative margin 23 %, the bucket's velocity). The baseline is not the best
//!   *uniform* spline: stretched by 1.153 (T = 7.25 s) that scores 0.973, so the non-uniform
//!   allocation gains 13 % over the best uniform spline (15.5 % over the baseline).
//!   A time-dominant choice puts the optimum on the limits: `--weights 1,0,0` is time-optimal
//!   at T* = 4.1458 s (stick velocity, bucket velocity and bucket jerk at their limits;
//!   `data/reference_optima.md`). SSA and ISSA at the paper's budget end about 2.3 % above it
//!   (median T 4.246 s and 4.241 s, `data/sweep.md`): that T ≈ 4.25 s is *not* time-optimal,
//!   although these docs called it so before issue 22.
//! * Penalty `ρ = 1000` per unit of relative violation (an L1 exact penalty: far above the
//!   O(1) Lagrange multipliers of the weighted sum, so the penalised optimum is feasible).
//!   Whatever the optimiser returns is checked: a slightly infeasible best (possible with a
//!   stochastic search close to the boundary) is stretched uniformly (`h ← s·h`, the smallest `s`
//!   that meets every limit, ×(1 + 1e-9)); the JSON summary reports that factor.
//!
//! Weights, penalty, limits and the search box for `h_i` (`[0.1, 4.0]` s) are all parameters of
//! the command (`--weights`, `--penalty`, `--h-min`, `--h-max`).

use crate::bspline::{key_times, BSpline, Piecewise};
use serde::Serialize;

/// Joint names, also the CSV column names.
pub const JOINTS: [&str; 3] = ["boom", "stick", "bucket"];

/// Table 2: joint angles (deg) of the eight trenching key points, rows 1–8: boom ("arm"),
/// stick ("bucket rod"), bucket.
pub const TABLE2_DEG: [[f64; 3]; 8] = [
    [28.75, -71.84, -10.53],
    [25.87, -74.45, -19.72],
    [24.01, -79.05, -31.81],
    [23.38, -84.35, -42.00],
    [22.79, -88.86, -55.8],
    [24.67, -96.76, -61.86],
    [26.48, -104.25, -78.44],
    [29.62, -110.49, -93.18],
];

/// Degrees to radians (one multiplication by the correctly rounded π/180).
pub fn deg_to_rad(x: f64) -> f64 {
    x * (std::f64::consts::PI / 180.0)
}

/// Table 2 in rad, `[key point][joint]`.
pub fn trench_key_points() -> Vec<Vec<f64>> {
    TABLE2_DEG
        .iter()
        .map(|r| r.iter().map(|&d| deg_to_rad(d)).collect())
        .collect()
}

/// Kinematic limits per joint (eq. (14)).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Limits {
    /// V_max per joint (rad/s).
    pub velocity: Vec<f64>,
    /// A_max per joint (rad/s²).
    pub acceleration: Vec<f64>,
    /// R_max (jerk) per joint (rad/s³).
    pub jerk: Vec<f64>,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            velocity: vec![0.40, 0.35, 0.50],
            acceleration: vec![0.8, 1.0, 1.5],
            jerk: vec![4.0, 5.0, 7.5],
        }
    }
}

impl Limits {
    fn of(&self, joint: usize) -> [f64; 3] {
        [
            self.velocity[joint],
            self.acceleration[joint],
            self.jerk[joint],
        ]
    }
}

/// Weights of the normalised objectives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Weights {
    /// w1, on F1/F1u (time).
    pub time: f64,
    /// w2, on F2/F2u (RMS acceleration, "energy").
    pub energy: f64,
    /// w3, on F3/F3u (RMS jerk, "smoothness").
    pub smoothness: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            time: 0.6,
            energy: 0.2,
            smoothness: 0.2,
        }
    }
}

/// Everything that defines the problem.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Config {
    /// Key points `[k][joint]` (rad).
    pub key_points: Vec<Vec<f64>>,
    /// Kinematic limits.
    pub limits: Limits,
    /// Objective weights.
    pub weights: Weights,
    /// Penalty ρ per unit of relative limit violation.
    pub penalty: f64,
    /// Lower bound of every interval h_i (s).
    pub h_min: f64,
    /// Upper bound of every interval h_i (s).
    pub h_max: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            key_points: trench_key_points(),
            limits: Limits::default(),
            weights: Weights::default(),
            penalty: 1000.0,
            h_min: 0.1,
            h_max: 4.0,
        }
    }
}

/// A trajectory and its measures.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Intervals h_i (s).
    pub h: Vec<f64>,
    /// The trajectory.
    pub traj: Piecewise,
    /// F1 = T (s).
    pub f1: f64,
    /// F2 = Σ RMS acceleration (rad/s²).
    pub f2: f64,
    /// F3 = Σ RMS jerk (rad/s³).
    pub f3: f64,
    /// Peaks `[|q̇|, |q̈|, |q⃛|]` per joint.
    pub peaks: Vec<[f64; 3]>,
    /// Σ max(0, peak/limit − 1) over joints and the three limits.
    pub violation: f64,
}

impl Evaluation {
    /// Meets every limit.
    pub fn feasible(&self) -> bool {
        self.violation == 0.0
    }
}

/// The problem with its baseline (the unoptimised spline).
#[derive(Debug, Clone)]
pub struct Problem {
    /// The definition.
    pub config: Config,
    /// The uniform-interval spline at the shortest feasible time: the normalisation and the
    /// third case of the comparison.
    pub baseline: Evaluation,
}

/// The smallest `s >= 0` such that stretching time by `s` meets every limit:
/// `max_m max(v/V, √(a/A), ∛(j/R))`.
pub fn stretch_to_limits(peaks: &[[f64; 3]], limits: &Limits) -> f64 {
    let mut s = 0.0f64;
    for (jt, p) in peaks.iter().enumerate() {
        let l = limits.of(jt);
        s = s
            .max(p[0] / l[0])
            .max((p[1] / l[1]).sqrt())
            .max(libm::cbrt(p[2] / l[2]));
    }
    s
}

impl Problem {
    /// Builds the problem and its baseline.
    pub fn new(config: Config) -> Result<Problem, String> {
        let n = config.key_points.len();
        let m = JOINTS.len();
        if n < 3 {
            return Err(format!("{n} key points; at least three needed"));
        }
        if config.key_points.iter().any(|p| p.len() != m) {
            return Err(format!("every key point needs {m} joint angles"));
        }
        for (name, v) in [
            ("velocity", &config.limits.velocity),
            ("acceleration", &config.limits.acceleration),
            ("jerk", &config.limits.jerk),
        ] {
            if v.len() != m || v.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(format!(
                    "{name} limits: {m} positive numbers needed, got {v:?}"
                ));
            }
        }
        let w = config.weights;
        if [w.time, w.energy, w.smoothness]
            .iter()
            .any(|x| !(x.is_finite() && *x >= 0.0))
            || w.time + w.energy + w.smoothness <= 0.0
        {
            return Err(format!(
                "weights must be >= 0 with a positive sum, got {w:?}"
            ));
        }
        if !(config.penalty.is_finite() && config.penalty >= 0.0) {
            return Err(format!("penalty must be >= 0, got {}", config.penalty));
        }
        if !(config.h_min > 0.0 && config.h_max > config.h_min && config.h_max.is_finite()) {
            return Err(format!(
                "interval bounds need 0 < h_min < h_max, got [{}, {}]",
                config.h_min, config.h_max
            ));
        }
        let unit = evaluate(&config, &vec![1.0; n - 1])?;
        let s = stretch_to_limits(&unit.peaks, &config.limits) * (1.0 + 1e-9);
        let baseline = evaluate(&config, &vec![s; n - 1])?;
        if !baseline.feasible() {
            return Err("internal: the stretched uniform spline is not feasible".into());
        }
        Ok(Problem { config, baseline })
    }

    /// Number of decision variables (intervals).
    pub fn dim(&self) -> usize {
        self.config.key_points.len() - 1
    }

    /// The trajectory of intervals `h` and its measures.
    pub fn evaluate(&self, h: &[f64]) -> Result<Evaluation, String> {
        evaluate(&self.config, h)
    }

    /// The three normalised objective terms `w_i F_i / F_iu` of an evaluation.
    pub fn terms(&self, e: &Evaluation) -> [f64; 3] {
        let (w, b) = (self.config.weights, &self.baseline);
        [
            w.time * e.f1 / b.f1,
            w.energy * e.f2 / b.f2,
            w.smoothness * e.f3 / b.f3,
        ]
    }

    /// The combined objective without the penalty.
    pub fn objective(&self, e: &Evaluation) -> f64 {
        let t = self.terms(e);
        t[0] + t[1] + t[2]
    }

    /// The fitness the optimisers minimise: objective + ρ · violation (+∞ for intervals the
    /// spline cannot be built from).
    pub fn fitness(&self, h: &[f64]) -> f64 {
        match self.evaluate(h) {
            Ok(e) => self.objective(&e) + self.config.penalty * e.violation,
            Err(_) => f64::INFINITY,
        }
    }

    /// Makes an evaluation feasible by the smallest uniform stretch (×(1 + 1e-9)); returns the
    /// factor (1 when it already was).
    pub fn repair(&self, e: Evaluation) -> Result<(Evaluation, f64), String> {
        if e.feasible() {
            return Ok((e, 1.0));
        }
        let s = stretch_to_limits(&e.peaks, &self.config.limits) * (1.0 + 1e-9);
        let h: Vec<f64> = e.h.iter().map(|x| x * s).collect();
        let r = self.evaluate(&h)?;
        if !r.feasible() {
            return Err("internal: the stretched trajectory is not feasible".into());
        }
        Ok((r, s))
    }
}

/// Builds and measures the trajectory of intervals `h`.
pub fn evaluate(config: &Config, h: &[f64]) -> Result<Evaluation, String> {
    if h.len() + 1 != config.key_points.len() {
        return Err(format!(
            "{} intervals for {} key points",
            h.len(),
            config.key_points.len()
        ));
    }
    if h.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
        return Err(format!("intervals must be positive and finite: {h:?}"));
    }
    let times = key_times(h);
    let spline = BSpline::interpolate(&times, &config.key_points)?;
    let traj = spline.to_piecewise();
    let t = traj.duration();
    let peaks = traj.peaks();
    let sq = traj.square_integrals();
    let (mut f2, mut f3) = (0.0, 0.0);
    for s in &sq {
        f2 += (s[0] / t).sqrt();
        f3 += (s[1] / t).sqrt();
    }
    let mut violation = 0.0;
    for (jt, p) in peaks.iter().enumerate() {
        let l = config.limits.of(jt);
        for i in 0..3 {
            violation += (p[i] / l[i] - 1.0).max(0.0);
        }
    }
    Ok(Evaluation {
        h: h.to_vec(),
        traj,
        f1: t,
        f2,
        f3,
        peaks,
        violation,
    })
}
