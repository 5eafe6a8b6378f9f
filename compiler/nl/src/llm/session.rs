//! One `parse` call: the prompt built once, then per instruction the exchange with the
//! model, the checks and the repair rounds; the file's time budget and the circuit
//! breaker span the whole call.

use super::answer::{parse_answer, parse_envelope, EnvelopeError, Reply};
use super::cache::{self, Lookup, Origin, Record, RecordedRequest, RecordedResponse};
use super::check::{judge, Verdict};
use super::client::{Breaker, Exchange, Fault, Limits, MAX_REDIRECTS};
use super::codes;
use super::config::{compact_number, LlmConfig, Mode};
use super::prompt::{named_classes, Message, Prompt, Style, PROMPT_VERSION};
use super::safe::{visible, Redactor};
use super::{gbnf, request, LlmBackend, Trace};
use crate::{Instruction, SentenceResult, Tuple};
use compiler::model::Context;
use grammar::{Diagnostic, Label, Severity};
use serde_json::Value;
use std::time::{Duration, Instant};

/// The state of one `parse` call.
pub(super) struct Session<'a> {
    backend: &'a mut LlmBackend,
    ctx: &'a Context,
    prompt: Prompt,
    grammar: Option<String>,
    notes: Vec<Diagnostic>,
    /// When the file's time budget ends (`--deadline`).
    file_end: Option<Instant>,
}

impl<'a> Session<'a> {
    /// Builds the prompt (and grammar) for the context's ontology; starts the file's
    /// budget and a closed circuit breaker.
    pub(super) fn new(backend: &'a mut LlmBackend, ctx: &'a Context) -> Self {
        let style = if backend.config.grammar {
            Style::RuleText
        } else {
            Style::Json
        };
        let grammar = backend.config.grammar.then(|| gbnf::rule_grammar(&ctx.ontology));
        backend.fatal = None;
        backend.breaker = Breaker::new(backend.config.breaker_threshold);
        let file_end = backend.config.file_deadline.map(|d| Instant::now() + d);
        Session {
            prompt: Prompt::new(
                &ctx.ontology,
                style,
                backend.config.examples,
                &backend.config.bank_left_out,
            ),
            backend,
            ctx,
            grammar,
            notes: Vec::new(),
            file_end,
        }
    }

    /// Parses one instruction, recording a trace; the API key is redacted from the result
    /// and control characters in diagnostics are escaped.
    pub(super) fn parse_one(&mut self, ins: &Instruction) -> SentenceResult {
        let mut trace = Trace {
            sentence: ins.sentence.clone(),
            first: Vec::new(),
            first_accepted: false,
            repair_rounds: 0,
            requests: 0,
            waits: Vec::new(),
            answers: Vec::new(),
        };
        let mut result = self.run(ins, &mut trace);
        result.diagnostics.append(&mut self.notes);
        let redactor = &self.backend.redactor;
        result.diagnostics = result
            .diagnostics
            .into_iter()
            .map(|d| clean_diagnostic(redactor, d))
            .collect();
        for answer in &mut trace.answers {
            redactor.redact_string(answer);
        }
        let objects = trace.first.iter_mut().chain(result.rules.iter_mut());
        for object in objects.filter_map(|t| t.object.as_mut()) {
            redactor.redact_string(object);
        }
        self.backend.traces.push(trace);
        result
    }

    fn run(&mut self, ins: &Instruction, trace: &mut Trace) -> SentenceResult {
        if let Some(fatal) = &self.backend.fatal {
            return failed(ins, vec![skipped(fatal, ins)]);
        }
        let scope = ins.scope;
        let mut messages = self.prompt.messages(&ins.sentence);
        let rounds = self.backend.config.repair_rounds;
        // A refusal of a sentence that names known classes is questioned once (a repair round).
        let named = named_classes(&self.ctx.ontology, &ins.sentence);
        let mut challenged = false;
        // Why the previous answer went back to the model, for a cache or replay miss.
        let mut sent_back: Option<String> = None;
        for round in 0..=rounds {
            let reply = match self.ask(&messages, ins, round, trace, sent_back.as_deref()) {
                Ok(reply) => reply,
                Err(d) => return self.fault(ins, d),
            };
            trace.answers.push(reply.content.clone());
            let verdict = judge(&parse_answer(&reply), &ins.sentence, scope, self.ctx);
            if round == 0 {
                trace.first = verdict.tuples();
                trace.first_accepted = matches!(verdict, Verdict::Accepted { .. });
            }
            trace.repair_rounds = round;
            match verdict {
                Verdict::Accepted {
                    tuples, corrections, ..
                } => return accepted(ins, tuples, &corrections),
                Verdict::Refused(_) if round < rounds && !challenged && !named.is_empty() => {
                    challenged = true;
                    sent_back = Some("was a refusal, which went back to the model once".into());
                    messages.push(Message::new("assistant", reply.content));
                    messages.push(self.prompt.challenge(&ins.sentence, &named));
                }
                Verdict::Refused(reason) => return failed(ins, vec![refused(ins, &reason, &reply.content)]),
                Verdict::Problems {
                    problems, diagnostics, ..
                } if round == rounds => {
                    return failed(ins, repair_failed(ins, rounds, &reply.content, diagnostics, &problems))
                }
                Verdict::Problems {
                    problems, diagnostics, ..
                } => {
                    sent_back = Some(why_sent_back(&diagnostics, &problems));
                    messages.push(Message::new("assistant", reply.content));
                    messages.push(self.prompt.repair(&ins.sentence, &problems));
                }
            }
        }
        failed(ins, Vec::new())
    }

    fn fault(&mut self, ins: &Instruction, diagnostic: Diagnostic) -> SentenceResult {
        let stops = [
            codes::CONNECT,
            codes::TIMEOUT,
            codes::AUTH,
            codes::BUDGET,
            codes::CONFIG,
        ];
        let mut diagnostics = vec![diagnostic.clone()];
        if stops.contains(&diagnostic.code) {
            self.backend.fatal = Some(diagnostic);
        } else if self.backend.breaker.is_open() && self.backend.fatal.is_none() {
            let open = self.breaker_diagnostic(ins);
            self.backend.fatal = Some(open.clone());
            diagnostics.push(open);
        }
        failed(ins, diagnostics)
    }

    fn breaker_diagnostic(&self, ins: &Instruction) -> Diagnostic {
        let config = &self.backend.config;
        let message = format!(
            "stopped asking the LLM server at `{}` after {} failed attempts in a row",
            config.base_url,
            self.backend.breaker.failures()
        );
        let help = format!(
            "the circuit breaker opens after {} consecutive failed attempts (HTTP 429, 5xx, timeouts) across the \
file, so a failing server is not asked again for every instruction; the remaining instructions are not sent. \
Compile again when the server is back (answers so far are cached); `circuit_breaker` in the `--llm-config` file \
changes the threshold (0 turns the breaker off)",
            config.breaker_threshold
        );
        codes::at(codes::BREAKER, message, ins.span, "the server failed again here").with_help(help)
    }

    /// Sends one conversation (or looks it up) and returns the model's reply.
    fn ask(
        &mut self,
        messages: &[Message],
        ins: &Instruction,
        round: u32,
        trace: &mut Trace,
        sent_back: Option<&str>,
    ) -> Result<Reply, Diagnostic> {
        let body = request::body(&self.backend.config, messages, self.grammar.as_deref());
        let record_key = request::request_key(&body);
        let cache_key = request::cache_key(&self.backend.config, &body);
        trace.requests += 1;
        let config = &self.backend.config;
        let (exchange, fresh) = match &config.mode {
            Mode::Replay(dir) => match cache::read_record(dir, &record_key) {
                Some(record) => (record.response.exchange(), false),
                None => {
                    let why = format!("`{}` has no recorded exchange `{record_key}`", dir.display());
                    return Err(miss(codes::REPLAY_MISS, ins, sent_back, &why));
                }
            },
            Mode::Offline => match config.cache_dir.as_deref().map(|d| cache::read_cached(d, &cache_key)) {
                Some(Lookup::Hit(body)) => (ok_exchange(body), false),
                Some(Lookup::Corrupt(why)) => return Err(corrupt(ins, &why, Severity::Error)),
                Some(Lookup::Miss) | None => {
                    let why = "the cache has no answer for it (server, model, prompt version and instruction)";
                    return Err(miss(codes::CACHE_MISS, ins, sent_back, why));
                }
            },
            Mode::Online => self.fetch(&body, &record_key, &cache_key, ins, round, trace)?,
        };
        let reply = reply_of(&self.backend.config, &exchange, ins)?;
        if fresh {
            self.store(&cache_key, &ins.sentence, &exchange.body);
        }
        Ok(reply)
    }

    /// Returns a cached answer, or posts with retries (and records); `true` when fresh.
    fn fetch(
        &mut self,
        body: &Value,
        record_key: &str,
        cache_key: &str,
        ins: &Instruction,
        round: u32,
        trace: &mut Trace,
    ) -> Result<(Exchange, bool), Diagnostic> {
        let backend = &mut *self.backend;
        let config = &backend.config;
        let cached = config.cache_dir.as_deref().filter(|_| config.record_dir.is_none());
        match cached.map(|d| cache::read_cached(d, cache_key)) {
            Some(Lookup::Hit(hit)) => return Ok((ok_exchange(hit), false)),
            Some(Lookup::Corrupt(why)) => self.notes.push(corrupt(ins, &why, Severity::Warning)),
            Some(Lookup::Miss) | None => {}
        }
        let Some(http) = backend.http.as_ref() else {
            return Err(codes::at(
                codes::CONFIG,
                "no HTTP client is configured",
                ins.span,
                "not sent",
            ));
        };
        let limits = Limits {
            request: config.request_deadline(),
            file_end: self.file_end,
        };
        let sleep = &mut backend.sleep;
        let mut wait = |d| {
            trace.waits.push(d);
            sleep(d);
        };
        let exchange = http
            .post_with_retries(body, &config.retry, &limits, &mut backend.breaker, &mut wait)
            .map_err(|f| fault_diagnostic(config, &f, ins))?;
        if let Some(dir) = &config.record_dir {
            let record = record_of(config, &backend.redactor, record_key, ins, round, body, &exchange);
            if let Err(e) = cache::write_record(dir, &record) {
                self.notes.push(write_warning(ins, "record", &e));
            }
        }
        Ok((exchange, true))
    }

    fn store(&mut self, key: &str, sentence: &str, body: &str) {
        let config = &self.backend.config;
        let Some(dir) = &config.cache_dir else { return };
        let body = self.backend.redactor.redact(body);
        let origin = Origin {
            base_url: &config.base_url,
            preset: config.preset.name(),
            model: &config.model,
            instruction: sentence,
        };
        if let Err(e) = cache::write_cached(dir, key, origin, &body) {
            let span = grammar::Span::default();
            self.notes.push(
                Diagnostic::warning(codes::CACHE_WRITE, "cannot write the LLM answer cache", span, "").with_help(e),
            );
        }
    }
}

/// Says why an answer went back to the model: the checker's codes, or the first problem.
fn why_sent_back(diagnostics: &[Diagnostic], problems: &[String]) -> String {
    let mut codes: Vec<&str> = diagnostics.iter().map(|d| d.code).collect();
    codes.dedup();
    if codes.is_empty() {
        let first = problems.first().map_or("unusable", String::as_str);
        format!("was unusable ({}), and went back to the model", excerpt(first))
    } else {
        format!(
            "was refused by the checker ({}), and went back to the model",
            codes.join(", ")
        )
    }
}

fn corrupt(ins: &Instruction, why: &str, severity: Severity) -> Diagnostic {
    let sentence = excerpt(&ins.sentence);
    let (message, help) = match severity {
        Severity::Error => (
            format!("the cached answer for `{sentence}` failed its integrity check and was not used"),
            format!("{why}; run once with the server to ask again (the entry is replaced), or delete the file"),
        ),
        _ => (
            format!("the cached answer for `{sentence}` failed its integrity check; asking the server instead"),
            format!("{why}; the entry is replaced by the server's answer"),
        ),
    };
    let mut d = codes::at(codes::CACHE_CORRUPT, message, ins.span, "cached answer not used").with_help(help);
    d.severity = severity;
    d
}

fn ok_exchange(body: String) -> Exchange {
    Exchange {
        status: 200,
        headers: Vec::new(),
        body,
    }
}

/// Returns the record of an exchange, with the key redacted from the request (the history
/// of a repair round carries the model's earlier answers), the headers and the body.
fn record_of(
    config: &LlmConfig,
    redactor: &Redactor,
    key: &str,
    ins: &Instruction,
    round: u32,
    body: &Value,
    ex: &Exchange,
) -> Record {
    let endpoint = config.endpoint();
    let path = reqwest::Url::parse(&endpoint).map_or(endpoint, |u| u.path().to_string());
    let mut request_body = body.clone();
    redactor.redact_value(&mut request_body);
    let headers = ex
        .headers
        .iter()
        .map(|(k, v)| (k.clone(), redactor.redact(v).into_owned()))
        .collect();
    Record {
        key: key.to_string(),
        prompt_version: PROMPT_VERSION.to_string(),
        preset: config.preset.name().to_string(),
        instruction: ins.sentence.clone(),
        scope: Some(ins.scope.word().to_string()),
        round,
        request: RecordedRequest {
            path,
            body: request_body,
        },
        response: RecordedResponse {
            status: ex.status,
            headers,
            body: redactor.redact(&ex.body).into_owned(),
        },
    }
}

/// Turns an exchange into the model's reply, or the diagnostic saying why not.
fn reply_of(config: &LlmConfig, ex: &Exchange, ins: &Instruction) -> Result<Reply, Diagnostic> {
    if !(200..300).contains(&ex.status) {
        return Err(status_diagnostic(config, ex, ins));
    }
    let reply = parse_envelope(&ex.body).map_err(|e| envelope_diagnostic(config, &e, &ex.body, ins))?;
    if reply.finish_reason.as_deref() == Some("length") {
        let d = codes::at(
            codes::TRUNCATED,
            "the model's answer was cut off",
            ins.span,
            "answer incomplete",
        );
        let help = format!(
            "the server stopped at the token limit (`finish_reason: length`, max_tokens {}); partial answer: `{}`",
            config.max_tokens,
            excerpt(&reply.content)
        );
        return Err(d.with_help(help));
    }
    Ok(reply)
}

fn envelope_diagnostic(config: &LlmConfig, error: &EnvelopeError, body: &str, ins: &Instruction) -> Diagnostic {
    let (code, message, why) = match error {
        EnvelopeError::Malformed(why) => (
            codes::MALFORMED,
            "the LLM server's response is not a chat completion",
            why,
        ),
        EnvelopeError::NoChoices(why) => (codes::NO_CHOICES, "the LLM server's response has no answer", why),
    };
    let help = format!(
        "{why}; from `{}`; the body starts with `{}`",
        config.endpoint(),
        excerpt(body)
    );
    codes::at(code, message, ins.span, "no answer for this instruction").with_help(help)
}

fn status_diagnostic(config: &LlmConfig, ex: &Exchange, ins: &Instruction) -> Diagnostic {
    let status = ex.status;
    let server = server_message(&ex.body);
    let label = format!("HTTP {status}");
    match status {
        300..=399 => redirect_diagnostic(config, ex, ins),
        401 | 403 => {
            let message = format!(
                "the LLM server at `{}` rejected the credentials (HTTP {status})",
                config.base_url
            );
            let help = match &config.api_key {
                Some(key) => format!("check the API key in {}; the server said: {server}", key.variable),
                None => format!(
                    "no key was sent: set NORMC_API_KEY{}; the server said: {server}",
                    config
                        .preset
                        .key_variable()
                        .map_or(String::new(), |v| format!(" or {v}"))
                ),
            };
            codes::at(codes::AUTH, message, ins.span, label).with_help(help)
        }
        429 | 500..=599 => {
            let message = format!("the LLM server kept answering HTTP {status}");
            let help = format!(
                "gave up after {} retries; the server said: {server}",
                config.retry.max_retries
            );
            codes::at(codes::UNAVAILABLE, message, ins.span, label).with_help(help)
        }
        400..=499 => {
            let message = format!("the LLM server rejected the request (HTTP {status})");
            let help = format!(
                "check the URL `{}`, the model `{}` and the preset `{}`; the server said: {server}",
                config.endpoint(),
                config.model,
                config.preset.name()
            );
            codes::at(codes::REJECTED, message, ins.span, label).with_help(help)
        }
        _ => codes::at(
            codes::MALFORMED,
            format!("unexpected HTTP status {status} from the LLM server"),
            ins.span,
            label,
        )
        .with_help(format!("the body starts with `{}`", excerpt(&ex.body))),
    }
}

/// A redirect that was not followed: to another origin, or too many within the origin.
fn redirect_diagnostic(config: &LlmConfig, ex: &Exchange, ins: &Instruction) -> Diagnostic {
    let status = ex.status;
    let endpoint = reqwest::Url::parse(&config.endpoint()).ok();
    let location = ex.header("location").map(|l| {
        endpoint
            .as_ref()
            .and_then(|e| e.join(l).ok())
            .map_or_else(|| l.to_string(), |u| u.to_string())
    });
    let target = location.as_deref().and_then(|l| reqwest::Url::parse(l).ok());
    let same_origin = matches!((&endpoint, &target), (Some(e), Some(t)) if e.origin() == t.origin());
    let message = format!(
        "the LLM server at `{}` redirected the request (HTTP {status})",
        config.base_url
    );
    let help = match (&location, same_origin) {
        (Some(l), false) => format!(
            "the server redirected to {}; normc does not follow redirects to another origin (scheme, host and \
port), since the request carries the prompt and the API key; if that server is the right one, give it with `--llm`",
            excerpt(l)
        ),
        (Some(l), true) => format!(
            "the server kept redirecting (last to {}); normc follows at most {MAX_REDIRECTS} redirects within the \
server's origin",
            excerpt(l)
        ),
        (None, _) => "the redirect has no `Location`; check the URL given with `--llm`".to_string(),
    };
    codes::at(
        codes::REDIRECT,
        message,
        ins.span,
        format!("HTTP {status}, not followed"),
    )
    .with_help(help)
}

fn fault_diagnostic(config: &LlmConfig, fault: &Fault, ins: &Instruction) -> Diagnostic {
    let base = &config.base_url;
    let tries = config.retry.max_retries + 1;
    match fault {
        Fault::Connect(detail) => codes::at(codes::CONNECT, format!("cannot connect to the LLM server at `{base}`"), ins.span, "not sent")
            .with_help(format!("is the server running at {base}? ({detail})")),
        Fault::Timeout(detail) => codes::at(codes::TIMEOUT, format!("the LLM server at `{base}` did not answer in time"), ins.span, "no answer")
            .with_help(format!(
                "{tries} attempt(s) timed out (connect timeout {:.1} s, read timeout {:.1} s; raise it with `--timeout`): {detail}",
                config.connect_timeout.as_secs_f64(),
                config.read_timeout.as_secs_f64()
            )),
        Fault::Deadline(limit) => codes::at(
            codes::TIMEOUT,
            format!("the LLM server at `{base}` did not finish its answer within the request deadline of {} s", seconds(*limit)),
            ins.span,
            "no answer",
        )
        .with_help(format!(
            "the response was still arriving when the deadline passed (a server that sends slowly is cut off, and not \
asked again); raise it with `--request-deadline` (by default twice `--timeout`, which is {} s here); the remaining \
instructions are not sent",
            seconds(config.read_timeout)
        )),
        Fault::Budget(what) => {
            let budget = config.file_deadline.map_or_else(|| "?".to_string(), seconds);
            codes::at(
                codes::BUDGET,
                format!("the time budget of the instruction file ran out (`--deadline {budget}`)"),
                ins.span,
                "no answer",
            )
            .with_help(format!(
                "it ran out {what}; the remaining instructions are not sent; raise `--deadline`, or compile again \
(answers so far are cached)"
            ))
        }
        Fault::TooLarge(max) => codes::at(codes::TOO_LARGE, format!("the LLM server's response is larger than {max} bytes"), ins.span, "answer dropped")
            .with_help("an answer for one instruction is a few hundred bytes; check the URL and the server (`max_response_bytes` in the config file raises the cap)"),
        Fault::Request(detail) => codes::at(codes::CONFIG, format!("cannot build the request to `{base}`"), ins.span, "not sent")
            .with_help(format!("{}; check the API key variable and the URL", excerpt(detail))),
    }
}

/// Returns the error message of a server's error body, shortened.
fn server_message(body: &str) -> String {
    let parsed: Option<Value> = serde_json::from_str(body).ok();
    let message = parsed.as_ref().and_then(|v| {
        let e = v.get("error")?;
        e.get("message")
            .and_then(Value::as_str)
            .or(e.as_str())
            .map(str::to_string)
    });
    format!("`{}`", excerpt(&message.unwrap_or_else(|| body.to_string())))
}

/// Prints a duration in seconds briefly.
fn seconds(d: Duration) -> String {
    compact_number((d.as_secs_f64() * 1000.0).round() / 1000.0)
}

/// Returns at most 200 characters of a text, on one line, control characters escaped.
fn excerpt(text: &str) -> String {
    let one_line: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    let short = match one_line.char_indices().nth(200) {
        Some((cut, _)) => format!("{}...", &one_line[..cut]),
        None => one_line,
    };
    visible(&short, false).into_owned()
}

/// A cache or replay miss; `sent_back` says why the previous answer went back to the
/// model when this was a repair round (the stored answer exists, but was refused).
fn miss(code: &'static str, ins: &Instruction, sent_back: Option<&str>, why: &str) -> Diagnostic {
    let sentence = excerpt(&ins.sentence);
    let (message, help) = match sent_back {
        None => (
            format!("no stored answer for `{sentence}`"),
            format!("{why}; run once with a server (and `--record DIR` for replay files) to fill it"),
        ),
        Some(previous) => (
            format!("the stored answer for `{sentence}` {previous}; there is no stored answer to that repair request"),
            format!(
                "{why}; the answers were stored by a run with other repair settings or one that stopped early; run \
once with a server (and `--record DIR` for replay files) to fill it"
            ),
        ),
    };
    codes::at(code, message, ins.span, "not answered").with_help(help)
}

fn write_warning(ins: &Instruction, what: &str, error: &str) -> Diagnostic {
    Diagnostic::warning(
        codes::CACHE_WRITE,
        format!("cannot write the LLM {what} file"),
        ins.span,
        "answer not stored",
    )
    .with_help(error.to_string())
}

/// The diagnostic of an instruction not sent because of an earlier fault; it names the instruction.
fn skipped(fatal: &Diagnostic, ins: &Instruction) -> Diagnostic {
    let message = format!("not sent: `{}`: {}", excerpt(&ins.sentence), fatal.message);
    let d = codes::at(fatal.code, message, ins.span, "not sent");
    d.with_help("an earlier instruction met this fault; fix it and compile again")
}

fn refused(ins: &Instruction, reason: &str, answer: &str) -> Diagnostic {
    let message = format!("the model gave no rule for `{}`", excerpt(&ins.sentence));
    let help = format!("reason: {}; the model answered: `{}`", excerpt(reason), excerpt(answer));
    codes::at(codes::REFUSED, message, ins.span, "no rule from this instruction").with_help(help)
}

fn repair_failed(
    ins: &Instruction,
    rounds: u32,
    answer: &str,
    checks: Vec<Diagnostic>,
    problems: &[String],
) -> Vec<Diagnostic> {
    let mut help = format!("the model answered: `{}`", excerpt(answer));
    if checks.is_empty() {
        // Nothing reached the checker: the answer itself is unusable (M511).
        help.push_str(&format!("; problems: {}", problems.join("; ")));
        let message = format!("the model's answer is still unusable after {rounds} repair round(s)");
        let d = codes::at(codes::UNUSABLE, message, ins.span, "no rule from this instruction");
        return vec![d.with_help(help)];
    }
    let message = format!("the model's answer still fails the checks after {rounds} repair round(s)");
    let head = codes::at(codes::REPAIR_FAILED, message, ins.span, "no rule from this instruction").with_help(help);
    let moved = checks.into_iter().map(|d| relabel(d, ins));
    std::iter::once(head).chain(moved).collect()
}

/// Moves a diagnostic of the model's rule text onto the instruction.
fn relabel(mut diagnostic: Diagnostic, ins: &Instruction) -> Diagnostic {
    let message = diagnostic.labels.first().map_or(String::new(), |l| l.message.clone());
    diagnostic.labels = vec![Label {
        span: ins.span,
        message: format!("in the model's answer: {message}"),
    }];
    diagnostic
}

/// Redacts the API key and escapes control characters (a help keeps its line breaks).
fn clean_diagnostic(redactor: &Redactor, mut d: Diagnostic) -> Diagnostic {
    let clean = |text: &str, newlines: bool| visible(&redactor.redact(text), newlines).into_owned();
    d.message = clean(&d.message, false);
    d.help = d.help.map(|h| clean(&h, true));
    for label in &mut d.labels {
        label.message = clean(&label.message, false);
    }
    d
}

fn accepted(ins: &Instruction, rules: Vec<Tuple>, corrections: &[String]) -> SentenceResult {
    let corrected = |c: &String| {
        Diagnostic::warning(
            codes::CORRECTED,
            "corrected the model's rule",
            ins.span,
            "the instruction says otherwise",
        )
        .with_help(c.clone())
    };
    SentenceResult {
        instruction: ins.clone(),
        rules,
        diagnostics: corrections.iter().map(corrected).collect(),
    }
}

fn failed(ins: &Instruction, diagnostics: Vec<Diagnostic>) -> SentenceResult {
    SentenceResult {
        instruction: ins.clone(),
        rules: Vec::new(),
        diagnostics,
    }
}
