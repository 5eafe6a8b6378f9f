//! Parses, checks, lints and lowers a generated 10,000-rule file (target: 20 ms median).
//!
//! The file uses a generated ontology of 5,000 classes (one- and two-word names, every
//! kind) so that 10,000 rules can vary classes, fields and scopes without a conflict:
//! each class gets one offline and one online rule, and one online rule in ten overrides
//! an offline side.

use compiler::compile::compile;
use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use criterion::{criterion_group, criterion_main, Criterion};
use std::fmt::Write as _;

const CLASSES: usize = 5_000;
const RULES: usize = 10_000;
const KINDS: [&str; 4] = ["region", "soft_obstacle", "solid_obstacle", "agent"];

fn class_name(i: usize) -> String {
    if i % 4 == 3 {
        format!("big item{i}")
    } else {
        format!("item{i}")
    }
}

fn ontology_yaml() -> String {
    let mut out = String::from("version: 1\nclasses:\n");
    for i in 0..CLASSES {
        let name = class_name(i);
        let kind = KINDS.get(i % 4).copied().unwrap_or("region");
        let _ = writeln!(
            out,
            "  - name: {name}\n    kind: {kind}\n    prompt: \"{name}.\"\n    synonyms: [thing{i}]"
        );
    }
    out
}

/// Returns the fields of the offline (first) or online (second) rule of class `c`.
fn fields(c: usize, online: bool) -> Vec<String> {
    let sides = ["left", "right", "middle"];
    let speeds = ["slow", "normal", "fast"];
    let side = |k: usize| format!("side {}", sides.get(k % 3).unwrap_or(&"left"));
    let speed = |k: usize| format!("speed {}", speeds.get(k % 3).unwrap_or(&"slow"));
    if !online {
        let mut f = vec![side(c)];
        if c.is_multiple_of(2) {
            f.push(speed(c / 2));
        }
        if c.is_multiple_of(5) {
            f.push("traversable no".to_string());
        }
        return f;
    }
    // One online rule in ten overrides the offline side; the others add a field the offline rule lacks.
    match (c % 10, c % 2) {
        (0, _) => vec![side(c + 1)],
        (_, 1) => vec![speed(c)],
        _ => vec!["traversable no".to_string()],
    }
}

fn rule_file() -> String {
    let mut out = String::from("# generated\nparam alpha = 2.0\nparam margin = 0.5 m\nrobot: speed normal\n");
    for i in 0..RULES {
        let class = i % CLASSES;
        let online = i >= CLASSES;
        let scope = if online { "online " } else { "" };
        let name = if i % 7 == 0 {
            format!("thing{class}")
        } else {
            class_name(class)
        };
        let _ = write!(out, "{scope}{name}: {}", fields(class, online).join(", "));
        if i % 4 == 0 {
            let _ = write!(out, " from \"rule number {i}\"");
        }
        out.push_str(if i % 3 == 0 { "  # comment\n" } else { "\n" });
    }
    out
}

fn bench(c: &mut Criterion) {
    let ontology = Ontology::from_yaml(&ontology_yaml()).expect("generated ontology");
    let ctx = Context {
        ontology,
        options: Options::default(),
    };
    let source = Source::new("bench.norm", rule_file());
    let first = compile(&source, &ctx);
    assert!(
        !first.has_errors(),
        "{:?}",
        first.diagnostics.iter().find(|d| d.is_error())
    );
    assert_eq!(first.checked.rules.len(), RULES + 1);
    assert_eq!(first.checked.overrides.len(), CLASSES / 10);
    c.bench_function("compile_10k_rules", |b| {
        // The result is dropped outside the timed region: freeing it is not part of compiling.
        b.iter_with_large_drop(|| compile(std::hint::black_box(&source), &ctx))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
