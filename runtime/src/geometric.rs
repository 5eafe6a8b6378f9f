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
    let (mut on_grid_count, mut obstacles) = (0usize, 0usize);
    // Branch-free: free cells hold 100 and obstacles 255, so OR-ing 255 marks a cell and
    // OR-ing 0 changes nothing. Non-finite points fail the range tests.
    for &[x, y, z] in points {
        let fx = (x - x0) * inv;
        let fy = (y - y0) * inv;
        let on_grid = (fx >= 0.0) & (fx < w) & (fy >= 0.0) & (fy < h) & (z.abs() < f64::INFINITY);
        let obstacle = on_grid & (z > z_min) & (z < h_max);
        on_grid_count += usize::from(on_grid);
        obstacles += usize::from(obstacle);
        // Truncation is the floor for on-grid points; a dropped point ORs 0 into some cell
        // near its own (not one shared cell, which would chain every write through it).
        // (i32 casts are cheaper than usize ones; grids are far below 2^31 cells per side.)
        let (ix, iy) = (
            fx.max(0.0).min(w - 1.0) as i32 as usize,
            fy.max(0.0).min(h - 1.0) as i32 as usize,
        );
        if let Some(c) = geo.get_mut(iy * width + ix) {
            *c |= u8::from(obstacle).wrapping_neg();
        }
    }
    let dropped = points.len() - on_grid_count;
    let non_finite = if dropped > 0 { count_non_finite(points) } else { 0 };
    let (off_grid, out_of_height) = (dropped - non_finite, on_grid_count - obstacles);
    stats.points_total = points.len();
    stats.points_non_finite = non_finite;
    stats.points_off_grid = off_grid;
    stats.points_out_of_height = out_of_height;
    stats.points_obstacle = points.len() - non_finite - off_grid - out_of_height;
}

/// Counts points with a NaN or infinite coordinate.
fn count_non_finite(points: &[[f64; 3]]) -> usize {
    points.iter().filter(|p| !p.iter().all(|v| v.is_finite())).count()
}
