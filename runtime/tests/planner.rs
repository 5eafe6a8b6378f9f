//! The planner against a plain Dijkstra written from the cost model, move-by-move
//! recosting, the smoother, and every way a request can fail.

mod common;

use nalgebra::Point2;
use proptest::prelude::*;
use runtime::grid::{Grid, GridSpec};
use runtime::planner::smooth::smooth;
use runtime::planner::{CostModel, OffMapGoal, PlanError, PlanRequest, PlannedPath, Planner};
use runtime::program::Mode;
use runtime::{Runtime, RuntimeConfig};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

const R: f64 = 0.05;

fn spec(w: usize, h: usize) -> GridSpec {
    GridSpec {
        resolution: R,
        width: w,
        height: h,
        origin: [-1.0, 2.0],
    }
}

fn centre(s: &GridSpec, (ix, iy): (usize, usize)) -> Point2<f64> {
    Point2::new(s.origin[0] + (ix as f64 + 0.5) * R, s.origin[1] + (iy as f64 + 0.5) * R)
}

fn request(s: &GridSpec, a: (usize, usize), b: (usize, usize)) -> PlanRequest {
    PlanRequest {
        start: centre(s, a),
        goal: centre(s, b),
        off_map_goal: OffMapGoal::Refuse,
    }
}

/// The cost model's fixed-point weight, written from its definition:
/// round(1000 x (1 or sqrt 2) x (neutral + factor x c)), at least 1.
fn weight(model: &CostModel, c: u8, diagonal: bool) -> u64 {
    let k = if diagonal { 2f64.sqrt() } else { 1.0 };
    ((1000.0 * k * (model.neutral + model.factor * c as f64)).round()).max(1.0) as u64
}

fn passable(spat: &Grid<u8>, blocked: &Grid<bool>, x: i64, y: i64) -> bool {
    if x < 0 || y < 0 {
        return false;
    }
    let (x, y) = (x as usize, y as usize);
    matches!((spat.get(x, y), blocked.get(x, y)), (Some(c), Some(false)) if c != 255)
}

/// A plain Dijkstra over (x, y) with a binary heap: the optimal fixed-point cost, if any.
fn dijkstra(
    spat: &Grid<u8>,
    blocked: &Grid<bool>,
    model: &CostModel,
    s: (usize, usize),
    t: (usize, usize),
) -> Option<u64> {
    let w = spat.spec().width;
    let mut best = vec![u64::MAX; spat.spec().len()];
    let mut heap = BinaryHeap::new();
    if !passable(spat, blocked, s.0 as i64, s.1 as i64) || !passable(spat, blocked, t.0 as i64, t.1 as i64) {
        return None;
    }
    best[s.1 * w + s.0] = 0;
    heap.push(Reverse((0u64, s.0 as i64, s.1 as i64)));
    while let Some(Reverse((d, x, y))) = heap.pop() {
        if (x as usize, y as usize) == t {
            return Some(d);
        }
        if d > best[y as usize * w + x as usize] {
            continue;
        }
        for dx in -1i64..=1 {
            for dy in -1i64..=1 {
                let (nx, ny) = (x + dx, y + dy);
                if (dx, dy) == (0, 0) || !passable(spat, blocked, nx, ny) {
                    continue;
                }
                let diagonal = dx != 0 && dy != 0;
                if diagonal && !(passable(spat, blocked, nx, y) && passable(spat, blocked, x, ny)) {
                    continue;
                }
                let c = spat.get(nx as usize, ny as usize).unwrap();
                let nd = d + weight(model, c, diagonal);
                let i = ny as usize * w + nx as usize;
                if nd < best[i] {
                    best[i] = nd;
                    heap.push(Reverse((nd, nx, ny)));
                }
            }
        }
    }
    None
}

/// Recosts a path move by move: every move joins neighbours, enters a passable cell and
/// cuts no corner; returns the fixed-point and the exact cost.
fn recost(path: &PlannedPath, spat: &Grid<u8>, blocked: &Grid<bool>, model: &CostModel) -> (u64, f64) {
    let (mut fixed, mut exact) = (0, 0.0);
    for pair in path.cells.windows(2) {
        let ([ax, ay], [bx, by]) = (pair[0], pair[1]);
        let (dx, dy) = (bx as i64 - ax as i64, by as i64 - ay as i64);
        assert!(
            dx.abs() <= 1 && dy.abs() <= 1 && (dx, dy) != (0, 0),
            "not a move: {pair:?}"
        );
        assert!(
            passable(spat, blocked, bx as i64, by as i64),
            "enters an impassable cell"
        );
        let diagonal = dx != 0 && dy != 0;
        if diagonal {
            assert!(passable(spat, blocked, bx as i64, ay as i64) && passable(spat, blocked, ax as i64, by as i64));
        }
        let c = spat.get(bx, by).unwrap();
        fixed += weight(model, c, diagonal);
        exact += R * if diagonal { 2f64.sqrt() } else { 1.0 } * (model.neutral + model.factor * c as f64);
    }
    (fixed, exact)
}

/// A random map: (width, height, cells, blocked cells).
fn map() -> impl Strategy<Value = (usize, usize, Vec<u8>, Vec<bool>)> {
    (1usize..14, 1usize..14).prop_flat_map(|(w, h)| {
        let cells = proptest::collection::vec(prop_oneof![1 => Just(255u8), 4 => any::<u8>()], w * h);
        let blocked = proptest::collection::vec(prop::bool::weighted(0.1), w * h);
        (Just(w), Just(h), cells, blocked)
    })
}

fn grids(w: usize, h: usize, cells: Vec<u8>, blocked: Vec<bool>) -> (Grid<u8>, Grid<bool>) {
    let s = spec(w, h);
    let mut spat = Grid::filled(s, 0u8);
    spat.as_mut_slice().copy_from_slice(&cells);
    let mut b = Grid::filled(s, false);
    b.as_mut_slice().copy_from_slice(&blocked);
    (spat, b)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn optimal_cost_equals_dijkstra_and_the_path_recosts_to_it(
        (w, h, cells, blocked) in map(),
        ends in (0usize..196, 0usize..196),
        // A neutral cost far below the factor spans more keys than the bucket queue
        // holds, so these cases search with the radix heap (see `search::bucket_span`).
        neutral in prop_oneof![3 => 1.0f64..200.0, 1 => 0.001f64..0.05],
        factor in 0.0f64..3.0,
    ) {
        let (spat, blocked) = grids(w, h, cells, blocked);
        let s = (ends.0 % w, (ends.0 / w) % h);
        let t = (ends.1 % w, (ends.1 / w) % h);
        let model = CostModel { neutral, factor };
        let expected = dijkstra(&spat, &blocked, &model, s, t);
        let got = Planner::new().plan(&spat, &blocked, model, &request(spat.spec(), s, t));
        match (expected, got) {
            (Some(cost), Ok(path)) => {
                prop_assert_eq!(path.cost_fixed, cost);
                prop_assert_eq!(path.cells.first().copied(), Some([s.0, s.1]));
                prop_assert_eq!(path.cells.last().copied(), Some([t.0, t.1]));
                let (fixed, exact) = recost(&path, &spat, &blocked, &model);
                prop_assert_eq!(fixed, path.cost_fixed);
                prop_assert!((exact - path.cost).abs() <= 1e-9 * (1.0 + exact));
                // Fixed point is within half a unit (R / 1000 / 2) of the exact cost per move.
                let moves = path.cells.len().saturating_sub(1) as f64;
                prop_assert!((path.cost_fixed as f64 * R / 1000.0 - exact).abs() <= moves * R / 1000.0);
                for p in smooth(&path, &spat, &blocked) {
                    let cell = spat.spec().cell_of(Point2::new(p[0], p[1])).unwrap();
                    prop_assert!(passable(&spat, &blocked, cell.0 as i64, cell.1 as i64));
                }
            }
            (None, Err(e)) => prop_assert!(matches!(
                e,
                PlanError::StartBlocked { .. } | PlanError::GoalBlocked { .. } | PlanError::NoConnection { .. }
            ), "{e}"),
            (expected, got) => prop_assert!(false, "dijkstra {expected:?}, planner {got:?}"),
        }
    }

    #[test]
    fn smoothed_segments_never_enter_a_blocked_cell((w, h, cells, blocked) in map(), ends in (0usize..196, 0usize..196)) {
        let (spat, blocked) = grids(w, h, cells, blocked);
        let s = (ends.0 % w, (ends.0 / w) % h);
        let t = (ends.1 % w, (ends.1 / w) % h);
        if let Ok(path) = Planner::new().plan(&spat, &blocked, CostModel::default(), &request(spat.spec(), s, t)) {
            let points = smooth(&path, &spat, &blocked);
            prop_assert_eq!(points.first(), path.points.first());
            prop_assert_eq!(points.last(), path.points.last());
            for pair in points.windows(2) {
                let (a, b) = (Point2::new(pair[0][0], pair[0][1]), Point2::new(pair[1][0], pair[1][1]));
                for k in 0..=400 {
                    let p = a + (b - a) * (k as f64 / 400.0);
                    let cell = spat.spec().cell_of(p).unwrap();
                    prop_assert!(passable(&spat, &blocked, cell.0 as i64, cell.1 as i64), "{p:?} in {cell:?}");
                }
            }
        }
    }
}

fn open(w: usize, h: usize) -> (Grid<u8>, Grid<bool>) {
    (Grid::filled(spec(w, h), 100), Grid::filled(spec(w, h), false))
}

fn plan(spat: &Grid<u8>, blocked: &Grid<bool>, req: &PlanRequest) -> Result<PlannedPath, PlanError> {
    Planner::new().plan(spat, blocked, CostModel::default(), req)
}

#[test]
fn the_path_is_drawn_to_a_cheaper_side_but_not_through_lethal_cells() {
    let (mut spat, blocked) = open(40, 21);
    // A lethal bar across the middle rows 9..=11 except at both ends; the upper rows cost 10.
    for ix in 3..37 {
        for iy in 0..21 {
            let c = spat.get_mut(ix, iy).unwrap();
            *c = if (9..=11).contains(&iy) {
                255
            } else if iy > 11 {
                10
            } else {
                100
            };
        }
    }
    let s = spec(40, 21);
    let path = plan(&spat, &blocked, &request(&s, (0, 10), (39, 10))).unwrap();
    assert!(path.cells.iter().all(|&[x, y]| spat.get(x, y) != Some(255)));
    assert!(path.cells.iter().any(|&[_, y]| y > 11), "takes the cheap upper side");
    assert!(path.cells.iter().all(|&[x, y]| !(3..37).contains(&x) || y > 11));
}

#[test]
fn equal_requests_give_equal_paths() {
    let (spat, blocked) = open(30, 30);
    let s = spec(30, 30);
    let mut planner = Planner::new();
    let a = planner
        .plan(&spat, &blocked, CostModel::default(), &request(&s, (0, 0), (29, 17)))
        .unwrap();
    let b = planner
        .plan(&spat, &blocked, CostModel::default(), &request(&s, (0, 0), (29, 17)))
        .unwrap();
    assert_eq!(a, b);
    assert_eq!(a.cells.len(), 30);
    assert!((a.length_m - R * (17.0 * 2f64.sqrt() + 12.0)).abs() < 1e-9);
}

#[test]
fn every_failure_has_its_reason() {
    let (spat, blocked) = open(10, 10);
    let s = spec(10, 10);
    let at = |x: f64, y: f64| Point2::new(x, y);
    let req = |start, goal, off_map_goal| PlanRequest {
        start,
        goal,
        off_map_goal,
    };
    let inside = centre(&s, (1, 1));
    let e = plan(&spat, &blocked, &req(at(50.0, 0.0), inside, OffMapGoal::Refuse)).unwrap_err();
    assert!(matches!(e, PlanError::StartOffMap { .. }), "{e}");
    let e = plan(&spat, &blocked, &req(inside, at(50.0, 0.0), OffMapGoal::Refuse)).unwrap_err();
    assert!(
        matches!(e, PlanError::GoalOffMap { .. }) && e.to_string().contains("outside the fixed map"),
        "{e}"
    );
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = plan(&spat, &blocked, &req(at(bad, 2.1), inside, OffMapGoal::Project)).unwrap_err();
        assert!(matches!(e, PlanError::NonFinite { .. }), "{e}");
        let e = plan(&spat, &blocked, &req(inside, at(0.0, bad), OffMapGoal::Project)).unwrap_err();
        assert!(e.to_string().starts_with("the goal"), "{e}");
    }
    let lethal = Grid::filled(s, 255u8);
    let e = plan(&lethal, &blocked, &request(&s, (0, 0), (9, 9))).unwrap_err();
    assert_eq!(e, PlanError::StartBlocked { cell: [0, 0] });
    let mut walled = spat.clone();
    for iy in 0..10 {
        *walled.get_mut(5, iy).unwrap() = 255;
    }
    let e = plan(&walled, &blocked, &request(&s, (0, 0), (9, 9))).unwrap_err();
    assert_eq!(e, PlanError::NoConnection { expansions: 50 });
    let e = plan(&walled, &blocked, &request(&s, (0, 0), (5, 9))).unwrap_err();
    assert_eq!(
        e,
        PlanError::GoalBlocked {
            cell: [5, 9],
            projected: false
        }
    );
    let small = Grid::filled(spec(9, 10), false);
    assert!(matches!(
        plan(&spat, &small, &request(&s, (0, 0), (1, 1))),
        Err(PlanError::GridMismatch { .. })
    ));
    let bad = CostModel {
        neutral: -1.0,
        factor: 0.8,
    };
    assert!(matches!(
        Planner::new().plan(&spat, &blocked, bad, &request(&s, (0, 0), (1, 1))),
        Err(PlanError::BadModel(_))
    ));
    let empty = Grid::filled(spec(0, 0), 100u8);
    let e = plan(&empty, &Grid::filled(spec(0, 0), false), &request(&s, (0, 0), (1, 1))).unwrap_err();
    assert_eq!(e, PlanError::EmptyGrid);
}

#[test]
fn a_one_cell_map_and_a_goal_at_the_start_give_a_one_point_path() {
    let (spat, blocked) = open(1, 1);
    let s = spec(1, 1);
    let path = plan(&spat, &blocked, &request(&s, (0, 0), (0, 0))).unwrap();
    assert_eq!(
        (path.cells.len(), path.cost, path.length_m, path.expansions),
        (1, 0.0, 0.0, 1)
    );
    let (spat, blocked) = open(5, 5);
    let s = spec(5, 5);
    let path = plan(&spat, &blocked, &request(&s, (3, 2), (3, 2))).unwrap();
    assert_eq!(path.cells, [[3, 2]]);
}

#[test]
fn a_goal_off_a_rolling_window_is_projected_onto_the_nearest_edge_cell() {
    let (spat, blocked) = open(20, 10);
    let s = spec(20, 10);
    let start = centre(&s, (2, 2));
    for (goal, cell) in [
        (Point2::new(100.0, 2.2), [19, 4]),
        (Point2::new(-100.0, -100.0), [0, 0]),
        (Point2::new(-0.5, 100.0), [10, 9]),
    ] {
        let path = plan(
            &spat,
            &blocked,
            &PlanRequest {
                start,
                goal,
                off_map_goal: OffMapGoal::Project,
            },
        )
        .unwrap();
        assert!(path.goal_projected);
        assert_eq!(path.cells.last().copied(), Some(cell), "{goal:?}");
        assert_eq!(path.requested_goal, [goal.x, goal.y]);
    }
}

#[test]
fn planning_on_a_tick_needs_its_planning_space_and_keeps_out_of_it() {
    let mut rt = Runtime::new(common::car_program(Mode::Default), RuntimeConfig::default()).unwrap();
    rt.tick(&common::car_frame()).unwrap();
    let params = rt.params().clone();
    let req = PlanRequest {
        start: Point2::new(-2.0, 0.0),
        goal: Point2::new(4.0, 0.0),
        off_map_goal: OffMapGoal::Refuse,
    };
    let mut planner = Planner::new();
    let e = planner.plan_layers(rt.layers().unwrap(), &params, &req).unwrap_err();
    assert_eq!(e, PlanError::NoPlanningSpace);
    assert!(e.to_string().contains("Runtime::plan"));
    let layers = rt.plan().unwrap();
    let path = planner.plan_layers(layers, &params, &req).unwrap();
    let blocked = layers.blocked.as_ref().unwrap();
    assert!(path.cells.iter().all(|&[x, y]| blocked.get(x, y) == Some(false)));
    // `side left` with yaw 0: the path passes the car at y > 0.
    assert!(path
        .points
        .iter()
        .filter(|p| (1.0..=2.0).contains(&p[0]))
        .all(|p| p[1] > 0.5));
}

#[test]
fn a_blocked_start_escapes_by_the_shortest_way_and_not_through_a_wall() {
    // A 20 x 20 map: a lethal band (a forbidden region) over x in 0..10; the robot at
    // (8, 10), inside it, 2 cells from its edge; and a wall of lethal cells at x = 12,
    // with the cells at x = 11 and 13 blocked (within the robot radius of the wall).
    let s = spec(20, 20);
    let (mut spat, mut blocked) = open(20, 20);
    for y in 0..20 {
        for x in 0..10 {
            *spat.get_mut(x, y).expect("on the map") = 255;
        }
        *spat.get_mut(12, y).expect("on the map") = 255;
        *blocked.get_mut(11, y).expect("on the map") = true;
        *blocked.get_mut(13, y).expect("on the map") = true;
    }
    for y in 0..20 {
        *blocked.get_mut(12, y).expect("on the map") = true;
        for x in 0..10 {
            *blocked.get_mut(x, y).expect("on the map") = true;
        }
    }
    let out = runtime::planner::escape::escape(&spat, &blocked, centre(&s, (8, 10)), 1.5).expect("a way out");
    assert_eq!(out.cells.first(), Some(&[8, 10]));
    assert_eq!(
        out.cells.last(),
        Some(&[10, 10]),
        "straight out to the nearest free cell"
    );
    assert_eq!(out.lethal_cells, 2, "the start and the cell beside it");
    assert!((out.length_m - 2.0 * R).abs() < 1e-9);
    // Beside the wall, on a blocked cell: out on the near side, never across the wall.
    let out = runtime::planner::escape::escape(&spat, &blocked, centre(&s, (13, 5)), 1.5).expect("a way out");
    assert_eq!(out.cells.last(), Some(&[14, 5]));
    assert_eq!(out.lethal_cells, 0);
    // Nothing free within reach: the typed refusal.
    let (spat, blocked) = (Grid::filled(s, 255u8), Grid::filled(s, true));
    assert!(matches!(
        runtime::planner::escape::escape(&spat, &blocked, centre(&s, (3, 3)), 1.5),
        Err(PlanError::StartBlocked { cell: [3, 3] })
    ));
    // A free start is its own way out; bad input gets its reason.
    let (spat, blocked) = open(20, 20);
    let out = runtime::planner::escape::escape(&spat, &blocked, centre(&s, (3, 3)), 1.5).expect("free");
    assert_eq!(out.cells, [[3, 3]]);
    assert!(matches!(
        runtime::planner::escape::escape(&spat, &blocked, Point2::new(f64::NAN, 0.0), 1.5),
        Err(PlanError::NonFinite { .. })
    ));
    assert!(matches!(
        runtime::planner::escape::escape(&spat, &blocked, Point2::new(100.0, 0.0), 1.5),
        Err(PlanError::StartOffMap { .. })
    ));
}

#[test]
fn inflation_costs_keep_the_path_off_the_walls_where_there_is_room() {
    use runtime::planner::InflationCost;
    // A corridor 21 cells (1.05 m) tall: walls on rows 0 and 20, their planning-space
    // rows 1 and 19 blocked; start and goal near the lower wall.
    let s = spec(60, 21);
    let (mut spat, mut blocked) = open(60, 21);
    for x in 0..60 {
        *spat.get_mut(x, 0).expect("on the map") = 255;
        *spat.get_mut(x, 20).expect("on the map") = 255;
        for y in [0, 1, 19, 20] {
            *blocked.get_mut(x, y).expect("on the map") = true;
        }
    }
    let req = request(&s, (2, 4), (57, 4));
    let plain = plan(&spat, &blocked, &req).expect("a path");
    assert!(
        plain.cells.iter().all(|c| c[1] == 4),
        "without inflation the path hugs the wall"
    );
    let inflation = InflationCost {
        radius_m: 0.3,
        scaling: 3.0,
    };
    let mut planner = Planner::with_inflation(inflation).expect("valid settings");
    let inflated = planner
        .plan(&spat, &blocked, CostModel::default(), &req)
        .expect("a path");
    let farthest = inflated.cells.iter().map(|c| c[1]).max().unwrap_or(0);
    assert!(
        farthest >= 7,
        "the path moves to where cells cost free floor again: {farthest}"
    );
    assert!(inflated.cost > plain.cost, "the same map costs more near the walls");
    // Inflation only raises costs: it never closes a connection nor opens one.
    let mut seed = 7u64;
    let mut next = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 33) as usize
    };
    for _ in 0..200 {
        let (w, h) = (2 + next() % 12, 2 + next() % 12);
        let cells: Vec<u8> = (0..w * h)
            .map(|_| if next() % 4 == 0 { 255 } else { (next() % 200) as u8 })
            .collect();
        let (spat, blocked) = grids(w, h, cells, vec![false; w * h]);
        let req = request(&spec(w, h), (next() % w, next() % h), (next() % w, next() % h));
        let a = plan(&spat, &blocked, &req);
        let b = planner.plan(&spat, &blocked, CostModel::default(), &req);
        assert_eq!(a.is_ok(), b.is_ok(), "{a:?} / {b:?}");
        if let (Ok(a), Ok(b)) = (a, b) {
            assert!(b.cost_fixed >= a.cost_fixed);
        }
    }
    assert!(Planner::with_inflation(InflationCost {
        radius_m: f64::NAN,
        scaling: 3.0
    })
    .is_err());
}
