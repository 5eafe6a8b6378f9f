//! `normc eval`: bad suites, the schema, and one small suite run end to end.

mod common;

use common::{code, normc, root, scratch, stderr, stdout};
use std::path::PathBuf;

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

/// Runs `normc eval` on the tiny scene with `methods`, recording to `mcap` (relative to
/// the output folder); returns the output, the output folder and the recording's path.
fn eval_recording(name: &str, methods: &str, mcap: &str) -> (std::process::Output, PathBuf, PathBuf) {
    let dir = scratch(name);
    std::fs::write(dir.join("tiny.yaml"), SCENE).unwrap();
    let out = scratch(&format!("{name}-out"));
    let mcap = out.join(mcap);
    let o = normc(&[
        "eval",
        dir.join("tiny.yaml").to_str().unwrap(),
        "--methods",
        methods,
        "--record",
        mcap.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    (o, out, mcap)
}

#[test]
fn record_refuses_a_selection_of_several_runs_before_running_anything() {
    let (o, out, mcap) = eval_recording("eval-record-many", "geometric,normnav", "run.mcap");
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("records one run, and this selection has 2 (1 scenario x 2 methods)"),
        "{err}"
    );
    assert!(err.contains("--methods"), "{err}");
    assert!(!mcap.exists() && !out.join("table.md").exists());
}

#[test]
fn record_writes_one_run_as_mcap_beside_the_usual_files() {
    let (o, out, mcap) = eval_recording("eval-record-one", "normnav", "rec/tiny.mcap");
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(out.join("results.json").exists());
    let bytes = std::fs::read(&mcap).unwrap();
    let magic = [0x89, b'M', b'C', b'A', b'P', b'0', b'\r', b'\n'];
    assert_eq!(bytes[..8], magic);
    assert_eq!(bytes[bytes.len() - 8..], magic);
    // The channel records sit uncompressed in the summary; the run's tick count is in the metadata.
    let text = String::from_utf8_lossy(&bytes);
    for topic in [
        "/costmap/spatial",
        "/costmap/kinematic",
        "/plan",
        "/robot/pose",
        "/speed",
    ] {
        assert!(text.contains(topic), "{topic}");
    }
    let results: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("results.json")).unwrap()).unwrap();
    let ticks = results["runs"][0]["ticks"].as_u64().unwrap();
    // The metadata record (never in a compressed chunk) maps `ticks` to the count:
    // the key and the value each a u32 length and the bytes.
    let digits = ticks.to_string();
    let mut entry = b"\x05\0\0\0ticks".to_vec();
    entry.extend_from_slice(&(digits.len() as u32).to_le_bytes());
    entry.extend_from_slice(digits.as_bytes());
    assert!(bytes.windows(entry.len()).any(|w| w == entry), "ticks {ticks}");
}

#[test]
fn the_figures_plot_the_numbers_of_the_table() {
    let dir = scratch("eval-figures");
    let scene = SCENE
        .replace("id: tiny", "id: tiny-slow")
        .replace("Avoid the grass.", "Move slowly on the grass.");
    std::fs::write(dir.join("tiny-slow.yaml"), scene).unwrap();
    let out = scratch("eval-figures-out");
    let o = normc(&[
        "eval",
        dir.to_str().unwrap(),
        "--methods",
        "normnav,normnav-alpha-2",
        "--no-pictures",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let figures = out.join("figures");
    for f in ["alpha_sweep.png", "speed/tiny-slow.png", "speed/tiny-slow.csv"] {
        assert!(figures.join(f).is_file(), "{f}");
    }
    // Every point of the sweep is a cell of summary.csv: same task, method, SR and BFA.
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let sweep = std::fs::read_to_string(figures.join("alpha_sweep.csv")).unwrap();
    let lines: Vec<&str> = sweep.lines().skip(1).collect();
    assert_eq!(lines.len(), 4, "{sweep}");
    for line in lines {
        let c: Vec<&str> = line.split(',').collect();
        let (task, alpha, method, runs, sr, bfa) = (c[0], c[1], c[2], c[3], c[4], c[5]);
        assert_eq!(alpha, if method == "normnav" { "3" } else { "2" });
        let row = summary
            .lines()
            .find(|l| l.starts_with(&format!("{task},{method},")))
            .unwrap_or_else(|| panic!("{task} {method} in {summary}"));
        let r: Vec<&str> = row.split(',').collect();
        assert_eq!((r[2], r[3], r[6]), (runs, sr, bfa), "{row} vs {line}");
    }
    // The speed plot holds results.json's speed series of the normnav run.
    let results: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("results.json")).unwrap()).unwrap();
    let run = results["runs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["method"] == "normnav")
        .unwrap();
    assert_eq!(run["speed_rules"], serde_json::json!(["grass: slow"]));
    let speed = std::fs::read_to_string(figures.join("speed/tiny-slow.csv")).unwrap();
    let plotted = speed.lines().filter(|l| l.starts_with("tiny-slow,normnav,")).count();
    assert_eq!(plotted, run["speed"].as_array().unwrap().len());
}
