//! Frames in JSON and YAML, rolling and fixed grids, and the two modes.

mod common;

use common::*;
use runtime::frame::{Frame, GridSource, Overrider, ParamOverrides, ParamValue, RollingWindow};
use runtime::program::Mode;
use runtime::{Runtime, RuntimeConfig};

const JSON_FRAME: &str = r#"{"grid": {"resolution": 0.05, "width": 200, "height": 200, "origin": [-5.0, -5.0]},
 "robot": {"x": 0.0, "y": 0.0, "yaw": 0.0},
 "points": [[1.5, 0.0, 0.5], [1.55, 0.1, 0.7], [0.0, 3.0, 0.01]],
 "objects": [{"label": "car", "box": [1.0, -0.5, 2.0, 0.5]}, {"label": "tree", "box": [3.0, 3.0, 3.5, 3.5], "score": 0.7}]}"#;

const YAML_FRAME: &str = "
grid: {resolution: 0.05, width: 200, height: 200, origin: [-5.0, -5.0]}
robot: {x: 0.0, y: 0.0, yaw: 0.0}
points:
  - [1.5, 0.0, 0.5]
  - [1.55, 0.1, 0.7]
  - [0.0, 3.0, 0.01]
objects:
  - {label: car, box: [1.0, -0.5, 2.0, 0.5]}
  - {label: tree, box: [3.0, 3.0, 3.5, 3.5], score: 0.7}
";

#[test]
fn json_and_yaml_frames_of_the_documented_shape_agree() {
    let json: Frame = serde_json::from_str(JSON_FRAME).unwrap();
    let yaml: Frame = serde_yaml::from_str(YAML_FRAME).unwrap();
    assert_eq!(json, yaml);
    assert_eq!(json.grid, GridSource::Fixed(grid_10m()));
    assert_eq!(json.objects[1].score, Some(0.7));
    let mut rt = Runtime::new(car_program(Mode::Default), RuntimeConfig::default()).unwrap();
    let l = rt.tick(&json).unwrap();
    assert_eq!(l.stats.points_obstacle, 2);
    assert_eq!(l.stats.points_out_of_height, 1);
    assert_eq!(l.stats.objects_unknown_label, 1);
    let (ix, iy) = cell_at(l.geo.spec(), 1.5, 0.0);
    assert_eq!(l.geo.get(ix, iy), Some(255));
}

#[test]
fn a_frame_serialises_and_reads_back() {
    let frame: Frame = serde_json::from_str(JSON_FRAME).unwrap();
    let again: Frame = serde_json::from_str(&serde_json::to_string(&frame).unwrap()).unwrap();
    assert_eq!(frame, again);
    let again: Frame = serde_yaml::from_str(&serde_yaml::to_string(&frame).unwrap()).unwrap();
    assert_eq!(frame, again);
}

#[test]
fn unknown_frame_fields_are_rejected() {
    let err = serde_json::from_str::<Frame>(r#"{"robot": {"x": 0, "y": 0}, "pointz": []}"#).unwrap_err();
    assert!(err.to_string().contains("pointz"), "{err}");
}

#[test]
fn the_rolling_window_follows_the_robot_and_snaps_to_the_resolution() {
    let text = r#"{"grid": {"rolling": {"resolution": 0.1, "size_x": 6.0, "size_y": 4.0}},
                   "robot": {"x": 10.03, "y": -2.51, "yaw": 1.0}, "points": [[10.0, -2.5, 0.5]]}"#;
    let frame: Frame = serde_json::from_str(text).unwrap();
    let mut rt = Runtime::new(car_program(Mode::Default), RuntimeConfig::default()).unwrap();
    let l = rt.tick(&frame).unwrap();
    let spec = *l.geo.spec();
    assert_eq!((spec.width, spec.height), (60, 40));
    assert!(
        (spec.origin[0] - 7.0).abs() < 1e-9 && (spec.origin[1] + 4.5).abs() < 1e-9,
        "{:?}",
        spec.origin
    );
    for o in spec.origin {
        assert!(((o / 0.1) - (o / 0.1).round()).abs() < 1e-9);
    }
    assert_eq!(l.geo.at_point(nalgebra::Point2::new(10.0, -2.5)), Some(255));
    // The robot is within one cell of the window's centre.
    let centre = [spec.origin[0] + 3.0, spec.origin[1] + 2.0];
    assert!((centre[0] - 10.03).abs() <= 0.05 + 1e-9 && (centre[1] + 2.51).abs() <= 0.05 + 1e-9);
}

#[test]
fn rolling_and_fixed_grids_agree_where_they_coincide() {
    let mut fixed = car_frame();
    let mut rolling = fixed.clone();
    rolling.grid = GridSource::Rolling {
        rolling: RollingWindow::default(),
    };
    let mut rt = Runtime::new(car_program(Mode::Default), RuntimeConfig::default()).unwrap();
    let a = rt.tick(&fixed).unwrap().clone();
    let b = rt.tick(&rolling).unwrap().clone();
    assert_eq!(
        a, b,
        "a robot at the origin puts the default window on the fixed 10 m grid"
    );
    // Moving the robot moves the window, not the world.
    fixed.robot.x = 1.0;
    rolling.robot.x = 1.0;
    let moved = rt.tick(&rolling).unwrap().clone();
    assert!((moved.geo.spec().origin[0] + 4.0).abs() < 1e-9);
    let p = nalgebra::Point2::new(1.525, 0.025);
    assert_eq!(moved.spat.at_point(p), a.spat.at_point(p));
    assert_eq!(moved.dir.at_point(nalgebra::Point2::new(0.725, -0.775)), Some(243));
}

#[test]
fn the_configured_window_replaces_the_frames() {
    let config = RuntimeConfig {
        rolling_window: Some(RollingWindow {
            resolution: 0.1,
            size_x: 4.0,
            size_y: 4.0,
        }),
        ..Default::default()
    };
    let mut rt = Runtime::new(car_program(Mode::Default), config).unwrap();
    let spec = *rt.tick(&Frame::default()).unwrap().geo.spec();
    assert_eq!((spec.width, spec.height, spec.resolution), (40, 40, 0.1));
    let fixed = *rt.tick(&car_frame()).unwrap().geo.spec();
    assert_eq!(fixed, grid_10m(), "a fixed map stays fixed");
}

#[test]
fn the_mode_comes_from_the_program_unless_the_config_overrides_it() {
    let frame = car_frame();
    let (ix, iy) = cell_at(&grid_10m(), 1.525, 0.775);
    let spat_of = |program_mode: Mode, config_mode: Option<Mode>| {
        let mut params = ParamOverrides::default();
        if let Some(mode) = config_mode {
            params.set("mode", ParamValue::Mode(mode), Overrider::Run).unwrap();
        }
        let config = RuntimeConfig {
            params,
            allow_paper_mode: true,
            ..Default::default()
        };
        let mut rt = Runtime::new(car_program(program_mode), config).unwrap();
        let value = rt.tick(&frame).unwrap().spat.get(ix, iy).unwrap();
        (value, rt.params().mode)
    };
    assert_eq!(spat_of(Mode::Default, None), (0, Mode::Default));
    assert_eq!(spat_of(Mode::Paper, None), (100, Mode::Paper));
    assert_eq!(spat_of(Mode::Default, Some(Mode::Paper)), (100, Mode::Paper));
    assert_eq!(spat_of(Mode::Paper, Some(Mode::Default)), (0, Mode::Default));
}

#[test]
fn the_paper_mode_needs_an_explicit_opt_in() {
    let err = Runtime::new(car_program(Mode::Paper), RuntimeConfig::default()).unwrap_err();
    assert!(err.to_string().contains("experiment mode"), "{err}");
    let mut params = ParamOverrides::default();
    params
        .set("mode", ParamValue::Mode(Mode::Paper), Overrider::Run)
        .unwrap();
    let config = RuntimeConfig {
        params,
        ..Default::default()
    };
    assert!(Runtime::new(car_program(Mode::Default), config.clone()).is_err());
    let allowed = RuntimeConfig {
        allow_paper_mode: true,
        ..config
    };
    assert!(Runtime::new(car_program(Mode::Default), allowed).is_ok());
}

#[test]
fn frame_overrides_change_the_margin() {
    let mut frame = car_frame();
    frame
        .params
        .set("margin_m", ParamValue::Number(0.5), Overrider::Frame)
        .unwrap();
    let mut rt = Runtime::new(car_program(Mode::Default), RuntimeConfig::default()).unwrap();
    let covered = rt
        .tick(&frame)
        .unwrap()
        .dir_mask
        .as_slice()
        .iter()
        .filter(|m| **m)
        .count();
    assert_eq!(covered, 40 * 40);
    assert_eq!(rt.params().margin_m, 0.5);
}
