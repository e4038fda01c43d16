//! The sensors FMU in the default loop, read from its outputs as a user would: the pose
//! sensor's noise and latency, the IMU's gyroscope against the plant's rates, the
//! IMU's increments against the plant's kinematics, and perfect sensors at `noise_scale = 0`.

use std::path::Path;

use integration_tests::packed_fmus;
use quadsim::results::read_csv;
use quadsim::scenario::Scenario;
use quadsim::sim::{run, RunOptions};
use sensing::strapdown::{Increment, Kinematics};

/// The default loop for `stop` s with a sensors instance on the plant's state.
fn sensed(sensors: &str, stop: f64) -> Scenario {
    let text = format!(
        "name = 'sensed'\nextends = ['default']\nstop = {stop}\n[[fmu]]\nname = 'sens'\npath = 'sensors.fmu'\nparameters = {{ {sensors} }}\n\
         [[connection]]\nfrom = 'plant'\nto = 'sens'\nvariables = ['x', 'y', 'z', 'vx', 'vy', 'vz', 'qw', 'qx', 'qy', 'qz', 'p', 'q', 'r', 'ax', 'ay', 'az']\n"
    );
    Scenario::parse(&text, "sensed", Path::new("fmus")).unwrap_or_else(|e| panic!("{e}"))
}

/// The recorded columns by name (`time` too) of `scn` run with `opts`' order into `out`.
fn columns_of(scn: &Scenario, out: &Path, order: Option<quadsim::scenario::Order>) -> impl Fn(&str) -> Vec<f64> {
    let opts = RunOptions { fmu_dir: Some(packed_fmus()), out: Some(out.to_path_buf()), order, ..Default::default() };
    run(scn, &opts).unwrap_or_else(|e| panic!("{e}"));
    let (names, rows) = read_csv(&out.join("results.csv")).unwrap();
    move |name: &str| {
        if name == "time" {
            return rows.iter().map(|r| r[0]).collect();
        }
        let j = names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no column {name}")) + 1;
        rows.iter().map(|r| r[j]).collect()
    }
}

fn columns(scn: &Scenario, out: &Path) -> impl Fn(&str) -> Vec<f64> {
    columns_of(scn, out, None)
}

/// Per recorded sample: the plant's kinematics, and the IMU's report with the interval since
/// the sample before.
fn truth_and_imu(col: &dyn Fn(&str) -> Vec<f64>) -> (Vec<Kinematics>, Vec<Increment>) {
    let v3 = |name: &str| -> Vec<nalgebra::Vector3<f64>> {
        let [x, y, z] = ["x", "y", "z"].map(|a| col(&name.replace('#', a)));
        (0..x.len()).map(|k| nalgebra::Vector3::new(x[k], y[k], z[k])).collect()
    };
    let (p, v, force, angle, dpos) = (v3("plant.#"), v3("plant.v#"), v3("sens.acc_#"), v3("sens.delta_angle_#"), v3("sens.delta_position_#"));
    let [qw, qx, qy, qz] = ["qw", "qx", "qy", "qz"].map(|a| col(&format!("plant.{a}")));
    let t = col("time");
    let truth = (0..t.len())
        .map(|k| {
            let attitude = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(qw[k], qx[k], qy[k], qz[k]));
            Kinematics { position: p[k], velocity: v[k], attitude }
        })
        .collect();
    let imu = (0..t.len()).map(|k| Increment { force: force[k], angle: angle[k], position: dpos[k], dt: t[k] - t[k.max(1) - 1] }).collect();
    (truth, imu)
}

/// How far `a` is from `b`: position (m), velocity (m/s), attitude (rad).
fn apart(a: &Kinematics, b: &Kinematics) -> [f64; 3] {
    [(a.position - b.position).norm(), (a.velocity - b.velocity).norm(), a.attitude.angle_to(&b.attitude)]
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (s / n.max(1) as f64).sqrt()
}

#[test]
fn the_pose_sensor_has_its_configured_noise_and_latency_as_its_output_shows() {
    let dir = tempfile::tempdir().unwrap();
    let scn = sensed("pose_latency = 4, pose_position_noise = 0.002, seed = 3", 20.0);
    let col = columns(&scn, dir.path());
    let (x, m) = (col("plant.x"), col("sens.pos_x"));
    // the lag that explains the measurement best (the helix moves: a wrong lag costs cm)
    let fit = |lag: usize| rms((10 + lag..x.len()).map(|k| m[k] - x[k - lag]));
    let (best, err) = (0..10).map(|l| (l, fit(l))).min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    assert_eq!(best, 4, "latency measured from the output: {best} samples");
    assert!((err / 0.002 - 1.0).abs() < 0.05, "noise measured from the output: {err} m against 0.002 m");
    // 100 Hz at a 10 ms loop: a new measurement every sample
    let count = col("sens.pose_count");
    assert_eq!(count.last().copied(), Some(count.len() as f64));
}

#[test]
fn perfect_sensors_read_the_truth_and_the_imu_integrates_it_over_each_interval() {
    let dir = tempfile::tempdir().unwrap();
    let scn = sensed("noise_scale = 0, acc_resolution = 0, gyro_resolution = 0", 5.0);
    let col = columns(&scn, dir.path());
    for (truth, measured) in
        [("plant.x", "sens.pos_x"), ("plant.z", "sens.pos_z"), ("plant.qw", "sens.att_qw"), ("plant.p", "sens.gyro_x"), ("plant.r", "sens.gyro_z")]
    {
        let (a, b) = (col(truth), col(measured));
        let worst = a.iter().zip(&b).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-12, "{measured} differs from {truth} by {worst}");
    }
    // the increments of each interval take the recorded truth at its start to the truth at its
    // end (strapdown propagation, sensing::strapdown), and at t0 the accelerometer reads the
    // specific force of t0
    let (truth, imu) = truth_and_imu(&col);
    for k in 1..truth.len() {
        let [dp, dv, da] = apart(&imu[k].propagate(&truth[k - 1]), &truth[k]);
        assert!(dp < 1e-12 && dv < 1e-12 && da < 1e-12, "interval {k}: the increments end {dp} m, {dv} m/s, {da} rad from the truth");
    }
    let a0 = nalgebra::Vector3::new(col("plant.ax")[0], col("plant.ay")[0], col("plant.az")[0] + vehicle::GRAVITY);
    assert!((truth[0].attitude.inverse() * a0 - imu[0].force).norm() < 1e-12, "the accelerometer at t0");
    assert_eq!(col("sens.acc_bias_x").iter().fold(0.0f64, |a, b| a.max(b.abs())), 0.0);
}

#[test]
fn under_jacobi_stepping_the_imu_reports_the_interval_that_ended_a_step_before() {
    // a Jacobi master reads the outputs before it sets the new inputs: the IMU's report at t_k
    // is then the interval from t_(k-2) to t_(k-1), consistent, not an empty one
    let dir = tempfile::tempdir().unwrap();
    let scn = sensed("noise_scale = 0, acc_resolution = 0, gyro_resolution = 0", 2.0);
    let col = columns_of(&scn, dir.path(), Some(quadsim::scenario::Order::Jacobi));
    let (truth, imu) = truth_and_imu(&col);
    for k in 3..truth.len() {
        let report = Increment { dt: imu[k - 1].dt, ..imu[k] };
        let [dp, dv, da] = apart(&report.propagate(&truth[k - 2]), &truth[k - 1]);
        assert!(dp < 1e-12 && dv < 1e-12 && da < 1e-12, "sample {k}: {dp} m, {dv} m/s, {da} rad from the truth a step before");
    }
}

#[test]
fn the_gyroscope_in_the_loop_has_its_noise_and_its_bias() {
    let dir = tempfile::tempdir().unwrap();
    // no quantisation, no scale error: the difference to the truth is bias plus white noise
    let scn = sensed("seed = 11, gyro_resolution = 0, gyro_scale_error = 0", 30.0);
    let col = columns(&scn, dir.path());
    let (p, g, b) = (col("plant.p"), col("sens.gyro_x"), col("sens.gyro_bias_x"));
    let noise = rms((0..p.len()).map(|k| g[k] - p[k] - b[k]));
    let want = 5.97e-8f64.sqrt() / 0.01f64.sqrt();
    assert!((noise / want - 1.0).abs() < 0.05, "gyroscope white noise {noise} rad/s per sample, configured {want}");
    assert!(b[0].abs() > 0.0 && b[0].abs() < 5.0 * 0.017453, "turn-on bias {}", b[0]);
}

/// `default-sensed` with `controller` for `stop` s and extra settings; its metrics and columns.
fn fly_sensed(controller: &str, stop: f64, set: &[(&str, quadsim::scenario::Value)], out: &Path) -> quadsim::metrics::Metrics {
    let scn = Scenario::load("default-sensed").unwrap().with_controller("ctrl", controller).unwrap();
    let mut opts = RunOptions { fmu_dir: Some(packed_fmus()), out: Some(out.to_path_buf()), stop: Some(stop), ..Default::default() };
    opts.set = set.iter().map(|(k, v)| (k.to_string(), v.clone())).collect();
    quadsim::runner::execute(&scn, &opts, &[]).unwrap_or_else(|e| panic!("{controller}: {e}")).metrics
}

#[test]
fn every_controller_flies_the_default_loop_on_measurements() {
    // the datasheet noise (scale 1), no latency: every controller tracks the helix on the
    // estimate (the measured PRMSE, 6 to 11 cm, against 6 to 10 cm on the truth)
    let dir = tempfile::tempdir().unwrap();
    for c in ["pid", "ibc", "smc", "dsmc", "nmpc", "psmc", "qnmpc"] {
        let m = fly_sensed(c, 30.0, &[], &dir.path().join(c));
        assert_eq!(m.status, quadsim::metrics::Status::Ok, "{c}: {:?}", m.status_reason);
        assert_eq!(m.verdict, Some(quadsim::metrics::Verdict::Tracks), "{c}: {:?}", m.tracking);
        assert!(m.prmse_cm.unwrap() < 15.0, "{c}: PRMSE {:?} cm", m.prmse_cm);
    }
}

#[test]
fn the_estimate_has_stated_errors_and_perfect_sensors_give_the_truth() {
    let dir = tempfile::tempdir().unwrap();
    let rmse_after_1s = |out: &Path, pairs: &[(&str, &str)]| {
        let (names, rows) = read_csv(&out.join("results.csv")).unwrap();
        let j = |n: &str| names.iter().position(|c| c == n).unwrap() + 1;
        let late: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] >= 1.0).collect();
        let sum: f64 = late.iter().map(|r| pairs.iter().map(|(a, b)| (r[j(a)] - r[j(b)]).powi(2)).sum::<f64>()).sum();
        (sum / late.len() as f64).sqrt()
    };
    let pos = [("est.x", "plant.x"), ("est.y", "plant.y"), ("est.z", "plant.z")];
    let vel = [("est.vx", "plant.vx"), ("est.vy", "plant.vy"), ("est.vz", "plant.vz")];
    let att = [("est.phi", "plant.phi"), ("est.theta", "plant.theta"), ("est.psi", "plant.psi")];
    // the datasheet noise: measured 0.68 mm, 3.8 cm/s, 1.9 mrad
    let noisy = dir.path().join("noisy");
    fly_sensed("pid", 30.0, &[], &noisy);
    let (p, v, a) = (rmse_after_1s(&noisy, &pos), rmse_after_1s(&noisy, &vel), rmse_after_1s(&noisy, &att));
    assert!(p < 2e-3 && v < 0.08 && a < 4e-3, "estimate RMSE after 1 s: {p} m, {v} m/s, {a} rad");
    // perfect sensors (every random figure and the quantisation zero): the IMU's increments
    // propagate the estimate exactly, so it is the truth (measured 1e-14) and the loop flies as
    // the loop on the truth (measured 1e-14 m)
    let perfect = dir.path().join("perfect");
    let zero = quadsim::scenario::Value::Float(0.0);
    let every_figure_zero = [("noise_scale", zero.clone()), ("acc_resolution", zero.clone()), ("gyro_resolution", zero)];
    fly_sensed("pid", 30.0, &every_figure_zero, &perfect);
    let (p, v, a) = (rmse_after_1s(&perfect, &pos), rmse_after_1s(&perfect, &vel), rmse_after_1s(&perfect, &att));
    assert!(p < 1e-9 && a < 1e-9 && v < 1e-9, "perfect sensors: {p} m, {v} m/s, {a} rad");
    let truth = dir.path().join("truth");
    let scn = Scenario::load("default").unwrap();
    run(&scn, &RunOptions { fmu_dir: Some(packed_fmus()), out: Some(truth.clone()), ..Default::default() }).unwrap();
    let (na, ra) = read_csv(&perfect.join("results.csv")).unwrap();
    let (nb, rb) = read_csv(&truth.join("results.csv")).unwrap();
    let col = |names: &[String], n: &str| names.iter().position(|c| c == n).unwrap() + 1;
    let worst = ra
        .iter()
        .zip(&rb)
        .map(|(x, y)| ["plant.x", "plant.y", "plant.z"].iter().map(|n| (x[col(&na, n)] - y[col(&nb, n)]).powi(2)).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6, "the loop on perfect sensors is {worst} m from the loop on the truth");
}

#[test]
fn an_estimator_that_loses_the_vehicle_fails_the_run_and_says_so() {
    // the pose sensor 100 times noisier than the filter assumes: the innovation test rejects
    // the measurements, and after max_rejections in a row the run fails with the reason
    let dir = tempfile::tempdir().unwrap();
    let scn = Scenario::load("default-sensed").unwrap();
    let opts = RunOptions {
        fmu_dir: Some(packed_fmus()),
        out: Some(dir.path().to_path_buf()),
        set: vec![("sens.pose_position_noise".into(), quadsim::scenario::Value::Float(0.05)), ("est.max_rejections".into(), quadsim::scenario::Value::Int(20))],
        ..Default::default()
    };
    let m = quadsim::runner::execute(&scn, &opts, &[]).unwrap().metrics;
    assert_eq!(m.status, quadsim::metrics::Status::Failed);
    let why = m.status_reason.unwrap_or_default();
    assert!(why.contains("instance 'est'") && why.contains("pose measurements in a row failed the innovation test"), "{why}");
}

#[test]
fn a_late_pose_is_fused_at_its_time_and_ignoring_its_lateness_loses_the_vehicle() {
    // 40 ms of motion-capture latency: the estimator that knows it (pose_latency on both, as a
    // scenario's [parameters] sets it) flies PSMC as without latency; one that takes every
    // pose as current rejects them and the run fails
    let dir = tempfile::tempdir().unwrap();
    let int = |n: i64| quadsim::scenario::Value::Int(n);
    let known = fly_sensed("psmc", 30.0, &[("pose_latency", int(4))], &dir.path().join("known"));
    assert_eq!(known.verdict, Some(quadsim::metrics::Verdict::Tracks), "{:?}", known.status_reason);
    let on_time = fly_sensed("psmc", 30.0, &[], &dir.path().join("on-time"));
    assert!((known.prmse_cm.unwrap() - on_time.prmse_cm.unwrap()).abs() < 0.5, "{:?} / {:?}", known.prmse_cm, on_time.prmse_cm);
    let ignored = fly_sensed("psmc", 30.0, &[("sens.pose_latency", int(4))], &dir.path().join("ignored"));
    assert_eq!(ignored.status, quadsim::metrics::Status::Failed);
    assert!(ignored.status_reason.unwrap_or_default().contains("failed the innovation test"));
}
