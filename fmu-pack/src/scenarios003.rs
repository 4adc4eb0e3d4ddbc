//! Seed-003 scenarios: the boom `boom003` under the adaptive robust controller (with and
//! without its dead-band inverse) and the PID baseline, on the paper's test, a boom sine of
//! 40° amplitude about −2° (Sec. V), with an unknown payload.
//!
//! Ids: `boom003_sine_arc`, `boom003_sine_arc_nodbi`, `boom003_sine_pid`.
//!
//! - Period: not stated in the paper. [`PERIOD`] = 20 s, as MODELING-NOTES propose: peak
//!   0.70 rad × 2π/20 s = 0.22 rad/s of boom rate, about 75 L/min of the SWE85 cylinder's cap
//!   side at 0.6 m/rad, which the default valve section (120 L/min) and pump (126 L/min) can
//!   supply with reserve; a 10 s period would need 150 L/min, beyond the pump. One period,
//!   started at the trough (`θ_d = −2° − 40° cos(2π t/20 s)`, phase −π/2) so that the boom
//!   starts at rest on the reference, as a rig run does.
//! - Payload: [`PAYLOAD`] = 400 kg at the bucket tip in the plant (about a full 0.25 m³ bucket of
//!   soil); the controllers' nominal model has none (the ARC's q̂1 starts at 1).
//! - Units: the reference generator declares m; its outputs feed the controllers'
//!   unit-less reference inputs (rad; see fmu-controller/src/boom003_arc.rs), and its
//!   amplitude and offset parameters are given in rad. The axis `theta` is the controller's
//!   `theta_ref` against its `theta_meas` (rad): the reference and the measurement of the same
//!   sample, so the error is exactly the `e` the controller acted on.
//!
//! Band: the paper's "peak error is less than 4 degrees" on the ARC. The ordering ARC < PID and
//! ARC < ARC without dead-band inverse is the family `boom003_sine` (families.rs).

use crate::scenario::{boolean, integer, real, Metric, Scenario};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
/// Reference period (s).
pub const PERIOD: f64 = 20.0;
/// Reference amplitude and centre (rad).
pub const AMPLITUDE: f64 = 40.0 * DEG;
pub const CENTRE: f64 = -2.0 * DEG;
/// The plant's payload (kg), unknown to the controllers.
pub const PAYLOAD: f64 = 400.0;
/// Communication step (s).
pub const STEP: f64 = 1e-3;
/// The paper's peak error (rad).
pub const PEAK_ERROR: f64 = 4.0 * DEG;

/// Every seed-003 scenario.
pub fn all() -> Vec<Scenario> {
    vec![
        scenario("arc", "boom003_arc", Some(true)),
        scenario("arc_nodbi", "boom003_arc", Some(false)),
        scenario("pid", "boom003_pid", None),
    ]
}

fn scenario(suffix: &str, model: &str, dbi: Option<bool>) -> Scenario {
    let id = format!("boom003_sine_{suffix}");
    let controller: Vec<(&str, crate::scenario::Param)> = match dbi {
        Some(on) => vec![("dead_band_inverse", boolean(on))],
        None => vec![],
    };
    let label = match dbi {
        Some(true) => "ARC",
        Some(false) => "ARC without dead-band inverse",
        None => "PID",
    };
    let mut s = Scenario::new(&id, "003")
        .component(
            "reference",
            "reference",
            [
                ("mode", integer(0)),
                ("offset", real(CENTRE)),
                ("amplitude1", real(AMPLITUDE)),
                ("omega1", real(2.0 * PI / PERIOD)),
                ("phase1", real(-PI / 2.0)),
            ],
        )
        .component("controller", model, controller)
        .component(
            "plant",
            "boom003",
            [
                ("m_payload", real(PAYLOAD)),
                ("theta_start", real(CENTRE - AMPLITUDE)),
            ],
        )
        .plant("plant")
        .controller("controller")
        .connect("reference.r", "controller.theta_d")
        .connect("reference.r_dot", "controller.theta_d_dot")
        .connect("reference.r_ddot", "controller.theta_d_ddot")
        .connect("plant.theta", "controller.theta")
        .connect("plant.theta_dot", "controller.theta_dot")
        .connect("plant.p1", "controller.p1")
        .connect("plant.p2", "controller.p2")
        .connect("controller.u", "plant.u")
        .time(0.0, PERIOD, STEP)
        .coupling_order(&["controller", "plant", "reference"])
        .axis(
            "theta",
            "controller.theta_ref",
            "controller.theta_meas",
            "rad",
        );
    if dbi == Some(true) {
        s = s.paper_band(
            Metric::MaxAbsError,
            "theta",
            PEAK_ERROR,
            "seed 003, Sec. V: the peak error is less than 4 degrees",
        );
    }
    s.notes(&format!(
        "Seed 003, {label} ({model}) on the boom003 SWE85 boom with a {PAYLOAD} kg payload the \
         controller does not know. Reference: theta_d = -2 deg - 40 deg cos(2 pi t / 20 s) \
         (the paper: 40 deg amplitude about -2 deg, period not given; 20 s = 0.22 rad/s peak, \
         within the valve and pump), one period, the boom at rest on the reference at t = 0; \
         h = 1 ms. The reference generator's outputs (declared m) carry rad into the \
         controller's unit-less reference inputs; the axis is the controller's sampled \
         reference and measurement (rad). Band: the paper's 4 deg peak error on the ARC; \
         ARC < PID and ARC < ARC without dead-band inverse in the family boom003_sine."
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry;
    use crate::scenario::Limit;

    #[test]
    fn every_seed_003_scenario_validates() {
        let models = registry::models();
        let s = all();
        assert_eq!(s.len(), 3);
        for sc in &s {
            sc.validate(&models).unwrap();
        }
        assert_eq!(s[0].bands[0].limit, Limit::Max(4.0 * DEG));
    }
}
