//! The FMU declaration of `qnmpc` (MODEL.md §7.4): the quaternion NMPC with its PD outer loop and
//! obstacle avoidance ([`crate::nmpc::qnmpc`]) in the common controller shell. The defaults are
//! the thesis' (§4.4.3); see the module docs of `qnmpc` for the choices the thesis leaves open.

use fmi2_export::{ModelError, Values, Variable};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::controller::State;
use crate::nmpc::qnmpc::{Obstacle, Qnmpc, QnmpcSettings};
use crate::nmpc::quat_model::QuatModel;
use crate::nmpc::Mode;
use crate::shell::{ControllerFmu, Declaration, ShellSettings};
use crate::trajectory::Trajectory;

/// Obstacle slots in the table; `n_obstacles` says how many are used.
pub const OBSTACLE_SLOTS: usize = 8;

pub mod qnmpc_vars {
    crate::engine_variables! {
        horizon = 30.0;
        KP[xyz] = parameter("kp", [3.0, 3.0, 5.0], "1/s2", "Outer PD position gain K_p (eq. 4.28)").min(0.0),
        KD[xyz] = parameter("kd", [0.3, 0.3, 0.5], "1/s", "Outer PD velocity gain K_d").min(0.0),
        Q[xyz] = parameter("q", [150.0, 150.0, 100.0], "1/m2", "State weight Q").min(0.0),
        Q_VX = V::parameter("q_vx", 19.0, "s2/m2", "State weight Q, v_x").min(0.0),
        Q_VY = V::parameter("q_vy", 19.0, "s2/m2", "State weight Q, v_y").min(0.0),
        Q_VZ = V::parameter("q_vz", 10.0, "s2/m2", "State weight Q, v_z").min(0.0),
        Q_QW = V::parameter("q_qw", 1.0, "1", "State weight Q, error quaternion q_e0 - 1").min(0.0),
        Q_QX = V::parameter("q_qx", 2.0, "1", "State weight Q, error quaternion q_e1").min(0.0),
        Q_QY = V::parameter("q_qy", 2.0, "1", "State weight Q, error quaternion q_e2").min(0.0),
        Q_QZ = V::parameter("q_qz", 2.0, "1", "State weight Q, error quaternion q_e3").min(0.0),
        Q_P = V::parameter("q_p", 0.2, "s2/rad2", "State weight Q, body rate p").min(0.0),
        Q_Q = V::parameter("q_q", 0.2, "s2/rad2", "State weight Q, body rate q").min(0.0),
        Q_R = V::parameter("q_r", 0.05, "s2/rad2", "State weight Q, body rate r").min(0.0),
        QT[xyz] = parameter("qt", [75.0, 75.0, 50.0], "1/m2", "Terminal weight Q_T (thesis)").min(0.0),
        QT_VX = V::parameter("qt_vx", 9.5, "s2/m2", "Terminal weight Q_T, v_x (missing in the thesis: Q/2)").min(0.0),
        QT_VY = V::parameter("qt_vy", 9.5, "s2/m2", "Terminal weight Q_T, v_y (missing in the thesis: Q/2)").min(0.0),
        QT_VZ = V::parameter("qt_vz", 10.0, "s2/m2", "Terminal weight Q_T, v_z (thesis)").min(0.0),
        QT_QW = V::parameter("qt_qw", 1.0, "1", "Terminal weight Q_T, q_e0 - 1 (thesis)").min(0.0),
        QT_QX = V::parameter("qt_qx", 2.0, "1", "Terminal weight Q_T, q_e1 (thesis)").min(0.0),
        QT_QY = V::parameter("qt_qy", 2.0, "1", "Terminal weight Q_T, q_e2 (thesis)").min(0.0),
        QT_QZ = V::parameter("qt_qz", 2.0, "1", "Terminal weight Q_T, q_e3 (thesis)").min(0.0),
        QT_P = V::parameter("qt_p", 0.2, "s2/rad2", "Terminal weight Q_T, p (thesis)").min(0.0),
        QT_Q = V::parameter("qt_q", 0.2, "s2/rad2", "Terminal weight Q_T, q (thesis)").min(0.0),
        QT_R = V::parameter("qt_r", 0.05, "s2/rad2", "Terminal weight Q_T, r (thesis)").min(0.0),
        R_T = V::parameter("r_T", 1e-5, "1/N2", "Input weight R, thrust").min(0.0),
        R_TAU[xyz] = parameter("r_tau", [1e-5, 1e-5, 1e-5], "1/(N.m)2", "Input weight R, tau_x").min(0.0),
        N_OBSTACLES = V::parameter("n_obstacles", 3.0, "", "Obstacles used (the first n of the slots)").integer().range(0.0, 8.0),
        OBS_X = V::parameter("obstacle_x[1]", 0.0, "m", "Obstacle 1 centre x (thesis: (0, 0.8, 0))"),
        OBS_X2 = V::parameter("obstacle_x[2]", 0.0, "m", "Obstacle 2 centre x (thesis: (0, 0, 0))"),
        OBS_X3 = V::parameter("obstacle_x[3]", 0.0, "m", "Obstacle 3 centre x (thesis: (0, -0.8, 0))"),
        OBS_X4 = V::parameter("obstacle_x[4]", 0.0, "m", "Obstacle 4 centre x"),
        OBS_X5 = V::parameter("obstacle_x[5]", 0.0, "m", "Obstacle 5 centre x"),
        OBS_X6 = V::parameter("obstacle_x[6]", 0.0, "m", "Obstacle 6 centre x"),
        OBS_X7 = V::parameter("obstacle_x[7]", 0.0, "m", "Obstacle 7 centre x"),
        OBS_X8 = V::parameter("obstacle_x[8]", 0.0, "m", "Obstacle 8 centre x"),
        OBS_Y = V::parameter("obstacle_y[1]", 0.8, "m", "Obstacle 1 centre y"),
        OBS_Y2 = V::parameter("obstacle_y[2]", 0.0, "m", "Obstacle 2 centre y"),
        OBS_Y3 = V::parameter("obstacle_y[3]", -0.8, "m", "Obstacle 3 centre y"),
        OBS_Y4 = V::parameter("obstacle_y[4]", 0.0, "m", "Obstacle 4 centre y"),
        OBS_Y5 = V::parameter("obstacle_y[5]", 0.0, "m", "Obstacle 5 centre y"),
        OBS_Y6 = V::parameter("obstacle_y[6]", 0.0, "m", "Obstacle 6 centre y"),
        OBS_Y7 = V::parameter("obstacle_y[7]", 0.0, "m", "Obstacle 7 centre y"),
        OBS_Y8 = V::parameter("obstacle_y[8]", 0.0, "m", "Obstacle 8 centre y"),
        OBS_Z = V::parameter("obstacle_z[1]", 0.0, "m", "Obstacle 1 centre z"),
        OBS_Z2 = V::parameter("obstacle_z[2]", 0.0, "m", "Obstacle 2 centre z"),
        OBS_Z3 = V::parameter("obstacle_z[3]", 0.0, "m", "Obstacle 3 centre z"),
        OBS_Z4 = V::parameter("obstacle_z[4]", 0.0, "m", "Obstacle 4 centre z"),
        OBS_Z5 = V::parameter("obstacle_z[5]", 0.0, "m", "Obstacle 5 centre z"),
        OBS_Z6 = V::parameter("obstacle_z[6]", 0.0, "m", "Obstacle 6 centre z"),
        OBS_Z7 = V::parameter("obstacle_z[7]", 0.0, "m", "Obstacle 7 centre z"),
        OBS_Z8 = V::parameter("obstacle_z[8]", 0.0, "m", "Obstacle 8 centre z"),
        OBS_D = V::parameter("obstacle_d[1]", 0.1, "m", "Obstacle 1 diameter (thesis: 0.1)").min(0.0),
        OBS_D2 = V::parameter("obstacle_d[2]", 0.15, "m", "Obstacle 2 diameter (thesis: 0.15)").min(0.0),
        OBS_D3 = V::parameter("obstacle_d[3]", 0.1, "m", "Obstacle 3 diameter (thesis: 0.1)").min(0.0),
        OBS_D4 = V::parameter("obstacle_d[4]", 0.0, "m", "Obstacle 4 diameter").min(0.0),
        OBS_D5 = V::parameter("obstacle_d[5]", 0.0, "m", "Obstacle 5 diameter").min(0.0),
        OBS_D6 = V::parameter("obstacle_d[6]", 0.0, "m", "Obstacle 6 diameter").min(0.0),
        OBS_D7 = V::parameter("obstacle_d[7]", 0.0, "m", "Obstacle 7 diameter").min(0.0),
        OBS_D8 = V::parameter("obstacle_d[8]", 0.0, "m", "Obstacle 8 diameter").min(0.0),
        VEHICLE_D = V::parameter("vehicle_d", 0.2, "m", "Vehicle diameter d_q (eq. 4.38)").min(0.0),
        EPS = V::parameter("eps", 0.05, "m", "Safety distance eps between vehicle and obstacle spheres (eq. 4.38)").min(0.0),
        BACKOFF = V::parameter("backoff", 0.003, "m", "Added to eps inside the controller (absorbs model mismatch)").min(0.0),
        FIRST_STAGE = V::parameter("first_stage", 2.0, "", "First prediction stage with obstacle constraints").integer().range(1.0, 200.0),
        OBS_L1 = V::parameter("obstacle_l1", 1e4, "1/m", "Linear penalty on the obstacle slack").min(0.0),
        OBS_L2 = V::parameter("obstacle_l2", 5e3, "1/m2", "Quadratic penalty on the obstacle slack").min(0.0),
        SLACK = V::output("slack", "m", "Largest obstacle slack of the last solve").feedthrough(),
        CLEARANCE = V::output("clearance", "m", "Clearance now: smallest |xi - c_i| - (d_q + d_i)/2 over the obstacles (1e9 without obstacles)").feedthrough(),
        MIN_CLEARANCE = V::output("min_clearance", "m", "Smallest clearance over the predicted plan (1e9 without obstacles)").feedthrough(),
        ACTIVE_OBSTACLES = V::output("active_obstacles", "", "Obstacles whose half-space is active (within 1 mm) somewhere on the horizon").integer().feedthrough(),
        QE_W = V::output("qe_w", "1", "Error quaternion q_d* x q, scalar part (sign-fixed, >= 0)").feedthrough(),
        QE_X = V::output("qe_x", "1", "Error quaternion, x part").feedthrough(),
        QE_Y = V::output("qe_y", "1", "Error quaternion, y part").feedthrough(),
        QE_Z = V::output("qe_z", "1", "Error quaternion, z part").feedthrough(),
        W_CMD1 = V::output("w_cmd[1]", "rad/s", "Rotor speed 1 of the command (allocation)").feedthrough(),
        W_CMD2 = V::output("w_cmd[2]", "rad/s", "Rotor speed 2 of the command").feedthrough(),
        W_CMD3 = V::output("w_cmd[3]", "rad/s", "Rotor speed 3 of the command").feedthrough(),
        W_CMD4 = V::output("w_cmd[4]", "rad/s", "Rotor speed 4 of the command").feedthrough(),
        PRED_X = V::output("pred_x", "m", "Predicted x one step ahead").feedthrough(),
        PRED_Y = V::output("pred_y", "m", "Predicted y one step ahead").feedthrough(),
        PRED_Z = V::output("pred_z", "m", "Predicted z one step ahead").feedthrough(),
    }
}

/// The settings from a value table of `qnmpc` (also used by the tests: the table is the one
/// source of the defaults).
pub fn settings(v: &Values, s: &ShellSettings) -> Result<QnmpcSettings, ModelError> {
    use qnmpc_vars::*;
    let n_obs = v.int(N_OBSTACLES) as usize;
    let (xs, ys, zs, ds) =
        (v.reals::<OBSTACLE_SLOTS>(OBS_X), v.reals::<OBSTACLE_SLOTS>(OBS_Y), v.reals::<OBSTACLE_SLOTS>(OBS_Z), v.reals::<OBSTACLE_SLOTS>(OBS_D));
    let obstacles = (0..n_obs.min(OBSTACLE_SLOTS)).map(|i| Obstacle { centre: Vector3::new(xs[i], ys[i], zs[i]), diameter: ds[i] }).collect();
    let settings = QnmpcSettings {
        model: QuatModel { mass: s.model.mass, gravity: s.model.gravity, inertia: s.model.inertia, drag: s.model.drag },
        inputs: s.inputs,
        h: s.h,
        horizon: v.int(HORIZON) as usize,
        mode: if v.int(MODE) == 1 { Mode::Sqp } else { Mode::Rti },
        sqp_max_iter: v.int(SQP_MAX_ITER) as usize,
        sqp_tol: v.real(SQP_TOL),
        max_qp_iter: v.int(QP_MAX_ITER) as u32,
        qp_time_limit: v.real(QP_TIME_LIMIT),
        qp_solver: crate::nmpc_fmus::qp_solver(v),
        qp_tol: v.real(QP_TOL),
        qp_check_every: v.int(QP_CHECK_EVERY) as u32,
        kp: Vector3::from(v.reals::<3>(KP_X)),
        kd: Vector3::from(v.reals::<3>(KD_X)),
        limit: s.limit,
        q: v.reals::<13>(Q_X),
        q_terminal: v.reals::<13>(QT_X),
        r: v.reals::<4>(R_T),
        obstacles,
        vehicle_diameter: v.real(VEHICLE_D),
        eps: v.real(EPS),
        backoff: v.real(BACKOFF),
        first_stage: v.int(FIRST_STAGE) as usize,
        slack_l1: v.real(OBS_L1),
        slack_l2: v.real(OBS_L2),
    };
    Ok(settings)
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct QnmpcDecl;

impl Declaration for QnmpcDecl {
    type C = Qnmpc;
    const IDENTIFIER: &'static str = "qnmpc";
    const DESCRIPTION: &'static str = "Quaternion NMPC with PD outer loop and obstacle avoidance (MODEL.md §7.4): 13-state model, rotor-speed limits, linearised soft obstacle half-spaces, each QP solved by a Riccati interior-point method (Clarabel as the reference, qp_solver = 1)";
    const VARIABLES: &'static [Variable] = qnmpc_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Qnmpc, ModelError> {
        Qnmpc::new(settings(v, &s)?).map_err(ModelError::new)
    }

    fn diagnostics(c: &mut Qnmpc, _t: f64, _x: &State, _tr: &Trajectory, v: &mut Values) {
        use qnmpc_vars::*;
        let st = &c.stats;
        crate::nmpc_fmus::write_engine_stats(v, &st.solve, &c.engine.check.stats);
        v.set_real(SLACK, st.max_slack);
        let finite = |x: f64| if x.is_finite() { x } else { 1e9 };
        v.set_real(CLEARANCE, finite(st.clearance));
        v.set_real(MIN_CLEARANCE, finite(st.min_clearance_horizon));
        v.set_int(ACTIVE_OBSTACLES, st.active_obstacles as i32);
        v.set_reals(QE_W, &st.q_error);
        v.set_reals(W_CMD1, &st.rotor_speeds);
        v.set_reals(PRED_X, &st.predicted[0..3]);
    }
}

pub type QnmpcFmu = ControllerFmu<QnmpcDecl>;
