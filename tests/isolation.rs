//! FMUs in a process of their own: a third-party FMU that segfaults, aborts, exits or hangs
//! ends the run with an error naming the instance, the file, the call and the cause, and the
//! rows before it, `metrics.json` with status `failed` and no temporary file are left; the
//! bundle's loop isolated equals the loop in process bit for bit.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use integration_tests::{faulty_fmu, faulty_fmu_with, lib_dir, packed_fmus};

fn quadsim() -> PathBuf {
    lib_dir().join("quadsim")
}

/// A scenario of the faulty FMU in `mode` from t = 0.3 s, 1 s long, a 2 s call timeout.
fn scenario(dir: &Path, file: &str, mode: i32) -> PathBuf {
    let path = dir.join(format!("{file}-{mode}.toml"));
    let text =
        format!("name = 'faulty'\nstop = 1.0\ncall_timeout = 2.0\n[[fmu]]\nname = 'f'\npath = '{file}'\nparameters = {{ mode = {mode}, t_fail = 0.3 }}\n");
    std::fs::write(&path, text).unwrap();
    path
}

/// What the temporary folders hold that a run of the master (or its hosts) left.
fn leftovers(tmp: &Path) -> Vec<String> {
    let mut found: Vec<String> =
        std::fs::read_dir(tmp).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).filter(|n| n.starts_with("cosim-")).collect();
    found.sort();
    found
}

struct Ended {
    code: Option<i32>,
    stderr: String,
    seconds: f64,
    out: PathBuf,
    pid: u32,
}

fn run(scn: &Path, out: &Path, tmp: &Path) -> Ended {
    let t0 = Instant::now();
    let child = Command::new(quadsim())
        .args(["run", scn.to_str().unwrap(), "--no-plots", "--quiet", "--out", out.to_str().unwrap()])
        .env("TMPDIR", tmp)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id();
    let o = child.wait_with_output().unwrap();
    Ended { code: o.status.code(), stderr: String::from_utf8_lossy(&o.stderr).into_owned(), seconds: t0.elapsed().as_secs_f64(), out: out.to_path_buf(), pid }
}

fn rows(out: &Path) -> Vec<f64> {
    let (_, rows) = quadsim::results::read_csv(&out.join("results.csv")).unwrap();
    rows.iter().map(|r| r[0]).collect()
}

fn metrics(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap()
}

#[test]
fn a_crashing_or_hanging_fmu_ends_the_run_with_its_cause_and_keeps_what_was_done() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    // (mode, the cause the error names)
    let cases = [
        (9, "killed by signal 11 (SIGSEGV: segmentation fault)"),
        (10, "killed by signal 6 (SIGABRT: abort)"),
        (11, "the FMU's process exited with code 3"),
        (12, "no answer within 2 s (call_timeout): the FMU's process was stopped"),
    ];
    for (mode, cause) in cases {
        let tmp = tempfile::tempdir().unwrap();
        let e = run(&scenario(dir.path(), "faulty.fmu", mode), &dir.path().join(format!("out{mode}")), tmp.path());
        let first = e.stderr.lines().next().unwrap_or("");
        assert_eq!(e.code, Some(1), "mode {mode}: {}", e.stderr);
        for part in ["faulty.fmu", "instance 'f'", "fmi2DoStep", "at t = 0.29 s", cause] {
            assert!(first.contains(part), "mode {mode}: '{part}' missing in: {first}");
        }
        // the step from 0.29 s failed: the rows at 0, 0.01, ..., 0.29 s are kept
        let t = rows(&e.out);
        assert_eq!(t.len(), 30, "mode {mode}: {t:?}");
        assert!((t[29] - 0.29).abs() < 1e-12);
        let m = metrics(&e.out);
        assert_eq!((m["status"].as_str(), m["verdict"].as_str()), (Some("failed"), Some("failed")), "mode {mode}: {m}");
        assert!(m["status_reason"].as_str().unwrap().contains(cause), "{m}");
        // a hang costs the timeout and a little more, never the rest of the run
        assert!(e.seconds < if mode == 12 { 2.0 + 5.0 } else { 5.0 }, "mode {mode}: {} s", e.seconds);
        assert_eq!(leftovers(tmp.path()), Vec::<String>::new(), "mode {mode}");
        let shm = Path::new("/dev/shm");
        if shm.is_dir() {
            let prefix = format!("cosim-channel-{}-", e.pid);
            assert!(leftovers(shm).iter().all(|n| !n.starts_with(&prefix)), "mode {mode}: a channel file is left in /dev/shm");
        }
    }
}

#[test]
fn a_segfault_in_fmi2instantiate_is_named_and_the_run_is_recorded_as_failed() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu_with(dir.path(), "crash.fmu", &["-DCRASH_INSTANTIATE"]);
    let tmp = tempfile::tempdir().unwrap();
    let e = run(&scenario(dir.path(), "crash.fmu", 8), &dir.path().join("out"), tmp.path());
    let first = e.stderr.lines().next().unwrap_or("");
    assert_eq!(e.code, Some(1), "{}", e.stderr);
    for part in ["crash.fmu", "instance 'f'", "fmi2Instantiate", "killed by signal 11 (SIGSEGV"] {
        assert!(first.contains(part), "'{part}' missing in: {first}");
    }
    assert_eq!(rows(&e.out).len(), 0);
    assert_eq!(metrics(&e.out)["status"], "failed");
    assert_eq!(leftovers(tmp.path()), Vec::<String>::new());
    // `quadsim validate` instantiates it in a host too: the crash is a problem it reports
    let o = Command::new(quadsim()).args(["validate", dir.path().join("crash.fmu").to_str().unwrap()]).env("TMPDIR", tmp.path()).output().unwrap();
    let said = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "validate: {o:?}");
    assert!(said.contains("fmi2Instantiate") && said.contains("killed by signal 11"), "{said}");
    assert_eq!(leftovers(tmp.path()), Vec::<String>::new());
}

#[test]
fn the_default_loop_with_every_fmu_isolated_equals_the_loop_in_process_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let fmus = packed_fmus();
    let csv = |isolate: bool| {
        let out = dir.path().join(if isolate { "isolated" } else { "here" });
        let mut args = vec!["run", "default", "--stop", "3", "--no-plots", "--quiet", "--fmu-dir", fmus.to_str().unwrap(), "--out", out.to_str().unwrap()];
        if isolate {
            args.push("--isolate");
        }
        let o = Command::new(quadsim()).args(&args).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out.join("results.csv")).unwrap()
    };
    let (here, isolated) = (csv(false), csv(true));
    assert!(here.len() > 10_000);
    assert!(here == isolated, "the isolated run's results.csv differs");
}

#[test]
fn bad_statuses_of_an_isolated_fmu_read_as_in_process() {
    // the cases of tests/hostile.rs through a host: the same one-line errors
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let cases = [
        (1, vec!["fmi2DoStep returned fmi2Fatal", "deliberate fatal failure"]),
        (2, vec!["fmi2DoStep returned fmi2Error", "deliberate error"]),
        (3, vec!["fmi2DoStep returned fmi2Status(42)"]),
        (4, vec!["fmi2DoStep returned fmi2Pending", "asynchronous"]),
        (6, vec!["fmi2Discard", "without asking to terminate"]),
    ];
    for (mode, parts) in cases {
        let tmp = tempfile::tempdir().unwrap();
        let e = run(&scenario(dir.path(), "faulty.fmu", mode), &dir.path().join(format!("out{mode}")), tmp.path());
        let first = e.stderr.lines().find(|l| l.starts_with("quadsim: error:")).unwrap_or("");
        assert_eq!(e.code, Some(1), "mode {mode}: {}", e.stderr);
        for p in parts.iter().chain(&["instance 'f'", "at t = 0.29 s"]) {
            assert!(first.contains(p), "mode {mode}: '{p}' missing in: {first}");
        }
        assert_eq!(rows(&e.out).len(), 30, "mode {mode}");
    }
    // an FMU that asks to end the run (fmi2Discard + terminated) ends it gracefully
    let e = run(&scenario(dir.path(), "faulty.fmu", 5), &dir.path().join("out5"), tempfile::tempdir().unwrap().path());
    assert_eq!(e.code, Some(0), "{}", e.stderr);
    // the logger abused at every step: the run completes, its messages rate-limited
    let e = run(&scenario(dir.path(), "faulty.fmu", 7), &dir.path().join("out7"), tempfile::tempdir().unwrap().path());
    assert_eq!(e.code, Some(0), "{}", e.stderr);
    assert_eq!(rows(&e.out).len(), 101);
}

#[test]
fn an_fmu_built_here_runs_in_process_unless_its_instance_asks_otherwise() {
    // the faulty FMU is third-party: isolated by default, so its segfault is survived; with
    // `isolate = false` the master would die with it, which is why that is the user's choice
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let scn =
        quadsim::scenario::Scenario::parse("name = 'x'\nstop = 0.5\n[[fmu]]\nname = 'f'\npath = 'faulty.fmu'\nparameters = { mode = 8 }\n", "test", dir.path())
            .unwrap();
    let opts = quadsim::sim::RunOptions { hosting: integration_tests::hosting(), ..Default::default() };
    let plan = quadsim::sim::Plan::compile(&scn, &opts, &[]).unwrap();
    assert_eq!(plan.fmus().len(), 1);
    assert!(plan.isolated("f"), "a third-party FMU runs isolated by default");
    let mut own = scn.clone();
    own.fmu[0].isolate = Some(false);
    assert!(!quadsim::sim::Plan::compile(&own, &opts, &[]).unwrap().isolated("f"));
    // the bundle's motors: in process, unless asked
    let fmus = packed_fmus();
    let motors = quadsim::scenario::Scenario::parse(
        &format!("name = 'm'\nstop = 0.1\n[[fmu]]\nname = 'm'\npath = '{}'\n", fmus.join("motors.fmu").display()),
        "test",
        dir.path(),
    )
    .unwrap();
    assert!(!quadsim::sim::Plan::compile(&motors, &opts, &[]).unwrap().isolated("m"));
    let mut asked = motors.clone();
    asked.fmu[0].isolate = Some(true);
    assert!(quadsim::sim::Plan::compile(&asked, &opts, &[]).unwrap().isolated("m"));
    // isolating with no host program named is an error, not a guess
    let none = quadsim::sim::Plan::compile(&scn, &quadsim::sim::RunOptions::default(), &[]).err().expect("no host");
    assert!(none.to_string().contains("named no FMU host"), "{none}");
}
