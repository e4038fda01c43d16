//! The recorded series a study keeps in memory (plots, report figures), bounded: beyond
//! `max_rows` rows every other row is dropped and only every second one is kept from then on
//! (the sampling stride doubles), so a long run takes at most `max_rows` rows per column.
//! `results.csv` always has every row.

use std::collections::HashMap;

#[derive(Clone, Debug)]
pub struct Series {
    pub time: Vec<f64>,
    names: Vec<String>,
    index: HashMap<String, usize>,
    data: Vec<Vec<f64>>,
    max_rows: usize,
    stride: u64,
    seen: u64,
}

/// Rows kept by default (a 2000 s run at 10 ms).
pub const MAX_ROWS: usize = 200_000;

impl Series {
    pub fn new(names: Vec<String>, max_rows: usize) -> Series {
        let index = names.iter().enumerate().map(|(i, n)| (n.clone(), i)).collect();
        let data = vec![Vec::new(); names.len()];
        Series { time: Vec::new(), names, index, data, max_rows: max_rows.max(2), stride: 1, seen: 0 }
    }

    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// One row: the values of `names` in order.
    pub fn push(&mut self, t: f64, values: &[f64]) {
        let keep = self.seen % self.stride == 0;
        self.seen += 1;
        if !keep {
            return;
        }
        self.time.push(t);
        for (col, &v) in self.data.iter_mut().zip(values) {
            col.push(v);
        }
        if self.time.len() > self.max_rows {
            let thin = |v: &mut Vec<f64>| {
                let kept: Vec<f64> = v.iter().copied().step_by(2).collect();
                *v = kept;
            };
            thin(&mut self.time);
            self.data.iter_mut().for_each(thin);
            self.stride *= 2;
        }
    }

    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.index.get(name).map(|&i| self.data[i].as_slice())
    }

    /// Were rows dropped (a run longer than `max_rows`)?
    pub fn decimated(&self) -> bool {
        self.stride > 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_is_bounded_and_rows_stay_aligned() {
        let mut s = Series::new(vec!["a".into()], 100);
        for k in 0..10_000u64 {
            s.push(k as f64, &[2.0 * k as f64]);
        }
        assert!(s.time.len() <= 100 && s.time.len() >= 50, "{}", s.time.len());
        assert!(s.decimated());
        for (t, a) in s.time.iter().zip(s.get("a").unwrap()) {
            assert_eq!(*a, 2.0 * t);
        }
        assert_eq!(s.time[0], 0.0);
    }
}
