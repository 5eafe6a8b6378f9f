//! A GBNF grammar of the rule language for llama.cpp's `grammar` field: the model can
//! only write rule lines over the ontology's classes, or one `# refusal:` comment.

use compiler::ontology::Ontology;
use std::fmt::Write as _;
use vocab::Field;

/// Returns a GBNF grammar of up to four rule lines, or a refusal comment.
pub fn rule_grammar(ontology: &Ontology) -> String {
    let mut targets = vec![literal("robot")];
    targets.extend(ontology.classes().iter().map(|c| literal(&c.name)));
    let mut g = String::new();
    let _ = writeln!(
        g,
        "root ::= refusal | rule (\"\\n\" rule (\"\\n\" rule (\"\\n\" rule)?)?)?"
    );
    let _ = writeln!(g, "rule ::= target \": \" field (\", \" field (\", \" field)?)?");
    let _ = writeln!(g, "target ::= {}", targets.join(" | "));
    let fields: Vec<String> = Field::ALL
        .iter()
        .map(|f| format!("{} {}", literal(&format!("{} ", f.word())), f.word()))
        .collect();
    let _ = writeln!(g, "field ::= {}", fields.join(" | "));
    for field in Field::ALL {
        let values: Vec<String> = field.values().iter().map(|v| literal(v)).collect();
        let _ = writeln!(g, "{} ::= {}", field.word(), values.join(" | "));
    }
    let _ = writeln!(g, "refusal ::= \"# refusal: \" [^\\n]{{1,160}}");
    g
}

/// Returns a GBNF string literal.
fn literal(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_every_class_and_the_field_values() {
        let g = rule_grammar(&Ontology::embedded());
        assert!(g.contains("\"manhole cover\""));
        assert!(g.contains("\"robot\" | \"road\""));
        assert!(g.starts_with("root ::= refusal | rule"));
        assert!(g.contains("traversable ::= \"yes\" | \"no\""));
    }

    #[test]
    fn escapes_quotes() {
        assert_eq!(literal("a\"b"), "\"a\\\"b\"");
    }
}
