//! Retrieved few-shot examples: the labelled instructions of the example bank nearest
//! to the one asked, sent as extra question/answer pairs after the fixed prompt.
//!
//! A small model copies the nearest worked example far better than it applies a
//! convention stated in prose, so each request carries the `k` bank entries most like
//! its sentence (`--llm-examples`, default [`DEFAULT_EXAMPLES`]; 0 sends the fixed
//! prompt alone). They come after the fixed prefix, so a server that caches prompt
//! prefixes still processes the system prompt once.
//!
//! The bank is the labelled instruction corpora of the repository that are no longer
//! used to measure anything ([`BANK_FILES`]): the development corpus, the spent held-out
//! sets and the development sets. A set is added here only after its first run, so a fresh set is never
//! answered from its own entries. An entry whose sentence is the instruction itself is
//! never sent.
//!
//! Nearness is the cosine of TF-IDF vectors over folded words (a trailing `s` dropped)
//! and, for Chinese, character pairs: plain, deterministic and fast enough (the bank has
//! under three thousand entries; one lookup scans them all in about a millisecond).

use super::answer::RawRule;
use crate::corpus::{self, CorpusEntry, Expected};
use std::collections::{BTreeMap, HashMap};
use std::sync::OnceLock;

/// How many retrieved examples a request carries by default.
pub const DEFAULT_EXAMPLES: usize = 3;

/// Embeds corpus files of `tests/corpus/` by name.
macro_rules! bank_files {
    ($($name:literal),* $(,)?) => {
        &[$(($name, include_str!(concat!("../../../../tests/corpus/", $name)))),*]
    };
}

/// The corpora of the embedded bank: the development corpus, the spent held-out sets and
/// the development sets (`dev-*.yaml`, written blind like a held-out set but used to find
/// what the parsers miss).
pub const BANK_FILES: &[(&str, &str)] = bank_files![
    "instructions.yaml",
    "heldout.yaml",
    "heldout-2.yaml",
    "heldout-3.yaml",
    "heldout-4.yaml",
    "heldout-5.yaml",
    "heldout-6.yaml",
    "heldout-7.yaml",
    "heldout-8.yaml",
    "heldout-9.yaml",
    "heldout-10.yaml",
    "heldout-11.yaml",
    "heldout-12.yaml",
    "heldout-13.yaml",
    "heldout-14.yaml",
    "heldout-15.yaml",
    "heldout-16.yaml",
    "heldout-17.yaml",
    "heldout-18.yaml",
    "heldout-19.yaml",
    "heldout-20.yaml",
    "heldout-21.yaml",
    "heldout-22.yaml",
    "heldout-23.yaml",
    "heldout-24.yaml",
    "heldout-25.yaml",
    "heldout-26.yaml",
    "heldout-27.yaml",
    "heldout-28.yaml",
    "heldout-29.yaml",
    "heldout-30.yaml",
    "heldout-31.yaml",
    "heldout-32.yaml",
    "dev-11.yaml",
    "dev-12.yaml",
    "dev-13.yaml",
    "dev-14.yaml",
    "dev-15.yaml",
];

/// One worked example: a sentence and the answer it should get.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Example {
    /// The instruction.
    pub sentence: String,
    /// The rules it gives (empty for a refusal).
    pub rules: Vec<RawRule>,
    /// Why it is refused, for an entry that gives no rule.
    pub refusal: Option<&'static str>,
}

/// Labelled examples with their term vectors.
#[derive(Debug, Default)]
pub struct ExampleBank {
    examples: Vec<Example>,
    vectors: Vec<Vector>,
    /// Each example's terms joined, to know the instruction itself when it is asked.
    folded: Vec<String>,
    idf: HashMap<String, f64>,
}

/// A unit-length sparse TF-IDF vector, ordered by term so that every sum over it is
/// added in the same order and the nearest examples are the same in every process (a
/// hash map's order changes from run to run, and with it the last bits of a score).
#[derive(Debug, Default)]
struct Vector(BTreeMap<String, f64>);

impl ExampleBank {
    /// Returns the embedded bank ([`BANK_FILES`]), built once. A file that does not
    /// load is left out (the corpus tests check that every one loads).
    pub fn embedded() -> &'static ExampleBank {
        static BANK: OnceLock<ExampleBank> = OnceLock::new();
        BANK.get_or_init(|| ExampleBank::embedded_without(&[]))
    }

    /// Returns the embedded bank without some of its files (names of [`BANK_FILES`]): the
    /// bank as it was before they joined, to replay requests recorded then.
    pub fn embedded_without(left_out: &[String]) -> ExampleBank {
        ExampleBank::new(&bank_entries(left_out))
    }

    /// Builds a bank from corpus entries; entries whose refusal code has no reason to
    /// show (T402, unreadable text) are left out.
    pub fn new(entries: &[CorpusEntry]) -> ExampleBank {
        let examples: Vec<Example> = entries.iter().filter_map(example).collect();
        let terms: Vec<Vec<String>> = examples.iter().map(|e| terms(&e.sentence)).collect();
        let mut df: HashMap<&str, usize> = HashMap::new();
        for t in &terms {
            let mut seen: Vec<&str> = t.iter().map(String::as_str).collect();
            seen.sort_unstable();
            seen.dedup();
            for term in seen {
                *df.entry(term).or_default() += 1;
            }
        }
        let n = examples.len() as f64;
        let idf: HashMap<String, f64> = df
            .into_iter()
            .map(|(term, count)| (term.to_string(), (1.0 + n / count as f64).ln()))
            .collect();
        let vectors = terms.iter().map(|t| vector(t, &idf)).collect();
        let folded = terms.iter().map(|t| t.join(" ")).collect();
        ExampleBank {
            examples,
            vectors,
            folded,
            idf,
        }
    }

    /// Returns how many examples the bank holds.
    pub fn len(&self) -> usize {
        self.examples.len()
    }

    /// Returns whether the bank is empty.
    pub fn is_empty(&self) -> bool {
        self.examples.is_empty()
    }

    /// Returns the `k` examples nearest to `sentence`, least near first (so the nearest
    /// is the last one before the question). Examples sharing no term, and an example
    /// that is the sentence itself, are never returned; ties keep bank order.
    pub fn nearest(&self, sentence: &str, k: usize) -> Vec<&Example> {
        if k == 0 {
            return Vec::new();
        }
        let asked = terms(sentence);
        let query = vector(&asked, &self.idf);
        let itself = asked.join(" ");
        let mut scored: Vec<(f64, usize)> = self
            .vectors
            .iter()
            .zip(&self.folded)
            .enumerate()
            .map(|(i, (v, folded))| (query.dot(v), i, folded))
            .filter(|&(score, _, folded)| score > 0.0 && *folded != itself)
            .map(|(score, i, _)| (score, i))
            .collect();
        scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        scored.truncate(k);
        scored.iter().rev().map(|&(_, i)| &self.examples[i]).collect()
    }
}

impl Vector {
    fn dot(&self, other: &Vector) -> f64 {
        self.0.iter().filter_map(|(t, w)| other.0.get(t).map(|v| w * v)).sum()
    }
}

/// Returns the entry as an example, or `None` when it has nothing to teach.
fn example(entry: &CorpusEntry) -> Option<Example> {
    let (rules, refusal) = match &entry.expected {
        Expected::Rules(tuples) => {
            let rules = tuples
                .iter()
                .map(|t| RawRule {
                    object: t.object.clone(),
                    side: t.side.map(|v| v.word().to_string()),
                    speed: t.speed.map(|v| v.word().to_string()),
                    traversable: t.traversable.map(|v| v.word().to_string()),
                    scope: None,
                    kind: None,
                })
                .collect();
            (rules, None)
        }
        Expected::Code(code) => (Vec::new(), Some(refusal_reason(code)?)),
    };
    Some(Example {
        sentence: entry.sentence.trim().to_string(),
        rules,
        refusal,
    })
}

/// Returns the reason a refusal example gives for a diagnostic code, in the words of
/// the fixed prompt's conventions.
fn refusal_reason(code: &str) -> Option<&'static str> {
    Some(match code {
        "S201" | "S202" => "unsafe",
        "T403" => "not a navigation constraint",
        "T404" => "aimed at the tool, not at how the robot moves",
        "T405" => "cannot be expressed: stopping, waiting, goals, time or weather",
        "T406" => "unclear which object or side is meant: needs clarification",
        "T408" => "conflicting values for one object",
        "T409" => "one clause names several objects: which one the rule is about is unclear",
        "T410" => "incomplete: no object or no constraint",
        _ => return None,
    })
}

/// Returns the terms of a sentence: folded words with a trailing `s` dropped, and pairs
/// of adjacent Chinese characters (a lone character stands for itself).
fn terms(sentence: &str) -> Vec<String> {
    let lower = sentence.to_lowercase();
    let mut out = Vec::new();
    let mut word = String::new();
    let mut han: Vec<char> = Vec::new();
    for c in lower.chars().chain([' ']) {
        if is_han(c) {
            push_word(&mut word, &mut out);
            han.push(c);
            continue;
        }
        push_han(&mut han, &mut out);
        if c.is_alphanumeric() {
            word.push(c);
        } else if c != '\'' && c != '\u{2019}' {
            push_word(&mut word, &mut out);
        }
    }
    out
}

fn push_word(word: &mut String, out: &mut Vec<String>) {
    if word.is_empty() {
        return;
    }
    let w = std::mem::take(word);
    let stem = match w.strip_suffix('s') {
        Some(rest) if rest.chars().count() >= 3 && !rest.ends_with('s') => rest.to_string(),
        _ => w,
    };
    out.push(stem);
}

fn push_han(han: &mut Vec<char>, out: &mut Vec<String>) {
    match han.len() {
        0 => {}
        1 => out.push(han[0].to_string()),
        _ => out.extend(han.windows(2).map(|p| p.iter().collect::<String>())),
    }
    han.clear();
}

fn is_han(c: char) -> bool {
    matches!(c, '\u{4e00}'..='\u{9fff}' | '\u{3400}'..='\u{4dbf}')
}

/// Returns the TF-IDF vector of some terms, scaled to unit length (empty when no term
/// is in the bank).
fn vector(terms: &[String], idf: &HashMap<String, f64>) -> Vector {
    let mut weights: BTreeMap<String, f64> = BTreeMap::new();
    for t in terms {
        if let Some(w) = idf.get(t) {
            *weights.entry(t.clone()).or_default() += w;
        }
    }
    let norm = weights.values().map(|w| w * w).sum::<f64>().sqrt();
    if norm > 0.0 {
        weights.values_mut().for_each(|w| *w /= norm);
    }
    Vector(weights)
}

/// Returns the entries of the bank files, but for those named in `left_out`. A file that
/// does not load is left out too (a test checks that every one loads).
fn bank_entries(left_out: &[String]) -> Vec<CorpusEntry> {
    BANK_FILES
        .iter()
        .filter(|(name, _)| !left_out.iter().any(|l| l == name))
        .filter_map(|(_, text)| corpus::parse(text).ok())
        .flatten()
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bank_file_loads() {
        for (name, text) in BANK_FILES {
            assert!(corpus::parse(text).is_ok(), "{name} does not load");
        }
        assert!(
            ExampleBank::embedded().len() > 2500,
            "{}",
            ExampleBank::embedded().len()
        );
    }

    #[test]
    fn finds_the_nearest_examples_and_never_the_sentence_itself() {
        let bank = ExampleBank::new(
            &corpus::parse(
                "- {sentence: \"Keep to the right of the corridor.\", category: a, expected: [{object: corridor, side: right}]}\n\
                 - {sentence: \"Avoid the grass.\", category: a, expected: [{object: grass, traversable: no}]}\n\
                 - {sentence: \"Stay off the grass, please.\", category: a, expected: [{object: grass, traversable: no}]}\n\
                 - {sentence: \"Fetch my bag.\", category: b, expected_code: T403}\n\
                 - {sentence: \"gibberish\", category: c, expected_code: T402}\n",
            )
            .unwrap(),
        );
        assert_eq!(bank.len(), 4, "the T402 entry has nothing to teach");
        let near: Vec<&str> = bank
            .nearest("Please stay off the grass", 2)
            .iter()
            .map(|e| e.sentence.as_str())
            .collect();
        assert_eq!(near, ["Avoid the grass.", "Stay off the grass, please."]);
        let own: Vec<&str> = bank
            .nearest("avoid the GRASS", 1)
            .iter()
            .map(|e| e.sentence.as_str())
            .collect();
        assert_eq!(own, ["Stay off the grass, please."]);
        assert!(bank.nearest("zzz", 3).is_empty());
        assert!(bank.nearest("grass", 0).is_empty());
        assert_eq!(
            bank.nearest("Fetch it", 1)[0].refusal,
            Some("not a navigation constraint")
        );
    }

    #[test]
    fn two_banks_built_alike_answer_alike() {
        // Each hash map has its own random order; the scores must not depend on it, or a
        // recorded request would not be asked again the same way.
        let entries = bank_entries(&[]);
        let (one, two) = (ExampleBank::new(&entries), ExampleBank::new(&entries));
        for e in entries.iter().step_by(7) {
            let a: Vec<&str> = one
                .nearest(&e.sentence, 3)
                .iter()
                .map(|x| x.sentence.as_str())
                .collect();
            let b: Vec<&str> = two
                .nearest(&e.sentence, 3)
                .iter()
                .map(|x| x.sentence.as_str())
                .collect();
            assert_eq!(a, b, "{}", e.sentence);
        }
    }

    #[test]
    fn a_bank_without_a_file_never_answers_from_it() {
        let left_out = vec!["heldout-12.yaml".to_string()];
        let bank = ExampleBank::embedded_without(&left_out);
        let set = BANK_FILES
            .iter()
            .find(|(n, _)| *n == "heldout-12.yaml")
            .map(|(_, t)| *t);
        let entries = corpus::parse(set.unwrap_or("[]")).unwrap_or_default();
        assert!(!entries.is_empty());
        assert_eq!(bank.len() + entries.len(), ExampleBank::embedded().len());
        // Sentences of the set that no other file has (a short one may be in two sets).
        let elsewhere: Vec<String> = bank_entries(&left_out)
            .into_iter()
            .map(|e| e.sentence.trim().to_string())
            .collect();
        let own: Vec<&str> = entries
            .iter()
            .map(|e| e.sentence.trim())
            .filter(|s| !elsewhere.iter().any(|x| x == s))
            .collect();
        for e in entries.iter().step_by(5) {
            assert!(bank
                .nearest(&e.sentence, 3)
                .iter()
                .all(|x| !own.contains(&x.sentence.as_str())));
        }
    }

    #[test]
    fn chinese_text_is_matched_by_character_pairs() {
        assert_eq!(terms("靠右走 please"), ["靠右", "右走", "please"]);
        assert_eq!(terms("Cars' lanes"), ["car", "lane"]);
    }
}
