//! The boxes a tick painted into the box layers (semantic, directional, velocity), so that
//! the next tick on a grid of the same shape clears those cells instead of whole layers.

use crate::cells::{rect_rows_mut, CellRect};
use crate::grid::{Grid, GridSpec};
use crate::output::Layers;
use crate::semantic;

/// Rectangles painted per box layer by the last tick, and the grid shape they index.
#[derive(Debug, Clone, Default)]
pub struct Painted {
    shape: Option<(usize, usize)>,
    sem: Vec<CellRect>,
    dir: Vec<CellRect>,
    vel: Vec<CellRect>,
}

impl Painted {
    /// Clears the box layers for a tick on `spec`: only the painted boxes when the shape is
    /// unchanged and they cover fewer cells than the grid, else every cell.
    pub fn clear(&mut self, layers: &mut Layers, spec: GridSpec) {
        let same = self.shape == Some((spec.width, spec.height));
        clear(&mut layers.sem, spec, same.then_some(&self.sem), semantic::NONE);
        clear(&mut layers.dir, spec, same.then_some(&self.dir), 0);
        clear(&mut layers.dir_mask, spec, same.then_some(&self.dir), false);
        clear(&mut layers.vel, spec, same.then_some(&self.vel), 0);
        clear(&mut layers.vel_mask, spec, same.then_some(&self.vel), false);
        self.shape = Some((spec.width, spec.height));
        self.sem.clear();
        self.dir.clear();
        self.vel.clear();
    }

    /// Records a box painted into the semantic layer.
    pub fn semantic(&mut self, rect: CellRect) {
        self.sem.push(rect);
    }

    /// Records a box painted into the directional layer and its mask.
    pub fn directional(&mut self, rect: CellRect) {
        self.dir.push(rect);
    }

    /// Records a box painted into the velocity layer and its mask.
    pub fn velocity(&mut self, rect: CellRect) {
        self.vel.push(rect);
    }
}

/// Sets a layer to `value`: inside `rects` only when given and smaller than the grid.
fn clear<T: Copy>(grid: &mut Grid<T>, spec: GridSpec, rects: Option<&Vec<CellRect>>, value: T) {
    let area = rects.map(|rs| rs.iter().map(CellRect::len).sum::<usize>());
    match rects {
        Some(rects) if area.is_some_and(|a| a < spec.len()) => {
            grid.respec(spec, value);
            for rect in rects {
                rect_rows_mut(grid.as_mut_slice(), spec.width, *rect).for_each(|row| row.fill(value));
            }
        }
        _ => grid.reset(spec, value),
    }
}
