//! The parser: rule-file lines to a syntax tree plus diagnostics.
//!
//! Each line is lexed (see [`crate::lexer`]) and then parsed by nom parsers over the
//! token slice. A line that cannot be parsed becomes one diagnostic and no item; the
//! next line starts afresh, so one file can report several errors. Problems whose
//! meaning is unambiguous (a trailing `;`, `side = left`, an unknown string escape)
//! are reported and the item is kept, so later stages can still check it.

use crate::ast::{ClassDecl, Field as FieldNode, File, Item, Node, Param, ParamValue, Rule, Scope, Span, Target, Unit};
use crate::diag::Diagnostic;
use crate::lexer::{lex_line, unescape, Token, TokenKind};
use nom::error::{ErrorKind, ParseError};
use nom::IResult;
use vocab::suggest::{closest, one_of};
use vocab::Field;

/// The result of parsing a rule file: the tree (items of bad lines left out) and every problem found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Parsed {
    /// The syntax tree of every line that parsed.
    pub file: File,
    /// Parse errors in source order; empty when the file is well formed.
    pub diagnostics: Vec<Diagnostic>,
}

impl Parsed {
    /// Returns whether any diagnostic is an error.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// The field names the language documents, with the values each takes (used for help text only).
/// The byte-order mark some editors put at the start of a file.
const BOM: &str = "\u{feff}";

/// The longest line the parser reads, in bytes; a longer one is reported (P019) and
/// skipped, so no line can make the lexer hold millions of tokens.
pub const MAX_LINE_BYTES: usize = 64 * 1024;

/// Parses a whole rule file; never panics, whatever the input.
pub fn parse(src: &str) -> Parsed {
    let mut state = State {
        items: Vec::with_capacity(src.bytes().filter(|b| *b == b'\n').count() + 1),
        ..State::default()
    };
    let (body, mut offset) = match src.strip_prefix(BOM) {
        Some(rest) => (rest, BOM.len()),
        None => (src, 0),
    };
    let mut lone_cr = None;
    for (line, ending) in lines(body) {
        if ending == "\r" && lone_cr.is_none() {
            lone_cr = Some(offset + line.len());
        }
        state.line(line, offset);
        offset += line.len() + ending.len();
    }
    if let Some(at) = lone_cr {
        state.diagnostics.push(
            Diagnostic::warning(
                "P018",
                "a line ends with a lone carriage return (CR)",
                Span::new(at, at + 1),
                "read as a line end",
            )
            .with_help("end lines with LF or CR LF; `normc fmt --write` rewrites the file with LF"),
        );
    }
    Parsed {
        file: File { items: state.items },
        diagnostics: state.diagnostics,
    }
}

/// Splits text into lines and their endings: LF, CR LF, or a lone CR (as old Mac files and
/// miette's snippets read it); the last line may have no ending.
pub fn lines(text: &str) -> impl Iterator<Item = (&str, &str)> {
    let mut rest = text;
    std::iter::from_fn(move || {
        if rest.is_empty() {
            return None;
        }
        let bytes = rest.as_bytes();
        let (line, ending) = match bytes.iter().position(|b| *b == b'\n' || *b == b'\r') {
            None => (rest, ""),
            Some(i) if bytes[i] == b'\r' && bytes.get(i + 1) == Some(&b'\n') => (&rest[..i], &rest[i..i + 2]),
            Some(i) => (&rest[..i], &rest[i..=i]),
        };
        rest = &rest[line.len() + ending.len()..];
        Some((line, ending))
    })
}

/// What the file-level loop keeps between lines.
#[derive(Default)]
struct State<'a> {
    items: Vec<Node<Item>>,
    diagnostics: Vec<Diagnostic>,
    tokens: Vec<Token<'a>>,
    previous_blank: bool,
}

impl<'a> State<'a> {
    /// Parses one line that starts at byte `offset`.
    fn line(&mut self, line: &'a str, offset: usize) {
        if line.len() > MAX_LINE_BYTES {
            self.previous_blank = false;
            let diag = Diagnostic::error(
                "P019",
                format!(
                    "line too long: {} bytes (the limit is {} KiB)",
                    line.len(),
                    MAX_LINE_BYTES / 1024
                ),
                Span::new(offset, offset),
                "this line is not read",
            );
            self.diagnostics
                .push(diag.with_help("one rule per line; a rule and its sentence fit in a few hundred bytes"));
            return;
        }
        self.tokens.clear();
        lex_line(line, offset, &mut self.tokens);
        if self.tokens.first().is_none_or(|t| t.kind == TokenKind::Eol) {
            self.blank(Span::new(offset, offset + line.len()));
            return;
        }
        self.previous_blank = false;
        let mut cx = Cx::default();
        let result = parse_line(&self.tokens, &mut cx);
        self.diagnostics.append(&mut cx.soft);
        match result {
            Ok(item) => self.items.push(item),
            Err(diag) => self.diagnostics.push(diag),
        }
    }

    /// Records a blank line, merging it into the blank item right before it.
    fn blank(&mut self, span: Span) {
        match self.items.last_mut() {
            Some(last) if self.previous_blank => last.span = last.span.join(span),
            _ => self.items.push(Node::new(Item::Blank, span)),
        }
        self.previous_blank = true;
    }
}

/// Diagnostics that do not stop the line from producing an item.
#[derive(Default)]
struct Cx {
    soft: Vec<Diagnostic>,
}

/// The input of the token parsers.
type Toks<'s, 'a> = &'s [Token<'a>];

/// The result of a token parser.
type PResult<'s, 'a, T> = IResult<Toks<'s, 'a>, T, Fail>;

/// Why a token parser stopped.
///
/// Backtracking (`nom::Err::Error`) is cheap: it only records where; a committed
/// failure carries the diagnostic to report.
#[derive(Debug)]
enum Fail {
    /// The parser did not match at this token; an alternative may.
    Backtrack(Span),
    /// The line is wrong; report this.
    Report(Box<Diagnostic>),
}

impl<'s, 'a> ParseError<Toks<'s, 'a>> for Fail {
    fn from_error_kind(input: Toks<'s, 'a>, _kind: ErrorKind) -> Self {
        Fail::Backtrack(first(input).span)
    }

    fn append(_input: Toks<'s, 'a>, _kind: ErrorKind, other: Self) -> Self {
        other
    }
}

impl Fail {
    /// Wraps a diagnostic.
    fn new(diag: Diagnostic) -> Self {
        Fail::Report(Box::new(diag))
    }

    /// Returns the diagnostic to report, describing a backtrack by the token at its span.
    fn into_diagnostic(self, tokens: Toks<'_, '_>) -> Diagnostic {
        match self {
            Fail::Report(diag) => *diag,
            Fail::Backtrack(span) => {
                let tok = tokens
                    .iter()
                    .find(|t| t.span == span)
                    .copied()
                    .unwrap_or_else(|| first(tokens));
                unexpected(&tok, "here")
            }
        }
    }
}

/// Returns a committed failure carrying `diag`.
fn fail<T>(diag: Diagnostic) -> Result<T, nom::Err<Fail>> {
    Err(nom::Err::Failure(Fail::new(diag)))
}

/// Returns the first token of the input, or a zero-width end-of-line token.
fn first<'a>(t: Toks<'_, 'a>) -> Token<'a> {
    t.first().copied().unwrap_or(Token {
        kind: TokenKind::Eol,
        text: "",
        span: Span::default(),
        spaced: true,
    })
}

/// Returns the kind of the first token.
fn peek(t: Toks<'_, '_>) -> TokenKind {
    first(t).kind
}

/// Returns the text of the first token when it is a word.
fn peek_word<'a>(t: Toks<'_, 'a>) -> Option<&'a str> {
    let tok = first(t);
    (tok.kind == TokenKind::Word).then_some(tok.text)
}

/// Parses one token of the given kind.
fn token<'s, 'a: 's>(kind: TokenKind) -> impl Fn(Toks<'s, 'a>) -> PResult<'s, 'a, Token<'a>> {
    move |t| match t.split_first() {
        Some((tok, rest)) if tok.kind == kind => Ok((rest, *tok)),
        _ => Err(nom::Err::Error(Fail::from_error_kind(t, ErrorKind::Tag))),
    }
}

/// Parses the word `keyword`.
fn keyword<'s, 'a: 's>(keyword: &'static str) -> impl Fn(Toks<'s, 'a>) -> PResult<'s, 'a, Token<'a>> {
    move |t| match t.split_first() {
        Some((tok, rest)) if tok.kind == TokenKind::Word && tok.text == keyword => Ok((rest, *tok)),
        _ => Err(nom::Err::Error(Fail::from_error_kind(t, ErrorKind::Tag))),
    }
}

/// Describes a token for a message: `` `text` `` or "the end of the line".
fn describe(tok: &Token<'_>) -> String {
    match tok.kind {
        TokenKind::Eol => "the end of the line".to_string(),
        TokenKind::Comment => "a comment".to_string(),
        _ => format!("`{}`", tok.text),
    }
}

/// Returns the generic "unexpected token" diagnostic.
fn unexpected(tok: &Token<'_>, context: &str) -> Diagnostic {
    Diagnostic::error(
        "P017",
        format!("unexpected {} {context}", describe(tok)),
        tok.span,
        "not expected here",
    )
}

/// Parses one non-blank line; returns the item or the diagnostic that stops it.
fn parse_line(tokens: Toks<'_, '_>, cx: &mut Cx) -> Result<Node<Item>, Diagnostic> {
    let trimmed = strip_terminators(tokens, cx);
    let tokens: Toks<'_, '_> = trimmed.as_deref().unwrap_or(tokens);
    if let Some(diag) = tokens.iter().find_map(lexical_error) {
        return Err(diag);
    }
    let span = line_span(tokens);
    let result = match (peek(tokens), peek_word(tokens)) {
        (TokenKind::Comment, _) => comment_line(tokens),
        (_, Some("param")) => param(tokens).map(|(r, p)| (r, Item::Param(p))),
        (_, Some("class")) if tokens.get(1).is_some_and(|t| t.kind == TokenKind::Word) => {
            class_decl(tokens, cx).map(|(r, c)| (r, Item::Class(c)))
        }
        _ => rule(tokens, cx).map(|(r, p)| (r, Item::Rule(p))),
    };
    match result {
        Ok((_, item)) => Ok(Node::new(item, span)),
        Err(nom::Err::Error(f) | nom::Err::Failure(f)) => Err(f.into_diagnostic(tokens)),
        Err(nom::Err::Incomplete(_)) => Err(unexpected(&first(tokens), "here")),
    }
}

/// Returns the span from the first token to the last one before the end of the line.
fn line_span(tokens: Toks<'_, '_>) -> Span {
    let start = tokens.first().map_or(0, |t| t.span.start);
    let end = tokens
        .iter()
        .rev()
        .find(|t| t.kind != TokenKind::Eol)
        .map_or(start, |t| t.span.end);
    Span::new(start, end)
}

/// Returns whether a token is a statement terminator someone may type out of habit.
fn is_terminator(tok: &Token<'_>) -> bool {
    tok.kind == TokenKind::Junk && matches!(tok.text, ";" | "；")
}

/// Reports `;` at the end of a line and returns the tokens without it, when there is one.
fn strip_terminators<'a>(tokens: Toks<'_, 'a>, cx: &mut Cx) -> Option<Vec<Token<'a>>> {
    let tail = tokens
        .iter()
        .rposition(|t| !matches!(t.kind, TokenKind::Eol | TokenKind::Comment))?;
    let last = tokens.get(tail)?;
    if !is_terminator(last) || tail == 0 {
        return None;
    }
    let diag = Diagnostic::error(
        "P001",
        format!("unexpected `{}` at the end of the line", last.text),
        last.span,
        "remove this",
    )
    .with_help("lines need no terminator: each rule or parameter ends at the end of its line");
    cx.soft.push(diag);
    let mut kept: Vec<Token<'a>> = tokens.iter().take(tail).copied().collect();
    kept.extend(tokens.iter().skip(tail + 1).copied());
    strip_terminators(&kept, cx).or(Some(kept))
}

/// Returns the diagnostic for a token the lexer could not make sense of.
fn lexical_error(tok: &Token<'_>) -> Option<Diagnostic> {
    match tok.kind {
        TokenKind::Junk => Some(junk(tok)),
        TokenKind::Unterminated => Some(
            Diagnostic::error(
                "P007",
                "unterminated string",
                tok.span,
                "this string has no closing `\"`",
            )
            .with_help("close the string with `\"` on the same line; write `\\\"` for a quote inside it"),
        ),
        TokenKind::BadNumber => Some(bad_number(tok)),
        _ => None,
    }
}

/// Returns the diagnostic for a stray character, with advice for the look-alikes.
fn junk(tok: &Token<'_>) -> Diagnostic {
    let diag = Diagnostic::error(
        "P001",
        format!("unexpected character `{}`", tok.text),
        tok.span,
        "not part of the language",
    );
    let help = match tok.text {
        "：" => "use the ASCII colon `:`",
        "，" | "、" => "use the ASCII comma `,` between fields",
        "“" | "”" | "„" | "«" | "»" => "strings use the ASCII double quote `\"`",
        "＝" => "use the ASCII `=`",
        ";" | "；" => "lines need no terminator; each rule or parameter ends at the end of its line",
        "-" => "a negative number is written with no space after `-`, such as `-0.5`",
        "'" => "strings use double quotes: `from \"the sentence\"`",
        _ => return diag.with_help("remove the character; comments start with `#`"),
    };
    diag.with_help(help)
}

/// Returns the diagnostic for a malformed number, with the likely intent.
fn bad_number(tok: &Token<'_>) -> Diagnostic {
    let text = tok.text;
    let help = if text.ends_with('.') {
        format!("write digits after the point, such as `{text}0`, or drop the point")
    } else if text.trim_start_matches('-').starts_with('.') {
        format!(
            "write a digit before the point, such as `{}`",
            text.replacen('.', "0.", 1)
        )
    } else if let Some(plain) = text.parse::<f64>().ok().filter(|v| v.is_finite()) {
        format!("exponents are not supported; write the number out in full: `{plain}`")
    } else {
        "numbers are written like `3`, `0.5` or `-1.25`".to_string()
    };
    Diagnostic::error("P012", format!("malformed number `{text}`"), tok.span, "not a number").with_help(help)
}

/// Parses a comment on a line of its own.
fn comment_line<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Item> {
    let (t, tok) = token(TokenKind::Comment)(t)?;
    Ok((t, Item::Comment(comment_text(tok.text))))
}

/// Returns a comment's text after `#`, without trailing whitespace.
fn comment_text(text: &str) -> String {
    text.strip_prefix('#').unwrap_or(text).trim_end().to_string()
}

/// Parses an optional trailing comment.
fn trailing_comment<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Option<Node<String>>> {
    let (t, tok) = nom::combinator::opt(token(TokenKind::Comment))(t)?;
    Ok((t, tok.map(|c| comment_node(&c))))
}

/// Returns the node of a comment token, its span ending at the last non-blank character.
fn comment_node(tok: &Token<'_>) -> Node<String> {
    let kept = tok.text.trim_end().len();
    Node::new(comment_text(tok.text), Span::new(tok.span.start, tok.span.start + kept))
}

/// Parses the end of the line; anything else is reported as unexpected `context`.
fn end_of_line<'s, 'a>(t: Toks<'s, 'a>, context: &str, help: &str) -> PResult<'s, 'a, ()> {
    match token(TokenKind::Eol)(t) {
        Ok((t, _)) => Ok((t, ())),
        Err(_) => fail(unexpected(&first(t), context).with_help(help)),
    }
}

// ---------------------------------------------------------------------------------------------
// Rules
// ---------------------------------------------------------------------------------------------

/// Parses a rule: `[scope] target ":" field {"," field} ["from" string] [comment]`.
fn rule<'s, 'a>(t: Toks<'s, 'a>, cx: &mut Cx) -> PResult<'s, 'a, Rule> {
    let (t, scope) = scope(t)?;
    let (t, (target, words)) = target(t, scope.as_ref())?;
    let (t, _) = colon(t, words)?;
    let (t, fields) = fields(t, cx)?;
    let (t, provenance) = provenance(t, cx)?;
    let (t, trailing_comment) = trailing_comment(t)?;
    let help = "a rule ends after its fields, its `from \"...\"` sentence and an optional `# comment`";
    let (t, _) = end_of_line(t, "after the rule", help)?;
    let rule = Rule {
        scope,
        target,
        fields,
        provenance,
        trailing_comment,
    };
    Ok((t, rule))
}

/// Returns the scope a keyword stands for.
fn scope_of(word: &str) -> Option<Scope> {
    Scope::from_word(word)
}

/// Parses an optional scope keyword (a scope word followed by another word or by `:` alone).
fn scope<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Option<Node<Scope>>> {
    let Some((tok, rest)) = t.split_first() else {
        return Ok((t, None));
    };
    match scope_of(tok.text).filter(|_| tok.kind == TokenKind::Word) {
        Some(scope) => Ok((rest, Some(Node::new(scope, tok.span)))),
        None => Ok((t, None)),
    }
}

/// Parses the target: `robot` or the words of an object name.
fn target<'s, 'a>(t: Toks<'s, 'a>, scope: Option<&Node<Scope>>) -> PResult<'s, 'a, (Node<Target>, Toks<'s, 'a>)> {
    let count = t.iter().take_while(|w| w.kind == TokenKind::Word).count();
    let (words, rest) = t.split_at(count.min(t.len()));
    let (Some(head), Some(last)) = (words.first(), words.last()) else {
        return fail(missing_target(&first(t), scope));
    };
    if let Some(second) = scope_of(head.text) {
        return fail(second_scope(head, second, scope));
    }
    let span = head.span.join(last.span);
    let node = match words {
        [only] if only.text == "robot" => Target::Robot,
        [only] => Target::Object(only.text.to_string()),
        _ => Target::Object(join_words(words)),
    };
    Ok((rest, (Node::new(node, span), words)))
}

/// Joins the words of an object name with single spaces.
fn join_words(words: &[Token<'_>]) -> String {
    let mut name = String::with_capacity(words.iter().map(|w| w.text.len() + 1).sum());
    for (i, w) in words.iter().enumerate() {
        if i > 0 {
            name.push(' ');
        }
        name.push_str(w.text);
    }
    name
}

/// Returns the diagnostic for a rule with no object name.
fn missing_target(tok: &Token<'_>, scope: Option<&Node<Scope>>) -> Diagnostic {
    let message = match scope {
        Some(s) => format!("expected an object name or `robot` after `{}`", s.node.word()),
        None => format!("expected an object name or `robot`, found {}", describe(tok)),
    };
    let diag = Diagnostic::error("P016", message, tok.span, "expected an object name here");
    let help = match tok.kind {
        TokenKind::Number => "object names start with a letter or `_`, such as `car` or `manhole cover`",
        TokenKind::Equals => "parameters start with `param`: `param alpha = 3.0`",
        _ => "a rule names what it is about, then `:` and its fields: `car: side left`",
    };
    diag.with_help(help)
}

/// Returns the diagnostic for a second scope keyword.
fn second_scope(tok: &Token<'_>, second: Scope, first_scope: Option<&Node<Scope>>) -> Diagnostic {
    let label = format!("second scope `{}`", second.word());
    let diag = Diagnostic::error("P016", "a rule has only one scope", tok.span, label);
    match first_scope {
        Some(s) => diag
            .with_label(s.span, "first scope here")
            .with_help("keep one of `offline` and `online`"),
        None => diag,
    }
}

/// Parses the `:` after the target, whose words are `words`.
fn colon<'s, 'a>(t: Toks<'s, 'a>, words: &[Token<'a>]) -> PResult<'s, 'a, Token<'a>> {
    match token(TokenKind::Colon)(t) {
        Ok(ok) => Ok(ok),
        Err(_) => fail(missing_colon(&first(t), words)),
    }
}

/// The message of P002.
const MISSING_COLON: &str = "expected `:` after the object name";

/// Returns the diagnostic for a target not followed by `:`, suggesting where it goes.
fn missing_colon(tok: &Token<'_>, words: &[Token<'_>]) -> Diagnostic {
    let (Some(head), Some(last)) = (words.first(), words.last()) else {
        return unexpected(tok, "here");
    };
    if tok.kind == TokenKind::Equals {
        let help = format!(
            "rules use `:` after the object: `{}: side left`; `=` is for `param` lines",
            join_words(words)
        );
        return Diagnostic::error("P002", MISSING_COLON, tok.span, "expected `:` here, found `=`")
            .with_label(head.span.join(last.span), "the object name")
            .with_help(help);
    }
    let split = words
        .iter()
        .skip(1)
        .position(|w| values_of(w.text).is_some())
        .map_or(words.len(), |i| i + 1);
    let (object, fields) = words.split_at(split);
    let object_span = object.last().map_or(head.span, |w| head.span.join(w.span));
    let diag = match fields {
        [] => Diagnostic::error(
            "P002",
            MISSING_COLON,
            tok.span,
            format!("expected `:` here, found {}", describe(tok)),
        )
        .with_help(format!(
            "write the object, then `:`, then its fields: `{}: side left`",
            join_words(object)
        )),
        _ => {
            let more = if tok.kind == TokenKind::Comma { ", ..." } else { "" };
            let at = Span::new(object_span.end, object_span.end);
            Diagnostic::error("P002", MISSING_COLON, at, "expected `:` here").with_help(format!(
                "write `{}: {}{more}`",
                join_words(object),
                join_words(fields)
            ))
        }
    };
    diag.with_label(object_span, "the object name")
}

/// Parses the field list: one or more fields separated by `,`.
fn fields<'s, 'a>(t: Toks<'s, 'a>, cx: &mut Cx) -> PResult<'s, 'a, Vec<Node<FieldNode>>> {
    let mut fields = Vec::with_capacity(3);
    let mut t = t;
    let mut after: Option<Token<'a>> = None;
    loop {
        let (rest, f) = field(t, after.as_ref(), cx)?;
        fields.push(f);
        t = rest;
        match between_fields(t, fields.last().map_or(0, |f: &Node<FieldNode>| f.span.end))? {
            (rest, Some(comma)) => {
                t = rest;
                after = Some(comma);
            }
            (rest, None) => return Ok((rest, fields)),
        }
    }
}

/// Parses what follows a field: `,` (returned) or the end of the list.
fn between_fields<'s, 'a>(t: Toks<'s, 'a>, field_end: usize) -> PResult<'s, 'a, Option<Token<'a>>> {
    let tok = first(t);
    match tok.kind {
        TokenKind::Comma => Ok((t.get(1..).unwrap_or_default(), Some(tok))),
        TokenKind::Eol | TokenKind::Comment => Ok((t, None)),
        TokenKind::Word if tok.text == "from" => Ok((t, None)),
        TokenKind::Word => fail(
            Diagnostic::error(
                "P006",
                "expected `,` between fields",
                Span::new(field_end, field_end),
                "add `,` here",
            )
            .with_label(tok.span, "the next field starts here")
            .with_help("separate fields with `, `, such as `side left, speed slow`"),
        ),
        TokenKind::Str => fail(
            Diagnostic::error(
                "P009",
                "expected `from` before the sentence",
                tok.span,
                "this sentence has no `from`",
            )
            .with_help("write the sentence after the fields as `from \"...\"`"),
        ),
        _ => fail(unexpected(&tok, "after the field").with_help("fields are a name and a value, separated by `, `")),
    }
}

/// Returns whether the input starts a provenance: after the `:`, `from` is reserved.
fn at_provenance(t: Toks<'_, '_>) -> bool {
    peek_word(t) == Some("from")
}

/// Parses one field: a name then a value. `after` is the `,` before it, if any.
fn field<'s, 'a>(t: Toks<'s, 'a>, after: Option<&Token<'a>>, cx: &mut Cx) -> PResult<'s, 'a, Node<FieldNode>> {
    let name = first(t);
    if name.kind != TokenKind::Word || at_provenance(t) {
        return fail(missing_field(&name, after));
    }
    let rest = t.get(1..).unwrap_or_default();
    let (rest, value) = field_value(rest, &name, cx)?;
    let span = name.span.join(value.span);
    let field = FieldNode {
        name: Node::new(name.text.to_string(), name.span),
        value: Node::new(value.text.to_string(), value.span),
    };
    Ok((rest, Node::new(field, span)))
}

/// Returns the diagnostic for a missing field (`car:` or a trailing `,`).
fn missing_field(tok: &Token<'_>, after: Option<&Token<'_>>) -> Diagnostic {
    let found = describe(tok);
    match after {
        Some(comma) => Diagnostic::error("P003", format!("expected a field after `,`, found {found}"), tok.span, "expected a field")
            .with_label(comma.span, "after this `,`")
            .with_help("remove the trailing `,` or add a field such as `speed slow`"),
        None => Diagnostic::error(
            "P003",
            format!("expected a field such as `side left`, found {found}"),
            tok.span,
            "expected a field",
        )
        .with_help("a rule needs at least one field: `side left|right|middle`, `speed slow|normal|fast` or `traversable yes|no`"),
    }
}

/// Parses the value of the field `name`, accepting (and reporting) `side = left` and `side: left`.
fn field_value<'s, 'a>(t: Toks<'s, 'a>, name: &Token<'a>, cx: &mut Cx) -> PResult<'s, 'a, Token<'a>> {
    let tok = first(t);
    let rest = t.get(1..).unwrap_or_default();
    match tok.kind {
        TokenKind::Word if !at_provenance(t) => Ok((rest, tok)),
        TokenKind::Equals | TokenKind::Colon => {
            let value = first(rest);
            if value.kind != TokenKind::Word || at_provenance(rest) {
                return fail(missing_value(&value, name));
            }
            cx.soft.push(separator_in_field(&tok, name, &value));
            Ok((rest.get(1..).unwrap_or_default(), value))
        }
        _ => fail(missing_value(&tok, name)),
    }
}

/// Returns the (soft) diagnostic for `side = left`.
fn separator_in_field(sep: &Token<'_>, name: &Token<'_>, value: &Token<'_>) -> Diagnostic {
    Diagnostic::error(
        "P005",
        format!("unexpected `{}` in a field", sep.text),
        sep.span,
        "remove this",
    )
    .with_help(format!(
        "fields are written `{} {}`, a name and a value separated by a space",
        name.text, value.text
    ))
}

/// Returns the values a field takes, for help text.
fn values_of(name: &str) -> Option<String> {
    Field::from_word(name).map(|f| one_of(f.values()))
}

/// Returns the diagnostic for a field with no (or a non-word) value.
fn missing_value(tok: &Token<'_>, name: &Token<'_>) -> Diagnostic {
    let message = match tok.kind {
        TokenKind::Number | TokenKind::Str => {
            format!(
                "expected a word as the value of `{}`, found {}",
                name.text,
                describe(tok)
            )
        }
        _ => format!("expected a value after `{}`", name.text),
    };
    let diag = Diagnostic::error("P004", message, name.span, "this field has no value");
    let diag = match tok.kind {
        TokenKind::Number | TokenKind::Str => diag.with_label(tok.span, "not a value word"),
        _ => diag,
    };
    let help = match (name.text, tok.kind) {
        ("speed", TokenKind::Number) => {
            "speeds are named `slow`, `normal` or `fast`; set their values with `param speed.slow = 0.3 m/s`"
                .to_string()
        }
        (n, _) => match values_of(n) {
            Some(values) => format!("`{n}` takes {values}, such as `{n} {}`", example_value(n)),
            None => "a field is a name and a value, such as `side left`".to_string(),
        },
    };
    diag.with_help(help)
}

/// Returns an example value of a documented field.
fn example_value(name: &str) -> &'static str {
    Field::from_word(name).map_or(Field::Side.example(), Field::example)
}

/// Parses an optional provenance: `from` then a string literal.
fn provenance<'s, 'a>(t: Toks<'s, 'a>, cx: &mut Cx) -> PResult<'s, 'a, Option<Node<String>>> {
    let Ok((rest, from)) = keyword("from")(t) else {
        return Ok((t, None));
    };
    let Ok((rest, lit)) = token(TokenKind::Str)(rest) else {
        let found = first(rest);
        return fail(
            Diagnostic::error(
                "P009",
                format!("expected a string after `from`, found {}", describe(&found)),
                found.span,
                "expected a string",
            )
            .with_label(from.span, "`from` introduces the sentence the rule came from")
            .with_help("write the sentence in double quotes: `from \"pass the car on the left\"`"),
        );
    };
    Ok((rest, Some(string_node(&lit, cx))))
}

/// Decodes a string literal, reporting unknown escapes (softly: the character is kept).
fn string_node(lit: &Token<'_>, cx: &mut Cx) -> Node<String> {
    let (text, bad) = unescape(lit.text, lit.span.start);
    for escape in bad {
        cx.soft.push(
            Diagnostic::error(
                "P008",
                format!("unknown escape `{}` in a string", escape.text),
                escape.span,
                "unknown escape",
            )
            .with_help("strings know `\\\"`, `\\\\`, `\\n` and `\\t`; write `\\\\` for a backslash"),
        );
    }
    Node::new(text, lit.span)
}

// ---------------------------------------------------------------------------------------------
// Class declarations
// ---------------------------------------------------------------------------------------------

/// Parses `class name words ":" kind words ["," "prompt" string] [comment]`.
fn class_decl<'s, 'a>(t: Toks<'s, 'a>, cx: &mut Cx) -> PResult<'s, 'a, ClassDecl> {
    let (t, _) = keyword("class")(t)?;
    let (t, name) = words_node(t)?;
    let Ok((t, _)) = token(TokenKind::Colon)(t) else {
        let tok = first(t);
        return fail(
            Diagnostic::error(
                "P020",
                "expected `:` after the class name",
                tok.span,
                "expected `:` here",
            )
            .with_label(name.span, "the class name")
            .with_help(format!(
                "write `class {}: region` (or soft obstacle, solid obstacle, agent)",
                name.node
            )),
        );
    };
    let (t, kind) = match words_node(t) {
        Ok(ok) => ok,
        Err(_) => {
            let tok = first(t);
            return fail(
                Diagnostic::error(
                    "P020",
                    "expected the class's kind after `:`",
                    tok.span,
                    "expected a kind here",
                )
                .with_help("a kind is `region`, `soft obstacle`, `solid obstacle` or `agent`"),
            );
        }
    };
    let (t, prompt) = class_prompt(t, cx)?;
    let (t, trailing_comment) = trailing_comment(t)?;
    let help = "a class declaration is `class NAME: KIND`, then optionally `, prompt \"...\"` and a `# comment`";
    let (t, _) = end_of_line(t, "after the class declaration", help)?;
    let decl = ClassDecl {
        name,
        kind,
        prompt,
        trailing_comment,
    };
    Ok((t, decl))
}

/// Parses one or more words into a node of the words joined by single spaces.
fn words_node<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Node<String>> {
    let count = t.iter().take_while(|w| w.kind == TokenKind::Word).count();
    let (words, rest) = t.split_at(count.min(t.len()));
    match (words.first(), words.last()) {
        (Some(head), Some(last)) => Ok((rest, Node::new(join_words(words), head.span.join(last.span)))),
        _ => Err(nom::Err::Error(Fail::from_error_kind(t, ErrorKind::Tag))),
    }
}

/// Parses an optional `, prompt "..."`.
fn class_prompt<'s, 'a>(t: Toks<'s, 'a>, cx: &mut Cx) -> PResult<'s, 'a, Option<Node<String>>> {
    let Ok((rest, _)) = token(TokenKind::Comma)(t) else {
        return Ok((t, None));
    };
    let Ok((rest, _)) = keyword("prompt")(rest) else {
        let tok = first(rest);
        return fail(
            Diagnostic::error(
                "P020",
                format!("expected `prompt` after `,`, found {}", describe(&tok)),
                tok.span,
                "expected `prompt`",
            )
            .with_help("the only option of a class declaration is its prompt: `, prompt \"bead curtain.\"`"),
        );
    };
    let Ok((rest, lit)) = token(TokenKind::Str)(rest) else {
        let tok = first(rest);
        return fail(
            Diagnostic::error(
                "P020",
                format!("expected a string after `prompt`, found {}", describe(&tok)),
                tok.span,
                "expected a string",
            )
            .with_help("write the prompt in double quotes: `prompt \"bead curtain.\"`"),
        );
    };
    Ok((rest, Some(string_node(&lit, cx))))
}

// ---------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------

/// Parses a parameter: `param name = value [unit] [comment]`.
fn param<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Param> {
    let (t, kw) = keyword("param")(t)?;
    let (t, name) = param_name(t, &kw)?;
    let (t, _) = equals(t, &name)?;
    let (t, value) = param_value(t, &name)?;
    let (t, trailing_comment) = trailing_comment(t)?;
    let help = "a parameter line ends after its value, its unit and an optional `# comment`";
    let (t, _) = end_of_line(t, "after the parameter value", help)?;
    Ok((
        t,
        Param {
            name,
            value,
            trailing_comment,
        },
    ))
}

/// Parses a dotted parameter name such as `speed.slow` (no spaces around the dots).
fn param_name<'s, 'a>(t: Toks<'s, 'a>, kw: &Token<'a>) -> PResult<'s, 'a, Node<String>> {
    let head = first(t);
    if head.kind != TokenKind::Word {
        let message = format!("expected a parameter name after `param`, found {}", describe(&head));
        return fail(
            Diagnostic::error("P015", message, head.span, "expected a name")
                .with_label(kw.span, "this starts a parameter")
                .with_help("write `param NAME = VALUE`, such as `param alpha = 3.0`"),
        );
    }
    let mut name = Node::new(head.text.to_string(), head.span);
    let mut t = t.get(1..).unwrap_or_default();
    while let Some(rest) = name_part(t, &mut name)? {
        t = rest;
    }
    Ok((t, name))
}

/// Appends `.word` to a dotted name when the input starts with it; returns the rest, or `None` when done.
fn name_part<'s, 'a>(t: Toks<'s, 'a>, name: &mut Node<String>) -> Result<Option<Toks<'s, 'a>>, nom::Err<Fail>> {
    let (Some(dot), Some(next)) = (t.first(), t.get(1)) else {
        return Ok(None);
    };
    if dot.kind != TokenKind::Dot || dot.spaced {
        return Ok(None);
    }
    if next.kind != TokenKind::Word || next.spaced {
        return fail(
            Diagnostic::error(
                "P015",
                "expected a word after `.` in the parameter name",
                next.span,
                "expected a word",
            )
            .with_label(dot.span, "after this `.`")
            .with_help("dotted names are written without spaces, such as `speed.slow`"),
        );
    }
    name.node.push('.');
    name.node.push_str(next.text);
    name.span = name.span.join(next.span);
    Ok(Some(t.get(2..).unwrap_or_default()))
}

/// Parses the `=` after a parameter name.
fn equals<'s, 'a>(t: Toks<'s, 'a>, name: &Node<String>) -> PResult<'s, 'a, Token<'a>> {
    if let Ok(ok) = token(TokenKind::Equals)(t) {
        return Ok(ok);
    }
    let tok = first(t);
    let help = match tok.kind {
        TokenKind::Colon => format!("parameters are set with `=`, not `:`: `param {} = ...`", name.node),
        _ => format!("write `param {} = VALUE`, such as `param alpha = 3.0`", name.node),
    };
    fail(
        Diagnostic::error(
            "P010",
            "expected `=` after the parameter name",
            tok.span,
            format!("expected `=`, found {}", describe(&tok)),
        )
        .with_label(name.span, "the parameter")
        .with_help(help),
    )
}

/// Parses a parameter value: a number with an optional unit, or a word.
fn param_value<'s, 'a>(t: Toks<'s, 'a>, name: &Node<String>) -> PResult<'s, 'a, Node<ParamValue>> {
    let tok = first(t);
    match tok.kind {
        TokenKind::Number => number_value(t),
        TokenKind::Word => word_value(t),
        _ => fail(
            Diagnostic::error(
                "P011",
                format!("expected a value for `{}`, found {}", name.node, describe(&tok)),
                tok.span,
                "expected a value",
            )
            .with_label(name.span, "the parameter")
            .with_help("a value is a number with an optional unit or a word, such as `1.0 m` or `paper`"),
        ),
    }
}

/// Returns at most the first 16 characters of `text`, marking a cut with `...`.
fn abbreviated(text: &str) -> String {
    match text.char_indices().nth(16) {
        Some((i, _)) => format!("{}...", text.get(..i).unwrap_or(text)),
        None => text.to_string(),
    }
}

/// Parses a number and its optional unit.
fn number_value<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Node<ParamValue>> {
    let (t, num) = token(TokenKind::Number)(t)?;
    let value: f64 = match num.text.parse() {
        Ok(v) if f64::is_finite(v) => v,
        _ => {
            return fail(
                Diagnostic::error(
                    "P012",
                    format!("number `{}` is too large", abbreviated(num.text)),
                    num.span,
                    "out of range",
                )
                .with_help("numbers must fit a 64-bit float"),
            )
        }
    };
    let (t, unit) = unit(t)?;
    let span = unit.as_ref().map_or(num.span, |u| num.span.join(u.span));
    let value = ParamValue::Number {
        value,
        text: num.text.to_string(),
        unit,
    };
    Ok((t, Node::new(value, span)))
}

/// Parses an optional unit: a word, optionally `/` and another word; it must be a known unit.
fn unit<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Option<Node<String>>> {
    let Some((text, span, rest)) = unit_tokens(t) else {
        return Ok((t, None));
    };
    match Unit::parse(&text) {
        Some(u) => Ok((rest, Some(Node::new(u.as_str().to_string(), span)))),
        None => fail(unknown_unit(&text, span)),
    }
}

/// Collects the tokens of a unit as written (`m`, `km/h`, `m / s`); returns its text, span and the rest.
fn unit_tokens<'s, 'a>(t: Toks<'s, 'a>) -> Option<(String, Span, Toks<'s, 'a>)> {
    let head = t.first().filter(|w| w.kind == TokenKind::Word)?;
    let rest = t.get(1..).unwrap_or_default();
    match (rest.first(), rest.get(1)) {
        (Some(slash), Some(per)) if slash.kind == TokenKind::Slash && per.kind == TokenKind::Word => {
            let text = format!("{}/{}", head.text, per.text);
            Some((text, head.span.join(per.span), rest.get(2..).unwrap_or_default()))
        }
        _ => Some((head.text.to_string(), head.span, rest)),
    }
}

/// Returns the diagnostic for a unit the language does not know, with a did-you-mean.
fn unknown_unit(text: &str, span: Span) -> Diagnostic {
    let diag = Diagnostic::error("P014", format!("unknown unit `{text}`"), span, "unknown unit");
    let known = "units are `m`, `cm`, `mm` for lengths and `m/s`, `km/h`, `cm/s` for speeds";
    match closest_unit(text) {
        Some(u) => diag.with_help(format!("did you mean `{}`? {known}", u.as_str())),
        None => diag.with_help(known),
    }
}

/// Returns the known unit closest to `text` (by a common spelling, or the fuzzy matcher), if close enough.
fn closest_unit(text: &str) -> Option<Unit> {
    let lower = text.to_lowercase();
    let spelled = match lower.as_str() {
        "meter" | "meters" | "metre" | "metres" => Some(Unit::Metre),
        "mps" | "meters/second" | "metres/second" | "m/sec" => Some(Unit::MetrePerSecond),
        "kph" | "kmh" | "km/hr" => Some(Unit::KilometrePerHour),
        _ => None,
    };
    spelled.or_else(|| closest(&lower, Unit::WORDS.iter().copied()).and_then(Unit::parse))
}

/// Parses a word value; a unit on its own is reported (it needs a number).
fn word_value<'s, 'a>(t: Toks<'s, 'a>) -> PResult<'s, 'a, Node<ParamValue>> {
    if let Some(u) = unit_tokens(t).and_then(|(text, _, _)| Unit::parse(&text)) {
        let span = unit_tokens(t).map_or(first(t).span, |(_, span, _)| span);
        return fail(
            Diagnostic::error(
                "P013",
                format!("unit `{}` with no number", u.as_str()),
                span,
                "expected a number before the unit",
            )
            .with_help(format!(
                "write the number before the unit, such as `1.0 {}`",
                u.as_str()
            )),
        );
    }
    let (rest, word) = token(TokenKind::Word)(t)?;
    Ok((rest, Node::new(ParamValue::Word(word.text.to_string()), word.span)))
}
