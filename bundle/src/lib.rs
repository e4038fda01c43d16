//! # bundle: the build tooling of the FMU bundle
//!
//! The one place on the master's side that links the model crates (for their declarations,
//! never their C symbols): the [`catalog`] of every FMU, [`pack`] (the built libraries into
//! `.fmu` archives), the generated modelDescription.xml files and variable tables, and the
//! wind library's series and spectra ([`wind_tools`]). The co-simulation master (`cosim`)
//! knows none of this.

pub mod catalog;
pub mod pack;
pub mod wind_tools;
