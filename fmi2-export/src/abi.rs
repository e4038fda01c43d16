//! The C ABI: the 34 FMI 2.0 Co-Simulation functions as generic Rust functions. The
//! [`crate::export_fmu!`] macro stamps `#[no_mangle] extern "C"` wrappers around them in a
//! leaf cdylib, so library crates never carry the symbols.
//!
//! Every function catches panics (a panicking model puts the instance into the error phase
//! and returns `fmi2Error`), checks its pointers, and converts to the safe [`Instance`] API.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{CallResult, Core, Fail, Instance, Phase};
use crate::model::Model;
use crate::types::*;

const MAGIC: u64 = 0x464d_4932_4558_5054; // "FMI2EXPT"

/// What `fmi2Component` points to.
#[repr(C)]
pub struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Logger that calls the master's C-variadic callback as `logger(env, name, status, category, "%s", msg)`.
fn c_logger(functions: fmi2CallbackFunctions, name: CString) -> crate::instance::LogFn {
    Box::new(move |status, category, msg| {
        if let Some(logger) = functions.logger {
            let category = CString::new(category.replace('\0', " ")).unwrap_or_default();
            let msg = CString::new(msg.replace('\0', " ")).unwrap_or_default();
            // SAFETY: the callback and environment were provided by the master for this
            // instance; all strings are NUL-terminated and live across the call.
            unsafe { logger(functions.component_environment, name.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), msg.as_ptr()) };
        }
    })
}

unsafe fn opt_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the standard requires NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// A string argument: NULL, UTF-8 text, or bytes that are not UTF-8 (shown lossily).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string that lives across the call.
unsafe fn text_arg<'a>(p: fmi2String) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: see the function's contract.
    let c = unsafe { CStr::from_ptr(p) };
    c.to_str().map(Some).map_err(|_| c.to_string_lossy().into_owned())
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: pointers come from the master; each is checked for NULL first.
        let functions = if functions.is_null() {
            fmi2CallbackFunctions { logger: None, allocate_memory: None, free_memory: None, step_finished: None, component_environment: std::ptr::null_mut() }
        } else {
            unsafe { *functions }
        };
        let (name, not_utf8) = match unsafe { text_arg(instance_name) } {
            Ok(n) => (n.unwrap_or(""), None),
            Err(lossy) => ("", Some(lossy)),
        };
        let cname = CString::new(if name.is_empty() { M::IDENTIFIER } else { name }).unwrap_or_default();
        let mut log = c_logger(functions, cname);
        if let Some(lossy) = not_utf8 {
            log(fmi2Status::fmi2Error, "logStatusError", &format!("fmi2Instantiate: instanceName {lossy:?} is not UTF-8 text"));
            return std::ptr::null_mut();
        }
        let guid = unsafe { opt_str(guid) }.unwrap_or("");
        let resources = unsafe { opt_str(resource_location) };
        match Instance::<M>::new(name, fmu_type == FMI2_COSIMULATION, guid, resources, logging_on != 0, log) {
            Ok(instance) => Box::into_raw(Box::new(Component { magic: MAGIC, instance })) as fmi2Component,
            Err(_) => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` was returned by `instantiate::<M>` and is freed once.
        let comp = unsafe { Box::from_raw(c as *mut Component<M>) };
        if comp.magic == MAGIC {
            drop(comp);
        } else {
            std::mem::forget(comp);
        }
    }));
}

/// Run `f` on the instance behind `c`, catching panics and logging failures.
unsafe fn with<M: Model>(c: fmi2Component, function: &str, f: impl FnOnce(&mut Instance<M>) -> CallResult) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: a non-NULL component must come from `instantiate::<M>`; the magic catches
    // some misuse (a freed or foreign pointer) before anything is touched.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    if comp.magic != MAGIC {
        return fmi2Status::fmi2Error;
    }
    let inst = &mut comp.instance;
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(result) => inst.finish(function, result),
        Err(panic) => {
            let msg = panic_message(panic.as_ref());
            inst.finish(function, Err(Fail::Failed(format!("internal error (panic): {msg}"))))
        }
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], Fail> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(Fail::Refused("NULL array pointer".into()))
    } else {
        // SAFETY: the master passes arrays of `n` elements.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], Fail> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(Fail::Refused("NULL array pointer".into()))
    } else {
        // SAFETY: the master passes arrays of `n` elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn set_debug_logging<M: Model>(c: fmi2Component, on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetDebugLogging", |inst| {
            let cats = slice(categories, n)?;
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                names.push(opt_str(p).ok_or_else(|| Fail::Refused("NULL or non-UTF-8 category".into()))?);
            }
            inst.set_debug_logging(on != 0, &names)
        })
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2SetupExperiment", |inst| inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))) }
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode()) }
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode()) }
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2Terminate", |i| i.terminate()) }
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2Reset", |i| i.reset()) }
}

pub unsafe fn get_real<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2GetReal", |i| i.get_real(slice(vr, n)?, slice_mut(value, n)?)) }
}

pub unsafe fn get_integer<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Integer) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2GetInteger", |i| i.get_integer(slice(vr, n)?, slice_mut(value, n)?)) }
}

pub unsafe fn get_boolean<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Boolean) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetBoolean", |i| {
            let out = slice_mut(value, n)?;
            i.get(slice(vr, n)?, crate::Kind::Boolean, |k, x| out[k] = if x != 0.0 { FMI2_TRUE } else { FMI2_FALSE })
        })
    }
}

/// Our models have no String variables: a call with none follows the state machine of the
/// other getters and succeeds; a value reference is refused.
pub unsafe fn get_string<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, _value: *mut fmi2String) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetString", |i| {
            i.require_get()?;
            match slice(vr, n)?.first() {
                None => Ok(fmi2Status::fmi2OK),
                Some(vr) => Err(Fail::Refused(format!("value reference {vr} is not a String variable ({} has none)", M::IDENTIFIER))),
            }
        })
    }
}

pub unsafe fn set_real<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2SetReal", |i| i.set_real(slice(vr, n)?, slice(value, n)?)) }
}

pub unsafe fn set_integer<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Integer) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2SetInteger", |i| i.set_integer(slice(vr, n)?, slice(value, n)?)) }
}

pub unsafe fn set_boolean<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Boolean) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetBoolean", |i| {
            let values = slice(value, n)?;
            i.set(slice(vr, n)?, crate::Kind::Boolean, |k| if values[k] != 0 { 1.0 } else { 0.0 })
        })
    }
}

pub unsafe fn set_string<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, _value: *const fmi2String) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetString", |i| {
            // the setters' phases, with nothing to set
            i.set(&[], crate::Kind::Real, |_| 0.0)?;
            match slice(vr, n)?.first() {
                None => Ok(fmi2Status::fmi2OK),
                Some(vr) => Err(Fail::Refused(format!("value reference {vr} is not a String variable ({} has none)", M::IDENTIFIER))),
            }
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetFMUstate", |i| {
            if state.is_null() {
                return Err(Fail::Refused("FMUstate pointer is NULL".into()));
            }
            let snapshot = i.get_state();
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
            } else {
                // SAFETY: a non-NULL state was allocated by this function for this model.
                *(*state as *mut Core<M>) = snapshot;
            }
            Ok(fmi2Status::fmi2OK)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetFMUstate", |i| {
            if state.is_null() {
                return Err(Fail::Refused("FMUstate is NULL".into()));
            }
            // SAFETY: states are allocated by get/deserialize for this model type.
            i.set_state(&*(state as *const Core<M>))
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2FreeFMUstate", |_| {
            if !state.is_null() && !(*state).is_null() {
                // SAFETY: allocated by get/deserialize as Box<Core<M>>, freed once.
                drop(Box::from_raw(*state as *mut Core<M>));
                *state = std::ptr::null_mut();
            }
            Ok(fmi2Status::fmi2OK)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SerializedFMUstateSize", |_| {
            if state.is_null() || size.is_null() {
                return Err(Fail::Refused("NULL FMUstate or size pointer".into()));
            }
            *size = Instance::<M>::serialize_state(&*(state as *const Core<M>))?.len();
            Ok(fmi2Status::fmi2OK)
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SerializeFMUstate", |_| {
            if state.is_null() {
                return Err(Fail::Refused("FMUstate is NULL".into()));
            }
            let data = Instance::<M>::serialize_state(&*(state as *const Core<M>))?;
            if data.len() != size {
                return Err(Fail::Refused(format!("buffer of {size} bytes, state needs {}", data.len())));
            }
            slice_mut(bytes as *mut u8, size)?.copy_from_slice(&data);
            Ok(fmi2Status::fmi2OK)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2DeSerializeFMUstate", |_| {
            if state.is_null() {
                return Err(Fail::Refused("FMUstate pointer is NULL".into()));
            }
            let core = Instance::<M>::deserialize_state(slice(bytes as *const u8, size)?)?;
            *state = Box::into_raw(Box::new(core)) as fmi2FMUstate;
            Ok(fmi2Status::fmi2OK)
        })
    }
}

/// The functions this layer does not provide: logged, `fmi2Error`.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    unsafe { with::<M>(c, function, |_| Err(Fail::Refused(format!("not supported: {why}")))) }
}

pub unsafe fn do_step<M: Model>(c: fmi2Component, t: fmi2Real, h: fmi2Real, _no_prior: fmi2Boolean) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2DoStep", |i| i.do_step(t, h)) }
}

pub unsafe fn get_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetStatus", |i| {
            i.require_status()?;
            if kind == FMI2_DO_STEP_STATUS && !value.is_null() {
                // Steps are synchronous: the last one has completed.
                *value = if i.phase() == Phase::Error { fmi2Status::fmi2Error } else { fmi2Status::fmi2OK };
                return Ok(fmi2Status::fmi2OK);
            }
            Ok(fmi2Status::fmi2Discard)
        })
    }
}

pub unsafe fn get_real_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetRealStatus", |i| {
            i.require_status()?;
            if kind == FMI2_LAST_SUCCESSFUL_TIME && !value.is_null() {
                *value = i.time();
                return Ok(fmi2Status::fmi2OK);
            }
            Ok(fmi2Status::fmi2Discard)
        })
    }
}

pub unsafe fn get_integer_status<M: Model>(c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2Integer) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetIntegerStatus", |i| {
            i.require_status()?;
            Ok(fmi2Status::fmi2Discard)
        })
    }
}

pub unsafe fn get_boolean_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetBooleanStatus", |i| {
            i.require_status()?;
            if kind == FMI2_TERMINATED && !value.is_null() {
                *value = FMI2_FALSE; // the slave never asks to end the simulation
                return Ok(fmi2Status::fmi2OK);
            }
            Ok(fmi2Status::fmi2Discard)
        })
    }
}

pub unsafe fn get_string_status<M: Model>(c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2String) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetStringStatus", |i| {
            i.require_status()?;
            Ok(fmi2Status::fmi2Discard)
        })
    }
}

/// Stamp the 34 FMI 2.0 Co-Simulation functions for model type `$m`. Use it exactly once,
/// in a leaf `cdylib` crate: `fmi2_export::export_fmu!(my_crate::MyModel);`
#[macro_export]
macro_rules! export_fmu {
    ($m:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use std::os::raw::c_char;
            use $crate::abi;
            use $crate::types::*;
            type M = $m;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, cats: *const fmi2String) -> fmi2Status {
                unsafe { abi::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { abi::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { abi::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                t0: fmi2Real,
                sd: fmi2Boolean,
                t1: fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::setup_experiment::<M>(c, td, tol, t0, sd, t1) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { abi::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { abi::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { abi::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Real) -> fmi2Status {
                unsafe { abi::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Integer) -> fmi2Status {
                unsafe { abi::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Boolean) -> fmi2Status {
                unsafe { abi::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2String) -> fmi2Status {
                unsafe { abi::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Real) -> fmi2Status {
                unsafe { abi::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Integer) -> fmi2Status {
                unsafe { abi::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Boolean) -> fmi2Status {
                unsafe { abi::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2String) -> fmi2Status {
                unsafe { abi::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, s: fmi2FMUstate, size: *mut usize) -> fmi2Status {
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, s: fmi2FMUstate, b: *mut fmi2Byte, size: usize) -> fmi2Status {
                unsafe { abi::serialize_fmu_state::<M>(c, s, b, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, b: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { abi::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _z: *const fmi2ValueReference,
                _nz: usize,
                _dv: *const fmi2Real,
                _dz: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::unsupported::<M>(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::unsupported::<M>(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, np: fmi2Boolean) -> fmi2Status {
                unsafe { abi::do_step::<M>(c, t, h, np) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { abi::unsupported::<M>(c, "fmi2CancelStep", "steps are synchronous (canRunAsynchronuously=\"false\")") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Status) -> fmi2Status {
                unsafe { abi::get_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status {
                unsafe { abi::get_real_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Integer) -> fmi2Status {
                unsafe { abi::get_integer_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Boolean) -> fmi2Status {
                unsafe { abi::get_boolean_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2String) -> fmi2Status {
                unsafe { abi::get_string_status::<M>(c, k, v) }
            }
            // every stamped function has the shared declaration's signature
            const _: () = {
                let _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
                let _: fmi2GetVersionTYPE = fmi2GetVersion;
                let _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
                let _: fmi2InstantiateTYPE = fmi2Instantiate;
                let _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
                let _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
                let _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
                let _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
                let _: fmi2TerminateTYPE = fmi2Terminate;
                let _: fmi2ResetTYPE = fmi2Reset;
                let _: fmi2GetRealTYPE = fmi2GetReal;
                let _: fmi2GetIntegerTYPE = fmi2GetInteger;
                let _: fmi2GetBooleanTYPE = fmi2GetBoolean;
                let _: fmi2GetStringTYPE = fmi2GetString;
                let _: fmi2SetRealTYPE = fmi2SetReal;
                let _: fmi2SetIntegerTYPE = fmi2SetInteger;
                let _: fmi2SetBooleanTYPE = fmi2SetBoolean;
                let _: fmi2SetStringTYPE = fmi2SetString;
                let _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
                let _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
                let _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
                let _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
                let _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
                let _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
                let _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
                let _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
                let _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
                let _: fmi2DoStepTYPE = fmi2DoStep;
                let _: fmi2CancelStepTYPE = fmi2CancelStep;
                let _: fmi2GetStatusTYPE = fmi2GetStatus;
                let _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
                let _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
                let _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
                let _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
            };
        }
    };
}

/// The names of the 34 functions [`export_fmu!`] stamps (checked against the binaries in tests).
pub use fmi2_sys::FUNCTION_NAMES;
