//! `modelDescription.xml` and `documentation/index.html`, written from a model's one
//! declaration ([`Model::INFO`] and [`VariableSet::DECLS`]).
//!
//! [`model_description`] writes a complete FMI 2.0 Co-Simulation description: the capability
//! flags the export layer implements, a `UnitDefinitions` entry for every unit used, the
//! [`LOG_CATEGORIES`], the default experiment, one `ScalarVariable` per declaration in
//! value-reference order, and a `ModelStructure` that lists exactly what the standard asks for.
//! It never writes an empty `Outputs`/`InitialUnknowns`, and every number is written so that it
//! reads back to the same `f64`.
//!
//! [`check_declarations`] finds what the standard (or a host) would reject in a declaration;
//! the packer runs it before it writes anything, so a broken declaration is an error message,
//! not a broken FMU.

use crate::model::{Ctx, Model};
use crate::units::Unit;
use crate::vars::{
    self, Causality, DependencyKind, Initial, Kind, Start, Value, Values, Var, Variability,
    VariableSet,
};
use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::name::QName;
use quick_xml::Writer;
use std::borrow::Cow;
use std::fmt::Write as _;

/// The FMI 3.0 `modelDescription.xml` from the same declaration.
pub mod fmi3;

/// The log categories of every FMU, `(name, description)`, in the order they are declared in
/// `<LogCategories>`. The export layer filters host-selected categories against this list.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Model events: mode switches, saturations, resets",
    ),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    ("logStatusDiscard", "Calls that returned fmi2Discard"),
    ("logStatusError", "Calls that returned fmi2Error"),
    ("logStatusFatal", "Calls that returned fmi2Fatal"),
    ("logAll", "All messages"),
];

/// The `generationTool` attribute.
pub const GENERATION_TOOL: &str = concat!("fmu-core ", env!("CARGO_PKG_VERSION"));

/// The model's GUID, as written in its `modelDescription.xml`.
pub fn model_guid<M: Model>() -> String {
    vars::guid(M::INFO.identifier, <M::Var as VariableSet>::DECLS)
}

// ---------------------------------------------------------------------------------------------
// Formatting helpers
// ---------------------------------------------------------------------------------------------

/// An `xs:double` that reads back to the same `f64`: the shortest round-trip representation
/// (`0.06`, `1e-5`, `200.0`), and the XML Schema spellings `INF`, `-INF`, `NaN` for the
/// non-finite values (which [`check_declarations`] rejects anyway).
pub fn xs_double(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x == f64::INFINITY {
        "INF".to_owned()
    } else if x == f64::NEG_INFINITY {
        "-INF".to_owned()
    } else {
        format!("{x:?}")
    }
}

/// An `xs:int` for an integer variable's min/max, when the value is one.
fn xs_int(x: f64) -> Option<String> {
    if x.is_finite() && x.fract() == 0.0 && x >= f64::from(i32::MIN) && x <= f64::from(i32::MAX) {
        // Exact: x is integral and within i32.
        Some(format!("{}", x as i32))
    } else {
        None
    }
}

/// Whether a character may appear in an XML 1.0 document.
fn xml_char(c: char) -> bool {
    matches!(c, '\u{9}' | '\u{A}' | '\u{D}' | '\u{20}'..='\u{D7FF}' | '\u{E000}'..='\u{FFFD}' | '\u{10000}'..)
}

/// Escapes an attribute value: markup characters, and whitespace that a parser would otherwise
/// normalise to spaces; characters XML cannot carry become U+FFFD.
fn escape_attr(value: &str) -> String {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c if xml_char(c) => out.push(c),
            _ => out.push('\u{FFFD}'),
        }
    }
    out
}

/// Escapes text content for HTML/XML.
pub fn escape_text(value: &str) -> String {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c if xml_char(c) => out.push(c),
            _ => out.push('\u{FFFD}'),
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// A small element tree, written with quick-xml
// ---------------------------------------------------------------------------------------------

/// An XML element under construction. Containers that must not be empty are built with
/// [`El::container`], which gives `None` when there is nothing to put in them.
#[derive(Debug, Clone)]
struct El {
    name: &'static str,
    attrs: Vec<(&'static str, String)>,
    children: Vec<El>,
}

impl El {
    fn new(name: &'static str) -> El {
        El {
            name,
            attrs: Vec::new(),
            children: Vec::new(),
        }
    }
    fn attr(mut self, key: &'static str, value: impl Into<String>) -> El {
        self.attrs.push((key, value.into()));
        self
    }
    fn opt_attr(self, key: &'static str, value: Option<String>) -> El {
        match value {
            Some(v) => self.attr(key, v),
            None => self,
        }
    }
    fn child(mut self, child: El) -> El {
        self.children.push(child);
        self
    }
    fn opt_child(mut self, child: Option<El>) -> El {
        self.children.extend(child);
        self
    }
    /// An element with these children, or `None` when there are none.
    fn container(name: &'static str, children: Vec<El>) -> Option<El> {
        if children.is_empty() {
            None
        } else {
            Some(El {
                name,
                attrs: Vec::new(),
                children,
            })
        }
    }

    fn write(&self, w: &mut Writer<Vec<u8>>) -> std::io::Result<()> {
        let escaped: Vec<(&str, String)> = self
            .attrs
            .iter()
            .map(|(k, v)| (*k, escape_attr(v)))
            .collect();
        let el = w
            .create_element(self.name)
            .with_attributes(escaped.iter().map(|(k, v)| Attribute {
                key: QName(k.as_bytes()),
                value: Cow::Borrowed(v.as_bytes()),
            }));
        if self.children.is_empty() {
            el.write_empty()?;
        } else {
            el.write_inner_content(|w| self.children.iter().try_for_each(|c| c.write(w)))?;
        }
        Ok(())
    }
}

/// Writes a document: declaration, root element, trailing newline.
fn document(root: &El) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let written = w
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .and_then(|()| root.write(&mut w));
    // Writing into a Vec cannot fail; should it ever, the error is in the output for all to see.
    let mut out = match written {
        Ok(()) => String::from_utf8_lossy(&w.into_inner()).into_owned(),
        Err(e) => format!("<!-- writing failed: {} -->", escape_text(&e.to_string())),
    };
    out.push('\n');
    out
}

/// Writes an XML document from the same element tree `model_description` uses; for crates that
/// write other XML files (the packer's SSP files) with the same escaping and number rules.
pub mod xml {
    use super::El;

    /// An XML element under construction.
    #[derive(Debug, Clone)]
    pub struct Element(El);

    impl Element {
        /// An empty element named `name`.
        pub fn new(name: &'static str) -> Element {
            Element(El::new(name))
        }
        /// An attribute; the value is escaped when written.
        pub fn attr(self, key: &'static str, value: impl Into<String>) -> Element {
            Element(self.0.attr(key, value))
        }
        /// A real-valued attribute, written to round-trip.
        pub fn real_attr(self, key: &'static str, value: f64) -> Element {
            Element(self.0.attr(key, super::xs_double(value)))
        }
        /// Appends one child element.
        pub fn child(self, child: Element) -> Element {
            Element(self.0.child(child.0))
        }
        /// Appends the child elements in order.
        pub fn children(self, children: impl IntoIterator<Item = Element>) -> Element {
            let mut el = self.0;
            el.children.extend(children.into_iter().map(|c| c.0));
            Element(el)
        }
        /// Whether the element has child elements.
        pub fn has_children(&self) -> bool {
            !self.0.children.is_empty()
        }
        /// The whole document, with the XML declaration.
        pub fn to_document(&self) -> String {
            super::document(&self.0)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// FMI rules
// ---------------------------------------------------------------------------------------------

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn kind_name(k: Kind) -> &'static str {
    match k {
        Kind::Real => "Real",
        Kind::Integer => "Integer",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

/// The `causality` attribute value of a declaration.
pub fn causality_str(var: &Var) -> &'static str {
    causality_name(var.causality)
}

/// The `variability` attribute value of a declaration.
pub fn variability_str(var: &Var) -> &'static str {
    variability_name(var.variability)
}

/// The FMI type element name (`Real`, `Integer`, `Boolean`, `String`).
pub fn kind_str(kind: Kind) -> &'static str {
    kind_name(kind)
}

/// The initial values the FMI 2.0 standard allows for a causality/variability pair (first is
/// the default), or `None` when the `initial` attribute is not allowed at all.
fn allowed_initial(c: Causality, v: Variability) -> Option<&'static [Initial]> {
    use Initial::*;
    match (c, v) {
        (Causality::Output | Causality::Local, Variability::Constant) => Some(&[Exact]),
        (Causality::Parameter, Variability::Fixed | Variability::Tunable) => Some(&[Exact]),
        (
            Causality::CalculatedParameter | Causality::Local,
            Variability::Fixed | Variability::Tunable,
        ) => Some(&[Calculated, Approx]),
        (Causality::Output | Causality::Local, Variability::Discrete | Variability::Continuous) => {
            Some(&[Calculated, Exact, Approx])
        }
        _ => None,
    }
}

/// The `initial` that applies to a declaration: its own, or the standard's default.
pub fn effective_initial(var: &Var) -> Option<Initial> {
    var.initial
        .or_else(|| allowed_initial(var.causality, var.variability).map(|a| a[0]))
}

fn combination_allowed(c: Causality, v: Variability) -> bool {
    use Variability::*;
    match c {
        Causality::Parameter | Causality::CalculatedParameter => matches!(v, Fixed | Tunable),
        Causality::Input => matches!(v, Discrete | Continuous),
        Causality::Output => matches!(v, Constant | Discrete | Continuous),
        Causality::Local => true,
        Causality::Independent => matches!(v, Continuous),
    }
}

/// Whether the variable belongs in `<InitialUnknowns>`: outputs with initial calculated or
/// approx, and calculated parameters (FMI 2.0.x section 2.2.8; there are no continuous states
/// exposed through `<Derivatives>` in these co-simulation FMUs).
pub fn is_initial_unknown(var: &Var) -> bool {
    match var.causality {
        Causality::Output => matches!(
            effective_initial(var),
            Some(Initial::Calculated | Initial::Approx)
        ),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

/// Sorted 1-based indices of the inputs an output depends on at a communication point, with
/// their kinds ([`Var::depends_on`]; empty for all but direct-feedthrough outputs).
pub fn output_dependencies(var: &Var, decls: &[Var]) -> Vec<(usize, DependencyKind)> {
    let mut deps: Vec<(usize, DependencyKind)> = var
        .depends_on
        .iter()
        .filter_map(|(name, kind)| {
            decls
                .iter()
                .position(|d| d.name == *name)
                .map(|i| (i + 1, *kind))
        })
        .collect();
    deps.sort_by_key(|(i, _)| *i);
    deps
}

/// Sorted 1-based indices of the knowns an initial unknown depends on in initialisation mode:
/// the inputs its initialisation reads (`inputs`, value references, see
/// [`initial_input_dependencies`]) or that it is direct feedthrough of, and every variable with
/// `initial="exact"` that the master can set before or in initialisation (the parameters: the
/// model's initialisation may read any of them, so all are listed, a safe superset).
pub fn initial_dependencies(var: &Var, decls: &[Var], inputs: &[usize]) -> Vec<usize> {
    let feed = output_dependencies(var, decls);
    let mut deps: Vec<usize> = decls
        .iter()
        .enumerate()
        .filter(|(i, d)| {
            inputs.contains(i)
                || feed.iter().any(|(k, _)| k - 1 == *i)
                || (d.causality != Causality::Input
                    && effective_initial(d) == Some(Initial::Exact)
                    && d.settable(crate::vars::Phase::Init))
        })
        .map(|(i, _)| i + 1)
        .collect();
    deps.sort_unstable();
    deps
}

fn index_list(indices: &[usize]) -> String {
    indices
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The `<Outputs>` entry of output `i`: `dependencies` always (empty: the output depends on no
/// input until the next step), `dependenciesKind` when there are dependencies.
fn output_unknown(i: usize, var: &Var, decls: &[Var]) -> El {
    let el = El::new("Unknown").attr("index", (i + 1).to_string());
    output_dependency_attrs(el, var, decls, index_list)
}

/// An output's `dependencies` (its 1-based indices as `list` writes them) and, when there are
/// any, `dependenciesKind`: shared by the FMI 2.0 `<Unknown>` and the FMI 3.0 `<Output>`.
fn output_dependency_attrs(el: El, var: &Var, decls: &[Var], list: fn(&[usize]) -> String) -> El {
    let deps = output_dependencies(var, decls);
    let indices: Vec<usize> = deps.iter().map(|(i, _)| *i).collect();
    let el = el.attr("dependencies", list(&indices));
    if deps.is_empty() {
        el
    } else {
        el.attr(
            "dependenciesKind",
            deps.iter()
                .map(|(_, k)| k.xml())
                .collect::<Vec<_>>()
                .join(" "),
        )
    }
}

fn start_kind(s: &Start) -> Kind {
    match s {
        Start::Real(_) => Kind::Real,
        Start::Integer(_) => Kind::Integer,
        Start::Boolean(_) => Kind::Boolean,
        Start::String(_) => Kind::String,
    }
}

/// The start value as written in the XML.
pub fn start_text(s: &Start) -> String {
    match s {
        Start::Real(x) => xs_double(*x),
        Start::Integer(x) => x.to_string(),
        Start::Boolean(x) => x.to_string(),
        Start::String(x) => (*x).to_owned(),
    }
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// A structured name: identifiers separated by dots, each optionally followed by `[i,j]`
/// indices (FMI 2.0 section 2.2.9, without `der(...)`, which these FMUs never declare).
fn is_structured_name(s: &str) -> bool {
    !s.is_empty()
        && s.split('.').all(|part| {
            let (ident, rest) = match part.find('[') {
                Some(i) => (&part[..i], &part[i..]),
                None => (part, ""),
            };
            let indices_ok = rest.is_empty()
                || (rest.starts_with('[')
                    && rest.ends_with(']')
                    && rest[1..rest.len() - 1]
                        .split(',')
                        .all(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit())));
            is_identifier(ident) && indices_ok
        })
}

/// Every unit the declarations use, once, in first-use order.
fn units_used(decls: &[Var]) -> Vec<&'static Unit> {
    let mut units: Vec<&'static Unit> = Vec::new();
    for u in decls.iter().filter_map(|d| d.unit) {
        if !units.iter().any(|x| x.name == u.name) {
            units.push(u);
        }
    }
    units
}

/// Everything in a model's declaration that the FMI 2.0 standard, or a host's checker, would
/// reject. Empty when the declaration is fine.
pub fn declaration_problems(info: &crate::ModelInfo, decls: &[Var]) -> Vec<String> {
    let mut p = Vec::new();
    if !is_identifier(info.identifier) {
        p.push(format!(
            "modelIdentifier {:?} is not a C identifier (it names the library and the functions)",
            info.identifier
        ));
    }
    if info.name.trim().is_empty() {
        p.push("modelName is empty".to_owned());
    }
    let de = &info.default_experiment;
    if !(de.start_time.is_finite() && de.stop_time.is_finite() && de.start_time < de.stop_time) {
        p.push(format!(
            "DefaultExperiment: startTime {} must be finite and below stopTime {}",
            de.start_time, de.stop_time
        ));
    }
    if !(de.step_size.is_finite() && de.step_size > 0.0) {
        p.push(format!(
            "DefaultExperiment: stepSize {} must be finite and positive",
            de.step_size
        ));
    }
    if !(de.tolerance.is_finite() && de.tolerance >= 0.0) {
        p.push(format!(
            "DefaultExperiment: tolerance {} must be finite and not negative",
            de.tolerance
        ));
    }
    if decls.is_empty() {
        p.push("the model declares no variables".to_owned());
    }
    for (vr, d) in decls.iter().enumerate() {
        let mut bad = |msg: String| p.push(format!("variable {vr} {:?}: {msg}", d.name));
        if !is_structured_name(d.name) {
            bad("not a valid structured variable name".to_owned());
        }
        if decls[..vr].iter().any(|e| e.name == d.name) {
            bad("declared twice".to_owned());
        }
        if !combination_allowed(d.causality, d.variability) {
            bad(format!(
                "causality {} with variability {} is not allowed",
                causality_name(d.causality),
                variability_name(d.variability)
            ));
        }
        if d.variability == Variability::Continuous && d.kind != Kind::Real {
            bad(format!(
                "a {} variable cannot be continuous",
                kind_name(d.kind)
            ));
        }
        if d.causality == Causality::Independent && d.kind != Kind::Real {
            bad("the independent variable must be Real".to_owned());
        }
        match (d.initial, allowed_initial(d.causality, d.variability)) {
            (Some(i), None) => bad(format!(
                "initial={} is not allowed for causality {}",
                initial_name(i),
                causality_name(d.causality)
            )),
            (Some(i), Some(allowed)) if !allowed.contains(&i) => bad(format!(
                "initial={} is not allowed for causality {} and variability {}",
                initial_name(i),
                causality_name(d.causality),
                variability_name(d.variability)
            )),
            _ => {}
        }
        let needs_start = matches!(effective_initial(d), Some(Initial::Exact | Initial::Approx))
            || d.causality == Causality::Input;
        let forbids_start = matches!(effective_initial(d), Some(Initial::Calculated))
            || d.causality == Causality::Independent;
        match d.start {
            None if needs_start => bad("a start value is required".to_owned()),
            Some(_) if forbids_start => {
                bad("a calculated variable must not have a start value".to_owned())
            }
            _ => {}
        }
        if let Some(s) = &d.start {
            if start_kind(s) != d.kind {
                bad(format!(
                    "start value is {}, the variable {}",
                    kind_name(start_kind(s)),
                    kind_name(d.kind)
                ));
            }
            match s {
                Start::Real(x) => {
                    if let Err(e) = d.check_real(*x) {
                        bad(format!("start value: {e}"));
                    }
                }
                Start::Integer(x) => {
                    if let Err(e) = d.check_integer(*x) {
                        bad(format!("start value: {e}"));
                    }
                }
                Start::String(x) => {
                    if !x.chars().all(xml_char) {
                        bad("start string contains characters XML cannot carry".to_owned());
                    }
                }
                Start::Boolean(_) => {}
            }
        }
        for (what, value) in [("min", d.min), ("max", d.max), ("nominal", d.nominal)] {
            let Some(x) = value else { continue };
            match d.kind {
                Kind::Real if !x.is_finite() => bad(format!(
                    "{what} = {x} must be finite (omit an unbounded limit)"
                )),
                Kind::Integer if what == "nominal" => bad("an Integer has no nominal".to_owned()),
                Kind::Integer if xs_int(x).is_none() => {
                    bad(format!("{what} = {x} is not a 32-bit integer"))
                }
                Kind::Boolean | Kind::String => {
                    bad(format!("a {} has no {what}", kind_name(d.kind)))
                }
                _ => {}
            }
        }
        if let (Some(a), Some(b)) = (d.min, d.max) {
            if a > b {
                bad(format!("min {a} is above max {b}"));
            }
        }
        if d.nominal.is_some_and(|n| n <= 0.0) {
            bad("nominal must be positive".to_owned());
        }
        if d.unit.is_some() && d.kind != Kind::Real {
            bad(format!("a {} has no unit", kind_name(d.kind)));
        }
        if !d.depends_on.is_empty() && d.causality != Causality::Output {
            bad("only an output can declare input dependencies".to_owned());
        }
        for (i, (name, _)) in d.depends_on.iter().enumerate() {
            match decls.iter().find(|e| e.name == *name) {
                None => bad(format!("depends on {name:?}, which is not declared")),
                Some(e) if e.causality != Causality::Input => {
                    bad(format!("depends on {name:?}, which is not an input"))
                }
                Some(_) if d.depends_on[..i].iter().any(|(n, _)| n == name) => {
                    bad(format!("depends on {name:?} twice"))
                }
                Some(_) => {}
            }
        }
    }
    // One definition per unit name.
    for u in units_used(decls) {
        if decls
            .iter()
            .filter_map(|d| d.unit)
            .any(|v| v.name == u.name && v != u)
        {
            p.push(format!(
                "unit {:?} is used with two different definitions",
                u.name
            ));
        }
        if u.name.is_empty() {
            p.push("a unit has an empty name".to_owned());
        }
        for (i, du) in u.display.iter().enumerate() {
            if du.name.is_empty() || u.display[..i].iter().any(|e| e.name == du.name) {
                p.push(format!(
                    "unit {:?}: display unit {:?} is empty or repeated",
                    u.name, du.name
                ));
            }
            if !(du.factor.is_finite() && du.factor != 0.0 && du.offset.is_finite()) {
                p.push(format!(
                    "unit {:?}: display unit {:?} needs a finite non-zero factor",
                    u.name, du.name
                ));
            }
        }
    }
    p
}

/// [`declaration_problems`] for a model type, as one error.
pub fn check_declarations<M: Model>() -> Result<(), String> {
    let problems = declaration_problems(&M::INFO, <M::Var as VariableSet>::DECLS);
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "model {:?}: {}",
            M::INFO.identifier,
            problems.join("; ")
        ))
    }
}

// ---------------------------------------------------------------------------------------------
// modelDescription.xml
// ---------------------------------------------------------------------------------------------

fn unit_definition(u: &Unit) -> El {
    let mut el = El::new("Unit").attr("name", u.name);
    if u.has_base_unit() {
        let mut base = El::new("BaseUnit");
        for (key, e) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
            .iter()
            .zip(u.base)
        {
            if e != 0 {
                base = base.attr(key, e.to_string());
            }
        }
        el = el.child(base);
    }
    for du in u.display {
        let mut d = El::new("DisplayUnit").attr("name", du.name);
        if du.factor != 1.0 {
            d = d.attr("factor", xs_double(du.factor));
        }
        if du.offset != 0.0 {
            d = d.attr("offset", xs_double(du.offset));
        }
        el = el.child(d);
    }
    el
}

/// A finite real attribute, or nothing.
fn real_attr(x: Option<f64>) -> Option<String> {
    x.filter(|x| x.is_finite()).map(xs_double)
}

fn type_element(d: &Var) -> El {
    type_attrs(
        El::new(kind_name(d.kind)),
        d,
        d.start.as_ref().map(start_text),
    )
}

/// The attributes of a value (`unit`, range, `nominal`, `start`), as both versions write them
/// (FMI 3.0 writes a String start as a child instead).
fn type_attrs(el: El, d: &Var, start: Option<String>) -> El {
    match d.kind {
        Kind::Real => el
            .opt_attr("unit", d.unit.map(|u| u.name.to_owned()))
            .opt_attr("min", real_attr(d.min))
            .opt_attr("max", real_attr(d.max))
            .opt_attr("nominal", real_attr(d.nominal))
            .opt_attr("start", start),
        Kind::Integer => el
            .opt_attr("min", d.min.and_then(xs_int))
            .opt_attr("max", d.max.and_then(xs_int))
            .opt_attr("start", start),
        Kind::Boolean | Kind::String => el.opt_attr("start", start),
    }
}

/// The attributes of a variable that both versions write: name, value reference, description,
/// causality, variability and `initial`.
fn variable_attrs(el: El, vr: usize, d: &Var) -> El {
    let description = d.description_text();
    el.attr("name", d.name)
        .attr("valueReference", vr.to_string())
        .opt_attr(
            "description",
            (!description.is_empty()).then_some(description),
        )
        .attr("causality", causality_name(d.causality))
        .attr("variability", variability_name(d.variability))
        .opt_attr("initial", d.initial.map(|i| initial_name(i).to_owned()))
}

fn scalar_variable(vr: usize, d: &Var) -> El {
    variable_attrs(El::new("ScalarVariable"), vr, d).child(type_element(d))
}

/// The complete `modelDescription.xml` of a model that needs no resource files to initialise
/// (see [`model_description_with`]).
pub fn model_description<M: Model>() -> String {
    model_description_with::<M>(None)
}

/// The complete `modelDescription.xml` of a model whose resource files (the FMU's
/// `resources/` folder) are in `resources`: its initialisation is run to find which inputs the
/// initial unknowns read ([`initial_input_dependencies`]).
pub fn model_description_with<M: Model>(resources: Option<&std::path::Path>) -> String {
    let decls = <M::Var as VariableSet>::DECLS;
    description_with(&M::INFO, decls, &initial_input_dependencies::<M>(resources))
}

/// [`model_description`] from the parts, for hosts of the declaration that have no model type:
/// without the model's code, every initial unknown is taken to read every input in
/// initialisation mode (the safe superset).
pub fn description_xml(info: &crate::ModelInfo, decls: &[Var]) -> String {
    let all: Vec<usize> = input_indices(decls);
    description_with(info, decls, &vec![all; decls.len()])
}

fn input_indices(decls: &[Var]) -> Vec<usize> {
    decls
        .iter()
        .enumerate()
        .filter(|(_, d)| d.causality == Causality::Input)
        .map(|(i, _)| i)
        .collect()
}

/// Changed values for an input, inside its range, for [`initial_input_dependencies`]: across
/// the whole range of a bounded input (a threshold, a dead band or a saturation hides a
/// dependency at some values only), around the start value of an unbounded one.
fn probe_points(d: &Var) -> Vec<Value> {
    let lo = d.min.unwrap_or(f64::NEG_INFINITY);
    let hi = d.max.unwrap_or(f64::INFINITY);
    match d.start {
        Some(Start::Real(x)) => {
            let scale = d.nominal.unwrap_or(x.abs().max(1.0));
            let mut points: Vec<f64> = [0.03, 0.1, 0.21, 0.37, 0.6, 0.9, 1.7]
                .iter()
                .flat_map(|f| [x + f * scale, x - f * scale])
                .collect();
            if lo.is_finite() && hi.is_finite() {
                points.extend(
                    [0.02, 0.13, 0.25, 0.37, 0.5, 0.61, 0.75, 0.89, 0.98]
                        .map(|f| lo + f * (hi - lo)),
                );
            }
            points
                .into_iter()
                .filter(|y| y.is_finite())
                .map(|y| y.clamp(lo, hi))
                .filter(|y| *y != x)
                .map(Value::Real)
                .collect()
        }
        Some(Start::Integer(x)) => [x.saturating_add(1), x.saturating_sub(1)]
            .into_iter()
            .filter(|y| (lo..=hi).contains(&f64::from(*y)))
            .map(Value::Integer)
            .collect(),
        Some(Start::Boolean(x)) => vec![Value::Boolean(!x)],
        Some(Start::String(_)) | None => Vec::new(),
    }
}

/// For every variable (by value reference), the inputs (value references) whose value changes
/// it when the model initialises: found by running the model's own `instantiate` and
/// `initialize` (as the export layer does in initialisation mode) at the start values and again
/// with each input moved alone to a few other values in its range. This is what the
/// `InitialUnknowns` list as input dependencies; the C-API test of every FMU checks it at other
/// values. When the model cannot be initialised (without its resources, say), or refuses every
/// probe value of an input, that input counts as read by every initial unknown (the safe
/// superset).
pub fn initial_input_dependencies<M: Model>(
    resources: Option<&std::path::Path>,
) -> Vec<Vec<usize>> {
    let decls = <M::Var as VariableSet>::DECLS;
    let inputs = input_indices(decls);
    let conservative = vec![inputs.clone(); decls.len()];
    let start = Values::<M::Var>::start();
    let run = |model: &M, values: &Values<M::Var>| -> Option<Values<M::Var>> {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let mut events = Vec::new();
            let mut ctx = Ctx::new(resources, 0.0, &mut events);
            let mut m = model.clone();
            let mut v = values.clone();
            m.initialize(&mut v, &mut ctx).ok().map(|()| v)
        }))
        .ok()
        .flatten()
    };
    let model = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut events = Vec::new();
        M::instantiate(&start, &mut Ctx::new(resources, 0.0, &mut events)).ok()
    }))
    .ok()
    .flatten();
    let Some(model) = model else {
        return conservative;
    };
    let Some(base) = run(&model, &start) else {
        return conservative;
    };
    let mut deps = vec![Vec::new(); decls.len()];
    for &i in &inputs {
        let mut reads = vec![false; decls.len()];
        let mut tried = 0;
        for x in probe_points(&decls[i]) {
            let mut v = start.clone();
            if let Some(slot) = v.get_mut(i) {
                *slot = x;
            }
            if M::validate(&v).is_err() {
                continue;
            }
            // A value the model refuses to initialise with tells nothing: skipped.
            if let Some(after) = run(&model, &v) {
                tried += 1;
                for (k, r) in reads.iter_mut().enumerate() {
                    *r |= after.get(k) != base.get(k);
                }
            }
        }
        if tried == 0 {
            reads.iter_mut().for_each(|r| *r = true);
        }
        for (k, r) in reads.into_iter().enumerate() {
            if r {
                deps[k].push(i);
            }
        }
    }
    deps
}

/// The description with the given initial input dependencies (per value reference).
fn description_with(info: &crate::ModelInfo, decls: &[Var], init_inputs: &[Vec<usize>]) -> String {
    let de = &info.default_experiment;
    let co_simulation = El::new("CoSimulation")
        .attr("modelIdentifier", info.identifier)
        .attr("needsExecutionTool", "false")
        .attr("canHandleVariableCommunicationStepSize", "true")
        .attr("canInterpolateInputs", "false")
        .attr("maxOutputDerivativeOrder", "0")
        .attr("canBeInstantiatedOnlyOncePerProcess", "false")
        .attr("canNotUseMemoryManagementFunctions", "true")
        .attr("canGetAndSetFMUstate", "true")
        .attr("canSerializeFMUstate", "true");
    let units = El::container(
        "UnitDefinitions",
        units_used(decls).into_iter().map(unit_definition).collect(),
    );
    let log_categories = log_categories(|description| description.to_owned());
    let experiment = default_experiment(de);
    let mut variables = El::new("ModelVariables");
    for (vr, d) in decls.iter().enumerate() {
        variables = variables.child(scalar_variable(vr, d));
    }
    // ModelStructure indices are 1-based positions in ModelVariables.
    let outputs = El::container(
        "Outputs",
        decls
            .iter()
            .enumerate()
            .filter(|(_, d)| d.causality == Causality::Output)
            .map(|(i, d)| output_unknown(i, d, decls))
            .collect(),
    );
    let initial_unknowns = El::container(
        "InitialUnknowns",
        decls
            .iter()
            .enumerate()
            .filter(|(_, d)| is_initial_unknown(d))
            .map(|(i, d)| {
                let deps = initial_dependencies(d, decls, &init_inputs[i]);
                El::new("Unknown")
                    .attr("index", (i + 1).to_string())
                    .attr("dependencies", index_list(&deps))
            })
            .collect(),
    );
    let structure = El::new("ModelStructure")
        .opt_child(outputs)
        .opt_child(initial_unknowns);
    let root = root_element(info, decls, "2.0", "guid").attr("numberOfEventIndicators", "0");
    let parts = [Some(co_simulation), units, log_categories, Some(experiment)];
    document(&with_children(root, parts, variables, structure))
}

/// `<LogCategories>`, each category's description as `description` writes it.
fn log_categories(description: impl Fn(&str) -> String) -> Option<El> {
    El::container(
        "LogCategories",
        LOG_CATEGORIES
            .iter()
            .map(|(name, text)| {
                El::new("Category")
                    .attr("name", *name)
                    .attr("description", description(text))
            })
            .collect(),
    )
}

/// `<DefaultExperiment>`: the same in both versions (`tolerance` only when set).
fn default_experiment(de: &crate::model::DefaultExperiment) -> El {
    let mut experiment = El::new("DefaultExperiment")
        .attr("startTime", xs_double(de.start_time))
        .attr("stopTime", xs_double(de.stop_time));
    if de.tolerance > 0.0 {
        experiment = experiment.attr("tolerance", xs_double(de.tolerance));
    }
    experiment.attr("stepSize", xs_double(de.step_size))
}

/// The `fmiModelDescription` element with the attributes both versions write, in their order:
/// `fmiVersion`, `modelName`, the GUID or instantiation token as `token_attr`, `description`,
/// `generationTool`, `variableNamingConvention`.
fn root_element(
    info: &crate::ModelInfo,
    decls: &[Var],
    fmi_version: &'static str,
    token_attr: &'static str,
) -> El {
    let description = info
        .description
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    El::new("fmiModelDescription")
        .attr("fmiVersion", fmi_version)
        .attr("modelName", info.name)
        .attr(token_attr, vars::guid(info.identifier, decls))
        .opt_attr(
            "description",
            (!description.is_empty()).then_some(description),
        )
        .attr("generationTool", GENERATION_TOOL)
        .attr("variableNamingConvention", "structured")
}

/// The children of `fmiModelDescription` in the order of both schemas: the interface
/// (`CoSimulation`), units, log categories and the default experiment (each left out where
/// `None`), then `ModelVariables` and `ModelStructure`.
fn with_children(root: El, parts: [Option<El>; 4], variables: El, structure: El) -> El {
    parts
        .into_iter()
        .fold(root, El::opt_child)
        .child(variables)
        .child(structure)
}

// ---------------------------------------------------------------------------------------------
// documentation/index.html
// ---------------------------------------------------------------------------------------------

/// The `documentation/index.html` of a model: name, description, documentation paragraphs,
/// seed, GUID and a table of every variable.
pub fn documentation_html<M: Model>() -> String {
    documentation_from(&M::INFO, <M::Var as VariableSet>::DECLS)
}

/// [`documentation_html`] from the parts.
pub fn documentation_from(info: &crate::ModelInfo, decls: &[Var]) -> String {
    let e = escape_text;
    let mut h = String::new();
    let _ = writeln!(h, "<!DOCTYPE html>");
    let _ = writeln!(h, "<html lang=\"en\">");
    let _ = writeln!(h, "<head>");
    let _ = writeln!(h, "<meta charset=\"utf-8\">");
    let _ = writeln!(h, "<title>{}</title>", e(info.name));
    let _ = writeln!(
        h,
        "<style>body{{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em}}\
         table{{border-collapse:collapse}}th,td{{border:1px solid #bbb;padding:.2em .5em;text-align:left;vertical-align:top}}\
         th{{background:#eee}}code{{font-size:95%}}</style>"
    );
    let _ = writeln!(h, "</head>");
    let _ = writeln!(h, "<body>");
    let _ = writeln!(h, "<h1>{}</h1>", e(info.name));
    let description = info
        .description
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    if !description.is_empty() {
        let _ = writeln!(h, "<p>{}</p>", e(&description));
    }
    for paragraph in info.documentation.split("\n\n") {
        let text = paragraph.split_whitespace().collect::<Vec<_>>().join(" ");
        if !text.is_empty() {
            let _ = writeln!(h, "<p>{}</p>", e(&text));
        }
    }
    let _ = writeln!(h, "<table>");
    let _ = writeln!(
        h,
        "<tr><th>Model identifier</th><td><code>{}</code></td></tr>",
        e(info.identifier)
    );
    let seed = if info.seed.is_empty() {
        "(utility model)"
    } else {
        info.seed
    };
    let _ = writeln!(h, "<tr><th>Seed</th><td>{}</td></tr>", e(seed));
    let _ = writeln!(
        h,
        "<tr><th>GUID</th><td><code>{}</code></td></tr>",
        e(&vars::guid(info.identifier, decls))
    );
    let _ = writeln!(h, "<tr><th>FMI</th><td>2.0 Co-Simulation</td></tr>");
    let _ = writeln!(
        h,
        "<tr><th>Generated by</th><td>{}</td></tr>",
        e(GENERATION_TOOL)
    );
    let de = &info.default_experiment;
    let _ = writeln!(
        h,
        "<tr><th>Default experiment</th><td>{} s to {} s, step {} s</td></tr>",
        xs_double(de.start_time),
        xs_double(de.stop_time),
        xs_double(de.step_size)
    );
    let _ = writeln!(h, "</table>");
    let _ = writeln!(h, "<h2>Variables</h2>");
    let _ = writeln!(h, "<table>");
    let _ = writeln!(
        h,
        "<tr><th>#</th><th>Name</th><th>Causality</th><th>Variability</th><th>Type</th><th>Start</th>\
         <th>Unit</th><th>Min</th><th>Max</th><th>Description</th></tr>"
    );
    for (vr, d) in decls.iter().enumerate() {
        let opt = |x: Option<f64>| x.map(xs_double).unwrap_or_default();
        let _ = writeln!(
            h,
            "<tr><td>{vr}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td></tr>",
            e(d.name),
            causality_name(d.causality),
            variability_name(d.variability),
            kind_name(d.kind),
            e(&d.start.as_ref().map(start_text).unwrap_or_default()),
            e(d.unit.map(|u| u.name).unwrap_or("")),
            opt(d.min),
            opt(d.max),
            e(&d.description_text()),
        );
    }
    let _ = writeln!(h, "</table>");
    let units = units_used(decls);
    if !units.is_empty() {
        let _ = writeln!(h, "<h2>Units</h2>");
        let _ = writeln!(h, "<table>");
        let _ = writeln!(h, "<tr><th>Unit</th><th>Display units</th></tr>");
        for u in units {
            let display: Vec<String> = u
                .display
                .iter()
                .map(|d| {
                    if d.offset == 0.0 {
                        format!(
                            "{} = {} &#215; {}",
                            e(d.name),
                            xs_double(d.factor),
                            e(u.name)
                        )
                    } else {
                        format!(
                            "{} = {} &#215; {} + {}",
                            e(d.name),
                            xs_double(d.factor),
                            e(u.name),
                            xs_double(d.offset)
                        )
                    }
                })
                .collect();
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td></tr>",
                e(u.name),
                display.join("<br>")
            );
        }
        let _ = writeln!(h, "</table>");
    }
    let _ = writeln!(h, "</body>");
    let _ = writeln!(h, "</html>");
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units;
    use crate::{variables, Ctx, DefaultExperiment, ModelInfo, StepError, Values};
    use quick_xml::events::Event;
    use quick_xml::Reader;
    use serde::{Deserialize, Serialize};
    use std::collections::BTreeMap;

    variables! {
        /// Variables of the test model.
        #[allow(dead_code)]
        pub enum TV {
            /// Moving mass <& "quoted">.
            m = Var::real(200.0).parameter().unit(&units::KG).range(1.0, 1e5),
            /// Gain.
            k = Var::real(1e-5).tunable().unit(&units::ONE).nominal(1e-5),
            /// Orifice gain.
            kq = Var::real(0.1).parameter().unit(&units::ORIFICE_GAIN),
            /// Mode.
            mode = Var::integer(1).parameter().range(0.0, 3.0),
            /// Enable.
            enable = Var::boolean(true).parameter(),
            /// Label.
            label = Var::string("a<b").parameter(),
            /// Command.
            u = Var::real(0.0).input().unit(&units::V).range(-10.0, 10.0),
            /// Position.
            y = Var::REAL.output().unit(&units::M),
            /// Sampled output.
            ys = Var::REAL.output().discrete().unit(&units::M),
            /// Area, from the diameter.
            area = Var::REAL.calculated_parameter().unit(&units::M2),
            /// Pressure.
            p = Var::REAL.local().unit(&units::PA),
            /// Temperature.
            temp = Var::real(300.0).input().unit(&units::K),
        }
    }

    #[derive(Clone, Serialize, Deserialize)]
    struct TestModel;

    impl Model for TestModel {
        type Var = TV;
        const INFO: ModelInfo = ModelInfo {
            identifier: "test_model",
            name: "Test model",
            description: "A model for the describe tests",
            seed: "000",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 2.0,
                step_size: 1e-3,
                tolerance: 0.0,
            },
            state_version: 1,
            documentation: "First paragraph.\n\nSecond <b>paragraph</b>.",
        };
        fn instantiate(_: &Values<TV>, _: &mut Ctx<'_>) -> Result<Self, String> {
            Ok(TestModel)
        }
        fn initialize(&mut self, _: &mut Values<TV>, _: &mut Ctx<'_>) -> Result<(), String> {
            Ok(())
        }
        fn step(
            &mut self,
            _: &mut Values<TV>,
            _: f64,
            _: f64,
            _: &mut Ctx<'_>,
        ) -> Result<(), StepError> {
            Ok(())
        }
    }

    /// A parsed element: name, attributes, children.
    #[derive(Debug)]
    struct Node {
        name: String,
        attrs: BTreeMap<String, String>,
        children: Vec<Node>,
    }

    impl Node {
        fn all<'a>(&'a self, name: &str, out: &mut Vec<&'a Node>) {
            if self.name == name {
                out.push(self);
            }
            for c in &self.children {
                c.all(name, out);
            }
        }
        fn find(&self, name: &str) -> Vec<&Node> {
            let mut v = Vec::new();
            self.all(name, &mut v);
            v
        }
        fn walk<'a>(&'a self, out: &mut Vec<&'a Node>) {
            out.push(self);
            for c in &self.children {
                c.walk(out);
            }
        }
    }

    fn parse(xml: &str) -> Node {
        let mut reader = Reader::from_str(xml);
        let mut stack: Vec<Node> = vec![Node {
            name: "#doc".into(),
            attrs: BTreeMap::new(),
            children: vec![],
        }];
        let node = |e: &quick_xml::events::BytesStart| Node {
            name: String::from_utf8(e.name().as_ref().to_vec()).unwrap(),
            attrs: e
                .attributes()
                .map(|a| {
                    let a = a.unwrap();
                    (
                        String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                        a.unescape_value().unwrap().into_owned(),
                    )
                })
                .collect(),
            children: vec![],
        };
        loop {
            match reader.read_event().unwrap() {
                Event::Start(e) => stack.push(node(&e)),
                Event::Empty(e) => stack.last_mut().unwrap().children.push(node(&e)),
                Event::End(_) => {
                    let n = stack.pop().unwrap();
                    stack.last_mut().unwrap().children.push(n);
                }
                Event::Text(t) => {
                    assert!(t.unescape().unwrap().trim().is_empty(), "unexpected text")
                }
                Event::Eof => break,
                _ => {}
            }
        }
        assert_eq!(stack.len(), 1);
        let mut doc = stack.pop().unwrap();
        assert_eq!(doc.children.len(), 1);
        doc.children.pop().unwrap()
    }

    #[test]
    fn declaration_is_clean() {
        assert_eq!(
            declaration_problems(&TestModel::INFO, TV::DECLS),
            Vec::<String>::new()
        );
        check_declarations::<TestModel>().unwrap();
    }

    #[test]
    fn description_parses_with_the_right_content() {
        let xml = model_description::<TestModel>();
        let root = parse(&xml);
        assert_eq!(root.name, "fmiModelDescription");
        assert_eq!(root.attrs["fmiVersion"], "2.0");
        assert_eq!(root.attrs["guid"], model_guid::<TestModel>());
        assert_eq!(root.attrs["variableNamingConvention"], "structured");
        assert_eq!(root.attrs["numberOfEventIndicators"], "0");
        let order: Vec<&str> = root.children.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(
            order,
            [
                "CoSimulation",
                "UnitDefinitions",
                "LogCategories",
                "DefaultExperiment",
                "ModelVariables",
                "ModelStructure"
            ]
        );
        let cs = &root.children[0];
        assert_eq!(cs.attrs["modelIdentifier"], "test_model");
        for flag in [
            "canHandleVariableCommunicationStepSize",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
        ] {
            assert_eq!(cs.attrs[flag], "true");
        }
        assert_eq!(cs.attrs["canBeInstantiatedOnlyOncePerProcess"], "false");

        let vars = root.find("ScalarVariable");
        assert_eq!(vars.len(), TV::DECLS.len());
        for (i, (v, d)) in vars.iter().zip(TV::DECLS).enumerate() {
            assert_eq!(v.attrs["valueReference"], i.to_string());
            assert_eq!(v.attrs["name"], d.name);
            assert_eq!(v.children.len(), 1);
        }
        assert_eq!(vars[0].attrs["description"], "Moving mass <& \"quoted\">.");
        assert_eq!(vars[5].children[0].attrs["start"], "a<b");
        // Round trip of numbers.
        assert_eq!(
            vars[1].children[0].attrs["start"].parse::<f64>().unwrap(),
            1e-5
        );
        assert_eq!(vars[0].children[0].attrs["max"], "100000.0");
        assert_eq!(vars[3].children[0].attrs["max"], "3");
        // Outputs have no start and no initial attribute beyond "calculated".
        assert!(!vars[7].children[0].attrs.contains_key("start"));

        // Units: every used one, once; the sqrt(Pa) one without BaseUnit.
        let units = root.find("Unit");
        let names: Vec<&str> = units.iter().map(|u| u.attrs["name"].as_str()).collect();
        assert_eq!(
            names,
            ["kg", "1", "m3/(s.Pa0.5)", "V", "m", "m2", "Pa", "K"]
        );
        let pa = units.iter().find(|u| u.attrs["name"] == "Pa").unwrap();
        let base = &pa.children[0];
        assert_eq!(base.name, "BaseUnit");
        assert_eq!(
            base.attrs,
            [("kg", "1"), ("m", "-1"), ("s", "-2")]
                .iter()
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .collect()
        );
        assert_eq!(pa.find("DisplayUnit").len(), 2);
        let orifice = units
            .iter()
            .find(|u| u.attrs["name"] == "m3/(s.Pa0.5)")
            .unwrap();
        assert!(orifice.find("BaseUnit").is_empty());
        let kelvin = units.iter().find(|u| u.attrs["name"] == "K").unwrap();
        let degc = &kelvin.find("DisplayUnit")[0];
        assert_eq!(degc.attrs["offset"], "-273.15");
        assert!(!degc.attrs.contains_key("factor"));

        let cats: Vec<&str> = root
            .find("Category")
            .iter()
            .map(|c| c.attrs["name"].as_str())
            .collect();
        assert_eq!(cats, LOG_CATEGORIES.iter().map(|c| c.0).collect::<Vec<_>>());

        // ModelStructure: outputs y (8) and ys (9); initial unknowns y, ys and area (10).
        let outputs = &root.find("Outputs")[0];
        let idx: Vec<&str> = outputs
            .children
            .iter()
            .map(|u| u.attrs["index"].as_str())
            .collect();
        assert_eq!(idx, ["8", "9"]);
        assert!(outputs
            .children
            .iter()
            .all(|u| u.attrs["dependencies"].is_empty()));
        let iu = &root.find("InitialUnknowns")[0];
        let idx: Vec<&str> = iu
            .children
            .iter()
            .map(|u| u.attrs["index"].as_str())
            .collect();
        assert_eq!(idx, ["8", "9", "10"]);
        // The toy's initialisation reads no input: every initial unknown lists the six
        // parameters (m, k, kq, mode, enable, label), no input.
        assert!(iu
            .children
            .iter()
            .all(|u| u.attrs["dependencies"] == "1 2 3 4 5 6"));
        assert!(outputs
            .children
            .iter()
            .chain(&iu.children)
            .all(|u| !u.attrs.contains_key("dependenciesKind")));
    }

    variables! {
        /// A gain with one direct-feedthrough output and one sampled output.
        pub enum FV {
            /// Gain.
            g = Var::real(2.0).parameter().range(0.0, 10.0),
            /// Input a.
            a = Var::real(0.0).input().range(-1.0, 1.0),
            /// Input b.
            b = Var::real(0.0).input(),
            /// g a + b, direct feedthrough.
            y = Var::REAL.output()
                .depends_on(&[("b", DependencyKind::Constant), ("a", DependencyKind::Fixed)]),
            /// b at the last step; initialised from b.
            z = Var::REAL.output(),
            /// g at the start.
            w = Var::REAL.output(),
        }
    }

    #[derive(Clone, serde::Serialize, serde::Deserialize)]
    struct Feed;

    impl Model for Feed {
        type Var = FV;
        const INFO: ModelInfo = ModelInfo {
            identifier: "feed",
            ..TestModel::INFO
        };
        fn instantiate(_: &Values<FV>, _: &mut Ctx<'_>) -> Result<Self, String> {
            Ok(Feed)
        }
        fn initialize(&mut self, v: &mut Values<FV>, _: &mut Ctx<'_>) -> Result<(), String> {
            v.set_real(FV::y, v.real(FV::g) * v.real(FV::a) + v.real(FV::b));
            v.set_real(FV::z, v.real(FV::b));
            v.set_real(FV::w, v.real(FV::g));
            Ok(())
        }
        fn step(
            &mut self,
            v: &mut Values<FV>,
            _: f64,
            _: f64,
            _: &mut Ctx<'_>,
        ) -> Result<(), StepError> {
            v.set_real(FV::z, v.real(FV::b));
            Ok(())
        }
    }

    #[test]
    fn dependencies_follow_the_declaration_and_the_initialisation() {
        check_declarations::<Feed>().unwrap();
        let root = parse(&model_description::<Feed>());
        let attrs = |list: &str| -> Vec<(String, Option<String>)> {
            root.find(list)[0]
                .children
                .iter()
                .map(|u| {
                    (
                        u.attrs["dependencies"].clone(),
                        u.attrs.get("dependenciesKind").cloned(),
                    )
                })
                .collect()
        };
        // Outputs y (4), z (5), w (6): y lists a (2) and b (3) in index order, with their kinds.
        assert_eq!(
            attrs("Outputs"),
            [
                ("2 3".to_owned(), Some("fixed constant".to_owned())),
                (String::new(), None),
                (String::new(), None),
            ]
        );
        // In initialisation: y reads a and b, z reads b, w neither; all list the gain (1).
        assert_eq!(
            attrs("InitialUnknowns"),
            [
                ("1 2 3".to_owned(), None),
                ("1 3".to_owned(), None),
                ("1".to_owned(), None),
            ]
        );
        // Without the model's code, every input counts.
        let root = parse(&description_xml(&Feed::INFO, FV::DECLS));
        assert!(root.find("InitialUnknowns")[0]
            .children
            .iter()
            .all(|u| u.attrs["dependencies"] == "1 2 3"));
    }

    variables! {
        /// Dependency declarations that are wrong.
        #[allow(dead_code)]
        pub enum BadDeps {
            /// An input.
            a = Var::real(0.0).input(),
            /// A parameter.
            k = Var::real(0.0).parameter(),
            /// Depends on a parameter, an unknown name and twice on a.
            y = Var::REAL.output().depends_on(&[
                ("k", DependencyKind::Dependent),
                ("nope", DependencyKind::Dependent),
                ("a", DependencyKind::Dependent),
                ("a", DependencyKind::Dependent),
            ]),
            /// A parameter cannot declare dependencies.
            q = Var::real(0.0).parameter().depends_on(&[("a", DependencyKind::Dependent)]),
        }
    }

    #[test]
    fn wrong_dependency_declarations_are_reported() {
        let problems = declaration_problems(&TestModel::INFO, BadDeps::DECLS);
        for needle in [
            "\"k\", which is not an input",
            "\"nope\", which is not declared",
            "\"a\" twice",
            "only an output can declare input dependencies",
        ] {
            assert!(
                problems.iter().any(|p| p.contains(needle)),
                "{needle}: {problems:#?}"
            );
        }
    }

    #[test]
    fn no_empty_elements() {
        let xml = model_description::<TestModel>();
        let root = parse(&xml);
        let mut all = Vec::new();
        root.walk(&mut all);
        for n in all {
            // The dimensionless unit's <BaseUnit/> (all exponents zero) is the one element whose
            // meaning is its emptiness.
            if n.name == "BaseUnit" {
                continue;
            }
            assert!(
                !n.attrs.is_empty() || !n.children.is_empty(),
                "empty element <{}/>",
                n.name
            );
        }
        for container in [
            "Outputs",
            "InitialUnknowns",
            "UnitDefinitions",
            "LogCategories",
            "ModelVariables",
        ] {
            for n in root.find(container) {
                assert!(!n.children.is_empty(), "empty <{container}>");
            }
        }
    }

    variables! {
        /// Inputs and parameters only.
        #[allow(dead_code)]
        pub enum NoOutputs {
            /// A gain.
            k = Var::real(1.0).parameter(),
        }
    }

    #[test]
    fn model_structure_children_are_omitted_when_empty() {
        let xml = description_xml(&TestModel::INFO, NoOutputs::DECLS);
        let root = parse(&xml);
        assert!(root.find("Outputs").is_empty());
        assert!(root.find("InitialUnknowns").is_empty());
        assert!(root.find("UnitDefinitions").is_empty());
        assert_eq!(root.find("ModelStructure").len(), 1);
    }

    #[test]
    fn guid_follows_the_declaration() {
        let base = vars::guid("test_model", TV::DECLS);
        assert_eq!(base, vars::guid("test_model", TV::DECLS));
        assert_ne!(base, vars::guid("other_model", TV::DECLS));
        let mut changed = TV::DECLS.to_vec();
        changed[0] = changed[0].range(1.0, 1e6);
        assert_ne!(base, vars::guid("test_model", &changed));
        let mut changed = TV::DECLS.to_vec();
        changed[7] = changed[7].discrete();
        assert_ne!(base, vars::guid("test_model", &changed));
        let mut changed = TV::DECLS.to_vec();
        changed.swap(7, 8);
        assert_ne!(base, vars::guid("test_model", &changed));
        let xml = description_xml(&TestModel::INFO, &changed);
        assert!(xml.contains(&vars::guid("test_model", &changed)));
    }

    #[test]
    fn numbers_round_trip_and_are_xs_doubles() {
        for x in [
            0.0,
            -0.0,
            0.06,
            1e-5,
            1e21,
            5.0 * std::f64::consts::PI,
            f64::MIN_POSITIVE,
            f64::MAX,
            -1.5e-300,
        ] {
            let s = xs_double(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(!s.contains("inf") && !s.contains("NaN"), "{s}");
        }
        assert_eq!(xs_double(f64::INFINITY), "INF");
        assert_eq!(xs_double(f64::NEG_INFINITY), "-INF");
        assert_eq!(xs_double(f64::NAN), "NaN");
        assert_eq!(xs_int(3.0).as_deref(), Some("3"));
        assert_eq!(xs_int(3.5), None);
        assert_eq!(xs_int(1e12), None);
    }

    #[test]
    fn bad_declarations_are_reported() {
        let decls = [
            Var::real(0.0).parameter().discrete().named("a", ""),
            Var::integer(0).input().named("a", ""),
            Var {
                variability: Variability::Continuous,
                ..Var::boolean(false).input().named("b", "")
            },
            Var::real(5.0).parameter().range(0.0, 1.0).named("c", ""),
            Var::REAL.output().named("1x", ""),
            Var {
                start: Some(Start::Real(1.0)),
                ..Var::REAL.output().named("d", "")
            },
            Var {
                start: None,
                ..Var::real(0.0).input().named("e", "")
            },
            Var::real(0.0)
                .parameter()
                .min(f64::NEG_INFINITY)
                .named("f", ""),
            Var::integer(0).parameter().min(0.5).named("g", ""),
            Var::boolean(false)
                .parameter()
                .unit(&units::M)
                .named("h", ""),
            Var {
                initial: Some(Initial::Exact),
                ..Var::real(0.0).input().named("i", "")
            },
        ];
        let problems = declaration_problems(&TestModel::INFO, &decls);
        let has = |vr: usize, text: &str| {
            problems
                .iter()
                .any(|p| p.starts_with(&format!("variable {vr} ")) && p.contains(text))
        };
        assert!(
            has(0, "variability discrete is not allowed"),
            "{problems:#?}"
        );
        assert!(has(1, "declared twice"), "{problems:#?}");
        assert!(has(2, "cannot be continuous"), "{problems:#?}");
        assert!(has(3, "outside its valid range"), "{problems:#?}");
        assert!(has(4, "structured variable name"), "{problems:#?}");
        assert!(has(5, "must not have a start"), "{problems:#?}");
        assert!(has(6, "start value is required"), "{problems:#?}");
        assert!(has(7, "must be finite"), "{problems:#?}");
        assert!(has(8, "not a 32-bit integer"), "{problems:#?}");
        assert!(has(9, "has no unit"), "{problems:#?}");
        assert!(has(10, "initial=exact is not allowed"), "{problems:#?}");
        // The writer still produces well-formed XML for a broken declaration.
        let root = parse(&description_xml(&TestModel::INFO, &decls));
        assert_eq!(root.find("ScalarVariable").len(), decls.len());
    }

    #[test]
    fn structured_names() {
        for ok in ["y", "p_load", "a.b", "x[1]", "a[1,2].b", "_x"] {
            assert!(is_structured_name(ok), "{ok}");
        }
        for bad in ["", "1x", "a..b", "x[]", "x[a]", "r#type", "a b", "der(x)"] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }

    #[test]
    fn escaping_keeps_the_document_well_formed() {
        assert_eq!(escape_attr("a\n\"b\"\u{1}"), "a&#10;&quot;b&quot;\u{FFFD}");
        assert_eq!(escape_text("<a & b>"), "&lt;a &amp; b&gt;");
    }

    #[test]
    fn documentation_has_the_table() {
        let html = documentation_html::<TestModel>();
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("<h1>Test model</h1>"));
        assert!(html.contains(&model_guid::<TestModel>()));
        assert!(html.contains("Second &lt;b&gt;paragraph&lt;/b&gt;."));
        assert!(html.contains("Moving mass &lt;&amp; &quot;quoted&quot;&gt;."));
        assert_eq!(html.matches("<tr><td>").count(), TV::DECLS.len() + 8);
        assert!(html.contains("<td>000</td>"));
    }
}
