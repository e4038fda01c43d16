//! The NMPC engine (MODEL.md §7.2): direct multiple shooting over `N` stages of the Euler model with
//! RK4 (or forward Euler), exact Jacobians, Gauss–Newton SQP with each QP solved by the Riccati
//! interior-point method ([`riccati`]; Clarabel with `qp_solver = 1`).
//!
//! - **Real-time iteration** (`Mode::Rti`): one QP per control step, linearised along the
//!   previous plan shifted by one stage (its first state replaced by the measurement).
//! - **Converged SQP** (`Mode::Sqp`): relinearise at each QP's solution until the largest input
//!   change is below `tol` or `max_iter` QPs ran.
//!
//! Inputs: the rotor set `w_min² <= M⁻¹ u <= w_max²` (four rows per stage, MODEL.md erratum 18; the
//! thesis' wrench box or no limit as options, `input_set`), the same rows and projection for
//! every controller on the engine ([`input_rows`], [`InputLimits::limit`]).
//!
//! A QP that fails, hits its limit or returns non-finite values never stops the simulation: the
//! controller applies the previous plan shifted by one step (or hover if there is none), reports
//! the status, and counts the failure. State constraints are soft (slack with L1 and L2
//! penalties), so every QP is feasible.
//!
//! References over the horizon: position and velocity from the trajectory at `t + j h`;
//! `phi_ref, theta_ref` from §7.1's formulas applied to the reference acceleration (plus gravity
//! and the design drag); `psi, psi'` from the trajectory; `phi', theta'` references as the
//! difference of successive stage references; `u_ref = [m |a_ref + g e3 + K v_ref/m|, 0, 0, 0]`.

pub mod check;
pub mod engine;
pub mod euler_model;
pub mod integrate;
pub mod kernels;
pub mod ocp;
pub mod plan;
pub mod qnmpc;
pub mod quat_model;
pub mod riccati;
mod sliding;
mod tracking;

use nalgebra::{DMatrix, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use crate::attitude::{thrust_and_attitude, wrap_pi, TiltLimit};
use crate::controller::{Command, CommandCache, InputLimits, Resume, SolveOnce, State};
use crate::trajectory::{Reference, Trajectory};
use engine::{Attempt, Engine};
use euler_model::{ix, EulerModel, NX, X};
use ocp::{InputRow, Layout, QpSolver, SoftRow, NU, U};
use plan::SolveStats;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Rti,
    Sqp,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    Rk4,
    Euler,
}

/// What the cost penalises (one per controller, never in a hot collection: the size
/// difference of the variants does not matter).
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Cost {
    /// NMPC (MODEL.md §7.2): `|x_j - r_j|²_Q`, terminal `terminal Q`.
    Tracking,
    /// PSMC (MODEL.md §7.3): sliding variables `s = e' + lambda e` per channel
    /// `[x, y, z, phi, theta, psi]` against the reaching-law reference
    /// `s_ref[0] = s[k]`, `s_ref[j+1] = (1 - h sigma) s_ref[j] - h mu psign(s_ref[j])`, weighted by
    /// `weights` (terminal: `terminal` times), and the terminal sliding region
    /// `|s_i[N]| <= h mu_i/(1 - h sigma_i)` as soft rows.
    Sliding { lambda: [f64; 6], sigma: [f64; 6], mu: [f64; 6], eta: [f64; 6], weights: [f64; 6] },
}

/// Solve outcome reported by the FMU (`status` output).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Status {
    Solved = 0,
    /// The last QP was solved to reduced accuracy, or SQP hit its iteration limit.
    Inaccurate = 1,
    /// A QP failed: the shifted previous plan is applied.
    ShiftedPlan = 2,
    /// A QP failed with no plan to fall back on: hover.
    Hover = 3,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NmpcSettings {
    pub cost: Cost,
    pub model: EulerModel,
    pub h: f64,
    pub horizon: usize,
    pub mode: Mode,
    pub integrator: Integrator,
    pub sqp_max_iter: usize,
    pub sqp_tol: f64,
    /// Diagonal weights in the state order `[x, y, z, x', y', z', phi, theta, psi, phi', theta', psi']`.
    pub q: [f64; NX],
    /// Terminal weight factor: `H = terminal Q`.
    pub terminal: f64,
    pub r: [f64; NU],
    /// The input set: the rotor set (rows `w_min² <= M⁻¹ u <= w_max²`), the wrench box or none.
    pub inputs: InputLimits,
    /// Soft state bounds `(state index, lo, hi)`.
    pub state_bounds: Vec<(usize, f64, f64)>,
    /// Slack penalties of the state bounds: linear and quadratic.
    pub slack_l1: f64,
    pub slack_l2: f64,
    /// PSMC: linear penalty of the terminal band's slack (no quadratic term, MODEL.md §7.3).
    pub band_l1: f64,
    pub max_qp_iter: u32,
    /// Wall-time budget per QP in seconds (the FMUs' `qp_time_limit`; 0: none).
    pub qp_time_limit: f64,
    /// Which QP solver (the FMUs' `qp_solver`) and its tolerance (`qp_tol`).
    pub qp_solver: QpSolver,
    pub qp_tol: f64,
    /// Cross-check every k-th QP against Clarabel (the FMUs' `qp_check_every`; 0: none).
    pub qp_check_every: u32,
    /// For the angle references (§7.1).
    pub limit: TiltLimit,
}

/// The Riccati solver's warm-start complementarity ([`riccati::Settings::mu0`]) for the
/// tracking cost: 1e-6, the fewest QP iterations per step with the FMUs' defaults
/// (docs/PERFORMANCE.md, "The QP solver's rules").
pub const WARM_MU0_TRACKING: f64 = 1e-6;

/// The same for the sliding cost (PSMC): 1e-5 (its terminal band is often violated at the
/// start, and a start nearer the boundary is dropped more often).
pub const WARM_MU0_SLIDING: f64 = 1e-5;

/// Figures of the last solve.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct Stats {
    pub solve: SolveStats,
    pub max_slack: f64,
    pub predicted: [f64; NX],
    /// PSMC: the measured sliding variables and the reaching law's next reference.
    pub surface: [f64; 6],
    pub surface_ref: [f64; 6],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Nmpc {
    pub settings: NmpcSettings,
    /// The OCP, the plan, the reference buffers and the fallback ([`engine`]).
    pub engine: Engine<NX>,
    pub stats: Stats,
}

fn to_x(s: &State) -> X {
    let mut x = X::zeros();
    x.fixed_rows_mut::<3>(ix::POSITION).copy_from(&s.pos);
    x.fixed_rows_mut::<3>(ix::VELOCITY).copy_from(&s.vel);
    x.fixed_rows_mut::<3>(ix::ANGLES).copy_from(&s.euler);
    x.fixed_rows_mut::<3>(ix::ANGLE_RATES).copy_from(&s.euler_rates);
    x
}

impl NmpcSettings {
    /// The map from the state to the sliding variables, `s = M (r - x)` (6 x NX).
    pub fn surface_map(lambda: &[f64; 6]) -> DMatrix<f64> {
        let mut m = DMatrix::<f64>::zeros(6, NX);
        for (i, l) in lambda.iter().enumerate() {
            m[(i, ix::value(i))] = *l;
            m[(i, ix::rate(i))] = 1.0;
        }
        m
    }

    fn layout(&self) -> Layout {
        let (m, w) = match &self.cost {
            Cost::Tracking => (DMatrix::<f64>::identity(NX, NX), DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&self.q))),
            Cost::Sliding { lambda, weights, .. } => (Self::surface_map(lambda), DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(weights))),
        };
        let inputs = input_rows(&self.inputs);
        let mut soft: Vec<SoftRow> = self.state_bounds.iter().map(|&(i, _, _)| SoftRow::state(NX, i, self.slack_l1, self.slack_l2)).collect();
        if let Cost::Sliding { lambda, .. } = &self.cost {
            let sm = Self::surface_map(lambda);
            for i in 0..6 {
                soft.push(SoftRow { c: (0..NX).map(|k| sm[(i, k)]).collect(), terminal_only: true, lower_only: false, l1: self.band_l1, l2: 0.0 });
            }
        }
        let (a_pattern, b_pattern) = EulerModel::jacobian_pattern();
        Layout {
            nx: NX,
            a_pattern,
            b_pattern,
            horizon: self.horizon,
            m,
            w_terminal: &w * self.terminal,
            w,
            r: U::from_column_slice(&self.r),
            inputs,
            soft,
            max_qp_iter: self.max_qp_iter,
            qp_time_limit: self.qp_time_limit,
            qp_tol: self.qp_tol,
            warm_mu0: match self.cost {
                Cost::Tracking => WARM_MU0_TRACKING,
                Cost::Sliding { .. } => WARM_MU0_SLIDING,
            },
            solver: self.qp_solver,
        }
    }
}

/// The QP's input rows of an input set (shared by every controller on the engine). The QP's
/// solution meets them to its tolerance; the command applied is then made exactly admissible
/// by [`InputLimits::limit`] (identity when it already is).
pub fn input_rows(inputs: &InputLimits) -> Vec<InputRow> {
    inputs.rows().into_iter().map(|(g, lo, hi)| InputRow { g, lo, hi }).collect()
}

/// The stage reference state and input from a trajectory reference.
pub fn reference_state(model: &EulerModel, limit: &TiltLimit, r: &Reference) -> (X, U) {
    let v = r.acc + Vector3::new(0.0, 0.0, model.gravity) + model.drag.component_mul(&r.vel) / model.mass;
    let (thrust, d) = thrust_and_attitude(v, r.psi, model.mass, limit);
    let mut x = X::zeros();
    x.fixed_rows_mut::<3>(ix::POSITION).copy_from(&r.pos);
    x.fixed_rows_mut::<3>(ix::VELOCITY).copy_from(&r.vel);
    x[ix::PHI] = d.x;
    x[ix::THETA] = d.y;
    x[ix::PSI] = r.psi;
    x[ix::PSI_DOT] = r.psi_dot;
    (x, Vector4::new(thrust, 0.0, 0.0, 0.0))
}

impl Nmpc {
    pub fn new(settings: NmpcSettings) -> Result<Nmpc, String> {
        let engine = Engine::new(settings.layout(), settings.horizon, settings.qp_check_every)?;
        Ok(Nmpc { settings, engine, stats: Stats::default() })
    }

    fn step_model(s: &NmpcSettings, x: &X, u: &U) -> (X, euler_model::Ax, euler_model::Bu) {
        match s.integrator {
            Integrator::Rk4 => s.model.rk4(x, u, s.h),
            Integrator::Euler => s.model.euler(x, u, s.h),
        }
    }

    /// References over the horizon, angle errors taken relative to the measured state so that
    /// a yaw near ±pi does not jump by 2 pi; the roll/pitch rate references are differences of
    /// successive stage references. Written into the engine's `ys` (`N + 1`) and `urefs` (`N`).
    fn references(&mut self, t: f64, x0: &X, traj: &Trajectory) {
        let s = &self.settings;
        let n = s.horizon;
        let e = &mut self.engine;
        e.buffers(n);
        for j in 0..=n {
            let (mut y, u) = reference_state(&s.model, &s.limit, &traj.eval(t + j as f64 * s.h));
            y[ix::PSI] = x0[ix::PSI] + wrap_pi(y[ix::PSI] - x0[ix::PSI]);
            e.ys[j] = y;
            if j < n {
                e.urefs[j] = u;
            }
        }
        for j in 0..=n {
            let (a, b) = if j < n { (j, j + 1) } else { (j - 1, j) };
            for k in [ix::PHI, ix::THETA] {
                e.ys[j][k + 3] = (e.ys[b][k] - e.ys[a][k]) / s.h;
            }
        }
    }

    /// Solve at `(t, x)`; returns the input to apply and the stage-0 reference.
    fn solve_at(&mut self, t: f64, state: &State, traj: &Trajectory) -> Command {
        let attempt = self.engine.attempt();
        let x0 = to_x(state);
        self.references(t, &x0, traj);
        let Some(mut ocp) = self.engine.take_ocp(|| self.settings.layout()) else {
            return self.fallback(t, traj, attempt);
        };
        ocp.set_initial_state(x0.as_slice());
        for j in 0..self.settings.horizon {
            ocp.set_input_reference(j, &self.engine.urefs[j]);
        }
        let bounds = &self.settings.state_bounds;
        match &self.settings.cost {
            Cost::Tracking => tracking::set_up(&mut ocp, &self.engine.ys, bounds),
            Cost::Sliding { lambda, sigma, mu, eta, .. } => {
                let law = sliding::ReachingLaw { lambda, sigma, mu, eta, h: self.settings.h };
                (self.stats.surface, self.stats.surface_ref) = sliding::set_up(&mut ocp, &self.engine.ys, &x0, bounds, &law);
            }
        }
        let settings = &self.settings;
        let it =
            self.engine.iterate(&mut ocp, &x0, (settings.mode, settings.sqp_max_iter, settings.sqp_tol), |x, u| Self::step_model(settings, x, u), |_, _| {});
        let (max_slack, cost) = (ocp.max_slack(), ocp.objective);
        self.engine.put_ocp(ocp);
        if !it.status.ok() {
            return self.fallback(t, traj, attempt.after(&it));
        }
        let u0 = self.settings.inputs.limit(&self.engine.plan.us[0]).0;
        self.stats = Stats {
            solve: SolveStats::solved(attempt.started, &it, self.settings.mode == Mode::Rti, cost, self.stats.solve.failures),
            max_slack,
            predicted: self.engine.plan.xs[1].into(),
            surface: self.stats.surface,
            surface_ref: self.stats.surface_ref,
        };
        let y0 = &self.engine.ys[0];
        Command { wrench: u0, reference: traj.eval(t), desired: Vector3::new(y0[ix::PHI], y0[ix::THETA], y0[ix::PSI]) }
    }

    fn fallback(&mut self, t: f64, traj: &Trajectory, a: Attempt) -> Command {
        let (u, status) = self.engine.fallback_input(self.settings.model.hover());
        let (y0, _) = reference_state(&self.settings.model, &self.settings.limit, &traj.eval(t));
        let plan = &self.engine.plan;
        self.stats = Stats {
            solve: self.stats.solve.failed(a.started, a.qp_iterations, a.sqp_iterations, status, a.qp_status),
            max_slack: 0.0,
            predicted: if plan.xs[1].iter().all(|v| v.is_finite()) { plan.xs[1].into() } else { plan.xs[0].into() },
            surface: self.stats.surface,
            surface_ref: self.stats.surface_ref,
        };
        Command { wrench: self.settings.inputs.limit(&u).0, reference: traj.eval(t), desired: Vector3::new(y0[ix::PHI], y0[ix::THETA], y0[ix::PSI]) }
    }
}

impl Resume for Nmpc {
    /// The stored plan (same horizon, finite), command cache and the last solve's figures
    /// (the outputs of a cached command); the QP and its solver are this controller's own,
    /// built from the parameters.
    fn resume(&mut self, stored: &Self) -> Result<(), String> {
        self.engine.resume(&stored.engine)?;
        let s = &stored.stats;
        s.solve.check()?;
        crate::controller::finite_state("the last solve's figures", [&s.max_slack].into_iter().chain(&s.predicted).chain(&s.surface).chain(&s.surface_ref))?;
        self.stats = *s;
        Ok(())
    }
}

impl SolveOnce for Nmpc {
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
        let settings = &self.settings;
        self.engine.shift(|x, u| Self::step_model(settings, x, u));
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod riccati_tests;
