//! The master's only unsafe code: load an FMU's shared library with `libloading`, resolve the
//! 34 FMI 2.0 Co-Simulation functions of [`fmi2_sys`], and call them.
//!
//! - Every symbol is resolved when the binary is loaded; a missing one is an error naming it
//!   (never a crash at the first call).
//! - Statuses come back as the `int` the FMU returned ([`fmi2Status`] is a transparent C int):
//!   an unknown value is reported by the safe layer, it cannot be undefined behaviour here.
//! - The logger is the C shim `cosim_fmi2_logger` (`logger.c`, C-variadic), which formats the
//!   message and calls [`log_sink`] with the instance's [`LogEnv`]; the sink accepts NULL
//!   strings and any status, and never unwinds into C.
//! - An instance is freed when its [`Component`] drops, except after `fmi2Fatal` (the standard
//!   forbids every further call then).

use std::ffi::{c_void, CStr, CString};
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::sync::Mutex;

use fmi2_sys::*;
use libloading::Library;

use crate::logging::LogBook;

macro_rules! api {
    ($($field:ident: $ty:ident = $name:literal),+ $(,)?) => {
        /// The 34 resolved functions (all are resolved at load, so that a binary missing one is
        /// refused there; the master calls a subset). Test harnesses and the call-sequence
        /// fuzzer call them directly through [`Binary::api`], with arguments of their choosing.
        #[derive(Clone, Copy)]
        pub struct Api { $(pub $field: $ty),+ }

        impl Api {
            /// Resolve every function; the first missing one is named in the error.
            fn resolve(lib: &Library) -> Result<Api, String> {
                Ok(Api {
                    $($field: {
                        // SAFETY: the symbol is typed with the FMI 2.0 signature of its name
                        // (fmi2-sys); the function pointer is copied out and the library is
                        // kept loaded as long as the pointer is used (`Binary` owns both).
                        let sym = unsafe { lib.get::<$ty>(concat!($name, "\0").as_bytes()) }
                            .map_err(|_| format!("the binary does not export {} (an FMI 2.0 Co-Simulation binary must export all 34 functions)", $name))?;
                        *sym
                    }),+
                })
            }
        }
    };
}

api! {
    get_types_platform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2TerminateTYPE = "fmi2Terminate",
    reset: fmi2ResetTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    get_string: fmi2GetStringTYPE = "fmi2GetString",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    set_string: fmi2SetStringTYPE = "fmi2SetString",
    get_fmu_state: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_fmu_state: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_fmu_state: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    cancel_step: fmi2CancelStepTYPE = "fmi2CancelStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_integer_status: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    get_boolean_status: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    get_string_status: fmi2GetStringStatusTYPE = "fmi2GetStringStatus",
}

extern "C" {
    /// `logger.c`: formats the variadic message and calls the env's sink.
    fn cosim_fmi2_logger(env: fmi2ComponentEnvironment, instance: fmi2String, status: fmi2Status, category: fmi2String, format: fmi2String, ...);
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

unsafe extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    // SAFETY: libc's calloc, as the standard asks of the master.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_memory(p: *mut c_void) {
    // SAFETY: `p` came from `allocate_memory` (or is NULL), as the standard requires.
    unsafe { free(p) }
}

type Sink = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, usize);

/// What the FMU's `componentEnvironment` points to: the sink for `logger.c` first (its C
/// layout), then the instance's log book.
#[repr(C)]
pub struct LogEnv {
    sink: Sink,
    book: Mutex<LogBook>,
}

impl LogEnv {
    pub fn new(book: LogBook) -> Box<LogEnv> {
        Box::new(LogEnv { sink: log_sink, book: Mutex::new(book) })
    }

    /// Run `f` on the log book (a poisoned lock is taken over: a log book is plain data).
    pub fn with<T>(&self, f: impl FnOnce(&mut LogBook) -> T) -> T {
        let mut guard = self.book.lock().unwrap_or_else(|p| p.into_inner());
        f(&mut guard)
    }
}

/// Copy a C string the FMU passed (NULL allowed), lossily as UTF-8.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string that lives across the call.
unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: see the function's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// The Rust end of the logger: total over NULL strings and any status, never unwinds.
unsafe extern "C" fn log_sink(env: *mut c_void, instance: *const c_char, status: c_int, category: *const c_char, message: *const c_char, full_length: usize) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: `env` is the `LogEnv` this module registered for the instance (it outlives
        // the instance); the strings come from the FMU (or the shim) and live across the call.
        let env = unsafe { &*(env as *const LogEnv) };
        let (instance, category, message) = unsafe { (text(instance), text(category), text(message)) };
        env.with(|b| b.record(instance.as_deref(), fmi2Status(status), category.as_deref(), message.as_deref().unwrap_or(""), full_length));
    }));
}

/// A loaded FMU binary with its 34 functions.
pub struct Binary {
    api: Api,
    /// Kept loaded while any function pointer of `api` may be called.
    _lib: Library,
}

impl Binary {
    pub fn load(path: &Path) -> Result<Binary, String> {
        // SAFETY: loading an FMU's binary runs its initialisers: that is what importing an FMU
        // means, and every master does it. The archive checks ran before.
        let lib = unsafe { Library::new(path) }.map_err(|e| format!("cannot load the binary {}: {e}", path.display()))?;
        let api = Api::resolve(&lib)?;
        Ok(Binary { api, _lib: lib })
    }

    /// [`Binary::load`] and the checks of an FMI 2.0 binary: `fmi2GetVersion` is "2.0" and
    /// `fmi2GetTypesPlatform` "default".
    pub fn load_checked(path: &Path) -> Result<Binary, String> {
        let binary = Binary::load(path)?;
        match binary.version().as_deref() {
            Some("2.0") => {}
            other => return Err(format!("fmi2GetVersion returned {other:?}, expected \"2.0\"")),
        }
        match binary.types_platform().as_deref() {
            Some("default") => {}
            other => return Err(format!("fmi2GetTypesPlatform returned {other:?}, expected \"default\"")),
        }
        Ok(binary)
    }

    fn version_string(f: unsafe extern "C" fn() -> *const c_char) -> Option<String> {
        // SAFETY: a function of the FMI 2.0 signature `const char* f(void)`; the string it
        // returns is static in the FMU (NULL handled).
        unsafe { text(f()) }
    }

    /// The raw functions, for callers that drive the FMU themselves (calling them is unsafe:
    /// the caller keeps the FMI 2.0 contracts).
    pub fn api(&self) -> &Api {
        &self.api
    }

    pub fn version(&self) -> Option<String> {
        Self::version_string(self.api.get_version)
    }

    pub fn types_platform(&self) -> Option<String> {
        Self::version_string(self.api.get_types_platform)
    }

    /// `fmi2Instantiate` as Co-Simulation, invisible, logging off; NULL becomes an error (the
    /// FMU's logged reason is in `log`).
    pub fn instantiate(&self, name: &str, guid: &str, resource_uri: &str, log: Box<LogEnv>) -> Result<Component<'_>, (String, Box<LogEnv>)> {
        let cstr = |what: &str, s: &str| CString::new(s).map_err(|_| format!("{what} contains a NUL character"));
        let (name_c, guid_c, res_c) = match (cstr("the instance name", name), cstr("the GUID", guid), cstr("the resource URI", resource_uri)) {
            (Ok(a), Ok(b), Ok(c)) => (a, b, c),
            (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return Err((e, log)),
        };
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(cosim_fmi2_logger),
            allocate_memory: Some(allocate_memory),
            free_memory: Some(free_memory),
            step_finished: None,
            component_environment: &*log as *const LogEnv as *mut c_void,
        });
        // SAFETY: the strings are NUL-terminated and live across the call; the callbacks and
        // the environment are boxed and live as long as the component (the standard lets the
        // FMU keep the callbacks pointer).
        let c = unsafe { (self.api.instantiate)(name_c.as_ptr(), FMI2_COSIMULATION, guid_c.as_ptr(), res_c.as_ptr(), &*callbacks, FMI2_FALSE, FMI2_FALSE) };
        if c.is_null() {
            return Err(("fmi2Instantiate failed (it returned NULL)".into(), log));
        }
        Ok(Component { api: self.api, c, log, _callbacks: callbacks, fatal: false, _binary: std::marker::PhantomData })
    }
}

/// One instance. Every call takes and returns what the standard says; slices must match.
pub struct Component<'a> {
    api: Api,
    c: fmi2Component,
    pub log: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// The FMU returned fmi2Fatal: no further call, not even fmi2FreeInstance.
    fatal: bool,
    /// The binary's functions must outlive the component.
    _binary: std::marker::PhantomData<&'a Binary>,
}

impl Component<'_> {
    fn note(&mut self, s: fmi2Status) -> fmi2Status {
        if s == fmi2Status::fmi2Fatal {
            self.fatal = true;
        }
        s
    }

    /// After fmi2Fatal the standard allows no call at all.
    fn usable(&self) -> Result<(), fmi2Status> {
        if self.fatal {
            Err(fmi2Status::fmi2Fatal)
        } else {
            Ok(())
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: `c` is a live instance of this API.
        let s = unsafe { (self.api.setup_experiment)(self.c, FMI2_FALSE, 0.0, start, stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0)) };
        self.note(s)
    }

    fn call0(&mut self, f: unsafe extern "C" fn(fmi2Component) -> fmi2Status) -> fmi2Status {
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: `c` is a live instance; `f` is one of its zero-argument functions.
        let s = unsafe { f(self.c) };
        self.note(s)
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.call0(self.api.enter_initialization_mode)
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        self.call0(self.api.exit_initialization_mode)
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.call0(self.api.terminate)
    }

    pub fn reset(&mut self) -> fmi2Status {
        self.call0(self.api.reset)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: both arrays have `vrs.len()` elements.
        let s = unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.note(s)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: both arrays have `vrs.len()` elements.
        let s = unsafe { (self.api.get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.note(s)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: both arrays have `vrs.len()` elements.
        let s = unsafe { (self.api.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.note(s)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: both arrays have `vrs.len()` elements.
        let s = unsafe { (self.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.note(s)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: both arrays have `vrs.len()` elements.
        let s = unsafe { (self.api.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.note(s)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: both arrays have `vrs.len()` elements.
        let s = unsafe { (self.api.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.note(s)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        if let Err(s) = self.usable() {
            return s;
        }
        // SAFETY: `c` is a live instance.
        let s = unsafe { (self.api.do_step)(self.c, t, h, FMI2_TRUE) };
        self.note(s)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: (status of the call, the value).
    pub fn terminated(&mut self) -> (fmi2Status, bool) {
        if let Err(s) = self.usable() {
            return (s, false);
        }
        let mut value: fmi2Boolean = FMI2_FALSE;
        // SAFETY: `value` is a valid out pointer.
        let s = unsafe { (self.api.get_boolean_status)(self.c, FMI2_TERMINATED, &mut value) };
        (self.note(s), value != FMI2_FALSE)
    }
}

impl Drop for Component<'_> {
    fn drop(&mut self) {
        if !self.fatal {
            // SAFETY: `c` is a live instance, freed once here. A panic cannot cross: the call is
            // into C and this is the last use.
            unsafe { (self.api.free_instance)(self.c) };
        }
    }
}
