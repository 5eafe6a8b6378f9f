//! The offline parser: a deterministic, rule-based reading of instructions, with no
//! network and no model.
//!
//! The pipeline is small and general: tokenise (contractions, hyphens, Chinese
//! phrasings), normalise (lemmas, conservative spelling correction), match object
//! mentions and cue phrases by longest match over the ontology's forms and the phrase
//! tables, screen the sentence (tool-aimed, unsupported, not a constraint, unknown
//! words), split clauses on `and` / `,` / `;` / `then` / `but`, apply each negation to
//! the nearest cue, and assemble one rule per object. It never guesses: a sentence it
//! cannot map completely gives a T4xx diagnostic and no rule. The meaning conventions
//! are documented in `compiler/src/nl/README.md`.

mod lexicon;
mod meaning;
mod phrases;
mod report;
mod tokens;

pub use phrases::{PhraseBook, EMBEDDED_LEXICON};

use crate::{Backend, Instruction, SentenceResult, Tuple};
use compiler::model::Context;
use compiler::ontology::{Class, Ontology};
use grammar::Span;
use lexicon::Lexicon;
use meaning::Rule;
use vocab::Scope;
use vocab::Traversable;

/// The deterministic offline back end.
#[derive(Debug, Clone)]
pub struct OfflineParser {
    ontology: Ontology,
    book: PhraseBook,
    lexicon: Lexicon,
}

impl Default for OfflineParser {
    fn default() -> Self {
        Self::new(&Ontology::embedded())
    }
}

impl OfflineParser {
    /// Creates a parser for the objects of an ontology, with the embedded lexicon.
    pub fn new(ontology: &Ontology) -> Self {
        Self::with_lexicon(ontology, PhraseBook::embedded())
    }

    /// Creates a parser for the objects of an ontology and the phrases of a lexicon.
    pub fn with_lexicon(ontology: &Ontology, book: PhraseBook) -> Self {
        Self {
            ontology: ontology.clone(),
            lexicon: Lexicon::new(ontology, &book),
            book,
        }
    }

    /// Parses one instruction into its rules, or diagnostics saying why there are none.
    pub fn parse_instruction(&self, instruction: &Instruction) -> SentenceResult {
        let tokens = tokens::tokenize(&instruction.sentence, &self.lexicon);
        let units = self.lexicon.units(&tokens);
        let mut diagnostics: Vec<_> = tokens
            .iter()
            .filter_map(|t| report::correction(t, instruction))
            .collect();
        let rules = match meaning::interpret(&units, &self.lexicon) {
            Ok(rules) => rules.iter().map(|r| self.tuple(r, instruction.scope)).collect(),
            Err(problems) => {
                diagnostics.extend(report::diagnostics(
                    &problems,
                    instruction,
                    &self.lexicon,
                    &self.ontology,
                ));
                Vec::new()
            }
        };
        SentenceResult {
            instruction: instruction.clone(),
            rules,
            diagnostics,
        }
    }

    /// Parses a lone sentence as if it were line 1 of an instruction file.
    pub fn parse_sentence(&self, sentence: &str, scope: Scope) -> SentenceResult {
        let sentence = sentence.trim();
        self.parse_instruction(&Instruction {
            sentence: sentence.to_string(),
            scope,
            line: 1,
            span: Span::new(0, sentence.len()),
        })
    }

    fn tuple(&self, rule: &Rule, scope: Scope) -> Tuple {
        let f = &rule.fields;
        Tuple {
            object: rule.class.map(|c| self.lexicon.name(c).to_string()),
            side: f.side,
            speed: f.speed,
            traversable: f.trav.map(Traversable::from_bool),
            scope,
            kind: None,
        }
    }

    fn uses(&self, classes: &[Class]) -> bool {
        self.ontology.classes() == classes
    }
}

impl Backend for OfflineParser {
    fn name(&self) -> String {
        "offline".to_string()
    }

    fn parse(&mut self, instructions: &[Instruction], ctx: &Context) -> Vec<SentenceResult> {
        if !self.uses(ctx.ontology.classes()) {
            *self = Self::with_lexicon(&ctx.ontology, self.book.clone());
        }
        instructions.iter().map(|i| self.parse_instruction(i)).collect()
    }
}
