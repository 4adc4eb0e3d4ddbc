//! Issue 20, item 4: the seed-000 rig trench against the master's time arithmetic. A master
//! that adds up its communication time (ecos: t += h) and one that counts steps (libcosim:
//! t = k h in nanoseconds) hand the FMUs communication points that differ in the last bits.
//! Here the communication step is perturbed by 1e-12 s (the same number of steps) in the
//! in-process master, Gauss-Seidel (the harness's coupling) and Jacobi (libcosim's and
//! ecos's), and every tracking and valve-activity metric of the joints must move by less than
//! 1 %, on the rig trench (1 ms) and under the paper condition (0.1 ms; one recorded
//! exception). With the paper's full cross-term cancellation (`valve_bandwidth` off) the rig
//! TSBLF's loop amplifies that difference: the test shows it.

use fmu_pack::master::{self, Setup};
use fmu_pack::registry;
use fmu_pack::scenario::{Param, Scenario};
use std::collections::BTreeMap;

const PERTURBATION: f64 = 1e-12;
const AGREEMENT: f64 = 0.01;
const METRICS: [&str; 5] = [
    "max_abs_error",
    "mean_abs_error",
    "rmse",
    "error_range",
    "command_reversals",
];

type Metrics = BTreeMap<String, f64>;

fn joint_metrics(id: &str, setup: Setup) -> Metrics {
    let models = registry::models();
    let sc: Scenario = fmu_pack::scenarios::load(&models)
        .unwrap()
        .into_iter()
        .find(|s| s.id == id)
        .unwrap();
    let run = master::run_with(&sc, &models, &fmu_pack::default_root(), &setup)
        .unwrap_or_else(|e| panic!("{id}: {e}"));
    let all = run.metrics(&sc).unwrap();
    let mut out = Metrics::new();
    for (axis, m) in all.iter().filter(|(a, _)| a.starts_with("q_")) {
        for name in METRICS {
            out.insert(format!("{axis}.{name}"), m[name]);
        }
    }
    out
}

/// The metrics that move by more than `AGREEMENT` (relative) between `a` and `b`.
fn moved(a: &Metrics, b: &Metrics) -> Vec<String> {
    a.iter()
        .filter(|(k, x)| {
            let y = b[*k];
            (y - **x).abs() > AGREEMENT * x.abs().max(1e-12)
        })
        .map(|(k, x)| format!("{k}: {x:.6e} -> {:.6e}", b[k]))
        .collect()
}

fn perturbed(setup: Setup, h: f64) -> Setup {
    Setup {
        step: Some(h + PERTURBATION),
        ..setup
    }
}

/// The metrics that a perturbed step moves by more than 1 %, recorded: (scenario, Jacobi,
/// metric). Under the paper condition the TSBLF's stick command chatters at the 0.1 ms sample,
/// and its steady-phase reversal rate follows the last bits (measured 235 against 229.7 /s);
/// nothing else moves.
const AMPLIFIED: &[(&str, bool, &str)] = &[(
    "excavator000_trench_paper_tsblf",
    false,
    "q_stick_steady.command_reversals",
)];

#[test]
fn the_trench_does_not_amplify_the_masters_time_arithmetic() {
    for (condition, h) in [("", 1e-3), ("paper_", 1e-4)] {
        for law in ["tsblf", "tlblf", "smc"] {
            let id = format!("excavator000_trench_{condition}{law}");
            for jacobi in [false, true] {
                let setup = Setup {
                    jacobi,
                    ..Setup::default()
                };
                let a = joint_metrics(&id, setup.clone());
                let b = joint_metrics(&id, perturbed(setup, h));
                assert_eq!(a.len(), 9 * METRICS.len(), "{id}");
                let got: Vec<String> = moved(&a, &b)
                    .into_iter()
                    .map(|m| m.split(':').next().unwrap_or("").to_owned())
                    .collect();
                let want: Vec<&str> = AMPLIFIED
                    .iter()
                    .filter(|(s, j, _)| *s == id && *j == jacobi)
                    .map(|(_, _, m)| *m)
                    .collect();
                assert_eq!(got, want, "{id}, jacobi {jacobi}: {:?}", moved(&a, &b));
            }
        }
    }
}

/// Without the valve-bandwidth rule the TSBLF's stick and bucket chatter at their valves'
/// limits, and in a Jacobi master a 1e-12 s longer step changes its steady-phase error range
/// by far more than 1 % (measured: 11.0 against 62.0 mrad, the mean over the joints, and the
/// boom and stick leave F1).
#[test]
fn the_full_cancellation_amplifies_the_last_bit() {
    let id = "excavator000_trench_tsblf";
    let setup = Setup {
        jacobi: true,
        ..Setup::default()
    }
    .with("controller", "valve_bandwidth", Param::Boolean(false));
    let a = joint_metrics(id, setup.clone());
    let b = joint_metrics(id, perturbed(setup, 1e-3));
    let steady = |m: &Metrics| {
        ["boom", "stick", "bucket"]
            .iter()
            .map(|j| m[&format!("q_{j}_steady.error_range")])
            .sum::<f64>()
            / 3.0
    };
    let (x, y) = (steady(&a), steady(&b));
    assert!((y - x).abs() > 0.5 * x, "steady range {x} -> {y}");
}
