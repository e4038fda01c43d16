//! The metrics of MODEL.md §8 (thesis §3.6) and the run's status, computed as the run goes (nothing
//! is kept per sample, so memory does not grow with the run's length).
//!
//! Over the recorded samples `k = 1..n` (every communication point after `t0`; MODEL.md erratum 21:
//! the initial sample is not counted):
//! - `cse[i] = sum_k u_i[k]^2` (eq. 3.47), `cee[i] = sum_k (u_i[k] - u_i[k-1])^2` (eq. 3.48);
//! - `prmse_cm = 100 sqrt(mean_k ||xi_d - xi||^2)` (eq. 3.49);
//! - `armse_deg = sqrt(mean_k (e_phi^2 + e_theta^2 + e_psi^2))` in degrees (eq. 3.50), with the
//!   controller's own desired angles; each angle error is wrapped to `(-180°, 180°]`;
//! - per-axis `rmse_percent` (Table 3.2): `100 RMSE / RMS(reference)`, the normalisation the
//!   thesis leaves undefined (an axis whose reference RMS is zero reports `null`);
//! - wrench-box violations: samples where any input is outside the box (the vehicle's, from
//!   the `vehicle` instance's b, d, l, w_min, w_max, or `input_min`/`input_max`) by more than
//!   `1e-9 (1 + |limit|)`, and the worst excess per input;
//! - rotor saturation: samples where any rotor's command is outside `[w_min, w_max]` (the
//!   motors' flags), and the count per rotor;
//! - `max_position_error_m`, `failed_solves` (the controller's count at the end);
//! - per-instance `fmi2DoStep` time: mean, median, p95, max (µs); wall time; real-time factor;
//! - settling (every run with a position): the time from which the position error stays within
//!   [`SETTLED_M`] and the tilt below [`UPRIGHT_DEG`] to the end (`null`: it does not), and the
//!   final position error — the key figures of `recovery` and `hover`;
//! - `estimate_rmse_m` (with `metrics.estimate`, an estimator's position): the RMS distance
//!   between the estimated and the true position;
//! - clearance (with `metrics.clearance`, the quaternion NMPC's `clearance` output): the smallest
//!   clearance and when, against the instance's `eps` and its `n_obstacles`. A clearance below
//!   zero is a collision and makes the run `lost`; below `eps` the safety margin is reported as
//!   not kept.
//!
//! **Status.** `ok`; `lost` when the position error stays above `loss.position_error_m` for
//! `loss.duration_s`, or the tilt exceeds `loss.tilt_deg` (the time and the reason are kept);
//! `failed` when the run stopped with an error, or a controller's solver failed (reason: the
//! error, or the count). An error outranks a loss, a loss outranks failed solves.

use serde::Serialize;

use crate::scenario::{LossSpec, MetricsSpec, TrackingSpec};
use crate::sim::{Outcome, Plan, Watch};
use crate::timing::Histogram;

#[derive(Clone, Debug, Serialize)]
pub struct TimeStats {
    pub instance: String,
    pub mean_us: f64,
    pub median_us: f64,
    pub p95_us: f64,
    pub max_us: f64,
}

impl TimeStats {
    pub fn of(instance: &str, h: &Histogram) -> TimeStats {
        TimeStats {
            instance: instance.to_string(),
            mean_us: h.mean() * 1e6,
            median_us: h.percentile(50.0) * 1e6,
            p95_us: h.percentile(95.0) * 1e6,
            max_us: h.max() * 1e6,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct AxisRmse {
    pub axis: String,
    pub rmse: f64,
    pub rmse_percent: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Violations {
    /// Samples with at least one input outside its limits.
    pub count: u64,
    /// Worst excess beyond the limit, per input (0 when none), same units as the inputs.
    pub worst_excess: Vec<f64>,
    /// The limits checked.
    pub min: Vec<f64>,
    pub max: Vec<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Saturation {
    /// Samples where any rotor's command is outside `[w_min, w_max]`.
    pub count: u64,
    /// Samples per rotor.
    pub per_rotor: Vec<u64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Ok,
    Lost,
    Failed,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Lost => "lost",
            Status::Failed => "failed",
        }
    }
}

/// What a run's figures say about its tracking: `tracks` within the scenario's bounds
/// ([`TrackingSpec`]), `degraded` when not lost but outside them, `lost`, `failed`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Tracks,
    Degraded,
    Lost,
    Failed,
}

impl Verdict {
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Tracks => "tracks",
            Verdict::Degraded => "degraded",
            Verdict::Lost => "lost",
            Verdict::Failed => "failed",
        }
    }
}

/// The tracking bounds a run was judged by, and its figures against them.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Tracking {
    pub prmse_bound_cm: f64,
    pub peak_bound_m: f64,
    pub after_s: f64,
    /// Largest position error from `after_s` on (m; `null` when the run ended before).
    pub peak_after_m: Option<f64>,
    /// The bounds the run broke, in words (empty when it tracks).
    pub outside: Vec<String>,
}

/// When and why the vehicle was lost.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Loss {
    pub time: f64,
    pub reason: String,
}

/// Position error (m) within which a run counts as settled.
pub const SETTLED_M: f64 = 0.1;
/// Tilt (degrees) below which the vehicle counts as upright.
pub const UPRIGHT_DEG: f64 = 5.0;

/// When the run settled (see the module docs).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Settling {
    pub position_within_m: f64,
    /// From when on the position error stays within `position_within_m` (s); `None`: not at the end.
    pub position_from_s: Option<f64>,
    pub tilt_below_deg: f64,
    /// From when on the tilt stays below `tilt_below_deg` (s).
    pub tilt_from_s: Option<f64>,
    pub final_position_error_m: f64,
}

/// The obstacle figure of a run (see the module docs).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Clearance {
    pub variable: String,
    pub obstacles: Option<u64>,
    pub min_m: f64,
    pub at_s: f64,
    /// The required clearance (the instance's `eps`), when it has one.
    pub eps_m: Option<f64>,
    /// `min_m >= eps_m`.
    pub kept: Option<bool>,
    /// The obstacles the instance flew past: centre `[x, y, z]` and diameter (m), and the
    /// vehicle's diameter (for the animation and the plots).
    pub spheres: Vec<([f64; 3], f64)>,
    pub vehicle_d_m: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Metrics {
    pub status: Status,
    /// Why the status is not `ok`.
    pub status_reason: Option<String>,
    /// The tracking verdict (`null` when the scenario measures no position against a reference
    /// and the run is `ok`).
    pub verdict: Option<Verdict>,
    /// The tracking bounds and the run's figures against them (runs with a position).
    pub tracking: Option<Tracking>,
    pub scenario: String,
    /// The controller the instance `ctrl` runs (its FMU's name), if the scenario has one.
    pub controller: Option<String>,
    /// How the run was made (the CLI fills it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub provenance: Option<serde_json::Value>,
    /// The first loss of control, if any (also when the run failed later).
    pub loss: Option<Loss>,
    /// The error that stopped the run.
    pub error: Option<String>,
    /// An FMU ended the run early (fmi2Discard + fmi2Terminated): instance and time.
    pub terminated: Option<(String, f64)>,
    /// Samples `k = 1..n` the figures are over.
    pub samples: u64,
    pub prmse_cm: Option<f64>,
    pub armse_deg: Option<f64>,
    pub max_position_error_m: Option<f64>,
    pub cse: Option<Vec<f64>>,
    pub cee: Option<Vec<f64>>,
    pub inputs: Vec<String>,
    pub rmse: Vec<AxisRmse>,
    /// Wrench-box violations.
    pub limit_violations: Option<Violations>,
    pub rotor_saturation: Option<Saturation>,
    pub failed_solves: Option<u64>,
    pub settling: Option<Settling>,
    pub clearance: Option<Clearance>,
    /// RMS of the distance between the estimated and the true position (m), with an estimate.
    pub estimate_rmse_m: Option<f64>,
    /// Per instance, `fmi2DoStep` alone.
    pub step_time: Vec<TimeStats>,
    /// Per instance, every FMI call of a communication step (gets, sets and `fmi2DoStep`): where
    /// a feedthrough controller's solve shows, which runs when its outputs are read.
    pub call_time: Vec<TimeStats>,
    pub wall_seconds: f64,
    pub loop_seconds: f64,
    pub sim_seconds: f64,
    pub real_time_factor: f64,
}

fn wrap_pi(a: f64) -> f64 {
    let w = (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    if w == -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        w
    }
}

/// Percentile by linear interpolation between order statistics (`p` in [0, 100]).
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let r = p / 100.0 * (sorted.len() - 1) as f64;
    let (lo, hi) = (r.floor() as usize, r.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (r - lo as f64)
}

/// Where each metric variable is in the watched values.
#[derive(Clone, Debug, Default)]
struct Index {
    pos: Option<[usize; 3]>,
    pos_ref: Option<[usize; 3]>,
    att: Option<[usize; 3]>,
    att_ref: Option<[usize; 3]>,
    inputs: Vec<usize>,
    saturation: Vec<usize>,
    failures: Option<usize>,
    clearance: Option<usize>,
    estimate: Option<[usize; 3]>,
}

/// The running sums of one run.
pub struct Accumulator {
    spec: MetricsSpec,
    loss_spec: LossSpec,
    tracking: TrackingSpec,
    scenario: String,
    idx: Index,
    limits: Option<(Vec<f64>, Vec<f64>)>,
    /// Rows seen (`t0` included).
    rows: u64,
    pos_e2: f64,
    pos_axis: [f64; 3],
    pos_ref_sq: [f64; 3],
    att_e2: f64,
    att_axis: [f64; 3],
    att_ref_sq: [f64; 3],
    max_error: f64,
    /// Largest position error from `tracking.after_s` on, if a row got there.
    peak_after: Option<f64>,
    cse: Vec<f64>,
    cee: Vec<f64>,
    previous_u: Vec<f64>,
    violations: u64,
    worst: Vec<f64>,
    saturated: u64,
    per_rotor: Vec<u64>,
    failures: f64,
    above_since: Option<f64>,
    loss: Option<Loss>,
    /// Since when the error has been within [`SETTLED_M`] / the tilt below [`UPRIGHT_DEG`].
    settled_since: Option<f64>,
    upright_since: Option<f64>,
    tilt_seen: bool,
    final_error: f64,
    /// Smallest clearance and its time; the instance's eps and obstacle count.
    min_clearance: Option<(f64, f64)>,
    /// Sum of the squared estimate errors over the samples.
    estimate_e2: f64,
    eps: Option<f64>,
    obstacles: Option<u64>,
    spheres: Vec<([f64; 3], f64)>,
    vehicle_d: Option<f64>,
}

fn three(w: &mut Vec<Watch>, names: &[String]) -> Option<[usize; 3]> {
    (names.len() == 3).then(|| {
        std::array::from_fn(|i| {
            w.push(Watch::required(&names[i]));
            w.len() - 1
        })
    })
}

impl Accumulator {
    /// The variables the metrics need, appended to `watch`, and the accumulator that reads them
    /// at those positions. Call [`Accumulator::bind`] with the compiled plan before the run.
    pub fn new(spec: &MetricsSpec, loss: &LossSpec, scenario: &str, watch: &mut Vec<Watch>) -> Accumulator {
        let mut idx = Index {
            pos: three(watch, &spec.position),
            pos_ref: three(watch, &spec.position_ref),
            att: three(watch, &spec.attitude),
            att_ref: three(watch, &spec.attitude_ref),
            estimate: three(watch, &spec.estimate),
            ..Index::default()
        };
        for n in &spec.inputs {
            watch.push(Watch::required(n));
            idx.inputs.push(watch.len() - 1);
        }
        for n in &spec.rotor_saturation {
            watch.push(Watch::optional(n));
            idx.saturation.push(watch.len() - 1);
        }
        if let Some(n) = &spec.solver_failures {
            watch.push(Watch::optional(n));
            idx.failures = Some(watch.len() - 1);
        }
        if let Some(n) = &spec.clearance {
            watch.push(Watch::optional(n));
            idx.clearance = Some(watch.len() - 1);
        }
        let ni = spec.inputs.len();
        Accumulator {
            spec: spec.clone(),
            loss_spec: loss.clone(),
            tracking: TrackingSpec::default(),
            scenario: scenario.to_string(),
            idx,
            limits: None,
            rows: 0,
            pos_e2: 0.0,
            pos_axis: [0.0; 3],
            pos_ref_sq: [0.0; 3],
            att_e2: 0.0,
            att_axis: [0.0; 3],
            att_ref_sq: [0.0; 3],
            max_error: 0.0,
            peak_after: None,
            cse: vec![0.0; ni],
            cee: vec![0.0; ni],
            previous_u: vec![0.0; ni],
            violations: 0,
            worst: vec![0.0; ni],
            saturated: 0,
            per_rotor: vec![0; spec.rotor_saturation.len()],
            failures: f64::NAN,
            above_since: None,
            loss: None,
            settled_since: None,
            upright_since: None,
            tilt_seen: false,
            final_error: f64::NAN,
            min_clearance: None,
            estimate_e2: 0.0,
            eps: None,
            obstacles: None,
            spheres: Vec::new(),
            vehicle_d: None,
        }
    }

    /// Judge the tracking by `bounds` instead of the defaults.
    pub fn tracking(mut self, bounds: &TrackingSpec) -> Accumulator {
        self.tracking = bounds.clone();
        self
    }

    /// Take the input limits from the plan: `input_min`/`input_max` if given, else the wrench
    /// box of the `vehicle` instance's parameters.
    pub fn bind(&mut self, plan: &Plan) -> Result<(), String> {
        if let Some(c) = &self.spec.clearance {
            let instance = c.split('.').next().unwrap_or_default();
            self.eps = plan.parameter(&format!("{instance}.eps"));
            self.obstacles = plan.parameter(&format!("{instance}.n_obstacles")).map(|n| n as u64);
            if let Some((spheres, radius, _)) = crate::obstacles::obstacles_from(plan.parameters(), instance) {
                self.spheres = spheres.iter().map(|s| (s.centre, 2.0 * s.radius)).collect();
                self.vehicle_d = Some(2.0 * radius);
            }
        }
        let ni = self.spec.inputs.len();
        if !self.spec.input_min.is_empty() || !self.spec.input_max.is_empty() {
            let lo = if self.spec.input_min.is_empty() { vec![f64::NEG_INFINITY; ni] } else { self.spec.input_min.clone() };
            let hi = if self.spec.input_max.is_empty() { vec![f64::INFINITY; ni] } else { self.spec.input_max.clone() };
            self.limits = Some((lo, hi));
        } else if let Some(v) = &self.spec.vehicle {
            if ni != 4 {
                return Err(format!("metrics: the vehicle's wrench box needs the four inputs T, tau_x, tau_y, tau_z, got {ni}"));
            }
            let p =
                |name: &str| plan.parameter(&format!("{v}.{name}")).ok_or_else(|| format!("metrics.vehicle = '{v}': the instance has no parameter '{name}'"));
            let rotors = vehicle::Rotors { thrust_coeff: p("b")?, drag_coeff: p("d")?, arm: p("l")? };
            let limits = vehicle::RotorLimits { min: p("w_min")?, max: p("w_max")? };
            let (lo, hi) = vehicle::Vehicle::new(rotors, limits).map_err(|e| format!("metrics.vehicle = '{v}': {e}"))?.wrench_box();
            self.limits = Some((lo.iter().copied().collect(), hi.iter().copied().collect()));
        }
        Ok(())
    }

    /// One recorded row (`w`: the watched values in the order of `new`).
    pub fn push(&mut self, t: f64, w: &[f64]) {
        let first = self.rows == 0;
        self.rows += 1;
        // the index is moved out and back (no copy per row: nothing here allocates)
        let ix = std::mem::take(&mut self.idx);
        self.push_row(t, w, first, &ix);
        self.idx = ix;
    }

    fn push_row(&mut self, t: f64, w: &[f64], first: bool, ix: &Index) {
        if first {
            for (k, &i) in ix.inputs.iter().enumerate() {
                self.previous_u[k] = w[i];
            }
            return;
        }
        if let (Some(p), Some(r)) = (ix.pos, ix.pos_ref) {
            let mut e2 = 0.0;
            for a in 0..3 {
                let e = w[r[a]] - w[p[a]];
                self.pos_axis[a] += e * e;
                self.pos_ref_sq[a] += w[r[a]] * w[r[a]];
                e2 += e * e;
            }
            self.pos_e2 += e2;
            let e = e2.sqrt();
            if !(e <= self.max_error) {
                self.max_error = if e.is_finite() { e } else { f64::INFINITY };
            }
            if t >= self.tracking.after_s - 1e-9 {
                let peak = self.peak_after.get_or_insert(0.0);
                if !(e <= *peak) {
                    *peak = if e.is_finite() { e } else { f64::INFINITY };
                }
            }
            if !e.is_finite() {
                self.lose(t, "the position is not finite".into());
            } else if e > self.loss_spec.position_error_m {
                let since = *self.above_since.get_or_insert(t);
                if t - since >= self.loss_spec.duration_s - 1e-9 {
                    let l = &self.loss_spec;
                    self.lose(t, format!("position error above {} m for {} s since t = {since:.2} s", l.position_error_m, l.duration_s));
                }
            } else {
                self.above_since = None;
            }
            self.final_error = e;
            if e <= SETTLED_M {
                self.settled_since.get_or_insert(t);
            } else {
                self.settled_since = None;
            }
        }
        if let (Some(p), Some(e)) = (ix.pos, ix.estimate) {
            self.estimate_e2 += (0..3).map(|a| (w[e[a]] - w[p[a]]).powi(2)).sum::<f64>();
        }
        if let (Some(a), Some(r)) = (ix.att, ix.att_ref) {
            let mut e2 = 0.0;
            for k in 0..3 {
                let e = wrap_pi(w[r[k]] - w[a[k]]);
                self.att_axis[k] += e * e;
                self.att_ref_sq[k] += w[r[k]] * w[r[k]];
                e2 += e * e;
            }
            self.att_e2 += e2;
            // Z-Y-X angles: the body z axis has an up component cos(phi) cos(theta)
            let tilt = (w[a[0]].cos() * w[a[1]].cos()).clamp(-1.0, 1.0).acos().to_degrees();
            if tilt > self.loss_spec.tilt_deg {
                self.lose(t, format!("tilt {tilt:.0} deg beyond {} deg", self.loss_spec.tilt_deg));
            }
            self.tilt_seen = true;
            if tilt < UPRIGHT_DEG {
                self.upright_since.get_or_insert(t);
            } else {
                self.upright_since = None;
            }
        }
        if let Some(i) = ix.clearance {
            let c = w[i];
            if !c.is_nan() && self.min_clearance.is_none_or(|(m, _)| c < m) {
                self.min_clearance = Some((c, t));
            }
            if c < 0.0 {
                self.lose(t, format!("collision: clearance {c:.4} m to an obstacle"));
            }
        }
        let mut any = false;
        for (k, &i) in ix.inputs.iter().enumerate() {
            let x = w[i];
            self.cse[k] += x * x;
            self.cee[k] += (x - self.previous_u[k]).powi(2);
            self.previous_u[k] = x;
            if let Some((lo, hi)) = &self.limits {
                let excess = if x < lo[k] - 1e-9 * (1.0 + lo[k].abs()) {
                    lo[k] - x
                } else if x > hi[k] + 1e-9 * (1.0 + hi[k].abs()) {
                    x - hi[k]
                } else {
                    0.0
                };
                if excess > 0.0 {
                    any = true;
                    self.worst[k] = self.worst[k].max(excess);
                }
            }
        }
        self.violations += any as u64;
        let mut sat = false;
        for (k, &i) in ix.saturation.iter().enumerate() {
            if w[i] != 0.0 && !w[i].is_nan() {
                self.per_rotor[k] += 1;
                sat = true;
            }
        }
        self.saturated += sat as u64;
        if let Some(i) = ix.failures {
            self.failures = w[i];
        }
    }

    fn lose(&mut self, time: f64, reason: String) {
        if self.loss.is_none() {
            self.loss = Some(Loss { time, reason });
        }
    }

    /// The run's figures against the tracking bounds (`prmse_cm`: the run's PRMSE).
    fn judge(&self, prmse_cm: f64) -> Tracking {
        let b = &self.tracking;
        let mut outside = Vec::new();
        if !(prmse_cm <= b.prmse_cm) {
            outside.push(format!("PRMSE {prmse_cm:.2} cm > {} cm", b.prmse_cm));
        }
        match self.peak_after {
            Some(p) if !(p <= b.peak_m) => outside.push(format!("peak error {p:.2} m > {} m after {} s", b.peak_m, b.after_s)),
            _ => {}
        }
        Tracking { prmse_bound_cm: b.prmse_cm, peak_bound_m: b.peak_m, after_s: b.after_s, peak_after_m: self.peak_after, outside }
    }

    /// The metrics of the run so far, with the outcome's timing and error.
    pub fn finish(&self, o: &Outcome) -> Metrics {
        let n = self.rows.saturating_sub(1);
        let mean = |s: f64| if n == 0 { f64::NAN } else { s / n as f64 };
        let mut rmse = Vec::new();
        let ix = &self.idx;
        let prmse_cm = (ix.pos.is_some() && ix.pos_ref.is_some()).then(|| {
            for (a, axis) in ["x", "y", "z"].iter().enumerate() {
                let e = mean(self.pos_axis[a]).sqrt();
                let r = mean(self.pos_ref_sq[a]).sqrt();
                rmse.push(AxisRmse { axis: axis.to_string(), rmse: e, rmse_percent: (r > 0.0).then(|| 100.0 * e / r) });
            }
            100.0 * mean(self.pos_e2).sqrt()
        });
        let armse_deg = (ix.att.is_some() && ix.att_ref.is_some()).then(|| {
            for (k, axis) in ["phi", "theta", "psi"].iter().enumerate() {
                let e = mean(self.att_axis[k]).sqrt();
                let r = mean(self.att_ref_sq[k]).sqrt();
                rmse.push(AxisRmse { axis: axis.to_string(), rmse: e, rmse_percent: (r > 0.0).then(|| 100.0 * e / r) });
            }
            mean(self.att_e2).sqrt().to_degrees()
        });
        let has_inputs = !ix.inputs.is_empty();
        let failed_solves = ix.failures.and_then(|_| self.failures.is_finite().then_some(self.failures.max(0.0) as u64));
        let (status, status_reason) = if let Some(e) = &o.error {
            (Status::Failed, Some(e.to_string()))
        } else if let Some(l) = &self.loss {
            (Status::Lost, Some(format!("lost at t = {:.2} s: {}", l.time, l.reason)))
        } else if let Some(f) = failed_solves.filter(|&f| f > 0) {
            (Status::Failed, Some(format!("{f} failed solves of the controller")))
        } else {
            (Status::Ok, None)
        };
        let tracking = prmse_cm.map(|p| self.judge(p));
        let verdict = match status {
            Status::Failed => Some(Verdict::Failed),
            Status::Lost => Some(Verdict::Lost),
            Status::Ok => tracking.as_ref().map(|t| if t.outside.is_empty() { Verdict::Tracks } else { Verdict::Degraded }),
        };
        Metrics {
            status,
            status_reason,
            verdict,
            tracking,
            scenario: self.scenario.clone(),
            controller: None,
            provenance: None,
            loss: self.loss.clone(),
            error: o.error.as_ref().map(ToString::to_string),
            terminated: o.terminated.as_ref().map(|t| (t.instance.clone(), t.time)),
            samples: n,
            prmse_cm,
            armse_deg,
            max_position_error_m: prmse_cm.map(|_| self.max_error),
            cse: has_inputs.then(|| self.cse.clone()),
            cee: has_inputs.then(|| self.cee.clone()),
            inputs: self.spec.inputs.clone(),
            rmse,
            limit_violations: self.limits.as_ref().filter(|_| has_inputs).map(|(lo, hi)| Violations {
                count: self.violations,
                worst_excess: self.worst.clone(),
                min: lo.clone(),
                max: hi.clone(),
            }),
            rotor_saturation: (!ix.saturation.is_empty()).then_some(Saturation { count: self.saturated, per_rotor: self.per_rotor.clone() }),
            failed_solves,
            settling: (ix.pos.is_some() && ix.pos_ref.is_some() && n > 0).then_some(Settling {
                position_within_m: SETTLED_M,
                position_from_s: self.settled_since,
                tilt_below_deg: UPRIGHT_DEG,
                tilt_from_s: if self.tilt_seen { self.upright_since } else { None },
                final_position_error_m: self.final_error,
            }),
            clearance: self.min_clearance.map(|(min_m, at_s)| Clearance {
                variable: self.spec.clearance.clone().unwrap_or_default(),
                obstacles: self.obstacles,
                min_m,
                at_s,
                eps_m: self.eps,
                kept: self.eps.map(|e| min_m >= e),
                spheres: self.spheres.clone(),
                vehicle_d_m: self.vehicle_d,
            }),
            estimate_rmse_m: (ix.pos.is_some() && ix.estimate.is_some()).then(|| mean(self.estimate_e2).sqrt()),
            step_time: o.step_times.iter().map(|s| TimeStats::of(&s.instance, &s.seconds)).collect(),
            call_time: o.step_times.iter().map(|s| TimeStats::of(&s.instance, &s.calls)).collect(),
            wall_seconds: o.wall_seconds,
            loop_seconds: o.loop_seconds,
            sim_seconds: o.sim_seconds,
            real_time_factor: if o.loop_seconds > 0.0 { o.sim_seconds / o.loop_seconds } else { f64::INFINITY },
        }
    }
}

/// A length for people: m, mm or µm, three significant digits.
fn length(m: f64) -> String {
    let a = m.abs();
    if !a.is_finite() || a >= 1.0 {
        format!("{m:.3} m")
    } else if a >= 1e-3 {
        format!("{:.3} mm", 1e3 * m)
    } else {
        format!("{:.3} µm", 1e6 * m)
    }
}

impl Metrics {
    /// The human summary printed after a run: the status first.
    pub fn summary(&self) -> String {
        let of = match &self.controller {
            Some(c) => format!("scenario {}, controller {c}", self.scenario),
            None => format!("scenario {}", self.scenario),
        };
        let mut s = match (self.status, &self.tracking) {
            (Status::Ok, Some(t)) if t.outside.is_empty() => {
                format!("status: ok, tracks (PRMSE ≤ {} cm, peak error ≤ {} m after {} s) — {of}\n", t.prmse_bound_cm, t.peak_bound_m, t.after_s)
            }
            (Status::Ok, Some(t)) => format!("status: ok, DEGRADED ({}) — {of}\n", t.outside.join(", ")),
            (Status::Ok, None) => format!("status: ok — {of}\n"),
            (st, _) => format!("status: {} — {} ({of})\n", st.name().to_uppercase(), self.status_reason.as_deref().unwrap_or("")),
        };
        if let (Some(l), Status::Failed) = (&self.loss, self.status) {
            s.push_str(&format!("  the vehicle was lost before: {} (t = {:.2} s)\n", l.reason, l.time));
        }
        if let Some((inst, t)) = &self.terminated {
            s.push_str(&format!("  instance '{inst}' ended the simulation at t = {} s (fmi2Terminated)\n", fmi2_sys::Time(*t)));
        }
        s.push_str(&format!(
            "  {} samples, {:.2} s simulated in {:.3} s (step loop {:.3} s, {:.0}x real time)\n",
            self.samples, self.sim_seconds, self.wall_seconds, self.loop_seconds, self.real_time_factor
        ));
        let mut line = String::new();
        if let Some(p) = self.prmse_cm {
            line.push_str(&format!("  PRMSE {p:.3} cm"));
        }
        if let Some(e) = self.max_position_error_m {
            line.push_str(&format!("  worst position error {e:.3} m"));
        }
        if let Some(a) = self.armse_deg {
            line.push_str(&format!("  ARMSE {a:.3} deg"));
        }
        if !line.is_empty() {
            s.push_str(&line);
            if self.status == Status::Failed {
                s.push_str(&format!("  (partial: the {} samples before the failure)", self.samples));
            }
            s.push('\n');
        }
        if !self.rmse.is_empty() {
            s.push_str("  RMSE%:");
            for r in &self.rmse {
                match r.rmse_percent {
                    Some(p) => s.push_str(&format!(" {} {p:.2}", r.axis)),
                    None => s.push_str(&format!(" {} -", r.axis)),
                }
            }
            s.push('\n');
        }
        if let (Some(cse), Some(cee)) = (&self.cse, &self.cee) {
            let f = |v: &[f64]| v.iter().map(|x| format!("{x:.4e}")).collect::<Vec<_>>().join(", ");
            s.push_str(&format!("  CSE [{}]\n  CEE [{}]\n", f(cse), f(cee)));
        }
        if let Some(v) = &self.limit_violations {
            s.push_str(&format!("  wrench-box violations: {} of {} samples\n", v.count, self.samples));
        }
        if let Some(r) = &self.rotor_saturation {
            let per: Vec<String> = r.per_rotor.iter().map(|c| c.to_string()).collect();
            s.push_str(&format!("  rotor commands outside [w_min, w_max]: {} of {} samples (per rotor {})\n", r.count, self.samples, per.join(", ")));
        }
        if let Some(f) = self.failed_solves {
            s.push_str(&format!("  failed solves: {f}\n"));
        }
        if let Some(st) = &self.settling {
            let from = |x: Option<f64>| x.map_or("not reached by the end".to_string(), |t| format!("from t = {t:.2} s"));
            s.push_str(&format!(
                "  settling: error within {} m {}, tilt below {}° {}; final position error {}\n",
                st.position_within_m,
                from(st.position_from_s),
                st.tilt_below_deg,
                from(st.tilt_from_s),
                length(st.final_position_error_m)
            ));
        }
        if let Some(c) = &self.clearance {
            let n = c.obstacles.map_or(String::new(), |n| format!("{n} obstacles, "));
            let verdict = match (c.eps_m, c.kept) {
                (Some(e), Some(true)) => format!(" against eps = {e} m: kept"),
                (Some(e), _) => format!(" against eps = {e} m: NOT KEPT"),
                _ => String::new(),
            };
            s.push_str(&format!("  clearance: {n}smallest {:.4} m at t = {:.2} s{verdict}\n", c.min_m, c.at_s));
        }
        if !self.call_time.is_empty() {
            s.push_str("  time per step in each instance's FMI calls (get, set, fmi2DoStep), and in fmi2DoStep alone:\n");
        }
        for (t, d) in self.call_time.iter().zip(&self.step_time) {
            s.push_str(&format!(
                "  {:<10} all calls mean {:.2} us, median {:.2} us, p95 {:.2} us, max {:.2} us; fmi2DoStep median {:.2} us\n",
                t.instance, t.mean_us, t.median_us, t.p95_us, t.max_us, d.median_us
            ));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    fn outcome() -> Outcome {
        Outcome {
            scenario: "t".into(),
            steps: 3,
            rows: 4,
            loop_seconds: 0.5,
            wall_seconds: 1.0,
            sim_seconds: 1.0,
            step_times: vec![],
            columns: vec![],
            warnings: vec![],
            fmu_call_seconds: None,
            exchanged: 0,
            terminated: None,
            error: None,
        }
    }

    /// Feed rows of named columns through an accumulator.
    fn run(spec: &MetricsSpec, loss: &LossSpec, rows: &[(&str, Vec<f64>)]) -> Metrics {
        let mut watch = Vec::new();
        let mut acc = Accumulator::new(spec, loss, "t", &mut watch);
        acc.limits = (!spec.input_max.is_empty()).then(|| (spec.input_min.clone(), spec.input_max.clone()));
        let n = rows[0].1.len();
        for k in 0..n {
            let w: Vec<f64> = watch.iter().map(|w| rows.iter().find(|(c, _)| *c == w.name).map_or(f64::NAN, |(_, v)| v[k])).collect();
            acc.push(k as f64 * 0.01, &w);
        }
        acc.finish(&outcome())
    }

    /// A run along x with the given errors (m) at t = 0, 0.01, ... judged by `bounds`.
    fn judged(errors: &[f64], bounds: TrackingSpec) -> Metrics {
        let spec = MetricsSpec { position: names(&["x", "y", "y"]), position_ref: names(&["xr", "y", "y"]), ..MetricsSpec::default() };
        let mut watch = Vec::new();
        let mut acc = Accumulator::new(&spec, &LossSpec::default(), "t", &mut watch).tracking(&bounds);
        for (k, e) in errors.iter().enumerate() {
            let w: Vec<f64> = watch.iter().map(|w| if w.name == "x" { *e } else { 0.0 }).collect();
            acc.push(k as f64 * 0.01, &w);
        }
        acc.finish(&outcome())
    }

    #[test]
    fn the_verdict_is_tracks_only_within_both_bounds_and_says_which_it_broke() {
        let b = |prmse_cm, peak_m, after_s| TrackingSpec { prmse_cm, peak_m, after_s };
        // errors 0.3 (t0, not counted), 0.2, 0.1, 0.1: PRMSE 100 sqrt(0.06/3) = 14.14 cm
        let e = [0.3, 0.2, 0.1, 0.1];
        let m = judged(&e, b(15.0, 0.15, 0.015));
        assert_eq!(m.verdict, Some(Verdict::Tracks), "{:?}", m.tracking);
        let t = m.tracking.clone().unwrap();
        assert_eq!((t.peak_after_m, t.outside.len()), (Some(0.1), 0));
        // the PRMSE bound just below the run's
        let m = judged(&e, b(14.1, 0.15, 0.015));
        assert_eq!(m.verdict, Some(Verdict::Degraded));
        assert_eq!(m.tracking.unwrap().outside, vec!["PRMSE 14.14 cm > 14.1 cm".to_string()]);
        // the peak counts from after_s on: 0.2 m at t = 0.01 s is inside the transient at 0.015
        // and outside it at 0.01
        assert_eq!(judged(&e, b(15.0, 0.15, 0.01)).verdict, Some(Verdict::Degraded));
        let m = judged(&e, b(15.0, 0.15, 0.01));
        assert_eq!(m.tracking.unwrap().outside, vec!["peak error 0.20 m > 0.15 m after 0.01 s".to_string()]);
        // a run that ends before after_s is judged by its PRMSE alone
        assert_eq!(judged(&e, b(15.0, 0.0, 10.0)).tracking.unwrap().peak_after_m, None);
        assert_eq!(judged(&e, b(15.0, 0.0, 10.0)).verdict, Some(Verdict::Tracks));
        // a non-finite error breaks the bound (and loses the vehicle): never "tracks"
        let m = judged(&[0.0, 0.1, f64::NAN], b(1e9, 1e9, 0.0));
        assert_eq!((m.status, m.verdict), (Status::Lost, Some(Verdict::Lost)));
        // no position: no verdict on an ok run
        let none = Accumulator::new(&MetricsSpec::default(), &LossSpec::default(), "t", &mut Vec::new()).finish(&outcome());
        assert_eq!((none.verdict, none.tracking), (None, None));
    }

    #[test]
    fn metrics_match_hand_computed_values_over_k_1_to_n() {
        let spec = MetricsSpec {
            position: names(&["x", "y", "z"]),
            position_ref: names(&["xr", "yr", "zr"]),
            attitude: names(&["zero", "zero", "psi"]),
            attitude_ref: names(&["zero", "zero", "psid"]),
            inputs: names(&["T"]),
            input_min: vec![0.0],
            input_max: vec![9.3585],
            ..MetricsSpec::default()
        };
        let m = run(
            &spec,
            &LossSpec::default(),
            &[
                ("x", vec![0.0, 0.0, 0.0, 0.0, 0.0]),
                ("y", vec![0.0; 5]),
                ("z", vec![1.0; 5]),
                // the first sample (t0) is not counted: its 1 m error does not enter
                ("xr", vec![1.0, 0.03, 0.04, 0.03, 0.04]),
                ("yr", vec![0.0; 5]),
                ("zr", vec![1.0; 5]),
                ("T", vec![0.5, 1.0, 2.0, 4.0, 12.0]),
                ("psi", vec![179f64.to_radians(); 5]),
                ("psid", vec![(-179f64).to_radians(); 5]),
                ("zero", vec![0.0; 5]),
            ],
        );
        assert_eq!(m.samples, 4);
        // mean of e^2 = (9 + 16 + 9 + 16)/4 cm^2 = 12.5
        assert!((m.prmse_cm.unwrap() - 12.5f64.sqrt()).abs() < 1e-12);
        assert!((m.max_position_error_m.unwrap() - 0.04).abs() < 1e-15);
        // the yaw error wraps to 2 degrees
        assert!((m.armse_deg.unwrap() - 2.0).abs() < 1e-9);
        assert_eq!(m.cse.clone().unwrap(), vec![1.0 + 4.0 + 16.0 + 144.0]);
        // CEE uses u[0] as the value before k = 1
        assert_eq!(m.cee.clone().unwrap(), vec![0.25 + 1.0 + 4.0 + 64.0]);
        let v = m.limit_violations.clone().unwrap();
        assert_eq!(v.count, 1);
        assert!((v.worst_excess[0] - (12.0 - 9.3585)).abs() < 1e-12);
        assert!((m.rmse[0].rmse_percent.unwrap() - 100.0).abs() < 1e-9);
        assert!(m.rmse[1].rmse_percent.is_none());
        assert_eq!(m.status, Status::Ok);
        assert_eq!(m.real_time_factor, 2.0);
    }

    #[test]
    fn a_sustained_position_error_or_a_flip_is_a_loss() {
        let spec = MetricsSpec {
            position: names(&["x", "y", "z"]),
            position_ref: names(&["r", "r", "r"]),
            attitude: names(&["phi", "zero", "zero"]),
            attitude_ref: names(&["zero", "zero", "zero"]),
            ..MetricsSpec::default()
        };
        let loss = LossSpec { position_error_m: 1.0, duration_s: 0.02, tilt_deg: 90.0 };
        let far = |k: usize| if k >= 2 { 5.0 } else { 0.0 };
        let m = run(
            &spec,
            &loss,
            &[("x", (0..6).map(far).collect()), ("y", vec![0.0; 6]), ("z", vec![0.0; 6]), ("r", vec![0.0; 6]), ("phi", vec![0.0; 6]), ("zero", vec![0.0; 6])],
        );
        assert_eq!(m.status, Status::Lost);
        let l = m.loss.unwrap();
        // detected when the error had stayed above 1 m for the duration (from 0.02 s to 0.04 s)
        assert!((l.time - 0.04).abs() < 1e-12 && l.reason.contains("since t = 0.02"), "{l:?}");
        // a short excursion is not a loss
        let blip = |k: usize| if k == 2 { 5.0 } else { 0.0 };
        let m = run(
            &spec,
            &loss,
            &[("x", (0..6).map(blip).collect()), ("y", vec![0.0; 6]), ("z", vec![0.0; 6]), ("r", vec![0.0; 6]), ("phi", vec![0.0; 6]), ("zero", vec![0.0; 6])],
        );
        assert_eq!(m.status, Status::Ok);
        // a roll of 100 deg is a loss at once
        let m = run(
            &spec,
            &loss,
            &[
                ("x", vec![0.0; 6]),
                ("y", vec![0.0; 6]),
                ("z", vec![0.0; 6]),
                ("r", vec![0.0; 6]),
                ("phi", vec![0.0, 0.0, 0.0, 100f64.to_radians(), 0.0, 0.0]),
                ("zero", vec![0.0; 6]),
            ],
        );
        assert_eq!(m.status, Status::Lost);
        assert!(m.status_reason.unwrap().contains("tilt 100 deg"));
    }

    #[test]
    fn failed_solves_and_errors_set_the_status() {
        let spec = MetricsSpec { solver_failures: Some("f".into()), rotor_saturation: names(&["s1", "s2"]), ..MetricsSpec::default() };
        let m = run(&spec, &LossSpec::default(), &[("f", vec![0.0, 0.0, 2.0]), ("s1", vec![0.0, 1.0, 1.0]), ("s2", vec![0.0, 0.0, 1.0])]);
        assert_eq!(m.failed_solves, Some(2));
        assert_eq!(m.status, Status::Failed);
        let r = m.rotor_saturation.unwrap();
        assert_eq!((r.count, r.per_rotor.clone()), (2, vec![2, 1]));
        let mut acc = Accumulator::new(&MetricsSpec::default(), &LossSpec::default(), "t", &mut Vec::new());
        acc.push(0.0, &[]);
        let o = Outcome { error: Some(cosim::Error::Scenario("boom".into())), ..outcome() };
        let m = acc.finish(&o);
        assert_eq!((m.status, m.status_reason.as_deref()), (Status::Failed, Some("boom")));
    }

    #[test]
    fn settling_and_clearance_are_the_last_entry_into_the_band_and_the_minimum() {
        let spec = MetricsSpec {
            position: names(&["x", "zero", "zero"]),
            position_ref: names(&["zero", "zero", "zero"]),
            attitude: names(&["phi", "zero", "zero"]),
            attitude_ref: names(&["zero", "zero", "zero"]),
            clearance: Some("c".into()),
            ..MetricsSpec::default()
        };
        // inside 0.1 m at 0.02 s, out again at 0.03 s, in for good from 0.04 s; tilt 10° until 0.02 s
        let x = vec![0.5, 0.3, 0.05, 0.2, 0.05, 0.01];
        let phi: Vec<f64> = [10.0, 10.0, 10.0, 1.0, 1.0, 1.0].iter().map(|d: &f64| d.to_radians()).collect();
        let c = vec![0.3, 0.2, 0.06, 0.04, 0.1, 0.2];
        let m = run(&spec, &LossSpec::default(), &[("x", x.clone()), ("zero", vec![0.0; 6]), ("phi", phi.clone()), ("c", c)]);
        let st = m.settling.clone().unwrap();
        assert_eq!(st.position_from_s, Some(0.04));
        assert_eq!(st.tilt_from_s, Some(0.03));
        assert_eq!(st.final_position_error_m, 0.01);
        let cl = m.clearance.clone().unwrap();
        assert_eq!((cl.min_m, cl.at_s), (0.04, 0.03));
        assert_eq!(m.status, Status::Ok);
        // ending outside the band: not settled; a negative clearance is a collision
        let mut x2 = x.clone();
        x2[5] = 0.5;
        let m = run(&spec, &LossSpec::default(), &[("x", x2), ("zero", vec![0.0; 6]), ("phi", phi), ("c", vec![0.3, 0.2, -0.01, 0.1, 0.1, 0.1])]);
        assert_eq!(m.settling.unwrap().position_from_s, None);
        assert_eq!(m.status, Status::Lost);
        assert!(m.status_reason.unwrap().contains("collision"));
    }

    #[test]
    fn percentiles() {
        let s = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&s, 50.0), 3.0);
        assert_eq!(percentile(&s, 100.0), 5.0);
        assert_eq!(percentile(&s, 95.0), 4.8);
    }
}
