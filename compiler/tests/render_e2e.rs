//! Diagnostics of real rule files through the whole compiler, in every format.

use compiler::compile::compile;
use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use compiler::render::{render, summary, ErrorFormat};
use std::path::Path;

fn compiled(name: &str) -> compiler::model::Compilation {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/render_inputs")
        .join(name);
    let text = std::fs::read_to_string(path).unwrap();
    let ctx = Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    };
    compile(&Source::new(name, text), &ctx)
}

fn with_summary(c: &compiler::model::Compilation, format: ErrorFormat) -> String {
    let mut out = render(&c.diagnostics, &c.source, format, false);
    out.extend(summary(&c.diagnostics).map(|s| s + "\n"));
    out
}

#[test]
fn errors_file_in_every_format() {
    let c = compiled("errors.norm");
    assert!(c.has_errors() && c.program.is_none());
    insta::assert_snapshot!("e2e_human", with_summary(&c, ErrorFormat::Human));
    insta::assert_snapshot!("e2e_plain", with_summary(&c, ErrorFormat::Plain));
    insta::assert_snapshot!("e2e_json", render(&c.diagnostics, &c.source, ErrorFormat::Json, false));
}

#[test]
fn json_lines_match_the_diagnostics() {
    let c = compiled("errors.norm");
    let out = render(&c.diagnostics, &c.source, ErrorFormat::Json, false);
    let values: Vec<serde_json::Value> = out.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(values.len(), c.diagnostics.len());
    for (value, diag) in values.iter().zip(&c.diagnostics) {
        assert_eq!(value["code"], diag.code);
        let span = diag.primary_span().unwrap();
        let (line, column) = c.source.line_col(span.start.min(c.source.text.len()));
        assert_eq!(value["line"], line);
        assert_eq!(value["column"], column);
    }
}

#[test]
fn plain_has_one_headline_per_diagnostic() {
    let c = compiled("errors.norm");
    let out = render(&c.diagnostics, &c.source, ErrorFormat::Plain, false);
    let headlines = out
        .lines()
        .filter(|l| l.contains("error[") || l.contains("warning[") || l.contains("note["))
        .count();
    assert_eq!(headlines, c.diagnostics.len());
}

#[test]
fn parse_error_at_end_of_file() {
    let c = compiled("eof.norm");
    assert!(c.has_errors());
    let mut all = String::new();
    for format in [ErrorFormat::Human, ErrorFormat::Plain, ErrorFormat::Json] {
        all.push_str(&render(&c.diagnostics, &c.source, format, false));
        all.push_str("----\n");
    }
    insta::assert_snapshot!("e2e_eof", all);
}
