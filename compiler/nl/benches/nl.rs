//! Throughput of the offline natural-language parser (target: 20,000 instructions per
//! second or more) on the corpus instructions, and of the whole pipeline (split,
//! parse, generate rules, compile) on an instruction file made of them.

use compiler::model::Context;
use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use nl::{corpus, instructions, pipeline, Backend, OfflineParser};
use std::path::PathBuf;

fn ctx() -> Context {
    Context::embedded()
}

fn corpus_entries() -> Vec<corpus::CorpusEntry> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/corpus/instructions.yaml");
    corpus::load(path).unwrap_or_default()
}

fn offline_parser(c: &mut Criterion) {
    let entries = corpus_entries();
    let file = instructions::split(&corpus::source(&entries).text);
    let ctx = ctx();
    let mut parser = OfflineParser::default();
    let mut group = c.benchmark_group("nl");
    group.throughput(Throughput::Elements(file.instructions.len() as u64));
    group.bench_function("offline_parse_corpus", |b| {
        b.iter(|| black_box(parser.parse(black_box(&file.instructions), &ctx)))
    });
    let source = corpus::source(&entries);
    group.bench_function("pipeline_corpus_file", |b| {
        b.iter(|| black_box(pipeline::run(black_box(&source), &mut parser, &ctx)))
    });
    group.finish();
}

criterion_group!(benches, offline_parser);
criterion_main!(benches);
