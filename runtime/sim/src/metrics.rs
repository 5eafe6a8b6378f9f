//! The benchmark's metrics: success, SPL, the discrete Fréchet distance to the human path
//! and BFA (see `predicates::Evaluation::bfa`).

use crate::geometry::{distance, P2};
use crate::trajectory::{resample_points, FRECHET_STEP_M};

/// Success weighted by path length (Anderson et al. 2018) of one run: `S l / max(p, l)`
/// with `S` 1 for a success, `l` the shortest feasible length and `p` the length driven.
pub fn spl(success: bool, shortest_m: f64, driven_m: f64) -> f64 {
    if !success {
        return 0.0;
    }
    let longest = driven_m.max(shortest_m);
    if longest <= 0.0 {
        return 1.0;
    }
    shortest_m / longest
}

/// The discrete Fréchet distance (Eiter and Mannila 1994) between two point sequences:
/// the least, over monotone couplings of their points, of the largest distance of a
/// coupled pair. `None` when either is empty.
pub fn discrete_frechet(a: &[P2], b: &[P2]) -> Option<f64> {
    if a.is_empty() || b.is_empty() {
        return None;
    }
    let m = b.len();
    // One row of the coupling table at a time.
    let mut prev = vec![0.0f64; m];
    let mut row = vec![0.0f64; m];
    for (i, p) in a.iter().enumerate() {
        for (j, q) in b.iter().enumerate() {
            let d = distance(*p, *q);
            row[j] = match (i, j) {
                (0, 0) => d,
                (0, _) => row[j - 1].max(d),
                (_, 0) => prev[0].max(d),
                _ => prev[j].min(prev[j - 1]).min(row[j - 1]).max(d),
            };
        }
        std::mem::swap(&mut prev, &mut row);
    }
    prev.last().copied()
}

/// The Fréchet distance the benchmark reports: both polylines resampled every
/// [`FRECHET_STEP_M`] of arc length (ends included), then [`discrete_frechet`].
pub fn frechet(executed: &[P2], human: &[P2]) -> Option<f64> {
    discrete_frechet(
        &resample_points(executed, FRECHET_STEP_M),
        &resample_points(human, FRECHET_STEP_M),
    )
}

/// The mean of some values, `None` for none.
pub fn mean(values: impl IntoIterator<Item = f64>) -> Option<f64> {
    let (sum, n) = values.into_iter().fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    (n > 0).then(|| sum / n as f64)
}
