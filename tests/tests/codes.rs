//! Every diagnostic code that the sources emit has an explain page, and every page is used.

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Returns every `"X123"` string literal (X one of the code families) in the crates' sources.
fn emitted_codes() -> Vec<(String, PathBuf)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    for dir in ["grammar/src", "compiler/src", "compiler/nl/src", "compiler/cli/src"] {
        rust_files(&root.join(dir), &mut files);
    }
    let mut codes = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap_or_default();
        let bytes = text.as_bytes();
        for i in 0..bytes.len().saturating_sub(5) {
            let window = &bytes[i..i + 6];
            let is_code = window[0] == b'"'
                && b"PESLTM".contains(&window[1])
                && window[2..5].iter().all(u8::is_ascii_digit)
                && window[5] == b'"';
            if is_code {
                codes.push((String::from_utf8_lossy(&window[1..5]).into_owned(), file.clone()));
            }
        }
    }
    codes
}

#[test]
fn every_emitted_code_has_a_page() {
    let missing: Vec<_> = emitted_codes()
        .into_iter()
        .filter(|(code, _)| compiler::codes::page(code).is_none())
        .map(|(code, file)| format!("{code} (in {})", file.display()))
        .collect();
    assert!(
        missing.is_empty(),
        "codes without a page in compiler/docs/codes: {missing:?}"
    );
}

#[test]
fn every_page_is_emitted_somewhere() {
    let emitted: Vec<String> = emitted_codes().into_iter().map(|(c, _)| c).collect();
    let unused: Vec<_> = compiler::codes::all()
        .filter(|c| !emitted.iter().any(|e| e == c))
        .collect();
    assert!(unused.is_empty(), "pages for codes no source emits: {unused:?}");
}
