//! From the position law's virtual accelerations to thrust and desired attitude (MODEL.md §7.1).
//!
//! The thrust direction of Z-Y-X Euler angles is
//! `R e3 = [c_phi s_theta c_psi + s_phi s_psi, c_phi s_theta s_psi - s_phi c_psi, c_phi c_theta]`,
//! and `T/m R e3 = v`. Rotating `v` by `-psi_d` about z gives
//! `a = v1 c_psi + v2 s_psi = |v| c_phi s_theta`, `b = v1 s_psi - v2 c_psi = |v| s_phi`,
//! `v3 = |v| c_phi c_theta`, so
//!
//! ```text
//! T       = m sqrt(v1² + v2² + v3²)
//! theta_d = atan2(a, v3)
//! phi_d   = atan2(b, sqrt(a² + v3²))
//! ```
//!
//! (the exact inverse; the thesis' eq. 3.23 is the X-Y-Z one, erratum 8).
//!
//! Before that, `v3` is clamped to at least `v3_min > 0` and the horizontal part `(v1, v2)` is
//! scaled down so that the tilt `atan(|(v1, v2)| / v3)` stays at most `tilt_max`: a request for
//! more than g downwards, or an extreme tilt, never yields an inverted desired attitude. With a
//! thrust limit (`a_max = T_max/m`), `v3` is capped at `a_max` and the horizontal part at
//! `sqrt(a_max² - v3²)`: altitude has priority over horizontal motion.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TiltLimit {
    /// rad, in (0, pi/2)
    pub tilt_max: f64,
    /// m/s², > 0
    pub v3_min: f64,
    /// Largest `|v| = T/m` (m/s²); 0 = no limit. The vertical part has priority: the horizontal
    /// part is cut to what the thrust limit leaves.
    pub a_max: f64,
}

/// `(T, [phi_d, theta_d, psi_d])` for virtual acceleration `v` (m/s², gravity included).
pub fn thrust_and_attitude(v: Vector3<f64>, psi_d: f64, mass: f64, limit: &TiltLimit) -> (f64, Vector3<f64>) {
    let (t, d, _) = limited_thrust_and_attitude(v, psi_d, mass, limit);
    (t, d)
}

/// [`thrust_and_attitude`], and which of `v1, v2, v3` the limits changed (for anti-windup).
pub fn limited_thrust_and_attitude(v: Vector3<f64>, psi_d: f64, mass: f64, limit: &TiltLimit) -> (f64, Vector3<f64>, [bool; 3]) {
    let mut v3 = v.z.max(limit.v3_min);
    let horizontal = v.x.hypot(v.y);
    let mut max_h = v3 * limit.tilt_max.tan();
    if limit.a_max > 0.0 {
        v3 = v3.min(limit.a_max);
        max_h = max_h.min((limit.a_max * limit.a_max - v3 * v3).max(0.0).sqrt());
    }
    let k = if horizontal > max_h { max_h / horizontal } else { 1.0 };
    let (v1, v2) = (v.x * k, v.y * k);
    let (s, c) = psi_d.sin_cos();
    let a = v1 * c + v2 * s;
    let b = v1 * s - v2 * c;
    let thrust = mass * (v1 * v1 + v2 * v2 + v3 * v3).sqrt();
    let cut = k < 1.0;
    (thrust, Vector3::new(b.atan2(a.hypot(v3)), a.atan2(v3), psi_d), [cut, cut, v3 != v.z])
}

/// Wrap an angle to (-pi, pi].
pub fn wrap_pi(a: f64) -> f64 {
    use std::f64::consts::PI;
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_plant::rotation::{quaternion_from_euler, rotation};

    #[test]
    fn inverts_the_plants_thrust_direction_up_to_80_degrees() {
        let limit = TiltLimit { tilt_max: 85f64.to_radians(), v3_min: 1e-3, a_max: 0.0 };
        let mut worst: f64 = 0.0;
        for i in 0..=16 {
            for j in 0..=16 {
                for k in 0..8 {
                    let phi = (-80.0 + 10.0 * i as f64).to_radians();
                    let theta = (-80.0 + 10.0 * j as f64).to_radians();
                    let psi = -3.0 + 0.8 * k as f64;
                    let e = Vector3::new(phi, theta, psi);
                    // the tilt of (phi, theta) is acos(c_phi c_theta); keep it within 80 degrees
                    if (phi.cos() * theta.cos()).acos() > 80f64.to_radians() + 1e-12 {
                        continue;
                    }
                    let thrust = 7.3;
                    let m = 0.486;
                    let v = rotation(&quaternion_from_euler(&e)) * Vector3::z() * (thrust / m);
                    let (t, d) = thrust_and_attitude(v, psi, m, &limit);
                    worst = worst.max((t - thrust).abs()).max((d.x - phi).abs()).max((d.y - theta).abs());
                    assert_eq!(d.z, psi);
                }
            }
        }
        assert!(worst < 1e-12, "worst error {worst}");
    }

    #[test]
    fn clamps_keep_the_vehicle_upright() {
        let limit = TiltLimit { tilt_max: 0.5, v3_min: 2.0, a_max: 0.0 };
        // more than g downwards: v3 is held at v3_min, never an inverted attitude
        let (t, d) = thrust_and_attitude(Vector3::new(0.0, 0.0, -30.0), 0.0, 1.0, &limit);
        assert_eq!(t, 2.0);
        assert_eq!(d.x, 0.0);
        assert_eq!(d.y, 0.0);
        // a huge horizontal request is cut to the maximum tilt
        let (_, d) = thrust_and_attitude(Vector3::new(100.0, 0.0, 9.8), 0.0, 1.0, &limit);
        assert!((d.y - 0.5).abs() < 1e-12);
        // a thrust limit keeps the vertical part and cuts the horizontal one
        let lim = TiltLimit { tilt_max: 1.0, v3_min: 1.0, a_max: 12.0 };
        let (t, d) = thrust_and_attitude(Vector3::new(30.0, 0.0, 9.8), 0.0, 0.5, &lim);
        assert!((t - 6.0).abs() < 1e-12);
        assert!((d.y - (12f64 * 12.0 - 9.8 * 9.8).sqrt().atan2(9.8)).abs() < 1e-12);
        assert_eq!(wrap_pi(3.0 * std::f64::consts::PI), std::f64::consts::PI);
        assert!((wrap_pi(-0.1 - 2.0 * std::f64::consts::PI) + 0.1).abs() < 1e-12);
    }
}
