//! L305 fast-near-vulnerable: `speed fast` where the robot meets vulnerable classes.
//!
//! What it does: reports `speed fast` on a class the ontology marks `vulnerable`
//! (pedestrian, child, cyclist, dog), and a robot-wide `speed fast` when the file
//! names a vulnerable class that has no speed rule of its own, so the robot-wide
//! speed is the one that applies near it.
//! Why: a fast robot next to people and animals has the least time to react where a
//! collision hurts most; the paper's rules slow down near them.
//! Example: `pedestrian: speed fast` -> "`speed fast` near `pedestrian`, a
//! vulnerable class".

use super::{Lint, LintInput};
use crate::check::overrides::effective;
use crate::model::{CheckedRule, FieldKind, FieldValue};
use grammar::Diagnostic;
use runtime::program::Speed;
use std::collections::BTreeSet;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L305",
    name: "fast-near-vulnerable",
    summary: "`speed fast` near a vulnerable class such as pedestrians or children",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let rules = &input.checked.rules;
    let vulnerable = |r: &CheckedRule| {
        r.class()
            .and_then(|c| input.ctx.ontology.class(c))
            .is_some_and(|c| c.vulnerable)
    };
    let mut out = Vec::new();
    for rule in rules.iter().filter(|r| vulnerable(r)) {
        let Some(s) = rule.speed.filter(|s| s.value == Speed::Fast) else {
            continue;
        };
        let class = rule.class().unwrap_or_default();
        out.push(
            Diagnostic::warning(
                "L305",
                format!("`speed fast` near `{class}`, a vulnerable class"),
                s.span,
                "fast here",
            )
            .with_help("slow down near people and animals: `speed slow` or `speed normal`"),
        );
    }
    out.extend(robot_fast(input, &vulnerable));
    out
}

fn robot_fast(input: &LintInput, vulnerable: &dyn Fn(&CheckedRule) -> bool) -> Vec<Diagnostic> {
    let rules = &input.checked.rules;
    let eff = effective(rules);
    let robot_fast = eff
        .get(&(None, FieldKind::Speed))
        .filter(|e| e.value == FieldValue::Speed(Speed::Fast));
    let Some(fast) = robot_fast else { return Vec::new() };
    let exposed: BTreeSet<&str> = rules
        .iter()
        .filter(|r| vulnerable(r))
        .filter_map(CheckedRule::class)
        .filter(|c| !eff.contains_key(&(Some(*c), FieldKind::Speed)))
        .collect();
    if exposed.is_empty() {
        return Vec::new();
    }
    let names: Vec<String> = exposed.iter().map(|c| format!("`{c}`")).collect();
    let message = format!(
        "robot-wide `speed fast` applies near {}, with no speed rule of its own",
        names.join(", ")
    );
    let diag = Diagnostic::warning("L305", message, fast.span, "fast near vulnerable classes")
        .with_help("give the vulnerable classes their own rule, e.g. `pedestrian: speed slow`");
    vec![diag]
}
