//! Expectations of checks that are known to miss: a band, an ordering or a ratio that does not
//! hold on our plant, recorded where the check is declared, with the side it misses on, the
//! figure it was measured at, a relative tolerance on that figure and the reason.
//!
//! The test suite (`python/excavator_fmu/checks.py`) holds every check to its record: a check without
//! an expectation must hold; an expected failure must fail on the stated side with its figure
//! within the tolerance of the recorded one, and is reported as "passed", "went the other way"
//! or "moved" otherwise. An expectation applies in every master unless a master has its own
//! (libcosim, a Jacobi master with one more step of loop delay, differs on some checks).

use serde_json::{json, Value as Json};

/// The side a check misses on: its figure is above the band (or the ordering's worst pair is
/// reversed: its ratio is above 1), or below the band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Above,
    Below,
}

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Above => "above",
            Side::Below => "below",
        }
    }
}

/// What a check is expected to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// It holds (used to override a failure expected in another master).
    Pass,
    /// It misses on `side`, its figure within `tolerance` (relative) of `value`.
    Fail {
        side: Side,
        value: f64,
        tolerance: f64,
    },
}

/// A recorded expectation: the outcome and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Expect {
    pub outcome: Outcome,
    pub reason: String,
}

/// The default relative tolerance on a recorded figure: the runs are deterministic, so a figure
/// that moves by more than this has changed for a reason worth a look.
pub const TOLERANCE: f64 = 0.05;

/// An expected failure on `side` at the measured `value`, within [`TOLERANCE`].
pub fn fail(side: Side, value: f64, reason: &str) -> Expect {
    fail_within(side, value, TOLERANCE, reason)
}

/// An expected failure on `side` at the measured `value`, within `tolerance` (relative).
pub fn fail_within(side: Side, value: f64, tolerance: f64, reason: &str) -> Expect {
    Expect {
        outcome: Outcome::Fail {
            side,
            value,
            tolerance,
        },
        reason: reason.to_owned(),
    }
}

/// The check holds (in the master this is given for).
pub fn pass(reason: &str) -> Expect {
    Expect {
        outcome: Outcome::Pass,
        reason: reason.to_owned(),
    }
}

/// The expectations of one check: for every master, and per master where one differs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Expectations {
    pub any: Option<Expect>,
    pub by_master: Vec<(String, Expect)>,
}

/// The masters an expectation may name.
pub const MASTERS: [&str; 2] = ["fmpy", "libcosim"];

impl Expectations {
    pub fn is_empty(&self) -> bool {
        self.any.is_none() && self.by_master.is_empty()
    }

    /// Sets the expectation for every master (`None`) or for one.
    pub fn set(&mut self, master: Option<&str>, e: Expect) {
        match master {
            None => self.any = Some(e),
            Some(m) => {
                self.by_master.retain(|(n, _)| n != m);
                self.by_master.push((m.to_owned(), e));
            }
        }
    }

    /// Problems of the records against the check they belong to. `misses(side, value)` says
    /// whether a figure `value` does miss the check on `side` (so that a record cannot claim
    /// a failure the check's own limit would call a pass).
    pub fn problems(&self, what: &str, misses: impl Fn(Side, f64) -> bool) -> Vec<String> {
        let mut p = Vec::new();
        let all = self
            .any
            .iter()
            .map(|e| ("every master", e))
            .chain(self.by_master.iter().map(|(m, e)| (m.as_str(), e)));
        for (master, e) in all {
            let at = format!("{what}: expectation ({master})");
            if master != "every master" && !MASTERS.contains(&master) {
                p.push(format!("{at}: unknown master, known: {MASTERS:?}"));
            }
            if e.reason.trim().is_empty() {
                p.push(format!("{at}: the reason is missing"));
            }
            if let Outcome::Fail {
                side,
                value,
                tolerance,
            } = e.outcome
            {
                if !value.is_finite() {
                    p.push(format!("{at}: the recorded value {value} is not finite"));
                } else if !misses(side, value) {
                    p.push(format!(
                        "{at}: {value} does not miss the check on the {} side",
                        side.name()
                    ));
                }
                if !(tolerance.is_finite() && tolerance > 0.0 && tolerance <= 1.0) {
                    p.push(format!("{at}: tolerance {tolerance} must be in (0, 1]"));
                }
            }
        }
        if matches!(
            self.any,
            Some(Expect {
                outcome: Outcome::Pass,
                ..
            })
        ) {
            p.push(format!(
                "{what}: a pass for every master is no expectation (leave it out)"
            ));
        }
        p
    }

    /// The JSON fields `expect` and `expect_by_master` (absent when empty).
    pub fn write_into(&self, o: &mut serde_json::Map<String, Json>) {
        if let Some(e) = &self.any {
            o.insert("expect".to_owned(), to_json(e));
        }
        if !self.by_master.is_empty() {
            o.insert(
                "expect_by_master".to_owned(),
                Json::Object(
                    self.by_master
                        .iter()
                        .map(|(m, e)| (m.clone(), to_json(e)))
                        .collect(),
                ),
            );
        }
    }
}

fn to_json(e: &Expect) -> Json {
    match e.outcome {
        Outcome::Pass => json!({ "outcome": "pass", "reason": e.reason }),
        Outcome::Fail {
            side,
            value,
            tolerance,
        } => json!({
            "outcome": "fail",
            "side": side.name(),
            "value": value,
            "tolerance": tolerance,
            "reason": e.reason,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn above_one(side: Side, v: f64) -> bool {
        side == Side::Above && v > 1.0
    }

    #[test]
    fn records_are_checked_against_their_check() {
        let mut e = Expectations::default();
        e.set(None, fail(Side::Above, 2.0, "why"));
        assert!(e.problems("c", above_one).is_empty());
        e.set(None, fail(Side::Above, 0.5, "why"));
        assert!(e.problems("c", above_one)[0].contains("does not miss"));
        e.set(None, fail(Side::Below, 2.0, "why"));
        assert!(e.problems("c", above_one)[0].contains("below side"));
        e.set(None, fail_within(Side::Above, 2.0, 0.0, " "));
        let p = e.problems("c", above_one);
        assert!(p.iter().any(|p| p.contains("reason is missing")), "{p:?}");
        assert!(p.iter().any(|p| p.contains("tolerance")), "{p:?}");
        let mut e = Expectations::default();
        e.set(Some("ecos"), pass("x"));
        assert!(e.problems("c", above_one)[0].contains("unknown master"));
        let mut e = Expectations::default();
        e.set(None, pass("x"));
        assert!(e.problems("c", above_one)[0].contains("no expectation"));
    }

    #[test]
    fn writes_both_fields() {
        let mut e = Expectations::default();
        e.set(None, fail(Side::Below, 0.25, "why"));
        e.set(Some("libcosim"), pass("holds there"));
        let mut o = serde_json::Map::new();
        e.write_into(&mut o);
        assert_eq!(o["expect"]["side"], json!("below"));
        assert_eq!(o["expect"]["tolerance"], json!(TOLERANCE));
        assert_eq!(o["expect_by_master"]["libcosim"]["outcome"], json!("pass"));
        let mut o = serde_json::Map::new();
        Expectations::default().write_into(&mut o);
        assert!(o.is_empty());
    }
}
