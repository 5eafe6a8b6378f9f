//! `normc explain FILE` end to end: real rule files through the whole compiler.

use compiler::compile::compile;
use compiler::explain::explain_program;
use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use compiler::render::{render, ErrorFormat};
use std::path::Path;

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
}

fn explain_file(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let name = format!("{}", path.file_name().unwrap().to_string_lossy());
    let compilation = compile(&Source::new(name, text), &context());
    let errors: Vec<_> = compilation
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .cloned()
        .collect();
    assert!(
        errors.is_empty(),
        "{}",
        render(&errors, &compilation.source, ErrorFormat::Plain, false)
    );
    explain_program(&compilation)
}

#[test]
fn explain_inputs_snapshots() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/explain_inputs");
    let mut paths: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    paths.sort();
    assert!(paths.len() >= 3);
    for path in paths {
        let stem = path.file_stem().unwrap().to_string_lossy().to_string();
        insta::assert_snapshot!(format!("explain_{stem}"), explain_file(&path));
    }
}

#[test]
fn every_example_rule_file_explains_each_object() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rules");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "norm") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let compilation = compile(&Source::new("rules.norm", text), &context());
        let out = explain_program(&compilation);
        let Some(program) = &compilation.program else {
            assert!(out.contains("nothing to explain"), "{}: {out}", path.display());
            continue;
        };
        seen += 1;
        for object in &program.objects {
            assert!(
                out.contains(&format!("\n{} (", object.class)),
                "{}: {}",
                path.display(),
                object.class
            );
            if let Some(op) = &object.directional {
                let p = &program.params;
                let at = |t| runtime::gradient::directional_cost(op.side, p.mode, t, p.alpha, p.c_min, p.c_max);
                let edges = format!("left edge {}, centre {}, right edge {}", at(0.0), at(0.5), at(1.0));
                assert!(out.contains(&edges), "{}: {edges}", path.display());
            }
        }
        assert!(out.contains("\nparameters\n"));
    }
    assert!(seen > 0, "no example rule file compiled");
}
