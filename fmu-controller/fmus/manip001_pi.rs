//! FMU library of the seed-001 PI controller C1 (model identifier `manip001_pi`).
fmu_core::export_fmu!(fmu_controller::manip001_pi::Manip001Pi);
