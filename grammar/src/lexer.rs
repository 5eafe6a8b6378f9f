//! The lexer: turns one line of a rule file into tokens with byte spans.
//!
//! Lines never continue onto the next one, so the lexer works a line at a time and
//! always ends the token list with an [`TokenKind::Eol`] token. Lexical problems
//! (a stray character, an unterminated string, a malformed number) become tokens of
//! their own so the parser can report them with context instead of failing early.

use crate::ast::Span;
use nom::branch::alt;
use nom::bytes::complete::take_while;
use nom::character::complete::{anychar, char, digit1, satisfy};
use nom::combinator::{opt, recognize};
use nom::sequence::{pair, preceded, tuple};
use nom::IResult;

/// What kind of token a piece of text is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TokenKind {
    /// A word: a letter or `_`, then letters, digits, `_` or `-`.
    Word,
    /// A well-formed number such as `3`, `-0.5` or `150`.
    Number,
    /// A terminated string literal, quotes included in the text.
    Str,
    /// `:`
    Colon,
    /// `,`
    Comma,
    /// `=`
    Equals,
    /// `.`
    Dot,
    /// `/`
    Slash,
    /// `#` and the rest of the line.
    Comment,
    /// A string literal that reaches the end of the line without its closing quote.
    Unterminated,
    /// Something that starts like a number but is not one (`1.2.3`, `3.`, `.5`).
    BadNumber,
    /// A character that starts no token.
    Junk,
    /// The end of the line (zero-width).
    Eol,
}

/// One token of a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Token<'a> {
    /// What it is.
    pub kind: TokenKind,
    /// The text as written.
    pub text: &'a str,
    /// Where it was written.
    pub span: Span,
    /// Whether whitespace (or the start of the line) comes right before it.
    pub spaced: bool,
}

/// Lexes one line (without its newline) that starts at byte `offset`, appending to `out`.
pub fn lex_line<'a>(line: &'a str, offset: usize, out: &mut Vec<Token<'a>>) {
    let mut rest = line;
    loop {
        let trimmed = rest.trim_start_matches(' ');
        let trimmed = if trimmed.starts_with(char::is_whitespace) {
            trimmed.trim_start()
        } else {
            trimmed
        };
        let spaced = trimmed.len() != rest.len() || rest.len() == line.len();
        rest = trimmed;
        let start = offset + (line.len() - rest.len());
        let Some((kind, text, next)) = next_token(rest) else {
            out.push(Token {
                kind: TokenKind::Eol,
                text: "",
                span: Span::new(start, start),
                spaced,
            });
            return;
        };
        let span = Span::new(start, start + text.len());
        out.push(Token {
            kind,
            text,
            span,
            spaced,
        });
        rest = next;
    }
}

/// Returns the next token's kind and text and the remaining input, or `None` at the end.
fn next_token(input: &str) -> Option<(TokenKind, &str, &str)> {
    if input.is_empty() {
        return None;
    }
    if let Ok((rest, text)) = word(input) {
        return Some((TokenKind::Word, text, rest));
    }
    if let Ok((rest, text)) = comment(input) {
        return Some((TokenKind::Comment, text, rest));
    }
    if input.starts_with('"') {
        return Some(string(input));
    }
    if let Ok((rest, text)) = number_chunk(input) {
        return Some(number(text, rest, input));
    }
    punct_or_junk(input)
}

/// Returns the punctuation token or the single stray character at the start of `input`.
fn punct_or_junk(input: &str) -> Option<(TokenKind, &str, &str)> {
    let (rest, c) = anychar::<_, nom::error::Error<&str>>(input).ok()?;
    let kind = match c {
        ':' => TokenKind::Colon,
        ',' => TokenKind::Comma,
        '=' => TokenKind::Equals,
        '.' => TokenKind::Dot,
        '/' => TokenKind::Slash,
        _ => TokenKind::Junk,
    };
    let text = input.get(..input.len() - rest.len())?;
    Some((kind, text, rest))
}

/// Returns whether `c` may start a word.
pub fn is_word_start(c: char) -> bool {
    c.is_alphabetic() || c == '_' || is_combining_mark(c)
}

/// Returns whether `c` may continue a word.
pub fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_' || c == '-' || is_combining_mark(c)
}

/// Returns whether `c` is a combining mark of the common Unicode blocks (accents written apart).
fn is_combining_mark(c: char) -> bool {
    matches!(c, '\u{0300}'..='\u{036F}' | '\u{1AB0}'..='\u{1AFF}' | '\u{1DC0}'..='\u{1DFF}'
        | '\u{20D0}'..='\u{20FF}' | '\u{FE20}'..='\u{FE2F}' | '\u{200D}')
}

/// Recognises a word.
fn word(input: &str) -> IResult<&str, &str> {
    let (rest, _) = satisfy(is_word_start)(input)?;
    let ascii = rest
        .bytes()
        .take_while(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'-'))
        .count();
    let (rest, _) = match rest.get(ascii..) {
        Some(tail) if !tail.starts_with(|c: char| !c.is_ascii() && is_word_char(c)) => (tail, ()),
        _ => take_while(is_word_char)(rest).map(|(r, _)| (r, ()))?,
    };
    let len = input.len() - rest.len();
    Ok((rest, input.get(..len).unwrap_or(input)))
}

/// Recognises a comment: `#` and everything up to the end of the line.
fn comment(input: &str) -> IResult<&str, &str> {
    recognize(preceded(char('#'), take_while(|_| true)))(input)
}

/// Recognises the maximal run that starts like a number: `-`? then a digit or `.digit`.
fn number_chunk(input: &str) -> IResult<&str, &str> {
    let start = alt((digit1, recognize(pair(char('.'), digit1))));
    recognize(tuple((
        opt(char('-')),
        start,
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '.' || c == '_'),
    )))(input)
}

/// Recognises a well-formed number: `-`? digits, then optionally `.` digits.
fn well_formed_number(input: &str) -> IResult<&str, &str> {
    recognize(tuple((opt(char('-')), digit1, opt(pair(char('.'), digit1)))))(input)
}

/// Splits a number-like chunk into a number token, leaving an adjacent unit (`1.0m`) for the next token.
fn number<'a>(chunk: &'a str, after: &'a str, input: &'a str) -> (TokenKind, &'a str, &'a str) {
    let bad = (TokenKind::BadNumber, chunk, after);
    let Ok((suffix, digits)) = well_formed_number(chunk) else {
        return bad;
    };
    let unit_follows = suffix.starts_with(|c: char| c.is_ascii_alphabetic()) && !suffix.contains('.');
    if suffix.is_empty() || (unit_follows && !looks_like_exponent(suffix)) {
        let rest = input.get(digits.len()..).unwrap_or(after);
        return (TokenKind::Number, digits, rest);
    }
    bad
}

/// Returns whether a number's suffix is an exponent such as `e5` or `E-3`.
fn looks_like_exponent(suffix: &str) -> bool {
    let mut chars = suffix.chars();
    matches!(chars.next(), Some('e' | 'E')) && matches!(chars.next(), Some('0'..='9' | '-' | '+'))
}

/// Lexes a string literal that starts at the beginning of `input` (which starts with `"`).
fn string(input: &str) -> (TokenKind, &str, &str) {
    let mut escaped = false;
    for (i, c) in input.char_indices().skip(1) {
        match (escaped, c) {
            (true, _) => escaped = false,
            (false, '\\') => escaped = true,
            (false, '"') => {
                let end = i + 1;
                let text = input.get(..end).unwrap_or(input);
                let rest = input.get(end..).unwrap_or("");
                return (TokenKind::Str, text, rest);
            }
            _ => {}
        }
    }
    (TokenKind::Unterminated, input, "")
}

/// A problem inside a string literal: an unknown escape at `span`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BadEscape {
    /// The escape as written, such as `\q`.
    pub text: String,
    /// Where it was written.
    pub span: Span,
}

/// Decodes the body of a string literal (quotes included in `literal`) starting at byte `offset`.
///
/// Returns the text and every unknown escape; an unknown escape keeps its character.
pub fn unescape(literal: &str, offset: usize) -> (String, Vec<BadEscape>) {
    let body = literal
        .strip_prefix('"')
        .and_then(|s| s.strip_suffix('"'))
        .unwrap_or(literal);
    let mut out = String::with_capacity(body.len());
    let mut bad = Vec::new();
    let mut chars = body.char_indices();
    while let Some((i, c)) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        let Some((_, e)) = chars.next() else { break };
        match escape_char(e) {
            Some(d) => out.push(d),
            None => {
                let start = offset + 1 + i;
                bad.push(BadEscape {
                    text: format!("\\{e}"),
                    span: Span::new(start, start + 1 + e.len_utf8()),
                });
                out.push(e);
            }
        }
    }
    (out, bad)
}

/// Returns the character an escape letter stands for.
fn escape_char(e: char) -> Option<char> {
    match e {
        '"' => Some('"'),
        '\\' => Some('\\'),
        'n' => Some('\n'),
        't' => Some('\t'),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(line: &str) -> Vec<(TokenKind, &str)> {
        let mut out = Vec::new();
        lex_line(line, 0, &mut out);
        out.into_iter().map(|t| (t.kind, t.text)).collect()
    }

    #[test]
    fn lexes_a_rule() {
        use TokenKind::*;
        assert_eq!(
            kinds("online car: side left, speed slow # hi"),
            vec![
                (Word, "online"),
                (Word, "car"),
                (Colon, ":"),
                (Word, "side"),
                (Word, "left"),
                (Comma, ","),
                (Word, "speed"),
                (Word, "slow"),
                (Comment, "# hi"),
                (Eol, "")
            ]
        );
    }

    #[test]
    fn lexes_numbers_and_units() {
        use TokenKind::*;
        assert_eq!(
            kinds("-0.5 m/s 1.0m 1.2.3 3. .5 1e5"),
            vec![
                (Number, "-0.5"),
                (Word, "m"),
                (Slash, "/"),
                (Word, "s"),
                (Number, "1.0"),
                (Word, "m"),
                (BadNumber, "1.2.3"),
                (BadNumber, "3."),
                (BadNumber, ".5"),
                (BadNumber, "1e5"),
                (Eol, "")
            ]
        );
    }

    #[test]
    fn lexes_strings() {
        use TokenKind::*;
        assert_eq!(
            kinds(r#""a \" b" "open"#),
            vec![(Str, r#""a \" b""#), (Unterminated, r#""open"#), (Eol, "")]
        );
        let (text, bad) = unescape(r#""x\ty\q""#, 10);
        assert_eq!(text, "x\tyq");
        assert_eq!(
            bad,
            vec![BadEscape {
                text: "\\q".into(),
                span: Span::new(15, 17)
            }]
        );
    }

    #[test]
    fn lexes_non_ascii_words_and_junk() {
        use TokenKind::*;
        assert_eq!(
            kinds("草坪：;"),
            vec![(Word, "草坪"), (Junk, "："), (Junk, ";"), (Eol, "")]
        );
    }

    #[test]
    fn spans_are_offset() {
        let mut out = Vec::new();
        lex_line("  car", 7, &mut out);
        assert_eq!(out.first().map(|t| t.span), Some(Span::new(9, 12)));
        assert_eq!(out.get(1).map(|t| t.span), Some(Span::new(12, 12)));
    }
}
