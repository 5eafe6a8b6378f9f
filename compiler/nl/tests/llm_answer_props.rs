//! Property tests of what the LLM back end does with text a server controls: the answer
//! parser (`llm::answer`) never panics, whatever the body or the answer text, and
//! neither do the checks, the redactor or the control-character escaping. The
//! cargo-fuzz target `fuzz/fuzz_targets/llm_answer.rs` runs the same entry points.

use compiler::model::{Context, Options};
use compiler::ontology::Ontology;
use nl::llm::answer::{parse_answer, parse_envelope, strip_fence, Reply};
use nl::llm::check::{judge, off_sentence};
use nl::llm::safe::{visible, Redactor};
use proptest::prelude::*;
use serde_json::Value;
use std::sync::OnceLock;
use vocab::Scope;

fn context() -> &'static Context {
    static CTX: OnceLock<Context> = OnceLock::new();
    CTX.get_or_init(|| Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    })
}

/// Words that make JSON-ish text interesting to the parser.
const WORDS: &[&str] = &[
    "rules",
    "refusal",
    "object",
    "side",
    "speed",
    "traversable",
    "scope",
    "grass",
    "robot",
    "curtain",
    "left",
    "fast",
    "yes",
    "no",
    "null",
    "none",
    "n/a",
    "",
    " ",
    "草坪",
    "choices",
    "message",
    "content",
    "finish_reason",
    "length",
    "\u{1b}[31m",
    "\n",
    "\"",
    "\\",
];

fn word() -> impl Strategy<Value = String> {
    prop_oneof![
        proptest::sample::select(WORDS).prop_map(str::to_string),
        "[a-z \\-_]{0,12}",
        any::<String>(),
    ]
}

/// JSON values built from the interesting words, nested a few levels.
fn json_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(Value::from),
        any::<f64>().prop_map(Value::from),
        word().prop_map(Value::String),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::vec((word(), inner), 0..6).prop_map(|pairs| Value::Object(pairs.into_iter().collect())),
        ]
    })
}

/// Text made of JSON tokens and words, mostly not valid JSON.
fn json_ish() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        proptest::sample::select(
            &[
                "{",
                "}",
                "[",
                "]",
                ":",
                ",",
                "\"",
                "```json\n",
                "```",
                "# refusal:",
                "\\u00"
            ][..]
        )
        .prop_map(str::to_string),
        word().prop_map(|w| format!("\"{w}\"")),
        word(),
    ];
    prop::collection::vec(token, 0..40).prop_map(|t| t.concat())
}

fn reply(content: String, refusal: Option<String>) -> Reply {
    Reply {
        content,
        finish_reason: Some("stop".into()),
        refusal,
    }
}

fn envelope(content: &Value) -> String {
    serde_json::json!({"choices": [{"message": {"role": "assistant", "content": content}, "finish_reason": "stop"}]})
        .to_string()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn arbitrary_bodies_and_answers_never_panic(body in any::<String>(), refusal in proptest::option::of(any::<String>())) {
        let _ = parse_envelope(&body);
        let _ = strip_fence(&body);
        let _ = parse_answer(&reply(body, refusal));
    }

    #[test]
    fn json_ish_answers_never_panic(text in json_ish()) {
        let _ = parse_envelope(&text);
        let _ = parse_envelope(&envelope(&Value::String(text.clone())));
        let _ = parse_answer(&reply(text, None));
    }

    #[test]
    fn json_structures_never_panic(value in json_value()) {
        let text = value.to_string();
        let _ = parse_envelope(&text);
        let _ = parse_envelope(&envelope(&value));
        if let Ok(r) = parse_envelope(&envelope(&Value::String(text.clone()))) {
            prop_assert_eq!(&r.content, &text);
            let _ = parse_answer(&r);
        }
        let _ = parse_answer(&reply(text, None));
        let _ = parse_answer(&reply(format!("```json\n{}\n```", serde_json::json!({"rules": [value]})), None));
    }

    #[test]
    fn redaction_and_escaping_never_panic(text in any::<String>(), key in any::<String>()) {
        let redactor = Redactor::new(Some(&key));
        let _ = redactor.redact(&text);
        let mut value = serde_json::json!({"a": [text.clone()], text.clone(): text.clone()});
        redactor.redact_value(&mut value);
        let shown = visible(&text, true);
        prop_assert!(!shown.chars().any(|c| c.is_control() && c != '\n'));
        let line = visible(&text, false);
        prop_assert!(!line.chars().any(char::is_control));
    }

    #[test]
    fn the_key_never_survives_redaction(
        before in any::<String>(),
        after in any::<String>(),
        key in "[A-Za-z0-9]{4,12}-[A-Za-z0-9/_]{8,24}",
        escaping in 0..5usize,
    ) {
        let echo: String = match escaping {
            0 => key.clone(),
            1 => key.replace('-', "\\u002d").replace('/', "\\/"),
            2 => key.chars().map(|c| format!("\\\\u{:04x}", u32::from(c))).collect(),
            3 => key.to_uppercase().replace('-', " "),
            _ => key.bytes().map(|b| format!("%{b:02X}")).collect(),
        };
        let text = format!("{before}{echo}{after}");
        let clean = Redactor::new(Some(&key)).redact(&text).into_owned();
        prop_assert!(!clean.contains(&key), "{:?}", clean);
        prop_assert!(!clean.contains(&echo), "{:?}", clean);
    }
}

proptest! {
    // The checks compile the answer: fewer cases.
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn judging_any_answer_never_panics(text in json_ish(), value in json_value(), sentence in any::<String>()) {
        let ctx = context();
        let _ = judge(&parse_answer(&reply(text, None)), &sentence, Scope::Offline, ctx);
        let rules = serde_json::json!({"rules": [value]}).to_string();
        let _ = judge(&parse_answer(&reply(rules, None)), "avoid the grass", Scope::Online, ctx);
        let _ = off_sentence(Some(&sentence), &sentence, &ctx.ontology);
        let _ = off_sentence(None, &sentence, &ctx.ontology);
    }
}
