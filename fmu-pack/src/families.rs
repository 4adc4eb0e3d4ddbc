//! The scenario families: one per comparison table of a paper; [`all`] lists them.

use crate::family::{Dist, Family};
use crate::scenario::{Limit, Metric};

/// Every family: the files `scenarios/<seed>/families/<id>.toml`, read and checked against
/// `scenarios`.
pub fn load(scenarios: &[crate::scenario::Scenario]) -> crate::Result<Vec<Family>> {
    crate::family_file::load_dir(&crate::scenario_file::default_dir(), scenarios)
}

/// Every family (tests: the files must load).
#[cfg(test)]
pub fn all() -> Vec<Family> {
    load(&crate::scenarios::all()).unwrap_or_else(|e| panic!("{e}"))
}

/// Every family, as built by the Rust builders below.
pub fn built() -> Vec<Family> {
    let mut v = servo002();
    v.extend(servo002_rig(&v));
    v.extend(boom003());
    v.extend(boom003_rig(&v));
    v.extend(cyl004());
    v.extend(excavator000());
    v.extend(manip001());
    // The orderings and ratios known to miss, with their recorded side, figure and reason.
    crate::known::apply_to_families(v, crate::known::CHECKS)
}

/// Seed 000, Sec. V-B: TSBLF, TLBLF and SMC on the ISSA trench with the 5 % model error and the
/// disturbances on, ranked as the paper ranks them: the mean over the joints of the error's
/// range (max - min) in the transient and in the steady phase, TSBLF < TLBLF < SMC (paper
/// 0.01 / 0.026 / 0.06 and 0.001 / 0.01 / 0.04, printed "mm" for angles; the phases split at
/// [`crate::papers::seed000::TRANSIENT_END`]), and per joint the TSBLF's overshoot and time to
/// settle below the TLBLF's (paper: -28.6 / -93.8 / -85.7 % and -28.3 / -39.4 / -85.5 %).
/// Stated before the controllers were run on the trench in the harness.
///
/// Under two conditions (issue 20; docs/seed000.md): `excavator000_trench` is the `rig` (the
/// project's plant: 20 ms valve lag, 1 ms sample), one nominal run until its declared draws
/// (docs/seed000.md) are run and committed; `excavator000_trench_paper` is the paper's
/// (static valves, 0.1 ms), with the same bands and orderings, and
/// `excavator000_trench_paper_pose2` confirms it from a start pose not used before.
fn excavator000() -> Vec<Family> {
    use crate::papers::seed000::{paper_id, trench_id, CONTROLLERS};
    let per_controller = |id: fn(&str, bool) -> String, flag: bool| -> Vec<String> {
        CONTROLLERS.iter().map(|(c, _)| id(c, flag)).collect()
    };
    let ids = per_controller(trench_id, true);
    let f = trench_family(
        "excavator000_trench",
        "Seed 000, ISSA trench with 5 % model error and disturbances: TSBLF, TLBLF, SMC \
         (rig: 20 ms valve lag, 1 ms sample)",
        &ids,
    );
    // The rig trench's draws are declared in docs/seed000.md (before any was run) and not yet
    // in the data: until they are run and committed, this family is decided by its one run.
    let paper = trench_family(
        "excavator000_trench_paper",
        "Seed 000, ISSA trench with 5 % model error and disturbances: TSBLF, TLBLF, SMC \
         (paper: static valves, 0.1 ms sample)",
        &per_controller(paper_id, false),
    );
    let pose2 = trench_family(
        "excavator000_trench_paper_pose2",
        "Seed 000, the paper condition from a second start pose (confirmation): TSBLF, TLBLF, SMC",
        &per_controller(paper_id, true),
    );
    let nominal = per_controller(trench_id, false);
    let mut n = Family::new(
        "excavator000_trench_nominal",
        "000",
        "Seed 000, ISSA trench, nominal plant (no model error, no disturbance): TSBLF, TLBLF, SMC",
    )
    .paper_source(
        "none: the paper compares the controllers with the model error and the disturbances on",
    );
    for ((_, label), id) in CONTROLLERS.iter().zip(&nominal) {
        n = n.scenario(id, label, &[]);
    }
    let planners = Family::new(
        "excavator000_planners",
        "000",
        "Seed 000, TSBLF on the ISSA- and on the SSA-planned trench, disturbances on",
    )
    .paper_source("seed 000, Sec. IV (the planners) and V-B (the TSBLF's bands)")
    .scenario(&ids[0], "TSBLF, ISSA trench", &[])
    .scenario("excavator000_trench_ssa_tsblf", "TSBLF, SSA trench", &[]);
    vec![f, paper, pose2, n, planners]
}

/// A seed-000 trench family over `all` (TSBLF, TLBLF, SMC scenarios in that order) with the
/// paper's Sec. V-B orderings.
fn trench_family(id: &str, title: &str, ids: &[String]) -> Family {
    let all: Vec<&str> = ids.iter().map(String::as_str).collect();
    let all = all.as_slice();
    use crate::papers::seed000::{CONTROLLERS, JOINTS};
    let mut f = Family::new(id, "000", title).paper_source(
        "seed 000, Sec. V-B (mean error extremum: transient 0.01 / 0.026 / 0.06, steady \
         0.001 / 0.01 / 0.04; TSBLF overshoot -28.6 / -93.8 / -85.7 % and settling time \
         -28.3 / -39.4 / -85.5 % against TLBLF, boom / stick / bucket)",
    );
    for ((_, label), id) in CONTROLLERS.iter().zip(all) {
        f = f.scenario(id, label, &[]);
    }
    for phase in ["transient", "steady"] {
        let joints: Vec<String> = JOINTS.iter().map(|j| format!("q_{j}_{phase}")).collect();
        f = f.ordering(
            Metric::ErrorRange,
            &joints.join("+"),
            all,
            &format!(
                "seed 000, Sec. V-B: mean over the joints of the error extremum (max - min) in \
                 the {phase} phase, TSBLF < TLBLF < SMC"
            ),
        );
    }
    for j in JOINTS {
        let axis = format!("q_{j}");
        for metric in [Metric::Overshoot, Metric::SettlingTime] {
            f = f.ordering(
                metric,
                &axis,
                &all[..2],
                "seed 000, Sec. V-B: the TSBLF's overshoot and time to settle below the TLBLF's \
                 on every joint",
            );
        }
    }
    f
}

/// The paper's figures as (max |e|, mean |e|, sigma) in metres; sigma is the spread of |e|
/// (`std_abs_error`, see python/excavator_fmu/metrics.py).
fn me_mu_sigma(scale: f64, me_mm: f64, mu_mm: f64, sigma_mm: f64) -> [(Metric, f64); 3] {
    [
        (Metric::MaxAbsError, scale * me_mm * 1e-3),
        (Metric::MeanAbsError, scale * mu_mm * 1e-3),
        (Metric::StdAbsError, scale * sigma_mm * 1e-3),
    ]
}

/// The ratio bands, stated before any of the three controllers was run on this plant.
///
/// The paper's ratio is mean |e| of a controller over mean |e| of the PID. Our plant is not the
/// paper's Table 1 (P_s 21 instead of 4 MPa, C_t and k_v read from garbled entries; see
/// fmu-plant/src/servo002.rs), and the PID alone already does 2.5 times better on it than the
/// paper reports (Me 2.3 vs 5.9 mm), so each controller's gain over the PID cannot be expected to
/// carry over exactly. "Near the paper's" is taken as within a factor 1.5 either way:
/// `[ratio / 1.5, ratio * 1.5]`. An improvement ("X improves on Y", ratio < 1) caps strictly
/// below 1, at `min(1.5 ratio, (1 + ratio) / 2)`: halfway between the paper's gain and none,
/// so that a controller identical to its baseline fails the band (before this cap, 1.0 was
/// inside it).
fn ratio_band(paper: f64) -> Limit {
    Limit::Range(paper / 1.5, (paper * 1.5).min(0.5 * (1.0 + paper)))
}

/// Seed 002: PID, AC and BLBAC on the sine (Table 2) and the multi-sine (Table 3).
fn servo002() -> Vec<Family> {
    let family = |id: &str,
                  title: &str,
                  table: &str,
                  scale: f64,
                  rows: [(&str, &str, [f64; 3]); 3]| {
        let [(pid, _, _), (ac, _, _), (blbac, _, _)] = rows;
        let mut f = Family::new(id, "002", title).paper_source(&format!(
            "seed 002, {table} (Me, mu, sigma in mm{})",
            if scale == 1.0 {
                String::new()
            } else {
                format!(", times {scale} like the reference")
            }
        ));
        for (scenario, label, [me, mu, sigma]) in rows {
            f = f.scenario(scenario, label, &me_mu_sigma(scale, me, mu, sigma));
        }
        for metric in [
            Metric::MaxAbsError,
            Metric::MeanAbsError,
            Metric::StdAbsError,
        ] {
            f = f.ordering(
                metric,
                "y",
                &[blbac, ac, pid],
                &format!("seed 002, {table}: BLBAC < AC < PID"),
            );
        }
        let mu = |i: usize| rows[i].2[1];
        for (i, scenario) in [(1, ac), (2, blbac)] {
            let paper = mu(i) / mu(0);
            f = f.ratio(
                Metric::MeanAbsError,
                "y",
                scenario,
                pid,
                paper,
                ratio_band(paper),
                &format!(
                    "seed 002, {table}: mu {} / mu PID = {:.4} / {:.4} = {paper:.3}; band: within a factor 1.5",
                    rows[i].1,
                    mu(i),
                    mu(0)
                ),
            );
        }
        f
    };
    vec![
        family(
            "servo_sine",
            "Seed 002, sine x_d = 60 sin(5 pi t) mm: PID, AC, BLBAC",
            "Table 2",
            1.0,
            [
                ("servo_sine_pid", "PID", [5.9463, 3.1881, 1.5330]),
                ("servo_sine_ac", "AC", [4.6490, 2.3758, 1.1622]),
                ("servo_sine_blbac", "BLBAC", [3.6420, 1.2018, 0.6657]),
            ],
        ),
        family(
            "servo_multisine",
            "Seed 002, multi-sine (50 sin 5 pi t + 40 sin 10 pi t + 20 sin 25 pi t) mm x 0.1: PID, AC, BLBAC",
            "Table 3",
            0.1,
            [
                ("servo_multisine_pid", "PID", [16.4590, 5.5832, 5.3801]),
                ("servo_multisine_ac", "AC", [10.3410, 2.1917, 2.6114]),
                ("servo_multisine_blbac", "BLBAC", [7.4530, 1.5223, 1.6674]),
            ],
        ),
    ]
}

/// Draws of every rig family of seeds 002 and 003, their seed, and the least margin of an
/// ordering over the draws (5 %: a claim "X beats Y" needs X's median paired error at most
/// 95 % of Y's, besides the paired test).
const RIG_DRAWS: usize = 20;
const RIG_SEED: u64 = 19;
const RIG_MARGIN: f64 = 0.05;

/// Seed 002 on a realistic machine (`<family>_rig`): the same comparisons, decided over
/// [`RIG_DRAWS`] draws of the plant's parametric error (Remark 1 of the paper: C_d, rho, K, B,
/// beta_e, C_i uncertain; "load variation, oil leakage"), a valve spool lag the paper's static
/// valve leaves out, and a constant external force (Remark 2: |f| <= f_max). The controllers
/// keep their nominal (Table 1) parameters. The paper gives no magnitudes; the ranges are
/// engineering tolerances stated here before the first rig run (docs/conditions.md says what
/// was known then: the review's one-at-a-time mismatch runs).
fn servo002_rig(paper: &[Family]) -> Vec<Family> {
    ["servo_sine", "servo_multisine"]
        .iter()
        .filter_map(|id| paper.iter().find(|f| f.id == *id))
        .map(|f| {
            f.variant(
                &format!("{}_rig", f.id),
                &format!(
                    "{} (rig: parametric error, valve lag, external force)",
                    f.title
                ),
                "Condition rig: the plant's mass, friction, bulk modulus, valve gain and leakage \
                 drawn around Table 1, a 1-3 ms valve spool lag and a constant external force; \
                 the controllers keep Table 1's values. The nominal run (no draw) is the paper \
                 family's.",
            )
            .rig(RIG_DRAWS, RIG_SEED, RIG_MARGIN)
            .uncertain(
                "plant.m",
                Dist::Uniform(180.0, 260.0),
                "seed 002, Sec. 1 and Remark 1 (load variation; no range given): -10 % .. +30 % \
                 of Table 1's 200 kg",
            )
            .uncertain(
                "plant.b_visc",
                Dist::Uniform(700.0, 1500.0),
                "seed 002, Remark 1 (B uncertain; no range given): -30 % .. +50 % of 1000 N.s/m",
            )
            .uncertain(
                "plant.beta_e",
                Dist::Normal {
                    mean: 7e8,
                    sd: 7e7,
                    lo: 5.6e8,
                    hi: 8.4e8,
                },
                "seed 002, Remark 1 (beta_e uncertain): sd 10 % within +/-20 % of 700 MPa \
                 (entrained air lowers it)",
            )
            .uncertain(
                "plant.k_valve",
                Dist::Uniform(1.8e-8, 2.2e-8),
                "seed 002, Remark 1 (C_d, rho enter the flow gain): +/-10 % of the plant's \
                 2e-8, a servo valve's flow-gain tolerance",
            )
            .uncertain(
                "plant.c_t",
                Dist::Uniform(0.5e-11, 2e-11),
                "seed 002, Remark 1 and Sec. 1 (oil leakage; C_i uncertain): x0.5 .. x2 of the \
                 plant's 1e-11 m3/(s.Pa)",
            )
            .uncertain(
                "plant.tau_valve",
                Dist::Uniform(1e-3, 3e-3),
                "unmodelled dynamics (seed 002, Sec. 1 and conclusion): the paper's valve is \
                 static; a servo valve of 50-160 Hz bandwidth has a 1-3 ms spool lag",
            )
            .uncertain(
                "plant.f_ext",
                Dist::Uniform(-200.0, 200.0),
                "seed 002, Remark 2 (|f| <= f_max, no value given): a constant force up to \
                 200 N, 3 % of the ram's A P_s",
            )
        })
        .collect()
}

/// Seed 003 on a realistic machine (`boom003_sine_rig`): the plant as it is (400 kg payload
/// the controllers do not know, Coulomb friction, two-segment flow gain, pilot lag) plus a
/// spread of its parameters, including the dead band the ARC's inverse assumes exactly.
fn boom003_rig(paper: &[Family]) -> Vec<Family> {
    paper
        .iter()
        .filter(|f| f.id == "boom003_sine")
        .map(|f| {
            f.variant(
                "boom003_sine_rig",
                &format!("{} (rig: parameter spread)", f.title),
                "Condition rig: the boom003 plant as in the paper family plus a spread of its \
                 payload, bulk modulus, load-sensing margin, friction, dead band and pilot lag; \
                 the controllers keep their nominal values.",
            )
            .rig(RIG_DRAWS, RIG_SEED, RIG_MARGIN)
            .uncertain(
                "plant.m_payload",
                Dist::Uniform(200.0, 800.0),
                "seed 003, Sec. V (unknown payload): 0.5 .. 2 x the scenario's 400 kg",
            )
            .uncertain(
                "plant.beta_e",
                Dist::Normal {
                    mean: 7e8,
                    sd: 7e7,
                    lo: 5.6e8,
                    hi: 8.4e8,
                },
                "bulk modulus: sd 10 % within +/-20 % of 700 MPa (as for seed 002)",
            )
            .uncertain(
                "plant.margin",
                Dist::Normal {
                    mean: 2e6,
                    sd: 1e5,
                    lo: 1.7e6,
                    hi: 2.3e6,
                },
                "LUDV load-sensing margin: sd 5 % within +/-15 % of 2 MPa (pump regulator \
                 setting)",
            )
            .uncertain(
                "plant.b_joint",
                Dist::Uniform(250.0, 1000.0),
                "viscous joint friction: 0.5 .. 2 x the plant's 500 N.m.s/rad (not in the paper)",
            )
            .uncertain(
                "plant.t_coulomb",
                Dist::Uniform(250.0, 1000.0),
                "Coulomb joint friction: 0.5 .. 2 x the plant's 500 N.m (not in the paper)",
            )
            .uncertain(
                "plant.dead_band",
                Dist::Uniform(0.2, 0.3),
                "seed 003, eq. (14): the dead band x_d, +/-20 % of the plant's 0.25 (the ARC's \
                 inverse of eq. (25) keeps 0.25)",
            )
            .uncertain(
                "plant.tau_pilot",
                Dist::Uniform(0.05, 0.1),
                "pilot-stage lag: 50-100 ms about the plant's 75 ms (not in the paper)",
            )
        })
        .collect()
}

/// Seed 003: the ARC, its ablation without the dead-band inverse, and the PID on the boom sine.
/// The paper reports only the ARC's peak error (below 4 degrees); the orderings are the issue's:
/// the ARC's peak error below the PID's and below the ablation's.
fn boom003() -> Vec<Family> {
    use crate::papers::seed003::PEAK_ERROR;
    let (arc, nodbi, pid) = (
        "boom003_sine_arc",
        "boom003_sine_arc_nodbi",
        "boom003_sine_pid",
    );
    vec![Family::new(
        "boom003_sine",
        "003",
        "Seed 003, boom sine 40 deg about -2 deg, 400 kg payload: ARC, ARC without DBI, PID",
    )
    .paper_source("seed 003, Sec. V (peak error of the ARC below 4 deg; no other figures)")
    .scenario(arc, "ARC", &[(Metric::MaxAbsError, PEAK_ERROR)])
    .scenario(nodbi, "ARC without DBI", &[])
    .scenario(pid, "PID", &[])
    .ordering(
        Metric::MaxAbsError,
        "theta",
        &[arc, pid],
        "seed 003 (issue 10): the ARC's peak error below the PID's",
    )
    .ordering(
        Metric::MaxAbsError,
        "theta",
        &[arc, nodbi],
        "seed 003 (issue 10): the dead-band inverse of eq. (25) lowers the peak error",
    )]
}

/// Seed 004: PID, PID+FF, FL-analytic and FL-neural (paper weights; the retrained network
/// alongside, reported but not ranked) on each trajectory at each oil temperature, against
/// Tables 7 (polynomial) and 8 (sine). The ordering on RMSE is the paper's own at that
/// condition (FL-neural < FL-analytic < PID+FF < PID, except the 20 C sine, where the paper has
/// PID+FF < FL-analytic); the ratio bands to the PID are the paper's within a factor 1.5, as
/// for seed 002, stated before the controllers were run.
fn cyl004() -> Vec<Family> {
    use crate::papers::seed004::{TABLE7, TABLE8};
    // (scenario suffix, paper label, column of Tables 7/8).
    const COLUMNS: [(&str, &str, usize); 4] = [
        ("pid", "PID", 0),
        ("pidff", "PID+FF", 1),
        ("fl", "FL-analytic", 2),
        ("fl_nn", "FL-neural", 3),
    ];
    let mut out = Vec::new();
    for (traj, table, table_name) in [
        ("poly", &TABLE7, "Table 7 (polynomial)"),
        ("sine", &TABLE8, "Table 8 (sine)"),
    ] {
        for (row, t_c) in [20, 30, 40].into_iter().enumerate() {
            let id = |suffix: &str| format!("cyl004_{traj}_{t_c}c_{suffix}");
            let paper = |col: usize| {
                let (rmse, peak) = table[row][col];
                [
                    (Metric::Rmse, rmse * 1e-4),
                    (Metric::MaxAbsError, peak * 1e-4),
                ]
            };
            let mut f = Family::new(
                &format!("cyl004_{traj}_{t_c}c"),
                "004",
                &format!(
                    "Seed 004, {traj} trajectory at {t_c} C: PID, PID+FF, FL-analytic, FL-neural"
                ),
            )
            .paper_source(&format!(
                "seed 004, {table_name}, {t_c} C (RMSE, peak error in 1e-4 m)"
            ));
            for (suffix, label, col) in COLUMNS {
                f = f.scenario(&id(suffix), label, &paper(col));
            }
            f = f.scenario(&id("fl_nn_rt"), "FL-neural (retrained)", &paper(3));
            let mut ranked: Vec<(&str, f64)> = COLUMNS
                .iter()
                .map(|&(suffix, _, col)| (suffix, table[row][col].0))
                .collect();
            ranked.sort_by(|a, b| a.1.total_cmp(&b.1));
            let ids: Vec<String> = ranked.iter().map(|(s, _)| id(s)).collect();
            let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
            let labels: Vec<&str> = ranked
                .iter()
                .map(|(s, _)| COLUMNS.iter().find(|c| c.0 == *s).map_or("", |c| c.1))
                .collect();
            f = f.ordering(
                Metric::Rmse,
                "y",
                &ids,
                &format!("seed 004, {table_name}, {t_c} C: {}", labels.join(" < ")),
            );
            let pid_rmse = table[row][0].0;
            for (suffix, label, col) in &COLUMNS[1..] {
                let paper = table[row][*col].0 / pid_rmse;
                f = f.ratio(
                    Metric::Rmse,
                    "y",
                    &id(suffix),
                    &id("pid"),
                    paper,
                    ratio_band(paper),
                    &format!(
                        "seed 004, {table_name}, {t_c} C: RMSE {label} / PID = {} / {pid_rmse} = \
                         {paper:.3}; band: within a factor 1.5",
                        table[row][*col].0
                    ),
                );
            }
            out.push(f);
        }
    }
    out
}

/// Seed 001, Table 2: C1 (PI) and C2 (prescribed performance + RBF) on the Sec. 5 sines with
/// the 20 kg sandbag. Bands stated before tuning (issue 9): C2 better than C1 on Me, μ and σ of
/// both joints, and the ratios C2/C1 of μ (paper: −61.3 % boom, −61.8 % arm) and of σ (−59.7 %,
/// −60.8 %) within a factor 1.5 of the paper's, as for seeds 002 and 004. C3 (C2 + the
/// actor-critic compensator, `manip001_sine_ac`): C3 < C2 and C3 < C1 on Me, μ and σ of both
/// joints, and the ratios C3/C1 (μ: −65 % boom, −64.7 % arm; σ: −63 %, −62.8 %) and C3/C2
/// (μ: −9.6 %, −7.5 %; σ: −8.2 %, −5.2 %) from Table 2's figures, same band. The ablation
/// `manip001_sine_ac_frozen` (offline weights, no online adaptation) is reported next to them.
/// The same checks in `manip001_rig`: the same runs with the rig's sensor noise (Sec. 5), which
/// the paper's figures carry.
fn manip001() -> Vec<Family> {
    vec![manip001_family(false), manip001_family(true)]
}

fn manip001_family(noise: bool) -> Family {
    use crate::papers::seed001::{scenario_id, JOINTS, TABLE2};
    let id = |suffix: &str| scenario_id(suffix, noise);
    let (pi, ppc) = (id("pi"), id("ppc"));
    let (ac, frozen) = (id("ac"), id("ac_frozen"));
    let deg = std::f64::consts::PI / 180.0;
    let paper = |row: usize, j: usize| {
        let [me, mu, sigma] = TABLE2[row][j];
        [
            (Metric::MaxAbsError, me * deg),
            (Metric::MeanAbsError, mu * deg),
            (Metric::StdAbsError, sigma * deg),
        ]
    };
    // The family's paper figures are per scenario; both joints' rows go on the same scenario,
    // so the scenario carries the boom's (the arm's differ in the third decimal) and the ratio
    // checks below carry each joint's own.
    let mut f = Family::new(
        if noise {
            "manip001_rig"
        } else {
            "manip001_sine"
        },
        "001",
        &format!(
            "Seed 001, Sec. 5 sines with a 20 kg payload{}: C1 (PI), C2 (prescribed performance \
             + RBF), C3 (C2 + actor-critic compensator; online and frozen)",
            if noise {
                " and the rig's sensor noise"
            } else {
                ""
            }
        ),
    )
    .paper_source("seed 001, Table 2 (Me, mu, sigma of |e| in deg; boom row, arm in the checks)")
    .scenario(&pi, "C1 (PI)", &paper(0, 0))
    .scenario(&ppc, "C2 (PPC + RBF)", &paper(1, 0))
    .scenario(&ac, "C3 (C2 + actor-critic, online)", &paper(2, 0))
    .scenario(&frozen, "C3 frozen (offline weights)", &paper(2, 0));
    for (j, axis) in JOINTS.iter().enumerate() {
        let joint = ["boom", "arm"][j];
        for metric in [
            Metric::MaxAbsError,
            Metric::MeanAbsError,
            Metric::StdAbsError,
        ] {
            f = f.ordering(
                metric,
                axis,
                &[&ppc, &pi],
                &format!("seed 001, Table 2, {joint}: C2 < C1"),
            );
            f = f.ordering(
                metric,
                axis,
                &[&ac, &ppc, &pi],
                &format!("seed 001, Table 2, {joint}: C3 < C2 < C1"),
            );
        }
        for (metric, k, name) in [
            (Metric::MeanAbsError, 1, "mu"),
            (Metric::StdAbsError, 2, "sigma"),
        ] {
            for (num, den, a, b) in [(&ppc, &pi, 1, 0), (&ac, &pi, 2, 0), (&ac, &ppc, 2, 1)] {
                let (x, y) = (TABLE2[a][j][k], TABLE2[b][j][k]);
                let ratio = x / y;
                f = f.ratio(
                    metric,
                    axis,
                    num,
                    den,
                    ratio,
                    ratio_band(ratio),
                    &format!(
                        "seed 001, Table 2, {joint}: {name} C{} / C{} = {x} / {y} = {ratio:.3} \
                         ({:.1} % reduction); band: within a factor 1.5",
                        a + 1,
                        b + 1,
                        100.0 * (1.0 - ratio)
                    ),
                );
            }
        }
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_family_validates_against_the_scenarios() {
        let scenarios = crate::scenarios::all();
        let families = all();
        for f in &families {
            f.validate(&scenarios).unwrap();
        }
        for (i, f) in families.iter().enumerate() {
            assert!(
                families[..i].iter().all(|o| o.id != f.id),
                "family {} twice",
                f.id
            );
        }
    }

    /// The ratio bands are the paper's ratios within a factor 1.5 (the figures: sine
    /// 0.38 and 0.75, multi-sine 0.27 and 0.39).
    #[test]
    fn ratio_bands_are_the_papers_within_a_factor_1_5() {
        let families = all();
        let ratios: Vec<(String, f64)> = families
            .iter()
            .flat_map(|f| f.ratios.iter().map(|r| (r.scenario.clone(), r.paper)))
            .collect();
        let expect = [
            ("servo_sine_ac", 0.745),
            ("servo_sine_blbac", 0.377),
            ("servo_multisine_ac", 0.393),
            ("servo_multisine_blbac", 0.273),
        ];
        for (id, paper) in expect {
            let (_, got) = ratios.iter().find(|(s, _)| s == id).unwrap();
            assert!((got - paper).abs() < 1e-3, "{id}: {got}");
        }
        assert_eq!(ratio_band(0.377), Limit::Range(0.377 / 1.5, 0.377 * 1.5));
        assert_eq!(
            ratio_band(0.745),
            Limit::Range(0.745 / 1.5, 0.5 * (1.0 + 0.745))
        );
        // "C3 improves on C2" (paper 0.904): a C3 identical to C2 (ratio 1) fails it.
        let Limit::Range(_, hi) = ratio_band(0.904) else {
            unreachable!()
        };
        assert!(hi < 1.0 && hi > 0.904, "{hi}");
    }
}
