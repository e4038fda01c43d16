//! Fixed-step integrators over one sub-step `dt` with the loads held.
//!
//! - RK4 (eq. 4.36) for both models; the full model's quaternion is normalised after every
//!   sub-step.
//! - Third-order Crouch–Grossman (eq. 4.37, Crouch & Grossman 1993) for the full model: the
//!   vector states follow the explicit RK3 tableau `c = (0, 3/4, 17/24)`,
//!   `a21 = 3/4, a31 = 119/216, a32 = 17/108`, `b = (13/51, -2/3, 24/17)`, and the attitude
//!   is advanced by products of exact rotations, `q+ = q ⊗ exp(b1 dt w1/2) ⊗ exp(b2 dt w2/2)
//!   ⊗ exp(b3 dt w3/2)` (right action, because `q' = 1/2 q ⊗ [0, w]` with body rates; eq. 4.37
//!   writes the mirrored left form). `|q| = 1` holds to round-off without normalisation.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::dynamics::{euler_derivative, rigid_derivative, EulerState, Loads, RigidState};
use crate::params::Body;

/// A state that RK4 can combine: `self + h d`.
pub trait Axpy: Sized {
    fn axpy(&self, h: f64, d: &Self) -> Self;
}

impl Axpy for RigidState {
    fn axpy(&self, h: f64, d: &Self) -> Self {
        RigidState::axpy(self, h, d)
    }
}

impl Axpy for EulerState {
    fn axpy(&self, h: f64, d: &Self) -> Self {
        EulerState::axpy(self, h, d)
    }
}

/// One classical RK4 step (eq. 4.36) of `x' = f(x)`.
pub fn rk4<S: Axpy>(s: &S, dt: f64, f: impl Fn(&S) -> S) -> S {
    let k1 = f(s);
    let k2 = f(&s.axpy(dt / 2.0, &k1));
    let k3 = f(&s.axpy(dt / 2.0, &k2));
    let k4 = f(&s.axpy(dt, &k3));
    s.axpy(dt / 6.0, &k1).axpy(dt / 3.0, &k2).axpy(dt / 3.0, &k3).axpy(dt / 6.0, &k4)
}

pub fn rk4_rigid(body: &Body, loads: &Loads, s: &RigidState, dt: f64) -> RigidState {
    let mut next = rk4(s, dt, |x| rigid_derivative(body, loads, x));
    next.attitude /= next.attitude.norm();
    next
}

pub fn rk4_euler(body: &Body, loads: &Loads, s: &EulerState, dt: f64) -> EulerState {
    rk4(s, dt, |x| euler_derivative(body, loads, x))
}

/// exp of the body rotation `w h` as a quaternion factor (rotation by |w| h about w).
fn rotation_factor(w: &Vector3<f64>, h: f64) -> Quaternion<f64> {
    UnitQuaternion::from_scaled_axis(w * h).into_inner()
}

pub fn crouch_grossman_rigid(body: &Body, loads: &Loads, s: &RigidState, dt: f64) -> RigidState {
    const A21: f64 = 3.0 / 4.0;
    const A31: f64 = 119.0 / 216.0;
    const A32: f64 = 17.0 / 108.0;
    const B: [f64; 3] = [13.0 / 51.0, -2.0 / 3.0, 24.0 / 17.0];
    let f = |x: &RigidState| rigid_derivative(body, loads, x);
    // Vector part: explicit RK; attitude: products of exponentials of the stage rates.
    let stage = |base: &RigidState, terms: &[(f64, &RigidState, &Vector3<f64>)]| {
        let mut y = *base;
        let mut q = base.attitude;
        for (a, k, w) in terms {
            y.position += k.position * (a * dt);
            y.velocity += k.velocity * (a * dt);
            y.rates += k.rates * (a * dt);
            q *= rotation_factor(w, a * dt);
        }
        y.attitude = q;
        y
    };
    let k1 = f(s);
    let w1 = s.rates;
    let y2 = stage(s, &[(A21, &k1, &w1)]);
    let k2 = f(&y2);
    let w2 = y2.rates;
    let y3 = stage(s, &[(A31, &k1, &w1), (A32, &k2, &w2)]);
    let k3 = f(&y3);
    let w3 = y3.rates;
    stage(s, &[(B[0], &k1, &w1), (B[1], &k2, &w2), (B[2], &k3, &w3)])
}
