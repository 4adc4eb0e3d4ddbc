//! The FMU library of `servo002_blbac`: Seed 002 BLBAC position controller.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::servo002_blbac::Servo002Blbac);
