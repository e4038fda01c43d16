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
use crate::scenario::{Scenario, Value};
use crate::sim::RunOptions;

/// Seeds a sweep may have.
pub const MAX_SEEDS: u64 = 1_000_000;

/// One run of a sweep: the controller swapped in (if any), the seed, and the grid's parameter
/// values (`instance.variable` or a scenario-wide name, as `--set` takes them).
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    pub controller: Option<String>,
    pub seed: u64,
    pub set: Vec<(String, Value)>,
}

pub struct SweepRun {
    pub case: Case,
    /// The run's metrics (with its status: ok, lost, or failed part-way), or why it could not
    /// start.
    pub result: Result<Metrics, String>,
}

impl SweepRun {
    pub fn controller(&self) -> Option<&str> {
        self.case.controller.as_deref()
    }

    pub fn seed(&self) -> u64 {
        self.case.seed
    }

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

/// Parse one grid axis `ctrl.q_x=1,2.5,4` (numbers or booleans).
pub fn parse_grid(s: &str) -> Result<(String, Vec<Value>), String> {
    let (k, vs) = s.split_once('=').ok_or_else(|| format!("--grid {s}: expected name=v1,v2,..."))?;
    let k = k.trim();
    if k.is_empty() {
        return Err(format!("--grid {s}: no parameter name"));
    }
    let values: Vec<Value> =
        vs.split(',').map(|v| Value::parse(v).ok_or_else(|| format!("--grid {s}: '{}' is not a number or boolean", v.trim()))).collect::<Result<_, _>>()?;
    Ok((k.to_string(), values))
}

/// The cases of a sweep, in the order of the table: controllers outermost, then the grid's
/// points (its first axis outermost), then the seeds.
pub fn cases(controllers: &[String], grid: &[(String, Vec<Value>)], seeds: &[u64]) -> Result<Vec<Case>, String> {
    let ctrls: Vec<Option<String>> = if controllers.is_empty() { vec![None] } else { controllers.iter().cloned().map(Some).collect() };
    let mut points: Vec<Vec<(String, Value)>> = vec![Vec::new()];
    for (k, values) in grid {
        if values.is_empty() {
            return Err(format!("grid axis '{k}' has no values"));
        }
        points = points.iter().flat_map(|p| values.iter().map(move |v| [p.clone(), vec![(k.clone(), v.clone())]].concat())).collect();
    }
    let n = ctrls.len() as u64 * points.len() as u64 * seeds.len() as u64;
    if n > MAX_SEEDS {
        return Err(format!("the sweep has {n} runs, more than the {MAX_SEEDS} it may have"));
    }
    Ok(ctrls
        .iter()
        .flat_map(|c| points.iter().flat_map(move |p| seeds.iter().map(move |&seed| Case { controller: c.clone(), seed, set: p.clone() })))
        .collect())
}

/// Run one case: the case's seed, controller and grid values on top of `base` (its `--set`s).
pub fn run_case(scn: &Scenario, base: &RunOptions, case: &Case, controller_instance: &str) -> SweepRun {
    let mut opts = base.clone();
    opts.seed = Some(case.seed);
    opts.out = None;
    opts.progress = false;
    opts.minimal_record = true;
    opts.set.extend(case.set.iter().cloned());
    let scn_run = match &case.controller {
        Some(c) => scn.with_controller(controller_instance, c),
        None => Ok(scn.clone()),
    };
    let result = scn_run.and_then(|s| crate::runner::execute(&s, &opts, &[])).map(|r| r.metrics);
    SweepRun { case: case.clone(), result }
}

/// Run `cases` on `jobs` threads; the runs in the order of `cases`.
pub fn sweep(scn: &Scenario, base: &RunOptions, cases: &[Case], controller_instance: &str, jobs: usize) -> Result<Vec<SweepRun>, String> {
    if cases.iter().any(|c| c.controller.is_some()) && !scn.fmu.iter().any(|f| f.name == controller_instance) {
        return Err(format!("scenario '{}' has no instance '{controller_instance}' to swap controllers in", scn.name));
    }
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<SweepRun>>> = Mutex::new((0..cases.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..jobs.max(1).min(cases.len().max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = cases.get(i) else { break };
                let run = run_case(scn, base, case, controller_instance);
                if let Ok(mut r) = results.lock() {
                    r[i] = Some(run);
                }
            });
        }
    });
    let all = results.into_inner().map_err(|_| "a sweep thread panicked".to_string())?;
    all.into_iter().map(|r| r.ok_or_else(|| "a sweep run did not finish".to_string())).collect()
}

/// One cell of the sweep table.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    Text(String),
    Real(f64),
    Count(u64),
    Empty,
}

impl std::fmt::Display for Cell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Cell::Text(t) => f.write_str(t),
            Cell::Real(x) => write!(f, "{x}"),
            Cell::Count(n) => write!(f, "{n}"),
            Cell::Empty => Ok(()),
        }
    }
}

const METRIC_COLUMNS: [&str; 19] = [
    "status",
    "verdict",
    "prmse_cm",
    "armse_deg",
    "max_position_error_m",
    "estimate_rmse_m",
    "cse_T",
    "cse_tau_x",
    "cse_tau_y",
    "cse_tau_z",
    "cee_T",
    "cee_tau_x",
    "cee_tau_y",
    "cee_tau_z",
    "violations",
    "rotor_saturation",
    "failed_solves",
    "loop_seconds",
    "real_time_factor",
];

/// The table's columns: scenario, controller, seed, the grid's parameters, the metrics, reason.
pub fn columns(grid_keys: &[String]) -> Vec<String> {
    let mut c: Vec<String> = ["scenario", "controller", "seed"].iter().map(|s| s.to_string()).collect();
    c.extend(grid_keys.iter().cloned());
    c.extend(METRIC_COLUMNS.iter().map(|s| s.to_string()));
    c.push("reason".into());
    c
}

/// One run's row (as [`columns`]); the same numbers the CSV and the Python package show.
pub fn row(scenario: &str, r: &SweepRun, grid_keys: &[String]) -> Vec<Cell> {
    let real = |x: Option<f64>| x.map_or(Cell::Empty, Cell::Real);
    let mut cells = vec![Cell::Text(scenario.to_string()), Cell::Text(r.controller().unwrap_or_default().to_string()), Cell::Count(r.seed())];
    for k in grid_keys {
        let v = r.case.set.iter().rev().find(|(n, _)| n == k).map(|(_, v)| v.as_f64());
        cells.push(real(v));
    }
    cells.push(Cell::Text(r.status().name().to_string()));
    match &r.result {
        Ok(m) => {
            cells.push(m.verdict.map_or(Cell::Empty, |v| Cell::Text(v.name().to_string())));
            let four = |v: &Option<Vec<f64>>| (0..4).map(|i| real(v.as_ref().and_then(|v| v.get(i).copied()))).collect::<Vec<_>>();
            cells.extend([real(m.prmse_cm), real(m.armse_deg), real(m.max_position_error_m), real(m.estimate_rmse_m)]);
            cells.extend(four(&m.cse));
            cells.extend(four(&m.cee));
            cells.push(m.limit_violations.as_ref().map_or(Cell::Empty, |v| Cell::Count(v.count)));
            cells.push(m.rotor_saturation.as_ref().map_or(Cell::Empty, |v| Cell::Count(v.count)));
            cells.push(m.failed_solves.map_or(Cell::Empty, Cell::Count));
            cells.extend([Cell::Real(m.loop_seconds), Cell::Real(m.real_time_factor)]);
        }
        Err(_) => {
            cells.push(Cell::Text(crate::metrics::Verdict::Failed.name().to_string()));
            cells.extend(std::iter::repeat_n(Cell::Empty, METRIC_COLUMNS.len() - 2));
        }
    }
    cells.push(r.reason().map_or(Cell::Empty, Cell::Text));
    cells
}

/// The grid's parameter names, in the order of the runs' cases.
pub fn grid_keys(runs: &[SweepRun]) -> Vec<String> {
    let mut keys: Vec<String> = Vec::new();
    for r in runs {
        for (k, _) in &r.case.set {
            if !keys.contains(k) {
                keys.push(k.clone());
            }
        }
    }
    keys
}

/// The sweep table (CSV).
pub fn table(scenario: &str, runs: &[SweepRun]) -> String {
    let keys = grid_keys(runs);
    let mut s = columns(&keys).join(",");
    s.push('\n');
    for r in runs {
        let cells = row(scenario, r, &keys);
        let n = cells.len();
        let text: Vec<String> = cells
            .into_iter()
            .enumerate()
            .map(|(i, c)| match c {
                // the reason is quoted, its quotes and line breaks replaced
                Cell::Text(t) if i == n - 1 => format!("\"{}\"", t.replace(['"', '\n', '\r'], "'")),
                c => c.to_string(),
            })
            .collect();
        s.push_str(&text.join(","));
        s.push('\n');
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

    #[test]
    fn grids_multiply_in_table_order() {
        let (k, v) = parse_grid("ctrl.q_x = 1, 2.5").unwrap();
        assert_eq!((k.as_str(), v.clone()), ("ctrl.q_x", vec![Value::Int(1), Value::Float(2.5)]));
        assert!(parse_grid("q_x").is_err() && parse_grid("q=a").is_err() && parse_grid("=1").is_err());
        let grid = vec![(k, v), ("W20".to_string(), vec![Value::Float(0.0), Value::Float(5.0)])];
        let c = cases(&["pid".into(), "ibc".into()], &grid, &[7, 8]).unwrap();
        assert_eq!(c.len(), 2 * 2 * 2 * 2);
        assert_eq!(c[0], Case { controller: Some("pid".into()), seed: 7, set: vec![("ctrl.q_x".into(), Value::Int(1)), ("W20".into(), Value::Float(0.0))] });
        assert_eq!((c[1].seed, c[2].set[1].1.clone(), c[4].set[0].1.clone()), (8, Value::Float(5.0), Value::Float(2.5)));
        assert_eq!(c[8].controller.as_deref(), Some("ibc"));
        assert_eq!(cases(&[], &[], &[1]).unwrap(), vec![Case { controller: None, seed: 1, set: vec![] }]);
    }
}
