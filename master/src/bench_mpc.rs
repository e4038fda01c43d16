//! `quadsim bench-mpc`: per-step solve time, iterations and tracking of NMPC and PSMC on the
//! `ch3-compare-line` line and the `ch3-nominal` helix, and of the quaternion NMPC on
//! `ch4-qnmpc` (N = 30, three obstacles), in real-time-iteration and converged-SQP mode, each
//! row with both QP solvers (`qp_solver` 0, our Riccati interior-point method, and 1,
//! Clarabel) in the same run and the ratio of their median times; `--json FILE` writes the
//! rows; with `--python`, the same OCP solved by CasADi + IPOPT (`tools/nmpc_ipopt.py`) on the
//! helix in the same run, for the timing ratio and the quality comparison of MODEL.md §7.2.
//!
//! With `--repeat R` every row is run `R` times, in rounds (each round runs every row once, so
//! that a row's runs are minutes apart), and each control step's time is the fastest of its
//! `R` runs ([`best_of`]): the runs are deterministic (the same QPs, checked step by step
//! through the iteration counts), so the minimum removes what the host added and keeps what the
//! step costs. Each timed run follows a quarter second of arithmetic ([`warm_up`]). A single
//! run's times are that plus the host's noise (docs/PERFORMANCE.md, "Why the fastest of
//! several runs"), so every run's own p99 is in the table too.
//!
//! The quality comparison runs both on the thesis' Euler model as the plant (`plant.model = 1`)
//! for `quality_seconds`, NMPC with the general state set (inactive on this run), so that the
//! two closed loops solve the same problem on the same plant.

use std::path::Path;

use serde::Serialize;

use crate::metrics::percentile;
use crate::scenario::{Scenario, Value};
use crate::sim::RunOptions;

pub const IPOPT_REFERENCE: &str = include_str!("../../tools/nmpc_ipopt.py");

#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub scenario: String,
    pub controller: String,
    pub mode: &'static str,
    pub qp_solver: &'static str,
    /// Median, p95, p99 and maximum solve time per control step (ms).
    pub median_ms: f64,
    pub p95_ms: f64,
    pub p99_ms: f64,
    pub max_ms: f64,
    /// Each run's own p99 (ms), in the order they ran: what the host added shows here.
    pub p99_each_run_ms: Vec<f64>,
    pub qp_iterations: f64,
    pub sqp_iterations: f64,
    pub prmse_cm: f64,
    pub armse_deg: f64,
    #[serde(rename = "failed_solves")]
    pub failures: f64,
    /// Share of the solve time inside the QP solver.
    pub qp_share: f64,
    /// Runs per row: each step's time is the fastest of them ([`best_of`]).
    pub repeats: usize,
}

/// Each step's fastest time over deterministic runs of the same row (`runs[r][k]`: run `r`,
/// step `k`), after checking that they are the same runs: the same number of steps and the same
/// QP iterations at every step (`iterations[r][k]`). An error names the first difference.
pub fn best_of(runs: &[Vec<f64>], iterations: &[Vec<f64>]) -> Result<Vec<f64>, String> {
    let (Some(first), Some(its)) = (runs.first(), iterations.first()) else { return Err("no run".into()) };
    for (r, (t, i)) in runs.iter().zip(iterations).enumerate().skip(1) {
        if t.len() != first.len() || i.len() != its.len() {
            return Err(format!("run {} has {} steps, the first {}: the runs differ", r + 1, t.len(), first.len()));
        }
        if let Some(k) = i.iter().zip(its).position(|(a, b)| a.to_bits() != b.to_bits()) {
            return Err(format!(
                "run {} differs from the first at step {k} ({} QP iterations against {}): the runs are not deterministic",
                r + 1,
                i[k],
                its[k]
            ));
        }
    }
    Ok((0..first.len()).map(|k| runs.iter().map(|t| t[k]).fold(f64::INFINITY, f64::min)).collect())
}

/// The QP solvers of the predictive FMUs (`qp_solver`): (value, name).
pub const SOLVERS: [(i64, &str); 2] = [(0, "riccati"), (1, "clarabel")];

/// How long the core works before each timed run ([`warm_up`]).
const WARM_UP: std::time::Duration = std::time::Duration::from_millis(250);

/// Busy arithmetic for `d`: a core that comes back from idle can run at half speed for a few
/// hundred milliseconds (docs/PERFORMANCE.md), so that no timed run starts on a slow core.
pub fn warm_up(d: std::time::Duration) {
    let start = std::time::Instant::now();
    let mut x = 1.0f64;
    while start.elapsed() < d {
        for _ in 0..10_000 {
            x = std::hint::black_box(x * 1.000_000_1 + 1e-9);
        }
    }
}

/// One row of the tables: a scenario (with its stop time), a controller, its mode (0 RTI, 1
/// SQP), a QP solver (one of [`SOLVERS`]) and further parameters.
#[derive(Clone, Debug)]
pub struct Case {
    pub scn: Scenario,
    pub controller: &'static str,
    pub mode: i64,
    pub solver: (i64, &'static str),
    pub set: Vec<(String, Value)>,
}

impl Case {
    fn label(&self) -> String {
        format!("{} {} mode {} {}", self.scn.name, self.controller, self.mode, self.solver.1)
    }
}

/// The runs of one case: per run, per control step, the solve time, the QP time and the QP
/// iterations; and the first run (its metrics and series).
#[derive(Default)]
struct Runs {
    times: Vec<Vec<f64>>,
    qp_times: Vec<Vec<f64>>,
    iterations: Vec<Vec<f64>>,
    first: Option<crate::runner::Run>,
}

const KEEP: [&str; 5] = ["ctrl.solve_time", "ctrl.qp_time", "ctrl.qp_iterations", "ctrl.sqp_iterations", "ctrl.failures"];

/// Run a case once more, after the warm-up, into its runs.
fn run_once(case: &Case, fmu_dir: Option<&Path>, runs: &mut Runs) -> Result<(), String> {
    let s = case.scn.with_controller("ctrl", case.controller)?;
    let mut set = case.set.clone();
    set.push(("ctrl.mode".into(), Value::Int(case.mode)));
    set.push(("ctrl.qp_solver".into(), Value::Int(case.solver.0)));
    let keep = KEEP.map(String::from).to_vec();
    let opts = RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), set, minimal_record: true, ..Default::default() };
    warm_up(WARM_UP);
    let r = crate::runner::execute(&s, &opts, &keep)?;
    if let Some(e) = &r.outcome.error {
        return Err(format!("bench-mpc: {}: {e}", case.label()));
    }
    let col = |n: &str| r.series.get(n).map(|v| v[1..].to_vec()).unwrap_or_default();
    runs.times.push(col("ctrl.solve_time"));
    runs.qp_times.push(col("ctrl.qp_time"));
    runs.iterations.push(col("ctrl.qp_iterations"));
    runs.first.get_or_insert(r);
    Ok(())
}

/// The row of a case from its runs: each step's fastest time over them ([`best_of`]).
fn row(case: &Case, runs: &Runs) -> Result<Row, String> {
    let label = format!("bench-mpc: {}", case.label());
    let mut t = best_of(&runs.times, &runs.iterations).map_err(|e| format!("{label}: {e}"))?;
    let qp = best_of(&runs.qp_times, &runs.iterations).map_err(|e| format!("{label}: {e}"))?;
    let Some(r) = &runs.first else { return Err(format!("{label}: no run")) };
    let m = &r.metrics;
    let col = |n: &str| r.series.get(n).map(|v| v[1..].to_vec()).unwrap_or_default();
    let qp_share = qp.iter().sum::<f64>() / t.iter().sum::<f64>().max(1e-300);
    t.sort_by(f64::total_cmp);
    let mean = |v: Vec<f64>| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let solve_ms = [50.0, 95.0, 99.0, 100.0].map(|p| percentile(&t, p) * 1e3);
    let p99_each_run_ms = runs
        .times
        .iter()
        .map(|v| {
            let mut v = v.clone();
            v.sort_by(f64::total_cmp);
            percentile(&v, 99.0) * 1e3
        })
        .collect();
    Ok(Row {
        median_ms: solve_ms[0],
        p95_ms: solve_ms[1],
        p99_ms: solve_ms[2],
        max_ms: solve_ms[3],
        p99_each_run_ms,
        scenario: case.scn.name.clone(),
        controller: case.controller.to_uppercase(),
        mode: if case.mode == 0 { "RTI" } else { "SQP" },
        qp_solver: case.solver.1,
        qp_iterations: mean(col("ctrl.qp_iterations")),
        sqp_iterations: mean(col("ctrl.sqp_iterations")),
        prmse_cm: m.prmse_cm.unwrap_or(f64::NAN),
        armse_deg: m.armse_deg.unwrap_or(f64::NAN),
        failures: col("ctrl.failures").last().copied().unwrap_or(0.0),
        qp_share,
        repeats: runs.times.len(),
    })
}

/// Every case `repeats` times, in rounds (each round runs every case once, so that a case's
/// runs are minutes apart and meet the host in different states), then their rows.
pub fn run_cases(cases: &[Case], fmu_dir: Option<&Path>, repeats: usize) -> Result<Vec<Row>, String> {
    let mut runs: Vec<Runs> = cases.iter().map(|_| Runs::default()).collect();
    for round in 1..=repeats {
        for (case, runs) in cases.iter().zip(&mut runs) {
            eprintln!("bench-mpc: {} (run {round} of {repeats})", case.label());
            run_once(case, fmu_dir, runs)?;
        }
    }
    cases.iter().zip(&runs).map(|(c, r)| row(c, r)).collect()
}

pub fn table(rows: &[Row]) -> String {
    let mut s = String::from("| scenario | controller | mode | QP solver | median ms | p95 ms | p99 ms | p99 ms of each run | max ms | QP iterations | SQP iterations | in the QP solver | PRMSE cm | ARMSE deg | failed solves | Clarabel / ours (median) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        // the ratio on the row of our solver: the Clarabel row of the same case
        let ratio = rows
            .iter()
            .find(|o| o.qp_solver == "clarabel" && r.qp_solver == "riccati" && o.scenario == r.scenario && o.controller == r.controller && o.mode == r.mode)
            .map(|o| format!("{:.2}x", o.median_ms / r.median_ms))
            .unwrap_or_default();
        let each: Vec<String> = r.p99_each_run_ms.iter().map(|v| format!("{v:.3}")).collect();
        s.push_str(&format!(
            "| {} | {} | {} | {} | {:.3} | {:.3} | {:.3} | {} | {:.3} | {:.1} | {:.2} | {:.0}% | {:.3} | {:.3} | {} | {ratio} |\n",
            r.scenario,
            r.controller,
            r.mode,
            r.qp_solver,
            r.median_ms,
            r.p95_ms,
            r.p99_ms,
            each.join(" "),
            r.max_ms,
            r.qp_iterations,
            r.sqp_iterations,
            100.0 * r.qp_share,
            r.prmse_cm,
            r.armse_deg,
            r.failures
        ));
    }
    s
}

/// The benchmark table, then (with `python`) the IPOPT comparison.
pub fn bench_mpc(fmu_dir: Option<&Path>, python: Option<&Path>, quality_seconds: f64, json: Option<&Path>, repeats: usize) -> Result<String, String> {
    if repeats == 0 {
        return Err("bench-mpc: --repeat must be at least 1".into());
    }
    let mut cases = Vec::new();
    let case = |scn: &Scenario, controller, mode, solver, set| Case { scn: scn.clone(), controller, mode, solver, set };
    for name in ["ch3-compare-line", "ch3-nominal"] {
        let scn = Scenario::load(name)?;
        for c in ["nmpc", "psmc"] {
            for mode in [0, 1] {
                for solver in SOLVERS {
                    cases.push(case(&scn, c, mode, solver, vec![]));
                }
            }
        }
    }
    let n_tracking = cases.len();
    // the quaternion NMPC in its scenario: N = 30, three obstacles, 600 rad/s rotors
    let q = Scenario::load("ch4-qnmpc")?;
    for mode in [0, 1] {
        for solver in SOLVERS {
            cases.push(case(&q, "qnmpc", mode, solver, vec![]));
        }
    }
    let n_quaternion = cases.len() - n_tracking;
    // the same OCP on the Euler-model plant: ours in both modes, and IPOPT
    let mut scn = Scenario::load("ch3-nominal")?;
    scn.stop = quality_seconds;
    let euler_plant = || vec![("plant.model".to_string(), Value::Int(1)), ("ctrl.state_set".to_string(), Value::Int(0))];
    for m in [0, 1] {
        for solver in SOLVERS {
            cases.push(case(&scn, "nmpc", m, solver, euler_plant()));
        }
    }
    let mut all = run_cases(&cases, fmu_dir, repeats)?;
    let ours = all.split_off(n_tracking + n_quaternion);
    let qrows = all.split_off(n_tracking);
    let rows = all;
    let per_step = if repeats > 1 { format!(", each step's time the fastest of {repeats} runs") } else { String::new() };
    let mut out = format!("NMPC/PSMC per control step (N = 20, one thread{per_step}):\n\n{}", table(&rows));
    out.push_str(&format!("\nQuaternion NMPC per control step (N = 30, three obstacles, one thread{per_step}):\n\n{}", table(&qrows)));
    out.push_str(&format!("\nNMPC on the Euler-model plant, ch3-nominal helix, {quality_seconds} s{per_step}:\n\n{}", table(&ours)));
    if let Some(py) = python {
        let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
        let script = dir.path().join("nmpc_ipopt.py");
        std::fs::write(&script, IPOPT_REFERENCE).map_err(|e| e.to_string())?;
        eprintln!("bench-mpc: CasADi + IPOPT reference, {quality_seconds} s");
        let o = std::process::Command::new(py).arg(&script).arg(format!("{quality_seconds}")).output().map_err(|e| format!("{}: {e}", py.display()))?;
        if !o.status.success() {
            return Err(format!("the IPOPT reference failed: {}", String::from_utf8_lossy(&o.stderr).trim()));
        }
        let text = String::from_utf8_lossy(&o.stdout);
        let get = |k: &str| -> Result<f64, String> {
            text.lines().find_map(|l| l.strip_prefix(k)).and_then(|v| v.trim().parse().ok()).ok_or(format!("the IPOPT reference printed no '{k}'"))
        };
        let (p, a, med, p99) = (get("prmse_cm ")?, get("armse_deg ")?, get("median_ms ")?, get("p99_ms ")?);
        out.push_str(&format!("\nCasADi + IPOPT, same OCP and plant: PRMSE {p:.3} cm, ARMSE {a:.3} deg, solve median {med:.3} ms, p99 {p99:.3} ms\n"));
        for r in &ours {
            out.push_str(&format!(
                "  ours {} ({}): PRMSE {:+.2}%, ARMSE {:+.2}% against IPOPT; median solve {:.1}x faster\n",
                r.mode,
                r.qp_solver,
                100.0 * (r.prmse_cm - p) / p,
                100.0 * (r.armse_deg - a) / a,
                med / r.median_ms
            ));
        }
    }
    if let Some(path) = json {
        let all: Vec<&Row> = rows.iter().chain(&qrows).chain(&ours).collect();
        let text = serde_json::to_string_pretty(&all).map_err(|e| e.to_string())?;
        std::fs::write(path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))?;
        out.push_str(&format!("\nwrote {}\n", path.display()));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::best_of;

    #[test]
    fn best_of_takes_each_steps_fastest_run_and_refuses_runs_that_differ() {
        let its = vec![vec![1.0, 8.0, 2.0]; 3];
        let runs = vec![vec![3e-4, 9e-4, 2e-4], vec![1e-4, 1.2e-3, 2.5e-4], vec![2e-4, 8e-4, 4e-4]];
        assert_eq!(best_of(&runs, &its).unwrap(), vec![1e-4, 8e-4, 2e-4]);
        // one run is its own best
        assert_eq!(best_of(&runs[..1], &its[..1]).unwrap(), runs[0]);
        // a run with other iterations is another run: refused, with the step named
        let mut other = its.clone();
        other[2][1] = 9.0;
        let e = best_of(&runs, &other).unwrap_err();
        assert!(e.contains("run 3") && e.contains("step 1") && e.contains("not deterministic"), "{e}");
        let e = best_of(&[runs[0].clone(), vec![1e-4]], &[its[0].clone(), vec![1.0]]).unwrap_err();
        assert!(e.contains("run 2 has 1 steps"), "{e}");
        assert!(best_of(&[], &[]).is_err());
    }
}
