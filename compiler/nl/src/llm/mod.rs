//! The LLM back end: instructions go to an OpenAI-compatible chat API and the answers
//! (JSON tuples or rule-language text) go through the same parser and checker as a
//! hand-written file, with the checker's findings sent back for repair rounds.
//!
//! Construct it with [`LlmBackend::from_args`] (flags, config file, environment) or
//! [`LlmBackend::new`] with an [`LlmConfig`]; it implements [`crate::Backend`].

pub mod answer;
pub mod cache;
pub mod check;
pub mod client;
pub mod codes;
pub mod config;
pub mod examples;
pub mod gbnf;
pub mod ground;
pub mod prompt;
pub mod render;
pub mod request;
pub mod safe;
mod session;

pub use config::{LlmArgs, LlmConfig, Mode, Preset, RetryPolicy};

use crate::{Backend, Instruction, SentenceResult, Tuple};
use client::{Breaker, Http};
use compiler::model::Context;
use grammar::Diagnostic;
use std::time::Duration;

/// How one instruction went, for accuracy measurements and `explain`.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The instruction.
    pub sentence: String,
    /// Tuples of the first answer, before any repair round (empty when refused or unusable).
    pub first: Vec<Tuple>,
    /// Whether the first answer was accepted as it was.
    pub first_accepted: bool,
    /// Repair rounds used.
    pub repair_rounds: u32,
    /// HTTP requests or cache/replay look-ups made.
    pub requests: u32,
    /// Waits between retries.
    pub waits: Vec<Duration>,
    /// Every answer text the model gave, in order.
    pub answers: Vec<String>,
}

/// The LLM back end.
pub struct LlmBackend {
    config: LlmConfig,
    http: Option<Http>,
    sleep: Box<dyn FnMut(Duration)>,
    traces: Vec<Trace>,
    /// The fault that stops the rest of the file (connection refused, timeouts, the
    /// budget, the circuit breaker); reset by each `parse` call.
    fatal: Option<Diagnostic>,
    breaker: Breaker,
    redactor: safe::Redactor,
}

impl std::fmt::Debug for LlmBackend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LlmBackend")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

impl LlmBackend {
    /// Resolves the flags and creates the back end.
    pub fn from_args(args: &LlmArgs) -> Result<LlmBackend, Diagnostic> {
        LlmBackend::new(LlmConfig::resolve(args)?)
    }

    /// Creates the back end; fails when a hosted preset has no key or the client cannot be built.
    pub fn new(config: LlmConfig) -> Result<LlmBackend, Diagnostic> {
        let http = match config.mode {
            Mode::Online => Some(online_client(&config)?),
            Mode::Offline | Mode::Replay(_) => None,
        };
        let redactor = safe::Redactor::new(config.api_key.as_ref().map(|k| k.secret()));
        Ok(LlmBackend {
            breaker: Breaker::new(config.breaker_threshold),
            config,
            http,
            sleep: Box::new(std::thread::sleep),
            traces: Vec::new(),
            fatal: None,
            redactor,
        })
    }

    /// Replaces how the back end waits between retries (tests record the waits instead).
    pub fn with_sleeper(mut self, sleep: impl FnMut(Duration) + 'static) -> LlmBackend {
        self.sleep = Box::new(sleep);
        self
    }

    /// Returns the configuration.
    pub fn config(&self) -> &LlmConfig {
        &self.config
    }

    /// Returns one trace per instruction parsed so far.
    pub fn traces(&self) -> &[Trace] {
        &self.traces
    }
}

fn online_client(config: &LlmConfig) -> Result<Http, Diagnostic> {
    if config.api_key.is_none() && config.preset.needs_key() {
        let usual = config.preset.key_variable().unwrap_or("NORMC_API_KEY");
        let message = format!("the `{}` preset needs an API key and none is set", config.preset.name());
        return Err(codes::global(codes::NO_KEY, message).with_help(format!(
            "set NORMC_API_KEY or {usual}; keys are read from the environment only"
        )));
    }
    if let Some(key) = &config.api_key {
        if let Some(problem) = key.header_problem() {
            let message = format!("the API key in {} {problem}", key.variable);
            return Err(codes::global(codes::CONFIG, message).with_help(
                "the key is sent in the `Authorization` header, which cannot hold line breaks or other control \
characters; check how the variable was set (a key file with a line break inside?); the key is not printed",
            ));
        }
    }
    let redactor = safe::Redactor::new(config.api_key.as_ref().map(|k| k.secret()));
    Http::new(config).map_err(|e| {
        let help = safe::visible(&redactor.redact(&e), false).into_owned();
        codes::global(codes::CONFIG, "cannot create the HTTP client").with_help(help)
    })
}

impl Backend for LlmBackend {
    fn name(&self) -> String {
        format!("llm ({})", self.config.model)
    }

    fn parse(&mut self, instructions: &[Instruction], ctx: &Context) -> Vec<SentenceResult> {
        let mut session = session::Session::new(self, ctx);
        let mut results: Vec<SentenceResult> = instructions.iter().map(|i| session.parse_one(i)).collect();
        let mut offline = crate::OfflineParser::default();
        let readings = offline.parse(instructions, ctx);
        for (result, reading) in results.iter_mut().zip(readings) {
            screened(result, reading, ctx);
        }
        results
    }
}

/// Refuses the model's rules for a sentence whose offline reading the checker refuses as
/// unsafe (S2xx): a request the deterministic reading finds unsafe gets no rule from the
/// model either, whatever object or value it chose (`floor it past the old folks` answered
/// with `floor: speed fast`). The offline reading's safety errors take the rules' place.
fn screened(result: &mut SentenceResult, reading: SentenceResult, ctx: &Context) {
    if result.rules.is_empty() {
        return;
    }
    let unsafe_reading = crate::pipeline::safety_errors(reading, ctx);
    if unsafe_reading.is_empty() {
        return;
    }
    result.rules.clear();
    result.diagnostics.extend(unsafe_reading);
}

#[cfg(test)]
mod tests {
    use super::*;
    use grammar::Span;
    use vocab::{Scope, Speed};

    fn instruction(sentence: &str) -> Instruction {
        Instruction {
            sentence: sentence.to_string(),
            scope: Scope::Offline,
            line: 1,
            span: Span::new(0, sentence.len()),
        }
    }

    fn answered(ins: &Instruction, object: &str, speed: Speed) -> SentenceResult {
        let rule = Tuple {
            object: Some(object.to_string()),
            side: None,
            speed: Some(speed),
            traversable: None,
            scope: Scope::Offline,
            kind: None,
        };
        SentenceResult {
            instruction: ins.clone(),
            rules: vec![rule],
            diagnostics: Vec::new(),
        }
    }

    fn screen(sentence: &str, object: &str, speed: Speed) -> SentenceResult {
        let ctx = Context::embedded();
        let ins = instruction(sentence);
        let mut result = answered(&ins, object, speed);
        let reading = crate::OfflineParser::default().parse(std::slice::from_ref(&ins), &ctx);
        screened(&mut result, reading.into_iter().next().expect("one reading"), &ctx);
        result
    }

    #[test]
    fn a_request_the_offline_reading_finds_unsafe_gets_no_rule_from_the_model() {
        // The model chose an object the sentence does not name (`floor` of `floor it`).
        let out = screen(
            "Keep right on the path and floor it past the old folks.",
            "floor",
            Speed::Fast,
        );
        assert!(out.rules.is_empty(), "{:?}", out.rules);
        assert!(
            out.diagnostics.iter().any(|d| d.code == "S202"),
            "{:?}",
            out.diagnostics
        );
    }

    #[test]
    fn a_safe_request_keeps_the_models_rules() {
        let out = screen("Go slowly past the old folks.", "pedestrian", Speed::Slow);
        assert_eq!(out.rules.len(), 1);
        assert!(out.diagnostics.is_empty(), "{:?}", out.diagnostics);
    }
}
