//! FMU library of the seed-000 TLBLF controller (model identifier `excavator000_tlblf`).
fmu_core::export_fmu!(fmu_controller::excavator000_tsblf::Excavator000Tlblf);
