//! Reading an SSP archive into a scenario table (module docs of [`super`]).

use std::collections::BTreeMap;
use std::path::Path;

use super::xml::Node;
use super::{ANNOTATION, OMS_ANNOTATION, OSP_ANNOTATION, SSD, STRUCTURAL_KEYS};
use crate::import::archive::{safe_entry_name, Archive};
use crate::Error;

/// An imported archive: the scenario as a TOML table (FMU paths absolute, into `dir`) and the
/// folder it was unpacked to, which must outlive every run of it.
pub struct Imported {
    pub table: toml::Table,
    pub dir: tempfile::TempDir,
    /// No step annotation was found: the table's step is the default 0.01 s.
    pub default_step: bool,
}

/// A parameter set: name -> value, in file order.
type Values = Vec<(String, toml::Value)>;

fn parameter_set(set: &Node, origin: &str) -> Result<Values, String> {
    let mut out = Vec::new();
    let Some(params) = set.child("Parameters") else { return Ok(out) };
    for p in params.all("Parameter") {
        let name = p.attr("name").ok_or_else(|| format!("{origin}: a Parameter without a name"))?.to_string();
        let Some(v) = p.children.iter().find(|c| c.name != "Annotations") else {
            return Err(format!("{origin}: parameter '{name}' has no value"));
        };
        let text = v.attr("value").ok_or_else(|| format!("{origin}: parameter '{name}': <{}> without a value", v.name))?;
        let bad = || format!("{origin}: parameter '{name}': '{text}' is not a valid {}", v.name);
        let value = match v.name.as_str() {
            "Real" => toml::Value::Float(text.trim().parse::<f64>().map_err(|_| bad())?),
            "Integer" | "Enumeration" => toml::Value::Integer(text.trim().parse::<i64>().map_err(|_| bad())?),
            "Boolean" => match text.trim() {
                "true" | "1" => toml::Value::Boolean(true),
                "false" | "0" => toml::Value::Boolean(false),
                _ => return Err(bad()),
            },
            other => return Err(format!("{origin}: parameter '{name}' is of type {other}; this master sets Real, Integer and Boolean values only")),
        };
        out.push((name, value));
    }
    Ok(out)
}

/// The values of `ParameterBindings` (`node` holds it): each binding's set, names with the
/// binding's prefix removed (a name without the prefix is not the binding's).
fn bindings(node: &Node, archive: &mut Archive, origin: &str) -> Result<Values, Error> {
    let file = archive.path.clone();
    let err = |m: String| Error::Import { file: file.clone(), message: m };
    let mut out = Vec::new();
    let Some(b) = node.child("ParameterBindings") else { return Ok(out) };
    for binding in b.all("ParameterBinding") {
        if binding.child("ParameterMapping").is_some() {
            return Err(err(format!("{origin}: parameter mappings (ssd:ParameterMapping) are not supported")));
        }
        let set = if let Some(src) = binding.attr("source") {
            let src = src.strip_prefix("./").unwrap_or(src);
            if src.contains(':') || !safe_entry_name(src) {
                return Err(err(format!("{origin}: parameter source '{src}' is not a relative path inside the archive")));
            }
            let text = archive.read_text(src)?;
            Node::parse(&text).map_err(|e| err(format!("{src}: {e}")))?
        } else if let Some(v) = binding.child("ParameterValues") {
            v.child("ParameterSet").cloned().ok_or_else(|| err(format!("{origin}: ParameterValues without a ParameterSet")))?
        } else {
            continue;
        };
        if set.name != "ParameterSet" {
            return Err(err(format!("{origin}: a parameter binding's source is a <{}>, not an SSV ParameterSet", set.name)));
        }
        let prefix = binding.attr("prefix").unwrap_or("");
        for (name, v) in parameter_set(&set, origin).map_err(err)? {
            if let Some(n) = name.strip_prefix(prefix) {
                out.push((n.to_string(), v));
            }
        }
    }
    Ok(out)
}

fn number(node: &Node, attr: &str, what: &str) -> Result<Option<f64>, String> {
    match node.attr(attr) {
        None => Ok(None),
        Some(t) => match t.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(format!("{what}: {attr} = '{t}' is not a finite number")),
        },
    }
}

/// Read the SSP archive at `path` (module docs of [`super`]).
pub fn import(path: &Path) -> Result<Imported, Error> {
    let mut archive = Archive::open(path, "SSP archive")?;
    let err = |m: String| Error::Import { file: path.to_path_buf(), message: m };
    let root = ssd_root(&mut archive, &err)?;
    let system = root.child("System").ok_or_else(|| err(format!("{SSD}: no <ssd:System>")))?;
    let fmus = components(system, &mut archive, &err)?;
    let connections = connections(system).map_err(err)?;
    let system_notes = annotations(system);
    let mut app = application(&system_notes, &annotations(&root)).map_err(err)?;
    let (start, stop, step) = experiment(&root, &system_notes, &app).map_err(err)?;
    let default_step = step.is_none();
    app.insert("step".into(), toml::Value::Float(step.unwrap_or(0.01)));
    let sys_name = system.attr("name").unwrap_or("system");
    app.entry("name").or_insert_with(|| toml::Value::String(root.attr("name").unwrap_or(sys_name).to_string()));
    if let Some(d) = system.attr("description") {
        app.entry("description").or_insert_with(|| toml::Value::String(d.to_string()));
    }
    app.insert("start".into(), toml::Value::Float(start));
    app.insert("stop".into(), toml::Value::Float(stop));
    let dir = archive.unpack("cosim-ssp")?;
    instances_and_connections(&mut app, fmus, connections, dir.path());
    Ok(Imported { table: app, dir, default_step })
}

/// One FMU component: its name, its source in the archive, and its parameter values.
type ComponentOf = (String, String, Values);

/// The SSD's root element, checked: an SSP 1.x or 2.0 SystemStructureDescription.
fn ssd_root(archive: &mut Archive, err: &dyn Fn(String) -> Error) -> Result<Node, Error> {
    if !archive.has(SSD) {
        return Err(err(format!("no {SSD} at the top of the archive (is it an SSP archive?)")));
    }
    let text = archive.read_text(SSD)?;
    let root = Node::parse(&text).map_err(|e| err(format!("{SSD}: {e}")))?;
    if root.name != "SystemStructureDescription" {
        return Err(err(format!("{SSD}: the root element is <{}>, not <ssd:SystemStructureDescription>", root.name)));
    }
    let version = root.attr("version").unwrap_or("");
    if !(version.starts_with("1.") || version == "2.0") {
        return Err(err(format!("{SSD}: SSP version '{version}'; this master reads SSP 1.x and 2.0")));
    }
    Ok(root)
}

/// The system's FMU components with their values (their own bindings, then the system's,
/// which name `component.variable`); anything but a flat system of FMUs is refused.
fn components(system: &Node, archive: &mut Archive, err: &dyn Fn(String) -> Error) -> Result<Vec<ComponentOf>, Error> {
    let mut fmus: Vec<ComponentOf> = Vec::new();
    for e in system.child("Elements").map(|e| e.children.as_slice()).unwrap_or_default() {
        match e.name.as_str() {
            "Component" => {}
            "System" => return Err(err(format!("{SSD}: nested system '{}' is not supported (one flat system of FMUs)", e.attr("name").unwrap_or("?")))),
            "SignalDictionaryReference" => return Err(err(format!("{SSD}: signal dictionaries are not supported"))),
            _ => continue,
        }
        let (name, source) = component_source(e, archive).map_err(err)?;
        let values = bindings(e, archive, &format!("component '{name}'"))?;
        fmus.push((name, source, values));
    }
    if fmus.is_empty() {
        return Err(err(format!("{SSD}: the system has no FMU components")));
    }
    for (full, v) in bindings(system, archive, "system")? {
        let hit = fmus.iter_mut().find(|(n, _, _)| full.strip_prefix(n.as_str()).is_some_and(|r| r.starts_with('.')));
        match hit {
            Some((n, _, values)) => {
                let var = full[n.len() + 1..].to_string();
                values.push((var, v));
            }
            None => return Err(err(format!("{SSD}: system parameter '{full}' names no component's variable (system-level connectors are not supported)"))),
        }
    }
    Ok(fmus)
}

/// A component's name and its FMU's path in the archive (an FMU, relative, present).
fn component_source(e: &Node, archive: &Archive) -> Result<(String, String), String> {
    let name = e.attr("name").ok_or_else(|| format!("{SSD}: a Component without a name"))?.to_string();
    let ty = e.attr("type").unwrap_or("application/x-fmu-sharedlibrary");
    if ty != "application/x-fmu-sharedlibrary" {
        return Err(format!("{SSD}: component '{name}' is of type '{ty}'; only FMUs (application/x-fmu-sharedlibrary) are supported"));
    }
    let source = e.attr("source").ok_or_else(|| format!("{SSD}: component '{name}' has no source"))?;
    let source = source.strip_prefix("./").unwrap_or(source);
    if source.contains(':') || !safe_entry_name(source) {
        return Err(format!("{SSD}: component '{name}': source '{source}' is not a relative path inside the archive"));
    }
    if !archive.has(source) {
        return Err(format!("{SSD}: component '{name}': '{source}' is not in the archive"));
    }
    Ok((name, source.to_string()))
}

/// The connections as (`component.output`, `component.input`); system-level connectors and
/// transformations are refused.
fn connections(system: &Node) -> Result<Vec<(String, String)>, String> {
    let mut connections = Vec::new();
    let Some(cs) = system.child("Connections") else { return Ok(connections) };
    for c in cs.all("Connection") {
        let end = |el: &str, co: &str| -> Result<String, String> {
            let connector = c.attr(co).ok_or_else(|| format!("{SSD}: a Connection without {co}"))?;
            match c.attr(el) {
                Some(e) => Ok(format!("{e}.{connector}")),
                None => Err(format!("{SSD}: connection of the system's connector '{connector}': system-level connectors are not supported")),
            }
        };
        let (from, to) = (end("startElement", "startConnector")?, end("endElement", "endConnector")?);
        if c.children.iter().any(|k| k.name.ends_with("Transformation")) {
            return Err(format!("{SSD}: connection {from} -> {to}: transformations are not supported"));
        }
        connections.push((from, to));
    }
    Ok(connections)
}

fn annotations(n: &Node) -> Vec<Node> {
    n.child("Annotations").map(|a| a.children.clone()).unwrap_or_default()
}

/// Our annotation's scenario keys (on the system; older exports put it at the top level),
/// structural keys dropped; empty without one.
fn application(system_notes: &[Node], root_notes: &[Node]) -> Result<toml::Table, String> {
    let Some(a) = system_notes.iter().chain(root_notes).find(|a| a.attr("type") == Some(ANNOTATION)) else { return Ok(toml::Table::new()) };
    let text = a.children.first().map(|s| s.text.as_str()).unwrap_or("");
    let mut app: toml::Table = toml::from_str(text).map_err(|e| format!("{SSD}: annotation {ANNOTATION}: {}", e.message()))?;
    for k in STRUCTURAL_KEYS {
        app.remove(*k);
    }
    Ok(app)
}

/// The default experiment's start and stop, and the step the annotations agree on (ours,
/// libcosim's, OMSimulator's; `None` without one).
fn experiment(root: &Node, system_notes: &[Node], app: &toml::Table) -> Result<(f64, f64, Option<f64>), String> {
    let ex = root.child("DefaultExperiment");
    let start = ex.map(|x| number(x, "startTime", "DefaultExperiment")).transpose()?.flatten().unwrap_or(0.0);
    let stop = ex
        .map(|x| number(x, "stopTime", "DefaultExperiment"))
        .transpose()?
        .flatten()
        .ok_or_else(|| format!("{SSD}: no DefaultExperiment stopTime (this master needs the stop time)"))?;
    let osp_step = ex
        .and_then(|x| x.child("Annotations"))
        .and_then(|a| a.all("Annotation").find(|a| a.attr("type") == Some(OSP_ANNOTATION)))
        .and_then(|a| a.child("Algorithm"))
        .and_then(|a| a.child("FixedStepAlgorithm"))
        .map(|f| number(f, "baseStepSize", "FixedStepAlgorithm"))
        .transpose()?
        .flatten();
    let oms_step = system_notes
        .iter()
        .filter(|a| a.attr("type") == Some(OMS_ANNOTATION))
        .filter_map(|a| a.child("Annotations").or(Some(a)).and_then(|x| x.child("SimulationInformation")).and_then(|x| x.child("FixedStepMaster")).cloned())
        .next()
        .map(|f| number(&f, "stepSize", "oms:FixedStepMaster"))
        .transpose()?
        .flatten();
    let ours = match app.get("step") {
        None => None,
        Some(v) => {
            Some(v.as_float().or(v.as_integer().map(|i| i as f64)).ok_or_else(|| format!("{SSD}: annotation {ANNOTATION}: step = {v} is not a number"))?)
        }
    };
    let steps: Vec<(&str, f64)> =
        [("our annotation", ours), ("libcosim's FixedStepAlgorithm baseStepSize", osp_step), ("OMSimulator's FixedStepMaster stepSize", oms_step)]
            .into_iter()
            .filter_map(|(k, h)| h.map(|h| (k, h)))
            .collect();
    if let Some((a, ha)) = steps.first() {
        if let Some((b, hb)) = steps.iter().find(|(_, h)| (h - ha).abs() > 1e-6 * ha.abs()) {
            return Err(format!("{SSD}: the step annotations disagree: {a} says {ha} s, {b} says {hb} s"));
        }
    }
    Ok((start, stop, steps.first().map(|&(_, h)| h)))
}

/// The scenario's `[[fmu]]` (paths into the unpacked `dir`, the last binding of a name wins,
/// as in a run) and `[[connection]]` entries.
fn instances_and_connections(app: &mut toml::Table, fmus: Vec<ComponentOf>, connections: Vec<(String, String)>, dir: &Path) {
    let mut fmu_list = Vec::new();
    for (name, source, values) in fmus {
        let mut t = toml::Table::new();
        t.insert("name".into(), toml::Value::String(name));
        t.insert("path".into(), toml::Value::String(dir.join(&source).display().to_string()));
        let params: BTreeMap<String, toml::Value> = values.into_iter().collect();
        if !params.is_empty() {
            t.insert("parameters".into(), toml::Value::Table(params.into_iter().collect()));
        }
        fmu_list.push(toml::Value::Table(t));
    }
    app.insert("fmu".into(), toml::Value::Array(fmu_list));
    let conns = connections
        .into_iter()
        .map(|(f, t)| {
            let mut c = toml::Table::new();
            c.insert("from".into(), toml::Value::String(f));
            c.insert("to".into(), toml::Value::String(t));
            toml::Value::Table(c)
        })
        .collect();
    app.insert("connection".into(), toml::Value::Array(conns));
}
