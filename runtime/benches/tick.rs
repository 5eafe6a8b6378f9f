//! Tick benchmark: every layer and both fused maps per frame (`tick`), and the same with
//! the planner's planning space (`tick+plan`).
//!
//! 200 x 200 cells (the paper's 10 m window at 0.05 m), 20 objects (half with side
//! rules), 20,000 points; then 400 x 400 and 800 x 800 with the same objects and points.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use runtime::bench::synthetic_frame;
use runtime::{Runtime, RuntimeConfig};
use std::hint::black_box;

fn tick(c: &mut Criterion) {
    let mut group = c.benchmark_group("tick");
    for cells in [200, 400, 800] {
        let (program, frame) = synthetic_frame(cells, 20_000, 20, 1);
        let mut runtime = Runtime::new(program, RuntimeConfig::default()).unwrap();
        runtime.tick(&frame).unwrap();
        group.bench_with_input(
            BenchmarkId::from_parameter(format!("{cells}x{cells}")),
            &frame,
            |b, frame| b.iter(|| black_box(runtime.tick(black_box(frame)).map(|l| l.stats).unwrap())),
        );
    }
    group.finish();
    let mut group = c.benchmark_group("tick+plan");
    for cells in [200, 800] {
        let (program, frame) = synthetic_frame(cells, 20_000, 20, 1);
        let mut runtime = Runtime::new(program, RuntimeConfig::default()).unwrap();
        runtime.tick(&frame).unwrap();
        group.bench_with_input(
            BenchmarkId::from_parameter(format!("{cells}x{cells}")),
            &frame,
            |b, frame| {
                b.iter(|| {
                    runtime.tick(black_box(frame)).unwrap();
                    black_box(runtime.plan().map(|l| l.stats).unwrap())
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, tick);
criterion_main!(benches);
