//! The `nmpc` FMU: nothing but the export of the controller shell with its declaration.
fmi2_export::export_fmu!(fmu_controllers::nmpc_fmus::NmpcFmu);
