//! A simulated drive along a planned path: the tracker, the command limiter and a
//! differential-drive model stepped at the CAN rate, as a robot's loop would run them.
//!
//! At every step (50 Hz by default) the pure-pursuit tracker steers at the profile's
//! speed, the command limiter clamps and ramps the command, and the model moves by it.
//! Each step records the time, the pose, the command sent and the profile's limit at the
//! robot, from which `normc drive` writes the SCOUT 2.0 CAN log and the SpeedLimit
//! messages.

use crate::command::{CommandError, CommandLimiter, Platform, Twist};
use crate::frame::Pose;
use crate::profile::SpeedProfile;
use crate::tracker::{drive, PurePursuit};
use nalgebra::Point2;
use serde::Serialize;

/// How a drive is simulated.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveConfig {
    /// The platform's limits.
    pub platform: Platform,
    /// Steps per second (the CAN command rate, at least 50).
    pub rate_hz: f64,
    /// The stale-input timeout of the command limiter, s.
    pub timeout_s: f64,
    /// The tracker.
    pub tracker: PurePursuit,
    /// Longest simulated time, s.
    pub max_time_s: f64,
}

impl Default for DriveConfig {
    fn default() -> Self {
        Self {
            platform: Platform::SCOUT_2_0,
            rate_hz: 50.0,
            timeout_s: crate::command::DEFAULT_TIMEOUT_S,
            tracker: PurePursuit::default(),
            max_time_s: 600.0,
        }
    }
}

/// One step of a drive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveStep {
    /// Time since the start, s.
    pub t: f64,
    /// The pose at the start of the step.
    pub pose: Pose,
    /// The command sent during the step.
    pub command: Twist,
    /// The profile's planned speed at the robot's progress, m/s.
    pub planned_mps: f64,
    /// The kinematic limit at the robot's progress, m/s.
    pub limit_mps: f64,
}

/// A finished drive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DriveRun {
    /// Every step.
    pub steps: Vec<DriveStep>,
    /// Whether the robot reached the goal within the time allowed.
    pub arrived: bool,
}

/// The tracker and the command limiter of a running drive, stepped one control period at
/// a time; a loop that replans gives each step the latest path and profile.
#[derive(Debug, Clone)]
pub struct Follower {
    limiter: CommandLimiter,
    tracker: PurePursuit,
    platform: Platform,
}

/// One control step: the command and the profile's speeds at the robot's progress.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The command sent during the step.
    pub command: Twist,
    /// The profile's planned speed at the robot's progress, m/s.
    pub planned_mps: f64,
    /// The kinematic limit at the robot's progress, m/s.
    pub limit_mps: f64,
    /// Whether the tracker is within its goal tolerance of the path's last point.
    pub arrived: bool,
}

impl Follower {
    /// A follower at standstill.
    pub fn new(config: &DriveConfig) -> Result<Self, CommandError> {
        Ok(Self {
            limiter: CommandLimiter::new(config.platform, config.timeout_s)?,
            tracker: config.tracker.clone(),
            platform: config.platform,
        })
    }

    /// Starts following a new path from its first point (after a replan).
    pub fn new_path(&mut self) {
        self.tracker.restart();
    }

    /// Returns the command for the step at time `t` from `pose`, along `path` with its
    /// `profile` (one point per path point) computed from a costmap of time `costmap_at`.
    pub fn step(
        &mut self,
        t: f64,
        pose: &Pose,
        path: &[Point2<f64>],
        profile: &SpeedProfile,
        costmap_at: f64,
    ) -> Result<Control, CommandError> {
        let speed = |i: usize| profile.points.get(i).map_or(0.0, |p| p.speed_mps);
        // The tracker aims at the lower speed of the nearest point and the next one, so the
        // ramped command is down to a zone's speed before the robot reaches it; at the first
        // point, where the profile starts from standstill, at the next point's speed.
        let next = |i: usize| profile.points.get(i + 1).map_or(speed(i), |p| p.speed_mps);
        let planned = |i: usize| if i == 0 { next(0) } else { speed(i).min(next(i)) };
        let limit = |i: usize| profile.points.get(i).map_or(0.0, |p| p.limit_mps);
        let steer = self.tracker.steer(pose, path, planned);
        self.limiter
            .set_target(t, keep_curvature(steer.twist, &self.platform), costmap_at)?;
        let command = self.limiter.output(t)?;
        Ok(Control {
            command,
            planned_mps: planned(steer.nearest),
            limit_mps: limit(steer.nearest),
            arrived: steer.arrived,
        })
    }

    /// Returns the command of a step with no target (no path): the limiter ramps down to a stop.
    pub fn halt(&mut self, t: f64) -> Result<Twist, CommandError> {
        self.limiter.set_target(t, Twist::STOP, t)?;
        self.limiter.output(t)
    }
}

/// Drives from `start` along a path with its speed profile (one profile point per path
/// point); the costmap is taken as fresh at every step.
pub fn simulate(
    start: Pose,
    path: &[Point2<f64>],
    profile: &SpeedProfile,
    config: &DriveConfig,
) -> Result<DriveRun, CommandError> {
    if !(config.rate_hz.is_finite() && config.rate_hz >= crate::scout::MIN_COMMAND_HZ) {
        return Err(CommandError::BadLimit {
            name: "rate_hz",
            value: config.rate_hz,
        });
    }
    let mut follower = Follower::new(config)?;
    let dt = 1.0 / config.rate_hz;
    let steps_allowed = (config.max_time_s.max(0.0) * config.rate_hz).ceil() as usize;
    let (mut pose, mut steps, mut arrived) = (start, Vec::new(), false);
    for k in 0..steps_allowed {
        let t = k as f64 * dt;
        let control = follower.step(t, &pose, path, profile, t)?;
        steps.push(DriveStep {
            t,
            pose,
            command: control.command,
            planned_mps: control.planned_mps,
            limit_mps: control.limit_mps,
        });
        if control.arrived && control.command == Twist::STOP {
            arrived = true;
            break;
        }
        pose = drive(&pose, control.command, dt);
    }
    Ok(DriveRun { steps, arrived })
}

/// Slows a command whose rotation exceeds the platform's so that clamping keeps its
/// curvature (the arc the tracker chose) instead of straightening it.
pub fn keep_curvature(t: Twist, platform: &Platform) -> Twist {
    let over = t.w.abs() / platform.max_angular_radps;
    if over > 1.0 && t.v != 0.0 {
        Twist {
            v: t.v / over,
            w: t.w / over,
        }
    } else {
        t
    }
}
