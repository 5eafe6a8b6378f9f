//! Lints: warnings about rules that are legal but probably not what was meant.
//!
//! One file per lint; each exports a [`Lint`] with its code, name and summary and a
//! function over the [`LintInput`]. [`all`] lists them for `normc lint --list` and
//! `explain`; [`run`] runs every lint. Lints are warnings, except L301 (unknown
//! object), which is an error under `--strict`.

pub mod declared_known;
pub mod duplicate_rule;
pub mod empty_file;
pub mod fast_near_vulnerable;
pub mod missing_unit;
pub mod no_effect;
pub mod paper_mode;
pub mod shadowed_offline;
pub mod traversable_region;
pub mod unknown_object;

use crate::model::{Checked, Context, Source};
use grammar::{Diagnostic, File};

/// What a lint reads: the syntax tree, the checked file and the context.
#[derive(Debug, Clone, Copy)]
pub struct LintInput<'a> {
    /// The syntax tree.
    pub file: &'a File,
    /// The checked file.
    pub checked: &'a Checked,
    /// The source text.
    pub source: &'a Source,
    /// The ontology and options.
    pub ctx: &'a Context,
}

/// One lint: its stable code, a short name, a one-line summary and the check itself.
#[derive(Debug, Clone, Copy)]
pub struct Lint {
    /// Stable code such as `L303`.
    pub code: &'static str,
    /// Short kebab-case name such as `duplicate-rule`.
    pub name: &'static str,
    /// One-line summary.
    pub summary: &'static str,
    /// Runs the lint.
    pub run: fn(&LintInput) -> Vec<Diagnostic>,
}

static ALL: [Lint; 10] = [
    unknown_object::LINT,
    no_effect::LINT,
    duplicate_rule::LINT,
    shadowed_offline::LINT,
    fast_near_vulnerable::LINT,
    traversable_region::LINT,
    missing_unit::LINT,
    paper_mode::LINT,
    empty_file::LINT,
    declared_known::LINT,
];

/// Returns every lint, sorted by code.
pub fn all() -> &'static [Lint] {
    &ALL
}

/// Returns the lint with a code or name.
pub fn find(key: &str) -> Option<&'static Lint> {
    ALL.iter().find(|l| l.code.eq_ignore_ascii_case(key) || l.name == key)
}

/// Runs every lint and returns their diagnostics (unsorted).
pub fn run(input: &LintInput) -> Vec<Diagnostic> {
    ALL.iter().flat_map(|l| (l.run)(input)).collect()
}

/// Returns a target's name for messages: `` `car` `` or `the robot`.
pub(crate) fn target_name(class: Option<&str>) -> String {
    class.map_or_else(|| "the robot".to_string(), |c| format!("`{c}`"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn registry_is_sorted_unique_and_documented() {
        let codes: Vec<&str> = all().iter().map(|l| l.code).collect();
        let mut sorted = codes.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(codes, sorted);
        for lint in all() {
            assert!(crate::codes::page(lint.code).is_some(), "{} has no page", lint.code);
            assert!(find(lint.name).is_some());
        }
    }
}
