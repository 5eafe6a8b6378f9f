//! Detector labels resolved to the program's classes.
//!
//! A label names a class when it folds (`vocab::fold`: case ignored, `_`, `-` and runs
//! of white space alike) to the class's name or one of its vocabulary labels, the same
//! rule the compiler resolves rule targets with. A lookup folds the label into a buffer
//! the index keeps and searches a sorted table, so matching allocates nothing once the
//! buffer has grown to the longest label.

use crate::program::Program;
pub use vocab::{fold, fold_chars};

/// Maps folded labels (class names and their vocabulary labels) to vocabulary classes.
#[derive(Debug, Clone, Default)]
pub struct LabelIndex {
    /// `(folded label, class index)`, sorted by label.
    entries: Vec<(String, usize)>,
    /// Per vocabulary class, the index of its rule in `program.objects`, if it has one.
    rules: Vec<Option<usize>>,
    /// The label being looked up, folded.
    folded: String,
}

impl LabelIndex {
    /// Builds the index of every class of the program's vocabulary.
    pub fn new(program: &Program) -> Self {
        let mut entries: Vec<(String, usize)> = Vec::new();
        for (class, entry) in program.vocabulary.classes.iter().enumerate() {
            for label in std::iter::once(&entry.name).chain(&entry.labels) {
                entries.push((fold(label), class));
            }
        }
        entries.sort();
        // The program's validation refuses a label claimed by two classes.
        entries.dedup_by(|a, b| a.0 == b.0);
        let rules = program
            .vocabulary
            .classes
            .iter()
            .map(|entry| program.objects.iter().position(|o| o.class == entry.name))
            .collect();
        Self {
            entries,
            rules,
            folded: String::new(),
        }
    }

    /// Returns the vocabulary class a detector label names, or `None` when it names none.
    pub fn class_of(&mut self, label: &str) -> Option<usize> {
        self.folded.clear();
        self.folded.extend(fold_chars(label));
        let found = self.entries.binary_search_by(|(l, _)| l.as_str().cmp(&self.folded));
        found.ok().map(|i| self.entries[i].1)
    }

    /// Returns the index in `program.objects` of the rule of a vocabulary class, if it has one.
    pub fn rule(&self, class: usize) -> Option<usize> {
        self.rules.get(class).copied().flatten()
    }

    /// Returns the index in `program.objects` of the rule a detector label resolves to.
    pub fn rule_of(&mut self, label: &str) -> Option<usize> {
        self.class_of(label).and_then(|class| self.rule(class))
    }
}
