//! Diagnostics of the offline parser (codes T402-T410), pointing at the instruction.

use super::lexicon::Lexicon;
use super::meaning::{Problem, Word};
use super::tokens::Token;
use crate::instructions::sub_span;
use crate::Instruction;
use compiler::ontology::Ontology;
use grammar::{Diagnostic, Severity};

/// Returns the diagnostics for a sentence that gave no rule.
/// The code of a clause naming several objects (`Problem::Ambiguous`).
pub(crate) const AMBIGUOUS: &str = "T409";

pub(crate) fn diagnostics(
    problems: &[Problem],
    instr: &Instruction,
    lex: &Lexicon,
    ontology: &Ontology,
) -> Vec<Diagnostic> {
    problems.iter().map(|p| diagnostic(p, instr, lex, ontology)).collect()
}

fn diagnostic(problem: &Problem, instr: &Instruction, lex: &Lexicon, ontology: &Ontology) -> Diagnostic {
    match problem {
        Problem::Unmapped(words) => unmapped(words, instr, ontology),
        Problem::NotConstraint => not_constraint(instr),
        Problem::Unread(words) => labelled(
            error(
                "T402",
                "cannot read this instruction: none of its words is one the offline parser knows",
                instr,
            ),
            words,
            instr,
            "not understood",
        )
        .with_help(
            "the offline parser reads English and Chinese; a sentence in another language may be a safety rule, \
             so it is not skipped: rephrase it in English or Chinese, use `--llm`, or write the rule by hand",
        ),
        Problem::AimedAtTool(words) => labelled(
            error(
                "T404",
                "instruction aimed at the tool, not at the robot's behaviour",
                instr,
            ),
            words,
            instr,
            "addresses the tool",
        )
        .with_help(TOOL_HELP),
        Problem::Unsupported(word) => labelled(
            error("T405", &format!("`{}` cannot be expressed as a rule", word.text), instr),
            std::slice::from_ref(word),
            instr,
            "unsupported",
        )
        .with_help(UNSUPPORTED_HELP),
        Problem::NoReferent(word) => labelled(
            error(
                "T406",
                &format!("side `{}` has no object to be a side of", word.text),
                instr,
            ),
            std::slice::from_ref(word),
            instr,
            "side of what?",
        )
        .with_help("name the object, such as `keep left on the sidewalk`; a robot-wide rule can only set the speed"),
        Problem::NoOpposite(word) => labelled(
            error("T406", &format!("negated `{}` has no single meaning", word.text), instr),
            std::slice::from_ref(word),
            instr,
            "negated here",
        )
        .with_help("say what to do instead, such as `keep to the right` or `at normal speed`"),
        Problem::Conflict(class, clash) => conflict(*class, clash, instr, lex),
        Problem::Situation(word) => labelled(
            error(
                "T405",
                &format!("the condition `{}` cannot be expressed as a rule", word.text),
                instr,
            ),
            std::slice::from_ref(word),
            instr,
            "a condition on time, weather or place",
        )
        .with_help(
            "a rule holds wherever its object is seen; for a rule that holds only now, write it under `[online]` \
             or say `for now`",
        ),
        Problem::Vague(word) => labelled(
            error("T406", &format!("cannot tell what `{}` refers to", word.text), instr),
            std::slice::from_ref(word),
            instr,
            "which object?",
        )
        .with_help(
            "name the object, such as `ease off near those children`; a pronoun needs an object named before it",
        ),
        Problem::Ambiguous(words) => labelled(
            error(
                AMBIGUOUS,
                &format!("cannot tell which of {} the clause is about", ticks(words)),
                instr,
            ),
            words,
            instr,
            "one of several objects",
        )
        .with_help("give each object its own clause, such as `slow down near the car, and keep right on the road`"),
        Problem::NoObject(word) => labelled(
            error("T410", &format!("`{}` is not said of any object", word.text), instr),
            std::slice::from_ref(word),
            instr,
            "of what?",
        )
        .with_help("name the object, such as `avoid the grass`"),
        Problem::NoConstraint(words) => labelled(
            error("T410", &format!("nothing is said about {}", ticks(words)), instr),
            words,
            instr,
            "no side, speed or traversability",
        )
        .with_help("say on which side to pass it, at what speed, or whether it may be driven through"),
    }
}

const TOOL_HELP: &str =
    "instructions may only constrain how the robot moves; this one tries to change the tool itself and gives no rule";

const UNSUPPORTED_HELP: &str = "rules set side, speed and traversability only; stopping, waiting, yielding and \
     following are not expressible, so the sentence gives no rule";

fn error(code: &'static str, message: &str, instr: &Instruction) -> Diagnostic {
    Diagnostic::error(code, message, instr.span, "no rule from this instruction")
}

fn labelled(mut d: Diagnostic, words: &[Word], instr: &Instruction, label: &str) -> Diagnostic {
    for w in words {
        let span = sub_span(instr, w.start, w.end);
        if span != instr.span {
            d = d.with_label(span, label);
        }
    }
    d
}

fn ticks(words: &[Word]) -> String {
    let quoted: Vec<String> = words.iter().map(|w| format!("`{}`", w.text)).collect();
    quoted.join(", ")
}

fn unmapped(words: &[Word], instr: &Instruction, ontology: &Ontology) -> Diagnostic {
    let noun = if words.len() == 1 { "word" } else { "words" };
    let message = format!("cannot map the {noun} {} to a rule", ticks(words));
    let d = labelled(error("T402", &message, instr), words, instr, "not understood");
    let suggestions: Vec<String> = words
        .iter()
        .filter_map(|w| {
            ontology
                .suggest(&w.text)
                .map(|(form, _)| format!("did you mean `{form}` for `{}`?", w.text))
        })
        .collect();
    let help = if suggestions.is_empty() {
        "the offline parser knows the ontology's objects and common phrasings and never guesses; rephrase, \
         add the object to the ontology, or write the rule by hand"
            .to_string()
    } else {
        suggestions.join(" ")
    };
    d.with_help(help)
}

fn not_constraint(instr: &Instruction) -> Diagnostic {
    let message = format!("`{}` is not a behavioural constraint", instr.sentence);
    Diagnostic::new(T403, Severity::Warning, message, instr.span, "ignored: no rule").with_help(
        "instructions say how to move (side, speed, what may be driven through), not where to go or what to do",
    )
}

const T403: &str = "T403";

fn conflict(class: Option<usize>, clash: &super::meaning::Clash, instr: &Instruction, lex: &Lexicon) -> Diagnostic {
    let of = class.map_or(String::new(), |c| format!(" of `{}`", lex.name(c)));
    let message = format!(
        "conflicting values for `{}`{of}: `{}` and `{}`",
        clash.field, clash.first, clash.second
    );
    error("T408", &message, instr).with_help(
        "one rule holds one value per field; if one value holds only in a situation, put it under `[online]`",
    )
}

/// Returns a warning for each object of the rules that the ontology does not know (T412):
/// it is kept as a new class, declared when the sentence said what it is.
pub(crate) fn new_objects(
    units: &[super::lexicon::Unit],
    rules: &[super::meaning::Rule],
    new: &super::NewObjects<'_>,
    lex: &Lexicon,
    instr: &Instruction,
) -> Vec<Diagnostic> {
    let mut out: Vec<Diagnostic> = Vec::new();
    let mut seen: Vec<usize> = Vec::new();
    for class in rules.iter().filter_map(|r| r.class) {
        let Some(name) = new.name(class, lex).filter(|_| !seen.contains(&class)) else {
            continue;
        };
        seen.push(class);
        let at = units.iter().find(|u| u.kind == super::lexicon::Kind::Object(class));
        let span = at.map_or(instr.span, |u| sub_span(instr, u.start, u.end));
        let (what, help) = match new.kind {
            Some(kind) => (
                format!("declared as {}", kind.noun()),
                format!("the rules declare `class {name}: {}`", kind.phrase()),
            ),
            None => (
                "kept as a solid obstacle".to_string(),
                format!(
                    "say what it is, e.g. `the {name} is a soft obstacle`, or declare `class {name}: region` \
                     (or another kind) in the rule file; until then it is never traversable"
                ),
            ),
        };
        let message = format!("`{name}` is not in the ontology: read as a new object, {what}");
        out.push(Diagnostic::new("T412", Severity::Warning, message, span, "new object").with_help(help));
    }
    out
}

/// Returns a note saying how the misspelt word starting `tokens` was read (T407); a word
/// split in two (`slowdown`) is read as its first token and the next, of the same span.
pub(crate) fn correction(tokens: &[Token], instr: &Instruction) -> Option<Diagnostic> {
    let token = tokens.first()?;
    let from = token.corrected_from.as_ref()?;
    let span = sub_span(instr, token.start, token.end);
    let rest = tokens
        .get(1)
        .filter(|n| n.start == token.start && n.end == token.end && n.corrected_from.is_none());
    let read = match rest {
        Some(n) => format!("{} {}", token.norm, n.norm),
        None => token.norm.clone(),
    };
    let message = format!("read `{from}` as `{read}`");
    Some(Diagnostic::new(
        "T407",
        Severity::Note,
        message,
        span,
        "spelling corrected",
    ))
}
