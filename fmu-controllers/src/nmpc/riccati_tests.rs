//! The Riccati interior-point solver against Clarabel: random OCP QPs of our sizes with active
//! input rows and active soft rows, the QPs of closed loops of every predictive controller, an
//! infeasible hard row, slack on an infeasible soft row.

use nalgebra::{DMatrix, Vector3};

use super::check::relative;
use super::euler_model::{EulerModel, NX, U, X};
use super::ocp::{InputRow, Layout, Ocp, QpSolver, QpStatus, SoftRow};
use super::tests::{psmc_settings, settings, thesis_model};
use super::*;
use crate::closed_loop_tests::{at_rest, fly};
use crate::controller::{Controller, InputLimits, InputSet};
use crate::trajectory::{Shape, Trajectory};

/// A small deterministic generator (xorshift) for the random problems.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// One random problem: the Euler model linearised along a random plan, the rotor set's rows,
/// soft bounds on roll and pitch that the start violates, a PSMC-like terminal band on a
/// dense row, and a one-sided (obstacle-like) row.
fn random_problem(rng: &mut Rng, solver: QpSolver) -> Ocp {
    random_problem_with(rng, solver, 0.0)
}

/// [`random_problem`] with a time budget per QP (`qp_time_limit`, s).
fn random_problem_with(rng: &mut Rng, solver: QpSolver, qp_time_limit: f64) -> Ocp {
    let m = thesis_model();
    let n = 20;
    let (a_pattern, b_pattern) = EulerModel::jacobian_pattern();
    let limits = InputLimits { set: InputSet::RotorSet, vehicle: vehicle::Vehicle::default() };
    let q = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[150.0, 150.0, 100.0, 19.0, 19.0, 10.0, 1.0, 2.0, 2.0, 2.0, 0.2, 0.2]));
    let band: Vec<f64> = (0..NX)
        .map(|i| {
            if i == 0 {
                20.0
            } else if i == 3 {
                1.0
            } else {
                0.0
            }
        })
        .collect();
    let obstacle: Vec<f64> = (0..NX).map(|i| if i < 3 { [0.6, 0.0, 0.8][i] } else { 0.0 }).collect();
    let layout = Layout {
        nx: NX,
        a_pattern,
        b_pattern,
        horizon: n,
        m: DMatrix::identity(NX, NX),
        w: q.clone(),
        w_terminal: &q * 10.0,
        r: U::from_element(1e-4),
        inputs: input_rows(&limits),
        soft: vec![
            SoftRow::state(NX, 6, 1e3, 1e4),
            SoftRow::state(NX, 7, 1e3, 1e4),
            SoftRow { c: band, terminal_only: true, lower_only: false, l1: 1e3, l2: 0.0 },
            SoftRow { c: obstacle, terminal_only: false, lower_only: true, l1: 1e4, l2: 5e3 },
        ],
        max_qp_iter: 100,
        qp_time_limit,
        // at 1e-9 one case ended 9e-6 (relative) from Clarabel's solution: its trial step
        // met the tolerance where the 0.99 steps had stopped a hundred times past it; at 1e-10
        // and 1e-11 the largest difference is 9.8e-7 both (Clarabel's own, at 1e-12)
        qp_tol: 1e-10,
        warm_mu0: super::riccati::Settings::default().mu0,
        solver,
    };
    let mut ocp = Ocp::new(layout).unwrap();
    let mut x = X::from_fn(|i, _| match i {
        0..=2 => rng.uniform(-1.0, 1.0),
        3..=5 => rng.uniform(-0.5, 0.5),
        6 | 7 => rng.uniform(-0.4, 0.4),
        8 => rng.uniform(-3.0, 3.0),
        _ => rng.uniform(-0.5, 0.5),
    });
    ocp.set_initial_state(x.as_slice());
    for j in 0..n {
        let u = m.hover() + U::new(rng.uniform(-1.0, 1.0), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.005, 0.005));
        let (f, a, b) = m.rk4(&x, &u, 0.01);
        ocp.set_dynamics(j, f.as_slice(), a.as_slice(), b.as_slice(), x.as_slice(), u.as_slice());
        ocp.set_input_reference(j, &m.hover());
        x = f;
    }
    // targets far enough away that the rotor rows bind
    for j in 0..=n {
        let y = X::from_fn(|i, _| if i < 3 { rng.uniform(-2.0, 2.0) } else { 0.0 });
        ocp.set_target(j, y.as_slice());
    }
    let (lo, hi) = (rng.uniform(0.0, 0.1), rng.uniform(0.1, 0.3));
    ocp.set_soft_bounds(|stage, k| match k {
        0 | 1 => (-lo, lo),
        2 => (-hi, hi),
        _ => (0.2 + 0.01 * stage as f64, f64::INFINITY),
    });
    ocp
}

#[test]
fn random_ocp_qps_equal_clarabel_with_active_rows() {
    let mut rng = Rng(0x5eed_2026_1215);
    let (mut worst, mut iterations, mut active_inputs, mut slack) = (0.0f64, Vec::new(), 0, 0.0f64);
    for case in 0..40 {
        let mut ocp = random_problem(&mut rng, QpSolver::Riccati);
        let status = ocp.solve();
        let (ref_status, reference) = ocp.clarabel_reference(1e-12);
        assert_eq!(ref_status, QpStatus::Solved, "case {case}: Clarabel");
        assert_eq!(status, QpStatus::Solved, "case {case}: Riccati after {} iterations", ocp.iterations);
        let e = relative(&ocp.z, &reference);
        worst = worst.max(e);
        iterations.push(ocp.iterations);
        slack = slack.max(ocp.max_slack());
        // count binding rotor rows on the first stage: the problems must exercise them
        let w2 = vehicle::Rotors::default().allocate(&ocp.u(0));
        active_inputs += w2.iter().filter(|w| **w < 1.0 || **w > vehicle::ROTOR_MAX * vehicle::ROTOR_MAX - 1.0).count();
        assert!(e < 1e-6, "case {case}: relative difference {e:.2e}");
    }
    iterations.sort();
    println!(
        "40 random QPs: largest relative difference {worst:.2e}, iterations {:?}, binding rotor rows on stage 0: {active_inputs}, largest slack {slack:.3}",
        (iterations[0], iterations[20], iterations[39])
    );
    assert!(active_inputs > 10, "the random problems hardly bind the rotor rows ({active_inputs})");
    assert!(slack > 1e-3, "no soft row was active");
}

/// A time budget ends a solve with its own status, `MaxTime`, with either solver: 1 ns runs out
/// before the first iteration of a random problem (15-24 iterations from its start), which
/// without a budget solves; a controller whose QP ran out of time falls back and counts the
/// failure.
#[test]
fn a_time_budget_ends_the_solve_with_its_own_status() {
    for solver in [QpSolver::Riccati, QpSolver::Clarabel] {
        let mut timed = random_problem_with(&mut Rng(11), solver, 1e-9);
        assert_eq!(timed.solve(), QpStatus::MaxTime, "{solver:?}");
        let mut free = random_problem_with(&mut Rng(11), solver, 0.0);
        assert_eq!(free.solve(), QpStatus::Solved, "{solver:?}");
    }
    let mut c = Nmpc::new(NmpcSettings { qp_time_limit: 1e-9, ..settings(Mode::Rti) }).unwrap();
    fly(&mut c, &Trajectory::new(Shape::Helix), &at_rest(Vector3::new(0.5, 0.0, 0.0), 0.0), 0.1, true, &|_: &Nmpc, _, _| [0.0; 6]);
    assert_eq!(c.stats.solve.qp_status, QpStatus::MaxTime as u8);
    assert!(c.stats.solve.failures >= 10, "{} failed solves in 0.1 s", c.stats.solve.failures);
}

#[test]
fn an_infeasible_hard_row_is_infeasible_and_soft_rows_give_slack() {
    let mut rng = Rng(7);
    for solver in [QpSolver::Riccati, QpSolver::Clarabel] {
        let mut ocp = random_problem(&mut rng, solver);
        // every soft row violated at the start: slack, not failure
        ocp.set_soft_bounds(|_, k| if k == 3 { (50.0, f64::INFINITY) } else { (10.0, 10.5) });
        assert_eq!(ocp.solve(), QpStatus::Solved, "{solver:?}");
        assert!(ocp.max_slack() > 1.0, "{solver:?}: slack {}", ocp.max_slack());
        // a hard row with lo > hi
        let mut layout = ocp.layout.clone();
        layout.inputs[0] = InputRow { g: layout.inputs[0].g, lo: 1.0, hi: 0.5 };
        let mut bad = Ocp::new(layout).unwrap();
        let x0 = X::zeros();
        bad.set_initial_state(x0.as_slice());
        let m = thesis_model();
        for j in 0..20 {
            let (f, a, b) = m.rk4(&x0, &m.hover(), 0.01);
            bad.set_dynamics(j, f.as_slice(), a.as_slice(), b.as_slice(), x0.as_slice(), m.hover().as_slice());
        }
        assert_eq!(bad.solve(), QpStatus::Infeasible, "{solver:?}");
    }
}

/// Fly `c` and compare every step's QP with Clarabel's solution of the same data.
///
/// - As flown (ours at `qp_tol` = 1e-8, Clarabel at 1e-12; every one of our solves must
///   succeed): the objective to 1e-8 relative and the input the controller applies (`u_0`) to
///   1e-3 relative. Not the whole plan to 1e-6: these QPs are flat in some inputs (the thrust
///   of the last stages moves the objective by 1e-12 relative for 2e-4 N), and our stopping
///   rule measures the stationarity against the gradient's size (about 1e5 here).
/// - The same QP solved again, ours at `tight` and Clarabel at 1e-14, each at a looser
///   tolerance (ten, a hundred or a thousand times; Clarabel 1e-13, 1e-12) where it does not
///   end solved there (at most a tenth of the QPs; [`check::tight_plans`]): the whole plan agrees to 1e-6 relative on every QP,
///   and on the median one to 1e-8. The flat inputs need the tight tolerance: at 1e-12 the
///   barrier's remaining pull on them left 5 of the NMPC's 201 plans and 7 of the quaternion
///   NMPC's up to 3.4e-6 away (and Clarabel's own solutions at 1e-12 and 1e-14 differ by up to
///   3.1e-5), at 1e-13 none beyond 4.8e-7.
fn cross_check<C: Controller, const N: usize>(
    label: &str,
    c: &mut C,
    engine: impl Fn(&C) -> (&Engine<N>, u8),
    tr: &Trajectory,
    init: &fmu_plant::plant::Initial,
    seconds: f64,
    tight: f64,
) {
    use std::cell::RefCell;
    // (worst u0, worst objective, worst whole plan, QPs)
    let worst = RefCell::new((0.0f64, 0.0f64, 0.0f64, 0usize));
    // per QP at the tight tolerances: the whole plan's difference; QPs where either solver
    // needed a looser tolerance
    let plans = RefCell::new((Vec::new(), 0usize));
    fly(c, tr, init, seconds, true, &|c: &C, _, _| {
        let (e, qp_status) = engine(c);
        assert!(qp_status <= QpStatus::Inaccurate as u8, "{label}: a QP ended with status {qp_status}");
        if let Some(ocp) = e.last_ocp() {
            let (status, reference) = ocp.clarabel_reference(1e-12);
            assert_eq!(status, QpStatus::Solved, "{label}: Clarabel on the step's QP");
            let n = ocp.layout.horizon;
            let u_col = (n + 1) * ocp.layout.nx;
            let e_u = relative(&ocp.z[u_col..u_col + 4], &reference[u_col..u_col + 4]);
            let (f1, _) = ocp.evaluate_point(&ocp.z);
            let (f2, _) = ocp.evaluate_point(&reference);
            let e_f = (f1 - f2).abs() / f2.abs().max(1.0);
            let mut w = worst.borrow_mut();
            *w = (w.0.max(e_u), w.1.max(e_f), w.2.max(relative(&ocp.z, &reference)), w.3 + 1);

            // both solvers at the tightest tolerance at which each ends solved ([`check::tight_plans`]):
            // both work at double precision's edge here, where some QPs end almost solved or at
            // the iteration limit (counted: at most a tenth may need the looser ones)
            let tight_plans = check::tight_plans(ocp, tight).unwrap_or_else(|e| panic!("{label}: {e}"));
            let mut p = plans.borrow_mut();
            p.0.push(tight_plans.difference);
            p.1 += usize::from(tight_plans.ours_tol > tight || tight_plans.clarabel_tol > 1e-14);
        }
        [0.0; 6]
    });
    let (e_u, e_f, e_all, count) = *worst.borrow();
    println!("{label}: {count} QPs, largest relative difference to Clarabel: u0 {e_u:.2e}, objective {e_f:.2e}, whole plan {e_all:.2e}");
    assert!(count > 10 && e_u < 1e-3 && e_f < 1e-8, "{label}: {count} QPs, u0 {e_u:.2e}, objective {e_f:.2e}");
    let (mut d, looser) = plans.into_inner();
    d.sort_by(f64::total_cmp);
    let within = d.iter().filter(|v| **v <= 1e-6).count();
    let (median, largest) = (d[d.len() / 2], d[d.len() - 1]);
    println!(
        "{label} at {tight:e} (Clarabel at 1e-14 to 1e-12): whole plan median {median:.1e}, largest {largest:.1e}, within 1e-6 on {within} of {}, at a looser tolerance {looser}",
        d.len()
    );
    assert!(
        median <= 1e-8 && largest <= 1e-6 && 10 * looser <= d.len(),
        "{label} at {tight:e}: median {median:.1e}, within 1e-6 on {within} of {}, largest {largest:.1e}, at a looser tolerance {looser}",
        d.len()
    );
}

/// [`cross_check`] on five closed loops of 201 QPs: NMPC and PSMC on the helix from 0.5 m off
/// and on the line from rest, the quaternion NMPC flying the figure eight past its obstacles.
/// Measured, the whole plans at the tight tolerances: largest differences 3.0e-7 (NMPC helix),
/// 1.1e-7 (NMPC line), 5.1e-8 and 3.8e-8 (PSMC), 2.6e-7 (quaternion NMPC); the looser
/// tolerances were needed on 14 and 20 of PSMC's QPs (20 is the limit; the count moves by a
/// few with any change of round-off: 17 and 17 before the solver's reciprocal pivots), 1 and
/// 5 of the NMPC's, 1 of the quaternion NMPC's.
#[test]
fn the_qps_of_every_predictive_controller_equal_clarabel() {
    let helix = Trajectory::new(Shape::Helix);
    let start = at_rest(Vector3::new(0.5, 0.0, 0.0), 0.0);
    // the tight tolerances: small enough for the flat inputs, not below what each solves (PSMC's
    // dual residual has a round-off floor near 1e-11 relative with its weights up to 71²: at
    // 1e-11, 16 of 201 QPs end solved only at 1e-10; at 1e-12, 37 do not end solved)
    let mut nmpc = Nmpc::new(NmpcSettings { qp_tol: 1e-8, ..settings(Mode::Rti) }).unwrap();
    cross_check("nmpc helix", &mut nmpc, |c: &Nmpc| (&c.engine, c.stats.solve.qp_status), &helix, &start, 2.0, 1e-13);
    let mut psmc = Nmpc::new(NmpcSettings { qp_tol: 1e-8, ..psmc_settings(Mode::Rti) }).unwrap();
    cross_check("psmc helix", &mut psmc, |c: &Nmpc| (&c.engine, c.stats.solve.qp_status), &helix, &start, 2.0, 1e-11);
    let mut q = qnmpc::Qnmpc::new(qnmpc::QnmpcSettings { qp_tol: 1e-8, ..qnmpc::tests::default_settings() }).unwrap();
    let eight = Trajectory::new(Shape::Eight);
    let init = eight_start();
    cross_check("qnmpc obstacles", &mut q, |c: &qnmpc::Qnmpc| (&c.engine, c.stats.solve.qp_status), &eight, &init, 2.0, 1e-13);
    // the line from rest (ch3-compare-line, the chapter-4 lines)
    let line = Trajectory::new(Shape::Line);
    let rest = at_rest(Vector3::zeros(), 0.0);
    let mut nmpc = Nmpc::new(NmpcSettings { qp_tol: 1e-8, ..settings(Mode::Rti) }).unwrap();
    cross_check("nmpc line", &mut nmpc, |c: &Nmpc| (&c.engine, c.stats.solve.qp_status), &line, &rest, 2.0, 1e-13);
    let mut psmc = Nmpc::new(NmpcSettings { qp_tol: 1e-8, ..psmc_settings(Mode::Rti) }).unwrap();
    cross_check("psmc line", &mut psmc, |c: &Nmpc| (&c.engine, c.stats.solve.qp_status), &line, &rest, 2.0, 1e-11);
}

/// The run-time cross-check (`qp_check_every`, [`check`]): on schedule, on the QPs the flight
/// solved, without touching the flight; a failure of ours where Clarabel solves is a
/// disagreement; it needs our solver.
#[test]
fn the_cross_check_compares_every_kth_qp_without_touching_the_flight() {
    let helix = Trajectory::new(Shape::Helix);
    let start = at_rest(Vector3::new(0.5, 0.0, 0.0), 0.0);
    let commands = |every: u32| {
        let mut c = Nmpc::new(NmpcSettings { qp_check_every: every, ..settings(Mode::Rti) }).unwrap();
        let trace = fly(&mut c, &helix, &start, 1.0, true, &|_: &Nmpc, _, _| [0.0; 6]);
        (trace.wrench, c.engine.check.stats)
    };
    let (flown, none) = commands(0);
    let (checked, stats) = commands(10);
    assert_eq!(none, check::CheckStats::default());
    assert_eq!(flown, checked, "the check changed the flight");
    // 101 steps, each solving a QP: steps 1, 11, ..., 101
    assert_eq!((stats.checked, stats.disagreements), (11, 0), "{stats:?}");
    assert!(stats.largest > 0.0 && stats.largest <= check::PLAN_TOLERANCE && stats.difference <= stats.largest, "{stats:?}");

    let mut ocp = random_problem(&mut Rng(5), QpSolver::Riccati);
    assert_eq!(ocp.solve(), QpStatus::Solved);
    let solved = check::check(&ocp, QpStatus::Solved);
    assert!(solved.agrees(QpStatus::Solved), "{solved:?}");
    let failed = check::check(&ocp, QpStatus::NumericalError);
    assert_eq!((failed.clarabel, failed.plans.is_none()), (QpStatus::Solved, true));
    assert!(!failed.agrees(QpStatus::NumericalError));

    // the judge: the KKT point of the solution's active set is the solution (here the
    // solution to 1e-10); of a wrong active set (rows up to 1e-4, 1e-3, 1e-2 away counted
    // active: measured, violations of 2.8e-3 to 23 and multipliers of the wrong sign) it is not
    ocp.set_tolerance(1e-10);
    assert_eq!(ocp.solve(), QpStatus::Solved);
    let exact = ocp.active_set_point(&ocp.z, 1e-8).unwrap();
    assert!(
        exact.violation <= check::CERTIFICATE_TOLERANCE && exact.negative_multiplier <= check::CERTIFICATE_TOLERANCE,
        "{:.1e} {:.1e}",
        exact.violation,
        exact.negative_multiplier
    );
    assert!(relative(&ocp.z, &exact.z) <= check::PLAN_TOLERANCE, "{:.1e}", relative(&ocp.z, &exact.z));
    let wrong: Vec<_> = [1e-4, 1e-3, 1e-2].into_iter().filter_map(|active| ocp.active_set_point(&ocp.z, active)).collect();
    assert_eq!(wrong.len(), 3);
    for p in wrong {
        assert!(p.violation > 1e-6 || p.negative_multiplier > 1e-6, "{:.1e} {:.1e}", p.violation, p.negative_multiplier);
    }
    // a plan far from Clarabel's is overruled only when ours is the verified solution
    let off = check::Verdict {
        clarabel: QpStatus::Solved,
        plans: Some(Ok(check::TightPlans { difference: 1e-5, ours_tol: 1e-14, clarabel_tol: 1e-13 })),
        certified: Some(1e-10),
    };
    assert_eq!(off.finding(QpStatus::Solved), check::Finding::Overruled);
    assert_eq!(check::Verdict { certified: Some(1e-5), ..off.clone() }.finding(QpStatus::Solved), check::Finding::Disagree);
    assert_eq!(check::Verdict { certified: None, ..off }.finding(QpStatus::Solved), check::Finding::Disagree);

    let err = Nmpc::new(NmpcSettings { qp_check_every: 1, qp_solver: QpSolver::Clarabel, ..settings(Mode::Rti) }).unwrap_err();
    assert!(err.contains("qp_solver = 0"), "{err}");
}

/// NMPC and PSMC (the RTI test settings) flying the helix from 0.5 m off, at rest, for
/// `seconds`: what `each` takes of every step.
fn on_the_helix<T>(seconds: f64, each: impl Fn(&str, &Nmpc) -> Option<T>) -> [(&'static str, Vec<T>); 2] {
    let helix = Trajectory::new(Shape::Helix);
    let start = at_rest(Vector3::new(0.5, 0.0, 0.0), 0.0);
    [("nmpc", settings(Mode::Rti)), ("psmc", psmc_settings(Mode::Rti))].map(|(label, s)| {
        let mut c = Nmpc::new(s).unwrap();
        let out = std::cell::RefCell::new(Vec::new());
        fly(&mut c, &helix, &start, seconds, true, &|c: &Nmpc, _, _| {
            out.borrow_mut().extend(each(label, c));
            [0.0; 6]
        });
        (label, out.into_inner())
    })
}

/// The quaternion NMPC's start on the figure eight (ch4-qnmpc): at rest at (0, 0.8, -0.5),
/// below the first obstacle.
fn eight_start() -> fmu_plant::plant::Initial {
    fmu_plant::plant::Initial { position: Vector3::new(0.0, 0.8, -0.5), velocity: Vector3::zeros(), angles: Vector3::zeros(), rates: Vector3::zeros() }
}

/// The QPs of `seconds` of three closed loops: NMPC and PSMC on the helix ([`on_the_helix`]),
/// the quaternion NMPC flying the figure eight past its obstacles from 0.8 m off.
fn closed_loop_qps(seconds: f64) -> Vec<(&'static str, Vec<Ocp>)> {
    let mut flights: Vec<(&str, Vec<Ocp>)> = on_the_helix(seconds, |_, c| c.engine.last_ocp().cloned()).into_iter().collect();
    let mut q = qnmpc::Qnmpc::new(qnmpc::tests::default_settings()).unwrap();
    let eight = Trajectory::new(Shape::Eight);
    let init = eight_start();
    let qps = std::cell::RefCell::new(Vec::new());
    fly(&mut q, &eight, &init, seconds, true, &|c: &qnmpc::Qnmpc, _, _| {
        qps.borrow_mut().extend(c.engine.last_ocp().cloned());
        [0.0; 6]
    });
    flights.push(("qnmpc", qps.into_inner()));
    flights
}

/// The QP solve and the RK4 step compiled for AVX2 (what runs on a CPU that has it) give the
/// x86-64 baseline's result bit for bit: every entry of the end point, the multipliers, the
/// residuals and the iteration count on the closed-loop QPs of all three controllers, and the
/// step and its Jacobians at random points of both prediction models. On a CPU without AVX2
/// only the baseline runs and there is nothing to compare.
#[test]
#[cfg(target_arch = "x86_64")]
fn the_avx2_versions_are_the_baseline_bit_for_bit() {
    if !std::arch::is_x86_feature_detected!("avx2") {
        eprintln!("this CPU has no AVX2: only the baseline versions run here");
        return;
    }
    for (label, qps) in closed_loop_qps(2.0) {
        let mut iterations = 0;
        for (k, q) in qps.iter().enumerate() {
            let [base, avx2] = q.riccati_versions().expect("the Riccati backend");
            assert_eq!(base, avx2, "{label} QP {k}");
            iterations += base.1;
        }
        println!("{label}: {} QPs, {iterations} iterations, bit for bit", qps.len());
        assert!(qps.len() == 201 && iterations > 400, "{label}: {} QPs, {iterations} iterations", qps.len());
    }
    fn same_step<const N: usize, M: integrate::Dynamics<N>>(m: &M, x: &nalgebra::SVector<f64, N>, u: &U) {
        // SAFETY: this CPU has AVX2 (checked above)
        let (a, b) = (integrate::rk4_baseline(m, x, u, 0.01), unsafe { integrate::rk4_avx2(m, x, u, 0.01) });
        let bits = |s: &integrate::Step<N>| s.0.iter().chain(s.1.iter()).chain(s.2.iter()).map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
    }
    let (euler, quat) = (thesis_model(), qnmpc::tests::default_settings().model);
    let mut seed = 11u64;
    for _ in 0..100 {
        let u = U::from_fn(|i, _| if i == 0 { 5.0 } else { 0.0 } + integrate::test_random(&mut seed));
        same_step(&euler, &X::from_fn(|_, _| 2.0 * integrate::test_random(&mut seed)), &u);
        let mut xq = quat_model::Xq::from_fn(|_, _| 2.0 * integrate::test_random(&mut seed));
        let q = xq.fixed_rows::<4>(quat_model::ix::QUATERNION).normalize();
        xq.fixed_rows_mut::<4>(quat_model::ix::QUATERNION).copy_from(&q);
        same_step(&quat, &xq, &u);
    }
}

/// The warm start (the linearisation point's inputs, centred on a small complementarity) with
/// the trial step and the previous multipliers: on the steady part of a closed loop most QPs end
/// in 1 iteration (measured: median 1 and p90 4 for NMPC and PSMC), where the cold start needed about 8
/// (mean 7.8 on this flight), and a QP whose warm start is poor (the transient from the offset
/// start) restarts and still solves.
#[test]
fn the_warm_start_solves_steady_qps_in_few_iterations() {
    let flights = on_the_helix(4.0, |label, c| {
        assert!(c.stats.solve.qp_status <= QpStatus::Inaccurate as u8, "{label}: a QP failed");
        Some(c.stats.solve.qp_iterations)
    });
    for (label, mut it) in flights {
        let transient: u32 = it[..50].iter().copied().max().unwrap();
        let mut steady = it.split_off(100);
        steady.sort();
        let median = steady[steady.len() / 2];
        let p90 = steady[steady.len() * 9 / 10];
        println!("{label}: QP iterations, steady median {median}, p90 {p90}, transient at most {transient}");
        assert!(median <= 1 && p90 <= 6, "{label}: steady median {median}, p90 {p90}");
    }
}

/// The trial step (to the fraction `1 - 1e-8` of the boundary, kept when it ends the solve)
/// changes nothing but where the iteration stops: on the QPs of a closed loop every solve with
/// it takes at most as many iterations as without, and on the steady part (after 3 s) fewer
/// (measured: NMPC 201 against 402 iterations for 201 QPs, PSMC 201 against 433); both
/// solutions meet the tolerance and agree to 1e-3 relative (measured 3.2e-4 and 1.1e-5: the
/// QPs are flat, see `cross_check`).
#[test]
fn the_trial_step_only_ends_the_iteration_earlier() {
    for (label, qps) in on_the_helix(5.0, |_, c| c.engine.last_ocp().cloned()) {
        // (all QPs, the steady part after 3 s): iterations with the trial step and without
        let (mut with, mut without, mut worst) = ([0u32; 2], [0u32; 2], 0.0f64);
        for (k, q) in qps.into_iter().enumerate() {
            let mut a = q.clone();
            let mut b = q;
            b.set_trial_step(false);
            assert_eq!((a.solve(), b.solve()), (QpStatus::Solved, QpStatus::Solved), "{label} QP {k}");
            assert!(a.iterations <= b.iterations, "{label} QP {k}: {} iterations with the trial step, {} without", a.iterations, b.iterations);
            for part in [0, 1].into_iter().filter(|&p| p == 0 || k >= 300) {
                with[part] += a.iterations;
                without[part] += b.iterations;
            }
            worst = worst.max(relative(&a.z, &b.z));
        }
        println!(
            "{label}: iterations with the trial step / without: {} / {} in all, {} / {} after 3 s; solutions within {worst:.1e}",
            with[0], without[0], with[1], without[1]
        );
        assert!(f64::from(with[1]) < 0.9 * f64::from(without[1]), "{label}: after 3 s {} iterations with the trial step, {} without", with[1], without[1]);
        assert!(worst < 1e-3, "{label}: the solutions differ by {worst:.1e}");
    }
}

/// The previous solve's multipliers (the plan keeps them, shifted with it) as the warm start's:
/// on the QPs of a closed loop from an offset start and of the quaternion NMPC passing its
/// obstacles, the solves with them take fewer iterations than the same QPs without (measured:
/// NMPC 1166 against 1245 over 401 QPs, PSMC 1562 against 2225, quaternion NMPC 1576 against
/// 1959), and both solutions meet the tolerance and agree to 1e-3 relative (the QPs are flat,
/// see `cross_check`). Priors that do not fit the layout are ignored.
#[test]
fn the_previous_multipliers_shorten_the_transients() {
    for (label, qps) in closed_loop_qps(4.0) {
        // priors that do not fit (the wrong length, a negative or NaN entry) are no prior
        let mut none = qps[10].clone();
        none.set_prior_multipliers(&[], false);
        none.solve();
        let sides = none.multipliers().len();
        for bad in [vec![1.0; 3], vec![-1.0; sides], vec![f64::NAN; sides]] {
            let mut q = qps[10].clone();
            q.set_prior_multipliers(&bad, true);
            q.solve();
            assert!(q.z == none.z && q.iterations == none.iterations, "{label}: a prior of {} entries was used", bad.len());
        }
        let (mut with, mut without, mut worst) = (0u32, 0u32, 0.0f64);
        for (k, q) in qps.into_iter().enumerate() {
            // each QP as flown carries the prior its plan gave it; the same without a prior
            let mut a = q.clone();
            let mut b = q;
            b.set_prior_multipliers(&[], false);
            assert_eq!((a.solve(), b.solve()), (QpStatus::Solved, QpStatus::Solved), "{label} QP {k}");
            with += a.iterations;
            without += b.iterations;
            let n = a.layout.horizon;
            let u_col = (n + 1) * a.layout.nx;
            worst = worst.max(relative(&a.z[u_col..u_col + 4], &b.z[u_col..u_col + 4]));
        }
        println!("{label}: QP iterations with the previous multipliers / without: {with} / {without}; u0 within {worst:.1e}");
        assert!(f64::from(with) < 0.95 * f64::from(without), "{label}: {with} iterations with the previous multipliers, {without} without");
        assert!(worst < 1e-3, "{label}: u0 differs by {worst:.1e}");
    }
}

/// Settings out of their ranges are an error at construction, naming the settings; the
/// defaults and the edges of the ranges are accepted.
#[test]
fn settings_out_of_range_are_refused_at_construction() {
    use super::riccati::{Riccati, Settings};
    let d = Settings::default();
    let build = |s: Settings| Riccati::<12>::new(2, Vec::new(), vec![Vec::new(); 3], s);
    for ok in [d, Settings { restart_mu: 1.0, ..d }, Settings { restart_mu: f64::INFINITY, ..d }, Settings { restart_step: 0.0, ..d }] {
        assert!(build(ok).is_ok(), "{ok:?}");
    }
    let bad = [
        Settings { max_iter: 0, ..d },
        Settings { tol: 0.0, ..d },
        Settings { tol_inaccurate: 0.5 * d.tol, ..d },
        Settings { mu0: f64::NAN, ..d },
        Settings { mu0_retry: -1.0, ..d },
        Settings { restart_step: 1.5, ..d },
        Settings { restart_mu: 0.5, ..d },
        Settings { restart_mu: f64::NAN, ..d },
        Settings { mu_ratio: 0.0, ..d },
        Settings { time_limit: 0.0, ..d },
    ];
    for s in bad {
        let e = build(s).expect_err("out of range");
        assert!(e.starts_with("QP settings: need") && e.contains("restart_mu >= 1"), "{e}");
    }
}

/// A warm start whose complementarity is already above `restart_mu` = 10 times `mu0` (a soft
/// row the shifted plan violates, its multiplier near the penalty) is dropped before its first
/// iteration, for the second warm start it would reach after a short predictor step: on the
/// QPs of 12 s of three closed loops both ways solve, with fewer iterations in all for PSMC and
/// the quaternion NMPC (measured: PSMC 2239 against 2362, the quaternion NMPC 4348 against
/// 4572; the tracking NMPC's starts are centred: 1966 both ways), and the first inputs agree to
/// 1e-3 relative (measured 6.2e-4; the QPs are flat, see `cross_check`).
#[test]
fn an_off_centre_warm_start_is_dropped_at_once() {
    for (label, qps) in closed_loop_qps(12.0) {
        let (mut with, mut without, mut worst) = (0u32, 0u32, 0.0f64);
        for (k, q) in qps.into_iter().enumerate() {
            let mut a = q.clone();
            let mut b = q;
            b.set_restart_mu(f64::INFINITY);
            assert_eq!((a.solve(), b.solve()), (QpStatus::Solved, QpStatus::Solved), "{label} QP {k}");
            with += a.iterations;
            without += b.iterations;
            let u_col = (a.layout.horizon + 1) * a.layout.nx;
            worst = worst.max(relative(&a.z[u_col..u_col + 4], &b.z[u_col..u_col + 4]));
        }
        println!("{label}: QP iterations dropping off-centre warm starts at once / not: {with} / {without}; u0 within {worst:.1e}");
        if label == "nmpc" {
            assert!(with <= without, "{label}: {with} iterations, {without} without");
        } else {
            assert!(f64::from(with) < 0.97 * f64::from(without), "{label}: {with} iterations, {without} without");
        }
        assert!(worst < 1e-3, "{label}: u0 differs by {worst:.1e}");
    }
}

/// A Jacobian entry outside the declared pattern would be dropped by either backend: the
/// solve refuses the data instead (`InvalidData`), and the next data within the pattern solve.
#[test]
fn a_jacobian_outside_its_pattern_is_invalid_data() {
    let mut rng = Rng(11);
    let m = thesis_model();
    let (a_pattern, _) = EulerModel::jacobian_pattern();
    let (r, c) = (0..NX).flat_map(|r| (0..NX).map(move |c| (r, c))).find(|&(r, c)| !a_pattern[(r, c)]).unwrap();
    for solver in [QpSolver::Riccati, QpSolver::Clarabel] {
        let mut ocp = random_problem(&mut rng, solver);
        let x = X::zeros();
        let (f, mut a, b) = m.rk4(&x, &m.hover(), 0.01);
        a[(r, c)] = 0.5;
        ocp.set_dynamics(3, f.as_slice(), a.as_slice(), b.as_slice(), x.as_slice(), m.hover().as_slice());
        assert_eq!(ocp.solve(), QpStatus::InvalidData, "{solver:?}: A[{r},{c}] outside the pattern");
        a[(r, c)] = 0.0;
        ocp.set_dynamics(3, f.as_slice(), a.as_slice(), b.as_slice(), x.as_slice(), m.hover().as_slice());
        assert_eq!(ocp.solve(), QpStatus::Solved, "{solver:?}");
    }
}
