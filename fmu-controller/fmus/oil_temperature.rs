//! The FMU library of `oil_temperature`: Oil temperature source.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::oil_temperature::OilTemperature);
