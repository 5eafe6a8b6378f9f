//! The geometric layer: 255 where a point lies strictly between `z_min` and `h_max`, else 100.

use crate::grid::GridSpec;
use crate::output::TickStats;

/// Geometric cost of an obstacle cell.
pub const OBSTACLE: u8 = 255;
/// Geometric cost of a free cell.
pub const FREE: u8 = 100;

/// Marks obstacle cells of `geo` (already filled with [`FREE`]) and counts what was dropped.
pub fn mark_points(
    geo: &mut [u8],
    spec: &GridSpec,
    points: &[[f64; 3]],
    z_min: f64,
    h_max: f64,
    stats: &mut TickStats,
) {
    let inv = 1.0 / spec.resolution;
    let (x0, y0) = (spec.origin[0], spec.origin[1]);
    let (w, h) = (spec.width as f64, spec.height as f64);
    let width = spec.width;
    let (mut non_finite, mut off_grid, mut out_of_height) = (0usize, 0usize, 0usize);
    for &[x, y, z] in points {
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            non_finite += 1;
            continue;
        }
        let fx = (x - x0) * inv;
        let fy = (y - y0) * inv;
        if !(fx >= 0.0 && fx < w && fy >= 0.0 && fy < h) {
            off_grid += 1;
            continue;
        }
        if !(z > z_min && z < h_max) {
            out_of_height += 1;
            continue;
        }
        if let Some(cell) = geo.get_mut(fy as usize * width + fx as usize) {
            *cell = OBSTACLE;
        }
    }
    stats.points_total = points.len();
    stats.points_non_finite = non_finite;
    stats.points_off_grid = off_grid;
    stats.points_out_of_height = out_of_height;
    stats.points_obstacle = points.len() - non_finite - off_grid - out_of_height;
}
