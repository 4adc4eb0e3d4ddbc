//! The one-off exporter that wrote the Rust-built scenarios to `scenarios/<seed>/<id>.toml`
//! (run with `cargo test -p fmu-pack --lib export::write_files -- --ignored`). A derived Real
//! is written as the named function that gives exactly its bits, when one does.

use crate::functions::{self, Arg, Context};
use crate::registry::{self, Entry};
use crate::scenario::{Param, Scenario};
use crate::scenario_file;
use fmu_core::{Causality, Kind, Start};
use std::f64::consts::PI;

/// A short decimal near `y` (up to 4 decimals), when there is one.
fn nice(y: f64) -> Option<f64> {
    if !y.is_finite() {
        return None;
    }
    (0..=4).find_map(|d| {
        let k = 10f64.powi(d);
        let r = (y * k).round() / k;
        ((r - y).abs() <= 1e-9 * y.abs().max(1e-300)).then_some(r)
    })
}

/// Whether `x` is already a short literal (at most 6 significant digits).
fn is_short(x: f64) -> bool {
    let s = format!("{x:e}");
    let mantissa = s.split('e').next().unwrap_or("");
    mantissa.chars().filter(char::is_ascii_digit).count() <= 6
}

fn arg_text(a: &Arg) -> String {
    match a {
        Arg::Number(x) => format!("{x:?}"),
        Arg::Text(t) => format!("\"{t}\""),
    }
}

fn call(name: &str, args: &[Arg]) -> String {
    if args.is_empty() {
        format!("{{ fn = \"{name}\" }}")
    } else {
        let a: Vec<String> = args.iter().map(arg_text).collect();
        format!("{{ fn = \"{name}\", args = [{}] }}", a.join(", "))
    }
}

/// The named function (with arguments) that gives exactly `x` for the value at `key` of `s`.
fn explain(s: &Scenario, models: &[Entry], key: &str, x: f64) -> Option<String> {
    let own = key.split('.').nth(1).unwrap_or("");
    let var = key.rsplit('.').next().unwrap_or("");
    let ctx = Context {
        models,
        components: &s.components,
        own,
        step: s.step,
        pending: &[],
    };
    let mut candidates: Vec<(&str, Vec<Arg>)> = Vec::new();
    let t = |s: &str| Arg::Text(s.to_owned());
    let refs: Vec<&str> = s
        .components
        .iter()
        .filter(|c| c.model == "reference")
        .map(|c| c.name.as_str())
        .collect();
    match var {
        "y_dot_start" => {
            candidates.extend(refs.iter().map(|r| ("reference_rate_start", vec![t(r)])))
        }
        "p_load_start" => {
            candidates.extend(refs.iter().map(|r| ("viscous_load_pressure", vec![t(r)])))
        }
        "theta_start" | "q1_start" | "q2_start" => {
            candidates.extend(refs.iter().map(|r| ("reference_start", vec![t(r)])));
            // A reference given in degrees: its offset, amplitude and phase.
            for r in &refs {
                let c = s.find_component(r)?;
                let get = |n: &str| {
                    c.parameters
                        .iter()
                        .find(|(p, _)| p == n)
                        .and_then(|(_, v)| match v {
                            Param::Real(x) => Some(*x),
                            _ => None,
                        })
                };
                if let (Some(o), Some(a), Some(p)) =
                    (get("offset"), get("amplitude1"), get("phase1"))
                {
                    if let (Some(o), Some(a)) = (nice(o / (PI / 180.0)), nice(a / (PI / 180.0))) {
                        candidates.push((
                            "deg_sine_start",
                            vec![Arg::Number(o), Arg::Number(a), Arg::Number(p)],
                        ));
                    }
                }
            }
        }
        "t_delay" => candidates.push(("step", vec![])),
        "area_ratio" => {
            candidates.push(("ratio", vec![Arg::Number(2.37e-4), Arg::Number(4.91e-4)]))
        }
        "v_t" => candidates.push(("sum", vec![Arg::Number(1.2446e-4), Arg::Number(9.906e-5)])),
        // The second start pose of seed 000: the ISSA trench's first row mirrored about the
        // paper's start (29, -71.6, -11 deg).
        "q_start_boom" => candidates.push((
            "reflect_deg",
            vec![Arg::Number(0.501_782_159_948_369_7), Arg::Number(29.0)],
        )),
        "q_start_stick" => candidates.push((
            "reflect_deg",
            vec![Arg::Number(-1.253_844_534_632_726_5), Arg::Number(-71.6)],
        )),
        "q_start_bucket" => candidates.push((
            "reflect_deg",
            vec![Arg::Number(-0.183_783_170_235_002_93), Arg::Number(-11.0)],
        )),
        _ => {}
    }
    if candidates.is_empty() && !is_short(x) && x != 0.0 {
        let deg = nice(x / (PI / 180.0)).map(|k| ("deg", vec![Arg::Number(k)]));
        let pi_times = nice(x / PI).map(|k| ("pi_times", vec![Arg::Number(k)]));
        let period = nice(2.0 * PI / x).map(|k| ("angular_frequency", vec![Arg::Number(k)]));
        let corner = nice(1.0 / (2.0 * PI * x)).map(|k| ("corner_frequency", vec![Arg::Number(k)]));
        if var.starts_with("omega") {
            // Seed 002 writes 5 pi t; the others give a period.
            if s.seed == "002" {
                candidates.extend(pi_times);
            } else {
                candidates.extend(period);
            }
        } else if var.starts_with("phase") {
            candidates.extend(pi_times);
        } else if var == "offset" || var.starts_with("amplitude") {
            candidates.extend(deg);
        } else if key.starts_with("band.") && key.contains("command_reversals") {
            candidates.extend(corner);
        } else if key.starts_with("band.") {
            candidates.extend(deg);
            candidates
                .extend(nice(x / 1e-4).map(|k| ("times", vec![Arg::Number(k), Arg::Number(1e-4)])));
        }
    }
    // A controller fitted to the plant it drives (the swap matrix): the plant's declared value.
    if candidates.is_empty()
        && s.id.starts_with("swap_")
        && own == s.controller
        && key.starts_with("component.")
        && x != 0.0
    {
        let plant = s.find_component(&s.plant).map(|c| c.model.clone())?;
        let m = registry::find(models, &plant)?;
        let same: Vec<&str> = m
            .decls
            .iter()
            .filter(|d| {
                d.kind == Kind::Real
                    && d.causality == Causality::Parameter
                    && matches!(d.start, Some(Start::Real(v)) if v.to_bits() == x.to_bits())
            })
            .map(|d| d.name)
            .collect();
        // The first of equal declarations (k_v1 = k_v2: the valve gain of both edges).
        if let Some(name) = same.first() {
            candidates.push(("declared", vec![t(&plant), t(name)]));
        }
    }
    candidates.into_iter().find_map(|(f, args)| {
        let v = functions::find(f)?.eval(&args, &ctx).ok()?;
        (v.to_bits() == x.to_bits()).then(|| call(f, &args))
    })
}

/// The header comment of a scenario file: where the values come from (the Rust builders'
/// comments, carried over).
fn header(s: &Scenario) -> String {
    let common =
        "Format: docs/scenarios.md. Values written { fn = ... } are computed by the named \
functions of\nfmu-pack/src/functions.rs (listed in docs/scenarios.md).";
    let seed = match s.seed.as_str() {
        "002" if s.id.starts_with("swap_") => SWAP,
        "002" => SEED002,
        "000" => SEED000,
        "001" => SEED001,
        "003" => SEED003,
        "004" if s.id.starts_with("swap_") => SWAP,
        "004" => SEED004,
        _ => "",
    };
    format!("Scenario {} (seed {}).\n{seed}\n{common}", s.id, s.seed)
}

const SEED002: &str = "\
Seed 002 (servo002). Initial state (the paper gives none): the plant starts ON the reference,
moving at x_d_dot(0) (reference_rate_start) with the load pressure that carries its viscous
friction b_visc x_d_dot(0) / area (viscous_load_pressure, from the plant's declared b_visc and
area): from rest no controller limited to +/-10 V can follow the sine (a constant +10 V lags it
by 14.9 mm), so a standing start would measure the plant's authority, not the controller.
The multi-sine x_d = 50 sin(5 pi t) + 40 sin(10 pi t) + 20 sin(25 pi t) mm is scaled x 0.1
(amplitudes 0.005 / 0.004 / 0.002 m): the largest power of ten for which the peak force
m |x_d''| + B |x_d'| stays within 2/3 of A P_s = 6.55 kN; as printed it needs 31.9 kN, x 0.1
needs 3.19 kN (docs/modeling.md, seed 002, \"multi-sine scaled x 0.1\"; the rule is tested in
fmu-pack/src/scenarios.rs). Band limits: Table 2 / 3's printed mm as metres (x 0.1 with the
multi-sine), the source naming the printed figure.";

const SEED000: &str = "\
Seed 000 (excavator000) on the planner's trench (joint_reference table trench_issa.csv or
trench_ssa.csv). Horizon 6.253 s: whole 1 ms steps below the tables' last row (6.2534 s).
Windows: transient 0 - 2.5 s (two time constants of F1's 0.8 1/s decay), steady 2.5 - 6.253 s.
Rig condition: 20 ms valve lag, h = ts = 1 ms; the valve-activity band is the valve's corner
frequency 1 / (2 pi 0.02 s) = 7.96 reversals per second (corner_frequency). Paper condition:
static valves (tau_valve = 0), h = ts = 0.1 ms. The second start pose (pose2) is the ISSA
trench's first row minus the paper's start offsets (every sign turned); see docs/seed000.md.";

const SEED001: &str = "\
Seed 001 (manip001): the paper's joint sines q_d = offset + amplitude sin(0.2 t + phase) in
degrees (deg), the plant starting on its reference (deg_sine_start / reference_start).";

const SEED003: &str = "\
Seed 003 (boom003): one period of the paper's boom sine, 40 deg about -2 deg (Sec. V), with a
400 kg payload unknown to the controllers. Period not stated in the paper: 20 s (the period
proposed in docs/modeling.md): peak 0.70 rad x 2 pi / 20 s = 0.22 rad/s of boom rate, about
75 L/min of the cylinder's cap side at 0.6 m/rad, which the default valve section (120 L/min)
and pump (126 L/min) supply with reserve; a 10 s period would need 150 L/min, beyond the pump.
Started at the trough (phase -pi/2) so that the boom starts at rest on the reference, as a rig
run does (reference_start). The reference's amplitude and offset are given in rad.";

const SEED004: &str = "\
Seed 004 (cyl004) at 20 / 30 / 40 C (the oil source feeds the plant's t_oil), the piston at
rest at -0.08 m, h = 0.5 ms (the paper's control period). poly: -0.08 -> +0.08 m in 5 s and
back. docs/modeling.md proposes 4 s, but that profile peaks at 0.0875 m/s and the plant
retracts at 0.079 m/s at most with -10 V (0.081 m/s with the valve wide open): every controller
would saturate for about 0.7 s of the return stroke, so the errors would measure the plant,
not the controller; 5 s (peak 0.07 m/s, 89 % of the limit) is the slowest whole second that
leaves margin. The bands stay the paper's. sine: 0.08 m, period 8.3 s (Sec. 6;
angular_frequency), one period from its trough (phase -pi/2), the piston starting at rest on
the reference (the paper gives no phase).";

const SWAP: &str = "\
Swap matrix: a controller of one plant family on the other's plant, through the
pressure_adapter FMU. A model-based controller's plant data are the nominal (declared) values
of the plant it now drives (declared); no bands.";

/// Writes every Rust-built scenario to `scenarios/` and checks that each file reads back to
/// the same scenario.
#[test]
#[ignore = "one-off: writes scenarios/"]
fn write_files() {
    let models = registry::models();
    let dir = scenario_file::default_dir();
    for s in crate::scenarios::built() {
        let numbers = |key: &str, x: f64| explain(&s, &models, key, x);
        let text = scenario_file::to_toml(&s, &header(&s), &numbers);
        let path = dir.join(&s.seed).join(format!("{}.toml", s.id));
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &text).unwrap();
        let back = scenario_file::parse(&path, &text, &models).unwrap();
        assert_eq!(back, s, "{}", path.display());
    }
}
