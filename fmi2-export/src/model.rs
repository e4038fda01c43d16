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

/// The tolerance on times a master passes (the communication point, the stop time): an
/// absolute 1e-9 s plus four ulps of the time, so that `0.0099999999999999985` is 0.01 but a
/// 0.5 s mismatch at t = 1e9 is not accepted (a relative tolerance would).
pub fn time_tolerance(t: f64) -> f64 {
    let ulp = f64::from_bits(t.abs().to_bits() + 1) - t.abs();
    1e-9 + 4.0 * ulp
}

/// The experiment of `fmi2SetupExperiment`: start time and, if the master gave one, stop time (s).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Experiment {
    pub start: f64,
    pub stop: Option<f64>,
}

impl Experiment {
    /// Does a step from `t` by `h` end at the stop time (the last, possibly shorter, step a
    /// master takes to meet it)?
    pub fn ends_at_stop(&self, t: f64, h: f64) -> bool {
        self.stop.is_some_and(|s| (t + h - s).abs() <= time_tolerance(s))
    }
}

/// What a communication step is to a model that samples at a fixed period ([`Sampling::step`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampled {
    /// The model takes a sample (advances its state by the step).
    Sample,
    /// The step is no sample: the model's outputs hold and its state does not move.
    Hold,
}

/// The steps a model that samples every `period` from the experiment's start accepts, one rule
/// for every such model (the controllers, the sensors, the estimator).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sampling {
    pub period: f64,
    pub experiment: Experiment,
}

impl Sampling {
    /// The period from the parameter `parameter` (named in the error): a positive number of
    /// seconds.
    pub fn new(period: f64, experiment: &Experiment, parameter: &str) -> Result<Sampling, ModelError> {
        if !(period.is_finite() && period > 0.0) {
            return Err(ModelError::new(format!("'{parameter}' must be a positive number of seconds, got {period}")));
        }
        Ok(Sampling { period, experiment: *experiment })
    }

    /// The step from `t` by `h`: a step of the period (to 1e-9 relative) or the master's
    /// shorter last step to the stop time samples; a shorter step that ends on the sample grid
    /// `start + k period` or lasts under a millionth of the period holds (OMSimulator, set up
    /// with no stop time, ends with a step of about 1e-13 s); any other is an error that names
    /// the period's parameter `parameter`.
    pub fn step(&self, t: f64, h: f64, parameter: &str) -> Result<Sampled, ModelError> {
        let period = self.period;
        if (h - period).abs() <= 1e-9 * period || (h < period && self.experiment.ends_at_stop(t, h)) {
            return Ok(Sampled::Sample);
        }
        let k = ((t + h - self.experiment.start) / period).round();
        let on_grid = (self.experiment.start + k * period - (t + h)).abs() <= time_tolerance(t + h);
        if h < period && (h <= 1e-6 * period || on_grid) {
            return Ok(Sampled::Hold);
        }
        Err(ModelError::new(format!(
            "communication step {h} s at t = {} s differs from the sample period '{parameter}' = {period} s (only the last step to the stop time, a step back onto the sample grid or one below a millionth of the period may be shorter); set '{parameter}' to the step",
            crate::Time(t)
        )))
    }
}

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
/// - `restore` accepts a deserialized FMU state (`fmi2DeSerializeFMUstate`) only if it is one
///   the model could have reached: the layer builds `fresh` with `new` from the stored values
///   (so the parameters pass exactly the checks `new` makes), and the model takes its
///   configuration from `fresh` and only its dynamic state from `stored`, after checking it
///   (sizes, ranges, finiteness). A corrupted or forged state is refused, never run.
///
/// The whole model value is the FMU state: `Clone` for `fmi2GetFMUstate`, serde for
/// serialization. It must therefore own everything that influences its future (RNG states,
/// warm starts, ...), and nothing global. Work per call must be bounded: a step that would
/// need more than a model's documented cap of sub-steps is an error, not a hang.
pub trait Model: Clone + Serialize + DeserializeOwned + 'static {
    /// `modelIdentifier`: the shared library is `binaries/linux64/<IDENTIFIER>.so`.
    const IDENTIFIER: &'static str;
    /// One-line description for modelDescription.xml.
    const DESCRIPTION: &'static str;
    /// The variable table (see [`crate::variables!`]).
    const VARIABLES: &'static [Variable];
    /// `canHandleVariableCommunicationStepSize`: may the communication step change between
    /// calls? (A model that must step at a fixed period says false; it may still accept the
    /// master's shorter last step to the stop time, see [`Experiment::ends_at_stop`].)
    const VARIABLE_STEP: bool = true;

    fn new(values: &mut Values, experiment: &Experiment) -> Result<Self, ModelError>;
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError>;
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

/// `x` if it is finite, else an error naming `what` (for [`Model::restore`]).
pub fn finite(what: &str, x: f64) -> Result<f64, ModelError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ModelError::new(format!("stored state: {what} = {x} is not finite")))
    }
}

/// Every value finite, else an error naming `what`.
pub fn all_finite<'a>(what: &str, xs: impl IntoIterator<Item = &'a f64>) -> Result<(), ModelError> {
    for x in xs {
        finite(what, *x)?;
    }
    Ok(())
}
