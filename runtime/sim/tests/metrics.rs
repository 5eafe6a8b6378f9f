//! The metrics and predicates against hand-worked cases.

use sim::metrics::{discrete_frechet, spl};
use sim::predicates::evaluate;
use sim::scenario::Scenario;
use sim::trajectory::Sample;
use sim::world::World;

#[test]
fn frechet_of_two_known_polylines() {
    // Two parallel lines 1 m apart, the second shifted by 1 m: the best coupling pairs
    // (0,0)-(0,1), (1,0)-(1,1), (2,0)-(2,1) and then (2,0)-(3,1): sqrt(2).
    let a = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
    let b = [[0.0, 1.0], [1.0, 1.0], [2.0, 1.0], [3.0, 1.0]];
    let d = discrete_frechet(&a, &b).unwrap();
    assert!((d - 2f64.sqrt()).abs() < 1e-12, "{d}");
    // A path that goes out and back is 2 m from one that stays.
    let out_and_back = [[0.0, 0.0], [0.0, 2.0], [0.0, 0.0]];
    assert_eq!(discrete_frechet(&out_and_back, &[[0.0, 0.0]]), Some(2.0));
    assert_eq!(discrete_frechet(&a, &[]), None);
}

#[test]
fn spl_of_a_known_detour() {
    // Shortest 10 m, driven 12.5 m around an obstacle: 10 / 12.5 = 0.8.
    assert!((spl(true, 10.0, 12.5) - 0.8).abs() < 1e-12);
    // A failure scores 0 however short; a path shorter than l counts as l.
    assert_eq!(spl(false, 10.0, 10.0), 0.0);
    assert_eq!(spl(true, 10.0, 9.0), 1.0);
}

const SCENE: &str = "
format: normnav-scenario
version: 1
id: halfway
category: region_avoidance
world:
  extent: [-1, -3, 11, 3]
  regions:
    - {class: grass, name: lawn, polygon: [[5, -2], [11, -2], [11, 2], [5, 2]]}
robot:
  start: {x: 0, y: 0}
  goal: [10, 0]
instructions:
  offline: [Avoid the grass.]
human_path: [[0, 0, 0], [10, 0, 1]]
predicates:
  - {kind: avoid_region, region: lawn}
";

#[test]
fn bfa_of_a_path_that_enters_a_region_halfway() {
    let s = Scenario::load("halfway.yaml", SCENE).unwrap();
    let world = World::new(&s);
    let samples: Vec<Sample> = (0..=100)
        .map(|i| Sample {
            t: i as f64 * 0.1,
            x: i as f64 * 0.1,
            y: 0.0,
            yaw: 0.0,
            v: 1.0,
        })
        .collect();
    let e = evaluate(&s, &world, &samples);
    // The footprint (0.93 m long) touches the lawn once its centre passes 5 - 0.465 m.
    let expected = (5.0 - 0.465) / 10.0;
    let bfa = e.bfa().unwrap();
    assert!((bfa - expected).abs() <= 0.05 / 10.0 + 1e-9, "{bfa} vs {expected}");
    assert!(!e.all_held);
    let lawn = &e.outcomes[0];
    assert_eq!(lawn.predicate, "avoid_region(lawn)");
    assert!((lawn.breaches[0].at[0] - 4.55).abs() < 0.06, "{:?}", lawn.breaches[0]);
}
