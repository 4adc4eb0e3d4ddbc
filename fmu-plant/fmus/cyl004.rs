//! The FMU library of `cyl004`: Seed 004 differential cylinder with servo valve and line losses.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_plant::cyl004::Cyl004);
