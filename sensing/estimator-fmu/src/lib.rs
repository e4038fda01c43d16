//! The `estimator` FMU: nothing but the export of the estimation model.
fmi2_export::export_fmu!(sensing::estimator_fmu::EstimatorFmu);
