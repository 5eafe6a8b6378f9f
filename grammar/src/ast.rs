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
    /// A class the file declares: `class bead curtain: soft obstacle, prompt "bead curtain."`.
    Class(ClassDecl),
    /// A comment on a line of its own, text after `#` without the newline.
    Comment(String),
    /// One or more blank lines between items (the formatter keeps at most one).
    Blank,
}

pub use vocab::{Dimension, Scope, Unit};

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

/// A class declaration: `class name: kind [, prompt "..."]`, saying what an object the
/// ontology does not know is (or giving a known one another prompt).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassDecl {
    /// The class name, words joined by single spaces.
    pub name: Node<String>,
    /// The kind as written, words joined by single spaces (`soft obstacle`); the checker
    /// resolves it.
    pub kind: Node<String>,
    /// The Grounded-SAM-2 prompt, when given.
    pub prompt: Option<Node<String>>,
    /// A comment after the declaration on the same line.
    pub trailing_comment: Option<Node<String>>,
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

impl ParamValue {
    /// Returns the unit of a number, when it has one the language knows.
    pub fn unit(&self) -> Option<Unit> {
        match self {
            ParamValue::Number { unit: Some(u), .. } => Unit::parse(&u.node),
            _ => None,
        }
    }

    /// Returns the number, if the value is one.
    pub fn number(&self) -> Option<f64> {
        match self {
            ParamValue::Number { value, .. } => Some(*value),
            ParamValue::Word(_) => None,
        }
    }
}

impl Target {
    /// Returns the target as written: `robot` or the object name.
    pub fn as_str(&self) -> &str {
        match self {
            Target::Robot => "robot",
            Target::Object(name) => name,
        }
    }
}

impl Item {
    /// Returns the rule, if the item is one.
    pub fn as_rule(&self) -> Option<&Rule> {
        match self {
            Item::Rule(rule) => Some(rule),
            _ => None,
        }
    }

    /// Returns the class declaration, if the item is one.
    pub fn as_class(&self) -> Option<&ClassDecl> {
        match self {
            Item::Class(class) => Some(class),
            _ => None,
        }
    }

    /// Returns the parameter, if the item is one.
    pub fn as_param(&self) -> Option<&Param> {
        match self {
            Item::Param(param) => Some(param),
            _ => None,
        }
    }
}

impl File {
    /// Iterates over the rules in source order, with their item spans.
    pub fn rules(&self) -> impl Iterator<Item = (&Rule, Span)> {
        self.items.iter().filter_map(|i| Some((i.node.as_rule()?, i.span)))
    }

    /// Iterates over the class declarations in source order, with their item spans.
    pub fn classes(&self) -> impl Iterator<Item = (&ClassDecl, Span)> {
        self.items.iter().filter_map(|i| Some((i.node.as_class()?, i.span)))
    }

    /// Iterates over the parameters in source order, with their item spans.
    pub fn params(&self) -> impl Iterator<Item = (&Param, Span)> {
        self.items.iter().filter_map(|i| Some((i.node.as_param()?, i.span)))
    }

    /// Returns a copy with every span set to `0..0`, for comparing trees by content.
    pub fn without_spans(&self) -> File {
        let mut copy = self.clone();
        copy.clear_spans();
        copy
    }

    /// Returns whether two files hold the same items, ignoring where they were written.
    pub fn eq_ignoring_spans(&self, other: &File) -> bool {
        self.without_spans() == other.without_spans()
    }
}

/// Sets every span inside a tree node to `0..0`.
pub trait ClearSpans {
    /// Sets every span inside `self` to `0..0`.
    fn clear_spans(&mut self);
}

impl<T: ClearSpans> ClearSpans for Node<T> {
    fn clear_spans(&mut self) {
        self.span = Span::default();
        self.node.clear_spans();
    }
}

impl<T: ClearSpans> ClearSpans for Option<T> {
    fn clear_spans(&mut self) {
        if let Some(inner) = self {
            inner.clear_spans();
        }
    }
}

impl<T: ClearSpans> ClearSpans for Vec<T> {
    fn clear_spans(&mut self) {
        self.iter_mut().for_each(ClearSpans::clear_spans);
    }
}

impl ClearSpans for String {
    fn clear_spans(&mut self) {}
}

impl ClearSpans for Scope {
    fn clear_spans(&mut self) {}
}

impl ClearSpans for Target {
    fn clear_spans(&mut self) {}
}

impl ClearSpans for File {
    fn clear_spans(&mut self) {
        self.items.clear_spans();
    }
}

impl ClearSpans for Item {
    fn clear_spans(&mut self) {
        match self {
            Item::Rule(rule) => rule.clear_spans(),
            Item::Param(param) => param.clear_spans(),
            Item::Class(class) => class.clear_spans(),
            Item::Comment(_) | Item::Blank => {}
        }
    }
}

impl ClearSpans for Rule {
    fn clear_spans(&mut self) {
        self.scope.clear_spans();
        self.target.clear_spans();
        self.fields.clear_spans();
        self.provenance.clear_spans();
        self.trailing_comment.clear_spans();
    }
}

impl ClearSpans for Field {
    fn clear_spans(&mut self) {
        self.name.clear_spans();
        self.value.clear_spans();
    }
}

impl ClearSpans for ClassDecl {
    fn clear_spans(&mut self) {
        self.name.clear_spans();
        self.kind.clear_spans();
        self.prompt.clear_spans();
        self.trailing_comment.clear_spans();
    }
}

impl ClearSpans for Param {
    fn clear_spans(&mut self) {
        self.name.clear_spans();
        self.value.clear_spans();
        self.trailing_comment.clear_spans();
    }
}

impl ClearSpans for ParamValue {
    fn clear_spans(&mut self) {
        if let ParamValue::Number { unit, .. } = self {
            unit.clear_spans();
        }
    }
}
