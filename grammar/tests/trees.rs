//! Parse-tree snapshots of every valid fixture and every example rule file.

mod common;

use grammar::parse;

#[test]
fn corpus_is_not_empty() {
    let files = common::corpus();
    assert!(files.iter().filter(|(n, _)| n.starts_with("valid-")).count() >= 10);
    assert!(files.iter().any(|(n, _)| n == "rules-campus"));
}

#[test]
fn every_valid_file_parses_without_diagnostics() {
    for (name, path) in common::corpus() {
        let src = std::fs::read_to_string(&path).unwrap();
        let parsed = parse(&src);
        assert!(parsed.diagnostics.is_empty(), "{name}: {:#?}", parsed.diagnostics);
        common::assert_spans_valid(&src, &parsed);
    }
}

#[test]
fn parse_tree_snapshots() {
    for (name, path) in common::corpus() {
        let src = std::fs::read_to_string(&path).unwrap();
        let parsed = parse(&src);
        insta::assert_yaml_snapshot!(name, parsed.file);
    }
}

#[test]
fn spans_cover_exactly_what_was_written() {
    for (name, path) in common::corpus() {
        let src = std::fs::read_to_string(&path).unwrap();
        let parsed = parse(&src);
        for (rule, span) in parsed.file.rules() {
            let text = &src[span.start..span.end];
            assert!(
                !text.starts_with(char::is_whitespace) && !text.ends_with(char::is_whitespace),
                "{name}: {text:?}"
            );
            assert_eq!(
                &src[rule.target.span.start..rule.target.span.end]
                    .split_whitespace()
                    .collect::<Vec<_>>()
                    .join(" "),
                rule.target.node.as_str()
            );
            for f in &rule.fields {
                assert_eq!(&src[f.node.name.span.start..f.node.name.span.end], f.node.name.node);
                assert_eq!(&src[f.node.value.span.start..f.node.value.span.end], f.node.value.node);
            }
            if let Some(p) = &rule.provenance {
                let lit = &src[p.span.start..p.span.end];
                assert!(lit.starts_with('"') && lit.ends_with('"'), "{name}: {lit:?}");
            }
        }
        for (param, _) in parsed.file.params() {
            assert_eq!(&src[param.name.span.start..param.name.span.end], param.name.node);
        }
    }
}
