#![deny(unsafe_code)]
//! # cosim: a generic FMI 2.0 Co-Simulation master
//!
//! Nothing here knows what the FMUs model. FMUs are imported through our own libloading layer
//! ([`import`], the only unsafe code: archive checks, modelDescription.xml, the 34 functions);
//! scenarios are TOML ([`scenario`], [`signals`]); the call order comes from the declared
//! feedthrough ([`schedule`]); [`sim`] compiles a scenario into a [`sim::Plan`] and runs it;
//! [`results`] writes `results.csv`; [`series`] and [`timing`] keep bounded in-memory
//! figures; [`logging`] is the FMU log with its rate limit; [`error`] is the typed error.

pub mod error;
pub mod grid;
pub mod import;
pub mod logging;
pub mod results;
pub mod scenario;
pub mod schedule;
pub mod series;
pub mod signals;
pub mod sim;
pub mod ssp;
pub mod suggest;
pub mod timing;

pub use error::Error;
