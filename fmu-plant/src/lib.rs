//! Hydraulic plants as FMI 2.0 Co-Simulation models: one module per plant, plain physics over
//! the shared elements of the `hydraulics` crate. Each plant's FMU library is an example target
//! in `fmus/` that only calls `fmu_core::export_fmu!`.

pub mod boom003;
pub mod cyl004;
pub mod excavator000;
pub mod manip001;
pub mod servo002;
pub mod stops;
pub mod substeps;
pub mod units;
