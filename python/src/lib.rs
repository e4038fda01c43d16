//! `quadsim._quadsim`: the Rust master behind the Python package (`python/quadsim/`). A thin,
//! stateless layer: a scenario crosses it as its source (a built-in name, a TOML file or an SSP
//! archive) plus a JSON list of edits, which is also how the Python `Scenario` pickles to a
//! process pool or a Dask worker; every call rebuilds it ([`build`]). Runs and sweep cases
//! release the GIL while they step. Errors are the master's one-line messages, raised as
//! `ScenarioError` (the scenario, an edit, a setting) or `RunError` (the run: an FMU, the files).

use std::path::PathBuf;

use pyo3::create_exception;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use serde_json::{json, Value as Json};

use cosim::import::remote::{self, Hosting};
use cosim::scenario::{InputSpec, Value};
use quadsim::runner;
use quadsim::scenario::Scenario;
use quadsim::sim::RunOptions;
use quadsim::sweep::{self, Case, Cell};

create_exception!(_quadsim, QuadsimError, PyRuntimeError, "An error of the quadsim master (its one-line message).");
create_exception!(_quadsim, ScenarioError, QuadsimError, "The scenario, an edit of it or a run setting is not valid; nothing ran.");
create_exception!(_quadsim, RunError, QuadsimError, "The run could not start or failed part-way (an FMU, a file).");

fn scenario_error(e: impl std::fmt::Display) -> PyErr {
    ScenarioError::new_err(e.to_string())
}

fn value(name: &str, v: &Json) -> Result<Value, String> {
    match v {
        Json::Bool(b) => Ok(Value::Bool(*b)),
        Json::Number(n) => n.as_i64().map(Value::Int).or_else(|| n.as_f64().map(Value::Float)).ok_or_else(|| format!("{name}: {n} is not a number")),
        other => Err(format!("{name}: {other} is not a number or boolean")),
    }
}

fn json_of(v: &Value) -> Json {
    match v {
        Value::Bool(b) => json!(b),
        Value::Int(i) => json!(i),
        Value::Float(x) => json!(x),
    }
}

/// `{"name": value}` (a JSON object) as `--set` pairs, in key order.
fn assignments(set: &str) -> Result<Vec<(String, Value)>, String> {
    let m: serde_json::Map<String, Json> = serde_json::from_str(set).map_err(|e| format!("set: {e}"))?;
    m.iter().map(|(k, v)| value(&format!("set {k}"), v).map(|x| (k.clone(), x))).collect()
}

/// When the FMUs can be found (as a run looks for them), `inst.var` must be a parameter or an
/// input of the instance's FMU: a misspelt name is refused at the edit, not at the run.
fn check_variable(scn: &Scenario, name: &str, inst: &str, var: &str) -> Result<(), String> {
    let (Some(spec), Ok(dir)) = (scn.fmu.iter().find(|f| f.name == inst), runner::locate_fmus(scn, None)) else { return Ok(()) };
    let path = scn.fmu_path(spec, dir.as_deref());
    let Ok(mut archive) = cosim::import::archive::Archive::open(&path, "FMU") else { return Ok(()) };
    let Ok(info) = archive.read_text("modelDescription.xml").map_err(|e| e.to_string()).and_then(|x| cosim::import::parse_model_description(&x)) else {
        return Ok(());
    };
    use cosim::import::Causality;
    match info.variable(var) {
        Some(v) if matches!(v.causality, Causality::Parameter | Causality::Input) => Ok(()),
        Some(v) => Err(format!(
            "parameter '{name}': '{var}' of FMU {} is {} variable, not a parameter or an input",
            info.identifier,
            cosim::suggest::a(v.causality.as_str())
        )),
        None => Err(format!(
            "parameter '{name}': FMU {} ({}) has no variable '{var}'{}",
            info.identifier,
            path.display(),
            cosim::suggest::closest(var, info.variables.iter().map(|v| v.name.as_str())).map(|c| format!("; did you mean '{c}'?")).unwrap_or_default()
        )),
    }
}

fn set_parameter(scn: &mut Scenario, name: &str, v: Value) -> Result<(), String> {
    if let Some((inst, var)) = name.split_once('.') {
        check_variable(scn, name, inst, var)?;
    }
    match name.split_once('.') {
        Some((inst, var)) => {
            let names: Vec<String> = scn.fmu.iter().map(|f| f.name.clone()).collect();
            let spec = scn
                .system
                .fmu
                .iter_mut()
                .find(|f| f.name == inst)
                .ok_or_else(|| format!("parameter '{name}': no instance named '{inst}'{}", cosim::suggest::hint(inst, names.iter().map(String::as_str))))?;
            spec.parameters_if_present.remove(var);
            spec.parameters.insert(var.to_string(), v);
        }
        None => {
            scn.system.parameters.insert(name.to_string(), v);
        }
    }
    Ok(())
}

fn set_input(scn: &mut Scenario, to: &str, signal: &Json) -> Result<(), String> {
    cosim::scenario::split_name(to)?;
    if scn.connections()?.iter().any(|(_, t)| t == to) {
        return Err(format!("input '{to}' is driven by a connection"));
    }
    let signal = toml::Value::try_from(signal).map_err(|e| format!("input '{to}': {e}"))?;
    let spec = InputSpec { to: to.to_string(), signal };
    for s in spec.signal()?.parts() {
        s.check().map_err(|e| format!("[[input]] to = '{to}': {e}"))?;
    }
    scn.system.input.retain(|i| i.to != to);
    scn.system.input.push(spec);
    Ok(())
}

/// The scenario `source` with `edits` applied (the Python `Scenario`'s recipe).
fn build(source: &str, edits: &str) -> Result<Scenario, String> {
    let mut scn = Scenario::load(source)?;
    let edits: Vec<Json> = serde_json::from_str(edits).map_err(|e| format!("edits: {e}"))?;
    for e in &edits {
        let field = |k: &str| e.get(k).ok_or_else(|| format!("edit {e}: no '{k}'"));
        let text = |k: &str| field(k).and_then(|v| v.as_str().map(str::to_string).ok_or_else(|| format!("edit {e}: '{k}' is not a string")));
        let number = |k: &str| field(k).and_then(|v| v.as_f64().filter(|x| x.is_finite()).ok_or_else(|| format!("edit {e}: '{k}' is not a finite number")));
        match text("op")?.as_str() {
            "parameter" => {
                let name = text("name")?;
                let v = value(&name, field("value")?)?;
                set_parameter(&mut scn, &name, v)?;
            }
            "input" => set_input(&mut scn, &text("to")?, field("signal")?)?,
            "stop" => {
                let stop = number("value")?;
                if stop < scn.start {
                    return Err(format!("stop = {stop} s is before the start {} s", scn.start));
                }
                scn.system.stop = stop;
            }
            "seed" => scn.system.seed = field("value")?.as_u64().ok_or_else(|| format!("edit {e}: the seed must be a non-negative integer"))?,
            "controller" => scn = scn.with_controller(&text("instance")?, &text("name")?)?,
            other => return Err(format!("unknown edit '{other}'")),
        }
    }
    Ok(scn)
}

fn signal_json(i: &InputSpec) -> Json {
    serde_json::to_value(&i.signal).unwrap_or(Json::Null)
}

/// The names of the built-in scenarios.
#[pyfunction]
fn scenarios() -> Vec<String> {
    quadsim::scenario::BUILTIN.iter().map(|(name, _)| name.to_string()).collect()
}

/// What the scenario is (JSON): name, times, seed, instances with their files and parameters,
/// the scenario-wide parameters, the inputs and their signals, the controllers it compares.
#[pyfunction]
fn describe(source: &str, edits: &str) -> PyResult<String> {
    let scn = build(source, edits).map_err(scenario_error)?;
    let params = |m: &std::collections::BTreeMap<String, Value>| m.iter().map(|(k, v)| (k.clone(), json_of(v))).collect::<serde_json::Map<_, _>>();
    let d = json!({
        "name": scn.name,
        "description": scn.description,
        "start": scn.start,
        "stop": scn.stop,
        "step": scn.step,
        "seed": scn.seed,
        "order": if scn.order == cosim::scenario::Order::Jacobi { "jacobi" } else { "gauss-seidel" },
        "parameters": params(&scn.parameters),
        "instances": scn.fmu.iter().map(|f| json!({
            "name": f.name,
            "path": f.path.display().to_string(),
            "parameters": params(&f.parameters),
            "parameters_if_present": params(&f.parameters_if_present),
        })).collect::<Vec<_>>(),
        "connections": scn.connections().map_err(scenario_error)?,
        "inputs": scn.input.iter().map(|i| json!({"to": i.to, "signal": signal_json(i)})).collect::<Vec<_>>(),
        "controllers": scn.controllers,
        "toml": scn.source,
    });
    Ok(d.to_string())
}

fn options(set: &str, seed: Option<u64>, stop: Option<f64>, jacobi: bool) -> Result<RunOptions, String> {
    Ok(RunOptions { order: jacobi.then_some(cosim::scenario::Order::Jacobi), seed, set: assignments(set)?, stop, progress: false, ..Default::default() })
}

/// Isolated FMUs run in `python -m quadsim._fmu_host` (this interpreter, this extension): an FMU
/// that crashes ends its host, and the run raises RunError.
fn hosting(py: Python<'_>, isolate: bool, call_timeout: Option<f64>) -> PyResult<Hosting> {
    let program: PathBuf = py.import("sys")?.getattr("executable")?.extract()?;
    let call_timeout = match call_timeout {
        Some(t) => Some(remote::timeout(t).map_err(|e| ScenarioError::new_err(format!("call_timeout = {e}")))?),
        None => None,
    };
    Ok(Hosting {
        isolation: if isolate { remote::Isolation::All } else { remote::Isolation::Auto },
        host: Some(remote::Host { program, args: vec!["-m".into(), "quadsim._fmu_host".into()] }),
        call_timeout,
    })
}

/// Serve one FMU over the channel file (the body of `python -m quadsim._fmu_host CHANNEL`).
#[pyfunction]
fn serve_fmu(py: Python<'_>, channel: PathBuf) -> PyResult<()> {
    py.detach(|| remote::serve(&channel)).map_err(RunError::new_err)
}

/// Where the FMUs are (as `quadsim run` looks), absolute; None: the scenario's own paths.
#[pyfunction]
#[pyo3(signature = (source, edits, fmu_dir=None, controller=None, controller_instance="ctrl"))]
fn locate_fmus(source: &str, edits: &str, fmu_dir: Option<PathBuf>, controller: Option<String>, controller_instance: &str) -> PyResult<Option<String>> {
    let mut scn = build(source, edits).map_err(scenario_error)?;
    if let Some(c) = controller {
        scn = scn.with_controller(controller_instance, &c).map_err(scenario_error)?;
    }
    let d = runner::locate_fmus(&scn, fmu_dir.as_deref()).map_err(RunError::new_err)?;
    Ok(d.map(|p| std::path::absolute(&p).unwrap_or(p).display().to_string()))
}

/// Run like `quadsim run`: results.csv, columns.json and metrics.json (with provenance) in
/// `out`. Returns the metrics (JSON) and the error that ended the run part-way, if any.
#[pyfunction]
#[pyo3(signature = (source, edits, out, controller=None, seed=None, set="{}", fmu_dir=None, stop=None, jacobi=false, isolate=false, call_timeout=None))]
#[allow(clippy::too_many_arguments)]
fn run(
    py: Python<'_>,
    source: &str,
    edits: &str,
    out: PathBuf,
    controller: Option<String>,
    seed: Option<u64>,
    set: &str,
    fmu_dir: Option<PathBuf>,
    stop: Option<f64>,
    jacobi: bool,
    isolate: bool,
    call_timeout: Option<f64>,
) -> PyResult<(String, Option<String>)> {
    let started = std::time::SystemTime::now();
    let mut scn = build(source, edits).map_err(scenario_error)?;
    if let Some(c) = &controller {
        scn = scn.with_controller("ctrl", c).map_err(scenario_error)?;
    }
    let mut opts = options(set, seed, stop, jacobi).map_err(scenario_error)?;
    opts.hosting = hosting(py, isolate, call_timeout)?;
    let set_text: Vec<String> = opts.set.iter().map(|(k, v)| format!("{k}={v}")).collect();
    opts.fmu_dir = runner::locate_fmus(&scn, fmu_dir.as_deref()).map_err(RunError::new_err)?;
    opts.out = Some(out);
    let prov = runner::Provenance {
        scenario: source,
        controller: controller.as_deref(),
        seed,
        set: &set_text,
        stop,
        jacobi,
        fmu_dir: opts.fmu_dir.as_deref(),
        started,
    };
    let (r, m) = py.detach(|| runner::run_and_record(&scn, &opts, &prov)).map_err(RunError::new_err)?;
    let text = serde_json::to_string(&m).map_err(|e| RunError::new_err(e.to_string()))?;
    Ok((text, r.outcome.error.as_ref().map(|e| e.to_string())))
}

/// A results.csv as (header, columns): the time first.
#[pyfunction]
fn read_csv(path: PathBuf) -> PyResult<(Vec<String>, Vec<Vec<f64>>)> {
    let (names, rows) = quadsim::results::read_csv(&path).map_err(RunError::new_err)?;
    let mut header = vec!["time".to_string()];
    header.extend(names);
    let cols = (0..header.len()).map(|j| rows.iter().map(|r| r.get(j).copied().unwrap_or(f64::NAN)).collect()).collect();
    Ok((header, cols))
}

fn case_json(c: &Case) -> Json {
    json!({"controller": c.controller, "seed": c.seed, "set": c.set.iter().map(|(k, v)| json!([k, json_of(v)])).collect::<Vec<_>>()})
}

fn case_of(j: &str) -> Result<Case, String> {
    let v: Json = serde_json::from_str(j).map_err(|e| format!("case: {e}"))?;
    let seed = v["seed"].as_u64().ok_or("case: no seed")?;
    let controller = v["controller"].as_str().map(str::to_string);
    let mut set = Vec::new();
    for p in v["set"].as_array().map(Vec::as_slice).unwrap_or_default() {
        let k = p[0].as_str().ok_or("case: a set entry without a name")?;
        set.push((k.to_string(), value(k, &p[1])?));
    }
    Ok(Case { controller, seed, set })
}

/// The cases of a sweep (JSON list), in the table's order: controllers, grid points, seeds.
/// `grid` is a JSON list of `[name, [values]]`.
#[pyfunction]
fn sweep_cases(controllers: Vec<String>, grid: &str, seeds: Vec<u64>) -> PyResult<String> {
    let g: Vec<(String, Vec<Json>)> = serde_json::from_str(grid).map_err(|e| scenario_error(format!("grid: {e}")))?;
    let g: Vec<(String, Vec<Value>)> = g
        .into_iter()
        .map(|(k, vs)| vs.iter().map(|v| value(&k, v)).collect::<Result<Vec<_>, _>>().map(|vs| (k, vs)))
        .collect::<Result<_, _>>()
        .map_err(scenario_error)?;
    let cases = sweep::cases(&controllers, &g, &seeds).map_err(scenario_error)?;
    Ok(Json::Array(cases.iter().map(case_json).collect()).to_string())
}

/// The sweep table's columns for these grid parameters.
#[pyfunction]
fn sweep_columns(grid_keys: Vec<String>) -> Vec<String> {
    sweep::columns(&grid_keys)
}

/// Run one sweep case (JSON) and return its table row (JSON list, as `sweep_columns`): the same
/// numbers `quadsim sweep` writes. A run that fails is a row with status `failed` and the reason.
#[pyfunction]
#[pyo3(signature = (source, edits, case, grid_keys, set="{}", fmu_dir=None, controller_instance="ctrl", stop=None, jacobi=false))]
#[allow(clippy::too_many_arguments)]
fn run_case(
    py: Python<'_>,
    source: &str,
    edits: &str,
    case: &str,
    grid_keys: Vec<String>,
    set: &str,
    fmu_dir: Option<PathBuf>,
    controller_instance: &str,
    stop: Option<f64>,
    jacobi: bool,
) -> PyResult<String> {
    let scn = build(source, edits).map_err(scenario_error)?;
    let case = case_of(case).map_err(scenario_error)?;
    let mut opts = options(set, None, stop, jacobi).map_err(scenario_error)?;
    opts.fmu_dir = fmu_dir;
    opts.hosting = hosting(py, false, None)?;
    let r = py.detach(|| sweep::run_case(&scn, &opts, &case, controller_instance));
    let cells: Vec<Json> = sweep::row(&scn.name, &r, &grid_keys)
        .into_iter()
        .map(|c| match c {
            Cell::Text(t) => json!(t),
            Cell::Real(x) => json!(x),
            Cell::Count(n) => json!(n),
            Cell::Empty => Json::Null,
        })
        .collect();
    Ok(Json::Array(cells).to_string())
}

#[pymodule]
fn _quadsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("QuadsimError", m.py().get_type::<QuadsimError>())?;
    m.add("ScenarioError", m.py().get_type::<ScenarioError>())?;
    m.add("RunError", m.py().get_type::<RunError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    for f in [
        wrap_pyfunction!(serve_fmu, m)?,
        wrap_pyfunction!(scenarios, m)?,
        wrap_pyfunction!(describe, m)?,
        wrap_pyfunction!(locate_fmus, m)?,
        wrap_pyfunction!(run, m)?,
        wrap_pyfunction!(read_csv, m)?,
        wrap_pyfunction!(sweep_cases, m)?,
        wrap_pyfunction!(sweep_columns, m)?,
        wrap_pyfunction!(run_case, m)?,
    ] {
        m.add_function(f)?;
    }
    Ok(())
}
