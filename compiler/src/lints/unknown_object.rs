//! L301 unknown-object: a rule names a class the ontology does not know.
//!
//! What it does: reports every rule whose target resolves to no class, name,
//! synonym or plural of the ontology, with a did-you-mean by edit distance.
//! Why: an unknown class cannot be grounded reliably and is compiled as a solid
//! obstacle (the safe default), which is rarely what a typo meant. Under `--strict`
//! it is an error.
//! Example: `curtian: traversable yes` -> "unknown object `curtian`", help "did you
//! mean `curtain`?".

use super::{Lint, LintInput};
use crate::model::TargetRef;
use grammar::{Diagnostic, Severity};

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L301",
    name: "unknown-object",
    summary: "a rule names an object class the ontology does not know",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let severity = if input.ctx.options.strict {
        Severity::Error
    } else {
        Severity::Warning
    };
    let mut out = Vec::new();
    for rule in &input.checked.rules {
        let TargetRef::Class { known: false, name, .. } = &rule.target else {
            continue;
        };
        let written = Some(input.source.slice(rule.target_span))
            .filter(|w| !w.is_empty())
            .unwrap_or(name);
        let diag = Diagnostic::new(
            "L301",
            severity,
            format!("unknown object `{written}`"),
            rule.target_span,
            "not in the ontology",
        );
        out.push(diag.with_help(help(input, written)));
    }
    out
}

fn help(input: &LintInput, written: &str) -> String {
    let lookalikes = vocab::text::lookalikes(written);
    if !lookalikes.is_empty() {
        let letters: Vec<String> = lookalikes.iter().map(vocab::text::Lookalike::describe).collect();
        let latin = vocab::text::delookalike(written);
        let ontology = &input.ctx.ontology;
        let meant = match ontology.resolve(&latin).map(|(c, _)| c.name.as_str()) {
            Some(_) => format!("; did you mean `{latin}`?"),
            None => match ontology.suggest(&latin) {
                Some((form, _)) => format!("; did you mean `{form}`?"),
                None => format!("; in Latin letters it reads `{latin}`"),
            },
        };
        return format!("`{written}` contains {}{meant}", letters.join(" and "));
    }
    match input.ctx.ontology.suggest(written) {
        Some((form, class)) if form == class.name => format!("did you mean `{form}`?"),
        Some((form, class)) => format!("did you mean `{form}` (class `{}`)?", class.name),
        None => "it is compiled as a solid obstacle; add the class to the ontology to give it a kind and a prompt"
            .to_string(),
    }
}
