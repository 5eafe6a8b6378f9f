//! Tick benchmark: every layer and both fused maps per frame (`tick`), and the same with
//! the planner's planning space (`tick+plan`).
//!
//! 200 x 200 cells (the paper's 10 m window at 0.05 m), 20 objects (half with side
//! rules), 20,000 points; then 400 x 400 and 800 x 800 with the same objects and points.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use runtime::{Runtime, RuntimeConfig};
use std::hint::black_box;
use testkit::synthetic_frame;

/// Times a tick (followed by the planning space when `plan` is set) at each grid size.
fn group(c: &mut Criterion, name: &str, sizes: &[usize], plan: bool) {
    let mut group = c.benchmark_group(name);
    for &cells in sizes {
        let (program, frame) = synthetic_frame(cells, 20_000, 20, 1);
        let mut runtime = Runtime::new(program, RuntimeConfig::default()).unwrap();
        runtime.tick(&frame).unwrap();
        let id = BenchmarkId::from_parameter(format!("{cells}x{cells}"));
        group.bench_with_input(id, &frame, |b, frame| {
            b.iter(|| {
                let stats = runtime.tick(black_box(frame)).map(|l| l.stats).unwrap();
                if plan {
                    black_box(runtime.plan().map(|l| l.stats));
                }
                black_box(stats)
            })
        });
    }
    group.finish();
}

fn tick(c: &mut Criterion) {
    group(c, "tick", &[200, 400, 800], false);
    group(c, "tick+plan", &[200, 800], true);
}

criterion_group!(benches, tick);
criterion_main!(benches);
