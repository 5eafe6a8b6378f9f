//! Conflicts: two rules in the same scope giving one target different values for a field (E120).
//!
//! Each (target, field, scope) keeps its first value in a hash map, so the check is
//! linear in the number of rules. The same value given twice is not a conflict: the
//! duplicate-rule lint (L303) reports it.

use super::fxhash::{map_with_capacity, FxHashMap};
use crate::model::{CheckedRule, Field, FieldValue};
use grammar::{Diagnostic, Span};
use runtime::program::Scope;

/// A key naming one field of one target in one scope (`None` is the robot).
pub type FieldKey<'a> = (Option<&'a str>, Field, Scope);

/// One field of one rule, with the value first given for its (target, field, scope).
#[derive(Debug, Clone, Copy)]
pub struct FieldUse<'a> {
    /// The rule.
    pub rule: &'a CheckedRule,
    /// The field's value.
    pub value: FieldValue,
    /// The field's span.
    pub span: Span,
    /// The value and span first given for the same target, field and scope, when this is not the first.
    pub earlier: Option<(FieldValue, Span)>,
}

/// Returns every field of every rule in order, each with the first value given for its (target, field, scope).
pub fn first_values(rules: &[CheckedRule]) -> Vec<FieldUse<'_>> {
    let mut first: FxHashMap<FieldKey, (FieldValue, Span)> = map_with_capacity(2 * rules.len());
    let mut out = Vec::with_capacity(rules.len());
    for rule in rules {
        for (value, span) in rule.fields() {
            let key = (rule.class(), value.field(), rule.scope);
            let earlier = first.get(&key).copied();
            if earlier.is_none() {
                first.insert(key, (value, span));
            }
            out.push(FieldUse {
                rule,
                value,
                span,
                earlier,
            });
        }
    }
    out
}

/// Reports every field whose value differs from the one first given in the same scope.
pub fn check_conflicts(rules: &[CheckedRule], diags: &mut Vec<Diagnostic>) {
    for u in first_values(rules) {
        match u.earlier {
            Some((first, first_span)) if first != u.value => {
                diags.push(conflict(u.rule, u.value, u.span, first, first_span))
            }
            _ => {}
        }
    }
}

fn conflict(rule: &CheckedRule, value: FieldValue, span: Span, first: FieldValue, first_span: Span) -> Diagnostic {
    let field = value.field().word();
    let target = rule
        .class()
        .map_or_else(|| "the robot".to_string(), |c| format!("`{c}`"));
    let scope = scope_name(rule.scope);
    Diagnostic::error(
        "E120",
        format!(
            "conflicting rules for {target}: `{field} {}` and `{field} {}` in the {scope} scope",
            first.word(),
            value.word()
        ),
        span,
        format!("`{field} {}` here", value.word()),
    )
    .with_label(first_span, format!("`{field} {}` given first here", first.word()))
    .with_help(format!(
        "a target takes one value per field in each scope; remove one of them, or make the situational one `{}`",
        if rule.scope == Scope::Online {
            "offline"
        } else {
            "online"
        }
    ))
}

/// Returns the scope's keyword.
pub fn scope_name(scope: Scope) -> &'static str {
    match scope {
        Scope::Offline => "offline",
        Scope::Online => "online",
    }
}
