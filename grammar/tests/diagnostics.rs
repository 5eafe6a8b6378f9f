//! Snapshots of the diagnostics for every kind of parse mistake, one line at a time.

use grammar::{parse, Diagnostic};

/// Renders diagnostics as plain text: code, message, each label with the text it covers, help.
fn render(src: &str, diags: &[Diagnostic]) -> String {
    let mut out = String::new();
    for d in diags {
        out.push_str(&format!("{} {}\n", d.code, d.message));
        for l in &d.labels {
            let text = src.get(l.span.start..l.span.end).unwrap_or("<bad span>");
            out.push_str(&format!(
                "  [{}..{}] `{}`: {}\n",
                l.span.start, l.span.end, text, l.message
            ));
        }
        if let Some(h) = &d.help {
            out.push_str(&format!("  help: {h}\n"));
        }
    }
    out
}

const CASES: &[(&str, &str)] = &[
    ("semicolon", "car: side left;"),
    ("fullwidth_colon", "汽车：side left"),
    ("stray_character", "car: side @left"),
    ("missing_colon", "car side left"),
    ("missing_colon_multiword", "manhole cover side left, speed slow"),
    ("equals_instead_of_colon", "car = side left"),
    ("empty_field_list", "car:"),
    ("empty_field_list_with_provenance", "car: from \"x\""),
    ("trailing_comma", "car: side left,"),
    ("missing_value", "car: side"),
    ("missing_value_before_comma", "car: speed, side left"),
    ("number_value", "car: speed 0.3"),
    ("field_with_equals", "car: side = left"),
    ("field_with_colon", "car: traversable: no"),
    ("missing_comma", "car: side left speed slow"),
    ("unterminated_string", "car: side left from \"pass the car"),
    ("unknown_escape", "car: side left from \"a \\q b\""),
    ("from_without_string", "car: side left from"),
    ("from_with_word", "car: side left from pass"),
    ("string_without_from", "car: side left \"pass the car\""),
    ("after_provenance", "car: side left from \"x\" speed slow"),
    ("param_without_equals", "param alpha 3.0"),
    ("param_with_colon", "param alpha: 3.0"),
    ("param_missing_value", "param alpha ="),
    ("param_missing_name", "param = 3"),
    ("param_trailing_dot", "param speed. = 1"),
    ("bad_number", "param alpha = 1.2.3"),
    ("bad_number_trailing_point", "param alpha = 3."),
    ("bad_number_leading_point", "param margin = .5 m"),
    ("bad_number_exponent", "param alpha = 1e3"),
    ("huge_number", "param alpha = 1000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"),
    ("unit_without_number", "param margin = m"),
    ("speed_unit_without_number", "param max_speed = km/h"),
    ("unknown_unit", "param margin = 1.0 meters"),
    ("unknown_unit_close", "param speed.slow = 0.3 m/h"),
    ("after_param_value", "param margin = 1.0 m m"),
    ("missing_target", ": side left"),
    ("scope_without_target", "online: side left"),
    ("two_scopes", "online offline car: side left"),
    ("number_target", "2car: side left"),
    ("negative_with_space", "param alpha = - 1"),
];

#[test]
fn every_mistake_has_a_precise_diagnostic() {
    for (name, line) in CASES {
        let parsed = parse(line);
        assert!(!parsed.diagnostics.is_empty(), "{name}: no diagnostic for {line:?}");
        let text = format!("{line}\n---\n{}", render(line, &parsed.diagnostics));
        insta::assert_snapshot!(*name, text);
    }
}

#[test]
fn every_parse_code_has_an_explain_page() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut codes = Vec::new();
    for file in ["src/parser.rs", "src/lexer.rs", "src/format.rs"] {
        let src = std::fs::read_to_string(root.join(file)).unwrap();
        for (i, _) in src.match_indices("\"P0") {
            codes.push(src[i + 1..i + 5].to_string());
        }
    }
    codes.sort();
    codes.dedup();
    assert!(codes.len() >= 15, "{codes:?}");
    for code in codes {
        let page = root.join("../compiler/docs/codes").join(format!("{code}.md"));
        let text = std::fs::read_to_string(&page).unwrap_or_else(|_| panic!("no page for {code}"));
        assert!(text.starts_with(&format!("# {code}: ")), "{code}: bad first line");
    }
}
