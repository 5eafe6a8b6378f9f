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

/// How the frame places its grid: `{resolution, width, height, origin}` for a fixed map,
/// or `{rolling: {resolution, size_x, size_y}}` for a window centred on the robot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
#[serde(try_from = "GridFields")]
pub enum GridSource {
    /// A fixed map: resolution, width, height, origin.
    Fixed(GridSpec),
    /// A rolling window centred on the robot: `{"rolling": {...}}`.
    Rolling {
        /// The window's size and resolution.
        rolling: RollingWindow,
    },
}

/// The fields a frame's `grid` may have, read before deciding which kind of grid it is,
/// so a mistake names the field instead of "did not match any variant".
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GridFields {
    resolution: Option<f64>,
    width: Option<usize>,
    height: Option<usize>,
    origin: Option<[f64; 2]>,
    rolling: Option<RollingWindow>,
}

impl TryFrom<GridFields> for GridSource {
    type Error = String;

    fn try_from(g: GridFields) -> Result<Self, String> {
        let fixed = [
            ("resolution", g.resolution.is_some()),
            ("width", g.width.is_some()),
            ("height", g.height.is_some()),
            ("origin", g.origin.is_some()),
        ];
        let given: Vec<&str> = fixed.iter().filter(|(_, set)| *set).map(|(name, _)| *name).collect();
        if let Some(rolling) = g.rolling {
            if !given.is_empty() {
                return Err(format!(
                    "`grid` has both `rolling` and `{}`: a grid is either fixed \
                     (resolution, width, height, origin) or a rolling window ({{rolling: {{resolution, size_x, size_y}}}})",
                    given.join("`, `")
                ));
            }
            return Ok(Self::Rolling { rolling });
        }
        match (g.resolution, g.width, g.height, g.origin) {
            (Some(resolution), Some(width), Some(height), Some(origin)) => Ok(Self::Fixed(GridSpec {
                resolution,
                width,
                height,
                origin,
            })),
            _ => {
                let missing: Vec<&str> = fixed.iter().filter(|(_, set)| !*set).map(|(name, _)| *name).collect();
                Err(format!(
                    "`grid` lacks `{}`: a fixed grid needs resolution, width, height and origin \
                     (or give `rolling: {{resolution, size_x, size_y}}` for a window centred on the robot)",
                    missing.join("`, `")
                ))
            }
        }
    }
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
    #[serde(default, deserialize_with = "points")]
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

/// Reads `points`, saying which point is not `[x, y, z]` and why.
fn points<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<Vec<[f64; 3]>, D::Error> {
    struct Points;
    impl<'de> serde::de::Visitor<'de> for Points {
        type Value = Vec<[f64; 3]>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a list of points [x, y, z]")
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 20));
            loop {
                let index = out.len();
                match seq.next_element::<Point>() {
                    Ok(Some(Point(p))) => out.push(p),
                    Ok(None) => return Ok(out),
                    Err(e) => return Err(serde::de::Error::custom(format!("points[{index}]: {e}"))),
                }
            }
        }
    }
    deserializer.deserialize_seq(Points)
}

/// One point: exactly three numbers.
struct Point([f64; 3]);

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Xyz;
        impl<'de> serde::de::Visitor<'de> for Xyz {
            type Value = Point;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a point [x, y, z] of three numbers")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Point, A::Error> {
                let mut p = [0.0; 3];
                for (i, v) in p.iter_mut().enumerate() {
                    *v = seq
                        .next_element::<f64>()?
                        .ok_or_else(|| serde::de::Error::custom(format!("a point is [x, y, z], found {i} numbers")))?;
                }
                let mut extra = 0usize;
                while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    extra += 1;
                }
                if extra > 0 {
                    return Err(serde::de::Error::custom(format!(
                        "a point is [x, y, z], found {} numbers",
                        3 + extra
                    )));
                }
                Ok(Point(p))
            }
        }
        deserializer.deserialize_seq(Xyz)
    }
}

impl Frame {
    /// Parses a frame written as JSON.
    pub fn from_json(text: &str) -> Result<Frame, String> {
        crate::input::check_nesting(text, crate::input::MAX_NESTING)?;
        serde_json::from_str(text).map_err(|e| e.to_string())
    }

    /// Parses a frame written as YAML (an empty or comment-only text is the empty frame).
    pub fn from_yaml(text: &str) -> Result<Frame, String> {
        crate::input::check_nesting(text, crate::input::MAX_NESTING)?;
        if text
            .lines()
            .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'))
        {
            return Ok(Frame::default());
        }
        serde_yaml::from_str(text).map_err(|e| e.to_string())
    }

    /// Parses a frame as JSON when its first non-blank character is `{`, else as YAML.
    pub fn from_str_auto(text: &str) -> Result<Frame, String> {
        if text.trim_start().starts_with('{') {
            Self::from_json(text)
        } else {
            Self::from_yaml(text)
        }
    }
}
