//! The canonical formatter.
//!
//! Canonical form: items start in column 0; one space after `:`; `, ` between fields;
//! ` from "..."` with the escapes `\"`, `\\`, `\n`, `\t`; parameters as
//! `param name = value unit`; a trailing comment two spaces after the item; comments
//! kept verbatim after `#` (only trailing whitespace is dropped); at most one blank
//! line in a row and none at the start or the end; the scope only where the source
//! wrote it; numbers as written; lines end with `\n`.

use crate::ast::{ClassDecl, Field, File, Item, Node, Param, ParamValue, Rule, Span};
use crate::diag::Diagnostic;
use crate::parser::parse;
use std::fmt::Write as _;

/// Returns the canonical text of a file.
pub fn format_file(file: &File) -> String {
    let mut out = String::new();
    for item in canonical_items(file) {
        write_item(&mut out, &item.node);
        out.push('\n');
    }
    out
}

/// Formats source text; refuses a file with parse errors and checks that formatting kept its meaning.
///
/// Returns the parse diagnostics when the file does not parse, or one internal error
/// (`P099`) when the formatted text does not parse back to the same tree.
pub fn format_source(src: &str) -> Result<String, Vec<Diagnostic>> {
    let parsed = parse(src);
    if parsed.has_errors() {
        return Err(parsed.diagnostics);
    }
    let text = format_file(&parsed.file);
    let again = parse(&text);
    if again.has_errors() || !same_tree(&parsed.file, &again.file) {
        return Err(vec![meaning_changed()]);
    }
    Ok(text)
}

/// Returns whether two files are the same once blank lines are normalised and spans ignored.
pub fn same_tree(a: &File, b: &File) -> bool {
    normalised(a).eq_ignoring_spans(&normalised(b))
}

/// Returns the file with the blank-line rules of the canonical form applied.
pub fn normalised(file: &File) -> File {
    File {
        items: canonical_items(file).into_iter().cloned().collect(),
    }
}

/// Returns the items to print: no leading or trailing blank, no two blanks in a row.
fn canonical_items(file: &File) -> Vec<&Node<Item>> {
    let mut items: Vec<&Node<Item>> = Vec::with_capacity(file.items.len());
    for item in &file.items {
        let blank = matches!(item.node, Item::Blank);
        let after_blank = items.last().is_none_or(|last| matches!(last.node, Item::Blank));
        if !(blank && after_blank) {
            items.push(item);
        }
    }
    while items.last().is_some_and(|last| matches!(last.node, Item::Blank)) {
        items.pop();
    }
    items
}

/// Returns the internal error reported when formatting would change a file.
fn meaning_changed() -> Diagnostic {
    Diagnostic::error(
        "P099",
        "the formatter would change the meaning of this file",
        Span::new(0, 0),
        "formatting this file failed",
    )
    .with_help("this is a bug in the formatter; the file was left unchanged, please report it with the file")
}

/// Appends one item without its newline.
fn write_item(out: &mut String, item: &Item) {
    match item {
        Item::Rule(rule) => write_rule(out, rule),
        Item::Param(param) => write_param(out, param),
        Item::Class(class) => write_class(out, class),
        Item::Comment(text) => write_comment(out, text),
        Item::Blank => {}
    }
}

/// Appends `#` and a comment's text.
fn write_comment(out: &mut String, text: &str) {
    out.push('#');
    out.push_str(text);
}

/// Appends a trailing comment, two spaces after the item.
fn write_trailing(out: &mut String, comment: Option<&Node<String>>) {
    if let Some(c) = comment {
        out.push_str("  ");
        write_comment(out, &c.node);
    }
}

/// Appends a rule.
fn write_rule(out: &mut String, rule: &Rule) {
    if let Some(scope) = &rule.scope {
        out.push_str(scope.node.word());
        out.push(' ');
    }
    out.push_str(rule.target.node.as_str());
    out.push(':');
    for (i, field) in rule.fields.iter().enumerate() {
        out.push_str(if i == 0 { " " } else { ", " });
        write_field(out, &field.node);
    }
    if let Some(sentence) = &rule.provenance {
        out.push_str(" from ");
        write_string(out, &sentence.node);
    }
    write_trailing(out, rule.trailing_comment.as_ref());
}

/// Appends `class name: kind[, prompt "..."]`.
fn write_class(out: &mut String, class: &ClassDecl) {
    out.push_str("class ");
    out.push_str(&class.name.node);
    out.push_str(": ");
    out.push_str(&class.kind.node);
    if let Some(prompt) = &class.prompt {
        out.push_str(", prompt ");
        write_string(out, &prompt.node);
    }
    write_trailing(out, class.trailing_comment.as_ref());
}

/// Appends `name value`.
fn write_field(out: &mut String, field: &Field) {
    out.push_str(&field.name.node);
    out.push(' ');
    out.push_str(&field.value.node);
}

/// Appends a double-quoted string with its escapes.
pub fn write_string(out: &mut String, text: &str) {
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            _ => out.push(c),
        }
    }
    out.push('"');
}

/// Appends a parameter.
fn write_param(out: &mut String, param: &Param) {
    let _ = write!(out, "param {} = ", param.name.node);
    match &param.value.node {
        ParamValue::Number { text, unit, .. } => {
            out.push_str(text);
            if let Some(u) = unit {
                out.push(' ');
                out.push_str(&u.node);
            }
        }
        ParamValue::Word(word) => out.push_str(word),
    }
    write_trailing(out, param.trailing_comment.as_ref());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_the_canonical_way() {
        let src = "\n\n  online   car :side left,speed slow   from \"a \\\"b\\\"\"#c  \n\n\n#x\nparam  margin=1.0m\n\n";
        let out = format_source(src).unwrap();
        assert_eq!(
            out,
            "online car: side left, speed slow from \"a \\\"b\\\"\"  #c\n\n#x\nparam margin = 1.0 m\n"
        );
        assert_eq!(format_source(&out).unwrap(), out);
    }

    #[test]
    fn refuses_files_with_errors() {
        let errs = format_source("car side left\n").unwrap_err();
        assert_eq!(errs.first().map(|d| d.code), Some("P002"));
    }

    #[test]
    fn empty_file_formats_to_nothing() {
        assert_eq!(format_source("").unwrap(), "");
        assert_eq!(format_source("\n\n\r\n").unwrap(), "");
    }
}
