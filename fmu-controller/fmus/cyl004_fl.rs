//! The FMU library of `cyl004_fl`: Seed 004 feedback-linearisation cascade, analytic inverse.
//!
//! Generated from its line in fmu-pack/src/registry.rs by `fmu-pack libraries --write`
//! (scripts/build-fmus runs it); do not edit.
fmu_core::export_fmu!(fmu_controller::cyl004_fl::Cyl004Fl);
