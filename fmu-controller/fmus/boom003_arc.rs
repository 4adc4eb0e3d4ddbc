//! The FMU library of `boom003_arc`: Seed 003 adaptive robust boom controller.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::boom003_arc::Boom003Arc);
