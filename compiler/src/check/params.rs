//! Parameter checks: names, units, value kinds and ranges.
//!
//! Codes: E110 unknown parameter, E111 parameter given twice, E112 wrong or unknown
//! unit, E113 number where a word is needed or the other way round, E114 value out
//! of range, E115 unknown mode. Lengths are converted to metres and speeds to metres
//! per second; a parameter with an error keeps its default so one mistake does not
//! cascade.

use super::suggest::{closest, one_of};
use crate::model::ParamSetting;
use grammar::ast::{Item, Param, ParamValue};
use grammar::{Diagnostic, File, Span};
use runtime::program::{Mode, Params};
use std::collections::HashMap;

/// What a parameter measures, which decides its units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A plain number (alpha, tau, costs).
    Unitless,
    /// A length: m, cm, mm.
    Length,
    /// A speed: m/s, km/h, cm/s.
    Speed,
    /// A word (`mode`).
    Word,
}

impl Quantity {
    /// Returns the units of the quantity.
    pub fn units(self) -> &'static [&'static str] {
        match self {
            Self::Length => &["m", "cm", "mm"],
            Self::Speed => &["m/s", "km/h", "cm/s"],
            Self::Unitless | Self::Word => &[],
        }
    }

    /// Returns the SI unit the value is assumed to be in when written without one.
    pub fn si_unit(self) -> Option<&'static str> {
        match self {
            Self::Length => Some("m"),
            Self::Speed => Some("m/s"),
            Self::Unitless | Self::Word => None,
        }
    }

    fn noun(self) -> &'static str {
        match self {
            Self::Length => "a length",
            Self::Speed => "a speed",
            Self::Unitless => "a plain number",
            Self::Word => "a word",
        }
    }
}

/// Every parameter name with what it measures.
pub const PARAMS: &[(&str, Quantity)] = &[
    ("alpha", Quantity::Unitless),
    ("margin", Quantity::Length),
    ("tau", Quantity::Unitless),
    ("c_min", Quantity::Unitless),
    ("c_max", Quantity::Unitless),
    ("speed.slow", Quantity::Speed),
    ("speed.normal", Quantity::Speed),
    ("speed.fast", Quantity::Speed),
    ("max_speed", Quantity::Speed),
    ("z_min", Quantity::Length),
    ("h_max", Quantity::Length),
    ("robot_radius", Quantity::Length),
    ("mode", Quantity::Word),
];

/// Returns what a parameter measures, or `None` for an unknown name.
pub fn quantity(name: &str) -> Option<Quantity> {
    PARAMS.iter().find(|(n, _)| *n == name).map(|(_, q)| *q)
}

/// Returns a unit's quantity and the number its values are divided by to get SI units.
pub fn unit(unit: &str) -> Option<(Quantity, f64)> {
    let unit = grammar::ast::Unit::parse(unit)?;
    let quantity = match unit.dimension() {
        grammar::ast::Dimension::Length => Quantity::Length,
        grammar::ast::Dimension::Speed => Quantity::Speed,
    };
    Some((quantity, unit.per_si()))
}

/// Converts a value to SI: divides by the unit's divisor and rounds to 12 significant digits,
/// so that decimal input stays decimal (`5.4 km/h` is 1.5 m/s, `35 cm` is 0.35 m).
pub fn to_si(value: f64, divisor: f64) -> f64 {
    if divisor == 1.0 {
        return value;
    }
    let exact = value / divisor;
    format!("{exact:.11e}").parse().unwrap_or(exact)
}

/// A typed parameter value.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Value {
    Number(f64),
    Mode(Mode),
}

/// Checks every `param` line; returns the effective parameters and the settings in source order.
pub fn check_params(file: &File, diags: &mut Vec<Diagnostic>) -> (Params, Vec<ParamSetting>) {
    let mut params = Params::default();
    let mut settings: Vec<ParamSetting> = Vec::new();
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for item in &file.items {
        let Item::Param(param) = &item.node else { continue };
        let Some((name, q)) = PARAMS.iter().find(|(n, _)| *n == param.name.node) else {
            diags.push(unknown_param(param));
            continue;
        };
        if let Some(first) = seen.get(name) {
            diags.push(given_twice(name, param.name.span, *first));
            continue;
        }
        seen.insert(name, param.name.span);
        if let Some(value) = type_value(name, *q, param, diags) {
            set(&mut params, name, value);
            let setting = ParamSetting {
                name: name.to_string(),
                span: item.span,
                value_span: param.value.span,
            };
            settings.push(setting);
        }
    }
    check_ranges(&params, &settings, diags);
    (params, settings)
}

fn type_value(name: &str, q: Quantity, param: &Param, diags: &mut Vec<Diagnostic>) -> Option<Value> {
    let span = param.value.span;
    let result = match (&param.value.node, q) {
        (ParamValue::Word(w), Quantity::Word) => mode(w).map(Value::Mode).ok_or_else(|| unknown_mode(w, span)),
        (ParamValue::Number { text, .. }, Quantity::Word) => Err(Diagnostic::error(
            "E113",
            format!("`{name}` takes a word, found the number `{text}`"),
            span,
            "expected a word",
        )
        .with_help("write `param mode = default` or `param mode = paper`")),
        (ParamValue::Word(w), _) => Err(Diagnostic::error(
            "E113",
            format!("`{name}` takes a number, found the word `{w}`"),
            span,
            "expected a number",
        )
        .with_help(number_help(name, q))),
        (ParamValue::Number { value, unit, .. }, _) => convert(name, q, *value, unit.as_ref()).map(Value::Number),
    };
    result.map_err(|d| diags.push(d)).ok()
}

fn number_help(name: &str, q: Quantity) -> String {
    let default = numeric(&Params::default(), name).unwrap_or(1.0);
    match q.si_unit() {
        Some(u) => format!("write a number with a unit, e.g. `param {name} = {default} {u}` (the default)"),
        None => format!("write a number, e.g. `param {name} = {default}` (the default)"),
    }
}

fn mode(word: &str) -> Option<Mode> {
    match word {
        "default" => Some(Mode::Default),
        "paper" => Some(Mode::Paper),
        _ => None,
    }
}

fn unknown_mode(word: &str, span: Span) -> Diagnostic {
    let diag = Diagnostic::error(
        "E115",
        format!("unknown mode `{word}`: expected `default` or `paper`"),
        span,
        "not a mode",
    );
    match closest(word, &["default", "paper"]) {
        Some(best) => diag.with_help(format!("did you mean `{best}`?")),
        None => diag.with_help("`default` follows the costmap conventions, `paper` the paper's equations literally"),
    }
}

/// Converts a number with an optional unit to SI, reporting a unit of the wrong kind.
fn convert(name: &str, q: Quantity, value: f64, written: Option<&grammar::Node<String>>) -> Result<f64, Diagnostic> {
    let Some(u) = written else { return Ok(value) };
    let units = q.units();
    match unit(&u.node) {
        Some((uq, divisor)) if uq == q => Ok(to_si(value, divisor)),
        Some((uq, _)) if q == Quantity::Unitless => Err(unit_error(
            format!("`{name}` has no unit, found {} unit `{}`", uq.noun(), u.node),
            u.span,
            format!("write `param {name} = {value}`"),
        )),
        Some((uq, _)) => Err(unit_error(
            format!("`{name}` is {}, found {} unit `{}`", q.noun(), uq.noun(), u.node),
            u.span,
            format!("write {}", one_of(units)),
        )),
        None => Err(unit_error(
            format!("unknown unit `{}`", u.node),
            u.span,
            unknown_unit_help(name, units),
        )),
    }
}

fn unknown_unit_help(name: &str, units: &[&str]) -> String {
    if units.is_empty() {
        return format!("`{name}` has no unit");
    }
    format!("`{name}` takes {}", one_of(units))
}

fn unit_error(message: String, span: Span, help: String) -> Diagnostic {
    Diagnostic::error("E112", message, span, "wrong unit").with_help(help)
}

fn unknown_param(param: &Param) -> Diagnostic {
    let name = &param.name.node;
    let names: Vec<&str> = PARAMS.iter().map(|(n, _)| *n).collect();
    let diag = Diagnostic::error(
        "E110",
        format!("unknown parameter `{name}`"),
        param.name.span,
        "not a parameter",
    );
    match closest(name, &names) {
        Some(best) => diag.with_help(format!("did you mean `{best}`?")),
        None => diag.with_help(format!("the parameters are {}", one_of(&names))),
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

fn set(params: &mut Params, name: &str, value: Value) {
    let Value::Number(v) = value else {
        if let Value::Mode(m) = value {
            params.mode = m;
        }
        return;
    };
    if let Some(slot) = slot_mut(params, name) {
        *slot = v;
    }
}

/// Returns the numeric field of a parameter.
fn slot_mut<'a>(params: &'a mut Params, name: &str) -> Option<&'a mut f64> {
    let slot = match name {
        "alpha" => &mut params.alpha,
        "margin" => &mut params.margin_m,
        "tau" => &mut params.tau,
        "c_min" => &mut params.c_min,
        "c_max" => &mut params.c_max,
        "speed.slow" => &mut params.speed_slow_mps,
        "speed.normal" => &mut params.speed_normal_mps,
        "speed.fast" => &mut params.speed_fast_mps,
        "max_speed" => &mut params.max_speed_mps,
        "z_min" => &mut params.z_min_m,
        "h_max" => &mut params.h_max_m,
        "robot_radius" => &mut params.robot_radius_m,
        _ => return None,
    };
    Some(slot)
}

/// Returns the effective numeric value of a parameter.
pub fn numeric(params: &Params, name: &str) -> Option<f64> {
    let mut copy = params.clone();
    slot_mut(&mut copy, name).map(|v| *v)
}

/// One range rule: the parameters involved (the first set one gets the primary label), and whether it holds.
struct Range {
    names: &'static [&'static str],
    holds: bool,
    message: String,
    help: &'static str,
}

fn ranges(p: &Params) -> Vec<Range> {
    let mut out = vec![
        range(
            &["alpha"],
            p.alpha > 0.0,
            format!("`alpha` must be greater than 0, found {}", p.alpha),
            "alpha is the gradient exponent: 1 is linear, the default 3 gives a wide cheap band",
        ),
        range(
            &["margin"],
            p.margin_m >= 0.0,
            format!("`margin` must not be negative, found {} m", p.margin_m),
            "the margin enlarges non-traversable boxes; 0 disables it",
        ),
        range(
            &["tau"],
            (0.0..=255.0).contains(&p.tau),
            format!("`tau` must be between 0 and 255, found {}", p.tau),
            "tau is compared with the mean geometric cost, which lies between 100 and 255",
        ),
        range(
            &["c_min"],
            p.c_min >= 0.0,
            format!("`c_min` must not be negative, found {}", p.c_min),
            "behavioural costs are 8-bit: 0..=255",
        ),
        range(
            &["c_max"],
            p.c_max <= 255.0,
            format!("`c_max` must be at most 255, found {}", p.c_max),
            "behavioural costs are 8-bit: 0..=255",
        ),
        range(
            &["c_min", "c_max"],
            p.c_min < p.c_max,
            format!("`c_min` must be less than `c_max`, found {} and {}", p.c_min, p.c_max),
            "the gradient runs from c_min on the preferred side to c_max on the other",
        ),
        range(
            &["max_speed"],
            p.max_speed_mps > 0.0,
            format!("`max_speed` must be greater than 0 m/s, found {} m/s", p.max_speed_mps),
            "max_speed is the platform's maximum translational speed",
        ),
        range(
            &["z_min", "h_max"],
            p.z_min_m < p.h_max_m,
            format!(
                "`z_min` must be below `h_max`, found {} m and {} m",
                p.z_min_m, p.h_max_m
            ),
            "points between z_min and h_max count as obstacles",
        ),
        range(
            &["robot_radius"],
            p.robot_radius_m >= 0.0,
            format!("`robot_radius` must not be negative, found {} m", p.robot_radius_m),
            "the radius inflates lethal cells for the planner",
        ),
        range(
            &["robot_radius"],
            p.robot_radius_m <= runtime::program::MAX_ROBOT_RADIUS_M,
            format!(
                "`robot_radius` must be at most {} m, found {} m",
                runtime::program::MAX_ROBOT_RADIUS_M,
                p.robot_radius_m
            ),
            "the radius inflates lethal cells for the planner; no robot is that wide",
        ),
    ];
    for (name, v) in [
        ("speed.slow", p.speed_slow_mps),
        ("speed.normal", p.speed_normal_mps),
        ("speed.fast", p.speed_fast_mps),
    ] {
        out.push(speed_range(name, v, p.max_speed_mps));
    }
    out
}

fn range(names: &'static [&'static str], holds: bool, message: String, help: &'static str) -> Range {
    Range {
        names,
        holds,
        message,
        help,
    }
}

fn speed_range(name: &'static str, v: f64, max: f64) -> Range {
    let (alone, names): (&'static [&'static str], &'static [&'static str]) = match name {
        "speed.slow" => (&["speed.slow"], &["speed.slow", "max_speed"]),
        "speed.normal" => (&["speed.normal"], &["speed.normal", "max_speed"]),
        _ => (&["speed.fast"], &["speed.fast", "max_speed"]),
    };
    if v <= 0.0 {
        return range(
            alone,
            false,
            format!("`{name}` must be greater than 0 m/s, found {v} m/s"),
            "a speed class needs a positive target speed",
        );
    }
    range(
        names,
        v <= max,
        format!("`{name}` ({v} m/s) is above the platform's maximum `max_speed` ({max} m/s)"),
        "lower the speed, or raise `max_speed` if the platform allows it",
    )
}

fn check_ranges(params: &Params, settings: &[ParamSetting], diags: &mut Vec<Diagnostic>) {
    for s in settings {
        if numeric(params, &s.name).is_some_and(|v| !v.is_finite()) {
            diags.push(Diagnostic::error(
                "E114",
                format!("`{}` must be a finite number", s.name),
                s.value_span,
                "out of range",
            ));
        }
    }
    for r in ranges(params).into_iter().filter(|r| !r.holds) {
        let mut spans = r
            .names
            .iter()
            .filter_map(|n| settings.iter().find(|s| s.name == *n).map(|s| (n, s.value_span)));
        let Some((_, primary)) = spans.next() else { continue };
        let mut diag = Diagnostic::error("E114", r.message, primary, "out of range").with_help(r.help);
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
        assert!((p.margin_m - 0.5).abs() < 1e-12);
        assert!((p.z_min_m - 0.03).abs() < 1e-12);
        assert!((p.speed_fast_mps - 1.0).abs() < 1e-12);
        assert!((p.speed_slow_mps - 0.2).abs() < 1e-12);
        assert!((p.h_max_m - 1.0).abs() < 1e-12);
    }

    #[test]
    fn conversions_keep_decimal_values_exact() {
        assert_eq!(to_si(5.4, 3.6), 1.5);
        assert_eq!(to_si(2.88, 3.6), 0.8);
        assert_eq!(to_si(35.0, 100.0), 0.35);
        assert_eq!(to_si(5.0, 100.0), 0.05);
        assert_eq!(to_si(1.0, 1000.0), 0.001);
        assert_eq!(to_si(0.1, 1.0), 0.1);
        assert_eq!(to_si(-30.0, 100.0), -0.3);
        assert!(to_si(f64::INFINITY, 100.0).is_infinite());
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
    fn lowering_max_speed_below_a_default_speed_points_at_max_speed() {
        let mut diags = Vec::new();
        let items = vec![param("max_speed", num(1.0, None))];
        check_params(&File { items }, &mut diags);
        let d = diags.first().unwrap();
        assert_eq!(d.code, "E114");
        assert!(d.message.contains("speed.fast"), "{}", d.message);
    }
}
