//! WIND.md §6 on the library: guard, determinism, ensemble moments, Welch band tests, hover.
//! Base case: h = 20 m, W20 = 5 m/s, V = 10 m/s, T = 0.01 s, b = 0.72 m. The full ensembles
//! (32 runs × 600 s) are cheap enough to run in every test run.

use crate::dryden::{guard_ratios, Dryden, Mode, Settings};

const V: f64 = 10.0;
const H: f64 = 20.0;
const RUNS: u64 = 32;
const SAMPLES: usize = 60_000; // 600 s at 100 Hz

fn settings(mode: Mode, seed: u64) -> Settings {
    Settings { mode, seed, ..Settings::default() }
}

fn series(mode: Mode, seed: u64, n: usize) -> Vec<[f64; 6]> {
    let (mut d, _) = Dryden::new(settings(mode, seed), V, H).unwrap();
    (0..n)
        .map(|_| {
            d.advance();
            d.gust().as_array()
        })
        .collect()
}

#[test]
fn stability_guard_rejects_a_long_sample_time_with_a_small_span() {
    let s = Settings { sample_time: 0.1, span: 0.1, ..Settings::default() };
    let err = Dryden::new(s, V, H).unwrap_err();
    assert!(err.contains("stability guard") && err.contains(">= 1"), "{err}");
    // Between 0.25 and 1: accepted with a warning.
    let (_, warnings) = Dryden::new(Settings { sample_time: 0.03, ..Settings::default() }, V, H).unwrap();
    assert!(warnings.iter().any(|w| w.contains("> 0.25")), "{warnings:?}");
    assert!(Dryden::new(Settings { sample_time: 0.0, ..Settings::default() }, V, H).unwrap_err().contains("'T'"));
    assert!(Dryden::new(Settings { span: 0.0, ..Settings::default() }, V, H).unwrap_err().contains("'b'"));
    assert!(Dryden::new(Settings { w20: -1.0, ..Settings::default() }, V, H).unwrap_err().contains("W20"));
    assert!(Dryden::new(Settings::default(), V, 400.0).unwrap_err().contains("1000 ft"));
    // At T = 10 ms and b = 0.72 m, V up to about 17 m/s stays below 0.25.
    let sc = crate::scales::low_altitude(H, 5.0).unwrap();
    assert!(guard_ratios(&sc, 17.0, &Settings::default()).iter().all(|(_, r)| *r <= 0.25));
}

#[test]
fn same_seed_same_series_different_seed_different_series() {
    for mode in [Mode::Exact, Mode::Matlab] {
        let a = series(mode, 7, 5000);
        let b = series(mode, 7, 5000);
        let bits = |s: &[[f64; 6]]| s.iter().flat_map(|g| g.map(f64::to_bits)).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
        let c = series(mode, 8, 5000);
        assert!(a.iter().zip(&c).filter(|(x, y)| x != y).count() > 4990);
        // The streams are independent: u and v are uncorrelated.
        let long = series(mode, 3, 60_000);
        let (su, sv, suv) = long.iter().fold((0.0, 0.0, 0.0), |(a, b, c), g| (a + g[0] * g[0], b + g[1] * g[1], c + g[0] * g[1]));
        assert!((suv / (su * sv).sqrt()).abs() < 0.3);
    }
}

#[test]
fn state_clone_continues_bit_identically() {
    let (mut d, _) = Dryden::new(settings(Mode::Exact, 11), V, H).unwrap();
    for _ in 0..1000 {
        d.advance();
    }
    let mut e = d.clone();
    for _ in 0..1000 {
        d.advance();
        e.advance();
        assert_eq!(d.gust(), e.gust());
    }
}

/// Mean squares of the six channels over the ensemble after a burn-in of 5 L_u / V.
fn ensemble_mean_squares(mode: Mode) -> ([f64; 6], [f64; 6]) {
    let (d, _) = Dryden::new(settings(mode, 0), V, H).unwrap();
    let burn = (5.0 * d.scales.l_u / V / 0.01).round() as usize;
    let mut sum = [0.0; 6];
    let mut n = 0usize;
    for seed in 0..RUNS {
        for g in series(mode, seed, SAMPLES).iter().skip(burn) {
            for i in 0..6 {
                sum[i] += g[i] * g[i];
            }
            n += 1;
        }
    }
    (sum.map(|s| s / n as f64), d.expected_variances())
}

fn check_moments(mode: Mode, formula: [f64; 6]) {
    let (ms, theory) = ensemble_mean_squares(mode);
    let names = ["u", "v", "w", "p", "q", "r"];
    let tol = [0.06, 0.06, 0.03, 0.03, 0.03, 0.03];
    for i in 0..6 {
        if formula[i] > 0.0 {
            // The filters' own stationary variance agrees with the closed-form expectation.
            assert!(((theory[i] - formula[i]) / formula[i]).abs() < 2e-3, "{mode:?} {}: theory {} vs formula {}", names[i], theory[i], formula[i]);
        }
        let ratio = (ms[i] / theory[i]).sqrt();
        eprintln!("{mode:?} {}: RMS / expected = {ratio:.4}", names[i]);
        assert!((ratio - 1.0).abs() < tol[i], "{mode:?} {}: RMS ratio {ratio}", names[i]);
    }
}

#[test]
fn ensemble_rms_matches_the_exact_mode() {
    let sc = crate::scales::low_altitude(H, 5.0).unwrap();
    let b = 0.72;
    let pi = std::f64::consts::PI;
    let sigma_p2 = sc.sigma_w.powi(2) * 0.8 * (pi * sc.l_w / (4.0 * b)).cbrt() * pi * pi / (8.0 * b * sc.l_w);
    check_moments(Mode::Exact, [sc.sigma_u.powi(2), sc.sigma_v.powi(2), sc.sigma_w.powi(2), sigma_p2, 0.0, 0.0]);
}

#[test]
fn ensemble_rms_matches_the_matlab_mode() {
    let sc = crate::scales::low_altitude(H, 5.0).unwrap();
    let t = 0.01;
    let markov = |s: f64, l: f64| s * s / (1.0 - V * t / (2.0 * l));
    let lwb = (sc.l_w * 0.72f64).sqrt();
    let sigma_p = 1.9 * sc.sigma_w / lwb;
    let p = sigma_p * sigma_p / (1.0 - 1.3 * V * t / lwb);
    check_moments(Mode::Matlab, [markov(sc.sigma_u, sc.l_u), markov(sc.sigma_v, sc.l_v), markov(sc.sigma_w, sc.l_w), p, 0.0, 0.0]);
}

fn check_spectra(mode: Mode) {
    let sc = crate::scales::low_altitude(H, 5.0).unwrap();
    let (f, psd) = crate::spectrum::ensemble_psd(settings(mode, 0), V, H, RUNS, SAMPLES).unwrap();
    for (i, lo, db, tol) in crate::spectrum::band_errors(mode, &sc, V, 0.01, &f, &psd) {
        eprintln!("{mode:?} {} band from {lo:.4} Hz: {db:+.3} dB (tolerance {tol})", ["u", "v", "w"][i]);
        assert!(db.abs() < tol, "{mode:?} channel {i} band from {lo} Hz: {db:+.3} dB");
    }
}

#[test]
fn welch_bands_match_the_exact_spectra() {
    check_spectra(Mode::Exact);
}

#[test]
fn welch_bands_match_the_matlab_spectra() {
    check_spectra(Mode::Matlab);
}

#[test]
fn a_model_with_sigma_off_by_10_percent_fails_the_moment_test() {
    let (ms, theory) = ensemble_mean_squares(Mode::Exact);
    for i in [0, 1, 2] {
        let ratio = (ms[i] * 1.1 * 1.1 / theory[i]).sqrt();
        assert!((ratio - 1.0).abs() > [0.06, 0.06, 0.03][i], "channel {i}: a 10% error would pass ({ratio})");
    }
}

#[test]
fn hover_freezes_at_zero_airspeed() {
    for mode in [Mode::Exact, Mode::Matlab] {
        let (mut d, _) = Dryden::new(settings(mode, 5), 0.0, H).unwrap();
        for _ in 0..1000 {
            d.advance();
        }
        assert_eq!(d.gust().as_array(), [0.0; 6]);
    }
}

#[test]
fn exact_two_lag_block_matches_the_closed_form() {
    // WIND.md's closed form of the v/w sampling against the Van Loan discretisation.
    let (tau, t) = (2.0f64, 0.01);
    let a = t / tau;
    let e2 = (-2.0 * a).exp();
    let q = nalgebra::Matrix2::new(
        (1.0 - e2) / 2.0,
        (1.0 - e2 * (1.0 + 2.0 * a)) / 4.0,
        (1.0 - e2 * (1.0 + 2.0 * a)) / 4.0,
        (1.0 - e2 * (1.0 + 2.0 * a + 2.0 * a * a)) / 4.0,
    ) / tau;
    let am = nalgebra::Matrix3::new(-1.0 / tau, 0.0, 0.0, 1.0 / tau, -1.0 / tau, 0.0, 0.0, 0.0, -1.0);
    let (phi, qd) = super::dryden::van_loan_for_tests(&am, &nalgebra::Vector3::new(1.0 / tau, 0.0, 0.0), t);
    let e = (-a).exp();
    assert!((phi.fixed_view::<2, 2>(0, 0) - nalgebra::Matrix2::new(e, 0.0, a * e, e)).abs().max() < 1e-14);
    assert!((qd.fixed_view::<2, 2>(0, 0) - q).abs().max() < 1e-12 * q.abs().max() * 1e3, "{qd} vs {q}");
}
