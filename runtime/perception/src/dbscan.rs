//! DBSCAN over 3-D points with a grid hash of cell size `eps`.
//!
//! A point is a *core* point when at least `min_points` points (itself included) lie
//! within `eps` of it (distance `<= eps`). Core points within `eps` of each other share
//! a cluster; a non-core point within `eps` of a core point joins the first cluster that
//! reaches it (a *border* point); every other point is noise. This is the definition of
//! Ester et al. and of scikit-learn's and Open3D's `min_samples` / `min_points`.
//!
//! Points are sorted by their cell `floor(p / eps)`, so each cell's points are
//! contiguous. Two points within `eps` lie in cells at most one apart on every axis, and
//! for a fixed `(dx, dy)` the three cells `z - 1 ..= z + 1` are contiguous in the sorted
//! order, so a point's candidates are nine contiguous slices, found once per occupied
//! cell by binary search. Counting stops at `min_points`; nothing is stored per pair,
//! so memory is linear in the points. Cost: `O(n log n)` plus the candidate pairs.

/// The label of a noise point.
pub const NOISE: u32 = u32::MAX;

/// DBSCAN's parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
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
    /// Checks that `eps` is finite and positive and `min_points` at least 1.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.eps.is_finite() && self.eps > 0.0) {
            return Err(format!("DBSCAN eps must be a positive length, found {}", self.eps));
        }
        if self.min_points == 0 {
            return Err("DBSCAN min_points must be at least 1".into());
        }
        Ok(())
    }
}

type Key = (i64, i64, i64);

/// One occupied cell: its key and its points' range in the sorted order.
#[derive(Debug, Clone, Copy)]
struct Cell {
    key: Key,
    start: u32,
    end: u32,
}

/// Reusable DBSCAN state: buffers are kept between runs.
#[derive(Debug, Default, Clone)]
pub struct Dbscan {
    keyed: Vec<(Key, u32)>,
    sorted: Vec<[f64; 3]>,
    cells: Vec<Cell>,
    cell_of: Vec<u32>,
    near: Vec<[(u32, u32); 9]>,
    core: Vec<bool>,
    sorted_labels: Vec<u32>,
    labels: Vec<u32>,
    stack: Vec<u32>,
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
        self.index(points, params.eps);
        self.find_cores(params);
        self.expand(params.eps * params.eps);
        for (&(_, original), &label) in self.keyed.iter().zip(&self.sorted_labels) {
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
        // A cell a millionth wider than eps keeps two points within eps at most one cell
        // apart on every axis despite rounding in the division.
        let inv = 1.0 / (eps * (1.0 + 1e-6));
        let key = |p: &[f64; 3]| -> Key {
            let k = |v: f64| (v * inv).floor() as i64;
            (k(p[0]), k(p[1]), k(p[2]))
        };
        self.keyed.clear();
        let finite = points
            .iter()
            .enumerate()
            .filter(|(_, p)| p.iter().all(|v| v.is_finite()));
        self.keyed.extend(finite.map(|(i, p)| (key(p), i as u32)));
        self.keyed.sort_unstable();
        self.sorted.clear();
        self.sorted.extend(
            self.keyed
                .iter()
                .map(|&(_, i)| points.get(i as usize).copied().unwrap_or_default()),
        );
        self.group_cells();
        self.near.clear();
        for cell in &self.cells {
            self.near.push(neighbour_slices(&self.cells, cell.key));
        }
    }

    /// Groups the sorted points into cells.
    fn group_cells(&mut self) {
        self.cells.clear();
        self.cell_of.clear();
        for (i, &(key, _)) in self.keyed.iter().enumerate() {
            match self.cells.last_mut() {
                Some(cell) if cell.key == key => cell.end = i as u32 + 1,
                _ => self.cells.push(Cell {
                    key,
                    start: i as u32,
                    end: i as u32 + 1,
                }),
            }
            self.cell_of.push(self.cells.len() as u32 - 1);
        }
    }

    /// Marks the core points, stopping each count at `min_points`.
    fn find_cores(&mut self, params: &DbscanParams) {
        let eps2 = params.eps * params.eps;
        self.core.clear();
        for (p, &cell) in self.sorted.iter().zip(&self.cell_of) {
            let mut count = 0;
            'slices: for &(a, b) in &self.near[cell as usize] {
                for q in &self.sorted[a as usize..b as usize] {
                    if dist2(p, q) <= eps2 {
                        count += 1;
                        if count >= params.min_points {
                            break 'slices;
                        }
                    }
                }
            }
            self.core.push(count >= params.min_points);
        }
    }

    /// Grows a cluster from every unlabelled core point.
    fn expand(&mut self, eps2: f64) {
        self.sorted_labels.clear();
        self.sorted_labels.resize(self.sorted.len(), NOISE);
        for seed in 0..self.sorted.len() {
            if !self.core[seed] || self.sorted_labels[seed] != NOISE {
                continue;
            }
            let cluster = self.clusters;
            self.clusters += 1;
            self.sorted_labels[seed] = cluster;
            self.stack.push(seed as u32);
            while let Some(p) = self.stack.pop() {
                let p = p as usize;
                let here = self.sorted[p];
                for &(a, b) in &self.near[self.cell_of[p] as usize] {
                    for q in a as usize..b as usize {
                        if self.sorted_labels[q] == NOISE && dist2(&here, &self.sorted[q]) <= eps2 {
                            self.sorted_labels[q] = cluster;
                            if self.core[q] {
                                self.stack.push(q as u32);
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The nine slices of sorted points in the cells around `key` (`(dx, dy)` in -1..=1,
/// `z - 1 ..= z + 1` each); empty slices are `(0, 0)`.
fn neighbour_slices(cells: &[Cell], (x, y, z): Key) -> [(u32, u32); 9] {
    let mut out = [(0, 0); 9];
    let mut slot = 0;
    for dx in -1..=1i64 {
        for dy in -1..=1i64 {
            let (cx, cy) = (x.saturating_add(dx), y.saturating_add(dy));
            let lo = cells.partition_point(|c| c.key < (cx, cy, z.saturating_sub(1)));
            let hi = cells.partition_point(|c| c.key <= (cx, cy, z.saturating_add(1)));
            if let (Some(first), Some(last)) = (cells.get(lo), hi.checked_sub(1).and_then(|h| cells.get(h))) {
                if lo < hi {
                    out[slot] = (first.start, last.end);
                }
            }
            slot += 1;
        }
    }
    out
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
