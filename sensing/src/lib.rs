//! Simulated sensing for flying on measurements: the error models of an IMU's accelerometer
//! and gyroscope ([`imu`]), a motion-capture pose sensor ([`pose`]), and the `sensors` FMU that
//! puts them on the plant's true state ([`fmu`]). docs/MODEL.md §12 has the equations and the
//! parts the defaults come from.

pub mod fmu;
pub mod imu;
pub mod pose;
