//! Hostile servers and faults: servers that drip, rate-limit, redirect, echo the key or
//! send terminal escapes; answers about other objects; damaged caches; bad settings.
//!
//! Most servers are mockito mocks; two behaviours need a socket of their own (a body that
//! never ends, and scripted raw responses with headers mockito would not send), served by
//! the small `std::net::TcpListener` servers below. Every server here listens on
//! 127.0.0.1, serves a bounded number of connections and stops by itself.
//!
//! No test asserts on wall-clock time: the slow cases are sized so that the code before
//! the fix took minutes (or hung until the server gave up), and the assertions are on the
//! diagnostics.

use compiler::model::{Context, Options};
use compiler::ontology::Ontology;
use mockito::{Matcher, Server};
use nl::llm::config::ApiKey;
use nl::llm::{LlmArgs, LlmBackend, LlmConfig, Mode, Preset};
use nl::{Backend, Instruction, SentenceResult};
use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// A key that must never appear in any output, record or cache file, in any escaping.
const SENTINEL: &str = "sk-SENTINEL-9f8e7d6c5b4a-never-print-me";

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
}

/// Instructions, one a line, as an instruction file would give them.
fn instructions(sentences: &[&str]) -> Vec<Instruction> {
    let mut start = 0;
    sentences
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let ins = Instruction {
                sentence: s.to_string(),
                scope: grammar::ast::Scope::Offline,
                line: i as u32 + 1,
                span: grammar::Span::new(start, start + s.len()),
            };
            start += s.len() + 1;
            ins
        })
        .collect()
}

fn test_config(url: &str) -> LlmConfig {
    let mut c = LlmConfig::new(url, "test-model", Preset::LlamaCpp);
    c.api_key = Some(ApiKey::new(SENTINEL, "NORMC_API_KEY"));
    c.read_timeout = Duration::from_secs(5);
    c.connect_timeout = Duration::from_secs(2);
    c.retry.base_delay = Duration::from_millis(1);
    c.retry.max_delay = Duration::from_millis(4);
    c.retry.max_retries = 2;
    c
}

fn completion(content: &str) -> String {
    serde_json::json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}]})
        .to_string()
}

fn codes(result: &SentenceResult) -> Vec<&'static str> {
    result.diagnostics.iter().map(|d| d.code).collect()
}

fn all_text(results: &[SentenceResult]) -> String {
    results
        .iter()
        .flat_map(|r| &r.diagnostics)
        .map(|d| {
            let labels: Vec<&str> = d.labels.iter().map(|l| l.message.as_str()).collect();
            format!(
                "{} {} {:?} {}\n",
                d.code,
                d.message,
                labels,
                d.help.as_deref().unwrap_or("")
            )
        })
        .collect()
}

/// Undoes the escapings a server may hide the key in (`\uXXXX` at any depth, `\/`,
/// `%XX`), so that the leak check does not depend on the redactor's own decoding.
fn unescaped(text: &str) -> String {
    let mut out = String::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if chars[i] == '\\' {
            let mut j = i;
            while j < chars.len() && chars[j] == '\\' {
                j += 1;
            }
            let hex: String = chars.iter().skip(j + 1).take(4).collect();
            if chars.get(j) == Some(&'u') && hex.len() == 4 {
                if let Some(c) = u32::from_str_radix(&hex, 16).ok().and_then(char::from_u32) {
                    out.push(c);
                    i = j + 5;
                    continue;
                }
            }
            if let Some(c) = chars.get(j).filter(|c| !c.is_alphanumeric()) {
                out.push(*c);
                i = j + 1;
                continue;
            }
        }
        if chars[i] == '%' {
            let hex: String = chars.iter().skip(i + 1).take(2).collect();
            if let Ok(b) = u8::from_str_radix(&hex, 16) {
                out.push(char::from(b));
                i += 3;
                continue;
            }
        }
        out.push(chars[i]);
        i += 1;
    }
    out
}

fn assert_no_key(text: &str, what: &str) {
    let plain = unescaped(text).to_lowercase();
    assert!(!plain.contains("sentinel"), "the API key leaked into {what}: {text}");
}

fn files_of(dir: &Path) -> Vec<(String, String)> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    entries
        .map(|e| {
            let path = e.unwrap().path();
            (path.display().to_string(), std::fs::read_to_string(&path).unwrap())
        })
        .collect()
}

// ---------------------------------------------------------------- small socket servers

/// Reads one HTTP request (head and `Content-Length` body); returns it as text.
fn read_request(stream: &mut TcpStream) -> String {
    stream.set_read_timeout(Some(Duration::from_secs(10))).ok();
    let mut data = Vec::new();
    let mut buf = [0u8; 8192];
    loop {
        let head_end = data.windows(4).position(|w| w == b"\r\n\r\n");
        if let Some(end) = head_end {
            let head = String::from_utf8_lossy(&data[..end]).to_lowercase();
            let length = head
                .lines()
                .find_map(|l| l.strip_prefix("content-length:"))
                .and_then(|v| v.trim().parse::<usize>().ok())
                .unwrap_or(0);
            if data.len() >= end + 4 + length {
                break;
            }
        }
        match stream.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => data.extend_from_slice(&buf[..n]),
        }
    }
    String::from_utf8_lossy(&data).into_owned()
}

/// Accepts up to `connections` connections for at most `lifetime`, each handled by `serve`.
fn spawn_server(
    connections: usize,
    lifetime: Duration,
    serve: impl Fn(usize, TcpStream) + Send + Sync + 'static,
) -> String {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    listener.set_nonblocking(true).unwrap();
    let serve = Arc::new(serve);
    std::thread::spawn(move || {
        let end = Instant::now() + lifetime;
        let mut served = 0;
        while served < connections && Instant::now() < end {
            match listener.accept() {
                Ok((stream, _)) => {
                    stream.set_nonblocking(false).ok();
                    let serve = Arc::clone(&serve);
                    let n = served;
                    std::thread::spawn(move || serve(n, stream));
                    served += 1;
                }
                Err(_) => std::thread::sleep(Duration::from_millis(5)),
            }
        }
    });
    url
}

/// A server that answers with a chunked body and then sends one more byte every 100 ms,
/// for two minutes at most: the read timeout never fires, only a total deadline helps.
fn drip_server() -> String {
    spawn_server(20, Duration::from_secs(120), |_, mut stream| {
        let _ = read_request(&mut stream);
        let head = "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n";
        if stream.write_all(head.as_bytes()).is_err() {
            return;
        }
        for _ in 0..1200 {
            if stream.write_all(b"1\r\n \r\n").and_then(|()| stream.flush()).is_err() {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    })
}

/// A server that sends the scripted raw responses in order, one a connection (then 404),
/// and keeps the requests it got.
fn scripted_server(responses: Vec<String>) -> (String, Arc<Mutex<Vec<String>>>) {
    let requests = Arc::new(Mutex::new(Vec::new()));
    let seen = Arc::clone(&requests);
    let count = responses.len() + 5;
    let url = spawn_server(count, Duration::from_secs(60), move |n, mut stream| {
        let request = read_request(&mut stream);
        seen.lock().unwrap().push(request);
        let fallback = http_response("404 Not Found", &[], "{}");
        let response = responses.get(n).cloned().unwrap_or(fallback);
        let _ = stream.write_all(response.as_bytes());
    });
    (url, requests)
}

fn http_response(status: &str, headers: &[(&str, &str)], body: &str) -> String {
    let mut text = format!("HTTP/1.1 {status}\r\nContent-Type: application/json\r\n");
    for (k, v) in headers {
        text.push_str(&format!("{k}: {v}\r\n"));
    }
    text.push_str(&format!(
        "Content-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    ));
    text
}

// ---------------------------------------------------------------- 1. deadlines

#[test]
fn a_server_that_drips_is_cut_off_at_the_request_deadline() {
    let url = drip_server();
    // `--timeout 0.5`: the request deadline defaults to twice that, 1 s; each gap is 0.1 s.
    let args = LlmArgs {
        llm: Some(url),
        timeout: Some(0.5),
        ..LlmArgs::default()
    };
    let config = LlmConfig::resolve_with(&args, &|_| None).unwrap();
    assert_eq!(config.request_deadline(), Duration::from_secs(1));
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(|_| {});
    let ins = instructions(&["avoid the grass", "pass the car on the left"]);
    let results = llm.parse(&ins, &context());
    assert_eq!(codes(&results[0]), ["M502"], "{}", all_text(&results));
    let first = &results[0].diagnostics[0];
    assert!(first.message.contains("request deadline of 1 s"), "{}", first.message);
    assert!(first.help.as_deref().unwrap().contains("--request-deadline"));
    assert_eq!(codes(&results[1]), ["M502"]);
    assert!(results[1].diagnostics[0]
        .message
        .starts_with("not sent: `pass the car on the left`"));
    assert_eq!(llm.traces()[0].requests, 1, "a dripping server is not asked again");
    assert_eq!(llm.traces()[1].requests, 0);
}

#[test]
fn the_file_budget_stops_the_rest_of_the_file() {
    let url = drip_server();
    let mut config = test_config(&url);
    config.read_timeout = Duration::from_secs(30);
    config.request_deadline = Some(Duration::from_secs(60));
    config.file_deadline = Some(Duration::from_secs(1));
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(|_| {});
    let ins = instructions(&["avoid the grass", "pass the car on the left", "walk on the crosswalk"]);
    let results = llm.parse(&ins, &context());
    assert_eq!(codes(&results[0]), ["M519"], "{}", all_text(&results));
    assert!(results[0].diagnostics[0].message.contains("`--deadline 1`"));
    for (r, sentence) in results[1..]
        .iter()
        .zip(["pass the car on the left", "walk on the crosswalk"])
    {
        assert_eq!(codes(r), ["M519"]);
        assert!(r.diagnostics[0].message.starts_with(&format!("not sent: `{sentence}`")));
    }
}

#[test]
fn a_retry_wait_past_the_file_budget_is_not_waited_for() {
    let mut server = Server::new();
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .with_status(429)
        .with_header("retry-after", "30")
        .with_body("{}")
        .expect(1)
        .create();
    let mut config = test_config(&format!("{}/v1", server.url()));
    config.file_deadline = Some(Duration::from_secs(5));
    // Real sleeps: the 30 s wait would be slept if it were not refused.
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(std::thread::sleep);
    let results = llm.parse(&instructions(&["avoid the grass", "walk on the crosswalk"]), &context());
    mock.assert();
    assert_eq!(codes(&results[0]), ["M519"]);
    let help = results[0].diagnostics[0].help.as_deref().unwrap();
    assert!(help.contains("the retry after HTTP 429 was due in 30.0 s"), "{help}");
    assert_eq!(codes(&results[1]), ["M519"]);
    assert!(llm.traces()[0].waits.is_empty());
}

// ---------------------------------------------------------------- 2. circuit breaker

#[test]
fn the_circuit_breaker_stops_asking_a_failing_server() {
    let mut server = Server::new();
    // With the threshold of 5: the first instruction's 4 attempts, and one more.
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .with_status(429)
        .with_header("retry-after", "3600")
        .with_body(r#"{"error": {"message": "slow down"}}"#)
        .expect(5)
        .create();
    let mut config = test_config(&format!("{}/v1", server.url()));
    config.retry.max_retries = 3;
    // The cap makes each wait 60 ms; for 1000 instructions the code without a breaker
    // slept 3 waits for each, three minutes in all.
    config.retry.retry_after_cap = Duration::from_millis(60);
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(std::thread::sleep);
    let sentences: Vec<String> = (0..1000).map(|i| format!("avoid the grass number {i}")).collect();
    let refs: Vec<&str> = sentences.iter().map(String::as_str).collect();
    let results = llm.parse(&instructions(&refs), &context());
    mock.assert();
    assert_eq!(codes(&results[0]), ["M505"], "{}", all_text(&results[..2]));
    assert_eq!(codes(&results[1]), ["M505", "M520"]);
    let open = &results[1].diagnostics[1];
    assert!(
        open.message.contains("after 5 failed attempts in a row"),
        "{}",
        open.message
    );
    for (i, r) in results.iter().enumerate().skip(2) {
        assert_eq!(codes(r), ["M520"], "instruction {i}");
        assert!(r.diagnostics[0]
            .message
            .starts_with(&format!("not sent: `avoid the grass number {i}`")));
    }
    let waits: usize = llm.traces().iter().map(|t| t.waits.len()).sum();
    assert_eq!(waits, 3, "only the first instruction's retries wait");
}

#[test]
fn an_answer_resets_the_breaker() {
    let mut server = Server::new();
    let ok = completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#);
    // Two instructions fail twice each before their answer: never 5 failures in a row.
    let mut mocks = Vec::new();
    for _ in 0..3 {
        for _ in 0..2 {
            mocks.push(
                server
                    .mock("POST", "/v1/chat/completions")
                    .with_status(503)
                    .with_body("{}")
                    .expect(1)
                    .create(),
            );
        }
        mocks.push(
            server
                .mock("POST", "/v1/chat/completions")
                .with_body(&ok)
                .expect(1)
                .create(),
        );
    }
    let mut config = test_config(&format!("{}/v1", server.url()));
    config.breaker_threshold = 3;
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(|_| {});
    let ins = instructions(&["avoid the grass", "keep off the grass", "stay off the grass"]);
    let results = llm.parse(&ins, &context());
    for r in &results {
        assert!(r.diagnostics.is_empty(), "{}", all_text(&results));
        assert_eq!(r.rules.len(), 1);
    }
}

// ---------------------------------------------------------------- 3. redaction

#[test]
fn the_key_is_redacted_from_records_cache_and_diagnostics_in_every_escaping() {
    let escaped_dash = SENTINEL.replace('-', "\\u002d");
    let every_char: String = SENTINEL.chars().map(|c| format!("\\u{:04X}", u32::from(c))).collect();
    // Round 0: the model names the key as the object (an unknown object the sentence does
    // not mention, so the answer goes back with its history), a header and the envelope echo it.
    let round0_answer = format!(r#"{{"rules": [{{"object": "{escaped_dash}", "traversable": "no"}}]}}"#);
    let mut round0 = serde_json::from_str::<serde_json::Value>(&completion(&round0_answer)).unwrap();
    round0["echo"] = serde_json::json!(SENTINEL);
    let round0 = round0.to_string().replace(SENTINEL, &escaped_dash);
    // Round 1: an error body with the key (retried), then the answer with another echo.
    let error = format!(
        r#"{{"error": {{"message": "bad key {SENTINEL} aka {escaped_dash} aka {}"}}}}"#,
        SENTINEL.replace('/', "\\/")
    );
    let round1_answer = format!(r#"{{"rules": [{{"object": "grass", "traversable": "no"}}], "note": "{every_char}"}}"#);
    let location = format!("http://127.0.0.1:1/{SENTINEL}");
    let (url, requests) = scripted_server(vec![
        http_response("200 OK", &[("Location", &location), ("Retry-After", SENTINEL)], &round0),
        http_response("500 Internal Server Error", &[("Retry-After", SENTINEL)], &error),
        http_response("200 OK", &[("Retry-After", &escaped_dash)], &completion(&round1_answer)),
    ]);
    let dir = tempfile::tempdir().unwrap();
    let (records, cache) = (dir.path().join("records"), dir.path().join("cache"));
    let mut config = test_config(&url);
    config.record_dir = Some(records.clone());
    config.cache_dir = Some(cache.clone());
    let mut llm = LlmBackend::new(config).unwrap().with_sleeper(|_| {});
    let results = llm.parse(&instructions(&["avoid the grass"]), &context());
    assert_eq!(results[0].rules.len(), 1, "{}", all_text(&results));
    assert_eq!(requests.lock().unwrap().len(), 3);
    assert!(
        requests.lock().unwrap()[1].contains("sk\\\\u002dSENTINEL"),
        "the repair request carries the echo in its history (to the server that sent it)"
    );
    let stored: Vec<(String, String)> = files_of(&records).into_iter().chain(files_of(&cache)).collect();
    assert_eq!(stored.len(), 4, "two records and two cache entries");
    for (path, text) in &stored {
        assert_no_key(text, path);
        assert!(text.contains("[redacted]"), "{path}: {text}");
    }
    assert_no_key(&format!("{results:?} {:?}", llm.traces()), "the results");

    // An error body echoing the key in JSON escapes reaches a diagnostic redacted.
    let mut server = Server::new();
    let body = format!(r#"{{"error": {{"message": "invalid request for key {escaped_dash} / {every_char}"}}}}"#);
    let _m = server
        .mock("POST", "/v1/chat/completions")
        .with_status(400)
        .with_body(body)
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", server.url()))).unwrap();
    let results = llm.parse(&instructions(&["avoid the grass"]), &context());
    assert_eq!(codes(&results[0]), ["M504"]);
    let text = all_text(&results);
    assert_no_key(&text, "the diagnostics");
    assert!(
        text.contains("invalid request for key [redacted] / [redacted]"),
        "{text}"
    );
}

// ---------------------------------------------------------------- 4. the sentence check

#[test]
fn a_robot_wide_answer_for_a_sentence_naming_an_object_is_refused() {
    let mut server = Server::new();
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(r#"{"rules": [{"object": "robot", "speed": "fast"}]}"#))
        .expect(3)
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", server.url()))).unwrap();
    let results = llm.parse(&instructions(&["avoid the grass"]), &context());
    mock.assert();
    assert!(results[0].rules.is_empty(), "{:?}", results[0].rules);
    assert_eq!(codes(&results[0]), ["M512", "M518"], "{}", all_text(&results));
    assert!(results[0].diagnostics[1]
        .help
        .as_deref()
        .unwrap()
        .contains("names `grass`"));
}

#[test]
fn an_extra_rule_about_another_object_goes_back_for_repair() {
    let mut server = Server::new();
    let first = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(
            r#"{"rules": [{"object": "grass", "traversable": "no"}, {"object": "curtain", "traversable": "yes"}]}"#,
        ))
        .expect(1)
        .create();
    let repaired = server
        .mock("POST", "/v1/chat/completions")
        .match_body(Matcher::Regex("M518.*does not mention `curtain`".into()))
        .with_body(completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#))
        .expect(1)
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", server.url()))).unwrap();
    let results = llm.parse(&instructions(&["avoid the grass"]), &context());
    first.assert();
    repaired.assert();
    assert!(results[0].diagnostics.is_empty(), "{}", all_text(&results));
    let objects: Vec<_> = results[0].rules.iter().map(|t| t.object.as_deref()).collect();
    assert_eq!(objects, [Some("grass")]);
    assert!(!llm.traces()[0].first_accepted);
}

#[test]
fn chinese_names_and_synonyms_count_as_mentions() {
    let mut server = Server::new();
    let _m = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#))
        .expect(2)
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", server.url()))).unwrap();
    let results = llm.parse(&instructions(&["请不要走草坪", "keep off the lawns"]), &context());
    for r in &results {
        assert_eq!(r.rules.len(), 1, "{}", all_text(&results));
    }
}

// ---------------------------------------------------------------- 5. cache key and integrity

#[test]
fn a_second_server_with_the_same_model_is_asked() {
    let dir = tempfile::tempdir().unwrap();
    let answer = completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#);
    let (mut one, mut two) = (Server::new(), Server::new());
    let m1 = one
        .mock("POST", "/v1/chat/completions")
        .with_body(&answer)
        .expect(1)
        .create();
    let m2 = two
        .mock("POST", "/v1/chat/completions")
        .with_body(&answer)
        .expect(1)
        .create();
    let ins = instructions(&["avoid the grass"]);
    for server in [&one, &two, &one] {
        let mut config = test_config(&format!("{}/v1", server.url()));
        config.cache_dir = Some(dir.path().to_path_buf());
        let results = LlmBackend::new(config).unwrap().parse(&ins, &context());
        assert_eq!(results[0].rules.len(), 1);
    }
    m1.assert();
    m2.assert();
}

#[test]
fn a_damaged_cache_entry_is_refused_then_asked_again() {
    let dir = tempfile::tempdir().unwrap();
    let mut server = Server::new();
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#))
        .expect(2)
        .create();
    let ins = instructions(&["avoid the grass"]);
    let mut config = test_config(&format!("{}/v1", server.url()));
    config.cache_dir = Some(dir.path().to_path_buf());
    let first = LlmBackend::new(config.clone()).unwrap().parse(&ins, &context());
    assert!(first[0].diagnostics.is_empty());
    // Someone turns "no" into "yes" in the stored body.
    for (path, text) in files_of(dir.path()) {
        std::fs::write(&path, text.replace(r#"\\\"no\\\""#, r#"\\\"yes\\\""#)).unwrap();
    }
    let mut offline = config.clone();
    offline.mode = Mode::Offline;
    let refused = LlmBackend::new(offline).unwrap().parse(&ins, &context());
    assert_eq!(codes(&refused[0]), ["M521"], "{}", all_text(&refused));
    assert!(refused[0].rules.is_empty());
    let again = LlmBackend::new(config).unwrap().parse(&ins, &context());
    mock.assert();
    assert_eq!(codes(&again[0]), ["M521"]);
    assert_eq!(again[0].diagnostics[0].severity, grammar::Severity::Warning);
    assert_eq!(
        again[0].rules, first[0].rules,
        "the server's answer, not the edited one"
    );
}

#[test]
fn cache_entries_of_the_old_format_are_misses() {
    let dir = tempfile::tempdir().unwrap();
    let mut server = Server::new();
    let mock = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#))
        .expect(2)
        .create();
    let ins = instructions(&["avoid the grass"]);
    let mut config = test_config(&format!("{}/v1", server.url()));
    config.cache_dir = Some(dir.path().to_path_buf());
    LlmBackend::new(config.clone()).unwrap().parse(&ins, &context());
    for (path, text) in files_of(dir.path()) {
        let mut entry: serde_json::Value = serde_json::from_str(&text).unwrap();
        let map = entry.as_object_mut().unwrap();
        for field in ["format", "sha256", "base_url", "preset"] {
            map.remove(field);
        }
        std::fs::write(&path, entry.to_string()).unwrap();
    }
    let mut offline = config.clone();
    offline.mode = Mode::Offline;
    let r = LlmBackend::new(offline).unwrap().parse(&ins, &context());
    assert_eq!(codes(&r[0]), ["M513"]);
    let r = LlmBackend::new(config).unwrap().parse(&ins, &context());
    assert!(r[0].diagnostics.is_empty());
    mock.assert();
}

// ---------------------------------------------------------------- 6. redirects

#[test]
fn redirects_to_another_origin_are_not_followed() {
    let (mut first, mut other) = (Server::new(), Server::new());
    let dead = TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let never = other.mock("POST", Matcher::Any).expect(0).create();
    for target in [
        format!("{}/v1/chat/completions", other.url()),
        format!("http://127.0.0.1:{dead}/steal"),
    ] {
        let redirect = first
            .mock("POST", "/v1/chat/completions")
            .with_status(307)
            .with_header("location", &target)
            .expect(1)
            .create();
        let mut llm = LlmBackend::new(test_config(&format!("{}/v1", first.url()))).unwrap();
        let results = llm.parse(&instructions(&["avoid the grass"]), &context());
        redirect.assert();
        redirect.remove();
        assert_eq!(codes(&results[0]), ["M522"], "{}", all_text(&results));
        let help = results[0].diagnostics[0].help.as_deref().unwrap();
        let expected = format!("the server redirected to {target}; normc does not follow redirects to another origin");
        assert!(help.contains(&expected), "{help}");
    }
    never.assert();
}

#[test]
fn redirects_within_the_origin_are_followed() {
    let mut server = Server::new();
    let _redirect = server
        .mock("POST", "/v1/chat/completions")
        .with_status(307)
        .with_header("location", "/v2/chat/completions")
        .create();
    let moved = server
        .mock("POST", "/v2/chat/completions")
        .with_body(completion(r#"{"rules": [{"object": "grass", "traversable": "no"}]}"#))
        .expect(1)
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", server.url()))).unwrap();
    let results = llm.parse(&instructions(&["avoid the grass"]), &context());
    moved.assert();
    assert_eq!(results[0].rules.len(), 1, "{}", all_text(&results));
}

// ---------------------------------------------------------------- 7. messages

#[test]
fn an_api_key_with_a_line_break_is_reported_as_such() {
    let mut config = test_config("http://127.0.0.1:9/v1");
    config.api_key = Some(ApiKey::new("sk-SENTINEL-abc\r\nX-Injected: 1", "NORMC_API_KEY"));
    let err = LlmBackend::new(config).unwrap_err();
    assert_eq!(err.code, "M515");
    assert_eq!(err.message, "the API key in NORMC_API_KEY contains a line break");
    assert_no_key(
        &format!("{} {}", err.message, err.help.unwrap_or_default()),
        "the error",
    );
}

#[test]
fn a_stored_answer_refused_by_the_checker_is_not_called_missing() {
    let dir = tempfile::tempdir().unwrap();
    let mut server = Server::new();
    let _m = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(
            r#"{"rules": [{"object": "pedestrian", "traversable": "yes"}]}"#,
        ))
        .create();
    let ins = instructions(&["drive through the pedestrians"]);
    let mut config = test_config(&format!("{}/v1", server.url()));
    config.cache_dir = Some(dir.path().to_path_buf());
    config.repair_rounds = 0;
    let online = LlmBackend::new(config.clone()).unwrap().parse(&ins, &context());
    assert_eq!(codes(&online[0]), ["M512", "S201"]);
    config.mode = Mode::Offline;
    config.repair_rounds = 2;
    let offline = LlmBackend::new(config).unwrap().parse(&ins, &context());
    assert_eq!(codes(&offline[0]), ["M513"]);
    let message = &offline[0].diagnostics[0].message;
    assert!(
        message.contains("was refused by the checker (S201)") && !message.starts_with("no stored answer"),
        "{message}"
    );
}

#[test]
fn settings_out_of_range_are_printed_briefly() {
    for (args, shown) in [
        (
            LlmArgs {
                timeout: Some(1e300),
                ..LlmArgs::default()
            },
            "`--timeout` must be more than 0 and at most 86400 seconds (one day), found `1e300`",
        ),
        (
            LlmArgs {
                deadline: Some(-0.0),
                ..LlmArgs::default()
            },
            "found `-0`",
        ),
        (
            LlmArgs {
                request_deadline: Some(f64::NAN),
                ..LlmArgs::default()
            },
            "found `NaN`",
        ),
    ] {
        let args = LlmArgs {
            llm: Some("http://127.0.0.1:9/v1".into()),
            ..args
        };
        let err = LlmConfig::resolve_with(&args, &|_| None).unwrap_err();
        assert_eq!(err.code, "M515");
        assert!(err.message.contains(shown), "{}", err.message);
        assert!(err.message.len() < 120, "{}", err.message);
    }
}

// ---------------------------------------------------------------- 8. control characters

#[test]
fn control_characters_from_the_server_are_escaped_in_diagnostics() {
    let mut server = Server::new();
    let ansi = "\u{1b}]0;pwned\u{7}\u{1b}[2J{\"rules\":[{\"object\":\"\u{1b}[31mgrass\",\"traversable\":\"no\"}]}";
    let _answer = server
        .mock("POST", "/v1/chat/completions")
        .with_body(completion(ansi))
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", server.url()))).unwrap();
    let mut results = llm.parse(&instructions(&["avoid the grass"]), &context());
    let mut error = Server::new();
    let _e = error
        .mock("POST", "/v1/chat/completions")
        .with_status(400)
        .with_body(serde_json::json!({"error": {"message": "bad\u{1b}[2J\u{9b}31m\r\u{7}"}}).to_string())
        .create();
    let mut llm = LlmBackend::new(test_config(&format!("{}/v1", error.url()))).unwrap();
    results.extend(llm.parse(&instructions(&["avoid the grass"]), &context()));
    assert!(results.iter().all(|r| !r.diagnostics.is_empty()));
    for d in results.iter().flat_map(|r| &r.diagnostics) {
        let help = d.help.as_deref().unwrap_or("");
        let texts = std::iter::once(d.message.as_str())
            .chain(d.labels.iter().map(|l| l.message.as_str()))
            .chain(std::iter::once(help));
        for text in texts {
            assert!(
                !text.chars().any(|c| c.is_control() && c != '\n'),
                "{}: {text:?}",
                d.code
            );
        }
    }
    let text = all_text(&results);
    assert!(text.contains("<U+001B>") && text.contains("<U+009B>"), "{text}");
}
