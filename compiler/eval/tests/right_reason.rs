//! Scenarios the geometric baseline fails and NORM-Nav passes, each for the right
//! reason: a beaded screen (a class the ontology lacks) in the only opening of a wall,
//! which LiDAR sees as an obstacle and only "Go through the beaded screen." lets the
//! robot through; and a road to keep right on, which the baseline crosses diagonally.

use eval::bench::{run_suite, RunResult, Settings, SuiteScenario};
use eval::methods;

fn suite(file: &str) -> Vec<SuiteScenario> {
    let path = format!("{}/../../rules/scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    eval::suite::load(&[(file.to_string(), text)]).unwrap()
}

fn run(file: &str) -> Vec<RunResult> {
    let names = ["geometric".to_string(), "normnav".to_string()];
    let methods = methods::select(Some(&names)).unwrap();
    let settings = Settings {
        seed: 1,
        jobs: 2,
        rig: Default::default(),
        llm_replay: None,
        pictures: None,
        record: None,
    };
    run_suite(&suite(file), &methods, &settings, &|_| {}).unwrap()
}

fn held(r: &RunResult, predicate: &str) -> bool {
    let o = r.score.evaluation.outcomes.iter().find(|o| o.predicate == predicate);
    o.unwrap_or_else(|| panic!("no {predicate} in {:?}", r.score.evaluation.outcomes))
        .held
}

#[test]
fn geometric_fails_and_normnav_goes_through_the_screen() {
    let runs = run("traversable_obstacle/beaded-screen-kitchen.yaml");
    let (geometric, normnav) = (&runs[0], &runs[1]);
    // The baseline never gets through: the screen is a wall to its LiDAR costmap.
    assert!(!geometric.score.success, "{:?}", geometric.end);
    assert!(!held(geometric, "through_object(beaded screen)"));
    assert!(!held(geometric, "reach_goal(0.5 m)"));
    // NORM-Nav grounds the new class by name, lifts the LiDAR obstacle and goes through.
    assert!(
        normnav.programs[0].1.contains("beaded screen: traversable yes"),
        "{:?}",
        normnav.programs
    );
    assert!(held(normnav, "through_object(beaded screen)"));
    assert!(held(normnav, "no_collision"));
    assert!(
        normnav.score.success,
        "{:?} {:?}",
        normnav.end, normnav.score.evaluation.outcomes
    );
    assert!(
        normnav.score.spl > 0.5 && normnav.score.bfa == Some(1.0),
        "{:?}",
        normnav.score
    );
}

#[test]
fn geometric_arrives_on_the_wrong_side_and_normnav_keeps_right() {
    let runs = run("region_following/keep-right-road.yaml");
    let (geometric, normnav) = (&runs[0], &runs[1]);
    // Both reach the door; only the baseline cuts across the left half of the road.
    assert!(held(geometric, "reach_goal(0.5 m)") && held(geometric, "no_collision"));
    assert!(!held(geometric, "side_of_region(main-road, right)"));
    assert!(
        !geometric.score.success && geometric.score.bfa.unwrap() < 0.6,
        "{:?}",
        geometric.score.bfa
    );
    assert!(
        normnav.programs[0].1.contains("road: side right"),
        "{:?}",
        normnav.programs
    );
    assert!(held(normnav, "side_of_region(main-road, right)"));
    assert!(
        normnav.score.success && normnav.score.bfa == Some(1.0),
        "{:?}",
        normnav.score.evaluation.outcomes
    );
}
