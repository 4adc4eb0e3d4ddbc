//! The FMU library of `excavator000_tlblf`: Seed 000 TLBLF inlet-flow and adaptive return-pressure controller.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::excavator000_tsblf::Excavator000Ctl<1>);
