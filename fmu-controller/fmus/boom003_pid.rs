//! The FMU library of `boom003_pid`: Seed 003 PID boom controller (baseline).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::boom003_pid::Boom003Pid);
