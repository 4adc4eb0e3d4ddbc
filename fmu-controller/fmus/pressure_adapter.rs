//! The FMU library of `pressure_adapter`: Pressure adapter (servo load pressure <-> cylinder chamber pressures).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::pressure_adapter::PressureAdapter);
