//! The communication points `t_n = t0 + n h` of a fixed-step run.
//!
//! When `t0` and `h` are whole nanoseconds (0.01 s is 10,000,000 ns), the points are counted in
//! integer nanoseconds and converted once, `t_n = (T0 + n H) / 1e9`: the correctly rounded
//! `t0 + n h`, the same clock as libcosim's (a 64-bit nanosecond count). Otherwise `t_n` is
//! `t0 + n h` in floating point. Each step is `h_n = t_(n+1) - t_n`, computed from the two
//! points, so that `t_n + h_n` is `t_(n+1)` exactly (Sterbenz: the difference of two nearby
//! doubles is exact) and an FMU's own time never drifts from the master's. `h_n` differs from
//! `h` by the spacing of the doubles at `t_n` at most (0.0099999999999999985 for 0.01 at some
//! points, 0.010000000000001563 near 8 s), which an FMU must accept as `h`.

/// Nanoseconds per second.
const NS: f64 = 1e9;

/// The grid of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    start: f64,
    step: f64,
    /// `(T0, H)` in whole nanoseconds, where both are.
    ns: Option<(i64, i64)>,
}

/// `x` seconds as whole nanoseconds, if it is one (to a millionth of a nanosecond).
fn whole_ns(x: f64) -> Option<i64> {
    let n = (x * NS).round();
    ((x * NS - n).abs() <= 1e-6 * n.abs().max(1.0) && n.abs() < 2f64.powi(53)).then_some(n as i64)
}

impl Grid {
    pub fn new(start: f64, step: f64) -> Grid {
        let ns = match (whole_ns(start), whole_ns(step)) {
            (Some(t0), Some(h)) if h > 0 => Some((t0, h)),
            _ => None,
        };
        Grid { start, step, ns }
    }

    /// `t_n`.
    pub fn time(&self, n: u64) -> f64 {
        match self.ns {
            Some((t0, h)) => match i64::try_from(n).ok().and_then(|n| n.checked_mul(h)).and_then(|nh| nh.checked_add(t0)) {
                Some(t) if (t as f64).abs() < 2f64.powi(53) => t as f64 / NS,
                _ => self.start + n as f64 * self.step,
            },
            None => self.start + n as f64 * self.step,
        }
    }

    /// `h_n = t_(n+1) - t_n`.
    pub fn step(&self, n: u64) -> f64 {
        self.time(n + 1) - self.time(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_nanosecond_grids_are_correctly_rounded_and_steps_land_exactly() {
        let g = Grid::new(0.0, 0.01);
        for n in 0..100_000u64 {
            // the correctly rounded n / 100, as libcosim's nanosecond clock gives it
            assert_eq!(g.time(n), (n * 10_000_000) as f64 / 1e9, "t_{n}");
            assert_eq!(g.time(n) + g.step(n), g.time(n + 1), "t_{n} + h_{n}");
            // h_n is 0.01 to the spacing of the doubles at t_(n+1)
            assert!((g.step(n) - 0.01).abs() <= 2.0 * f64::EPSILON * g.time(n + 1).max(1.0), "h_{n} = {}", g.step(n));
        }
        // 3 x 0.01 in floating point is 0.030000000000000002; the grid's point is 0.03
        assert_eq!(g.time(3), 0.03);
        let shifted = Grid::new(1.5, 0.005);
        assert_eq!(shifted.time(7), 1.535);
    }

    #[test]
    fn other_grids_fall_back_to_floating_point() {
        let g = Grid::new(0.0, 1e-10 / 3.0);
        assert_eq!(g.time(3), 3.0 * (1e-10 / 3.0));
        let far = Grid::new(0.0, 1.0);
        // past 2^53 ns the count no longer fits a double exactly
        assert_eq!(far.time(1 << 40), (1u64 << 40) as f64);
    }
}
