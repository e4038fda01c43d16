//! Welch power spectral density (Hann window, 50% overlap, one-sided, per Hz; the scaling of
//! `scipy.signal.welch(..., scaling="density")`) and the analytic Dryden shapes it is
//! compared with (WIND.md §2, §6).

use rustfft::{num_complex::Complex, FftPlanner};

/// Accumulates Welch segments of many series of the same length and rate.
pub struct Welch {
    nperseg: usize,
    fs: f64,
    window: Vec<f64>,
    sum: Vec<f64>,
    segments: usize,
    fft: std::sync::Arc<dyn rustfft::Fft<f64>>,
    buf: Vec<Complex<f64>>,
}

impl Welch {
    pub fn new(nperseg: usize, fs: f64) -> Self {
        let window: Vec<f64> = (0..nperseg).map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / nperseg as f64).cos()).collect();
        Welch {
            nperseg,
            fs,
            window,
            sum: vec![0.0; nperseg / 2 + 1],
            segments: 0,
            fft: FftPlanner::new().plan_fft_forward(nperseg),
            buf: vec![Complex::new(0.0, 0.0); nperseg],
        }
    }

    /// Add every 50%-overlapping segment of `x` (each segment's mean removed, as scipy does).
    pub fn add(&mut self, x: &[f64]) {
        let n = self.nperseg;
        let mut start = 0;
        while start + n <= x.len() {
            let seg = &x[start..start + n];
            let mean = seg.iter().sum::<f64>() / n as f64;
            for i in 0..n {
                self.buf[i] = Complex::new((seg[i] - mean) * self.window[i], 0.0);
            }
            self.fft.process(&mut self.buf);
            for (k, s) in self.sum.iter_mut().enumerate() {
                *s += self.buf[k].norm_sqr();
            }
            self.segments += 1;
            start += n / 2;
        }
    }

    /// `(frequencies in Hz, PSD in unit²/Hz)` averaged over all segments added.
    pub fn psd(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.nperseg;
        let scale = 1.0 / (self.fs * self.window.iter().map(|w| w * w).sum::<f64>() * self.segments.max(1) as f64);
        let f = (0..=n / 2).map(|k| k as f64 * self.fs / n as f64).collect();
        let p = self.sum.iter().enumerate().map(|(k, s)| s * scale * if k == 0 || k == n / 2 { 1.0 } else { 2.0 }).collect();
        (f, p)
    }

    pub fn segments(&self) -> usize {
        self.segments
    }
}

/// First-order (Markov) spectrum per Hz: `G(f) = 2 pi Phi(2 pi f)`,
/// `Phi(w) = sigma² (2 L/(pi V)) / (1 + (L w/V)²)` (Dryden u, and the `matlab` mode's v, w).
pub fn first_order(sigma2: f64, l: f64, v: f64, f: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * f;
    2.0 * std::f64::consts::PI * sigma2 * (2.0 * l / (std::f64::consts::PI * v)) / (1.0 + (l * w / v).powi(2))
}

/// Dryden second-order spectrum per Hz (v, w): `Phi = sigma² (L/(pi V)) (1 + 3 (L w/V)²)/(1 + (L w/V)²)²`.
pub fn second_order(sigma2: f64, l: f64, v: f64, f: f64) -> f64 {
    let x = (l * 2.0 * std::f64::consts::PI * f / v).powi(2);
    2.0 * std::f64::consts::PI * sigma2 * (l / (std::f64::consts::PI * v)) * (1.0 + 3.0 * x) / (1.0 + x).powi(2)
}

/// Power in `[lo, hi]` Hz of a sampled PSD (rectangle rule on the bins inside the band).
pub fn band_power(freqs: &[f64], psd: &[f64], lo: f64, hi: f64) -> f64 {
    let df = freqs[1] - freqs[0];
    freqs.iter().zip(psd).filter(|(f, _)| **f >= lo && **f <= hi).map(|(_, p)| p * df).sum()
}

/// The same band of an analytic PSD, on the same bins.
pub fn band_power_of(freqs: &[f64], lo: f64, hi: f64, g: impl Fn(f64) -> f64) -> f64 {
    let df = freqs[1] - freqs[0];
    freqs.iter().filter(|f| **f >= lo && **f <= hi).map(|&f| g(f) * df).sum()
}

/// Ensemble Welch PSD of u, v, w over `runs` seeds (0..runs) of `samples` samples each.
pub fn ensemble_psd(settings: crate::Settings, airspeed: f64, altitude: f64, runs: u64, samples: usize) -> Result<(Vec<f64>, [Vec<f64>; 3]), String> {
    let fs = 1.0 / settings.sample_time;
    let mut welch: Vec<Welch> = (0..3).map(|_| Welch::new(1 << 15, fs)).collect();
    let mut buf = vec![vec![0.0; samples]; 3];
    for seed in 0..runs {
        let (mut d, _) = crate::Dryden::new(crate::Settings { seed, ..settings }, airspeed, altitude)?;
        for k in 0..samples {
            d.advance();
            let g = d.gust();
            buf[0][k] = g.u;
            buf[1][k] = g.v;
            buf[2][k] = g.w;
        }
        for (w, x) in welch.iter_mut().zip(&buf) {
            w.add(x);
        }
    }
    let f = welch[0].psd().0;
    Ok((f, std::array::from_fn(|i| welch[i].psd().1)))
}

/// The analytic PSD (per Hz) of u, v, w that the mode should produce at `f`.
pub fn analytic_psd(mode: crate::Mode, s: &crate::scales::Scales, airspeed: f64, sample_time: f64, f: f64) -> [f64; 3] {
    let ch = [(s.l_u, s.sigma_u), (s.l_v, s.sigma_v), (s.l_w, s.sigma_w)];
    std::array::from_fn(|i| {
        let (l, sigma) = ch[i];
        match (mode, i) {
            (crate::Mode::Matlab, _) => first_order(sigma * sigma / (1.0 - airspeed * sample_time / (2.0 * l)), l, airspeed, f),
            (crate::Mode::Exact, 0) => first_order(sigma * sigma, l, airspeed, f),
            (crate::Mode::Exact, _) => second_order(sigma * sigma, l, airspeed, f),
        }
    })
}

/// WIND.md §6.4 bands of u, v, w: `(channel, band low edge, error dB, tolerance dB)`.
pub fn band_errors(
    mode: crate::Mode,
    s: &crate::scales::Scales,
    airspeed: f64,
    sample_time: f64,
    f: &[f64],
    psd: &[Vec<f64>; 3],
) -> Vec<(usize, f64, f64, f64)> {
    let mut out = Vec::new();
    for (i, l) in [s.l_u, s.l_v, s.l_w].into_iter().enumerate() {
        let fc = airspeed / (2.0 * std::f64::consts::PI * l);
        let bands = [(fc / 2.0, fc, 2.0), (fc, 4.0 * fc, 1.0), (4.0 * fc, 20.0 * fc, 0.5), (20.0 * fc, (100.0 * fc).min(0.1 / sample_time), 0.3)];
        for (lo, hi, tol) in bands {
            let analytic = band_power_of(f, lo, hi, |x| analytic_psd(mode, s, airspeed, sample_time, x)[i]);
            out.push((i, lo, 10.0 * (band_power(f, &psd[i], lo, hi) / analytic).log10(), tol));
        }
    }
    out
}
