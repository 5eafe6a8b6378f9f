//! The geometric layer: 255 where a point lies strictly between `z_min` and `h_max`, else 100.
//!
//! A point's cell is the one [`GridSpec::cell_of`] names (through its [`crate::grid::Locator`]). Points with a NaN or infinite
//! coordinate, points off the grid and points outside the height band are counted in
//! [`TickStats`] so a caller can see what was dropped.

use crate::grid::{GridSpec, Locator};
use crate::output::TickStats;

/// Geometric cost of an obstacle cell.
pub const OBSTACLE: u8 = 255;
/// Geometric cost of a free cell.
pub const FREE: u8 = 100;

/// The geometric layer's working buffer: one byte per cell, and one spare cell at the end.
///
/// Every point stores 255: an obstacle into its cell, any other point into the spare
/// cell. So the loop stores without a branch and without reading the layer back, whatever
/// order the kinds of points come in (they come in no order a CPU could predict).
#[derive(Debug, Clone, Default)]
pub struct Binning {
    cells: Vec<u8>,
}

impl Binning {
    /// Marks obstacle cells of `geo` (one byte per cell of `spec`, every cell [`FREE`]
    /// on entry) and counts what was dropped.
    pub fn mark(
        &mut self,
        geo: &mut [u8],
        spec: &GridSpec,
        points: &[[f64; 3]],
        band: (f64, f64),
        stats: &mut TickStats,
    ) {
        let (z_min, h_max) = band;
        let spare = geo.len();
        self.cells.clear();
        self.cells.resize(spare + 1, FREE);
        let locator = spec.locator();
        let (mut on_grid, mut obstacles, mut finite_probe) = (0, 0, 0.0);
        for &[x, y, z] in points {
            let (fx, fy) = locator.scaled(x, y);
            let on = locator.contains(fx, fy);
            let obstacle = on & (z > z_min) & (z < h_max);
            on_grid += usize::from(on);
            obstacles += usize::from(obstacle);
            // Zero times a finite sum is zero, times an infinite or NaN one NaN: the probe
            // stays 0 when every coordinate is finite (a sum that overflows only sends us to
            // the exact count).
            finite_probe += (x + y + z) * 0.0;
            // The kinds of points come in no order a CPU could predict: select, don't branch.
            let target = std::hint::select_unpredictable(obstacle, locator.flat(fx, fy), spare);
            // An obstacle's cell is on the grid, so `target` is at most `spare`.
            self.cells[target.min(spare)] = OBSTACLE;
        }
        geo.copy_from_slice(&self.cells[..spare]);
        // NaN and infinite x or y fail the grid's range tests; only a non-finite z on the
        // grid counted as on it. The exact count runs only when some coordinate is not finite.
        let (non_finite, non_finite_on_grid) = if finite_probe == 0.0 {
            (0, 0)
        } else {
            count_non_finite(points, &locator)
        };
        let on_grid = on_grid - non_finite_on_grid;
        stats.points_total = points.len();
        stats.points_non_finite = non_finite;
        stats.points_off_grid = points.len() - non_finite - on_grid;
        stats.points_out_of_height = on_grid - obstacles;
        stats.points_obstacle = obstacles;
    }
}

/// Counts points with a NaN or infinite coordinate, and how many of them have x and y on
/// the grid.
fn count_non_finite(points: &[[f64; 3]], locator: &Locator) -> (usize, usize) {
    let bad = points.iter().filter(|p| !p.iter().all(|v| v.is_finite()));
    bad.fold((0, 0), |(n, on), p| {
        (n + 1, on + usize::from(locator.index_of(p[0], p[1]).is_some()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dropped_points_mark_nothing_and_are_counted() {
        let spec = GridSpec {
            resolution: 0.05,
            width: 7,
            height: 5,
            origin: [-0.1, -0.1],
        };
        let mut geo = vec![FREE; spec.len()];
        let far = -(2f64.powi(51)) + 10.0;
        let points = [
            [-0.1000001, 0.0, 0.5],
            [0.0, -0.2, 0.5],
            [0.25, 0.0, 0.5],
            [far, far, 0.5],
            [-far, 0.0, 0.5],
            [f64::NAN, 0.0, 0.5],
            [0.0, f64::INFINITY, 0.5],
            [0.0, 0.0, 3.0],
            [0.0, 0.0, f64::NAN],
        ];
        let mut stats = TickStats::default();
        let mut binning = Binning::default();
        binning.mark(&mut geo, &spec, &points, (0.05, 1.2), &mut stats);
        assert!(geo.iter().all(|c| *c == FREE));
        assert_eq!(
            (
                stats.points_non_finite,
                stats.points_off_grid,
                stats.points_out_of_height,
                stats.points_obstacle
            ),
            (3, 5, 1, 0)
        );
        binning.mark(&mut geo, &spec, &[[0.2499, 0.1499, 0.5]], (0.05, 1.2), &mut stats);
        let marked: Vec<usize> = (0..geo.len()).filter(|i| geo[*i] == OBSTACLE).collect();
        assert_eq!(marked, vec![4 * 7 + 6]);
        assert_eq!(stats.points_total, 1);
    }
}
