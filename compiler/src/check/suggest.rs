//! "Did you mean" by edit distance over a fixed list of words.
//!
//! The distance counts a swap of two neighbouring characters as one edit (optimal
//! string alignment), so `lfet` is one edit from `left` and `alpah` from `alpha`.

use crate::ontology::edit_distance as distance;

/// Returns the candidate closest to a word, within an edit distance that grows with its length.
pub fn closest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let limit = (word.chars().count() / 3).clamp(1, 3);
    candidates
        .iter()
        .map(|c| (distance(word, c), *c))
        .filter(|(d, c)| *d <= limit && *c != word)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Returns a list of words as `` `a`, `b` or `c` ``.
pub fn one_of(words: &[&str]) -> String {
    let quoted: Vec<String> = words.iter().map(|w| format!("`{w}`")).collect();
    match quoted.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_close_words_only() {
        assert_eq!(closest("lft", &["left", "right", "middle"]), Some("left"));
        assert_eq!(closest("lfet", &["left", "right", "middle"]), Some("left"));
        assert_eq!(closest("alpah", &["alpha", "tau"]), Some("alpha"));
        assert_eq!(closest("sped", &["side", "speed", "traversable"]), Some("speed"));
        assert_eq!(closest("zzzzzz", &["left", "right"]), None);
    }

    #[test]
    fn distance_counts_swaps_as_one_edit() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("ab", "ba"), 1);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("草坪", "坪草"), 1);
    }

    #[test]
    fn lists_words_with_or() {
        assert_eq!(one_of(&["left", "right", "middle"]), "`left`, `right` or `middle`");
        assert_eq!(one_of(&["yes", "no"]), "`yes` or `no`");
        assert_eq!(one_of(&["x"]), "`x`");
    }
}
