//! The plan over the horizon (states and inputs) and the Gauss–Newton SQP on it, shared by the
//! Euler-model NMPC/PSMC and the quaternion NMPC.
//!
//! Real-time iteration: one linearisation along the plan (its first state replaced by the
//! measurement) and one QP. Converged SQP: relinearise at each QP's solution until the largest
//! input change is below `tol` or `max_iter` QPs ran. After the step, `shift` moves the plan one
//! stage on (the last input repeated, the last state predicted with it): the warm start of the
//! next linearisation.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::integrate::Step;
use super::ocp::{Ocp, QpStatus, U};
use super::Status;

/// How a control step's solve went: every controller on the engine reports these (the FMU
/// outputs `solve_time`, `qp_time`, `qp_iterations`, `sqp_iterations`, `status`, `cost`,
/// `failures`).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct SolveStats {
    /// Wall time of the step's solve (s), and of it inside the QP solver (s).
    pub solve_seconds: f64,
    pub qp_seconds: f64,
    pub qp_iterations: u32,
    pub sqp_iterations: u32,
    /// [`Status`] as a number.
    pub status: u8,
    /// How the last QP ended ([`QpStatus`] as a number).
    pub qp_status: u8,
    pub cost: f64,
    /// Failed solves so far.
    pub failures: u32,
}

impl SolveStats {
    /// The figures of a stored FMU state: times finite and non-negative, statuses known.
    pub fn check(&self) -> Result<(), String> {
        crate::controller::finite_state("the last solve's times", [&self.solve_seconds, &self.qp_seconds])?;
        if self.solve_seconds < 0.0 || self.qp_seconds < 0.0 || self.status > Status::Hover as u8 || self.qp_status > QpStatus::MaxTime as u8 {
            return Err(format!("stored state: the last solve's figures are out of range ({self:?})"));
        }
        Ok(())
    }

    /// A step whose QPs succeeded (`it`), started at `started`.
    pub fn solved(started: std::time::Instant, it: &Iterated, rti: bool, cost: f64, failures: u32) -> SolveStats {
        let status = if it.status == QpStatus::Solved && (it.converged || rti) { Status::Solved } else { Status::Inaccurate };
        SolveStats {
            solve_seconds: started.elapsed().as_secs_f64(),
            qp_seconds: it.qp_seconds,
            qp_iterations: it.qp_iterations,
            sqp_iterations: it.sqp_iterations,
            status: status as u8,
            qp_status: it.status as u8,
            cost,
            failures,
        }
    }

    /// A step that fell back to `status` (shifted plan or hover): one failure more than `self`.
    pub fn failed(&self, started: std::time::Instant, qp_iterations: u32, sqp_iterations: u32, status: Status, qp_status: QpStatus) -> SolveStats {
        SolveStats {
            solve_seconds: started.elapsed().as_secs_f64(),
            qp_seconds: 0.0,
            qp_iterations,
            sqp_iterations,
            status: status as u8,
            qp_status: qp_status as u8,
            cost: 0.0,
            failures: self.failures + 1,
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Plan<const N: usize> {
    pub xs: Vec<SVector<f64, N>>,
    pub us: Vec<U>,
    /// Whether `xs`, `us` hold a solution (else they are re-initialised from the measurement).
    pub valid: bool,
    /// The multipliers of the QP that gave `us` (the Riccati backend's; empty otherwise), and
    /// whether the plan was shifted since: the warm start of the next QP. Part of the FMU
    /// state, so that a restored state solves alike.
    pub multipliers: Vec<f64>,
    pub multipliers_shifted: bool,
}

/// How the iteration of one control step ended.
#[derive(Clone, Copy, Debug)]
pub struct Iterated {
    pub status: QpStatus,
    pub qp_iterations: u32,
    pub sqp_iterations: u32,
    pub converged: bool,
    /// Wall time inside Clarabel (s).
    pub qp_seconds: f64,
}

impl<const N: usize> Plan<N> {
    /// A stored plan of the same horizon, with finite entries (a deserialized FMU state).
    pub fn resume(&mut self, stored: &Plan<N>) -> Result<(), String> {
        if stored.xs.len() != self.xs.len() || stored.us.len() != self.us.len() {
            return Err(format!("stored state: a plan of {} stages for a horizon of {}", stored.us.len(), self.us.len()));
        }
        if !stored.xs.iter().flat_map(|x| x.iter()).chain(stored.us.iter().flat_map(|u| u.iter())).all(|v| v.is_finite()) {
            return Err("stored state: the plan is not finite".into());
        }
        if !stored.multipliers.iter().all(|v| v.is_finite() && *v >= 0.0) {
            return Err("stored state: the plan's multipliers are not finite and non-negative".into());
        }
        self.xs.clone_from(&stored.xs);
        self.us.clone_from(&stored.us);
        self.valid = stored.valid;
        self.multipliers.clone_from(&stored.multipliers);
        self.multipliers_shifted = stored.multipliers_shifted;
        Ok(())
    }

    pub fn new(horizon: usize) -> Plan<N> {
        Plan { xs: vec![SVector::zeros(); horizon + 1], us: vec![U::zeros(); horizon], valid: false, multipliers: Vec::new(), multipliers_shifted: false }
    }

    pub fn horizon(&self) -> usize {
        self.us.len()
    }

    /// Start a step from the measurement `x0`: without a valid plan, every stage at `x0` with
    /// the reference inputs.
    pub fn start(&mut self, x0: &SVector<f64, N>, urefs: &[U]) {
        if !self.valid {
            self.xs.iter_mut().for_each(|x| *x = *x0);
            let n = self.us.len();
            self.us.copy_from_slice(&urefs[..n]);
            self.multipliers.clear();
        }
        self.xs[0] = *x0;
    }

    /// Run the SQP: `prepare(ocp, plan)` writes the data that depend on the linearisation point
    /// (e.g. the obstacles' tangent planes) before each QP; `fail` forces failures (tests).
    pub fn iterate(
        &mut self,
        ocp: &mut Ocp,
        max_iter: usize,
        tol: f64,
        fail: bool,
        step: impl Fn(&SVector<f64, N>, &U) -> Step<N>,
        mut prepare: impl FnMut(&mut Ocp, &Plan<N>),
    ) -> Iterated {
        let n = self.horizon();
        let x0 = self.xs[0];
        let mut out = Iterated { status: QpStatus::Forced, qp_iterations: 0, sqp_iterations: 0, converged: false, qp_seconds: 0.0 };
        for _ in 0..max_iter.max(1) {
            for j in 0..n {
                let (f, a, b) = step(&self.xs[j], &self.us[j]);
                ocp.set_dynamics(j, f.as_slice(), a.as_slice(), b.as_slice(), self.xs[j].as_slice(), self.us[j].as_slice());
            }
            prepare(ocp, self);
            ocp.set_prior_multipliers(&self.multipliers, self.multipliers_shifted);
            let qp_started = std::time::Instant::now();
            out.status = if fail { QpStatus::Forced } else { ocp.solve() };
            out.qp_seconds += qp_started.elapsed().as_secs_f64();
            out.sqp_iterations += 1;
            out.qp_iterations += ocp.iterations;
            if !out.status.ok() {
                break;
            }
            // a plan with non-finite values (an ill-conditioned QP "solved") is a failure too
            if (0..n).any(|j| !ocp.u(j).iter().all(|v| v.is_finite())) || (0..=n).any(|j| !ocp.x(j).iter().all(|v| v.is_finite())) {
                out.status = QpStatus::NumericalError;
                break;
            }
            let mut change: f64 = 0.0;
            for j in 0..n {
                let u = ocp.u(j);
                change = change.max((u - self.us[j]).amax());
                self.us[j] = u;
            }
            for j in 1..=n {
                self.xs[j] = SVector::from_column_slice(ocp.x(j));
            }
            self.xs[0] = x0;
            self.multipliers.clear();
            self.multipliers.extend_from_slice(ocp.multipliers());
            self.multipliers_shifted = false;
            if change < tol {
                out.converged = true;
                break;
            }
        }
        if out.status.ok() {
            self.valid = true;
        } else {
            // the plan is shifted again after a failed step: its multipliers would lag by two
            self.multipliers.clear();
        }
        out
    }

    /// Move the plan one stage on; a plan that became non-finite is dropped.
    pub fn shift(&mut self, step: impl Fn(&SVector<f64, N>, &U) -> Step<N>) {
        if !self.valid {
            return;
        }
        let n = self.horizon();
        self.xs.rotate_left(1);
        self.us.rotate_left(1);
        // multipliers already one stage behind would lag by two
        if self.multipliers_shifted {
            self.multipliers.clear();
        }
        self.multipliers_shifted = true;
        if n >= 2 {
            self.us[n - 1] = self.us[n - 2];
        }
        self.xs[n] = step(&self.xs[n - 1], &self.us[n - 1]).0;
        if !self.xs.iter().all(|x| x.iter().all(|v| v.is_finite())) || !self.us.iter().all(|u| u.iter().all(|v| v.is_finite())) {
            self.valid = false;
        }
    }
}
