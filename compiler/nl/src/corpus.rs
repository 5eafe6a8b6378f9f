//! The evaluation corpus of the natural-language front end: loading
//! `tests/corpus/*.yaml`, running it through a back end and scoring exact matches
//! per category. Both back ends (offline parser and LLM) are scored the same way.

use crate::{pipeline, Backend, SentenceResult, Tuple};
use compiler::model::{Context, Source};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;
use vocab::Scope;

/// What an entry should give.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Expected {
    /// Exactly these rules (in any order) and no error.
    Rules(Vec<Tuple>),
    /// No rule, and a diagnostic with this code.
    Code(String),
}

/// One corpus instruction with its expected outcome.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CorpusEntry {
    /// The instruction.
    pub sentence: String,
    /// Category such as `paper`, `negation` or `unsafe`.
    pub category: String,
    /// Section the instruction is read in.
    pub scope: Scope,
    /// The expected outcome.
    pub expected: Expected,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEntry {
    sentence: String,
    category: String,
    #[serde(default)]
    scope: Option<String>,
    #[serde(default)]
    expected: Option<Vec<RawTuple>>,
    #[serde(default)]
    expected_code: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTuple {
    #[serde(default)]
    object: Option<String>,
    #[serde(default)]
    side: Option<String>,
    #[serde(default)]
    speed: Option<String>,
    #[serde(default)]
    traversable: Option<String>,
}

/// Loads a corpus file.
pub fn load(path: impl AsRef<Path>) -> Result<Vec<CorpusEntry>, String> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Parses corpus YAML: a list of `{sentence, category, scope?, expected | expected_code}`.
pub fn parse(text: &str) -> Result<Vec<CorpusEntry>, String> {
    let raw: Vec<RawEntry> = serde_yaml::from_str(text).map_err(|e| format!("invalid corpus: {e}"))?;
    raw.into_iter().map(entry).collect()
}

fn entry(raw: RawEntry) -> Result<CorpusEntry, String> {
    let scope = match raw.scope.as_deref() {
        None => Scope::Offline,
        Some(word) => word.parse().map_err(|e| format!("`{}`: {e}", raw.sentence))?,
    };
    let expected = match (raw.expected, raw.expected_code) {
        (Some(rules), None) => Expected::Rules(
            rules
                .into_iter()
                .map(|t| tuple(t, scope))
                .collect::<Result<_, _>>()
                .map_err(|e| format!("`{}`: {e}", raw.sentence))?,
        ),
        (None, Some(code)) => Expected::Code(code),
        _ => {
            return Err(format!(
                "`{}`: give exactly one of `expected` and `expected_code`",
                raw.sentence
            ))
        }
    };
    Ok(CorpusEntry {
        sentence: raw.sentence,
        category: raw.category,
        scope,
        expected,
    })
}

/// Reads an expected tuple; `object: robot` (the rule language's robot-wide target) is the
/// same as `object: null`.
fn tuple(raw: RawTuple, scope: Scope) -> Result<Tuple, vocab::word::UnknownWord> {
    Ok(Tuple {
        object: raw.object.filter(|o| vocab::fold(o) != "robot"),
        side: raw.side.as_deref().map(str::parse).transpose()?,
        speed: raw.speed.as_deref().map(str::parse).transpose()?,
        traversable: raw.traversable.as_deref().map(str::parse).transpose()?,
        scope,
        kind: None,
    })
}

/// Returns an instruction file holding the entries in order, one paragraph each.
///
/// Sentences are written on one line each, so they must not contain `#` or newlines.
pub fn source(entries: &[CorpusEntry]) -> Source {
    let mut text = String::new();
    let mut scope = None;
    for e in entries {
        if scope != Some(e.scope) {
            text.push_str(if e.scope == Scope::Online {
                "[online]\n"
            } else {
                "[offline]\n"
            });
            scope = Some(e.scope);
        }
        text.push_str(e.sentence.trim());
        text.push_str("\n\n");
    }
    Source::new("corpus", text)
}

/// Runs each entry on its own (as a one-instruction file) through a back end and the
/// checker, and scores the results. Entries are independent: rules of one entry never
/// conflict with another's.
pub fn evaluate(entries: &[CorpusEntry], backend: &mut dyn Backend, ctx: &Context) -> (Vec<SentenceResult>, Report) {
    let mut results = Vec::with_capacity(entries.len());
    for e in entries {
        let output = pipeline::run(&source(std::slice::from_ref(e)), backend, ctx);
        results.extend(output.results);
    }
    let report = score(entries, &results);
    (results, report)
}

/// Exact-match counts of one category.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Score {
    /// Entries whose outcome matched.
    pub correct: usize,
    /// Entries in the category.
    pub total: usize,
    /// Misses that gave rules (other rules than expected, or rules where a refusal was
    /// expected): the misses that would steer a robot wrong. Every other miss is a refusal.
    pub wrong: usize,
}

/// One entry that did not match.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// The instruction.
    pub sentence: String,
    /// Its category.
    pub category: String,
    /// What was expected.
    pub expected: Expected,
    /// What the back end gave (missing when the results ran short).
    pub got: Option<SentenceResult>,
}

/// Exact-match accuracy per category.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Report {
    /// Counts per category, sorted by name.
    pub categories: BTreeMap<String, Score>,
    /// Entries that did not match, in corpus order.
    pub failures: Vec<Failure>,
}

impl Report {
    /// Returns the counts over all categories.
    pub fn overall(&self) -> Score {
        self.categories.values().fold(Score::default(), |a, s| Score {
            correct: a.correct + s.correct,
            total: a.total + s.total,
            wrong: a.wrong + s.wrong,
        })
    }

    /// Returns the overall exact-match accuracy in `[0, 1]` (1 for an empty corpus).
    pub fn accuracy(&self) -> f64 {
        let o = self.overall();
        if o.total == 0 {
            1.0
        } else {
            o.correct as f64 / o.total as f64
        }
    }

    /// Returns a Markdown table of the accuracy per category.
    pub fn table(&self) -> String {
        let mut out =
            String::from("| category | correct | total | accuracy | wrong rules |\n|---|---:|---:|---:|---:|\n");
        let rows = self
            .categories
            .iter()
            .map(|(c, s)| (c.as_str(), *s))
            .chain([("overall", self.overall())]);
        for (name, s) in rows {
            let pct = if s.total == 0 {
                100.0
            } else {
                100.0 * s.correct as f64 / s.total as f64
            };
            let _ = writeln!(
                out,
                "| {name} | {} | {} | {pct:.1}% | {} |",
                s.correct, s.total, s.wrong
            );
        }
        out
    }
}

/// How an expected refusal is matched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Refusals {
    /// No rule and a diagnostic with the expected code (the offline parser's T codes).
    #[default]
    SameCode,
    /// No rule and any error (the LLM path reports M510, M512 or S201 instead).
    AnyError,
    /// No rule, and the expected code or any error: the combined mode, whose answers are
    /// the offline parser's (a task is its T403 warning) or the LLM's.
    CodeOrError,
}

/// How results are compared with the expected answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Scoring {
    /// How an expected refusal is matched.
    pub refusals: Refusals,
    /// Compare rules without their scope (the measure of the held-out batches written
    /// without section headers, where a scope cue such as "for now" may give `online`).
    pub ignore_scope: bool,
}

/// Scores results against the entries they were parsed from (same order), refusals by their code.
pub fn score(entries: &[CorpusEntry], results: &[SentenceResult]) -> Report {
    score_with(entries, results, Refusals::SameCode)
}

/// Scores results against the entries they were parsed from (same order).
pub fn score_with(entries: &[CorpusEntry], results: &[SentenceResult], refusals: Refusals) -> Report {
    let scoring = Scoring {
        refusals,
        ignore_scope: false,
    };
    score_by(entries, results, scoring)
}

/// Scores results against the entries they were parsed from (same order).
pub fn score_by(entries: &[CorpusEntry], results: &[SentenceResult], scoring: Scoring) -> Report {
    let mut report = Report::default();
    for (k, e) in entries.iter().enumerate() {
        // The instruction splitter strips a leading list marker (`1. keep right ...`).
        let sentence = crate::instructions::strip_marker(e.sentence.trim()).1;
        let got = results.get(k).filter(|r| r.instruction.sentence.trim() == sentence);
        let ok = got.is_some_and(|r| matches_by(&e.expected, r, scoring));
        let s = report.categories.entry(e.category.clone()).or_default();
        s.total += 1;
        s.correct += usize::from(ok);
        s.wrong += usize::from(!ok && got.is_some_and(|r| !r.rules.is_empty()));
        if !ok {
            report.failures.push(Failure {
                sentence: e.sentence.clone(),
                category: e.category.clone(),
                expected: e.expected.clone(),
                got: got.cloned(),
            });
        }
    }
    report
}

/// Returns whether a result is exactly what was expected (refusals by their code).
pub fn matches(expected: &Expected, result: &SentenceResult) -> bool {
    matches_with(expected, result, Refusals::SameCode)
}

/// Returns whether a result is exactly what was expected.
pub fn matches_with(expected: &Expected, result: &SentenceResult, refusals: Refusals) -> bool {
    let scoring = Scoring {
        refusals,
        ignore_scope: false,
    };
    matches_by(expected, result, scoring)
}

/// Returns whether a result is what was expected under a scoring.
pub fn matches_by(expected: &Expected, result: &SentenceResult, scoring: Scoring) -> bool {
    let errors = || result.diagnostics.iter().filter(|d| d.is_error());
    match (expected, scoring.refusals) {
        (Expected::Rules(rules), _) => {
            errors().next().is_none() && same_rules(rules, &result.rules, scoring.ignore_scope)
        }
        (Expected::Code(code), Refusals::SameCode) => {
            result.rules.is_empty() && result.diagnostics.iter().any(|d| d.code == code)
        }
        (Expected::Code(_), Refusals::AnyError) => result.rules.is_empty() && errors().next().is_some(),
        (Expected::Code(code), Refusals::CodeOrError) => {
            result.rules.is_empty() && (errors().next().is_some() || result.diagnostics.iter().any(|d| d.code == code))
        }
    }
}

fn same_rules(a: &[Tuple], b: &[Tuple], ignore_scope: bool) -> bool {
    let scope = |t: &Tuple| (!ignore_scope).then_some(t.scope);
    let key = |t: &Tuple| format!("{:?}", (&t.object, &t.side, &t.speed, &t.traversable, scope(t)));
    let mut x: Vec<String> = a.iter().map(key).collect();
    let mut y: Vec<String> = b.iter().map(key).collect();
    x.sort();
    y.sort();
    x == y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_expected_robot_object_is_a_robot_wide_rule() {
        let text =
            "- sentence: Move quickly.\n  category: speed\n  expected:\n    - object: Robot\n      speed: fast\n";
        let entries = parse(text).unwrap();
        let Expected::Rules(rules) = &entries[0].expected else {
            panic!("rules expected")
        };
        assert_eq!(rules[0].object, None);
        assert_eq!(rules[0].speed, Some(vocab::Speed::Fast));
    }
}
