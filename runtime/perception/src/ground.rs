//! Ground estimation: one RANSAC plane in the base frame, refined by least squares.
//!
//! Why a plane and not a per-cell low percentile: the window a robot plans in (about
//! 10 m) is close to planar on roads, paths and floors, and a plane found among
//! candidates near the wheels (`|z| < max_offset_m`) with a bounded tilt is not fooled
//! by objects. A per-cell percentile takes the lowest points of a cell as its ground, so
//! in a cell that an object fills (the roof of a car under a tilted LiDAR, a wall, a
//! hedge) it calls the object ground and deletes an obstacle, which a planner cannot
//! recover from. Where no plane has enough support (nothing but walls in view, an empty
//! cloud), the base frame's `z = 0` plane is the ground: the base frame is the robot's
//! footprint on the ground (REP-120 `base_footprint`).
//!
//! RANSAC draws point triples with a fixed-seed generator, so results are reproducible,
//! scores each plane on an evenly strided sample of at most `sample` candidates, then
//! fits the best plane's inliers among all candidates by least squares (the normal is
//! the covariance's eigenvector of the smallest eigenvalue).

use nalgebra::{Matrix3, Vector3};

/// The ground estimator's settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GroundConfig {
    /// RANSAC draws (default 100).
    pub iterations: usize,
    /// Distance to the plane within which a point supports it, metres (default 0.05).
    pub inlier_m: f64,
    /// Largest angle between the plane's normal and the base's z axis, degrees (default 15).
    pub max_tilt_deg: f64,
    /// Only points with `|z| < max_offset_m` in the base frame are ground candidates (default 0.5).
    pub max_offset_m: f64,
    /// Candidates each plane is scored on (default 2,000).
    pub sample: usize,
    /// Inliers a plane needs; fewer means the `z = 0` fallback (default 30).
    pub min_inliers: usize,
}

impl Default for GroundConfig {
    fn default() -> Self {
        Self {
            iterations: 100,
            inlier_m: 0.05,
            max_tilt_deg: 15.0,
            max_offset_m: 0.5,
            sample: 2_000,
            min_inliers: 30,
        }
    }
}

impl GroundConfig {
    /// Checks that every value is usable.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if !positive(self.inlier_m) || !positive(self.max_offset_m) {
            return Err("ground inlier_m and max_offset_m must be positive lengths".into());
        }
        if !(self.max_tilt_deg.is_finite() && (0.0..90.0).contains(&self.max_tilt_deg)) {
            return Err(format!(
                "ground max_tilt_deg must lie in [0, 90), found {}",
                self.max_tilt_deg
            ));
        }
        if self.sample < 3 {
            return Err("ground sample must be at least 3".into());
        }
        Ok(())
    }
}

/// The ground plane `normal . p + offset = 0` in the base frame, normal pointing up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ground {
    /// Unit normal, `z > 0`.
    pub normal: Vector3<f64>,
    /// Offset: the height of a point is `normal . p + offset`.
    pub offset: f64,
    /// Candidates within `inlier_m` of the plane (0 for the fallback).
    pub inliers: usize,
    /// Whether the plane was fitted (`false`: the `z = 0` fallback).
    pub fitted: bool,
}

impl Ground {
    /// The base frame's `z = 0` plane.
    pub fn flat() -> Self {
        Self {
            normal: Vector3::z(),
            offset: 0.0,
            inliers: 0,
            fitted: false,
        }
    }

    /// Signed height of a base-frame point above the ground.
    pub fn height(&self, p: &[f64; 3]) -> f64 {
        self.normal.dot(&Vector3::from(*p)) + self.offset
    }
}

/// A small fixed-seed generator (SplitMix64) for RANSAC's draws.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// An index below `n` (`n > 0`).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Fits the ground to base-frame points (non-finite points are ignored).
pub fn fit_ground(points: &[[f64; 3]], config: &GroundConfig) -> Ground {
    let candidates: Vec<Vector3<f64>> = points
        .iter()
        .filter(|p| p.iter().all(|v| v.is_finite()) && p[2].abs() < config.max_offset_m)
        .map(|p| Vector3::from(*p))
        .collect();
    if candidates.len() < config.min_inliers.max(3) {
        return Ground::flat();
    }
    let stride = candidates.len().div_ceil(config.sample.max(3));
    let sample: Vec<Vector3<f64>> = candidates.iter().step_by(stride).copied().collect();
    let min_cos = config.max_tilt_deg.to_radians().cos();
    let Some(best) = ransac(&sample, config, min_cos) else {
        return Ground::flat();
    };
    let inliers: Vec<Vector3<f64>> = candidates
        .iter()
        .filter(|p| (best.0.dot(p) + best.1).abs() < config.inlier_m)
        .copied()
        .collect();
    match refine(&inliers) {
        Some((normal, offset)) if normal.z >= min_cos && inliers.len() >= config.min_inliers => Ground {
            normal,
            offset,
            inliers: inliers.len(),
            fitted: true,
        },
        _ => Ground::flat(),
    }
}

/// The plane with most support in `sample` among `iterations` draws.
fn ransac(sample: &[Vector3<f64>], config: &GroundConfig, min_cos: f64) -> Option<(Vector3<f64>, f64)> {
    let mut rng = SplitMix(0x5eed_9a0d_2024);
    let mut best: Option<(Vector3<f64>, f64, usize)> = None;
    for _ in 0..config.iterations {
        let pick = |rng: &mut SplitMix| sample.get(rng.below(sample.len())).copied();
        let (Some(a), Some(b), Some(c)) = (pick(&mut rng), pick(&mut rng), pick(&mut rng)) else {
            continue;
        };
        let Some(normal) = (b - a).cross(&(c - a)).try_normalize(1e-9) else {
            continue;
        };
        let normal = if normal.z < 0.0 { -normal } else { normal };
        if normal.z < min_cos {
            continue;
        }
        let offset = -normal.dot(&a);
        let support = sample
            .iter()
            .filter(|p| (normal.dot(p) + offset).abs() < config.inlier_m)
            .count();
        if best.is_none_or(|(_, _, s)| support > s) {
            best = Some((normal, offset, support));
        }
    }
    best.map(|(n, d, _)| (n, d))
}

/// The least-squares plane through points: through their mean, normal along the
/// covariance's eigenvector of the smallest eigenvalue.
fn refine(points: &[Vector3<f64>]) -> Option<(Vector3<f64>, f64)> {
    if points.len() < 3 {
        return None;
    }
    let mean = points.iter().sum::<Vector3<f64>>() / points.len() as f64;
    let cov = points.iter().fold(Matrix3::zeros(), |acc, p| {
        let d = p - mean;
        acc + d * d.transpose()
    });
    let eigen = cov.symmetric_eigen();
    let smallest = eigen.eigenvalues.imin();
    let normal = eigen.eigenvectors.column(smallest).into_owned().try_normalize(1e-12)?;
    let normal = if normal.z < 0.0 { -normal } else { normal };
    Some((normal, -normal.dot(&mean)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(f: impl Fn(f64, f64) -> f64) -> Vec<[f64; 3]> {
        let mut points = Vec::new();
        for i in 0..40 {
            for j in 0..40 {
                let (x, y) = (f64::from(i) * 0.25, f64::from(j) * 0.25 - 5.0);
                points.push([x, y, f(x, y)]);
            }
        }
        points
    }

    #[test]
    fn a_tilted_plane_with_a_box_on_it_is_found() {
        // Ground rising 2 cm per metre along x, 0.1 m below the base, with a wall of points.
        let mut points = grid(|x, _| 0.02 * x - 0.1);
        for k in 0..400 {
            let t = f64::from(k) / 400.0;
            points.push([3.0, t * 2.0, 0.2 + t]);
        }
        let g = fit_ground(&points, &GroundConfig::default());
        assert!(g.fitted);
        assert_eq!(g.inliers, 1600);
        for p in [[1.0, 2.0, -0.08], [7.0, -3.0, 0.04]] {
            assert!(g.height(&p).abs() < 1e-9, "{p:?}: {}", g.height(&p));
        }
        assert!((g.height(&[5.0, 0.0, 1.0]) - 1.0 / (1.0f64 + 0.0004).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn no_support_falls_back_to_the_base_plane() {
        let wall: Vec<[f64; 3]> = (0..500)
            .map(|k| [2.0, f64::from(k) * 0.01, f64::from(k % 40) * 0.01])
            .collect();
        let g = fit_ground(&wall, &GroundConfig::default());
        assert_eq!(g, Ground::flat());
        assert_eq!(fit_ground(&[], &GroundConfig::default()), Ground::flat());
    }
}
