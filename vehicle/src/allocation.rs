//! Prioritised allocation: the rotor-feasible wrench closest to a command, by priority.
//!
//! When a commanded wrench lies outside the rotor set, something must give. The rule here is
//! the one of Faessler, Falanga and Scaramuzza, "Thrust Mixing, Saturation, and Body-Rate
//! Control for Accurate Aggressive Quadrotor Flight" (IEEE Robotics and Automation Letters
//! 2(2), 2017, §IV), which PX4's multirotor mixer also follows (roll/pitch first, then
//! collective thrust, yaw last): attitude is what keeps the vehicle flying, and yaw authority
//! is the weakest (`2 d` against `l b` per unit of `w²`) and the least urgent.
//!
//! In units of squared rotor speed, with `A = T/(4b)`, `X = tau_x/(2lb)`, `Y = tau_y/(2lb)`,
//! `Z = tau_z/(4d)`, the rotors need `w² = (A - Y + Z, A - X - Z, A + Y + Z, A + X - Z)`, each
//! within `[lo, hi] = [w_min², w_max²]`. Let `r = (hi - lo)/2`:
//!
//! 0. a feasible command is returned unchanged;
//! 1. roll/pitch: if `m = max(|X|, |Y|) > r`, `X` and `Y` are scaled by `r/m` (the torque's
//!    direction kept) — no thrust could carry more;
//! 2. thrust: `A` is clamped to `[lo + m, hi - m]` (with the scaled `m`), the thrusts at which
//!    the roll/pitch torques fit;
//! 3. yaw: `Z` is clamped to the interval that keeps all four rotors within the limits for
//!    these `A, X, Y`, i.e. `[max(lo - A + |Y|, A + |X| - hi), min(hi - A - |Y|, A - |X| - lo)]`,
//!    which contains 0.
//!
//! So a command that only the yaw torque makes infeasible keeps its thrust and roll/pitch
//! torques exactly; every step is a continuous map, so the allocation is continuous in the
//! command. [`Allocation::cut`] says which components changed, for the controllers'
//! anti-windup.

use nalgebra::Vector4;

use crate::rotors::{Vehicle, Wrench};

/// A rotor-feasible wrench and how it was obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// The wrench the rotors produce (the command itself when it was feasible).
    pub wrench: Wrench,
    /// Squared rotor speeds of `wrench`, within `[w_min², w_max²]`.
    pub squared_speeds: Vector4<f64>,
    /// Which of `T, tau_x, tau_y, tau_z` the allocation changed.
    pub cut: [bool; 4],
}

impl Allocation {
    /// Did the command need any change?
    pub fn changed(&self) -> bool {
        self.cut.iter().any(|&c| c)
    }

    /// Rotor speeds (rad/s).
    pub fn speeds(&self) -> Vector4<f64> {
        self.squared_speeds.map(|x| x.max(0.0).sqrt())
    }
}

impl Vehicle {
    /// The prioritised allocation of `u` (module docs). A non-finite command gives hover-free
    /// zero torque at the lowest thrust, flagged as cut everywhere.
    pub fn prioritised(&self, u: &Wrench) -> Allocation {
        let (lo, hi) = self.limits.squared();
        let w2 = self.rotors.allocate(u);
        if w2.iter().all(|&x| !self.limits.outside(x)) {
            return Allocation { wrench: *u, squared_speeds: w2.map(|x| x.clamp(lo, hi)), cut: [false; 4] };
        }
        let (b, d, l) = (self.rotors.thrust_coeff, self.rotors.drag_coeff, self.rotors.arm);
        let finite = u.iter().all(|x| x.is_finite());
        let (a0, x0, y0, z0) = if finite { (u[0] / (4.0 * b), u[1] / (2.0 * l * b), u[2] / (2.0 * l * b), u[3] / (4.0 * d)) } else { (lo, 0.0, 0.0, 0.0) };
        let r = 0.5 * (hi - lo);
        let m = x0.abs().max(y0.abs());
        let (x, y) = if m > r { (x0 * r / m, y0 * r / m) } else { (x0, y0) };
        let m = x.abs().max(y.abs());
        let a = a0.clamp(lo + m, (hi - m).max(lo + m));
        let z_lo = (lo - a + y.abs()).max(a + x.abs() - hi);
        let z_hi = (hi - a - y.abs()).min(a - x.abs() - lo);
        let z = z0.clamp(z_lo.min(0.0), z_hi.max(0.0));
        let w2 = Vector4::new(a - y + z, a - x - z, a + y + z, a + x - z).map(|v| v.clamp(lo, hi));
        let cut = if finite { [a != a0, x != x0, y != y0, z != z0] } else { [true; 4] };
        // components that were kept are returned exactly as commanded (the mixer round trip
        // would move them by an ulp)
        let mixed = self.rotors.mix(&w2);
        let wrench = Wrench::from_fn(|k, _| if cut[k] { mixed[k] } else { u[k] });
        Allocation { wrench, squared_speeds: w2, cut }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::*;
    use crate::rotors::{RotorLimits, Rotors};

    fn vehicle() -> Vehicle {
        Vehicle::default()
    }

    /// A deterministic spread of commands, many far outside the rotor set.
    fn commands() -> Vec<Wrench> {
        (0..4000)
            .map(|i| {
                let s = i as f64;
                Wrench::new(12.0 * (0.5 + 0.55 * (s * 0.37).sin()), 1.2 * (s * 1.31).cos(), 1.2 * (s * 0.71).sin(), 0.12 * (s * 2.13).cos())
            })
            .collect()
    }

    #[test]
    fn feasible_commands_are_returned_unchanged() {
        let v = vehicle();
        let mut n = 0;
        let near_hover = commands().into_iter().map(|u| Wrench::new(4.77 + 0.4 * (u[0] - 6.0), 0.25 * u[1], 0.25 * u[2], 0.25 * u[3]));
        for u in commands().into_iter().chain(near_hover) {
            if v.is_feasible(&u) {
                let a = v.prioritised(&u);
                assert_eq!(a.wrench, u);
                assert!(!a.changed());
                n += 1;
            }
        }
        assert!(n > 100, "{n} feasible commands in the sample");
    }

    #[test]
    fn every_result_is_rotor_feasible() {
        let v = Vehicle::new(Rotors::default(), RotorLimits { min: 50.0, max: 280.0 }).unwrap();
        for u in commands() {
            let a = v.prioritised(&u);
            assert!(v.is_feasible(&a.wrench), "{u} -> {}", a.wrench);
            let back = v.rotors.mix(&a.squared_speeds);
            assert!((back - a.wrench).abs().max() < 1e-9, "{back} vs {}", a.wrench);
        }
    }

    #[test]
    fn only_yaw_is_cut_when_only_yaw_makes_it_infeasible() {
        let v = vehicle();
        let hover = MASS * GRAVITY;
        // roll torque and thrust fit, the yaw torque does not
        for (t, tx, ty, tz) in [(hover, 0.2, 0.0, 0.05), (hover, 0.0, -0.3, -0.04), (7.5, 0.2, 0.1, 0.03), (2.0, 0.05, 0.05, 0.02)] {
            let u = Wrench::new(t, tx, ty, tz);
            assert!(!v.is_feasible(&u) && v.is_feasible(&Wrench::new(t, tx, ty, 0.0)), "{u}");
            let a = v.prioritised(&u);
            assert_eq!(a.cut, [false, false, false, true], "{u}");
            assert_eq!((a.wrench[0], a.wrench[1], a.wrench[2]), (t, tx, ty));
            assert!(a.wrench[3].abs() < tz.abs() && a.wrench[3] * tz >= 0.0, "yaw reduced towards 0: {}", a.wrench[3]);
            // and it is the largest yaw that fits: a little more is infeasible
            let more = Wrench::new(t, tx, ty, a.wrench[3] * (1.0 + 1e-6) + 1e-9 * tz.signum());
            assert!(!v.is_feasible(&more), "{more}");
        }
    }

    #[test]
    fn roll_and_pitch_come_before_thrust() {
        let v = vehicle();
        // full thrust leaves no room for torque: the thrust is lowered, the torques kept
        let u = Wrench::new(9.3585, 0.2, -0.1, 0.0);
        let a = v.prioritised(&u);
        assert_eq!(a.cut, [true, false, false, false]);
        assert!(a.wrench[0] < 9.3585 && (a.wrench[1] - 0.2).abs() < 1e-15 && (a.wrench[2] + 0.1).abs() < 1e-15);
        // torques beyond any thrust are scaled down with their direction kept
        let u = Wrench::new(4.0, 1.2, 0.6, 0.0);
        let a = v.prioritised(&u);
        assert!(a.cut[1] && a.cut[2]);
        assert!((a.wrench[1] / a.wrench[2] - 2.0).abs() < 1e-9, "{}", a.wrench);
        let (_, hi) = v.wrench_box();
        assert!((a.wrench[1] - hi[1]).abs() < 1e-9);
    }

    #[test]
    fn the_allocation_is_continuous() {
        let v = vehicle();
        // along a path that crosses the boundary of the rotor set several times, nearby
        // commands give nearby results (a Lipschitz bound in wrench units)
        let path = |s: f64| Wrench::new(4.77 + 5.0 * (3.0 * s).sin(), 0.7 * (5.0 * s).cos(), 0.7 * (7.0 * s).sin(), 0.08 * (11.0 * s).sin());
        let ds = 1e-5;
        let mut worst: f64 = 0.0;
        let mut prev = v.prioritised(&path(0.0)).wrench;
        for k in 1..200_000 {
            let u = path(k as f64 * ds);
            let a = v.prioritised(&u).wrench;
            let step_in = (u - path((k - 1) as f64 * ds)).abs().max();
            worst = worst.max((a - prev).abs().max() / step_in);
            prev = a;
        }
        assert!(worst < 20.0, "largest output change per input change {worst}");
    }

    #[test]
    fn non_finite_commands_give_a_feasible_wrench() {
        let a = vehicle().prioritised(&Wrench::new(f64::NAN, 0.0, 0.0, 0.0));
        assert!(a.wrench.iter().all(|x| x.is_finite()));
        assert_eq!(a.cut, [true; 4]);
    }
}
