//! Tests of the NMPC engine: the QP against the unconstrained LQ solution, soft constraints,
//! the failure fallback, determinism, and closed loops on the full plant.

use nalgebra::{DMatrix, Vector3};

use super::euler_model::{EulerModel, NU, NX, U, X};
use super::ocp::{InputRow, Layout, Ocp, QpSolver, QpStatus};
use super::*;
use crate::controller::Controller;
use crate::trajectory::{Shape, Trajectory};

pub fn thesis_model() -> EulerModel {
    EulerModel { mass: vehicle::MASS, gravity: vehicle::GRAVITY, inertia: Vector3::from(vehicle::INERTIA), drag: Vector3::from(vehicle::TRANSLATIONAL_DRAG) }
}

pub fn settings(mode: Mode) -> NmpcSettings {
    NmpcSettings {
        cost: Cost::Tracking,
        model: thesis_model(),
        h: 0.01,
        horizon: 20,
        mode,
        integrator: Integrator::Rk4,
        sqp_max_iter: 10,
        sqp_tol: 1e-6,
        q: [150.0, 150.0, 100.0, 19.0, 19.0, 10.0, 1.0, 2.0, 2.0, 2.0, 0.2, 0.2],
        terminal: 10.0,
        r: [1e-4; 4],
        inputs: crate::controller::InputLimits { set: crate::controller::InputSet::RotorSet, vehicle: vehicle::Vehicle::default() },
        state_bounds: vec![(6, -1.4, 1.4), (7, -1.4, 1.4)],
        slack_l1: 1e3,
        slack_l2: 1e4,
        band_l1: 1e3,
        max_qp_iter: 50,
        qp_time_limit: 0.0,
        qp_check_every: 0,
        qp_solver: QpSolver::default(),
        qp_tol: 1e-6,
        limit: crate::attitude::TiltLimit { tilt_max: 0.785, v3_min: 0.98, a_max: 0.0 },
    }
}

#[test]
fn the_qp_equals_the_unconstrained_lq_solution_on_a_linear_model() {
    // a linear model x+ = A x + B u (the Euler model linearised at hover); no active constraints
    let m = thesis_model();
    let (_, a, b) = m.rk4(&X::zeros(), &m.hover(), 0.01);
    let n = 15;
    let q = DMatrix::<f64>::from_diagonal(&nalgebra::DVector::from_row_slice(&[150.0, 150.0, 100.0, 19.0, 19.0, 10.0, 1.0, 2.0, 2.0, 2.0, 0.2, 0.2]));
    let qn = &q * 10.0;
    let r = U::from_element(1e-2);
    let (a_pattern, b_pattern) = EulerModel::jacobian_pattern();
    let x0 = X::from_column_slice(&[0.1, -0.2, 0.05, 0.0, 0.1, 0.0, 0.02, -0.01, 0.05, 0.0, 0.0, 0.1]);
    let mut u_qp = Vec::new();
    for solver in [QpSolver::Riccati, QpSolver::Clarabel] {
        let layout = Layout {
            nx: NX,
            a_pattern: a_pattern.clone(),
            b_pattern: b_pattern.clone(),
            horizon: n,
            m: DMatrix::identity(NX, NX),
            w: q.clone(),
            w_terminal: qn.clone(),
            r,
            inputs: (0..NU).map(|k| InputRow { g: U::from_fn(|i, _| if i == k { 1.0 } else { 0.0 }), lo: -1e6, hi: 1e6 }).collect(),
            soft: vec![],
            max_qp_iter: 100,
            qp_time_limit: 0.0,
            qp_tol: 1e-8,
            warm_mu0: super::riccati::Settings::default().mu0,
            solver,
        };
        let mut ocp = Ocp::new(layout).unwrap();
        // deviation coordinates: the model is linear about 0 with zero offset
        for j in 0..n {
            ocp.set_dynamics(j, X::zeros().as_slice(), a.as_slice(), b.as_slice(), X::zeros().as_slice(), U::zeros().as_slice());
        }
        ocp.set_initial_state(x0.as_slice());
        for j in 0..=n {
            ocp.set_target(j, X::zeros().as_slice());
        }
        assert_eq!(ocp.solve(), QpStatus::Solved, "{solver:?}");
        u_qp.push((solver, ocp.u(0)));
    }
    // backward Riccati recursion of the same finite-horizon problem
    let a = DMatrix::from_column_slice(NX, NX, a.as_slice());
    let b = DMatrix::from_column_slice(NX, NU, b.as_slice());
    let rm = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(r.as_slice()));
    let mut p = qn;
    let mut k0 = DMatrix::zeros(NU, NX);
    for _ in 0..n {
        let s = &rm + b.transpose() * &p * &b;
        let k = s.clone().lu().solve(&(b.transpose() * &p * &a)).unwrap();
        p = &q + a.transpose() * &p * (&a - &b * &k);
        k0 = k;
    }
    let u_lq = -(k0 * DMatrix::from_column_slice(NX, 1, x0.as_slice()));
    for (solver, u_qp) in u_qp {
        let err = (0..NU).map(|i| (u_lq[i] - u_qp[i]).abs() / (1e-3 + u_lq[i].abs())).fold(0.0, f64::max);
        assert!(err < 1e-5, "{solver:?}: QP u0 {u_qp:?} vs LQ {u_lq:?} (relative {err})");
    }
}

fn state_at(pos: Vector3<f64>, euler: Vector3<f64>) -> State {
    State { pos, euler, quat: nalgebra::Vector4::new(1.0, 0.0, 0.0, 0.0), ..Default::default() }
}

#[test]
fn an_infeasible_state_constraint_produces_slack_not_a_failure() {
    let mut s = settings(Mode::Rti);
    // phi must stay within +-0.05 rad, but the vehicle is at 0.3 rad: infeasible without slack
    s.state_bounds = vec![(6, -0.05, 0.05)];
    let mut c = Nmpc::new(s).unwrap();
    let tr = Trajectory::new(Shape::Line);
    let cmd = c.command(0.0, &state_at(Vector3::new(1.0, 1.0, 1.0), Vector3::new(0.3, 0.0, 1.0)), &tr);
    assert_eq!(c.stats.solve.status, Status::Solved as u8, "{:?}", c.stats);
    assert!(c.stats.max_slack > 0.1, "slack {}", c.stats.max_slack);
    assert!(cmd.wrench.iter().all(|v| v.is_finite()));
}

#[test]
fn a_failed_qp_falls_back_and_says_so() {
    let mut c = Nmpc::new(settings(Mode::Rti)).unwrap();
    let tr = Trajectory::new(Shape::Line);
    let x = state_at(Vector3::new(1.0, 1.0, 1.0), Vector3::new(0.0, 0.0, std::f64::consts::PI / 3.0));
    c.engine.force_failure = true;
    let cmd = c.command(0.0, &x, &tr);
    assert_eq!(c.stats.solve.status, Status::Hover as u8);
    assert_eq!(cmd.wrench, c.settings.model.hover());
    assert_eq!(c.stats.solve.failures, 1);
    c.advance(0.0, 0.01, &x, &tr);
    c.engine.force_failure = false;
    let _ = c.command(0.01, &x, &tr);
    assert_eq!(c.stats.solve.status, Status::Solved as u8);
    c.advance(0.01, 0.01, &x, &tr);
    c.engine.force_failure = true;
    let cmd = c.command(0.02, &x, &tr);
    assert_eq!(c.stats.solve.status, Status::ShiftedPlan as u8);
    assert_eq!(c.stats.solve.failures, 2);
    assert!(cmd.wrench.iter().all(|v| v.is_finite()));
}

fn timing(label: &str, samples: &mut [f64]) {
    samples.sort_by(f64::total_cmp);
    let p = |q: f64| samples[((samples.len() - 1) as f64 * q).round() as usize] * 1e3;
    println!("{label}: solve median {:.3} ms, p95 {:.3} ms, p99 {:.3} ms, max {:.3} ms", p(0.5), p(0.95), p(0.99), p(1.0));
}

fn closed_loop(mode: Mode, seconds: f64) -> (crate::closed_loop_tests::Trace, Vec<f64>, Nmpc) {
    use crate::closed_loop_tests::{fly, initial_ch3};
    let mut c = Nmpc::new(settings(mode)).unwrap();
    let tr = Trajectory::new(Shape::Helix);
    let trace = fly(&mut c, &tr, &initial_ch3(), seconds, true, &|c: &Nmpc, _, _| {
        [
            c.stats.solve.solve_seconds,
            c.stats.solve.status as f64,
            c.stats.solve.qp_iterations as f64,
            c.stats.solve.sqp_iterations as f64,
            c.stats.max_slack,
            0.0,
        ]
    });
    let times: Vec<f64> = trace.surfaces.iter().map(|s| s[0]).collect();
    (trace, times, c)
}

#[test]
fn nmpc_tracks_the_helix_within_the_rotor_limits() {
    for mode in [Mode::Rti, Mode::Sqp] {
        let (trace, mut times, c) = closed_loop(mode, 20.0);
        let late = crate::closed_loop_tests::worst_after(&trace, 10.0);
        println!("{mode:?}: helix error after 10 s up to {late:.4} m, RMS {:.4} m, failures {}", crate::closed_loop_tests::rms(&trace), c.stats.solve.failures);
        timing(&format!("{mode:?}"), &mut times);
        let qp: f64 = trace.surfaces.iter().map(|s| s[2]).sum::<f64>() / trace.surfaces.len() as f64;
        let sqp: f64 = trace.surfaces.iter().map(|s| s[3]).sum::<f64>() / trace.surfaces.len() as f64;
        println!("{mode:?}: mean QP iterations per step {qp:.1}, SQP iterations {sqp:.2}");
        assert!(late < 0.02, "{mode:?}: error {late}");
        assert_eq!(c.stats.solve.failures, 0);
        // the commands never leave the rotor set
        let v = &c.settings.inputs.vehicle;
        for w in &trace.wrench {
            assert!(v.is_feasible(w), "{mode:?}: command {w:?} outside the rotor set");
        }
    }
}

/// A stored plan whose QP multipliers are not finite and non-negative, or whose cross-check
/// figures are not finite or consistent (a forged FMU state), is refused; the flown one is
/// taken, multipliers, figures and all.
#[test]
fn a_stored_plan_with_bad_multipliers_or_check_figures_is_refused() {
    use crate::controller::Resume;
    let (_, _, flown) = closed_loop(Mode::Rti, 0.2);
    assert!(!flown.engine.plan.multipliers.is_empty(), "the plan keeps its QP's multipliers");
    let mut fresh = Nmpc::new(settings(Mode::Rti)).unwrap();
    fresh.resume(&flown).unwrap();
    assert_eq!(fresh.engine.plan.multipliers, flown.engine.plan.multipliers);
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        let mut forged = flown.clone();
        forged.engine.plan.multipliers[3] = bad;
        let e = Nmpc::new(settings(Mode::Rti)).unwrap().resume(&forged).unwrap_err();
        assert!(e.contains("multipliers"), "{bad}: {e}");
    }
    // the cross-check's figures (qp_check_every): the flown ones are taken, forged ones refused
    let mut c = Nmpc::new(NmpcSettings { qp_check_every: 5, ..settings(Mode::Rti) }).unwrap();
    let helix = Trajectory::new(Shape::Helix);
    crate::closed_loop_tests::fly(&mut c, &helix, &crate::closed_loop_tests::at_rest(Vector3::zeros(), 0.0), 0.2, true, &|_: &Nmpc, _, _| [0.0; 6]);
    assert_eq!(c.engine.check.stats.checked, 5);
    let mut fresh = Nmpc::new(NmpcSettings { qp_check_every: 5, ..settings(Mode::Rti) }).unwrap();
    fresh.resume(&c).unwrap();
    assert_eq!(fresh.engine.check.stats, c.engine.check.stats);
    let forgeries: [fn(&mut super::check::CheckStats); 4] =
        [|s| s.largest = f64::NAN, |s| s.difference = -1.0, |s| s.difference = s.largest + 1.0, |s| s.disagreements = s.checked + 1];
    for forge in forgeries {
        let mut forged = c.clone();
        forge(&mut forged.engine.check.stats);
        let e = Nmpc::new(settings(Mode::Rti)).unwrap().resume(&forged).unwrap_err();
        assert!(e.contains("QP check"), "{e}");
    }
}

#[test]
fn nmpc_runs_are_deterministic() {
    let (a, _, _) = closed_loop(Mode::Rti, 2.0);
    let (b, _, _) = closed_loop(Mode::Rti, 2.0);
    assert_eq!(a.wrench, b.wrench);
}

pub fn psmc_settings(mode: Mode) -> NmpcSettings {
    NmpcSettings {
        cost: Cost::Sliding {
            lambda: [71.0, 71.0, 18.5, 10.0, 10.0, 25.0],
            sigma: [20.0; 6],
            mu: [7.9, 7.9, 0.9, 1.9, 1.9, 6.9],
            eta: [0.05; 6],
            weights: [0.05, 0.05, 18.5, 10.0, 10.0, 11.0],
        },
        r: [1.0, 1e-2, 1e-2, 1e-3],
        ..settings(mode)
    }
}

#[test]
fn psmc_tracks_the_helix_within_the_rotor_limits() {
    use crate::closed_loop_tests::{fly, worst_after};
    let mut c = Nmpc::new(psmc_settings(Mode::Rti)).unwrap();
    let tr = Trajectory::new(Shape::Helix);
    let init = crate::closed_loop_tests::at_rest(Vector3::new(0.5, 0.0, 0.0), 0.0);
    let trace = fly(&mut c, &tr, &init, 20.0, true, &|c: &Nmpc, _, _| c.stats.surface);
    let late = worst_after(&trace, 10.0);
    let mut times: Vec<f64> = vec![c.stats.solve.solve_seconds];
    timing("psmc", &mut times);
    println!("psmc: helix error after 10 s up to {late:.4} m, failures {}", c.stats.solve.failures);
    assert!(late < 0.05, "psmc error {late}");
    let v = &c.settings.inputs.vehicle;
    for w in &trace.wrench {
        assert!(v.is_feasible(w), "psmc: command {w:?} outside the rotor set");
    }
}

/// Counts heap allocations per thread, for the no-allocation test below.
pub(crate) mod counting_allocator {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    thread_local! {
        static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
    }

    pub struct Counting;

    fn count() {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
    }

    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            count();
            unsafe { System.alloc(layout) }
        }
        unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
            count();
            unsafe { System.alloc_zeroed(layout) }
        }
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            count();
            unsafe { System.realloc(ptr, layout, new_size) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    #[global_allocator]
    static GLOBAL: Counting = Counting;

    /// Allocations made by this thread so far.
    pub fn allocations() -> u64 {
        ALLOCATIONS.with(|c| c.get())
    }
}

/// Our per-step path allocates nothing after the first steps. Clarabel's `solve` makes exactly
/// one small allocation per QP (its timer tree re-creates a sub-timer map; clarabel 0.11.1,
/// `Timers::start_as_current`), so a step may allocate once per QP it solves, and no more.
#[test]
fn the_per_step_path_does_not_allocate_after_the_first_step() {
    // the Riccati backend allocates nothing per step; Clarabel (the reference) one small
    // allocation per QP inside its timers
    for solver in [QpSolver::Riccati, QpSolver::Clarabel] {
        for settings in [settings(Mode::Rti), settings(Mode::Sqp), psmc_settings(Mode::Rti)] {
            let label = format!("{solver:?} {:?} {:?}", settings.mode, std::mem::discriminant(&settings.cost));
            let mut c = Nmpc::new(NmpcSettings { qp_solver: solver, ..settings }).unwrap();
            let tr = Trajectory::new(Shape::Helix);
            let mut x = state_at(Vector3::new(0.5, 0.0, 0.0), Vector3::zeros());
            let (mut counted, mut qps) = (0, 0);
            for k in 0..60 {
                let t = k as f64 * 0.01;
                let before = counting_allocator::allocations();
                let cmd = c.command(t, &x, &tr);
                c.advance(t, 0.01, &x, &tr);
                let made = counting_allocator::allocations() - before;
                assert!(cmd.wrench.iter().all(|v| v.is_finite()));
                // move the state along the plan's prediction
                let p = c.stats.predicted;
                x.pos = Vector3::new(p[0], p[1], p[2]);
                x.vel = Vector3::new(p[3], p[4], p[5]);
                x.euler = Vector3::new(p[6], p[7], p[8]);
                x.euler_rates = Vector3::new(p[9], p[10], p[11]);
                if k >= 2 {
                    counted += made;
                    qps += c.stats.solve.sqp_iterations as u64;
                }
            }
            assert_eq!(c.stats.solve.failures, 0, "{label}");
            let allowed = if solver == QpSolver::Riccati { 0 } else { qps };
            assert!(counted <= allowed, "{label}: {counted} allocations in steps 2..60 for {qps} QPs");
            println!("{label}: {counted} allocations in steps 2..60, {qps} QPs");
        }
    }
}
