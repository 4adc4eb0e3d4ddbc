//! Scenario families: the scenarios of one paper's comparison (same plant and reference, one
//! controller each), the paper's table for them, and the acceptance checks that only make sense
//! across scenarios — orderings ("BLBAC < AC < PID on mean |e|") and ratios to a baseline
//! controller ("mean |e| of BLBAC / PID within [a, b]").
//!
//! A family is written to `dist/<family>.family.json`; the harness (`python/excavator_fmu/family.py`)
//! runs its scenarios, prints the table next to the paper's and checks the comparisons.

use crate::expect::{Expect, Expectations, Side};
use crate::scenario::{Limit, Metric, Param, Scenario};
use crate::{write_atomic, Error, Result};
use serde_json::{json, Value as Json};
use std::path::{Path, PathBuf};

/// One row of the paper's table: the figures it reports for one scenario of the family.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperRow {
    pub scenario: String,
    /// The controller's name in the paper ("PID", "BLBAC", ...).
    pub label: String,
    /// (metric, value in the axis's unit).
    pub values: Vec<(Metric, f64)>,
}

/// `metric` of `axis` increases along `ascending` (scenario ids).
#[derive(Debug, Clone, PartialEq)]
pub struct Ordering {
    pub metric: Metric,
    /// An axis, or several joined by `+`: then the mean of the metric over them (seed 000
    /// ranks its controllers by the mean over the three joints).
    pub axis: String,
    pub ascending: Vec<String>,
    pub source: String,
    /// What the ordering is known to do when it misses. Its figure is the worst ratio of
    /// neighbours, max_i metric(ascending[i]) / metric(ascending[i + 1]): below 1 it holds,
    /// and it misses only "above".
    pub expect: Expectations,
}

impl Ordering {
    /// The check's key: `ordering:<axis>.<metric>:<a<b<c>`.
    pub fn key(&self) -> String {
        format!(
            "ordering:{}.{}:{}",
            self.axis,
            self.metric.name(),
            self.ascending.join("<")
        )
    }
}

/// `metric(scenario) / metric(baseline)` of `axis` must lie within `limit`; `paper` is the
/// paper's ratio.
#[derive(Debug, Clone, PartialEq)]
pub struct Ratio {
    pub metric: Metric,
    pub axis: String,
    pub scenario: String,
    pub baseline: String,
    pub paper: f64,
    pub limit: Limit,
    pub source: String,
    pub expect: Expectations,
}

impl Ratio {
    /// The check's key: `ratio:<scenario>/<baseline>:<axis>.<metric>`.
    pub fn key(&self) -> String {
        format!(
            "ratio:{}/{}:{}.{}",
            self.scenario,
            self.baseline,
            self.axis,
            self.metric.name()
        )
    }
    /// Whether a ratio `value` misses the band on `side`.
    pub fn misses(&self, side: Side, value: f64) -> bool {
        match (self.limit, side) {
            (Limit::Range(_, hi), Side::Above) => value > hi,
            (Limit::Range(lo, _), Side::Below) => value < lo,
            _ => false,
        }
    }
}

/// The condition a family's comparison is run under, declared before it is run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Condition {
    /// What the paper itself assumes: its valve model, sampling, the uncertainty and the
    /// disturbances it states, and nothing else. The paper's table bands apply here.
    Paper,
    /// A realistic machine: the plant carries the unmodelled effects the paper lists as the
    /// reason for its controller, the controllers keep their nominal parameters, and each claim
    /// is decided over seeded draws of the uncertain parameters.
    Rig,
}

impl Condition {
    pub fn name(self) -> &'static str {
        match self {
            Condition::Paper => "paper",
            Condition::Rig => "rig",
        }
    }
}

/// The distribution of one uncertain quantity of a `rig` family.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Dist {
    /// Uniform on [lo, hi].
    Uniform(f64, f64),
    /// Normal(mean, sd) truncated to [lo, hi] (redrawn until inside).
    Normal {
        mean: f64,
        sd: f64,
        lo: f64,
        hi: f64,
    },
    /// An integer seed (e.g. of sensor noise): draw i takes `base + i`.
    Seed { base: u32 },
}

/// One uncertain quantity: `target` is `component.variable` (a parameter, or an input no
/// connection drives), drawn from `dist`; `source` says where the range comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct Uncertain {
    pub target: String,
    pub dist: Dist,
    pub source: String,
}

/// A setting of every run of a `rig` family, draws and nominal run alike: an effect of the rig
/// that is not drawn (seed 001: the sensor noise switched on). `target` as for [`Uncertain`].
#[derive(Debug, Clone, PartialEq)]
pub struct Fixed {
    pub target: String,
    pub value: Param,
    pub source: String,
}

/// The least number of draws a `rig` claim is decided over.
pub const MIN_DRAWS: usize = 20;

/// A family of scenarios: read from its file by [`crate::family_file`], or built with
/// [`Family::new`] and the builder methods.
#[derive(Debug, Clone, PartialEq)]
pub struct Family {
    pub id: String,
    pub seed: String,
    pub title: String,
    pub scenarios: Vec<String>,
    pub paper_source: String,
    pub paper: Vec<PaperRow>,
    pub orderings: Vec<Ordering>,
    pub ratios: Vec<Ratio>,
    pub notes: String,
    /// The condition (default `paper`); a `rig` family has `draws` seeded draws of its
    /// `uncertainty` (the same draws for every scenario: matched pairs), from `draw_seed`.
    pub condition: Condition,
    pub draws: usize,
    pub draw_seed: u64,
    pub uncertainty: Vec<Uncertain>,
    /// Settings of every run of a `rig` family (not drawn).
    pub fixed: Vec<Fixed>,
    /// The least relative margin by which an ordering must hold over the draws (the median
    /// of the paired ratios below `1 - margin`), besides the paired test.
    pub margin: f64,
    /// A rig family's paper family, when it is not the rig family's id without `_rig`.
    pub paper_family: Option<String>,
    /// Expectations given for a key that names no check of the family: problems.
    orphan_expectations: Vec<String>,
}

impl Family {
    pub fn new(id: &str, seed: &str, title: &str) -> Family {
        Family {
            id: id.to_owned(),
            seed: seed.to_owned(),
            title: title.to_owned(),
            scenarios: Vec::new(),
            paper_source: String::new(),
            paper: Vec::new(),
            orderings: Vec::new(),
            ratios: Vec::new(),
            notes: String::new(),
            condition: Condition::Paper,
            draws: 0,
            draw_seed: 0,
            uncertainty: Vec::new(),
            fixed: Vec::new(),
            paper_family: None,
            margin: 0.0,
            orphan_expectations: Vec::new(),
        }
    }
    /// The paper family a rig family is compared with: its `paper_family`, or its id without
    /// `_rig`; `None` for a paper family.
    pub fn paper_id(&self) -> Option<String> {
        match self.condition {
            Condition::Paper => None,
            Condition::Rig => Some(
                self.paper_family
                    .clone()
                    .unwrap_or_else(|| self.id.strip_suffix("_rig").unwrap_or(&self.id).to_owned()),
            ),
        }
    }
    /// Adds a scenario with the paper's figures for it (`label` is the controller's name in
    /// the paper; `paper` may be empty).
    pub fn scenario(mut self, id: &str, label: &str, paper: &[(Metric, f64)]) -> Family {
        self.scenarios.push(id.to_owned());
        // A row also for a scenario the paper has no figures for: it carries the label.
        self.paper.push(PaperRow {
            scenario: id.to_owned(),
            label: label.to_owned(),
            values: paper.to_vec(),
        });
        self
    }
    /// Where the paper's figures come from ("seed 002, Table 2").
    pub fn paper_source(mut self, source: &str) -> Family {
        self.paper_source = source.to_owned();
        self
    }
    pub fn ordering(
        mut self,
        metric: Metric,
        axis: &str,
        ascending: &[&str],
        source: &str,
    ) -> Family {
        self.orderings.push(Ordering {
            metric,
            axis: axis.to_owned(),
            ascending: ascending.iter().map(|s| (*s).to_owned()).collect(),
            source: source.to_owned(),
            expect: Expectations::default(),
        });
        self
    }
    /// A ratio band `metric(scenario) / metric(baseline)` in `limit`, `paper` being the paper's
    /// ratio.
    #[allow(clippy::too_many_arguments)]
    pub fn ratio(
        mut self,
        metric: Metric,
        axis: &str,
        scenario: &str,
        baseline: &str,
        paper: f64,
        limit: Limit,
        source: &str,
    ) -> Family {
        self.ratios.push(Ratio {
            metric,
            axis: axis.to_owned(),
            scenario: scenario.to_owned(),
            baseline: baseline.to_owned(),
            paper,
            limit,
            source: source.to_owned(),
            expect: Expectations::default(),
        });
        self
    }
    /// Records what the check `key` (see [`Ordering::key`], [`Ratio::key`]) is known to do,
    /// in every master (`master` None) or in one.
    pub fn expect(mut self, key: &str, master: Option<&str>, e: Expect) -> Family {
        if let Some(o) = self.orderings.iter_mut().find(|o| o.key() == key) {
            o.expect.set(master, e);
        } else if let Some(r) = self.ratios.iter_mut().find(|r| r.key() == key) {
            r.expect.set(master, e);
        } else {
            self.orphan_expectations.push(key.to_owned());
        }
        self
    }
    /// Declares the family a `rig` comparison: `draws` seeded draws (from `seed`) of the
    /// uncertain quantities, orderings decided by a paired test with at least `margin`.
    pub fn rig(mut self, draws: usize, seed: u64, margin: f64) -> Family {
        self.condition = Condition::Rig;
        self.draws = draws;
        self.draw_seed = seed;
        self.margin = margin;
        self
    }
    /// Adds an uncertain quantity of a `rig` family.
    pub fn uncertain(mut self, target: &str, dist: Dist, source: &str) -> Family {
        self.uncertainty.push(Uncertain {
            target: target.to_owned(),
            dist,
            source: source.to_owned(),
        });
        self
    }
    pub fn notes(mut self, notes: &str) -> Family {
        self.notes = notes.to_owned();
        self
    }

    /// Every problem of the family against the scenario definitions.
    pub fn problems(&self, scenarios: &[Scenario]) -> Vec<String> {
        let mut p = Vec::new();
        let find = |id: &str| scenarios.iter().find(|s| s.id == id);
        if self.scenarios.len() < 2 {
            p.push("a family compares at least two scenarios".to_owned());
        }
        for (i, id) in self.scenarios.iter().enumerate() {
            if self.scenarios[..i].contains(id) {
                p.push(format!("scenario {id:?} is listed twice"));
            }
            if find(id).is_none() {
                p.push(format!("scenario {id:?} does not exist"));
            }
        }
        let member = |id: &str, what: &str, p: &mut Vec<String>| {
            if !self.scenarios.iter().any(|s| s == id) {
                p.push(format!("{what}: {id:?} is not a scenario of the family"));
            }
        };
        let axis = |id: &str, axis: &str, what: &str, p: &mut Vec<String>| {
            if let Some(s) = find(id) {
                for part in axis.split('+') {
                    if !s.axes.iter().any(|a| a.name == part) {
                        p.push(format!("{what}: scenario {id:?} has no axis {part:?}"));
                    }
                }
            }
        };
        for row in &self.paper {
            member(&row.scenario, "paper row", &mut p);
        }
        match self.condition {
            Condition::Paper => {
                if self.draws != 0 || !self.uncertainty.is_empty() || !self.fixed.is_empty() {
                    p.push(
                        "a paper family has no draws, no uncertainty and no fixed settings"
                            .to_owned(),
                    );
                }
            }
            Condition::Rig => {
                if self.draws < MIN_DRAWS {
                    p.push(format!(
                        "a rig family decides over at least {MIN_DRAWS} draws, not {}",
                        self.draws
                    ));
                }
                if self.uncertainty.is_empty() {
                    p.push("a rig family states its uncertainty".to_owned());
                }
                if !(self.margin.is_finite() && (0.0..0.5).contains(&self.margin)) {
                    p.push(format!("margin {} must be in [0, 0.5)", self.margin));
                }
            }
        }
        let in_every_scenario =
            |target: &str, at: &str, p: &mut Vec<String>| match target.split_once('.') {
                Some((comp, _)) => {
                    for id in &self.scenarios {
                        if let Some(s) = find(id) {
                            if !s.components.iter().any(|c| c.name == comp) {
                                p.push(format!("{at}: scenario {id:?} has no component {comp:?}"));
                            }
                        }
                    }
                }
                None => p.push(format!("{at}: not component.variable")),
            };
        for (i, u) in self.uncertainty.iter().enumerate() {
            let at = format!("uncertain {}", u.target);
            if self.uncertainty[..i].iter().any(|o| o.target == u.target) {
                p.push(format!("{at}: listed twice"));
            }
            if u.source.trim().is_empty() {
                p.push(format!("{at}: the source is missing"));
            }
            let ok = match u.dist {
                Dist::Uniform(lo, hi) => lo.is_finite() && hi.is_finite() && lo < hi,
                Dist::Normal { mean, sd, lo, hi } => {
                    [mean, sd, lo, hi].iter().all(|x| x.is_finite())
                        && sd > 0.0
                        && lo <= mean
                        && mean <= hi
                        && lo < hi
                }
                Dist::Seed { .. } => true,
            };
            if !ok {
                p.push(format!("{at}: bad distribution {:?}", u.dist));
            }
            in_every_scenario(&u.target, &at, &mut p);
        }
        for (i, x) in self.fixed.iter().enumerate() {
            let at = format!("fixed {}", x.target);
            if self.fixed[..i].iter().any(|o| o.target == x.target)
                || self.uncertainty.iter().any(|u| u.target == x.target)
            {
                p.push(format!("{at}: listed twice (fixed or uncertain)"));
            }
            if x.source.trim().is_empty() {
                p.push(format!("{at}: the source is missing"));
            }
            match &x.value {
                Param::Real(v) if !v.is_finite() => p.push(format!("{at}: {v} is not finite")),
                Param::String(_) => {
                    p.push(format!("{at}: a fixed setting is a number or a Boolean"))
                }
                _ => {}
            }
            in_every_scenario(&x.target, &at, &mut p);
        }
        for key in &self.orphan_expectations {
            p.push(format!(
                "an expectation for {key:?}, which is no check of the family"
            ));
        }
        let keys: Vec<String> = self
            .orderings
            .iter()
            .map(Ordering::key)
            .chain(self.ratios.iter().map(Ratio::key))
            .collect();
        for (i, k) in keys.iter().enumerate() {
            if keys[..i].contains(k) {
                p.push(format!("check {k:?} is declared twice"));
            }
        }
        for o in &self.orderings {
            let what = format!("ordering of {}", o.metric.name());
            if o.ascending.len() < 2 {
                p.push(format!("{what}: needs at least two scenarios"));
            }
            for id in &o.ascending {
                member(id, &what, &mut p);
                axis(id, &o.axis, &what, &mut p);
            }
            if o.source.trim().is_empty() {
                p.push(format!("{what}: the source is missing"));
            }
            // On the rig an ordering also misses when its paired test is not significant, at
            // any figure; at one condition it misses only at a worst ratio of 1 or more.
            let rig = self.condition == Condition::Rig;
            p.extend(
                o.expect
                    .problems(&o.key(), |side, v| side == Side::Above && (rig || v >= 1.0)),
            );
        }
        for r in &self.ratios {
            let what = format!("ratio {} {} / {}", r.metric.name(), r.scenario, r.baseline);
            member(&r.scenario, &what, &mut p);
            member(&r.baseline, &what, &mut p);
            axis(&r.scenario, &r.axis, &what, &mut p);
            axis(&r.baseline, &r.axis, &what, &mut p);
            let ok = match r.limit {
                Limit::Range(lo, hi) => lo.is_finite() && hi.is_finite() && 0.0 < lo && lo <= hi,
                _ => false,
            };
            if !ok {
                p.push(format!(
                    "{what}: the limit must be a finite range 0 < lo <= hi"
                ));
            }
            if let Limit::Range(_, hi) = r.limit {
                if r.paper < 1.0 && hi >= 1.0 {
                    p.push(format!(
                        "{what}: an improvement (paper {}) must cap strictly below 1, not at {hi}",
                        r.paper
                    ));
                }
            }
            if r.source.trim().is_empty() {
                p.push(format!("{what}: the source is missing"));
            }
            p.extend(r.expect.problems(&r.key(), |side, v| r.misses(side, v)));
        }
        p
    }

    pub fn validate(&self, scenarios: &[Scenario]) -> Result<()> {
        let p = self.problems(scenarios);
        if p.is_empty() {
            Ok(())
        } else {
            Err(Error(format!(
                "family {:?} is invalid:\n  - {}",
                self.id,
                p.join("\n  - ")
            )))
        }
    }

    /// The file name in `dist/`.
    pub fn file_name(&self) -> String {
        format!("{}.family.json", self.id)
    }

    /// Writes `<dist>/<id>.family.json`; returns its path.
    pub fn write(&self, scenarios: &[Scenario], dist: &Path) -> Result<PathBuf> {
        let json = self.to_json(scenarios)?;
        let path = dist.join(self.file_name());
        let text = serde_json::to_string_pretty(&json)
            .map_err(|e| Error(format!("family {}: {e}", self.id)))?;
        write_atomic(&path, (text + "\n").as_bytes())?;
        Ok(path)
    }

    /// The contents of `dist/<id>.family.json`, after validation.
    pub fn to_json(&self, scenarios: &[Scenario]) -> Result<Json> {
        self.validate(scenarios)?;
        let limit = |l: &Limit| match *l {
            Limit::Max(x) => json!({ "max": x }),
            Limit::Min(x) => json!({ "min": x }),
            Limit::Range(lo, hi) => json!({ "range": [lo, hi] }),
        };
        Ok(json!({
            "id": self.id,
            "seed": self.seed,
            "title": self.title,
            "scenarios": self.scenarios.iter().map(|s| format!("{s}.json")).collect::<Vec<_>>(),
            "paper": {
                "source": self.paper_source,
                "rows": self.paper.iter().map(|r| json!({
                    "scenario": r.scenario,
                    "label": r.label,
                    "values": r.values.iter().map(|(m, v)| (m.name().to_owned(), json!(v)))
                        .collect::<serde_json::Map<_, _>>(),
                })).collect::<Vec<_>>(),
            },
            "orderings": self.orderings.iter().map(|o| {
                let mut v = serde_json::Map::new();
                v.insert("key".to_owned(), json!(o.key()));
                v.insert("metric".to_owned(), json!(o.metric.name()));
                v.insert("axis".to_owned(), json!(o.axis));
                v.insert("ascending".to_owned(), json!(o.ascending));
                v.insert("source".to_owned(), json!(o.source));
                o.expect.write_into(&mut v);
                Json::Object(v)
            }).collect::<Vec<_>>(),
            "ratios": self.ratios.iter().map(|r| {
                let mut v = json!({
                    "key": r.key(),
                    "metric": r.metric.name(),
                    "axis": r.axis,
                    "scenario": r.scenario,
                    "baseline": r.baseline,
                    "paper": r.paper,
                    "source": r.source,
                });
                if let (Json::Object(o), Json::Object(l)) = (&mut v, limit(&r.limit)) {
                    o.extend(l);
                    r.expect.write_into(o);
                }
                v
            }).collect::<Vec<_>>(),
            "notes": self.notes,
            "condition": self.condition.name(),
            "draws": self.draws,
            "draw_seed": self.draw_seed,
            "margin": self.margin,
            "paper_family": self.paper_id(),
            "uncertainty": self.uncertainty.iter().map(|u| {
                let dist = match u.dist {
                    Dist::Uniform(lo, hi) => json!({ "kind": "uniform", "lo": lo, "hi": hi }),
                    Dist::Normal { mean, sd, lo, hi } => json!({
                        "kind": "normal", "mean": mean, "sd": sd, "lo": lo, "hi": hi,
                    }),
                    Dist::Seed { base } => json!({ "kind": "seed", "base": base }),
                };
                json!({ "target": u.target, "distribution": dist, "source": u.source })
            }).collect::<Vec<_>>(),
            "fixed": self.fixed.iter().map(|x| {
                let value = match &x.value {
                    Param::Real(v) => json!(v),
                    Param::Integer(v) => json!(v),
                    Param::Boolean(v) => json!(v),
                    Param::String(v) => json!(v),
                };
                json!({ "target": x.target, "value": value, "source": x.source })
            }).collect::<Vec<_>>(),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    fn scenarios() -> Vec<Scenario> {
        ["a", "b"]
            .iter()
            .map(|id| Scenario::new(id, "002").axis("y", "r.r", "p.y", "m"))
            .collect()
    }

    fn family() -> Family {
        Family::new("f", "002", "test")
            .scenario("a", "A", &[(Metric::MeanAbsError, 1.0)])
            .scenario("b", "B", &[])
            .ordering(Metric::MeanAbsError, "y", &["a", "b"], "paper")
            .ratio(
                Metric::MeanAbsError,
                "y",
                "a",
                "b",
                0.5,
                Limit::Range(0.25, 0.75),
                "paper",
            )
    }

    #[test]
    fn a_valid_family_writes_its_json() {
        let j = family().to_json(&scenarios()).unwrap();
        assert_eq!(j["scenarios"], json!(["a.json", "b.json"]));
        assert_eq!(j["ratios"][0]["range"], json!([0.25, 0.75]));
        assert_eq!(j["ratios"][0]["paper"], json!(0.5));
        assert_eq!(
            j["paper"]["rows"][0]["values"]["mean_abs_error"],
            json!(1.0)
        );
        assert_eq!(j["orderings"][0]["ascending"], json!(["a", "b"]));
    }

    #[test]
    fn a_rig_family_states_its_draws_and_uncertainty() {
        let s: Vec<Scenario> = scenarios()
            .into_iter()
            .map(|s| s.component("r", "reference", [("gain", crate::scenario::real(1.0))]))
            .collect();
        let j = family().to_json(&s).unwrap();
        assert_eq!(j["condition"], json!("paper"));
        let rig =
            family()
                .rig(20, 7, 0.05)
                .uncertain("r.gain", Dist::Uniform(0.9, 1.1), "paper, Sec. 3");
        assert_eq!(rig.problems(&s), Vec::<String>::new());
        let j = rig.to_json(&s).unwrap();
        assert_eq!(j["condition"], json!("rig"));
        assert_eq!(j["draws"], json!(20));
        assert_eq!(
            j["uncertainty"][0]["distribution"]["kind"],
            json!("uniform")
        );
        let p = family().rig(5, 7, 0.05).problems(&s);
        assert!(p.iter().any(|p| p.contains("at least 20 draws")), "{p:?}");
        assert!(
            p.iter().any(|p| p.contains("states its uncertainty")),
            "{p:?}"
        );
        let p = family()
            .rig(20, 7, 0.05)
            .uncertain("x.gain", Dist::Uniform(1.0, 1.0), " ")
            .problems(&s);
        assert!(p.iter().any(|p| p.contains("no component \"x\"")), "{p:?}");
        assert!(p.iter().any(|p| p.contains("bad distribution")), "{p:?}");
        assert!(p.iter().any(|p| p.contains("source is missing")), "{p:?}");
        let p = family()
            .uncertain("r.gain", Dist::Seed { base: 1 }, "s")
            .problems(&s);
        assert!(p.iter().any(|p| p.contains("paper family")), "{p:?}");
    }

    #[test]
    fn a_rig_ordering_may_miss_below_one_but_a_paper_ordering_may_not() {
        let s: Vec<Scenario> = scenarios()
            .into_iter()
            .map(|s| s.component("r", "reference", [("gain", crate::scenario::real(1.0))]))
            .collect();
        let key = "ordering:y.mean_abs_error:a<b";
        let record = crate::expect::fail(Side::Above, 0.9, "not significant over the draws");
        let paper = family().expect(key, None, record.clone());
        assert!(
            paper.problems(&s).iter().any(|p| p.contains(key)),
            "{:?}",
            paper.problems(&s)
        );
        let rig = family()
            .rig(20, 7, 0.05)
            .uncertain("r.gain", Dist::Uniform(0.9, 1.1), "s")
            .expect(key, None, record);
        assert_eq!(rig.problems(&s), Vec::<String>::new());
        let below = crate::expect::fail(Side::Below, 0.9, "r");
        let rig = family()
            .rig(20, 7, 0.05)
            .uncertain("r.gain", Dist::Uniform(0.9, 1.1), "s")
            .expect(key, None, below);
        assert!(rig.problems(&s).iter().any(|p| p.contains(key)));
    }

    #[test]
    fn problems_are_found() {
        let s = scenarios();
        let bad = family().scenario("c", "C", &[]);
        assert!(bad
            .problems(&s)
            .iter()
            .any(|p| p.contains("\"c\" does not exist")));
        let bad = family().ordering(Metric::Rmse, "x", &["a", "z"], "");
        let p = bad.problems(&s);
        assert!(p.iter().any(|p| p.contains("no axis \"x\"")), "{p:?}");
        assert!(
            p.iter().any(|p| p.contains("\"z\" is not a scenario")),
            "{p:?}"
        );
        assert!(p.iter().any(|p| p.contains("source is missing")), "{p:?}");
        let bad = family().ratio(Metric::Rmse, "y", "a", "b", 1.0, Limit::Max(2.0), "x");
        assert!(bad.problems(&s).iter().any(|p| p.contains("finite range")));
        assert!(family().to_json(&s[..1]).is_err());
    }
}
