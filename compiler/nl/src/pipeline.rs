//! The natural-language pipeline: an instruction file goes through a back end, the
//! rules it gives are rendered as a rule file and compiled like a hand-written one,
//! and every diagnostic of that generated file is mapped back onto the sentence it
//! came from (so the safety error S201 on `drive through the pedestrians` points at
//! that sentence in the instruction file, and the sentence keeps no rule).

use crate::emit::{self, Dsl};
use crate::instructions::{self, InstructionFile};
use crate::{Backend, SentenceResult};
use compiler::compile::{compile, sort_diagnostics};
use compiler::model::{Compilation, Context, Source};
use grammar::{Diagnostic, Label, Span};

/// Everything the pipeline produced for one instruction file.
#[derive(Debug, Clone)]
pub struct Output {
    /// One result per instruction, with the checker's diagnostics attached; a sentence
    /// whose rules the checker refused keeps no rule.
    pub results: Vec<SentenceResult>,
    /// The generated rule file, as compiled.
    pub dsl: Dsl,
    /// The compilation of the generated rule file (spans in [`Dsl::text`]).
    pub compilation: Compilation,
    /// Every diagnostic in instruction-file coordinates, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
}

impl Output {
    /// Returns whether any diagnostic (of the file, a sentence or the checker) is an error.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }

    /// Returns the rule file of what the checker accepted: a sentence whose rules it refused
    /// (S201 on `drive through the pedestrians`) becomes a comment naming the codes, never a
    /// live rule line.
    pub fn accepted_dsl(&self) -> String {
        emit::dsl(&self.results).text
    }

    /// Returns the layer program, only when nothing anywhere is an error.
    pub fn program(&self) -> Option<&runtime::Program> {
        if self.has_errors() {
            return None;
        }
        self.compilation.program.as_ref()
    }
}

/// Splits, parses and compiles an instruction file.
pub fn run(source: &Source, backend: &mut dyn Backend, ctx: &Context) -> Output {
    run_split(source, instructions::split(&source.text), backend, ctx)
}

/// Parses and compiles instructions already split from `source`.
pub fn run_split(source: &Source, file: InstructionFile, backend: &mut dyn Backend, ctx: &Context) -> Output {
    let mut results = backend.parse(&file.instructions, ctx);
    forget_known_kinds(&mut results, ctx);
    let dsl = emit::dsl(&results);
    let generated = Source::new(format!("{} (generated rules)", source.name), dsl.text.clone());
    let compilation = compile(&generated, ctx);
    let loose = attach(&mut results, &dsl, &compilation.diagnostics);
    let mut diagnostics = file.diagnostics;
    diagnostics.extend(results.iter().flat_map(|r| r.diagnostics.iter().cloned()));
    diagnostics.extend(loose);
    sort_diagnostics(&mut diagnostics);
    Output {
        results,
        dsl,
        compilation,
        diagnostics,
    }
}

/// Returns the safety errors (S2xx) the checker gives the rules of `reading`, in
/// instruction-file coordinates: a reading that gives no rules of its own (a clause naming
/// two objects), or the offline reading beside a model's answer.
pub(crate) fn safety_errors(reading: SentenceResult, ctx: &Context) -> Vec<Diagnostic> {
    let mut results = vec![reading];
    forget_known_kinds(&mut results, ctx);
    let dsl = emit::dsl(&results);
    let generated = Source::new("a reading (generated rules)".to_string(), dsl.text.clone());
    let compilation = compile(&generated, ctx);
    attach(&mut results, &dsl, &compilation.diagnostics);
    results
        .into_iter()
        .flat_map(|r| r.diagnostics)
        .filter(|d| d.is_error() && d.code.starts_with('S'))
        .collect()
}

/// Drops the kind a back end gave an object the ontology knows: the ontology's holds, and
/// only unknown objects are declared.
fn forget_known_kinds(results: &mut [SentenceResult], ctx: &Context) {
    for tuple in results.iter_mut().flat_map(|r| r.rules.iter_mut()) {
        if tuple
            .object
            .as_deref()
            .is_some_and(|o| ctx.ontology.resolve(o).is_some())
        {
            tuple.kind = None;
        }
    }
}

/// Moves each checker diagnostic onto its sentence; returns those that belong to no sentence.
fn attach(results: &mut [SentenceResult], dsl: &Dsl, diagnostics: &[Diagnostic]) -> Vec<Diagnostic> {
    let mut loose = Vec::new();
    let mut refused = vec![false; results.len()];
    for d in diagnostics {
        let at = d.primary_span().map_or(usize::MAX, |s| s.start);
        let target = dsl.result_at(at).and_then(|i| results.get_mut(i).map(|r| (i, r)));
        match target {
            Some((i, result)) => {
                let rule = rule_text(dsl, at);
                result.diagnostics.push(relabel(d, result.instruction.span, Some(rule)));
                if d.is_error() {
                    if let Some(flag) = refused.get_mut(i) {
                        *flag = true;
                    }
                }
            }
            None => loose.push(relabel(d, Span::new(0, 0), None)),
        }
    }
    for (result, refused) in results.iter_mut().zip(refused) {
        if refused {
            result.rules.clear();
        }
    }
    loose
}

fn rule_text(dsl: &Dsl, offset: usize) -> &str {
    dsl.origin_at(offset)
        .and_then(|o| dsl.text.get(o.span.start..o.span.end))
        .unwrap_or("")
}

/// Points a diagnostic of the generated file at a span of the instruction file.
fn relabel(d: &Diagnostic, span: Span, rule: Option<&str>) -> Diagnostic {
    let message = d.labels.first().map_or_else(String::new, |l| l.message.clone());
    let origin = match rule {
        Some(rule) => format!("in the generated rule `{rule}`"),
        None => "in the generated rule file".to_string(),
    };
    let help = match &d.help {
        Some(h) => format!("{h} ({origin})"),
        None => origin,
    };
    Diagnostic {
        code: d.code,
        severity: d.severity,
        message: d.message.clone(),
        labels: vec![Label { span, message }],
        help: Some(help),
    }
}
