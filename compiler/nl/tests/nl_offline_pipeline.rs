//! The natural-language pipeline end to end with the offline parser: instruction file
//! -> sentences -> generated rules -> checker, with diagnostics mapped back onto the
//! sentences they came from.

use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use grammar::ast::Scope;
use nl::{emit, instructions, pipeline, Backend, OfflineParser};
use proptest::prelude::*;

fn ctx() -> Context {
    Context::embedded()
}

fn run(text: &str) -> pipeline::Output {
    pipeline::run(&Source::new("rules.txt", text), &mut OfflineParser::default(), &ctx())
}

const PAPER: &str = "\
# campus rules from the paper
[offline]
keep right when walking on the road
avoid entering the grass
Pass the car on the left
bypass the manhole cover from the left

[online]
slow down near the car
pass through the curtain
";

#[test]
fn paper_instructions_compile_to_a_program() {
    let out = run(PAPER);
    assert!(!out.has_errors(), "{:#?}", out.diagnostics);
    assert!(out.program().is_some());
    insta::assert_snapshot!("paper_dsl", out.dsl.text);
    insta::assert_snapshot!("paper_tuples", emit::tuples(&out.results));
}

#[test]
fn unsafe_sentence_is_refused_by_the_checker_on_its_own_span() {
    let text = "avoid the grass\n[online]\ndrive through the pedestrians\n";
    let out = run(text);
    let unsafe_result = &out.results[1];
    assert!(unsafe_result.rules.is_empty(), "refused sentences keep no rule");
    let s201 = unsafe_result
        .diagnostics
        .iter()
        .find(|d| d.code == "S201")
        .expect("S201 on the sentence");
    let span = s201.primary_span().unwrap();
    assert_eq!(&text[span.start..span.end], "drive through the pedestrians");
    assert!(s201
        .help
        .as_deref()
        .unwrap_or("")
        .contains("online pedestrian: traversable yes"));
    assert_eq!(out.results[0].rules.len(), 1, "the other sentence keeps its rule");
    assert!(out.has_errors());
    assert!(out.program().is_none());
    let line = emit::tuples_line(unsafe_result);
    assert!(
        line.contains(r#""rules":[]"#) && line.contains(r#""code":"S201""#),
        "{line}"
    );
}

#[test]
fn unmapped_words_are_labelled_in_the_file() {
    let text = "keep right on the road\nfrobnicate the grass\n";
    let out = run(text);
    let d = &out.results[1].diagnostics[0];
    assert_eq!(d.code, "T402");
    assert!(d.message.contains("`frobnicate`"), "{}", d.message);
    let word = d.labels[1].span;
    assert_eq!(&text[word.start..word.end], "frobnicate");
    assert!(out.program().is_none());
}

#[test]
fn out_of_scope_sentences_warn_and_the_rest_compiles() {
    let out = run("go to the kitchen\navoid the grass\n");
    assert_eq!(out.results[0].diagnostics[0].code, "T403");
    assert!(!out.has_errors());
    assert!(out.program().is_some());
    assert!(out.dsl.text.starts_with("# no rule (T403): go to the kitchen\n"));
}

#[test]
fn header_problems_reach_the_output() {
    let out = run("[onlin]\nslow down near the car\n");
    assert_eq!(out.diagnostics[0].code, "T401");
    assert!(out.has_errors());
}

#[test]
fn the_parser_follows_the_context_ontology() {
    let yaml = "version: 1\nclasses:\n  - name: gazebo\n    kind: region\n    prompt: \"gazebo.\"\n";
    let ctx = Context {
        ontology: Ontology::from_yaml(yaml).unwrap(),
        options: Options::default(),
    };
    let file = instructions::split("avoid the gazebo\nslow down near the car\n");
    let results = OfflineParser::default().parse(&file.instructions, &ctx);
    assert_eq!(results[0].rules[0].object.as_deref(), Some("gazebo"));
    // `car` is not in this ontology: it becomes a new object, with a warning.
    assert_eq!(results[1].rules[0].object.as_deref(), Some("car"));
    assert_eq!(results[1].diagnostics[0].code, "T412");
}

#[test]
fn misspellings_are_noted_and_pointed_at() {
    let p = OfflineParser::default();
    let r = p.parse_sentence("go through the curtian", Scope::Online);
    assert_eq!(r.rules[0].object.as_deref(), Some("curtain"));
    assert_eq!(r.rules[0].scope, vocab::Scope::Online);
    let note = &r.diagnostics[0];
    assert_eq!(note.code, "T407");
    assert_eq!(note.primary_span().map(|s| (s.start, s.end)), Some((15, 22)));
}

#[test]
fn sides_follow_the_direction_of_travel() {
    let p = OfflineParser::default();
    let side = |s: &str| p.parse_sentence(s, Scope::Offline).rules.first().and_then(|t| t.side);
    assert_eq!(side("pass the car on the left").map(|s| s.word()), Some("left"));
    assert_eq!(side("keep the car on your left").map(|s| s.word()), Some("right"));
    assert_eq!(side("don't pass the bus on the right").map(|s| s.word()), Some("left"));
    assert_eq!(side("avoid the left side of the road").map(|s| s.word()), Some("right"));
    assert_eq!(
        side("avoid the manhole cover on the left").map(|s| s.word()),
        Some("left")
    );
}

const SALAD: &[&str] = &[
    "avoid",
    "the",
    "car",
    "left",
    "not",
    "and",
    ",",
    "slowly",
    "keep",
    "your",
    "grass",
    "through",
    "on",
    "stay",
    "middle",
    "草坪",
    "不要",
    "靠右",
    "road",
    "everything",
    "stop",
];

proptest! {
    #[test]
    fn never_panics_and_never_mixes_rules_with_errors(s in "\\PC{0,80}") {
        let r = OfflineParser::default().parse_sentence(&s, Scope::Offline);
        let errors = r.diagnostics.iter().any(grammar::Diagnostic::is_error);
        prop_assert!(!errors || r.rules.is_empty());
    }

    #[test]
    fn word_salad_never_panics(words in prop::collection::vec(prop::sample::select(SALAD.to_vec()), 0..12)) {
        let s = words.join(" ");
        let r = OfflineParser::default().parse_sentence(&s, Scope::Offline);
        prop_assert!(r.rules.is_empty() || !r.diagnostics.iter().any(grammar::Diagnostic::is_error));
    }
}
