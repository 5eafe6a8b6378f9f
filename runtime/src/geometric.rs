//! The geometric layer: 255 where a point lies strictly between `z_min` and `h_max`, else 100.

use crate::grid::GridSpec;
use crate::output::TickStats;

/// Geometric cost of an obstacle cell.
pub const OBSTACLE: u8 = 255;
/// Geometric cost of a free cell.
pub const FREE: u8 = 100;

/// The mantissa bits of a double.
const MANTISSA: u64 = (1 << 52) - 1;

/// `2^52`: adding it to a value in `[0, 2^52)` rounds that value to an integer, exactly.
const MAGIC: f64 = 4_503_599_627_370_496.0;

/// Where the points land: grid origin, inverse resolution, size and height band.
#[derive(Clone, Copy)]
struct Binning {
    origin: [f64; 2],
    inv: f64,
    size: [f64; 2],
    width: usize,
    band: [f64; 2],
}

impl Binning {
    fn new(spec: &GridSpec, z_min: f64, h_max: f64) -> Self {
        Self {
            origin: spec.origin,
            inv: 1.0 / spec.resolution,
            size: [spec.width as f64, spec.height as f64],
            width: spec.width,
            band: [z_min, h_max],
        }
    }

    /// Returns whether a point is on the grid, whether it is an obstacle, and its cell
    /// (some arbitrary index when off the grid). NaN and infinities fail the range tests.
    #[inline]
    fn bin(&self, [x, y, z]: [f64; 3]) -> (bool, bool, usize) {
        let f = [(x - self.origin[0]) * self.inv, (y - self.origin[1]) * self.inv];
        let on_grid = (f[0] >= 0.0) & (f[0] < self.size[0]) & (f[1] >= 0.0) & (f[1] < self.size[1]);
        let obstacle = on_grid & (z > self.band[0]) & (z < self.band[1]);
        let [ix, iy] = f.map(floor_bits);
        (on_grid, obstacle, iy.wrapping_mul(self.width).wrapping_add(ix))
    }
}

/// Marks obstacle cells of `geo` (already filled with [`FREE`]) and counts what was dropped.
pub fn mark_points(
    geo: &mut [u8],
    spec: &GridSpec,
    points: &[[f64; 3]],
    z_min: f64,
    h_max: f64,
    stats: &mut TickStats,
) {
    let binning = Binning::new(spec, z_min, h_max);
    let (mut on_grid_count, mut obstacles) = (0usize, 0usize);
    for point in points {
        let (on_grid, obstacle, cell) = binning.bin(*point);
        on_grid_count += usize::from(on_grid);
        obstacles += usize::from(obstacle);
        // Branch-free: free cells hold 100 and obstacles 255, so OR-ing 255 marks a cell
        // and OR-ing 0 (every dropped point, into whichever cell it names) changes nothing.
        if let Some(c) = geo.get_mut(cell) {
            *c |= u8::from(obstacle).wrapping_neg();
        }
    }
    record(stats, points, spec, on_grid_count, obstacles);
}

/// Returns `floor(v)` for `v` in `[0, 2^52)` without a saturating cast (other inputs give
/// some value the caller discards): `v + 2^52` rounds `v` to the nearest integer, exactly,
/// into the low mantissa bits, and one less is the floor when that rounded up.
fn floor_bits(v: f64) -> usize {
    let t = v + MAGIC;
    let rounded_up = (t - MAGIC) > v;
    (t.to_bits().wrapping_sub(u64::from(rounded_up)) & MANTISSA) as usize
}

/// Writes the point counts of a tick.
fn record(stats: &mut TickStats, points: &[[f64; 3]], spec: &GridSpec, on_grid_count: usize, obstacles: usize) {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_bits_is_the_floor_at_and_around_integers() {
        for k in [0u32, 1, 2, 199, 200, 4095, 1 << 20] {
            let v = f64::from(k);
            assert_eq!(floor_bits(v), k as usize);
            assert_eq!(floor_bits(v + 0.5), k as usize);
            if k > 0 {
                let below = f64::from_bits(v.to_bits() - 1);
                assert_eq!(floor_bits(below), k as usize - 1, "just below {k}");
            }
            assert_eq!(
                floor_bits(f64::from_bits(v.to_bits() + 1)),
                k as usize,
                "just above {k}"
            );
        }
        assert_eq!(floor_bits(1e-300), 0);
        assert_eq!(floor_bits(0.999_999_999_999), 0);
    }

    #[test]
    fn dropped_points_mark_nothing() {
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
        mark_points(&mut geo, &spec, &points, 0.05, 1.2, &mut stats);
        assert!(geo.iter().all(|c| *c == FREE));
        assert_eq!(stats.points_obstacle, 0);
        mark_points(&mut geo, &spec, &[[0.2499, 0.1499, 0.5]], 0.05, 1.2, &mut stats);
        let marked: Vec<usize> = (0..geo.len()).filter(|i| geo[*i] == OBSTACLE).collect();
        assert_eq!(marked, vec![4 * 7 + 6]);
    }
}
