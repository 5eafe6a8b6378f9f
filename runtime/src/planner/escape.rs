//! Leaving a blocked start: the shortest way from a start the planner refuses to the
//! nearest cell it accepts.
//!
//! A robot finds itself on a blocked cell when a rule or an obstacle appears under or
//! beside it (a region seen late, a person stepping close) or when it was put there.
//! The planner refuses such a start ([`super::PlanError::StartBlocked`]), as Nav2's
//! planners do; leaving is a recovery the caller asks for. [`Planner::escape`] runs a
//! Dijkstra search from the start over every cell of the grid, weighted by move length,
//! a cell within the robot radius of a lethal one at 1 per cell length and a lethal
//! cell at [`LETHAL_WEIGHT`] (so the way out crosses a lethal cell only where no other
//! way is shorter by that factor: out of a forbidden region, never through a wall
//! beside the robot), and stops at the first free cell, or gives up past `max_m`.

use super::cost::IMPASSABLE;
use super::search::Found;
use super::search::MOVES;
use super::{assemble, grid_of, start_cell, CostModel, Goal, PlanError, PlannedPath, Planner};
use crate::grid::Grid;
use crate::output::Layers;
use crate::program::Params;
use nalgebra::Point2;
use serde::Serialize;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

/// How much dearer a lethal cell is to cross than a blocked one, per metre.
pub const LETHAL_WEIGHT: f64 = 10.0;

/// The default longest way out, metres (a little more than the SCOUT 2.0's length).
pub const DEFAULT_MAX_ESCAPE_M: f64 = 1.5;

/// A way from a blocked start to the nearest free cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Escape {
    /// Cells from the start to the free cell, `[ix, iy]`.
    pub cells: Vec<[usize; 2]>,
    /// Their centres, metres in the grid frame.
    pub points: Vec<[f64; 2]>,
    /// Length in metres.
    pub length_m: f64,
    /// Lethal cells crossed on the way (the start's included).
    pub lethal_cells: usize,
}

impl Planner {
    /// The shortest way out of a blocked start (see the module's documentation), or
    /// `StartBlocked` when no free cell lies within `max_m` (or the start is free:
    /// then there is nothing to leave and the way is the start alone).
    pub fn escape(&mut self, layers: &Layers, start: Point2<f64>, max_m: f64) -> Result<Escape, PlanError> {
        let blocked = layers.blocked.as_ref().ok_or(PlanError::NoPlanningSpace)?;
        escape(&layers.spat, blocked, start, max_m)
    }

    /// The way out of a blocked start as a path to follow (its goal is the free cell;
    /// its cost is the model's over the moves into passable cells, expansions 0).
    pub fn escape_path(
        &mut self,
        layers: &Layers,
        params: &Params,
        start: Point2<f64>,
        max_m: f64,
    ) -> Result<PlannedPath, PlanError> {
        let way = self.escape(layers, start, max_m)?;
        let spat = &layers.spat;
        let cost_of = |x: usize, y: usize| spat.get(x, y).filter(|&c| c != IMPASSABLE);
        let goal = Goal {
            requested: way.points.last().copied().unwrap_or([start.x, start.y]),
            projected: false,
        };
        let found = Found {
            cells: way.cells.iter().map(|&[x, y]| (x, y)).collect(),
            cost: 0,
            expansions: 0,
        };
        let model = CostModel::from_params(params);
        Ok(assemble(
            spat.spec(),
            cost_of,
            &model,
            found,
            goal,
            self.inflation().radius_m,
        ))
    }
}

/// What one cell is to the escape search.
#[derive(Clone, Copy, PartialEq)]
enum Cell {
    Free,
    Blocked,
    Lethal,
}

/// See [`Planner::escape`].
pub fn escape(spat: &Grid<u8>, blocked: &Grid<bool>, start: Point2<f64>, max_m: f64) -> Result<Escape, PlanError> {
    let spec = grid_of(spat, blocked)?;
    let (sx, sy) = start_cell(&spec, start)?;
    let kind = |x: usize, y: usize| match (spat.get(x, y), blocked.get(x, y)) {
        (Some(IMPASSABLE), _) | (None, _) | (_, None) => Cell::Lethal,
        (Some(_), Some(true)) => Cell::Blocked,
        (Some(_), Some(false)) => Cell::Free,
    };
    let (w, h) = (spec.width, spec.height);
    // In cell lengths; the search stays within `max_m`, a few hundred cells.
    let limit = max_m.max(0.0) / spec.resolution;
    // Per reached cell: the weighted cost, the length of its way and its parent.
    let mut reached: HashMap<(usize, usize), Reached> = HashMap::new();
    let mut heap = BinaryHeap::new();
    reached.insert((sx, sy), Reached::default());
    heap.push(Reverse((Key(0.0), sx, sy)));
    while let Some(Reverse((Key(d), x, y))) = heap.pop() {
        let Some(&here) = reached.get(&(x, y)).filter(|r| d <= r.cost) else {
            continue;
        };
        if kind(x, y) == Cell::Free {
            return Ok(walk(&spec, &reached, (x, y), &kind));
        }
        for (k, &(dx, dy)) in MOVES.iter().enumerate() {
            let (nx, ny) = (
                x.wrapping_add_signed(isize::from(dx)),
                y.wrapping_add_signed(isize::from(dy)),
            );
            if nx >= w || ny >= h {
                continue;
            }
            let step = if k >= 4 { std::f64::consts::SQRT_2 } else { 1.0 };
            let weight = match kind(nx, ny) {
                Cell::Lethal => LETHAL_WEIGHT,
                Cell::Blocked | Cell::Free => 1.0,
            };
            let next = Reached {
                cost: d + step * weight,
                length: here.length + step,
                parent: Some((x, y)),
            };
            let better = reached.get(&(nx, ny)).is_none_or(|r| next.cost < r.cost);
            if next.length > limit || !better {
                continue;
            }
            reached.insert((nx, ny), next);
            heap.push(Reverse((Key(next.cost), nx, ny)));
        }
    }
    Err(PlanError::StartBlocked { cell: [sx, sy] })
}

/// How the escape search reached a cell.
#[derive(Debug, Clone, Copy, Default)]
struct Reached {
    /// Weighted cost from the start, in cell lengths.
    cost: f64,
    /// Length of the way from the start, in cell lengths.
    length: f64,
    /// The cell it came from (`None` for the start).
    parent: Option<(usize, usize)>,
}

/// The way from the start to `end`, along the parents.
fn walk(
    spec: &crate::grid::GridSpec,
    reached: &HashMap<(usize, usize), Reached>,
    end: (usize, usize),
    kind: &impl Fn(usize, usize) -> Cell,
) -> Escape {
    let mut cells = vec![end];
    while let Some(p) = cells.last().and_then(|c| reached.get(c)).and_then(|r| r.parent) {
        cells.push(p);
    }
    cells.reverse();
    let length_m = reached.get(&end).map_or(0.0, |r| r.length) * spec.resolution;
    let lethal_cells = cells.iter().filter(|&&(x, y)| kind(x, y) == Cell::Lethal).count();
    Escape {
        points: cells
            .iter()
            .filter_map(|&(x, y)| spec.cell_center(x, y).map(|p| [p.x, p.y]))
            .collect(),
        cells: cells.iter().map(|&(x, y)| [x, y]).collect(),
        length_m,
        lethal_cells,
    }
}

/// A total order on the search's finite costs.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Key(f64);

impl Eq for Key {}

impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Key {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
