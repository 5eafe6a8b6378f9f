//! `summary.json`: per-layer statistics, the objects' traversability, the tick's counters
//! and the speed limit at the robot.

use crate::layer::{LayerKind, LayerName};
use crate::{speed, write_file, ExportError};
use nalgebra::Point2;
use runtime::frame::{Frame, Pose};
use runtime::grid::{Grid, GridSpec};
use runtime::output::{tick_warnings, IgnoredObject, Layers, ObjectReport, TickStats};
use runtime::program::{Mode, Params, Program, Speed};
use runtime::velocity;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The value of [`Summary::format`].
pub const SUMMARY_FORMAT: &str = "normnav-tick-summary";
/// The schema version of [`Summary`].
pub const SUMMARY_VERSION: u32 = 2;

/// What one tick produced, for people and scripts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Always [`SUMMARY_FORMAT`].
    pub format: &'static str,
    /// [`SUMMARY_VERSION`].
    pub version: u32,
    /// Which reading of the paper the layers follow.
    pub mode: Mode,
    /// Whether the mode is the paper's experiment mode, not one to drive a robot with.
    pub experiment: bool,
    /// What a reader should know: the experiment mode, ignored objects, dropped input.
    pub warnings: Vec<String>,
    /// The grid.
    pub grid: GridSpec,
    /// The robot and what lies under it.
    pub robot: RobotSummary,
    /// The admissible speed at the robot.
    pub speed_limit: SpeedLimit,
    /// Statistics of every layer.
    pub layers: LayerSummaries,
    /// The objects matched at this tick, with their traversability.
    pub objects: Vec<ObjectReport>,
    /// The objects of the frame the tick ignored, with the reason.
    pub ignored: Vec<IgnoredObject>,
    /// What the tick dropped.
    pub stats: TickStats,
    /// The planned path, when `normc plan` or `normc drive` wrote the summary.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan: Option<crate::plan::PlanSummary>,
}

/// The robot's pose and cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotSummary {
    /// Pose in the grid frame.
    pub pose: Pose,
    /// `[ix, iy]` of the robot's cell, `None` outside the grid.
    pub cell: Option<[usize; 2]>,
    /// Spatial cost under the robot.
    pub spat: Option<u8>,
    /// Whether the robot's cell is in the blocked planning space.
    pub blocked: Option<bool>,
}

/// Where the speed limit at the robot comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedSource {
    /// An object's speed rule covers the robot's cell (the kinematic layer).
    ObjectRule,
    /// The robot-wide default speed.
    RobotRule,
    /// No rule: the platform's maximum speed.
    MaxSpeed,
}

/// The admissible translational speed at the robot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedLimit {
    /// Metres per second.
    pub mps: f64,
    /// Percent of the maximum speed.
    pub percent_of_max: f64,
    /// Where it comes from.
    pub source: SpeedSource,
    /// The speed class, when the kinematic value is exactly one.
    pub class: Option<Speed>,
    /// The kinematic value at the robot, when a speed rule covers it.
    pub kin: Option<u8>,
}

/// Statistics of a cost-like layer (over the cells its rule mask covers, for `dir`, `vel`, `kin`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CostStats {
    /// Cells counted.
    pub cells: usize,
    /// Lowest value.
    pub min: Option<u8>,
    /// Highest value.
    pub max: Option<u8>,
    /// Mean value, rounded to 1e-4.
    pub mean: Option<f64>,
    /// Cells at 255 (lethal in cost layers, fast in speed layers).
    pub value_255: usize,
    /// Cells at 100 (free space in cost layers).
    pub value_100: usize,
    /// Cells below 100 (cheaper than free space: the preferred side).
    pub below_100: usize,
    /// Cells strictly between 100 and 255.
    pub between_100_255: usize,
}

/// Cells per speed class of a speed layer, over the cells a speed rule covers.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SpeedCounts {
    /// Cells at each class's value, slowest first.
    pub classes: Vec<(Speed, usize)>,
    /// Cells at any other value.
    pub other: usize,
}

/// Written as `{"slow": n, "normal": n, "fast": n, "other": n}`, classes slowest first.
impl Serialize for SpeedCounts {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(self.classes.len() + 1))?;
        for (speed, n) in &self.classes {
            map.serialize_entry(speed.word(), n)?;
        }
        map.serialize_entry("other", &self.other)?;
        map.end()
    }
}

/// Cells per semantic value.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct SemanticStats {
    /// `C_sem = 0`: geometry stands.
    pub none: usize,
    /// `C_sem = 1`: forced free.
    pub forced_free: usize,
    /// `C_sem = 2`: forced lethal.
    pub forced_lethal: usize,
    /// Any other value (none in a valid tick).
    pub other: usize,
}

/// Coverage of a boolean mask.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MaskStats {
    /// Cells set.
    pub set: usize,
    /// Cells in the grid.
    pub cells: usize,
    /// `set / cells`, rounded to 1e-4.
    pub coverage: f64,
}

/// Statistics of every layer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LayerSummaries {
    /// Geometric layer.
    pub geo: CostStats,
    /// Semantic layer.
    pub sem: SemanticStats,
    /// Geometry fused with semantics.
    pub fused: CostStats,
    /// Directional layer, where a side rule covers the cell.
    pub dir: CostStats,
    /// Velocity layer, where a speed rule covers the cell.
    pub vel: CostStats,
    /// Velocity-layer cells per speed class.
    pub vel_classes: SpeedCounts,
    /// Spatial costmap.
    pub spat: CostStats,
    /// Kinematic costmap, where a speed rule covers the cell.
    pub kin: CostStats,
    /// "Has a side rule" mask.
    pub dir_mask: MaskStats,
    /// "Has a speed rule" mask.
    pub vel_mask: MaskStats,
    /// Planning space (`None` when it was not computed).
    pub blocked: Option<MaskStats>,
}

/// Returns the summary of one tick; `params` are the program's parameters with the frame's overrides.
pub fn summary(layers: &Layers, frame: &Frame, program: &Program, params: &Params) -> Summary {
    let cell = robot_cell(layers.spat.spec(), &frame.robot);
    Summary {
        format: SUMMARY_FORMAT,
        version: SUMMARY_VERSION,
        mode: params.mode,
        experiment: params.mode == Mode::Paper,
        warnings: tick_warnings(layers, params.mode),
        grid: *layers.geo.spec(),
        robot: RobotSummary {
            pose: frame.robot,
            cell: cell.map(|(ix, iy)| [ix, iy]),
            spat: cell.and_then(|(ix, iy)| layers.spat.get(ix, iy)),
            blocked: cell.and_then(|(ix, iy)| layers.blocked.as_ref()?.get(ix, iy)),
        },
        speed_limit: speed_limit_at_robot(layers, frame, program, params),
        layers: layer_summaries(layers, params),
        objects: layers.objects.clone(),
        ignored: layers.ignored.clone(),
        stats: layers.stats,
        plan: None,
    }
}

/// Returns the robot's cell, or `None` outside the grid.
fn robot_cell(spec: &GridSpec, pose: &Pose) -> Option<(usize, usize)> {
    spec.cell_of(Point2::new(pose.x, pose.y))
}

/// Returns the speed limit at the robot, from [`runtime::velocity::speed_limit_at`]: its cell's
/// kinematic value where a speed rule covers it, else the robot-wide default, else the maximum speed.
pub fn speed_limit_at_robot(layers: &Layers, frame: &Frame, program: &Program, params: &Params) -> SpeedLimit {
    let point = Point2::new(frame.robot.x, frame.robot.y);
    let limit = velocity::speed_limit_at(layers, params, &program.robot, point);
    let (source, class, kin) = match limit.source {
        velocity::SpeedSource::Rule { value, .. } => (
            SpeedSource::ObjectRule,
            speed::class_of_cost(params, value),
            Some(value),
        ),
        velocity::SpeedSource::RobotDefault { speed } => (SpeedSource::RobotRule, Some(speed), None),
        velocity::SpeedSource::MaxSpeed => (SpeedSource::MaxSpeed, None, None),
    };
    SpeedLimit {
        mps: limit.mps,
        percent_of_max: round4(limit.mps / params.max_speed_mps * 100.0),
        source,
        class,
        kin,
    }
}

/// Returns the statistics of every layer.
fn layer_summaries(layers: &Layers, params: &Params) -> LayerSummaries {
    let cost = |l: LayerName| cost_stats(&layers_values(layers, l));
    LayerSummaries {
        geo: cost(LayerName::Geo),
        sem: semantic_stats(layers.sem.as_slice()),
        fused: cost(LayerName::Fused),
        dir: cost(LayerName::Dir),
        vel: cost(LayerName::Vel),
        vel_classes: speed_counts(&layers_values(layers, LayerName::Vel), params),
        spat: cost(LayerName::Spat),
        kin: cost(LayerName::Kin),
        dir_mask: mask_stats(&layers.dir_mask),
        vel_mask: mask_stats(&layers.vel_mask),
        blocked: layers.blocked.as_ref().map(mask_stats),
    }
}

/// Returns a layer's meaningful values: every cell, or the cells its rule mask covers.
fn layers_values(layers: &Layers, layer: LayerName) -> Vec<u8> {
    let bytes = layer.raw_bytes(layers).unwrap_or_default();
    match (layer.kind(), layer.rule_mask(layers)) {
        (LayerKind::Cost | LayerKind::Speed, Some(mask)) => bytes
            .iter()
            .zip(mask.as_slice())
            .filter(|(_, &m)| m)
            .map(|(&v, _)| v)
            .collect(),
        _ => bytes,
    }
}

/// Returns the statistics of a list of costs.
pub fn cost_stats(values: &[u8]) -> CostStats {
    let sum: u64 = values.iter().map(|&v| u64::from(v)).sum();
    let count = |f: fn(u8) -> bool| values.iter().filter(|&&v| f(v)).count();
    CostStats {
        cells: values.len(),
        min: values.iter().copied().min(),
        max: values.iter().copied().max(),
        mean: (!values.is_empty()).then(|| round4(sum as f64 / values.len() as f64)),
        value_255: count(|v| v == 255),
        value_100: count(|v| v == 100),
        below_100: count(|v| v < 100),
        between_100_255: count(|v| v > 100 && v < 255),
    }
}

/// Returns the cells per speed class.
fn speed_counts(values: &[u8], params: &Params) -> SpeedCounts {
    let mut counts = SpeedCounts {
        classes: vocab::SPEED_CLASSES.iter().map(|c| (c.speed, 0)).collect(),
        other: 0,
    };
    for &v in values {
        let class = speed::class_of_cost(params, v);
        match counts.classes.iter_mut().find(|(s, _)| Some(*s) == class) {
            Some((_, n)) => *n += 1,
            None => counts.other += 1,
        }
    }
    counts
}

/// Returns the cells per semantic value.
fn semantic_stats(values: &[u8]) -> SemanticStats {
    let count = |x: u8| values.iter().filter(|&&v| v == x).count();
    let known = count(0) + count(1) + count(2);
    SemanticStats {
        none: count(0),
        forced_free: count(1),
        forced_lethal: count(2),
        other: values.len() - known,
    }
}

/// Returns a mask's coverage.
fn mask_stats(mask: &Grid<bool>) -> MaskStats {
    let set = mask.as_slice().iter().filter(|&&b| b).count();
    let cells = mask.as_slice().len();
    let coverage = if cells == 0 {
        0.0
    } else {
        round4(set as f64 / cells as f64)
    };
    MaskStats { set, cells, coverage }
}

/// Returns a number rounded to four decimals.
fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

/// Writes `summary.json` (pretty-printed) into `dir` and returns its path.
pub fn write_summary(summary: &Summary, dir: &Path) -> Result<PathBuf, ExportError> {
    let mut text = serde_json::to_string_pretty(summary).map_err(|e| ExportError::Json(e.to_string()))?;
    text.push('\n');
    let path = dir.join("summary.json");
    write_file(&path, text.as_bytes())?;
    Ok(path)
}
