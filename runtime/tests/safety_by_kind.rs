//! Safety by kind: in the default mode a solid obstacle or an agent is lethal whatever
//! LiDAR saw, and whether or not a rule names it; the paper mode keeps the paper's
//! inference. Programs that would free a person are refused.

mod common;

use common::*;
use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::output::{IgnoredReason, TraversabilitySource};
use runtime::program::{Kind, Mode, Params, SemanticOp, Side};
use runtime::{Program, ProgramError, Runtime};

const PERSON: [f64; 4] = [1.0, -0.3, 1.4, 0.3];

/// A program with `pedestrian: side right` (margin 0.3 m) and a car it names too.
fn pedestrian_program(mode: Mode) -> Program {
    let params = Params {
        margin_m: 0.3,
        mode,
        ..Params::default()
    };
    let ped = rule("pedestrian", Kind::Agent, None, Some(Side::Right), None);
    let car = rule("car", Kind::SolidObstacle, None, None, None);
    program(
        params,
        vec![
            entry("car", Kind::SolidObstacle, &["car"]),
            entry("pedestrian", Kind::Agent, &["person", "people", "pedestrian"]),
        ],
        vec![car, ped],
    )
}

fn frame(objects: Vec<FrameObject>) -> Frame {
    Frame {
        grid: GridSource::Fixed(grid_10m()),
        robot: Pose::default(),
        points: vec![],
        objects,
        params: Default::default(),
    }
}

fn object(label: &str, bbox: [f64; 4]) -> FrameObject {
    FrameObject {
        label: label.into(),
        bbox,
        score: Some(0.9),
    }
}

fn inside(c: nalgebra::Point2<f64>, b: [f64; 4]) -> bool {
    c.x >= b[0] && c.x <= b[2] && c.y >= b[1] && c.y <= b[3]
}

#[test]
fn a_person_with_no_returns_is_lethal_and_the_gradient_lies_around_it() {
    let mut rt = Runtime::new(pedestrian_program(Mode::Default), experiments()).unwrap();
    let l = rt.tick(&frame(vec![object("person", PERSON)])).unwrap();
    let report = &l.objects[0];
    assert_eq!(report.mean_geo, Some(100.0), "LiDAR saw nothing");
    assert_eq!((report.traversable, report.source), (false, TraversabilitySource::Kind));
    let spec = *l.spat.spec();
    let margin = [PERSON[0] - 0.3, PERSON[1] - 0.3, PERSON[2] + 0.3, PERSON[3] + 0.3];
    let (mut in_box, mut in_strip) = (0, 0);
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let c = spec.cell_center(ix, iy).unwrap();
            let spat = l.spat.get(ix, iy).unwrap();
            if inside(c, PERSON) {
                in_box += 1;
                assert_eq!(spat, 255, "inside the person's box at ({ix}, {iy})");
            } else if inside(c, margin) {
                in_strip += 1;
                assert_eq!(l.dir_mask.get(ix, iy), Some(true), "the gradient covers the strip");
                assert_eq!(spat, l.dir.get(ix, iy).unwrap(), "the strip costs the gradient");
            } else {
                assert_eq!(l.dir_mask.get(ix, iy), Some(false), "nothing beyond the margin");
            }
        }
    }
    assert!(in_box > 0 && in_strip > 0);
    // Keeping right of the person: the strip on its right (negative y at yaw 0) is the cheap side.
    let (right, left) = (cell_at(&spec, 1.2, -0.5), cell_at(&spec, 1.2, 0.5));
    assert!(l.spat.get(right.0, right.1) < l.spat.get(left.0, left.1));
    let expected = reference(
        &rt.program().clone(),
        &rt.params().clone(),
        &frame(vec![object("person", PERSON)]),
    );
    assert_matches_reference(rt.plan().unwrap(), &expected);
}

#[test]
fn the_paper_mode_keeps_the_papers_inference() {
    let mut rt = Runtime::new(pedestrian_program(Mode::Paper), experiments()).unwrap();
    let f = frame(vec![object("person", PERSON)]);
    rt.tick(&f).unwrap();
    let expected = reference(&rt.program().clone(), &rt.params().clone(), &f);
    let l = rt.plan().unwrap();
    let report = &l.objects[0];
    assert_eq!(
        (report.traversable, report.source),
        (true, TraversabilitySource::Inferred)
    );
    let (ix, iy) = cell_at(l.spat.spec(), 1.2, 0.0);
    assert!(l.spat.get(ix, iy) < Some(255), "the paper's rule frees the box");
    assert_matches_reference(l, &expected);
}

#[test]
fn a_detected_solid_obstacle_or_agent_counts_without_a_rule() {
    // The program names only the car; the detector also saw a person, a child, a bench and grass.
    let params = Params::default();
    let car = rule("car", Kind::SolidObstacle, None, Some(Side::Left), None);
    let p = program(
        params,
        vec![
            entry("car", Kind::SolidObstacle, &["car"]),
            unnamed_entry("bench", Kind::SolidObstacle, &["bench"]),
            unnamed_entry("grass", Kind::Region, &["grass"]),
        ],
        vec![car],
    );
    let objects = vec![
        object("Person", [1.0, 1.0, 1.5, 1.5]),
        object("kids", [-2.0, 1.0, -1.5, 1.5]),
        object("bench", [2.0, -2.0, 2.5, -1.5]),
        object("grass", [-3.0, -3.0, -1.0, -1.0]),
        object("forklift", [3.0, 3.0, 3.5, 3.5]),
    ];
    let f = frame(objects);
    let mut rt = Runtime::new(p, experiments()).unwrap();
    rt.tick(&f).unwrap();
    let expected = reference(&rt.program().clone(), &rt.params().clone(), &f);
    let program = rt.program().clone();
    let l = rt.plan().unwrap();
    let by_label = |label: &str| l.objects.iter().find(|o| o.label == label).unwrap();
    for label in ["Person", "kids", "bench"] {
        let o = by_label(label);
        assert!(
            !o.rule && !o.traversable && o.source == TraversabilitySource::Kind,
            "{o:?}"
        );
        let (ix, iy) = cell_at(l.spat.spec(), o.bbox[0] + 0.2, o.bbox[1] + 0.2);
        assert_eq!(l.spat.get(ix, iy), Some(255), "{label}");
        assert_eq!(l.dir_mask.get(ix, iy), Some(false), "{label}: no rule, no gradient");
    }
    let grass = by_label("grass");
    assert!(grass.traversable && grass.source == TraversabilitySource::NoRule);
    assert_eq!(l.ignored.len(), 1);
    assert_eq!(
        (l.ignored[0].label.as_str(), l.ignored[0].reason),
        ("forklift", IgnoredReason::UnknownLabel)
    );
    assert_matches_reference(l, &expected);
    // The paper mode grounds only the classes its rules name.
    let mut paper = program;
    paper.params.mode = Mode::Paper;
    let mut rt = Runtime::new(paper, experiments()).unwrap();
    let l = rt.tick(&f).unwrap();
    let without_rule = l
        .ignored
        .iter()
        .filter(|i| i.reason == IgnoredReason::NoRulePaperMode)
        .count();
    assert_eq!((without_rule, l.stats.objects_without_rule), (4, 4));
}

#[test]
fn labels_fold_underscores_and_dashes_like_rule_targets() {
    let params = Params::default();
    let parked = rule("parked car", Kind::SolidObstacle, None, Some(Side::Left), None);
    let p = program(
        params,
        vec![entry("parked car", Kind::SolidObstacle, &[])],
        vec![parked],
    );
    let mut rt = Runtime::new(p, experiments()).unwrap();
    for label in ["parked_car", "Parked-Car", "PARKED   car"] {
        let l = rt.tick(&frame(vec![object(label, [1.0, -0.5, 2.0, 0.5])])).unwrap();
        assert_eq!(l.objects.len(), 1, "{label}");
        assert!(l.ignored.is_empty(), "{label}");
    }
}

fn invalid(p: Program) -> String {
    match p.validate() {
        Err(ProgramError::Invalid(m)) => m,
        other => panic!("expected an invalid program, got {other:?}"),
    }
}

#[test]
fn programs_that_would_free_a_person_are_refused() {
    let mut p = pedestrian_program(Mode::Default);
    p.objects[1].semantic = SemanticOp::Stated {
        value: true,
        origin: origin(),
    };
    assert!(invalid(p).contains("an agent can never be traversable"));
    let mut p = pedestrian_program(Mode::Default);
    p.objects[0].semantic = SemanticOp::Stated {
        value: true,
        origin: origin(),
    };
    assert!(invalid(p).contains("a solid obstacle can never be traversable"));
    // A vocabulary that re-kinds a person, or lends a person's name to another class.
    let mut p = pedestrian_program(Mode::Default);
    p.vocabulary.classes[1].kind = Kind::SoftObstacle;
    p.objects[1].kind = Kind::SoftObstacle;
    assert!(invalid(p).contains("always an agent"));
    let mut p = pedestrian_program(Mode::Default);
    p.vocabulary.classes[0].labels.push("person".into());
    p.vocabulary.classes[1].labels.retain(|l| l != "person");
    assert!(invalid(p).contains("always an agent"));
}

#[test]
fn a_program_without_people_still_sees_people() {
    let params = Params::default();
    let grass = rule("grass", Kind::Region, Some(false), None, None);
    let p = program(params, vec![entry("grass", Kind::Region, &[])], vec![grass]);
    let mut rt = Runtime::new(p, experiments()).unwrap();
    let names: Vec<&str> = rt
        .program()
        .vocabulary
        .classes
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert!(names.contains(&"pedestrian") && names.contains(&"child") && names.contains(&"cyclist"));
    let l = rt
        .tick(&frame(vec![
            object("person", PERSON),
            object("toddler", [-1.0, -1.0, -0.5, -0.5]),
        ]))
        .unwrap();
    assert!(l
        .objects
        .iter()
        .all(|o| !o.traversable && o.source == TraversabilitySource::Kind));
    assert_eq!(l.objects.len(), 2);
}
