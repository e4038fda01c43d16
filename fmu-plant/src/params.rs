//! Vehicle parameters (SPEC §2, thesis Table 2.1). Every one is an FMU parameter with this
//! default; nothing below is hard-coded elsewhere.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Mass (kg).
pub const MASS: f64 = 0.486;
/// Gravity (m/s²).
pub const GRAVITY: f64 = 9.806;
/// Arm length, centre to rotor axis (m).
pub const ARM: f64 = 0.25;
/// Thrust coefficient b (N/(rad/s)²).
pub const THRUST_COEFF: f64 = 2.9842e-5;
/// Drag-torque coefficient d (N·m/(rad/s)²).
pub const DRAG_COEFF: f64 = 3.232e-7;
/// Principal inertia J_x, J_y, J_z (kg·m²).
pub const INERTIA: [f64; 3] = [3.8278e-3, 3.8288e-3, 7.6566e-3];
/// Translational drag K_ft (N/(m/s)).
pub const TRANSLATIONAL_DRAG: [f64; 3] = [5.567e-4, 5.567e-4, 6.354e-4];
/// Rotor speed limits (rad/s).
pub const ROTOR_MIN: f64 = 0.0;
pub const ROTOR_MAX: f64 = 280.0;
/// Propeller radius (m), for the ground effect.
pub const PROP_RADIUS: f64 = 0.11;

/// The rotor geometry the mixer needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rotors {
    /// b (N/(rad/s)²)
    pub thrust_coeff: f64,
    /// d (N·m/(rad/s)²)
    pub drag_coeff: f64,
    /// l (m)
    pub arm: f64,
}

impl Default for Rotors {
    fn default() -> Self {
        Rotors { thrust_coeff: THRUST_COEFF, drag_coeff: DRAG_COEFF, arm: ARM }
    }
}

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

/// Hover rotor speed sqrt(m g / (4 b)) (rad/s): 199.8 rad/s with the defaults.
pub fn hover_speed(mass: f64, gravity: f64, thrust_coeff: f64) -> f64 {
    (mass * gravity / (4.0 * thrust_coeff)).sqrt()
}
