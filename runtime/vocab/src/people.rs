//! The people floor: classes that are agents in every ontology and every program.
//!
//! A camera that saw a person is enough for the robot to keep off them, whatever LiDAR
//! saw and whatever the rules name. So these classes and the names below always mean an
//! agent: the compiler refuses an ontology that re-kinds them or lends one of their names
//! to another class (and adds those it lacks), every program's vocabulary carries them,
//! and the runtime refuses a program that does not say they are agents. Their prompts are
//! always part of the grounding prompt, so a detector asks for people whatever the rules
//! say; the pedestrian's prompt, `person.`, covers people of every age and on wheels.

/// One class of the floor: its name, its prompt, the names that must mean it, and whether
/// its prompt is always asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Person {
    /// Canonical class name.
    pub name: &'static str,
    /// Grounded-SAM-2 prompt.
    pub prompt: &'static str,
    /// Other names that must resolve to this class.
    pub names: &'static [&'static str],
    /// Whether the prompt is always part of the grounding prompt.
    pub always_prompted: bool,
}

/// The people floor.
pub static PEOPLE: &[Person] = &[
    Person {
        name: "pedestrian",
        prompt: "person.",
        names: &[
            "person",
            "people",
            "persons",
            "human",
            "humans",
            "pedestrians",
            "walker",
            "passerby",
        ],
        always_prompted: true,
    },
    Person {
        name: "child",
        prompt: "child.",
        names: &["children", "kid", "kids", "toddler", "toddlers"],
        always_prompted: false,
    },
    Person {
        name: "cyclist",
        prompt: "cyclist.",
        names: &["cyclists", "bicyclist", "bicyclists", "biker", "bikers"],
        always_prompted: false,
    },
];

/// Returns the floor class a folded name means, if it is one of the floor's names.
pub fn person(folded_name: &str) -> Option<&'static Person> {
    PEOPLE
        .iter()
        .find(|p| p.name == folded_name || p.names.contains(&folded_name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_names_are_folded_and_unique() {
        let mut all: Vec<&str> = PEOPLE
            .iter()
            .flat_map(|p| std::iter::once(p.name).chain(p.names.iter().copied()))
            .collect();
        for name in &all {
            assert_eq!(crate::fold(name), *name);
            assert!(person(name).is_some());
        }
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n, "a name of two floor classes");
        assert!(PEOPLE.iter().any(|p| p.always_prompted));
        assert_eq!(person("car"), None);
    }
}
