//! The C types of the FMI 2.0 standard: the shared declarations of [`fmi2_sys`], re-exported
//! so that the layer and its users name them in one place.
pub use fmi2_sys::*;
