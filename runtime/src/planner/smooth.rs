//! A smoothed path for tracking: the planned cells with the staircase pulled straight.
//!
//! From each kept point, the smoother keeps the farthest later point of the path that a
//! straight segment reaches while every cell the segment crosses
//! - is enterable (below 255 and not blocked by the planning space), and
//! - costs no more than the dearest cell of the part of the path it replaces,
//!
//! so a shortcut never enters a blocked cell and never cuts across a side dearer than the
//! one the planner chose. A segment that passes exactly through a cell corner counts all
//! four cells around it. The smoothed points are a subset of the path's points, start and
//! goal included.

use super::PlannedPath;
use crate::grid::Grid;

/// Returns the smoothed polyline of a planned path on the grids it was planned on (an
/// unsmoothed copy of the points when the grids differ from the path's).
pub fn smooth(path: &PlannedPath, spat: &Grid<u8>, blocked: &Grid<bool>) -> Vec<[f64; 2]> {
    if spat.spec() != &path.grid || blocked.spec() != &path.grid || path.points.len() < 3 {
        return path.points.clone();
    }
    let cells = &path.cells;
    let mut kept = vec![0];
    let mut anchor = 0;
    while anchor + 1 < cells.len() {
        let mut reach = anchor + 1;
        let mut dearest = cost(spat, cells[reach]);
        for j in anchor + 2..cells.len() {
            dearest = dearest.max(cost(spat, cells[j]));
            if !clear(spat, blocked, cells[anchor], cells[j], dearest) {
                break;
            }
            reach = j;
        }
        kept.push(reach);
        anchor = reach;
    }
    kept.iter().filter_map(|&i| path.points.get(i).copied()).collect()
}

/// Returns a cell's spatial cost (255 off the grid).
fn cost(spat: &Grid<u8>, [ix, iy]: [usize; 2]) -> u8 {
    spat.get(ix, iy).unwrap_or(255)
}

/// Returns whether the segment between two cell centres crosses only enterable cells of
/// cost at most `limit`.
fn clear(spat: &Grid<u8>, blocked: &Grid<bool>, a: [usize; 2], b: [usize; 2], limit: u8) -> bool {
    let ok = |ix: i64, iy: i64| {
        let (Ok(x), Ok(y)) = (usize::try_from(ix), usize::try_from(iy)) else {
            return false;
        };
        matches!((spat.get(x, y), blocked.get(x, y)), (Some(c), Some(false)) if c < 255 && c <= limit)
    };
    let mut all = true;
    walk(a, b, &mut |x, y| all &= ok(x, y));
    all
}

/// Visits every cell the segment between two cell centres passes through; where it passes
/// exactly through a corner, both cells beside the corner too.
pub fn walk(a: [usize; 2], b: [usize; 2], visit: &mut impl FnMut(i64, i64)) {
    let (dx, dy) = (b[0] as f64 - a[0] as f64, b[1] as f64 - a[1] as f64);
    let (mut cx, mut cy) = (a[0] as i64, a[1] as i64);
    let (sx, sy) = (dx.signum() as i64, dy.signum() as i64);
    // Parameter of the next vertical and horizontal cell boundary, and the step between them.
    let step = |d: f64| if d == 0.0 { f64::INFINITY } else { 1.0 / d.abs() };
    let (tdx, tdy) = (step(dx), step(dy));
    let first = |d: f64| if d == 0.0 { f64::INFINITY } else { 0.5 / d.abs() };
    let (mut tx, mut ty) = (first(dx), first(dy));
    visit(cx, cy);
    let steps = b[0].abs_diff(a[0]) + b[1].abs_diff(a[1]);
    let mut taken = 0;
    while taken < steps {
        if (tx - ty).abs() < 1e-9 {
            visit(cx + sx, cy);
            visit(cx, cy + sy);
            cx += sx;
            cy += sy;
            tx += tdx;
            ty += tdy;
            taken += 2;
        } else if tx < ty {
            cx += sx;
            tx += tdx;
            taken += 1;
        } else {
            cy += sy;
            ty += tdy;
            taken += 1;
        }
        visit(cx, cy);
    }
}

#[cfg(test)]
mod tests {
    use super::walk;

    fn cells(a: [usize; 2], b: [usize; 2]) -> Vec<(i64, i64)> {
        let mut out = Vec::new();
        walk(a, b, &mut |x, y| out.push((x, y)));
        out
    }

    #[test]
    fn a_diagonal_through_a_corner_visits_the_cells_beside_it() {
        assert_eq!(cells([0, 0], [1, 1]), [(0, 0), (1, 0), (0, 1), (1, 1)]);
        assert_eq!(cells([0, 0], [3, 0]), [(0, 0), (1, 0), (2, 0), (3, 0)]);
        // From (0.5, 0.5) to (2.5, 1.5): crosses x = 1 at y = 0.75, y = 1 at x = 1.5, x = 2 at y = 1.25.
        assert_eq!(cells([0, 0], [2, 1]), [(0, 0), (1, 0), (1, 1), (2, 1)]);
    }
}
