//! Text that came from the server, made safe to store and to show.
//!
//! [`Redactor`] removes the API key from everything normc writes (record files, cache
//! entries, diagnostics, traces) in any of the forms a server may echo it in: as is, in
//! any ASCII case, with `-`, `_` and spaces exchanged (a name folded by the checker),
//! with JSON `\uXXXX` escapes of any of its characters (at any depth of nesting,
//! `\\u002d`), with backslash escapes such as `\/` or `\-`, percent-encoded (UTF-8), as
//! HTML character references, and base64-encoded on its own. A run of at least
//! [`MIN_FRAGMENT`] consecutive characters of the key is redacted too, so a key cut
//! short (the checker quotes the first words of an unknown name) does not leak its start.
//!
//! [`visible`] escapes control characters in text that goes into a diagnostic, so a
//! server cannot write terminal escapes to stderr or into JSON diagnostics.

use serde_json::Value;
use std::borrow::Cow;

/// What replaces the key.
pub const REDACTED: &str = "[redacted]";

/// The shortest run of the key's characters that is redacted on its own (the whole key
/// when it is shorter).
pub const MIN_FRAGMENT: usize = 8;

/// Finds and replaces an API key in every escaping.
#[derive(Clone, Default)]
pub struct Redactor {
    /// The key's characters; empty when there is no key.
    secret: Vec<char>,
    /// Encodings searched for literally (base64 forms of the key).
    literals: Vec<String>,
}

impl std::fmt::Debug for Redactor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Redactor(redacted)")
    }
}

impl Redactor {
    /// Creates a redactor for a key; `None` or an empty key redacts nothing.
    pub fn new(secret: Option<&str>) -> Redactor {
        let secret = secret.unwrap_or("");
        if secret.is_empty() {
            return Redactor::default();
        }
        let mut literals = Vec::new();
        for alphabet in [BASE64, BASE64_URL] {
            let encoded = base64(secret.as_bytes(), alphabet);
            literals.push(encoded.trim_end_matches('=').to_string());
        }
        literals.retain(|l| l.len() >= 4);
        Redactor {
            secret: secret.chars().collect(),
            literals,
        }
    }

    /// Returns whether there is a key to redact.
    pub fn is_active(&self) -> bool {
        !self.secret.is_empty()
    }

    /// Returns the text with every echo of the key replaced by `[redacted]`.
    pub fn redact<'t>(&self, text: &'t str) -> Cow<'t, str> {
        if !self.is_active() {
            return Cow::Borrowed(text);
        }
        let mut out = String::new();
        let mut copied = 0;
        let mut i = 0;
        while i < text.len() {
            if let Some(end) = self.match_at(text, i) {
                out.push_str(&text[copied..i]);
                out.push_str(REDACTED);
                copied = end;
                i = end;
            } else {
                i += text[i..].chars().next().map_or(1, char::len_utf8);
            }
        }
        if copied == 0 && out.is_empty() {
            return Cow::Borrowed(text);
        }
        out.push_str(&text[copied..]);
        Cow::Owned(out)
    }

    /// Redacts a string in place.
    pub fn redact_string(&self, text: &mut String) {
        if let Cow::Owned(clean) = self.redact(text) {
            *text = clean;
        }
    }

    /// Redacts every string (and object key) of a JSON value.
    pub fn redact_value(&self, value: &mut Value) {
        if !self.is_active() {
            return;
        }
        match value {
            Value::String(s) => self.redact_string(s),
            Value::Array(items) => items.iter_mut().for_each(|v| self.redact_value(v)),
            Value::Object(map) => {
                let entries = std::mem::take(map);
                for (mut k, mut v) in entries {
                    self.redact_string(&mut k);
                    self.redact_value(&mut v);
                    map.insert(k, v);
                }
            }
            Value::Null | Value::Bool(_) | Value::Number(_) => {}
        }
    }

    /// Returns the end of an echo of the key that starts at byte `start`.
    fn match_at(&self, text: &str, start: usize) -> Option<usize> {
        if let Some(end) = self.match_chars(text, start) {
            return Some(end);
        }
        let rest = &text[start..];
        let literal = self.literals.iter().find(|l| rest.starts_with(l.as_str()))?;
        // Base64 padding goes with it.
        let padding = rest[literal.len()..].bytes().take(2).take_while(|b| *b == b'=').count();
        Some(start + literal.len() + padding)
    }

    /// Matches the key, or a run of at least [`MIN_FRAGMENT`] of its characters (the
    /// checker quotes the start of a name, a server may cut the key), the longest.
    fn match_chars(&self, text: &str, start: usize) -> Option<usize> {
        let lead = text[start..].chars().next()?;
        let escaped = matches!(lead, '\\' | '%' | '&');
        let need = MIN_FRAGMENT.min(self.secret.len());
        let mut best: Option<usize> = None;
        for from in 0..=(self.secret.len() - need) {
            // A run can only start where the key has this character (or an escape starts).
            if !escaped && !same(lead, self.secret[from]) {
                continue;
            }
            let mut at = start;
            let mut matched = 0;
            for &c in &self.secret[from..] {
                match encoded_char_at(text, at, c) {
                    Some(end) => {
                        at = end;
                        matched += 1;
                    }
                    None => break,
                }
            }
            if matched >= need && best.is_none_or(|b| at > b) {
                best = Some(at);
            }
        }
        best
    }
}

/// Returns the end of one encoding of `c` at byte `at`: the character itself, backslashes
/// and the character (`\/`), backslashes and `uXXXX` (a UTF-16 surrogate pair too), `%XX`
/// per UTF-8 byte, or `&#N;` / `&#xH;`. ASCII case is ignored, and `-`, `_` and white
/// space stand for each other (as `vocab::fold` folds names).
fn encoded_char_at(text: &str, at: usize, c: char) -> Option<usize> {
    let rest = &text[at..];
    let first = rest.chars().next()?;
    if same(first, c) {
        return Some(at + first.len_utf8());
    }
    let decoded = match first {
        '\\' => backslash_escape_at(text, at),
        '%' => percent_at(text, at),
        '&' => entity_at(text, at),
        _ => None,
    };
    decoded.filter(|(d, _)| same(*d, c)).map(|(_, end)| end)
}

/// Whether a character of the text stands for a character of the key.
fn same(found: char, wanted: char) -> bool {
    let separator = |c: char| c == '-' || c == '_' || c.is_whitespace();
    found == wanted
        || (wanted.is_ascii() && found.eq_ignore_ascii_case(&wanted))
        || (separator(found) && separator(wanted))
}

/// Decodes backslashes followed by `uXXXX` (or a surrogate pair), or by one character.
fn backslash_escape_at(text: &str, at: usize) -> Option<(char, usize)> {
    let after = skip_backslashes(text, at)?;
    if let Some((unit, end)) = hex_unit_at(text, after) {
        if let Some(c) = char::from_u32(u32::from(unit)) {
            return Some((c, end));
        }
        // A high surrogate: the low one follows, with its own backslashes.
        let low_start = skip_backslashes(text, end)?;
        let (low, low_end) = hex_unit_at(text, low_start)?;
        let c = char::decode_utf16([unit, low]).next()?.ok()?;
        return Some((c, low_end));
    }
    let next = text[after..].chars().next()?;
    Some((next, after + next.len_utf8()))
}

/// Returns the position after one or more backslashes at `at`.
fn skip_backslashes(text: &str, at: usize) -> Option<usize> {
    let rest = &text[at..];
    let count = rest.len() - rest.trim_start_matches('\\').len();
    (count > 0).then_some(at + count)
}

/// Reads `uXXXX` at `at`.
fn hex_unit_at(text: &str, at: usize) -> Option<(u16, usize)> {
    let digits = text.get(at..at + 5)?;
    let hex = digits.strip_prefix('u').or_else(|| digits.strip_prefix('U'))?;
    if !hex.chars().all(|h| h.is_ascii_hexdigit()) {
        return None;
    }
    Some((u16::from_str_radix(hex, 16).ok()?, at + 5))
}

/// Decodes `%XX` (one to four of them, a UTF-8 sequence).
fn percent_at(text: &str, at: usize) -> Option<(char, usize)> {
    let byte_at = |pos: usize| {
        let hex = text.get(pos..pos + 3)?.strip_prefix('%')?;
        hex.chars()
            .all(|h| h.is_ascii_hexdigit())
            .then(|| u8::from_str_radix(hex, 16).ok())?
    };
    let first = byte_at(at)?;
    let len = match first {
        0x00..=0x7f => 1,
        0xc0..=0xdf => 2,
        0xe0..=0xef => 3,
        0xf0..=0xf7 => 4,
        _ => return None,
    };
    let mut bytes = vec![first];
    for i in 1..len {
        bytes.push(byte_at(at + 3 * i)?);
    }
    let c = std::str::from_utf8(&bytes).ok()?.chars().next()?;
    Some((c, at + 3 * len))
}

/// Decodes `&#N;` or `&#xH;`.
fn entity_at(text: &str, at: usize) -> Option<(char, usize)> {
    let rest = text[at..].strip_prefix("&#")?;
    let end = rest.find(';').filter(|&e| e <= 10)?;
    let number = &rest[..end];
    let code = match number.strip_prefix('x').or_else(|| number.strip_prefix('X')) {
        Some(hex) => u32::from_str_radix(hex, 16).ok()?,
        None => number.parse::<u32>().ok()?,
    };
    Some((char::from_u32(code)?, at + 2 + end + 1))
}

const BASE64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
const BASE64_URL: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

fn base64(bytes: &[u8], alphabet: &[u8; 64]) -> String {
    let mut out = String::new();
    for chunk in bytes.chunks(3) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |acc, (i, b)| acc | (u32::from(*b) << (16 - 8 * i)));
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(char::from(alphabet[((n >> (18 - 6 * i)) & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// Returns text with control and invisible characters named (`<U+001B>`, see
/// `vocab::text::visible`). Line feeds stay when `newlines` is true (a multi-line help),
/// else they are named too.
pub fn visible(text: &str, newlines: bool) -> Cow<'_, str> {
    if newlines {
        vocab::text::visible(text)
    } else {
        vocab::text::visible_line(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KEY: &str = "sk-Test/Key-42";

    fn r() -> Redactor {
        Redactor::new(Some(KEY))
    }

    #[test]
    fn redacts_the_key_in_every_escaping() {
        let echoes = [
            KEY.to_string(),
            KEY.to_uppercase(),
            "sk\\u002dTest\\/Key\\u002D42".to_string(),
            "sk\\\\u002dTest\\\\/Key\\\\u002d42".to_string(),
            KEY.chars().map(|c| format!("\\u{:04x}", u32::from(c))).collect(),
            "sk%2DTest%2fKey-42".to_string(),
            "sk&#45;Test&#x2F;Key&#45;42".to_string(),
            "sk test/key_42".to_string(),
            base64(KEY.as_bytes(), BASE64),
            base64(KEY.as_bytes(), BASE64_URL).trim_end_matches('=').to_string(),
        ];
        for echo in echoes {
            let text = format!("before {echo} after");
            assert_eq!(r().redact(&text), "before [redacted] after", "{echo}");
        }
    }

    #[test]
    fn leaves_other_text_alone_and_handles_no_key() {
        let text = "sk-Tes is not the key, nor sk- alone; 中文 \\u00";
        assert!(matches!(r().redact(text), Cow::Borrowed(_)));
        assert_eq!(Redactor::new(None).redact(KEY), KEY);
        assert_eq!(Redactor::new(Some("")).redact(KEY), KEY);
    }

    #[test]
    fn redacts_json_values_keys_included() {
        let mut v = serde_json::json!({"a": [KEY, {"x": "sk\\u002dTest/Key-42"}], KEY: 1});
        r().redact_value(&mut v);
        let text = v.to_string();
        assert!(!text.contains("Test"), "{text}");
    }

    #[test]
    fn runs_of_the_key_are_redacted_too() {
        assert_eq!(r().redact("`sk test/key: side left`"), "`[redacted]: side left`");
        assert_eq!(r().redact("Key-42 and more"), "Key-42 and more", "6 characters stay");
        assert_eq!(Redactor::new(Some("abc")).redact("xabcx ab"), "x[redacted]x ab");
    }

    #[test]
    fn non_bmp_keys_match_surrogate_pairs() {
        let red = Redactor::new(Some("k😀y"));
        assert_eq!(red.redact("k\\ud83d\\ude00y"), REDACTED);
    }

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(visible("\u{1b}[31mred\u{7}\r", true), "<U+001B>[31mred<U+0007><U+000D>");
        assert_eq!(visible("a\nb", true), "a\nb");
        assert_eq!(visible("a\nb", false), "a<U+000A>b");
        assert_eq!(visible("\u{9b}x\u{202e}", false), "<U+009B>x<U+202E>");
        assert!(matches!(visible("plain 中文", false), Cow::Borrowed(_)));
    }
}
