//! The sensors FMU in the default loop, read from its outputs as a user would: the pose
//! sensor's noise and latency, the IMU's gyroscope against the plant's rates, the
//! accelerometer's one-period delay, and perfect sensors at `noise_scale = 0`.

use std::path::Path;

use integration_tests::packed_fmus;
use quadsim::results::read_csv;
use quadsim::scenario::Scenario;
use quadsim::sim::{run, RunOptions};

/// The default loop for `stop` s with a sensors instance on the plant's state.
fn sensed(sensors: &str, stop: f64) -> Scenario {
    let text = format!(
        "name = 'sensed'\nextends = ['default']\nstop = {stop}\n[[fmu]]\nname = 'sens'\npath = 'sensors.fmu'\nparameters = {{ {sensors} }}\n\
         [[connection]]\nfrom = 'plant'\nto = 'sens'\nvariables = ['x', 'y', 'z', 'qw', 'qx', 'qy', 'qz', 'p', 'q', 'r', 'ax', 'ay', 'az']\n"
    );
    Scenario::parse(&text, "sensed", Path::new("fmus")).unwrap_or_else(|e| panic!("{e}"))
}

/// The recorded columns by name.
fn columns(scn: &Scenario, out: &Path) -> impl Fn(&str) -> Vec<f64> {
    let opts = RunOptions { fmu_dir: Some(packed_fmus()), out: Some(out.to_path_buf()), ..Default::default() };
    run(scn, &opts).unwrap_or_else(|e| panic!("{e}"));
    let (names, rows) = read_csv(&out.join("results.csv")).unwrap();
    move |name: &str| {
        let j = names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no column {name}")) + 1;
        rows.iter().map(|r| r[j]).collect()
    }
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
fn perfect_sensors_read_the_truth_and_the_accelerometer_a_period_late() {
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
    // the specific force of the step's start: at rest-like hover +g on body z; the sample at
    // t_k is the truth of t_(k-1)
    let (qw, qx, qy, qz) = (col("plant.qw"), col("plant.qx"), col("plant.qy"), col("plant.qz"));
    let (ax, ay, az) = (col("plant.ax"), col("plant.ay"), col("plant.az"));
    let (fx, fy, fz) = (col("sens.acc_x"), col("sens.acc_y"), col("sens.acc_z"));
    for k in 1..qw.len() {
        let j = k - 1;
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(qw[j], qx[j], qy[j], qz[j]));
        let f = q.inverse() * nalgebra::Vector3::new(ax[j], ay[j], az[j] + vehicle::GRAVITY);
        let d = (f - nalgebra::Vector3::new(fx[k], fy[k], fz[k])).norm();
        assert!(d < 1e-9, "sample {k}: the accelerometer is {d} m/s2 from the specific force of the step before");
    }
    assert_eq!(col("sens.acc_bias_x").iter().fold(0.0f64, |a, b| a.max(b.abs())), 0.0);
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
