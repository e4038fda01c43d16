//! The built FMU libraries through dlopen, as a master sees them: exported symbols, GUID
//! check, state machine, bad input, independent instances, FMU state round trips.

use fmi2_export::types::fmi2Status;
const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;
use fmi2_export::xml;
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
    vehicle::hover_speed(vehicle::MASS, vehicle::GRAVITY, vehicle::THRUST_COEFF)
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
        // `Fmu::load` resolved all 34 (the master's loader refuses a binary that lacks one)
        let (tp, v) = (fmu.api().get_types_platform, fmu.api().get_version);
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
fn an_instance_name_that_is_not_utf8_gets_its_own_message() {
    let fmu = plant();
    let inst = fmu.instantiate_bytes(b"plant\xff\xfe", &fmu.guid);
    assert!(inst.c.is_null());
    let msgs = inst.messages();
    assert!(msgs.iter().any(|m| m.contains("instanceName") && m.contains("is not UTF-8 text")), "{msgs:?}");
    assert!(!msgs.iter().any(|m| m.contains("is empty")), "{msgs:?}");
    let empty = fmu.instantiate("", &fmu.guid);
    assert!(empty.c.is_null() && empty.messages().iter().any(|m| m.contains("instanceName is empty")));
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
    // Steps off the sample grid run the samples due on it: 0.015 s then 0.005 s from t = 5 s
    // are the same two samples as two 0.01 s steps (the gust holds in between).
    let grid = run(&i, 500, 502);
    assert_eq!(i.reset(), OK);
    i.initialize(&setup);
    run(&i, 0, 500);
    assert_eq!(i.do_step(5.0, 0.015), OK);
    let mid = i.get_reals(&[wv::GUST_U]).unwrap()[0];
    assert_eq!(mid.to_bits(), grid[0], "after 0.015 s only the sample due at 5.01 s ran");
    assert_eq!(i.do_step(5.015, 0.005), OK);
    assert_eq!(i.get_reals(&[wv::GUST_U]).unwrap()[0].to_bits(), grid[6], "the sample due at 5.02 s ran");
}

#[test]
fn wind_guard_warning_at_initialization_reaches_the_master() {
    let warning = fmi2Status::fmi2Warning;
    let fmu = Fmu::load("dryden_wind", xml::guid::<DrydenWindFmu>());
    let i = fmu.instantiate("w", &fmu.guid);
    // Warnings are logged only with debug logging on (errors always are).
    let logging = fmu.api().set_debug_logging;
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
    // nmpc, psmc and qnmpc keep their plan (with the multipliers of its QP, the next warm
    // start's) and qnmpc its error-quaternion sign in the FMU state; the QP solver itself is
    // rebuilt after a restore. With the default Riccati backend nothing else of an earlier solve
    // counts, so the continuation is the same bit for bit (without the stored multipliers the
    // warm starts differ and it would agree only to the QP tolerance)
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
        assert!(continued == restored, "{id}: the restored controller differs by {worst:e} (relative)");
        j.free_state(d);
        i.free_state(s);
    }
}

/// Every FMU of the bundle: (identifier, GUID).
fn every_fmu() -> Vec<(String, String)> {
    bundle::catalog::all()
        .into_iter()
        .map(|e| {
            let xml = (e.model_description)();
            let guid = xml.split("guid=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
            (e.identifier.to_string(), guid)
        })
        .collect()
}

#[test]
fn every_corruption_of_a_stored_state_is_refused() {
    // each FMU after a few steps: flipping any single byte of its serialized state, truncating
    // it or appending a byte is refused with fmi2Error (checksum, header, no trailing bytes)
    for (id, guid) in every_fmu() {
        let fmu = Fmu::load(&id, guid);
        let i = fmu.instantiate("a", &fmu.guid);
        i.initialize(&[]);
        for k in 0..3 {
            assert_eq!(i.do_step(k as f64 * 0.01, 0.01), OK, "{id}");
        }
        let s = i.get_state();
        let bytes = i.serialize(s);
        let stride = (bytes.len() / 400).max(1);
        let mut tried = 0;
        for pos in (0..bytes.len()).step_by(stride) {
            for flip in [0x01u8, 0x80, 0xff] {
                let mut bad = bytes.clone();
                bad[pos] ^= flip;
                assert!(i.deserialize(&bad).is_err(), "{id}: a flip of byte {pos} by {flip:#x} was accepted");
                tried += 1;
            }
        }
        assert!(i.deserialize(&bytes[..bytes.len() - 1]).is_err(), "{id}: truncated state accepted");
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(i.deserialize(&longer).is_err(), "{id}: trailing byte accepted");
        assert!(i.deserialize(&[]).is_err());
        // the untouched bytes still restore
        let d = i.deserialize(&bytes).unwrap();
        assert_eq!(i.set_state(d), OK);
        i.free_state(d);
        i.free_state(s);
        assert!(tried > 100, "{id}: {tried}");
    }
}

#[test]
fn a_forged_state_with_a_valid_checksum_is_revalidated() {
    // the layer's own serializer on a doctored state: the checksum is right, the content is not
    use fmi2_export::Instance;
    use fmu_controllers::nmpc_fmus::NmpcFmu;
    let fmu = Fmu::load("nmpc", xml::guid::<NmpcFmu>());
    let i = fmu.instantiate("a", &fmu.guid);
    i.initialize(&[]);
    assert_eq!(i.do_step(0.0, 0.01), OK);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let mut core = Instance::<NmpcFmu>::deserialize_state(&bytes).unwrap();
    // a horizon of 4e9 stages in the parameters: refused as `new` refuses it
    core.values.set_real(fmu_controllers::nmpc_fmus::nmpc_vars::HORIZON, 4_278_190_100.0);
    let forged = Instance::<NmpcFmu>::serialize_state(&core).unwrap();
    let e = i.deserialize(&forged).unwrap_err();
    assert_eq!(e, ERROR);
    assert!(i.messages().iter().any(|m| m.contains("'N'") && m.contains("outside its range")), "{:?}", i.messages());
    // a plant whose quaternion is not unit, and one whose sub-step would loop for ever
    let p = plant();
    let j = p.instantiate("p", &p.guid);
    j.initialize(&[]);
    let sp = j.get_state();
    let bytes = j.serialize(sp);
    let mut core = Instance::<QuadrotorFmu>::deserialize_state(&bytes).unwrap();
    core.values.set_real(qv::SUBSTEP, 1e-12);
    assert!(j.deserialize(&Instance::<QuadrotorFmu>::serialize_state(&core).unwrap()).is_err());
    j.free_state(sp);
    i.free_state(s);
}

#[test]
fn no_call_can_hang_or_take_unbounded_work() {
    for (id, guid) in [("quadrotor", xml::guid::<QuadrotorFmu>()), ("dryden_wind", xml::guid::<DrydenWindFmu>())] {
        let fmu = Fmu::load(id, guid);
        let i = fmu.instantiate("a", &fmu.guid);
        i.initialize(&[]);
        let t0 = std::time::Instant::now();
        assert_eq!(i.do_step(0.0, 1e300), ERROR, "{id}");
        assert!(t0.elapsed().as_secs_f64() < 1.0, "{id} took {:?}", t0.elapsed());
        assert!(i.messages().iter().any(|m| m.contains("more than")), "{id}: {:?}", i.messages());
    }
    // h_sub below its range is refused where it is set
    let p = plant();
    let i = p.instantiate("a", &p.guid);
    assert_eq!(i.set_reals(&[(qv::SUBSTEP, 1e-9)]), ERROR);
}

#[test]
fn the_standard_exactly() {
    let p = plant();
    // a refused multi-value set changes nothing
    let i = p.instantiate("a", &p.guid);
    i.initialize(&[]);
    assert_eq!(i.set_reals(&[(qv::OMEGA1, 150.0), (qv::X, 1.0)]), ERROR);
    let j = p.instantiate("b", &p.guid);
    j.initialize(&[]);
    assert_eq!(j.set_reals(&[(qv::OMEGA1, 150.0), (qv::OMEGA2, f64::NAN)]), ERROR);
    let k = p.instantiate("c", &p.guid);
    k.initialize(&[]);
    let omega = |x: &integration_tests::Instance| x.get_reals(&[qv::OMEGA1]);
    assert_eq!(omega(&k).unwrap(), vec![0.0]);
    assert_eq!(omega(&i).unwrap(), vec![0.0], "the refused set wrote omega[1]");
    // outputs read after fmi2Terminate are the final ones: a free fall of 1 s
    let f = p.instantiate("fall", &p.guid);
    f.initialize(&[]);
    for n in 0..100 {
        assert_eq!(f.do_step(n as f64 * 0.01, 0.01), OK);
    }
    assert_eq!(f.terminate(), OK);
    let z = f.get_reals(&[qv::Z]).unwrap()[0];
    assert!((z + 0.5 * vehicle::GRAVITY).abs() < 0.01, "z after terminate: {z}");
    // status calls and string calls follow the state machine
    let s = p.instantiate("s", &p.guid);
    assert_eq!(s.terminated_status(), ERROR, "fmi2GetBooleanStatus before initialization");
    assert_eq!(s.last_time_status(), ERROR);
    assert_eq!(s.get_no_strings(), ERROR, "fmi2GetString with nvr = 0 in the instantiated phase");
    s.initialize(&[]);
    assert_eq!(s.terminated_status(), OK);
    assert_eq!(s.get_no_strings(), OK);
    // the communication point: an absolute tolerance, not relative (masters send
    // 0.0099999999999999985, which is this f64)
    assert_eq!(s.do_step(0.0, 0.009999999999999998), OK);
    assert_eq!(s.do_step(0.009999999999999998, 0.01), OK);
    let far = p.instantiate("far", &p.guid);
    assert_eq!(far.setup(1e9), OK);
    assert_eq!(far.enter_init(), OK);
    assert_eq!(far.exit_init(), OK);
    assert_eq!(far.do_step(1e9 + 0.5, 0.01), ERROR, "a 0.5 s mismatch at t = 1e9 accepted");
    assert_eq!(far.do_step(1e9, 0.01), OK);
}

#[test]
fn a_shorter_last_step_is_accepted_where_the_model_can_take_it() {
    use fmu_controllers::cascade_fmus::PidFmu;
    let pid = Fmu::load("pid", xml::guid::<PidFmu>());
    // the controller declares a fixed step, and accepts the master's last step to the stop time
    assert!((bundle::catalog::all().into_iter().find(|e| e.identifier == "pid").unwrap().model_description)()
        .contains(r#"canHandleVariableCommunicationStepSize="false""#));
    let c = pid.instantiate("c", &pid.guid);
    assert_eq!(c.setup_with_stop(0.0, 0.025), OK);
    assert_eq!(c.enter_init(), OK);
    assert_eq!(c.exit_init(), OK);
    assert_eq!(c.do_step(0.0, 0.01), OK);
    assert_eq!(c.do_step(0.01, 0.01), OK);
    assert_eq!(c.do_step(0.02, 0.005), OK, "the last, shorter step");
    let d = pid.instantiate("d", &pid.guid);
    d.initialize(&[]);
    assert_eq!(d.do_step(0.0, 0.005), ERROR, "a shorter step that is not the last");
    // the wind runs its own sample grid: any step works
    let w = Fmu::load("dryden_wind", xml::guid::<DrydenWindFmu>());
    let i = w.instantiate("w", &w.guid);
    i.initialize(&[]);
    for (t, h) in [(0.0, 0.004), (0.004, 0.016), (0.02, 0.005)] {
        assert_eq!(i.do_step(t, h), OK);
    }
}

#[test]
fn zero_turbulence_is_steady_wind_and_the_accuracy_guard_warns_only_at_initialization() {
    let w = Fmu::load("dryden_wind", xml::guid::<DrydenWindFmu>());
    for zero in [(wv::W20, 0.0), (wv::INTENSITY_SCALE, 0.0)] {
        let i = w.instantiate("calm", &w.guid);
        i.initialize(&[zero, (wv::MEAN_SPEED, 3.0)]);
        for n in 0..100 {
            assert_eq!(i.do_step(n as f64 * 0.01, 0.01), OK);
        }
        assert_eq!(i.get_reals(&[wv::WIND_VX, wv::WIND_VY, wv::WIND_VZ, wv::WIND_P]).unwrap(), vec![3.0, 0.0, 0.0, 0.0]);
    }
    // V_c moves into the inaccurate range during the run: the step's status stays fmi2OK
    let i = w.instantiate("gusty", &w.guid);
    i.initialize(&[]);
    for n in 0..50 {
        assert_eq!(i.set_reals(&[(wv::VX, 0.8 * n as f64)]), OK);
        assert_eq!(i.do_step(n as f64 * 0.01, 0.01), OK, "step {n}");
    }
}

#[test]
fn initial_unknowns_list_their_real_dependencies() {
    // the plant's position at initialization depends on no input (only parameters); the
    // motors' rotor speeds on the commands: no tool has to assume an algebraic loop
    let xml = xml::model_description::<QuadrotorFmu>();
    let init = &xml[xml.find("<InitialUnknowns>").unwrap()..xml.find("</InitialUnknowns>").unwrap()];
    let x_index = qv::X as usize + 1;
    let line = init.lines().find(|l| l.contains(&format!("index=\"{x_index}\""))).unwrap();
    let deps: Vec<usize> = line.split("dependencies=\"").nth(1).unwrap().split('"').next().unwrap().split_whitespace().map(|d| d.parse().unwrap()).collect();
    assert!(deps.contains(&(qv::X0 as usize + 1)), "x depends on x0: {line}");
    assert!(!deps.contains(&(qv::OMEGA1 as usize + 1)), "x does not feed through omega[1]: {line}");
}
