// the variable tables are read by a recursive macro, one entry per step
#![recursion_limit = "512"]
//! Trajectories and controllers (MODEL.md §6, §7).
//!
//! - [`trajectory`]: the six reference trajectories with exact derivatives;
//! - [`controller`]: the interface every controller implements (`command` at a communication
//!   point, `advance` over a step) and the design model's drift terms;
//! - [`attitude`]: thrust and desired attitude from virtual accelerations (exact Z-Y-X inverse);
//! - [`cascade`]: the cascade structure and its four channel laws (IBC, SMC, DSMC, PID);
//! - [`nmpc`]: the NMPC engine (Euler model, exact RK4 Jacobians, Clarabel QPs, RTI/SQP) used
//!   by NMPC and PSMC;
//! - [`shell`]: the one FMU shell for every controller; [`cascade_fmus`] and [`nmpc_fmus`]: the
//!   six FMU declarations.

pub mod attitude;
pub mod cascade;
pub mod cascade_fmus;
pub mod controller;
pub mod nmpc;
pub mod nmpc_fmus;
pub mod qnmpc_fmu;
pub mod shell;
pub mod trajectory;

#[cfg(test)]
pub(crate) mod closed_loop_tests;
