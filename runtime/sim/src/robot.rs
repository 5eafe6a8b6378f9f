//! The SCOUT 2.0 in the simulator: its footprint at a pose, and the shortest collision-free
//! path the footprint allows (SPL's `l`).

use crate::geometry::{OrientedRect, P2};
use crate::world::{Solid, World};
use nalgebra::Point2;
use runtime::command::Footprint;
use runtime::grid::{Grid, GridSpec};
use runtime::planner::smooth::smooth;
use runtime::planner::{CostModel, OffMapGoal, PlanRequest, Planner};
use runtime::planning::Inflation;

/// The SCOUT 2.0's footprint (`runtime::command::Footprint::SCOUT_2_0`) at a pose.
pub fn footprint_at(x: f64, y: f64, yaw: f64) -> OrientedRect {
    let f = Footprint::SCOUT_2_0;
    OrientedRect {
        center: [x, y],
        yaw,
        length: f.length_m,
        width: f.width_m,
    }
}

/// The resolution of the grid the shortest path is searched on, m.
pub const SHORTEST_RESOLUTION_M: f64 = 0.05;

/// The length of the shortest path from `start` to `goal` that keeps the footprint's
/// inscribed circle (radius 0.35 m) off every solid thing: A* over the world's grid at
/// 5 cm (cells whose centre lies in a solid are lethal, and cells within the radius of
/// one are blocked, as the runtime's planning space marks them), then shortened by
/// straight segments that stay on free cells (`planner::smooth`). `None` when no such
/// path exists.
pub fn shortest_path_length(world: &World, start: P2, goal: P2) -> Option<f64> {
    let e = world.extent;
    let r = SHORTEST_RESOLUTION_M;
    let spec = GridSpec {
        resolution: r,
        width: ((e.max[0] - e.min[0]) / r).ceil() as usize,
        height: ((e.max[1] - e.min[1]) / r).ceil() as usize,
        origin: e.min,
    };
    let mut spat = Grid::filled(spec, 100u8);
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let c = spec.cell_center(ix, iy)?;
            if world.solids.iter().any(|s| solid_contains(s, [c.x, c.y])) {
                *spat.get_mut(ix, iy)? = 255;
            }
        }
    }
    let mut blocked = Grid::filled(spec, false);
    let radius = Footprint::SCOUT_2_0.width_m / 2.0;
    Inflation::default().inflate(spat.as_slice(), spec.width, radius, r, blocked.as_mut_slice());
    let request = PlanRequest {
        start: Point2::new(start[0], start[1]),
        goal: Point2::new(goal[0], goal[1]),
        off_map_goal: OffMapGoal::Refuse,
    };
    let model = CostModel {
        neutral: 1.0,
        factor: 0.0,
    };
    let path = Planner::new().plan(&spat, &blocked, model, &request).ok()?;
    let mut points = smooth(&path, &spat, &blocked);
    // The path runs between cell centres: join the true start and goal to it.
    points.insert(0, start);
    points.push(goal);
    Some(crate::trajectory::length(&points))
}

fn solid_contains(s: &Solid, p: P2) -> bool {
    match s {
        Solid::Wall { polygon, .. } => polygon.contains(p),
        Solid::Object { bbox, .. } => bbox.contains(p),
    }
}
