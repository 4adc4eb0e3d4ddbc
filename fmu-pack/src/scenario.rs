//! What a scenario is, its validation against the model declarations, and its JSON sidecar.
//!
//! A scenario is a small closed loop of FMUs: named components (each an instance of a
//! registered model, with typed parameter values), connections from outputs to inputs, a time
//! grid, the order in which the harness steps the components, the tracked axes, and the
//! acceptance bands on metrics of those axes. Scenarios are written in Rust with the builder
//! methods of [`Scenario`] (see [`crate::scenarios`]) and [`Scenario::validate`]d against the
//! registry before anything is written, so a renamed variable or a wrong causality is a build
//! error, not a silent zero in a simulation.

use crate::expect::{Expect, Expectations, Side};
use crate::registry::{self, kind_name, Entry};
use crate::{Error, Result};
use fmu_core::{Causality, Kind, Var};
use serde::Serialize;
use serde_json::Value as Json;
use std::collections::BTreeMap;

/// A typed parameter value.
#[derive(Debug, Clone, PartialEq)]
pub enum Param {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Param {
    pub fn kind(&self) -> Kind {
        match self {
            Param::Real(_) => Kind::Real,
            Param::Integer(_) => Kind::Integer,
            Param::Boolean(_) => Kind::Boolean,
            Param::String(_) => Kind::String,
        }
    }
    /// The value in the sidecar: a JSON number (float for Real, integer for Integer), bool or
    /// string.
    pub fn to_json(&self) -> Json {
        match self {
            Param::Real(x) => Json::from(*x),
            Param::Integer(x) => Json::from(*x),
            Param::Boolean(x) => Json::from(*x),
            Param::String(x) => Json::from(x.as_str()),
        }
    }
}

/// A Real parameter value.
pub fn real(x: f64) -> Param {
    Param::Real(x)
}
/// An Integer parameter value.
pub fn integer(x: i32) -> Param {
    Param::Integer(x)
}
/// A Boolean parameter value.
pub fn boolean(x: bool) -> Param {
    Param::Boolean(x)
}
/// A String parameter value.
pub fn string(x: &str) -> Param {
    Param::String(x.to_owned())
}

/// One instance of a registered model.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name, used in `"component.variable"` references.
    pub name: String,
    /// The model identifier.
    pub model: String,
    /// Parameter values, in the order given.
    pub parameters: Vec<(String, Param)>,
}

/// `from` (an output, `"component.variable"`) feeds `to` (an input).
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: String,
    pub to: String,
}

/// A barrier of an axis: a signal (`"component.variable"`) or a constant.
#[derive(Debug, Clone, PartialEq)]
pub enum Bound {
    Signal(String),
    Constant(f64),
}

/// One tracked axis: the reference and measured signals, both `"component.variable"`.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub name: String,
    pub reference: String,
    pub measured: String,
    /// Unit of both signals (checked against their declarations).
    pub unit: String,
    /// Lower/upper barriers for the `barrier_violations` metric.
    pub lower: Option<Bound>,
    pub upper: Option<Bound>,
    /// Time window `[from, to]` (s) the axis's metrics are computed over; `None`: the whole
    /// run. A windowed axis is a second view of signals another axis shows whole.
    pub window: Option<(f64, f64)>,
    /// Signals plotted under the axis's tracking (`component.variable`, Real, computed by the
    /// model): its control input and what the paper's figures show beside it (a compensation,
    /// an estimate). Empty: the controller's `u`, when it has one.
    pub plot: Vec<String>,
    /// The actuator commands behind the axis (`component.variable`, Real, computed by the
    /// model; plotted too): the `command_variation` and `command_reversals` metrics (valve
    /// activity) are computed over them. Empty: those metrics are not computed.
    pub commands: Vec<String>,
    /// Dead band of a direction reversal of the commands, in their unit (`None`:
    /// [`crate::metrics::REVERSAL_DEADBAND`], 1 % of the range of a command in [-1, 1]).
    pub command_deadband: Option<f64>,
}

/// The metrics a band can limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    MaxAbsError,
    MeanAbsError,
    /// max e − min e: the spread of the signed error (seed 000's "error extremum").
    ErrorRange,
    /// Eq. (40) of seed 002 literally: the signed error about the mean |e|.
    StdError,
    /// The spread of |e| about its mean: what seed 002's tables report as sigma.
    StdAbsError,
    Rmse,
    /// RMSE over the RMS of the reference: how closely an estimate follows what it estimates.
    RelativeRmse,
    Overshoot,
    SettlingTime,
    BarrierViolations,
    /// Total variation of the axis's commands per second: max over its commands of
    /// sum |u_i - u_(i-1)| / duration (1/s; full stroke = 2 for a command in [-1, 1]).
    CommandVariation,
    /// Direction reversals of the axis's commands per second: max over its commands of the
    /// number of turning points beyond a dead band, divided by the duration (1/s; see
    /// python/excavator_fmu/metrics.py).
    CommandReversals,
}

impl Metric {
    pub const ALL: [Metric; 12] = [
        Metric::MaxAbsError,
        Metric::MeanAbsError,
        Metric::ErrorRange,
        Metric::StdError,
        Metric::StdAbsError,
        Metric::Rmse,
        Metric::RelativeRmse,
        Metric::Overshoot,
        Metric::SettlingTime,
        Metric::BarrierViolations,
        Metric::CommandVariation,
        Metric::CommandReversals,
    ];
    /// The name in the sidecar.
    pub fn name(self) -> &'static str {
        match self {
            Metric::MaxAbsError => "max_abs_error",
            Metric::MeanAbsError => "mean_abs_error",
            Metric::ErrorRange => "error_range",
            Metric::StdError => "std_error",
            Metric::StdAbsError => "std_abs_error",
            Metric::Rmse => "rmse",
            Metric::RelativeRmse => "relative_rmse",
            Metric::Overshoot => "overshoot",
            Metric::SettlingTime => "settling_time",
            Metric::BarrierViolations => "barrier_violations",
            Metric::CommandVariation => "command_variation",
            Metric::CommandReversals => "command_reversals",
        }
    }
}

/// The limit of a band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Limit {
    /// metric <= max
    Max(f64),
    /// metric >= min
    Min(f64),
    /// lo <= metric <= hi
    Range(f64, f64),
}

/// An acceptance band on one metric of one axis, with where the number comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    pub metric: Metric,
    pub axis: String,
    pub limit: Limit,
    pub source: String,
    /// The paper's own figure for this metric, when the band is the paper's: the report shows
    /// ours over it, and flags a figure far better than the paper's (an ideal plant).
    pub paper: Option<f64>,
    /// What the check is known to do when it misses (see [`crate::expect`]).
    pub expect: Expectations,
}

impl Band {
    /// Whether a figure `value` misses this band on `side`.
    pub fn misses(&self, side: Side, value: f64) -> bool {
        match (self.limit, side) {
            (Limit::Max(x), Side::Above) | (Limit::Range(_, x), Side::Above) => value > x,
            (Limit::Min(x), Side::Below) | (Limit::Range(x, _), Side::Below) => value < x,
            _ => false,
        }
    }
}

/// A scenario. Build one with [`Scenario::new`] and the builder methods.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// File stem of `dist/<id>.ssp` and `dist/<id>.json`.
    pub id: String,
    /// The seed paper ("002", ...).
    pub seed: String,
    /// Component name of the plant.
    pub plant: String,
    /// Component name of the controller.
    pub controller: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    /// The order in which the harness steps the components within one communication step.
    pub coupling_order: Vec<String>,
    pub axes: Vec<Axis>,
    pub bands: Vec<Band>,
    pub notes: String,
    /// (component, parameter, value) that a Jacobi master (every component steps on the
    /// outputs of the previous communication point, as libcosim does) sets instead of the SSP's
    /// values, e.g. a controller's knowledge of the extra loop delay. The SSP's values are for
    /// the Gauss-Seidel order of `coupling_order`.
    pub jacobi_parameters: Vec<(String, String, Param)>,
    /// Signals whose value at the stop time is reported (e.g. the pump energy), as
    /// (name, `component.variable`, unit).
    pub totals: Vec<(String, String, String)>,
    /// Expectations given for a band the scenario does not have (`axis.metric`): problems.
    orphan_expectations: Vec<String>,
}

impl Scenario {
    pub fn new(id: &str, seed: &str) -> Scenario {
        Scenario {
            id: id.to_owned(),
            seed: seed.to_owned(),
            plant: String::new(),
            controller: String::new(),
            components: Vec::new(),
            connections: Vec::new(),
            start_time: 0.0,
            stop_time: 0.0,
            step: 0.0,
            coupling_order: Vec::new(),
            axes: Vec::new(),
            bands: Vec::new(),
            notes: String::new(),
            jacobi_parameters: Vec::new(),
            totals: Vec::new(),
            orphan_expectations: Vec::new(),
        }
    }
    /// Adds a component `name`, an instance of model `model`, with parameter values.
    pub fn component<'a>(
        mut self,
        name: &str,
        model: &str,
        parameters: impl IntoIterator<Item = (&'a str, Param)>,
    ) -> Scenario {
        self.components.push(Component {
            name: name.to_owned(),
            model: model.to_owned(),
            parameters: parameters
                .into_iter()
                .map(|(k, v)| (k.to_owned(), v))
                .collect(),
        });
        self
    }
    /// Names the plant component.
    pub fn plant(mut self, component: &str) -> Scenario {
        self.plant = component.to_owned();
        self
    }
    /// Names the controller component.
    pub fn controller(mut self, component: &str) -> Scenario {
        self.controller = component.to_owned();
        self
    }
    /// Connects an output `"a.x"` to an input `"b.y"`.
    pub fn connect(mut self, from: &str, to: &str) -> Scenario {
        self.connections.push(Connection {
            from: from.to_owned(),
            to: to.to_owned(),
        });
        self
    }
    /// Start time, stop time and communication step.
    pub fn time(mut self, start: f64, stop: f64, step: f64) -> Scenario {
        self.start_time = start;
        self.stop_time = stop;
        self.step = step;
        self
    }
    pub fn coupling_order(mut self, order: &[&str]) -> Scenario {
        self.coupling_order = order.iter().map(|s| (*s).to_owned()).collect();
        self
    }
    /// Adds a tracked axis.
    pub fn axis(mut self, name: &str, reference: &str, measured: &str, unit: &str) -> Scenario {
        self.axes.push(Axis {
            name: name.to_owned(),
            reference: reference.to_owned(),
            measured: measured.to_owned(),
            unit: unit.to_owned(),
            lower: None,
            upper: None,
            window: None,
            plot: Vec::new(),
            commands: Vec::new(),
            command_deadband: None,
        });
        self
    }
    /// Plots `signal` under the axis added last (see [`Axis::plot`]).
    pub fn plot(mut self, signal: &str) -> Scenario {
        if let Some(axis) = self.axes.last_mut() {
            axis.plot.push(signal.to_owned());
        }
        self
    }
    /// Names `signal` as an actuator command of the axis added last (see [`Axis::commands`]);
    /// it is plotted as well.
    pub fn command(mut self, signal: &str) -> Scenario {
        if let Some(axis) = self.axes.last_mut() {
            axis.commands.push(signal.to_owned());
            if !axis.plot.iter().any(|p| p == signal) {
                axis.plot.push(signal.to_owned());
            }
        }
        self
    }
    /// Restricts the metrics of the axis added last to `[from, to]` (s).
    pub fn window(mut self, from: f64, to: f64) -> Scenario {
        if let Some(axis) = self.axes.last_mut() {
            axis.window = Some((from, to));
        }
        self
    }
    /// Sets the barriers of the axis added last.
    pub fn barriers(mut self, lower: Option<Bound>, upper: Option<Bound>) -> Scenario {
        if let Some(axis) = self.axes.last_mut() {
            axis.lower = lower;
            axis.upper = upper;
        }
        self
    }
    /// Adds an acceptance band.
    pub fn band(mut self, metric: Metric, axis: &str, limit: Limit, source: &str) -> Scenario {
        self.bands.push(Band {
            metric,
            axis: axis.to_owned(),
            limit,
            source: source.to_owned(),
            paper: None,
            expect: Expectations::default(),
        });
        self
    }
    /// Adds the paper's figure `paper` as an upper bound on `metric` of `axis`, recording the
    /// figure itself (the report shows ours over the paper's).
    pub fn paper_band(self, metric: Metric, axis: &str, paper: f64, source: &str) -> Scenario {
        let mut s = self.band(metric, axis, Limit::Max(paper), source);
        if let Some(b) = s.bands.last_mut() {
            b.paper = Some(paper);
        }
        s
    }
    /// Records what the band on `metric` of `axis` is known to do: in every master
    /// (`master` None) or in one.
    pub fn expect(mut self, axis: &str, metric: Metric, master: Option<&str>, e: Expect) -> Self {
        match self
            .bands
            .iter_mut()
            .find(|b| b.axis == axis && b.metric == metric)
        {
            Some(b) => b.expect.set(master, e),
            None => self
                .orphan_expectations
                .push(format!("{axis}.{}", metric.name())),
        }
        self
    }
    /// A parameter value for Jacobi masters (see [`Scenario::jacobi_parameters`]).
    pub fn jacobi_parameter(mut self, component: &str, name: &str, value: Param) -> Scenario {
        self.jacobi_parameters
            .push((component.to_owned(), name.to_owned(), value));
        self
    }
    /// Reports the value of `signal` (a Real output, in `unit`) at the stop time as `name`.
    pub fn total(mut self, name: &str, signal: &str, unit: &str) -> Scenario {
        self.totals
            .push((name.to_owned(), signal.to_owned(), unit.to_owned()));
        self
    }
    pub fn notes(mut self, notes: &str) -> Scenario {
        self.notes = notes.to_owned();
        self
    }

    /// The file name of the SSP.
    pub fn ssp_file(&self) -> String {
        format!("{}.ssp", self.id)
    }

    /// The component with this name.
    pub fn find_component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Checks the scenario against the registry; the error lists every problem found.
    pub fn validate(&self, models: &[Entry]) -> Result<()> {
        let problems = self.problems(models);
        if problems.is_empty() {
            Ok(())
        } else {
            Err(Error(format!(
                "scenario {:?} is invalid:\n  - {}",
                self.id,
                problems.join("\n  - ")
            )))
        }
    }

    /// Resolves `"component.variable"` to the component, its model and the variable.
    pub fn resolve<'m>(
        &self,
        models: &'m [Entry],
        qualified: &str,
    ) -> std::result::Result<(&Component, &'m Entry, &'static Var), String> {
        let Some((comp, var)) = qualified.split_once('.') else {
            return Err(format!("{qualified:?} is not \"component.variable\""));
        };
        let component = self
            .find_component(comp)
            .ok_or_else(|| format!("{qualified:?}: no component named {comp:?}"))?;
        let model = registry::find(models, &component.model).ok_or_else(|| {
            format!(
                "{qualified:?}: model {:?} is not registered",
                component.model
            )
        })?;
        let decl = model.var(var).ok_or_else(|| {
            format!(
                "{qualified:?}: model {:?} has no variable {var:?}",
                component.model
            )
        })?;
        Ok((component, model, decl))
    }

    /// Every problem of the scenario, as messages.
    pub fn problems(&self, models: &[Entry]) -> Vec<String> {
        let mut p = Vec::new();
        if self.id.is_empty()
            || !self
                .id
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
        {
            p.push(format!(
                "id {:?} must be a non-empty [A-Za-z0-9_-]+ file stem",
                self.id
            ));
        }
        // Components.
        for (i, c) in self.components.iter().enumerate() {
            let name_ok = c
                .name
                .chars()
                .next()
                .is_some_and(|ch| ch.is_ascii_alphabetic() || ch == '_')
                && c.name
                    .chars()
                    .all(|ch| ch.is_ascii_alphanumeric() || ch == '_');
            if !name_ok {
                p.push(format!("component name {:?} must be an identifier", c.name));
            }
            if self.components[..i].iter().any(|o| o.name == c.name) {
                p.push(format!("component {:?} is declared twice", c.name));
            }
            let Some(model) = registry::find(models, &c.model) else {
                p.push(format!(
                    "component {:?}: model {:?} is not registered (registered: {})",
                    c.name,
                    c.model,
                    models
                        .iter()
                        .map(Entry::identifier)
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
                continue;
            };
            for (j, (name, value)) in c.parameters.iter().enumerate() {
                let at = format!("parameter {}.{name}", c.name);
                if c.parameters[..j].iter().any(|(n, _)| n == name) {
                    p.push(format!("{at} is set twice"));
                }
                if let Some(e) = parameter_problem(model, name, value) {
                    p.push(format!("{at}: {e}"));
                }
            }
        }
        // Values a Jacobi master uses instead: parameters of existing components.
        for (j, (comp, name, value)) in self.jacobi_parameters.iter().enumerate() {
            let at = format!("Jacobi parameter {comp}.{name}");
            if self.jacobi_parameters[..j]
                .iter()
                .any(|(c, n, _)| c == comp && n == name)
            {
                p.push(format!("{at} is set twice"));
            }
            let Some(model) = self
                .find_component(comp)
                .and_then(|c| registry::find(models, &c.model))
            else {
                p.push(format!("{at}: no component {comp:?} of a registered model"));
                continue;
            };
            if let Some(e) = parameter_problem(model, name, value) {
                p.push(format!("{at}: {e}"));
            }
        }
        for (role, name) in [("plant", &self.plant), ("controller", &self.controller)] {
            if self.find_component(name).is_none() {
                p.push(format!("{role} {name:?} is not a component"));
            }
        }
        // Connections: output -> input, same type, each input fed once.
        for (i, c) in self.connections.iter().enumerate() {
            let at = format!("connection {} -> {}", c.from, c.to);
            let from = self.resolve(models, &c.from);
            let to = self.resolve(models, &c.to);
            if let Err(e) = &from {
                p.push(format!("{at}: {e}"));
            }
            if let Err(e) = &to {
                p.push(format!("{at}: {e}"));
            }
            let (Ok((_, _, from)), Ok((_, _, to))) = (from, to) else {
                continue;
            };
            if from.causality != Causality::Output {
                p.push(format!(
                    "{at}: {} is {}, a connection must start at an output",
                    c.from,
                    fmu_core::describe::causality_str(from)
                ));
            }
            if to.causality != Causality::Input {
                p.push(format!(
                    "{at}: {} is {}, a connection must end at an input",
                    c.to,
                    fmu_core::describe::causality_str(to)
                ));
            }
            if from.kind != to.kind {
                p.push(format!(
                    "{at}: connects a {} to a {}",
                    kind_name(from.kind),
                    kind_name(to.kind)
                ));
            }
            if let (Some(a), Some(b)) = (from.unit, to.unit) {
                if a.name != b.name {
                    p.push(format!("{at}: connects unit {} to unit {}", a.name, b.name));
                }
            }
            if self.connections[..i].iter().any(|o| o.to == c.to) {
                p.push(format!("{at}: input {} is already connected", c.to));
            }
        }
        // Time grid.
        let span = self.stop_time - self.start_time;
        if !(self.start_time.is_finite() && self.stop_time.is_finite() && span > 0.0) {
            p.push(format!(
                "start_time {} must be finite and below stop_time {}",
                self.start_time, self.stop_time
            ));
        } else if !(self.step.is_finite() && self.step > 0.0 && self.step <= span) {
            p.push(format!(
                "step {} must be positive and at most the horizon {span}",
                self.step
            ));
        } else {
            let n = (span / self.step).round();
            if (n * self.step - span).abs() > 1e-9 * self.stop_time.abs().max(1.0) {
                p.push(format!(
                    "the horizon {span} is not a whole number of steps of {}",
                    self.step
                ));
            }
        }
        // Coupling order: every component once.
        let mut order = self.coupling_order.clone();
        order.sort();
        let mut names: Vec<String> = self.components.iter().map(|c| c.name.clone()).collect();
        names.sort();
        if order != names {
            p.push(format!(
                "coupling_order {:?} must list every component exactly once ({:?})",
                self.coupling_order, names
            ));
        }
        // Axes.
        if self.axes.is_empty() {
            p.push("no axis".to_owned());
        }
        for (i, a) in self.axes.iter().enumerate() {
            if a.name.is_empty() || self.axes[..i].iter().any(|o| o.name == a.name) {
                p.push(format!("axis name {:?} is empty or repeated", a.name));
            }
            if let Some((from, to)) = a.window {
                if !(from.is_finite()
                    && to.is_finite()
                    && self.start_time <= from
                    && from < to
                    && to <= self.stop_time)
                {
                    p.push(format!(
                        "axis {}: window [{from}, {to}] s must lie in [{}, {}] s and not be empty",
                        a.name, self.start_time, self.stop_time
                    ));
                }
            }
            if let Some(d) = a.command_deadband {
                if !(d.is_finite() && d > 0.0) || a.commands.is_empty() {
                    p.push(format!(
                        "axis {}: command_deadband {d} must be finite and > 0, on an axis that \
                         names its commands",
                        a.name
                    ));
                }
            }
            let mut signals = vec![("reference", &a.reference), ("measured", &a.measured)];
            for (what, bound) in [("lower", &a.lower), ("upper", &a.upper)] {
                match bound {
                    Some(Bound::Signal(s)) => signals.push((what, s)),
                    Some(Bound::Constant(x)) if !x.is_finite() => p.push(format!(
                        "axis {}: {what} barrier {x} must be finite",
                        a.name
                    )),
                    _ => {}
                }
            }
            for signal in &a.plot {
                match self.resolve(models, signal) {
                    Err(e) => p.push(format!("axis {} plot: {e}", a.name)),
                    Ok((_, _, decl)) => {
                        let computed =
                            matches!(decl.causality, Causality::Output | Causality::Local);
                        if decl.kind != Kind::Real || !computed {
                            p.push(format!(
                                "axis {} plot: {signal} is not a Real signal the model computes",
                                a.name
                            ));
                        }
                    }
                }
            }
            for (what, signal) in signals {
                match self.resolve(models, signal) {
                    Err(e) => p.push(format!("axis {} {what}: {e}", a.name)),
                    Ok((_, _, decl)) => {
                        if decl.kind != Kind::Real {
                            p.push(format!("axis {} {what}: {signal} is not Real", a.name));
                        }
                        let computed = matches!(
                            decl.causality,
                            Causality::Output | Causality::Local | Causality::CalculatedParameter
                        );
                        // A barrier may also be a parameter of a component.
                        let is_bound = what == "lower" || what == "upper";
                        if !(computed || is_bound && decl.causality == Causality::Parameter) {
                            p.push(format!(
                                "axis {} {what}: {signal} is {}, not a signal the model computes",
                                a.name,
                                fmu_core::describe::causality_str(decl)
                            ));
                        }
                        let unit = decl.unit.map(|u| u.name).unwrap_or("");
                        if unit != a.unit {
                            p.push(format!(
                                "axis {} {what}: {signal} is in {unit:?}, the axis in {:?}",
                                a.name, a.unit
                            ));
                        }
                    }
                }
            }
        }
        // Totals.
        for (i, (name, signal, unit)) in self.totals.iter().enumerate() {
            if name.is_empty() || self.totals[..i].iter().any(|o| &o.0 == name) {
                p.push(format!("total name {name:?} is empty or repeated"));
            }
            match self.resolve(models, signal) {
                Err(e) => p.push(format!("total {name}: {e}")),
                Ok((_, _, decl)) => {
                    if decl.kind != Kind::Real || decl.causality != Causality::Output {
                        p.push(format!("total {name}: {signal} is not a Real output"));
                    }
                    let declared = decl.unit.map(|u| u.name).unwrap_or("");
                    if declared != unit {
                        p.push(format!(
                            "total {name}: {signal} is in {declared:?}, not {unit:?}"
                        ));
                    }
                }
            }
        }
        // Bands.
        for o in &self.orphan_expectations {
            p.push(format!("an expectation for {o}, which has no band"));
        }
        for (i, b) in self.bands.iter().enumerate() {
            let at = format!("band {} on {}", b.metric.name(), b.axis);
            if self.bands[..i]
                .iter()
                .any(|o| o.axis == b.axis && o.metric == b.metric)
            {
                p.push(format!("{at}: a second band on the same metric and axis"));
            }
            if let Some(x) = b.paper {
                if !(x.is_finite() && x > 0.0) {
                    p.push(format!(
                        "{at}: the paper's figure {x} must be finite and > 0"
                    ));
                }
            }
            p.extend(b.expect.problems(&at, |side, v| b.misses(side, v)));
            let Some(axis) = self.axes.iter().find(|a| a.name == b.axis) else {
                p.push(format!("{at}: no axis named {:?}", b.axis));
                continue;
            };
            let ok = match b.limit {
                Limit::Max(x) => x.is_finite() && x >= 0.0,
                Limit::Min(x) => x.is_finite() && x >= 0.0,
                Limit::Range(lo, hi) => lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi,
            };
            if !ok {
                p.push(format!(
                    "{at}: limit {:?} must be finite, not negative (every metric is >= 0), with lo <= hi",
                    b.limit
                ));
            }
            if b.metric == Metric::BarrierViolations && axis.lower.is_none() && axis.upper.is_none()
            {
                p.push(format!("{at}: the axis has no barrier"));
            }
            if matches!(
                b.metric,
                Metric::CommandVariation | Metric::CommandReversals
            ) && axis.commands.is_empty()
            {
                p.push(format!("{at}: the axis names no command"));
            }
            if b.source.trim().is_empty() {
                p.push(format!("{at}: the source of the number is missing"));
            }
        }
        p
    }

    /// The JSON sidecar `dist/<id>.json`, after validation.
    pub fn sidecar(&self, models: &[Entry]) -> Result<Json> {
        self.validate(models)?;
        let mut components = BTreeMap::new();
        let mut fmus = BTreeMap::new();
        let mut guids = BTreeMap::new();
        let mut parameters = BTreeMap::new();
        let mut parameter_types = BTreeMap::new();
        for c in &self.components {
            components.insert(c.name.clone(), c.model.clone());
            fmus.insert(c.name.clone(), format!("{}.fmu", c.model));
            if let Some(m) = registry::find(models, &c.model) {
                guids.insert(c.model.clone(), m.guid());
            }
            let values: BTreeMap<String, Json> = c
                .parameters
                .iter()
                .map(|(k, v)| (k.clone(), v.to_json()))
                .collect();
            let types: BTreeMap<String, &str> = c
                .parameters
                .iter()
                .map(|(k, v)| (k.clone(), kind_name(v.kind())))
                .collect();
            parameters.insert(c.name.clone(), values);
            parameter_types.insert(c.name.clone(), types);
        }
        let mut jacobi_parameters: BTreeMap<String, BTreeMap<String, Json>> = BTreeMap::new();
        for (comp, name, value) in &self.jacobi_parameters {
            jacobi_parameters
                .entry(comp.clone())
                .or_default()
                .insert(name.clone(), value.to_json());
        }
        let sidecar = Sidecar {
            id: &self.id,
            seed: &self.seed,
            plant: &self.plant,
            controller: &self.controller,
            ssp: self.ssp_file(),
            components,
            parameters,
            connections: self
                .connections
                .iter()
                .map(|c| [c.from.as_str(), c.to.as_str()])
                .collect(),
            coupling_order: &self.coupling_order,
            start_time: self.start_time,
            stop_time: self.stop_time,
            step: self.step,
            axes: self.axes.iter().map(AxisJson::from).collect(),
            bands: self.bands.iter().map(BandJson::from).collect(),
            notes: &self.notes,
            parameter_types,
            fmus,
            guids,
            fmpy_parameter_set: crate::ssp::SYSTEM_PARAMETER_SET,
            jacobi_parameters,
            totals: self
                .totals
                .iter()
                .map(|(name, signal, unit)| TotalJson { name, signal, unit })
                .collect(),
        };
        serde_json::to_value(&sidecar).map_err(|e| Error(format!("scenario {}: {e}", self.id)))
    }
}

/// Why `value` cannot be given to the parameter `name` of `model` (None: it can).
fn parameter_problem(model: &Entry, name: &str, value: &Param) -> Option<String> {
    let Some(decl) = model.var(name) else {
        return Some(format!(
            "model {:?} has no variable {name:?} (parameters: {})",
            model.identifier(),
            model.names_with(Causality::Parameter).join(", ")
        ));
    };
    if decl.causality != Causality::Parameter {
        return Some(format!(
            "the variable is {}, not a parameter",
            fmu_core::describe::causality_str(decl)
        ));
    }
    if value.kind() != decl.kind {
        return Some(format!(
            "value is {}, the variable is {}",
            kind_name(value.kind()),
            kind_name(decl.kind)
        ));
    }
    let checked = match value {
        Param::Real(x) => decl.check_real(*x),
        Param::Integer(x) => decl.check_integer(*x),
        Param::Boolean(_) => Ok(()),
        Param::String(s) => {
            if s.chars().any(|c| c.is_control() && c != '\t' && c != '\n') {
                Err("string contains control characters".to_owned())
            } else {
                Ok(())
            }
        }
    };
    checked.err()
}

#[derive(Serialize)]
struct Sidecar<'a> {
    id: &'a str,
    seed: &'a str,
    plant: &'a str,
    controller: &'a str,
    ssp: String,
    components: BTreeMap<String, String>,
    parameters: BTreeMap<String, BTreeMap<String, Json>>,
    connections: Vec<[&'a str; 2]>,
    coupling_order: &'a [String],
    start_time: f64,
    stop_time: f64,
    step: f64,
    axes: Vec<AxisJson<'a>>,
    bands: Vec<BandJson<'a>>,
    notes: &'a str,
    /// Extensions: the FMI type of each parameter value, the FMU file of each component, the
    /// GUID of each model, and the SSP entry holding every parameter as `component.variable`
    /// (what fmpy's `simulate_ssp(parameter_set=...)` expects).
    parameter_types: BTreeMap<String, BTreeMap<String, &'static str>>,
    fmus: BTreeMap<String, String>,
    guids: BTreeMap<String, String>,
    fmpy_parameter_set: &'static str,
    /// What a Jacobi master sets instead of the SSP's values (see `Scenario::jacobi_parameters`).
    jacobi_parameters: BTreeMap<String, BTreeMap<String, Json>>,
    /// Signals reported at the stop time (see `Scenario::total`).
    totals: Vec<TotalJson<'a>>,
}

#[derive(Serialize)]
struct TotalJson<'a> {
    name: &'a str,
    signal: &'a str,
    unit: &'a str,
}

#[derive(Serialize)]
struct AxisJson<'a> {
    name: &'a str,
    reference: &'a str,
    measured: &'a str,
    unit: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    lower: Option<Json>,
    #[serde(skip_serializing_if = "Option::is_none")]
    upper: Option<Json>,
    #[serde(skip_serializing_if = "Option::is_none")]
    window: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "<[String]>::is_empty")]
    plot: &'a [String],
    #[serde(skip_serializing_if = "<[String]>::is_empty")]
    commands: &'a [String],
    #[serde(skip_serializing_if = "Option::is_none")]
    command_deadband: Option<f64>,
}

fn bound_json(b: &Option<Bound>) -> Option<Json> {
    b.as_ref().map(|b| match b {
        Bound::Signal(s) => Json::from(s.as_str()),
        Bound::Constant(x) => Json::from(*x),
    })
}

impl<'a> From<&'a Axis> for AxisJson<'a> {
    fn from(a: &'a Axis) -> Self {
        AxisJson {
            name: &a.name,
            reference: &a.reference,
            measured: &a.measured,
            unit: &a.unit,
            lower: bound_json(&a.lower),
            upper: bound_json(&a.upper),
            window: a.window.map(|(from, to)| [from, to]),
            plot: &a.plot,
            commands: &a.commands,
            command_deadband: a.command_deadband,
        }
    }
}

#[derive(Serialize)]
struct BandJson<'a> {
    metric: &'static str,
    axis: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    max: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    min: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    range: Option<[f64; 2]>,
    source: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    paper: Option<f64>,
    /// `expect` and `expect_by_master`, when the band is known to miss.
    #[serde(flatten)]
    expect: serde_json::Map<String, Json>,
}

impl<'a> From<&'a Band> for BandJson<'a> {
    fn from(b: &'a Band) -> Self {
        let (max, min, range) = match b.limit {
            Limit::Max(x) => (Some(x), None, None),
            Limit::Min(x) => (None, Some(x), None),
            Limit::Range(lo, hi) => (None, None, Some([lo, hi])),
        };
        BandJson {
            metric: b.metric.name(),
            axis: &b.axis,
            max,
            min,
            range,
            source: &b.source,
            paper: b.paper,
            expect: {
                let mut o = serde_json::Map::new();
                b.expect.write_into(&mut o);
                o
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testmodels;

    fn toy() -> Scenario {
        Scenario::new("toy_loop", "000")
            .component("ref", "toy_ref", [("amplitude", real(0.5))])
            .component(
                "ctrl",
                "toy_ctrl",
                [
                    ("kp", real(2.0)),
                    ("enable", boolean(true)),
                    ("label", string("x")),
                ],
            )
            .component(
                "plant",
                "toy_plant",
                [("m", real(20.0)), ("segments", integer(3))],
            )
            .plant("plant")
            .controller("ctrl")
            .connect("ref.r", "ctrl.x_d")
            .connect("plant.y", "ctrl.y")
            .connect("ctrl.u", "plant.u")
            .time(0.0, 1.0, 1e-3)
            .coupling_order(&["ctrl", "plant", "ref"])
            .axis("y", "ref.r", "plant.y", "m")
            .band(Metric::MaxAbsError, "y", Limit::Max(0.1), "sanity")
    }

    fn problems(s: &Scenario) -> Vec<String> {
        s.problems(&testmodels::models())
    }

    fn assert_problem(s: &Scenario, text: &str) {
        let p = problems(s);
        assert!(
            p.iter().any(|m| m.contains(text)),
            "expected {text:?} in {p:#?}"
        );
    }

    #[test]
    fn the_toy_scenario_is_valid() {
        assert_eq!(problems(&toy()), Vec::<String>::new());
    }

    #[test]
    fn rejects_a_connection_to_an_unknown_variable() {
        let s = toy().connect("plant.y_dot", "ctrl.y_dott");
        assert_problem(&s, "model \"toy_ctrl\" has no variable \"y_dott\"");
        let s = toy().connect("plant.nope", "ctrl.y");
        assert_problem(&s, "has no variable \"nope\"");
        let s = toy().connect("plant_y", "ctrl.y");
        assert_problem(&s, "is not \"component.variable\"");
        let s = toy().connect("ghost.y", "ctrl.y");
        assert_problem(&s, "no component named \"ghost\"");
    }

    #[test]
    fn rejects_wrong_causalities() {
        // input -> input
        let s = toy().connect("plant.u", "ctrl.y");
        assert_problem(&s, "plant.u is input, a connection must start at an output");
        // output -> output
        let s = toy().connect("plant.y", "ctrl.u");
        assert_problem(&s, "ctrl.u is output, a connection must end at an input");
        // parameter as source
        let s = toy().connect("plant.m", "plant.u");
        assert_problem(&s, "plant.m is parameter");
        // an input fed twice
        let s = toy().connect("plant.y_dot", "ctrl.y");
        assert_problem(&s, "input ctrl.y is already connected");
    }

    #[test]
    fn rejects_bad_parameters() {
        let with = |name: &str, v: Param| {
            let mut s = toy();
            s.components[2].parameters.push((name.to_owned(), v));
            s
        };
        assert_problem(
            &with("u", real(1.0)),
            "the variable is input, not a parameter",
        );
        assert_problem(
            &with("y", real(1.0)),
            "the variable is output, not a parameter",
        );
        assert_problem(
            &with("mass", real(1.0)),
            "has no variable \"mass\" (parameters: m, segments)",
        );
        assert_problem(
            &with("segments", real(1.0)),
            "value is real, the variable is integer",
        );
        assert_problem(
            &with("m", integer(1)),
            "value is integer, the variable is real",
        );
        assert_problem(&with("m", real(1e9)), "outside its valid range");
        assert_problem(&with("m", real(f64::NAN)), "must be finite");
        assert_problem(&with("segments", integer(0)), "outside its valid range");
        assert_problem(&with("m", real(5.0)), "parameter plant.m is set twice");
        let mut s = toy();
        s.components[1]
            .parameters
            .push(("k_eff".to_owned(), real(1.0)));
        assert_problem(&s, "the variable is calculatedParameter, not a parameter");
    }

    #[test]
    fn rejects_bad_structure() {
        let mut s = toy();
        s.components[0].model = "toy_nothing".to_owned();
        assert_problem(&s, "model \"toy_nothing\" is not registered");
        assert_problem(&toy().plant("plnt"), "plant \"plnt\" is not a component");
        assert_problem(&toy().coupling_order(&["ctrl", "plant"]), "coupling_order");
        assert_problem(
            &toy().coupling_order(&["ctrl", "plant", "ref", "ref"]),
            "coupling_order",
        );
        assert_problem(&toy().time(0.0, 1.0, 0.3), "not a whole number of steps");
        assert_problem(
            &toy().time(1.0, 1.0, 0.1),
            "must be finite and below stop_time",
        );
        assert_problem(&toy().time(0.0, 1.0, 0.0), "step 0 must be positive");
        assert_problem(
            &toy().component("ref", "toy_ref", []),
            "component \"ref\" is declared twice",
        );
        let mut s = toy();
        s.id = "bad id".to_owned();
        assert_problem(&s, "file stem");
    }

    #[test]
    fn rejects_bad_axes_and_bands() {
        assert_problem(
            &toy().axis("v", "ref.r", "plant.y_dot", "m/s"),
            "ref.r is in \"m\", the axis in \"m/s\"",
        );
        assert_problem(
            &toy().axis("u", "ctrl.x_d", "plant.u", "V"),
            "not a signal the model computes",
        );
        assert_problem(&toy().axis("y", "ref.r", "plant.y", "m"), "repeated");
        assert_problem(
            &toy().band(Metric::Rmse, "z", Limit::Max(1.0), "s"),
            "no axis named \"z\"",
        );
        assert_problem(
            &toy().band(Metric::Rmse, "y", Limit::Max(-1.0), "s"),
            "must be finite, not negative",
        );
        assert_problem(
            &toy().band(Metric::Rmse, "y", Limit::Range(2.0, 1.0), "s"),
            "lo <= hi",
        );
        assert_problem(
            &toy().band(Metric::Rmse, "y", Limit::Max(1.0), " "),
            "source",
        );
        assert_problem(
            &toy().band(Metric::BarrierViolations, "y", Limit::Max(0.0), "s"),
            "no barrier",
        );
        assert_problem(
            &toy().band(Metric::CommandReversals, "y", Limit::Max(8.0), "s"),
            "names no command",
        );
        let mut s = toy();
        s.axes[0].command_deadband = Some(0.1);
        assert_problem(&s, "on an axis that names its commands");
        for bad in [0.0, -0.1, f64::NAN] {
            let mut s = toy();
            s.axes[0].commands.push("plant.y".into());
            s.axes[0].command_deadband = Some(bad);
            assert_problem(&s, "must be finite and > 0");
        }
        let s = toy()
            .axis("y2", "ref.r", "plant.y", "m")
            .barriers(
                Some(Bound::Constant(-1.0)),
                Some(Bound::Signal("ref.amplitude".into())),
            )
            .band(Metric::BarrierViolations, "y2", Limit::Max(0.0), "s");
        assert_eq!(problems(&s), Vec::<String>::new());
    }

    #[test]
    fn sidecar_has_the_fields_the_harness_reads() {
        let s = toy().band(Metric::SettlingTime, "y", Limit::Range(0.0, 0.5), "paper");
        let j = s.sidecar(&testmodels::models()).unwrap();
        for key in [
            "id",
            "seed",
            "plant",
            "controller",
            "ssp",
            "components",
            "parameters",
            "connections",
            "coupling_order",
            "start_time",
            "stop_time",
            "step",
            "axes",
            "bands",
            "notes",
        ] {
            assert!(j.get(key).is_some(), "missing {key}");
        }
        assert_eq!(j["ssp"], "toy_loop.ssp");
        assert_eq!(j["components"]["plant"], "toy_plant");
        assert_eq!(j["parameters"]["plant"]["segments"], 3);
        assert!(j["parameters"]["plant"]["m"].is_f64());
        assert!(j["parameters"]["plant"]["segments"].is_i64());
        assert_eq!(j["parameters"]["ctrl"]["enable"], true);
        assert_eq!(j["parameters"]["ref"]["amplitude"], 0.5);
        assert_eq!(j["parameter_types"]["plant"]["segments"], "integer");
        assert_eq!(
            j["connections"][2],
            serde_json::json!(["ctrl.u", "plant.u"])
        );
        assert_eq!(
            j["coupling_order"],
            serde_json::json!(["ctrl", "plant", "ref"])
        );
        assert_eq!(j["step"], 1e-3);
        assert_eq!(
            j["axes"][0],
            serde_json::json!({"name": "y", "reference": "ref.r", "measured": "plant.y", "unit": "m"})
        );
        assert_eq!(
            j["bands"][0],
            serde_json::json!({"metric": "max_abs_error", "axis": "y", "max": 0.1, "source": "sanity"})
        );
        assert_eq!(j["bands"][1]["range"], serde_json::json!([0.0, 0.5]));
        assert!(j["bands"][1].get("max").is_none());
        // An invalid scenario has no sidecar.
        assert!(toy()
            .connect("plant.u", "ctrl.y")
            .sidecar(&testmodels::models())
            .is_err());
    }

    /// The names must be exactly the harness's `METRICS` (python/excavator_fmu/metrics.py), read from
    /// that file so that the two lists cannot drift apart.
    #[test]
    fn jacobi_parameters_are_checked_and_written() {
        let ok = toy().jacobi_parameter("ctrl", "kp", real(3.0));
        assert!(problems(&ok).is_empty(), "{:?}", problems(&ok));
        let j = ok.sidecar(&testmodels::models()).unwrap();
        assert_eq!(j["jacobi_parameters"]["ctrl"]["kp"], serde_json::json!(3.0));
        let bad = toy()
            .jacobi_parameter("nobody", "kp", real(1.0))
            .jacobi_parameter("ctrl", "no_such", real(1.0))
            .jacobi_parameter("ctrl", "kp", integer(1))
            .jacobi_parameter("ctrl", "kp", real(1.0))
            .jacobi_parameter("ctrl", "kp", real(2.0));
        let p = problems(&bad);
        assert!(
            p.iter().any(|m| m.contains("no component \"nobody\"")),
            "{p:?}"
        );
        assert!(
            p.iter().any(|m| m.contains("no variable \"no_such\"")),
            "{p:?}"
        );
        assert!(p.iter().any(|m| m.contains("value is integer")), "{p:?}");
        assert!(
            p.iter().any(|m| m.contains("ctrl.kp is set twice")),
            "{p:?}"
        );
    }

    #[test]
    fn metric_names_are_the_harness_names() {
        let path = crate::default_root().join("python/excavator_fmu/metrics.py");
        let py = std::fs::read_to_string(&path).unwrap();
        let start = py.find("METRICS = (").expect("METRICS tuple") + "METRICS = (".len();
        let end = start + py[start..].find(')').unwrap();
        let harness: Vec<&str> = py[start..end]
            .split(',')
            .map(|s| s.trim().trim_matches('"'))
            .filter(|s| !s.is_empty())
            .collect();
        let names: Vec<&str> = Metric::ALL.iter().map(|m| m.name()).collect();
        assert_eq!(names, harness);
    }
}
