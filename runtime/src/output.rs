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
    /// Objects whose label names no class of the program (ignored and listed in
    /// [`Layers::ignored`]).
    pub objects_unknown_label: usize,
    /// Objects of a class no rule names that the tick ignored (paper mode, which grounds
    /// only the classes its rules name; listed in [`Layers::ignored`]).
    pub objects_without_rule: usize,
    /// Objects whose box covers no cell centre (no effect).
    pub objects_empty_box: usize,
}

/// How an object's traversability was decided at this tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TraversabilitySource {
    /// A rule stated it.
    Stated,
    /// Inferred from the mean geometric cost against `tau` (regions and soft obstacles;
    /// every object in the paper mode).
    Inferred,
    /// Its kind decided: solid obstacles and agents are never traversable in the default
    /// mode, whatever LiDAR saw and whether or not a rule names them.
    Kind,
    /// No rule names the object's class and its kind is a region or a soft obstacle: it has
    /// no effect (geometry stands).
    NoRule,
}

/// Why an object of the frame left no mark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum IgnoredReason {
    /// Its label names no class of the program.
    UnknownLabel,
    /// Its class has no rule, and the paper mode grounds only the classes its rules name.
    NoRulePaperMode,
}

/// One object of the frame the tick ignored.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IgnoredObject {
    /// Index of the object in the frame.
    pub index: usize,
    /// Label as given.
    pub label: String,
    /// Why it was ignored.
    pub reason: IgnoredReason,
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
    /// Whether a rule of the program names the class.
    pub rule: bool,
    /// Box as given, `[xmin, ymin, xmax, ymax]`.
    #[serde(rename = "box")]
    pub bbox: [f64; 4],
    /// Cells whose centre lies in the box.
    pub cells: usize,
    /// Mean geometric cost over those cells (`None` when it covers no cell).
    pub mean_geo: Option<f64>,
    /// Traversable or not at this tick.
    pub traversable: bool,
    /// Stated, inferred, decided by the kind, or no rule.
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
    /// Objects of the frame the tick ignored, with the reason.
    pub ignored: Vec<IgnoredObject>,
    /// What the tick dropped.
    pub stats: TickStats,
}

/// What a caller should know about a tick: it ran in the experiment mode, or it dropped
/// or ignored some of its input. Each item is one sentence, for a log or `summary.json`.
pub fn tick_warnings(layers: &Layers, mode: vocab::Mode) -> Vec<String> {
    let mut out = Vec::new();
    if mode == vocab::Mode::Paper {
        out.push(
            "paper mode (an experiment): solid obstacles and people are inferred traversable when \
             LiDAR sees them as free, and classes no rule names are ignored; do not drive a robot with it"
                .to_string(),
        );
    }
    for o in &layers.ignored {
        let why = match o.reason {
            IgnoredReason::UnknownLabel => "its label names no class of the program",
            IgnoredReason::NoRulePaperMode => {
                "no rule names its class, and the paper mode grounds only the classes its rules name"
            }
        };
        out.push(format!("object {} `{}` ignored: {why}", o.index, o.label));
    }
    let s = &layers.stats;
    if s.points_total == 0 && s.objects_total == 0 {
        out.push("the frame has no points and no objects: every cell is free".to_string());
    }
    let dropped = [
        (s.points_non_finite, "points with a NaN or infinite coordinate dropped"),
        (s.points_off_grid, "points outside the grid dropped"),
        (s.objects_empty_box, "objects whose box covers no cell had no effect"),
    ];
    for (n, what) in dropped {
        if n > 0 {
            out.push(format!("{n} {what}"));
        }
    }
    out
}
