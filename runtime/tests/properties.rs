//! Properties of the layers over random frames, programs, headings and parameters.

mod common;

use common::*;
use proptest::prelude::*;
use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::program::{Kind, Mode, Params, SemanticOp, Side, Speed};
use runtime::{GridSpec, Runtime, RuntimeConfig};

const KINDS: [Kind; 4] = [Kind::SolidObstacle, Kind::SoftObstacle, Kind::Region, Kind::Agent];
const SIDES: [Side; 3] = [Side::Left, Side::Right, Side::Middle];
const SPEEDS: [Speed; 3] = [Speed::Slow, Speed::Normal, Speed::Fast];

fn small_grid() -> GridSpec {
    GridSpec {
        resolution: 0.1,
        width: 48,
        height: 40,
        origin: [-2.4, -2.0],
    }
}

/// Per class: kind index, stated traversability, side index, speed index, whether a rule names it.
type RuleSpec = (usize, Option<bool>, Option<usize>, Option<usize>, bool);

#[derive(Debug, Clone)]
struct Case {
    mode: Mode,
    alpha: f64,
    yaw: f64,
    /// Per class: kind, stated traversability, side, speed.
    rules: Vec<RuleSpec>,
    /// Per object: class (one past the last: a label that names no class), spelling, box.
    objects: Vec<(usize, usize, [f64; 4])>,
    points: Vec<[f64; 3]>,
}

fn arb_box() -> impl Strategy<Value = [f64; 4]> {
    (-3.0..3.0f64, -2.5..2.5f64, 0.0..1.5f64, 0.0..1.5f64).prop_map(|(x, y, hx, hy)| [x - hx, y - hy, x + hx, y + hy])
}

fn arb_case() -> impl Strategy<Value = Case> {
    let rule = (
        0..4usize,
        prop::option::of(any::<bool>()),
        prop::option::of(0..3usize),
        prop::option::of(0..3usize),
        prop::bool::weighted(0.8),
    );
    (
        prop_oneof![Just(Mode::Default), Just(Mode::Paper)],
        0.3..5.0f64,
        -4.0..4.0f64,
        prop::collection::vec(rule, 1..4),
        prop::collection::vec((0..5usize, 0..3usize, arb_box()), 0..5),
        prop::collection::vec((-2.6..2.6f64, -2.2..2.2f64, -0.2..1.6f64), 0..300),
    )
        .prop_map(|(mode, alpha, yaw, rules, objects, points)| Case {
            mode,
            alpha,
            yaw,
            objects: objects
                .into_iter()
                .map(|(c, spelling, b)| (c % (rules.len() + 1), spelling, b))
                .collect(),
            rules,
            points: points.into_iter().map(|(x, y, z)| [x, y, z]).collect(),
        })
}

fn build(case: &Case) -> (runtime::Program, Frame) {
    let params = Params {
        alpha: case.alpha,
        mode: case.mode,
        margin_m: 0.4,
        robot_radius_m: 0.25,
        ..Params::default()
    };
    let mut classes = vec![];
    let mut rules = vec![];
    for (i, (kind, stated, side, speed, named)) in case.rules.iter().enumerate() {
        let kind = KINDS[*kind];
        let name = format!("class{i}");
        if !named {
            // A class no rule names: in the vocabulary for its kind only.
            classes.push(unnamed_entry(&name, kind, &[&format!("label {i}")]));
            continue;
        }
        // The compiler only lets soft obstacles and regions be stated traversable.
        let stated = stated.filter(|v| !*v || matches!(kind, Kind::SoftObstacle | Kind::Region));
        classes.push(entry(&name, kind, &[&format!("label {i}")]));
        rules.push(rule(
            &name,
            kind,
            stated,
            side.map(|s| SIDES[s]),
            speed.map(|s| SPEEDS[s]),
        ));
    }
    // Labels are spelt as detectors spell them: case, `_`, `-` and spaces vary.
    let spell = |c: usize, style: usize| match style {
        0 => format!("Label  {c}"),
        1 => format!("label_{c}"),
        _ => format!("LABEL-{c}"),
    };
    let objects = case
        .objects
        .iter()
        .map(|&(c, style, b)| FrameObject {
            label: if c == case.rules.len() {
                "mystery thing".into()
            } else {
                spell(c, style)
            },
            bbox: b,
            score: None,
        })
        .collect();
    let frame = Frame {
        grid: GridSource::Fixed(small_grid()),
        robot: Pose {
            x: 0.3,
            y: -0.1,
            yaw: case.yaw,
        },
        points: case.points.clone(),
        objects,
        params: Default::default(),
    };
    (program(params, classes, rules), frame)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn layers_equal_the_naive_reference(case in arb_case()) {
        let (program, frame) = build(&case);
        let mut rt = Runtime::new(program.clone(), experiments()).unwrap();
        rt.tick(&frame).unwrap();
        let layers = rt.plan().unwrap();
        assert_matches_reference(layers, &reference(&program, &program.params, &frame));
    }

    #[test]
    fn every_value_is_in_range(case in arb_case()) {
        let (program, frame) = build(&case);
        let mut rt = Runtime::new(program, experiments()).unwrap();
        let l = rt.tick(&frame).unwrap();
        prop_assert!(l.geo.as_slice().iter().all(|v| *v == 100 || *v == 255));
        prop_assert!(l.sem.as_slice().iter().all(|v| *v <= 2));
        prop_assert!(l.fused.as_slice().iter().all(|v| *v == 100 || *v == 255));
        prop_assert!(l.vel.as_slice().iter().zip(l.vel_mask.as_slice()).all(|(v, m)| !*m || [0, 127, 255].contains(v)));
        prop_assert!(l.dir.as_slice().iter().zip(l.dir_mask.as_slice()).all(|(v, m)| *m || *v == 0));
        prop_assert_eq!(l.kin.as_slice(), l.vel.as_slice());
        let spat_ok = l.spat.as_slice().iter().zip(l.fused.as_slice()).zip(l.dir.as_slice());
        prop_assert!(spat_ok.clone().all(|((s, i), d)| *s == *i || *s == *d));
        prop_assert_eq!(l.objects.len() + l.ignored.len(), frame.objects.len());
        prop_assert_eq!(l.ignored.len(), l.stats.objects_unknown_label + l.stats.objects_without_rule);
    }

    #[test]
    fn no_cell_inside_a_solid_obstacle_or_an_agent_is_cheaper_than_lethal(case in arb_case()) {
        let case = Case { mode: Mode::Default, ..case };
        let (program, frame) = build(&case);
        let mut rt = Runtime::new(program.clone(), RuntimeConfig::default()).unwrap();
        rt.tick(&frame).unwrap();
        let l = rt.plan().unwrap();
        let spec = *l.spat.spec();
        for o in &frame.objects {
            let Some(class) = class_of(&o.label) else { continue };
            if !matches!(KINDS[case.rules[class].0], Kind::SolidObstacle | Kind::Agent) { continue; }
            for iy in 0..spec.height {
                for ix in 0..spec.width {
                    let c = spec.cell_center(ix, iy).unwrap();
                    let b = o.bbox;
                    if c.x >= b[0] && c.x <= b[2] && c.y >= b[1] && c.y <= b[3] {
                        prop_assert_eq!(l.spat.get(ix, iy), Some(255), "{} at ({}, {})", o.label, ix, iy);
                        prop_assert_eq!(l.blocked.as_ref().and_then(|g| g.get(ix, iy)), Some(true));
                    }
                }
            }
        }
    }

    #[test]
    fn lethal_geometry_stays_lethal_unless_a_stated_soft_obstacle_covers_it(case in arb_case()) {
        let case = Case { mode: Mode::Default, ..case };
        let (program, frame) = build(&case);
        let mut rt = Runtime::new(program.clone(), RuntimeConfig::default()).unwrap();
        let l = rt.tick(&frame).unwrap();
        let spec = *l.geo.spec();
        let soft_yes: Vec<[f64; 4]> = frame.objects.iter().filter(|o| {
            let Some(class) = class_of(&o.label) else { return false };
            let Some(r) = program.objects.iter().find(|r| r.class == format!("class{class}")) else { return false };
            r.kind == Kind::SoftObstacle && matches!(r.semantic, SemanticOp::Stated { value: true, .. })
        }).map(|o| o.bbox).collect();
        for iy in 0..spec.height {
            for ix in 0..spec.width {
                if l.geo.get(ix, iy) != Some(255) { continue; }
                let c = spec.cell_center(ix, iy).unwrap();
                let excused = soft_yes.iter().any(|b| c.x >= b[0] && c.x <= b[2] && c.y >= b[1] && c.y <= b[3]);
                prop_assert!(excused || l.spat.get(ix, iy) == Some(255), "cell ({}, {})", ix, iy);
            }
        }
    }

    #[test]
    fn cost_rises_away_from_the_preferred_side(
        side in 0..3usize, alpha in 0.2..6.0f64, yaw in -4.0..4.0f64, bbox in arb_box(), mode_paper in any::<bool>()
    ) {
        let side = SIDES[side];
        let (l, lateral) = single_box(side, alpha, yaw, bbox, if mode_paper && side == Side::Left { Mode::Paper } else { Mode::Default });
        let cells = covered(&l, &lateral);
        // Key: how far from the preferred side (left: from u1; right: from u3; middle: from the centre).
        let away = |s: f64| match side {
            Side::Left => lateral.u1 - s,
            Side::Right => s - lateral.u3,
            Side::Middle => (s - (lateral.u1 + lateral.u3) / 2.0).abs(),
        };
        let mut keyed: Vec<(f64, u8)> = cells.iter().map(|(s, c)| (away(*s), *c)).collect();
        keyed.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        for w in keyed.windows(2) {
            if w[1].0 - w[0].0 > 1e-9 {
                prop_assert!(w[0].1 <= w[1].1, "{:?} then {:?}", w[0], w[1]);
            }
        }
    }

    #[test]
    fn turning_the_heading_by_pi_swaps_left_and_right(alpha in 0.2..6.0f64, yaw in -4.0..4.0f64, bbox in arb_box()) {
        let (left, _) = single_box(Side::Left, alpha, yaw, bbox, Mode::Default);
        let (right, _) = single_box(Side::Right, alpha, yaw + std::f64::consts::PI, bbox, Mode::Default);
        prop_assert_eq!(left.dir_mask.as_slice(), right.dir_mask.as_slice());
        for (a, b) in left.dir.as_slice().iter().zip(right.dir.as_slice()) {
            prop_assert!(a.abs_diff(*b) <= 1, "{} vs {}", a, b);
        }
    }

    #[test]
    fn alpha_one_is_linear(side in 0..2usize, yaw in -4.0..4.0f64, bbox in arb_box(), paper in any::<bool>()) {
        let side = SIDES[side];
        let mode = if paper { Mode::Paper } else { Mode::Default };
        let (l, lateral) = single_box(side, 1.0, yaw, bbox, mode);
        for (s, c) in covered(&l, &lateral) {
            if lateral.u1 - lateral.u3 < 1e-9 { prop_assert_eq!(c, 127); continue; }
            let t = ((lateral.u1 - s) / (lateral.u1 - lateral.u3)).clamp(0.0, 1.0);
            let t = if side == Side::Right { 1.0 - t } else { t };
            let linear = (255.0 * t).floor();
            prop_assert!((f64::from(c) - linear).abs() <= 1.0, "t = {} cost {}", t, c);
        }
    }
}

/// Returns the class index a generated label spells, or `None` for a label of no class.
fn class_of(label: &str) -> Option<usize> {
    label.rsplit([' ', '_', '-']).next()?.parse().ok()
}

/// One traversable box with a side rule, no points: the directional layer alone.
fn single_box(
    side: Side,
    alpha: f64,
    yaw: f64,
    bbox: [f64; 4],
    mode: Mode,
) -> (runtime::Layers, runtime::directional::Lateral) {
    let params = Params {
        alpha,
        mode,
        ..Params::default()
    };
    let r = rule("lane", Kind::Region, None, Some(side), None);
    let p = program(params, vec![entry("lane", Kind::Region, &[])], vec![r]);
    let frame = Frame {
        grid: GridSource::Fixed(small_grid()),
        robot: Pose { x: 0.0, y: 0.0, yaw },
        points: vec![],
        objects: vec![FrameObject {
            label: "lane".into(),
            bbox,
            score: None,
        }],
        params: Default::default(),
    };
    let mut rt = Runtime::new(p, experiments()).unwrap();
    let layers = rt.tick(&frame).unwrap().clone();
    (layers, runtime::directional::Lateral::of_box(bbox, yaw))
}

/// `(s, C_dir)` of every cell the directional box covers.
fn covered(l: &runtime::Layers, lateral: &runtime::directional::Lateral) -> Vec<(f64, u8)> {
    let spec = *l.dir.spec();
    let mut out = vec![];
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            if l.dir_mask.get(ix, iy) == Some(true) {
                let c = spec.cell_center(ix, iy).unwrap();
                out.push((lateral.s(c.x, c.y), l.dir.get(ix, iy).unwrap()));
            }
        }
    }
    out
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -3.0..3.0f64,
        1 => Just(f64::NAN),
        1 => prop_oneof![Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(1e300)],
    ]
}

proptest! {
    #[test]
    fn point_counts_match_a_naive_classification(
        points in prop::collection::vec((coordinate(), coordinate(), -0.5..2.0f64, any::<bool>()), 0..200)
    ) {
        let points: Vec<[f64; 3]> = points.into_iter().map(|(x, y, z, nan_z)| [x, y, if nan_z && x > 2.0 { f64::NAN } else { z }]).collect();
        let spec = small_grid();
        let frame = Frame { grid: GridSource::Fixed(spec), points: points.clone(), ..Frame::default() };
        let mut rt = Runtime::new(car_program(Mode::Default), RuntimeConfig::default()).unwrap();
        let s = rt.tick(&frame).unwrap().stats;
        let p = Params::default();
        let (mut nf, mut off, mut height, mut obstacle) = (0, 0, 0, 0);
        for q in &points {
            if !q.iter().all(|v| v.is_finite()) { nf += 1; }
            else if spec.cell_of(nalgebra::Point2::new(q[0], q[1])).is_none() { off += 1; }
            else if !(q[2] > p.z_min_m && q[2] < p.h_max_m) { height += 1; }
            else { obstacle += 1; }
        }
        prop_assert_eq!((s.points_total, s.points_non_finite, s.points_off_grid), (points.len(), nf, off));
        prop_assert_eq!((s.points_out_of_height, s.points_obstacle), (height, obstacle));
    }
}
