//! Equations of motion (MODEL.md §3), inertial z up.
//!
//! Full rigid-body model (§3.1, default):
//! ```text
//! xi'      = v
//! m v'     = R(q) [0, 0, T k_ge(z)] - m g e3 - K_ft (v - v_wind) + F_dist
//! q'       = 1/2 q ⊗ [0, Omega]                                    (eq. 2.16)
//! J Omega' = -Omega × (J Omega) + tau + Omega × (J_r w_net e3) - K_rot (Omega - w_wind) + tau_dist
//! ```
//! with `k_ge = 1 / (1 - (r_p / (4 z))²)`, the ratio clamped to at most 0.5 (eq. 2.5).
//!
//! Thesis model (§3.2, eq. 2.25–2.27 with the errata of §11):
//! ```text
//! x''     = (c_phi s_theta c_psi + s_phi s_psi) T/m - K_x (x' - w_x)/m + d_x
//! y''     = (c_phi s_theta s_psi - s_phi c_psi) T/m - K_y (y' - w_y)/m + d_y
//! z''     = c_phi c_theta T/m - g - K_z (z' - w_z)/m + d_z
//! phi''   = (J_y - J_z)/J_x theta' psi' + tau_x/J_x
//! theta'' = (J_z - J_x)/J_y phi' psi'   + tau_y/J_y
//! psi''   = (J_x - J_y)/J_z phi' theta' + tau_z/J_z
//! ```
//! (`d = F_dist/m`; tau includes tau_dist; the thesis model has no gyroscopic or rotational
//! damping term, as in the thesis.)

use nalgebra::{Quaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::params::Body;
use crate::rotation::rotation;

/// Everything that acts on the body during one communication step (held constant).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Loads {
    /// Total rotor thrust along body z, including the thrust bias (N).
    pub thrust: f64,
    /// Body torque: rotors plus disturbance (N·m).
    pub torque: Vector3<f64>,
    /// Disturbance force, inertial frame (N).
    pub force: Vector3<f64>,
    /// Air velocity, inertial frame (m/s).
    pub wind_velocity: Vector3<f64>,
    /// Air angular rate, body frame (rad/s).
    pub wind_rate: Vector3<f64>,
    /// `w1 - w2 + w3 - w4` (rad/s), for the gyroscopic torque.
    pub net_rotor_speed: f64,
    /// Current mass (nominal × mass_scale) (kg).
    pub mass: f64,
    /// Current principal inertia (nominal × inertia_scale) (kg·m²).
    pub inertia: Vector3<f64>,
}

/// Ground-effect thrust factor k_ge(z) (eq. 2.5), ratio r_p/(4z) clamped to at most 0.5.
pub fn ground_effect(prop_radius: f64, z: f64) -> f64 {
    let ratio = if z > 0.0 { (prop_radius / (4.0 * z)).min(0.5) } else { 0.5 };
    1.0 / (1.0 - ratio * ratio)
}

/// The thrust acting on the body at altitude `z` (with the ground effect when enabled).
pub fn effective_thrust(body: &Body, loads: &Loads, z: f64) -> f64 {
    if body.ground_effect {
        loads.thrust * ground_effect(body.prop_radius, z)
    } else {
        loads.thrust
    }
}

/// State of the full model: position and velocity (inertial), attitude, body rates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidState {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub attitude: Quaternion<f64>,
    pub rates: Vector3<f64>,
}

impl RigidState {
    pub fn axpy(&self, h: f64, d: &RigidState) -> RigidState {
        RigidState {
            position: self.position + d.position * h,
            velocity: self.velocity + d.velocity * h,
            attitude: self.attitude + d.attitude * h,
            rates: self.rates + d.rates * h,
        }
    }
    pub fn is_finite(&self) -> bool {
        self.position.iter().chain(self.velocity.iter()).chain(self.attitude.coords.iter()).chain(self.rates.iter()).all(|x| x.is_finite())
    }
}

/// Time derivative of the full model (the rotation uses the normalised attitude).
pub fn rigid_derivative(body: &Body, loads: &Loads, s: &RigidState) -> RigidState {
    let q_unit = s.attitude / s.attitude.norm();
    let r = rotation(&q_unit);
    let thrust = effective_thrust(body, loads, s.position.z);
    let force = r * Vector3::new(0.0, 0.0, thrust) - body.drag.component_mul(&(s.velocity - loads.wind_velocity)) + loads.force;
    let accel = force / loads.mass - Vector3::new(0.0, 0.0, body.gravity);
    let w = s.rates;
    let j = loads.inertia;
    let gyro = w.cross(&Vector3::new(0.0, 0.0, body.rotor_inertia * loads.net_rotor_speed));
    let torque = -w.cross(&j.component_mul(&w)) + loads.torque + gyro - body.rot_damping.component_mul(&(w - loads.wind_rate));
    RigidState { position: s.velocity, velocity: accel, attitude: s.attitude * Quaternion::from_parts(0.0, w) * 0.5, rates: torque.component_div(&j) }
}

/// State of the thesis model: position, velocity, Euler angles, Euler rates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EulerState {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub angles: Vector3<f64>,
    pub angle_rates: Vector3<f64>,
}

impl EulerState {
    pub fn axpy(&self, h: f64, d: &EulerState) -> EulerState {
        EulerState {
            position: self.position + d.position * h,
            velocity: self.velocity + d.velocity * h,
            angles: self.angles + d.angles * h,
            angle_rates: self.angle_rates + d.angle_rates * h,
        }
    }
    pub fn is_finite(&self) -> bool {
        self.position.iter().chain(self.velocity.iter()).chain(self.angles.iter()).chain(self.angle_rates.iter()).all(|x| x.is_finite())
    }
}

/// Time derivative of the thesis model (§3.2).
pub fn euler_derivative(body: &Body, loads: &Loads, s: &EulerState) -> EulerState {
    let (sphi, cphi) = s.angles.x.sin_cos();
    let (sth, cth) = s.angles.y.sin_cos();
    let (spsi, cpsi) = s.angles.z.sin_cos();
    let m = loads.mass;
    let t = effective_thrust(body, loads, s.position.z) / m;
    let drag = body.drag.component_mul(&(s.velocity - loads.wind_velocity)) / m;
    let d = loads.force / m;
    let accel = Vector3::new(
        (cphi * sth * cpsi + sphi * spsi) * t - drag.x + d.x,
        (cphi * sth * spsi - sphi * cpsi) * t - drag.y + d.y,
        cphi * cth * t - body.gravity - drag.z + d.z,
    );
    let j = loads.inertia;
    let e = s.angle_rates;
    let ang = Vector3::new(
        (j.y - j.z) / j.x * e.y * e.z + loads.torque.x / j.x,
        (j.z - j.x) / j.y * e.x * e.z + loads.torque.y / j.y,
        (j.x - j.y) / j.z * e.x * e.y + loads.torque.z / j.z,
    );
    EulerState { position: s.velocity, velocity: accel, angles: s.angle_rates, angle_rates: ang }
}
