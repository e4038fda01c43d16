//! `fmuResourceLocation` URIs as masters really pass them: `file:///p`, `file:/p`,
//! `file:////p` (fmpy on some platforms), `file://localhost/p`, percent-encoding, or NULL.

use std::path::PathBuf;

/// The local path of a `file:` URI, or an error naming what is wrong.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri.strip_prefix("file:").ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    // Authority: "//" followed by an empty host or "localhost".
    let path = if let Some(after) = rest.strip_prefix("//") {
        if let Some(p) = after.strip_prefix("localhost") {
            p
        } else {
            after
        }
    } else {
        rest
    };
    // Collapse repeated leading slashes ("file:////tmp/x" -> "/tmp/x").
    let trimmed = path.trim_start_matches('/');
    if trimmed.len() == path.len() {
        return Err(format!("resource location '{uri}' is not an absolute path"));
    }
    let decoded = percent_decode(&format!("/{trimmed}")).ok_or_else(|| format!("resource location '{uri}' has a bad percent-encoding"))?;
    Ok(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_forms_masters_send() {
        for uri in ["file:///tmp/x/resources", "file:/tmp/x/resources", "file:////tmp/x/resources", "file://localhost/tmp/x/resources"] {
            assert_eq!(resource_path(uri).unwrap(), PathBuf::from("/tmp/x/resources"), "{uri}");
        }
        assert_eq!(resource_path("file:///tmp/a%20b/r%C3%A9s").unwrap(), PathBuf::from("/tmp/a b/rés"));
        assert_eq!(resource_path("file:///tmp/x/").unwrap(), PathBuf::from("/tmp/x/"));
    }

    #[test]
    fn refuses_what_is_not_a_local_path() {
        assert!(resource_path("http://example.org/x").is_err());
        assert!(resource_path("file:relative/x").is_err());
        assert!(resource_path("file:///tmp/%zz").is_err());
        assert!(resource_path("file:///tmp/%2").is_err());
    }
}
