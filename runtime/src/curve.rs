//! The floored directional gradient of one rule as a step function of `t`, exactly
//! `gradient::directional_cost` but without a `powf` per cell.
//!
//! On `[0, 1]` every curve of the conventions is monotone on `[0, 0.5]` and on
//! `[0.5, 1]`, so its floor is a staircase of at most a few hundred steps. [`Curve::new`]
//! finds each step's start by bisection on the exact function, to the last bit of `t`.
//! A cell takes the cost of the step its `t` falls in; a cell within [`T_BAND`] of a
//! step's edge, where the rounding of `powf` could put the exact function on either
//! side, evaluates the exact function instead. So every cell equals `directional_cost`
//! at its own `t`.
//!
//! Finding the step is the cost of a cell, so the curve also keeps an index: [`BINS`]
//! equal bins of `t` over `[0, 1]`, each holding its step's cost when no step edge (nor
//! the band around one) falls inside it. About 97 cells in 100 read their cost there in
//! one load; the others search the steps.

use crate::gradient::directional_cost;
use crate::program::{Mode, Side};

/// Half-width in `t` of the band around a step's edge where cells take the exact function.
pub const T_BAND: f64 = 1e-9;
/// Bins of the index over `[0, 1]` (one more holds `t = 1` and beyond).
pub const BINS: usize = 16384;
/// An index entry whose bin holds a step edge: the cell searches the steps.
const SEARCH: u16 = 0x100;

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
    /// Returns the exact floored cost at `t` (clamped to `[0, 1]`).
    pub fn exact(&self, t: f64) -> u8 {
        directional_cost(self.side, self.mode, t, self.alpha, self.c_min, self.c_max)
    }
}

/// A tabulated curve.
#[derive(Debug, Clone)]
pub struct Curve {
    key: CurveKey,
    /// Where each step starts, increasing: `-inf` first (the clamp below 0), `+inf` last
    /// (a bound past the last step, the clamp above 1).
    starts: Vec<f64>,
    /// Each step's cost (one fewer than `starts`).
    costs: Vec<u8>,
    /// Per bin of `t`, the cost when the whole bin lies in one step away from its edges,
    /// else [`SEARCH`] (always for bin 0, which also takes every `t` below 0 and NaN).
    bins: Box<[u16; BINS + 1]>,
}

impl Curve {
    /// Finds every step of the floored curve by bisection on the exact function.
    pub fn new(key: CurveKey) -> Self {
        let mut starts = vec![f64::NEG_INFINITY];
        let mut costs = vec![key.exact(0.0)];
        for (lo, hi) in [(0.0, 0.5), (0.5, 1.0)] {
            let mut at = lo;
            while let Some(&before) = costs.last() {
                if key.exact(hi) == before {
                    break;
                }
                let start = first_change(&key, at, hi, before);
                starts.push(start);
                costs.push(key.exact(start));
                at = start;
            }
        }
        starts.push(f64::INFINITY);
        let bins = index(&starts, &costs);
        Self {
            key,
            starts,
            costs,
            bins,
        }
    }

    /// Returns the key the curve was built for.
    pub fn key(&self) -> &CurveKey {
        &self.key
    }

    /// Returns the number of steps (at most about `2 * (c_max - c_min) + 1`).
    pub fn steps(&self) -> usize {
        self.costs.len()
    }

    /// Returns the cost at `t` when its bin of the index lies in one step, else `None`;
    /// the caller then asks [`Curve::cost`] at its exact `t`. `t` may be off by a few
    /// ulps: the bins keep [`T_BAND`] from every edge.
    #[inline]
    pub fn indexed_cost(&self, t: f64) -> Option<u8> {
        self.binned_cost(t * BINS as f64)
    }

    /// Like [`Curve::indexed_cost`], given `t * BINS` (which a caller may compute in one
    /// multiplication with its own scale).
    #[inline]
    pub fn binned_cost(&self, t_in_bins: f64) -> Option<u8> {
        // The conversion saturates: NaN and every `t <= 0` give bin 0, which is always
        // searched, and every `t >= 1` (infinity too) gives bin BINS, the cost at 1.
        let bin = (t_in_bins as u32).min(BINS as u32) as usize;
        u8::try_from(self.bins[bin]).ok()
    }

    /// Returns the cost at `t`, exactly `directional_cost`: its step's cost, or the exact
    /// function within [`T_BAND`] of a step's edge.
    pub fn cost(&self, t: f64) -> u8 {
        // `starts` begins with -inf and ends with +inf, so a finite `t` lies in some step.
        let i = self.starts.partition_point(|s| *s <= t).clamp(1, self.costs.len()) - 1;
        let clear = t - self.starts[i] >= T_BAND && self.starts[i + 1] - t >= T_BAND;
        if clear {
            self.costs[i]
        } else {
            self.key.exact(t)
        }
    }
}

/// Builds the index: a bin holds its step's cost when no step edge lies within [`T_BAND`]
/// of it, else [`SEARCH`]; bin 0 is always searched.
fn index(starts: &[f64], costs: &[u8]) -> Box<[u16; BINS + 1]> {
    let step_of = |t: f64| starts.partition_point(|s| *s <= t).clamp(1, costs.len()) - 1;
    let mut bins = Box::new([SEARCH; BINS + 1]);
    for (b, entry) in bins.iter_mut().enumerate().skip(1) {
        *entry = {
            let lo = b as f64 / BINS as f64;
            let hi = ((b + 1) as f64 / BINS as f64).min(1.0);
            let (first, last) = (step_of(lo - T_BAND), step_of(hi + T_BAND));
            if first == last {
                u16::from(costs[first])
            } else {
                SEARCH
            }
        };
    }
    bins
}

/// Returns the smallest `t` in `(lo, hi]` where the exact cost differs from `before`,
/// given that it differs at `hi` (bisection down to adjacent doubles).
fn first_change(key: &CurveKey, lo: f64, hi: f64, before: u8) -> f64 {
    let (mut a, mut b) = (lo, hi);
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

    fn keys() -> Vec<CurveKey> {
        let mut out = Vec::new();
        for side in [Side::Left, Side::Right, Side::Middle] {
            for mode in [Mode::Default, Mode::Paper] {
                for (alpha, c_min, c_max) in [
                    (3.0, 0.0, 255.0),
                    (1.0, 0.0, 255.0),
                    (0.4, 10.0, 200.0),
                    (5.0, 0.0, 2.5),
                ] {
                    out.push(CurveKey {
                        side,
                        mode,
                        alpha,
                        c_min,
                        c_max,
                    });
                }
            }
        }
        out
    }

    #[test]
    fn the_staircase_matches_the_exact_curve_everywhere() {
        for key in keys() {
            let curve = Curve::new(key);
            for k in -2000..=12000 {
                let t = f64::from(k) / 10000.0;
                assert_eq!(curve.cost(t), key.exact(t), "{key:?} at t = {t}");
            }
            assert_eq!(curve.cost(f64::NAN), key.exact(f64::NAN));
            assert_eq!(curve.indexed_cost(f64::NAN), None);
            for k in 0..=BINS {
                let t = (k as f64 + 0.5) / BINS as f64;
                if let Some(cost) = curve.indexed_cost(t) {
                    assert_eq!(cost, key.exact(t), "{key:?}: bin {k}");
                }
            }
            assert_eq!(curve.cost(f64::INFINITY), key.exact(1.0));
            assert_eq!(curve.cost(f64::NEG_INFINITY), key.exact(0.0));
        }
    }

    #[test]
    fn few_bins_of_the_index_need_a_search() {
        for key in keys() {
            let searched = Curve::new(key).bins.iter().filter(|e| **e == SEARCH).count();
            assert!(
                searched <= BINS / 25,
                "{key:?}: {searched} of {BINS} bins need a search"
            );
        }
    }

    #[test]
    fn every_step_edge_is_exact_to_the_bit() {
        for key in keys() {
            let curve = Curve::new(key);
            assert!(curve.steps() <= 2 * 256 + 1);
            for &start in &curve.starts[1..curve.starts.len() - 1] {
                let below = f64::from_bits(start.to_bits() - 1);
                assert_eq!(curve.cost(start), key.exact(start));
                assert_eq!(curve.cost(below), key.exact(below));
                assert_ne!(
                    key.exact(below),
                    key.exact(start),
                    "{key:?}: a step must change the cost"
                );
                assert_eq!(curve.indexed_cost(start), None, "{key:?}: an edge's bin is searched");
            }
        }
    }
}
