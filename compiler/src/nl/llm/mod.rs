//! The LLM back end: instructions go to an OpenAI-compatible chat API and the answers
//! (JSON tuples or rule-language text) go through the same parser and checker as a
//! hand-written file, with the checker's findings sent back for repair rounds.

pub mod codes;
pub mod config;

pub use config::{LlmArgs, LlmConfig, Preset};
