//! `summary.json`: statistics, objects, counters and the speed limit at the robot.

mod export_common;

use export::summary::{summary, SpeedSource};
use export::write_layers;
use export_common as fx;
use runtime::program::Speed;

#[test]
fn summary_snapshot() {
    let program = fx::program(None);
    let frame = fx::frame(-1.0, 0.05, 0.3);
    let s = summary(&fx::layers(), &frame, &program, &program.params);
    insta::assert_json_snapshot!(s);
}

#[test]
fn summary_json_is_written_and_parses() {
    let dir = fx::out_dir("summary");
    write_layers(&fx::layers(), &fx::frame(1.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(doc["format"], "normnav-tick-summary");
    assert_eq!(doc["robot"]["spat"], 255, "the robot stands inside the car box");
    assert_eq!(
        doc["layers"]["geo"]["value_255"], 101,
        "100 car cells and the LiDAR point"
    );
    assert_eq!(doc["objects"][0]["traversable"], false);
    assert_eq!(doc["objects"][1]["source"], "inferred");
    assert_eq!(doc["stats"]["points_non_finite"], 3);
}

#[test]
fn speed_limit_comes_from_the_object_rule_under_the_robot() {
    let program = fx::program(Some(Speed::Normal));
    let s = summary(&fx::layers(), &fx::frame(-1.0, 0.0, 0.0), &program, &program.params);
    assert_eq!(s.speed_limit.source, SpeedSource::ObjectRule);
    assert_eq!(
        (s.speed_limit.mps, s.speed_limit.class, s.speed_limit.kin),
        (0.3, Some(Speed::Slow), Some(0))
    );
    assert_eq!(s.speed_limit.percent_of_max, 20.0);
    let s = summary(&fx::layers(), &fx::frame(-1.0, 1.3, 0.0), &program, &program.params);
    assert_eq!((s.speed_limit.mps, s.speed_limit.class), (1.5, Some(Speed::Fast)));
}

#[test]
fn speed_limit_falls_back_to_the_robot_rule_then_the_maximum() {
    let with_rule = fx::program(Some(Speed::Normal));
    let s = summary(&fx::layers(), &fx::frame(1.0, 0.0, 0.0), &with_rule, &with_rule.params);
    assert_eq!((s.speed_limit.source, s.speed_limit.mps), (SpeedSource::RobotRule, 0.8));
    let without = fx::program(None);
    let s = summary(&fx::layers(), &fx::frame(1.0, 0.0, 0.0), &without, &without.params);
    assert_eq!((s.speed_limit.source, s.speed_limit.mps), (SpeedSource::MaxSpeed, 1.5));
    let off_grid = summary(&fx::layers(), &fx::frame(50.0, 0.0, 0.0), &with_rule, &with_rule.params);
    assert_eq!(off_grid.robot.cell, None);
    assert_eq!(off_grid.speed_limit.source, SpeedSource::RobotRule);
}

#[test]
fn speed_between_classes_is_interpolated_and_capped() {
    let mut program = fx::program(None);
    let mut layers = fx::layers();
    let (ix, iy) = fx::spec().cell_of(nalgebra::Point2::new(-1.0, 0.0)).unwrap();
    *layers.kin.get_mut(ix, iy).unwrap() = 191;
    program.params.max_speed_mps = 1.0;
    let s = summary(&layers, &fx::frame(-1.0, 0.0, 0.0), &program, &program.params);
    assert_eq!(s.speed_limit.class, None);
    assert_eq!(
        s.speed_limit.mps, 1.0,
        "0.8 + 0.7 * 64/128 = 1.15, capped at max_speed 1.0"
    );
    program.params.max_speed_mps = 1.5;
    let s = summary(&layers, &fx::frame(-1.0, 0.0, 0.0), &program, &program.params);
    assert!((s.speed_limit.mps - 1.15).abs() < 1e-9, "{}", s.speed_limit.mps);
}
