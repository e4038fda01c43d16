//! Writing an SSP archive from a compiled plan (module docs of [`super`]).

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use super::xml::{esc, real};
use super::{ANNOTATION, OMS_ANNOTATION, OMS_NAMESPACE, OSP_ANNOTATION, SIGNAL_ALWAYS, SIGNAL_TERMS, SSD, STRUCTURAL_KEYS};
use crate::import::{Causality, ModelInfo, VarType};
use crate::scenario::{Order, Scenario};
use crate::signals::{Shape, Source};
use crate::sim::Plan;
use crate::Error;

/// What the export needs besides the plan.
pub struct ExportOptions<'a> {
    /// The scenario the plan was compiled from (name, description, record list).
    pub scenario: &'a Scenario,
    pub order: Order,
    pub seed: u64,
    /// The `signal` FMU, needed when an input is driven by a time-varying signal.
    pub signal_fmu: Option<&'a Path>,
    /// The application's own scenario keys, kept in the annotation (structural keys are dropped).
    pub application: toml::Table,
    /// `generationTool` of the SSD.
    pub tool: &'a str,
}

/// What was written.
#[derive(Debug)]
pub struct Exported {
    pub components: usize,
    pub connections: usize,
    pub parameters: usize,
    /// Inputs exported as start values (constant signals).
    pub constant_inputs: Vec<String>,
    /// Inputs driven by an added `signal` FMU instance.
    pub signal_inputs: Vec<String>,
}

/// One component of the SSD.
struct Component {
    name: String,
    /// Index into `files`.
    file: usize,
    /// (variable, type, value) in the order they are set.
    values: Vec<(String, VarType, f64)>,
    /// Inputs a connection drives (declared as connectors).
    driven_inputs: BTreeSet<String>,
}

fn typed(ty: VarType, x: f64) -> (&'static str, String) {
    match ty {
        VarType::Real => ("Real", real(x)),
        VarType::Boolean => ("Boolean", (x != 0.0).to_string()),
        _ => ("Integer", format!("{}", x as i64)),
    }
}

fn type_element(ty: VarType, unit: Option<&str>) -> String {
    match (ty, unit) {
        (VarType::Real, Some(u)) if !u.is_empty() => format!("<ssc:Real unit=\"{}\"/>", esc(u)),
        (VarType::Real, _) => "<ssc:Real/>".into(),
        (VarType::Integer | VarType::Enumeration, _) => "<ssc:Integer/>".into(),
        (VarType::Boolean, _) => "<ssc:Boolean/>".into(),
        (VarType::String, _) => "<ssc:String/>".into(),
    }
}

/// A file-system-safe, unique stem for `name`.
fn stem(name: &str, taken: &mut BTreeSet<String>) -> String {
    let base: String = name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' || c == '-' { c } else { '_' }).collect();
    let base = if base.is_empty() { "x".to_string() } else { base };
    let mut s = base.clone();
    let mut n = 2;
    while !taken.insert(s.clone()) {
        s = format!("{base}-{n}");
        n += 1;
    }
    s
}

/// The `signal` FMU parameters of one driven input, or why it has no SSP form.
fn signal_terms(input: &str, parts: &[Source]) -> Result<Vec<(String, f64)>, String> {
    if parts.len() > SIGNAL_TERMS {
        return Err(format!("[[input]] '{input}' adds {} signals; an SSP export carries at most {SIGNAL_TERMS} per input", parts.len()));
    }
    let mut out = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let k = i + 1;
        let mut set = |n: &str, x: f64| out.push((format!("{n}[{k}]"), x));
        match p {
            Source::Constant(v) => set("offset", *v),
            Source::Windowed { start, end, outside, shape } => {
                if start.is_finite() {
                    set("start", *start);
                }
                if end.is_finite() {
                    set("end", *end);
                }
                if *outside != 0.0 {
                    set("outside", *outside);
                }
                match *shape {
                    Shape::Level(v) => set("offset", v),
                    Shape::Sine { amplitude, omega, phase, offset } => {
                        set("offset", offset);
                        set("amplitude", amplitude);
                        set("omega", omega);
                        set("phase", phase);
                    }
                }
            }
            Source::Table { .. } => {
                return Err(format!(
                    "[[input]] '{input}': a table signal has no SSP form (an SSP archive would need a table FMU); drive the input from an FMU or replace the table before exporting"
                ))
            }
        }
    }
    for (_, x) in &out {
        if x.abs() >= SIGNAL_ALWAYS {
            return Err(format!("[[input]] '{input}': a value of {x} is beyond what the signal FMU represents"));
        }
    }
    Ok(out)
}

/// Write `plan` as an SSP archive at `out` (module docs of [`super`]).
pub fn export(plan: &Plan, opts: &ExportOptions<'_>, out: &Path) -> Result<Exported, Error> {
    let fail = |m: String| Error::Scenario(format!("export to {}: {m}", out.display()));
    let mut sys = System::of(plan);
    let (constant_inputs, signal_inputs) = sys.drive_inputs(plan, opts, &fail)?;
    let resource = sys.resources();
    let docs = sys.ssd(plan, opts, &resource).map_err(fail)?;
    write_archive(out, &docs, &sys.files, &resource).map_err(fail)?;
    Ok(Exported { components: sys.comps.len(), connections: sys.links.len(), parameters: docs.parameters, constant_inputs, signal_inputs })
}

/// The text files of an archive: the SSD, the SSV files (name, text), and the number of
/// parameter values in them.
struct Documents {
    ssd: String,
    ssv_files: Vec<(String, String)>,
    parameters: usize,
}

/// The FMU files, components and connections an SSD describes.
struct System {
    files: Vec<(PathBuf, ModelInfo)>,
    comps: Vec<Component>,
    /// ((component, output), (component, input)).
    links: Vec<((usize, String), (usize, String))>,
}

impl System {
    /// The plan's instances with the values they are set, and its connections.
    fn of(plan: &Plan) -> System {
        let files: Vec<(PathBuf, ModelInfo)> = plan.files.iter().map(|f| (f.path.clone(), f.info.clone())).collect();
        let mut sys = System {
            comps: plan
                .instances
                .iter()
                .map(|i| Component { name: i.name.clone(), file: i.file, values: Vec::new(), driven_inputs: BTreeSet::new() })
                .collect(),
            files,
            links: Vec::new(),
        };
        for p in &plan.parameters {
            let vi = sys.var(plan, p.var);
            sys.comps[p.var.0].values.push((vi.name, vi.ty, p.value));
        }
        for &(from, to) in &plan.links {
            let (f, t) = (sys.var(plan, from).name, sys.var(plan, to).name);
            sys.comps[to.0].driven_inputs.insert(t.clone());
            sys.links.push(((from.0, f), (to.0, t)));
        }
        sys
    }

    fn var(&self, plan: &Plan, (instance, v): (usize, usize)) -> crate::import::VarInfo {
        self.files[plan.instances[instance].file].1.variables[v].clone()
    }

    /// The master-driven inputs: a constant becomes the input's start value, a time-varying
    /// signal an added `signal` FMU instance connected to it. Returns (constant, signal-driven).
    fn drive_inputs(&mut self, plan: &Plan, opts: &ExportOptions<'_>, fail: &dyn Fn(String) -> Error) -> Result<(Vec<String>, Vec<String>), Error> {
        let (mut constant_inputs, mut signal_inputs) = (Vec::new(), Vec::new());
        let mut names: BTreeSet<String> = self.comps.iter().map(|c| c.name.clone()).collect();
        for d in &plan.driven {
            let inst = d.var.0;
            let vi = self.var(plan, d.var);
            let full = format!("{}.{}", self.comps[inst].name, vi.name);
            if d.parts.iter().all(|p| matches!(p, Source::Constant(_))) {
                let v: f64 = d.parts.iter().map(|p| p.value(plan.start)).sum();
                self.comps[inst].values.push((vi.name.clone(), vi.ty, v));
                constant_inputs.push(full);
                continue;
            }
            let terms = signal_terms(&full, &d.parts).map_err(fail)?;
            let path = opts.signal_fmu.ok_or_else(|| {
                fail(format!("[[input]] '{full}' is time-varying and needs the signal FMU (signal.fmu next to the other FMUs; `quadsim pack` builds it)"))
            })?;
            let file = self.signal_file(path, fail)?;
            let mut name = format!("sig_{}_{}", self.comps[inst].name, vi.name.replace(['[', ']', '.', ','], "_"));
            while names.contains(&name) {
                name.push('_');
            }
            names.insert(name.clone());
            let values = terms.into_iter().map(|(n, x)| (n, VarType::Real, x)).collect();
            self.comps[inst].driven_inputs.insert(vi.name.clone());
            self.links.push(((self.comps.len(), "y".into()), (inst, vi.name.clone())));
            self.comps.push(Component { name, file, values, driven_inputs: BTreeSet::new() });
            signal_inputs.push(full);
        }
        Ok((constant_inputs, signal_inputs))
    }

    /// The index of the signal FMU among the files (added the first time, checked to be it).
    fn signal_file(&mut self, path: &Path, fail: &dyn Fn(String) -> Error) -> Result<usize, Error> {
        if let Some(i) = self.files.iter().position(|(p, _)| p == path) {
            return Ok(i);
        }
        let f = crate::import::FmuFile::open(path)?;
        if f.info.identifier != "signal" || f.info.variable("y").is_none() {
            return Err(fail(format!("{} is not the signal FMU (model identifier '{}')", path.display(), f.info.identifier)));
        }
        self.files.push((path.to_path_buf(), f.info.clone()));
        Ok(self.files.len() - 1)
    }

    /// Each FMU file's place in the archive, once.
    fn resources(&self) -> Vec<String> {
        let mut taken = BTreeSet::new();
        let stem_of = |(p, info): &(PathBuf, ModelInfo)| p.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| info.identifier.clone());
        self.files.iter().map(|f| format!("resources/{}.fmu", stem(&stem_of(f), &mut taken))).collect()
    }

    /// The SSD, the SSV files and the number of parameter values in them.
    fn ssd(&self, plan: &Plan, opts: &ExportOptions<'_>, resource: &[String]) -> Result<Documents, String> {
        let scn = opts.scenario;
        let mut ssd = String::new();
        let w = &mut ssd;
        let _ = writeln!(w, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
        let _ = writeln!(
            w,
            "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" version=\"1.0\" name=\"{}\" generationTool=\"{}\">",
            esc(&scn.name),
            esc(opts.tool)
        );
        let desc = if scn.description.is_empty() { String::new() } else { format!(" description=\"{}\"", esc(&scn.description)) };
        let _ = writeln!(w, "  <ssd:System name=\"{}\"{desc}>", esc(&scn.name));
        let _ = writeln!(w, "    <ssd:Elements>");
        let (mut ssv_files, mut units_used, mut parameters, mut ssv_taken) = (Vec::new(), BTreeSet::new(), 0, BTreeSet::new());
        for c in &self.comps {
            let info = &self.files[c.file].1;
            let _ = writeln!(w, "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">", esc(&c.name), resource[c.file]);
            connectors(w, c, info, &mut units_used);
            if !c.values.is_empty() {
                let (body, n) = parameter_values(c, info);
                parameters += n;
                let file = format!("resources/{}.ssv", stem(&c.name, &mut ssv_taken));
                let set = format!(
                    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>\n{body}  </ssv:Parameters>\n</ssv:ParameterSet>\n",
                    esc(&c.name)
                );
                let _ = writeln!(w, "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"{file}\"/>\n        </ssd:ParameterBindings>");
                ssv_files.push((file, set));
            }
            let _ = writeln!(w, "      </ssd:Component>");
        }
        let _ = writeln!(w, "    </ssd:Elements>");
        self.connections(w);
        annotations(w, plan, opts)?;
        let _ = writeln!(w, "  </ssd:System>");
        self.units(w, &units_used);
        let _ = writeln!(
            w,
            "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm></ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>",
            real(plan.start),
            real(plan.stop),
            real(plan.step)
        );
        let _ = writeln!(w, "</ssd:SystemStructureDescription>");
        Ok(Documents { ssd, ssv_files, parameters })
    }

    fn connections(&self, w: &mut String) {
        if self.links.is_empty() {
            return;
        }
        let _ = writeln!(w, "    <ssd:Connections>");
        for ((a, av), (b, bv)) in &self.links {
            let _ = writeln!(
                w,
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
                esc(&self.comps[*a].name),
                esc(av),
                esc(&self.comps[*b].name),
                esc(bv)
            );
        }
        let _ = writeln!(w, "    </ssd:Connections>");
    }

    /// The units the connectors use, with their base units from the FMUs.
    fn units(&self, w: &mut String, used: &BTreeSet<String>) {
        if used.is_empty() {
            return;
        }
        let _ = writeln!(w, "  <ssd:Units>");
        for u in used {
            let base = self.files.iter().find_map(|(_, i)| i.base_units.get(u)).cloned().unwrap_or_default();
            let attrs: String = base.iter().map(|(k, v)| format!(" {}=\"{}\"", esc(k), esc(v))).collect();
            let _ = writeln!(w, "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>", esc(u));
        }
        let _ = writeln!(w, "  </ssd:Units>");
    }
}

/// A component's connectors: every output, and the inputs something drives.
fn connectors(w: &mut String, c: &Component, info: &ModelInfo, units_used: &mut BTreeSet<String>) {
    let _ = writeln!(w, "        <ssd:Connectors>");
    for v in &info.variables {
        let kind = match v.causality {
            Causality::Output => "output",
            Causality::Input if c.driven_inputs.contains(&v.name) => "input",
            _ => continue,
        };
        if let Some(u) = v.unit.as_deref().filter(|u| !u.is_empty()) {
            units_used.insert(u.to_string());
        }
        let _ = writeln!(w, "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>", esc(&v.name), type_element(v.ty, v.unit.as_deref()));
    }
    let _ = writeln!(w, "        </ssd:Connectors>");
}

/// A component's SSV parameters (the last value of each name: later assignments win, the run's
/// order) and how many.
fn parameter_values(c: &Component, info: &ModelInfo) -> (String, usize) {
    let mut last: BTreeMap<&str, usize> = BTreeMap::new();
    for (i, (n, _, _)) in c.values.iter().enumerate() {
        last.insert(n, i);
    }
    let (mut body, mut count) = (String::new(), 0);
    for (i, (n, ty, x)) in c.values.iter().enumerate() {
        if last[n.as_str()] != i {
            continue;
        }
        let (t, text) = typed(*ty, *x);
        let unit = info.variable(n).and_then(|v| v.unit.clone()).filter(|u| !u.is_empty() && *ty == VarType::Real);
        let unit = unit.map(|u| format!(" unit=\"{}\"", esc(&u))).unwrap_or_default();
        let _ = writeln!(body, "    <ssv:Parameter name=\"{}\"><ssv:{t} value=\"{text}\"{unit}/></ssv:Parameter>", esc(n));
        count += 1;
    }
    (body, count)
}

/// The system's annotations: OMSimulator's step, and ours with what the SSD has no place for.
fn annotations(w: &mut String, plan: &Plan, opts: &ExportOptions<'_>) -> Result<(), String> {
    let scn = opts.scenario;
    let mut app = opts.application.clone();
    for k in STRUCTURAL_KEYS {
        app.remove(*k);
    }
    app.insert("name".into(), toml::Value::String(scn.name.clone()));
    app.insert("step".into(), toml::Value::Float(plan.step));
    app.insert("seed".into(), toml::Value::Integer(i64::try_from(opts.seed).unwrap_or(i64::MAX)));
    app.insert("order".into(), toml::Value::String(if opts.order == Order::Jacobi { "jacobi" } else { "gauss-seidel" }.into()));
    if !scn.description.is_empty() {
        app.insert("description".into(), toml::Value::String(scn.description.clone()));
    }
    let toml_text = toml::to_string(&app).map_err(|e| format!("annotation: {e}"))?;
    let _ = writeln!(
        w,
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"{OMS_ANNOTATION}\"><oms:Annotations xmlns:oms=\"{OMS_NAMESPACE}\"><oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{}\"/></oms:SimulationInformation></oms:Annotations></ssc:Annotation>\n      <ssc:Annotation type=\"{ANNOTATION}\"><qs:Scenario xmlns:qs=\"urn:quadsim:ssp:scenario:1\" format=\"toml\">{}</qs:Scenario></ssc:Annotation>\n    </ssd:Annotations>",
        real(plan.step),
        esc(&toml_text)
    );
    Ok(())
}

/// The archive, written to a temporary name and then moved (no half-written .ssp): the SSD,
/// the SSV files, the FMUs stored (they are zip archives already).
fn write_archive(out: &Path, docs: &Documents, files: &[(PathBuf, ModelInfo)], resource: &[String]) -> Result<(), String> {
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| e.to_string())?;
    {
        let mut zip = zip::ZipWriter::new(tmp.as_file());
        let o = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let io = |e: std::io::Error| e.to_string();
        let ze = |e: zip::result::ZipError| e.to_string();
        zip.start_file(SSD, o).map_err(ze)?;
        zip.write_all(docs.ssd.as_bytes()).map_err(io)?;
        for (name, text) in &docs.ssv_files {
            zip.start_file(name.as_str(), o).map_err(ze)?;
            zip.write_all(text.as_bytes()).map_err(io)?;
        }
        let stored = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
        for ((p, _), name) in files.iter().zip(resource) {
            let bytes = std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()))?;
            zip.start_file(name.as_str(), stored).map_err(ze)?;
            zip.write_all(&bytes).map_err(io)?;
        }
        zip.finish().map_err(ze)?;
    }
    // a temporary file is created 0600; the archive gets the usual mode of a new file
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o644)).map_err(|e| e.to_string())?;
    }
    tmp.persist(out).map_err(|e| e.to_string())?;
    Ok(())
}
