//! # fmi2-export: one FMI 2.0 Co-Simulation layer for every FMU of the bundle
//!
//! The shape of the Modelica Association's Reference-FMUs, in Rust: a model is its physics
//! plus a declaration ([`Model`], [`variables!`]); this crate implements every FMI function,
//! the state machine, the value checks, the FMU state and modelDescription.xml. A leaf cdylib
//! turns a model into an FMU with one line: `fmi2_export::export_fmu!(MyModel);`.
//!
//! Guarantees (each tested here or in the workspace's `tests/`):
//! - all 34 Co-Simulation functions; unsupported ones log why and return `fmi2Error`;
//! - calls in the wrong phase are refused with `fmi2Error` and a logged reason;
//! - `fmi2Instantiate` checks `fmuType` and the GUID (a UUID v5 of the generated XML);
//! - non-finite or out-of-range values are refused naming the variable; non-finite outputs
//!   are an error naming the output;
//! - every entry point catches panics; errors are logged even with logging off, through
//!   the master's variadic logger as `"%s"` + message;
//! - no global mutable state: an instance owns everything, any number per process;
//! - FMU state get/set/serialize restores an instance bit-identically.

pub mod abi;
pub mod instance;
pub mod model;
pub mod types;
pub mod uri;
pub mod values;
pub mod variables;
pub mod xml;

/// For [`variables!`]'s channel families (the `_X` ... `_PSI` names).
#[doc(hidden)]
pub use fmi2_sys::Time;
pub use instance::{Fail, Instance, Phase};
pub use model::{all_finite, finite, positive, time_tolerance, Experiment, Model, ModelError, Sampled, Sampling};
pub use paste;
pub use values::Values;
pub use variables::{Causality, Dependencies, Kind, Variability, Variable};

#[cfg(test)]
mod tests;
