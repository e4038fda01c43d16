//! Running a scenario: import the FMUs, resolve the connections, build the schedule, initialise,
//! and step at a fixed communication step with `t_n = t0 + n h`.
//!
//! One communication point `t_n`: evaluate the input signals, run the scheduled gets and sets
//! (see [`crate::schedule`]), check every Real read for NaN/inf, record a row; then every
//! instance does `fmi2DoStep(t_n, h)`. Initialisation: instantiate, set parameters, enter
//! initialization mode, one exchange at `t0`, exit initialization mode.
//!
//! Nothing in the step loop allocates: the bus, the batch buffers and the timing arrays are
//! sized before the first step.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::import::{Causality, FmuFile, Slave, StepEnd, VarType};
use crate::results::CsvWriter;
use crate::scenario::{split_name, Order, Scenario, Value};
use crate::schedule::{self, Dir, Op, VarId};
use crate::signals::{Draws, Source};

/// How to run (from the command line).
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Folder of the FMU files (overrides the scenario's).
    pub fmu_dir: Option<PathBuf>,
    /// Write `results.csv` here (none: nothing is written).
    pub out: Option<PathBuf>,
    pub order: Option<Order>,
    pub seed: Option<u64>,
    /// Extra parameter settings `instance.variable = value`, after the scenario's.
    pub set: Vec<(String, Value)>,
    /// Replace the FMU file of an instance: (instance, path).
    pub replace: Vec<(String, PathBuf)>,
    /// Draw a progress bar (the caller decides whether stderr is a terminal).
    pub progress: bool,
    /// Record only the metric variables (for benchmarks and sweeps).
    pub minimal_record: bool,
    /// Time every FMU call (get, set, doStep) to separate the master's own time (benchmarks).
    pub profile_calls: bool,
    /// More variables to keep in memory in `Outcome::series` (besides the metric ones).
    pub keep: Vec<String>,
}

/// Per-instance step timing (seconds per `fmi2DoStep`).
#[derive(Clone, Debug)]
pub struct StepTimes {
    pub instance: String,
    pub seconds: Vec<f64>,
}

/// The recorded metric series, in memory.
#[derive(Clone, Debug, Default)]
pub struct Series {
    pub time: Vec<f64>,
    /// Column name -> values per row.
    pub columns: HashMap<String, Vec<f64>>,
}

impl Series {
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.columns.get(name).map(|v| v.as_slice())
    }
}

/// What a finished run hands back.
#[derive(Debug)]
pub struct Outcome {
    pub scenario: String,
    pub steps: u64,
    /// Wall time of the step loop (s).
    pub loop_seconds: f64,
    /// Wall time of the whole run including import and initialisation (s).
    pub wall_seconds: f64,
    /// Simulated time (s).
    pub sim_seconds: f64,
    pub step_times: Vec<StepTimes>,
    pub series: Series,
    pub columns: Vec<String>,
    pub warnings: Vec<String>,
    /// With `profile_calls`: wall time spent inside FMU functions during the step loop (s).
    pub fmu_call_seconds: Option<f64>,
    /// An FMU ended the simulation before the stop time (fmi2Discard with fmi2Terminated).
    pub terminated: Option<Terminated>,
}

/// Which instance ended the run early, and at which communication point (s).
#[derive(Clone, Debug, PartialEq)]
pub struct Terminated {
    pub instance: String,
    pub time: f64,
}

/// Every exchanged value, one f64 slot each (Integer and Boolean values are exact in an f64).
struct Bus {
    values: Vec<f64>,
}

/// Bus slots of the variables that are read.
#[derive(Default)]
struct Slots {
    of: HashMap<VarId, usize>,
    gets: Vec<(VarId, usize, VarType)>,
    n: usize,
}

impl Slots {
    /// The slot of a variable that is read (added as a get node the first time); returns
    /// (slot, get index).
    fn get(&mut self, id: VarId, ty: VarType) -> (usize, usize) {
        if let Some(&s) = self.of.get(&id) {
            let gi = self.gets.iter().position(|g| g.0 == id).unwrap_or(0);
            return (s, gi);
        }
        let s = self.fresh();
        self.of.insert(id, s);
        self.gets.push((id, s, ty));
        (s, self.gets.len() - 1)
    }

    /// A slot written by the master (a signal).
    fn fresh(&mut self) -> usize {
        self.n += 1;
        self.n - 1
    }
}

/// One set driven by signals: (bus slot, parts to add).
struct Driven {
    slot: usize,
    parts: Vec<Source>,
}

fn value_of(instance: &str, var: &str, v: &Value, ty: VarType) -> Result<f64, String> {
    match (ty, v) {
        (VarType::Real, _) => Ok(v.as_f64()),
        (VarType::Integer | VarType::Enumeration, Value::Int(i)) => {
            i32::try_from(*i).map(f64::from).map_err(|_| format!("{instance}.{var} = {i} does not fit an Integer"))
        }
        (VarType::Boolean, Value::Bool(b)) => Ok(*b as i32 as f64),
        (VarType::Boolean, Value::Int(i @ (0 | 1))) => Ok(*i as f64),
        (ty, v) => Err(format!("{instance}.{var} is a {} variable; {v:?} does not fit", ty.name())),
    }
}

/// Run the batched calls of one communication point.
fn exchange(slaves: &mut [Slave<'_>], ops: &mut [Op], bus: &mut Bus, driven: &[Driven], t: f64, mut clock: Option<&mut f64>) -> Result<(), String> {
    for d in driven {
        bus.values[d.slot] = d.parts.iter().map(|p| p.value(t)).sum();
    }
    for op in ops.iter_mut() {
        let slave = &mut slaves[op.slave];
        let n = op.vrs.len();
        match (op.dir, op.ty) {
            (Dir::Get, VarType::Real) => {
                let mut scratch = [0.0f64; 64];
                let mut done = 0;
                while done < n {
                    let m = (n - done).min(64);
                    timed(&mut clock, || slave.get_real(&op.vrs[done..done + m], &mut scratch[..m], t))?;
                    for k in 0..m {
                        let x = scratch[k];
                        if !x.is_finite() {
                            return Err(format!(
                                "{}: instance '{}': output '{}' is {x} at t = {t} s",
                                slave.file.path.display(),
                                slave.name,
                                slave.file.info.variables[op.vars[done + k].1].name
                            ));
                        }
                        bus.values[op.slots[done + k]] = x;
                    }
                    done += m;
                }
            }
            (Dir::Set, VarType::Real) => {
                let mut scratch = [0.0f64; 64];
                let mut done = 0;
                while done < n {
                    let m = (n - done).min(64);
                    for k in 0..m {
                        scratch[k] = bus.values[op.slots[done + k]];
                    }
                    timed(&mut clock, || slave.set_real(&op.vrs[done..done + m], &scratch[..m], t))?;
                    done += m;
                }
            }
            (dir, ty) => {
                let mut scratch = [0i32; 64];
                let mut done = 0;
                while done < n {
                    let m = (n - done).min(64);
                    let vrs = &op.vrs[done..done + m];
                    match dir {
                        Dir::Get => {
                            if ty == VarType::Boolean {
                                timed(&mut clock, || slave.get_boolean(vrs, &mut scratch[..m], t))?;
                            } else {
                                timed(&mut clock, || slave.get_integer(vrs, &mut scratch[..m], t))?;
                            }
                            for k in 0..m {
                                bus.values[op.slots[done + k]] = if ty == VarType::Boolean {
                                    (scratch[k] != 0) as i32 as f64
                                } else {
                                    scratch[k] as f64
                                };
                            }
                        }
                        Dir::Set => {
                            for k in 0..m {
                                scratch[k] = bus.values[op.slots[done + k]].round() as i32;
                            }
                            if ty == VarType::Boolean {
                                timed(&mut clock, || slave.set_boolean(vrs, &scratch[..m], t))?;
                            } else {
                                timed(&mut clock, || slave.set_integer(vrs, &scratch[..m], t))?;
                            }
                        }
                    }
                    done += m;
                }
            }
        }
    }
    Ok(())
}

/// Run `f`, adding its wall time to `clock` when profiling.
fn timed<T>(clock: &mut Option<&mut f64>, f: impl FnOnce() -> T) -> T {
    match clock {
        Some(c) => {
            let t0 = Instant::now();
            let r = f();
            **c += t0.elapsed().as_secs_f64();
            r
        }
        None => f(),
    }
}

/// Resolve `instance.variable` to a VarId.
fn resolve(files: &[&FmuFile], index: &HashMap<&str, usize>, full: &str) -> Result<VarId, String> {
    let (inst, var) = split_name(full)?;
    let &s = index.get(inst).ok_or_else(|| format!("'{full}': no instance named '{inst}'"))?;
    let v = files[s].info.index(var).ok_or_else(|| {
        format!("'{full}': FMU {} ({}) has no variable '{var}'", files[s].info.identifier, files[s].path.display())
    })?;
    Ok((s, v))
}

/// Progress bar shown only after the run has taken a second.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
    start: Instant,
    total: u64,
}

impl Progress {
    fn new(enabled: bool, total: u64) -> Progress {
        Progress { bar: None, enabled, start: Instant::now(), total }
    }

    fn tick(&mut self, n: u64) {
        if !self.enabled || n % 100 != 0 {
            return;
        }
        if self.bar.is_none() && self.start.elapsed() > Duration::from_secs(1) {
            let bar = indicatif::ProgressBar::new(self.total);
            bar.set_style(
                indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} steps ({eta} left)")
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            self.bar = Some(bar);
        }
        if let Some(b) = &self.bar {
            b.set_position(n);
        }
    }

    fn finish(&mut self) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

/// Run `scn`. An error before or during the run is one message naming the file, instance,
/// variable or time; rows recorded before an error stay in `results.csv`.
pub fn run(scn: &Scenario, opts: &RunOptions) -> Result<Outcome, String> {
    let wall = Instant::now();
    let order = opts.order.unwrap_or(scn.order);
    let seed = opts.seed.unwrap_or(scn.seed);

    // --- import (each file once)
    let mut paths: Vec<PathBuf> = Vec::new();
    for spec in &scn.fmu {
        let p = opts
            .replace
            .iter()
            .find(|(i, _)| *i == spec.name)
            .map(|(_, p)| p.clone())
            .unwrap_or_else(|| scn.fmu_path(spec, opts.fmu_dir.as_deref()));
        paths.push(p);
    }
    let mut unique: Vec<PathBuf> = Vec::new();
    for p in &paths {
        if !unique.contains(p) {
            unique.push(p.clone());
        }
    }
    let opened: Vec<FmuFile> = unique.iter().map(|p| FmuFile::open(p)).collect::<Result<_, _>>()?;
    let files: Vec<&FmuFile> = paths.iter().map(|p| &opened[unique.iter().position(|u| u == p).unwrap()]).collect();
    let index: HashMap<&str, usize> = scn.fmu.iter().enumerate().map(|(i, f)| (f.name.as_str(), i)).collect();
    let name_of = |v: VarId| format!("{}.{}", scn.fmu[v.0].name, files[v.0].info.variables[v.1].name);
    let info_of = |v: VarId| &files[v.0].info.variables[v.1];

    // --- parameters
    let mut params: Vec<(VarId, f64)> = Vec::new();
    let mut all_params: Vec<(String, Value)> = Vec::new();
    for spec in &scn.fmu {
        for (k, v) in &spec.parameters {
            all_params.push((format!("{}.{k}", spec.name), v.clone()));
        }
    }
    if let Some(seed) = opts.seed {
        // the run's seed also seeds every FMU that has an Integer parameter named `seed`
        for (spec, f) in scn.fmu.iter().zip(&files) {
            if f.info.variable("seed").is_some_and(|v| v.causality == Causality::Parameter && v.ty == VarType::Integer) {
                let s = i64::try_from(seed % (i32::MAX as u64)).unwrap_or(0);
                all_params.push((format!("{}.seed", spec.name), Value::Int(s)));
            }
        }
    }
    all_params.extend(opts.set.iter().cloned());
    for (full, v) in &all_params {
        let id = resolve(&files, &index, full)?;
        let info = info_of(id);
        if !matches!(info.causality, Causality::Parameter | Causality::Input) {
            return Err(format!("'{full}' is a {} variable; only parameters and inputs can be set before the run", info.causality.name()));
        }
        if info.variability == "constant" {
            return Err(format!("'{full}' is a constant and cannot be set"));
        }
        if info.ty == VarType::String {
            return Err(format!("'{full}' is a String variable; this master does not set strings"));
        }
        let (inst, var) = split_name(full)?;
        params.retain(|(p, _)| *p != id);
        params.push((id, value_of(inst, var, v, info.ty)?));
    }

    // --- connections and signals
    let mut slots = Slots::default();
    let mut sets: Vec<(VarId, usize, VarType, Option<usize>)> = Vec::new();
    for (c_from, c_to) in scn.connections()? {
        let c = crate::scenario::Connection { from: c_from, to: c_to, variables: None };
        let from = resolve(&files, &index, &c.from)?;
        let to = resolve(&files, &index, &c.to)?;
        let (fi, ti) = (info_of(from), info_of(to));
        if fi.causality != Causality::Output {
            return Err(format!("connection {} -> {}: '{}' is a {}, not an output", c.from, c.to, c.from, fi.causality.name()));
        }
        if ti.causality != Causality::Input {
            return Err(format!("connection {} -> {}: '{}' is a {}, not an input", c.from, c.to, c.to, ti.causality.name()));
        }
        if fi.ty != ti.ty {
            return Err(format!("connection {} -> {}: type mismatch ({} -> {})", c.from, c.to, fi.ty.name(), ti.ty.name()));
        }
        if fi.ty == VarType::String {
            return Err(format!("connection {} -> {}: String connections are not supported", c.from, c.to));
        }
        if let (Some(uf), Some(ut)) = (&fi.unit, &ti.unit) {
            if uf != ut {
                return Err(format!("connection {} -> {}: unit mismatch ({uf} -> {ut})", c.from, c.to));
            }
        }
        let (slot, gi) = slots.get(from, fi.ty);
        sets.push((to, slot, ti.ty, Some(gi)));
    }
    let mut draws = Draws::new(seed);
    let mut driven = Vec::new();
    for i in &scn.input {
        let to = resolve(&files, &index, &i.to)?;
        let ti = info_of(to);
        if ti.causality != Causality::Input {
            return Err(format!("[[input]] '{}' is a {}, not an input (set parameters under [fmu.parameters])", i.to, ti.causality.name()));
        }
        if ti.ty == VarType::String {
            return Err(format!("[[input]] '{}': String inputs are not supported", i.to));
        }
        let parts: Vec<Source> = i
            .signal
            .parts()
            .iter()
            .map(|s| Source::build(s, &scn.base_dir, &mut draws))
            .collect::<Result<_, _>>()
            .map_err(|e| format!("[[input]] '{}': {e}", i.to))?;
        let slot = slots.fresh();
        driven.push(Driven { slot, parts });
        sets.push((to, slot, ti.ty, None));
    }

    // --- recorded variables: the scenario's list (default every output) plus the metric variables
    let mut record: Vec<VarId> = Vec::new();
    let m = &scn.metrics;
    let metric_names: Vec<&String> =
        m.position.iter().chain(&m.position_ref).chain(&m.attitude).chain(&m.attitude_ref).chain(&m.inputs).chain(&opts.keep).collect();
    if !opts.minimal_record {
        if scn.record.is_empty() {
            for (s, f) in files.iter().enumerate() {
                for (v, info) in f.info.variables.iter().enumerate() {
                    if info.causality == Causality::Output && info.ty != VarType::String {
                        record.push((s, v));
                    }
                }
            }
        } else {
            for r in &scn.record {
                if let Some(inst) = r.strip_suffix(".*") {
                    let &s = index.get(inst).ok_or_else(|| format!("record '{r}': no instance named '{inst}'"))?;
                    for (v, info) in files[s].info.variables.iter().enumerate() {
                        if info.causality == Causality::Output && info.ty != VarType::String {
                            record.push((s, v));
                        }
                    }
                } else {
                    record.push(resolve(&files, &index, r)?);
                }
            }
        }
    }
    for name in &metric_names {
        let id = resolve(&files, &index, name).map_err(|e| format!("metrics: {e}"))?;
        if !record.contains(&id) {
            record.push(id);
        }
    }
    // a recorded input that is set from the bus is read from its slot; other variables are read
    let mut record_slots = Vec::with_capacity(record.len());
    for &id in &record {
        let info = info_of(id);
        if info.ty == VarType::String {
            return Err(format!("record '{}': String variables cannot be recorded", name_of(id)));
        }
        if let Some(set) = sets.iter().find(|s| s.0 == id) {
            record_slots.push(set.1);
        } else {
            record_slots.push(slots.get(id, info.ty).0);
        }
    }
    let columns: Vec<String> = record.iter().map(|&id| name_of(id)).collect();

    // --- schedule
    let gets = slots.gets;
    let set_index: HashMap<VarId, usize> = sets.iter().enumerate().map(|(i, s)| (s.0, i)).collect();
    let feedthrough = |g: usize| -> Vec<usize> {
        let (s, v) = gets[g].0;
        let info = &files[s].info;
        if info.variables[v].causality == Causality::Output {
            info.feedthrough_inputs(v).into_iter().filter_map(|i| set_index.get(&(s, i)).copied()).collect()
        } else {
            sets.iter().enumerate().filter(|(_, x)| x.0 .0 == s).map(|(i, _)| i).collect()
        }
    };
    let vr_of = |v: VarId| info_of(v).vr;
    let graph = schedule::Graph { gets: gets.clone(), sets: sets.clone(), feedthrough: &feedthrough, name: &name_of, vr: &vr_of };
    let mut ops = schedule::build(&graph, order).map_err(|e| format!("scenario '{}': {e}", scn.name))?;
    let mut bus = Bus { values: vec![0.0; slots.n] };

    // --- instantiate and initialise
    let mut slaves: Vec<Slave<'_>> = Vec::with_capacity(files.len());
    for (spec, f) in scn.fmu.iter().zip(&files) {
        slaves.push(f.instantiate(&spec.name)?);
    }
    for &(id, x) in &params {
        let info = info_of(id);
        let s = &mut slaves[id.0];
        let r = match info.ty {
            VarType::Real => s.set_real(&[info.vr], &[x], scn.start),
            VarType::Boolean => s.set_boolean(&[info.vr], &[x as i32], scn.start),
            _ => s.set_integer(&[info.vr], &[x as i32], scn.start),
        };
        r.map_err(|e| format!("{e} (setting parameter '{}' = {x})", name_of(id)))?;
    }
    for s in slaves.iter_mut() {
        s.enter_initialization(scn.start, Some(scn.stop))?;
    }
    exchange(&mut slaves, &mut ops, &mut bus, &driven, scn.start, None)?;
    for s in slaves.iter_mut() {
        s.exit_initialization(scn.start)?;
    }

    // --- results
    let mut csv = match &opts.out {
        Some(dir) => {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            Some(CsvWriter::create(&dir.join("results.csv"), &columns)?)
        }
        None => None,
    };
    let steps = scn.steps();
    let h = scn.step;
    let mut series = Series::default();
    let metric_cols: Vec<(String, usize)> = metric_names
        .iter()
        .map(|n| {
            let id = resolve(&files, &index, n).unwrap();
            let k = record.iter().position(|r| *r == id).unwrap();
            ((*n).clone(), record_slots[k])
        })
        .collect();
    for (n, _) in &metric_cols {
        series.columns.insert(n.clone(), Vec::with_capacity(steps as usize + 1));
    }
    series.time.reserve(steps as usize + 1);
    let mut step_times: Vec<StepTimes> =
        scn.fmu.iter().map(|f| StepTimes { instance: f.name.clone(), seconds: Vec::with_capacity(steps as usize) }).collect();
    let mut progress = Progress::new(opts.progress, steps);

    let record_row = |t: f64, bus: &Bus, csv: &mut Option<CsvWriter>, series: &mut Series| -> Result<(), String> {
        if let Some(w) = csv {
            w.row(t, record_slots.iter().map(|&s| bus.values[s]))?;
        }
        series.time.push(t);
        for (n, s) in &metric_cols {
            if let Some(col) = series.columns.get_mut(n) {
                col.push(bus.values[*s]);
            }
        }
        Ok(())
    };

    // --- the step loop
    let loop_start = Instant::now();
    let mut outcome_err = None;
    let mut terminated: Option<Terminated> = None;
    let mut call_seconds = 0.0f64;
    for n in 0..=steps {
        let t = scn.start + n as f64 * h;
        let clock = if opts.profile_calls { Some(&mut call_seconds) } else { None };
        if let Err(e) = exchange(&mut slaves, &mut ops, &mut bus, &driven, t, clock) {
            outcome_err = Some(e);
            break;
        }
        if let Err(e) = record_row(t, &bus, &mut csv, &mut series) {
            outcome_err = Some(e);
            break;
        }
        if n == steps {
            break;
        }
        let mut failed = None;
        for (k, s) in slaves.iter_mut().enumerate() {
            let t0 = Instant::now();
            match s.do_step(t, h) {
                Ok(StepEnd::Completed) => {}
                Ok(StepEnd::Terminated) => {
                    if terminated.is_none() {
                        terminated = Some(Terminated { instance: s.name.clone(), time: t + h });
                    }
                }
                Err(e) => {
                    failed = Some(e);
                    break;
                }
            }
            let dt = t0.elapsed().as_secs_f64();
            step_times[k].seconds.push(dt);
            call_seconds += dt;
        }
        if let Some(e) = failed {
            outcome_err = Some(e);
            break;
        }
        if terminated.is_some() {
            // the FMU asked to end the simulation: record the last communication point and stop
            let t_end = scn.start + (n + 1) as f64 * h;
            let clock = if opts.profile_calls { Some(&mut call_seconds) } else { None };
            if let Err(e) = exchange(&mut slaves, &mut ops, &mut bus, &driven, t_end, clock).and_then(|_| record_row(t_end, &bus, &mut csv, &mut series)) {
                outcome_err = Some(e);
            }
            break;
        }
        progress.tick(n + 1);
    }
    let loop_seconds = loop_start.elapsed().as_secs_f64();
    progress.finish();
    if let Some(w) = csv.as_mut() {
        w.flush()?;
    }
    if let Some(e) = outcome_err {
        let kept = match &opts.out {
            Some(d) => format!(" ({} rows kept in {})", series.time.len(), d.join("results.csv").display()),
            None => String::new(),
        };
        return Err(format!("{e}{kept}"));
    }
    let mut warnings = Vec::new();
    for s in slaves.iter_mut() {
        if let Err(e) = s.terminate() {
            warnings.push(e);
        }
    }
    drop(slaves);
    Ok(Outcome {
        scenario: scn.name.clone(),
        steps,
        loop_seconds,
        wall_seconds: wall.elapsed().as_secs_f64(),
        sim_seconds: scn.stop - scn.start,
        step_times,
        series,
        columns,
        warnings,
        fmu_call_seconds: opts.profile_calls.then_some(call_seconds),
        terminated,
    })
}

/// Convenience for tests and tools: load a scenario and run it with results in `out`.
pub fn run_file(scenario: &Path, fmu_dir: Option<&Path>, out: &Path) -> Result<Outcome, String> {
    let scn = Scenario::load(&scenario.to_string_lossy())?;
    run(&scn, &RunOptions { fmu_dir: fmu_dir.map(Path::to_path_buf), out: Some(out.to_path_buf()), ..Default::default() })
}
