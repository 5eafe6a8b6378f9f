//! A tabulated directional gradient that gives exactly `gradient::directional_cost`, fast.
//!
//! The unit interval of `t` is cut into [`BINS`] bins. Every piece of the curve is
//! monotone inside a bin (its only kink, at `t = 0.5`, is a bin edge), so the floored
//! cost over a bin lies between the floors at its two edges. A bin whose edges floor
//! to the same cost, even after widening the values by the most that any rounding of a
//! cell's `t` could move them, stores that cost; every other bin (about one in a
//! hundred) is marked for the exact function. A cell then costs one table read.

use crate::gradient::{directional_cost, directional_value, floor_u8};
use crate::program::{Mode, Side};

/// Number of bins over `[0, 1]` (a power of two, so `0.5` and every `i / BINS` are exact).
pub const BINS: usize = 1 << 16;
/// Largest error in `t` the table tolerates (far above the rounding of a cell's `t`).
const T_SLACK: f64 = 1e-9;
/// Table entry meaning "evaluate exactly".
const EXACT: u16 = 0x100;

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

/// A tabulated curve.
#[derive(Debug, Clone)]
pub struct Curve {
    key: CurveKey,
    /// Cost per bin, or [`EXACT`].
    table: Vec<u16>,
}

impl Curve {
    /// Tabulates the curve of a key.
    pub fn new(key: CurveKey) -> Self {
        let slack = key.value_slack();
        let edges: Vec<f64> = (0..=BINS + 1).map(|i| key.value(i as f64 / BINS as f64)).collect();
        let table = edges.windows(2).map(|w| tabulate_bin(w, slack)).collect();
        Self { key, table }
    }

    /// Returns the curve's key.
    pub fn key(&self) -> &CurveKey {
        &self.key
    }

    /// Returns the floored cost at `t = bin / BINS`, where `bin` may differ from the exact
    /// `t * BINS` by rounding only; `exact_t` gives the exact `t` when the table cannot.
    #[inline]
    pub fn cost_at_bin(&self, bin: f64, exact_t: impl FnOnce() -> f64) -> u8 {
        let i = bin.max(0.0).min(BINS as f64) as usize;
        match self.table.get(i) {
            Some(&c) if c < EXACT => c as u8,
            _ => self.exact_cost(exact_t()),
        }
    }

    /// The table's rare fallback, kept out of the hot loop.
    #[cold]
    #[inline(never)]
    fn exact_cost(&self, t: f64) -> u8 {
        self.key.exact(t)
    }

    /// Returns the floored cost in bin `i`, or `None` when the bin needs the exact function.
    #[inline]
    pub fn tabulated(&self, i: usize) -> Option<u8> {
        match self.table.get(i) {
            Some(&c) if c < EXACT => Some(c as u8),
            _ => None,
        }
    }

    /// Returns the exact floored cost at `t` (the table's fallback).
    #[cold]
    #[inline(never)]
    pub fn exact(&self, t: f64) -> u8 {
        self.key.exact(t)
    }

    /// Returns the floored cost at `t`.
    pub fn cost(&self, t: f64) -> u8 {
        self.cost_at_bin(t * BINS as f64, || t)
    }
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
                    for k in 0..=20_000 {
                        let t = f64::from(k) / 20_000.0;
                        assert_eq!(curve.cost(t), key.exact(t), "{side:?} {mode:?} {alpha} t={t}");
                    }
                }
            }
        }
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
        assert!(exact < BINS / 50, "{exact} exact bins");
    }
}
