//! The `sensors` FMU: an IMU ([`Triad`] accelerometer and gyroscope) and a motion-capture pose
//! sensor ([`PoseSensor`]) on the plant's true state, sampled once per communication step of
//! `T` (docs/MODEL.md §12).
//!
//! Defaults from real parts: the IMU is a Bosch BMI088 (the IMU of common flight controllers;
//! datasheet BST-BMI088-DS001): accelerometer 175 µg/√Hz, ±24 g, 16 bit, zero-g offset 20 mg;
//! gyroscope 0.014 °/s/√Hz, ±2000 °/s, 16 bit, zero-rate offset 1 °/s. The datasheet gives no
//! bias random walk; ours (1e-4 m/s³/√Hz, 2e-5 rad/s²/√Hz) is of the order of such a part's bias
//! instability. The scale-factor errors (0.5 %, 1 %) are of the order of the datasheet's
//! sensitivity tolerance. The pose sensor is a motion-capture system of the Vicon or OptiTrack
//! class: 0.5 mm and 0.1° per axis, 100 Hz, no latency. Noise densities are given squared
//! (power spectral densities, whose units have whole exponents: N² in m²/s³ for 175 µg/√Hz).
//! `noise_scale` multiplies every random error figure (the densities, the turn-on biases, the
//! scale errors and the pose noise).
//!
//! Timing: at each communication point `t_k` the IMU reports the interval since the last
//! sample `t_(k-1)` as a strapdown IMU does ([`crate::strapdown`]): the mean specific force, the
//! delta angle and the position increment, integrated exactly from the true kinematics at the
//! interval's ends (the plant's position, velocity and attitude), and the gyroscope's rate at
//! `t_k`. The accelerometer and the delta angle carry the triads' errors of the sample (the
//! delta angle as `T` times the mean rate measured with the gyroscope's draw), the position
//! increment the accelerometer's errors through `f̄ T²/2` plus, for its scrolling part, the
//! scale error and its own white noise (`N² T³ / 12`: what of the double integral of white
//! noise its single integral does not explain). The pose sensor samples `t_k`. Every output at
//! `t_k` depends on the plant's state at `t_k` only, which depends on no input of the plant at
//! `t_k`: a Gauss–Seidel master resolves the loop without an algebraic loop. Before the first
//! step the accelerometer reports the specific force of `t0` (from the plant's acceleration)
//! and the increments are zero. A Jacobi master reads the outputs before it sets the new
//! inputs: while the inputs are those of the last sample, the IMU reports the interval that
//! ended there (a step late, as every link of a Jacobi loop is), not an empty one.
//!
//! Steps: [`fmi2_export::Sampling`]'s rule, with the period `T` (a step of `T` or the shorter
//! last one to the stop time samples; a sliver or a step back onto the grid takes no sample).

use fmi2_export::{Experiment, Model, ModelError, Values, Variable};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use rand_xoshiro::rand_core::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

use rand_distr::{Distribution, StandardNormal};

use crate::imu::{Triad, TriadSpec};
use crate::pose::{Pose, PoseSensor, PoseSpec};
use crate::strapdown::{Increment, Kinematics};

pub mod vars {
    use fmi2_export::Variable as V;
    fmi2_export::variables! {
        SEED = V::parameter("seed", 0.0, "", "Seed of the noise (xoshiro256++); the accelerometer, the gyroscope, the pose sensor and the position increment draw from streams derived from it").integer().min(0.0),
        NOISE_SCALE = V::parameter("noise_scale", 1.0, "1", "Multiplies every random error figure (noise densities, turn-on biases, scale errors, pose noise); 0: perfect sensors").min(0.0),
        SAMPLE_TIME = V::parameter("T", 0.01, "s", "Sample period of the IMU and the loop: every communication step is T (a shorter last step to the stop time samples; a sliver or a step back onto the sample grid does not)").min(0.0),
        ACC_NOISE_PSD = V::parameter("acc_noise_psd", 2.945e-6, "m2/s3", "Accelerometer white noise, density squared: N^2 with N = 1.716e-3 m/s2/sqrt(Hz) (BMI088: 175 ug/sqrt(Hz))").min(0.0),
        ACC_WALK_PSD = V::parameter("acc_bias_walk_psd", 1.0e-8, "m2/s5", "Accelerometer bias random walk, density squared: K^2 with K = 1e-4 m/s3/sqrt(Hz)").min(0.0),
        ACC_TURN_ON = V::parameter("acc_turn_on_bias", 0.196, "m/s2", "Accelerometer turn-on bias, standard deviation per axis (BMI088 zero-g offset: 20 mg)").min(0.0),
        ACC_SCALE = V::parameter("acc_scale_error", 0.005, "1", "Accelerometer scale-factor error, standard deviation per axis").min(0.0),
        ACC_RANGE = V::parameter("acc_range", 24.0 * 9.80665, "m/s2", "Accelerometer saturation: outputs clamped to +-range (BMI088: 24 g)").min(0.0),
        ACC_LSB = V::parameter("acc_resolution", 48.0 * 9.80665 / 65536.0, "m/s2", "Accelerometer quantisation step (16 bit over +-24 g); 0: none").min(0.0),
        GYRO_NOISE_PSD = V::parameter("gyro_noise_psd", 5.97e-8, "rad2/s", "Gyroscope white noise, density squared: N^2 with N = 2.443e-4 rad/s/sqrt(Hz) (BMI088: 0.014 deg/s/sqrt(Hz))").min(0.0),
        GYRO_WALK_PSD = V::parameter("gyro_bias_walk_psd", 4.0e-10, "rad2/s3", "Gyroscope bias random walk, density squared: K^2 with K = 2e-5 rad/s2/sqrt(Hz)").min(0.0),
        GYRO_TURN_ON = V::parameter("gyro_turn_on_bias", 0.017453, "rad/s", "Gyroscope turn-on bias, standard deviation per axis (BMI088 zero-rate offset: 1 deg/s)").min(0.0),
        GYRO_SCALE = V::parameter("gyro_scale_error", 0.01, "1", "Gyroscope scale-factor error, standard deviation per axis").min(0.0),
        GYRO_RANGE = V::parameter("gyro_range", 34.906585, "rad/s", "Gyroscope saturation: outputs clamped to +-range (BMI088: 2000 deg/s)").min(0.0),
        GYRO_LSB = V::parameter("gyro_resolution", 2.0 * 34.906585 / 65536.0, "rad/s", "Gyroscope quantisation step (16 bit over +-2000 deg/s); 0: none").min(0.0),
        POSE_POS_NOISE = V::parameter("pose_position_noise", 5.0e-4, "m", "Pose sensor: position noise per axis, standard deviation (motion capture: 0.5 mm)").min(0.0),
        POSE_ATT_NOISE = V::parameter("pose_attitude_noise", 1.745e-3, "rad", "Pose sensor: attitude noise per axis, standard deviation of a small rotation (0.1 deg)").min(0.0),
        POSE_RATE = V::parameter("pose_rate", 100.0, "Hz", "Pose sensor: measurements per second, held between (rounded to a whole number of samples T)").min(0.0),
        POSE_LATENCY = V::parameter("pose_latency", 0.0, "", "Pose sensor: samples T between the pose and its measurement (at most 10000)").integer().min(0.0),
        X = V::input("x", 0.0, "m", "True position x (inertial): the plant's x"),
        Y = V::input("y", 0.0, "m", "True position y (inertial)"),
        Z = V::input("z", 0.0, "m", "True position z (inertial, up)"),
        VX = V::input("vx", 0.0, "m/s", "True velocity x (inertial): the plant's vx"),
        VY = V::input("vy", 0.0, "m/s", "True velocity y (inertial)"),
        VZ = V::input("vz", 0.0, "m/s", "True velocity z (inertial, up)"),
        QW = V::input("qw", 1.0, "1", "True attitude quaternion, scalar part (body to inertial)"),
        QX = V::input("qx", 0.0, "1", "True attitude quaternion, x part"),
        QY = V::input("qy", 0.0, "1", "True attitude quaternion, y part"),
        QZ = V::input("qz", 0.0, "1", "True attitude quaternion, z part"),
        P = V::input("p", 0.0, "rad/s", "True body rate about x"),
        Q = V::input("q", 0.0, "rad/s", "True body rate about y"),
        R = V::input("r", 0.0, "rad/s", "True body rate about z"),
        AX = V::input("ax", 0.0, "m/s2", "True acceleration x (inertial): the accelerometer's output before the first step"),
        AY = V::input("ay", 0.0, "m/s2", "True acceleration y (inertial)"),
        AZ = V::input("az", 0.0, "m/s2", "True acceleration z (inertial, up)"),
        ACC_X = V::output("acc_x", "m/s2", "Accelerometer: mean specific force x over the last sample interval (body axes of its start)").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]).initially_depends_on(&[AX, AY, AZ]),
        ACC_Y = V::output("acc_y", "m/s2", "Accelerometer: mean specific force y").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]).initially_depends_on(&[AX, AY, AZ]),
        ACC_Z = V::output("acc_z", "m/s2", "Accelerometer: mean specific force z (+g at rest, level)").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]).initially_depends_on(&[AX, AY, AZ]),
        GYRO_X = V::output("gyro_x", "rad/s", "Gyroscope: body rate about x at the sample time").depends_on(&[P, Q, R]),
        GYRO_Y = V::output("gyro_y", "rad/s", "Gyroscope: body rate about y").depends_on(&[P, Q, R]),
        GYRO_Z = V::output("gyro_z", "rad/s", "Gyroscope: body rate about z").depends_on(&[P, Q, R]),
        ANGLE_X = V::output("delta_angle_x", "rad", "Gyroscope: delta angle x over the last sample interval (rotation vector, body axes of its start); 0 before the first step").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]),
        ANGLE_Y = V::output("delta_angle_y", "rad", "Gyroscope: delta angle y").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]),
        ANGLE_Z = V::output("delta_angle_z", "rad", "Gyroscope: delta angle z").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]),
        DPOS_X = V::output("delta_position_x", "m", "Accelerometer: position increment x over the last sample interval (double integral of the specific force, body axes of its start); 0 before the first step").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]),
        DPOS_Y = V::output("delta_position_y", "m", "Accelerometer: position increment y").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]),
        DPOS_Z = V::output("delta_position_z", "m", "Accelerometer: position increment z").depends_on(&[X, Y, Z, VX, VY, VZ, QW, QX, QY, QZ]),
        POS_X = V::output("pos_x", "m", "Pose sensor: position x (inertial), held between measurements").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        POS_Y = V::output("pos_y", "m", "Pose sensor: position y").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        POS_Z = V::output("pos_z", "m", "Pose sensor: position z (up)").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        ATT_QW = V::output("att_qw", "1", "Pose sensor: attitude quaternion, scalar part").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        ATT_QX = V::output("att_qx", "1", "Pose sensor: attitude quaternion, x part").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        ATT_QY = V::output("att_qy", "1", "Pose sensor: attitude quaternion, y part").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        ATT_QZ = V::output("att_qz", "1", "Pose sensor: attitude quaternion, z part").depends_on(&[X, Y, Z, QW, QX, QY, QZ]),
        POSE_COUNT = V::output("pose_count", "", "Pose measurements so far (a new one when it changes)").integer(),
        ACC_BIAS_X = V::output("acc_bias_x", "m/s2", "The accelerometer's true bias x (for judging an estimator)"),
        ACC_BIAS_Y = V::output("acc_bias_y", "m/s2", "The accelerometer's true bias y"),
        ACC_BIAS_Z = V::output("acc_bias_z", "m/s2", "The accelerometer's true bias z"),
        GYRO_BIAS_X = V::output("gyro_bias_x", "rad/s", "The gyroscope's true bias x"),
        GYRO_BIAS_Y = V::output("gyro_bias_y", "rad/s", "The gyroscope's true bias y"),
        GYRO_BIAS_Z = V::output("gyro_bias_z", "rad/s", "The gyroscope's true bias z"),
    }
}

use vars::*;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorsFmu {
    acc: Triad,
    gyro: Triad,
    pose: PoseSensor,
    /// The white noise of the position increment's scrolling part (m), drawn ahead, and its
    /// stream.
    scrolling_noise: [f64; 3],
    scrolling_rng: Xoshiro256PlusPlus,
    /// The true kinematics of the last two samples with the interval that followed each,
    /// newest last; `None` before the steps that took them.
    samples: [Option<(Kinematics, f64)>; 2],
    sampling: fmi2_export::Sampling,
}

fn triad(v: &Values, name: &str, first: [u32; 6], scale: f64) -> Result<TriadSpec, ModelError> {
    let [psd, walk, turn_on, scale_error, range, lsb] = first.map(|vr| v.real(vr));
    let spec = TriadSpec { noise_density: psd.max(0.0).sqrt(), bias_walk: walk.max(0.0).sqrt(), turn_on_bias: turn_on, scale_error, range, resolution: lsb };
    spec.scaled(scale).validated(name).map_err(ModelError::new)
}

/// The true pose in the inputs.
fn pose_of(v: &Values) -> Pose {
    Pose { position: v.reals::<3>(X), attitude: v.reals::<4>(QW) }
}

/// The specific force in body axes (m/s²) from the inputs' acceleration: R' (a + g e_z).
fn specific_force(v: &Values) -> Vector3<f64> {
    attitude_of(v).inverse() * (Vector3::from(v.reals::<3>(AX)) + Vector3::new(0.0, 0.0, vehicle::GRAVITY))
}

fn attitude_of(v: &Values) -> UnitQuaternion<f64> {
    let [w, x, y, z] = v.reals::<4>(QW);
    UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z))
}

fn kinematics_of(v: &Values) -> Kinematics {
    Kinematics { position: Vector3::from(v.reals::<3>(X)), velocity: Vector3::from(v.reals::<3>(VX)), attitude: attitude_of(v) }
}

impl SensorsFmu {
    /// Streams per error source, one seed.
    fn streams(seed: u64) -> [Xoshiro256PlusPlus; 4] {
        let mut base = Xoshiro256PlusPlus::seed_from_u64(seed);
        std::array::from_fn(|_| {
            let r = base.clone();
            base.jump();
            r
        })
    }

    fn draw_scrolling_noise(&mut self) {
        let dt = self.sampling.period;
        let sd = self.acc.spec().noise_density * (dt * dt * dt / 12.0).sqrt();
        for n in &mut self.scrolling_noise {
            let w: f64 = StandardNormal.sample(&mut self.scrolling_rng);
            *n = sd * w;
        }
    }

    /// The IMU's report of the interval that ends at the inputs' time (see the module doc).
    fn measured(&self, v: &Values) -> Increment {
        let Some((start, end, dt)) = self.interval(v) else {
            let force = Vector3::from(self.acc.measure(specific_force(v).into()));
            return Increment { force, angle: Vector3::zeros(), position: Vector3::zeros(), dt: 0.0 };
        };
        let truth = Increment::between(&start, &end, dt);
        let force = Vector3::from(self.acc.measure(truth.force.into()));
        let angle = Vector3::from(self.gyro.measure((truth.angle / dt).into())) * dt;
        let scale = Vector3::from(self.acc.scale_errors()).add_scalar(1.0);
        let scrolling = truth.scrolling().component_mul(&scale) + Vector3::from(self.scrolling_noise);
        Increment { force, angle, position: force * (0.5 * dt * dt) + scrolling, dt }
    }

    /// The interval to report, `(start, end, length)`: from the last sample to the inputs now,
    /// or, when the inputs are still those of the last sample (a Jacobi master reads outputs
    /// before it sets the new inputs), the interval that ended at it. `None` before the first
    /// step, and at the first while the inputs are still those of the start.
    fn interval(&self, v: &Values) -> Option<(Kinematics, Kinematics, f64)> {
        let (last, dt) = self.samples[1]?;
        let now = kinematics_of(v);
        if now != last {
            return Some((last, now, dt));
        }
        self.samples[0].map(|(before, dt_before)| (before, last, dt_before))
    }
}

impl Model for SensorsFmu {
    const IDENTIFIER: &'static str = "sensors";
    const DESCRIPTION: &'static str =
        "Simulated sensing: a BMI088-class IMU (specific force and body rates with white noise, bias random walk, turn-on bias, scale error, saturation, quantisation) and a motion-capture pose sensor (noise, rate, latency), seeded";
    const VARIABLES: &'static [Variable] = VARIABLES;
    /// It samples at its period `T` ([`fmi2_export::Sampling`]).
    const VARIABLE_STEP: bool = false;

    fn new(v: &mut Values, experiment: &Experiment) -> Result<Self, ModelError> {
        let sampling = fmi2_export::Sampling::new(v.real(SAMPLE_TIME), experiment, "T")?;
        let period = sampling.period;
        let k = v.real(NOISE_SCALE);
        let acc = triad(v, "acc", [ACC_NOISE_PSD, ACC_WALK_PSD, ACC_TURN_ON, ACC_SCALE, ACC_RANGE, ACC_LSB], k)?;
        let gyro = triad(v, "gyro", [GYRO_NOISE_PSD, GYRO_WALK_PSD, GYRO_TURN_ON, GYRO_SCALE, GYRO_RANGE, GYRO_LSB], k)?;
        let rate = v.real(POSE_RATE);
        if !(rate.is_finite() && rate > 0.0) {
            return Err(ModelError::new(format!("'pose_rate' must be a positive number of measurements per second, got {rate}")));
        }
        let pose = PoseSpec {
            position_noise: v.real(POSE_POS_NOISE),
            attitude_noise: v.real(POSE_ATT_NOISE),
            every: (1.0 / (rate * period)).round().max(1.0) as u64,
            latency: v.int(POSE_LATENCY).max(0) as usize,
        }
        .scaled(k)
        .validated()
        .map_err(ModelError::new)?;
        let [ra, rg, rp, rs] = Self::streams(v.int(SEED) as u64);
        let mut m = SensorsFmu {
            acc: Triad::new(acc, period, ra),
            gyro: Triad::new(gyro, period, rg),
            pose: PoseSensor::new(pose, rp),
            scrolling_noise: [0.0; 3],
            scrolling_rng: rs,
            samples: [None, None],
            sampling,
        };
        m.draw_scrolling_noise();
        Ok(m)
    }

    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        fresh.acc.accepts(&stored.acc).map_err(|e| ModelError::new(format!("stored state: accelerometer: {e}")))?;
        fresh.gyro.accepts(&stored.gyro).map_err(|e| ModelError::new(format!("stored state: gyroscope: {e}")))?;
        fresh.pose.accepts(&stored.pose).map_err(|e| ModelError::new(format!("stored state: {e}")))?;
        fmi2_export::all_finite("stored state: the position increment's noise", &stored.scrolling_noise)?;
        for (k, dt) in stored.samples.iter().flatten() {
            let values = k.position.iter().chain(k.velocity.iter()).chain(k.attitude.coords.iter()).chain([dt]);
            fmi2_export::all_finite("stored state: the last samples' kinematics", values)?;
        }
        Ok(SensorsFmu { sampling: fresh.sampling, ..stored })
    }

    fn outputs(&mut self, _t: f64, v: &mut Values) -> Result<(), ModelError> {
        let imu = self.measured(v);
        v.set_reals(ACC_X, imu.force.as_slice());
        v.set_reals(ANGLE_X, imu.angle.as_slice());
        v.set_reals(DPOS_X, imu.position.as_slice());
        v.set_reals(GYRO_X, &self.gyro.measure(v.reals::<3>(P)));
        let (m, count) = self.pose.output(pose_of(v));
        v.set_reals(POS_X, &m.position);
        v.set_reals(ATT_QW, &m.attitude);
        v.set_int(POSE_COUNT, count.min(i32::MAX as u64) as i32);
        v.set_reals(ACC_BIAS_X, &self.acc.bias());
        v.set_reals(GYRO_BIAS_X, &self.gyro.bias());
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        if self.sampling.step(t, h, "T")? == fmi2_export::Sampled::Hold {
            return Ok(());
        }
        self.samples = [self.samples[1], Some((kinematics_of(v), h))];
        self.acc.advance();
        self.gyro.advance();
        self.draw_scrolling_noise();
        self.pose.advance(pose_of(v));
        Ok(())
    }
}
