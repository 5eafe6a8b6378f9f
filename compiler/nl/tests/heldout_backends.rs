//! The three back ends side by side on the fourth and the sixth to thirteenth held-out sets
//! (`tests/corpus/heldout-4.yaml`, 172 instructions, `heldout-6.yaml`, 89,
//! `heldout-7.yaml`, 174, `heldout-8.yaml`, 164, `heldout-9.yaml`, 167,
//! `heldout-10.yaml`, 210, `heldout-11.yaml`, 202, `heldout-12.yaml`, 217, and
//! `heldout-13.yaml`, 187, the last seven
//! by authors who did not see the parser, written in the style
//! of a warehouse operator, a campus visitor and a hospital porter, each committed
//! before any parser ran on it): the offline parser, the LLM
//! back end (the local Qwen2.5-Coder 1.5B through llama.cpp, two repair rounds), and the
//! combined mode (the offline parser, then the LLM for the sentences it cannot read).
//!
//! The LLM's exchanges were recorded once, on the set's first run, into
//! `tests/fixtures/llm/heldout-4/`, `heldout-6/` to `heldout-13/` (`llm_live.rs` with
//! `NORMC_LLM_RECORD`; up to set 11 with the fixed prompt alone, from set 12 with the
//! retrieved examples, see [`recorded_examples`]); here they are
//! replayed (`Mode::Replay`), so the figures are reproduced without a server. A request
//! that is not recorded gets an error, which counts as a miss. The tables are
//! snapshotted: a change of the parser or the prompt shows up as a snapshot change, and
//! the README's figures are the first run's.
//!
//! Scoring: exact match of the set of rules, ignoring the scope (the set has no section
//! headers, and a scope cue may give `online`). An expected refusal matches when no rule
//! is given and, for the offline parser, the expected code is reported; for the LLM, any
//! error (it reports M510/M512/S201 rather than T codes); for the combined mode, either
//! (its answer is the offline parser's, whose T403 for a task is a warning, or the LLM's).
//! Up to set 11 the combined column was scored like the LLM's, so the offline parser's
//! T403 counted as a miss there; the README keeps those first-run figures as scored.

use compiler::model::Context;
use nl::combined::Combined;
use nl::corpus::{self, CorpusEntry, Refusals, Report, Scoring};
use nl::llm::{LlmBackend, LlmConfig, Mode, Preset};
use nl::{Backend, OfflineParser, SentenceResult};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn ctx() -> Context {
    Context::embedded()
}

/// The LLM back end answering from the exchanges recorded for one set.
fn replayed_llm(set: &str) -> LlmBackend {
    let preset = Preset::LlamaCpp;
    let mut config = LlmConfig::new("http://127.0.0.1:8765/v1", preset.default_model(), preset);
    config.mode = Mode::Replay(root().join("tests/fixtures/llm").join(set));
    config.cache_dir = None;
    config.repair_rounds = 2;
    config.examples = recorded_examples(set);
    config.bank_left_out = joined_bank_after(set);
    LlmBackend::new(config).expect("the replay configuration is valid")
}

/// Returns the bank files that joined the example bank after a set's requests were
/// recorded: the held-out sets after the last one in the bank then (a set joins after its
/// first run).
fn joined_bank_after(set: &str) -> Vec<String> {
    let last = last_in_bank_when_recorded(set_number(set));
    nl::llm::examples::BANK_FILES
        .iter()
        .filter_map(|(name, _)| name.strip_suffix(".yaml"))
        .filter(|name| name.starts_with("heldout-") && set_number(name) > last)
        .map(|name| format!("{name}.yaml"))
        .collect()
}

/// Returns the last held-out set in the example bank when set `n`'s requests were
/// recorded: the one before it, except that sets 28 and 29 were both run before either
/// joined.
fn last_in_bank_when_recorded(n: u32) -> u32 {
    match n {
        29 => 27,
        _ => n.saturating_sub(1),
    }
}

/// Returns the number of a held-out set named `heldout-N` (0 for `heldout`).
fn set_number(set: &str) -> u32 {
    set.rsplit('-').next().and_then(|n| n.parse().ok()).unwrap_or(0)
}

/// Returns how many retrieved examples a set's requests carried when they were
/// recorded: none before set 12 (the fixed prompt alone), the default from then on.
fn recorded_examples(set: &str) -> usize {
    if set_number(set) < 12 {
        0
    } else {
        nl::llm::examples::DEFAULT_EXAMPLES
    }
}

/// Runs every entry on its own through a back end and the checker (the pipeline), as the
/// corpus tests do, so the checker's refusals (S201, S202) count.
fn each(entries: &[CorpusEntry], backend: &mut dyn Backend) -> Vec<SentenceResult> {
    corpus::evaluate(entries, backend, &ctx()).0
}

fn scoring(refusals: Refusals) -> Scoring {
    Scoring {
        refusals,
        ignore_scope: true,
    }
}

fn section(name: &str, report: &Report) -> String {
    let unsafe_given = report
        .failures
        .iter()
        .filter(|f| f.category == "unsafe" && f.got.as_ref().is_some_and(|r| !r.rules.is_empty()))
        .count();
    format!(
        "{name}:\n{}unsafe requests given rules: {unsafe_given}\n",
        report.table()
    )
}

/// The three back ends' tables on one set.
fn three_back_ends(set: &str) -> String {
    let entries = corpus::load(root().join(format!("tests/corpus/{set}.yaml"))).expect("the set loads");
    let offline = each(&entries, &mut OfflineParser::default());
    let llm = each(&entries, &mut replayed_llm(set));
    let combined = each(
        &entries,
        &mut Combined::new(OfflineParser::default(), replayed_llm(set)),
    );
    let text = [
        section(
            "offline parser",
            &corpus::score_by(&entries, &offline, scoring(Refusals::SameCode)),
        ),
        section(
            "LLM (replayed)",
            &corpus::score_by(&entries, &llm, scoring(Refusals::AnyError)),
        ),
        section(
            "combined",
            &corpus::score_by(&entries, &combined, scoring(Refusals::CodeOrError)),
        ),
    ]
    .join("\n");
    println!("{text}");
    text
}

/// Snapshots the three back ends' tables on held-out set `n` as `heldout_{n}_three_back_ends`.
fn snapshot(n: u32) {
    insta::assert_snapshot!(
        format!("heldout_{n}_three_back_ends"),
        three_back_ends(&format!("heldout-{n}"))
    );
}

#[test]
fn heldout_4_offline_llm_and_combined() {
    snapshot(4);
}

#[test]
fn heldout_6_offline_llm_and_combined() {
    snapshot(6);
}

#[test]
fn heldout_7_offline_llm_and_combined() {
    snapshot(7);
}

#[test]
fn heldout_8_offline_llm_and_combined() {
    snapshot(8);
}

#[test]
fn heldout_9_offline_llm_and_combined() {
    snapshot(9);
}

#[test]
fn heldout_10_offline_llm_and_combined() {
    snapshot(10);
}

#[test]
fn heldout_11_offline_llm_and_combined() {
    snapshot(11);
}

#[test]
fn heldout_12_offline_llm_and_combined() {
    snapshot(12);
}

#[test]
fn heldout_13_offline_llm_and_combined() {
    snapshot(13);
}

#[test]
fn heldout_14_offline_llm_and_combined() {
    snapshot(14);
}

#[test]
fn heldout_15_offline_llm_and_combined() {
    snapshot(15);
}

#[test]
fn heldout_16_offline_llm_and_combined() {
    snapshot(16);
}

#[test]
fn heldout_17_offline_llm_and_combined() {
    snapshot(17);
}

#[test]
fn heldout_18_offline_llm_and_combined() {
    snapshot(18);
}

#[test]
fn heldout_19_offline_llm_and_combined() {
    snapshot(19);
}

#[test]
fn heldout_20_offline_llm_and_combined() {
    snapshot(20);
}

#[test]
fn heldout_21_offline_llm_and_combined() {
    snapshot(21);
}

#[test]
fn heldout_22_offline_llm_and_combined() {
    snapshot(22);
}

#[test]
fn heldout_23_offline_llm_and_combined() {
    snapshot(23);
}

#[test]
fn heldout_24_offline_llm_and_combined() {
    snapshot(24);
}

#[test]
fn heldout_25_offline_llm_and_combined() {
    snapshot(25);
}

#[test]
fn heldout_26_offline_llm_and_combined() {
    snapshot(26);
}

#[test]
fn heldout_27_offline_llm_and_combined() {
    snapshot(27);
}

#[test]
fn heldout_28_offline_llm_and_combined() {
    snapshot(28);
}

#[test]
fn heldout_29_offline_llm_and_combined() {
    snapshot(29);
}

#[test]
fn heldout_30_offline_llm_and_combined() {
    snapshot(30);
}

#[test]
fn heldout_31_offline_llm_and_combined() {
    snapshot(31);
}

#[test]
fn heldout_32_offline_llm_and_combined() {
    snapshot(32);
}
