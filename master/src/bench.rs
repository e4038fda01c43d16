//! `quadsim bench`: the master's own cost per step, and the speed against an fmpy loop.
//!
//! The built-in `bench` scenario (plant + motors + Dryden wind + PID, 60 s at 10 ms = 6000 steps)
//! runs `repeat` times with only the metric variables recorded and no files written; the best
//! run counts. Every FMU call (get, set, doStep) is timed, so
//!
//! - **master overhead per step** = (step-loop time - time inside FMU calls) / steps: what the
//!   master adds (signals, schedule, bus copies, NaN checks, recording, the clock reads
//!   themselves);
//! - **isolation** = the same runs with every FMU in a host process of its own (alternating
//!   with the in-process runs, best of each): the step-loop time per step of both, their
//!   ratio, per instance the time of its calls per step, and the added time per exchanged
//!   value (the extra time per step over the values got and set per step);
//! - **speed-up** = the fmpy loop's step-loop time / ours, with
//!   `examples/fmpy_closed_loop.py` (embedded in the binary) driving the same FMUs with fmpy's
//!   `FMU2Slave` from Python in the same Gauss-Seidel order.

use std::path::{Path, PathBuf};

use crate::metrics::TimeStats;
use crate::scenario::Scenario;
use crate::sim::{run, RunOptions};

pub const FMPY_LOOP: &str = include_str!("../../examples/fmpy_closed_loop.py");

pub struct BenchReport {
    pub steps: u64,
    pub loop_seconds: f64,
    pub fmu_call_seconds: f64,
    pub per_fmu: Vec<crate::metrics::TimeStats>,
    /// Per instance, every call of a step (in process).
    pub per_fmu_calls: Vec<TimeStats>,
    /// The same with every FMU isolated (with a host program).
    pub isolated: Option<Isolated>,
    pub fmpy_loop_seconds: Option<f64>,
}

/// The best isolated run.
pub struct Isolated {
    pub loop_seconds: f64,
    pub per_fmu_calls: Vec<TimeStats>,
    pub per_fmu_step: Vec<TimeStats>,
    /// Values got or set per step.
    pub exchanged: u64,
}

impl BenchReport {
    pub fn overhead_us_per_step(&self) -> f64 {
        (self.loop_seconds - self.fmu_call_seconds) / self.steps as f64 * 1e6
    }

    pub fn text(&self) -> String {
        let us = |s: f64| s / self.steps as f64 * 1e6;
        let mut s = format!(
            "bench: {} steps (60 s at 10 ms), best of the runs\n  quadsim step loop   {:.3} ms total, {:.3} us/step\n  inside FMU calls    {:.3} us/step\n  master overhead     {:.3} us/step\n",
            self.steps,
            self.loop_seconds * 1e3,
            us(self.loop_seconds),
            us(self.fmu_call_seconds),
            self.overhead_us_per_step()
        );
        for t in &self.per_fmu {
            s.push_str(&format!("  {:<8} fmi2DoStep median {:.3} us, p95 {:.3} us\n", t.instance, t.median_us, t.p95_us));
        }
        if let Some(i) = &self.isolated {
            let (a, b) = (us(self.loop_seconds), us(i.loop_seconds));
            s.push_str(&format!(
                "  every FMU isolated  {:.3} ms total, {b:.3} us/step: {:.2}x in process; +{:.3} us per exchanged value ({} per step)\n",
                i.loop_seconds * 1e3,
                b / a,
                (b - a) / i.exchanged.max(1) as f64,
                i.exchanged
            ));
            for ((here, there), step) in self.per_fmu_calls.iter().zip(&i.per_fmu_calls).zip(&i.per_fmu_step) {
                s.push_str(&format!(
                    "  {:<8} calls per step median {:.3} us in process, {:.3} us isolated (its fmi2DoStep round trip {:.3} us)\n",
                    here.instance, here.median_us, there.median_us, step.median_us
                ));
            }
        }
        if let Some(f) = self.fmpy_loop_seconds {
            s.push_str(&format!("  fmpy FMU2Slave loop {:.3} ms total, {:.3} us/step\n  speed-up            {:.1}x\n", f * 1e3, us(f), f / self.loop_seconds));
        }
        s
    }
}

/// Keep the faster of two runs.
fn faster(best: &mut Option<crate::sim::Outcome>, o: crate::sim::Outcome) {
    if best.as_ref().is_none_or(|b| o.loop_seconds < b.loop_seconds) {
        *best = Some(o);
    }
}

/// `host`: also run with every FMU isolated, served by it.
pub fn bench(fmu_dir: Option<&Path>, repeat: usize, python: Option<&Path>, host: Option<cosim::import::remote::Host>) -> Result<BenchReport, String> {
    let scn = Scenario::load("bench")?;
    let opts = RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), minimal_record: true, profile_calls: true, ..Default::default() };
    let isolated_opts = host.map(|h| {
        let mut o = opts.clone();
        o.hosting = cosim::import::remote::Hosting { isolation: cosim::import::remote::Isolation::All, host: Some(h), call_timeout: None };
        o
    });
    let (mut best, mut best_isolated) = (None, None);
    for _ in 0..repeat.max(1) {
        faster(&mut best, run(&scn, &opts)?);
        if let Some(o) = &isolated_opts {
            faster(&mut best_isolated, run(&scn, o)?);
        }
    }
    let best = best.ok_or("no bench run")?;
    let isolated = best_isolated.map(|o| Isolated {
        loop_seconds: o.loop_seconds,
        per_fmu_calls: o.step_times.iter().map(|s| TimeStats::of(&s.instance, &s.calls)).collect(),
        per_fmu_step: o.step_times.iter().map(|s| TimeStats::of(&s.instance, &s.seconds)).collect(),
        exchanged: o.exchanged,
    });
    let fmpy_loop_seconds = match python {
        None => None,
        Some(py) => {
            let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
            let script = dir.path().join("closed_loop.py");
            std::fs::write(&script, FMPY_LOOP).map_err(|e| e.to_string())?;
            let fmus: PathBuf = fmu_dir.map(Path::to_path_buf).unwrap_or_else(|| scn.base_dir.clone());
            let out = std::process::Command::new(py)
                .arg(&script)
                .arg(&fmus)
                .arg("--bench")
                .arg(format!("{}", scn.stop - scn.start))
                .arg("--repeat")
                .arg(format!("{}", repeat.max(1)))
                .output()
                .map_err(|e| format!("{}: {e}", py.display()))?;
            if !out.status.success() {
                return Err(format!("the fmpy loop failed: {}", String::from_utf8_lossy(&out.stderr).trim()));
            }
            let text = String::from_utf8_lossy(&out.stdout);
            let line = text.lines().find_map(|l| l.strip_prefix("fmpy_loop_seconds ")).ok_or("the fmpy loop printed no timing")?;
            Some(line.trim().parse::<f64>().map_err(|e| format!("fmpy timing '{line}': {e}"))?)
        }
    };
    Ok(BenchReport {
        steps: best.steps,
        loop_seconds: best.loop_seconds,
        fmu_call_seconds: best.fmu_call_seconds.unwrap_or(0.0),
        per_fmu: best.step_times.iter().map(|s| TimeStats::of(&s.instance, &s.seconds)).collect(),
        per_fmu_calls: best.step_times.iter().map(|s| TimeStats::of(&s.instance, &s.calls)).collect(),
        isolated,
        fmpy_loop_seconds,
    })
}
