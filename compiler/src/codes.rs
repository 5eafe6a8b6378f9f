//! The registry of diagnostic codes and their explain pages.
//!
//! Each code has one page in `compiler/docs/codes/CODE.md` with the sections
//! *What it means*, *Why* and *Example*; the build embeds them all. Code families:
//! `P` parse, `E` check errors, `S` safety, `L` lints (warnings by default),
//! `T` natural-language text front end, `M` model (LLM) back end.

include!(concat!(env!("OUT_DIR"), "/code_pages.rs"));

/// Returns the explain page of a code (case-insensitive), if it exists.
pub fn page(code: &str) -> Option<&'static str> {
    let code = code.trim().to_ascii_uppercase();
    CODE_PAGES.iter().find(|(c, _)| *c == code).map(|(_, p)| *p)
}

/// Returns the one-line title of a code: the page's first heading without the code.
pub fn title(code: &str) -> Option<&'static str> {
    let first = page(code)?.lines().next()?;
    Some(
        first
            .trim_start_matches('#')
            .trim()
            .split_once(':')
            .map_or(first, |(_, t)| t.trim()),
    )
}

/// Iterates over every documented code, sorted.
pub fn all() -> impl Iterator<Item = &'static str> {
    CODE_PAGES.iter().map(|(c, _)| *c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_page_has_the_three_sections() {
        for (code, page) in CODE_PAGES {
            assert!(
                page.starts_with(&format!("# {code}: ")),
                "{code}: first line must be `# {code}: title`"
            );
            for section in ["## What it means", "## Why", "## Example"] {
                assert!(page.contains(section), "{code}: missing `{section}`");
            }
        }
    }

    #[test]
    fn lookup_is_case_insensitive() {
        if let Some((code, _)) = CODE_PAGES.first() {
            assert!(page(&code.to_ascii_lowercase()).is_some());
        }
        assert!(page("Z999").is_none());
    }
}
