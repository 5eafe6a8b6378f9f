//! The directional cost across a box, sampled from the runtime's gradient (never re-implemented).

use runtime::gradient::directional_cost;
use runtime::program::{Params, Side};

/// Cost of free space in the fused map: directional costs below it draw the planner.
pub const FREE_COST: u8 = 100;

/// Block characters of the sparkline, lowest first.
const BLOCKS: [char; 8] = ['▁', '▂', '▃', '▄', '▅', '▆', '▇', '█'];

/// Returns the floored cost at `t` (0 at the left edge, 1 at the right edge) for a side.
pub fn cost_at(side: Side, params: &Params, t: f64) -> u8 {
    directional_cost(side, params.mode, t, params.alpha, params.c_min, params.c_max)
}

/// Returns `n + 1` evenly spaced samples `(t, cost)` from the left edge (t = 0) to the right edge (t = 1).
pub fn samples(side: Side, params: &Params, n: u32) -> Vec<(f64, u8)> {
    let n = n.max(1);
    (0..=n)
        .map(|i| {
            let t = f64::from(i) / f64::from(n);
            (t, cost_at(side, params, t))
        })
        .collect()
}

/// Returns one block character per cost, on the absolute 0..=255 scale.
pub fn sparkline(costs: impl IntoIterator<Item = u8>) -> String {
    costs
        .into_iter()
        .map(|c| BLOCKS.get(usize::from(c) * BLOCKS.len() / 256).copied().unwrap_or('█'))
        .collect()
}

/// Returns the ranges of `t` (from `steps + 1` samples) whose cost is below free space, as `(from, to)` pairs.
pub fn cheap_ranges(side: Side, params: &Params, steps: u32) -> Vec<(f64, f64)> {
    let mut ranges: Vec<(f64, f64)> = Vec::new();
    let mut open: Option<(f64, f64)> = None;
    for (t, cost) in samples(side, params, steps) {
        match (cost < FREE_COST, open.as_mut()) {
            (true, Some(range)) => range.1 = t,
            (true, None) => open = Some((t, t)),
            (false, Some(_)) => ranges.extend(open.take()),
            (false, None) => {}
        }
    }
    ranges.extend(open);
    ranges
}

#[cfg(test)]
mod tests {
    use super::*;
    use runtime::program::Mode;

    fn params(mode: Mode, alpha: f64) -> Params {
        Params {
            mode,
            alpha,
            ..Params::default()
        }
    }

    #[test]
    fn samples_follow_the_runtime_curve() {
        let p = params(Mode::Default, 3.0);
        let s = samples(Side::Left, &p, 10);
        assert_eq!(s.len(), 11);
        assert_eq!(s.first(), Some(&(0.0, 0)));
        assert_eq!(s.get(5), Some(&(0.5, 127)));
        assert_eq!(s.last(), Some(&(1.0, 255)));
        let right = samples(Side::Right, &p, 10);
        assert_eq!(right.first().map(|x| x.1), Some(255));
        assert_eq!(right.last().map(|x| x.1), Some(0));
    }

    #[test]
    fn sparkline_spans_the_blocks() {
        assert_eq!(sparkline([0, 31, 32, 127, 128, 255]), "▁▁▂▄▅█");
    }

    #[test]
    fn cheap_ranges_find_the_preferred_side() {
        let p = params(Mode::Default, 1.0);
        let left = cheap_ranges(Side::Left, &p, 100);
        assert_eq!(left, vec![(0.0, 0.39)]);
        let middle = cheap_ranges(Side::Middle, &p, 100);
        assert_eq!(middle, vec![(0.31, 0.69)]);
    }
}
