//! Closed-loop tests of controllers that run their scenario files in the in-process master
//! (`fmu_pack::master`, held equal to the harness by tests/conformance/test_third_master.py),
//! instead of re-stating the scenario in a hand-written loop: the reference, the coupling, the
//! payload and the start come from the file, and a test changes only what it is about (an
//! override) and reads what it checks (extra recorded signals).

use fmu_pack::master::{self, Run};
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
