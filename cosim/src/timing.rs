//! Wall-time statistics that do not grow with the run's length: a log-binned histogram of
//! durations (200 bins per decade from 1 ns to 100 s) with the exact count, sum and maximum.
//! Percentiles are read off the bins (the geometric centre of the bin holding the rank), so they
//! are within 0.6 % of the exact order statistic; mean and maximum are exact.

const PER_DECADE: f64 = 200.0;
const LOW: f64 = 1e-9;
const DECADES: usize = 11;
const BINS: usize = DECADES * 200;

#[derive(Clone, Debug)]
pub struct Histogram {
    bins: Vec<u64>,
    count: u64,
    sum: f64,
    max: f64,
}

impl Default for Histogram {
    fn default() -> Self {
        Histogram { bins: vec![0; BINS + 2], count: 0, sum: 0.0, max: 0.0 }
    }
}

impl Histogram {
    fn bin(x: f64) -> usize {
        if !(x >= LOW) {
            0
        } else {
            (((x / LOW).log10() * PER_DECADE) as usize + 1).min(BINS + 1)
        }
    }

    fn centre(bin: usize) -> f64 {
        match bin {
            0 => 0.0,
            b => LOW * 10f64.powf((b as f64 - 0.5) / PER_DECADE),
        }
    }

    /// Record one duration (s).
    pub fn add(&mut self, seconds: f64) {
        self.bins[Self::bin(seconds)] += 1;
        self.count += 1;
        self.sum += seconds;
        self.max = self.max.max(seconds);
    }

    pub fn count(&self) -> u64 {
        self.count
    }

    pub fn mean(&self) -> f64 {
        if self.count == 0 {
            f64::NAN
        } else {
            self.sum / self.count as f64
        }
    }

    pub fn max(&self) -> f64 {
        if self.count == 0 {
            f64::NAN
        } else {
            self.max
        }
    }

    /// The `p`-th percentile (0..=100), from the bins.
    pub fn percentile(&self, p: f64) -> f64 {
        if self.count == 0 {
            return f64::NAN;
        }
        let rank = ((p / 100.0) * (self.count - 1) as f64).round() as u64;
        let mut seen = 0;
        for (b, &n) in self.bins.iter().enumerate() {
            seen += n;
            if seen > rank {
                return Self::centre(b).min(self.max);
            }
        }
        self.max
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_are_within_the_bin_width() {
        let mut h = Histogram::default();
        let xs: Vec<f64> = (1..=1000).map(|i| i as f64 * 1e-6).collect();
        for &x in &xs {
            h.add(x);
        }
        assert_eq!(h.count(), 1000);
        assert!((h.mean() - 500.5e-6).abs() < 1e-15);
        assert_eq!(h.max(), 1e-3);
        for (p, exact) in [(50.0, 500e-6), (95.0, 950e-6), (99.0, 990e-6)] {
            let got = h.percentile(p);
            assert!((got / exact - 1.0).abs() < 0.012, "p{p}: {got} vs {exact}");
        }
        assert!(Histogram::default().percentile(50.0).is_nan());
    }
}
