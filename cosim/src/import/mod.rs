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

pub mod archive;
pub mod description;
#[allow(unsafe_code)]
mod ffi;

use std::path::{Path, PathBuf};

pub use description::{parse_model_description, Causality, ModelInfo, VarInfo, VarType};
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
    binary: ffi::Binary,
    dir: tempfile::TempDir,
}

fn err(path: &Path, msg: impl std::fmt::Display) -> Error {
    Error::Import { file: path.to_path_buf(), message: msg.to_string() }
}

impl FmuFile {
    /// Open, check, unpack and load `path`.
    pub fn open(path: &Path) -> Result<FmuFile, Error> {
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
        let binary = ffi::Binary::load(&dir.path().join(&binary_entry)).map_err(|e| err(path, e))?;
        match binary.version().as_deref() {
            Some("2.0") => {}
            other => return Err(err(path, format!("fmi2GetVersion returned {other:?}, expected \"2.0\""))),
        }
        match binary.types_platform().as_deref() {
            Some("default") => {}
            other => return Err(err(path, format!("fmi2GetTypesPlatform returned {other:?}, expected \"default\""))),
        }
        Ok(FmuFile { path: path.to_path_buf(), shown: path.to_path_buf(), info, binary, dir })
    }

    /// The folder the archive was unpacked into.
    pub fn unpacked(&self) -> &Path {
        self.dir.path()
    }

    /// Create a Co-Simulation instance (the FMU checks the GUID of the description).
    pub fn instantiate(&self, instance_name: &str) -> Result<Slave<'_>, Error> {
        let log = ffi::LogEnv::new(LogBook::new(instance_name));
        let resources = archive::file_uri(&self.dir.path().join("resources"));
        match self.binary.instantiate(instance_name, &self.info.guid, &resources, log) {
            Ok(comp) => Ok(Slave { file: self, name: instance_name.to_string(), comp }),
            Err((e, log)) => {
                let why = log.with(|b| b.take_last_error()).map(|m| format!(": {m}")).unwrap_or_default();
                Err(Error::Call { file: self.shown.clone(), instance: instance_name.to_string(), call: e, status: None, time: None, detail: why })
            }
        }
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
    comp: ffi::Component<'a>,
}

impl Slave<'_> {
    /// The error for a call that did not succeed, with the instance's last logged error.
    fn failure(&mut self, call: &str, s: fmi2Status, t: f64, extra: &str) -> Error {
        let why = self.comp.log.with(|b| b.take_last_error()).map(|m| format!(": {m}")).unwrap_or_default();
        Error::Call {
            file: self.file.shown.clone(),
            instance: self.name.clone(),
            call: call.to_string(),
            status: Some(s),
            time: t.is_finite().then_some(t),
            detail: format!("{extra}{why}"),
        }
    }

    fn check(&mut self, call: &str, s: fmi2Status, t: f64) -> Result<(), Error> {
        match s {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            _ => Err(self.failure(call, s, t, "")),
        }
    }

    pub fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        let s = self.comp.setup_experiment(start, stop);
        self.check("fmi2SetupExperiment", s, start)?;
        let s = self.comp.enter_initialization_mode();
        self.check("fmi2EnterInitializationMode", s, start)
    }

    pub fn exit_initialization(&mut self, t: f64) -> Result<(), Error> {
        let s = self.comp.exit_initialization_mode();
        self.check("fmi2ExitInitializationMode", s, t)
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        let s = self.comp.terminate();
        self.check("fmi2Terminate", s, f64::NAN)
    }

    pub fn reset(&mut self) -> Result<(), Error> {
        let s = self.comp.reset();
        self.check("fmi2Reset", s, f64::NAN)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepEnd, Error> {
        match self.comp.do_step(t, h) {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(StepEnd::Completed),
            fmi2Status::fmi2Discard => match self.comp.terminated() {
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
        let s = self.comp.get_real(vrs, out);
        self.check("fmi2GetReal", s, t)
    }

    pub fn set_real(&mut self, vrs: &[u32], v: &[f64], t: f64) -> Result<(), Error> {
        let s = self.comp.set_real(vrs, v);
        self.check("fmi2SetReal", s, t)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32], t: f64) -> Result<(), Error> {
        let s = self.comp.get_integer(vrs, out);
        self.check("fmi2GetInteger", s, t)
    }

    pub fn set_integer(&mut self, vrs: &[u32], v: &[i32], t: f64) -> Result<(), Error> {
        let s = self.comp.set_integer(vrs, v);
        self.check("fmi2SetInteger", s, t)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32], t: f64) -> Result<(), Error> {
        let s = self.comp.get_boolean(vrs, out);
        self.check("fmi2GetBoolean", s, t)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], v: &[i32], t: f64) -> Result<(), Error> {
        let s = self.comp.set_boolean(vrs, v);
        self.check("fmi2SetBoolean", s, t)
    }
}
