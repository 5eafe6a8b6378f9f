//! Judging an answer: render it to rule-language text, compile that like a hand-written
//! file and either accept the rules or collect the problems for a repair round.

use super::answer::{Answer, RawRule};
use super::render;
use crate::Tuple;
use compiler::compile::compile;
use compiler::model::{Compilation, Context, Source};
use grammar::ast::Item;
use grammar::Diagnostic;
use vocab::Scope;

/// What became of one answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// The rules compile; the tuples have canonical names.
    Accepted {
        /// The accepted rules.
        tuples: Vec<Tuple>,
        /// The rule text that was compiled.
        text: String,
    },
    /// The model declined.
    Refused(String),
    /// Something is wrong; `problems` go back to the model, `diagnostics` to the user.
    Problems {
        /// The rule text that was compiled, when the answer got that far.
        text: Option<String>,
        /// One line per problem, for the repair message.
        problems: Vec<String>,
        /// The checker's diagnostics (spans in `text`).
        diagnostics: Vec<Diagnostic>,
        /// The tuples the answer reads as (before checks), for accuracy traces.
        tuples: Vec<Tuple>,
    },
}

impl Verdict {
    /// Returns the tuples the answer carried, accepted or not.
    pub fn tuples(&self) -> Vec<Tuple> {
        match self {
            Verdict::Accepted { tuples, .. } | Verdict::Problems { tuples, .. } => tuples.clone(),
            Verdict::Refused(_) => Vec::new(),
        }
    }
}

/// Judges an answer to `sentence` in `scope`.
pub fn judge(answer: &Answer, sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    match answer {
        Answer::Refusal(reason) => Verdict::Refused(reason.clone()),
        Answer::Unusable(why) => problems(None, vec![why.clone()], Vec::new(), Vec::new()),
        Answer::Rules(rules) if rules.is_empty() => Verdict::Refused("an empty `rules` list and no refusal".into()),
        Answer::Rules(rules) => judge_rules(rules, sentence, scope, ctx),
        Answer::RuleText(text) => judge_text(text, sentence, scope, ctx),
    }
}

fn problems(text: Option<String>, problems: Vec<String>, diagnostics: Vec<Diagnostic>, tuples: Vec<Tuple>) -> Verdict {
    Verdict::Problems {
        text,
        problems,
        diagnostics,
        tuples,
    }
}

fn judge_rules(rules: &[RawRule], sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    let tuples: Vec<Tuple> = rules
        .iter()
        .map(|r| render::tuple_as_given(r, &ctx.ontology, scope))
        .collect();
    let empty: Vec<String> = rules
        .iter()
        .zip(&tuples)
        .filter(|(r, _)| r.is_empty())
        .map(|(_, t)| {
            format!(
                "the rule for `{}` sets no field",
                t.object.as_deref().unwrap_or("robot")
            )
        })
        .collect();
    if !empty.is_empty() {
        return problems(None, empty, Vec::new(), tuples);
    }
    let text: String = rules
        .iter()
        .map(|r| render::raw_rule_line(r, &ctx.ontology, scope, sentence) + "\n")
        .collect();
    let compilation = compile(&Source::new("<model answer>", text.clone()), ctx);
    finish(compilation, text, scope, tuples)
}

fn judge_text(answer: &str, sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    let source = Source::new("<model answer>", format!("{}\n", answer.trim()));
    let compilation = compile(&source, ctx);
    let params = compilation.file.items.iter().any(|i| matches!(i.node, Item::Param(_)));
    if params {
        let p = vec!["the answer sets parameters; give only rules".to_string()];
        return problems(Some(source.text), p, Vec::new(), Vec::new());
    }
    let tuples: Vec<Tuple> = compilation
        .checked
        .rules
        .iter()
        .map(|r| render::tuple_of_checked(r, scope))
        .collect();
    if compilation.has_errors() || tuples.is_empty() {
        return finish(compilation, source.text, scope, tuples);
    }
    // Re-render in the instruction's scope with its sentence as provenance, and check that.
    let text: String = tuples.iter().map(|t| render::rule_line(t, sentence) + "\n").collect();
    finish(
        compile(&Source::new("<model answer>", text.clone()), ctx),
        text,
        scope,
        tuples,
    )
}

fn finish(compilation: Compilation, text: String, scope: Scope, tuples: Vec<Tuple>) -> Verdict {
    let errors: Vec<Diagnostic> = compilation
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .cloned()
        .collect();
    if errors.is_empty() && !compilation.checked.rules.is_empty() {
        let tuples = compilation
            .checked
            .rules
            .iter()
            .map(|r| render::tuple_of_checked(r, scope))
            .collect();
        return Verdict::Accepted { tuples, text };
    }
    let mut lines: Vec<String> = errors.iter().map(|d| describe(d, &compilation.source)).collect();
    if lines.is_empty() {
        lines.push("the answer contains no rule".to_string());
    }
    problems(Some(text), lines, errors, tuples)
}

/// Describes a diagnostic for the model: the offending line, the code, message and help.
fn describe(diagnostic: &Diagnostic, source: &Source) -> String {
    let line = diagnostic.primary_span().map(|s| {
        let (line, _) = source.line_col(s.start);
        source
            .text
            .lines()
            .nth(line.saturating_sub(1) as usize)
            .unwrap_or("")
            .trim()
            .to_string()
    });
    let mut text = format!("{}: {}", diagnostic.code, diagnostic.message);
    if let Some(help) = &diagnostic.help {
        text.push_str(&format!(" ({help})"));
    }
    if let Some(line) = line.filter(|l| !l.is_empty()) {
        text.push_str(&format!(" in `{line}`"));
    }
    text
}
