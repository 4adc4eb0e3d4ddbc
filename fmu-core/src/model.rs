//! What a model implements: plain physics over its [`Values`], nothing of FMI.

use crate::vars::{Values, VariableSet};
use serde::{de::DeserializeOwned, Serialize};
use std::path::Path;

/// Static facts about a model that go into `modelDescription.xml`.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelIdentifier`: also the name of the shared library and of the `.fmu`.
    pub identifier: &'static str,
    /// Human-readable `modelName`.
    pub name: &'static str,
    /// `description` of `modelDescription.xml`.
    pub description: &'static str,
    /// Which seed paper the model comes from ("002", ...), or "" for utilities.
    pub seed: &'static str,
    /// `DefaultExperiment`.
    pub default_experiment: DefaultExperiment,
    /// Version of the model's internal state layout; bump it when the model struct changes
    /// in a way that old serialised states cannot be read into.
    pub state_version: u16,
    /// Extra paragraphs (HTML-escaped by the writer) for `documentation/index.html`.
    pub documentation: &'static str,
}

#[derive(Debug, Clone, Copy)]
/// `DefaultExperiment` of `modelDescription.xml`.
pub struct DefaultExperiment {
    /// `startTime` (s).
    pub start_time: f64,
    /// `stopTime` (s).
    pub stop_time: f64,
    /// `stepSize`: the communication step the model is meant for (s).
    pub step_size: f64,
    /// `tolerance` (0: omitted).
    pub tolerance: f64,
}

/// Passed to every model call: where the resources are, the start time, and a sink for event
/// messages (sent to the host's logger under the `logEvents` category).
pub struct Ctx<'a> {
    /// The unpacked `resources/` folder of the FMU, when the host gave one.
    pub resources: Option<&'a Path>,
    /// Start time from `fmi2SetupExperiment`.
    pub start_time: f64,
    pub(crate) events: &'a mut Vec<String>,
}

impl<'a> Ctx<'a> {
    /// A context for running a model without the export layer (tests, benches, Rust masters).
    pub fn new(resources: Option<&'a Path>, start_time: f64, events: &'a mut Vec<String>) -> Self {
        Ctx {
            resources,
            start_time,
            events,
        }
    }
    /// Report an event (a mode switch, a saturation, ...) to the host's logger.
    pub fn event(&mut self, message: impl Into<String>) {
        self.events.push(message.into());
    }
}

/// Why a step could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step was not taken but the instance is intact (`fmi2Discard`): e.g. the integrator
    /// diverged for this step size; the master may retry a smaller step from a saved state.
    Discard(String),
    /// The instance cannot go on (`fmi2Error`).
    Error(String),
}

impl StepError {
    /// `Discard` unless `t` and `h` are finite and `h > 0`. The export layer refuses such a
    /// step before a model sees it; a model calls this to be safe when driven directly (tests,
    /// other masters in Rust), so that its own integration never starts on a bad interval.
    pub fn check_interval(model: &str, t: f64, h: f64) -> Result<(), StepError> {
        if h > 0.0 && t.is_finite() && h.is_finite() {
            Ok(())
        } else {
            Err(StepError::Discard(format!(
                "{model}: invalid step from t = {t} s over {h} s"
            )))
        }
    }
}

/// A co-simulation model. The export layer ([`export_fmu!`](crate::export_fmu)) turns an
/// implementation into the 34 FMI 2.0 functions.
///
/// The whole model struct is the model's internal state: it is cloned for `fmi2GetFMUstate` and
/// serialised for `fmi2SerializeFMUstate`, so everything that affects the future (integrator
/// states, adaptive estimates, filter memories, sample counters) must be a field.
pub trait Model: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// The variables, declared once with [`variables!`](crate::variables).
    type Var: VariableSet;
    /// The static facts of `modelDescription.xml`.
    const INFO: ModelInfo;

    /// Builds the model at `fmi2Instantiate` (and `fmi2Reset`) from the start values. Files in
    /// the resources folder needed from the start are read here; an `Err` fails instantiation
    /// with the message.
    fn instantiate(values: &Values<Self::Var>, ctx: &mut Ctx<'_>) -> Result<Self, String>;

    /// Sets the initial state from the parameters and writes the outputs. Called whenever the
    /// master reads a value in initialisation mode after a change, and once more at
    /// `fmi2ExitInitializationMode`; it must therefore depend only on the values, not on how
    /// often it was called.
    fn initialize(
        &mut self,
        values: &mut Values<Self::Var>,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), String>;

    /// Advances from `t` to `t + h` with the current inputs and tunable parameters, and writes
    /// the outputs at `t + h`.
    fn step(
        &mut self,
        values: &mut Values<Self::Var>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError>;

    /// Recomputes the outputs that are direct feedthrough of inputs (declared with
    /// [`Var::depends_on`](crate::Var::depends_on)) from the current values, without advancing
    /// time. The export layer calls it after the master set such an input between
    /// communication steps, so that the outputs it reads next are those of the new inputs. The
    /// default, for models without direct feedthrough, does nothing.
    fn feedthrough(&mut self, _values: &mut Values<Self::Var>) -> Result<(), String> {
        Ok(())
    }

    /// Cross-variable checks (e.g. `min_x < max_x`). Before initialisation ends they run when
    /// the model initialises (`fmi2ExitInitializationMode`, or a get in initialisation mode
    /// after a change), so that the order in which a master sets a consistent parameter set
    /// does not matter; a failure is an `fmi2Error` with this message and the instance stays in
    /// initialisation mode. After initialisation they run after every set, and a set that
    /// breaks them is refused and rolled back. The default accepts everything the declaration
    /// accepts.
    fn validate(_values: &Values<Self::Var>) -> Result<(), String> {
        Ok(())
    }
}
