//! The built FMU libraries through dlopen, as a master sees them: exported symbols, GUID
//! check, state machine, bad input, independent instances, FMU state round trips.

use fmi2_export::types::fmi2Status;
const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;
use fmi2_export::{abi::FUNCTION_NAMES, xml};
use fmu_plant::motors_fmu::{vars as mv, MotorsFmu};
use fmu_plant::quadrotor_fmu::{vars as qv, QuadrotorFmu};
use integration_tests::Fmu;
use wind::fmu::{vars as wv, DrydenWindFmu};

fn plant() -> Fmu {
    Fmu::load("quadrotor", xml::guid::<QuadrotorFmu>())
}

fn motors() -> Fmu {
    Fmu::load("motors", xml::guid::<MotorsFmu>())
}

fn hover() -> f64 {
    fmu_plant::params::hover_speed(0.486, 9.806, 2.9842e-5)
}

/// A plant flying a manoeuvre: rotor speeds that roll, pitch and yaw it.
fn manoeuvre(k: usize) -> [(u32, f64); 4] {
    let s = (k as f64 * 0.05).sin();
    let w = hover();
    [(qv::OMEGA1, w + 3.0 * s), (qv::OMEGA2, w - 2.0), (qv::OMEGA3, w + 1.0), (qv::OMEGA4, w + 2.0 * s)]
}

const WATCH: [u32; 7] = [qv::X, qv::Y, qv::Z, qv::QW, qv::QX, qv::P, qv::R];

#[test]
fn all_34_functions_are_exported_with_the_standard_answers() {
    for fmu in [plant(), motors()] {
        for name in FUNCTION_NAMES {
            assert!(fmu.has(name), "{} lacks {name}", fmu.identifier);
        }
        let tp: libloading::Symbol<unsafe extern "C" fn() -> *const std::os::raw::c_char> = fmu.sym("fmi2GetTypesPlatform");
        let v: libloading::Symbol<unsafe extern "C" fn() -> *const std::os::raw::c_char> = fmu.sym("fmi2GetVersion");
        unsafe {
            assert_eq!(std::ffi::CStr::from_ptr(tp()).to_str().unwrap(), "default");
            assert_eq!(std::ffi::CStr::from_ptr(v()).to_str().unwrap(), "2.0");
        }
    }
}

#[test]
fn wrong_guid_gives_null_and_a_logged_message() {
    let fmu = plant();
    let inst = fmu.instantiate("bad", "{00000000-0000-0000-0000-000000000000}");
    assert!(inst.c.is_null());
    let msgs = inst.messages();
    assert!(msgs.iter().any(|m| m.contains("GUID")), "{msgs:?}");
    assert!(inst.formats_are_percent_s(), "logger must be called with \"%s\"");
}

#[test]
fn out_of_order_calls_are_errors_and_the_process_lives() {
    let fmu = plant();
    let i = fmu.instantiate("p", &fmu.guid);
    assert!(!i.c.is_null());
    assert_eq!(i.do_step(0.0, 0.01), ERROR);
    assert_eq!(i.exit_init(), ERROR);
    assert_eq!(i.terminate(), ERROR);
    assert_eq!(i.get_reals(&[qv::Z]), Err(ERROR));
    i.initialize(&[]);
    assert_eq!(i.enter_init(), ERROR);
    assert_eq!(i.setup(0.0), ERROR);
    assert_eq!(i.do_step(0.0, 0.01), OK);
    let msgs = i.messages();
    assert!(msgs.iter().filter(|m| m.contains("not allowed in phase")).count() >= 5, "{msgs:?}");
    assert!(i.formats_are_percent_s());
}

#[test]
fn nan_input_and_nonpositive_mass_are_errors_naming_the_variable() {
    let fmu = plant();
    let i = fmu.instantiate("p", &fmu.guid);
    i.initialize(&[]);
    assert_eq!(i.set_reals(&[(qv::WIND_VX, f64::NAN)]), ERROR);
    assert!(i.messages().iter().any(|m| m.contains("'wind_vx'")), "{:?}", i.messages());
    assert_eq!(i.do_step(0.0, 0.01), ERROR, "the instance is in the error phase");
    assert_eq!(i.reset(), OK);
    i.initialize(&[]);
    assert_eq!(i.set_reals(&[(qv::MASS_SCALE, 0.0)]), OK);
    assert_eq!(i.do_step(0.0, 0.01), ERROR);
    assert!(i.messages().iter().any(|m| m.contains("'mass_scale' must be > 0")), "{:?}", i.messages());

    let j = fmu.instantiate("q", &fmu.guid);
    assert_eq!(j.setup(0.0), OK);
    assert_eq!(j.set_reals(&[(qv::MASS, -0.5)]), ERROR);
    assert!(j.messages().iter().any(|m| m.contains("'m'")), "{:?}", j.messages());
    let k = fmu.instantiate("r", &fmu.guid);
    assert_eq!(k.set_reals(&[(qv::MASS, 0.0)]), OK);
    assert_eq!(k.enter_init(), OK);
    assert_eq!(k.exit_init(), ERROR);
    assert!(k.messages().iter().any(|m| m.contains("'m' must be > 0")), "{:?}", k.messages());
}

fn fly(i: &integration_tests::Instance, from: usize, to: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for k in from..to {
        assert_eq!(i.set_reals(&manoeuvre(k)), OK);
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), OK);
        out.extend(i.get_reals(&WATCH).unwrap().iter().map(|x| x.to_bits()));
    }
    out
}

#[test]
fn interleaved_instances_equal_each_alone() {
    let fmu = plant();
    let alone = {
        let a = fmu.instantiate("alone", &fmu.guid);
        a.initialize(&[(qv::Z0, 1.0)]);
        fly(&a, 0, 300)
    };
    let a = fmu.instantiate("a", &fmu.guid);
    let b = fmu.instantiate("b", &fmu.guid);
    a.initialize(&[(qv::Z0, 1.0)]);
    b.initialize(&[(qv::Z0, 1.0)]);
    // Integer parameters are not Reals: SetReal on one is refused.
    assert_eq!(b.set_reals(&[(qv::MODEL, 1.0)]), ERROR);
    let mut ra = Vec::new();
    let mut rb = Vec::new();
    for k in 0..300 {
        ra.extend(fly(&a, k, k + 1));
        rb.extend(fly(&b, k, k + 1));
    }
    assert_eq!(ra, alone);
    assert_eq!(rb, alone);
}

#[test]
fn fmu_state_get_set_serialize_and_reset_are_exact() {
    let fmu = plant();
    let i = fmu.instantiate("p", &fmu.guid);
    i.initialize(&[(qv::Z0, 1.0)]);
    fly(&i, 0, 100);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let continued = fly(&i, 100, 250);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(fly(&i, 100, 250), continued, "restored state continues bit-identically");
    // Deserialized into a fresh instance of the same FMU.
    let j = fmu.instantiate("q", &fmu.guid);
    let d = j.deserialize(&bytes).unwrap();
    assert_eq!(j.set_state(d), OK);
    assert_eq!(fly(&j, 100, 250), continued, "deserialized state continues bit-identically");
    j.free_state(d);
    i.free_state(s);
    assert!(j.deserialize(&bytes[..bytes.len() / 2]).is_err());
    // Another FMU's state is refused.
    let m = motors();
    let mi = m.instantiate("m", &m.guid);
    assert!(mi.deserialize(&bytes).is_err());
    assert!(mi.messages().iter().any(|x| x.contains("another FMU")), "{:?}", mi.messages());
    // Reset: the same run again from the start.
    assert_eq!(i.reset(), OK);
    i.initialize(&[(qv::Z0, 1.0)]);
    let again = fly(&i, 0, 100);
    let k = fmu.instantiate("k", &fmu.guid);
    k.initialize(&[(qv::Z0, 1.0)]);
    assert_eq!(fly(&k, 0, 100), again);
}

#[test]
fn motors_feed_through_and_saturate() {
    let fmu = motors();
    let i = fmu.instantiate("m", &fmu.guid);
    i.initialize(&[]);
    // Hover thrust: every rotor at the hover speed, immediately (T_m = 0).
    assert_eq!(i.set_reals(&[(mv::T_CMD, 0.486 * 9.806)]), OK);
    let w = i.get_reals(&[mv::OMEGA1, mv::OMEGA4, mv::T_REAL]).unwrap();
    assert!((w[0] - hover()).abs() < 1e-9 && (w[1] - hover()).abs() < 1e-9 && (w[2] - 0.486 * 9.806).abs() < 1e-12, "{w:?}");
    // Far too much roll torque: rotors 2 and 4 clip, the realised torque is the limit.
    assert_eq!(i.set_reals(&[(mv::TAUX_CMD, 2.0)]), OK);
    let r = i.get_reals(&[mv::OMEGA2, mv::OMEGA4, mv::TAUX_REAL]).unwrap();
    assert_eq!(r[0], 0.0);
    assert_eq!(r[1], 280.0);
    assert!(r[2] < 0.585, "{r:?}");
}

#[test]
fn wind_series_is_reproduced_by_reset_and_state_restore() {
    let fmu = Fmu::load("dryden_wind", xml::guid::<DrydenWindFmu>());
    let run = |i: &integration_tests::Instance, from: usize, to: usize| -> Vec<u64> {
        (from..to)
            .flat_map(|k| {
                assert_eq!(i.do_step(k as f64 * 0.01, 0.01), OK);
                i.get_reals(&[wv::GUST_U, wv::GUST_V, wv::GUST_W, wv::WIND_P, wv::WIND_Q, wv::WIND_R]).unwrap()
            })
            .map(f64::to_bits)
            .collect()
    };
    let i = fmu.instantiate("w", &fmu.guid);
    let setup = [(wv::AIRSPEED, 10.0), (wv::W20, 5.0)];
    i.initialize(&setup);
    let first = run(&i, 0, 500);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let tail = run(&i, 500, 1500);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(run(&i, 500, 1500), tail);
    let j = fmu.instantiate("w2", &fmu.guid);
    let d = j.deserialize(&bytes).unwrap();
    assert_eq!(j.set_state(d), OK);
    assert_eq!(run(&j, 500, 1500), tail);
    assert_eq!(i.reset(), OK);
    i.initialize(&setup);
    assert_eq!(run(&i, 0, 500), first, "fmi2Reset reproduces the series");
    // A step that is not a multiple of T is refused with a reason.
    assert_eq!(i.do_step(5.0, 0.015), ERROR);
    assert!(i.messages().iter().any(|m| m.contains("not a multiple")), "{:?}", i.messages());
}

#[test]
fn wind_guard_warning_at_initialization_reaches_the_master() {
    let warning = fmi2Status::fmi2Warning;
    let fmu = Fmu::load("dryden_wind", xml::guid::<DrydenWindFmu>());
    let i = fmu.instantiate("w", &fmu.guid);
    // Warnings are logged only with debug logging on (errors always are).
    let logging: libloading::Symbol<unsafe extern "C" fn(fmi2_export::types::fmi2Component, i32, usize, *const *const std::os::raw::c_char) -> fmi2_export::types::fmi2Status> =
        fmu.sym("fmi2SetDebugLogging");
    assert_eq!(unsafe { logging(i.c, 1, 0, std::ptr::null()) }, OK);
    assert_eq!(i.setup(0.0), OK);
    // V_c = V_min = 10 m/s with T = 30 ms: pi V T / (4 b) = 0.33 > 0.25.
    assert_eq!(i.set_reals(&[(wv::V_MIN, 10.0), (wv::SAMPLE_TIME, 0.03)]), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), warning);
    assert!(i.messages().iter().any(|m| m.contains("pi V T / (4 b)") && m.contains("> 0.25")), "{:?}", i.messages());
    assert_eq!(i.do_step(0.0, 0.03), OK, "a warning does not stop the instance");
}

#[test]
fn predictive_controller_state_survives_serialization() {
    // nmpc, psmc and qnmpc keep their plan (and qnmpc its error-quaternion sign) in the FMU
    // state; the QP solver itself is rebuilt after a restore, so the continuation agrees to the
    // QP tolerance rather than bit for bit
    use fmu_controllers::nmpc_fmus::{nmpc_vars as nv, NmpcFmu, PsmcFmu};
    use fmu_controllers::qnmpc_fmu::QnmpcFmu;
    for (id, guid) in [("nmpc", xml::guid::<NmpcFmu>()), ("psmc", xml::guid::<PsmcFmu>()), ("qnmpc", xml::guid::<QnmpcFmu>())] {
        let fmu = Fmu::load(id, guid);
        let steps = |i: &integration_tests::Instance, from: usize, to: usize| -> Vec<f64> {
            (from..to)
                .flat_map(|k| {
                    // a vehicle drifting past the helix' start: the command changes every step
                    let t = k as f64 * 0.01;
                    assert_eq!(i.set_reals(&[(nv::X, 0.5 + 0.1 * t), (nv::Y, 0.05 * t), (nv::Z, 0.02 * t)]), OK);
                    let out = i.get_reals(&[nv::T_CMD, nv::TAUX_CMD, nv::TAUY_CMD, nv::TAUZ_CMD]).unwrap();
                    assert_eq!(i.do_step(t, 0.01), OK, "{id} at t = {t}");
                    out
                })
                .collect()
        };
        let i = fmu.instantiate("c", &fmu.guid);
        i.initialize(&[]);
        steps(&i, 0, 20);
        let s = i.get_state();
        let bytes = i.serialize(s);
        let continued = steps(&i, 20, 40);
        let j = fmu.instantiate("d", &fmu.guid);
        let d = j.deserialize(&bytes).unwrap();
        assert_eq!(j.set_state(d), OK);
        let restored = steps(&j, 20, 40);
        let worst = continued.iter().zip(&restored).map(|(a, b)| (a - b).abs() / (1.0 + a.abs())).fold(0.0, f64::max);
        assert!(restored.iter().all(|v| v.is_finite()), "{id}: {restored:?}");
        // Clarabel keeps the equilibration of its first solve; the rebuilt solver equilibrates
        // the restored data afresh, so the two agree to the solver's tolerance (the active
        // rotor rows of qnmpc make that 3e-4 relative)
        assert!(worst < 1e-3, "{id}: the restored controller differs by {worst}");
        j.free_state(d);
        i.free_state(s);
    }
}
