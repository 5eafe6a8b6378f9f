//! The grid of a tick: the frame's fixed map, or a rolling window centred on the robot.

use crate::frame::{GridSource, Pose, RollingWindow};
use crate::grid::GridSpec;

/// The largest grid a tick accepts (8192 x 8192 cells).
pub const MAX_CELLS: usize = 1 << 26;

/// Returns the grid of a tick; `window` replaces the frame's rolling window when given.
pub fn grid_for(source: &GridSource, pose: &Pose, window: Option<&RollingWindow>) -> Result<GridSpec, String> {
    let spec = match (source, window) {
        (GridSource::Fixed(spec), _) => *spec,
        (GridSource::Rolling { .. }, Some(w)) | (GridSource::Rolling { rolling: w }, None) => rolling_spec(w, pose)?,
    };
    check_spec(&spec)?;
    Ok(spec)
}

/// Returns a window of the given size centred on the pose, its origin snapped to a multiple of the resolution.
pub fn rolling_spec(window: &RollingWindow, pose: &Pose) -> Result<GridSpec, String> {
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
    let cells = |size: f64| (size / r).round().clamp(1.0, MAX_CELLS as f64) as usize;
    let (width, height) = (cells(window.size_x), cells(window.size_y));
    let snap = |centre: f64, n: usize| ((centre - n as f64 * r / 2.0) / r).round() * r;
    Ok(GridSpec {
        resolution: r,
        width,
        height,
        origin: [snap(pose.x, width), snap(pose.y, height)],
    })
}

fn check_resolution(r: f64) -> Result<(), String> {
    if r.is_finite() && r > 0.0 {
        Ok(())
    } else {
        Err(format!("grid resolution {r} must be a positive number of metres"))
    }
}

/// Checks that a grid has cells, a positive resolution and a finite origin.
pub fn check_spec(spec: &GridSpec) -> Result<(), String> {
    check_resolution(spec.resolution)?;
    if spec.width == 0 || spec.height == 0 {
        return Err(format!("grid of {} x {} cells has no cell", spec.width, spec.height));
    }
    if spec.width.checked_mul(spec.height).is_none_or(|n| n > MAX_CELLS) {
        return Err(format!(
            "grid of {} x {} cells exceeds {MAX_CELLS} cells",
            spec.width, spec.height
        ));
    }
    if !(spec.origin[0].is_finite() && spec.origin[1].is_finite()) {
        return Err(format!(
            "grid origin [{}, {}] is not finite",
            spec.origin[0], spec.origin[1]
        ));
    }
    Ok(())
}
