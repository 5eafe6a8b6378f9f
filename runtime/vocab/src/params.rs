//! The parameter table: every parameter of a program, declared once.
//!
//! One entry of [`params!`] below gives a parameter its field in [`Params`] (the layer
//! program's schema), its name in the rule language, what it measures (and so its
//! units), its default, the values it may take, whether a perception frame or a run's
//! flags (`--set`, `--mode`) may override it, and the help shown when it is wrong. The
//! checker (E110-E115), the runtime's validation, frame and `--set` overrides and
//! `normc explain` all read this table; [`RELATIONS`] holds the checks between two
//! parameters. Adding a parameter is one entry here plus its tests.

use crate::suggest;
use crate::units::{Dimension, Unit};
use crate::values::Mode;
use serde::{Deserialize, Serialize};
use std::fmt;

/// What a parameter measures, which decides its units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A plain number (alpha, tau, costs).
    Unitless,
    /// A length: m, cm, mm (stored in metres).
    Length,
    /// A speed: m/s, km/h, cm/s (stored in metres per second).
    Speed,
    /// A word of a closed set (`mode`).
    Word,
}

impl Quantity {
    /// Returns the dimension of a quantity with units.
    pub fn dimension(self) -> Option<Dimension> {
        match self {
            Self::Length => Some(Dimension::Length),
            Self::Speed => Some(Dimension::Speed),
            Self::Unitless | Self::Word => None,
        }
    }

    /// Returns the SI unit values are stored (and assumed written) in.
    pub fn si_unit(self) -> Option<Unit> {
        self.dimension().map(Dimension::si)
    }

    /// Returns the quantity in prose, with its article.
    pub fn noun(self) -> &'static str {
        match self {
            Self::Length => "a length",
            Self::Speed => "a speed",
            Self::Unitless => "a plain number",
            Self::Word => "a word",
        }
    }
}

/// The value of one parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamValue {
    /// A number in SI units.
    Number(f64),
    /// The mode.
    Mode(Mode),
}

impl fmt::Display for ParamValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Number(v) => write!(f, "{v}"),
            Self::Mode(m) => write!(f, "{m}"),
        }
    }
}

/// One end of the values a number may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No bound (beyond being finite).
    Open,
    /// The value may equal the bound.
    Inclusive(f64),
    /// The value must differ from the bound.
    Exclusive(f64),
}

/// The values a numeric parameter may take (every number must also be finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: Bound,
    /// Upper end.
    pub max: Bound,
}

impl Range {
    /// Any finite number.
    pub const ANY: Range = Range {
        min: Bound::Open,
        max: Bound::Open,
    };
    /// Greater than zero.
    pub const POSITIVE: Range = Range {
        min: Bound::Exclusive(0.0),
        max: Bound::Open,
    };
    /// Zero or more.
    pub const NON_NEGATIVE: Range = Range {
        min: Bound::Inclusive(0.0),
        max: Bound::Open,
    };

    /// Between two numbers, both included.
    pub const fn between(lo: f64, hi: f64) -> Range {
        Range {
            min: Bound::Inclusive(lo),
            max: Bound::Inclusive(hi),
        }
    }

    /// Returns whether a finite value lies in the range.
    pub fn contains(&self, v: f64) -> bool {
        let above = match self.min {
            Bound::Open => true,
            Bound::Inclusive(lo) => v >= lo,
            Bound::Exclusive(lo) => v > lo,
        };
        let below = match self.max {
            Bound::Open => true,
            Bound::Inclusive(hi) => v <= hi,
            Bound::Exclusive(hi) => v < hi,
        };
        above && below
    }

    /// Returns what the range requires, as the words after "must": `be greater than 0`,
    /// `not be negative`, `be between 0 and 255 m`.
    pub fn describe(&self, unit: &str) -> String {
        match (self.min, self.max) {
            (Bound::Inclusive(lo), Bound::Inclusive(hi)) => format!("be between {lo} and {hi}{unit}"),
            (Bound::Exclusive(lo), Bound::Open) => format!("be greater than {lo}{unit}"),
            (Bound::Exclusive(lo), Bound::Inclusive(hi)) => {
                format!("be greater than {lo} and at most {hi}{unit}")
            }
            (Bound::Inclusive(0.0), Bound::Open) => "not be negative".to_string(),
            (Bound::Inclusive(lo), Bound::Open) => format!("be at least {lo}{unit}"),
            (Bound::Open, Bound::Inclusive(hi)) => format!("be at most {hi}{unit}"),
            (Bound::Open, Bound::Exclusive(hi)) => format!("be less than {hi}{unit}"),
            (Bound::Open, Bound::Open) => "be a finite number".to_string(),
            (min, max) => format!("be in {min:?}..{max:?}{unit}"),
        }
    }
}

/// Who may override a parameter after compilation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Overrider {
    /// A perception frame's `params`: perception, never policy.
    Frame,
    /// The operator, for one run: `normc tick --set`, `--mode`, `RuntimeConfig::params`.
    Run,
}

impl Overrider {
    fn describe(self) -> &'static str {
        match self {
            Self::Frame => "a frame",
            Self::Run => "a run",
        }
    }
}

/// A parameter that breaks its range, or a relation between two that does not hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// The parameters involved, the first one the culprit (rule-language names).
    pub params: &'static [&'static str],
    /// What is wrong, with the values found.
    pub message: String,
    /// How to fix it.
    pub help: &'static str,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Violation {}

/// Converts between a field's type and [`ParamValue`].
trait ParamType: Sized {
    fn to_value(self) -> ParamValue;
    fn from_value(value: ParamValue) -> Option<Self>;
}

impl ParamType for f64 {
    fn to_value(self) -> ParamValue {
        ParamValue::Number(self)
    }
    fn from_value(value: ParamValue) -> Option<Self> {
        match value {
            ParamValue::Number(v) => Some(v),
            ParamValue::Mode(_) => None,
        }
    }
}

impl ParamType for Mode {
    fn to_value(self) -> ParamValue {
        ParamValue::Mode(self)
    }
    fn from_value(value: ParamValue) -> Option<Self> {
        match value {
            ParamValue::Mode(m) => Some(m),
            ParamValue::Number(_) => None,
        }
    }
}

/// One parameter: everything the toolchain knows about it.
#[derive(Debug)]
pub struct ParamSpec {
    /// Name in the rule language (`param margin = 50 cm`) and on the command line (`--set margin=0.5`).
    pub name: &'static str,
    /// Field in the layer program and in a frame's `params` (`margin_m`).
    pub field: &'static str,
    /// What it measures.
    pub quantity: Quantity,
    /// One line of documentation.
    pub doc: &'static str,
    /// Shown when a value is out of range.
    pub help: &'static str,
    /// The values a number may take.
    pub range: Range,
    /// Whether a perception frame may override it.
    pub frame: bool,
    /// Whether a run's flags may override it.
    pub run: bool,
    get: fn(&Params) -> ParamValue,
    set: fn(&mut Params, ParamValue) -> bool,
}

impl PartialEq for ParamSpec {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

macro_rules! params {
    ($(
        $(#[doc = $doc:literal])*
        $field:ident: $ty:ty = $default:expr, $name:literal, $quantity:ident, $range:expr,
            frame: $frame:literal, run: $run:literal, help: $help:literal;
    )+) => {
        /// Global parameters of a program, SI units (the table in `params.rs` documents each).
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct Params {
            $( $(#[doc = $doc])* pub $field: $ty, )+
        }

        impl Default for Params {
            fn default() -> Self {
                Self { $( $field: $default, )+ }
            }
        }

        /// Every parameter, in the order of the program's schema.
        pub static PARAMS: &[ParamSpec] = &[$(
            ParamSpec {
                name: $name,
                field: stringify!($field),
                quantity: Quantity::$quantity,
                doc: concat!($($doc),*),
                help: $help,
                range: $range,
                frame: $frame,
                run: $run,
                get: |p| ParamType::to_value(p.$field),
                set: |p, v| match <$ty as ParamType>::from_value(v) {
                    Some(x) => { p.$field = x; true }
                    None => false,
                },
            },
        )+];
    };
}

params! {
    /// Gradient exponent of the directional layer, > 0.
    alpha: f64 = 3.0, "alpha", Unitless, Range::POSITIVE, frame: true, run: true,
        help: "alpha is the gradient exponent: 1 is linear, the default 3 gives a wide cheap band";
    /// Margin in metres added around non-traversable boxes with a side rule, >= 0.
    margin_m: f64 = 1.0, "margin", Length, Range::NON_NEGATIVE, frame: true, run: true,
        help: "the margin enlarges non-traversable boxes; 0 disables it";
    /// Mean geometric cost above which an object is inferred non-traversable.
    tau: f64 = 150.0, "tau", Unitless, Range::between(0.0, 255.0), frame: true, run: true,
        help: "tau is compared with the mean geometric cost, which lies between 100 and 255";
    /// Lowest behavioural cost, 0..=255.
    c_min: f64 = 0.0, "c_min", Unitless, Range::between(0.0, 255.0), frame: false, run: false,
        help: "behavioural costs are 8-bit: 0..=255";
    /// Highest behavioural cost, 0..=255, greater than `c_min`.
    c_max: f64 = 255.0, "c_max", Unitless, Range::between(0.0, 255.0), frame: false, run: false,
        help: "behavioural costs are 8-bit: 0..=255";
    /// Target speed for `slow`, m/s.
    speed_slow_mps: f64 = 0.3, "speed.slow", Speed, Range::POSITIVE, frame: false, run: false,
        help: "a speed class needs a positive target speed";
    /// Target speed for `normal`, m/s.
    speed_normal_mps: f64 = 0.8, "speed.normal", Speed, Range::POSITIVE, frame: false, run: false,
        help: "a speed class needs a positive target speed";
    /// Target speed for `fast`, m/s.
    speed_fast_mps: f64 = 1.5, "speed.fast", Speed, Range::POSITIVE, frame: false, run: false,
        help: "a speed class needs a positive target speed";
    /// The platform's maximum translational speed, m/s.
    max_speed_mps: f64 = 1.5, "max_speed", Speed, Range::POSITIVE, frame: false, run: false,
        help: "max_speed is the platform's maximum translational speed";
    /// Lowest point height counted as an obstacle, m (exclusive).
    z_min_m: f64 = 0.05, "z_min", Length, Range::ANY, frame: true, run: true,
        help: "points between z_min and h_max count as obstacles";
    /// Highest point height counted as an obstacle, m (exclusive).
    h_max_m: f64 = 1.2, "h_max", Length, Range::ANY, frame: true, run: true,
        help: "points between z_min and h_max count as obstacles";
    /// Robot inscribed radius used for the planning-space inflation, m (at most 20 m: the
    /// inflation's cost grows with its square).
    robot_radius_m: f64 = 0.35, "robot_radius", Length, Range::between(0.0, MAX_ROBOT_RADIUS_M), frame: true, run: true,
        help: "the radius inflates lethal cells for the planner; no robot is wider than 20 m";
    /// The planner's cost per metre of a move before behavioural costs (Nav2 NavFn's
    /// `COST_NEUTRAL`): a move costs its length x (neutral_cost + cost_factor x C_spat).
    neutral_cost: f64 = 50.0, "neutral_cost", Unitless, PLANNER_WEIGHT, frame: false, run: true,
        help: "the planner's cost per metre before behavioural costs; Nav2 NavFn uses 50";
    /// The planner's weight of the spatial cost of the cell a move enters (Nav2 NavFn's
    /// `COST_FACTOR`).
    cost_factor: f64 = 0.8, "cost_factor", Unitless, Range::between(0.0, 100.0), frame: false, run: true,
        help: "the planner's weight of the spatial cost; 0 plans the shortest path, Nav2 NavFn uses 0.8";
    /// The deceleration the speed profile plans with, m/s^2 (a plain number in m/s^2):
    /// the robot is already at a slow zone's speed when it enters it.
    decel: f64 = 0.5, "decel", Unitless, Range::between(0.01, 100.0), frame: false, run: true,
        help: "the deceleration limit in m/s^2 (SCOUT 2.0 default 0.5)";
    /// Which reading of the paper to follow.
    mode: Mode = Mode::Default, "mode", Word, Range::ANY, frame: false, run: true,
        help: "`default` follows the costmap conventions, `paper` the paper's equations literally";
}

/// The range of `neutral_cost`: positive (the planner's heuristic needs it) and at most
/// 10,000, so move costs stay exact in the planner's fixed-point arithmetic.
pub const PLANNER_WEIGHT: Range = Range {
    min: Bound::Exclusive(0.0),
    max: Bound::Inclusive(10_000.0),
};

/// The largest robot radius a program may set, in metres.
pub const MAX_ROBOT_RADIUS_M: f64 = 20.0;

/// A check between two parameters: `lower` below `upper` (strictly, or not).
#[derive(Debug)]
pub struct Relation {
    /// The two parameters, lower first (rule-language names).
    pub params: [&'static str; 2],
    /// Whether they may be equal.
    pub strict: bool,
    /// How to fix it.
    pub help: &'static str,
}

/// Every check between two parameters.
pub static RELATIONS: &[Relation] = &[
    Relation {
        params: ["c_min", "c_max"],
        strict: true,
        help: "the gradient runs from c_min on the preferred side to c_max on the other",
    },
    Relation {
        params: ["z_min", "h_max"],
        strict: true,
        help: "points between z_min and h_max count as obstacles",
    },
    Relation {
        params: ["speed.slow", "speed.normal"],
        strict: false,
        help: "the speed classes are ordered: speed.slow <= speed.normal <= speed.fast",
    },
    Relation {
        params: ["speed.normal", "speed.fast"],
        strict: false,
        help: "the speed classes are ordered: speed.slow <= speed.normal <= speed.fast",
    },
    Relation {
        params: ["speed.slow", "max_speed"],
        strict: false,
        help: "lower the speed, or raise `max_speed` if the platform allows it",
    },
    Relation {
        params: ["speed.normal", "max_speed"],
        strict: false,
        help: "lower the speed, or raise `max_speed` if the platform allows it",
    },
    Relation {
        params: ["speed.fast", "max_speed"],
        strict: false,
        help: "lower the speed, or raise `max_speed` if the platform allows it",
    },
];

/// Returns the parameter with this rule-language name or program field (`margin` or `margin_m`).
pub fn lookup(key: &str) -> Option<&'static ParamSpec> {
    PARAMS.iter().find(|p| p.name == key || p.field == key)
}

/// Returns every rule-language name, in table order.
pub fn names() -> impl Iterator<Item = &'static str> {
    PARAMS.iter().map(|p| p.name)
}

impl ParamSpec {
    /// Returns the parameter's value in a set of parameters.
    pub fn get(&self, params: &Params) -> ParamValue {
        (self.get)(params)
    }

    /// Returns the parameter's number, or `None` for a word-valued parameter.
    pub fn number(&self, params: &Params) -> Option<f64> {
        match self.get(params) {
            ParamValue::Number(v) => Some(v),
            ParamValue::Mode(_) => None,
        }
    }

    /// Sets the parameter; returns `false` (and changes nothing) when the value is of the wrong kind.
    pub fn set(&self, params: &mut Params, value: ParamValue) -> bool {
        (self.set)(params, value)
    }

    /// Returns the default value.
    pub fn default_value(&self) -> ParamValue {
        self.get(&Params::default())
    }

    /// Returns the words a word-valued parameter takes (empty for numbers).
    pub fn words(&self) -> &'static [&'static str] {
        match self.quantity {
            Quantity::Word => Mode::WORDS,
            _ => &[],
        }
    }

    /// Parses a word for a word-valued parameter.
    pub fn parse_word(&self, word: &str) -> Option<ParamValue> {
        match self.quantity {
            Quantity::Word => Mode::from_word(word).map(ParamValue::Mode),
            _ => None,
        }
    }

    /// Returns the value with its SI unit, as messages print it: `0.5 m`, `3`, `paper`.
    pub fn show(&self, value: ParamValue) -> String {
        match (value, self.quantity.si_unit()) {
            (ParamValue::Number(v), Some(u)) => format!("{v} {u}"),
            (value, _) => value.to_string(),
        }
    }

    /// Returns the unit suffix of messages: ` m`, ` m/s` or nothing.
    fn unit_suffix(&self) -> String {
        self.quantity.si_unit().map_or(String::new(), |u| format!(" {u}"))
    }

    /// Checks a number against the parameter's range (and finiteness).
    pub fn check(&'static self, value: f64) -> Result<(), Violation> {
        if !value.is_finite() {
            return Err(Violation {
                params: std::slice::from_ref(&self.name),
                message: format!("`{}` must be a finite number, found {value}", self.name),
                help: self.help,
            });
        }
        if self.range.contains(value) {
            return Ok(());
        }
        let unit = self.unit_suffix();
        Err(Violation {
            params: std::slice::from_ref(&self.name),
            message: format!(
                "`{}` must {}, found {value}{unit}",
                self.name,
                self.range.describe(&unit)
            ),
            help: self.help,
        })
    }

    fn violation(&'static self, params: &Params) -> Option<Violation> {
        self.number(params).and_then(|v| self.check(v).err())
    }
}

impl Relation {
    fn violation(&'static self, params: &Params) -> Option<Violation> {
        let [lo, hi] = self
            .params
            .map(|n| lookup(n).and_then(|s| Some((s, s.number(params)?))));
        let ((lo_spec, a), (_, b)) = (lo?, hi?);
        if !(a.is_finite() && b.is_finite()) {
            return None;
        }
        let holds = if self.strict { a < b } else { a <= b };
        if holds {
            return None;
        }
        let [lo_name, hi_name] = self.params;
        let op = if self.strict { "less than" } else { "at most" };
        let unit = lo_spec.unit_suffix();
        Some(Violation {
            params: &self.params,
            message: format!("`{lo_name}` must be {op} `{hi_name}`, found {a}{unit} and {b}{unit}"),
            help: self.help,
        })
    }
}

impl Params {
    /// Iterates over every broken range and relation (messages are built only for those).
    pub fn violations(&self) -> impl Iterator<Item = Violation> + '_ {
        let ranges = PARAMS.iter().filter_map(|s| s.violation(self));
        ranges.chain(RELATIONS.iter().filter_map(|r| r.violation(self)))
    }

    /// Returns the first broken range or relation; allocates nothing when all hold.
    pub fn validate(&self) -> Result<(), Violation> {
        self.violations().next().map_or(Ok(()), Err)
    }
}

/// Why an override is refused.
#[derive(Debug, Clone, PartialEq)]
pub enum OverrideError {
    /// No parameter has this name.
    Unknown {
        /// The name as given.
        name: String,
        /// The closest name, if any is close.
        suggestion: Option<&'static str>,
    },
    /// The parameter exists but this overrider may not change it.
    NotOverridable {
        /// The parameter.
        name: &'static str,
        /// Who tried.
        by: Overrider,
    },
    /// A number for a word-valued parameter, or a word for a number.
    WrongKind {
        /// The parameter.
        name: &'static str,
        /// What it takes.
        expected: &'static str,
        /// The value as given.
        found: String,
    },
    /// The value breaks the parameter's range.
    OutOfRange(Violation),
}

impl fmt::Display for OverrideError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unknown { name, suggestion } => {
                write!(f, "unknown parameter `{name}`")?;
                match suggestion {
                    Some(s) => write!(f, " (did you mean `{s}`?)"),
                    None => write!(
                        f,
                        "; the parameters are {}",
                        suggest::one_of(&names().collect::<Vec<_>>())
                    ),
                }
            }
            Self::NotOverridable {
                name,
                by: Overrider::Frame,
            } => write!(
                f,
                "a frame may not set `{name}`: perception frames carry perception, not policy; \
                 set it in the rule file{}",
                if lookup(name).is_some_and(|s| s.run) {
                    " or for the run"
                } else {
                    ""
                }
            ),
            Self::NotOverridable { name, by } => write!(
                f,
                "`{name}` cannot be overridden by {}; set it in the rule file (`param {name} = ...`)",
                by.describe()
            ),
            Self::WrongKind { name, expected, found } => {
                write!(f, "`{name}` takes {expected}, found `{found}`")
            }
            Self::OutOfRange(v) => write!(f, "{}", v.message),
        }
    }
}

impl std::error::Error for OverrideError {}

/// Parameter overrides for one frame or one run, each checked against the table.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParamOverrides {
    values: Vec<(&'static ParamSpec, ParamValue)>,
}

impl ParamOverrides {
    /// Returns whether there is no override.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Iterates over the overrides in the order they were set.
    pub fn iter(&self) -> impl Iterator<Item = (&'static ParamSpec, ParamValue)> + '_ {
        self.values.iter().copied()
    }

    /// Returns the override of one parameter, if any.
    pub fn get(&self, name: &str) -> Option<ParamValue> {
        self.values.iter().find(|(s, _)| s.name == name).map(|(_, v)| *v)
    }

    /// Sets an override, replacing an earlier one of the same parameter, after checking
    /// that the overrider may change it and that the value is in range.
    pub fn set(&mut self, key: &str, value: ParamValue, by: Overrider) -> Result<(), OverrideError> {
        let spec = lookup(key).ok_or_else(|| OverrideError::Unknown {
            name: key.to_string(),
            suggestion: suggest::closest(key, PARAMS.iter().flat_map(|p| [p.name, p.field])),
        })?;
        let allowed = match by {
            Overrider::Frame => spec.frame,
            Overrider::Run => spec.run,
        };
        if !allowed {
            return Err(OverrideError::NotOverridable { name: spec.name, by });
        }
        let wrong_kind = || OverrideError::WrongKind {
            name: spec.name,
            expected: spec.quantity.noun(),
            found: value.to_string(),
        };
        match (spec.quantity, value) {
            (Quantity::Word, ParamValue::Number(_))
            | (Quantity::Unitless | Quantity::Length | Quantity::Speed, ParamValue::Mode(_)) => {
                return Err(wrong_kind())
            }
            (_, ParamValue::Number(v)) => spec.check(v).map_err(OverrideError::OutOfRange)?,
            (_, ParamValue::Mode(_)) => {}
        }
        match self.values.iter_mut().find(|(s, _)| s.name == spec.name) {
            Some(slot) => slot.1 = value,
            None => self.values.push((spec, value)),
        }
        Ok(())
    }

    /// Parses and sets `NAME=VALUE` (`alpha=2`, `margin=50cm`, `mode=paper`); a number
    /// without a unit is in the parameter's SI unit.
    pub fn set_assignment(&mut self, text: &str, by: Overrider) -> Result<(), String> {
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| format!("`{text}` is not `NAME=VALUE` (for example `alpha=2`)"))?;
        let (name, value) = (name.trim(), value.trim());
        let spec = lookup(name);
        let parsed = match spec.map(|s| s.quantity) {
            Some(Quantity::Word) => spec
                .and_then(|s| s.parse_word(value))
                .ok_or_else(|| format!("`{name}` takes {}, found `{value}`", suggest::one_of(Mode::WORDS)))?,
            _ => ParamValue::Number(parse_number(value, spec)?),
        };
        self.set(name, parsed, by).map_err(|e| e.to_string())
    }

    /// Returns the parameters with these overrides applied.
    pub fn apply(&self, base: &Params) -> Params {
        let mut p = base.clone();
        for (spec, value) in &self.values {
            // `set` checked the kind, so this cannot fail.
            spec.set(&mut p, *value);
        }
        p
    }
}

/// Parses a number with an optional unit of the parameter's dimension (`0.5`, `50cm`, `50 cm`).
fn parse_number(text: &str, spec: Option<&ParamSpec>) -> Result<f64, String> {
    let text = text.trim();
    // The number is the leading run of digits, signs, points and exponents; the rest is the unit.
    let numeric = |c: char| c.is_ascii_digit() || matches!(c, '.' | '+' | '-' | 'e' | 'E');
    let split = text.find(|c: char| !numeric(c)).unwrap_or(text.len());
    let (digits, unit) = match text.split_at(split) {
        // `inf`, `NaN` and friends parse as numbers, and then fail the range check.
        ("", _) => (text, ""),
        (digits, unit) => (digits, unit.trim()),
    };
    let number: f64 = digits
        .parse()
        .map_err(|_| format!("`{}` is not a number", clip(text)))?;
    if unit.is_empty() {
        return Ok(number);
    }
    let quantity = spec.map_or(Quantity::Unitless, |s| s.quantity);
    match (Unit::parse(unit), quantity.dimension()) {
        (Some(u), Some(d)) if u.dimension() == d => Ok(u.to_si(number)),
        (Some(u), _) => Err(format!(
            "`{}` is {}, not {}",
            spec.map_or("this parameter", |s| s.name),
            quantity.noun(),
            u.dimension().noun()
        )),
        (None, _) => Err(format!("unknown unit `{}`", clip(unit))),
    }
}

/// Returns at most 40 characters of a text for a message.
fn clip(text: &str) -> String {
    match text.char_indices().nth(40) {
        Some((i, _)) => format!("{}...", &text[..i]),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_matches_the_schema_and_its_defaults_hold() {
        let json = serde_json::to_value(Params::default()).unwrap();
        let fields: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
        let mut table: Vec<&str> = PARAMS.iter().map(|p| p.field).collect();
        table.sort_unstable();
        let mut fields = fields.clone();
        fields.sort_unstable();
        assert_eq!(fields, table);
        assert_eq!(Params::default().validate(), Ok(()));
        for spec in PARAMS {
            assert!(lookup(spec.name).is_some() && lookup(spec.field).is_some());
            assert!(!spec.doc.trim().is_empty() && !spec.help.is_empty(), "{}", spec.name);
            if let Some(v) = spec.number(&Params::default()) {
                assert!(spec.check(v).is_ok(), "default of {}", spec.name);
            }
        }
        for r in RELATIONS {
            assert!(r.params.iter().all(|n| lookup(n).is_some()), "{:?}", r.params);
        }
    }

    #[test]
    fn get_and_set_address_the_same_field() {
        for spec in PARAMS {
            let mut p = Params::default();
            let value = match spec.default_value() {
                ParamValue::Number(v) => ParamValue::Number(v + 0.125),
                ParamValue::Mode(_) => ParamValue::Mode(Mode::Paper),
            };
            assert!(spec.set(&mut p, value));
            assert_eq!(spec.get(&p), value, "{}", spec.name);
            let changed = PARAMS.iter().filter(|s| s.get(&p) != s.default_value()).count();
            assert_eq!(changed, 1, "{} changed another field", spec.name);
        }
    }

    #[test]
    fn ranges_and_relations_report_with_one_wording() {
        let p = Params {
            alpha: 0.0,
            tau: 1e9,
            c_min: 200.0,
            c_max: 100.0,
            speed_slow_mps: 1.0,
            margin_m: f64::NAN,
            ..Params::default()
        };
        let messages: Vec<String> = p.violations().map(|v| v.message).collect();
        assert_eq!(
            messages,
            [
                "`alpha` must be greater than 0, found 0",
                "`margin` must be a finite number, found NaN",
                "`tau` must be between 0 and 255, found 1000000000",
                "`c_min` must be less than `c_max`, found 200 and 100",
                "`speed.slow` must be at most `speed.normal`, found 1 m/s and 0.8 m/s",
            ]
        );
        assert!(p.validate().is_err());
        let r = Params {
            robot_radius_m: 35.0,
            ..Params::default()
        };
        assert_eq!(
            r.validate().unwrap_err().message,
            "`robot_radius` must be between 0 and 20 m, found 35 m"
        );
    }

    #[test]
    fn overrides_are_checked_like_the_compiler_checks_parameters() {
        let mut o = ParamOverrides::default();
        assert!(o.set("tau", ParamValue::Number(140.0), Overrider::Frame).is_ok());
        assert!(o.set("margin_m", ParamValue::Number(0.3), Overrider::Frame).is_ok());
        let e = o.set("tau", ParamValue::Number(1e9), Overrider::Frame).unwrap_err();
        assert_eq!(e.to_string(), "`tau` must be between 0 and 255, found 1000000000");
        let e = o.set("tau", ParamValue::Number(-1.0), Overrider::Run).unwrap_err();
        assert!(matches!(e, OverrideError::OutOfRange(_)));
        let e = o
            .set("mode", ParamValue::Mode(Mode::Paper), Overrider::Frame)
            .unwrap_err();
        assert!(e.to_string().starts_with("a frame may not set `mode`"), "{e}");
        assert!(o.set("mode", ParamValue::Mode(Mode::Paper), Overrider::Run).is_ok());
        let e = o.set("c_max", ParamValue::Number(200.0), Overrider::Run).unwrap_err();
        assert!(matches!(e, OverrideError::NotOverridable { .. }));
        let e = o.set("tua", ParamValue::Number(1.0), Overrider::Run).unwrap_err();
        assert_eq!(e.to_string(), "unknown parameter `tua` (did you mean `tau`?)");
        let applied = o.apply(&Params::default());
        assert_eq!((applied.tau, applied.margin_m, applied.mode), (140.0, 0.3, Mode::Paper));
    }

    #[test]
    fn assignments_read_units_and_words() {
        let mut o = ParamOverrides::default();
        o.set_assignment("margin=50cm", Overrider::Run).unwrap();
        o.set_assignment(" alpha = 2 ", Overrider::Run).unwrap();
        o.set_assignment("robot_radius=350 mm", Overrider::Run).unwrap();
        o.set_assignment("z_min=1e-2", Overrider::Run).unwrap();
        o.set_assignment("mode=paper", Overrider::Run).unwrap();
        let p = o.apply(&Params::default());
        assert_eq!(
            (p.margin_m, p.alpha, p.robot_radius_m, p.z_min_m),
            (0.5, 2.0, 0.35, 0.01)
        );
        assert_eq!(p.mode, Mode::Paper);
        for bad in [
            "alpha",
            "alpha=x",
            "margin=1 m/s",
            "alpha=2cm",
            "mode=papr",
            "tau=inf",
            "margin=1 ft",
        ] {
            assert!(o.set_assignment(bad, Overrider::Run).is_err(), "{bad}");
        }
    }
}
