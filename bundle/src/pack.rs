//! `quadsim pack`: zip already-built FMU libraries into `.fmu` archives (FMI 2.0 layout):
//! `modelDescription.xml`, `binaries/linux64/<id>.so`, `documentation/index.html`.
//! It builds nothing: the libraries come from `cargo build --release`.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::catalog::Entry;

/// Where cargo puts `lib<id>.so` for `id`.
pub fn library_path(lib_dir: &Path, identifier: &str) -> PathBuf {
    lib_dir.join(format!("lib{identifier}.so"))
}

/// Write `out_dir/<id>.fmu` for one model; returns its path.
pub fn pack_one(entry: &Entry, lib_dir: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let lib = library_path(lib_dir, entry.identifier);
    let binary =
        std::fs::read(&lib).map_err(|e| format!("{}: cannot read the FMU library ({e}); build it first with `cargo build --release`", lib.display()))?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", entry.identifier));
    let file = File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), String> {
        zip.start_file(name, opts).map_err(|e| format!("{}: {e}", path.display()))?;
        zip.write_all(bytes).map_err(|e| format!("{}: {e}", path.display()))
    };
    add("modelDescription.xml", (entry.model_description)().as_bytes())?;
    add(&format!("binaries/linux64/{}.so", entry.identifier), &binary)?;
    add("documentation/index.html", (entry.documentation_html)().as_bytes())?;
    zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
