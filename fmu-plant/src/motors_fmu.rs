//! The `motors` FMU: allocation, saturation and first-order rotor lag (MODEL.md §4), between a
//! controller's wrench command and the plant's rotor-speed inputs.
//!
//! Outputs at a communication point: with `T_m = 0` the rotor speeds follow the current
//! command (direct feedthrough); with `T_m > 0` they are the lag state, which `fmi2DoStep`
//! advances exactly towards the command held over the step. ModelStructure declares the
//! feedthrough for both (a parameter cannot change the declared structure).
//!
//! The ideal actuator (`ideal = true`, the thesis' Assumption 2 used in its chapter 3) passes
//! the wrench through without limits or lag: `T_real, tau_*_real` equal the command, and
//! `omega[i]` is the square root of the unclipped allocation (0 where it is negative), for
//! information only. The saturation flags still say which rotors a real motor would clip.

use fmi2_export::{all_finite, Experiment, Model, ModelError, Values, Variable};
use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

use crate::motors::lag;
use crate::params;
use vehicle::{RotorLimits, Rotors, Vehicle, Wrench};

pub mod vars {
    use super::params as p;
    use fmi2_export::Variable as V;
    fmi2_export::variables! {
        THRUST_COEFF = V::parameter("b", p::THRUST_COEFF, "N.s2/rad2", "Rotor thrust coefficient b").min(0.0),
        DRAG_COEFF = V::parameter("d", p::DRAG_COEFF, "N.m.s2/rad2", "Rotor drag-torque coefficient d").min(0.0),
        ARM = V::parameter("l", p::ARM, "m", "Arm length l").min(0.0),
        W_MIN = V::parameter("w_min", p::ROTOR_MIN, "rad/s", "Minimum rotor speed").min(0.0),
        W_MAX = V::parameter("w_max", p::ROTOR_MAX, "rad/s", "Maximum rotor speed").min(0.0),
        T_M = V::parameter("T_m", 0.0, "s", "Motor time constant of w/w_cmd = 1/(T_m s + 1); 0 = ideal (instantaneous) motors").min(0.0),
        INPUT_MODE = V::parameter("input_mode", 0.0, "", "0 = wrench T, tau_x, tau_y, tau_z through the allocation; 1 = rotor-speed commands omega_cmd[i]; 2 = PWM duty pwm[i]").integer().range(0.0, 2.0),
        IDEAL = V::parameter("ideal", 0.0, "", "Ideal actuator: pass the wrench through without limits or lag (input_mode 0 only)").boolean(),
        ATTITUDE_FIRST = V::parameter("attitude_priority", 0.0, "", "When saturating, allocate by priority (roll/pitch, then thrust, then yaw: the controllers' rule) instead of clipping each rotor").boolean(),
        K_PWM = V::parameter("K_pwm", p::ROTOR_MAX, "rad/s", "Steady-state rotor speed at full PWM duty (eq. 2.35)").min(0.0),
        INIT_STEADY = V::parameter("init_at_command", 1.0, "", "Start the rotors at the steady state of the initial command (else at omega_init)").boolean(),
        OMEGA_INIT = V::parameter("omega_init", 0.0, "rad/s", "Initial rotor speed when init_at_command is false").min(0.0),
        T_CMD = V::input("T", 0.0, "N", "Commanded total thrust (input_mode 0)"),
        TAUX_CMD = V::input("tau_x", 0.0, "N.m", "Commanded body torque about x (input_mode 0)"),
        TAUY_CMD = V::input("tau_y", 0.0, "N.m", "Commanded body torque about y (input_mode 0)"),
        TAUZ_CMD = V::input("tau_z", 0.0, "N.m", "Commanded body torque about z (input_mode 0)"),
        W_CMD1 = V::input("omega_cmd[1]", 0.0, "rad/s", "Rotor 1 speed command (input_mode 1)"),
        W_CMD2 = V::input("omega_cmd[2]", 0.0, "rad/s", "Rotor 2 speed command (input_mode 1)"),
        W_CMD3 = V::input("omega_cmd[3]", 0.0, "rad/s", "Rotor 3 speed command (input_mode 1)"),
        W_CMD4 = V::input("omega_cmd[4]", 0.0, "rad/s", "Rotor 4 speed command (input_mode 1)"),
        PWM1 = V::input("pwm[1]", 0.0, "1", "Rotor 1 PWM duty u_PWM = (P - P_min)/(P_max - P_min), clamped to [0, 1] (input_mode 2)"),
        PWM2 = V::input("pwm[2]", 0.0, "1", "Rotor 2 PWM duty (input_mode 2)"),
        PWM3 = V::input("pwm[3]", 0.0, "1", "Rotor 3 PWM duty (input_mode 2)"),
        PWM4 = V::input("pwm[4]", 0.0, "1", "Rotor 4 PWM duty (input_mode 2)"),
        OMEGA1 = V::output("omega[1]", "rad/s", "Rotor 1 speed").feedthrough(),
        OMEGA2 = V::output("omega[2]", "rad/s", "Rotor 2 speed").feedthrough(),
        OMEGA3 = V::output("omega[3]", "rad/s", "Rotor 3 speed").feedthrough(),
        OMEGA4 = V::output("omega[4]", "rad/s", "Rotor 4 speed").feedthrough(),
        T_REAL = V::output("T_real", "N", "Thrust the rotors produce (mixer of the rotor speeds; the command itself when ideal)").feedthrough(),
        TAUX_REAL = V::output("tau_x_real", "N.m", "Roll torque the rotors produce").feedthrough(),
        TAUY_REAL = V::output("tau_y_real", "N.m", "Pitch torque the rotors produce").feedthrough(),
        TAUZ_REAL = V::output("tau_z_real", "N.m", "Yaw torque the rotors produce").feedthrough(),
        SAT1 = V::output("sat[1]", "", "Rotor 1 command outside [w_min, w_max] (beyond a relative 1e-9 of w_max^2, the mixer's rounding)").boolean().feedthrough(),
        SAT2 = V::output("sat[2]", "", "Rotor 2 command outside [w_min, w_max]").boolean().feedthrough(),
        SAT3 = V::output("sat[3]", "", "Rotor 3 command outside [w_min, w_max]").boolean().feedthrough(),
        SAT4 = V::output("sat[4]", "", "Rotor 4 command outside [w_min, w_max]").boolean().feedthrough(),
        SATURATED = V::output("saturated", "", "Any rotor command outside its limits").boolean().feedthrough(),
    }
}

use vars::*;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Mode {
    Wrench,
    Speed,
    Pwm,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MotorsFmu {
    vehicle: Vehicle,
    time_constant: f64,
    mode: Mode,
    ideal: bool,
    attitude_first: bool,
    k_pwm: f64,
    /// Rotor speeds (rad/s): the lag state.
    speeds: [f64; 4],
}

/// The rotor-speed target of the current command, and the saturation flags.
struct Target {
    speeds: Vector4<f64>,
    flags: [bool; 4],
}

impl MotorsFmu {
    fn target(&self, v: &Values) -> Target {
        let lim = self.vehicle.limits;
        match self.mode {
            Mode::Wrench => {
                let u = Wrench::from(v.reals::<4>(T_CMD));
                let raw = self.vehicle.rotors.allocate(&u);
                let (clipped, flags) = lim.clip_squared(&raw);
                let w2 = if self.ideal {
                    raw.map(|x| x.max(0.0))
                } else if self.attitude_first {
                    self.vehicle.prioritised(&u).squared_speeds
                } else {
                    clipped
                };
                Target { speeds: w2.map(f64::sqrt), flags }
            }
            Mode::Speed | Mode::Pwm => {
                let cmd = if self.mode == Mode::Speed {
                    Vector4::from(v.reals::<4>(W_CMD1))
                } else {
                    Vector4::from(v.reals::<4>(PWM1)).map(|d| self.k_pwm * d.clamp(0.0, 1.0))
                };
                let flags = std::array::from_fn(|i| !(cmd[i] >= lim.min && cmd[i] <= lim.max));
                Target { speeds: cmd.map(|w| w.clamp(lim.min, lim.max)), flags }
            }
        }
    }
}

impl Model for MotorsFmu {
    const IDENTIFIER: &'static str = "motors";
    const DESCRIPTION: &'static str =
        "Quadrotor motors (MODEL.md §4): inverse-mixer allocation, rotor-speed saturation with flags (or prioritised allocation), exact first-order lag, wrench/speed/PWM inputs, ideal-actuator option";
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn new(v: &mut Values, _experiment: &Experiment) -> Result<Self, ModelError> {
        let positive = |vr: u32| fmi2_export::positive(VARIABLES, &*v, vr);
        let rotors = Rotors { thrust_coeff: positive(THRUST_COEFF)?, drag_coeff: positive(DRAG_COEFF)?, arm: positive(ARM)? };
        let vehicle = Vehicle::new(rotors, RotorLimits { min: v.real(W_MIN), max: v.real(W_MAX) }).map_err(ModelError::new)?;
        let mode = match v.int(INPUT_MODE) {
            0 => Mode::Wrench,
            1 => Mode::Speed,
            _ => Mode::Pwm,
        };
        let ideal = v.bool(IDEAL);
        if ideal && mode != Mode::Wrench {
            return Err(ModelError::new("'ideal' = true needs 'input_mode' = 0 (wrench)"));
        }
        let mut m = MotorsFmu {
            vehicle,
            time_constant: v.real(T_M),
            mode,
            ideal,
            attitude_first: v.bool(ATTITUDE_FIRST),
            k_pwm: v.real(K_PWM),
            speeds: [v.real(OMEGA_INIT); 4],
        };
        if v.bool(INIT_STEADY) {
            m.speeds = m.target(v).speeds.into();
        }
        Ok(m)
    }

    fn outputs(&mut self, _t: f64, v: &mut Values) -> Result<(), ModelError> {
        let target = self.target(v);
        let speeds = if self.ideal || self.time_constant <= 0.0 { target.speeds } else { Vector4::from(self.speeds) };
        let wrench = if self.ideal { Wrench::from(v.reals::<4>(T_CMD)) } else { self.vehicle.rotors.mix(&speeds.component_mul(&speeds)) };
        v.set_reals(OMEGA1, speeds.as_slice());
        v.set_reals(T_REAL, wrench.as_slice());
        for (i, &f) in target.flags.iter().enumerate() {
            v.set_bool(SAT1 + i as u32, f);
        }
        v.set_bool(SATURATED, target.flags.iter().any(|&f| f));
        Ok(())
    }

    /// The stored rotor speeds (finite, non-negative) with this model's configuration.
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        all_finite("a rotor speed", stored.speeds.iter())?;
        if stored.speeds.iter().any(|&w| w < 0.0) {
            return Err(ModelError::new(format!("stored state: negative rotor speed in {:?}", stored.speeds)));
        }
        Ok(MotorsFmu { speeds: stored.speeds, ..fresh })
    }

    fn step(&mut self, _t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        let target = self.target(v);
        for i in 0..4 {
            self.speeds[i] = lag(self.speeds[i], target.speeds[i], h, if self.ideal { 0.0 } else { self.time_constant });
        }
        Ok(())
    }
}
