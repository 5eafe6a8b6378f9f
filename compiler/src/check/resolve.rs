//! Name resolution: a rule's target against the ontology.
//!
//! Names, synonyms and plurals resolve to the canonical class. An unknown name is
//! kept, normalised, as a solid obstacle (the safe default) with `known = false`;
//! the unknown-object lint (L301) reports it.

use crate::model::TargetRef;
use crate::ontology::{normalize, Ontology};
use grammar::ast::Target;
use runtime::program::ObjectKind;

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
                kind: ObjectKind::SolidObstacle,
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
            kind: ObjectKind::SolidObstacle,
            known: true,
        };
        assert_eq!(resolve("vehicles"), car);
        assert_eq!(resolve("Car"), car);
        assert!(
            matches!(resolve("curtains"), TargetRef::Class { ref name, kind: ObjectKind::SoftObstacle, .. } if name == "curtain")
        );
    }

    #[test]
    fn unknown_names_are_solid_and_unknown() {
        let t = resolve("Lamp-Thing");
        assert_eq!(
            t,
            TargetRef::Class {
                name: "lamp thing".into(),
                kind: ObjectKind::SolidObstacle,
                known: false
            }
        );
        assert_eq!(resolve_target(&Target::Robot, &Ontology::embedded()), TargetRef::Robot);
    }
}
