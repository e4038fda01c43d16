//! The model description: what the master reads from `modelDescription.xml` (FMI 2.0), with
//! quick-xml (units, ranges, start values and the ModelStructure dependencies, where an absent
//! `dependencies` attribute means "every input" and an empty one "none").

use std::collections::HashMap;

/// Data type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl VarType {
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
        }
    }
}

/// One scalar variable as the model description declares it.
#[derive(Clone, Debug)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub causality: Causality,
    /// As declared (`continuous` when absent).
    pub variability: Variability,
    pub ty: VarType,
    pub unit: Option<String>,
    pub start: Option<String>,
    pub description: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// What the master needs from a model description.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    pub model_name: String,
    pub identifier: String,
    pub guid: String,
    pub fmi_version: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    pub default_step: Option<f64>,
    pub can_get_set_state: bool,
    pub variables: Vec<VarInfo>,
    pub units: Vec<String>,
    /// The `BaseUnit` exponents and factor of each unit (`("m", "1"), ("s", "-2")`), as declared.
    pub base_units: HashMap<String, Vec<(String, String)>>,
    by_name: HashMap<String, usize>,
    /// For each output (index into `variables`): the inputs it depends on directly (indices into
    /// `variables`), from ModelStructure. `None` = not declared, which the standard reads as
    /// "depends on every input".
    output_dependencies: HashMap<usize, Option<Vec<usize>>>,
    /// Outputs listed in ModelStructure/Outputs (indices into `variables`).
    pub structure_outputs: Vec<usize>,
}

impl ModelInfo {
    /// Built by this workspace's export layer (`generationTool="fmi2-export <version>"`): the
    /// bundle's own FMUs, which run in the master's process unless told otherwise.
    pub fn is_from_this_workspace(&self) -> bool {
        self.generation_tool.as_deref().is_some_and(|g| g.starts_with("fmi2-export "))
    }

    pub fn variable(&self, name: &str) -> Option<&VarInfo> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    pub fn index(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// Inputs (indices into `variables`) that output `output` depends on directly.
    pub fn feedthrough_inputs(&self, output: usize) -> Vec<usize> {
        let all_inputs = || (0..self.variables.len()).filter(|&i| self.variables[i].causality == Causality::Input).collect();
        match self.output_dependencies.get(&output) {
            Some(Some(deps)) => deps.iter().copied().filter(|&i| self.variables[i].causality == Causality::Input).collect(),
            Some(None) | None => all_inputs(),
        }
    }
}

/// Causality and variability: the vocabulary of modelDescription.xml the export layer writes
/// with (FMI 2.0 §2.2.7).
pub use fmi2_sys::schema::{Causality, Variability};

fn attrs(e: &quick_xml::events::BytesStart<'_>) -> Result<HashMap<String, String>, String> {
    let mut m = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("modelDescription.xml: {e}"))?;
        let v = a.normalized_value(quick_xml::XmlVersion::Implicit1_0).map_err(|e| format!("modelDescription.xml: {e}"))?.into_owned();
        m.insert(a.key.0.to_string(), v);
    }
    Ok(m)
}

fn num<T: std::str::FromStr>(m: &HashMap<String, String>, key: &str, what: &str) -> Result<Option<T>, String> {
    match m.get(key) {
        None => Ok(None),
        Some(v) => v.trim().parse().map(Some).map_err(|_| format!("{what}: attribute {key}=\"{v}\" is not a number")),
    }
}

/// Parse and check a model description (the text of `modelDescription.xml`).
///
/// This reads the XML directly with quick-xml: the `fmi` crate's schema drops the units, ranges
/// and the difference between an absent `dependencies` attribute (depends on every input) and an
/// empty one (depends on none), which the master needs.
pub fn parse_model_description(xml: &str) -> Result<ModelInfo, String> {
    let found = Found::read(xml)?;
    let root = found.root.ok_or("no <fmiModelDescription> element")?;
    let fmi_version = root.get("fmiVersion").cloned().unwrap_or_default();
    if fmi_version != "2.0" {
        return Err(format!("fmiVersion is \"{fmi_version}\", expected \"2.0\" (this master imports FMI 2.0 only)"));
    }
    let cs = found.cs.ok_or("the FMU has no <CoSimulation> element (Model Exchange only?)")?;
    let identifier = cs.get("modelIdentifier").cloned().ok_or("<CoSimulation> has no modelIdentifier")?;
    let by_name = names(&found.variables)?;
    let (structure_outputs, output_dependencies) = structure(found.outputs, found.variables.len())?;
    Ok(ModelInfo {
        model_name: root.get("modelName").cloned().unwrap_or_default(),
        identifier,
        guid: root.get("guid").cloned().ok_or("<fmiModelDescription> has no guid")?,
        fmi_version,
        description: root.get("description").cloned(),
        generation_tool: root.get("generationTool").cloned(),
        default_step: found.default_step,
        can_get_set_state: cs.get("canGetAndSetFMUstate").map(|v| v == "true").unwrap_or(false),
        variables: found.variables,
        units: found.units,
        base_units: found.base_units,
        by_name,
        output_dependencies,
        structure_outputs,
    })
}

/// An output of ModelStructure/Outputs as declared: its index (1-based) and dependencies.
type DeclaredOutput = (usize, Option<Vec<usize>>);

/// What [`parse_model_description`] reads from the elements, before it checks the whole.
#[derive(Default)]
struct Found {
    root: Option<HashMap<String, String>>,
    cs: Option<HashMap<String, String>>,
    default_step: Option<f64>,
    units: Vec<String>,
    base_units: HashMap<String, Vec<(String, String)>>,
    variables: Vec<VarInfo>,
    outputs: Vec<DeclaredOutput>,
}

impl Found {
    /// One pass over the XML events.
    fn read(xml: &str) -> Result<Found, String> {
        use quick_xml::events::Event;
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut found = Found::default();
        let mut current: Option<HashMap<String, String>> = None;
        let mut in_outputs = false;
        loop {
            let ev = reader.read_event().map_err(|e| format!("modelDescription.xml is not well-formed XML: {e}"))?;
            let (e, empty) = match &ev {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    match e.name().0 {
                        "Outputs" => in_outputs = false,
                        "ScalarVariable" => {
                            if let Some(sv) = current.take() {
                                return Err(format!("ScalarVariable '{}' has no type element", sv.get("name").cloned().unwrap_or_default()));
                            }
                        }
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            match e.name().0 {
                "Outputs" if !empty => in_outputs = true,
                "ScalarVariable" => current = Some(attrs(e)?),
                "Real" | "Integer" | "Boolean" | "String" | "Enumeration" if current.is_some() => {
                    let sv = current.take().unwrap_or_default();
                    found.variables.push(scalar_variable(&sv, e)?);
                }
                "Unknown" if in_outputs => found.outputs.push(unknown(e)?),
                _ => found.element(e)?,
            }
        }
        Ok(found)
    }

    /// The elements outside the variables and the outputs.
    fn element(&mut self, e: &quick_xml::events::BytesStart<'_>) -> Result<(), String> {
        match e.name().0 {
            "fmiModelDescription" => self.root = Some(attrs(e)?),
            "CoSimulation" => self.cs = Some(attrs(e)?),
            "DefaultExperiment" => self.default_step = num::<f64>(&attrs(e)?, "stepSize", "DefaultExperiment")?,
            "Unit" => {
                if let Some(n) = attrs(e)?.get("name") {
                    self.units.push(n.clone());
                }
            }
            "BaseUnit" if !self.units.is_empty() => {
                let mut a: Vec<(String, String)> = attrs(e)?.into_iter().collect();
                a.sort();
                self.base_units.insert(self.units[self.units.len() - 1].clone(), a);
            }
            _ => {}
        }
        Ok(())
    }
}

/// A ScalarVariable (its attributes `sv`) and its type element `e`.
fn scalar_variable(sv: &HashMap<String, String>, e: &quick_xml::events::BytesStart<'_>) -> Result<VarInfo, String> {
    let name = sv.get("name").cloned().ok_or("a ScalarVariable has no name")?;
    let what = format!("variable '{name}'");
    let vr = num::<u32>(sv, "valueReference", &what)?.ok_or(format!("{what} has no valueReference"))?;
    let causality = match sv.get("causality") {
        None => Causality::Local,
        Some(c) => Causality::parse(c).ok_or(format!("{what}: unknown causality '{c}'"))?,
    };
    let ty = match e.name().0 {
        "Real" => VarType::Real,
        "Integer" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        _ => VarType::Enumeration,
    };
    let t = attrs(e)?;
    Ok(VarInfo {
        name,
        vr,
        causality,
        variability: match sv.get("variability") {
            None => Variability::Continuous,
            Some(v) => Variability::parse(v).ok_or(format!("{what}: unknown variability '{v}'"))?,
        },
        ty,
        unit: t.get("unit").cloned(),
        start: t.get("start").cloned(),
        description: sv.get("description").cloned(),
        min: num(&t, "min", &what)?,
        max: num(&t, "max", &what)?,
    })
}

/// An `<Unknown>` of ModelStructure/Outputs.
fn unknown(e: &quick_xml::events::BytesStart<'_>) -> Result<DeclaredOutput, String> {
    let a = attrs(e)?;
    let index = num::<usize>(&a, "index", "ModelStructure")?.ok_or("ModelStructure: <Unknown> without index")?;
    let deps = match a.get("dependencies") {
        None => None,
        Some(v) => {
            Some(v.split_whitespace().map(str::parse).collect::<Result<Vec<usize>, _>>().map_err(|_| format!("ModelStructure: bad dependencies list '{v}'"))?)
        }
    };
    Ok((index, deps))
}

/// Variable names to indices; a name declared twice is refused.
fn names(variables: &[VarInfo]) -> Result<HashMap<String, usize>, String> {
    let mut by_name = HashMap::new();
    for (i, v) in variables.iter().enumerate() {
        if by_name.insert(v.name.clone(), i).is_some() {
            return Err(format!("variable name '{}' is declared twice", v.name));
        }
    }
    Ok(by_name)
}

/// ModelStructure's outputs (0-based) and each one's dependencies (`None`: undeclared).
type Structure = (Vec<usize>, HashMap<usize, Option<Vec<usize>>>);

/// ModelStructure's outputs, checked against the `n` variables.
fn structure(outputs: Vec<DeclaredOutput>, n: usize) -> Result<Structure, String> {
    let mut output_dependencies = HashMap::new();
    let mut structure_outputs = Vec::new();
    for (index, deps) in outputs {
        if index == 0 || index > n {
            return Err(format!("ModelStructure lists output index {index}, but there are {n} variables"));
        }
        let deps = match deps {
            Some(d) => {
                if let Some(&bad) = d.iter().find(|&&j| j == 0 || j > n) {
                    return Err(format!("ModelStructure: output {index} depends on index {bad}, out of range"));
                }
                Some(d.into_iter().map(|j| j - 1).collect())
            }
            None => None,
        };
        structure_outputs.push(index - 1);
        output_dependencies.insert(index - 1, deps);
    }
    Ok((structure_outputs, output_dependencies))
}
