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
    let (mut on_grid_count, mut obstacles) = (0usize, 0usize);
    // Branch-free: free cells hold 100 and obstacles 255, so OR-ing 255 marks a cell and
    // OR-ing 0 changes nothing. NaN and infinities fail the range tests by themselves.
    for &[x, y, z] in points {
        let fx = (x - x0) * inv;
        let fy = (y - y0) * inv;
        let on_grid = (fx >= 0.0) & (fx < w) & (fy >= 0.0) & (fy < h);
        let obstacle = on_grid & (z > z_min) & (z < h_max);
        on_grid_count += usize::from(on_grid);
        obstacles += usize::from(obstacle);
        // Truncation is the floor for on-grid points; a dropped point ORs 0 into some cell
        // (its own or the last one; negative indices wrap to huge values and clamp there).
        let cell = (fy as i64).wrapping_mul(width as i64).wrapping_add(fx as i64) as u64;
        if let Some(c) = geo.get_mut(cell.min(last) as usize) {
            *c |= u8::from(obstacle).wrapping_neg();
        }
    }
    let (non_finite, on_grid_non_finite) = count_non_finite(points, spec);
    let on_grid_finite = on_grid_count.saturating_sub(on_grid_non_finite);
    let off_grid = points.len().saturating_sub(non_finite + on_grid_finite);
    let out_of_height = on_grid_finite.saturating_sub(obstacles);
    stats.points_total = points.len();
    stats.points_non_finite = non_finite;
    stats.points_off_grid = off_grid;
    stats.points_out_of_height = out_of_height;
    stats.points_obstacle = obstacles;
}

/// Counts points with a NaN or infinite coordinate, and how many of them the binning
/// loop saw on the grid (finite x and y inside it, z not finite).
fn count_non_finite(points: &[[f64; 3]], spec: &GridSpec) -> (usize, usize) {
    // Fast path: a vectorisable scan of every coordinate finds none in almost every frame.
    let any = points
        .as_flattened()
        .iter()
        .map(|v| usize::from(*v * 0.0 != 0.0))
        .sum::<usize>();
    if any == 0 {
        return (0, 0);
    }
    let bad = points.iter().filter(|p| !p.iter().all(|v| v.is_finite()));
    bad.fold((0, 0), |(n, on), p| {
        let xy_on_grid = spec.cell_of(nalgebra::Point2::new(p[0], p[1])).is_some();
        (n + 1, on + usize::from(xy_on_grid))
    })
}
