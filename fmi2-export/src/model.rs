//! What a model implements. Everything else (state machine, C ABI, checks, XML, FMU state)
//! lives in this crate.

use serde::{de::DeserializeOwned, Serialize};

use crate::values::Values;
use crate::variables::Variable;

/// A model failure: the message is logged with `fmi2Error` and the instance enters the
/// error state. Name the variable or parameter at fault in the message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError(pub String);

impl ModelError {
    pub fn new(msg: impl Into<String>) -> Self {
        ModelError(msg.into())
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

/// A co-simulation model: its declaration plus its physics.
///
/// Lifecycle as the export layer drives it:
/// - `new` builds the model from the parameter and start values whenever outputs are needed
///   in initialization mode and once more at `fmi2ExitInitializationMode` (validate here; it
///   only reads `values`, and may report warnings with `values.warn`);
/// - `outputs` computes every output from the state and the current inputs (called lazily
///   after inputs changed, so direct feedthrough works in Gauss–Seidel masters);
/// - `step` advances the state from `t` to `t + h` with the inputs held (reading the inputs
///   itself: outputs are not refreshed before a step).
///
/// The whole model value is the FMU state: `Clone` for `fmi2GetFMUstate`, serde for
/// serialization. It must therefore own everything that influences its future (RNG states,
/// warm starts, ...), and nothing global.
pub trait Model: Clone + Serialize + DeserializeOwned + 'static {
    /// `modelIdentifier`: the shared library is `binaries/linux64/<IDENTIFIER>.so`.
    const IDENTIFIER: &'static str;
    /// One-line description for modelDescription.xml.
    const DESCRIPTION: &'static str;
    /// The variable table (see [`crate::variables!`]).
    const VARIABLES: &'static [Variable];

    fn new(values: &mut Values, start_time: f64) -> Result<Self, ModelError>;
    fn outputs(&mut self, t: f64, values: &mut Values) -> Result<(), ModelError>;
    fn step(&mut self, t: f64, h: f64, values: &mut Values) -> Result<(), ModelError>;
}

/// The value of a Real that must be strictly positive, or an error naming the variable as
/// declared in `vars` (e.g. "'m' must be > 0, got 0").
pub fn positive(vars: &[Variable], values: &Values, vr: u32) -> Result<f64, ModelError> {
    let x = values.real(vr);
    if x > 0.0 {
        Ok(x)
    } else {
        Err(ModelError::new(format!("'{}' must be > 0, got {x}", vars[vr as usize].name)))
    }
}
