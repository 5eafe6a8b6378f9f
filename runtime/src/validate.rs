//! Invariants of a layer program, checked when it is loaded and when a runtime is built.

use crate::labels::fold;
use crate::program::{ObjectRule, Program, ProgramError, Vocabulary, PROGRAM_FORMAT, PROGRAM_VERSION};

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
        validate_objects(self)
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
    Ok(())
}
