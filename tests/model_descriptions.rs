//! The committed modelDescriptions/*.xml and docs/VARIABLES.md are what the code generates.
//! Regenerate with `quadsim model-descriptions` and `quadsim variables > docs/VARIABLES.md`.

use std::path::PathBuf;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn committed_model_descriptions_match_the_code() {
    for e in quadsim::catalog::all() {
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
    assert!(committed == quadsim::catalog::variables_markdown(), "docs/VARIABLES.md is stale: run `target/release/quadsim variables > docs/VARIABLES.md`");
}

#[test]
fn guids_are_unique_and_every_output_is_in_model_structure() {
    let all = quadsim::catalog::all();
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
