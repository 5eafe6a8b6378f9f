//! Fuzzes what the LLM back end reads from a server: the chat-completion envelope, the
//! answer text (JSON rules, rule-language lines, refusals), the redactor and the
//! control-character escaping. No input may make any of them panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use nl::llm::answer::{parse_answer, parse_envelope, strip_fence, Reply};
use nl::llm::safe::{visible, Redactor};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(reply) = parse_envelope(text) {
        let _ = parse_answer(&reply);
    }
    let _ = strip_fence(text);
    let _ = parse_answer(&Reply {
        content: text.to_string(),
        finish_reason: None,
        refusal: None,
    });
    // The first line is a key, the rest a body that may echo it.
    let (key, body) = text.split_once('\n').unwrap_or((text, text));
    let _ = Redactor::new(Some(key)).redact(body);
    let _ = visible(body, true);
});
