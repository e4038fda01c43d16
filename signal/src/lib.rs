//! The `signal` FMU: a function of time with no inputs, for the inputs a co-simulation master
//! would drive itself (scenario signals) when the loop is handed to another tool as an SSP
//! archive (`cosim::ssp`). Its output is a sum of [`TERMS`] terms,
//!
//! ```text
//! y(t) = sum_k  term_k(t),   term_k(t) = offset_k + amplitude_k sin(omega_k t + phase_k)   if start_k - 1e-9 <= t < end_k - 1e-9
//!                                      = outside_k                                         otherwise
//! ```
//!
//! which is exactly how the master evaluates its `constant`, `step`, `sine` and (drawn) `random`
//! signals (`cosim::signals`, with the same 1e-9 s edge tolerance): a level `v` is `offset = v`
//! with `amplitude = 0`, "no window" is `start = -1e300`, `end = 1e300` (the defaults), and an
//! unused term is all zeros. The output at a communication point `t` is the value at `t`, so a
//! master reads at `t` what it would have computed itself at `t`.
//!
//! `y`, `offset`, `amplitude` and `outside` declare no unit: they have the unit of the input the
//! signal drives (a connection checks units only where both sides declare one).
//!
//! The time is the instance's own: `t0 + k h` while the master keeps its step `h` (what our master
//! and libcosim compute, so that the sines match theirs to the last bit), `t + h` after a
//! change of step.

use fmi2_export::{Experiment, Model, ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

/// Terms per signal FMU (the longest sum of signals an input may have in an export).
pub const TERMS: usize = 4;
/// `start_k` and `end_k` of "always".
pub const ALWAYS: f64 = 1e300;
/// Window edges are compared with this tolerance (s), as in the master.
pub const EDGE: f64 = 1e-9;

pub mod vars {
    use fmi2_export::Variable as V;
    macro_rules! term {
        ($k:literal) => {
            [
                V::parameter(concat!("offset[", $k, "]"), 0.0, "", concat!("Term ", $k, ": level inside the window (offset of the sine)")),
                V::parameter(concat!("amplitude[", $k, "]"), 0.0, "", concat!("Term ", $k, ": amplitude of the sine (0: a level)")),
                V::parameter(concat!("omega[", $k, "]"), 0.0, "rad/s", concat!("Term ", $k, ": angular frequency of the sine")),
                V::parameter(concat!("phase[", $k, "]"), 0.0, "rad", concat!("Term ", $k, ": phase of the sine at t = 0")),
                V::parameter(concat!("start[", $k, "]"), -super::ALWAYS, "s", concat!("Term ", $k, ": start of the window (-1e300: always)")),
                V::parameter(concat!("end[", $k, "]"), super::ALWAYS, "s", concat!("Term ", $k, ": end of the window, exclusive (1e300: never)")),
                V::parameter(concat!("outside[", $k, "]"), 0.0, "", concat!("Term ", $k, ": value outside the window")),
            ]
        };
    }
    /// Variables of one term, in table order.
    pub const PER_TERM: usize = 7;
    const T1: [V; PER_TERM] = term!("1");
    const T2: [V; PER_TERM] = term!("2");
    const T3: [V; PER_TERM] = term!("3");
    const T4: [V; PER_TERM] = term!("4");
    /// Value reference of the output (after the terms' parameters).
    pub const Y: u32 = (super::TERMS * PER_TERM) as u32;
    pub const VARIABLES: &[V] = &[
        T1[0], T1[1], T1[2], T1[3], T1[4], T1[5], T1[6], T2[0], T2[1], T2[2], T2[3], T2[4], T2[5], T2[6], T3[0], T3[1], T3[2], T3[3], T3[4], T3[5], T3[6], T4[0],
        T4[1], T4[2], T4[3], T4[4], T4[5], T4[6],
        V::output("y", "", "The signal: the sum of the terms at the instance's time; no unit of its own (it has the unit of the input it drives, as offset, amplitude and outside do)"),
    ];
}

/// One term (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Term {
    pub offset: f64,
    pub amplitude: f64,
    pub omega: f64,
    pub phase: f64,
    pub start: f64,
    pub end: f64,
    pub outside: f64,
}

impl Term {
    pub fn value(&self, t: f64) -> f64 {
        if t >= self.start - EDGE && t < self.end - EDGE {
            self.offset + self.amplitude * (self.omega * t + self.phase).sin()
        } else {
            self.outside
        }
    }

    fn check(&self, k: usize) -> Result<(), ModelError> {
        let fields = [self.offset, self.amplitude, self.omega, self.phase, self.start, self.end, self.outside];
        for (i, x) in fields.iter().enumerate() {
            if !x.is_finite() {
                return Err(ModelError::new(format!("'{}' = {x} must be finite", vars::VARIABLES[k * vars::PER_TERM + i].name)));
            }
        }
        if self.end < self.start {
            return Err(ModelError::new(format!("term {}: end = {} is before start = {}", k + 1, self.end, self.start)));
        }
        Ok(())
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SignalFmu {
    terms: [Term; TERMS],
    start: f64,
    /// Steps taken at the step size `h` since `anchor` (the grid `anchor + k h`).
    k: u64,
    h: f64,
    anchor: f64,
}

impl SignalFmu {
    fn read(v: &Values) -> Result<[Term; TERMS], ModelError> {
        let mut terms = [Term { offset: 0.0, amplitude: 0.0, omega: 0.0, phase: 0.0, start: -ALWAYS, end: ALWAYS, outside: 0.0 }; TERMS];
        for (k, term) in terms.iter_mut().enumerate() {
            let r = |i: usize| v.real((k * vars::PER_TERM + i) as u32);
            *term = Term { offset: r(0), amplitude: r(1), omega: r(2), phase: r(3), start: r(4), end: r(5), outside: r(6) };
            term.check(k)?;
        }
        Ok(terms)
    }

    /// The signal at `t` (the sum in term order, as the master adds its signals).
    pub fn value(&self, t: f64) -> f64 {
        self.terms.iter().map(|term| term.value(t)).sum()
    }
}

impl Model for SignalFmu {
    const IDENTIFIER: &'static str = "signal";
    const DESCRIPTION: &'static str = "A signal of time (a sum of windowed levels and sines) for an input a master would otherwise drive itself";
    const VARIABLES: &'static [Variable] = vars::VARIABLES;

    fn new(v: &mut Values, experiment: &Experiment) -> Result<Self, ModelError> {
        Ok(SignalFmu { terms: Self::read(v)?, start: experiment.start, k: 0, h: 0.0, anchor: experiment.start })
    }

    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        fmi2_export::all_finite("signal time", [stored.anchor, stored.h].iter())?;
        if !(stored.h >= 0.0 && stored.anchor >= fresh.start) {
            return Err(ModelError::new(format!("stored state: step {} s or anchor {} s out of range", stored.h, stored.anchor)));
        }
        Ok(SignalFmu { k: stored.k, h: stored.h, anchor: stored.anchor, ..fresh })
    }

    fn outputs(&mut self, t: f64, v: &mut Values) -> Result<(), ModelError> {
        // on the fixed grid the time is anchor + k h, computed as the master computes it
        let grid = self.anchor + self.k as f64 * self.h;
        let now = if self.h > 0.0 && (grid - t).abs() <= 1e-9 + 4.0 * f64::EPSILON * t.abs() { grid } else { t };
        v.set_real(vars::Y, self.value(now));
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, _v: &mut Values) -> Result<(), ModelError> {
        if h != self.h || self.k == u64::MAX {
            // a new step size: a new grid from here
            self.anchor = if self.h > 0.0 { self.anchor + self.k as f64 * self.h } else { t };
            self.h = h;
            self.k = 0;
        }
        self.k += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(set: &[(u32, f64)]) -> (SignalFmu, Values) {
        let mut v = Values::from_start(vars::VARIABLES);
        for &(vr, x) in set {
            v.set_real(vr, x);
        }
        (SignalFmu::new(&mut v, &Experiment { start: 0.0, stop: None }).unwrap(), v)
    }

    #[test]
    fn terms_add_in_their_windows() {
        // 1 + 0.2 sin(0.5 t) always, plus a level 0.3 in [1, 2)
        let (mut m, mut v) = model(&[(0, 1.0), (7, 0.0), (8, 0.2), (9, 0.5), (14, 0.3), (18, 1.0), (19, 2.0)]);
        let h = 0.01;
        for n in 0..300u64 {
            let t = n as f64 * h;
            m.outputs(t, &mut v).unwrap();
            let want = 1.0 + 0.2 * (0.5 * t).sin() + if (100..200).contains(&n) { 0.3 } else { 0.0 };
            assert!((v.real(vars::Y) - want).abs() < 1e-15, "t = {t}: {} vs {want}", v.real(vars::Y));
            m.step(t, h, &mut v).unwrap();
        }
    }

    #[test]
    fn a_bad_window_or_a_non_finite_value_is_refused() {
        let mut v = Values::from_start(vars::VARIABLES);
        v.set_real(4, 2.0);
        v.set_real(5, 1.0);
        let e = SignalFmu::new(&mut v, &Experiment { start: 0.0, stop: None }).unwrap_err();
        assert!(e.0.contains("end = 1 is before start = 2"), "{e}");
        let mut v = Values::from_start(vars::VARIABLES);
        v.set_real(1, f64::NAN);
        let e = SignalFmu::new(&mut v, &Experiment { start: 0.0, stop: None }).unwrap_err();
        assert!(e.0.contains("'amplitude[1]'"), "{e}");
    }

    #[test]
    fn the_time_is_the_grid_of_a_fixed_step() {
        let (mut m, mut v) = model(&[(1, 1.0), (2, 1.0)]);
        let h = f64::from_bits(0.01f64.to_bits() - 1); // 0.0099999999999999985, as masters pass it
        let mut t = 0.0;
        for _ in 0..1000 {
            m.step(t, h, &mut v).unwrap();
            t += h;
        }
        m.outputs(t, &mut v).unwrap();
        assert_eq!(v.real(vars::Y), (1000.0 * h).sin());
    }
}
