//! Plots of a run (SVG, with plotters): the 3D trajectory against the reference, position and
//! attitude tracking over time, and the control inputs with their limits. Each plot is drawn
//! only when the scenario's `[metrics]` names the variables it needs.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::scenario::MetricsSpec;
use crate::sim::Outcome;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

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

/// One panel: `lines` = (label, values, colour, thin), plus horizontal limit lines (red).
fn panel(area: &Area<'_>, t: &[f64], title: &str, unit: &str, lines: &[(&str, Vec<f64>, RGBColor, bool)], limits: &[f64]) -> Result<(), String> {
    let mut all: Vec<&[f64]> = lines.iter().map(|l| l.1.as_slice()).collect();
    all.push(limits);
    let (lo, hi) = range(&all);
    let (t0, t1) = (t.first().copied().unwrap_or(0.0), t.last().copied().unwrap_or(1.0).max(t.first().copied().unwrap_or(0.0) + 1e-9));
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(e)?;
    chart.configure_mesh().x_desc("t (s)").y_desc(unit).draw().map_err(e)?;
    for (label, v, colour, dashed) in lines {
        let k = stride(t.len());
        let pts = t.iter().copied().zip(v.iter().copied()).step_by(k);
        // references thin, the vehicle thick (solid lines: a dashed series is one SVG element per dash)
        let style = colour.stroke_width(if *dashed { 1 } else { 2 });
        let c = *colour;
        chart
            .draw_series(LineSeries::new(pts, style))
            .map_err(e)?
            .label(*label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], c));
    }
    for &l in limits {
        chart.draw_series(LineSeries::new([(t0, l), (t1, l)], RED.stroke_width(1))).map_err(e)?;
    }
    chart.configure_series_labels().position(SeriesLabelPosition::UpperRight).background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e)?;
    Ok(())
}

fn column(o: &Outcome, name: &str, scale: f64) -> Vec<f64> {
    o.series.get(name).map(|v| v.iter().map(|x| x * scale).collect()).unwrap_or_default()
}

/// Draw every plot the metrics spec allows; returns the files written.
pub fn run_plots(o: &Outcome, m: &MetricsSpec, out: &Path) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    let t = &o.series.time;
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
                panel(area, t, &format!("position {}", axes[i]), "m", &lines, &[])?;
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
                panel(area, t, names[i], "deg", &lines, &[])?;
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
                let limits: Vec<f64> = m.input_min.get(i).into_iter().chain(m.input_max.get(i)).copied().collect();
                let name = m.inputs[i].as_str();
                panel(area, t, name, "N or N.m", &[(name, column(o, name, 1.0), BLUE, false)], &limits)?;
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
            root.fill(&WHITE).map_err(e)?;
            let mut chart = ChartBuilder::on(&root)
                .caption("trajectory", ("sans-serif", 18))
                .margin(20)
                .build_cartesian_3d(xr.0..xr.1, zr.0..zr.1, yr.0..yr.1)
                .map_err(e)?;
            chart.with_projection(|mut pb| {
                pb.pitch = 0.5;
                pb.yaw = 0.6;
                pb.scale = 0.8;
                pb.into_matrix()
            });
            chart.configure_axes().draw().map_err(e)?;
            let pts = |v: &[Vec<f64>]| (0..v[0].len()).step_by(stride(v[0].len())).map(|k| (v[0][k], v[2][k], v[1][k])).collect::<Vec<_>>();
            chart
                .draw_series(LineSeries::new(pts(&p), BLUE.stroke_width(2)))
                .map_err(e)?
                .label("vehicle (x, y, z)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLUE));
            if r.len() == 3 {
                chart
                    .draw_series(LineSeries::new(pts(&r), BLACK.stroke_width(1)))
                    .map_err(e)?
                    .label("reference")
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLACK));
            }
            chart.configure_series_labels().position(SeriesLabelPosition::UpperLeft).background_style(WHITE).border_style(BLACK).draw().map_err(e)?;
            root.present().map_err(e)?;
        }
        written.push(path);
    }
    Ok(written)
}
