//! Inflation costs: cells near an impassable one cost more, so a path keeps off walls
//! and obstacles where there is room, as Nav2's inflation layer makes its planners do.
//!
//! The planning space already removes every cell within the robot radius of a lethal
//! cell; that is the robot's inscribed circle, and a rectangular robot's corners reach
//! further (0.58 m for the SCOUT 2.0's 0.93 m x 0.70 m against its 0.35 m radius). With
//! an inflation of `radius_m`, every passable cell whose centre lies within `radius_m`
//! of an impassable cell's centre costs at least
//! `round(INFLATED_MAX x exp(-scaling x d))`, `d` that distance in metres (Nav2's
//! `cost_scaling_factor`), and never less than its own `C_spat`: a cost is only ever
//! raised, never made impassable, and the grid's edge (the end of a rolling window,
//! not an obstacle) inflates nothing. Distances are a two-pass 5-7 chamfer transform in
//! integers (a straight step 5 units, a diagonal 7), within 8 % of the Euclidean
//! distance.
//!
//! Off by default (`radius_m = 0`): the planner's cost model is then exactly the one in
//! the module documentation of [`super`].

use super::cost::IMPASSABLE;

/// The inflation cost at distance 0: Nav2's `INSCRIBED_INFLATED_OBSTACLE - 1`.
pub const INFLATED_MAX: f64 = 252.0;

/// Nav2's default `cost_scaling_factor`, per metre.
pub const DEFAULT_SCALING: f64 = 3.0;

/// How far and how steeply cells near impassable ones are priced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InflationCost {
    /// Distance from an impassable cell's centre within which cells cost more, metres
    /// (0: off).
    pub radius_m: f64,
    /// How fast the cost falls with distance, per metre.
    pub scaling: f64,
}

impl Default for InflationCost {
    fn default() -> Self {
        Self {
            radius_m: 0.0,
            scaling: DEFAULT_SCALING,
        }
    }
}

impl InflationCost {
    /// Returns why the settings cannot be used, if they cannot.
    pub fn check(&self) -> Result<(), String> {
        if !(self.radius_m.is_finite() && (0.0..=20.0).contains(&self.radius_m)) {
            return Err(format!(
                "the inflation radius must be between 0 and 20 m, found {}",
                self.radius_m
            ));
        }
        if !(self.scaling.is_finite() && (0.0..=100.0).contains(&self.scaling)) {
            return Err(format!(
                "the inflation's cost scaling must be between 0 and 100 per metre, found {}",
                self.scaling
            ));
        }
        Ok(())
    }

    /// The least cost of a cell `d` metres from an impassable cell (`None` beyond the radius).
    pub fn cost_at(&self, d: f64) -> Option<u8> {
        (d <= self.radius_m).then(|| (INFLATED_MAX * (-self.scaling * d).exp()).round().clamp(0.0, 254.0) as u8)
    }

    /// Raises the passable cells of a padded one-byte grid (`stride` wide, a border of
    /// impassable cells all round) near its inner impassable cells; `distance` is a
    /// reused buffer.
    pub fn apply(&self, cells: &mut [u8], stride: usize, resolution: f64, distance: &mut Vec<u16>) {
        if self.radius_m <= 0.0 || stride < 3 || cells.len() < 3 * stride {
            return;
        }
        let rows = cells.len() / stride;
        // Inner cells only: the border is the grid's edge, not an obstacle.
        let inner = |y: usize| (y * stride + 1)..(y * stride + stride - 1);
        distance.clear();
        distance.resize(cells.len(), u16::MAX);
        for y in 1..rows - 1 {
            for i in inner(y) {
                if cells[i] == IMPASSABLE {
                    distance[i] = 0;
                }
            }
        }
        // Forward, row by row upwards: first from the row below (lower-left, below,
        // lower-right), which has no dependency within the row, then from the left.
        // The border rows and columns stay at the maximum, so every neighbour is in the
        // buffer.
        for y in 1..rows - 1 {
            let row = inner(y);
            let (done, rest) = distance.split_at_mut(row.start);
            let below = &done[row.start - stride - 1..row.end - stride + 1];
            let here = &mut rest[..row.len()];
            from_row(here, below);
            sweep(done[row.start - 1], here);
        }
        // Backward, row by row downwards: from the row above, then from the right.
        for y in (1..rows - 1).rev() {
            let row = inner(y);
            let (rest, done) = distance.split_at_mut(row.end);
            let above = &done[stride - row.len() - 1..stride + 1];
            let here = &mut rest[row.start..];
            from_row(here, above);
            let mut right = done[0];
            for d in here.iter_mut().rev() {
                right = (*d).min(right.saturating_add(STRAIGHT));
                *d = right;
            }
        }
        // The cost by chamfer distance, so a cell costs a lookup, not an `exp`.
        let units = (self.radius_m / resolution * f64::from(STRAIGHT)).floor().min(60_000.0) as usize;
        let table: Vec<u8> = (0..=units)
            .map(|k| {
                let d = k as f64 / f64::from(STRAIGHT) * resolution;
                self.cost_at(d).unwrap_or(0)
            })
            .collect();
        for y in 1..rows - 1 {
            for i in inner(y) {
                let k = usize::from(distance[i]);
                if cells[i] != IMPASSABLE && k <= units {
                    cells[i] = cells[i].max(table[k]);
                }
            }
        }
    }
}

/// Lowers each cell of a row to its three neighbours in the next row (`other` holds
/// them from the cell before the row's first to the one after its last) plus a step.
fn from_row(row: &mut [u16], other: &[u16]) {
    for (k, d) in row.iter_mut().enumerate() {
        let diagonal = other[k].min(other[k + 2]).saturating_add(DIAGONAL);
        *d = (*d).min(diagonal).min(other[k + 1].saturating_add(STRAIGHT));
    }
}

/// Lowers each cell of a row to the one on its left plus a step, from left to right
/// (`left` is the cell before the row's first).
fn sweep(left: u16, row: &mut [u16]) {
    let mut previous = left;
    for d in row.iter_mut() {
        previous = (*d).min(previous.saturating_add(STRAIGHT));
        *d = previous;
    }
}

/// Chamfer steps: a straight move is 5 units, a diagonal 7 (within 2 % of sqrt 2 x 5).
const STRAIGHT: u16 = 5;
const DIAGONAL: u16 = 7;

#[cfg(test)]
mod tests {
    use super::*;

    /// The inflated grid written from the definition: each inner passable cell against
    /// every inner impassable one, at the 5-7 chamfer distance `7 min + 5 (max - min)`.
    fn naive(cells: &[u8], stride: usize, resolution: f64, inflation: &InflationCost) -> Vec<u8> {
        let rows = cells.len() / stride;
        let inner = |i: usize| {
            let (x, y) = (i % stride, i / stride);
            x > 0 && x + 1 < stride && y > 0 && y + 1 < rows
        };
        let walls: Vec<usize> = (0..cells.len())
            .filter(|&i| inner(i) && cells[i] == IMPASSABLE)
            .collect();
        let mut out = cells.to_vec();
        for (i, cell) in out.iter_mut().enumerate() {
            if !inner(i) || *cell == IMPASSABLE {
                continue;
            }
            let units = walls.iter().map(|&j| {
                let (dx, dy) = ((i % stride).abs_diff(j % stride), (i / stride).abs_diff(j / stride));
                let (lo, hi) = (dx.min(dy), dx.max(dy));
                7 * lo + 5 * (hi - lo)
            });
            if let Some(d) = units.min() {
                if let Some(c) = inflation.cost_at(d as f64 / 5.0 * resolution) {
                    *cell = (*cell).max(c);
                }
            }
        }
        out
    }

    #[test]
    fn the_two_pass_transform_equals_the_definition_on_random_grids() {
        let mut seed = 11u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 33) as usize
        };
        let mut buffer = Vec::new();
        for round in 0..300 {
            let (w, h) = (1 + next() % 14, 1 + next() % 14);
            let stride = w + 2;
            let mut cells = vec![IMPASSABLE; stride * (h + 2)];
            for y in 1..=h {
                for x in 1..=w {
                    cells[y * stride + x] = if next() % 6 == 0 {
                        IMPASSABLE
                    } else {
                        (next() % 200) as u8
                    };
                }
            }
            let inflation = InflationCost {
                radius_m: (next() % 8) as f64 * 0.05,
                scaling: (next() % 6) as f64,
            };
            let expected = naive(&cells, stride, 0.05, &inflation);
            inflation.apply(&mut cells, stride, 0.05, &mut buffer);
            assert_eq!(cells, expected, "round {round}: {w} x {h}, {inflation:?}");
        }
    }

    #[test]
    fn costs_fall_with_distance_and_stop_at_the_radius() {
        let i = InflationCost {
            radius_m: 0.3,
            scaling: 3.0,
        };
        assert_eq!(i.cost_at(0.0), Some(252));
        assert_eq!(i.cost_at(0.1), Some(187));
        assert_eq!(i.cost_at(0.3), Some(102));
        assert_eq!(i.cost_at(0.31), None);
        assert!(i.check().is_ok());
        assert!(InflationCost { radius_m: -1.0, ..i }.check().is_err());
        assert!(InflationCost {
            scaling: f64::INFINITY,
            ..i
        }
        .check()
        .is_err());
    }
}
