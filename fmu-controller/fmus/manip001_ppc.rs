//! FMU library of the seed-001 prescribed-performance + RBF controller C2 (model identifier
//! `manip001_ppc`).
fmu_core::export_fmu!(fmu_controller::manip001_ppc::Manip001Ppc);
