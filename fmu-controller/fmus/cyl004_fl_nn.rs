//! The FMU library of `cyl004_fl_nn`: Seed 004 feedback-linearisation cascade, neural-network inverse.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::cyl004_fl::Cyl004FlNn);
