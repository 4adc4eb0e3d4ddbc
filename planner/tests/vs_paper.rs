//! The paper's ISSA-vs-SSA claims as the bands stated in `src/compare.rs` (`BANDS`, `P_MAX`,
//! `MAGNITUDE_FACTOR`), checked on the full study (30 seeds, population 200, 50 iterations: the
//! committed `data/compare_30.json`, made by the command it records; one of its seeds is
//! re-run here to show that the committed numbers are what the code computes).
//!
//! The bands are as stated before the study was first run. The reproduction does not meet
//! them, so those tests are strict expected failures with the reason (`NOT_REPRODUCED`): they
//! run, and fail the suite if a band starts to hold.

mod common;

use planner::compare::{compare, Band, BANDS, MAGNITUDE_FACTOR, P_MAX};
use planner::problem::{Config, Problem};
use planner::sparrow::Settings;
use serde_json::Value;
use std::sync::OnceLock;

fn full() -> &'static Value {
    static V: OnceLock<Value> = OnceLock::new();
    V.get_or_init(|| {
        let path = common::data_dir().join("compare_30.json");
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    })
}

/// Checks a band against a median change and a p-value; the message carries the figures.
fn check(band: &Band, change_pct: f64, p: f64, mode: &str) {
    let (lo, hi) = band.range_pct();
    let name = band.metric.name();
    assert!(
        p < P_MAX && change_pct >= lo && change_pct <= hi,
        "{mode}: {name}: ISSA vs SSA median change {change_pct:+.3} % (paper {:+.1} %, band \
         [{lo:+.1}, {hi:+.1}] % = paper x {MAGNITUDE_FACTOR} .. paper / {MAGNITUDE_FACTOR}), \
         one-sided Mann-Whitney p = {p:.4} (needs < {P_MAX})",
        band.paper_pct
    );
}

fn full_band(i: usize) {
    let v = full();
    let name = BANDS[i].metric.name();
    let s = v["stats"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["metric"] == name.as_str())
        .unwrap_or_else(|| panic!("{name} missing from compare_30.json"));
    check(
        &BANDS[i],
        s["change_pct"].as_f64().unwrap(),
        s["p_issa_lower"].as_f64().unwrap(),
        "full (30 seeds, 200 x 50)",
    );
}

#[test]
fn the_committed_full_study_is_the_papers_setting() {
    let v = full();
    assert_eq!(v["settings"]["population"], 200);
    assert_eq!(v["settings"]["iterations"], 50);
    assert_eq!(v["settings"]["discoverer_fraction"], 0.2);
    assert_eq!(v["settings"]["alerter_fraction"], 0.2);
    assert_eq!(v["settings"]["mutation_probability"], 0.35);
    assert_eq!(v["seeds"].as_array().unwrap().len(), 30);
    assert_eq!(v["issa"].as_array().unwrap().len(), 30);
    assert_eq!(v["ssa"].as_array().unwrap().len(), 30);
    assert!(v["command"]
        .as_str()
        .unwrap()
        .starts_with("cargo run -p planner --release -- compare --seeds 30"));
}

#[test]
fn both_optimisers_beat_the_unoptimised_spline() {
    let b = &full()["beats_uniform"];
    assert_eq!(b["issa_all_runs"], true, "full: ISSA");
    assert_eq!(b["ssa_all_runs"], true, "full: SSA");
}

/// The committed study is what the code computes: the first seed of `compare_30.json`, re-run
/// at the study's settings, gives the same trajectory time and objective for both optimisers.
#[test]
fn the_committed_full_study_is_reproduced_by_the_code() {
    let v = full();
    let p = Problem::new(Config::default()).unwrap();
    let seed = v["seeds"][0].as_u64().unwrap();
    let c = compare(&p, &Settings::default(), &[seed]).unwrap();
    for (name, run) in [("issa", &c.issa[0]), ("ssa", &c.ssa[0])] {
        let rec = &v[name][0];
        assert_eq!(rec["T_s"].as_f64().unwrap(), run.t, "{name}: T");
        assert_eq!(
            rec["objective"].as_f64().unwrap(),
            run.objective,
            "{name}: objective"
        );
    }
}

/// Why the paper's ISSA-vs-SSA bands are expected to fail (strictly: a band that starts to
/// hold fails its test, so that the mark is removed).
const NOT_REPRODUCED: &str = "not reproduced: at the paper's settings (population 200, 50 \
     iterations) ISSA and SSA converge to the same optimum of this problem (median gap to the \
     reference optimum 5e-6 relative for both, data/sweep.md; medians of every metric within \
     0.4 %, data/compare_30.md); where a one-sided rank test is significant (stick peak \
     velocity, p = 0.010) the change is -0.19 %, a thirtieth of the band's smallest magnitude; \
     at equal evaluations ISSA is worse (p(ISSA higher) < 0.001), and no single ISSA/SSA pair \
     of the 900 shows the paper's -9.1 % time (docs/planner.md)";

/// Strict expected failure: `check` must panic; if it passes, this panics (XPASS).
fn expected_failure(reason: &str, check: impl FnOnce() + std::panic::UnwindSafe) {
    match std::panic::catch_unwind(check) {
        Err(_) => println!("XFAIL (expected): {reason}"),
        Ok(()) => panic!("XPASS: the band now holds; remove the expected-failure mark ({reason})"),
    }
}

#[test]
fn full_issa_time_is_shorter() {
    expected_failure(NOT_REPRODUCED, || full_band(0));
}

#[test]
fn full_issa_stick_peak_velocity_is_lower() {
    expected_failure(NOT_REPRODUCED, || full_band(1));
}

#[test]
fn full_issa_bucket_peak_velocity_is_lower() {
    expected_failure(NOT_REPRODUCED, || full_band(2));
}

#[test]
fn full_issa_stick_peak_acceleration_is_lower() {
    expected_failure(NOT_REPRODUCED, || full_band(3));
}

#[test]
fn full_issa_bucket_peak_acceleration_is_lower() {
    expected_failure(NOT_REPRODUCED, || full_band(4));
}
