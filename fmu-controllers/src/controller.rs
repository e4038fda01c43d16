//! The one interface every controller implements (RotorPy's `update(t, state, reference)`, in
//! typed form, split in two for the FMI timing of MODEL.md §7):
//!
//! - [`Controller::command`]: the wrench at communication point `t_k` from the state at `t_k`
//!   (direct feedthrough); it does not change the controller's state, so a master may call it
//!   again after changing inputs;
//! - [`Controller::advance`]: after the command was applied over `[t_k, t_k + h]`, move the
//!   controller's own state (integrators, filters, warm starts) to `t_k + h`.

use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};

use crate::trajectory::{Reference, Trajectory};
use vehicle::{Vehicle, Wrench};

/// The measured state, as the plant outputs it (SI units, rad, Z-Y-X Euler angles).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Position (m), inertial, z up.
    pub pos: Vector3<f64>,
    /// Velocity (m/s), inertial.
    pub vel: Vector3<f64>,
    /// `[phi, theta, psi]` (rad).
    pub euler: Vector3<f64>,
    /// `[phi', theta', psi']` (rad/s).
    pub euler_rates: Vector3<f64>,
    /// Unit quaternion `[q0, q1, q2, q3]`, scalar first, body to inertial.
    pub quat: Vector4<f64>,
    /// Body rates `[p, q, r]` (rad/s).
    pub body_rates: Vector3<f64>,
}

/// What a controller hands back at a communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Command {
    /// `[T, tau_x, tau_y, tau_z]` (N, N·m).
    pub wrench: Vector4<f64>,
    /// The reference it tracks at this instant.
    pub reference: Reference,
    /// Desired `[phi_d, theta_d, psi_d]` (rad).
    pub desired: Vector3<f64>,
}

/// The command computed for one `(t, state)`: the FMU shell reads the outputs and then steps
/// with the same inputs, and the step reuses the command instead of solving again. It is part
/// of the FMU state: a state taken after the outputs were read (the solve done, the plan moved)
/// must step with that command, not solve again from the moved plan.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct CommandCache(Option<(f64, State, Command)>);

impl CommandCache {
    pub fn get(&self, t: f64, x: &State) -> Option<Command> {
        self.0.filter(|(tc, xc, _)| *tc == t && xc == x).map(|(_, _, c)| c)
    }

    pub fn put(&mut self, t: f64, x: &State, c: Command) -> Command {
        self.0 = Some((t, *x, c));
        c
    }

    pub fn clear(&mut self) {
        self.0 = None;
    }

    /// Take a stored cache (a deserialized FMU state), every value finite.
    pub fn resume(&mut self, stored: &CommandCache) -> Result<(), String> {
        if let Some((t, x, c)) = &stored.0 {
            let state = [&x.pos, &x.vel, &x.euler, &x.euler_rates, &x.body_rates].into_iter().flat_map(|v| v.iter()).chain(x.quat.iter());
            let r = &c.reference;
            let reference = [&r.pos, &r.vel, &r.acc, &r.jerk].into_iter().flat_map(|v| v.iter()).chain([&r.psi, &r.psi_dot, &r.psi_ddot]);
            let command = c.wrench.iter().chain(c.desired.iter()).chain(reference);
            finite_state("the cached command", std::iter::once(t).chain(state).chain(command))?;
        }
        *self = *stored;
        Ok(())
    }
}

pub trait Controller {
    fn command(&mut self, t: f64, x: &State, trajectory: &Trajectory) -> Command;
    fn advance(&mut self, t: f64, h: f64, x: &State, trajectory: &Trajectory);
}

/// Continue from a stored controller (a deserialized FMU state): `self` was built from the
/// same parameters and takes only the stored dynamic state (integrators, filters, the plan),
/// after checking it (sizes, finiteness).
pub trait Resume {
    fn resume(&mut self, stored: &Self) -> Result<(), String>;
}

/// Every value finite, else an error naming `what`.
pub fn finite_state<'a>(what: &str, xs: impl IntoIterator<Item = &'a f64>) -> Result<(), String> {
    match xs.into_iter().find(|x| !x.is_finite()) {
        Some(x) => Err(format!("stored state: {what} holds {x}")),
        None => Ok(()),
    }
}

/// A controller that solves once per `(t, state)` and moves its own state on after the step
/// (the predictive controllers); [`Controller`] follows from it.
pub trait SolveOnce {
    fn solve(&mut self, t: f64, x: &State, trajectory: &Trajectory) -> Command;
    fn cache(&mut self) -> &mut CommandCache;
    /// After the command for `(t, x)` was applied over a step (e.g. shift the plan).
    fn after_step(&mut self);
}

impl<C: SolveOnce> Controller for C {
    fn command(&mut self, t: f64, x: &State, trajectory: &Trajectory) -> Command {
        if let Some(c) = self.cache().get(t, x) {
            return c;
        }
        let c = self.solve(t, x, trajectory);
        self.cache().put(t, x, c)
    }

    fn advance(&mut self, t: f64, _h: f64, x: &State, trajectory: &Trajectory) {
        self.command(t, x, trajectory);
        self.cache().clear();
        self.after_step();
    }
}

/// Quadrotor constants the controllers' design model uses (MODEL.md §2, §3.2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignModel {
    /// kg
    pub mass: f64,
    /// m/s²
    pub gravity: f64,
    /// kg·m², diagonal
    pub inertia: Vector3<f64>,
    /// N/(m/s), diagonal translational drag
    pub drag: Vector3<f64>,
}

impl DesignModel {
    /// Drift terms `f_1..f_6` of the thesis model (MODEL.md §3.2) at state `x`: the accelerations
    /// of each channel without control (`f_3` contains `-g`).
    pub fn drift(&self, x: &State) -> [f64; 6] {
        let (j, r) = (self.inertia, x.euler_rates);
        [
            -self.drag.x * x.vel.x / self.mass,
            -self.drag.y * x.vel.y / self.mass,
            -self.gravity - self.drag.z * x.vel.z / self.mass,
            (j.y - j.z) / j.x * r.y * r.z,
            (j.z - j.x) / j.y * r.x * r.z,
            (j.x - j.y) / j.z * r.x * r.y,
        ]
    }
}

/// Which wrenches a controller may command (MODEL.md §7, erratum 18).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum InputSet {
    /// No limits: ideal actuators (the thesis' chapter 3).
    None,
    /// The rotor set `w_min² <= M⁻¹ u <= w_max²`: what the motors can produce.
    RotorSet,
    /// The wrench box, the rotor set's bounding box (the thesis' formulation, eq. 2.23).
    WrenchBox,
}

/// A controller's input limits: the set and the vehicle it is taken from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InputLimits {
    pub set: InputSet,
    pub vehicle: Vehicle,
}

impl InputLimits {
    /// The command made admissible, and which of `T, tau_x, tau_y, tau_z` changed: the
    /// prioritised allocation onto the rotor set ([`Vehicle::prioritised`]), a clamp to the
    /// box, or nothing.
    pub fn limit(&self, u: &Wrench) -> (Wrench, [bool; 4]) {
        match self.set {
            InputSet::None => (*u, [false; 4]),
            InputSet::RotorSet => {
                let a = self.vehicle.prioritised(u);
                (a.wrench, a.cut)
            }
            InputSet::WrenchBox => {
                let (lo, hi) = self.vehicle.wrench_box();
                let c = Wrench::from_fn(|k, _| if u[k].is_finite() { u[k].clamp(lo[k], hi[k]) } else { 0.5 * (lo[k] + hi[k]) });
                (c, std::array::from_fn(|k| c[k] != u[k]))
            }
        }
    }

    /// The set as linear rows `lo <= g . u <= hi`, scaled to order one (the rotor rows by
    /// `1/w_max²`); none for [`InputSet::None`].
    pub fn rows(&self) -> Vec<(Wrench, f64, f64)> {
        match self.set {
            InputSet::None => Vec::new(),
            InputSet::RotorSet => {
                let (lo, hi) = self.vehicle.limits.squared();
                self.vehicle.rotors.allocation_rows().iter().map(|g| (g / hi, lo / hi, 1.0)).collect()
            }
            InputSet::WrenchBox => {
                let (lo, hi) = self.vehicle.wrench_box();
                (0..4)
                    .map(|k| {
                        let mut g = Wrench::zeros();
                        g[k] = 1.0;
                        (g, lo[k], hi[k])
                    })
                    .collect()
            }
        }
    }
}
