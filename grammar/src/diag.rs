//! Diagnostics shared by every stage of the toolchain.
//!
//! The parser emits them here; the compiler adds its own and renders all of them
//! (human, plain or JSON). Messages are lowercase, quote user input in backticks and
//! keep detail in `help` and labels.

use crate::ast::Span;
use serde::Serialize;

/// How serious a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Information that needs no action.
    Note,
    /// Something suspicious that does not stop compilation.
    Warning,
    /// Something that stops compilation.
    Error,
}

/// A labelled span inside the source a diagnostic points at.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Label {
    /// Bytes the label underlines.
    pub span: Span,
    /// Text printed next to the underline.
    pub message: String,
}

/// One problem found in a source file, with a stable code.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Diagnostic {
    /// Stable code such as `P002`; `normc explain CODE` documents it.
    pub code: &'static str,
    /// How serious it is.
    pub severity: Severity,
    /// One lowercase sentence, user input in backticks.
    pub message: String,
    /// The primary label comes first.
    pub labels: Vec<Label>,
    /// Extra advice, such as a did-you-mean.
    pub help: Option<String>,
}

impl Diagnostic {
    /// Creates an error with a primary label.
    pub fn error(code: &'static str, message: impl Into<String>, span: Span, label: impl Into<String>) -> Self {
        Self::new(code, Severity::Error, message, span, label)
    }

    /// Creates a warning with a primary label.
    pub fn warning(code: &'static str, message: impl Into<String>, span: Span, label: impl Into<String>) -> Self {
        Self::new(code, Severity::Warning, message, span, label)
    }

    /// Creates a diagnostic of any severity with a primary label.
    pub fn new(
        code: &'static str,
        severity: Severity,
        message: impl Into<String>,
        span: Span,
        label: impl Into<String>,
    ) -> Self {
        let labels = vec![Label {
            span,
            message: label.into(),
        }];
        Self {
            code,
            severity,
            message: message.into(),
            labels,
            help: None,
        }
    }

    /// Adds help text.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Adds a secondary label.
    pub fn with_label(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    /// Returns the primary span, if any label exists.
    pub fn primary_span(&self) -> Option<Span> {
        self.labels.first().map(|l| l.span)
    }

    /// Returns whether this diagnostic is an error.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}
