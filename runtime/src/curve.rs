//! A tabulated directional gradient that gives exactly `gradient::directional_cost`, fast.
//!
//! The unit interval of `t` is cut into [`BINS`] bins. A bin over which the floored cost
//! is constant (checked with a slack wider than any rounding of `t`) stores that cost; a
//! bin where it steps once stores both costs and the step's position; anything else
//! falls back to the exact function. Every piece of the curve is monotone between bin
//! edges (its only kink is at `t = 0.5`, a bin edge), so sampling the edges is enough.

use crate::gradient::directional_cost;
use crate::program::{Mode, Side};

/// Number of bins over `[0, 1]` (a power of two, so `0.5` and every `i / BINS` are exact).
pub const BINS: usize = 4096;
/// Slack around bin edges and steps, far wider than the rounding of a cell's `t`.
const SLACK: f64 = 1e-9;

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
}

/// One bin: the cost before and after its step (equal when it has none) and where it steps.
#[derive(Debug, Clone, Copy)]
struct Bin {
    before: u8,
    after: u8,
    /// `+inf` without a step; NaN when the bin must be evaluated exactly.
    step: f64,
}

/// A tabulated curve.
#[derive(Debug, Clone)]
pub struct Curve {
    key: CurveKey,
    bins: Vec<Bin>,
}

impl Curve {
    /// Tabulates the curve of a key.
    pub fn new(key: CurveKey) -> Self {
        let bins = (0..=BINS).map(|i| tabulate_bin(&key, i)).collect();
        Self { key, bins }
    }

    /// Returns the curve's key.
    pub fn key(&self) -> &CurveKey {
        &self.key
    }

    /// Returns the floored cost at `t`; `t_fast` may differ from the exact `t` by rounding only.
    #[inline]
    pub fn cost(&self, t_fast: f64, exact_t: impl FnOnce() -> f64) -> u8 {
        let i = (t_fast.clamp(0.0, 1.0) * BINS as f64) as usize;
        match self.bins.get(i) {
            Some(b) if t_fast < b.step - SLACK => b.before,
            Some(b) if t_fast > b.step + SLACK => b.after,
            _ => self.key.exact(exact_t()),
        }
    }
}

fn tabulate_bin(key: &CurveKey, i: usize) -> Bin {
    let a = i as f64 / BINS as f64;
    let b = (i + 1) as f64 / BINS as f64;
    let floors = [a - SLACK, a, b, b + SLACK].map(|t| key.exact(t));
    let [f0, f1, f2, f3] = floors;
    if floors.iter().all(|f| *f == f0) {
        return Bin {
            before: f0,
            after: f0,
            step: f64::INFINITY,
        };
    }
    let straddles_kink = a == 0.5 || b == 0.5;
    let monotone = (f0 <= f1 && f1 <= f2 && f2 <= f3) || (f0 >= f1 && f1 >= f2 && f2 >= f3);
    if straddles_kink || !monotone || f0.abs_diff(f3) != 1 {
        return Bin {
            before: 0,
            after: 0,
            step: f64::NAN,
        };
    }
    Bin {
        before: f0,
        after: f3,
        step: find_step(key, a - SLACK, b + SLACK, f0),
    }
}

/// Bisects for the `t` where the floored cost leaves `before`.
fn find_step(key: &CurveKey, mut lo: f64, mut hi: f64, before: u8) -> f64 {
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if key.exact(mid) == before {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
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
                        assert_eq!(curve.cost(t, || t), key.exact(t), "{side:?} {mode:?} {alpha} t={t}");
                    }
                }
            }
        }
    }
}
