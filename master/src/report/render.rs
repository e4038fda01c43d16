//! `RESULTS.md` from the campaign's runs: the tables, and the claims account with every verdict
//! word computed from the metrics (a lost or failed run is never "tracks"; a run whose commands
//! leave the rotors' limits says so).

use std::fmt::Write as _;

use super::campaign::{Campaign, Case};
use super::sensing::{Point, Sensing};
use super::{Done, Extra, Figures, McRow, RUNS};
use crate::metrics::{percentile, Metrics, Status, Verdict};
use crate::scenario::Scenario;

fn find<'a>(done: &'a [Done], scenario: &str, controller: &str, variant: &str) -> Option<&'a Done> {
    done.iter().find(|d| d.case.scenario == scenario && d.case.controller == controller && d.case.variant == variant)
}

fn fig<'a>(done: &'a [Done], scenario: &str, controller: &str, variant: &str) -> Option<&'a Figures> {
    find(done, scenario, controller, variant).and_then(|d| d.result.as_ref().ok())
}

fn met<'a>(done: &'a [Done], scenario: &str, controller: &str, variant: &str) -> Option<&'a Metrics> {
    fig(done, scenario, controller, variant).map(|f| &f.metrics)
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

/// A link to one of the run's plots if the document keeps it (every plot of every run is in
/// the plots folder, which is not committed).
fn link(case: &Case, file: &str) -> String {
    if case.keeps(file) {
        format!("[{}]({RUNS}/{}/{file})", file.trim_end_matches(".svg"), case.dir_name())
    } else {
        String::new()
    }
}

/// Samples whose command was outside the limits: the larger of the wrench-box and the rotor-set
/// counts (the box is the rotor set's bounding box, so the rotor count is usually the larger).
fn outside(m: &Metrics) -> u64 {
    m.limit_violations.as_ref().map_or(0, |v| v.count).max(m.rotor_saturation.as_ref().map_or(0, |v| v.count))
}

/// The verdict of a run, from its status and numbers.
fn verdict_of(m: &Metrics) -> String {
    let over = match outside(m) {
        0 => String::new(),
        n if 100 * n >= m.samples.max(1) => format!(", over the limits in {:.0}% of samples", 100.0 * n as f64 / m.samples.max(1) as f64),
        n => format!(", over the limits in {n} samples"),
    };
    match m.verdict {
        Some(Verdict::Failed) => format!("**failed** ({})", m.status_reason.as_deref().map(short).unwrap_or_default()),
        Some(Verdict::Lost) => format!("**lost** at {} s", num(m.loss.as_ref().map(|l| l.time), 1)),
        Some(Verdict::Degraded) => {
            format!("**degraded** ({}){over}", m.tracking.as_ref().map(|t| t.outside.join(", ")).unwrap_or_default())
        }
        Some(Verdict::Tracks) => format!("tracks{over}"),
        None => format!("ran{over}"),
    }
}

/// A run's PRMSE for a table: marked as partial when the run failed part-way.
fn prmse_cell(m: &Metrics, digits: usize) -> String {
    match (m.status, m.prmse_cm) {
        (Status::Failed, Some(_)) => format!("{} (partial)", num(m.prmse_cm, digits)),
        _ => num(m.prmse_cm, digits),
    }
}

fn short(reason: &str) -> String {
    // "file: instance 'x': call returned status at t = ...: why (n rows kept in ...)"
    let why = reason.split(" (").next().unwrap_or(reason);
    match why.find("at t = ") {
        Some(i) => why[i..].to_string(),
        None => why.to_string(),
    }
}

fn verdict(d: Option<&Done>) -> String {
    match d.map(|d| &d.result) {
        Some(Ok(f)) => verdict_of(&f.metrics),
        Some(Err(e)) => format!("**could not run** ({})", short(e)),
        None => "not run".into(),
    }
}

fn axis(m: &Metrics, name: &str) -> Option<f64> {
    m.rmse.iter().find(|r| r.axis == name).and_then(|r| r.rmse_percent)
}

fn axis_rmse(m: &Metrics, name: &str) -> Option<f64> {
    m.rmse.iter().find(|r| r.axis == name).map(|r| r.rmse)
}

/// The standard table of one scenario's runs.
fn table_runs(w: &mut String, done: &[Done], scenario: &str, rows: &[(&str, &str)]) {
    let _ = writeln!(w, "| controller | verdict | PRMSE cm | ARMSE deg | worst error m | CSE T / tau_x / tau_y / tau_z | box / rotor-set samples | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|");
    for &(c, v) in rows {
        let label = if v.is_empty() { c.to_uppercase() } else { format!("{} ({v})", c.to_uppercase()) };
        let d = find(done, scenario, c, v);
        match d.and_then(|d| d.result.as_ref().ok().map(|f| (d, f))) {
            Some((d, f)) => {
                let m = &f.metrics;
                let _ = writeln!(
                    w,
                    "| {label} | {} | {} | {} | {} | {} | {} / {} | {} {} {} {} |",
                    verdict_of(m),
                    prmse_cell(m, 3),
                    num(m.armse_deg, 3),
                    num(m.max_position_error_m, 3),
                    m.cse.as_deref().map(sci).unwrap_or_default(),
                    m.limit_violations.as_ref().map_or(0, |v| v.count),
                    m.rotor_saturation.as_ref().map_or(0, |v| v.count),
                    link(&d.case, "trajectory_3d.svg"),
                    link(&d.case, "position.svg"),
                    link(&d.case, "attitude.svg"),
                    link(&d.case, "inputs.svg")
                );
            }
            None => {
                let _ = writeln!(w, "| {label} | {} | | | | | | |", verdict(d));
            }
        }
    }
}

fn prmse(done: &[Done], s: &str, c: &str, v: &str) -> Option<f64> {
    met(done, s, c, v).and_then(|m| m.prmse_cm)
}

fn secs(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.2}")).unwrap_or_else(|| "never".into())
}

/// The thesis' ch4-wind claim: NMPC fails to track the square under wind (errors up to 0.4 m in x
/// and y, worse than PSMC and DSMC).
fn wind_claim(w: &mut String, done: &[Done]) {
    let worst = |c: &str| fig(done, "ch4-wind", c, "").map(|f| f.extra.worst_after_5);
    let rows: Vec<(&str, f64)> = ["nmpc", "dsmc", "psmc"].iter().filter_map(|c| worst(c).map(|x| (*c, x))).collect();
    if rows.len() < 3 {
        let _ = writeln!(w, "- **\"NMPC fails to track the square under wind (errors up to 0.4 m).\"** Not all ch4-wind runs ran.");
        return;
    }
    let nmpc = rows[0].1;
    let worst_of_three = rows.iter().all(|(_, x)| *x <= nmpc);
    let _ = writeln!(
        w,
        "- **\"NMPC fails to track the square under wind (errors up to 0.4 m in x and y).\"** Largest position error after 5 s in ch4-wind (as written): NMPC {nmpc:.3} m ({}), DSMC {:.3} m, PSMC {:.3} m. The NMPC {} of the three{}, but it is not lost and stays {} the thesis' 0.4 m: {}. Our gusts (W20 = 7.7 m/s, K_ft = 0.2 N/(m/s)) are a stated choice; the thesis gives neither its intensity nor its drag.",
        verdict(find(done, "ch4-wind", "nmpc", "")),
        rows[1].1,
        rows[2].1,
        if worst_of_three { "is the worst" } else { "is not the worst" },
        if worst_of_three { ", as in the thesis" } else { "" },
        if nmpc < 0.4 { "below" } else { "above" },
        if nmpc < 0.4 { "the ranking is reproduced, the failure is not" } else { "confirmed" }
    );
}

/// What the "on the reference" rows of Table 3.3 are: a start on the reference is a fixed point.
fn fixed_point_note(w: &mut String, done: &[Done], campaign: &Campaign) -> Result<(), String> {
    let ours: Vec<f64> = ["ibc", "smc", "nmpc", "pid"].iter().filter_map(|c| prmse(done, "ch3-compare-line-on-reference", c, "")).collect();
    let thesis: Vec<f64> = campaign.table_3_3()?.iter().filter(|r| r.case == "without").map(|r| r.prmse_cm).collect();
    let (lo, hi) = thesis.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let largest = ours.iter().copied().fold(0.0, f64::max);
    let _ = writeln!(
        w,
        "\n**The \"on the reference\" rows.** {} Started at rest on the setpoint with the hover thrust, every controller sits at its equilibrium: zero error and zero torque are the trivial fixed point of the closed loop, not a reproduction of the thesis' {lo}–{hi} cm, which need some initial error or excitation the thesis does not state (MODEL.md erratum 21).",
        if ours.len() == 4 && largest == 0.0 {
            "Their PRMSE and torque figures are exactly zero for all four controllers.".to_string()
        } else {
            format!("Their largest PRMSE is {largest:.3e} cm.")
        }
    );
    Ok(())
}

/// One cell of the sensing table: PRMSE median / p95 and the runs that ended ok.
fn sensing_cell(p: Option<&Point>) -> String {
    match p {
        Some(p) if p.ok == p.runs => format!("{} / {}", num(Some(p.prmse.0), 1), num(Some(p.prmse.1), 1)),
        Some(p) if p.ok > 0 => format!("{} / {} (**{} of {} lost or failed**)", num(Some(p.prmse.0), 1), num(Some(p.prmse.1), 1), p.runs - p.ok, p.runs),
        Some(p) => format!("**all {} lost or failed**", p.runs),
        None => "–".into(),
    }
}

/// What one controller's points say: graceful (every run ok, median and 95th percentile at
/// most `grace` cm above those on perfect sensors), or from which point on runs are lost.
fn sensing_verdict(mine: &[&Point], grace: f64) -> String {
    let Some(perfect) = mine.iter().find(|p| p.noise == 0.0 && p.latency == 0) else { return "no run without noise".into() };
    match mine.iter().filter(|p| p.ok < p.runs).min_by(|a, b| (a.noise + a.latency as f64).total_cmp(&(b.noise + b.latency as f64))) {
        Some(p) => format!("**loses runs** from noise {} and {} ms on ({} of {} there)", p.noise, 10 * p.latency, p.runs - p.ok, p.runs),
        None => {
            let rise = mine.iter().map(|p| (p.prmse.0 - perfect.prmse.0).max(p.prmse.1 - perfect.prmse.1)).fold(0.0, f64::max);
            if rise <= grace {
                format!("degrades gracefully: every run ok, median and 95th percentile at most {rise:.1} cm above perfect sensors")
            } else {
                format!("every run ok, but up to {rise:.1} cm above perfect sensors")
            }
        }
    }
}

fn sensing_section(w: &mut String, study: &Sensing, points: &[Point]) {
    let _ = writeln!(w, "\n## With realistic sensing\n");
    let _ = writeln!(
        w,
        "Every controller on measurements (docs/MODEL.md §12): a BMI088-class IMU and motion capture into the EKF estimator, the controller on the estimate, the metrics on the truth; the estimator is told the latency. Noise scales {} (multiples of the datasheet figures) and pose latencies {} ms, {} seeds per point (each draws the gusts and the sensor errors), with `quadsim sweep`. PRMSE median / 95th percentile in cm over the runs that ended ok; every run's row: `results/report/sensing/<scenario>.csv` after `quadsim report`.\n",
        study.noise_scales.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(", "),
        study.latencies.iter().map(|l| format!("{}", 10 * l)).collect::<Vec<_>>().join(", "),
        study.seeds
    );
    let last = study.latencies.iter().copied().max().unwrap_or(0);
    for scenario in &study.scenarios {
        let mine: Vec<&Point> = points.iter().filter(|p| &p.scenario == scenario).collect();
        let mut controllers: Vec<&str> = Vec::new();
        for p in &mine {
            if !controllers.contains(&p.controller.as_str()) {
                controllers.push(&p.controller);
            }
        }
        let _ = writeln!(w, "### {scenario}\n");
        let heads: Vec<String> = study
            .noise_scales
            .iter()
            .map(|n| format!("noise {n}, 0 ms"))
            .chain(study.noise_scales.iter().map(|n| format!("noise {n}, {} ms", 10 * last)))
            .collect();
        let _ = writeln!(w, "| controller | {} | estimate RMSE mm (noise 1, 0 ms) | verdict | figure |", heads.join(" | "));
        let _ = writeln!(w, "|---|{}---|---|---|", "---|".repeat(heads.len()));
        for c in &controllers {
            let of = |n: f64, l: i64| mine.iter().copied().find(|p| p.controller == *c && p.noise == n && p.latency == l);
            let cells: Vec<String> =
                study.noise_scales.iter().map(|&n| sensing_cell(of(n, 0))).chain(study.noise_scales.iter().map(|&n| sensing_cell(of(n, last)))).collect();
            let ctrl: Vec<&Point> = mine.iter().copied().filter(|p| p.controller == *c).collect();
            let _ = writeln!(
                w,
                "| {} | {} | {} | {} | [PRMSE]({RUNS}/sensing/{scenario}-{c}.svg) |",
                c.to_uppercase(),
                cells.join(" | "),
                num(of(1.0, 0).map(|p| 1e3 * p.estimate), 2),
                sensing_verdict(&ctrl, 3.0)
            );
        }
        let _ = writeln!(w);
    }
}

/// The whole document.
pub fn document(campaign: &Campaign, done: &[Done], mc: &[McRow], seeds: &[u64], sensed: &[Point]) -> Result<String, String> {
    let mut md = String::new();
    let w = &mut md;
    let vehicle = vehicle::Vehicle::default();
    preamble(w, &vehicle);
    scenarios(w, done)?;
    gains(w, done);
    chapter_3(w, campaign, done, &vehicle);
    table_3_3(w, campaign, done)?;
    fixed_point_note(w, done, campaign)?;
    chapter_4(w, done);
    mismatch(w, done, &vehicle);
    yaw_coupling(w, done);
    qnmpc_section(w, done);
    computation_time(w, done);
    monte_carlo(w, mc, seeds);
    if let Some(study) = campaign.sensing.as_ref().filter(|_| !sensed.is_empty()) {
        sensing_section(w, study, sensed);
    }
    let _ = writeln!(w, "\n## Where we agree with the thesis and where not\n");
    account(w, done, mc, &vehicle);
    Ok(md)
}

/// The title, where the document comes from, and what the metrics and verdicts mean.
fn preamble(w: &mut String, vehicle: &vehicle::Vehicle) {
    let (_, box_hi) = vehicle.wrench_box();
    let _ = writeln!(w, "# Results: the thesis' experiments\n");
    let _ = writeln!(
        w,
        "Generated by `target/release/quadsim report` (after the README's build command) from the campaign `master/campaign/thesis.toml`; every run is deterministic, only the timing columns depend on the machine. It writes this document, each run's `metrics.json` in `docs/results/<run>/` with the few plots linked here, and every plot of every run in `results/report/<run>/` (`--plots`; not committed). NMPC and PSMC run in real-time-iteration mode with their FMU defaults (N = 20), the quaternion NMPC with N = 30. A test (`tests/master.rs`) reruns a subset and checks that the committed figures are current.\n"
    );
    let _ = writeln!(
        w,
        "**Metrics** (`master/src/metrics.rs`, docs/MODEL.md): over the samples k = 1..n (the sample at t0 is not counted). Per-axis RMSE% is `100 RMSE / RMS(reference)` (the thesis does not define its normalisation; comparable in size only). **Limits**: \"box\" counts the samples where the controller's command leaves the wrench box (T in [0, {:.4}] N, |tau_x|, |tau_y| <= {:.4} N.m, |tau_z| <= {:.4} N.m: the thesis' input set, the bounding box of what the rotors can make); \"rotor-set\" counts the samples where some rotor's command is outside [w_min, w_max] (the motors' flags; the set the rotors can really produce, which at hover thrust is much smaller than the box, MODEL.md erratum 18). With ideal actuators the plant receives the command anyway; with real motors each rotor is clipped.\n",
        box_hi[0], box_hi[1], box_hi[3]
    );
    let _ = writeln!(
        w,
        "**Verdicts** are computed from each run's metrics: **lost** when the position error stays above the scenario's threshold (1 m) for its duration (2 s unless the scenario says otherwise) or the tilt exceeds 90°; **failed** when the run stopped with an error or the controller's solver failed (its figures are those of the samples before, marked partial); otherwise **tracks** when the PRMSE and the largest position error after the initial transient are within the scenario's tracking bounds (`[tracking]`, listed with the scenarios below; by default PRMSE <= 30 cm and peak error <= 0.5 m after 5 s), and **degraded**, with the bound it broke, when they are not. The share of samples over the limits is added when there are any.\n"
    );
}

/// The scenarios of the runs, each once: what it is, how it deviates, its tracking bounds.
fn scenarios(w: &mut String, done: &[Done]) -> Result<(), String> {
    let _ = writeln!(w, "## The scenarios and how they deviate from the thesis\n");
    let _ = writeln!(w, "| scenario | what it is | deviations from MODEL.md §9 / the thesis | tracking bounds |");
    let _ = writeln!(w, "|---|---|---|---|");
    let mut seen: Vec<&str> = Vec::new();
    for case in done.iter().map(|d| &d.case) {
        if seen.contains(&case.scenario.as_str()) {
            continue;
        }
        seen.push(&case.scenario);
        let s = Scenario::load(&case.scenario)?;
        let _ = writeln!(
            w,
            "| `{}` | {} | {} | {} |",
            s.name,
            s.description.replace('|', "\\|"),
            s.deviations.iter().map(|d| format!("• {d}")).collect::<Vec<_>>().join("<br>").replace('|', "\\|"),
            s.tracking.describe()
        );
    }
    Ok(())
}

/// The thesis' gains against ours.
fn gains(w: &mut String, done: &[Done]) {
    let _ = writeln!(w, "\n## Gains: the thesis' against ours\n");
    let _ = writeln!(w, "The thesis' gains (`fmu-controllers/thesis_gains.toml`: IBC Table 3.1, SMC §3.4.3, DSMC Table 4.1) against the FMUs' defaults (pole placement with the attitude loop 5 to 10 times faster than the position loop; `docs/CONTROLLERS.md`), in the scenarios as written (ideal actuators).\n");
    let _ = writeln!(w, "| scenario | controller | thesis gains | PRMSE cm | ARMSE deg | our gains | PRMSE cm | ARMSE deg |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|");
    for (s, c) in [("ch3-nominal", "ibc"), ("ch3-nominal", "smc"), ("ch4-nominal", "dsmc"), ("ch4-wind", "dsmc"), ("ch4-mismatch", "dsmc")] {
        let (th, ours) = (find(done, s, c, "thesis-gains"), find(done, s, c, ""));
        let pm = |v: &str| met(done, s, c, v).map(|m| (prmse_cell(m, 2), num(m.armse_deg, 2))).unwrap_or(("–".into(), "–".into()));
        let ((tp, ta), (op, oa)) = (pm("thesis-gains"), pm(""));
        let _ = writeln!(w, "| {s} | {} | {} | {tp} | {ta} | {} | {op} | {oa} |", c.to_uppercase(), verdict(th), verdict(ours));
    }
}

/// ch3-nominal, Table 3.2 and the NMPC under the torque steps.
fn chapter_3(w: &mut String, campaign: &Campaign, done: &[Done], vehicle: &vehicle::Vehicle) {
    let (_, box_hi) = vehicle.wrench_box();
    let _ = writeln!(w, "\n## ch3-nominal (thesis §3.3.1, §3.4.3): helix from the thesis' initial state\n");
    table_runs(w, done, "ch3-nominal", &[("ibc", ""), ("smc", ""), ("nmpc", ""), ("pid", "")]);

    let _ = writeln!(w, "\n## Table 3.2 (ch3-robust): RMSE% under mass/inertia steps, force and torque steps and Dryden wind\n");
    let _ = writeln!(w, "| trajectory | controller | verdict | x% | y% | z% | psi% | thesis x% | y% | z% | psi% | PRMSE cm | ARMSE deg | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (traj, s) in
        [("line", "ch3-robust-line"), ("helix", "ch3-robust-helix"), ("spiral", "ch3-robust-spiral"), ("line, 0.25 N.m steps", "ch3-robust-line-inside")]
    {
        for c in ["smc", "ibc", "nmpc", "pid"] {
            let th = campaign.thesis.table_3_2.iter().find(|r| r.0 == traj && r.1 == c).map(|r| [r.2, r.3, r.4, r.5]);
            let ths = th.map(|v| v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>()).unwrap_or_else(|| vec!["–".into(); 4]);
            let d = find(done, s, c, "");
            match fig(done, s, c, "") {
                Some(f) => {
                    let m = &f.metrics;
                    let _ = writeln!(
                        w,
                        "| {traj} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                        c.to_uppercase(),
                        verdict_of(m),
                        num(axis(m, "x"), 2),
                        num(axis(m, "y"), 2),
                        num(axis(m, "z"), 2),
                        num(axis(m, "psi"), 2),
                        ths[0],
                        ths[1],
                        ths[2],
                        ths[3],
                        prmse_cell(m, 2),
                        num(m.armse_deg, 2),
                        d.map(|d| link(&d.case, "trajectory_3d.svg")).unwrap_or_default()
                    );
                }
                None => {
                    let _ = writeln!(w, "| {traj} | {} | {} | | | | | {} | {} | {} | {} | | | |", c.to_uppercase(), verdict(d), ths[0], ths[1], ths[2], ths[3]);
                }
            }
        }
    }
    let nmpc = |s: &str| met(done, s, "nmpc", "").map(verdict_of).unwrap_or_default();
    let _ = writeln!(
        w,
        "\n**NMPC under the 1 N.m torque steps.** The largest roll or pitch torque the rotors can make is `l b (w_max² - w_min²)` = {:.3} N.m (one rotor at full speed, its opposite stopped); the NMPC keeps its commands inside that (the thesis' wrench box), so it cannot cancel a 1 N.m step and the vehicle rolls over: ch3-robust-line {}, helix {}, spiral {}. This is physics (MODEL.md erratum 19), not a solver failure; IBC, SMC and PID command without limits here (ideal actuators, the thesis' chapter 3) and reject the step with torques the rotors could not produce. With the steps at 0.25 N.m (`ch3-robust-line-inside`, inside the authority) the NMPC {}.",
        box_hi[1],
        nmpc("ch3-robust-line"),
        nmpc("ch3-robust-helix"),
        nmpc("ch3-robust-spiral"),
        nmpc("ch3-robust-line-inside")
    );
}

/// Table 3.3: the line without and with disturbances, the thesis' rows against ours.
fn table_3_3(w: &mut String, campaign: &Campaign, done: &[Done]) -> Result<(), String> {
    let _ = writeln!(w, "\n## Table 3.3 (ch3-compare): the line without and with disturbances\n");
    let _ = writeln!(w, "\"Without, from rest\" is `ch3-compare-line` (20 s, from rest at the origin, 1.73 m from the setpoint); \"without, on the reference\" is `ch3-compare-line-on-reference` (the start the thesis' millimetre figures imply, MODEL.md erratum 21); \"with\" is `ch3-robust-line` (60 s; the thesis took its disturbed case from its ref. [124], not specified further, so the disturbed CSE are not comparable). CSE and CEE for T / tau_x / tau_y / tau_z. Time: the thesis' computation time per step; ours is the whole co-simulation step (four FMUs and the master), an upper bound on the controller's.\n");
    let _ = writeln!(w, "| case | controller | verdict | CSE | CEE | time ms | PRMSE cm | ARMSE deg |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|");
    let t33 = campaign.table_3_3()?;
    for (case, label, s) in [
        ("without", "without, from rest", "ch3-compare-line"),
        ("without", "without, on the reference", "ch3-compare-line-on-reference"),
        ("with", "with", "ch3-robust-line"),
    ] {
        for c in ["ibc", "smc", "nmpc", "pid"] {
            if label != "without, on the reference" {
                if let Some(r) = t33.iter().find(|r| r.case == case && r.controller == c) {
                    let _ = writeln!(
                        w,
                        "| {case} | {} (thesis) | | {} | {} | {} | {} | {} |",
                        c.to_uppercase(),
                        sci(&r.cse),
                        sci(&r.cee),
                        r.time_ms,
                        r.prmse_cm,
                        r.armse_deg
                    );
                }
            }
            if let Some(m) = met(done, s, c, "") {
                let per_step_ms = m.loop_seconds / m.samples.max(1) as f64 * 1e3;
                let _ = writeln!(
                    w,
                    "| {label} | **{}** (ours) | {} | {} | {} | {per_step_ms:.4} | {} | {} |",
                    c.to_uppercase(),
                    verdict_of(m),
                    m.cse.as_deref().map(sci).unwrap_or_default(),
                    m.cee.as_deref().map(sci).unwrap_or_default(),
                    prmse_cell(m, 4),
                    num(m.armse_deg, 4)
                );
            }
        }
    }
    Ok(())
}

/// The predictive controllers' time per control step.
fn computation_time(w: &mut String, done: &[Done]) {
    let _ = writeln!(w, "\n## Computation time of the predictive controllers\n");
    let _ = writeln!(
        w,
        "Per control step (10 ms), from the FMU's `solve_time` output (wall time of the whole step: references, linearisation and all QPs; real-time iteration mode, one thread, this 2-core machine). NMPC and PSMC: N = 20; the quaternion NMPC: N = 30 with three obstacles (ch4-qnmpc). The thesis: CasADi + IPOPT, 16 ms per step nominal and 26.7 ms with disturbances (Table 3.3).\n"
    );
    let _ = writeln!(w, "| scenario | controller | median ms | p95 ms | p99 ms | max ms | real time |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|");
    for d in done.iter().filter(|d| d.case.variant.is_empty() && d.case.scenario != "recovery") {
        let Some(f) = d.result.as_ref().ok().filter(|f| !f.solve.is_empty()) else { continue };
        let p = |q: f64| percentile(&f.solve, q) * 1e3;
        let rt = if p(100.0) < 10.0 {
            "every step"
        } else if p(99.0) < 10.0 {
            "99% of steps"
        } else {
            "no"
        };
        let _ = writeln!(
            w,
            "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {rt} |",
            d.case.scenario,
            d.case.controller.to_uppercase(),
            p(50.0),
            p(95.0),
            p(99.0),
            p(100.0)
        );
    }
}

/// The Monte-Carlo table (nothing without sweeps).
fn monte_carlo(w: &mut String, mc: &[McRow], seeds: &[u64]) {
    if !mc.is_empty() {
        let _ = writeln!(w, "\n## Monte-Carlo robustness over {} seeds\n", seeds.len());
        let _ = writeln!(
            w,
            "`quadsim sweep` over seeds {}..{} per controller (the seed draws the Dryden gusts of ch4-wind and gamma of ch4-mismatch). ch4-wind with real motors and every controller in the rotor set (like for like); ch4-mismatch as the thesis ran it (ideal actuators: with rotor saturation every controller loses the bias window, see above). Median and 95th percentile over the seeds; the status counts every run. Every run's figures: `results/report/monte-carlo/<scenario>.csv` after `quadsim report`.\n",
            seeds.first().copied().unwrap_or(0),
            seeds.last().copied().unwrap_or(0) + 1
        );
        let _ = writeln!(
            w,
            "| scenario | controller | ok / lost / failed | PRMSE cm median / p95 | ARMSE deg median / p95 | samples over the limits median / p95 | box plot |"
        );
        let _ = writeln!(w, "|---|---|---|---|---|---|---|");
        for r in mc {
            let name = if r.variant.is_empty() { r.scenario.clone() } else { format!("{}-{}", r.scenario, r.variant) };
            let _ = writeln!(
                w,
                "| {name} | {} | {} / {} / {} of {} | {} / {} | {} / {} | {} / {} | [box plot]({RUNS}/monte-carlo/{name}-prmse.svg) |",
                r.controller,
                r.ok,
                r.lost,
                r.failed,
                r.runs,
                num(Some(r.prmse.0), 2),
                num(Some(r.prmse.1), 2),
                num(Some(r.armse.0), 2),
                num(Some(r.armse.1), 2),
                num(Some(r.outside.0), 0),
                num(Some(r.outside.1), 0)
            );
        }
    }
}

/// The three actuator settings of the chapter-4 comparison: (variant, label).
const SETTINGS: [(&str, &str); 3] = [
    ("", "ideal actuators, thesis formulation"),
    ("saturated", "rotor saturation, thesis formulation"),
    ("rotor-set", "rotor saturation, commands in the rotor set"),
];

fn cell(m: Option<&Metrics>) -> String {
    match m {
        Some(m) => format!(
            "{}<br>{} cm, {}°<br>over limits: {} box / {} rotor",
            verdict_of(m),
            prmse_cell(m, 2),
            num(m.armse_deg, 2),
            m.limit_violations.as_ref().map_or(0, |v| v.count),
            m.rotor_saturation.as_ref().map_or(0, |v| v.count)
        ),
        None => "not run".into(),
    }
}

fn chapter_4(w: &mut String, done: &[Done]) {
    let _ = writeln!(w, "\n## Chapter 4 like for like: ideal actuators, and the same rotor saturation for every controller\n");
    let _ = writeln!(
        w,
        "Three settings per scenario. **Ideal actuators, thesis formulation**: the scenario as the thesis ran it (the plant receives the command; DSMC and PID command without limits, NMPC and PSMC within the wrench box). **Rotor saturation, thesis formulation**: the same controllers on real motors, which clip each rotor to [0, 280] rad/s (the thesis' \"DSMC with saturation\", for every controller). **Rotor saturation, commands in the rotor set**: real motors, and every controller limits its own command to what the rotors can produce (`input_set = 1`, the FMUs' default: NMPC and PSMC with the rows `w_min² <= M⁻¹ u <= w_max²` in the QP, DSMC and PID with the prioritised allocation of the `vehicle` crate). Each cell: verdict; PRMSE, ARMSE; samples over the wrench box and over the rotor set.\n"
    );
    for (s, title) in [
        ("ch4-nominal", "ch4-nominal (thesis §4.3.1.1): inclined eight from a tilted start"),
        ("ch4-wind", "ch4-wind (thesis §4.3.1.2): square under Dryden gusts in [10, 30) s"),
        ("ch4-mismatch", "ch4-mismatch (thesis §4.3.1.3): helix with time-varying mass/inertia and input bias"),
    ] {
        let _ = writeln!(w, "### {title}\n");
        let _ = writeln!(w, "| controller | {} | {} | {} | plots |", SETTINGS[0].1, SETTINGS[1].1, SETTINGS[2].1);
        let _ = writeln!(w, "|---|---|---|---|---|");
        for c in ["dsmc", "nmpc", "psmc", "pid"] {
            let cells: Vec<String> = SETTINGS.iter().map(|(v, _)| cell(met(done, s, c, v))).collect();
            let plots: Vec<String> = SETTINGS.iter().filter_map(|(v, _)| find(done, s, c, v)).map(|d| link(&d.case, "position.svg")).collect();
            let _ = writeln!(w, "| {} | {} | {} | {} | {} |", c.to_uppercase(), cells[0], cells[1], cells[2], plots.join(" "));
        }
        let _ = writeln!(w);
    }
}

fn mismatch(w: &mut String, done: &[Done], v: &vehicle::Vehicle) {
    let _ = writeln!(w, "### ch4-mismatch: can any rotor-feasible command hold the helix under the bias?\n");
    let (m, g) = (vehicle::MASS, vehicle::GRAVITY);
    let need = vehicle::Wrench::new(m * g - 2.0, -0.5, -0.5, -0.05);
    let a = v.prioritised(&need);
    let climb = (a.wrench[0] + 2.0 - m * g) / m;
    let _ = writeln!(
        w,
        "In [40, 50) s the plant receives `du = (2 N, 0.5 N.m, 0.5 N.m, 0.05 N.m)` on top of what the rotors make. Holding the helix needs the rotors to cancel it: thrust `m g - 2` = {:.3} N with torques (-0.5, -0.5, -0.05) N.m. That wrench is {} the rotor set (MODEL.md erratum 20). The nearest rotor-feasible command by priority (roll/pitch, then thrust, then yaw; the `vehicle` crate) keeps the roll and pitch torques and raises the rotors' thrust to {:.3} N — the least at which a rotor pair can differ by 0.5/l = 2 N — and gives up the yaw torque to {:.4} N.m: the vehicle then keeps its attitude but climbs at {:.2} m/s² and turns in yaw. Every rotor-feasible command gives up position, attitude or both; the table shows how each controller degrades (rotor saturation, commands in the rotor set; and the thesis formulation for comparison).\n",
        need[0],
        if v.is_feasible(&need) { "inside" } else { "outside" },
        a.wrench[0],
        a.wrench[3],
        climb
    );
    let _ = writeln!(w, "| controller | setting | verdict | largest tilt in [40, 50) s deg | worst position error from 40 s m | back within 0.1 m after s |");
    let _ = writeln!(w, "|---|---|---|---|---|---|");
    for c in ["dsmc", "nmpc", "psmc", "pid"] {
        for (variant, label) in [("rotor-set", "commands in the rotor set"), ("saturated", "thesis formulation")] {
            let d = find(done, "ch4-mismatch", c, variant);
            match fig(done, "ch4-mismatch", c, variant).and_then(|f| f.extra.bias.map(|b| (f, b))) {
                Some((f, (tilt, worst, back))) => {
                    let _ =
                        writeln!(w, "| {} | {label} | {} | {tilt:.1} | {} | {} |", c.to_uppercase(), verdict_of(&f.metrics), num(Some(worst), 3), secs(back));
                }
                None => {
                    let _ = writeln!(w, "| {} | {label} | {} | | | |", c.to_uppercase(), verdict(d));
                }
            }
        }
    }
    let tuned = met(done, "ch4-mismatch", "dsmc", "mismatch-tuning");
    let ours = met(done, "ch4-mismatch", "dsmc", "");
    let _ = writeln!(
        w,
        "\n**A DSMC that survives the mismatch.** Our default DSMC gains (`docs/CONTROLLERS.md`) were placed for the nominal runs; DSMC has no integral action, and the mass rises by up to 52% in [10, 30) s, so the altitude surface needs a faster slope and reaching law. With `lambda_z = 10`, `sigma_z = 30`, `sigma_x = sigma_y = 4` (the rest default) and the command clipped to the wrench box (`input_set = 2`, ideal actuators as the thesis ran it) DSMC {} with PRMSE {} cm and ARMSE {}° (an independent reference reached 10.5 cm with a wrench-box clip); with the default gains and no clip it {} with PRMSE {} cm. The clip to the box makes the yaw give way (its 0.0507 N.m bound is the bias plus 1.4%), which is why the position loop tilts for the heading the vehicle has, not the desired one (docs/MODEL.md).\n",
        tuned.map(verdict_of).unwrap_or_default(),
        tuned.map(|m| prmse_cell(m, 2)).unwrap_or_default(),
        num(tuned.and_then(|m| m.armse_deg), 2),
        ours.map(verdict_of).unwrap_or_default(),
        ours.map(|m| prmse_cell(m, 2)).unwrap_or_default()
    );
}

fn yaw_coupling(w: &mut String, done: &[Done]) {
    let full = met(done, "ch4-nominal", "psmc", "");
    let euler = met(done, "ch4-nominal", "psmc", "euler-plant");
    let psi = |m: Option<&Metrics>| m.and_then(|m| axis_rmse(m, "psi")).map(|r| r.to_degrees());
    let _ = writeln!(
        w,
        "### PSMC's ch4-nominal ARMSE and the full plant's yaw coupling\n\nPSMC predicts with the thesis' Euler model, in which each angle is driven by its own torque (`psi'' = tau_z/J_z` plus small gyroscopic terms). In the rigid body, torques drive the body rates and the Euler-angle rates follow kinematically, `psi' = (q sin(phi) + r cos(phi))/cos(theta)`: leveling from the tilted start (phi = -15°, theta = 35°) takes body rates of several rad/s about y, and with phi ≠ 0 they turn the heading. The prediction does not contain that coupling, and the yaw authority (0.0507 N.m on 7.66e-3 kg.m², 6.6 rad/s²) is too small to correct it quickly, so the heading swings for about two seconds. On the full plant PSMC's yaw RMS error is {}° (ARMSE {}°); on the Euler-model plant, same scenario and gains, {}° (ARMSE {}°): the difference is the coupling.\n",
        num(psi(full), 2),
        num(full.and_then(|m| m.armse_deg), 2),
        num(psi(euler), 2),
        num(euler.and_then(|m| m.armse_deg), 2)
    );
}

fn qnmpc_section(w: &mut String, done: &[Done]) {
    let _ = writeln!(w, "\n## ch4-qnmpc (thesis §4.4.3): quaternion NMPC past three obstacles\n");
    let _ = writeln!(
        w,
        "The eight from (0, 0.8, -0.5) past the spheres at (0, 0.8, 0), (0, 0, 0), (0, -0.8, 0) (diameters 0.1, 0.15, 0.1 m), vehicle diameter 0.2 m, eps = 0.05 m, real motors limited to 600 rad/s for motors and controller, N = 30, real-time iteration. `ch4-qnmpc` has the 20% time-varying mass and inertia (gamma drawn with seed 1); `ch4-qnmpc-nominal` has the nominal plant; `no-obstacles` is the nominal plant with `n_obstacles = 0`. Clearance is `|xi - c_i| - (d_q + d_i)/2`, smallest over the obstacles and the run; it must stay at or above eps. The obstacles in the plots are the controller's parameters as it ran.\n"
    );
    let _ = writeln!(w, "| run | verdict | PRMSE cm | ARMSE deg | error after 5 s: RMS / worst mm | smallest clearance m (eps 0.05) | rotor speeds rad/s (limit [0, 600]) | failed solves | solve median / p99 ms | plots |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|---|");
    for (s, v, label) in [
        ("ch4-qnmpc", "", "ch4-qnmpc (mass/inertia varying)"),
        ("ch4-qnmpc-nominal", "", "ch4-qnmpc-nominal"),
        ("ch4-qnmpc-nominal", "no-obstacles", "nominal, no obstacles"),
        ("ch4-qnmpc", "no-backoff", "ch4-qnmpc, no back-off (the thesis' rows)"),
        ("ch4-qnmpc-nominal", "no-backoff", "nominal, no back-off"),
    ] {
        let d = find(done, s, "qnmpc", v);
        match d.and_then(|d| d.result.as_ref().ok().map(|f| (d, f))) {
            Some((d, f)) => {
                let (m, x) = (&f.metrics, &f.extra);
                let p = |q: f64| if f.solve.is_empty() { f64::NAN } else { percentile(&f.solve, q) * 1e3 };
                let plots = if v.is_empty() {
                    ["obstacles_3d.svg", "obstacles_top.svg", "obstacles_side.svg", "clearance.svg", "quaternion_error.svg", "rotor_speeds.svg", "position.svg"]
                        .iter()
                        .map(|f| link(&d.case, f))
                        .collect::<Vec<_>>()
                        .join(" ")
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
                    "| {label} | {} | {} | {} | {:.2} / {:.2} | {clearance} | {speeds} | {} | {:.3} / {:.3} | {plots} |",
                    verdict_of(m),
                    prmse_cell(m, 3),
                    num(m.armse_deg, 3),
                    x.rms_after_5 * 1e3,
                    x.worst_after_5 * 1e3,
                    x.failures,
                    p(50.0),
                    p(99.0)
                );
            }
            None => {
                let _ = writeln!(w, "| {label} | {} | | | | | | | | |", verdict(d));
            }
        }
    }
    let _ = writeln!(w, "\nPRMSE includes the start 0.5 m below the reference and, with obstacles, the detours around them (the reference passes through their centres); ARMSE includes the initial 180° heading error (the eight's heading is atan2(y', x') = pi at t = 0) and is against the PD's desired attitude, which the NMPC trades against position when it evades.\n");

    let _ = writeln!(w, "### Recovery from attitudes near and past the Euler singularity\n");
    let _ = writeln!(
        w,
        "Scenario `recovery`: at rest at the line's setpoint (1, 1, 1), heading pi/3, real motors limited to 600 rad/s, 5 s; both controllers limit their commands to the same rotor set. The quaternion NMPC (no obstacles) against the Euler-model NMPC of §7.2 (its soft |phi|, |theta| <= 80° bound is violated at the start and paid for with slack). Settled: the time after which the tilt stays below 2° and the position error below 1 cm (\"never\": not by the end of the run). The tilt criterion of a lost vehicle is off in this scenario.\n"
    );
    let _ = writeln!(
        w,
        "| start | controller | verdict | tilt < 2° after s | position < 1 cm after s | largest altitude loss m | final error m | failed solves | plots |"
    );
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|");
    let starts = ["pitch-85", "pitch-89", "tilt-120", "tilt-150", "upside-down"];
    let name = |c: &str| if c == "qnmpc" { "quaternion NMPC" } else { "Euler NMPC" };
    for variant in starts {
        for c in ["qnmpc", "nmpc"] {
            let d = find(done, "recovery", c, variant);
            match d.and_then(|d| d.result.as_ref().ok().map(|f| (d, f))) {
                Some((d, f)) => {
                    let x = &f.extra;
                    let _ = writeln!(
                        w,
                        "| {variant} | {} | {} | {} | {} | {:.3} | {:.3} | {} | {} {} |",
                        name(c),
                        verdict_of(&f.metrics),
                        secs(x.tilt_settled),
                        secs(x.position_settled),
                        x.altitude_loss,
                        x.final_error,
                        x.failures,
                        link(&d.case, "attitude.svg"),
                        link(&d.case, "position.svg")
                    );
                }
                None => {
                    let _ = writeln!(w, "| {variant} | {} | {} | | | | | | |", name(c), verdict(d));
                }
            }
        }
    }
    let q = |v: &str| fig(done, "recovery", "qnmpc", v).map(|f| f.extra);
    let ok = |x: Option<Extra>| x.is_some_and(|x| x.tilt_settled.is_some_and(|t| t <= 1.0) && x.position_settled.is_some_and(|t| t <= 3.0));
    let describe = |x: Option<Extra>| match x {
        Some(x) if x.tilt_settled.is_some() => format!("recovers (tilt below 2° after {} s, {:.2} m of altitude lost)", secs(x.tilt_settled), x.altitude_loss),
        Some(x) => format!("does not recover within the run ({:.1} m of altitude lost)", x.altitude_loss),
        None => "did not run".into(),
    };
    let euler_ok: Vec<&str> = starts.iter().copied().filter(|v| ok(fig(done, "recovery", "nmpc", v).map(|f| f.extra))).collect();
    let _ = writeln!(
        w,
        "\nThe quaternion NMPC meets the acceptance limits (tilt below 2° within 1 s, position within 1 cm within 3 s) from pitch 85°, 89° and a 120° tilt: {}. From 150° it {}; upside down it {} (the thrust cannot reverse, and this formulation's optimum over a 0.3 s horizon is \"no thrust, slow rotation\"; the rate weights make a flip expensive: a limitation of the formulation, MODEL.md §7.4). The Euler NMPC meets the same limits from: {}; upside down (roll 180° is no singularity of Z-Y-X angles) it {}.\n",
        if ok(q("pitch-85")) && ok(q("pitch-89")) && ok(q("tilt-120")) { "met" } else { "**not met**" },
        describe(q("tilt-150")),
        describe(q("upside-down")),
        if euler_ok.is_empty() { "none of these starts".to_string() } else { euler_ok.join(", ") },
        describe(fig(done, "recovery", "nmpc", "upside-down").map(|f| f.extra))
    );
}

/// Claims of the thesis (MODEL.md §9's expected shape), each judged from the numbers.
fn account(w: &mut String, done: &[Done], mc: &[McRow], v: &vehicle::Vehicle) {
    claim_smc_rejects_best(w, done);
    claim_nmpc_limits_and_energy(w, done);
    claim_dsmc_limits(w, done);
    wind_claim(w, done);
    claim_psmc_like_dsmc(w, done);
    claim_obstacles(w, done);
    claim_mismatch(w, done, v);
    monte_carlo_summary(w, mc);
    let _ = writeln!(w, "- **Wind intensity.** The thesis does not state its wind; we use W20 = 7.7 m/s at 6 m (the FMU's light preset) with a realistic drag K_ft = 0.2 N/(m/s) on plant and design model (the thesis' K_ft makes 5 m/s of wind a 3 mN force). This explains part of any difference in the disturbed cases.");
}

/// Did run (scenario, controller, variant) end ok?
fn ended_ok(done: &[Done], s: &str, c: &str, var: &str) -> bool {
    met(done, s, c, var).is_some_and(|m| m.status == Status::Ok)
}

/// "SMC rejects disturbances best": the best PRMSE of IBC, SMC and NMPC per chapter-3 robust run.
fn claim_smc_rejects_best(w: &mut String, done: &[Done]) {
    let ok = |s: &str, c: &str, var: &str| ended_ok(done, s, c, var);
    let mut best = Vec::new();
    let mut smc_best = 0;
    for s in ["ch3-robust-line", "ch3-robust-helix", "ch3-robust-spiral", "ch3-robust-line-inside"] {
        let mut r: Vec<(&str, f64)> = ["ibc", "smc", "nmpc"].iter().filter(|c| ok(s, c, "")).filter_map(|c| prmse(done, s, c, "").map(|p| (*c, p))).collect();
        r.sort_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((c, p)) = r.first() {
            smc_best += usize::from(*c == "smc");
            best.push(format!("{s}: {} ({p:.1} cm)", c.to_uppercase()));
        }
    }
    let _ = writeln!(
        w,
        "- **\"SMC rejects disturbances best of IBC/SMC/NMPC.\"** {} Best PRMSE among the runs that were not lost: {}. With a boundary layer SMC acts proportionally inside it (`psign(S) ~ S/eta`) and has no integral action, so constant force and torque steps leave an error until they end; IBC's integral removes it. The NMPC cannot counter the 1 N.m steps at all (beyond the rotors' authority, erratum 19).",
        if smc_best == best.len() && !best.is_empty() { "Confirmed." } else if smc_best > 0 { "Partly confirmed." } else { "Not confirmed with our gains." },
        best.join("; ")
    );
}

/// "NMPC has the lowest control energy and keeps all limits".
fn claim_nmpc_limits_and_energy(w: &mut String, done: &[Done]) {
    let ok = |s: &str, c: &str, var: &str| ended_ok(done, s, c, var);
    let own_set_violations: u64 = ["ch3-nominal", "ch3-compare-line", "ch4-nominal", "ch4-wind", "ch4-mismatch"]
        .iter()
        .flat_map(|s| ["nmpc", "psmc"].map(|c| met(done, s, c, "")))
        .flatten()
        .map(|m| m.limit_violations.as_ref().map_or(0, |x| x.count))
        .sum();
    let rotor_outside: u64 = ["ch4-nominal", "ch4-wind", "ch4-mismatch"]
        .iter()
        .flat_map(|s| ["nmpc", "psmc"].map(|c| met(done, s, c, "")))
        .flatten()
        .map(|m| m.rotor_saturation.as_ref().map_or(0, |x| x.count))
        .sum();
    let lost_on_rotors: Vec<String> = ["ch4-nominal", "ch4-wind", "ch4-mismatch"]
        .iter()
        .flat_map(|s| ["nmpc", "psmc"].map(move |c| (*s, c)))
        .filter(|(s, c)| !ok(s, c, "saturated"))
        .map(|(s, c)| format!("{} in {s}", c.to_uppercase()))
        .collect();
    let kept_rotor_set = ["ch4-nominal", "ch4-wind", "ch4-mismatch"]
        .iter()
        .flat_map(|s| ["nmpc", "psmc"].map(|c| met(done, s, c, "rotor-set")))
        .flatten()
        .all(|m| m.rotor_saturation.as_ref().is_some_and(|x| x.count == 0));
    let mut effort = Vec::new();
    let mut nmpc_lowest = 0;
    for s in ["ch3-compare-line", "ch4-nominal", "ch4-wind"] {
        let cee = |m: &Metrics| m.cee.as_ref().map(|v| v.iter().skip(1).sum::<f64>()).unwrap_or(f64::NAN);
        let mut r: Vec<(String, f64)> =
            ["ibc", "smc", "dsmc", "nmpc", "psmc", "pid"].iter().filter_map(|c| met(done, s, c, "").map(|m| (c.to_uppercase(), cee(m)))).collect();
        r.sort_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((c, x)) = r.first() {
            nmpc_lowest += usize::from(c == "NMPC");
            effort.push(format!("{s}: {c} ({x:.2e})"));
        }
    }
    let _ = writeln!(
        w,
        "- **\"NMPC has the lowest control energy and keeps all limits.\"** Limits: the thesis' limits (the wrench box) are kept ({own_set_violations} samples outside it in all NMPC and PSMC runs of the thesis' formulation), but the box is not what the rotors can do: the NMPC and PSMC commands of the three chapter-4 runs leave the rotor set in {rotor_outside} samples, and on real motors (chapter-4 table, middle column) {}. With the rotor set in the QP (right column) {}. Control energy (the smallest torque CEE per scenario): {}; {}.",
        if lost_on_rotors.is_empty() { "none of them is lost".to_string() } else { format!("that loses {}", lost_on_rotors.join(", ")) },
        if kept_rotor_set { "no command leaves it" } else { "some commands still leave it" },
        effort.join("; "),
        if nmpc_lowest == effort.len() { "confirmed" } else { "not confirmed" }
    );
}

/// "DSMC tracks well but exceeds limits, and with saturation can lose the trajectory under wind".
fn claim_dsmc_limits(w: &mut String, done: &[Done]) {
    let ok = |s: &str, c: &str, var: &str| ended_ok(done, s, c, var);
    let dsmc_box: Vec<String> = ["ch4-nominal", "ch4-wind", "ch4-mismatch"]
        .iter()
        .filter_map(|s| met(done, s, "dsmc", "").map(|m| format!("{s} {}", m.limit_violations.as_ref().map_or(0, |x| x.count))))
        .collect();
    let sat_verdicts: Vec<String> =
        ["ch4-nominal", "ch4-wind", "ch4-mismatch"].iter().map(|s| format!("{s} {}", verdict(find(done, s, "dsmc", "saturated")))).collect();
    let wind_lost = !ok("ch4-wind", "dsmc", "saturated");
    let _ = writeln!(
        w,
        "- **\"DSMC tracks well but exceeds limits, and with saturation can lose the trajectory under wind.\"** Exceeds limits: {} (samples outside the wrench box: {}). With rotor saturation: {}. Under our wind (W20 = 7.7 m/s) the square needs little thrust margin, so {}; the loss appears under ch4-mismatch's bias, which no rotor-feasible command can cancel (erratum 20).",
        if dsmc_box.iter().any(|s| !s.ends_with(" 0")) { "confirmed" } else { "not confirmed" },
        dsmc_box.join(", "),
        sat_verdicts.join("; "),
        if wind_lost { "DSMC loses the square as the thesis says" } else { "DSMC keeps the square: not confirmed under wind" }
    );
}

/// "PSMC tracks like DSMC while staying inside the limits", like for like.
fn claim_psmc_like_dsmc(w: &mut String, done: &[Done]) {
    let ok = |s: &str, c: &str, var: &str| ended_ok(done, s, c, var);
    let pair = |s: &str, var: &str| {
        format!(
            "{s}: PSMC {} ({} cm), DSMC {} ({} cm)",
            verdict(find(done, s, "psmc", var)),
            num(prmse(done, s, "psmc", var), 1),
            verdict(find(done, s, "dsmc", var)),
            num(prmse(done, s, "dsmc", var), 1)
        )
    };
    let psmc_ok_rotor = ["ch4-nominal", "ch4-wind"].iter().all(|s| ok(s, "psmc", "rotor-set"));
    let _ = writeln!(
        w,
        "- **\"PSMC tracks like DSMC while staying inside the limits.\"** Compared like for like, both on real motors with their commands in the rotor set: {}; {}; {}. As the thesis ran it (ideal actuators, PSMC within the box, DSMC without limits): {}. {}.",
        pair("ch4-nominal", "rotor-set"),
        pair("ch4-wind", "rotor-set"),
        pair("ch4-mismatch", "rotor-set"),
        pair("ch4-mismatch", ""),
        if psmc_ok_rotor { "PSMC keeps the rotor limits and tracks where the rotors can hold the reference" } else { "PSMC does not track every feasible scenario within the rotor limits" }
    );
}

/// "The quaternion NMPC avoids all obstacles with the required clearance", with and without
/// our back-off.
fn claim_obstacles(w: &mut String, done: &[Done]) {
    let ok = |s: &str, c: &str, var: &str| ended_ok(done, s, c, var);
    let clear = |s: &str| fig(done, s, "qnmpc", "").and_then(|f| f.extra.min_clearance);
    let (c1, c2) = (clear("ch4-qnmpc"), clear("ch4-qnmpc-nominal"));
    let kept = c1.is_some_and(|c| c >= 0.05) && c2.is_some_and(|c| c >= 0.05) && ok("ch4-qnmpc", "qnmpc", "") && ok("ch4-qnmpc-nominal", "qnmpc", "");
    let bare = |s: &str| fig(done, s, "qnmpc", "no-backoff").and_then(|f| f.extra.min_clearance.map(|c| (c, f.extra.below_eps)));
    let thesis_rows = match (bare("ch4-qnmpc"), bare("ch4-qnmpc-nominal")) {
        (Some((a, na)), Some((b, nb))) => format!(
            "Without it (`ctrl.backoff = 0`, the thesis' formulation of the obstacle rows) the smallest clearance is {a:.5} m with {na} samples below eps ({b:.5} m and {nb} samples on the nominal plant): the thesis' formulation {} by {:.1} mm, and the back-off is ours.",
            if a.min(b) < 0.05 { "misses eps" } else { "keeps eps, with a margin" },
            1e3 * (0.05 - a.min(b)).abs()
        ),
        _ => "The runs without the back-off did not run.".into(),
    };
    let _ = writeln!(
        w,
        "- **\"The quaternion NMPC avoids all obstacles with the required clearance\" (eps = 5 cm).** {} with our formulation: smallest clearance {} m with the time-varying mass and inertia, {} m with the nominal plant (the controller aims at eps plus a 3 mm back-off), rotor commands within the 600 rad/s set. {thesis_rows}",
        if kept { "Confirmed" } else { "**Not confirmed**" },
        num(c1, 4),
        num(c2, 4)
    );
}

/// ch4-mismatch's input bias against the rotor set.
fn claim_mismatch(w: &mut String, done: &[Done], v: &vehicle::Vehicle) {
    let ok = |s: &str, c: &str, var: &str| ended_ok(done, s, c, var);
    let need = vehicle::Wrench::new(vehicle::MASS * vehicle::GRAVITY - 2.0, -0.5, -0.5, -0.05);
    let lost: Vec<String> = ["dsmc", "nmpc", "psmc", "pid"].iter().filter(|c| !ok("ch4-mismatch", c, "rotor-set")).map(|c| c.to_uppercase()).collect();
    let _ = writeln!(
        w,
        "- **ch4-mismatch's input bias (thesis: compensated).** With the thesis' wrench box the bias looks compensable, which is how the thesis could report it; with the rotors it is not: the cancelling wrench is {} the rotor set, and on real motors {} ({} of 4 controllers lost).",
        if v.is_feasible(&need) { "inside" } else { "outside" },
        if lost.is_empty() { "no controller is lost".to_string() } else { format!("{} lose the helix", lost.join(", ")) },
        lost.len()
    );
}

/// One line of the Monte-Carlo results (nothing without sweeps).
fn monte_carlo_summary(w: &mut String, mc: &[McRow]) {
    if !mc.is_empty() {
        let parts: Vec<String> = mc
            .iter()
            .map(|r| {
                format!(
                    "{}{} {}: {} of {} ok, PRMSE median {} cm",
                    r.scenario,
                    if r.variant.is_empty() { String::new() } else { format!(" ({})", r.variant) },
                    r.controller,
                    r.ok,
                    r.runs,
                    num(Some(r.prmse.0), 2)
                )
            })
            .collect();
        let _ = writeln!(w, "- **Over the Monte-Carlo seeds.** {}.", parts.join("; "));
    }
}
