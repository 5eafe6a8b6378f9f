//! Rendering never panics and stays well-formed: out-of-range spans, labels inside
//! multi-byte characters, diagnostics without labels, and JSON that parses back.

use compiler::model::Source;
use compiler::render::{clamp_span, render, ErrorFormat};
use grammar::{Diagnostic, Severity, Span};
use proptest::prelude::*;

const FORMATS: [ErrorFormat; 3] = [ErrorFormat::Human, ErrorFormat::Plain, ErrorFormat::Json];

fn sample() -> (Source, Vec<Diagnostic>) {
    let text = "草坪: side lef\ncar: speed fast\n";
    let diags = vec![
        Diagnostic::error("E102", "invalid value `lef`", Span::new(13, 16), "expected `left`")
            .with_help("did you mean `left`?"),
        Diagnostic::warning("L301", "unknown object", Span::new(1, 2), "inside a character")
            .with_label(Span::new(400, 380), "far past the end"),
        Diagnostic {
            code: "E110",
            severity: Severity::Error,
            message: "file-level problem with `\"quotes\"` and \\ backslashes".into(),
            labels: Vec::new(),
            help: None,
        },
    ];
    (Source::new("a \"quoted\" name.norm", text), diags)
}

#[test]
fn every_json_line_parses_back_with_the_documented_keys() {
    let (source, diags) = sample();
    let out = render(&diags, &source, ErrorFormat::Json, false);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), diags.len());
    for (line, diag) in lines.iter().zip(&diags) {
        let value: serde_json::Value = serde_json::from_str(line).unwrap();
        let keys = [
            "code", "severity", "message", "file", "line", "column", "span", "labels", "help",
        ];
        for key in keys {
            assert!(value.get(key).is_some(), "missing `{key}` in {line}");
        }
        assert_eq!(value["code"], diag.code);
        assert_eq!(value["message"], diag.message.as_str());
        assert_eq!(value["file"], "a \"quoted\" name.norm");
        assert_eq!(value["labels"].as_array().unwrap().len(), diag.labels.len());
    }
}

#[test]
fn json_positions_are_clamped_and_null_without_labels() {
    let (source, diags) = sample();
    let out = render(&diags, &source, ErrorFormat::Json, false);
    let values: Vec<serde_json::Value> = out.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(values[0]["help"], "did you mean `left`?");
    assert_eq!(values[0]["column"], 10);
    // A span starting inside `草` is widened to the whole character.
    assert_eq!(values[1]["span"]["start"], 0);
    assert_eq!(values[1]["span"]["end"], 3);
    let far = &values[1]["labels"][1];
    assert_eq!(far["line"], 2);
    assert_eq!(far["column"], 16);
    assert_eq!(far["span"]["start"].as_u64(), Some(source.text.len() as u64 - 1));
    assert!(values[2]["line"].is_null() && values[2]["span"].is_null() && values[2]["help"].is_null());
}

#[test]
fn human_draws_labels_past_the_end_on_the_last_line() {
    let (source, diags) = sample();
    let out = render(&diags, &source, ErrorFormat::Human, false);
    assert!(out.contains("far past the end"), "{out}");
    assert!(out.contains("file-level problem"), "{out}");
    assert!(out.contains("[a \"quoted\" name.norm:1:10]"), "{out}");
}

#[test]
fn colour_only_when_asked() {
    let (source, diags) = sample();
    for format in FORMATS {
        assert!(!render(&diags, &source, format, false).contains('\u{1b}'));
    }
    assert!(render(&diags, &source, ErrorFormat::Human, true).contains("\u{1b}["));
    assert!(!render(&diags, &source, ErrorFormat::Plain, true).contains('\u{1b}'));
}

#[test]
fn colourless_output_is_byte_stable() {
    let (source, diags) = sample();
    for format in FORMATS {
        assert_eq!(
            render(&diags, &source, format, false),
            render(&diags, &source, format, false)
        );
    }
}

#[test]
fn empty_source_and_no_diagnostics() {
    let empty = Source::new("-", "");
    let d = Diagnostic::error("P002", "expected a rule", Span::new(0, 10), "here");
    for format in FORMATS {
        assert_eq!(render(&[], &empty, format, false), "");
        assert!(!render(std::slice::from_ref(&d), &empty, format, false).is_empty());
    }
    assert!(render(&[d], &empty, ErrorFormat::Plain, false).starts_with("-:1:1: error[P002]"));
}

fn text_strategy() -> impl Strategy<Value = String> {
    prop::collection::vec(
        prop_oneof![
            "[a-z :,\"#]",
            Just("\n".to_string()),
            Just("草".to_string()),
            Just("\r\n".to_string()),
            Just("é".to_string())
        ],
        0..40,
    )
    .prop_map(|parts| parts.concat())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn any_span_renders_in_every_format(
        text in text_strategy(),
        spans in prop::collection::vec((0usize..200, 0usize..200), 1..4),
    ) {
        let source = Source::new("p.norm", text.clone());
        let mut diag = Diagnostic::error("P001", "unexpected character", Span::new(spans[0].0, spans[0].1), "here");
        for (s, e) in spans.iter().skip(1) {
            diag = diag.with_label(Span::new(*s, *e), "and here");
        }
        for (s, e) in &spans {
            let c = clamp_span(&text, Span::new(*s, *e));
            prop_assert!(c.start <= c.end && c.end <= text.len());
            prop_assert!(text.is_char_boundary(c.start) && text.is_char_boundary(c.end));
        }
        for format in FORMATS {
            let out = render(std::slice::from_ref(&diag), &source, format, false);
            prop_assert!(out.contains("unexpected character"));
        }
        let json = render(&[diag], &source, ErrorFormat::Json, false);
        prop_assert!(serde_json::from_str::<serde_json::Value>(json.trim_end()).is_ok());
    }
}
