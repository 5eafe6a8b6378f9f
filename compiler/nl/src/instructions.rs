//! Instruction files: one instruction per line or paragraph, `[offline]` / `[online]`
//! section headers (offline by default) and `#` comments.
//!
//! A line continues the instruction above it when it is indented deeper than that
//! instruction's first line, or when the line above ends with a comma, a colon or a
//! word that cannot end a sentence (`and`, `the`, `near`, ...). Blank lines, comment
//! lines and headers always end an instruction. List markers (`-`, `*`, `1.`) are
//! dropped. A paragraph's lines are joined with single spaces.

use crate::Instruction;
use grammar::{Diagnostic, Span};
use vocab::Scope;

/// The instructions of a file and the problems found while splitting it.
#[derive(Debug, Clone, PartialEq)]
pub struct InstructionFile {
    /// Instructions in file order.
    pub instructions: Vec<Instruction>,
    /// Problems such as unknown section headers (T401).
    pub diagnostics: Vec<Diagnostic>,
}

/// Words after which a line cannot end an instruction.
const CONTINUES: &[&str] = &[
    "and", "or", "but", "then", "the", "a", "an", "of", "to", "on", "in", "at", "near", "when", "while", "from",
    "through", "with", "around", "past", "by", "your", "its", "not", "never", "if", "into", "onto", "along", "across",
    "over",
];

struct Piece {
    text_start: usize,
    text_end: usize,
    indent: usize,
}

struct Splitter<'a> {
    text: &'a str,
    scope: Scope,
    open: Option<(Vec<Piece>, u32, Scope)>,
    out: InstructionFile,
}

/// Splits an instruction file into instructions with their scopes, lines and spans.
pub fn split(text: &str) -> InstructionFile {
    let mut s = Splitter {
        text,
        scope: Scope::Offline,
        open: None,
        out: InstructionFile {
            instructions: Vec::new(),
            diagnostics: Vec::new(),
        },
    };
    let mut offset = 0;
    for (n, raw) in text.split_inclusive('\n').enumerate() {
        s.line(offset, raw, n as u32 + 1);
        offset += raw.len();
    }
    s.close();
    s.out
}

impl Splitter<'_> {
    fn line(&mut self, offset: usize, raw: &str, line: u32) {
        let content = raw.split('#').next().unwrap_or("").trim_end_matches(['\n', '\r']);
        let indent = content.len() - content.trim_start().len();
        let trimmed = content.trim();
        if trimmed.is_empty() {
            self.close();
            return;
        }
        let start = offset + indent;
        if trimmed.starts_with('[') && trimmed.ends_with(']') {
            self.close();
            self.header(trimmed, Span::new(start, start + trimmed.len()));
            return;
        }
        if !self.continues(indent) {
            self.close();
        }
        let (marker, rest) = strip_marker(trimmed);
        let (text_start, text_end) = match &self.open {
            Some(_) => (start, start + trimmed.len()),
            None => (start + marker, start + marker + rest.len()),
        };
        let piece = Piece {
            text_start,
            text_end,
            indent,
        };
        match &mut self.open {
            Some((pieces, _, _)) => pieces.push(piece),
            None => self.open = Some((vec![piece], line, self.scope)),
        }
    }

    fn continues(&self, indent: usize) -> bool {
        let Some((pieces, _, _)) = &self.open else { return false };
        let first_indent = pieces.first().map_or(0, |p| p.indent);
        let last = pieces
            .last()
            .and_then(|p| self.text.get(p.text_start..p.text_end))
            .unwrap_or("");
        indent > first_indent || ends_open(last)
    }

    fn header(&mut self, header: &str, span: Span) {
        let name = compiler::ontology::normalize(header.trim_start_matches('[').trim_end_matches(']'));
        match name.as_str() {
            "offline" => self.scope = Scope::Offline,
            "online" => self.scope = Scope::Online,
            _ => self.out.diagnostics.push(unknown_header(&name, span)),
        }
    }

    fn close(&mut self) {
        let Some((pieces, line, scope)) = self.open.take() else {
            return;
        };
        let parts: Vec<&str> = pieces
            .iter()
            .filter_map(|p| self.text.get(p.text_start..p.text_end))
            .collect();
        let start = pieces.first().map_or(0, |p| p.text_start);
        let end = pieces.last().map_or(start, |p| p.text_end);
        let sentence = parts.join(" ");
        if sentence.trim().is_empty() {
            return;
        }
        self.out.instructions.push(Instruction {
            sentence,
            scope,
            line,
            span: Span::new(start, end),
        });
    }
}

/// Returns whether a line ends where an instruction cannot end.
fn ends_open(line: &str) -> bool {
    let line = line.trim_end();
    if line.ends_with([',', ':']) {
        return true;
    }
    let last = line
        .rsplit(|c: char| c.is_whitespace())
        .next()
        .unwrap_or("")
        .to_lowercase();
    CONTINUES.contains(&last.as_str())
}

/// Splits a list marker (`- `, `* `, `• `, `1. `, `2) `) off a line; returns its length and the rest.
pub(crate) fn strip_marker(line: &str) -> (usize, &str) {
    for bullet in ["- ", "* ", "• "] {
        if let Some(rest) = line.strip_prefix(bullet) {
            let rest = rest.trim_start();
            return (line.len() - rest.len(), rest);
        }
    }
    let digits = line.chars().take_while(char::is_ascii_digit).count();
    let after = line.get(digits..).unwrap_or("");
    if digits > 0 && (after.starts_with(". ") || after.starts_with(") ")) {
        let rest = after.get(2..).unwrap_or("").trim_start();
        return (line.len() - rest.len(), rest);
    }
    (0, line)
}

fn unknown_header(name: &str, span: Span) -> Diagnostic {
    let message = format!("unknown section header `[{name}]`");
    let d = Diagnostic::error("T401", message, span, "expected `[offline]` or `[online]`");
    match vocab::suggest::closest(name, vocab::Scope::WORDS.iter().copied()) {
        Some(k) => d.with_help(format!(
            "did you mean `[{k}]`? instructions below keep the previous section's scope"
        )),
        None => d.with_help(
            "sections are `[offline]` (the whole task) and `[online]` (the current situation); \
             instructions below keep the previous section's scope",
        ),
    }
}

/// Returns the file span of a byte range of an instruction's sentence.
///
/// The range maps exactly when the sentence is the instruction's text unchanged (one
/// line, or lines joined where single newlines were); otherwise the whole instruction.
pub fn sub_span(instruction: &Instruction, start: usize, end: usize) -> Span {
    let exact = instruction.span.len() == instruction.sentence.len() && end <= instruction.sentence.len();
    if exact && start <= end {
        Span::new(instruction.span.start + start, instruction.span.start + end)
    } else {
        instruction.span
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sentences(text: &str) -> Vec<(String, Scope, u32)> {
        split(text)
            .instructions
            .into_iter()
            .map(|i| (i.sentence, i.scope, i.line))
            .collect()
    }

    #[test]
    fn one_instruction_per_line_with_sections_and_comments() {
        let text = "# campus\navoid the grass   # wet\n\n[online]\nslow down near the car\n[offline]\nkeep right\n";
        let got = sentences(text);
        assert_eq!(
            got,
            vec![
                ("avoid the grass".to_string(), Scope::Offline, 2),
                ("slow down near the car".to_string(), Scope::Online, 5),
                ("keep right".to_string(), Scope::Offline, 7),
            ]
        );
    }

    #[test]
    fn paragraphs_join_open_lines_and_indented_lines() {
        let got = sentences("avoid the grass and\nkeep right on the road\npass the car\n    on the left\nslow down\n");
        let texts: Vec<&str> = got.iter().map(|(s, _, _)| s.as_str()).collect();
        assert_eq!(
            texts,
            [
                "avoid the grass and keep right on the road",
                "pass the car on the left",
                "slow down"
            ]
        );
    }

    #[test]
    fn spans_point_into_the_file() {
        let text = "[online]\n  - pass the car on the left\r\n";
        let file = split(text);
        let i = &file.instructions[0];
        assert_eq!(&text[i.span.start..i.span.end], "pass the car on the left");
        assert_eq!(sub_span(i, 5, 12), Span::new(i.span.start + 5, i.span.start + 12));
    }

    #[test]
    fn unknown_headers_are_reported_with_a_suggestion() {
        let file = split("[onlin]\navoid the grass\n");
        assert_eq!(file.diagnostics[0].code, "T401");
        assert!(file.diagnostics[0].help.as_deref().unwrap_or("").contains("[online]"));
        assert_eq!(file.instructions[0].scope, Scope::Offline);
    }
}
