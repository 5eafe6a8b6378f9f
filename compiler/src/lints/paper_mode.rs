//! L308 paper-mode: the rule file selects the paper's experiment mode.
//!
//! What it does: reports `param mode = paper`.
//! Why: the paper's equations infer every object's traversability from LiDAR alone, so
//! a person or a car LiDAR misses reads as free floor, and classes no rule names are
//! ignored. It is kept as a baseline for experiments; a robot should run the default.
//! Example: `param mode = paper` -> "mode `paper` is an experiment mode".

use super::{Lint, LintInput};
use grammar::ast::{Item, ParamValue};
use grammar::Diagnostic;
use vocab::Mode;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L308",
    name: "paper-mode",
    summary: "the rule file selects the paper's experiment mode",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for item in &input.file.items {
        let Item::Param(param) = &item.node else { continue };
        if param.name.node != "mode" {
            continue;
        }
        let ParamValue::Word(word) = &param.value.node else {
            continue;
        };
        if Mode::from_word(word) != Some(Mode::Paper) {
            continue;
        }
        let diag = Diagnostic::warning(
            "L308",
            "mode `paper` is an experiment mode",
            param.value.span,
            "people and solid obstacles LiDAR misses read as free",
        );
        out.push(
            diag.with_help(
                "the paper's equations are kept as a baseline; drop the line to drive with the default mode",
            ),
        );
    }
    out
}
