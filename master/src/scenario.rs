//! The quadrotor study's scenarios: a generic [`cosim::scenario::Scenario`] (FMUs, parameters,
//! connections, inputs, records, composition) plus the study's own top-level keys — which
//! variables the metrics read (`[metrics]`), when the vehicle counts as lost (`[loss]`), the
//! bounds within which it counts as tracking (`[tracking]`), the controllers an experiment
//! compares and their parameters, and how the scenario deviates from the thesis.
//! docs/SCENARIOS.md documents every key with an example; `quadsim scenarios` lists the
//! built-in ones (embedded from `master/scenarios/`, bases in `master/scenarios/base/`).

use std::collections::BTreeMap;
use std::ops::{Deref, DerefMut};
use std::path::Path;

use serde::Deserialize;

pub use cosim::scenario::{split_name, Connection, FmuSpec, InputSpec, Order, SignalSpec, Value, Variables, MAX_STEPS};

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
    /// An estimate of the position `[x, y, z]` (m; the estimator's), judged against `position`.
    #[serde(default)]
    pub estimate: Vec<String>,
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

/// When a run that is neither lost nor failed counts as tracking its reference (verdict
/// `tracks`) rather than `degraded` (MODEL.md §8; the scenario may change the defaults).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TrackingSpec {
    /// Largest position RMSE over the run (cm).
    #[serde(default = "default_track_prmse")]
    pub prmse_cm: f64,
    /// Largest position error from `after_s` on (m).
    #[serde(default = "default_track_peak")]
    pub peak_m: f64,
    /// Time given to the initial transient before the peak error counts (s).
    #[serde(default = "default_track_after")]
    pub after_s: f64,
}

fn default_track_prmse() -> f64 {
    30.0
}
fn default_track_peak() -> f64 {
    0.5
}
fn default_track_after() -> f64 {
    5.0
}

impl Default for TrackingSpec {
    fn default() -> Self {
        TrackingSpec { prmse_cm: default_track_prmse(), peak_m: default_track_peak(), after_s: default_track_after() }
    }
}

impl TrackingSpec {
    /// The bounds in words: "PRMSE <= 30 cm, peak error <= 0.5 m after 5 s".
    pub fn describe(&self) -> String {
        format!("PRMSE ≤ {} cm, peak error ≤ {} m after {} s", self.prmse_cm, self.peak_m, self.after_s)
    }
}

/// The study's keys of a scenario file (the generic ones are [`cosim::scenario::Scenario`]'s).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Study {
    #[serde(default)]
    deviations: Vec<String>,
    #[serde(default)]
    metrics: MetricsSpec,
    #[serde(default)]
    loss: LossSpec,
    #[serde(default)]
    tracking: TrackingSpec,
    #[serde(default)]
    controllers: Vec<String>,
    #[serde(default)]
    controller_parameters: BTreeMap<String, BTreeMap<String, Value>>,
}

/// The study's top-level keys (for "did you mean" on an unknown one).
const STUDY_KEYS: &[&str] = &["deviations", "metrics", "loss", "tracking", "controllers", "controller_parameters"];

/// A scenario of the study: the co-simulation (`system`, also reached through `Deref`) and
/// what the study measures.
#[derive(Clone, Debug)]
pub struct Scenario {
    pub system: cosim::scenario::Scenario,
    /// How this scenario deviates from the experiment it reproduces (listed in the report).
    pub deviations: Vec<String>,
    pub metrics: MetricsSpec,
    pub loss: LossSpec,
    pub tracking: TrackingSpec,
    /// The controllers this experiment compares (their `<name>.fmu` swapped into the instance
    /// `ctrl` by `quadsim run --controller`, `sweep` and `report`).
    pub controllers: Vec<String>,
    /// Parameters of one controller when it is swapped in: `[controller_parameters.nmpc]`.
    pub controller_parameters: BTreeMap<String, BTreeMap<String, Value>>,
    /// The folder an SSP archive was unpacked to (its FMUs live there as long as the scenario).
    pub unpacked: Option<std::sync::Arc<tempfile::TempDir>>,
}

impl Deref for Scenario {
    type Target = cosim::scenario::Scenario;
    fn deref(&self) -> &Self::Target {
        &self.system
    }
}

impl DerefMut for Scenario {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.system
    }
}

/// Bases and built-ins, the names `extends` may use.
fn library() -> Vec<(&'static str, &'static str)> {
    BASES.iter().chain(BUILTIN).copied().collect()
}

impl Scenario {
    pub fn parse(text: &str, origin: &str, base_dir: &Path) -> Result<Scenario, String> {
        let mut system = cosim::scenario::Scenario::parse_extended(text, origin, base_dir, &library())?;
        let extra = std::mem::take(&mut system.extra);
        if let Some(k) = extra.keys().find(|k| !STUDY_KEYS.contains(&k.as_str())) {
            let known = cosim::scenario::KEYS.iter().chain(STUDY_KEYS).copied();
            return Err(format!("{origin}: unknown key '{k}'{}", cosim::suggest::hint(k, known)));
        }
        let keys: Vec<String> = extra.keys().cloned().collect();
        let study: Study =
            serde_path_to_error::deserialize(toml::Value::Table(extra)).map_err(|e| cosim::scenario::explain(origin, text, &e, &keys, STUDY_KEYS))?;
        let s = Scenario {
            system,
            deviations: study.deviations,
            metrics: study.metrics,
            loss: study.loss,
            tracking: study.tracking,
            controllers: study.controllers,
            controller_parameters: study.controller_parameters,
            unpacked: None,
        };
        s.check().map_err(|e| format!("{origin}: {e}"))?;
        Ok(s)
    }

    /// A built-in scenario by name, a scenario file, or an SSP archive (`.ssp`, [`cosim::ssp`]).
    pub fn load(name_or_path: &str) -> Result<Scenario, String> {
        if let Some((_, text)) = BUILTIN.iter().find(|(n, _)| *n == name_or_path) {
            return Scenario::parse(text, &format!("built-in scenario '{name_or_path}'"), Path::new("fmus"));
        }
        let path = Path::new(name_or_path);
        if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssp")) {
            return Scenario::from_ssp(path);
        }
        let text = std::fs::read_to_string(path).map_err(|e| {
            format!("{}: {e} (and it is not a built-in scenario{})", path.display(), cosim::suggest::hint(name_or_path, BUILTIN.iter().map(|(n, _)| *n)))
        })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Scenario::parse(&text, &path.display().to_string(), &base)
    }

    /// An SSP archive as a scenario: the structure from its SSD, the study's keys (metrics, loss)
    /// from our annotation when it has one.
    pub fn from_ssp(path: &Path) -> Result<Scenario, String> {
        let imported = cosim::ssp::import(path)?;
        let text = toml::to_string(&imported.table).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut s = Scenario::parse(&text, &path.display().to_string(), imported.dir.path())?;
        s.archive = Some((imported.dir.path().to_path_buf(), path.to_path_buf()));
        if imported.default_step {
            s.notes.push(format!("{}: no step annotation (ours, libcosim's or OMSimulator's): stepping at the default 0.01 s", path.display()));
        }
        s.unpacked = Some(std::sync::Arc::new(imported.dir));
        Ok(s)
    }

    /// Is this a built-in (its FMUs are looked for in the FMU folders, not next to a file)?
    pub fn is_builtin(&self) -> bool {
        self.base_dir == Path::new("fmus")
    }

    /// The study's checks (the generic ones ran in the parser).
    fn check(&self) -> Result<(), String> {
        let names: std::collections::HashSet<&str> = self.fmu.iter().map(|f| f.name.as_str()).collect();
        let m = &self.metrics;
        for (k, v, n) in [
            ("position", &m.position, 3),
            ("position_ref", &m.position_ref, 3),
            ("attitude", &m.attitude, 3),
            ("attitude_ref", &m.attitude_ref, 3),
            ("estimate", &m.estimate, 3),
        ] {
            if !v.is_empty() && v.len() != n {
                return Err(format!("metrics.{k} needs {n} variables, got {}", v.len()));
            }
        }
        for (k, v) in [("input_min", &m.input_min), ("input_max", &m.input_max)] {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(format!("metrics.{k} holds {x}: every limit must be a finite number"));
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
        let k = &self.tracking;
        for (key, v) in [("prmse_cm", k.prmse_cm), ("peak_m", k.peak_m), ("after_s", k.after_s)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("tracking.{key} = {v}: every tracking bound must be a finite number >= 0"));
            }
        }
        for c in self.controller_parameters.keys() {
            if self.controllers.is_empty() {
                return Err(format!("[controller_parameters.{c}] needs the scenario's `controllers` list to name '{c}' (controllers = [\"{c}\", ...])"));
            }
            if !self.controllers.contains(c) {
                return Err(format!(
                    "[controller_parameters.{c}]: '{c}' is not one of the scenario's controllers{}",
                    crate::suggest::hint(c, self.controllers.iter().map(String::as_str))
                ));
            }
        }
        Ok(())
    }

    /// The same scenario with controller `name` (`<name>.fmu`) in instance `instance`: the
    /// instance's parameters are kept where the new FMU has them too (`parameters_if_present`:
    /// the common parameters of the two FMUs, found from the new one's variables when the plan
    /// is compiled), and the scenario's `[controller_parameters.<name>]` are added.
    /// The controller the instance `ctrl` runs: its FMU file's name without `.fmu`.
    pub fn controller(&self) -> Option<String> {
        self.fmu.iter().find(|f| f.name == "ctrl").and_then(|f| f.path.file_stem()).map(|s| s.to_string_lossy().into_owned())
    }

    pub fn with_controller(&self, instance: &str, name: &str) -> Result<Scenario, String> {
        if name.is_empty() || name.contains(['/', '\\']) {
            return Err(format!("controller '{name}' must be a plain name (its FMU is <name>.fmu in the FMU folder)"));
        }
        if self.unpacked.is_some() {
            return Err(format!(
                "controller '{name}': a controller swap is not supported for an SSP archive (its FMUs are the archive's); export the scenario with `quadsim export-ssp SCENARIO --controller {name}` instead"
            ));
        }
        let mut s = self.clone();
        let spec = s
            .system
            .fmu
            .iter_mut()
            .find(|f| f.name == instance)
            .ok_or_else(|| format!("scenario '{}' has no instance '{instance}' to put controller '{name}' in", self.name))?;
        let dir = spec.path.parent().map(Path::to_path_buf).unwrap_or_default();
        spec.path = dir.join(format!("{name}.fmu"));
        let kept = std::mem::take(&mut spec.parameters);
        spec.parameters_if_present.extend(kept);
        if let Some(extra) = self.controller_parameters.get(name) {
            for (k, v) in extra {
                spec.parameters_if_present.remove(k);
                spec.parameters.insert(k.clone(), v.clone());
            }
        }
        Ok(s)
    }
}

/// Built-in scenarios: (name, TOML text).
pub const BUILTIN: &[(&str, &str)] = &[
    ("default", include_str!("../scenarios/default.toml")),
    ("default-sensed", include_str!("../scenarios/default-sensed.toml")),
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
    ("ch4-sensed", include_str!("../scenarios/ch4-sensed.toml")),
    ("ch4-wind", include_str!("../scenarios/ch4-wind.toml")),
    ("ch4-mismatch", include_str!("../scenarios/ch4-mismatch.toml")),
    ("ch4-qnmpc", include_str!("../scenarios/ch4-qnmpc.toml")),
    ("ch4-qnmpc-nominal", include_str!("../scenarios/ch4-qnmpc-nominal.toml")),
    ("recovery", include_str!("../scenarios/recovery.toml")),
];

/// Bases the built-ins extend (not runnable alone): (name, TOML text).
pub const BASES: &[(&str, &str)] = &[
    ("loop-core", include_str!("../scenarios/base/loop-core.toml")),
    ("loop", include_str!("../scenarios/base/loop.toml")),
    ("sensed", include_str!("../scenarios/base/sensed.toml")),
    ("rotor-speeds", include_str!("../scenarios/base/rotor-speeds.toml")),
    ("ideal-actuators", include_str!("../scenarios/base/ideal-actuators.toml")),
    ("wind", include_str!("../scenarios/base/wind.toml")),
    ("ch3-disturbances", include_str!("../scenarios/base/ch3-disturbances.toml")),
];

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
    fn the_study_keys_are_checked() {
        let base = Path::new(".");
        let one = "[[fmu]]\nname='a'\npath='a.fmu'";
        let e = Scenario::parse(&format!("name='x'\nstop=1\nbogus=3\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("bogus"), "{e}");
        let e = Scenario::parse(&format!("name='x'\nstop=1\ncontrolers=['pid']\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("did you mean 'controllers'"), "{e}");
        // a misspelled controller table is an error, with the likely name
        let e = Scenario::parse(&format!("name='x'\nstop=1\ncontrollers=['nmpc']\n[controller_parameters.nmcp]\nN=3\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("did you mean 'nmpc'"), "{e}");
        let e = Scenario::parse(&format!("name='x'\nstop=1\n[metrics]\nposition=['a.x']\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("metrics.position needs 3"), "{e}");
        let e = Scenario::parse(&format!("name='x'\nstop=1\n[loss]\ntilt_deg=200\n{one}"), "t", base).unwrap_err();
        assert!(e.contains("[loss]"), "{e}");
    }

    #[test]
    fn a_swapped_controller_keeps_the_parameters_both_fmus_may_have() {
        let s = Scenario::load("ch4-nominal").unwrap();
        let n = s.with_controller("ctrl", "nmpc").unwrap();
        let ctrl = n.fmu.iter().find(|f| f.name == "ctrl").unwrap();
        assert!(ctrl.path.ends_with("nmpc.fmu"));
        // the cascade's own parameters are only set where nmpc.fmu has them; the scenario's
        // [controller_parameters.nmpc] are set for sure
        assert!(ctrl.parameters_if_present.contains_key("trajectory"));
        assert_eq!(ctrl.parameters.get("input_set"), Some(&Value::Int(2)));
        assert!(s.with_controller("ctrl", "../x").is_err());
        assert!(s.with_controller("nope", "pid").is_err());
    }
}
