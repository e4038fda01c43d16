//! The committed modelDescriptions/*.xml and docs/VARIABLES.md are what the code generates.
//! Regenerate with `quadsim model-descriptions` and `quadsim variables > docs/VARIABLES.md`.

use std::path::PathBuf;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn committed_model_descriptions_match_the_code() {
    for e in bundle::catalog::all() {
        let path = repo().join(format!("modelDescriptions/{}.xml", e.identifier));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|err| panic!("{}: {err}", path.display()));
        assert!(
            committed == (e.model_description)(),
            "{} differs from the declaration in code: run `target/release/quadsim model-descriptions` and commit",
            path.display()
        );
    }
}

#[test]
fn committed_variable_tables_match_the_code() {
    let committed = std::fs::read_to_string(repo().join("docs/VARIABLES.md")).unwrap();
    assert!(committed == bundle::catalog::variables_markdown(), "docs/VARIABLES.md is stale: run `target/release/quadsim variables > docs/VARIABLES.md`");
}

#[test]
fn guids_are_unique_and_every_output_is_in_model_structure() {
    let all = bundle::catalog::all();
    let mut guids: Vec<String> = Vec::new();
    for e in &all {
        let xml = (e.model_description)();
        let guid = xml.split("guid=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
        assert!(!guids.contains(&guid), "duplicate GUID {guid}");
        guids.push(guid);
        assert!(xml.contains(r#"fmiVersion="2.0""#));
        assert!(xml.contains(&format!(r#"modelIdentifier="{}""#, e.identifier)));
        assert!(xml.contains(r#"<DefaultExperiment startTime="0.0" stepSize="0.01"/>"#));
        let outputs = xml.matches(r#"causality="output""#).count();
        let listed = xml.split("<Outputs>").nth(1).unwrap().split("</Outputs>").next().unwrap().matches("<Unknown").count();
        assert_eq!(outputs, listed, "{}: every output in ModelStructure", e.identifier);
    }
}

#[test]
fn the_master_reads_back_what_the_export_layer_declares() {
    // one vocabulary both ways (fmi2_sys::schema): every variable of every FMU as cosim's
    // import reads the written XML is the declared one
    for e in bundle::catalog::all() {
        let info = quadsim::import::parse_model_description(&(e.model_description)()).unwrap_or_else(|err| panic!("{}: {err}", e.identifier));
        assert_eq!(info.variables.len(), e.variables.len(), "{}", e.identifier);
        for (vr, (read, declared)) in info.variables.iter().zip(e.variables).enumerate() {
            let what = format!("{}.{}", e.identifier, declared.name);
            assert_eq!((read.name.as_str(), read.vr as usize), (declared.name, vr), "{what}");
            assert_eq!((read.causality, read.variability), (declared.causality, declared.variability), "{what}");
            assert_eq!((read.min, read.max), (declared.min, declared.max), "{what}");
            if declared.kind == fmi2_export::Kind::Real && !declared.unit.is_empty() {
                assert_eq!(read.unit.as_deref(), Some(declared.unit), "{what}");
            }
            assert_eq!(read.description.as_deref(), Some(declared.description), "{what}");
        }
    }
}

#[test]
fn every_fmu_takes_the_vehicle_defaults_from_the_one_description() {
    // parameter name -> the vehicle description's value; every FMU that has the parameter
    // starts from it (read from the committed XML, as any tool would)
    let constants: &[(&str, f64)] = &[
        ("m", vehicle::MASS),
        ("g", vehicle::GRAVITY),
        ("Jx", vehicle::INERTIA[0]),
        ("Jy", vehicle::INERTIA[1]),
        ("Jz", vehicle::INERTIA[2]),
        ("K_x", vehicle::TRANSLATIONAL_DRAG[0]),
        ("K_y", vehicle::TRANSLATIONAL_DRAG[1]),
        ("K_z", vehicle::TRANSLATIONAL_DRAG[2]),
        ("b", vehicle::THRUST_COEFF),
        ("d", vehicle::DRAG_COEFF),
        ("l", vehicle::ARM),
        ("w_min", vehicle::ROTOR_MIN),
        ("w_max", vehicle::ROTOR_MAX),
        ("r_p", vehicle::PROP_RADIUS),
        ("span", vehicle::SPAN),
        ("K_pwm", vehicle::ROTOR_MAX),
    ];
    let mut checked = 0;
    for e in bundle::catalog::all() {
        let path = repo().join(format!("modelDescriptions/{}.xml", e.identifier));
        let info = quadsim::import::parse_model_description(&std::fs::read_to_string(&path).unwrap()).unwrap();
        for (name, value) in constants {
            if let Some(v) = info.variable(name) {
                let start: f64 = v.start.as_deref().unwrap_or_else(|| panic!("{}: {name} has no start", e.identifier)).parse().unwrap();
                assert_eq!(start, *value, "{}: parameter {name} starts at {start}, the vehicle description says {value}", e.identifier);
                checked += 1;
            }
        }
        // every controller knows the rotor limits it commands within
        if info.variable("phi_d").is_some() {
            for name in ["b", "d", "l", "w_min", "w_max", "m", "g", "Jx", "Jy", "Jz", "input_set"] {
                assert!(info.variable(name).is_some(), "controller {} has no parameter {name}", e.identifier);
            }
        }
    }
    assert!(checked >= 7 * 13 + 2 * 6, "only {checked} parameters compared");
}
