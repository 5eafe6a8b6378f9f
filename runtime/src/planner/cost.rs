//! The planner's cost model: Nav2 NavFn's, over the spatial behavioural costmap.
//!
//! A move from one cell to a neighbour costs its length in metres times
//! `neutral_cost + cost_factor x C_spat`, with `C_spat` the spatial cost of the cell the
//! move enters. Free floor (100) costs `50 + 0.8 x 100 = 130` per metre with the defaults,
//! the cheapest edge of a preferred side (0) costs 50 and the dearest passable cell (254)
//! 253.2: a preferred side cheaper than free space attracts the path, and because the
//! neutral cost keeps every move positive, no detour through cheap cells can make a
//! lethal (255) or blocked cell worth entering; those are never entered at all.
//!
//! The search adds integers: a move's cost in fixed point is
//! `round(SCALE x k x (neutral + factor x c))` with `k = 1` for a straight and `sqrt 2` for
//! a diagonal move, in units of `resolution / SCALE` metres-times-cost. Every fixed-point
//! weight lies within half a unit of the exact one, and the search is exactly optimal in
//! these integers.

use crate::program::Params;

/// Fixed-point units per (cell length x cost per metre).
pub const SCALE: f64 = 1000.0;

/// The value of a cell the planner may not enter (lethal, blocked or off the grid).
pub const IMPASSABLE: u8 = 255;

/// The two weights of Nav2 NavFn's cost: `neutral + factor x C_spat` per metre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CostModel {
    /// Cost per metre before behavioural costs (`neutral_cost`, default 50).
    pub neutral: f64,
    /// Weight of the spatial cost of the cell entered (`cost_factor`, default 0.8).
    pub factor: f64,
}

impl Default for CostModel {
    fn default() -> Self {
        Self::from_params(&Params::default())
    }
}

impl CostModel {
    /// Returns the model of a program's (or a run's) parameters.
    pub fn from_params(params: &Params) -> Self {
        Self {
            neutral: params.neutral_cost,
            factor: params.cost_factor,
        }
    }

    /// Returns why the model cannot be used (the parameter table's ranges), if it cannot.
    pub fn check(&self) -> Result<(), String> {
        let ok_neutral = self.neutral.is_finite() && self.neutral > 0.0 && self.neutral <= 10_000.0;
        let ok_factor = self.factor.is_finite() && (0.0..=100.0).contains(&self.factor);
        match (ok_neutral, ok_factor) {
            (true, true) => Ok(()),
            (false, _) => Err(format!(
                "neutral_cost must be greater than 0 and at most 10000, found {}",
                self.neutral
            )),
            (_, false) => Err(format!("cost_factor must be between 0 and 100, found {}", self.factor)),
        }
    }

    /// Returns the cost per metre of entering a cell of spatial cost `c` (`None` for 255).
    pub fn per_metre(&self, c: u8) -> Option<f64> {
        (c != IMPASSABLE).then(|| self.neutral + self.factor * f64::from(c))
    }

    /// Returns the exact cost of one move of `length_m` metres into a cell of cost `c`.
    pub fn move_cost(&self, c: u8, length_m: f64) -> Option<f64> {
        self.per_metre(c).map(|p| p * length_m)
    }
}

/// The fixed-point weights of every passable cost value, straight and diagonal.
#[derive(Debug, Clone)]
pub struct Weights {
    /// Straight move into a cell of each cost (index 255 unused).
    pub straight: [u64; 256],
    /// Diagonal move into a cell of each cost (index 255 unused).
    pub diagonal: [u64; 256],
}

impl Weights {
    /// Tabulates a checked model's weights.
    pub fn new(model: &CostModel) -> Self {
        let mut straight = [0; 256];
        let mut diagonal = [0; 256];
        for c in 0..IMPASSABLE {
            // `per_metre` is `Some` below 255; a checked model keeps it within 35,400.
            let p = model.per_metre(c).unwrap_or(0.0);
            straight[usize::from(c)] = fixed(p);
            diagonal[usize::from(c)] = fixed(p * std::f64::consts::SQRT_2);
        }
        Self { straight, diagonal }
    }

    /// Returns the fixed-point weight of a move into a cell of cost `c`.
    pub fn of(&self, c: u8, diagonal: bool) -> u64 {
        let table = if diagonal { &self.diagonal } else { &self.straight };
        table[usize::from(c)]
    }
}

/// Returns `round(SCALE x cost)` as an integer (at least 1, so every move costs something).
pub fn fixed(cost_per_cell: f64) -> u64 {
    (cost_per_cell * SCALE).round().max(1.0) as u64
}

/// The octile heuristic with the cheapest passable cost present: an admissible and
/// consistent lower bound of the fixed-point cost between two cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Octile {
    /// Fixed-point weight of a straight move at the cheapest cost present.
    pub straight: u64,
    /// Fixed-point weight of a diagonal move at the cheapest cost present.
    pub diagonal: u64,
}

impl Octile {
    /// Returns the heuristic of the cheapest cost value present in the map.
    pub fn new(weights: &Weights, cheapest: u8) -> Self {
        Self {
            straight: weights.of(cheapest, false),
            diagonal: weights.of(cheapest, true),
        }
    }

    /// Returns the lower bound between cells `dx` and `dy` apart.
    #[inline]
    pub fn bound(&self, dx: usize, dy: usize) -> u64 {
        let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
        self.diagonal * lo as u64 + self.straight * (hi - lo) as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn navfn_defaults_give_130_per_metre_on_free_floor() {
        let m = CostModel::default();
        assert_eq!((m.neutral, m.factor), (50.0, 0.8));
        assert_eq!(m.per_metre(100), Some(130.0));
        assert_eq!(m.per_metre(0), Some(50.0));
        assert_eq!(m.per_metre(255), None);
        let w = Weights::new(&m);
        assert_eq!((w.of(100, false), w.of(100, true)), (130_000, 183_848));
    }

    #[test]
    fn the_octile_bound_never_exceeds_a_path_of_cheapest_moves() {
        let w = Weights::new(&CostModel::default());
        let h = Octile::new(&w, 0);
        // Three diagonal and two straight moves of the cheapest cost.
        assert_eq!(h.bound(5, 3), 3 * w.of(0, true) + 2 * w.of(0, false));
        assert!(w.of(0, true) <= 2 * w.of(0, false));
    }

    #[test]
    fn a_model_out_of_range_is_refused() {
        assert!(CostModel {
            neutral: 0.0,
            factor: 0.8
        }
        .check()
        .is_err());
        assert!(CostModel {
            neutral: 50.0,
            factor: f64::NAN
        }
        .check()
        .is_err());
        assert!(CostModel::default().check().is_ok());
    }
}
