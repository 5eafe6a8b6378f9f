//! The `M5xx` diagnostic codes of the LLM back end and their constructors.
//!
//! Every code has a page in `compiler/docs/codes/`. Transport faults point at the
//! instruction that was being sent; configuration errors carry no label.

use grammar::{Diagnostic, Severity, Span};

/// The server could not be reached (connection refused, unknown host).
pub const CONNECT: &str = "M501";
/// Connecting or reading timed out on every attempt.
pub const TIMEOUT: &str = "M502";
/// The server rejected the credentials (HTTP 401 or 403).
pub const AUTH: &str = "M503";
/// The server rejected the request (another HTTP 4xx).
pub const REJECTED: &str = "M504";
/// The server kept answering 429 or 5xx until the retries ran out.
pub const UNAVAILABLE: &str = "M505";
/// The response body exceeded the size cap.
pub const TOO_LARGE: &str = "M506";
/// The response body is not a chat completion.
pub const MALFORMED: &str = "M507";
/// The response has no choices or no message content.
pub const NO_CHOICES: &str = "M508";
/// The answer was cut off (`finish_reason: length`).
pub const TRUNCATED: &str = "M509";
/// The model declined the instruction.
pub const REFUSED: &str = "M510";
/// The answer is neither JSON rules nor rule-language text.
pub const UNUSABLE: &str = "M511";
/// The answer still fails the checks after every repair round.
pub const REPAIR_FAILED: &str = "M512";
/// `--offline` and the cache has no answer for the instruction.
pub const CACHE_MISS: &str = "M513";
/// `--replay` and the directory has no exchange for the request.
pub const REPLAY_MISS: &str = "M514";
/// The LLM configuration is invalid.
pub const CONFIG: &str = "M515";
/// The preset needs an API key and none is set.
pub const NO_KEY: &str = "M516";
/// The cache or the record directory could not be written (a warning).
pub const CACHE_WRITE: &str = "M517";
/// A rule of the answer is about an object the instruction does not name, or is
/// robot-wide although the instruction names an object.
pub const OFF_SENTENCE: &str = "M518";
/// The file's time budget (`--deadline`) ran out; the rest of the file is not sent.
pub const BUDGET: &str = "M519";
/// The server failed too often in a row (the circuit breaker); the rest is not sent.
pub const BREAKER: &str = "M520";
/// A cache entry failed its integrity check (a warning online, an error with `--offline`).
pub const CACHE_CORRUPT: &str = "M521";
/// The server redirected to another origin, which normc does not follow.
pub const REDIRECT: &str = "M522";
/// The checker dropped a side or speed the instruction does not state, or read a side
/// after `your` in the object's frame (a warning).
pub const CORRECTED: &str = "M523";

/// Creates an error that points at no source text (configuration problems).
pub fn global(code: &'static str, message: impl Into<String>) -> Diagnostic {
    Diagnostic {
        code,
        severity: Severity::Error,
        message: message.into(),
        labels: Vec::new(),
        help: None,
    }
}

/// Creates an error that points at an instruction.
pub fn at(code: &'static str, message: impl Into<String>, span: Span, label: impl Into<String>) -> Diagnostic {
    Diagnostic::error(code, message, span, label)
}
