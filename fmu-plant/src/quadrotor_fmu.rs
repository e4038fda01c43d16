//! The `quadrotor` FMU: the plant of MODEL.md §3 with every parameter of §2, rotor-speed or
//! direct-wrench inputs, wind and disturbance inputs, and the outputs of §3.3.
//!
//! Inputs are held over a communication step. In rotor-speed mode (default) the wrench is the
//! mixer (eq. 2.21) of `omega[i]`; in wrench mode `T, tau_x, tau_y, tau_z` act directly (no
//! gyroscopic torque then, since no rotor speeds are known). The thrust bias and the
//! disturbance torque are added after the mixer, i.e. after the rotor limits (MODEL.md §9).

use fmi2_export::{all_finite, Experiment, Model, ModelError, Values, Variable};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};

use crate::dynamics::Loads;
use crate::params::{self, Body, Rotors};
use crate::plant::{Initial, Integrator, Plant};
use vehicle::net_rotor_speed;

pub mod vars {
    use super::params as p;
    use fmi2_export::Variable as V;
    fmi2_export::variables! {
        MASS = V::parameter("m", p::MASS, "kg", "Nominal mass m (MODEL.md §2)").min(0.0),
        GRAVITY = V::parameter("g", p::GRAVITY, "m/s2", "Gravitational acceleration g"),
        ARM = V::parameter("l", p::ARM, "m", "Arm length l, centre of mass to rotor axis").min(0.0),
        THRUST_COEFF = V::parameter("b", p::THRUST_COEFF, "N.s2/rad2", "Rotor thrust coefficient b: thrust = b w^2").min(0.0),
        DRAG_COEFF = V::parameter("d", p::DRAG_COEFF, "N.m.s2/rad2", "Rotor drag-torque coefficient d: torque = d w^2").min(0.0),
        JX = V::parameter("Jx", p::INERTIA[0], "kg.m2", "Nominal principal inertia about body x").min(0.0),
        JY = V::parameter("Jy", p::INERTIA[1], "kg.m2", "Nominal principal inertia about body y").min(0.0),
        JZ = V::parameter("Jz", p::INERTIA[2], "kg.m2", "Nominal principal inertia about body z").min(0.0),
        KX = V::parameter("K_x", p::TRANSLATIONAL_DRAG[0], "N.s/m", "Translational drag K_ft along inertial x (on velocity relative to the air)").min(0.0),
        KY = V::parameter("K_y", p::TRANSLATIONAL_DRAG[1], "N.s/m", "Translational drag K_ft along inertial y").min(0.0),
        KZ = V::parameter("K_z", p::TRANSLATIONAL_DRAG[2], "N.s/m", "Translational drag K_ft along inertial z").min(0.0),
        KPX = V::parameter("Krot_x", 0.0, "N.m.s/rad", "Rotational aerodynamic damping K_rot about body x (full model)").min(0.0),
        KPY = V::parameter("Krot_y", 0.0, "N.m.s/rad", "Rotational aerodynamic damping K_rot about body y (full model)").min(0.0),
        KPZ = V::parameter("Krot_z", 0.0, "N.m.s/rad", "Rotational aerodynamic damping K_rot about body z (full model)").min(0.0),
        ROTOR_INERTIA = V::parameter("J_r", 0.0, "kg.m2", "Rotor inertia J_r of the gyroscopic torque (eq. 2.6); 0 disables it").min(0.0),
        PROP_RADIUS = V::parameter("r_p", p::PROP_RADIUS, "m", "Propeller radius r_p for the ground effect (eq. 2.5)").min(0.0),
        GROUND_EFFECT = V::parameter("ground_effect", 0.0, "", "Thrust ground effect k_ge(z) = 1/(1-(r_p/(4z))^2), ratio clamped to 0.5").boolean(),
        GROUND_CONTACT = V::parameter("ground_contact", 0.0, "", "Inelastic, no-slip ground at z = 0: the vehicle cannot pass below it").boolean(),
        MODEL = V::parameter("model", 0.0, "", "Equations of motion: 0 = full rigid-body quaternion model (MODEL.md §3.1), 1 = thesis Euler model (MODEL.md §3.2)").integer().range(0.0, 1.0),
        INPUT_MODE = V::parameter("input_mode", 0.0, "", "0 = rotor speeds omega[1..4] through the mixer, 1 = direct wrench T, tau_x, tau_y, tau_z").integer().range(0.0, 1.0),
        INTEGRATOR = V::parameter("integrator", 0.0, "", "0 = RK4 with quaternion normalisation, 1 = third-order Crouch-Grossman (eq. 4.37, full model only)").integer().range(0.0, 1.0),
        SUBSTEP = V::parameter("h_sub", 0.001, "s", "Internal integration sub-step; n = max(1, round(h/h_sub)) per communication step, at most 100000 (a longer communication step is refused with fmi2Error)").range(1e-6, 1.0),
        X0 = V::parameter("x0", 0.0, "m", "Initial position x (inertial)"),
        Y0 = V::parameter("y0", 0.0, "m", "Initial position y (inertial)"),
        Z0 = V::parameter("z0", 0.0, "m", "Initial position z (inertial, up)"),
        VX0 = V::parameter("vx0", 0.0, "m/s", "Initial velocity x (inertial)"),
        VY0 = V::parameter("vy0", 0.0, "m/s", "Initial velocity y (inertial)"),
        VZ0 = V::parameter("vz0", 0.0, "m/s", "Initial velocity z (inertial)"),
        PHI0 = V::parameter("phi0", 0.0, "rad", "Initial roll angle (Z-Y-X Euler)"),
        THETA0 = V::parameter("theta0", 0.0, "rad", "Initial pitch angle (Z-Y-X Euler)"),
        PSI0 = V::parameter("psi0", 0.0, "rad", "Initial yaw angle (Z-Y-X Euler)"),
        P0 = V::parameter("p0", 0.0, "rad/s", "Initial body rate about x"),
        Q0 = V::parameter("q0", 0.0, "rad/s", "Initial body rate about y"),
        R0 = V::parameter("r0", 0.0, "rad/s", "Initial body rate about z"),
        OMEGA1 = V::input("omega[1]", 0.0, "rad/s", "Speed of rotor 1 at (+l, 0, 0), clockwise seen from above (input_mode 0)").min(0.0),
        OMEGA2 = V::input("omega[2]", 0.0, "rad/s", "Speed of rotor 2 at (0, -l, 0), counter-clockwise (input_mode 0)").min(0.0),
        OMEGA3 = V::input("omega[3]", 0.0, "rad/s", "Speed of rotor 3 at (-l, 0, 0), clockwise (input_mode 0)").min(0.0),
        OMEGA4 = V::input("omega[4]", 0.0, "rad/s", "Speed of rotor 4 at (0, +l, 0), counter-clockwise (input_mode 0)").min(0.0),
        T_IN = V::input("T", 0.0, "N", "Total thrust command along body z (input_mode 1)"),
        TAUX_IN = V::input("tau_x", 0.0, "N.m", "Body torque about x (input_mode 1)"),
        TAUY_IN = V::input("tau_y", 0.0, "N.m", "Body torque about y (input_mode 1)"),
        TAUZ_IN = V::input("tau_z", 0.0, "N.m", "Body torque about z (input_mode 1)"),
        WIND_VX = V::input("wind_vx", 0.0, "m/s", "Air velocity x (inertial): drag acts on the velocity relative to it"),
        WIND_VY = V::input("wind_vy", 0.0, "m/s", "Air velocity y (inertial)"),
        WIND_VZ = V::input("wind_vz", 0.0, "m/s", "Air velocity z (inertial)"),
        WIND_P = V::input("wind_p", 0.0, "rad/s", "Air angular rate about body x (acts through K_rot)"),
        WIND_Q = V::input("wind_q", 0.0, "rad/s", "Air angular rate about body y (acts through K_rot)"),
        WIND_R = V::input("wind_r", 0.0, "rad/s", "Air angular rate about body z (acts through K_rot)"),
        FX = V::input("F_dist_x", 0.0, "N", "Disturbance force x (inertial)"),
        FY = V::input("F_dist_y", 0.0, "N", "Disturbance force y (inertial)"),
        FZ = V::input("F_dist_z", 0.0, "N", "Disturbance force z (inertial)"),
        TX = V::input("tau_dist_x", 0.0, "N.m", "Disturbance torque about body x (added after the rotor limits)"),
        TY = V::input("tau_dist_y", 0.0, "N.m", "Disturbance torque about body y (added after the rotor limits)"),
        TZ = V::input("tau_dist_z", 0.0, "N.m", "Disturbance torque about body z (added after the rotor limits)"),
        T_BIAS = V::input("T_bias", 0.0, "N", "Thrust bias along body z (added after the rotor limits)"),
        MASS_SCALE = V::input("mass_scale", 1.0, "1", "Mass = m * mass_scale (payload, time-varying uncertainty); must be > 0"),
        INERTIA_SCALE = V::input("inertia_scale", 1.0, "1", "Inertia = J * inertia_scale; must be > 0"),
        X = V::output("x", "m", "Position x (inertial)"),
        Y = V::output("y", "m", "Position y (inertial)"),
        Z = V::output("z", "m", "Position z (inertial, up)"),
        VX = V::output("vx", "m/s", "Velocity x (inertial)"),
        VY = V::output("vy", "m/s", "Velocity y (inertial)"),
        VZ = V::output("vz", "m/s", "Velocity z (inertial)"),
        AX = V::output("ax", "m/s2", "Acceleration x (inertial) under the current inputs").feedthrough(),
        AY = V::output("ay", "m/s2", "Acceleration y (inertial) under the current inputs").feedthrough(),
        AZ = V::output("az", "m/s2", "Acceleration z (inertial) under the current inputs").feedthrough(),
        QW = V::output("qw", "1", "Attitude quaternion, scalar part (body to inertial, Hamilton)"),
        QX = V::output("qx", "1", "Attitude quaternion, x part"),
        QY = V::output("qy", "1", "Attitude quaternion, y part"),
        QZ = V::output("qz", "1", "Attitude quaternion, z part"),
        PHI = V::output("phi", "rad", "Roll angle (Z-Y-X Euler)"),
        THETA = V::output("theta", "rad", "Pitch angle (Z-Y-X Euler)"),
        PSI = V::output("psi", "rad", "Yaw angle (Z-Y-X Euler)"),
        PHI_DOT = V::output("phi_dot", "rad/s", "Roll rate (Euler; cos(theta) floored at 1e-9 at the singularity)"),
        THETA_DOT = V::output("theta_dot", "rad/s", "Pitch rate (Euler)"),
        PSI_DOT = V::output("psi_dot", "rad/s", "Yaw rate (Euler; cos(theta) floored at 1e-9 at the singularity)"),
        P = V::output("p", "rad/s", "Body rate about x"),
        Q = V::output("q", "rad/s", "Body rate about y"),
        R = V::output("r", "rad/s", "Body rate about z"),
        T_APPLIED = V::output("T_applied", "N", "Thrust acting on the body (mixer or wrench input, plus bias, times ground effect)").feedthrough(),
        TAUX_APPLIED = V::output("tau_x_applied", "N.m", "Torque about body x acting on the body (rotors plus disturbance)").feedthrough(),
        TAUY_APPLIED = V::output("tau_y_applied", "N.m", "Torque about body y acting on the body (rotors plus disturbance)").feedthrough(),
        TAUZ_APPLIED = V::output("tau_z_applied", "N.m", "Torque about body z acting on the body (rotors plus disturbance)").feedthrough(),
    }
}

use vars::*;

/// Sub-steps one `fmi2DoStep` may take (bounded work per call).
pub const MAX_SUBSTEPS: f64 = 100_000.0;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct QuadrotorFmu {
    plant: Plant,
    rotors: Rotors,
    wrench_input: bool,
}

fn positive(v: &Values, vr: u32) -> Result<f64, ModelError> {
    fmi2_export::positive(VARIABLES, v, vr)
}

impl QuadrotorFmu {
    /// The loads of the current inputs, with their validation.
    fn loads(&self, v: &Values) -> Result<Loads, ModelError> {
        let mass = self.plant.body.mass * positive(v, MASS_SCALE)?;
        let inertia = self.plant.body.inertia * positive(v, INERTIA_SCALE)?;
        let (wrench, net) = if self.wrench_input {
            (Vector4::from(v.reals::<4>(T_IN)), 0.0)
        } else {
            let w = Vector4::from(v.reals::<4>(OMEGA1));
            (self.rotors.mix(&w.component_mul(&w)), net_rotor_speed(&w))
        };
        Ok(Loads {
            thrust: wrench[0] + v.real(T_BIAS),
            torque: Vector3::new(wrench[1], wrench[2], wrench[3]) + Vector3::from(v.reals::<3>(TX)),
            force: Vector3::from(v.reals::<3>(FX)),
            wind_velocity: Vector3::from(v.reals::<3>(WIND_VX)),
            wind_rate: Vector3::from(v.reals::<3>(WIND_P)),
            net_rotor_speed: net,
            mass,
            inertia,
        })
    }
}

impl Model for QuadrotorFmu {
    const IDENTIFIER: &'static str = "quadrotor";
    const DESCRIPTION: &'static str =
        "Quadrotor rigid-body plant (MODEL.md §3): full quaternion model or the thesis' Euler model, RK4 or Crouch-Grossman sub-steps, wind and disturbance inputs";
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn new(v: &mut Values, _experiment: &Experiment) -> Result<Self, ModelError> {
        let body = Body {
            mass: positive(v, MASS)?,
            gravity: v.real(GRAVITY),
            inertia: Vector3::new(positive(v, JX)?, positive(v, JY)?, positive(v, JZ)?),
            drag: Vector3::from(v.reals::<3>(KX)),
            rot_damping: Vector3::from(v.reals::<3>(KPX)),
            rotor_inertia: v.real(ROTOR_INERTIA),
            prop_radius: v.real(PROP_RADIUS),
            ground_effect: v.bool(GROUND_EFFECT),
        };
        let rotors = Rotors { thrust_coeff: positive(v, THRUST_COEFF)?, drag_coeff: positive(v, DRAG_COEFF)?, arm: positive(v, ARM)? };
        let thesis = v.int(MODEL) == 1;
        let integrator = if v.int(INTEGRATOR) == 1 { Integrator::CrouchGrossman } else { Integrator::Rk4 };
        if thesis && integrator == Integrator::CrouchGrossman {
            return Err(ModelError::new("'integrator' = 1 (Crouch-Grossman) needs 'model' = 0: the thesis model has no quaternion"));
        }
        let init = Initial {
            position: Vector3::from(v.reals::<3>(X0)),
            velocity: Vector3::from(v.reals::<3>(VX0)),
            angles: Vector3::from(v.reals::<3>(PHI0)),
            rates: Vector3::from(v.reals::<3>(P0)),
        };
        let plant = Plant::new(body, &init, thesis, integrator, v.real(SUBSTEP), v.bool(GROUND_CONTACT));
        Ok(QuadrotorFmu { plant, rotors, wrench_input: v.int(INPUT_MODE) == 1 })
    }

    fn outputs(&mut self, _t: f64, v: &mut Values) -> Result<(), ModelError> {
        let loads = self.loads(v)?;
        let r = self.plant.report(&loads);
        v.set_reals(X, r.position.as_slice());
        v.set_reals(VX, r.velocity.as_slice());
        v.set_reals(AX, r.acceleration.as_slice());
        v.set_reals(QW, &[r.attitude.w, r.attitude.i, r.attitude.j, r.attitude.k]);
        v.set_reals(PHI, r.angles.as_slice());
        v.set_reals(PHI_DOT, r.angle_rates.as_slice());
        v.set_reals(P, r.rates.as_slice());
        let thrust = crate::dynamics::effective_thrust(&self.plant.body, &loads, r.position.z);
        v.set_reals(T_APPLIED, &[thrust, loads.torque.x, loads.torque.y, loads.torque.z]);
        Ok(())
    }

    /// The stored plant state with this model's configuration: the same model kind, finite,
    /// a unit quaternion.
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        use crate::plant::State;
        let mut m = fresh;
        match (&m.plant.state, stored.plant.state) {
            (State::Rigid(_), State::Rigid(s)) => {
                all_finite("the plant state", s.position.iter().chain(s.velocity.iter()).chain(s.rates.iter()).chain(s.attitude.coords.iter()))?;
                if (s.attitude.norm() - 1.0).abs() > 1e-9 {
                    return Err(ModelError::new(format!("stored state: the attitude quaternion has norm {}", s.attitude.norm())));
                }
                m.plant.state = State::Rigid(s);
            }
            (State::Thesis(_), State::Thesis(s)) => {
                all_finite("the plant state", s.position.iter().chain(s.velocity.iter()).chain(s.angles.iter()).chain(s.angle_rates.iter()))?;
                m.plant.state = State::Thesis(s);
            }
            _ => return Err(ModelError::new("stored state: the plant state is of the other model")),
        }
        Ok(m)
    }

    fn step(&mut self, _t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        let n = (h / self.plant.substep).round();
        if n > MAX_SUBSTEPS {
            return Err(ModelError::new(format!(
                "communication step {h} s needs {n:.0} sub-steps of h_sub = {} s, more than the {MAX_SUBSTEPS} a step may take",
                self.plant.substep
            )));
        }
        let loads = self.loads(v)?;
        if self.plant.step(&loads, h) {
            Ok(())
        } else {
            Err(ModelError::new("the state became non-finite (inputs far outside the physical range?)"))
        }
    }
}
