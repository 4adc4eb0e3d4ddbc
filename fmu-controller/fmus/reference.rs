//! The FMU library of `reference`: Reference signal generator.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::reference::Reference);
