//! One `parse` call: the prompt built once, then per instruction the exchange with the
//! model, the checks and the repair rounds.

use super::answer::{parse_answer, parse_envelope, EnvelopeError, Reply};
use super::cache::{self, Record, RecordedRequest, RecordedResponse};
use super::check::{judge, Verdict};
use super::client::{Exchange, Fault};
use super::codes;
use super::config::{LlmConfig, Mode};
use super::prompt::{named_classes, Message, Prompt, Style, PROMPT_VERSION};
use super::{gbnf, request, LlmBackend, Trace};
use crate::{Instruction, SentenceResult, Tuple};
use compiler::model::Context;
use grammar::{Diagnostic, Label};
use serde_json::Value;

/// The state of one `parse` call.
pub(super) struct Session<'a> {
    backend: &'a mut LlmBackend,
    ctx: &'a Context,
    prompt: Prompt,
    grammar: Option<String>,
    notes: Vec<Diagnostic>,
}

impl<'a> Session<'a> {
    /// Builds the prompt (and grammar) for the context's ontology.
    pub(super) fn new(backend: &'a mut LlmBackend, ctx: &'a Context) -> Self {
        let style = if backend.config.grammar {
            Style::RuleText
        } else {
            Style::Json
        };
        let grammar = backend.config.grammar.then(|| gbnf::rule_grammar(&ctx.ontology));
        Session {
            prompt: Prompt::new(&ctx.ontology, style),
            backend,
            ctx,
            grammar,
            notes: Vec::new(),
        }
    }

    /// Parses one instruction, recording a trace; the API key is scrubbed from the result.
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
        let config = &self.backend.config;
        result.diagnostics = result
            .diagnostics
            .into_iter()
            .map(|d| scrub_diagnostic(config, d))
            .collect();
        trace.answers = trace.answers.iter().map(|a| super::scrub_secret(config, a)).collect();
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
        for round in 0..=rounds {
            let reply = match self.ask(&messages, ins, round, trace) {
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
                Verdict::Accepted { tuples, .. } => return accepted(ins, tuples),
                Verdict::Refused(_) if round < rounds && !challenged && !named.is_empty() => {
                    challenged = true;
                    messages.push(Message::new("assistant", reply.content));
                    messages.push(self.prompt.challenge(&ins.sentence, &named));
                }
                Verdict::Refused(reason) => return failed(ins, vec![refused(ins, &reason, &reply.content)]),
                Verdict::Problems {
                    problems, diagnostics, ..
                } if round == rounds => {
                    return failed(ins, repair_failed(ins, rounds, &reply.content, diagnostics, &problems))
                }
                Verdict::Problems { problems, .. } => {
                    messages.push(Message::new("assistant", reply.content));
                    messages.push(self.prompt.repair(&ins.sentence, &problems));
                }
            }
        }
        failed(ins, Vec::new())
    }

    fn fault(&mut self, ins: &Instruction, diagnostic: Diagnostic) -> SentenceResult {
        if [codes::CONNECT, codes::TIMEOUT, codes::AUTH].contains(&diagnostic.code) {
            self.backend.fatal = Some(diagnostic.clone());
        }
        failed(ins, vec![diagnostic])
    }

    /// Sends one conversation (or looks it up) and returns the model's reply.
    fn ask(
        &mut self,
        messages: &[Message],
        ins: &Instruction,
        round: u32,
        trace: &mut Trace,
    ) -> Result<Reply, Diagnostic> {
        let body = request::body(&self.backend.config, messages, self.grammar.as_deref());
        let key = request::cache_key(&body);
        trace.requests += 1;
        let config = &self.backend.config;
        let (exchange, fresh) = match &config.mode {
            Mode::Replay(dir) => match cache::read_record(dir, &key) {
                Some(record) => (record.response.exchange(), false),
                None => {
                    return Err(miss(
                        codes::REPLAY_MISS,
                        ins,
                        &format!("`{}` has no recorded exchange `{key}`", dir.display()),
                    ))
                }
            },
            Mode::Offline => match config.cache_dir.as_deref().and_then(|d| cache::read_cached(d, &key)) {
                Some(body) => (ok_exchange(body), false),
                None => {
                    return Err(miss(
                        codes::CACHE_MISS,
                        ins,
                        "the cache has no answer for it (model, prompt version and instruction)",
                    ))
                }
            },
            Mode::Online => self.fetch(&body, &key, ins, round, trace)?,
        };
        let reply = reply_of(&self.backend.config, &exchange, ins)?;
        if fresh {
            self.store(&key, &ins.sentence, &exchange.body);
        }
        Ok(reply)
    }

    /// Returns a cached answer, or posts with retries (and records); `true` when fresh.
    fn fetch(
        &mut self,
        body: &Value,
        key: &str,
        ins: &Instruction,
        round: u32,
        trace: &mut Trace,
    ) -> Result<(Exchange, bool), Diagnostic> {
        let backend = &mut *self.backend;
        let config = &backend.config;
        let cached = config.cache_dir.as_deref().filter(|_| config.record_dir.is_none());
        if let Some(hit) = cached.and_then(|d| cache::read_cached(d, key)) {
            return Ok((ok_exchange(hit), false));
        }
        let Some(http) = backend.http.as_ref() else {
            return Err(codes::at(
                codes::CONFIG,
                "no HTTP client is configured",
                ins.span,
                "not sent",
            ));
        };
        let sleep = &mut backend.sleep;
        let mut wait = |d| {
            trace.waits.push(d);
            sleep(d);
        };
        let exchange = http
            .post_with_retries(body, &config.retry, &mut wait)
            .map_err(|f| fault_diagnostic(config, &f, ins))?;
        if let Some(dir) = &config.record_dir {
            let record = record_of(config, key, ins, round, body, &exchange);
            if let Err(e) = cache::write_record(dir, &record) {
                self.notes.push(write_warning(ins, "record", &e));
            }
        }
        Ok((exchange, true))
    }

    fn store(&mut self, key: &str, sentence: &str, body: &str) {
        let config = &self.backend.config;
        let Some(dir) = &config.cache_dir else { return };
        let body = super::scrub_secret(config, body);
        if let Err(e) = cache::write_cached(dir, key, &config.model, sentence, &body) {
            let span = grammar::Span::default();
            self.notes.push(
                Diagnostic::warning(codes::CACHE_WRITE, "cannot write the LLM answer cache", span, "").with_help(e),
            );
        }
    }
}

fn ok_exchange(body: String) -> Exchange {
    Exchange {
        status: 200,
        headers: Vec::new(),
        body,
    }
}

fn record_of(config: &LlmConfig, key: &str, ins: &Instruction, round: u32, body: &Value, ex: &Exchange) -> Record {
    let endpoint = config.endpoint();
    let path = reqwest::Url::parse(&endpoint).map_or(endpoint, |u| u.path().to_string());
    Record {
        key: key.to_string(),
        prompt_version: PROMPT_VERSION.to_string(),
        preset: config.preset.name().to_string(),
        instruction: ins.sentence.clone(),
        scope: Some(ins.scope.word().to_string()),
        round,
        request: RecordedRequest {
            path,
            body: body.clone(),
        },
        response: RecordedResponse {
            status: ex.status,
            headers: ex.headers.clone(),
            body: super::scrub_secret(config, &ex.body),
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
        Fault::TooLarge(max) => codes::at(codes::TOO_LARGE, format!("the LLM server's response is larger than {max} bytes"), ins.span, "answer dropped")
            .with_help("an answer for one instruction is a few hundred bytes; check the URL and the server (`max_response_bytes` in the config file raises the cap)"),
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

/// Returns at most 200 characters of a text, on one line.
fn excerpt(text: &str) -> String {
    let one_line: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    match one_line.char_indices().nth(200) {
        Some((cut, _)) => format!("{}...", &one_line[..cut]),
        None => one_line,
    }
}

fn miss(code: &'static str, ins: &Instruction, why: &str) -> Diagnostic {
    let message = format!("no stored answer for `{}`", excerpt(&ins.sentence));
    let help = format!("{why}; run once with a server (and `--record DIR` for replay files) to fill it");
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

fn skipped(fatal: &Diagnostic, ins: &Instruction) -> Diagnostic {
    let message = format!("not sent: {}", fatal.message);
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

fn scrub_diagnostic(config: &LlmConfig, mut d: Diagnostic) -> Diagnostic {
    d.message = super::scrub_secret(config, &d.message);
    d.help = d.help.map(|h| super::scrub_secret(config, &h));
    for label in &mut d.labels {
        label.message = super::scrub_secret(config, &label.message);
    }
    d
}

fn accepted(ins: &Instruction, rules: Vec<Tuple>) -> SentenceResult {
    SentenceResult {
        instruction: ins.clone(),
        rules,
        diagnostics: Vec::new(),
    }
}

fn failed(ins: &Instruction, diagnostics: Vec<Diagnostic>) -> SentenceResult {
    SentenceResult {
        instruction: ins.clone(),
        rules: Vec::new(),
        diagnostics,
    }
}
