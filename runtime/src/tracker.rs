//! A pure-pursuit path tracker and a differential-drive model, shared by a robot's loop
//! and a simulator.
//!
//! Pure pursuit steers towards the point of the path one look-ahead distance ahead of
//! the robot: with `alpha` the angle of that point in the robot's frame and `L` its
//! distance, the arc through it has curvature `2 sin(alpha) / L`, and the command is
//! `(v, v x curvature)` with `v` the speed profile's speed at the robot's progress along
//! the path. When the point lies more than [`PurePursuit::turn_in_place`] off the heading
//! (a differential drive can turn on the spot), the robot turns in place first. Progress
//! along the path only moves forward, so a path that doubles back is followed in order.

use crate::command::Twist;
use crate::frame::Pose;
use nalgebra::{Point2, Vector2};
use std::f64::consts::PI;

/// Pure-pursuit settings and progress.
#[derive(Debug, Clone, PartialEq)]
pub struct PurePursuit {
    /// Look-ahead distance, m.
    pub lookahead_m: f64,
    /// Heading error beyond which the robot turns in place, rad.
    pub turn_in_place: f64,
    /// Rotational speed of a turn in place, rad/s.
    pub turn_rate_radps: f64,
    /// Distance to the last point at which the goal counts as reached, m.
    pub goal_tolerance_m: f64,
    /// Index of the path point nearest the robot so far.
    progress: usize,
}

impl Default for PurePursuit {
    fn default() -> Self {
        Self {
            lookahead_m: 0.6,
            turn_in_place: PI / 3.0,
            turn_rate_radps: 0.5,
            goal_tolerance_m: 0.1,
            progress: 0,
        }
    }
}

/// One step of the tracker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steer {
    /// The command.
    pub twist: Twist,
    /// Index of the path point nearest the robot.
    pub nearest: usize,
    /// Whether the robot is within the goal tolerance of the last point.
    pub arrived: bool,
}

impl PurePursuit {
    /// Returns the default tracker with another look-ahead distance, m.
    pub fn with_lookahead(lookahead_m: f64) -> Self {
        Self {
            lookahead_m,
            ..Self::default()
        }
    }

    /// Forgets the progress, to follow a new path from its first point (after a replan).
    pub fn restart(&mut self) {
        self.progress = 0;
    }

    /// Returns the index of the path point nearest the robot so far.
    pub fn progress(&self) -> usize {
        self.progress
    }

    /// Returns the command that follows `path` from `pose` at the profile speed `speed`
    /// (`speed(i)` gives the planned speed at path point `i`); a stop once arrived or for
    /// an empty path or a non-finite pose.
    pub fn steer(&mut self, pose: &Pose, path: &[Point2<f64>], speed: impl Fn(usize) -> f64) -> Steer {
        let robot = Point2::new(pose.x, pose.y);
        let stop = |nearest, arrived| Steer {
            twist: Twist::STOP,
            nearest,
            arrived,
        };
        let Some(last) = path.last() else {
            return stop(0, true);
        };
        if !(pose.x.is_finite() && pose.y.is_finite() && pose.yaw.is_finite()) {
            return stop(self.progress, false);
        }
        self.advance(robot, path);
        if (last - robot).norm() <= self.goal_tolerance_m {
            return stop(self.progress, true);
        }
        let target = self.target(robot, path);
        let alpha = wrap(heading_to(robot, target) - pose.yaw);
        let twist = if alpha.abs() > self.turn_in_place {
            Twist {
                v: 0.0,
                w: self.turn_rate_radps.copysign(alpha),
            }
        } else {
            let v = speed(self.progress).max(0.0);
            let distance = (target - robot).norm().max(1e-6);
            Twist {
                v,
                w: v * 2.0 * alpha.sin() / distance,
            }
        };
        Steer {
            twist,
            nearest: self.progress,
            arrived: false,
        }
    }

    /// Moves the progress to the nearest point within a look-ahead of the current one.
    fn advance(&mut self, robot: Point2<f64>, path: &[Point2<f64>]) {
        let window = path.iter().enumerate().skip(self.progress);
        let reach = self.lookahead_m.max(0.0) * 2.0;
        let mut best = (self.progress, f64::INFINITY);
        let start = path.get(self.progress).copied().unwrap_or(robot);
        for (i, p) in window {
            let d = (p - robot).norm();
            if d < best.1 {
                best = (i, d);
            }
            if (p - start).norm() > reach + best.1 {
                break;
            }
        }
        self.progress = best.0;
    }

    /// Returns the first point past the progress at least a look-ahead away (else the last).
    fn target(&self, robot: Point2<f64>, path: &[Point2<f64>]) -> Point2<f64> {
        path.iter()
            .skip(self.progress)
            .find(|p| (*p - robot).norm() >= self.lookahead_m)
            .or(path.last())
            .copied()
            .unwrap_or(robot)
    }
}

/// Returns the heading from one point to another, rad.
fn heading_to(from: Point2<f64>, to: Point2<f64>) -> f64 {
    let d: Vector2<f64> = to - from;
    d.y.atan2(d.x)
}

/// Wraps an angle to `(-pi, pi]`.
pub fn wrap(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

/// Integrates a differential-drive (unicycle) model exactly over `dt` seconds of a
/// constant command.
pub fn drive(pose: &Pose, twist: Twist, dt: f64) -> Pose {
    let (v, w) = (twist.v, twist.w);
    let yaw = pose.yaw + w * dt;
    let (dx, dy) = if w.abs() < 1e-9 {
        (v * dt * pose.yaw.cos(), v * dt * pose.yaw.sin())
    } else {
        let r = v / w;
        (r * (yaw.sin() - pose.yaw.sin()), -r * (yaw.cos() - pose.yaw.cos()))
    };
    Pose {
        x: pose.x + dx,
        y: pose.y + dy,
        yaw: wrap(yaw),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_drives_straight_and_on_an_arc() {
        let p = drive(&Pose::default(), Twist { v: 1.0, w: 0.0 }, 2.0);
        assert!((p.x - 2.0).abs() < 1e-12 && p.y.abs() < 1e-12);
        // A quarter circle of radius 1.
        let q = drive(&Pose::default(), Twist { v: 1.0, w: 1.0 }, PI / 2.0);
        assert!((q.x - 1.0).abs() < 1e-9 && (q.y - 1.0).abs() < 1e-9 && (q.yaw - PI / 2.0).abs() < 1e-9);
    }

    #[test]
    fn pursuit_follows_an_l_shaped_path_to_its_end() {
        let mut path: Vec<Point2<f64>> = (0..=40).map(|i| Point2::new(i as f64 * 0.05, 0.0)).collect();
        path.extend((1..=40).map(|i| Point2::new(2.0, i as f64 * 0.05)));
        let mut tracker = PurePursuit::default();
        let mut pose = Pose::default();
        let mut arrived = false;
        for _ in 0..3000 {
            let s = tracker.steer(&pose, &path, |_| 0.5);
            if s.arrived {
                arrived = true;
                break;
            }
            pose = drive(&pose, s.twist, 0.02);
        }
        assert!(arrived, "stopped at {pose:?}");
        assert!((pose.x - 2.0).abs() < 0.15 && (pose.y - 2.0).abs() < 0.15);
    }
}
