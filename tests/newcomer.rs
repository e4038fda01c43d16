//! What a new user meets: runs from any directory, runs that record how they were made, plots
//! that explain themselves, the animation.

use std::path::{Path, PathBuf};
use std::process::Command;

use integration_tests::{lib_dir, packed_fmus};
use quadsim::runner::execute;
use quadsim::scenario::Scenario;
use quadsim::sim::RunOptions;

fn quadsim() -> PathBuf {
    lib_dir().join("quadsim")
}

/// `quadsim run ARGS --no-plots` with the packed FMUs into `out`; it must succeed.
fn run_into(out: &Path, args: &[&str]) -> std::process::Output {
    let fmus = packed_fmus();
    let o = Command::new(quadsim())
        .arg("run")
        .args(args)
        .args(["--no-plots", "--fmu-dir", fmus.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

fn metrics(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap()
}

#[test]
fn runs_work_from_any_directory_and_say_where_they_looked() {
    let elsewhere = tempfile::tempdir().unwrap();
    // the binary finds the FMUs of the repository it was built in (target/fmus, packed by the
    // test command), from a folder that has none
    let o = Command::new(quadsim())
        .args(["run", "--stop", "0.5", "--no-plots", "--quiet", "--out", "out"])
        .current_dir(elsewhere.path())
        .env_remove("QUADSIM_FMU_DIR")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(metrics(&elsewhere.path().join("out"))["status"], "ok");
    // a copy of the binary outside the repository, with no FMUs anywhere: the error lists the
    // places and the fix
    let exe = elsewhere.path().join("bin/quadsim");
    std::fs::create_dir_all(exe.parent().unwrap()).unwrap();
    std::fs::copy(quadsim(), &exe).unwrap();
    let empty = elsewhere.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = Command::new(&exe).args(["run", "--no-plots", "--quiet"]).current_dir(&empty).env("QUADSIM_FMU_DIR", &empty).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    for part in ["quadrotor.fmu", "QUADSIM_FMU_DIR", "quadsim pack --out", "--fmu-dir"] {
        assert!(err.contains(part), "the error should mention {part}: {err}");
    }
    assert!(err.contains(&empty.display().to_string()), "{err}");
}

#[test]
fn metrics_json_records_the_run_well_enough_to_repeat_it() {
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("first");
    let o = Command::new(quadsim())
        .args([
            "run",
            "hover",
            "--controller",
            "smc",
            "--seed",
            "7",
            "--set",
            "plant.x0=0.8",
            "--set",
            "ctrl.delay=true",
            "--stop",
            "3",
            "--jacobi",
            "--no-plots",
            "--quiet",
            "--fmu-dir",
        ])
        .arg(packed_fmus())
        .arg("--out")
        .arg(&first)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m1 = metrics(&first);
    let p = &m1["provenance"];
    for key in ["scenario", "controller", "seed", "set", "stop", "order", "fmus", "quadsim_version", "git_commit", "started_utc", "title"] {
        assert!(!p[key].is_null(), "provenance lacks {key}: {p}");
    }
    for f in p["fmus"].as_array().unwrap() {
        assert!(f["guid"].as_str().unwrap().starts_with('{'));
    }
    // the same run rebuilt from what metrics.json recorded
    let mut args: Vec<String> = vec!["run".into(), p["scenario"].as_str().unwrap().into()];
    if let Some(c) = p["controller"].as_str() {
        args.extend(["--controller".into(), c.into()]);
    }
    args.extend(["--seed".into(), p["seed"].to_string(), "--stop".into(), p["stop"].to_string()]);
    for s in p["set"].as_array().unwrap() {
        args.extend(["--set".into(), s.as_str().unwrap().into()]);
    }
    if p["order"] == "jacobi" {
        args.push("--jacobi".into());
    }
    let second = dir.path().join("second");
    let o = Command::new(quadsim())
        .args(&args)
        .args(["--no-plots", "--quiet", "--fmu-dir"])
        .arg(p["fmu_dir"].as_str().unwrap())
        .arg("--out")
        .arg(&second)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m2 = metrics(&second);
    let close = |a: &serde_json::Value, b: &serde_json::Value, what: &str| {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "{what}: {a} against {b}");
    };
    for key in ["prmse_cm", "armse_deg", "max_position_error_m"] {
        close(&m1[key], &m2[key], key);
    }
    for key in ["cse", "cee"] {
        for (a, b) in m1[key].as_array().unwrap().iter().zip(m2[key].as_array().unwrap()) {
            close(a, b, key);
        }
    }
    assert_eq!(m1["samples"], m2["samples"]);
    assert_eq!(m1["status"], m2["status"]);
}

/// The text elements of an SVG, trimmed.
fn svg_texts(path: &Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    svg.split("<text").skip(1).filter_map(|t| Some(t[t.find('>')? + 1..t.find("</text>")?].trim().to_string())).collect()
}

#[test]
fn every_plot_of_a_run_has_its_title_and_labelled_axes() {
    let dir = tempfile::tempdir().unwrap();
    let mut scn = Scenario::load("ch4-qnmpc").unwrap();
    scn.stop = 2.0;
    let o = RunOptions { fmu_dir: Some(packed_fmus()), out: Some(dir.path().to_path_buf()), ..Default::default() };
    let run = execute(&scn, &o, &[]).unwrap();
    let title = quadsim::runner::run_title(&scn, None);
    assert_eq!(title, "ch4-qnmpc with qnmpc");
    let written = quadsim::plots::study_plots(&run, &scn.metrics, &title, dir.path()).unwrap();
    let names: Vec<String> = written.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    for expected in [
        "position.svg",
        "attitude.svg",
        "inputs.svg",
        "trajectory_3d.svg",
        "obstacles_3d.svg",
        "obstacles_top.svg",
        "obstacles_side.svg",
        "clearance.svg",
        "quaternion_error.svg",
        "rotor_speeds.svg",
    ] {
        assert!(names.iter().any(|n| n == expected), "{expected} not drawn: {names:?}");
    }
    for p in &written {
        let texts = svg_texts(p);
        let name = p.file_name().unwrap().to_string_lossy();
        assert!(texts.iter().any(|t| t.contains(&title)), "{name}: no title '{title}'");
        let labels: &[&str] = match name.as_ref() {
            "trajectory_3d.svg" | "obstacles_3d.svg" => &["x (m)", "y (m)", "z (m)", "start"],
            "obstacles_top.svg" => &["x (m)", "y (m)"],
            "obstacles_side.svg" => &["y (m)", "z (m)"],
            "position.svg" | "clearance.svg" => &["t (s)", "m"],
            "attitude.svg" => &["t (s)", "deg"],
            "inputs.svg" => &["t (s)", "N", "N.m"],
            "rotor_speeds.svg" => &["t (s)", "rad/s", "limit"],
            _ => &["t (s)"],
        };
        for l in labels {
            assert!(texts.iter().any(|t| t == l), "{name}: no label {l}: {texts:?}");
        }
        assert!(!texts.iter().any(|t| t == "-0"), "{name}: a tick reads -0");
    }
}

#[test]
fn the_sweep_box_plot_shows_outliers_and_counts() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("box.svg");
    let groups = vec![("psmc".to_string(), vec![1.0, 1.1, 1.2, 1.15, 1.05, 9.0]), ("pid".to_string(), vec![2.0, 2.2, 2.1])];
    quadsim::plots::box_plot(&path, "study: PRMSE over seeds", "cm", &groups).unwrap();
    let texts = svg_texts(&path);
    for l in ["psmc (n = 6)", "pid (n = 3)", "study: PRMSE over seeds", "cm"] {
        assert!(texts.iter().any(|t| t == l), "no text {l}: {texts:?}");
    }
    // the one outlier (9 cm, beyond 1.5 IQR) is a circle
    assert_eq!(std::fs::read_to_string(&path).unwrap().matches("<circle").count(), 1, "one outlier circle");
}

#[test]
fn animate_writes_one_frame_per_interval() {
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("run");
    let o = Command::new(quadsim())
        .args(["run", "ch4-qnmpc", "--stop", "2", "--no-plots", "--quiet", "--fmu-dir"])
        .arg(packed_fmus())
        .arg("--out")
        .arg(&run_dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let gif_path = dir.path().join("run.gif");
    let o = Command::new(quadsim()).args(["animate"]).arg(&run_dir).arg("--out").arg(&gif_path).args(["--fps", "10", "--size", "200x160"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // 2 s at 10 frames per second in real time: frames at 0, 0.1, ..., 2.0 s
    let mut decoder = gif::DecodeOptions::new().read_info(std::fs::File::open(&gif_path).unwrap()).unwrap();
    assert_eq!((decoder.width(), decoder.height()), (200, 160));
    let mut frames = 0;
    let mut first: Option<Vec<u8>> = None;
    let mut differs = false;
    while let Some(f) = decoder.read_next_frame().unwrap() {
        assert_eq!(f.delay, 10, "10 cs per frame");
        match &first {
            None => first = Some(f.buffer.to_vec()),
            Some(b) => differs |= *b != f.buffer.to_vec(),
        }
        frames += 1;
    }
    assert_eq!(frames, 21);
    assert!(differs, "the frames show the vehicle moving");
    // twice the speed: half the frames (0, 0.2, ..., 2.0 s)
    let o = Command::new(quadsim())
        .args(["animate"])
        .arg(&run_dir)
        .arg("--out")
        .arg(&gif_path)
        .args(["--fps", "10", "--speed", "2", "--size", "200x160"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&o.stdout).contains("11 frames"), "{}", String::from_utf8_lossy(&o.stdout));
    // a bad option is a clear error
    let o = Command::new(quadsim()).args(["animate"]).arg(&run_dir).arg("--out").arg(&gif_path).args(["--fps", "0"]).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--fps"));
}

#[test]
fn every_built_in_scenario_shown_runs_as_a_file_of_its_own_and_equals_the_built_in() {
    // `quadsim scenarios --show NAME > my.toml; quadsim run my.toml`: the shown scenario has its
    // bases merged in, so it runs as it is, and gives the built-in's run (1 s of each)
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let run = |what: &str, out: &Path| {
        let o = Command::new(quadsim())
            .args(["run", what, "--stop", "1", "--no-plots", "--quiet", "--allow-loss", "--fmu-dir", fmus.to_str().unwrap(), "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{what}: {}", String::from_utf8_lossy(&o.stderr));
        quadsim::results::read_csv(&out.join("results.csv")).unwrap()
    };
    for (name, _) in quadsim::scenario::BUILTIN {
        let o = Command::new(quadsim()).args(["scenarios", "--show", name]).output().unwrap();
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        let file = dir.path().join(format!("{name}.toml"));
        std::fs::write(&file, &o.stdout).unwrap();
        let (cols, copied) = run(file.to_str().unwrap(), &dir.path().join(format!("{name}-copy")));
        let (cols2, built_in) = run(name, &dir.path().join(name));
        assert_eq!(cols, cols2, "{name}: the columns differ");
        let timing: Vec<bool> = cols.iter().map(|c| c.ends_with("solve_time") || c.ends_with("qp_time")).collect();
        for (k, (a, b)) in copied.iter().zip(&built_in).enumerate() {
            // column 0 is the time; cols names the recorded columns after it
            let same = a.iter().zip(b).enumerate().all(|(i, (x, y))| x.to_bits() == y.to_bits() || (i > 0 && timing[i - 1]));
            assert!(same, "{name}: row {k} differs between the shown file and the built-in");
        }
        assert_eq!(copied.len(), built_in.len(), "{name}");
    }
}

#[test]
fn a_run_of_no_steps_is_refused_with_what_to_change() {
    // `--stop 0` used to exit 0 with "0 samples" and a PRMSE of NaN
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let o = Command::new(quadsim())
        .args(["run", "hover", "--stop", "0", "--no-plots", "--quiet", "--fmu-dir", fmus.to_str().unwrap(), "--out", dir.path().join("o").to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("--stop") && err.contains("nothing to simulate") && err.lines().count() == 1, "{err}");
    assert!(!dir.path().join("o").join("metrics.json").exists(), "nothing ran, nothing written");
}

#[test]
fn bad_input_gets_the_documented_exit_code_and_a_message_naming_what_to_change() {
    // (label, arguments after `run`, a scenario file's text or none, exit code, what the first
    // line of stderr must say); a usage error is 2, a bad scenario or value 1
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let ssp = dir.path().join("default.ssp");
    let o = Command::new(quadsim())
        .args(["export-ssp", "default", "--stop", "1", "--quiet", "--fmu-dir", fmus.to_str().unwrap(), "--out", ssp.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let head = "name = \"t\"\nextends = [\"loop\"]\n";
    type Case<'a> = (&'a str, Vec<&'a str>, Option<String>, i32, Vec<&'a str>);
    let cases: Vec<Case<'_>> = vec![
        ("--set without a value", vec!["--set", "plant.m"], None, 2, vec!["--set", "expected instance.variable=value"]),
        ("--set with a word", vec!["--set", "plant.m=abc"], None, 2, vec!["--set", "'abc' is not a number or boolean"]),
        ("a boolean for a Real", vec!["--set", "plant.m=true"], None, 1, vec!["plant.m is a Real variable", "true does not fit"]),
        ("a fraction for an Integer", vec!["--set", "plant.model=1.5"], None, 1, vec!["plant.model is an Integer variable"]),
        ("a mistyped controller", vec!["--controller", "nmcp"], None, 1, vec!["'nmcp.fmu' (instance 'ctrl')", "did you mean 'nmpc.fmu'?"]),
        ("no steps", vec!["--stop", "0"], None, 1, vec!["--stop", "nothing to simulate"]),
        (
            "a string parameter",
            vec![],
            Some(format!("{head}stop = 1.0\nparameters = {{ trajectory = \"helix\" }}\n")),
            1,
            vec!["t.toml", "`parameters.trajectory` (line 4)", "a number or a boolean"],
        ),
        ("a string stop time", vec![], Some(format!("{head}stop = \"five\"\n")), 1, vec!["t.toml", "`stop` (line 3)", "expected a number"]),
        (
            "a misspelt key",
            vec![],
            Some(format!("{head}stpo = 5.0\n")),
            1,
            vec!["t.toml", "missing field `stop`", "'stpo' (line 3) is unknown: did you mean 'stop'?"],
        ),
        ("an unknown key", vec![], Some(format!("{head}stop = 1.0\nseeed = 3\n")), 1, vec!["t.toml", "unknown key 'seeed'", "did you mean 'seed'?"]),
        (
            "controller parameters without the list",
            vec![],
            Some(format!("{head}stop = 1.0\n[controller_parameters.nmpc]\nN = 3\n")),
            1,
            vec!["[controller_parameters.nmpc] needs the scenario's `controllers` list"],
        ),
        (
            "an FMU that is nowhere",
            vec![],
            Some(format!("{head}stop = 1.0\n[[fmu]]\nname = \"w\"\npath = \"nosuch.fmu\"\n")),
            1,
            vec!["'nosuch.fmu' (instance 'w')"],
        ),
        (
            "a non-finite limit",
            vec![],
            Some(format!("{head}stop = 1.0\n[metrics]\ninputs = [\"ctrl.T\"]\ninput_min = [nan]\n")),
            1,
            vec!["metrics.input_min holds NaN"],
        ),
        (
            "a non-finite tracking bound",
            vec![],
            Some(format!("{head}stop = 1.0\n[tracking]\npeak_m = nan\n")),
            1,
            vec!["t.toml", "tracking.peak_m = NaN", "finite number >= 0"],
        ),
        ("a misspelt tracking key", vec![], Some(format!("{head}stop = 1.0\n[tracking]\npeak = 0.2\n")), 1, vec!["t.toml", "peak"]),
        ("a controller swap on an archive", vec![ssp.to_str().unwrap(), "--controller", "nmpc"], None, 1, vec!["not supported for an SSP archive"]),
    ];
    for (label, args, file, code, want) in cases {
        let mut all = vec!["run".to_string()];
        if let Some(text) = &file {
            let path = dir.path().join("t.toml");
            std::fs::write(&path, text).unwrap();
            all.push(path.display().to_string());
        }
        all.extend(args.iter().map(|s| s.to_string()));
        all.extend(["--quiet", "--no-plots", "--fmu-dir", fmus.to_str().unwrap(), "--out", dir.path().join("o").to_str().unwrap()].map(String::from));
        let o = Command::new(quadsim()).args(&all).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        let first = err.lines().next().unwrap_or("");
        assert_eq!(o.status.code(), Some(code), "{label}: {err}");
        for w in want {
            assert!(first.contains(w), "{label}: expected '{w}' in the first line: {first}");
        }
        if code == 1 {
            assert_eq!(err.lines().count(), 1, "{label}: one line: {err}");
        }
    }
    // a QUADSIM_FMU_DIR that is not a folder is said, not silently ignored
    let o = Command::new(quadsim())
        .args(["run", "--stop", "0.1", "--quiet", "--no-plots", "--fmu-dir", fmus.to_str().unwrap(), "--out", dir.path().join("w").to_str().unwrap()])
        .env("QUADSIM_FMU_DIR", "/nonexistent")
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("QUADSIM_FMU_DIR=/nonexistent is not a folder"), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_run_far_off_its_reference_is_degraded_and_never_said_to_track() {
    // ch3-robust-spiral: SMC is not lost but ends a metre off (PRMSE 1 m, a 4.5 m peak); IBC
    // stays within the default bounds (PRMSE <= 30 cm, <= 0.5 m after 5 s)
    for (controller, verdict) in [("smc", "degraded"), ("ibc", "tracks")] {
        let dir = tempfile::tempdir().unwrap();
        let o = run_into(dir.path(), &["ch3-robust-spiral", "--controller", controller]);
        let first = String::from_utf8_lossy(&o.stdout).lines().next().unwrap_or("").to_string();
        let m = metrics(dir.path());
        assert_eq!((m["status"].as_str(), m["verdict"].as_str()), (Some("ok"), Some(verdict)), "{controller}: {first}");
        let outside = m["tracking"]["outside"].as_array().unwrap();
        if verdict == "degraded" {
            assert!(!first.contains("tracks") && first.contains("DEGRADED"), "{first}");
            assert!(first.contains("PRMSE 100.81 cm > 30 cm") && first.contains("m > 0.5 m after 5 s"), "{first}");
            assert_eq!(outside.len(), 2, "{m}");
        } else {
            assert!(first.contains("tracks (PRMSE ≤ 30 cm, peak error ≤ 0.5 m after 5 s)"), "{first}");
            assert!(outside.is_empty() && m["tracking"]["peak_after_m"].as_f64().unwrap() <= 0.5, "{m}");
        }
    }
}

#[test]
fn the_status_line_and_the_provenance_name_the_controller() {
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let o = Command::new(quadsim())
        .args(["run", "--stop", "0.5", "--no-plots", "--fmu-dir", fmus.to_str().unwrap(), "--out", dir.path().to_str().unwrap()])
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.lines().next().unwrap_or("").contains("scenario default, controller pid"), "{out}");
    assert_eq!(metrics(dir.path())["provenance"]["controller"], "pid");
    assert!(!out.contains("does not by the end"), "{out}");
}

#[test]
fn the_step_time_table_counts_every_fmi_call_so_a_predictive_solve_shows_under_its_instance() {
    // PSMC solves when its outputs are read (fmi2GetReal of the communication point), not in
    // fmi2DoStep: the time of all its calls holds the solve, fmi2DoStep alone does not
    let dir = tempfile::tempdir().unwrap();
    let o = run_into(dir.path(), &["default", "--controller", "psmc", "--stop", "2"]);
    let m = metrics(dir.path());
    let of = |table: &str, inst: &str| m[table].as_array().unwrap().iter().find(|t| t["instance"] == inst).unwrap()["median_us"].as_f64().unwrap();
    let (calls, do_step) = (of("call_time", "ctrl"), of("step_time", "ctrl"));
    assert!(calls >= 10.0 * do_step && calls > 10.0, "ctrl: all calls {calls} us, fmi2DoStep {do_step} us");
    for inst in ["plant", "motors", "wind"] {
        assert!(of("call_time", inst) >= of("step_time", inst), "{inst}: all calls include fmi2DoStep");
    }
    assert!(String::from_utf8_lossy(&o.stdout).contains("ctrl       all calls mean"), "{}", String::from_utf8_lossy(&o.stdout));
}
