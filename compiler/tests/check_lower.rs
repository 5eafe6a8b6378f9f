//! Lowering and pipeline tests: numbers, overrides, vocabulary, modes, strictness, determinism.

use compiler::compile::{compile, compile_parsed};
use compiler::model::{Compilation, Context, Options, Source};
use compiler::ontology::Ontology;
use grammar::ast::{Item, Rule, Target};
use grammar::{File, Node, Span};
use proptest::prelude::*;
use runtime::gradient::boundary_costs;
use runtime::program::{Kind, Mode, Scope, SemanticOp, Side, Speed};
use runtime::velocity::{speed_cost, speed_mps};
use runtime::Program;

fn ctx(options: Options) -> Context {
    Context {
        ontology: Ontology::embedded(),
        options,
    }
}

fn build(text: &str) -> Compilation {
    compile(&Source::new("test.norm", text), &ctx(Options::default()))
}

fn program(text: &str) -> Program {
    let c = build(text);
    assert!(!c.has_errors(), "{:#?}", c.diagnostics);
    c.program.expect("program")
}

fn object<'a>(p: &'a Program, class: &str) -> &'a runtime::program::ObjectRule {
    p.objects.iter().find(|o| o.class == class).expect("object")
}

#[test]
fn boundary_costs_follow_the_table() {
    // The program states the side; the costs come from the runtime's table with the program's parameters.
    let p = program("car: side left\nroad: side right\ncorridor: side middle\n");
    let costs = |c: &str| {
        let d = object(&p, c).directional.as_ref().unwrap();
        boundary_costs(d.side, p.params.c_min, p.params.c_max)
    };
    assert_eq!(costs("car"), (0.0, 127.5, 255.0));
    assert_eq!(costs("road"), (255.0, 127.5, 0.0));
    assert_eq!(costs("corridor"), (255.0, 0.0, 255.0));
    let p = program("param c_min = 10\nparam c_max = 200\ncar: side left\n");
    let d = object(&p, "car").directional.as_ref().unwrap();
    let (c1, c2, c3) = boundary_costs(d.side, p.params.c_min, p.params.c_max);
    assert_eq!((c1, c2, c3, p.params.alpha), (10.0, 105.0, 200.0, 3.0));
}

#[test]
fn velocity_costs_and_targets() {
    let p = program("car: speed slow\nroad: speed normal\nramp: speed fast\nrobot: speed normal\n");
    let v = |c: &str| object(&p, c).velocity.clone().unwrap().speed;
    let numbers = |speed: Speed| (speed_cost(speed, &p.params), speed_mps(speed, &p.params));
    assert_eq!((v("car"), numbers(v("car"))), (Speed::Slow, (0, 0.3)));
    assert_eq!(numbers(v("road")), (127, 0.8));
    assert_eq!(numbers(v("ramp")), (255, 1.5));
    let robot = p.robot.velocity.clone().unwrap();
    assert_eq!((robot.speed, numbers(robot.speed).0), (Speed::Normal, 127));
    let p = program("param c_min = 11\nparam c_max = 200\nparam speed.normal = 36 cm/s\nroad: speed normal\n");
    let speed = object(&p, "road").velocity.clone().unwrap().speed;
    assert_eq!(speed_cost(speed, &p.params), 105);
    assert_eq!(speed_mps(speed, &p.params), 0.36);
}

#[test]
fn semantic_follows_traversability() {
    let p = program("car: side left, traversable no\ncurtain: side left, traversable yes\nroad: side right\n");
    let car = object(&p, "car");
    assert!(matches!(car.semantic, SemanticOp::Stated { value: false, .. }));
    let curtain = object(&p, "curtain");
    assert!(matches!(curtain.semantic, SemanticOp::Stated { value: true, .. }));
    let road = object(&p, "road");
    assert_eq!(road.semantic, SemanticOp::Infer);
    assert!(road.directional.is_some() && road.velocity.is_none());
}

#[test]
fn online_overrides_offline_and_records_it() {
    let text = "road: side right, speed normal from \"keep right\"\nonline street: side left\n";
    let c = build(text);
    let p = c.program.clone().unwrap();
    let d = object(&p, "road").directional.clone().unwrap();
    assert_eq!(d.side, Side::Left);
    assert_eq!((d.origin.scope, d.origin.line), (Scope::Online, 2));
    assert_eq!(d.origin.rule, "online street: side left");
    let over = d.origin.overrides.first().unwrap();
    assert_eq!((over.scope, over.line), (Scope::Offline, 1));
    assert_eq!(over.sentence.as_deref(), Some("keep right"));
    assert_eq!(over.rule, "road: side right, speed normal from \"keep right\"");
    let v = object(&p, "road").velocity.clone().unwrap();
    assert_eq!((v.origin.scope, v.origin.overrides.len()), (Scope::Offline, 0));
    let o = c.checked.overrides.first().unwrap();
    assert_eq!(
        (o.class.as_deref(), o.online, o.offline.as_slice()),
        (Some("road"), 1, &[0][..])
    );
    assert_eq!(c.checked.overrides.len(), 1);
    let codes: Vec<_> = c.diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["L304"]);
}

#[test]
fn conflicts_need_the_same_scope() {
    let codes = |t: &str| build(t).diagnostics.iter().map(|d| d.code).collect::<Vec<_>>();
    assert_eq!(codes("car: side left\nvehicles: side right\n"), ["E120"]);
    assert_eq!(codes("car: side left\nonline vehicles: side right\n"), ["L304"]);
    assert_eq!(codes("car: side left\ncar: speed slow\n"), Vec::<&str>::new());
    assert_eq!(codes("online car: side left\nonline car: side left\n"), ["L303"]);
}

#[test]
fn vocabulary_is_sorted_with_prompt_and_labels() {
    let p = program("grass: traversable no\nvehicles: side left\ncurtain: traversable yes\n");
    let all: Vec<_> = p.vocabulary.classes.iter().map(|c| c.name.as_str()).collect();
    let mut sorted_all = all.clone();
    sorted_all.sort();
    assert_eq!(all, sorted_all, "classes are sorted by name");
    let names: Vec<_> = p
        .vocabulary
        .classes
        .iter()
        .filter(|c| c.named)
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(names, ["car", "curtain", "grass"]);
    // Every class of the ontology is known, named by a rule or not: a detector may report it.
    assert!(["pedestrian", "wall", "road", "strip curtain"]
        .iter()
        .all(|c| all.contains(c)));
    // The prompt asks for what the rules name, and always for people.
    assert_eq!(p.vocabulary.prompt, "car. curtain. grass. person.");
    let car = p.vocabulary.classes.iter().find(|c| c.name == "car").unwrap();
    assert_eq!(car.kind, Kind::SolidObstacle);
    for label in ["car", "cars", "vehicle", "vehicles", "汽车"] {
        assert!(
            car.labels.contains(&label.to_string()),
            "{label} missing from {:?}",
            car.labels
        );
    }
    let mut sorted = car.labels.clone();
    sorted.sort();
    assert_eq!(sorted, car.labels);
    let classes: Vec<_> = p.objects.iter().map(|o| o.class.as_str()).collect();
    assert_eq!(classes, ["car", "curtain", "grass"]);
}

#[test]
fn unknown_classes_lower_as_solid_unless_strict() {
    let c = build("lamp thing: side left\n");
    let codes: Vec<_> = c.diagnostics.iter().map(|d| (d.code, d.severity)).collect();
    assert_eq!(codes, [("L301", grammar::Severity::Warning)]);
    let p = c.program.unwrap();
    let named: Vec<_> = p.vocabulary.classes.iter().filter(|e| e.named).collect();
    assert_eq!(named.len(), 1, "one class is named by a rule");
    let entry = named[0];
    assert_eq!(
        (entry.name.as_str(), entry.kind, entry.prompt.as_str()),
        ("lamp thing", Kind::SolidObstacle, "lamp thing.")
    );
    assert_eq!(entry.labels, ["lamp thing"]);
    let strict = Options {
        strict: true,
        mode: None,
    };
    let c = compile(&Source::new("t.norm", "lamp thing: side left\n"), &ctx(strict));
    assert!(c.has_errors());
    assert!(c.program.is_none());
    assert_eq!(c.diagnostics.first().map(|d| d.code), Some("L301"));
}

#[test]
fn mode_option_overrides_the_file() {
    let text = "param mode = paper\ncar: side left\n";
    assert_eq!(program(text).params.mode, Mode::Paper);
    let opts = Options {
        strict: false,
        mode: Some(Mode::Default),
    };
    let p = compile(&Source::new("t.norm", text), &ctx(opts)).program.unwrap();
    assert_eq!(p.params.mode, Mode::Default);
    let opts = Options {
        strict: false,
        mode: Some(Mode::Paper),
    };
    let p = compile(&Source::new("t.norm", "car: side left\n"), &ctx(opts))
        .program
        .unwrap();
    assert_eq!(p.params.mode, Mode::Paper);
}

#[test]
fn parameters_convert_to_si_in_the_program() {
    let p = program("param margin = 50 cm\nparam z_min = 40 mm\nparam max_speed = 7.2 km/h\nparam speed.fast = 150 cm/s\ncar: side left\n");
    assert!((p.params.margin_m - 0.5).abs() < 1e-12);
    assert!((p.params.z_min_m - 0.04).abs() < 1e-12);
    assert!((p.params.max_speed_mps - 2.0).abs() < 1e-12);
    assert!((p.params.speed_fast_mps - 1.5).abs() < 1e-12);
}

#[test]
fn errors_block_the_program_and_are_sorted() {
    let c = build("car: side fast\nparam alpha = 0\npedestrian: traversable yes\n");
    assert!(c.program.is_none());
    let codes: Vec<_> = c.diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["E102", "E114", "S201"]);
}

#[test]
fn safety_cannot_be_silenced() {
    for options in [
        Options::default(),
        Options {
            strict: true,
            mode: Some(Mode::Paper),
        },
    ] {
        let c = compile(&Source::new("t.norm", "people: traversable yes\n"), &ctx(options));
        assert_eq!(c.diagnostics.iter().map(|d| d.code).collect::<Vec<_>>(), ["S201"]);
        assert!(c.program.is_none());
    }
}

#[test]
fn rule_without_fields_is_reported() {
    let target = Node::new(Target::Object("car".into()), Span::new(0, 3));
    let rule = Rule {
        scope: None,
        target,
        fields: Vec::new(),
        provenance: None,
        trailing_comment: None,
    };
    let file = File {
        items: vec![Node::new(Item::Rule(rule), Span::new(0, 4))],
    };
    let c = compile_parsed(
        &Source::new("t.norm", "car:"),
        file,
        Vec::new(),
        &ctx(Options::default()),
    );
    assert_eq!(c.diagnostics.iter().map(|d| d.code).collect::<Vec<_>>(), ["E104"]);
    assert!(c.program.is_none());
}

const DETERMINISM_TEXT: &str = "param alpha = 2\nroad: side right, speed normal\nonline car: side left, speed slow from \"pass the car\"\ncurtain: traversable yes\nrobot: speed normal\ngrass: traversable no\n";

#[test]
fn identical_input_gives_byte_identical_json() {
    let a = serde_json::to_string_pretty(&program(DETERMINISM_TEXT)).unwrap();
    let b = serde_json::to_string_pretty(&program(DETERMINISM_TEXT)).unwrap();
    assert_eq!(a, b);
    let back: Program = serde_json::from_str(&a).unwrap();
    assert_eq!(back, program(DETERMINISM_TEXT));
    // Objects are sorted by class, whatever the order of the rules.
    let mut lines: Vec<&str> = DETERMINISM_TEXT.lines().collect();
    lines.reverse();
    let reversed = program(&lines.join("\n"));
    let classes: Vec<_> = reversed.objects.iter().map(|o| o.class.clone()).collect();
    assert_eq!(classes, ["car", "curtain", "grass", "road"]);
}

fn token() -> impl Strategy<Value = &'static str> {
    prop::sample::select(vec![
        "car",
        "road",
        "robot",
        "online",
        "offline",
        ":",
        ",",
        "side",
        "speed",
        "traversable",
        "left",
        "fast",
        "yes",
        "no",
        "slow",
        "param",
        "alpha",
        "=",
        "-3",
        "1.5",
        "m",
        "km/h",
        "mode",
        "paper",
        "from",
        "\"s\"",
        "#",
        "\n",
        " ",
        "草坪",
        "speed.fast",
        "c_min",
        "300",
    ])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn compile_never_panics_and_sorts(tokens in prop::collection::vec(token(), 0..40)) {
        let text = tokens.join(" ");
        let c = compile(&Source::new("p.norm", text), &ctx(Options::default()));
        let starts: Vec<usize> = c.diagnostics.iter().filter_map(|d| d.primary_span()).map(|s| s.start).collect();
        prop_assert!(starts.windows(2).all(|w| w[0] <= w[1]));
        prop_assert_eq!(c.program.is_some(), !c.has_errors());
    }

    #[test]
    fn compile_never_panics_on_bytes(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let _ = compile(&Source::new("p.norm", text), &ctx(Options { strict: true, mode: None }));
    }
}

#[test]
fn a_file_without_rules_is_warned_about_but_a_broken_rule_is_not_hidden() {
    let codes = |t: &str| build(t).diagnostics.iter().map(|d| d.code).collect::<Vec<_>>();
    for empty in ["", "\n\n", "# rules to come\n", "param tau = 150\n# later\n"] {
        assert_eq!(codes(empty), ["L309"], "{empty:?}");
    }
    assert_eq!(codes("car: side left\n"), Vec::<&str>::new());
    let broken = codes("car side left\n");
    assert!(!broken.contains(&"L309") && !broken.is_empty(), "{broken:?}");
}
