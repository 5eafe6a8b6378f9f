//! Error recovery: bad lines become diagnostics, the other lines still parse.

mod common;

use grammar::ast::{Item, ParamValue, Scope, Target};
use grammar::parse;

#[test]
fn three_bad_lines_give_three_diagnostics_and_keep_the_good_lines() {
    let src = "param alpha = 3.0\ncar side left\ngrass: traversable no\nparam margin 1 m\nonline curtain: traversable yes\nroad: side right speed slow\nrobot: speed normal\n";
    let parsed = parse(src);
    let codes: Vec<_> = parsed.diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["P002", "P010", "P006"]);
    let lines: Vec<usize> = parsed
        .diagnostics
        .iter()
        .map(|d| src[..d.primary_span().unwrap().start].matches('\n').count() + 1)
        .collect();
    assert_eq!(lines, [2, 4, 6]);
    let targets: Vec<_> = parsed
        .file
        .rules()
        .map(|(r, _)| r.target.node.as_str().to_string())
        .collect();
    assert_eq!(targets, ["grass", "curtain", "robot"]);
    assert_eq!(parsed.file.params().count(), 1);
    common::assert_spans_valid(src, &parsed);
}

#[test]
fn unambiguous_mistakes_keep_their_item() {
    let src = "car: side = left;\nwall: side: right\npole: side left from \"a \\q\"\n";
    let parsed = parse(src);
    let codes: Vec<_> = parsed.diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["P001", "P005", "P005", "P008"]);
    assert_eq!(parsed.file.rules().count(), 3);
    let pole = parsed.file.rules().nth(2).unwrap().0;
    assert_eq!(pole.provenance.as_ref().unwrap().node, "a q");
}

#[test]
fn every_line_is_independent() {
    let src = "\"unterminated\n: x\ncar: side left\n";
    let parsed = parse(src);
    assert_eq!(parsed.diagnostics.len(), 2);
    assert_eq!(parsed.file.rules().count(), 1);
}

#[test]
fn parses_scope_target_fields_and_provenance() {
    let parsed = parse("online manhole   cover: side left, speed slow from \"avoid \\\"it\\\"\"  # c\n");
    assert!(parsed.diagnostics.is_empty());
    let (rule, span) = parsed.file.rules().next().unwrap();
    assert_eq!(rule.scope.as_ref().map(|s| s.node), Some(Scope::Online));
    assert_eq!(rule.target.node, Target::Object("manhole cover".into()));
    assert_eq!(rule.fields.len(), 2);
    assert_eq!(rule.provenance.as_ref().unwrap().node, "avoid \"it\"");
    assert_eq!(rule.trailing_comment.as_ref().unwrap().node, " c");
    assert_eq!(span.start, 0);
}

#[test]
fn robot_alone_is_the_robot_and_robot_with_more_words_is_an_object() {
    let parsed = parse("robot: speed slow\nrobot arm: side left\n");
    let targets: Vec<_> = parsed.file.rules().map(|(r, _)| r.target.node.clone()).collect();
    assert_eq!(targets, [Target::Robot, Target::Object("robot arm".into())]);
}

#[test]
fn numbers_keep_their_text_sign_and_unit() {
    let parsed = parse("param margin = -0.5 m\nparam alpha = -1\nparam max_speed = 5.4 km/h\nparam mode = default\n");
    assert!(parsed.diagnostics.is_empty());
    let values: Vec<_> = parsed.file.params().map(|(p, _)| p.value.node.clone()).collect();
    match &values[..] {
        [ParamValue::Number {
            value: a,
            text: ta,
            unit: Some(ua),
        }, ParamValue::Number {
            value: b, unit: None, ..
        }, c, ParamValue::Word(w)] => {
            assert_eq!((*a, ta.as_str(), ua.node.as_str()), (-0.5, "-0.5", "m"));
            assert_eq!(*b, -1.0);
            assert!(c.unit().is_some_and(|u| (u.to_si(5.4) - 1.5).abs() < 1e-12));
            assert_eq!(w, "default");
        }
        other => panic!("unexpected values {other:?}"),
    }
}

#[test]
fn non_ascii_words_with_accents_and_marks() {
    let parsed = parse("café: speed slow\ncafe\u{301}: speed slow\n草坪: traversable no\n");
    assert!(parsed.diagnostics.is_empty(), "{:?}", parsed.diagnostics);
    assert_eq!(parsed.file.rules().count(), 3);
}

#[test]
fn blank_lines_merge_into_one_item() {
    let parsed = parse("a: b c\n\n \n\t\nd: e f\n");
    let kinds: Vec<_> = parsed
        .file
        .items
        .iter()
        .map(|i| matches!(i.node, Item::Blank))
        .collect();
    assert_eq!(kinds, [false, true, false]);
}
