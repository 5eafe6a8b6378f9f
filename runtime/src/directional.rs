//! The directional layer: the gradient across each side rule's (enlarged) box, along the
//! lateral axis of the robot's heading.

use crate::cells::{centre, rect_rows_mut, CellRect};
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
    /// Per-column scratch, reused between boxes and ticks.
    pub columns: &'a mut Vec<f64>,
}

/// Writes one box's gradient (maximum over boxes) and sets its mask.
pub fn paint(target: &mut Target<'_>, rect: CellRect, lateral: &Lateral, curve: &Curve, c_min: f64, c_max: f64) {
    if lateral.is_degenerate() {
        return paint_constant(target, rect, degenerate_cost(c_min, c_max));
    }
    let spec = target.spec;
    let (r, width) = (spec.resolution, spec.width);
    target.columns.clear();
    let xs = (rect.ix0..=rect.ix1).map(|ix| (centre(spec.origin[0], r, ix) - lateral.cx) * lateral.lx);
    target.columns.extend(xs);
    let (u1, span) = (lateral.u1, lateral.u1 - lateral.u3);
    // The bin of a cell is affine along a row: walk it in 32.32 fixed point. Over a row
    // of 8192 cells the walk drifts less than 2^-19 bins, far inside the table's slack.
    let bins_per_metre = BINS as f64 / span;
    let step = fixed(-(r * lateral.lx) * bins_per_metre);
    let rows = rect_rows_mut(target.dir, width, rect).zip(rect_rows_mut(target.mask, width, rect));
    for (k, (dir_row, mask_row)) in rows.enumerate() {
        let row_term = (centre(spec.origin[1], r, rect.iy0 + k) - lateral.cy) * lateral.ly;
        let first = target.columns.first().copied().unwrap_or(0.0);
        let mut bin = fixed((u1 - (first + row_term)) * bins_per_metre);
        let cells = dir_row.iter_mut().zip(mask_row.iter_mut()).zip(target.columns.iter());
        for ((d, m), col_term) in cells {
            let cost = match curve.tabulated((bin >> 32) as usize) {
                Some(c) => c,
                None => curve.exact((u1 - (col_term + row_term)) / span),
            };
            *d = (*d).max(cost);
            *m = true;
            bin = bin.wrapping_add(step);
        }
    }
}

/// Converts bins to 32.32 fixed point (saturating; far out of range means "exact").
fn fixed(bins: f64) -> i64 {
    (bins * 4_294_967_296.0) as i64
}

fn paint_constant(target: &mut Target<'_>, rect: CellRect, cost: u8) {
    let width = target.spec.width;
    let rows = rect_rows_mut(target.dir, width, rect).zip(rect_rows_mut(target.mask, width, rect));
    for (dir_row, mask_row) in rows {
        dir_row.iter_mut().for_each(|d| *d = (*d).max(cost));
        mask_row.fill(true);
    }
}
