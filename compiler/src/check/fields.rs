//! Field typing: names, values, repetitions and what a robot-wide rule may say.
//!
//! Codes: E101 unknown field, E102 wrong value, E103 field given twice, E104 rule
//! with no field, E105 robot-wide rule with `side` or `traversable`.

use crate::model::{Field, FieldValue, Spanned};
use grammar::ast::{Field as FieldNode, Rule};
use grammar::{Diagnostic, Node, Span};
use vocab::suggest::{closest, one_of};
use vocab::{Side, Speed, Traversable};

/// The well-typed fields of one rule.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TypedFields {
    /// Side, when given and well-typed.
    pub side: Option<Spanned<Side>>,
    /// Speed, when given and well-typed.
    pub speed: Option<Spanned<Speed>>,
    /// Traversability, when given and well-typed.
    pub traversable: Option<Spanned<Traversable>>,
}

impl TypedFields {
    fn set(&mut self, value: FieldValue, span: Span) {
        match value {
            FieldValue::Side(value) => self.side = Some(Spanned { value, span }),
            FieldValue::Speed(value) => self.speed = Some(Spanned { value, span }),
            FieldValue::Traversable(value) => self.traversable = Some(Spanned { value, span }),
        }
    }
}

/// Types a rule's fields, reporting every problem; ill-typed fields are left out.
pub fn type_fields(rule: &Rule, robot: bool, diags: &mut Vec<Diagnostic>) -> TypedFields {
    let mut typed = TypedFields::default();
    if rule.fields.is_empty() {
        diags.push(no_field(rule.target.span));
    }
    // One slot per field, indexed by the field's position in its declaration.
    let mut seen = [None; Field::ALL.len()];
    for field in &rule.fields {
        let Some(kind) = Field::from_word(&field.node.name.node) else {
            diags.push(unknown_field(&field.node));
            continue;
        };
        let slot: &mut Option<Span> = &mut seen[kind as usize];
        if let Some(first) = slot {
            diags.push(given_twice(kind, field.span, *first));
            continue;
        }
        *slot = Some(field.span);
        if let Some(value) = type_field(kind, field, robot, diags) {
            typed.set(value, field.span);
        }
    }
    typed
}

fn type_field(kind: Field, field: &Node<FieldNode>, robot: bool, diags: &mut Vec<Diagnostic>) -> Option<FieldValue> {
    if robot && kind != Field::Speed {
        diags.push(robot_field(kind, field.span));
        return None;
    }
    let value = &field.node.value;
    let typed = FieldValue::parse(kind, &value.node);
    if typed.is_none() {
        diags.push(wrong_value(kind, value));
    }
    typed
}

/// Returns the field a value word belongs to, if any.
pub fn field_of_value(word: &str) -> Option<Field> {
    Field::ALL.iter().copied().find(|f| f.values().contains(&word))
}

fn no_field(target: Span) -> Diagnostic {
    Diagnostic::error(
        "E104",
        "rule has no field",
        target,
        "this rule says nothing about its target",
    )
    .with_help("give at least one of `side`, `speed` or `traversable`, e.g. `car: side left`")
}

fn unknown_field(field: &FieldNode) -> Diagnostic {
    let name = &field.name.node;
    let diag = Diagnostic::error(
        "E101",
        format!("unknown field `{name}`"),
        field.name.span,
        "not a field",
    );
    if let Some(best) = closest(name, Field::WORDS.iter().copied()) {
        return diag.with_help(format!("did you mean `{best}`?"));
    }
    if let Some(kind) = field_of_value(name) {
        return diag.with_help(format!("`{name}` is a {}: write `{} {name}`", kind.noun(), kind.word()));
    }
    diag.with_help("a rule's fields are `side`, `speed` and `traversable`")
}

fn given_twice(kind: Field, again: Span, first: Span) -> Diagnostic {
    Diagnostic::error(
        "E103",
        format!("field `{}` given twice in one rule", kind.word()),
        again,
        "given again here",
    )
    .with_label(first, "first given here")
    .with_help("a rule gives each field at most once; remove one of them")
}

fn robot_field(kind: Field, span: Span) -> Diagnostic {
    Diagnostic::error(
        "E105",
        format!("a robot-wide rule cannot have `{}`", kind.word()),
        span,
        "only `speed` applies to the robot itself",
    )
    .with_help(format!(
        "robot-wide rules take only `speed`; to say `{}` about an object, name it: `road: {} ...`",
        kind.word(),
        kind.word()
    ))
}

fn wrong_value(kind: Field, value: &Node<String>) -> Diagnostic {
    let word = &value.node;
    let message = format!("expected {}, found `{word}`", one_of(kind.values()));
    let diag = Diagnostic::error("E102", message, value.span, format!("not a {}", kind.noun()));
    if let Some(other) = field_of_value(word) {
        return diag.with_help(format!(
            "`{word}` is a {}: write `{} {word}`",
            other.noun(),
            other.word()
        ));
    }
    match closest(word, kind.values().iter().copied()) {
        Some(best) => diag.with_help(format!("did you mean `{best}`?")),
        None => diag,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use grammar::ast::{Scope, Target};

    fn node<T>(t: T, start: usize, end: usize) -> Node<T> {
        Node::new(t, Span::new(start, end))
    }

    fn rule(fields: &[(&str, &str)]) -> Rule {
        let fields = fields
            .iter()
            .enumerate()
            .map(|(i, (n, v))| {
                let s = 10 * i;
                node(
                    FieldNode {
                        name: node(n.to_string(), s, s + 4),
                        value: node(v.to_string(), s + 5, s + 9),
                    },
                    s,
                    s + 9,
                )
            })
            .collect();
        Rule {
            scope: Some(node(Scope::Offline, 0, 0)),
            target: node(Target::Object("car".into()), 0, 3),
            fields,
            provenance: None,
            trailing_comment: None,
        }
    }

    fn codes(fields: &[(&str, &str)], robot: bool) -> (TypedFields, Vec<&'static str>) {
        let mut diags = Vec::new();
        let typed = type_fields(&rule(fields), robot, &mut diags);
        (typed, diags.iter().map(|d| d.code).collect())
    }

    #[test]
    fn well_typed_fields_are_kept() {
        let (t, c) = codes(&[("side", "left"), ("speed", "slow"), ("traversable", "no")], false);
        assert!(c.is_empty());
        assert_eq!(t.side.map(|s| s.value), Some(Side::Left));
        assert_eq!(t.speed.map(|s| s.value), Some(Speed::Slow));
        assert_eq!(t.traversable.map(|s| s.value), Some(Traversable::No));
    }

    #[test]
    fn wrong_value_names_expected_values_and_the_other_field() {
        let mut diags = Vec::new();
        type_fields(&rule(&[("side", "fast")]), false, &mut diags);
        let d = diags.first().unwrap();
        assert_eq!(d.code, "E102");
        assert_eq!(d.message, "expected `left`, `right` or `middle`, found `fast`");
        assert_eq!(d.help.as_deref(), Some("`fast` is a speed: write `speed fast`"));
    }

    #[test]
    fn each_problem_has_its_code() {
        assert_eq!(codes(&[("colour", "red")], false).1, ["E101"]);
        assert_eq!(codes(&[("side", "left"), ("side", "left")], false).1, ["E103"]);
        assert_eq!(codes(&[], false).1, ["E104"]);
        assert_eq!(
            codes(&[("side", "left"), ("traversable", "no")], true).1,
            ["E105", "E105"]
        );
        assert!(codes(&[("speed", "slow")], true).1.is_empty());
    }
}
