//! The metrics of SPEC §8 (thesis §3.6), computed from the recorded series of a run.
//!
//! Over the recorded samples `k = 1..n` (every communication point from `t0` to `t_end`):
//! - `cse[i] = sum_k u_i[k]^2` (eq. 3.47), `cee[i] = sum_k (u_i[k] - u_i[k-1])^2` (eq. 3.48);
//! - `prmse_cm = 100 sqrt(mean_k ||xi_d - xi||^2)` (eq. 3.49);
//! - `armse_deg = sqrt(mean_k (e_phi^2 + e_theta^2 + e_psi^2))` in degrees (eq. 3.50), with the
//!   controller's own desired angles; each angle error is wrapped to `(-180°, 180°]` so that a
//!   yaw of +179° against -179° counts as 2°;
//! - per-axis `rmse_percent` (Table 3.2): `100 RMSE / RMS(reference)`, the normalisation the
//!   thesis leaves undefined (an axis whose reference RMS is zero reports `null`);
//! - input-limit violations: samples where any input is outside its limits by more than
//!   `1e-9 (1 + |limit|)`, and the worst excess per input;
//! - per-instance `fmi2DoStep` time: mean, median, p95, max (µs); wall time; real-time factor
//!   (simulated seconds per wall second of the step loop).

use serde::Serialize;

use crate::scenario::MetricsSpec;
use crate::sim::Outcome;

#[derive(Clone, Debug, Serialize)]
pub struct TimeStats {
    pub instance: String,
    pub mean_us: f64,
    pub median_us: f64,
    pub p95_us: f64,
    pub max_us: f64,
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
}

#[derive(Clone, Debug, Serialize)]
pub struct Metrics {
    pub scenario: String,
    pub samples: usize,
    pub prmse_cm: Option<f64>,
    pub armse_deg: Option<f64>,
    pub cse: Option<Vec<f64>>,
    pub cee: Option<Vec<f64>>,
    pub inputs: Vec<String>,
    pub rmse: Vec<AxisRmse>,
    pub limit_violations: Option<Violations>,
    pub step_time: Vec<TimeStats>,
    pub wall_seconds: f64,
    pub loop_seconds: f64,
    pub sim_seconds: f64,
    pub real_time_factor: f64,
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

pub fn time_stats(instance: &str, seconds: &[f64]) -> TimeStats {
    let mut s: Vec<f64> = seconds.iter().map(|x| x * 1e6).collect();
    s.sort_by(f64::total_cmp);
    let mean = if s.is_empty() { f64::NAN } else { s.iter().sum::<f64>() / s.len() as f64 };
    TimeStats {
        instance: instance.to_string(),
        mean_us: mean,
        median_us: percentile(&s, 50.0),
        p95_us: percentile(&s, 95.0),
        max_us: s.last().copied().unwrap_or(f64::NAN),
    }
}

fn wrap_pi(a: f64) -> f64 {
    let w = (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    if w == -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        w
    }
}

fn cols<'a>(o: &'a Outcome, names: &[String]) -> Option<Vec<&'a [f64]>> {
    if names.is_empty() {
        return None;
    }
    names.iter().map(|n| o.series.get(n)).collect()
}

pub fn compute(o: &Outcome, spec: &MetricsSpec) -> Metrics {
    let n = o.series.time.len();
    let mean = |f: &dyn Fn(usize) -> f64| if n == 0 { f64::NAN } else { (0..n).map(f).sum::<f64>() / n as f64 };
    let mut rmse = Vec::new();
    let pos = cols(o, &spec.position);
    let pos_ref = cols(o, &spec.position_ref);
    let prmse_cm = match (&pos, &pos_ref) {
        (Some(p), Some(r)) => {
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                let e = mean(&|k| (r[i][k] - p[i][k]).powi(2)).sqrt();
                let rms = mean(&|k| r[i][k].powi(2)).sqrt();
                rmse.push(AxisRmse { axis: axis.to_string(), rmse: e, rmse_percent: (rms > 0.0).then(|| 100.0 * e / rms) });
            }
            Some(100.0 * mean(&|k| (0..3).map(|i| (r[i][k] - p[i][k]).powi(2)).sum()).sqrt())
        }
        _ => None,
    };
    let att = cols(o, &spec.attitude);
    let att_ref = cols(o, &spec.attitude_ref);
    let armse_deg = match (&att, &att_ref) {
        (Some(a), Some(r)) => {
            for (i, axis) in ["phi", "theta", "psi"].iter().enumerate() {
                let e = mean(&|k| wrap_pi(r[i][k] - a[i][k]).powi(2)).sqrt();
                let rms = mean(&|k| r[i][k].powi(2)).sqrt();
                rmse.push(AxisRmse { axis: axis.to_string(), rmse: e, rmse_percent: (rms > 0.0).then(|| 100.0 * e / rms) });
            }
            Some(mean(&|k| (0..3).map(|i| wrap_pi(r[i][k] - a[i][k]).powi(2)).sum()).sqrt().to_degrees())
        }
        _ => None,
    };
    let u = cols(o, &spec.inputs);
    let cse = u.as_ref().map(|u| u.iter().map(|c| c.iter().map(|x| x * x).sum()).collect());
    let cee = u.as_ref().map(|u| u.iter().map(|c| c.windows(2).map(|w| (w[1] - w[0]).powi(2)).sum()).collect());
    let limit_violations = u.as_ref().filter(|_| !spec.input_min.is_empty() || !spec.input_max.is_empty()).map(|u| {
        let mut count = 0;
        let mut worst = vec![0.0f64; u.len()];
        for k in 0..n {
            let mut any = false;
            for (i, c) in u.iter().enumerate() {
                let x = c[k];
                let mut excess = 0.0f64;
                if let Some(&lo) = spec.input_min.get(i) {
                    if x < lo - 1e-9 * (1.0 + lo.abs()) {
                        excess = lo - x;
                    }
                }
                if let Some(&hi) = spec.input_max.get(i) {
                    if x > hi + 1e-9 * (1.0 + hi.abs()) {
                        excess = x - hi;
                    }
                }
                if excess > 0.0 {
                    any = true;
                    worst[i] = worst[i].max(excess);
                }
            }
            count += any as u64;
        }
        Violations { count, worst_excess: worst }
    });
    Metrics {
        scenario: o.scenario.clone(),
        samples: n,
        prmse_cm,
        armse_deg,
        cse,
        cee,
        inputs: spec.inputs.clone(),
        rmse,
        limit_violations,
        step_time: o.step_times.iter().map(|s| time_stats(&s.instance, &s.seconds)).collect(),
        wall_seconds: o.wall_seconds,
        loop_seconds: o.loop_seconds,
        sim_seconds: o.sim_seconds,
        real_time_factor: if o.loop_seconds > 0.0 { o.sim_seconds / o.loop_seconds } else { f64::INFINITY },
    }
}

impl Metrics {
    /// The human summary printed after a run.
    pub fn summary(&self) -> String {
        let mut s = format!("scenario {}: {} samples, {:.1} s simulated", self.scenario, self.samples, self.sim_seconds);
        s.push_str(&format!(
            " in {:.3} s (step loop {:.3} s, {:.0}x real time)\n",
            self.wall_seconds, self.loop_seconds, self.real_time_factor
        ));
        if let Some(p) = self.prmse_cm {
            s.push_str(&format!("  PRMSE {p:.3} cm"));
        }
        if let Some(a) = self.armse_deg {
            s.push_str(&format!("  ARMSE {a:.3} deg"));
        }
        if self.prmse_cm.is_some() || self.armse_deg.is_some() {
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
            s.push_str(&format!("  input-limit violations: {} samples\n", v.count));
        }
        for t in &self.step_time {
            s.push_str(&format!(
                "  {:<10} fmi2DoStep mean {:.2} us, median {:.2} us, p95 {:.2} us, max {:.2} us\n",
                t.instance, t.mean_us, t.median_us, t.p95_us, t.max_us
            ));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Series;

    fn outcome(cols: &[(&str, Vec<f64>)]) -> Outcome {
        let n = cols[0].1.len();
        let mut series = Series { time: (0..n).map(|k| k as f64 * 0.01).collect(), ..Default::default() };
        for (k, v) in cols {
            series.columns.insert(k.to_string(), v.clone());
        }
        Outcome {
            scenario: "t".into(),
            steps: n as u64 - 1,
            loop_seconds: 0.5,
            wall_seconds: 1.0,
            sim_seconds: 1.0,
            step_times: vec![],
            series,
            columns: vec![],
            warnings: vec![],
            fmu_call_seconds: None,
            terminated: None,
        }
    }

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn metrics_match_hand_computed_values() {
        let o = outcome(&[
            ("x", vec![0.0, 0.0, 0.0, 0.0]),
            ("y", vec![0.0; 4]),
            ("z", vec![1.0; 4]),
            ("xr", vec![0.03, 0.04, 0.03, 0.04]),
            ("yr", vec![0.0; 4]),
            ("zr", vec![1.0; 4]),
            ("T", vec![1.0, 2.0, 4.0, 12.0]),
            ("psi", vec![179f64.to_radians(); 4]),
            ("psid", vec![(-179f64).to_radians(); 4]),
            ("zero", vec![0.0; 4]),
        ]);
        let spec = MetricsSpec {
            position: names(&["x", "y", "z"]),
            position_ref: names(&["xr", "yr", "zr"]),
            attitude: names(&["zero", "zero", "psi"]),
            attitude_ref: names(&["zero", "zero", "psid"]),
            inputs: names(&["T"]),
            input_min: vec![0.0],
            input_max: vec![9.3585],
        };
        let m = compute(&o, &spec);
        // mean of e^2 = (9 + 16 + 9 + 16)/4 cm^2 = 12.5
        assert!((m.prmse_cm.unwrap() - 12.5f64.sqrt()).abs() < 1e-12);
        // the yaw error wraps to 2 degrees
        assert!((m.armse_deg.unwrap() - 2.0).abs() < 1e-9);
        assert_eq!(m.cse.unwrap(), vec![1.0 + 4.0 + 16.0 + 144.0]);
        assert_eq!(m.cee.unwrap(), vec![1.0 + 4.0 + 64.0]);
        let v = m.limit_violations.unwrap();
        assert_eq!(v.count, 1);
        assert!((v.worst_excess[0] - (12.0 - 9.3585)).abs() < 1e-12);
        // x axis: RMSE 0.0354 m over reference RMS 0.0354 m = 100 %; y has no reference: None
        assert!((m.rmse[0].rmse_percent.unwrap() - 100.0).abs() < 1e-9);
        assert!(m.rmse[1].rmse_percent.is_none());
        assert_eq!(m.real_time_factor, 2.0);
    }

    #[test]
    fn percentiles() {
        let s = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&s, 50.0), 3.0);
        assert_eq!(percentile(&s, 100.0), 5.0);
        assert_eq!(percentile(&s, 95.0), 4.8);
    }
}
