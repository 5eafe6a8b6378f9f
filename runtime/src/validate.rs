//! Invariants of a layer program, checked when it is loaded and when a runtime is built.

use crate::labels::fold;
use crate::program::{
    ObjectRule, Program, ProgramError, SemanticOp, Vocabulary, VocabularyEntry, PROGRAM_FORMAT, PROGRAM_VERSION,
};

impl Program {
    /// Checks every invariant the runtime relies on; the first broken one is reported.
    pub fn validate(&self) -> Result<(), ProgramError> {
        if self.format != PROGRAM_FORMAT {
            return Err(ProgramError::Format(self.format.clone()));
        }
        if self.version != PROGRAM_VERSION {
            return Err(ProgramError::Version(self.version));
        }
        self.params.validate().map_err(|v| invalid(v.message))?;
        validate_vocabulary(&self.vocabulary)?;
        validate_people(&self.vocabulary)?;
        validate_objects(self)
    }
}

impl Program {
    /// Adds the classes of the people floor (`vocab::people`) that the vocabulary lacks,
    /// so that a detected person is an agent even in a program written without one.
    pub fn with_people_floor(mut self) -> Program {
        for person in vocab::people::PEOPLE {
            let known = self.vocabulary.classes.iter().any(|e| {
                std::iter::once(&e.name)
                    .chain(&e.labels)
                    .any(|n| vocab::people::person(&fold(n)).is_some_and(|p| p.name == person.name))
            });
            if known {
                continue;
            }
            let mut labels: Vec<String> = person.names.iter().map(|n| n.to_string()).collect();
            labels.push(person.name.to_string());
            labels.sort();
            self.vocabulary.classes.push(VocabularyEntry {
                name: person.name.to_string(),
                kind: vocab::Kind::Agent,
                prompt: person.prompt.to_string(),
                labels,
                named: false,
            });
        }
        self.vocabulary.classes.sort_by(|a, b| a.name.cmp(&b.name));
        self
    }
}

fn invalid(message: String) -> ProgramError {
    ProgramError::Invalid(message)
}

fn validate_vocabulary(vocabulary: &Vocabulary) -> Result<(), ProgramError> {
    for (i, entry) in vocabulary.classes.iter().enumerate() {
        if entry.name.trim().is_empty() {
            return Err(invalid(format!("vocabulary class {i} has an empty name")));
        }
        if let Some(other) = vocabulary.classes.iter().take(i).find(|o| o.name == entry.name) {
            return Err(invalid(format!("vocabulary class `{}` appears twice", other.name)));
        }
    }
    check_label_collisions(vocabulary)
}

/// Rejects a detector label that two classes claim (after folding).
fn check_label_collisions(vocabulary: &Vocabulary) -> Result<(), ProgramError> {
    let mut seen: Vec<(String, &str)> = Vec::new();
    for entry in &vocabulary.classes {
        let names = std::iter::once(&entry.name).chain(entry.labels.iter());
        let mut own: Vec<String> = names.map(|l| fold(l)).collect();
        own.sort();
        own.dedup();
        for label in own {
            if let Some((_, owner)) = seen.iter().find(|(l, _)| *l == label) {
                return Err(invalid(format!(
                    "label `{label}` resolves to both `{owner}` and `{}`",
                    entry.name
                )));
            }
            seen.push((label, entry.name.as_str()));
        }
    }
    Ok(())
}

fn validate_objects(program: &Program) -> Result<(), ProgramError> {
    for (i, rule) in program.objects.iter().enumerate() {
        let here = |m: String| invalid(format!("objects[{i}] (`{}`): {m}", rule.class));
        if program.objects.iter().take(i).any(|o| o.class == rule.class) {
            return Err(here("the class has two rules".into()));
        }
        validate_rule(rule, program).map_err(here)?;
    }
    Ok(())
}

fn validate_rule(rule: &ObjectRule, program: &Program) -> Result<(), String> {
    let entry = program.vocabulary.classes.iter().find(|e| e.name == rule.class);
    let entry = entry.ok_or_else(|| "the class is not in the vocabulary".to_string())?;
    if entry.kind != rule.kind {
        return Err(format!(
            "kind `{}` differs from the vocabulary's `{}`",
            rule.kind.word(),
            entry.kind.word()
        ));
    }
    if !entry.named {
        return Err("the vocabulary says no rule names the class".to_string());
    }
    let stated_yes = matches!(rule.semantic, SemanticOp::Stated { value: true, .. });
    if stated_yes && rule.kind.is_solid() {
        return Err(format!(
            "{} can never be traversable (`traversable yes` on it would free its box)",
            rule.kind.noun()
        ));
    }
    Ok(())
}

/// Refuses a vocabulary that lets a name of the people floor mean anything but an agent.
fn validate_people(vocabulary: &Vocabulary) -> Result<(), ProgramError> {
    for entry in &vocabulary.classes {
        let names = std::iter::once(&entry.name).chain(&entry.labels);
        let person = names.filter_map(|n| vocab::people::person(&fold(n))).next();
        if let Some(person) = person.filter(|_| entry.kind != vocab::Kind::Agent) {
            return Err(invalid(format!(
                "vocabulary class `{}` ({}) claims a name of `{}`, which is always an agent",
                entry.name,
                entry.kind.phrase(),
                person.name
            )));
        }
    }
    Ok(())
}
