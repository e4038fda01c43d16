//! Physics acceptance tests (tolerances stated in each assertion).

use nalgebra::{Vector3, Vector4};

use crate::dynamics::{ground_effect, Loads, RigidState};
use crate::params::{hover_speed, Body, Rotors};
use crate::plant::{Initial, Integrator, Plant, State};
use vehicle::net_rotor_speed;

const H: f64 = 0.01;

fn nominal_loads(body: &Body) -> Loads {
    Loads { mass: body.mass, inertia: body.inertia, ..Loads::default() }
}

fn rotor_loads(body: &Body, w: Vector4<f64>) -> Loads {
    let u = Rotors::default().mix(&w.component_mul(&w));
    Loads { thrust: u[0], torque: Vector3::new(u[1], u[2], u[3]), net_rotor_speed: net_rotor_speed(&w), ..nominal_loads(body) }
}

fn run(plant: &mut Plant, loads: &Loads, seconds: f64) {
    let n = (seconds / H).round() as usize;
    for _ in 0..n {
        assert!(plant.step(loads, H));
    }
}

fn rigid(p: &Plant) -> RigidState {
    match p.state {
        State::Rigid(s) => s,
        State::Thesis(_) => panic!("not the full model"),
    }
}

fn start(z: f64) -> Initial {
    Initial { position: Vector3::new(0.0, 0.0, z), ..Initial::default() }
}

#[test]
fn hover_holds_for_60_s() {
    let body = Body::default();
    let w = hover_speed(body.mass, body.gravity, Rotors::default().thrust_coeff);
    let loads = rotor_loads(&body, Vector4::repeat(w));
    for thesis in [false, true] {
        let mut p = Plant::new(body, &start(1.0), thesis, Integrator::Rk4, 0.001, false);
        run(&mut p, &loads, 60.0);
        let drift = (p.report(&loads).position - Vector3::new(0.0, 0.0, 1.0)).norm();
        assert!(drift < 1e-9, "thesis model {thesis}: drift {drift:e} m");
    }
}

#[test]
fn free_fall_matches_g_t2_over_2() {
    let body = Body { drag: Vector3::zeros(), ..Body::default() };
    let loads = nominal_loads(&body);
    for thesis in [false, true] {
        let mut p = Plant::new(body, &start(100.0), thesis, Integrator::Rk4, 0.001, false);
        run(&mut p, &loads, 3.0);
        let z = p.report(&loads).position.z;
        let expected = 100.0 - body.gravity * 9.0 / 2.0;
        assert!((z - expected).abs() < 1e-9, "z {z} vs {expected}");
    }
}

#[test]
fn pure_yaw_torque_gives_psi_ddot_tau_over_jz() {
    let body = Body::default();
    let tau = 0.01;
    let loads = Loads { torque: Vector3::new(0.0, 0.0, tau), ..nominal_loads(&body) };
    for thesis in [false, true] {
        let mut p = Plant::new(body, &start(1.0), thesis, Integrator::Rk4, 0.001, false);
        run(&mut p, &loads, 1.0);
        let psi = p.report(&loads).angles.z;
        let expected = 0.5 * tau / body.inertia.z;
        assert!((psi - expected).abs() < 1e-12, "psi {psi} vs {expected}");
        let r = p.report(&loads).angle_rates.z;
        assert!((r - tau / body.inertia.z).abs() < 1e-12);
    }
}

#[test]
fn torque_free_asymmetric_body_conserves_energy_and_momentum() {
    let body = Body { inertia: Vector3::new(0.01, 0.02, 0.03), ..Body::default() };
    let loads = nominal_loads(&body);
    let init = Initial { rates: Vector3::new(1.0, 0.5, -0.8), ..start(0.0) };
    for integrator in [Integrator::Rk4, Integrator::CrouchGrossman] {
        let mut p = Plant::new(body, &init, false, integrator, 0.001, false);
        let energy = |s: &RigidState| 0.5 * s.rates.dot(&body.inertia.component_mul(&s.rates));
        let momentum = |s: &RigidState| body.inertia.component_mul(&s.rates).norm();
        let (e0, l0) = (energy(&rigid(&p)), momentum(&rigid(&p)));
        let mut worst_q: f64 = 0.0;
        for _ in 0..10_000 {
            assert!(p.step(&loads, H));
            worst_q = worst_q.max((rigid(&p).attitude.norm() - 1.0).abs());
        }
        let s = rigid(&p);
        let de = ((energy(&s) - e0) / e0).abs();
        let dl = ((momentum(&s) - l0) / l0).abs();
        // RK4 (default): 1e-9. Crouch–Grossman is third order in the rates: 1e-8.
        let tol = if integrator == Integrator::Rk4 { 1e-9 } else { 1e-8 };
        assert!(de < tol, "{integrator:?}: energy drift {de:e}");
        assert!(dl < tol, "{integrator:?}: momentum drift {dl:e}");
        eprintln!("{integrator:?}: energy drift {de:e}, momentum drift {dl:e}, |q|-1 {worst_q:e}");
        assert!(worst_q < 1e-12, "{integrator:?}: |q| - 1 = {worst_q:e}");
    }
}

/// Position and attitude error of a tumbling, thrusting flight after 1 s against a 20 µs
/// reference solution.
fn integration_error(integrator: Integrator, substep: f64) -> f64 {
    let body = Body::default();
    let init = Initial { rates: Vector3::new(3.0, -2.0, 1.5), angles: Vector3::new(0.4, -0.3, 1.0), ..start(1.0) };
    let loads = Loads { thrust: 6.0, torque: Vector3::new(0.01, -0.02, 0.005), ..nominal_loads(&body) };
    let simulate = |dt: f64| {
        let mut p = Plant::new(body, &init, false, integrator, dt, false);
        run(&mut p, &loads, 1.0);
        rigid(&p)
    };
    let reference = simulate(2e-5);
    let s = simulate(substep);
    (s.position - reference.position).norm() + (s.attitude.coords - reference.attitude.coords).norm()
}

#[test]
fn rk4_error_falls_16x_when_the_substep_halves() {
    let (e1, e2) = (integration_error(Integrator::Rk4, 0.01), integration_error(Integrator::Rk4, 0.005));
    let ratio = e1 / e2;
    assert!((13.0..19.0).contains(&ratio), "RK4 ratio {ratio} ({e1:e} / {e2:e})");
}

#[test]
fn crouch_grossman_is_third_order() {
    let (e1, e2) = (integration_error(Integrator::CrouchGrossman, 0.01), integration_error(Integrator::CrouchGrossman, 0.005));
    let ratio = e1 / e2;
    assert!((6.5..9.5).contains(&ratio), "CG3 ratio {ratio} ({e1:e} / {e2:e})");
}

fn model_difference(angles: Vector3<f64>, torque: Vector3<f64>) -> f64 {
    let body = Body::default();
    let w = hover_speed(body.mass, body.gravity, Rotors::default().thrust_coeff);
    let loads = Loads { torque, ..rotor_loads(&body, Vector4::repeat(w)) };
    let init = Initial { angles, ..start(1.0) };
    let mut full = Plant::new(body, &init, false, Integrator::Rk4, 0.001, false);
    let mut thesis = Plant::new(body, &init, true, Integrator::Rk4, 0.001, false);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        full.step(&loads, H);
        thesis.step(&loads, H);
        worst = worst.max((full.report(&loads).position - thesis.report(&loads).position).norm());
    }
    worst
}

#[test]
fn full_and_thesis_models_agree_for_small_angles_only() {
    // Without rotation the translational equations are the same, even at 10° of tilt.
    let still = model_difference(Vector3::new(0.17, -0.14, 0.8), Vector3::zeros());
    assert!(still < 1e-12, "non-rotating difference {still:e} m");
    // Small manoeuvre (tilt 0.5 mrad, torques 0.5 µN·m, yaw 46°): within 1e-6 m over 2 s.
    let excite = |eps: f64| model_difference(Vector3::new(eps, -0.8 * eps, 0.8), Vector3::new(eps * 1e-3, -eps * 1e-3, eps * 1e-3));
    let small = excite(5e-4);
    assert!(small < 1e-6, "small-angle difference {small:e} m");
    // The difference is second order in the excitation (Euler rates = body rates + O(angle·rate)).
    let ratio = excite(1e-3) / small;
    assert!((3.6..4.4).contains(&ratio), "doubling the excitation multiplies the difference by {ratio}");
    // 60° bank with a pitch torque: Euler rates are no longer body rates.
    let large = model_difference(Vector3::new(60f64.to_radians(), 0.0, 0.0), Vector3::new(0.0, 2e-3, 0.0));
    assert!(large > 1e-2, "60° bank difference only {large:e} m");
}

#[test]
fn ground_effect_and_contact() {
    assert_eq!(ground_effect(0.11, 10.0), 1.0 / (1.0 - (0.11f64 / 40.0).powi(2)));
    assert_eq!(ground_effect(0.11, 0.01), 1.0 / 0.75, "ratio clamped to 0.5");
    assert_eq!(ground_effect(0.11, -1.0), 1.0 / 0.75);
    let body = Body::default();
    let loads = nominal_loads(&body);
    let mut p = Plant::new(body, &start(1.0), false, Integrator::Rk4, 0.001, true);
    run(&mut p, &loads, 2.0);
    let r = p.report(&loads);
    assert_eq!(r.position.z, 0.0);
    assert_eq!(r.velocity, Vector3::zeros());
    // Ground effect raises the thrust near the ground: hover thrust climbs at 5 cm.
    let gbody = Body { ground_effect: true, ..Body::default() };
    let w = hover_speed(body.mass, body.gravity, Rotors::default().thrust_coeff);
    let mut g = Plant::new(gbody, &start(0.05), false, Integrator::Rk4, 0.001, false);
    let gl = rotor_loads(&gbody, Vector4::repeat(w));
    assert!(g.report(&gl).acceleration.z > 1.0);
    run(&mut g, &gl, 0.1);
    assert!(g.report(&gl).position.z > 0.05);
}

#[test]
fn gyroscopic_torque_couples_roll_rate_into_pitch() {
    let body = Body { rotor_inertia: 6e-5, ..Body::default() };
    let init = Initial { rates: Vector3::new(1.0, 0.0, 0.0), ..start(1.0) };
    let w = Vector4::new(250.0, 150.0, 250.0, 150.0);
    let loads = rotor_loads(&body, w);
    let p = Plant::new(body, &init, false, Integrator::Rk4, 0.001, false);
    // tau_gyro = Omega × (J_r w_net e3) = (1,0,0) × (0,0,J_r 200) = (0, -J_r 200, 0)
    let d = crate::dynamics::rigid_derivative(&body, &loads, &rigid(&p));
    let expected = -6e-5 * 200.0 / body.inertia.y;
    assert!((d.rates.y - expected).abs() < 1e-12, "{} vs {expected}", d.rates.y);
}
