//! The `qnmpc` FMU: nothing but the export of the controller shell with its declaration.
fmi2_export::export_fmu!(fmu_controllers::qnmpc_fmu::QnmpcFmu);
