//! The grid of a tick: the frame's fixed map, or a rolling window centred on the robot.

use crate::frame::{GridSource, Pose, RollingWindow};
use crate::grid::GridSpec;

/// The largest grid a tick accepts unless `RuntimeConfig::max_cells` says more: 2048 x 2048
/// cells (about 100 m x 100 m at 5 cm). A tick holds some twenty bytes per cell, and
/// `normc tick` writes about fifteen files of a byte per cell.
pub const MAX_CELLS: usize = 1 << 22;

/// The farthest a grid's origin or a rolling window's centre may lie from the frame's
/// origin, in cells: beyond it, `f64` loses the precision to place a cell (at 5 cm, about
/// 100,000 km).
pub const MAX_COORDINATE_CELLS: f64 = 2_147_483_648.0;

/// Returns the grid of a tick; `window` replaces the frame's rolling window when given.
pub fn grid_for(
    source: &GridSource,
    pose: &Pose,
    window: Option<&RollingWindow>,
    max_cells: usize,
) -> Result<GridSpec, String> {
    let spec = match (source, window) {
        (GridSource::Fixed(spec), _) => *spec,
        (GridSource::Rolling { .. }, Some(w)) | (GridSource::Rolling { rolling: w }, None) => {
            rolling_spec(w, pose, max_cells)?
        }
    };
    check_spec(&spec, max_cells)?;
    Ok(spec)
}

/// Returns a window of the given size centred on the pose, its origin snapped to a multiple of the resolution.
pub fn rolling_spec(window: &RollingWindow, pose: &Pose, max_cells: usize) -> Result<GridSpec, String> {
    let r = window.resolution;
    check_resolution(r)?;
    if !(window.size_x.is_finite() && window.size_y.is_finite() && window.size_x > 0.0 && window.size_y > 0.0) {
        return Err(format!(
            "rolling window size {} x {} m must be positive",
            window.size_x, window.size_y
        ));
    }
    if !(pose.x.is_finite() && pose.y.is_finite()) {
        return Err(format!("robot pose ({}, {}) is not finite", pose.x, pose.y));
    }
    for (axis, v) in [("x", pose.x), ("y", pose.y)] {
        check_coordinate(|| format!("robot pose {axis} = {v:.3e} m"), v, r)?;
    }
    let cells = |size: f64| (size / r).round().max(1.0);
    let (w, h) = (cells(window.size_x), cells(window.size_y));
    if w * h > max_cells as f64 {
        return Err(format!(
            "rolling window {} x {} m at {r} m is {w} x {h} cells, more than the limit of {max_cells} cells",
            window.size_x, window.size_y
        ));
    }
    let (width, height) = (w as usize, h as usize);
    let snap = |centre: f64, n: usize| ((centre - n as f64 * r / 2.0) / r).round() * r;
    Ok(GridSpec {
        resolution: r,
        width,
        height,
        origin: [snap(pose.x, width), snap(pose.y, height)],
    })
}

/// Refuses a coordinate so far from the origin, in cells of `r`, that cells cannot be placed.
fn check_coordinate(what: impl Fn() -> String, v: f64, r: f64) -> Result<(), String> {
    if (v / r).abs() > MAX_COORDINATE_CELLS {
        return Err(format!(
            "{} is {:.3e} cells of {r} m from the frame's origin: at most {MAX_COORDINATE_CELLS:.3e} cells \
             ({:.3e} m), beyond which cell indices lose precision; express the frame relative to a nearer origin",
            what(),
            (v / r).abs(),
            MAX_COORDINATE_CELLS * r
        ));
    }
    Ok(())
}

fn check_resolution(r: f64) -> Result<(), String> {
    if r.is_finite() && r > 0.0 {
        Ok(())
    } else {
        Err(format!("grid resolution {r} must be a positive number of metres"))
    }
}

/// Checks that a grid has cells (at most `max_cells`), a positive resolution and a finite
/// origin near enough to place its cells.
pub fn check_spec(spec: &GridSpec, max_cells: usize) -> Result<(), String> {
    check_resolution(spec.resolution)?;
    if spec.width == 0 || spec.height == 0 {
        return Err(format!("grid of {} x {} cells has no cell", spec.width, spec.height));
    }
    if spec.width.checked_mul(spec.height).is_none_or(|n| n > max_cells) {
        return Err(format!(
            "grid of {} x {} cells ({} cells) is larger than the limit of {max_cells} cells",
            spec.width,
            spec.height,
            spec.width as f64 * spec.height as f64
        ));
    }
    if !(spec.origin[0].is_finite() && spec.origin[1].is_finite()) {
        return Err(format!(
            "grid origin [{}, {}] is not finite",
            spec.origin[0], spec.origin[1]
        ));
    }
    for (axis, v) in [("x", spec.origin[0]), ("y", spec.origin[1])] {
        check_coordinate(|| format!("grid origin {axis} = {v:.3e} m"), v, spec.resolution)?;
    }
    Ok(())
}
