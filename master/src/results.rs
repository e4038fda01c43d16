//! `results.csv`: first column `time`, then one column per recorded `instance.variable`, one row
//! per communication point, written as the run goes and flushed every [`FLUSH_ROWS`] rows and
//! when the writer is dropped (also after an error), so a failed run keeps what it computed.
//! Numbers are written in Rust's shortest round-trip form, so reading them back gives the exact
//! doubles.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

pub const FLUSH_ROWS: u64 = 100;

pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    rows: u64,
    line: String,
}

impl CsvWriter {
    pub fn create(path: &Path, columns: &[String]) -> Result<CsvWriter, String> {
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut w = CsvWriter { path: path.to_path_buf(), out: BufWriter::new(file), rows: 0, line: String::new() };
        w.line.push_str("time");
        for c in columns {
            w.line.push(',');
            w.line.push_str(c);
        }
        w.line.push('\n');
        w.write_line()?;
        w.flush()?;
        Ok(w)
    }

    fn write_line(&mut self) -> Result<(), String> {
        self.out.write_all(self.line.as_bytes()).map_err(|e| format!("{}: {e}", self.path.display()))?;
        self.line.clear();
        Ok(())
    }

    pub fn row(&mut self, t: f64, values: impl Iterator<Item = f64>) -> Result<(), String> {
        use std::fmt::Write as _;
        let _ = write!(self.line, "{t}");
        for v in values {
            let _ = write!(self.line, ",{v}");
        }
        self.line.push('\n');
        self.write_line()?;
        self.rows += 1;
        if self.rows % FLUSH_ROWS == 0 {
            self.flush()?;
        }
        Ok(())
    }

    pub fn flush(&mut self) -> Result<(), String> {
        self.out.flush().map_err(|e| format!("{}: {e}", self.path.display()))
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
    let cols: Vec<String> = header.split(',').skip(1).map(String::from).collect();
    let mut rows = Vec::new();
    for (i, l) in lines.enumerate() {
        let r: Result<Vec<f64>, _> = l.split(',').map(str::parse::<f64>).collect();
        rows.push(r.map_err(|e| format!("{}: row {}: {e}", path.display(), i + 2))?);
    }
    Ok((cols, rows))
}
