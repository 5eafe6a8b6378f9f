//! What the robot perceives at one tick: grid, pose, obstacle points and grounded objects.
//!
//! JSON and YAML share one shape (see `runtime/README.md`):
//! `{"grid": {...}, "robot": {"x", "y", "yaw"}, "points": [[x, y, z], ...],
//!   "objects": [{"label": "car", "box": [xmin, ymin, xmax, ymax], "score": 0.9}]}`.

use crate::grid::GridSpec;
use crate::program::Params;
use serde::{Deserialize, Serialize};

/// The robot pose in the grid frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
    /// Heading in radians, counter-clockwise from +x.
    #[serde(default)]
    pub yaw: f64,
}

/// A robot-centred window that follows the pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollingWindow {
    /// Metres per cell (default 0.05).
    #[serde(default = "default_resolution")]
    pub resolution: f64,
    /// Window size along x, metres (default 10).
    #[serde(default = "default_extent")]
    pub size_x: f64,
    /// Window size along y, metres (default 10).
    #[serde(default = "default_extent")]
    pub size_y: f64,
}

fn default_resolution() -> f64 {
    0.05
}

fn default_extent() -> f64 {
    10.0
}

impl Default for RollingWindow {
    fn default() -> Self {
        Self {
            resolution: default_resolution(),
            size_x: default_extent(),
            size_y: default_extent(),
        }
    }
}

/// How the frame places its grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum GridSource {
    /// A fixed map: resolution, width, height, origin.
    Fixed(GridSpec),
    /// A rolling window centred on the robot: `{"rolling": {...}}`.
    Rolling {
        /// The window's size and resolution.
        rolling: RollingWindow,
    },
}

impl Default for GridSource {
    fn default() -> Self {
        Self::Rolling {
            rolling: RollingWindow::default(),
        }
    }
}

/// One object grounded by camera-LiDAR fusion, as an axis-aligned box in the grid frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameObject {
    /// Detector label; resolved to a program class through the vocabulary's labels.
    pub label: String,
    /// `[xmin, ymin, xmax, ymax]` in metres.
    #[serde(rename = "box")]
    pub bbox: [f64; 4],
    /// Detection score, if the grounder gives one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub score: Option<f64>,
}

/// Parameter overrides for one run; every field is optional.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamOverrides {
    /// See [`Params::alpha`].
    pub alpha: Option<f64>,
    /// See [`Params::margin_m`].
    pub margin_m: Option<f64>,
    /// See [`Params::tau`].
    pub tau: Option<f64>,
    /// See [`Params::z_min_m`].
    pub z_min_m: Option<f64>,
    /// See [`Params::h_max_m`].
    pub h_max_m: Option<f64>,
    /// See [`Params::robot_radius_m`].
    pub robot_radius_m: Option<f64>,
    /// See [`Params::mode`].
    pub mode: Option<crate::program::Mode>,
}

impl ParamOverrides {
    /// Returns the parameters with these overrides applied.
    pub fn apply(&self, base: &Params) -> Params {
        let mut p = base.clone();
        p.alpha = self.alpha.unwrap_or(p.alpha);
        p.margin_m = self.margin_m.unwrap_or(p.margin_m);
        p.tau = self.tau.unwrap_or(p.tau);
        p.z_min_m = self.z_min_m.unwrap_or(p.z_min_m);
        p.h_max_m = self.h_max_m.unwrap_or(p.h_max_m);
        p.robot_radius_m = self.robot_radius_m.unwrap_or(p.robot_radius_m);
        p.mode = self.mode.unwrap_or(p.mode);
        p
    }
}

/// Everything the runtime needs for one tick.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    /// The grid: fixed, or a rolling window (the default).
    #[serde(default)]
    pub grid: GridSource,
    /// Robot pose in the grid frame.
    #[serde(default)]
    pub robot: Pose,
    /// Obstacle candidates `[x, y, z]` in the grid frame, ground at z = 0.
    #[serde(default)]
    pub points: Vec<[f64; 3]>,
    /// Grounded objects.
    #[serde(default)]
    pub objects: Vec<FrameObject>,
    /// Parameter overrides for this frame.
    #[serde(default, skip_serializing_if = "is_default")]
    pub params: ParamOverrides,
}

fn is_default(p: &ParamOverrides) -> bool {
    *p == ParamOverrides::default()
}
