//! SSP archives: `quadsim export-ssp` then `quadsim run X.ssp` gives the run of the scenario
//! itself (every recorded column to 1e-12; it is bit for bit here), an archive in another
//! tool's style runs, and every hostile or unsupported archive is a one-line error (exit 1)
//! that names the archive and what is wrong. The other consumers (the SSP schemas, libcosim,
//! fmpy, pyssp-standard) are in tests/python/test_ssp.py.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use integration_tests::{lib_dir, packed_fmus, rewrite_fmu};
use quadsim::results::read_csv;

fn quadsim(args: &[&str]) -> Output {
    Command::new(lib_dir().join("quadsim")).args(args).env_remove("QUADSIM_FMU_DIR").output().unwrap()
}

fn ok(o: Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).to_string()
}

fn export(scenario: &str, out: &Path, extra: &[&str]) {
    let fmus = packed_fmus();
    let mut args = vec!["export-ssp", scenario, "--fmu-dir", fmus.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    ok(quadsim(&args));
}

fn run(what: &str, out: &Path, extra: &[&str]) {
    let fmus = packed_fmus();
    let mut args = vec!["run", what, "--no-plots", "--quiet", "--allow-loss", "--out", out.to_str().unwrap()];
    if !what.ends_with(".ssp") {
        args.extend_from_slice(&["--fmu-dir", fmus.to_str().unwrap()]);
    }
    args.extend_from_slice(extra);
    ok(quadsim(&args));
}

/// The wall-clock outputs (a solver's measured time) differ between any two runs.
fn timing(column: &str) -> bool {
    column.ends_with("solve_time") || column.ends_with("qp_time")
}

#[test]
fn an_exported_loop_runs_back_to_the_same_numbers() {
    let dir = tempfile::tempdir().unwrap();
    for scenario in ["default", "ch4-wind", "ch4-qnmpc"] {
        let ssp = dir.path().join(format!("{scenario}.ssp"));
        export(scenario, &ssp, &[]);
        let (a, b) = (dir.path().join(format!("{scenario}-ssp")), dir.path().join(format!("{scenario}-toml")));
        run(ssp.to_str().unwrap(), &a, &[]);
        run(scenario, &b, &[]);
        let (ha, ra) = read_csv(&a.join("results.csv")).unwrap();
        let (hb, rb) = read_csv(&b.join("results.csv")).unwrap();
        assert_eq!(ra.len(), rb.len(), "{scenario}: rows");
        let mut compared = 0;
        let mut worst = 0.0f64;
        for (j, name) in hb.iter().enumerate() {
            if timing(name) {
                continue;
            }
            let i = ha.iter().position(|h| h == name).unwrap_or_else(|| panic!("{scenario}: the SSP run lacks column {name}"));
            for (x, y) in ra.iter().zip(&rb) {
                // column 0 is the time
                let (u, v) = (x[i + 1], y[j + 1]);
                let d = (u - v).abs() / v.abs().max(1.0);
                worst = worst.max(d);
                assert!(d <= 1e-12, "{scenario}: {name} at t = {}: {u} (SSP) vs {v}", y[0]);
                compared += 1;
            }
        }
        let m = |d: &Path| -> serde_json::Value { serde_json::from_str(&std::fs::read_to_string(d.join("metrics.json")).unwrap()).unwrap() };
        let (ma, mb) = (m(&a), m(&b));
        for k in ["status", "prmse_cm", "armse_deg", "clearance"] {
            assert_eq!(ma[k], mb[k], "{scenario}: {k}");
        }
        println!("{scenario}: {compared} values, largest relative difference {worst:.1e}, status {}", ma["status"]);
        if scenario == "ch4-qnmpc" {
            // the time-varying mass and inertia came from signal FMUs
            assert!(ha.iter().any(|h| h == "sig_plant_mass_scale.y"), "{ha:?}");
            assert!(ma["clearance"]["min_m"].as_f64().is_some_and(|c| c > 0.0) && ma["clearance"]["kept"] == true, "{}", ma["clearance"]);
        }
    }
}

/// Rewrite the SSD of `src` with `edit` into `dst`.
fn with_ssd(src: &Path, dst: &Path, edit: impl Fn(&str) -> String, extra: &[(&str, &[u8])]) {
    rewrite_fmu(
        src,
        dst,
        |name, bytes| {
            if name == "SystemStructure.ssd" {
                Some((name.to_string(), edit(&String::from_utf8(bytes).unwrap()).into_bytes()))
            } else {
                Some((name.to_string(), bytes))
            }
        },
        extra,
    );
}

#[test]
fn hostile_and_unsupported_archives_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("default.ssp");
    export("default", &good, &["--stop", "1"]);
    let comp = r#"<ssd:Component name="wind" type="application/x-fmu-sharedlibrary" source="resources/dryden_wind.fmu">"#;
    type Edit = Box<dyn Fn(&str) -> String>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        ("escaping source", Box::new(|s| s.replace("resources/dryden_wind.fmu", "../dryden_wind.fmu")), "is not a relative path inside the archive"),
        ("remote source", Box::new(|s| s.replace("resources/dryden_wind.fmu", "https://example.org/x.fmu")), "is not a relative path inside the archive"),
        ("missing source", Box::new(|s| s.replace("resources/dryden_wind.fmu", "resources/none.fmu")), "'resources/none.fmu' is not in the archive"),
        ("nested system", Box::new(move |s| s.replace(comp, &format!(r#"<ssd:System name="inner"/>{comp}"#))), "nested system 'inner' is not supported"),
        ("system connector", Box::new(|s| s.replacen(r#"startElement="plant" "#, "", 1)), "system-level connectors are not supported"),
        ("no stop time", Box::new(|s| s.replace(r#" stopTime="1""#, "")), "no DefaultExperiment stopTime"),
        (
            "parameter mapping",
            Box::new(|s| s.replacen(r#"source="resources/wind.ssv"/>"#, r#"source="resources/wind.ssv"><ssd:ParameterMapping/></ssd:ParameterBinding>"#, 1)),
            "parameter mappings (ssd:ParameterMapping) are not supported",
        ),
        ("other component type", Box::new(|s| s.replacen("application/x-fmu-sharedlibrary", "application/x-ssp-package", 1)), "only FMUs"),
        (
            "not SSP 1 or 2.0",
            Box::new(|s| s.replacen(r#" version="1.0" name="default""#, r#" version="3.0" name="default""#, 1)),
            "this master reads SSP 1.x and 2.0",
        ),
        ("deep nesting", Box::new(|s| s.replace("<ssd:Units>", &("<a>".repeat(80) + &"</a>".repeat(80) + "<ssd:Units>"))), "nested deeper than 64"),
        ("broken XML", Box::new(|s| s.replace("</ssd:Elements>", "")), "not well-formed XML"),
        (
            "a String parameter",
            Box::new(|s| {
                s.replacen(r#"source="resources/wind.ssv"/>"#, r#"><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="s"><ssv:Parameters><ssv:Parameter name="W20"><ssv:String value="x"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>"#, 1)
            }),
            "is of type String",
        ),
        ("an unknown variable", Box::new(|s| s.replace(r#"endConnector="wind_vx""#, r#"endConnector="wind_vq""#)), "has no variable 'wind_vq'"),
    ];
    for (label, edit, want) in cases {
        let bad = dir.path().join(format!("{}.ssp", label.replace(' ', "-")));
        with_ssd(&good, &bad, |s| edit(s), &[]);
        let o = quadsim(&["run", bad.to_str().unwrap(), "--no-plots", "--quiet", "--out", dir.path().join("out").to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{label}: {err}");
        assert!(err.contains(want), "{label}: expected '{want}' in: {err}");
        assert!(!err.contains("panicked"), "{label}: {err}");
    }
    // archive-level checks (the same as for FMUs)
    let slip = dir.path().join("slip.ssp");
    with_ssd(&good, &slip, |s| s.to_string(), &[("../evil.txt", b"x")]);
    let not_zip = dir.path().join("text.ssp");
    std::fs::write(&not_zip, "not a zip").unwrap();
    let no_ssd = dir.path().join("no-ssd.ssp");
    rewrite_fmu(&good, &no_ssd, |name, bytes| (name != "SystemStructure.ssd").then(|| (name.to_string(), bytes)), &[]);
    for (path, want) in [(&slip, "escapes the extraction folder"), (&not_zip, "not a zip archive"), (&no_ssd, "no SystemStructure.ssd at the top")] {
        let o = quadsim(&["run", path.to_str().unwrap(), "--no-plots", "--quiet", "--out", dir.path().join("out").to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(want) && err.contains(path.file_name().unwrap().to_str().unwrap()), "expected '{want}' naming the file in: {err}");
    }
}

/// Our export without our annotation and libcosim's, as version 2.0 with OMSimulator's step of
/// `oms` s and the controller's period bound to it on the system (how OMSimulator writes one).
fn as_omsimulator_export(ssd: &str, oms: &str, keep_osp: bool) -> String {
    let ours = ssd.find(r#"<ssc:Annotation type="io.github.quadsim.scenario">"#).unwrap();
    let end = ssd[ours..].find("</ssc:Annotation>").unwrap() + ours + "</ssc:Annotation>".len();
    let mut s = format!("{}{}", &ssd[..ours], &ssd[end..]);
    s = s.replacen(r#" version="1.0" name="default""#, r#" version="2.0" name="default""#, 1);
    s = s.replacen(
        r#"<oms:FixedStepMaster description="oms-ma" stepSize="0.01"/>"#,
        &format!(r#"<oms:FixedStepMaster description="oms-ma" stepSize="{oms}"/>"#),
        1,
    );
    if !keep_osp {
        let a = s.find(r#"<ssc:Annotation type="com.opensimulationplatform">"#).unwrap();
        let b = s[a..].find("</ssc:Annotation>").unwrap() + a + "</ssc:Annotation>".len();
        s = format!("{}{}", &s[..a], &s[b..]);
    }
    let binding = format!(
        r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="system"><ssv:Parameters><ssv:Parameter name="ctrl.h"><ssv:Real value="{oms}"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#
    );
    s.replacen("    <ssd:Elements>", &format!("    {binding}\n    <ssd:Elements>"), 1)
}

#[test]
fn an_ssp_2_0_archive_runs_at_omsimulators_step_and_errors_name_the_archives_entry() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("default.ssp");
    export("default", &good, &["--stop", "1"]);
    // our export carries the step for OMSimulator too, first among the system's annotations
    let mut text = String::new();
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&good).unwrap()).unwrap();
    std::io::Read::read_to_string(&mut archive.by_name("SystemStructure.ssd").unwrap(), &mut text).unwrap();
    let system_notes = &text[text.find("  </ssd:Connections>").unwrap()..text.find("  </ssd:System>").unwrap()];
    let (oms, ours) = (system_notes.find("org.openmodelica").unwrap(), system_notes.find("io.github.quadsim.scenario").unwrap());
    assert!(oms < ours && !text.contains("\n  <ssd:Annotations>"), "{system_notes}");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        assert_eq!(std::fs::metadata(&good).unwrap().permissions().mode() & 0o777, 0o644);
    }

    // OMSimulator's 5 ms, version 2.0, no other step annotation: the run steps at 5 ms
    let oms = dir.path().join("oms.ssp");
    with_ssd(&good, &oms, |s| as_omsimulator_export(s, "0.005", false), &[]);
    let out = dir.path().join("oms-run");
    run(oms.to_str().unwrap(), &out, &[]);
    let (_, rows) = read_csv(&out.join("results.csv")).unwrap();
    assert_eq!(rows.len(), 201, "1 s at 5 ms");
    assert!((rows[1][0] - 0.005).abs() < 1e-15 && (rows[200][0] - 1.0).abs() < 1e-12);

    // two step annotations that disagree are refused, naming both
    let both = dir.path().join("both.ssp");
    with_ssd(&good, &both, |s| as_omsimulator_export(s, "0.005", true), &[]);
    let o = quadsim(&["run", both.to_str().unwrap(), "--no-plots", "--quiet", "--out", dir.path().join("both-run").to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("step annotations disagree") && err.contains("libcosim") && err.contains("OMSimulator") && err.contains("0.005"), "{err}");

    // a broken FMU inside the archive is named as archive!/entry, not by its temporary folder
    let broken = dir.path().join("broken.ssp");
    rewrite_fmu(&good, &broken, |name, bytes| Some((name.to_string(), if name == "resources/pid.fmu" { b"not a zip".to_vec() } else { bytes })), &[]);
    let o = quadsim(&["run", broken.to_str().unwrap(), "--no-plots", "--quiet", "--out", dir.path().join("broken-run").to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains(&format!("{}!/resources/pid.fmu", broken.display())), "{err}");
    assert!(!err.contains("/tmp/ssp-") && !err.contains(&std::env::temp_dir().join("ssp-").display().to_string()), "{err}");
}

fn scenario_file(dir: &Path, name: &str, inputs: &str) -> PathBuf {
    let head = format!("name = \"{name}\"\nstop = 1.0\nfmu_dir = \"{}\"", packed_fmus().display());
    let p = dir.join(format!("{name}.toml"));
    std::fs::write(&p, integration_tests::open_loop_toml(&head, inputs)).unwrap();
    p
}

#[test]
fn signals_without_an_ssp_form_are_refused_at_export_by_name() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), "time,v\n0,4.7\n1,4.8\n").unwrap();
    let table = scenario_file(dir.path(), "table", "[[input]]\nto = \"motors.T\"\nsignal = { kind = \"table\", file = \"t.csv\" }\n");
    let five = scenario_file(
        dir.path(),
        "five",
        &format!("[[input]]\nto = \"motors.T\"\nsignal = [{}]\n", ["{ kind = \"step\", value = 1.0, start = 0.5 }"; 5].join(", ")),
    );
    for (file, want) in
        [(&table, "[[input]] 'motors.T': a table signal has no SSP form"), (&five, "[[input]] 'motors.T' adds 5 signals; an SSP export carries at most 4")]
    {
        let out = dir.path().join("x.ssp");
        let o = quadsim(&["export-ssp", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(want), "expected '{want}' in: {err}");
        assert!(!out.exists(), "no archive is left behind");
    }
    // a constant input is a start value, not a signal FMU
    let constant = scenario_file(dir.path(), "constant", "[[input]]\nto = \"motors.T\"\nsignal = { kind = \"constant\", value = 4.765716 }\n");
    let out = dir.path().join("c.ssp");
    let said = ok(quadsim(&["export-ssp", constant.to_str().unwrap(), "--out", out.to_str().unwrap()]));
    assert!(said.contains("constant inputs as start values: motors.T"), "{said}");
    assert!(!said.contains("signal FMU"), "{said}");
}

#[test]
fn an_archive_in_another_tools_style_runs() {
    // a default namespace instead of `ssd:`, inline values with a prefix, a system-level
    // binding, no annotations (the step is the default 0.01 s), `./` in the source
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let hover = vehicle::MASS * vehicle::GRAVITY;
    let ssd = format!(
        r#"<?xml version="1.0"?>
<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:c="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:v="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="hover-elsewhere">
  <System name="top">
    <ParameterBindings><ParameterBinding><ParameterValues><v:ParameterSet version="1.0" name="sys"><v:Parameters>
      <v:Parameter name="plant.z0"><v:Real value="1"/></v:Parameter>
    </v:Parameters></v:ParameterSet></ParameterValues></ParameterBinding></ParameterBindings>
    <Elements>
      <Component name="plant" source="./resources/quadrotor.fmu"/>
      <Component name="motors" source="resources/motors.fmu">
        <ParameterBindings><ParameterBinding prefix="m."><ParameterValues><v:ParameterSet version="1.0" name="m"><v:Parameters>
          <v:Parameter name="m.T"><v:Real value="{hover:?}"/></v:Parameter>
        </v:Parameters></v:ParameterSet></ParameterValues></ParameterBinding></ParameterBindings>
      </Component>
    </Elements>
    <Connections>
      {}
    </Connections>
  </System>
  <DefaultExperiment startTime="0" stopTime="2"/>
</SystemStructureDescription>
"#,
        (1..=4)
            .map(|i| format!(r#"<Connection startElement="motors" startConnector="omega[{i}]" endElement="plant" endConnector="omega[{i}]"/>"#))
            .collect::<String>()
    );
    let path = dir.path().join("elsewhere.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("SystemStructure.ssd", o).unwrap();
    z.write_all(ssd.as_bytes()).unwrap();
    for f in ["quadrotor", "motors"] {
        z.start_file(format!("resources/{f}.fmu"), o).unwrap();
        z.write_all(&std::fs::read(fmus.join(format!("{f}.fmu"))).unwrap()).unwrap();
    }
    z.finish().unwrap();
    let scn = quadsim::scenario::Scenario::load(path.to_str().unwrap()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((scn.name.as_str(), scn.step, scn.stop), ("hover-elsewhere", 0.01, 2.0));
    // no step annotation: the default step, and the run says so
    assert!(scn.notes.iter().any(|n| n.contains("no step annotation") && n.contains("0.01 s")), "{:?}", scn.notes);
    let o = quadsim(&["run", path.to_str().unwrap(), "--no-plots", "--out", dir.path().join("said").to_str().unwrap()]);
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("warning: ") && String::from_utf8_lossy(&o.stderr).contains("no step annotation"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = dir.path().join("out");
    run(path.to_str().unwrap(), &out, &[]);
    let (h, rows) = read_csv(&out.join("results.csv")).unwrap();
    let z = h.iter().position(|c| c == "plant.z").unwrap() + 1;
    assert_eq!(rows.len(), 201);
    let last = rows.last().unwrap();
    // hover from z0 = 1 m (the system binding) at the hover thrust (the prefixed binding)
    assert!((last[z] - 1.0).abs() < 1e-6, "z after 2 s: {}", last[z]);
}
