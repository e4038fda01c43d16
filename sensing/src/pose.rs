//! A position and attitude sensor of the motion-capture kind: at `rate` it measures the pose
//! the vehicle had `latency` loop samples earlier, with white noise on each position axis
//! (`sigma_p`, m) and a small rotation of white noise per axis (`sigma_a`, rad) on the attitude,
//! and holds the measurement until the next one; a counter says when a new one arrived.
//!
//! Before the vehicle has a pose `latency` samples old (the first samples of a run), the sensor
//! sees the oldest pose it has, the initial one.

use std::collections::VecDeque;

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// Loop samples of latency the sensor may have (bounded memory).
pub const MAX_LATENCY: usize = 10_000;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseSpec {
    /// Position noise per axis (m, standard deviation).
    pub position_noise: f64,
    /// Attitude noise per axis (rad, standard deviation of a small rotation).
    pub attitude_noise: f64,
    /// Loop samples between two measurements (1: every sample).
    pub every: u64,
    /// Loop samples between the pose and its measurement.
    pub latency: usize,
}

impl PoseSpec {
    /// The spec with the noise figures multiplied by `k`.
    pub fn scaled(self, k: f64) -> PoseSpec {
        PoseSpec { position_noise: k * self.position_noise, attitude_noise: k * self.attitude_noise, ..self }
    }

    pub fn validated(self) -> Result<PoseSpec, String> {
        for (key, v) in [("pose_position_noise", self.position_noise), ("pose_attitude_noise", self.attitude_noise)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("'{key}' must be a finite number >= 0, got {v}"));
            }
        }
        if self.every == 0 {
            return Err("the pose sensor's rate must give at least one loop sample between measurements".into());
        }
        if self.latency > MAX_LATENCY {
            return Err(format!("'pose_latency' of {} samples is more than the {MAX_LATENCY} the sensor keeps", self.latency));
        }
        Ok(self)
    }
}

/// A pose: position (m) and attitude (unit quaternion w, x, y, z, body to inertial).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub position: [f64; 3],
    pub attitude: [f64; 4],
}

/// The noise of one measurement, drawn ahead so that the outputs at one time are one value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Draw {
    position: [f64; 3],
    rotation: [f64; 3],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseSensor {
    spec: PoseSpec,
    /// Loop samples so far (the current one's index).
    sample: u64,
    /// The last `latency` poses, newest last.
    past: VecDeque<Pose>,
    next: Draw,
    held: Option<Pose>,
    count: u64,
    rng: Xoshiro256PlusPlus,
}

fn normal(rng: &mut Xoshiro256PlusPlus) -> f64 {
    StandardNormal.sample(rng)
}

impl PoseSensor {
    pub fn new(spec: PoseSpec, mut rng: Xoshiro256PlusPlus) -> PoseSensor {
        let next = Self::draw(&spec, &mut rng);
        PoseSensor { spec, sample: 0, past: VecDeque::new(), next, held: None, count: 0, rng }
    }

    fn draw(spec: &PoseSpec, rng: &mut Xoshiro256PlusPlus) -> Draw {
        Draw { position: std::array::from_fn(|_| spec.position_noise * normal(rng)), rotation: std::array::from_fn(|_| spec.attitude_noise * normal(rng)) }
    }

    /// Does the current sample take a measurement?
    fn measures_now(&self) -> bool {
        self.sample.is_multiple_of(self.spec.every)
    }

    /// The pose the sensor sees now, `latency` samples old (`now`: the current true pose).
    fn seen(&self, now: Pose) -> Pose {
        let l = self.spec.latency;
        if l == 0 {
            return now;
        }
        // `past` holds up to `l` poses, newest last: the one l samples ago is the oldest kept
        // once it is full; before that the oldest there is
        self.past.front().copied().unwrap_or(now)
    }

    fn measurement(&self, now: Pose) -> Pose {
        let p = self.seen(now);
        let q = UnitQuaternion::from_quaternion(Quaternion::new(p.attitude[0], p.attitude[1], p.attitude[2], p.attitude[3]));
        let noisy = q * UnitQuaternion::from_scaled_axis(Vector3::from(self.next.rotation));
        let c = noisy.into_inner();
        Pose { position: std::array::from_fn(|i| p.position[i] + self.next.position[i]), attitude: [c.w, c.i, c.j, c.k] }
    }

    /// The measurement output now and the number of measurements so far (`now`: the true pose
    /// of the current sample).
    pub fn output(&self, now: Pose) -> (Pose, u64) {
        if self.measures_now() {
            (self.measurement(now), self.count + 1)
        } else {
            (self.held.unwrap_or_else(|| self.measurement(now)), self.count)
        }
    }

    /// On to the next loop sample (`now`: the true pose of the sample that ends).
    pub fn advance(&mut self, now: Pose) {
        if self.measures_now() {
            self.held = Some(self.measurement(now));
            self.count += 1;
            self.next = Self::draw(&self.spec, &mut self.rng);
        }
        if self.spec.latency > 0 {
            self.past.push_back(now);
            while self.past.len() > self.spec.latency {
                self.past.pop_front();
            }
        }
        self.sample += 1;
    }

    /// Is `stored` a state this sensor could be in?
    pub fn accepts(&self, stored: &PoseSensor) -> Result<(), String> {
        if stored.spec != self.spec {
            return Err("the stored pose sensor has other settings".into());
        }
        if stored.past.len() > self.spec.latency || stored.count > stored.sample + 1 {
            return Err("the stored pose sensor's history does not fit its settings".into());
        }
        let finite = |p: &Pose| p.position.iter().chain(&p.attitude).all(|x| x.is_finite());
        if !stored.past.iter().all(finite) || !stored.held.as_ref().is_none_or(finite) {
            return Err("the stored pose sensor holds a value that is not finite".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_xoshiro::rand_core::SeedableRng;

    fn at(x: f64) -> Pose {
        Pose { position: [x, 0.0, 0.0], attitude: [1.0, 0.0, 0.0, 0.0] }
    }

    /// The sensor over a ramp x = k: (measured x, count) per sample.
    fn ramp(spec: PoseSpec, n: usize) -> Vec<(f64, u64)> {
        let mut s = PoseSensor::new(spec, Xoshiro256PlusPlus::seed_from_u64(5));
        (0..n)
            .map(|k| {
                let (m, c) = s.output(at(k as f64));
                s.advance(at(k as f64));
                (m.position[0], c)
            })
            .collect()
    }

    #[test]
    fn a_quiet_sensor_measures_the_pose_latency_samples_old_and_holds_between_measurements() {
        let spec = PoseSpec { position_noise: 0.0, attitude_noise: 0.0, every: 1, latency: 0 };
        assert_eq!(ramp(spec, 4), vec![(0.0, 1), (1.0, 2), (2.0, 3), (3.0, 4)]);
        // 4 samples late: the first ones see the initial pose
        let late = ramp(PoseSpec { latency: 4, ..spec }, 10);
        assert_eq!(late.iter().map(|r| r.0).collect::<Vec<_>>(), vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
        // every third sample, held between
        let slow = ramp(PoseSpec { every: 3, ..spec }, 7);
        assert_eq!(slow, vec![(0.0, 1), (0.0, 1), (0.0, 1), (3.0, 2), (3.0, 2), (3.0, 2), (6.0, 3)]);
    }

    #[test]
    fn the_noise_has_the_configured_spread_and_the_attitude_stays_a_unit_quaternion() {
        let spec = PoseSpec { position_noise: 5e-4, attitude_noise: 1.75e-3, every: 1, latency: 0 };
        let mut s = PoseSensor::new(spec, Xoshiro256PlusPlus::seed_from_u64(9));
        let (mut sum2, mut rot2) = (0.0, 0.0);
        let n = 20_000;
        for _ in 0..n {
            let (m, _) = s.output(at(0.0));
            sum2 += m.position[0].powi(2);
            let q = m.attitude;
            assert!(((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt() - 1.0).abs() < 1e-12);
            rot2 += (2.0 * q[1]).powi(2);
            s.advance(at(0.0));
        }
        let (sd, rot) = ((sum2 / n as f64).sqrt(), (rot2 / n as f64).sqrt());
        assert!((sd / 5e-4 - 1.0).abs() < 0.03, "position noise {sd}");
        assert!((rot / 1.75e-3 - 1.0).abs() < 0.03, "attitude noise {rot}");
    }

    #[test]
    fn bad_settings_are_refused_by_name() {
        let ok = PoseSpec { position_noise: 0.0, attitude_noise: 0.0, every: 1, latency: 0 };
        assert!(PoseSpec { position_noise: -1.0, ..ok }.validated().unwrap_err().contains("'pose_position_noise'"));
        assert!(PoseSpec { latency: MAX_LATENCY + 1, ..ok }.validated().unwrap_err().contains("'pose_latency'"));
        assert!(ok.validated().is_ok());
    }
}
