//! FMU library of the seed-001 two-joint manipulator plant (model identifier `manip001`).
fmu_core::export_fmu!(fmu_plant::manip001::Manip001);
