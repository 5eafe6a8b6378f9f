//! Admissible translational speeds, from the runtime's velocity limiter
//! ([`runtime::velocity`]): piecewise-linear through each speed class's value and target,
//! never above `max_speed`; where no object rule covers a cell, the robot-wide rule's
//! speed, else `max_speed`.

use runtime::program::{Params, Program, Speed};
use runtime::velocity::{self, SpeedSource};

/// Returns the speed class a velocity-layer value stands for, when it is exactly one of them.
pub fn class_of_cost(params: &Params, cost: u8) -> Option<Speed> {
    Speed::ALL
        .iter()
        .copied()
        .find(|&s| velocity::speed_cost(s, params) == cost)
}

/// Returns the speed the limiter admits for a kinematic value.
pub fn speed_of_cost(params: &Params, cost: u8) -> f64 {
    velocity::speed_for_value(cost, params)
}

/// Returns the robot-wide default speed, when a rule sets one, never above the maximum speed.
pub fn robot_default(program: &Program, params: &Params) -> Option<f64> {
    let limit = velocity::default_limit(params, &program.robot);
    matches!(limit.source, SpeedSource::RobotDefault { .. }).then_some(limit.mps)
}
