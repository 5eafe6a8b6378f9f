//! L303 duplicate-rule: the same field is given the same value twice for one target in one scope.
//!
//! What it does: reports a field whose target (after synonyms resolve), scope and
//! value repeat an earlier rule.
//! Why: the second rule changes nothing; when one copy is later edited the two
//! become a conflict (E120), so it is better removed now.
//! Example: `car: side left` then `vehicle: side left` -> "duplicate rule: `side
//! left` for `car` is already given in the offline scope".

use super::{target_name, Lint, LintInput};
use crate::check::conflicts::{first_values, scope_name};
use grammar::Diagnostic;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L303",
    name: "duplicate-rule",
    summary: "the same field and value is given twice for one object in one scope",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for u in first_values(&input.checked.rules) {
        let Some((first, first_span)) = u.earlier.filter(|(v, _)| *v == u.value) else {
            continue;
        };
        let (rule, span) = (u.rule, u.span);
        let field = format!("{} {}", first.field().word(), first.word());
        let message = format!(
            "duplicate rule: `{field}` for {} is already given in the {} scope",
            target_name(rule.class()),
            scope_name(rule.scope)
        );
        let diag = Diagnostic::warning("L303", message, span, "given again here")
            .with_label(first_span, "first given here")
            .with_help("remove one of them");
        out.push(diag);
    }
    out
}
