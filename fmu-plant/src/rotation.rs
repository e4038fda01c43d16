//! Attitude conventions (MODEL.md §1): Hamilton quaternions, scalar first, rotating body to
//! inertial; Z-Y-X Euler angles `R = Rz(psi) Ry(theta) Rx(phi)`.
//!
//! nalgebra's `Quaternion::new(w, i, j, k)` takes the scalar first, but stores `[i, j, k, w]`:
//! never index `coords` directly, use `.w`, `.i`, `.j`, `.k`.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// R(q) of MODEL.md §1 (eq. 2.15 corrected), for a unit quaternion.
pub fn rotation(q: &Quaternion<f64>) -> Matrix3<f64> {
    let (q0, q1, q2, q3) = (q.w, q.i, q.j, q.k);
    Matrix3::new(
        1.0 - 2.0 * (q2 * q2 + q3 * q3),
        2.0 * (q1 * q2 - q0 * q3),
        2.0 * (q1 * q3 + q0 * q2),
        2.0 * (q1 * q2 + q0 * q3),
        1.0 - 2.0 * (q1 * q1 + q3 * q3),
        2.0 * (q2 * q3 - q0 * q1),
        2.0 * (q1 * q3 - q0 * q2),
        2.0 * (q2 * q3 + q0 * q1),
        1.0 - 2.0 * (q1 * q1 + q2 * q2),
    )
}

/// Z-Y-X Euler angles `(phi, theta, psi)` of a unit quaternion (MODEL.md §1).
pub fn euler_from_quaternion(q: &Quaternion<f64>) -> Vector3<f64> {
    let (q0, q1, q2, q3) = (q.w, q.i, q.j, q.k);
    Vector3::new(
        (2.0 * (q0 * q1 + q2 * q3)).atan2(1.0 - 2.0 * (q1 * q1 + q2 * q2)),
        (2.0 * (q0 * q2 - q1 * q3)).clamp(-1.0, 1.0).asin(),
        (2.0 * (q0 * q3 + q1 * q2)).atan2(1.0 - 2.0 * (q2 * q2 + q3 * q3)),
    )
}

/// The unit quaternion of Z-Y-X Euler angles: `q = qz(psi) ⊗ qy(theta) ⊗ qx(phi)`.
pub fn quaternion_from_euler(euler: &Vector3<f64>) -> Quaternion<f64> {
    let (phi, theta, psi) = (euler.x, euler.y, euler.z);
    let qx = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), phi);
    let qy = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), theta);
    let qz = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), psi);
    (qz * qy * qx).into_inner()
}

/// cos(theta) kept away from zero (sign preserved) so that the Euler-rate map stays finite
/// at the singularity `theta = ±pi/2` (the outputs there are large but never NaN/inf).
fn safe_cos(theta: f64) -> f64 {
    let c = theta.cos();
    if c.abs() < 1e-9 {
        1e-9_f64.copysign(c)
    } else {
        c
    }
}

/// Euler rates from body rates (eq. 2.11), singular at `theta = ±pi/2`.
pub fn euler_rates(euler: &Vector3<f64>, omega: &Vector3<f64>) -> Vector3<f64> {
    let (sp, cp) = euler.x.sin_cos();
    let ct = safe_cos(euler.y);
    let tt = euler.y.sin() / ct;
    Vector3::new(omega.x + sp * tt * omega.y + cp * tt * omega.z, cp * omega.y - sp * omega.z, (sp * omega.y + cp * omega.z) / ct)
}

/// Body rates from Euler rates (the inverse of eq. 2.11; regular everywhere).
pub fn body_rates(euler: &Vector3<f64>, euler_dot: &Vector3<f64>) -> Vector3<f64> {
    let (sp, cp) = euler.x.sin_cos();
    let (st, ct) = euler.y.sin_cos();
    Vector3::new(euler_dot.x - st * euler_dot.z, cp * euler_dot.y + sp * ct * euler_dot.z, -sp * euler_dot.y + cp * ct * euler_dot.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn angles() -> Vec<Vector3<f64>> {
        let mut v = Vec::new();
        for &phi in &[-2.5, -0.3, 0.0, 0.7, 3.0] {
            for &theta in &[-1.4, -0.2, 0.0, 0.6, 1.5] {
                for &psi in &[-3.0, -1.0, 0.0, 1.047, 2.9] {
                    v.push(Vector3::new(phi, theta, psi));
                }
            }
        }
        v
    }

    #[test]
    fn rotation_matches_nalgebra_and_zyx_product() {
        for e in angles() {
            let q = quaternion_from_euler(&e);
            let r = rotation(&q);
            let r_na = UnitQuaternion::new_unchecked(q).to_rotation_matrix().into_inner();
            assert!((r - r_na).abs().max() < 1e-14);
            let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), e.z);
            let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), e.y);
            let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), e.x);
            assert!((r - (rz * ry * rx).into_inner()).abs().max() < 1e-14);
            // nalgebra's own Z-Y-X constructor agrees (roll, pitch, yaw order).
            let q_na = UnitQuaternion::from_euler_angles(e.x, e.y, e.z).into_inner();
            assert!((q - q_na).norm() < 1e-14 || (q + q_na).norm() < 1e-14);
        }
    }

    #[test]
    fn euler_round_trip() {
        for e in angles() {
            let back = euler_from_quaternion(&quaternion_from_euler(&e));
            assert!((back - e).abs().max() < 1e-9, "{e:?} -> {back:?}");
        }
    }

    #[test]
    fn body_and_euler_rates_are_inverse() {
        let w = Vector3::new(0.3, -1.2, 0.7);
        for e in angles() {
            let back = body_rates(&e, &euler_rates(&e, &w));
            assert!((back - w).abs().max() < 1e-9, "{e:?}");
        }
    }

    #[test]
    fn euler_rates_stay_finite_at_the_singularity() {
        let e = Vector3::new(0.2, std::f64::consts::FRAC_PI_2, 0.1);
        assert!(euler_rates(&e, &Vector3::new(1.0, 1.0, 1.0)).iter().all(|x| x.is_finite()));
    }
}
