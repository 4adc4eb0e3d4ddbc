//! The FMU library of `manip001_pi`: Seed 001 PI manipulator controller (C1).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::manip001_pi::Manip001Pi);
