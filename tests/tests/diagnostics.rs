//! The rendered diagnostics of every invalid fixture, in the stable colourless theme.

use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use compiler::render::{render, ErrorFormat};
use std::path::Path;

#[test]
fn every_invalid_fixture_renders_stably() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/invalid");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("fixtures/invalid")
        .flatten()
        .filter_map(|e| e.file_name().to_str().map(str::to_string))
        .filter(|n| n.ends_with(".norm"))
        .collect();
    names.sort();
    assert!(!names.is_empty());
    let ctx = Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    };
    for name in names {
        let text = std::fs::read_to_string(dir.join(&name)).expect("readable");
        let source = Source::new(format!("tests/fixtures/invalid/{name}"), text);
        let compilation = compiler::compile::compile(&source, &ctx);
        assert!(!compilation.diagnostics.is_empty(), "{name} reports something");
        let human = render(&compilation.diagnostics, &source, ErrorFormat::Human, false);
        assert!(!human.contains('\u{1b}'), "{name}: no colour codes");
        insta::assert_snapshot!(format!("rendered_{}", name.trim_end_matches(".norm")), human);
    }
}
