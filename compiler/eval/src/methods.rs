//! The methods compared, each a configuration of the same stack: which fields of the
//! parsed rules it keeps, whether it asks the camera for anything, the mode and the
//! parameter overrides, and which natural-language back end reads the instructions.

use nl::Tuple;
use runtime::frame::{Overrider, ParamOverrides, ParamValue};
use serde::Serialize;
use std::fmt;
use vocab::{Mode, Traversable};

/// Which fields of each parsed rule a method keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Keep {
    /// `side`.
    pub side: bool,
    /// `speed` (object and robot-wide rules).
    pub speed: bool,
    /// `traversable yes` (the override that lets the robot through what LiDAR sees).
    pub traversable_yes: bool,
    /// `traversable no` (avoidance).
    pub traversable_no: bool,
}

impl Keep {
    /// Every field.
    pub const ALL: Keep = Keep {
        side: true,
        speed: true,
        traversable_yes: true,
        traversable_no: true,
    };
    /// No rule at all.
    pub const NONE: Keep = Keep {
        side: false,
        speed: false,
        traversable_yes: false,
        traversable_no: false,
    };

    /// The rule with only the kept fields; `None` when none is left.
    pub fn apply(&self, mut t: Tuple) -> Option<Tuple> {
        if !self.side {
            t.side = None;
        }
        if !self.speed {
            t.speed = None;
        }
        t.traversable = match t.traversable {
            Some(Traversable::Yes) if self.traversable_yes => Some(Traversable::Yes),
            Some(Traversable::No) if self.traversable_no => Some(Traversable::No),
            _ => None,
        };
        (t.side.is_some() || t.speed.is_some() || t.traversable.is_some()).then_some(t)
    }
}

/// The natural-language back end of a method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Parser {
    /// The deterministic offline parser.
    Offline,
    /// The LLM back end, answers replayed from recorded exchanges.
    LlmReplay,
}

/// One method of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Method {
    /// Its name on the command line and in the tables.
    pub name: &'static str,
    /// Its name in the paper-style table.
    pub title: &'static str,
    /// What it is, in a line.
    pub summary: &'static str,
    /// The fields of the rules it keeps.
    pub keep: Keep,
    /// Whether the camera is asked for the classes the rules name (and people).
    pub camera: bool,
    /// The costmap mode.
    pub mode: Mode,
    /// Parameter overrides `(name, value)`, as `normc tick --set` takes them.
    pub set: Vec<(&'static str, f64)>,
    /// The back end.
    pub parser: Parser,
    /// Whether it is an ablation (a separate table) rather than one of the compared methods.
    pub ablation: bool,
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name)
    }
}

/// The alpha values of the sweep (the default 3 is the `normnav` run itself).
pub const ALPHAS: [f64; 5] = [0.5, 1.0, 2.0, 3.0, 5.0];

fn base(name: &'static str, title: &'static str, summary: &'static str, keep: Keep) -> Method {
    Method {
        name,
        title,
        summary,
        keep,
        camera: true,
        mode: Mode::Default,
        set: Vec::new(),
        parser: Parser::Offline,
        ablation: false,
    }
}

/// The default method's name.
pub const NORMNAV: &str = "normnav";

/// Every method and ablation, in table order.
pub fn all() -> Vec<Method> {
    let mut geometric = base(
        "geometric",
        "Geometric",
        "LiDAR costmap only: no rule, no camera",
        Keep::NONE,
    );
    geometric.camera = false;
    let behav = base(
        "behav",
        "BehAV-like",
        "avoidance (traversable no) and speed rules; no side gradient, no traversability override",
        Keep {
            side: false,
            traversable_yes: false,
            ..Keep::ALL
        },
    );
    let inf = base(
        "inf",
        "INF-like",
        "traversability override only (traversable yes); no avoidance, side or speed preference",
        Keep {
            side: false,
            speed: false,
            traversable_no: false,
            ..Keep::ALL
        },
    );
    let mut paper = base(
        "normnav-paper",
        "NORM-Nav (paper mode)",
        "every field, the paper's equations to the letter",
        Keep::ALL,
    );
    paper.mode = Mode::Paper;
    let normnav = base(
        NORMNAV,
        "NORM-Nav",
        "every field, the costmap conventions (default mode)",
        Keep::ALL,
    );
    let mut out = vec![geometric, behav, inf, paper, normnav];
    out.extend(ablations());
    out
}

fn ablations() -> Vec<Method> {
    let mut out = Vec::new();
    let mut no_margin = base(
        NORMNAV_NO_MARGIN,
        "NORM-Nav, no margin",
        "default mode with margin 0",
        Keep::ALL,
    );
    no_margin.set = vec![("margin", 0.0)];
    no_margin.ablation = true;
    out.push(no_margin);
    for (name, alpha) in ALPHA_NAMES.iter().zip(ALPHAS) {
        if alpha == 3.0 {
            continue;
        }
        let mut m = base(name, name, "default mode with another gradient exponent", Keep::ALL);
        m.set = vec![("alpha", alpha)];
        m.ablation = true;
        out.push(m);
    }
    let mut llm = base(
        NORMNAV_LLM,
        "NORM-Nav, LLM (replayed)",
        "default mode, instructions read by the LLM back end from recorded answers",
        Keep::ALL,
    );
    llm.parser = Parser::LlmReplay;
    llm.ablation = true;
    out.push(llm);
    out
}

/// The no-margin ablation's name.
pub const NORMNAV_NO_MARGIN: &str = "normnav-no-margin";
/// The LLM ablation's name.
pub const NORMNAV_LLM: &str = "normnav-llm";
/// The names of the alpha sweep's runs, in [`ALPHAS`] order (alpha 3 is `normnav`).
pub const ALPHA_NAMES: [&str; 5] = [
    "normnav-alpha-0.5",
    "normnav-alpha-1",
    "normnav-alpha-2",
    NORMNAV,
    "normnav-alpha-5",
];

/// Returns the methods named (every one for `None`), or the unknown name.
pub fn select(names: Option<&[String]>) -> Result<Vec<Method>, String> {
    let all = all();
    let Some(names) = names else { return Ok(all) };
    let mut out: Vec<Method> = Vec::new();
    for n in names {
        let m = all.iter().find(|m| m.name == n.as_str()).ok_or_else(|| {
            let known: Vec<&str> = all.iter().map(|m| m.name).collect();
            let hint = vocab::suggest::closest(n, known.iter().copied())
                .map_or(String::new(), |k| format!("; did you mean `{k}`?"));
            format!("unknown method `{n}`{hint} (methods: {})", known.join(", "))
        })?;
        if !out.contains(m) {
            out.push(m.clone());
        }
    }
    Ok(out)
}

impl Method {
    /// The runtime's overrides of this method: its mode and parameters.
    pub fn overrides(&self) -> Result<ParamOverrides, String> {
        let mut o = ParamOverrides::default();
        for (name, value) in &self.set {
            o.set(name, ParamValue::Number(*value), Overrider::Run)
                .map_err(|e| e.to_string())?;
        }
        if self.mode == Mode::Paper {
            o.set("mode", ParamValue::Mode(Mode::Paper), Overrider::Run)
                .map_err(|e| e.to_string())?;
        }
        Ok(o)
    }
}
