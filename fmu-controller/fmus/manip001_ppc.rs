//! The FMU library of `manip001_ppc`: Seed 001 prescribed-performance + RBF manipulator controller (C2).
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::manip001_ppc::Manip001Ppc);
