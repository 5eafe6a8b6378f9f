//! The velocity layer and the velocity limiter.
//!
//! Inside the box of an object whose rule has a speed the layer holds the class's value,
//! `floor(c_min + position (c_max - c_min))` with the class's position in
//! `vocab::SPEED_CLASSES`: `c_min` (slow), `floor(mid)` (normal) or `c_max` (fast); the
//! slowest rule wins where boxes overlap, and a separate mask says which cells have a
//! rule at all. The limiter maps the kinematic value at a point to an admissible
//! translational speed, piecewise-linearly through each class's `(value, target speed)`,
//! never above the platform's maximum speed.

use crate::cells::{rect_row_pairs_mut, CellRect};
use crate::gradient::floor_u8;
use crate::grid::GridSpec;
use crate::output::Layers;
use crate::program::{Params, RobotRule, Speed};
use nalgebra::Point2;
use serde::Serialize;

/// Returns the velocity-layer value of a speed class: `c_min`, `floor(mid)`, `c_max` for
/// slow, normal, fast.
pub fn speed_cost(speed: Speed, params: &Params) -> u8 {
    let p = speed.class().position;
    // Exactly `c_min`, `(c_min + c_max) / 2` and `c_max` at positions 0, 0.5 and 1.
    floor_u8(params.c_min * (1.0 - p) + params.c_max * p)
}

/// Returns the target speed of a speed class, m/s.
pub fn speed_mps(speed: Speed, params: &Params) -> f64 {
    let target = vocab::params::lookup(speed.class().target).and_then(|spec| spec.number(params));
    // Every class names a speed parameter of the table (checked by the vocabulary's tests).
    target.unwrap_or(params.max_speed_mps)
}

/// Writes a speed rule's value into a box; where another rule is already there the lower (slower) wins.
pub fn paint(vel: &mut [u8], mask: &mut [bool], width: usize, rect: CellRect, cost: u8) {
    for (vel_row, mask_row) in rect_row_pairs_mut(vel, mask, width, rect) {
        for (v, m) in vel_row.iter_mut().zip(mask_row.iter_mut()) {
            *v = if *m { (*v).min(cost) } else { cost };
            *m = true;
        }
    }
}

/// Where a speed limit comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum SpeedSource {
    /// A speed rule covers the cell; `value` is its kinematic value.
    Rule {
        /// Kinematic value of the cell.
        value: u8,
        /// Column of the cell.
        ix: usize,
        /// Row of the cell.
        iy: usize,
    },
    /// No object rule there: the robot-wide speed rule.
    RobotDefault {
        /// The robot-wide speed class.
        speed: Speed,
    },
    /// No rule at all: the platform's maximum speed.
    MaxSpeed,
}

/// An admissible translational speed and its reason.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedLimit {
    /// Speed limit, m/s.
    pub mps: f64,
    /// Why.
    pub source: SpeedSource,
}

/// Returns the speed a kinematic value admits, piecewise-linear through each class's
/// `(value, target speed)` (slowest first), capped at the platform's maximum.
pub fn speed_for_value(value: u8, params: &Params) -> f64 {
    let v = f64::from(value);
    let knots = vocab::SPEED_CLASSES
        .iter()
        .map(|c| (f64::from(speed_cost(c.speed, params)), speed_mps(c.speed, params)));
    let mut below: Option<(f64, f64)> = None;
    let mut speed = None;
    for (x, y) in knots {
        match below {
            _ if v <= x && below.is_none() => speed = Some(y),
            Some((x0, y0)) if v <= x => speed = Some(lerp(x0, x, y0, y, v)),
            _ => {}
        }
        if speed.is_some() {
            break;
        }
        below = Some((x, y));
    }
    // Above the fastest class's value: its speed.
    let speed = speed.or(below.map(|(_, y)| y)).unwrap_or(params.max_speed_mps);
    speed.min(params.max_speed_mps)
}

fn lerp(x0: f64, x1: f64, y0: f64, y1: f64, x: f64) -> f64 {
    if x1 - x0 <= 0.0 {
        return y1;
    }
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// Returns the speed where no object rule applies: the robot-wide rule, else the maximum speed.
pub fn default_limit(params: &Params, robot_rule: &RobotRule) -> SpeedLimit {
    match &robot_rule.velocity {
        Some(op) => SpeedLimit {
            mps: speed_mps(op.speed, params).min(params.max_speed_mps),
            source: SpeedSource::RobotDefault { speed: op.speed },
        },
        None => SpeedLimit {
            mps: params.max_speed_mps,
            source: SpeedSource::MaxSpeed,
        },
    }
}

/// Returns the speed limit of one cell.
fn limit_at_cell(layers: &Layers, params: &Params, robot_rule: &RobotRule, ix: usize, iy: usize) -> SpeedLimit {
    match (layers.vel_mask.get(ix, iy), layers.kin.get(ix, iy)) {
        (Some(true), Some(value)) => SpeedLimit {
            mps: speed_for_value(value, params),
            source: SpeedSource::Rule { value, ix, iy },
        },
        _ => default_limit(params, robot_rule),
    }
}

/// Returns the speed limit at a point of the grid frame (the robot's position, usually).
///
/// Off the grid, or where no speed rule covers the cell, the robot-wide rule applies,
/// else the maximum speed.
pub fn speed_limit_at(layers: &Layers, params: &Params, robot_rule: &RobotRule, point: Point2<f64>) -> SpeedLimit {
    match layers.kin.spec().cell_of(point) {
        Some((ix, iy)) => limit_at_cell(layers, params, robot_rule, ix, iy),
        None => default_limit(params, robot_rule),
    }
}

/// Returns the lowest speed limit over every cell a polyline crosses (beyond the paper,
/// which reads the robot's cell only). An empty path gives the default limit.
pub fn lookahead(layers: &Layers, params: &Params, robot_rule: &RobotRule, path: &[Point2<f64>]) -> SpeedLimit {
    let mut best = default_limit(params, robot_rule);
    let mut visit = |ix: usize, iy: usize| {
        let here = limit_at_cell(layers, params, robot_rule, ix, iy);
        if here.mps < best.mps {
            best = here;
        }
    };
    let spec = layers.kin.spec();
    if let [only] = path {
        if let Some((ix, iy)) = spec.cell_of(*only) {
            visit(ix, iy);
        }
    }
    for pair in path.windows(2) {
        if let [a, b] = pair {
            cells_along(spec, *a, *b, &mut visit);
        }
    }
    best
}

/// Calls `visit` for every grid cell the segment from `a` to `b` passes through
/// (Amanatides-Woo traversal), skipping the parts outside the grid.
pub fn cells_along(spec: &GridSpec, a: Point2<f64>, b: Point2<f64>, visit: &mut impl FnMut(usize, usize)) {
    let inv = 1.0 / spec.resolution;
    let (ax, ay) = ((a.x - spec.origin[0]) * inv, (a.y - spec.origin[1]) * inv);
    let (bx, by) = ((b.x - spec.origin[0]) * inv, (b.y - spec.origin[1]) * inv);
    let Some(([ax, ay], [bx, by])) = clip_to_grid([ax, ay], [bx, by], spec.width as f64, spec.height as f64) else {
        return;
    };
    let (mut cx, mut cy) = (ax.floor() as i64, ay.floor() as i64);
    let (ex, ey) = (bx.floor() as i64, by.floor() as i64);
    let axis = |p: f64, d: f64| -> (i64, f64, f64) {
        if d > 0.0 {
            (1, (p.floor() + 1.0 - p) / d, 1.0 / d)
        } else if d < 0.0 {
            (-1, (p - p.floor()) / -d, -1.0 / d)
        } else {
            (0, f64::INFINITY, f64::INFINITY)
        }
    };
    let (step_x, mut next_x, delta_x) = axis(ax, bx - ax);
    let (step_y, mut next_y, delta_y) = axis(ay, by - ay);
    let steps = (ex - cx).unsigned_abs() + (ey - cy).unsigned_abs();
    for _ in 0..=steps {
        if cx >= 0 && cy >= 0 && (cx as usize) < spec.width && (cy as usize) < spec.height {
            visit(cx as usize, cy as usize);
        }
        if next_x < next_y {
            cx += step_x;
            next_x += delta_x;
        } else {
            cy += step_y;
            next_y += delta_y;
        }
    }
}

/// Clips a segment in cell coordinates to `[0, w] x [0, h]` (Liang-Barsky); `None` when it misses.
fn clip_to_grid(a: [f64; 2], b: [f64; 2], w: f64, h: f64) -> Option<([f64; 2], [f64; 2])> {
    if !a.iter().chain(b.iter()).all(|v| v.is_finite()) {
        return None;
    }
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [(-dx, a[0]), (dx, w - a[0]), (-dy, a[1]), (dy, h - a[1])] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then(|| ([a[0] + t0 * dx, a[1] + t0 * dy], [a[0] + t1 * dx, a[1] + t1 * dy]))
}
