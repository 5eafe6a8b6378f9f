//! The syntax tree of a rule file. Every node carries its byte span.
//!
//! The tree is deliberately untyped where the checker should speak: field names,
//! field values and parameter names are kept as written, so that the compiler can
//! say "expected `left`, `right` or `middle`, found `fast`" with the exact span.
//! Comments and blank lines are items too, so the formatter can keep them.

use serde::Serialize;

/// A half-open byte range `[start, end)` into the source text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, PartialOrd, Ord)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// Creates a span from two byte offsets.
    pub fn new(start: usize, end: usize) -> Self {
        Self { start, end }
    }

    /// Returns the smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// Returns the number of bytes covered.
    pub fn len(self) -> usize {
        self.end.saturating_sub(self.start)
    }

    /// Returns whether the span covers no byte.
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// A tree node with the span it was parsed from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Node<T> {
    /// The node itself.
    pub node: T,
    /// Where it was written.
    pub span: Span,
}

impl<T> Node<T> {
    /// Wraps a value with its span.
    pub fn new(node: T, span: Span) -> Self {
        Self { node, span }
    }
}

/// A whole rule file.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct File {
    /// Items in source order.
    pub items: Vec<Node<Item>>,
}

/// One top-level line (or block) of a rule file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Item {
    /// A behavioural rule.
    Rule(Rule),
    /// A global parameter such as `param alpha = 3.0`.
    Param(Param),
    /// A comment on a line of its own, text after `#` without the newline.
    Comment(String),
    /// One or more blank lines between items (the formatter keeps at most one).
    Blank,
}

/// Whether a rule holds for the whole task or only in the current situation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Scope {
    /// Holds for the whole task (the default).
    Offline,
    /// Situational; overrides offline rules on the same object and field.
    Online,
}

/// What a rule is about.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub enum Target {
    /// The robot itself (a robot-wide rule with no object).
    Robot,
    /// An object class as written, words joined by single spaces (`manhole cover`).
    Object(String),
}

/// A behavioural rule: `[scope] target: field, field ... [from "sentence"]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rule {
    /// Scope keyword as written, `None` when omitted (offline).
    pub scope: Option<Node<Scope>>,
    /// The object or `robot`.
    pub target: Node<Target>,
    /// Fields in source order, possibly repeated (the checker reports that).
    pub fields: Vec<Node<Field>>,
    /// The natural-language sentence the rule came from.
    pub provenance: Option<Node<String>>,
    /// A comment after the rule on the same line.
    pub trailing_comment: Option<Node<String>>,
}

/// One `name value` pair of a rule, kept as written.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Field {
    /// Field name such as `side`.
    pub name: Node<String>,
    /// Field value such as `left`.
    pub value: Node<String>,
}

/// A global parameter: `param name = value [unit]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Param {
    /// Dotted name such as `alpha` or `speed.slow`.
    pub name: Node<String>,
    /// The value as written.
    pub value: Node<ParamValue>,
    /// A comment after the parameter on the same line.
    pub trailing_comment: Option<Node<String>>,
}

/// The value of a parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum ParamValue {
    /// A number with an optional unit such as `m` or `m/s`.
    Number {
        /// The parsed value.
        value: f64,
        /// The digits as written, so the formatter reprints them unchanged.
        text: String,
        /// The unit as written.
        unit: Option<Node<String>>,
    },
    /// A word such as `paper` (for `param mode = paper`).
    Word(String),
}
