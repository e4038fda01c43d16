//! First-order rotor dynamics (MODEL.md §4). Allocation, the rotor limits and the prioritised
//! allocation are the `vehicle` crate's ([`vehicle::Vehicle::prioritised`]), shared with the
//! controllers.
//!
//! - Lag (eq. 2.37) `w / w_cmd = 1/(T_m s + 1)`, discretised exactly for a command held over
//!   the step: `w <- w_cmd + (w - w_cmd) exp(-h/T_m)`; `T_m = 0` is the ideal motor.
//! - PWM (eq. 2.35–2.37): steady-state speed `K_pwm u_PWM`, duty clamped to [0, 1].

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
    use nalgebra::Vector4;
    use vehicle::{RotorLimits, FEASIBILITY_TOLERANCE};

    const LIM: RotorLimits = RotorLimits { min: 0.0, max: 280.0 };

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
    fn flags_switch_at_the_limits_beyond_rounding() {
        let hi = 280.0f64 * 280.0;
        let tol = FEASIBILITY_TOLERANCE * hi;
        // at the limit, and a few ulps beyond it (a mixer round trip), is not clipped
        let at = Vector4::new(hi, 0.0, 1.0, f64::from_bits(hi.to_bits() + 4));
        assert_eq!(LIM.clip_squared(&at).1, [false; 4]);
        let above = Vector4::new(hi + 2.0 * tol, -2.0 * tol, 1.0, hi);
        let (clipped, flags) = LIM.clip_squared(&above);
        assert_eq!(flags, [true, true, false, false]);
        assert_eq!(clipped, Vector4::new(hi, 0.0, 1.0, hi));
    }
}
