//! The normnav rule language: lexer, parser, syntax tree with spans and formatter.
//!
//! This crate is pure: text goes in, a tree and diagnostics come out. Name
//! resolution, type checks and lowering live in the compiler crate.

pub mod ast;
pub mod diag;
pub mod format;
pub mod lexer;
pub mod parser;

pub use ast::{File, Node, Span};
pub use diag::{Diagnostic, Label, Severity};
pub use parser::{parse, Parsed};
