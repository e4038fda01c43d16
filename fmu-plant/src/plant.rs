//! The quadrotor plant without FMI: a state of either model, stepped over a communication
//! step by fixed sub-steps `n = max(1, round(h / h_sub))` (MODEL.md §3.1). Usable directly from
//! Rust (the tests below do) and wrapped by [`crate::quadrotor_fmu`].

use nalgebra::{Quaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::dynamics::{euler_derivative, rigid_derivative, EulerState, Loads, RigidState};
use crate::integrate::{crouch_grossman_rigid, rk4_euler, rk4_rigid};
use crate::params::Body;
use crate::rotation::{body_rates, euler_from_quaternion, euler_rates, quaternion_from_euler};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// RK4, quaternion normalised after each sub-step.
    Rk4,
    /// Third-order Crouch–Grossman for the attitude (eq. 4.37); full model only.
    CrouchGrossman,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum State {
    /// Full rigid-body quaternion model (MODEL.md §3.1).
    Rigid(RigidState),
    /// The thesis' Euler model (MODEL.md §3.2).
    Thesis(EulerState),
}

/// Initial conditions: position, velocity, Z-Y-X Euler angles and body rates.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Initial {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub angles: Vector3<f64>,
    pub rates: Vector3<f64>,
}

/// What the plant reports (MODEL.md §3.3).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Report {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub attitude: Quaternion<f64>,
    pub angles: Vector3<f64>,
    pub angle_rates: Vector3<f64>,
    pub rates: Vector3<f64>,
}

/// Inelastic, no-slip contact: below z = 0 the vehicle is put on the ground at rest.
fn ground(enabled: bool, position: &mut Vector3<f64>, velocity: &mut Vector3<f64>) {
    if enabled && position.z < 0.0 {
        position.z = 0.0;
        *velocity = Vector3::zeros();
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub body: Body,
    pub state: State,
    pub integrator: Integrator,
    /// Requested sub-step (s).
    pub substep: f64,
    /// Inelastic, no-slip ground at z = 0.
    pub ground_contact: bool,
}

impl Plant {
    pub fn new(body: Body, init: &Initial, thesis_model: bool, integrator: Integrator, substep: f64, ground_contact: bool) -> Self {
        let state = if thesis_model {
            State::Thesis(EulerState {
                position: init.position,
                velocity: init.velocity,
                angles: init.angles,
                angle_rates: euler_rates(&init.angles, &init.rates),
            })
        } else {
            State::Rigid(RigidState { position: init.position, velocity: init.velocity, attitude: quaternion_from_euler(&init.angles), rates: init.rates })
        };
        Plant { body, state, integrator, substep, ground_contact }
    }

    /// Advance by `h` with the loads held; returns false if the state became non-finite.
    pub fn step(&mut self, loads: &Loads, h: f64) -> bool {
        let n = ((h / self.substep).round() as usize).max(1);
        let dt = h / n as f64;
        for _ in 0..n {
            match &mut self.state {
                State::Rigid(s) => {
                    *s = match self.integrator {
                        Integrator::Rk4 => rk4_rigid(&self.body, loads, s, dt),
                        Integrator::CrouchGrossman => crouch_grossman_rigid(&self.body, loads, s, dt),
                    };
                    ground(self.ground_contact, &mut s.position, &mut s.velocity);
                }
                State::Thesis(s) => {
                    *s = rk4_euler(&self.body, loads, s, dt);
                    ground(self.ground_contact, &mut s.position, &mut s.velocity);
                }
            }
        }
        match &self.state {
            State::Rigid(s) => s.is_finite(),
            State::Thesis(s) => s.is_finite(),
        }
    }

    /// The outputs at the current state under `loads` (acceleration needs the loads).
    pub fn report(&self, loads: &Loads) -> Report {
        match &self.state {
            State::Rigid(s) => {
                let d = rigid_derivative(&self.body, loads, s);
                let angles = euler_from_quaternion(&s.attitude);
                Report {
                    position: s.position,
                    velocity: s.velocity,
                    acceleration: d.velocity,
                    attitude: s.attitude,
                    angles,
                    angle_rates: euler_rates(&angles, &s.rates),
                    rates: s.rates,
                }
            }
            State::Thesis(s) => {
                let d = euler_derivative(&self.body, loads, s);
                Report {
                    position: s.position,
                    velocity: s.velocity,
                    acceleration: d.velocity,
                    attitude: quaternion_from_euler(&s.angles),
                    angles: s.angles,
                    angle_rates: s.angle_rates,
                    rates: body_rates(&s.angles, &s.angle_rates),
                }
            }
        }
    }
}
