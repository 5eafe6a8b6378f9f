//! The combined back end: the offline parser first, a second back end (the LLM) only for
//! the sentences the offline parser cannot read.
//!
//! The offline parser never guesses: a sentence it cannot map completely gets T402 and no
//! rule. Those sentences, and only those, go to the second back end; its answers meet the
//! same checker as every other rule. Sentences the offline parser answered, or refused on
//! purpose (a task, T403; aimed at the tool, T404; stop or wait, T405; a side or a referent
//! to clarify, T406/T409/T410), keep the offline result: a model asked again would only
//! add a chance of a wrong rule.

use crate::{Backend, Instruction, SentenceResult};
use compiler::model::Context;
use grammar::{Diagnostic, Severity};

/// The code of "the offline parser could not map these words".
const CANNOT_READ: &str = "T402";

/// The offline parser, then `fallback` for what it could not read.
pub struct Combined<A, B> {
    first: A,
    fallback: B,
}

impl<A: Backend, B: Backend> Combined<A, B> {
    /// Combines two back ends: `first` answers, `fallback` reads what `first` could not.
    pub fn new(first: A, fallback: B) -> Self {
        Self { first, fallback }
    }
}

/// Returns whether the first back end could not read a sentence.
pub fn unread(result: &SentenceResult) -> bool {
    result.rules.is_empty() && result.diagnostics.iter().any(|d| d.code == CANNOT_READ)
}

impl<A: Backend, B: Backend> Backend for Combined<A, B> {
    fn name(&self) -> String {
        format!("{} then {}", self.first.name(), self.fallback.name())
    }

    fn parse(&mut self, instructions: &[Instruction], ctx: &Context) -> Vec<SentenceResult> {
        let mut results = self.first.parse(instructions, ctx);
        let retry: Vec<usize> = (0..results.len())
            .filter(|&i| results.get(i).is_some_and(unread))
            .collect();
        if retry.is_empty() {
            return results;
        }
        let asked: Vec<Instruction> = retry.iter().filter_map(|&i| instructions.get(i).cloned()).collect();
        let answers = self.fallback.parse(&asked, ctx);
        for (i, mut answer) in retry.into_iter().zip(answers) {
            let note = Diagnostic::new(
                "T411",
                Severity::Note,
                format!("read by {} after the offline parser could not", self.fallback.name()),
                answer.instruction.span,
                "second reading",
            );
            answer.diagnostics.push(note);
            if let Some(slot) = results.get_mut(i) {
                *slot = answer;
            }
        }
        results
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Tuple;
    use grammar::Span;
    use vocab::{Scope, Speed};

    /// Answers each sentence with a fixed result; records what it was asked.
    struct Fixed {
        answer: fn(&Instruction) -> SentenceResult,
        asked: Vec<String>,
    }

    impl Backend for Fixed {
        fn name(&self) -> String {
            "fixed".into()
        }
        fn parse(&mut self, instructions: &[Instruction], _: &Context) -> Vec<SentenceResult> {
            self.asked.extend(instructions.iter().map(|i| i.sentence.clone()));
            instructions.iter().map(self.answer).collect()
        }
    }

    fn instruction(sentence: &str) -> Instruction {
        Instruction {
            sentence: sentence.into(),
            scope: Scope::Offline,
            line: 1,
            span: Span::new(0, sentence.len()),
        }
    }

    fn refused(i: &Instruction, code: &'static str) -> SentenceResult {
        SentenceResult {
            instruction: i.clone(),
            rules: Vec::new(),
            diagnostics: vec![Diagnostic::error(code, "x", i.span, "y")],
        }
    }

    #[test]
    fn only_sentences_the_first_could_not_read_go_to_the_fallback() {
        let first = Fixed {
            answer: |i| match i.sentence.as_str() {
                "unreadable" => refused(i, "T402"),
                "stop here" => refused(i, "T405"),
                _ => SentenceResult {
                    instruction: i.clone(),
                    rules: Vec::new(),
                    diagnostics: Vec::new(),
                },
            },
            asked: Vec::new(),
        };
        let second = Fixed {
            answer: |i| SentenceResult {
                instruction: i.clone(),
                rules: vec![Tuple {
                    object: None,
                    side: None,
                    speed: Some(Speed::Slow),
                    traversable: None,
                    scope: Scope::Offline,
                    kind: None,
                }],
                diagnostics: Vec::new(),
            },
            asked: Vec::new(),
        };
        let mut both = Combined::new(first, second);
        let ctx = Context::embedded();
        let sentences = ["fine", "unreadable", "stop here"].map(instruction);
        let out = both.parse(&sentences, &ctx);
        assert_eq!(both.fallback.asked, ["unreadable"]);
        assert_eq!(out.len(), 3);
        assert_eq!(out[1].rules.len(), 1);
        assert!(out[1].diagnostics.iter().any(|d| d.code == "T411"));
        assert!(
            out[2].diagnostics.iter().any(|d| d.code == "T405"),
            "a deliberate refusal stays"
        );
    }
}
