//! The master end to end, through the packed FMUs: closed loops, the stepping orders, and every
//! robustness case of the master issue (each error names the file/instance/variable/time and
//! the rows computed before a mid-run failure stay in results.csv).

use std::path::{Path, PathBuf};

use integration_tests::{faulty_fmu, lib_dir, packed_fmus, rewrite_fmu};
use quadsim::metrics::Status;
use quadsim::results::read_csv;
use quadsim::runner::{execute, Run};
use quadsim::scenario::Scenario;
use quadsim::sim::{run, RunOptions};

fn opts(out: Option<&Path>) -> RunOptions {
    RunOptions { fmu_dir: Some(packed_fmus()), out: out.map(Path::to_path_buf), ..Default::default() }
}

fn scenario(text: &str) -> Scenario {
    Scenario::parse(text, "test scenario", Path::new(".")).unwrap_or_else(|e| panic!("{e}"))
}

/// Run keeping `keep` in the series (besides the metric variables); the run must complete.
fn fly(scn: &Scenario, o: &RunOptions, keep: &[&str]) -> Run {
    let keep: Vec<String> = keep.iter().map(|s| s.to_string()).collect();
    let r = execute(scn, o, &keep).unwrap_or_else(|e| panic!("{}: {e}", scn.name));
    if let Some(e) = &r.outcome.error {
        panic!("{}: {e}", scn.name);
    }
    r
}

fn column(r: &Run, name: &str) -> Vec<f64> {
    r.series.get(name).unwrap_or_else(|| panic!("no column {name}")).to_vec()
}

/// Plant and motors with a constant hover wrench (m g of the vehicle description), plus extra
/// TOML (more inputs, connections, FMUs): the open-loop test bench of the master.
fn hover_plus(extra: &str) -> Scenario {
    let hover = vehicle::MASS * vehicle::GRAVITY;
    scenario(&integration_tests::open_loop_toml(
        "name = \"open-loop hover\"\nstop = 10.0",
        &format!("[[input]]\nto = \"motors.T\"\nsignal = {{ kind = \"constant\", value = {hover:?} }}\n{extra}"),
    ))
}

#[test]
fn hover_wrench_holds_hover() {
    let dir = tempfile::tempdir().unwrap();
    let scn = hover_plus("");
    let r = fly(&scn, &opts(Some(dir.path())), &["plant.x", "plant.y", "plant.z"]);
    assert_eq!(r.outcome.steps, 1000);
    for (name, target) in [("plant.x", 0.0), ("plant.y", 0.0), ("plant.z", 1.0)] {
        let worst = column(&r, name).iter().map(|v| (v - target).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-9, "{name} drifts by {worst} m");
    }
    let (cols, rows) = read_csv(&dir.path().join("results.csv")).unwrap();
    assert_eq!(rows.len(), 1001);
    assert_eq!(rows[1000][0], 10.0);
    let z = cols.iter().position(|c| c == "plant.z").unwrap() + 1;
    assert!((rows[1000][z] - 1.0).abs() < 1e-9);
    // time is t0 + n h on the nanosecond grid: row n holds exactly the correctly rounded n / 100
    assert!(rows.iter().enumerate().all(|(n, r)| r[0] == n as f64 / 100.0));
}

#[test]
fn the_default_loop_flies_every_controller_within_the_rotor_limits() {
    // MODEL.md erratum 18: real motors (rotor saturation on), every controller: status ok, PRMSE
    // below 20 cm, and the predictive ones never command a rotor outside [w_min, w_max]
    let scn = Scenario::load("default").unwrap();
    for c in ["pid", "ibc", "smc", "dsmc", "nmpc", "psmc", "qnmpc"] {
        let s = scn.with_controller("ctrl", c).unwrap();
        let r = fly(&s, &opts(None), &[]);
        let m = &r.metrics;
        let prmse = m.prmse_cm.unwrap();
        println!(
            "default with {c}: {} PRMSE {prmse:.2} cm, worst {:.3} m, rotor saturation {:?}",
            m.status.name(),
            m.max_position_error_m.unwrap(),
            m.rotor_saturation.as_ref().map(|s| s.count)
        );
        assert_eq!(m.status, Status::Ok, "{c}: {:?}", m.status_reason);
        assert!(prmse < 20.0, "{c}: PRMSE {prmse} cm");
        assert_eq!(m.step_time.len(), 4);
        if matches!(c, "nmpc" | "psmc" | "qnmpc") {
            assert_eq!(m.rotor_saturation.as_ref().unwrap().count, 0, "{c}: rotor commands outside the limits");
            assert_eq!(m.failed_solves, Some(0), "{c}");
        }
    }
}

#[test]
fn a_vehicle_that_cannot_fly_is_reported_lost() {
    // thrust-to-weight below 1: 4 b w_max^2 = 9.36 N against m g = 19.6 N
    let scn = Scenario::load("default").unwrap();
    let mut o = opts(None);
    o.set = vec![("plant.m".into(), quadsim::scenario::Value::Float(2.0))];
    let r = execute(&scn, &o, &[]).unwrap();
    assert_eq!(r.metrics.status, Status::Lost);
    let loss = r.metrics.loss.clone().unwrap();
    // the loss is declared when the error has stayed above 1 m for the scenario's 2 s: the
    // vehicle sinks away within the first second, so the detection falls between 2 and 3 s
    assert!(loss.time > 2.0 && loss.time < 3.0 && loss.reason.contains("position error above 1 m for 2 s"), "{loss:?}");
    // the binary exits with the lost code, and 0 with --allow-loss, writing the same metrics
    let exe: PathBuf = lib_dir().join("quadsim");
    let dir = tempfile::tempdir().unwrap();
    let status = |extra: &[&str], out: &str| {
        let o = std::process::Command::new(&exe)
            .args(["run", "default", "--quiet", "--no-plots", "--set", "plant.m=2", "--fmu-dir"])
            .arg(packed_fmus())
            .arg("--out")
            .arg(dir.path().join(out))
            .args(extra)
            .output()
            .unwrap();
        let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.path().join(out).join("metrics.json")).unwrap()).unwrap();
        (o.status.code(), m)
    };
    let (code, m) = status(&[], "a");
    assert_eq!(code, Some(i32::from(quadsim::runner::EXIT_LOST)));
    assert_eq!(m["status"], "lost");
    assert!((m["loss"]["time"].as_f64().unwrap() - loss.time).abs() < 1e-12);
    let (code, m2) = status(&["--allow-loss"], "b");
    assert_eq!(code, Some(0));
    assert_eq!(m2["status"], "lost");
    assert_eq!(m["prmse_cm"], m2["prmse_cm"]);
}

#[test]
fn gauss_seidel_acts_without_delay_and_jacobi_with_one_step() {
    // The controller's command at t_k is computed from the plant state at t_k in Gauss-Seidel
    // order and from the state at t_(k-1) in Jacobi order; the motors follow suit.
    let scn = Scenario::load("default").unwrap();
    let short = |mut s: Scenario| {
        s.stop = 2.0;
        s
    };
    let gs = fly(&short(scn.clone()), &opts(None), &[]);
    let mut jo = opts(None);
    jo.order = Some(quadsim::scenario::Order::Jacobi);
    let ja = fly(&short(scn), &jo, &[]);
    let (tg, tj) = (column(&gs, "ctrl.T"), column(&ja, "ctrl.T"));
    assert_eq!(tg.len(), tj.len());
    assert!(tg.iter().zip(&tj).any(|(a, b)| (a - b).abs() > 1e-9), "orders gave identical thrust");
}

#[test]
fn algebraic_loop_is_reported_with_its_variables() {
    let scn = scenario(
        r#"
name = "loop"
stop = 1.0
[[fmu]]
name = "m1"
path = "motors.fmu"
[[fmu]]
name = "m2"
path = "motors.fmu"
[[connection]]
from = "m1.T_real"
to = "m2.T"
[[connection]]
from = "m2.T_real"
to = "m1.T"
"#,
    );
    let e = run(&scn, &opts(None)).unwrap_err().to_string();
    assert!(e.contains("algebraic loop"), "{e}");
    assert!(e.contains("m1.T_real") && e.contains("m2.T") && e.contains("m2.T_real") && e.contains("m1.T"), "{e}");
    // Jacobi order has no loop
    let mut jo = opts(None);
    jo.order = Some(quadsim::scenario::Order::Jacobi);
    run(&scn, &jo).unwrap();
}

fn expect_error(scn: &Scenario, fmu_dir: &Path, parts: &[&str]) -> String {
    let o = RunOptions { fmu_dir: Some(fmu_dir.to_path_buf()), ..Default::default() };
    let e = run(scn, &o).expect_err("the run should fail").to_string();
    assert!(!e.contains('\n'), "not one line: {e}");
    for p in parts {
        assert!(e.contains(p), "'{p}' missing in: {e}");
    }
    e
}

fn single(path: &str) -> Scenario {
    scenario(&format!("name = 'one'\nstop = 0.1\n[[fmu]]\nname = 'a'\npath = '{path}'\n"))
}

#[test]
fn broken_archives_are_refused_with_the_file_named() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let good = packed_fmus().join("motors.fmu");
    expect_error(&single("missing.fmu"), d, &["missing.fmu", "cannot open"]);

    std::fs::write(d.join("notzip.fmu"), b"this is not a zip").unwrap();
    expect_error(&single("notzip.fmu"), d, &["notzip.fmu", "not a zip"]);

    rewrite_fmu(&good, &d.join("slip.fmu"), |n, b| Some((n.into(), b)), &[("../../evil.txt", b"x")]);
    expect_error(&single("slip.fmu"), d, &["slip.fmu", "../../evil.txt", "escapes"]);
    assert!(!d.join("../evil.txt").exists() && !d.parent().unwrap().join("../evil.txt").exists());

    rewrite_fmu(&good, &d.join("abs.fmu"), |n, b| Some((n.into(), b)), &[("/tmp/quadsim-absolute-evil.txt", b"x")]);
    expect_error(&single("abs.fmu"), d, &["abs.fmu", "escapes"]);
    assert!(!Path::new("/tmp/quadsim-absolute-evil.txt").exists());

    rewrite_fmu(&good, &d.join("nobin.fmu"), |n, b| (!n.starts_with("binaries/")).then(|| (n.into(), b)), &[]);
    expect_error(&single("nobin.fmu"), d, &["nobin.fmu", "binaries/linux64/motors.so"]);

    let edit_xml = |from: &'static str, to: &'static str| {
        move |n: &str, b: Vec<u8>| {
            if n == "modelDescription.xml" {
                let s = String::from_utf8(b).unwrap();
                assert!(s.contains(from));
                Some((n.to_string(), s.replacen(from, to, 1).into_bytes()))
            } else {
                Some((n.to_string(), b))
            }
        }
    };
    rewrite_fmu(&good, &d.join("v3.fmu"), edit_xml("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\""), &[]);
    expect_error(&single("v3.fmu"), d, &["v3.fmu", "fmiVersion", "3.0"]);

    rewrite_fmu(&good, &d.join("guid.fmu"), edit_xml("guid=\"{", "guid=\"{0"), &[]);
    expect_error(&single("guid.fmu"), d, &["guid.fmu", "instance 'a'", "fmi2Instantiate failed", "GUID"]);

    rewrite_fmu(&good, &d.join("noxml.fmu"), |n, b| (n != "modelDescription.xml").then(|| (n.into(), b)), &[]);
    expect_error(&single("noxml.fmu"), d, &["noxml.fmu", "modelDescription.xml"]);
}

#[test]
fn bad_connections_are_refused_naming_the_variables() {
    let fmus = packed_fmus();
    let with = |conn: &str| hover_plus(&format!("[[connection]]\n{conn}\n"));
    expect_error(&with("from = 'motors.bogus'\nto = 'plant.T'"), &fmus, &["motors.bogus", "no variable 'bogus'"]);
    expect_error(&with("from = 'nobody.x'\nto = 'plant.T'"), &fmus, &["nobody.x", "no instance named 'nobody'"]);
    // Boolean output into a Real input
    expect_error(&with("from = 'motors.sat[1]'\nto = 'plant.T_bias'"), &fmus, &["motors.sat[1]", "plant.T_bias", "type mismatch", "Boolean -> Real"]);
    // into an output, from an input
    expect_error(&with("from = 'motors.T_real'\nto = 'plant.z'"), &fmus, &["plant.z", "not an input"]);
    expect_error(&with("from = 'plant.T'\nto = 'plant.tau_dist_x'"), &fmus, &["plant.T", "not an output"]);
    // unit mismatch: m into N
    expect_error(&with("from = 'plant.z'\nto = 'plant.T_bias'"), &fmus, &["plant.z", "unit mismatch", "m -> N"]);
    // unknown parameter
    let s = scenario("name = 'p'\nstop = 0.1\n[[fmu]]\nname = 'plant'\npath = 'quadrotor.fmu'\nparameters = { massive = 3.0 }\n");
    expect_error(&s, &fmus, &["plant.massive", "no variable 'massive'"]);
    let s = scenario("name = 'p'\nstop = 0.1\n[[fmu]]\nname = 'plant'\npath = 'quadrotor.fmu'\nparameters = { model = 0.5 }\n");
    expect_error(&s, &fmus, &["plant.model", "Integer"]);
}

#[test]
fn an_fmu_error_mid_run_stops_with_the_time_and_keeps_the_rows() {
    let dir = tempfile::tempdir().unwrap();
    // mass_scale must be positive: a step to -1 at t = 0.5 s makes the plant fail
    let scn = hover_plus("[[input]]\nto = 'plant.mass_scale'\nsignal = { kind = 'step', value = -1.0, start = 0.5, outside = 1.0 }\n");
    let o = RunOptions { fmu_dir: Some(packed_fmus()), out: Some(dir.path().to_path_buf()), ..Default::default() };
    let e = run(&scn, &o).unwrap_err().to_string();
    // the plant refuses as soon as it computes its outputs with the bad input, at t = 0.5 s
    for p in ["quadrotor.fmu", "instance 'plant'", "fmi2GetReal returned fmi2Error", "t = 0.5", "mass_scale", "50 rows kept"] {
        assert!(e.contains(p), "'{p}' missing in: {e}");
    }
    let (_, rows) = read_csv(&dir.path().join("results.csv")).unwrap();
    assert_eq!(rows.len(), 50, "rows 0 .. 0.49 s");
    assert_eq!(rows[49][0], 0.49);
}

fn faulty_scenario(mode: i32) -> Scenario {
    scenario(&format!(
        "name = 'faulty'\nstop = 1.0\n[[fmu]]\nname = 'f'\npath = 'faulty.fmu'\nisolate = false\nparameters = {{ mode = {mode}, t_fail = 0.3 }}\n"
    ))
}

#[test]
fn nan_outputs_and_fatal_statuses_of_a_foreign_fmu() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = faulty_fmu(dir.path());
    assert!(fmu.exists());
    let out = dir.path().join("out");
    let o = |_mode: i32| RunOptions { fmu_dir: Some(dir.path().to_path_buf()), out: Some(out.clone()), ..Default::default() };
    let e = run(&faulty_scenario(0), &o(0)).unwrap_err().to_string();
    for p in ["faulty.fmu", "instance 'f'", "output 'y' is NaN", "t = 0.3"] {
        assert!(e.contains(p), "'{p}' missing in: {e}");
    }
    let (_, rows) = read_csv(&out.join("results.csv")).unwrap();
    assert_eq!(rows.len(), 30, "rows before 0.3 s are kept");
    assert!((rows[29][1] - rows[29][0]).abs() < 1e-12);

    let e = run(&faulty_scenario(1), &o(1)).unwrap_err().to_string();
    for p in ["instance 'f'", "fmi2DoStep returned fmi2Fatal", "t = 0.29", "deliberate fatal failure"] {
        assert!(e.contains(p), "'{p}' missing in: {e}");
    }
    let e = run(&faulty_scenario(2), &o(2)).unwrap_err().to_string();
    for p in ["fmi2DoStep returned fmi2Error", "deliberate error"] {
        assert!(e.contains(p), "'{p}' missing in: {e}");
    }
    // our structural validator runs on a foreign FMU too
    assert!(
        quadsim::inspect::structural_problems(&fmu, &integration_tests::hosting()).is_empty(),
        "{:?}",
        quadsim::inspect::structural_problems(&fmu, &integration_tests::hosting())
    );
}

#[test]
fn the_binary_exits_non_zero_with_a_one_line_error() {
    let exe: PathBuf = lib_dir().join("quadsim");
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(&exe)
        .args(["run", "hover", "--quiet", "--fmu-dir"])
        .arg(dir.path())
        .arg("--out")
        .arg(dir.path().join("o"))
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", exe.display()));
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("quadsim: error: ") && err.contains("quadrotor.fmu") && err.trim().lines().count() == 1, "{err}");
    // and a good run prints the summary, status first, and writes the files; --quiet prints nothing
    let good = |quiet: bool, out: &str| {
        let mut c = std::process::Command::new(&exe);
        c.args(["run", "--fmu-dir"]).arg(packed_fmus()).arg("--out").arg(dir.path().join(out));
        if quiet {
            c.arg("--quiet");
        }
        c.output().unwrap()
    };
    let out = good(false, "ok");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.starts_with("status: ok") && stdout.contains("PRMSE") && stdout.contains("ARMSE"), "{stdout}");
    let quiet = good(true, "quiet");
    assert!(quiet.status.success() && quiet.stdout.is_empty() && quiet.stderr.is_empty(), "{quiet:?}");
    for f in ["results.csv", "metrics.json", "position.svg", "attitude.svg", "inputs.svg", "trajectory_3d.svg"] {
        assert!(dir.path().join("ok").join(f).exists(), "{f}");
    }
    let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.path().join("ok/metrics.json")).unwrap()).unwrap();
    assert!(m["prmse_cm"].as_f64().unwrap() > 0.0);
    assert_eq!(m["cse"].as_array().unwrap().len(), 4);
    assert_eq!(m["step_time"].as_array().unwrap().len(), 4);
}

#[test]
fn signals_drive_inputs_at_the_right_samples() {
    // a 1 N force step on x in [1, 2) s pushes the hovering vehicle; before it nothing moves
    let scn = hover_plus("[[input]]\nto = 'plant.F_dist_x'\nsignal = { kind = 'step', value = 1.0, start = 1.0, end = 2.0 }\n");
    let r = fly(&scn, &opts(None), &["plant.x"]);
    let x = column(&r, "plant.x");
    // the force is set at t = 1.0 s (row 100) and acts over the step that follows
    assert!(x[..=100].iter().all(|&v| v == 0.0), "moved before the step acted");
    assert!(x[101] > 0.0);
    // x = F t^2 / (2 m) during the push (drag is negligible): 1 s of push gives about 1.03 m
    let m = vehicle::MASS;
    assert!((x[200] - 1.0 / (2.0 * m)).abs() < 0.01, "x(2 s) = {}", x[200]);
}

#[test]
fn the_documented_scenario_example_parses() {
    let readme = std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/SCENARIOS.md")).unwrap();
    let start = readme.find("```toml\nname = \"example\"").expect("docs/SCENARIOS.md has the scenario example");
    let body = &readme[start + 8..];
    let text = &body[..body.find("```").unwrap()];
    // with the yaw-torque table it names, in a folder of its own
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("yaw_torque.csv"), "time,tau\n0,0\n30,0.01\n").unwrap();
    let s = Scenario::parse(text, "docs/SCENARIOS.md example", dir.path()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.input.len(), 5);
    // the bases' 19 state + 4 wrench + 4 rotor-speed connections, and the example's 1 + 5 + 4
    assert_eq!(s.connections().unwrap().len(), 37);
    assert_eq!(s.input[4].signal().unwrap().parts().len(), 3);
    assert_eq!(s.extends, vec!["loop".to_string(), "rotor-speeds".to_string()]);
    assert_eq!(s.fmu.len(), 4, "plant, motors, ctrl from the bases and the example's wind");
    assert_eq!(s.loss, quadsim::scenario::LossSpec::default());
    assert_eq!(s.controller_parameters["nmpc"]["mode"], quadsim::scenario::Value::Int(1));
    // and it flies: PID through the 2.5 N push, the varying mass and inertia and the yaw torque
    let r = fly(&s, &opts(None), &[]);
    assert_eq!(r.metrics.status, Status::Ok, "{:?}", r.metrics.status_reason);
    assert!(r.metrics.prmse_cm.unwrap() < 30.0, "PRMSE {:?} cm", r.metrics.prmse_cm);
}

#[test]
fn every_thesis_scenario_runs_through_the_master_with_its_controllers() {
    // plant + motors + controller (+ wind where the scenario says), all as FMUs
    for (name, _) in quadsim::scenario::BUILTIN.iter().filter(|(n, _)| n.starts_with("ch")) {
        let scn = Scenario::load(name).unwrap();
        assert!(!scn.controllers.is_empty(), "{name} lists no controllers");
        for c in &scn.controllers {
            let mut s = scn.with_controller("ctrl", c).unwrap();
            let predictive = matches!(c.as_str(), "nmpc" | "psmc" | "qnmpc");
            if predictive {
                // a QP per step: 3 s are enough to check the wiring (the report runs them in full)
                s.stop = 3.0;
            }
            let r = fly(&s, &opts(None), &[]);
            let m = &r.metrics;
            if predictive {
                // their input set (the wrench box in the thesis' scenarios, the rotor set in the
                // obstacle scenarios) holds
                let v = m.limit_violations.as_ref().unwrap().count;
                assert_eq!(v, 0, "{name} with {c}: {v} samples outside the wrench box");
                continue;
            }
            let p = m.prmse_cm.unwrap();
            // the start-up transients dominate (the runs start up to 1.7 m away); the worst of
            // these runs is SMC on the 25 m disturbed spiral (docs/RESULTS.md)
            assert!(p < 150.0, "{name} with {c}: PRMSE {p} cm");
            assert!(column(&r, "plant.z").len() > 1000);
        }
    }
}

#[test]
fn sweep_runs_seeds_and_controllers_in_parallel_threads() {
    let mut scn = Scenario::load("default").unwrap();
    scn.stop = 3.0;
    let seeds = quadsim::sweep::parse_seeds("0..3").unwrap();
    let ctrls = vec!["pid".to_string(), "ibc".to_string()];
    let cases = quadsim::sweep::cases(&ctrls, &[], &seeds).unwrap();
    let runs = quadsim::sweep::sweep(&scn, &opts(None), &cases, "ctrl", 2).unwrap();
    assert_eq!(runs.len(), 6);
    let p = |c: &str, s: u64| runs.iter().find(|r| r.controller() == Some(c) && r.seed() == s).unwrap().result.as_ref().unwrap().prmse_cm.unwrap();
    // the seed reaches the wind FMU's `seed` parameter: different gusts, different errors
    assert_ne!(p("pid", 0), p("pid", 1));
    assert_ne!(p("pid", 0), p("ibc", 0));
    // a run equals the same run done alone
    let alone = {
        let mut o = opts(None);
        o.seed = Some(1);
        let s = scn.with_controller("ctrl", "ibc").unwrap();
        fly(&s, &o, &[]).metrics.prmse_cm.unwrap()
    };
    assert_eq!(alone, p("ibc", 1));
    let table = quadsim::sweep::table("default", &runs);
    assert_eq!(table.lines().count(), 7);
    assert!(table.lines().skip(1).all(|l| l.split(',').nth(3) == Some("ok")), "{table}");
    // a grid adds a column per parameter and multiplies the runs; the value reaches the FMU
    let grid = vec![quadsim::sweep::parse_grid("wind.W20=0,10").unwrap()];
    let cases = quadsim::sweep::cases(&[], &grid, &[1]).unwrap();
    let runs = quadsim::sweep::sweep(&scn, &opts(None), &cases, "ctrl", 2).unwrap();
    let table = quadsim::sweep::table("default", &runs);
    assert!(table.starts_with("scenario,controller,seed,wind.W20,status,"), "{table}");
    let prmse = |i: usize| runs[i].result.as_ref().unwrap().prmse_cm.unwrap();
    assert_ne!(prmse(1), prmse(0), "the grid's W20 reached the wind");
    // a grid point is the run with that --set
    let mut o = opts(None);
    o.seed = Some(1);
    o.set.push(("wind.W20".into(), quadsim::scenario::Value::Int(10)));
    assert_eq!(fly(&scn, &o, &[]).metrics.prmse_cm.unwrap(), prmse(1));
    assert!(table.lines().nth(2).unwrap().starts_with("default,,1,10,ok,"), "{table}");
}

#[test]
fn our_fmus_pass_our_validator() {
    for e in bundle::catalog::all() {
        let path = packed_fmus().join(format!("{}.fmu", e.identifier));
        let problems = quadsim::inspect::structural_problems(&path, &integration_tests::hosting());
        assert!(problems.is_empty(), "{}: {problems:?}", e.identifier);
        let f = quadsim::import::FmuFile::open(&path).unwrap();
        let text = quadsim::inspect::info_text(&f.info);
        assert!(text.contains(&f.info.guid) && text.lines().count() > f.info.variables.len());
    }
    // and the validator finds problems: a missing unit definition
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.fmu");
    rewrite_fmu(
        &packed_fmus().join("motors.fmu"),
        &bad,
        |n, b| {
            if n == "modelDescription.xml" {
                let s = String::from_utf8(b).unwrap().replacen("<Unit name=\"rad/s\">", "<Unit name=\"rad/sec\">", 1);
                Some((n.into(), s.into_bytes()))
            } else {
                Some((n.into(), b))
            }
        },
        &[],
    );
    let problems = quadsim::inspect::structural_problems(&bad, &integration_tests::hosting());
    assert!(problems.iter().any(|p| p.contains("unit 'rad/s'")), "{problems:?}");
}

#[test]
fn the_committed_results_document_is_current() {
    // rerun a subset of `quadsim report`'s runs and compare with the committed metrics and the
    // committed docs/RESULTS.md (every run is deterministic; regenerate with `quadsim report`)
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let doc = std::fs::read_to_string(root.join("docs/RESULTS.md")).expect("docs/RESULTS.md is committed");
    // one run per actuator setting of the chapter-4 table: ideal, rotor-saturated, rotor set
    type Case = (&'static str, &'static str, &'static str, Vec<(String, quadsim::scenario::Value)>);
    let cases: [Case; 3] = [
        ("ch4-nominal", "dsmc", "", vec![]),
        ("ch4-wind", "pid", "-saturated", vec![("motors.ideal".into(), quadsim::scenario::Value::Bool(false))]),
        (
            "ch4-mismatch",
            "psmc",
            "-rotor-set",
            vec![("motors.ideal".into(), quadsim::scenario::Value::Bool(false)), ("ctrl.input_set".into(), quadsim::scenario::Value::Int(1))],
        ),
    ];
    for (scenario, controller, variant, set) in cases {
        let scn = Scenario::load(scenario).unwrap().with_controller("ctrl", controller).unwrap();
        let mut o = opts(None);
        o.set = set;
        let m = execute(&scn, &o, &[]).unwrap().metrics;
        let path = root.join(format!("docs/results/{scenario}-{controller}{variant}/metrics.json"));
        let committed: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))).unwrap();
        for (name, now) in [("prmse_cm", m.prmse_cm.unwrap()), ("armse_deg", m.armse_deg.unwrap())] {
            let then = committed[name].as_f64().unwrap_or_else(|| panic!("{}: no {name}", path.display()));
            assert!(
                (now - then).abs() <= 1e-9 * then.abs().max(1.0),
                "{scenario} with {controller}: {name} is {now} now, {then} in {} (rerun quadsim report)",
                path.display()
            );
        }
        assert_eq!(committed["status"].as_str(), Some(m.status.name()), "{}", path.display());
        let cell = format!("{:.2} cm, {:.2}°", m.prmse_cm.unwrap(), m.armse_deg.unwrap());
        assert!(doc.contains(&cell), "docs/RESULTS.md lacks '{cell}' for {scenario} {controller}{variant} (rerun quadsim report)");
        assert_eq!(committed["verdict"].as_str(), m.verdict.map(|v| v.name()), "{}", path.display());
    }
    // the statements the document owes its reader (computed by the report from its runs)
    for statement in [
        "the thesis' formulation misses eps by 0.2 mm, and the back-off is ours",
        "zero error and zero torque are the trivial fixed point of the closed loop",
        "The NMPC is the worst of the three, as in the thesis, but it is not lost",
        "**degraded** (PRMSE 100.81 cm > 30 cm",
        "## With realistic sensing",
        "### ch4-sensed",
    ] {
        assert!(doc.contains(statement), "docs/RESULTS.md lacks: {statement}");
    }
    assert!(!doc.contains("| spiral | SMC | tracks"), "a run a metre off its reference is called tracking");
}

#[test]
fn the_build_needs_no_libclang() {
    // the import is our own (libloading + fmi2-sys): nothing in the lock file runs bindgen
    let lock = std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../Cargo.lock")).unwrap();
    for banned in ["bindgen", "clang-sys", "fmi-sys", "fmi"] {
        assert!(!lock.contains(&format!("name = \"{banned}\"\n")), "Cargo.lock has the package {banned}");
    }
    assert!(lock.contains("name = \"libloading\"\n"));
}

#[test]
fn both_qp_solvers_fly_the_predictive_scenarios_alike() {
    // our Riccati interior-point method (qp_solver = 0, the default) against Clarabel (1) on
    // the scenarios where the predictive controllers track (20 s each; the report has the
    // rest, and the README the comparison over all of them): the same status and failed
    // solves, PRMSE, ARMSE and the obstacle clearance within 0.5%
    let cases = [
        ("default", "nmpc"),
        ("default", "psmc"),
        ("default", "qnmpc"),
        ("ch3-nominal", "nmpc"),
        ("ch3-compare-line", "nmpc"),
        ("ch4-nominal", "nmpc"),
        ("ch4-nominal", "psmc"),
        ("ch4-wind", "nmpc"),
        ("ch4-wind", "psmc"),
        ("ch4-qnmpc-nominal", "qnmpc"),
        ("recovery", "nmpc"),
    ];
    let run = |scenario: &str, controller: &str, solver: i64| {
        let mut scn = Scenario::load(scenario).unwrap().with_controller("ctrl", controller).unwrap();
        scn.stop = scn.stop.min(20.0);
        let mut o = opts(None);
        o.set = vec![("ctrl.qp_solver".into(), quadsim::scenario::Value::Int(solver))];
        fly(&scn, &o, &[]).metrics
    };
    let results: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = cases.iter().map(|&(sc, c)| s.spawn(move || (sc, c, run(sc, c, 0), run(sc, c, 1)))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (sc, c, ours, clarabel) in results {
        let rel = |a: Option<f64>, b: Option<f64>| (a.unwrap() - b.unwrap()).abs() / b.unwrap().abs().max(1e-9);
        let clearance = |m: &quadsim::metrics::Metrics| m.clearance.as_ref().map(|c| c.min_m);
        println!(
            "{sc} with {c}: PRMSE {:.4} / {:.4} cm, ARMSE {:.4} / {:.4} deg, clearance {:?} / {:?}",
            ours.prmse_cm.unwrap(),
            clarabel.prmse_cm.unwrap(),
            ours.armse_deg.unwrap(),
            clarabel.armse_deg.unwrap(),
            clearance(&ours),
            clearance(&clarabel)
        );
        assert_eq!(ours.status, clarabel.status, "{sc} with {c}");
        assert_eq!((ours.failed_solves, clarabel.failed_solves), (Some(0), Some(0)), "{sc} with {c}");
        assert!(rel(ours.prmse_cm, clarabel.prmse_cm) < 5e-3, "{sc} with {c}: PRMSE");
        assert!(rel(ours.armse_deg, clarabel.armse_deg) < 5e-3, "{sc} with {c}: ARMSE");
        if let (Some(a), Some(b)) = (clearance(&ours), clearance(&clarabel)) {
            assert!((a - b).abs() < 5e-3 * b, "{sc} with {c}: clearance {a} / {b}");
        }
    }
}

#[test]
fn the_qps_of_every_predictive_scenario_equal_clarabel() {
    // every built-in scenario with a predictive controller, whole, every 10th QP cross-checked
    // against Clarabel in the FMU (qp_check_every, fmu-controllers' nmpc::check): the statuses
    // agree and the whole plans are within 1e-6 (relative) at tight tolerances, or our plan
    // is within 1e-6 of the QP's solution verified as the KKT point of an active set
    // ("overruled": Clarabel was off). Before a vehicle is lost there is no disagreement; after
    // the loss (tilt past 90 degrees, the Euler model's singularity) the QPs are out of scope
    // and their disagreements are only reported. One solve per control step: the checks
    // count every 10th step exactly.
    let cases = [
        ("default", "nmpc"),
        ("default", "psmc"),
        ("default", "qnmpc"),
        ("ch3-nominal", "nmpc"),
        ("ch3-robust-line", "nmpc"),
        ("ch3-robust-helix", "nmpc"),
        ("ch3-robust-spiral", "nmpc"),
        ("ch3-robust-line-inside", "nmpc"),
        ("ch3-compare-line", "nmpc"),
        ("ch3-compare-line-on-reference", "nmpc"),
        ("ch4-nominal", "nmpc"),
        ("ch4-nominal", "psmc"),
        ("ch4-wind", "nmpc"),
        ("ch4-wind", "psmc"),
        ("ch4-mismatch", "nmpc"),
        ("ch4-mismatch", "psmc"),
        ("ch4-qnmpc", "qnmpc"),
        ("ch4-qnmpc-nominal", "qnmpc"),
        ("recovery", "nmpc"),
        ("recovery", "qnmpc"),
    ];
    let names = ["ctrl.qp_checks", "ctrl.qp_check_disagreements", "ctrl.qp_check_overruled", "ctrl.qp_check_largest"];
    let run = |scenario: &str, controller: &str| {
        let scn = Scenario::load(scenario).unwrap().with_controller("ctrl", controller).unwrap();
        let mut o = opts(None);
        o.set = vec![("ctrl.qp_check_every".into(), quadsim::scenario::Value::Int(10))];
        let r = fly(&scn, &o, &names);
        // a solve at every communication point, the last (the outputs at the stop time) too
        let solves = r.series.time.len();
        let loss = r.metrics.loss.as_ref().map(|l| l.time);
        let at = |name: &str, t: f64| {
            let k = r.series.time.iter().rposition(|&s| s <= t).unwrap();
            column(&r, name)[k]
        };
        let end = *r.series.time.last().unwrap();
        let [checks, disagreements, overruled, largest] = names.map(|n| at(n, end));
        (solves, loss, checks, disagreements, loss.map(|t| at("ctrl.qp_check_disagreements", t)).unwrap_or(disagreements), overruled, largest)
    };
    let mut results = Vec::new();
    // two threads, each half of the cases (this machine has two cores)
    let (a, b) = cases.split_at(cases.len() / 2);
    std::thread::scope(|s| {
        let h: Vec<_> = [a, b].map(|half| s.spawn(move || half.iter().map(|&(sc, c)| (sc, c, run(sc, c))).collect::<Vec<_>>())).into_iter().collect();
        for h in h {
            results.extend(h.join().unwrap());
        }
    });
    let mut total = (0.0, 0.0);
    for (sc, c, (solves, loss, checks, disagreements, before_loss, overruled, largest)) in results {
        println!(
            "{sc} with {c}: {checks} QPs checked, {before_loss} disagreements before the loss ({disagreements} in all; lost at {loss:?}), {overruled} overruled, largest difference to Clarabel {largest:.1e}"
        );
        assert_eq!(checks, solves.div_ceil(10) as f64, "{sc} with {c}: {checks} checks for {solves} communication points (more than one solve at some?)");
        assert_eq!(before_loss, 0.0, "{sc} with {c}: {before_loss} QPs disagree with Clarabel before the loss (at {loss:?})");
        total = (total.0 + checks, total.1 + overruled);
    }
    println!("{} QPs checked, {} overruled", total.0, total.1);
}

#[test]
fn both_qp_solvers_fly_every_predictive_run_of_the_report_alike() {
    // every run of the report with a predictive controller (39: each scenario and variant),
    // whole, with our solver and with Clarabel, both at qp_tol = 1e-9: the same status and loss
    // time; where the vehicle tracks, no failed solve with either, PRMSE, ARMSE and the
    // obstacle clearance within 0.5% (or 0.01 cm, 0.01 deg, 0.1 mm where a run starts on its
    // reference), the same wrench-box violations, and where the QP has the rotor set no rotor
    // command outside it with either. At the FMUs' default 1e-6 the statuses, loss times and
    // failed solves agree too, but the runs most sensitive to where a QP stops inside its
    // tolerance differ by more (measured: the recoveries from 120 and 150 degrees by up to
    // 5.6% in PRMSE, ch4-mismatch NMPC by 10% in ARMSE while its rotors saturate under the
    // bias): a property of the tolerance, not of either solver (at 1e-9 the largest
    // difference is 0.48%).
    // (the no-back-off variants of the quaternion NMPC differ from their base runs by one
    // parameter of the obstacle rows and are left out)
    let cases: Vec<_> = quadsim::report::campaign::Campaign::load()
        .unwrap()
        .cases()
        .unwrap()
        .into_iter()
        .filter(|c| ["nmpc", "psmc", "qnmpc"].contains(&c.controller.as_str()) && c.variant != "no-backoff")
        .collect();
    assert!(cases.len() >= 39, "{} predictive runs in the campaign", cases.len());
    let run = |case: &quadsim::report::campaign::Case, solver: i64| {
        let scn = Scenario::load(&case.scenario).unwrap().with_controller("ctrl", &case.controller).unwrap();
        let mut o = opts(None);
        o.set = case.set.clone();
        o.set.push(("ctrl.qp_solver".into(), quadsim::scenario::Value::Int(solver)));
        o.set.push(("ctrl.qp_tol".into(), quadsim::scenario::Value::Float(1e-9)));
        execute(&scn, &o, &[]).unwrap_or_else(|e| panic!("{}: {e}", case.dir_name())).metrics
    };
    // every (run, solver) is a task for two workers, the costliest first (Clarabel's, the
    // longest runs, the quaternion NMPC's larger QPs), so that neither waits for the other
    let cost = |c: &quadsim::report::campaign::Case, solver: i64| {
        let s = Scenario::load(&c.scenario).unwrap();
        (s.stop - s.start) * if c.controller == "qnmpc" { 3.0 } else { 1.0 } * if solver == 1 { 20.0 } else { 1.0 }
    };
    let mut tasks: Vec<(usize, i64)> = (0..cases.len()).flat_map(|i| [(i, 0), (i, 1)]).collect();
    tasks.sort_by(|x, y| cost(&cases[y.0], y.1).total_cmp(&cost(&cases[x.0], x.1)));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::Mutex::new(std::collections::HashMap::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(&(i, solver)) = tasks.get(k) else { break };
                let m = run(&cases[i], solver);
                done.lock().unwrap().insert((i, solver), m);
            });
        }
    });
    let mut done = done.into_inner().unwrap();
    let results: Vec<_> = (0..cases.len()).map(|i| (cases[i].clone(), done.remove(&(i, 0)).unwrap(), done.remove(&(i, 1)).unwrap())).collect();
    let mut worst = (0.0f64, String::new());
    for (case, ours, clarabel) in results {
        let name = case.dir_name();
        let loss = |m: &quadsim::metrics::Metrics| m.loss.as_ref().map(|l| l.time);
        let box_violations = |m: &quadsim::metrics::Metrics| m.limit_violations.as_ref().map(|v| v.count);
        let saturated = |m: &quadsim::metrics::Metrics| m.rotor_saturation.as_ref().map_or(0, |s| s.count);
        println!(
            "{name}: {} / {}, lost at {:?} / {:?}, failed solves {:?} / {:?}, PRMSE {:.4} / {:.4} cm, ARMSE {:.4} / {:.4} deg, clearance {:?} / {:?}, saturated rotor samples {} / {}",
            ours.status.name(),
            clarabel.status.name(),
            loss(&ours),
            loss(&clarabel),
            ours.failed_solves,
            clarabel.failed_solves,
            ours.prmse_cm.unwrap_or(f64::NAN),
            clarabel.prmse_cm.unwrap_or(f64::NAN),
            ours.armse_deg.unwrap_or(f64::NAN),
            clarabel.armse_deg.unwrap_or(f64::NAN),
            ours.clearance.as_ref().map(|c| c.min_m),
            clarabel.clearance.as_ref().map(|c| c.min_m),
            saturated(&ours),
            saturated(&clarabel),
        );
        assert_eq!(ours.status, clarabel.status, "{name}");
        match (loss(&ours), loss(&clarabel)) {
            (Some(a), Some(b)) => assert!((a - b).abs() <= 0.05, "{name}: lost at {a} / {b} s"),
            (a, b) => assert_eq!(a, b, "{name}"),
        }
        if ours.loss.is_some() {
            continue;
        }
        assert_eq!((ours.failed_solves, clarabel.failed_solves), (Some(0), Some(0)), "{name}");
        assert_eq!(box_violations(&ours), box_violations(&clarabel), "{name}: wrench-box violations");
        let rotor_set_in_the_qp = case.controller == "qnmpc"
            || case.scenario == "recovery"
            || case.set.iter().any(|(k, v)| k == "ctrl.input_set" && *v == quadsim::scenario::Value::Int(1));
        if rotor_set_in_the_qp {
            assert_eq!((saturated(&ours), saturated(&clarabel)), (0, 0), "{name}: rotor commands outside the rotor set");
        }
        let figures = [
            ("PRMSE", ours.prmse_cm, clarabel.prmse_cm, 0.01),
            ("ARMSE", ours.armse_deg, clarabel.armse_deg, 0.01),
            ("clearance", ours.clearance.as_ref().map(|c| c.min_m), clarabel.clearance.as_ref().map(|c| c.min_m), 1e-4),
        ];
        for (what, a, b, floor) in figures {
            let (Some(a), Some(b)) = (a, b) else {
                assert_eq!(a.is_some(), b.is_some(), "{name}: {what}");
                continue;
            };
            let rel = (a - b).abs() / b.abs().max(floor);
            if rel > worst.0 {
                worst = (rel, format!("{name} {what}"));
            }
            assert!(rel <= 5e-3, "{name}: {what} {a} / {b} ({:.2}%)", 100.0 * rel);
        }
    }
    println!("largest relative difference where the vehicle tracks: {:.3}% ({})", 100.0 * worst.0, worst.1);
}

#[test]
fn bench_mpc_takes_each_steps_fastest_run_over_rounds_and_keeps_every_runs_p99() {
    // two short rows (ch3-nominal, 0.5 s: the transient's heavy QPs among them), both QP
    // solvers, three rounds: each row is the fastest of its three runs per step, so its
    // percentiles are at most every run's own; the runs' own p99s are kept, in order
    use quadsim::bench_mpc::{run_cases, Case, SOLVERS};
    let mut scn = Scenario::load("ch3-nominal").unwrap();
    scn.stop = 0.5;
    let cases: Vec<Case> = SOLVERS.iter().map(|&solver| Case { scn: scn.clone(), controller: "nmpc", mode: 0, solver, set: vec![] }).collect();
    let rows = run_cases(&cases, Some(&packed_fmus()), 3).unwrap();
    assert_eq!(rows.len(), 2);
    for (r, solver) in rows.iter().zip(SOLVERS) {
        println!("{} {}: median {:.3} p99 {:.3} ms, each run {:?}", r.controller, r.qp_solver, r.median_ms, r.p99_ms, r.p99_each_run_ms);
        assert_eq!((r.qp_solver, r.mode, r.repeats), (solver.1, "RTI", 3));
        assert_eq!(r.p99_each_run_ms.len(), 3);
        assert!(r.median_ms > 0.0 && r.median_ms <= r.p95_ms && r.p95_ms <= r.p99_ms && r.p99_ms <= r.max_ms, "{r:?}");
        // the fastest of the runs per step is below each run step by step, so its p99 is too
        let fastest_run = r.p99_each_run_ms.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(r.p99_ms <= fastest_run, "{r:?}");
        assert_eq!(r.failures, 0.0);
        assert!(r.qp_iterations >= 1.0 && r.prmse_cm.is_finite(), "{r:?}");
    }
    // the same closed loop with either solver
    assert!((rows[0].prmse_cm - rows[1].prmse_cm).abs() < 5e-3 * rows[1].prmse_cm);
}
