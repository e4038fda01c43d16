//! Simulated sensing for flying on measurements: what a strapdown IMU reports of an interval
//! ([`strapdown`]), the error models of its accelerometer and gyroscope ([`imu`]), a motion-capture pose sensor ([`pose`]), the `sensors` FMU that
//! puts them on the plant's true state ([`fmu`]), an error-state EKF ([`ekf`]) and the
//! `estimator` FMU that runs it on the sensors' outputs ([`estimator_fmu`]). docs/MODEL.md §12
//! has the equations and the parts the defaults come from.

pub mod ekf;
pub mod estimator_fmu;
pub mod fmu;
pub mod imu;
pub mod pose;
pub mod strapdown;
