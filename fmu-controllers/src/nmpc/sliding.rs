//! PSMC's sliding cost (MODEL.md §7.3): per channel the sliding variable `s = e' + lambda e`
//! (the cost's output map `M` gives `M x`, so the target of stage `j` is `M r_j - s_ref[j]`),
//! against the reaching law's references
//!
//! ```text
//! s_ref[0] = s[k],   s_ref[j+1] = (1 - h sigma) s_ref[j] - h mu psign(s_ref[j])
//! ```
//!
//! and, at the last stage, the band `|s_i[N]| <= h mu_i / (1 - h sigma_i)` as soft rows after
//! the state bounds.

use super::euler_model::{ix, X};
use super::ocp::Ocp;

/// The reaching law's gains per channel (x, y, z, phi, theta, psi) and the period.
pub struct ReachingLaw<'a> {
    pub lambda: &'a [f64; 6],
    pub sigma: &'a [f64; 6],
    pub mu: &'a [f64; 6],
    pub eta: &'a [f64; 6],
    pub h: f64,
}

impl ReachingLaw<'_> {
    /// `M x`: per channel `lambda x + x'`.
    fn surface(&self, x: &X) -> [f64; 6] {
        std::array::from_fn(|i| self.lambda[i] * x[ix::value(i)] + x[ix::rate(i)])
    }
}

/// Write the targets and soft rows of the sliding cost into `ocp` for the stage references
/// `ys` and the measurement `x0`; returns the measured sliding variables `s = M (r - x)` and
/// the reaching law's next reference (the FMU's `s_*`, `s_ref_*`).
pub fn set_up(ocp: &mut Ocp, ys: &[X], x0: &X, bounds: &[(usize, f64, f64)], law: &ReachingLaw<'_>) -> ([f64; 6], [f64; 6]) {
    let n = ys.len() - 1;
    let nb = bounds.len();
    let (h, sigma, mu, eta) = (law.h, law.sigma, law.mu, law.eta);
    let mr0 = law.surface(&ys[0]);
    let mx0 = law.surface(x0);
    let mut sref: [f64; 6] = std::array::from_fn(|i| mr0[i] - mx0[i]);
    let surface = sref;
    let mut next = sref;
    for (j, y) in ys.iter().enumerate() {
        let mr = law.surface(y);
        let target: [f64; 6] = std::array::from_fn(|i| mr[i] - sref[i]);
        ocp.set_target(j, &target);
        for i in 0..6 {
            sref[i] = (1.0 - h * sigma[i]) * sref[i] - h * mu[i] * crate::cascade::psign(sref[i], eta[i]);
        }
        if j == 0 {
            next = sref;
        }
    }
    let band: [f64; 6] = std::array::from_fn(|i| h * mu[i] / (1.0 - h * sigma[i]));
    let mrn = law.surface(&ys[n]);
    ocp.set_soft_bounds(|_, k| if k < nb { (bounds[k].1, bounds[k].2) } else { (mrn[k - nb] - band[k - nb], mrn[k - nb] + band[k - nb]) });
    (surface, next)
}
