//! Tests of the quaternion NMPC: the desired attitude, recovery from attitudes near and past
//! the Euler singularity, the thesis' obstacle scenario with and without the mass/inertia
//! variation, tracking the eight without obstacles, rotor limits, fallback, allocation.

use nalgebra::{UnitQuaternion, Vector3};

use super::*;
use crate::closed_loop_tests::{fly_with, Flight, Trace};
use crate::controller::Controller;
use crate::nmpc::Status;
use crate::trajectory::{Shape, Trajectory};
use fmu_plant::plant::Initial;

/// The thesis' setup (§4.4.3): the FMU table's defaults (the one source of them) with the
/// scenario's rotor limit of 600 rad/s.
pub fn default_settings() -> QnmpcSettings {
    let mut v = fmi2_export::Values::from_start(crate::qnmpc_fmu::qnmpc_vars::VARIABLES);
    v.set_real(crate::qnmpc_fmu::qnmpc_vars::W_MAX, THESIS_W_MAX);
    let common = crate::shell::settings(&v).unwrap();
    crate::qnmpc_fmu::settings(&v, &common).unwrap()
}

/// The rotor limit of the thesis' quaternion NMPC scenario (MODEL.md §9, ch4-qnmpc), rad/s.
const THESIS_W_MAX: f64 = 600.0;

fn no_obstacles() -> QnmpcSettings {
    QnmpcSettings { obstacles: vec![], ..default_settings() }
}

fn figures(c: &Qnmpc, _t: f64, _x: &State) -> [f64; 6] {
    let s = &c.stats;
    [
        s.solve.solve_seconds,
        s.rotor_speeds.iter().copied().fold(0.0, f64::max),
        s.rotor_speeds.iter().copied().fold(f64::INFINITY, f64::min),
        s.solve.status as f64,
        s.max_slack,
        s.solve.failures as f64,
    ]
}

fn run(settings: QnmpcSettings, shape: Shape, init: &Initial, seconds: f64, scales: Option<&dyn Fn(f64) -> (f64, f64)>) -> (Trace, Qnmpc) {
    let w_max = settings.inputs.vehicle.limits.max;
    let mut c = Qnmpc::new(settings).unwrap();
    let tr = Trajectory::new(shape);
    let trace = fly_with(&mut c, &tr, init, seconds, &Flight { w_max: Some(w_max), scales }, &figures);
    (trace, c)
}

#[test]
fn the_desired_quaternion_reproduces_thrust_direction_and_heading_exactly() {
    let limit = crate::attitude::TiltLimit { tilt_max: 1.5, v3_min: 0.1, a_max: 0.0 };
    let mut seed = 5u64;
    let mut rnd = || crate::nmpc::integrate::test_random(&mut seed);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        // thrust directions up to 80° of tilt, any heading
        let tilt = 80f64.to_radians() * (rnd() + 0.5);
        let az = std::f64::consts::PI * 2.0 * rnd();
        let a = Vector3::new(tilt.sin() * az.cos(), tilt.sin() * az.sin(), tilt.cos()) * (5.0 + 10.0 * (rnd() + 0.5));
        let psi = std::f64::consts::PI * 2.0 * rnd();
        let (thrust, _, qd) = desired_attitude(a, psi, vehicle::MASS, &limit);
        let axis = qd * Vector3::z();
        worst = worst.max((axis - a.normalize()).amax());
        worst = worst.max((thrust - vehicle::MASS * a.norm()).abs() / thrust);
        // the Z-Y-X heading of q_d is psi (compare on the circle)
        let (_, _, yaw) = qd.euler_angles();
        worst = worst.max(crate::attitude::wrap_pi(yaw - psi).abs());
    }
    assert!(worst < 1e-12, "worst error {worst:e}");
}

fn at_hover_point(angles: Vector3<f64>) -> Initial {
    // the line's setpoint (1, 1, 1) at rest; the heading is the line's pi/3 unless the angles set it
    Initial { position: Vector3::new(1.0, 1.0, 1.0), velocity: Vector3::zeros(), angles, rates: Vector3::zeros() }
}

/// Time after which the tilt stays below `tilt` and time after which the position error stays
/// below `err`.
fn settle_times(tr: &Trace, tilt: f64, err: f64) -> (f64, f64) {
    let last = |bad: &dyn Fn(usize) -> bool| (0..tr.t.len()).rev().find(|&k| bad(k)).map_or(0.0, |k| tr.t[k] + 0.01);
    (last(&|k| tr.tilt[k] >= tilt), last(&|k| tr.error[k] >= err))
}

#[test]
fn recovers_from_attitudes_near_and_past_the_euler_singularity() {
    let psi = std::f64::consts::FRAC_PI_3;
    let deg = std::f64::consts::PI / 180.0;
    for (name, angles) in [
        ("pitch 85°", Vector3::new(0.0, 85.0 * deg, psi)),
        ("pitch 89°", Vector3::new(0.0, 89.0 * deg, psi)),
        ("tilt 120°", Vector3::new(120.0 * deg, 0.0, psi)),
    ] {
        let (tr, c) = run(no_obstacles(), Shape::Line, &at_hover_point(angles), 5.0, None);
        let (t_tilt, t_pos) = settle_times(&tr, 2.0 * deg, 0.01);
        let drop = tr.pos.iter().map(|p| 1.0 - p.z).fold(0.0, f64::max);
        println!("{name}: tilt < 2° from {t_tilt:.2} s, position within 1 cm from {t_pos:.2} s, largest drop {drop:.3} m, failures {}", c.stats.solve.failures);
        assert!(t_tilt <= 1.0, "{name}: tilt above 2° until {t_tilt} s");
        assert!(t_pos <= 3.0, "{name}: position error above 1 cm until {t_pos} s");
        assert_eq!(c.stats.solve.failures, 0, "{name}");
    }
}

/// The ch4-qnmpc scenario of MODEL.md §9 on the plant library: the eight from (0, 0.8, -0.5), the
/// thesis' obstacles; optionally `m~ = m(1 + 0.2 sin(0.5 t) + gamma)`, `J~ = (1 + 0.2 sin(0.5 t)) J`.
fn ch4_qnmpc(gamma: Option<f64>, seconds: f64) -> (Trace, Qnmpc, f64) {
    let init = Initial { position: Vector3::new(0.0, 0.8, -0.5), velocity: Vector3::zeros(), angles: Vector3::zeros(), rates: Vector3::zeros() };
    let scales = move |t: f64| {
        let s = 0.2 * (0.5 * t).sin();
        (1.0 + s + gamma.unwrap_or(0.0), 1.0 + s)
    };
    let settings = default_settings();
    let eps = settings.eps;
    let (tr, c) = run(settings, Shape::Eight, &init, seconds, gamma.is_some().then_some(&scales as &dyn Fn(f64) -> (f64, f64)));
    let clearance = tr.pos.iter().map(|p| c.settings.clearance(p)).fold(f64::INFINITY, f64::min);
    (tr, c, clearance - eps)
}

#[test]
fn avoids_the_thesis_obstacles_with_the_clearance_and_within_the_rotor_limits() {
    for gamma in [None, Some(0.125), Some(-0.125)] {
        let (tr, c, margin) = ch4_qnmpc(gamma, 40.0);
        let w_hi = tr.surfaces.iter().map(|s| s[1]).fold(0.0, f64::max);
        let w_lo = tr.surfaces.iter().map(|s| s[2]).fold(f64::INFINITY, f64::min);
        let mut times: Vec<f64> = tr.surfaces.iter().map(|s| s[0]).collect();
        times.sort_by(f64::total_cmp);
        println!(
            "ch4-qnmpc, gamma {gamma:?}: clearance - eps >= {margin:.4} m, rotor speeds in [{w_lo:.1}, {w_hi:.1}] rad/s, solve median {:.3} ms, failures {}",
            times[times.len() / 2] * 1e3,
            c.stats.solve.failures
        );
        assert!(margin >= 0.0, "gamma {gamma:?}: the clearance dropped {:.4} m below eps", -margin);
        assert!(w_lo >= 0.0 && w_hi <= c.settings.inputs.vehicle.limits.max * (1.0 + 1e-9), "rotor speeds [{w_lo}, {w_hi}]");
        assert_eq!(c.stats.solve.failures, 0);
    }
}

#[test]
fn tracks_the_eight_without_obstacles() {
    let init = Initial {
        position: Vector3::new(0.0, 0.8, 0.0),
        velocity: Vector3::zeros(),
        angles: Vector3::new(0.0, 0.0, std::f64::consts::PI),
        rates: Vector3::zeros(),
    };
    let (tr, c) = run(no_obstacles(), Shape::Eight, &init, 40.0, None);
    let late: Vec<f64> = tr.t.iter().zip(&tr.error).filter(|(t, _)| **t >= 5.0).map(|(_, e)| *e).collect();
    let rms = (late.iter().map(|e| e * e).sum::<f64>() / late.len() as f64).sqrt();
    let worst = late.iter().copied().fold(0.0, f64::max);
    println!("eight without obstacles, after 5 s: RMS {:.2} mm, worst {:.2} mm, failures {}", rms * 1e3, worst * 1e3, c.stats.solve.failures);
    assert!(worst < 0.01, "tracking error up to {worst} m");
}

#[test]
fn a_failed_qp_falls_back_to_hover_thrust_then_to_the_shifted_plan() {
    let mut c = Qnmpc::new(no_obstacles()).unwrap();
    let tr = Trajectory::new(Shape::Line);
    let x = State { pos: Vector3::new(1.0, 1.0, 1.0), quat: nalgebra::Vector4::new(1.0, 0.0, 0.0, 0.0), ..Default::default() };
    c.engine.force_failure = true;
    let cmd = c.command(0.0, &x, &tr);
    assert_eq!(c.stats.solve.status, Status::Hover as u8);
    assert!((cmd.wrench - c.settings.model.hover()).amax() < 1e-12);
    c.advance(0.0, 0.01, &x, &tr);
    c.engine.force_failure = false;
    c.command(0.01, &x, &tr);
    assert_eq!(c.stats.solve.status, Status::Solved as u8);
    c.advance(0.01, 0.01, &x, &tr);
    c.engine.force_failure = true;
    c.command(0.02, &x, &tr);
    assert_eq!((c.stats.solve.status, c.stats.solve.failures), (Status::ShiftedPlan as u8, 2));
    // a degenerate quaternion is a failure too, not a NaN
    c.engine.force_failure = false;
    let bad = State { quat: nalgebra::Vector4::zeros(), ..x };
    let cmd = c.command(0.03, &bad, &tr);
    assert!(cmd.wrench.iter().all(|v| v.is_finite()));
    assert_eq!(c.stats.solve.failures, 3);
}

#[test]
fn bad_settings_are_refused_at_construction() {
    for (what, s) in [
        ("first_stage", QnmpcSettings { first_stage: 0, ..default_settings() }),
        ("obstacle", QnmpcSettings { obstacles: vec![Obstacle { centre: Vector3::new(f64::NAN, 0.0, 0.0), diameter: 0.1 }], ..default_settings() }),
    ] {
        assert!(Qnmpc::new(s).is_err(), "{what} accepted");
    }
    // the vehicle's constants are checked by the shell's common settings
    let mut v = fmi2_export::Values::from_start(crate::qnmpc_fmu::qnmpc_vars::VARIABLES);
    v.set_real(crate::qnmpc_fmu::qnmpc_vars::W_MAX, 0.0);
    assert!(crate::shell::settings(&v).is_err(), "w_max = 0 accepted");
}

#[test]
fn the_per_step_path_allocates_nothing_with_the_riccati_solver() {
    use crate::nmpc::tests::counting_allocator::allocations;
    let mut c = Qnmpc::new(default_settings()).unwrap();
    assert_eq!(c.settings.qp_solver, crate::nmpc::ocp::QpSolver::Riccati);
    let tr = Trajectory::new(Shape::Eight);
    let mut x = State { pos: Vector3::new(0.0, 0.8, -0.5), quat: nalgebra::Vector4::new(1.0, 0.0, 0.0, 0.0), ..Default::default() };
    let (mut counted, mut qps) = (0, 0);
    for k in 0..60 {
        let t = k as f64 * 0.01;
        let before = allocations();
        c.command(t, &x, &tr);
        c.advance(t, 0.01, &x, &tr);
        let made = allocations() - before;
        let p = c.stats.predicted;
        x.pos = Vector3::new(p[0], p[1], p[2]);
        x.vel = Vector3::new(p[3], p[4], p[5]);
        let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(p[6], p[7], p[8], p[9]));
        x.quat = nalgebra::Vector4::new(q.w, q.i, q.j, q.k);
        x.body_rates = Vector3::new(p[10], p[11], p[12]);
        if k >= 2 {
            counted += made;
            qps += c.stats.solve.sqp_iterations as u64;
        }
    }
    assert_eq!(c.stats.solve.failures, 0);
    assert!(qps >= 58 && counted == 0, "{counted} allocations in steps 2..60 for {qps} QPs");
}
