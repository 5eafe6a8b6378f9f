//! An object the ontology does not know, from an instruction through a class declaration
//! into the program and its grounding prompt: a back end that says what the object is
//! (`kind`) makes the generated rule file declare it.

use compiler::model::{Context, Source};
use nl::{Backend, Instruction, SentenceResult, Tuple};
use vocab::{Kind, Scope, Traversable};

/// A back end that answers every sentence with the rules it was given.
struct Scripted(Vec<Vec<Tuple>>);

impl Backend for Scripted {
    fn name(&self) -> String {
        "scripted".into()
    }

    fn parse(&mut self, instructions: &[Instruction], _: &Context) -> Vec<SentenceResult> {
        instructions
            .iter()
            .zip(self.0.iter())
            .map(|(i, rules)| SentenceResult {
                instruction: i.clone(),
                rules: rules.clone(),
                diagnostics: Vec::new(),
            })
            .collect()
    }
}

fn tuple(object: &str, traversable: Option<Traversable>, kind: Option<Kind>) -> Tuple {
    Tuple {
        object: Some(object.into()),
        side: None,
        speed: None,
        traversable,
        scope: Scope::Offline,
        kind,
    }
}

fn ctx() -> Context {
    Context::embedded()
}

#[test]
fn a_declared_unknown_object_reaches_the_program_and_the_prompt() {
    let text = "drive through the bead strings\nstay off the cobblestones\nand off the cobblestones again\n";
    let mut backend = Scripted(vec![
        vec![tuple("bead strings", Some(Traversable::Yes), Some(Kind::SoftObstacle))],
        vec![tuple("cobblestones", Some(Traversable::No), Some(Kind::Region))],
        vec![tuple("cobblestones", Some(Traversable::No), Some(Kind::Region))],
    ]);
    let out = nl::pipeline::run(&Source::new("i.txt", text), &mut backend, &ctx());
    let dsl = out.accepted_dsl();
    assert_eq!(
        dsl.matches("class cobblestones: region").count(),
        1,
        "declared once: {dsl}"
    );
    assert!(dsl.contains("class bead strings: soft obstacle"), "{dsl}");
    let program = out
        .program()
        .expect("compiles: a declared soft obstacle may be traversable");
    let classes = &program.vocabulary.classes;
    let beads = classes
        .iter()
        .find(|c| c.name == "bead strings")
        .expect("in the vocabulary");
    assert_eq!((beads.kind, beads.named), (Kind::SoftObstacle, true));
    assert!(
        program.vocabulary.prompt.contains("bead strings."),
        "{}",
        program.vocabulary.prompt
    );
    assert!(
        program.vocabulary.prompt.contains("cobblestones."),
        "{}",
        program.vocabulary.prompt
    );
}

#[test]
fn an_undeclared_unknown_object_is_never_made_traversable() {
    let mut backend = Scripted(vec![vec![tuple("bead strings", Some(Traversable::Yes), None)]]);
    let out = nl::pipeline::run(
        &Source::new("i.txt", "drive through the bead strings\n"),
        &mut backend,
        &ctx(),
    );
    assert!(out.program().is_none());
    let d = out.diagnostics.iter().find(|d| d.code == "S201").expect("S201");
    assert!(
        d.help
            .as_deref()
            .is_some_and(|h| h.contains("class bead strings: soft obstacle")),
        "{d:?}"
    );
    let dsl = out.accepted_dsl();
    assert!(
        dsl.lines().any(|l| l.starts_with("# no rule (") && l.contains("S201")),
        "{dsl}"
    );
}

#[test]
fn a_kind_given_for_a_known_class_is_the_ontologys() {
    // A back end that calls a pedestrian a soft obstacle does not get to declare it so.
    let mut backend = Scripted(vec![vec![tuple(
        "pedestrian",
        Some(Traversable::Yes),
        Some(Kind::SoftObstacle),
    )]]);
    let out = nl::pipeline::run(&Source::new("i.txt", "walk through the people\n"), &mut backend, &ctx());
    assert!(out.program().is_none());
    assert!(out.diagnostics.iter().any(|d| d.code == "S201"));
    assert!(!out.accepted_dsl().contains("class pedestrian"));
}
