//! Typed 2-D grids in the costmap frame (REP-103: x forward, y left).
//!
//! Cell `(ix, iy)` has its centre at `origin + (ix + 0.5, iy + 0.5) * resolution`;
//! storage is row-major `[iy][ix]`. Lookups return `Option` and never panic.

use nalgebra::Point2;
use serde::{Deserialize, Serialize};

/// Size, resolution and placement of a grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    /// Metres per cell.
    pub resolution: f64,
    /// Cells along x.
    pub width: usize,
    /// Cells along y.
    pub height: usize,
    /// World coordinates of the outer corner of cell (0, 0).
    pub origin: [f64; 2],
}

impl GridSpec {
    /// Returns the number of cells.
    pub fn len(&self) -> usize {
        self.width.saturating_mul(self.height)
    }

    /// Returns whether the grid has no cell.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Returns the centre of a cell, or `None` outside the grid.
    pub fn cell_center(&self, ix: usize, iy: usize) -> Option<Point2<f64>> {
        (ix < self.width && iy < self.height).then(|| {
            let r = self.resolution;
            Point2::new(
                self.origin[0] + (ix as f64 + 0.5) * r,
                self.origin[1] + (iy as f64 + 0.5) * r,
            )
        })
    }

    /// Returns the cell holding a point, or `None` outside the grid or for non-finite input.
    pub fn cell_of(&self, point_in_grid: Point2<f64>) -> Option<(usize, usize)> {
        self.locator().cell_of(point_in_grid.x, point_in_grid.y)
    }

    /// Returns a locator of points for this grid, which holds the inverse resolution so
    /// that locating many points divides once.
    pub fn locator(&self) -> Locator {
        Locator {
            origin: self.origin,
            inverse_resolution: 1.0 / self.resolution,
            size: [self.width as f64, self.height as f64],
            width: self.width,
        }
    }

    /// Returns the flat index of a cell, or `None` outside the grid.
    pub fn index(&self, ix: usize, iy: usize) -> Option<usize> {
        (ix < self.width && iy < self.height).then(|| iy * self.width + ix)
    }
}

/// Finds the cell of a point: the one [`GridSpec::cell_of`] names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Locator {
    origin: [f64; 2],
    inverse_resolution: f64,
    size: [f64; 2],
    width: usize,
}

impl Locator {
    /// Returns the cell `(ix, iy)` holding a point, or `None` outside the grid or for NaN.
    #[inline]
    pub fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (fx, fy) = self.scaled(x, y);
        self.contains(fx, fy).then_some((fx as usize, fy as usize))
    }

    /// Returns the flat row-major index of the cell holding a point, or `None` outside the grid.
    #[inline]
    pub fn index_of(&self, x: f64, y: f64) -> Option<usize> {
        let (fx, fy) = self.scaled(x, y);
        self.contains(fx, fy).then(|| self.flat(fx, fy))
    }

    /// Returns a point in cell units from the grid's corner: multiplying by the inverse
    /// resolution is the definition of a point's cell.
    #[inline]
    pub fn scaled(&self, x: f64, y: f64) -> (f64, f64) {
        (
            (x - self.origin[0]) * self.inverse_resolution,
            (y - self.origin[1]) * self.inverse_resolution,
        )
    }

    /// Returns whether a scaled point lies on the grid (never for NaN).
    #[inline]
    pub fn contains(&self, fx: f64, fy: f64) -> bool {
        (fx >= 0.0) & (fy >= 0.0) & (fx < self.size[0]) & (fy < self.size[1])
    }

    /// Returns the flat index of a scaled point on the grid (some index for a point off it).
    ///
    /// On the grid both coordinates lie in `[0, size)`, where truncating is flooring.
    #[inline]
    pub fn flat(&self, fx: f64, fy: f64) -> usize {
        (fy as u32 as usize) * self.width + (fx as u32 as usize)
    }
}

/// A grid of values of one layer.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid<T> {
    spec: GridSpec,
    data: Vec<T>,
}

impl<T: Copy> Grid<T> {
    /// Creates a grid filled with one value.
    pub fn filled(spec: GridSpec, value: T) -> Self {
        Self {
            spec,
            data: vec![value; spec.len()],
        }
    }

    /// Refills the grid with one value, reshaping it (reusing the buffer) when the spec changed.
    pub fn reset(&mut self, spec: GridSpec, value: T) {
        self.spec = spec;
        self.data.clear();
        self.data.resize(spec.len(), value);
    }

    /// Moves the grid to `spec`, reusing the buffer; cells keep their values unless the
    /// cell count changed, in which case every cell becomes `value`.
    pub(crate) fn respec(&mut self, spec: GridSpec, value: T) {
        self.spec = spec;
        if self.data.len() != spec.len() {
            self.data.clear();
            self.data.resize(spec.len(), value);
        }
    }

    /// Returns the value of a cell, or `None` outside the grid.
    pub fn get(&self, ix: usize, iy: usize) -> Option<T> {
        self.spec.index(ix, iy).and_then(|i| self.data.get(i).copied())
    }

    /// Returns a mutable reference to a cell, or `None` outside the grid.
    pub fn get_mut(&mut self, ix: usize, iy: usize) -> Option<&mut T> {
        let i = self.spec.index(ix, iy)?;
        self.data.get_mut(i)
    }

    /// Returns the value of the cell holding a point, or `None` outside the grid.
    pub fn at_point(&self, point_in_grid: Point2<f64>) -> Option<T> {
        let (ix, iy) = self.spec.cell_of(point_in_grid)?;
        self.get(ix, iy)
    }

    /// Returns the grid's geometry.
    pub fn spec(&self) -> &GridSpec {
        &self.spec
    }

    /// Returns the cells, row-major `[iy][ix]` (bottom row first).
    pub fn as_slice(&self) -> &[T] {
        &self.data
    }

    /// Returns the cells mutably, row-major `[iy][ix]`.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        &mut self.data
    }

    /// Iterates over rows from the highest `iy` down, as image files store them.
    pub fn rows_top_down(&self) -> impl Iterator<Item = &[T]> {
        self.data.chunks(self.spec.width.max(1)).rev()
    }
}
