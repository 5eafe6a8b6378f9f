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

/// The value of [`Program::format`].
pub const PROGRAM_FORMAT: &str = "normnav-layer-program";
/// The schema version this runtime executes.
pub const PROGRAM_VERSION: u32 = 1;
/// The largest robot radius a program may set, in metres: the planning space inflates
/// every lethal cell by it, so its cost grows with its square.
pub const MAX_ROBOT_RADIUS_M: f64 = 20.0;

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

/// Which reading of the paper the layers follow (see the costmap conventions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The project's safe reading (the default).
    #[default]
    Default,
    /// The paper's equations to the letter.
    Paper,
}

/// Global parameters of a program, SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Gradient exponent of the directional layer, > 0.
    pub alpha: f64,
    /// Margin in metres added around non-traversable boxes with a side rule, >= 0.
    pub margin_m: f64,
    /// Mean geometric cost above which an object is inferred non-traversable.
    pub tau: f64,
    /// Lowest behavioural cost, 0..=255.
    pub c_min: f64,
    /// Highest behavioural cost, 0..=255, greater than `c_min`.
    pub c_max: f64,
    /// Target speed for `slow`, m/s.
    pub speed_slow_mps: f64,
    /// Target speed for `normal`, m/s.
    pub speed_normal_mps: f64,
    /// Target speed for `fast`, m/s.
    pub speed_fast_mps: f64,
    /// The platform's maximum translational speed, m/s.
    pub max_speed_mps: f64,
    /// Lowest point height counted as an obstacle, m (exclusive).
    pub z_min_m: f64,
    /// Highest point height counted as an obstacle, m (exclusive).
    pub h_max_m: f64,
    /// Robot inscribed radius used for the planning-space inflation, m.
    pub robot_radius_m: f64,
    /// Which reading of the paper to follow.
    pub mode: Mode,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            alpha: 3.0,
            margin_m: 1.0,
            tau: 150.0,
            c_min: 0.0,
            c_max: 255.0,
            speed_slow_mps: 0.3,
            speed_normal_mps: 0.8,
            speed_fast_mps: 1.5,
            max_speed_mps: 1.5,
            z_min_m: 0.05,
            h_max_m: 1.2,
            robot_radius_m: 0.35,
            mode: Mode::Default,
        }
    }
}

/// The kind of an object class, from the ontology.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectKind {
    /// A ground region such as road or grass.
    Region,
    /// Seen by LiDAR but passable: curtain, tall grass.
    SoftObstacle,
    /// Never passable: car, wall.
    SolidObstacle,
    /// A moving agent such as a pedestrian.
    Agent,
}

/// The classes to ground and the text prompt that grounds them all.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vocabulary {
    /// Grounded-SAM-2 prompt for the whole program, e.g. `"car. grass. curtain."`.
    pub prompt: String,
    /// One entry per class the program mentions, sorted by name.
    pub classes: Vec<VocabularyEntry>,
}

/// One grounded class: its canonical name, prompt and the labels that mean it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VocabularyEntry {
    /// Canonical class name, as in the ontology.
    pub name: String,
    /// The class's kind.
    pub kind: ObjectKind,
    /// Grounded-SAM-2 text prompt: lower case, dot-terminated.
    pub prompt: String,
    /// Detector labels that resolve to this class (synonyms and plurals), sorted.
    pub labels: Vec<String>,
}

/// Whether a rule file holds for the whole task or is situational.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scope {
    /// Holds for the whole task.
    Offline,
    /// Situational; overrides offline on the same object and field.
    Online,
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

/// Side of an object the robot keeps to, in its direction of travel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Keep to the left.
    Left,
    /// Keep to the right.
    Right,
    /// Keep to the middle.
    Middle,
}

/// A speed class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Speed {
    /// `c_min` in the velocity layer.
    Slow,
    /// `floor(mid)` in the velocity layer.
    Normal,
    /// `c_max` in the velocity layer.
    Fast,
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

/// When the directional box is enlarged by the margin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Enlarge {
    /// When the object is non-traversable, stated or inferred (the paper's rule).
    IfNonTraversable,
    /// Never (stated traversable).
    Never,
    /// Always (stated non-traversable).
    Always,
}

/// The directional-layer operation of an object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectionalOp {
    /// Preferred side.
    pub side: Side,
    /// Cost at the left boundary (the paper's table).
    pub c1: f64,
    /// Cost at the midpoint.
    pub c2: f64,
    /// Cost at the right boundary.
    pub c3: f64,
    /// Gradient exponent.
    pub alpha: f64,
    /// Which reading of the gradient.
    pub mode: Mode,
    /// When the box is enlarged by `margin_m`.
    pub enlarge: Enlarge,
    /// The rule that set the side.
    pub origin: Origin,
}

impl DirectionalOp {
    /// Creates the operation for a side with the boundary costs of the paper's table and the program's alpha and mode.
    pub fn new(side: Side, params: &Params, enlarge: Enlarge, origin: Origin) -> Self {
        let (c1, c2, c3) = crate::gradient::boundary_costs(side, params.c_min, params.c_max);
        let (alpha, mode) = (params.alpha, params.mode);
        Self {
            side,
            c1,
            c2,
            c3,
            alpha,
            mode,
            enlarge,
            origin,
        }
    }
}

/// The velocity-layer operation of an object or of the robot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VelocityOp {
    /// Speed class.
    pub speed: Speed,
    /// Value written in the velocity layer (0..=255).
    pub cost: u8,
    /// Target translational speed, m/s.
    pub target_mps: f64,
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
    pub kind: ObjectKind,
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
            Self::Version(v) => write!(
                f,
                "layer program version {v} is not supported: this runtime executes version {PROGRAM_VERSION}; recompile the rules with a matching normc"
            ),
            Self::Invalid(m) => write!(f, "invalid layer program: {m}"),
        }
    }
}

impl std::error::Error for ProgramError {}
