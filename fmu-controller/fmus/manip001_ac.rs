//! FMU library of the seed-001 C3 controller: prescribed performance + RBF + actor-critic
//! disturbance compensator (model identifier `manip001_ac`).
fmu_core::export_fmu!(fmu_controller::manip001_ac::Manip001Ac);
