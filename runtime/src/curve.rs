//! A tabulated directional gradient that gives exactly `gradient::directional_cost`, fast.
//!
//! The unit interval of `t` is cut into [`BINS`] bins, and the table reaches half as far
//! again on either side (where the curve is clamped), so that every `t` a cell can have
//! indexes the table through a mask, with no bounds check. Every piece of the curve is
//! monotone inside a bin (its kinks, at 0, 0.5 and 1, are bin edges), so the floored
//! cost over a bin lies between the floors at its two edges. A bin whose edges floor
//! to the same cost, even after widening the values by the most that any rounding of a
//! cell's `t` could move them, stores that cost. A cell then costs one table read.
//!
//! The other bins (about one in a hundred) hold a step from one cost to the next. Where
//! the step is single and steep, the bin names a threshold: the exact `t` where the
//! floored curve steps, found by bisection on the exact function. A cell in such a bin
//! compares its exact `t` with the threshold, and only a cell within [`T_BAND`] of it,
//! or in a bin without a threshold, evaluates the exact function.

use crate::gradient::{directional_cost, directional_value, floor_u8};
use crate::program::{Mode, Side};

/// Number of bins over `[0, 1]` (a power of two, so `0.5` and every `i / BINS` are exact).
pub const BINS: usize = 1 << 16;
/// Bins of the table below `t = 0` (and above `t = 1`): `t` from -0.5 to 1.5.
const BELOW: usize = BINS / 2;
/// Entries of the table, a power of two.
const TABLE_LEN: usize = 2 * BINS;
/// Fraction bits of the fixed-point walk: 17 index bits and 47 below them fill a `u64`.
const FRACTION_BITS: u32 = 47;
/// One bin in the walk's fixed point.
const FIXED_ONE: f64 = (1u64 << FRACTION_BITS) as f64;
/// The end of the table in the walk's fixed point (`2^64`).
const FIXED_END: f64 = TABLE_LEN as f64 * FIXED_ONE;
/// Distance the walk keeps from the table's ends, 32 bins, far beyond any rounding.
const FIXED_MARGIN: f64 = 32.0 * FIXED_ONE;
/// Largest error in `t` the table tolerates (far above the rounding of a cell's `t`).
pub const T_SLACK: f64 = 1e-9;
/// Table entry meaning "evaluate exactly".
const EXACT: u16 = 0x100;
/// First table entry that names a threshold (`entry - THRESHOLD` indexes them).
const THRESHOLD: u16 = EXACT + 1;
/// Half-width in `t` of the band around a threshold where cells take the exact function.
pub const T_BAND: f64 = 1e-9;
/// Least distance of the real cost from the crossed integer just outside the band.
const VALUE_MARGIN: f64 = 1e-10;

/// What determines a curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveKey {
    /// Preferred side.
    pub side: Side,
    /// Reading of the gradient.
    pub mode: Mode,
    /// Exponent.
    pub alpha: f64,
    /// Lowest cost.
    pub c_min: f64,
    /// Highest cost.
    pub c_max: f64,
}

impl CurveKey {
    /// Returns the exact floored cost at `t`.
    pub fn exact(&self, t: f64) -> u8 {
        directional_cost(self.side, self.mode, t, self.alpha, self.c_min, self.c_max)
    }

    /// Returns the real-valued cost at `t`.
    fn value(&self, t: f64) -> f64 {
        directional_value(self.side, self.mode, t, self.alpha, self.c_min, self.c_max)
    }

    /// Returns how far the value can move when `t` moves by [`T_SLACK`].
    fn value_slack(&self) -> f64 {
        let range = (self.c_max - self.c_min).abs();
        // Each piece is `range * u^alpha` with `u` moving twice as fast as `t`.
        let moved = if self.alpha >= 1.0 {
            range * self.alpha * 2.0 * T_SLACK
        } else {
            range * (2.0 * T_SLACK).powf(self.alpha)
        };
        moved + 1e-9
    }
}

/// Where the floored curve steps inside one bin.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Threshold {
    /// The smallest `t` of the bin with the cost `after`.
    t: f64,
    /// Cost below `t`.
    before: u8,
    /// Cost from `t` on.
    after: u8,
}

/// A tabulated curve.
#[derive(Debug, Clone)]
pub struct Curve {
    key: CurveKey,
    /// Cost per bin, [`EXACT`], or [`THRESHOLD`] plus the index of the bin's threshold.
    table: Vec<u16>,
    thresholds: Vec<Threshold>,
}

impl Curve {
    /// Tabulates the curve of a key.
    pub fn new(key: CurveKey) -> Self {
        let slack = key.value_slack();
        let edges: Vec<f64> = (0..=TABLE_LEN).map(|i| key.value(edge_t(i))).collect();
        let mut table: Vec<u16> = edges.windows(2).map(|w| tabulate_bin(w, slack)).collect();
        // Farther than the slack beyond 0 or 1 the curve is clamped: exactly its end costs.
        let clamped = |i: usize| edge_t(i + 1) < -T_SLACK || edge_t(i) > 1.0 + T_SLACK;
        for (i, entry) in table.iter_mut().enumerate().filter(|(i, _)| clamped(*i)) {
            *entry = u16::from(key.exact(edge_t(i)));
        }
        let mut thresholds = Vec::new();
        for (i, entry) in table.iter_mut().enumerate().filter(|(_, e)| **e == EXACT) {
            let Some(th) = threshold_of(&key, i, slack) else {
                continue;
            };
            let Some(named) = u16::try_from(thresholds.len())
                .ok()
                .and_then(|k| THRESHOLD.checked_add(k))
            else {
                break;
            };
            *entry = named;
            thresholds.push(th);
        }
        Self { key, table, thresholds }
    }

    /// Returns the curve's key.
    pub fn key(&self) -> &CurveKey {
        &self.key
    }

    /// Writes the table entry of every cell of a row: the first at bin `bin` (`t * BINS`,
    /// so 0 at `t = 0`), each next `step` bins further. An entry above 255 asks for
    /// [`Curve::resolve`].
    ///
    /// The walk runs in 17.47 fixed point over the whole table, so a cell's index is the
    /// top 17 bits of an unsigned word: always inside the table, with no bounds check. It
    /// drifts less than `2^-34` bins over 8192 cells, far inside the table's slack. A row
    /// that would leave the table takes a checked path instead.
    #[inline]
    pub fn entries_along(&self, bin: f64, step: f64, out: &mut [u16]) {
        let first = (bin + BELOW as f64) * FIXED_ONE;
        let step = (step * FIXED_ONE).round();
        let last = first + step * (out.len().saturating_sub(1) as f64);
        let inside = |b: f64| (FIXED_MARGIN..FIXED_END - FIXED_MARGIN).contains(&b);
        // A step of a quarter of the table or more would not fit the fixed point's `i64`.
        let short = step.abs() < FIXED_END / 4.0;
        let table = self
            .table
            .get(..TABLE_LEN)
            .and_then(|t| <&[u16; TABLE_LEN]>::try_from(t).ok());
        match table {
            Some(table) if short && inside(first) && inside(last) => {
                // Both ends are inside and the walk is affine, so every cell is.
                let (mut b, step) = (first as u64, step as i64 as u64);
                for e in out.iter_mut() {
                    *e = table.get((b >> FRACTION_BITS) as usize).copied().unwrap_or(EXACT);
                    b = b.wrapping_add(step);
                }
            }
            _ => self.entries_checked(bin, step / FIXED_ONE, out),
        }
    }

    /// Writes the entries of a row that may leave the table (those cells ask for the exact curve).
    #[cold]
    #[inline(never)]
    fn entries_checked(&self, bin: f64, step: f64, out: &mut [u16]) {
        for (j, e) in out.iter_mut().enumerate() {
            *e = self.entry(bin + step * j as f64);
        }
    }

    /// Returns the table entry at bin `bin` (`t * BINS`), or [`EXACT`] beyond the table.
    #[inline]
    pub fn entry(&self, bin: f64) -> u16 {
        let at = (bin + BELOW as f64).floor();
        let i = (at >= 0.0 && at < TABLE_LEN as f64).then_some(at as usize);
        i.and_then(|i| self.table.get(i)).copied().unwrap_or(EXACT)
    }

    /// Returns the cost of a cell whose entry the table could not decide, from its exact `t`:
    /// by the entry's threshold when `t` is clear of it, else by the exact function.
    #[cold]
    #[inline(never)]
    pub fn resolve(&self, entry: u16, t: f64) -> u8 {
        let named = entry
            .checked_sub(THRESHOLD)
            .and_then(|k| self.thresholds.get(usize::from(k)));
        match named {
            Some(th) if (t - th.t).abs() > T_BAND => {
                if t < th.t {
                    th.before
                } else {
                    th.after
                }
            }
            _ => self.key.exact(t),
        }
    }

    /// Returns the floored cost at `t`, from the table where it decides.
    pub fn cost(&self, t: f64) -> u8 {
        let bin = t * BINS as f64;
        if bin.is_nan() {
            return self.key.exact(t);
        }
        // Beyond the table the curve is clamped, as it is in the outermost entries.
        let i = (bin + BELOW as f64).clamp(0.0, (TABLE_LEN - 1) as f64) as usize;
        match self.table.get(i) {
            Some(&c) if c < EXACT => c as u8,
            Some(&c) => self.resolve(c, t),
            None => self.resolve(EXACT, t),
        }
    }
}

/// Returns the `t` of the lower edge of table entry `i`.
fn edge_t(i: usize) -> f64 {
    (i as f64 - BELOW as f64) / BINS as f64
}

/// Returns a bin's cost, or [`EXACT`] when its edges (widened by `slack`) floor differently.
fn tabulate_bin(edges: &[f64], slack: f64) -> u16 {
    let (lo, hi) = match edges {
        [a, b] => (a.min(*b), a.max(*b)),
        _ => return EXACT,
    };
    let (f_lo, f_hi) = (floor_u8(lo - slack), floor_u8(hi + slack));
    if f_lo == f_hi && lo.is_finite() && hi.is_finite() {
        u16::from(f_lo)
    } else {
        EXACT
    }
}

/// Returns the threshold of bin `i` when the floored curve takes exactly two costs over the
/// bin (widened by the slack) and steps steeply enough that the band around the step
/// holds every cell whose rounding could fall either way.
fn threshold_of(key: &CurveKey, i: usize, slack: f64) -> Option<Threshold> {
    let (a, b) = (edge_t(i) - T_SLACK, edge_t(i + 1) + T_SLACK);
    // The clamps at 0 and 1 and the kink at 0.5 break monotony: those bins stay exact.
    if [0.0, 0.5, 1.0].iter().any(|k| (a..=b).contains(k)) {
        return None;
    }
    let (va, vb) = (key.value(a), key.value(b));
    let (lo, hi) = (va.min(vb), va.max(vb));
    if floor_u8(hi + slack).checked_sub(floor_u8(lo - slack)) != Some(1) {
        return None;
    }
    let (before, after) = (key.exact(a), key.exact(b));
    if before.abs_diff(after) != 1 {
        return None;
    }
    let t = bisect(key, a, b, before);
    let k = f64::from(before.max(after));
    let (v_minus, v_plus) = (key.value(t - T_BAND), key.value(t + T_BAND));
    let (high, low) = if after > before {
        (v_plus, v_minus)
    } else {
        (v_minus, v_plus)
    };
    (high >= k + VALUE_MARGIN && low <= k - VALUE_MARGIN).then_some(Threshold { t, before, after })
}

/// Returns the smallest `t` in `(a, b]` whose exact cost differs from `before` (the cost at `a`).
fn bisect(key: &CurveKey, mut a: f64, mut b: f64, before: u8) -> f64 {
    loop {
        let mid = a + (b - a) / 2.0;
        if mid <= a || mid >= b {
            return b;
        }
        if key.exact(mid) == before {
            a = mid;
        } else {
            b = mid;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_matches_the_exact_curve_everywhere() {
        for side in [Side::Left, Side::Right, Side::Middle] {
            for mode in [Mode::Default, Mode::Paper] {
                for alpha in [0.4, 1.0, 3.0, 7.5] {
                    let key = CurveKey {
                        side,
                        mode,
                        alpha,
                        c_min: 0.0,
                        c_max: 255.0,
                    };
                    let curve = Curve::new(key);
                    for k in -12_000..=32_000 {
                        let t = f64::from(k) / 20_000.0;
                        assert_eq!(curve.cost(t), key.exact(t), "{side:?} {mode:?} {alpha} t={t}");
                    }
                }
            }
        }
    }

    #[test]
    fn rows_read_the_same_entries_inside_and_beyond_the_table() {
        let curve = Curve::new(CurveKey {
            side: Side::Middle,
            mode: Mode::Default,
            alpha: 2.0,
            c_min: 0.0,
            c_max: 255.0,
        });
        let walks = [
            (0.0, 1000.0 + 12345.0 / 65536.0),
            (-5.0, 3.0),
            (70_000.0, -7.0 / 3.0),
            (-40_000.0, 900.0),
            (-0.3 * 65_536.0, 1.6 * 65_536.0),
            (10.0, 40_000.0),
            (0.3, 1e-9),
            (65_535.9, 0.25),
        ];
        for (bin, step) in walks {
            let mut fast = vec![0u16; 200];
            curve.entries_along(bin, step, &mut fast);
            let mut checked = vec![0u16; 200];
            curve.entries_checked(bin, step, &mut checked);
            assert_eq!(fast, checked, "walk from {bin} by {step}");
        }
        for (bin, step) in [
            (f64::MAX, f64::MAX),
            (f64::NAN, 1.0),
            (1.0, f64::INFINITY),
            (-1e300, 1e300),
        ] {
            let mut odd = vec![0u16; 3];
            curve.entries_along(bin, step, &mut odd);
            assert!(odd.iter().all(|e| *e == EXACT), "walk from {bin} by {step}: {odd:?}");
        }
        assert_eq!(curve.cost(f64::NAN), curve.key.exact(f64::NAN));
        assert_eq!(curve.cost(-3.0), curve.key.exact(-3.0));
        assert_eq!(curve.cost(7.0), curve.key.exact(7.0));
    }

    #[test]
    fn few_bins_need_the_exact_curve() {
        let curve = Curve::new(CurveKey {
            side: Side::Left,
            mode: Mode::Default,
            alpha: 3.0,
            c_min: 0.0,
            c_max: 255.0,
        });
        let exact = curve.table.iter().filter(|c| **c == EXACT).count();
        assert!(exact < 10, "{exact} bins without a threshold");
        assert!(curve.thresholds.len() > 250, "{} thresholds", curve.thresholds.len());
    }

    /// Every `t` a cell can have near a threshold: a few ulps, the band's edges, the bin's.
    fn around(t: f64) -> Vec<f64> {
        let ulps = (-4i64..=4).map(move |k| f64::from_bits(t.to_bits().wrapping_add_signed(k)));
        let offsets = [
            -2e-9, -1.0001e-9, -1e-9, -0.9999e-9, 0.9999e-9, 1e-9, 1.0001e-9, 2e-9, -1e-6, 1e-6,
        ];
        ulps.chain(offsets.iter().map(move |d| t + d)).collect()
    }

    #[test]
    fn thresholds_agree_with_the_exact_curve_at_and_around_their_step() {
        let keys = [
            (Side::Left, Mode::Default, 3.0, 0.0, 255.0),
            (Side::Right, Mode::Paper, 0.4, 0.0, 255.0),
            (Side::Middle, Mode::Default, 7.5, 0.3, 250.7),
            (Side::Middle, Mode::Paper, 1.0, 12.0, 40.0),
            (Side::Left, Mode::Paper, 2.0, 0.999_999_9, 255.0),
        ];
        for (side, mode, alpha, c_min, c_max) in keys {
            let key = CurveKey {
                side,
                mode,
                alpha,
                c_min,
                c_max,
            };
            let curve = Curve::new(key);
            assert!(!curve.thresholds.is_empty(), "{key:?}");
            for (i, entry) in curve.table.iter().enumerate().filter(|(_, e)| **e >= THRESHOLD) {
                let th = curve.thresholds[usize::from(*entry - THRESHOLD)];
                for t in around(th.t) {
                    let bin_t = edge_t(i);
                    if (bin_t - T_SLACK..=bin_t + 1.0 / BINS as f64 + T_SLACK).contains(&t) {
                        assert_eq!(curve.resolve(*entry, t), key.exact(t), "{key:?} bin {i} t={t}");
                    }
                }
            }
        }
    }
}
