//! `normc explain FILE`: what each rule does to the layers, in plain words and numbers.
//!
//! Everything comes from the checked file (which lines say what) and the lowered
//! program (what the runtime will execute); gradient numbers come from the runtime's
//! own curve, so the explanation and the costmaps always agree.

use super::profile::{cheap_ranges, cost_at, samples, sparkline, FREE_COST};
use crate::model::{Checked, CheckedRule, Compilation, Source, TargetRef};
use runtime::gradient::boundary_costs;
use runtime::program::{
    DirectionalOp, Kind, Mode, ObjectRule, Origin, Params, Program, RobotRule, Scope, SemanticOp, Speed, VelocityOp,
};
use runtime::velocity::{default_limit, speed_cost, speed_for_value, speed_mps};
use std::fmt::Write as _;
use vocab::params::{ParamValue, PARAMS};
use vocab::Field;

/// Samples shown as numbers across the box (t = 0, 0.1, ..., 1).
const PROFILE_STEPS: u32 = 10;
/// Samples in the sparkline across the box.
const SPARK_STEPS: u32 = 20;
/// Samples used to find the part of the box cheaper than free space.
const CHEAP_STEPS: u32 = 1000;

/// Returns the explanation of a compiled file, or a short note when errors left no program.
pub fn explain_program(compilation: &Compilation) -> String {
    match &compilation.program {
        Some(program) => explain_parts(&compilation.checked, program, &compilation.source),
        None => no_program(compilation),
    }
}

/// Returns the explanation of a program from its checked file and source.
pub fn explain_parts(checked: &Checked, program: &Program, source: &Source) -> String {
    let mut out = String::new();
    header(&mut out, checked, program, source);
    for object in &program.objects {
        object_section(&mut out, object, checked, &program.params, source);
    }
    orphan_rules(&mut out, checked, program, source);
    robot_section(&mut out, &program.robot, checked, &program.params, source);
    overrides_section(&mut out, checked, program, source);
    params_section(&mut out, checked, &program.params, source);
    out
}

fn no_program(compilation: &Compilation) -> String {
    let errors = compilation.diagnostics.iter().filter(|d| d.is_error()).count();
    let name = &compilation.source.name;
    format!(
        "{name}: nothing to explain: the file has {errors} error{} and compiles to no program\n  \
         run `normc check {name}` to see them\n",
        plural(errors)
    )
}

/// Lists the classes the file declares, with the kind and prompt the program holds.
fn declared_lines(out: &mut String, file: &grammar::File, program: &Program) {
    for (decl, _) in file.classes() {
        let name = vocab::fold(&decl.name.node);
        if let Some(entry) = program.vocabulary.classes.iter().find(|c| c.name == name) {
            let _ = writeln!(
                out,
                "declared: {} ({}, prompt \"{}\")",
                entry.name,
                entry.kind.phrase(),
                entry.prompt
            );
        }
    }
}

fn header(out: &mut String, checked: &Checked, program: &Program, source: &Source) {
    let robot = checked.rules.iter().filter(|r| r.target == TargetRef::Robot).count();
    let objects = program.objects.len();
    let _ = writeln!(
        out,
        "{}: {} rule{}, {objects} object{}, {robot} robot-wide rule{}; mode {}",
        source.name,
        checked.rules.len(),
        plural(checked.rules.len()),
        plural(objects),
        plural(robot),
        program.params.mode.word()
    );
    if !program.vocabulary.prompt.is_empty() {
        let _ = writeln!(out, "grounding prompt: \"{}\"", program.vocabulary.prompt);
    }
    declared_lines(out, &grammar::parse(&source.text).file, program);
    let unnamed: Vec<&str> = program
        .vocabulary
        .classes
        .iter()
        .filter(|c| !c.named && c.kind.is_solid())
        .map(|c| c.name.as_str())
        .collect();
    match program.params.mode {
        Mode::Default if !unnamed.is_empty() => {
            let _ = writeln!(
                out,
                "lethal without a rule (solid obstacles and agents, when a detector reports them): {}",
                unnamed.join(", ")
            );
        }
        Mode::Default => {}
        Mode::Paper => {
            let _ = writeln!(
                out,
                "paper mode (an experiment): a detected object no rule names is ignored, \
                 and people LiDAR misses read as free"
            );
        }
    }
}

// ---------------------------------------------------------------- one object

fn object_section(out: &mut String, object: &ObjectRule, checked: &Checked, params: &Params, source: &Source) {
    let rules: Vec<&CheckedRule> = checked
        .rules
        .iter()
        .filter(|r| r.class() == Some(&object.class))
        .collect();
    let _ = writeln!(out, "\n{} ({})", object.class, kind_words(object.kind));
    rule_list(out, &rules, source);
    let _ = writeln!(out, "  fields:");
    for &field in Field::ALL {
        field_lines(out, field, effective(object, field), &rules, source);
    }
    semantic_lines(out, object, params);
    match &object.directional {
        Some(op) => directional_lines(out, op, object, params),
        None => {
            let _ = writeln!(out, "  directional layer (C_dir): none (no side rule)");
        }
    }
    match &object.velocity {
        Some(op) => velocity_lines(out, op, params),
        None => {
            let _ = writeln!(out, "  velocity layer (C_vel): none (no speed rule)");
        }
    }
}

fn rule_list(out: &mut String, rules: &[&CheckedRule], source: &Source) {
    let _ = writeln!(out, "  rules:");
    rule_lines(out, rules, source);
}

fn rule_lines(out: &mut String, rules: &[&CheckedRule], source: &Source) {
    for rule in rules {
        let at = format!("{}:{}", source.name, rule.line);
        let _ = writeln!(
            out,
            "    {at:<width$}  {:<7}  {}",
            rule.scope.word(),
            rule.text.trim(),
            width = at_width(source)
        );
        if let Some(sentence) = &rule.provenance {
            let _ = writeln!(
                out,
                "    {:<width$}  {:<7}  from the sentence \"{sentence}\"",
                "",
                "",
                width = at_width(source)
            );
        }
    }
}

fn at_width(source: &Source) -> usize {
    source.name.chars().count() + 4
}

/// Returns the value a rule gives a field, as written in the language.
fn field_value(field: Field, rule: &CheckedRule) -> Option<&'static str> {
    match field {
        Field::Side => rule.side.map(|s| s.value.word()),
        Field::Speed => rule.speed.map(|s| s.value.word()),
        Field::Traversable => rule.traversable.map(|t| t.value.word()),
    }
}

/// The rule that sets a field in the program, with the value it sets.
type Effective<'a> = Option<(&'a Origin, &'static str)>;

/// Returns the rule that sets a field of an object in the program, with the value it sets.
fn effective(object: &ObjectRule, field: Field) -> Effective<'_> {
    match field {
        Field::Side => object.directional.as_ref().map(|d| (&d.origin, d.side.word())),
        Field::Speed => object.velocity.as_ref().map(|v| (&v.origin, v.speed.word())),
        Field::Traversable => match &object.semantic {
            SemanticOp::Stated { value, origin } => Some((origin, vocab::Traversable::from_bool(*value).word())),
            SemanticOp::Infer => None,
        },
    }
}

/// Writes which line sets a field and which other lines it overrides.
fn field_lines(out: &mut String, field: Field, effective: Effective, rules: &[&CheckedRule], source: &Source) {
    match effective {
        Some((origin, value)) => {
            let _ = writeln!(
                out,
                "    {:<12} {value:<7} set by {}",
                field.word(),
                origin_words(origin)
            );
        }
        None => {
            let _ = writeln!(out, "    {:<12} {:<7} not stated", field.word(), "-");
        }
    }
    let winner_line = effective.map(|(o, _)| o.line);
    for loser in rules
        .iter()
        .filter(|r| field_value(field, r).is_some() && Some(r.line) != winner_line)
    {
        let lost = field_value(field, loser).unwrap_or("-");
        let at = format!("{}:{}", source.name, loser.line);
        let why = match (loser.scope, effective.map(|(o, _)| o.scope)) {
            (Scope::Offline, Some(Scope::Online)) => "inactive while the online rule holds",
            _ => "not used",
        };
        let scope = loser.scope.word();
        let _ = writeln!(
            out,
            "    {:<20} overrides {at} ({scope} `{} {lost}`): {why}",
            "",
            field.word()
        );
    }
}

// ---------------------------------------------------------------- layers

fn semantic_lines(out: &mut String, object: &ObjectRule, params: &Params) {
    let (head, lines) = match &object.semantic {
        SemanticOp::Stated { value: false, origin } => (
            format!("stated non-traversable by {}", origin_words(origin)),
            vec!["C_sem = 2 inside the box: the fused map is 255 (lethal) there whatever LiDAR sees".to_string()],
        ),
        SemanticOp::Stated { value: true, origin } => (
            format!("stated traversable by {}", origin_words(origin)),
            vec![stated_traversable(object.kind, params.mode).to_string()],
        ),
        SemanticOp::Infer if params.mode == Mode::Default && object.kind.is_solid() => (
            "never traversable".to_string(),
            vec![format!(
                "{} {} is never traversable: {} stay lethal (C_sem = 2, 255) even when LiDAR sees nothing in the box",
                article(&object.class),
                object.class,
                plural_noun(object.kind)
            )],
        ),
        SemanticOp::Infer => ("inferred at run time".to_string(), inferred(params)),
    };
    let _ = writeln!(out, "  semantic layer (C_sem): {head}");
    for line in lines {
        let _ = writeln!(out, "    {line}");
    }
}

/// Returns `a` or `an` for a noun, by its first letter.
fn article(noun: &str) -> &'static str {
    match noun.chars().next() {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an",
        _ => "a",
    }
}

/// Returns the kind's noun in the plural, for sentences about every class of it.
fn plural_noun(kind: Kind) -> &'static str {
    match kind {
        Kind::Region => "regions",
        Kind::SoftObstacle => "soft obstacles",
        Kind::SolidObstacle => "solid obstacles",
        Kind::Agent => "agents",
    }
}

fn stated_traversable(kind: Kind, mode: Mode) -> &'static str {
    match (mode, kind) {
        (Mode::Paper, _) | (Mode::Default, Kind::SoftObstacle) => {
            "C_sem = 1 inside the box: the fused map is 100 (free) there even where LiDAR sees an obstacle"
        }
        (Mode::Default, Kind::Region) => {
            "C_sem = 0: semantic avoidance is lifted, but LiDAR obstacles inside the region stand"
        }
        (Mode::Default, _) => "C_sem = 0 inside the box: geometry stands (only soft obstacles are forced free)",
    }
}

fn inferred(params: &Params) -> Vec<String> {
    let otherwise = match params.mode {
        Mode::Default => "otherwise traversable: C_sem = 0, geometry stands",
        Mode::Paper => "otherwise traversable: C_sem = 1 (paper mode), the box is free (100) whatever LiDAR sees",
    };
    vec![
        format!(
            "non-traversable when the mean C_geo over the box is above tau = {}: C_sem = 2, lethal (255)",
            num(params.tau)
        ),
        otherwise.to_string(),
    ]
}

fn directional_lines(out: &mut String, op: &DirectionalOp, object: &ObjectRule, params: &Params) {
    let _ = writeln!(
        out,
        "  directional layer (C_dir): keep {}, set by {}",
        op.side.word(),
        origin_words(&op.origin)
    );
    let (c1, c2, c3) = boundary_costs(op.side, params.c_min, params.c_max);
    let _ = writeln!(
        out,
        "    c1 = {}, c2 = {}, c3 = {}, alpha = {}, mode {}",
        num(c1),
        num(c2),
        num(c3),
        num(params.alpha),
        params.mode.word()
    );
    for line in enlarge_words(object, params) {
        let _ = writeln!(out, "    {line}");
    }
    profile_lines(out, op, params);
    if params.mode == Mode::Paper {
        let _ = writeln!(
            out,
            "    paper mode: C_spat takes C_dir only where C_dir > 0; cells where it floors to 0 keep the fused value"
        );
    }
}

/// Says when the box is enlarged: whenever the object is non-traversable at the tick.
fn enlarge_words(object: &ObjectRule, params: &Params) -> Vec<String> {
    let m = num(params.margin_m);
    let never = params.mode == Mode::Default && object.kind.is_solid();
    match &object.semantic {
        SemanticOp::Infer if never => vec![
            format!(
                "box: enlarged by margin = {m} m on every side ({} is never traversable)",
                object.kind.noun()
            ),
            format!(
                "  the object's own box stays lethal (255) in C_spat: the gradient shows in the {m} m strip around it"
            ),
        ],
        SemanticOp::Stated { value: false, .. } => vec![
            format!("box: enlarged by margin = {m} m on every side (stated non-traversable)"),
            format!(
                "  the object's own box stays lethal (255) in C_spat: the gradient shows in the {m} m strip around it"
            ),
        ],
        SemanticOp::Infer => vec![
            format!("box: enlarged by margin = {m} m on every side when the object is non-traversable at run time"),
            format!(
                "  then its own box stays lethal (255) in C_spat and the gradient shows in the {m} m strip around it;"
            ),
            "  when traversable, the gradient covers the box itself".to_string(),
        ],
        SemanticOp::Stated { value: true, .. } => {
            vec!["box: not enlarged (stated traversable): the gradient covers the box itself".to_string()]
        }
    }
}

fn profile_lines(out: &mut String, op: &DirectionalOp, params: &Params) {
    let at = |t| cost_at(op.side, params, t);
    let _ = writeln!(
        out,
        "    cost across the box as the robot sees it: left edge {}, centre {}, right edge {}",
        at(0.0),
        at(0.5),
        at(1.0)
    );
    let profile = samples(op.side, params, PROFILE_STEPS);
    let ts: String = profile.iter().map(|(t, _)| format!("{t:>5.1}")).collect();
    let costs: String = profile.iter().map(|(_, c)| format!("{c:>5}")).collect();
    let _ = writeln!(out, "      t   {ts}\n      cost{costs}");
    let spark = sparkline(samples(op.side, params, SPARK_STEPS).into_iter().map(|(_, c)| c));
    let _ = writeln!(out, "      left {spark} right");
    let _ = writeln!(out, "    {}", cheap_words(op, params));
}

fn cheap_words(op: &DirectionalOp, params: &Params) -> String {
    let ranges = cheap_ranges(op.side, params, CHEAP_STEPS);
    if ranges.is_empty() {
        return format!("no part of the box costs less than free space ({FREE_COST})");
    }
    let cheap = samples(op.side, params, CHEAP_STEPS)
        .iter()
        .filter(|(_, c)| *c < FREE_COST)
        .count();
    let share = (cheap as f64 * 100.0 / f64::from(CHEAP_STEPS + 1)).round();
    let spans: Vec<String> = ranges.iter().map(|(a, b)| format!("t = {a:.2}..{b:.2}")).collect();
    format!(
        "cheaper than free space ({FREE_COST}), drawing the planner: {} ({share}% of the width)",
        spans.join(" and ")
    )
}

fn velocity_lines(out: &mut String, op: &VelocityOp, params: &Params) {
    let _ = writeln!(
        out,
        "  velocity layer (C_vel): speed {}, set by {}",
        op.speed.word(),
        origin_words(&op.origin)
    );
    let cost = speed_cost(op.speed, params);
    let (meaning, target) = (speed_meaning(op.speed), num(speed_mps(op.speed, params)));
    let _ = writeln!(
        out,
        "    C_vel = {cost} inside the box ({meaning}); target {target} m/s"
    );
    let _ = writeln!(
        out,
        "    the velocity limiter allows at most {}",
        allowed_words(op, params)
    );
    let _ = writeln!(
        out,
        "      while the robot's cell, or one ahead on its path, is in the box"
    );
    let _ = writeln!(
        out,
        "    there it replaces the robot-wide default; where speed boxes overlap, the slowest wins"
    );
}

/// Returns what a class's velocity value is, from its position in `vocab::SPEED_CLASSES`.
fn speed_meaning(speed: Speed) -> String {
    let position = speed.class().position;
    let value = if position == 0.0 {
        "c_min".to_string()
    } else if position == 1.0 {
        "c_max".to_string()
    } else if position == 0.5 {
        "floor((c_min + c_max) / 2)".to_string()
    } else {
        format!("floor(c_min + {} (c_max - c_min))", num(position))
    };
    format!("{} = {value}", speed.word())
}

/// Returns the limiter's speed for an object's velocity value, from the runtime's own limiter.
fn allowed_words(op: &VelocityOp, params: &Params) -> String {
    let allowed = speed_for_value(speed_cost(op.speed, params), params);
    let target = speed_mps(op.speed, params);
    if target > allowed {
        format!(
            "{} m/s, the platform's maximum (the target {} m/s is above it)",
            num(allowed),
            num(target)
        )
    } else {
        format!("{} m/s", num(allowed))
    }
}

// ---------------------------------------------------------------- the rest

fn orphan_rules(out: &mut String, checked: &Checked, program: &Program, source: &Source) {
    let known = |class: &str| program.objects.iter().any(|o| o.class == class);
    let orphans: Vec<&CheckedRule> = checked
        .rules
        .iter()
        .filter(|r| r.class().is_some_and(|c| !known(c)))
        .collect();
    if orphans.is_empty() {
        return;
    }
    let _ = writeln!(out, "\nrules without layer operations (nothing to write)");
    rule_lines(out, &orphans, source);
}

fn robot_section(out: &mut String, robot: &RobotRule, checked: &Checked, params: &Params, source: &Source) {
    let rules = robot_rules(checked);
    let _ = writeln!(out, "\nrobot-wide");
    if !rules.is_empty() {
        rule_list(out, &rules, source);
        let _ = writeln!(out, "  fields:");
        field_lines(out, Field::Speed, robot_effective(robot), &rules, source);
    }
    let limit = default_limit(params, robot);
    match &robot.velocity {
        Some(op) => {
            let (speed, by, target) = (
                op.speed.word(),
                origin_words(&op.origin),
                num(speed_mps(op.speed, params)),
            );
            let _ = writeln!(out, "  default speed {speed}, set by {by}: target {target} m/s");
            let _ = writeln!(
                out,
                "    where no object speed rule covers the robot's cell, the velocity limiter allows at most {} m/s",
                num(limit.mps)
            );
            let _ = writeln!(
                out,
                "    (a fallback of the limiter: it writes no velocity-layer cells)"
            );
        }
        None => {
            let _ = writeln!(
                out,
                "  no default speed: outside speed-rule boxes the velocity limiter allows the platform's maximum, \
                 {} m/s",
                num(limit.mps)
            );
        }
    }
}

fn robot_rules(checked: &Checked) -> Vec<&CheckedRule> {
    checked.rules.iter().filter(|r| r.target == TargetRef::Robot).collect()
}

fn robot_effective(robot: &RobotRule) -> Effective<'_> {
    robot.velocity.as_ref().map(|v| (&v.origin, v.speed.word()))
}

fn overrides_section(out: &mut String, checked: &Checked, program: &Program, source: &Source) {
    let _ = writeln!(out, "\nwhat overrides what");
    let mut any = false;
    for object in &program.objects {
        let rules: Vec<&CheckedRule> = checked
            .rules
            .iter()
            .filter(|r| r.class() == Some(&object.class))
            .collect();
        for &field in Field::ALL {
            any |= override_line(out, &object.class, field, effective(object, field), &rules, source);
        }
    }
    let robot = robot_effective(&program.robot);
    any |= override_line(out, "robot", Field::Speed, robot, &robot_rules(checked), source);
    if !any {
        let _ = writeln!(out, "  nothing: no online rule overrides an offline one");
    }
}

/// Writes the line "online N overrides offline M" for one field, returning whether there was one.
fn override_line(
    out: &mut String,
    target: &str,
    field: Field,
    effective: Effective,
    rules: &[&CheckedRule],
    source: &Source,
) -> bool {
    let Some((origin, won)) = effective.filter(|(o, _)| o.scope == Scope::Online) else {
        return false;
    };
    let losers: Vec<String> = rules
        .iter()
        .filter(|r| r.scope == Scope::Offline)
        .filter_map(|r| {
            field_value(field, r).map(|v| format!("offline {}:{} (`{} {v}`)", source.name, r.line, field.word()))
        })
        .collect();
    if losers.is_empty() {
        return false;
    }
    let _ = writeln!(
        out,
        "  {}, field `{}`: online {}:{} (`{} {won}`) overrides {}\n    the offline rule is inactive \
         while the online rule holds",
        target,
        field.word(),
        origin.file,
        origin.line,
        field.word(),
        losers.join(" and ")
    );
    true
}

fn params_section(out: &mut String, checked: &Checked, params: &Params, source: &Source) {
    let _ = writeln!(out, "\nparameters");
    for spec in PARAMS {
        let value = match (spec.get(params), spec.quantity.si_unit()) {
            (ParamValue::Number(v), Some(unit)) => format!("{} {unit}", num(v)),
            (ParamValue::Number(v), None) => num(v),
            (ParamValue::Mode(m), _) => m.word().to_string(),
        };
        let set = checked.settings.iter().find(|s| s.name == spec.name);
        let how = match set {
            Some(s) => {
                let (line, _) = source.line_col(s.span.start);
                format!("`{}` at {}:{line}", source.slice(s.value_span).trim(), source.name)
            }
            None => "default".to_string(),
        };
        let _ = writeln!(out, "  {:<13} {value:<10} {how}", spec.name);
    }
}

// ---------------------------------------------------------------- words

fn origin_words(origin: &Origin) -> String {
    format!("{}:{} ({})", origin.file, origin.line, origin.scope.word())
}

/// Formats a number with at most three decimals and no trailing zeros (`3`, `127.5`, `1.667`).
fn num(value: f64) -> String {
    let text = format!("{value:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

fn kind_words(kind: Kind) -> &'static str {
    match kind {
        Kind::SoftObstacle => "soft obstacle: LiDAR sees it, the robot can pass it",
        other => other.phrase(),
    }
}
