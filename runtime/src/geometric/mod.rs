//! The geometric layer: 255 where a point lies strictly between `z_min` and `h_max`, else 100.
//!
//! A point's cell is the one [`GridSpec::cell_of`] names. On x86-64 the points are binned
//! four at a time with AVX2 where the CPU has it ([`avx2`]), else two at a time with SSE2
//! ([`sse2`]); elsewhere, and for the last few points, one at a time. All give the same
//! cells and counts, which a property test checks.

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
#[derive(Debug, Clone, Copy)]
pub struct Binning {
    origin: [f64; 2],
    inv: f64,
    size: [f64; 2],
    width: usize,
    band: [f64; 2],
}

/// What binning a run of points counted.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Counts {
    /// Points whose x and y fall on the grid (NaN never does).
    pub on_grid: usize,
    /// Points marked as obstacles.
    pub obstacles: usize,
    /// Sum of every point's coordinates (the wide kernels add x and y in grid units): finite
    /// unless some coordinate is NaN or infinite, or the sum overflows, which only sends the
    /// caller to the exact count.
    pub sum: f64,
}

impl Counts {
    fn add(self, other: Counts) -> Counts {
        Counts {
            on_grid: self.on_grid + other.on_grid,
            obstacles: self.obstacles + other.obstacles,
            sum: self.sum + other.sum,
        }
    }
}

impl Binning {
    /// Prepares the binning of a grid and height band.
    pub fn new(spec: &GridSpec, z_min: f64, h_max: f64) -> Self {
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

    /// Marks the obstacle cells of `points` in `geo`, one point at a time.
    pub fn mark_scalar(&self, geo: &mut [u8], points: &[[f64; 3]]) -> Counts {
        let mut counts = Counts::default();
        for point in points {
            let (on_grid, obstacle, cell) = self.bin(*point);
            counts.on_grid += usize::from(on_grid);
            counts.obstacles += usize::from(obstacle);
            counts.sum += point[0] + point[1] + point[2];
            // Branch-free: free cells hold 100 and obstacles 255, so OR-ing 255 marks a cell
            // and OR-ing 0 (every dropped point, into whichever cell it names) changes nothing.
            if let Some(c) = geo.get_mut(cell) {
                *c |= u8::from(obstacle).wrapping_neg();
            }
        }
        counts
    }

    /// Marks the obstacle cells of `points` in `geo`, as fast as the CPU allows: AVX2 when
    /// it has it, else SSE2 (every x86-64 CPU), else one point at a time.
    pub fn mark(&self, geo: &mut [u8], points: &[[f64; 3]]) -> Counts {
        #[cfg(target_arch = "x86_64")]
        if let Some(wide) = avx2::Wide::new(self) {
            return self.mark_wide(geo, points, |geo, quads, sink| wide.mark(geo, quads, sink));
        }
        #[cfg(target_arch = "x86_64")]
        if let Some(wide) = sse2::Wide::new(self) {
            return self.mark_wide(geo, points, |geo, quads, sink| wide.mark(geo, quads, sink));
        }
        self.mark_scalar(geo, points)
    }

    /// Marks `points` with a wide kernel, which bins four points per step and stores 255
    /// for each: an obstacle's into its own cell, any other's into `sink`, a cell already
    /// marked. So the points up to the first obstacle go one at a time, its cell is the
    /// sink, and the kernel takes the rest but the last few.
    pub fn mark_wide(
        &self,
        geo: &mut [u8],
        points: &[[f64; 3]],
        kernel: impl FnOnce(&mut [u8], &[[[f64; 3]; 4]], usize) -> Counts,
    ) -> Counts {
        let Some(first) = points.iter().position(|p| self.bin(*p).1) else {
            return self.mark_scalar(geo, points);
        };
        let (head, tail) = points.split_at(first + 1);
        let counts = self.mark_scalar(geo, head);
        let sink = head.last().map_or(0, |p| self.bin(*p).2);
        let (quads, rest) = tail.as_chunks::<4>();
        counts.add(kernel(geo, quads, sink)).add(self.mark_scalar(geo, rest))
    }
}

#[cfg(target_arch = "x86_64")]
pub mod avx2;
#[cfg(target_arch = "x86_64")]
pub mod sse2;

/// Marks obstacle cells of `geo` (already filled with [`FREE`]) and counts what was dropped.
pub fn mark_points(
    geo: &mut [u8],
    spec: &GridSpec,
    points: &[[f64; 3]],
    z_min: f64,
    h_max: f64,
    stats: &mut TickStats,
) {
    let counts = Binning::new(spec, z_min, h_max).mark(geo, points);
    record(stats, points, spec, counts);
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
fn record(stats: &mut TickStats, points: &[[f64; 3]], spec: &GridSpec, counts: Counts) {
    let (non_finite, on_grid_non_finite) = if counts.sum.is_finite() {
        (0, 0)
    } else {
        count_non_finite(points, spec)
    };
    let on_grid_finite = counts.on_grid.saturating_sub(on_grid_non_finite);
    let off_grid = points.len().saturating_sub(non_finite + on_grid_finite);
    let out_of_height = on_grid_finite.saturating_sub(counts.obstacles);
    stats.points_total = points.len();
    stats.points_non_finite = non_finite;
    stats.points_off_grid = off_grid;
    stats.points_out_of_height = out_of_height;
    stats.points_obstacle = counts.obstacles;
}

/// Counts points with a NaN or infinite coordinate, and how many of them the binning
/// loop saw on the grid (finite x and y inside it, z not finite).
fn count_non_finite(points: &[[f64; 3]], spec: &GridSpec) -> (usize, usize) {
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

    /// A coordinate on, beside or far from cell boundaries, or not finite.
    fn coordinate(origin: f64, cells: usize) -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        let r = 0.05;
        let edge = (0..=cells as i64 + 1).prop_map(move |k| origin + k as f64 * r);
        let beside = (edge.clone(), -3i64..=3).prop_map(|(v, d)| f64::from_bits(v.to_bits().wrapping_add_signed(d)));
        prop_oneof![
            6 => (origin - 0.2)..(origin + cells as f64 * r + 0.2),
            3 => edge,
            3 => beside,
            1 => Just(-0.0),
            1 => Just(f64::NAN),
            1 => prop_oneof![Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(1e300), Just(-3e9), Just(3e9)],
        ]
    }

    proptest::proptest! {
        #[test]
        fn every_binning_marks_the_cells_cell_of_names(
            origin in prop_oneof_origin(),
            (width, height) in (1usize..40, 1usize..40),
            seeds in proptest::collection::vec((0u8..6, 0u8..6, -0.2..1.5f64), 0..64),
            coords in proptest::collection::vec((coordinate(0.0, 40), coordinate(0.0, 40)), 64),
        ) {
            let spec = GridSpec { resolution: 0.05, width, height, origin: [origin, origin] };
            // Shift the generated coordinates onto this grid's origin (not at 0, where adding
            // would turn -0.0 into 0.0 and the edges are exact as generated).
            let shift = |v: f64| if origin == 0.0 { v } else { v + origin };
            let points: Vec<[f64; 3]> = seeds.iter().zip(&coords).map(|(&(_, _, z), &(x, y))| [shift(x), shift(y), z]).collect();
            let binning = Binning::new(&spec, 0.05, 1.2);
            let mut scalar = vec![FREE; spec.len()];
            let counts = binning.mark_scalar(&mut scalar, &points);
            let any_non_finite = points.iter().any(|p| p.iter().any(|v| !v.is_finite()));
            for (path, (fast, fast_counts)) in wide_paths(&binning, spec.len(), &points) {
                proptest::prop_assert_eq!(&fast, &scalar, "{}", path);
                let (on_grid, obstacles) = (fast_counts.on_grid, fast_counts.obstacles);
                proptest::prop_assert_eq!((on_grid, obstacles), (counts.on_grid, counts.obstacles), "{}", path);
                if any_non_finite {
                    proptest::prop_assert!(!fast_counts.sum.is_finite() && !counts.sum.is_finite(), "{}", path);
                }
            }
            let mut reference = vec![FREE; spec.len()];
            for p in &points {
                let cell = spec.cell_of(nalgebra::Point2::new(p[0], p[1]));
                if let (Some((ix, iy)), true) = (cell, p[2] > 0.05 && p[2] < 1.2) {
                    reference[iy * width + ix] = OBSTACLE;
                }
            }
            proptest::prop_assert_eq!(&scalar, &reference);
        }
    }

    #[test]
    fn a_layer_shorter_than_the_grid_gets_only_the_cells_it_has() {
        let spec = GridSpec {
            resolution: 0.05,
            width: 10,
            height: 10,
            origin: [0.0, 0.0],
        };
        let points: Vec<[f64; 3]> = (0..40)
            .map(|k| [0.0125 * f64::from(k), 0.0375 * f64::from(k), 0.5])
            .collect();
        let binning = Binning::new(&spec, 0.05, 1.2);
        for len in [0, 1, 7, 33, 99] {
            let mut scalar = vec![FREE; len];
            let counts = binning.mark_scalar(&mut scalar, &points);
            for (path, (fast, fast_counts)) in wide_paths(&binning, len, &points) {
                assert_eq!(fast, scalar, "{path}, {len} cells");
                assert_eq!(fast_counts.obstacles, counts.obstacles, "{path}, {len} cells");
            }
            assert_eq!(
                counts.obstacles, 14,
                "the points on the grid count, whether or not the layer has their cell"
            );
        }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_widest_kernel_this_cpu_has_is_tested() {
        let spec = GridSpec {
            resolution: 0.05,
            width: 4,
            height: 4,
            origin: [0.0, 0.0],
        };
        let paths = wide_paths(&Binning::new(&spec, 0.05, 1.2), spec.len(), &[]);
        let names: Vec<&str> = paths.iter().map(|(name, _)| *name).collect();
        assert!(names.contains(&"sse2"));
        assert_eq!(names.contains(&"avx2"), std::is_x86_feature_detected!("avx2"));
    }

    /// Marks the points by every path this CPU can run: the dispatch, and each wide kernel.
    fn wide_paths(binning: &Binning, cells: usize, points: &[[f64; 3]]) -> Vec<(&'static str, (Vec<u8>, Counts))> {
        let run = |f: &dyn Fn(&mut [u8]) -> Counts| {
            let mut geo = vec![FREE; cells];
            let counts = f(&mut geo);
            (geo, counts)
        };
        let mut paths = vec![("dispatch", run(&|geo| binning.mark(geo, points)))];
        #[cfg(target_arch = "x86_64")]
        {
            if let Some(wide) = sse2::Wide::new(binning) {
                let kernel = |geo: &mut [u8]| binning.mark_wide(geo, points, |g, q, s| wide.mark(g, q, s));
                paths.push(("sse2", run(&kernel)));
            }
            if let Some(wide) = avx2::Wide::new(binning) {
                let kernel = |geo: &mut [u8]| binning.mark_wide(geo, points, |g, q, s| wide.mark(g, q, s));
                paths.push(("avx2", run(&kernel)));
            }
        }
        paths
    }

    fn prop_oneof_origin() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![Just(0.0), Just(-1.0), Just(0.3), -5.0..5.0f64]
    }
}
