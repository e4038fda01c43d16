//! First-order rotor dynamics with allocation and saturation (SPEC §4).
//!
//! - Allocation: the inverse mixer, `w_i²` clipped to `[w_min², w_max²]`. A rotor's
//!   saturation flag is set when its command lies strictly outside the limits (a command
//!   exactly at a limit is not clipped and not flagged).
//! - Optional attitude priority: the yaw torque is scaled down (by the largest factor in
//!   [0, 1] that fits) before anything is clipped, keeping thrust, roll and pitch.
//! - Lag (eq. 2.37) `w / w_cmd = 1/(T_m s + 1)`, discretised exactly for a command held over
//!   the step: `w <- w_cmd + (w - w_cmd) exp(-h/T_m)`; `T_m = 0` is the ideal motor.
//! - PWM (eq. 2.35–2.37): steady-state speed `K_pwm u_PWM`, duty clamped to [0, 1].

use nalgebra::Vector4;

use crate::mixer::{allocate, Wrench};
use crate::params::Rotors;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// w_min (rad/s)
    pub min: f64,
    /// w_max (rad/s)
    pub max: f64,
}

/// Squared speeds clipped to the limits, with a flag per rotor that was clipped.
pub fn clip_squared(w2: &Vector4<f64>, lim: &Limits) -> (Vector4<f64>, [bool; 4]) {
    let (lo, hi) = (lim.min * lim.min, lim.max * lim.max);
    let flags = std::array::from_fn(|i| w2[i] < lo || w2[i] > hi);
    (w2.map(|x| x.clamp(lo, hi)), flags)
}

/// Squared speeds for `u` with yaw authority given up first when the rotors saturate.
pub fn allocate_attitude_first(r: &Rotors, u: &Wrench, lim: &Limits) -> Vector4<f64> {
    let (lo, hi) = (lim.min * lim.min, lim.max * lim.max);
    let base = allocate(r, &Wrench::new(u[0], u[1], u[2], 0.0));
    let yaw = allocate(r, &Wrench::new(0.0, 0.0, 0.0, u[3]));
    let mut s: f64 = 1.0;
    for i in 0..4 {
        if base[i] < lo || base[i] > hi || yaw[i] == 0.0 {
            continue; // infeasible even without yaw: clipped below
        }
        let bound = if yaw[i] > 0.0 { (hi - base[i]) / yaw[i] } else { (lo - base[i]) / yaw[i] };
        s = s.min(bound);
    }
    base + yaw * s.clamp(0.0, 1.0)
}

/// One exact step of the first-order lag.
pub fn lag(w: f64, command: f64, h: f64, time_constant: f64) -> f64 {
    if time_constant <= 0.0 {
        command
    } else {
        command + (w - command) * (-h / time_constant).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mixer::mix;

    const LIM: Limits = Limits { min: 0.0, max: 280.0 };

    #[test]
    fn step_reaches_63_percent_at_the_time_constant() {
        let tm = 0.05;
        let mut w = 0.0;
        for _ in 0..5 {
            w = lag(w, 200.0, 0.01, tm);
        }
        assert!((w / 200.0 - (1.0 - (-1.0f64).exp())).abs() < 1e-12, "{w}");
        assert!((w / 200.0 - 0.632).abs() < 1e-3);
        assert_eq!(lag(17.0, 200.0, 0.01, 0.0), 200.0);
    }

    #[test]
    fn flags_switch_exactly_at_the_limits() {
        let hi = 280.0f64 * 280.0;
        let at = Vector4::new(hi, 0.0, 1.0, hi);
        assert_eq!(clip_squared(&at, &LIM).1, [false; 4]);
        let above = Vector4::new(f64::from_bits(hi.to_bits() + 1), -f64::MIN_POSITIVE, 1.0, hi);
        let (clipped, flags) = clip_squared(&above, &LIM);
        assert_eq!(flags, [true, true, false, false]);
        assert_eq!(clipped, Vector4::new(hi, 0.0, 1.0, hi));
    }

    #[test]
    fn attitude_priority_gives_up_yaw_only() {
        let r = Rotors::default();
        // Thrust near the top plus full roll torque and a large yaw torque.
        let u = Wrench::new(7.5, 0.2, 0.0, 0.05);
        let w2 = allocate_attitude_first(&r, &u, &LIM);
        assert!(w2.iter().all(|&x| x <= 280.0f64.powi(2) + 1e-6 && x >= -1e-9), "{w2:?}");
        let got = mix(&r, &w2);
        assert!((got[0] - u[0]).abs() < 1e-9 && (got[1] - u[1]).abs() < 1e-12 && (got[2] - u[2]).abs() < 1e-12);
        assert!(got[3] < u[3] && got[3] >= 0.0, "yaw reduced: {}", got[3]);
        // Feasible commands are untouched.
        let easy = Wrench::new(4.77, 0.01, -0.01, 0.001);
        assert!((mix(&r, &allocate_attitude_first(&r, &easy, &LIM)) - easy).abs().max() < 1e-12);
    }
}
