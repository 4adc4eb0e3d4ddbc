//! FMU library of the pressure adapter of the swap matrix (model identifier `pressure_adapter`).
fmu_core::export_fmu!(fmu_controller::pressure_adapter::PressureAdapter);
