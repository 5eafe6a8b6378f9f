//! Detector labels resolved to program rules, ignoring case and runs of whitespace.
//!
//! Lookups hash the folded label on the fly, so matching allocates nothing per tick.

use crate::program::Program;

/// Maps folded labels (class names and their vocabulary labels) to rule indices.
#[derive(Debug, Clone, Default)]
pub struct LabelIndex {
    /// `(hash, folded label, rule index)`, sorted by hash.
    entries: Vec<(u64, String, usize)>,
}

impl LabelIndex {
    /// Builds the index of every class that has a rule in the program.
    pub fn new(program: &Program) -> Self {
        let mut entries = Vec::new();
        for (rule_index, rule) in program.objects.iter().enumerate() {
            let entry = program.vocabulary.classes.iter().find(|e| e.name == rule.class);
            let labels = entry.map(|e| e.labels.as_slice()).unwrap_or_default();
            for label in std::iter::once(&rule.class).chain(labels) {
                let folded = normalize(label);
                if !entries.iter().any(|(_, l, _)| *l == folded) {
                    entries.push((hash_folded(&folded), folded, rule_index));
                }
            }
        }
        entries.sort_by_key(|(h, _, _)| *h);
        Self { entries }
    }

    /// Returns the index of the rule a detector label resolves to, or `None` when unknown.
    pub fn rule_of(&self, label: &str) -> Option<usize> {
        let h = hash_chars(folded_chars(label));
        let start = self.entries.partition_point(|(eh, _, _)| *eh < h);
        let candidates = self.entries.get(start..)?.iter().take_while(|(eh, _, _)| *eh == h);
        let mut found = candidates.filter(|(_, folded, _)| folded_chars(label).eq(folded.chars()));
        found.next().map(|(_, _, rule)| *rule)
    }
}

/// Remembers the rule of the label at each position of the last frame, so a detector
/// that repeats its labels costs one string comparison per object instead of a fold.
#[derive(Debug, Clone, Default)]
pub struct LabelMemo {
    /// `(label as given, its rule)` per object position.
    slots: Vec<(String, Option<usize>)>,
}

impl LabelMemo {
    /// Returns the rule of the label of the object at `position`, resolving it through
    /// `index` when that position held another label last time.
    pub fn rule_of(&mut self, index: &LabelIndex, position: usize, label: &str) -> Option<usize> {
        if let Some((seen, rule)) = self.slots.get(position) {
            if seen == label {
                return *rule;
            }
        }
        let rule = index.rule_of(label);
        match self.slots.get_mut(position) {
            Some(slot) => {
                slot.0.clear();
                slot.0.push_str(label);
                slot.1 = rule;
            }
            None => {
                self.slots.resize(position, (String::new(), None));
                self.slots.push((label.to_string(), rule));
            }
        }
        rule
    }
}

/// Returns a label in lower case with whitespace trimmed and runs of it collapsed to one space.
pub fn normalize(label: &str) -> String {
    folded_chars(label).collect()
}

/// Iterates over the characters of the folded label without allocating.
fn folded_chars(label: &str) -> impl Iterator<Item = char> + '_ {
    label.split_whitespace().enumerate().flat_map(|(i, word)| {
        let sep = (i > 0).then_some(' ');
        sep.into_iter().chain(word.chars().flat_map(char::to_lowercase))
    })
}

fn hash_folded(folded: &str) -> u64 {
    hash_chars(folded.chars())
}

/// FNV-1a over the characters' scalar values.
fn hash_chars(chars: impl Iterator<Item = char>) -> u64 {
    chars.fold(0xcbf2_9ce4_8422_2325_u64, |h, c| {
        (h ^ u64::from(u32::from(c))).wrapping_mul(0x0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_memo_answers_as_the_index_does_when_labels_change() {
        let program = crate::bench::synthetic_program(3);
        let index = LabelIndex::new(&program);
        let mut memo = LabelMemo::default();
        let frames = [
            vec!["Class0", "thing  1"],
            vec!["Class0", "tree", "THING 2"],
            vec!["class1"],
            vec!["x", "y", "z", "class0"],
        ];
        for labels in frames {
            for (i, label) in labels.iter().enumerate() {
                assert_eq!(memo.rule_of(&index, i, label), index.rule_of(label), "{label}");
                assert_eq!(memo.rule_of(&index, i, label), index.rule_of(label), "{label} again");
            }
        }
        assert_eq!(memo.rule_of(&index, 9, "thing 1"), Some(1));
        assert_eq!(memo.rule_of(&index, 1, "thing 1"), Some(1));
        assert_eq!(memo.rule_of(&index, 1, "tree"), None);
    }

    #[test]
    fn folding_ignores_case_and_whitespace() {
        assert_eq!(normalize("  Manhole \t COVER "), "manhole cover");
        assert_eq!(normalize("草坪"), "草坪");
        assert_eq!(normalize(""), "");
    }
}
