//! The FMU library of `excavator000_smc`: Seed 000 SMC (adaptive neural backstepping) inlet-flow controller.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::excavator000_tsblf::Excavator000Ctl<2>);
