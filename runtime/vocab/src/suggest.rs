//! The one fuzzy matcher: "did you mean" for every unknown word the toolchain reports.
//!
//! The distance is the optimal string alignment distance over characters (`strsim`),
//! which counts a swap of two neighbouring characters as one edit, so `lfet` is one
//! edit from `left`. **Threshold rule:** a candidate is offered when it is at most
//! `clamp(n / 3, 1, 3)` edits away, `n` being the character count of the word; the
//! closest wins, then the shorter, then the earlier. Candidates whose length differs
//! from the word's by more than the threshold cannot be that close and are skipped
//! before any distance is computed, so a ten-megabyte word costs one count of its
//! characters, not a distance table.

/// Returns the most edits a word of `chars` characters may be from a suggestion.
pub fn threshold(chars: usize) -> usize {
    (chars / 3).clamp(1, 3)
}

/// Returns the candidate closest to `word` within the [`threshold`], other than the word itself.
pub fn closest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    closest_by(word, candidates, |c| c)
}

/// Like [`closest`], for candidates that carry more than their spelling: `spell` returns it.
pub fn closest_by<T>(word: &str, candidates: impl IntoIterator<Item = T>, spell: impl Fn(&T) -> &str) -> Option<T> {
    let n = word.chars().count();
    let limit = threshold(n);
    let mut best: Option<(usize, usize, T)> = None;
    for candidate in candidates {
        let text = spell(&candidate);
        let len = text.chars().count();
        if len.abs_diff(n) > limit || text == word {
            continue;
        }
        let d = strsim::osa_distance(word, text);
        let better = best.as_ref().is_none_or(|(bd, bl, _)| (d, len) < (*bd, *bl));
        if d <= limit && better {
            best = Some((d, len, candidate));
        }
    }
    best.map(|(_, _, c)| c)
}

/// Returns the edit distance the matcher uses (optimal string alignment, by characters).
pub fn distance(a: &str, b: &str) -> usize {
    strsim::osa_distance(a, b)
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
        let sides = ["left", "right", "middle"];
        assert_eq!(closest("lft", sides), Some("left"));
        assert_eq!(closest("lfet", sides), Some("left"));
        assert_eq!(closest("alpah", ["alpha", "tau"]), Some("alpha"));
        assert_eq!(closest("sped", ["side", "speed", "traversable"]), Some("speed"));
        assert_eq!(closest("zzzzzz", sides), None);
        assert_eq!(closest("left", sides), None, "the word itself is no suggestion");
        assert_eq!(closest("curtian", ["curtain", "curtains"]), Some("curtain"));
    }

    #[test]
    fn ties_go_to_the_shorter_then_the_earlier() {
        assert_eq!(closest("cat", ["cart", "cast"]), Some("cart"));
        assert_eq!(closest("bikes", ["bike lanes", "bike"]), Some("bike"));
    }

    #[test]
    fn distance_counts_swaps_as_one_edit() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("ab", "ba"), 1);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("草坪", "坪草"), 1);
    }

    #[test]
    fn a_huge_word_is_filtered_by_length_before_any_distance() {
        let huge = "x".repeat(2_000_000);
        assert_eq!(closest(&huge, ["left", "right"]), None);
    }

    #[test]
    fn lists_words_with_or() {
        assert_eq!(one_of(&["left", "right", "middle"]), "`left`, `right` or `middle`");
        assert_eq!(one_of(&["yes", "no"]), "`yes` or `no`");
        assert_eq!(one_of(&["x"]), "`x`");
        assert_eq!(one_of(&[]), "");
    }
}
