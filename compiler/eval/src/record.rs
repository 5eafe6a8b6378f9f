//! `normc eval --record`: every tick of one run as an MCAP file (the `mcap` crate), which
//! Foxglove opens and any MCAP reader reads.
//!
//! Messages are JSON (`message_encoding` `json`) and each channel's schema is a JSON
//! Schema (`schema encoding` `jsonschema`) named after the Foxglove message it follows:
//!
//! | topic | schema | what, per tick |
//! |---|---|---|
//! | [`TOPIC_SPATIAL`] | `foxglove.Grid` | the spatial costmap (field `cost`, uint8) |
//! | [`TOPIC_KINEMATIC`] | `foxglove.Grid` | the kinematic costmap (fields `cost` and `rule`, uint8; `rule` 1 where a speed rule covers the cell) |
//! | [`TOPIC_PLAN`] | `foxglove.PosesInFrame` | the path planned (no pose when none was found) |
//! | [`TOPIC_POSE`] | `foxglove.PoseInFrame` | the robot's pose |
//! | [`TOPIC_SPEED`] | `normnav.Speed` | the commanded speed and the speed limits |
//!
//! Every topic has one message per tick; its log time (and publish time) is the tick's
//! simulated time in nanoseconds, `round(t * 1e9)`, the same as its `timestamp`. Grids
//! are in the frame [`FRAME`] (the scenario's world frame), their pose the outer corner
//! of cell (0, 0), row-major from that corner (`data[iy * row_stride + ix * cell_stride]`),
//! the bytes base64 as Foxglove's JSON encoding has them. Chunks are zstd-compressed.

use crate::closed_loop::{TickObserver, TickView};
use base64::Engine as _;
use mcap::records::{MessageHeader, Metadata};
use mcap::{Compression, WriteOptions, Writer};
use runtime::GridSpec;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

/// The spatial costmap's topic.
pub const TOPIC_SPATIAL: &str = "/costmap/spatial";
/// The kinematic costmap's topic.
pub const TOPIC_KINEMATIC: &str = "/costmap/kinematic";
/// The planned path's topic.
pub const TOPIC_PLAN: &str = "/plan";
/// The robot pose's topic.
pub const TOPIC_POSE: &str = "/robot/pose";
/// The speeds' topic.
pub const TOPIC_SPEED: &str = "/speed";
/// Every topic, in the order the channels are declared.
pub const TOPICS: [&str; 5] = [TOPIC_SPATIAL, TOPIC_KINEMATIC, TOPIC_PLAN, TOPIC_POSE, TOPIC_SPEED];
/// The frame every message is in: the scenario's world frame.
pub const FRAME: &str = "map";
/// The name of the metadata record that says which run the file holds.
pub const METADATA: &str = "normnav.run";
/// `foxglove.NumericType` UINT8.
const UINT8: u8 = 1;

/// Which run a recording holds (written as the metadata record [`METADATA`]).
#[derive(Debug, Clone)]
pub struct RunInfo {
    /// The scenario's id.
    pub scenario: String,
    /// Its file.
    pub file: String,
    /// The method.
    pub method: String,
    /// The sensor seed.
    pub seed: u64,
}

struct Channels {
    spatial: u16,
    kinematic: u16,
    plan: u16,
    pose: u16,
    speed: u16,
}

/// Writes the ticks it hears to an MCAP file.
pub struct Recorder<W: Write + Seek> {
    writer: Writer<W>,
    channels: Channels,
    info: RunInfo,
    ticks: usize,
    /// A reused buffer for a grid's bytes.
    cells: Vec<u8>,
}

fn mcap_error(e: mcap::McapError) -> String {
    format!("cannot write the recording: {e}")
}

/// Creates `path` (its folder too) and a recorder writing into it.
pub fn create(path: &Path, info: RunInfo) -> Result<Recorder<BufWriter<File>>, String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    }
    let file = File::create(path).map_err(|e| format!("cannot create `{}`: {e}", path.display()))?;
    Recorder::new(BufWriter::new(file), info)
}

impl<W: Write + Seek> Recorder<W> {
    /// A recorder writing to `w`: the header, the schemas and the channels.
    pub fn new(w: W, info: RunInfo) -> Result<Self, String> {
        let options = WriteOptions::new()
            .compression(Some(Compression::Zstd))
            .compression_threads(0)
            .profile("")
            .library(format!("normnav-eval {}", env!("CARGO_PKG_VERSION")));
        let mut writer = options.create(w).map_err(mcap_error)?;
        let mut channel = |topic: &str, name: &str, schema: Value| -> Result<u16, String> {
            let text = serde_json::to_vec_pretty(&schema).map_err(|e| e.to_string())?;
            let id = writer.add_schema(name, "jsonschema", &text).map_err(mcap_error)?;
            writer
                .add_channel(id, topic, "json", &BTreeMap::new())
                .map_err(mcap_error)
        };
        let channels = Channels {
            spatial: channel(TOPIC_SPATIAL, "foxglove.Grid", grid_schema())?,
            kinematic: channel(TOPIC_KINEMATIC, "foxglove.Grid", grid_schema())?,
            plan: channel(TOPIC_PLAN, "foxglove.PosesInFrame", poses_schema())?,
            pose: channel(TOPIC_POSE, "foxglove.PoseInFrame", pose_in_frame_schema())?,
            speed: channel(TOPIC_SPEED, "normnav.Speed", speed_schema())?,
        };
        Ok(Self {
            writer,
            channels,
            info,
            ticks: 0,
            cells: Vec::new(),
        })
    }

    /// Writes the metadata record and the summary, and returns the sink.
    pub fn finish(mut self) -> Result<W, String> {
        let info = &self.info;
        let metadata: BTreeMap<String, String> = [
            ("scenario", info.scenario.clone()),
            ("file", info.file.clone()),
            ("method", info.method.clone()),
            ("seed", info.seed.to_string()),
            ("ticks", self.ticks.to_string()),
            ("tick_hz", crate::closed_loop::TICK_HZ.to_string()),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
        self.writer
            .write_metadata(&Metadata {
                name: METADATA.to_string(),
                metadata,
            })
            .map_err(mcap_error)?;
        self.writer.finish().map_err(mcap_error)?;
        Ok(self.writer.into_inner())
    }

    fn write(&mut self, channel_id: u16, time_ns: u64, message: &Value) -> Result<(), String> {
        let data = serde_json::to_vec(message).map_err(|e| e.to_string())?;
        let header = MessageHeader {
            channel_id,
            sequence: u32::try_from(self.ticks).unwrap_or(u32::MAX),
            log_time: time_ns,
            publish_time: time_ns,
        };
        self.writer.write_to_known_channel(&header, &data).map_err(mcap_error)
    }
}

impl<W: Write + Seek> TickObserver for Recorder<W> {
    fn tick(&mut self, tick: &TickView<'_>) -> Result<(), String> {
        let ns = time_ns(tick.t);
        let stamp = timestamp(ns);
        let layers = tick.layers;
        self.cells.clear();
        self.cells.extend_from_slice(layers.spat.as_slice());
        let spatial = grid_message(&stamp, layers.spat.spec(), &["cost"], &self.cells);
        self.cells.clear();
        for (cost, rule) in layers.kin.as_slice().iter().zip(layers.vel_mask.as_slice()) {
            self.cells.extend_from_slice(&[*cost, u8::from(*rule)]);
        }
        let kinematic = grid_message(&stamp, layers.kin.spec(), &["cost", "rule"], &self.cells);
        let points = tick.path.map_or(&[][..], |p| p.points.as_slice());
        let plan = json!({"timestamp": stamp, "frame_id": FRAME, "poses": path_poses(points)});
        let p = tick.pose;
        let pose = json!({"timestamp": stamp, "frame_id": FRAME, "pose": pose_json(p.x, p.y, p.yaw)});
        let speed = json!({
            "timestamp": stamp,
            "commanded_mps": tick.commanded_mps,
            "profile_limit_mps": tick.profile_limit_mps,
            "cell_limit_mps": tick.cell_limit_mps,
            "cell_limit_ruled": tick.cell_limit_ruled,
            "has_path": tick.path.is_some(),
        });
        let c = &self.channels;
        let messages = [
            (c.spatial, spatial),
            (c.kinematic, kinematic),
            (c.plan, plan),
            (c.pose, pose),
            (c.speed, speed),
        ];
        for (channel, message) in messages {
            self.write(channel, ns, &message)?;
        }
        self.ticks += 1;
        Ok(())
    }
}

/// Simulated seconds to the log time, ns.
pub fn time_ns(t: f64) -> u64 {
    (t.max(0.0) * 1e9).round() as u64
}

fn timestamp(ns: u64) -> Value {
    json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000})
}

/// A `foxglove.Grid` of uint8 fields, `cells` interleaved (one byte per field per cell).
fn grid_message(stamp: &Value, spec: &GridSpec, fields: &[&str], cells: &[u8]) -> Value {
    let stride = fields.len();
    let fields: Vec<Value> = fields
        .iter()
        .enumerate()
        .map(|(k, name)| json!({"name": name, "offset": k, "type": UINT8}))
        .collect();
    let r = spec.resolution;
    json!({
        "timestamp": stamp,
        "frame_id": FRAME,
        "pose": {
            "position": {"x": spec.origin[0], "y": spec.origin[1], "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
        },
        "column_count": spec.width,
        "cell_size": {"x": r, "y": r},
        "row_stride": spec.width * stride,
        "cell_stride": stride,
        "fields": fields,
        "data": base64::engine::general_purpose::STANDARD.encode(cells),
    })
}

fn pose_json(x: f64, y: f64, yaw: f64) -> Value {
    let (s, c) = (yaw / 2.0).sin_cos();
    json!({
        "position": {"x": x, "y": y, "z": 0.0},
        "orientation": {"x": 0.0, "y": 0.0, "z": s, "w": c},
    })
}

/// The path's points as poses, each facing the next point (the last as the one before).
fn path_poses(points: &[[f64; 2]]) -> Vec<Value> {
    let mut yaw = 0.0;
    (0..points.len())
        .map(|i| {
            if let Some(next) = points.get(i + 1) {
                let p = points[i];
                yaw = (next[1] - p[1]).atan2(next[0] - p[0]);
            }
            pose_json(points[i][0], points[i][1], yaw)
        })
        .collect()
}

fn time_schema() -> Value {
    json!({
        "type": "object",
        "title": "time",
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999},
        },
    })
}

fn xyz_schema(title: &str, names: &[&str]) -> Value {
    let properties: serde_json::Map<String, Value> = names
        .iter()
        .map(|n| (n.to_string(), json!({"type": "number"})))
        .collect();
    json!({"title": title, "type": "object", "properties": properties})
}

fn pose_schema() -> Value {
    json!({
        "title": "foxglove.Pose",
        "type": "object",
        "properties": {
            "position": xyz_schema("foxglove.Vector3", &["x", "y", "z"]),
            "orientation": xyz_schema("foxglove.Quaternion", &["x", "y", "z", "w"]),
        },
    })
}

/// The JSON Schema of the grids: Foxglove's `foxglove.Grid` message.
pub fn grid_schema() -> Value {
    json!({
        "title": "foxglove.Grid",
        "description": "A costmap of normnav's runtime: one uint8 per field per cell, row-major from the corner at `pose`",
        "type": "object",
        "properties": {
            "timestamp": time_schema(),
            "frame_id": {"type": "string"},
            "pose": pose_schema(),
            "column_count": {"type": "integer", "minimum": 0},
            "cell_size": xyz_schema("foxglove.Vector2", &["x", "y"]),
            "row_stride": {"type": "integer", "minimum": 0},
            "cell_stride": {"type": "integer", "minimum": 0},
            "fields": {
                "type": "array",
                "items": {
                    "title": "foxglove.PackedElementField",
                    "type": "object",
                    "properties": {
                        "name": {"type": "string"},
                        "offset": {"type": "integer", "minimum": 0},
                        "type": {"title": "foxglove.NumericType", "type": "integer", "description": "1: UINT8"},
                    },
                },
            },
            "data": {"type": "string", "contentEncoding": "base64"},
        },
    })
}

fn poses_schema() -> Value {
    json!({
        "title": "foxglove.PosesInFrame",
        "description": "The path planned at the tick, from the robot to the goal (or to the window's edge)",
        "type": "object",
        "properties": {
            "timestamp": time_schema(),
            "frame_id": {"type": "string"},
            "poses": {"type": "array", "items": pose_schema()},
        },
    })
}

fn pose_in_frame_schema() -> Value {
    json!({
        "title": "foxglove.PoseInFrame",
        "description": "The robot's pose at the tick",
        "type": "object",
        "properties": {
            "timestamp": time_schema(),
            "frame_id": {"type": "string"},
            "pose": pose_schema(),
        },
    })
}

fn speed_schema() -> Value {
    json!({
        "title": "normnav.Speed",
        "description": "The speeds of a tick, m/s",
        "type": "object",
        "properties": {
            "timestamp": time_schema(),
            "commanded_mps": {"type": "number", "description": "translational speed commanded at the tick's first control step"},
            "profile_limit_mps": {"type": "number", "description": "the speed profile's limit at the robot (0 without a path)"},
            "cell_limit_mps": {"type": "number", "description": "the velocity limiter's limit at the robot's cell"},
            "cell_limit_ruled": {"type": "boolean", "description": "whether a speed rule sets cell_limit_mps (else the platform's maximum)"},
            "has_path": {"type": "boolean", "description": "whether the tick found a path"},
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_times_are_the_ticks_in_nanoseconds() {
        assert_eq!(time_ns(0.0), 0);
        assert_eq!(time_ns(0.1), 100_000_000);
        assert_eq!(time_ns(123.0 / 10.0), 12_300_000_000);
        assert_eq!(timestamp(12_300_000_000), json!({"sec": 12, "nsec": 300_000_000}));
    }

    #[test]
    fn a_grid_message_keeps_the_cells_and_the_geometry() {
        let spec = GridSpec {
            resolution: 0.05,
            width: 3,
            height: 2,
            origin: [1.0, -2.0],
        };
        let m = grid_message(
            &timestamp(5),
            &spec,
            &["cost", "rule"],
            &[1, 0, 2, 1, 3, 0, 4, 1, 5, 0, 255, 1],
        );
        assert_eq!(m["column_count"], 3);
        assert_eq!(m["row_stride"], 6);
        assert_eq!(m["cell_stride"], 2);
        assert_eq!(m["pose"]["position"]["y"], -2.0);
        assert_eq!(m["fields"][1], json!({"name": "rule", "offset": 1, "type": 1}));
        let data = base64::engine::general_purpose::STANDARD
            .decode(m["data"].as_str().unwrap())
            .unwrap();
        assert_eq!(data[6], 4, "row 1, column 0: cost");
    }

    #[test]
    fn path_poses_face_the_next_point() {
        let poses = path_poses(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0]]);
        assert_eq!(poses.len(), 3);
        let yaw = |k: usize| {
            let o = &poses[k]["orientation"];
            2.0 * o["z"].as_f64().unwrap().atan2(o["w"].as_f64().unwrap())
        };
        assert!((yaw(0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!(yaw(1).abs() < 1e-12 && yaw(2).abs() < 1e-12);
    }
}
