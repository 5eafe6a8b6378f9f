//! `normc explain rules.txt`: sentence -> rule -> layers, over hand-made sentence
//! results and the rule file generated from them, compiled for real.

use compiler::compile::compile;
use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use grammar::ast::Scope;
use grammar::{Diagnostic, Span};
use nl::explain::explain_sentences;
use nl::{Instruction, SentenceResult, Tuple};

const INSTRUCTIONS: &str = "\
[online]
pass the car on the left, slowly
make me a coffee
[offline]
avoid the grass
";

const GENERATED: &str = "\
online car: side left, speed slow from \"pass the car on the left, slowly\"
# no rule (T402): make me a coffee
offline grass: traversable no from \"avoid the grass\"
";

fn instruction(sentence: &str, scope: Scope) -> Instruction {
    let start = INSTRUCTIONS.find(sentence).unwrap();
    let line = INSTRUCTIONS[..start].matches('\n').count() as u32 + 1;
    Instruction {
        sentence: sentence.to_string(),
        scope,
        line,
        span: Span::new(start, start + sentence.len()),
    }
}

/// A tuple from the words of its fields, as a rule file spells them.
fn tuple(object: &str, side: Option<&str>, speed: Option<&str>, traversable: Option<&str>, scope: &str) -> Tuple {
    Tuple {
        object: Some(object.to_string()),
        side: side.map(|w| w.parse().unwrap()),
        speed: speed.map(|w| w.parse().unwrap()),
        traversable: traversable.map(|w| w.parse().unwrap()),
        scope: scope.parse().unwrap(),
        kind: None,
    }
}

fn results() -> Vec<SentenceResult> {
    let coffee = instruction("make me a coffee", Scope::Online);
    let not_a_rule = Diagnostic::warning(
        "T402",
        "`make me a coffee` is not a behavioural constraint",
        coffee.span,
        "",
    );
    vec![
        SentenceResult {
            instruction: instruction("pass the car on the left, slowly", Scope::Online),
            rules: vec![tuple("car", Some("left"), Some("slow"), None, "online")],
            diagnostics: Vec::new(),
        },
        SentenceResult {
            instruction: coffee,
            rules: Vec::new(),
            diagnostics: vec![not_a_rule],
        },
        SentenceResult {
            instruction: instruction("avoid the grass", Scope::Offline),
            rules: vec![tuple("grass", None, None, Some("no"), "offline")],
            diagnostics: Vec::new(),
        },
    ]
}

#[test]
fn sentences_rules_and_layers() {
    let ctx = Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    };
    let generated = compile(&Source::new("rules.txt (generated rules)", GENERATED), &ctx);
    assert!(!generated.has_errors(), "{:?}", generated.diagnostics);
    let out = explain_sentences(&Source::new("rules.txt", INSTRUCTIONS), &results(), &generated);
    assert!(
        out.contains("-> online car: side left, speed slow  (rules.txt (generated rules):1)"),
        "{out}"
    );
    assert!(
        out.contains("-> offline grass: traversable no  (rules.txt (generated rules):3)"),
        "{out}"
    );
    insta::assert_snapshot!(out);
}
