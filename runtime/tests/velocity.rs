//! The velocity layer, the limiter at the robot and the look-ahead along a path.

mod common;

use common::*;
use nalgebra::Point2;
use runtime::frame::{Frame, FrameObject, GridSource};
use runtime::program::{Kind, Params, RobotRule, Speed};
use runtime::velocity::{lookahead, speed_for_value, speed_limit_at, SpeedSource};
use runtime::Runtime;

fn two_zones(robot: Option<Speed>) -> (runtime::Program, Frame) {
    let params = Params::default();
    let car = rule("car", Kind::SolidObstacle, None, None, Some(Speed::Slow));
    let crossing = rule("crosswalk", Kind::Region, None, None, Some(Speed::Fast));
    let classes = vec![
        entry("car", Kind::SolidObstacle, &[]),
        entry("crosswalk", Kind::Region, &[]),
    ];
    let mut p = program(params.clone(), classes, vec![car, crossing]);
    p.robot = RobotRule {
        velocity: robot.map(speed_op),
    };
    let frame = Frame {
        grid: GridSource::Fixed(grid_10m()),
        objects: vec![
            FrameObject {
                label: "crosswalk".into(),
                bbox: [0.0, -1.0, 3.0, 1.0],
                score: None,
            },
            FrameObject {
                label: "car".into(),
                bbox: [2.0, -0.5, 4.0, 0.5],
                score: None,
            },
        ],
        ..Frame::default()
    };
    (p, frame)
}

#[test]
fn the_slowest_rule_wins_where_boxes_overlap() {
    let (p, frame) = two_zones(None);
    let mut rt = Runtime::new(p, experiments()).unwrap();
    let l = rt.tick(&frame).unwrap();
    let at = |x: f64, y: f64| {
        let (ix, iy) = cell_at(l.vel.spec(), x, y);
        (l.vel.get(ix, iy).unwrap(), l.vel_mask.get(ix, iy).unwrap())
    };
    assert_eq!(at(1.0, 0.0), (255, true));
    assert_eq!(at(2.5, 0.0), (0, true));
    assert_eq!(at(3.5, 0.0), (0, true));
    assert_eq!(at(-1.0, 0.0), (0, false));
    assert_eq!(l.kin, l.vel);
}

#[test]
fn the_limiter_maps_values_piecewise_linearly() {
    let p = Params::default();
    assert_eq!(speed_for_value(0, &p), 0.3);
    assert!((speed_for_value(127, &p) - 0.8).abs() < 1e-12);
    assert_eq!(speed_for_value(255, &p), 1.5);
    assert!((speed_for_value(191, &p) - (0.8 + 0.7 * 64.0 / 128.0)).abs() < 1e-12);
    let capped = Params {
        max_speed_mps: 1.0,
        ..Params::default()
    };
    assert_eq!(speed_for_value(255, &capped), 1.0);
    let mut last = 0.0;
    for v in 0..=255u8 {
        let s = speed_for_value(v, &p);
        assert!(s >= last, "monotone at {v}");
        last = s;
    }
}

#[test]
fn the_speed_at_the_robot_comes_from_its_cell_or_the_defaults() {
    let (p, mut frame) = two_zones(Some(Speed::Normal));
    frame.robot.x = -2.0;
    let robot_rule = p.robot.clone();
    let mut rt = Runtime::new(p, experiments()).unwrap();
    let l = rt.tick(&frame).unwrap().clone();
    let params = rt.params().clone();
    let fast = speed_limit_at(&l, &params, &robot_rule, Point2::new(1.0, 0.0));
    assert_eq!(fast.mps, 1.5);
    assert!(matches!(fast.source, SpeedSource::Rule { value: 255, .. }));
    let default = speed_limit_at(&l, &params, &robot_rule, Point2::new(-2.0, 0.0));
    assert_eq!(default.mps, 0.8);
    assert_eq!(default.source, SpeedSource::RobotDefault { speed: Speed::Normal });
    let off = speed_limit_at(&l, &params, &RobotRule::default(), Point2::new(50.0, 0.0));
    assert_eq!((off.mps, off.source), (1.5, SpeedSource::MaxSpeed));
    assert_eq!(
        rt.speed_limit_at_robot().unwrap().mps,
        0.8,
        "robot at x = -2, outside both boxes"
    );
}

#[test]
fn lookahead_takes_the_slowest_cell_along_the_path() {
    let (p, frame) = two_zones(None);
    let robot_rule = p.robot.clone();
    let mut rt = Runtime::new(p, experiments()).unwrap();
    let l = rt.tick(&frame).unwrap().clone();
    let params = rt.params().clone();
    let path = [Point2::new(-1.0, 0.0), Point2::new(1.0, 0.0), Point2::new(2.2, 0.3)];
    let ahead = lookahead(&l, &params, &robot_rule, &path);
    assert_eq!(ahead.mps, 0.3, "the diagonal leg crosses the car's box");
    let clear = lookahead(
        &l,
        &params,
        &robot_rule,
        &[Point2::new(-1.0, 0.0), Point2::new(1.0, 0.0)],
    );
    assert_eq!(clear.mps, 1.5);
    let away = lookahead(
        &l,
        &params,
        &robot_rule,
        &[Point2::new(-4.0, 4.0), Point2::new(-4.0, -4.0)],
    );
    assert_eq!(away.source, SpeedSource::MaxSpeed);
    let beyond = lookahead(
        &l,
        &params,
        &robot_rule,
        &[Point2::new(-100.0, 0.0), Point2::new(100.0, 0.0)],
    );
    assert_eq!(beyond.mps, 0.3, "segments are clipped to the grid, not dropped");
    assert_eq!(lookahead(&l, &params, &robot_rule, &[]).source, SpeedSource::MaxSpeed);
}

#[test]
fn the_traversal_visits_every_crossed_cell_once() {
    let spec = runtime::GridSpec {
        resolution: 1.0,
        width: 10,
        height: 10,
        origin: [0.0, 0.0],
    };
    let mut cells = vec![];
    runtime::velocity::cells_along(&spec, Point2::new(0.5, 0.5), Point2::new(3.5, 2.5), &mut |x, y| {
        cells.push((x, y))
    });
    assert_eq!(cells.first(), Some(&(0, 0)));
    assert_eq!(cells.last(), Some(&(3, 2)));
    assert_eq!(cells.len(), 6);
    assert!(cells
        .windows(2)
        .all(|w| w[0].0.abs_diff(w[1].0) + w[0].1.abs_diff(w[1].1) == 1));
}
