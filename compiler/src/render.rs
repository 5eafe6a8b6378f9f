//! Renders diagnostics for people, editors and tools.
//!
//! Three formats share one view of each diagnostic: `human` draws the labelled
//! source with miette, `plain` prints one `file:line:col: severity[CODE]: message`
//! line per diagnostic (grep and editor friendly), `json` prints one JSON object per
//! diagnostic per line (JSON Lines). Spans outside the source are clamped, so a label
//! past the end (a parse error at end of file) never breaks rendering.

use crate::model::Source;
use grammar::{Diagnostic, Severity, Span};
use miette::{
    GraphicalReportHandler, GraphicalTheme, LabeledSpan, MietteError, MietteSpanContents, SourceCode, SourceSpan,
    SpanContents,
};
use serde::Serialize;
use std::fmt::{self, Write as _};
use std::io::IsTerminal;

/// Terminal width the human format wraps at, fixed so output is byte-stable.
pub const HUMAN_WIDTH: usize = 100;

vocab::word_enum! {
    /// How diagnostics are printed.
    pub enum ErrorFormat: "error format" {
        /// Labelled source snippets with help, for people.
        Human = "human",
        /// One `file:line:col: severity[CODE]: message` line per diagnostic.
        Plain = "plain",
        /// One JSON object per diagnostic per line (JSON Lines).
        Json = "json",
    }
}

// `word_enum!` declares the variants, so `#[default]` cannot mark one.
#[allow(clippy::derivable_impls)]
impl Default for ErrorFormat {
    fn default() -> Self {
        Self::Human
    }
}

/// Renders every diagnostic in the chosen format; `color` adds ANSI styles to the human format only.
pub fn render(diags: &[Diagnostic], source: &Source, format: ErrorFormat, color: bool) -> String {
    match format {
        ErrorFormat::Human => render_human(diags, source, color),
        ErrorFormat::Plain => render_plain(diags, source),
        ErrorFormat::Json => render_json(diags, source),
    }
}

/// Returns the closing summary (`error: 2 errors, 1 warning emitted`), or `None` when there is nothing to count.
pub fn summary(diags: &[Diagnostic]) -> Option<String> {
    let count = |s: Severity| diags.iter().filter(|d| d.severity == s).count();
    let parts: Vec<String> = [
        (count(Severity::Error), "error"),
        (count(Severity::Warning), "warning"),
        (count(Severity::Note), "note"),
    ]
    .into_iter()
    .filter(|(n, _)| *n > 0)
    .map(|(n, word)| format!("{n} {word}{}", if n == 1 { "" } else { "s" }))
    .collect();
    let worst = diags.iter().map(|d| d.severity).max()?;
    Some(format!("{}: {} emitted", severity_word(worst), parts.join(", ")))
}

/// Returns a hint naming the codes seen and the command that explains them, or `None` without diagnostics.
pub fn explain_hint(diags: &[Diagnostic]) -> Option<String> {
    let mut codes: Vec<&str> = diags.iter().map(|d| d.code).collect();
    codes.sort_unstable();
    codes.dedup();
    let first = codes.first()?;
    let list = codes.iter().map(|c| format!("`{c}`")).collect::<Vec<_>>().join(", ");
    Some(format!("for more about {list}, run `normc explain {first}`"))
}

/// Returns whether standard error should get colours: a terminal, `NO_COLOR` unset (or `CLICOLOR_FORCE` set).
pub fn stderr_wants_color() -> bool {
    let set = |name: &str| std::env::var_os(name).is_some_and(|v| !v.is_empty() && v != "0");
    if set("CLICOLOR_FORCE") {
        return true;
    }
    !set("NO_COLOR") && std::env::var_os("TERM").is_none_or(|t| t != "dumb") && std::io::stderr().is_terminal()
}

/// Returns the lowercase word for a severity.
pub fn severity_word(severity: Severity) -> &'static str {
    match severity {
        Severity::Note => "note",
        Severity::Warning => "warning",
        Severity::Error => "error",
    }
}

/// Returns a span moved inside the source: clamped to its length, widened to character
/// boundaries, and an empty span after the final newline moved onto the last line.
pub fn clamp_span(text: &str, span: Span) -> Span {
    let start = floor_boundary(text, span.start);
    let end = ceil_boundary(text, span.end.max(start)).max(start);
    if start == end && start == text.len() && text.ends_with('\n') {
        let last = text.len() - 1;
        return Span::new(last, last);
    }
    Span::new(start, end)
}

fn floor_boundary(text: &str, offset: usize) -> usize {
    let mut o = offset.min(text.len());
    while o > 0 && !text.is_char_boundary(o) {
        o -= 1;
    }
    o
}

fn ceil_boundary(text: &str, offset: usize) -> usize {
    let mut o = offset.min(text.len());
    while o < text.len() && !text.is_char_boundary(o) {
        o += 1;
    }
    o
}

// ---------------------------------------------------------------- human

/// Lines longer than this many characters are not drawn: their diagnostics are written in
/// the plain format (miette cannot draw a label past column 65,535, and a snippet of a
/// megabyte line helps nobody).
pub const MAX_DRAWN_LINE: usize = 1000;

fn render_human(diags: &[Diagnostic], source: &Source, color: bool) -> String {
    let theme = if color {
        GraphicalTheme::unicode()
    } else {
        GraphicalTheme::unicode_nocolor()
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(HUMAN_WIDTH)
        .with_links(false)
        .with_urls(false);
    let shown = HumanSource::new(source);
    let mut out = String::new();
    for diag in diags {
        if !shown.can_draw(diag, source) {
            out.push_str(&render_plain(std::slice::from_ref(diag), source));
            out.push('\n');
            continue;
        }
        let report = Report::new(diag, source, &shown);
        let mut one = String::new();
        match handler.render_report(&mut one, &report) {
            Ok(()) => out.push_str(&one),
            // The handler only fails on a span it cannot read; fall back to the plain line.
            Err(_) => out.push_str(&render_plain(std::slice::from_ref(diag), source)),
        }
        out.push('\n');
    }
    out
}

/// The source as miette reads it: named, ending with a newline (so a label at end of
/// file has a line to sit on), invisible characters drawn as one visible character each
/// (`␛` for ESC), columns counted in characters as everywhere else, and each snippet cut
/// from a few lines around its span with the line index (so many diagnostics cost no
/// rescan of the file).
struct HumanSource {
    name: String,
    text: String,
    lines: crate::model::LineIndex,
    /// Where the shown text grew: `(source offset, bytes added up to and including it)`.
    grown: Vec<(usize, usize)>,
}

impl HumanSource {
    fn new(source: &Source) -> Self {
        let mut text = String::with_capacity(source.text.len() + 1);
        let mut grown = Vec::new();
        let mut added = 0;
        for (at, c) in source.text.char_indices() {
            if vocab::text::is_invisible(c) && c != '\r' {
                let p = vocab::text::picture(c);
                text.push(p);
                added += p.len_utf8() - c.len_utf8();
                grown.push((at, added));
            } else {
                text.push(c);
            }
        }
        if !text.ends_with('\n') {
            text.push('\n');
        }
        Self {
            name: vocab::text::visible(&source.name).into_owned(),
            lines: crate::model::LineIndex::new(&text),
            text,
            grown,
        }
    }

    /// Returns the offset in the shown text of a byte offset of the source.
    fn shown(&self, offset: usize) -> usize {
        let i = self.grown.partition_point(|(at, _)| *at < offset);
        offset + i.checked_sub(1).and_then(|i| self.grown.get(i)).map_or(0, |(_, n)| *n)
    }

    /// Returns whether every label of a diagnostic sits on a line short enough to draw.
    fn can_draw(&self, diag: &Diagnostic, source: &Source) -> bool {
        diag.labels.iter().all(|l| {
            let span = clamp_span(&source.text, l.span);
            [span.start, span.end]
                .iter()
                .all(|&o| self.line_chars(self.lines.line_of(self.shown(o))) <= MAX_DRAWN_LINE)
        })
    }

    /// Returns the length of a 0-based line in characters (stopping past the limit).
    fn line_chars(&self, line: usize) -> usize {
        let start = self.lines.start(line).unwrap_or(0);
        let end = self.lines.start(line + 1).unwrap_or(self.text.len());
        let text = self.text.get(start..end).unwrap_or("");
        text.chars().take(MAX_DRAWN_LINE + 2).count()
    }

    /// Returns the 0-based column, in characters, of an offset of the shown text.
    fn char_column(&self, offset: usize) -> usize {
        let start = self.lines.start(self.lines.line_of(offset)).unwrap_or(0).min(offset);
        self.text.get(start..offset).map_or(0, |t| t.chars().count())
    }
}

impl SourceCode for HumanSource {
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        let first_line = self.lines.line_of(span.offset()).saturating_sub(context_lines_before);
        let last_line = self.lines.line_of(span.offset() + span.len()) + context_lines_after + 1;
        let from = self.lines.start(first_line).unwrap_or(0);
        let to = self.lines.start(last_line).unwrap_or(self.text.len());
        let window = self.text.get(from..to).ok_or(MietteError::OutOfBounds)?;
        let local = SourceSpan::new((span.offset().saturating_sub(from)).into(), span.len());
        let inner = window.read_span(&local, context_lines_before, context_lines_after)?;
        let offset = inner.span().offset() + from;
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.clone(),
            inner.data(),
            SourceSpan::new(offset.into(), inner.span().len()),
            inner.line() + first_line,
            self.char_column(offset),
            inner.line_count() + first_line,
        )))
    }
}

/// A diagnostic with its source, in the shape miette draws.
struct Report<'a> {
    diag: &'a Diagnostic,
    source: &'a HumanSource,
    labels: Vec<LabeledSpan>,
}

impl<'a> Report<'a> {
    fn new(diag: &'a Diagnostic, source: &Source, shown: &'a HumanSource) -> Self {
        let labels = diag
            .labels
            .iter()
            .enumerate()
            .map(|(i, label)| {
                let span = clamp_span(&source.text, label.span);
                let message = (!label.message.is_empty()).then(|| vocab::text::visible(&label.message).into_owned());
                let (start, end) = (shown.shown(span.start), shown.shown(span.end));
                let offsets = (start, end - start);
                if i == 0 {
                    LabeledSpan::new_primary_with_span(message, offsets)
                } else {
                    LabeledSpan::new_with_span(message, offsets)
                }
            })
            .collect();
        Self {
            diag,
            source: shown,
            labels,
        }
    }
}

impl fmt::Debug for Report<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.diag, f)
    }
}

impl fmt::Display for Report<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&vocab::text::visible(&self.diag.message))
    }
}

impl std::error::Error for Report<'_> {}

impl miette::Diagnostic for Report<'_> {
    fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        Some(Box::new(self.diag.code))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.diag.severity {
            Severity::Note => miette::Severity::Advice,
            Severity::Warning => miette::Severity::Warning,
            Severity::Error => miette::Severity::Error,
        })
    }

    fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        self.diag
            .help
            .as_ref()
            .map(|h| Box::new(vocab::text::visible(h).into_owned()) as Box<dyn fmt::Display + 'b>)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(self.source)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        if self.labels.is_empty() {
            return None;
        }
        Some(Box::new(self.labels.iter().cloned()))
    }
}

// ---------------------------------------------------------------- plain

fn render_plain(diags: &[Diagnostic], source: &Source) -> String {
    use vocab::text::visible;
    let mut out = String::new();
    let name = visible(&source.name);
    for diag in diags {
        let (line, col) = position(source, diag.primary_span());
        let severity = severity_word(diag.severity);
        let _ = writeln!(
            out,
            "{name}:{line}:{col}: {severity}[{}]: {}",
            diag.code,
            visible(&diag.message)
        );
        for label in diag.labels.iter().filter(|l| !l.message.is_empty()) {
            let (line, col) = position(source, Some(label.span));
            let _ = writeln!(out, "{name}:{line}:{col}: note: {}", visible(&one_line(&label.message)));
        }
        for help in diag.help.iter().flat_map(|h| h.lines()) {
            let _ = writeln!(out, "  = help: {}", visible(help));
        }
    }
    out
}

/// Returns the 1-based line and column of a span's start, or 1:1 for a diagnostic without a span.
fn position(source: &Source, span: Option<Span>) -> (u32, u32) {
    span.map_or((1, 1), |s| source.line_col(clamp_span(&source.text, s).start))
}

fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

// ---------------------------------------------------------------- json

#[derive(Serialize)]
struct JsonSpan {
    start: usize,
    end: usize,
}

#[derive(Serialize)]
struct JsonLabel<'a> {
    message: &'a str,
    line: u32,
    column: u32,
    span: JsonSpan,
}

#[derive(Serialize)]
struct JsonDiagnostic<'a> {
    code: &'a str,
    severity: &'a str,
    message: &'a str,
    file: &'a str,
    line: Option<u32>,
    column: Option<u32>,
    span: Option<JsonSpan>,
    labels: Vec<JsonLabel<'a>>,
    help: Option<&'a str>,
}

fn render_json(diags: &[Diagnostic], source: &Source) -> String {
    let mut out = String::new();
    for diag in diags {
        let record = json_record(diag, source);
        match serde_json::to_string(&record) {
            Ok(line) => {
                out.push_str(&line);
                out.push('\n');
            }
            // Serialising plain strings and numbers cannot fail; keep the stream valid anyway.
            Err(e) => {
                let _ = writeln!(
                    out,
                    "{}",
                    serde_json::json!({ "code": diag.code, "error": e.to_string() })
                );
            }
        }
    }
    out
}

fn json_record<'a>(diag: &'a Diagnostic, source: &'a Source) -> JsonDiagnostic<'a> {
    let labels: Vec<JsonLabel<'a>> = diag.labels.iter().map(|l| json_label(source, l)).collect();
    let first = labels.first();
    JsonDiagnostic {
        code: diag.code,
        severity: severity_word(diag.severity),
        message: &diag.message,
        file: &source.name,
        line: first.map(|l| l.line),
        column: first.map(|l| l.column),
        span: first.map(|l| JsonSpan {
            start: l.span.start,
            end: l.span.end,
        }),
        labels,
        help: diag.help.as_deref(),
    }
}

fn json_label<'a>(source: &Source, label: &'a grammar::Label) -> JsonLabel<'a> {
    let span = clamp_span(&source.text, label.span);
    let (line, column) = source.line_col(span.start);
    JsonLabel {
        message: &label.message,
        line,
        column,
        span: JsonSpan {
            start: span.start,
            end: span.end,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamp_keeps_spans_inside_and_on_char_boundaries() {
        let text = "草坪: side left\n";
        assert_eq!(clamp_span(text, Span::new(1, 2)), Span::new(0, 3));
        assert_eq!(
            clamp_span(text, Span::new(500, 900)),
            Span::new(text.len() - 1, text.len() - 1)
        );
        assert_eq!(clamp_span("ab", Span::new(5, 1)), Span::new(2, 2));
        assert_eq!(clamp_span("", Span::new(3, 4)), Span::new(0, 0));
        assert_eq!(clamp_span("abc", Span::new(2, 1)), Span::new(2, 2));
    }

    #[test]
    fn summary_counts_by_severity() {
        let e = Diagnostic::error("E101", "x", Span::new(0, 1), "");
        let w = Diagnostic::warning("L301", "y", Span::new(0, 1), "");
        assert_eq!(
            summary(&[e.clone(), w.clone(), e.clone()]).as_deref(),
            Some("error: 2 errors, 1 warning emitted")
        );
        assert_eq!(summary(&[w]).as_deref(), Some("warning: 1 warning emitted"));
        assert_eq!(summary(&[]), None);
    }

    #[test]
    fn hint_lists_each_code_once() {
        let e = Diagnostic::error("E101", "x", Span::new(0, 1), "");
        let p = Diagnostic::error("P002", "x", Span::new(0, 1), "");
        assert_eq!(
            explain_hint(&[e.clone(), p, e]).as_deref(),
            Some("for more about `E101`, `P002`, run `normc explain E101`")
        );
    }
}
