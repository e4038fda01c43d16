#![deny(unsafe_code)]
//! # quadsim: the co-simulation master of the quadrotor bundle
//!
//! This library holds what the `quadsim` binary does; it links the model crates only for
//! their declarations (modelDescription, documentation), never their C symbols. FMUs are
//! imported through our own libloading layer ([`import`], the only unsafe code), scenarios are TOML ([`scenario`], [`signals`]),
//! the call order comes from the declared feedthrough ([`schedule`]), [`sim`] runs the loop,
//! [`results`] and [`metrics`] write what came out.

pub mod animate;
pub mod bench;
pub mod bench_mpc;
pub mod catalog;
pub mod import;
pub mod inspect;
pub mod logging;
pub mod metrics;
pub mod pack;
pub mod plots;
pub mod report;
pub mod results;
pub mod runner;
pub mod scenario;
pub mod schedule;
pub mod series;
pub mod signals;
pub mod suggest;
pub mod sweep;
pub mod timing;
pub mod sim;
pub mod wind_tools;
