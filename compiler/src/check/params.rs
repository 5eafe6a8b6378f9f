//! Parameter checks: names, units, value kinds and ranges, all read from the parameter
//! table (`vocab::params`).
//!
//! Codes: E110 unknown parameter, E111 parameter given twice, E112 wrong or unknown
//! unit, E113 number where a word is needed or the other way round, E114 value out
//! of range (the table's ranges and relations), E115 unknown mode. Lengths are
//! converted to metres and speeds to metres per second; a parameter with an error keeps
//! its default so one mistake does not cascade.

use crate::model::ParamSetting;
use grammar::ast::{Item, Param, ParamValue};
use grammar::{Diagnostic, File, Span};
use std::collections::HashMap;
use vocab::params::{self, ParamSpec, ParamValue as Value, Quantity};
use vocab::suggest::{closest, one_of};
use vocab::{Params, Unit};

/// Returns what a parameter measures, or `None` for an unknown name.
pub fn quantity(name: &str) -> Option<Quantity> {
    params::PARAMS.iter().find(|p| p.name == name).map(|p| p.quantity)
}

/// Checks every `param` line; returns the effective parameters and the settings in source order.
pub fn check_params(file: &File, diags: &mut Vec<Diagnostic>) -> (Params, Vec<ParamSetting>) {
    let mut values = Params::default();
    let mut settings: Vec<ParamSetting> = Vec::new();
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for item in &file.items {
        let Item::Param(param) = &item.node else { continue };
        let Some(spec) = params::PARAMS.iter().find(|p| p.name == param.name.node) else {
            diags.push(unknown_param(param));
            continue;
        };
        if let Some(first) = seen.get(spec.name) {
            diags.push(given_twice(spec.name, param.name.span, *first));
            continue;
        }
        seen.insert(spec.name, param.name.span);
        if let Some(value) = type_value(spec, param, diags) {
            // `type_value` gives a value of the parameter's own kind.
            spec.set(&mut values, value);
            settings.push(ParamSetting {
                name: spec.name.to_string(),
                span: item.span,
                value_span: param.value.span,
            });
        }
    }
    check_ranges(&values, &settings, diags);
    (values, settings)
}

fn type_value(spec: &ParamSpec, param: &Param, diags: &mut Vec<Diagnostic>) -> Option<Value> {
    let (name, span) = (spec.name, param.value.span);
    let result = match (&param.value.node, spec.quantity) {
        (ParamValue::Word(w), Quantity::Word) => spec.parse_word(w).ok_or_else(|| unknown_word(spec, w, span)),
        (ParamValue::Number { text, .. }, Quantity::Word) => Err(Diagnostic::error(
            "E113",
            format!("`{name}` takes a word, found the number `{text}`"),
            span,
            "expected a word",
        )
        .with_help(word_help(spec))),
        (ParamValue::Word(w), _) => Err(Diagnostic::error(
            "E113",
            format!("`{name}` takes a number, found the word `{w}`"),
            span,
            "expected a number",
        )
        .with_help(number_help(spec))),
        (ParamValue::Number { value, unit, .. }, _) => convert(spec, *value, unit.as_ref()).map(Value::Number),
    };
    result.map_err(|d| diags.push(d)).ok()
}

fn word_help(spec: &ParamSpec) -> String {
    let examples: Vec<String> = spec
        .words()
        .iter()
        .map(|w| format!("`param {} = {w}`", spec.name))
        .collect();
    format!("write {}", examples.join(" or "))
}

fn number_help(spec: &ParamSpec) -> String {
    let (name, default) = (spec.name, spec.default_value());
    match spec.quantity.si_unit() {
        Some(u) => format!("write a number with a unit, e.g. `param {name} = {default} {u}` (the default)"),
        None => format!("write a number, e.g. `param {name} = {default}` (the default)"),
    }
}

fn unknown_word(spec: &ParamSpec, word: &str, span: Span) -> Diagnostic {
    let diag = Diagnostic::error(
        "E115",
        format!("unknown {} `{word}`: expected {}", spec.name, one_of(spec.words())),
        span,
        format!("not a {}", spec.name),
    );
    match closest(word, spec.words().iter().copied()) {
        Some(best) => diag.with_help(format!("did you mean `{best}`?")),
        None => diag.with_help(spec.help),
    }
}

/// Converts a number with an optional unit to SI, reporting a unit of the wrong kind.
fn convert(spec: &ParamSpec, value: f64, written: Option<&grammar::Node<String>>) -> Result<f64, Diagnostic> {
    let Some(u) = written else { return Ok(value) };
    let name = spec.name;
    let dimension = spec.quantity.dimension();
    match (Unit::parse(&u.node), dimension) {
        (Some(unit), Some(d)) if unit.dimension() == d => Ok(unit.to_si(value)),
        (Some(unit), None) => Err(unit_error(
            format!(
                "`{name}` has no unit, found {} unit `{}`",
                unit.dimension().noun(),
                u.node
            ),
            u.span,
            format!("write `param {name} = {value}`"),
        )),
        (Some(unit), Some(d)) => Err(unit_error(
            format!(
                "`{name}` is {}, found {} unit `{}`",
                spec.quantity.noun(),
                unit.dimension().noun(),
                u.node
            ),
            u.span,
            format!("write {}", one_of(&units_of(d))),
        )),
        (None, _) => Err(unit_error(
            format!("unknown unit `{}`", u.node),
            u.span,
            match dimension {
                Some(d) => format!("`{name}` takes {}", one_of(&units_of(d))),
                None => format!("`{name}` has no unit"),
            },
        )),
    }
}

fn units_of(dimension: vocab::Dimension) -> Vec<&'static str> {
    dimension.units().map(Unit::word).collect()
}

fn unit_error(message: String, span: Span, help: String) -> Diagnostic {
    Diagnostic::error("E112", message, span, "wrong unit").with_help(help)
}

fn unknown_param(param: &Param) -> Diagnostic {
    let name = &param.name.node;
    let diag = Diagnostic::error(
        "E110",
        format!("unknown parameter `{name}`"),
        param.name.span,
        "not a parameter",
    );
    match closest(name, params::names()) {
        Some(best) => diag.with_help(format!("did you mean `{best}`?")),
        None => diag.with_help(format!(
            "the parameters are {}",
            one_of(&params::names().collect::<Vec<_>>())
        )),
    }
}

fn given_twice(name: &str, again: Span, first: Span) -> Diagnostic {
    Diagnostic::error(
        "E111",
        format!("parameter `{name}` given twice"),
        again,
        "given again here",
    )
    .with_label(first, "first given here")
    .with_help("each parameter is set at most once; remove one of them")
}

/// Reports every broken range and relation of the table (E114), at the first parameter
/// involved that the file sets; a violation of defaults alone cannot happen.
fn check_ranges(values: &Params, settings: &[ParamSetting], diags: &mut Vec<Diagnostic>) {
    for violation in values.violations() {
        let mut spans = violation
            .params
            .iter()
            .filter_map(|n| settings.iter().find(|s| s.name == *n).map(|s| (n, s.value_span)));
        let Some((_, primary)) = spans.next() else { continue };
        let mut diag = Diagnostic::error("E114", violation.message, primary, "out of range").with_help(violation.help);
        for (n, span) in spans {
            diag = diag.with_label(span, format!("`{n}` set here"));
        }
        diags.push(diag);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use grammar::ast::Node;
    use vocab::Mode;

    fn n<T>(t: T) -> Node<T> {
        Node::new(t, Span::new(0, 1))
    }

    fn param(name: &str, value: ParamValue) -> Node<Item> {
        n(Item::Param(Param {
            name: n(name.into()),
            value: n(value),
            trailing_comment: None,
        }))
    }

    fn num(value: f64, unit: Option<&str>) -> ParamValue {
        ParamValue::Number {
            value,
            text: value.to_string(),
            unit: unit.map(|u| n(u.to_string())),
        }
    }

    fn run(items: Vec<Node<Item>>) -> (Params, Vec<&'static str>) {
        let mut diags = Vec::new();
        let (p, _) = check_params(&File { items }, &mut diags);
        (p, diags.iter().map(|d| d.code).collect())
    }

    #[test]
    fn units_convert_to_si() {
        let (p, c) = run(vec![
            param("margin", num(50.0, Some("cm"))),
            param("z_min", num(30.0, Some("mm"))),
            param("speed.fast", num(3.6, Some("km/h"))),
            param("speed.slow", num(20.0, Some("cm/s"))),
            param("h_max", num(1.0, None)),
        ]);
        assert!(c.is_empty(), "{c:?}");
        assert_eq!(p.margin_m, 0.5);
        assert_eq!(p.z_min_m, 0.03);
        assert_eq!(p.speed_fast_mps, 1.0);
        assert_eq!(p.speed_slow_mps, 0.2);
        assert_eq!(p.h_max_m, 1.0);
    }

    #[test]
    fn each_mistake_has_its_code() {
        assert_eq!(run(vec![param("alpah", num(3.0, None))]).1, ["E110"]);
        assert_eq!(
            run(vec![param("tau", num(1.0, None)), param("tau", num(2.0, None))]).1,
            ["E111"]
        );
        assert_eq!(run(vec![param("margin", num(1.0, Some("m/s")))]).1, ["E112"]);
        assert_eq!(run(vec![param("alpha", num(1.0, Some("m")))]).1, ["E112"]);
        assert_eq!(run(vec![param("margin", num(1.0, Some("ft")))]).1, ["E112"]);
        assert_eq!(run(vec![param("alpha", ParamValue::Word("big".into()))]).1, ["E113"]);
        assert_eq!(run(vec![param("mode", num(1.0, None))]).1, ["E113"]);
        assert_eq!(run(vec![param("mode", ParamValue::Word("papr".into()))]).1, ["E115"]);
        assert_eq!(
            run(vec![param("mode", ParamValue::Word("paper".into()))]).0.mode,
            Mode::Paper
        );
    }

    #[test]
    fn ranges_are_checked() {
        for (name, v) in [
            ("alpha", 0.0),
            ("margin", -1.0),
            ("tau", 256.0),
            ("tau", -1.0),
            ("tau", 1e9),
            ("c_min", -1.0),
            ("c_max", 300.0),
            ("robot_radius", -0.1),
            ("speed.slow", 0.0),
            ("speed.fast", 2.0),
            ("max_speed", -1.0),
        ] {
            let (_, c) = run(vec![param(name, num(v, None))]);
            assert!(c.contains(&"E114"), "{name} = {v}: {c:?}");
        }
        assert_eq!(
            run(vec![param("c_min", num(200.0, None)), param("c_max", num(100.0, None))]).1,
            ["E114"]
        );
        assert_eq!(run(vec![param("z_min", num(2.0, None))]).1, ["E114"]);
        assert!(
            run(vec![param("c_max", num(255.0, None)), param("tau", num(0.0, None))])
                .1
                .is_empty()
        );
        assert!(run(vec![param("alpha", num(f64::INFINITY, None))]).1.contains(&"E114"));
    }

    #[test]
    fn the_speed_classes_must_be_ordered() {
        let (_, c) = run(vec![
            param("speed.slow", num(1.0, Some("m/s"))),
            param("speed.normal", num(0.5, Some("m/s"))),
        ]);
        assert_eq!(c, ["E114"]);
    }

    #[test]
    fn lowering_max_speed_below_a_default_speed_points_at_max_speed() {
        let mut diags = Vec::new();
        let items = vec![param("max_speed", num(1.0, None))];
        check_params(&File { items }, &mut diags);
        let d = diags.first().unwrap();
        assert_eq!(d.code, "E114");
        assert!(d.message.contains("speed.fast"), "{}", d.message);
    }
}
