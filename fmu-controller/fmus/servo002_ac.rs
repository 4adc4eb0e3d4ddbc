//! The FMU library of `servo002_ac`: Seed 002 adaptive backstepping position controller (AC).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::servo002_ac::Servo002Ac);
