//! The QP cross-check (`qp_check_every`): our Riccati solver against Clarabel on the QPs of
//! any run: the solver's acceptance tests applied to whatever a user flies.
//!
//! Every k-th control step that solved a QP, that step's last QP (its data as solved, kept by
//! the [`super::engine::Engine`]) is solved again, on copies, by both solvers:
//!
//! 1. **Statuses.** Clarabel at the run's `qp_tol`, started cold, against how the step's QP
//!    ended with our solver (warm-started). They agree when both give a solution (solved, or
//!    almost solved) or neither does ([`QpStatus::ok`]): an almost solved QP is still a
//!    solution the controller applies, and every QP of ours is feasible (the input rows are
//!    never empty, the state rows are soft), so a failure of either is a solver's failure.
//! 2. **The whole plan.** Where both solved, each solver again at a tight tolerance
//!    ([`tight_plans`]): ours from 1e-14, Clarabel from 1e-14, each ten, a hundred, ... times
//!    looser where it does not end solved there. The largest difference of the two solutions
//!    over every state, input and slack of the plan, relative to the larger of 1 and the
//!    largest entry of Clarabel's ([`relative`]), must be at most [`PLAN_TOLERANCE`] = 1e-6.
//! 3. **The judge.** Where the statuses or the plans disagree, and our solver solved: the KKT
//!    point of our solution's active set ([`Ocp::active_set_point`], a dense LU), which is the
//!    QP's solution exactly when it is feasible and its inequality multipliers are
//!    non-negative. When it is (to [`CERTIFICATE_TOLERANCE`]) and our plan is within 1e-6 of it,
//!    Clarabel was the one off: the check is *overruled*, not a disagreement. Measured on the
//!    built-in scenarios, this is what happens where they disagree before a vehicle is lost:
//!    after the chapter-3 force steps Clarabel ends solved only at 1e-13, 1.0e-6 to 3.2e-6 from
//!    the KKT point, ours within 3e-11 of it. (Past 90 degrees of tilt, the Euler model's
//!    singularity, Clarabel also calls feasible QPs infeasible, and ours reaches its iteration
//!    limit where Clarabel solves: the judge cannot certify either, they stay disagreements.)
//!
//! Why tight tolerances: at a run's `qp_tol` the QPs are flat in some inputs (the thrust of the
//! last stages moves the objective by 1e-12 relative for 2e-4 N), so two correct solvers can
//! stop far apart there, and only at 1e-13 does the barrier's remaining pull leave the plans
//! close (docs/PERFORMANCE.md, "The QP solver's rules"). PSMC's QPs do not solve below about
//! 1e-11 (its weights up to 71² against `R` entries of 1e-4): the ladder reaches 1e-10.
//!
//! A check copies the QP, builds Clarabel's solver and solves up to ten times, and the judge
//! factorises a dense matrix of several hundred rows: a verification mode that allocates, off
//! by default and not for real-time use. The flight itself is not touched: the check runs on
//! copies after the step's figures are taken.

use serde::{Deserialize, Serialize};

use super::ocp::{Ocp, QpStatus};

/// The largest relative whole-plan difference of a check that agrees.
pub const PLAN_TOLERANCE: f64 = 1e-6;

/// Our solver's tightest tolerance in the run-time check (the tests choose their own).
pub const OURS_TIGHT: f64 = 1e-14;

/// Clarabel's tolerances in [`tight_plans`], tightest first.
const CLARABEL_LADDER: [f64; 3] = [1e-14, 1e-13, 1e-12];

/// Our solver's tolerances in [`tight_plans`]: these factors times the tightest.
const OURS_LADDER: [f64; 5] = [1.0, 10.0, 100.0, 1e3, 1e4];

/// How far the judge's KKT point may be from exact: its largest constraint violation and its
/// most negative inequality multiplier relative to the largest ([`super::ocp::ActiveSetPoint`]).
pub const CERTIFICATE_TOLERANCE: f64 = 1e-9;

/// The judge's thresholds: rows whose slack is at most this (relative,
/// [`Ocp::active_set_point`]) count as active.
const ACTIVE: [f64; 3] = [1e-10, 1e-8, 1e-6];

/// Largest difference of two solutions relative to the larger of 1 and `b`'s largest entry.
pub fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

/// Clarabel's solution at the tightest of [`CLARABEL_LADDER`] where it ends solved: (that
/// tolerance, the solution).
fn clarabel_tight(ocp: &Ocp) -> Option<(f64, Vec<f64>)> {
    CLARABEL_LADDER.into_iter().find_map(|t| match ocp.clarabel_reference(t) {
        (QpStatus::Solved, z) => Some((t, z)),
        _ => None,
    })
}

/// Our solution (on a copy) at the tightest of `tightest` times [`OURS_LADDER`] where it ends
/// solved: (that tolerance, the solution).
fn ours_tight(ocp: &Ocp, tightest: f64) -> Option<(f64, Vec<f64>)> {
    let mut again = ocp.clone();
    OURS_LADDER.into_iter().map(|f| tightest * f).find_map(|t| {
        again.set_tolerance(t);
        (again.solve() == QpStatus::Solved).then(|| (t, again.z.clone()))
    })
}

/// Both solvers' solutions of one QP at tight tolerances, compared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TightPlans {
    /// [`relative`] difference of our plan to Clarabel's.
    pub difference: f64,
    /// The tolerances at which each ended solved.
    pub ours_tol: f64,
    pub clarabel_tol: f64,
}

/// `ocp` (its data set) solved again on copies: ours at the tightest of `ours_tightest` times
/// [`OURS_LADDER`] where it ends solved, Clarabel at the tightest of [`CLARABEL_LADDER`]; `Err`
/// names the solver that did not end solved at any.
pub fn tight_plans(ocp: &Ocp, ours_tightest: f64) -> Result<TightPlans, String> {
    compare(clarabel_tight(ocp).as_ref(), ours_tight(ocp, ours_tightest).as_ref(), ours_tightest)
}

/// The two tight solutions ([`clarabel_tight`], [`ours_tight`] from `ours_tightest`) compared,
/// or which solver has none.
fn compare(clarabel: Option<&(f64, Vec<f64>)>, ours: Option<&(f64, Vec<f64>)>, ours_tightest: f64) -> Result<TightPlans, String> {
    let (clarabel_tol, reference) = clarabel.ok_or_else(|| format!("Clarabel did not end solved at {:e} to {:e}", CLARABEL_LADDER[0], CLARABEL_LADDER[2]))?;
    let (ours_tol, z) = ours.ok_or_else(|| format!("ours did not end solved at {ours_tightest:e} to {:e}", ours_tightest * OURS_LADDER[4]))?;
    Ok(TightPlans { difference: relative(z, reference), ours_tol: *ours_tol, clarabel_tol: *clarabel_tol })
}

/// One check's finding.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// How Clarabel ended at the run's tolerance.
    pub clarabel: QpStatus,
    /// Both solved: the plans at tight tolerances (or why they could not be compared).
    pub plans: Option<Result<TightPlans, String>>,
    /// Where the check does not agree and ours solved: our tight plan's [`relative`] distance to
    /// the judge's KKT point, if that point is the QP's solution ([`CERTIFICATE_TOLERANCE`]).
    pub certified: Option<f64>,
}

/// What a check found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Finding {
    /// The statuses agree and, where both solved, so do the plans.
    Agree,
    /// They did not, but our plan is within [`PLAN_TOLERANCE`] of the QP's verified solution.
    Overruled,
    Disagree,
}

impl Verdict {
    /// The statuses agree (both a solution, or neither) and, where both solved, the whole
    /// plans are within [`PLAN_TOLERANCE`] at tight tolerances.
    pub fn agrees(&self, flown: QpStatus) -> bool {
        flown.ok() == self.clarabel.ok() && self.plans.as_ref().is_none_or(|p| p.as_ref().is_ok_and(|p| p.difference <= PLAN_TOLERANCE))
    }

    pub fn finding(&self, flown: QpStatus) -> Finding {
        if self.agrees(flown) {
            Finding::Agree
        } else if self.certified.is_some_and(|d| d <= PLAN_TOLERANCE) {
            Finding::Overruled
        } else {
            Finding::Disagree
        }
    }
}

/// Our tight plan's distance to the QP's solution, where the judge finds it: the KKT point
/// of the active set of `candidates` (our plan, then Clarabel's) at each of [`ACTIVE`]'s
/// thresholds, the first that is the solution to [`CERTIFICATE_TOLERANCE`] (a strictly convex
/// QP has one solution, so whichever active set finds it, it is the same point).
fn certify(ocp: &Ocp, ours: &[f64], candidates: &[&[f64]]) -> Option<f64> {
    candidates.iter().flat_map(|z| ACTIVE.iter().map(move |a| (*z, *a))).find_map(|(z, active)| {
        let p = ocp.active_set_point(z, active)?;
        (p.violation <= CERTIFICATE_TOLERANCE && p.negative_multiplier <= CERTIFICATE_TOLERANCE).then(|| relative(ours, &p.z))
    })
}

/// Check the QP `ocp` (its data as solved, with our backend) that ended as `flown`.
pub fn check(ocp: &Ocp, flown: QpStatus) -> Verdict {
    let clarabel = ocp.clarabel_reference(ocp.layout.qp_tol).0;
    let reference = (flown.ok() && clarabel.ok()).then(|| clarabel_tight(ocp));
    let ours = flown.ok().then(|| ours_tight(ocp, OURS_TIGHT)).flatten();
    let plans = reference.as_ref().map(|r| compare(r.as_ref(), ours.as_ref(), OURS_TIGHT));
    let mut v = Verdict { clarabel, plans, certified: None };
    if !v.agrees(flown) {
        if let Some((_, z)) = &ours {
            let mut candidates: Vec<&[f64]> = vec![z];
            candidates.extend(reference.iter().flatten().map(|(_, r)| r.as_slice()));
            v.certified = certify(ocp, z, &candidates);
        }
    }
    v
}

/// The checks of a run so far (the FMU outputs `qp_checks`, `qp_check_disagreements`,
/// `qp_check_overruled`, `qp_check_difference`, `qp_check_largest`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CheckStats {
    pub checked: u32,
    /// Checks that did not agree and were not overruled ([`Finding::Disagree`]).
    pub disagreements: u32,
    /// Checks where Clarabel was off and our plan is the QP's verified solution
    /// ([`Finding::Overruled`]).
    pub overruled: u32,
    /// The last compared plan's difference, and the largest so far (0 before any).
    pub difference: f64,
    pub largest: f64,
}

/// The cross-check's schedule and figures, kept by the engine.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct QpCheck {
    /// Check every `every`-th step that solved a QP; 0: never.
    pub every: u32,
    /// Steps that solved a QP so far (the schedule).
    steps: u64,
    /// How this step's last QP ended, until the check took it.
    #[serde(skip)]
    pending: Option<QpStatus>,
    pub stats: CheckStats,
}

impl QpCheck {
    pub fn new(every: u32) -> QpCheck {
        QpCheck { every, ..QpCheck::default() }
    }

    /// A QP of this step ended as `status` (the last one counts).
    pub fn solved(&mut self, status: QpStatus) {
        if self.every > 0 {
            self.pending = Some(status);
        }
    }

    /// After the step: check its last QP if it is due.
    pub fn after_step(&mut self, ocp: Option<&Ocp>) {
        let (Some(flown), Some(ocp)) = (self.pending.take(), ocp) else { return };
        // a forced failure (tests of the fallback) did not solve anything
        if flown == QpStatus::Forced {
            return;
        }
        self.steps += 1;
        if !(self.steps - 1).is_multiple_of(u64::from(self.every)) {
            return;
        }
        let v = check(ocp, flown);
        let s = &mut self.stats;
        s.checked += 1;
        match v.finding(flown) {
            Finding::Agree => {}
            Finding::Overruled => s.overruled += 1,
            Finding::Disagree => s.disagreements += 1,
        }
        s.difference = match &v.plans {
            Some(Ok(p)) => p.difference,
            _ => 0.0,
        };
        s.largest = s.largest.max(s.difference);
    }

    /// A restored FMU state's figures and schedule, after checking them: the differences finite
    /// and non-negative, the counts consistent (a forged state is refused, not output).
    pub fn resume(&mut self, stored: &QpCheck) -> Result<(), String> {
        let s = &stored.stats;
        let sane = |d: f64| d.is_finite() && d >= 0.0;
        if !(sane(s.difference) && sane(s.largest) && s.difference <= s.largest) {
            return Err(format!("stored state: the QP check's differences are {} and {}", s.difference, s.largest));
        }
        if u64::from(s.disagreements) + u64::from(s.overruled) > u64::from(s.checked) || u64::from(s.checked) > stored.steps {
            return Err(format!("stored state: {} QP checks of {} steps, {} disagreeing, {} overruled", s.checked, stored.steps, s.disagreements, s.overruled));
        }
        self.steps = stored.steps;
        self.stats = stored.stats;
        Ok(())
    }
}
