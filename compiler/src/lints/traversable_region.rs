//! L306 traversable-region: `traversable yes` on a region.
//!
//! What it does: reports `traversable yes` on a class of kind region (road, grass,
//! ...).
//! Why: in the default mode `traversable yes` lifts LiDAR obstacles only for soft
//! obstacles. On a region it only lifts semantic avoidance (the region is not marked
//! non-traversable and its box is not enlarged); anything LiDAR sees on it, a
//! person on the grass, still blocks the robot. That is safe but often not what the
//! author expected.
//! Example: `grass: traversable yes` -> "`traversable yes` on `grass`, a region,
//! lifts semantic avoidance only".

use super::{Lint, LintInput};
use crate::model::TargetRef;
use grammar::Diagnostic;
use vocab::Kind;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L306",
    name: "traversable-region",
    summary: "`traversable yes` on a region lifts semantic avoidance but keeps LiDAR obstacles",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for rule in &input.checked.rules {
        let Some(t) = rule.traversable.filter(|t| t.value.as_bool()) else {
            continue;
        };
        let TargetRef::Class {
            name,
            kind: Kind::Region,
            ..
        } = &rule.target
        else {
            continue;
        };
        let message = format!("`traversable yes` on `{name}`, a region, lifts semantic avoidance only");
        let diag = Diagnostic::warning("L306", message, t.span, "LiDAR obstacles on it still block the robot")
            .with_help("`traversable yes` overrides LiDAR only for soft obstacles such as `curtain`");
        out.push(diag);
    }
    out
}
