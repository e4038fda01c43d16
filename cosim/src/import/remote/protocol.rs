//! The messages between the master and an FMU host (bincode over the [`super::channel`]).
//!
//! A request is a list of FMI calls the host makes in order, stopping after the first whose
//! status is neither `fmi2OK` nor `fmi2Warning`; the reply has one answer per call made and the
//! messages the FMU logged meanwhile. After an `fmi2DoStep` that returns `fmi2Discard` the host
//! also asks `fmi2GetBooleanStatus(fmi2Terminated)`, which the master would ask next.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::logging::Message;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Call {
    /// Load the binary (with the version checks of an in-process load) and instantiate it.
    Open {
        binary: PathBuf,
        instance: String,
        guid: String,
        resources: String,
    },
    SetupExperiment {
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    SetReal(Vec<u32>, Vec<f64>),
    SetInteger(Vec<u32>, Vec<i32>),
    SetBoolean(Vec<u32>, Vec<i32>),
    GetReal(Vec<u32>),
    GetInteger(Vec<u32>),
    GetBoolean(Vec<u32>),
    DoStep {
        t: f64,
        h: f64,
    },
    Terminated,
    /// Free the instance and end the host.
    Quit,
}

impl Call {
    /// The FMI function the call is (for messages).
    pub fn name(&self) -> &'static str {
        match self {
            Call::Open { .. } => "fmi2Instantiate",
            Call::SetupExperiment { .. } => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::SetReal(..) => "fmi2SetReal",
            Call::SetInteger(..) => "fmi2SetInteger",
            Call::SetBoolean(..) => "fmi2SetBoolean",
            Call::GetReal(..) => "fmi2GetReal",
            Call::GetInteger(..) => "fmi2GetInteger",
            Call::GetBoolean(..) => "fmi2GetBoolean",
            Call::DoStep { .. } => "fmi2DoStep",
            Call::Terminated => "fmi2GetBooleanStatus",
            Call::Quit => "fmi2FreeInstance",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Answer {
    /// The status the FMU returned.
    Status(i32),
    Reals(i32, Vec<f64>),
    Ints(i32, Vec<i32>),
    Flag(i32, bool),
    /// `Open`: `Err` says why the binary could not be loaded or instantiated.
    Opened(Result<(), String>),
}

impl Answer {
    /// The FMI status of the answer (`Opened`: OK or Error).
    pub fn status(&self) -> i32 {
        match self {
            Answer::Status(s) | Answer::Reals(s, _) | Answer::Ints(s, _) | Answer::Flag(s, _) => *s,
            Answer::Opened(r) => {
                if r.is_ok() {
                    0
                } else {
                    3
                }
            }
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Reply {
    pub answers: Vec<Answer>,
    pub logs: Vec<Message>,
    /// Messages logged beyond what one reply carries.
    pub dropped_logs: u64,
}

/// Whether a status lets the host go on with the next call of a request.
pub fn goes_on(status: i32) -> bool {
    status == 0 || status == 1
}
