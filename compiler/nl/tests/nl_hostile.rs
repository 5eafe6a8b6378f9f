//! Instruction files from anywhere: no text may make the offline front end, the checker or
//! the rendering of its diagnostics panic (the fuzz target `instructions` runs it at length).

use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use compiler::render::{render, ErrorFormat};
use nl::offline::OfflineParser;
use proptest::prelude::*;

fn run(text: &str) {
    let ctx = Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    };
    let source = Source::new("any.txt", text);
    let mut parser = OfflineParser::new(&ctx.ontology);
    let out = nl::pipeline::run(&source, &mut parser, &ctx);
    for format in ErrorFormat::ALL {
        let _ = render(&out.diagnostics, &source, *format, false);
    }
    let dsl = out.accepted_dsl();
    // The rule file the front end writes always parses back.
    assert!(grammar::parse(&dsl).diagnostics.iter().all(|d| !d.is_error()), "{dsl}");
}

/// Words an instruction may be made of, hostile ones included.
fn word() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("avoid".to_string()),
        Just("not".to_string()),
        Just("the".to_string()),
        Just("grass".to_string()),
        Just("pedestrians".to_string()),
        Just("left".to_string()),
        Just("slowly".to_string()),
        Just("through".to_string()),
        Just("[online]".to_string()),
        Just("\n".to_string()),
        Just("#".to_string()),
        Just("\"".to_string()),
        Just("草坪".to_string()),
        Just("\u{1b}]0;x\u{7}".to_string()),
        Just("\r".to_string()),
        "\\PC{1,12}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn any_text_goes_through_the_front_end(text in "\\PC{0,300}") {
        run(&text);
    }

    #[test]
    fn any_words_go_through_the_front_end(words in proptest::collection::vec(word(), 0..30)) {
        run(&words.join(" "));
    }
}
