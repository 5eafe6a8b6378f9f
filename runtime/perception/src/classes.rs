//! Segmenter class names matched back to the program's vocabulary.
//!
//! The runtime's own label matching decides: a class name resolves to the vocabulary
//! class whose name or labels it folds to (`runtime::labels::LabelIndex`, `vocab::fold`),
//! or, failing that, to the class whose prompt phrase it folds to, since Grounded-SAM-2
//! answers with the phrase of the prompt it matched (`person` for `pedestrian`'s
//! prompt `person.`). Trailing dots are dropped first. Every class the program names is
//! in the prompt, open-vocabulary classes included, so each can come back. Without a
//! program, every class name is its own class, folded.

use runtime::labels::LabelIndex;
use runtime::program::{Kind, Program};
use vocab::fold;

/// The classes perception grounds.
#[derive(Debug, Clone)]
pub struct Classes {
    index: Option<LabelIndex>,
    /// `(folded prompt phrase, class)`, sorted.
    phrases: Vec<(String, usize)>,
    names: Vec<String>,
    kinds: Vec<Option<Kind>>,
    prompt: String,
}

impl Classes {
    /// The classes of a program's vocabulary.
    pub fn from_program(program: &Program) -> Self {
        let vocabulary = &program.vocabulary;
        let mut phrases: Vec<(String, usize)> = Vec::new();
        for (class, entry) in vocabulary.classes.iter().enumerate() {
            let words = entry.prompt.split('.').map(fold).filter(|p| !p.is_empty());
            phrases.extend(words.map(|p| (p, class)));
        }
        phrases.sort();
        phrases.dedup_by(|a, b| a.0 == b.0);
        Self {
            index: Some(LabelIndex::new(program)),
            phrases,
            names: vocabulary.classes.iter().map(|c| c.name.clone()).collect(),
            kinds: vocabulary.classes.iter().map(|c| Some(c.kind)).collect(),
            prompt: vocabulary.prompt.clone(),
        }
    }

    /// No program: every class name is its own class; the prompt is empty.
    pub fn open() -> Self {
        Self {
            index: None,
            phrases: Vec::new(),
            names: Vec::new(),
            kinds: Vec::new(),
            prompt: String::new(),
        }
    }

    /// The Grounded-SAM-2 text prompt: every class, lower case, each ending with a dot.
    pub fn prompt(&self) -> &str {
        &self.prompt
    }

    /// The class a segmenter's class name means, if any.
    pub fn resolve(&mut self, class_name: &str) -> Option<usize> {
        let name = class_name.trim().trim_end_matches('.');
        let Some(index) = &mut self.index else {
            return self.open_class(name);
        };
        index.class_of(name).or_else(|| {
            let folded = fold(name);
            let found = self.phrases.binary_search_by(|(p, _)| p.as_str().cmp(&folded));
            found.ok().and_then(|i| self.phrases.get(i)).map(|&(_, c)| c)
        })
    }

    fn open_class(&mut self, name: &str) -> Option<usize> {
        let folded = fold(name);
        if folded.is_empty() {
            return None;
        }
        if let Some(i) = self.names.iter().position(|n| *n == folded) {
            return Some(i);
        }
        self.names.push(folded);
        self.kinds.push(None);
        Some(self.names.len() - 1)
    }

    /// The canonical name of a class.
    pub fn name(&self, class: usize) -> &str {
        self.names.get(class).map_or("", String::as_str)
    }

    /// The kind of a class, when a program gives it.
    pub fn kind(&self, class: usize) -> Option<Kind> {
        self.kinds.get(class).copied().flatten()
    }
}
