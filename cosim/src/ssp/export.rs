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
    let scn = opts.scenario;
    // --- files: the plan's, then the signal FMU if needed
    let mut files: Vec<(PathBuf, ModelInfo)> = plan.files.iter().map(|f| (f.path.clone(), f.info.clone())).collect();
    let var = |files: &[(PathBuf, ModelInfo)], file: usize, v: usize| files[file].1.variables[v].clone();

    let mut comps: Vec<Component> =
        plan.instances.iter().map(|i| Component { name: i.name.clone(), file: i.file, values: Vec::new(), driven_inputs: BTreeSet::new() }).collect();
    for p in &plan.parameters {
        let vi = var(&files, plan.instances[p.var.0].file, p.var.1);
        comps[p.var.0].values.push((vi.name, vi.ty, p.value));
    }
    let mut links: Vec<((usize, String), (usize, String))> = Vec::new();
    for &(from, to) in &plan.links {
        let f = var(&files, plan.instances[from.0].file, from.1).name;
        let t = var(&files, plan.instances[to.0].file, to.1).name;
        comps[to.0].driven_inputs.insert(t.clone());
        links.push(((from.0, f), (to.0, t)));
    }

    // --- the master-driven inputs
    let mut constant_inputs = Vec::new();
    let mut signal_inputs = Vec::new();
    let mut names: BTreeSet<String> = comps.iter().map(|c| c.name.clone()).collect();
    for d in &plan.driven {
        let inst = d.var.0;
        let vi = var(&files, plan.instances[inst].file, d.var.1);
        let full = format!("{}.{}", comps[inst].name, vi.name);
        if d.parts.iter().all(|p| matches!(p, Source::Constant(_))) {
            let v: f64 = d.parts.iter().map(|p| p.value(plan.start)).sum();
            comps[inst].values.push((vi.name.clone(), vi.ty, v));
            constant_inputs.push(full);
            continue;
        }
        let terms = signal_terms(&full, &d.parts).map_err(fail)?;
        let path = opts.signal_fmu.ok_or_else(|| {
            fail(format!("[[input]] '{full}' is time-varying and needs the signal FMU (signal.fmu next to the other FMUs; `quadsim pack` builds it)"))
        })?;
        let file = match files.iter().position(|(p, _)| p == path) {
            Some(i) => i,
            None => {
                let f = crate::import::FmuFile::open(path)?;
                if f.info.identifier != "signal" || f.info.variable("y").is_none() {
                    return Err(fail(format!("{} is not the signal FMU (model identifier '{}')", path.display(), f.info.identifier)));
                }
                files.push((path.to_path_buf(), f.info.clone()));
                files.len() - 1
            }
        };
        let mut name = format!("sig_{}_{}", comps[inst].name, vi.name.replace(['[', ']', '.', ','], "_"));
        while names.contains(&name) {
            name.push('_');
        }
        names.insert(name.clone());
        let values = terms.into_iter().map(|(n, x)| (n, VarType::Real, x)).collect();
        comps[inst].driven_inputs.insert(vi.name.clone());
        links.push(((comps.len(), "y".into()), (inst, vi.name.clone())));
        comps.push(Component { name, file, values, driven_inputs: BTreeSet::new() });
        signal_inputs.push(full);
    }

    // --- resources: each FMU file once, each component's values
    let mut taken = BTreeSet::new();
    let mut resource: Vec<String> = Vec::new();
    for (p, info) in &files {
        let fname = p.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| info.identifier.clone());
        resource.push(format!("resources/{}.fmu", stem(&fname, &mut taken)));
    }
    let mut ssv_taken = BTreeSet::new();

    // --- the SSD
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
    let mut ssv_files: Vec<(String, String)> = Vec::new();
    let mut units_used: BTreeSet<String> = BTreeSet::new();
    let mut parameters = 0;
    for c in &comps {
        let info = &files[c.file].1;
        let _ = writeln!(w, "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">", esc(&c.name), resource[c.file]);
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
        if !c.values.is_empty() {
            // later assignments win (the run's order): keep the last value of each name
            let mut last: BTreeMap<&str, usize> = BTreeMap::new();
            for (i, (n, _, _)) in c.values.iter().enumerate() {
                last.insert(n, i);
            }
            let mut body = String::new();
            for (i, (n, ty, x)) in c.values.iter().enumerate() {
                if last[n.as_str()] != i {
                    continue;
                }
                let (t, text) = typed(*ty, *x);
                let unit = info.variable(n).and_then(|v| v.unit.clone()).filter(|u| !u.is_empty() && *ty == VarType::Real);
                let unit = unit.map(|u| format!(" unit=\"{}\"", esc(&u))).unwrap_or_default();
                let _ = writeln!(body, "    <ssv:Parameter name=\"{}\"><ssv:{t} value=\"{text}\"{unit}/></ssv:Parameter>", esc(n));
                parameters += 1;
            }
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
    if !links.is_empty() {
        let _ = writeln!(w, "    <ssd:Connections>");
        for ((a, av), (b, bv)) in &links {
            let _ = writeln!(
                w,
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
                esc(&comps[*a].name),
                esc(av),
                esc(&comps[*b].name),
                esc(bv)
            );
        }
        let _ = writeln!(w, "    </ssd:Connections>");
    }
    // --- our annotation: what the SSD has no place for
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
    let toml_text = toml::to_string(&app).map_err(|e| fail(format!("annotation: {e}")))?;
    let _ = writeln!(
        w,
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"{OMS_ANNOTATION}\"><oms:Annotations xmlns:oms=\"{OMS_NAMESPACE}\"><oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{}\"/></oms:SimulationInformation></oms:Annotations></ssc:Annotation>\n      <ssc:Annotation type=\"{ANNOTATION}\"><qs:Scenario xmlns:qs=\"urn:quadsim:ssp:scenario:1\" format=\"toml\">{}</qs:Scenario></ssc:Annotation>\n    </ssd:Annotations>",
        real(plan.step),
        esc(&toml_text)
    );
    let _ = writeln!(w, "  </ssd:System>");
    if !units_used.is_empty() {
        let _ = writeln!(w, "  <ssd:Units>");
        for u in &units_used {
            let base = files.iter().find_map(|(_, i)| i.base_units.get(u)).cloned().unwrap_or_default();
            let attrs: String = base.iter().map(|(k, v)| format!(" {}=\"{}\"", esc(k), esc(v))).collect();
            let _ = writeln!(w, "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>", esc(u));
        }
        let _ = writeln!(w, "  </ssd:Units>");
    }
    let _ = writeln!(
        w,
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm></ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>",
        real(plan.start),
        real(plan.stop),
        real(plan.step)
    );
    let _ = writeln!(w, "</ssd:SystemStructureDescription>");

    // --- the archive (written to a temporary name, then moved: no half-written .ssp)
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| fail(e.to_string()))?;
    let tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| fail(e.to_string()))?;
    {
        let mut zip = zip::ZipWriter::new(tmp.as_file());
        let o = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let io = |e: std::io::Error| fail(e.to_string());
        let ze = |e: zip::result::ZipError| fail(e.to_string());
        zip.start_file(SSD, o).map_err(ze)?;
        zip.write_all(ssd.as_bytes()).map_err(io)?;
        for (name, text) in &ssv_files {
            zip.start_file(name.as_str(), o).map_err(ze)?;
            zip.write_all(text.as_bytes()).map_err(io)?;
        }
        // FMUs are zip archives already: store them
        let stored = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
        for ((p, _), name) in files.iter().zip(&resource) {
            let bytes = std::fs::read(p).map_err(|e| fail(format!("{}: {e}", p.display())))?;
            zip.start_file(name.as_str(), stored).map_err(ze)?;
            zip.write_all(&bytes).map_err(io)?;
        }
        zip.finish().map_err(ze)?;
    }
    // a temporary file is created 0600; the archive gets the usual mode of a new file
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o644)).map_err(|e| fail(e.to_string()))?;
    }
    tmp.persist(out).map_err(|e| fail(e.to_string()))?;
    Ok(Exported { components: comps.len(), connections: links.len(), parameters, constant_inputs, signal_inputs })
}
