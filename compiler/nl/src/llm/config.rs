//! Configuration of the LLM back end: command-line flags, environment and an optional
//! YAML file, resolved into one [`LlmConfig`].
//!
//! Precedence: flags, then the config file, then the environment (`NORMC_LLM_URL`,
//! `NORMC_LLM_MODEL`), then the preset's defaults. The API key only ever comes from the
//! environment (`NORMC_API_KEY`, then the preset's usual variable).

use super::codes;
use super::examples::DEFAULT_EXAMPLES;
use grammar::Diagnostic;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Command-line flags of the LLM back end, flattened into `normc compile/parse/explain`.
#[derive(Debug, Clone, Default)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct LlmArgs {
    /// Base URL of an OpenAI-compatible API, such as `http://127.0.0.1:8080/v1`.
    #[cfg_attr(feature = "clap", arg(long = "llm", value_name = "URL"))]
    pub llm: Option<String>,
    /// Model name sent to the server (default: the preset's).
    #[cfg_attr(feature = "clap", arg(long = "model", value_name = "NAME"))]
    pub model: Option<String>,
    /// Request shape: `dashscope`, `openai`, `ollama` or `llamacpp` (default: guessed from the URL).
    #[cfg_attr(feature = "clap", arg(long = "preset", value_name = "PRESET"))]
    pub preset: Option<String>,
    /// YAML file with base_url, model, preset, timeouts, retries, repair_rounds, cache_dir.
    #[cfg_attr(feature = "clap", arg(long = "llm-config", value_name = "FILE"))]
    pub llm_config: Option<PathBuf>,
    /// How many times checker diagnostics go back to the model (default 2).
    #[cfg_attr(feature = "clap", arg(long = "repair-rounds", value_name = "N"))]
    pub repair_rounds: Option<u32>,
    /// Uses only the answer cache: no network; a miss is an error.
    #[cfg_attr(feature = "clap", arg(long = "offline"))]
    pub offline: bool,
    /// Writes every exchange (request without credentials, response) to DIR.
    #[cfg_attr(feature = "clap", arg(long = "record", value_name = "DIR"))]
    pub record: Option<PathBuf>,
    /// Serves exchanges recorded in DIR instead of the network; a miss is an error.
    #[cfg_attr(feature = "clap", arg(long = "replay", value_name = "DIR"))]
    pub replay: Option<PathBuf>,
    /// Directory of the answer cache (default: `$XDG_CACHE_HOME/normc` or `~/.cache/normc`).
    #[cfg_attr(feature = "clap", arg(long = "cache-dir", value_name = "DIR"))]
    pub cache_dir: Option<PathBuf>,
    /// Read timeout in seconds: the longest silence of the server within a request (default 60).
    #[cfg_attr(feature = "clap", arg(long = "timeout", value_name = "SECS"))]
    pub timeout: Option<f64>,
    /// Total time one request may take, from connecting to the last byte (default: twice `--timeout`).
    #[cfg_attr(feature = "clap", arg(long = "request-deadline", value_name = "SECS"))]
    pub request_deadline: Option<f64>,
    /// Time budget in seconds for all requests of one instruction file; what is not answered by then is not sent (default: none).
    #[cfg_attr(feature = "clap", arg(long = "deadline", value_name = "SECS"))]
    pub deadline: Option<f64>,
    /// Constrains llama.cpp answers with a GBNF grammar of the rule language instead of a JSON schema.
    #[cfg_attr(feature = "clap", arg(long = "llm-grammar"))]
    pub llm_grammar: bool,
    /// The offline parser first, the LLM only for the sentences it cannot read (T402).
    #[cfg_attr(feature = "clap", arg(long = "combined"))]
    pub combined: bool,
    /// Worked examples of the bank nearest to each instruction sent with it (default 3; 0: the fixed prompt alone).
    #[cfg_attr(feature = "clap", arg(long = "llm-examples", value_name = "N"))]
    pub llm_examples: Option<usize>,
}

impl LlmArgs {
    /// Returns whether the flags ask for the LLM back end at all.
    pub fn wants_llm(&self) -> bool {
        self.llm.is_some() || self.llm_config.is_some() || self.replay.is_some() || self.offline
    }
}

/// The request shape a server expects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Preset {
    /// Alibaba DashScope compatible mode: `response_format: json_object`.
    DashScope,
    /// OpenAI: `response_format: json_schema` with `strict: true`.
    OpenAi,
    /// Ollama's native `/api/chat` with the JSON schema in `format`.
    Ollama,
    /// llama.cpp server: `json_object` plus `schema`, or a GBNF `grammar`.
    LlamaCpp,
}

impl Preset {
    /// Parses a preset name.
    pub fn from_name(name: &str) -> Option<Preset> {
        match name.trim().to_ascii_lowercase().replace(['-', '_', '.'], "").as_str() {
            "dashscope" | "qwen" => Some(Preset::DashScope),
            "openai" => Some(Preset::OpenAi),
            "ollama" => Some(Preset::Ollama),
            "llamacpp" | "llama" => Some(Preset::LlamaCpp),
            _ => None,
        }
    }

    /// Guesses the preset from a base URL.
    pub fn guess(url: &str) -> Preset {
        let lower = url.to_ascii_lowercase();
        if lower.contains("dashscope.aliyuncs.com") || lower.contains("dashscope-intl.aliyuncs.com") {
            Preset::DashScope
        } else if lower.contains("api.openai.com") {
            Preset::OpenAi
        } else if lower.contains(":11434") {
            Preset::Ollama
        } else {
            Preset::LlamaCpp
        }
    }

    /// Returns the preset's name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Preset::DashScope => "dashscope",
            Preset::OpenAi => "openai",
            Preset::Ollama => "ollama",
            Preset::LlamaCpp => "llamacpp",
        }
    }

    /// Returns the model used when none is given.
    pub fn default_model(self) -> &'static str {
        match self {
            Preset::DashScope => "qwen-vl-max",
            Preset::OpenAi => "gpt-4o-mini",
            Preset::Ollama => "qwen2.5:7b",
            Preset::LlamaCpp => "qwen2.5-coder-1.5b-instruct",
        }
    }

    /// Returns the provider's usual API-key variable, if it has one.
    pub fn key_variable(self) -> Option<&'static str> {
        match self {
            Preset::DashScope => Some("DASHSCOPE_API_KEY"),
            Preset::OpenAi => Some("OPENAI_API_KEY"),
            Preset::Ollama | Preset::LlamaCpp => None,
        }
    }

    /// Returns whether the provider refuses requests without a key.
    pub fn needs_key(self) -> bool {
        self.key_variable().is_some()
    }
}

/// Where an API key came from (the key itself is in [`ApiKey`]).
#[derive(Clone, PartialEq, Eq)]
pub struct ApiKey {
    /// The secret; only ever written into the `Authorization` header.
    secret: String,
    /// The environment variable it was read from.
    pub variable: String,
}

impl ApiKey {
    /// Creates a key read from a variable.
    pub fn new(secret: impl Into<String>, variable: impl Into<String>) -> Self {
        Self {
            secret: secret.into(),
            variable: variable.into(),
        }
    }

    /// Returns the secret, for the `Authorization` header and for scrubbing.
    pub fn secret(&self) -> &str {
        &self.secret
    }

    /// Returns what makes the key unusable in an `Authorization` header, if anything
    /// (without showing the key).
    pub fn header_problem(&self) -> Option<&'static str> {
        if self.secret.contains(['\r', '\n']) {
            Some("contains a line break")
        } else if reqwest::header::HeaderValue::from_str(&format!("Bearer {}", self.secret)).is_err() {
            Some("contains characters not allowed in an HTTP header (control characters)")
        } else {
            None
        }
    }
}

impl std::fmt::Debug for ApiKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ApiKey(from {}, redacted)", self.variable)
    }
}

/// Retry policy for 429, 5xx and timeouts.
#[derive(Debug, Clone, PartialEq)]
pub struct RetryPolicy {
    /// Retries after the first attempt.
    pub max_retries: u32,
    /// Delay before the first retry; doubles each time.
    pub base_delay: Duration,
    /// Upper bound of one backoff delay.
    pub max_delay: Duration,
    /// Upper bound of a server's `Retry-After`.
    pub retry_after_cap: Duration,
}

impl Default for RetryPolicy {
    fn default() -> Self {
        Self {
            max_retries: 3,
            base_delay: Duration::from_millis(500),
            max_delay: Duration::from_secs(8),
            retry_after_cap: Duration::from_secs(60),
        }
    }
}

/// Where answers come from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Mode {
    /// The network, with the cache in front.
    Online,
    /// The cache only.
    Offline,
    /// Recorded exchanges in a directory.
    Replay(PathBuf),
}

/// The resolved configuration of the LLM back end.
#[derive(Debug, Clone)]
pub struct LlmConfig {
    /// Base URL without a trailing slash, such as `http://127.0.0.1:8765/v1`.
    pub base_url: String,
    /// Model name.
    pub model: String,
    /// Request shape.
    pub preset: Preset,
    /// API key, when one is set.
    pub api_key: Option<ApiKey>,
    /// Connect timeout.
    pub connect_timeout: Duration,
    /// Read timeout: the longest silence of the server within one request (waiting for the
    /// response head, then between two reads of the body).
    pub read_timeout: Duration,
    /// Total time of one request attempt; `None` means twice the read timeout
    /// (see [`LlmConfig::request_deadline`]).
    pub request_deadline: Option<Duration>,
    /// Time budget of one `parse` call (one instruction file): requests and the waits
    /// between retries; `None` means no budget.
    pub file_deadline: Option<Duration>,
    /// Consecutive failed attempts (429, 5xx, timeouts) after which no more requests go to
    /// the server for the rest of the file; 0 disables the circuit breaker.
    pub breaker_threshold: u32,
    /// Retry policy.
    pub retry: RetryPolicy,
    /// Rounds of checker feedback to the model.
    pub repair_rounds: u32,
    /// Answer cache directory; `None` disables the cache.
    pub cache_dir: Option<PathBuf>,
    /// Network, cache only, or replay.
    pub mode: Mode,
    /// Directory that receives every exchange.
    pub record_dir: Option<PathBuf>,
    /// Largest response body accepted, in bytes.
    pub max_response_bytes: usize,
    /// Sampling temperature.
    pub temperature: f64,
    /// Largest answer in tokens.
    pub max_tokens: u32,
    /// llama.cpp only: constrain with a GBNF grammar of the rule language.
    pub grammar: bool,
    /// Worked examples of the bank nearest to the instruction, sent after the fixed
    /// prompt ([`super::examples`]); 0 sends the fixed prompt alone.
    pub examples: usize,
    /// Files of the example bank to leave out (names of `examples::BANK_FILES`): the bank
    /// as it was when some recorded requests were made, so that they replay.
    pub bank_left_out: Vec<String>,
}

/// The optional YAML configuration file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileConfig {
    base_url: Option<String>,
    model: Option<String>,
    preset: Option<String>,
    connect_timeout: Option<f64>,
    timeout: Option<f64>,
    request_deadline: Option<f64>,
    deadline: Option<f64>,
    circuit_breaker: Option<u32>,
    retries: Option<u32>,
    backoff_ms: Option<u64>,
    max_backoff_ms: Option<u64>,
    retry_after_cap: Option<f64>,
    repair_rounds: Option<u32>,
    cache_dir: Option<PathBuf>,
    max_response_bytes: Option<usize>,
    temperature: Option<f64>,
    max_tokens: Option<u32>,
    grammar: Option<bool>,
    examples: Option<usize>,
}

/// The default cap on response bodies: 1 MiB.
pub const DEFAULT_MAX_RESPONSE_BYTES: usize = 1 << 20;

/// The default circuit-breaker threshold: consecutive failed attempts (HTTP 429, 5xx,
/// timeouts) after which the server is not asked again for the rest of the file. With the
/// default 3 retries, that is one instruction's four attempts and one more.
pub const DEFAULT_BREAKER_THRESHOLD: u32 = 5;

/// The most retrieved examples one request may carry (each adds about 60 tokens).
pub const MAX_EXAMPLES: usize = 16;

/// The largest number of seconds a timeout or deadline takes: one day.
pub const MAX_SECONDS: f64 = 86_400.0;

/// The config-file keys, for error messages.
const KNOWN_KEYS: &str = "base_url, model, preset, connect_timeout, timeout, request_deadline, deadline, \
circuit_breaker, retries, backoff_ms, max_backoff_ms, retry_after_cap, repair_rounds, cache_dir, max_response_bytes, \
temperature, max_tokens, grammar, examples";

impl LlmConfig {
    /// Resolves flags, the config file and the environment into a configuration.
    pub fn resolve(args: &LlmArgs) -> Result<LlmConfig, Diagnostic> {
        Self::resolve_with(args, &|name| std::env::var(name).ok())
    }

    /// Resolves like [`LlmConfig::resolve`] with an explicit environment lookup.
    pub fn resolve_with(args: &LlmArgs, env: &dyn Fn(&str) -> Option<String>) -> Result<LlmConfig, Diagnostic> {
        let file = match &args.llm_config {
            Some(path) => read_file_config(path)?,
            None => FileConfig::default(),
        };
        let base_url = pick_base_url(args, &file, env)?;
        let preset = pick_preset(args, &file, &base_url)?;
        let model = args
            .model
            .clone()
            .or(file.model.clone())
            .or_else(|| env("NORMC_LLM_MODEL"))
            .unwrap_or_else(|| preset.default_model().to_string());
        let mut config = LlmConfig::new(base_url, model, preset);
        config.api_key = find_key(preset, env);
        config.apply_file(&file)?;
        config.apply_args(args, env)?;
        Ok(config)
    }

    /// Creates a configuration with defaults for everything but the server.
    pub fn new(base_url: impl Into<String>, model: impl Into<String>, preset: Preset) -> LlmConfig {
        LlmConfig {
            base_url: base_url.into().trim_end_matches('/').to_string(),
            model: model.into(),
            preset,
            api_key: None,
            connect_timeout: Duration::from_secs(10),
            read_timeout: Duration::from_secs(60),
            request_deadline: None,
            file_deadline: None,
            breaker_threshold: DEFAULT_BREAKER_THRESHOLD,
            retry: RetryPolicy::default(),
            repair_rounds: 2,
            cache_dir: None,
            mode: Mode::Online,
            record_dir: None,
            max_response_bytes: DEFAULT_MAX_RESPONSE_BYTES,
            temperature: 0.0,
            max_tokens: 512,
            grammar: false,
            examples: DEFAULT_EXAMPLES,
            bank_left_out: Vec::new(),
        }
    }

    fn apply_file(&mut self, file: &FileConfig) -> Result<(), Diagnostic> {
        if let Some(s) = file.connect_timeout {
            self.connect_timeout = seconds(s, "connect_timeout")?;
        }
        if let Some(s) = file.timeout {
            self.read_timeout = seconds(s, "timeout")?;
        }
        if let Some(s) = file.request_deadline {
            self.request_deadline = Some(seconds(s, "request_deadline")?);
        }
        if let Some(s) = file.deadline {
            self.file_deadline = Some(seconds(s, "deadline")?);
        }
        self.breaker_threshold = file.circuit_breaker.unwrap_or(self.breaker_threshold);
        if let Some(s) = file.retry_after_cap {
            self.retry.retry_after_cap = seconds(s, "retry_after_cap")?;
        }
        self.retry.max_retries = file.retries.unwrap_or(self.retry.max_retries).min(10);
        self.retry.base_delay = file.backoff_ms.map_or(self.retry.base_delay, Duration::from_millis);
        self.retry.max_delay = file.max_backoff_ms.map_or(self.retry.max_delay, Duration::from_millis);
        self.repair_rounds = file.repair_rounds.unwrap_or(self.repair_rounds);
        self.cache_dir = file.cache_dir.clone().or(self.cache_dir.take());
        self.max_response_bytes = file.max_response_bytes.unwrap_or(self.max_response_bytes);
        self.temperature = file.temperature.unwrap_or(self.temperature);
        self.max_tokens = file.max_tokens.unwrap_or(self.max_tokens);
        self.grammar = file.grammar.unwrap_or(self.grammar);
        self.examples = examples(file.examples.unwrap_or(self.examples), "examples")?;
        Ok(())
    }

    fn apply_args(&mut self, args: &LlmArgs, env: &dyn Fn(&str) -> Option<String>) -> Result<(), Diagnostic> {
        if let Some(s) = args.timeout {
            self.read_timeout = seconds(s, "--timeout")?;
        }
        if let Some(s) = args.request_deadline {
            self.request_deadline = Some(seconds(s, "--request-deadline")?);
        }
        if let Some(s) = args.deadline {
            self.file_deadline = Some(seconds(s, "--deadline")?);
        }
        self.repair_rounds = args.repair_rounds.unwrap_or(self.repair_rounds);
        self.examples = examples(args.llm_examples.unwrap_or(self.examples), "--llm-examples")?;
        self.grammar = self.grammar || args.llm_grammar;
        if self.grammar && self.preset != Preset::LlamaCpp {
            return Err(config_error(
                "`--llm-grammar` needs the `llamacpp` preset",
                format!(
                    "the preset is `{}`; GBNF grammars are a llama.cpp feature",
                    self.preset.name()
                ),
            ));
        }
        self.cache_dir = args
            .cache_dir
            .clone()
            .or(self.cache_dir.take())
            .or_else(|| default_cache_dir(env));
        self.record_dir = args.record.clone();
        self.mode = match (&args.replay, args.offline) {
            (Some(_), true) => {
                return Err(config_error(
                    "`--replay` and `--offline` exclude each other",
                    "use `--replay DIR` for recorded exchanges or `--offline` for the cache",
                ))
            }
            (Some(dir), false) => Mode::Replay(dir.clone()),
            (None, true) => Mode::Offline,
            (None, false) => Mode::Online,
        };
        Ok(())
    }

    /// Returns the total time one request attempt may take: the configured deadline, else
    /// twice the read timeout (at most [`MAX_SECONDS`]).
    pub fn request_deadline(&self) -> Duration {
        self.request_deadline.unwrap_or_else(|| {
            self.read_timeout
                .saturating_mul(2)
                .min(Duration::from_secs_f64(MAX_SECONDS))
        })
    }

    /// Returns the URL requests are posted to.
    pub fn endpoint(&self) -> String {
        match self.preset {
            Preset::Ollama => format!("{}/api/chat", self.base_url.trim_end_matches("/v1")),
            _ => format!("{}/chat/completions", self.base_url),
        }
    }
}

fn read_file_config(path: &Path) -> Result<FileConfig, Diagnostic> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        config_error(
            format!("cannot read the LLM config file `{}`", path.display()),
            e.to_string(),
        )
    })?;
    serde_yaml::from_str(&text).map_err(|e| {
        config_error(
            format!("invalid LLM config file `{}`", path.display()),
            format!("{e}; known keys: {KNOWN_KEYS}"),
        )
    })
}

fn pick_base_url(
    args: &LlmArgs,
    file: &FileConfig,
    env: &dyn Fn(&str) -> Option<String>,
) -> Result<String, Diagnostic> {
    let url = args
        .llm
        .clone()
        .or(file.base_url.clone())
        .or_else(|| env("NORMC_LLM_URL"));
    match url {
        Some(u) if u.starts_with("http://") || u.starts_with("https://") => Ok(u.trim_end_matches('/').to_string()),
        Some(u) => Err(config_error(
            format!("`{u}` is not an http or https URL"),
            "give the server's base URL, such as `http://127.0.0.1:8080/v1`",
        )),
        // Replay and offline mode need no server; the URL only names the model's origin.
        None if args.replay.is_some() || args.offline => Ok("http://127.0.0.1:8080/v1".to_string()),
        None => Err(config_error(
            "no LLM server configured",
            "pass `--llm URL`, set `base_url` in the `--llm-config` file, or set NORMC_LLM_URL",
        )),
    }
}

fn pick_preset(args: &LlmArgs, file: &FileConfig, url: &str) -> Result<Preset, Diagnostic> {
    match args.preset.as_deref().or(file.preset.as_deref()) {
        Some(name) => Preset::from_name(name).ok_or_else(|| {
            config_error(
                format!("unknown preset `{name}`"),
                "expected `dashscope`, `openai`, `ollama` or `llamacpp`",
            )
        }),
        None => Ok(Preset::guess(url)),
    }
}

fn find_key(preset: Preset, env: &dyn Fn(&str) -> Option<String>) -> Option<ApiKey> {
    let usual = preset.key_variable();
    std::iter::once("NORMC_API_KEY").chain(usual).find_map(|var| {
        env(var)
            .filter(|v| !v.trim().is_empty())
            .map(|v| ApiKey::new(v.trim(), var))
    })
}

fn default_cache_dir(env: &dyn Fn(&str) -> Option<String>) -> Option<PathBuf> {
    let xdg = env("XDG_CACHE_HOME").filter(|v| !v.is_empty()).map(PathBuf::from);
    let home = || {
        env("HOME")
            .filter(|v| !v.is_empty())
            .map(|h| Path::new(&h).join(".cache"))
    };
    xdg.or_else(home).map(|base| base.join("normc"))
}

/// Checks a number of seconds: more than 0 and at most [`MAX_SECONDS`] (one day).
fn seconds(value: f64, what: &str) -> Result<Duration, Diagnostic> {
    if value.is_finite() && value > 0.0 && value <= MAX_SECONDS {
        Ok(Duration::from_secs_f64(value))
    } else {
        Err(config_error(
            format!(
                "`{what}` must be more than 0 and at most {MAX_SECONDS} seconds (one day), found `{}`",
                compact_number(value)
            ),
            "use a value such as `30` or `0.5`",
        ))
    }
}

fn examples(value: usize, what: &str) -> Result<usize, Diagnostic> {
    if value <= MAX_EXAMPLES {
        Ok(value)
    } else {
        Err(config_error(
            format!("`{what}` must be at most {MAX_EXAMPLES}, found `{value}`"),
            format!("each example lengthens every request; the default is {DEFAULT_EXAMPLES}, 0 sends none"),
        ))
    }
}

/// Prints a number briefly: `1e300` rather than its 301 digits.
pub fn compact_number(value: f64) -> String {
    let magnitude = value.abs();
    if value.is_finite() && value != 0.0 && !(1e-3..1e6).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

fn config_error(message: impl Into<String>, help: impl Into<String>) -> Diagnostic {
    codes::global(codes::CONFIG, message).with_help(help)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env_of(pairs: &'static [(&'static str, &'static str)]) -> impl Fn(&str) -> Option<String> {
        move |name| pairs.iter().find(|(k, _)| *k == name).map(|(_, v)| v.to_string())
    }

    #[test]
    fn guesses_presets_from_urls() {
        assert_eq!(
            Preset::guess("https://dashscope.aliyuncs.com/compatible-mode/v1"),
            Preset::DashScope
        );
        assert_eq!(Preset::guess("https://api.openai.com/v1"), Preset::OpenAi);
        assert_eq!(Preset::guess("http://localhost:11434/v1"), Preset::Ollama);
        assert_eq!(Preset::guess("http://127.0.0.1:8765/v1"), Preset::LlamaCpp);
    }

    #[test]
    fn key_falls_back_to_the_providers_variable() {
        let args = LlmArgs {
            llm: Some("https://dashscope.aliyuncs.com/compatible-mode/v1/".into()),
            ..LlmArgs::default()
        };
        let c = LlmConfig::resolve_with(&args, &env_of(&[("DASHSCOPE_API_KEY", "k1"), ("HOME", "/h")])).unwrap();
        assert_eq!(
            c.api_key.as_ref().map(|k| k.variable.as_str()),
            Some("DASHSCOPE_API_KEY")
        );
        assert_eq!(c.model, "qwen-vl-max");
        assert_eq!(c.base_url, "https://dashscope.aliyuncs.com/compatible-mode/v1");
        assert_eq!(c.cache_dir, Some(PathBuf::from("/h/.cache/normc")));
        let c = LlmConfig::resolve_with(&args, &env_of(&[("NORMC_API_KEY", "k0"), ("DASHSCOPE_API_KEY", "k1")]));
        assert_eq!(c.unwrap().api_key.unwrap().variable, "NORMC_API_KEY");
    }

    #[test]
    fn debug_output_hides_the_key() {
        let key = ApiKey::new("sk-secret-value", "NORMC_API_KEY");
        assert!(!format!("{key:?}").contains("sk-secret"));
    }

    #[test]
    fn bad_settings_are_config_errors() {
        let bad_url = LlmArgs {
            llm: Some("localhost:8080".into()),
            ..LlmArgs::default()
        };
        assert_eq!(
            LlmConfig::resolve_with(&bad_url, &env_of(&[])).unwrap_err().code,
            codes::CONFIG
        );
        let none = LlmArgs::default();
        assert_eq!(
            LlmConfig::resolve_with(&none, &env_of(&[])).unwrap_err().code,
            codes::CONFIG
        );
        let grammar = LlmArgs {
            llm: Some("https://api.openai.com/v1".into()),
            llm_grammar: true,
            ..LlmArgs::default()
        };
        assert_eq!(
            LlmConfig::resolve_with(&grammar, &env_of(&[])).unwrap_err().code,
            codes::CONFIG
        );
        let preset = LlmArgs {
            llm: Some("http://x/v1".into()),
            preset: Some("claude".into()),
            ..LlmArgs::default()
        };
        assert!(LlmConfig::resolve_with(&preset, &env_of(&[]))
            .unwrap_err()
            .message
            .contains("`claude`"));
    }

    #[test]
    fn retrieved_examples_default_to_three_and_are_bounded() {
        let url = |n: Option<usize>| LlmArgs {
            llm: Some("http://127.0.0.1:8765/v1".into()),
            llm_examples: n,
            ..LlmArgs::default()
        };
        assert_eq!(LlmConfig::resolve_with(&url(None), &env_of(&[])).unwrap().examples, 3);
        assert_eq!(
            LlmConfig::resolve_with(&url(Some(0)), &env_of(&[])).unwrap().examples,
            0
        );
        let err = LlmConfig::resolve_with(&url(Some(MAX_EXAMPLES + 1)), &env_of(&[])).unwrap_err();
        assert_eq!(err.code, codes::CONFIG);
        assert!(
            err.message.contains("`--llm-examples` must be at most 16"),
            "{}",
            err.message
        );
    }

    #[test]
    fn ollama_posts_to_the_native_endpoint() {
        let c = LlmConfig::new("http://localhost:11434/v1", "m", Preset::Ollama);
        assert_eq!(c.endpoint(), "http://localhost:11434/api/chat");
        let c = LlmConfig::new("http://127.0.0.1:8765/v1/", "m", Preset::LlamaCpp);
        assert_eq!(c.endpoint(), "http://127.0.0.1:8765/v1/chat/completions");
    }
}
