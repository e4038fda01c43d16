//! NMPC's tracking cost (MODEL.md §7.2): every stage's target is the reference state, the
//! state bounds are soft rows.

use super::euler_model::X;
use super::ocp::Ocp;

/// Write the stage targets `ys` (`N + 1`) and the state bounds `(index, lo, hi)` into `ocp`.
pub fn set_up(ocp: &mut Ocp, ys: &[X], bounds: &[(usize, f64, f64)]) {
    for (j, y) in ys.iter().enumerate() {
        ocp.set_target(j, y.as_slice());
    }
    ocp.set_soft_bounds(|_, k| (bounds[k].1, bounds[k].2));
}
