//! Importing any FMI 2.0 Co-Simulation FMU: unpack safely, read the model description, check it,
//! and instantiate slaves through the `fmi` crate.
//!
//! What is checked before any code of the FMU runs (each failure is one error naming the file):
//! - the file exists and is a zip archive;
//! - no entry escapes the extraction folder (`../x`, absolute paths; "zip slip");
//! - `modelDescription.xml` exists, parses, says `fmiVersion="2.0"` and has `<CoSimulation>`;
//! - `binaries/linux64/<modelIdentifier>.so` exists.
//!
//! At instantiation `fmi2GetVersion` must be "2.0" and `fmi2GetTypesPlatform` "default"; the FMU
//! itself checks the GUID and returns NULL on a mismatch, which is reported with its log message.
//!
//! The unpacked folder is owned by [`FmuFile`]; every [`Slave`] borrows it, so the folder cannot
//! be deleted while an instance still runs (the `fmi` crate would delete it on drop).

use std::collections::HashMap;
use std::fs::File;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiInstance};

use crate::logging;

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
    pub variability: String,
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
    by_name: HashMap<String, usize>,
    /// For each output (index into `variables`): the inputs it depends on directly (indices into
    /// `variables`), from ModelStructure. `None` = not declared, which the standard reads as
    /// "depends on every input".
    output_dependencies: HashMap<usize, Option<Vec<usize>>>,
    /// Outputs listed in ModelStructure/Outputs (indices into `variables`).
    pub structure_outputs: Vec<usize>,
}

impl ModelInfo {
    pub fn variable(&self, name: &str) -> Option<&VarInfo> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    pub fn index(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// Inputs (indices into `variables`) that output `output` depends on directly.
    pub fn feedthrough_inputs(&self, output: usize) -> Vec<usize> {
        let all_inputs = || {
            (0..self.variables.len()).filter(|&i| self.variables[i].causality == Causality::Input).collect()
        };
        match self.output_dependencies.get(&output) {
            Some(Some(deps)) => deps.iter().copied().filter(|&i| self.variables[i].causality == Causality::Input).collect(),
            Some(None) | None => all_inputs(),
        }
    }
}

/// An FMU unpacked into a temporary folder, with its parsed description.
pub struct FmuFile {
    pub path: PathBuf,
    pub info: ModelInfo,
    import: Fmi2Import,
}

fn err(path: &Path, msg: impl std::fmt::Display) -> String {
    format!("{}: {msg}", path.display())
}

/// Causality of a scalar variable (FMI 2.0 §2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    fn parse(s: &str) -> Option<Causality> {
        Some(match s {
            "parameter" => Causality::Parameter,
            "calculatedParameter" => Causality::CalculatedParameter,
            "input" => Causality::Input,
            "output" => Causality::Output,
            "local" => Causality::Local,
            "independent" => Causality::Independent,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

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
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut root: Option<HashMap<String, String>> = None;
    let mut cs: Option<HashMap<String, String>> = None;
    let mut default_step = None;
    let mut units = Vec::new();
    let mut variables: Vec<VarInfo> = Vec::new();
    let mut current: Option<HashMap<String, String>> = None;
    let mut in_outputs = false;
    let mut outputs: Vec<(usize, Option<Vec<usize>>)> = Vec::new();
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
            "fmiModelDescription" => root = Some(attrs(e)?),
            "CoSimulation" => cs = Some(attrs(e)?),
            "DefaultExperiment" => default_step = num::<f64>(&attrs(e)?, "stepSize", "DefaultExperiment")?,
            "Unit" => {
                if let Some(n) = attrs(e)?.get("name") {
                    units.push(n.clone());
                }
            }
            "Outputs" if !empty => in_outputs = true,
            "ScalarVariable" => current = Some(attrs(e)?),
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" if current.is_some() => {
                let sv = current.take().unwrap();
                let name = sv.get("name").cloned().ok_or("a ScalarVariable has no name")?;
                let what = format!("variable '{name}'");
                let vr = num::<u32>(&sv, "valueReference", &what)?.ok_or(format!("{what} has no valueReference"))?;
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
                variables.push(VarInfo {
                    name,
                    vr,
                    causality,
                    variability: sv.get("variability").cloned().unwrap_or_else(|| "continuous".into()),
                    ty,
                    unit: t.get("unit").cloned(),
                    start: t.get("start").cloned(),
                    description: sv.get("description").cloned(),
                    min: num(&t, "min", &what)?,
                    max: num(&t, "max", &what)?,
                });
            }
            "Unknown" if in_outputs => {
                let a = attrs(e)?;
                let index = num::<usize>(&a, "index", "ModelStructure")?.ok_or("ModelStructure: <Unknown> without index")?;
                let deps = match a.get("dependencies") {
                    None => None,
                    Some(v) => Some(
                        v.split_whitespace()
                            .map(str::parse)
                            .collect::<Result<Vec<usize>, _>>()
                            .map_err(|_| format!("ModelStructure: bad dependencies list '{v}'"))?,
                    ),
                };
                outputs.push((index, deps));
            }
            _ => {}
        }
    }
    let root = root.ok_or("no <fmiModelDescription> element")?;
    let fmi_version = root.get("fmiVersion").cloned().unwrap_or_default();
    if fmi_version != "2.0" {
        return Err(format!("fmiVersion is \"{fmi_version}\", expected \"2.0\" (this master imports FMI 2.0 only)"));
    }
    let cs = cs.ok_or("the FMU has no <CoSimulation> element (Model Exchange only?)")?;
    let identifier = cs.get("modelIdentifier").cloned().ok_or("<CoSimulation> has no modelIdentifier")?;
    let mut by_name = HashMap::new();
    for (i, v) in variables.iter().enumerate() {
        if by_name.insert(v.name.clone(), i).is_some() {
            return Err(format!("variable name '{}' is declared twice", v.name));
        }
    }
    let n = variables.len();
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
    Ok(ModelInfo {
        model_name: root.get("modelName").cloned().unwrap_or_default(),
        identifier,
        guid: root.get("guid").cloned().ok_or("<fmiModelDescription> has no guid")?,
        fmi_version,
        description: root.get("description").cloned(),
        generation_tool: root.get("generationTool").cloned(),
        default_step,
        can_get_set_state: cs.get("canGetAndSetFMUstate").map(|v| v == "true").unwrap_or(false),
        variables,
        units,
        by_name,
        output_dependencies,
        structure_outputs,
    })
}

/// A zip entry name that stays inside the extraction folder: relative, no `..` component, no
/// drive letter or backslash tricks. (The zip crate's own `enclosed_name` turns an absolute path
/// into a relative one; such an archive is refused here instead.)
pub fn safe_entry_name(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('/')
        && !name.starts_with('\\')
        && !name.contains('\0')
        && !name.as_bytes().get(1).is_some_and(|&b| b == b':')
        && !name.split(['/', '\\']).any(|c| c == "..")
}

/// The platform folder this master loads binaries from.
pub const PLATFORM: &str = "linux64";

impl FmuFile {
    /// Open, check and unpack `path`.
    pub fn open(path: &Path) -> Result<FmuFile, String> {
        let file = File::open(path).map_err(|e| err(path, format!("cannot open the FMU: {e}")))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| err(path, format!("not a zip archive (an FMU must be one): {e}")))?;
        for i in 0..archive.len() {
            let entry = archive.by_index_raw(i).map_err(|e| err(path, format!("corrupt zip entry {i}: {e}")))?;
            if !safe_entry_name(entry.name()) || entry.enclosed_name().is_none() {
                return Err(err(path, format!("zip entry '{}' escapes the extraction folder; refusing to unpack", entry.name())));
            }
        }
        let xml = {
            let mut f = archive
                .by_name("modelDescription.xml")
                .map_err(|_| err(path, "no modelDescription.xml at the top of the archive"))?;
            let mut s = String::new();
            std::io::Read::read_to_string(&mut f, &mut s).map_err(|e| err(path, format!("modelDescription.xml: {e}")))?;
            s
        };
        let info = parse_model_description(&xml).map_err(|e| err(path, e))?;
        let binary = format!("binaries/{PLATFORM}/{}.so", info.identifier);
        if archive.by_name(&binary).is_err() {
            let found: Vec<String> =
                archive.file_names().filter(|n| n.starts_with("binaries/")).map(String::from).collect();
            return Err(err(
                path,
                format!("no {binary} in the archive (binaries found: {})", if found.is_empty() { "none".into() } else { found.join(", ") }),
            ));
        }
        let dir = tempfile::Builder::new().prefix("quadsim-fmu").tempdir().map_err(|e| err(path, format!("temporary folder: {e}")))?;
        archive.extract(dir.path()).map_err(|e| err(path, format!("unpacking: {e}")))?;
        let import = <Fmi2Import as FmiImport>::new(dir, &xml).map_err(|e| err(path, e))?;
        Ok(FmuFile { path: path.to_path_buf(), info, import })
    }

    /// The unpacked binary.
    pub fn library_path(&self) -> Result<PathBuf, String> {
        Ok(self.import.archive_path().join("binaries").join(PLATFORM).join(format!("{}.so", self.info.identifier)))
    }

    /// Create a Co-Simulation instance and check the binary's version strings.
    pub fn instantiate(&self, instance_name: &str) -> Result<Slave<'_>, String> {
        logging::clear_last_error(instance_name);
        let inst = self.import.instantiate_cs(instance_name, false, false).map_err(|e| {
            let why = logging::take_last_error(instance_name).map(|m| format!(": {m}")).unwrap_or_default();
            format!("{}: instance '{instance_name}': fmi2Instantiate failed ({e}){why}", self.path.display())
        })?;
        let version = Common::get_version(&inst).to_string();
        if version != "2.0" {
            return Err(err(&self.path, format!("fmi2GetVersion returned \"{version}\", expected \"2.0\"")));
        }
        let platform = Common::get_types_platform(&inst).to_string();
        if platform != "default" {
            return Err(err(&self.path, format!("fmi2GetTypesPlatform returned \"{platform}\", expected \"default\"")));
        }
        Ok(Slave { file: self, name: instance_name.to_string(), inst })
    }
}

/// One running instance of an FMU.
pub struct Slave<'a> {
    pub file: &'a FmuFile,
    pub name: String,
    inst: InstanceCS,
}

/// The call that failed, for error messages.
fn status_error(slave: &Slave<'_>, call: &str, e: fmi::fmi2::Fmi2Error, t: f64) -> String {
    let why = logging::take_last_error(&slave.name).map(|m| format!(": {m}")).unwrap_or_default();
    format!(
        "{}: instance '{}': {call} returned {} at t = {t} s{why}",
        slave.file.path.display(),
        slave.name,
        match e {
            fmi::fmi2::Fmi2Error::Discard => "fmi2Discard".to_string(),
            fmi::fmi2::Fmi2Error::Error => "fmi2Error".to_string(),
            fmi::fmi2::Fmi2Error::Fatal => "fmi2Fatal".to_string(),
            other => other.to_string(),
        }
    )
}

impl Slave<'_> {
    pub fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        FmiInstance::enter_initialization_mode(&mut self.inst, None, start, stop)
            .map(|_| ())
            .map_err(|e| status_error(self, "fmi2SetupExperiment/fmi2EnterInitializationMode", e, start))
    }

    pub fn exit_initialization(&mut self, t: f64) -> Result<(), String> {
        FmiInstance::exit_initialization_mode(&mut self.inst)
            .map(|_| ())
            .map_err(|e| status_error(self, "fmi2ExitInitializationMode", e, t))
    }

    pub fn terminate(&mut self) -> Result<(), String> {
        FmiInstance::terminate(&mut self.inst).map(|_| ()).map_err(|e| status_error(self, "fmi2Terminate", e, f64::NAN))
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        CoSimulation::do_step(&self.inst, t, h, true).map(|_| ()).map_err(|e| status_error(self, "fmi2DoStep", e, t))
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64], t: f64) -> Result<(), String> {
        Common::get_real(&mut self.inst, vrs, out).map(|_| ()).map_err(|e| status_error(self, "fmi2GetReal", e, t))
    }

    pub fn set_real(&mut self, vrs: &[u32], v: &[f64], t: f64) -> Result<(), String> {
        Common::set_real(&mut self.inst, vrs, v).map(|_| ()).map_err(|e| status_error(self, "fmi2SetReal", e, t))
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32], t: f64) -> Result<(), String> {
        Common::get_integer(&mut self.inst, vrs, out).map(|_| ()).map_err(|e| status_error(self, "fmi2GetInteger", e, t))
    }

    pub fn set_integer(&mut self, vrs: &[u32], v: &[i32], t: f64) -> Result<(), String> {
        Common::set_integer(&mut self.inst, vrs, v).map(|_| ()).map_err(|e| status_error(self, "fmi2SetInteger", e, t))
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32], t: f64) -> Result<(), String> {
        Common::get_boolean(&mut self.inst, vrs, out).map(|_| ()).map_err(|e| status_error(self, "fmi2GetBoolean", e, t))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], v: &[i32], t: f64) -> Result<(), String> {
        Common::set_boolean(&mut self.inst, vrs, v).map(|_| ()).map_err(|e| status_error(self, "fmi2SetBoolean", e, t))
    }
}
