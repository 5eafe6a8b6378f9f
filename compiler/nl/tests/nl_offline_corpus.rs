//! Exact-match accuracy of the offline parser on the corpus (asserted) and on the
//! held-out paraphrases (reported), through the full pipeline so that the checker's
//! refusals (S201) count. Per-sentence rules and codes are snapshotted.

use compiler::model::Context;
use nl::corpus::{self, CorpusEntry, Report};
use nl::{emit, OfflineParser, SentenceResult};
use serde::Serialize;
use std::path::PathBuf;

fn ctx() -> Context {
    Context::embedded()
}

fn corpus_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/corpus")
        .join(name)
}

#[derive(Serialize)]
struct Row {
    sentence: String,
    category: String,
    rules: Vec<String>,
    codes: Vec<&'static str>,
}

fn rows(entries: &[CorpusEntry], results: &[SentenceResult]) -> Vec<Row> {
    entries
        .iter()
        .zip(results)
        .map(|(e, r)| Row {
            sentence: e.sentence.clone(),
            category: e.category.clone(),
            rules: r.rules.iter().map(|t| emit::rule_line(t, None)).collect(),
            codes: r.diagnostics.iter().map(|d| d.code).collect(),
        })
        .collect()
}

fn print_report(name: &str, report: &Report) {
    println!("{name}:\n{}", report.table());
    for f in &report.failures {
        let got = f.got.as_ref().map(|r| {
            let rules: Vec<String> = r.rules.iter().map(|t| emit::rule_line(t, None)).collect();
            let codes: Vec<&str> = r.diagnostics.iter().map(|d| d.code).collect();
            format!("{rules:?} {codes:?}")
        });
        println!(
            "  MISS [{}] {:?}\n    expected {:?}\n    got      {:?}",
            f.category, f.sentence, f.expected, got
        );
    }
}

fn run(name: &str) -> (Vec<CorpusEntry>, Vec<SentenceResult>, Report) {
    let entries = corpus::load(corpus_file(name)).expect("corpus loads");
    let mut parser = OfflineParser::default();
    let (results, report) = corpus::evaluate(&entries, &mut parser, &ctx());
    assert_eq!(results.len(), entries.len(), "one result per corpus entry");
    assert_eq!(report.overall().total, entries.len());
    (entries, results, report)
}

#[test]
fn corpus_accuracy_is_at_least_95_percent() {
    let (entries, results, report) = run("instructions.yaml");
    print_report("corpus", &report);
    assert!(entries.len() >= 160, "the corpus has {} entries", entries.len());
    insta::assert_yaml_snapshot!("corpus_tuples", rows(&entries, &results));
    assert!(
        report.accuracy() >= 0.95,
        "exact-match accuracy {:.1}% is below 95%",
        100.0 * report.accuracy()
    );
}

#[test]
fn heldout_accuracy_is_reported() {
    let (entries, results, report) = run("heldout.yaml");
    print_report("held-out", &report);
    assert!(entries.len() >= 30);
    insta::assert_yaml_snapshot!("heldout_tuples", rows(&entries, &results));
}

#[test]
fn second_heldout_batch_accuracy_is_reported() {
    let (entries, results, report) = run("heldout-2.yaml");
    print_report("held-out (second batch)", &report);
    assert!(entries.len() >= 30);
    insta::assert_yaml_snapshot!("heldout2_tuples", rows(&entries, &results));
}

#[test]
fn third_heldout_batch_accuracy_is_reported() {
    let (entries, results, report) = run("heldout-3.yaml");
    print_report("held-out (third batch)", &report);
    assert!(entries.len() >= 30);
    insta::assert_yaml_snapshot!("heldout3_tuples", rows(&entries, &results));
}

/// Runs a held-out set written without section headers and prints its report, then
/// the same ignoring the scope (a scope cue such as `for now` may rightly give `online`).
fn unscoped_report(file: &str, label: &str) -> (Vec<CorpusEntry>, Vec<SentenceResult>) {
    let (entries, results, report) = run(file);
    print_report(label, &report);
    let scoring = corpus::Scoring {
        ignore_scope: true,
        ..corpus::Scoring::default()
    };
    let unscoped = corpus::score_by(&entries, &results, scoring);
    println!("{label}, ignoring the scope:\n{}", unscoped.table());
    (entries, results)
}

/// Reports held-out set `n` (`tests/corpus/heldout-{n}.yaml`, at least `min` entries,
/// with no section headers) and snapshots every answer as `heldout{n}_tuples`.
fn heldout_set(n: u32, ordinal: &str, min: usize) {
    let (entries, results) = unscoped_report(&format!("heldout-{n}.yaml"), &format!("held-out ({ordinal} batch)"));
    assert!(entries.len() >= min);
    insta::assert_yaml_snapshot!(format!("heldout{n}_tuples"), rows(&entries, &results));
}

#[test]
fn fifth_heldout_batch_accuracy_is_reported() {
    heldout_set(5, "fifth", 70);
}

#[test]
fn sixth_heldout_batch_accuracy_is_reported() {
    // 89 instructions committed before any back end first ran on them; the first run's
    // figures are the README's (`heldout_backends.rs` has the LLM side by side).
    heldout_set(6, "sixth", 80);
}

#[test]
fn seventh_heldout_batch_accuracy_is_reported() {
    // 174 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(7, "seventh", 150);
}

#[test]
fn eighth_heldout_batch_accuracy_is_reported() {
    // 164 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(8, "eighth", 150);
}

#[test]
fn ninth_heldout_batch_accuracy_is_reported() {
    // 167 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(9, "ninth", 150);
}

#[test]
fn tenth_heldout_batch_accuracy_is_reported() {
    // 210 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(10, "tenth", 200);
}

#[test]
fn eleventh_heldout_batch_accuracy_is_reported() {
    // 202 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(11, "eleventh", 200);
}

#[test]
fn fourth_heldout_batch_accuracy_is_reported() {
    // 172 instructions in the style of a warehouse operator, a campus visitor and a
    // hospital porter, committed before the parser first ran on it; the first run's
    // figures are the README's (see also `heldout_backends.rs` for the LLM side by side).
    heldout_set(4, "fourth", 150);
}

#[test]
fn development_sets_are_snapshotted() {
    // Written blind like the held-out sets, but used to find what the parser misses (and as
    // LLM example-bank material): every answer is snapshotted so a change is reviewed.
    for n in 11..=15 {
        let file = format!("dev-{n}.yaml");
        let (entries, results) = unscoped_report(&file, &format!("development set {n}"));
        assert!(entries.len() >= 190, "{file}");
        insta::assert_yaml_snapshot!(format!("dev{n}_tuples"), rows(&entries, &results));
    }
}

#[test]
fn twelfth_heldout_batch_accuracy_is_reported() {
    // 217 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(12, "twelfth", 200);
}

#[test]
fn thirteenth_heldout_batch_accuracy_is_reported() {
    // 187 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(13, "thirteenth", 180);
}

#[test]
fn fourteenth_heldout_batch_accuracy_is_reported() {
    // 214 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(14, "fourteenth", 200);
}

#[test]
fn fifteenth_heldout_batch_accuracy_is_reported() {
    // 232 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(15, "fifteenth", 220);
}

#[test]
fn sixteenth_heldout_batch_accuracy_is_reported() {
    // 218 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(16, "sixteenth", 210);
}

#[test]
fn seventeenth_heldout_batch_accuracy_is_reported() {
    // 231 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(17, "seventeenth", 225);
}

#[test]
fn eighteenth_heldout_batch_accuracy_is_reported() {
    // 210 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(18, "eighteenth", 205);
}

#[test]
fn nineteenth_heldout_batch_accuracy_is_reported() {
    // 216 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(19, "nineteenth", 210);
}

#[test]
fn twentieth_heldout_batch_accuracy_is_reported() {
    // 160 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(20, "twentieth", 155);
}

#[test]
fn twenty_first_heldout_batch_accuracy_is_reported() {
    // 168 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(21, "twenty-first", 165);
}

#[test]
fn twenty_second_heldout_batch_accuracy_is_reported() {
    // 168 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(22, "twenty-second", 158);
}

#[test]
fn twenty_third_heldout_batch_accuracy_is_reported() {
    // 168 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(23, "twenty-third", 168);
}

#[test]
fn twenty_fourth_heldout_batch_accuracy_is_reported() {
    // 168 instructions by an author who did not see the parser, committed before any back
    // end first ran on them; the first run's figures are the README's.
    heldout_set(24, "twenty-fourth", 168);
}

#[test]
fn twenty_fifth_heldout_batch_accuracy_is_reported() {
    heldout_set(25, "twenty-fifth", 168);
}

#[test]
fn twenty_sixth_heldout_batch_accuracy_is_reported() {
    heldout_set(26, "twenty-sixth", 168);
}

#[test]
fn twenty_seventh_heldout_batch_accuracy_is_reported() {
    heldout_set(27, "twenty-seventh", 168);
}

#[test]
fn twenty_eighth_heldout_batch_accuracy_is_reported() {
    heldout_set(28, "twenty-eighth", 168);
}

#[test]
fn twenty_ninth_heldout_batch_accuracy_is_reported() {
    heldout_set(29, "twenty-ninth", 168);
}

#[test]
fn thirtieth_heldout_batch_accuracy_is_reported() {
    heldout_set(30, "thirtieth", 168);
}

#[test]
fn thirty_first_heldout_batch_accuracy_is_reported() {
    heldout_set(31, "thirty-first", 168);
}

#[test]
fn thirty_second_heldout_batch_accuracy_is_reported() {
    heldout_set(32, "thirty-second", 168);
}
