//! The FMU library of `servo002_pid`: Seed 002 PID position controller.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::servo002_pid::Servo002Pid);
