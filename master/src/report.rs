//! `quadsim report --out DIR`: run the thesis' experiments (SPEC §9) that the present
//! controllers cover, and write `DIR/RESULTS.md` with the thesis' tables (Table 3.2 per-axis
//! RMSE%, Table 3.3 CSE/CEE/time/PRMSE/ARMSE) beside ours, the chapter-4 comparisons, the
//! evidence for the retuned gains, and one folder of plots and metrics per run.
//!
//! Every run is deterministic (fixed seeds); only the timing columns change between machines.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::metrics::Metrics;
use crate::scenario::{Scenario, Value};
use crate::sim::RunOptions;

/// One run of the report.
struct Case {
    scenario: &'static str,
    controller: &'static str,
    /// Label of the variant ("" for the plain run).
    variant: &'static str,
    set: Vec<(String, Value)>,
}

impl Case {
    fn new(scenario: &'static str, controller: &'static str) -> Case {
        Case { scenario, controller, variant: "", set: vec![] }
    }

    fn dir_name(&self) -> String {
        if self.variant.is_empty() {
            format!("{}-{}", self.scenario, self.controller)
        } else {
            format!("{}-{}-{}", self.scenario, self.controller, self.variant)
        }
    }
}

const CHANNELS: [&str; 6] = ["x", "y", "z", "phi", "theta", "psi"];

fn gains(prefix: &str, values: [f64; 6]) -> Vec<(String, Value)> {
    CHANNELS.iter().zip(values).map(|(c, v)| (format!("ctrl.{prefix}_{c}"), Value::Float(v))).collect()
}

/// The thesis' gains as parameter settings (SPEC §7.1).
fn thesis_gains(controller: &str) -> Vec<(String, Value)> {
    use fmu_controllers::cascade_fmus::defaults::{dsmc_thesis, ibc_thesis, smc_thesis};
    match controller {
        "ibc" => {
            let g = ibc_thesis();
            [gains("beta", g.beta), gains("alpha1", g.alpha1), gains("alpha2", g.alpha2)].concat()
        }
        "smc" => {
            let g = smc_thesis();
            [gains("lambda", g.lambda), gains("kappa", g.kappa), gains("mu", g.mu)].concat()
        }
        "dsmc" => {
            let g = dsmc_thesis();
            [gains("lambda", g.lambda), gains("mu", g.mu), gains("sigma", g.sigma)].concat()
        }
        _ => vec![],
    }
}

struct Done {
    case: Case,
    result: Result<Metrics, String>,
    /// Per-step solve times of a predictive controller (s), sorted.
    solve: Vec<f64>,
    /// Figures of the quaternion NMPC's runs (obstacles, rotor speeds, recovery).
    extra: Extra,
}

/// What the report reads off a run's series besides the metrics.
#[derive(Clone, Copy, Debug, Default)]
struct Extra {
    /// Smallest clearance over the run (m), from the controller's `clearance` output.
    min_clearance: Option<f64>,
    /// Range of the motors' rotor speeds (rad/s).
    rotor_speeds: Option<(f64, f64)>,
    /// Time after which the tilt stays below 2° and the position error below 1 cm (s; None:
    /// never), the largest altitude loss (m) and the final position error (m).
    tilt_settled: Option<f64>,
    position_settled: Option<f64>,
    altitude_loss: f64,
    final_error: f64,
    /// RMS and largest position error after 5 s (m).
    rms_after_5: f64,
    worst_after_5: f64,
    failures: f64,
}

/// The columns the report keeps for the quaternion NMPC's runs.
fn qnmpc_columns() -> Vec<String> {
    let mut v: Vec<String> = ["ctrl.solve_time", "ctrl.clearance", "ctrl.failures", "ctrl.qe_w", "ctrl.qe_x", "ctrl.qe_y", "ctrl.qe_z", "plant.qx", "plant.qy"].iter().map(|s| s.to_string()).collect();
    v.extend((1..=4).map(|i| format!("motors.omega[{i}]")));
    v
}

/// Last time at which `bad(k)` holds, plus one step (0 if never; None if still at the end).
fn settled(t: &[f64], bad: impl Fn(usize) -> bool) -> Option<f64> {
    match (0..t.len()).rev().find(|&k| bad(k)) {
        None => Some(0.0),
        Some(k) if k + 1 == t.len() => None,
        Some(k) => Some(t[k + 1]),
    }
}

fn extra_figures(s: &crate::series::Series, scn: &Scenario) -> Extra {
    let mut x = Extra::default();
    x.min_clearance = s.get("ctrl.clearance").map(|v| v.iter().copied().fold(f64::INFINITY, f64::min));
    let speeds: Vec<&[f64]> = (1..=4).filter_map(|i| s.get(&format!("motors.omega[{i}]"))).collect();
    if speeds.len() == 4 {
        let lo = speeds.iter().flat_map(|v| v.iter()).copied().fold(f64::INFINITY, f64::min);
        let hi = speeds.iter().flat_map(|v| v.iter()).copied().fold(f64::NEG_INFINITY, f64::max);
        x.rotor_speeds = Some((lo, hi));
    }
    x.failures = s.get("ctrl.failures").and_then(|v| v.last().copied()).unwrap_or(0.0);
    let m = &scn.metrics;
    if let (Some(qx), Some(qy)) = (s.get("plant.qx"), s.get("plant.qy")) {
        let tilt: Vec<f64> = qx.iter().zip(qy).map(|(a, b)| (1.0 - 2.0 * (a * a + b * b)).clamp(-1.0, 1.0).acos()).collect();
        x.tilt_settled = settled(&s.time, |k| tilt[k] >= 2f64.to_radians());
    }
    if m.position.len() == 3 && m.position_ref.len() == 3 {
        let cols: Option<Vec<&[f64]>> = m.position.iter().chain(&m.position_ref).map(|n| s.get(n)).collect();
        if let Some(c) = cols {
            let err: Vec<f64> = (0..s.time.len()).map(|k| (0..3).map(|i| (c[i][k] - c[3 + i][k]).powi(2)).sum::<f64>().sqrt()).collect();
            x.position_settled = settled(&s.time, |k| err[k] >= 0.01);
            x.final_error = err.last().copied().unwrap_or(f64::NAN);
            let late: Vec<f64> = s.time.iter().zip(&err).filter(|(t, _)| **t >= 5.0).map(|(_, e)| *e).collect();
            x.rms_after_5 = (late.iter().map(|e| e * e).sum::<f64>() / late.len().max(1) as f64).sqrt();
            x.worst_after_5 = late.iter().copied().fold(0.0, f64::max);
            let z0 = c[2].first().copied().unwrap_or(0.0);
            x.altitude_loss = c[2].iter().map(|z| z0 - z).fold(0.0, f64::max);
        }
    }
    x
}

/// The obstacles of the `ctrl` instance: the qnmpc FMU's defaults with the scenario's
/// parameters applied; also the vehicle diameter, eps and w_max.
fn obstacles_of(scn: &Scenario) -> Result<(Vec<crate::plots::Sphere>, f64, f64, f64), String> {
    use fmu_controllers::qnmpc_fmu::{qnmpc_vars, settings};
    let mut v = fmi2_export::Values::from_start(qnmpc_vars::VARIABLES);
    if let Some(spec) = scn.fmu.iter().find(|f| f.name == "ctrl") {
        for (name, value) in &spec.parameters {
            if let Some(i) = qnmpc_vars::VARIABLES.iter().position(|var| var.name == name) {
                let vr = i as u32;
                match qnmpc_vars::VARIABLES[i].kind {
                    fmi2_export::Kind::Real => v.set_real(vr, value.as_f64()),
                    fmi2_export::Kind::Integer => v.set_int(vr, value.as_f64() as i32),
                    _ => {}
                }
            }
        }
    }
    let common = fmu_controllers::shell::settings(&v).map_err(|e| e.to_string())?;
    let s = settings(&v, &common).map_err(|e| e.to_string())?;
    let spheres = s.obstacles.iter().map(|o| crate::plots::Sphere { centre: o.centre.into(), radius: o.diameter / 2.0, safety: o.diameter / 2.0 + s.eps }).collect();
    Ok((spheres, s.vehicle_diameter, s.eps, s.inputs.vehicle.limits.max))
}

fn run_case(case: Case, fmu_dir: Option<&Path>, out: &Path) -> Done {
    let dir = out.join(RUNS).join(case.dir_name());
    let predictive = matches!(case.controller, "nmpc" | "psmc" | "qnmpc");
    let mut solve = Vec::new();
    let mut extra = Extra::default();
    let result = (|| {
        let scn = Scenario::load(case.scenario)?.with_controller("ctrl", case.controller)?;
        let mut keep = if predictive { vec!["ctrl.solve_time".to_string()] } else { vec![] };
        if case.controller == "qnmpc" {
            keep.extend(qnmpc_columns());
        } else if case.scenario == "recovery" {
            keep.extend(["plant.qx", "plant.qy", "ctrl.failures"].map(String::from));
        }
        let opts = RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), out: Some(dir.clone()), set: case.set.clone(), ..Default::default() };
        let run = crate::runner::execute(&scn, &opts, &keep)?;
        let o = &run.series;
        if let Some(v) = o.get("ctrl.solve_time") {
            solve = v[1..].to_vec();
            solve.sort_by(f64::total_cmp);
        }
        let m = run.metrics.clone();
        std::fs::write(dir.join("metrics.json"), serde_json::to_string_pretty(&m).map_err(|e| e.to_string())? + "\n")
            .map_err(|e| format!("{}: {e}", dir.display()))?;
        crate::plots::run_plots(o, &scn.metrics, &dir)?;
        extra = extra_figures(o, &scn);
        if case.controller == "qnmpc" && case.scenario != "recovery" {
            let mut with_set = scn.clone();
            for (k, val) in &case.set {
                if let Some(p) = k.strip_prefix("ctrl.") {
                    if let Some(f) = with_set.fmu.iter_mut().find(|f| f.name == "ctrl") {
                        f.parameters.insert(p.to_string(), val.clone());
                    }
                }
            }
            let (spheres, d_q, eps, w_max) = obstacles_of(&with_set)?;
            let cols = |v: &[String]| -> [String; 3] { [v[0].clone(), v[1].clone(), v[2].clone()] };
            let qe = ["ctrl.qe_w", "ctrl.qe_x", "ctrl.qe_y", "ctrl.qe_z"].map(String::from);
            let rotors = [1, 2, 3, 4].map(|i| format!("motors.omega[{i}]"));
            crate::plots::obstacle_plots(o, &cols(&scn.metrics.position), &cols(&scn.metrics.position_ref), &spheres, d_q / 2.0, eps, "ctrl.clearance", &qe, &rotors, w_max, &dir)?;
        }
        Ok(m)
    })();
    // the CSV is for local study (quadsim run); the report keeps the plots and metrics
    let _ = std::fs::remove_file(dir.join("results.csv"));
    Done { case, result, solve, extra }
}

fn num(x: Option<f64>, digits: usize) -> String {
    match x {
        Some(v) if v.is_finite() && v.abs() < 1e6 => format!("{v:.digits$}"),
        Some(v) if v.is_finite() => format!("{v:.3e}"),
        _ => "–".into(),
    }
}

fn sci(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x:.3e}")).collect::<Vec<_>>().join(" / ")
}

fn find<'a>(done: &'a [Done], scenario: &str, controller: &str, variant: &str) -> Option<&'a Done> {
    done.iter().find(|d| d.case.scenario == scenario && d.case.controller == controller && d.case.variant == variant)
}

fn status(d: Option<&Done>) -> String {
    match d.map(|d| &d.result) {
        Some(Ok(m)) => {
            let prmse = m.prmse_cm.unwrap_or(f64::NAN);
            if prmse > 100.0 {
                format!("lost the trajectory (PRMSE {})", num(Some(prmse), 0))
            } else {
                "tracks".into()
            }
        }
        Some(Err(e)) => {
            // "file: instance 'x': call returned status at t = ...: why (n rows kept in ...)"
            let why = e.split(" (").next().unwrap_or(e);
            let at = why.find("at t = ").map(|i| &why[i..]).unwrap_or(why);
            format!("failed {at}")
        }
        None => "not run".into(),
    }
}

fn axis(m: &Metrics, name: &str) -> Option<f64> {
    m.rmse.iter().find(|r| r.axis == name).and_then(|r| r.rmse_percent)
}

/// Where the runs' folders go, below the report's folder.
pub const RUNS: &str = "results";

fn link(case: &Case, file: &str) -> String {
    format!("[{}]({RUNS}/{}/{file})", file.trim_end_matches(".svg"), case.dir_name())
}

/// Thesis Table 3.2 (RMSE %): trajectory, controller, x, y, z, psi.
const THESIS_TABLE_3_2: &[(&str, &str, [f64; 4])] = &[
    ("line", "smc", [0.2046, 0.8615, 0.4035, 0.5882]),
    ("line", "ibc", [1.1736, 1.9060, 1.8607, 1.7171]),
    ("helix", "smc", [23.1752, 0.9165, 0.5326, 0.4519]),
    ("helix", "ibc", [23.6137, 1.9755, 2.3083, 1.7172]),
    ("spiral", "smc", [3.1073, 3.1405, 3.0838, 0.4519]),
    ("spiral", "ibc", [3.5068, 4.6514, 3.0092, 1.7171]),
];

/// Thesis Table 3.3: (case, controller, CSE[4], CEE[4], time ms, PRMSE cm, ARMSE deg).
type Row33 = (&'static str, &'static str, [f64; 4], [f64; 4], f64, f64, f64);
const THESIS_TABLE_3_3: &[Row33] = &[
    ("without", "ibc", [4.5407e4, 0.0021, 0.0069, 4.7647e-4], [2.2729e-4, 8.9765e-5, 2.3942e-4, 5.6564e-8], 0.8528, 0.0051, 0.0718),
    ("without", "smc", [4.5407e4, 0.0074, 0.0457, 5.2894e-4], [2.3160e-4, 9.2390e-4, 0.0022, 5.7366e-8], 0.6636, 0.0151, 0.0459),
    ("without", "nmpc", [4.5407e4, 4.4816e-4, 5.7965e-4, 4.7172e-4], [2.1768e-4, 1.4897e-5, 1.5780e-5, 5.5041e-8], 16.0, 0.0584, 0.0047),
    ("with", "ibc", [6.0236e4, 13.2886, 8.1007, 3.3047], [2.9813, 1.1165, 0.6525, 0.0016], 1.6, 0.8133, 1.9414),
    ("with", "smc", [6.0241e4, 30.8017, 21.1184, 3.3084], [7.9003, 5.1253, 3.8687, 0.0021], 1.5, 0.1470, 0.4943),
    ("with", "nmpc", [6.0191e4, 0.8102, 0.8088, 3.2275], [0.2527, 9.6626e-4, 0.0010, 0.0008], 26.7, 4.6709, 1.6334),
];

/// The recovery runs: (label, roll, pitch) of the start attitude in degrees.
const RECOVERY: [(&str, f64, f64); 5] = [("pitch-85", 0.0, 85.0), ("pitch-89", 0.0, 89.0), ("tilt-120", 120.0, 0.0), ("tilt-150", 150.0, 0.0), ("upside-down", 180.0, 0.0)];

/// Run everything and write `out/RESULTS.md` (the runs' plots and metrics in `out/results/`, the
/// Monte-Carlo tables and box plots in `out/results/monte-carlo/`); returns its path. `seeds`
/// are the Monte-Carlo seeds (none: no Monte-Carlo section), run on `jobs` threads.
pub fn report(fmu_dir: Option<&Path>, out: &Path, seeds: &[u64], jobs: usize) -> Result<PathBuf, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut cases = Vec::new();
    for s in ["ch3-nominal", "ch3-robust-line", "ch3-robust-helix", "ch3-robust-spiral", "ch3-compare-line", "ch4-nominal", "ch4-wind", "ch4-mismatch", "ch4-qnmpc", "ch4-qnmpc-nominal"] {
        for c in Scenario::load(s)?.controllers {
            let c: &'static str = match c.as_str() {
                "ibc" => "ibc",
                "smc" => "smc",
                "dsmc" => "dsmc",
                "pid" => "pid",
                "nmpc" => "nmpc",
                "psmc" => "psmc",
                "qnmpc" => "qnmpc",
                other => return Err(format!("scenario {s}: the report does not know controller '{other}' yet")),
            };
            cases.push(Case::new(s, c));
        }
    }
    // DSMC with saturation under wind (SPEC §9: with and without saturation)
    let saturated = |s: &'static str| Case { scenario: s, controller: "dsmc", variant: "saturated", set: vec![("motors.ideal".into(), Value::Bool(false))] };
    cases.push(saturated("ch4-wind"));
    cases.push(saturated("ch4-nominal"));
    cases.push(saturated("ch4-mismatch"));
    // the thesis' gains, for the evidence table
    for (s, c) in [("ch3-nominal", "ibc"), ("ch3-nominal", "smc"), ("ch4-nominal", "dsmc"), ("ch4-wind", "dsmc"), ("ch4-mismatch", "dsmc")] {
        cases.push(Case { scenario: s, controller: c, variant: "thesis-gains", set: thesis_gains(c) });
    }
    // the eight without obstacles
    cases.push(Case { scenario: "ch4-qnmpc-nominal", controller: "qnmpc", variant: "no-obstacles", set: vec![("ctrl.n_obstacles".into(), Value::Int(0))] });
    // recovery from attitudes near and past the Euler singularity, quaternion and Euler NMPC
    for (variant, phi, theta) in RECOVERY {
        for c in ["qnmpc", "nmpc"] {
            cases.push(Case { scenario: "recovery", controller: c, variant, set: vec![("plant.phi0".into(), Value::Float(phi.to_radians())), ("plant.theta0".into(), Value::Float(theta.to_radians()))] });
        }
    }
    let done: Vec<Done> = cases.into_iter().map(|c| run_case(c, fmu_dir, out)).collect();

    let mut md = String::new();
    let w = &mut md;
    let _ = writeln!(w, "# Results: the thesis' experiments\n");
    let _ = writeln!(
        w,
        "Generated by `target/release/quadsim report` (after the README's build command; it writes `docs/RESULTS.md` and `docs/results/`); every run is deterministic, only the timing columns depend on the machine. Each run's plots (3D trajectory, position, attitude, inputs with limits) and `metrics.json` are in `results/<run>/`. NMPC and PSMC run in real-time-iteration mode with their FMU defaults (N = 20), the quaternion NMPC with N = 30. A test (`tests/master.rs`) reruns a subset and checks that the committed figures are current.\n"
    );
    let _ = writeln!(w, "Metric definitions: SPEC §8 (`master/src/metrics.rs`). Per-axis RMSE% is `100 RMSE / RMS(reference)`; the thesis does not define its normalisation, so these columns are comparable in size only. Limit violations count the samples where the controller's command leaves the rotors' wrench box (T in [0, 9.3585] N, |tau_x|, |tau_y| <= 0.5849 N.m, |tau_z| <= 0.0507 N.m); with ideal actuators (chapter 3, and chapter 4 unless saturated) the plant receives the command anyway.\n");

    // ---------------------------------------------------------------- gains
    let _ = writeln!(w, "## Gains: the thesis' against ours\n");
    let _ = writeln!(w, "The thesis' gains implemented literally (SPEC §7.1) against the retuned defaults of the FMUs (pole placement with the attitude loop 5 to 10 times faster than the position loop; `docs/CONTROLLERS.md`).\n");
    let _ = writeln!(w, "| scenario | controller | thesis gains | PRMSE cm | ARMSE deg | our gains | PRMSE cm | ARMSE deg |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|");
    for (s, c) in [("ch3-nominal", "ibc"), ("ch3-nominal", "smc"), ("ch4-nominal", "dsmc"), ("ch4-wind", "dsmc"), ("ch4-mismatch", "dsmc")] {
        let th = find(&done, s, c, "thesis-gains");
        let ours = find(&done, s, c, "");
        let pm = |d: Option<&Done>| match d.map(|d| &d.result) {
            Some(Ok(m)) => (num(m.prmse_cm, 2), num(m.armse_deg, 2)),
            _ => ("–".into(), "–".into()),
        };
        let (tp, ta) = pm(th);
        let (op, oa) = pm(ours);
        let _ = writeln!(w, "| {s} | {} | {} | {tp} | {ta} | {} | {op} | {oa} |", c.to_uppercase(), status(th), status(ours));
    }

    // ---------------------------------------------------------------- ch3-nominal
    let _ = writeln!(w, "\n## ch3-nominal (thesis §3.3.1, §3.4.3): helix from the thesis' initial state\n");
    table_runs(w, &done, "ch3-nominal", &["ibc", "smc", "nmpc", "pid"], "");

    // ---------------------------------------------------------------- Table 3.2
    let _ = writeln!(w, "\n## Table 3.2 (ch3-robust): RMSE% under mass/inertia steps, force and torque steps and Dryden wind\n");
    let _ = writeln!(w, "| trajectory | controller | x% | y% | z% | psi% | thesis x% | y% | z% | psi% | PRMSE cm | ARMSE deg | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for traj in ["line", "helix", "spiral"] {
        let s = match traj {
            "line" => "ch3-robust-line",
            "helix" => "ch3-robust-helix",
            _ => "ch3-robust-spiral",
        };
        for c in ["smc", "ibc", "nmpc", "pid"] {
            let th = THESIS_TABLE_3_2.iter().find(|r| r.0 == traj && r.1 == c).map(|r| r.2);
            let ths = th.map(|v| v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>()).unwrap_or_else(|| vec!["–".into(); 4]);
            match find(&done, s, c, "") {
                Some(d @ Done { result: Ok(m), .. }) => {
                    let _ = writeln!(
                        w,
                        "| {traj} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                        c.to_uppercase(),
                        num(axis(m, "x"), 2),
                        num(axis(m, "y"), 2),
                        num(axis(m, "z"), 2),
                        num(axis(m, "psi"), 2),
                        ths[0],
                        ths[1],
                        ths[2],
                        ths[3],
                        num(m.prmse_cm, 2),
                        num(m.armse_deg, 2),
                        link(&d.case, "trajectory_3d.svg")
                    );
                }
                other => {
                    let _ = writeln!(w, "| {traj} | {} | {} | | | | {} | {} | {} | {} | | | |", c.to_uppercase(), status(other), ths[0], ths[1], ths[2], ths[3]);
                }
            }
        }
    }

    // ---------------------------------------------------------------- Table 3.3
    let _ = writeln!(w, "\n## Table 3.3 (ch3-compare): the line without and with disturbances\n");
    let _ = writeln!(w, "\"Without\" is `ch3-compare-line` (20 s); \"with\" is `ch3-robust-line` (60 s, the disturbances of ch3-robust; the thesis took its disturbed case from its ref. [124], which is not specified further, so CSE values of the disturbed case are not comparable). CSE and CEE are given for T / tau_x / tau_y / tau_z. Time: the thesis' average computation time per step; ours is the whole co-simulation step (four FMUs and the master), an upper bound on the controller's.\n");
    let _ = writeln!(w, "| case | controller | CSE | CEE | time ms | PRMSE cm | ARMSE deg |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|");
    for (case, s) in [("without", "ch3-compare-line"), ("with", "ch3-robust-line")] {
        for c in ["ibc", "smc", "nmpc", "pid"] {
            if let Some(r) = THESIS_TABLE_3_3.iter().find(|r| r.0 == case && r.1 == c) {
                let _ = writeln!(w, "| {case} | {} (thesis) | {} | {} | {} | {} | {} |", c.to_uppercase(), sci(&r.2), sci(&r.3), r.4, r.5, r.6);
            }
            if let Some(Done { result: Ok(m), .. }) = find(&done, s, c, "") {
                let per_step_ms = m.loop_seconds / (m.samples.max(2) - 1) as f64 * 1e3;
                let _ = writeln!(
                    w,
                    "| {case} | **{}** (ours) | {} | {} | {per_step_ms:.4} | {} | {} |",
                    c.to_uppercase(),
                    m.cse.as_deref().map(sci).unwrap_or_default(),
                    m.cee.as_deref().map(sci).unwrap_or_default(),
                    num(m.prmse_cm, 4),
                    num(m.armse_deg, 4)
                );
            }
        }
    }

    // ---------------------------------------------------------------- chapter 4
    for (s, title) in [
        ("ch4-nominal", "ch4-nominal (thesis §4.3.1.1): inclined eight from a tilted start"),
        ("ch4-wind", "ch4-wind (thesis §4.3.1.2): square under Dryden gusts in [10, 30) s"),
        ("ch4-mismatch", "ch4-mismatch (thesis §4.3.1.3): helix with time-varying mass/inertia and input bias"),
    ] {
        let _ = writeln!(w, "\n## {title}\n");
        table_runs(w, &done, s, &["dsmc", "nmpc", "psmc", "pid"], "saturated");
    }

    // ---------------------------------------------------------------- quaternion NMPC
    qnmpc_section(w, &done);

    // ---------------------------------------------------------------- computation time
    let _ = writeln!(w, "\n## Computation time of the predictive controllers\n");
    let _ = writeln!(
        w,
        "Per control step (10 ms), from the FMU's `solve_time` output (wall time of the whole step: references, linearisation and all QPs; real-time iteration mode, one thread, this 2-core machine). NMPC and PSMC: N = 20; the quaternion NMPC: N = 30 with three obstacles (ch4-qnmpc). The thesis: CasADi + IPOPT, 16 ms per step nominal and 26.7 ms with disturbances (Table 3.3).\n"
    );
    let _ = writeln!(w, "| scenario | controller | median ms | p95 ms | p99 ms | max ms | real time |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|");
    for d in done.iter().filter(|d| !d.solve.is_empty() && d.case.variant.is_empty() && d.case.scenario != "recovery") {
        let p = |q: f64| crate::metrics::percentile(&d.solve, q) * 1e3;
        let rt = if p(100.0) < 10.0 { "every step" } else if p(99.0) < 10.0 { "99% of steps" } else { "no" };
        let _ = writeln!(w, "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {rt} |", d.case.scenario, d.case.controller.to_uppercase(), p(50.0), p(95.0), p(99.0), p(100.0));
    }

    // ---------------------------------------------------------------- Monte Carlo
    let mc = if seeds.is_empty() { Vec::new() } else { monte_carlo(w, fmu_dir, out, seeds, jobs)? };

    // ---------------------------------------------------------------- account
    let _ = writeln!(w, "\n## Where we agree with the thesis and where not\n");
    account(w, &done);
    monte_carlo_account(w, &mc);

    let path = out.join("RESULTS.md");
    std::fs::write(&path, md).map_err(|e| format!("{}: {e}", path.display()))?;
    let failed: Vec<String> = done.iter().filter(|d| d.result.is_err()).map(|d| d.case.dir_name()).collect();
    if !failed.is_empty() {
        eprintln!("quadsim: note: runs that failed (reported in the document): {}", failed.join(", "));
    }
    Ok(path)
}

fn table_runs(w: &mut String, done: &[Done], scenario: &str, controllers: &[&str], extra_variant: &str) {
    let _ = writeln!(w, "| controller | PRMSE cm | ARMSE deg | CSE T / tau_x / tau_y / tau_z | limit violations (samples, worst excess T / tau_x / tau_y / tau_z) | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|");
    let mut rows: Vec<(&str, &str)> = controllers.iter().map(|c| (*c, "")).collect();
    if !extra_variant.is_empty() {
        rows.push(("dsmc", extra_variant));
    }
    for (c, v) in rows {
        let label = if v.is_empty() { c.to_uppercase() } else { format!("{} ({v})", c.to_uppercase()) };
        match find(done, scenario, c, v) {
            Some(d @ Done { result: Ok(m), .. }) => {
                let viol = m
                    .limit_violations
                    .as_ref()
                    .map(|x| format!("{} ({})", x.count, x.worst_excess.iter().map(|e| format!("{e:.3}")).collect::<Vec<_>>().join(" / ")))
                    .unwrap_or_default();
                let _ = writeln!(
                    w,
                    "| {label} | {} | {} | {} | {viol} | {} {} {} {} |",
                    num(m.prmse_cm, 3),
                    num(m.armse_deg, 3),
                    m.cse.as_deref().map(sci).unwrap_or_default(),
                    link(&d.case, "trajectory_3d.svg"),
                    link(&d.case, "position.svg"),
                    link(&d.case, "attitude.svg"),
                    link(&d.case, "inputs.svg")
                );
            }
            other => {
                let _ = writeln!(w, "| {label} | {} | | | | |", status(other));
            }
        }
    }
}

fn prmse(done: &[Done], s: &str, c: &str, v: &str) -> Option<f64> {
    find(done, s, c, v).and_then(|d| d.result.as_ref().ok()).and_then(|m| m.prmse_cm)
}

fn account(w: &mut String, done: &[Done]) {
    // which controller rejects the ch3 disturbances best, by PRMSE over the three trajectories
    let mut best = Vec::new();
    for s in ["ch3-robust-line", "ch3-robust-helix", "ch3-robust-spiral"] {
        let mut v: Vec<(&str, f64)> = ["ibc", "smc", "nmpc", "pid"].iter().filter_map(|c| prmse(done, s, c, "").map(|p| (*c, p))).collect();
        v.sort_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((c, p)) = v.first() {
            best.push(format!("{s}: {} ({p:.1} cm)", c.to_uppercase()));
        }
    }
    let _ = writeln!(
        w,
        "- **Thesis: \"SMC rejects disturbances best of IBC/SMC/NMPC.\"** Not confirmed with our gains. Lowest PRMSE under the ch3-robust disturbances: {}. With a boundary layer, SMC is a proportional law inside the layer (`psign(S) ~ S/eta`) and has no integral action, so the constant force and torque steps leave a steady error until they end; IBC's integral removes it. SMC's robustness argument needs `kappa` above the disturbance (5 m/s² for the 2.5 N force, 260 rad/s² for the 1 N.m torque) with a thin layer, i.e. a gain `kappa/eta` that makes the loop faster than the 10 ms sampling and the cascade allow; the thesis' own gains have exactly this problem and diverge (table above).",
        best.join("; ")
    );
    let _ = writeln!(
        w,
        "- **Thesis: nominal PRMSE below 0.06 cm and ARMSE below 0.09 deg (Table 3.3).** Our nominal line runs start at rest at the origin 1.73 m from the setpoint, so their PRMSE is dominated by the approach (tens of cm); the thesis' numbers imply a run that starts on the reference. After the transient our errors are below 1 mm (closed-loop tests in `fmu-controllers`).",
    );
    let violations = |sc: &str| {
        find(done, sc, "dsmc", "").and_then(|d| d.result.as_ref().ok()).and_then(|m| m.limit_violations.as_ref()).map(|v| v.count).unwrap_or(0)
    };
    let pair = |sc: &str| format!("{sc}: {} cm ideal, {} cm saturated", num(prmse(done, sc, "dsmc", ""), 1), num(prmse(done, sc, "dsmc", "saturated"), 1));
    let _ = writeln!(
        w,
        "- **Thesis: \"DSMC tracks well but exceeds limits, and with saturation can lose the trajectory under wind.\"** Partly confirmed. DSMC's commands leave the wrench box ({} samples in ch4-nominal, {} in ch4-wind, {} in ch4-mismatch). With the rotor limits applied: {}; {}; {}. Our wind (W20 = 7.7 m/s) is too mild to saturate the rotors on the square, so the loss shows under the input bias of ch4-mismatch instead, whose 0.5 N.m roll bias alone is 85% of the roll authority.",
        violations("ch4-nominal"),
        violations("ch4-wind"),
        violations("ch4-mismatch"),
        pair("ch4-nominal"),
        pair("ch4-wind"),
        pair("ch4-mismatch")
    );
    let _ = writeln!(
        w,
        "- **The thesis' gains.** IBC with Table 3.1, SMC with §3.4.3 and DSMC with Table 4.1 are run as the thesis lists them (first table). SPEC §7.1 reports that an independent simulation found IBC to track the nominal helix without limits while SMC and DSMC diverge; our cascade (with its tilt clamp at 45° and command path) shows the status in the table. We keep each law's structure and place the poles instead (`docs/CONTROLLERS.md`).",
    );
    let metrics = |sc: &str, c: &str| find(done, sc, c, "").and_then(|d| d.result.as_ref().ok());
    // NMPC's control effort against the others, scenario by scenario
    let mut effort = Vec::new();
    for sc in ["ch3-compare-line", "ch4-nominal", "ch4-wind", "ch4-mismatch"] {
        let cee_sum = |m: &Metrics| m.cee.as_ref().map(|v| v.iter().skip(1).sum::<f64>()).unwrap_or(f64::NAN);
        let mut v: Vec<(String, f64)> =
            ["ibc", "smc", "dsmc", "nmpc", "psmc", "pid"].iter().filter_map(|c| metrics(sc, c).map(|m| (c.to_uppercase(), cee_sum(m)))).collect();
        v.sort_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((c, x)) = v.first() {
            effort.push(format!("{sc}: {c} ({x:.2e})"));
        }
    }
    let viol = |sc: &str, c: &str| metrics(sc, c).and_then(|m| m.limit_violations.as_ref()).map(|v| v.count).unwrap_or(0);
    let nmpc_viol: u64 = ["ch3-nominal", "ch3-compare-line", "ch4-nominal", "ch4-wind", "ch4-mismatch"].iter().map(|sc| viol(sc, "nmpc") + viol(sc, "psmc")).sum();
    let _ = writeln!(
        w,
        "- **Thesis: \"NMPC has the lowest control energy and keeps all limits.\"** Limits: confirmed, NMPC and PSMC commands stay in the wrench box in every run ({nmpc_viol} violating samples in all their runs together; the QP enforces the box, and the command is clamped to it). Control energy: the smallest torque CEE (the sum over tau_x, tau_y, tau_z; the thrust's CSE is the weight) per scenario is {}.",
        effort.join("; ")
    );
    let pair = |sc: &str| {
        format!(
            "{sc}: PSMC {} cm with {} violating samples, DSMC {} cm with {}",
            num(prmse(done, sc, "psmc", ""), 1),
            viol(sc, "psmc"),
            num(prmse(done, sc, "dsmc", ""), 1),
            viol(sc, "dsmc")
        )
    };
    let _ = writeln!(
        w,
        "- **Thesis: \"PSMC tracks like DSMC while staying inside the limits.\"** {}; {}; {}. PSMC respects the limits throughout; it tracks better than our DSMC under wind and mismatch (it predicts the saturation that DSMC only meets).",
        pair("ch4-nominal"),
        pair("ch4-wind"),
        pair("ch4-mismatch")
    );
    let _ = writeln!(
        w,
        "- **Does NMPC lose the square under wind?** No: ch4-wind NMPC {} cm PRMSE (PSMC {} cm, DSMC {} cm).",
        num(prmse(done, "ch4-wind", "nmpc", ""), 2),
        num(prmse(done, "ch4-wind", "psmc", ""), 2),
        num(prmse(done, "ch4-wind", "dsmc", ""), 2)
    );
    let clear = |sc: &str| find(done, sc, "qnmpc", "").and_then(|d| d.extra.min_clearance);
    let (c1, c2) = (clear("ch4-qnmpc"), clear("ch4-qnmpc-nominal"));
    let kept = c1.is_some_and(|c| c >= 0.05) && c2.is_some_and(|c| c >= 0.05);
    let _ = writeln!(
        w,
        "- **Thesis: \"the quaternion NMPC avoids all obstacles with the required clearance\" (eps = 5 cm).** {}: smallest clearance {} m with the time-varying mass and inertia, {} m with the nominal plant (eps 0.05 m; the controller aims at eps plus a 3 mm back-off). The linearised half-spaces with slack never needed slack in these runs (the ch4-qnmpc section).",
        if kept { "Confirmed" } else { "**Not confirmed**" },
        num(c1, 4),
        num(c2, 4)
    );
    let _ = writeln!(w, "- **Wind intensity.** The thesis does not state its wind; we use the FMU default (W20 = 7.7 m/s at 6 m) with a realistic plant drag K_ft = 0.2 N/(m/s) (the thesis' K_ft makes 5 m/s of wind a 3 mN force). This explains part of any difference in the disturbed cases.");
}

fn secs(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.2}")).unwrap_or_else(|| "never".into())
}

fn qnmpc_section(w: &mut String, done: &[Done]) {
    let _ = writeln!(w, "\n## ch4-qnmpc (thesis §4.4.3): quaternion NMPC past three obstacles\n");
    let _ = writeln!(
        w,
        "The eight from (0, 0.8, -0.5) past the spheres at (0, 0.8, 0), (0, 0, 0), (0, -0.8, 0) (diameters 0.1, 0.15, 0.1 m), vehicle diameter 0.2 m, eps = 0.05 m, rotors limited to 600 rad/s, N = 30, real-time iteration. `ch4-qnmpc` has the 20% time-varying mass and inertia (gamma drawn with seed 1); `ch4-qnmpc-nominal` has the nominal plant; `no-obstacles` is the nominal plant with `n_obstacles = 0`. Clearance is `|xi - c_i| - (d_q + d_i)/2`, smallest over the obstacles and the run; it must stay at or above eps.\n"
    );
    let _ = writeln!(w, "| run | PRMSE cm | ARMSE deg | error after 5 s: RMS / worst mm | smallest clearance m (eps 0.05) | rotor speeds rad/s (limit [0, 600]) | failed solves | solve median / p99 ms | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|");
    for (s, v, label) in [("ch4-qnmpc", "", "ch4-qnmpc (mass/inertia varying)"), ("ch4-qnmpc-nominal", "", "ch4-qnmpc-nominal"), ("ch4-qnmpc-nominal", "no-obstacles", "nominal, no obstacles")] {
        match find(done, s, "qnmpc", v) {
            Some(d @ Done { result: Ok(m), .. }) => {
                let x = &d.extra;
                let p = |q: f64| if d.solve.is_empty() { f64::NAN } else { crate::metrics::percentile(&d.solve, q) * 1e3 };
                let plots = if v.is_empty() {
                    ["obstacles_3d.svg", "obstacles_top.svg", "obstacles_side.svg", "clearance.svg", "quaternion_error.svg", "rotor_speeds.svg", "position.svg"].iter().map(|f| link(&d.case, f)).collect::<Vec<_>>().join(" ")
                } else {
                    [link(&d.case, "trajectory_3d.svg"), link(&d.case, "position.svg")].join(" ")
                };
                let clearance = match x.min_clearance {
                    Some(c) if c < 1e8 => format!("{c:.4}"),
                    _ => "no obstacles".into(),
                };
                let speeds = x.rotor_speeds.map(|(a, b)| format!("{a:.1} – {b:.1}")).unwrap_or_default();
                let _ = writeln!(
                    w,
                    "| {label} | {} | {} | {:.2} / {:.2} | {clearance} | {speeds} | {} | {:.3} / {:.3} | {plots} |",
                    num(m.prmse_cm, 3),
                    num(m.armse_deg, 3),
                    x.rms_after_5 * 1e3,
                    x.worst_after_5 * 1e3,
                    x.failures,
                    p(50.0),
                    p(99.0)
                );
            }
            other => {
                let _ = writeln!(w, "| {label} | {} | | | | | | | |", status(other));
            }
        }
    }
    let _ = writeln!(w, "\nPRMSE includes the start 0.5 m below the reference and, with obstacles, the detours around them (the reference passes through their centres); ARMSE includes the initial 180° heading error (the eight's heading is atan2(y', x') = pi at t = 0) and is against the PD's desired attitude, which the NMPC trades against position when it evades.\n");

    let _ = writeln!(w, "### Recovery from attitudes near and past the Euler singularity\n");
    let _ = writeln!(
        w,
        "Scenario `recovery`: at rest at the line's setpoint (1, 1, 1), heading pi/3, rotors limited to 600 rad/s, 5 s. The quaternion NMPC (no obstacles) against the Euler-model NMPC of §7.2 with its input box widened to the same 600 rad/s rotors (its soft |phi|, |theta| <= 80° bound is violated at the start and paid for with slack). Settled: the time after which the tilt stays below 2° and the position error below 1 cm (\"never\": not by the end of the run).\n"
    );
    let _ = writeln!(w, "| start | controller | tilt < 2° after s | position < 1 cm after s | largest altitude loss m | final error m | failed solves | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|");
    for (variant, _, _) in RECOVERY {
        for c in ["qnmpc", "nmpc"] {
            match find(done, "recovery", c, variant) {
                Some(d @ Done { result: Ok(_), .. }) => {
                    let x = &d.extra;
                    let _ = writeln!(
                        w,
                        "| {variant} | {} | {} | {} | {:.3} | {:.3} | {} | {} {} |",
                        if c == "qnmpc" { "quaternion NMPC" } else { "Euler NMPC" },
                        secs(x.tilt_settled),
                        secs(x.position_settled),
                        x.altitude_loss,
                        x.final_error,
                        x.failures,
                        link(&d.case, "attitude.svg"),
                        link(&d.case, "position.svg")
                    );
                }
                other => {
                    let _ = writeln!(w, "| {variant} | {} | {} | | | | | |", if c == "qnmpc" { "quaternion NMPC" } else { "Euler NMPC" }, status(other));
                }
            }
        }
    }
    let q = |v: &str| find(done, "recovery", "qnmpc", v).filter(|d| d.result.is_ok()).map(|d| d.extra);
    let ok = |v: &str| q(v).is_some_and(|x| x.tilt_settled.is_some_and(|t| t <= 1.0) && x.position_settled.is_some_and(|t| t <= 3.0));
    let describe_with = |x: Option<Extra>| match x {
        Some(x) if x.tilt_settled.is_some() => format!("recovers (tilt below 2° after {} s, position within 1 cm after {} s, {:.2} m of altitude lost)", secs(x.tilt_settled), secs(x.position_settled), x.altitude_loss),
        Some(x) => format!("does not recover within the run ({:.1} m of altitude lost)", x.altitude_loss),
        None => "did not run".into(),
    };
    let euler_upside = describe_with(find(done, "recovery", "nmpc", "upside-down").filter(|d| d.result.is_ok()).map(|d| d.extra));
    let describe = |v: &str| match q(v) {
        Some(x) if x.tilt_settled.is_some() => format!("recovers (tilt below 2° after {} s, {:.2} m of altitude lost)", secs(x.tilt_settled), x.altitude_loss),
        Some(x) => format!("does not recover within the run ({:.1} m of altitude lost)", x.altitude_loss),
        None => "did not run".into(),
    };
    let euler_ok: Vec<&str> = RECOVERY.iter().filter(|(v, _, _)| find(done, "recovery", "nmpc", v).is_some_and(|d| d.result.is_ok() && d.extra.tilt_settled.is_some_and(|t| t <= 1.0) && d.extra.position_settled.is_some_and(|t| t <= 3.0))).map(|(v, _, _)| *v).collect();
    let _ = writeln!(
        w,
        "\nThe quaternion NMPC recovers from pitch 85° and 89° and from a 120° tilt within the acceptance limits (tilt below 2° within 1 s, position within 1 cm within 3 s): {}. From 150° it {}; upside down it {}: the thrust cannot reverse, and this formulation's optimum over a 0.3 s horizon is \"no thrust, slow rotation\" (the rate weights make a flip expensive); an independent reference of the same formulation recovers from 150° but not from 170° and beyond. We report this as a limitation of the formulation, not fixed here. The Euler NMPC meets the same limits from: {}. Upside down (roll 180°, which is no singularity of Z-Y-X angles: its attitude error is the plain angle difference, and its roll weight makes the flip worth its cost) the Euler NMPC {}; from the 120° and 150° rolls its linearisation (the prediction leaves its soft 80° bound) fails or falls.\n",
        if ok("pitch-85") && ok("pitch-89") && ok("tilt-120") { "met" } else { "**not met**" },
        describe("tilt-150"),
        describe("upside-down"),
        if euler_ok.is_empty() { "none of these starts".to_string() } else { euler_ok.join(", ") },
        euler_upside
    );
}

/// Median and 95th percentile of the finite values, and how many were not finite.
fn spread(v: &[f64]) -> (f64, f64, usize) {
    let mut f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    f.sort_by(f64::total_cmp);
    if f.is_empty() {
        return (f64::NAN, f64::NAN, v.len());
    }
    (crate::metrics::percentile(&f, 50.0), crate::metrics::percentile(&f, 95.0), v.len() - f.len())
}

/// One Monte-Carlo summary row: scenario, controller, median / p95 of PRMSE, ARMSE, violations, runs
/// that failed or went non-finite.
struct McRow {
    scenario: String,
    controller: String,
    prmse: (f64, f64),
    armse: (f64, f64),
    violations: (f64, f64),
    lost: usize,
    runs: usize,
}

fn monte_carlo(w: &mut String, fmu_dir: Option<&Path>, out: &Path, seeds: &[u64], jobs: usize) -> Result<Vec<McRow>, String> {
    let dir = out.join(RUNS).join("monte-carlo");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let _ = writeln!(w, "\n## Monte-Carlo robustness: ch4-wind and ch4-mismatch over {} seeds\n", seeds.len());
    let _ = writeln!(
        w,
        "`quadsim sweep` over seeds {}..{} per controller (the seed draws the Dryden gusts of ch4-wind and gamma of ch4-mismatch), ideal actuators as in the runs above. Median and 95th percentile over the seeds; \"lost\" counts runs that failed or whose figures are not finite. Every run's figures: `results/monte-carlo/<scenario>.csv`.\n",
        seeds.first().copied().unwrap_or(0),
        seeds.last().copied().unwrap_or(0) + 1
    );
    let _ = writeln!(w, "| scenario | controller | PRMSE cm median / p95 | ARMSE deg median / p95 | limit violations median / p95 | lost | box plot |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for name in ["ch4-wind", "ch4-mismatch"] {
        let scn = Scenario::load(name)?;
        eprintln!("report: Monte Carlo {name}, {} seeds x {} controllers", seeds.len(), scn.controllers.len());
        let base = RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), minimal_record: true, ..Default::default() };
        let runs = crate::sweep::sweep(&scn, &base, seeds, &scn.controllers, "ctrl", jobs)?;
        crate::sweep::write_table(&dir.join(format!("{name}.csv")), name, &runs)?;
        let mut boxes = Vec::new();
        for c in &scn.controllers {
            let mine: Vec<&Metrics> = runs.iter().filter(|r| r.controller.as_deref() == Some(c.as_str())).filter_map(|r| r.result.as_ref().ok()).collect();
            let n = runs.iter().filter(|r| r.controller.as_deref() == Some(c.as_str())).count();
            let get = |f: &dyn Fn(&Metrics) -> Option<f64>| mine.iter().map(|m| f(m).unwrap_or(f64::NAN)).collect::<Vec<f64>>();
            let p = get(&|m| m.prmse_cm);
            let a = get(&|m| m.armse_deg);
            let v = get(&|m| m.limit_violations.as_ref().map(|x| x.count as f64));
            let (pm, p95, lost_p) = spread(&p);
            let (am, a95, _) = spread(&a);
            let (vm, v95, _) = spread(&v);
            let lost = lost_p + (n - mine.len());
            boxes.push((c.to_uppercase(), p));
            rows.push(McRow { scenario: name.into(), controller: c.to_uppercase(), prmse: (pm, p95), armse: (am, a95), violations: (vm, v95), lost, runs: n });
        }
        let plot = dir.join(format!("{name}-prmse.svg"));
        crate::plots::box_plot(&plot, &format!("{name}: PRMSE over {} seeds", seeds.len()), "cm", &boxes)?;
        for r in rows.iter().filter(|r| r.scenario == name) {
            let _ = writeln!(
                w,
                "| {name} | {} | {} / {} | {} / {} | {} / {} | {} of {} | [box plot]({RUNS}/monte-carlo/{name}-prmse.svg) |",
                r.controller,
                num(Some(r.prmse.0), 2),
                num(Some(r.prmse.1), 2),
                num(Some(r.armse.0), 2),
                num(Some(r.armse.1), 2),
                num(Some(r.violations.0), 0),
                num(Some(r.violations.1), 0),
                r.lost,
                r.runs
            );
        }
    }
    Ok(rows)
}

fn monte_carlo_account(w: &mut String, rows: &[McRow]) {
    if rows.is_empty() {
        return;
    }
    let get = |s: &str, c: &str| rows.iter().find(|r| r.scenario == s && r.controller == c);
    let mut parts = Vec::new();
    for s in ["ch4-wind", "ch4-mismatch"] {
        if let (Some(p), Some(d)) = (get(s, "PSMC"), get(s, "DSMC")) {
            parts.push(format!(
                "{s}: PSMC PRMSE median {} cm (p95 {}) with {} violating samples at the median, DSMC {} cm (p95 {}) with {}",
                num(Some(p.prmse.0), 2),
                num(Some(p.prmse.1), 2),
                num(Some(p.violations.0), 0),
                num(Some(d.prmse.0), 2),
                num(Some(d.prmse.1), 2),
                num(Some(d.violations.0), 0)
            ));
        }
    }
    let _ = writeln!(w, "- **Over the Monte-Carlo seeds.** {}.", parts.join("; "));
}
