//! L305 fast-near-vulnerable: a robot-wide `speed fast` where the robot meets vulnerable
//! classes.
//!
//! What it does: reports a robot-wide `speed fast` when the file names a vulnerable class
//! (pedestrian, child, cyclist, dog) that has no speed rule of its own, so the robot-wide
//! speed is the one that applies near it. (`speed fast` on the vulnerable class itself is
//! the safety error S202.)
//! Why: a fast robot next to people and animals has the least time to react where a
//! collision hurts most; the paper's rules slow down near them.
//! Example: `robot: speed fast` with `pedestrian: side right` -> "robot-wide `speed fast`
//! applies near `pedestrian`".

use super::{Lint, LintInput};
use crate::check::fxhash::FxHashSet;
use crate::check::resolve::canonical_class;
use crate::model::{CheckedRule, TargetRef};
use grammar::{Diagnostic, Span};
use runtime::program::{Scope, Speed};
use std::collections::BTreeSet;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L305",
    name: "fast-near-vulnerable",
    summary: "a robot-wide `speed fast` where it applies near a vulnerable class",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let vulnerable = |r: &CheckedRule| {
        r.class()
            .and_then(|c| canonical_class(&input.ctx.ontology, c))
            .is_some_and(|c| c.vulnerable)
    };
    // `speed fast` on a vulnerable class itself is the safety error S202.
    robot_fast(&input.checked.rules, &vulnerable)
}

/// Returns the span of the robot-wide speed that holds (online first), when it is `fast`.
fn robot_fast_span(rules: &[CheckedRule]) -> Option<Span> {
    let robot_speed = |scope: Scope| {
        rules
            .iter()
            .filter(|r| r.target == TargetRef::Robot && r.scope == scope)
            .find_map(|r| r.speed)
    };
    let held = robot_speed(Scope::Online).or_else(|| robot_speed(Scope::Offline))?;
    (held.value == Speed::Fast).then_some(held.span)
}

fn robot_fast(rules: &[CheckedRule], vulnerable: &dyn Fn(&CheckedRule) -> bool) -> Vec<Diagnostic> {
    let Some(span) = robot_fast_span(rules) else {
        return Vec::new();
    };
    let with_speed: FxHashSet<&str> = rules
        .iter()
        .filter(|r| r.speed.is_some())
        .filter_map(CheckedRule::class)
        .collect();
    let exposed: BTreeSet<&str> = rules
        .iter()
        .filter(|r| r.class().is_some_and(|c| !with_speed.contains(c)) && vulnerable(r))
        .filter_map(CheckedRule::class)
        .collect();
    if exposed.is_empty() {
        return Vec::new();
    }
    let names: Vec<String> = exposed.iter().map(|c| format!("`{c}`")).collect();
    let message = format!(
        "robot-wide `speed fast` applies near {}, with no speed rule of its own",
        names.join(", ")
    );
    let diag = Diagnostic::warning("L305", message, span, "fast near vulnerable classes")
        .with_help("give the vulnerable classes their own rule, e.g. `pedestrian: speed slow`");
    vec![diag]
}
