// the variable tables are read by a recursive macro, one entry per step
#![recursion_limit = "512"]
//! # wind: Dryden wind turbulence (MIL-F-8785C), WIND.md
//!
//! A plain Rust library — [`scales`] (scale lengths, intensities), [`dryden`] (both discrete
//! modes, seeded), [`spectrum`] (Welch PSD and the analytic shapes) — and the `dryden_wind`
//! FMU declaration in [`fmu`], exported by the leaf crate `wind/fmu`.

pub mod dryden;
pub mod fmu;
pub mod scales;
pub mod spectrum;

#[cfg(test)]
mod statistics_tests;

pub use dryden::{Dryden, Gust, Mode, Settings};
