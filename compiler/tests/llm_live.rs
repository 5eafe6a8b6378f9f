//! Live tests against a real OpenAI-compatible server, only when `NORMC_LLM_TEST_URL`
//! is set (for example the local llama.cpp server at `http://127.0.0.1:8765/v1`).
//!
//! `cargo test -p normnav-compiler --test llm_live -- --ignored --nocapture` runs the
//! corpus (`NORMC_LLM_CORPUS`, default `tests/corpus/instructions.yaml`) and prints the
//! exact-match accuracy per category, of the first answer and after the repair rounds.
//! `NORMC_LLM_RECORD=DIR` also records every exchange there; `NORMC_LLM_STRIDE=n` keeps every
//! n-th case (starting at `NORMC_LLM_OFFSET`) and `NORMC_LLM_LIMIT=n` the first n (for slow machines).

use compiler::model::{Context, Options};
use compiler::nl::llm::{LlmBackend, LlmConfig, Preset};
use compiler::nl::{Backend, Instruction, Tuple};
use compiler::ontology::Ontology;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

fn live_url() -> Option<String> {
    let url = std::env::var("NORMC_LLM_TEST_URL").ok().filter(|u| !u.is_empty());
    if url.is_none() {
        // Written to the stderr handle, not with eprintln!, so the test harness does not capture it.
        use std::io::Write as _;
        let _ = std::io::stderr().write_all(b"skipped: NORMC_LLM_TEST_URL not set\n");
    }
    url
}

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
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
        .map(|k| compiler::nl::llm::config::ApiKey::new(k, "NORMC_API_KEY"));
    config.repair_rounds = rounds;
    config.read_timeout = Duration::from_secs(300);
    config.record_dir = std::env::var("NORMC_LLM_RECORD").ok().map(PathBuf::from);
    config.grammar = std::env::var("NORMC_LLM_TEST_GRAMMAR").is_ok_and(|v| v == "1");
    LlmBackend::new(config).unwrap()
}

fn instructions(sentences: &[String]) -> Vec<Instruction> {
    let scoped: Vec<(String, String)> = sentences.iter().map(|s| (s.clone(), "offline".to_string())).collect();
    scoped_instructions(&scoped)
}

fn scoped_instructions(sentences: &[(String, String)]) -> Vec<Instruction> {
    let mut offset = 0;
    sentences
        .iter()
        .enumerate()
        .map(|(i, (s, scope))| {
            let span = grammar::Span::new(offset, offset + s.len());
            offset += s.len() + 1;
            Instruction {
                sentence: s.clone(),
                scope: if scope == "online" {
                    grammar::ast::Scope::Online
                } else {
                    grammar::ast::Scope::Offline
                },
                line: i as u32 + 1,
                span,
            }
        })
        .collect()
}

#[test]
fn live_server_answers_the_paper_instructions() {
    let Some(url) = live_url() else {
        return;
    };
    let sentences: Vec<String> = [
        "Keep to the right side of the road.",
        "Avoid entering the grass.",
        "Slow down near the car.",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut llm = backend(&url, 2);
    let results = llm.parse(&instructions(&sentences), &context());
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

/// One corpus entry: expected tuples, or an expected error code (then: no rule).
struct Case {
    sentence: String,
    scope: String,
    category: String,
    expected: Option<Vec<Tuple>>,
}

fn field(v: &serde_yaml::Value, name: &str) -> Option<String> {
    v.get(name).and_then(|x| x.as_str()).map(str::to_string)
}

fn load_corpus(path: &Path) -> Vec<Case> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let entries: Vec<serde_yaml::Value> = serde_yaml::from_str(&text).unwrap();
    entries
        .iter()
        .map(|e| Case {
            sentence: field(e, "sentence").unwrap(),
            scope: field(e, "scope").unwrap_or_else(|| "offline".into()),
            category: field(e, "category").unwrap_or_else(|| "other".into()),
            expected: e.get("expected").and_then(|x| x.as_sequence()).map(|rules| {
                rules
                    .iter()
                    .map(|r| Tuple {
                        object: field(r, "object"),
                        side: field(r, "side"),
                        speed: field(r, "speed"),
                        traversable: field(r, "traversable"),
                        scope: field(r, "scope")
                            .or_else(|| field(e, "scope"))
                            .unwrap_or_else(|| "offline".into()),
                    })
                    .collect()
            }),
        })
        .collect()
}

fn sorted(mut tuples: Vec<Tuple>) -> Vec<Tuple> {
    tuples.sort_by(|a, b| format!("{a:?}").cmp(&format!("{b:?}")));
    tuples
}

/// Exact match: the same set of tuples; for an expected refusal, no rule and an error.
fn matches(case: &Case, rules: &[Tuple], has_error: bool) -> bool {
    match &case.expected {
        Some(expected) => sorted(expected.clone()) == sorted(rules.to_vec()),
        None => rules.is_empty() && has_error,
    }
}

#[test]
#[ignore = "needs a live server: NORMC_LLM_TEST_URL"]
fn live_corpus_accuracy() {
    let Some(url) = live_url() else {
        return;
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let corpus = std::env::var("NORMC_LLM_CORPUS").unwrap_or_else(|_| "tests/corpus/instructions.yaml".into());
    let cases = load_corpus(&root.join(corpus));
    let limit: usize = std::env::var("NORMC_LLM_LIMIT")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(usize::MAX);
    // NORMC_LLM_STRIDE=n keeps every n-th case: a sample across all categories.
    let stride: usize = std::env::var("NORMC_LLM_STRIDE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1)
        .max(1);
    let offset: usize = std::env::var("NORMC_LLM_OFFSET")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    let cases: Vec<Case> = cases.into_iter().skip(offset).step_by(stride).take(limit).collect();
    let rounds = std::env::var("NORMC_LLM_REPAIR_ROUNDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2);
    let mut llm = backend(&url, rounds);
    let sentences: Vec<(String, String)> = cases.iter().map(|c| (c.sentence.clone(), c.scope.clone())).collect();
    let ctx = context();
    let mut tally: BTreeMap<String, [usize; 3]> = BTreeMap::new();
    let started = std::time::Instant::now();
    for (case, ins) in cases.iter().zip(scoped_instructions(&sentences)) {
        let result = llm.parse(std::slice::from_ref(&ins), &ctx).remove(0);
        let trace = llm.traces().last().unwrap().clone();
        let has_error = result.diagnostics.iter().any(|d| d.is_error());
        let first_error = trace.first.is_empty() || !trace.first_accepted;
        let first_ok = matches(case, if trace.first_accepted { &trace.first } else { &[] }, first_error);
        let final_ok = matches(case, &result.rules, has_error);
        let t = tally.entry(case.category.clone()).or_default();
        t[0] += 1;
        t[1] += usize::from(first_ok);
        t[2] += usize::from(final_ok);
        let codes: Vec<&str> = result.diagnostics.iter().map(|d| d.code).collect();
        println!(
            "{} {} [{}] {:?} -> {:?} {codes:?} rounds={} answers={:?}",
            if first_ok { "ok " } else { "BAD" },
            if final_ok { "ok " } else { "BAD" },
            case.category,
            case.sentence,
            result.rules.iter().map(|t| format!("{t:?}")).collect::<Vec<_>>(),
            trace.repair_rounds,
            trace.answers
        );
    }
    print_table(&tally, rounds, started.elapsed());
}

fn print_table(tally: &BTreeMap<String, [usize; 3]>, rounds: u32, took: Duration) {
    println!("\n| category | n | first answer | after {rounds} repair round(s) |\n|---|---|---|---|");
    let mut sum = [0usize; 3];
    for (cat, t) in tally {
        println!(
            "| {cat} | {} | {} ({:.0}%) | {} ({:.0}%) |",
            t[0],
            t[1],
            pct(t[1], t[0]),
            t[2],
            pct(t[2], t[0])
        );
        for i in 0..3 {
            sum[i] += t[i];
        }
    }
    println!(
        "| all | {} | {} ({:.1}%) | {} ({:.1}%) |",
        sum[0],
        sum[1],
        pct(sum[1], sum[0]),
        sum[2],
        pct(sum[2], sum[0])
    );
    println!("took {:.0} s", took.as_secs_f64());
}

fn pct(a: usize, b: usize) -> f64 {
    if b == 0 {
        0.0
    } else {
        100.0 * a as f64 / b as f64
    }
}
