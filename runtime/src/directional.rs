//! The directional layer: the gradient across each side rule's (enlarged) box, along the
//! lateral axis of the robot's heading.

use crate::cells::{centre, rect_row_pairs_mut, CellRect};
use crate::curve::{Curve, BINS};
use crate::gradient::degenerate_cost;
use crate::grid::GridSpec;

/// Lateral extents below this many metres make a box degenerate.
pub const DEGENERATE_SPAN: f64 = 1e-9;

/// A box's placement on the lateral axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lateral {
    /// Box centre, x.
    pub cx: f64,
    /// Box centre, y.
    pub cy: f64,
    /// Unit vector to the robot's left, x (`-sin yaw`).
    pub lx: f64,
    /// Unit vector to the robot's left, y (`cos yaw`).
    pub ly: f64,
    /// Left boundary `u1 = s_max`.
    pub u1: f64,
    /// Right boundary `u3 = s_min`.
    pub u3: f64,
}

impl Lateral {
    /// Places a box `[xmin, ymin, xmax, ymax]` on the lateral axis of heading `yaw`.
    pub fn of_box(bbox: [f64; 4], yaw: f64) -> Self {
        let [xmin, ymin, xmax, ymax] = bbox;
        let (cx, cy) = ((xmin + xmax) / 2.0, (ymin + ymax) / 2.0);
        let (lx, ly) = (-yaw.sin(), yaw.cos());
        let corners = [(xmin, ymin), (xmax, ymin), (xmin, ymax), (xmax, ymax)];
        let s = corners.map(|(x, y)| (x - cx) * lx + (y - cy) * ly);
        let u1 = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let u3 = s.iter().copied().fold(f64::INFINITY, f64::min);
        Self { cx, cy, lx, ly, u1, u3 }
    }

    /// Returns the lateral coordinate `s = dot(p - c, left)` of a point.
    pub fn s(&self, x: f64, y: f64) -> f64 {
        (x - self.cx) * self.lx + (y - self.cy) * self.ly
    }

    /// Returns `t = (u1 - s) / (u1 - u3)` of a point (unclamped).
    pub fn t(&self, x: f64, y: f64) -> f64 {
        (self.u1 - self.s(x, y)) / (self.u1 - self.u3)
    }

    /// Returns whether the box has no lateral extent.
    pub fn is_degenerate(&self) -> bool {
        let span = self.u1 - self.u3;
        span.is_nan() || span < DEGENERATE_SPAN
    }
}

/// Returns a box enlarged by `margin` on every side.
pub fn enlarged(bbox: [f64; 4], margin: f64) -> [f64; 4] {
    let [xmin, ymin, xmax, ymax] = bbox;
    [xmin - margin, ymin - margin, xmax + margin, ymax + margin]
}

/// The grid slices a box writes and the scratch it reuses.
pub struct Target<'a> {
    /// The directional layer.
    pub dir: &'a mut [u8],
    /// The "has a directional rule" mask.
    pub mask: &'a mut [bool],
    /// The grid.
    pub spec: &'a GridSpec,
    /// Each column's share of the lateral coordinate, reused between boxes and ticks.
    pub columns: &'a mut Vec<f64>,
}

/// Writes one box's gradient (maximum over boxes) and sets its mask.
///
/// A cell's lateral coordinate `s` is its column's share plus its row's. The curve's
/// index needs `t` only to a few ulps, so it gets `(u1 - s) / (u1 - u3)` from one
/// subtraction and one multiplication per cell; a cell whose bin holds a step's edge asks
/// the curve at its exact `t`, computed as the conventions write it.
pub fn paint(target: &mut Target<'_>, rect: CellRect, lateral: &Lateral, curve: &Curve, c_min: f64, c_max: f64) {
    if lateral.is_degenerate() {
        return paint_constant(target, rect, degenerate_cost(c_min, c_max));
    }
    let spec = target.spec;
    let (origin, r) = (spec.origin, spec.resolution);
    target.columns.clear();
    let columns = (rect.ix0..=rect.ix1).map(|ix| (centre(origin[0], r, ix) - lateral.cx) * lateral.lx);
    target.columns.extend(columns);
    let span = lateral.u1 - lateral.u3;
    let bins_per_metre = BINS as f64 / span;
    let rows = rect_row_pairs_mut(target.dir, target.mask, spec.width, rect);
    for (k, (dir_row, mask_row)) in rows.enumerate() {
        let row_term = (centre(origin[1], r, rect.iy0 + k) - lateral.cy) * lateral.ly;
        // The index only needs `t` to a few ulps, so the row's part is subtracted once.
        let u1_after_row = lateral.u1 - row_term;
        let cells = dir_row.iter_mut().zip(mask_row.iter_mut()).zip(target.columns.iter());
        for ((d, m), column_term) in cells {
            let cost = match curve.binned_cost((u1_after_row - column_term) * bins_per_metre) {
                Some(cost) => cost,
                None => curve.cost((lateral.u1 - (column_term + row_term)) / span),
            };
            *d = (*d).max(cost);
            *m = true;
        }
    }
}

fn paint_constant(target: &mut Target<'_>, rect: CellRect, cost: u8) {
    let width = target.spec.width;
    let rows = rect_row_pairs_mut(target.dir, target.mask, width, rect);
    for (dir_row, mask_row) in rows {
        dir_row.iter_mut().for_each(|d| *d = (*d).max(cost));
        mask_row.fill(true);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cells::covered_cells;
    use crate::curve::CurveKey;
    use crate::gradient::directional_cost;
    use crate::program::{Mode, Side};
    use proptest::prelude::*;

    /// Paints one box on a fresh grid and returns the cells whose cost differs from
    /// `directional_cost` at the cell's own `t`, as `(ix, iy, painted, expected)`.
    fn mismatches(spec: GridSpec, bbox: [f64; 4], yaw: f64, key: CurveKey) -> Vec<(usize, usize, u8, u8)> {
        let Some(rect) = covered_cells(&spec, bbox) else {
            return Vec::new();
        };
        let lateral = Lateral::of_box(bbox, yaw);
        let curve = Curve::new(key);
        let (mut dir, mut mask) = (vec![0u8; spec.len()], vec![false; spec.len()]);
        let mut columns = Vec::new();
        let mut target = Target {
            dir: &mut dir,
            mask: &mut mask,
            spec: &spec,
            columns: &mut columns,
        };
        paint(&mut target, rect, &lateral, &curve, key.c_min, key.c_max);
        let mut out = Vec::new();
        for iy in rect.iy0..=rect.iy1 {
            for ix in rect.ix0..=rect.ix1 {
                let Some(c) = spec.cell_center(ix, iy) else { continue };
                let expected = if lateral.is_degenerate() {
                    degenerate_cost(key.c_min, key.c_max)
                } else {
                    directional_cost(key.side, key.mode, lateral.t(c.x, c.y), key.alpha, key.c_min, key.c_max)
                };
                let painted = dir.get(iy * spec.width + ix).copied().unwrap_or(0);
                if painted != expected {
                    out.push((ix, iy, painted, expected));
                }
            }
        }
        out
    }

    #[test]
    fn a_narrow_box_far_from_the_origin_gets_each_cells_own_cost() {
        let spec = GridSpec {
            resolution: 0.05,
            width: 64,
            height: 8,
            origin: [5_000_017.35, 0.0],
        };
        let key = CurveKey {
            side: Side::Left,
            mode: Mode::Default,
            alpha: 1.0,
            c_min: 0.0,
            c_max: 254.476_778_262_263_9,
        };
        let bbox = [5_000_017.788_768_61, 0.07, 5_000_017.897_942_173, 0.08];
        assert_eq!(mismatches(spec, bbox, std::f64::consts::FRAC_PI_2, key), vec![]);
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

        #[test]
        fn every_cell_gets_the_exact_curves_cost_near_and_far_from_the_origin(
            origin in prop_oneof![Just(0.0), -50.0..50.0f64, 1e5..1e7f64, -1e7..-1e5f64],
            (x0, y0, w, h) in (0.0..3.0f64, 0.0..1.5f64, 0.01..2.5f64, 0.01..1.2f64),
            yaw in -4.0..4.0f64,
            side in 0..3usize,
            paper in any::<bool>(),
            alpha in 0.3..5.0f64,
            c_max in 50.0..255.0f64,
        ) {
            let spec = GridSpec { resolution: 0.05, width: 64, height: 32, origin: [origin, -origin / 3.0] };
            let (bx, by) = (origin + x0, -origin / 3.0 + y0);
            let bbox = [bx, by, bx + w, by + h];
            let side = [Side::Left, Side::Right, Side::Middle][side];
            let mode = if paper { Mode::Paper } else { Mode::Default };
            let key = CurveKey { side, mode, alpha, c_min: 0.0, c_max };
            prop_assert_eq!(mismatches(spec, bbox, yaw, key), vec![]);
        }
    }
}
