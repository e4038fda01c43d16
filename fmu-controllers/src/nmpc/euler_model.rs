//! The thesis' Euler model (MODEL.md §3.2) as the NMPC's prediction model, its RK4 step and the
//! exact Jacobians of that step.
//!
//! State `x = [x, y, z, x', y', z', phi, theta, psi, phi', theta', psi']`, input
//! `u = [T, tau_x, tau_y, tau_z]`:
//!
//! ```text
//! p''     = R(phi, theta, psi) e3 T/m - K p'/m - g e3
//! phi''   = (Jy - Jz)/Jx theta' psi' + tau_x/Jx
//! theta'' = (Jz - Jx)/Jy phi' psi'   + tau_y/Jy
//! psi''   = (Jx - Jy)/Jz phi' theta' + tau_z/Jz
//! ```
//!
//! with `R e3 = [c_phi s_theta c_psi + s_phi s_psi, c_phi s_theta s_psi - s_phi c_psi, c_phi c_theta]`.
//! The continuous Jacobians `A = df/dx`, `B = df/du` are derived by hand; the RK4 step's Jacobians
//! follow by the chain rule through the four stages (`k2 = f(x + h/2 k1)` gives
//! `dk2/dx = A(x2) (I + h/2 dk1/dx)`, and so on), so they are exact up to round-off (tested
//! against central differences).

use nalgebra::{DMatrix, SMatrix, SVector, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use super::integrate;
pub use super::integrate::Dynamics;
pub use super::ocp::{NU, U};

pub const NX: usize = 12;
pub type X = SVector<f64, NX>;

/// Where each quantity is in the state `x`.
pub mod ix {
    pub const X: usize = 0;
    pub const Y: usize = 1;
    pub const Z: usize = 2;
    pub const VX: usize = 3;
    pub const VY: usize = 4;
    pub const VZ: usize = 5;
    pub const PHI: usize = 6;
    pub const THETA: usize = 7;
    pub const PSI: usize = 8;
    pub const PHI_DOT: usize = 9;
    pub const THETA_DOT: usize = 10;
    pub const PSI_DOT: usize = 11;
    /// The first of the three positions, velocities, angles and angle rates.
    pub const POSITION: usize = X;
    pub const VELOCITY: usize = VX;
    pub const ANGLES: usize = PHI;
    pub const ANGLE_RATES: usize = PHI_DOT;

    /// The value of channel `i` (x, y, z, phi, theta, psi: the channels of MODEL.md §7.1).
    pub const fn value(channel: usize) -> usize {
        if channel < 3 {
            POSITION + channel
        } else {
            ANGLES + channel - 3
        }
    }

    /// The rate of channel `i`.
    pub const fn rate(channel: usize) -> usize {
        value(channel) + 3
    }
}
pub type Ax = SMatrix<f64, NX, NX>;
pub type Bu = SMatrix<f64, NX, NU>;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EulerModel {
    /// kg
    pub mass: f64,
    /// m/s²
    pub gravity: f64,
    /// kg·m²
    pub inertia: Vector3<f64>,
    /// N/(m/s)
    pub drag: Vector3<f64>,
}

impl Dynamics<NX> for EulerModel {
    #[inline(always)]
    fn f(&self, x: &X, u: &U) -> X {
        let (m, j, k) = (self.mass, self.inertia, self.drag);
        let (sf, cf) = x[ix::PHI].sin_cos();
        let (st, ct) = x[ix::THETA].sin_cos();
        let (sp, cp) = x[ix::PSI].sin_cos();
        let (pd, td, qd) = (x[ix::PHI_DOT], x[ix::THETA_DOT], x[ix::PSI_DOT]);
        let t = u[0];
        let mut d = X::zeros();
        d[ix::X] = x[ix::VX];
        d[ix::Y] = x[ix::VY];
        d[ix::Z] = x[ix::VZ];
        d[ix::VX] = (cf * st * cp + sf * sp) * t / m - k.x * x[ix::VX] / m;
        d[ix::VY] = (cf * st * sp - sf * cp) * t / m - k.y * x[ix::VY] / m;
        d[ix::VZ] = cf * ct * t / m - self.gravity - k.z * x[ix::VZ] / m;
        d[ix::PHI] = pd;
        d[ix::THETA] = td;
        d[ix::PSI] = qd;
        d[ix::PHI_DOT] = (j.y - j.z) / j.x * td * qd + u[1] / j.x;
        d[ix::THETA_DOT] = (j.z - j.x) / j.y * pd * qd + u[2] / j.y;
        d[ix::PSI_DOT] = (j.x - j.y) / j.z * pd * td + u[3] / j.z;
        d
    }

    /// `(df/dx, df/du)` at `(x, u)`.
    #[inline(always)]
    fn jacobians(&self, x: &X, u: &U) -> (Ax, Bu) {
        let (m, j, k) = (self.mass, self.inertia, self.drag);
        let (sf, cf) = x[ix::PHI].sin_cos();
        let (st, ct) = x[ix::THETA].sin_cos();
        let (sp, cp) = x[ix::PSI].sin_cos();
        let (pd, td, qd) = (x[ix::PHI_DOT], x[ix::THETA_DOT], x[ix::PSI_DOT]);
        let t = u[0];
        let mut a = Ax::zeros();
        let mut b = Bu::zeros();
        for i in 0..3 {
            a[(ix::POSITION + i, ix::VELOCITY + i)] = 1.0;
            a[(ix::ANGLES + i, ix::ANGLE_RATES + i)] = 1.0;
        }
        // thrust direction and its partial derivatives
        let r = Vector3::new(cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct);
        let dr_dphi = Vector3::new(-sf * st * cp + cf * sp, -sf * st * sp - cf * cp, -sf * ct);
        let dr_dtheta = Vector3::new(cf * ct * cp, cf * ct * sp, -cf * st);
        let dr_dpsi = Vector3::new(-cf * st * sp + sf * cp, cf * st * cp + sf * sp, 0.0);
        for i in 0..3 {
            let v = ix::VELOCITY + i;
            a[(v, ix::PHI)] = dr_dphi[i] * t / m;
            a[(v, ix::THETA)] = dr_dtheta[i] * t / m;
            a[(v, ix::PSI)] = dr_dpsi[i] * t / m;
            a[(v, v)] = -k[i] / m;
            b[(v, 0)] = r[i] / m;
        }
        let (c1, c2, c3) = ((j.y - j.z) / j.x, (j.z - j.x) / j.y, (j.x - j.y) / j.z);
        a[(ix::PHI_DOT, ix::THETA_DOT)] = c1 * qd;
        a[(ix::PHI_DOT, ix::PSI_DOT)] = c1 * td;
        a[(ix::THETA_DOT, ix::PHI_DOT)] = c2 * qd;
        a[(ix::THETA_DOT, ix::PSI_DOT)] = c2 * pd;
        a[(ix::PSI_DOT, ix::PHI_DOT)] = c3 * td;
        a[(ix::PSI_DOT, ix::THETA_DOT)] = c3 * pd;
        b[(ix::PHI_DOT, 1)] = 1.0 / j.x;
        b[(ix::THETA_DOT, 2)] = 1.0 / j.y;
        b[(ix::PSI_DOT, 3)] = 1.0 / j.z;
        (a, b)
    }

    /// `a m` from the blocks of `df/dx` ([`Dynamics::jacobians`]): `p' = v`, `v'` from `v`
    /// (drag, diagonal) and the angles, the angles' from their rates, the rates' from the other
    /// rates (no diagonal): 21 products per column instead of 144.
    #[inline(always)]
    fn a_times<const C: usize>(&self, a: &Ax, m: &SMatrix<f64, NX, C>) -> SMatrix<f64, NX, C> {
        let mut out = SMatrix::<f64, NX, C>::zeros();
        for c in 0..C {
            let col = m.column(c);
            for i in 0..3 {
                let (p, v, g, w) = (ix::POSITION + i, ix::VELOCITY + i, ix::ANGLES + i, ix::ANGLE_RATES + i);
                out[(p, c)] = a[(p, v)] * col[v];
                out[(v, c)] = a[(v, v)] * col[v] + a[(v, ix::PHI)] * col[ix::PHI] + a[(v, ix::THETA)] * col[ix::THETA] + a[(v, ix::PSI)] * col[ix::PSI];
                out[(g, c)] = a[(g, w)] * col[w];
                let (o1, o2) = (ix::ANGLE_RATES + (i + 1) % 3, ix::ANGLE_RATES + (i + 2) % 3);
                out[(w, c)] = a[(w, o1)] * col[o1] + a[(w, o2)] * col[o2];
            }
        }
        out
    }
}

impl EulerModel {
    /// One RK4 step of length `h` with `u` held, and its exact Jacobians.
    pub fn rk4(&self, x: &X, u: &U, h: f64) -> (X, Ax, Bu) {
        integrate::rk4(self, x, u, h)
    }

    /// One forward-Euler step and its Jacobians (the thesis' PSMC prediction, eq. 4.23c).
    pub fn euler(&self, x: &X, u: &U, h: f64) -> (X, Ax, Bu) {
        integrate::euler(self, x, u, h)
    }

    /// The structural non-zeros of the RK4 (and forward-Euler) step's Jacobians `(A, B)`.
    /// Nothing depends on the position; `p_i` and `v_i` depend on `v_i` alone (diagonal drag);
    /// the angles and rates do not depend on `p`, `v` or `T`; the angles enter only through
    /// themselves (diagonal) and the rates.
    pub fn jacobian_pattern() -> (DMatrix<bool>, DMatrix<bool>) {
        let a = DMatrix::from_fn(NX, NX, |r, c| {
            let (gr, gc) = (r / 3, c / 3);
            match gc {
                0 => r == c,
                1 => gr <= 1 && r % 3 == c % 3,
                2 => gr <= 1 || (gr == 2 && r == c),
                _ => true,
            }
        });
        let b = DMatrix::from_fn(NX, NU, |r, c| r < 6 || c > 0);
        (a, b)
    }

    /// The hover input `[m g, 0, 0, 0]`.
    pub fn hover(&self) -> U {
        Vector4::new(self.mass * self.gravity, 0.0, 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> EulerModel {
        EulerModel { mass: 0.486, gravity: 9.806, inertia: Vector3::new(3.8278e-3, 3.8288e-3, 7.6566e-3), drag: Vector3::new(0.2, 0.25, 0.3) }
    }

    #[test]
    fn rk4_jacobians_match_central_differences() {
        let m = model();
        let x = X::from_column_slice(&[0.3, -0.2, 1.1, 0.4, -0.3, 0.2, 0.3, -0.4, 0.9, 0.7, -0.5, 0.6]);
        let u = U::new(5.3, 0.02, -0.03, 0.004);
        for (name, worst) in [
            ("rk4", integrate::worst_jacobian_error(|x, u| m.rk4(x, u, 0.01), &x, &u)),
            ("euler", integrate::worst_jacobian_error(|x, u| m.euler(x, u, 0.01), &x, &u)),
        ] {
            assert!(worst < 1e-6, "{name}: worst relative Jacobian error {worst}");
        }
    }

    #[test]
    fn the_jacobians_vanish_outside_the_declared_pattern() {
        let m = model();
        let pattern = EulerModel::jacobian_pattern();
        // the pattern has 66 of 144 entries of A and 42 of 48 of B
        assert_eq!((pattern.0.iter().filter(|v| **v).count(), pattern.1.iter().filter(|v| **v).count()), (66, 42));
        let mut seed = 7u64;
        let points: Vec<(X, U)> = (0..20)
            .map(|_| {
                (
                    X::from_fn(|_, _| 2.0 * integrate::test_random(&mut seed)),
                    U::new(
                        5.0 + integrate::test_random(&mut seed),
                        integrate::test_random(&mut seed),
                        integrate::test_random(&mut seed),
                        integrate::test_random(&mut seed),
                    ),
                )
            })
            .collect();
        let mut bad = integrate::outside_pattern(|x, u| m.rk4(x, u, 0.01), &pattern, &points);
        bad.extend(integrate::outside_pattern(|x, u| m.euler(x, u, 0.01), &pattern, &points));
        assert!(bad.is_empty(), "{bad:?}");
    }

    #[test]
    fn the_block_product_equals_the_dense_one() {
        // a_times reads only df/dx's structural blocks: at random points every other entry of
        // jacobians' `a` is zero, and the product equals nalgebra's dense one
        let m = model();
        let mut seed = 3u64;
        for _ in 0..50 {
            let x = X::from_fn(|_, _| 4.0 * integrate::test_random(&mut seed));
            let u = U::from_fn(|i, _| if i == 0 { 5.0 } else { 0.0 } + integrate::test_random(&mut seed));
            let (a, _) = m.jacobians(&x, &u);
            let mm = SMatrix::<f64, NX, NX>::from_fn(|_, _| integrate::test_random(&mut seed));
            let mb = SMatrix::<f64, NX, 4>::from_fn(|_, _| integrate::test_random(&mut seed));
            let (e1, e2) = ((m.a_times(&a, &mm) - a * mm).amax(), (m.a_times(&a, &mb) - a * mb).amax());
            assert!(e1 < 1e-14 && e2 < 1e-14, "{e1:e} {e2:e}");
        }
    }

    #[test]
    fn hover_is_an_equilibrium() {
        let m = EulerModel { drag: Vector3::zeros(), ..model() };
        let (x1, _, _) = m.rk4(&X::zeros(), &m.hover(), 0.01);
        assert!(x1.norm() < 1e-15);
    }
}
