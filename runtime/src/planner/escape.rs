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

use super::search::MOVES;
use super::{move_length, CostModel, PlanError, PlannedPath, Planner};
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
        let spec = *layers.spat.spec();
        let model = CostModel::from_params(params);
        let cost = way
            .cells
            .windows(2)
            .filter_map(|pair| {
                let (a, b) = ((pair[0][0], pair[0][1]), (pair[1][0], pair[1][1]));
                let c = layers.spat.get(b.0, b.1)?;
                model.move_cost(c, move_length(&spec, a, b))
            })
            .sum();
        Ok(PlannedPath {
            grid: spec,
            requested_goal: way.points.last().copied().unwrap_or([start.x, start.y]),
            goal_projected: false,
            cells: way.cells,
            points: way.points,
            cost,
            cost_fixed: 0,
            length_m: way.length_m,
            expansions: 0,
            neutral_cost: model.neutral,
            cost_factor: model.factor,
            inflation_m: self.inflation().radius_m,
        })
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
    if !(start.x.is_finite() && start.y.is_finite()) {
        return Err(PlanError::NonFinite {
            end: super::End::Start,
            point: [start.x, start.y],
        });
    }
    let (sx, sy) = spec.cell_of(start).ok_or(PlanError::StartOffMap {
        point: [start.x, start.y],
        grid: spec,
    })?;
    let kind = |x: usize, y: usize| match (spat.get(x, y), blocked.get(x, y)) {
        (Some(255), _) | (None, _) | (_, None) => Cell::Lethal,
        (Some(_), Some(true)) => Cell::Blocked,
        (Some(_), Some(false)) => Cell::Free,
    };
    let refused = PlanError::StartBlocked { cell: [sx, sy] };
    let (w, h) = (spec.width, spec.height);
    // Costs in cell lengths; the search stays within `max_m`, a few hundred cells.
    let limit = max_m.max(0.0) / spec.resolution;
    let mut dist = HashMap::new();
    let mut parent = HashMap::new();
    let mut heap = BinaryHeap::new();
    dist.insert((sx, sy), 0.0_f64);
    heap.push(Reverse((Key(0.0), sx, sy)));
    while let Some(Reverse((Key(d), x, y))) = heap.pop() {
        if dist.get(&(x, y)).is_some_and(|&best| d > best) {
            continue;
        }
        if kind(x, y) == Cell::Free {
            return Ok(walk(&spec, &parent, (x, y), &kind));
        }
        for (k, &(dx, dy)) in MOVES.iter().enumerate() {
            let (nx, ny) = (
                x.wrapping_add_signed(isize::from(dx)),
                y.wrapping_add_signed(isize::from(dy)),
            );
            if nx >= w || ny >= h {
                continue;
            }
            let length = if k >= 4 { std::f64::consts::SQRT_2 } else { 1.0 };
            let weight = match kind(nx, ny) {
                Cell::Lethal => LETHAL_WEIGHT,
                Cell::Blocked | Cell::Free => 1.0,
            };
            let nd = d + length * weight;
            if nd > limit * LETHAL_WEIGHT || dist.get(&(nx, ny)).is_some_and(|&best| nd >= best) {
                continue;
            }
            if path_length(&parent, (x, y)) + length > limit {
                continue;
            }
            dist.insert((nx, ny), nd);
            parent.insert((nx, ny), (x, y));
            heap.push(Reverse((Key(nd), nx, ny)));
        }
    }
    Err(refused)
}

/// Moves from the start to a cell, in cell lengths, along the parents.
fn path_length(parent: &HashMap<(usize, usize), (usize, usize)>, mut c: (usize, usize)) -> f64 {
    let mut length = 0.0;
    while let Some(&p) = parent.get(&c) {
        length += if p.0 != c.0 && p.1 != c.1 {
            std::f64::consts::SQRT_2
        } else {
            1.0
        };
        c = p;
    }
    length
}

/// The way from the start to `end`, along the parents.
fn walk(
    spec: &crate::grid::GridSpec,
    parent: &HashMap<(usize, usize), (usize, usize)>,
    end: (usize, usize),
    kind: &impl Fn(usize, usize) -> Cell,
) -> Escape {
    let mut cells = vec![end];
    let mut c = end;
    while let Some(&p) = parent.get(&c) {
        cells.push(p);
        c = p;
    }
    cells.reverse();
    let length_m = path_length(parent, end) * spec.resolution;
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
