//! The FMU library of `boom003`: Seed 003 excavator boom on an LUDV valve.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_plant::boom003::Boom003);
