//! Tests of the layer with a small model: state machine, checks, feedthrough, FMU state.

use std::cell::RefCell;
use std::rc::Rc;

use serde::{Deserialize, Serialize};

use crate::instance::{Fail, Instance, Phase};
use crate::types::fmi2Status;
use crate::{finite, xml, Experiment, Model, ModelError, Values, Variable};

mod vars {
    use crate::Variable;
    crate::variables! {
        GAIN = Variable::parameter("gain", 2.0, "1", "Gain k of y = k u"),
        RATE = Variable::parameter("rate", 1.0, "Hz", "unused").tunable(),
        U = Variable::input("u", 0.0, "1", "Input u"),
        PANIC = Variable::input("panic", 0.0, "1", "Panics in the step when 1").boolean(),
        Y = Variable::output("y", "1", "Feedthrough y = k u").depends_on(&[U]),
        X = Variable::output("x", "1", "Integral of u (state)"),
    }
}

#[derive(Clone, Serialize, Deserialize)]
struct Integrator {
    gain: f64,
    x: f64,
}

impl Model for Integrator {
    const IDENTIFIER: &'static str = "integrator";
    const DESCRIPTION: &'static str = "Test model";
    const VARIABLES: &'static [Variable] = vars::VARIABLES;
    fn new(v: &mut Values, _e: &Experiment) -> Result<Self, ModelError> {
        if v.real(vars::GAIN) == 0.0 {
            return Err(ModelError::new("parameter 'gain' must not be 0"));
        }
        Ok(Integrator { gain: v.real(vars::GAIN), x: 0.0 })
    }
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        Ok(Integrator { x: finite("x", stored.x)?, ..fresh })
    }
    fn outputs(&mut self, _t: f64, v: &mut Values) -> Result<(), ModelError> {
        v.set_real(vars::Y, self.gain * v.real(vars::U));
        v.set_real(vars::X, self.x);
        Ok(())
    }
    fn step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        if v.bool(vars::PANIC) {
            panic!("deliberate panic at t = {t}");
        }
        self.x += h * v.real(vars::U) * (1.0 + 1e-3 * self.x.sin());
        Ok(())
    }
}

#[test]
fn declaration_check_reports_problems() {
    assert!(xml::check_declaration(vars::VARIABLES).is_empty());
    let bad = [
        Variable::parameter("a", 1.0, "furlong/s", "unknown unit"),
        Variable::parameter("a", 5.0, "m", "duplicate, start outside range").range(0.0, 1.0),
        Variable::output("y", "m", "").depends_on(&[0]),
    ];
    let problems = xml::check_declaration(&bad);
    assert_eq!(problems.len(), 5, "{problems:?}");
}

#[test]
fn model_description_is_generated_from_the_declaration() {
    let x = xml::model_description::<Integrator>();
    assert!(x.contains(&format!(r#"guid="{}""#, xml::guid::<Integrator>())));
    assert!(x.contains(
        r#"<ScalarVariable name="gain" valueReference="0" description="Gain k of y = k u" causality="parameter" variability="fixed" initial="exact">"#
    ));
    // y (index 5) depends on u (index 3) only; x (index 6) on no input.
    assert!(x.contains(r#"<Unknown index="5" dependencies="3"/>"#));
    assert!(x.contains(r#"<Unknown index="6" dependencies=""/>"#));
    assert!(x.contains(r#"<Boolean start="false"/>"#));
    assert!(x.contains(r#"<Unit name="Hz"><BaseUnit s="-1"/></Unit>"#));
}

type Log = Rc<RefCell<Vec<(fmi2Status, String)>>>;

fn instance_with_log() -> (Instance<Integrator>, Log) {
    let log: Log = Rc::default();
    let sink = log.clone();
    let inst =
        Instance::<Integrator>::new("i1", true, &guid(), Some("file:////tmp/res"), false, Box::new(move |s, _c, m| sink.borrow_mut().push((s, m.to_string()))))
            .unwrap();
    (inst, log)
}

fn guid() -> String {
    xml::guid::<Integrator>()
}

fn initialized() -> (Instance<Integrator>, Log) {
    let (mut i, log) = instance_with_log();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    (i, log)
}

#[test]
fn guid_and_type_are_checked() {
    let log: Log = Rc::default();
    let sink = log.clone();
    let r = Instance::<Integrator>::new("x", true, "{wrong}", None, false, Box::new(move |s, _, m| sink.borrow_mut().push((s, m.into()))));
    assert!(r.is_err());
    assert!(log.borrow()[0].1.contains("GUID"), "{:?}", log.borrow());
    let r = Instance::<Integrator>::new("x", false, &guid(), None, false, Box::new(|_, _, _| {}));
    assert!(r.is_err());
}

#[test]
fn resource_uri_is_parsed() {
    let (i, _) = instance_with_log();
    assert_eq!(i.resource_dir.as_deref(), Some(std::path::Path::new("/tmp/res")));
}

#[test]
fn wrong_phase_is_refused_and_logged_even_with_logging_off() {
    let (mut i, log) = instance_with_log();
    let r = i.do_step(0.0, 0.01);
    assert!(matches!(r, Err(Fail::Refused(_))));
    assert_eq!(i.finish("fmi2DoStep", r), fmi2Status::fmi2Error);
    assert_eq!(i.phase(), Phase::Instantiated, "a refused call changes nothing");
    assert!(log.borrow().last().unwrap().1.contains("fmi2DoStep: not allowed in phase 'instantiated'"));
    let mut y = [0.0];
    assert!(i.get_real(&[vars::Y], &mut y).is_err());
    assert!(i.exit_initialization_mode().is_err());
    assert!(i.terminate().is_err());
}

#[test]
fn feedthrough_outputs_follow_inputs_immediately() {
    let (mut i, _) = initialized();
    i.set_real(&[vars::U], &[3.0]).unwrap();
    let mut y = [0.0; 2];
    i.get_real(&[vars::Y, vars::X], &mut y).unwrap();
    assert_eq!(y, [6.0, 0.0]);
    i.do_step(0.0, 0.5).unwrap();
    i.get_real(&[vars::Y, vars::X], &mut y).unwrap();
    assert_eq!(y, [6.0, 1.5]);
}

#[test]
fn values_are_checked() {
    let (mut i, _) = initialized();
    assert!(matches!(i.set_real(&[vars::Y], &[1.0]), Err(Fail::Refused(m)) if m.contains("output")));
    assert!(matches!(i.set_real(&[vars::GAIN], &[1.0]), Err(Fail::Refused(m)) if m.contains("fixed parameter")));
    assert!(i.set_real(&[vars::RATE], &[1.0]).is_ok(), "tunable parameters may change");
    assert!(matches!(i.set_real(&[99], &[1.0]), Err(Fail::Refused(m)) if m.contains("unknown value reference 99")));
    assert!(matches!(i.set_boolean(&[vars::U], &[true]), Err(Fail::Refused(m)) if m.contains("not Boolean")));
    let r = i.set_real(&[vars::U], &[f64::NAN]);
    assert!(matches!(&r, Err(Fail::Failed(m)) if m.contains("'u'")), "{r:?}");
    assert_eq!(i.finish("fmi2SetReal", r), fmi2Status::fmi2Error);
    assert_eq!(i.phase(), Phase::Error);
    assert!(i.do_step(0.0, 0.01).is_err());
    i.reset().unwrap();
    assert_eq!(i.phase(), Phase::Instantiated);
}

#[test]
fn bad_parameter_fails_initialization_with_its_name() {
    let (mut i, _) = instance_with_log();
    i.set_real(&[vars::GAIN], &[0.0]).unwrap();
    i.enter_initialization_mode().unwrap();
    let r = i.exit_initialization_mode();
    assert!(matches!(&r, Err(Fail::Failed(m)) if m.contains("'gain'")), "{r:?}");
}

#[test]
fn step_checks_time_and_size() {
    let (mut i, _) = initialized();
    assert!(i.do_step(0.0, 0.0).is_err());
    assert!(i.do_step(0.0, f64::NAN).is_err());
    assert!(i.do_step(0.5, 0.01).is_err());
    // Masters send 0.0099999999999999985 and accumulate: accepted within tolerance.
    i.do_step(0.0, 0.009999999999999998).unwrap();
    i.do_step(0.01, 0.01).unwrap();
}

#[test]
fn fmu_state_round_trips_bit_identically() {
    let (mut a, _) = initialized();
    a.set_real(&[vars::U], &[0.7]).unwrap();
    for k in 0..10 {
        a.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    let saved = a.get_state();
    let bytes = Instance::<Integrator>::serialize_state(&saved).unwrap();
    let run = |inst: &mut Instance<Integrator>| {
        let mut out = Vec::new();
        for k in 10..50 {
            inst.do_step(k as f64 * 0.01, 0.01).unwrap();
            let mut x = [0.0];
            inst.get_real(&[vars::X], &mut x).unwrap();
            out.push(x[0].to_bits());
        }
        out
    };
    let first = run(&mut a);
    a.set_state(&saved).unwrap();
    assert_eq!(run(&mut a), first);
    let (mut b, _) = instance_with_log();
    b.set_state(&Instance::<Integrator>::deserialize_state(&bytes).unwrap()).unwrap();
    assert_eq!(run(&mut b), first);
    assert!(Instance::<Integrator>::deserialize_state(&bytes[..bytes.len() - 3]).is_err());
    assert!(Instance::<Integrator>::deserialize_state(b"garbage").is_err());
}

#[test]
fn instances_are_independent() {
    let (mut a, _) = initialized();
    let (mut b, _) = initialized();
    a.set_real(&[vars::U], &[1.0]).unwrap();
    b.set_real(&[vars::U], &[-2.0]).unwrap();
    for k in 0..5 {
        a.do_step(k as f64, 1.0).unwrap();
        b.do_step(k as f64, 1.0).unwrap();
    }
    let (mut xa, mut xb) = ([0.0], [0.0]);
    a.get_real(&[vars::X], &mut xa).unwrap();
    b.get_real(&[vars::X], &mut xb).unwrap();
    assert!(xa[0] > 4.9 && xb[0] < -9.8, "{xa:?} {xb:?}");
}

#[test]
fn panics_become_errors_through_the_c_abi() {
    use crate::abi;
    use crate::types::*;
    let name = std::ffi::CString::new("p").unwrap();
    let g = std::ffi::CString::new(guid()).unwrap();
    // SAFETY: a complete FMI call sequence on one instance created here.
    unsafe {
        let c = abi::instantiate::<Integrator>(name.as_ptr(), FMI2_COSIMULATION, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0);
        assert!(!c.is_null());
        assert_eq!(abi::enter_initialization_mode::<Integrator>(c), fmi2Status::fmi2OK);
        assert_eq!(abi::exit_initialization_mode::<Integrator>(c), fmi2Status::fmi2OK);
        let vr = [vars::PANIC];
        assert_eq!(abi::set_boolean::<Integrator>(c, vr.as_ptr(), 1, [1].as_ptr()), fmi2Status::fmi2OK);
        assert_eq!(abi::do_step::<Integrator>(c, 0.0, 0.01, 0), fmi2Status::fmi2Error);
        assert_eq!(abi::do_step::<Integrator>(c, 0.0, 0.01, 0), fmi2Status::fmi2Error, "error phase");
        assert_eq!(abi::reset::<Integrator>(c), fmi2Status::fmi2OK);
        assert_eq!(abi::get_real::<Integrator>(c, std::ptr::null(), 1, std::ptr::null_mut()), fmi2Status::fmi2Error);
        assert_eq!(abi::do_step::<Integrator>(std::ptr::null_mut(), 0.0, 0.01, 0), fmi2Status::fmi2Error);
        abi::free_instance::<Integrator>(c);
    }
}

/// The same model with one description changed in its table.
#[derive(Clone, Serialize, Deserialize)]
struct Redescribed(Integrator);

const REDESCRIBED: &[Variable] = &{
    let mut v = [vars::VARIABLES[0], vars::VARIABLES[1], vars::VARIABLES[2], vars::VARIABLES[3], vars::VARIABLES[4], vars::VARIABLES[5]];
    v[1].description = "a different description";
    v
};

impl Model for Redescribed {
    const IDENTIFIER: &'static str = "integrator";
    const DESCRIPTION: &'static str = "Test model";
    const VARIABLES: &'static [Variable] = REDESCRIBED;
    fn new(v: &mut Values, e: &Experiment) -> Result<Self, ModelError> {
        Integrator::new(v, e).map(Redescribed)
    }
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        Integrator::restore(fresh.0, stored.0).map(Redescribed)
    }
    fn outputs(&mut self, t: f64, v: &mut Values) -> Result<(), ModelError> {
        self.0.outputs(t, v)
    }
    fn step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        self.0.step(t, h, v)
    }
}

#[test]
fn guid_changes_when_the_interface_changes() {
    assert_eq!(vars::VARIABLES.len(), 6);
    assert_ne!(xml::guid::<Integrator>(), xml::guid::<Redescribed>());
    assert_eq!(xml::guid::<Integrator>(), xml::guid::<Integrator>(), "and is stable otherwise");
    // A binary built from one interface refuses the other's GUID.
    assert!(Instance::<Redescribed>::new("x", true, &xml::guid::<Integrator>(), None, false, Box::new(|_, _, _| {})).is_err());
}

mod clock_vars {
    use crate::Variable;
    crate::variables! {
        T_OUT = Variable::output("t_out", "s", "Time of the last outputs"),
    }
}

/// A model whose step refuses any time but the one its outputs were last computed at (what
/// a model that caches its outputs' work, like the predictive controllers, relies on).
#[derive(Clone, Serialize, Deserialize)]
struct Clock {
    outputs_at: f64,
}

impl Model for Clock {
    const IDENTIFIER: &'static str = "clock";
    const DESCRIPTION: &'static str = "Test model";
    const VARIABLES: &'static [Variable] = clock_vars::VARIABLES;
    fn new(_v: &mut Values, _e: &Experiment) -> Result<Self, ModelError> {
        Ok(Clock { outputs_at: f64::NAN })
    }
    fn restore(fresh: Self, _stored: Self) -> Result<Self, ModelError> {
        Ok(fresh)
    }
    fn outputs(&mut self, t: f64, v: &mut Values) -> Result<(), ModelError> {
        self.outputs_at = t;
        v.set_real(clock_vars::T_OUT, t);
        Ok(())
    }
    fn step(&mut self, t: f64, _h: f64, _v: &mut Values) -> Result<(), ModelError> {
        if t.to_bits() != self.outputs_at.to_bits() {
            return Err(ModelError::new(format!("step from {t:e}, outputs at {:e}", self.outputs_at)));
        }
        Ok(())
    }
}

#[test]
fn the_model_steps_from_its_outputs_time_and_the_instance_follows_the_master() {
    let mut i = Instance::<Clock>::new("c", true, &xml::guid::<Clock>(), None, false, Box::new(|_, _, _| {})).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    // a master counting t = n h, against the instance's t + h: they differ in the last bit at
    // many steps (e.g. 0.07 + 0.01 != 8 * 0.01)
    let h = 0.01;
    let mut differed = 0;
    let mut out = [0.0];
    for n in 0..1000 {
        let t = n as f64 * h;
        i.get_real(&[clock_vars::T_OUT], &mut out).unwrap();
        differed += usize::from(out[0] != t);
        i.do_step(t, h).unwrap_or_else(|e| panic!("step {n}: {e:?}"));
        assert_eq!(i.time(), t + h);
    }
    assert!(differed > 100, "{differed} of 1000 steps had the instance's time differ from the master's");
}

#[test]
fn a_sampled_model_takes_its_period_the_last_step_and_holds_over_slivers_and_steps_back_onto_its_grid() {
    use crate::{Experiment, Sampled, Sampling};
    let s = Sampling::new(0.01, &Experiment { start: 0.0, stop: Some(1.005) }, "T").unwrap();
    assert_eq!(s.step(0.5, 0.009_999_999_999_999_998, "T").unwrap(), Sampled::Sample);
    assert_eq!(s.step(1.0, 0.005, "T").unwrap(), Sampled::Sample, "the shorter last step to the stop time");
    assert_eq!(s.step(0.5, 1e-13, "T").unwrap(), Sampled::Hold, "a sliver");
    assert_eq!(s.step(0.503, 0.007, "T").unwrap(), Sampled::Hold, "back onto the grid at 0.51");
    let e = s.step(0.5, 0.02, "T").unwrap_err().0;
    assert!(e.contains("communication step 0.02 s at t = 0.5 s") && e.contains("set 'T' to the step"), "{e}");
    assert!(s.step(0.5, 0.004, "T").is_err(), "shorter, off the grid, not the last");
    let e = Sampling::new(0.0, &Experiment { start: 0.0, stop: None }, "h").unwrap_err().0;
    assert!(e.contains("'h' must be a positive number of seconds"), "{e}");
}
