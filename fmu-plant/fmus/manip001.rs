//! The FMU library of `manip001`: Seed 001 two-joint hydraulic manipulator.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_plant::manip001::Manip001);
