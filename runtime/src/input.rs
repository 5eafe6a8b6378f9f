//! Checks on JSON and YAML text before a parser sees it.
//!
//! The YAML parser takes time quadratic in the nesting depth of flow collections (100,000
//! nested `[` cost a minute before any type error), so every JSON and YAML input of the
//! project (frames, programs, the ontology, the lexicon, the LLM configuration) is first
//! scanned here in one linear pass: a depth beyond [`MAX_NESTING`] is refused with the
//! line it is reached on. No input of the project nests deeper than six levels.

/// The deepest nesting of `[` and `{` an input may have.
pub const MAX_NESTING: usize = 64;

/// Returns an error naming the line where the nesting of `[` / `{` first exceeds `max`.
///
/// Brackets inside quoted strings (`"..."` with `\` escapes, `'...'` with `''`) and YAML
/// comments (`#` at the start of a line or after white space) do not count.
pub fn check_nesting(text: &str, max: usize) -> Result<(), String> {
    let mut depth = 0usize;
    let mut line = 1usize;
    let mut quote: Option<char> = None;
    let mut escaped = false;
    let mut comment = false;
    let mut previous = '\n';
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\n' {
            line += 1;
            comment = false;
        }
        match quote {
            _ if comment => {}
            Some('"') if escaped => escaped = false,
            Some('"') if c == '\\' => escaped = true,
            Some('\'') if c == '\'' && chars.peek() == Some(&'\'') => {
                chars.next();
            }
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None => match c {
                '"' | '\'' => quote = Some(c),
                '#' if previous.is_whitespace() => comment = true,
                '[' | '{' => {
                    depth += 1;
                    if depth > max {
                        return Err(format!(
                            "nesting deeper than {max} levels of `[` or `{{` at line {line}: no input of normnav nests this deep"
                        ));
                    }
                }
                ']' | '}' => depth = depth.saturating_sub(1),
                _ => {}
            },
        }
        previous = c;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deep_flow_nesting_is_refused_in_linear_time() {
        let deep = format!("points: {}{}\n", "[".repeat(100_000), "]".repeat(100_000));
        let e = check_nesting(&deep, MAX_NESTING).unwrap_err();
        assert!(e.starts_with("nesting deeper than 64 levels"), "{e}");
        assert!(check_nesting("{\"points\": [[1, 2, 3]], \"objects\": [{\"box\": [0, 0, 1, 1]}]}", 4).is_ok());
        assert!(check_nesting("a: [[[[x]]]]", 3).is_err());
    }

    #[test]
    fn brackets_in_strings_and_comments_do_not_count() {
        assert!(check_nesting(r#"{"label": "[[[[[", "b": '{{{{''{{'}"#, 2).is_ok());
        assert!(check_nesting("a: 1 # [[[[[[\nb: \"\\\"[[[[\"", 1).is_ok());
        assert!(
            check_nesting("a#b: [[[", 2).is_err(),
            "`#` inside a word starts no comment"
        );
        assert_eq!(
            check_nesting("a: 1\nb: [[[", 2).unwrap_err(),
            "nesting deeper than 2 levels of `[` or `{` at line 2: no input of normnav nests this deep"
        );
    }
}
