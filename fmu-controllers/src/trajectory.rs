//! Reference trajectories (MODEL.md §6, thesis Appendix A and §4.4.3).
//!
//! | name | definition |
//! |---|---|
//! | line | setpoint `x = y = z = 1`, `psi = pi/3` |
//! | helix | `x = 0.5 cos(t/2)`, `y = 0.5 sin(t/2)`, `z = 0.1 t`, `psi = pi/3` |
//! | spiral | `x = 0.5 t cos(t/2)`, `y = 0.5 t sin(t/2)`, `z = 0.1 t cos t`, `psi = pi/3` |
//! | inclined eight | `x = 0.5 sin(wn t)(1 - e^(-0.1t³))`, `y = 0.8 cos(wn t/2)(1 - e^(-0.1t³))`, `z = 0.3 + a1 t³ + a2 t⁴ + a3 t⁵` for `t <= 5`, `0.9 - 0.2 sin(wn t)` after (erratum 17); `wn = pi/5`; `psi = 0` |
//! | square | `s(tau) = 10tau³ - 15tau⁴ + 6tau⁵`, `tau_k = clamp(t - t_k, 0, 2)/2`, `t_1..t_5 = 10, 25, 15, 35, 10`; `x = 2(s(tau_1) - s(tau_2))`, `y = 2(s(tau_3) - s(tau_4))`, `z = 2 s(tau_5)`, `psi = (pi/3) s(tau_5)` |
//! | eight | `x = -0.5 sin(w t)`, `y = 0.8 cos(w t/2)`, `z = 0.2 sin(w t)`, `w = pi/10`, `psi = atan2(y', x')` unwrapped |
//!
//! Position is written once per trajectory as a function of a third-order dual number
//! (`num-dual`), so velocity, acceleration and jerk are exact derivatives, not finite differences.
//! The eight's heading `psi = atan2(y', x')` is continuous as `pi + atan2(-y', -x')` (the velocity
//! never points along +x there, so this branch never jumps); its rates are
//! `psi' = (x'y'' - y'x'')/(x'² + y'²)` and the derivative of that quotient.
//!
//! A trajectory is evaluated at `t - t_offset`, and its position is multiplied by `scale`
//! (velocities and accelerations scale with it; the heading does not).

use nalgebra::Vector3;
use num_dual::{Dual3_64, DualNum};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The reference at one instant (SI units; rad for the heading).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub acc: Vector3<f64>,
    pub jerk: Vector3<f64>,
    pub psi: f64,
    pub psi_dot: f64,
    pub psi_ddot: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Shape {
    Line,
    Helix,
    Spiral,
    InclinedEight,
    Square,
    Eight,
}

impl Shape {
    pub const ALL: [Shape; 6] = [Shape::Line, Shape::Helix, Shape::Spiral, Shape::InclinedEight, Shape::Square, Shape::Eight];

    /// The FMU parameter value `trajectory` -> shape (0..=5 in the order of [`Shape::ALL`]).
    pub fn from_index(i: i64) -> Option<Shape> {
        usize::try_from(i).ok().and_then(|i| Shape::ALL.get(i).copied())
    }

    pub fn name(self) -> &'static str {
        match self {
            Shape::Line => "line",
            Shape::Helix => "helix",
            Shape::Spiral => "spiral",
            Shape::InclinedEight => "inclined eight",
            Shape::Square => "square",
            Shape::Eight => "eight",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    pub shape: Shape,
    /// s: the trajectory is evaluated at `t - t_offset`.
    pub t_offset: f64,
    /// Position scale (1).
    pub scale: f64,
}

type D = Dual3_64;

fn c(x: f64) -> D {
    D::from_re(x)
}

/// Quintic smooth step `10 tau^3 - 15 tau^4 + 6 tau^5` of `tau = clamp(t - t_k, 0, 2) / 2`.
fn smooth_step(t: D, tk: f64) -> D {
    let raw = t - tk;
    let tau = if raw.re <= 0.0 {
        c(0.0)
    } else if raw.re >= 2.0 {
        c(1.0)
    } else {
        raw * 0.5
    };
    tau.powi(3) * 10.0 - tau.powi(4) * 15.0 + tau.powi(5) * 6.0
}

const WN: f64 = PI / 5.0;
const A1: f64 = 2.7894e-2;
const A2: f64 = -7.3628e-3;
const A3: f64 = 5.4881e-4;
const W_EIGHT: f64 = PI / 10.0;

fn position(shape: Shape, t: D) -> [D; 3] {
    match shape {
        Shape::Line => [c(1.0), c(1.0), c(1.0)],
        Shape::Helix => [(t * 0.5).cos() * 0.5, (t * 0.5).sin() * 0.5, t * 0.1],
        Shape::Spiral => [t * (t * 0.5).cos() * 0.5, t * (t * 0.5).sin() * 0.5, t * t.cos() * 0.1],
        Shape::InclinedEight => {
            let ramp = -(-t.powi(3) * 0.1).exp() + 1.0;
            let z = if t.re <= 5.0 { t.powi(3) * A1 + t.powi(4) * A2 + t.powi(5) * A3 + 0.3 } else { -(t * WN).sin() * 0.2 + 0.9 };
            [(t * WN).sin() * ramp * 0.5, (t * (WN / 2.0)).cos() * ramp * 0.8, z]
        }
        Shape::Square => {
            let s = |k: f64| smooth_step(t, k);
            [(s(10.0) - s(25.0)) * 2.0, (s(15.0) - s(35.0)) * 2.0, s(10.0) * 2.0]
        }
        Shape::Eight => [-(t * W_EIGHT).sin() * 0.5, (t * (W_EIGHT / 2.0)).cos() * 0.8, (t * W_EIGHT).sin() * 0.2],
    }
}

impl Trajectory {
    pub fn new(shape: Shape) -> Trajectory {
        Trajectory { shape, t_offset: 0.0, scale: 1.0 }
    }

    pub fn eval(&self, t: f64) -> Reference {
        let tt = D::from_re(t - self.t_offset).derivative();
        let p = position(self.shape, tt);
        let k = self.scale;
        let pos = Vector3::new(p[0].re, p[1].re, p[2].re) * k;
        let vel = Vector3::new(p[0].v1, p[1].v1, p[2].v1) * k;
        let acc = Vector3::new(p[0].v2, p[1].v2, p[2].v2) * k;
        let jerk = Vector3::new(p[0].v3, p[1].v3, p[2].v3) * k;
        let (psi, psi_dot, psi_ddot) = match self.shape {
            Shape::Line | Shape::Helix | Shape::Spiral => (PI / 3.0, 0.0, 0.0),
            Shape::InclinedEight => (0.0, 0.0, 0.0),
            Shape::Square => {
                let s = smooth_step(tt, 10.0);
                (PI / 3.0 * s.re, PI / 3.0 * s.v1, PI / 3.0 * s.v2)
            }
            Shape::Eight => {
                // heading of the velocity; the scale does not change it
                let (x1, y1, x2, y2, x3, y3) = (vel.x, vel.y, acc.x, acc.y, jerk.x, jerk.y);
                let psi = PI + (-y1).atan2(-x1);
                let n = x1 * y2 - y1 * x2;
                let d = x1 * x1 + y1 * y1;
                let n_dot = x1 * y3 - y1 * x3;
                let d_dot = 2.0 * (x1 * x2 + y1 * y2);
                (psi, n / d, (n_dot * d - n * d_dot) / (d * d))
            }
        };
        Reference { pos, vel, acc, jerk, psi, psi_dot, psi_ddot }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of `f` at `t` with step `h`: (f', f'').
    fn fd(f: &dyn Fn(f64) -> f64, t: f64, h: f64) -> (f64, f64) {
        ((f(t + h) - f(t - h)) / (2.0 * h), (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h))
    }

    fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
        (a - b).abs() <= rel * a.abs().max(b.abs()) + abs
    }

    #[test]
    fn derivatives_match_central_differences() {
        // relative 1e-6 with an absolute floor for quantities that cross zero; times avoid the
        // non-smooth joints (square's tau edges, the inclined eight's t = 5)
        let times = [0.37, 1.3, 2.9, 4.1, 6.7, 11.2, 16.3, 26.1, 33.3, 36.2, 38.5];
        for shape in Shape::ALL {
            let tr = Trajectory { shape, t_offset: 0.2, scale: 1.3 };
            for &t in &times {
                let r = tr.eval(t);
                for i in 0..3 {
                    let (d1, _) = fd(&|s| tr.eval(s).pos[i], t, 1e-5);
                    assert!(close(r.vel[i], d1, 1e-6, 1e-8), "{shape:?} vel[{i}] t={t}: {} vs {d1}", r.vel[i]);
                    let (d1, _) = fd(&|s| tr.eval(s).vel[i], t, 1e-5);
                    assert!(close(r.acc[i], d1, 1e-6, 1e-8), "{shape:?} acc[{i}] t={t}: {} vs {d1}", r.acc[i]);
                    let (d1, _) = fd(&|s| tr.eval(s).acc[i], t, 1e-5);
                    assert!(close(r.jerk[i], d1, 1e-6, 1e-8), "{shape:?} jerk[{i}] t={t}: {} vs {d1}", r.jerk[i]);
                }
                let (d1, _) = fd(&|s| tr.eval(s).psi, t, 1e-5);
                assert!(close(r.psi_dot, d1, 1e-6, 1e-8), "{shape:?} psi' t={t}: {} vs {d1}", r.psi_dot);
                let (d1, _) = fd(&|s| tr.eval(s).psi_dot, t, 1e-5);
                assert!(close(r.psi_ddot, d1, 1e-6, 1e-8), "{shape:?} psi'' t={t}: {} vs {d1}", r.psi_ddot);
            }
        }
    }

    #[test]
    fn definitions_at_known_points() {
        let h = Trajectory::new(Shape::Helix).eval(2.0 * PI);
        assert!((h.pos - Vector3::new(-0.5, 0.0, 0.1 * 2.0 * PI)).norm() < 1e-12);
        let l = Trajectory::new(Shape::Line).eval(3.0);
        assert_eq!(l.pos, Vector3::new(1.0, 1.0, 1.0));
        assert_eq!(l.psi, PI / 3.0);
        let sq = Trajectory::new(Shape::Square);
        assert!((sq.eval(60.0).pos - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-12);
        assert!((sq.eval(13.0).pos - Vector3::new(2.0, 0.0, 2.0)).norm() < 1e-12);
        assert!((sq.eval(13.0).psi - PI / 3.0).abs() < 1e-12);
        // the inclined eight joins at t = 5 (erratum 17) up to the rounding of the published
        // coefficients a1..a3: a 3e-5 m step in z and a 2e-5 m/s step in z'
        let e = Trajectory::new(Shape::InclinedEight);
        let (a, b) = (e.eval(5.0 - 1e-9), e.eval(5.0 + 1e-9));
        assert!((a.pos - b.pos).norm() < 1e-4, "position jump {}", (a.pos - b.pos).norm());
        assert!((a.vel - b.vel).norm() < 2e-3, "velocity jump {}", (a.vel - b.vel).norm());
        // the eight's heading points along its velocity and is continuous over a period
        let eight = Trajectory::new(Shape::Eight);
        let mut last = eight.eval(0.0).psi;
        for k in 1..4000 {
            let r = eight.eval(k as f64 * 0.01);
            assert!((r.psi - last).abs() < 0.05, "jump at t = {}", k as f64 * 0.01);
            let dir = Vector3::new(r.psi.cos(), r.psi.sin(), 0.0);
            let v = Vector3::new(r.vel.x, r.vel.y, 0.0).normalize();
            assert!((dir - v).norm() < 1e-12);
            last = r.psi;
        }
    }
}
