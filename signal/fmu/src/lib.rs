//! The `signal` FMU: nothing but the export of the signal model.
fmi2_export::export_fmu!(signal::SignalFmu);
