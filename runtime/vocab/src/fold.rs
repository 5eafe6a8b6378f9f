//! The one rule for matching names: class names, synonyms, plurals and detector labels.
//!
//! Case is ignored, and `_`, `-` and runs of white space are alike: `parked_car`,
//! `Parked-Car` and `  parked   car ` all fold to `parked car`. The compiler resolves
//! rule targets with it and the runtime matches detector labels with it, so a label that
//! names a class in one place names it in the other.

/// Returns whether a character separates the words of a name.
fn is_separator(c: char) -> bool {
    c.is_whitespace() || c == '_' || c == '-'
}

/// Iterates over the characters of the folded name, without allocating.
pub fn fold_chars(name: &str) -> impl Iterator<Item = char> + Clone + '_ {
    name.split(is_separator)
        .filter(|w| !w.is_empty())
        .enumerate()
        .flat_map(|(i, word)| {
            let sep = (i > 0).then_some(' ');
            sep.into_iter().chain(word.chars().flat_map(char::to_lowercase))
        })
}

/// Returns a name folded: lower case, words separated by one space.
pub fn fold(name: &str) -> String {
    fold_chars(name).collect()
}

/// Returns whether a name is already folded (the common case, checked without allocating).
pub fn is_folded(name: &str) -> bool {
    fold_chars(name).eq(name.chars())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_separators_and_runs_fold_alike() {
        for label in [
            "parked_car",
            "Parked-Car",
            "  parked   car ",
            "PARKED\tcar",
            "parked car",
        ] {
            assert_eq!(fold(label), "parked car", "{label:?}");
        }
        assert_eq!(fold("草坪"), "草坪");
        assert_eq!(fold("__"), "");
        assert_eq!(fold(""), "");
    }

    proptest::proptest! {
        #[test]
        fn folding_is_idempotent_and_is_folded_agrees(name in "[ a-zA-Z_\\-\t\u{e9}\u{c9}\u{8349}]{0,12}") {
            let once = fold(&name);
            proptest::prop_assert_eq!(fold(&once), once.clone());
            proptest::prop_assert_eq!(is_folded(&name), once == name);
        }
    }
}
