//! `quadsim animate RUN_DIR --out run.gif`: the recorded flight as a GIF.
//!
//! Each frame is the 3D view of the run's plots (equal scales, axes in metres): the reference
//! (grey), the path flown so far (blue), the vehicle at that instant — its four arms from the
//! centre to the rotors (rotor 1, the body x axis, in red), a disc of the propeller radius at
//! each rotor and the body z axis (the thrust direction, green) — and the obstacles, when the
//! run had any (from `metrics.json`), with the time stamp in the caption.
//!
//! Frame `i` shows the recorded sample nearest `t0 + i speed / fps`, for `i = 0 ..=
//! floor((t_end - t0) fps / speed)`: `speed = 1` is real time. GIF delays are whole
//! centiseconds, so the frame delay is `round(100 / fps)` cs. The CSV is read as a stream and
//! only the frames' samples are kept: memory grows with the frame count, not the run's length.

use std::io::BufRead;
use std::path::Path;

use plotters::prelude::*;

use crate::plots;

/// How to draw the animation.
#[derive(Clone, Debug)]
pub struct Options {
    /// Frames per second of the GIF.
    pub fps: f64,
    /// Simulated seconds per second of the GIF (1 = real time).
    pub speed: f64,
    /// Frame size (pixels).
    pub size: (u32, u32),
    /// The plant instance (`x, y, z, qw, qx, qy, qz`).
    pub vehicle: String,
    /// The controller instance (`x_ref, y_ref, z_ref`), if it has them.
    pub controller: String,
}

impl Default for Options {
    fn default() -> Self {
        Options { fps: 20.0, speed: 1.0, size: (640, 480), vehicle: "plant".into(), controller: "ctrl".into() }
    }
}

/// What was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    pub frames: usize,
    /// Simulated time covered (s).
    pub seconds: f64,
}

/// One frame's sample: time, position, attitude quaternion, reference position.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    pos: [f64; 3],
    q: [f64; 4],
    reference: Option<[f64; 3]>,
}

/// The samples nearest the frame times, read as a stream.
fn samples(csv: &Path, o: &Options) -> Result<Vec<Sample>, String> {
    let name = |e: std::io::Error| format!("{}: {e}", csv.display());
    let file = std::fs::File::open(csv).map_err(name)?;
    let mut lines = std::io::BufReader::new(file).lines();
    let header = lines.next().ok_or_else(|| format!("{}: empty", csv.display()))?.map_err(name)?;
    let cols: Vec<&str> = header.split(',').map(|c| c.trim_matches('"')).collect();
    let find = |n: String| cols.iter().position(|c| *c == n);
    let need = |n: &str| {
        find(format!("{}.{n}", o.vehicle)).ok_or_else(|| format!("{}: no column {}.{n} (is '{}' the plant instance?)", csv.display(), o.vehicle, o.vehicle))
    };
    let pos = [need("x")?, need("y")?, need("z")?];
    let q = [need("qw")?, need("qx")?, need("qy")?, need("qz")?];
    let reference: Option<[usize; 3]> =
        (|| Some([find(format!("{}.x_ref", o.controller))?, find(format!("{}.y_ref", o.controller))?, find(format!("{}.z_ref", o.controller))?]))();
    let dt = o.speed / o.fps;
    let mut out: Vec<Sample> = Vec::new();
    let mut next = f64::NAN;
    let mut last: Option<Sample> = None;
    for (i, line) in lines.enumerate() {
        let line = line.map_err(name)?;
        let v: Vec<f64> = line.split(',').map(|x| x.parse::<f64>().map_err(|e| format!("{}: row {}: {e}", csv.display(), i + 2))).collect::<Result<_, _>>()?;
        let get = |k: usize| v.get(k).copied().ok_or_else(|| format!("{}: row {} is short", csv.display(), i + 2));
        let s = Sample {
            t: get(0)?,
            pos: [get(pos[0])?, get(pos[1])?, get(pos[2])?],
            q: [get(q[0])?, get(q[1])?, get(q[2])?, get(q[3])?],
            reference: match reference {
                Some(r) => Some([get(r[0])?, get(r[1])?, get(r[2])?]),
                None => None,
            },
        };
        if next.is_nan() {
            next = s.t;
        }
        // the sample nearest each frame time: this one or the previous
        while s.t >= next - 1e-9 {
            let pick = match last {
                Some(p) if (next - p.t).abs() < (s.t - next).abs() => p,
                _ => s,
            };
            out.push(pick);
            next = out[0].t + out.len() as f64 * dt;
        }
        last = Some(s);
    }
    if out.is_empty() {
        return Err(format!("{}: no samples", csv.display()));
    }
    Ok(out)
}

/// The body-to-inertial rotation of `q = [w, x, y, z]` applied to `v`.
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let n = (q.iter().map(|c| c * c).sum::<f64>()).sqrt().max(1e-12);
    let [w, x, y, z] = q.map(|c| c / n);
    [
        (1.0 - 2.0 * (y * y + z * z)) * v[0] + 2.0 * (x * y - w * z) * v[1] + 2.0 * (x * z + w * y) * v[2],
        2.0 * (x * y + w * z) * v[0] + (1.0 - 2.0 * (x * x + z * z)) * v[1] + 2.0 * (y * z - w * x) * v[2],
        2.0 * (x * z - w * y) * v[0] + 2.0 * (y * z + w * x) * v[1] + (1.0 - 2.0 * (x * x + y * y)) * v[2],
    ]
}

/// plotters' 3D point of an inertial `p` (its second axis is the vertical one).
fn xyz(p: [f64; 3]) -> (f64, f64, f64) {
    (p[0], p[2], p[1])
}

/// The obstacles of the run, from its `metrics.json` (`clearance.spheres`), if any.
fn obstacles(run_dir: &Path) -> Vec<([f64; 3], f64)> {
    let Ok(text) = std::fs::read_to_string(run_dir.join("metrics.json")) else { return Vec::new() };
    let Ok(m) = serde_json::from_str::<serde_json::Value>(&text) else { return Vec::new() };
    m["clearance"]["spheres"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|s| {
                    let c = s.get(0)?.as_array()?;
                    Some(([c.first()?.as_f64()?, c.get(1)?.as_f64()?, c.get(2)?.as_f64()?], s.get(1)?.as_f64()?))
                })
                .collect()
        })
        .unwrap_or_default()
}

/// The run's title from its `metrics.json` provenance (scenario and controller).
fn title(run_dir: &Path) -> String {
    let m: Option<serde_json::Value> = std::fs::read_to_string(run_dir.join("metrics.json")).ok().and_then(|t| serde_json::from_str(&t).ok());
    m.as_ref().and_then(|m| m["provenance"]["title"].as_str().or_else(|| m["scenario"].as_str())).unwrap_or("run").to_string()
}

/// Write the animation of the run in `run_dir` (its `results.csv`) to `out`.
pub fn animate(run_dir: &Path, out: &Path, o: &Options) -> Result<Animation, String> {
    if !(o.fps.is_finite() && o.fps > 0.0 && o.fps <= 100.0) {
        return Err(format!("--fps {}: must be in (0, 100]", o.fps));
    }
    if !(o.speed.is_finite() && o.speed > 0.0) {
        return Err(format!("--speed {}: must be positive", o.speed));
    }
    let (w, h) = o.size;
    if !(64..=2000).contains(&w) || !(64..=2000).contains(&h) {
        return Err(format!("--size {w}x{h}: each side must be 64..2000 pixels"));
    }
    let frames = samples(&run_dir.join("results.csv"), o)?;
    if frames.len() > 20_000 {
        return Err(format!("{} frames: more than 20000 (raise --speed or lower --fps)", frames.len()));
    }
    let spheres = obstacles(run_dir);
    let title = title(run_dir);
    plots::fonts();
    // one view for every frame: everything flown, the reference and the obstacles, plus an arm
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut take = |p: [f64; 3], r: f64| {
        for a in 0..3 {
            if p[a].is_finite() {
                lo[a] = lo[a].min(p[a] - r);
                hi[a] = hi[a].max(p[a] + r);
            }
        }
    };
    let reach = vehicle::ARM + vehicle::PROP_RADIUS;
    for s in &frames {
        take(s.pos, reach);
        if let Some(r) = s.reference {
            take(r, 0.0);
        }
    }
    for (c, d) in &spheres {
        take(*c, d / 2.0);
    }
    let ranges: [(f64, f64); 3] = std::array::from_fn(|a| if lo[a].is_finite() { (lo[a], hi[a]) } else { (-1.0, 1.0) });
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut encoder = gif::Encoder::new(std::io::BufWriter::new(file), w as u16, h as u16, &[]).map_err(|e| format!("{}: {e}", out.display()))?;
    encoder.set_repeat(gif::Repeat::Infinite).map_err(|e| format!("{}: {e}", out.display()))?;
    let delay = (100.0 / o.fps).round().max(1.0) as u16;
    let mut buf = vec![0u8; (w * h * 3) as usize];
    for (i, s) in frames.iter().enumerate() {
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            draw_frame(&root, &format!("{title}   t = {:.2} s", s.t), ranges, &frames[..=i], &frames, &spheres)?;
            root.present().map_err(|e| format!("animate: {e}"))?;
        }
        let mut frame = gif::Frame::from_rgb_speed(w as u16, h as u16, &buf, 10);
        frame.delay = delay;
        encoder.write_frame(&frame).map_err(|e| format!("{}: {e}", out.display()))?;
    }
    Ok(Animation { frames: frames.len(), seconds: frames.last().map_or(0.0, |l| l.t - frames[0].t) })
}

fn draw_frame<B: DrawingBackend>(
    root: &DrawingArea<B, plotters::coord::Shift>,
    caption: &str,
    r: [(f64, f64); 3],
    flown: &[Sample],
    all: &[Sample],
    spheres: &[([f64; 3], f64)],
) -> Result<(), String> {
    let e = |x: String| format!("animate: {x}");
    let mut chart = plots::chart_3d(root, caption, r[0], r[1], r[2])?;
    let refs: Vec<(f64, f64, f64)> = all.iter().filter_map(|s| s.reference.map(xyz)).collect();
    if !refs.is_empty() {
        chart.draw_series(LineSeries::new(refs, RGBColor(120, 120, 120).stroke_width(1))).map_err(|x| e(x.to_string()))?;
    }
    for (c, d) in spheres {
        for plane in 0..3 {
            let pts = (0..=24).map(|k| {
                let a = k as f64 / 24.0 * std::f64::consts::TAU;
                let (u, v) = (d / 2.0 * a.cos(), d / 2.0 * a.sin());
                xyz(match plane {
                    0 => [c[0] + u, c[1] + v, c[2]],
                    1 => [c[0] + u, c[1], c[2] + v],
                    _ => [c[0], c[1] + u, c[2] + v],
                })
            });
            chart.draw_series(LineSeries::new(pts, RED.stroke_width(1))).map_err(|x| e(x.to_string()))?;
        }
    }
    chart.draw_series(LineSeries::new(flown.iter().map(|s| xyz(s.pos)), BLUE.stroke_width(2))).map_err(|x| e(x.to_string()))?;
    let now = flown[flown.len() - 1];
    let at = |b: [f64; 3]| {
        let d = rotate(now.q, b);
        [now.pos[0] + d[0], now.pos[1] + d[1], now.pos[2] + d[2]]
    };
    // "+" layout: rotor 1 on body x, 2 on -y, 3 on -x, 4 on +y
    let l = vehicle::ARM;
    let rotors = [[l, 0.0, 0.0], [0.0, -l, 0.0], [-l, 0.0, 0.0], [0.0, l, 0.0]];
    for (k, rotor) in rotors.iter().enumerate() {
        let colour = if k == 0 { RED } else { BLACK };
        chart.draw_series(LineSeries::new([xyz(now.pos), xyz(at(*rotor))], colour.stroke_width(3))).map_err(|x| e(x.to_string()))?;
        let disc = (0..=16).map(|j| {
            let a = j as f64 / 16.0 * std::f64::consts::TAU;
            xyz(at([rotor[0] + vehicle::PROP_RADIUS * a.cos(), rotor[1] + vehicle::PROP_RADIUS * a.sin(), rotor[2]]))
        });
        chart.draw_series(LineSeries::new(disc, colour.mix(0.6).stroke_width(1))).map_err(|x| e(x.to_string()))?;
    }
    chart.draw_series(LineSeries::new([xyz(now.pos), xyz(at([0.0, 0.0, 0.6 * l]))], GREEN.stroke_width(2))).map_err(|x| e(x.to_string()))?;
    Ok(())
}
