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
    let last = (geo.len() as u64).saturating_sub(1);
    let (mut non_finite, mut on_grid_count, mut obstacles) = (0usize, 0usize, 0usize);
    // Branch-free: free cells hold 100 and obstacles 255, so OR-ing 255 marks a cell and
    // OR-ing 0 changes nothing.
    for &[x, y, z] in points {
        let finite = (x * 0.0 == 0.0) & (y * 0.0 == 0.0) & (z * 0.0 == 0.0);
        let fx = (x - x0) * inv;
        let fy = (y - y0) * inv;
        let on_grid = finite & (fx >= 0.0) & (fx < w) & (fy >= 0.0) & (fy < h);
        let obstacle = on_grid & (z > z_min) & (z < h_max);
        non_finite += usize::from(!finite);
        on_grid_count += usize::from(on_grid);
        obstacles += usize::from(obstacle);
        // Truncation is the floor for on-grid points; a dropped point ORs 0 into some cell
        // (its own or the last one; negative indices wrap to huge values and clamp there).
        let cell = (fy as i64).wrapping_mul(width as i64).wrapping_add(fx as i64) as u64;
        if let Some(c) = geo.get_mut(cell.min(last) as usize) {
            *c |= u8::from(obstacle).wrapping_neg();
        }
    }
    let off_grid = points.len() - non_finite - on_grid_count;
    let out_of_height = on_grid_count - obstacles;
    stats.points_total = points.len();
    stats.points_non_finite = non_finite;
    stats.points_off_grid = off_grid;
    stats.points_out_of_height = out_of_height;
    stats.points_obstacle = points.len() - non_finite - off_grid - out_of_height;
}
