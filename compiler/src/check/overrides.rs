//! Online over offline: per (target, field), the value that holds and what it overrides.
//!
//! An online rule overrides offline rules on the same target and field. This is not
//! a diagnostic; lowering records it in each field's origin, `explain` shows it, and
//! the shadowed-offline lint (L304) warns about it. Within one scope the first rule
//! holds (a later different value is a conflict, E120; the same value a duplicate, L303).

use super::fxhash::{map_with_capacity, FxHashMap};
use crate::model::{CheckedRule, Field, FieldValue, Override};
use grammar::Span;
use runtime::program::Scope;
use std::collections::hash_map::Entry;

/// The value that holds for one target and field.
#[derive(Debug, Clone, PartialEq)]
pub struct Effective {
    /// The value.
    pub value: FieldValue,
    /// Span of the field that gave it.
    pub span: Span,
    /// Index in the rules of the rule that gave it (the first one of the winning scope).
    pub rule: usize,
    /// Whether an online rule gave it.
    pub online: bool,
    /// Indices of the offline rules it overrides, in source order (empty unless it is online).
    pub overrides: Vec<usize>,
}

impl Effective {
    /// Folds a later field of the same target and field into the held value.
    fn fold(&mut self, value: FieldValue, span: Span, rule: usize, scope: Scope) {
        match (self.online, scope) {
            // Later offline rules: overridden once an online rule holds (kept aside until then).
            (_, Scope::Offline) => self.overrides.push(rule),
            (false, Scope::Online) => {
                self.overrides.insert(0, self.rule);
                *self = Effective {
                    value,
                    span,
                    rule,
                    online: true,
                    overrides: std::mem::take(&mut self.overrides),
                };
            }
            (true, Scope::Online) => {}
        }
    }
}

/// Returns the effective value of every (target, field) (`None` is the robot).
pub fn effective(rules: &[CheckedRule]) -> FxHashMap<(Option<&str>, Field), Effective> {
    let mut map: FxHashMap<(Option<&str>, Field), Effective> = map_with_capacity(2 * rules.len());
    for (i, rule) in rules.iter().enumerate() {
        for (value, span) in rule.fields() {
            match map.entry((rule.class(), value.field())) {
                Entry::Occupied(mut held) => held.get_mut().fold(value, span, i, rule.scope),
                Entry::Vacant(slot) => {
                    let online = rule.scope == Scope::Online;
                    slot.insert(Effective {
                        value,
                        span,
                        rule: i,
                        online,
                        overrides: Vec::new(),
                    });
                }
            }
        }
    }
    for e in map.values_mut().filter(|e| !e.online) {
        e.overrides.clear();
    }
    map
}

/// Returns every online field that overrides offline ones, sorted by target and field.
pub fn overrides(rules: &[CheckedRule]) -> Vec<Override> {
    let mut held: Vec<_> = effective(rules)
        .into_iter()
        .filter(|(_, e)| !e.overrides.is_empty())
        .collect();
    held.sort_unstable_by_key(|(key, _)| *key);
    held.into_iter()
        .map(|((class, field), e)| Override {
            class: class.map(str::to_string),
            field,
            online: e.rule,
            offline: e.overrides,
        })
        .collect()
}
