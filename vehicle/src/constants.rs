//! The vehicle's parameters (MODEL.md §2, thesis Table 2.1). These are the defaults of every FMU
//! parameter of the same meaning; nothing else in the code writes them.

/// Mass m (kg).
pub const MASS: f64 = 0.486;
/// Gravitational acceleration g (m/s²).
pub const GRAVITY: f64 = 9.806;
/// Arm length l, centre of mass to rotor axis (m).
pub const ARM: f64 = 0.25;
/// Thrust coefficient b: a rotor's thrust is `b w²` (N/(rad/s)²).
pub const THRUST_COEFF: f64 = 2.9842e-5;
/// Drag-torque coefficient d: a rotor's reaction torque is `d w²` (N·m/(rad/s)²).
pub const DRAG_COEFF: f64 = 3.232e-7;
/// Principal inertia J_x, J_y, J_z (kg·m²).
pub const INERTIA: [f64; 3] = [3.8278e-3, 3.8288e-3, 7.6566e-3];
/// Translational drag K_ft along x, y, z (N/(m/s)).
pub const TRANSLATIONAL_DRAG: [f64; 3] = [5.567e-4, 5.567e-4, 6.354e-4];
/// Rotor speed limits w_min, w_max (rad/s).
pub const ROTOR_MIN: f64 = 0.0;
pub const ROTOR_MAX: f64 = 280.0;
/// Propeller radius r_p (m; 22 cm propellers, thesis ch. 5), for the ground effect.
pub const PROP_RADIUS: f64 = 0.11;
/// Span b of the vehicle, rotor tip to tip: `2 l + 2 r_p` (m), for the wind's rate filters.
pub const SPAN: f64 = 2.0 * ARM + 2.0 * PROP_RADIUS;
