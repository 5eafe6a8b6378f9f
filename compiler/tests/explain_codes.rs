//! `normc explain CODE` and `normc explain --list` over every documented code.

use compiler::codes;
use compiler::explain::{explain_code, list_codes, suggest_code};

#[test]
fn every_code_renders_with_its_sections_and_no_fences() {
    for code in codes::all() {
        let page = explain_code(code).unwrap();
        let title = codes::title(code).unwrap();
        assert!(page.starts_with(&format!("{code}: {title}\n")), "{code}: {page}");
        for section in ["What it means\n───", "Why\n───", "Example\n───"] {
            assert!(page.contains(section), "{code}: missing `{section}` in\n{page}");
        }
        assert!(!page.contains("```"), "{code}: a code fence was left in\n{page}");
        assert!(
            !page.lines().any(|l| l.starts_with('#')),
            "{code}: a heading was left in markdown"
        );
    }
}

#[test]
fn code_blocks_are_indented_and_kept() {
    let mut lines_seen = 0;
    for code in codes::all() {
        let raw = codes::page(code).unwrap();
        let page = explain_code(code).unwrap();
        let mut in_block = false;
        for line in raw.lines() {
            if line.trim_start().starts_with("```") {
                in_block = !in_block;
            } else if in_block {
                lines_seen += 1;
                assert!(
                    page.contains(&format!("    {line}\n")),
                    "{code}: `{line}` not indented in\n{page}"
                );
            }
        }
    }
    assert!(lines_seen > 0, "no page has an example block");
}

#[test]
fn lookup_is_case_insensitive() {
    let code = codes::all().next().unwrap();
    assert_eq!(explain_code(&code.to_ascii_lowercase()), explain_code(code));
    assert_eq!(explain_code(&format!(" {code} ")), explain_code(code));
}

#[test]
fn unknown_code_has_no_page_but_a_suggestion() {
    assert_eq!(explain_code("Z999"), None);
    assert_eq!(explain_code(""), None);
    let code = codes::all().next().unwrap();
    // Drop the last digit: one edit away from the real code.
    let typo = &code[..code.len() - 1];
    let suggestion = suggest_code(typo).unwrap();
    assert_eq!(vocab::suggest::distance(typo, suggestion), 1);
    assert_eq!(suggest_code(&code.to_ascii_lowercase()), Some(code));
    assert_eq!(suggest_code("not a code at all"), None);
}

#[test]
fn list_names_every_code_once_with_its_title() {
    let list = list_codes();
    for code in codes::all() {
        let line = format!("  {code}  {}\n", codes::title(code).unwrap());
        assert_eq!(list.matches(&line).count(), 1, "{code} in\n{list}");
    }
    let first = codes::all().next().unwrap();
    assert!(
        list.starts_with(&first[..1]),
        "families are headed by their letter:\n{list}"
    );
}
