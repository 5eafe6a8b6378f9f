//! Recorded and crafted model responses replayed through a real HTTP server on loopback
//! (mockito), with the resulting tuples, rule text, diagnostics and trace snapshotted.
//!
//! `tests/fixtures/llm/real/*.json` are exchanges recorded with `--record` from the local
//! Qwen2.5-Coder 1.5B server; each is served only for its exact request body, so the
//! test also proves the requests are byte-for-byte what was recorded.
//! `tests/fixtures/llm/crafted/*.yaml` are hand-written faults and odd answers.

use compiler::model::{Context, Options};
use compiler::ontology::Ontology;
use mockito::{Matcher, Server};
use nl::llm::cache::Record;
use nl::llm::config::ApiKey;
use nl::llm::{render, LlmBackend, LlmConfig, Mode, Preset};
use nl::{Backend, Instruction, SentenceResult};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// A key that must never appear in any output, record or cache file.
const SENTINEL: &str = "sk-SENTINEL-9f8e7d6c5b4a-never-print-me";

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/llm")
}

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
}

fn instruction(sentence: &str, scope: &str) -> Instruction {
    let prefix = if scope == "online" { "[online]\n" } else { "" };
    Instruction {
        sentence: sentence.to_string(),
        scope: if scope == "online" {
            grammar::ast::Scope::Online
        } else {
            grammar::ast::Scope::Offline
        },
        line: if prefix.is_empty() { 1 } else { 2 },
        span: grammar::Span::new(prefix.len(), prefix.len() + sentence.len()),
    }
}

/// A test configuration: millisecond backoff, short timeouts, the sentinel key.
fn test_config(url: &str, model: &str, preset: Preset) -> LlmConfig {
    let mut c = LlmConfig::new(url, model, preset);
    c.api_key = Some(ApiKey::new(SENTINEL, "NORMC_API_KEY"));
    c.read_timeout = Duration::from_secs(5);
    c.connect_timeout = Duration::from_secs(2);
    c.retry.base_delay = Duration::from_millis(1);
    c.retry.max_delay = Duration::from_millis(4);
    c.retry.max_retries = 2;
    // The fixtures were recorded with the fixed prompt alone.
    c.examples = 0;
    c
}

/// Renders what a back end made of one instruction, for a snapshot.
fn describe(result: &SentenceResult, llm: &LlmBackend) -> String {
    let mut s = format!(
        "instruction: {:?} ({:?})\n",
        result.instruction.sentence, result.instruction.scope
    );
    s.push_str("rules:\n");
    for t in &result.rules {
        let _ = writeln!(s, "  {}", render::rule_line(t, &result.instruction.sentence));
    }
    let _ = writeln!(s, "tuples: {}", serde_json::to_string(&result.rules).unwrap());
    s.push_str("diagnostics:\n");
    for d in &result.diagnostics {
        let labels: Vec<String> = d
            .labels
            .iter()
            .map(|l| format!("{}..{} {}", l.span.start, l.span.end, l.message))
            .collect();
        let _ = writeln!(s, "  - {} {:?}: {}", d.code, d.severity, d.message);
        let _ = writeln!(s, "    labels: {labels:?}");
        if let Some(h) = &d.help {
            let _ = writeln!(s, "    help: {h}");
        }
    }
    // Whole seconds come from Retry-After (or its cap); jittered backoffs print as `backoff`.
    if let Some(t) = llm.traces().last() {
        let waits: Vec<String> = t
            .waits
            .iter()
            .map(|w| {
                if w.subsec_nanos() == 0 {
                    format!("{:?}", w)
                } else {
                    "backoff".into()
                }
            })
            .collect();
        let _ = writeln!(
            s,
            "trace: requests={} repair_rounds={} first_accepted={} waits={waits:?}",
            t.requests, t.repair_rounds, t.first_accepted
        );
        let _ = writeln!(s, "first answer tuples: {}", serde_json::to_string(&t.first).unwrap());
        for (i, a) in t.answers.iter().enumerate() {
            let _ = writeln!(s, "answer {i}: {a}");
        }
    }
    s
}

fn assert_no_secret(text: &str) {
    assert!(!text.contains(SENTINEL), "the API key leaked: {text}");
    assert!(!text.contains("SENTINEL"), "part of the API key leaked: {text}");
}

// ---------------------------------------------------------------- real exchanges

fn real_records() -> BTreeMap<String, Vec<Record>> {
    let mut groups: BTreeMap<String, Vec<Record>> = BTreeMap::new();
    let dir = fixtures().join("real");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let record: Record = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            groups.entry(record.instruction.clone()).or_default().push(record);
        }
    }
    groups
}

fn scope_of(record: &Record) -> String {
    record.scope.clone().unwrap_or_else(|| "offline".into())
}

#[test]
fn real_exchanges_replay_through_loopback() {
    let groups = real_records();
    let exchanges: usize = groups.values().map(Vec::len).sum();
    assert!(
        exchanges >= 20,
        "expected at least 20 real exchanges, found {exchanges}"
    );
    for (sentence, records) in &groups {
        let mut server = Server::new();
        // A request the recording has no answer to (a repair round that the sentence check
        // asks for since) gets a plain 404 that says so, rather than mockito's 501.
        let _unrecorded = server
            .mock("POST", Matcher::Any)
            .with_status(404)
            .with_header("content-type", "application/json")
            .with_body(r#"{"error": {"message": "not recorded: the model was never asked this request"}}"#)
            .expect_at_least(0)
            .create();
        let mocks: Vec<mockito::Mock> = records
            .iter()
            .map(|r| {
                server
                    .mock("POST", r.request.path.as_str())
                    .match_body(Matcher::Json(r.request.body.clone()))
                    .with_status(usize::from(r.response.status))
                    .with_header("content-type", "application/json")
                    .with_body(r.response.body.clone())
                    .create()
            })
            .collect();
        let first = records.iter().min_by_key(|r| r.round).unwrap();
        let model = first.request.body["model"].as_str().unwrap();
        let mut config = test_config(&format!("{}/v1", server.url()), model, Preset::LlamaCpp);
        config.read_timeout = Duration::from_secs(5);
        let grammar = first.request.body.get("grammar").is_some();
        config.grammar = grammar;
        let mut llm = LlmBackend::new(config).unwrap().with_sleeper(|_| {});
        let result = llm
            .parse(&[instruction(sentence, &scope_of(first))], &context())
            .remove(0);
        for m in &mocks {
            m.assert();
        }
        let text = describe(&result, &llm).replace(&server.url(), "http://127.0.0.1:PORT");
        assert_no_secret(&text);
        let style = if grammar { "gbnf__" } else { "" };
        let name = format!("real__{style}{}", slug(sentence));
        insta::assert_snapshot!(name, text);
    }
}

fn slug(text: &str) -> String {
    let s: String = text
        .to_lowercase()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    let s = s.split('_').filter(|p| !p.is_empty()).collect::<Vec<_>>().join("_");
    s.chars().take(60).collect()
}

// ---------------------------------------------------------------- crafted scenarios

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Scenario {
    description: String,
    instruction: String,
    #[serde(default)]
    scope: Option<String>,
    #[serde(default)]
    preset: Option<String>,
    #[serde(default)]
    repair_rounds: Option<u32>,
    #[serde(default)]
    grammar: bool,
    #[serde(default)]
    max_response_bytes: Option<usize>,
    #[serde(default)]
    retries: Option<u32>,
    #[serde(default)]
    read_timeout_ms: Option<u64>,
    /// First backoff delay; scenarios with slow responses really sleep it.
    #[serde(default)]
    backoff_ms: Option<u64>,
    responses: Vec<Response>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Response {
    #[serde(default = "ok")]
    status: u16,
    #[serde(default)]
    headers: BTreeMap<String, String>,
    /// The raw body; or `content` wrapped in a chat completion.
    #[serde(default)]
    body: Option<String>,
    #[serde(default)]
    content: Option<String>,
    #[serde(default)]
    finish_reason: Option<String>,
    /// A body of this many bytes (`x` repeated), for size caps.
    #[serde(default)]
    body_bytes: Option<usize>,
    /// Sent without a content length (chunked), after this delay.
    #[serde(default)]
    delay_ms: Option<u64>,
    #[serde(default)]
    chunked: bool,
}

fn ok() -> u16 {
    200
}

fn body_of(response: &Response, preset: Preset) -> String {
    if let Some(b) = &response.body {
        return b.clone();
    }
    if let Some(n) = response.body_bytes {
        return format!("{{\"choices\":[],\"padding\":\"{}\"}}", "x".repeat(n));
    }
    let content = response.content.clone().unwrap_or_default();
    let finish = response.finish_reason.clone().unwrap_or_else(|| "stop".into());
    let value = match preset {
        Preset::Ollama => serde_json::json!({
            "model": "test-model", "message": {"role": "assistant", "content": content}, "done": true, "done_reason": finish,
        }),
        _ => serde_json::json!({
            "id": "chatcmpl-test", "object": "chat.completion", "model": "test-model",
            "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": finish}],
        }),
    };
    value.to_string()
}

fn mock_response(server: &mut Server, path: &str, response: &Response, preset: Preset) -> mockito::Mock {
    let body = body_of(response, preset);
    let mut mock = server
        .mock("POST", path)
        .match_header("authorization", format!("Bearer {SENTINEL}").as_str())
        .with_status(usize::from(response.status))
        .with_header("content-type", "application/json");
    for (k, v) in &response.headers {
        mock = mock.with_header(k.as_str(), v.as_str());
    }
    if response.chunked || response.delay_ms.is_some() {
        let delay = Duration::from_millis(response.delay_ms.unwrap_or(0));
        mock = mock.with_chunked_body(move |w| {
            std::thread::sleep(delay);
            w.write_all(body.as_bytes())
        });
    } else {
        mock = mock.with_body(body);
    }
    mock.expect(1).create()
}

fn run_scenario(path: &Path) -> String {
    let scenario: Scenario = serde_yaml::from_str(&std::fs::read_to_string(path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let preset = scenario
        .preset
        .as_deref()
        .and_then(Preset::from_name)
        .unwrap_or(Preset::LlamaCpp);
    let mut server = Server::new();
    let endpoint = if preset == Preset::Ollama {
        "/api/chat"
    } else {
        "/v1/chat/completions"
    };
    let _mocks: Vec<mockito::Mock> = scenario
        .responses
        .iter()
        .map(|r| mock_response(&mut server, endpoint, r, preset))
        .collect();
    let mut config = test_config(&format!("{}/v1", server.url()), "test-model", preset);
    config.repair_rounds = scenario.repair_rounds.unwrap_or(2);
    config.grammar = scenario.grammar;
    config.max_response_bytes = scenario.max_response_bytes.unwrap_or(config.max_response_bytes);
    config.retry.max_retries = scenario.retries.unwrap_or(config.retry.max_retries);
    config.read_timeout = scenario
        .read_timeout_ms
        .map_or(config.read_timeout, Duration::from_millis);
    if let Some(ms) = scenario.backoff_ms {
        config.retry.base_delay = Duration::from_millis(ms);
        config.retry.max_delay = Duration::from_millis(ms * 4);
    }
    // The mock server answers one request at a time: scenarios with slow responses wait for real.
    let real_waits = scenario.backoff_ms.is_some();
    let llm = LlmBackend::new(config).unwrap();
    let mut llm = if real_waits {
        llm.with_sleeper(std::thread::sleep)
    } else {
        llm.with_sleeper(|_| {})
    };
    let scope = scenario.scope.as_deref().unwrap_or("offline");
    let result = llm
        .parse(&[instruction(&scenario.instruction, scope)], &context())
        .remove(0);
    // Let slow mocks finish before the (pooled) server serves the next scenario.
    let slowest = scenario.responses.iter().filter_map(|r| r.delay_ms).max().unwrap_or(0);
    std::thread::sleep(Duration::from_millis(slowest));
    let text = format!("# {}\n{}", scenario.description.trim(), describe(&result, &llm));
    text.replace(&server.url(), "http://127.0.0.1:PORT")
}

#[test]
fn crafted_scenarios_replay_through_loopback() {
    let dir = fixtures().join("crafted");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    paths.sort();
    assert!(
        paths.len() >= 20,
        "expected at least 20 crafted scenarios, found {}",
        paths.len()
    );
    for path in paths {
        let text = run_scenario(&path);
        assert_no_secret(&text);
        let name = format!("crafted__{}", path.file_stem().unwrap().to_string_lossy());
        insta::assert_snapshot!(name, text);
    }
}

// ---------------------------------------------------------------- cache, record, replay, faults

fn completion(content: &str) -> String {
    serde_json::json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}]})
        .to_string()
}

#[test]
fn record_then_replay_and_offline_cache_give_the_same_rules() {
    let dir = tempfile::tempdir().unwrap();
    let (records, cache) = (dir.path().join("records"), dir.path().join("cache"));
    let mut server = Server::new();
    let body = completion(&format!(
        "{{\"rules\": [{{\"object\": \"vehicle\", \"side\": \"left\"}}], \"echo\": \"{SENTINEL}\"}}"
    ));
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .with_body(body)
        .expect(1)
        .create();
    let ins = [instruction("pass vehicles on the left", "offline")];
    let mut config = test_config(&format!("{}/v1", server.url()), "test-model", Preset::LlamaCpp);
    config.record_dir = Some(records.clone());
    config.cache_dir = Some(cache.clone());
    let online = LlmBackend::new(config.clone()).unwrap().parse(&ins, &context());
    mock.assert();
    assert_eq!(online[0].rules[0].object.as_deref(), Some("car"));

    let mut replay = config.clone();
    replay.mode = Mode::Replay(records.clone());
    replay.record_dir = None;
    assert_eq!(LlmBackend::new(replay).unwrap().parse(&ins, &context()), online);

    let mut offline = config.clone();
    offline.mode = Mode::Offline;
    offline.record_dir = None;
    assert_eq!(LlmBackend::new(offline).unwrap().parse(&ins, &context()), online);

    for file in std::fs::read_dir(&records)
        .unwrap()
        .chain(std::fs::read_dir(&cache).unwrap())
    {
        let text = std::fs::read_to_string(file.unwrap().path()).unwrap();
        assert_no_secret(&text);
        assert!(text.contains("[redacted]"), "the echoed key should be scrubbed: {text}");
    }
    mock.assert();
}

#[test]
fn misses_in_offline_and_replay_mode_are_diagnostics() {
    let dir = tempfile::tempdir().unwrap();
    let ins = [instruction("avoid the grass", "offline")];
    let mut config = test_config("http://127.0.0.1:9/v1", "test-model", Preset::LlamaCpp);
    config.cache_dir = Some(dir.path().to_path_buf());
    config.mode = Mode::Offline;
    let r = LlmBackend::new(config.clone()).unwrap().parse(&ins, &context());
    assert_eq!(r[0].diagnostics[0].code, "M513");
    config.mode = Mode::Replay(dir.path().to_path_buf());
    let r = LlmBackend::new(config).unwrap().parse(&ins, &context());
    assert_eq!(r[0].diagnostics[0].code, "M514");
    assert!(r[0].rules.is_empty());
}

#[test]
fn connection_refused_asks_whether_the_server_runs_and_skips_the_rest() {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let config = test_config(&format!("http://127.0.0.1:{port}/v1"), "test-model", Preset::LlamaCpp);
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(|_| {});
    let ins = [
        instruction("avoid the grass", "offline"),
        instruction("slow down near the car", "online"),
    ];
    let results = llm.parse(&ins, &context());
    let text: String = results.iter().map(|r| describe(r, &llm)).collect::<Vec<_>>().join("\n");
    assert_no_secret(&text);
    assert_eq!(results[0].diagnostics[0].code, "M501");
    assert!(results[0].diagnostics[0]
        .help
        .as_deref()
        .unwrap()
        .contains(&format!("is the server running at http://127.0.0.1:{port}/v1?")));
    assert_eq!(results[1].diagnostics[0].code, "M501");
    assert!(results[1].diagnostics[0].message.starts_with("not sent"));
    assert_eq!(llm.traces()[1].requests, 0);
}

#[test]
fn hosted_presets_need_a_key_and_say_which_variable() {
    let config = LlmConfig::new(
        "https://dashscope.aliyuncs.com/compatible-mode/v1",
        "qwen-vl-max",
        Preset::DashScope,
    );
    let err = LlmBackend::new(config).unwrap_err();
    assert_eq!(err.code, "M516");
    assert!(err.help.unwrap().contains("DASHSCOPE_API_KEY"));
}

#[test]
fn the_key_is_only_in_the_authorization_header() {
    let mut server = Server::new();
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .match_header("authorization", format!("Bearer {SENTINEL}").as_str())
        .with_status(401)
        .with_body_from_request(|request| {
            let leaked = request.utf8_lossy_body().is_ok_and(|b| b.contains(SENTINEL));
            let marker = if leaked { "KEY-IN-BODY" } else { "key only in header" };
            format!("{{\"error\": {{\"message\": \"invalid key {SENTINEL} ({marker})\"}}}}").into_bytes()
        })
        .expect(1)
        .create();
    let config = test_config(&format!("{}/v1", server.url()), "test-model", Preset::OpenAi);
    let mut llm = LlmBackend::new(config.clone()).unwrap();
    let r = llm.parse(&[instruction("avoid the grass", "offline")], &context());
    mock.assert();
    let text = format!("{r:?} {:?} {config:?} {llm:?}", llm.traces());
    assert_no_secret(&text);
    assert_eq!(r[0].diagnostics[0].code, "M503");
    let help = r[0].diagnostics[0].help.as_deref().unwrap();
    assert!(
        help.contains("NORMC_API_KEY") && help.contains("[redacted] (key only in header)"),
        "{help}"
    );
}
