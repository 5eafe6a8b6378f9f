//! The checked representation of a rule file, shared by the checker, the lints,
//! `explain`, lowering and the natural-language front end.
//!
//! The checker (`check`) turns a syntax tree into [`Checked`]; lints read it;
//! lowering turns it into a [`runtime::Program`]. Every value keeps the span it
//! came from so later stages can point at the source.

use crate::ontology::Ontology;
use grammar::{Diagnostic, Span};
use std::sync::OnceLock;
pub use vocab::{Field, FieldValue};
use vocab::{Kind, Mode, Params, Scope, Side, Speed, Traversable};

/// A source file given to the compiler.
#[derive(Clone)]
pub struct Source {
    /// Name as given on the command line (`-` for standard input).
    pub name: String,
    /// The whole text.
    pub text: String,
    /// Where each line starts, built on the first position asked for.
    lines: OnceLock<LineIndex>,
}

impl Source {
    /// Creates a source from a name and its text.
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            text: text.into(),
            lines: OnceLock::new(),
        }
    }

    /// Returns the line index of the text (built once).
    pub fn lines(&self) -> &LineIndex {
        self.lines.get_or_init(|| LineIndex::new(&self.text))
    }

    /// Returns the 1-based line and column (in characters) of a byte offset.
    ///
    /// Lines end with LF, CR LF or a lone CR, as the parser reads them. The line comes from
    /// the index by bisection, so positions of many diagnostics cost no rescan of the file.
    pub fn line_col(&self, offset: usize) -> (u32, u32) {
        let offset = floor_char_boundary(&self.text, offset);
        let line = self.lines().line_of(offset);
        let start = self.lines().start(line).unwrap_or(0).min(offset);
        let before = self.text.get(start..offset).unwrap_or("");
        let col = if before.is_ascii() {
            before.len()
        } else {
            before.chars().count()
        };
        (saturating_u32(line + 1), saturating_u32(col + 1))
    }

    /// Returns the text of a span, or an empty string when it is not inside the source.
    pub fn slice(&self, span: Span) -> &str {
        self.text.get(span.start..span.end).unwrap_or("")
    }
}

impl PartialEq for Source {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name && self.text == other.text
    }
}

impl Eq for Source {}

impl std::fmt::Debug for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Source")
            .field("name", &self.name)
            .field("text", &self.text)
            .finish()
    }
}

fn saturating_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

/// The byte offset where each line of a text starts (lines end with LF, CR LF or a lone CR).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    /// Indexes a text.
    pub fn new(text: &str) -> Self {
        let mut starts = vec![0];
        let mut offset = 0;
        for (line, ending) in grammar::parser::lines(text) {
            offset += line.len() + ending.len();
            if !ending.is_empty() {
                starts.push(offset);
            }
        }
        Self { starts }
    }

    /// Returns the 0-based line holding a byte offset (the last line past the end), in
    /// logarithmic time.
    pub fn line_of(&self, offset: usize) -> usize {
        self.starts.partition_point(|s| *s <= offset).saturating_sub(1)
    }

    /// Returns where a 0-based line starts, or `None` past the last line.
    pub fn start(&self, line: usize) -> Option<usize> {
        self.starts.get(line).copied()
    }

    /// Returns the number of lines (a text ending with a line end has an empty last line).
    pub fn len(&self) -> usize {
        self.starts.len()
    }

    /// Returns whether the index is empty (never: a text has at least one line).
    pub fn is_empty(&self) -> bool {
        self.starts.is_empty()
    }
}

fn floor_char_boundary(text: &str, offset: usize) -> usize {
    let mut o = offset.min(text.len());
    while o > 0 && !text.is_char_boundary(o) {
        o -= 1;
    }
    o
}

/// Compiler settings that come from the command line.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Unknown objects are errors instead of warnings.
    pub strict: bool,
    /// Overrides the program's `mode` parameter (`--mode paper`).
    pub mode: Option<Mode>,
}

/// What a checked rule is about.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetRef {
    /// A robot-wide rule.
    Robot,
    /// An object class.
    Class {
        /// Canonical class name (the written name, normalised, when unknown).
        name: String,
        /// Kind from the ontology (`SolidObstacle` for unknown classes: the safe default).
        kind: Kind,
        /// Whether the ontology knows the class.
        known: bool,
    },
}

/// A typed value with the span it was written at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spanned<T> {
    /// The value.
    pub value: T,
    /// Where it was written (the field, name and value).
    pub span: Span,
}

/// One rule after resolution and type checks.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedRule {
    /// Index of the rule's item in the file.
    pub item: usize,
    /// Span of the whole rule.
    pub span: Span,
    /// 1-based line of the rule.
    pub line: u32,
    /// The rule's text as written.
    pub text: String,
    /// Scope (offline when omitted).
    pub scope: Scope,
    /// Resolved target.
    pub target: TargetRef,
    /// Span of the target as written.
    pub target_span: Span,
    /// Side, when given and well-typed.
    pub side: Option<Spanned<Side>>,
    /// Speed, when given and well-typed.
    pub speed: Option<Spanned<Speed>>,
    /// Traversability, when given and well-typed.
    pub traversable: Option<Spanned<Traversable>>,
    /// The sentence the rule came from.
    pub provenance: Option<String>,
}

impl CheckedRule {
    /// Returns the class name, or `None` for a robot-wide rule.
    pub fn class(&self) -> Option<&str> {
        match &self.target {
            TargetRef::Robot => None,
            TargetRef::Class { name, .. } => Some(name),
        }
    }

    /// Returns the well-typed fields with their spans, in canonical order (side, speed, traversable).
    pub fn fields(&self) -> impl Iterator<Item = (FieldValue, Span)> + use<> {
        let side = self.side.map(|s| (FieldValue::Side(s.value), s.span));
        let speed = self.speed.map(|s| (FieldValue::Speed(s.value), s.span));
        let traversable = self.traversable.map(|s| (FieldValue::Traversable(s.value), s.span));
        [side, speed, traversable].into_iter().flatten()
    }

    /// Returns the value and span of one field, when given and well-typed.
    pub fn field(&self, field: Field) -> Option<(FieldValue, Span)> {
        self.fields().find(|(v, _)| v.field() == field)
    }
}

/// A parameter as set in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamSetting {
    /// Canonical parameter name (`alpha`, `speed.slow`, ...).
    pub name: String,
    /// Span of the whole `param` line.
    pub span: Span,
    /// Span of the value (and unit).
    pub value_span: Span,
}

/// A rule file after resolution and type checks.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Checked {
    /// Effective parameters (defaults where the file sets none).
    pub params: Params,
    /// Parameters the file sets, in source order.
    pub settings: Vec<ParamSetting>,
    /// Rules that resolved and type-checked, in source order (with their errors reported).
    pub rules: Vec<CheckedRule>,
    /// Online fields that override offline ones, per (target, field), sorted by target then field.
    pub overrides: Vec<Override>,
}

/// An online field overriding offline ones on the same target and field.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Override {
    /// Class name, or `None` for the robot-wide rule.
    pub class: Option<String>,
    /// The overridden field.
    pub field: Field,
    /// Index in [`Checked::rules`] of the online rule whose value holds.
    pub online: usize,
    /// Indices in [`Checked::rules`] of the offline rules it overrides, in source order.
    pub offline: Vec<usize>,
}

/// Everything the compiler found out about one source.
#[derive(Debug, Clone)]
pub struct Compilation {
    /// The source.
    pub source: Source,
    /// The syntax tree (possibly partial when the parser recovered from errors).
    pub file: grammar::File,
    /// The checked file.
    pub checked: Checked,
    /// The lowered program, when there is no error.
    pub program: Option<runtime::Program>,
    /// Every diagnostic, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
}

impl Compilation {
    /// Returns whether any diagnostic is an error.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Everything a compile needs besides the source.
#[derive(Debug, Clone)]
pub struct Context {
    /// The object ontology.
    pub ontology: Ontology,
    /// Command-line settings.
    pub options: Options,
}

impl Context {
    /// The embedded ontology with the default options.
    pub fn embedded() -> Self {
        Self {
            ontology: Ontology::embedded(),
            options: Options::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_end_with_lf_cr_lf_or_a_lone_cr() {
        let s = Source::new("t", "ab\ncd\r\n\rx");
        assert_eq!(s.line_col(0), (1, 1));
        assert_eq!(s.line_col(2), (1, 3));
        assert_eq!(s.line_col(3), (2, 1));
        assert_eq!(s.line_col(7), (3, 1));
        assert_eq!(s.line_col(8), (4, 1));
        assert_eq!(s.line_col(100), (4, 2));
        assert_eq!(
            Source::new("t", "草坪\nx").line_col(6),
            (1, 3),
            "columns count characters"
        );
    }
}
