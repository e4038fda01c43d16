//! modelDescription.xml generated from a model's declaration (FMI 2.0, Co-Simulation).
//!
//! Element order follows fmi2ModelDescription.xsd: CoSimulation, UnitDefinitions,
//! LogCategories, DefaultExperiment, ModelVariables, ModelStructure. The GUID is a UUID v5 of
//! the document written with an empty GUID, so any change of the interface (a name, unit,
//! start value, description, dependency) changes it and a stale binary refuses a new XML.

use std::fmt::Write;

use crate::model::Model;
use crate::variables::{Causality, Dependencies, Kind, Variability, Variable};
use fmi2_sys::schema::Initial;

/// Log categories the layer understands in `fmi2SetDebugLogging`.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Errors: always logged, even with debug logging off"),
    ("logStatusWarning", "Warnings"),
    ("logAll", "Everything, including informational messages"),
];

/// The communication step the FMUs are designed for (s).
pub const DEFAULT_STEP_SIZE: f64 = 0.01;

/// SI base-unit exponents (kg, m, s, rad) of every unit string a declaration may use.
pub fn base_unit(unit: &str) -> Option<[i32; 4]> {
    Some(match unit {
        "1" => [0, 0, 0, 0],
        "kg" => [1, 0, 0, 0],
        "m" => [0, 1, 0, 0],
        "s" => [0, 0, 1, 0],
        "rad" => [0, 0, 0, 1],
        "Hz" => [0, 0, -1, 0],
        "m/s" => [0, 1, -1, 0],
        "m/s2" => [0, 1, -2, 0],
        "rad/s" => [0, 0, -1, 1],
        "rad/s2" => [0, 0, -2, 1],
        "kg.m2" => [1, 2, 0, 0],
        "N" => [1, 1, -2, 0],
        "N.m" => [1, 2, -2, 0],
        "N.s/m" => [1, 0, -1, 0],
        "N.m.s/rad" => [1, 2, -1, -1],
        "N.s2/rad2" => [1, 1, 0, -2],
        "N.m.s2/rad2" => [1, 2, 0, -2],
        "m2/s2" => [0, 2, -2, 0],
        "m2" => [0, 2, 0, 0],
        "m2/s3" => [0, 2, -3, 0],
        "m2/s4" => [0, 2, -4, 0],
        "rad2" => [0, 0, 0, 2],
        "rad2/s2" => [0, 0, -2, 2],
        "m2/s5" => [0, 2, -5, 0],
        "rad2/s" => [0, 0, -1, 2],
        "rad2/s3" => [0, 0, -3, 2],
        "1/s" => [0, 0, -1, 0],
        "1/s2" => [0, 0, -2, 0],
        "1/s3" => [0, 0, -3, 0],
        "m.s" => [0, 1, 1, 0],
        "rad.s" => [0, 0, 1, 1],
        "1/m" => [0, -1, 0, 0],
        "1/m2" => [0, -2, 0, 0],
        "s2/m2" => [0, -2, 2, 0],
        "1/rad2" => [0, 0, 0, -2],
        "s2/rad2" => [0, 0, 2, -2],
        "1/N2" => [-2, -2, 4, 0],
        "1/(N.m)2" => [-2, -4, 4, 0],
        _ => return None,
    })
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// Shortest text that parses back to the same f64.
pub fn format_real(x: f64) -> String {
    format!("{x:?}")
}

/// Problems in a declaration that would make an invalid or misleading modelDescription.
pub fn check_declaration(vars: &[Variable]) -> Vec<String> {
    let mut problems = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        if vars[..i].iter().any(|w| w.name == v.name) {
            problems.push(format!("duplicate variable name '{}'", v.name));
        }
        if v.description.trim().is_empty() {
            problems.push(format!("'{}' has no description", v.name));
        }
        if !matches!(v.causality, Causality::Parameter | Causality::Input | Causality::Output) || v.variability == Variability::Constant {
            problems.push(format!(
                "'{}' is {} and {}: this layer exports parameters, inputs and outputs that are not constants",
                v.name,
                v.causality.as_str(),
                v.variability.as_str()
            ));
        }
        // a Real without a unit ("") is one whose unit is its connection's (a generic source)
        if v.kind == Kind::Real && !v.unit.is_empty() && base_unit(v.unit).is_none() {
            problems.push(format!("'{}' has unit '{}' without a UnitDefinition", v.name, v.unit));
        }
        if v.kind == Kind::Real && v.causality == Causality::Output {
            // fine: outputs have no start
        } else if !v.start.is_finite() {
            problems.push(format!("'{}' has a non-finite start value", v.name));
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                problems.push(format!("'{}' has min > max", v.name));
            }
        }
        if v.causality != Causality::Output && (v.min.is_some_and(|lo| v.start < lo) || v.max.is_some_and(|hi| v.start > hi)) {
            problems.push(format!("'{}' start value outside [min, max]", v.name));
        }
        if let Dependencies::Inputs(deps) = v.dependencies {
            for &d in deps {
                match vars.get(d as usize) {
                    Some(w) if w.causality == Causality::Input => {}
                    _ => problems.push(format!("'{}' depends on value reference {d}, which is not an input", v.name)),
                }
            }
        }
        if v.initially.iter().any(|&vr| vars.get(vr as usize).is_none_or(|i| i.causality != Causality::Input)) {
            problems.push(format!("'{}' initially depends on a value reference that is not an input", v.name));
        }
        if v.causality != Causality::Output && v.dependencies != Dependencies::None {
            problems.push(format!("'{}' declares dependencies but is not an output", v.name));
        }
    }
    problems
}

/// The modelDescription.xml of `M`, with its GUID.
pub fn model_description<M: Model>() -> String {
    write_document::<M>(&guid::<M>())
}

/// The GUID that `model_description::<M>()` carries and `fmi2Instantiate` checks.
pub fn guid<M: Model>() -> String {
    let draft = write_document::<M>("");
    format!("{{{}}}", uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, draft.as_bytes()))
}

fn write_document<M: Model>(guid: &str) -> String {
    let vars = M::VARIABLES;
    let problems = check_declaration(vars);
    assert!(problems.is_empty(), "invalid declaration of {}: {}", M::IDENTIFIER, problems.join("; "));
    let mut x = String::new();
    let id = M::IDENTIFIER;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{guid}" description="{}" generationTool="fmi2-export {}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(M::DESCRIPTION),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{id}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="{}" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        M::VARIABLE_STEP
    );
    unit_definitions(&mut x, vars);
    let _ = writeln!(x, "  <LogCategories>");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(x, r#"    <Category name="{name}" description="{desc}"/>"#);
    }
    let _ = writeln!(x, "  </LogCategories>");
    let _ = writeln!(x, r#"  <DefaultExperiment startTime="0.0" stepSize="{}"/>"#, format_real(DEFAULT_STEP_SIZE));
    model_variables(&mut x, vars);
    model_structure(&mut x, vars);
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// `UnitDefinitions`: every unit of a Real, in order of first use, with its SI base units.
fn unit_definitions(x: &mut String, vars: &[Variable]) {
    // Units, in order of first use.
    let mut units: Vec<&str> = Vec::new();
    for v in vars.iter().filter(|v| v.kind == Kind::Real && !v.unit.is_empty()) {
        if !units.contains(&v.unit) {
            units.push(v.unit);
        }
    }
    if !units.is_empty() {
        let _ = writeln!(x, "  <UnitDefinitions>");
        for u in &units {
            let e = base_unit(u).expect("checked above");
            let mut attrs = String::new();
            for (name, exp) in ["kg", "m", "s", "rad"].iter().zip(e) {
                if exp != 0 {
                    let _ = write!(attrs, r#" {name}="{exp}""#);
                }
            }
            let _ = writeln!(x, r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#, escape(u));
        }
        let _ = writeln!(x, "  </UnitDefinitions>");
    }
}

/// `ModelVariables`: each variable with its index comment.
fn model_variables(x: &mut String, vars: &[Variable]) {
    let _ = writeln!(x, "  <ModelVariables>");
    for (i, v) in vars.iter().enumerate() {
        let _ = writeln!(x, "    <!-- index {} -->", i + 1);
        let initial = match v.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output => Some(Initial::Calculated),
            _ => None,
        };
        let initial = initial.map(|i| format!(r#" initial="{}""#, i.as_str())).unwrap_or_default();
        let _ = writeln!(
            x,
            r#"    <ScalarVariable name="{}" valueReference="{i}" description="{}" causality="{}" variability="{}"{initial}>"#,
            escape(v.name),
            escape(v.description),
            v.causality.as_str(),
            v.variability.as_str(),
        );
        let elem = type_element(v);
        let _ = writeln!(x, "      {elem}");
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
}

/// The type element of a variable: unit, range and (except for outputs) start.
fn type_element(v: &Variable) -> String {
    let has_start = v.causality != Causality::Output;
    match v.kind {
        Kind::Real => {
            let mut s = if v.unit.is_empty() { "<Real".to_string() } else { format!(r#"<Real unit="{}""#, escape(v.unit)) };
            if let Some(lo) = v.min {
                let _ = write!(s, r#" min="{}""#, format_real(lo));
            }
            if let Some(hi) = v.max {
                let _ = write!(s, r#" max="{}""#, format_real(hi));
            }
            if has_start {
                let _ = write!(s, r#" start="{}""#, format_real(v.start));
            }
            s + "/>"
        }
        Kind::Integer => {
            let mut s = String::from("<Integer");
            if let Some(lo) = v.min {
                let _ = write!(s, r#" min="{}""#, lo as i64);
            }
            if let Some(hi) = v.max {
                let _ = write!(s, r#" max="{}""#, hi as i64);
            }
            if has_start {
                let _ = write!(s, r#" start="{}""#, v.start as i64);
            }
            s + "/>"
        }
        Kind::Boolean => {
            if has_start {
                format!(r#"<Boolean start="{}"/>"#, v.start != 0.0)
            } else {
                "<Boolean/>".to_string()
            }
        }
    }
}

/// `ModelStructure`: every output with its direct dependencies, and the initial unknowns with
/// theirs.
fn model_structure(x: &mut String, vars: &[Variable]) {
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<(usize, &Variable)> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    let inputs: Vec<usize> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input).map(|(i, _)| i + 1).collect();
    if !outputs.is_empty() {
        let _ = writeln!(x, "    <Outputs>");
        for (i, v) in &outputs {
            let deps: Vec<usize> = match v.dependencies {
                Dependencies::None => vec![],
                Dependencies::AllInputs => inputs.clone(),
                Dependencies::Inputs(list) => {
                    let mut d: Vec<usize> = list.iter().map(|&vr| vr as usize + 1).collect();
                    d.sort_unstable();
                    d.dedup();
                    d
                }
            };
            let deps: Vec<String> = deps.iter().map(|d| d.to_string()).collect();
            let _ = writeln!(x, r#"      <Unknown index="{}" dependencies="{}"/>"#, i + 1, deps.join(" "));
        }
        let _ = writeln!(x, "    </Outputs>");
        // at initialization an output depends on the inputs it feeds through and on the
        // parameters (the knowns with initial="exact"); listing them keeps tools from
        // assuming every input, which makes an algebraic loop of any closed loop
        let parameters: Vec<usize> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Parameter).map(|(i, _)| i + 1).collect();
        let _ = writeln!(x, "    <InitialUnknowns>");
        for (i, v) in &outputs {
            let mut deps: Vec<usize> = match v.dependencies {
                Dependencies::None => vec![],
                Dependencies::AllInputs => inputs.clone(),
                Dependencies::Inputs(list) => list.iter().map(|&vr| vr as usize + 1).collect(),
            };
            deps.extend(v.initially.iter().map(|&vr| vr as usize + 1));
            deps.extend(&parameters);
            deps.sort_unstable();
            deps.dedup();
            let deps: Vec<String> = deps.iter().map(|d| d.to_string()).collect();
            let _ = writeln!(x, r#"      <Unknown index="{}" dependencies="{}"/>"#, i + 1, deps.join(" "));
        }
        let _ = writeln!(x, "    </InitialUnknowns>");
    }
    let _ = writeln!(x, "  </ModelStructure>");
}

/// A Markdown table of the variables (for the README / docs).
pub fn markdown_table<M: Model>() -> String {
    let mut s = format!(
        "### `{}`\n\n{}\n\n| name | causality | type | unit | start | range | description |\n|---|---|---|---|---|---|---|\n",
        M::IDENTIFIER,
        M::DESCRIPTION
    );
    for v in M::VARIABLES {
        let kind = match v.kind {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        };
        let start = if v.causality == Causality::Output {
            String::new()
        } else if v.kind == Kind::Boolean {
            (v.start != 0.0).to_string()
        } else {
            format_real(v.start)
        };
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (lo, hi) => format!("[{}, {}]", lo.map(format_real).unwrap_or_else(|| "-inf".into()), hi.map(format_real).unwrap_or_else(|| "inf".into())),
        };
        let causality = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Tunable) => "parameter (tunable)",
            (c, _) => c.as_str(),
        };
        let _ = writeln!(s, "| `{}` | {} | {} | {} | {} | {} | {} |", v.name, causality, kind, v.unit, start, range, v.description.replace('|', "\\|"));
    }
    s
}

/// `documentation/index.html` for the FMU archive.
pub fn documentation_html<M: Model>() -> String {
    let mut rows = String::new();
    for v in M::VARIABLES {
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(v.name),
            v.causality.as_str(),
            escape(v.unit),
            if v.causality == Causality::Output { String::new() } else { format_real(v.start) },
            escape(v.description)
        );
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n<h1>{id}</h1>\n<p>{}</p>\n<p>FMI 2.0 Co-Simulation, default communication step {} s.</p>\n<table border=\"1\"><tr><th>name</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        escape(M::DESCRIPTION),
        DEFAULT_STEP_SIZE,
        id = M::IDENTIFIER
    )
}
