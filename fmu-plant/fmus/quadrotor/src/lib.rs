//! The `quadrotor` FMU: nothing but the export of the plant model.
fmi2_export::export_fmu!(fmu_plant::quadrotor_fmu::QuadrotorFmu);
