//! Fuzzes the natural-language front end with the offline parser: no instruction file
//! may make splitting, parsing, compiling or rendering the diagnostics panic.
#![no_main]

use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use libfuzzer_sys::fuzz_target;
use nl::offline::OfflineParser;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let ctx = Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    };
    let source = Source::new("fuzz.txt", text);
    let mut parser = OfflineParser::new(&ctx.ontology);
    let out = nl::pipeline::run(&source, &mut parser, &ctx);
    let _ = compiler::render::render(&out.diagnostics, &source, compiler::render::ErrorFormat::Human, false);
    let _ = out.accepted_dsl();
});
