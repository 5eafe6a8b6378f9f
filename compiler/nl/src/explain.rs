//! `normc explain rules.txt`: sentence -> rule -> layers for an instruction file.

use crate::{SentenceResult, Tuple};
use compiler::explain::explain_program;
use compiler::model::{CheckedRule, Compilation, Source};
use compiler::ontology::normalize;
use compiler::render::severity_word;
use std::fmt::Write as _;

/// Returns, per sentence, the rules it gave (or why none), then the explanation of the generated rules' program.
pub fn explain_sentences(source: &Source, results: &[SentenceResult], generated: &Compilation) -> String {
    let rules: usize = results.iter().map(|r| r.rules.len()).sum();
    let mut out = format!(
        "{}: {} sentence{}, {rules} rule{}\n",
        source.name,
        results.len(),
        plural(results.len()),
        plural(rules)
    );
    for result in results {
        sentence_lines(&mut out, source, result, generated);
    }
    let empty = results.iter().filter(|r| r.rules.is_empty()).count();
    if empty > 0 {
        let _ = writeln!(
            out,
            "\n{empty} sentence{} gave no rule; what follows covers the others",
            plural(empty)
        );
    }
    out.push('\n');
    out.push_str(&explain_program(generated));
    out
}

fn sentence_lines(out: &mut String, source: &Source, result: &SentenceResult, generated: &Compilation) {
    let i = &result.instruction;
    let scope = i.scope.word();
    let _ = writeln!(out, "\n  {}:{}  {scope}  \"{}\"", source.name, i.line, i.sentence);
    if result.rules.is_empty() {
        let _ = writeln!(out, "    -> no rule");
    }
    for tuple in &result.rules {
        let at = generated_rule(generated, tuple, &i.sentence)
            .map(|r| format!("  ({}:{})", generated.source.name, r.line))
            .unwrap_or_default();
        let _ = writeln!(out, "    -> {}{at}", tuple_text(tuple));
    }
    for d in &result.diagnostics {
        let _ = writeln!(out, "    {}[{}]: {}", severity_word(d.severity), d.code, d.message);
    }
}

/// Returns the generated rule of a tuple: same sentence, scope and class.
fn generated_rule<'a>(generated: &'a Compilation, tuple: &Tuple, sentence: &str) -> Option<&'a CheckedRule> {
    let object = tuple.object.as_deref().map(normalize);
    generated.checked.rules.iter().find(|r| {
        r.provenance.as_deref() == Some(sentence) && r.scope == tuple.scope && r.class().map(normalize) == object
    })
}

/// Returns a tuple in the rule language: `online car: side left, speed slow`.
fn tuple_text(tuple: &Tuple) -> String {
    format!("{} {}", tuple.scope, crate::emit::rule_body(tuple))
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}
