//! Text shown to people: invisible and control characters made visible, and letters of
//! another script that look like Latin ones named.
//!
//! Every human-facing output (diagnostics, `explain`, a tick's warnings) passes the text it
//! did not write itself (names, sentences, labels, a server's words) through [`visible`],
//! so a rule file or a model's answer cannot move the cursor, clear the screen or set the
//! terminal's title, and a NUL or a byte-order mark inside a name is seen. JSON output
//! keeps the raw text (JSON escapes control characters itself).

use std::borrow::Cow;
use std::fmt::Write as _;

/// Returns whether a character is invisible or moves the terminal: C0 and C1 controls
/// (except line feed and tab), DEL, the byte-order mark, zero-width characters and the
/// bidirectional controls.
pub fn is_invisible(c: char) -> bool {
    match c {
        '\n' | '\t' => false,
        c if c.is_control() => true,
        '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}' | '\u{2060}'..='\u{2069}' | '\u{feff}' | '\u{61c}' => true,
        _ => false,
    }
}

/// Returns the text with every invisible character written as `<U+XXXX>` (unchanged and
/// not copied when it has none).
pub fn visible(text: &str) -> Cow<'_, str> {
    if !text.chars().any(is_invisible) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if is_invisible(c) {
            let _ = write!(out, "<U+{:04X}>", u32::from(c));
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// Returns the text as [`visible`] does, with line feeds named too (for text that must
/// stay on one line, such as a model's answer quoted in a message).
pub fn visible_line(text: &str) -> Cow<'_, str> {
    match visible(text) {
        Cow::Borrowed(t) if !t.contains('\n') => Cow::Borrowed(t),
        shown => Cow::Owned(shown.replace('\n', "<U+000A>")),
    }
}

/// Returns a one-character stand-in for an invisible character in a source snippet, so
/// columns stay aligned: the Unicode control pictures for C0 and DEL (`␛` for ESC), `�`
/// for the others.
pub fn picture(c: char) -> char {
    match u32::from(c) {
        n @ 0..=0x1f => char::from_u32(0x2400 + n).unwrap_or('\u{fffd}'),
        0x7f => '\u{2421}',
        _ => '\u{fffd}',
    }
}

/// Letters of the Cyrillic and Greek scripts that look like Latin ones, with the Latin
/// letter and the script.
const LOOKALIKES: &[(char, char, &str)] = &[
    ('а', 'a', "Cyrillic"),
    ('в', 'b', "Cyrillic"),
    ('е', 'e', "Cyrillic"),
    ('ё', 'e', "Cyrillic"),
    ('к', 'k', "Cyrillic"),
    ('м', 'm', "Cyrillic"),
    ('н', 'h', "Cyrillic"),
    ('о', 'o', "Cyrillic"),
    ('р', 'p', "Cyrillic"),
    ('с', 'c', "Cyrillic"),
    ('т', 't', "Cyrillic"),
    ('у', 'y', "Cyrillic"),
    ('х', 'x', "Cyrillic"),
    ('і', 'i', "Cyrillic"),
    ('ј', 'j', "Cyrillic"),
    ('ѕ', 's', "Cyrillic"),
    ('ԁ', 'd', "Cyrillic"),
    ('һ', 'h', "Cyrillic"),
    ('ԛ', 'q', "Cyrillic"),
    ('ԝ', 'w', "Cyrillic"),
    ('А', 'A', "Cyrillic"),
    ('В', 'B', "Cyrillic"),
    ('Е', 'E', "Cyrillic"),
    ('К', 'K', "Cyrillic"),
    ('М', 'M', "Cyrillic"),
    ('Н', 'H', "Cyrillic"),
    ('О', 'O', "Cyrillic"),
    ('Р', 'P', "Cyrillic"),
    ('С', 'C', "Cyrillic"),
    ('Т', 'T', "Cyrillic"),
    ('Х', 'X', "Cyrillic"),
    ('І', 'I', "Cyrillic"),
    ('α', 'a', "Greek"),
    ('ε', 'e', "Greek"),
    ('ι', 'i', "Greek"),
    ('κ', 'k', "Greek"),
    ('ν', 'v', "Greek"),
    ('ο', 'o', "Greek"),
    ('ρ', 'p', "Greek"),
    ('τ', 't', "Greek"),
    ('υ', 'u', "Greek"),
    ('χ', 'x', "Greek"),
    ('Α', 'A', "Greek"),
    ('Β', 'B', "Greek"),
    ('Ε', 'E', "Greek"),
    ('Η', 'H', "Greek"),
    ('Ι', 'I', "Greek"),
    ('Κ', 'K', "Greek"),
    ('Μ', 'M', "Greek"),
    ('Ν', 'N', "Greek"),
    ('Ο', 'O', "Greek"),
    ('Ρ', 'P', "Greek"),
    ('Τ', 'T', "Greek"),
    ('Χ', 'X', "Greek"),
];

/// A letter of another script that looks like a Latin one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Lookalike {
    /// The letter as written.
    pub letter: char,
    /// The Latin letter it looks like.
    pub latin: char,
    /// Its script (`Cyrillic`, `Greek`).
    pub script: &'static str,
}

impl Lookalike {
    /// Returns `the Cyrillic letter а (U+0430), which looks like the Latin a`.
    pub fn describe(&self) -> String {
        format!(
            "the {} letter {} (U+{:04X}), which looks like the Latin {}",
            self.script,
            self.letter,
            u32::from(self.letter),
            self.latin
        )
    }
}

/// Returns the look-alike letters of a word that also has Latin letters (a word written
/// wholly in Cyrillic or Greek is a word of that language, not a disguise).
pub fn lookalikes(word: &str) -> Vec<Lookalike> {
    if !word.chars().any(|c| c.is_ascii_alphabetic()) {
        return Vec::new();
    }
    let mut found: Vec<Lookalike> = Vec::new();
    for c in word.chars() {
        let Some(&(letter, latin, script)) = LOOKALIKES.iter().find(|(l, _, _)| *l == c) else {
            continue;
        };
        if !found.iter().any(|f| f.letter == letter) {
            found.push(Lookalike { letter, latin, script });
        }
    }
    found
}

/// Returns the word with its look-alike letters replaced by the Latin ones.
pub fn delookalike(word: &str) -> String {
    let found = lookalikes(word);
    word.chars()
        .map(|c| found.iter().find(|f| f.letter == c).map_or(c, |f| f.latin))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_and_invisible_characters_are_named() {
        assert!(matches!(visible("car: side left"), Cow::Borrowed(_)));
        assert_eq!(visible("a\u{1b}]0;x\u{7}b"), "a<U+001B>]0;x<U+0007>b");
        assert_eq!(visible("\u{feff}car\u{0}"), "<U+FEFF>car<U+0000>");
        assert_eq!(visible("two\nlines\tok"), "two\nlines\tok");
        assert_eq!(visible("\u{202e}txt"), "<U+202E>txt");
        assert_eq!(visible("\r"), "<U+000D>");
        assert_eq!(picture('\u{1b}'), '␛');
        assert_eq!(picture('\u{0}'), '␀');
        assert_eq!(picture('\u{7f}'), '␡');
    }

    #[test]
    fn look_alike_letters_in_a_latin_word_are_named() {
        let found = lookalikes("cаr");
        assert_eq!(found.len(), 1);
        assert_eq!(
            found[0].describe(),
            "the Cyrillic letter а (U+0430), which looks like the Latin a"
        );
        assert_eq!(delookalike("cаr"), "car");
        assert!(lookalikes("car").is_empty());
        assert!(lookalikes("машина").is_empty(), "a Russian word is not a disguise");
        assert!(lookalikes("草坪").is_empty());
    }
}
