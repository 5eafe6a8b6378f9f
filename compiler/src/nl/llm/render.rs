//! Turning the model's rules into rule-language text, and checked rules back into tuples.

use super::answer::RawRule;
use crate::model::{CheckedRule, TargetRef};
use crate::nl::Tuple;
use crate::ontology::{normalize, Ontology};
use runtime::program::{Side, Speed};

pub use crate::nl::emit::rule_body;

/// Returns a whole rule line with scope and the sentence as provenance (the NL front end's emitter).
pub fn rule_line(tuple: &Tuple, sentence: &str) -> String {
    crate::nl::emit::rule_line(tuple, Some(sentence))
}

/// Resolves the object a model named through the ontology, as the checker would,
/// after dropping articles: `the Vehicles` -> `car`. Unknown names stay, normalised.
pub fn resolve_object(ontology: &Ontology, written: &str) -> Option<String> {
    let name = normalize(written);
    let bare = ["the ", "a ", "an ", "any ", "all "]
        .iter()
        .find_map(|a| name.strip_prefix(a))
        .unwrap_or(&name)
        .to_string();
    if name.is_empty() || bare == "robot" || bare == "null" {
        return None;
    }
    let known = ontology.resolve(&name).or_else(|| ontology.resolve(&bare));
    Some(known.map_or(bare, |(class, _)| class.name.clone()))
}

/// Returns the tuple of a raw rule in a scope, with the object resolved and values lower-cased.
pub fn tuple_of(rule: &RawRule, ontology: &Ontology, scope: &str) -> Tuple {
    let lower = |v: &Option<String>| v.as_ref().map(|s| s.trim().to_lowercase());
    Tuple {
        object: rule.object.as_deref().and_then(|o| resolve_object(ontology, o)),
        side: lower(&rule.side),
        speed: lower(&rule.speed),
        traversable: lower(&rule.traversable),
        scope: scope.to_string(),
    }
}

/// Returns the tuple of a checked rule, in the instruction's scope.
pub fn tuple_of_checked(rule: &CheckedRule, scope: &str) -> Tuple {
    let object = match &rule.target {
        TargetRef::Robot => None,
        TargetRef::Class { name, .. } => Some(name.clone()),
    };
    Tuple {
        object,
        side: rule.side.map(|s| side_name(s.value).to_string()),
        speed: rule.speed.map(|s| speed_name(s.value).to_string()),
        traversable: rule.traversable.map(|t| if t.value { "yes" } else { "no" }.to_string()),
        scope: scope.to_string(),
    }
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Left => "left",
        Side::Right => "right",
        Side::Middle => "middle",
    }
}

fn speed_name(speed: Speed) -> &'static str {
    match speed {
        Speed::Slow => "slow",
        Speed::Normal => "normal",
        Speed::Fast => "fast",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_rules_with_provenance() {
        let t = Tuple {
            object: Some("manhole cover".into()),
            side: Some("left".into()),
            speed: None,
            traversable: Some("no".into()),
            scope: "online".into(),
        };
        assert_eq!(
            rule_line(&t, "avoid the \"cover\""),
            "online manhole cover: side left, traversable no from \"avoid the \\\"cover\\\"\""
        );
    }

    #[test]
    fn resolves_objects_through_the_ontology() {
        let o = Ontology::embedded();
        assert_eq!(resolve_object(&o, "The Vehicles").as_deref(), Some("car"));
        assert_eq!(resolve_object(&o, "fountain").as_deref(), Some("fountain"));
        assert_eq!(resolve_object(&o, "robot"), None);
    }
}
