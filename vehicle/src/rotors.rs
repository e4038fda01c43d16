//! Mixer, allocation and the rotor-speed feasible set (MODEL.md §1, erratum 18).
//!
//! "+" layout: rotor 1 at `(+l, 0, 0)`, 2 at `(0, -l, 0)`, 3 at `(-l, 0, 0)`, 4 at `(0, +l, 0)`;
//! rotors 1 and 3 spin clockwise seen from above. With `w²` the squared rotor speeds:
//!
//! ```text
//! T     = b (w1² + w2² + w3² + w4²)          w1² = T/(4b) - tau_y/(2lb) + tau_z/(4d)
//! tau_x = l b (w4² - w2²)                    w2² = T/(4b) - tau_x/(2lb) - tau_z/(4d)
//! tau_y = l b (w3² - w1²)                    w3² = T/(4b) + tau_y/(2lb) + tau_z/(4d)
//! tau_z = d (w1² - w2² + w3² - w4²)          w4² = T/(4b) + tau_x/(2lb) - tau_z/(4d)
//! ```
//!
//! A wrench is feasible when `w_min² <= w_i² <= w_max²` for every rotor: a polytope in wrench
//! space (the image of the box of squared speeds under the mixer). Its bounding box,
//! `T in [4 b w_min², 4 b w_max²]`, `|tau_x|, |tau_y| <= l b (w_max² - w_min²)`,
//! `|tau_z| <= 2 d (w_max² - w_min²)`, is the thesis' input set (eq. 2.23); at hover thrust most
//! of the box is outside the polytope.

use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

use crate::constants::*;

/// A wrench `u = [T, tau_x, tau_y, tau_z]` (N, N·m, N·m, N·m).
pub type Wrench = Vector4<f64>;

/// The rotor constants of the mixer.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rotors {
    /// b (N/(rad/s)²)
    pub thrust_coeff: f64,
    /// d (N·m/(rad/s)²)
    pub drag_coeff: f64,
    /// l (m)
    pub arm: f64,
}

impl Default for Rotors {
    fn default() -> Self {
        Rotors { thrust_coeff: THRUST_COEFF, drag_coeff: DRAG_COEFF, arm: ARM }
    }
}

impl Rotors {
    /// Thrust and body torques from the squared rotor speeds (eq. 2.21).
    pub fn mix(&self, w2: &Vector4<f64>) -> Wrench {
        let (b, d, l) = (self.thrust_coeff, self.drag_coeff, self.arm);
        Vector4::new(b * (w2[0] + w2[1] + w2[2] + w2[3]), l * b * (w2[3] - w2[1]), l * b * (w2[2] - w2[0]), d * (w2[0] - w2[1] + w2[2] - w2[3]))
    }

    /// Squared rotor speeds that produce `u` (the inverse mixer `M⁻¹ u`). Entries may lie
    /// outside the limits (or be negative) for wrenches the rotors cannot produce.
    pub fn allocate(&self, u: &Wrench) -> Vector4<f64> {
        let g = self.allocation_rows();
        Vector4::from_fn(|i, _| g[i].dot(u))
    }

    /// The rows of `M⁻¹`: `w_i² = rows[i] · u`. The rotor set is `w_min² <= rows[i] · u <= w_max²`.
    pub fn allocation_rows(&self) -> [Wrench; 4] {
        let (b, d, l) = (self.thrust_coeff, self.drag_coeff, self.arm);
        let (t, xy, z) = (1.0 / (4.0 * b), 1.0 / (2.0 * l * b), 1.0 / (4.0 * d));
        [Wrench::new(t, 0.0, -xy, z), Wrench::new(t, -xy, 0.0, -z), Wrench::new(t, 0.0, xy, z), Wrench::new(t, xy, 0.0, -z)]
    }
}

/// `w1 - w2 + w3 - w4`, the net rotor speed of the gyroscopic torque (eq. 2.6).
pub fn net_rotor_speed(w: &Vector4<f64>) -> f64 {
    w[0] - w[1] + w[2] - w[3]
}

/// Rotor speed limits (rad/s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RotorLimits {
    /// w_min (rad/s)
    pub min: f64,
    /// w_max (rad/s)
    pub max: f64,
}

impl Default for RotorLimits {
    fn default() -> Self {
        RotorLimits { min: ROTOR_MIN, max: ROTOR_MAX }
    }
}

/// Relative tolerance of the feasibility tests: the mixer round trip `M⁻¹ M w²` is exact to
/// a few ulps, so a command placed on the boundary must not count as outside it.
pub const FEASIBILITY_TOLERANCE: f64 = 1e-9;

impl RotorLimits {
    /// `(w_min², w_max²)`.
    pub fn squared(&self) -> (f64, f64) {
        (self.min * self.min, self.max * self.max)
    }

    /// Is one squared speed outside the limits (beyond the rounding tolerance, or not finite)?
    pub fn outside(&self, w2: f64) -> bool {
        let (lo, hi) = self.squared();
        let tol = FEASIBILITY_TOLERANCE * hi;
        !(w2 >= lo - tol && w2 <= hi + tol)
    }

    /// Squared speeds clipped to the limits, with a flag per rotor whose command was outside
    /// them ([`RotorLimits::outside`]).
    pub fn clip_squared(&self, w2: &Vector4<f64>) -> (Vector4<f64>, [bool; 4]) {
        let (lo, hi) = self.squared();
        (w2.map(|x| x.clamp(lo, hi)), std::array::from_fn(|i| self.outside(w2[i])))
    }
}

/// The rotors and their limits: what decides which wrenches the vehicle can produce.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub rotors: Rotors,
    pub limits: RotorLimits,
}

impl Vehicle {
    /// Check the constants: b, d, l > 0 and `0 <= w_min < w_max`, all finite.
    pub fn new(rotors: Rotors, limits: RotorLimits) -> Result<Vehicle, String> {
        for (name, v) in [("b", rotors.thrust_coeff), ("d", rotors.drag_coeff), ("l", rotors.arm)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("'{name}' must be finite and > 0, got {v}"));
            }
        }
        if !(limits.min.is_finite() && limits.max.is_finite() && limits.min >= 0.0 && limits.min < limits.max) {
            return Err(format!("rotor limits need 0 <= w_min < w_max, got w_min = {} and w_max = {}", limits.min, limits.max));
        }
        Ok(Vehicle { rotors, limits })
    }

    /// Is `u` inside the rotor set (to the rounding tolerance)?
    pub fn is_feasible(&self, u: &Wrench) -> bool {
        self.rotors.allocate(u).iter().all(|&w2| !self.limits.outside(w2))
    }

    /// The wrench box: the bounding box of the rotor set (eq. 2.23), `(lower, upper)`.
    pub fn wrench_box(&self) -> (Wrench, Wrench) {
        let (lo, hi) = self.limits.squared();
        let (b, d, l) = (self.rotors.thrust_coeff, self.rotors.drag_coeff, self.rotors.arm);
        let span = hi - lo;
        (Wrench::new(4.0 * b * lo, -l * b * span, -l * b * span, -2.0 * d * span), Wrench::new(4.0 * b * hi, l * b * span, l * b * span, 2.0 * d * span))
    }

    /// Rotor speed that holds `thrust` with all four rotors equal (rad/s): `sqrt(T/(4b))`.
    pub fn hover_speed(&self, thrust: f64) -> f64 {
        (thrust / (4.0 * self.rotors.thrust_coeff)).sqrt()
    }
}

/// Hover rotor speed `sqrt(m g / (4 b))` (rad/s): 199.8 rad/s with the defaults.
pub fn hover_speed(mass: f64, gravity: f64, thrust_coeff: f64) -> f64 {
    (mass * gravity / (4.0 * thrust_coeff)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mixer_after_allocation_is_identity() {
        let r = Rotors::default();
        let mut worst: f64 = 0.0;
        for i in 0..200 {
            let s = i as f64;
            let u = Wrench::new(9.0 * (0.5 + 0.5 * (s * 0.37).sin()), 0.58 * (s * 1.3).cos(), 0.58 * (s * 0.7).sin(), 0.05 * (s * 2.1).cos());
            let back = r.mix(&r.allocate(&u));
            worst = worst.max(((back - u).component_div(&Wrench::new(9.36, 0.585, 0.585, 0.0507))).abs().max());
        }
        assert!(worst < 1e-12, "relative error {worst}");
    }

    #[test]
    fn hover_and_box_match_spec() {
        let v = Vehicle::default();
        assert!((hover_speed(MASS, GRAVITY, THRUST_COEFF) - 199.8).abs() < 0.05);
        assert!((v.hover_speed(MASS * GRAVITY) - 199.8).abs() < 0.05);
        let (lo, hi) = v.wrench_box();
        assert_eq!(lo[0], 0.0);
        assert!((hi[0] - 9.3585).abs() < 1e-3, "{hi}");
        assert!((hi[1] - 0.5849).abs() < 1e-4 && (hi[2] - 0.5849).abs() < 1e-4 && (hi[3] - 0.0507).abs() < 1e-4, "{hi}");
        assert!((SPAN - 0.72).abs() < 1e-15);
        // at hover thrust, the box corner (full roll and yaw torque) is outside the rotor set
        assert!(v.is_feasible(&Wrench::new(MASS * GRAVITY, 0.0, 0.0, 0.0)));
        assert!(!v.is_feasible(&Wrench::new(MASS * GRAVITY, hi[1], 0.0, 0.0)));
        assert!(!v.is_feasible(&Wrench::new(MASS * GRAVITY, 0.3, 0.3, 0.04)));
    }

    #[test]
    fn the_rotor_set_rows_equal_the_mixer_inverse() {
        let r = Rotors { thrust_coeff: 3.1e-5, drag_coeff: 2.9e-7, arm: 0.21 };
        let rows = r.allocation_rows();
        for k in 0..4 {
            let mut w2 = Vector4::zeros();
            w2[k] = 1.0;
            let u = r.mix(&w2);
            for (i, row) in rows.iter().enumerate() {
                let expected = if i == k { 1.0 } else { 0.0 };
                assert!((row.dot(&u) - expected).abs() < 1e-12, "row {i}, rotor {k}");
            }
        }
    }

    #[test]
    fn bad_constants_are_refused() {
        assert!(Vehicle::new(Rotors { arm: 0.0, ..Rotors::default() }, RotorLimits::default()).is_err());
        assert!(Vehicle::new(Rotors::default(), RotorLimits { min: 300.0, max: 280.0 }).is_err());
        assert!(Vehicle::new(Rotors::default(), RotorLimits { min: 0.0, max: f64::NAN }).is_err());
    }
}
