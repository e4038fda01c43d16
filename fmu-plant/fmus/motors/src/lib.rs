//! The `motors` FMU: nothing but the export of the motor model.
fmi2_export::export_fmu!(fmu_plant::motors_fmu::MotorsFmu);
