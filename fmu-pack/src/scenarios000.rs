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
//!
//! Two conditions (docs/seed000.md):
//! - `rig` (the ids above): the project's plant, valves with a 20 ms first-order lag, the
//!   controllers sampled at 1 ms and compensating that lag. On these, the valve-activity band
//!   [`REVERSALS_MAX`] applies: a valve command that reverses more often fails.
//! - `paper` (`excavator000_trench_paper_<controller>`): what the paper assumes, static valves
//!   (`tau_valve = 0` in the plant and the controller) and a controller sampled at the step,
//!   0.1 ms; eqs. (56)/(57) on; the gains and e3 units unchanged. The confirming set
//!   `excavator000_trench_paper_pose2_<controller>` is the same from a start pose not used before
//!   ([`POSE2`]). Declared before they were run; which variants had been run before is in
//!   docs/seed000.md.

use crate::scenario::{boolean, real, string, Bound, Limit, Metric, Scenario};

/// Horizon (s): the ISSA trench ends at 6.253439 s (the last row of
/// planner/data/trench_issa.csv, 6.2534 s for the SSA one); whole 1 ms steps below both.
pub const TRENCH_T: f64 = 6.253;
/// Communication step (s).
pub const STEP: f64 = 1e-3;
/// End of the transient phase (s) for the paper's "error extremum in the transient and in the
/// steady phase" (it gives no instant): two time constants of F1's 0.8 1/s decay, where F1 has
/// fallen from 0.11 to 0.024 rad.
pub const TRANSIENT_END: f64 = 2.5;
/// The paper condition's communication step and controller sample (s): the paper's valves are
/// static and its controller continuous; 0.1 ms is the finest sample whose 6.253 s run stays
/// affordable (about 10x a 1 ms run).
pub const PAPER_STEP: f64 = 1e-4;
/// The second start pose of the paper condition (rad): the ISSA trench's first row
/// (0.5017822, -1.2538445, -0.1837832 rad) minus the paper's start offsets from it (29, -71.6,
/// -11 deg are +0.0044 / +0.0042 / -0.0082 rad off it), so the same distance with every sign
/// turned. Not run before it was declared.
pub const POSE2: [f64; 3] = [
    2.0 * 0.501_782_159_948_369_7 - 29.0 * DEG,
    2.0 * -1.253_844_534_632_726_5 + 71.6 * DEG,
    2.0 * -0.183_783_170_235_002_93 + 11.0 * DEG,
];
const DEG: f64 = std::f64::consts::PI / 180.0;
/// The valve-activity band of the rig trench (reversals per second of each valve command):
/// the corner frequency of the plant's 20 ms valve, 1 / (2 pi 0.02 s) = 7.96 Hz, taken as a
/// reversal rate, i.e. a full command oscillation at half the corner frequency. At that
/// frequency the valve already lags its command by 27 deg; a command oscillating faster is
/// a loop fighting its own valve, not one following the trench (whose references reverse a few
/// times in 6 s). Stated before the metric was measured.
pub const REVERSALS_MAX: f64 = 1.0 / (2.0 * std::f64::consts::PI * 0.02);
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

/// The scenario id of a controller on the ISSA trench under the paper condition, from the
/// paper's start pose (`pose2 = false`) or from [`POSE2`].
pub fn paper_id(controller: &str, pose2: bool) -> String {
    if pose2 {
        format!("excavator000_trench_paper_pose2_{controller}")
    } else {
        format!("excavator000_trench_paper_{controller}")
    }
}

/// The condition a scenario is run under.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Cond {
    /// The project's plant: 20 ms valve lag, 1 ms controller sample.
    Rig,
    /// Static valves, 0.1 ms sample and step; an optional start pose other than the paper's.
    Paper(Option<[f64; 3]>),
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
                Cond::Rig,
            ));
        }
    }
    v.push(scenario(
        "excavator000_trench_ssa_tsblf",
        "tsblf",
        "TSBLF",
        "ssa",
        true,
        Cond::Rig,
    ));
    for (c, label) in CONTROLLERS {
        for pose2 in [false, true] {
            v.push(scenario(
                &paper_id(c, pose2),
                c,
                label,
                "issa",
                true,
                Cond::Paper(pose2.then_some(POSE2)),
            ));
        }
    }
    v
}

fn scenario(
    id: &str,
    controller: &str,
    label: &str,
    planner: &str,
    disturbed: bool,
    cond: Cond,
) -> Scenario {
    let table = format!("trench_{planner}.csv");
    let step = match cond {
        Cond::Rig => STEP,
        Cond::Paper(_) => PAPER_STEP,
    };
    let mut controller_params = Vec::new();
    let mut plant_params = vec![
        ("unmodelled_on", boolean(disturbed)),
        ("disturbance_on", boolean(disturbed)),
    ];
    if let Cond::Paper(pose) = cond {
        controller_params.push(("tau_valve", real(0.0)));
        controller_params.push(("ts", real(PAPER_STEP)));
        plant_params.push(("tau_valve", real(0.0)));
        if let Some(q) = pose {
            for (j, x) in JOINTS.iter().zip(q) {
                let name: &'static str = match *j {
                    "boom" => "q_start_boom",
                    "stick" => "q_start_stick",
                    _ => "q_start_bucket",
                };
                plant_params.push((name, real(x)));
            }
        }
    }
    let mut s = Scenario::new(id, "000")
        .component(
            "reference",
            "joint_reference",
            [("table_file", string(&table))],
        )
        .component(
            "controller",
            &format!("excavator000_{controller}"),
            controller_params,
        )
        .component("plant", "excavator000", plant_params)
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
        .time(0.0, TRENCH_T, step)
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
            // The joint's two valve commands: plotted under its tracking, and their activity
            // (command_variation, command_reversals) computed.
            .command(&format!("controller.u1_{j}"))
            .command(&format!("controller.u2_{j}"));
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
                .window(from, to)
                .command(&format!("controller.u1_{j}"))
                .command(&format!("controller.u2_{j}"));
        }
        if cond == Cond::Rig {
            s = s.band(
                Metric::CommandReversals,
                &format!("q_{j}"),
                Limit::Max(REVERSALS_MAX),
                "ours (issue 20), stated before measuring: each valve command reverses at most \
                 1/(2 pi tau_valve) = 7.96 times per second (tau_valve = 20 ms, the plant's \
                 valve lag; dead band 0.02 of the stroke)",
            );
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
    let condition = match cond {
        Cond::Rig => {
            "rig condition: 20 ms valve lag, h = ts = 1 ms; start 29, -71.6, -11 deg".to_owned()
        }
        Cond::Paper(pose) => format!(
            "paper condition: static valves, h = ts = 0.1 ms; start {}",
            match pose {
                None => "29, -71.6, -11 deg".to_owned(),
                Some(q) => format!("{:.5} / {:.5} / {:.5} rad (POSE2)", q[0], q[1], q[2]),
            }
        ),
    };
    s.notes(&format!(
        "Seed 000, {label} inlet-flow controller with the adaptive return-pressure controller \
         (P_bd = 2 MPa) on the {} trench ({TRENCH_T} s); {condition}; {}. \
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
        assert_eq!(all.len(), 13);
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
