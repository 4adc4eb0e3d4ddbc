//! Scenario files: `scenarios/<seed>/<id>.toml`, read into a [`Scenario`] and validated with
//! [`Scenario::problems`]; the format is described in `docs/scenarios.md`.
//!
//! Errors name the file and, where it can be found, the line: a TOML syntax error, an unknown
//! key or a wrong type at the line the parser reports; a problem of the scenario (an unknown
//! variable, a wrong causality, a value out of range) at the line that names the variable.

use crate::expect::{self, Expect, Expectations, Outcome, Side};
use crate::functions::{self, Arg, Context};
use crate::registry::{self, Entry};
use crate::scenario::{Axis, Band, Bound, Component, Connection, Limit, Metric, Param, Scenario};
use crate::{Error, Result};
use fmu_core::Kind;
use serde::Deserialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The folder of the scenario files, under the workspace root.
pub const DIR: &str = "scenarios";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    id: String,
    seed: String,
    plant: String,
    controller: String,
    coupling_order: Vec<String>,
    #[serde(default)]
    notes: String,
    #[serde(default)]
    connections: Vec<[String; 2]>,
    time: Time,
    #[serde(default)]
    component: Vec<ComponentFile>,
    #[serde(default)]
    axis: Vec<AxisFile>,
    #[serde(default)]
    band: Vec<BandFile>,
    #[serde(default)]
    jacobi_parameter: Vec<JacobiFile>,
    #[serde(default)]
    total: Vec<TotalFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Time {
    start: f64,
    stop: f64,
    step: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ComponentFile {
    name: String,
    model: String,
    #[serde(default)]
    parameters: toml::Table,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FnCall {
    #[serde(rename = "fn")]
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) args: Vec<ArgFile>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub(crate) enum ArgFile {
    Number(f64),
    Text(String),
}

/// A number, or a named function of numbers (see [`crate::functions`]).
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub(crate) enum Number {
    Plain(f64),
    Call(FnCall),
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum BoundFile {
    Signal(String),
    Constant(Number),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisFile {
    name: String,
    reference: String,
    measured: String,
    unit: String,
    lower: Option<BoundFile>,
    upper: Option<BoundFile>,
    window: Option<[f64; 2]>,
    #[serde(default)]
    plot: Vec<String>,
    #[serde(default)]
    commands: Vec<String>,
    command_deadband: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BandFile {
    axis: String,
    metric: String,
    max: Option<Number>,
    min: Option<Number>,
    range: Option<[f64; 2]>,
    paper: Option<Number>,
    source: String,
    expect: Option<ExpectFile>,
    #[serde(default)]
    expect_by_master: Vec<ExpectFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ExpectFile {
    /// Only in `expect_by_master`.
    master: Option<String>,
    outcome: String,
    side: Option<String>,
    value: Option<f64>,
    tolerance: Option<f64>,
    reason: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct JacobiFile {
    component: String,
    name: String,
    value: toml::Value,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TotalFile {
    name: String,
    signal: String,
    unit: String,
}

/// The line (1-based) of byte offset `at` in `text`.
pub(crate) fn line_of(text: &str, at: usize) -> usize {
    text[..at.min(text.len())].matches('\n').count() + 1
}

/// `file:line: message` or `file: message`.
pub(crate) fn at_line(path: &Path, line: Option<usize>, message: &str) -> String {
    match line {
        Some(l) => format!("{}:{l}: {message}", path.display()),
        None => format!("{}: {message}", path.display()),
    }
}

/// A value of a parameter, before the named functions are evaluated.
enum Raw {
    Ready(Param),
    Call(String, Vec<Arg>),
}

pub(crate) fn to_args(args: Vec<ArgFile>) -> Vec<Arg> {
    args.into_iter()
        .map(|a| match a {
            ArgFile::Number(x) => Arg::Number(x),
            ArgFile::Text(c) => Arg::Text(c),
        })
        .collect()
}

/// A parameter value of the file: a boolean, an integer (a Real when the variable is declared
/// Real), a float, a string, or `{ fn = ..., args = [...] }` (a Real).
fn raw_value(v: &toml::Value, declared: Option<Kind>) -> std::result::Result<Raw, String> {
    Ok(match v {
        toml::Value::Boolean(b) => Raw::Ready(Param::Boolean(*b)),
        toml::Value::Integer(i) if declared == Some(Kind::Real) => {
            Raw::Ready(Param::Real(*i as f64))
        }
        toml::Value::Integer(i) => Raw::Ready(Param::Integer(
            i32::try_from(*i).map_err(|_| format!("integer {i} does not fit in 32 bits"))?,
        )),
        toml::Value::Float(x) => Raw::Ready(Param::Real(*x)),
        toml::Value::String(s) => Raw::Ready(Param::String(s.clone())),
        toml::Value::Table(_) => {
            let call: FnCall = v.clone().try_into().map_err(|e: toml::de::Error| {
                format!(
                    "not a function call {{ fn = \"name\", args = [...] }}: {}",
                    e.message()
                )
            })?;
            Raw::Call(call.name, to_args(call.args))
        }
        other => return Err(format!("unsupported value {other}")),
    })
}

pub(crate) fn eval(name: &str, args: &[Arg], ctx: &Context) -> std::result::Result<f64, String> {
    let f = functions::find(name)
        .ok_or_else(|| format!("unknown function {name:?} (known: {})", functions::names()))?;
    f.eval(args, ctx)
}

pub(crate) fn metric_named(name: &str) -> std::result::Result<Metric, String> {
    Metric::ALL
        .into_iter()
        .find(|m| m.name() == name)
        .ok_or_else(|| {
            format!(
                "unknown metric {name:?} (known: {})",
                Metric::ALL.map(Metric::name).join(", ")
            )
        })
}

/// The records of one check: `expect` (every master) and `expect_by_master` (one each);
/// errors start with `what`.
pub(crate) fn expectations(
    what: &str,
    any: Option<&ExpectFile>,
    by_master: &[ExpectFile],
) -> std::result::Result<Expectations, String> {
    let mut expect = Expectations::default();
    if let Some(e) = any {
        if e.master.is_some() {
            return Err(format!(
                "{what}: `expect` is for every master; name a master in `expect_by_master`"
            ));
        }
        expect.set(None, expectation(e).map_err(|m| format!("{what}: {m}"))?);
    }
    for e in by_master {
        let Some(master) = &e.master else {
            return Err(format!(
                "{what}: an `expect_by_master` entry needs `master`"
            ));
        };
        if expect.by_master.iter().any(|(m, _)| m == master) {
            return Err(format!("{what}: two expectations for master {master:?}"));
        }
        expect.set(
            Some(master),
            expectation(e).map_err(|m| format!("{what} ({master}): {m}"))?,
        );
    }
    Ok(expect)
}

fn expectation(e: &ExpectFile) -> std::result::Result<Expect, String> {
    match e.outcome.as_str() {
        "pass" => {
            if e.side.is_some() || e.value.is_some() || e.tolerance.is_some() {
                return Err("a pass has no side, value or tolerance".to_owned());
            }
            Ok(expect::pass(&e.reason))
        }
        "fail" => {
            let side = match e.side.as_deref() {
                Some("above") => Side::Above,
                Some("below") => Side::Below,
                other => {
                    return Err(format!(
                        "a fail needs side = \"above\" or \"below\", not {other:?}"
                    ))
                }
            };
            let value = e.value.ok_or("a fail needs its measured value")?;
            Ok(expect::fail_within(
                side,
                value,
                e.tolerance.unwrap_or(expect::TOLERANCE),
                &e.reason,
            ))
        }
        other => Err(format!("outcome {other:?} must be \"fail\" or \"pass\"")),
    }
}

/// Finds the line that a problem of the scenario is about: the first line quoting a
/// `component.variable` the message names, else the line setting `variable` in that
/// component's block.
fn problem_line(text: &str, message: &str) -> Option<usize> {
    let tokens: Vec<&str> = message
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'))
        .filter(|t| {
            t.split_once('.').is_some_and(|(a, b)| {
                !a.is_empty() && !b.is_empty() && a.chars().next().is_some_and(char::is_alphabetic)
            })
        })
        .collect();
    let lines: Vec<&str> = text.lines().collect();
    for t in &tokens {
        let quoted = format!("\"{t}\"");
        if let Some(i) = lines.iter().position(|l| l.contains(&quoted)) {
            return Some(i + 1);
        }
    }
    for t in &tokens {
        let Some((comp, var)) = t.split_once('.') else {
            continue;
        };
        let name_line = format!("name = \"{comp}\"");
        let Some(start) = lines.iter().position(|l| l.trim() == name_line) else {
            continue;
        };
        let end = lines[start + 1..]
            .iter()
            .position(|l| l.trim_start().starts_with("[["))
            .map_or(lines.len(), |e| start + 1 + e);
        if let Some(i) = lines[start..end].iter().position(|l| {
            l.trim_start()
                .strip_prefix(var)
                .is_some_and(|r| r.trim_start().starts_with('='))
        }) {
            return Some(start + i + 1);
        }
    }
    None
}

/// Reads the scenario in `text` (the contents of `path`) and checks it against `models`.
pub fn parse(path: &Path, text: &str, models: &[Entry]) -> Result<Scenario> {
    let file: File = toml::from_str(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        Error(at_line(path, line, e.message().trim_end()))
    })?;
    let id = file.id.clone();
    let fail = |line: Option<usize>, m: String| {
        Error(at_line(path, line, &format!("scenario {id:?}: {m}")))
    };
    let mut s = Scenario::new(&file.id, &file.seed);
    s.plant = file.plant;
    s.controller = file.controller;
    s.notes = file.notes;
    s.coupling_order = file.coupling_order;
    s.start_time = file.time.start;
    s.stop_time = file.time.stop;
    s.step = file.time.step;
    s.connections = file
        .connections
        .into_iter()
        .map(|[from, to]| Connection { from, to })
        .collect();
    // Parameters: the plain values first, then the named functions of numbers, then those of
    // components (which read the values before them).
    let mut calls = Vec::new();
    for c in &file.component {
        let model = registry::find(models, &c.model);
        let mut parameters = Vec::new();
        for (name, v) in &c.parameters {
            let declared = model.and_then(|m| m.var(name)).map(|d| d.kind);
            match raw_value(v, declared) {
                Ok(Raw::Ready(p)) => parameters.push((name.clone(), p)),
                Ok(Raw::Call(f, args)) => {
                    // A placeholder keeps the order; replaced below.
                    parameters.push((name.clone(), Param::Real(f64::NAN)));
                    calls.push((c.name.clone(), name.clone(), f, args));
                }
                Err(e) => {
                    let m = format!("parameter {}.{name}: {e}", c.name);
                    return Err(fail(problem_line(text, &m), m));
                }
            }
        }
        s.components.push(Component {
            name: c.name.clone(),
            model: c.model.clone(),
            parameters,
        });
    }
    let (plain, of_components): (Vec<_>, Vec<_>) = calls
        .into_iter()
        .partition(|(_, _, _, args)| args.iter().all(|a| matches!(a, Arg::Number(_))));
    let pending: Vec<(String, String)> = of_components
        .iter()
        .map(|(c, n, _, _)| (c.clone(), n.clone()))
        .collect();
    for (round, pending) in [(plain, &pending[..]), (of_components, &[][..])] {
        let mut values = Vec::new();
        for (comp, name, f, args) in &round {
            let ctx = Context {
                models,
                components: &s.components,
                own: comp,
                step: s.step,
                pending,
            };
            let x = eval(f, args, &ctx).map_err(|e| {
                let m = format!("parameter {comp}.{name}: {e}");
                fail(problem_line(text, &m), m)
            })?;
            values.push((comp, name, x));
        }
        for (comp, name, x) in values {
            if let Some(c) = s.components.iter_mut().find(|c| &c.name == comp) {
                if let Some(p) = c.parameters.iter_mut().find(|(n, _)| n == name) {
                    p.1 = Param::Real(x);
                }
            }
        }
    }
    let number = |n: &Number, what: &str| -> Result<f64> {
        match n {
            Number::Plain(x) => Ok(*x),
            Number::Call(c) => {
                let ctx = Context {
                    models,
                    components: &s.components,
                    own: "",
                    step: s.step,
                    pending: &[],
                };
                eval(&c.name, &to_args(c.args.clone()), &ctx)
                    .map_err(|e| fail(None, format!("{what}: {e}")))
            }
        }
    };
    for j in &file.jacobi_parameter {
        let model = s
            .find_component(&j.component)
            .and_then(|c| registry::find(models, &c.model));
        let declared = model.and_then(|m| m.var(&j.name)).map(|d| d.kind);
        let what = format!("Jacobi parameter {}.{}", j.component, j.name);
        let value = match raw_value(&j.value, declared)
            .map_err(|e| fail(None, format!("{what}: {e}")))?
        {
            Raw::Ready(p) => p,
            Raw::Call(f, args) => {
                let ctx = Context {
                    models,
                    components: &s.components,
                    own: &j.component,
                    step: s.step,
                    pending: &[],
                };
                Param::Real(eval(&f, &args, &ctx).map_err(|e| fail(None, format!("{what}: {e}")))?)
            }
        };
        s.jacobi_parameters
            .push((j.component.clone(), j.name.clone(), value));
    }
    for a in file.axis {
        let bound = |b: Option<BoundFile>, what: &str| -> Result<Option<Bound>> {
            Ok(match b {
                None => None,
                Some(BoundFile::Signal(x)) => Some(Bound::Signal(x)),
                Some(BoundFile::Constant(n)) => Some(Bound::Constant(number(
                    &n,
                    &format!("axis {} {what}", a.name),
                )?)),
            })
        };
        let mut plot = a.plot;
        for c in &a.commands {
            if !plot.contains(c) {
                plot.push(c.clone());
            }
        }
        s.axes.push(Axis {
            lower: bound(a.lower, "lower")?,
            upper: bound(a.upper, "upper")?,
            name: a.name,
            reference: a.reference,
            measured: a.measured,
            unit: a.unit,
            window: a.window.map(|[f, t]| (f, t)),
            plot,
            commands: a.commands,
            command_deadband: a.command_deadband,
        });
    }
    for b in file.band {
        let what = format!("band {} on {}", b.metric, b.axis);
        let metric = metric_named(&b.metric).map_err(|e| fail(None, format!("{what}: {e}")))?;
        let limit = match (&b.max, &b.min, b.range) {
            (Some(x), None, None) => Limit::Max(number(x, &what)?),
            (None, Some(x), None) => Limit::Min(number(x, &what)?),
            (None, None, Some([lo, hi])) => Limit::Range(lo, hi),
            _ => {
                return Err(fail(
                    None,
                    format!("{what}: give exactly one of max, min, range"),
                ))
            }
        };
        let expect = expectations(&what, b.expect.as_ref(), &b.expect_by_master)
            .map_err(|m| fail(None, m))?;
        s.bands.push(Band {
            metric,
            axis: b.axis,
            limit,
            source: b.source,
            paper: match &b.paper {
                Some(n) => Some(number(n, &what)?),
                None => None,
            },
            expect,
        });
    }
    s.totals = file
        .total
        .into_iter()
        .map(|t| (t.name, t.signal, t.unit))
        .collect();
    let problems = s.problems(models);
    if !problems.is_empty() {
        let lines: Vec<String> = problems
            .iter()
            .map(|m| {
                at_line(
                    path,
                    problem_line(text, m),
                    &format!("scenario {id:?}: {m}"),
                )
            })
            .collect();
        return Err(Error(lines.join("\n")));
    }
    Ok(s)
}

/// Reads and checks one scenario file.
pub fn load(path: &Path, models: &[Entry]) -> Result<Scenario> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error(format!("{}: {e}", path.display())))?;
    parse(path, &text, models)
}

/// The scenario files under `dir` (`<seed>/<id>.toml`), sorted; `families/` folders are not
/// scenarios.
pub fn files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(|e| Error(format!("{}: {e}", d.display())))?;
        for e in entries {
            let p = e
                .map_err(|e| Error(format!("{}: {e}", d.display())))?
                .path();
            if p.is_dir() {
                if p.file_name().is_some_and(|n| n != "families") {
                    stack.push(p);
                }
            } else if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Every scenario file under `dir`, each checked; the file stem must be the id, the folder the
/// seed, and no id may repeat. All errors in one.
pub fn load_dir(dir: &Path, models: &[Entry]) -> Result<Vec<Scenario>> {
    let mut out: Vec<Scenario> = Vec::new();
    let mut errors = Vec::new();
    for p in files(dir)? {
        match load(&p, models) {
            Err(e) => errors.push(e.0),
            Ok(s) => {
                let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("");
                let folder = p
                    .parent()
                    .and_then(Path::file_name)
                    .and_then(|s| s.to_str())
                    .unwrap_or("");
                if stem != s.id || folder != s.seed {
                    errors.push(at_line(
                        &p,
                        None,
                        &format!(
                            "scenario {:?} of seed {:?} belongs in {}/{}.toml",
                            s.id, s.seed, s.seed, s.id
                        ),
                    ));
                }
                if out.iter().any(|o| o.id == s.id) {
                    errors.push(at_line(&p, None, &format!("scenario id {:?} twice", s.id)));
                }
                out.push(s);
            }
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(Error(errors.join("\n")))
    }
}

/// The scenario folder of the source tree.
pub fn default_dir() -> PathBuf {
    crate::default_root().join(DIR)
}

// --- Writing ---------------------------------------------------------------------------------

/// A TOML basic string; a long one as a multi-line string wrapped at spaces with line-ending
/// backslashes (which read back as the one-line text).
pub(crate) fn string(s: &str, indent: usize) -> String {
    let mut e = String::new();
    for c in s.chars() {
        match c {
            '"' => e.push_str("\\\""),
            '\\' => e.push_str("\\\\"),
            '\n' => e.push_str("\\n"),
            '\t' => e.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(e, "\\u{:04X}", c as u32);
            }
            c => e.push(c),
        }
    }
    if e.len() + indent <= 90 {
        return format!("\"{e}\"");
    }
    // Break after a space that precedes a non-space (the continuation eats the whitespace that
    // starts the next line, so a break before a space would lose it).
    let mut out = String::from("\"\"\"\n");
    let mut line = String::new();
    let chars: Vec<char> = e.chars().collect();
    for (i, c) in chars.iter().enumerate() {
        line.push(*c);
        let breakable = *c == ' ' && chars.get(i + 1).is_some_and(|n| !n.is_whitespace());
        if breakable && line.len() >= 80 {
            out.push_str(&line);
            out.push_str("\\\n");
            line.clear();
        }
    }
    out.push_str(&line);
    out.push_str("\"\"\"");
    out
}

/// A TOML float that reads back as the same f64.
pub(crate) fn float(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'n', 'i']) {
        s
    } else {
        format!("{s}.0")
    }
}

fn strings(v: &[String]) -> String {
    let items: Vec<String> = v.iter().map(|s| string(s, 0)).collect();
    format!("[{}]", items.join(", "))
}

/// How the writer may express a Real: `numbers(key, x)` returns a `{ fn = ..., args = ... }`
/// inline table for it, or None for the plain number. Keys: `component.<name>.<parameter>`,
/// `jacobi.<component>.<parameter>`, `band.<axis>.<metric>.max` (or `.min`).
pub type Numbers<'a> = &'a dyn Fn(&str, f64) -> Option<String>;

fn param(p: &Param, key: &str, numbers: Numbers) -> String {
    match p {
        Param::Real(x) => numbers(key, *x).unwrap_or_else(|| float(*x)),
        Param::Integer(i) => i.to_string(),
        Param::Boolean(b) => b.to_string(),
        Param::String(s) => string(s, 0),
    }
}

pub(crate) fn write_expect(out: &mut String, e: &Expect, master: Option<&str>) {
    if let Some(m) = master {
        let _ = writeln!(out, "master = {}", string(m, 0));
    }
    match e.outcome {
        Outcome::Pass => out.push_str("outcome = \"pass\"\n"),
        Outcome::Fail {
            side,
            value,
            tolerance,
        } => {
            let _ = writeln!(out, "outcome = \"fail\"\nside = \"{}\"", side.name());
            let _ = writeln!(out, "value = {}", float(value));
            if tolerance != expect::TOLERANCE {
                let _ = writeln!(out, "tolerance = {}", float(tolerance));
            }
        }
    }
    let _ = writeln!(out, "reason = {}", string(&e.reason, 9));
}

/// The scenario as a file that [`parse`] reads back to the same scenario; `header` (comment
/// lines, without `#`) goes on top.
pub fn to_toml(s: &Scenario, header: &str, numbers: Numbers) -> String {
    let mut o = String::new();
    for l in header.lines() {
        let _ = writeln!(o, "#{}{l}", if l.is_empty() { "" } else { " " });
    }
    if !header.is_empty() {
        o.push('\n');
    }
    let _ = writeln!(o, "id = {}", string(&s.id, 0));
    let _ = writeln!(o, "seed = {}", string(&s.seed, 0));
    let _ = writeln!(o, "plant = {}", string(&s.plant, 0));
    let _ = writeln!(o, "controller = {}", string(&s.controller, 0));
    let _ = writeln!(o, "coupling_order = {}", strings(&s.coupling_order));
    let _ = writeln!(o, "notes = {}", string(&s.notes, 8));
    o.push_str("connections = [\n");
    for c in &s.connections {
        let _ = writeln!(o, "    [{}, {}],", string(&c.from, 0), string(&c.to, 0));
    }
    o.push_str("]\n\n[time]\n");
    let _ = writeln!(
        o,
        "start = {}\nstop = {}\nstep = {}",
        float(s.start_time),
        float(s.stop_time),
        float(s.step)
    );
    for c in &s.components {
        let _ = writeln!(
            o,
            "\n[[component]]\nname = {}\nmodel = {}",
            string(&c.name, 0),
            string(&c.model, 0)
        );
        if !c.parameters.is_empty() {
            o.push_str("[component.parameters]\n");
            for (n, p) in &c.parameters {
                let key = format!("component.{}.{n}", c.name);
                let _ = writeln!(o, "{n} = {}", param(p, &key, numbers));
            }
        }
    }
    for (c, n, p) in &s.jacobi_parameters {
        let key = format!("jacobi.{c}.{n}");
        let _ = writeln!(
            o,
            "\n[[jacobi_parameter]]\ncomponent = {}\nname = {}\nvalue = {}",
            string(c, 0),
            string(n, 0),
            param(p, &key, numbers)
        );
    }
    for a in &s.axes {
        let _ = writeln!(
            o,
            "\n[[axis]]\nname = {}\nreference = {}\nmeasured = {}\nunit = {}",
            string(&a.name, 0),
            string(&a.reference, 0),
            string(&a.measured, 0),
            string(&a.unit, 0)
        );
        for (what, b) in [("lower", &a.lower), ("upper", &a.upper)] {
            match b {
                Some(Bound::Signal(x)) => {
                    let _ = writeln!(o, "{what} = {}", string(x, 0));
                }
                Some(Bound::Constant(x)) => {
                    let _ = writeln!(o, "{what} = {}", float(*x));
                }
                None => {}
            }
        }
        if let Some((f, t)) = a.window {
            let _ = writeln!(o, "window = [{}, {}]", float(f), float(t));
        }
        if !a.plot.is_empty() {
            let _ = writeln!(o, "plot = {}", strings(&a.plot));
        }
        if !a.commands.is_empty() {
            let _ = writeln!(o, "commands = {}", strings(&a.commands));
        }
        if let Some(d) = a.command_deadband {
            let _ = writeln!(o, "command_deadband = {}", float(d));
        }
    }
    for b in &s.bands {
        let _ = writeln!(
            o,
            "\n[[band]]\naxis = {}\nmetric = \"{}\"",
            string(&b.axis, 0),
            b.metric.name()
        );
        let key = format!("band.{}.{}", b.axis, b.metric.name());
        match b.limit {
            Limit::Max(x) => {
                let v = numbers(&format!("{key}.max"), x).unwrap_or_else(|| float(x));
                let _ = writeln!(o, "max = {v}");
            }
            Limit::Min(x) => {
                let v = numbers(&format!("{key}.min"), x).unwrap_or_else(|| float(x));
                let _ = writeln!(o, "min = {v}");
            }
            Limit::Range(lo, hi) => {
                let _ = writeln!(o, "range = [{}, {}]", float(lo), float(hi));
            }
        }
        if let Some(p) = b.paper {
            let v = numbers(&format!("{key}.paper"), p).unwrap_or_else(|| float(p));
            let _ = writeln!(o, "paper = {v}");
        }
        let _ = writeln!(o, "source = {}", string(&b.source, 9));
        if let Some(e) = &b.expect.any {
            o.push_str("[band.expect]\n");
            write_expect(&mut o, e, None);
        }
        for (m, e) in &b.expect.by_master {
            o.push_str("[[band.expect_by_master]]\n");
            write_expect(&mut o, e, Some(m));
        }
    }
    for (name, signal, unit) in &s.totals {
        let _ = writeln!(
            o,
            "\n[[total]]\nname = {}\nsignal = {}\nunit = {}",
            string(name, 0),
            string(signal, 0),
            string(unit, 0)
        );
    }
    o
}
