//! The `estimator` FMU: the error-state EKF of [`crate::ekf`] on the `sensors` FMU's outputs
//! (connected by name), with outputs named like the plant's state (`x, ..., r`) so that any
//! controller takes the estimate instead of the truth without a change (docs/MODEL.md §12).
//!
//! Timing, one sample `T` per communication step: at the communication point `t_k` the
//! sensors report the interval since `t_(k-1)` (mean specific force, delta angle, position
//! increment: [`crate::strapdown`]); the filter propagates with them from `t_(k-1)` to `t_k`
//! and corrects with the pose measurement of `t_k` when `pose_count` says it is new. The
//! outputs at `t_k` are that estimate, computed from the inputs of `t_k` (direct feedthrough);
//! the step commits it. The first pose starts the filter (at rest, no bias). The body rates
//! are the gyroscope's rate at `t_k` less the estimated bias.
//!
//! Tuning: the process noise is not the sensors' datasheet noise but what the filter must
//! allow for besides it (the scale errors, which it does not estimate, and a vehicle that turns
//! and accelerates): PX4 EKF2's defaults. Matched to the datasheet noise the filter is
//! overconfident in flight, rejects the pose and loses the vehicle within 3 s. The pose noise it
//! assumes is the sensors' default times `noise_scale`.
//!
//! Latency: with `pose_latency = L` the filter runs its updates on a delayed horizon `L`
//! samples back (as PX4's EKF2 does), where each pose measurement belongs, and propagates
//! that through the last `L` IMU inputs to the current estimate; `L` should be the sensors'
//! (a scenario's `[parameters] pose_latency` sets both).
//!
//! A filter that diverges or rejects more than `max_rejections` pose measurements in a row
//! fails the step with an error that says so; `status` is 1 while measurements are being
//! rejected.

use std::collections::VecDeque;

use fmi2_export::{Experiment, Model, ModelError, Values, Variable};
use fmu_plant::rotation::{euler_from_quaternion, euler_rates};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::ekf::{Ekf, EkfSettings};
use crate::strapdown::Increment;

pub mod vars {
    use fmi2_export::Variable as V;
    fmi2_export::variables! {
        NOISE_SCALE = V::parameter("noise_scale", 1.0, "1", "Multiplies the pose noise the filter assumes (set it with the sensors' noise_scale); the IMU figures are the filter's tuning and stay").min(0.0),
        SAMPLE_TIME = V::parameter("T", 0.01, "s", "Sample period: every communication step is T (a shorter last step to the stop time samples; a sliver or a step back onto the sample grid does not)").min(0.0),
        ACC_NOISE_PSD = V::parameter("acc_noise_psd", 0.1225, "m2/s3", "Process noise of the velocity: accelerometer noise density squared as the filter assumes it (PX4 EKF2_ACC_NOISE 0.35 m/s2/sqrt(Hz), covering what the model leaves out)").min(0.0),
        ACC_WALK_PSD = V::parameter("acc_bias_walk_psd", 9.0e-6, "m2/s5", "Process noise of the accelerometer bias, density squared (PX4 EKF2_ACC_B_NOISE 3e-3)").min(0.0),
        GYRO_NOISE_PSD = V::parameter("gyro_noise_psd", 2.25e-4, "rad2/s", "Process noise of the attitude: gyroscope noise density squared as the filter assumes it (PX4 EKF2_GYR_NOISE 0.015)").min(0.0),
        GYRO_WALK_PSD = V::parameter("gyro_bias_walk_psd", 1.0e-6, "rad2/s3", "Process noise of the gyroscope bias, density squared (PX4 EKF2_GYR_B_NOISE 1e-3)").min(0.0),
        POSE_POS_NOISE = V::parameter("pose_position_noise", 5.0e-4, "m", "Assumed pose position noise per axis, standard deviation").min(0.0),
        POSE_ATT_NOISE = V::parameter("pose_attitude_noise", 1.745e-3, "rad", "Assumed pose attitude noise per axis, standard deviation").min(0.0),
        VEL_SD = V::parameter("initial_velocity_sd", 1.0, "m/s", "Initial velocity uncertainty, standard deviation per axis").min(0.0),
        ACC_BIAS_SD = V::parameter("initial_acc_bias_sd", 0.2, "m/s2", "Initial accelerometer bias uncertainty, standard deviation per axis").min(0.0),
        GYRO_BIAS_SD = V::parameter("initial_gyro_bias_sd", 0.02, "rad/s", "Initial gyroscope bias uncertainty, standard deviation per axis").min(0.0),
        MAX_REJECTIONS = V::parameter("max_rejections", 100.0, "", "Pose measurements in a row the innovation test may reject before the filter fails").integer().min(0.0),
        POSE_LATENCY = V::parameter("pose_latency", 0.0, "", "Samples T the pose measurements are late (the sensors' pose_latency): the filter fuses each at its time and propagates the estimate to now (at most 1000)").integer().min(0.0),
        ACC_X_IN = V::input("acc_x", 0.0, "m/s2", "Accelerometer: mean specific force x over the sample interval (body), the sensors' acc_x"),
        ACC_Y_IN = V::input("acc_y", 0.0, "m/s2", "Accelerometer: mean specific force y (body)"),
        ACC_Z_IN = V::input("acc_z", vehicle::GRAVITY, "m/s2", "Accelerometer: mean specific force z (body; the start values are a vehicle at rest, level, at T = 0.01 s)"),
        GYRO_X_IN = V::input("gyro_x", 0.0, "rad/s", "Gyroscope: body rate about x at the sample time"),
        GYRO_Y_IN = V::input("gyro_y", 0.0, "rad/s", "Gyroscope: body rate about y"),
        GYRO_Z_IN = V::input("gyro_z", 0.0, "rad/s", "Gyroscope: body rate about z"),
        ANGLE_X_IN = V::input("delta_angle_x", 0.0, "rad", "Gyroscope: delta angle x over the sample interval (body axes of its start)"),
        ANGLE_Y_IN = V::input("delta_angle_y", 0.0, "rad", "Gyroscope: delta angle y"),
        ANGLE_Z_IN = V::input("delta_angle_z", 0.0, "rad", "Gyroscope: delta angle z"),
        DPOS_X_IN = V::input("delta_position_x", 0.0, "m", "Accelerometer: position increment x over the sample interval (body axes of its start)"),
        DPOS_Y_IN = V::input("delta_position_y", 0.0, "m", "Accelerometer: position increment y"),
        DPOS_Z_IN = V::input("delta_position_z", vehicle::GRAVITY * 0.01 * 0.01 / 2.0, "m", "Accelerometer: position increment z"),
        POS_X_IN = V::input("pos_x", 0.0, "m", "Pose sensor: position x"),
        POS_Y_IN = V::input("pos_y", 0.0, "m", "Pose sensor: position y"),
        POS_Z_IN = V::input("pos_z", 0.0, "m", "Pose sensor: position z"),
        ATT_QW_IN = V::input("att_qw", 1.0, "1", "Pose sensor: attitude quaternion, scalar part"),
        ATT_QX_IN = V::input("att_qx", 0.0, "1", "Pose sensor: attitude quaternion, x part"),
        ATT_QY_IN = V::input("att_qy", 0.0, "1", "Pose sensor: attitude quaternion, y part"),
        ATT_QZ_IN = V::input("att_qz", 0.0, "1", "Pose sensor: attitude quaternion, z part"),
        POSE_COUNT_IN = V::input("pose_count", 0.0, "", "Pose sensor: measurements so far (a new one when it changes)").integer(),
        X = V::output("x", "m", "Estimated position x (inertial)").feedthrough(),
        Y = V::output("y", "m", "Estimated position y").feedthrough(),
        Z = V::output("z", "m", "Estimated position z (up)").feedthrough(),
        VX = V::output("vx", "m/s", "Estimated velocity x (inertial)").feedthrough(),
        VY = V::output("vy", "m/s", "Estimated velocity y").feedthrough(),
        VZ = V::output("vz", "m/s", "Estimated velocity z").feedthrough(),
        QW = V::output("qw", "1", "Estimated attitude quaternion, scalar part (body to inertial)").feedthrough(),
        QX = V::output("qx", "1", "Estimated attitude quaternion, x part").feedthrough(),
        QY = V::output("qy", "1", "Estimated attitude quaternion, y part").feedthrough(),
        QZ = V::output("qz", "1", "Estimated attitude quaternion, z part").feedthrough(),
        PHI = V::output("phi", "rad", "Estimated roll (Z-Y-X Euler)").feedthrough(),
        THETA = V::output("theta", "rad", "Estimated pitch").feedthrough(),
        PSI = V::output("psi", "rad", "Estimated yaw").feedthrough(),
        PHI_DOT = V::output("phi_dot", "rad/s", "Estimated roll rate (Euler)").feedthrough(),
        THETA_DOT = V::output("theta_dot", "rad/s", "Estimated pitch rate (Euler)").feedthrough(),
        PSI_DOT = V::output("psi_dot", "rad/s", "Estimated yaw rate (Euler)").feedthrough(),
        P = V::output("p", "rad/s", "Estimated body rate about x (gyroscope less the estimated bias)").feedthrough(),
        Q = V::output("q", "rad/s", "Estimated body rate about y").feedthrough(),
        R = V::output("r", "rad/s", "Estimated body rate about z").feedthrough(),
        ACC_BIAS_X = V::output("acc_bias_x", "m/s2", "Estimated accelerometer bias x").feedthrough(),
        ACC_BIAS_Y = V::output("acc_bias_y", "m/s2", "Estimated accelerometer bias y").feedthrough(),
        ACC_BIAS_Z = V::output("acc_bias_z", "m/s2", "Estimated accelerometer bias z").feedthrough(),
        GYRO_BIAS_X = V::output("gyro_bias_x", "rad/s", "Estimated gyroscope bias x").feedthrough(),
        GYRO_BIAS_Y = V::output("gyro_bias_y", "rad/s", "Estimated gyroscope bias y").feedthrough(),
        GYRO_BIAS_Z = V::output("gyro_bias_z", "rad/s", "Estimated gyroscope bias z").feedthrough(),
        VAR_X = V::output("var_x", "m2", "Covariance of the position error x").feedthrough(),
        VAR_Y = V::output("var_y", "m2", "Covariance of the position error y").feedthrough(),
        VAR_Z = V::output("var_z", "m2", "Covariance of the position error z").feedthrough(),
        VAR_VX = V::output("var_vx", "m2/s2", "Covariance of the velocity error x").feedthrough(),
        VAR_VY = V::output("var_vy", "m2/s2", "Covariance of the velocity error y").feedthrough(),
        VAR_VZ = V::output("var_vz", "m2/s2", "Covariance of the velocity error z").feedthrough(),
        VAR_AX = V::output("var_att_x", "rad2", "Covariance of the attitude error about body x").feedthrough(),
        VAR_AY = V::output("var_att_y", "rad2", "Covariance of the attitude error about body y").feedthrough(),
        VAR_AZ = V::output("var_att_z", "rad2", "Covariance of the attitude error about body z").feedthrough(),
        VAR_BAX = V::output("var_acc_bias_x", "m2/s4", "Covariance of the accelerometer bias error x").feedthrough(),
        VAR_BAY = V::output("var_acc_bias_y", "m2/s4", "Covariance of the accelerometer bias error y").feedthrough(),
        VAR_BAZ = V::output("var_acc_bias_z", "m2/s4", "Covariance of the accelerometer bias error z").feedthrough(),
        VAR_BGX = V::output("var_gyro_bias_x", "rad2/s2", "Covariance of the gyroscope bias error x").feedthrough(),
        VAR_BGY = V::output("var_gyro_bias_y", "rad2/s2", "Covariance of the gyroscope bias error y").feedthrough(),
        VAR_BGZ = V::output("var_gyro_bias_z", "rad2/s2", "Covariance of the gyroscope bias error z").feedthrough(),
        NIS = V::output("nis", "1", "Normalised innovation squared of the last pose measurement (gate 22.46)").feedthrough(),
        STATUS = V::output("status", "", "0: tracking; 1: the last pose measurement was rejected").integer().feedthrough(),
    }
}

use vars::*;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EstimatorFmu {
    /// The filter at the time the pose measurements are of (`latency` samples back: the
    /// delayed horizon), and the IMU reports of the samples since, oldest first.
    lagged: Ekf,
    imu: VecDeque<Increment>,
    latency: usize,
    /// The pose count of the last committed sample and the interval from it to the next.
    last_count: i32,
    interval: f64,
    /// Samples committed.
    samples: u64,
    sampling: fmi2_export::Sampling,
    /// The filter advanced by the inputs the outputs were last computed from, for the step to
    /// commit without computing it again (a function of the state and those inputs: not part
    /// of the serialised state).
    #[serde(skip)]
    ahead: Option<Ahead>,
}

/// The filter after one communication point's inputs ([`EstimatorFmu::advanced`]) and the
/// inputs it took.
#[derive(Clone, Debug, PartialEq)]
struct Ahead {
    inputs: Inputs,
    lagged: Ekf,
    imu: VecDeque<Increment>,
}

/// The inputs the filter reads: the IMU's report, the pose and the pose count.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Inputs {
    imu: [f64; 9],
    pose: [f64; 7],
    count: i32,
}

impl Inputs {
    fn of(v: &Values) -> Inputs {
        let mut imu = [0.0; 9];
        imu[..3].copy_from_slice(&v.reals::<3>(ACC_X_IN));
        imu[3..6].copy_from_slice(&v.reals::<3>(ANGLE_X_IN));
        imu[6..].copy_from_slice(&v.reals::<3>(DPOS_X_IN));
        let mut pose = [0.0; 7];
        pose[..3].copy_from_slice(&v.reals::<3>(POS_X_IN));
        pose[3..].copy_from_slice(&v.reals::<4>(ATT_QW_IN));
        Inputs { imu, pose, count: v.int(POSE_COUNT_IN) }
    }
}

/// Samples of pose latency the filter may compensate.
pub const MAX_LATENCY: usize = 1000;

/// The sensors' report of the interval `dt` that ends now.
fn increment(v: &Values, dt: f64) -> Increment {
    Increment {
        force: Vector3::from(v.reals::<3>(ACC_X_IN)),
        angle: Vector3::from(v.reals::<3>(ANGLE_X_IN)),
        position: Vector3::from(v.reals::<3>(DPOS_X_IN)),
        dt,
    }
}

fn measured_pose(v: &Values) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let [w, x, y, z] = v.reals::<4>(ATT_QW_IN);
    (Vector3::from(v.reals::<3>(POS_X_IN)), UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)))
}

impl EstimatorFmu {
    /// The filter after the current communication point's inputs: (the delayed horizon, the IMU
    /// inputs since, the estimate now). The horizon moves one sample and takes a new pose
    /// measurement (which is of its time); the estimate is the horizon propagated through the
    /// IMU inputs since.
    fn advanced(&self, v: &Values) -> Result<(Ekf, VecDeque<Increment>, Ekf), String> {
        let (mut lagged, mut imu) = (self.lagged.clone(), self.imu.clone());
        if self.samples > 0 {
            imu.push_back(increment(v, self.interval));
            if imu.len() > self.latency {
                if let Some(oldest) = imu.pop_front() {
                    lagged.predict(&oldest);
                }
            }
            if v.int(POSE_COUNT_IN) != self.last_count {
                let (p, q) = measured_pose(v);
                lagged.update(&p, &q)?;
            }
        }
        lagged.check()?;
        let mut now = lagged.clone();
        for i in &imu {
            now.predict(i);
        }
        now.check()?;
        Ok((lagged, imu, now))
    }
}

impl Model for EstimatorFmu {
    const IDENTIFIER: &'static str = "estimator";
    const DESCRIPTION: &'static str =
        "State estimator: an error-state EKF fusing the IMU with the pose sensor (position, velocity, attitude, rates, IMU biases), outputs named like the plant's state";
    const VARIABLES: &'static [Variable] = VARIABLES;
    /// It samples at its period `T` ([`fmi2_export::Sampling`]).
    const VARIABLE_STEP: bool = false;

    fn new(v: &mut Values, experiment: &Experiment) -> Result<Self, ModelError> {
        let sampling = fmi2_export::Sampling::new(v.real(SAMPLE_TIME), experiment, "T")?;
        let k = v.real(NOISE_SCALE);
        let settings = EkfSettings {
            acc_noise_psd: v.real(ACC_NOISE_PSD),
            gyro_noise_psd: v.real(GYRO_NOISE_PSD),
            acc_walk_psd: v.real(ACC_WALK_PSD),
            gyro_walk_psd: v.real(GYRO_WALK_PSD),
            position_noise: k * v.real(POSE_POS_NOISE),
            attitude_noise: k * v.real(POSE_ATT_NOISE),
            velocity_sd: v.real(VEL_SD),
            acc_bias_sd: v.real(ACC_BIAS_SD),
            gyro_bias_sd: v.real(GYRO_BIAS_SD),
            max_rejections: v.int(MAX_REJECTIONS).max(0) as u32,
        };
        let latency = v.int(POSE_LATENCY).max(0) as usize;
        if latency > MAX_LATENCY {
            return Err(ModelError::new(format!("'pose_latency' of {latency} samples is more than the {MAX_LATENCY} the filter compensates")));
        }
        let (p, q) = measured_pose(v);
        Ok(EstimatorFmu {
            lagged: Ekf::new(settings, p, q),
            imu: VecDeque::new(),
            latency,
            last_count: v.int(POSE_COUNT_IN),
            interval: sampling.period,
            samples: 0,
            sampling,
            ahead: None,
        })
    }

    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        if stored.lagged.settings != fresh.lagged.settings || stored.latency != fresh.latency || stored.imu.len() > fresh.latency {
            return Err(ModelError::new("stored state: the filter has other settings"));
        }
        stored.lagged.check().map_err(|e| ModelError::new(format!("stored state: {e}")))?;
        let inputs = stored.imu.iter().flat_map(|i| i.force.iter().chain(i.angle.iter()).chain(i.position.iter()).chain([&i.dt]));
        fmi2_export::all_finite("stored state: the IMU inputs", inputs.chain([&stored.interval]))?;
        Ok(EstimatorFmu { sampling: fresh.sampling, ..stored })
    }

    fn outputs(&mut self, _t: f64, v: &mut Values) -> Result<(), ModelError> {
        let (lagged, imu, e) = self.advanced(v).map_err(ModelError::new)?;
        self.ahead = Some(Ahead { inputs: Inputs::of(v), lagged, imu });
        let q = e.q.into_inner();
        let rates = Vector3::from(v.reals::<3>(GYRO_X_IN)) - e.gyro_bias;
        let euler = euler_from_quaternion(&q);
        v.set_reals(X, e.p.as_slice());
        v.set_reals(VX, e.v.as_slice());
        v.set_reals(QW, &[q.w, q.i, q.j, q.k]);
        v.set_reals(PHI, euler.as_slice());
        v.set_reals(PHI_DOT, euler_rates(&euler, &rates).as_slice());
        v.set_reals(P, rates.as_slice());
        v.set_reals(ACC_BIAS_X, e.acc_bias.as_slice());
        v.set_reals(GYRO_BIAS_X, e.gyro_bias.as_slice());
        let diagonal: [f64; 15] = std::array::from_fn(|i| e.cov[(i, i)]);
        v.set_reals(VAR_X, &diagonal);
        v.set_real(NIS, e.nis);
        v.set_int(STATUS, (e.rejected > 0) as i32);
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        if self.sampling.step(t, h, "T")? == fmi2_export::Sampled::Hold {
            return Ok(());
        }
        let (lagged, imu) = match self.ahead.take().filter(|a| a.inputs == Inputs::of(v)) {
            Some(a) => (a.lagged, a.imu),
            None => {
                let (lagged, imu, _) = self.advanced(v).map_err(ModelError::new)?;
                (lagged, imu)
            }
        };
        self.lagged = lagged;
        self.imu = imu;
        self.last_count = v.int(POSE_COUNT_IN);
        self.interval = h;
        self.samples += 1;
        Ok(())
    }
}
