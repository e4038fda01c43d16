//! `quadsim report --out DIR --plots PLOTS`: run the campaign (`master/campaign/thesis.toml`: the
//! thesis' experiments of MODEL.md §9, like-for-like chapter-4 variants, the thesis' gains, the
//! quaternion NMPC and recovery runs, Monte-Carlo sweeps) and write `DIR/RESULTS.md` with one
//! folder per run in `DIR/results/` holding its `metrics.json` and the few plots the document
//! links (the campaign's `figures`), small enough to commit; every plot of every run and the
//! sweeps' tables go to `PLOTS/<run>/`. The sweeps (Monte Carlo, [`sensing`]) run unless the
//! seeds are none.
//!
//! The report is three parts: the campaign as data ([`campaign`]), the runs and what is read off
//! their series ([`Figures`]), and the rendering with the claims computed from the metrics
//! ([`render`]). Every run is deterministic (fixed seeds); only the timing columns change between
//! machines.

pub mod campaign;
mod render;
pub mod sensing;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use crate::metrics::Metrics;
use crate::scenario::Scenario;
use crate::series::Series;
use crate::sim::RunOptions;
pub use campaign::{Campaign, Case};

/// Where the runs' folders go, below the report's folder.
pub const RUNS: &str = "results";

/// What the report reads off a run's series besides the metrics.
#[derive(Clone, Copy, Debug, Default)]
pub struct Extra {
    /// Smallest clearance over the run (m), from the controller's `clearance` output.
    pub min_clearance: Option<f64>,
    /// Samples whose clearance is below the controller's `eps`.
    pub below_eps: usize,
    /// Range of the motors' rotor speeds (rad/s).
    pub rotor_speeds: Option<(f64, f64)>,
    /// Time after which the tilt stays below 2° and the position error below 1 cm (s; None:
    /// never), the largest altitude loss (m) and the final position error (m).
    pub tilt_settled: Option<f64>,
    pub position_settled: Option<f64>,
    pub altitude_loss: f64,
    pub final_error: f64,
    /// RMS and largest position error after 5 s (m).
    pub rms_after_5: f64,
    pub worst_after_5: f64,
    pub failures: f64,
    /// ch4-mismatch's bias window [40, 50) s: largest tilt (deg) in it, worst position error
    /// (m) from 40 s on, and when the error came back below 0.1 m to stay (s; None: never).
    pub bias: Option<(f64, f64, Option<f64>)>,
}

/// A run's figures.
pub struct Figures {
    pub metrics: Metrics,
    /// Per-step solve times of a predictive controller (s), sorted.
    pub solve: Vec<f64>,
    pub extra: Extra,
}

pub struct Done {
    pub case: Case,
    pub result: Result<Figures, String>,
}

/// Last time at which `bad(k)` holds, plus one step (0 if never; None if still at the end).
fn settled(t: &[f64], bad: impl Fn(usize) -> bool) -> Option<f64> {
    match (0..t.len()).rev().find(|&k| bad(k)) {
        None => Some(0.0),
        Some(k) if k + 1 == t.len() => None,
        Some(k) => Some(t[k + 1]),
    }
}

fn extra_figures(s: &Series, scn: &Scenario, metrics: &Metrics) -> Extra {
    let clearance = s.get("ctrl.clearance");
    let eps = metrics.clearance.as_ref().and_then(|c| c.eps_m);
    let mut x = Extra {
        min_clearance: clearance.map(|v| v.iter().copied().fold(f64::INFINITY, f64::min)),
        below_eps: match (clearance, eps) {
            (Some(v), Some(e)) => v.get(1..).unwrap_or_default().iter().filter(|c| **c < e).count(),
            _ => 0,
        },
        ..Extra::default()
    };
    let speeds: Vec<&[f64]> = (1..=4).filter_map(|i| s.get(&format!("motors.omega[{i}]"))).collect();
    if speeds.len() == 4 {
        let lo = speeds.iter().flat_map(|v| v.iter()).copied().fold(f64::INFINITY, f64::min);
        let hi = speeds.iter().flat_map(|v| v.iter()).copied().fold(f64::NEG_INFINITY, f64::max);
        x.rotor_speeds = Some((lo, hi));
    }
    x.failures = s.get("ctrl.failures").and_then(|v| v.last().copied()).unwrap_or(0.0);
    let m = &scn.metrics;
    let col = |names: &[String]| -> Option<Vec<&[f64]>> { names.iter().map(|n| s.get(n)).collect() };
    let tilt: Option<Vec<f64>> =
        col(&m.attitude).filter(|a| a.len() == 3).map(|a| (0..s.time.len()).map(|k| (a[0][k].cos() * a[1][k].cos()).clamp(-1.0, 1.0).acos()).collect());
    if let Some(tilt) = &tilt {
        x.tilt_settled = settled(&s.time, |k| tilt[k] >= 2f64.to_radians());
    }
    if let (Some(p), Some(r)) = (col(&m.position).filter(|v| v.len() == 3), col(&m.position_ref).filter(|v| v.len() == 3)) {
        let err: Vec<f64> = (0..s.time.len()).map(|k| (0..3).map(|i| (p[i][k] - r[i][k]).powi(2)).sum::<f64>().sqrt()).collect();
        x.position_settled = settled(&s.time, |k| err[k] >= 0.01);
        x.final_error = err.last().copied().unwrap_or(f64::NAN);
        let late: Vec<f64> = s.time.iter().zip(&err).filter(|(t, _)| **t >= 5.0).map(|(_, e)| *e).collect();
        x.rms_after_5 = (late.iter().map(|e| e * e).sum::<f64>() / late.len().max(1) as f64).sqrt();
        x.worst_after_5 = late.iter().copied().fold(0.0, f64::max);
        let z0 = p[2].first().copied().unwrap_or(0.0);
        x.altitude_loss = p[2].iter().map(|z| z0 - z).fold(0.0, f64::max);
        if scn.name == "ch4-mismatch" {
            let in_window = |t: f64| (40.0 - 1e-9..50.0 - 1e-9).contains(&t);
            let max_tilt = tilt
                .as_ref()
                .map(|tl| s.time.iter().zip(tl).filter(|(t, _)| in_window(**t)).map(|(_, a)| a.to_degrees()).fold(0.0, f64::max))
                .unwrap_or(f64::NAN);
            let worst = s.time.iter().zip(&err).filter(|(t, _)| **t >= 40.0 - 1e-9).map(|(_, e)| *e).fold(0.0, f64::max);
            let after: Vec<(f64, f64)> = s.time.iter().copied().zip(err.iter().copied()).filter(|(t, _)| *t >= 50.0 - 1e-9).collect();
            let back = match after.iter().rposition(|(_, e)| !(*e < 0.1)) {
                None => after.first().map(|(t, _)| *t),
                Some(k) if k + 1 < after.len() => Some(after[k + 1].0),
                Some(_) => None,
            };
            x.bias = Some((max_tilt, worst, back));
        }
    }
    x
}

/// Where the report writes: the document's folder and the folder of every run's plots.
#[derive(Clone, Copy)]
pub struct Folders<'a> {
    pub document: &'a Path,
    pub plots: &'a Path,
}

/// Keep the run's metrics and the plots the document links beside the document.
fn keep_beside_document(case: &Case, from: &Path, document: &Path) -> Result<(), String> {
    let to = document.join(RUNS).join(case.dir_name());
    if to.is_dir() {
        std::fs::remove_dir_all(&to).map_err(|e| format!("{}: {e}", to.display()))?;
    }
    std::fs::create_dir_all(&to).map_err(|e| format!("{}: {e}", to.display()))?;
    let files = std::iter::once("metrics.json".to_string()).chain(case.figures.iter().map(|f| format!("{f}.svg")));
    for f in files {
        std::fs::copy(from.join(&f), to.join(&f)).map_err(|e| format!("{}: {e}", from.join(&f).display()))?;
    }
    Ok(())
}

fn run_case(case: Case, fmu_dir: Option<&Path>, out: Folders<'_>) -> Done {
    let dir = out.plots.join(case.dir_name());
    let result = (|| {
        let scn = Scenario::load(&case.scenario)?.with_controller("ctrl", &case.controller)?;
        let keep = ["ctrl.solve_time", "ctrl.failures"].map(String::from);
        let opts = RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), out: Some(dir.clone()), set: case.set.clone(), ..Default::default() };
        let run = crate::runner::execute(&scn, &opts, &keep)?;
        let mut solve = run.series.get("ctrl.solve_time").map(|v| v[1..].to_vec()).unwrap_or_default();
        solve.sort_by(f64::total_cmp);
        std::fs::write(dir.join("metrics.json"), serde_json::to_string_pretty(&run.metrics).map_err(|e| e.to_string())? + "\n")
            .map_err(|e| format!("{}: {e}", dir.display()))?;
        let title = if case.variant.is_empty() {
            format!("{} with {}", case.scenario, case.controller)
        } else {
            format!("{} with {} ({})", case.scenario, case.controller, case.variant)
        };
        crate::plots::study_plots(&run, &scn.metrics, &title, &dir)?;
        keep_beside_document(&case, &dir, out.document)?;
        Ok(Figures { extra: extra_figures(&run.series, &scn, &run.metrics), metrics: run.metrics, solve })
    })();
    // the CSV is for local study (quadsim run); the report keeps the plots and metrics
    let _ = std::fs::remove_file(dir.join("results.csv"));
    let _ = std::fs::remove_file(dir.join("columns.json"));
    Done { case, result }
}

/// Run the cases on `jobs` threads, in their order.
fn run_all(cases: Vec<Case>, fmu_dir: Option<&Path>, out: Folders<'_>, jobs: usize) -> Vec<Done> {
    let n = cases.len();
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<Done>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, n.max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = cases.get(i).cloned() else { break };
                eprintln!("report: {} ({}/{n})", case.dir_name(), i + 1);
                let d = run_case(case, fmu_dir, out);
                if let Ok(mut v) = slots.lock() {
                    v[i] = Some(d);
                }
            });
        }
    });
    slots.into_inner().unwrap_or_default().into_iter().flatten().collect()
}

/// One Monte-Carlo summary row: median / p95 of PRMSE, ARMSE, limit samples; status counts.
pub struct McRow {
    pub scenario: String,
    pub variant: String,
    pub controller: String,
    pub prmse: (f64, f64),
    pub armse: (f64, f64),
    pub outside: (f64, f64),
    pub ok: usize,
    pub lost: usize,
    pub failed: usize,
    pub runs: usize,
}

/// Median and 95th percentile of the finite values.
pub(crate) fn spread(v: &[f64]) -> (f64, f64) {
    let mut f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    f.sort_by(f64::total_cmp);
    if f.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    (crate::metrics::percentile(&f, 50.0), crate::metrics::percentile(&f, 95.0))
}

fn monte_carlo(campaign: &Campaign, fmu_dir: Option<&Path>, out: Folders<'_>, seeds: &[u64], jobs: usize) -> Result<Vec<McRow>, String> {
    use crate::metrics::Status;
    let (dir, tables) = (out.document.join(RUNS).join("monte-carlo"), out.plots.join("monte-carlo"));
    for d in [&dir, &tables] {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    let mut rows = Vec::new();
    for mc in &campaign.monte_carlo {
        let scn = Scenario::load(&mc.scenario)?;
        let name = if mc.variant.is_empty() { mc.scenario.clone() } else { format!("{}-{}", mc.scenario, mc.variant) };
        eprintln!("report: Monte Carlo {name}, {} seeds x {} controllers", seeds.len(), scn.controllers.len());
        let base = RunOptions {
            fmu_dir: fmu_dir.map(Path::to_path_buf),
            minimal_record: true,
            set: mc.set.iter().map(|(k, v)| (k.clone(), v.clone())).collect(),
            ..Default::default()
        };
        let cases = crate::sweep::cases(&scn.controllers, &[], seeds)?;
        let runs = crate::sweep::sweep(&scn, &base, &cases, "ctrl", jobs)?;
        crate::sweep::write_table(&tables.join(format!("{name}.csv")), &mc.scenario, &runs)?;
        let mut boxes = Vec::new();
        for c in &scn.controllers {
            let mine: Vec<&crate::sweep::SweepRun> = runs.iter().filter(|r| r.controller() == Some(c.as_str())).collect();
            let ms: Vec<&Metrics> = mine.iter().filter_map(|r| r.result.as_ref().ok()).collect();
            let get = |f: &dyn Fn(&Metrics) -> Option<f64>| ms.iter().map(|m| f(m).unwrap_or(f64::NAN)).collect::<Vec<f64>>();
            let p = get(&|m| m.prmse_cm);
            let outside = get(&|m| Some(m.limit_violations.as_ref().map_or(0, |v| v.count).max(m.rotor_saturation.as_ref().map_or(0, |v| v.count)) as f64));
            let count = |st: Status| mine.iter().filter(|r| r.status() == st).count();
            rows.push(McRow {
                scenario: mc.scenario.clone(),
                variant: mc.variant.clone(),
                controller: c.to_uppercase(),
                prmse: spread(&p),
                armse: spread(&get(&|m| m.armse_deg)),
                outside: spread(&outside),
                ok: count(Status::Ok),
                lost: count(Status::Lost),
                failed: count(Status::Failed),
                runs: mine.len(),
            });
            boxes.push((c.to_uppercase(), p));
        }
        crate::plots::box_plot(&dir.join(format!("{name}-prmse.svg")), &format!("{name}: PRMSE over {} seeds", seeds.len()), "cm", &boxes)?;
    }
    Ok(rows)
}

/// Run everything and write `RESULTS.md` in the document's folder; returns its path. `seeds`
/// are the Monte-Carlo seeds (none: no Monte-Carlo section); runs and sweeps use `jobs` threads.
pub fn report(fmu_dir: Option<&Path>, out: Folders<'_>, seeds: &[u64], jobs: usize) -> Result<PathBuf, String> {
    for d in [out.document, out.plots] {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    let campaign = Campaign::load()?;
    let done = run_all(campaign.cases()?, fmu_dir, out, jobs);
    let mc = if seeds.is_empty() { Vec::new() } else { monte_carlo(&campaign, fmu_dir, out, seeds, jobs)? };
    let sensed = match (&campaign.sensing, seeds.is_empty()) {
        (Some(study), false) => sensing::run(study, fmu_dir, out, jobs)?,
        _ => Vec::new(),
    };
    let md = render::document(&campaign, &done, &mc, seeds, &sensed)?;
    let path = out.document.join("RESULTS.md");
    std::fs::write(&path, md).map_err(|e| format!("{}: {e}", path.display()))?;
    let failed: Vec<String> = done.iter().filter(|d| d.result.is_err()).map(|d| d.case.dir_name()).collect();
    if !failed.is_empty() {
        eprintln!("quadsim: note: runs that could not run (reported in the document): {}", failed.join(", "));
    }
    Ok(path)
}
