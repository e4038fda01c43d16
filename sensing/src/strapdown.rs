//! What a strapdown IMU reports of one sample interval: the increments a navigation filter
//! propagates with, in the body axes of the interval's start (Savage, "Strapdown Analytics").
//!
//! Over an interval `[t0, t0 + dt]` with body-to-inertial attitude `R(t)` and specific force
//! `f(t)` (body axes):
//! - the mean specific force `f̄ = (1/dt) ∫ R0' R(t) f(t) dt` (the delta velocity over `dt`,
//!   coning and sculling compensated);
//! - the delta angle `Δθ = log(R0' R1)`, the rotation vector of the interval's rotation;
//! - the position increment `Δr = ∫∫ R0' R(s) f(s) ds dt`, the double integral of the specific
//!   force (the scrolling integral a strapdown IMU computes from its internal samples).
//!
//! With `a = R f - g e_z` these are exact: `v1 = v0 + R0 f̄ dt - g e_z dt` and
//! `p1 = p0 + v0 dt + R0 Δr - g e_z dt²/2`. [`Increment::between`] computes them from the true
//! kinematics at the interval's two ends, which is what integrating the truth over the interval
//! gives, whatever the plant's own integrator did inside it.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// Position, velocity (inertial) and attitude (body to inertial) at one time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Kinematics {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub attitude: UnitQuaternion<f64>,
}

/// The IMU's report of one interval, in the body axes of its start.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Increment {
    /// Mean specific force (m/s²).
    pub force: Vector3<f64>,
    /// Delta angle (rad).
    pub angle: Vector3<f64>,
    /// Position increment: the double integral of the specific force (m).
    pub position: Vector3<f64>,
    /// The interval (s).
    pub dt: f64,
}

fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, vehicle::GRAVITY)
}

impl Increment {
    /// The exact increments of the interval from `start` to `end`, `dt` long.
    pub fn between(start: &Kinematics, end: &Kinematics, dt: f64) -> Increment {
        let to_body = start.attitude.inverse();
        let dv = end.velocity - start.velocity + gravity() * dt;
        let dr = end.position - start.position - start.velocity * dt + gravity() * (0.5 * dt * dt);
        Increment { force: to_body * dv / dt, angle: (to_body * end.attitude).scaled_axis(), position: to_body * dr, dt }
    }

    /// The kinematics at the interval's end from those at its start (the inverse of
    /// [`Increment::between`]): the strapdown propagation the estimator runs.
    pub fn propagate(&self, start: &Kinematics) -> Kinematics {
        let (q, dt) = (start.attitude, self.dt);
        let r = q.to_rotation_matrix().into_inner();
        let g = gravity();
        Kinematics {
            position: start.position + (start.velocity * dt + r * self.position - g * (0.5 * dt * dt)),
            velocity: start.velocity + (r * self.force - g) * dt,
            attitude: q * UnitQuaternion::from_scaled_axis(self.angle),
        }
    }

    /// The part of the position increment a constant force over the interval does not explain:
    /// `Δr - f̄ dt²/2` (m), zero when the specific force is constant in the start's axes.
    pub fn scrolling(&self) -> Vector3<f64> {
        self.position - self.force * (0.5 * self.dt * self.dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_increments_of_an_interval_take_its_start_to_its_end_exactly() {
        let start = Kinematics {
            position: Vector3::new(1.0, -2.0, 3.0),
            velocity: Vector3::new(0.5, 0.2, -0.1),
            attitude: UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3),
        };
        let end = Kinematics {
            position: Vector3::new(1.006, -1.997, 2.9985),
            velocity: Vector3::new(0.61, 0.18, -0.2),
            attitude: UnitQuaternion::from_euler_angles(0.12, -0.19, 0.33),
        };
        let inc = Increment::between(&start, &end, 0.01);
        let back = inc.propagate(&start);
        assert!((back.position - end.position).norm() < 1e-14, "{:?}", back.position - end.position);
        assert!((back.velocity - end.velocity).norm() < 1e-13);
        assert!(back.attitude.angle_to(&end.attitude) < 1e-14);
    }

    #[test]
    fn at_rest_level_the_imu_reports_gravity_and_nothing_else() {
        let rest = Kinematics { position: Vector3::zeros(), velocity: Vector3::zeros(), attitude: UnitQuaternion::identity() };
        let inc = Increment::between(&rest, &rest, 0.01);
        assert!((inc.force - gravity()).norm() < 1e-12);
        assert_eq!(inc.angle, Vector3::zeros());
        assert!(inc.scrolling().norm() < 1e-18);
    }
}
