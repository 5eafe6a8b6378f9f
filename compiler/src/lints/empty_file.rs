//! L309 empty-file: the rule file has no rules.
//!
//! What it does: reports a file (empty, blank, or only comments and parameters) with no
//! rule about an object or the robot.
//! Why: its program changes nothing, so a robot running it follows no norm at all; an
//! empty file is more often a wrong path or a failed download than an intent.
//! Example: a 0-byte `rules.norm` -> "the rule file has no rules".

use super::{Lint, LintInput};
use grammar::{Diagnostic, Span};

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L309",
    name: "empty-file",
    summary: "the rule file has no rules, so its program changes nothing",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    // A line that failed to parse is a rule written wrongly, which its own error reports.
    let written = grammar::parser::lines(&input.source.text).any(|(line, _)| {
        let t = line.trim();
        !t.is_empty() && !t.starts_with('#') && !t.starts_with("param")
    });
    if !input.checked.rules.is_empty() || written {
        return Vec::new();
    }
    let diag = Diagnostic::warning(
        "L309",
        "the rule file has no rules",
        Span::new(0, 0),
        "no rule about an object or the robot",
    );
    vec![diag.with_help("its program changes nothing: every layer is geometry alone; check the file's path")]
}
