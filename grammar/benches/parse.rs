//! Parses (and formats) a generated file of 10,000 rules.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};

/// Returns a rule file with the parameters and `rules` varied rules.
fn generated(rules: usize) -> String {
    let objects = [
        "car",
        "road",
        "manhole cover",
        "grass",
        "strip curtain",
        "pedestrian",
        "tall grass",
        "草坪",
    ];
    let fields = [
        "side left",
        "speed slow",
        "traversable no",
        "side right, speed normal",
        "side middle, speed fast",
    ];
    let mut src = String::from("# generated\nparam alpha = 3.0\nparam margin = 1.0 m\nparam speed.slow = 0.3 m/s\n\n");
    for i in 0..rules {
        let scope = ["", "online ", "offline "][i % 3];
        let object = objects[i % objects.len()];
        let field = fields[i % fields.len()];
        src.push_str(&format!("{scope}{object}_{i}: {field}"));
        if i % 4 == 0 {
            src.push_str(" from \"keep right when walking on the road\"");
        }
        if i % 5 == 0 {
            src.push_str("  # note");
        }
        src.push('\n');
    }
    src
}

fn bench_parse(c: &mut Criterion) {
    let src = generated(10_000);
    assert!(grammar::parse(&src).diagnostics.is_empty());
    let mut group = c.benchmark_group("grammar");
    group.throughput(Throughput::Bytes(src.len() as u64));
    group.bench_function("parse 10k rules", |b| b.iter(|| grammar::parse(black_box(&src))));
    group.bench_function("format_source 10k rules", |b| {
        b.iter(|| grammar::format::format_source(black_box(&src)))
    });
    group.finish();
}

criterion_group!(benches, bench_parse);
criterion_main!(benches);
