//! Malformed scenarios get an error naming the file and the field.

use sim::scenario::Scenario;

const GOOD: &str = "
format: normnav-scenario
version: 1
id: ok
category: region_following
world:
  extent: [0, -3, 10, 3]
  regions:
    - {class: road, name: road, polygon: [[0, -3], [10, -3], [10, 3], [0, 3]]}
  walls:
    - {name: kiosk, polygon: [[6, 1], [7, 1], [7, 2], [6, 2]]}
robot:
  start: {x: 1, y: 0}
  goal: [9, 0]
instructions:
  offline: [Keep right on the road.]
human_path: [[1, 0, 0], [9, 0, 1]]
predicates:
  - {kind: side_of_region, region: road, side: right}
";

fn error(text: &str) -> (String, String) {
    let e = Scenario::load("bad.yaml", text).unwrap_err();
    assert_eq!(e.file, "bad.yaml");
    assert!(e.to_string().starts_with("bad.yaml: "), "{e}");
    (e.field, e.message)
}

#[test]
fn the_good_scenario_loads() {
    assert!(Scenario::load("ok.yaml", GOOD).is_ok());
}

#[test]
fn an_unknown_predicate_is_named() {
    let (field, message) = error(&GOOD.replace("kind: side_of_region", "kind: hover_over"));
    assert_eq!(field, "predicates[0].kind");
    assert!(message.contains("hover_over"), "{message}");
}

#[test]
fn a_goal_inside_a_wall() {
    let (field, message) = error(&GOOD.replace("goal: [9, 0]", "goal: [6.5, 1.5]"));
    assert_eq!(field, "robot.goal");
    assert!(message.contains("inside wall `kiosk`"), "{message}");
}

#[test]
fn an_empty_human_path() {
    let (field, message) = error(&GOOD.replace("human_path: [[1, 0, 0], [9, 0, 1]]", "human_path: []"));
    assert_eq!(field, "human_path");
    assert!(message.contains("empty"), "{message}");
}

#[test]
fn a_polygon_that_crosses_itself() {
    let bow = "polygon: [[0, -3], [10, 3], [10, -3], [0, 3]]";
    let (field, message) = error(&GOOD.replace("polygon: [[0, -3], [10, -3], [10, 3], [0, 3]]", bow));
    assert_eq!(field, "world.regions[0].polygon");
    assert!(message.contains("crosses itself"), "{message}");
}

#[test]
fn an_unknown_region_name() {
    let (field, message) = error(&GOOD.replace("region: road,", "region: avenue,"));
    assert_eq!(field, "predicates[0].region");
    assert!(
        message.contains("`avenue`") && message.contains("known: `road`"),
        "{message}"
    );
}

#[test]
fn the_committed_schema_is_the_generated_one() {
    let committed = include_str!("../../../rules/scenarios/schema.json");
    assert_eq!(
        committed,
        sim::schema::scenario_schema(),
        "regenerate with `normc eval --print-schema`"
    );
}
