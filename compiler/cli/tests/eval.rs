//! `normc eval`: bad suites, the schema, and one small suite run end to end.

mod common;

use common::{code, normc, root, scratch, stderr, stdout};

const SCENE: &str = "format: normnav-scenario
version: 1
id: tiny
category: region_avoidance
world:
  extent: [-1, -3, 7, 3]
  regions:
    - {class: grass, name: lawn, polygon: [[2, 1], [4, 1], [4, 3], [2, 3]]}
robot:
  start: {x: 0, y: 0}
  goal: [5, 0]
instructions:
  offline: [Avoid the grass.]
human_path: [[0, 0, 0], [5, 0, 0.8]]
predicates:
  - {kind: avoid_region, region: lawn}
";

#[test]
fn every_bad_scenario_is_reported_with_its_file_and_field() {
    let dir = scratch("eval-bad");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("a.yaml"), SCENE.replace("goal: [5, 0]", "goal: [9, 0]")).unwrap();
    std::fs::write(
        dir.join("b.yaml"),
        SCENE.replace("kind: avoid_region", "kind: fly_over"),
    )
    .unwrap();
    let out = scratch("eval-bad-out");
    let o = normc(&["eval", dir.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("a.yaml: `robot.goal`"), "{err}");
    assert!(err.contains("b.yaml: `predicates[0].kind`"), "{err}");
    assert!(!out.join("table.md").exists());
}

#[test]
fn an_unknown_method_is_a_usage_error() {
    let o = normc(&["eval", "rules/scenarios", "--methods", "normnav,geometrc", "--out", "x"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("did you mean `geometric`"), "{}", stderr(&o));
}

#[test]
fn the_schema_printed_is_the_committed_one() {
    let o = normc(&["eval", "--print-schema"]);
    assert_eq!(code(&o), 0);
    let committed = std::fs::read_to_string(root().join("rules/scenarios/schema.json")).unwrap();
    assert_eq!(stdout(&o), committed);
}

#[test]
fn a_suite_run_writes_the_table_and_its_files_the_same_for_a_seed() {
    let dir = scratch("eval-tiny");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("tiny.yaml"), SCENE).unwrap();
    let run = |out: &str, jobs: &str| {
        let out = scratch(out);
        let o = normc(&[
            "eval",
            dir.to_str().unwrap(),
            "--methods",
            "geometric,normnav",
            "--jobs",
            jobs,
            "--seed",
            "3",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        assert!(
            stdout(&o).contains("| Region Avoidance | NORM-Nav | 1 |"),
            "{}",
            stdout(&o)
        );
        assert!(
            stderr(&o).contains("[2/2]"),
            "plain progress lines off a terminal: {}",
            stderr(&o)
        );
        for f in [
            "table.md",
            "summary.csv",
            "runs.csv",
            "results.json",
            "pictures/tiny/normnav.png",
        ] {
            assert!(out.join(f).exists(), "{f}");
        }
        std::fs::read_to_string(out.join("results.json")).unwrap()
    };
    assert_eq!(run("eval-tiny-a", "1"), run("eval-tiny-b", "2"));
}
