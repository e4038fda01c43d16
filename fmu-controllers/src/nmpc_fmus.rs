//! The FMU declarations of `nmpc` (MODEL.md §7.2) and `psmc` (MODEL.md §7.3) on the shared engine
//! ([`crate::nmpc`]) and the common controller shell.

use fmi2_export::{ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

use crate::controller::State;
use crate::nmpc::check::CheckStats;
use crate::nmpc::euler_model::{ix, EulerModel};
use crate::nmpc::plan::SolveStats;
use crate::nmpc::{Cost, Integrator, Mode, Nmpc, NmpcSettings};
use crate::shell::{ControllerFmu, Declaration, ShellSettings};
use crate::trajectory::Trajectory;

/// The entries every controller on the NMPC engine adds to the shell, right after the common
/// table (so their value references are the same in `nmpc`, `psmc` and `qnmpc`: one
/// [`write_engine_stats`] serves all three); `horizon` is the default of `N`, `$($rest)*` the
/// controller's own entries.
#[macro_export]
macro_rules! engine_variables {
    (horizon = $n:expr; $($rest:tt)*) => {
        $crate::controller_variables! {
            HORIZON = V::parameter("N", $n, "", "Prediction horizon (stages of h)").integer().range(1.0, 200.0),
            MODE = V::parameter("mode", 0.0, "", "0 = real-time iteration (one QP per step), 1 = converged SQP").integer().range(0.0, 1.0),
            SQP_MAX_ITER = V::parameter("sqp_max_iter", 10.0, "", "SQP iterations at most (mode 1)").integer().range(1.0, 100.0),
            SQP_TOL = V::parameter("sqp_tol", 1e-6, "1", "SQP stops when no input changes by more than this (N or N.m)").min(0.0),
            QP_MAX_ITER = V::parameter("qp_max_iter", 50.0, "", "QP solver iterations at most per QP").integer().range(1.0, 1000.0),
            QP_TIME_LIMIT = V::parameter("qp_time_limit", 0.0, "s", "Wall-time budget per QP, both solvers; 0 = none (the default). A QP that runs out of it ends almost solved or with qp_status 7; with a budget the results depend on the machine's speed").range(0.0, 10.0),
            QP_TOL = V::parameter("qp_tol", 1e-6, "1", "QP solver tolerance (relative): primal and dual residuals; the complementarity to a 30th of it with the Riccati solver (not below 1e-8), with Clarabel the duality gap to it").range(1e-12, 1e-2),
            QP_SOLVER = V::parameter("qp_solver", 0.0, "", "QP solver: 0 = the stage-structured interior-point method with a Riccati recursion (ours), 1 = Clarabel (the reference)").integer().range(0.0, 1.0),
            SOLVE_TIME = V::output("solve_time", "s", "Wall time of the last solve (references, linearisation and all its QPs)").feedthrough(),
            QP_TIME = V::output("qp_time", "s", "Of solve_time, the time inside the QP solver").feedthrough(),
            QP_ITERATIONS = V::output("qp_iterations", "", "QP solver iterations of the last solve").integer().feedthrough(),
            SQP_ITERATIONS = V::output("sqp_iterations", "", "QPs of the last solve").integer().feedthrough(),
            STATUS = V::output("status", "", "0 solved, 1 reduced accuracy or SQP limit, 2 QP failed: shifted previous plan, 3 QP failed: hover").integer().feedthrough(),
            QP_STATUS = V::output("qp_status", "", "How the last QP ended: 0 solved, 1 almost solved, 2 iteration limit, 3 infeasible, 4 numerical error, 5 invalid data, 6 forced (tests), 7 time budget").integer().feedthrough(),
            COST = V::output("cost", "1", "QP objective of the last solve").feedthrough(),
            FAILURES = V::output("failures", "", "Failed solves so far").integer().feedthrough(),
            QP_CHECK_EVERY = V::parameter("qp_check_every", 0.0, "", "Cross-check of our QP solver (qp_solver = 0) against Clarabel on every k-th solved step's QP: the statuses, and the whole plans at tight tolerances to 1e-6 relative; 0 = off (the default). A verification mode: each check costs tens of QP solves").integer().range(0.0, 1e6),
            QP_CHECKS = V::output("qp_checks", "", "QPs cross-checked against Clarabel so far (qp_check_every)").integer().feedthrough(),
            QP_CHECK_DISAGREEMENTS = V::output("qp_check_disagreements", "", "Cross-checked QPs where the solvers disagree (one gives a solution and the other not, or the whole plans at tight tolerances differ by more than 1e-6 relative) and our plan is not within 1e-6 of the QP's verified solution").integer().feedthrough(),
            QP_CHECK_OVERRULED = V::output("qp_check_overruled", "", "Cross-checked QPs where the solvers disagree but our plan is within 1e-6 of the QP's solution, verified as the KKT point of an active set (feasible, multipliers non-negative): Clarabel was off").integer().feedthrough(),
            QP_CHECK_DIFFERENCE = V::output("qp_check_difference", "1", "Whole-plan difference of the last cross-checked QP solved by both, relative to the larger of 1 and the plan's largest entry (0 before any)").feedthrough(),
            QP_CHECK_LARGEST = V::output("qp_check_largest", "1", "Largest qp_check_difference so far").feedthrough(),
            $($rest)*
        }
    };
}

/// The entries both Euler-model predictive controllers add (one macro so that the two tables
/// cannot drift apart); `$($rest)*` are the controller's own.
macro_rules! predictive_variables {
    ($($rest:tt)*) => {
        $crate::engine_variables! {
            horizon = 20.0;
            INTEGRATOR = V::parameter("integrator", 0.0, "", "Prediction: 0 = RK4, 1 = forward Euler").integer().range(0.0, 1.0),
            STATE_SET = V::parameter("state_set", 0.0, "", "Soft state set: 0 = |phi|, |theta| <= 80 deg; 1 = eq. 3.46 (x, y in [-2, 2] m, phi in [-10, 10] deg, theta in [-15, 35] deg, psi in [-pi, pi])").integer().range(0.0, 1.0),
            SLACK_L1 = V::parameter("slack_l1", 1e3, "1", "Linear penalty on the state-constraint slack").min(0.0),
            SLACK_L2 = V::parameter("slack_l2", 1e4, "1", "Quadratic penalty on the state-constraint slack").min(0.0),
            SLACK = V::output("slack", "1", "Largest state-constraint slack of the last solve").feedthrough(),
            PRED[channels] = output("pred", "m", "rad", "Predicted state one step ahead").feedthrough(),
            $($rest)*
        }
    };
}

pub mod nmpc_vars {
    predictive_variables! {
        Q[xyz] = parameter("q", [150.0, 150.0, 100.0], "1/m2", "State weight Q").min(0.0),
        Q_VX = V::parameter("q_vx", 19.0, "s2/m2", "State weight Q, x'").min(0.0),
        Q_VY = V::parameter("q_vy", 19.0, "s2/m2", "State weight Q, y'").min(0.0),
        Q_VZ = V::parameter("q_vz", 10.0, "s2/m2", "State weight Q, z'").min(0.0),
        Q[angles] = parameter("q", [1.0, 2.0, 2.0], "1/rad2", "State weight Q").min(0.0),
        Q_PHI_DOT = V::parameter("q_phi_dot", 2.0, "s2/rad2", "State weight Q, phi'").min(0.0),
        Q_THETA_DOT = V::parameter("q_theta_dot", 0.2, "s2/rad2", "State weight Q, theta'").min(0.0),
        Q_PSI_DOT = V::parameter("q_psi_dot", 0.2, "s2/rad2", "State weight Q, psi'").min(0.0),
        TERMINAL = V::parameter("terminal", 10.0, "1", "Terminal weight H = terminal Q").min(0.0),
        R_T = V::parameter("r_T", 1e-4, "1/N2", "Input weight R, thrust").min(0.0),
        R_TAU[xyz] = parameter("r_tau", [1e-4, 1e-4, 1e-4], "1/(N.m)2", "Input weight R, tau_x").min(0.0),
    }
}

pub mod psmc_vars {
    predictive_variables! {
        LAMBDA[channels] = parameter("lambda", [71.0, 71.0, 18.5, 10.0, 10.0, 25.0], "1/s", "1/s", "Surface slope lambda of s = e' + lambda e (DSMC's, Table 4.1)").min(0.0),
        SIGMA[channels] = parameter("sigma", [20.0, 20.0, 20.0, 20.0, 20.0, 20.0], "1/s", "1/s", "Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel)").min(0.0),
        MU[channels] = parameter("mu", [7.9, 7.9, 0.9, 1.9, 1.9, 6.9], "m/s2", "rad/s2", "Reaching-law gain mu (Table 4.1)").min(0.0),
        W[channels] = parameter("w", [0.05, 0.05, 18.5, 10.0, 10.0, 11.0], "s2/m2", "s2/rad2", "Cost weight Lambda on s_pred - s_ref (Table 4.1's PSMC 'lambda' row)").min(0.0),
        TERMINAL = V::parameter("terminal", 10.0, "1", "Terminal weight Eta = terminal Lambda").min(0.0),
        ETA_POS = V::parameter("eta_pos", 0.05, "m/s", "Boundary layer eta of psign in the reaching law, position channels").min(0.0),
        ETA_ATT = V::parameter("eta_att", 0.05, "rad/s", "Boundary layer eta, attitude channels").min(0.0),
        R_T = V::parameter("r_T", 1.0, "1/N2", "Input weight R, thrust (Table 4.1, legible part)").min(0.0),
        R_TAU[xyz] = parameter("r_tau", [1e-2, 1e-2, 1e-3], "1/(N.m)2", "Input weight R, tau_x").min(0.0),
        S[channels] = output("s", "m/s", "rad/s", "Sliding variable s = e' + lambda e").feedthrough(),
        S_REF[channels] = output("s_ref", "m/s", "rad/s", "Reaching-law reference of s one step ahead").feedthrough(),
    }
}

/// The settings both share, from the common part of either table (same value references).
fn base(v: &Values, s: &ShellSettings, cost: Cost, r: [f64; 4], q: [f64; 12], terminal: f64) -> Result<NmpcSettings, ModelError> {
    use nmpc_vars as c;
    let deg = std::f64::consts::PI / 180.0;
    let state_bounds = if v.int(c::STATE_SET) == 1 {
        vec![
            (ix::X, -2.0, 2.0),
            (ix::Y, -2.0, 2.0),
            (ix::PHI, -10.0 * deg, 10.0 * deg),
            (ix::THETA, -15.0 * deg, 35.0 * deg),
            (ix::PSI, -std::f64::consts::PI, std::f64::consts::PI),
        ]
    } else {
        vec![(ix::PHI, -80.0 * deg, 80.0 * deg), (ix::THETA, -80.0 * deg, 80.0 * deg)]
    };
    Ok(NmpcSettings {
        cost,
        model: EulerModel { mass: s.model.mass, gravity: s.model.gravity, inertia: s.model.inertia, drag: s.model.drag },
        h: s.h,
        horizon: v.int(c::HORIZON) as usize,
        mode: if v.int(c::MODE) == 1 { Mode::Sqp } else { Mode::Rti },
        integrator: if v.int(c::INTEGRATOR) == 1 { Integrator::Euler } else { Integrator::Rk4 },
        sqp_max_iter: v.int(c::SQP_MAX_ITER) as usize,
        sqp_tol: v.real(c::SQP_TOL),
        q,
        terminal,
        r,
        inputs: s.inputs,
        state_bounds,
        slack_l1: v.real(c::SLACK_L1),
        slack_l2: v.real(c::SLACK_L2),
        band_l1: 1e3,
        max_qp_iter: v.int(c::QP_MAX_ITER) as u32,
        qp_time_limit: v.real(c::QP_TIME_LIMIT),
        qp_solver: qp_solver(v),
        qp_tol: v.real(c::QP_TOL),
        qp_check_every: v.int(c::QP_CHECK_EVERY) as u32,
        limit: s.limit,
    })
}

/// The QP solver of `qp_solver` (same value reference in every table built by
/// `engine_variables!`).
pub fn qp_solver(v: &Values) -> crate::nmpc::ocp::QpSolver {
    if v.int(nmpc_vars::QP_SOLVER) == 1 {
        crate::nmpc::ocp::QpSolver::Clarabel
    } else {
        crate::nmpc::ocp::QpSolver::Riccati
    }
}

/// The engine's outputs (same value references in every table built by `engine_variables!`).
pub fn write_engine_stats(v: &mut Values, s: &SolveStats, check: &CheckStats) {
    use nmpc_vars as n;
    v.set_int(n::QP_CHECKS, check.checked as i32);
    v.set_int(n::QP_CHECK_DISAGREEMENTS, check.disagreements as i32);
    v.set_int(n::QP_CHECK_OVERRULED, check.overruled as i32);
    v.set_real(n::QP_CHECK_DIFFERENCE, check.difference);
    v.set_real(n::QP_CHECK_LARGEST, check.largest);
    v.set_real(n::SOLVE_TIME, s.solve_seconds);
    v.set_real(n::QP_TIME, s.qp_seconds);
    v.set_int(n::QP_ITERATIONS, s.qp_iterations as i32);
    v.set_int(n::SQP_ITERATIONS, s.sqp_iterations as i32);
    v.set_int(n::STATUS, s.status as i32);
    v.set_int(n::QP_STATUS, s.qp_status as i32);
    v.set_real(n::COST, if s.cost.is_finite() { s.cost } else { 0.0 });
    v.set_int(n::FAILURES, s.failures as i32);
}

fn write_stats(c: &Nmpc, v: &mut Values) {
    use nmpc_vars as n;
    let st = &c.stats;
    write_engine_stats(v, &st.solve, &c.engine.check.stats);
    v.set_real(n::SLACK, st.max_slack);
    v.set_reals(n::PRED_X, &st.predicted[0..3]);
    v.set_reals(n::PRED_PHI, &st.predicted[6..9]);
}

fn build(settings: NmpcSettings) -> Result<Nmpc, ModelError> {
    Nmpc::new(settings).map_err(ModelError::new)
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NmpcDecl;

impl Declaration for NmpcDecl {
    type C = Nmpc;
    const IDENTIFIER: &'static str = "nmpc";
    const DESCRIPTION: &'static str = "NMPC on the Euler model (MODEL.md §7.2): multiple shooting, RK4 with exact Jacobians, Gauss-Newton SQP or real-time iteration, each QP solved by a Riccati interior-point method (Clarabel as the reference, qp_solver = 1)";
    const VARIABLES: &'static [Variable] = nmpc_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Nmpc, ModelError> {
        use nmpc_vars::*;
        let q = v.reals::<12>(Q_X);
        let r = v.reals::<4>(R_T);
        build(base(v, &s, Cost::Tracking, r, q, v.real(TERMINAL))?)
    }

    fn diagnostics(c: &mut Nmpc, _t: f64, _x: &State, _tr: &Trajectory, v: &mut Values) {
        write_stats(c, v);
    }
}

pub type NmpcFmu = ControllerFmu<NmpcDecl>;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PsmcDecl;

impl Declaration for PsmcDecl {
    type C = Nmpc;
    const IDENTIFIER: &'static str = "psmc";
    const DESCRIPTION: &'static str =
        "Predictive sliding-mode control (MODEL.md §7.3): the NMPC engine with the sliding variables tracking the discrete reaching law, soft terminal sliding region";
    const VARIABLES: &'static [Variable] = psmc_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Nmpc, ModelError> {
        use psmc_vars::*;
        let (ep, ea) = (v.real(ETA_POS), v.real(ETA_ATT));
        if ep <= 0.0 || ea <= 0.0 {
            return Err(ModelError::new("boundary layers eta_pos, eta_att must be positive"));
        }
        let sigma = v.reals::<6>(SIGMA_X);
        if let Some(k) = sigma.iter().position(|&sg| s.h * sg >= 1.0) {
            return Err(ModelError::new(format!("'{}': h sigma must be below 1", VARIABLES[SIGMA_X as usize + k].name)));
        }
        let cost = Cost::Sliding { lambda: v.reals::<6>(LAMBDA_X), sigma, mu: v.reals::<6>(MU_X), eta: [ep, ep, ep, ea, ea, ea], weights: v.reals::<6>(W_X) };
        build(base(v, &s, cost, v.reals::<4>(R_T), [0.0; 12], v.real(TERMINAL))?)
    }

    fn diagnostics(c: &mut Nmpc, _t: f64, _x: &State, _tr: &Trajectory, v: &mut Values) {
        write_stats(c, v);
        v.set_reals(psmc_vars::S_X, &c.stats.surface);
        v.set_reals(psmc_vars::S_REF_X, &c.stats.surface_ref);
    }
}

pub type PsmcFmu = ControllerFmu<PsmcDecl>;

#[cfg(test)]
mod tests {
    #[test]
    fn both_tables_share_the_common_and_predictive_prefix() {
        let (a, b) = (super::nmpc_vars::VARIABLES, super::psmc_vars::VARIABLES);
        let n = super::nmpc_vars::PRED_PSI as usize + 1;
        assert_eq!(n, super::psmc_vars::PRED_PSI as usize + 1);
        for i in 0..n {
            assert_eq!(a[i].name, b[i].name);
        }
        for i in 0..crate::shell::common::VARIABLES.len() {
            assert_eq!(a[i].name, crate::shell::common::VARIABLES[i].name);
        }
        // the engine's entries sit at the same value references in qnmpc's table
        let q = crate::qnmpc_fmu::qnmpc_vars::VARIABLES;
        for i in 0..=super::nmpc_vars::QP_CHECK_LARGEST as usize {
            assert_eq!(a[i].name, q[i].name);
        }
        assert_eq!(super::nmpc_vars::QP_CHECK_LARGEST, crate::qnmpc_fmu::qnmpc_vars::QP_CHECK_LARGEST);
    }
}
