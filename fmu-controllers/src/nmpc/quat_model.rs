//! The 13-state quaternion model (MODEL.md §3.1 without wind, disturbances, ground effect or
//! gyroscopic torque) as the quaternion NMPC's prediction model (MODEL.md §7.4), its RK4 step with
//! the quaternion normalised, and the exact Jacobians of that step.
//!
//! State `x = [xi (3), v (3), q = (q0, q1, q2, q3) (4), Omega (3)]`, input `u = [T, tau]`:
//!
//! ```text
//! xi'      = v
//! v'       = R(q) e3 T/m - K v/m - g e3
//! q'       = 1/2 q ⊗ [0, Omega]                       (eq. 2.16)
//! Omega'   = J^-1 (tau - Omega × J Omega)
//! ```
//!
//! with `R(q) e3 = [2(q1 q3 + q0 q2), 2(q2 q3 - q0 q1), 1 - 2(q1² + q2²)]` (MODEL.md §1). The
//! continuous Jacobians are derived by hand:
//! `d(R e3)/dq = 2 [[q2, q3, q0, q1], [-q1, -q0, q3, q2], [0, -2 q1, -2 q2, 0]]`;
//! `dq'/dq = 1/2 [[0, -p, -q, -r], [p, 0, r, -q], [q, -r, 0, p], [r, q, -p, 0]]`;
//! `dq'/dOmega = 1/2 [[-q1, -q2, -q3], [q0, -q3, q2], [q3, q0, -q1], [-q2, q1, q0]]`;
//! `dOmega'/dOmega = -J^-1 ([Omega]× J - [J Omega]×)`. The RK4 step's Jacobians follow by the
//! chain rule (`integrate::rk4`); the normalisation `q/|q|` after the step multiplies the
//! quaternion rows by `(I - q̂ q̂')/|q|`, so `|q| = 1` holds over the whole horizon to round-off
//! and the Jacobians stay exact.

use nalgebra::{DMatrix, Matrix3, Matrix4, SMatrix, SVector, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use super::integrate::{self, Dynamics, Step};
use super::ocp::{NU, U};

pub const NQ: usize = 13;
pub type Xq = SVector<f64, NQ>;

/// Where each block of the state `x` starts.
pub mod ix {
    /// Position `xi` (3).
    pub const POSITION: usize = 0;
    /// Velocity `v` (3).
    pub const VELOCITY: usize = 3;
    /// Quaternion `q0..q3` (4).
    pub const QUATERNION: usize = 6;
    /// Body rates `Omega` (3).
    pub const RATES: usize = 10;
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuatModel {
    /// kg
    pub mass: f64,
    /// m/s²
    pub gravity: f64,
    /// kg·m², diagonal
    pub inertia: Vector3<f64>,
    /// N/(m/s), diagonal translational drag
    pub drag: Vector3<f64>,
}

fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

impl Dynamics<NQ> for QuatModel {
    #[inline(always)]
    fn f(&self, x: &Xq, u: &U) -> Xq {
        let (m, j) = (self.mass, self.inertia);
        let q = x.fixed_rows::<4>(ix::QUATERNION).into_owned();
        let w = x.fixed_rows::<3>(ix::RATES).into_owned();
        let re3 = Vector3::new(2.0 * (q[1] * q[3] + q[0] * q[2]), 2.0 * (q[2] * q[3] - q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
        let v = x.fixed_rows::<3>(ix::VELOCITY).into_owned();
        let acc = re3 * (u[0] / m) - self.drag.component_mul(&v) / m - Vector3::new(0.0, 0.0, self.gravity);
        let qd = 0.5
            * Vector4::new(
                -q[1] * w.x - q[2] * w.y - q[3] * w.z,
                q[0] * w.x + q[2] * w.z - q[3] * w.y,
                q[0] * w.y + q[3] * w.x - q[1] * w.z,
                q[0] * w.z + q[1] * w.y - q[2] * w.x,
            );
        let jw = j.component_mul(&w);
        let wd = (Vector3::new(u[1], u[2], u[3]) - w.cross(&jw)).component_div(&j);
        let mut d = Xq::zeros();
        d.fixed_rows_mut::<3>(0).copy_from(&v);
        d.fixed_rows_mut::<3>(3).copy_from(&acc);
        d.fixed_rows_mut::<4>(6).copy_from(&qd);
        d.fixed_rows_mut::<3>(10).copy_from(&wd);
        d
    }

    #[inline(always)]
    fn jacobians(&self, x: &Xq, u: &U) -> (SMatrix<f64, NQ, NQ>, SMatrix<f64, NQ, NU>) {
        let (m, j) = (self.mass, self.inertia);
        let q = [x[ix::QUATERNION], x[ix::QUATERNION + 1], x[ix::QUATERNION + 2], x[ix::QUATERNION + 3]];
        let w = x.fixed_rows::<3>(ix::RATES).into_owned();
        let t = u[0];
        let mut a = SMatrix::<f64, NQ, NQ>::zeros();
        let mut b = SMatrix::<f64, NQ, NU>::zeros();
        for i in 0..3 {
            a[(i, 3 + i)] = 1.0;
            a[(3 + i, 3 + i)] = -self.drag[i] / m;
        }
        let dre3 = SMatrix::<f64, 3, 4>::new(q[2], q[3], q[0], q[1], -q[1], -q[0], q[3], q[2], 0.0, -2.0 * q[1], -2.0 * q[2], 0.0) * 2.0;
        a.fixed_view_mut::<3, 4>(3, 6).copy_from(&(dre3 * (t / m)));
        let re3 = Vector3::new(2.0 * (q[1] * q[3] + q[0] * q[2]), 2.0 * (q[2] * q[3] - q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
        b.fixed_view_mut::<3, 1>(3, 0).copy_from(&(re3 / m));
        let dqdq = Matrix4::new(0.0, -w.x, -w.y, -w.z, w.x, 0.0, w.z, -w.y, w.y, -w.z, 0.0, w.x, w.z, w.y, -w.x, 0.0) * 0.5;
        a.fixed_view_mut::<4, 4>(6, 6).copy_from(&dqdq);
        let dqdw = SMatrix::<f64, 4, 3>::new(-q[1], -q[2], -q[3], q[0], -q[3], q[2], q[3], q[0], -q[1], -q[2], q[1], q[0]) * 0.5;
        a.fixed_view_mut::<4, 3>(6, 10).copy_from(&dqdw);
        let jm = Matrix3::from_diagonal(&j);
        let jinv = Matrix3::from_diagonal(&j.map(|v| 1.0 / v));
        let dwdw = -jinv * (skew(&w) * jm - skew(&jm.diagonal().component_mul(&w)));
        a.fixed_view_mut::<3, 3>(10, 10).copy_from(&dwdw);
        b.fixed_view_mut::<3, 3>(10, 1).copy_from(&jinv);
        (a, b)
    }

    /// `a m` from the blocks of `df/dx` ([`Dynamics::jacobians`]): `xi' = v`; `v'` from `v`
    /// (drag, diagonal) and `q`; `q'` from `q` and `Omega`; `Omega'` from `Omega`: 55 products
    /// per column instead of 169, each entry summed in the order of the columns of `a` as the
    /// default product does.
    #[inline(always)]
    fn a_times<const C: usize>(&self, a: &SMatrix<f64, NQ, NQ>, m: &SMatrix<f64, NQ, C>) -> SMatrix<f64, NQ, C> {
        let mut out = SMatrix::<f64, NQ, C>::zeros();
        // sum_k a[r, k] col[k] over `ks`, after `first`
        let row = |r: usize, first: f64, ks: std::ops::Range<usize>, col: &[f64]| ks.fold(first, |acc, k| acc + a[(r, k)] * col[k]);
        for c in 0..C {
            let col = m.column(c);
            let col = col.as_slice();
            for i in 0..3 {
                let (p, v) = (ix::POSITION + i, ix::VELOCITY + i);
                out[(p, c)] = a[(p, v)] * col[v];
                out[(v, c)] = row(v, a[(v, v)] * col[v], ix::QUATERNION..ix::RATES, col);
            }
            for r in ix::QUATERNION..ix::RATES {
                out[(r, c)] = row(r, 0.0, ix::QUATERNION..NQ, col);
            }
            for r in ix::RATES..NQ {
                out[(r, c)] = row(r, 0.0, ix::RATES..NQ, col);
            }
        }
        out
    }
}

impl QuatModel {
    /// One RK4 step of length `h` with `u` held, the quaternion normalised after it, and the
    /// exact Jacobians of both. A quaternion that normalises to nothing gives non-finite values,
    /// which the engine treats as a failed step.
    pub fn step(&self, x: &Xq, u: &U, h: f64) -> Step<NQ> {
        let (mut next, mut a, mut b) = integrate::rk4(self, x, u, h);
        let q = Vector4::new(next[6], next[7], next[8], next[9]);
        let norm = q.norm();
        let qh = q / norm;
        let nrm = (Matrix4::identity() - qh * qh.transpose()) / norm;
        let aq = nrm * a.fixed_view::<4, NQ>(6, 0);
        a.fixed_view_mut::<4, NQ>(6, 0).copy_from(&aq);
        let bq = nrm * b.fixed_view::<4, NU>(6, 0);
        b.fixed_view_mut::<4, NU>(6, 0).copy_from(&bq);
        next.fixed_rows_mut::<4>(6).copy_from(&qh);
        (next, a, b)
    }

    /// Structural non-zeros of the step's Jacobians: nothing depends on the position; `xi_i`
    /// and `v_i` depend on `v_i` alone; the attitude and rates do not depend on `xi`, `v` or `T`;
    /// the rates depend on the rates only.
    pub fn jacobian_pattern() -> (DMatrix<bool>, DMatrix<bool>) {
        let group = |i: usize| match i {
            0..=2 => 0,
            3..=5 => 1,
            6..=9 => 2,
            _ => 3,
        };
        let a = DMatrix::from_fn(NQ, NQ, |r, c| match group(c) {
            0 => r == c,
            1 => group(r) <= 1 && r % 3 == c % 3,
            2 => group(r) <= 2,
            _ => true,
        });
        let b = DMatrix::from_fn(NQ, NU, |r, c| r < 6 || c > 0);
        (a, b)
    }

    /// The hover input `[m g, 0, 0, 0]`.
    pub fn hover(&self) -> U {
        U::new(self.mass * self.gravity, 0.0, 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nmpc::integrate::{outside_pattern, test_random, worst_jacobian_error};

    fn model() -> QuatModel {
        QuatModel { mass: 0.486, gravity: 9.806, inertia: Vector3::new(3.8278e-3, 3.8288e-3, 7.6566e-3), drag: Vector3::new(0.2, 0.25, 0.3) }
    }

    fn random_point(seed: &mut u64) -> (Xq, U) {
        let mut x = Xq::from_fn(|_, _| 2.0 * test_random(seed));
        let q = x.fixed_rows::<4>(ix::QUATERNION).into_owned().normalize();
        x.fixed_rows_mut::<4>(6).copy_from(&q);
        (x, U::new(5.0 + test_random(seed), test_random(seed), test_random(seed), test_random(seed)))
    }

    #[test]
    fn step_jacobians_match_central_differences() {
        let m = model();
        let mut seed = 3;
        for _ in 0..10 {
            let (x, u) = random_point(&mut seed);
            let worst = worst_jacobian_error(|x, u| m.step(x, u, 0.01), &x, &u);
            assert!(worst < 1e-6, "worst relative Jacobian error {worst}");
            let worst = worst_jacobian_error(|x, u| integrate::rk4(&m, x, u, 0.01), &x, &u);
            assert!(worst < 1e-6, "RK4 without normalisation: {worst}");
        }
    }

    #[test]
    fn the_block_product_is_the_default_one_bit_for_bit() {
        // a_times reads only df/dx's structural blocks and sums in the default's order: at
        // random points it equals the product over the non-zeros (`SparseCols`) exactly, and
        // nalgebra's dense one to round-off
        let m = model();
        let mut seed = 5u64;
        for _ in 0..50 {
            let (x, u) = random_point(&mut seed);
            let (a, _) = m.jacobians(&x, &u);
            let mm = SMatrix::<f64, NQ, NQ>::from_fn(|_, _| test_random(&mut seed));
            let mb = SMatrix::<f64, NQ, NU>::from_fn(|_, _| test_random(&mut seed));
            let sparse = crate::nmpc::kernels::SparseCols::of(&a);
            assert_eq!(m.a_times(&a, &mm), sparse.mul(&mm));
            assert_eq!(m.a_times(&a, &mb), sparse.mul(&mb));
            let e = (m.a_times(&a, &mm) - a * mm).amax();
            assert!(e < 1e-14, "{e:e}");
        }
    }

    #[test]
    fn the_jacobians_vanish_outside_the_declared_pattern() {
        let m = model();
        let mut seed = 11;
        let points: Vec<(Xq, U)> = (0..20).map(|_| random_point(&mut seed)).collect();
        let bad = outside_pattern(|x, u| m.step(x, u, 0.01), &QuatModel::jacobian_pattern(), &points);
        assert!(bad.is_empty(), "{bad:?}");
    }

    #[test]
    fn the_quaternion_stays_unit_over_a_long_prediction() {
        let m = model();
        let mut x = Xq::zeros();
        x[6] = 1.0;
        x[10] = 3.0;
        x[11] = -2.0;
        x[12] = 1.0;
        for _ in 0..1000 {
            x = m.step(&x, &U::new(4.0, 1e-3, -2e-3, 1e-4), 0.01).0;
        }
        let n = Vector4::new(x[6], x[7], x[8], x[9]).norm();
        assert!((n - 1.0).abs() < 1e-14, "|q| = {n}");
    }

    #[test]
    fn hover_is_an_equilibrium() {
        let m = QuatModel { drag: Vector3::zeros(), ..model() };
        let mut x = Xq::zeros();
        x[6] = 1.0;
        let (x1, _, _) = m.step(&x, &m.hover(), 0.01);
        assert!((x1 - x).norm() < 1e-15);
    }

    #[test]
    fn agrees_with_the_euler_model_at_small_angles() {
        use crate::nmpc::euler_model::{EulerModel, X};
        let qm = model();
        let em = EulerModel { mass: qm.mass, gravity: qm.gravity, inertia: qm.inertia, drag: qm.drag };
        let (phi, theta, psi) = (0.01, -0.02, 0.3);
        let uq = nalgebra::UnitQuaternion::from_euler_angles(phi, theta, psi);
        let mut xq = Xq::zeros();
        xq.fixed_rows_mut::<3>(0).copy_from(&Vector3::new(0.1, 0.2, 0.3));
        xq.fixed_rows_mut::<3>(3).copy_from(&Vector3::new(0.5, -0.2, 0.1));
        xq.fixed_rows_mut::<4>(6).copy_from(&Vector4::new(uq.w, uq.i, uq.j, uq.k));
        let mut xe = X::zeros();
        xe.fixed_rows_mut::<6>(0).copy_from(&xq.fixed_rows::<6>(0));
        xe[6] = phi;
        xe[7] = theta;
        xe[8] = psi;
        let u = U::new(4.9, 1e-3, -1e-3, 1e-4);
        let (nq, _, _) = qm.step(&xq, &u, 0.01);
        let (ne, _, _) = em.rk4(&xe, &u, 0.01);
        // same translational prediction to well below the attitude error's effect
        assert!((nq.fixed_rows::<6>(0) - ne.fixed_rows::<6>(0)).amax() < 1e-8, "{} vs {}", nq.fixed_rows::<6>(0), ne.fixed_rows::<6>(0));
    }
}
