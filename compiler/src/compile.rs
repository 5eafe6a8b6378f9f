//! The compile pipeline: parse, check, lint and, when there is no error, lower.
//!
//! Diagnostics of every stage are collected (never fail-fast) and sorted by the
//! start of their primary span; the program is produced only when none is an error.

use crate::check::check;
use crate::lints::{self, LintInput};
use crate::lower::lower;
use crate::model::{Compilation, Context, Source};
use grammar::{Diagnostic, File};

/// Parses, checks, lints and lowers a source.
pub fn compile(source: &Source, ctx: &Context) -> Compilation {
    let parsed = grammar::parse(&source.text);
    compile_parsed(source, parsed.file, parsed.diagnostics, ctx)
}

/// Checks, lints and lowers an already parsed file, keeping the parser's diagnostics.
pub fn compile_parsed(source: &Source, file: File, parse_diagnostics: Vec<Diagnostic>, ctx: &Context) -> Compilation {
    // The file's class declarations extend the ontology before anything is resolved.
    let (ontology, declare_diagnostics) = crate::check::classes::declare(&file, &ctx.ontology);
    let declared = Context {
        ontology,
        options: ctx.options.clone(),
    };
    let ctx = &declared;
    let (checked, check_diagnostics) = check(&file, source, ctx);
    let mut diagnostics = parse_diagnostics;
    diagnostics.extend(declare_diagnostics);
    diagnostics.extend(check_diagnostics);
    let input = LintInput {
        file: &file,
        checked: &checked,
        source,
        ctx,
    };
    diagnostics.extend(lints::run(&input));
    sort_diagnostics(&mut diagnostics);
    let errors = diagnostics.iter().any(Diagnostic::is_error);
    let program = (!errors).then(|| lower(&checked, source, ctx));
    Compilation {
        source: source.clone(),
        file,
        checked,
        program,
        diagnostics,
    }
}

/// Sorts diagnostics by primary span start (stable: equal positions keep stage order).
pub fn sort_diagnostics(diagnostics: &mut [Diagnostic]) {
    diagnostics.sort_by_key(|d| d.primary_span().map_or((usize::MAX, usize::MAX), |s| (s.start, s.end)));
}
