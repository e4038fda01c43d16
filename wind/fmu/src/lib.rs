//! The `dryden_wind` FMU: nothing but the export of the wind model.
fmi2_export::export_fmu!(wind::fmu::DrydenWindFmu);
