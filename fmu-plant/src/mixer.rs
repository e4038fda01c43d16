//! Mixer (eq. 2.21) and its inverse, the allocation (SPEC §1). "+" layout: rotor 1 at +x,
//! 2 at -y, 3 at -x, 4 at +y; rotors 1 and 3 spin clockwise seen from above.
//!
//! ```text
//! T     = b (w1² + w2² + w3² + w4²)
//! tau_x = l b (w4² - w2²)
//! tau_y = l b (w3² - w1²)
//! tau_z = d (w1² - w2² + w3² - w4²)
//! ```

use nalgebra::{Vector3, Vector4};

use crate::params::Rotors;

/// A wrench `u = [T, tau_x, tau_y, tau_z]` (N, N·m, N·m, N·m).
pub type Wrench = Vector4<f64>;

/// Thrust and body torques from the squared rotor speeds (eq. 2.21).
pub fn mix(r: &Rotors, w2: &Vector4<f64>) -> Wrench {
    let (b, d, l) = (r.thrust_coeff, r.drag_coeff, r.arm);
    Vector4::new(
        b * (w2[0] + w2[1] + w2[2] + w2[3]),
        l * b * (w2[3] - w2[1]),
        l * b * (w2[2] - w2[0]),
        d * (w2[0] - w2[1] + w2[2] - w2[3]),
    )
}

/// Squared rotor speeds that produce a wrench (the inverse mixer). Entries may be negative
/// for wrenches the rotors cannot produce; the motors clip them.
pub fn allocate(r: &Rotors, u: &Wrench) -> Vector4<f64> {
    let (b, d, l) = (r.thrust_coeff, r.drag_coeff, r.arm);
    let t = u[0] / (4.0 * b);
    let (x, y, z) = (u[1] / (2.0 * l * b), u[2] / (2.0 * l * b), u[3] / (4.0 * d));
    Vector4::new(t - y + z, t - x - z, t + y + z, t + x - z)
}

/// `w1 - w2 + w3 - w4`, the net rotor speed of the gyroscopic torque (eq. 2.6).
pub fn net_rotor_speed(w: &Vector4<f64>) -> f64 {
    w[0] - w[1] + w[2] - w[3]
}

/// Wrench split into thrust and torque.
pub fn split(u: &Wrench) -> (f64, Vector3<f64>) {
    (u[0], Vector3::new(u[1], u[2], u[3]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mixer_after_allocation_is_identity() {
        let r = Rotors::default();
        let mut worst: f64 = 0.0;
        for i in 0..200 {
            let s = i as f64;
            let u = Vector4::new(9.0 * (0.5 + 0.5 * (s * 0.37).sin()), 0.58 * (s * 1.3).cos(), 0.58 * (s * 0.7).sin(), 0.05 * (s * 2.1).cos());
            let back = mix(&r, &allocate(&r, &u));
            worst = worst.max(((back - u).component_div(&Vector4::new(9.36, 0.585, 0.585, 0.0507))).abs().max());
        }
        assert!(worst < 1e-12, "relative error {worst}");
    }

    #[test]
    fn hover_and_bounds_match_spec() {
        let r = Rotors::default();
        let w_hover = crate::params::hover_speed(crate::params::MASS, crate::params::GRAVITY, r.thrust_coeff);
        assert!((w_hover - 199.8).abs() < 0.05, "{w_hover}");
        let full = mix(&r, &Vector4::repeat(280.0f64.powi(2)));
        assert!((full[0] - 9.3585).abs() < 1e-3);
        // Max roll torque: rotor 4 at max, rotor 2 stopped.
        let roll = mix(&r, &Vector4::new(0.0, 0.0, 0.0, 280.0f64.powi(2)));
        assert!((roll[1] - 0.5849).abs() < 1e-4);
        let yaw = mix(&r, &Vector4::new(280.0f64.powi(2), 0.0, 280.0f64.powi(2), 0.0));
        assert!((yaw[3] - 0.0507).abs() < 1e-4);
    }
}
