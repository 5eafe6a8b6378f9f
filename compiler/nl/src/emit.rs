//! Renders parsed instructions: rule-language text (one rule per line, each with its
//! sentence as `from "..."` provenance) and the tuples view (one JSON line per
//! sentence) printed by `normc parse FILE --emit tuples`.

use crate::{SentenceResult, Tuple};
use grammar::Span;
use serde::Serialize;
use vocab::FieldValue;

/// Generated rule-language text and where each rule came from.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Dsl {
    /// The rule file.
    pub text: String,
    /// One entry per generated rule line.
    pub origins: Vec<Origin>,
}

/// Where one generated rule line came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Origin {
    /// Byte span of the line in [`Dsl::text`] (without the newline).
    pub span: Span,
    /// 1-based line in [`Dsl::text`].
    pub line: u32,
    /// Index of the sentence result the rule came from.
    pub result: usize,
}

impl Dsl {
    /// Returns the index of the sentence result whose rule line contains a byte offset.
    pub fn result_at(&self, offset: usize) -> Option<usize> {
        self.origin_at(offset).map(|o| o.result)
    }

    /// Returns the rule line that contains a byte offset. Lines are written in order, so
    /// `origins` is sorted by span and bisected (a file of many sentences has as many
    /// diagnostics to place).
    pub fn origin_at(&self, offset: usize) -> Option<&Origin> {
        let i = self.origins.partition_point(|o| o.span.end < offset);
        self.origins
            .get(i)
            .filter(|o| o.span.start <= offset && offset <= o.span.end)
    }
}

/// Quotes a string for the rule language, escaping `"`, `\`, newlines and tabs (carriage returns are dropped).
pub fn quote(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    grammar::format::write_string(&mut out, &text.replace('\r', ""));
    out
}

/// Returns the rule without scope and provenance: `car: side left, speed slow` (`robot` when no object).
pub fn rule_body(tuple: &Tuple) -> String {
    let target = tuple.object.as_deref().unwrap_or("robot");
    let values = [
        tuple.side.map(FieldValue::Side),
        tuple.speed.map(FieldValue::Speed),
        tuple.traversable.map(FieldValue::Traversable),
    ];
    let fields: Vec<String> = values
        .into_iter()
        .flatten()
        .map(|v| format!("{} {}", v.field().word(), v.word()))
        .collect();
    format!("{target}: {}", fields.join(", "))
}

/// Returns one rule line (without newline): `online car: side left, speed slow from "..."`.
pub fn rule_line(tuple: &Tuple, sentence: Option<&str>) -> String {
    let mut line = format!("{} {}", tuple.scope, rule_body(tuple));
    if let Some(s) = sentence {
        line.push_str(" from ");
        line.push_str(&quote(s));
    }
    line
}

/// Renders every result as a rule file; sentences without rules become comments naming the code.
///
/// A tuple that says what its unknown object is (`kind`) is preceded by the class
/// declaration (`class cobblestones: region`), once per class.
pub fn dsl(results: &[SentenceResult]) -> Dsl {
    let mut out = Dsl::default();
    let mut line = 1u32;
    let mut declared: Vec<String> = Vec::new();
    for (index, result) in results.iter().enumerate() {
        if result.rules.is_empty() {
            out.text.push_str(&no_rule_comment(result));
            out.text.push('\n');
            line += 1;
            continue;
        }
        for tuple in &result.rules {
            if let Some(decl) = declaration(tuple).filter(|d| !declared.contains(d)) {
                out.push_line(&decl, &mut line, index);
                declared.push(decl);
            }
            out.push_line(&rule_line(tuple, Some(&result.instruction.sentence)), &mut line, index);
        }
    }
    out
}

impl Dsl {
    /// Appends one line generated for result `result`, with its origin.
    fn push_line(&mut self, text: &str, line: &mut u32, result: usize) {
        let start = self.text.len();
        self.text.push_str(text);
        self.origins.push(Origin {
            span: Span::new(start, self.text.len()),
            line: *line,
            result,
        });
        self.text.push('\n');
        *line += 1;
    }
}

/// Returns the class declaration a tuple carries: `class cobblestones: region`.
pub(crate) fn declaration(tuple: &Tuple) -> Option<String> {
    let object = tuple.object.as_deref()?;
    Some(format!("class {object}: {}", tuple.kind?.phrase()))
}

fn no_rule_comment(result: &SentenceResult) -> String {
    let codes: Vec<&str> = result.diagnostics.iter().map(|d| d.code).collect();
    let sentence = result.instruction.sentence.replace(['\n', '\r'], " ");
    match codes.is_empty() {
        true => format!("# no rule: {sentence}"),
        false => format!("# no rule ({}): {sentence}", codes.join(", ")),
    }
}

#[derive(Serialize)]
struct TupleLine<'a> {
    sentence: &'a str,
    rules: &'a [Tuple],
    diagnostics: &'a [grammar::Diagnostic],
}

/// Returns the tuples view of one result as one line of JSON (no newline), keys in a fixed order.
pub fn tuples_line(result: &SentenceResult) -> String {
    let line = TupleLine {
        sentence: &result.instruction.sentence,
        rules: &result.rules,
        diagnostics: &result.diagnostics,
    };
    // Strings, tuples and diagnostics always serialise.
    serde_json::to_string(&line).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// Returns the tuples view of every result, one JSON line each.
pub fn tuples(results: &[SentenceResult]) -> String {
    let mut out = String::new();
    for r in results {
        out.push_str(&tuples_line(r));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Instruction;
    use vocab::{Scope, Side, Speed};

    fn tuple(object: Option<&str>, side: Option<Side>, speed: Option<Speed>) -> Tuple {
        Tuple {
            object: object.map(str::to_string),
            side,
            speed,
            traversable: None,
            scope: Scope::Online,
            kind: None,
        }
    }

    #[test]
    fn rule_lines_carry_escaped_provenance() {
        let t = tuple(Some("manhole cover"), Some(Side::Left), Some(Speed::Slow));
        assert_eq!(
            rule_line(&t, Some("say \"left\" \\ ok")),
            r#"online manhole cover: side left, speed slow from "say \"left\" \\ ok""#
        );
        assert_eq!(
            rule_line(&tuple(None, None, Some(Speed::Slow)), None),
            "online robot: speed slow"
        );
    }

    #[test]
    fn dsl_records_origins_and_comments_refusals() {
        let instruction = Instruction {
            sentence: "pass the car on the left".into(),
            scope: Scope::Online,
            line: 1,
            span: Span::new(0, 24),
        };
        let ok = SentenceResult {
            instruction: instruction.clone(),
            rules: vec![tuple(Some("car"), Some(Side::Left), None)],
            diagnostics: vec![],
        };
        let refused = SentenceResult {
            instruction,
            rules: vec![],
            diagnostics: vec![grammar::Diagnostic::error("T403", "x", Span::new(0, 1), "y")],
        };
        let out = dsl(&[refused, ok]);
        assert_eq!(
            out.text,
            "# no rule (T403): pass the car on the left\nonline car: side left from \"pass the car on the left\"\n"
        );
        assert_eq!(out.origins.len(), 1);
        assert_eq!(out.origins[0].line, 2);
        assert_eq!(out.result_at(out.origins[0].span.start + 3), Some(1));
        assert_eq!(out.result_at(0), None);
    }

    #[test]
    fn tuples_use_null_for_empty_fields() {
        let r = SentenceResult {
            instruction: Instruction {
                sentence: "move slowly".into(),
                scope: Scope::Offline,
                line: 1,
                span: Span::new(0, 11),
            },
            rules: vec![Tuple {
                object: None,
                side: None,
                speed: Some(Speed::Slow),
                traversable: None,
                scope: Scope::Offline,
                kind: None,
            }],
            diagnostics: vec![],
        };
        assert_eq!(
            tuples_line(&r),
            concat!(
                r#"{"sentence":"move slowly","rules":[{"object":null,"side":null,"speed":"slow","#,
                r#""traversable":null,"scope":"offline"}],"diagnostics":[]}"#
            )
        );
    }
}
