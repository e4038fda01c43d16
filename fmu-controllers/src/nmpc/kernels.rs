//! Fixed-size kernels of the Riccati recursion ([`super::riccati`]) and of the RK4 Jacobians
//! ([`super::integrate`]), written as column updates
//! (`out[:, c] += a[:, k] b[k, c]`): the inner loop runs down a contiguous column, and the
//! compiler unrolls and vectorises it for our sizes (12 or 13 states, 4 inputs), where
//! nalgebra's generic products are slower (docs/PERFORMANCE.md, "The QP solver's rules").
//! Every output entry is summed in the order of `k`, so a result does not depend on the vector
//! width the compiler chose.
//!
//! **AVX2.** The QP solve ([`super::riccati::Riccati::solve`]) and the RK4 step
//! ([`super::integrate::rk4`]) are compiled twice, for the x86-64 baseline (SSE2, two-wide)
//! and with AVX2 (four-wide), everything they call per iteration inlined into both
//! (`#[inline(always)]`), and run as the latter on a CPU that has it (`std`'s run-time
//! detection). FMA is not enabled: a fused multiply-add rounds
//! once where the baseline rounds twice, so with it the same run would differ between machines.
//! Without it every operation and its rounding is the baseline's, the compiler does not
//! reassociate floating-point sums, and both versions give the same result bit for bit (the
//! test `the_avx2_versions_are_the_baseline_bit_for_bit`; whole scenario runs compared cell by
//! cell too).

use nalgebra::{ArrayStorage, SMatrix};

/// `out[:, c] = sum_k a[:, k] b[k, c]` over the `k` of `ks(c)`, in their order: a local column
/// stays in registers across the `k` loop.
#[inline(always)]
fn column_updates<const R: usize, const K: usize, const C: usize, I: IntoIterator<Item = usize>>(
    a: &[[f64; R]; K],
    b: &[[f64; K]; C],
    ks: impl Fn(usize) -> I,
) -> SMatrix<f64, R, C> {
    let mut out = [[0.0; R]; C];
    for (c, col) in out.iter_mut().enumerate() {
        let mut o = [0.0; R];
        for k in ks(c) {
            let bkc = b[c][k];
            let ak = &a[k];
            for r in 0..R {
                o[r] += ak[r] * bkc;
            }
        }
        *col = o;
    }
    SMatrix::from_data(ArrayStorage(out))
}

/// `a b`. Two columns are built at once: each column's sums are chains of dependent
/// additions, and two independent chains keep the adders busy (every entry is still summed in
/// the order of `k`).
#[inline(always)]
pub fn mul<const R: usize, const K: usize, const C: usize>(a: &SMatrix<f64, R, K>, b: &SMatrix<f64, K, C>) -> SMatrix<f64, R, C> {
    let (a, b) = (&a.data.0, &b.data.0);
    let mut out = [[0.0; R]; C];
    let mut c = 0;
    while c + 1 < C {
        let (mut o0, mut o1) = ([0.0; R], [0.0; R]);
        for k in 0..K {
            let (b0, b1) = (b[c][k], b[c + 1][k]);
            let ak = &a[k];
            for r in 0..R {
                o0[r] += ak[r] * b0;
                o1[r] += ak[r] * b1;
            }
        }
        out[c] = o0;
        out[c + 1] = o1;
        c += 2;
    }
    if c < C {
        out[c] = column_updates::<R, K, 1, _>(a, &[b[c]], |_| 0..K).data.0[0];
    }
    SMatrix::from_data(ArrayStorage(out))
}

/// The structural non-zeros of a square matrix by column: `rows[c][..count[c]]` are the rows
/// of column `c` that may be non-zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pattern<const N: usize> {
    pub rows: [[usize; N]; N],
    pub count: [usize; N],
}

impl<const N: usize> Pattern<N> {
    pub fn dense() -> Pattern<N> {
        Pattern::new(|_, _| true)
    }

    pub fn new(nonzero: impl Fn(usize, usize) -> bool) -> Pattern<N> {
        let mut p = Pattern { rows: [[0; N]; N], count: [0; N] };
        for c in 0..N {
            for r in 0..N {
                if nonzero(r, c) {
                    p.rows[c][p.count[c]] = r;
                    p.count[c] += 1;
                }
            }
        }
        p
    }
}

/// `m a` for an `a` with the pattern `pattern` (its other entries are taken as zero).
#[inline(always)]
pub fn mul_sparse<const R: usize, const N: usize>(m: &SMatrix<f64, R, N>, a: &SMatrix<f64, N, N>, pattern: &Pattern<N>) -> SMatrix<f64, R, N> {
    column_updates(&m.data.0, &a.data.0, |c| pattern.rows[c][..pattern.count[c]].iter().copied())
}

/// A matrix's non-zeros by column, found by a scan (any model's continuous Jacobian serves:
/// the Euler model's has 24 non-zeros of 144), for products that skip the zeros.
pub struct SparseCols<'a, const R: usize, const K: usize> {
    m: &'a SMatrix<f64, R, K>,
    rows: [[usize; R]; K],
    count: [usize; K],
}

impl<'a, const R: usize, const K: usize> SparseCols<'a, R, K> {
    #[inline(always)]
    pub fn of(m: &'a SMatrix<f64, R, K>) -> Self {
        let mut rows = [[0usize; R]; K];
        let mut count = [0usize; K];
        for k in 0..K {
            for r in 0..R {
                if m.data.0[k][r] != 0.0 {
                    rows[k][count[k]] = r;
                    count[k] += 1;
                }
            }
        }
        SparseCols { m, rows, count }
    }

    /// `J b` (`J` the scanned matrix), each entry summed in the order of `k`.
    #[inline(always)]
    pub fn mul<const C: usize>(&self, b: &SMatrix<f64, K, C>) -> SMatrix<f64, R, C> {
        let (jd, bd) = (&self.m.data.0, &b.data.0);
        let mut out = [[0.0; R]; C];
        for c in 0..C {
            let o = &mut out[c];
            for k in 0..K {
                let bkc = bd[c][k];
                for &r in &self.rows[k][..self.count[k]] {
                    o[r] += jd[k][r] * bkc;
                }
            }
        }
        SMatrix::from_data(ArrayStorage(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_equal_nalgebra() {
        let a = SMatrix::<f64, 12, 12>::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
        let p = SMatrix::<f64, 12, 12>::from_fn(|i, j| ((i + 2 * j) % 5) as f64 * 0.5);
        let b = SMatrix::<f64, 12, 4>::from_fn(|i, j| (i as f64 - j as f64) * 0.25);
        assert!((mul(&p, &a) - p * a).amax() < 1e-12);
        assert!((mul(&p, &b) - p * b).amax() < 1e-12);
        let pattern = Pattern::<12>::new(|r, c| (r + c) % 3 != 0);
        let sparse = SMatrix::<f64, 12, 12>::from_fn(|r, c| if (r + c) % 3 != 0 { a[(r, c)] } else { 0.0 });
        assert!((mul_sparse(&p, &sparse, &pattern) - p * sparse).amax() < 1e-12);
        let b4 = b.transpose();
        assert!((mul_sparse(&b4, &sparse, &pattern) - b4 * sparse).amax() < 1e-12);
        assert!((mul_sparse(&p, &a, &Pattern::dense()) - p * a).amax() < 1e-12);
        // the scanned sparse product: J M
        let pm = SMatrix::<f64, 12, 12>::from_fn(|i, j| ((i * 5 + j * 7) % 13) as f64 * 0.37 - 2.1);
        let sc = SparseCols::of(&sparse);
        assert!((sc.mul(&pm) - sparse * pm).amax() < 1e-12);
        assert!((sc.mul(&b) - sparse * b).amax() < 1e-12);
    }
}
