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

/// The sample period both FMUs step at, from their parameter `T`, and the steps they accept.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sampling {
    pub period: f64,
    pub experiment: fmi2_export::Experiment,
}

impl Sampling {
    pub fn new(period: f64, experiment: &fmi2_export::Experiment) -> Result<Sampling, fmi2_export::ModelError> {
        if !(period.is_finite() && period > 0.0) {
            return Err(fmi2_export::ModelError::new(format!("'T' must be a positive number of seconds, got {period}")));
        }
        Ok(Sampling { period, experiment: *experiment })
    }

    /// Does the step from `t` by `h` take a sample? A step below a millionth of `T` holds
    /// (false); a step of `T`, or a shorter last one to the stop time, samples; another is an
    /// error naming the period.
    pub fn samples(&self, t: f64, h: f64) -> Result<bool, fmi2_export::ModelError> {
        if h < 1e-6 * self.period {
            return Ok(false);
        }
        if (h - self.period).abs() > 1e-9 * self.period && !(h < self.period && self.experiment.ends_at_stop(t, h)) {
            return Err(fmi2_export::ModelError::new(format!(
                "communication step {h} s at t = {} s differs from the sample period 'T' = {} s (only the last step to the stop time may be shorter); set 'T' to the step",
                fmi2_export::Time(t),
                self.period
            )));
        }
        Ok(true)
    }
}
