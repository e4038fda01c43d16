//! Plots of a run (SVG, with plotters): the 3D trajectory against the reference, position and
//! attitude tracking over time, and the control inputs with their limits. Each plot is drawn
//! only when the scenario's `[metrics]` names the variables it needs.
//!
//! Every figure carries the run's title (scenario and controller) and labelled axes with units.
//! Time panels keep headroom above the data for the legend and a right margin for the last
//! tick; a limit line is drawn when it lies near the data, and otherwise named in the caption,
//! so that a signal far inside its limits stays visible. The 3D views have equal scales on the
//! three axes and mark the start. Text is laid out with one embedded font (DejaVu Sans, ASCII
//! subset, `master/assets/`), the same on every machine.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::obstacles::{obstacles_from, Sphere};
use crate::scenario::MetricsSpec;
use crate::series::Series;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// DejaVu Sans, the printable ASCII subset (license: `master/assets/DejaVu-LICENSE`).
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans-ascii.ttf");

/// Register the embedded font as `sans-serif` (once per process; plotters lays out every text
/// with it, in SVG and bitmap output alike).
pub fn fonts() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold, FontStyle::Italic, FontStyle::Oblique] {
            // the font is a constant of the build, checked by the plot tests
            let _ = plotters::style::register_font("sans-serif", style, FONT);
        }
    });
}

fn e<T: std::fmt::Display>(x: T) -> String {
    format!("plot: {x}")
}

fn range(series: &[&[f64]]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in series {
        for &x in s.iter() {
            if x.is_finite() {
                lo = lo.min(x);
                hi = hi.max(x);
            }
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-6 * (1.0 + hi.abs()));
    (lo - pad, hi + pad)
}

/// Every k-th sample so that a series has at most [`MAX_POINTS`] points (keeps the SVGs small).
const MAX_POINTS: usize = 500;

fn stride(n: usize) -> usize {
    n.div_ceil(MAX_POINTS).max(1)
}

/// A tick label: at most six decimals, trailing zeros dropped, never "-0".
fn tick(v: &f64) -> String {
    let s = format!("{v:.6}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// The view of a time panel: the data's range, widened to take in the limits that lie near it
/// (within one data span), and the limits left out (named in the caption instead).
fn view(lines: &[&[f64]], limits: &[f64]) -> ((f64, f64), Vec<f64>) {
    let (lo, hi) = range(lines);
    let span = hi - lo;
    let (near, far): (Vec<f64>, Vec<f64>) = limits.iter().copied().filter(|l| l.is_finite()).partition(|l| *l >= lo - span && *l <= hi + span);
    let mut all: Vec<&[f64]> = lines.to_vec();
    all.push(&near);
    let (lo, hi) = range(&all);
    // headroom for the legend above the data
    ((lo, hi + 0.3 * (hi - lo)), far)
}

/// One panel: `lines` = (label, values, colour, thin), plus horizontal limit lines (red).
fn panel(area: &Area<'_>, t: &[f64], title: &str, unit: &str, lines: &[(&str, Vec<f64>, RGBColor, bool)], limits: &[f64]) -> Result<(), String> {
    let data: Vec<&[f64]> = lines.iter().map(|l| l.1.as_slice()).collect();
    let ((lo, hi), far) = view(&data, limits);
    let (t0, t1) = (t.first().copied().unwrap_or(0.0), t.last().copied().unwrap_or(1.0).max(t.first().copied().unwrap_or(0.0) + 1e-9));
    let caption = if far.is_empty() {
        title.to_string()
    } else {
        let f: Vec<String> = far.iter().map(|l| format!("{l:.4}")).collect();
        format!("{title} (limits {} {unit} outside the view)", f.join(", "))
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 16))
        .margin(8)
        .margin_right(30)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(e)?;
    chart.configure_mesh().x_desc("t (s)").y_desc(unit).x_label_formatter(&tick).y_label_formatter(&tick).draw().map_err(e)?;
    for (label, v, colour, dashed) in lines {
        let k = stride(t.len());
        let pts = t.iter().copied().zip(v.iter().copied()).step_by(k);
        // references thin, the vehicle thick (solid lines: a dashed series is one SVG element per dash)
        let style = colour.stroke_width(if *dashed { 1 } else { 2 });
        let c = *colour;
        chart.draw_series(LineSeries::new(pts, style)).map_err(e)?.label(*label).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], c));
    }
    let mut first = true;
    for &l in limits.iter().filter(|l| !far.contains(l) && l.is_finite()) {
        let series = chart.draw_series(LineSeries::new([(t0, l), (t1, l)], RED.stroke_width(1))).map_err(e)?;
        if std::mem::take(&mut first) {
            series.label("limit").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], RED));
        }
    }
    chart.configure_series_labels().position(SeriesLabelPosition::UpperRight).background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e)?;
    Ok(())
}

fn column(o: &Series, name: &str, scale: f64) -> Vec<f64> {
    o.get(name).map(|v| v.iter().map(|x| x * scale).collect()).unwrap_or_default()
}

type Chart3d<'a, B> = ChartContext<
    'a,
    B,
    plotters::coord::ranged3d::Cartesian3d<
        plotters::coord::types::RangedCoordf64,
        plotters::coord::types::RangedCoordf64,
        plotters::coord::types::RangedCoordf64,
    >,
>;

/// Ranges with one common span (equal scales on the three axes), centred on each range.
fn equal(ranges: [(f64, f64); 3]) -> [(f64, f64); 3] {
    let span = ranges.iter().map(|(a, b)| b - a).fold(0.0, f64::max).max(1e-6);
    ranges.map(|(a, b)| {
        let c = 0.5 * (a + b);
        (c - span / 2.0, c + span / 2.0)
    })
}

/// A 3D chart with x, y horizontal and z up (plotters' second axis is the vertical one, so
/// points are `(x, z, y)`), equal scales, the axes labelled with their units: the view used by
/// every 3D plot. Works on any backend (the SVG plots and the animation's frames).
pub(crate) fn chart_3d<'a, B: DrawingBackend>(
    root: &'a DrawingArea<B, Shift>,
    title: &str,
    xr: (f64, f64),
    yr: (f64, f64),
    zr: (f64, f64),
) -> Result<Chart3d<'a, B>, String> {
    root.fill(&WHITE).map_err(e)?;
    let [xr, yr, zr] = equal([xr, yr, zr]);
    let mut chart = ChartBuilder::on(root).caption(title, ("sans-serif", 18)).margin(20).build_cartesian_3d(xr.0..xr.1, zr.0..zr.1, yr.0..yr.1).map_err(e)?;
    chart.with_projection(|mut pb| {
        pb.pitch = 0.5;
        pb.yaw = 0.6;
        pb.scale = 0.8;
        pb.into_matrix()
    });
    chart.configure_axes().label_style(("sans-serif", 12)).x_formatter(&tick).y_formatter(&tick).z_formatter(&tick).draw().map_err(e)?;
    // axis names at the far end of each axis
    let style = ("sans-serif", 15).into_font().color(&BLACK);
    for (text, at) in [("x (m)", (xr.1, zr.0, yr.0)), ("y (m)", (xr.0, zr.0, yr.1)), ("z (m)", (xr.0, zr.1, yr.0))] {
        chart.draw_series(std::iter::once(Text::new(text, at, style.clone()))).map_err(e)?;
    }
    Ok(chart)
}

/// The start of a path: a filled circle in the legend as "start".
/// The vehicle's path (`label`, every `k`-th sample), its start and the reference, per axis
/// x, y, z, in a 3D chart, and the legend.
fn paths_3d<'a, B: DrawingBackend + 'a>(
    chart: &mut Chart3d<'a, B>,
    label: &str,
    path: &[Vec<f64>],
    reference: Option<&[Vec<f64>]>,
    k: usize,
) -> Result<(), String> {
    let pts = |v: &[Vec<f64>]| (0..v[0].len()).step_by(k).map(|j| (v[0][j], v[2][j], v[1][j])).collect::<Vec<_>>();
    chart
        .draw_series(LineSeries::new(pts(path), BLUE.stroke_width(2)))
        .map_err(e)?
        .label(label)
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLUE));
    if let Some(&first) = pts(path).first() {
        mark_start(chart, first)?;
    }
    if let Some(r) = reference {
        chart
            .draw_series(LineSeries::new(pts(r), BLACK.stroke_width(1)))
            .map_err(e)?
            .label("reference")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLACK));
    }
    chart.configure_series_labels().position(SeriesLabelPosition::UpperLeft).background_style(WHITE).border_style(BLACK).draw().map_err(e)?;
    Ok(())
}

fn mark_start<B: DrawingBackend>(chart: &mut Chart3d<'_, B>, at: (f64, f64, f64)) -> Result<(), String> {
    chart
        .draw_series(std::iter::once(Circle::new(at, 5, GREEN.filled())))
        .map_err(e)?
        .label("start")
        .legend(|(x, y)| Circle::new((x + 7, y), 4, GREEN.filled()));
    Ok(())
}

/// Draw every plot the metrics spec allows, titled `title` (scenario and controller), with the
/// input limits `limits` (lower, upper per input) as red lines; returns the files written.
pub fn run_plots(o: &Series, m: &MetricsSpec, limits: Option<(&[f64], &[f64])>, title: &str, out: &Path) -> Result<Vec<PathBuf>, String> {
    fonts();
    let mut written = Vec::new();
    let t = &o.time;
    if t.len() < 2 {
        return Ok(written);
    }
    let axes = ["x", "y", "z"];
    if m.position.len() == 3 {
        let path = out.join("position.svg");
        {
            let root = SVGBackend::new(&path, (1000, 800)).into_drawing_area();
            root.fill(&WHITE).map_err(e)?;
            for (i, area) in root.split_evenly((3, 1)).iter().enumerate() {
                let mut lines = vec![(axes[i], column(o, &m.position[i], 1.0), BLUE, false)];
                if m.position_ref.len() == 3 {
                    lines.push(("reference", column(o, &m.position_ref[i], 1.0), BLACK, true));
                }
                panel(area, t, &format!("{title}: position {}", axes[i]), "m", &lines, &[])?;
            }
            root.present().map_err(e)?;
        }
        written.push(path);
    }
    if m.attitude.len() == 3 {
        let path = out.join("attitude.svg");
        let names = ["phi", "theta", "psi"];
        {
            let root = SVGBackend::new(&path, (1000, 800)).into_drawing_area();
            root.fill(&WHITE).map_err(e)?;
            for (i, area) in root.split_evenly((3, 1)).iter().enumerate() {
                let mut lines = vec![(names[i], column(o, &m.attitude[i], 180.0 / std::f64::consts::PI), BLUE, false)];
                if m.attitude_ref.len() == 3 {
                    lines.push(("desired", column(o, &m.attitude_ref[i], 180.0 / std::f64::consts::PI), BLACK, true));
                }
                panel(area, t, &format!("{title}: {}", names[i]), "deg", &lines, &[])?;
            }
            root.present().map_err(e)?;
        }
        written.push(path);
    }
    if !m.inputs.is_empty() {
        let path = out.join("inputs.svg");
        {
            let root = SVGBackend::new(&path, (1000, 220 * m.inputs.len() as u32)).into_drawing_area();
            root.fill(&WHITE).map_err(e)?;
            for (i, area) in root.split_evenly((m.inputs.len(), 1)).iter().enumerate() {
                let bounds: Vec<f64> = limits.map(|(lo, hi)| vec![lo[i], hi[i]]).unwrap_or_default();
                let name = m.inputs[i].as_str();
                let unit = if i == 0 { "N" } else { "N.m" };
                panel(area, t, &format!("{title}: {name}"), unit, &[(name, column(o, name, 1.0), BLUE, false)], &bounds)?;
            }
            root.present().map_err(e)?;
        }
        written.push(path);
    }
    if m.position.len() == 3 {
        let path = out.join("trajectory_3d.svg");
        {
            let p: Vec<Vec<f64>> = m.position.iter().map(|n| column(o, n, 1.0)).collect();
            let r: Vec<Vec<f64>> = m.position_ref.iter().map(|n| column(o, n, 1.0)).collect();
            let mut all: Vec<Vec<&[f64]>> = vec![vec![]; 3];
            for i in 0..3 {
                all[i].push(&p[i]);
                if r.len() == 3 {
                    all[i].push(&r[i]);
                }
            }
            let (xr, yr, zr) = (range(&all[0]), range(&all[1]), range(&all[2]));
            let root = SVGBackend::new(&path, (900, 800)).into_drawing_area();
            let mut chart = chart_3d(&root, &format!("{title}: trajectory"), xr, yr, zr)?;
            let k = stride(p[0].len());
            paths_3d(&mut chart, "vehicle (x, y, z)", &p, (r.len() == 3).then_some(&r[..]), k)?;
            root.present().map_err(e)?;
        }
        written.push(path);
    }
    Ok(written)
}

fn ring(c: [f64; 2], r: f64) -> Vec<(f64, f64)> {
    (0..=32)
        .map(|k| {
            let a = k as f64 / 32.0 * std::f64::consts::TAU;
            (c[0] + r * a.cos(), c[1] + r * a.sin())
        })
        .collect()
}

/// The obstacle scenario's plots: the 3D trajectory with the obstacles (wireframe spheres) and
/// the swept tube of the vehicle (rings of its radius across the path), the top view with the
/// obstacles, their safety circles and the swept band, the clearance over time against eps, the
/// error quaternion and the rotor speeds with their limit. `pos` are the plant's position
/// columns; `clearance`, `qe` (4), `rotors` (4) the controller's and motors' columns.
#[allow(clippy::too_many_arguments)]
pub fn obstacle_plots(
    title: &str,
    o: &Series,
    pos: &[String; 3],
    reference: &[String; 3],
    spheres: &[Sphere],
    vehicle_radius: f64,
    eps: f64,
    clearance: &str,
    qe: &[String; 4],
    rotors: &[String; 4],
    w_max: f64,
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    fonts();
    if o.time.len() < 2 {
        return Ok(Vec::new());
    }
    let scene = Scene::of(o, pos, reference, spheres, vehicle_radius)?;
    let mut written = vec![scene.in_3d(title, &out.join("obstacles_3d.svg"))?];
    for (file, a, b, view) in [("obstacles_top.svg", 0, 1, "top view"), ("obstacles_side.svg", 1, 2, "side view")] {
        written.push(scene.view(title, &out.join(file), (a, b), view)?);
    }
    let path = out.join("clearance.svg");
    {
        let root = SVGBackend::new(&path, (1000, 300)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let c: Vec<f64> = column(o, clearance, 1.0).into_iter().map(|v| v.min(1.0)).collect();
        panel(
            &root,
            &o.time,
            &format!("{title}: clearance |xi - c_i| - (d_q + d_i)/2 (capped at 1 m) against eps"),
            "m",
            &[("clearance", c, BLUE, false)],
            &[eps],
        )?;
        root.present().map_err(e)?;
    }
    written.push(path);
    let q_title = format!("{title}: error quaternion q_d* x q (sign-fixed)");
    written.push(four_lines(o, out, "quaternion_error.svg", &q_title, "1", ["q_e0", "q_e1", "q_e2", "q_e3"], qe, &[])?);
    let w_title = format!("{title}: rotor speeds and their limits [0, w_max]");
    written.push(four_lines(o, out, "rotor_speeds.svg", &w_title, "rad/s", ["w1", "w2", "w3", "w4"], rotors, &[0.0, w_max])?);
    Ok(written)
}

/// A run's path among obstacles as the obstacle figures draw it: the positions and the
/// reference (per axis), the sample stride, the spheres, the vehicle's radius and the axes'
/// ranges (everything and the vehicle's body inside).
struct Scene<'a> {
    t: &'a [f64],
    p: Vec<Vec<f64>>,
    r: Vec<Vec<f64>>,
    k: usize,
    spheres: &'a [Sphere],
    radius: f64,
    ranges: [(f64, f64); 3],
}

impl<'a> Scene<'a> {
    fn of(o: &'a Series, pos: &[String; 3], reference: &[String; 3], spheres: &'a [Sphere], radius: f64) -> Result<Scene<'a>, String> {
        let t = &o.time;
        let p: Vec<Vec<f64>> = pos.iter().map(|n| column(o, n, 1.0)).collect();
        let r: Vec<Vec<f64>> = reference.iter().map(|n| column(o, n, 1.0)).collect();
        if p.iter().any(|v| v.len() != t.len()) {
            return Err(format!("plot: the position columns {pos:?} were not recorded"));
        }
        let span = |i: usize| {
            let mut v: Vec<&[f64]> = vec![&p[i]];
            if r[i].len() == t.len() {
                v.push(&r[i]);
            }
            let (mut lo, mut hi) = range(&v);
            for s in spheres {
                lo = lo.min(s.centre[i] - s.safety);
                hi = hi.max(s.centre[i] + s.safety);
            }
            (lo - radius, hi + radius)
        };
        let ranges = [span(0), span(1), span(2)];
        Ok(Scene { t, k: stride(t.len()), p, r, spheres, radius, ranges })
    }

    fn has_reference(&self) -> bool {
        self.r[0].len() == self.t.len()
    }

    /// The tube the vehicle's body sweeps: a ring of its radius across the path every few
    /// samples, in the 3D chart's (x, z, y) order.
    fn tube(&self) -> Vec<Vec<(f64, f64, f64)>> {
        let (p, k) = (&self.p, self.k);
        let mut rings = Vec::new();
        for i in (k..self.t.len()).step_by(k * 4) {
            let d = [p[0][i] - p[0][i - k], p[1][i] - p[1][i - k], p[2][i] - p[2][i - k]];
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            if n < 1e-9 {
                continue;
            }
            let d = [d[0] / n, d[1] / n, d[2] / n];
            // two unit vectors across the direction
            let a = if d[2].abs() < 0.9 { [d[1], -d[0], 0.0] } else { [0.0, d[2], -d[1]] };
            let na = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            let a = [a[0] / na, a[1] / na, a[2] / na];
            let b = [d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]];
            let pts = ring([0.0, 0.0], self.radius).into_iter().map(|(u, v)| {
                let q = [p[0][i] + u * a[0] + v * b[0], p[1][i] + u * a[1] + v * b[1], p[2][i] + u * a[2] + v * b[2]];
                (q[0], q[2], q[1])
            });
            rings.push(pts.collect());
        }
        rings
    }

    /// The 3D figure: the spheres (obstacle and eps), the tube, the path and the reference.
    fn in_3d(&self, title: &str, path: &Path) -> Result<PathBuf, String> {
        let [xr, yr, zr] = self.ranges;
        let root = SVGBackend::new(path, (900, 800)).into_drawing_area();
        let mut chart = chart_3d(&root, &format!("{title}: trajectory, obstacles and the swept tube"), xr, yr, zr)?;
        for s in self.spheres {
            let c = s.centre;
            for (rad, colour) in [(s.radius, RED.mix(1.0)), (s.safety, RED.mix(0.35))] {
                for plane in 0..3 {
                    let pts = ring([0.0, 0.0], rad).into_iter().map(|(a, b)| match plane {
                        0 => (c[0] + a, c[2], c[1] + b),
                        1 => (c[0] + a, c[2] + b, c[1]),
                        _ => (c[0], c[2] + a, c[1] + b),
                    });
                    chart.draw_series(LineSeries::new(pts, colour.stroke_width(1))).map_err(e)?;
                }
            }
        }
        for pts in self.tube() {
            chart.draw_series(LineSeries::new(pts, RGBColor(128, 80, 200).mix(0.4).stroke_width(1))).map_err(e)?;
        }
        paths_3d(&mut chart, "vehicle", &self.p, self.has_reference().then_some(&self.r[..]), self.k)?;
        root.present().map_err(e)?;
        Ok(path.to_path_buf())
    }

    /// A plane view over the axes `(a, b)`: the swept band, the obstacles and their eps
    /// circles, the path and the reference.
    fn view(&self, title: &str, path: &Path, (a, b): (usize, usize), view: &str) -> Result<PathBuf, String> {
        let (p, r, k) = (&self.p, &self.r, self.k);
        let names = ["x (m)", "y (m)", "z (m)"];
        let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{title}: {view}: obstacles (red), their eps circles, the swept band (purple)"), ("sans-serif", 16))
            .margin(10)
            .margin_right(30)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(self.ranges[a].0..self.ranges[a].1, self.ranges[b].0..self.ranges[b].1)
            .map_err(e)?;
        chart.configure_mesh().x_desc(names[a]).y_desc(names[b]).x_label_formatter(&tick).y_label_formatter(&tick).draw().map_err(e)?;
        for i in (0..self.t.len()).step_by(k) {
            chart.draw_series(std::iter::once(Polygon::new(ring([p[a][i], p[b][i]], self.radius), RGBColor(128, 80, 200).mix(0.04).filled()))).map_err(e)?;
        }
        for s in self.spheres {
            chart.draw_series(std::iter::once(Polygon::new(ring([s.centre[a], s.centre[b]], s.radius), RED.mix(0.8).filled()))).map_err(e)?;
            chart.draw_series(LineSeries::new(ring([s.centre[a], s.centre[b]], s.safety), RED.stroke_width(1))).map_err(e)?;
        }
        chart.draw_series(LineSeries::new((0..self.t.len()).step_by(k).map(|j| (p[a][j], p[b][j])), BLUE.stroke_width(2))).map_err(e)?;
        if self.has_reference() {
            chart.draw_series(LineSeries::new((0..self.t.len()).step_by(k).map(|j| (r[a][j], r[b][j])), BLACK.stroke_width(1))).map_err(e)?;
        }
        root.present().map_err(e)?;
        Ok(path.to_path_buf())
    }
}

/// One panel with four series over time.
#[allow(clippy::too_many_arguments)]
fn four_lines(o: &Series, out: &Path, file: &str, title: &str, unit: &str, names: [&str; 4], columns: &[String; 4], limits: &[f64]) -> Result<PathBuf, String> {
    let path = out.join(file);
    {
        let root = SVGBackend::new(&path, (1000, 400)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let colours = [BLACK, BLUE, GREEN, MAGENTA];
        let lines: Vec<(&str, Vec<f64>, RGBColor, bool)> = (0..4).map(|i| (names[i], column(o, &columns[i], 1.0), colours[i], false)).collect();
        panel(&root, &o.time, title, unit, &lines, limits)?;
        root.present().map_err(e)?;
    }
    Ok(path)
}

/// Box plots of one figure per group (e.g. PRMSE per controller over the seeds of a sweep):
/// median, quartiles and whiskers at 1.5 IQR (plotters' `Quartiles`), the samples beyond the
/// whiskers as circles, and the sample count in each group's label.
pub fn box_plot(path: &Path, title: &str, unit: &str, groups: &[(String, Vec<f64>)]) -> Result<(), String> {
    fonts();
    let groups: Vec<(String, Vec<f64>)> =
        groups.iter().map(|(n, v)| (n.clone(), v.iter().copied().filter(|x| x.is_finite()).collect::<Vec<f64>>())).filter(|(_, v)| !v.is_empty()).collect();
    if groups.is_empty() {
        return Ok(());
    }
    let all: Vec<&[f64]> = groups.iter().map(|(_, v)| v.as_slice()).collect();
    let (lo, hi) = range(&all);
    let root = SVGBackend::new(path, (200 + 170 * groups.len() as u32, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let n = groups.len() as i32;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(10)
        .margin_right(30)
        .x_label_area_size(36)
        .y_label_area_size(64)
        // segments 0 ..= n - 1: one per group (the range's end is a segment of its own)
        .build_cartesian_2d((0..(n - 1).max(1)).into_segmented(), (lo as f32)..(hi as f32))
        .map_err(e)?;
    let names: Vec<String> = groups.iter().map(|(g, v)| format!("{g} (n = {})", v.len())).collect();
    chart
        .configure_mesh()
        .y_desc(unit)
        .y_label_formatter(&|v| tick(&(*v as f64)))
        .x_label_formatter(&|v| match v {
            SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => names.get(*i as usize).cloned().unwrap_or_default(),
            SegmentValue::Last => String::new(),
        })
        .draw()
        .map_err(e)?;
    for (i, (_, v)) in groups.iter().enumerate() {
        let q = Quartiles::new(v);
        let [low, _, _, _, high] = q.values();
        chart.draw_series(std::iter::once(Boxplot::new_vertical(SegmentValue::CenterOf(i as i32), &q).width(30).style(BLUE))).map_err(e)?;
        let outliers = v.iter().map(|x| *x as f32).filter(|x| *x < low || *x > high);
        chart.draw_series(outliers.map(|x| Circle::new((SegmentValue::CenterOf(i as i32), x), 3, RED.stroke_width(1)))).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// Every plot of a run: [`run_plots`], and the obstacle plots when the controller `ctrl` flew
/// with obstacles (their spheres from its parameters, not from any library).
pub fn study_plots(run: &crate::runner::Run, m: &MetricsSpec, title: &str, out: &Path) -> Result<Vec<PathBuf>, String> {
    let limits = run.metrics.limit_violations.as_ref().map(|v| (v.min.as_slice(), v.max.as_slice()));
    let mut written = run_plots(&run.series, m, limits, title, out)?;
    if let (Some((spheres, radius, eps)), true, true) =
        (obstacles_from(&run.parameters, "ctrl"), m.position.len() == 3, run.series.get("ctrl.clearance").is_some())
    {
        let three = |v: &[String]| -> [String; 3] { [v[0].clone(), v[1].clone(), v[2].clone()] };
        let qe = ["ctrl.qe_w", "ctrl.qe_x", "ctrl.qe_y", "ctrl.qe_z"].map(String::from);
        let rotors = [1, 2, 3, 4].map(|i| format!("motors.omega[{i}]"));
        let w_max = run.parameters.get("motors.w_max").copied().unwrap_or(vehicle::ROTOR_MAX);
        let reference = if m.position_ref.len() == 3 { three(&m.position_ref) } else { three(&m.position) };
        written.extend(obstacle_plots(title, &run.series, &three(&m.position), &reference, &spheres, radius, eps, "ctrl.clearance", &qe, &rotors, w_max, out)?);
    }
    Ok(written)
}

/// Measured power spectral densities of three axes against their analytic shapes.
pub struct PsdFigure<'a> {
    /// What the spectra are of (a panel's caption is the axis and this).
    pub title: &'a str,
    /// Frequencies (Hz), the first (0 Hz) left out of the log axis; the highest shown.
    pub f: &'a [f64],
    pub f_max: f64,
    /// Per axis u, v, w: the measured and the analytic PSD at `f`.
    pub measured: [&'a [f64]; 3],
    pub analytic: [&'a [f64]; 3],
}

/// The wind PSD figure (`quadsim wind-psd`): per axis u, v, w the ensemble Welch PSD against
/// the analytic shape, log-log.
pub fn wind_psd(p: &PsdFigure, out: &Path) -> Result<(), String> {
    fonts();
    let root = SVGBackend::new(out, (1200, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let panels = root.split_evenly((1, 3));
    for (i, area) in panels.iter().enumerate() {
        let pts: Vec<(f64, f64)> = p.f.iter().zip(p.measured[i]).skip(1).filter(|(_, v)| **v > 0.0).map(|(a, b)| (*a, *b)).collect();
        let ana: Vec<(f64, f64)> = p.f.iter().zip(p.analytic[i]).skip(1).map(|(a, b)| (*a, *b)).collect();
        let ymax = pts.iter().chain(&ana).map(|q| q.1).fold(0.0, f64::max) * 3.0;
        let ymin = ana.last().map(|q| q.1).unwrap_or(1e-12).min(ymax * 1e-9) / 3.0;
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{} ({})", ["u", "v", "w"][i], p.title), ("sans-serif", 18))
            .margin(10)
            .margin_right(30)
            .x_label_area_size(36)
            .y_label_area_size(64)
            .build_cartesian_2d((p.f[1]..p.f_max).log_scale(), (ymin..ymax).log_scale())
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("frequency (Hz)")
            .y_desc("PSD ((m/s)^2/Hz)")
            .x_label_formatter(&|x| format!("{x:.0e}"))
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()
            .map_err(e)?;
        chart.draw_series(LineSeries::new(pts, &BLUE)).map_err(e)?.label("Welch, ensemble").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLUE));
        chart
            .draw_series(LineSeries::new(ana, RED.stroke_width(2)))
            .map_err(e)?
            .label("analytic")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], RED));
        chart.configure_series_labels().position(SeriesLabelPosition::LowerLeft).background_style(WHITE).border_style(BLACK).draw().map_err(e)?;
    }
    root.present().map_err(|x| format!("{}: {x}", out.display()))?;
    Ok(())
}

/// Lines of points `(x, y)` with a legend (the report's PRMSE against noise, one line per
/// latency); points whose `y` is not finite (no run ended ok there) are left out.
pub fn lines(path: &Path, title: &str, x_label: &str, y_label: &str, series: &[(String, Vec<(f64, f64)>)]) -> Result<(), String> {
    fonts();
    let finite: Vec<(String, Vec<(f64, f64)>)> = series.iter().map(|(n, v)| (n.clone(), v.iter().copied().filter(|p| p.1.is_finite()).collect())).collect();
    let xs: Vec<f64> = finite.iter().flat_map(|(_, v)| v.iter().map(|p| p.0)).collect();
    let ys: Vec<f64> = finite.iter().flat_map(|(_, v)| v.iter().map(|p| p.1)).collect();
    if ys.is_empty() {
        return Ok(());
    }
    let (x0, x1) = range(&[&xs]);
    let (y0, y1) = range(&[&ys]);
    let root = SVGBackend::new(path, (640, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(10)
        .margin_right(30)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).y_label_formatter(&|v| tick(v)).draw().map_err(e)?;
    for (i, (name, pts)) in finite.iter().enumerate() {
        let c = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
            .map_err(e)?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], c));
        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 3, c.filled()))).map_err(e)?;
    }
    chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.8)).draw().map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}
