//! Closed-loop tests of the cascade controllers against the plant library (no FMI): the full
//! quaternion model, RK4 with 1 ms sub-steps, the controller at 10 ms with zero-order hold.
//! Optionally the vehicle's rotor limits (allocation, clipping each rotor, mixer: the motors).

use nalgebra::{Vector3, Vector4};

use fmu_plant::dynamics::Loads;
use fmu_plant::params::Body;
use fmu_plant::plant::{Initial, Integrator, Plant};
use fmu_values::default_settings;
use vehicle::{RotorLimits, Rotors};

use crate::cascade::{Cascade, CascadeSettings, Channel, Dsmc, Ibc, Law, Pid, Smc};
use crate::controller::{Controller, State};
use crate::controller::{InputLimits, InputSet};
use crate::trajectory::{Shape, Trajectory};

/// Defaults of the FMU declarations, read from their variable tables.
mod fmu_values {
    use crate::cascade::CascadeSettings;
    use fmi2_export::Values;

    pub fn default_settings() -> CascadeSettings {
        let v = Values::from_start(crate::shell::cascade_common::VARIABLES);
        crate::cascade_fmus::cascade_settings(&v, crate::shell::settings(&v).unwrap())
    }
}

pub struct Trace {
    pub t: Vec<f64>,
    pub error: Vec<f64>,
    pub pos: Vec<Vector3<f64>>,
    /// Angle between body z and inertial z (rad).
    pub tilt: Vec<f64>,
    pub wrench: Vec<Vector4<f64>>,
    pub surfaces: Vec<[f64; 6]>,
}

pub fn initial_ch3() -> Initial {
    // x0 = (0, 0, 1, 0, 1, 0.1, -10°, 0, 35°, 0, 30°, 0)
    Initial {
        position: Vector3::new(0.0, 1.0, 1.0),
        velocity: Vector3::new(0.0, 0.0, 0.1),
        angles: Vector3::new((-10f64).to_radians(), 35f64.to_radians(), 30f64.to_radians()),
        rates: Vector3::zeros(),
    }
}

/// Run `seconds` of closed loop; `surface` extracts a per-channel figure for the trace.
pub fn simulate<L: Law>(
    c: &mut Cascade<L>,
    tr: &Trajectory,
    init: &Initial,
    seconds: f64,
    limited: bool,
    surface: &dyn Fn(&L, usize, &Channel) -> f64,
) -> Trace {
    fly(c, tr, init, seconds, limited, &|c: &Cascade<L>, t, x| {
        let ev = c.evaluate(t, x, tr);
        std::array::from_fn(|i| surface(&c.law, i, &ev.channels[i]))
    })
}

/// The closed loop for any controller; `figures` records six numbers per step; `limited`
/// applies the vehicle's rotor limits (MODEL.md §2).
pub fn fly<C: Controller>(c: &mut C, tr: &Trajectory, init: &Initial, seconds: f64, limited: bool, figures: &dyn Fn(&C, f64, &State) -> [f64; 6]) -> Trace {
    fly_with(c, tr, init, seconds, &Flight { w_max: limited.then_some(vehicle::ROTOR_MAX), scales: None }, figures)
}

/// Options of [`fly_with`].
pub struct Flight<'a> {
    /// Rotor speed limit (rad/s), or ideal actuators.
    pub w_max: Option<f64>,
    /// `(mass_scale, inertia_scale)` of the plant over time.
    pub scales: Option<&'a dyn Fn(f64) -> (f64, f64)>,
}

pub fn fly_with<C: Controller>(
    c: &mut C,
    tr: &Trajectory,
    init: &Initial,
    seconds: f64,
    flight: &Flight,
    figures: &dyn Fn(&C, f64, &State) -> [f64; 6],
) -> Trace {
    let body = Body::default();
    let rotors = Rotors::default();
    let mut plant = Plant::new(body, init, false, Integrator::Rk4, 1e-3, false);
    let h = 0.01;
    let n = (seconds / h).round() as usize;
    let mut trace = Trace { t: vec![], error: vec![], pos: vec![], tilt: vec![], wrench: vec![], surfaces: vec![] };
    let mut loads = Loads { mass: body.mass, inertia: body.inertia, ..Loads::default() };
    for k in 0..=n {
        let t = k as f64 * h;
        if let Some(scales) = flight.scales {
            let (ms, js) = scales(t);
            loads.mass = body.mass * ms;
            loads.inertia = body.inertia * js;
        }
        let r = plant.report(&loads);
        let x = State {
            pos: r.position,
            vel: r.velocity,
            euler: r.angles,
            euler_rates: r.angle_rates,
            quat: Vector4::new(r.attitude.w, r.attitude.i, r.attitude.j, r.attitude.k),
            body_rates: r.rates,
        };
        let cmd = c.command(t, &x, tr);
        trace.t.push(t);
        trace.error.push((cmd.reference.pos - x.pos).norm());
        trace.pos.push(x.pos);
        let q = r.attitude.normalize();
        trace.tilt.push((1.0 - 2.0 * (q.i * q.i + q.j * q.j)).clamp(-1.0, 1.0).acos());
        trace.wrench.push(cmd.wrench);
        trace.surfaces.push(figures(c, t, &x));
        if k == n {
            break;
        }
        let applied = match flight.w_max {
            Some(w_max) => {
                let w2 = RotorLimits { min: vehicle::ROTOR_MIN, max: w_max }.clip_squared(&rotors.allocate(&cmd.wrench)).0;
                rotors.mix(&w2)
            }
            None => cmd.wrench,
        };
        loads.thrust = applied[0];
        loads.torque = Vector3::new(applied[1], applied[2], applied[3]);
        c.advance(t, h, &x, tr);
        assert!(plant.step(&loads, h), "state became non-finite at t = {t}");
    }
    trace
}

pub fn at_rest(pos: Vector3<f64>, psi: f64) -> Initial {
    Initial { position: pos, velocity: Vector3::zeros(), angles: Vector3::new(0.0, 0.0, psi), rates: Vector3::zeros() }
}

fn ibc() -> Cascade<Ibc> {
    let d = crate::cascade_fmus::defaults::ibc();
    Cascade::new(default_settings(), d)
}

fn smc() -> Cascade<Smc> {
    Cascade::new(default_settings(), crate::cascade_fmus::defaults::smc())
}

fn dsmc() -> Cascade<Dsmc> {
    Cascade::new(default_settings(), crate::cascade_fmus::defaults::dsmc())
}

fn pid() -> Cascade<Pid> {
    Cascade::new(default_settings(), crate::cascade_fmus::defaults::pid())
}

fn none<L>(_: &L, _: usize, _: &Channel) -> f64 {
    0.0
}

pub fn worst_after(tr: &Trace, t0: f64) -> f64 {
    tr.t.iter().zip(&tr.error).filter(|(t, _)| **t >= t0).map(|(_, e)| *e).fold(0.0, f64::max)
}

pub fn rms(tr: &Trace) -> f64 {
    (tr.error.iter().map(|e| e * e).sum::<f64>() / tr.error.len() as f64).sqrt()
}

macro_rules! for_each_controller {
    ($body:ident) => {
        $body("ibc", &mut ibc(), &none);
        $body("smc", &mut smc(), &none);
        $body("dsmc", &mut dsmc(), &none);
        $body("pid", &mut pid(), &none);
    };
}

#[test]
fn every_controller_holds_hover_from_rest() {
    // at rest on the line's setpoint (1, 1, 1) with its heading pi/3, rotor limits on
    fn check<L: Law>(name: &str, c: &mut Cascade<L>, s: &dyn Fn(&L, usize, &Channel) -> f64) {
        let tr = Trajectory::new(Shape::Line);
        let trace = simulate(c, &tr, &at_rest(Vector3::new(1.0, 1.0, 1.0), std::f64::consts::PI / 3.0), 5.0, true, s);
        let e = *trace.error.last().unwrap();
        assert!(e < 1e-3, "{name}: hover error {e} m after 5 s");
    }
    for_each_controller!(check);
}

#[test]
fn every_controller_reaches_the_setpoint_from_the_origin() {
    fn check<L: Law>(name: &str, c: &mut Cascade<L>, s: &dyn Fn(&L, usize, &Channel) -> f64) {
        // with the rotor limits on, the commands are kept inside them (T <= 7.5 N of 9.36 N,
        // |tau_xy| <= 0.3 N.m of 0.58, |tau_z| <= 0.03 N.m of 0.05)
        c.settings.command_limits = [7.5, 0.3, 0.03];
        c.settings.limit.a_max = 7.5 / c.settings.model.mass;
        let tr = Trajectory::new(Shape::Line);
        let trace = simulate(c, &tr, &at_rest(Vector3::zeros(), 0.0), 15.0, true, s);
        let e = worst_after(&trace, 10.0);
        assert!(e < 1e-3, "{name}: error {e} m after 10 s (1.73 m step, rotor limits on)");
    }
    for_each_controller!(check);
}

#[test]
fn every_controller_tracks_the_helix_from_the_thesis_initial_state() {
    fn check<L: Law>(name: &str, c: &mut Cascade<L>, s: &dyn Fn(&L, usize, &Channel) -> f64) {
        let tr = Trajectory::new(Shape::Helix);
        let trace = simulate(c, &tr, &initial_ch3(), 30.0, false, s);
        let late = worst_after(&trace, 20.0);
        println!("{name}: helix RMS error {:.4} m, worst after 20 s {:.5} m", rms(&trace), late);
        assert!(late < 0.01, "{name}: helix error up to {late} m after 20 s");
    }
    for_each_controller!(check);
}

#[test]
fn smc_sliding_variables_enter_the_boundary_layer_and_stay() {
    // from the thesis' initial state on the helix: after the reaching phase every |S| stays
    // inside its boundary layer eta for the rest of the 30 s
    let mut c = smc();
    let eta = c.law.eta;
    let tr = Trajectory::new(Shape::Helix);
    let trace = simulate(&mut c, &tr, &initial_ch3(), 30.0, false, &|l: &Smc, i, ch| l.surface(i, ch));
    for i in 0..6 {
        let last_out = trace.surfaces.iter().rposition(|s| s[i].abs() >= eta[i]).map(|k| trace.t[k]).unwrap_or(0.0);
        let late = trace.surfaces[trace.surfaces.len() / 2..].iter().map(|s| s[i].abs()).fold(0.0, f64::max);
        println!("smc channel {i}: inside the layer from t = {last_out:.2} s on; |S| <= {late:.2e} after 15 s (eta {})", eta[i]);
        assert!(last_out < 5.0, "channel {i} leaves the layer at t = {last_out}");
    }
}

#[test]
fn dsmc_sliding_variables_stay_near_the_quasi_sliding_band() {
    let mut c = dsmc();
    let h = c.settings.h;
    let bands: Vec<f64> = (0..6).map(|i| c.law.band(i, h)).collect();
    let tr = Trajectory::new(Shape::InclinedEight);
    let init = at_rest(Vector3::new(0.0, 0.8, 0.3), 0.0);
    let trace = simulate(&mut c, &tr, &init, 40.0, false, &|l: &Dsmc, i, ch| l.surface(i, ch));
    for i in 0..6 {
        let worst = trace.t.iter().zip(&trace.surfaces).filter(|(t, _)| **t >= 10.0).map(|(_, s)| s[i].abs()).fold(0.0, f64::max);
        println!("dsmc channel {i}: |s| <= {worst:.3e} after 10 s, band {:.3e}", bands[i]);
        assert!(worst < 5.0 * bands[i], "channel {i}: |s| up to {worst}, band {}", bands[i]);
    }
}

#[test]
fn the_thesis_gains_fail_as_spec_7_1_reports() {
    // SMC with the listed gains loses the helix on ideal actuators (MODEL.md §7.1: the position
    // loop is faster than the attitude loop): whichever heading the tilt is computed for, the
    // vehicle leaves the reference by metres in the first seconds (it may come back later,
    // which is why the criterion is the largest error, not the final one)
    for desired_heading_tilt in [false, true] {
        let settings = CascadeSettings { inputs: InputLimits { set: InputSet::None, ..default_settings().inputs }, desired_heading_tilt, ..default_settings() };
        let mut c = Cascade::new(settings, crate::cascade_fmus::defaults::smc_thesis());
        let tr = Trajectory::new(Shape::Helix);
        let worst = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| simulate(&mut c, &tr, &initial_ch3(), 30.0, false, &none)))
            .map(|trace| trace.error.iter().fold(0.0, |a: f64, e| a.max(*e)))
            .unwrap_or(f64::INFINITY);
        println!("thesis SMC gains, tilt for the {} heading: largest position error {worst:.1} m", if desired_heading_tilt { "desired" } else { "measured" });
        assert!(worst > 5.0, "the thesis' SMC gains were expected to lose the helix (largest error {worst} m)");
    }
}
