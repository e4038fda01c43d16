//! Scenario files (TOML): which FMUs, their parameters, how they are connected, what drives the
//! unconnected inputs, and what to record and measure. The README documents every key with an
//! example; `quadsim scenarios` lists the built-in ones (embedded from `master/scenarios/`).
//!
//! ```toml
//! name = "hover"
//! stop = 10.0            # s; start defaults to 0, step to 0.01 s
//! extends = ["loop"]     # built-in bases (master/scenarios/base/) or files, merged in order
//! [parameters]           # on every instance that has a parameter of that name
//! w_max = 600.0
//! [[fmu]]
//! name = "plant"
//! path = "quadrotor.fmu" # relative to --fmu-dir, else `fmu_dir`, else the scenario's folder
//! parameters = { input_mode = 1, z0 = 1.0 }
//! [[connection]]
//! from = "motors"
//! to = "plant"
//! variables = { T_real = "T" }   # or a list of names both sides share
//! [[input]]
//! to = "motors.T"
//! signal = { kind = "constant", value = 4.765716 }
//! ```
//!
//! **Composition.** `extends` names scenarios to start from (a built-in base such as `loop`, a
//! built-in scenario, or a path relative to this file); they are merged in order, then this
//! file on top: instances merge by name (their `parameters` merge key by key, the rest
//! replaces), `connection` and `input` lists are appended, tables (`parameters`, `metrics`,
//! `loss`, `controller_parameters`) merge key by key, and anything else replaces.

use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::signals::Signal;

/// Stepping order.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Order {
    /// Outputs are read after the inputs they depend on are set at the same communication point.
    #[default]
    GaussSeidel,
    /// Every FMU steps on the outputs of the previous communication point (libcosim's way).
    Jacobi,
}

/// A parameter or start value: TOML integer, float or boolean.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Value {
    Bool(bool),
    Int(i64),
    Float(f64),
}

impl Value {
    pub fn as_f64(&self) -> f64 {
        match *self {
            Value::Bool(b) => b as i32 as f64,
            Value::Int(i) => i as f64,
            Value::Float(x) => x,
        }
    }

    /// `true`/`false`, an integer, or a number.
    pub fn parse(text: &str) -> Option<Value> {
        let v = text.trim();
        if v == "true" || v == "false" {
            Some(Value::Bool(v == "true"))
        } else if let Ok(i) = v.parse::<i64>() {
            Some(Value::Int(i))
        } else {
            v.parse::<f64>().ok().map(Value::Float)
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Bool(b) => write!(f, "{b}"),
            Value::Int(i) => write!(f, "{i}"),
            Value::Float(x) => write!(f, "{x:?}"),
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuSpec {
    /// Instance name, used as the prefix `name.variable` everywhere.
    pub name: String,
    /// Path of the `.fmu`.
    pub path: PathBuf,
    /// Parameters and start values set before initialization.
    #[serde(default)]
    pub parameters: BTreeMap<String, Value>,
}

/// The variables of a connection between two instances.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum Variables {
    /// `from.v -> to.v` for every name `v`.
    Same(Vec<String>),
    /// `from.k -> to.v` for every entry `k = "v"`.
    Map(BTreeMap<String, String>),
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    /// `instance.output`, or an instance name when `variables` is given.
    pub from: String,
    /// `instance.input`, or an instance name when `variables` is given.
    pub to: String,
    #[serde(default)]
    pub variables: Option<Variables>,
}

/// One signal or a list of signals that are added.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum SignalSpec {
    One(Signal),
    Sum(Vec<Signal>),
}

impl SignalSpec {
    pub fn parts(&self) -> &[Signal] {
        match self {
            SignalSpec::One(s) => std::slice::from_ref(s),
            SignalSpec::Sum(v) => v,
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputSpec {
    /// `instance.input`
    pub to: String,
    pub signal: toml::Value,
}

impl InputSpec {
    /// The signal, parsed (a misspelled key is named in the error).
    pub fn signal(&self) -> Result<SignalSpec, String> {
        let parse = |v: &toml::Value| -> Result<Signal, String> { Signal::deserialize(v.clone()).map_err(|e| e.message().to_string()) };
        match &self.signal {
            toml::Value::Array(items) => items.iter().map(parse).collect::<Result<Vec<_>, _>>().map(SignalSpec::Sum),
            one => parse(one).map(SignalSpec::One),
        }
        .map_err(|e| format!("[[input]] to = '{}': {e}", self.to))
    }
}

/// Which variables the metrics of MODEL.md §8 are computed from. Every key is optional; metrics
/// whose variables are not given are left out of `metrics.json`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricsSpec {
    /// Plant position `[x, y, z]` (m).
    #[serde(default)]
    pub position: Vec<String>,
    /// Reference position `[x_ref, y_ref, z_ref]` (m).
    #[serde(default)]
    pub position_ref: Vec<String>,
    /// Plant attitude `[phi, theta, psi]` (rad).
    #[serde(default)]
    pub attitude: Vec<String>,
    /// The controller's desired attitude `[phi_d, theta_d, psi_d]` (rad).
    #[serde(default)]
    pub attitude_ref: Vec<String>,
    /// Control inputs `[T, tau_x, tau_y, tau_z]` for CSE/CEE and limit checks.
    #[serde(default)]
    pub inputs: Vec<String>,
    /// The instance whose parameters `b, d, l, w_min, w_max` define the vehicle's limits: the
    /// wrench box the inputs are checked against (unless `input_min`/`input_max` are given).
    #[serde(default)]
    pub vehicle: Option<String>,
    /// Explicit lower and upper limits of `inputs` (same units); override `vehicle`'s box.
    #[serde(default)]
    pub input_min: Vec<f64>,
    #[serde(default)]
    pub input_max: Vec<f64>,
    /// Boolean outputs "rotor i's command is outside [w_min, w_max]" (the motors' `sat[i]`).
    #[serde(default)]
    pub rotor_saturation: Vec<String>,
    /// The controller's count of failed solves (`ctrl.failures`), if it has one.
    #[serde(default)]
    pub solver_failures: Option<String>,
    /// Clearance to the nearest obstacle (m; the quaternion NMPC's `ctrl.clearance`), if any:
    /// the summary reports its minimum against the instance's `eps`; below 0 is a collision.
    #[serde(default)]
    pub clearance: Option<String>,
}

/// When a run counts as a lost vehicle (MODEL.md §8; the scenario may change the defaults).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LossSpec {
    /// Position error (m) that, sustained for `duration_s`, means the vehicle is lost.
    #[serde(default = "default_loss_error")]
    pub position_error_m: f64,
    #[serde(default = "default_loss_duration")]
    pub duration_s: f64,
    /// Tilt (angle between body z and up, degrees) beyond which the vehicle is lost at once;
    /// 180 turns the check off (recovery studies start upside down).
    #[serde(default = "default_loss_tilt")]
    pub tilt_deg: f64,
}

fn default_loss_error() -> f64 {
    1.0
}
fn default_loss_duration() -> f64 {
    2.0
}
fn default_loss_tilt() -> f64 {
    90.0
}

impl Default for LossSpec {
    fn default() -> Self {
        LossSpec { position_error_m: default_loss_error(), duration_s: default_loss_duration(), tilt_deg: default_loss_tilt() }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// How this scenario deviates from the experiment it reproduces (listed in the report).
    #[serde(default)]
    pub deviations: Vec<String>,
    /// What this scenario was composed from (resolved by the loader).
    #[serde(default)]
    pub extends: Vec<String>,
    /// s
    #[serde(default)]
    pub start: f64,
    /// s
    pub stop: f64,
    /// Communication step (s).
    #[serde(default = "default_step")]
    pub step: f64,
    /// Seed of the random signals (`kind = "random"`).
    #[serde(default)]
    pub seed: u64,
    #[serde(default)]
    pub order: Order,
    /// Folder of the FMUs (relative to the scenario file).
    #[serde(default)]
    pub fmu_dir: Option<PathBuf>,
    /// Parameters set on every instance that has a parameter of this name (before the
    /// instances' own `parameters`).
    #[serde(default)]
    pub parameters: BTreeMap<String, Value>,
    #[serde(default)]
    pub fmu: Vec<FmuSpec>,
    #[serde(default)]
    pub connection: Vec<Connection>,
    #[serde(default)]
    pub input: Vec<InputSpec>,
    /// Variables to record (`instance.variable`, or `instance.*` for all its outputs). Default:
    /// every output of every instance.
    #[serde(default)]
    pub record: Vec<String>,
    #[serde(default)]
    pub metrics: MetricsSpec,
    #[serde(default)]
    pub loss: LossSpec,
    /// The controllers this experiment compares (their `<name>.fmu` swapped into the instance
    /// `ctrl` by `quadsim run --controller`, `sweep` and `report`).
    #[serde(default)]
    pub controllers: Vec<String>,
    /// Parameters of one controller when it is swapped in: `[controller_parameters.nmpc]`.
    #[serde(default)]
    pub controller_parameters: BTreeMap<String, BTreeMap<String, Value>>,
    /// Folder the scenario file is in (set by the loader).
    #[serde(skip)]
    pub base_dir: PathBuf,
    /// The merged TOML this scenario was read from (for `scenarios --show`).
    #[serde(skip)]
    pub source: String,
}

fn default_step() -> f64 {
    0.01
}

/// Built-in scenarios: (name, TOML text).
pub const BUILTIN: &[(&str, &str)] = &[
    ("default", include_str!("../scenarios/default.toml")),
    ("hover", include_str!("../scenarios/hover.toml")),
    ("bench", include_str!("../scenarios/bench.toml")),
    ("ch3-nominal", include_str!("../scenarios/ch3-nominal.toml")),
    ("ch3-robust-line", include_str!("../scenarios/ch3-robust-line.toml")),
    ("ch3-robust-helix", include_str!("../scenarios/ch3-robust-helix.toml")),
    ("ch3-robust-spiral", include_str!("../scenarios/ch3-robust-spiral.toml")),
    ("ch3-robust-line-inside", include_str!("../scenarios/ch3-robust-line-inside.toml")),
    ("ch3-compare-line", include_str!("../scenarios/ch3-compare-line.toml")),
    ("ch3-compare-line-on-reference", include_str!("../scenarios/ch3-compare-line-on-reference.toml")),
    ("ch4-nominal", include_str!("../scenarios/ch4-nominal.toml")),
    ("ch4-wind", include_str!("../scenarios/ch4-wind.toml")),
    ("ch4-mismatch", include_str!("../scenarios/ch4-mismatch.toml")),
    ("ch4-qnmpc", include_str!("../scenarios/ch4-qnmpc.toml")),
    ("ch4-qnmpc-nominal", include_str!("../scenarios/ch4-qnmpc-nominal.toml")),
    ("recovery", include_str!("../scenarios/recovery.toml")),
];

/// Bases the built-ins extend (not runnable alone): (name, TOML text).
pub const BASES: &[(&str, &str)] = &[
    ("loop", include_str!("../scenarios/base/loop.toml")),
    ("rotor-speeds", include_str!("../scenarios/base/rotor-speeds.toml")),
    ("ideal-actuators", include_str!("../scenarios/base/ideal-actuators.toml")),
    ("wind", include_str!("../scenarios/base/wind.toml")),
    ("ch3-disturbances", include_str!("../scenarios/base/ch3-disturbances.toml")),
];

/// Controller parameters every controller FMU has (the shell's), kept when swapping controllers.
pub const COMMON_CONTROLLER_PARAMETERS: &[&str] = &[
    "trajectory", "t_offset", "scale", "m", "g", "Jx", "Jy", "Jz", "K_x", "K_y", "K_z", "b", "d", "l", "w_min", "w_max", "input_set", "h",
    "delay", "tilt_max", "v3_min", "rate_filter", "desired_rates", "T_max", "tau_max_xy", "tau_max_z",
];

/// Characters an instance name may not contain: the `.` of `instance.variable`, and what would
/// break a CSV header or a one-line message.
const NAME_FORBIDDEN: &[char] = &['.', ',', '"', '\n', '\r'];

/// Steps a run may have (1e9: 10^7 s at 10 ms).
pub const MAX_STEPS: f64 = 1e9;

/// Split `instance.variable` (the variable part may contain dots and brackets).
pub fn split_name(s: &str) -> Result<(&str, &str), String> {
    s.split_once('.').filter(|(a, b)| !a.is_empty() && !b.is_empty()).ok_or_else(|| format!("'{s}' is not of the form instance.variable"))
}

/// Merge `over` into `base` (module docs: composition).
fn merge(base: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (key.as_str(), base.get_mut(&key), value) {
            ("fmu", Some(toml::Value::Array(b)), toml::Value::Array(o)) => {
                for inst in o {
                    let name = inst.get("name").and_then(|n| n.as_str()).map(String::from);
                    let existing = b.iter_mut().find(|x| name.is_some() && x.get("name").and_then(|n| n.as_str()) == name.as_deref());
                    match (existing, inst) {
                        (Some(toml::Value::Table(e)), toml::Value::Table(i)) => merge(e, i),
                        (_, inst) => b.push(inst),
                    }
                }
            }
            ("connection" | "input", Some(toml::Value::Array(b)), toml::Value::Array(o)) => b.extend(o),
            (_, Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            (_, _, v) => {
                base.insert(key, v);
            }
        }
    }
}

/// The `extends` list of a table (a string or a list of strings).
fn extends_of(t: &toml::Table, origin: &str) -> Result<Vec<String>, String> {
    match t.get("extends") {
        None => Ok(vec![]),
        Some(toml::Value::String(s)) => Ok(vec![s.clone()]),
        Some(toml::Value::Array(a)) => a.iter().map(|v| v.as_str().map(String::from).ok_or_else(|| format!("{origin}: extends must list names"))).collect(),
        Some(_) => Err(format!("{origin}: extends must be a name or a list of names")),
    }
}

/// A scenario's text resolved against its bases: the merged table.
fn resolve(text: &str, origin: &str, base_dir: &Path, depth: usize) -> Result<toml::Table, String> {
    if depth > 8 {
        return Err(format!("{origin}: extends nests more than 8 deep (a cycle?)"));
    }
    let own: toml::Table = toml::from_str(text).map_err(|e| format!("{origin}: {e}"))?;
    let mut merged = toml::Table::new();
    let names = extends_of(&own, origin)?;
    for name in names.iter().cloned() {
        let (text, origin2, dir) = if let Some((_, t)) = BASES.iter().chain(BUILTIN).find(|(n, _)| *n == name) {
            (t.to_string(), format!("built-in '{name}'"), base_dir.to_path_buf())
        } else {
            let p = base_dir.join(&name);
            let t = std::fs::read_to_string(&p).map_err(|e| {
                format!("{origin}: extends '{name}': {}: {e}{}", p.display(), crate::suggest::hint(&name, BASES.iter().chain(BUILTIN).map(|(n, _)| *n)))
            })?;
            (t, p.display().to_string(), p.parent().map(Path::to_path_buf).unwrap_or_default())
        };
        let mut base = resolve(&text, &origin2, &dir, depth + 1)?;
        // a base's name and description are its own
        base.remove("name");
        base.remove("description");
        merge(&mut merged, base);
    }
    merge(&mut merged, own);
    // the names this scenario extends, in the one form the scenario type reads (a list)
    if names.is_empty() {
        merged.remove("extends");
    } else {
        merged.insert("extends".into(), toml::Value::Array(names.into_iter().map(toml::Value::String).collect()));
    }
    Ok(merged)
}

impl Scenario {
    pub fn parse(text: &str, origin: &str, base_dir: &Path) -> Result<Scenario, String> {
        let table = resolve(text, origin, base_dir, 0)?;
        let source = toml::to_string(&table).unwrap_or_default();
        let mut s = Scenario::deserialize(toml::Value::Table(table)).map_err(|e| format!("{origin}: {}", e.message()))?;
        s.base_dir = base_dir.to_path_buf();
        s.source = source;
        s.check().map_err(|e| format!("{origin}: {e}"))?;
        Ok(s)
    }

    /// A built-in scenario by name, or a scenario file.
    pub fn load(name_or_path: &str) -> Result<Scenario, String> {
        if let Some((_, text)) = BUILTIN.iter().find(|(n, _)| *n == name_or_path) {
            return Scenario::parse(text, &format!("built-in scenario '{name_or_path}'"), Path::new("fmus"));
        }
        let path = Path::new(name_or_path);
        let text = std::fs::read_to_string(path).map_err(|e| {
            format!("{}: {e} (and it is not a built-in scenario{})", path.display(), crate::suggest::hint(name_or_path, BUILTIN.iter().map(|(n, _)| *n)))
        })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Scenario::parse(&text, &path.display().to_string(), &base)
    }

    /// Is this a built-in (its FMUs are looked for in the FMU folders, not next to a file)?
    pub fn is_builtin(&self) -> bool {
        self.base_dir == Path::new("fmus")
    }

    /// Where instance `spec`'s FMU file is.
    pub fn fmu_path(&self, spec: &FmuSpec, fmu_dir: Option<&Path>) -> PathBuf {
        if spec.path.is_absolute() {
            return spec.path.clone();
        }
        match (fmu_dir, &self.fmu_dir) {
            (Some(d), _) => d.join(&spec.path),
            (None, Some(d)) => self.base_dir.join(d).join(&spec.path),
            (None, None) => self.base_dir.join(&spec.path),
        }
    }

    fn check(&self) -> Result<(), String> {
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(format!("step = {} must be positive", self.step));
        }
        if !(self.start.is_finite() && self.stop.is_finite() && self.stop >= self.start) {
            return Err(format!("start = {} and stop = {} must be finite with stop >= start", self.start, self.stop));
        }
        let steps = (self.stop - self.start) / self.step;
        if !(steps <= MAX_STEPS) {
            return Err(format!("stop - start = {} s at a step of {} s is {steps:.3e} steps, more than the {MAX_STEPS:e} a run may have", self.stop - self.start, self.step));
        }
        // the grid t0 + n h must meet the stop time to within rounding, however long the run
        let n = steps.round();
        let tol = 1e-6 * self.step + 8.0 * f64::EPSILON * self.stop.abs().max(self.start.abs());
        if (self.start + n * self.step - self.stop).abs() > tol {
            return Err(format!("stop - start = {} s is not a whole number of steps of {} s", self.stop - self.start, self.step));
        }
        if self.fmu.is_empty() {
            return Err("no [[fmu]] instance".into());
        }
        let mut names = HashSet::new();
        for f in &self.fmu {
            if f.name.is_empty() || f.name.contains(NAME_FORBIDDEN) {
                return Err(format!("instance name {:?} must be non-empty and contain none of . , \" or a line break", f.name));
            }
            if !names.insert(f.name.as_str()) {
                return Err(format!("instance name '{}' is used twice", f.name));
            }
        }
        let mut targets = HashSet::new();
        for (from, to) in self.connections()? {
            split_name(&from)?;
            split_name(&to)?;
            if !targets.insert(to.clone()) {
                return Err(format!("input '{to}' is driven twice"));
            }
        }
        for i in &self.input {
            split_name(&i.to)?;
            if !targets.insert(i.to.clone()) {
                return Err(format!("input '{}' is driven twice (by a connection or another [[input]])", i.to));
            }
            for s in i.signal()?.parts() {
                s.check().map_err(|e| format!("[[input]] to = '{}': {e}", i.to))?;
            }
        }
        let m = &self.metrics;
        for (k, v, n) in [("position", &m.position, 3), ("position_ref", &m.position_ref, 3), ("attitude", &m.attitude, 3), ("attitude_ref", &m.attitude_ref, 3)] {
            if !v.is_empty() && v.len() != n {
                return Err(format!("metrics.{k} needs {n} variables, got {}", v.len()));
            }
        }
        if !m.input_min.is_empty() && m.input_min.len() != m.inputs.len() {
            return Err("metrics.input_min must have one value per metrics.inputs".into());
        }
        if !m.input_max.is_empty() && m.input_max.len() != m.inputs.len() {
            return Err("metrics.input_max must have one value per metrics.inputs".into());
        }
        if let Some(v) = &m.vehicle {
            if !names.contains(v.as_str()) {
                return Err(format!("metrics.vehicle = '{v}' is not an instance{}", crate::suggest::hint(v, names.iter().copied())));
            }
        }
        let l = &self.loss;
        if !(l.position_error_m > 0.0 && l.duration_s >= 0.0 && l.tilt_deg > 0.0 && l.tilt_deg <= 180.0) {
            return Err(format!("[loss] needs position_error_m > 0, duration_s >= 0 and tilt_deg in (0, 180], got {l:?}"));
        }
        for c in self.controller_parameters.keys() {
            if !self.controllers.contains(c) {
                return Err(format!(
                    "[controller_parameters.{c}]: '{c}' is not one of the scenario's controllers{}",
                    crate::suggest::hint(c, self.controllers.iter().map(String::as_str))
                ));
            }
        }
        Ok(())
    }

    /// The same scenario with controller `name` (`<name>.fmu`) in instance `instance`; the
    /// instance's parameters other than the common controller ones are dropped, and the
    /// scenario's `[controller_parameters.<name>]` are added.
    pub fn with_controller(&self, instance: &str, name: &str) -> Result<Scenario, String> {
        if name.is_empty() || name.contains(['/', '\\']) {
            return Err(format!("controller '{name}' must be a plain name (its FMU is <name>.fmu in the FMU folder)"));
        }
        let mut s = self.clone();
        let spec = s
            .fmu
            .iter_mut()
            .find(|f| f.name == instance)
            .ok_or_else(|| format!("scenario '{}' has no instance '{instance}' to put controller '{name}' in", self.name))?;
        let dir = spec.path.parent().map(Path::to_path_buf).unwrap_or_default();
        spec.path = dir.join(format!("{name}.fmu"));
        spec.parameters.retain(|k, _| COMMON_CONTROLLER_PARAMETERS.contains(&k.as_str()));
        if let Some(extra) = self.controller_parameters.get(name) {
            spec.parameters.extend(extra.iter().map(|(k, v)| (k.clone(), v.clone())));
        }
        Ok(s)
    }

    /// Every connection as (`instance.output`, `instance.input`), the `variables` lists expanded.
    pub fn connections(&self) -> Result<Vec<(String, String)>, String> {
        let mut out = Vec::new();
        for c in &self.connection {
            match &c.variables {
                None => out.push((c.from.clone(), c.to.clone())),
                Some(vars) => {
                    for (side, name) in [("from", &c.from), ("to", &c.to)] {
                        if name.is_empty() || name.contains('.') {
                            return Err(format!("connection with `variables`: {side} = '{name}' must be an instance name"));
                        }
                    }
                    match vars {
                        Variables::Same(v) => out.extend(v.iter().map(|v| (format!("{}.{v}", c.from), format!("{}.{v}", c.to)))),
                        Variables::Map(m) => out.extend(m.iter().map(|(a, b)| (format!("{}.{a}", c.from), format!("{}.{b}", c.to)))),
                    }
                }
            }
        }
        Ok(out)
    }

    /// Number of communication steps.
    pub fn steps(&self) -> u64 {
        ((self.stop - self.start) / self.step).round() as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_parse() {
        for (name, _) in BUILTIN {
            let s = Scenario::load(name).unwrap();
            assert!(s.steps() > 0, "{name}");
        }
    }

    #[test]
    fn bad_scenarios_are_refused_with_a_reason() {
        let base = Path::new(".");
        let one = "[[fmu]]\nname='a'\npath='a.fmu'";
        let e = Scenario::parse(&format!("name='x'\nstop=1\nstep=0\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("step"), "{e}");
        let e = Scenario::parse(&format!("name='x'\nstop=1.005\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        // the whole-number check does not loosen with the run's length
        let e = Scenario::parse(&format!("name='x'\nstop=20000.3333\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        assert!(Scenario::parse(&format!("name='x'\nstop=20000.33\n{one}"), "t", base).is_ok());
        for absurd in ["stop=1e12", "stop=1\nstep=1e-300"] {
            let e = Scenario::parse(&format!("name='x'\n{absurd}\n{one}"), "t", base).unwrap_err();
            assert!(e.contains("more than"), "{e}");
        }
        let e = Scenario::parse("name='x'\nstop=1\n[[fmu]]\nname='a'\npath='a.fmu'\n[[fmu]]\nname='a'\npath='b.fmu'", "t", base).unwrap_err();
        assert!(e.contains("used twice"), "{e}");
        for bad in ["a,b", "a\\\"b", "a\\nb"] {
            let e = Scenario::parse(&format!("name='x'\nstop=1\n[[fmu]]\nname=\"{bad}\"\npath='a.fmu'"), "t", base).unwrap_err();
            assert!(e.contains("instance name"), "{e}");
        }
        let e = Scenario::parse(
            "name='x'\nstop=1\n[[fmu]]\nname='a'\npath='a.fmu'\n[[connection]]\nfrom='a.y'\nto='a.u'\n[[input]]\nto='a.u'\nsignal={kind='constant',value=1}",
            "t",
            base,
        )
        .unwrap_err();
        assert!(e.contains("driven twice"), "{e}");
        let e = Scenario::parse(&format!("name='x'\nstop=1\nbogus=3\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("bogus"), "{e}");
        // a misspelled signal key is named
        let e = Scenario::parse(&format!("name='x'\nstop=1\n{one}\n[[input]]\nto='a.u'\nsignal={{kind='step',valeu=1}}"), "t", base).unwrap_err();
        assert!(e.contains("valeu") && e.contains("a.u"), "{e}");
        // a misspelled controller table is an error, with the likely name
        let e = Scenario::parse(&format!("name='x'\nstop=1\ncontrollers=['nmpc']\n[controller_parameters.nmcp]\nN=3\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("did you mean 'nmpc'"), "{e}");
    }

    #[test]
    fn extends_merges_instances_lists_and_tables() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("base.toml"),
            "name='base'\nstop=5\n[parameters]\nw_max=280.0\n[[fmu]]\nname='a'\npath='a.fmu'\nparameters={x=1, y=2}\n[[connection]]\nfrom='a.y'\nto='b.u'\n[metrics]\nposition=['a.x','a.y','a.z']",
        )
        .unwrap();
        let s = Scenario::parse(
            "name='top'\nextends='base.toml'\nstop=7\n[parameters]\nw_max=600.0\n[[fmu]]\nname='a'\npath='a.fmu'\nparameters={y=3}\n[[fmu]]\nname='b'\npath='b.fmu'\n[[connection]]\nfrom='b'\nto='a'\nvariables={out='in'}",
            "t",
            dir.path(),
        )
        .unwrap();
        assert_eq!(s.name, "top");
        assert_eq!(s.stop, 7.0);
        assert_eq!(s.parameters["w_max"], Value::Float(600.0));
        assert_eq!(s.fmu.len(), 2);
        assert_eq!(s.fmu[0].parameters["x"], Value::Int(1));
        assert_eq!(s.fmu[0].parameters["y"], Value::Int(3));
        assert_eq!(s.connections().unwrap(), vec![("a.y".to_string(), "b.u".to_string()), ("b.out".to_string(), "a.in".to_string())]);
        assert_eq!(s.metrics.position.len(), 3);
        let e = Scenario::parse("name='x'\nextends='nope.toml'\nstop=1", "t", dir.path()).unwrap_err();
        assert!(e.contains("nope.toml"), "{e}");
    }
}
