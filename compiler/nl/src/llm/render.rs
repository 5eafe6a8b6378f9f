//! Turning the model's rules into rule-language text, and checked rules back into tuples.

use super::answer::RawRule;
use crate::Tuple;
use compiler::model::{CheckedRule, TargetRef};
use compiler::ontology::{normalize, Ontology};
use vocab::{Field, Kind, Scope, Side, Speed, Traversable};

pub use crate::emit::rule_body;

/// Returns a whole rule line with scope and the sentence as provenance (the NL front end's emitter).
pub fn rule_line(tuple: &Tuple, sentence: &str) -> String {
    crate::emit::rule_line(tuple, Some(sentence))
}

/// Resolves the object a model named through the ontology, as the checker would,
/// after dropping articles: `the Vehicles` -> `car`. A name the ontology does not know is
/// read as the offline parser reads a noun phrase (convention 14): when its last words are
/// a known name, the words before are modifiers (`forklift aisle` -> `corridor`,
/// `pvc strip curtain` -> `strip curtain`), unless the model gives it a kind of its own
/// that differs from that class's (`rope barrier` as a soft obstacle stays itself);
/// otherwise it stays, normalised, with its last word singular (`golf buggies` ->
/// `golf buggy`).
pub fn resolve_object(ontology: &Ontology, written: &str, kind: Option<Kind>) -> Option<String> {
    let name = normalize(written);
    let bare = ["the ", "a ", "an ", "any ", "all "]
        .iter()
        .find_map(|a| name.strip_prefix(a))
        .unwrap_or(&name)
        .to_string();
    if name.is_empty() || bare == "robot" || bare == "null" {
        return None;
    }
    if let Some((class, _)) = ontology.resolve(&name).or_else(|| ontology.resolve(&bare)) {
        return Some(class.name.clone());
    }
    let words: Vec<&str> = bare.split(' ').collect();
    let tail = (1..words.len()).find_map(|k| ontology.resolve(&words[k..].join(" ")));
    if let Some((class, _)) = tail.filter(|(c, _)| kind.is_none_or(|k| k == c.kind)) {
        return Some(class.name.clone());
    }
    let (head, last) = bare.rsplit_once(' ').map_or(("", bare.as_str()), |(h, l)| (h, l));
    let one = crate::offline::singular(last);
    Some(if head.is_empty() { one } else { format!("{head} {one}") })
}

/// Returns the kind a raw rule says its object is (`soft obstacle`, `soft_obstacle`).
fn stated_kind(rule: &RawRule) -> Option<Kind> {
    Kind::from_phrase(&rule.kind.as_deref()?.replace('_', " "))
}

/// Resolves a raw rule's object (see [`resolve_object`]).
fn rule_object(rule: &RawRule, ontology: &Ontology) -> Option<String> {
    resolve_object(ontology, rule.object.as_deref()?, stated_kind(rule))
}

/// Returns the rule body of a raw rule as the model wrote it (object resolved, values
/// trimmed and lower-cased), so the checker types it: `car: side left`.
pub fn raw_rule_body(rule: &RawRule, ontology: &Ontology) -> String {
    let target = rule_object(rule, ontology);
    let lower = |v: &Option<String>| v.as_ref().map(|s| s.trim().to_lowercase());
    let fields: Vec<String> = [
        (Field::Side, lower(&rule.side)),
        (Field::Speed, lower(&rule.speed)),
        (Field::Traversable, lower(&rule.traversable)),
    ]
    .into_iter()
    .filter_map(|(field, value)| value.map(|v| format!("{} {v}", field.word())))
    .collect();
    format!("{}: {}", target.as_deref().unwrap_or("robot"), fields.join(", "))
}

/// Returns the lines of a raw rule: the class declaration its kind gives an object the
/// ontology does not know (`class cobblestone: region`), then the rule with scope and the
/// sentence as provenance.
pub fn raw_rule_line(rule: &RawRule, ontology: &Ontology, scope: Scope, sentence: &str) -> String {
    let line = format!(
        "{} {} from {}",
        scope.word(),
        raw_rule_body(rule, ontology),
        crate::emit::quote(sentence)
    );
    match crate::emit::declaration(&tuple_as_given(rule, ontology, scope)) {
        Some(decl) => format!("{decl}\n{line}"),
        None => line,
    }
}

/// Returns the kind a raw rule gives its object when the ontology does not know the object
/// and the kind is one of the kinds' phrases (`soft obstacle`, `soft_obstacle`).
fn declared_kind(rule: &RawRule, ontology: &Ontology) -> Option<Kind> {
    let object = rule_object(rule, ontology)?;
    if ontology.resolve(&object).is_some() {
        return None;
    }
    stated_kind(rule)
}

/// Returns rule lines for tuples, each unknown class's declaration before its first rule.
pub fn tuple_lines(tuples: &[Tuple], sentence: &str) -> String {
    let mut out = String::new();
    let mut declared: Vec<String> = Vec::new();
    for t in tuples {
        if let Some(decl) = crate::emit::declaration(t).filter(|d| !declared.contains(d)) {
            out.push_str(&decl);
            out.push('\n');
            declared.push(decl);
        }
        out.push_str(&rule_line(t, sentence));
        out.push('\n');
    }
    out
}

/// Returns the tuple a raw rule reads as, before any check: the object resolved, each
/// value typed when it is one of its field's words and dropped otherwise (for traces of
/// what the model first said).
pub fn tuple_as_given(rule: &RawRule, ontology: &Ontology, scope: Scope) -> Tuple {
    let word = |v: &Option<String>| v.as_ref().map(|s| s.trim().to_lowercase());
    Tuple {
        object: rule_object(rule, ontology),
        side: word(&rule.side).and_then(|w| Side::from_word(&w)),
        speed: word(&rule.speed).and_then(|w| Speed::from_word(&w)),
        traversable: word(&rule.traversable).and_then(|w| Traversable::from_word(&w)),
        scope,
        kind: declared_kind(rule, ontology),
    }
}

/// Returns the tuple of a checked rule, in the instruction's scope; a class the answer
/// declared (one `base`, the ontology without the answer's declarations, does not know)
/// keeps its declared kind.
pub fn tuple_of_checked(rule: &CheckedRule, scope: Scope, base: &Ontology) -> Tuple {
    let (object, kind) = match &rule.target {
        TargetRef::Robot => (None, None),
        TargetRef::Class { name, kind, known } => {
            let declared = *known && base.resolve(name).is_none();
            (Some(name.clone()), declared.then_some(*kind))
        }
    };
    Tuple {
        object,
        side: rule.side.map(|s| s.value),
        speed: rule.speed.map(|s| s.value),
        traversable: rule.traversable.map(|t| t.value),
        scope,
        kind,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_rules_with_provenance() {
        let t = Tuple {
            object: Some("manhole cover".into()),
            side: Some(Side::Left),
            speed: None,
            traversable: Some(Traversable::No),
            scope: Scope::Online,
            kind: None,
        };
        assert_eq!(
            rule_line(&t, "avoid the \"cover\""),
            "online manhole cover: side left, traversable no from \"avoid the \\\"cover\\\"\""
        );
    }

    #[test]
    fn raw_rules_render_as_written_for_the_checker() {
        let o = Ontology::embedded();
        let raw = RawRule {
            object: Some("The Vehicles".into()),
            side: Some(" LEFT ".into()),
            speed: Some("fastest".into()),
            traversable: None,
            scope: None,
            kind: None,
        };
        assert_eq!(raw_rule_body(&raw, &o), "car: side left, speed fastest");
        let given = tuple_as_given(&raw, &o, Scope::Offline);
        assert_eq!((given.side, given.speed), (Some(Side::Left), None));
    }

    #[test]
    fn an_unknown_object_with_a_kind_is_declared_and_a_known_one_never() {
        let o = Ontology::embedded();
        let raw = |object: &str, kind: &str| RawRule {
            object: Some(object.into()),
            side: None,
            speed: None,
            traversable: Some("no".into()),
            scope: None,
            kind: Some(kind.into()),
        };
        assert_eq!(
            raw_rule_line(
                &raw("Cobblestones", "region"),
                &o,
                Scope::Offline,
                "stay off the cobblestones"
            ),
            "class cobblestone: region\noffline cobblestone: traversable no from \"stay off the cobblestones\""
        );
        let soft = tuple_as_given(&raw("fly screen", "soft_obstacle"), &o, Scope::Offline);
        assert_eq!(soft.kind, Some(Kind::SoftObstacle));
        // The ontology's kind of a known class is never replaced by the model's.
        assert_eq!(tuple_as_given(&raw("child", "region"), &o, Scope::Offline).kind, None);
        assert!(!raw_rule_line(&raw("child", "region"), &o, Scope::Offline, "s").contains("class"));
        assert_eq!(
            tuple_as_given(&raw("gazebo", "building"), &o, Scope::Offline).kind,
            None
        );
    }

    #[test]
    fn resolves_objects_through_the_ontology() {
        let o = Ontology::embedded();
        assert_eq!(resolve_object(&o, "The Vehicles", None).as_deref(), Some("car"));
        assert_eq!(resolve_object(&o, "gazebo", None).as_deref(), Some("gazebo"));
        assert_eq!(resolve_object(&o, "robot", None), None);
        // Convention 14: a known name at the end is the class; otherwise the last word singular.
        assert_eq!(
            resolve_object(&o, "the forklift aisle", None).as_deref(),
            Some("corridor")
        );
        assert_eq!(
            resolve_object(&o, "PVC strip curtain", None).as_deref(),
            Some("strip curtain")
        );
        assert_eq!(resolve_object(&o, "golf buggies", None).as_deref(), Some("golf buggy"));
        let soft = Some(Kind::SoftObstacle);
        assert_eq!(
            resolve_object(&o, "rope barrier", soft).as_deref(),
            Some("rope barrier")
        );
        assert_eq!(resolve_object(&o, "rope barrier", None).as_deref(), Some("wall"));
    }
}
