//! The one declaration of a model's variables.
//!
//! A model writes its variables once, with [`variables!`](crate::variables):
//!
//! ```
//! use fmu_core::{variables, units, Var};
//! variables! {
//!     /// Variables of a toy model.
//!     pub enum V {
//!         /// Mass of the load.
//!         m = Var::real(200.0).parameter().unit(&units::KG).range(1.0, 1e5),
//!         /// Position of the load.
//!         y = Var::REAL.output().unit(&units::M),
//!     }
//! }
//! assert_eq!(<V as fmu_core::VariableSet>::DECLS[1].name, "y");
//! ```
//!
//! From it come the value references (the enum discriminants), the get/set dispatch of the export
//! layer, `modelDescription.xml`, `documentation/index.html` and the GUID.

use crate::units::Unit;
use serde::{Deserialize, Serialize};
use std::marker::PhantomData;

/// FMI 2.0 `causality`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the master, not computed by the model.
    Parameter,
    /// Computed from parameters at initialisation.
    CalculatedParameter,
    /// Set by the master at communication points.
    Input,
    /// Computed by the model, for the master.
    Output,
    /// Computed by the model, readable for diagnosis.
    Local,
    /// The independent variable (time); not used by these models.
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only when the master sets it between steps.
    Tunable,
    /// Changes only at communication points.
    Discrete,
    /// May change at any time.
    Continuous,
}

/// FMI 2.0 `initial`: how the value at initialisation is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess the model may change.
    Approx,
    /// The model computes it; there is no start value.
    Calculated,
}

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String` (UTF-8 here).
    String,
}

/// How an input enters an output that depends on it (FMI 2.0 `dependenciesKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// Any dependence (no particular structure).
    Dependent,
    /// Linear with a constant factor.
    Constant,
    /// Linear with a factor that depends only on fixed parameters.
    Fixed,
    /// Linear with a factor that depends on tunable parameters.
    Tunable,
    /// Linear with a factor that changes only at communication points.
    Discrete,
}

impl DependencyKind {
    /// The attribute value in `modelDescription.xml`.
    pub fn xml(self) -> &'static str {
        match self {
            DependencyKind::Dependent => "dependent",
            DependencyKind::Constant => "constant",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Tunable => "tunable",
            DependencyKind::Discrete => "discrete",
        }
    }
}

/// A start value, typed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Of a Real variable.
    Real(f64),
    /// Of an Integer variable.
    Integer(i32),
    /// Of a Boolean variable.
    Boolean(bool),
    /// Of a String variable.
    String(&'static str),
}

/// One variable's declaration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Var {
    /// The variable's name (the identifier in [`variables!`](crate::variables)).
    pub name: &'static str,
    /// Its description (the doc comment in [`variables!`](crate::variables)).
    pub description: &'static str,
    /// Its base type.
    pub kind: Kind,
    /// FMI 2.0 causality.
    pub causality: Causality,
    /// FMI 2.0 variability.
    pub variability: Variability,
    /// `None` means the attribute is omitted (the standard's default applies).
    pub initial: Option<Initial>,
    /// The start value; `None` for calculated variables, which have no start attribute.
    pub start: Option<Start>,
    /// Its unit (Real variables).
    pub unit: Option<&'static Unit>,
    /// Smallest valid value; a set below it is refused.
    pub min: Option<f64>,
    /// Largest valid value; a set above it is refused.
    pub max: Option<f64>,
    /// Nominal magnitude, for hosts that scale.
    pub nominal: Option<f64>,
    /// For an output: the inputs (by name) it depends on at a communication point, i.e.
    /// without a step in between (direct feedthrough), each with how it enters. Empty, the
    /// default, means the output changes only in `fmi2DoStep` (and in initialisation, from the
    /// parameters): sampled controllers and integrating plants.
    pub depends_on: &'static [(&'static str, DependencyKind)],
}

impl Var {
    const fn new(kind: Kind, start: Start) -> Var {
        Var {
            name: "",
            description: "",
            kind,
            causality: Causality::Local,
            variability: if matches!(kind, Kind::Real) {
                Variability::Continuous
            } else {
                Variability::Discrete
            },
            initial: None,
            start: Some(start),
            unit: None,
            min: None,
            max: None,
            nominal: None,
            depends_on: &[],
        }
    }
    /// A Real variable without a start value, for outputs, locals and calculated parameters:
    /// FMI 2.0 gives a calculated variable (`initial="calculated"`) no start attribute.
    pub const REAL: Var = Var::unset(Kind::Real);
    /// An Integer variable without a start value (see [`Var::REAL`]).
    pub const INTEGER: Var = Var::unset(Kind::Integer);
    /// A Boolean variable without a start value (see [`Var::REAL`]).
    pub const BOOLEAN: Var = Var::unset(Kind::Boolean);
    /// A String variable without a start value (see [`Var::REAL`]).
    pub const STRING: Var = Var::unset(Kind::String);

    const fn unset(kind: Kind) -> Var {
        Var {
            start: None,
            ..Var::new(kind, Start::Integer(0))
        }
    }

    /// Refuses a start value where FMI 2.0 allows none. The builders are `const`, and the
    /// declarations of [`variables!`](crate::variables) are a constant, so a violation is a
    /// compile-time error in the model's declaration.
    const fn no_start(self) {
        if self.start.is_some() {
            panic!(
                "a calculated variable (output, local or calculated parameter) has no start \
                 value in FMI 2.0: declare it from Var::REAL, Var::INTEGER, Var::BOOLEAN or \
                 Var::STRING, not Var::real(x)"
            );
        }
    }

    /// Requires the start value that FMI 2.0 requires of parameters and inputs.
    const fn needs_start(self) {
        if self.start.is_none() {
            panic!(
                "a parameter or input needs a start value: declare it from Var::real(x), \
                 Var::integer(n), Var::boolean(b) or Var::string(s)"
            );
        }
    }

    /// A Real variable with the given start value (a local until a causality is chosen).
    pub const fn real(start: f64) -> Var {
        Var::new(Kind::Real, Start::Real(start))
    }
    /// An Integer variable with the given start value.
    pub const fn integer(start: i32) -> Var {
        Var::new(Kind::Integer, Start::Integer(start))
    }
    /// A Boolean variable with the given start value.
    pub const fn boolean(start: bool) -> Var {
        Var::new(Kind::Boolean, Start::Boolean(start))
    }
    /// A String variable with the given start value.
    pub const fn string(start: &'static str) -> Var {
        Var::new(Kind::String, Start::String(start))
    }
    /// A fixed parameter: set before initialisation ends, never after.
    pub const fn parameter(self) -> Var {
        self.needs_start();
        Var {
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            ..self
        }
    }
    /// A tunable parameter: may also be set between communication steps.
    pub const fn tunable(self) -> Var {
        self.needs_start();
        Var {
            causality: Causality::Parameter,
            variability: Variability::Tunable,
            initial: Some(Initial::Exact),
            ..self
        }
    }
    /// An input; its start value is used until the master sets it.
    pub const fn input(self) -> Var {
        self.needs_start();
        Var {
            causality: Causality::Input,
            initial: None,
            ..self
        }
    }
    /// An output, calculated by the model: declared without a start value
    /// (`Var::REAL.output()`); a start is refused.
    pub const fn output(self) -> Var {
        self.no_start();
        Var {
            causality: Causality::Output,
            initial: Some(Initial::Calculated),
            start: None,
            ..self
        }
    }
    /// A local variable calculated by the model, readable for diagnosis: declared without a
    /// start value (`Var::REAL.local()`); a start is refused.
    pub const fn local(self) -> Var {
        self.no_start();
        Var {
            causality: Causality::Local,
            initial: Some(Initial::Calculated),
            start: None,
            ..self
        }
    }
    /// A parameter calculated from other parameters at initialisation: declared without a
    /// start value (`Var::REAL.calculated_parameter()`); a start is refused.
    pub const fn calculated_parameter(self) -> Var {
        self.no_start();
        Var {
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Calculated),
            start: None,
            ..self
        }
    }
    /// Mark the variable as changing only at communication points (sampled outputs).
    pub const fn discrete(self) -> Var {
        Var {
            variability: Variability::Discrete,
            ..self
        }
    }
    /// The unit of a Real variable.
    pub const fn unit(self, unit: &'static Unit) -> Var {
        Var {
            unit: Some(unit),
            ..self
        }
    }
    /// The smallest valid value.
    pub const fn min(self, min: f64) -> Var {
        Var {
            min: Some(min),
            ..self
        }
    }
    /// The largest valid value.
    pub const fn max(self, max: f64) -> Var {
        Var {
            max: Some(max),
            ..self
        }
    }
    /// Declared valid range, inclusive; setting a value outside it is rejected.
    pub const fn range(self, min: f64, max: f64) -> Var {
        Var {
            min: Some(min),
            max: Some(max),
            ..self
        }
    }
    /// The nominal magnitude.
    pub const fn nominal(self, nominal: f64) -> Var {
        Var {
            nominal: Some(nominal),
            ..self
        }
    }
    /// Declares an output as direct feedthrough of the given inputs: after the master sets one of
    /// them, the export layer has the model recompute its outputs
    /// ([`Model::feedthrough`](crate::Model::feedthrough)) before they are read, without a step.
    pub const fn depends_on(self, inputs: &'static [(&'static str, DependencyKind)]) -> Var {
        Var {
            depends_on: inputs,
            ..self
        }
    }
    #[doc(hidden)]
    pub const fn named(self, name: &'static str, description: &'static str) -> Var {
        Var {
            name,
            description,
            ..self
        }
    }

    /// The description with the doc-comment leading spaces folded.
    pub fn description_text(&self) -> String {
        self.description
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// Whether the master may set this variable in the given phase.
    pub fn settable(&self, phase: Phase) -> bool {
        match (self.causality, self.variability, phase) {
            (Causality::Input, _, _) => true,
            (Causality::Parameter, Variability::Fixed, Phase::BeforeInit | Phase::Init) => true,
            (Causality::Parameter, Variability::Tunable, _) => true,
            (Causality::Local | Causality::Output, _, Phase::BeforeInit | Phase::Init) => {
                // Only variables with initial="exact"/"approx" may be set before/in
                // initialisation; calculated ones never.
                matches!(self.initial, Some(Initial::Exact | Initial::Approx))
            }
            _ => false,
        }
    }

    /// Checks a real value against this declaration (finite, within min/max).
    pub fn check_real(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!(
                "{} = {value}: the value must be finite{}",
                self.name,
                self.range_text()
            ));
        }
        if self.min.is_some_and(|m| value < m) || self.max.is_some_and(|m| value > m) {
            return Err(format!(
                "{} = {value} is outside its valid range{}",
                self.name,
                self.range_text()
            ));
        }
        Ok(())
    }

    /// Checks a real value the master sets (`fmi2SetReal`). An input outside its declared range
    /// is clamped to the range, like a spool at its stop: `Ok` with the clamped value and a
    /// warning text. A non-finite value stays an error, and every other causality (parameters
    /// above all) keeps the strict check of [`Var::check_real`].
    pub fn accept_real(&self, value: f64) -> Result<Accepted, String> {
        if self.causality != Causality::Input || !value.is_finite() {
            return self.check_real(value).map(|()| Accepted::Exact(value));
        }
        let lo = self.min.unwrap_or(f64::NEG_INFINITY);
        let hi = self.max.unwrap_or(f64::INFINITY);
        if (lo..=hi).contains(&value) {
            return Ok(Accepted::Exact(value));
        }
        let clamped = value.clamp(lo, hi);
        Ok(Accepted::Clamped {
            value: clamped,
            warning: format!(
                "input {} = {value} is outside its range{}: clamped to {clamped} (reported once \
                 per input and instance)",
                self.name,
                self.range_text()
            ),
        })
    }

    /// Checks an integer value against this declaration's min/max.
    pub fn check_integer(&self, value: i32) -> Result<(), String> {
        let v = f64::from(value);
        if self.min.is_some_and(|m| v < m) || self.max.is_some_and(|m| v > m) {
            return Err(format!(
                "{} = {value} is outside its valid range{}",
                self.name,
                self.range_text()
            ));
        }
        Ok(())
    }

    fn range_text(&self) -> String {
        let unit = self
            .unit
            .map(|u| format!(" {}", u.name))
            .unwrap_or_default();
        match (self.min, self.max) {
            (Some(a), Some(b)) => format!(" [{a}, {b}]{unit}"),
            (Some(a), None) => format!(" [{a}, inf){unit}"),
            (None, Some(b)) => format!(" (-inf, {b}]{unit}"),
            (None, None) => String::new(),
        }
    }
}

/// A real value accepted by [`Var::accept_real`].
#[derive(Debug, Clone, PartialEq)]
pub enum Accepted {
    /// Within the range: stored as given.
    Exact(f64),
    /// An input past its range edge: stored clamped, with a warning for the host.
    Clamped {
        /// The value clamped to the declared range.
        value: f64,
        /// The message for the host's logger (the value given and the range).
        warning: String,
    },
}

impl Accepted {
    /// The value to store.
    pub fn value(&self) -> f64 {
        match self {
            Accepted::Exact(x) | Accepted::Clamped { value: x, .. } => *x,
        }
    }
}

/// When a set call happens, for [`Var::settable`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated, before `fmi2EnterInitializationMode`.
    BeforeInit,
    /// Initialisation mode.
    Init,
    /// Step complete (between communication steps).
    Run,
}

/// A model's variable set: implemented by the enum that [`variables!`](crate::variables) writes.
pub trait VariableSet: Copy + 'static {
    /// The declarations, in value-reference order.
    const DECLS: &'static [Var];
    /// The value reference (index into [`Self::DECLS`]).
    fn index(self) -> usize;
}

/// Declares a model's variables once; see the [module documentation](crate::vars).
///
/// Each entry is `name = <Var builder>`, preceded by doc comments that become the variable's
/// description. The value reference is the entry's position.
#[macro_export]
macro_rules! variables {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $(
                $(#[doc = $doc:literal])*
                $var:ident = $decl:expr
            ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[allow(non_camel_case_types)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[repr(u32)]
        $vis enum $name {
            $(
                $(#[doc = $doc])*
                $var
            ),*
        }
        impl $crate::VariableSet for $name {
            const DECLS: &'static [$crate::Var] = &[
                $( ($decl).named(stringify!($var), concat!($($doc, "\n"),*)) ),*
            ];
            fn index(self) -> usize {
                self as usize
            }
        }
    };
}

/// One stored value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    /// A Real value.
    Real(f64),
    /// An Integer value.
    Integer(i32),
    /// A Boolean value.
    Boolean(bool),
    /// A String value.
    String(String),
}

impl Value {
    /// The value a declaration starts with (zero/false/empty for calculated variables).
    pub fn initial(var: &Var) -> Value {
        match (var.kind, var.start) {
            (_, Some(Start::Real(x))) => Value::Real(x),
            (_, Some(Start::Integer(x))) => Value::Integer(x),
            (_, Some(Start::Boolean(x))) => Value::Boolean(x),
            (_, Some(Start::String(x))) => Value::String(x.to_owned()),
            (Kind::Real, None) => Value::Real(0.0),
            (Kind::Integer, None) => Value::Integer(0),
            (Kind::Boolean, None) => Value::Boolean(false),
            (Kind::String, None) => Value::String(String::new()),
        }
    }
}

/// The values of all of a model's variables, indexed by value reference.
///
/// Models read parameters and inputs and write outputs through the typed accessors; the export
/// layer reads and writes it for `fmi2Get*`/`fmi2Set*`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Values<V: VariableSet> {
    data: Vec<Value>,
    #[serde(skip)]
    _v: PhantomData<fn() -> V>,
}

impl<V: VariableSet> Default for Values<V> {
    fn default() -> Self {
        Self::start()
    }
}

impl<V: VariableSet> Values<V> {
    /// Every variable at its declared start value.
    pub fn start() -> Self {
        Values {
            data: V::DECLS.iter().map(Value::initial).collect(),
            _v: PhantomData,
        }
    }
    /// True when the shape (count and kinds) matches the declaration, e.g. after deserialising.
    pub fn matches_declaration(&self) -> bool {
        self.data.len() == V::DECLS.len()
            && self.data.iter().zip(V::DECLS).all(|(v, d)| {
                matches!(
                    (v, d.kind),
                    (Value::Real(_), Kind::Real)
                        | (Value::Integer(_), Kind::Integer)
                        | (Value::Boolean(_), Kind::Boolean)
                        | (Value::String(_), Kind::String)
                )
            })
    }
    /// A Real variable's value. A variable of another kind reads as NaN (a declaration error
    /// that the layer's tests of every model catch).
    pub fn real(&self, v: V) -> f64 {
        match &self.data[v.index()] {
            Value::Real(x) => *x,
            _ => f64::NAN,
        }
    }
    /// Writes a Real variable (ignored for a variable of another kind).
    pub fn set_real(&mut self, v: V, x: f64) {
        if let Value::Real(slot) = &mut self.data[v.index()] {
            *slot = x;
        }
    }
    /// An Integer variable's value (0 for a variable of another kind).
    pub fn integer(&self, v: V) -> i32 {
        match &self.data[v.index()] {
            Value::Integer(x) => *x,
            _ => 0,
        }
    }
    /// Writes an Integer variable (ignored for a variable of another kind).
    pub fn set_integer(&mut self, v: V, x: i32) {
        if let Value::Integer(slot) = &mut self.data[v.index()] {
            *slot = x;
        }
    }
    /// A Boolean variable's value (false for a variable of another kind).
    pub fn boolean(&self, v: V) -> bool {
        matches!(&self.data[v.index()], Value::Boolean(true))
    }
    /// Writes a Boolean variable (ignored for a variable of another kind).
    pub fn set_boolean(&mut self, v: V, x: bool) {
        if let Value::Boolean(slot) = &mut self.data[v.index()] {
            *slot = x;
        }
    }
    /// A String variable's value ("" for a variable of another kind).
    pub fn string(&self, v: V) -> &str {
        match &self.data[v.index()] {
            Value::String(x) => x,
            _ => "",
        }
    }
    /// Writes a String variable (ignored for a variable of another kind).
    pub fn set_string(&mut self, v: V, x: &str) {
        if let Value::String(slot) = &mut self.data[v.index()] {
            x.clone_into(slot);
        }
    }
    /// Raw access by value reference, for the export layer.
    pub fn get(&self, vr: usize) -> Option<&Value> {
        self.data.get(vr)
    }
    /// Raw mutable access by value reference, for the export layer.
    pub fn get_mut(&mut self, vr: usize) -> Option<&mut Value> {
        self.data.get_mut(vr)
    }
}

/// A canonical text of the declaration: the input of the GUID and of the state-format hash.
pub fn canonical_declaration(identifier: &str, decls: &[Var]) -> String {
    let mut s = format!("model {identifier}\n");
    for (vr, d) in decls.iter().enumerate() {
        s.push_str(&format!(
            "{vr} {} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
            d.name,
            d.kind,
            d.causality,
            d.variability,
            d.initial,
            d.start,
            d.unit.map(|u| u.name),
            d.min,
            d.max,
            d.nominal
        ));
        // Written only when declared, so that the GUIDs of models without direct feedthrough
        // stay as they were.
        if !d.depends_on.is_empty() {
            s.push_str(&format!(" depends_on {:?}", d.depends_on));
        }
        s.push('\n');
    }
    s
}

/// The model's GUID: a SHA-256 hash of the declaration, written as a braced UUID, so that it
/// changes whenever a variable does.
pub fn guid(identifier: &str, decls: &[Var]) -> String {
    use sha2::{Digest, Sha256};
    let h = Sha256::digest(canonical_declaration(identifier, decls).as_bytes());
    let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::hint::black_box;

    /// FMI 2.0 gives calculated variables no start: the builder refuses one (a compile-time
    /// error in a `variables!` declaration, a panic when built at run time as here).
    #[test]
    #[should_panic(expected = "has no start value in FMI 2.0")]
    fn an_output_with_a_start_is_refused() {
        let _ = black_box(Var::real(7e8)).output();
    }

    #[test]
    #[should_panic(expected = "has no start value in FMI 2.0")]
    fn a_local_with_a_start_is_refused() {
        let _ = black_box(Var::integer(3)).local();
    }

    #[test]
    #[should_panic(expected = "has no start value in FMI 2.0")]
    fn a_calculated_parameter_with_a_start_is_refused() {
        let _ = black_box(Var::real(1.0)).calculated_parameter();
    }

    #[test]
    #[should_panic(expected = "needs a start value")]
    fn a_parameter_without_a_start_is_refused() {
        let _ = black_box(Var::REAL).parameter();
    }

    #[test]
    #[should_panic(expected = "needs a start value")]
    fn an_input_without_a_start_is_refused() {
        let _ = black_box(Var::BOOLEAN).input();
    }

    #[test]
    fn what_fmi_allows_is_built() {
        let y = Var::REAL.output();
        assert_eq!((y.start, y.initial), (None, Some(Initial::Calculated)));
        let n = Var::INTEGER.local().discrete();
        assert_eq!((n.kind, n.start), (Kind::Integer, None));
        let s = Var::STRING.output();
        assert_eq!((s.kind, s.start), (Kind::String, None));
        let p = Var::real(2.0).tunable();
        assert_eq!(p.start, Some(Start::Real(2.0)));
        let u = Var::boolean(true).input();
        assert_eq!(u.start, Some(Start::Boolean(true)));
    }
}
