//! Property tests: no input makes the parser or the formatter panic, and spans stay valid.

mod common;

use grammar::format::{format_source, same_tree};
use grammar::parse;
use proptest::prelude::*;

/// Tokens that are valid somewhere in the language, plus junk and edge cases.
const SOUP: &[&str] = &[
    "car",
    "manhole",
    "cover",
    "robot",
    "online",
    "offline",
    "param",
    "from",
    "side",
    "left",
    "speed",
    "slow",
    "traversable",
    "yes",
    "alpha",
    "speed.slow",
    "mode",
    "paper",
    ":",
    ",",
    "=",
    ".",
    "/",
    " ",
    "  ",
    "\t",
    "\n",
    "\r\n",
    "\r",
    "#",
    "# comment",
    "\"sentence\"",
    "\"esc \\\" \\\\ \\n \\t\"",
    "\"bad \\q\"",
    "\"open",
    "\\",
    "1",
    "3.0",
    "-0.5",
    "150",
    "1.2.3",
    "3.",
    ".5",
    "1e5",
    "m",
    "cm",
    "m/s",
    "km/h",
    "cm/s",
    "meters",
    "草坪",
    "汽车",
    "：",
    "，",
    ";",
    "；",
    "é",
    "e\u{301}",
    "\u{feff}",
    "\u{0}",
    "\u{200d}",
    "🚗",
    "-",
    "_",
    "'",
    "@",
    "\"",
];

/// Returns a strategy of token soups: sequences of soup tokens.
fn soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(SOUP), 0..40).prop_map(|parts| parts.concat())
}

/// Returns a strategy of soups built from whole lines that are mostly well formed.
fn lines() -> impl Strategy<Value = String> {
    let line = prop_oneof![
        Just("car: side left".to_string()),
        Just("online manhole cover: side left, speed slow from \"x\"  # c".to_string()),
        Just("param margin = 1.0 m".to_string()),
        Just("param mode = paper # c".to_string()),
        Just("# comment".to_string()),
        Just(String::new()),
        soup(),
    ];
    prop::collection::vec(line, 0..12).prop_map(|ls| ls.join("\n"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let src = String::from_utf8_lossy(&bytes);
        let parsed = parse(&src);
        common::assert_spans_valid(&src, &parsed);
        let _ = format_source(&src);
    }

    #[test]
    fn random_strings_never_panic(src in any::<String>()) {
        let parsed = parse(&src);
        common::assert_spans_valid(&src, &parsed);
        let _ = format_source(&src);
    }

    #[test]
    fn token_soups_never_panic(src in soup()) {
        let parsed = parse(&src);
        common::assert_spans_valid(&src, &parsed);
    }

    #[test]
    fn formatting_any_well_formed_soup_is_idempotent(src in lines()) {
        let parsed = parse(&src);
        common::assert_spans_valid(&src, &parsed);
        if let Ok(once) = format_source(&src) {
            prop_assert!(same_tree(&parsed.file, &parse(&once).file));
            prop_assert_eq!(format_source(&once), Ok(once.clone()));
        } else {
            prop_assert!(parsed.has_errors());
        }
    }

    #[test]
    fn a_bad_line_never_hides_a_good_one(src in lines(), good in 0usize..3) {
        let good_line = ["car: side left", "param alpha = 3.0", "# note"][good];
        let text = format!("{src}\n{good_line}\n");
        let parsed = parse(&text);
        let last = parsed.file.items.last().map(|i| &text[i.span.start..i.span.end]);
        prop_assert_eq!(last, Some(good_line));
    }
}
