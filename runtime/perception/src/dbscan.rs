//! DBSCAN over 3-D points with a grid hash of cell size `eps`.
//!
//! A point is a *core* point when at least `min_points` points (itself included) lie
//! within `eps` of it (distance `<= eps`). Core points within `eps` of each other share
//! a cluster; a non-core point within `eps` of a core point joins the first cluster that
//! reaches it (a *border* point); every other point is noise. This is the definition of
//! Ester et al. and of scikit-learn's and Open3D's `min_samples` / `min_points`.
//!
//! The spatial index is a grid hash (the grid DBSCAN of Gunawan, and Gan and Tao):
//! points are sorted by their cell `floor(p / s)` with side `s = eps / sqrt(3)`, so a
//! cell's points are contiguous and any two of them lie within `eps`. Two points within
//! `eps` lie in cells at most two apart on every axis, and for a fixed `(dx, dy)` the
//! cells `z - 2 ..= z + 2` are contiguous in the sorted order, so a cell's candidates
//! are 25 contiguous slices, found once per occupied cell by binary search. Then:
//! a cell of at least `min_points` points is all core without a distance computed, and
//! other points count their neighbours, stopping at `min_points`; neighbouring core
//! cells join (union-find) as soon as one pair of their core points is within `eps`;
//! a border point takes the cluster of the first core point it finds within `eps`.
//! Nothing is stored per pair, so memory is linear in the points; dense objects cost
//! little, since their cells are core outright and join on their first close pair.
//! A cell's coordinates (32 bits each) and the point's index are packed into one `u128`
//! for the sort, so a point more than `2^31` cells from the origin on an axis
//! (250,000 km at `eps = 0.2` m, 1,240 km at the smallest `eps`, 1 mm) is noise, as
//! non-finite points are.

/// The label of a noise point.
pub const NOISE: u32 = u32::MAX;

/// DBSCAN's parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DbscanParams {
    /// Neighbourhood radius, metres (default 0.2, the authors' real-robot value).
    pub eps: f64,
    /// Points within `eps` (the point included) that make a core point (default 20).
    pub min_points: usize,
}

impl Default for DbscanParams {
    fn default() -> Self {
        Self {
            eps: 0.2,
            min_points: 20,
        }
    }
}

impl DbscanParams {
    /// Checks that `eps` is a finite length of at least a millimetre and `min_points` at least 1.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.eps.is_finite() && self.eps >= 1e-3) {
            return Err(format!(
                "DBSCAN eps must be a length of at least 1e-3 m, found {}",
                self.eps
            ));
        }
        if self.min_points == 0 {
            return Err("DBSCAN min_points must be at least 1".into());
        }
        Ok(())
    }
}

/// A cell's coordinates packed into one number whose order is the lexicographic order
/// of `(x, y, z)`: each coordinate offset by 2^31 in 32 bits (the top 96 bits of a
/// `u128`, whose low 32 bits carry a point's index while sorting).
type Key = u128;

/// Cell coordinates are kept within `±LIMIT` (minus the reach), so packing is exact.
const LIMIT: i64 = 1 << 31;
const BITS: u32 = 32;

fn unpack(key: Key) -> [i64; 3] {
    let mask = (1u128 << BITS) - 1;
    let field = |shift: u32| ((key >> shift) & mask) as i64 - LIMIT;
    [field(3 * BITS), field(2 * BITS), field(BITS)]
}

/// The point index carried by a sorting key.
fn index_of(keyed: u128) -> u32 {
    (keyed & u128::from(u32::MAX)) as u32
}

/// The cell key of a sorting key.
fn cell_key(keyed: u128) -> Key {
    keyed & !u128::from(u32::MAX)
}

fn pack(x: i64, y: i64, z: i64) -> Key {
    let field = |v: i64| (v + LIMIT) as u128;
    (field(x) << (3 * BITS)) | (field(y) << (2 * BITS)) | (field(z) << BITS)
}

/// Offsets of the cells that can hold a point within `eps`: two cells apart at most.
const REACH: i64 = 2;
/// Slices per cell: one per `(dx, dy)` in `-REACH..=REACH`.
const SLICES: usize = ((2 * REACH + 1) * (2 * REACH + 1)) as usize;
/// The `(dx, dy)` of the slices, nearest first, so counts reach `min_points` early;
/// the first is the cell's own column.
const OFFSETS: [(i64, i64); SLICES] = [
    (0, 0),
    (-1, 0),
    (1, 0),
    (0, -1),
    (0, 1),
    (-1, -1),
    (-1, 1),
    (1, -1),
    (1, 1),
    (-2, 0),
    (2, 0),
    (0, -2),
    (0, 2),
    (-2, -1),
    (-2, 1),
    (2, -1),
    (2, 1),
    (-1, -2),
    (1, -2),
    (-1, 2),
    (1, 2),
    (-2, -2),
    (-2, 2),
    (2, -2),
    (2, 2),
];

/// One occupied cell: its key and its points' range in the sorted order.
#[derive(Debug, Clone, Copy)]
struct Cell {
    key: Key,
    at: [i64; 3],
    start: u32,
    end: u32,
}

/// Reusable DBSCAN state: buffers are kept between runs.
#[derive(Debug, Default, Clone)]
pub struct Dbscan {
    /// Cell key with the point's index in the low 32 bits.
    keyed: Vec<u128>,
    sorted: Vec<[f64; 3]>,
    cells: Vec<Cell>,
    cell_of: Vec<u32>,
    near: Vec<[(u32, u32); SLICES]>,
    core: Vec<bool>,
    /// Per cell, whether it holds a core point.
    core_cell: Vec<bool>,
    /// Union-find parents over cells.
    parent: Vec<u32>,
    /// Per cell root, its cluster number.
    cluster_of: Vec<u32>,
    sorted_labels: Vec<u32>,
    labels: Vec<u32>,
    clusters: u32,
}

impl Dbscan {
    /// Clusters `points` and returns the number of clusters; [`Dbscan::labels`] then
    /// gives one label per point, clusters numbered from 0, noise (and every non-finite
    /// point) [`NOISE`]. Invalid parameters make every point noise; check them with
    /// [`DbscanParams::validate`] first.
    pub fn run(&mut self, points: &[[f64; 3]], params: &DbscanParams) -> usize {
        self.labels.clear();
        self.labels.resize(points.len(), NOISE);
        self.clusters = 0;
        if params.validate().is_err() || points.len() >= NOISE as usize {
            return 0;
        }
        let eps2 = params.eps * params.eps;
        self.index(points, params.eps);
        self.find_cores(eps2, params.min_points);
        self.connect_cores(eps2);
        self.number_clusters();
        self.label_points(eps2);
        for (&keyed, &label) in self.keyed.iter().zip(&self.sorted_labels) {
            let original = index_of(keyed);
            if let Some(slot) = self.labels.get_mut(original as usize) {
                *slot = label;
            }
        }
        self.clusters as usize
    }

    /// The labels of the last run, one per point.
    pub fn labels(&self) -> &[u32] {
        &self.labels
    }

    /// The number of clusters the last run found.
    pub fn clusters(&self) -> usize {
        self.clusters as usize
    }

    /// Sorts the finite points by cell and finds every cell's neighbouring slices.
    fn index(&mut self, points: &[[f64; 3]], eps: f64) {
        // Cells of side eps / sqrt(3), a millionth smaller, so any two points of a cell
        // lie within eps of each other despite rounding in the division.
        let inv = 3f64.sqrt() / (eps * (1.0 - 1e-6));
        let reach = (LIMIT - REACH) as f64;
        let cell = |v: f64| {
            let c = v * inv;
            // `floor` without the library call: truncate, then step down below zero.
            (c > -reach && c < reach).then(|| {
                let t = c as i64;
                if (t as f64) > c {
                    t - 1
                } else {
                    t
                }
            })
        };
        self.keyed.clear();
        for (i, p) in points.iter().enumerate() {
            if let (Some(x), Some(y), Some(z)) = (cell(p[0]), cell(p[1]), cell(p[2])) {
                self.keyed.push(pack(x, y, z) | i as u128);
            }
        }
        self.keyed.sort_unstable();
        self.sorted.clear();
        self.sorted.extend(
            self.keyed
                .iter()
                .map(|&k| points.get(index_of(k) as usize).copied().unwrap_or_default()),
        );
        self.group_cells();
        neighbour_slices(&self.cells, &mut self.near);
    }

    /// Groups the sorted points into cells.
    fn group_cells(&mut self) {
        self.cells.clear();
        self.cell_of.clear();
        for (i, key) in self.keyed.iter().map(|&k| cell_key(k)).enumerate() {
            match self.cells.last_mut() {
                Some(cell) if cell.key == key => cell.end = i as u32 + 1,
                _ => self.cells.push(Cell {
                    key,
                    at: unpack(key),
                    start: i as u32,
                    end: i as u32 + 1,
                }),
            }
            self.cell_of.push(self.cells.len() as u32 - 1);
        }
    }

    /// Marks the core points: every point of a cell holding `min_points` points (they
    /// are all within eps of each other), else by counting, stopping at `min_points`.
    fn find_cores(&mut self, eps2: f64, min_points: usize) {
        self.core.clear();
        self.core.resize(self.sorted.len(), false);
        self.core_cell.clear();
        for (c, cell) in self.cells.iter().enumerate() {
            let (start, end) = (cell.start as usize, cell.end as usize);
            if end - start >= min_points {
                self.core[start..end].fill(true);
                self.core_cell.push(true);
                continue;
            }
            let mut any = false;
            for i in start..end {
                let p = self.sorted[i];
                // The own cell's points are all within eps; the other candidates are
                // counted until `min_points` is reached.
                let mut count = end - start;
                let own = |j: usize| (start..end).contains(&j);
                'slices: for &(a, b) in &self.near[c] {
                    for (j, q) in (a as usize..b as usize).zip(&self.sorted[a as usize..b as usize]) {
                        if !own(j) && dist2(&p, q) <= eps2 {
                            count += 1;
                            if count >= min_points {
                                break 'slices;
                            }
                        }
                    }
                }
                let core = count >= min_points;
                self.core[i] = core;
                any |= core;
            }
            self.core_cell.push(any);
        }
    }

    /// Joins neighbouring core cells that hold two core points within eps.
    fn connect_cores(&mut self, eps2: f64) {
        self.parent.clear();
        self.parent.extend(0..self.cells.len() as u32);
        for c in 0..self.cells.len() {
            if !self.core_cell[c] {
                continue;
            }
            for &(a, b) in &self.near[c] {
                let mut q = a as usize;
                while q < b as usize {
                    let other = self.cell_of[q] as usize;
                    let other_end = self.cells[other].end as usize;
                    let candidate = other > c && self.core_cell[other];
                    if candidate
                        && find(&mut self.parent, c) != find(&mut self.parent, other)
                        && self.cores_touch(c, other, eps2)
                    {
                        union(&mut self.parent, c, other);
                    }
                    q = other_end;
                }
            }
        }
    }

    /// Whether two cells hold a pair of core points within eps.
    fn cores_touch(&self, a: usize, b: usize, eps2: f64) -> bool {
        let range = |c: usize| self.cells[c].start as usize..self.cells[c].end as usize;
        range(a).filter(|&i| self.core[i]).any(|i| {
            let p = &self.sorted[i];
            range(b).any(|j| self.core[j] && dist2(p, &self.sorted[j]) <= eps2)
        })
    }

    /// Numbers the clusters in the order of their first core point.
    fn number_clusters(&mut self) {
        self.cluster_of.clear();
        self.cluster_of.resize(self.cells.len(), NOISE);
        for c in 0..self.cells.len() {
            if self.core_cell[c] {
                let root = find(&mut self.parent, c) as usize;
                if self.cluster_of[root] == NOISE {
                    self.cluster_of[root] = self.clusters;
                    self.clusters += 1;
                }
            }
        }
    }

    /// Labels core points with their cluster, border points with the cluster of the
    /// first core point within eps, and the rest noise.
    fn label_points(&mut self, eps2: f64) {
        self.sorted_labels.clear();
        self.sorted_labels.resize(self.sorted.len(), NOISE);
        for i in 0..self.sorted.len() {
            let c = self.cell_of[i] as usize;
            let label = if self.core[i] {
                Some(self.cluster_of_cell(c))
            } else {
                self.border_cluster(i, c, eps2)
            };
            self.sorted_labels[i] = label.unwrap_or(NOISE);
        }
    }

    fn cluster_of_cell(&mut self, c: usize) -> u32 {
        let root = find(&mut self.parent, c) as usize;
        self.cluster_of[root]
    }

    fn border_cluster(&mut self, i: usize, c: usize, eps2: f64) -> Option<u32> {
        if self.core_cell[c] {
            return Some(self.cluster_of_cell(c));
        }
        let p = self.sorted[i];
        let near = self.near[c];
        let found = near.iter().find_map(|&(a, b)| {
            (a as usize..b as usize).find(|&j| self.core[j] && dist2(&p, &self.sorted[j]) <= eps2)
        })?;
        let cell = self.cell_of[found] as usize;
        Some(self.cluster_of_cell(cell))
    }
}

fn find(parent: &mut [u32], mut i: usize) -> u32 {
    while parent[i] as usize != i {
        let up = parent[i] as usize;
        parent[i] = parent[up];
        i = up;
    }
    i as u32
}

fn union(parent: &mut [u32], a: usize, b: usize) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    let (low, high) = (ra.min(rb), ra.max(rb));
    parent[high as usize] = low;
}

/// For every cell, the slices of sorted points in the cells around it: for each
/// `(dx, dy)` within [`REACH`], the cells `z - REACH ..= z + REACH` (contiguous in the
/// sorted order); empty slices are `(0, 0)`. Shifting keys by a fixed offset keeps their
/// order, so as the cells are walked in order each offset's bounds only move forward:
/// one sweep, no search.
fn neighbour_slices(cells: &[Cell], near: &mut Vec<[(u32, u32); SLICES]>) {
    near.clear();
    let mut lo = [0usize; SLICES];
    let mut hi = [0usize; SLICES];
    for cell in cells {
        let [x, y, z] = cell.at;
        let mut out = [(0, 0); SLICES];
        for (slot, &(dx, dy)) in OFFSETS.iter().enumerate() {
            let first = pack(x + dx, y + dy, z - REACH);
            let last = pack(x + dx, y + dy, z + REACH);
            while cells.get(lo[slot]).is_some_and(|c| c.key < first) {
                lo[slot] += 1;
            }
            hi[slot] = hi[slot].max(lo[slot]);
            while cells.get(hi[slot]).is_some_and(|c| c.key <= last) {
                hi[slot] += 1;
            }
            if let (Some(a), Some(b)) = (cells.get(lo[slot]), hi[slot].checked_sub(1).and_then(|h| cells.get(h))) {
                if lo[slot] < hi[slot] {
                    out[slot] = (a.start, b.end);
                }
            }
        }
        near.push(out);
    }
}

fn dist2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    dx * dx + dy * dy + dz * dz
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_blobs_and_an_outlier() {
        let mut points = Vec::new();
        for i in 0..30 {
            let t = f64::from(i) * 0.01;
            points.push([t, 0.0, 0.0]);
            points.push([5.0 + t, 0.0, 0.0]);
        }
        points.push([2.5, 0.0, 0.0]);
        points.push([f64::NAN, 0.0, 0.0]);
        let mut db = Dbscan::default();
        assert_eq!(db.run(&points, &DbscanParams::default()), 2);
        let labels = db.labels();
        assert!(labels[..60].iter().step_by(2).all(|&l| l == labels[0]));
        assert!(labels[1..60].iter().step_by(2).all(|&l| l == labels[1]));
        assert_ne!(labels[0], labels[1]);
        assert_eq!(labels[60], NOISE);
        assert_eq!(labels[61], NOISE);
    }

    #[test]
    fn points_beyond_the_grid_are_noise() {
        let mut points = vec![[1e300, 0.0, 0.0]; 5];
        points.extend([[0.0, -1e300, 0.0]; 5]);
        points.extend([[0.0, 0.0, 0.0]; 5]);
        let mut db = Dbscan::default();
        let params = DbscanParams {
            eps: 0.2,
            min_points: 3,
        };
        assert_eq!(db.run(&points, &params), 1);
        assert!(db.labels()[..10].iter().all(|&l| l == NOISE));
        assert!(db.labels()[10..].iter().all(|&l| l == 0));
    }

    #[test]
    fn invalid_parameters_label_everything_noise() {
        let points = vec![[0.0; 3]; 5];
        let mut db = Dbscan::default();
        let bad = DbscanParams {
            eps: 0.0,
            min_points: 1,
        };
        assert!(bad.validate().is_err());
        assert_eq!(db.run(&points, &bad), 0);
        assert!(db.labels().iter().all(|&l| l == NOISE));
        let ok = DbscanParams {
            eps: 0.1,
            min_points: 1,
        };
        assert_eq!(db.run(&points, &ok), 1);
        assert!(db.labels().iter().all(|&l| l == 0));
    }
}
