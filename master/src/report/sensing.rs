//! The report's section "with realistic sensing": every controller of each sensed scenario of
//! the campaign (`[sensing]` in `master/campaign/thesis.toml`) over a grid of noise scales and
//! pose latencies, `seeds` seeds per point, on the sweep machinery; per point the runs that
//! ended ok, lost or failed, the PRMSE median and 95th percentile and the estimate's RMSE, and
//! per controller a figure of the PRMSE against the noise scale, one line per latency.

use std::path::Path;

use serde::Deserialize;

use super::{spread, Folders, RUNS};
use crate::metrics::Status;
use crate::scenario::{Scenario, Value};
use crate::sim::RunOptions;

/// The campaign's study: which scenarios, which grid, how many seeds.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sensing {
    pub scenarios: Vec<String>,
    /// Multiples of the datasheet noise (the `noise_scale` of sensors and estimator).
    pub noise_scales: Vec<f64>,
    /// Pose latencies in loop samples of 10 ms (`pose_latency` of sensors and estimator).
    pub latencies: Vec<i64>,
    pub seeds: u64,
}

/// One point of the grid for one controller.
pub struct Point {
    pub scenario: String,
    pub controller: String,
    pub noise: f64,
    pub latency: i64,
    pub runs: usize,
    pub ok: usize,
    pub lost: usize,
    pub failed: usize,
    /// PRMSE median and 95th percentile over the runs that ended ok (cm).
    pub prmse: (f64, f64),
    /// Median RMS distance of the estimate to the truth over those runs (m).
    pub estimate: f64,
}

fn point(scenario: &str, controller: &str, noise: f64, latency: i64, runs: &[&crate::sweep::SweepRun]) -> Point {
    let count = |st: Status| runs.iter().filter(|r| r.status() == st).count();
    let ok: Vec<&crate::metrics::Metrics> = runs.iter().filter_map(|r| r.result.as_ref().ok()).filter(|m| m.status == Status::Ok).collect();
    let prmse: Vec<f64> = ok.iter().filter_map(|m| m.prmse_cm).collect();
    let estimate: Vec<f64> = ok.iter().filter_map(|m| m.estimate_rmse_m).collect();
    Point {
        scenario: scenario.into(),
        controller: controller.into(),
        noise,
        latency,
        runs: runs.len(),
        ok: count(Status::Ok),
        lost: count(Status::Lost),
        failed: count(Status::Failed),
        prmse: spread(&prmse),
        estimate: spread(&estimate).0,
    }
}

/// Run the study; its tables go to the plots folder, one figure per scenario and controller
/// beside the document.
pub fn run(study: &Sensing, fmu_dir: Option<&Path>, out: Folders<'_>, jobs: usize) -> Result<Vec<Point>, String> {
    let figures = out.document.join(RUNS).join("sensing");
    let tables = out.plots.join("sensing");
    for d in [&figures, &tables] {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    let grid = vec![
        ("noise_scale".to_string(), study.noise_scales.iter().map(|&x| Value::Float(x)).collect::<Vec<_>>()),
        ("pose_latency".to_string(), study.latencies.iter().map(|&n| Value::Int(n)).collect::<Vec<_>>()),
    ];
    let seeds: Vec<u64> = (0..study.seeds).collect();
    let mut points = Vec::new();
    for name in &study.scenarios {
        let scn = Scenario::load(name)?;
        eprintln!(
            "report: sensing {name}, {} controllers x {} points x {} seeds",
            scn.controllers.len(),
            study.noise_scales.len() * study.latencies.len(),
            seeds.len()
        );
        let base = RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), minimal_record: true, ..Default::default() };
        let cases = crate::sweep::cases(&scn.controllers, &grid, &seeds)?;
        let runs = crate::sweep::sweep(&scn, &base, &cases, "ctrl", jobs)?;
        crate::sweep::write_table(&tables.join(format!("{name}.csv")), name, &runs)?;
        for c in &scn.controllers {
            let mut lines = Vec::new();
            for &l in &study.latencies {
                let mut line = Vec::new();
                for &n in &study.noise_scales {
                    let mine: Vec<&crate::sweep::SweepRun> = runs
                        .iter()
                        .filter(|r| r.controller() == Some(c.as_str()))
                        .filter(|r| r.case.set.iter().any(|(k, v)| k == "noise_scale" && v.as_f64() == n))
                        .filter(|r| r.case.set.iter().any(|(k, v)| k == "pose_latency" && v.as_f64() == l as f64))
                        .collect();
                    let p = point(name, c, n, l, &mine);
                    line.push((n, p.prmse.0));
                    points.push(p);
                }
                lines.push((format!("latency {} ms", 10 * l), line));
            }
            let title = format!("{name} with {c}: PRMSE median over {} seeds", seeds.len());
            crate::plots::lines(&figures.join(format!("{name}-{c}.svg")), &title, "noise scale (x the datasheet figures)", "PRMSE (cm)", &lines)?;
        }
    }
    Ok(points)
}
