//! Running a scenario in two steps:
//!
//! - [`Plan::compile`] imports every FMU once (archive checks, model description, binary),
//!   resolves the parameters (scenario-wide, per instance, `--set`), the connections, the input
//!   signals, the recorded and the watched variables, and builds the schedule. No FMU code runs
//!   but the loaders' version checks.
//! - [`Plan::run`] instantiates, sets the parameters, initialises (the exchange at `t0`
//!   repeated until the connected values settle, in either stepping order), and
//!   steps on the grid `t_n = t0 + n h` ([`crate::grid`]). At each communication point it
//!   evaluates the input signals, runs the scheduled `fmi2Get*`/`fmi2Set*` calls, checks every
//!   Real it reads for NaN/inf, writes a row of `results.csv` and hands the watched values to
//!   the caller; then every instance does `fmi2DoStep(t_n, t_(n+1) - t_n)`.
//!
//! A failure during the loop does not lose the run: [`Outcome::error`] says what failed
//! (file, instance, call, time), the rows so far stay in `results.csv`, and the caller's
//! observers have seen every completed row. An FMU that asks to end the simulation
//! (`fmi2Discard` with `fmi2Terminated`) ends it after the step: [`Outcome::terminated`].
//!
//! Nothing in the step loop allocates, and nothing grows with the run's length: the bus, the
//! batch buffers and the per-instance step-time histograms are sized before the first step.

use std::collections::{BTreeMap, HashMap};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use crate::grid::Grid;
use crate::import::{Causality, FmuFile, Slave, StepEnd, VarType, Variability};
pub use crate::results::Column;
use crate::results::CsvWriter;
use crate::scenario::{split_name, Order, Scenario, Value};
use crate::schedule::{self, Dir, Op, VarId};
use crate::signals::{Draws, Source};
use crate::timing::Histogram;
use crate::Error;

/// How to run (from the command line).
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Folder of the FMU files (overrides the scenario's).
    pub fmu_dir: Option<PathBuf>,
    /// Write `results.csv` here (none: nothing is written).
    pub out: Option<PathBuf>,
    pub order: Option<Order>,
    pub seed: Option<u64>,
    /// Extra parameter settings after the scenario's: `instance.variable = value`, or a bare
    /// `variable = value` for every instance that has that parameter.
    pub set: Vec<(String, Value)>,
    /// Replace the FMU file of an instance: (instance, path).
    pub replace: Vec<(String, PathBuf)>,
    /// Draw a progress bar (the caller decides whether stderr is a terminal).
    pub progress: bool,
    /// Record only the watched variables (for benchmarks and sweeps).
    pub minimal_record: bool,
    /// Time every FMU call (get, set, doStep) to separate the master's own time (benchmarks).
    pub profile_calls: bool,
    /// Overrides the scenario's stop time (s).
    pub stop: Option<f64>,
    /// Which FMUs run in a process of their own, started how, watched how long per call.
    pub hosting: crate::import::remote::Hosting,
}

/// A variable the caller wants each row of; `required = false` gives NaN when it is missing.
#[derive(Clone, Debug, PartialEq)]
pub struct Watch {
    pub name: String,
    pub required: bool,
}

impl Watch {
    pub fn required(name: &str) -> Watch {
        Watch { name: name.to_string(), required: true }
    }
    pub fn optional(name: &str) -> Watch {
        Watch { name: name.to_string(), required: false }
    }
}

/// Per-instance wall time per communication step: of `fmi2DoStep`, and of every FMI call of the
/// step (the gets and sets of its communication point and the `fmi2DoStep`: a feedthrough
/// controller computes its command when its outputs are read).
#[derive(Clone, Debug)]
pub struct StepTimes {
    pub instance: String,
    pub seconds: Histogram,
    pub calls: Histogram,
}

/// Which instance ended the run early, and at which communication point (s).
#[derive(Clone, Debug, PartialEq)]
pub struct Terminated {
    pub instance: String,
    pub time: f64,
}

/// What a run hands back (also when it failed part-way: see `error`).
#[derive(Debug)]
pub struct Outcome {
    pub scenario: String,
    /// Communication steps completed.
    pub steps: u64,
    /// Rows recorded (communication points, `t0` included).
    pub rows: u64,
    /// Wall time of the step loop (s).
    pub loop_seconds: f64,
    /// Wall time of the whole run including import and initialisation (s).
    pub wall_seconds: f64,
    /// Simulated time (s) up to the last recorded row.
    pub sim_seconds: f64,
    pub step_times: Vec<StepTimes>,
    pub columns: Vec<String>,
    pub warnings: Vec<String>,
    /// With `profile_calls`: wall time spent inside FMU calls during the step loop (s).
    pub fmu_call_seconds: Option<f64>,
    /// Values got or set per communication point (every connection, input and recorded output).
    pub exchanged: u64,
    /// An FMU ended the simulation before the stop time.
    pub terminated: Option<Terminated>,
    /// The run stopped here: file, instance, call, time, and the rows kept.
    pub error: Option<Error>,
}

/// Every exchanged value, one f64 slot each (Integer and Boolean values are exact in an f64).
struct Bus {
    values: Vec<f64>,
}

/// A variable that is read: its bus slot and type.
#[derive(Clone, Copy)]
struct Get {
    var: VarId,
    slot: usize,
    ty: VarType,
}

/// An input that is set: from which bus slot, and which get feeds it (a connection) if any.
#[derive(Clone, Copy)]
struct Set {
    var: VarId,
    slot: usize,
    ty: VarType,
    from: Option<usize>,
}

/// Bus slots of the variables that are read.
#[derive(Default)]
struct Slots {
    of: HashMap<VarId, usize>,
    gets: Vec<Get>,
    n: usize,
}

impl Slots {
    /// The slot of a variable that is read (added as a get the first time); returns
    /// (slot, get index).
    fn get(&mut self, var: VarId, ty: VarType) -> (usize, usize) {
        if let Some(&s) = self.of.get(&var) {
            let gi = self.gets.iter().position(|g| g.var == var).unwrap_or(0);
            return (s, gi);
        }
        let slot = self.fresh();
        self.of.insert(var, slot);
        self.gets.push(Get { var, slot, ty });
        (slot, self.gets.len() - 1)
    }

    /// A slot written by the master (a signal).
    fn fresh(&mut self) -> usize {
        self.n += 1;
        self.n - 1
    }
}

/// One set driven by signals: (bus slot, parts to add).
pub(crate) struct Driven {
    pub(crate) var: VarId,
    slot: usize,
    pub(crate) parts: Vec<Source>,
}

/// A parameter to set before initialisation.
pub(crate) struct ParameterSet {
    pub(crate) var: VarId,
    pub(crate) value: f64,
}

fn value_of(full: &str, v: &Value, ty: VarType) -> Result<f64, String> {
    match (ty, v) {
        (VarType::Real, Value::Bool(_)) => Err(format!("{full} is a Real variable; {v} does not fit (give a number)")),
        (VarType::Real, _) => {
            let x = v.as_f64();
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("{full} = {x} is not finite"))
            }
        }
        (VarType::Integer | VarType::Enumeration, Value::Int(i)) => {
            i32::try_from(*i).map(f64::from).map_err(|_| format!("{full} = {i} does not fit an Integer"))
        }
        (VarType::Boolean, Value::Bool(b)) => Ok(*b as i32 as f64),
        (VarType::Boolean, Value::Int(i @ (0 | 1))) => Ok(*i as f64),
        (ty, v) => Err(format!("{full} is {} variable; {v} does not fit", crate::suggest::a(ty.name()))),
    }
}

/// Run the batched calls of one communication point; with `spent`, the wall time of each
/// instance's calls is added to its entry (one clock read per call).
fn exchange(
    slaves: &mut [Slave<'_>],
    ops: &[Op],
    bus: &mut Bus,
    driven: &[Driven],
    t: f64,
    mut clock: Option<&mut f64>,
    mut spent: Option<&mut [f64]>,
) -> Result<(), Error> {
    for d in driven {
        bus.values[d.slot] = d.parts.iter().map(|p| p.value(t)).sum();
    }
    let mut mark = spent.as_ref().map(|_| Instant::now());
    for op in ops {
        call(&mut slaves[op.slave], op, bus, t, &mut clock)?;
        if let (Some(s), Some(m)) = (spent.as_deref_mut(), mark.as_mut()) {
            let now = Instant::now();
            s[op.slave] += (now - *m).as_secs_f64();
            *m = now;
        }
    }
    Ok(())
}

/// One batched `fmi2Get*` or `fmi2Set*` call of `op` (in chunks of 64 values), checking every
/// Real it reads for NaN/inf.
fn call(slave: &mut Slave<'_>, op: &Op, bus: &mut Bus, t: f64, clock: &mut Option<&mut f64>) -> Result<(), Error> {
    let n = op.vrs.len();
    match (op.dir, op.ty) {
        (Dir::Get, VarType::Real) => {
            let mut scratch = [0.0f64; 64];
            let mut done = 0;
            while done < n {
                let m = (n - done).min(64);
                timed(clock, || slave.get_real(&op.vrs[done..done + m], &mut scratch[..m], t))?;
                for k in 0..m {
                    let x = scratch[k];
                    if !x.is_finite() {
                        return Err(Error::Call {
                            file: slave.file.shown.clone(),
                            instance: slave.name.clone(),
                            call: format!("output '{}' is {x}", slave.file.info.variables[op.vars[done + k].1].name),
                            status: None,
                            time: Some(t),
                            detail: String::new(),
                        });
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
                timed(clock, || slave.set_real(&op.vrs[done..done + m], &scratch[..m], t))?;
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
                            timed(clock, || slave.get_boolean(vrs, &mut scratch[..m], t))?;
                        } else {
                            timed(clock, || slave.get_integer(vrs, &mut scratch[..m], t))?;
                        }
                        for k in 0..m {
                            bus.values[op.slots[done + k]] = if ty == VarType::Boolean { (scratch[k] != 0) as i32 as f64 } else { scratch[k] as f64 };
                        }
                    }
                    Dir::Set => {
                        for k in 0..m {
                            scratch[k] = bus.values[op.slots[done + k]].round() as i32;
                        }
                        if ty == VarType::Boolean {
                            timed(clock, || slave.set_boolean(vrs, &scratch[..m], t))?;
                        } else {
                            timed(clock, || slave.set_integer(vrs, &scratch[..m], t))?;
                        }
                    }
                }
                done += m;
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

/// A connection: (output, input).
type Link = (VarId, VarId);

/// The run's stop time and its number of steps: finite, after the start, a whole number of
/// steps from it.
fn time_grid(scn: &Scenario, opts: &RunOptions) -> Result<(f64, u64), Error> {
    let stop = opts.stop.unwrap_or(scn.stop);
    if !(stop.is_finite() && stop > scn.start) {
        return Err(format!(
            "stop time {stop} s (the scenario's `stop` or --stop) must be finite and after the start {} s: a run of no steps has nothing to simulate",
            scn.start
        )
        .into());
    }
    let steps_f = ((stop - scn.start) / scn.step).round();
    if !(steps_f <= crate::scenario::MAX_STEPS) || (scn.start + steps_f * scn.step - stop).abs() > 1e-6 * scn.step + 8.0 * f64::EPSILON * stop.abs() {
        return Err(format!("stop time {stop} s is not a whole number of steps of {} s from {} s (or too many of them)", scn.step, scn.start).into());
    }
    Ok((stop, steps_f as u64))
}

/// Import every FMU file once (an instance's `--replace` first); the instances and the file
/// each runs.
fn import_files(scn: &Scenario, opts: &RunOptions) -> Result<(Vec<FmuFile>, Vec<InstanceOf>), Error> {
    let paths: Vec<PathBuf> = scn
        .fmu
        .iter()
        .map(|spec| opts.replace.iter().find(|(i, _)| *i == spec.name).map(|(_, p)| p.clone()).unwrap_or_else(|| scn.fmu_path(spec, opts.fmu_dir.as_deref())))
        .collect();
    let mut unique: Vec<PathBuf> = Vec::new();
    for p in &paths {
        if !unique.contains(p) {
            unique.push(p.clone());
        }
    }
    let files: Vec<FmuFile> = unique
        .iter()
        .map(|p| {
            let shown = scn.shown_path(p);
            // an instance's own choice; two instances of one file that disagree isolate it
            let choices = scn.fmu.iter().zip(&paths).filter(|(_, q)| *q == p).filter_map(|(spec, _)| spec.isolate);
            let choice = choices.fold(None, |a: Option<bool>, c| Some(a.unwrap_or(false) || c));
            let mut f = FmuFile::open_hosted(p, |info| opts.hosting.hosted(choice, info, scn.call_timeout)).map_err(|e| e.shown_as(p, &shown))?;
            f.shown = shown;
            Ok(f)
        })
        .collect::<Result<_, Error>>()?;
    let instances =
        scn.fmu.iter().zip(&paths).map(|(spec, p)| InstanceOf { name: spec.name.clone(), file: unique.iter().position(|u| u == p).unwrap_or(0) }).collect();
    Ok((files, instances))
}

/// The imported instances as [`Plan::compile`] wires them: names to variables, and each part of
/// the plan from the scenario.
struct Wiring<'a> {
    files: &'a [FmuFile],
    instances: &'a [InstanceOf],
    index: HashMap<&'a str, usize>,
}

impl<'a> Wiring<'a> {
    fn new(files: &'a [FmuFile], instances: &'a [InstanceOf]) -> Wiring<'a> {
        let index = instances.iter().enumerate().map(|(i, f)| (f.name.as_str(), i)).collect();
        Wiring { files, instances, index }
    }

    fn file(&self, instance: usize) -> &'a FmuFile {
        &self.files[self.instances[instance].file]
    }

    fn info(&self, v: VarId) -> &'a crate::import::VarInfo {
        &self.file(v.0).info.variables[v.1]
    }

    fn name_of(&self, v: VarId) -> String {
        format!("{}.{}", self.instances[v.0].name, self.info(v).name)
    }

    /// `instance.variable` to its id, or an error naming what does not exist (with a hint).
    fn resolve(&self, full: &str) -> Result<VarId, String> {
        let (inst, var) = split_name(full)?;
        let &s =
            self.index.get(inst).ok_or_else(|| format!("'{full}': no instance named '{inst}'{}", crate::suggest::hint(inst, self.index.keys().copied())))?;
        let f = self.file(s);
        let v = f.info.index(var).ok_or_else(|| {
            format!(
                "'{full}': FMU {} ({}) has no variable '{var}'{}",
                f.info.identifier,
                f.shown.display(),
                crate::suggest::closest(var, f.info.variables.iter().map(|v| v.name.as_str())).map(|c| format!("; did you mean '{c}'?")).unwrap_or_default()
            )
        })?;
        Ok((s, v))
    }

    fn is_parameter(&self, id: VarId) -> bool {
        self.info(id).causality == Causality::Parameter && self.info(id).variability != Variability::Constant
    }

    /// `name` on every instance that has a parameter of that name (a scenario-wide setting).
    fn everywhere(&self, name: &str, v: &Value, origin: &str, out: &mut Vec<(String, Value)>) -> Result<(), String> {
        let before = out.len();
        for inst in self.instances {
            if self.files[inst.file].info.variable(name).is_some_and(|x| x.causality == Causality::Parameter) {
                out.push((format!("{}.{name}", inst.name), v.clone()));
            }
        }
        if out.len() > before {
            Ok(())
        } else {
            Err(format!("{origin} '{name}': no instance has a parameter of that name"))
        }
    }

    /// The values to set, in order (the last wins): scenario-wide, per instance, the run's
    /// seed, then `--set`.
    fn assignments(&self, scn: &Scenario, opts: &RunOptions) -> Result<Vec<(String, Value)>, Error> {
        let mut out: Vec<(String, Value)> = Vec::new();
        for (k, v) in &scn.parameters {
            self.everywhere(k, v, "[parameters]", &mut out)?;
        }
        for spec in &scn.fmu {
            // set where the instance's FMU has them (an instance whose FMU was swapped keeps
            // the parameters the two FMUs share), then its own
            for (k, v) in spec.parameters_if_present.iter().filter(|(k, _)| self.has_settable(&spec.name, k)) {
                out.push((format!("{}.{k}", spec.name), v.clone()));
            }
            for (k, v) in &spec.parameters {
                out.push((format!("{}.{k}", spec.name), v.clone()));
            }
        }
        if let Some(seed) = opts.seed {
            // the run's seed also seeds every FMU that has an Integer parameter named `seed`
            for inst in self.instances {
                if self.files[inst.file].info.variable("seed").is_some_and(|v| v.causality == Causality::Parameter && v.ty == VarType::Integer) {
                    let s = i64::try_from(seed % (i32::MAX as u64)).unwrap_or(0);
                    out.push((format!("{}.seed", inst.name), Value::Int(s)));
                }
            }
        }
        for (k, v) in &opts.set {
            if k.contains('.') {
                out.push((k.clone(), v.clone()));
            } else {
                self.everywhere(k, v, "--set", &mut out)?;
            }
        }
        Ok(out)
    }

    /// Does `instance`'s FMU have a parameter or an input named `name`?
    fn has_settable(&self, instance: &str, name: &str) -> bool {
        let file = self.instances.iter().find(|i| i.name == instance).map(|i| &self.files[i.file]);
        file.is_some_and(|f| f.info.variable(name).is_some_and(|x| x.causality == Causality::Parameter || x.causality == Causality::Input))
    }

    /// `parameters_if_present` the instance's FMU does not have (not set).
    fn skipped_parameters(&self, scn: &Scenario) -> Vec<String> {
        let mut skipped = Vec::new();
        for spec in &scn.fmu {
            skipped.extend(spec.parameters_if_present.keys().filter(|k| !self.has_settable(&spec.name, k)).map(|k| format!("{}.{k}", spec.name)));
        }
        skipped
    }

    /// The assignments checked against the declarations (causality, variability, type, range),
    /// one per variable, in the order of their last assignment.
    fn parameters(&self, assignments: &[(String, Value)]) -> Result<Vec<ParameterSet>, Error> {
        let mut parameters: Vec<ParameterSet> = Vec::new();
        for (full, v) in assignments {
            let id = self.resolve(full)?;
            let vi = self.info(id);
            if !matches!(vi.causality, Causality::Parameter | Causality::Input) {
                return Err(
                    format!("'{full}' is {} variable; only parameters and inputs can be set before the run", crate::suggest::a(vi.causality.as_str())).into()
                );
            }
            if vi.variability == Variability::Constant {
                return Err(format!("'{full}' is a constant and cannot be set").into());
            }
            if vi.ty == VarType::String {
                return Err(format!("'{full}' is a String variable; this master does not set strings").into());
            }
            let x = value_of(full, v, vi.ty)?;
            if vi.min.is_some_and(|lo| x < lo) || vi.max.is_some_and(|hi| x > hi) {
                return Err(format!(
                    "'{full}' = {v} is outside its declared range [{}, {}]",
                    vi.min.map_or("-inf".into(), |m| m.to_string()),
                    vi.max.map_or("inf".into(), |m| m.to_string())
                )
                .into());
            }
            parameters.retain(|p| p.var != id);
            parameters.push(ParameterSet { var: id, value: x });
        }
        Ok(parameters)
    }

    /// Every parameter of every instance with the value it will run with: the one set, else
    /// its start value.
    fn parameter_values(&self, parameters: &[ParameterSet]) -> BTreeMap<String, f64> {
        let mut values = BTreeMap::new();
        for (s, inst) in self.instances.iter().enumerate() {
            for (v, vi) in self.files[inst.file].info.variables.iter().enumerate() {
                if !(self.is_parameter((s, v)) && vi.ty != VarType::String) {
                    continue;
                }
                let start = vi.start.as_deref().and_then(|x| {
                    if vi.ty == VarType::Boolean {
                        Some(f64::from(u8::from(x == "true" || x == "1")))
                    } else {
                        x.trim().parse().ok()
                    }
                });
                if let Some(x) = parameters.iter().find(|p| p.var == (s, v)).map(|p| p.value).or(start) {
                    values.insert(self.name_of((s, v)), x);
                }
            }
        }
        values
    }

    /// The connections, checked (an output to an input, same type, same unit, no strings): the
    /// sets they make and the links (output, input).
    fn connections(&self, scn: &Scenario, slots: &mut Slots) -> Result<(Vec<Set>, Vec<Link>), Error> {
        let (mut sets, mut links) = (Vec::new(), Vec::new());
        for (from_name, to_name) in scn.connections()? {
            let (from, to) = (self.resolve(&from_name)?, self.resolve(&to_name)?);
            links.push((from, to));
            let (fi, ti) = (self.info(from), self.info(to));
            let what = |problem: String| -> Error { format!("connection {from_name} -> {to_name}: {problem}").into() };
            if fi.causality != Causality::Output {
                return Err(what(format!("'{from_name}' is {}, not an output", crate::suggest::a(fi.causality.as_str()))));
            }
            if ti.causality != Causality::Input {
                return Err(what(format!("'{to_name}' is {}, not an input", crate::suggest::a(ti.causality.as_str()))));
            }
            if fi.ty != ti.ty {
                return Err(what(format!("type mismatch ({} -> {})", fi.ty.name(), ti.ty.name())));
            }
            if fi.ty == VarType::String {
                return Err(what("String connections are not supported".into()));
            }
            if let (Some(uf), Some(ut)) = (&fi.unit, &ti.unit) {
                if uf != ut {
                    return Err(what(format!("unit mismatch ({uf} -> {ut})")));
                }
            }
            let (slot, gi) = slots.get(from, fi.ty);
            sets.push(Set { var: to, slot, ty: ti.ty, from: Some(gi) });
        }
        Ok((sets, links))
    }

    /// The `[[input]]` signals: the inputs they drive (each a fresh slot and a set).
    fn signals(&self, scn: &Scenario, seed: u64, slots: &mut Slots, sets: &mut Vec<Set>) -> Result<Vec<Driven>, Error> {
        let mut draws = Draws::new(seed);
        let mut driven = Vec::new();
        for i in &scn.input {
            let to = self.resolve(&i.to)?;
            let ti = self.info(to);
            if ti.causality != Causality::Input {
                return Err(format!(
                    "[[input]] '{}' is {}, not an input (set parameters under [fmu.parameters])",
                    i.to,
                    crate::suggest::a(ti.causality.as_str())
                )
                .into());
            }
            if ti.ty == VarType::String {
                return Err(format!("[[input]] '{}': String inputs are not supported", i.to).into());
            }
            let spec = i.signal()?;
            let parts: Vec<Source> = spec
                .parts()
                .iter()
                .map(|s| Source::build(s, &scn.base_dir, &mut draws))
                .collect::<Result<_, _>>()
                .map_err(|e| format!("[[input]] '{}': {e}", i.to))?;
            let slot = slots.fresh();
            driven.push(Driven { var: to, slot, parts });
            sets.push(Set { var: to, slot, ty: ti.ty, from: None });
        }
        Ok(driven)
    }

    /// The recorded variables (the scenario's list, default every output; each once, where it
    /// first appears) and the String outputs left out.
    fn recorded(&self, scn: &Scenario, opts: &RunOptions) -> Result<(Vec<VarId>, Vec<String>), Error> {
        let (mut record, mut skipped_strings) = (Vec::new(), Vec::new());
        let mut all_outputs = |s: usize, record: &mut Vec<VarId>| {
            for (v, vi) in self.file(s).info.variables.iter().enumerate().filter(|(_, vi)| vi.causality == Causality::Output) {
                if vi.ty == VarType::String {
                    skipped_strings.push(self.name_of((s, v)));
                } else {
                    record.push((s, v));
                }
            }
        };
        if opts.minimal_record {
            return Ok((record, skipped_strings));
        }
        if scn.record.is_empty() {
            for s in 0..self.instances.len() {
                all_outputs(s, &mut record);
            }
        } else {
            for r in &scn.record {
                if let Some(inst) = r.strip_suffix(".*") {
                    let &s = self.index.get(inst).ok_or_else(|| format!("record '{r}': no instance named '{inst}'"))?;
                    all_outputs(s, &mut record);
                } else {
                    let id = self.resolve(r)?;
                    if self.info(id).ty == VarType::String {
                        return Err(format!("record '{}': String variables cannot be recorded (results.csv holds numbers)", self.name_of(id)).into());
                    }
                    record.push(id);
                }
            }
        }
        let mut seen = std::collections::HashSet::new();
        record.retain(|id| seen.insert(*id));
        Ok((record, skipped_strings))
    }

    /// The bus slot a recorded or watched variable is read from: an input set from the bus is
    /// read from its slot; another variable is read (a get).
    fn slot_of(&self, id: VarId, sets: &[Set], slots: &mut Slots) -> usize {
        match sets.iter().find(|s| s.var == id) {
            Some(set) => set.slot,
            None => slots.get(id, self.info(id).ty).0,
        }
    }

    /// The slots of the watched variables (`None`: optional and not in the FMUs).
    fn watched(&self, watch: &[Watch], sets: &[Set], slots: &mut Slots) -> Result<Vec<Option<usize>>, Error> {
        let mut watched = Vec::with_capacity(watch.len());
        for w in watch {
            match self.resolve(&w.name) {
                Ok(id) if self.info(id).ty != VarType::String => watched.push(Some(self.slot_of(id, sets, slots))),
                Ok(_) => return Err(format!("'{}' is a String variable and cannot be watched", w.name).into()),
                Err(_) if !w.required => watched.push(None),
                Err(e) => return Err(format!("metrics: {e}").into()),
            }
        }
        Ok(watched)
    }

    fn columns(&self, record: &[VarId], sets: &[Set], slots: &mut Slots) -> Vec<Column> {
        record
            .iter()
            .map(|&id| {
                let vi = self.info(id);
                Column { name: self.name_of(id), unit: vi.unit.clone(), description: vi.description.clone(), slot: self.slot_of(id, sets, slots) }
            })
            .collect()
    }

    /// The order of the gets and sets of a communication point ([`schedule::build`]).
    fn schedule(&self, slots: &Slots, sets: &[Set], order: Order) -> Result<Vec<Op>, String> {
        let gets: Vec<(VarId, usize, VarType)> = slots.gets.iter().map(|g| (g.var, g.slot, g.ty)).collect();
        let set_tuples: Vec<(VarId, usize, VarType, Option<usize>)> = sets.iter().map(|s| (s.var, s.slot, s.ty, s.from)).collect();
        let set_index: HashMap<VarId, usize> = sets.iter().enumerate().map(|(i, s)| (s.var, i)).collect();
        let feedthrough = |g: usize| -> Vec<usize> {
            let (s, v) = slots.gets[g].var;
            let fi = &self.file(s).info;
            if fi.variables[v].causality == Causality::Output {
                fi.feedthrough_inputs(v).into_iter().filter_map(|i| set_index.get(&(s, i)).copied()).collect()
            } else {
                sets.iter().enumerate().filter(|(_, x)| x.var.0 == s).map(|(i, _)| i).collect()
            }
        };
        let name_of = |v: VarId| self.name_of(v);
        let vr_of = |v: VarId| self.info(v).vr;
        let graph = schedule::Graph { gets, sets: set_tuples, feedthrough: &feedthrough, name: &name_of, vr: &vr_of };
        schedule::build(&graph, order)
    }
}

/// An instance of the plan: its name and which file it runs.
pub(crate) struct InstanceOf {
    pub(crate) name: String,
    pub(crate) file: usize,
}

/// A compiled scenario, ready to run (any number of times).
pub struct Plan {
    pub scenario: String,
    pub(crate) files: Vec<FmuFile>,
    pub(crate) instances: Vec<InstanceOf>,
    /// The parameters and inputs set before initialisation, in the order they are set.
    pub(crate) parameters: Vec<ParameterSet>,
    /// The connections (output, input).
    pub(crate) links: Vec<(VarId, VarId)>,
    /// Every parameter of every instance with the value it will run with (`instance.name`).
    parameter_values: BTreeMap<String, f64>,
    ops: Vec<Op>,
    pub(crate) driven: Vec<Driven>,
    bus_len: usize,
    pub columns: Vec<Column>,
    /// Bus slot of each watched variable (None: optional and not in the FMUs).
    watched: Vec<Option<usize>>,
    /// String outputs that are not recorded (the CSV holds numbers).
    pub skipped_strings: Vec<String>,
    /// `parameters_if_present` the instance's FMU does not have (not set).
    pub skipped_parameters: Vec<String>,
    pub(crate) start: f64,
    pub(crate) stop: f64,
    pub(crate) step: f64,
    steps: u64,
    /// The scenario's notes, reported with the run's warnings.
    notes: Vec<String>,
}

impl Plan {
    /// Import, resolve and schedule `scn` (module docs). `watch` are the variables the caller's
    /// observer gets each row of, in that order.
    pub fn compile(scn: &Scenario, opts: &RunOptions, watch: &[Watch]) -> Result<Plan, Error> {
        let order = opts.order.unwrap_or(scn.order);
        let seed = opts.seed.unwrap_or(scn.seed);
        let (stop, steps) = time_grid(scn, opts)?;
        let (files, instances) = import_files(scn, opts)?;
        let w = Wiring::new(&files, &instances);
        let parameters = w.parameters(&w.assignments(scn, opts)?)?;
        let parameter_values = w.parameter_values(&parameters);
        let mut slots = Slots::default();
        let (mut sets, links) = w.connections(scn, &mut slots)?;
        let driven = w.signals(scn, seed, &mut slots, &mut sets)?;
        let (record, skipped_strings) = w.recorded(scn, opts)?;
        let watched = w.watched(watch, &sets, &mut slots)?;
        let columns = w.columns(&record, &sets, &mut slots);
        let ops = w.schedule(&slots, &sets, order).map_err(|e| format!("scenario '{}': {e}", scn.name))?;
        let skipped_parameters = w.skipped_parameters(scn);
        Ok(Plan {
            scenario: scn.name.clone(),
            files,
            instances,
            parameters,
            links,
            parameter_values,
            ops,
            driven,
            bus_len: slots.n,
            columns,
            watched,
            skipped_strings,
            skipped_parameters,
            start: scn.start,
            stop,
            step: scn.step,
            steps,
            notes: scn.notes.clone(),
        })
    }

    /// Does watched variable `i` exist in the FMUs (an optional one may not)?
    pub fn resolves(&self, i: usize) -> bool {
        self.watched.get(i).is_some_and(|s| s.is_some())
    }

    /// The value a parameter runs with (`instance.name`): set by the scenario or its start.
    pub fn parameter(&self, full: &str) -> Option<f64> {
        self.parameter_values.get(full).copied()
    }

    /// Every parameter with the value it runs with.
    pub fn parameters(&self) -> &BTreeMap<String, f64> {
        &self.parameter_values
    }

    /// The FMU files of the run: (path, model identifier, GUID).
    pub fn fmus(&self) -> Vec<(PathBuf, String, String)> {
        self.files.iter().map(|f| (f.shown.clone(), f.info.identifier.clone(), f.info.guid.clone())).collect()
    }

    /// Communication steps from start to stop.
    /// Does the instance run in a process of its own?
    pub fn isolated(&self, instance: &str) -> bool {
        self.instances.iter().find(|i| i.name == instance).is_some_and(|i| self.files[i.file].isolated())
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }

    pub fn step(&self) -> f64 {
        self.step
    }

    /// Initialisation mode: repeat the exchange until every value that is set is the same as in
    /// the pass before, bit for bit, so that the initial values are consistent whatever the
    /// stepping order (a Jacobi pass alone would hand the motors a command computed before the
    /// controller saw the plant's state). An acyclic graph of `n` instances settles within `n`
    /// passes, the last of them a check; a graph that still moves after `n + 1` passes is an
    /// error naming the value that moved.
    fn settle_initial_values(&self, slaves: &mut [Slave<'_>], bus: &mut Bus) -> Result<(), Error> {
        let passes = self.instances.len() + 1;
        // the values that are set: recorded outputs nothing reads (a solve time) may move
        let set: Vec<usize> = self.ops.iter().filter(|op| op.dir == Dir::Set).flat_map(|op| op.slots.iter().copied()).collect();
        let mut before = bus.values.clone();
        for pass in 0..=passes {
            exchange(slaves, &self.ops, bus, &self.driven, self.start, None, None)?;
            let moved = set.iter().copied().find(|&k| bus.values[k].to_bits() != before[k].to_bits());
            match moved {
                None if pass > 0 => return Ok(()),
                Some(slot) if pass == passes => {
                    let what = self.slot_name(slot).unwrap_or_else(|| format!("bus slot {slot}"));
                    return Err(format!(
                        "initialisation: the connected values did not settle in {passes} exchanges ('{what}' went from {} to {}): the connections form a loop through direct feedthrough in initialisation mode",
                        before[slot], bus.values[slot]
                    )
                    .into());
                }
                _ => before.copy_from_slice(&bus.values),
            }
        }
        Ok(())
    }

    /// The variable a get writes into bus slot `slot`, as `instance.variable`.
    fn slot_name(&self, slot: usize) -> Option<String> {
        self.ops.iter().filter(|op| op.dir == Dir::Get).find_map(|op| {
            let k = op.slots.iter().position(|&s| s == slot)?;
            let (inst, var) = op.vars[k];
            Some(format!("{}.{}", self.instances[inst].name, self.files[self.instances[inst].file].info.variables[var].name))
        })
    }

    /// Instantiate every instance, set the parameters and initialise (the settled exchange).
    fn start_instances(&self, bus: &mut Bus) -> Result<Vec<Slave<'_>>, Error> {
        let info = |v: VarId| &self.files[self.instances[v.0].file].info.variables[v.1];
        let name_of = |v: VarId| format!("{}.{}", self.instances[v.0].name, info(v).name);
        let mut slaves: Vec<Slave<'_>> = Vec::with_capacity(self.instances.len());
        for inst in &self.instances {
            slaves.push(self.files[inst.file].instantiate(&inst.name)?);
        }
        for p in &self.parameters {
            let vi = info(p.var);
            let s = &mut slaves[p.var.0];
            let r = match vi.ty {
                VarType::Real => s.set_real(&[vi.vr], &[p.value], self.start),
                VarType::Boolean => s.set_boolean(&[vi.vr], &[p.value as i32], self.start),
                _ => s.set_integer(&[vi.vr], &[p.value as i32], self.start),
            };
            r.map_err(|e| format!("{e} (setting parameter '{}' = {})", name_of(p.var), p.value))?;
        }
        for s in slaves.iter_mut() {
            s.enter_initialization(self.start, Some(self.stop))?;
        }
        self.settle_initial_values(&mut slaves, bus)?;
        for s in slaves.iter_mut() {
            s.exit_initialization(self.start)?;
        }
        Ok(slaves)
    }

    /// An outcome of no steps for a run that failed before its first row.
    fn failed_start(&self, error: Error, csv: Option<&CsvWriter>, wall: Instant) -> Outcome {
        let error = match csv {
            Some(w) => Error::Kept { error: Box::new(error), rows: 0, results: w.path().to_path_buf() },
            None => error,
        };
        Outcome {
            scenario: self.scenario.clone(),
            steps: 0,
            rows: 0,
            loop_seconds: 0.0,
            wall_seconds: wall.elapsed().as_secs_f64(),
            sim_seconds: 0.0,
            step_times: Vec::new(),
            columns: self.columns.iter().map(|c| c.name.clone()).collect(),
            warnings: self.notes.clone(),
            fmu_call_seconds: None,
            exchanged: 0,
            terminated: None,
            error: Some(error),
        }
    }

    /// Run the plan; `observe(t, watched)` sees every recorded row. `Err` only when the output
    /// folder cannot be written; a failure of an FMU (at instantiation, initialisation or in
    /// the step loop) is [`Outcome::error`], with the rows before it kept.
    pub fn run(&self, opts: &RunOptions, observe: &mut dyn FnMut(f64, &[f64])) -> Result<Outcome, Error> {
        let wall = Instant::now();
        let grid = Grid::new(self.start, self.step);
        let mut bus = Bus { values: vec![0.0; self.bus_len] };
        let mut watched = vec![f64::NAN; self.watched.len()];

        // --- results (the file exists, with its header, whatever happens next)
        let mut csv = match &opts.out {
            Some(dir) => {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                Some(CsvWriter::create(&dir.join("results.csv"), &self.columns)?)
            }
            None => None,
        };

        // --- instantiate and initialise
        let mut slaves = match self.start_instances(&mut bus) {
            Ok(s) => s,
            Err(e) => {
                if let Some(w) = csv.as_mut() {
                    w.flush()?;
                }
                return Ok(self.failed_start(e, csv.as_ref(), wall));
            }
        };

        let mut step_times: Vec<StepTimes> =
            self.instances.iter().map(|f| StepTimes { instance: f.name.clone(), seconds: Histogram::default(), calls: Histogram::default() }).collect();
        let mut spent = vec![0.0f64; self.instances.len()];
        let mut progress = Progress::new(opts.progress, self.steps);
        let mut rows = 0u64;
        let mut record_row = |t: f64, bus: &Bus, csv: &mut Option<CsvWriter>| -> Result<(), Error> {
            if let Some(w) = csv {
                w.row(t, self.columns.iter().map(|c| bus.values[c.slot]))?;
            }
            for (w, slot) in watched.iter_mut().zip(&self.watched) {
                *w = slot.map_or(f64::NAN, |s| bus.values[s]);
            }
            observe(t, &watched);
            rows += 1;
            Ok(())
        };

        // --- the step loop
        let loop_start = Instant::now();
        let mut error = None;
        let mut terminated: Option<Terminated> = None;
        let mut call_seconds = 0.0f64;
        let mut last_t = self.start;
        let mut completed = 0u64;
        for n in 0..=self.steps {
            let (t, h) = (grid.time(n), grid.step(n));
            let clock = if opts.profile_calls { Some(&mut call_seconds) } else { None };
            spent.fill(0.0);
            if let Err(e) = exchange(&mut slaves, &self.ops, &mut bus, &self.driven, t, clock, Some(&mut spent)).and_then(|_| record_row(t, &bus, &mut csv)) {
                error = Some(e);
                break;
            }
            last_t = t;
            if n == self.steps || terminated.is_some() {
                break;
            }
            let times = StepClocks { step_times: &mut step_times, spent: &spent, call_seconds: &mut call_seconds };
            if let Err(e) = step_all(&mut slaves, (t, h, grid.time(n + 1)), times, &mut terminated) {
                error = Some(e);
                break;
            }
            completed += 1;
            progress.tick(n + 1);
        }
        let loop_seconds = loop_start.elapsed().as_secs_f64();
        progress.finish();
        let error = kept(error, csv.as_mut());
        let mut warnings = self.notes.clone();
        if error.is_none() {
            for s in slaves.iter_mut() {
                if let Err(e) = s.terminate() {
                    warnings.push(e.to_string());
                }
            }
        }
        drop(slaves);
        Ok(Outcome {
            scenario: self.scenario.clone(),
            steps: completed,
            rows,
            loop_seconds,
            wall_seconds: wall.elapsed().as_secs_f64(),
            sim_seconds: last_t - self.start,
            step_times,
            columns: self.columns.iter().map(|c| c.name.clone()).collect(),
            warnings,
            fmu_call_seconds: opts.profile_calls.then_some(call_seconds),
            exchanged: self.ops.iter().map(|o| o.vrs.len() as u64).sum(),
            terminated,
            error,
        })
    }
}

/// Where the step loop counts time: per instance, and in FMU calls altogether.
struct StepClocks<'a> {
    step_times: &'a mut [StepTimes],
    /// Time in each instance's calls of the communication point before the step.
    spent: &'a [f64],
    call_seconds: &'a mut f64,
}

/// One communication step of every instance from `t` by `h` (ending at `next`): isolated
/// instances step in parallel, every step begun, then each finished (for an isolated one its
/// time is the wait for its answer). The first to terminate is noted; an error ends the step.
fn step_all(slaves: &mut [Slave], (t, h, next): (f64, f64, f64), clocks: StepClocks<'_>, terminated: &mut Option<Terminated>) -> Result<(), Error> {
    for s in slaves.iter_mut() {
        s.start_step(t, h);
    }
    for (k, s) in slaves.iter_mut().enumerate() {
        let t0 = Instant::now();
        let r = s.finish_step();
        let dt = t0.elapsed().as_secs_f64();
        clocks.step_times[k].seconds.add(dt);
        clocks.step_times[k].calls.add(clocks.spent[k] + dt);
        *clocks.call_seconds += dt;
        if let StepEnd::Terminated = r? {
            terminated.get_or_insert(Terminated { instance: s.name.clone(), time: next });
        }
    }
    Ok(())
}

/// The run's error after the results are flushed (a failed flush is the error when there was
/// none), with the rows kept in the results file.
fn kept(error: Option<Error>, csv: Option<&mut CsvWriter>) -> Option<Error> {
    let Some(w) = csv else { return error };
    let flushed = w.flush();
    let error = match (error, flushed) {
        (None, Err(e)) => Some(e),
        (e, _) => e,
    };
    error.map(|e| Error::Kept { error: Box::new(e), rows: w.rows(), results: w.path().to_path_buf() })
}

/// Compile and run `scn` with no observer; a failure during the loop is an `Err` too.
pub fn run(scn: &Scenario, opts: &RunOptions) -> Result<Outcome, Error> {
    let plan = Plan::compile(scn, opts, &[])?;
    let o = plan.run(opts, &mut |_, _| {})?;
    match &o.error {
        Some(e) => Err(e.clone()),
        None => Ok(o),
    }
}
