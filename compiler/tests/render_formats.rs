//! Snapshot tests of the three diagnostic formats over a handful of typical diagnostics.

use compiler::model::Source;
use compiler::render::{render, summary, ErrorFormat};
use grammar::{Diagnostic, Severity, Span};

/// Returns the span of the `nth` (0-based) occurrence of `needle` in `text`.
fn find(text: &str, needle: &str, nth: usize) -> Span {
    let start = text.match_indices(needle).nth(nth).map(|(i, _)| i).unwrap();
    Span::new(start, start + needle.len())
}

struct Case {
    source: Source,
    diags: Vec<Diagnostic>,
}

fn eof_case() -> Case {
    let text = "param alpha = 3.0\ncar: side\n";
    let eof = Span::new(text.len(), text.len());
    let diag = Diagnostic::error(
        "P003",
        "expected a field value, found end of file",
        eof,
        "expected a value here",
    )
    .with_help("a field is a name and a value, e.g. `side left`");
    Case {
        source: Source::new("eof.norm", text),
        diags: vec![diag],
    }
}

fn eof_no_newline_case() -> Case {
    let text = "online car: side left from \"pass";
    let past = Span::new(text.len() + 3, text.len() + 9);
    let diag = Diagnostic::error(
        "P004",
        "unterminated string",
        find(text, "\"pass", 0),
        "string starts here",
    )
    .with_label(past, "file ends before the closing `\"`");
    Case {
        source: Source::new("eof2.norm", text),
        diags: vec![diag],
    }
}

fn conflict_case() -> Case {
    let text = "car: side left\ngrass: traversable no\ncar: side right, speed slow\n";
    let diag = Diagnostic::error(
        "E104",
        "conflicting `side` for `car` in the offline scope",
        find(text, "side right", 0),
        "`side right` here",
    )
    .with_label(find(text, "side left", 0), "but `side left` here")
    .with_help("keep one of the two rules, or make one of them `online` to override the other");
    let unknown =
        Diagnostic::warning("L301", "unknown object `gras`", Span::new(0, 0), "").with_help("did you mean `grass`?");
    Case {
        source: Source::new("conflict.norm", text),
        diags: vec![diag, unknown],
    }
}

fn unicode_case() -> Case {
    let text = "# 校园规则\n草坪: side lef, speed fást\nmanhole cover: side middle\n";
    let side = Diagnostic::error(
        "E102",
        "invalid value `lef` for field `side`",
        find(text, "lef", 0),
        "expected `left`, `right` or `middle`",
    )
    .with_help("did you mean `left`?");
    let speed = Diagnostic::error(
        "E102",
        "invalid value `fást` for field `speed`",
        find(text, "fást", 0),
        "expected `slow`, `normal` or `fast`",
    )
    .with_help("did you mean `fast`?\nspeeds are set with `param speed.fast = 1.5 m/s`");
    let note = Diagnostic::new(
        "L305",
        Severity::Note,
        "`manhole cover` is a region",
        find(text, "manhole cover", 0),
        "a region",
    );
    Case {
        source: Source::new("校园.norm", text),
        diags: vec![side, speed, note],
    }
}

fn all_cases() -> Vec<(&'static str, Case)> {
    vec![
        ("eof", eof_case()),
        ("eof_no_newline", eof_no_newline_case()),
        ("conflict", conflict_case()),
        ("unicode", unicode_case()),
    ]
}

fn rendered(case: &Case, format: ErrorFormat) -> String {
    let mut out = render(&case.diags, &case.source, format, false);
    if let Some(line) = summary(&case.diags) {
        out.push_str(&line);
        out.push('\n');
    }
    out
}

#[test]
fn human_snapshots() {
    for (name, case) in all_cases() {
        insta::assert_snapshot!(format!("human_{name}"), rendered(&case, ErrorFormat::Human));
    }
}

#[test]
fn plain_snapshots() {
    for (name, case) in all_cases() {
        insta::assert_snapshot!(format!("plain_{name}"), rendered(&case, ErrorFormat::Plain));
    }
}

#[test]
fn json_snapshots() {
    for (name, case) in all_cases() {
        insta::assert_snapshot!(
            format!("json_{name}"),
            render(&case.diags, &case.source, ErrorFormat::Json, false)
        );
    }
}
