//! The speed profile along a planned path: the kinematic costmap turned into speeds.
//!
//! At each point of the path the limit is the velocity limiter's
//! ([`crate::velocity::speed_limit_at`]): the kinematic value of its cell mapped through
//! the speed classes where a speed rule covers it, else the robot-wide rule's speed, else
//! the platform's maximum. A point also takes the lower limit of the next point's cell,
//! so the robot is at a zone's speed where it crosses into the zone, not half a cell
//! later.
//!
//! The profile then obeys the deceleration limit (`decel`, default 0.5 m/s^2) backwards
//! from every slow zone and from the goal, where it stops, and the acceleration limit
//! forwards from the robot's current speed:
//! `v_i = min(limit_i, sqrt(v_{i-1}^2 + 2 a ds), sqrt(v_{i+1}^2 + 2 d ds))`. So the robot
//! is already slow entering a slow zone and speeds up again after it, where a limit over
//! the whole path would keep it slow all the way.
//!
//! [`Lookahead::RobotCell`] gives the paper's behaviour instead: each point's speed is the
//! limit of its own cell, with no look-ahead and no ramps.

use crate::grid::GridSpec;
use crate::output::Layers;
use crate::program::{Params, RobotRule};
use crate::velocity::{self, SpeedSource};
use nalgebra::Point2;
use serde::Serialize;
use std::fmt;

/// How far the limiter looks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Lookahead {
    /// Along the path, with deceleration and acceleration limits (the default).
    #[default]
    Path,
    /// The robot's cell only, as in the paper.
    RobotCell,
}

/// How a profile is shaped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProfileConfig {
    /// Deceleration limit, m/s^2 (the `decel` parameter).
    pub decel_mps2: f64,
    /// Acceleration limit, m/s^2.
    pub accel_mps2: f64,
    /// The robot's speed at the first point, m/s.
    pub start_mps: f64,
    /// Whether the robot stops at the last point.
    pub stop_at_goal: bool,
    /// Along the path, or the robot's cell only.
    pub lookahead: Lookahead,
}

impl ProfileConfig {
    /// Returns the configuration of a program's parameters: `decel` for both limits, from
    /// standstill, stopping at the goal, looking along the path.
    pub fn from_params(params: &Params) -> Self {
        Self {
            decel_mps2: params.decel,
            accel_mps2: params.decel,
            start_mps: 0.0,
            stop_at_goal: true,
            lookahead: Lookahead::Path,
        }
    }
}

/// One point of a profile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProfilePoint {
    /// Distance along the path from its first point, m.
    pub s_m: f64,
    /// Position, m.
    pub x: f64,
    /// Position, m.
    pub y: f64,
    /// The limit of the point's cell, m/s.
    pub limit_mps: f64,
    /// Where the cell's limit comes from.
    pub source: SpeedSource,
    /// The planned speed, m/s.
    pub speed_mps: f64,
}

/// A speed profile along a path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedProfile {
    /// The configuration it was built with.
    pub config: ProfileConfig,
    /// One point per path point.
    pub points: Vec<ProfilePoint>,
}

impl SpeedProfile {
    /// Returns the planned speed at a distance along the path (linear between points;
    /// the first or last point's speed outside), or `None` for an empty profile.
    pub fn speed_at(&self, s_m: f64) -> Option<f64> {
        let after = self.points.iter().position(|p| p.s_m >= s_m);
        match after {
            Some(0) => self.points.first().map(|p| p.speed_mps),
            Some(i) => {
                let (a, b) = (self.points.get(i - 1)?, self.points.get(i)?);
                let span = b.s_m - a.s_m;
                let f = if span > 0.0 { (s_m - a.s_m) / span } else { 1.0 };
                Some(a.speed_mps + (b.speed_mps - a.speed_mps) * f)
            }
            None => self.points.last().map(|p| p.speed_mps),
        }
    }
}

/// Why a profile cannot be built.
#[derive(Debug, Clone, PartialEq)]
pub enum ProfileError {
    /// The path was planned on another grid than the kinematic costmap's.
    GridMismatch {
        /// The path's grid.
        path: GridSpec,
        /// The kinematic costmap's grid.
        kin: GridSpec,
    },
    /// The kinematic costmap and its speed-rule mask differ in size.
    MaskMismatch,
    /// The path has no point.
    EmptyPath,
    /// A path point is NaN or infinite.
    NonFinite {
        /// Index of the point.
        index: usize,
    },
    /// A limit or the start speed is not a finite positive (or, for the start, non-negative) number.
    BadConfig(String),
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::GridMismatch { path, kin } => write!(
                f,
                "the path was planned on a {} x {} grid at {} m but the kinematic costmap is {} x {} at {} m",
                path.width, path.height, path.resolution, kin.width, kin.height, kin.resolution
            ),
            Self::MaskMismatch => write!(f, "the kinematic costmap and its speed-rule mask differ in size"),
            Self::EmptyPath => write!(f, "the path has no point"),
            Self::NonFinite { index } => write!(f, "path point {index} is not finite"),
            Self::BadConfig(m) => write!(f, "invalid speed-profile configuration: {m}"),
        }
    }
}

impl std::error::Error for ProfileError {}

/// Builds the speed profile of a path planned on `grid` over a tick's kinematic costmap.
pub fn speed_profile(
    layers: &Layers,
    params: &Params,
    robot: &RobotRule,
    grid: &GridSpec,
    path: &[Point2<f64>],
    config: ProfileConfig,
) -> Result<SpeedProfile, ProfileError> {
    check(layers, grid, path, &config)?;
    let limits: Vec<_> = path
        .iter()
        .map(|p| velocity::speed_limit_at(layers, params, robot, *p))
        .collect();
    let mut s = 0.0;
    let mut points = Vec::with_capacity(path.len());
    for (i, (p, limit)) in path.iter().zip(&limits).enumerate() {
        if let Some(prev) = i.checked_sub(1).and_then(|j| path.get(j)) {
            s += (p - prev).norm();
        }
        points.push(ProfilePoint {
            s_m: s,
            x: p.x,
            y: p.y,
            limit_mps: limit.mps,
            source: limit.source,
            speed_mps: limit.mps,
        });
    }
    if config.lookahead == Lookahead::Path {
        shape(&mut points, &config);
    }
    Ok(SpeedProfile { config, points })
}

/// Checks the grids, the path and the configuration.
fn check(layers: &Layers, grid: &GridSpec, path: &[Point2<f64>], config: &ProfileConfig) -> Result<(), ProfileError> {
    let kin = *layers.kin.spec();
    if &kin != grid {
        return Err(ProfileError::GridMismatch { path: *grid, kin });
    }
    if layers.vel_mask.spec() != &kin {
        return Err(ProfileError::MaskMismatch);
    }
    if path.is_empty() {
        return Err(ProfileError::EmptyPath);
    }
    if let Some(index) = path.iter().position(|p| !(p.x.is_finite() && p.y.is_finite())) {
        return Err(ProfileError::NonFinite { index });
    }
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(config.decel_mps2) || !positive(config.accel_mps2) {
        return Err(ProfileError::BadConfig(format!(
            "deceleration {} and acceleration {} m/s^2 must be positive",
            config.decel_mps2, config.accel_mps2
        )));
    }
    if !(config.start_mps.is_finite() && config.start_mps >= 0.0) {
        return Err(ProfileError::BadConfig(format!(
            "the start speed {} m/s must be a number of at least 0",
            config.start_mps
        )));
    }
    Ok(())
}

/// Applies the look-ahead, the acceleration and the deceleration limits.
fn shape(points: &mut [ProfilePoint], config: &ProfileConfig) {
    // A point takes the lower limit of its own and the next cell.
    let next: Vec<f64> = points
        .iter()
        .skip(1)
        .map(|p| p.limit_mps)
        .chain(std::iter::once(f64::INFINITY))
        .collect();
    for (p, n) in points.iter_mut().zip(next) {
        p.speed_mps = p.limit_mps.min(n);
    }
    if let Some(first) = points.first_mut() {
        first.speed_mps = first.speed_mps.min(config.start_mps);
    }
    if config.stop_at_goal {
        if let Some(last) = points.last_mut() {
            last.speed_mps = 0.0;
        }
    }
    for i in 1..points.len() {
        let (prev, ds) = (points[i - 1].speed_mps, points[i].s_m - points[i - 1].s_m);
        let reachable = (prev * prev + 2.0 * config.accel_mps2 * ds).sqrt();
        points[i].speed_mps = points[i].speed_mps.min(reachable);
    }
    for i in (0..points.len().saturating_sub(1)).rev() {
        let (next, ds) = (points[i + 1].speed_mps, points[i + 1].s_m - points[i].s_m);
        let stoppable = (next * next + 2.0 * config.decel_mps2 * ds).sqrt();
        points[i].speed_mps = points[i].speed_mps.min(stoppable);
    }
}
