//! The value store of an instance: one `f64` slot per declared variable (Integer and Boolean
//! values are stored exactly as f64). Models read parameters and inputs from it and write
//! their outputs into it; the export layer does the type, causality and range checks.

use serde::{Deserialize, Serialize};

use crate::variables::Variable;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    slots: Vec<f64>,
    /// Warnings a model raised during the current call; the layer logs and drains them.
    #[serde(skip)]
    warnings: Vec<String>,
    /// Notes (information that does not change the call's status); logged with `logAll`.
    #[serde(skip)]
    notes: Vec<String>,
}

impl Values {
    /// Every variable at its start value (outputs at 0 until first computed).
    pub fn from_start(vars: &[Variable]) -> Self {
        Values { slots: vars.iter().map(|v| v.start).collect(), warnings: Vec::new(), notes: Vec::new() }
    }
    pub fn len(&self) -> usize {
        self.slots.len()
    }
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }
    /// A Real value by value reference.
    #[inline]
    pub fn real(&self, vr: u32) -> f64 {
        self.slots[vr as usize]
    }
    /// An Integer value by value reference.
    #[inline]
    pub fn int(&self, vr: u32) -> i32 {
        self.slots[vr as usize] as i32
    }
    /// A Boolean value by value reference.
    #[inline]
    pub fn bool(&self, vr: u32) -> bool {
        self.slots[vr as usize] != 0.0
    }
    #[inline]
    pub fn set_real(&mut self, vr: u32, x: f64) {
        self.slots[vr as usize] = x;
    }
    #[inline]
    pub fn set_bool(&mut self, vr: u32, b: bool) {
        self.slots[vr as usize] = if b { 1.0 } else { 0.0 };
    }
    #[inline]
    pub fn set_int(&mut self, vr: u32, i: i32) {
        self.slots[vr as usize] = f64::from(i);
    }
    /// `N` consecutive Reals starting at `first` (e.g. the four rotor speeds).
    #[inline]
    pub fn reals<const N: usize>(&self, first: u32) -> [f64; N] {
        std::array::from_fn(|i| self.slots[first as usize + i])
    }
    #[inline]
    /// Report a warning (logged with `fmi2Warning`; the call returns `fmi2Warning`).
    pub fn warn(&mut self, msg: impl Into<String>) {
        self.warnings.push(msg.into());
    }
    pub(crate) fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }
    /// Report information that does not change the call's status (logged with `logAll` when
    /// the master turned logging on).
    pub fn note(&mut self, msg: impl Into<String>) {
        self.notes.push(msg.into());
    }
    pub(crate) fn take_notes(&mut self) -> Vec<String> {
        std::mem::take(&mut self.notes)
    }
    #[inline]
    pub fn set_reals(&mut self, first: u32, xs: &[f64]) {
        self.slots[first as usize..first as usize + xs.len()].copy_from_slice(xs);
    }
}
