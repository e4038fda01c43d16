//! `quadsim sweep`: one scenario over a list of seeds and/or controllers, in parallel threads.
//!
//! Each run owns its FMU instances (the FMUs are unpacked per run: an `fmi` instance may not
//! move between threads); the seed reaches the scenario's random signals and every FMU parameter
//! named `seed`; a controller name `c` replaces the FMU of the controller instance with `c.fmu`.
//! The result is one CSV table with a row per run, in the order of the runs, whether it
//! succeeded or not.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use crate::metrics::{Metrics, Status};
use crate::scenario::Scenario;
use crate::sim::RunOptions;

/// Seeds a sweep may have.
pub const MAX_SEEDS: u64 = 1_000_000;

pub struct SweepRun {
    pub controller: Option<String>,
    pub seed: u64,
    /// The run's metrics (with its status: ok, lost, or failed part-way), or why it could not
    /// start.
    pub result: Result<Metrics, String>,
}

impl SweepRun {
    /// ok, lost or failed (a run that could not start is failed).
    pub fn status(&self) -> Status {
        self.result.as_ref().map_or(Status::Failed, |m| m.status)
    }

    /// Why the status is not ok.
    pub fn reason(&self) -> Option<String> {
        match &self.result {
            Ok(m) => m.status_reason.clone(),
            Err(e) => Some(e.clone()),
        }
    }
}

/// Parse `0..50` (end exclusive) or `1,2,7`.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>, String> {
    if let Some((a, b)) = s.split_once("..") {
        let a: u64 = a.trim().parse().map_err(|_| format!("--seeds {s}: bad start"))?;
        let b: u64 = b.trim().parse().map_err(|_| format!("--seeds {s}: bad end"))?;
        if b <= a {
            return Err(format!("--seeds {s}: empty range"));
        }
        if b - a > MAX_SEEDS {
            return Err(format!("--seeds {s}: {} seeds, more than the {MAX_SEEDS} a sweep may have", b - a));
        }
        return Ok((a..b).collect());
    }
    let seeds: Vec<u64> = s.split(',').map(|x| x.trim().parse().map_err(|_| format!("--seeds {s}: '{x}' is not a seed"))).collect::<Result<_, _>>()?;
    if seeds.len() as u64 > MAX_SEEDS {
        return Err(format!("--seeds: more than {MAX_SEEDS} seeds"));
    }
    Ok(seeds)
}

pub fn sweep(
    scn: &Scenario,
    base: &RunOptions,
    seeds: &[u64],
    controllers: &[String],
    controller_instance: &str,
    jobs: usize,
) -> Result<Vec<SweepRun>, String> {
    if !controllers.is_empty() && !scn.fmu.iter().any(|f| f.name == controller_instance) {
        return Err(format!("scenario '{}' has no instance '{controller_instance}' to swap controllers in", scn.name));
    }
    let ctrls: Vec<Option<String>> = if controllers.is_empty() { vec![None] } else { controllers.iter().cloned().map(Some).collect() };
    let plan: Vec<(Option<String>, u64)> = ctrls.iter().flat_map(|c| seeds.iter().map(move |&s| (c.clone(), s))).collect();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<SweepRun>>> = Mutex::new((0..plan.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..jobs.max(1).min(plan.len().max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some((ctrl, seed)) = plan.get(i).cloned() else { break };
                let mut opts = base.clone();
                opts.seed = Some(seed);
                opts.out = None;
                opts.progress = false;
                opts.minimal_record = true;
                let scn_run = match &ctrl {
                    Some(c) => scn.with_controller(controller_instance, c),
                    None => Ok(scn.clone()),
                };
                let result = scn_run.and_then(|s| crate::runner::execute(&s, &opts, &[])).map(|r| r.metrics);
                if let Ok(mut r) = results.lock() {
                    r[i] = Some(SweepRun { controller: ctrl, seed, result });
                }
            });
        }
    });
    let all = results.into_inner().map_err(|_| "a sweep thread panicked".to_string())?;
    all.into_iter().map(|r| r.ok_or_else(|| "a sweep run did not finish".to_string())).collect()
}

fn opt(x: Option<f64>) -> String {
    x.map(|v| format!("{v}")).unwrap_or_default()
}

/// The sweep table (CSV).
pub fn table(scenario: &str, runs: &[SweepRun]) -> String {
    let mut s = String::from(
        "scenario,controller,seed,status,prmse_cm,armse_deg,max_position_error_m,cse_T,cse_tau_x,cse_tau_y,cse_tau_z,cee_T,cee_tau_x,cee_tau_y,cee_tau_z,violations,rotor_saturation,failed_solves,loop_seconds,real_time_factor,reason\n",
    );
    for r in runs {
        let ctrl = r.controller.clone().unwrap_or_default();
        let reason = r.reason().map(|e| format!("\"{}\"", e.replace(['"', '\n', '\r'], "'"))).unwrap_or_default();
        match &r.result {
            Ok(m) => {
                let four = |v: &Option<Vec<f64>>| {
                    (0..4).map(|i| v.as_ref().and_then(|v| v.get(i).copied()).map(|x| format!("{x}")).unwrap_or_default()).collect::<Vec<_>>().join(",")
                };
                s.push_str(&format!(
                    "{scenario},{ctrl},{},{},{},{},{},{},{},{},{},{},{},{},{reason}\n",
                    r.seed,
                    m.status.name(),
                    opt(m.prmse_cm),
                    opt(m.armse_deg),
                    opt(m.max_position_error_m),
                    four(&m.cse),
                    four(&m.cee),
                    m.limit_violations.as_ref().map(|v| v.count.to_string()).unwrap_or_default(),
                    m.rotor_saturation.as_ref().map(|v| v.count.to_string()).unwrap_or_default(),
                    m.failed_solves.map(|v| v.to_string()).unwrap_or_default(),
                    m.loop_seconds,
                    m.real_time_factor
                ));
            }
            Err(_) => {
                s.push_str(&format!("{scenario},{ctrl},{},failed,,,,,,,,,,,,,,,,,{reason}\n", r.seed));
            }
        }
    }
    s
}

pub fn write_table(path: &Path, scenario: &str, runs: &[SweepRun]) -> Result<(), String> {
    if let Some(p) = path.parent() {
        std::fs::create_dir_all(p).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    std::fs::write(path, table(scenario, runs)).map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_parse() {
        assert_eq!(parse_seeds("0..3").unwrap(), vec![0, 1, 2]);
        assert_eq!(parse_seeds("4, 9").unwrap(), vec![4, 9]);
        assert!(parse_seeds("3..3").is_err());
        assert!(parse_seeds("a").is_err());
        assert!(parse_seeds("0..18446744073709551615").unwrap_err().contains("more than"));
    }
}
