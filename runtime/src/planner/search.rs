//! A* over a padded copy of the planning grid.
//!
//! The grid is copied once per plan into one byte per cell, `C_spat` where the robot may
//! enter and [`IMPASSABLE`] where it may not (lethal, blocked by the planning space), with
//! a border of impassable cells all round, so a neighbour is always an index of the
//! buffer and the inner loop needs no bounds test. Keys are fixed-point `f = g + h` in a
//! [`RadixHeap`] that orders them by their high bits ([`queue_shift`]); `g` and the
//! entering direction of every reached cell live in flat arrays reused between plans.

use super::buckets::BucketQueue;
use super::cost::{Octile, Weights, IMPASSABLE};
use super::radix::RadixHeap;

/// The eight moves as `(dx, dy)`: the four straight ones first, then the diagonals.
pub const MOVES: [(i8, i8); 8] = [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, 1), (-1, -1), (1, -1)];

/// How much finer than the cheapest move the queue orders: the queue's resolution is
/// the largest power of two at most `1 / QUEUE_FRACTION` of the cheapest straight move.
pub const QUEUE_FRACTION: u64 = 4;

/// Returns the low bits of `f` the queue may ignore when the cheapest straight move
/// weighs `cheapest` (fixed point): `floor(log2(cheapest / QUEUE_FRACTION))`, 0 for a
/// move lighter than `QUEUE_FRACTION`.
///
/// Why: with free floor at 130 per metre and the cheapest cells at 50, the only uniform
/// admissible heuristic (50 per metre) is weak and A* settles most of the map; what it
/// costs per cell is then mostly the queue. Ordering by `f >> shift` lets cells whose
/// keys differ by less than a fraction of one move share a bucket, which removes most
/// of the radix heap's refills and keeps the bucket ring short; the rare cell expanded
/// out of order is expanded again (see [`Search::expand_until`]), so the path stays
/// optimal. On the planner benchmark's 800 x 800 map: 2.6 % more expansions, 102 ms down
/// to about 60 ms with the radix heap.
pub fn queue_shift(cheapest: u64) -> u32 {
    (cheapest / QUEUE_FRACTION).checked_ilog2().unwrap_or(0)
}

/// The most buckets a [`BucketQueue`] may have; a model whose keys span more (a tiny
/// neutral cost beside a large factor) is searched with the [`RadixHeap`].
pub const MAX_BUCKETS: u64 = 1 << 14;

/// Returns how many coarse keys the live entries of a search can span: a cell popped at
/// coarse key `k` has `f < (k + 1) << shift`, and a neighbour it pushes has at most one
/// move's weight more `g` and one diagonal step more `h`, so every live key lies below
/// `k + ((w_max + h.diagonal) >> shift) + 2`.
pub fn bucket_span(w: &Weights, h: Octile, shift: u32) -> u64 {
    let heaviest = w.diagonal[..usize::from(IMPASSABLE)].iter().copied().max().unwrap_or(0);
    ((heaviest + h.diagonal) >> shift) + 2
}

/// The monotone queue a search pops from.
trait Queue {
    fn push(&mut self, key: u64, item: (u32, u32));
    fn pop(&mut self) -> Option<(u64, (u32, u32))>;
}

impl Queue for RadixHeap<(u32, u32)> {
    #[inline]
    fn push(&mut self, key: u64, item: (u32, u32)) {
        RadixHeap::push(self, key, item);
    }
    #[inline]
    fn pop(&mut self) -> Option<(u64, (u32, u32))> {
        RadixHeap::pop(self)
    }
}

impl Queue for BucketQueue<(u32, u32)> {
    #[inline]
    fn push(&mut self, key: u64, item: (u32, u32)) {
        BucketQueue::push(self, key, item);
    }
    #[inline]
    fn pop(&mut self) -> Option<(u64, (u32, u32))> {
        BucketQueue::pop(self)
    }
}

/// An expanded cell: padded index and coordinates, and its cost from the start.
struct Cell {
    u: usize,
    x: usize,
    y: usize,
    g: u64,
}

/// The goal's padded coordinates and the heuristic towards it.
struct Aim {
    gx: usize,
    gy: usize,
    h: Octile,
}

/// Reusable buffers and the padded grid of one search.
#[derive(Debug, Clone, Default)]
pub struct Search {
    /// Padded width (grid width + 2).
    stride: usize,
    /// One byte per padded cell: cost, or `IMPASSABLE`.
    cells: Vec<u8>,
    /// Best known fixed-point cost from the start (`u64::MAX`: not reached).
    g: Vec<u64>,
    /// The move (index into `MOVES`) that reached each cell at its best known cost.
    from: Vec<u8>,
    /// Queued cells as padded `(x, y)`, so a pop needs no division.
    heap: RadixHeap<(u32, u32)>,
    /// The same queue as buckets, used when the span of live keys allows (see [`Search::run`]).
    buckets: Option<BucketQueue<(u32, u32)>>,
    /// Low bits of `f` the queue ignores (see [`Search::expand_until`]).
    shift: u32,
}

/// What a finished search found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Found {
    /// Cells of the path from start to goal, `(ix, iy)` of the unpadded grid.
    pub cells: Vec<(usize, usize)>,
    /// Fixed-point cost.
    pub cost: u64,
    /// Cells expanded.
    pub expansions: usize,
}

impl Search {
    /// Copies a grid into the padded buffer: `value(ix, iy)` gives each cell's byte.
    pub fn load(&mut self, width: usize, height: usize, value: impl Fn(usize) -> u8) {
        self.stride = width + 2;
        let len = self.stride * (height + 2);
        self.cells.clear();
        self.cells.resize(len, IMPASSABLE);
        for iy in 0..height {
            let row = (iy + 1) * self.stride + 1;
            for (ix, cell) in self.cells[row..row + width].iter_mut().enumerate() {
                *cell = value(iy * width + ix);
            }
        }
    }

    /// Adds inflation costs to the loaded grid (see [`super::inflation`]).
    pub fn inflate(&mut self, inflation: &super::inflation::InflationCost, resolution: f64, distance: &mut Vec<u16>) {
        inflation.apply(&mut self.cells, self.stride, resolution, distance);
    }

    /// Returns the byte of an unpadded cell (`IMPASSABLE` outside the loaded grid).
    pub fn cell(&self, ix: usize, iy: usize) -> u8 {
        let i = (iy + 1) * self.stride + ix + 1;
        match ix.checked_add(1) {
            Some(x) if x < self.stride.saturating_sub(1) => self.cells.get(i).copied().unwrap_or(IMPASSABLE),
            _ => IMPASSABLE,
        }
    }

    /// Returns the cheapest passable cost of the loaded grid, `None` when nothing is passable.
    pub fn cheapest(&self) -> Option<u8> {
        self.cells.iter().copied().filter(|&c| c != IMPASSABLE).min()
    }

    /// Runs A* from `start` to `goal` (unpadded cells, both passable); without a path,
    /// returns the number of cells expanded (every cell reachable from the start).
    ///
    /// The queue is a [`BucketQueue`] when the live keys span at most [`MAX_BUCKETS`]
    /// coarse values, else the [`RadixHeap`]; both order by `f >> shift`, so the search
    /// and its result are the same, only the queue's work differs (see [`bucket_span`]).
    pub fn run(&mut self, start: (usize, usize), goal: (usize, usize), w: &Weights, h: Octile) -> Result<Found, usize> {
        let len = self.cells.len();
        self.g.clear();
        self.g.resize(len, u64::MAX);
        self.from.clear();
        self.from.resize(len, 0);
        self.shift = queue_shift(h.straight);
        let s = self.index(start);
        let t = self.index(goal);
        self.g[s] = 0;
        let first = h.bound(start.0.abs_diff(goal.0), start.1.abs_diff(goal.1));
        let entry = (start.0 as u32 + 1, start.1 as u32 + 1);
        let span = bucket_span(w, h, self.shift);
        let expansions = if span <= MAX_BUCKETS {
            let mut queue = match self.buckets.take() {
                Some(q) if q.span() >= span => q,
                _ => BucketQueue::new(self.shift, span),
            };
            queue.reset(self.shift);
            queue.push(first, entry);
            let found = self.expand_until(&mut queue, t, w, h);
            self.buckets = Some(queue);
            found
        } else {
            let mut heap = std::mem::take(&mut self.heap);
            heap.clear();
            heap.set_shift(self.shift);
            heap.push(first, entry);
            let found = self.expand_until(&mut heap, t, w, h);
            self.heap = heap;
            found
        }?;
        Ok(Found {
            cells: self.walk_back(t),
            cost: self.g[t],
            expansions,
        })
    }

    /// Pops cells until no entry left can beat the goal's cost; returns the number of
    /// expansions, as an error when the queue runs dry without reaching the goal.
    ///
    /// The queue orders by `f >> shift` only, so a cell may be expanded before its cost
    /// is final; it is expanded again when a cheaper way reaches it (an entry whose key
    /// is not the cell's current `g + h` is stale and skipped). The search stops once
    /// the coarse key popped exceeds the goal's: every entry left then has
    /// `f > g(goal)`, and as `h` never overestimates, no cheaper path is left to find.
    /// With `shift = 0` this is textbook A*.
    fn expand_until(&mut self, queue: &mut impl Queue, goal: usize, w: &Weights, h: Octile) -> Result<usize, usize> {
        let stride = self.stride;
        let shift = self.shift;
        let (gx, gy) = (goal % stride, goal / stride);
        let mut expansions = 0;
        while let Some((f, (x, y))) = queue.pop() {
            let best = self.g[goal];
            if best != u64::MAX && f >> shift > best >> shift {
                break;
            }
            let (ux, uy) = (x as usize, y as usize);
            let u = uy * stride + ux;
            let gu = self.g[u];
            if f != gu + h.bound(ux.abs_diff(gx), uy.abs_diff(gy)) {
                continue;
            }
            expansions += 1;
            if u == goal {
                if shift == 0 {
                    break;
                }
                continue;
            }
            let at = Cell { u, x: ux, y: uy, g: gu };
            let aim = Aim { gx, gy, h };
            self.relax::<1, 0, 0>(queue, &at, w, &aim);
            self.relax::<0, 1, 1>(queue, &at, w, &aim);
            self.relax::<-1, 0, 2>(queue, &at, w, &aim);
            self.relax::<0, -1, 3>(queue, &at, w, &aim);
            self.relax::<1, 1, 4>(queue, &at, w, &aim);
            self.relax::<-1, 1, 5>(queue, &at, w, &aim);
            self.relax::<-1, -1, 6>(queue, &at, w, &aim);
            self.relax::<1, -1, 7>(queue, &at, w, &aim);
        }
        match self.g[goal] {
            u64::MAX => Err(expansions),
            _ => Ok(expansions),
        }
    }

    /// Tries the move `(DX, DY)` (index `K` of [`MOVES`]) out of an expanded cell: when it
    /// reaches a passable neighbour more cheaply than before (and, diagonally, passes no
    /// blocked corner), records it and queues the neighbour. One call per move, with the
    /// move as constants, so the eight tries compile to straight-line code.
    #[inline(always)]
    fn relax<const DX: isize, const DY: isize, const K: u8>(
        &mut self,
        queue: &mut impl Queue,
        at: &Cell,
        w: &Weights,
        aim: &Aim,
    ) {
        debug_assert_eq!(MOVES[usize::from(K)], (DX as i8, DY as i8), "move K is (DX, DY)");
        let diagonal = K >= 4;
        // Cells popped are inside the border, so every neighbour is in the buffer.
        let v = at.u.wrapping_add_signed(DX + DY * self.stride as isize);
        let c = self.cells[v];
        if c == IMPASSABLE {
            return;
        }
        let gv = at.g + w.of(c, diagonal);
        if gv >= self.g[v] || (diagonal && self.cuts_corner(at.u, DX as i8, DY as i8)) {
            return;
        }
        self.g[v] = gv;
        self.from[v] = K;
        let (vx, vy) = (at.x.wrapping_add_signed(DX), at.y.wrapping_add_signed(DY));
        // Padded coordinates are below the padded width and height, which `load` keeps
        // within `u32`.
        queue.push(
            gv + aim.h.bound(vx.abs_diff(aim.gx), vy.abs_diff(aim.gy)),
            (vx as u32, vy as u32),
        );
    }

    /// Returns whether a diagonal move `(dx, dy)` from `u` passes a blocked corner: the
    /// straight neighbour along its x step or the one along its y step is impassable.
    #[inline]
    fn cuts_corner(&self, u: usize, dx: i8, dy: i8) -> bool {
        let beside_x = u.wrapping_add_signed(isize::from(dx));
        let beside_y = u.wrapping_add_signed(isize::from(dy) * self.stride as isize);
        self.cells[beside_x] == IMPASSABLE || self.cells[beside_y] == IMPASSABLE
    }

    /// Returns the padded index of an unpadded cell.
    fn index(&self, (ix, iy): (usize, usize)) -> usize {
        (iy + 1) * self.stride + ix + 1
    }

    /// Follows the entering moves back from `goal` to the start.
    fn walk_back(&self, goal: usize) -> Vec<(usize, usize)> {
        let stride = self.stride as isize;
        let mut cells = Vec::new();
        let mut v = goal;
        loop {
            cells.push((v % self.stride - 1, v / self.stride - 1));
            if self.g[v] == 0 {
                break;
            }
            let (dx, dy) = MOVES[usize::from(self.from[v])];
            v = v.wrapping_add_signed(-(isize::from(dx) + isize::from(dy) * stride));
        }
        cells.reverse();
        cells
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::CostModel;

    fn span_of(neutral: f64, factor: f64) -> u64 {
        let w = Weights::new(&CostModel { neutral, factor });
        let h = Octile::new(&w, 0);
        bucket_span(&w, h, queue_shift(h.straight))
    }

    #[test]
    fn navfn_defaults_use_a_few_dozen_buckets_and_a_tiny_neutral_cost_the_radix_heap() {
        // Keys span (253 x sqrt 2 + 50 x sqrt 2) / (50 / 4 rounded down to 2^k) + 2 coarse values.
        assert_eq!(span_of(50.0, 0.8), 54);
        assert!(span_of(1.0, 3.0) <= MAX_BUCKETS);
        assert!(span_of(0.01, 3.0) > MAX_BUCKETS);
    }
}
