//! The directional gradient: cost across a box's lateral extent, for every side and mode.
//!
//! `t` runs from 0 at the left boundary `u1` to 1 at the right boundary `u3`, as
//! seen by a robot facing along its heading. The default mode measures the curve
//! from the preferred side; the paper mode uses the table's literal curves (see the
//! costmap conventions). This function is shared by the runtime's directional layer
//! and by `normc explain`, so both always agree.

use crate::program::{Mode, Side};

/// Boundary costs `(c1, c2, c3)` of the paper's table for a side.
pub fn boundary_costs(side: Side, c_min: f64, c_max: f64) -> (f64, f64, f64) {
    let mid = (c_min + c_max) / 2.0;
    match side {
        Side::Left => (c_min, mid, c_max),
        Side::Right => (c_max, mid, c_min),
        Side::Middle => (c_max, c_min, c_max),
    }
}

/// Returns the real-valued cost at `t` (clamped to [0, 1]) before the final floor.
pub fn directional_value(side: Side, mode: Mode, t: f64, alpha: f64, c_min: f64, c_max: f64) -> f64 {
    let t = if t.is_nan() { 0.5 } else { t.clamp(0.0, 1.0) };
    match (mode, side) {
        (Mode::Paper, _) => {
            let (c1, c2, c3) = boundary_costs(side, c_min, c_max);
            piecewise(c1, c2, c3, t, alpha)
        }
        (Mode::Default, Side::Left) => piecewise(c_min, (c_min + c_max) / 2.0, c_max, t, alpha),
        (Mode::Default, Side::Right) => piecewise(c_min, (c_min + c_max) / 2.0, c_max, 1.0 - t, alpha),
        (Mode::Default, Side::Middle) => c_min + (c_max - c_min) * (2.0 * t - 1.0).abs().powf(alpha),
    }
}

/// Returns the cost at `t`, floored and clamped to 0..=255.
pub fn directional_cost(side: Side, mode: Mode, t: f64, alpha: f64, c_min: f64, c_max: f64) -> u8 {
    floor_u8(directional_value(side, mode, t, alpha, c_min, c_max))
}

/// Returns the cost of a degenerate box (no lateral extent): `floor(mid)`.
pub fn degenerate_cost(c_min: f64, c_max: f64) -> u8 {
    floor_u8((c_min + c_max) / 2.0)
}

/// The paper's piecewise interpolation from `c1` over `c2` to `c3`.
fn piecewise(c1: f64, c2: f64, c3: f64, t: f64, alpha: f64) -> f64 {
    if t <= 0.5 {
        c1 + (c2 - c1) * (2.0 * t).powf(alpha)
    } else {
        c2 + (c3 - c2) * (2.0 * t - 1.0).powf(alpha)
    }
}

/// Floors a cost and clamps it to the 8-bit range (NaN becomes 0).
pub fn floor_u8(value: f64) -> u8 {
    if value.is_nan() {
        return 0;
    }
    value.floor().clamp(0.0, 255.0) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    fn left(t: f64) -> u8 {
        directional_cost(Side::Left, Mode::Default, t, 3.0, 0.0, 255.0)
    }

    #[test]
    fn worked_check_values() {
        // t for y = 0.775, 0.025, -0.775 in the costmap conventions' worked check.
        assert_eq!(left(0.025 / 1.6), 0);
        assert_eq!(left(0.775 / 1.6), 115);
        assert_eq!(left(1.575 / 1.6), 243);
    }

    #[test]
    fn right_mirrors_left_in_default_mode_only() {
        for i in 0..=20 {
            let t = f64::from(i) / 20.0;
            let r = directional_cost(Side::Right, Mode::Default, t, 3.0, 0.0, 255.0);
            assert_eq!(r, left(1.0 - t));
        }
        let paper_right = directional_cost(Side::Right, Mode::Paper, 0.75, 3.0, 0.0, 255.0);
        assert_ne!(paper_right, left(0.25));
    }

    #[test]
    fn middle_is_symmetric_and_cheapest_at_the_centre() {
        let m = |t| directional_cost(Side::Middle, Mode::Default, t, 3.0, 0.0, 255.0);
        assert_eq!(m(0.5), 0);
        assert_eq!(m(0.0), 255);
        assert_eq!(m(1.0), 255);
        assert_eq!(m(0.3), m(0.7));
    }

    #[test]
    fn alpha_one_modes_agree_and_are_linear() {
        for side in [Side::Left, Side::Right] {
            for i in 0..=10 {
                let t = f64::from(i) / 10.0;
                let d = directional_value(side, Mode::Default, t, 1.0, 0.0, 255.0);
                let p = directional_value(side, Mode::Paper, t, 1.0, 0.0, 255.0);
                assert!((d - p).abs() < 1e-9);
            }
        }
        assert!((directional_value(Side::Left, Mode::Default, 0.25, 1.0, 0.0, 255.0) - 63.75).abs() < 1e-9);
    }

    #[test]
    fn out_of_range_and_nan_inputs_stay_in_range() {
        assert_eq!(left(-3.0), 0);
        assert_eq!(left(7.0), 255);
        assert_eq!(floor_u8(f64::NAN), 0);
        assert_eq!(floor_u8(1e9), 255);
        assert_eq!(degenerate_cost(0.0, 255.0), 127);
    }
}
