#![deny(unsafe_code)]
//! # quadsim: the quadrotor study on the generic co-simulation master
//!
//! The generic FMI 2.0 master is the [`cosim`] crate (import, scenarios, signals, schedule,
//! the stepping loop, results; re-exported here under its module names). This crate adds the
//! study: the study's scenarios ([`scenario`]: metrics, loss thresholds, controllers), the
//! quadrotor metrics and run status ([`metrics`]), running and locating ([`runner`]), plots
//! and the animation, sweeps, benchmarks and the thesis report. The build tooling that links
//! the model crates (catalog, pack, model descriptions, variables, wind tools) is the
//! `bundle` crate.

pub use cosim::{error, import, logging, results, schedule, series, signals, sim, suggest, timing, Error};

pub mod animate;
pub mod bench;
pub mod bench_mpc;
pub mod inspect;
pub mod metrics;
pub mod obstacles;
pub mod plots;
pub mod report;
pub mod runner;
pub mod scenario;
pub mod sweep;
