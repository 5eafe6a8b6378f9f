//! The object ontology: classes, kinds, safety attributes, prompts and the words
//! that name them.
//!
//! The embedded default is `rules/ontology.yaml`; `--ontology FILE` loads another.
//! Lookups fold names as `vocab::fold` does (case ignored, `_`, `-` and runs of white
//! space alike), the rule the runtime matches detector labels with, so `Manhole-Cover`
//! resolves to `manhole cover` here and there.

use serde::Deserialize;
use std::collections::BTreeMap;
use vocab::Kind;

/// The ontology shipped with normc.
pub const EMBEDDED_ONTOLOGY: &str = include_str!("../../rules/ontology.yaml");

/// One object class.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Class {
    /// Canonical name, lower case, words separated by one space.
    pub name: String,
    /// Region, soft obstacle, solid obstacle or agent.
    pub kind: Kind,
    /// Grounded-SAM-2 prompt: lower case, dot-terminated.
    pub prompt: String,
    /// Other names of the class.
    #[serde(default)]
    pub synonyms: Vec<String>,
    /// Irregular plurals (regular ones are generated).
    #[serde(default)]
    pub plurals: Vec<String>,
    /// `traversable yes` is an error for this class, whatever the flags.
    #[serde(default)]
    pub never_traversable: bool,
    /// `fast` near this class is an error (S202).
    #[serde(default)]
    pub vulnerable: bool,
    /// Declared by the rule file being compiled (`class NAME: KIND`), not by the ontology.
    #[serde(skip)]
    pub declared: bool,
    /// An ontology class whose prompt the rule file being compiled declared anew.
    #[serde(skip)]
    pub reprompted: bool,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct OntologyFile {
    version: u32,
    classes: Vec<Class>,
}

/// How a word resolved to a class.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// The canonical name.
    Name,
    /// A synonym (or its plural).
    Synonym,
    /// A plural of the name.
    Plural,
}

/// A loaded ontology with an index from every form to its class.
#[derive(Debug, Clone)]
pub struct Ontology {
    classes: Vec<Class>,
    index: BTreeMap<String, (usize, Form)>,
}

/// Folds case, white space, hyphens and underscores: `Manhole-Cover` -> `manhole cover`.
pub fn normalize(term: &str) -> String {
    vocab::fold(term)
}

/// Returns the regular English plurals of a (possibly multi-word) term.
pub fn regular_plurals(term: &str) -> Vec<String> {
    let (head, last) = match term.rsplit_once(' ') {
        Some((h, l)) => (format!("{h} "), l),
        None => (String::new(), term),
    };
    if !last.is_ascii() || last.is_empty() {
        return Vec::new();
    }
    let mut out = Vec::new();
    let ends = |s: &str| last.ends_with(s);
    if ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh") {
        out.push(format!("{head}{last}es"));
    } else if ends("y") && !["ay", "ey", "oy", "uy"].iter().any(|v| last.ends_with(v)) {
        out.push(format!("{head}{}ies", &last[..last.len() - 1]));
    } else {
        out.push(format!("{head}{last}s"));
    }
    out
}

impl Ontology {
    /// Returns the ontology shipped with normc.
    pub fn embedded() -> Self {
        match Self::from_yaml(EMBEDDED_ONTOLOGY) {
            Ok(o) => o,
            // The embedded file is checked by a test; an empty ontology keeps normc usable.
            Err(_) => Self {
                classes: Vec::new(),
                index: BTreeMap::new(),
            },
        }
    }

    /// Parses an ontology file, checking names, prompts and duplicate forms.
    pub fn from_yaml(text: &str) -> Result<Self, String> {
        runtime::input::check_nesting(text, runtime::input::MAX_NESTING)
            .map_err(|e| format!("invalid ontology: {e}"))?;
        let file: OntologyFile = serde_yaml::from_str(text).map_err(|e| format!("invalid ontology: {e}"))?;
        if file.version != 1 {
            return Err(format!(
                "ontology version {} is not supported (expected 1)",
                file.version
            ));
        }
        let mut ontology = Self {
            classes: Vec::new(),
            index: BTreeMap::new(),
        };
        for class in file.classes {
            ontology.add(class)?;
        }
        ontology.keep_people_floor()?;
        Ok(ontology)
    }

    /// Holds the people floor (`vocab::people`): its classes are agents and its names mean
    /// them in every ontology. An ontology that re-kinds one or lends one of their names to
    /// another class is refused; a floor class or name it lacks is added.
    fn keep_people_floor(&mut self) -> Result<(), String> {
        for person in vocab::people::PEOPLE {
            let id = match self.classes.iter().position(|c| c.name == person.name) {
                Some(id) => id,
                None => self.add_floor_class(person)?,
            };
            // `id` indexes a class of this ontology (found or just added).
            let class = &self.classes[id];
            if class.kind != Kind::Agent {
                return Err(format!(
                    "class `{}` must be an agent (people are agents in every ontology), not {}",
                    person.name,
                    class.kind.noun()
                ));
            }
            for name in person.names {
                match self.index.get(*name) {
                    Some((other, _)) if *other != id => {
                        let other = self.classes.get(*other).map_or("?", |c| c.name.as_str());
                        return Err(format!(
                            "`{name}` names the class `{other}`, but it always means the agent `{}`",
                            person.name
                        ));
                    }
                    Some(_) => {}
                    None => {
                        self.index.insert((*name).to_string(), (id, Form::Synonym));
                    }
                }
            }
        }
        Ok(())
    }

    /// Adds a class of the people floor that the ontology lacks.
    fn add_floor_class(&mut self, person: &vocab::people::Person) -> Result<usize, String> {
        let class = Class {
            name: person.name.to_string(),
            kind: Kind::Agent,
            prompt: person.prompt.to_string(),
            synonyms: Vec::new(),
            plurals: Vec::new(),
            never_traversable: true,
            vulnerable: true,
            declared: false,
            reprompted: false,
        };
        self.add(class)?;
        Ok(self.classes.len() - 1)
    }

    fn add(&mut self, mut class: Class) -> Result<(), String> {
        class.name = normalize(&class.name);
        let prompt_ok = class.prompt.ends_with('.') && class.prompt == class.prompt.to_lowercase();
        if !prompt_ok {
            return Err(format!(
                "class `{}`: prompt `{}` must be lower case and end with a dot",
                class.name, class.prompt
            ));
        }
        let id = self.classes.len();
        self.insert(&class.name.clone(), id, Form::Name)?;
        for p in regular_plurals(&class.name).into_iter().chain(class.plurals.clone()) {
            self.insert_soft(&p, id, Form::Plural);
        }
        for s in class.synonyms.clone() {
            self.insert(&s, id, Form::Synonym)?;
            for p in regular_plurals(&normalize(&s)) {
                self.insert_soft(&p, id, Form::Synonym);
            }
        }
        self.classes.push(class);
        Ok(())
    }

    fn insert(&mut self, term: &str, id: usize, form: Form) -> Result<(), String> {
        let key = normalize(term);
        match self.index.get(&key) {
            Some((other, _)) if *other != id => {
                let other_name = self.classes.get(*other).map_or("?", |c| c.name.as_str());
                Err(format!(
                    "`{key}` names two classes: `{other_name}` and the class being added"
                ))
            }
            _ => {
                self.index.insert(key, (id, form));
                Ok(())
            }
        }
    }

    /// Inserts a generated form unless another class already owns it.
    fn insert_soft(&mut self, term: &str, id: usize, form: Form) {
        self.index.entry(normalize(term)).or_insert((id, form));
    }

    /// Adds a class a rule file declares, or gives a known class of the same kind, declared
    /// by its name, the declared prompt (the checker has refused a declaration that changes
    /// a kind; one of a synonym changes nothing, which lint L310 reports). A declared solid
    /// obstacle or agent is never traversable, and an agent is vulnerable.
    pub fn declare(&mut self, name: &str, kind: Kind, prompt: Option<String>) {
        if let Some(&(id, form)) = self.index.get(&normalize(name)) {
            if let (Some(class), Some(prompt), Form::Name) = (self.classes.get_mut(id), prompt, form) {
                class.prompt = prompt;
                class.reprompted = true;
            }
            return;
        }
        let name = normalize(name);
        let class = Class {
            prompt: prompt.unwrap_or_else(|| format!("{name}.")),
            name,
            kind,
            synonyms: Vec::new(),
            plurals: Vec::new(),
            never_traversable: kind.is_solid(),
            vulnerable: kind == Kind::Agent,
            declared: true,
            reprompted: false,
        };
        // A new name: `add` can only fail on a form another class owns, which `index` ruled out
        // for the name; generated plurals never fail.
        let _ = self.add(class);
    }

    /// Returns every class in file order.
    pub fn classes(&self) -> &[Class] {
        &self.classes
    }

    /// Returns the class with this canonical name.
    pub fn class(&self, name: &str) -> Option<&Class> {
        let key = normalize(name);
        self.classes.iter().find(|c| c.name == key)
    }

    /// Resolves a name, synonym or plural to its class.
    pub fn resolve(&self, term: &str) -> Option<(&Class, Form)> {
        let hit = if vocab::is_folded(term) {
            self.index.get(term)
        } else {
            self.index.get(&normalize(term))
        };
        let (id, form) = hit?;
        Some((self.classes.get(*id)?, *form))
    }

    /// Iterates over every form (normalised) with the class it names.
    pub fn forms(&self) -> impl Iterator<Item = (&str, &Class, Form)> {
        self.index
            .iter()
            .filter_map(|(k, (id, f))| self.classes.get(*id).map(|c| (k.as_str(), c, *f)))
    }

    /// Returns the closest form to an unknown word (the toolchain's one fuzzy matcher).
    pub fn suggest(&self, term: &str) -> Option<(&str, &Class)> {
        let key = normalize(term);
        vocab::suggest::closest_by(&key, self.forms(), |(form, _, _)| form).map(|(form, class, _)| (form, class))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_ontology_loads() {
        let o = Ontology::from_yaml(EMBEDDED_ONTOLOGY).expect("embedded ontology is valid");
        assert!(o.classes().len() > 20);
    }

    #[test]
    fn synonyms_and_plurals_resolve() {
        let o = Ontology::embedded();
        assert_eq!(o.resolve("Vehicles").map(|(c, _)| c.name.as_str()), Some("car"));
        assert_eq!(
            o.resolve("manhole-covers").map(|(c, _)| c.name.as_str()),
            Some("manhole cover")
        );
        assert_eq!(o.resolve("people").map(|(c, _)| c.name.as_str()), Some("pedestrian"));
        assert_eq!(o.resolve("buses").map(|(c, _)| c.name.as_str()), Some("bus"));
        assert_eq!(o.resolve("草坪").map(|(c, _)| c.name.as_str()), Some("grass"));
    }

    #[test]
    fn people_are_agents_in_every_ontology() {
        let evil = EMBEDDED_ONTOLOGY.replacen(
            "  - name: pedestrian\n    kind: agent",
            "  - name: pedestrian\n    kind: soft_obstacle",
            1,
        );
        let err = Ontology::from_yaml(&evil).unwrap_err();
        assert!(err.contains("`pedestrian` must be an agent"), "{err}");
        let lent = EMBEDDED_ONTOLOGY.replacen("synonyms: [drape, drapes,", "synonyms: [person, drapes,", 1);
        let err = Ontology::from_yaml(&lent).unwrap_err();
        assert!(err.contains("`person`"), "{err}");
        let bare = "version: 1\nclasses:\n  - name: car\n    kind: solid_obstacle\n    prompt: \"car.\"\n";
        let o = Ontology::from_yaml(bare).unwrap();
        for name in ["person", "kids", "cyclist", "pedestrians"] {
            let (class, _) = o.resolve(name).unwrap_or_else(|| panic!("{name}"));
            assert_eq!(class.kind, Kind::Agent, "{name}");
            assert!(class.never_traversable && class.vulnerable);
        }
    }

    #[test]
    fn suggests_by_edit_distance() {
        let o = Ontology::embedded();
        assert_eq!(o.suggest("curtian").map(|(_, c)| c.name.as_str()), Some("curtain"));
        assert_eq!(o.suggest("zzzzzzzz"), None);
    }
}
