//! Closed-loop tests of controllers that run their scenario files in the in-process master
//! (`fmu_pack::master`, held equal to the harness by tests/conformance/test_third_master.py),
//! instead of re-stating the scenario in a hand-written loop: the reference, the coupling, the
//! payload and the start come from the file, and a test changes only what it is about (an
//! override) and reads what it checks (extra recorded signals).

use fmu_pack::master::{self, Run, Setup};
use fmu_pack::registry::{self, Entry};
use fmu_pack::scenario::{Param, Scenario};

const DEG: f64 = core::f64::consts::PI / 180.0;

fn scenario(models: &[Entry], id: &str) -> Scenario {
    fmu_pack::scenarios::load(models)
        .unwrap()
        .into_iter()
        .find(|s| s.id == id)
        .unwrap_or_else(|| panic!("no scenario {id}"))
}

/// Runs scenario `id` with `overrides` ((component, variable, value)), recording `extra` too.
fn run(id: &str, overrides: &[(&str, &str, Param)], extra: &[&str]) -> (Scenario, Run) {
    let models = registry::models();
    let sc = scenario(&models, id);
    let overrides: Vec<(String, String, Param)> = overrides
        .iter()
        .map(|(c, v, p)| (c.to_string(), v.to_string(), p.clone()))
        .collect();
    let extra: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    let run = master::run(&sc, &models, &fmu_pack::default_root(), &overrides, &extra)
        .unwrap_or_else(|e| panic!("{id}: {e}"));
    (sc, run)
}

/// Runs scenario `id` as `setup` says.
fn run_setup(id: &str, setup: Setup) -> (Scenario, Run) {
    let models = registry::models();
    let sc = scenario(&models, id);
    let run = master::run_with(&sc, &models, &fmu_pack::default_root(), &setup)
        .unwrap_or_else(|e| panic!("{id}: {e}"));
    (sc, run)
}

/// |e| statistics of `measured − reference` over the recorded points after `after` seconds
/// (t0 included when `after` < 0): max, mean and the spread of |e| (seed 002's M_e, μ, σ).
#[derive(Debug, Clone, Copy)]
struct Stats {
    max: f64,
    mean: f64,
    std_abs: f64,
}

fn stats(run: &Run, reference: &str, measured: &str, after: f64) -> Stats {
    let e: Vec<f64> = run
        .signal(measured)
        .iter()
        .zip(run.signal(reference))
        .zip(&run.time)
        .filter(|(_, &t)| t > after + 1e-9)
        .map(|((y, r), _)| (y - r).abs())
        .collect();
    let n = e.len() as f64;
    let mean = e.iter().sum::<f64>() / n;
    Stats {
        max: e.iter().fold(0.0, |m: f64, x| m.max(*x)),
        mean,
        std_abs: (e.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt(),
    }
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

fn metric(sc: &Scenario, run: &Run, axis: &str, name: &str) -> f64 {
    run.metrics(sc).unwrap()[axis][name]
}

/// Seed 003 (boom on the LUDV valve, 400 kg payload, one 20 s period): the ARC's peak error is
/// below the paper's 4° and below the PID's and the ablation's (no dead-band inverse), and its
/// estimates stay inside their projection bounds at every sample.
#[test]
fn boom003_arc_beats_pid_and_ablation_within_bounds() {
    let estimates: Vec<String> = (1..=3)
        .flat_map(|i| ["hat", "min", "max"].map(|s| format!("controller.q{i}_{s}")))
        .collect();
    let estimates: Vec<&str> = estimates.iter().map(String::as_str).collect();
    let (sc, arc) = run("boom003_sine_arc", &[], &estimates);
    let (sc_nodbi, nodbi) = run("boom003_sine_arc_nodbi", &[], &[]);
    let (sc_pid, pid) = run("boom003_sine_pid", &[], &[]);
    let peak = |sc: &Scenario, r: &Run| metric(sc, r, "theta", "max_abs_error");
    let (arc_peak, nodbi_peak, pid_peak) = (
        peak(&sc, &arc),
        peak(&sc_nodbi, &nodbi),
        peak(&sc_pid, &pid),
    );
    println!(
        "peak |e| (deg): ARC {:.3}, without the dead-band inverse {:.3}, PID {:.3}",
        arc_peak / DEG,
        nodbi_peak / DEG,
        pid_peak / DEG
    );
    assert!(arc_peak < 4.0 * DEG, "ARC peak {} deg", arc_peak / DEG);
    assert!(arc_peak < pid_peak, "ARC {arc_peak} vs PID {pid_peak} rad");
    assert!(
        arc_peak < nodbi_peak,
        "ARC {arc_peak} vs no DBI {nodbi_peak} rad"
    );
    for i in 1..=3 {
        let q = arc.signal(&format!("controller.q{i}_hat"));
        let lo = arc.signal(&format!("controller.q{i}_min"));
        let hi = arc.signal(&format!("controller.q{i}_max"));
        for (k, ((q, lo), hi)) in q.iter().zip(lo).zip(hi).enumerate() {
            assert!(
                lo <= q && q <= hi,
                "t = {}: q{i} = {q} outside [{lo}, {hi}]",
                arc.time[k]
            );
        }
    }
    // The ablation is the same scenario with one parameter changed: as an override it gives
    // the same run.
    let (_, nodbi_override) = run(
        "boom003_sine_arc",
        &[("controller", "dead_band_inverse", Param::Boolean(false))],
        &[],
    );
    assert_eq!(
        nodbi_override.signal("controller.theta_meas"),
        nodbi.signal("controller.theta_meas")
    );
}

// ----- seed 002: the servo's PID, BLBAC and AC on servo002 --------------------------------

/// Seed 002's |e| of the scenario's one axis.
fn servo_stats(run: &Run, after: f64) -> Stats {
    stats(run, "reference.r", "plant.y", after)
}

/// The PID scenario from rest (no start velocity or load pressure), with `setup`'s changes.
fn pid_from_rest(setup: Setup) -> Run {
    let setup = setup
        .with("plant", "y_dot_start", Param::Real(0.0))
        .with("plant", "p_load_start", Param::Real(0.0))
        .record(&["controller.u"]);
    run_setup("servo_sine_pid", setup).1
}

/// Bounds on |e| after the start-up transient (t > 0.2 s) of the PID from rest. Measured
/// (h = ts = 1 ms) in the earlier hand-written loop: max 2.34 mm, mean 1.36 mm; P only gives a
/// max of 7.7 mm, kp / 2 4.6 mm, the derivative on the measurement 12.4 mm.
const PID_BOUND_AFTER: f64 = 3.5e-3;
const PID_BOUND_MEAN: f64 = 2.0e-3;
/// Over the whole run, including the start, where the reference starts at 0.94 m/s with the
/// load at rest and the command saturates (measured max 14.9 mm): a sanity bound.
const PID_BOUND_WHOLE: f64 = 20e-3;

/// The paper's PID tracks its sine on the seed-002 plant from rest; the bound is what this
/// plant and controller achieve with margin (the paper reports Me = 5.95 mm for its plant).
#[test]
fn servo002_pid_tracks_the_sine_from_rest() {
    let run = pid_from_rest(Setup::default());
    let (after, whole) = (servo_stats(&run, 0.2), servo_stats(&run, -1.0));
    println!("PID from rest: after 0.2 s {after:?}; whole run {whole:?}");
    assert!(after.max < PID_BOUND_AFTER, "{after:?}");
    assert!(after.mean < PID_BOUND_MEAN, "{after:?}");
    assert!(whole.max < PID_BOUND_WHOLE, "{whole:?}");
    assert!(max_abs(run.signal("controller.u")) <= 10.0);
}

/// The bounds are not tautological: halving kp, dropping I and D, or taking the derivative
/// on the measurement only (losing the reference velocity) all break them.
#[test]
fn servo002_weaker_pids_fail_the_bound() {
    let kp = Param::Real(1000.0);
    for (name, setup) in [
        (
            "P only",
            Setup::default()
                .with("controller", "ki", Param::Real(0.0))
                .with("controller", "kd", Param::Real(0.0)),
        ),
        ("kp / 2", Setup::default().with("controller", "kp", kp)),
        (
            "derivative on the measurement",
            Setup::default().with("controller", "derivative_source", Param::Integer(2)),
        ),
    ] {
        let after = servo_stats(&pid_from_rest(setup), 0.2);
        println!("{name}: {after:?}");
        assert!(after.max > PID_BOUND_AFTER, "{name}: {after:?}");
    }
}

/// What a BLBAC run saw at every communication point: barrier violations of y against the
/// constraint, the smallest margin to it, the largest barrier term, the flags, the estimates.
#[derive(Debug)]
struct Seen {
    violations: usize,
    min_margin: f64,
    barrier: f64,
    flags: i64,
    theta_abs: [f64; 2],
}

const BLBAC_SIGNALS: [&str; 7] = [
    "controller.kcl",
    "controller.kcu",
    "controller.barrier",
    "controller.barrier_flags",
    "controller.theta_hat1",
    "controller.theta_hat2",
    "controller.u",
];

fn blbac_seen(run: &Run) -> Seen {
    let y = run.signal("plant.y");
    let (lo, hi) = (run.signal("controller.kcl"), run.signal("controller.kcu"));
    // From the first step on (the controller's outputs at t0 are its initialisation's).
    let k = 1..y.len();
    Seen {
        violations: k
            .clone()
            .filter(|&i| !(lo[i] < y[i] && y[i] < hi[i]))
            .count(),
        min_margin: k
            .clone()
            .map(|i| (y[i] - lo[i]).min(hi[i] - y[i]))
            .fold(f64::INFINITY, f64::min),
        barrier: max_abs(&run.signal("controller.barrier")[1..]),
        flags: run.signal("controller.barrier_flags")[1..]
            .iter()
            .fold(0, |f, x| f | *x as i64),
        theta_abs: [
            max_abs(run.signal("controller.theta_hat1")),
            max_abs(run.signal("controller.theta_hat2")),
        ],
    }
}

fn blbac(id: &str, setup: Setup) -> (Run, Seen) {
    let setup = Setup {
        log_events: true,
        ..setup
    }
    .record(&BLBAC_SIGNALS);
    let run = run_setup(id, setup).1;
    let seen = blbac_seen(&run);
    (run, seen)
}

/// The BLBAC on the sine (h = ts = 1 ms, on the reference): far inside Table 2's BLBAC row
/// (3.6420 / 1.2018 / 0.6657 mm; measured in the earlier hand-written loop 0.145 / 0.082 /
/// 0.045 mm, and the bounds are those with margin), and the barrier is never left.
#[test]
fn servo002_blbac_tracks_the_sine_inside_the_barrier() {
    let (run, seen) = blbac("servo_sine_blbac", Setup::default());
    let whole = servo_stats(&run, -1.0);
    println!("BLBAC, sine: {whole:?}; {seen:?}");
    assert!(whole.max < 0.3e-3, "{whole:?}");
    assert!(whole.mean < 0.15e-3, "{whole:?}");
    assert!(whole.std_abs < 0.1e-3, "{whole:?}");
    assert!(max_abs(run.signal("controller.u")) <= 10.0);
    assert_eq!(seen.violations, 0);
    assert_eq!(seen.flags, 0, "a barrier was left: {:?}", run.log);
    // The constraint is 20 mm away from the reference at its closest.
    assert!(seen.min_margin > 0.015, "{seen:?}");
    assert!(seen.barrier < 1e-3, "{seen:?}");
    assert!(
        run.log.iter().all(|(_, r)| !r.message.contains("barrier")),
        "{:?}",
        run.log
    );
}

/// The multi-sine (scaled by 0.1) with the scenario's constant constraint −12.5 / +15 mm:
/// inside Table 3's BLBAC row scaled by 0.1 (0.7453 / 0.15223 / 0.16674 mm; measured in the
/// earlier loop 0.189 / 0.034 / 0.030 mm).
#[test]
fn servo002_blbac_tracks_the_multisine() {
    let (run, seen) = blbac("servo_multisine_blbac", Setup::default());
    let whole = servo_stats(&run, -1.0);
    println!("BLBAC, multi-sine: {whole:?}; {seen:?}");
    assert_eq!(seen.violations, 0);
    assert_eq!(seen.flags, 0, "{:?}", run.log);
    assert!(whole.max < 0.5e-3, "{whole:?}");
    assert!(whole.mean < 0.1e-3, "{whole:?}");
    assert!(whole.std_abs < 0.08e-3, "{whole:?}");
    assert!(seen.min_margin > 4e-3, "{seen:?}");
}

/// The estimates stay tiny on the nominal plant (with p = 2 the law is cubic in the small
/// errors), with the multi-sine's constant constraint on both references; with a plant whose
/// friction is twice the nominal (dB/m = 5 1/s) and a large gamma2 the estimate finds it.
#[test]
fn servo002_blbac_estimates_stay_bounded() {
    let constant = || {
        Setup::default()
            .with("controller", "kcl_a", Param::Real(-0.1))
            .with("controller", "kcl_b", Param::Real(0.0))
            .with("controller", "kcu_a", Param::Real(0.12))
            .with("controller", "kcu_b", Param::Real(0.0))
    };
    for id in ["servo_sine_blbac", "servo_multisine_blbac"] {
        let (_, seen) = blbac(id, constant());
        println!("{id}, nominal plant: |theta_hat| <= {:?}", seen.theta_abs);
        assert!(
            seen.theta_abs[0] < 1e-3 && seen.theta_abs[1] < 1e-3,
            "{seen:?}"
        );
    }
    let (run, _) = blbac(
        "servo_sine_blbac",
        Setup::default()
            .with("controller", "gamma2", Param::Real(2e6))
            .with("plant", "b_visc", Param::Real(2000.0)),
    );
    let last = |s: &str| *run.signal(s).last().unwrap();
    let theta = [last("controller.theta_hat1"), last("controller.theta_hat2")];
    println!("BLBAC, plant B = 2000 N.s/m, gamma2 = 2e6: theta_hat = {theta:?}");
    assert!((theta[1] - 5.0).abs() < 1.0, "{theta:?}");
    assert!(theta[0].abs() < 1.0, "{theta:?}");
}

/// Under a Jacobi master (the plant applies each command one step late, as in libcosim) the
/// law's timing is off by a step and the errors grow a hundredfold; the scenario's Jacobi
/// parameter t_delay = h predicts across the delay and brings them back (measured in the
/// earlier loop 17 mm and 0.35 mm).
#[test]
fn servo002_blbac_t_delay_compensates_a_jacobi_master() {
    let jacobi = Setup {
        jacobi: true,
        ..Setup::default()
    };
    let late = run_setup(
        "servo_sine_blbac",
        jacobi
            .clone()
            .with("controller", "t_delay", Param::Real(0.0)),
    )
    .1;
    let compensated = run_setup("servo_sine_blbac", jacobi).1;
    let (late, compensated) = (servo_stats(&late, -1.0), servo_stats(&compensated, -1.0));
    println!("BLBAC in a Jacobi master: t_delay = 0 {late:?}; t_delay = h {compensated:?}");
    assert!(late.max > 5e-3, "{late:?}");
    assert!(compensated.max < 0.5e-3, "{compensated:?}");
}

const AC_ESTIMATES: [&str; 4] = [
    "controller.theta_hat1",
    "controller.theta_hat2",
    "controller.theta_hat3",
    "controller.u",
];

/// The AC on the sine (h = ts = 1 ms, on the reference): within Table 2's AC row (4.6490 /
/// 2.3758 / 1.1622 mm; measured in the earlier loop 3.13 / 1.17 / 0.94 mm, the bounds are those
/// with margin).
#[test]
fn servo002_ac_tracks_the_sine() {
    let (_, run) = run_setup("servo_sine_ac", Setup::default().record(&AC_ESTIMATES));
    let whole = servo_stats(&run, -1.0);
    println!("AC, sine: {whole:?}");
    assert!(whole.max < 4e-3, "{whole:?}");
    assert!(whole.mean < 1.6e-3, "{whole:?}");
    assert!(whole.std_abs < 1.3e-3, "{whole:?}");
    assert!(max_abs(run.signal("controller.u")) <= 10.0);
    // Bounded estimates.
    for (s, m) in AC_ESTIMATES[..3].iter().zip([4e6, 1e4, 200.0]) {
        assert!(
            max_abs(run.signal(s)) < m,
            "{s}: {}",
            max_abs(run.signal(s))
        );
    }
}

/// The multi-sine scaled by 0.1 against Table 3's AC row scaled by 0.1 (1.0341 / 0.21917 /
/// 0.26114 mm; measured in the earlier loop 0.91 / 0.45 / 0.28 mm: the max is met, the mean is
/// twice the paper's). The bounds are those with margin.
#[test]
fn servo002_ac_tracks_the_multisine() {
    let (_, run) = run_setup("servo_multisine_ac", Setup::default());
    let whole = servo_stats(&run, -1.0);
    println!("AC, multi-sine: {whole:?}");
    assert!(whole.max < 1.3e-3, "{whole:?}");
    assert!(whole.mean < 0.65e-3, "{whole:?}");
    assert!(whole.std_abs < 0.4e-3, "{whole:?}");
}

/// With a plant whose friction is twice the nominal the AC's estimates stay finite.
#[test]
fn servo002_ac_estimates_stay_finite_on_a_heavier_friction() {
    let (_, run) = run_setup(
        "servo_sine_ac",
        Setup::default()
            .with("plant", "b_visc", Param::Real(2000.0))
            .record(&AC_ESTIMATES),
    );
    for s in &AC_ESTIMATES[..3] {
        assert!(run.signal(s).iter().all(|x| x.is_finite()), "{s}");
    }
}

// ----- seed 004: the cylinder's FL cascades and PIDs on cyl004 ----------------------------

/// RMSE and peak of e = y − x_d (m) at every communication point after the start, and the
/// largest |u| (V), of a seed-004 scenario.
#[derive(Debug, Clone, Copy)]
struct Track {
    rmse: f64,
    max: f64,
    u_max: f64,
}

fn cyl004(id: &str, setup: Setup) -> Track {
    let (_, run) = run_setup(id, setup.record(&["controller.u"]));
    let e: Vec<f64> = run
        .signal("plant.y")
        .iter()
        .zip(run.signal("reference.r"))
        .skip(1)
        .map(|(y, r)| y - r)
        .collect();
    let track = Track {
        rmse: (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt(),
        max: max_abs(&e),
        u_max: max_abs(&run.signal("controller.u")[1..]),
    };
    println!("{id}: {track:?}");
    track
}

/// The FL cascades on the 0.08 m / 8.3 s sine, h = ts = 0.5 ms. At the reference temperature
/// the analytic inverse is the plant's own model (ideal valve), so the loop is almost exactly
/// linear and the error is far below the paper's (Table 8, 30 °C analytical: RMSE 1.63e-4,
/// peak 5.4e-4 m; measured in the earlier loop 3.0e-7 / 8.4e-7 m). At 20 °C the nominal model
/// is off (B, β, K_v move with the oil) and the error grows. The paper's network, which is
/// Ω ≈ 0.55-0.85 b⁻¹ on this plant's states, leaves a force error in the inner loop (measured
/// 2.4e-4 / 4.4e-4 m at 30 °C, against the paper's 1.26e-4 / 2.8e-4 m on its rig); the network
/// retrained on this plant (`retrained.json`) is inside the paper's figure. A real servo
/// valve's lag (80 Hz) does not destabilise the cascade.
#[test]
fn cyl004_fl_cascades_track_the_sine() {
    let fl = cyl004("cyl004_sine_30c_fl", Setup::default());
    let nn = cyl004("cyl004_sine_30c_fl_nn", Setup::default());
    let cold = cyl004("cyl004_sine_20c_fl", Setup::default());
    let retrained = cyl004("cyl004_sine_30c_fl_nn_rt", Setup::default());
    assert!(fl.rmse < 1e-5 && fl.max < 5e-5, "{fl:?}");
    assert!(nn.rmse < 3e-4 && nn.max < 6e-4, "{nn:?}");
    assert!(
        cold.rmse > fl.rmse,
        "off-nominal temperature must cost accuracy"
    );
    assert!(
        retrained.rmse < 1.26e-4 && retrained.max < 2.8e-4,
        "{retrained:?}"
    );
    let lag = cyl004(
        "cyl004_sine_30c_fl",
        Setup::default().with("plant", "f_valve", Param::Real(80.0)),
    );
    assert!(lag.max < 1e-3, "{lag:?}");
    assert!(fl.u_max <= 10.0 && nn.u_max <= 10.0);
}

/// The feed-forward halves the error of the PID on the sine, as in the paper (Table 8, 30 °C:
/// PID 3.12e-4, PID+FF 1.76e-4 m RMSE), h = ts = 0.5 ms.
#[test]
fn cyl004_feed_forward_helps_the_pid() {
    let pid = cyl004("cyl004_sine_30c_pid", Setup::default());
    let ff = cyl004("cyl004_sine_30c_pidff", Setup::default());
    let poly = cyl004("cyl004_poly_30c_pidff", Setup::default());
    assert!(ff.rmse < 0.7 * pid.rmse, "{pid:?} {ff:?}");
    assert!(pid.max < 5e-3 && ff.max < 5e-3);
    assert!(poly.max < 5e-3, "{poly:?}");
}

// ----- seed 001: C1 (PI), C2 (PPC) and C3 (actor-critic) on manip001 ----------------------

/// One period of the 0.2 rad/s reference (s); the scenarios run two.
const MANIP_PERIOD: f64 = 31.4;
/// Long enough to show convergence (s).
const MANIP_SHORT: f64 = 10.0;

/// Me, μ, σ of |e| per joint (deg, Table 2), of the plant's true angles against the
/// references, and what the controller saw: samples (after t0) with |e_i| ≥ k_a1(t), and its
/// own count of violations at the end.
#[derive(Debug, Clone, Copy)]
struct Manip {
    joints: [Stats; 2],
    outside: usize,
    violations: f64,
}

fn manip001(id: &str, setup: Setup, barrier: bool) -> (Run, Manip) {
    let signals: &[&str] = if barrier {
        &[
            "plant.q1",
            "plant.q2",
            "reference1.r",
            "reference2.r",
            "controller.e1",
            "controller.e2",
            "controller.k_a1",
            "controller.violations",
        ]
    } else {
        &["plant.q1", "plant.q2", "reference1.r", "reference2.r"]
    };
    let (_, run) = run_setup(id, setup.record(signals));
    let deg = |s: Stats| Stats {
        max: s.max / DEG,
        mean: s.mean / DEG,
        std_abs: s.std_abs / DEG,
    };
    let joints = [
        deg(stats(&run, "reference1.r", "plant.q1", -1.0)),
        deg(stats(&run, "reference2.r", "plant.q2", -1.0)),
    ];
    let (outside, violations) = if barrier {
        let (e1, e2, ka) = (
            run.signal("controller.e1"),
            run.signal("controller.e2"),
            run.signal("controller.k_a1"),
        );
        let outside = (1..e1.len())
            .filter(|&k| e1[k].abs() >= ka[k] || e2[k].abs() >= ka[k])
            .count();
        (
            outside,
            *run.signal("controller.violations").last().unwrap(),
        )
    } else {
        (0, 0.0)
    };
    let m = Manip {
        joints,
        outside,
        violations,
    };
    println!("{id}: {m:?}");
    (run, m)
}

/// C2 on the plant: no error outside k_a1(t) at any sample, and better than C1 on every
/// metric of both joints (the paper's Table 2 ordering); C1 tracks within a few degrees
/// (Table 2: Me 1.61 deg).
#[test]
fn manip001_ppc_tracks_within_its_bounds_and_beats_pi() {
    let (_, c2) = manip001(
        "manip001_sine_ppc",
        Setup::default().until(MANIP_PERIOD),
        true,
    );
    let (_, c1) = manip001(
        "manip001_sine_pi",
        Setup::default().until(MANIP_PERIOD),
        false,
    );
    for j in 0..2 {
        assert!(c1.joints[j].max < 5.0 && c1.joints[j].mean > 0.01, "{c1:?}");
    }
    assert_eq!(c2.outside, 0);
    assert_eq!(c2.violations, 0.0);
    for j in 0..2 {
        let (a, b) = (c2.joints[j], c1.joints[j]);
        assert!(
            a.max < b.max && a.mean < b.mean && a.std_abs < b.std_abs,
            "{a:?} {b:?}"
        );
    }
}

/// The printed γ1 = 1.2 (which breaks 0 < γ1 < 1) with the printed k11 = 16: it leaves its
/// bounds with the printed η_ϑ2 = 210 and holds them with the force-level ϑ2 adaptation off.
/// Both are asserted so that a change in the controller that alters either shows here.
#[test]
fn manip001_ppc_with_the_printed_gamma1() {
    let printed = || {
        Setup::default()
            .with("controller", "gamma1", Param::Real(1.2))
            .with("controller", "k11", Param::Real(16.0))
    };
    let (_, m) = manip001("manip001_sine_ppc", printed().until(MANIP_PERIOD), true);
    assert!(m.outside > 100, "{m:?}");
    let (_, m) = manip001(
        "manip001_sine_ppc",
        printed()
            .with("controller", "eta_v2", Param::Real(0.0))
            .until(MANIP_SHORT),
        true,
    );
    assert_eq!(m.outside, 0, "{m:?}");
}

/// The rig's sensor noise (Sec. 5: ±0.5 mm on the cylinder displacements, ±0.07 MPa on the
/// pressures; the rig scenarios, noise seed 1): C1 still tracks (within 20 % of its noise-free
/// mean |e|), and so does C2 with its defaults (γ1 = 0.9, angle observer τ_q = 0.04 s), inside
/// k_a1(t) at every sample and better than C1 on the mean. Without the observer, with γ1 = 0.8
/// (seed 000's value), or on noise seed 3 (one of the two of seeds 1-12, 3 and 8, whose
/// start-up transient it does not survive; measured when the noise came to be drawn per sensor
/// sample, which moved the failing seeds from 7 and two others) C2 leaves its bounds. Asserted
/// both ways, so that a change that breaks, or makes unneeded, the observer or the choice of
/// γ1, or that fixes the start-up, shows here.
#[test]
fn manip001_sensor_noise_needs_c2s_observer_and_gamma1() {
    let short = || Setup::default().until(MANIP_SHORT);
    let (_, clean) = manip001("manip001_sine_pi", short(), false);
    let (_, pi) = manip001("manip001_rig_pi", short(), false);
    for j in 0..2 {
        let ratio = pi.joints[j].mean / clean.joints[j].mean;
        assert!((ratio - 1.0).abs() < 0.2, "{pi:?} {clean:?}");
    }
    let (_, c2) = manip001(
        "manip001_rig_ppc",
        Setup::default().until(MANIP_PERIOD),
        true,
    );
    assert_eq!(c2.outside, 0, "{c2:?}");
    for j in 0..2 {
        assert!(c2.joints[j].mean < 0.6 * pi.joints[j].mean, "{c2:?} {pi:?}");
    }
    for (what, setup) in [
        (
            "no observer",
            Setup::default().with("controller", "tau_q", Param::Real(0.0)),
        ),
        (
            "gamma1 = 0.8",
            Setup::default().with("controller", "gamma1", Param::Real(0.8)),
        ),
        (
            "noise seed 3",
            Setup::default().with("plant", "noise_seed", Param::Integer(3)),
        ),
    ] {
        let (_, m) = manip001("manip001_rig_ppc", setup.until(3.0), true);
        assert!(
            m.outside > 200,
            "{what}: {} of 300 samples outside",
            m.outside
        );
    }
}

/// C3 with F_D held at zero (`fd_max` tiny, adaptation off) is C2 (C2's code runs on C3's
/// values), and C3 with the shipped weights, online and frozen, stays inside k_a1(t) with its
/// compensation small.
#[test]
fn manip001_ac_reduces_to_c2_and_holds_its_bounds() {
    let (_, c2) = manip001("manip001_sine_ppc", Setup::default().until(0.5), true);
    let (_, c3) = manip001(
        "manip001_sine_ac",
        Setup::default()
            .with("controller", "fd_max", Param::Real(1e-6))
            .with("controller", "adapt_online", Param::Boolean(false))
            .until(0.5),
        true,
    );
    for j in 0..2 {
        let (a, b) = (c2.joints[j].mean, c3.joints[j].mean);
        assert!((a - b).abs() < 1e-4 * a, "{c2:?} {c3:?}");
    }
    for adapt in [true, false] {
        let (run, m) = manip001(
            "manip001_sine_ac",
            Setup::default()
                .with("controller", "adapt_online", Param::Boolean(adapt))
                .record(&["controller.fd1", "controller.fd2"])
                .until(2.0),
            true,
        );
        assert_eq!(m.outside, 0, "adapt_online = {adapt}: {m:?}");
        assert_eq!(m.violations, 0.0);
        for s in ["controller.fd1", "controller.fd2"] {
            let fd = *run.signal(s).last().unwrap();
            assert!(fd.abs() <= 0.05, "{s} = {fd}");
        }
    }
}

/// Seed 000, the rig trench (20 ms valve lag, 1 ms sample): the valve-bandwidth rule
/// (`valve_bandwidth`, on by default) keeps every barrier law's and the SMC's valve commands
/// below the valve's corner (the scenarios' band: 1/(2π 20 ms) = 7.96 reversals per second) and
/// every joint inside F1; with the paper's full cross-term cancellation the stick's and bucket's
/// commands chatter far above it (measured 63-83 /s for the barrier laws, 20-29 /s for the SMC).
#[test]
fn seed000_valve_bandwidth_rule_stops_the_rig_trenchs_chatter() {
    let band = 1.0 / (2.0 * core::f64::consts::PI * 0.02);
    for law in ["tsblf", "tlblf", "smc"] {
        let id = format!("excavator000_trench_{law}");
        let (sc, ruled) = run(&id, &[], &[]);
        let (_, full) = run(
            &id,
            &[("controller", "valve_bandwidth", Param::Boolean(false))],
            &[],
        );
        for joint in ["boom", "stick", "bucket"] {
            let axis = format!("q_{joint}");
            let rev = metric(&sc, &ruled, &axis, "command_reversals");
            assert!(rev < band, "{id} {joint}: {rev} reversals/s with the rule");
            assert_eq!(
                metric(&sc, &ruled, &axis, "barrier_violations"),
                0.0,
                "{id}"
            );
            if joint != "boom" {
                let rev = metric(&sc, &full, &axis, "command_reversals");
                assert!(
                    rev > 2.0 * band,
                    "{id} {joint}: {rev} reversals/s without it"
                );
            }
        }
    }
}
