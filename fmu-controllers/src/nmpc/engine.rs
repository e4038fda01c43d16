//! The predictive skeleton, written once for NMPC, PSMC and the quaternion NMPC: the OCP and
//! its solver, the plan (warm start), the stage-reference buffers, the command cache and the
//! fallback. A formulation (the tracking and sliding costs of [`super::Nmpc`], the
//! quaternion NMPC) fills the references and the cost, and says what a solved step reports.
//!
//! One control step:
//! 1. [`Engine::attempt`] starts the clock; the formulation writes `ys` (stage targets) and
//!    `urefs` (input references) into the buffers ([`Engine::buffers`] sizes them once);
//! 2. [`Engine::take_ocp`] hands over the OCP (rebuilt from the layout when it is not there,
//!    e.g. after a restored FMU state), the formulation sets its data;
//! 3. [`Engine::iterate`] runs the SQP (one QP in real-time iteration, up to `sqp_max_iter`
//!    otherwise) from the plan started at the measurement;
//! 4. on failure [`Engine::fallback_input`] gives the shifted plan's first input when it is
//!    finite, else the hover input, with the [`Status`] that says which;
//! 5. after the step [`Engine::shift`] moves the plan one stage on; before it, when
//!    `qp_check_every` asks for it, [`Engine::check`] compares the step's last QP with Clarabel
//!    ([`super::check`]).

use std::time::Instant;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::check::QpCheck;
use super::integrate::Step;
use super::ocp::{Layout, Ocp, QpSolver, QpStatus, U};
use super::plan::{Iterated, Plan};
use super::{Mode, Status};
use crate::controller::CommandCache;

/// What a step's attempt has done so far, for the fallback's figures.
#[derive(Clone, Copy, Debug)]
pub struct Attempt {
    pub started: Instant,
    pub qp_iterations: u32,
    pub sqp_iterations: u32,
    /// How the last QP ended (`InvalidData` before any QP: no OCP, no valid measurement).
    pub qp_status: QpStatus,
}

impl Attempt {
    /// The attempt after the SQP ran (`it`).
    pub fn after(self, it: &Iterated) -> Attempt {
        Attempt { qp_iterations: it.qp_iterations, sqp_iterations: it.sqp_iterations, qp_status: it.status, ..self }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Engine<const N: usize> {
    /// The QP and its solver: this controller's own, never serialised (rebuilt from the
    /// layout when missing).
    #[serde(skip)]
    ocp: Option<Ocp>,
    /// The plan (states and inputs over the horizon): the warm start, part of the FMU state.
    pub plan: Plan<N>,
    /// Stage targets (`N + 1`) and input references (`N`) of the current step.
    #[serde(skip)]
    pub ys: Vec<SVector<f64, N>>,
    #[serde(skip)]
    pub urefs: Vec<U>,
    /// The command of the current step once solved (part of the FMU state).
    cache: CommandCache,
    /// Force every QP to fail (tests of the fallback).
    #[serde(skip)]
    pub force_failure: bool,
    /// The cross-check against Clarabel (`qp_check_every`; off by default): its schedule and
    /// figures are part of the FMU state.
    pub check: QpCheck,
}

impl<const N: usize> Engine<N> {
    /// The engine of `layout` over `horizon` stages, cross-checking every `check_every`-th
    /// QP against Clarabel (0: none; only with our solver, since it is the one checked).
    pub fn new(layout: Layout, horizon: usize, check_every: u32) -> Result<Engine<N>, String> {
        if check_every > 0 && layout.solver != QpSolver::Riccati {
            return Err("qp_check_every checks our QP solver against Clarabel: it needs qp_solver = 0".into());
        }
        Ok(Engine {
            ocp: Some(Ocp::new(layout)?),
            plan: Plan::new(horizon),
            ys: vec![SVector::zeros(); horizon + 1],
            urefs: vec![U::zeros(); horizon],
            cache: CommandCache::default(),
            force_failure: false,
            check: QpCheck::new(check_every),
        })
    }

    /// A step begins now.
    pub fn attempt(&self) -> Attempt {
        Attempt { started: Instant::now(), qp_iterations: 0, sqp_iterations: 0, qp_status: QpStatus::InvalidData }
    }

    /// Size the reference buffers for `n` stages (they are not serialised: after a restore
    /// they are allocated here, once).
    pub fn buffers(&mut self, n: usize) {
        self.ys.resize(n + 1, SVector::zeros());
        self.urefs.resize(n, U::zeros());
    }

    /// The OCP to solve with: the one kept, or a new one from `layout`; `None` if it cannot
    /// be built (the step falls back).
    pub fn take_ocp(&mut self, layout: impl FnOnce() -> Layout) -> Option<Ocp> {
        self.ocp.take().or_else(|| Ocp::new(layout()).ok())
    }

    /// Keep the OCP for the next step.
    pub fn put_ocp(&mut self, ocp: Ocp) {
        self.ocp = Some(ocp);
    }

    /// Start the plan at the measurement `x0` and run the SQP of `mode`; `linearised(ocp,
    /// plan)` writes the data that depend on the linearisation point before each QP.
    pub fn iterate(
        &mut self,
        ocp: &mut Ocp,
        x0: &SVector<f64, N>,
        (mode, sqp_max_iter, tol): (Mode, usize, f64),
        step: impl Fn(&SVector<f64, N>, &U) -> Step<N>,
        linearised: impl FnMut(&mut Ocp, &Plan<N>),
    ) -> Iterated {
        self.plan.start(x0, &self.urefs);
        let max_iter = if mode == Mode::Rti { 1 } else { sqp_max_iter.max(1) };
        let it = self.plan.iterate(ocp, max_iter, tol, self.force_failure, step, linearised);
        self.check.solved(it.status);
        it
    }

    /// After the step's figures are taken: cross-check its last QP against Clarabel when it is
    /// due ([`QpCheck::after_step`]; nothing when `qp_check_every` is 0 or no QP was solved).
    pub fn check(&mut self) {
        self.check.after_step(self.ocp.as_ref());
    }

    /// The input to apply when the step's solve failed, and how it was chosen: the plan's
    /// first input (the previous plan shifted) while it is finite, else `hover`.
    pub fn fallback_input(&mut self, hover: U) -> (U, Status) {
        if !self.plan.us[0].iter().all(|v| v.is_finite()) {
            self.plan.valid = false;
        }
        if self.plan.valid {
            (self.plan.us[0], Status::ShiftedPlan)
        } else {
            (hover, Status::Hover)
        }
    }

    /// Move the plan one stage on (the warm start of the next step).
    pub fn shift(&mut self, step: impl Fn(&SVector<f64, N>, &U) -> Step<N>) {
        self.plan.shift(step);
    }

    /// Take the stored plan (same horizon, finite), command cache and cross-check figures of a
    /// restored FMU state.
    pub fn resume(&mut self, stored: &Engine<N>) -> Result<(), String> {
        self.plan.resume(&stored.plan)?;
        self.cache.resume(&stored.cache)?;
        self.check.resume(&stored.check)
    }

    /// The OCP of the last step (its data still set), for the tests' cross-checks.
    pub fn last_ocp(&self) -> Option<&Ocp> {
        self.ocp.as_ref()
    }

    pub fn cache(&mut self) -> &mut CommandCache {
        &mut self.cache
    }
}
