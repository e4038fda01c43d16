//! `quadsim wind-series` (the library's series, to compare FMU runs with) and the data of
//! `quadsim wind-psd` (measured ensemble PSD against the analytic Dryden shape; the plot is
//! quadsim's).

use std::io::Write;
use std::path::Path;

use wind::Dryden;
pub use wind::{Mode, Settings};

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

/// The ensemble Welch PSD of u, v, w against the analytic shape of the mode (WIND.md tests,
/// MODEL.md §5), on the frequencies `f` (Hz), with the band errors (band, lower edge, upper
/// edge, error in dB).
pub struct Psd {
    pub mode: Mode,
    pub f: Vec<f64>,
    pub measured: [Vec<f64>; 3],
    pub analytic: [Vec<f64>; 3],
    pub errors: Vec<(usize, f64, f64, f64)>,
    /// Nyquist frequency (Hz).
    pub f_max: f64,
}

/// Measure the PSD over `runs` seeds of `seconds` each.
pub fn psd(case: &WindCase, runs: u64, seconds: f64) -> Result<Psd, String> {
    let samples = (seconds / case.settings.sample_time).round() as usize;
    let (f, measured) = wind::spectrum::ensemble_psd(case.settings, case.airspeed, case.altitude, runs, samples)?;
    let (d, _) = Dryden::new(case.settings, case.airspeed, case.altitude)?;
    let sc = d.scales;
    let mode = case.settings.mode;
    let errors = wind::spectrum::band_errors(mode, &sc, case.airspeed, case.settings.sample_time, &f, &measured);
    let analytic: [Vec<f64>; 3] =
        std::array::from_fn(|i| f.iter().map(|&x| wind::spectrum::analytic_psd(mode, &sc, case.airspeed, case.settings.sample_time, x)[i]).collect());
    Ok(Psd { mode, f, measured, analytic, errors, f_max: 0.5 / case.settings.sample_time })
}

pub fn mode_from_name(name: &str) -> Result<Mode, String> {
    match name {
        "exact" => Ok(Mode::Exact),
        "matlab" => Ok(Mode::Matlab),
        other => Err(format!("unknown wind mode '{other}' (exact or matlab)")),
    }
}
