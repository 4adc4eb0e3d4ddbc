//! The FMU library of `servo002`: Seed 002 hydraulic servo (valve-controlled 1-DOF mass).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_plant::servo002::Servo002);
