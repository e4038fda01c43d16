//! One FMU instance in safe Rust: the FMI 2.0 Co-Simulation state machine, value checks and
//! the FMU state. The C ABI in [`crate::abi`] only converts pointers and calls these methods.
//!
//! State machine (FMI 2.0 §4.2.4, the subset a Co-Simulation slave without asynchronous
//! steps needs): `Instantiated --EnterInitializationMode--> InitializationMode
//! --ExitInitializationMode--> StepComplete --Terminate--> Terminated`; any model failure goes
//! to `Error`; `Reset` returns to `Instantiated` from every phase. A call in a phase where the
//! standard forbids it is refused with `fmi2Error` and a logged reason, and changes nothing.

use serde::{Deserialize, Serialize};

use crate::model::{time_tolerance, Experiment, Model};
use crate::types::fmi2Status;
use crate::values::Values;
use crate::variables::{Causality, Kind, Variable};
use crate::xml;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

/// Why a call did not succeed.
#[derive(Debug, Clone, PartialEq)]
pub enum Fail {
    /// The call was refused (wrong phase, bad arguments); nothing changed.
    Refused(String),
    /// The model failed; the instance is now in the error phase.
    Failed(String),
}

pub type CallResult = Result<fmi2Status, Fail>;

/// Everything that determines the instance's future: this is the FMU state.
#[derive(Clone, Serialize, Deserialize)]
pub struct Core<M> {
    pub phase: Phase,
    pub values: Values,
    pub model: Option<M>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    /// Inputs or parameters changed since the outputs were computed.
    pub dirty: bool,
}

impl<M: Model> Core<M> {
    fn fresh() -> Self {
        Core { phase: Phase::Instantiated, values: Values::from_start(M::VARIABLES), model: None, start_time: 0.0, stop_time: None, time: 0.0, dirty: true }
    }
}

/// A log sink: (status, category, message).
pub type LogFn = Box<dyn FnMut(fmi2Status, &str, &str)>;

const SERIAL_MAGIC: &[u8; 8] = b"FMI2XST2";

/// bincode's options for the FMU state: fixed-width integers (as `bincode::serialize`), a
/// size limit of the buffer's length (a corrupted length field cannot make it allocate
/// more), and no trailing bytes.
fn bincode_options(limit: usize) -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new().with_fixint_encoding().with_limit(limit as u64).reject_trailing_bytes()
}

pub struct Instance<M: Model> {
    pub name: String,
    log: LogFn,
    log_warnings: bool,
    log_all: bool,
    pub core: Core<M>,
    pub resource_dir: Option<std::path::PathBuf>,
}

fn phase_name(p: Phase) -> &'static str {
    match p {
        Phase::Instantiated => "instantiated",
        Phase::InitializationMode => "initialization mode",
        Phase::StepComplete => "step complete",
        Phase::Terminated => "terminated",
        Phase::Error => "error",
    }
}

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate` in safe form: checks the type and the GUID.
    pub fn new(name: &str, co_simulation: bool, guid: &str, resource_location: Option<&str>, logging_on: bool, mut log: LogFn) -> Result<Self, String> {
        let refuse = |log: &mut LogFn, msg: String| {
            log(fmi2Status::fmi2Error, "logStatusError", &msg);
            Err(msg)
        };
        if name.is_empty() {
            return refuse(&mut log, "fmi2Instantiate: instanceName is empty".into());
        }
        if !co_simulation {
            return refuse(&mut log, format!("fmi2Instantiate: {} supports only fmuType fmi2CoSimulation", M::IDENTIFIER));
        }
        let expected = xml::guid::<M>();
        if guid != expected {
            return refuse(
                &mut log,
                format!(
                    "fmi2Instantiate: GUID '{guid}' does not match this binary of {} ('{expected}'): modelDescription.xml and binary are from different builds",
                    M::IDENTIFIER
                ),
            );
        }
        let resource_dir = match resource_location {
            None | Some("") => None,
            Some(uri) => match crate::uri::resource_path(uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    // Our models need no resources: a bad URI is worth a warning, not a refusal.
                    log(fmi2Status::fmi2Warning, "logStatusWarning", &format!("fmi2Instantiate: {e}"));
                    None
                }
            },
        };
        Ok(Instance { name: name.to_owned(), log, log_warnings: logging_on, log_all: logging_on, core: Core::fresh(), resource_dir })
    }

    pub fn phase(&self) -> Phase {
        self.core.phase
    }

    pub fn log(&mut self, status: fmi2Status, msg: &str) {
        let (category, on) = match status {
            fmi2Status::fmi2Error | fmi2Status::fmi2Fatal => ("logStatusError", true),
            fmi2Status::fmi2Warning | fmi2Status::fmi2Discard => ("logStatusWarning", self.log_warnings),
            _ => ("logAll", self.log_all),
        };
        if on {
            (self.log)(status, category, msg);
        }
    }

    /// Turn a call's result into its status, logging why it failed.
    pub fn finish(&mut self, function: &str, result: CallResult) -> fmi2Status {
        let warnings = self.core.values.take_warnings();
        let mut status = match result {
            Ok(s) => s,
            Err(Fail::Refused(msg)) => {
                self.log(fmi2Status::fmi2Error, &format!("{function}: {msg}"));
                fmi2Status::fmi2Error
            }
            Err(Fail::Failed(msg)) => {
                self.core.phase = Phase::Error;
                self.log(fmi2Status::fmi2Error, &format!("{function}: {msg}"));
                fmi2Status::fmi2Error
            }
        };
        for w in warnings {
            self.log(fmi2Status::fmi2Warning, &format!("{function}: {w}"));
            status = status.max(fmi2Status::fmi2Warning);
        }
        for n in self.core.values.take_notes() {
            self.log(fmi2Status::fmi2OK, &format!("{function}: {n}"));
        }
        status
    }

    fn require(&self, allowed: &[Phase]) -> Result<(), Fail> {
        if allowed.contains(&self.core.phase) {
            Ok(())
        } else {
            Err(Fail::Refused(format!("not allowed in phase '{}' of instance '{}'", phase_name(self.core.phase), self.name)))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        for c in categories {
            if !xml::LOG_CATEGORIES.iter().any(|(n, _)| n == c) {
                return Err(Fail::Refused(format!("unknown log category '{c}'")));
            }
        }
        if categories.is_empty() {
            self.log_warnings = on;
            self.log_all = on;
        } else {
            for c in categories {
                match *c {
                    "logStatusWarning" => self.log_warnings = on,
                    "logAll" => {
                        self.log_all = on;
                        self.log_warnings = on;
                    }
                    _ => {} // errors are always logged
                }
            }
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        self.require(&[Phase::Instantiated])?;
        if !start_time.is_finite() {
            return Err(Fail::Refused(format!("startTime {start_time} is not finite")));
        }
        if let Some(stop) = stop_time {
            if !(stop >= start_time && stop.is_finite()) {
                return Err(Fail::Refused(format!("stopTime {stop} must be finite and not before startTime {start_time}")));
            }
        }
        self.core.start_time = start_time;
        self.core.stop_time = stop_time;
        self.core.time = start_time;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.require(&[Phase::Instantiated])?;
        self.core.phase = Phase::InitializationMode;
        self.core.dirty = true;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.require(&[Phase::InitializationMode])?;
        self.core.model = None;
        self.refresh_outputs()?;
        self.core.phase = Phase::StepComplete;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2Terminate`: the outputs are brought up to date first, so that what a master reads
    /// after terminating is the final state, not a stale one.
    pub fn terminate(&mut self) -> CallResult {
        self.require(&[Phase::StepComplete])?;
        self.refresh_outputs()?;
        self.core.phase = Phase::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn reset(&mut self) -> CallResult {
        self.core = Core::fresh();
        Ok(fmi2Status::fmi2OK)
    }

    /// Recompute the outputs if inputs changed (building the model in initialization mode).
    fn refresh_outputs(&mut self) -> Result<(), Fail> {
        let core = &mut self.core;
        if core.model.is_none() || (core.phase == Phase::InitializationMode && core.dirty) {
            let experiment = Experiment { start: core.start_time, stop: core.stop_time };
            core.model = Some(M::new(&mut core.values, &experiment).map_err(|e| Fail::Failed(e.0))?);
            core.dirty = true;
        }
        if core.dirty {
            let model = core.model.as_mut().expect("built above");
            model.outputs(core.time, &mut core.values).map_err(|e| Fail::Failed(e.0))?;
            check_outputs::<M>(&core.values, core.time)?;
            core.dirty = false;
        }
        Ok(())
    }

    fn variable(vr: u32, kind: Kind) -> Result<&'static Variable, Fail> {
        let v = M::VARIABLES.get(vr as usize).ok_or_else(|| Fail::Refused(format!("unknown value reference {vr}")))?;
        if v.kind != kind {
            return Err(Fail::Refused(format!("variable '{}' (value reference {vr}) is {:?}, not {kind:?}", v.name, v.kind)));
        }
        Ok(v)
    }

    /// The phases where `fmi2Get*` (and `fmi2GetString` with no variables) may be called.
    pub(crate) fn require_get(&self) -> Result<(), Fail> {
        self.require(&[Phase::InitializationMode, Phase::StepComplete, Phase::Terminated, Phase::Error])
    }

    /// The phases where `fmi2Get*Status` may be called (FMI 2.0 §4.2.4: after initialization,
    /// not in the error phase).
    pub fn require_status(&self) -> Result<(), Fail> {
        self.require(&[Phase::StepComplete, Phase::Terminated])
    }

    pub(crate) fn get(&mut self, vrs: &[u32], kind: Kind, mut out: impl FnMut(usize, f64)) -> CallResult {
        self.require_get()?;
        for &vr in vrs {
            Self::variable(vr, kind)?;
        }
        if matches!(self.core.phase, Phase::InitializationMode | Phase::StepComplete) {
            self.refresh_outputs()?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, self.core.values.real(vr));
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2Set*`: every value is checked before any is written, so a refused call changes
    /// nothing (FMI 2.0 §2.1.7).
    pub(crate) fn set(&mut self, vrs: &[u32], kind: Kind, value: impl Fn(usize) -> f64) -> CallResult {
        self.require(&[Phase::Instantiated, Phase::InitializationMode, Phase::StepComplete])?;
        let initializing = self.core.phase != Phase::StepComplete;
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::variable(vr, kind)?;
            let x = value(i);
            if v.causality == Causality::Output {
                return Err(Fail::Refused(format!("'{}' is an output and cannot be set", v.name)));
            }
            if !initializing && !v.settable_after_init() {
                return Err(Fail::Refused(format!("'{}' is a fixed parameter and cannot be changed after initialization", v.name)));
            }
            check_value(v, x).map_err(Fail::Failed)?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.core.values.set_real(vr, value(i));
        }
        if !vrs.is_empty() {
            self.core.dirty = true;
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.get(vrs, Kind::Real, |i, x| out[i] = x)
    }
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.get(vrs, Kind::Integer, |i, x| out[i] = x as i32)
    }
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> CallResult {
        self.get(vrs, Kind::Boolean, |i, x| out[i] = x != 0.0)
    }
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set(vrs, Kind::Real, |i| values[i])
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set(vrs, Kind::Integer, |i| f64::from(values[i]))
    }
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> CallResult {
        self.set(vrs, Kind::Boolean, |i| if values[i] { 1.0 } else { 0.0 })
    }

    /// `fmi2DoStep`: advance from `t` (which must be the instance's time, to
    /// [`time_tolerance`]) by `h`.
    ///
    /// The model steps from the instance's time, the one its outputs were computed at: a
    /// master's `t` may differ from it by rounding (ours counts `t = start + n h`, the instance
    /// adds `t + h`), and a model that caches what it computed for its outputs (the predictive
    /// controllers' command) must find the same time in the step, not solve again. The
    /// instance's time then becomes the master's `t + h`, so that the two never drift apart.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.require(&[Phase::StepComplete])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::Refused(format!("communicationStepSize {h} must be positive and finite")));
        }
        let now = self.core.time;
        if !t.is_finite() || (t - now).abs() > time_tolerance(now) {
            return Err(Fail::Refused(format!("currentCommunicationPoint {t} does not match the instance's time {now}")));
        }
        if !(t + h).is_finite() {
            return Err(Fail::Refused(format!("t + h = {} is not finite", t + h)));
        }
        let core = &mut self.core;
        let model = core.model.as_mut().expect("built at initialization");
        model.step(now, h, &mut core.values).map_err(|e| Fail::Failed(format!("at t = {}: {}", fmi2_sys::Time(t), e.0)))?;
        core.time = t + h;
        // the outputs at t + h are computed when first read: a Gauss-Seidel master sets the new
        // inputs first, so a feedthrough model computes them once per step, not twice
        core.dirty = true;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn time(&self) -> f64 {
        self.core.time
    }

    pub fn get_state(&self) -> Core<M> {
        self.core.clone()
    }

    pub fn set_state(&mut self, state: &Core<M>) -> CallResult {
        self.core = state.clone();
        Ok(fmi2Status::fmi2OK)
    }

    /// Bytes of a state: a magic, the model identifier and GUID, the state itself, and a
    /// CRC-32 of everything before it.
    pub fn serialize_state(state: &Core<M>) -> Result<Vec<u8>, Fail> {
        use bincode::Options;
        let mut bytes = Vec::new();
        bytes.extend_from_slice(SERIAL_MAGIC);
        let header = format!("{}\n{}\n", M::IDENTIFIER, xml::guid::<M>());
        bytes.extend_from_slice(&(header.len() as u32).to_le_bytes());
        bytes.extend_from_slice(header.as_bytes());
        bincode_options(usize::MAX).serialize_into(&mut bytes, state).map_err(|e| Fail::Refused(format!("cannot serialize the FMU state: {e}")))?;
        let crc = crc32fast::hash(&bytes);
        bytes.extend_from_slice(&crc.to_le_bytes());
        Ok(bytes)
    }

    /// The state of `bytes`, only if it is whole (checksum, no trailing bytes) and valid: the
    /// values pass the table's checks, and the model is one `new` and [`Model::restore`] accept.
    pub fn deserialize_state(bytes: &[u8]) -> Result<Core<M>, Fail> {
        use bincode::Options;
        let bad = |why: &str| Fail::Refused(format!("serialized FMU state refused: {why}"));
        let body_len = bytes.len().checked_sub(4).ok_or_else(|| bad("truncated"))?;
        let (body, crc) = bytes.split_at(body_len);
        if crc32fast::hash(body).to_le_bytes() != crc {
            return Err(bad("checksum mismatch (corrupted or truncated)"));
        }
        let rest = body.strip_prefix(SERIAL_MAGIC.as_slice()).ok_or_else(|| bad("not a state of this layer"))?;
        let len = u32::from_le_bytes(rest.get(..4).ok_or_else(|| bad("truncated"))?.try_into().expect("4 bytes")) as usize;
        let header = rest.get(4..4usize.saturating_add(len)).ok_or_else(|| bad("truncated"))?;
        let expected = format!("{}\n{}\n", M::IDENTIFIER, xml::guid::<M>());
        if header != expected.as_bytes() {
            return Err(bad(&format!("it belongs to another FMU or build (expected {})", M::IDENTIFIER)));
        }
        let payload = &rest[4 + len..];
        let core: Core<M> = bincode_options(payload.len()).deserialize(payload).map_err(|e| bad(&format!("corrupt ({e})")))?;
        Self::validate(core).map_err(|why| bad(&why))
    }

    /// Accept a stored state only as `new` and `restore` would build it.
    fn validate(mut core: Core<M>) -> Result<Core<M>, String> {
        if core.values.len() != M::VARIABLES.len() {
            return Err("wrong number of variables".into());
        }
        for (vr, v) in M::VARIABLES.iter().enumerate() {
            let x = core.values.real(vr as u32);
            if v.causality == Causality::Output {
                if !x.is_finite() {
                    return Err(format!("output '{}' = {x} is not finite", v.name));
                }
            } else {
                check_value(v, x)?;
            }
        }
        if !(core.start_time.is_finite() && core.time.is_finite() && core.time >= core.start_time) {
            return Err(format!("times (start {}, now {}) are not finite or out of order", core.start_time, core.time));
        }
        if let Some(stop) = core.stop_time {
            if !(stop.is_finite() && stop >= core.start_time) {
                return Err(format!("stop time {stop} is not finite or before the start"));
            }
        }
        match (core.phase, core.model.take()) {
            (Phase::Instantiated, Some(_)) => return Err("a model in the instantiated phase".into()),
            (Phase::StepComplete | Phase::Terminated, None) => return Err("no model after initialization".into()),
            (_, Some(stored)) => {
                let experiment = Experiment { start: core.start_time, stop: core.stop_time };
                let fresh = M::new(&mut core.values.clone(), &experiment).map_err(|e| format!("its parameters are refused: {e}"))?;
                core.model = Some(M::restore(fresh, stored).map_err(|e| e.0)?);
            }
            (_, None) => {}
        }
        // outputs are recomputed before they are next read
        core.dirty = true;
        Ok(core)
    }
}

/// The checks every value of a variable passes (integral for Integer and Boolean, finite, in
/// range); the message names the variable.
fn check_value(v: &Variable, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("non-finite value {x} for '{}' rejected", v.name));
    }
    if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
        return Err(format!(
            "value {x} for '{}' outside its range [{}, {}] ({})",
            v.name,
            v.min.map_or("-inf".into(), xml::format_real),
            v.max.map_or("inf".into(), xml::format_real),
            v.unit
        ));
    }
    let integral = match v.kind {
        Kind::Real => true,
        Kind::Integer => x.fract() == 0.0 && x.abs() <= i32::MAX as f64,
        Kind::Boolean => x == 0.0 || x == 1.0,
    };
    if !integral {
        return Err(format!("value {x} for {:?} variable '{}' is not one of its values", v.kind, v.name));
    }
    Ok(())
}

fn check_outputs<M: Model>(values: &Values, t: f64) -> Result<(), Fail> {
    for (vr, v) in M::VARIABLES.iter().enumerate() {
        if v.causality == Causality::Output && !values.real(vr as u32).is_finite() {
            return Err(Fail::Failed(format!("output '{}' is not finite at t = {}", v.name, fmi2_sys::Time(t))));
        }
    }
    Ok(())
}
