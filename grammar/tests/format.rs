//! The formatter over every fixture: canonical output, idempotence and tree equality.

mod common;

use grammar::format::{format_file, format_source, same_tree};
use grammar::parse;

#[test]
fn formatting_keeps_the_tree_and_is_idempotent() {
    for (name, path) in common::corpus() {
        let src = std::fs::read_to_string(&path).unwrap();
        let once = format_source(&src).unwrap_or_else(|e| panic!("{name}: {e:#?}"));
        let twice = format_source(&once).unwrap();
        assert_eq!(once, twice, "{name}: formatting is not idempotent");
        assert!(same_tree(&parse(&src).file, &parse(&once).file), "{name}: tree changed");
        assert_eq!(format_file(&parse(&src).file), once, "{name}");
    }
}

#[test]
fn formatted_snapshots() {
    for (name, path) in common::corpus().into_iter().filter(|(n, _)| n.starts_with("valid-")) {
        let src = std::fs::read_to_string(&path).unwrap();
        insta::assert_snapshot!(name, format_source(&src).unwrap());
    }
}

#[test]
fn example_rule_files_are_already_canonical() {
    for (name, path) in common::corpus().into_iter().filter(|(n, _)| n.starts_with("rules-")) {
        let src = std::fs::read_to_string(&path).unwrap();
        assert_eq!(format_source(&src).unwrap(), src, "{name} is not in canonical form");
    }
}

#[test]
fn canonical_form_rules() {
    let cases = [
        ("car:side left", "car: side left\n"),
        ("car: side left ,speed   slow", "car: side left, speed slow\n"),
        ("online  car : side left", "online car: side left\n"),
        ("offline car: side left", "offline car: side left\n"),
        ("car: side left from\"x\"", "car: side left from \"x\"\n"),
        ("car: side left # c", "car: side left  # c\n"),
        ("car: side left#c", "car: side left  #c\n"),
        ("   #  indented  ", "#  indented\n"),
        ("param  alpha=3.0", "param alpha = 3.0\n"),
        ("param margin = 1.0m", "param margin = 1.0 m\n"),
        ("param max_speed = 1.5 m / s", "param max_speed = 1.5 m/s\n"),
        ("param tau = 0150", "param tau = 0150\n"),
        ("a: b c\n\n\n\nd: e f\n\n", "a: b c\n\nd: e f\n"),
        ("\u{feff}car: side left\r\n", "car: side left\n"),
        (
            "car: side left from \"tab\there\"",
            "car: side left from \"tab\\there\"\n",
        ),
    ];
    for (src, want) in cases {
        assert_eq!(format_source(src).unwrap(), want, "{src:?}");
    }
}

#[test]
fn refuses_to_format_files_with_errors() {
    let diags = format_source("car: side left\ncar side left\n").unwrap_err();
    assert_eq!(diags.iter().map(|d| d.code).collect::<Vec<_>>(), ["P002"]);
}
