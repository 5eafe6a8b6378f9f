//! The offline parser against the LLM back end, replayed: the `normnav-llm` ablation
//! reads a scenario's instructions from the LLM answers recorded in
//! `tests/fixtures/llm/suite/` (nothing is sent anywhere) and drives with them.

use eval::bench::{run_suite, RunResult, Settings, SuiteScenario};
use eval::methods;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn suite(file: &str) -> Vec<SuiteScenario> {
    let text = std::fs::read_to_string(root().join("rules/scenarios").join(file)).expect("the scenario");
    eval::suite::load(&[(file.to_string(), text)]).expect("it loads")
}

fn run(file: &str, replay: Option<PathBuf>) -> Vec<RunResult> {
    let names = ["normnav".to_string(), "normnav-llm".to_string()];
    let methods = methods::select(Some(&names)).expect("both methods exist");
    let settings = Settings {
        seed: 1,
        jobs: 2,
        rig: Default::default(),
        llm_replay: replay,
        pictures: None,
        record: None,
    };
    run_suite(&suite(file), &methods, &settings, &|_| {}).expect("the runs")
}

#[test]
fn the_llm_ablation_drives_with_the_recorded_answers() {
    let runs = run(
        "region_avoidance/roadworks-zone.yaml",
        Some(root().join("tests/fixtures/llm/suite")),
    );
    let (offline, llm) = (&runs[0], &runs[1]);
    assert_eq!(llm.method, "normnav-llm");
    // The recorded answer gives the same rule as the offline parser, so the same run.
    let rule = "construction zone: traversable no";
    assert!(offline.programs[0].1.contains(rule), "{:?}", offline.programs);
    assert!(llm.programs[0].1.contains(rule), "{:?}", llm.programs);
    assert!(
        !llm.diagnostics.iter().any(|d| d.starts_with("M514")),
        "{:?}",
        llm.diagnostics
    );
    assert!(llm.score.success, "{:?} {:?}", llm.end, llm.score.evaluation.outcomes);
}

#[test]
fn a_missing_recording_is_reported_and_the_run_has_no_rule_from_it() {
    let empty = std::env::temp_dir().join(format!("normnav-empty-replay-{}", std::process::id()));
    std::fs::create_dir_all(&empty).expect("a folder");
    let runs = run("region_avoidance/roadworks-zone.yaml", Some(empty.clone()));
    let llm = &runs[1];
    assert!(
        llm.diagnostics.iter().any(|d| d.starts_with("M514")),
        "{:?}",
        llm.diagnostics
    );
    assert!(
        !llm.programs[0].1.contains("construction zone: traversable"),
        "{:?}",
        llm.programs
    );
    let _ = std::fs::remove_dir_all(empty);
}
