//! The README is a user's guide and the docs match the code: the README stays under 300 lines,
//! no document carries dates, commit hashes or words about issues and sessions (a reader has
//! none of them), every relative link and every repository path a document names exists, and
//! docs/ stays a size a clone should carry.

use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// README.md and every Markdown file under docs/ (the generated variable tables included).
fn documents() -> Vec<PathBuf> {
    let mut out = vec![repo().join("README.md")];
    let mut docs: Vec<PathBuf> =
        std::fs::read_dir(repo().join("docs")).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "md")).collect();
    docs.sort();
    out.extend(docs);
    out
}

/// The top-level folders of the repository a path in a document may start with.
const TOP: &[&str] = &[
    "bundle",
    "cosim",
    "docs",
    "examples",
    "fmi2-export",
    "fmi2-sys",
    "fmu-controllers",
    "fmu-plant",
    "master",
    "modelDescriptions",
    "python",
    "signal",
    "tests",
    "tools",
    "vehicle",
    "wind",
];

#[test]
fn the_readme_is_a_users_guide_of_at_most_300_lines() {
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(lines <= 300, "README.md has {lines} lines: move reference material to docs/");
}

/// Words of a diary: a date, a commit hash, an issue or a session.
fn diary_words(line: &str) -> Option<&'static str> {
    let bytes = line.as_bytes();
    let digits = |s: &[u8]| s.iter().all(u8::is_ascii_digit);
    for i in 0..bytes.len() {
        let rest = &bytes[i..];
        if rest.len() >= 10 && digits(&rest[..4]) && rest[4] == b'-' && digits(&rest[5..7]) && rest[7] == b'-' && digits(&rest[8..10]) && rest[..2] == *b"20" {
            return Some("a date");
        }
    }
    let lower = line.to_lowercase();
    for w in ["issue ", "issue.", "this session", "the session", "sessions", " utc"] {
        if lower.contains(w) {
            return Some("words about issues, sessions or clock times");
        }
    }
    // a commit hash: a run of 7 to 40 lowercase hex digits with at least one letter and one digit
    for word in line.split(|c: char| !c.is_ascii_alphanumeric()) {
        let hex = word.len() >= 7 && word.len() <= 40 && word.chars().all(|c| c.is_ascii_digit() || ('a'..='f').contains(&c));
        if hex && word.chars().any(|c| c.is_ascii_digit()) && word.chars().any(|c| c.is_ascii_lowercase()) {
            return Some("a commit hash");
        }
    }
    None
}

#[test]
fn no_document_carries_dates_commit_hashes_or_issue_and_session_words() {
    let mut found = Vec::new();
    for doc in documents() {
        let text = std::fs::read_to_string(&doc).unwrap();
        for (n, line) in text.lines().enumerate() {
            if let Some(what) = diary_words(line) {
                found.push(format!("{}:{}: {what}: {}", doc.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
    assert_eq!(diary_words("measured on 2026-12-22"), Some("a date"));
    assert_eq!(diary_words("the README of 60e3c64"), Some("a commit hash"));
    assert_eq!(diary_words("until issue 13"), Some("words about issues, sessions or clock times"));
    assert_eq!(diary_words("the seed 20261215 and the value 1e-12"), None);
}

/// The targets of the relative Markdown links `[text](target)` of `text`.
fn links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("](") {
        rest = &rest[i + 2..];
        if let Some(j) = rest.find(')') {
            let target = &rest[..j];
            if !target.contains("://") && !target.starts_with('#') && !target.starts_with("mailto:") {
                out.push(target.split('#').next().unwrap_or("").to_string());
            }
        }
    }
    out
}

/// The repository paths in backticks of `text` (`cosim/src/grid.rs`): a known top-level folder
/// first, no placeholders.
fn paths(text: &str) -> Vec<String> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .filter(|s| !s.contains(['<', '*', ' ', '{', '$', '=']) && s.contains('/'))
        .filter(|s| TOP.contains(&s.split('/').next().unwrap_or("")))
        .map(|s| s.trim_end_matches(['.', ',', ':']).split("::").next().unwrap_or("").to_string())
        .collect()
}

#[test]
fn every_relative_link_and_repository_path_in_the_docs_exists() {
    let mut missing = Vec::new();
    for doc in documents() {
        let text = std::fs::read_to_string(&doc).unwrap();
        let here = doc.parent().unwrap();
        for l in links(&text).into_iter().filter(|l| !l.is_empty()) {
            if !here.join(&l).exists() {
                missing.push(format!("{}: link {l}", doc.display()));
            }
        }
        for p in paths(&text) {
            if !Path::new(&repo()).join(&p).exists() {
                missing.push(format!("{}: path `{p}`", doc.display()));
            }
        }
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
    assert_eq!(links("[a](docs/MODEL.md#x) [b](https://x.org) [c](#top)"), vec!["docs/MODEL.md"]);
    assert_eq!(paths("`cosim/src/grid.rs` `results/x` `fmu-plant/fmus/<id>/` `master/src/x.rs::f`"), vec!["cosim/src/grid.rs", "master/src/x.rs"]);
}

/// Bytes of every file under `dir`.
fn size_of(dir: &Path) -> u64 {
    std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).map(|p| if p.is_dir() { size_of(&p) } else { std::fs::metadata(&p).unwrap().len() }).sum()
}

#[test]
fn docs_stay_under_five_megabytes_with_every_run_s_metrics_and_only_the_linked_plots() {
    let docs = repo().join("docs");
    let bytes = size_of(&docs);
    assert!(bytes < 5_000_000, "docs/ holds {bytes} bytes; the budget is 5 MB (quadsim report keeps only the campaign's `figures` beside RESULTS.md)");
    // every run folder has its metrics (the test that the report is current reads them), and
    // no folder (the sweeps' included) holds a plot the document does not link
    let results = std::fs::read_to_string(docs.join("RESULTS.md")).unwrap();
    let runs: Vec<PathBuf> = std::fs::read_dir(docs.join("results")).unwrap().map(|e| e.unwrap().path()).filter(|p| p.is_dir()).collect();
    assert!(runs.len() > 60, "{} run folders", runs.len());
    for run in &runs {
        let sweep = run.ends_with("monte-carlo") || run.ends_with("sensing");
        assert!(sweep || run.join("metrics.json").is_file(), "{}", run.display());
        for f in std::fs::read_dir(run).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "svg")) {
            let link = format!("results/{}", f.strip_prefix(docs.join("results")).unwrap().display());
            assert!(results.contains(&format!("({link})")), "{} is not linked from docs/RESULTS.md", f.display());
        }
    }
}
