//! Snapshot tests of `normc explain FILE` over hand-built checked files and programs
//! (the same shapes the checker and lowering produce), plus checks of its numbers.

use compiler::explain::{explain_parts, explain_program, profile};
use compiler::model::{Checked, CheckedRule, Compilation, ParamSetting, Source, Spanned, TargetRef};
use grammar::{Diagnostic, Span};
use runtime::gradient::directional_cost;
use runtime::program::{
    DirectionalOp, Kind, Mode, ObjectRule, Origin, Params, Program, RobotRule, Scope, SemanticOp, Side, Speed,
    VelocityOp, Vocabulary, PROGRAM_FORMAT, PROGRAM_VERSION,
};
use vocab::Traversable;

/// Returns the span of 1-based line `n` of the source, without its newline.
fn line_span(source: &Source, n: u32) -> Span {
    let mut start = 0;
    for (i, line) in source.text.split('\n').enumerate() {
        if i + 1 == n as usize {
            return Span::new(start, start + line.len());
        }
        start += line.len() + 1;
    }
    panic!("no line {n}");
}

fn line_text(source: &Source, n: u32) -> String {
    source.slice(line_span(source, n)).to_string()
}

/// Fields of a hand-built rule.
#[derive(Default, Clone, Copy)]
struct Fields {
    side: Option<Side>,
    speed: Option<Speed>,
    traversable: Option<Traversable>,
}

fn spanned<T>(value: T, span: Span) -> Spanned<T> {
    Spanned { value, span }
}

fn rule(source: &Source, line: u32, scope: Scope, class: Option<(&str, Kind)>, f: Fields) -> CheckedRule {
    let span = line_span(source, line);
    let text = line_text(source, line);
    let provenance = text
        .split_once("from \"")
        .map(|(_, rest)| rest.trim_end_matches('"').to_string());
    let target = match class {
        None => TargetRef::Robot,
        Some((name, kind)) => TargetRef::Class {
            name: name.to_string(),
            kind,
            known: true,
        },
    };
    CheckedRule {
        item: line as usize - 1,
        span,
        line,
        text,
        scope,
        target,
        target_span: span,
        side: f.side.map(|v| spanned(v, span)),
        speed: f.speed.map(|v| spanned(v, span)),
        traversable: f.traversable.map(|v| spanned(v, span)),
        provenance,
    }
}

fn origin(source: &Source, rule: &CheckedRule, overrides: Vec<Origin>) -> Origin {
    Origin {
        scope: rule.scope,
        file: source.name.clone(),
        line: rule.line,
        rule: rule.text.clone(),
        sentence: rule.provenance.clone(),
        overrides,
    }
}

/// Returns the setting of a parameter written as `param NAME = VALUE` on a line.
fn setting(source: &Source, name: &str, line: u32) -> ParamSetting {
    let span = line_span(source, line);
    let eq = source.slice(span).find("= ").unwrap() + 2;
    let end = source.slice(span).find(" #").map_or(span.end, |c| span.start + c);
    ParamSetting {
        name: name.to_string(),
        span,
        value_span: Span::new(span.start + eq, end),
    }
}

fn directional(side: Side, origin: Origin) -> DirectionalOp {
    DirectionalOp { side, origin }
}

fn velocity(speed: Speed, origin: Origin) -> VelocityOp {
    VelocityOp { speed, origin }
}

fn program(params: Params, prompt: &str, objects: Vec<ObjectRule>, robot: RobotRule) -> Program {
    Program {
        format: PROGRAM_FORMAT.to_string(),
        version: PROGRAM_VERSION,
        params,
        vocabulary: Vocabulary {
            prompt: prompt.to_string(),
            classes: Vec::new(),
        },
        objects,
        robot,
    }
}

const CAMPUS: &str = "\
# campus rules
param alpha = 3.0
car: side right                # keep right of parked cars
online car: side left, speed slow from \"pass the car on the left, slowly\"
grass: traversable no from \"avoid the grass\"
curtain: traversable yes
online pedestrian: side right, speed slow
robot: speed normal
";

fn campus() -> (Source, Checked, Program) {
    let source = Source::new("campus.norm", CAMPUS);
    let p = Params::default();
    let car = ("car", Kind::SolidObstacle);
    let rules = vec![
        rule(
            &source,
            3,
            Scope::Offline,
            Some(car),
            Fields {
                side: Some(Side::Right),
                ..Fields::default()
            },
        ),
        rule(
            &source,
            4,
            Scope::Online,
            Some(car),
            Fields {
                side: Some(Side::Left),
                speed: Some(Speed::Slow),
                ..Fields::default()
            },
        ),
        rule(
            &source,
            5,
            Scope::Offline,
            Some(("grass", Kind::Region)),
            Fields {
                traversable: Some(Traversable::No),
                ..Fields::default()
            },
        ),
        rule(
            &source,
            6,
            Scope::Offline,
            Some(("curtain", Kind::SoftObstacle)),
            Fields {
                traversable: Some(Traversable::Yes),
                ..Fields::default()
            },
        ),
        rule(
            &source,
            7,
            Scope::Online,
            Some(("pedestrian", Kind::Agent)),
            Fields {
                side: Some(Side::Right),
                speed: Some(Speed::Slow),
                ..Fields::default()
            },
        ),
        rule(
            &source,
            8,
            Scope::Offline,
            None,
            Fields {
                speed: Some(Speed::Normal),
                ..Fields::default()
            },
        ),
    ];
    let [car_off, car_on, grass, curtain, ped, robot] = [0, 1, 2, 3, 4, 5].map(|i| rules[i].clone());
    let car_side = origin(&source, &car_on, vec![origin(&source, &car_off, Vec::new())]);
    let objects = vec![
        ObjectRule {
            class: "car".into(),
            kind: Kind::SolidObstacle,
            semantic: SemanticOp::Infer,
            directional: Some(directional(Side::Left, car_side)),
            velocity: Some(velocity(Speed::Slow, origin(&source, &car_on, Vec::new()))),
        },
        ObjectRule {
            class: "curtain".into(),
            kind: Kind::SoftObstacle,
            semantic: SemanticOp::Stated {
                value: true,
                origin: origin(&source, &curtain, Vec::new()),
            },
            directional: None,
            velocity: None,
        },
        ObjectRule {
            class: "grass".into(),
            kind: Kind::Region,
            semantic: SemanticOp::Stated {
                value: false,
                origin: origin(&source, &grass, Vec::new()),
            },
            directional: None,
            velocity: None,
        },
        ObjectRule {
            class: "pedestrian".into(),
            kind: Kind::Agent,
            semantic: SemanticOp::Infer,
            directional: Some(directional(Side::Right, origin(&source, &ped, Vec::new()))),
            velocity: Some(velocity(Speed::Slow, origin(&source, &ped, Vec::new()))),
        },
    ];
    let settings = vec![setting(&source, "alpha", 2)];
    let robot_rule = RobotRule {
        velocity: Some(velocity(Speed::Normal, origin(&source, &robot, Vec::new()))),
    };
    let program = program(p.clone(), "car. curtain. grass. person.", objects, robot_rule);
    (
        source,
        Checked {
            params: p,
            settings,
            rules,
            ..Checked::default()
        },
        program,
    )
}

const PAPER: &str = "\
param mode = paper
param alpha = 1
param margin = 50 cm
param max_speed = 1.0 m/s
road: side middle, speed fast
strip curtain: side left, traversable yes
manhole cover: traversable no
";

fn paper() -> (Source, Checked, Program) {
    let source = Source::new("paper.norm", PAPER);
    let p = Params {
        mode: Mode::Paper,
        alpha: 1.0,
        margin_m: 0.5,
        max_speed_mps: 1.0,
        ..Params::default()
    };
    let road = rule(
        &source,
        5,
        Scope::Offline,
        Some(("road", Kind::Region)),
        Fields {
            side: Some(Side::Middle),
            speed: Some(Speed::Fast),
            ..Fields::default()
        },
    );
    let strip = rule(
        &source,
        6,
        Scope::Offline,
        Some(("strip curtain", Kind::SoftObstacle)),
        Fields {
            side: Some(Side::Left),
            traversable: Some(Traversable::Yes),
            ..Fields::default()
        },
    );
    let manhole = rule(
        &source,
        7,
        Scope::Offline,
        Some(("manhole cover", Kind::Region)),
        Fields {
            traversable: Some(Traversable::No),
            ..Fields::default()
        },
    );
    let objects = vec![
        ObjectRule {
            class: "road".into(),
            kind: Kind::Region,
            semantic: SemanticOp::Infer,
            directional: Some(directional(Side::Middle, origin(&source, &road, Vec::new()))),
            velocity: Some(velocity(Speed::Fast, origin(&source, &road, Vec::new()))),
        },
        ObjectRule {
            class: "strip curtain".into(),
            kind: Kind::SoftObstacle,
            semantic: SemanticOp::Stated {
                value: true,
                origin: origin(&source, &strip, Vec::new()),
            },
            directional: Some(directional(Side::Left, origin(&source, &strip, Vec::new()))),
            velocity: None,
        },
    ];
    let settings = ["mode", "alpha", "margin", "max_speed"]
        .iter()
        .zip(1..)
        .map(|(name, line)| setting(&source, name, line))
        .collect();
    // `manhole cover` has a rule but, in this hand-built program, no object: explain lists it apart.
    let program = program(p.clone(), "road. strip curtain.", objects, RobotRule::default());
    (
        source,
        Checked {
            params: p,
            settings,
            rules: vec![road, strip, manhole],
            ..Checked::default()
        },
        program,
    )
}

#[test]
fn campus_explanation() {
    let (source, checked, program) = campus();
    insta::assert_snapshot!(explain_parts(&checked, &program, &source));
}

#[test]
fn paper_mode_explanation() {
    let (source, checked, program) = paper();
    insta::assert_snapshot!(explain_parts(&checked, &program, &source));
}

#[test]
fn explanation_is_deterministic() {
    let (source, checked, program) = campus();
    assert_eq!(
        explain_parts(&checked, &program, &source),
        explain_parts(&checked, &program, &source)
    );
}

#[test]
fn edge_costs_come_from_the_runtime_curve() {
    let (source, checked, program) = campus();
    let text = explain_parts(&checked, &program, &source);
    let p = &program.params;
    for (side, name) in [(Side::Left, "car"), (Side::Right, "pedestrian")] {
        let at = |t| directional_cost(side, Mode::Default, t, p.alpha, p.c_min, p.c_max);
        let expected = format!("left edge {}, centre {}, right edge {}", at(0.0), at(0.5), at(1.0));
        let section = text.split(&format!("\n{name} (")).nth(1).unwrap();
        assert!(section.contains(&expected), "{name}: {expected} not in\n{section}");
    }
}

#[test]
fn changing_alpha_changes_the_profile() {
    let (source, checked, mut program) = campus();
    let before = explain_parts(&checked, &program, &source);
    program.params.alpha = 1.0;
    let after = explain_parts(&checked, &program, &source);
    assert_ne!(before, after);
    // alpha = 1 is linear: a quarter of the way from the left edge costs a quarter of c_max.
    let op = program.objects[0].directional.as_ref().unwrap();
    assert_eq!(profile::cost_at(op.side, &program.params, 0.25), 63);
}

#[test]
fn no_program_says_why() {
    let source = Source::new("bad.norm", "car: side fast\n");
    let diag = Diagnostic::error(
        "E102",
        "invalid value `fast` for field `side`",
        Span::new(5, 14),
        "here",
    );
    let compilation = Compilation {
        source,
        file: grammar::File::default(),
        checked: Checked::default(),
        program: None,
        diagnostics: vec![diag],
    };
    insta::assert_snapshot!(explain_program(&compilation));
}
