//! Importing any FMI 2.0 Co-Simulation FMU: unpack safely, read the model description, check
//! it, load the binary and run instances — through `libloading` and our own declarations of the
//! standard ([`fmi2_sys`]), the ones the export layer implements.
//!
//! Why not the `fmi` crate: its `fmi-sys` runs bindgen at build time (a fresh machine needs
//! ~450 MB of libclang to build the master), and it crashes the host on faulty FMUs (a status
//! outside the standard panics, a logger call with a NULL name or an odd status aborts, a
//! missing symbol panics at the first call). Here every status value is handled, the logger is
//! total, and all 34 symbols are resolved at load.
//!
//! What is checked before any code of the FMU runs (each failure is one error naming the file):
//! the archive checks of [`archive`] (zip, no escaping names, no symlinks, no duplicates, size
//! caps); `modelDescription.xml` exists, is at most 64 MiB, parses, says `fmiVersion="2.0"` and
//! has `<CoSimulation>`; `binaries/linux64/<modelIdentifier>.so` exists. At load: the binary
//! exports the 34 functions, `fmi2GetVersion` is "2.0" and `fmi2GetTypesPlatform` "default".
//! The FMU checks the GUID at instantiation; a NULL instance is reported with its log message.
//!
//! The unpacked folder is owned by [`FmuFile`] and removed when it drops; every [`Slave`]
//! borrows it, so the folder and the binary outlive every instance.
//!
//! An FMU opened [`Hosted::Isolated`] is not loaded into this process at all: each instance
//! runs in a host process of its own ([`remote`]), behind the same [`Slave`].

pub mod archive;
pub mod description;
#[allow(unsafe_code)]
mod ffi;
pub mod remote;

use std::path::{Path, PathBuf};

pub use description::{parse_model_description, Causality, ModelInfo, VarInfo, VarType, Variability};
pub use ffi::{Api, Binary};
use fmi2_sys::fmi2Status;

use crate::logging::LogBook;
use crate::Error;

/// The platform folder this master loads binaries from.
pub const PLATFORM: &str = "linux64";

/// An FMU unpacked into a temporary folder, with its parsed description and loaded binary.
pub struct FmuFile {
    pub path: PathBuf,
    /// How errors name the file (`archive.ssp!/resources/x.fmu` for an archive's; else `path`).
    pub shown: PathBuf,
    pub info: ModelInfo,
    /// Dropped before `dir` (fields drop in order): the library is unloaded, then the folder
    /// is removed.
    binary: Loaded,
    dir: tempfile::TempDir,
}

/// Where an FMU's instances run.
#[derive(Clone, Debug, PartialEq)]
pub enum Hosted {
    /// In this process (the binary is loaded here).
    InProcess,
    /// Each instance in a host process started with `host`, every call watched by `timeout`.
    Isolated { host: remote::Host, timeout: std::time::Duration },
}

enum Loaded {
    Here(ffi::Binary),
    Elsewhere { binary: PathBuf, host: remote::Host, timeout: std::time::Duration },
}

fn err(path: &Path, msg: impl std::fmt::Display) -> Error {
    Error::Import { file: path.to_path_buf(), message: msg.to_string() }
}

impl FmuFile {
    /// Open, check, unpack and load `path` into this process.
    pub fn open(path: &Path) -> Result<FmuFile, Error> {
        FmuFile::open_hosted(path, |_| Ok(Hosted::InProcess))
    }

    /// Open, check and unpack `path`; `hosting` decides from the description where its
    /// instances run (an isolated FMU's binary is only loaded by its hosts).
    pub fn open_hosted(path: &Path, hosting: impl FnOnce(&ModelInfo) -> Result<Hosted, String>) -> Result<FmuFile, Error> {
        let mut archive = archive::Archive::open(path, "FMU")?;
        let xml = archive.read_text("modelDescription.xml")?;
        let info = parse_model_description(&xml).map_err(|e| err(path, e))?;
        let binary_entry = format!("binaries/{PLATFORM}/{}.so", info.identifier);
        if !archive.has(&binary_entry) {
            let found: Vec<String> = archive.names().filter(|n| n.starts_with("binaries/")).map(String::from).collect();
            return Err(err(
                path,
                format!("no {binary_entry} in the archive (binaries found: {})", if found.is_empty() { "none".into() } else { found.join(", ") }),
            ));
        }
        let dir = archive.unpack("cosim-fmu")?;
        let so = dir.path().join(&binary_entry);
        let binary = match hosting(&info).map_err(|e| err(path, e))? {
            Hosted::InProcess => Loaded::Here(ffi::Binary::load_checked(&so).map_err(|e| err(path, e))?),
            Hosted::Isolated { host, timeout } => Loaded::Elsewhere { binary: so, host, timeout },
        };
        Ok(FmuFile { path: path.to_path_buf(), shown: path.to_path_buf(), info, binary, dir })
    }

    /// Do this FMU's instances run in host processes?
    pub fn isolated(&self) -> bool {
        matches!(self.binary, Loaded::Elsewhere { .. })
    }

    /// The folder the archive was unpacked into.
    pub fn unpacked(&self) -> &Path {
        self.dir.path()
    }

    /// Create a Co-Simulation instance (the FMU checks the GUID of the description).
    pub fn instantiate(&self, instance_name: &str) -> Result<Slave<'_>, Error> {
        let resources = archive::file_uri(&self.dir.path().join("resources"));
        let failed = |call: String, why: Option<String>| Error::Call {
            file: self.shown.clone(),
            instance: instance_name.to_string(),
            call,
            status: None,
            time: None,
            detail: why.map(|m| format!(": {m}")).unwrap_or_default(),
        };
        let comp = match &self.binary {
            Loaded::Here(binary) => match binary.instantiate(instance_name, &self.info.guid, &resources, ffi::LogEnv::new(LogBook::new(instance_name))) {
                Ok(comp) => Backend::Here(comp),
                Err((e, log)) => return Err(failed(e, log.with(|b| b.take_last_error()))),
            },
            Loaded::Elsewhere { binary, host, timeout } => match remote::Proxy::spawn(host, binary, instance_name, &self.info.guid, &resources, *timeout) {
                Ok(p) => Backend::Elsewhere(Box::new(p)),
                Err((e, logged)) => return Err(failed(format!("fmi2Instantiate in the FMU's own process: {e}"), logged)),
            },
        };
        Ok(Slave { file: self, name: instance_name.to_string(), comp, stepping: None })
    }
}

/// How `fmi2DoStep` ended when it did not fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepEnd {
    /// fmi2OK or fmi2Warning: the step is done.
    Completed,
    /// fmi2Discard and `fmi2GetBooleanStatus(fmi2Terminated)` says the FMU wants to stop the
    /// simulation (the standard's way to end early, as the Reference-FMUs' Stair does).
    Terminated,
}

/// One running instance of an FMU.
pub struct Slave<'a> {
    pub file: &'a FmuFile,
    pub name: String,
    comp: Backend<'a>,
    /// The step begun by [`Slave::start_step`]: (t, h).
    stepping: Option<(f64, f64)>,
}

/// An instance in this process or in a host process: the same calls either way.
#[allow(clippy::large_enum_variant)] // the in-process component is the hot path: kept inline
enum Backend<'a> {
    Here(ffi::Component<'a>),
    Elsewhere(Box<remote::Proxy>),
}

/// Call the same method on either backend.
macro_rules! on {
    ($b:expr, $m:ident($($a:expr),*)) => {
        match $b {
            Backend::Here(c) => c.$m($($a),*),
            Backend::Elsewhere(p) => p.$m($($a),*),
        }
    };
}

impl Backend<'_> {
    fn take_last_error(&mut self) -> Option<String> {
        match self {
            Backend::Here(c) => c.log.with(|b| b.take_last_error()),
            Backend::Elsewhere(p) => p.log.take_last_error(),
        }
    }
}

impl Slave<'_> {
    /// The error for a call that did not succeed, with the instance's last logged error; for an
    /// isolated instance whose process is gone, why it is gone.
    fn failure(&mut self, call: &str, s: fmi2Status, t: f64, extra: &str) -> Error {
        let why = self.comp.take_last_error().map(|m| format!(": {m}")).unwrap_or_default();
        let (call, status, detail) = match &mut self.comp {
            Backend::Elsewhere(p) => match (p.lost().map(String::from), p.take_failed_call()) {
                (Some(gone), _) => (call.to_string(), None, format!(": {gone}{why}")),
                (None, Some(kept)) => (kept.to_string(), Some(s), format!("{extra}{why}")),
                (None, None) => (call.to_string(), Some(s), format!("{extra}{why}")),
            },
            Backend::Here(_) => (call.to_string(), Some(s), format!("{extra}{why}")),
        };
        Error::Call { file: self.file.shown.clone(), instance: self.name.clone(), call, status, time: t.is_finite().then_some(t), detail }
    }

    fn check(&mut self, call: &str, s: fmi2Status, t: f64) -> Result<(), Error> {
        match s {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            _ => Err(self.failure(call, s, t, "")),
        }
    }

    pub fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        let s = on!(&mut self.comp, setup_experiment(start, stop));
        self.check("fmi2SetupExperiment", s, start)?;
        let s = on!(&mut self.comp, enter_initialization_mode());
        self.check("fmi2EnterInitializationMode", s, start)
    }

    pub fn exit_initialization(&mut self, t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, exit_initialization_mode());
        self.check("fmi2ExitInitializationMode", s, t)
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        let s = on!(&mut self.comp, terminate());
        self.check("fmi2Terminate", s, f64::NAN)
    }

    pub fn reset(&mut self) -> Result<(), Error> {
        let s = on!(&mut self.comp, reset());
        self.check("fmi2Reset", s, f64::NAN)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepEnd, Error> {
        self.start_step(t, h);
        self.finish_step()
    }

    /// Begin `fmi2DoStep`: an isolated instance's host starts stepping at once (so that several
    /// step in parallel); an instance in this process steps in [`Slave::finish_step`].
    pub fn start_step(&mut self, t: f64, h: f64) {
        if let Backend::Elsewhere(p) = &mut self.comp {
            p.post_step(t, h);
        }
        self.stepping = Some((t, h));
    }

    /// End the step [`Slave::start_step`] began.
    pub fn finish_step(&mut self) -> Result<StepEnd, Error> {
        let Some((t, h)) = self.stepping.take() else {
            return Err(self.failure("fmi2DoStep", fmi2Status::fmi2Error, f64::NAN, " (the master finished a step it had not started)"));
        };
        let status = match &mut self.comp {
            Backend::Here(c) => c.do_step(t, h),
            Backend::Elsewhere(p) => p.finish_step(),
        };
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(StepEnd::Completed),
            fmi2Status::fmi2Discard => match on!(&mut self.comp, terminated()) {
                (fmi2Status::fmi2OK | fmi2Status::fmi2Warning, true) => Ok(StepEnd::Terminated),
                (s, _) => {
                    let extra = format!(" and fmi2GetBooleanStatus(fmi2Terminated) gave {} without asking to terminate", s.name());
                    Err(self.failure("fmi2DoStep", fmi2Status::fmi2Discard, t, &extra))
                }
            },
            fmi2Status::fmi2Pending => {
                Err(self.failure("fmi2DoStep", fmi2Status::fmi2Pending, t, " (asynchronous steps are not supported: the FMU declares canRunAsynchronuously?)"))
            }
            s => Err(self.failure("fmi2DoStep", s, t, "")),
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64], t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, get_real(vrs, out));
        self.check("fmi2GetReal", s, t)
    }

    pub fn set_real(&mut self, vrs: &[u32], v: &[f64], t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, set_real(vrs, v));
        self.check("fmi2SetReal", s, t)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32], t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, get_integer(vrs, out));
        self.check("fmi2GetInteger", s, t)
    }

    pub fn set_integer(&mut self, vrs: &[u32], v: &[i32], t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, set_integer(vrs, v));
        self.check("fmi2SetInteger", s, t)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32], t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, get_boolean(vrs, out));
        self.check("fmi2GetBoolean", s, t)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], v: &[i32], t: f64) -> Result<(), Error> {
        let s = on!(&mut self.comp, set_boolean(vrs, v));
        self.check("fmi2SetBoolean", s, t)
    }
}
