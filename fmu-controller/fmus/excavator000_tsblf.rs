//! FMU library of the seed-000 TSBLF controller (model identifier `excavator000_tsblf`).
fmu_core::export_fmu!(fmu_controller::excavator000_tsblf::Excavator000Tsblf);
