//! The sparrow search algorithm (SSA) and the paper's improved version (ISSA), minimising a
//! fitness over a box.
//!
//! # SSA (Xue & Shen 2020, "A novel swarm intelligence optimization approach: sparrow search
//! algorithm", Syst. Sci. Control Eng. 8(1) 22–34), as in the authors' reference code
//!
//! Every individual keeps a memory (its best position `pX` and fitness); each iteration, with
//! the population ranked by the memory fitness (rank `i = 1` the best):
//!
//! * **Producers** (discoverers), the best `PD = 20 %`: with the alarm value `R2 ~ U(0,1)`
//!   (drawn once per iteration) below the safety threshold `ST = 0.8`,
//!   `X ← pX · exp(−i / (α · iter_max))`, `α ~ U(0,1]` per individual; otherwise
//!   `X ← pX + Q · L` (`Q ~ N(0,1)`, `L` a row of ones).
//! * **Scroungers** (followers), the rest: for `i > n/2`, `X ← Q · exp((X_worst − pX) / i²)`;
//!   otherwise `X ← X_P + |pX − X_P| · A⁺ · L`, `X_P` the best position the producers just
//!   found, `A` a row of random ±1, `A⁺ = Aᵀ(AAᵀ)⁻¹ = Aᵀ/D` (so one common step
//!   `Σ_d |pX_d − X_P,d| A_d / D` on every coordinate).
//! * **Alerters** (scouts), `SD = 20 %` chosen at random: if their memory is worse than the global
//!   best, `X ← X_best + β ⊙ |pX − X_best|` (`β_d ~ N(0,1)`); the best itself
//!   `X ← pX + K · |pX − X_worst| / ((f_i − f_w) + ε)` (`K ~ U(−1, 1)`, `ε = 1e-50`).
//!   An alerter's new position replaces the one it got as producer or scrounger.
//! * Every new position is clamped to the box and evaluated; memories and the global best are
//!   updated greedily at the end of the iteration.
//!
//! (The reference code's double indexing `pFit(sortIndex(b(j)))` and its use of the worst
//! individual's current rather than remembered position are read as the paper's equations.)
//! Initialisation: uniform in the box.
//!
//! # ISSA (the paper, Sec. III, eqs. (5)–(12))
//!
//! Every component can be switched on or off ([`Issa`]); `Variant::Issa` with every component
//! off is SSA drawn from another random stream, which is how the ablation runs "one component
//! alone on SSA". Three of the operators admit more than one reading of the paper's text; each
//! reading is an option ([`CauchyTau`], [`TentRange`], [`OppositionBounds`]), the alternatives
//! are measured in `data/readings.md` and the defaults are stated below.
//!
//! * **Chaotic initialisation** (`chaotic_init`): cat-map chaos, eq. (5) with `a = b = 1`
//!   (Arnold's cat map), `[X; W] ← [[1, a], [b, ab + 1]] [X; W] mod 1`, one orbit per individual
//!   from a random start, successive `X` values mapped to the box by eq. (6). (Off: uniform in
//!   the box, as SSA.)
//! * **Opposition** (`opposition`): the random-opposition population, eq. (7),
//!   `X' = q (X_min + X_max) − X` with `q ~ U(0,1)` per individual (the printed
//!   `q (X_min − X_max) − X` is always outside a positive box; read as the usual `+`). The best
//!   `n` of the `2n` are kept. About half of the opposite coordinates fall outside the box (for
//!   `q (lo + hi) < X + lo`); what is done with them is not in the paper: by default they are
//!   clamped to the bound ([`OppositionBounds::Clamp`], as every other operator's output is);
//!   the alternatives reflect them at the bound or redraw them uniformly in the box.
//! * **Adaptive discoverer/follower split** (`adaptive_share`): `PD(t) = round(r n)` with
//!   `r = b (tan(π/4 − π t / (4 iter_max)) − k · U(0,1))`, `b = 0.2` (the paper's 20 %),
//!   `k = 0.1`, clamped to `[1, n − 1]`: about 20 % discoverers at the start (exploration),
//!   falling to one at the end (exploitation). The paper gives no formula; this is the
//!   tangent schedule common in SSA variants, with our `k`.
//! * **Tent perturbation and Cauchy mutation** (`mutation`, eqs. (8)–(12)), after the memory
//!   update, to each individual with the paper's mutation probability `p_m = 0.35`: if its
//!   fitness is better than the population mean (a crowded, "concentrated" region) a Cauchy
//!   mutation `x (1 + tan(π(τ − 0.5)))`; otherwise ("dispersed") the tent perturbation:
//!   `z ← (2z mod 1) + U(0,1)/N_T`, folded into `[0, 1)` (eq. (9), one chaotic state per
//!   coordinate, `N_T = n`), `X_new = d_min + (d_max − d_min) z` (eq. (10)),
//!   `X'_new = (X' + X_new)/2` (eq. (11)). The candidate replaces the memory only when it is
//!   better (greedy). Which operator goes with which side of the mean is not in the paper; we
//!   follow the fusion-crossover-mutation SSA (Hindawi MPE 2021, 9952606, Alg. 2).
//!   * Cauchy `τ`: eq. (12) has one `τ`, so by default one `τ` per candidate multiplies every
//!     coordinate by the same factor ([`CauchyTau::Single`]: for this problem a uniform time
//!     stretch that keeps the allocation). The earlier reading, one `τ` per coordinate, is
//!     [`CauchyTau::PerCoordinate`].
//!   * Tent range `d_min, d_max`: "the minimum and maximum values of the d-th dimensional
//!     variable". By default the box bounds ([`TentRange::Box`]: the variable's admissible
//!     range, how chaotic perturbations are usually mapped); the alternative is the
//!     population's current range of coordinate `d` ([`TentRange::Population`]).
//!
//! Producers, scroungers and alerters are as in SSA.
//!
//! # Counters and histories
//!
//! A run returns, besides its best point, the best fitness after the initialisation and after
//! every iteration (`history`), every improvement of the best-so-far fitness with the
//! evaluation count at which it happened (`trace`: the best after any number of evaluations is
//! read from it, [`best_at`]), and per operator how often it was applied, how often its
//! candidate was accepted and how often it gave a new global best ([`Counters`]).
//!
//! ISSA spends `2n` evaluations on its initialisation (with opposition) and about `0.35 n` per
//! iteration more than SSA (mutation); the paper compares at equal population and iterations;
//! `compare` does too, and the studies (`study.rs`) also compare at equal evaluations.
//!
//! # Random search
//!
//! `Variant::Random`: `n` uniform points at the start and `n` more per iteration, the best kept.
//! The baseline of the convergence curves.

use crate::rng::Rng;
use serde::Serialize;

/// Which algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Variant {
    /// Standard sparrow search.
    Ssa,
    /// The paper's improved sparrow search (components in [`Settings::issa`]).
    Issa,
    /// Uniform random search, `n` points per iteration.
    Random,
}

impl Variant {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Ssa => "ssa",
            Variant::Issa => "issa",
            Variant::Random => "random",
        }
    }

    fn stream(self) -> u64 {
        match self {
            Variant::Ssa => 1,
            Variant::Issa => 2,
            Variant::Random => 3,
        }
    }
}

/// How many `τ` the Cauchy mutation (eq. (12)) draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CauchyTau {
    /// One `τ` per candidate, one factor for every coordinate (eq. (12) as printed; default).
    Single,
    /// One `τ` per coordinate.
    PerCoordinate,
}

/// The range `[d_min, d_max]` the tent perturbation maps its chaotic variable to (eq. (10)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TentRange {
    /// The search box (default).
    Box,
    /// The population's current (memory) range of each coordinate.
    Population,
}

/// What the opposition initialisation does with coordinates outside the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum OppositionBounds {
    /// Clamp to the violated bound (default).
    Clamp,
    /// Reflect at the violated bound (folded until inside).
    Reflect,
    /// Redraw uniformly in the box.
    Resample,
}

impl CauchyTau {
    /// Parses `single`, `per-coordinate`.
    pub fn parse(s: &str) -> Result<CauchyTau, String> {
        match s {
            "single" => Ok(CauchyTau::Single),
            "per-coordinate" => Ok(CauchyTau::PerCoordinate),
            o => Err(format!(
                "Cauchy tau '{o}' is not one of single, per-coordinate"
            )),
        }
    }
    /// The name `parse` reads.
    pub fn name(self) -> &'static str {
        match self {
            CauchyTau::Single => "single",
            CauchyTau::PerCoordinate => "per-coordinate",
        }
    }
}

impl TentRange {
    /// Parses `box`, `population`.
    pub fn parse(s: &str) -> Result<TentRange, String> {
        match s {
            "box" => Ok(TentRange::Box),
            "population" => Ok(TentRange::Population),
            o => Err(format!("tent range '{o}' is not one of box, population")),
        }
    }
    /// The name `parse` reads.
    pub fn name(self) -> &'static str {
        match self {
            TentRange::Box => "box",
            TentRange::Population => "population",
        }
    }
}

impl OppositionBounds {
    /// Parses `clamp`, `reflect`, `resample`.
    pub fn parse(s: &str) -> Result<OppositionBounds, String> {
        match s {
            "clamp" => Ok(OppositionBounds::Clamp),
            "reflect" => Ok(OppositionBounds::Reflect),
            "resample" => Ok(OppositionBounds::Resample),
            o => Err(format!(
                "opposition bounds '{o}' is not one of clamp, reflect, resample"
            )),
        }
    }
    /// The name `parse` reads.
    pub fn name(self) -> &'static str {
        match self {
            OppositionBounds::Clamp => "clamp",
            OppositionBounds::Reflect => "reflect",
            OppositionBounds::Resample => "resample",
        }
    }
}

/// ISSA's components and readings (ignored by SSA and random search).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Issa {
    /// Cat-map chaotic initialisation (eqs. (5)–(6)); off: uniform.
    pub chaotic_init: bool,
    /// Random-opposition initialisation (eq. (7)), best `n` of `2n` kept.
    pub opposition: bool,
    /// Tent perturbation and Cauchy mutation (eqs. (8)–(12)).
    pub mutation: bool,
    /// Adaptive discoverer share; off: SSA's fixed share.
    pub adaptive_share: bool,
    /// Reading of eq. (12).
    pub cauchy_tau: CauchyTau,
    /// Reading of eq. (10).
    pub tent_range: TentRange,
    /// Opposite coordinates outside the box.
    pub opposition_bounds: OppositionBounds,
}

impl Default for Issa {
    fn default() -> Self {
        Issa {
            chaotic_init: true,
            opposition: true,
            mutation: true,
            adaptive_share: true,
            cauchy_tau: CauchyTau::Single,
            tent_range: TentRange::Box,
            opposition_bounds: OppositionBounds::Clamp,
        }
    }
}

impl Issa {
    /// Every component off (SSA), readings at their defaults.
    pub fn none() -> Issa {
        Issa {
            chaotic_init: false,
            opposition: false,
            mutation: false,
            adaptive_share: false,
            ..Issa::default()
        }
    }

    /// The reading used before issue 22 (one `τ` per coordinate); the committed
    /// `trench_issa` trajectory was made with it.
    pub fn per_coordinate_tau() -> Issa {
        Issa {
            cauchy_tau: CauchyTau::PerCoordinate,
            ..Issa::default()
        }
    }
}

/// Algorithm settings; the defaults are Sec. V-A's (population 200, 50 iterations, 20 %
/// discoverers, 20 % alerters, 35 % mutation) plus SSA's usual safety threshold 0.8.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Settings {
    /// Population size n.
    pub population: usize,
    /// Iterations.
    pub iterations: usize,
    /// Discoverer (producer) fraction PD; ISSA's initial fraction `b`.
    pub discoverer_fraction: f64,
    /// Alerter (scout) fraction SD.
    pub alerter_fraction: f64,
    /// Safety threshold ST.
    pub safety_threshold: f64,
    /// ISSA: probability that an individual is perturbed (tent) or mutated (Cauchy).
    pub mutation_probability: f64,
    /// ISSA: random deviation `k` of the adaptive discoverer fraction.
    pub adaptive_k: f64,
    /// ISSA: cat-map parameter a.
    pub cat_a: f64,
    /// ISSA: cat-map parameter b.
    pub cat_b: f64,
    /// ISSA: components and readings.
    pub issa: Issa,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            population: 200,
            iterations: 50,
            discoverer_fraction: 0.2,
            alerter_fraction: 0.2,
            safety_threshold: 0.8,
            mutation_probability: 0.35,
            adaptive_k: 0.1,
            cat_a: 1.0,
            cat_b: 1.0,
            issa: Issa::default(),
        }
    }
}

impl Settings {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), String> {
        if self.population < 4 {
            return Err(format!("population {} < 4", self.population));
        }
        for (name, v) in [
            ("discoverer fraction", self.discoverer_fraction),
            ("alerter fraction", self.alerter_fraction),
            ("safety threshold", self.safety_threshold),
            ("mutation probability", self.mutation_probability),
            ("adaptive k", self.adaptive_k),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(format!("{name} {v} is not in [0, 1]"));
            }
        }
        if !(self.cat_a.is_finite() && self.cat_b.is_finite()) {
            return Err("cat-map parameters must be finite".into());
        }
        Ok(())
    }

    /// SSA's fixed discoverer count.
    pub fn fixed_discoverers(&self) -> usize {
        ((self.discoverer_fraction * self.population as f64).round() as usize)
            .clamp(1, self.population - 1)
    }

    /// SSA's evaluation count: `n` at the start, `n` plus the alerters per iteration.
    pub fn ssa_evaluations(&self) -> usize {
        let n = self.population;
        let sd = ((self.alerter_fraction * n as f64).round() as usize).min(n);
        n + self.iterations * (n + sd)
    }
}

/// How often an operator was applied, accepted (its candidate kept) and gave a new global
/// best.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct OperatorCount {
    /// Candidates made.
    pub applied: usize,
    /// Candidates kept (greedy acceptance; for the initialisation: among the `n` kept).
    pub accepted: usize,
    /// Candidates that were a new global best when accepted.
    pub new_best: usize,
}

impl OperatorCount {
    fn add(&mut self, o: &OperatorCount) {
        self.applied += o.applied;
        self.accepted += o.accepted;
        self.new_best += o.new_best;
    }
}

/// Per-operator counts of one run (zero for operators that are off).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Counters {
    /// Chaotic (cat-map) initial points; accepted = kept among the initial `n`.
    pub chaotic_init: OperatorCount,
    /// Opposite initial points; accepted = kept among the initial `n`; new_best = the initial
    /// best is an opposite point.
    pub opposition: OperatorCount,
    /// Opposite coordinates that fell outside the box (then clamped, reflected or redrawn).
    pub opposition_out_of_box: usize,
    /// Cauchy mutations.
    pub cauchy: OperatorCount,
    /// Tent perturbations.
    pub tent: OperatorCount,
    /// Adaptive share: individual moves whose role (discoverer or follower) differs from
    /// SSA's fixed split; accepted = the move improved the individual's memory (alerted
    /// individuals excluded).
    pub adaptive_switched: OperatorCount,
    /// Discoverers in the first and in the last iteration.
    pub discoverers_first_last: [usize; 2],
}

impl Counters {
    /// Sums counts over runs (the discoverer counts are kept from `self`).
    pub fn add(&mut self, o: &Counters) {
        self.chaotic_init.add(&o.chaotic_init);
        self.opposition.add(&o.opposition);
        self.opposition_out_of_box += o.opposition_out_of_box;
        self.cauchy.add(&o.cauchy);
        self.tent.add(&o.tent);
        self.adaptive_switched.add(&o.adaptive_switched);
    }
}

/// The outcome of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Best position found.
    pub best_x: Vec<f64>,
    /// Its fitness.
    pub best_f: f64,
    /// Fitness evaluations spent.
    pub evaluations: usize,
    /// Best fitness after the initialisation and after each iteration.
    pub history: Vec<f64>,
    /// `(evaluations, best-so-far fitness)` at every improvement of the best-so-far.
    pub trace: Vec<(usize, f64)>,
    /// Evaluations spent by the end of the initialisation and of each iteration.
    pub evaluations_at: Vec<usize>,
    /// Operator counts.
    pub counters: Counters,
}

/// The best-so-far fitness after `evaluations` evaluations (+∞ before the first).
pub fn best_at(trace: &[(usize, f64)], evaluations: usize) -> f64 {
    let k = trace.partition_point(|&(e, _)| e <= evaluations);
    if k == 0 {
        f64::INFINITY
    } else {
        trace[k - 1].1
    }
}

fn frac(x: f64) -> f64 {
    x - x.floor()
}

fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        lo
    } else {
        x.max(lo).min(hi)
    }
}

/// Reflects `x` into `[lo, hi]` (folding with period `2 (hi − lo)`).
fn reflect(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        return lo;
    }
    let w = hi - lo;
    let y = (x - lo) - 2.0 * w * ((x - lo) / (2.0 * w)).floor();
    let r = if y <= w { lo + y } else { lo + 2.0 * w - y };
    clamp(r, lo, hi)
}

/// Indices sorted by fitness, ties by index (deterministic).
fn ranking(fit: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..fit.len()).collect();
    order.sort_by(|&a, &b| fit[a].total_cmp(&fit[b]).then(a.cmp(&b)));
    order
}

struct Counted<F> {
    f: F,
    evaluations: usize,
    best: f64,
    trace: Vec<(usize, f64)>,
}

impl<F: FnMut(&[f64]) -> f64> Counted<F> {
    fn eval(&mut self, x: &[f64]) -> f64 {
        self.evaluations += 1;
        let v = (self.f)(x);
        let v = if v.is_nan() { f64::INFINITY } else { v };
        if v < self.best {
            self.best = v;
            self.trace.push((self.evaluations, v));
        }
        v
    }
}

/// Minimises `f` over the box `[lo, hi]` with `variant`, seeded by `seed`.
pub fn optimize<F: FnMut(&[f64]) -> f64>(
    variant: Variant,
    s: &Settings,
    lo: &[f64],
    hi: &[f64],
    seed: u64,
    f: F,
) -> Result<RunResult, String> {
    s.validate()?;
    let d = lo.len();
    if d == 0 || hi.len() != d || (0..d).any(|k| lo[k].is_nan() || hi[k].is_nan() || lo[k] >= hi[k])
    {
        return Err("the box needs lo < hi in every dimension".into());
    }
    let n = s.population;
    let comp = match variant {
        Variant::Issa => s.issa,
        Variant::Ssa | Variant::Random => Issa::none(),
    };
    let mut rng = Rng::new(seed, variant.stream());
    let mut fx = Counted {
        f,
        evaluations: 0,
        best: f64::INFINITY,
        trace: Vec::new(),
    };
    let mut counters = Counters::default();
    let clamp_all = |x: &mut [f64]| {
        for k in 0..d {
            x[k] = clamp(x[k], lo[k], hi[k]);
        }
    };
    let uniform_point = |rng: &mut Rng| -> Vec<f64> {
        (0..d)
            .map(|k| lo[k] + (hi[k] - lo[k]) * rng.uniform())
            .collect()
    };

    if variant == Variant::Random {
        let mut best_x = Vec::new();
        let mut best_f = f64::INFINITY;
        let mut history = Vec::with_capacity(s.iterations + 1);
        let mut evaluations_at = Vec::with_capacity(s.iterations + 1);
        for _ in 0..=s.iterations {
            for _ in 0..n {
                let x = uniform_point(&mut rng);
                let v = fx.eval(&x);
                if v < best_f {
                    best_f = v;
                    best_x = x;
                }
            }
            history.push(best_f);
            evaluations_at.push(fx.evaluations);
        }
        return Ok(RunResult {
            best_x,
            best_f,
            evaluations: fx.evaluations,
            history,
            trace: fx.trace,
            evaluations_at,
            counters,
        });
    }

    // ----- initial population --------------------------------------------------------------
    let mut cand: Vec<Vec<f64>> = Vec::with_capacity(2 * n);
    if comp.chaotic_init {
        let (a, b) = (s.cat_a, s.cat_b);
        for _ in 0..n {
            let (mut cx, mut cw) = (rng.uniform(), rng.uniform());
            let xi: Vec<f64> = (0..d)
                .map(|k| {
                    let nx = frac(cx + a * cw);
                    let nw = frac(b * cx + (a * b + 1.0) * cw);
                    cx = nx;
                    cw = nw;
                    lo[k] + (hi[k] - lo[k]) * cx
                })
                .collect();
            cand.push(xi);
        }
        counters.chaotic_init.applied = n;
    } else {
        for _ in 0..n {
            let p = uniform_point(&mut rng);
            cand.push(p);
        }
    }
    if comp.opposition {
        for i in 0..n {
            let q = rng.uniform();
            let mut xo: Vec<f64> = (0..d).map(|k| q * (lo[k] + hi[k]) - cand[i][k]).collect();
            for k in 0..d {
                if xo[k] < lo[k] || xo[k] > hi[k] || xo[k].is_nan() {
                    counters.opposition_out_of_box += 1;
                    xo[k] = match comp.opposition_bounds {
                        OppositionBounds::Clamp => clamp(xo[k], lo[k], hi[k]),
                        OppositionBounds::Reflect => reflect(xo[k], lo[k], hi[k]),
                        OppositionBounds::Resample => lo[k] + (hi[k] - lo[k]) * rng.uniform(),
                    };
                }
            }
            cand.push(xo);
        }
        counters.opposition.applied = n;
    }
    let (mut px, mut pfit): (Vec<Vec<f64>>, Vec<f64>) = {
        let fit: Vec<f64> = cand.iter().map(|xi| fx.eval(xi)).collect();
        if !comp.opposition {
            // n points, kept in the order drawn.
            if comp.chaotic_init {
                counters.chaotic_init.accepted = n;
                counters.chaotic_init.new_best = 1;
            }
            (cand, fit)
        } else {
            let order = ranking(&fit);
            let keep = &order[..n];
            for &i in keep {
                if i >= n {
                    counters.opposition.accepted += 1;
                } else if comp.chaotic_init {
                    counters.chaotic_init.accepted += 1;
                }
            }
            if comp.opposition && order[0] >= n {
                counters.opposition.new_best = 1;
            } else if comp.chaotic_init {
                counters.chaotic_init.new_best = 1;
            }
            (
                keep.iter().map(|&i| cand[i].clone()).collect(),
                keep.iter().map(|&i| fit[i]).collect(),
            )
        }
    };
    let mut x = px.clone();
    let mut fit = pfit.clone();
    let first = ranking(&pfit)[0];
    let mut best_x = px[first].clone();
    let mut best_f = pfit[first];
    let mut history = vec![best_f];
    let mut evaluations_at = vec![fx.evaluations];
    // ISSA's tent-map state, one per coordinate.
    let mut tent: Vec<f64> = if comp.mutation {
        (0..d).map(|_| rng.uniform()).collect()
    } else {
        Vec::new()
    };
    let fixed = s.fixed_discoverers();
    let mut switched = vec![false; n];
    let mut alerted = vec![false; n];

    let iter_max = s.iterations as f64;
    for t in 1..=s.iterations {
        let order = ranking(&pfit);
        let worst = order[n - 1];
        let f_worst = pfit[worst];
        let x_worst = px[worst].clone();
        let pnum = if comp.adaptive_share {
            let r = s.discoverer_fraction
                * (libm::tan(
                    std::f64::consts::FRAC_PI_4
                        - std::f64::consts::PI * t as f64 / (4.0 * iter_max),
                ) - s.adaptive_k * rng.uniform());
            let c = (r * n as f64).round();
            if c < 1.0 {
                1
            } else {
                c as usize
            }
        } else {
            (s.discoverer_fraction * n as f64).round() as usize
        }
        .clamp(1, n - 1);
        if t == 1 {
            counters.discoverers_first_last[0] = pnum;
        }
        counters.discoverers_first_last[1] = pnum;
        for (rank, &idx) in order.iter().enumerate() {
            // Role differs from SSA's fixed split: ranks between the two counts.
            switched[idx] = comp.adaptive_share && ((rank < pnum) != (rank < fixed));
            alerted[idx] = false;
        }

        // Producers.
        let r2 = rng.uniform();
        for (rank, &idx) in order.iter().enumerate().take(pnum) {
            let i = (rank + 1) as f64;
            if r2 < s.safety_threshold {
                let alpha = 1.0 - rng.uniform(); // (0, 1]
                let factor = libm::exp(-i / (alpha * iter_max));
                for k in 0..d {
                    x[idx][k] = px[idx][k] * factor;
                }
            } else {
                let q = rng.normal();
                for k in 0..d {
                    x[idx][k] = px[idx][k] + q;
                }
            }
            clamp_all(&mut x[idx]);
            fit[idx] = fx.eval(&x[idx]);
        }
        let mut bp = order[0];
        for &idx in order.iter().take(pnum) {
            if fit[idx] < fit[bp] {
                bp = idx;
            }
        }
        let xp = x[bp].clone();

        // Scroungers.
        for (rank, &idx) in order.iter().enumerate().skip(pnum) {
            let i = rank + 1;
            if 2 * i > n {
                let q = rng.normal();
                let ii = (i * i) as f64;
                for k in 0..d {
                    x[idx][k] = q * libm::exp((x_worst[k] - px[idx][k]) / ii);
                }
            } else {
                let mut step = 0.0;
                for k in 0..d {
                    step += (px[idx][k] - xp[k]).abs() * rng.sign();
                }
                step /= d as f64;
                for k in 0..d {
                    x[idx][k] = xp[k] + step;
                }
            }
            clamp_all(&mut x[idx]);
            fit[idx] = fx.eval(&x[idx]);
        }

        // Alerters.
        let sd = ((s.alerter_fraction * n as f64).round() as usize).min(n);
        for idx in rng.sample_distinct(n, sd) {
            alerted[idx] = true;
            if pfit[idx] > best_f {
                for k in 0..d {
                    let beta = rng.normal();
                    x[idx][k] = best_x[k] + beta * (px[idx][k] - best_x[k]).abs();
                }
            } else {
                let kk = 2.0 * rng.uniform() - 1.0;
                let den = (pfit[idx] - f_worst) + 1e-50;
                for k in 0..d {
                    x[idx][k] = px[idx][k] + kk * (px[idx][k] - x_worst[k]).abs() / den;
                }
            }
            clamp_all(&mut x[idx]);
            fit[idx] = fx.eval(&x[idx]);
        }

        // Memories and the global best.
        for i in 0..n {
            let counted = switched[i] && !alerted[i];
            if counted {
                counters.adaptive_switched.applied += 1;
            }
            if fit[i] < pfit[i] {
                pfit[i] = fit[i];
                px[i].clone_from(&x[i]);
                if counted {
                    counters.adaptive_switched.accepted += 1;
                }
            }
            if pfit[i] < best_f {
                best_f = pfit[i];
                best_x.clone_from(&px[i]);
                if counted {
                    counters.adaptive_switched.new_best += 1;
                }
            }
        }

        // ISSA: Cauchy mutation / tent perturbation, greedy.
        if comp.mutation {
            let mean = pfit.iter().sum::<f64>() / n as f64;
            let (dlo, dhi): (Vec<f64>, Vec<f64>) = match comp.tent_range {
                TentRange::Box => (lo.to_vec(), hi.to_vec()),
                TentRange::Population => (0..d)
                    .map(|k| {
                        px.iter()
                            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                                (a.min(p[k]), b.max(p[k]))
                            })
                    })
                    .unzip(),
            };
            for i in 0..n {
                if rng.uniform() >= s.mutation_probability {
                    continue;
                }
                let mut cand = px[i].clone();
                let cauchy = pfit[i] < mean;
                if cauchy {
                    match comp.cauchy_tau {
                        CauchyTau::PerCoordinate => {
                            for c in cand.iter_mut() {
                                let tau = rng.open01();
                                *c *= 1.0 + libm::tan(std::f64::consts::PI * (tau - 0.5));
                            }
                        }
                        CauchyTau::Single => {
                            let tau = rng.open01();
                            let factor = 1.0 + libm::tan(std::f64::consts::PI * (tau - 0.5));
                            for c in cand.iter_mut() {
                                *c *= factor;
                            }
                        }
                    }
                } else {
                    for k in 0..d {
                        let mut z = frac(2.0 * tent[k]) + rng.uniform() / n as f64;
                        if z >= 1.0 {
                            z -= 1.0;
                        }
                        tent[k] = z;
                        let xnew = dlo[k] + (dhi[k] - dlo[k]) * z;
                        cand[k] = 0.5 * (cand[k] + xnew);
                    }
                }
                clamp_all(&mut cand);
                let fc = fx.eval(&cand);
                let count = if cauchy {
                    &mut counters.cauchy
                } else {
                    &mut counters.tent
                };
                count.applied += 1;
                if fc < pfit[i] {
                    count.accepted += 1;
                    pfit[i] = fc;
                    px[i] = cand;
                    if fc < best_f {
                        count.new_best += 1;
                        best_f = fc;
                        best_x.clone_from(&px[i]);
                    }
                }
            }
        }
        history.push(best_f);
        evaluations_at.push(fx.evaluations);
    }
    Ok(RunResult {
        best_x,
        best_f,
        evaluations: fx.evaluations,
        history,
        trace: fx.trace,
        evaluations_at,
        counters,
    })
}
