//! `normc explain CODE` and `normc explain --list`: the code pages, for a terminal.

use crate::codes;
use std::fmt::Write as _;

/// Returns the page of a code (case-insensitive) rendered for a terminal, or `None` for an unknown code.
pub fn explain_code(code: &str) -> Option<String> {
    codes::page(code).map(render_page)
}

/// Returns every documented code with its title, grouped by family, one code a line.
pub fn list_codes() -> String {
    let mut out = String::new();
    let mut family = None;
    for code in codes::all() {
        let letter = code.chars().next();
        if letter != family {
            family = letter;
            if !out.is_empty() {
                out.push('\n');
            }
            let _ = writeln!(out, "{}", family_name(letter));
        }
        let _ = writeln!(out, "  {code}  {}", codes::title(code).unwrap_or(""));
    }
    out
}

/// Returns the documented code closest to an unknown one, for a did-you-mean.
pub fn suggest_code(code: &str) -> Option<&'static str> {
    let wanted = code.trim().to_ascii_uppercase();
    codes::all()
        .find(|c| *c == wanted)
        .or_else(|| vocab::suggest::closest(&wanted, codes::all()))
}

/// Returns the heading of a code family.
fn family_name(letter: Option<char>) -> &'static str {
    match letter {
        Some('P') => "P: parse errors",
        Some('E') => "E: check errors",
        Some('S') => "S: safety errors",
        Some('L') => "L: lints (warnings by default)",
        Some('T') => "T: natural-language front end",
        Some('M') => "M: language-model back end",
        _ => "other codes",
    }
}

/// Renders a markdown page as terminal text: underlined headings, indented code blocks.
fn render_page(page: &str) -> String {
    let mut out = String::new();
    let mut in_code = false;
    for line in page.lines() {
        if line.trim_start().starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if in_code {
            let _ = writeln!(out, "    {line}");
        } else if let Some(title) = line.strip_prefix("# ") {
            heading(&mut out, title, '═');
        } else if let Some(title) = line.strip_prefix("## ") {
            if !out.is_empty() && !out.ends_with("\n\n") {
                out.push('\n');
            }
            heading(&mut out, title, '─');
        } else {
            let _ = writeln!(out, "{line}");
        }
    }
    out
}

fn heading(out: &mut String, title: &str, rule: char) {
    let width = title.chars().count();
    let _ = writeln!(out, "{title}\n{}", rule.to_string().repeat(width));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pages_render_headings_and_code_blocks() {
        let page = "# X001: a title\n\n## Why\ntext `x`\n```norm\ncar: side left\n```\n";
        assert_eq!(
            render_page(page),
            "X001: a title\n═════════════\n\nWhy\n───\ntext `x`\n    car: side left\n"
        );
    }
}
