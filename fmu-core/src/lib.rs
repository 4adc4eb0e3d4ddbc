//! FMI 2.0 and FMI 3.0 Co-Simulation export layer.
//!
//! A model is plain physics: it implements [`Model`] over a variable set declared once with
//! [`variables!`]. [`export_fmu!`] turns it into a shared library exporting the 34 functions of
//! the FMI 2.0 common and co-simulation API and every function of FMI 3.0 ([`ffi3`]);
//! [`describe`] writes its FMI 2.0 and FMI 3.0 `modelDescription.xml` and documentation from
//! the same declaration.
//!
//! The FMI plumbing (state machine, logging, value checks, state serialisation, panic
//! containment) lives here once; no model file repeats any of it.

#![warn(missing_docs)]

pub mod describe;
pub mod ffi;
pub mod ffi3;
pub mod host;
pub mod instance;
pub mod model;
pub mod resource;
pub mod state;
pub mod testing;
pub mod units;
pub mod vars;

pub use model::{Ctx, DefaultExperiment, Model, ModelInfo, StepError};
pub use vars::{
    Accepted, Causality, DependencyKind, Initial, Kind, Start, Value, Values, Var, Variability,
    VariableSet,
};
