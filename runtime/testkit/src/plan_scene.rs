//! A behavioural cost field for the planner's benchmark and tests: a square map of free
//! floor (100) crossed by roads whose cost falls across the road from 250 at one edge
//! to 0 at the other (the preferred side), lethal boxes, and a wall across the map with
//! one gap, and its planning space (lethal cells inflated by the robot radius).
//!
//! Every feature is placed as a fraction of the map's side, so a 200-cell and an
//! 800-cell map hold the same scene at two scales; the boxes come from a seed.

use fastrand::Rng;
use runtime::grid::{Grid, GridSpec};
use runtime::planning::Inflation;

/// The SCOUT 2.0's inscribed radius, m: the planning space of the scene.
pub const SCENE_ROBOT_RADIUS: f64 = 0.35;

/// A planner scene: its costmap, planning space and corner-to-corner endpoints.
#[derive(Debug, Clone)]
pub struct PlanScene {
    /// The spatial costmap.
    pub spat: Grid<u8>,
    /// The planning space.
    pub blocked: Grid<bool>,
    /// Start cell, near the lower-left corner.
    pub start: (usize, usize),
    /// Goal cell, near the upper-right corner.
    pub goal: (usize, usize),
}

/// Returns the scene on `cells` x `cells` cells at `resolution` metres (origin at 0, 0).
pub fn plan_scene(cells: usize, resolution: f64, seed: u64) -> PlanScene {
    let spec = GridSpec {
        resolution,
        width: cells,
        height: cells,
        origin: [0.0, 0.0],
    };
    let mut spat = Grid::filled(spec, 100u8);
    let n = cells as f64;
    let road = (0.075 * n).max(2.0);
    for k in [0.2, 0.5, 0.8] {
        paint_road(&mut spat, k * n, road, true);
        paint_road(&mut spat, k * n, road, false);
    }
    let mut rng = Rng::with_seed(seed);
    let (start, goal) = (
        (cells / 50 + 1, cells / 50 + 1),
        (cells - cells / 50 - 2, cells - cells / 50 - 2),
    );
    for _ in 0..40 {
        let (w, h) = (rng.f64() * 0.05 * n + 1.0, rng.f64() * 0.05 * n + 1.0);
        let (x, y) = (rng.f64() * (n - w), rng.f64() * (n - h));
        let near = |(cx, cy): (usize, usize)| (x - cx as f64).abs() < 0.1 * n && (y - cy as f64).abs() < 0.1 * n;
        if !near(start) && !near(goal) {
            fill(&mut spat, (x, y, x + w, y + h), 255);
        }
    }
    // A wall across the map at 65% of its height, 0.5% thick, with one gap at 30% of its
    // width, 6% of the side wide and at least 1.5 m (wide enough for the robot).
    let (wy, thick) = (0.65 * n, (0.005 * n).max(1.0));
    let gap = (0.06 * n).max(1.5 / resolution);
    fill(&mut spat, (0.0, wy, 0.3 * n - gap / 2.0, wy + thick), 255);
    fill(&mut spat, (0.3 * n + gap / 2.0, wy, n, wy + thick), 255);
    let mut blocked = Grid::filled(spec, false);
    Inflation::default().inflate(
        spat.as_slice(),
        cells,
        SCENE_ROBOT_RADIUS,
        resolution,
        blocked.as_mut_slice(),
    );
    PlanScene {
        spat,
        blocked,
        start,
        goal,
    }
}

/// Paints a road `width` cells wide centred on `at` (a row when `horizontal`, else a
/// column): cost `floor(250 u^3)` with `u` running from 0 at the road's preferred edge to
/// 1 at the other; where roads cross, the cheaper cost wins.
fn paint_road(spat: &mut Grid<u8>, at: f64, width: f64, horizontal: bool) {
    let spec = *spat.spec();
    let (lo, hi) = (at - width / 2.0, at + width / 2.0);
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let across = if horizontal { iy } else { ix } as f64 + 0.5;
            if across < lo || across > hi {
                continue;
            }
            let u = (across - lo) / width;
            let c = (250.0 * u * u * u).floor() as u8;
            if let Some(cell) = spat.get_mut(ix, iy) {
                *cell = (*cell).min(c);
            }
        }
    }
}

/// Sets the cells whose centres lie in `[x0, x1) x [y0, y1)` (cell units) to `value`.
fn fill(spat: &mut Grid<u8>, (x0, y0, x1, y1): (f64, f64, f64, f64), value: u8) {
    let spec = *spat.spec();
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let (cx, cy) = (ix as f64 + 0.5, iy as f64 + 0.5);
            if (x0..x1).contains(&cx) && (y0..y1).contains(&cy) {
                if let Some(cell) = spat.get_mut(ix, iy) {
                    *cell = value;
                }
            }
        }
    }
}
