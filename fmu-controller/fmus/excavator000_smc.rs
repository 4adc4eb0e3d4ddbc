//! FMU library of the seed-000 SMC controller (model identifier `excavator000_smc`).
fmu_core::export_fmu!(fmu_controller::excavator000_tsblf::Excavator000Smc);
