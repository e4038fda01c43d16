//! An error-state extended Kalman filter (the multiplicative EKF of an IMU-driven navigation
//! filter, as in PX4's EKF2 and Solà's "Quaternion kinematics for the error-state Kalman
//! filter"): the nominal state is propagated with the IMU, the 15 errors
//! `δx = [δp, δv, δθ, δb_a, δb_g]` (attitude error in body axes, `q_true = q ⊗ exp(δθ)`) carry
//! the covariance, and a pose measurement corrects them.
//!
//! **Propagation** over one sample interval `dt` with the IMU's report of it (body axes of the
//! interval's start, [`crate::strapdown`]): the mean specific force `f̄_m`, the delta angle
//! `Δθ_m`, the position increment `Δr_m`, bias-corrected as `f = f̄_m - b_a`,
//! `θ = Δθ_m - b_g dt`, `Δr = Δr_m - b_a dt²/2`:
//! `p += v dt + R Δr - g e_z dt²/2`, `v += (R f - g e_z) dt`, `q = q ⊗ exp(θ)` (exact for
//! exact increments), and `P = Φ P Φ' + Q` with `Φ`: `δp += δv dt - R [Δr]× δθ - R δb_a dt²/2`,
//! `δv += -R [f]× δθ dt - R δb_a dt`, `δθ = exp(θ)' δθ - δb_g dt`, `δb` kept; `Q` the
//! integrated white noise of the IMU's densities: velocity `N_a² dt` (with `N_a² dt³/3` on
//! position and `N_a² dt²/2` between them), attitude `N_g² dt`, biases `K² dt`.
//!
//! **Update** with a pose `(p_m, q_m)`: innovation `y = [p_m - p, log(q⁻¹ ⊗ q_m)]`,
//! `H = [I 0 0 0 0; 0 0 I 0 0]`, `S = H P H' + R`; the normalised innovation squared
//! `y' S⁻¹ y` is gated at the chi-square 99.9 % point of 6 degrees of freedom (22.46): a
//! measurement beyond it is rejected, and more than `max_rejections` in a row is a failure. The
//! gain `K = P H' S⁻¹` corrects the errors, which are injected into the nominal state; the
//! covariance update is Joseph's form. A covariance that is not finite, not positive on its
//! diagonal or larger than the divergence bound is a failure too.

use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::strapdown::{Increment, Kinematics};

pub type Cov = SMatrix<f64, 15, 15>;

/// Error-state indices.
pub const POS: usize = 0;
pub const VEL: usize = 3;
pub const ATT: usize = 6;
pub const ACC_BIAS: usize = 9;
pub const GYRO_BIAS: usize = 12;

/// The chi-square 99.9 % point of 6 degrees of freedom.
pub const GATE_6DOF: f64 = 22.458;
/// Largest covariance diagonal entry before the filter counts as diverged.
pub const DIVERGED: f64 = 1e6;

/// What the filter assumes of its sensors and of the start.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EkfSettings {
    /// IMU densities squared: accelerometer and gyroscope white noise, their bias walks.
    pub acc_noise_psd: f64,
    pub gyro_noise_psd: f64,
    pub acc_walk_psd: f64,
    pub gyro_walk_psd: f64,
    /// Pose measurement noise per axis (m, rad).
    pub position_noise: f64,
    pub attitude_noise: f64,
    /// Initial standard deviations of velocity (m/s), accelerometer bias (m/s²) and gyroscope
    /// bias (rad/s); position and attitude start at the first measurement's noise.
    pub velocity_sd: f64,
    pub acc_bias_sd: f64,
    pub gyro_bias_sd: f64,
    /// Rejected measurements in a row that make the filter fail.
    pub max_rejections: u32,
}

/// Noise floors: a perfect sensor is modelled as a very good one (the filter's matrices stay
/// invertible).
const FLOOR_M: f64 = 1e-7;
const FLOOR_PSD: f64 = 1e-16;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ekf {
    pub settings: EkfSettings,
    pub p: Vector3<f64>,
    pub v: Vector3<f64>,
    pub q: UnitQuaternion<f64>,
    pub acc_bias: Vector3<f64>,
    pub gyro_bias: Vector3<f64>,
    pub cov: Cov,
    /// The last normalised innovation squared, and the rejections in a row.
    pub nis: f64,
    pub rejected: u32,
}

fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

impl Ekf {
    /// Start at a measured pose, at rest, with no bias.
    pub fn new(settings: EkfSettings, p: Vector3<f64>, q: UnitQuaternion<f64>) -> Ekf {
        let s = settings;
        let mut cov = Cov::zeros();
        let sd = [
            (POS, s.position_noise.max(FLOOR_M)),
            (VEL, s.velocity_sd),
            (ATT, s.attitude_noise.max(FLOOR_M)),
            (ACC_BIAS, s.acc_bias_sd.max(FLOOR_M)),
            (GYRO_BIAS, s.gyro_bias_sd.max(FLOOR_M)),
        ];
        for (at, sd) in sd {
            for i in 0..3 {
                cov[(at + i, at + i)] = sd * sd;
            }
        }
        Ekf { settings, p, v: Vector3::zeros(), q, acc_bias: Vector3::zeros(), gyro_bias: Vector3::zeros(), cov, nis: 0.0, rejected: 0 }
    }

    /// Propagate over the interval the IMU report `imu` covers.
    pub fn predict(&mut self, imu: &Increment) {
        let dt = imu.dt;
        let f = imu.force - self.acc_bias;
        let theta = imu.angle - self.gyro_bias * dt;
        let dr = imu.position - self.acc_bias * (0.5 * dt * dt);
        let r = self.q.to_rotation_matrix().into_inner();
        let corrected = Increment { force: f, angle: theta, position: dr, dt };
        let end = corrected.propagate(&Kinematics { position: self.p, velocity: self.v, attitude: self.q });
        (self.p, self.v, self.q) = (end.position, end.velocity, end.attitude);
        let turn = UnitQuaternion::from_scaled_axis(theta);
        let mut phi = Cov::identity();
        let block = |m: &mut Cov, row: usize, col: usize, b: &Matrix3<f64>| m.fixed_view_mut::<3, 3>(row, col).copy_from(b);
        block(&mut phi, POS, VEL, &(Matrix3::identity() * dt));
        block(&mut phi, POS, ATT, &(-r * skew(&dr)));
        block(&mut phi, POS, ACC_BIAS, &(-r * (0.5 * dt * dt)));
        block(&mut phi, VEL, ATT, &(-r * skew(&f) * dt));
        block(&mut phi, VEL, ACC_BIAS, &(-r * dt));
        block(&mut phi, ATT, ATT, &turn.to_rotation_matrix().into_inner().transpose());
        block(&mut phi, ATT, GYRO_BIAS, &(-Matrix3::identity() * dt));
        self.cov = phi * self.cov * phi.transpose() + self.process_noise(dt);
    }

    /// The process noise of one interval: the IMU's white noise and bias walks integrated.
    fn process_noise(&self, dt: f64) -> Cov {
        let s = &self.settings;
        let mut q = Cov::zeros();
        let acc = s.acc_noise_psd.max(FLOOR_PSD);
        for i in 0..3 {
            q[(POS + i, POS + i)] = acc * dt * dt * dt / 3.0;
            q[(POS + i, VEL + i)] = acc * dt * dt / 2.0;
            q[(VEL + i, POS + i)] = acc * dt * dt / 2.0;
        }
        for (at, psd) in [(VEL, acc), (ATT, s.gyro_noise_psd), (ACC_BIAS, s.acc_walk_psd), (GYRO_BIAS, s.gyro_walk_psd)] {
            for i in 0..3 {
                q[(at + i, at + i)] = psd.max(FLOOR_PSD) * dt;
            }
        }
        q
    }

    /// Correct with a measured pose; `Err` when the filter has failed.
    pub fn update(&mut self, p_m: &Vector3<f64>, q_m: &UnitQuaternion<f64>) -> Result<(), String> {
        let mut y = SVector::<f64, 6>::zeros();
        y.fixed_rows_mut::<3>(0).copy_from(&(p_m - self.p));
        y.fixed_rows_mut::<3>(3).copy_from(&(self.q.inverse() * q_m).scaled_axis());
        let mut h = SMatrix::<f64, 6, 15>::zeros();
        h.fixed_view_mut::<3, 3>(0, POS).copy_from(&Matrix3::identity());
        h.fixed_view_mut::<3, 3>(3, ATT).copy_from(&Matrix3::identity());
        let (sp, sa) = (self.settings.position_noise.max(FLOOR_M), self.settings.attitude_noise.max(FLOOR_M));
        let r = SMatrix::<f64, 6, 6>::from_diagonal(&SVector::<f64, 6>::from([sp * sp, sp * sp, sp * sp, sa * sa, sa * sa, sa * sa]));
        let s = h * self.cov * h.transpose() + r;
        let s_inv = s.try_inverse().ok_or("the innovation covariance is singular")?;
        self.nis = (y.transpose() * s_inv * y)[(0, 0)];
        if !(self.nis <= GATE_6DOF) {
            self.rejected += 1;
            if self.rejected > self.settings.max_rejections {
                return Err(format!(
                    "{} pose measurements in a row failed the innovation test (NIS {:.1} > {GATE_6DOF}): the estimate has lost the vehicle",
                    self.rejected, self.nis
                ));
            }
            return Ok(());
        }
        self.rejected = 0;
        let k = self.cov * h.transpose() * s_inv;
        let dx = k * y;
        let i_kh = Cov::identity() - k * h;
        self.cov = i_kh * self.cov * i_kh.transpose() + k * r * k.transpose();
        self.p += dx.fixed_rows::<3>(POS);
        self.v += dx.fixed_rows::<3>(VEL);
        self.q *= UnitQuaternion::from_scaled_axis(dx.fixed_rows::<3>(ATT).into_owned());
        self.acc_bias += dx.fixed_rows::<3>(ACC_BIAS);
        self.gyro_bias += dx.fixed_rows::<3>(GYRO_BIAS);
        self.check()
    }

    /// A covariance that is finite, positive on its diagonal and bounded.
    pub fn check(&self) -> Result<(), String> {
        for i in 0..15 {
            let d = self.cov[(i, i)];
            if !(d > 0.0 && d < DIVERGED) {
                return Err(format!("the filter diverged: covariance entry {i} is {d:e}"));
            }
        }
        if !self.p.iter().chain(self.v.iter()).all(|x| x.is_finite()) {
            return Err("the filter diverged: the estimate is not finite".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_distr::{Distribution, StandardNormal};
    use rand_xoshiro::rand_core::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    /// The report of an interval with a constant specific force and rate along the same axis.
    fn steady(f: Vector3<f64>, w: Vector3<f64>, dt: f64) -> Increment {
        Increment { force: f, angle: w * dt, position: f * (0.5 * dt * dt), dt }
    }

    pub fn settings() -> EkfSettings {
        EkfSettings {
            acc_noise_psd: 2.945e-6,
            gyro_noise_psd: 5.97e-8,
            acc_walk_psd: 1e-8,
            gyro_walk_psd: 4e-10,
            position_noise: 5e-4,
            attitude_noise: 1.745e-3,
            velocity_sd: 1.0,
            acc_bias_sd: 0.2,
            gyro_bias_sd: 0.02,
            max_rejections: 100,
        }
    }

    #[test]
    fn at_rest_the_filter_finds_the_biases_and_stays_put() {
        // a vehicle at rest, level, with constant sensor biases and no noise
        let (ba, bg) = (Vector3::new(0.1, -0.05, 0.08), Vector3::new(0.01, -0.02, 0.005));
        let mut e = Ekf::new(settings(), Vector3::zeros(), UnitQuaternion::identity());
        let f = Vector3::new(0.0, 0.0, vehicle::GRAVITY) + ba;
        for _ in 0..3000 {
            e.predict(&steady(f, bg, 0.01));
            e.update(&Vector3::zeros(), &UnitQuaternion::identity()).unwrap();
        }
        assert!((e.gyro_bias - bg).norm() < 1e-4, "gyro bias {:?}", e.gyro_bias);
        assert!((e.acc_bias.z - ba.z).abs() < 1e-3, "the vertical accelerometer bias {:?}", e.acc_bias);
        assert!(e.p.norm() < 1e-4 && e.v.norm() < 1e-3);
    }

    #[test]
    fn a_measurement_far_off_is_rejected_and_persistent_ones_fail_the_filter() {
        let mut e = Ekf::new(EkfSettings { max_rejections: 3, ..settings() }, Vector3::zeros(), UnitQuaternion::identity());
        let f = Vector3::new(0.0, 0.0, vehicle::GRAVITY);
        for _ in 0..50 {
            e.predict(&steady(f, Vector3::zeros(), 0.01));
            e.update(&Vector3::zeros(), &UnitQuaternion::identity()).unwrap();
        }
        let far = Vector3::new(5.0, 0.0, 0.0);
        for k in 0..3 {
            e.predict(&steady(f, Vector3::zeros(), 0.01));
            e.update(&far, &UnitQuaternion::identity()).unwrap();
            assert_eq!(e.rejected, k + 1);
            assert!(e.p.norm() < 1e-2, "a rejected measurement moved the estimate");
        }
        e.predict(&steady(f, Vector3::zeros(), 0.01));
        let err = e.update(&far, &UnitQuaternion::identity()).unwrap_err();
        assert!(err.contains("4 pose measurements in a row failed the innovation test"), "{err}");
    }

    #[test]
    fn the_normalised_estimation_error_is_consistent_over_seeds() {
        // a vehicle turning at a constant rate with a constant specific force, the sensors of
        // the settings: the average NEES of position, velocity and attitude over 50 seeds lies
        // in the two-sided 95 % chi-square bounds of 9 x 50 degrees of freedom
        let s = settings();
        let dt = 0.01;
        let (mut nees_sum, runs) = (0.0, 50);
        for seed in 0..runs {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
            let mut n = move || -> f64 { StandardNormal.sample(&mut rng) };
            let w_true = Vector3::new(0.0, 0.0, 0.3);
            let f_true = Vector3::new(0.0, 0.0, vehicle::GRAVITY);
            let (mut p, v, mut q) = (Vector3::<f64>::zeros(), Vector3::<f64>::zeros(), UnitQuaternion::<f64>::identity());
            let noisy = |x: Vector3<f64>, sd: f64, n: &mut dyn FnMut() -> f64| x + Vector3::new(n(), n(), n()) * sd;
            let mut e = Ekf::new(s, p, q);
            for _ in 0..2000 {
                // the IMU's report: white noise of the densities over the interval, and the
                // scrolling part's own (what of the double integral the single one leaves)
                let fm = noisy(f_true, (s.acc_noise_psd / dt).sqrt(), &mut n);
                let wm = noisy(w_true, (s.gyro_noise_psd / dt).sqrt(), &mut n);
                let mut imu = steady(fm, wm, dt);
                imu.position = noisy(imu.position, (s.acc_noise_psd * dt * dt * dt / 12.0).sqrt(), &mut n);
                e.predict(&imu);
                q *= UnitQuaternion::from_scaled_axis(w_true * dt);
                p += v * dt;
                let pm = noisy(p, s.position_noise, &mut n);
                let qm = q * UnitQuaternion::from_scaled_axis(Vector3::new(n(), n(), n()) * s.attitude_noise);
                e.update(&pm, &qm).unwrap();
            }
            let mut err = SVector::<f64, 9>::zeros();
            err.fixed_rows_mut::<3>(0).copy_from(&(p - e.p));
            err.fixed_rows_mut::<3>(3).copy_from(&(v - e.v));
            err.fixed_rows_mut::<3>(6).copy_from(&(e.q.inverse() * q).scaled_axis());
            let idx = [0, 1, 2, 3, 4, 5, 6, 7, 8];
            let sub = SMatrix::<f64, 9, 9>::from_fn(|i, j| e.cov[(idx[i], idx[j])]);
            nees_sum += (err.transpose() * sub.try_inverse().unwrap() * err)[(0, 0)];
        }
        let mean = nees_sum / runs as f64;
        // chi-square(450) / 50: 95 % two-sided bounds 392.1/50 and 511.7/50
        assert!((392.1 / 50.0..=511.7 / 50.0).contains(&mean), "average NEES {mean} outside [7.84, 10.23] for 9 degrees of freedom");
    }
}
