//! What one tick produces: every layer as a typed grid, plus per-object reports and counters.

use crate::grid::Grid;
use serde::Serialize;

/// Counters of input the tick dropped or could not use, so a caller can see it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct TickStats {
    /// Points given.
    pub points_total: usize,
    /// Points with a NaN or infinite coordinate (dropped).
    pub points_non_finite: usize,
    /// Finite points outside the grid (dropped).
    pub points_off_grid: usize,
    /// Points outside `z_min < z < h_max` (not obstacles).
    pub points_out_of_height: usize,
    /// Points marked as obstacles.
    pub points_obstacle: usize,
    /// Objects given.
    pub objects_total: usize,
    /// Objects whose label the program does not know (ignored).
    pub objects_unknown_label: usize,
    /// Objects whose box covers no cell centre (no effect).
    pub objects_empty_box: usize,
}

/// How an object's traversability was decided at this tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TraversabilitySource {
    /// A rule stated it.
    Stated,
    /// Inferred from the mean geometric cost against `tau`.
    Inferred,
}

/// One grounded object matched to a program class.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectReport {
    /// Index of the object in the frame.
    pub index: usize,
    /// Label as given.
    pub label: String,
    /// Program class it resolved to.
    pub class: String,
    /// Box as given, `[xmin, ymin, xmax, ymax]`.
    #[serde(rename = "box")]
    pub bbox: [f64; 4],
    /// Cells whose centre lies in the box.
    pub cells: usize,
    /// Mean geometric cost over those cells (`None` when it covers no cell).
    pub mean_geo: Option<f64>,
    /// Traversable or not at this tick.
    pub traversable: bool,
    /// Stated or inferred.
    pub source: TraversabilitySource,
}

/// Every layer of one tick. Buffers are owned by the runtime and reused between ticks.
#[derive(Debug, Clone, PartialEq)]
pub struct Layers {
    /// Geometric layer: 255 obstacle, 100 free.
    pub geo: Grid<u8>,
    /// Semantic layer: 0 none, 1 forced free, 2 forced lethal.
    pub sem: Grid<u8>,
    /// Geometry fused with semantics (`I` in the paper).
    pub fused: Grid<u8>,
    /// Directional layer (meaningful where `dir_mask` is set).
    pub dir: Grid<u8>,
    /// Whether a directional rule covers the cell.
    pub dir_mask: Grid<bool>,
    /// Velocity layer (meaningful where `vel_mask` is set).
    pub vel: Grid<u8>,
    /// Whether a speed rule covers the cell.
    pub vel_mask: Grid<bool>,
    /// Spatial behavioural costmap for the planner.
    pub spat: Grid<u8>,
    /// Kinematic behavioural costmap for the velocity limiter.
    pub kin: Grid<u8>,
    /// Planning space: cells within the robot radius of a lethal spatial cell. It is the
    /// planner's configuration, not one of the paper's layers, so a tick leaves it `None`
    /// and [`crate::Runtime::plan`] computes it from the tick's spatial costmap on demand.
    pub blocked: Option<Grid<bool>>,
    /// Objects matched to the program at this tick.
    pub objects: Vec<ObjectReport>,
    /// What the tick dropped.
    pub stats: TickStats,
}
