//! The `sensors` FMU: nothing but the export of the sensing model.
fmi2_export::export_fmu!(sensing::fmu::SensorsFmu);
