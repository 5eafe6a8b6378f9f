//! Planner benchmark: corner to corner on the behavioural cost field of
//! `testkit::plan_scene` (free floor 100, roads with side gradients down to 0, lethal
//! boxes, a wall with one gap, inflated by the SCOUT 2.0's radius), at 800 x 800 cells
//! (40 m at 0.05 m) and on the default 200 x 200 rolling window, each measured beside the
//! `pathfinding` crate's A* on the same grid, moves and fixed-point costs. Before timing,
//! both must find the same optimal cost.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use nalgebra::Point2;
use runtime::planner::cost::{Octile, Weights, IMPASSABLE};
use runtime::planner::search::MOVES;
use runtime::planner::{CostModel, OffMapGoal, PlanRequest, Planner};
use std::hint::black_box;
use testkit::{plan_scene, PlanScene};

/// Returns the request of a scene's start and goal cells.
fn request(scene: &PlanScene) -> PlanRequest {
    let spec = scene.spat.spec();
    let centre = |(ix, iy): (usize, usize)| spec.cell_center(ix, iy).expect("scene endpoints lie on the grid");
    let (s, g) = (centre(scene.start), centre(scene.goal));
    PlanRequest {
        start: Point2::new(s.x, s.y),
        goal: Point2::new(g.x, g.y),
        off_map_goal: OffMapGoal::Refuse,
    }
}

/// The same search with the `pathfinding` crate: same moves, corner rule, weights and heuristic.
fn pathfinding_cost(scene: &PlanScene, weights: &Weights, h: Octile) -> Option<u64> {
    let spec = *scene.spat.spec();
    let cell = |x: i64, y: i64| -> u8 {
        if x < 0 || y < 0 {
            return IMPASSABLE;
        }
        let (x, y) = (x as usize, y as usize);
        match (scene.spat.get(x, y), scene.blocked.get(x, y)) {
            (Some(c), Some(false)) => c,
            _ => IMPASSABLE,
        }
    };
    let (gx, gy) = scene.goal;
    let successors = |&(x, y): &(usize, usize)| {
        let (xi, yi) = (x as i64, y as i64);
        let mut out = Vec::with_capacity(8);
        for (k, &(dx, dy)) in MOVES.iter().enumerate() {
            let (nx, ny) = (xi + i64::from(dx), yi + i64::from(dy));
            let c = cell(nx, ny);
            let diagonal = k >= 4;
            if c == IMPASSABLE || (diagonal && (cell(nx, yi) == IMPASSABLE || cell(xi, ny) == IMPASSABLE)) {
                continue;
            }
            out.push(((nx as usize, ny as usize), weights.of(c, diagonal)));
        }
        out
    };
    let _ = spec;
    pathfinding::prelude::astar(
        &scene.start,
        successors,
        |&(x, y)| h.bound(x.abs_diff(gx), y.abs_diff(gy)),
        |&p| p == scene.goal,
    )
    .map(|(_, cost)| cost)
}

fn planner(c: &mut Criterion) {
    let mut group = c.benchmark_group("plan");
    group.sample_size(20);
    for cells in [800usize, 200] {
        let scene = plan_scene(cells, 0.05, 7);
        let req = request(&scene);
        let model = CostModel::default();
        let mut planner = Planner::new();
        let ours = planner
            .plan(&scene.spat, &scene.blocked, model, &req)
            .expect("the scene has a path");
        let weights = Weights::new(&model);
        let cheapest = scene
            .spat
            .as_slice()
            .iter()
            .zip(scene.blocked.as_slice())
            .filter(|(&c, &b)| c != IMPASSABLE && !b)
            .map(|(&c, _)| c)
            .min()
            .unwrap_or(0);
        let h = Octile::new(&weights, cheapest);
        let theirs = pathfinding_cost(&scene, &weights, h);
        assert_eq!(Some(ours.cost_fixed), theirs, "both planners find the optimum");
        eprintln!(
            "{cells}x{cells}: cost {:.2}, length {:.2} m, {} cells, {} expansions of {} cells",
            ours.cost,
            ours.length_m,
            ours.cells.len(),
            ours.expansions,
            cells * cells
        );
        let size = format!("{cells}x{cells}");
        group.bench_with_input(BenchmarkId::new("normnav", &size), &req, |b, req| {
            b.iter(|| {
                let path = planner.plan(&scene.spat, &scene.blocked, model, black_box(req));
                black_box(path.map(|p| p.cost_fixed))
            })
        });
        group.bench_with_input(BenchmarkId::new("pathfinding", &size), &scene, |b, scene| {
            b.iter(|| black_box(pathfinding_cost(black_box(scene), &weights, h)))
        });
    }
    group.finish();
}

criterion_group!(benches, planner);
criterion_main!(benches);
