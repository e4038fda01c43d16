//! One run of the quadrotor study: compile the scenario, run it with the metrics accumulator and
//! an in-memory series of the metric variables (plus any `keep`), and hand back all three. A
//! failure during the loop is in the metrics (`status: failed`) and the outcome; `Err` only when
//! the run could not start.

use crate::metrics::{Accumulator, Metrics};
use crate::scenario::Scenario;
use crate::series::{Series, MAX_ROWS};
use crate::sim::{Outcome, Plan, RunOptions, Watch};

pub struct Run {
    pub outcome: Outcome,
    pub metrics: Metrics,
    pub series: Series,
    /// Every parameter with the value it ran with, and the FMU files (path, identifier, GUID).
    pub parameters: std::collections::BTreeMap<String, f64>,
    pub fmus: Vec<(std::path::PathBuf, String, String)>,
}

/// The variables of the metrics spec (for the series).
fn metric_names(scn: &Scenario) -> Vec<String> {
    let m = &scn.metrics;
    m.position.iter().chain(&m.position_ref).chain(&m.attitude).chain(&m.attitude_ref).chain(&m.inputs).cloned().collect()
}

/// Run `scn`; the series has the metric variables, `keep`, and the obstacle plots' columns,
/// those of the last two only when the FMUs have them.
pub fn execute(scn: &Scenario, opts: &RunOptions, keep: &[String]) -> Result<Run, String> {
    let mut watch = Vec::new();
    let mut acc = Accumulator::new(&scn.metrics, &scn.loss, &scn.name, &mut watch).tracking(&scn.tracking);
    let split = watch.len();
    let mut names = metric_names(scn);
    let required = names.len();
    for k in keep.iter().cloned().chain(crate::obstacles::OBSTACLE_COLUMNS.iter().map(|s| s.to_string())) {
        if !names.contains(&k) {
            names.push(k);
        }
    }
    watch.extend(names.iter().enumerate().map(|(i, n)| if i < required { Watch::required(n) } else { Watch::optional(n) }));
    let plan = Plan::compile(scn, opts, &watch)?;
    acc.bind(&plan)?;
    // the series holds the watched variables that exist
    let present: Vec<usize> = (0..names.len()).filter(|&i| plan.resolves(split + i)).collect();
    let mut series = Series::new(present.iter().map(|&i| names[i].clone()).collect(), MAX_ROWS);
    let mut row = vec![0.0; present.len()];
    let outcome = plan.run(opts, &mut |t, w| {
        acc.push(t, &w[..split]);
        for (r, &i) in row.iter_mut().zip(&present) {
            *r = w[split + i];
        }
        series.push(t, &row);
    })?;
    let mut metrics = acc.finish(&outcome);
    metrics.controller = scn.controller();
    Ok(Run { outcome, metrics, series, parameters: plan.parameters().clone(), fmus: plan.fmus() })
}

/// Run `scn` as `quadsim run` does: [`execute`] into `opts.out` (which must be set), then
/// `metrics.json` there with `prov`'s provenance. The run and its metrics (provenance included);
/// a failure part-way is in the outcome and the metrics, as with [`execute`].
pub fn run_and_record(scn: &Scenario, opts: &RunOptions, prov: &Provenance<'_>) -> Result<(Run, Metrics), String> {
    let out = opts.out.clone().ok_or("a recorded run needs an output folder")?;
    let r = execute(scn, opts, &[])?;
    let mut m = r.metrics.clone();
    m.provenance = Some(prov.json(&r, scn));
    let json = serde_json::to_string_pretty(&m).map_err(|e| e.to_string())?;
    std::fs::write(out.join("metrics.json"), json + "\n").map_err(|e| format!("{}: {e}", out.display()))?;
    Ok((r, m))
}

/// Exit code of `quadsim run` for a lost vehicle (documented in the README).
pub const EXIT_LOST: u8 = 3;
/// Exit code of `quadsim run` when the run completed but a controller's solver failed.
pub const EXIT_SOLVER: u8 = 4;

/// The FMU folder to run `scn` with: `explicit` (`--fmu-dir`), then `QUADSIM_FMU_DIR`, then the
/// scenario's own (`fmu_dir`, or a file scenario's folder), then `fmus/` here, then the
/// repository the binary was built in (`target/release/../../fmus`, `target/fmus`): the first
/// that holds every FMU the scenario needs. `None`: the scenario's own paths. When none
/// holds them, the error says where it looked and how to fix it.
pub fn locate_fmus(scn: &Scenario, explicit: Option<&std::path::Path>) -> Result<Option<std::path::PathBuf>, String> {
    use std::path::PathBuf;
    let holds = |dir: Option<&std::path::Path>| scn.fmu.iter().all(|f| scn.fmu_path(f, dir).is_file());
    if let Some(d) = explicit {
        return if holds(Some(d)) { Ok(Some(d.to_path_buf())) } else { Err(missing(scn, &[d.to_path_buf()])) };
    }
    let mut looked: Vec<PathBuf> = Vec::new();
    if let Some(d) = std::env::var_os("QUADSIM_FMU_DIR").map(PathBuf::from) {
        if holds(Some(&d)) {
            return Ok(Some(d));
        }
        looked.push(d);
    }
    if !scn.is_builtin() || scn.fmu_dir.is_some() {
        if holds(None) {
            return Ok(None);
        }
        looked.push(scn.fmu_dir.as_ref().map(|d| scn.base_dir.join(d)).unwrap_or_else(|| scn.base_dir.clone()));
    }
    let mut candidates = vec![PathBuf::from("fmus")];
    if let Some(exe_dir) = std::env::current_exe().ok().and_then(|p| p.parent().map(PathBuf::from)) {
        candidates.push(exe_dir.join("../../fmus"));
        candidates.push(exe_dir.join("../fmus"));
        candidates.push(exe_dir.join("fmus"));
    }
    for d in candidates {
        if holds(Some(&d)) {
            return Ok(Some(d));
        }
        looked.push(d);
    }
    Err(missing(scn, &looked))
}

fn missing(scn: &Scenario, looked: &[std::path::PathBuf]) -> String {
    let places: Vec<String> = looked.iter().map(|p| p.display().to_string()).collect();
    // the FMUs no folder holds: when the others are there, name only those, with the nearest
    // file a folder has (a mistyped controller)
    let held = |f: &cosim::scenario::FmuSpec, d: &std::path::Path| scn.fmu_path(f, Some(d)).is_file();
    let absent: Vec<&cosim::scenario::FmuSpec> = scn.fmu.iter().filter(|f| !looked.iter().any(|d| held(f, d))).collect();
    if !absent.is_empty() && absent.len() < scn.fmu.len() {
        let present: Vec<String> = looked
            .iter()
            .filter_map(|d| std::fs::read_dir(d).ok())
            .flatten()
            .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
            .filter(|n| n.ends_with(".fmu"))
            .collect();
        let names: Vec<String> = absent
            .iter()
            .map(|f| {
                let file = f.path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
                let near = cosim::suggest::closest(&file, present.iter().map(String::as_str)).map(|c| format!("; did you mean '{c}'?")).unwrap_or_default();
                format!("'{file}' (instance '{}'){near}", f.name)
            })
            .collect();
        return format!("scenario '{}': no FMU folder holds {} (looked in: {})", scn.name, names.join(", "), places.join(", "));
    }
    let files: Vec<String> = scn.fmu.iter().map(|f| f.path.display().to_string()).collect();
    format!(
        "scenario '{}' needs {} and no folder holds them (looked in: {}); build and pack them with `cargo build --release && target/release/quadsim pack --out fmus`, or pass --fmu-dir DIR (or set QUADSIM_FMU_DIR)",
        scn.name,
        files.join(", "),
        places.join(", ")
    )
}

/// Seconds since 1970 as an ISO 8601 UTC time (`2026-12-15T21:19:40Z`).
pub fn utc(seconds: u64) -> String {
    let (days, rem) = (seconds / 86_400, seconds % 86_400);
    // civil-from-days (H. Hinnant's algorithm), for dates from 1970 on
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", rem / 3600, rem % 3600 / 60, rem % 60)
}

/// How a run was made, for `metrics.json`: enough to make it again.
pub struct Provenance<'a> {
    pub scenario: &'a str,
    pub controller: Option<&'a str>,
    pub seed: Option<u64>,
    pub set: &'a [String],
    pub stop: Option<f64>,
    pub jacobi: bool,
    pub fmu_dir: Option<&'a std::path::Path>,
    pub started: std::time::SystemTime,
}

impl Provenance<'_> {
    pub fn json(&self, run: &Run, scn: &Scenario) -> serde_json::Value {
        let started = self.started.duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0);
        serde_json::json!({
            "scenario": self.scenario,
            "scenario_name": scn.name,
            "controller": self.controller.map(String::from).or_else(|| scn.controller()),
            "title": run_title(scn, self.controller),
            "seed": self.seed.unwrap_or(scn.seed),
            "set": self.set,
            "stop": self.stop.unwrap_or(scn.stop),
            "order": if self.jacobi { "jacobi" } else { "gauss-seidel" },
            "fmu_dir": self.fmu_dir.map(|p| p.display().to_string()),
            "fmus": run.fmus.iter().map(|(p, id, guid)| serde_json::json!({"path": p.display().to_string(), "model_identifier": id, "guid": guid})).collect::<Vec<_>>(),
            "quadsim_version": env!("CARGO_PKG_VERSION"),
            "git_commit": env!("QUADSIM_GIT_COMMIT"),
            "started_utc": utc(started),
            "command": std::env::args().collect::<Vec<_>>(),
        })
    }
}

/// The title of a run's figures: the scenario and the controller (`--controller`, else the
/// FMU of the instance `ctrl`, when the scenario has one).
pub fn run_title(scn: &crate::scenario::Scenario, controller: Option<&str>) -> String {
    let from_file =
        || scn.fmu.iter().find(|f| f.name == "ctrl").and_then(|f| std::path::Path::new(&f.path).file_stem().map(|s| s.to_string_lossy().into_owned()));
    match controller.map(str::to_string).or_else(from_file) {
        Some(c) => format!("{} with {c}", scn.name),
        None => scn.name.clone(),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn utc_dates() {
        assert_eq!(super::utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(super::utc(1_797_369_580), "2026-12-15T21:19:40Z");
        assert_eq!(super::utc(951_782_400), "2000-02-29T00:00:00Z");
    }
}
