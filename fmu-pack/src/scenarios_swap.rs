//! The controller swap matrix across plant families: every seed-002 servo controller on the
//! seed-004 cylinder and every seed-004 cylinder controller on the seed-002 servo, each pairing
//! one scenario on the other family's references, through the `pressure_adapter` FMU (one load
//! pressure <-> two chamber pressures). The within-family pairings are the families' own
//! scenarios (`scenarios.rs`, `scenarios004.rs`); `python/excavator_fmu/studies/swap.py` puts both in
//! one table.
//!
//! Ids: `swap_<controller>_on_<condition>`, condition one of `servo_sine`, `servo_multisine`
//! (the seed-002 loops: servo002 starting on the reference, h = 1 ms) and `cyl004_sine_30c`,
//! `cyl004_poly_30c` (the seed-004 loops at 30 °C: piston at rest at −0.08 m, h = 0.5 ms).
//!
//! What a swap keeps and what it changes: the controller's gains and sampling period are its
//! own; a model-based controller's *plant data* (mass, areas, volumes, bulk modulus, valve gain,
//! supply pressure, friction) are set to the nominal values of the plant it now drives, as an
//! engineer would when fitting it to a new machine. The BLBAC's position constraint becomes a
//! constant ±0.095 m about the cylinder's mid-stroke (inside its ±0.1 m end stops) and its
//! pressure barrier the cylinder's 5 MPa supply. The seed-004 controllers read the oil
//! temperature from an `oil` source at 30 °C (the servo has no oil model). No bands: these
//! loops have no paper to compare with; the matrix reports their metrics.
//!
//! Coupling order: the adapter steps between the plant and the controller (`oil, adapter,
//! controller, plant, reference`), so the controller reads the converted pressures of `y(t_k)`
//! with no extra delay.

use crate::scenario::{integer, real, Param, Scenario};
use crate::scenarios::{SERVO002_AMPLITUDE, SERVO002_MULTISINE, SERVO002_OMEGA};
use crate::scenarios004::{POLY_DURATION, STEP, Y_START};
use std::f64::consts::PI;

/// Nominal cyl004 data (Table 1 of seed 004, the plant's defaults).
const CYL_M: f64 = 14.54;
const CYL_A1: f64 = 4.91e-4;
const CYL_A2: f64 = 2.37e-4;
const CYL_V: f64 = 1.2446e-4 + 9.906e-5;
const CYL_BETA: f64 = 1e9;
const CYL_KV: f64 = 2.1368766927457467e-8;
const CYL_PS: f64 = 5e6;
const CYL_B: f64 = 3600.0;
/// Nominal servo002 data (the plant's defaults).
const SERVO_M: f64 = 200.0;
const SERVO_A: f64 = 3.12e-4;
const SERVO_VT: f64 = 7e-5;
const SERVO_BETA: f64 = 7e8;
const SERVO_KV: f64 = 2e-8;
const SERVO_PS: f64 = 21e6;
const SERVO_B: f64 = 1000.0;

/// The seed-002 controllers swapped onto cyl004.
pub const SERVO_CONTROLLERS: [&str; 3] = ["servo002_pid", "servo002_ac", "servo002_blbac"];
/// The seed-004 controllers swapped onto servo002.
pub const CYL_CONTROLLERS: [&str; 4] = ["cyl004_pid", "cyl004_pidff", "cyl004_fl", "cyl004_fl_nn"];

/// Every cross-family pairing.
pub fn all() -> Vec<Scenario> {
    let mut v = Vec::new();
    for c in SERVO_CONTROLLERS {
        for poly in [false, true] {
            v.push(servo_controller_on_cyl004(c, poly));
        }
    }
    for c in CYL_CONTROLLERS {
        for multi in [false, true] {
            v.push(cyl_controller_on_servo002(c, multi));
        }
    }
    v
}

fn servo_controller_params(model: &str) -> Vec<(&'static str, Param)> {
    if model == "servo002_pid" {
        return vec![];
    }
    let mut p = vec![
        ("m", real(CYL_M)),
        ("area", real(CYL_A1)),
        ("v_t", real(CYL_V)),
        ("beta_e", real(CYL_BETA)),
        ("k_valve", real(CYL_KV)),
        ("p_s", real(CYL_PS)),
        ("b_visc", real(CYL_B)),
    ];
    if model == "servo002_blbac" {
        p.extend([
            ("kcl_a", real(-0.095)),
            ("kcl_b", real(0.0)),
            ("kcu_a", real(0.095)),
            ("kcu_b", real(0.0)),
            ("z3_max", real(CYL_PS)),
        ]);
    }
    p
}

/// A seed-002 controller on the cylinder, on the seed-004 sine or polynomial at 30 °C.
pub fn servo_controller_on_cyl004(model: &str, poly: bool) -> Scenario {
    let (cond, stop, reference) = if poly {
        (
            "cyl004_poly_30c",
            2.0 * POLY_DURATION,
            vec![
                ("mode", integer(1)),
                ("p_start", real(-0.08)),
                ("p_end", real(0.08)),
                ("t_start", real(0.0)),
                ("duration", real(POLY_DURATION)),
                ("hold", real(0.0)),
            ],
        )
    } else {
        (
            "cyl004_sine_30c",
            8.3,
            vec![
                ("mode", integer(0)),
                ("amplitude1", real(0.08)),
                ("omega1", real(2.0 * PI / 8.3)),
                ("phase1", real(-PI / 2.0)),
            ],
        )
    };
    let id = format!("swap_{model}_on_{cond}");
    Scenario::new(&id, "004")
        .component("oil", "oil_temperature", [("value", real(303.15))])
        .component("reference", "reference", reference)
        .component(
            "adapter",
            "pressure_adapter",
            [("area_ratio", real(CYL_A2 / CYL_A1))],
        )
        .component("controller", model, servo_controller_params(model))
        .component("plant", "cyl004", [("y_start", real(Y_START))])
        .plant("plant")
        .controller("controller")
        .connect("oil.temperature", "plant.t_oil")
        .connect("reference.r", "controller.x_d")
        .connect("reference.r_dot", "controller.x_d_dot")
        .connect("reference.r_ddot", "controller.x_d_ddot")
        .connect("reference.r_dddot", "controller.x_d_dddot")
        .connect("plant.y", "controller.y")
        .connect("plant.y_dot", "controller.y_dot")
        .connect("plant.p1", "adapter.p1")
        .connect("plant.p2", "adapter.p2")
        .connect("adapter.p_load", "controller.p_load")
        .connect("controller.u", "plant.u")
        .time(0.0, stop, STEP)
        .coupling_order(&["oil", "adapter", "controller", "plant", "reference"])
        .axis("y", "reference.r", "plant.y", "m")
        .notes(&format!(
            "Swap matrix: the seed-002 controller {model} on the seed-004 cylinder cyl004 \
             ({cond}: the reference, start and step of that family's scenarios), reading \
             P_L = p1 - (A2/A1) p2 from the pressure adapter; its gains and ts are its own, \
             its plant data those of cyl004 (see fmu-pack/src/scenarios_swap.rs). No bands."
        ))
}

fn cyl_controller_params(model: &str) -> Vec<(&'static str, Param)> {
    match model {
        "cyl004_fl" => vec![
            ("m_nom", real(SERVO_M)),
            ("b_nom", real(SERVO_B)),
            ("a1", real(SERVO_A)),
            ("a2", real(SERVO_A)),
            ("v10", real(SERVO_VT / 2.0)),
            ("v20", real(SERVO_VT / 2.0)),
            ("beta_nom", real(SERVO_BETA)),
            ("k_v", real(SERVO_KV)),
            ("p_s", real(SERVO_PS)),
            ("r1", real(0.0)),
            ("r2", real(0.0)),
            ("r3", real(0.0)),
            ("r4", real(0.0)),
        ],
        "cyl004_fl_nn" => vec![
            ("m_nom", real(SERVO_M)),
            ("b_nom", real(SERVO_B)),
            ("a1", real(SERVO_A)),
            ("a2", real(SERVO_A)),
            ("v10", real(SERVO_VT / 2.0)),
            ("v20", real(SERVO_VT / 2.0)),
            ("beta_nom", real(SERVO_BETA)),
        ],
        _ => vec![],
    }
}

/// A seed-004 controller on the servo, on the seed-002 sine or multi-sine x 0.1.
pub fn cyl_controller_on_servo002(model: &str, multi: bool) -> Scenario {
    let sines: Vec<(f64, f64)> = if multi {
        SERVO002_MULTISINE.to_vec()
    } else {
        vec![(SERVO002_AMPLITUDE, SERVO002_OMEGA)]
    };
    let cond = if multi {
        "servo_multisine"
    } else {
        "servo_sine"
    };
    const CHANNELS: [(&str, &str); 3] = [
        ("amplitude1", "omega1"),
        ("amplitude2", "omega2"),
        ("amplitude3", "omega3"),
    ];
    let mut reference = vec![("mode", integer(0))];
    for ((amplitude, omega), (a, w)) in CHANNELS.iter().zip(&sines) {
        reference.push((amplitude, real(*a)));
        reference.push((omega, real(*w)));
    }
    let v0 = sines.iter().fold(0.0, |v, (a, w)| v + a * w);
    let id = format!("swap_{model}_on_{cond}");
    Scenario::new(&id, "002")
        .component("oil", "oil_temperature", [("value", real(303.15))])
        .component("reference", "reference", reference)
        .component("adapter", "pressure_adapter", [("p_s", real(SERVO_PS))])
        .component("controller", model, cyl_controller_params(model))
        .component(
            "plant",
            "servo002",
            [
                ("y_dot_start", real(v0)),
                ("p_load_start", real(SERVO_B * v0 / SERVO_A)),
            ],
        )
        .plant("plant")
        .controller("controller")
        .connect("oil.temperature", "controller.temperature")
        .connect("reference.r", "controller.x_d")
        .connect("reference.r_dot", "controller.x_d_dot")
        .connect("reference.r_ddot", "controller.x_d_ddot")
        .connect("reference.r_dddot", "controller.x_d_dddot")
        .connect("plant.y", "controller.y")
        .connect("plant.y_dot", "controller.y_dot")
        .connect("plant.p_load", "adapter.p_load_in")
        .connect("adapter.pa", "controller.p1")
        .connect("adapter.pb", "controller.p2")
        .connect("controller.u", "plant.u")
        .time(0.0, 2.0, 1e-3)
        .coupling_order(&["oil", "adapter", "controller", "plant", "reference"])
        .axis("y", "reference.r", "plant.y", "m")
        .notes(&format!(
            "Swap matrix: the seed-004 controller {model} on the seed-002 servo servo002 \
             ({cond}: the reference, start and step of that family's scenarios), reading the \
             chamber pressures of a symmetric ram p1, p2 = (P_s +/- P_L)/2 from the pressure \
             adapter and the oil temperature from a 30 C source; its gains and ts are its own, \
             its plant data those of servo002 (see fmu-pack/src/scenarios_swap.rs). No bands."
        ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry;

    #[test]
    fn every_swap_scenario_validates() {
        let models = registry::models();
        let s = all();
        assert_eq!(s.len(), 3 * 2 + 4 * 2);
        for sc in &s {
            sc.validate(&models).unwrap();
        }
        let ids: Vec<&str> = s.iter().map(|x| x.id.as_str()).collect();
        assert!(ids.contains(&"swap_servo002_pid_on_cyl004_sine_30c"));
        assert!(ids.contains(&"swap_cyl004_fl_nn_on_servo_multisine"));
    }
}
