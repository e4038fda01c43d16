//! `quadsim wind-series` (the library's series, to compare FMU runs with) and
//! `quadsim wind-psd` (measured ensemble PSD against the analytic Dryden shape, as SVG).

use std::io::Write;
use std::path::Path;

use plotters::prelude::*;
use wind::{Dryden, Mode, Settings};

pub struct WindCase {
    pub settings: Settings,
    pub airspeed: f64,
    pub altitude: f64,
}

/// CSV `time,u,v,w,p,q,r`: row k is the gust after k samples (what the FMU outputs at t = k T).
pub fn write_series(case: &WindCase, seconds: f64, out: &Path) -> Result<(), String> {
    let (mut d, _) = Dryden::new(case.settings, case.airspeed, case.altitude)?;
    let n = (seconds / case.settings.sample_time).round() as usize;
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let io = |e: std::io::Error| format!("{}: {e}", out.display());
    writeln!(w, "time,u,v,w,p,q,r").map_err(io)?;
    for k in 0..=n {
        let g = d.gust().as_array();
        write!(w, "{:?}", k as f64 * case.settings.sample_time).map_err(io)?;
        for x in g {
            write!(w, ",{x:?}").map_err(io)?;
        }
        writeln!(w).map_err(io)?;
        d.advance();
    }
    w.flush().map_err(io)
}

/// Draw the ensemble PSD of u, v, w against the analytic one; returns the band errors.
pub fn plot_psd(case: &WindCase, runs: u64, seconds: f64, out: &Path) -> Result<Vec<(usize, f64, f64, f64)>, String> {
    let samples = (seconds / case.settings.sample_time).round() as usize;
    let (f, psd) = wind::spectrum::ensemble_psd(case.settings, case.airspeed, case.altitude, runs, samples)?;
    let (d, _) = Dryden::new(case.settings, case.airspeed, case.altitude)?;
    let sc = d.scales;
    let mode = case.settings.mode;
    let errors = wind::spectrum::band_errors(mode, &sc, case.airspeed, case.settings.sample_time, &f, &psd);
    crate::plots::fonts();
    let root = SVGBackend::new(out, (1200, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let panels = root.split_evenly((1, 3));
    let fmax = 0.5 / case.settings.sample_time;
    for (i, area) in panels.iter().enumerate() {
        let pts: Vec<(f64, f64)> = f.iter().zip(&psd[i]).skip(1).filter(|(_, p)| **p > 0.0).map(|(a, b)| (*a, *b)).collect();
        let ana: Vec<(f64, f64)> = f.iter().skip(1).map(|&x| (x, wind::spectrum::analytic_psd(mode, &sc, case.airspeed, case.settings.sample_time, x)[i])).collect();
        let ymax = pts.iter().chain(&ana).map(|p| p.1).fold(0.0, f64::max) * 3.0;
        let ymin = ana.last().map(|p| p.1).unwrap_or(1e-12).min(ymax * 1e-9) / 3.0;
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{} ({mode:?} mode)", ["u", "v", "w"][i]), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d((f[1]..fmax).log_scale(), (ymin..ymax).log_scale())
            .map_err(|e| e.to_string())?;
        chart.configure_mesh().x_desc("frequency (Hz)").y_desc("PSD ((m/s)^2/Hz)").x_label_formatter(&|x| format!("{x:.0e}")).y_label_formatter(&|y| format!("{y:.0e}")).draw().map_err(|e| e.to_string())?;
        chart.draw_series(LineSeries::new(pts, &BLUE)).map_err(|e| e.to_string())?.label("Welch, ensemble").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLUE));
        chart.draw_series(LineSeries::new(ana, RED.stroke_width(2))).map_err(|e| e.to_string())?.label("analytic").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], RED));
        chart.configure_series_labels().position(SeriesLabelPosition::LowerLeft).background_style(WHITE).border_style(BLACK).draw().map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(errors)
}

pub fn mode_from_name(name: &str) -> Result<Mode, String> {
    match name {
        "exact" => Ok(Mode::Exact),
        "matlab" => Ok(Mode::Matlab),
        other => Err(format!("unknown wind mode '{other}' (exact or matlab)")),
    }
}
