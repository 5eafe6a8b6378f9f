//! L310 declared-known-class: a class declaration changes nothing.
//!
//! What it does: reports `class NAME: KIND` when the ontology already knows NAME with that
//! kind, as a class or as another name of one, and the declaration gives no new prompt.
//! Why: the declaration suggests the file defines something the ontology lacks; a reader
//! may think its kind or prompt is in force when the ontology's is.
//! Example: `class lawn: region` -> "`lawn` is already known (class `grass`)".

use super::{Lint, LintInput};
use grammar::Diagnostic;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L310",
    name: "declared-known-class",
    summary: "a class declaration names a class the ontology already knows, and changes nothing",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut seen = Vec::new();
    for (decl, _) in input.file.classes() {
        // A second declaration of one name is E132.
        let name = vocab::fold(&decl.name.node);
        if seen.contains(&name) {
            continue;
        }
        seen.push(name);
        let Some((class, form)) = input.ctx.ontology.resolve(&decl.name.node) else {
            continue;
        };
        // One of another kind is E131; a new class, or a new prompt for a class declared by
        // its own name, took effect (the declaration marked the class).
        let by_name = form == crate::ontology::Form::Name;
        let took_effect = by_name && (class.declared || (class.reprompted && decl.prompt.is_some()));
        if took_effect || Some(class.kind) != vocab::Kind::from_phrase(&decl.kind.node) {
            continue;
        }
        let what = if class.name == vocab::fold(&decl.name.node) {
            format!("`{}` is already a class of the ontology", class.name)
        } else {
            format!("`{}` is already known (class `{}`)", decl.name.node, class.name)
        };
        let diag = Diagnostic::warning("L310", what, decl.name.span, "declared again");
        out.push(diag.with_help(format!(
            "drop the declaration; rules about `{}` already use the ontology's kind and prompt",
            decl.name.node
        )));
    }
    out
}
