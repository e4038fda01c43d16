//! The discrete Dryden turbulence filters (WIND.md §2–§4), both modes, seeded.
//!
//! **`Matlab`** — Simulink's discrete block (forward Euler of each continuous filter):
//! ```text
//! u[k+1] = (1 - V T/L_u) u[k] + sqrt(2 V T/L_u) sigma_u eta1        (v, w likewise)
//! p[k+1] = (1 - 2.6 V T/sqrt(L_w b)) p[k] + sqrt(5.2 V T/sqrt(L_w b)) sigma_p eta4,
//!          sigma_p = 1.9 sigma_w / sqrt(L_w b)
//! q[k+1] = (1 - pi V T/(4b)) q[k] + s_q (pi/(4b)) (w[k+1] - w[k])
//! r[k+1] = (1 - pi V T/(3b)) r[k] + s_r (pi/(3b)) (v[k+1] - v[k])
//! ```
//! **`Exact`** — the MIL-F-8785C spectra sampled exactly. u and p are first-order
//! (`a = exp(-T/tau)`, `x+ = a x + sigma sqrt(1 - a²) eta`; p with `tau_p = 4b/(pi V)` and
//! `sigma_p² = sigma_w² 0.8 (pi L_w/(4b))^(1/3) pi²/(8 b L_w)`, the integral of Phi_p). v and w
//! are the second-order Dryden filter as two cascaded lags `x1' = (xi - x1)/tau`,
//! `x2' = (x1 - x2)/tau` (`tau = L/V`, xi unit white noise), output
//! `y = sigma sqrt(tau) (sqrt(3) x1 + (1 - sqrt(3)) x2)`. The rate filters
//! `H_q = (s_q s/V)/(1 + tau_q s) H_w`, `tau_q = 4b/(pi V)` (and r with `3b`, from v) are one
//! more state `x3' = (y - x3)/tau_q`, `q = s_q (y - x3)/(V tau_q)`; each three-state block is
//! discretised exactly at initialisation by Van Loan's method (`Phi`, `Q_d`, Cholesky of `Q_d`).
//!
//! Noise: four xoshiro256++ streams (u, v/r, w/q, p), the k-th being the seeded generator
//! jumped k times (non-overlapping 2^128-long subsequences); standard normals from
//! `rand_distr::StandardNormal` (ziggurat). Same seed, same series, on every machine.

use nalgebra::{Matrix3, SMatrix, Vector3};
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::rand_core::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

use crate::scales::{low_altitude, Scales};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Exact,
    Matlab,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    pub mode: Mode,
    /// Mean wind at 20 ft, W20 (m/s).
    pub w20: f64,
    /// Multiplies every intensity (1).
    pub intensity_scale: f64,
    /// Vehicle span b (m).
    pub span: f64,
    /// Sample time T (s).
    pub sample_time: f64,
    /// +1 for the "+q -r" variant (default), -1 for "-q +r".
    pub sign_q: f64,
    pub seed: u64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { mode: Mode::Exact, w20: 5.0, intensity_scale: 1.0, span: 0.72, sample_time: 0.01, sign_q: 1.0, seed: 0 }
    }
}

/// One sample of turbulence in the turbulence axes: velocities (m/s), rates (rad/s).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Gust {
    pub u: f64,
    pub v: f64,
    pub w: f64,
    pub p: f64,
    pub q: f64,
    pub r: f64,
}

impl Gust {
    pub fn as_array(&self) -> [f64; 6] {
        [self.u, self.v, self.w, self.p, self.q, self.r]
    }
}

/// Exactly sampled three-state block (v with r, or w with q).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Block {
    phi: Matrix3<f64>,
    chol: Matrix3<f64>,
    /// Output weights of the gust y = c1 x1 + c2 x2.
    c: [f64; 2],
    /// Rate gain s / (V tau_rate).
    k_rate: f64,
}

// one per generator: the size difference of the variants does not matter
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum Filters {
    /// V = 0: the frozen field no longer convects past the vehicle; the gust holds its
    /// value (0 when the generator starts at V = 0).
    Frozen(Gust),
    Matlab {
        a: [f64; 4],
        g: [f64; 4],
        a_q: f64,
        k_q: f64,
        a_r: f64,
        k_r: f64,
    },
    Exact {
        a_u: f64,
        g_u: f64,
        a_p: f64,
        g_p: f64,
        v: Block,
        w: Block,
    },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum State {
    Matlab { uvwp: [f64; 4], q: f64, r: f64 },
    Exact { u: f64, p: f64, v: Vector3<f64>, w: Vector3<f64> },
}

/// Ratios of the stability guard (WIND.md §3) with their names.
pub fn guard_ratios(s: &Scales, airspeed: f64, settings: &Settings) -> [(&'static str, f64); 6] {
    let (v, t, b) = (airspeed, settings.sample_time, settings.span);
    [
        ("V T / L_u", v * t / s.l_u),
        ("V T / L_v", v * t / s.l_v),
        ("V T / L_w", v * t / s.l_w),
        ("2.6 V T / sqrt(L_w b)", 2.6 * v * t / (s.l_w * b).sqrt()),
        ("pi V T / (4 b)", std::f64::consts::PI * v * t / (4.0 * b)),
        ("pi V T / (3 b)", std::f64::consts::PI * v * t / (3.0 * b)),
    ]
}

/// `(Phi, Q_d)` of `x' = A x + B xi` (unit white noise) over `t`, by Van Loan's method.
fn van_loan(a: &Matrix3<f64>, b: &Vector3<f64>, t: f64) -> (Matrix3<f64>, Matrix3<f64>) {
    let mut m = SMatrix::<f64, 6, 6>::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-a * t));
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(b * b.transpose() * t));
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&(a.transpose() * t));
    let e = m.exp();
    let phi = e.fixed_view::<3, 3>(3, 3).transpose();
    let q = phi * e.fixed_view::<3, 3>(0, 3);
    (phi, (q + q.transpose()) * 0.5)
}

fn block(sigma: f64, l: f64, airspeed: f64, tau_rate: f64, sign: f64, t: f64) -> Result<Block, String> {
    let tau = l / airspeed;
    let c = [sigma * tau.sqrt() * 3f64.sqrt(), sigma * tau.sqrt() * (1.0 - 3f64.sqrt())];
    let a = Matrix3::new(-1.0 / tau, 0.0, 0.0, 1.0 / tau, -1.0 / tau, 0.0, c[0] / tau_rate, c[1] / tau_rate, -1.0 / tau_rate);
    let (phi, q) = van_loan(&a, &Vector3::new(1.0 / tau, 0.0, 0.0), t);
    let chol = q.cholesky().ok_or_else(|| format!("exact discretisation failed: Q_d not positive definite (tau = {tau} s, T = {t} s)"))?.l();
    Ok(Block { phi, chol, c, k_rate: sign / (airspeed * tau_rate) })
}

/// Stationary covariance of `x+ = Phi x + w`, `E[w w^T] = Q`, by the doubling iteration.
pub fn stationary_covariance<const N: usize>(phi: &SMatrix<f64, N, N>, q: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let (mut p, mut a) = (*q, *phi);
    for _ in 0..64 {
        p += a * p * a.transpose();
        a = a * a;
    }
    p
}

/// The Dryden generator: settings, coefficients for the current (V, h), filter and noise state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Dryden {
    pub settings: Settings,
    pub scales: Scales,
    /// Convection speed and altitude the coefficients were computed for.
    pub airspeed: f64,
    pub altitude: f64,
    filters: Filters,
    state: State,
    rngs: [Xoshiro256PlusPlus; 4],
}

impl Dryden {
    /// A generator at rest (all states 0). Errors name the parameter at fault.
    pub fn new(settings: Settings, airspeed: f64, altitude: f64) -> Result<(Dryden, Vec<String>), String> {
        if !(settings.sample_time > 0.0) {
            return Err(format!("sample time 'T' must be > 0 s, got {}", settings.sample_time));
        }
        if !(settings.span > 0.0) {
            return Err(format!("span 'b' must be > 0 m, got {}", settings.span));
        }
        if !(settings.intensity_scale >= 0.0) {
            return Err(format!("'intensity_scale' must be >= 0, got {}", settings.intensity_scale));
        }
        let mut base = Xoshiro256PlusPlus::seed_from_u64(settings.seed);
        let rngs = std::array::from_fn(|_| {
            let r = base.clone();
            base.jump();
            r
        });
        let state = match settings.mode {
            Mode::Matlab => State::Matlab { uvwp: [0.0; 4], q: 0.0, r: 0.0 },
            Mode::Exact => State::Exact { u: 0.0, p: 0.0, v: Vector3::zeros(), w: Vector3::zeros() },
        };
        let scales = low_altitude(altitude, settings.w20)?;
        let mut d = Dryden { settings, scales, airspeed, altitude, filters: Filters::Frozen(Gust::default()), state, rngs };
        let warnings = d.retune(airspeed, altitude)?;
        Ok((d, warnings))
    }

    /// Recompute the coefficients for a new convection speed and altitude (filter states kept).
    /// Returns warnings (a guard ratio above 0.25); an unstable ratio (>= 1) is an error.
    pub fn retune(&mut self, airspeed: f64, altitude: f64) -> Result<Vec<String>, String> {
        if !(airspeed >= 0.0) {
            return Err(format!("convection speed V must be >= 0 m/s, got {airspeed}"));
        }
        let s = &self.settings;
        let mut sc = low_altitude(altitude, s.w20)?;
        let k = s.intensity_scale;
        sc.sigma_u *= k;
        sc.sigma_v *= k;
        sc.sigma_w *= k;
        let mut warnings = Vec::new();
        for (name, ratio) in guard_ratios(&sc, airspeed, s) {
            if ratio >= 1.0 {
                return Err(format!(
                    "stability guard: {name} = {ratio:.3} >= 1 (V = {airspeed} m/s, T = {} s, b = {} m, h = {altitude} m): reduce T or V, or increase the span",
                    s.sample_time, s.span
                ));
            }
            if ratio > 0.25 {
                warnings.push(format!("{name} = {ratio:.3} > 0.25: the discrete turbulence loses accuracy"));
            }
        }
        let (t, b, v) = (s.sample_time, s.span, airspeed);
        let pi = std::f64::consts::PI;
        self.filters = if v == 0.0 {
            Filters::Frozen(self.gust())
        } else if sc.sigma_w == 0.0 {
            // no turbulence (W20 = 0 or intensity_scale = 0): every intensity is 0, the gust is
            // 0 (the exact discretisation would have no noise to factor)
            Filters::Frozen(Gust::default())
        } else {
            match s.mode {
                Mode::Matlab => {
                    let lwb = (sc.l_w * b).sqrt();
                    let sigma_p = 1.9 * sc.sigma_w / lwb;
                    let c = [v * t / sc.l_u, v * t / sc.l_v, v * t / sc.l_w, 2.6 * v * t / lwb];
                    let sig = [sc.sigma_u, sc.sigma_v, sc.sigma_w, sigma_p];
                    Filters::Matlab {
                        a: c.map(|c| 1.0 - c),
                        g: std::array::from_fn(|i| (2.0 * c[i]).sqrt() * sig[i]),
                        a_q: 1.0 - pi * v * t / (4.0 * b),
                        k_q: s.sign_q * pi / (4.0 * b),
                        a_r: 1.0 - pi * v * t / (3.0 * b),
                        k_r: -s.sign_q * pi / (3.0 * b),
                    }
                }
                Mode::Exact => {
                    let a_u = (-v * t / sc.l_u).exp();
                    let tau_p = 4.0 * b / (pi * v);
                    let sigma_p = (sc.sigma_w.powi(2) * 0.8 * (pi * sc.l_w / (4.0 * b)).cbrt() * pi * pi / (8.0 * b * sc.l_w)).sqrt();
                    let a_p = (-t / tau_p).exp();
                    Filters::Exact {
                        a_u,
                        g_u: sc.sigma_u * (1.0 - a_u * a_u).sqrt(),
                        a_p,
                        g_p: sigma_p * (1.0 - a_p * a_p).sqrt(),
                        v: block(sc.sigma_v, sc.l_v, v, 3.0 * b / (pi * v), -s.sign_q, t)?,
                        w: block(sc.sigma_w, sc.l_w, v, 4.0 * b / (pi * v), s.sign_q, t)?,
                    }
                }
            }
        };
        self.scales = sc;
        self.airspeed = airspeed;
        self.altitude = altitude;
        Ok(warnings)
    }

    /// Continue from a stored generator (a deserialized FMU state): `self` was built from the
    /// same settings; it takes the stored convection speed and altitude (checked, and the
    /// coefficients recomputed for them, not trusted), the filter states (finite, of this mode)
    /// and the noise generators.
    pub fn resume(&mut self, stored: &Dryden) -> Result<(), String> {
        if !(stored.airspeed.is_finite() && stored.altitude.is_finite()) {
            return Err(format!("stored state: convection speed {} or altitude {} is not finite", stored.airspeed, stored.altitude));
        }
        self.retune(stored.airspeed, stored.altitude)?;
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        self.state = match (&self.state, &stored.state) {
            (State::Matlab { .. }, State::Matlab { uvwp, q, r }) if finite(uvwp) && finite(&[*q, *r]) => stored.state.clone(),
            (State::Exact { .. }, State::Exact { u, p, v, w }) if finite(&[*u, *p]) && finite(v.as_slice()) && finite(w.as_slice()) => stored.state.clone(),
            _ => return Err("stored state: the turbulence filter state is of the other mode or not finite".into()),
        };
        if let (Filters::Frozen(_), Filters::Frozen(g)) = (&self.filters, &stored.filters) {
            if !finite(&g.as_array()) {
                return Err("stored state: the held gust is not finite".into());
            }
            self.filters = Filters::Frozen(*g);
        }
        self.rngs = stored.rngs.clone();
        Ok(())
    }

    /// The current sample.
    pub fn gust(&self) -> Gust {
        match (&self.filters, &self.state) {
            (Filters::Frozen(g), _) => *g,
            (Filters::Matlab { .. }, State::Matlab { uvwp, q, r }) => Gust { u: uvwp[0], v: uvwp[1], w: uvwp[2], p: uvwp[3], q: *q, r: *r },
            (Filters::Exact { v: bv, w: bw, .. }, State::Exact { u, p, v, w }) => {
                let yv = bv.c[0] * v.x + bv.c[1] * v.y;
                let yw = bw.c[0] * w.x + bw.c[1] * w.y;
                Gust { u: *u, v: yv, w: yw, p: *p, q: bw.k_rate * (yw - w.z), r: bv.k_rate * (yv - v.z) }
            }
            _ => unreachable!("filters and state are built for the same mode"),
        }
    }

    /// Advance one sample period T.
    pub fn advance(&mut self) {
        let normal = |r: &mut Xoshiro256PlusPlus| -> f64 { StandardNormal.sample(r) };
        match (&self.filters, &mut self.state) {
            (Filters::Frozen(_), _) => {}
            (Filters::Matlab { a, g, a_q, k_q, a_r, k_r }, State::Matlab { uvwp, q, r }) => {
                let old = *uvwp;
                for i in 0..4 {
                    uvwp[i] = a[i] * old[i] + g[i] * normal(&mut self.rngs[i]);
                }
                *q = a_q * *q + k_q * (uvwp[2] - old[2]);
                *r = a_r * *r + k_r * (uvwp[1] - old[1]);
            }
            (Filters::Exact { a_u, g_u, a_p, g_p, v: bv, w: bw }, State::Exact { u, p, v, w }) => {
                *u = a_u * *u + g_u * normal(&mut self.rngs[0]);
                let ev = Vector3::new(normal(&mut self.rngs[1]), normal(&mut self.rngs[1]), normal(&mut self.rngs[1]));
                *v = bv.phi * *v + bv.chol * ev;
                let ew = Vector3::new(normal(&mut self.rngs[2]), normal(&mut self.rngs[2]), normal(&mut self.rngs[2]));
                *w = bw.phi * *w + bw.chol * ew;
                *p = a_p * *p + g_p * normal(&mut self.rngs[3]);
            }
            _ => unreachable!("filters and state are built for the same mode"),
        }
    }

    /// Stationary variances of (u, v, w, p, q, r) that this mode's recursion should produce.
    pub fn expected_variances(&self) -> [f64; 6] {
        match &self.filters {
            Filters::Frozen(_) => [0.0; 6],
            Filters::Matlab { a, g, a_q, k_q, a_r, k_r } => {
                let ar1 = |i: usize| g[i] * g[i] / (1.0 - a[i] * a[i]);
                let rate = |i: usize, a_x: f64, k: f64| {
                    let phi = nalgebra::Matrix2::new(a[i], 0.0, k * (a[i] - 1.0), a_x);
                    let gv = nalgebra::Vector2::new(g[i], k * g[i]);
                    stationary_covariance(&phi, &(gv * gv.transpose()))[(1, 1)]
                };
                [ar1(0), ar1(1), ar1(2), ar1(3), rate(2, *a_q, *k_q), rate(1, *a_r, *k_r)]
            }
            Filters::Exact { g_u, a_u, g_p, a_p, v, w } => {
                let cov = |b: &Block| stationary_covariance(&b.phi, &(b.chol * b.chol.transpose()));
                let out = |b: &Block| {
                    let p = cov(b);
                    let cy = Vector3::new(b.c[0], b.c[1], 0.0);
                    let cr = Vector3::new(b.c[0], b.c[1], -1.0) * b.k_rate;
                    ((cy.transpose() * p * cy)[0], (cr.transpose() * p * cr)[0])
                };
                let (vv, rr) = out(v);
                let (ww, qq) = out(w);
                [g_u * g_u / (1.0 - a_u * a_u), vv, ww, g_p * g_p / (1.0 - a_p * a_p), qq, rr]
            }
        }
    }
}

#[cfg(test)]
pub(crate) fn van_loan_for_tests(a: &Matrix3<f64>, b: &Vector3<f64>, t: f64) -> (Matrix3<f64>, Matrix3<f64>) {
    van_loan(a, b, t)
}
