//! Family files: `scenarios/<seed>/families/<id>.toml`, read into a [`Family`] and validated
//! with [`Family::problems`]; the format is described in `docs/scenarios.md` ("Family files").
//!
//! The file holds the paper's figures as printed and the rules that turn them into the
//! family's numbers: the unit (and a scale) of the table, the ratio of two figures
//! (`{ fn = "ratio", args = [x, y] }`), the band within a factor of the paper's ratio, an
//! ordering ranked by the paper's figures. Each check's expected-failure record sits next to
//! it (`[ordering.expect]`, `[[ratio.expect_by_master]]`, as for a scenario's bands).
//!
//! Errors name the file and, where it can be found, the line: a TOML syntax error, an unknown
//! key or a wrong type at the line the parser reports; a problem of the family at the first
//! line quoting a name the message quotes.

use crate::family::{Condition, Dist, Family, Fixed, Ordering, PaperRow, Ratio, Uncertain};
use crate::functions::Context;
use crate::scenario::{Limit, Metric, Param, Scenario};
use crate::scenario_file::{
    at_line, eval, expectations, line_of, metric_named, to_args, ExpectFile, Number,
};
use crate::{Error, Result};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The sub-folder of a seed's scenario folder that holds its family files.
pub const DIR: &str = "families";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    id: String,
    seed: String,
    title: String,
    #[serde(default)]
    notes: String,
    condition: Option<String>,
    draws: Option<usize>,
    draw_seed: Option<u64>,
    margin: Option<f64>,
    paper_family: Option<String>,
    paper: PaperFile,
    #[serde(default)]
    scenario: Vec<ScenarioFile>,
    #[serde(default)]
    ordering: Vec<OrderingFile>,
    #[serde(default)]
    ratio: Vec<RatioFile>,
    #[serde(default)]
    uncertain: Vec<UncertainFile>,
    #[serde(default)]
    fixed: Vec<FixedFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PaperFile {
    source: String,
    /// The unit the table's figures are printed in (see [`unit_factor`]).
    unit: Option<String>,
    /// A factor on every figure before the unit (a reference scaled like the paper's).
    scale: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    id: String,
    label: String,
    /// metric name -> the paper's figure, in `[paper] unit`.
    #[serde(default)]
    paper: toml::Table,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct OrderingFile {
    metric: String,
    axis: String,
    ascending: Option<Vec<String>>,
    /// The scenarios ranked by the paper's figures of `metric` (ascending; ties keep the
    /// listed order).
    by_paper: Option<Vec<String>>,
    source: String,
    expect: Option<ExpectFile>,
    #[serde(default)]
    expect_by_master: Vec<ExpectFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RatioFile {
    metric: String,
    axis: String,
    scenario: String,
    baseline: String,
    paper: Number,
    /// The band: the paper's ratio within this factor (see [`within_factor`]).
    factor: Option<f64>,
    range: Option<[f64; 2]>,
    source: String,
    expect: Option<ExpectFile>,
    #[serde(default)]
    expect_by_master: Vec<ExpectFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FixedFile {
    target: String,
    value: toml::Value,
    source: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct UncertainFile {
    target: String,
    dist: String,
    lo: Option<f64>,
    hi: Option<f64>,
    mean: Option<f64>,
    sd: Option<f64>,
    base: Option<u32>,
    source: String,
}

/// The factor from a table's printed unit to the axis's SI unit.
fn unit_factor(unit: &str) -> std::result::Result<f64, String> {
    match unit {
        "mm" => Ok(1e-3),
        "1e-4 m" => Ok(1e-4),
        "deg" => Ok(std::f64::consts::PI / 180.0),
        other => Err(format!(
            "[paper] unit {other:?} is not one of \"mm\", \"1e-4 m\", \"deg\""
        )),
    }
}

/// The band of a paper ratio within `factor` either way, `[paper / factor, paper * factor]`;
/// an improvement (paper < 1) caps strictly below 1, at `min(factor paper, (1 + paper) / 2)`:
/// halfway between the paper's gain and none, so that a controller identical to its baseline
/// fails the band.
pub fn within_factor(paper: f64, factor: f64) -> Limit {
    Limit::Range(paper / factor, (paper * factor).min(0.5 * (1.0 + paper)))
}

/// The line (1-based) a problem is about: the check it starts with (`ordering:<axis>.<metric>:`,
/// the line of the first such ordering's metric; `ratio:<scenario>/<baseline>:`, the line of
/// the ratio's scenario), else the first line quoting one
/// of the names the message quotes.
fn problem_line(text: &str, message: &str) -> Option<usize> {
    let lines: Vec<&str> = text.lines().collect();
    let pair = |a: String, b: String| {
        lines
            .windows(2)
            .position(|w| w[0].trim() == a && w[1].trim() == b)
    };
    let key = message.split(' ').next().unwrap_or("");
    let check = if let Some(rest) = key.strip_prefix("ordering:") {
        rest.split(':').next().and_then(|am| {
            let (axis, metric) = am.rsplit_once('.')?;
            pair(
                format!("metric = \"{metric}\""),
                format!("axis = \"{axis}\""),
            )
        })
    } else if let Some(rest) = key.strip_prefix("ratio:") {
        rest.split(':').next().and_then(|sb| {
            let (s, b) = sb.split_once('/')?;
            pair(format!("scenario = \"{s}\""), format!("baseline = \"{b}\""))
        })
    } else {
        None
    };
    if let Some(i) = check {
        return Some(i + 1);
    }
    let quoted: Vec<&str> = message.split('"').skip(1).step_by(2).collect();
    quoted.iter().find_map(|q| {
        let q = format!("\"{q}\"");
        lines.iter().position(|l| l.contains(&q)).map(|i| i + 1)
    })
}

/// Reads one family file (not yet checked against the scenarios: see [`load_dir`]).
pub fn parse(path: &Path, text: &str) -> Result<Family> {
    let file: File = toml::from_str(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        Error(at_line(path, line, e.message().trim_end()))
    })?;
    let id = file.id.clone();
    let fail = |m: String| {
        Error(at_line(
            path,
            problem_line(text, &m),
            &format!("family {id:?}: {m}"),
        ))
    };
    let mut f = Family::new(&file.id, &file.seed, &file.title);
    f.notes = file.notes;
    f.paper_source = file.paper.source;
    match file.condition.as_deref() {
        None | Some("paper") => {
            if file.draws.is_some()
                || file.draw_seed.is_some()
                || file.margin.is_some()
                || file.paper_family.is_some()
            {
                return Err(fail(
                    "a paper family has no draws, draw_seed, margin or paper_family".to_owned(),
                ));
            }
        }
        Some("rig") => {
            f.condition = Condition::Rig;
            f.draws = file.draws.unwrap_or(0);
            f.draw_seed = file.draw_seed.unwrap_or(0);
            f.margin = file.margin.unwrap_or(0.0);
            f.paper_family = file.paper_family;
        }
        Some(other) => {
            return Err(fail(format!(
                "condition {other:?} must be \"paper\" or \"rig\""
            )))
        }
    }
    let convert = match &file.paper.unit {
        Some(u) => Some(unit_factor(u).map_err(&fail)?),
        None => None,
    };
    // The printed figures, per scenario, for `by_paper` orderings.
    let mut printed: Vec<(String, Vec<(Metric, f64)>)> = Vec::new();
    for s in file.scenario {
        let mut values = Vec::new();
        let mut figures = Vec::new();
        for (name, v) in &s.paper {
            let what = format!("scenario {:?}: paper figure {name:?}", s.id);
            let metric = metric_named(name).map_err(|e| fail(format!("{what}: {e}")))?;
            let x = match v {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                other => return Err(fail(format!("{what}: {other} is not a number"))),
            };
            let factor = convert.ok_or_else(|| fail(format!("{what}: [paper] has no unit")))?;
            let value = match file.paper.scale {
                Some(scale) => scale * x * factor,
                None => x * factor,
            };
            values.push((metric, value));
            figures.push((metric, x));
        }
        f.scenarios.push(s.id.clone());
        f.paper.push(PaperRow {
            scenario: s.id.clone(),
            label: s.label,
            values,
        });
        printed.push((s.id, figures));
    }
    for o in file.ordering {
        let what = format!("ordering of {} on {}", o.metric, o.axis);
        let metric = metric_named(&o.metric).map_err(|e| fail(format!("{what}: {e}")))?;
        let ascending = match (o.ascending, o.by_paper) {
            (Some(a), None) => a,
            (None, Some(ids)) => {
                ranked(&ids, metric, &printed).map_err(|e| fail(format!("{what}: {e}")))?
            }
            _ => {
                return Err(fail(format!(
                    "{what}: give exactly one of ascending, by_paper"
                )))
            }
        };
        let expect = expectations(&what, o.expect.as_ref(), &o.expect_by_master).map_err(&fail)?;
        f.orderings.push(Ordering {
            metric,
            axis: o.axis,
            ascending,
            source: o.source,
            expect,
        });
    }
    for r in file.ratio {
        let what = format!("ratio {} {} / {}", r.metric, r.scenario, r.baseline);
        let metric = metric_named(&r.metric).map_err(|e| fail(format!("{what}: {e}")))?;
        let paper = number(&r.paper).map_err(|e| fail(format!("{what}: {e}")))?;
        let limit = match (r.factor, r.range) {
            (Some(k), None) => within_factor(paper, k),
            (None, Some([lo, hi])) => Limit::Range(lo, hi),
            _ => return Err(fail(format!("{what}: give exactly one of factor, range"))),
        };
        let expect = expectations(&what, r.expect.as_ref(), &r.expect_by_master).map_err(&fail)?;
        f.ratios.push(Ratio {
            metric,
            axis: r.axis,
            scenario: r.scenario,
            baseline: r.baseline,
            paper,
            limit,
            source: r.source,
            expect,
        });
    }
    for u in file.uncertain {
        let dist = distribution(&u).map_err(|e| fail(format!("uncertain {:?}: {e}", u.target)))?;
        f.uncertainty.push(Uncertain {
            target: u.target,
            dist,
            source: u.source,
        });
    }
    for x in file.fixed {
        let value = match x.value {
            toml::Value::Float(v) => Param::Real(v),
            toml::Value::Integer(v) => Param::Integer(i32::try_from(v).map_err(|_| {
                fail(format!(
                    "fixed {:?}: {v} is out of the Integer range",
                    x.target
                ))
            })?),
            toml::Value::Boolean(v) => Param::Boolean(v),
            other => {
                return Err(fail(format!(
                    "fixed {:?}: the value {other} must be a number or a Boolean",
                    x.target
                )))
            }
        };
        f.fixed.push(Fixed {
            target: x.target,
            value,
            source: x.source,
        });
    }
    Ok(f)
}

/// A number of the file: plain, or a named function of numbers.
fn number(n: &Number) -> std::result::Result<f64, String> {
    match n {
        Number::Plain(x) => Ok(*x),
        Number::Call(c) => {
            let ctx = Context {
                models: &[],
                components: &[],
                own: "",
                step: 0.0,
                pending: &[],
            };
            eval(&c.name, &to_args(c.args.clone()), &ctx)
        }
    }
}

/// `ids` in ascending order of their printed figure of `metric` (a stable sort).
fn ranked(
    ids: &[String],
    metric: Metric,
    printed: &[(String, Vec<(Metric, f64)>)],
) -> std::result::Result<Vec<String>, String> {
    let mut v = Vec::new();
    for id in ids {
        let x = printed
            .iter()
            .find(|(s, _)| s == id)
            .and_then(|(_, figures)| figures.iter().find(|(m, _)| *m == metric))
            .map(|(_, x)| *x)
            .ok_or_else(|| format!("scenario {id:?} has no paper figure of {}", metric.name()))?;
        v.push((id.clone(), x));
    }
    v.sort_by(|a, b| a.1.total_cmp(&b.1));
    Ok(v.into_iter().map(|(id, _)| id).collect())
}

fn distribution(u: &UncertainFile) -> std::result::Result<Dist, String> {
    let given = [
        ("lo", u.lo.is_some()),
        ("hi", u.hi.is_some()),
        ("mean", u.mean.is_some()),
        ("sd", u.sd.is_some()),
        ("base", u.base.is_some()),
    ];
    let (dist, keys): (Option<Dist>, &[&str]) = match u.dist.as_str() {
        "uniform" => (
            u.lo.zip(u.hi).map(|(lo, hi)| Dist::Uniform(lo, hi)),
            &["lo", "hi"],
        ),
        "normal" => (
            match (u.mean, u.sd, u.lo, u.hi) {
                (Some(mean), Some(sd), Some(lo), Some(hi)) => {
                    Some(Dist::Normal { mean, sd, lo, hi })
                }
                _ => None,
            },
            &["mean", "sd", "lo", "hi"],
        ),
        "seed" => (u.base.map(|base| Dist::Seed { base }), &["base"]),
        other => {
            return Err(format!(
                "dist {other:?} must be \"uniform\", \"normal\" or \"seed\""
            ))
        }
    };
    let extra: Vec<&str> = given
        .iter()
        .filter(|(k, set)| *set && !keys.contains(k))
        .map(|(k, _)| *k)
        .collect();
    match dist {
        Some(d) if extra.is_empty() => Ok(d),
        _ => Err(format!(
            "dist {:?} takes exactly {}",
            u.dist,
            keys.join(", ")
        )),
    }
}

/// Reads one family file.
pub fn load(path: &Path) -> Result<Family> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error(format!("{}: {e}", path.display())))?;
    parse(path, &text)
}

/// The family files under `dir` (`<seed>/families/<id>.toml`), sorted.
pub fn files(dir: &Path) -> Result<Vec<PathBuf>> {
    let read = |d: &Path| std::fs::read_dir(d).map_err(|e| Error(format!("{}: {e}", d.display())));
    let mut out = Vec::new();
    for seed in read(dir)? {
        let seed = seed
            .map_err(|e| Error(format!("{}: {e}", dir.display())))?
            .path();
        let families = seed.join(DIR);
        if !families.is_dir() {
            continue;
        }
        for e in read(&families)? {
            let p = e
                .map_err(|e| Error(format!("{}: {e}", families.display())))?
                .path();
            if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Every family file under `dir`, each checked against `scenarios`; the file stem must be the
/// id, the seed folder the seed, and no id may repeat. All errors in one.
pub fn load_dir(dir: &Path, scenarios: &[Scenario]) -> Result<Vec<Family>> {
    let mut out: Vec<Family> = Vec::new();
    let mut errors = Vec::new();
    for p in files(dir)? {
        let text = match std::fs::read_to_string(&p) {
            Ok(t) => t,
            Err(e) => {
                errors.push(format!("{}: {e}", p.display()));
                continue;
            }
        };
        let f = match parse(&p, &text) {
            Ok(f) => f,
            Err(e) => {
                errors.push(e.0);
                continue;
            }
        };
        let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        let seed = p
            .parent()
            .and_then(Path::parent)
            .and_then(Path::file_name)
            .and_then(|s| s.to_str())
            .unwrap_or("");
        if stem != f.id || seed != f.seed {
            errors.push(at_line(
                &p,
                None,
                &format!(
                    "family {:?} of seed {:?} belongs in {}/{DIR}/{}.toml",
                    f.id, f.seed, f.seed, f.id
                ),
            ));
        }
        if out.iter().any(|o| o.id == f.id) {
            errors.push(at_line(&p, None, &format!("family id {:?} twice", f.id)));
        }
        for m in f.problems(scenarios) {
            errors.push(at_line(
                &p,
                problem_line(&text, &m),
                &format!("family {:?}: {m}", f.id),
            ));
        }
        out.push(f);
    }
    // A named paper family must be one (the suffix rule needs none: a rig family may stand
    // alone).
    for f in &out {
        if let Some(want) = &f.paper_family {
            if !out
                .iter()
                .any(|o| &o.id == want && o.condition == crate::family::Condition::Paper)
            {
                errors.push(format!(
                    "family {:?}: paper_family {want:?} is not a paper family",
                    f.id
                ));
            }
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(Error(errors.join("\n")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expect::{Outcome, Side};

    const GOOD: &str = r#"id = "f"
seed = "002"
title = "test"

[paper]
source = "paper, Table 1"
unit = "mm"
scale = 0.1

[[scenario]]
id = "a"
label = "A"
paper = { mean_abs_error = 2.0, rmse = 1.0 }

[[scenario]]
id = "b"
label = "B"
paper = { mean_abs_error = 4.0, rmse = 1.0 }

[[ordering]]
metric = "mean_abs_error"
axis = "y"
by_paper = ["b", "a"]
source = "paper: A < B"

[[ordering]]
metric = "rmse"
axis = "y"
by_paper = ["b", "a"]
source = "paper: a tie keeps the listed order"

[[ratio]]
metric = "mean_abs_error"
axis = "y"
scenario = "a"
baseline = "b"
paper = { fn = "ratio", args = [2.0, 4.0] }
factor = 1.5
source = "paper: 2 / 4"
[[ratio.expect_by_master]]
master = "libcosim"
outcome = "fail"
side = "above"
value = 0.9
reason = "why"
"#;

    fn scenarios() -> Vec<Scenario> {
        ["a", "b"]
            .iter()
            .map(|id| {
                Scenario::new(id, "002")
                    .axis("y", "r.r", "p.y", "m")
                    .component("r", "reference", [("gain", crate::scenario::real(1.0))])
            })
            .collect()
    }

    fn err(text: &str) -> String {
        parse(Path::new("x.toml"), text).unwrap_err().0
    }

    #[test]
    fn a_file_states_figures_and_rules() {
        let f = parse(Path::new("f.toml"), GOOD).unwrap();
        assert_eq!(f.scenarios, ["a", "b"]);
        assert_eq!(
            f.paper[0].values,
            [
                (Metric::MeanAbsError, 0.1 * 2.0 * 1e-3),
                (Metric::Rmse, 0.1 * 1.0 * 1e-3)
            ]
        );
        assert_eq!(f.orderings[0].ascending, ["a", "b"]);
        assert_eq!(f.orderings[1].ascending, ["b", "a"]);
        assert_eq!(f.ratios[0].paper, 0.5);
        assert_eq!(f.ratios[0].limit, Limit::Range(0.5 / 1.5, 0.75));
        assert!(f.ratios[0].expect.any.is_none());
        let (m, e) = &f.ratios[0].expect.by_master[0];
        assert_eq!(m, "libcosim");
        assert!(matches!(
            e.outcome,
            Outcome::Fail {
                side: Side::Above,
                tolerance: crate::expect::TOLERANCE,
                ..
            }
        ));
        assert_eq!(f.condition, Condition::Paper);
        assert_eq!(f.problems(&scenarios()), Vec::<String>::new());
    }

    #[test]
    fn within_factor_caps_an_improvement_below_one() {
        assert_eq!(within_factor(0.2, 1.5), Limit::Range(0.2 / 1.5, 0.2 * 1.5));
        assert_eq!(within_factor(0.9, 1.5), Limit::Range(0.9 / 1.5, 0.95));
    }

    #[test]
    fn errors_name_the_file_and_line() {
        let e = err(&GOOD.replace("label = \"B\"", "label = \"B\"\ncolour = 1"));
        assert!(e.starts_with("x.toml:18:") && e.contains("colour"), "{e}");
        let e = err(&GOOD.replace("unit = \"mm\"", "unit = \"cm\""));
        assert!(e.starts_with("x.toml:7:") && e.contains("\"cm\""), "{e}");
        let e = err(&GOOD.replace(
            "by_paper = [\"b\", \"a\"]\nsource = \"paper: A",
            "ascending = [\"a\"]\nby_paper = [\"b\", \"a\"]\nsource = \"paper: A",
        ));
        assert!(e.contains("exactly one of ascending, by_paper"), "{e}");
        let e = err(&GOOD.replace(", rmse = 1.0 }\n\n[[scenario]]", " }\n\n[[scenario]]"));
        assert!(e.contains("\"a\" has no paper figure of rmse"), "{e}");
        let e = err(&GOOD.replace("factor = 1.5", "factor = 1.5\nrange = [0.1, 0.9]"));
        assert!(e.contains("exactly one of factor, range"), "{e}");
        let e = err(&GOOD.replace("title = \"test\"", "title = \"test\"\ndraws = 20"));
        assert!(e.contains("a paper family has no draws"), "{e}");
        let e = err(&GOOD.replace("title = \"test\"", "title = \"test\"\npaper_family = \"p\""));
        assert!(e.contains("paper_family"), "{e}");
        let rig = GOOD.replace(
            "title = \"test\"",
            "title = \"test\"\ncondition = \"rig\"\ndraws = 20\ndraw_seed = 1\nmargin = 0.05",
        );
        let uncertain = "\n[[uncertain]]\ntarget = \"r.gain\"\ndist = \"uniform\"\nlo = 0.9\nhi = 1.1\nsource = \"s\"\n";
        let f = parse(Path::new("x.toml"), &(rig.clone() + uncertain)).unwrap();
        assert_eq!(f.problems(&scenarios()), Vec::<String>::new());
        assert_eq!(f.uncertainty[0].dist, Dist::Uniform(0.9, 1.1));
        // A rig family is compared with `<id>` less `_rig`, or the paper family it names.
        assert_eq!(f.paper_id().as_deref(), Some("f"));
        let named = rig.replace("margin = 0.05", "margin = 0.05\npaper_family = \"other\"");
        let f = parse(Path::new("x.toml"), &(named + uncertain)).unwrap();
        assert_eq!(f.paper_id().as_deref(), Some("other"));
        let e = err(&(rig.clone() + &uncertain.replace("lo = 0.9", "lo = 0.9\nmean = 1.0")));
        assert!(e.contains("takes exactly lo, hi"), "{e}");
        let e = err(&(rig.clone() + &uncertain.replace("uniform", "beta")));
        assert!(e.contains("\"beta\""), "{e}");
        // A fixed setting of every run: a number or a Boolean, once, not also drawn, never in a
        // paper family.
        let fixed = |target: &str, value: &str| {
            format!("\n[[fixed]]\ntarget = \"{target}\"\nvalue = {value}\nsource = \"s\"\n")
        };
        let f = parse(
            Path::new("x.toml"),
            &(rig.clone() + uncertain + &fixed("r.on", "true") + &fixed("r.n", "3")),
        )
        .unwrap();
        assert_eq!(f.problems(&scenarios()), Vec::<String>::new());
        assert_eq!(
            f.fixed.iter().map(|x| x.value.clone()).collect::<Vec<_>>(),
            [Param::Boolean(true), Param::Integer(3)]
        );
        let j = f.to_json(&scenarios()).unwrap();
        assert_eq!(j["fixed"][0]["value"], serde_json::json!(true));
        let e = err(&(rig.clone() + uncertain + &fixed("r.on", "\"yes\"")));
        assert!(e.contains("must be a number or a Boolean"), "{e}");
        let twice = parse(
            Path::new("x.toml"),
            &(rig.clone() + uncertain + &fixed("r.gain", "1.0")),
        )
        .unwrap();
        assert!(twice
            .problems(&scenarios())
            .iter()
            .any(|p| p.contains("listed twice")));
        let paper = parse(
            Path::new("x.toml"),
            &(GOOD.to_owned() + &fixed("r.on", "true")),
        )
        .unwrap();
        assert!(paper
            .problems(&scenarios())
            .iter()
            .any(|p| p.contains("no fixed settings")));
    }

    /// A record must miss its check on its side; a family belongs in `<seed>/families/<id>`.
    #[test]
    fn load_dir_checks_records_and_places() {
        let dir = std::env::temp_dir().join(format!("family_file_test_{}", std::process::id()));
        let families = dir.join("002").join(DIR);
        std::fs::create_dir_all(&families).unwrap();
        std::fs::write(families.join("f.toml"), GOOD).unwrap();
        assert_eq!(load_dir(&dir, &scenarios()).unwrap().len(), 1);
        // 0.7 is inside the band [0.33, 0.75]: not a miss.
        let inside = GOOD.replace("value = 0.9", "value = 0.7");
        std::fs::write(families.join("f.toml"), &inside).unwrap();
        std::fs::write(families.join("g.toml"), GOOD).unwrap();
        let e = load_dir(&dir, &scenarios()).unwrap_err().0;
        std::fs::remove_dir_all(&dir).unwrap();
        let f = families.join("f.toml").display().to_string();
        let g = families.join("g.toml").display().to_string();
        assert!(
            e.contains(&format!("{f}:35: family \"f\": ratio:a/b:y.mean_abs_error")),
            "{e}"
        );
        assert!(e.contains("0.7 does not miss"), "{e}");
        assert!(
            e.contains(&format!(
                "{g}: family \"f\" of seed \"002\" belongs in 002/families/f.toml"
            )),
            "{e}"
        );
        assert!(e.contains(&format!("{g}: family id \"f\" twice")), "{e}");
    }

    /// A rig family's `paper_family` must name a paper family of the folder.
    #[test]
    fn a_named_paper_family_must_exist() {
        let dir = std::env::temp_dir().join(format!("family_paper_test_{}", std::process::id()));
        let families = dir.join("002").join(DIR);
        std::fs::create_dir_all(&families).unwrap();
        std::fs::write(families.join("f.toml"), GOOD).unwrap();
        let rig = |paper: &str| {
            GOOD.replace("id = \"f\"", "id = \"g_rig\"").replace(
                "title = \"test\"",
                &format!(
                    "title = \"test\"\ncondition = \"rig\"\ndraws = 20\ndraw_seed = 1\n\
                     margin = 0.05\npaper_family = \"{paper}\""
                ),
            ) + "\n[[uncertain]]\ntarget = \"r.gain\"\ndist = \"uniform\"\nlo = 0.9\nhi = 1.1\n\
                 source = \"s\"\n"
        };
        std::fs::write(families.join("g_rig.toml"), rig("f")).unwrap();
        let ok = load_dir(&dir, &scenarios()).map(|f| f.len());
        std::fs::write(families.join("g_rig.toml"), rig("nope")).unwrap();
        let e = load_dir(&dir, &scenarios()).unwrap_err().0;
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(ok.unwrap(), 2);
        assert!(
            e.contains("family \"g_rig\": paper_family \"nope\" is not a paper family"),
            "{e}"
        );
    }
}
