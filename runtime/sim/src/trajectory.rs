//! Trajectories: the executed one (a pose and a speed per control step) and the human
//! reference (waypoints with speeds), and their resampling by arc length.

use crate::geometry::{distance, P2};
use serde::Serialize;

/// The arc-length step at which predicates are evaluated, m.
pub const PREDICATE_STEP_M: f64 = 0.05;

/// The arc-length step at which both paths are resampled for the Fréchet distance, m.
pub const FRECHET_STEP_M: f64 = 0.1;

/// One recorded control step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Position, m.
    pub x: f64,
    /// Position, m.
    pub y: f64,
    /// Heading, rad.
    pub yaw: f64,
    /// Translational speed commanded (and driven) during the step, m/s.
    pub v: f64,
}

/// A trajectory sampled along its length: each piece is `PREDICATE_STEP_M` long (the
/// last may be shorter) and is evaluated at its midpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Midpoint.
    pub at: P2,
    /// Unit direction of travel (from the piece's start to its end).
    pub dir: P2,
    /// The robot's heading at the midpoint (for the footprint), rad.
    pub yaw: f64,
    /// Speed at the midpoint, m/s.
    pub v: f64,
    /// Length, m.
    pub length: f64,
    /// Distance along the trajectory of the midpoint, m.
    pub s: f64,
}

/// A polyline with a value (heading, speed) at each vertex, cut into pieces.
#[derive(Debug, Clone, Copy)]
struct Vertex {
    p: P2,
    yaw: f64,
    v: f64,
}

/// Interpolates between two vertices (heading along the shorter turn).
fn lerp(a: &Vertex, b: &Vertex, f: f64) -> Vertex {
    let turn = runtime::tracker::wrap(b.yaw - a.yaw);
    Vertex {
        p: [a.p[0] + (b.p[0] - a.p[0]) * f, a.p[1] + (b.p[1] - a.p[1]) * f],
        yaw: a.yaw + turn * f,
        v: a.v + (b.v - a.v) * f,
    }
}

/// Returns points every `step` metres along the polyline (its first and last included),
/// each with its interpolated heading and speed.
fn resample(vertices: &[Vertex], step: f64) -> Vec<Vertex> {
    let Some(first) = vertices.first() else {
        return Vec::new();
    };
    let mut out = vec![*first];
    let mut next = step;
    let mut travelled = 0.0;
    for pair in vertices.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        let len = distance(a.p, b.p);
        while len > 0.0 && travelled + len >= next {
            out.push(lerp(a, b, (next - travelled) / len));
            next += step;
        }
        travelled += len;
    }
    if let Some(last) = vertices.last() {
        if out.last().is_none_or(|o| distance(o.p, last.p) > 1e-9) {
            out.push(*last);
        }
    }
    out
}

/// Cuts recorded samples into pieces of [`PREDICATE_STEP_M`].
pub fn pieces(samples: &[Sample]) -> Vec<Piece> {
    let vertices: Vec<Vertex> = samples
        .iter()
        .map(|s| Vertex {
            p: [s.x, s.y],
            yaw: s.yaw,
            v: s.v,
        })
        .collect();
    let points = resample(&vertices, PREDICATE_STEP_M);
    let mut s = 0.0;
    points
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (&w[0], &w[1]);
            let length = distance(a.p, b.p);
            if length <= 0.0 {
                return None;
            }
            let mid = lerp(a, b, 0.5);
            let piece = Piece {
                at: mid.p,
                dir: [(b.p[0] - a.p[0]) / length, (b.p[1] - a.p[1]) / length],
                yaw: mid.yaw,
                v: mid.v,
                length,
                s: s + length / 2.0,
            };
            s += length;
            Some(piece)
        })
        .collect()
}

/// Samples of the human path: the heading along each leg, time from its speeds.
pub fn human_samples(path: &[[f64; 3]]) -> Vec<Sample> {
    let mut t = 0.0;
    let mut out: Vec<Sample> = Vec::with_capacity(path.len());
    for (k, w) in path.iter().enumerate() {
        if let Some(prev) = out.last() {
            let d = distance([prev.x, prev.y], [w[0], w[1]]);
            let mean = (prev.v + w[2]) / 2.0;
            t += if mean > 0.0 { d / mean } else { 0.0 };
        }
        let ahead = path.get(k + 1).or(k.checked_sub(1).and_then(|j| path.get(j)));
        let yaw = match ahead {
            Some(n) if k + 1 < path.len() => (n[1] - w[1]).atan2(n[0] - w[0]),
            Some(n) => (w[1] - n[1]).atan2(w[0] - n[0]),
            None => 0.0,
        };
        out.push(Sample {
            t,
            x: w[0],
            y: w[1],
            yaw,
            v: w[2],
        });
    }
    out
}

/// The human path's duration from its speeds (legs between two zero speeds count 0), s.
pub fn human_duration(path: &[[f64; 3]]) -> f64 {
    human_samples(path).last().map_or(0.0, |s| s.t)
}

/// The length of a polyline, m.
pub fn length(points: &[P2]) -> f64 {
    points.windows(2).map(|w| distance(w[0], w[1])).sum()
}

/// Points every `step` metres along a polyline, its ends included.
pub fn resample_points(points: &[P2], step: f64) -> Vec<P2> {
    let vertices: Vec<Vertex> = points.iter().map(|&p| Vertex { p, yaw: 0.0, v: 0.0 }).collect();
    resample(&vertices, step).into_iter().map(|v| v.p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn straight(n: usize) -> Vec<Sample> {
        (0..=n)
            .map(|i| Sample {
                t: i as f64,
                x: i as f64 * 0.1,
                y: 0.0,
                yaw: 0.0,
                v: 0.1,
            })
            .collect()
    }

    #[test]
    fn pieces_cover_the_length_in_steps() {
        let p = pieces(&straight(10));
        assert_eq!(p.len(), 20);
        let total: f64 = p.iter().map(|q| q.length).sum();
        assert!((total - 1.0).abs() < 1e-9);
        assert!((p[0].at[0] - 0.025).abs() < 1e-12 && p[0].dir == [1.0, 0.0]);
    }

    #[test]
    fn a_robot_turning_in_place_adds_no_piece() {
        let mut s = straight(2);
        s.push(Sample { yaw: 1.0, ..s[2] });
        assert_eq!(pieces(&s).len(), 4);
    }

    #[test]
    fn human_time_follows_the_speeds() {
        let path = [[0.0, 0.0, 1.0], [2.0, 0.0, 1.0], [2.0, 1.0, 0.5]];
        // 2 m at 1 m/s, then 1 m at a mean of 0.75 m/s.
        assert!((human_duration(&path) - (2.0 + 1.0 / 0.75)).abs() < 1e-12);
        let s = human_samples(&path);
        assert!((s[1].yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((s[2].yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}
