//! The plant's parameters: the vehicle's constants come from the `vehicle` crate (MODEL.md §2, the
//! one description of the quadrotor); [`Body`] adds what only the equations of motion need.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

pub use vehicle::constants::*;
pub use vehicle::{hover_speed, Rotors};

/// Everything the equations of motion need besides the state and the loads.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Nominal mass m (kg).
    pub mass: f64,
    /// g (m/s²).
    pub gravity: f64,
    /// Nominal principal inertia (kg·m²).
    pub inertia: Vector3<f64>,
    /// K_ft, translational drag (N/(m/s)).
    pub drag: Vector3<f64>,
    /// K_rot, rotational damping (N·m/(rad/s)).
    pub rot_damping: Vector3<f64>,
    /// J_r, rotor inertia for the gyroscopic torque (kg·m²).
    pub rotor_inertia: f64,
    /// r_p, propeller radius (m).
    pub prop_radius: f64,
    /// Ground effect on thrust (eq. 2.5).
    pub ground_effect: bool,
}

impl Default for Body {
    fn default() -> Self {
        Body {
            mass: MASS,
            gravity: GRAVITY,
            inertia: Vector3::from(INERTIA),
            drag: Vector3::from(TRANSLATIONAL_DRAG),
            rot_damping: Vector3::zeros(),
            rotor_inertia: 0.0,
            prop_radius: PROP_RADIUS,
            ground_effect: false,
        }
    }
}
