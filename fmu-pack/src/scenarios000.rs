//! Seed-000 scenarios: the `excavator000` plant under each of the paper's three inlet-flow
//! controllers (`excavator000_tsblf`, `excavator000_tlblf`, `excavator000_smc`, each with the
//! adaptive return-pressure controller) on the planned trench, from the paper's initial state
//! 29°, −71.6°, −11° (the plant's default: 0.0044 / 0.0042 / 0.0082 rad off the trench's first
//! row).
//!
//! Ids: `excavator000_trench_<controller>` (the ISSA trench with eq. (56)'s 5 % unmodelled
//! dynamics and eq. (57)'s disturbances on: the paper's Sec. V-B condition),
//! `excavator000_trench_<controller>_nominal` (both off) and `excavator000_trench_ssa_tsblf`
//! (the SSA-planned trench, TSBLF, disturbances on).
//!
//! Components: the joint reference (`joint_reference`, the table `trench_issa.csv` or
//! `trench_ssa.csv` of its resources: the planner's trenches at 10 ms, made by
//! scripts/trench-tables, natural cubic spline), the controller and the plant; coupling order
//! controller, plant, reference; h = 1 ms (the controller's ts). The axes use the controller's
//! echo of the reference extrapolated to the end of the step (`q_d_<joint>`), so that the error
//! is compared at the instant the plant's angle is.
//!
//! Bands (Sec. V-B): TSBLF and TLBLF keep every sample of every joint inside `|e1| < F1(t)`
//! (the barriers `q_d ± F1` computed by the controller); the SMC is allowed to cross (the paper
//! says it does) and its count is only reported. The family `excavator000_trench` ranks them.

use crate::scenario::{boolean, string, Bound, Limit, Metric, Scenario};

/// Horizon (s): the ISSA trench ends at 6.253439 s (the last row of
/// planner/data/trench_issa.csv, 6.2534 s for the SSA one); whole 1 ms steps below both.
pub const TRENCH_T: f64 = 6.253;
/// Communication step (s).
pub const STEP: f64 = 1e-3;
/// End of the transient phase (s) for the paper's "error extremum in the transient and in the
/// steady phase" (it gives no instant): two time constants of F1's 0.8 1/s decay, where F1 has
/// fallen from 0.11 to 0.024 rad.
pub const TRANSIENT_END: f64 = 2.5;
/// The joints, in the plant's and the tables' names.
pub const JOINTS: [&str; 3] = ["boom", "stick", "bucket"];
/// The controllers: (model identifier suffix, label).
pub const CONTROLLERS: [(&str, &str); 3] = [("tsblf", "TSBLF"), ("tlblf", "TLBLF"), ("smc", "SMC")];

/// The scenario id of a controller on the ISSA trench.
pub fn trench_id(controller: &str, disturbed: bool) -> String {
    if disturbed {
        format!("excavator000_trench_{controller}")
    } else {
        format!("excavator000_trench_{controller}_nominal")
    }
}

/// Every seed-000 scenario.
pub fn all() -> Vec<Scenario> {
    let mut v = Vec::new();
    for (c, label) in CONTROLLERS {
        for disturbed in [true, false] {
            v.push(scenario(
                &trench_id(c, disturbed),
                c,
                label,
                "issa",
                disturbed,
            ));
        }
    }
    v.push(scenario(
        "excavator000_trench_ssa_tsblf",
        "tsblf",
        "TSBLF",
        "ssa",
        true,
    ));
    v
}

fn scenario(id: &str, controller: &str, label: &str, planner: &str, disturbed: bool) -> Scenario {
    let table = format!("trench_{planner}.csv");
    let mut s = Scenario::new(id, "000")
        .component(
            "reference",
            "joint_reference",
            [("table_file", string(&table))],
        )
        .component(
            "controller",
            &format!("excavator000_{controller}"),
            Vec::new(),
        )
        .component(
            "plant",
            "excavator000",
            [
                ("unmodelled_on", boolean(disturbed)),
                ("disturbance_on", boolean(disturbed)),
            ],
        )
        .plant("plant")
        .controller("controller");
    for j in JOINTS {
        for x in ["x_d", "x_d_dot", "x_d_ddot", "x_d_dddot"] {
            s = s.connect(
                &format!("reference.{x}_{j}"),
                &format!("controller.{x}_{j}"),
            );
        }
        for y in ["q", "q_dot", "p1", "p2"] {
            s = s.connect(&format!("plant.{y}_{j}"), &format!("controller.{y}_{j}"));
        }
        for u in ["u1", "u2"] {
            s = s.connect(&format!("controller.{u}_{j}"), &format!("plant.{u}_{j}"));
        }
    }
    s = s
        .time(0.0, TRENCH_T, STEP)
        .coupling_order(&["controller", "plant", "reference"]);
    for j in JOINTS {
        s = s
            .axis(
                &format!("q_{j}"),
                &format!("controller.q_d_{j}"),
                &format!("plant.q_{j}"),
                "rad",
            )
            .barriers(
                Some(Bound::Signal(format!("controller.q_lo_{j}"))),
                Some(Bound::Signal(format!("controller.q_hi_{j}"))),
            )
            // The joint's two valve commands under its tracking in the plots.
            .plot(&format!("controller.u1_{j}"))
            .plot(&format!("controller.u2_{j}"));
        // The same signals in the transient and in the steady phase (metrics only).
        for (phase, from, to) in [
            ("transient", 0.0, TRANSIENT_END),
            ("steady", TRANSIENT_END, TRENCH_T),
        ] {
            s = s
                .axis(
                    &format!("q_{j}_{phase}"),
                    &format!("controller.q_d_{j}"),
                    &format!("plant.q_{j}"),
                    "rad",
                )
                .window(from, to);
        }
        if controller != "smc" {
            s = s.band(
                Metric::BarrierViolations,
                &format!("q_{j}"),
                Limit::Max(0.0),
                "seed 000, Sec. V-B: |e1| < F1(t) = 0.1 exp(-0.8 t) + 0.01 rad at every sample",
            );
        }
    }
    // The return-pressure loop (Fig. 11): the held chamber at P_bd = 2 MPa. Band stated
    // before the run: mean |P_held - P_bd| within 10 % of P_bd on every joint.
    for j in JOINTS {
        s = s
            .axis(
                &format!("p_back_{j}"),
                "controller.p_back_ref",
                &format!("controller.p_held_{j}"),
                "Pa",
            )
            .band(
                Metric::MeanAbsError,
                &format!("p_back_{j}"),
                Limit::Max(0.2e6),
                "seed 000, Sec. V-B / Fig. 11: the back pressure held at 2 MPa (band: 10 %)",
            );
    }
    // The networks against what they estimate (Figs. 13-14; the plant outputs the true
    // terms). Band stated before the run: RMS error below half the RMS of the true term; on
    // the nominal plant the true terms are 0 and the estimates show only the loop's mismatch
    // (axes without a band).
    for j in JOINTS {
        for (name, est, truth, unit) in [
            ("f1", "nn1", "qdd_unmod", "rad/s2"),
            ("f2", "nn2", "dp_unmod", "Pa/s"),
        ] {
            s = s.axis(
                &format!("{name}_{j}"),
                &format!("plant.{truth}_{j}"),
                &format!("controller.{est}_{j}"),
                unit,
            );
            if disturbed {
                s = s.band(
                    Metric::RelativeRmse,
                    &format!("{name}_{j}"),
                    Limit::Max(0.5),
                    "seed 000, Sec. V-B / Figs. 13-14: the estimates follow the unmodelled terms",
                );
            }
        }
    }
    s = s.total("pump_energy", "plant.e_pump", "J");
    s.notes(&format!(
        "Seed 000, {label} inlet-flow controller with the adaptive return-pressure controller \
         (P_bd = 2 MPa) on the {} trench ({TRENCH_T} s) from 29, -71.6, -11 deg; h = 1 ms; {}. \
         Bands: {}",
        planner.to_uppercase(),
        if disturbed {
            "unmodelled dynamics (5 %) and the eq. (57) disturbances on"
        } else {
            "nominal plant"
        },
        if controller == "smc" {
            "none (the SMC may cross F1; the count is reported)"
        } else {
            "no sample outside the barrier F1(t)"
        }
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry;

    #[test]
    fn every_seed_000_scenario_validates() {
        let models = registry::models();
        let all = all();
        assert_eq!(all.len(), 7);
        for sc in all {
            sc.validate(&models).unwrap();
        }
    }

    /// A phase window must lie inside the run; the transient and steady windows do.
    #[test]
    fn phase_windows_lie_inside_the_run() {
        let models = registry::models();
        let mut sc = all().remove(0);
        let windows: Vec<_> = sc.axes.iter().filter_map(|a| a.window).collect();
        assert_eq!(
            windows,
            [(0.0, TRANSIENT_END), (TRANSIENT_END, TRENCH_T)].repeat(3)
        );
        sc.axes[1].window = Some((TRANSIENT_END, TRENCH_T + 1.0));
        let p = sc.problems(&models);
        assert!(p.iter().any(|m| m.contains("window")), "{p:?}");
    }
}
