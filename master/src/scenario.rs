//! Scenario files (TOML): which FMUs, their parameters, how they are connected, what drives the
//! unconnected inputs, and what to record and measure. The README documents every key with an
//! example; `quadsim scenarios` lists the built-in ones (embedded from `master/scenarios/`).
//!
//! ```toml
//! name = "hover"
//! stop = 10.0            # s; start defaults to 0, step to 0.01 s
//! [[fmu]]
//! name = "plant"
//! path = "quadrotor.fmu" # relative to --fmu-dir, else `fmu_dir`, else the scenario's folder
//! parameters = { input_mode = 1, z0 = 1.0 }
//! [[connection]]
//! from = "motors.T_real"
//! to = "plant.T"
//! [[input]]
//! to = "motors.T"
//! signal = { kind = "constant", value = 4.765716 }
//! ```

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

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    /// `instance.output`, or an instance name when `variables` is given.
    pub from: String,
    /// `instance.input`, or an instance name when `variables` is given.
    pub to: String,
    /// Connect `from.v -> to.v` for every name `v` in the list (same-named variables).
    #[serde(default)]
    pub variables: Option<Vec<String>>,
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
    pub signal: SignalSpec,
}

/// Which variables the metrics of SPEC §8 are computed from. Every key is optional; metrics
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
    /// Lower limits of `inputs` (same units).
    #[serde(default)]
    pub input_min: Vec<f64>,
    /// Upper limits of `inputs`.
    #[serde(default)]
    pub input_max: Vec<f64>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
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
    ("ch3-compare-line", include_str!("../scenarios/ch3-compare-line.toml")),
    ("ch4-nominal", include_str!("../scenarios/ch4-nominal.toml")),
    ("ch4-wind", include_str!("../scenarios/ch4-wind.toml")),
    ("ch4-mismatch", include_str!("../scenarios/ch4-mismatch.toml")),
    ("ch4-qnmpc", include_str!("../scenarios/ch4-qnmpc.toml")),
    ("ch4-qnmpc-nominal", include_str!("../scenarios/ch4-qnmpc-nominal.toml")),
    ("recovery", include_str!("../scenarios/recovery.toml")),
];

/// Controller parameters every controller FMU has (the shell's), kept when swapping controllers.
pub const COMMON_CONTROLLER_PARAMETERS: &[&str] = &[
    "trajectory", "t_offset", "scale", "m", "g", "Jx", "Jy", "Jz", "K_x", "K_y", "K_z", "h", "delay", "tilt_max", "v3_min",
    "rate_filter", "desired_rates", "T_max", "tau_max_xy", "tau_max_z",
];

/// Split `instance.variable` (the variable part may contain dots and brackets).
pub fn split_name(s: &str) -> Result<(&str, &str), String> {
    s.split_once('.').filter(|(a, b)| !a.is_empty() && !b.is_empty()).ok_or_else(|| {
        format!("'{s}' is not of the form instance.variable")
    })
}

impl Scenario {
    pub fn parse(text: &str, origin: &str, base_dir: &Path) -> Result<Scenario, String> {
        let mut s: Scenario = toml::from_str(text).map_err(|e| format!("{origin}: {e}"))?;
        s.base_dir = base_dir.to_path_buf();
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
            let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
            format!("{}: {e} (and it is not a built-in scenario: {})", path.display(), names.join(", "))
        })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Scenario::parse(&text, &path.display().to_string(), &base)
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
        if (steps - steps.round()).abs() > 1e-6 * steps.max(1.0) {
            return Err(format!("stop - start = {} is not a whole number of steps of {} s", self.stop - self.start, self.step));
        }
        if self.fmu.is_empty() {
            return Err("no [[fmu]] instance".into());
        }
        let mut names = HashSet::new();
        for f in &self.fmu {
            if f.name.is_empty() || f.name.contains('.') {
                return Err(format!("instance name '{}' must be non-empty and contain no '.'", f.name));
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
            for s in i.signal.parts() {
                s.check().map_err(|e| format!("[[input]] to = '{}': {e}", i.to))?;
            }
        }
        let m = &self.metrics;
        for (k, v, n) in [
            ("position", &m.position, 3),
            ("position_ref", &m.position_ref, 3),
            ("attitude", &m.attitude, 3),
            ("attitude_ref", &m.attitude_ref, 3),
        ] {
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
        Ok(())
    }

    /// The same scenario with controller `name` (`<name>.fmu`) in instance `instance`; the
    /// instance's parameters other than the common controller ones are dropped, and the
    /// scenario's `[controller_parameters.<name>]` are added.
    pub fn with_controller(&self, instance: &str, name: &str) -> Result<Scenario, String> {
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
                    out.extend(vars.iter().map(|v| (format!("{}.{v}", c.from), format!("{}.{v}", c.to))));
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
        let e = Scenario::parse("name='x'\nstop=1\nstep=0\n[[fmu]]\nname='a'\npath='a.fmu'", "t", base).unwrap_err();
        assert!(e.contains("step"), "{e}");
        let e = Scenario::parse("name='x'\nstop=1.005\n[[fmu]]\nname='a'\npath='a.fmu'", "t", base).unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        let e = Scenario::parse("name='x'\nstop=1\n[[fmu]]\nname='a'\npath='a.fmu'\n[[fmu]]\nname='a'\npath='b.fmu'", "t", base)
            .unwrap_err();
        assert!(e.contains("used twice"), "{e}");
        let e = Scenario::parse(
            "name='x'\nstop=1\n[[fmu]]\nname='a'\npath='a.fmu'\n[[connection]]\nfrom='a.y'\nto='a.u'\n[[input]]\nto='a.u'\nsignal={kind='constant',value=1}",
            "t",
            base,
        )
        .unwrap_err();
        assert!(e.contains("driven twice"), "{e}");
        let e = Scenario::parse("name='x'\nstop=1\nbogus=3\n[[fmu]]\nname='a'\npath='a.fmu'", "t", base).unwrap_err();
        assert!(e.contains("bogus"), "{e}");
    }
}
