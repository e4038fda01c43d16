//! `fmi2-fuzz`: seeded random call sequences of the 34 FMI 2.0 Co-Simulation functions against
//! the built FMUs, with hostile arguments (unknown value references, NaN and infinite values,
//! outputs and fixed parameters set, wrong times and step sizes, unknown log categories, NULL
//! components) and corrupted FMU-state buffers. An oracle of the standard's state machine
//! (FMI 2.0 §4.2.4) says which calls must not return fmi2OK; a crash, a hang (the parent's
//! timeout) or a forbidden fmi2OK is a failure, reported with the sequence's seed.
//!
//! ```text
//! fmi2-fuzz run [--seconds 60] [--fmus quadrotor,pid] [--seed 1] [--memory-mb 2048]
//!     children of `child`, each under a memory limit (ulimit -v) and a timeout
//! fmi2-fuzz child --fmu ID --seed S --sequences N
//!     N sequences in this process; sequence k uses the seed S + k (replay one with
//!     --seed <printed seed> --sequences 1)
//! ```
//! The libraries come from `target/release` (`QUADSIM_LIB_DIR` overrides it).
#![allow(clippy::missing_safety_doc)]

use std::collections::HashMap;
use std::ffi::{c_void, CString};
use std::os::raw::{c_char, c_int};
use std::time::{Duration, Instant};

use fmi2_sys::*;
use quadsim::import::{Api, Binary, Causality, ModelInfo, VarType};

/// splitmix64: small, seedable, good enough to draw calls.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

/// The FMU's library, loaded and its 34 functions resolved by the master's own loader
/// (`cosim::import::Binary`); the fuzzer calls them through [`Binary::api`].
fn load(id: &str) -> Binary {
    let dir = std::env::var_os("QUADSIM_LIB_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/release"));
    let path = dir.join(format!("lib{id}.so"));
    Binary::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A logger for the FMU: records nothing, accepts anything (the C-variadic call passes the
/// pointer arguments as a six-argument call on x86-64 and AArch64 Linux).
unsafe extern "C" fn logger(_env: *mut c_void, _name: fmi2String, _status: c_int, _category: fmi2String, _fmt: fmi2String, _msg: fmi2String) {}

/// The oracle's phases, as a bit set of the phases the instance may be in.
const INST: u8 = 1;
const INIT: u8 = 2;
const STEP: u8 = 4;
const TERM: u8 = 8;
const ERR: u8 = 16;

#[derive(Clone, Copy, Debug)]
struct Known {
    phases: u8,
    /// The instance's time, when it is known.
    time: Option<f64>,
}

struct Fuzz<'a> {
    api: &'a Api,
    info: &'a ModelInfo,
    guid: CString,
    rng: Rng,
    c: fmi2Component,
    now: Known,
    /// FMU states made by this sequence and what the instance was when they were taken.
    states: Vec<(fmi2FMUstate, Known)>,
    /// Serialized states and what they hold.
    bytes: Vec<(Vec<u8>, Known)>,
    calls: u64,
    _callbacks: Box<fmi2CallbackFunctions>,
    name: CString,
}

fn may(k: &Known, allowed: u8) -> bool {
    k.phases & allowed != 0
}

impl Fuzz<'_> {
    fn violation(&self, what: String) -> Result<(), String> {
        Err(format!("{what} (possible phases {:#07b}, time {:?})", self.now.phases, self.now.time))
    }

    /// A call returned `s`: OK only where `allowed`; an error may have put the instance in the
    /// error phase.
    fn check(&mut self, call: &str, s: fmi2Status, allowed: bool) -> Result<bool, String> {
        self.calls += 1;
        if std::env::var_os("FUZZ_TRACE").is_some() {
            eprintln!("{call} -> {} (allowed {allowed}, phases {:#07b}, time {:?})", s.name(), self.now.phases, self.now.time);
        }
        if s == fmi2Status::fmi2OK && !allowed {
            return self.violation(format!("{call} returned fmi2OK where the standard forbids it")).map(|_| false);
        }
        if !s.is_known() {
            return self.violation(format!("{call} returned the non-status {}", s.0)).map(|_| false);
        }
        if s == fmi2Status::fmi2Error {
            self.now.phases |= ERR;
        }
        Ok(s == fmi2Status::fmi2OK || s == fmi2Status::fmi2Warning)
    }

    fn vr(&mut self) -> (u32, Option<&quadsim::import::VarInfo>) {
        let n = self.info.variables.len();
        if self.rng.chance(0.05) {
            let bad = (n + self.rng.below(50)) as u32;
            return (bad, None);
        }
        let v = &self.info.variables[self.rng.below(n)];
        (v.vr, Some(v))
    }

    fn real(&mut self, v: Option<&quadsim::import::VarInfo>) -> f64 {
        let start = v.and_then(|v| v.start.as_deref()).and_then(|s| s.parse().ok()).unwrap_or(0.0);
        match self.rng.below(12) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1e300,
            3 => 1e6,
            4 => -1.0,
            5 => 0.0,
            6 => 1e-12,
            _ => start * (1.0 + 0.1 * (self.rng.below(21) as f64 - 10.0) / 10.0),
        }
    }

    fn instantiate(&mut self, wrong_guid: bool) -> Result<(), String> {
        let guid = if wrong_guid { CString::new("{not-this-fmu}").unwrap() } else { self.guid.clone() };
        let res = CString::new("file:///tmp/fuzz-resources").unwrap();
        let name = if self.rng.chance(0.05) { CString::new("").unwrap() } else { self.name.clone() };
        // SAFETY: valid strings and callbacks living as long as the instance.
        let c = unsafe {
            (self.api.instantiate)(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), res.as_ptr(), &*self._callbacks, 0, self.rng.below(2) as fmi2Boolean)
        };
        self.calls += 1;
        if (wrong_guid || name.as_bytes().is_empty()) && !c.is_null() {
            // SAFETY: the instance just made.
            unsafe { (self.api.free_instance)(c) };
            return self.violation("fmi2Instantiate accepted a wrong GUID or an empty name".into());
        }
        if !c.is_null() {
            self.c = c;
            self.now = Known { phases: INST, time: Some(0.0) };
        }
        Ok(())
    }

    fn free(&mut self) {
        for (s, _) in std::mem::take(&mut self.states) {
            let mut s = s;
            // SAFETY: states made by this instance.
            unsafe { (self.api.free_fmu_state)(self.c, &mut s) };
        }
        if !self.c.is_null() {
            // SAFETY: the live instance, freed once.
            unsafe { (self.api.free_instance)(self.c) };
            self.c = std::ptr::null_mut();
        }
    }

    /// One random call.
    fn call(&mut self) -> Result<(), String> {
        let api = self.api;
        if self.c.is_null() {
            let wrong = self.rng.chance(0.1);
            return self.instantiate(wrong);
        }
        // NULL components must be refused, never crash
        let null = self.rng.chance(0.03);
        let c = if null { std::ptr::null_mut() } else { self.c };
        let k = self.now;
        let nvr = self.rng.below(4);
        macro_rules! ok_if {
            ($name:expr, $status:expr, $allowed:expr) => {{
                let s = $status;
                if null {
                    self.calls += 1;
                    if s == fmi2Status::fmi2OK {
                        return self.violation(format!("{} accepted a NULL component", $name));
                    }
                    false
                } else {
                    self.check($name, s, $allowed)?
                }
            }};
        }
        match self.rng.below(40) {
            0 => {
                // SAFETY: no arguments; the strings are static in the FMU.
                let (a, b) = unsafe { ((api.get_types_platform)(), (api.get_version)()) };
                assert!(!a.is_null() && !b.is_null());
                self.calls += 2;
            }
            1 => {
                let cats = [c"logAll", c"logStatusError", c"logStatusWarning", c"bogusCategory"];
                let chosen: Vec<*const c_char> = (0..nvr).map(|_| self.rng.pick(&cats).as_ptr()).collect();
                let unknown = chosen.iter().any(|p| *p == c"bogusCategory".as_ptr());
                // SAFETY: `chosen` has `nvr` valid strings.
                let s = unsafe { (api.set_debug_logging)(c, 1, chosen.len(), chosen.as_ptr()) };
                ok_if!("fmi2SetDebugLogging", s, !unknown);
            }
            2 | 3 => {
                let start = if self.rng.chance(0.9) { 0.0 } else { self.rng.pick(&[f64::NAN, -5.0, 1e9]) };
                let stop = self.rng.pick(&[10.0, -1.0, f64::NAN, 0.05]);
                let stop_defined = self.rng.below(2) as fmi2Boolean;
                // SAFETY: plain values.
                let s = unsafe { (api.setup_experiment)(c, 0, 0.0, start, stop_defined, stop) };
                let valid = start.is_finite() && (stop_defined == 0 || (stop.is_finite() && stop >= start));
                if ok_if!("fmi2SetupExperiment", s, may(&k, INST) && valid) {
                    self.now.time = Some(start);
                }
            }
            4 | 5 => {
                // SAFETY: the live instance.
                let s = unsafe { (api.enter_initialization_mode)(c) };
                if ok_if!("fmi2EnterInitializationMode", s, may(&k, INST)) {
                    self.now.phases = INIT;
                }
            }
            6 | 7 => {
                // SAFETY: the live instance.
                let s = unsafe { (api.exit_initialization_mode)(c) };
                if ok_if!("fmi2ExitInitializationMode", s, may(&k, INIT)) {
                    self.now.phases = STEP;
                }
            }
            8 => {
                // SAFETY: the live instance.
                let s = unsafe { (api.terminate)(c) };
                if ok_if!("fmi2Terminate", s, may(&k, STEP)) {
                    self.now.phases = TERM;
                }
            }
            9 => {
                // SAFETY: the live instance.
                let s = unsafe { (api.reset)(c) };
                if ok_if!("fmi2Reset", s, true) {
                    self.now = Known { phases: INST, time: Some(0.0) };
                }
            }
            10..=13 => {
                // get: Real, Integer, Boolean, and the String call with no variables
                let picks: Vec<(u32, Option<VarType>)> = (0..nvr)
                    .map(|_| {
                        let (vr, v) = self.vr();
                        (vr, v.map(|v| v.ty))
                    })
                    .collect();
                let vrs: Vec<u32> = picks.iter().map(|p| p.0).collect();
                let ty = self.rng.pick(&[VarType::Real, VarType::Integer, VarType::Boolean, VarType::String]);
                let types_ok = picks.iter().all(|p| p.1 == Some(ty));
                let s = match ty {
                    VarType::Real => {
                        let mut out = vec![0.0; vrs.len()];
                        // SAFETY: arrays of `nvr` elements.
                        unsafe { (api.get_real)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
                    }
                    VarType::Integer => {
                        let mut out = vec![0; vrs.len()];
                        // SAFETY: arrays of `nvr` elements.
                        unsafe { (api.get_integer)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
                    }
                    VarType::Boolean => {
                        let mut out = vec![0; vrs.len()];
                        // SAFETY: arrays of `nvr` elements.
                        unsafe { (api.get_boolean)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
                    }
                    _ => {
                        let mut out = vec![std::ptr::null(); vrs.len()];
                        // SAFETY: arrays of `nvr` elements.
                        unsafe { (api.get_string)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
                    }
                };
                ok_if!("fmi2Get*", s, may(&k, INIT | STEP | TERM | ERR) && types_ok);
            }
            14..=19 => {
                let picks: Vec<(u32, Option<quadsim::import::VarInfo>)> = (0..nvr)
                    .map(|_| {
                        let (vr, v) = self.vr();
                        (vr, v.cloned())
                    })
                    .collect();
                let ty = if self.rng.chance(0.7) { VarType::Real } else { self.rng.pick(&[VarType::Integer, VarType::Boolean, VarType::String]) };
                let vrs: Vec<u32> = picks.iter().map(|p| p.0).collect();
                let reals: Vec<f64> = picks.iter().map(|p| self.real(p.1.as_ref())).collect();
                let ints: Vec<i32> = picks.iter().map(|_| self.rng.pick(&[0, 1, 2, -1, 7, 100_000])).collect();
                // the most permissive reading of the phase set: settable if any possible phase allows it
                let only_step = k.phases & (INST | INIT) == 0;
                let each_ok = picks.iter().enumerate().all(|(i, (_, v))| match v {
                    None => false,
                    Some(v) => {
                        let settable = matches!(v.causality, Causality::Input)
                            || (matches!(v.causality, Causality::Parameter) && (!only_step || v.variability == quadsim::import::Variability::Tunable));
                        let value_ok = match ty {
                            VarType::Real => reals[i].is_finite() && v.min.is_none_or(|lo| reals[i] >= lo) && v.max.is_none_or(|hi| reals[i] <= hi),
                            VarType::Boolean => true,
                            _ => v.min.is_none_or(|lo| ints[i] as f64 >= lo) && v.max.is_none_or(|hi| ints[i] as f64 <= hi),
                        };
                        v.ty == ty && settable && value_ok
                    }
                });
                let s = match ty {
                    // SAFETY: arrays of `nvr` elements.
                    VarType::Real => unsafe { (api.set_real)(c, vrs.as_ptr(), vrs.len(), reals.as_ptr()) },
                    VarType::Integer => unsafe { (api.set_integer)(c, vrs.as_ptr(), vrs.len(), ints.as_ptr()) },
                    VarType::Boolean => unsafe { (api.set_boolean)(c, vrs.as_ptr(), vrs.len(), ints.as_ptr()) },
                    _ => {
                        let strs: Vec<fmi2String> = vrs.iter().map(|_| c"x".as_ptr()).collect();
                        unsafe { (api.set_string)(c, vrs.as_ptr(), vrs.len(), strs.as_ptr()) }
                    }
                };
                ok_if!("fmi2Set*", s, may(&k, INST | INIT | STEP) && each_ok);
            }
            20..=27 => {
                let t = match (k.time, self.rng.below(10)) {
                    (Some(t), 0..=7) => t,
                    (Some(t), 8) => t + self.rng.pick(&[0.5, -0.01, 1e-6]),
                    _ => self.rng.pick(&[0.0, f64::NAN, 1e9]),
                };
                let h = if self.rng.chance(0.85) { 0.01 } else { self.rng.pick(&[0.0, -0.01, f64::NAN, 1e300, 0.005, 0.02, 1e-7]) };
                // SAFETY: plain values.
                let s = unsafe { (api.do_step)(c, t, h, 1) };
                let time_ok = k.time.is_some_and(|now| (t - now).abs() <= 1e-9 + 1e-12 * now.abs());
                if ok_if!("fmi2DoStep", s, may(&k, STEP) && time_ok && h.is_finite() && h > 0.0) {
                    self.now = Known { phases: STEP, time: Some(t + h) };
                }
            }
            28 => {
                let mut state: fmi2FMUstate = std::ptr::null_mut();
                // SAFETY: an out pointer.
                let s = unsafe { (api.get_fmu_state)(c, &mut state) };
                if ok_if!("fmi2GetFMUstate", s, true) && !state.is_null() {
                    self.states.push((state, k));
                }
            }
            29 if !self.states.is_empty() => {
                let (state, known) = self.states[self.rng.below(self.states.len())];
                // SAFETY: a state of this instance.
                let s = unsafe { (api.set_fmu_state)(c, state) };
                if ok_if!("fmi2SetFMUstate", s, true) {
                    self.now = known;
                }
            }
            30 if !self.states.is_empty() => {
                let (state, known) = self.states[self.rng.below(self.states.len())];
                let mut size = 0usize;
                // SAFETY: a state of this instance; an out pointer.
                let s = unsafe { (api.serialized_fmu_state_size)(c, state, &mut size) };
                if ok_if!("fmi2SerializedFMUstateSize", s, true) && size < (64 << 20) {
                    let wrong = self.rng.chance(0.1);
                    let n = if wrong { size + 1 } else { size };
                    let mut buf = vec![0u8; n];
                    // SAFETY: a buffer of `n` bytes.
                    let s = unsafe { (api.serialize_fmu_state)(c, state, buf.as_mut_ptr() as *mut fmi2Byte, n) };
                    if ok_if!("fmi2SerializeFMUstate", s, !wrong) {
                        self.bytes.push((buf, known));
                    }
                }
            }
            31 if !self.bytes.is_empty() => {
                let (mut buf, known) = self.bytes[self.rng.below(self.bytes.len())].clone();
                let corrupt = self.rng.chance(0.7);
                if corrupt {
                    match self.rng.below(4) {
                        0 => buf.truncate(self.rng.below(buf.len())),
                        1 => buf.push(self.rng.below(256) as u8),
                        _ => {
                            for _ in 0..1 + self.rng.below(3) {
                                let p = self.rng.below(buf.len());
                                buf[p] ^= 1 << self.rng.below(8);
                            }
                        }
                    }
                }
                let mut state: fmi2FMUstate = std::ptr::null_mut();
                // SAFETY: a buffer of its length; an out pointer.
                let s = unsafe { (api.deserialize_fmu_state)(c, buf.as_ptr() as *const fmi2Byte, buf.len(), &mut state) };
                if ok_if!("fmi2DeSerializeFMUstate", s, !corrupt) && !state.is_null() {
                    self.states.push((state, known));
                }
            }
            32 if !self.states.is_empty() => {
                let i = self.rng.below(self.states.len());
                let (mut state, known) = self.states.swap_remove(i);
                // SAFETY: a state of this instance, freed once.
                let s = unsafe { (api.free_fmu_state)(c, &mut state) };
                if null {
                    // a NULL component frees nothing: the state stays with what it holds
                    self.states.push((state, known));
                }
                ok_if!("fmi2FreeFMUstate", s, true);
            }
            33 => {
                // the unsupported functions always refuse
                let mut out = [0.0f64; 1];
                // SAFETY: empty arrays and one out value.
                let s = match self.rng.below(4) {
                    0 => unsafe { (api.get_directional_derivative)(c, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null(), out.as_mut_ptr()) },
                    1 => unsafe { (api.set_real_input_derivatives)(c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null()) },
                    2 => unsafe { (api.get_real_output_derivatives)(c, std::ptr::null(), 0, std::ptr::null(), out.as_mut_ptr()) },
                    _ => unsafe { (api.cancel_step)(c) },
                };
                ok_if!("an unsupported function", s, false);
            }
            34 | 35 => {
                let kind = self.rng.below(5) as fmi2StatusKind;
                let s = match self.rng.below(5) {
                    0 => {
                        let mut v = fmi2Status::fmi2OK;
                        // SAFETY: an out pointer.
                        unsafe { (api.get_status)(c, kind, &mut v) }
                    }
                    1 => {
                        let mut v = 0.0;
                        // SAFETY: an out pointer.
                        unsafe { (api.get_real_status)(c, kind, &mut v) }
                    }
                    2 => {
                        let mut v = 0;
                        // SAFETY: an out pointer.
                        unsafe { (api.get_integer_status)(c, kind, &mut v) }
                    }
                    3 => {
                        let mut v = 0;
                        // SAFETY: an out pointer.
                        unsafe { (api.get_boolean_status)(c, kind, &mut v) }
                    }
                    _ => {
                        let mut v: fmi2String = std::ptr::null();
                        // SAFETY: an out pointer.
                        unsafe { (api.get_string_status)(c, kind, &mut v) }
                    }
                };
                ok_if!("fmi2Get*Status", s, may(&k, STEP | TERM));
            }
            36 => {
                self.free();
                self.calls += 1;
            }
            _ => {
                // a typical master: initialise and step a while
                if may(&k, INST) && k.phases == INST {
                    // SAFETY: the live instance.
                    let s = unsafe { (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0) };
                    ok_if!("fmi2SetupExperiment", s, true);
                    self.now.time = Some(0.0);
                }
            }
        }
        Ok(())
    }
}

fn model_info(id: &str) -> ModelInfo {
    let e = bundle::catalog::all().into_iter().find(|e| e.identifier == id).unwrap_or_else(|| panic!("no FMU '{id}'"));
    quadsim::import::parse_model_description(&(e.model_description)()).unwrap()
}

fn child(id: &str, seed: u64, sequences: u64) -> i32 {
    let binary = load(id);
    let api = binary.api();
    let info = model_info(id);
    let callbacks = integration_tests::callbacks(logger, std::ptr::null_mut());
    let mut total = 0u64;
    for k in 0..sequences {
        let s = seed.wrapping_add(k);
        let mut f = Fuzz {
            api,
            info: &info,
            guid: CString::new(info.guid.clone()).unwrap(),
            rng: Rng(s),
            c: std::ptr::null_mut(),
            now: Known { phases: 0, time: None },
            states: Vec::new(),
            bytes: Vec::new(),
            calls: 0,
            _callbacks: Box::new(*callbacks),
            name: CString::new("fuzz").unwrap(),
        };
        let n = 20 + f.rng.below(60);
        for _ in 0..n {
            if let Err(e) = f.call() {
                println!("VIOLATION {id} seed {s}: {e}");
                f.free();
                return 2;
            }
        }
        f.free();
        total += f.calls;
    }
    println!("ok {id} sequences {sequences} calls {total}");
    0
}

/// One FMU's share of the budget: children of `chunk` sequences until `until`.
fn run_fmu(exe: &std::path::Path, id: &str, seed: u64, until: Instant, memory_mb: u64) -> Result<(u64, u64), String> {
    let (mut sequences, mut calls, mut next) = (0u64, 0u64, seed);
    let chunk = 50u64;
    while Instant::now() < until || sequences == 0 {
        let cmd = format!("ulimit -v {}; exec '{}' child --fmu {id} --seed {next} --sequences {chunk}", memory_mb * 1024, exe.display());
        let mut p = std::process::Command::new("sh")
            .arg("-c")
            .arg(&cmd)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .map_err(|e| e.to_string())?;
        let started = Instant::now();
        let status = loop {
            if let Some(st) = p.try_wait().map_err(|e| e.to_string())? {
                break st;
            }
            if started.elapsed() > Duration::from_secs(60) {
                let _ = p.kill();
                return Err(format!(
                    "{id}: HANG: sequences from seed {next} did not finish in 60 s (replay: fmi2-fuzz child --fmu {id} --seed {next} --sequences {chunk})"
                ));
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        let out = p.wait_with_output().map_err(|e| e.to_string())?;
        let text = String::from_utf8_lossy(&out.stdout);
        if !status.success() {
            use std::os::unix::process::ExitStatusExt;
            let why = match status.signal() {
                Some(sig) => format!("CRASH (signal {sig})"),
                None => text
                    .lines()
                    .find(|l| l.starts_with("VIOLATION"))
                    .map(String::from)
                    .unwrap_or_else(|| format!("exit {:?}: {}", status.code(), String::from_utf8_lossy(&out.stderr).trim())),
            };
            return Err(format!("{id}: {why} in the sequences from seed {next} (replay: fmi2-fuzz child --fmu {id} --seed {next} --sequences {chunk})"));
        }
        calls += text.split_whitespace().last().and_then(|n| n.parse::<u64>().ok()).unwrap_or(0);
        sequences += chunk;
        next += chunk;
    }
    Ok((sequences, calls))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let opt = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    match args.get(1).map(String::as_str) {
        Some("child") => {
            let id = opt("--fmu").expect("--fmu ID");
            let seed = opt("--seed").and_then(|s| s.parse().ok()).unwrap_or(1);
            let n = opt("--sequences").and_then(|s| s.parse().ok()).unwrap_or(100);
            std::process::exit(child(&id, seed, n));
        }
        Some("run") => {
            let seconds: f64 = opt("--seconds").and_then(|s| s.parse().ok()).unwrap_or(60.0);
            let seed: u64 = opt("--seed").and_then(|s| s.parse().ok()).unwrap_or(1);
            let memory: u64 = opt("--memory-mb").and_then(|s| s.parse().ok()).unwrap_or(2048);
            let ids: Vec<String> = match opt("--fmus") {
                Some(l) => l.split(',').map(String::from).collect(),
                None => bundle::catalog::all().iter().map(|e| e.identifier.to_string()).collect(),
            };
            let exe = std::env::current_exe().expect("the fuzzer's path");
            let per = seconds / ids.len() as f64;
            let mut failed = false;
            let (mut all_seq, mut all_calls) = (0, 0);
            let mut table: HashMap<String, (u64, u64)> = HashMap::new();
            for id in &ids {
                let until = Instant::now() + Duration::from_secs_f64(per);
                match run_fmu(&exe, id, seed, until, memory) {
                    Ok((s, c)) => {
                        println!("{id:<12} {s:>7} sequences {c:>9} calls  0 crashes  0 hangs  0 forbidden fmi2OK");
                        all_seq += s;
                        all_calls += c;
                        table.insert(id.clone(), (s, c));
                    }
                    Err(e) => {
                        println!("{e}");
                        failed = true;
                    }
                }
            }
            println!("total {all_seq} sequences, {all_calls} calls over {} FMUs", table.len());
            std::process::exit(i32::from(failed));
        }
        _ => {
            eprintln!("usage: fmi2-fuzz run [--seconds 60] [--fmus a,b] [--seed 1] [--memory-mb 2048] | child --fmu ID --seed S --sequences N");
            std::process::exit(2);
        }
    }
}
