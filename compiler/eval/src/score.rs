//! The four numbers of one run (SR, SPL, FD, BFA), from its samples, the scenario's
//! predicates and the human path (the definitions are in `runtime/sim/README.md`).

use crate::closed_loop::{End, RunOutput};
use serde::Serialize;
use sim::metrics::{frechet, spl};
use sim::predicates::{evaluate, Evaluation};
use sim::scenario::Scenario;
use sim::trajectory::length;
use sim::world::World;

/// The metrics of one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Score {
    /// The goal reached within its tolerance, no collision, every predicate held.
    pub success: bool,
    /// `S l / max(p, l)`.
    pub spl: f64,
    /// Discrete Fréchet distance to the human path, m (`None`: the robot never moved).
    pub frechet_m: Option<f64>,
    /// Compliant fraction of the length driven (`None`: the robot never moved).
    pub bfa: Option<f64>,
    /// Length driven `p`, m.
    pub driven_m: f64,
    /// Shortest feasible length `l`, m.
    pub shortest_m: f64,
    /// The predicates' outcomes.
    pub evaluation: Evaluation,
}

/// Scores a run; `shortest_m` is the scenario's [`sim::robot::shortest_path_length`].
pub fn score(scenario: &Scenario, world: &World, out: &RunOutput, shortest_m: f64) -> Score {
    let evaluation = evaluate(scenario, world, &out.samples);
    let collided = matches!(out.end, End::Collided { .. });
    let success = evaluation.all_held && !collided;
    let executed: Vec<[f64; 2]> = out.samples.iter().map(|s| [s.x, s.y]).collect();
    let human: Vec<[f64; 2]> = scenario.human_path.iter().map(|w| [w[0], w[1]]).collect();
    let driven_m = length(&executed);
    let moved = evaluation.length_m > 0.0;
    Score {
        success,
        spl: spl(success, shortest_m, driven_m),
        frechet_m: if moved { frechet(&executed, &human) } else { None },
        bfa: evaluation.bfa(),
        driven_m,
        shortest_m,
        evaluation,
    }
}
