//! The cells a box covers: those whose centres lie inside the closed box, clipped to the grid.

use crate::grid::GridSpec;

/// An inclusive, non-empty rectangle of cells inside the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CellRect {
    /// First column.
    pub ix0: usize,
    /// Last column (inclusive).
    pub ix1: usize,
    /// First row.
    pub iy0: usize,
    /// Last row (inclusive).
    pub iy1: usize,
}

impl CellRect {
    /// Returns the number of columns.
    pub fn width(&self) -> usize {
        (self.ix1 + 1).saturating_sub(self.ix0)
    }

    /// Returns the number of rows.
    pub fn height(&self) -> usize {
        (self.iy1 + 1).saturating_sub(self.iy0)
    }

    /// Returns the number of cells.
    pub fn len(&self) -> usize {
        self.width() * self.height()
    }

    /// Returns whether the rectangle has no cell (never, by construction).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Returns the cells whose centres lie inside the closed box `[xmin, ymin, xmax, ymax]`,
/// or `None` when it covers no cell centre (also for NaN or inverted boxes).
pub fn covered_cells(spec: &GridSpec, bbox: [f64; 4]) -> Option<CellRect> {
    let [xmin, ymin, xmax, ymax] = bbox;
    let (ix0, ix1) = axis_range(spec.origin[0], spec.resolution, spec.width, xmin, xmax)?;
    let (iy0, iy1) = axis_range(spec.origin[1], spec.resolution, spec.height, ymin, ymax)?;
    Some(CellRect { ix0, ix1, iy0, iy1 })
}

/// Returns the centre coordinate of cell `i` along one axis, as [`GridSpec::cell_center`] computes it.
pub fn centre(origin: f64, resolution: f64, i: usize) -> f64 {
    origin + (i as f64 + 0.5) * resolution
}

fn axis_range(origin: f64, r: f64, n: usize, lo: f64, hi: f64) -> Option<(usize, usize)> {
    if n == 0 || lo.is_nan() || hi.is_nan() || lo > hi {
        return None;
    }
    let first = first_at_or_above(origin, r, n, lo)?;
    let last = last_at_or_below(origin, r, n, hi)?;
    (first <= last).then_some((first, last))
}

/// Returns the smallest cell whose centre is `>= lo`.
fn first_at_or_above(origin: f64, r: f64, n: usize, lo: f64) -> Option<usize> {
    let i = count_below(origin, r, n, guess(origin, r, n, lo), |c| c < lo);
    (i < n).then_some(i)
}

/// Returns the largest cell whose centre is `<= hi`.
fn last_at_or_below(origin: f64, r: f64, n: usize, hi: f64) -> Option<usize> {
    count_below(origin, r, n, guess(origin, r, n, hi), |c| c <= hi).checked_sub(1)
}

/// Returns how many centres lie below `v` to within rounding, `round((v - origin) / r)`,
/// clamped to `0..=n`.
fn guess(origin: f64, r: f64, n: usize, v: f64) -> usize {
    ((v - origin) / r + 0.5).clamp(0.0, n as f64) as usize
}

/// Returns how many cells (out of `n`, in order) have a centre for which `below` holds,
/// starting from a guess. Centres increase with the index, so `below` holds for a prefix.
fn count_below(origin: f64, r: f64, n: usize, guess: usize, below: impl Fn(f64) -> bool) -> usize {
    let holds = |i: usize| below(centre(origin, r, i));
    let g = guess.min(n);
    let before_holds = g == 0 || holds(g - 1);
    let here_fails = g == n || !holds(g);
    // The guess is right or one off; a search settles the rest (and absurd magnitudes).
    let (mut lo, mut hi) = match (before_holds, here_fails) {
        (true, true) => return g,
        (true, false) => (g + 1, n),
        (false, _) => (0, g - 1),
    };
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if holds(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Iterates over the rectangle's rows of a row-major slice, each clipped to the rectangle's columns.
pub fn rect_rows<T>(data: &[T], width: usize, rect: CellRect) -> impl Iterator<Item = &[T]> {
    data.chunks_exact(width.max(1))
        .skip(rect.iy0)
        .take(rect.height())
        .filter_map(move |row| row.get(rect.ix0..=rect.ix1))
}

/// Iterates mutably over the rectangle's rows of a row-major slice, clipped to its columns.
pub fn rect_rows_mut<T>(data: &mut [T], width: usize, rect: CellRect) -> impl Iterator<Item = &mut [T]> {
    data.chunks_exact_mut(width.max(1))
        .skip(rect.iy0)
        .take(rect.height())
        .filter_map(move |row| row.get_mut(rect.ix0..=rect.ix1))
}

/// Iterates mutably over the rectangle's rows of two row-major slices of the same grid at once.
pub fn rect_row_pairs_mut<'a, T, U>(
    a: &'a mut [T],
    b: &'a mut [U],
    width: usize,
    rect: CellRect,
) -> impl Iterator<Item = (&'a mut [T], &'a mut [U])> {
    let rows = a.chunks_exact_mut(width.max(1)).zip(b.chunks_exact_mut(width.max(1)));
    let columns = rect.ix0..=rect.ix1;
    rows.skip(rect.iy0).take(rect.height()).filter_map(move |(ra, rb)| {
        let (ra, rb) = (ra.get_mut(columns.clone())?, rb.get_mut(columns.clone())?);
        Some((ra, rb))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> GridSpec {
        GridSpec {
            resolution: 0.05,
            width: 200,
            height: 200,
            origin: [-5.0, -5.0],
        }
    }

    #[test]
    fn closed_box_includes_centres_on_its_edges() {
        let s = spec();
        let r = covered_cells(&s, [1.0, -0.5, 2.0, 0.5]).unwrap();
        assert_eq!((r.ix0, r.ix1, r.iy0, r.iy1), (120, 139, 90, 109));
        let c = s.cell_center(120, 90).unwrap();
        let on_edge = covered_cells(&s, [c.x, c.y, c.x, c.y]).unwrap();
        assert_eq!((on_edge.ix0, on_edge.ix1, on_edge.iy0, on_edge.iy1), (120, 120, 90, 90));
    }

    #[test]
    fn off_grid_and_empty_boxes_cover_nothing() {
        let s = spec();
        assert_eq!(covered_cells(&s, [10.0, 10.0, 11.0, 11.0]), None);
        assert_eq!(covered_cells(&s, [0.01, 0.01, 0.02, 0.02]), None);
        assert_eq!(covered_cells(&s, [1.0, 1.0, 0.0, 2.0]), None);
        let clipped = covered_cells(&s, [-100.0, 4.9, 100.0, 100.0]).unwrap();
        assert_eq!((clipped.ix0, clipped.ix1, clipped.iy0, clipped.iy1), (0, 199, 198, 199));
    }

    #[test]
    fn a_bad_guess_still_counts_exactly() {
        let below = |c: f64| c < 0.3;
        // Centres -0.975, -0.925, ...: those below 0.3 are cells 0..=25.
        for guess in [0, 1, 24, 25, 26, 27, 39, 40, 1000] {
            assert_eq!(count_below(-1.0, 0.05, 40, guess, below), 26, "guess {guess}");
        }
        assert_eq!(count_below(-1.0, 0.05, 40, 7, |_| true), 40);
        assert_eq!(count_below(-1.0, 0.05, 40, 7, |_| false), 0);
        assert_eq!(count_below(-1.0, 0.05, 0, 7, |_| true), 0);
    }

    /// An edge on, beside or between cell centres, or far off the grid.
    fn edge() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        let centre_of = (-3i32..45).prop_map(|k| -1.0 + (f64::from(k) + 0.5) * 0.05);
        let beside =
            (centre_of.clone(), -2i64..=2).prop_map(|(v, d)| f64::from_bits(v.to_bits().wrapping_add_signed(d)));
        prop_oneof![4 => -1.5..1.5f64, 3 => centre_of, 3 => beside, 1 => Just(-1e300), 1 => Just(1e300)]
    }

    proptest::proptest! {
        #[test]
        fn covered_cells_are_the_centres_inside_the_box(a in edge(), b in edge(), c in edge(), d in edge(), n in 1usize..40) {
            let s = GridSpec { resolution: 0.05, width: n, height: 40 - n + 1, origin: [-1.0, -1.0] };
            let bbox = [a.min(b), c.min(d), a.max(b), c.max(d)];
            let inside = |i: usize, lo: f64, hi: f64| (lo..=hi).contains(&centre(-1.0, 0.05, i));
            let xs: Vec<usize> = (0..s.width).filter(|i| inside(*i, bbox[0], bbox[2])).collect();
            let ys: Vec<usize> = (0..s.height).filter(|i| inside(*i, bbox[1], bbox[3])).collect();
            let expected = match (xs.first(), xs.last(), ys.first(), ys.last()) {
                (Some(&ix0), Some(&ix1), Some(&iy0), Some(&iy1)) => Some(CellRect { ix0, ix1, iy0, iy1 }),
                _ => None,
            };
            proptest::prop_assert_eq!(covered_cells(&s, bbox), expected);
        }
    }
}
