//! One step of a prediction model and the exact Jacobians of that step, for any state size.
//!
//! RK4 (MODEL.md §7.2, eq. 4.36) with `u` held: `k1 = f(x)`, `k2 = f(x + h/2 k1)`,
//! `k3 = f(x + h/2 k2)`, `k4 = f(x + h k3)`, `x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4)`. The Jacobians
//! follow by the chain rule through the four stages from the continuous ones `A = df/dx`,
//! `B = df/du`: `dk2/dx = A(x2) (I + h/2 dk1/dx)`, `dk2/du = A(x2) h/2 dk1/du + B(x2)`, and so
//! on, so they are exact up to round-off. Forward Euler: `x+ = x + h f(x)`, `I + h A`, `h B`.

use nalgebra::{SMatrix, SVector};

use super::kernels::SparseCols;
use super::ocp::NU;

/// A continuous model `x' = f(x, u)` with its Jacobians.
pub trait Dynamics<const N: usize> {
    fn f(&self, x: &SVector<f64, N>, u: &SVector<f64, NU>) -> SVector<f64, N>;
    /// `(df/dx, df/du)`.
    fn jacobians(&self, x: &SVector<f64, N>, u: &SVector<f64, NU>) -> (SMatrix<f64, N, N>, SMatrix<f64, N, NU>);

    /// `a m` for an `a` that [`Dynamics::jacobians`] returned: the RK4 chain's products. By
    /// default over `a`'s non-zeros; a model whose `df/dx` has a fixed block structure computes
    /// it from the blocks (its tests check it against the dense product).
    #[inline(always)]
    fn a_times<const C: usize>(&self, a: &SMatrix<f64, N, N>, m: &SMatrix<f64, N, C>) -> SMatrix<f64, N, C> {
        SparseCols::of(a).mul(m)
    }
}

pub type Step<const N: usize> = (SVector<f64, N>, SMatrix<f64, N, N>, SMatrix<f64, N, NU>);

/// The RK4 step and its Jacobians: on a CPU with AVX2 compiled for it ([`super::kernels`] says
/// why and why the result is the same bit for bit), else for the x86-64 baseline.
pub fn rk4<const N: usize, M: Dynamics<N>>(m: &M, x: &SVector<f64, N>, u: &SVector<f64, NU>, h: f64) -> Step<N> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: `rk4_avx2` needs AVX2, which this CPU has (checked just above)
        return unsafe { rk4_avx2(m, x, u, h) };
    }
    rk4_baseline(m, x, u, h)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
pub(crate) fn rk4_avx2<const N: usize, M: Dynamics<N>>(m: &M, x: &SVector<f64, N>, u: &SVector<f64, NU>, h: f64) -> Step<N> {
    rk4_baseline(m, x, u, h)
}

/// The step, inlined with the model's functions into both versions of [`rk4`].
#[inline(always)]
pub(crate) fn rk4_baseline<const N: usize, M: Dynamics<N>>(m: &M, x: &SVector<f64, N>, u: &SVector<f64, NU>, h: f64) -> Step<N> {
    let k1 = m.f(x, u);
    let (a1, b1) = m.jacobians(x, u);
    let x2 = x + k1 * (h / 2.0);
    let (a2, b2) = m.jacobians(&x2, u);
    let k2 = m.f(&x2, u);
    // dk2/dx = A2 (I + h/2 dk1/dx) = A2 + h/2 A2 dk1/dx, dk2/du = B2 + h/2 A2 dk1/du; the
    // continuous Jacobians are sparse (the Euler model's: 24 non-zeros of 144), so the
    // products skip their zeros ([`Dynamics::a_times`])
    let k2x = a2 + m.a_times(&a2, &a1) * (h / 2.0);
    let k2u = b2 + m.a_times(&a2, &b1) * (h / 2.0);
    let x3 = x + k2 * (h / 2.0);
    let (a3, b3) = m.jacobians(&x3, u);
    let k3 = m.f(&x3, u);
    let k3x = a3 + m.a_times(&a3, &k2x) * (h / 2.0);
    let k3u = b3 + m.a_times(&a3, &k2u) * (h / 2.0);
    let x4 = x + k3 * h;
    let (a4, b4) = m.jacobians(&x4, u);
    let k4 = m.f(&x4, u);
    let k4x = a4 + m.a_times(&a4, &k3x) * h;
    let k4u = b4 + m.a_times(&a4, &k3u) * h;
    let next = x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    let ax = SMatrix::<f64, N, N>::identity() + (a1 + (k2x + k3x) * 2.0 + k4x) * (h / 6.0);
    let bu = (b1 + (k2u + k3u) * 2.0 + k4u) * (h / 6.0);
    (next, ax, bu)
}

pub fn euler<const N: usize, M: Dynamics<N>>(m: &M, x: &SVector<f64, N>, u: &SVector<f64, NU>, h: f64) -> Step<N> {
    let (a, b) = m.jacobians(x, u);
    (x + m.f(x, u) * h, SMatrix::<f64, N, N>::identity() + a * h, b * h)
}

/// The largest relative difference between a step's Jacobians and central differences of the
/// step (for the models' tests).
#[cfg(test)]
pub fn worst_jacobian_error<const N: usize>(step: impl Fn(&SVector<f64, N>, &SVector<f64, NU>) -> Step<N>, x: &SVector<f64, N>, u: &SVector<f64, NU>) -> f64 {
    let (_, a, b) = step(x, u);
    let eps = 1e-6;
    let mut worst: f64 = 0.0;
    for c in 0..N {
        let (mut xp, mut xm) = (*x, *x);
        xp[c] += eps;
        xm[c] -= eps;
        let d = (step(&xp, u).0 - step(&xm, u).0) / (2.0 * eps);
        for r in 0..N {
            worst = worst.max((d[r] - a[(r, c)]).abs() / (1.0 + a[(r, c)].abs()));
        }
    }
    for c in 0..NU {
        let (mut up, mut um) = (*u, *u);
        up[c] += eps;
        um[c] -= eps;
        let d = (step(x, &up).0 - step(x, &um).0) / (2.0 * eps);
        for r in 0..N {
            worst = worst.max((d[r] - b[(r, c)]).abs() / (1.0 + b[(r, c)].abs()));
        }
    }
    worst
}

/// Entries of the step's Jacobians that are non-zero outside a declared pattern, over `points`
/// (for the models' tests).
#[cfg(test)]
pub fn outside_pattern<const N: usize>(
    step: impl Fn(&SVector<f64, N>, &SVector<f64, NU>) -> Step<N>,
    pattern: &(nalgebra::DMatrix<bool>, nalgebra::DMatrix<bool>),
    points: &[(SVector<f64, N>, SVector<f64, NU>)],
) -> Vec<String> {
    let mut bad = Vec::new();
    for (x, u) in points {
        let (_, a, b) = step(x, u);
        for r in 0..N {
            for c in 0..N {
                if !pattern.0[(r, c)] && a[(r, c)] != 0.0 {
                    bad.push(format!("A[{r},{c}] = {}", a[(r, c)]));
                }
            }
            for c in 0..NU {
                if !pattern.1[(r, c)] && b[(r, c)] != 0.0 {
                    bad.push(format!("B[{r},{c}] = {}", b[(r, c)]));
                }
            }
        }
    }
    bad
}

/// Deterministic pseudo-random numbers in [-0.5, 0.5) for tests.
#[cfg(test)]
pub fn test_random(seed: &mut u64) -> f64 {
    *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}
