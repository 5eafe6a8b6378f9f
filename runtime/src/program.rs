//! The layer program: the versioned, serialisable contract between `normc` and the runtime.
//!
//! The compiler lowers a checked rule file into a [`Program`]; the runtime loads it
//! (JSON or YAML), checks its format and version, validates it, and executes it every
//! tick. The runtime owns this schema; the compiler only produces it.
//!
//! Serialisation is deterministic: fields are structs (never hash maps) and objects
//! are kept in the order the compiler sorted them, so identical input gives
//! byte-identical output.

use serde::{Deserialize, Serialize};
use std::fmt;

pub use vocab::params::MAX_ROBOT_RADIUS_M;
pub use vocab::{Kind, Mode, Params, Scope, Side, Speed};

/// The value of [`Program::format`].
pub const PROGRAM_FORMAT: &str = "normnav-layer-program";
/// The schema version this runtime executes.
///
/// Version 2 holds facts only (side, speed class, stated traversability, kinds and
/// provenance); version 1 also stored costs and target speeds derived from the
/// parameters, which the runtime recomputed anyway.
pub const PROGRAM_VERSION: u32 = 2;

/// A compiled set of behavioural rules, ready to run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Program {
    /// Always [`PROGRAM_FORMAT`].
    pub format: String,
    /// Schema version, [`PROGRAM_VERSION`] for this runtime.
    pub version: u32,
    /// Global parameters, every one resolved to a number in SI units.
    pub params: Params,
    /// The object classes the program needs grounded.
    pub vocabulary: Vocabulary,
    /// Per object class, the layer operations it writes.
    pub objects: Vec<ObjectRule>,
    /// Robot-wide rules (no object).
    pub robot: RobotRule,
}

/// The classes a detector may report, and the text prompt that grounds them.
///
/// It holds every class a rule names, and every solid obstacle and agent of the ontology
/// (with the people floor, `vocab::people`): a detected solid obstacle or agent is lethal
/// in the default mode even when no rule names it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vocabulary {
    /// Grounded-SAM-2 prompt, e.g. `"car. grass. person."`: the classes the rules name and
    /// the people the detector is always asked for.
    pub prompt: String,
    /// One entry per class, sorted by name.
    pub classes: Vec<VocabularyEntry>,
}

/// One grounded class: its canonical name, prompt and the labels that mean it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VocabularyEntry {
    /// Canonical class name, as in the ontology.
    pub name: String,
    /// The class's kind.
    pub kind: Kind,
    /// Grounded-SAM-2 text prompt: lower case, dot-terminated.
    pub prompt: String,
    /// Detector labels that resolve to this class (synonyms and plurals), sorted.
    pub labels: Vec<String>,
    /// Whether a rule of the program names the class (else it is here for its kind).
    pub named: bool,
}

/// Where one field of a rule came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Origin {
    /// Scope of the rule that set the field.
    pub scope: Scope,
    /// Source file as given to the compiler (`-` for standard input).
    pub file: String,
    /// 1-based line of the rule.
    pub line: u32,
    /// The rule's text as written.
    pub rule: String,
    /// The natural-language sentence it came from, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sentence: Option<String>,
    /// Offline rules this online rule overrides on the same field.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub overrides: Vec<Origin>,
}

/// The semantic-layer operation of an object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "traversable", rename_all = "snake_case", deny_unknown_fields)]
pub enum SemanticOp {
    /// No rule states it: infer from the mean geometric cost against `tau`.
    Infer,
    /// A rule states it.
    Stated {
        /// The stated traversability.
        value: bool,
        /// The rule that stated it.
        origin: Origin,
    },
}

/// The directional-layer operation of an object.
///
/// The box is enlarged by the margin when the object is non-traversable at the tick
/// (stated, inferred, or by its kind), so the program states only the side; the costs
/// come from `gradient` with the tick's parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectionalOp {
    /// Preferred side.
    pub side: Side,
    /// The rule that set the side.
    pub origin: Origin,
}

/// The velocity-layer operation of an object or of the robot.
///
/// The layer value and the target speed come from `velocity::speed_cost` and
/// `velocity::speed_mps` with the tick's parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VelocityOp {
    /// Speed class.
    pub speed: Speed,
    /// The rule that set the speed.
    pub origin: Origin,
}

/// The effective rule of one object class after online rules override offline ones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectRule {
    /// Canonical class name (an entry of the vocabulary).
    pub class: String,
    /// The class's kind.
    pub kind: Kind,
    /// Semantic layer.
    pub semantic: SemanticOp,
    /// Directional layer, when a side is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub directional: Option<DirectionalOp>,
    /// Velocity layer, when a speed is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<VelocityOp>,
}

/// Rules about the robot itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RobotRule {
    /// Default speed for the whole task where no object rule applies.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<VelocityOp>,
}

/// Why a program cannot be loaded.
#[derive(Debug, Clone, PartialEq)]
pub enum ProgramError {
    /// The text is not JSON or YAML of the right shape.
    Syntax(String),
    /// `format` is not [`PROGRAM_FORMAT`].
    Format(String),
    /// `version` is not [`PROGRAM_VERSION`].
    Version(u32),
    /// The program is well-formed but breaks an invariant.
    Invalid(String),
}

impl fmt::Display for ProgramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax(m) => write!(f, "not a layer program: {m}"),
            Self::Format(s) => write!(f, "not a layer program: format is `{s}`, expected `{PROGRAM_FORMAT}`"),
            Self::Version(1) => write!(
                f,
                "layer program version 1 is not supported: this runtime executes version {PROGRAM_VERSION}, which stores \
                 facts (sides, speed classes) instead of derived costs; recompile the rules with this normc \
                 (`normc compile RULES -o PROGRAM.json`)"
            ),
            Self::Version(v) => write!(
                f,
                "layer program version {v} is not supported: this runtime executes version {PROGRAM_VERSION}; recompile the rules with a matching normc"
            ),
            Self::Invalid(m) => write!(f, "invalid layer program: {m}"),
        }
    }
}

impl std::error::Error for ProgramError {}
