//! Helpers shared by the grammar's integration tests.
#![allow(dead_code)]

use grammar::ast::{Item, ParamValue};
use grammar::{File, Parsed, Span};
use std::path::{Path, PathBuf};

/// Returns the repository root (the grammar crate's parent directory).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Returns every `.norm` file of the valid fixtures and of `rules/`, sorted, with a snapshot name.
pub fn corpus() -> Vec<(String, PathBuf)> {
    let mut files = Vec::new();
    for (prefix, dir) in [("valid", "tests/fixtures/valid"), ("rules", "rules")] {
        let Ok(entries) = std::fs::read_dir(root().join(dir)) else {
            continue;
        };
        for path in entries.filter_map(Result::ok).map(|e| e.path()) {
            if path.extension().is_some_and(|x| x == "norm") {
                let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("?").to_string();
                files.push((format!("{prefix}-{stem}"), path));
            }
        }
    }
    files.sort();
    files
}

/// Returns every span in a file's tree, item spans first.
pub fn tree_spans(file: &File) -> Vec<Span> {
    let mut out = Vec::new();
    for item in &file.items {
        out.push(item.span);
        match &item.node {
            Item::Rule(r) => {
                out.extend(r.scope.as_ref().map(|s| s.span));
                out.push(r.target.span);
                for f in &r.fields {
                    out.extend([f.span, f.node.name.span, f.node.value.span]);
                }
                out.extend(r.provenance.as_ref().map(|p| p.span));
                out.extend(r.trailing_comment.as_ref().map(|c| c.span));
            }
            Item::Param(p) => {
                out.extend([p.name.span, p.value.span]);
                if let ParamValue::Number { unit: Some(u), .. } = &p.value.node {
                    out.push(u.span);
                }
                out.extend(p.trailing_comment.as_ref().map(|c| c.span));
            }
            Item::Class(c) => {
                out.extend([c.name.span, c.kind.span]);
                out.extend(c.prompt.as_ref().map(|p| p.span));
                out.extend(c.trailing_comment.as_ref().map(|c| c.span));
            }
            Item::Comment(_) | Item::Blank => {}
        }
    }
    out
}

/// Returns every span of a parse: the tree's and the diagnostics' labels.
pub fn all_spans(parsed: &Parsed) -> Vec<Span> {
    let mut spans = tree_spans(&parsed.file);
    spans.extend(parsed.diagnostics.iter().flat_map(|d| d.labels.iter().map(|l| l.span)));
    spans
}

/// Asserts every span lies inside `src`, is ordered, and starts and ends on char boundaries.
pub fn assert_spans_valid(src: &str, parsed: &Parsed) {
    for span in all_spans(parsed) {
        assert!(span.start <= span.end, "inverted span {span:?}");
        assert!(span.end <= src.len(), "span {span:?} past the end ({})", src.len());
        assert!(src.is_char_boundary(span.start), "span {span:?} starts inside a char");
        assert!(src.is_char_boundary(span.end), "span {span:?} ends inside a char");
    }
}
