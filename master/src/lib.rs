//! # quadsim: the co-simulation master of the quadrotor bundle
//!
//! This library holds what the `quadsim` binary does; it links the model crates only for
//! their declarations (modelDescription, documentation), never their C symbols.

pub mod catalog;
pub mod pack;
pub mod wind_tools;
