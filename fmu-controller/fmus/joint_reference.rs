//! FMU library of the seed-000 joint-reference generator (model identifier `joint_reference`).
fmu_core::export_fmu!(fmu_controller::joint_reference::JointReference);
