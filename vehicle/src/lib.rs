//! # vehicle: the quadrotor, described once
//!
//! Every FMU takes its defaults from here (the plant, the motors, every controller, the wind's
//! span), and no constant of the vehicle is written anywhere else in code; a test compares every
//! FMU's modelDescription.xml against these values.
//!
//! - [`constants`]: thesis Table 2.1 (MODEL.md §2);
//! - [`Rotors`]: the mixer (eq. 2.21) and its inverse, the allocation (MODEL.md §1);
//! - [`RotorLimits`] and [`Vehicle`]: the rotor-speed feasible set `w_min² <= M⁻¹ u <= w_max²`
//!   (MODEL.md erratum 18), the wrench box as its bounding box, the hover speed, and the
//!   [prioritised allocation](Vehicle::prioritised) that makes any wrench rotor-feasible.

pub mod allocation;
pub mod constants;
mod rotors;

pub use allocation::Allocation;
pub use constants::*;
pub use rotors::{hover_speed, net_rotor_speed, RotorLimits, Rotors, Vehicle, Wrench, FEASIBILITY_TOLERANCE};
