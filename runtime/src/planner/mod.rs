//! The global planner: A* over the planning space and the spatial behavioural costmap.
//!
//! - **Graph**: the cells of the spatial costmap, 8-connected. A cell may be entered when
//!   its `C_spat` is below 255 and the planning space (`Layers::blocked`, the cells within
//!   the robot radius of a lethal cell) does not block it. A diagonal move is allowed only
//!   when both straight neighbours it passes are enterable (no corner cutting).
//! - **Cost** ([`cost`]): a move costs its length in metres x (`neutral_cost` +
//!   `cost_factor` x `C_spat` of the cell entered), Nav2 NavFn's model, defaults 50 and 0.8.
//! - **Search**: A* with the octile heuristic at the cheapest passable cost present in the
//!   map (admissible and consistent), fixed-point integer costs and a monotone queue
//!   ordering by the keys' high bits, with re-expansion so the path stays optimal
//!   ([`search::queue_shift`]): a ring of buckets ([`buckets`]) for the usual models, a
//!   radix heap ([`radix`]) when the keys span too many buckets; ties of equal coarse key are expanded last in,
//!   first out and a cell keeps the first parent that reached it at its best cost, so
//!   equal inputs give equal paths.
//! - **Goal**: a goal off a rolling window is projected onto the window (the nearest cell
//!   of the grid, which lies on its edge); off a fixed map it is refused.
//!
//! The [`Planner`] keeps its buffers between plans, so replanning on a grid of the same
//! size allocates only the returned path.

pub mod buckets;
pub mod cost;
pub mod escape;
pub mod inflation;
pub mod radix;
pub mod search;
pub mod smooth;

pub use cost::CostModel;
pub use escape::Escape;
pub use inflation::InflationCost;

use crate::grid::{Grid, GridSpec};
use crate::output::Layers;
use crate::program::Params;
use cost::{Octile, Weights, IMPASSABLE};
use nalgebra::Point2;
use search::Search;
use serde::Serialize;
use std::fmt;

/// What to do with a goal outside the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum OffMapGoal {
    /// Refuse it ([`PlanError::GoalOffMap`]): the grid is a fixed map.
    #[default]
    Refuse,
    /// Plan to the grid cell nearest the goal, on the edge of a rolling window.
    Project,
}

/// One planning request, in the grid frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRequest {
    /// Where the robot is.
    pub start: Point2<f64>,
    /// Where it should go.
    pub goal: Point2<f64>,
    /// What to do with a goal outside the grid.
    pub off_map_goal: OffMapGoal,
}

/// A planned path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlannedPath {
    /// The grid it was planned on.
    pub grid: GridSpec,
    /// The goal as requested.
    pub requested_goal: [f64; 2],
    /// Whether the goal lay outside the grid and was projected onto its edge.
    pub goal_projected: bool,
    /// Cells from start to goal, `[ix, iy]`.
    pub cells: Vec<[usize; 2]>,
    /// Cell centres from start to goal, metres in the grid frame.
    pub points: Vec<[f64; 2]>,
    /// The model's cost: the sum over moves of length x (neutral + factor x `C_spat`).
    pub cost: f64,
    /// The fixed-point cost the search minimised (units of resolution / 1000).
    pub cost_fixed: u64,
    /// Length in metres.
    pub length_m: f64,
    /// Cells the search expanded.
    pub expansions: usize,
    /// The cost model used.
    pub neutral_cost: f64,
    /// The cost model used.
    pub cost_factor: f64,
    /// The inflation radius the costs were raised within, metres (0: none; see
    /// [`inflation`]).
    pub inflation_m: f64,
}

impl PlannedPath {
    /// Returns the path's points as `Point2`.
    pub fn polyline(&self) -> Vec<Point2<f64>> {
        self.points.iter().map(|&[x, y]| Point2::new(x, y)).collect()
    }

    /// This path followed by `rest`, which starts where this one ends (an escape from a
    /// blocked start, then the plan from the free cell): cells and points joined without
    /// repeating the shared one, costs, lengths and expansions added, the goal `rest`'s.
    pub fn then(mut self, rest: PlannedPath) -> PlannedPath {
        let shared = usize::from(self.cells.last() == rest.cells.first());
        self.cells.extend(rest.cells.into_iter().skip(shared));
        self.points.extend(rest.points.into_iter().skip(shared));
        self.cost += rest.cost;
        self.cost_fixed += rest.cost_fixed;
        self.length_m += rest.length_m;
        self.expansions += rest.expansions;
        self.requested_goal = rest.requested_goal;
        self.goal_projected = rest.goal_projected;
        self
    }
}

/// Which end of a request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum End {
    /// The start.
    Start,
    /// The goal.
    Goal,
}

impl fmt::Display for End {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Start => "start",
            Self::Goal => "goal",
        })
    }
}

/// Why no path was planned.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanError {
    /// A coordinate of the start or goal is NaN or infinite.
    NonFinite {
        /// Which end.
        end: End,
        /// The point as given.
        point: [f64; 2],
    },
    /// The start lies outside the grid.
    StartOffMap {
        /// The point as given.
        point: [f64; 2],
        /// The grid.
        grid: GridSpec,
    },
    /// The goal lies outside a fixed map.
    GoalOffMap {
        /// The point as given.
        point: [f64; 2],
        /// The grid.
        grid: GridSpec,
    },
    /// The start cell is lethal or within the robot radius of a lethal cell.
    StartBlocked {
        /// Its cell.
        cell: [usize; 2],
    },
    /// The goal cell (after projection) is lethal or within the robot radius of one.
    GoalBlocked {
        /// Its cell.
        cell: [usize; 2],
        /// Whether the goal was projected onto the grid's edge.
        projected: bool,
    },
    /// Start and goal are passable but no sequence of moves joins them.
    NoConnection {
        /// Cells the search expanded before it ran out.
        expansions: usize,
    },
    /// The grid has no cell.
    EmptyGrid,
    /// The planning space's grid differs from the spatial costmap's.
    GridMismatch {
        /// The spatial costmap's grid.
        spat: GridSpec,
        /// The planning space's grid.
        blocked: GridSpec,
    },
    /// The layers hold no planning space: call `Runtime::plan` first.
    NoPlanningSpace,
    /// The cost model is out of range.
    BadModel(String),
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { end, point } => {
                write!(f, "the {end} ({}, {}) is not a finite point", point[0], point[1])
            }
            Self::StartOffMap { point, grid } => {
                write!(
                    f,
                    "the start ({}, {}) lies outside the grid {}",
                    point[0],
                    point[1],
                    extent(grid)
                )
            }
            Self::GoalOffMap { point, grid } => write!(
                f,
                "the goal ({}, {}) lies outside the fixed map {}; plan on a rolling window to project it onto the edge",
                point[0],
                point[1],
                extent(grid)
            ),
            Self::StartBlocked { cell } => write!(
                f,
                "the start cell [{}, {}] is lethal or within the robot radius of a lethal cell",
                cell[0], cell[1]
            ),
            Self::GoalBlocked { cell, projected } => write!(
                f,
                "the goal cell [{}, {}]{} is lethal or within the robot radius of a lethal cell",
                cell[0],
                cell[1],
                if *projected {
                    " (the goal projected onto the window's edge)"
                } else {
                    ""
                }
            ),
            Self::NoConnection { expansions } => write!(
                f,
                "no path joins the start and the goal ({expansions} cells reachable from the start)"
            ),
            Self::EmptyGrid => write!(f, "the grid has no cell"),
            Self::GridMismatch { spat, blocked } => write!(
                f,
                "the planning space is {} x {} cells but the spatial costmap is {} x {}",
                blocked.width, blocked.height, spat.width, spat.height
            ),
            Self::NoPlanningSpace => write!(
                f,
                "the layers hold no planning space; call `Runtime::plan` before planning"
            ),
            Self::BadModel(m) => write!(f, "invalid cost model: {m}"),
        }
    }
}

impl std::error::Error for PlanError {}

/// Returns a grid's extent for messages: `[x0, x1] x [y0, y1] m`.
fn extent(grid: &GridSpec) -> String {
    let [x0, y0] = grid.origin;
    let (x1, y1) = (
        x0 + grid.width as f64 * grid.resolution,
        y0 + grid.height as f64 * grid.resolution,
    );
    format!("[{x0}, {x1}] x [{y0}, {y1}] m")
}

/// The planner, with buffers reused between plans.
#[derive(Debug, Clone, Default)]
pub struct Planner {
    search: Search,
    inflation: InflationCost,
    distance: Vec<u16>,
    /// The grids the search holds, to skip copying and inflating them again when the
    /// next request is on the same ones (a replan to another goal on the same tick).
    loaded: Option<(GridSpec, Vec<u8>, Vec<bool>)>,
}

impl Planner {
    /// Creates a planner (no inflation costs).
    pub fn new() -> Self {
        Self::default()
    }

    /// Creates a planner that prices cells near impassable ones ([`inflation`]).
    pub fn with_inflation(inflation: InflationCost) -> Result<Self, String> {
        inflation.check()?;
        Ok(Self {
            inflation,
            ..Self::default()
        })
    }

    /// Copies the grids into the search and adds the inflation costs, unless the search
    /// already holds these very grids.
    fn load(&mut self, spat: &Grid<u8>, blocked: &Grid<bool>) {
        let spec = *spat.spec();
        let (costs, walls) = (spat.as_slice(), blocked.as_slice());
        let same = |(s, c, w): &(GridSpec, Vec<u8>, Vec<bool>)| *s == spec && c == costs && w == walls;
        if self.loaded.as_ref().is_some_and(same) {
            return;
        }
        self.search
            .load(spec.width, spec.height, |i| match (costs.get(i), walls.get(i)) {
                (Some(&c), Some(false)) => c,
                _ => IMPASSABLE,
            });
        self.search
            .inflate(&self.inflation, spec.resolution, &mut self.distance);
        let (mut c, mut w) = self.loaded.take().map(|(_, c, w)| (c, w)).unwrap_or_default();
        c.clear();
        c.extend_from_slice(costs);
        w.clear();
        w.extend_from_slice(walls);
        self.loaded = Some((spec, c, w));
    }

    /// The inflation costs this planner adds.
    pub fn inflation(&self) -> InflationCost {
        self.inflation
    }

    /// Plans on a tick's layers with the tick's parameters (`Runtime::params()`); the
    /// planning space must have been computed (`Runtime::plan`).
    pub fn plan_layers(
        &mut self,
        layers: &Layers,
        params: &Params,
        request: &PlanRequest,
    ) -> Result<PlannedPath, PlanError> {
        let blocked = layers.blocked.as_ref().ok_or(PlanError::NoPlanningSpace)?;
        self.plan(&layers.spat, blocked, CostModel::from_params(params), request)
    }

    /// Plans on a spatial costmap and a planning space of the same grid.
    pub fn plan(
        &mut self,
        spat: &Grid<u8>,
        blocked: &Grid<bool>,
        model: CostModel,
        request: &PlanRequest,
    ) -> Result<PlannedPath, PlanError> {
        model.check().map_err(PlanError::BadModel)?;
        let spec = grid_of(spat, blocked)?;
        let Ends { start, goal, projected } = endpoints(&spec, request)?;
        self.load(spat, blocked);
        if self.search.cell(start.0, start.1) == IMPASSABLE {
            return Err(PlanError::StartBlocked {
                cell: [start.0, start.1],
            });
        }
        if self.search.cell(goal.0, goal.1) == IMPASSABLE {
            return Err(PlanError::GoalBlocked {
                cell: [goal.0, goal.1],
                projected,
            });
        }
        let weights = Weights::new(&model);
        // The start is passable, so the grid has a cheapest passable cost.
        let heuristic = Octile::new(&weights, self.search.cheapest().unwrap_or(0));
        let found = self
            .search
            .run(start, goal, &weights, heuristic)
            .map_err(|expansions| PlanError::NoConnection { expansions })?;
        let search = &self.search;
        let cost_of = |x: usize, y: usize| Some(search.cell(x, y)).filter(|&c| c != IMPASSABLE);
        let goal = Goal {
            requested: [request.goal.x, request.goal.y],
            projected,
        };
        Ok(assemble(&spec, cost_of, &model, found, goal, self.inflation.radius_m))
    }
}

/// A request's start and goal cells.
struct Ends {
    start: (usize, usize),
    goal: (usize, usize),
    projected: bool,
}

/// Returns the grid a spatial costmap and a planning space share, or why they do not.
fn grid_of(spat: &Grid<u8>, blocked: &Grid<bool>) -> Result<GridSpec, PlanError> {
    let spec = *spat.spec();
    if spec.is_empty() {
        return Err(PlanError::EmptyGrid);
    }
    if blocked.spec() != &spec {
        return Err(PlanError::GridMismatch {
            spat: spec,
            blocked: *blocked.spec(),
        });
    }
    Ok(spec)
}

/// Returns the cell of a start point, or why it has none (not finite, off the grid).
fn start_cell(spec: &GridSpec, start: Point2<f64>) -> Result<(usize, usize), PlanError> {
    if !(start.x.is_finite() && start.y.is_finite()) {
        return Err(PlanError::NonFinite {
            end: End::Start,
            point: [start.x, start.y],
        });
    }
    spec.cell_of(start).ok_or(PlanError::StartOffMap {
        point: [start.x, start.y],
        grid: *spec,
    })
}

/// Checks and resolves a request's start and goal cells.
fn endpoints(spec: &GridSpec, request: &PlanRequest) -> Result<Ends, PlanError> {
    for (end, p) in [(End::Start, request.start), (End::Goal, request.goal)] {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Err(PlanError::NonFinite { end, point: [p.x, p.y] });
        }
    }
    let start = start_cell(spec, request.start)?;
    match (spec.cell_of(request.goal), request.off_map_goal) {
        (Some(goal), _) => Ok(Ends {
            start,
            goal,
            projected: false,
        }),
        (None, OffMapGoal::Project) => Ok(Ends {
            start,
            goal: nearest_cell(spec, request.goal),
            projected: true,
        }),
        (None, OffMapGoal::Refuse) => Err(PlanError::GoalOffMap {
            point: [request.goal.x, request.goal.y],
            grid: *spec,
        }),
    }
}

/// Returns the cell nearest a finite point: each coordinate clamped to the grid, so a
/// point outside lands on the edge cell closest to it (a corner cell when it lies beyond
/// a corner).
pub fn nearest_cell(spec: &GridSpec, p: Point2<f64>) -> (usize, usize) {
    let clamp = |v: f64, origin: f64, cells: usize| {
        let i = ((v - origin) / spec.resolution).floor();
        i.clamp(0.0, cells.saturating_sub(1) as f64) as usize
    };
    (
        clamp(p.x, spec.origin[0], spec.width),
        clamp(p.y, spec.origin[1], spec.height),
    )
}

/// Where a path ends, as requested and as planned.
struct Goal {
    /// The goal as requested.
    requested: [f64; 2],
    /// Whether it lay off the grid and was projected onto its edge.
    projected: bool,
}

/// Builds the path's points, length and exact cost (`cost_of` gives the cost of a
/// passable cell as the search saw it).
fn assemble(
    spec: &GridSpec,
    cost_of: impl Fn(usize, usize) -> Option<u8>,
    model: &CostModel,
    found: search::Found,
    goal: Goal,
    inflation_m: f64,
) -> PlannedPath {
    let points: Vec<[f64; 2]> = found
        .cells
        .iter()
        .filter_map(|&(ix, iy)| spec.cell_center(ix, iy).map(|p| [p.x, p.y]))
        .collect();
    let (mut length_m, mut cost) = (0.0, 0.0);
    for pair in found.cells.windows(2) {
        if let [a, b] = pair {
            let len = move_length(spec, *a, *b);
            length_m += len;
            cost += cost_of(b.0, b.1).and_then(|c| model.move_cost(c, len)).unwrap_or(0.0);
        }
    }
    PlannedPath {
        grid: *spec,
        requested_goal: goal.requested,
        goal_projected: goal.projected,
        cells: found.cells.iter().map(|&(x, y)| [x, y]).collect(),
        points,
        cost,
        cost_fixed: found.cost,
        length_m,
        expansions: found.expansions,
        neutral_cost: model.neutral,
        cost_factor: model.factor,
        inflation_m,
    }
}

/// Returns the length of a move between neighbouring cells, metres.
pub fn move_length(spec: &GridSpec, a: (usize, usize), b: (usize, usize)) -> f64 {
    let diagonal = a.0 != b.0 && a.1 != b.1;
    spec.resolution * if diagonal { std::f64::consts::SQRT_2 } else { 1.0 }
}
