// the variable tables are read by a recursive macro, one entry per step
#![recursion_limit = "512"]
//! # fmu-plant: the quadrotor plant and its motors
//!
//! Pure Rust physics (MODEL.md §1–§4; the vehicle's constants, mixer and allocation are the
//! `vehicle` crate's) plus the FMU declarations of `quadrotor` and `motors`.
//! The C symbols are stamped only by the leaf crates under `fmus/`.

pub mod dynamics;
pub mod integrate;
pub mod motors;
pub mod motors_fmu;
pub mod params;
pub mod plant;
pub mod quadrotor_fmu;
pub mod rotation;

#[cfg(test)]
mod physics_tests;
