//! One FMU shell for every controller: the same inputs (the plant's state outputs, by the same
//! names), the same outputs (the wrench `T, tau_x, tau_y, tau_z` by the motors' input names, the
//! reference, the desired attitude), the same trajectory and timing parameters; a controller adds
//! only its gains and diagnostics.
//!
//! Timing (MODEL.md §7): the outputs at `t_k` are the command computed from the inputs at `t_k`
//! (direct feedthrough, declared in ModelStructure); `fmi2DoStep(t_k, h)` then advances the
//! controller's own state. With `delay = true` the outputs at `t_k` are the command computed at
//! `t_{k-1}` (one sample of computation delay; at `t_0` the command of `t_0`). The communication
//! step must equal the controller's period `h` (to a relative 1e-9), with two exceptions:
//!
//! - the master's last step to the stop time it gave (`fmi2SetupExperiment`) may be shorter:
//!   the controller advances over it;
//! - a step shorter than the period that ends on the sample grid `t_0 + k h` or is below a
//!   millionth of the period (OMSimulator, set up with no stop time, adds `t += h` and ends
//!   with a step of about 1e-13 s) is no sample: every output of the last sample holds until
//!   the next full step, and the controller's state does not move.
//!
//! A controller FMU declares its variable table with [`controller_variables!`] (the common part
//! first, so the common value references are the same in every controller; the cascades use
//! [`cascade_variables!`], which adds the parameters only they have) and implements
//! [`Declaration`]; its leaf crate is `fmi2_export::export_fmu!(ControllerFmu<ItsDeclaration>)`.

use nalgebra::{Vector3, Vector4};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use fmi2_export::{all_finite, Experiment, Model, ModelError, Sampled, Sampling, Values, Variable};

use crate::attitude::TiltLimit;
use crate::controller::{Command, Controller, DesignModel, InputLimits, InputSet, Resume, State};
use crate::trajectory::{Shape, Trajectory};
use vehicle::{RotorLimits, Rotors, Vehicle};

/// The common variable table followed by a controller's own entries.
#[macro_export]
macro_rules! controller_variables {
    ($($rest:tt)*) => {
        #[allow(unused_imports)]
        use ::fmi2_export::Variable as V;
        ::fmi2_export::variables! {
            TRAJECTORY = V::parameter("trajectory", 1.0, "", "Reference: 0 line, 1 helix, 2 spiral, 3 inclined eight, 4 square, 5 eight (MODEL.md §6)").integer().range(0.0, 5.0),
            T_OFFSET = V::parameter("t_offset", 0.0, "s", "The trajectory is evaluated at t - t_offset"),
            SCALE = V::parameter("scale", 1.0, "1", "Position scale of the trajectory").min(0.0),
            MASS = V::parameter("m", ::vehicle::MASS, "kg", "Design mass m").min(0.0),
            GRAVITY = V::parameter("g", ::vehicle::GRAVITY, "m/s2", "Gravity g").min(0.0),
            JX = V::parameter("Jx", ::vehicle::INERTIA[0], "kg.m2", "Design inertia J_x").min(0.0),
            JY = V::parameter("Jy", ::vehicle::INERTIA[1], "kg.m2", "Design inertia J_y").min(0.0),
            JZ = V::parameter("Jz", ::vehicle::INERTIA[2], "kg.m2", "Design inertia J_z").min(0.0),
            KX = V::parameter("K_x", ::vehicle::TRANSLATIONAL_DRAG[0], "N.s/m", "Design translational drag K_x").min(0.0),
            KY = V::parameter("K_y", ::vehicle::TRANSLATIONAL_DRAG[1], "N.s/m", "Design translational drag K_y").min(0.0),
            KZ = V::parameter("K_z", ::vehicle::TRANSLATIONAL_DRAG[2], "N.s/m", "Design translational drag K_z").min(0.0),
            THRUST_COEFF = V::parameter("b", ::vehicle::THRUST_COEFF, "N.s2/rad2", "Rotor thrust coefficient b of the vehicle's mixer (the motors')").min(0.0),
            DRAG_COEFF = V::parameter("d", ::vehicle::DRAG_COEFF, "N.m.s2/rad2", "Rotor drag-torque coefficient d of the mixer").min(0.0),
            ARM = V::parameter("l", ::vehicle::ARM, "m", "Arm length l of the mixer").min(0.0),
            W_MIN = V::parameter("w_min", ::vehicle::ROTOR_MIN, "rad/s", "Smallest rotor speed (the motors' limit)").min(0.0),
            W_MAX = V::parameter("w_max", ::vehicle::ROTOR_MAX, "rad/s", "Largest rotor speed (the motors' limit)").min(0.0),
            INPUT_SET = V::parameter("input_set", 1.0, "", "Limits of the command: 0 = none (ideal actuators, the thesis' chapter 3); 1 = the rotor set w_min^2 <= M^-1 u <= w_max^2 (prioritised allocation: roll/pitch, then thrust, then yaw); 2 = the wrench box, the rotor set's bounding box (the thesis' formulation)").integer().range(0.0, 2.0),
            PERIOD = V::parameter("h", 0.01, "s", "Control period; the communication step must equal it, but for the last step to the stop time (the controller advances over it) and a shorter step that ends on the sample grid or lasts under a millionth of h (the command is held, the controller's state does not move)").min(0.0),
            DELAY = V::parameter("delay", 0.0, "", "One sample of computation delay: output at t_k the command computed at t_(k-1)").boolean(),
            TILT_MAX = V::parameter("tilt_max", std::f64::consts::FRAC_PI_4, "rad", "Largest tilt the position loop may ask for (the horizontal acceleration is scaled down beyond it)").range(0.0, std::f64::consts::FRAC_PI_2),
            V3_MIN = V::parameter("v3_min", 0.9806, "m/s2", "Smallest vertical virtual acceleration (gravity included): never ask for an inverted attitude").min(0.0),
            X = V::input("x", 0.0, "m", "Position x (inertial, plant output x)"),
            Y = V::input("y", 0.0, "m", "Position y"),
            Z = V::input("z", 0.0, "m", "Position z (up)"),
            VX = V::input("vx", 0.0, "m/s", "Velocity x (inertial)"),
            VY = V::input("vy", 0.0, "m/s", "Velocity y"),
            VZ = V::input("vz", 0.0, "m/s", "Velocity z"),
            QW = V::input("qw", 1.0, "1", "Attitude quaternion q0 (scalar)"),
            QX = V::input("qx", 0.0, "1", "Attitude quaternion q1"),
            QY = V::input("qy", 0.0, "1", "Attitude quaternion q2"),
            QZ = V::input("qz", 0.0, "1", "Attitude quaternion q3"),
            PHI = V::input("phi", 0.0, "rad", "Roll phi (Z-Y-X Euler)"),
            THETA = V::input("theta", 0.0, "rad", "Pitch theta"),
            PSI = V::input("psi", 0.0, "rad", "Yaw psi"),
            PHI_DOT = V::input("phi_dot", 0.0, "rad/s", "Roll rate phi'"),
            THETA_DOT = V::input("theta_dot", 0.0, "rad/s", "Pitch rate theta'"),
            PSI_DOT = V::input("psi_dot", 0.0, "rad/s", "Yaw rate psi'"),
            P = V::input("p", 0.0, "rad/s", "Body rate p"),
            Q = V::input("q", 0.0, "rad/s", "Body rate q"),
            R = V::input("r", 0.0, "rad/s", "Body rate r"),
            T_CMD = V::output("T", "N", "Thrust command").feedthrough(),
            TAUX_CMD = V::output("tau_x", "N.m", "Roll torque command").feedthrough(),
            TAUY_CMD = V::output("tau_y", "N.m", "Pitch torque command").feedthrough(),
            TAUZ_CMD = V::output("tau_z", "N.m", "Yaw torque command").feedthrough(),
            X_REF = V::output("x_ref", "m", "Reference position x").feedthrough(),
            Y_REF = V::output("y_ref", "m", "Reference position y").feedthrough(),
            Z_REF = V::output("z_ref", "m", "Reference position z").feedthrough(),
            VX_REF = V::output("vx_ref", "m/s", "Reference velocity x").feedthrough(),
            VY_REF = V::output("vy_ref", "m/s", "Reference velocity y").feedthrough(),
            VZ_REF = V::output("vz_ref", "m/s", "Reference velocity z").feedthrough(),
            AX_REF = V::output("ax_ref", "m/s2", "Reference acceleration x").feedthrough(),
            AY_REF = V::output("ay_ref", "m/s2", "Reference acceleration y").feedthrough(),
            AZ_REF = V::output("az_ref", "m/s2", "Reference acceleration z").feedthrough(),
            PSI_REF = V::output("psi_ref", "rad", "Reference heading psi").feedthrough(),
            PHI_D = V::output("phi_d", "rad", "Desired roll").feedthrough(),
            THETA_D = V::output("theta_d", "rad", "Desired pitch").feedthrough(),
            PSI_D = V::output("psi_d", "rad", "Desired yaw").feedthrough(),
            $($rest)*
        }
    };
}

/// The cascades' table: the common part, then the parameters only the cascades have (so their
/// value references are the same in every cascade), then a cascade's own entries.
#[macro_export]
macro_rules! cascade_variables {
    ($($rest:tt)*) => {
        $crate::controller_variables! {
            DESIRED_HEADING_TILT = V::parameter("desired_heading_tilt", 0.0, "", "Cascades: compute phi_d, theta_d for the desired heading psi_d (as the thesis writes it, MODEL.md §7.1) instead of the measured heading psi (default: the thrust then points where the position loop asks whatever the yaw error)").boolean(),
            RATE_FILTER = V::parameter("rate_filter", 0.02, "s", "Time constant of the filtered backward difference giving the rates of phi_d, theta_d").min(0.0),
            DESIRED_RATES = V::parameter("desired_rates", 1.0, "", "Use the filtered rates of phi_d, theta_d as rate references (else zero)").boolean(),
            THRUST_MAX = V::parameter("T_max", 0.0, "N", "Largest thrust the controller commands (0 = no limit), altitude first: the horizontal acceleration gets what is left; below the rotors' 9.36 N it leaves room for the torques").min(0.0),
            TAU_MAX_XY = V::parameter("tau_max_xy", 0.0, "N.m", "Largest roll and pitch torque the controller commands (0 = no limit)").min(0.0),
            TAU_MAX_Z = V::parameter("tau_max_z", 0.0, "N.m", "Largest yaw torque the controller commands (0 = no limit)").min(0.0),
            $($rest)*
        }
    };
}

/// The common table alone: its value references are the same in every controller.
pub mod common {
    crate::controller_variables! {}
}

/// The cascades' common table alone (the value references of their shared parameters).
pub mod cascade_common {
    crate::cascade_variables! {}
}

use common::*;

/// What a controller FMU adds to the shell.
pub trait Declaration: Clone + Serialize + DeserializeOwned + 'static {
    type C: Controller + Resume + Clone + Serialize + DeserializeOwned;
    const IDENTIFIER: &'static str;
    const DESCRIPTION: &'static str;
    const VARIABLES: &'static [Variable];
    /// Build the controller from the parameters (the common settings already checked).
    fn build(v: &Values, settings: ShellSettings) -> Result<Self::C, ModelError>;
    /// Write the controller's own outputs for the state and time of the current outputs.
    fn diagnostics(c: &mut Self::C, t: f64, x: &State, trajectory: &Trajectory, v: &mut Values);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct ControllerFmu<D: Declaration> {
    controller: D::C,
    trajectory: Trajectory,
    sampling: Sampling,
    delay: bool,
    /// With `delay`: the command to output until the next step.
    held: Option<Command>,
    /// After a step that was no sample (see the module docs): every output holds until the
    /// next full step.
    holding: bool,
}

/// The plant state from the inputs.
pub fn state(v: &Values) -> State {
    State {
        pos: Vector3::from(v.reals::<3>(X)),
        vel: Vector3::from(v.reals::<3>(VX)),
        euler: Vector3::from(v.reals::<3>(PHI)),
        euler_rates: Vector3::from(v.reals::<3>(PHI_DOT)),
        quat: Vector4::from(v.reals::<4>(QW)),
        body_rates: Vector3::from(v.reals::<3>(P)),
    }
}

/// What every controller takes from the common parameters: the design model, the tilt limit
/// of the references, the period and the input set of the vehicle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShellSettings {
    pub model: DesignModel,
    pub limit: TiltLimit,
    /// Control period (s).
    pub h: f64,
    pub inputs: InputLimits,
}

/// The common settings, checked.
pub fn settings(v: &Values) -> Result<ShellSettings, ModelError> {
    let positive = |vr: u32| fmi2_export::positive(common::VARIABLES, v, vr);
    let model = DesignModel {
        mass: positive(MASS)?,
        gravity: v.real(GRAVITY),
        inertia: Vector3::new(positive(JX)?, positive(JY)?, positive(JZ)?),
        drag: Vector3::new(v.real(KX), v.real(KY), v.real(KZ)),
    };
    let rotors = Rotors { thrust_coeff: positive(THRUST_COEFF)?, drag_coeff: positive(DRAG_COEFF)?, arm: positive(ARM)? };
    let vehicle = Vehicle::new(rotors, RotorLimits { min: v.real(W_MIN), max: v.real(W_MAX) }).map_err(ModelError::new)?;
    let set = match v.int(INPUT_SET) {
        0 => InputSet::None,
        2 => InputSet::WrenchBox,
        _ => InputSet::RotorSet,
    };
    let tilt_max = v.real(TILT_MAX);
    if !(tilt_max > 0.0 && tilt_max < std::f64::consts::FRAC_PI_2) {
        return Err(ModelError::new(format!("'tilt_max' = {tilt_max} must be in (0, pi/2)")));
    }
    Ok(ShellSettings {
        model,
        limit: TiltLimit { tilt_max, v3_min: positive(V3_MIN)?, a_max: 0.0 },
        h: positive(PERIOD)?,
        inputs: InputLimits { set, vehicle },
    })
}

fn write_command(c: &Command, v: &mut Values) {
    v.set_reals(T_CMD, c.wrench.as_slice());
    v.set_reals(X_REF, c.reference.pos.as_slice());
    v.set_reals(VX_REF, c.reference.vel.as_slice());
    v.set_reals(AX_REF, c.reference.acc.as_slice());
    v.set_real(PSI_REF, c.reference.psi);
    v.set_reals(PHI_D, c.desired.as_slice());
}

impl<D: Declaration> Model for ControllerFmu<D> {
    const IDENTIFIER: &'static str = D::IDENTIFIER;
    const DESCRIPTION: &'static str = D::DESCRIPTION;
    const VARIABLES: &'static [Variable] = D::VARIABLES;
    /// A controller samples at its period `h`; only the master's last step to the stop time
    /// may be shorter.
    const VARIABLE_STEP: bool = false;

    fn new(v: &mut Values, experiment: &Experiment) -> Result<Self, ModelError> {
        let s = settings(v)?;
        let shape = Shape::from_index(v.int(TRAJECTORY) as i64).ok_or_else(|| ModelError::new(format!("'trajectory' = {} is not 0..5", v.int(TRAJECTORY))))?;
        let trajectory = Trajectory { shape, t_offset: v.real(T_OFFSET), scale: v.real(SCALE) };
        Ok(ControllerFmu {
            controller: D::build(v, s)?,
            trajectory,
            sampling: Sampling::new(s.h, experiment, "h")?,
            delay: v.bool(DELAY),
            held: None,
            holding: false,
        })
    }

    fn outputs(&mut self, t: f64, v: &mut Values) -> Result<(), ModelError> {
        if self.holding {
            return Ok(());
        }
        let x = state(v);
        let cmd = match (self.delay, self.held) {
            (true, Some(c)) => c,
            _ => self.controller.command(t, &x, &self.trajectory),
        };
        write_command(&cmd, v);
        D::diagnostics(&mut self.controller, t, &x, &self.trajectory, v);
        Ok(())
    }

    /// The stored controller state ([`Resume`]) and held command, on this model's parameters.
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        let mut m = fresh;
        m.controller.resume(&stored.controller).map_err(ModelError::new)?;
        if let Some(c) = &stored.held {
            all_finite("the held command", c.wrench.iter().chain(c.desired.iter()).chain(c.reference.pos.iter()))?;
        }
        m.held = stored.held;
        m.holding = stored.holding;
        Ok(m)
    }

    fn step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        if self.sampling.step(t, h, "h")? == Sampled::Hold {
            // the outputs of the sample at t (computed now if the master did not read them)
            // hold over a step that is no sample
            self.outputs(t, v)?;
            self.holding = true;
            return Ok(());
        }
        self.holding = false;
        let x = state(v);
        if self.delay {
            self.held = Some(self.controller.command(t, &x, &self.trajectory));
        }
        self.controller.advance(t, h, &x, &self.trajectory);
        Ok(())
    }
}
