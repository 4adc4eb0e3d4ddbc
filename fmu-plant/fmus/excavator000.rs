//! The FMU library of `excavator000`: Seed 000 hydraulic excavator (boom, stick, bucket; independent metering).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_plant::excavator000::Excavator000);
