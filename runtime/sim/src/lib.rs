//! normnav's simulator: scenario worlds (regions, objects, walls), a MID-360-like LiDAR
//! and a pinhole camera over them (on `perception::synth`), the grounding call behind one
//! adapter, the SCOUT 2.0 footprint and its collisions, the compliance predicates and the
//! benchmark's metrics. The crate's README documents the scenario format and exactly how
//! every predicate and metric is evaluated.
//!
//! Nothing here depends on the compiler: the benchmark harness (`normnav-eval`) turns
//! instructions into programs and runs the loop.

pub mod geometry;
pub mod grounding;
pub mod metrics;
pub mod predicates;
pub mod robot;
pub mod scenario;
pub mod schema;
pub mod sensors;
pub mod trajectory;
pub mod world;

pub use scenario::{Category, Scenario, ScenarioError};
