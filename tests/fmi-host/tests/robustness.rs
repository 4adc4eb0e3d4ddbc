//! Physical robustness of every plant FMU in `dist/`: random parameter draws within the
//! declared min/max, random valve commands, and every step must return fmi2OK with finite
//! outputs. A draw the plant itself refuses at fmi2SetReal or initialisation, with an fmi2Error
//! message, is a defined outcome: it is counted and another set is drawn, until the plant has
//! run its share of draws. The outputs must also stay within the plant's physical bounds
//! ([`exercise`]), computed from every parameter as read back from the FMU after
//! initialisation (the drawn ones must read back as set) and from the outputs and Real locals
//! at every communication point; a plant without bounds is checked for finiteness only (and
//! says so).
//!
//! The plants: every FMU a scenario sidecar names as its `plant`, and every model of the
//! `fmu-plant` crate (the excavator has no scenario); each must have its FMU in `dist/`.
//!
//! Draws, per Real parameter with a declared min and max (initial conditions `*_start*` stay at
//! their start values: they are scenario data, and most random ones are refused by the plant's
//! own consistency checks):
//! - `0 < min`, `max / min >= 100`: log-uniform;
//! - `min = 0 < max`, spanning decades: 0 with probability 0.15, else log-uniform over
//!   `[max 1e-6, max]`;
//! - otherwise uniform.
//!
//! A plant's [`Exercise`] may hold parameters at their start values and redraw a group of
//! parameters until one of the plant's own cross-parameter rules holds (the excavator's).
//!
//! `FMI_HOST_ROBUSTNESS_DRAWS` (default 100) scales the runs per plant (draws the plant
//! accepts): servo002 runs 80 % of it, cyl004 25 %, the excavator, far slower per step, 10 %
//! (and each run ends at [`SUBSTEP_BUDGET`] RK4 sub-steps), a plant without bounds 5 %; each
//! run is 0.2 s at h = 1 ms with a piecewise-constant random command.
//! `FMI_HOST_ROBUSTNESS_SEED` fixes the seed (printed); `FMI_HOST_ROBUSTNESS_ONLY=<identifier>`
//! runs one plant.

#![cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#![forbid(unsafe_code)]

use fmi_host::cabi::{Instance, Library};
use fmi_host::dist::{dist_fmus, plant_identifiers, require_fmus, Kind, Unpacked, Variable};
use fmi_host::rng::Rng;
use fmu_core::ffi::*;
use fmu_core::Model;
use std::collections::BTreeMap;

const DEFAULT_DRAWS: usize = 100;
const H: f64 = 1e-3;
/// Draws per wanted run before a plant counts as refusing (nearly) everything.
const MAX_ATTEMPTS_PER_RUN: usize = 1000;
/// A run of a plant that reports its RK4 sub-steps (the Integer local `n_substeps`) ends early,
/// bounds checked on the steps taken, once it has taken this many: random sets reach 1e5
/// sub-steps per 1 ms step (stiff ones by the plant's own stiffness guard, others by a tiny
/// `max_substep`), tens of seconds per excavator run.
const SUBSTEP_BUDGET: i64 = 400_000;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Parameter name -> value: one draw, or every Real parameter as read back from the FMU.
type Draw = BTreeMap<String, f64>;

/// A cross-parameter rule of a plant: the named parameters are redrawn together until it holds.
struct Rule {
    names: &'static [&'static str],
    holds: fn(&[f64]) -> bool,
}

/// How one plant is exercised and checked.
struct Exercise {
    bounds: Option<Bounds>,
    /// Runs, in percent of `FMI_HOST_ROBUSTNESS_DRAWS`.
    share: usize,
    /// Communication steps per run.
    steps: usize,
    /// Parameters (name prefixes) held at their start values.
    held: &'static [&'static str],
    rules: &'static [Rule],
}

/// Per plant identifier. A new plant adds its entry here.
fn exercise(identifier: &str) -> Exercise {
    let plain = |bounds, share| Exercise {
        bounds,
        share,
        steps: 200,
        held: &[],
        rules: &[],
    };
    match identifier {
        "servo002" => plain(Some(servo002_bounds), 80),
        // About 1 in 7 random sets is accepted (chambers that vanish before a stop, nu_100 >=
        // nu_40, p_t >= p_s, the stiffness guard); each accepted one runs.
        "cyl004" => plain(Some(cyl004_bounds), 25),
        "excavator000" => Exercise {
            bounds: Some(excavator000_bounds),
            share: 10,
            steps: 200,
            // The arm's geometry: the hinge points, the cylinders' retracted lengths and the
            // boom and stick lengths (which place the stick's and the bucket's hinges) describe
            // one assembled machine. Drawn (points within ±50 m) they practically never put the
            // start pose inside every stroke nor close the bucket four-bar: none of 2000 full
            // draws was accepted. Strokes, areas, volumes, masses, inertias, centres of mass,
            // valves, pressures, stops, friction and numerics are drawn.
            held: &[
                "boom_cyl_",
                "stick_cyl_",
                "bucket_cyl_",
                "rocker_",
                "coupler_length",
                "bucket_pin_",
                "retracted_",
                "l_boom",
                "l_stick",
            ],
            // `Excavator000::validate`: p_vapour < p_tank < p_supply <= p_relief and A2 < A1 on
            // each cylinder; independent draws meet all four in about 1 % of the sets.
            rules: &[
                Rule {
                    names: &["p_vapour", "p_tank", "p_supply", "p_relief"],
                    holds: |p| p[0] < p[1] && p[1] < p[2] && p[2] <= p[3],
                },
                Rule {
                    names: &["a1_boom", "a2_boom"],
                    holds: |a| a[1] < a[0],
                },
                Rule {
                    names: &["a1_stick", "a2_stick"],
                    holds: |a| a[1] < a[0],
                },
                Rule {
                    names: &["a1_bucket", "a2_bucket"],
                    holds: |a| a[1] < a[0],
                },
            ],
        },
        "manip001" => Exercise {
            bounds: Some(manip001_bounds),
            // A run with small dead volumes takes many sub-steps: 5 % keeps the test short.
            share: 5,
            steps: 200,
            // The hinges: the pins, the cylinders' retracted lengths and strokes, and the boom
            // length (which places the arm's joint) describe one assembled machine; drawn, they
            // practically never put the start pose inside both strokes (4987 of 5000 draws
            // refused). Links' masses, inertias and the other lengths, areas, volumes, valves,
            // pressures, stops, friction, disturbance, noise widths and numerics are drawn.
            held: &["pin1_", "pin2_", "retracted", "stroke", "l1"],
            // `Manip001::validate`: p_tank < p_supply.
            rules: &[Rule {
                names: &["p_tank", "p_supply"],
                holds: |p| p[0] < p[1],
            }],
        },
        // A plant without bounds yet (boom003): a few runs for finiteness.
        _ => plain(None, 5),
    }
}

/// `y_start`, `q_start_boom`, `p1_start_bucket`, ...
fn is_initial_condition(name: &str) -> bool {
    name.ends_with("_start") || name.contains("_start_")
}

fn draw_one(rng: &mut Rng, v: &Variable) -> Option<f64> {
    let (Some(lo), Some(hi)) = (v.min, v.max) else {
        return None;
    };
    if is_initial_condition(&v.name) || !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return None;
    }
    Some(if lo > 0.0 && hi / lo >= 100.0 {
        rng.log_uniform(lo, hi)
    } else if lo == 0.0 && hi > 0.0 {
        if rng.chance(0.15) {
            0.0
        } else {
            rng.log_uniform(hi * 1e-6, hi)
        }
    } else {
        rng.uniform(lo, hi)
    })
}

fn draw(rng: &mut Rng, params: &[&Variable], ex: &Exercise) -> Draw {
    let mut out = Draw::new();
    for v in params {
        if ex.held.iter().any(|h| v.name.starts_with(h)) {
            continue;
        }
        if let Some(x) = draw_one(rng, v) {
            out.insert(v.name.clone(), x);
        }
    }
    for rule in ex.rules {
        let vars: Vec<&Variable> = rule
            .names
            .iter()
            .filter_map(|n| params.iter().find(|v| v.name == *n).copied())
            .filter(|v| out.contains_key(&v.name))
            .collect();
        assert_eq!(vars.len(), rule.names.len(), "rule on {:?}", rule.names);
        // Redrawing the group until the rule holds draws it from its ranges conditioned on
        // the rule; a group that never meets it is left to the plant to refuse.
        for _ in 0..10_000 {
            let x: Vec<f64> = vars.iter().map(|v| out[&v.name]).collect();
            if (rule.holds)(&x) {
                break;
            }
            for v in &vars {
                if let Some(x) = draw_one(rng, v) {
                    out.insert(v.name.clone(), x);
                }
            }
        }
    }
    out
}

/// The Real outputs and locals of one run: the values after initialisation, then after every
/// step.
#[derive(Debug, Default, Clone)]
struct Trace {
    series: BTreeMap<String, Vec<f64>>,
}

impl Trace {
    fn of(&self, name: &str) -> &[f64] {
        self.series.get(name).map(Vec::as_slice).unwrap_or(&[])
    }
    /// max |x| over the run (0 for a missing name).
    fn max(&self, name: &str) -> f64 {
        self.of(name).iter().fold(0.0, |m, x| m.max(x.abs()))
    }
    fn highest(&self, name: &str) -> f64 {
        self.of(name)
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }
    fn lowest(&self, name: &str) -> f64 {
        self.of(name).iter().copied().fold(f64::INFINITY, f64::min)
    }
}

/// A plant's physical bounds on one run, from every Real parameter as read back from the FMU:
/// `Ok(n)` with the number of bounds checked, `Err` on a violation.
type Bounds = fn(&Draw, &Trace) -> Result<usize, String>;

fn param(p: &Draw, name: &str) -> f64 {
    p.get(name).copied().unwrap_or(f64::NAN)
}

/// The end-stop contact deflection `d` of a mass `m` entering a stop of stiffness `k` at up to
/// `v` under a force of up to `f`: the energy balance `k d² / 2 <= m v² / 2 + f d` (the stop's
/// damping and the viscous friction only take energy out).
fn contact_deflection(k: f64, m: f64, v: f64, f: f64) -> f64 {
    (f + (f * f + k * m * v * v).sqrt()) / k
}

/// Seed 002 (`fmu-plant/src/servo002.rs`):
/// - `|P_L| <= P_s` plus what the `g_limit` bleed lets through: beyond ±P_s the only flow that
///   still drives `P_L` outwards is the ram's `A |ẏ|` (the signed valve root reverses and the
///   leakage pulls back), and the bleed takes `g_limit (|P_L| - P_s)`, so
///   `|P_L| - P_s <= A max|ẏ| / g_limit` (not bounded for `g_limit = 0`);
/// - with end stops (`k_stop > 0`), `|y| <= y_stop + d`, the contact deflection `d` of
///   [`contact_deflection`] with `v = max|ẏ|` and `F = A max|P_L|`.
///
/// Tolerance: 5 % on the sampled `max|ẏ|` (it is read at the communication points only).
fn servo002_bounds(d: &Draw, t: &Trace) -> Result<usize, String> {
    let p = |n: &str| param(d, n);
    let (a, p_s, g) = (p("area"), p("p_s"), p("g_limit"));
    let (m, k, y_stop) = (p("m"), p("k_stop"), p("y_stop"));
    let (v, p_max, y_max) = (t.max("y_dot"), t.max("p_load"), t.max("y"));
    let mut checked = 0;
    if g > 0.0 {
        let allowed = p_s + 1.05 * a * v / g + 1e-6 * p_s;
        if p_max > allowed {
            return Err(format!(
                "|p_load| reached {p_max:e} Pa > p_s + A max|y_dot| / g_limit = {allowed:e} Pa"
            ));
        }
        checked += 1;
    }
    if k > 0.0 {
        let allowed = y_stop + 1.05 * contact_deflection(k, m, v, a * p_max) + 1e-9;
        if y_max > allowed {
            return Err(format!(
                "|y| reached {y_max:e} m > y_stop + contact deflection = {allowed:e} m"
            ));
        }
        checked += 1;
    }
    Ok(checked)
}

/// `ln v` for `v >= floor`, continued linearly below (slope `1/floor`): for a chamber volume
/// `v(y)` that the plant keeps above `floor`, `d/dt G(v) = v̇ / max(v, floor)`.
fn ln_floored(v: f64, floor: f64) -> f64 {
    if v >= floor {
        v.ln()
    } else {
        floor.ln() + (v - floor) / floor
    }
}

/// Seed 004 (`fmu-plant/src/cyl004.rs`). The chambers have no relief valve and no hard floor:
/// eqs. (2), (3) connect chamber i only to `p_s` and `p_t` (valve edges in series with the line
/// losses; the flow reverses with the drop, whatever the spool does) plus the anti-cavitation
/// inflow `g_cav (p_cav - p)` below `p_cav`, so these are the limits the model defines:
///
/// - **Supply side.** Above `P_i = max(p_s, p_cav, p_i(0))` every flow leaves chamber i and
///   only the piston raises its pressure: `ṗ1 <= -β A1 ẏ / V1`, `ṗ2 <= β A2 ẏ / V2`. With
///   `G1 = ln V1(y)`, `G2 = ln V2(y)` ([`ln_floored`] at the plant's volume floor
///   `1e-3 V_i0`), `p_i + β G_i(y)` does not increase while `p_i > P_i`. Over one step, with
///   `β` = `beta_eff` (the oil temperature is held over the step):
///   `p_i(k+1) <= max(P_i, p_i(k) + β (G_i(y_k) - G_i(y_k+1)), P_i + β (max G_i - G_i(y_k+1)))`,
///   the second term if `p_i` stayed above `P_i`, the third from the last time it was at
///   `P_i`, `max G_i` over the step's positions (the sampled ones widened by the distance
///   `h max|ẏ|` covers, or by the run's whole range of `y` if the piston's fastest mode is not
///   resolved, below). A flat `p_i <= p_s + tolerance` is *not* a property of this model: a
///   closed port (`k_v = 0`), an annulus larger than the bore (`A2 > A1`, an intensifier) or a
///   heavy piston reversing takes a chamber to many times `p_s` (94 p_s in one of these
///   draws), all of it compression.
/// - **Tank side**, the mirror image: below `L_i = min(p_t, p_cav, p_i(0))` every flow enters
///   chamber i, `p_i + β G_i(y)` does not decrease, and
///   `p_i(k+1) >= min(L_i, p_i(k) + β (G_i(y_k) - G_i(y_k+1)), L_i + β (min G_i - G_i(y_k+1)))`.
/// - **Vapour floor** (`g_cav > 0`): below `min(p_t, p_cav - A_i max|ẏ| / g_cav)` the valve
///   and the anti-cavitation inflow exceed what the piston can draw (`A_i |ẏ|`), so
///   `p_i >= min(p_i(0), p_t, p_cav - A_i max|ẏ| / g_cav)`. With `g_cav = 0` the model has no
///   floor (the linear oil column goes negative; the tank-side bound still holds).
/// - **Stroke** (`k_stop > 0`): `|y| <= y_stop + d`, the contact deflection `d` of
///   [`contact_deflection`] with `v = max|ẏ|` and `F = max|F_H|` (`f_d` stays 0: it has no
///   declared range, so the test does not drive it).
///
/// The floor and the stroke need the peak speed, which the outputs give only at the
/// communication points. The piston's fastest mode, `ω = sqrt((k_oil + k_stop)/M)` with the
/// oil columns' stiffness `k_oil = β_max (A1²/V1 + A2²/V2)` at the smallest volumes of the run,
/// turns `θ = ω h` per step; the sampled maximum of an oscillation is at least `cos(θ/2)` of
/// its peak, so `max|ẏ|` is taken `x 1.05 / cos(θ/2)` (5 % as for servo002), and for `θ > 1`
/// (about half the random sets: an oil column of a few cm³ behind a large piston) the two are
/// not checked: the samples cannot bound the speed between them (in such a set a chamber fell
/// 22 % further below `p_cav` than the sampled speed allows).
///
/// Tolerance of the per-step bounds: 1 % of the step's own change (`|Δp| + β |ΔG|`) and 1e-9
/// of the pressures: the plant's stiffness guard keeps every RK4 sub-step at `|λ dt| <= 1`,
/// where RK4's amplification is within 1 % of the exact one (0.375 against e^-1 = 0.368); the
/// largest excess seen over the draws is 5e-5 of a step's change.
fn cyl004_bounds(d: &Draw, t: &Trace) -> Result<usize, String> {
    let p = |n: &str| param(d, n);
    let (a1, a2, v10, v20) = (p("a1"), p("a2"), p("v10"), p("v20"));
    let (p_s, p_t, p_cav, g_cav) = (p("p_s"), p("p_t"), p("p_cav"), p("g_cav"));
    let (m, k_stop, y_stop) = (p("m"), p("k_stop"), p("y_stop"));
    let (y, y_dot, beta) = (t.of("y"), t.of("y_dot"), t.of("beta_eff"));
    let (y_lo, y_hi) = (t.lowest("y"), t.highest("y"));
    let k_oil = t.highest("beta_eff")
        * (a1 * a1 / (v10 + a1 * y_lo).max(1e-3 * v10)
            + a2 * a2 / (v20 - a2 * y_hi).max(1e-3 * v20));
    let theta = ((k_oil + k_stop.max(0.0)) / m).sqrt() * H;
    let resolved = theta <= 1.0;
    let speed = 1.05 / (0.5 * theta.min(1.0)).cos();
    let v = t.max("y_dot");
    // G_i(y) of chamber i.
    let g_of = |i: usize, y: f64| match i {
        0 => ln_floored(v10 + a1 * y, 1e-3 * v10),
        _ => ln_floored(v20 - a2 * y, 1e-3 * v20),
    };
    let mut checked = 0;
    for (i, (name, area)) in [("p1", a1), ("p2", a2)].into_iter().enumerate() {
        let g = |y: f64| g_of(i, y);
        let pc = t.of(name);
        let hi = p_s.max(p_cav).max(pc[0]);
        let lo = p_t.min(p_cav).min(pc[0]);
        for k in 0..pc.len() - 1 {
            let b = beta[k + 1];
            let (ga, gb) = (g(y[k]), g(y[k + 1]));
            let dy = if resolved {
                speed * H * y_dot[k].abs().max(y_dot[k + 1].abs())
            } else {
                y_hi - y_lo
            };
            let (e1, e2) = (g(y[k].min(y[k + 1]) - dy), g(y[k].max(y[k + 1]) + dy));
            let (g_min, g_max) = (e1.min(e2), e1.max(e2));
            let upper = hi.max(pc[k] + b * (ga - gb)).max(hi + b * (g_max - gb));
            let lower = lo.min(pc[k] + b * (ga - gb)).min(lo + b * (g_min - gb));
            let tol = 1e-2 * ((pc[k + 1] - pc[k]).abs() + b * (ga - gb).abs())
                + 1e-9 * pc[k].abs().max(hi.abs()).max(lo.abs());
            let at = (k + 1) as f64 * H;
            if pc[k + 1] > upper + tol {
                return Err(format!(
                    "{name} rose to {:e} Pa at t = {at} s, beyond the {upper:e} Pa that \
                     compressing the oil allows (from {:e} Pa; supply side max(p_s, p_cav, \
                     {name}_start) = {hi:e} Pa)",
                    pc[k + 1],
                    pc[k]
                ));
            }
            if pc[k + 1] < lower - tol {
                return Err(format!(
                    "{name} fell to {:e} Pa at t = {at} s, below the {lower:e} Pa that \
                     expanding the oil allows (from {:e} Pa; tank side min(p_t, p_cav, \
                     {name}_start) = {lo:e} Pa)",
                    pc[k + 1],
                    pc[k]
                ));
            }
        }
        checked += 2;
        if g_cav > 0.0 && resolved {
            let floor = pc[0].min(p_t).min(p_cav - speed * area * v / g_cav);
            let lowest = t.lowest(name);
            if lowest < floor - 1e-9 * p_s.max(floor.abs()) {
                return Err(format!(
                    "{name} fell to {lowest:e} Pa, below the vapour floor min({name}_start, \
                     p_t, p_cav - A max|y_dot| / g_cav) = {floor:e} Pa"
                ));
            }
            checked += 1;
        }
    }
    if k_stop > 0.0 && resolved {
        let y_max = t.max("y");
        let deflection = contact_deflection(k_stop, m, speed * v, t.max("f_h"));
        let allowed = y_stop + deflection + 1e-9;
        if y_max > allowed {
            return Err(format!(
                "|y| reached {y_max:e} m > y_stop + contact deflection = {allowed:e} m"
            ));
        }
        checked += 1;
    }
    Ok(checked)
}

const JOINTS: [&str; 3] = ["boom", "stick", "bucket"];

/// Seed 000 (`fmu-plant/src/excavator000.rs`, `hydraulics/src/{valve,cylinder}.rs`):
///
/// - **Pressures** `p1_*`, `p2_*` within `[p_vapour, p_relief]`, with no tolerance: the ideal
///   relief valves and the vapour floor are limits on the state (`valve::limit_rate` cuts the
///   rate at a limit, `valve::clamp` clamps the state after every RK4 sub-step), and the start
///   pressures are checked inside them.
/// - **Strokes** `x_*` within `[-d, stroke + d]` (with end stops, `k_stop > 0`), `d` the
///   contact deflection whose spring energy `k_stop d² / 2` the energy balance below leaves
///   for the stops at that sample.
/// - **Energy balance** at every sample. With `h(p) = β (e^z - 1 - z)`, `z = (p - p_t)/β`
///   (the energy of the oil column of eq. (2): `d/dt [V h(p)] = φ(p) q - (p - p_t) V̇`,
///   `φ = β (e^z - 1)`, `q` the net inflow), the storage
///   `Ψ = e_mech + Σ_stops k_stop d_i²/2 + Σ_chambers (V h(p) - p_t V)` obeys
///   `Ψ̇ <= Σ φ(p) q`: the joint and cylinder friction, the stops' damping (they only push),
///   the leakage and both pressure limits take energy out, a tank edge's flow has the sign of
///   `p_t - p`, and a supply edge passes `q >= 0` (load-holding checks) only below `p_s`.
///   Hence `Ψ(t) - Ψ(0) <= φ(p_s)/p_s e_pump(t)` (`e_pump = ∫ p_s q_supply`, the plant's own
///   integral). Valid while every chamber is above the plant's volume floor (0.1 of its dead
///   volume, 0.9 V_dead/A beyond a stop); a run that reaches it is not checked.
/// - Joint angles finite: every output is.
///
/// The switches of eqs. (56)-(57) (`unmodelled_on`, `disturbance_on`) are Booleans and stay
/// off. Tolerance of the balance: 1e-3 of the energies exchanged (pump, arm, oil), for the RK4
/// error of the three integrals. The balance is far from tight (the valve edges throttle most
/// of the pump's work), but not vacuous: with a tenth of the pump's energy it fails in 2 of the
/// 10 default runs.
fn excavator000_bounds(d: &Draw, t: &Trace) -> Result<usize, String> {
    let p = |n: &str| param(d, n);
    let (p_v, p_r, p_t, p_s) = (p("p_vapour"), p("p_relief"), p("p_tank"), p("p_supply"));
    let (beta, k) = (p("beta_e"), p("k_stop"));
    let mut checked = 0;
    for j in JOINTS {
        for c in ["p1", "p2"] {
            let n = format!("{c}_{j}");
            let (lo, hi) = (t.lowest(&n), t.highest(&n));
            if lo < p_v || hi > p_r {
                return Err(format!(
                    "{n} reached [{lo:e}, {hi:e}] Pa, outside [p_vapour, p_relief] = [{p_v:e}, \
                     {p_r:e}] Pa"
                ));
            }
            checked += 1;
        }
    }
    let h = |pr: f64| {
        let z = (pr - p_t) / beta;
        beta * (z.exp_m1() - z)
    };
    let r = beta * ((p_s - p_t) / beta).exp_m1() / p_s;
    let (e_mech, e_pump) = (t.of("e_mech"), t.of("e_pump"));
    let n = e_mech.len();
    // Per sample: the oil's storage and each cylinder's depth beyond its stroke.
    let mut oil = vec![0.0; n];
    let mut depth = vec![[0.0; 3]; n];
    for (i, j) in JOINTS.iter().enumerate() {
        let q = |s: &str| p(&format!("{s}_{j}"));
        let (a1, a2, stroke) = (q("a1"), q("a2"), q("stroke"));
        let (dead1, dead2) = (q("v_dead1"), q("v_dead2"));
        let (x, p1, p2) = (
            t.of(&format!("x_{j}")),
            t.of(&format!("p1_{j}")),
            t.of(&format!("p2_{j}")),
        );
        for s in 0..n {
            let (v1, v2) = (dead1 + a1 * x[s], dead2 + a2 * (stroke - x[s]));
            if v1 < 0.1 * dead1 || v2 < 0.1 * dead2 {
                return Ok(checked);
            }
            oil[s] += v1 * h(p1[s]) + v2 * h(p2[s]) - p_t * (v1 + v2);
            depth[s][i] = (-x[s]).max(x[s] - stroke).max(0.0);
        }
    }
    let stop = |s: usize| depth[s].iter().map(|d| 0.5 * k * d * d).sum::<f64>();
    for s in 1..n {
        // The energy the balance leaves for the stops.
        let available = r * e_pump[s] - (e_mech[s] - e_mech[0]) - (oil[s] - oil[0]) + stop(0);
        let tol =
            1e-3 * (r * e_pump[s] + (e_mech[s] - e_mech[0]).abs() + (oil[s] - oil[0]).abs()) + 1e-9;
        if k > 0.0 {
            let allowed = (2.0 * (available + tol).max(0.0) / k).sqrt();
            for (i, j) in JOINTS.iter().enumerate() {
                if depth[s][i] > allowed {
                    return Err(format!(
                        "x_{j} is {:e} m beyond its stroke at t = {} s, more than the {allowed:e} \
                         m contact deflection the energy balance allows",
                        depth[s][i],
                        s as f64 * H
                    ));
                }
            }
        }
        if stop(s) > available + tol {
            return Err(format!(
                "energy balance at t = {} s: arm {:e} J + oil {:e} J + stops {:e} J gained, \
                 more than the pump's {:e} J x {r}",
                s as f64 * H,
                e_mech[s] - e_mech[0],
                oil[s] - oil[0],
                stop(s) - stop(0),
                e_pump[s]
            ));
        }
    }
    checked += 1 + if k > 0.0 { 3 } else { 0 };
    Ok(checked)
}

struct Outcome {
    /// The plant's message when it refused the draw at set or initialisation (a defined error).
    refused: Option<String>,
    bounds_checked: usize,
    /// Steps run (fewer than the exercise's when the sub-step budget ran out).
    steps: usize,
}

/// Seed 001 (`fmu-plant/src/manip001.rs`): every chamber pressure stays in `[p_tank,
/// p_relief]` (the relief and the cavitation floor are limits on the state), with the sensor
/// noise's half-width `noise_p` on either side when the noise is on (a boolean, not drawn: off).
fn manip001_bounds(d: &Draw, t: &Trace) -> Result<usize, String> {
    let p = |n: &str| param(d, n);
    let (lo, hi) = (p("p_tank"), p("p_relief"));
    let tol = 1e-9 * hi;
    let mut checked = 0;
    for name in ["p11", "p12", "p21", "p22"] {
        let (min, max) = (t.lowest(name), t.highest(name));
        if min < lo - tol || max > hi + tol {
            return Err(format!(
                "{name} ranged over [{min:e}, {max:e}] Pa, outside [p_tank, p_relief] = \
                 [{lo:e}, {hi:e}] Pa"
            ));
        }
        checked += 1;
    }
    Ok(checked)
}

fn run_draw(
    lib: &Library,
    u: &Unpacked,
    d: &Draw,
    rng: &mut Rng,
    ex: &Exercise,
) -> Result<Outcome, String> {
    let mut inst = Instance::new(lib, "draw")?;
    // One fmi2SetReal for the whole draw: the layer checks the plant's cross-parameter rules on
    // the set as a whole, so the order of the parameters does not matter.
    let (vrs, xs): (Vec<u32>, Vec<f64>) = d
        .iter()
        .map(|(name, &x)| (u.var(name).expect("drawn from the model description").vr, x))
        .unzip();
    let refused = |message: String| Outcome {
        refused: Some(message),
        bounds_checked: 0,
        steps: 0,
    };
    // The plant's own consistency checks (e.g. y_start beyond the stops, a stiffness no
    // fixed-step plant can follow) may refuse the draw with fmi2Error and a message: a defined
    // outcome, counted.
    let logged_error = |log: &[(fmi2Status, String, String)]| {
        log.iter()
            .any(|(st, cat, _)| *st == fmi2Error && cat == "logStatusError")
    };
    if inst.set_reals(&vrs, &xs) != fmi2OK {
        let log = inst.sink.take();
        if !logged_error(&log) {
            return Err(format!(
                "fmi2SetReal refused the draw without a message: {log:?}"
            ));
        }
        let message = log.into_iter().map(|l| l.2).collect::<Vec<_>>().join("; ");
        return Ok(refused(message));
    }
    if let Err(e) = inst.init() {
        // `init` puts the instance's messages into the error.
        if !e.contains("logStatusError") {
            return Err(format!(
                "initialisation refused the draw without a message: {e}"
            ));
        }
        return Ok(refused(e));
    }
    // Every Real parameter as the FMU holds it: the bounds are computed from these, and the
    // drawn ones must read back as set.
    let params: Vec<&Variable> = u.reals("parameter");
    let pvrs: Vec<u32> = params.iter().map(|v| v.vr).collect();
    let mut pvals = vec![0.0; pvrs.len()];
    if inst.get_reals(&pvrs, &mut pvals) != fmi2OK {
        return Err(format!(
            "fmi2GetReal of the parameters: {:?}",
            inst.sink.take()
        ));
    }
    let read_back: Draw = params
        .iter()
        .zip(&pvals)
        .map(|(v, &x)| (v.name.clone(), x))
        .collect();
    for (name, &x) in d {
        if read_back[name].to_bits() != x.to_bits() {
            return Err(format!(
                "{name} = {x:e} set, {:e} read back",
                read_back[name]
            ));
        }
    }
    let watched: Vec<&Variable> = u
        .variables
        .iter()
        .filter(|v| v.kind == Kind::Real && (v.causality == "output" || v.causality == "local"))
        .collect();
    let vrs: Vec<u32> = watched.iter().map(|v| v.vr).collect();
    let substeps_vr = u
        .var("n_substeps")
        .filter(|v| v.kind == Kind::Integer)
        .map(|v| v.vr);
    let commands: Vec<&Variable> = u
        .reals("input")
        .into_iter()
        .filter(|v| v.min.is_some() && v.max.is_some())
        .collect();
    let mut vals = vec![0.0; vrs.len()];
    let mut trace = Trace::default();
    let (mut hold, mut substeps, mut steps) = (0, 0_i64, 0);
    for k in 0..=ex.steps {
        if k > 0 {
            if substeps > SUBSTEP_BUDGET {
                break;
            }
            if hold == 0 {
                hold = 10 + (rng.next_u64() % 40) as usize;
                for c in &commands {
                    let x = rng.uniform(c.min.unwrap_or(-1.0), c.max.unwrap_or(1.0));
                    if inst.set_reals(&[c.vr], &[x]) != fmi2OK {
                        return Err(format!("{} = {x} refused: {:?}", c.name, inst.sink.take()));
                    }
                }
            }
            hold -= 1;
            let t = (k - 1) as f64 * H;
            let st = inst.do_step(t, H);
            if st != fmi2OK {
                return Err(format!(
                    "fmi2DoStep at t = {t} s returned {st}: {:?}",
                    inst.sink.take()
                ));
            }
            steps = k;
            if let Some(vr) = substeps_vr {
                let mut n = [0];
                if inst.get_integers(&[vr], &mut n) != fmi2OK {
                    return Err(format!("fmi2GetInteger: {:?}", inst.sink.take()));
                }
                substeps += i64::from(n[0]);
            }
        }
        if inst.get_reals(&vrs, &mut vals) != fmi2OK {
            return Err(format!("fmi2GetReal: {:?}", inst.sink.take()));
        }
        for (v, &x) in watched.iter().zip(&vals) {
            if !x.is_finite() {
                return Err(format!("{} = {x} at t = {} s", v.name, k as f64 * H));
            }
            trace.series.entry(v.name.clone()).or_default().push(x);
        }
    }
    let bounds_checked = match ex.bounds {
        Some(b) => b(&read_back, &trace)?,
        None => 0,
    };
    Ok(Outcome {
        refused: None,
        bounds_checked,
        steps,
    })
}

/// The gist of a refusal message: its first words, numbers elided.
fn reason(message: &str) -> String {
    let text = message
        .rsplit("fmi2ExitInitializationMode: ")
        .next()
        .unwrap_or(message);
    let text = text.rsplit("fmi2SetReal: ").next().unwrap_or(text);
    let number = |w: &str| {
        w.trim_matches(|c: char| !c.is_ascii_alphanumeric())
            .parse::<f64>()
            .is_ok()
    };
    text.split_whitespace()
        .take(6)
        .map(|w| if number(w) { "_" } else { w })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The plants: scenario plants and the `fmu-plant` crate's models (a new plant module adds its
/// model here).
fn plants() -> Vec<String> {
    let mut out = plant_identifiers();
    for id in [
        fmu_plant::boom003::Boom003::INFO.identifier,
        fmu_plant::servo002::Servo002::INFO.identifier,
        fmu_plant::cyl004::Cyl004::INFO.identifier,
        fmu_plant::excavator000::Excavator000::INFO.identifier,
    ] {
        if !out.iter().any(|x| x == id) {
            out.push(id.to_owned());
        }
    }
    out.sort();
    out
}

#[test]
fn random_parameters_and_commands_stay_finite_and_physical() {
    let Some(_) = require_fmus() else { return };
    assert!(
        !plant_identifiers().is_empty(),
        "no scenario in dist/ names a plant"
    );
    let plants = plants();
    let draws = env_or("FMI_HOST_ROBUSTNESS_DRAWS", DEFAULT_DRAWS);
    let seed = env_or("FMI_HOST_ROBUSTNESS_SEED", 0x5eed_0002_u64);
    let only = std::env::var("FMI_HOST_ROBUSTNESS_ONLY").unwrap_or_default();
    let mut failures = Vec::new();
    let mut summary = Vec::new();
    let mut seen = Vec::new();
    for path in dist_fmus() {
        let u = Unpacked::new(&path).unwrap();
        if !plants.contains(&u.identifier) || !(only.is_empty() || u.identifier == only) {
            continue;
        }
        seen.push(u.identifier.clone());
        let started = std::time::Instant::now();
        let lib = Library::load(&u.library(), &u.guid, Some(&u.resource_uri())).unwrap();
        let params = u.reals("parameter");
        let ex = exercise(&u.identifier);
        let wanted = (draws * ex.share / 100).max(1);
        let mut rng = Rng::new(seed);
        let (mut attempts, mut runs, mut refused, mut failed) = (0, 0, 0, 0);
        let (mut bounds_checked, mut cut_short, mut steps_run) = (0, 0, 0);
        let mut reasons = BTreeMap::<String, usize>::new();
        while runs < wanted && attempts < wanted * MAX_ATTEMPTS_PER_RUN {
            attempts += 1;
            let d = draw(&mut rng, &params, &ex);
            match run_draw(&lib, &u, &d, &mut rng, &ex) {
                Ok(Outcome {
                    refused: Some(why), ..
                }) => {
                    refused += 1;
                    *reasons.entry(reason(&why)).or_default() += 1;
                }
                Ok(o) => {
                    runs += 1;
                    bounds_checked += o.bounds_checked;
                    cut_short += usize::from(o.steps < ex.steps);
                    steps_run += o.steps;
                }
                Err(e) => {
                    runs += 1;
                    failed += 1;
                    if failures.len() < 10 {
                        failures.push(format!(
                            "{} draw {attempts}: {e}\n    draw: {d:?}",
                            u.identifier
                        ));
                    }
                }
            }
        }
        let note = if ex.bounds.is_some() {
            format!("{bounds_checked} physical bounds checked")
        } else {
            "no physical bounds registered: finiteness only".to_owned()
        };
        let mut reasons: Vec<(String, usize)> = reasons.into_iter().collect();
        reasons.sort_by_key(|(_, n)| std::cmp::Reverse(*n));
        let reasons: Vec<String> = reasons
            .iter()
            .take(3)
            .map(|(why, n)| format!("{n} {why} ..."))
            .collect();
        let cut = if cut_short > 0 {
            format!(
                " ({cut_short} cut short by the sub-step budget: {steps_run} of {} steps)",
                (runs - failed) * ex.steps
            )
        } else {
            String::new()
        };
        summary.push(format!(
            "{}: {attempts} draws, {refused} refused by the plant's own checks, {runs} run x \
             {} steps{cut}, {failed} failed, {note} ({:.1} s)\n    most refused: {}",
            u.identifier,
            ex.steps,
            started.elapsed().as_secs_f64(),
            reasons.join("; ")
        ));
        // The plant must accept enough draws, or the bounds would be checked on little.
        if runs < wanted {
            failures.push(format!(
                "{}: {refused} of {attempts} draws refused; the test would check little",
                u.identifier
            ));
        }
    }
    println!("robustness (seed {seed:#x}):\n  {}", summary.join("\n  "));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    if only.is_empty() {
        seen.sort();
        assert_eq!(seen, plants, "a plant without its FMU in dist/");
    }
}

fn trace(columns: &[(&str, &[f64])]) -> Trace {
    Trace {
        series: columns
            .iter()
            .map(|(name, x)| (name.to_string(), x.to_vec()))
            .collect(),
    }
}

fn params(values: &[(&str, f64)]) -> Draw {
    values.iter().map(|&(k, v)| (k.to_owned(), v)).collect()
}

/// The bounds can fail: servo002's pressure bound on a trace beyond it.
#[test]
fn the_servo002_bounds_can_fail() {
    let d = params(&[
        ("area", 1e-4),
        ("p_s", 1e7),
        ("g_limit", 1e-9),
        ("m", 10.0),
        ("k_stop", 1e8),
        ("y_stop", 0.1),
    ]);
    let t = |p: f64, y: f64| {
        trace(&[
            ("y_dot", &[0.0, 1.0]),
            ("p_load", &[0.0, p]),
            ("y", &[0.0, y]),
        ])
    };
    assert_eq!(servo002_bounds(&d, &t(1e7, 0.1)), Ok(2));
    assert!(servo002_bounds(&d, &t(1e7 + 2e5, 0.1)).is_err());
    assert!(servo002_bounds(&d, &t(1e7, 0.2)).is_err());
}

/// cyl004's bounds pass a consistent trace and fail each kind of excess: a pressure above the
/// supply side or below the tank side that the piston's motion does not explain, a pressure
/// below the vapour floor, a piston beyond its stop and contact deflection.
#[test]
fn the_cyl004_bounds_can_fail() {
    // 10 t on oil columns and a stop of 1e8 N/m: ω = 101 rad/s, resolved by the 1 ms step.
    let d = params(&[
        ("a1", 5e-4),
        ("a2", 2.5e-4),
        ("v10", 1e-4),
        ("v20", 1e-4),
        ("p_s", 5e6),
        ("p_t", 0.0),
        ("p_cav", 0.0),
        ("g_cav", 1e-9),
        ("m", 1e4),
        ("k_stop", 1e8),
        ("y_stop", 0.1),
    ]);
    let beta = [1e9; 3];
    let t = |y: [f64; 3], p1: [f64; 3], p2: [f64; 3]| {
        trace(&[
            ("y", &y),
            ("y_dot", &[0.0; 3]),
            ("p1", &p1),
            ("p2", &p2),
            ("f_h", &[0.0; 3]),
            ("beta_eff", &beta),
        ])
    };
    let rest = t([0.0; 3], [1e6; 3], [2e6; 3]);
    assert_eq!(cyl004_bounds(&d, &rest), Ok(7));
    // At the supply pressure with the piston still: fine; beyond it: compression it is not.
    assert!(cyl004_bounds(&d, &t([0.0; 3], [1e6, 5e6, 5e6], [2e6; 3])).is_ok());
    let e = cyl004_bounds(&d, &t([0.0; 3], [1e6, 5e6, 5.2e6], [2e6; 3])).unwrap_err();
    assert!(e.contains("p1 rose"), "{e}");
    // Retracting 1 mm compresses chamber 1 by beta ln(V1(0)/V1(-1 mm)) = 5.0 MPa above p_s.
    let dp = 1e9 * (1e-4_f64 / (1e-4 - 5e-4 * 1e-3)).ln();
    let y = [0.0, 0.0, -1e-3];
    assert!(cyl004_bounds(&d, &t(y, [1e6, 5e6, 5e6 + 0.98 * dp], [2e6, 2e6, 1e6])).is_ok());
    assert!(cyl004_bounds(&d, &t(y, [1e6, 5e6, 5e6 + 1.05 * dp], [2e6, 2e6, 1e6])).is_err());
    // Below the tank with nothing expanding the chamber.
    let e = cyl004_bounds(&d, &t([0.0; 3], [1e6; 3], [2e6, 0.0, -1e5])).unwrap_err();
    assert!(e.contains("p2 fell"), "{e}");
    // Extending 1 mm expands chamber 2 (the tank side allows -2.5 MPa) but at 1 m/s the
    // anti-cavitation inflow holds it above p_cav - A2 max|y_dot| / g_cav = -0.25 MPa.
    let mut below = t([0.0, 0.0, 1e-3], [1e6; 3], [2e6, 0.0, -1e6]);
    below.series.insert("y_dot".into(), vec![0.0, 0.0, 1.0]);
    let e = cyl004_bounds(&d, &below).unwrap_err();
    assert!(e.contains("vapour floor"), "{e}");
    // With 10 kg the mode (3.2 rad per step) is not resolved: the floor is not checked.
    let mut light = d.clone();
    light.insert("m".into(), 10.0);
    assert_eq!(cyl004_bounds(&light, &below), Ok(4));
    // Beyond the stop: the deflection allows sqrt(m/k) v = 10 mm at 1 m/s without force.
    let mut beyond = t([0.0, 0.1, 0.109], [1e6; 3], [2e6; 3]);
    beyond.series.insert("y_dot".into(), vec![0.0, 1.0, 0.0]);
    let mut roomy = d.clone();
    roomy.insert("v10".into(), 1.0);
    roomy.insert("v20".into(), 1.0);
    assert_eq!(cyl004_bounds(&roomy, &beyond), Ok(7));
    beyond.series.insert("y".into(), vec![0.0, 0.1, 0.112]);
    let e = cyl004_bounds(&roomy, &beyond).unwrap_err();
    assert!(e.contains("|y| reached"), "{e}");
}

/// The excavator's bounds pass a trace at rest and fail a pressure beyond a limit, a cylinder
/// beyond its stroke by more than the energy available allows, and energy from nowhere.
#[test]
fn the_excavator000_bounds_can_fail() {
    let mut d = params(&[
        ("p_vapour", -1e5),
        ("p_relief", 35e6),
        ("p_tank", 0.0),
        ("p_supply", 31.5e6),
        ("beta_e", 1e9),
        ("k_stop", 1e9),
    ]);
    for j in JOINTS {
        for (n, x) in [
            ("a1", 8.6e-3),
            ("a2", 4.8e-3),
            ("stroke", 0.745),
            ("v_dead1", 3e-4),
            ("v_dead2", 3e-4),
        ] {
            d.insert(format!("{n}_{j}"), x);
        }
    }
    let columns = |over: &[(&str, [f64; 3])]| {
        let mut t = Trace::default();
        for j in JOINTS {
            t.series.insert(format!("x_{j}"), vec![0.4; 3]);
            t.series.insert(format!("p1_{j}"), vec![2e7; 3]);
            t.series.insert(format!("p2_{j}"), vec![2e6; 3]);
        }
        t.series.insert("e_mech".into(), vec![1e4; 3]);
        t.series.insert("e_pump".into(), vec![0.0; 3]);
        for (n, x) in over {
            t.series.insert(n.to_string(), x.to_vec());
        }
        t
    };
    assert_eq!(excavator000_bounds(&d, &columns(&[])), Ok(10));
    let e = excavator000_bounds(&d, &columns(&[("p1_stick", [2e7, 3.6e7, 2e7])])).unwrap_err();
    assert!(e.contains("p1_stick"), "{e}");
    // 1 kJ of pump work, all of it into the stop: 1.4 mm; 2 mm is too far.
    let pumped = [0.0, 500.0, 1000.0];
    let x = |end: f64| [0.745, 0.745, 0.745 + end];
    assert!(
        excavator000_bounds(&d, &columns(&[("e_pump", pumped), ("x_boom", x(1.3e-3))])).is_ok()
    );
    let e =
        excavator000_bounds(&d, &columns(&[("e_pump", pumped), ("x_boom", x(2e-3))])).unwrap_err();
    assert!(e.contains("x_boom"), "{e}");
    // The arm gains 10 J with no pump work.
    let e = excavator000_bounds(&d, &columns(&[("e_mech", [1e4, 1e4, 1e4 + 10.0])])).unwrap_err();
    assert!(e.contains("energy balance"), "{e}");
}
