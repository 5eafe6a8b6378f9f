//! Class declarations: `class bead curtain: soft obstacle, prompt "bead curtain."` says
//! what an object the ontology does not know is (E130-E133).
//!
//! Declarations extend the ontology for the file they are in, before any rule is
//! resolved, so a rule about a declared class is checked by its kind (a soft obstacle may
//! be stated traversable, a region may be kept to) and the program's grounding prompt asks
//! for it. A declaration may not change what the ontology says: a class it knows keeps its
//! kind (people stay agents), and a declaration of a known class with the same kind only
//! gives it another prompt.

use crate::ontology::Ontology;
use grammar::ast::ClassDecl;
use grammar::{Diagnostic, File, Span};
use vocab::Kind;

/// Returns the ontology with the file's declarations added, and their diagnostics.
pub fn declare(file: &File, ontology: &Ontology) -> (Ontology, Vec<Diagnostic>) {
    let mut out = ontology.clone();
    let mut diags = Vec::new();
    let mut seen: Vec<(String, Span)> = Vec::new();
    for (decl, _) in file.classes() {
        let name = vocab::fold(&decl.name.node);
        if let Some((_, first)) = seen.iter().find(|(n, _)| *n == name) {
            diags.push(declared_twice(decl, *first));
            continue;
        }
        seen.push((name.clone(), decl.name.span));
        let Some(kind) = Kind::from_phrase(&decl.kind.node) else {
            diags.push(unknown_kind(decl));
            continue;
        };
        if let Some(d) = check_prompt(decl) {
            diags.push(d);
            continue;
        }
        let prompt = decl.prompt.as_ref().map(|p| p.node.clone());
        if let Some((class, _)) = ontology.resolve(&name) {
            if class.kind != kind {
                diags.push(changes_kind(decl, &class.name, class.kind, kind));
                continue;
            }
        }
        out.declare(&name, kind, prompt);
    }
    (out, diags)
}

fn declared_twice(decl: &ClassDecl, first: Span) -> Diagnostic {
    Diagnostic::error(
        "E132",
        format!("class `{}` is declared twice", decl.name.node),
        decl.name.span,
        "declared again here",
    )
    .with_label(first, "first declared here")
    .with_help("keep one declaration")
}

fn unknown_kind(decl: &ClassDecl) -> Diagnostic {
    let phrases: Vec<&str> = Kind::ALL.iter().map(|k| k.phrase()).collect();
    let diag = Diagnostic::error(
        "E130",
        format!("unknown kind `{}`", decl.kind.node),
        decl.kind.span,
        "not a kind",
    );
    let list = "a kind is `region`, `soft obstacle`, `solid obstacle` or `agent`";
    match vocab::suggest::closest(&decl.kind.node, phrases.iter().copied()) {
        Some(s) => diag.with_help(format!("did you mean `{s}`? {list}")),
        None => diag.with_help(list),
    }
}

fn check_prompt(decl: &ClassDecl) -> Option<Diagnostic> {
    let prompt = decl.prompt.as_ref()?;
    let text = &prompt.node;
    let fine = text.ends_with('.') && *text == text.to_lowercase() && text.trim().len() > 1;
    (!fine).then(|| {
        let fixed = format!("{}.", text.trim().trim_end_matches('.').to_lowercase());
        Diagnostic::error(
            "E133",
            format!("prompt `{text}` must be lower case and end with a dot"),
            prompt.span,
            "as Grounded-SAM-2 prompts are written",
        )
        .with_help(format!("write `prompt \"{fixed}\"`"))
    })
}

fn changes_kind(decl: &ClassDecl, known: &str, was: Kind, asked: Kind) -> Diagnostic {
    let what = if known == vocab::fold(&decl.name.node) {
        format!("`{known}`")
    } else {
        format!("`{}` (class `{known}`)", decl.name.node)
    };
    Diagnostic::error(
        "E131",
        format!("{what} is {} in the ontology, not {}", was.noun(), asked.noun()),
        decl.kind.span,
        "a declaration cannot change the ontology's kind",
    )
    .with_help(format!(
        "declare only classes the ontology does not know; to change `{known}`, edit the ontology (`--ontology FILE`)"
    ))
}
