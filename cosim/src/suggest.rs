//! "Did you mean ...?" for misspelled names (scenarios, controllers, keys).

/// Edit distance between two short strings: insertions, deletions, substitutions and swaps of
/// two neighbours (optimal string alignment), each one edit, so that `nmcp` is one from `nmpc`.
fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for j in 0..=b.len() {
        d[0][j] = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j - 1] + cost).min(d[i - 1][j] + 1).min(d[i][j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[a.len()][b.len()]
}

/// The closest candidate within a third of the word's length (at least 2 edits), if any.
pub fn closest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = (word.chars().count() / 3).max(2);
    candidates.into_iter().map(|c| (distance(word, c), c)).filter(|(d, _)| *d <= limit).min_by_key(|(d, _)| *d).map(|(_, c)| c)
}

/// `"; did you mean 'x'?"` or nothing, then `" (known: a, b, c)"`.
pub fn hint<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str> + Clone) -> String {
    let all: Vec<&str> = candidates.clone().into_iter().collect();
    match closest(word, candidates) {
        Some(c) => format!("; did you mean '{c}'? (known: {})", all.join(", ")),
        None => format!(" (known: {})", all.join(", ")),
    }
}

/// `word` with its indefinite article: "an Integer", "a Real", "an input", "a parameter".
pub fn a(word: &str) -> String {
    let vowel = word.chars().next().is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {word}", if vowel { "an" } else { "a" })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_names_are_suggested() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("nmcp", "nmpc"), 1);
        assert_eq!(closest("nmcp.fmu", ["smc.fmu", "nmpc.fmu", "pid.fmu"]), Some("nmpc.fmu"));
        assert_eq!(closest("nmcp", ["nmpc", "psmc", "pid"]), Some("nmpc"));
        assert_eq!(closest("ch4-wnd", ["ch4-wind", "ch4-nominal"]), Some("ch4-wind"));
        assert_eq!(closest("zzzzzz", ["nmpc", "psmc"]), None);
        assert!(hint("psmx", ["psmc", "pid"]).contains("did you mean 'psmc'"));
        assert_eq!((a("Integer"), a("Real"), a("input")), ("an Integer".to_string(), "a Real".to_string(), "an input".to_string()));
    }
}
