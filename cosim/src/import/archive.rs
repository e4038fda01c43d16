//! Unpacking an archive (`.fmu`, later `.ssp`) without trusting it.
//!
//! Before anything is written, every entry is checked: its name stays inside the folder
//! (relative, no `..`, no drive letter, no NUL), it is not a symbolic link, no two entries
//! unpack to the same path, there are at most [`MAX_ENTRIES`] of them, and their declared sizes
//! add up to at most [`MAX_UNPACKED`]. While unpacking, the bytes really written are counted
//! against the same cap (a zip bomb may declare small sizes), and every file is created new
//! (never through an existing path). The folder is a [`tempfile::TempDir`]: it is removed when
//! its owner drops, also after an error.

use std::collections::HashSet;
use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};

use crate::Error;

/// Entries an archive may have.
pub const MAX_ENTRIES: usize = 100_000;
/// Bytes an archive may unpack to (256 MiB).
pub const MAX_UNPACKED: u64 = 256 << 20;
/// Bytes `modelDescription.xml` (or an SSD) may have (64 MiB).
pub const MAX_DESCRIPTION: u64 = 64 << 20;

/// A zip entry name that stays inside the extraction folder: relative, no `..` component, no
/// drive letter or backslash tricks. (The zip crate's own `enclosed_name` turns an absolute path
/// into a relative one; such an archive is refused here instead.)
pub fn safe_entry_name(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('/')
        && !name.starts_with('\\')
        && !name.contains('\0')
        && name.as_bytes().get(1).is_none_or(|&b| b != b':')
        && !name.split(['/', '\\']).any(|c| c == "..")
}

/// An opened, checked archive.
pub struct Archive {
    pub path: PathBuf,
    zip: zip::ZipArchive<File>,
}

fn err(path: &Path, msg: impl std::fmt::Display) -> Error {
    Error::Import { file: path.to_path_buf(), message: msg.to_string() }
}

impl Archive {
    /// Open `path` and check every entry (nothing is unpacked yet).
    pub fn open(path: &Path, kind: &str) -> Result<Archive, Error> {
        let file = File::open(path).map_err(|e| err(path, format!("cannot open the {kind}: {e}")))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| err(path, format!("not a zip archive (an {kind} must be one): {e}")))?;
        if zip.len() > MAX_ENTRIES {
            return Err(err(path, format!("the archive has {} entries, more than the {MAX_ENTRIES} this master unpacks", zip.len())));
        }
        let mut seen = HashSet::new();
        let mut declared = 0u64;
        for i in 0..zip.len() {
            let entry = zip.by_index_raw(i).map_err(|e| err(path, format!("corrupt zip entry {i}: {e}")))?;
            let name = entry.name().to_string();
            let Some(enclosed) = entry.enclosed_name().filter(|_| safe_entry_name(&name)) else {
                return Err(err(path, format!("zip entry '{name}' escapes the extraction folder; refusing to unpack")));
            };
            if entry.is_symlink() {
                return Err(err(path, format!("zip entry '{name}' is a symbolic link; refusing to unpack (links could point outside the folder)")));
            }
            let key: PathBuf = enclosed.components().collect();
            if !seen.insert(key) {
                return Err(err(path, format!("zip entry '{name}' appears twice; refusing an ambiguous archive")));
            }
            declared = declared.saturating_add(entry.size());
        }
        if declared > MAX_UNPACKED {
            return Err(err(path, format!("the archive would unpack to {declared} bytes, more than the {MAX_UNPACKED} this master allows")));
        }
        Ok(Archive { path: path.to_path_buf(), zip })
    }

    pub fn has(&self, name: &str) -> bool {
        self.zip.index_for_name(name).is_some()
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.zip.file_names()
    }

    /// A text entry of at most [`MAX_DESCRIPTION`] bytes.
    pub fn read_text(&mut self, name: &str) -> Result<String, Error> {
        let path = self.path.clone();
        let f = self.zip.by_name(name).map_err(|_| err(&path, format!("no {name} at the top of the archive")))?;
        let mut bytes = Vec::new();
        f.take(MAX_DESCRIPTION + 1).read_to_end(&mut bytes).map_err(|e| err(&path, format!("{name}: {e}")))?;
        if bytes.len() as u64 > MAX_DESCRIPTION {
            return Err(err(&path, format!("{name} is larger than {MAX_DESCRIPTION} bytes; refusing to read it")));
        }
        String::from_utf8(bytes).map_err(|_| err(&path, format!("{name} is not UTF-8 text")))
    }

    /// Unpack everything into a new temporary folder `PREFIX-PID-*` (the PID lets a later run
    /// remove what a killed one left: [`crate::import::remote::remove_stale`]).
    pub fn unpack(&mut self, prefix: &str) -> Result<tempfile::TempDir, Error> {
        let path = self.path.clone();
        let dir = tempfile::Builder::new()
            .prefix(&format!("{prefix}-{}-", std::process::id()))
            .tempdir()
            .map_err(|e| err(&path, format!("temporary folder: {e}")))?;
        let mut written = 0u64;
        for i in 0..self.zip.len() {
            let mut entry = self.zip.by_index(i).map_err(|e| err(&path, format!("corrupt zip entry {i}: {e}")))?;
            let Some(rel) = entry.enclosed_name() else {
                return Err(err(&path, format!("zip entry '{}' escapes the extraction folder", entry.name())));
            };
            let target = dir.path().join(rel);
            if entry.is_dir() {
                std::fs::create_dir_all(&target).map_err(|e| err(&path, format!("unpacking {}: {e}", entry.name())))?;
                continue;
            }
            if let Some(parent) = target.parent() {
                std::fs::create_dir_all(parent).map_err(|e| err(&path, format!("unpacking {}: {e}", entry.name())))?;
            }
            let mut out =
                std::fs::OpenOptions::new().write(true).create_new(true).open(&target).map_err(|e| err(&path, format!("unpacking {}: {e}", entry.name())))?;
            let left = MAX_UNPACKED - written;
            let n = std::io::copy(&mut (&mut entry).take(left + 1), &mut out).map_err(|e| err(&path, format!("unpacking {}: {e}", entry.name())))?;
            written += n;
            if n > left {
                return Err(err(&path, format!("the archive unpacks to more than {MAX_UNPACKED} bytes (at entry '{}'); refusing it", entry.name())));
            }
        }
        Ok(dir)
    }
}

/// `file://` URI of a local folder, percent-encoded (RFC 3986 unreserved characters and `/` kept).
pub fn file_uri(dir: &Path) -> String {
    let mut s = String::from("file://");
    for &b in dir.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_escape_are_refused() {
        for bad in ["../x", "a/../../x", "/etc/passwd", "\\x", "C:/x", "a\0b", ""] {
            assert!(!safe_entry_name(bad), "{bad:?}");
        }
        for good in ["modelDescription.xml", "binaries/linux64/a.so", "resources/..data"] {
            assert!(safe_entry_name(good), "{good:?}");
        }
        assert_eq!(file_uri(Path::new("/tmp/a b/%")), "file:///tmp/a%20b/%25");
    }
}
