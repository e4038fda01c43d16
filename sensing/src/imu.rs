//! An inertial sensor triad (three axes of an accelerometer or a gyroscope) as a MEMS part's
//! datasheet describes it, sampled once per sample period `dt`:
//!
//! `y_k = quantise(saturate((1 + s) x_k + b_k + n_k))`, per axis, with
//! - `n_k ~ N(0, N² / dt)`: white noise of density `N` (unit/√Hz), so that the Allan deviation
//!   at τ is `N / √τ` (at τ = 1 s: `N`);
//! - `b_{k+1} = b_k + K √dt w_k`, `w_k ~ N(0, 1)`: the bias random walk of density `K`
//!   (unit/s/√Hz), whose Allan deviation grows as `K √(τ / 3)`; `b_0 ~ N(0, B²)`, the turn-on
//!   bias;
//! - `s ~ N(0, S²)`, drawn at turn-on: the scale-factor error;
//! - saturation at `±range` and rounding to the resolution (one LSB of the converter).
//!
//! `x_k` is whatever the caller samples: a rate at the sample time or a mean over the interval
//! (the sensors FMU measures both with the same draw, docs/MODEL.md §12). Every draw comes from
//! the triad's own seeded stream, so a run is deterministic per seed and the whole triad is its
//! state.

use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// The error figures of one triad (the same for its three axes).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TriadSpec {
    /// White-noise density N (unit/√Hz).
    pub noise_density: f64,
    /// Bias random-walk density K (unit/s/√Hz).
    pub bias_walk: f64,
    /// Standard deviation of the turn-on bias (unit).
    pub turn_on_bias: f64,
    /// Standard deviation of the scale-factor error (1).
    pub scale_error: f64,
    /// Saturation: outputs are clamped to ±range (unit).
    pub range: f64,
    /// One LSB (unit); 0: no quantisation.
    pub resolution: f64,
}

impl TriadSpec {
    /// The spec with every random error figure multiplied by `k` (range and resolution kept).
    pub fn scaled(self, k: f64) -> TriadSpec {
        TriadSpec {
            noise_density: k * self.noise_density,
            bias_walk: k * self.bias_walk,
            turn_on_bias: k * self.turn_on_bias,
            scale_error: k * self.scale_error,
            ..self
        }
    }

    /// Every figure finite and non-negative, the range positive; `name` names the triad.
    pub fn validated(self, name: &str) -> Result<TriadSpec, String> {
        let figures = [
            ("noise_density", self.noise_density),
            ("bias_walk", self.bias_walk),
            ("turn_on_bias", self.turn_on_bias),
            ("scale_error", self.scale_error),
            ("resolution", self.resolution),
        ];
        for (key, v) in figures {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("'{name}_{key}' must be a finite number >= 0, got {v}"));
            }
        }
        if !(self.range.is_finite() && self.range > 0.0) {
            return Err(format!("'{name}_range' must be a finite number > 0, got {}", self.range));
        }
        Ok(self)
    }
}

fn normal(rng: &mut Xoshiro256PlusPlus) -> f64 {
    StandardNormal.sample(rng)
}

/// One triad in operation: its draws so far and its stream.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Triad {
    spec: TriadSpec,
    dt: f64,
    scale: [f64; 3],
    bias: [f64; 3],
    noise: [f64; 3],
    rng: Xoshiro256PlusPlus,
}

impl Triad {
    /// Turn the triad on: draw the scale errors, the turn-on biases and the first sample's noise.
    pub fn new(spec: TriadSpec, dt: f64, mut rng: Xoshiro256PlusPlus) -> Triad {
        let scale = std::array::from_fn(|_| spec.scale_error * normal(&mut rng));
        let bias = std::array::from_fn(|_| spec.turn_on_bias * normal(&mut rng));
        let mut t = Triad { spec, dt, scale, bias, noise: [0.0; 3], rng };
        t.draw_noise();
        t
    }

    fn draw_noise(&mut self) {
        let sd = self.spec.noise_density / self.dt.sqrt();
        for n in &mut self.noise {
            *n = sd * normal(&mut self.rng);
        }
    }

    /// The sample of the true value `x` (unit) at the current sample time.
    pub fn measure(&self, x: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|i| {
            let y = ((1.0 + self.scale[i]) * x[i] + self.bias[i] + self.noise[i]).clamp(-self.spec.range, self.spec.range);
            if self.spec.resolution > 0.0 {
                (y / self.spec.resolution).round() * self.spec.resolution
            } else {
                y
            }
        })
    }

    /// On to the next sample time: the bias walks, a new noise sample is drawn.
    pub fn advance(&mut self) {
        let sd = self.spec.bias_walk * self.dt.sqrt();
        for b in &mut self.bias {
            *b += sd * normal(&mut self.rng);
        }
        self.draw_noise();
    }

    /// The current bias (unit): what an estimator should find.
    pub fn bias(&self) -> [f64; 3] {
        self.bias
    }

    /// The error figures.
    pub fn spec(&self) -> &TriadSpec {
        &self.spec
    }

    /// The scale-factor errors drawn at turn-on (1).
    pub fn scale_errors(&self) -> [f64; 3] {
        self.scale
    }

    /// Is `stored` a state this triad could be in (same spec and period, finite draws)?
    pub fn accepts(&self, stored: &Triad) -> Result<(), String> {
        if stored.spec != self.spec || stored.dt != self.dt {
            return Err("the stored triad has other settings".into());
        }
        let all = stored.scale.iter().chain(&stored.bias).chain(&stored.noise);
        if all.clone().any(|x| !x.is_finite()) {
            return Err("the stored triad holds a value that is not finite".into());
        }
        Ok(())
    }
}

/// Overlapping Allan deviation of `y` (sampled every `dt`) at the cluster of `m` samples.
pub fn allan_deviation(y: &[f64], dt: f64, m: usize) -> f64 {
    // via the integral: theta_k = dt * sum y; sigma^2 = sum (theta_{k+2m} - 2 theta_{k+m} +
    // theta_k)^2 / (2 tau^2 (n - 2m))
    let mut theta = Vec::with_capacity(y.len() + 1);
    theta.push(0.0);
    for v in y {
        let last = *theta.last().unwrap_or(&0.0);
        theta.push(last + v * dt);
    }
    let n = theta.len();
    if n <= 2 * m || m == 0 {
        return f64::NAN;
    }
    let tau = m as f64 * dt;
    let sum: f64 = (0..n - 2 * m).map(|k| (theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k]).powi(2)).sum();
    (sum / (2.0 * tau * tau * (n - 2 * m) as f64)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_xoshiro::rand_core::SeedableRng;

    fn quiet() -> TriadSpec {
        TriadSpec { noise_density: 0.0, bias_walk: 0.0, turn_on_bias: 0.0, scale_error: 0.0, range: 100.0, resolution: 0.0 }
    }

    #[test]
    fn a_quiet_triad_passes_the_truth_saturates_and_quantises() {
        let t = Triad::new(quiet(), 0.01, Xoshiro256PlusPlus::seed_from_u64(1));
        assert_eq!(t.measure([1.25, -3.0, 0.0]), [1.25, -3.0, 0.0]);
        assert_eq!(t.measure([150.0, -150.0, 99.0]), [100.0, -100.0, 99.0]);
        let q = Triad::new(TriadSpec { resolution: 0.5, ..quiet() }, 0.01, Xoshiro256PlusPlus::seed_from_u64(1));
        assert_eq!(q.measure([1.2, -1.3, 0.26]), [1.0, -1.5, 0.5]);
    }

    #[test]
    fn bad_figures_are_refused_by_name() {
        let e = TriadSpec { noise_density: f64::NAN, ..quiet() }.validated("gyro").unwrap_err();
        assert!(e.contains("'gyro_noise_density'"), "{e}");
        let e = TriadSpec { range: 0.0, ..quiet() }.validated("acc").unwrap_err();
        assert!(e.contains("'acc_range'"), "{e}");
        assert!(quiet().validated("acc").is_ok());
    }

    /// A static triad's output (truth 0) over `seconds`, axis `axis`.
    fn static_series(spec: TriadSpec, dt: f64, seconds: f64, seed: u64) -> Vec<[f64; 3]> {
        let mut t = Triad::new(spec, dt, Xoshiro256PlusPlus::seed_from_u64(seed));
        (0..(seconds / dt) as usize)
            .map(|_| {
                let y = t.measure([0.0; 3]);
                t.advance();
                y
            })
            .collect()
    }

    /// Twelve hours of a static triad at 100 Hz: the Allan deviation of each axis at tau = 1 s
    /// and, the three axes pooled (the long clusters are few), at 100 s, within 10 % of what
    /// the configured density `N` and walk `K` give.
    fn allan_matches(spec: TriadSpec, name: &str, seed: u64) {
        let dt = 0.01;
        let series = static_series(spec, dt, 12.0 * 3600.0, seed);
        let axis = |i: usize| series.iter().map(|y| y[i]).collect::<Vec<f64>>();
        for i in 0..3 {
            // at tau = 1 s: sqrt(N^2 + K^2/3) (the walk adds 0.2 % here)
            let want = (spec.noise_density.powi(2) + spec.bias_walk.powi(2) / 3.0).sqrt();
            let got = allan_deviation(&axis(i), dt, 100);
            assert!((got / want - 1.0).abs() < 0.10, "{name} axis {i}: Allan deviation at 1 s {got:e}, configured {want:e}");
        }
        // at tau = 100 s the walk dominates: K sqrt(tau/3)
        let tau = 100.0;
        let want = (spec.noise_density.powi(2) / tau + spec.bias_walk.powi(2) * tau / 3.0).sqrt();
        let pooled = ((0..3).map(|i| allan_deviation(&axis(i), dt, (tau / dt) as usize).powi(2)).sum::<f64>() / 3.0).sqrt();
        assert!((pooled / want - 1.0).abs() < 0.10, "{name}: Allan deviation at {tau} s {pooled:e}, configured walk gives {want:e}");
    }

    #[test]
    fn the_allan_deviation_shows_the_noise_density_at_one_second_and_the_bias_walk_later() {
        // the sensors FMU's default figures (the BMI088's densities and our bias walks)
        let gyro =
            TriadSpec { noise_density: 5.97e-8f64.sqrt(), bias_walk: 4.0e-10f64.sqrt(), turn_on_bias: 0.01, scale_error: 0.0, range: 40.0, resolution: 0.0 };
        let acc =
            TriadSpec { noise_density: 2.945e-6f64.sqrt(), bias_walk: 1.0e-8f64.sqrt(), turn_on_bias: 0.2, scale_error: 0.0, range: 240.0, resolution: 0.0 };
        allan_matches(gyro, "gyroscope", 7);
        allan_matches(acc, "accelerometer", 8);
    }

    #[test]
    fn the_same_seed_gives_the_same_samples_and_another_seed_others() {
        let spec = TriadSpec { noise_density: 1e-3, bias_walk: 1e-4, turn_on_bias: 0.1, scale_error: 0.01, range: 10.0, resolution: 0.0 };
        assert_eq!(static_series(spec, 0.01, 1.0, 3), static_series(spec, 0.01, 1.0, 3));
        assert_ne!(static_series(spec, 0.01, 1.0, 3), static_series(spec, 0.01, 1.0, 4));
    }
}
