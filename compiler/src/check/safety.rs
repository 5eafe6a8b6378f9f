//! Safety: `traversable yes` on a class that must never be driven through (S201), and
//! `speed fast` on a vulnerable class (S202).
//!
//! The error fires for classes the ontology marks `never_traversable`, for every
//! solid obstacle and agent, and for unknown classes (kept as solid obstacles, the safe
//! default). No flag silences it: `traversable yes` makes the semantic layer free the
//! object's box, and a wrong box over a person or a car would be a collision.

use crate::model::{CheckedRule, Context, TargetRef};
use grammar::Diagnostic;
use vocab::Kind;

/// Reports `traversable yes` on never-traversable, solid and unknown classes, and
/// `speed fast` on vulnerable ones.
pub fn check_safety(rules: &[CheckedRule], ctx: &Context, diags: &mut Vec<Diagnostic>) {
    check_fast(rules, ctx, diags);
    for rule in rules {
        let Some(t) = rule.traversable.filter(|t| t.value.as_bool()) else {
            continue;
        };
        let TargetRef::Class { name, kind, known } = &rule.target else {
            continue;
        };
        let never = super::resolve::canonical_class(&ctx.ontology, name).is_some_and(|c| c.never_traversable);
        if never || !known || kind.is_solid() {
            diags.push(unsafe_traversable(name, *kind, *known, t.span));
        }
    }
}

fn unsafe_traversable(name: &str, kind: Kind, known: bool, span: grammar::Span) -> Diagnostic {
    let (message, help) = if known {
        (
            format!("`{name}` ({}) can never be traversable", kind.phrase()),
            format!(
                "the robot must not drive through a {name}; `traversable yes` lifts LiDAR obstacles only for soft \
                 obstacles such as `curtain`"
            ),
        )
    } else {
        (
            format!(
                "`{name}` is not in the ontology and is treated as a solid obstacle, which can never be traversable"
            ),
            format!(
                "if the robot may pass it, say what it is in the rule file: `class {name}: soft obstacle` \
                 (or add the class to the ontology)"
            ),
        )
    };
    Diagnostic::error("S201", message, span, "unsafe: makes the object's box free").with_help(help)
}

/// Reports `speed fast` on a class the ontology marks vulnerable (people, children,
/// cyclists, animals; a declared agent too). No flag silences it.
fn check_fast(rules: &[CheckedRule], ctx: &Context, diags: &mut Vec<Diagnostic>) {
    for rule in rules {
        let Some(s) = rule.speed.filter(|s| s.value == vocab::Speed::Fast) else {
            continue;
        };
        let Some(class) = rule
            .class()
            .and_then(|c| super::resolve::canonical_class(&ctx.ontology, c))
        else {
            continue;
        };
        if class.vulnerable {
            diags.push(
                Diagnostic::error(
                    "S202",
                    format!("`speed fast` near `{}`, a vulnerable class", class.name),
                    s.span,
                    "unsafe: fast near people or animals",
                )
                .with_help(format!(
                    "the robot has the least time to react where a collision hurts most; \
                     write `{}: speed slow` or `speed normal`",
                    class.name
                )),
            );
        }
    }
}
