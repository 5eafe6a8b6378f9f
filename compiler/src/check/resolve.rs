//! Name resolution: a rule's target against the ontology.
//!
//! Names, synonyms and plurals resolve to the canonical class. An unknown name is
//! kept, normalised, as a solid obstacle (the safe default) with `known = false`;
//! the unknown-object lint (L301) reports it.

use super::fxhash::{map_with_capacity, FxHashMap};
use crate::model::TargetRef;
use crate::ontology::{normalize, Class, Ontology};
use grammar::ast::Target;
use vocab::Kind;

/// Returns the class with this canonical name by an indexed lookup (`Ontology::class` scans every class).
pub fn canonical_class<'a>(ontology: &'a Ontology, name: &str) -> Option<&'a Class> {
    ontology.resolve(name).map(|(c, _)| c).filter(|c| c.name == name)
}

/// Resolves targets through a hash index of every ontology form, built once per check.
///
/// It gives the same answers as [`resolve_target`] (a test compares them), but a name
/// already in normal form, which is how the parser hands names over, is looked up
/// without being normalised again.
#[derive(Debug)]
pub struct Resolver<'a> {
    index: FxHashMap<&'a str, &'a Class>,
}

impl<'a> Resolver<'a> {
    /// Indexes every form of an ontology.
    pub fn new(ontology: &'a Ontology) -> Self {
        let forms = ontology.forms();
        let mut index = map_with_capacity(forms.size_hint().1.unwrap_or(0));
        for (form, class, _) in forms {
            index.insert(form, class);
        }
        Self { index }
    }

    /// Resolves a target as written, like [`resolve_target`].
    pub fn resolve(&self, target: &Target) -> TargetRef {
        let Target::Object(written) = target else {
            return TargetRef::Robot;
        };
        let normal = if is_normal(written) {
            None
        } else {
            Some(normalize(written))
        };
        let key = normal.as_deref().unwrap_or(written);
        match self.index.get(key) {
            Some(class) => TargetRef::Class {
                name: class.name.clone(),
                kind: class.kind,
                known: true,
            },
            None => TargetRef::Class {
                name: normal.unwrap_or_else(|| written.clone()),
                kind: Kind::SolidObstacle,
                known: false,
            },
        }
    }
}

/// Returns whether `normalize` would leave a name unchanged (checked for ASCII names only).
fn is_normal(name: &str) -> bool {
    let bytes = name.as_bytes();
    let allowed = |b: &u8| !b.is_ascii_uppercase() && (b.is_ascii_graphic() || *b == b' ') && *b != b'-' && *b != b'_';
    name.is_ascii()
        && bytes.iter().all(allowed)
        && !name.starts_with(' ')
        && !name.ends_with(' ')
        && !name.contains("  ")
}

/// Resolves a target as written to a class of the ontology, or to an unknown class.
pub fn resolve_target(target: &Target, ontology: &Ontology) -> TargetRef {
    match target {
        Target::Robot => TargetRef::Robot,
        Target::Object(name) => match ontology.resolve(name) {
            Some((class, _)) => TargetRef::Class {
                name: class.name.clone(),
                kind: class.kind,
                known: true,
            },
            None => TargetRef::Class {
                name: normalize(name),
                kind: Kind::SolidObstacle,
                known: false,
            },
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resolve(name: &str) -> TargetRef {
        resolve_target(&Target::Object(name.into()), &Ontology::embedded())
    }

    #[test]
    fn synonyms_and_plurals_resolve_to_the_class() {
        let car = TargetRef::Class {
            name: "car".into(),
            kind: Kind::SolidObstacle,
            known: true,
        };
        assert_eq!(resolve("vehicles"), car);
        assert_eq!(resolve("Car"), car);
        assert!(
            matches!(resolve("curtains"), TargetRef::Class { ref name, kind: Kind::SoftObstacle, .. } if name == "curtain")
        );
    }

    #[test]
    fn the_indexed_resolver_agrees_with_the_ontology() {
        let ontology = Ontology::embedded();
        let resolver = Resolver::new(&ontology);
        let names = [
            "car",
            "Cars",
            "manhole cover",
            "manhole-covers",
            " road",
            "tall  grass",
            "草坪",
            "lamp thing",
            "Lamp_Thing",
            "people",
            "",
            "a-b",
            "x\ty",
            "Straße",
        ];
        for name in names {
            let target = Target::Object(name.into());
            assert_eq!(
                resolver.resolve(&target),
                resolve_target(&target, &ontology),
                "{name:?}"
            );
        }
        assert!(is_normal("manhole cover"));
        assert!(!is_normal("Manhole cover") || !is_normal("a  b"));
    }

    proptest::proptest! {
        #[test]
        fn is_normal_means_normalize_is_identity(name in "[a-zA-Z _\\-\\t草]{0,12}") {
            if is_normal(&name) {
                proptest::prop_assert_eq!(normalize(&name), name.clone());
            }
            let ontology = Ontology::embedded();
            let target = Target::Object(name);
            proptest::prop_assert_eq!(Resolver::new(&ontology).resolve(&target), resolve_target(&target, &ontology));
        }
    }

    #[test]
    fn unknown_names_are_solid_and_unknown() {
        let t = resolve("Lamp-Thing");
        assert_eq!(
            t,
            TargetRef::Class {
                name: "lamp thing".into(),
                kind: Kind::SolidObstacle,
                known: false
            }
        );
        assert_eq!(resolve_target(&Target::Robot, &Ontology::embedded()), TargetRef::Robot);
    }
}
