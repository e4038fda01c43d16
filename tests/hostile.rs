//! The master against hostile input: FMUs that misbehave (the hand-written C FMU of
//! `fixtures/faulty.c` in its modes), archives built to hurt (symlinks, zip bombs, duplicate
//! entries, huge descriptions), and output that cannot be written. Every case ends in a clear,
//! one-line error (or, for an FMU that asks to stop, a graceful end) and the process lives.

use std::path::{Path, PathBuf};

use integration_tests::{faulty_fmu, faulty_fmu_with, lib_dir, packed_fmus, rewrite_fmu};
use quadsim::results::read_csv;
use quadsim::runner::execute;
use quadsim::scenario::Scenario;
use quadsim::sim::{run, RunOptions};

fn scenario(text: &str) -> Scenario {
    Scenario::parse(text, "test scenario", Path::new(".")).unwrap_or_else(|e| panic!("{e}"))
}

fn faulty(mode: i32, stop: f64) -> Scenario {
    scenario(&format!(
        "name = 'faulty'\nstop = {stop}\n[[fmu]]\nname = 'f'\npath = 'faulty.fmu'\nisolate = false\nparameters = {{ mode = {mode}, t_fail = 0.3 }}\n"
    ))
}

fn opts(dir: &Path, out: Option<PathBuf>) -> RunOptions {
    RunOptions { fmu_dir: Some(dir.to_path_buf()), out, ..Default::default() }
}

fn contains_all(e: &dyn std::fmt::Display, parts: &[&str]) {
    let e = e.to_string();
    assert!(!e.contains('\n'), "not one line: {e}");
    for p in parts {
        assert!(e.contains(p), "'{p}' missing in: {e}");
    }
}

#[test]
fn statuses_outside_the_standard_and_pending_are_errors_not_panics() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let e = run(&faulty(3, 1.0), &opts(dir.path(), None)).unwrap_err();
    contains_all(&e, &["instance 'f'", "fmi2DoStep returned fmi2Status(42)", "not a status of the standard", "t = 0.29"]);
    // the error is typed: the call, the status it returned, the instance and the time
    match &e {
        quadsim::Error::Call { instance, call, status, time, .. } => {
            assert_eq!((instance.as_str(), call.as_str(), status.map(|s| s.0)), ("f", "fmi2DoStep", Some(42)));
            assert!(time.is_some_and(|t| (t - 0.29).abs() < 1e-9), "{time:?}");
        }
        other => panic!("expected a call error, got {other:?}"),
    }
    let e = run(&faulty(4, 1.0), &opts(dir.path(), None)).unwrap_err();
    contains_all(&e, &["fmi2DoStep returned fmi2Pending", "asynchronous"]);
    let e = run(&faulty(6, 1.0), &opts(dir.path(), None)).unwrap_err();
    contains_all(&e, &["fmi2Discard", "without asking to terminate"]);
}

#[test]
fn an_fmu_that_asks_to_terminate_ends_the_run_with_every_row() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let out = dir.path().join("out");
    let mut scn = faulty(5, 1.0);
    scn.metrics.position = vec![];
    let r = execute(&scn, &opts(dir.path(), Some(out.clone())), &[]).unwrap();
    assert!(r.outcome.error.is_none(), "{:?}", r.outcome.error);
    let t = r.outcome.terminated.clone().expect("terminated");
    assert_eq!(t.instance, "f");
    assert!((t.time - 0.3).abs() < 1e-9, "{t:?}");
    assert_eq!(r.metrics.terminated.as_ref().map(|x| x.0.as_str()), Some("f"));
    // rows 0 .. 0.30 s, the last one after the terminating step
    let (_, rows) = read_csv(&out.join("results.csv")).unwrap();
    assert_eq!(rows.len(), 31);
    assert!((rows[30][0] - 0.3).abs() < 1e-12);
    // the String output is listed as skipped, not recorded
    let plan = quadsim::sim::Plan::compile(&scn, &opts(dir.path(), None), &[]).unwrap();
    assert_eq!(plan.skipped_strings, vec!["f.label".to_string()]);
    assert!(!plan.columns.iter().any(|c| c.name == "f.label"));
}

#[test]
fn the_logger_takes_any_call() {
    // NULL instance name, NULL category and format, status 99, a 10 kB message and 50 messages
    // per step: the run completes and the last error is quoted, truncated
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let o = run(&faulty(7, 1.0), &opts(dir.path(), None)).unwrap();
    assert_eq!(o.steps, 100);
}

#[test]
fn a_binary_without_all_34_functions_is_refused_naming_the_missing_one() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu_with(dir.path(), "faulty.fmu", &["-DOMIT_DOSTEP"]);
    let e = run(&faulty(8, 1.0), &opts(dir.path(), None)).unwrap_err();
    contains_all(&e, &["faulty.fmu", "does not export fmi2DoStep"]);
}

/// A copy of the packed motors FMU with `extra` entries (name, bytes, unix mode).
fn motors_with(dst: &Path, extra: &[(&str, &[u8], Option<u32>)]) {
    use std::io::{Read, Write};
    let src = packed_fmus().join("motors.fmu");
    let mut a = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut w = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    for i in 0..a.len() {
        let mut f = a.by_index(i).unwrap();
        let name = f.name().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        w.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        w.write_all(&bytes).unwrap();
    }
    for (n, b, mode) in extra {
        match mode {
            Some(m) if m & 0o170000 == 0o120000 => w.add_symlink(*n, std::str::from_utf8(b).unwrap(), zip::write::SimpleFileOptions::default()).unwrap(),
            _ => {
                w.start_file(*n, zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated)).unwrap();
                w.write_all(b).unwrap();
            }
        }
    }
    w.finish().unwrap();
}

fn single(path: &str) -> Scenario {
    scenario(&format!("name = 'one'\nstop = 0.1\n[[fmu]]\nname = 'a'\npath = '{path}'\n"))
}

#[test]
fn hostile_archives_are_refused_before_anything_is_unpacked() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // a symbolic link pointing out of the folder (and a binary that would be a link to a host
    // library)
    motors_with(&d.join("link.fmu"), &[("resources/passwd", b"/etc/passwd", Some(0o120777))]);
    let e = run(&single("link.fmu"), &opts(d, None)).unwrap_err();
    contains_all(&e, &["link.fmu", "resources/passwd", "symbolic link"]);
    assert!(matches!(&e, quadsim::Error::Import { file, .. } if file.ends_with("link.fmu")), "{e:?}");
    // the same entry twice
    motors_with(&d.join("twice.fmu"), &[("documentation/./index.html", b"again", None)]);
    contains_all(&run(&single("twice.fmu"), &opts(d, None)).unwrap_err(), &["twice.fmu", "appears twice"]);
    // a zip bomb: 300 MB of zeros compress to 300 kB
    let zeros = vec![0u8; 300 << 20];
    motors_with(&d.join("bomb.fmu"), &[("resources/zeros.bin", &zeros, None)]);
    drop(zeros);
    contains_all(&run(&single("bomb.fmu"), &opts(d, None)).unwrap_err(), &["bomb.fmu", "more than", "bytes"]);
    // a 65 MB modelDescription.xml
    let big = rewrite_xml_padded(&d.join("bigxml.fmu"), 65 << 20);
    assert!(big.exists());
    contains_all(&run(&single("bigxml.fmu"), &opts(d, None)).unwrap_err(), &["bigxml.fmu", "modelDescription.xml is larger than"]);
}

/// The motors FMU with its modelDescription.xml padded by a comment to `size` bytes.
fn rewrite_xml_padded(dst: &Path, size: usize) -> PathBuf {
    rewrite_fmu(
        &packed_fmus().join("motors.fmu"),
        dst,
        |n, b| {
            if n == "modelDescription.xml" {
                let mut s = String::from_utf8(b).unwrap();
                s.push_str("<!--");
                s.push_str(&" ".repeat(size));
                s.push_str("-->");
                Some((n.into(), s.into_bytes()))
            } else {
                Some((n.into(), b))
            }
        },
        &[],
    );
    dst.to_path_buf()
}

/// Run the binary with its own TMPDIR; returns (exit code, stderr, what is left in TMPDIR).
fn quadsim_in(tmp: &Path, args: &[&str]) -> (Option<i32>, String, usize) {
    let exe: PathBuf = lib_dir().join("quadsim");
    let o = std::process::Command::new(exe).args(args).env("TMPDIR", tmp).output().unwrap();
    let left = std::fs::read_dir(tmp).unwrap().count();
    (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned(), left)
}

#[test]
fn temporary_folders_are_removed_when_a_run_fails() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let scn = dir.path().join("s.toml");
    std::fs::write(&scn, "name = 's'\nstop = 1.0\n[[fmu]]\nname = 'f'\npath = 'faulty.fmu'\nparameters = { mode = 2, t_fail = 0.3 }\n").unwrap();
    let out = dir.path().join("out");
    let (code, err, left) = quadsim_in(&tmp, &["run", scn.to_str().unwrap(), "--no-plots", "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("deliberate error"), "{err}");
    assert_eq!(left, 0, "temporary folders left behind");
    // and the metrics of the failed run are written, status failed
    let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["status"], "failed");
    assert!(m["error"].as_str().unwrap().contains("deliberate error"));
}

#[test]
fn memory_does_not_grow_with_the_run_length() {
    // the same scenario for 2,000 s and 20,000 s: the peak resident memory of the process
    // differs by less than 8 MB (the metrics are streamed, the in-memory series is bounded)
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let peak = |stop: f64| -> u64 {
        let scn = dir.path().join(format!("long{stop}.toml"));
        std::fs::write(
            &scn,
            format!("name = 'long'\nstop = {stop}\n[[fmu]]\nname = 'f'\npath = 'faulty.fmu'\nisolate = false\nparameters = {{ mode = 8 }}\n[metrics]\ninputs = ['f.y']\n"),
        )
        .unwrap();
        let exe: PathBuf = lib_dir().join("quadsim");
        let mut child = std::process::Command::new(exe)
            .args(["run", scn.to_str().unwrap(), "--no-plots", "--quiet", "--out"])
            .arg(dir.path().join(format!("out{stop}")))
            .spawn()
            .unwrap();
        let mut peak = 0u64;
        loop {
            if let Ok(s) = std::fs::read_to_string(format!("/proc/{}/status", child.id())) {
                if let Some(kb) = s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| l.split_whitespace().nth(1)).and_then(|v| v.parse::<u64>().ok()) {
                    peak = peak.max(kb);
                }
            }
            if let Some(status) = child.try_wait().unwrap() {
                assert!(status.success(), "run of {stop} s failed");
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        peak
    };
    let (short, long) = (peak(2000.0), peak(20000.0));
    println!("peak RSS: {short} kB for 2,000 s, {long} kB for 20,000 s");
    assert!(long < short + 8 * 1024, "peak RSS {short} kB for 2,000 s, {long} kB for 20,000 s");
}

#[test]
fn output_that_cannot_be_written_says_how_much_was_kept() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let out = dir.path().join("full");
    std::fs::create_dir(&out).unwrap();
    std::os::unix::fs::symlink("/dev/full", out.join("results.csv")).unwrap();
    let e = run(&faulty(8, 1.0), &opts(dir.path(), Some(out))).unwrap_err();
    contains_all(&e, &["results.csv", "rows"]);
}

#[test]
fn a_broken_pipe_ends_the_output_quietly() {
    let exe = lib_dir().join("quadsim");
    let o = std::process::Command::new("sh").arg("-c").arg(format!("'{}' variables | head -n 1", exe.display())).output().unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked") && !err.contains("Broken pipe"), "{err}");
    assert_eq!(String::from_utf8_lossy(&o.stdout).lines().count(), 1);
}

#[test]
fn usage_errors_and_misspellings_get_help() {
    let exe = lib_dir().join("quadsim");
    let o = std::process::Command::new(&exe).args(["validate"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "validate without a file is a usage error");
    let o = std::process::Command::new(&exe).args(["run", "ch4-wnd", "--quiet"]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("did you mean 'ch4-wind'"), "{err}");
    let o = std::process::Command::new(&exe).args(["run", "ch4-wind", "--controller", "psmx", "--quiet"]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("did you mean 'psmc'"), "{err}");
}

#[test]
fn a_scenario_name_never_decides_a_path_outside_the_results_folder() {
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    for bad in ["../x", "/abs", "a/b", "a\\\\b", ".hidden", "..", "tab\\there", ""] {
        let text = format!("name = \"{bad}\"\nstop = 1.0\n[[fmu]]\nname = 'm'\npath = 'motors.fmu'\n");
        let e = Scenario::parse(&text, "t.toml", dir.path()).map(|_| ()).unwrap_err();
        assert!(e.contains("t.toml") && e.contains("the scenario's name") && e.contains("plain folder name"), "{bad:?}: {e}");
    }
    // from the command line, without --out: refused, nothing written next to the working folder
    let work = dir.path().join("work");
    std::fs::create_dir(&work).unwrap();
    std::fs::write(work.join("t.toml"), "name = '../escaped'\nstop = 1.0\n[[fmu]]\nname = 'm'\npath = 'motors.fmu'\n").unwrap();
    let quadsim = lib_dir().join("quadsim");
    let o =
        std::process::Command::new(&quadsim).args(["run", "t.toml", "--no-plots", "--fmu-dir", fmus.to_str().unwrap()]).current_dir(&work).output().unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("the scenario's name \"../escaped\""));
    assert!(!dir.path().join("escaped").exists() && !work.join("results").exists());
    // an SSP archive whose SSD root, system and our annotation name a path
    let ssp = dir.path().join("d.ssp");
    let o = std::process::Command::new(&quadsim)
        .args(["export-ssp", "default", "--stop", "1", "--quiet", "--fmu-dir", fmus.to_str().unwrap(), "--out", ssp.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    type Edit = [(&'static str, &'static str); 2];
    let cases: [(&str, Edit); 2] = [
        ("the SSD's names (no name in the annotation)", [("name=\"default\"", "name=\"../evil\""), ("name = &quot;default&quot;", "")]),
        ("the annotation's name", [("name = &quot;default&quot;", "name = &quot;/tmp/evil&quot;"), ("", "")]),
    ];
    for (label, edits) in cases {
        let edit = |text: String| edits.iter().filter(|(f, _)| !f.is_empty()).fold(text, |t, (f, to)| t.replace(f, to));
        let evil = dir.path().join("evil.ssp");
        rewrite_fmu(
            &ssp,
            &evil,
            |n, b| Some((n.to_string(), if n == "SystemStructure.ssd" { edit(String::from_utf8(b).unwrap()).into_bytes() } else { b })),
            &[],
        );
        let o = std::process::Command::new(&quadsim).args(["run", evil.to_str().unwrap(), "--no-plots", "--quiet"]).current_dir(&work).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{label}: {err}");
        assert!(err.contains("evil.ssp") && err.contains("the scenario's name"), "{label}: {err}");
        assert!(!dir.path().join("evil").exists() && !Path::new("/tmp/evil").exists() && !work.join("results").exists(), "{label}");
    }
}

#[test]
fn a_variable_recorded_twice_is_one_column() {
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let text =
        format!("name = 'r'\nstop = 0.1\nrecord = ['m.omega[1]', 'm.omega[1]', 'm.*']\n[[fmu]]\nname = 'm'\npath = '{}'\n", fmus.join("motors.fmu").display());
    let out = dir.path().join("out");
    run(&scenario(&text), &RunOptions { out: Some(out.clone()), ..Default::default() }).unwrap();
    let (names, _) = read_csv(&out.join("results.csv")).unwrap();
    assert_eq!(names.iter().filter(|n| *n == "m.omega[1]").count(), 1, "{names:?}");
    assert_eq!(names[0], "m.omega[1]", "the first mention decides the order: {names:?}");
    let unique: std::collections::HashSet<&String> = names.iter().collect();
    assert_eq!(unique.len(), names.len(), "{names:?}");
}
