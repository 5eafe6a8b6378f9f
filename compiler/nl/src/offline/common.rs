//! Common English words and how common each is (`rules/common-words.txt`). Spelling
//! correction reads one of them as written unless the known word closest to it is at least
//! ten times as common ([`outweighs`]): a real word is more likely meant than a typo of a
//! rarer one (`the zoo's rhino` is no `zoom`, `the computers` no `commuters`), while `the
//! gras` is still `grass`.

use std::collections::HashMap;
use std::sync::OnceLock;

/// The embedded list: a lower-case word and its Zipf frequency times 100 a line, `#`
/// comments.
const COMMON_WORDS: &str = include_str!("../../../../rules/common-words.txt");

/// How much more common (in Zipf hundredths: 100 is ten times) a correction must be
/// than a common word typed, for the word to be read as a typo of it.
const TEN_TIMES: u16 = 100;

fn table() -> &'static HashMap<&'static str, u16> {
    static WORDS: OnceLock<HashMap<&'static str, u16>> = OnceLock::new();
    WORDS.get_or_init(|| {
        COMMON_WORDS
            .lines()
            .filter(|l| !l.starts_with('#'))
            .filter_map(|l| {
                let (word, zipf) = l.split_once(' ')?;
                Some((word, zipf.trim().parse().ok()?))
            })
            .collect()
    })
}

/// Returns the Zipf frequency (times 100) of a common word, `None` for any other.
pub(crate) fn zipf(word: &str) -> Option<u16> {
    table().get(word).copied()
}

/// Returns the Zipf frequency (times 100) of a common word or of the common word it is an
/// inflection of (`raking` of `rake`, `mowed` of `mow`), `None` for any other.
pub(crate) fn zipf_of_form(word: &str) -> Option<u16> {
    zipf(word).or_else(|| {
        let stem = word
            .strip_suffix("ing")
            .or_else(|| word.strip_suffix("ed"))
            .filter(|s| s.chars().count() >= 3)?;
        let undoubled = stem
            .char_indices()
            .last()
            .filter(|&(i, c)| stem.get(..i).is_some_and(|r| r.ends_with(c)))
            .and_then(|(i, _)| stem.get(..i));
        [
            Some(stem.to_string()),
            Some(format!("{stem}e")),
            undoubled.map(str::to_string),
        ]
        .into_iter()
        .flatten()
        .filter_map(|s| zipf(&s))
        .max()
    })
}

/// Returns whether `correction` is common enough, beside the common word `typed`, to be
/// what was meant: at least ten times as common. A word not on the list never is.
pub(crate) fn outweighs(correction: &str, typed: u16) -> bool {
    zipf(correction).is_some_and(|z| z >= typed.saturating_add(TEN_TIMES))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knows_common_words_and_not_typos() {
        assert!(zipf("zoo").is_some() && zipf("computers").is_some() && zipf("hood").is_some());
        assert!(zipf("rigt").is_none() && zipf("slwo").is_none() && zipf("pavment").is_none());
        assert!(table().len() > 20_000, "{} words", table().len());
    }

    #[test]
    fn only_a_far_more_common_word_outweighs_a_common_one() {
        let typed = |w: &str| zipf(w).unwrap_or(0);
        assert!(outweighs("grass", typed("gras")));
        assert!(!outweighs("zoom", typed("zoo")));
        assert!(!outweighs("commuters", typed("computers")));
        assert!(!outweighs("notaword", 0));
    }

    #[test]
    fn an_inflection_of_a_common_word_is_common() {
        assert!(zipf_of_form("raking").is_some(), "rake");
        assert!(zipf_of_form("mowed").is_some(), "mow");
        assert!(zipf_of_form("stopping").is_some(), "stop");
        assert!(zipf_of_form("rigting").is_none());
    }
}
