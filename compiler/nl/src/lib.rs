//! The natural-language front end: instruction files in, rule language out.
//!
//! Two back ends produce the same thing: the deterministic offline parser (the
//! embedded default, no network) and an LLM over an OpenAI-compatible API. Both emit
//! [`SentenceResult`]s whose rules are rendered to rule-language text and then go
//! through the same parser and checker as a hand-written `.norm` file.

pub mod combined;
pub mod corpus;
pub mod emit;
pub mod explain;
pub mod instructions;
pub mod llm;
pub mod offline;
pub mod pipeline;

pub use offline::OfflineParser;

use grammar::Diagnostic;
use serde::Serialize;
use vocab::{Kind, Scope, Side, Speed, Traversable};

/// One rule as the paper's tuple `(O, d, v, t)` plus its scope, canonical class names.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Tuple {
    /// Canonical class name, or `None` for a robot-wide rule.
    pub object: Option<String>,
    /// The side, if the rule gives one.
    pub side: Option<Side>,
    /// The speed class, if the rule gives one.
    pub speed: Option<Speed>,
    /// The traversability, if the rule states it.
    pub traversable: Option<Traversable>,
    /// Whole task or current situation.
    pub scope: Scope,
    /// What an object the ontology does not know is, when the back end says so; the rule
    /// file then declares it (`class cobblestones: region`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<Kind>,
}

/// One instruction of an instruction file and what became of it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Instruction {
    /// The sentence as written (trimmed).
    pub sentence: String,
    /// `offline` or `online`, from the section header.
    pub scope: Scope,
    /// 1-based line of the instruction in its file.
    pub line: u32,
    /// Byte span of the instruction in its file.
    pub span: grammar::Span,
}

/// The result of parsing one instruction: its rules, or diagnostics saying why not.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SentenceResult {
    /// The instruction.
    pub instruction: Instruction,
    /// Rules extracted from it (empty when it could not be mapped completely).
    pub rules: Vec<Tuple>,
    /// Why rules are missing, or remarks on the ones given. Spans are in the instruction file.
    pub diagnostics: Vec<Diagnostic>,
}

/// A way of turning instructions into rules: the offline parser or an LLM.
pub trait Backend {
    /// Short name for messages, such as `offline` or `llm (qwen-vl-max)`.
    fn name(&self) -> String;
    /// Parses every instruction; one result per instruction, in order.
    fn parse(&mut self, instructions: &[Instruction], ctx: &compiler::model::Context) -> Vec<SentenceResult>;
}
