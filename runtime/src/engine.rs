//! The runtime: a layer program executed against frames, tick after tick, into reused buffers.
//!
//! Parameters of a tick are the program's, overridden by the frame's `params` (perception
//! parameters only), then by the runtime configuration's `params` (the operator's flags win).
//! Both sets of overrides were checked against the parameter table when they were made.
//! Every check of a frame happens before any layer is written, so a failed tick leaves
//! the previous tick's layers untouched.

use crate::cells::{covered_cells, CellRect};
use crate::curve::{Curve, CurveKey};
use crate::directional::{self, Lateral, Target};
use crate::frame::{Frame, FrameObject, ParamOverrides, Pose, RollingWindow};
use crate::geometric;
use crate::grid::{Grid, GridSpec};
use crate::labels::LabelIndex;
use crate::output::{IgnoredObject, IgnoredReason, Layers, ObjectReport, TickStats, TraversabilitySource};
use crate::painted::Painted;
use crate::planning::Inflation;
use crate::program::{Mode, Params, Program, ProgramError, Side};
use crate::semantic;
use crate::velocity::{self, SpeedLimit};
use crate::window;
use nalgebra::Point2;
use std::fmt;

/// How a runtime is set up beyond its program.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RuntimeConfig {
    /// Overrides program and frame parameters for this run (`--set`, `--mode`).
    pub params: ParamOverrides,
    /// Runs the `paper` mode when the program or the overrides ask for it. The paper's
    /// equations to the letter are an experiment (a baseline): they infer a person
    /// traversable when LiDAR misses them, so a robot must opt in to run them.
    pub allow_paper_mode: bool,
    /// When set, every frame that asks for a rolling window (or gives no grid) gets this one.
    pub rolling_window: Option<RollingWindow>,
    /// The largest grid a frame may ask for, in cells (`None`: [`window::MAX_CELLS`]).
    pub max_cells: Option<usize>,
}

impl RuntimeConfig {
    /// Returns the largest grid a frame may ask for, in cells.
    pub fn max_cells(&self) -> usize {
        self.max_cells.unwrap_or(window::MAX_CELLS)
    }
}

/// Why a runtime cannot be built.
#[derive(Debug, Clone, PartialEq)]
pub enum RuntimeError {
    /// The program breaks an invariant.
    Program(ProgramError),
    /// The configuration's overrides or window are invalid.
    Config(String),
}

impl fmt::Display for RuntimeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Program(e) => write!(f, "{e}"),
            Self::Config(m) => write!(f, "invalid runtime configuration: {m}"),
        }
    }
}

impl std::error::Error for RuntimeError {}

/// Why a frame cannot be processed.
#[derive(Debug, Clone, PartialEq)]
pub enum TickError {
    /// An object's box has a NaN or infinite coordinate.
    NonFiniteBox {
        /// Index of the object in the frame.
        index: usize,
        /// Its label.
        label: String,
        /// The box as given.
        bbox: [f64; 4],
    },
    /// An object's box has `xmin > xmax` or `ymin > ymax`.
    InvertedBox {
        /// Index of the object in the frame.
        index: usize,
        /// Its label.
        label: String,
        /// The box as given.
        bbox: [f64; 4],
    },
    /// The robot pose has a NaN or infinite component.
    Pose(Pose),
    /// The grid (fixed or rolling) is unusable.
    Grid(String),
    /// The frame's parameter overrides break an invariant.
    Params(String),
}

impl fmt::Display for TickError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteBox { index, label, bbox } => write!(
                f,
                "object {index} (`{label}`): box {bbox:?} has a NaN or infinite coordinate"
            ),
            Self::InvertedBox { index, label, bbox: [xmin, ymin, xmax, ymax] } => write!(
                f,
                "object {index} (`{label}`): box [{xmin}, {ymin}, {xmax}, {ymax}] is inverted; expected [xmin, ymin, xmax, ymax] with xmin <= xmax and ymin <= ymax"
            ),
            Self::Pose(p) => write!(f, "robot pose (x {}, y {}, yaw {}) is not finite", p.x, p.y, p.yaw),
            Self::Grid(m) => write!(f, "unusable grid: {m}"),
            Self::Params(m) => write!(f, "invalid parameter override: {m}"),
        }
    }
}

impl std::error::Error for TickError {}

/// A matched object of the current tick.
#[derive(Debug, Clone, Copy)]
struct Matched {
    rule: usize,
    bbox: [f64; 4],
    rect: Option<CellRect>,
    traversable: bool,
}

/// Executes a layer program tick after tick.
#[derive(Debug, Clone)]
pub struct Runtime {
    program: Program,
    config: RuntimeConfig,
    params: Params,
    pose: Pose,
    labels: LabelIndex,
    curves: Vec<Curve>,
    binning: geometric::Binning,
    inflation: Inflation,
    /// The planning space's buffer while the layers hold none.
    planning: Grid<bool>,
    matched: Vec<Matched>,
    columns: Vec<f64>,
    painted: Painted,
    layers: Layers,
    ticked: bool,
}

impl Runtime {
    /// Validates the program and configuration and prepares the runtime.
    pub fn new(program: Program, config: RuntimeConfig) -> Result<Runtime, RuntimeError> {
        program.validate().map_err(RuntimeError::Program)?;
        let program = program.with_people_floor();
        let params = effective_params(&program.params, &ParamOverrides::default(), &config);
        params.validate().map_err(|e| RuntimeError::Config(e.to_string()))?;
        if params.mode == Mode::Paper && !config.allow_paper_mode {
            return Err(RuntimeError::Config(
                "mode `paper` is an experiment mode: the paper's equations to the letter infer a person \
                 traversable when LiDAR misses them; set `RuntimeConfig::allow_paper_mode` to run it"
                    .to_string(),
            ));
        }
        if let Some(w) = &config.rolling_window {
            window::rolling_spec(w, &Pose::default(), config.max_cells()).map_err(RuntimeError::Config)?;
        }
        let mut runtime = Runtime {
            labels: LabelIndex::new(&program),
            program,
            config,
            params,
            pose: Pose::default(),
            curves: Vec::new(),
            binning: geometric::Binning::default(),
            inflation: Inflation::default(),
            planning: Grid::filled(empty_spec(), false),
            matched: Vec::new(),
            columns: Vec::new(),
            painted: Painted::default(),
            layers: empty_layers(),
            ticked: false,
        };
        runtime.prepare_curves();
        Ok(runtime)
    }

    /// Returns the program.
    pub fn program(&self) -> &Program {
        &self.program
    }

    /// Returns the configuration.
    pub fn config(&self) -> &RuntimeConfig {
        &self.config
    }

    /// Returns the parameters of the last tick (before any tick: program and configuration).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Returns the robot pose of the last tick.
    pub fn pose(&self) -> &Pose {
        &self.pose
    }

    /// Returns the layers of the last successful tick, or `None` before the first.
    pub fn layers(&self) -> Option<&Layers> {
        self.ticked.then_some(&self.layers)
    }

    /// Computes the planning space of the last successful tick (once per tick) and returns
    /// the layers with it, or `None` before the first tick.
    ///
    /// A cell is blocked when its centre lies within the robot radius (plus 1e-9 m) of the
    /// centre of a lethal (255) spatial cell, as Nav2's inflation layer marks it.
    pub fn plan(&mut self) -> Option<&Layers> {
        if !self.ticked {
            return None;
        }
        if self.layers.blocked.is_none() {
            let spec = *self.layers.spat.spec();
            let (radius, r) = (self.params.robot_radius_m, spec.resolution);
            let mut planning = std::mem::replace(&mut self.planning, Grid::filled(empty_spec(), false));
            planning.respec(spec, false);
            let spat = self.layers.spat.as_slice();
            self.inflation
                .inflate(spat, spec.width, radius, r, planning.as_mut_slice());
            self.layers.blocked = Some(planning);
        }
        Some(&self.layers)
    }

    /// Returns the speed limit at the robot's position in the last tick, or `None` before the first.
    pub fn speed_limit_at_robot(&self) -> Option<SpeedLimit> {
        let layers = self.layers()?;
        let robot = Point2::new(self.pose.x, self.pose.y);
        Some(velocity::speed_limit_at(
            layers,
            &self.params,
            &self.program.robot,
            robot,
        ))
    }

    /// Builds every layer of one frame into the runtime's buffers and returns them.
    pub fn tick(&mut self, frame: &Frame) -> Result<&Layers, TickError> {
        let params = effective_params(&self.program.params, &frame.params, &self.config);
        params.validate().map_err(|e| TickError::Params(e.to_string()))?;
        let spec = check_frame(frame, &self.config)?;
        self.params = params;
        self.pose = frame.robot;
        self.reset(spec);
        self.geometric(frame);
        self.semantic(frame);
        self.directional(frame.robot.yaw);
        self.velocity();
        self.fuse();
        self.ticked = true;
        Ok(&self.layers)
    }

    /// Tabulates the gradient of every side rule with the current parameters.
    fn prepare_curves(&mut self) {
        let ops = self.program.objects.iter().filter_map(|o| o.directional.as_ref());
        let keys: Vec<CurveKey> = ops.map(|op| curve_key(op.side, &self.params)).collect();
        for key in keys {
            curve_for(&mut self.curves, key);
        }
    }

    fn reset(&mut self, spec: GridSpec) {
        let l = &mut self.layers;
        l.geo.reset(spec, geometric::FREE);
        self.painted.clear(l, spec);
        l.fused.respec(spec, 0);
        l.spat.respec(spec, 0);
        l.kin.respec(spec, 0);
        if let Some(planning) = l.blocked.take() {
            self.planning = planning;
        }
        l.stats = TickStats::default();
    }

    fn geometric(&mut self, frame: &Frame) {
        let l = &mut self.layers;
        let spec = *l.geo.spec();
        let band = (self.params.z_min_m, self.params.h_max_m);
        self.binning
            .mark(l.geo.as_mut_slice(), &spec, &frame.points, band, &mut l.stats);
    }

    /// Matches objects, decides their traversability and writes the semantic layer and `I`.
    ///
    /// An object whose class no rule names still counts in the default mode when its kind
    /// is a solid obstacle or an agent (its box is lethal, with no directional or velocity
    /// cost); the paper mode ignores it. A label that names no class is ignored. Both are
    /// listed in `Layers::ignored`.
    fn semantic(&mut self, frame: &Frame) {
        self.matched.clear();
        let l = &mut self.layers;
        let spec = *l.geo.spec();
        let (mut reported, mut ignored) = (0, 0);
        for (index, object) in frame.objects.iter().enumerate() {
            let Some(class) = self.labels.class_of(&object.label) else {
                l.stats.objects_unknown_label += 1;
                write_ignored(
                    &mut l.ignored,
                    &mut ignored,
                    index,
                    &object.label,
                    IgnoredReason::UnknownLabel,
                );
                continue;
            };
            let rule_index = self.labels.rule(class);
            if rule_index.is_none() && self.params.mode == Mode::Paper {
                l.stats.objects_without_rule += 1;
                write_ignored(
                    &mut l.ignored,
                    &mut ignored,
                    index,
                    &object.label,
                    IgnoredReason::NoRulePaperMode,
                );
                continue;
            }
            // The label index was built from this program: its class and rule indices are in range.
            let entry = &self.program.vocabulary.classes[class];
            let rule = rule_index.map(|r| &self.program.objects[r]);
            let rect = covered_cells(&spec, object.bbox);
            l.stats.objects_empty_box += usize::from(rect.is_none());
            let mean = rect.map(|r| semantic::mean_geo(l.geo.as_slice(), spec.width, r));
            let (traversable, source) = match rule {
                Some(rule) => {
                    semantic::traversability(&rule.semantic, entry.kind, mean, self.params.tau, self.params.mode)
                }
                None if entry.kind.is_solid() => (false, TraversabilitySource::Kind),
                None => (true, TraversabilitySource::NoRule),
            };
            if let Some(r) = rect {
                let value = semantic::semantic_value(rule, traversable, self.params.mode);
                semantic::paint_max(l.sem.as_mut_slice(), spec.width, r, value);
                self.painted.semantic(r);
            }
            let facts = ReportFacts {
                index,
                class: &entry.name,
                rule: rule.is_some(),
                rect,
                mean,
                traversable,
                source,
            };
            write_report(&mut l.objects, reported, object, &facts);
            reported += 1;
            if let Some(rule) = rule_index {
                self.matched.push(Matched {
                    rule,
                    bbox: object.bbox,
                    rect,
                    traversable,
                });
            }
        }
        l.objects.truncate(reported);
        l.ignored.truncate(ignored);
        l.stats.objects_total = frame.objects.len();
        semantic::fuse(l.geo.as_slice(), l.sem.as_slice(), l.fused.as_mut_slice());
    }

    /// Writes the gradient of every matched object with a side rule.
    fn directional(&mut self, yaw: f64) {
        let l = &mut self.layers;
        let spec = *l.dir.spec();
        // Room for the widest box there can be, so no tick of this grid allocates here.
        self.columns.reserve(spec.width.saturating_sub(self.columns.len()));
        let mut target = Target {
            dir: l.dir.as_mut_slice(),
            mask: l.dir_mask.as_mut_slice(),
            spec: &spec,
            columns: &mut self.columns,
        };
        for m in &self.matched {
            // `m.rule` came from the label index of this program.
            let Some(op) = &self.program.objects[m.rule].directional else {
                continue;
            };
            // A non-traversable box (stated, inferred or by kind) gets the gradient around it.
            let bbox = if !m.traversable {
                directional::enlarged(m.bbox, self.params.margin_m)
            } else {
                m.bbox
            };
            let Some(rect) = covered_cells(&spec, bbox) else {
                continue;
            };
            let key = curve_key(op.side, &self.params);
            let curve = curve_for(&mut self.curves, key);
            let lateral = Lateral::of_box(bbox, yaw);
            directional::paint(&mut target, rect, &lateral, curve, self.params.c_min, self.params.c_max);
            self.painted.directional(rect);
        }
    }

    /// Writes the speed of every matched object with a speed rule.
    fn velocity(&mut self) {
        let l = &mut self.layers;
        let width = l.vel.spec().width;
        for m in &self.matched {
            // `m.rule` came from the label index of this program.
            let Some(op) = &self.program.objects[m.rule].velocity else {
                continue;
            };
            let Some(rect) = m.rect else { continue };
            let cost = velocity::speed_cost(op.speed, &self.params);
            velocity::paint(l.vel.as_mut_slice(), l.vel_mask.as_mut_slice(), width, rect, cost);
            self.painted.velocity(rect);
        }
    }

    /// Builds the spatial and kinematic costmaps.
    fn fuse(&mut self) {
        let l = &mut self.layers;
        let (fused, dir, mask) = (l.fused.as_slice(), l.dir.as_slice(), l.dir_mask.as_slice());
        spatial(fused, dir, mask, self.params.mode, l.spat.as_mut_slice());
        l.kin.as_mut_slice().copy_from_slice(l.vel.as_slice());
    }
}

/// Returns the program's parameters with the frame's, then the configuration's overrides.
fn effective_params(base: &Params, frame: &ParamOverrides, config: &RuntimeConfig) -> Params {
    config.params.apply(&frame.apply(base))
}

/// Checks pose, grid and boxes of a frame and returns its grid.
fn check_frame(frame: &Frame, config: &RuntimeConfig) -> Result<GridSpec, TickError> {
    let pose = frame.robot;
    if !(pose.x.is_finite() && pose.y.is_finite() && pose.yaw.is_finite()) {
        return Err(TickError::Pose(pose));
    }
    let window = config.rolling_window.as_ref();
    let spec = window::grid_for(&frame.grid, &pose, window, config.max_cells()).map_err(TickError::Grid)?;
    for (index, object) in frame.objects.iter().enumerate() {
        check_box(index, object)?;
    }
    Ok(spec)
}

fn check_box(index: usize, object: &FrameObject) -> Result<(), TickError> {
    let [xmin, ymin, xmax, ymax] = object.bbox;
    let bbox = object.bbox;
    if !object.bbox.iter().all(|v| v.is_finite()) {
        return Err(TickError::NonFiniteBox {
            index,
            label: object.label.clone(),
            bbox,
        });
    }
    if xmin > xmax || ymin > ymax {
        return Err(TickError::InvertedBox {
            index,
            label: object.label.clone(),
            bbox,
        });
    }
    Ok(())
}

/// Returns the curve key of a side with the tick's parameters.
fn curve_key(side: Side, params: &Params) -> CurveKey {
    CurveKey {
        side,
        mode: params.mode,
        alpha: params.alpha,
        c_min: params.c_min,
        c_max: params.c_max,
    }
}

/// Curves kept at most; frames that vary `alpha` every tick must not grow the cache forever.
const MAX_CURVES: usize = 32;

/// Returns a key's curve, tabulating it the first time.
fn curve_for(curves: &mut Vec<Curve>, key: CurveKey) -> &Curve {
    let index = match curves.iter().position(|c| *c.key() == key) {
        Some(i) => i,
        None => {
            if curves.len() >= MAX_CURVES {
                curves.clear();
            }
            curves.push(Curve::new(key));
            curves.len() - 1
        }
    };
    &curves[index]
}

/// `C_spat`: 255 where `I` is; else `C_dir` inside a directional box (paper: where `C_dir > 0`); else `I`.
fn spatial(fused: &[u8], dir: &[u8], mask: &[bool], mode: Mode, spat: &mut [u8]) {
    let cells = spat.iter_mut().zip(fused).zip(dir).zip(mask);
    let select = |i: u8, d: u8, take_dir: bool| {
        let take = u8::from(take_dir & (i != 255)).wrapping_neg();
        (d & take) | (i & !take)
    };
    match mode {
        Mode::Default => cells.for_each(|(((s, i), d), m)| *s = select(*i, *d, *m)),
        Mode::Paper => cells.for_each(|(((s, i), d), _)| *s = select(*i, *d, *d > 0)),
    }
}

/// What a report says beyond the object itself.
struct ReportFacts<'a> {
    index: usize,
    class: &'a str,
    rule: bool,
    rect: Option<CellRect>,
    mean: Option<f64>,
    traversable: bool,
    source: TraversabilitySource,
}

/// Writes report `k`, reusing the strings of an earlier tick's report when there is one.
fn write_report(reports: &mut Vec<ObjectReport>, k: usize, object: &FrameObject, facts: &ReportFacts<'_>) {
    let cells = facts.rect.map_or(0, |r| r.len());
    match reports.get_mut(k) {
        Some(r) => {
            r.label.clear();
            r.label.push_str(&object.label);
            r.class.clear();
            r.class.push_str(facts.class);
            r.index = facts.index;
            r.rule = facts.rule;
            r.bbox = object.bbox;
            r.cells = cells;
            r.mean_geo = facts.mean;
            r.traversable = facts.traversable;
            r.source = facts.source;
        }
        None => reports.push(ObjectReport {
            index: facts.index,
            label: object.label.clone(),
            class: facts.class.to_string(),
            rule: facts.rule,
            bbox: object.bbox,
            cells,
            mean_geo: facts.mean,
            traversable: facts.traversable,
            source: facts.source,
        }),
    }
}

/// Writes ignored object `*k` (reusing an earlier tick's string) and counts it.
fn write_ignored(list: &mut Vec<IgnoredObject>, k: &mut usize, index: usize, label: &str, reason: IgnoredReason) {
    match list.get_mut(*k) {
        Some(slot) => {
            slot.index = index;
            slot.label.clear();
            slot.label.push_str(label);
            slot.reason = reason;
        }
        None => list.push(IgnoredObject {
            index,
            label: label.to_string(),
            reason,
        }),
    }
    *k += 1;
}

/// A grid of no cells.
fn empty_spec() -> GridSpec {
    GridSpec {
        resolution: 0.05,
        width: 0,
        height: 0,
        origin: [0.0, 0.0],
    }
}

fn empty_layers() -> Layers {
    let spec = empty_spec();
    Layers {
        geo: Grid::filled(spec, geometric::FREE),
        sem: Grid::filled(spec, 0),
        fused: Grid::filled(spec, 0),
        dir: Grid::filled(spec, 0),
        dir_mask: Grid::filled(spec, false),
        vel: Grid::filled(spec, 0),
        vel_mask: Grid::filled(spec, false),
        spat: Grid::filled(spec, 0),
        kin: Grid::filled(spec, 0),
        blocked: None,
        objects: Vec::new(),
        ignored: Vec::new(),
        stats: TickStats::default(),
    }
}
