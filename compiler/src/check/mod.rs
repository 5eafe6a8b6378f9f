//! The checker: turns a syntax tree into a [`Checked`] file and reports every error.
//!
//! It resolves targets against the ontology ([`resolve`]), types fields ([`fields`])
//! and parameters ([`params`]), finds conflicting rules ([`conflicts`]), rejects unsafe
//! traversability ([`safety`]) and records which online fields override offline ones
//! ([`overrides`]). Errors are collected, never fail-fast; every pass is linear in the
//! number of rules (hash maps keyed by target, field and scope).

pub mod conflicts;
pub mod fields;
pub mod lines;
pub mod overrides;
pub mod params;
pub mod resolve;
pub mod safety;
pub mod suggest;

use crate::model::{Checked, CheckedRule, Context, Source};
use grammar::ast::{Item, Rule};
use grammar::{Diagnostic, File, Span};
use lines::LineIndex;
use runtime::program::Scope;

/// Checks a parsed file: returns the checked model and the diagnostics found (unsorted).
pub fn check(file: &File, source: &Source, ctx: &Context) -> (Checked, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let (params, settings) = params::check_params(file, &mut diags);
    let lines = LineIndex::new(&source.text);
    let rules: Vec<CheckedRule> = file
        .items
        .iter()
        .enumerate()
        .filter_map(|(i, item)| match &item.node {
            Item::Rule(rule) => Some(check_rule(i, rule, item.span, source, &lines, ctx, &mut diags)),
            _ => None,
        })
        .collect();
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

fn check_rule(
    item: usize,
    rule: &Rule,
    item_span: Span,
    source: &Source,
    lines: &LineIndex,
    ctx: &Context,
    diags: &mut Vec<Diagnostic>,
) -> CheckedRule {
    let target = resolve::resolve_target(&rule.target.node, &ctx.ontology);
    let robot = matches!(target, crate::model::TargetRef::Robot);
    let typed = fields::type_fields(rule, robot, diags);
    let span = rule_span(rule, item_span);
    CheckedRule {
        item,
        span,
        line: lines.line(span.start),
        text: source.slice(span).trim().to_string(),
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
