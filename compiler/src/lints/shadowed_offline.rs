//! L304 shadowed-offline: an offline field is overridden by an online rule with another value.
//!
//! What it does: for every (target, field) that an online rule sets, reports each
//! offline rule that sets it to a different value.
//! Why: online rules override offline ones on the same object and field, so the
//! offline value is inactive in the compiled program while the online rule holds;
//! the warning makes that visible where the offline rule is written.
//! Example: `road: side right` then `online road: side left` -> "offline `side
//! right` for `road` is overridden by an online rule".

use super::{target_name, Lint, LintInput};
use grammar::Diagnostic;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L304",
    name: "shadowed-offline",
    summary: "an offline field is inactive because an online rule overrides it",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let rules = &input.checked.rules;
    let mut out = Vec::new();
    for o in &input.checked.overrides {
        let Some((online, online_span)) = rules.get(o.online).and_then(|r| r.field(o.field)) else {
            continue;
        };
        for (value, span) in o.offline.iter().filter_map(|i| rules.get(*i)?.field(o.field)) {
            if value == online {
                continue;
            }
            let message = format!(
                "offline `{} {}` for {} is overridden by an online rule",
                o.field.word(),
                value.word(),
                target_name(o.class.as_deref())
            );
            let diag = Diagnostic::warning("L304", message, span, "inactive while the online rule holds")
                .with_label(
                    online_span,
                    format!("overridden by `{} {}`", o.field.word(), online.word()),
                )
                .with_help("`normc explain` shows what overrides what; drop one rule if this is not intended");
            out.push(diag);
        }
    }
    out
}
