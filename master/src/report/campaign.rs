//! The report's campaign as data (`master/campaign/thesis.toml`): which runs, with which
//! settings and gains, the Monte-Carlo sweeps, and the thesis' reference numbers.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::scenario::Value;

/// The campaign file, compiled in.
pub const THESIS: &str = include_str!("../../campaign/thesis.toml");
/// The thesis' gains per controller (one source, shared with the controllers' tests).
pub const THESIS_GAINS: &str = include_str!("../../../fmu-controllers/thesis_gains.toml");

/// One block of runs: a scenario with each of its controllers, in one variant.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunBlock {
    pub scenario: String,
    pub controllers: Vec<String>,
    /// "" for the scenario as written.
    #[serde(default)]
    pub variant: String,
    /// Parameter settings `instance.name = value`.
    #[serde(default)]
    pub set: BTreeMap<String, Value>,
    /// `"thesis"`: add the controller's table of `thesis_gains.toml` (as `ctrl.<name>`).
    #[serde(default)]
    pub gains: Option<String>,
    /// The plots (file stems, e.g. `"position"`) kept beside the document and linked from it;
    /// every run's full set goes to the plots folder only.
    #[serde(default)]
    pub figures: Vec<String>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarlo {
    pub scenario: String,
    #[serde(default)]
    pub variant: String,
    #[serde(default)]
    pub set: BTreeMap<String, Value>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thesis {
    /// Table 3.2: trajectory, controller, RMSE% of x, y, z, psi.
    pub table_3_2: Vec<(String, String, f64, f64, f64, f64)>,
    /// Table 3.3: case, controller, CSE (4), CEE (4), time ms, PRMSE cm, ARMSE deg.
    pub table_3_3: Vec<Vec<toml::Value>>,
}

/// One row of Table 3.3.
pub struct Row33 {
    pub case: String,
    pub controller: String,
    pub cse: [f64; 4],
    pub cee: [f64; 4],
    pub time_ms: f64,
    pub prmse_cm: f64,
    pub armse_deg: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Campaign {
    pub runs: Vec<RunBlock>,
    pub monte_carlo: Vec<MonteCarlo>,
    /// Every controller on measurements over a grid of noise and latency.
    #[serde(default)]
    pub sensing: Option<super::sensing::Sensing>,
    pub thesis: Thesis,
}

/// One run of the report.
#[derive(Clone, Debug)]
pub struct Case {
    pub scenario: String,
    pub controller: String,
    pub variant: String,
    pub set: Vec<(String, Value)>,
    /// The plots kept beside the document (file stems).
    pub figures: Vec<String>,
}

impl Case {
    /// Is the plot `file` (`"position.svg"`) one the document keeps and links?
    pub fn keeps(&self, file: &str) -> bool {
        self.figures.iter().any(|f| file.strip_suffix(".svg") == Some(f.as_str()))
    }

    pub fn dir_name(&self) -> String {
        if self.variant.is_empty() {
            format!("{}-{}", self.scenario, self.controller)
        } else {
            format!("{}-{}-{}", self.scenario, self.controller, self.variant)
        }
    }
}

impl Campaign {
    pub fn load() -> Result<Campaign, String> {
        toml::from_str(THESIS).map_err(|e| format!("master/campaign/thesis.toml: {e}"))
    }

    /// The thesis' gains of `controller` as settings of the instance `ctrl`.
    pub fn thesis_gains(controller: &str) -> Result<Vec<(String, Value)>, String> {
        let t: toml::Table = toml::from_str(THESIS_GAINS).map_err(|e| format!("thesis_gains.toml: {e}"))?;
        let table = t.get(controller).and_then(|v| v.as_table()).ok_or_else(|| format!("thesis_gains.toml has no table [{controller}]"))?;
        table
            .iter()
            .map(|(k, v)| {
                v.as_float().map(|x| (format!("ctrl.{k}"), Value::Float(x))).ok_or_else(|| format!("thesis_gains.toml: [{controller}] {k} is not a number"))
            })
            .collect()
    }

    /// Every run, in the campaign's order.
    pub fn cases(&self) -> Result<Vec<Case>, String> {
        let mut out = Vec::new();
        for b in &self.runs {
            for c in &b.controllers {
                let mut set: Vec<(String, Value)> = b.set.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
                match b.gains.as_deref() {
                    None => {}
                    Some("thesis") => set.extend(Self::thesis_gains(c)?),
                    Some(other) => return Err(format!("campaign: gains = '{other}' is not known (only \"thesis\")")),
                }
                out.push(Case { scenario: b.scenario.clone(), controller: c.clone(), variant: b.variant.clone(), set, figures: b.figures.clone() });
            }
        }
        Ok(out)
    }

    pub fn table_3_3(&self) -> Result<Vec<Row33>, String> {
        self.thesis
            .table_3_3
            .iter()
            .map(|r| {
                let s = |i: usize| r.get(i).and_then(|v| v.as_str()).map(String::from).ok_or("campaign: table_3_3 needs case and controller names first");
                let f = |i: usize| r.get(i).and_then(|v| v.as_float()).ok_or("campaign: table_3_3 needs 11 numbers");
                Ok(Row33 {
                    case: s(0)?,
                    controller: s(1)?,
                    cse: [f(2)?, f(3)?, f(4)?, f(5)?],
                    cee: [f(6)?, f(7)?, f(8)?, f(9)?],
                    time_ms: f(10)?,
                    prmse_cm: f(11)?,
                    armse_deg: f(12)?,
                })
            })
            .collect::<Result<_, &str>>()
            .map_err(String::from)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_campaign_parses_and_names_built_in_scenarios() {
        let c = Campaign::load().unwrap();
        let cases = c.cases().unwrap();
        assert!(cases.len() > 60, "{}", cases.len());
        for case in &cases {
            let s = crate::scenario::Scenario::load(&case.scenario).unwrap();
            assert!(s.controllers.contains(&case.controller), "{} does not list {}", case.scenario, case.controller);
        }
        assert_eq!(c.table_3_3().unwrap().len(), 6);
        // the sensing study names sensed scenarios with every controller
        let study = c.sensing.as_ref().expect("a [sensing] study");
        for name in &study.scenarios {
            let s = crate::scenario::Scenario::load(name).unwrap();
            assert_eq!(s.controllers.len(), 7, "{name}");
            assert!(s.fmu.iter().any(|f| f.name == "est"), "{name} has no estimator");
        }
        assert_eq!(Campaign::thesis_gains("dsmc").unwrap().len(), 18);
    }
}
