//! The checker: turns a syntax tree into a [`Checked`] file and reports every error.
//!
//! It resolves targets against the ontology ([`resolve`]), types fields ([`fields`])
//! and parameters ([`params`]), finds conflicting rules ([`conflicts`]), rejects unsafe
//! traversability ([`safety`]) and records which online fields override offline ones
//! ([`overrides`]). Errors are collected, never fail-fast; every pass is linear in the
//! number of rules (hash maps keyed by target, field and scope).

pub mod classes;
pub mod conflicts;
pub mod fields;
pub mod fxhash;
pub mod overrides;
pub mod params;
pub mod resolve;
pub mod safety;

use crate::model::{Checked, CheckedRule, Context, Source, TargetRef};
use grammar::ast::{Item, Rule};
use grammar::{Diagnostic, File, Span};
use resolve::Resolver;
use runtime::program::Scope;

/// Checks a parsed file: returns the checked model and the diagnostics found (unsorted).
pub fn check(file: &File, source: &Source, ctx: &Context) -> (Checked, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let (params, settings) = params::check_params(file, &mut diags);
    let resolver = Resolver::new(&ctx.ontology);
    let mut rules = Vec::with_capacity(file.items.len());
    for (i, item) in file.items.iter().enumerate() {
        if let Item::Rule(rule) = &item.node {
            let target = resolver.resolve(&rule.target.node);
            let at = Located {
                item: i,
                item_span: item.span,
                source,
            };
            rules.push(check_rule(rule, target, &at, &mut diags));
        }
    }
    conflicts::check_conflicts(&rules, &mut diags);
    safety::check_safety(&rules, ctx, &mut diags);
    let overrides = overrides::overrides(&rules);
    let checked = Checked {
        params,
        settings,
        rules,
        overrides,
    };
    (checked, diags)
}

/// Where a rule sits: its item index and span, and the source.
struct Located<'a> {
    item: usize,
    item_span: Span,
    source: &'a Source,
}

fn check_rule(rule: &Rule, target: TargetRef, at: &Located, diags: &mut Vec<Diagnostic>) -> CheckedRule {
    let robot = matches!(target, TargetRef::Robot);
    let typed = fields::type_fields(rule, robot, diags);
    let span = rule_span(rule, at.item_span);
    CheckedRule {
        item: at.item,
        span,
        line: at.source.line_col(span.start).0,
        text: at.source.slice(span).trim().to_string(),
        scope: scope_of(rule),
        target,
        target_span: rule.target.span,
        side: typed.side,
        speed: typed.speed,
        traversable: typed.traversable,
        provenance: rule.provenance.as_ref().map(|p| p.node.clone()),
    }
}

/// Returns the rule's scope, offline when omitted.
pub fn scope_of(rule: &Rule) -> Scope {
    match rule.scope.as_ref().map(|s| s.node) {
        Some(grammar::ast::Scope::Online) => Scope::Online,
        _ => Scope::Offline,
    }
}

/// Returns the span of a rule from its first token to its last field or provenance (no trailing comment).
fn rule_span(rule: &Rule, item_span: Span) -> Span {
    let start = rule.scope.as_ref().map_or(rule.target.span, |s| s.span);
    let mut span = start.join(rule.target.span);
    for field in &rule.fields {
        span = span.join(field.span);
    }
    if let Some(p) = &rule.provenance {
        span = span.join(p.span);
    }
    if span.is_empty() {
        item_span
    } else {
        span
    }
}
