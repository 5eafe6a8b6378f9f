//! Online over offline: per (target, field), the value that holds and what it overrides.
//!
//! An online rule overrides offline rules on the same target and field. This is not
//! a diagnostic; lowering records it in each field's origin, `explain` shows it, and
//! the shadowed-offline lint (L304) warns about it. Within one scope the first rule
//! holds (a later different value is a conflict, E120; the same value a duplicate, L303).

use crate::model::{CheckedRule, FieldKind, FieldValue, Override};
use grammar::Span;
use runtime::program::Scope;
use std::collections::BTreeMap;

/// The value that holds for one target and field.
#[derive(Debug, Clone, PartialEq)]
pub struct Effective {
    /// The value.
    pub value: FieldValue,
    /// Span of the field that gave it.
    pub span: Span,
    /// Index in the rules of the rule that gave it (the first one of the winning scope).
    pub rule: usize,
    /// Indices of the offline rules it overrides, in source order (empty unless it is online).
    pub overrides: Vec<usize>,
}

#[derive(Default)]
struct Acc {
    offline: Option<(FieldValue, Span, usize)>,
    online: Option<(FieldValue, Span, usize)>,
    offline_rules: Vec<usize>,
}

/// Returns the effective value of every (target, field), sorted by target (robot first) and field.
pub fn effective(rules: &[CheckedRule]) -> BTreeMap<(Option<&str>, FieldKind), Effective> {
    let mut acc: BTreeMap<(Option<&str>, FieldKind), Acc> = BTreeMap::new();
    for (i, rule) in rules.iter().enumerate() {
        for (value, span) in rule.fields() {
            let a = acc.entry((rule.class(), value.kind())).or_default();
            match rule.scope {
                Scope::Offline => {
                    a.offline.get_or_insert((value, span, i));
                    a.offline_rules.push(i);
                }
                Scope::Online => {
                    a.online.get_or_insert((value, span, i));
                }
            }
        }
    }
    acc.into_iter().filter_map(|(k, a)| finish(a).map(|e| (k, e))).collect()
}

fn finish(a: Acc) -> Option<Effective> {
    match (a.online, a.offline) {
        (Some((value, span, rule)), _) => Some(Effective {
            value,
            span,
            rule,
            overrides: a.offline_rules,
        }),
        (None, Some((value, span, rule))) => Some(Effective {
            value,
            span,
            rule,
            overrides: Vec::new(),
        }),
        (None, None) => None,
    }
}

/// Returns every online field that overrides offline ones, sorted by target and field.
pub fn overrides(rules: &[CheckedRule]) -> Vec<Override> {
    effective(rules)
        .into_iter()
        .filter(|(_, e)| !e.overrides.is_empty())
        .map(|((class, field), e)| Override {
            class: class.map(str::to_string),
            field,
            online: e.rule,
            offline: e.overrides,
        })
        .collect()
}
