//! L307 missing-unit: a length or speed parameter written without a unit.
//!
//! What it does: reports `param NAME = NUMBER` without a unit when the parameter is
//! a length (margin, z_min, h_max, robot_radius) or a speed (speed.*, max_speed).
//! Why: the value is taken in SI units (metres, metres per second); `margin = 50`
//! meant as centimetres would be fifty metres. Writing the unit removes the doubt.
//! Example: `param margin = 1` -> "`margin` has no unit: assumed metres".

use super::{Lint, LintInput};
use crate::check::params::quantity;
use grammar::ast::{Item, ParamValue};
use grammar::Diagnostic;
use vocab::params::Quantity;

/// The lint's registry entry.
pub const LINT: Lint = Lint {
    code: "L307",
    name: "missing-unit",
    summary: "a length or speed parameter is written without a unit",
    run,
};

fn run(input: &LintInput) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for item in &input.file.items {
        let Item::Param(param) = &item.node else { continue };
        let ParamValue::Number { text, unit: None, .. } = &param.value.node else {
            continue;
        };
        let name = &param.name.node;
        let (assumed, unit) = match quantity(name) {
            Some(Quantity::Length) => ("metres", "m"),
            Some(Quantity::Speed) => ("metres per second", "m/s"),
            _ => continue,
        };
        let diag = Diagnostic::warning(
            "L307",
            format!("`{name}` has no unit: assumed {assumed}"),
            param.value.span,
            format!("read as `{text} {unit}`"),
        );
        out.push(diag.with_help(format!("write the unit: `param {name} = {text} {unit}`")));
    }
    out
}
