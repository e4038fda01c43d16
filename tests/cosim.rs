//! The generic master alone (`cosim`, no quadrotor code): a third-party-style FMU (the C
//! fixture in `fixtures/`) through a generic scenario.

use std::path::Path;

use cosim::scenario::Scenario;
use cosim::sim::{run, Plan, RunOptions};
use integration_tests::faulty_fmu;

fn scenario(mode: i32, extra: &str) -> Result<Scenario, String> {
    let text = format!("name = 'third-party'\nstop = 1.0\n{extra}\n[[fmu]]\nname = 'f'\npath = 'faulty.fmu'\nisolate = false\nparameters = {{ mode = {mode}, t_fail = 0.3 }}\n");
    Scenario::parse(&text, "generic", Path::new("."), &[])
}

#[test]
fn a_generic_scenario_runs_a_third_party_fmu() {
    let dir = tempfile::tempdir().unwrap();
    faulty_fmu(dir.path());
    let o = RunOptions { fmu_dir: Some(dir.path().to_path_buf()), out: Some(dir.path().join("out")), ..Default::default() };
    // mode 8: a well-behaved FMU; every step completes and is recorded
    let plan = Plan::compile(&scenario(8, "").unwrap(), &o, &[]).unwrap();
    let out = plan.run(&o, &mut |_, _| {}).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    assert_eq!((out.steps, out.rows), (100, 101));
    assert!(dir.path().join("out/results.csv").is_file() && dir.path().join("out/columns.json").is_file());
    // a failing step is a typed error naming the instance, the call and the time, with the rows kept
    let e = run(&scenario(2, "").unwrap(), &o).unwrap_err();
    match &e {
        cosim::Error::Kept { error, rows, .. } => {
            // rows at 0 .. 0.29 s; the step from 0.29 s to t_fail = 0.3 s fails
            assert_eq!(*rows, 30);
            assert!(
                matches!(&**error, cosim::Error::Call { instance, call, time: Some(t), detail, .. } if instance == "f" && call == "fmi2DoStep" && (t - 0.29).abs() < 1e-9 && detail.contains("deliberate error")),
                "{error:?}"
            );
        }
        other => panic!("expected the kept rows and the failing call, got {other:?}"),
    }
    assert_eq!(e.instance(), Some("f"));
    // the generic parser knows no study keys
    let e = scenario(8, "[metrics]\nposition = ['f.y', 'f.y', 'f.y']").unwrap_err();
    assert!(e.contains("unknown key 'metrics'"), "{e}");
}
