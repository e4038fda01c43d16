//! Scenario files (TOML), the generic part: which FMUs, their parameters, how they are
//! connected, what drives the unconnected inputs, what to record. An application (the
//! quadrotor study in `quadsim`) adds its own top-level keys: they are kept in
//! [`Scenario::extra`] for it to read, and [`Scenario::parse`] alone refuses them.
//!
//! ```toml
//! name = "hover"
//! stop = 10.0            # s; start defaults to 0, step to 0.01 s
//! extends = ["loop"]     # bases (the application's library) or files, merged in order
//! [parameters]           # on every instance that has a parameter of that name
//! w_max = 600.0
//! [[fmu]]
//! name = "plant"
//! path = "quadrotor.fmu" # relative to the FMU folder, else `fmu_dir`, else the file's folder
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
//! **Composition.** `extends` names scenarios to start from (a name the caller's library
//! knows, or a path relative to this file); they are merged in order, then this file on top:
//! instances merge by name (their `parameters` merge key by key, the rest replaces),
//! `connection` and `input` lists are appended, tables merge key by key, and anything else
//! replaces.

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
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Bool(bool),
    Int(i64),
    Float(f64),
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Value;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a number or a boolean (true, false)")
            }
            fn visit_bool<E>(self, b: bool) -> Result<Value, E> {
                Ok(Value::Bool(b))
            }
            fn visit_i64<E>(self, i: i64) -> Result<Value, E> {
                Ok(Value::Int(i))
            }
            fn visit_u64<E: serde::de::Error>(self, u: u64) -> Result<Value, E> {
                i64::try_from(u).map(Value::Int).map_err(|_| E::custom(format!("{u} does not fit a 64-bit integer")))
            }
            fn visit_f64<E>(self, x: f64) -> Result<Value, E> {
                Ok(Value::Float(x))
            }
        }
        d.deserialize_any(Visitor)
    }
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
    /// Parameters set only where the FMU has them (the others are listed as skipped): what an
    /// instance keeps when another FMU is swapped in.
    #[serde(default)]
    pub parameters_if_present: BTreeMap<String, Value>,
    /// Run the instance in a process of its own (`true`) or in the master's (`false`); unset:
    /// FMUs this workspace did not build are isolated.
    #[serde(default)]
    pub isolate: Option<bool>,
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

/// A co-simulation scenario: the generic keys, and the application's in `extra`.
#[derive(Clone, Debug, Deserialize)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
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
    /// Longest an FMI call to an isolated FMU may take before its process is stopped (s;
    /// default 30).
    #[serde(default)]
    pub call_timeout: Option<f64>,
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
    /// The top-level keys that are not the generic ones, for the application to read.
    #[serde(flatten)]
    pub extra: toml::Table,
    /// Folder the scenario file is in (set by the loader).
    #[serde(skip)]
    pub base_dir: PathBuf,
    /// The merged TOML this scenario was read from (for `scenarios --show`).
    #[serde(skip)]
    pub source: String,
    /// An archive's scenario (SSP): the folder it was unpacked to and the archive, so that an
    /// error names `archive.ssp!/resources/x.fmu`, not the folder.
    #[serde(skip)]
    pub archive: Option<(PathBuf, PathBuf)>,
    /// What the loader assumed and a run reports among its warnings (an archive with no step
    /// annotation runs at the default step).
    #[serde(skip)]
    pub notes: Vec<String>,
}

fn default_step() -> f64 {
    0.01
}

/// The generic top-level keys (for "did you mean" on an unknown one).
pub const KEYS: &[&str] = &[
    "name",
    "description",
    "extends",
    "start",
    "stop",
    "step",
    "seed",
    "order",
    "call_timeout",
    "fmu_dir",
    "parameters",
    "fmu",
    "connection",
    "input",
    "record",
];

/// A scenario's name names its results folder (`results/<name>-<controller>`): it must be one
/// plain folder name, so that no name writes outside the results folder.
pub fn check_name(name: &str) -> Result<(), String> {
    let bad = if name.is_empty() {
        Some("is empty")
    } else if name.contains(['/', '\\']) {
        Some("contains a path separator")
    } else if name.starts_with('.') {
        Some("starts with a dot (`.` and `..` are not folders of their own)")
    } else if name.chars().any(char::is_control) {
        Some("contains a control character")
    } else if name.len() > 200 {
        Some("is longer than 200 bytes")
    } else {
        None
    };
    match bad {
        Some(why) => {
            Err(format!("the scenario's name {name:?} {why}: it names the results folder, so it must be a plain folder name (choose the folder with --out)"))
        }
        None => Ok(()),
    }
}

/// Characters an instance name may not contain: the `.` of `instance.variable`, and what would
/// break a CSV header or a one-line message.
const NAME_FORBIDDEN: &[char] = &['.', ',', '"', '\n', '\r'];

/// Steps a run may have (1e9: 10^7 s at 10 ms).
pub const MAX_STEPS: f64 = 1e9;

impl Scenario {
    /// How a file of this scenario is named to the user: `archive.ssp!/entry` for a file the
    /// archive's folder holds, else its path.
    pub fn shown_path(&self, path: &Path) -> PathBuf {
        match &self.archive {
            Some((dir, archive)) => match path.strip_prefix(dir) {
                Ok(entry) => PathBuf::from(format!("{}!/{}", archive.display(), entry.display())),
                Err(_) => path.to_path_buf(),
            },
            None => path.to_path_buf(),
        }
    }
}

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

/// Scenario texts known by name (bases and built-ins) for `extends`: (name, TOML text).
pub type Library<'a> = &'a [(&'a str, &'a str)];

/// A scenario's text resolved against its bases: the merged table.
fn resolve(text: &str, origin: &str, base_dir: &Path, library: Library<'_>, depth: usize) -> Result<toml::Table, String> {
    if depth > 8 {
        return Err(format!("{origin}: extends nests more than 8 deep (a cycle?)"));
    }
    let own: toml::Table = toml::from_str(text).map_err(|e| format!("{origin}: {e}"))?;
    let mut merged = toml::Table::new();
    let names = extends_of(&own, origin)?;
    for name in names.iter().cloned() {
        let (text, origin2, dir) = if let Some((_, t)) = library.iter().find(|(n, _)| *n == name) {
            (t.to_string(), format!("built-in '{name}'"), base_dir.to_path_buf())
        } else {
            let p = base_dir.join(&name);
            let t = std::fs::read_to_string(&p)
                .map_err(|e| format!("{origin}: extends '{name}': {}: {e}{}", p.display(), crate::suggest::hint(&name, library.iter().map(|(n, _)| *n))))?;
            (t, p.display().to_string(), p.parent().map(Path::to_path_buf).unwrap_or_default())
        };
        let mut base = resolve(&text, &origin2, &dir, library, depth + 1)?;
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

/// The line of `text` (1-based) where the key `key` is written: `key = ...`, inside an inline
/// table, or as a table header.
pub fn line_of(text: &str, key: &str) -> Option<usize> {
    let is_key_at = |l: &str, i: usize| {
        let before = l[..i].chars().last();
        let after = l[i + key.len()..].trim_start();
        before.is_none_or(|c| c == '{' || c == ',' || c == ' ' || c == '.' || c == '[') && (after.starts_with('=') || after.starts_with(']'))
    };
    text.lines()
        .position(|l| {
            let l = l.trim_start();
            !l.starts_with('#') && l.match_indices(key).any(|(i, _)| is_key_at(l, i))
        })
        .map(|n| n + 1)
}

/// A deserialization error as one line: the file, the key's path and line, what was wrong;
/// for a missing key, the unknown keys that look like it (`stpo` for `stop`).
pub fn explain(origin: &str, text: &str, e: &serde_path_to_error::Error<toml::de::Error>, keys: &[String], known: &[&str]) -> String {
    let path = e.path().to_string();
    let message = e.inner().message().replace("expected f64", "expected a number").replace("expected u64", "expected a whole number");
    let last = path.rsplit('.').next().unwrap_or("").split('[').next().unwrap_or("").to_string();
    let at = match line_of(text, &last) {
        Some(n) if !last.is_empty() => format!(" (line {n})"),
        _ => String::new(),
    };
    let mut out = if path.is_empty() || path == "." { format!("{origin}: {message}") } else { format!("{origin}: key `{path}`{at}: {message}") };
    if let Some(missing) = message.strip_prefix("missing field `").and_then(|m| m.split('`').next()) {
        let unknown = keys.iter().filter(|k| !known.contains(&k.as_str()));
        if let Some(k) = unknown.into_iter().find(|k| crate::suggest::closest(k, [missing]).is_some()) {
            let line = line_of(text, k).map(|n| format!(" (line {n})")).unwrap_or_default();
            out.push_str(&format!("; the key '{k}'{line} is unknown: did you mean '{missing}'?"));
        }
    }
    out
}

impl Scenario {
    /// Parse a scenario that may carry application keys (in [`Scenario::extra`]); `library`
    /// resolves `extends` names. The generic keys are checked here; the caller checks its own.
    pub fn parse_extended(text: &str, origin: &str, base_dir: &Path, library: Library<'_>) -> Result<Scenario, String> {
        let table = resolve(text, origin, base_dir, library, 0)?;
        let source = toml::to_string(&table).unwrap_or_default();
        let keys: Vec<String> = table.keys().cloned().collect();
        let mut s: Scenario = serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| explain(origin, text, &e, &keys, KEYS))?;
        s.base_dir = base_dir.to_path_buf();
        s.source = source;
        s.check().map_err(|e| format!("{origin}: {e}"))?;
        Ok(s)
    }

    /// Parse a scenario with the generic keys only: any other key is an error.
    pub fn parse(text: &str, origin: &str, base_dir: &Path, library: Library<'_>) -> Result<Scenario, String> {
        let s = Scenario::parse_extended(text, origin, base_dir, library)?;
        if let Some(k) = s.extra.keys().next() {
            return Err(format!("{origin}: unknown key '{k}'{}", crate::suggest::hint(k, KEYS.iter().copied())));
        }
        Ok(s)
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
        check_name(&self.name)?;
        if let Some(t) = self.call_timeout {
            crate::import::remote::timeout(t).map_err(|e| format!("call_timeout = {e}"))?;
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(format!("step = {} must be positive", self.step));
        }
        if !(self.start.is_finite() && self.stop.is_finite() && self.stop >= self.start) {
            return Err(format!("start = {} and stop = {} must be finite with stop >= start", self.start, self.stop));
        }
        let steps = (self.stop - self.start) / self.step;
        if !(steps <= MAX_STEPS) {
            return Err(format!(
                "stop - start = {} s at a step of {} s is {steps:.3e} steps, more than the {MAX_STEPS:e} a run may have",
                self.stop - self.start,
                self.step
            ));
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
        Ok(())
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

    fn parse(text: &str, base: &Path) -> Result<Scenario, String> {
        Scenario::parse(text, "t", base, &[])
    }

    #[test]
    fn bad_scenarios_are_refused_with_a_reason() {
        let base = Path::new(".");
        let one = "[[fmu]]\nname='a'\npath='a.fmu'";
        let e = parse(&format!("name='x'\nstop=1\nstep=0\n{one}"), base).unwrap_err();
        assert!(e.contains("step"), "{e}");
        let e = parse(&format!("name='x'\nstop=1.005\n{one}"), base).unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        // the whole-number check does not loosen with the run's length
        let e = parse(&format!("name='x'\nstop=20000.3333\n{one}"), base).unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        assert!(parse(&format!("name='x'\nstop=20000.33\n{one}"), base).is_ok());
        for absurd in ["stop=1e12", "stop=1\nstep=1e-300"] {
            let e = parse(&format!("name='x'\n{absurd}\n{one}"), base).unwrap_err();
            assert!(e.contains("more than"), "{e}");
        }
        let e = parse("name='x'\nstop=1\n[[fmu]]\nname='a'\npath='a.fmu'\n[[fmu]]\nname='a'\npath='b.fmu'", base).unwrap_err();
        assert!(e.contains("used twice"), "{e}");
        for bad in ["a,b", "a\\\"b", "a\\nb"] {
            let e = parse(&format!("name='x'\nstop=1\n[[fmu]]\nname=\"{bad}\"\npath='a.fmu'"), base).unwrap_err();
            assert!(e.contains("instance name"), "{e}");
        }
        let e = parse(
            "name='x'\nstop=1\n[[fmu]]\nname='a'\npath='a.fmu'\n[[connection]]\nfrom='a.y'\nto='a.u'\n[[input]]\nto='a.u'\nsignal={kind='constant',value=1}",
            base,
        )
        .unwrap_err();
        assert!(e.contains("driven twice"), "{e}");
        // a key that is not generic: an error for the generic parser, kept for an application
        let e = parse(&format!("name='x'\nstop=1\nstpo=3\n{one}"), base).unwrap_err();
        assert!(e.contains("stpo") && e.contains("did you mean 'stop'"), "{e}");
        let s = Scenario::parse_extended(&format!("name='x'\nstop=1\nbogus=3\n{one}"), "t", base, &[]).unwrap();
        assert_eq!(s.extra["bogus"].as_integer(), Some(3));
        // a misspelled signal key is named
        let e = parse(&format!("name='x'\nstop=1\n{one}\n[[input]]\nto='a.u'\nsignal={{kind='step',valeu=1}}"), base).unwrap_err();
        assert!(e.contains("valeu") && e.contains("a.u"), "{e}");
    }

    #[test]
    fn extends_merges_instances_lists_and_tables() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("base.toml"),
            "name='base'\nstop=5\n[parameters]\nw_max=280.0\n[[fmu]]\nname='a'\npath='a.fmu'\nparameters={x=1, y=2}\n[[connection]]\nfrom='a.y'\nto='b.u'\n[study]\nposition=['a.x','a.y','a.z']",
        )
        .unwrap();
        let library: Library<'_> = &[("lib-base", "name='lib'\nstop=1\n[study]\nflag=true")];
        let s = Scenario::parse_extended(
            "name='top'\nextends=['lib-base', 'base.toml']\nstop=7\n[parameters]\nw_max=600.0\n[[fmu]]\nname='a'\npath='a.fmu'\nparameters={y=3}\n[[fmu]]\nname='b'\npath='b.fmu'\n[[connection]]\nfrom='b'\nto='a'\nvariables={out='in'}",
            "t",
            dir.path(),
            library,
        )
        .unwrap();
        assert_eq!(s.name, "top");
        assert_eq!(s.stop, 7.0);
        assert_eq!(s.extends, vec!["lib-base".to_string(), "base.toml".to_string()]);
        assert_eq!(s.parameters["w_max"], Value::Float(600.0));
        assert_eq!(s.fmu.len(), 2);
        assert_eq!(s.fmu[0].parameters["x"], Value::Int(1));
        assert_eq!(s.fmu[0].parameters["y"], Value::Int(3));
        assert_eq!(s.connections().unwrap(), vec![("a.y".to_string(), "b.u".to_string()), ("b.out".to_string(), "a.in".to_string())]);
        // the application's table, merged from both bases
        let study = s.extra["study"].as_table().unwrap();
        assert_eq!(study["position"].as_array().unwrap().len(), 3);
        assert_eq!(study["flag"].as_bool(), Some(true));
        let e = Scenario::parse("name='x'\nextends='nope.toml'\nstop=1", "t", dir.path(), library).unwrap_err();
        assert!(e.contains("nope.toml"), "{e}");
    }
}
