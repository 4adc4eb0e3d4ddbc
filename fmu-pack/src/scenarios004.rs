//! Seed-004 scenarios: the cylinder `cyl004` under each of its four controllers (plus FL-neural
//! with the retrained weights) on the paper's two test trajectories at 20, 30 and 40 °C, with
//! the paper's Tables 7 and 8 as upper bounds.
//!
//! Ids: `cyl004_<poly|sine>_<20|30|40>c_<fl|fl_nn|fl_nn_rt|pid|pidff>`.
//!
//! Components: `oil` (oil_temperature, constant at the scenario's temperature) feeds the
//! plant's `t_oil`; the plant's `temperature` (its tank sensor) feeds the controller's
//! `temperature`. The temperature is an input of both, and SSP binds parameters, not inputs, so
//! the constant comes from a source FMU; the reference generator cannot be that source because
//! its outputs are declared in metres and a connection needs equal units.
//!
//! Trajectories (the paper's Fig. 7 is not in the text):
//! - `poly`: the 7th-order point-to-point of the reference generator (mode 1),
//!   −0.08 → +0.08 m in [`POLY_DURATION`] = 5 s and back, 10 s. MODELING-NOTES propose 4 s
//!   (peak 35/16 · 0.16 m / 4 s = 0.0875 m/s), which the cyl004 plant cannot follow: it retracts
//!   at most 0.079 m/s at −10 V at 30 °C (0.081 m/s with the valve wide open), so every
//!   controller would saturate for about 0.7 s of the return stroke. 5 s peaks at 0.07 m/s (see
//!   [`POLY_DURATION`]). The bands stay the paper's.
//! - `sine`: 0.08 m amplitude, 8.3 s period (Sec. 6), one period, started at its trough
//!   (`x_d = −0.08 cos(2π t/8.3)`, i.e. phase −π/2) so that the piston starts at rest on the
//!   reference, as a rig experiment does (the paper gives no phase). Peak speed 0.061 m/s.
//!
//! Both start with the piston at rest at y = −0.08 m with the plant's slow-extension rest
//! pressures; h = 0.5 ms, the paper's control period, which is also every controller's ts.

use crate::scenario::{real, string, Metric, Scenario};
use std::f64::consts::PI;

/// Every seed-004 scenario.
pub fn all() -> Vec<Scenario> {
    let mut v = Vec::new();
    for traj in [Trajectory::Poly, Trajectory::Sine] {
        for t_c in [20, 30, 40] {
            for c in &CONTROLLERS {
                v.push(scenario(traj, t_c, c));
            }
        }
    }
    v
}

/// Communication step (s): the rig's 0.5 ms control period.
pub const STEP: f64 = 5e-4;
/// Start position (m): the trajectories' start.
pub const Y_START: f64 = -0.08;
/// Duration of each motion of the polynomial trajectory (s). MODELING-NOTES propose 4 s, but
/// that profile peaks at 0.0875 m/s and the plant (Table 1 with the line losses) retracts at
/// 0.079 m/s at most with -10 V (0.081 m/s with the valve wide open): on the return stroke
/// every controller saturates for about 0.7 s, so the errors would measure the plant, not the
/// controller, and no band of Table 7 could hold. The paper's rig tracked its Fig. 7 profile
/// (not in the text), so that profile must have been slower than the retraction limit. 5 s
/// (peak 0.07 m/s, 89 % of the limit) is the slowest whole second that leaves margin; measured
/// with it (harness master), the PID lands on Table 7's figures (RMSE/peak 10.4/45.5, 6.3/21.6,
/// 5.0/14.4 e-4 m at 20/30/40 C against the paper's 11.0/47.6, 7.05/25.6, 5.77/17.4).
pub const POLY_DURATION: f64 = 5.0;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Trajectory {
    Poly,
    Sine,
}

/// A controller variant: scenario suffix, model, extra parameters, Table 7/8 column.
struct Controller {
    suffix: &'static str,
    model: &'static str,
    weights: Option<&'static str>,
    /// Column of Tables 7 and 8: 0 PID, 1 PID+FF, 2 Analytical, 3 Neural Temp.
    column: usize,
    label: &'static str,
}

const CONTROLLERS: [Controller; 5] = [
    Controller {
        suffix: "fl",
        model: "cyl004_fl",
        weights: None,
        column: 2,
        label: "Analytical",
    },
    Controller {
        suffix: "fl_nn",
        model: "cyl004_fl_nn",
        weights: None,
        column: 3,
        label: "Neural Temp",
    },
    Controller {
        suffix: "fl_nn_rt",
        model: "cyl004_fl_nn",
        weights: Some("retrained.json"),
        column: 3,
        label: "Neural Temp",
    },
    Controller {
        suffix: "pid",
        model: "cyl004_pid",
        weights: None,
        column: 0,
        label: "PID",
    },
    Controller {
        suffix: "pidff",
        model: "cyl004_pidff",
        weights: None,
        column: 1,
        label: "PID+FF",
    },
];

/// Table 7 (polynomial) and Table 8 (sine) of seed 004: per temperature 20, 30, 40 °C, per
/// column (PID, PID+FF, Analytical, Neural Temp), (RMSE, highest error) in 1e-4 m.
pub const TABLE7: [[(f64, f64); 4]; 3] = [
    [(11.0, 47.6), (3.61, 16.7), (2.47, 10.0), (1.37, 8.6)],
    [(7.05, 25.6), (2.53, 7.8), (1.45, 5.6), (1.17, 4.6)],
    [(5.77, 17.4), (2.81, 8.6), (1.30, 4.46), (1.1, 4.0)],
];
pub const TABLE8: [[(f64, f64); 4]; 3] = [
    [(4.20, 9.4), (1.83, 4.2), (2.67, 6.7), (1.5, 4.3)],
    [(3.12, 5.4), (1.76, 4.5), (1.63, 5.4), (1.26, 2.8)],
    [(2.88, 5.1), (1.83, 4.5), (1.8, 4.5), (1.08, 2.4)],
];

fn scenario(traj: Trajectory, t_c: i32, c: &Controller) -> Scenario {
    let (name, stop, table, table_name) = match traj {
        Trajectory::Poly => ("poly", 2.0 * POLY_DURATION, &TABLE7, "Table 7 (polynomial)"),
        Trajectory::Sine => ("sine", 8.3, &TABLE8, "Table 8 (sine)"),
    };
    let id = format!("cyl004_{name}_{t_c}c_{}", c.suffix);
    let reference: Vec<(&str, crate::scenario::Param)> = match traj {
        Trajectory::Poly => vec![
            ("mode", crate::scenario::integer(1)),
            ("p_start", real(-0.08)),
            ("p_end", real(0.08)),
            ("t_start", real(0.0)),
            ("duration", real(POLY_DURATION)),
            ("hold", real(0.0)),
        ],
        Trajectory::Sine => vec![
            ("mode", crate::scenario::integer(0)),
            ("amplitude1", real(0.08)),
            ("omega1", real(2.0 * PI / 8.3)),
            ("phase1", real(-PI / 2.0)),
        ],
    };
    let kelvin = 273.15 + f64::from(t_c);
    let controller_params: Vec<(&str, crate::scenario::Param)> = match c.weights {
        Some(file) => vec![("weights_file", string(file))],
        None => vec![],
    };
    let row = match t_c {
        20 => 0,
        30 => 1,
        _ => 2,
    };
    let (rmse, peak) = table[row][c.column];
    let weights_note = match c.weights {
        Some(file) => format!(
            " with the weights retrained on this plant ({file}, scripts/train-004); the band \
             is the paper's Neural Temp column"
        ),
        None => String::new(),
    };
    Scenario::new(&id, "004")
        .component("oil", "oil_temperature", [("value", real(kelvin))])
        .component("reference", "reference", reference)
        .component("controller", c.model, controller_params)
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
        .connect("plant.p1", "controller.p1")
        .connect("plant.p2", "controller.p2")
        .connect("plant.temperature", "controller.temperature")
        .connect("controller.u", "plant.u")
        .time(0.0, stop, STEP)
        .coupling_order(&["oil", "controller", "plant", "reference"])
        .axis("y", "reference.r", "plant.y", "m")
        .paper_band(
            Metric::Rmse,
            "y",
            rmse * 1e-4,
            &format!(
                "seed 004, {table_name}, {t_c} C, {}: RMSE = {rmse}e-4 m",
                c.label
            ),
        )
        .paper_band(
            Metric::MaxAbsError,
            "y",
            peak * 1e-4,
            &format!(
                "seed 004, {table_name}, {t_c} C, {}: highest error = {peak}e-4 m",
                c.label
            ),
        )
        .notes(&format!(
            "Seed 004, {} ({}) on the cyl004 cylinder at {t_c} C oil{weights_note}. {}; the \
             piston starts at rest at y = -0.08 m; h = 0.5 ms. Bands: the paper's {table_name} \
             as upper bounds.",
            c.label,
            c.model,
            match traj {
                Trajectory::Poly =>
                    "Reference: 7th-order point-to-point -0.08 -> +0.08 m in 5 s and back (10 s; \
                     the notes' 4 s needs 0.0875 m/s, beyond the plant's 0.079 m/s retraction)",
                Trajectory::Sine =>
                    "Reference: x_d = -0.08 cos(2 pi t / 8.3 s) m, one period (8.3 s)",
            },
        ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry;
    use crate::scenario::Limit;

    #[test]
    fn every_seed_004_scenario_validates() {
        let models = registry::models();
        let s = all();
        assert_eq!(s.len(), 2 * 3 * 5);
        for sc in &s {
            sc.validate(&models).unwrap();
        }
        let ids: Vec<&str> = s.iter().map(|x| x.id.as_str()).collect();
        assert!(ids.contains(&"cyl004_poly_20c_fl"));
        assert!(ids.contains(&"cyl004_sine_40c_pidff"));
        assert!(ids.contains(&"cyl004_sine_30c_fl_nn_rt"));
    }

    /// The bands are the paper's numbers, e.g. 30 °C Neural Temp on the sine: 1.26e-4 / 2.8e-4 m.
    #[test]
    fn bands_are_the_tables() {
        let s = all();
        let find = |id: &str| s.iter().find(|x| x.id == id).unwrap();
        let b = &find("cyl004_sine_30c_fl_nn").bands;
        assert_eq!(b[0].limit, Limit::Max(1.26e-4));
        assert_eq!(b[1].limit, Limit::Max(2.8e-4));
        let b = &find("cyl004_poly_20c_pid").bands;
        assert_eq!(b[0].limit, Limit::Max(11.0e-4));
        assert_eq!(b[1].limit, Limit::Max(47.6e-4));
        let b = &find("cyl004_poly_40c_fl").bands;
        assert!(matches!(b[1].limit, Limit::Max(x) if (x - 4.46e-4).abs() < 1e-15));
    }
}
