//! The FMU library of `cyl004_pid`: Seed 004 PID position controller.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::cyl004_pid::Cyl004Pid);
