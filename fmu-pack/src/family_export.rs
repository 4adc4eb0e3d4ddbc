//! One-off exporter: writes each Rust-built family ([`crate::families::built`]) as its file
//! `scenarios/<seed>/families/<id>.toml` (run with `FAMILY_EXPORT=1`), and checks that every
//! file reads back to exactly the family it was written from.

use crate::expect::Expectations;
use crate::family::{Condition, Dist, Family};
use crate::family_file::{parse, within_factor};
use crate::scenario_file::{float, string, write_expect};
use std::fmt::Write as _;
use std::path::Path;

/// The table's unit and scale of a family, by seed (and reference).
fn unit(f: &Family) -> (&'static str, f64, Option<f64>) {
    match f.seed.as_str() {
        "002" if f.id.contains("multisine") => ("mm", 1e-3, Some(0.1)),
        "002" => ("mm", 1e-3, None),
        "001" | "003" => ("deg", std::f64::consts::PI / 180.0, None),
        "004" => ("1e-4 m", 1e-4, None),
        _ => ("", 1.0, None),
    }
}

/// The printed figure behind a converted value (ten significant digits).
fn printed(value: f64, factor: f64, scale: Option<f64>) -> f64 {
    let x = value / factor / scale.unwrap_or(1.0);
    format!("{x:.9e}").parse().unwrap()
}

fn header(f: &Family) -> String {
    let id = f.id.as_str();
    let rig = f.condition == Condition::Rig;
    let text = if id.starts_with("servo_") && !rig {
        "Seed 002: PID, AC and BLBAC on the sine (Table 2) or the multi-sine x 0.1 (Table 3).\n\
         The ratio bands (stated before any of the three controllers was run on this plant): the\n\
         paper's ratio is mean |e| of a controller over mean |e| of the PID. Our plant is not the\n\
         paper's Table 1 (P_s 21 instead of 4 MPa, C_t and k_v read from garbled entries; see\n\
         fmu-plant/src/servo002.rs), and the PID alone already does 2.5 times better on it than\n\
         the paper reports (Me 2.3 vs 5.9 mm), so each controller's gain over the PID cannot be\n\
         expected to carry over exactly: \"near the paper's\" is within a factor 1.5 either way,\n\
         an improvement capped strictly below 1 at (1 + ratio) / 2 (factor = 1.5)."
    } else if id.starts_with("servo_") {
        "Seed 002 on a realistic machine: the paper family's comparisons, decided over 20 draws\n\
         of the plant's parametric error (Remark 1 of the paper: C_d, rho, K, B, beta_e, C_i\n\
         uncertain; \"load variation, oil leakage\"), a valve spool lag the paper's static valve\n\
         leaves out, and a constant external force (Remark 2: |f| <= f_max). The controllers\n\
         keep their nominal (Table 1) parameters. The paper gives no magnitudes; the ranges are\n\
         engineering tolerances stated before the first rig run (docs/conditions.md). Margin\n\
         5 %: a claim \"X beats Y\" needs X's median paired error at most 95 % of Y's, besides\n\
         the paired test. Scenarios, table, orderings and ratios are the paper family's (a test\n\
         holds them to it); the records are this condition's own."
    } else if id == "boom003_sine" {
        "Seed 003: the ARC, its ablation without the dead-band inverse, and the PID on the boom\n\
         sine. The paper reports only the ARC's peak error (below 4 degrees); the orderings are\n\
         the issue's: the ARC's peak error below the PID's and below the ablation's."
    } else if id == "boom003_sine_rig" {
        "Seed 003 on a realistic machine: the plant as it is (400 kg payload the controllers do\n\
         not know, Coulomb friction, two-segment flow gain, pilot lag) plus a spread of its\n\
         parameters, including the dead band the ARC's inverse assumes exactly; 20 draws, seed\n\
         19, margin 5 % as for seed 002. The comparison is boom003_sine's (a test holds it to it)."
    } else if id.starts_with("cyl004_") {
        "Seed 004: PID, PID+FF, FL-analytic and FL-neural (paper weights; the retrained network\n\
         alongside, reported but not ranked) against Tables 7 (polynomial) and 8 (sine). The\n\
         ordering on RMSE is the paper's own at that condition (by_paper: ranked by the table's\n\
         RMSE); the ratio bands to the PID are the paper's within a factor 1.5, as for seed 002,\n\
         stated before the controllers were run."
    } else if id.starts_with("excavator000_trench") && id != "excavator000_trench_nominal" {
        "Seed 000, Sec. V-B: TSBLF, TLBLF and SMC on the ISSA trench with the 5 % model error\n\
         and the disturbances on, ranked as the paper ranks them: the mean over the joints of\n\
         the error's range (max - min) in the transient and in the steady phase (split at 2.5 s,\n\
         docs/seed000.md), TSBLF < TLBLF < SMC, and per joint the TSBLF's overshoot and time to\n\
         settle below the TLBLF's. Stated before the controllers were run on the trench.\n\
         Conditions (issue 20; docs/seed000.md): excavator000_trench is the rig (20 ms valve\n\
         lag, 1 ms sample), one nominal run until its declared draws are run and committed;\n\
         excavator000_trench_paper is the paper's (static valves, 0.1 ms) with the same\n\
         orderings, and excavator000_trench_paper_pose2 confirms it from a second start pose."
    } else if id.starts_with("excavator000_") {
        "Seed 000: reported side by side, no checks across the scenarios."
    } else {
        "Seed 001, Table 2: C1 (PI) and C2 (prescribed performance + RBF) on the Sec. 5 sines\n\
         with the 20 kg sandbag. Bands stated before tuning (issue 9): C2 better than C1 on Me,\n\
         mu and sigma of both joints, and the ratios C2/C1 of mu and sigma within a factor 1.5\n\
         of the paper's. C3 (C2 + the actor-critic compensator): C3 < C2 < C1, and the ratios\n\
         C3/C1 and C3/C2 from Table 2's figures, same band; the ablation with frozen weights is\n\
         reported next to them. The table rows carry the boom's figures (the arm's differ in the\n\
         third decimal); the ratios carry each joint's own. manip001_rig: the same runs with the\n\
         rig's sensor noise (Sec. 5), which the paper's figures carry."
    };
    let mut h = format!("Family {} (seed {}).\n{text}\n", f.id, f.seed);
    h.push_str(
        "Format: docs/scenarios.md, \"Family files\". Figures are the paper's as printed; the\n\
         file states the rules that make the family's numbers of them.",
    );
    h.lines()
        .map(|l| format!("# {l}\n").replace("# \n", "#\n"))
        .collect()
}

fn list(v: &[String]) -> String {
    let items: Vec<String> = v.iter().map(|s| string(s, 0)).collect();
    format!("[{}]", items.join(", "))
}

fn expects(out: &mut String, table: &str, e: &Expectations) {
    if let Some(any) = &e.any {
        let _ = writeln!(out, "[{table}.expect]");
        write_expect(out, any, None);
    }
    for (m, x) in &e.by_master {
        let _ = writeln!(out, "[[{table}.expect_by_master]]");
        write_expect(out, x, Some(m));
    }
}

/// The two figures of a ratio's source, "... = x / y = ...", checked against the ratio.
fn ratio_figures(source: &str, paper: f64) -> (f64, f64) {
    let part = source.split(" = ").nth(1).unwrap();
    let (x, y) = part.split_once(" / ").unwrap();
    let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
    assert_eq!(x / y, paper, "{source}");
    (x, y)
}

/// The family as its file.
pub fn to_toml(f: &Family) -> String {
    let mut o = header(f);
    o.push('\n');
    let _ = writeln!(o, "id = {}", string(&f.id, 5));
    let _ = writeln!(o, "seed = {}", string(&f.seed, 7));
    let _ = writeln!(o, "title = {}", string(&f.title, 8));
    if !f.notes.is_empty() {
        let _ = writeln!(o, "notes = {}", string(&f.notes, 8));
    }
    if f.condition == Condition::Rig {
        o.push_str("condition = \"rig\"\n");
        let _ = writeln!(o, "draws = {}", f.draws);
        let _ = writeln!(o, "draw_seed = {}", f.draw_seed);
        let _ = writeln!(o, "margin = {}", float(f.margin));
    }
    let (unit, factor, scale) = unit(f);
    let figures = f.paper.iter().any(|r| !r.values.is_empty());
    let _ = writeln!(o, "\n[paper]\nsource = {}", string(&f.paper_source, 9));
    if figures {
        let _ = writeln!(o, "unit = {}", string(unit, 0));
        if let Some(s) = scale {
            let _ = writeln!(o, "scale = {}", float(s));
        }
    }
    assert_eq!(
        f.scenarios,
        f.paper
            .iter()
            .map(|r| r.scenario.clone())
            .collect::<Vec<_>>()
    );
    for r in &f.paper {
        let _ = writeln!(
            o,
            "\n[[scenario]]\nid = {}\nlabel = {}",
            string(&r.scenario, 5),
            string(&r.label, 8)
        );
        if !r.values.is_empty() {
            let v: Vec<String> = r
                .values
                .iter()
                .map(|(m, x)| format!("{} = {}", m.name(), float(printed(*x, factor, scale))))
                .collect();
            let _ = writeln!(o, "paper = {{ {} }}", v.join(", "));
        }
    }
    for ord in &f.orderings {
        let _ = writeln!(
            o,
            "\n[[ordering]]\nmetric = \"{}\"\naxis = {}",
            ord.metric.name(),
            string(&ord.axis, 7)
        );
        if f.seed == "004" {
            // Ranked by Table 7/8's RMSE: the columns in the table's order.
            let columns: Vec<String> = f.scenarios[..4].to_vec();
            let _ = writeln!(o, "by_paper = {}", list(&columns));
        } else {
            let _ = writeln!(o, "ascending = {}", list(&ord.ascending));
        }
        let _ = writeln!(o, "source = {}", string(&ord.source, 9));
        expects(&mut o, "ordering", &ord.expect);
    }
    for r in &f.ratios {
        let (x, y) = ratio_figures(&r.source, r.paper);
        assert_eq!(within_factor(r.paper, 1.5), r.limit, "{}", r.key());
        let _ = writeln!(
            o,
            "\n[[ratio]]\nmetric = \"{}\"\naxis = {}\nscenario = {}\nbaseline = {}",
            r.metric.name(),
            string(&r.axis, 7),
            string(&r.scenario, 11),
            string(&r.baseline, 11)
        );
        let _ = writeln!(
            o,
            "paper = {{ fn = \"ratio\", args = [{}, {}] }}\nfactor = 1.5",
            float(x),
            float(y)
        );
        let _ = writeln!(o, "source = {}", string(&r.source, 9));
        expects(&mut o, "ratio", &r.expect);
    }
    for u in &f.uncertainty {
        let _ = writeln!(o, "\n[[uncertain]]\ntarget = {}", string(&u.target, 9));
        match u.dist {
            Dist::Uniform(lo, hi) => {
                let _ = writeln!(
                    o,
                    "dist = \"uniform\"\nlo = {}\nhi = {}",
                    float(lo),
                    float(hi)
                );
            }
            Dist::Normal { mean, sd, lo, hi } => {
                let _ = writeln!(
                    o,
                    "dist = \"normal\"\nmean = {}\nsd = {}\nlo = {}\nhi = {}",
                    float(mean),
                    float(sd),
                    float(lo),
                    float(hi)
                );
            }
            Dist::Seed { base } => {
                let _ = writeln!(o, "dist = \"seed\"\nbase = {base}");
            }
        }
        let _ = writeln!(o, "source = {}", string(&u.source, 9));
    }
    o
}

#[test]
fn every_family_reads_back_from_its_file() {
    let write = std::env::var_os("FAMILY_EXPORT").is_some();
    let dir = crate::scenario_file::default_dir();
    for f in crate::families::built() {
        let text = to_toml(&f);
        let path = dir
            .join(&f.seed)
            .join("families")
            .join(format!("{}.toml", f.id));
        let back = parse(Path::new(&path), &text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back, f, "{}", f.id);
        if write {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &text).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap();
        let from_disk = parse(&path, &on_disk).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(from_disk, f, "{}", path.display());
    }
}
