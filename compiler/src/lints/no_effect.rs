//! L302 no-effect: a rule field or parameter that changes nothing in the compiled program.
//!
//! What it does: reports two cases, both exact (removing the item leaves the lowered
//! layers unchanged):
//! - an online field that restates the value the offline rules already give the same
//!   target and field (the online rule overrides with the same value);
//! - `param alpha` or `param margin` in a file where no rule has a `side`: both are
//!   read only by the directional layer.
//!
//! Why: a rule that does nothing suggests a mistake (a wrong value or a missing
//! rule), and it hides the rules that matter.
//! Example: `road: side right` then `online road: side right` -> "online `side
//! right` for `road` has no effect: the offline rules already say so".

use super::{target_name, Lint, LintInput};
use crate::model::Field;
use grammar::Diagnostic;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L302",
    name: "no-effect",
    summary: "a rule field or parameter changes nothing in the compiled program",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let mut out = restated_online(input);
    out.extend(unused_directional_params(input));
    out
}

fn restated_online(input: &LintInput) -> Vec<Diagnostic> {
    let rules = &input.checked.rules;
    let mut out = Vec::new();
    for o in &input.checked.overrides {
        let Some((online, span)) = rules.get(o.online).and_then(|r| r.field(o.field)) else {
            continue;
        };
        let Some((offline, offline_span)) = o.offline.first().and_then(|i| rules.get(*i)?.field(o.field)) else {
            continue;
        };
        if offline != online {
            continue;
        }
        let field = format!("{} {}", o.field.word(), online.word());
        let message = format!(
            "online `{field}` for {} has no effect: the offline rules already say so",
            target_name(o.class.as_deref())
        );
        let diag = Diagnostic::warning("L302", message, span, "restates the offline value")
            .with_label(offline_span, "already given offline here")
            .with_help("remove the online field, or give it the value the situation needs");
        out.push(diag);
    }
    out
}

fn unused_directional_params(input: &LintInput) -> Vec<Diagnostic> {
    let checked = input.checked;
    // Any field written as `side`, well-typed or not: an ill-typed one is already an error.
    let side = Field::Side.word();
    if input
        .file
        .rules()
        .any(|(r, _)| r.fields.iter().any(|f| f.node.name.node == side))
    {
        return Vec::new();
    }
    checked
        .settings
        .iter()
        .filter(|s| s.name == "alpha" || s.name == "margin")
        .map(|s| {
            Diagnostic::warning(
                "L302",
                format!("`param {}` has no effect: no rule has a `side`", s.name),
                s.value_span,
                "read only by the directional layer",
            )
            .with_help("remove the parameter, or add the `side` rule it was meant for")
        })
        .collect()
}
