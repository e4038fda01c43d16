//! `results.csv`: first column `time`, then one column per recorded `instance.variable`, one row
//! per communication point, written as the run goes and flushed every [`FLUSH_ROWS`] rows and
//! when the writer is dropped (also after an error), so a failed run keeps what it computed.
//! Numbers are the shortest text that reads back to the same double (Rust's round-trip form, or
//! its exponent form where that is shorter: `2.2e-308`, not 326 digits). Beside it,
//! `columns.json` gives each column's unit and description (pandas users can ignore it).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::Error;

pub const FLUSH_ROWS: u64 = 100;

/// The shortest round-trip text of `x`.
pub fn number(x: f64, out: &mut String) {
    use std::fmt::Write as _;
    let start = out.len();
    let _ = write!(out, "{x}");
    if out.len() - start > 12 {
        let plain = out[start..].to_string();
        out.truncate(start);
        let _ = write!(out, "{x:e}");
        if out.len() - start >= plain.len() {
            out.truncate(start);
            out.push_str(&plain);
        }
    }
}

/// A header cell: quoted when it holds a comma, quote or line break (an FMU's variable names
/// may; instance names may not).
fn cell(name: &str) -> String {
    if name.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", name.replace('"', "\"\""))
    } else {
        name.to_string()
    }
}

/// One recorded column of `results.csv`: its name, unit and description, and the bus slot the
/// master records it from.
#[derive(Clone, Debug)]
pub struct Column {
    pub name: String,
    pub unit: Option<String>,
    pub description: Option<String>,
    pub(crate) slot: usize,
}

pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    rows: u64,
    line: String,
}

impl CsvWriter {
    pub fn create(path: &Path, columns: &[Column]) -> Result<CsvWriter, Error> {
        let file = File::create(path).map_err(|e| Error::Output { path: path.to_path_buf(), message: e.to_string() })?;
        let mut w = CsvWriter { path: path.to_path_buf(), out: BufWriter::new(file), rows: 0, line: String::new() };
        w.line.push_str("time");
        for c in columns {
            w.line.push(',');
            w.line.push_str(&cell(&c.name));
        }
        w.line.push('\n');
        w.write_line()?;
        w.flush()?;
        let sidecar = path.with_file_name("columns.json");
        let mut desc = vec![serde_json::json!({"name": "time", "unit": "s", "description": "Communication point"})];
        desc.extend(columns.iter().map(|c| serde_json::json!({"name": c.name, "unit": c.unit, "description": c.description})));
        std::fs::write(&sidecar, serde_json::to_string_pretty(&desc).unwrap_or_default() + "\n")
            .map_err(|e| Error::Output { path: sidecar.clone(), message: e.to_string() })?;
        Ok(w)
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Data rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    fn write_line(&mut self) -> Result<(), Error> {
        let r = self.out.write_all(self.line.as_bytes());
        self.line.clear();
        r.map_err(|e| Error::Output { path: self.path.clone(), message: format!("{e} after {} rows", self.rows) })
    }

    pub fn row(&mut self, t: f64, values: impl Iterator<Item = f64>) -> Result<(), Error> {
        number(t, &mut self.line);
        for v in values {
            self.line.push(',');
            number(v, &mut self.line);
        }
        self.line.push('\n');
        self.write_line()?;
        self.rows += 1;
        if self.rows % FLUSH_ROWS == 0 {
            self.flush()?;
        }
        Ok(())
    }

    pub fn flush(&mut self) -> Result<(), Error> {
        let rows = self.rows;
        self.out.flush().map_err(|e| Error::Output { path: self.path.clone(), message: format!("{e} (about {rows} rows were written before)") })
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        let _ = self.out.flush();
    }
}

/// Read a results CSV back: (column names without `time`, rows of `[time, values...]`).
pub fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines();
    let header = lines.next().ok_or_else(|| format!("{}: empty", path.display()))?;
    let cols: Vec<String> = header.split(',').skip(1).map(|c| c.trim_matches('"').to_string()).collect();
    let mut rows = Vec::new();
    for (i, l) in lines.enumerate() {
        let r: Result<Vec<f64>, _> = l.split(',').map(str::parse::<f64>).collect();
        rows.push(r.map_err(|e| format!("{}: row {}: {e}", path.display(), i + 2))?);
    }
    Ok((cols, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_shortest_and_round_trip() {
        for x in [0.0, 1.0, -0.5, 0.1 + 0.2, 2.2e-308, 1e300, 123456789.125, f64::MIN_POSITIVE, 5e-324, -1.7976931348623157e308] {
            let mut s = String::new();
            number(x, &mut s);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        let mut s = String::new();
        number(2.2e-308, &mut s);
        assert_eq!(s, "2.2e-308");
        assert_eq!(cell("a,b"), "\"a,b\"");
    }
}
