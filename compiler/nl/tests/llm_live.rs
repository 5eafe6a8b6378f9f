//! Live tests against a real OpenAI-compatible server. Both are `#[ignore]`d: CI never has
//! a server, and replays of recorded exchanges (`llm_replay.rs`) cover the client there.
//! Run them with a server, for example the local llama.cpp one:
//!
//! ```sh
//! NORMC_LLM_TEST_URL=http://127.0.0.1:8765/v1 cargo test -p normnav-nl --test llm_live -- --ignored --nocapture
//! ```
//!
//! Without `NORMC_LLM_TEST_URL` they fail and say so. `live_corpus_accuracy` runs a
//! corpus (`NORMC_LLM_CORPUS`, default `tests/corpus/instructions.yaml`) and prints the
//! exact-match accuracy per category, of the first answer and after the repair rounds,
//! scored by `nl::corpus` as the offline parser is (a refusal matches when no rule is
//! given and an error is reported). `NORMC_LLM_RECORD=DIR` also records every exchange
//! there; `NORMC_LLM_STRIDE=n` keeps every n-th case (starting at `NORMC_LLM_OFFSET`) and
//! `NORMC_LLM_LIMIT=n` the first n (for slow machines). `NORMC_LLM_EXAMPLES=n` sets the
//! retrieved examples and `NORMC_LLM_BANK_LEFT_OUT=a.yaml,b.yaml` leaves bank files out.

use compiler::model::{Context, Options};
use compiler::ontology::Ontology;
use nl::corpus::{self, CorpusEntry, Refusals};
use nl::llm::{LlmBackend, LlmConfig, Preset};
use nl::{Backend, SentenceResult};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Returns the server's base URL; without one, the test fails with the reason.
fn live_url() -> String {
    match std::env::var("NORMC_LLM_TEST_URL") {
        Ok(url) if !url.is_empty() => url,
        _ => panic!("NORMC_LLM_TEST_URL is not set: this test needs a live OpenAI-compatible server"),
    }
}

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
}

fn env_number<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn backend(url: &str, rounds: u32) -> LlmBackend {
    let preset = std::env::var("NORMC_LLM_TEST_PRESET")
        .ok()
        .and_then(|p| Preset::from_name(&p));
    let preset = preset.unwrap_or_else(|| Preset::guess(url));
    let model = std::env::var("NORMC_LLM_TEST_MODEL").unwrap_or_else(|_| preset.default_model().to_string());
    let mut config = LlmConfig::new(url, model, preset);
    config.api_key = std::env::var("NORMC_API_KEY")
        .ok()
        .map(|k| nl::llm::config::ApiKey::new(k, "NORMC_API_KEY"));
    config.repair_rounds = rounds;
    config.read_timeout = Duration::from_secs(300);
    config.record_dir = std::env::var("NORMC_LLM_RECORD").ok().map(PathBuf::from);
    config.grammar = std::env::var("NORMC_LLM_TEST_GRAMMAR").is_ok_and(|v| v == "1");
    config.examples = env_number("NORMC_LLM_EXAMPLES", config.examples);
    // NORMC_LLM_BANK_LEFT_OUT=dev-15.yaml,... leaves bank files out (a development sample
    // drawn from a bank file is then not answered from its own file's neighbours).
    config.bank_left_out = std::env::var("NORMC_LLM_BANK_LEFT_OUT")
        .map(|v| {
            v.split(',')
                .map(|f| f.trim().to_string())
                .filter(|f| !f.is_empty())
                .collect()
        })
        .unwrap_or_default();
    LlmBackend::new(config).unwrap()
}

/// Returns the one instruction of an entry's corpus source.
fn instruction(entry: &CorpusEntry) -> nl::Instruction {
    let file = nl::instructions::split(&corpus::source(std::slice::from_ref(entry)).text);
    file.instructions
        .into_iter()
        .next()
        .expect("a corpus entry is one instruction")
}

#[test]
#[ignore = "needs a live server: NORMC_LLM_TEST_URL"]
fn live_server_answers_the_paper_instructions() {
    let url = live_url();
    let text = "Keep to the right side of the road.\n\nAvoid entering the grass.\n\nSlow down near the car.\n";
    let file = nl::instructions::split(text);
    let mut llm = backend(&url, 2);
    let results = llm.parse(&file.instructions, &context());
    for r in &results {
        println!("{:?} -> {:?} {:?}", r.instruction.sentence, r.rules, r.diagnostics);
        let transport = r
            .diagnostics
            .iter()
            .any(|d| ["M501", "M502", "M503", "M504", "M505"].contains(&d.code));
        assert!(!transport, "{:?}", r.diagnostics);
    }
    assert!(
        results.iter().any(|r| !r.rules.is_empty()),
        "no instruction gave a rule"
    );
}

#[test]
#[ignore = "needs a live server: NORMC_LLM_TEST_URL"]
fn live_corpus_accuracy() {
    let url = live_url();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let corpus = std::env::var("NORMC_LLM_CORPUS").unwrap_or_else(|_| "tests/corpus/instructions.yaml".into());
    let entries = corpus::load(root.join(corpus)).unwrap_or_else(|e| panic!("{e}"));
    // NORMC_LLM_STRIDE=n keeps every n-th case: a sample across all categories.
    let stride = env_number("NORMC_LLM_STRIDE", 1usize).max(1);
    let entries: Vec<CorpusEntry> = entries
        .into_iter()
        .skip(env_number("NORMC_LLM_OFFSET", 0))
        .step_by(stride)
        .take(env_number("NORMC_LLM_LIMIT", usize::MAX))
        .collect();
    let rounds = env_number("NORMC_LLM_REPAIR_ROUNDS", 2u32);
    let mut llm = backend(&url, rounds);
    let ctx = context();
    let started = std::time::Instant::now();
    let (mut first, mut last) = (Vec::new(), Vec::new());
    for entry in &entries {
        let result = llm.parse(&[instruction(entry)], &ctx).remove(0);
        let trace = llm.traces().last().expect("every request leaves a trace").clone();
        // The first answer as if no repair round had followed.
        let first_result = SentenceResult {
            instruction: result.instruction.clone(),
            rules: if trace.first_accepted {
                trace.first.clone()
            } else {
                Vec::new()
            },
            diagnostics: if trace.first_accepted {
                Vec::new()
            } else {
                vec![grammar::Diagnostic::error(
                    "M512",
                    "first answer not accepted",
                    grammar::Span::default(),
                    "",
                )]
            },
        };
        let ok = |r: &SentenceResult| corpus::matches_with(&entry.expected, r, Refusals::AnyError);
        let codes: Vec<&str> = result.diagnostics.iter().map(|d| d.code).collect();
        println!(
            "{} {} [{}] {:?} -> {:?} {codes:?} rounds={} answers={:?}",
            if ok(&first_result) { "ok " } else { "BAD" },
            if ok(&result) { "ok " } else { "BAD" },
            entry.category,
            entry.sentence,
            result.rules,
            trace.repair_rounds,
            trace.answers
        );
        first.push(first_result);
        last.push(result);
    }
    println!(
        "\nfirst answer:\n{}",
        corpus::score_with(&entries, &first, Refusals::AnyError).table()
    );
    println!(
        "after {rounds} repair round(s):\n{}",
        corpus::score_with(&entries, &last, Refusals::AnyError).table()
    );
    println!("took {:.0} s", started.elapsed().as_secs_f64());
}
