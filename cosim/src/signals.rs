//! Input signals for unconnected FMU inputs.
//!
//! Every signal except `constant` and `table` has an optional active window `[start, end)` (s);
//! outside it the signal is `outside` (default 0). A list of signals is their sum, so
//! `m(1 + 0.4 sin(0.5 t) + gamma)` in a window is `[constant 1, sine, random]`.
//!
//! | kind | value inside the window |
//! |---|---|
//! | `constant` | `value` (always) |
//! | `step` | `value` |
//! | `sine` | `offset + amplitude sin(omega t + phase)`, `omega` in rad/s (or `frequency` in Hz) |
//! | `table` | column `column` of CSV `file` (first column time, s), `linear` or `hold` between rows, held beyond the ends |
//! | `random` | one draw from `U(min, max)` per run, from the scenario's seed |
//!
//! Window edges are compared with a tolerance of 1e-9 s, so `t = t0 + n h` lands on the side
//! the decimal numbers say.

use std::path::Path;

use rand_distr::{Distribution, Uniform};
use rand_xoshiro::rand_core::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::Deserialize;

const EDGE: f64 = 1e-9;

#[derive(Clone, Debug, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Signal {
    Constant {
        value: f64,
    },
    Step {
        value: f64,
        #[serde(default)]
        start: Option<f64>,
        #[serde(default)]
        end: Option<f64>,
        #[serde(default)]
        outside: f64,
    },
    Sine {
        amplitude: f64,
        #[serde(default)]
        omega: Option<f64>,
        #[serde(default)]
        frequency: Option<f64>,
        #[serde(default)]
        phase: f64,
        #[serde(default)]
        offset: f64,
        #[serde(default)]
        start: Option<f64>,
        #[serde(default)]
        end: Option<f64>,
        #[serde(default)]
        outside: f64,
    },
    Table {
        file: String,
        #[serde(default)]
        column: Option<String>,
        #[serde(default)]
        interpolation: Interpolation,
    },
    Random {
        min: f64,
        max: f64,
        #[serde(default)]
        start: Option<f64>,
        #[serde(default)]
        end: Option<f64>,
        #[serde(default)]
        outside: f64,
    },
}

#[derive(Clone, Copy, Debug, Deserialize, Default, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    #[default]
    Linear,
    Hold,
}

fn finite(name: &str, x: f64) -> Result<(), String> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(format!("{name} = {x} must be finite"))
    }
}

fn window(start: Option<f64>, end: Option<f64>) -> Result<(), String> {
    if let Some(s) = start {
        finite("start", s)?;
    }
    if let Some(e) = end {
        finite("end", e)?;
    }
    if let (Some(s), Some(e)) = (start, end) {
        if e < s {
            return Err(format!("end = {e} is before start = {s}"));
        }
    }
    Ok(())
}

impl Signal {
    /// Static checks (before any file is read).
    pub fn check(&self) -> Result<(), String> {
        match *self {
            Signal::Constant { value } => finite("value", value),
            Signal::Step { value, start, end, outside } => {
                finite("value", value)?;
                finite("outside", outside)?;
                window(start, end)
            }
            Signal::Sine { amplitude, omega, frequency, phase, offset, start, end, outside } => {
                for (n, x) in [("amplitude", amplitude), ("phase", phase), ("offset", offset), ("outside", outside)] {
                    finite(n, x)?;
                }
                match (omega, frequency) {
                    (Some(w), None) => finite("omega", w)?,
                    (None, Some(f)) => finite("frequency", f)?,
                    _ => return Err("a sine needs exactly one of omega (rad/s) and frequency (Hz)".into()),
                }
                window(start, end)
            }
            Signal::Table { .. } => Ok(()),
            Signal::Random { min, max, start, end, outside } => {
                finite("min", min)?;
                finite("max", max)?;
                finite("outside", outside)?;
                if max < min {
                    return Err(format!("random: max = {max} < min = {min}"));
                }
                window(start, end)
            }
        }
    }
}

/// A signal ready to evaluate: tables loaded, random values drawn.
#[derive(Clone, Debug)]
pub enum Source {
    Constant(f64),
    Windowed { start: f64, end: f64, outside: f64, shape: Shape },
    Table { t: Vec<f64>, v: Vec<f64>, interpolation: Interpolation },
}

#[derive(Clone, Debug)]
pub enum Shape {
    Level(f64),
    Sine { amplitude: f64, omega: f64, phase: f64, offset: f64 },
}

/// Random draws for one run: every `random` signal takes the next value of one generator seeded
/// with the scenario's seed, in the order the signals appear in the scenario.
pub struct Draws(Xoshiro256PlusPlus);

impl Draws {
    pub fn new(seed: u64) -> Draws {
        Draws(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    fn uniform(&mut self, min: f64, max: f64) -> f64 {
        if max == min {
            return min;
        }
        Uniform::new(min, max).map(|u| u.sample(&mut self.0)).unwrap_or(min)
    }
}

/// Read a CSV table: the first column is time (s, non-decreasing), `column` names the value
/// column (default: the second).
fn load_table(path: &Path, column: Option<&str>) -> Result<(Vec<f64>, Vec<f64>), String> {
    let e = |m: String| format!("{}: {m}", path.display());
    let text = std::fs::read_to_string(path).map_err(|x| e(x.to_string()))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines.next().ok_or_else(|| e("empty file".into()))?.split(',').map(str::trim).collect();
    let col = match column {
        Some(c) => header.iter().position(|h| *h == c).ok_or_else(|| e(format!("no column '{c}' (header: {})", header.join(", "))))?,
        None if header.len() >= 2 => 1,
        None => return Err(e("needs a time column and a value column".into())),
    };
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for (n, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let num = |i: usize| -> Result<f64, String> {
            let c = cells.get(i).ok_or_else(|| e(format!("row {}: missing column {}", n + 2, i + 1)))?;
            let x: f64 = c.parse().map_err(|_| e(format!("row {}: '{c}' is not a number", n + 2)))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(e(format!("row {}: {x} is not finite", n + 2)))
            }
        };
        let (ti, vi) = (num(0)?, num(col)?);
        if t.last().is_some_and(|&last| ti < last) {
            return Err(e(format!("row {}: time {ti} goes backwards", n + 2)));
        }
        t.push(ti);
        v.push(vi);
    }
    if t.is_empty() {
        return Err(e("no data rows".into()));
    }
    Ok((t, v))
}

impl Source {
    pub fn build(signal: &Signal, base_dir: &Path, draws: &mut Draws) -> Result<Source, String> {
        signal.check()?;
        let win = |start: Option<f64>, end: Option<f64>, outside: f64, shape: Shape| Source::Windowed {
            start: start.unwrap_or(f64::NEG_INFINITY),
            end: end.unwrap_or(f64::INFINITY),
            outside,
            shape,
        };
        Ok(match signal {
            Signal::Constant { value } => Source::Constant(*value),
            Signal::Step { value, start, end, outside } => win(*start, *end, *outside, Shape::Level(*value)),
            Signal::Sine { amplitude, omega, frequency, phase, offset, start, end, outside } => {
                let omega = omega.unwrap_or_else(|| 2.0 * std::f64::consts::PI * frequency.unwrap_or(0.0));
                win(*start, *end, *outside, Shape::Sine { amplitude: *amplitude, omega, phase: *phase, offset: *offset })
            }
            Signal::Table { file, column, interpolation } => {
                let (t, v) = load_table(&base_dir.join(file), column.as_deref())?;
                Source::Table { t, v, interpolation: *interpolation }
            }
            Signal::Random { min, max, start, end, outside } => {
                let x = draws.uniform(*min, *max);
                win(*start, *end, *outside, Shape::Level(x))
            }
        })
    }

    pub fn value(&self, t: f64) -> f64 {
        match self {
            Source::Constant(v) => *v,
            Source::Windowed { start, end, outside, shape } => {
                if t >= start - EDGE && t < end - EDGE {
                    match *shape {
                        Shape::Level(v) => v,
                        Shape::Sine { amplitude, omega, phase, offset } => offset + amplitude * (omega * t + phase).sin(),
                    }
                } else {
                    *outside
                }
            }
            Source::Table { t: ts, v, interpolation } => {
                let n = ts.len();
                if t <= ts[0] {
                    return v[0];
                }
                if t >= ts[n - 1] {
                    return v[n - 1];
                }
                // last row with time <= t
                let i = ts.partition_point(|&x| x <= t) - 1;
                match interpolation {
                    Interpolation::Hold => v[i],
                    Interpolation::Linear => {
                        let (t0, t1) = (ts[i], ts[i + 1]);
                        if t1 == t0 {
                            v[i + 1]
                        } else {
                            v[i] + (v[i + 1] - v[i]) * (t - t0) / (t1 - t0)
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sig(toml_text: &str) -> Signal {
        #[derive(Deserialize)]
        struct W {
            s: Signal,
        }
        toml::from_str::<W>(&format!("s = {toml_text}")).unwrap().s
    }

    fn build(s: &Signal) -> Source {
        Source::build(s, Path::new("."), &mut Draws::new(7)).unwrap()
    }

    #[test]
    fn step_window_edges_follow_the_decimal_times() {
        let s = build(&sig("{ kind = 'step', value = 2.5, start = 15, end = 18 }"));
        let h = 0.01;
        let at = |n: u64| s.value(n as f64 * h);
        assert_eq!(at(1499), 0.0);
        assert_eq!(at(1500), 2.5);
        assert_eq!(at(1799), 2.5);
        assert_eq!(at(1800), 0.0);
    }

    #[test]
    fn sine_in_window() {
        let s = build(&sig("{ kind = 'sine', amplitude = 0.4, omega = 0.5, offset = 1, start = 10, end = 30, outside = 1 }"));
        assert_eq!(s.value(5.0), 1.0);
        assert!((s.value(12.0) - (1.0 + 0.4 * (6.0f64).sin())).abs() < 1e-15);
        let f = build(&sig("{ kind = 'sine', amplitude = 1, frequency = 0.25 }"));
        assert!((f.value(1.0) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn random_is_seeded_and_in_range() {
        let s = sig("{ kind = 'random', min = -0.125, max = 0.125 }");
        let a = Source::build(&s, Path::new("."), &mut Draws::new(3)).unwrap().value(0.0);
        let b = Source::build(&s, Path::new("."), &mut Draws::new(3)).unwrap().value(0.0);
        let c = Source::build(&s, Path::new("."), &mut Draws::new(4)).unwrap().value(0.0);
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert!((-0.125..0.125).contains(&a));
    }

    #[test]
    fn table_interpolates_and_holds() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("u.csv"), "time,a,b\n0,0,10\n1,2,20\n3,2,0\n").unwrap();
        let lin = Source::build(&sig("{ kind = 'table', file = 'u.csv', column = 'b' }"), dir.path(), &mut Draws::new(0)).unwrap();
        assert_eq!(lin.value(-1.0), 10.0);
        assert_eq!(lin.value(0.5), 15.0);
        assert_eq!(lin.value(2.0), 10.0);
        assert_eq!(lin.value(9.0), 0.0);
        let hold = Source::build(&sig("{ kind = 'table', file = 'u.csv', interpolation = 'hold' }"), dir.path(), &mut Draws::new(0)).unwrap();
        assert_eq!(hold.value(0.99), 0.0);
        assert_eq!(hold.value(1.0), 2.0);
        let e = Source::build(&sig("{ kind = 'table', file = 'u.csv', column = 'zz' }"), dir.path(), &mut Draws::new(0)).unwrap_err();
        assert!(e.contains("no column 'zz'"), "{e}");
    }

    #[test]
    fn bad_signals_are_refused() {
        assert!(sig("{ kind = 'sine', amplitude = 1 }").check().is_err());
        assert!(sig("{ kind = 'random', min = 1, max = 0 }").check().is_err());
        assert!(sig("{ kind = 'step', value = 1, start = 2, end = 1 }").check().is_err());
    }
}
