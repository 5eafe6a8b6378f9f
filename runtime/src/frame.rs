//! What the robot perceives at one tick: grid, pose, obstacle points and grounded objects.
//!
//! JSON and YAML share one shape (see `runtime/README.md`):
//! `{"grid": {...}, "robot": {"x", "y", "yaw"}, "points": [[x, y, z], ...],
//!   "objects": [{"label": "car", "box": [xmin, ymin, xmax, ymax], "score": 0.9}]}`.

use crate::grid::GridSpec;
use serde::{Deserialize, Serialize};
pub use vocab::params::Overrider;
pub use vocab::{ParamOverrides, ParamValue};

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

/// Reads a frame's `params`: a map from parameter names (`margin_m` or `margin`) to
/// numbers, each checked against the parameter table as the compiler checks it. A frame
/// may override only what the table lets a frame override (never the mode).
fn frame_params<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<ParamOverrides, D::Error> {
    let map = std::collections::BTreeMap::<String, serde_json::Value>::deserialize(deserializer)?;
    let mut overrides = ParamOverrides::default();
    for (name, value) in map {
        let value = match (value.as_f64(), value.as_str()) {
            (Some(v), _) => ParamValue::Number(v),
            (None, Some(word)) => match vocab::params::lookup(&name).and_then(|s| s.parse_word(word)) {
                Some(v) => v,
                None => {
                    return Err(serde::de::Error::custom(format!(
                        "`params.{name}`: `{word}` is not a number"
                    )))
                }
            },
            (None, None) => {
                return Err(serde::de::Error::custom(format!(
                    "`params.{name}` must be a number, found {value}"
                )))
            }
        };
        overrides
            .set(&name, value, Overrider::Frame)
            .map_err(|e| serde::de::Error::custom(format!("`params`: {e}")))?;
    }
    Ok(overrides)
}

/// Writes a frame's `params` as a map from program fields to values.
fn write_frame_params<S: serde::Serializer>(overrides: &ParamOverrides, serializer: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut map = serializer.serialize_map(None)?;
    for (spec, value) in overrides.iter() {
        match value {
            ParamValue::Number(v) => map.serialize_entry(spec.field, &v)?,
            ParamValue::Mode(m) => map.serialize_entry(spec.field, &m)?,
        }
    }
    map.end()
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
    /// Parameter overrides for this frame (perception parameters only; see the parameter table).
    #[serde(
        default,
        deserialize_with = "frame_params",
        serialize_with = "write_frame_params",
        skip_serializing_if = "ParamOverrides::is_empty"
    )]
    pub params: ParamOverrides,
}
