//! Admissible translational speeds from the kinematic layer and the program's speed classes.
//!
//! The same limiter as the conventions give: piecewise-linear through `(c_min, slow)`,
//! `(floor(mid), normal)`, `(c_max, fast)`, never above `max_speed`; where no object rule
//! covers a cell, the robot-wide rule's speed, else `max_speed`.

use crate::program::{Params, Program, Speed};

/// Returns the speed class a velocity-layer value stands for, when it is exactly one of them.
pub fn class_of_cost(params: &Params, cost: u8) -> Option<Speed> {
    let c = f64::from(cost);
    if c == params.c_min.floor() {
        Some(Speed::Slow)
    } else if c == mid(params).floor() {
        Some(Speed::Normal)
    } else if c == params.c_max.floor() {
        Some(Speed::Fast)
    } else {
        None
    }
}

/// Returns the speed for a kinematic value: the class targets at `c_min`, `floor(mid)` and
/// `c_max`, linear in between, never above the maximum speed.
pub fn speed_of_cost(params: &Params, cost: u8) -> f64 {
    let c = f64::from(cost);
    let anchors = [
        (params.c_min, params.speed_slow_mps),
        (mid(params).floor(), params.speed_normal_mps),
        (params.c_max, params.speed_fast_mps),
    ];
    let speed = interpolate(&anchors, c);
    speed.min(params.max_speed_mps)
}

/// Returns the robot-wide default speed (its class's target), when a rule sets one, never above the maximum speed.
pub fn robot_default(program: &Program, params: &Params) -> Option<f64> {
    let v = program.robot.velocity.as_ref()?;
    Some(class_speed(params, v.speed).min(params.max_speed_mps))
}

/// Returns the target speed of a class, m/s.
pub fn class_speed(params: &Params, speed: Speed) -> f64 {
    match speed {
        Speed::Slow => params.speed_slow_mps,
        Speed::Normal => params.speed_normal_mps,
        Speed::Fast => params.speed_fast_mps,
    }
}

/// Returns `(c_min + c_max) / 2`.
fn mid(params: &Params) -> f64 {
    (params.c_min + params.c_max) / 2.0
}

/// Returns the piecewise-linear value at `x`, clamped to the first and last anchors.
fn interpolate(anchors: &[(f64, f64); 3], x: f64) -> f64 {
    let [(x0, y0), (x1, y1), (x2, y2)] = *anchors;
    if x <= x0 {
        y0
    } else if x <= x1 {
        lerp(x0, y0, x1, y1, x)
    } else if x < x2 {
        lerp(x1, y1, x2, y2, x)
    } else {
        y2
    }
}

/// Returns the linear interpolation between two points (the second value on a zero-length segment).
fn lerp(x0: f64, y0: f64, x1: f64, y1: f64, x: f64) -> f64 {
    if (x1 - x0).abs() < 1e-12 {
        y1
    } else {
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }
}
