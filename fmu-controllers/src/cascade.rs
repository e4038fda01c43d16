//! The cascade structure shared by IBC, SMC, DSMC and PID (MODEL.md §7.1).
//!
//! At each control step `t_k`:
//! 1. the position channels `i = 0, 1, 2` (x, y, z) give virtual accelerations `v1, v2, v3`
//!    (gravity included) from `e = r - x`, `e' = r' - x'` and the drift `f_i` of MODEL.md §3.2;
//! 2. [`thrust_and_attitude`] turns them into `T` and `phi_d, theta_d` (exact Z-Y-X inverse, with
//!    the tilt clamp) for the vehicle's measured heading `psi`, so that the thrust points along
//!    `v` whatever the yaw error (the thesis writes the inverse with `psi_d`; the two agree when
//!    the yaw tracks, and the measured heading keeps the position loop right when it cannot,
//!    e.g. under ch4-mismatch's yaw bias at 99% of the yaw authority; `desired_heading_tilt`
//!    gives the literal form); `psi_d` is the trajectory's heading;
//! 3. the attitude channels `i = 3, 4, 5` (phi, theta, psi) track them with virtual angular
//!    accelerations `v4, v5, v6`, and `tau = J v`.
//!
//! References of the attitude channels: `r = phi_d, theta_d` with `r'` from a **filtered backward
//! difference** `r'_k = a r'_{k-1} + (1 - a)(r_k - r_{k-1})/h`, `a = tau_f/(tau_f + h)` (0 at the
//! first step; all zero when `desired_rates` is off) and `r'' = 0`; for yaw `r, r', r''` are the
//! trajectory's `psi, psi', psi''`. Angle errors are wrapped to (-pi, pi].
//!
//! A [`Law`] gives one channel's virtual control from a [`Channel`]; the cascade does the rest.
//! Limits: optional caps (`T_max`, `tau_max_xy`, `tau_max_z`; off by default) clamp the wrench;
//! then the command is made admissible for the input set (`input_set`, by default the rotor set
//! `w_min² <= M⁻¹ u <= w_max²` by the prioritised allocation of the `vehicle` crate: roll/pitch,
//! then thrust, then yaw). Every channel whose command a limit changed stops integrating
//! (anti-windup); a cut thrust counts for the three position channels.

use nalgebra::{Vector3, Vector4};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::attitude::{limited_thrust_and_attitude, wrap_pi, TiltLimit};
use crate::controller::{finite_state, Command, Controller, DesignModel, InputLimits, Resume, State};
use crate::trajectory::Trajectory;

/// Everything a channel law sees at one step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Channel {
    /// Reference and its first two derivatives.
    pub r: f64,
    pub r_dot: f64,
    pub r_ddot: f64,
    /// Measured value and rate.
    pub x: f64,
    pub x_dot: f64,
    /// `e = r - x` (wrapped for angles), `e' = r' - x'`.
    pub e: f64,
    pub e_dot: f64,
    /// Drift term `f_i` of MODEL.md §3.2.
    pub f: f64,
    /// Reference and its rate one control step ahead (DSMC).
    pub r_next: f64,
    pub r_dot_next: f64,
}

/// One channel law of the cascade.
pub trait Law: Clone + Serialize + DeserializeOwned {
    /// Virtual acceleration of channel `i` (0..6: x, y, z, phi, theta, psi).
    fn control(&self, i: usize, c: &Channel, h: f64) -> f64;
    /// Advance the law's own state of channel `i` over one control step `h`; `limited` says
    /// that a limit changed the channel's command (integrators should not wind up).
    fn advance(&mut self, i: usize, c: &Channel, h: f64, limited: bool);
    /// Take the law's dynamic state (integrals) from a stored copy, checked ([`Resume`]).
    fn resume(&mut self, stored: &Self) -> Result<(), String>;
}

impl<L: Law> Resume for Cascade<L> {
    fn resume(&mut self, stored: &Self) -> Result<(), String> {
        finite_state("the desired-angle filter", stored.previous.iter().flatten().chain(&stored.rates))?;
        self.law.resume(&stored.law)?;
        self.previous = stored.previous;
        self.rates = stored.rates;
        self.cache = None;
        Ok(())
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CascadeSettings {
    pub model: DesignModel,
    pub limit: TiltLimit,
    /// Control period (s).
    pub h: f64,
    /// Time constant of the desired-rate filter (s); 0 = plain backward difference.
    pub rate_filter: f64,
    /// Use the filtered difference of `phi_d, theta_d` as their rate reference (else zero).
    pub desired_rates: bool,
    /// Largest commanded `T` (N), `|tau_x|, |tau_y|` and `|tau_z|` (N·m); 0 = no limit.
    pub command_limits: [f64; 3],
    /// The set the command is finally made to lie in (by default the rotor set).
    pub inputs: InputLimits,
    /// Compute `phi_d, theta_d` for the desired heading `psi_d` (as the thesis writes it, MODEL.md §7.1) instead
    /// of the measured one.
    pub desired_heading_tilt: bool,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Cascade<L> {
    pub settings: CascadeSettings,
    pub law: L,
    /// `phi_d, theta_d` of the previous step and their filtered rates.
    previous: Option<[f64; 2]>,
    rates: [f64; 2],
    /// The last evaluation and the (t, state) it was made for: the FMU computes the outputs and
    /// then steps with the same inputs, so the step reuses it instead of evaluating again.
    #[serde(skip)]
    cache: Option<(f64, State, Evaluation)>,
}

/// A command with the channel data it was computed from.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    pub command: Command,
    pub channels: [Channel; 6],
    desired_rates: [f64; 2],
    /// Channels whose command a limit changed (tilt, thrust or torque), for anti-windup.
    pub limited: [bool; 6],
}

impl<L: Law> Cascade<L> {
    pub fn new(settings: CascadeSettings, law: L) -> Cascade<L> {
        Cascade { settings, law, previous: None, rates: [0.0; 2], cache: None }
    }

    /// [`Cascade::evaluate`], reusing the last result for the same time and state.
    pub fn evaluation(&mut self, t: f64, x: &State, trajectory: &Trajectory) -> Evaluation {
        if let Some((tc, xc, ev)) = &self.cache {
            if *tc == t && xc == x {
                return *ev;
            }
        }
        let ev = self.evaluate(t, x, trajectory);
        self.cache = Some((t, *x, ev));
        ev
    }

    /// The command at `t` and the channel data, without changing any state.
    pub fn evaluate(&self, t: f64, x: &State, trajectory: &Trajectory) -> Evaluation {
        let s = &self.settings;
        let h = s.h;
        let r = trajectory.eval(t);
        let rn = trajectory.eval(t + h);
        let f = s.model.drift(x);
        let mut channels = [Channel::default(); 6];
        let mut v = Vector3::zeros();
        for i in 0..3 {
            let c = Channel {
                r: r.pos[i],
                r_dot: r.vel[i],
                r_ddot: r.acc[i],
                x: x.pos[i],
                x_dot: x.vel[i],
                e: r.pos[i] - x.pos[i],
                e_dot: r.vel[i] - x.vel[i],
                f: f[i],
                r_next: rn.pos[i],
                r_dot_next: rn.vel[i],
            };
            v[i] = self.law.control(i, &c, h);
            channels[i] = c;
        }
        // the tilt that points the thrust along v, for the heading the vehicle has (or, with
        // `desired_heading_tilt`, for the desired one, as the thesis writes it)
        let heading = if s.desired_heading_tilt { r.psi } else { x.euler.z };
        let (thrust, mut desired, pos_limited) = limited_thrust_and_attitude(v, heading, s.model.mass, &s.limit);
        desired.z = r.psi;
        let mut desired_rates = [0.0; 2];
        if s.desired_rates {
            if let Some(prev) = self.previous {
                let a = s.rate_filter / (s.rate_filter + h);
                for k in 0..2 {
                    desired_rates[k] = a * self.rates[k] + (1.0 - a) * wrap_pi(desired[k] - prev[k]) / h;
                }
            }
        }
        let refs = [
            (desired.x, desired_rates[0], 0.0, desired.x + h * desired_rates[0], desired_rates[0]),
            (desired.y, desired_rates[1], 0.0, desired.y + h * desired_rates[1], desired_rates[1]),
            (r.psi, r.psi_dot, r.psi_ddot, rn.psi, rn.psi_dot),
        ];
        let mut torque = Vector3::zeros();
        for k in 0..3 {
            let (rr, rd, rdd, rnext, rdnext) = refs[k];
            let c = Channel {
                r: rr,
                r_dot: rd,
                r_ddot: rdd,
                x: x.euler[k],
                x_dot: x.euler_rates[k],
                e: wrap_pi(rr - x.euler[k]),
                e_dot: rd - x.euler_rates[k],
                f: f[3 + k],
                r_next: x.euler[k] + wrap_pi(rnext - x.euler[k]),
                r_dot_next: rdnext,
            };
            torque[k] = s.model.inertia[k] * self.law.control(3 + k, &c, h);
            channels[3 + k] = c;
        }
        let lim = s.command_limits;
        let cap = |x: f64, m: f64| if m > 0.0 { x.clamp(-m, m) } else { x };
        let capped = Vector4::new(cap(thrust, lim[0]), cap(torque.x, lim[1]), cap(torque.y, lim[1]), cap(torque.z, lim[2]));
        let (wrench, cut) = s.inputs.limit(&capped);
        // a cut thrust limits all three position channels (it carries v1, v2, v3)
        let thrust_cut = cut[0] || capped[0] != thrust;
        let limited = [
            pos_limited[0] || thrust_cut,
            pos_limited[1] || thrust_cut,
            pos_limited[2] || thrust_cut,
            wrench[1] != torque.x,
            wrench[2] != torque.y,
            wrench[3] != torque.z,
        ];
        Evaluation { command: Command { wrench, reference: r, desired }, channels, desired_rates, limited }
    }
}

impl<L: Law> Controller for Cascade<L> {
    fn command(&mut self, t: f64, x: &State, trajectory: &Trajectory) -> Command {
        self.evaluation(t, x, trajectory).command
    }

    fn advance(&mut self, t: f64, h: f64, x: &State, trajectory: &Trajectory) {
        let ev = self.evaluation(t, x, trajectory);
        self.cache = None;
        for (i, c) in ev.channels.iter().enumerate() {
            self.law.advance(i, c, h, ev.limited[i]);
        }
        self.previous = Some([ev.command.desired.x, ev.command.desired.y]);
        self.rates = ev.desired_rates;
    }
}

/// `psign(x) = x / (|x| + eta)`, the smooth sign of SMC/DSMC.
pub fn psign(x: f64, eta: f64) -> f64 {
    x / (x.abs() + eta)
}

/// Gains per channel `[x, y, z, phi, theta, psi]`.
pub type Gains = [f64; 6];

// ---------------------------------------------------------------- the four laws

/// Integral backstepping (MODEL.md §7.1, thesis §3.3 with erratum 6):
/// `p = ∫e dt`, `chi = r' + beta p + alpha1 e`, `e2 = chi - x'`,
/// `v = r'' + (1 + beta - alpha1²) e + (alpha1 + alpha2) e2 - alpha1 beta p - f`.
/// With exact cancellation each channel's error obeys
/// `s³ + (alpha1 + alpha2) s² + (1 + beta + alpha1 alpha2) s + alpha2 beta = 0`, which is how
/// our default gains were placed (see `docs/CONTROLLERS.md`). Integration stops while a limit
/// changes the channel's command (anti-windup, our addition).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Ibc {
    pub beta: Gains,
    pub alpha1: Gains,
    pub alpha2: Gains,
    /// Integrals `p` of the tracking errors (m·s, rad·s).
    pub integral: Gains,
}

impl Ibc {
    pub fn e2(&self, i: usize, c: &Channel) -> f64 {
        c.r_dot + self.beta[i] * self.integral[i] + self.alpha1[i] * c.e - c.x_dot
    }
}

impl Law for Ibc {
    fn control(&self, i: usize, c: &Channel, _h: f64) -> f64 {
        let (b, a1, a2, p) = (self.beta[i], self.alpha1[i], self.alpha2[i], self.integral[i]);
        c.r_ddot + (1.0 + b - a1 * a1) * c.e + (a1 + a2) * self.e2(i, c) - a1 * b * p - c.f
    }

    fn advance(&mut self, i: usize, c: &Channel, h: f64, limited: bool) {
        // anti-windup (ours; the thesis has none): no integration while the command is limited
        if !limited {
            self.integral[i] += c.e * h;
        }
    }

    fn resume(&mut self, stored: &Self) -> Result<(), String> {
        finite_state("the IBC integrals", &stored.integral)?;
        self.integral = stored.integral;
        Ok(())
    }
}

/// Sliding mode (MODEL.md §7.1, thesis §3.4 with erratum 7): `S = e' + lambda e`,
/// `v = r'' + lambda e' + kappa psign(S) + mu S - f`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Smc {
    pub lambda: Gains,
    pub kappa: Gains,
    pub mu: Gains,
    /// Boundary layer per channel (m/s, rad/s).
    pub eta: Gains,
}

impl Smc {
    pub fn surface(&self, i: usize, c: &Channel) -> f64 {
        c.e_dot + self.lambda[i] * c.e
    }
}

impl Law for Smc {
    fn control(&self, i: usize, c: &Channel, _h: f64) -> f64 {
        let s = self.surface(i, c);
        c.r_ddot + self.lambda[i] * c.e_dot + self.kappa[i] * psign(s, self.eta[i]) + self.mu[i] * s - c.f
    }

    fn advance(&mut self, _i: usize, _c: &Channel, _h: f64, _limited: bool) {}

    fn resume(&mut self, _stored: &Self) -> Result<(), String> {
        Ok(())
    }
}

/// Discrete sliding mode (MODEL.md §7.1, thesis §4.2 with erratum 9): `s[k] = e'[k] + lambda e[k]`,
/// reaching law `s[k+1] = (1 - h sigma) s[k] - h mu psign(s[k])`, and with the one-step position
/// prediction `x[k+1] = x[k] + h x'[k]`:
/// `v = (r'[k+1] + lambda e[k+1] - (1 - h sigma) s[k] + h mu psign(s[k]) - x'[k]) / h - f`.
/// Quasi-sliding band `Delta = h mu / (1 - h sigma)`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Dsmc {
    pub lambda: Gains,
    pub mu: Gains,
    pub sigma: Gains,
    /// Boundary layer per channel (m/s, rad/s).
    pub eta: Gains,
}

impl Dsmc {
    pub fn surface(&self, i: usize, c: &Channel) -> f64 {
        c.e_dot + self.lambda[i] * c.e
    }

    pub fn band(&self, i: usize, h: f64) -> f64 {
        h * self.mu[i] / (1.0 - h * self.sigma[i])
    }
}

impl Law for Dsmc {
    fn control(&self, i: usize, c: &Channel, h: f64) -> f64 {
        let s = self.surface(i, c);
        let e_next = c.r_next - (c.x + h * c.x_dot);
        let (l, m, sg) = (self.lambda[i], self.mu[i], self.sigma[i]);
        (c.r_dot_next + l * e_next - (1.0 - h * sg) * s + h * m * psign(s, self.eta[i]) - c.x_dot) / h - c.f
    }

    fn advance(&mut self, _i: usize, _c: &Channel, _h: f64, _limited: bool) {}

    fn resume(&mut self, _stored: &Self) -> Result<(), String> {
        Ok(())
    }
}

/// PID cascade (MODEL.md §7.1, the thesis' ch. 5 flight-test structure; gains are ours):
/// position channels `v = r'' + kp e + kd e' + ki ∫e - f`; attitude channels: angle P to a rate
/// set-point `w_d = ka e + r'`, then rate PID on `e_w = w_d - x'`:
/// `v = r'' + kr e_w + kri ∫e_w + krd (e_w - e_w,prev)/h - f`.
/// Anti-windup: each integral is clamped so that its term stays within `i_limit`, and does not
/// integrate while a limit changes the channel's command.
/// The drift `f` enters as model feed-forward (gravity in z; the others are small).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Pid {
    /// Position gains (x, y, z): 1/s², 1/s³, 1/s.
    pub kp: [f64; 3],
    pub ki: [f64; 3],
    pub kd: [f64; 3],
    /// Attitude gains (phi, theta, psi): angle P (1/s), rate P (1/s), rate I (1/s²), rate D (1).
    pub ka: [f64; 3],
    pub kr: [f64; 3],
    pub kri: [f64; 3],
    pub krd: [f64; 3],
    /// Largest integral term per channel (m/s², rad/s²).
    pub i_limit: Gains,
    pub integral: Gains,
    pub previous_rate_error: [Option<f64>; 3],
}

impl Pid {
    fn rate_error(&self, k: usize, c: &Channel) -> f64 {
        self.ka[k] * c.e + c.r_dot - c.x_dot
    }

    fn gain_i(&self, i: usize) -> f64 {
        if i < 3 {
            self.ki[i]
        } else {
            self.kri[i - 3]
        }
    }
}

impl Law for Pid {
    fn control(&self, i: usize, c: &Channel, h: f64) -> f64 {
        let integral = self.gain_i(i) * self.integral[i];
        if i < 3 {
            c.r_ddot + self.kp[i] * c.e + self.kd[i] * c.e_dot + integral - c.f
        } else {
            let k = i - 3;
            let ew = self.rate_error(k, c);
            let d = self.previous_rate_error[k].map(|p| (ew - p) / h).unwrap_or(0.0);
            c.r_ddot + self.kr[k] * ew + integral + self.krd[k] * d - c.f
        }
    }

    fn advance(&mut self, i: usize, c: &Channel, h: f64, limited: bool) {
        let input = if i < 3 { c.e } else { self.rate_error(i - 3, c) };
        let g = self.gain_i(i);
        let mut next = if limited { self.integral[i] } else { self.integral[i] + input * h };
        if g > 0.0 {
            let cap = self.i_limit[i] / g;
            next = next.clamp(-cap, cap);
        }
        self.integral[i] = next;
        if i >= 3 {
            self.previous_rate_error[i - 3] = Some(input);
        }
    }

    fn resume(&mut self, stored: &Self) -> Result<(), String> {
        finite_state("the PID integrals", stored.integral.iter().chain(stored.previous_rate_error.iter().flatten()))?;
        self.integral = stored.integral;
        self.previous_rate_error = stored.previous_rate_error;
        Ok(())
    }
}
