//! "Did you mean ...?" for misspelled names (scenarios, controllers, keys).

/// Edit distance (Levenshtein) between two short strings.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let next = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(row[j + 1] + 1);
            prev = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_names_are_suggested() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(closest("nmcp", ["nmpc", "psmc", "pid"]), Some("nmpc"));
        assert_eq!(closest("ch4-wnd", ["ch4-wind", "ch4-nominal"]), Some("ch4-wind"));
        assert_eq!(closest("zzzzzz", ["nmpc", "psmc"]), None);
        assert!(hint("psmx", ["psmc", "pid"]).contains("did you mean 'psmc'"));
    }
}
