//! The normnav runtime: executes a compiled layer program against what the robot
//! perceives and builds the geometric, semantic, directional and velocity layers and
//! the fused spatial and kinematic costmaps; plans paths over them (`planner`), turns the
//! kinematic costmap into a speed profile along a path (`profile`) and commands for the
//! platform (`command`, `tracker`, `scout`).
//!
//! This crate never depends on the compiler: a robot binary links the runtime alone.

pub mod cells;
pub mod command;
pub mod curve;
pub mod directional;
pub mod drive;
pub mod engine;
pub mod frame;
pub mod geometric;
pub mod gradient;
pub mod grid;
pub mod input;
pub mod labels;
mod load;
pub mod output;
mod painted;
pub mod planner;
pub mod planning;
pub mod profile;
pub mod program;
pub mod scout;
pub mod semantic;
pub mod tracker;
mod validate;
pub mod velocity;
pub mod window;

pub use engine::{Runtime, RuntimeConfig, RuntimeError, TickError};
pub use frame::Frame;
pub use grid::{Grid, GridSpec};
pub use output::{Layers, TickStats};
pub use program::{Program, ProgramError, PROGRAM_FORMAT, PROGRAM_VERSION};
