//! The typed error of the co-simulation master. Each variant says what kind of thing failed
//! and keeps its parts (file, instance, call, time); `Display` is the one-line message people
//! read, the same for every caller: `file: instance 'name': call returned status at t = … s:
//! the FMU's last logged error`.

use std::path::PathBuf;

use fmi2_sys::fmi2Status;

#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The scenario or the run's settings are not valid (parse, composition, a reference to an
    /// unknown instance or variable, a value out of range). Nothing ran.
    Scenario(String),
    /// An FMU archive, its modelDescription.xml or its binary was refused before its code ran
    /// (archive checks, missing functions, wrong version).
    Import { file: PathBuf, message: String },
    /// An FMU call did not succeed (instantiation, initialisation, a step, a get or set): the
    /// status it returned (none when the master refused what it returned, e.g. a non-finite
    /// output), the time when known, and the detail with the FMU's last logged error.
    Call { file: PathBuf, instance: String, call: String, status: Option<fmi2Status>, time: Option<f64>, detail: String },
    /// Writing results failed (`path`).
    Output { path: PathBuf, message: String },
    /// The run stopped on `error` after writing `rows` rows to `results` (kept).
    Kept { error: Box<Error>, rows: u64, results: PathBuf },
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Scenario(m) => f.write_str(m),
            Error::Import { file, message } => write!(f, "{}: {message}", file.display()),
            Error::Call { file, instance, call, status, time, detail } => {
                write!(f, "{}: instance '{instance}': {call}", file.display())?;
                if let Some(s) = status {
                    write!(f, " returned {}", s.name())?;
                }
                if let Some(t) = time {
                    write!(f, " at t = {} s", fmi2_sys::Time(*t))?;
                }
                f.write_str(detail)
            }
            Error::Output { path, message } => write!(f, "{}: {message}", path.display()),
            Error::Kept { error, rows, results } => write!(f, "{error} ({rows} rows kept in {})", results.display()),
        }
    }
}

impl std::error::Error for Error {}

impl Error {
    /// The same error naming `shown` where it names the file `real` (an archive's entry).
    pub fn shown_as(self, real: &std::path::Path, shown: &std::path::Path) -> Error {
        let name = |file: PathBuf| if file == real { shown.to_path_buf() } else { file };
        let text = |m: String| m.replace(&real.display().to_string(), &shown.display().to_string());
        match self {
            Error::Import { file, message } => Error::Import { file: name(file), message: text(message) },
            Error::Call { file, instance, call, status, time, detail } => Error::Call { file: name(file), instance, call, status, time, detail: text(detail) },
            Error::Scenario(m) => Error::Scenario(text(m)),
            e => e,
        }
    }
}

/// Plain messages are scenario errors (the checks of [`crate::scenario`] and [`crate::sim`]).
impl From<String> for Error {
    fn from(m: String) -> Error {
        Error::Scenario(m)
    }
}

/// For callers that carry errors as text.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

impl Error {
    /// The instance the error is about, if it is an FMU call's.
    pub fn instance(&self) -> Option<&str> {
        match self {
            Error::Call { instance, .. } => Some(instance),
            Error::Kept { error, .. } => error.instance(),
            _ => None,
        }
    }
}
