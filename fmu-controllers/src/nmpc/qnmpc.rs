//! Quaternion NMPC with a PD outer loop and obstacle avoidance (MODEL.md §7.4, thesis §4.4).
//!
//! **Outer PD** (eq. 4.28): `a = a_d + K_p (xi_d - xi) + K_d (v_d - v) + g e3`, limited by
//! [`limited_thrust_and_attitude`] (vertical part at least `v3_min > 0`, tilt at most
//! `tilt_max`), so it never asks for an inverted attitude and `a` never points down. The desired
//! attitude `q_d` is the Z-Y-X attitude `(phi_d, theta_d, psi_d)` whose thrust axis is `a/|a|`
//! (§7.1's exact inverse): `R(q_d) e3 = a/|a|` and its Z-Y-X heading is `psi_d`, both exactly.
//!
//! **Error quaternion**: `q_e = q_d* ⊗ q`; its sign `s` is chosen so that the measured `q_e`
//! has scalar part >= 0 (on an exact tie the previous sign is kept): no unwinding. Since
//! `q_d* ⊗ q = L(q_d*) q` is linear in `q`, the attitude residual `s L(q_d*) q - [1, 0, 0, 0]`
//! is affine, and the cost stays quadratic: the output map `M = diag(I3, I3, s L(q_d*), I3)`
//! changes once per control step (`Ocp::set_output_map`). `q_d` is held over the horizon with
//! `Omega_d = 0`; position and velocity references are the trajectory at `t + j h`;
//! `u_ref = [m |a_d(t + j h) + g e3|, 0, 0, 0]` (eq. 4.39).
//!
//! **Cost** `sum |M x_j - y_j|²_Q + |u_j - u_ref|²_R + |M x_N - y_N|²_QT` with the thesis'
//! `Q = diag(150, 150, 100, 19, 19, 10, 1, 2, 2, 2, 0.2, 0.2, 0.05)`, `R = 1e-5 I`. The thesis'
//! `Q_T` lists ten entries `(75, 75, 10, 1, 2, 2, 2, 0.2, 0.2, 0.05)`: we read them as
//! `x, y, v_z, q, Omega` and fill the three missing ones (`z, v_x, v_y`) with half of `Q`,
//! i.e. `Q_T = diag(75, 75, 50, 9.5, 9.5, 10, 1, 2, 2, 2, 0.2, 0.2, 0.05)`.
//!
//! **Rotor limits**: `w_min² <= w_i² <= w_max²` with `w² = M^-1 u` (MODEL.md §1's allocation), the
//! engine's rows of the input set ([`super::input_rows`]), scaled by `1/w_max²`.
//!
//! **Obstacles** (eq. 4.38): `|xi_j - c_i| - (d_q + d_i)/2 >= eps` is replaced, per stage `j >=
//! first_stage` and obstacle `i`, by its tangent half-space at the current iterate `xb_j`:
//! `n' xi_j >= n' c_i + (d_q + d_i)/2 + eps + backoff` with `n = (xb_j - c_i)/|xb_j - c_i|`. The
//! half-space lies outside the sphere (a convex inner approximation of the free space), and it is
//! soft (slack `e >= 0`, cost `l1 e + l2 e²`, about `1e4 e + 0.5·1e4 e²`), so every QP is
//! feasible. From the second stage on: a first-stage constraint makes the thrust chatter (MODEL.md
//! §7.4). The back-off of a few millimetres absorbs the 20% mass mismatch, which otherwise
//! settles the closed loop about 1 mm inside the safety sphere.
//!
//! Failure handling is the engine's: a failed QP applies the shifted plan, or hover thrust with
//! zero torque when there is none.

use nalgebra::{DMatrix, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use super::engine::{Attempt, Engine};
use super::ocp::{Layout, QpSolver, SoftRow, NU, U};
use super::plan::SolveStats;
use super::quat_model::{ix, QuatModel, Xq, NQ};
use super::Mode;
use crate::attitude::{limited_thrust_and_attitude, TiltLimit};
use crate::controller::{Command, CommandCache, InputLimits, Resume, SolveOnce, State};
use crate::trajectory::Trajectory;

/// The Riccati solver's warm-start complementarity ([`super::riccati::Settings::mu0`]): 1e-6,
/// the fewest QP iterations on ch4-qnmpc (docs/PERFORMANCE.md, "The QP solver's rules").
pub const WARM_MU0: f64 = 1e-6;

/// A spherical obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Obstacle {
    /// m, inertial
    pub centre: Vector3<f64>,
    /// m
    pub diameter: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct QnmpcSettings {
    pub model: QuatModel,
    /// The input set (by default the rotor set; the thesis' scenario has w_max = 600 rad/s).
    pub inputs: InputLimits,
    /// s
    pub h: f64,
    pub horizon: usize,
    pub mode: Mode,
    pub sqp_max_iter: usize,
    /// Largest input change that ends the SQP (N, N·m).
    pub sqp_tol: f64,
    pub max_qp_iter: u32,
    /// Wall-time budget per QP in seconds (the FMUs' `qp_time_limit`; 0: none).
    pub qp_time_limit: f64,
    /// Which QP solver (the FMUs' `qp_solver`) and its tolerance (`qp_tol`).
    pub qp_solver: QpSolver,
    pub qp_tol: f64,
    /// Cross-check every k-th QP against Clarabel (the FMUs' `qp_check_every`; 0: none).
    pub qp_check_every: u32,
    /// Outer PD gains (1/s², 1/s) per axis.
    pub kp: Vector3<f64>,
    pub kd: Vector3<f64>,
    /// Limits of the PD's desired attitude.
    pub limit: TiltLimit,
    /// Weights of `[xi, v, q_e - 1, Omega]` (stage and terminal) and of `u - u_ref`.
    pub q: [f64; NQ],
    pub q_terminal: [f64; NQ],
    pub r: [f64; NU],
    pub obstacles: Vec<Obstacle>,
    /// Vehicle diameter (m), safety distance eps (m) and the controller's back-off on eps (m).
    pub vehicle_diameter: f64,
    pub eps: f64,
    pub backoff: f64,
    /// First stage that carries obstacle constraints (1 ..= N).
    pub first_stage: usize,
    /// Obstacle slack penalties: linear (1/m) and quadratic (1/m²).
    pub slack_l1: f64,
    pub slack_l2: f64,
}

/// Figures of the last solve.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct QnmpcStats {
    pub solve: SolveStats,
    /// Largest obstacle slack of the solution (m).
    pub max_slack: f64,
    /// Smallest clearance `|xi - c| - (d_q + d_i)/2` over the obstacles: now, and over the plan.
    pub clearance: f64,
    pub min_clearance_horizon: f64,
    /// Obstacles whose half-space is active (within 1 mm) at some stage.
    pub active_obstacles: u32,
    /// The sign-fixed error quaternion `s q_d* ⊗ q` now.
    pub q_error: [f64; 4],
    /// Rotor speeds of the command (rad/s).
    pub rotor_speeds: [f64; 4],
    pub predicted: [f64; NQ],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Qnmpc {
    pub settings: QnmpcSettings,
    /// The OCP, the plan, the reference buffers and the fallback ([`super::engine`]).
    pub engine: Engine<NQ>,
    /// Sign of the error quaternion (+1 or -1), kept on a tie.
    sign: f64,
    pub stats: QnmpcStats,
    /// The cost's output map `diag(I3, I3, s L(q_d*), I3)` (a buffer, rewritten per step).
    #[serde(skip)]
    output_map: Option<DMatrix<f64>>,
}

/// `L(p)` with `p ⊗ q = L(p) q` (Hamilton, scalar first).
fn left_product(p: &Vector4<f64>) -> nalgebra::Matrix4<f64> {
    nalgebra::Matrix4::new(p[0], -p[1], -p[2], -p[3], p[1], p[0], -p[3], p[2], p[2], p[3], p[0], -p[1], p[3], -p[2], p[1], p[0])
}

/// Write `diag(I3, I3, s L(q_d*), I3)` into `m`.
fn fill_output_map(m: &mut DMatrix<f64>, qd: &Vector4<f64>, sign: f64) {
    m.fill(0.0);
    for i in (ix::POSITION..ix::QUATERNION).chain(ix::RATES..NQ) {
        m[(i, i)] = 1.0;
    }
    let l = left_product(&Vector4::new(qd[0], -qd[1], -qd[2], -qd[3])) * sign;
    m.view_mut((ix::QUATERNION, ix::QUATERNION), (4, 4)).copy_from(&l);
}

impl QnmpcSettings {
    fn validate(&self) -> Result<(), String> {
        let positive = [("h", self.h), ("mass", self.model.mass), ("v3_min", self.limit.v3_min), ("tilt_max", self.limit.tilt_max)];
        if let Some((name, v)) = positive.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(format!("{name} must be finite and > 0, got {v}"));
        }
        if self.horizon == 0 || self.first_stage == 0 || self.first_stage > self.horizon {
            return Err(format!("need horizon >= 1 and 1 <= first_stage <= horizon, got {} and {}", self.horizon, self.first_stage));
        }
        if self.model.inertia.iter().any(|v| !(*v > 0.0)) {
            return Err("inertia must be > 0".into());
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            if !(o.diameter >= 0.0) || !o.centre.iter().all(|v| v.is_finite()) {
                return Err(format!("obstacle {} has a bad centre or diameter", i + 1));
            }
        }
        if !(self.vehicle_diameter >= 0.0 && self.eps >= 0.0 && self.backoff >= 0.0) {
            return Err("vehicle_diameter, eps and backoff must be >= 0".into());
        }
        Ok(())
    }

    fn layout(&self) -> Layout {
        let mut m = DMatrix::zeros(NQ, NQ);
        // a q_d with every component non-zero, so that the pattern covers any later one
        fill_output_map(&mut m, &Vector4::new(0.5, 0.5, 0.5, 0.5), 1.0);
        let inputs = super::input_rows(&self.inputs);
        let mut c = vec![0.0; NQ];
        c[..3].fill(1.0);
        let soft =
            self.obstacles.iter().map(|_| SoftRow { c: c.clone(), terminal_only: false, lower_only: true, l1: self.slack_l1, l2: self.slack_l2 }).collect();
        let (a_pattern, b_pattern) = QuatModel::jacobian_pattern();
        Layout {
            nx: NQ,
            horizon: self.horizon,
            m,
            w: DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&self.q)),
            w_terminal: DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&self.q_terminal)),
            r: U::from_row_slice(&self.r),
            a_pattern,
            b_pattern,
            inputs,
            soft,
            max_qp_iter: self.max_qp_iter,
            qp_time_limit: self.qp_time_limit,
            qp_tol: self.qp_tol,
            warm_mu0: WARM_MU0,
            solver: self.qp_solver,
        }
    }

    /// The clearance of a position: smallest `|xi - c| - (d_q + d_i)/2`; +inf without obstacles.
    pub fn clearance(&self, xi: &Vector3<f64>) -> f64 {
        self.obstacles.iter().map(|o| (xi - o.centre).norm() - 0.5 * (self.vehicle_diameter + o.diameter)).fold(f64::INFINITY, f64::min)
    }

    /// The PD's thrust (N), desired Z-Y-X angles and desired quaternion at `(t, x)`.
    pub fn desired(&self, x: &State, traj: &Trajectory, t: f64) -> (f64, Vector3<f64>, UnitQuaternion<f64>) {
        let r = traj.eval(t);
        let a = r.acc + self.kp.component_mul(&(r.pos - x.pos)) + self.kd.component_mul(&(r.vel - x.vel)) + Vector3::new(0.0, 0.0, self.model.gravity);
        desired_attitude(a, r.psi, self.model.mass, &self.limit)
    }
}

/// Thrust (N), Z-Y-X angles and quaternion whose thrust axis is the limited `a` and whose
/// heading is `psi` (nalgebra's `from_euler_angles(roll, pitch, yaw)` is `Rz Ry Rx`).
pub fn desired_attitude(a: Vector3<f64>, psi: f64, mass: f64, limit: &TiltLimit) -> (f64, Vector3<f64>, UnitQuaternion<f64>) {
    let (thrust, d, _) = limited_thrust_and_attitude(a, psi, mass, limit);
    (thrust, d, UnitQuaternion::from_euler_angles(d.x, d.y, d.z))
}

impl QnmpcSettings {}

impl Qnmpc {
    pub fn new(settings: QnmpcSettings) -> Result<Qnmpc, String> {
        settings.validate()?;
        let engine = Engine::new(settings.layout(), settings.horizon, settings.qp_check_every)?;
        Ok(Qnmpc { engine, sign: 1.0, stats: QnmpcStats::default(), output_map: Some(DMatrix::zeros(NQ, NQ)), settings })
    }

    fn measured(x: &State) -> Option<Xq> {
        let q = x.quat.try_normalize(1e-9)?;
        let mut v = Xq::zeros();
        v.fixed_rows_mut::<3>(ix::POSITION).copy_from(&x.pos);
        v.fixed_rows_mut::<3>(ix::VELOCITY).copy_from(&x.vel);
        v.fixed_rows_mut::<4>(ix::QUATERNION).copy_from(&q);
        v.fixed_rows_mut::<3>(ix::RATES).copy_from(&x.body_rates);
        v.iter().all(|c| c.is_finite()).then_some(v)
    }

    /// The command made admissible (identity for the QP's solution, up to its tolerance), and
    /// the rotor speeds it needs.
    fn feasible(&self, u: &U) -> (U, [f64; 4]) {
        let inputs = &self.settings.inputs;
        let u = inputs.limit(u).0;
        let w2 = inputs.vehicle.rotors.allocate(&u);
        (u, std::array::from_fn(|i| w2[i].max(0.0).sqrt()))
    }

    fn solve_at(&mut self, t: f64, state: &State, traj: &Trajectory) -> Command {
        let attempt = self.engine.attempt();
        let s = &self.settings;
        let (_, desired, qd) = s.desired(state, traj, t);
        let Some(x0) = Self::measured(state) else {
            return self.fallback(t, traj, state, desired, attempt);
        };
        let n = s.horizon;
        let qd = Vector4::new(qd.w, qd.i, qd.j, qd.k);
        let qm = x0.fixed_rows::<4>(ix::QUATERNION).into_owned();
        let qe = left_product(&Vector4::new(qd[0], -qd[1], -qd[2], -qd[3])) * qm;
        if qe[0].abs() > 1e-12 {
            self.sign = qe[0].signum();
        }
        let g = Vector3::new(0.0, 0.0, s.model.gravity);
        let e = &mut self.engine;
        e.buffers(n);
        for j in 0..=n {
            let r = traj.eval(t + j as f64 * s.h);
            let mut y = Xq::zeros();
            y.fixed_rows_mut::<3>(ix::POSITION).copy_from(&r.pos);
            y.fixed_rows_mut::<3>(ix::VELOCITY).copy_from(&r.vel);
            y[ix::QUATERNION] = 1.0;
            e.ys[j] = y;
            if j < n {
                e.urefs[j] = U::new(s.model.mass * (r.acc + g).norm(), 0.0, 0.0, 0.0);
            }
        }
        let Some(mut ocp) = e.take_ocp(|| s.layout()) else {
            return self.fallback(t, traj, state, desired, attempt);
        };
        let mut m = self.output_map.take().unwrap_or_else(|| DMatrix::zeros(NQ, NQ));
        fill_output_map(&mut m, &qd, self.sign);
        let mapped = ocp.set_output_map(&m);
        self.output_map = Some(m);
        if mapped.is_err() {
            self.engine.put_ocp(ocp);
            return self.fallback(t, traj, state, desired, attempt);
        }
        let e = &mut self.engine;
        ocp.set_initial_state(x0.as_slice());
        for j in 0..=n {
            ocp.set_target(j, e.ys[j].as_slice());
        }
        for j in 0..n {
            ocp.set_input_reference(j, &e.urefs[j]);
        }
        let (model, h) = (s.model, s.h);
        let it = e.iterate(
            &mut ocp,
            &x0,
            (s.mode, s.sqp_max_iter, s.sqp_tol),
            |x, u| model.step(x, u, h),
            |ocp, plan| {
                for j in 1..=n {
                    let p = plan.xs[j].fixed_rows::<3>(ix::POSITION).into_owned();
                    for (i, o) in s.obstacles.iter().enumerate() {
                        let nrm = (p - o.centre)
                            .try_normalize(1e-9)
                            .or_else(|| (x0.fixed_rows::<3>(ix::POSITION) - o.centre).try_normalize(1e-9))
                            .unwrap_or(Vector3::z());
                        // before `first_stage` the row is kept but inactive: 1 m below the iterate
                        let lo = if j < s.first_stage {
                            nrm.dot(&p) - 1.0
                        } else {
                            nrm.dot(&o.centre) + 0.5 * (s.vehicle_diameter + o.diameter) + s.eps + s.backoff
                        };
                        ocp.set_soft_row(j, i, |k| nrm[k], lo, f64::INFINITY);
                    }
                }
            },
        );
        let (max_slack, cost) = (ocp.max_slack(), ocp.objective);
        self.engine.put_ocp(ocp);
        if !it.status.ok() {
            return self.fallback(t, traj, state, desired, attempt.after(&it));
        }
        let s = &self.settings;
        let plan = &self.engine.plan;
        let (u0, speeds) = self.feasible(&plan.us[0]);
        let mut min_h = f64::INFINITY;
        let mut active = 0;
        for o in &s.obstacles {
            let r = 0.5 * (s.vehicle_diameter + o.diameter) + s.eps + s.backoff;
            let mut is_active = false;
            for j in s.first_stage..=n {
                let d = (plan.xs[j].fixed_rows::<3>(ix::POSITION) - o.centre).norm() - 0.5 * (s.vehicle_diameter + o.diameter);
                min_h = min_h.min(d);
                is_active |= d + 0.5 * (s.vehicle_diameter + o.diameter) < r + 1e-3;
            }
            active += is_active as u32;
        }
        let qe = qe * self.sign;
        self.stats = QnmpcStats {
            solve: SolveStats::solved(attempt.started, &it, s.mode == Mode::Rti, cost, self.stats.solve.failures),
            max_slack,
            clearance: s.clearance(&state.pos),
            min_clearance_horizon: min_h,
            active_obstacles: active,
            q_error: qe.into(),
            rotor_speeds: speeds,
            predicted: plan.xs[1].into(),
        };
        Command { wrench: u0, reference: traj.eval(t), desired }
    }

    fn fallback(&mut self, t: f64, traj: &Trajectory, state: &State, desired: Vector3<f64>, a: Attempt) -> Command {
        let (u, status) = self.engine.fallback_input(self.settings.model.hover());
        let (u, speeds) = self.feasible(&u);
        self.stats = QnmpcStats {
            solve: self.stats.solve.failed(a.started, a.qp_iterations, a.sqp_iterations, status, a.qp_status),
            clearance: self.settings.clearance(&state.pos),
            rotor_speeds: speeds,
            ..self.stats
        };
        Command { wrench: u, reference: traj.eval(t), desired }
    }
}

impl Resume for Qnmpc {
    /// The stored plan (same horizon, finite), command cache, the error quaternion's sign (±1)
    /// and the last solve's figures (the outputs of a cached command).
    fn resume(&mut self, stored: &Self) -> Result<(), String> {
        if stored.sign != 1.0 && stored.sign != -1.0 {
            return Err(format!("stored state: the error-quaternion sign is {}", stored.sign));
        }
        self.engine.resume(&stored.engine)?;
        let s = &stored.stats;
        s.solve.check()?;
        let figures = [&s.max_slack].into_iter().chain(&s.q_error).chain(&s.rotor_speeds).chain(&s.predicted);
        crate::controller::finite_state("the last solve's figures", figures)?;
        // +inf without obstacles
        if s.clearance.is_nan() || s.min_clearance_horizon.is_nan() {
            return Err("stored state: a clearance is NaN".into());
        }
        self.sign = stored.sign;
        self.stats = *s;
        Ok(())
    }
}

impl SolveOnce for Qnmpc {
    fn solve(&mut self, t: f64, x: &State, trajectory: &Trajectory) -> Command {
        let command = self.solve_at(t, x, trajectory);
        self.engine.check();
        command
    }

    fn cache(&mut self) -> &mut CommandCache {
        self.engine.cache()
    }

    /// Shift the plan by one stage (warm start of the next linearisation).
    fn after_step(&mut self) {
        let (model, h) = (self.settings.model, self.settings.h);
        self.engine.shift(|x, u| model.step(x, u, h));
    }
}

#[cfg(test)]
pub(crate) mod tests;
