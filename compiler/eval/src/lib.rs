//! normnav's benchmark: every scenario of a suite run through the real pipeline for every
//! method (instructions, front end, compiler, program; simulated sensors, grounding,
//! runtime, planner, speed profile, tracker and drive), scored with the paper's metrics,
//! aggregated into its table, and written as Markdown, CSV, JSON and pictures.

pub mod bench;
pub mod chart;
pub mod closed_loop;
pub mod figures;
pub mod methods;
pub mod picture;
pub mod program;
pub mod record;
pub mod report;
pub mod score;
pub mod suite;
