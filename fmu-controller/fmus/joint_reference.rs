//! The FMU library of `joint_reference`: Joint reference of a planned excavator motion.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::joint_reference::JointReference);
