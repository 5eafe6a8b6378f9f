//! Compiles every `tests/fixtures/invalid/*.norm` file and checks its diagnostics
//! against the inline `#   ^^^ CODE` annotations (see `tests/fixtures/README.md`),
//! then snapshots the full diagnostics.

use compiler::compile::compile;
use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use grammar::Diagnostic;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// One expected diagnostic: code, 1-based line and column, length in characters.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Expected {
    line: u32,
    col: u32,
    len: usize,
    code: String,
}

fn fixtures() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/invalid");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "norm"))
        .collect();
    files.sort();
    files
}

/// Parses an annotation line `#   ^^^ CODE` into (column, length, code).
fn annotation(line: &str) -> Option<(u32, usize, String)> {
    let rest = line.strip_prefix('#')?;
    let trimmed = rest.trim_start_matches(' ');
    if !trimmed.starts_with('^') {
        return None;
    }
    let offset = 1 + rest.chars().count() - trimmed.chars().count();
    let carets = trimmed.chars().take_while(|c| *c == '^').count();
    let code = trimmed.get(carets..)?.trim();
    Some((offset as u32 + 1, carets, code.to_string()))
}

fn expected(text: &str) -> Vec<Expected> {
    let mut out = Vec::new();
    let mut target = 0u32;
    for (i, line) in text.lines().enumerate() {
        match annotation(line) {
            Some((col, len, code)) => out.push(Expected {
                line: target,
                col,
                len,
                code,
            }),
            None => target = i as u32 + 1,
        }
    }
    out.sort();
    out
}

fn actual(d: &Diagnostic, source: &Source) -> Expected {
    let span = d.primary_span().unwrap();
    let (line, col) = source.line_col(span.start);
    Expected {
        line,
        col,
        len: source.slice(span).chars().count(),
        code: d.code.to_string(),
    }
}

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
}

#[derive(Serialize)]
struct Rendered {
    code: &'static str,
    severity: String,
    message: String,
    at: String,
    labels: Vec<String>,
    help: Option<String>,
}

fn at(source: &Source, span: grammar::Span) -> String {
    let (l1, c1) = source.line_col(span.start);
    let (l2, c2) = source.line_col(span.end);
    format!("{l1}:{c1}-{l2}:{c2}")
}

fn render(d: &Diagnostic, source: &Source) -> Rendered {
    Rendered {
        code: d.code,
        severity: format!("{:?}", d.severity).to_lowercase(),
        message: d.message.clone(),
        at: d.primary_span().map_or_else(String::new, |s| at(source, s)),
        labels: d
            .labels
            .iter()
            .map(|l| format!("{} {}", at(source, l.span), l.message))
            .collect(),
        help: d.help.clone(),
    }
}

#[test]
fn invalid_fixtures_match_their_annotations() {
    let files = fixtures();
    assert!(files.len() >= 8, "fixtures missing");
    let mut failures = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let source = Source::new(path.file_name().unwrap().to_string_lossy(), text.clone());
        let compilation = compile(&source, &context());
        let mut got: Vec<Expected> = compilation.diagnostics.iter().map(|d| actual(d, &source)).collect();
        got.sort();
        let want = expected(&text);
        if got != want {
            failures.push(format!("{}:\n  expected {want:?}\n  got      {got:?}", source.name));
        }
        assert!(compilation.program.is_none() || !compilation.has_errors());
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn invalid_fixture_diagnostics_snapshot() {
    for path in fixtures() {
        let text = std::fs::read_to_string(&path).unwrap();
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        let source = Source::new(format!("{name}.norm"), text);
        let compilation = compile(&source, &context());
        let rendered: Vec<Rendered> = compilation.diagnostics.iter().map(|d| render(d, &source)).collect();
        insta::assert_yaml_snapshot!(name, rendered);
    }
}

#[test]
fn every_emitted_code_is_covered_and_documented() {
    let mut seen = std::collections::BTreeSet::new();
    for path in fixtures() {
        let text = std::fs::read_to_string(&path).unwrap();
        seen.extend(expected(&text).into_iter().map(|e| e.code));
    }
    // E104 cannot be written by hand (the parser rejects a rule without fields); unit tests cover it.
    for code in [
        "E101", "E102", "E103", "E105", "E110", "E111", "E112", "E113", "E114", "E115", "E120", "S201",
    ] {
        assert!(seen.contains(code), "no fixture covers {code}");
    }
    // L309 is about the whole file (a file with no rules has no column to mark); the
    // lint's own test covers it.
    for lint in compiler::lints::all().iter().filter(|l| l.code != "L309") {
        assert!(seen.contains(lint.code), "no fixture covers {}", lint.code);
    }
    for code in seen.iter().filter(|c| !c.starts_with('P')) {
        assert!(compiler::codes::page(code).is_some(), "{code} has no explain page");
    }
}

#[test]
fn annotations_parse() {
    assert_eq!(annotation("#     ^^^ E101"), Some((7, 3, "E101".into())));
    assert_eq!(annotation("# a comment"), None);
    assert_eq!(annotation("car: side left"), None);
}
