//! Loading layer programs: JSON, YAML, format and version first, then validation.

mod common;

use common::*;
use runtime::program::{Kind, Params, Side, Speed};
use runtime::{Program, ProgramError, Runtime, RuntimeError};

fn sample() -> Program {
    let params = Params::default();
    let car = rule("car", Kind::SolidObstacle, None, Some(Side::Left), Some(Speed::Slow));
    let curtain = rule("curtain", Kind::SoftObstacle, Some(true), None, None);
    let classes = vec![
        entry("car", Kind::SolidObstacle, &["car", "cars"]),
        entry("curtain", Kind::SoftObstacle, &[]),
    ];
    program(params, classes, vec![car, curtain])
}

#[test]
fn json_and_yaml_round_trip() {
    let p = sample();
    let json = p.to_json_pretty().unwrap();
    assert_eq!(Program::from_json(&json).unwrap(), p);
    assert_eq!(Program::from_str_auto(&format!("  \n{json}")).unwrap(), p);
    let yaml = p.to_yaml().unwrap();
    assert_eq!(Program::from_yaml(&yaml).unwrap(), p);
    assert_eq!(Program::from_str_auto(&yaml).unwrap(), p);
    assert_eq!(json, p.to_json_pretty().unwrap(), "serialisation is deterministic");
}

#[test]
fn another_version_is_reported_before_its_unknown_fields() {
    let mut value: serde_json::Value = serde_json::from_str(&sample().to_json_pretty().unwrap()).unwrap();
    value["version"] = 3.into();
    value["params"]["new_knob"] = 1.into();
    value["layers_v3"] = serde_json::json!({"anything": true});
    let err = Program::from_json(&value.to_string()).unwrap_err();
    assert_eq!(err, ProgramError::Version(3));
    assert!(err.to_string().contains("version 3 is not supported"), "{err}");
    let yaml = serde_yaml::to_string(&value).unwrap();
    assert_eq!(Program::from_yaml(&yaml).unwrap_err(), ProgramError::Version(3));
}

#[test]
fn a_version_1_program_says_to_recompile() {
    // The shape of version 1: derived costs and speeds beside the facts.
    let v1 = r#"{"format": "normnav-layer-program", "version": 1, "params": {}, "vocabulary": {},
                 "objects": [{"class": "car", "directional": {"side": "left", "c1": 0, "c2": 127.5, "c3": 255}}]}"#;
    let err = Program::from_json(v1).unwrap_err();
    assert_eq!(err, ProgramError::Version(1));
    let message = err.to_string();
    assert!(message.contains("version 1 is not supported"), "{message}");
    assert!(message.contains("recompile the rules with this normc"), "{message}");
}

#[test]
fn another_format_and_broken_text_are_reported() {
    let err = Program::from_json(r#"{"format": "something-else", "version": 1}"#).unwrap_err();
    assert!(matches!(err, ProgramError::Format(ref f) if f == "something-else"));
    assert!(matches!(Program::from_json("{not json"), Err(ProgramError::Syntax(_))));
    assert!(matches!(Program::from_yaml("- 1\n- 2\n"), Err(ProgramError::Syntax(_))));
    let missing = Program::from_json(r#"{"format": "normnav-layer-program"}"#).unwrap_err();
    assert!(missing.to_string().contains("version"), "{missing}");
    let mut value: serde_json::Value = serde_json::from_str(&sample().to_json_pretty().unwrap()).unwrap();
    value["params"]["new_knob"] = 1.into();
    let err = Program::from_json(&value.to_string()).unwrap_err();
    assert!(
        matches!(err, ProgramError::Syntax(ref m) if m.contains("new_knob")),
        "{err}"
    );
}

fn invalid(p: Program) -> String {
    match p.validate() {
        Err(ProgramError::Invalid(m)) => m,
        other => panic!("expected an invalid program, got {other:?}"),
    }
}

#[test]
fn validation_rejects_broken_invariants() {
    let mut p = sample();
    p.params.alpha = 0.0;
    assert!(invalid(p).contains("alpha"));
    let mut p = sample();
    p.params.robot_radius_m = 35.0;
    assert!(invalid(p).contains("`robot_radius` must be between 0 and 20 m"));
    let mut p = sample();
    p.params.c_min = 200.0;
    p.params.c_max = 100.0;
    assert!(invalid(p).contains("c_min"));
    let mut p = sample();
    p.params.c_max = 300.0;
    assert!(invalid(p).contains("c_max"));
    let mut p = sample();
    p.params.speed_slow_mps = -0.3;
    assert!(invalid(p).contains("`speed.slow` must be greater than 0"));
    let mut p = sample();
    p.params.speed_slow_mps = 1.0;
    assert!(invalid(p).contains("`speed.slow` must be at most `speed.normal`"));
    let mut p = sample();
    p.params.tau = f64::NAN;
    assert!(invalid(p).contains("tau"));
    let mut p = sample();
    p.objects[0].class = "truck".into();
    assert!(invalid(p).contains("not in the vocabulary"));
    let mut p = sample();
    p.vocabulary.classes[1].labels.push("Cars".into());
    assert!(invalid(p).contains("`cars`"));
    let mut p = sample();
    p.objects[0].kind = Kind::Agent;
    assert!(invalid(p).contains("kind"));
    let mut p = sample();
    p.version = 7;
    assert_eq!(p.validate(), Err(ProgramError::Version(7)));
}

#[test]
fn loading_runs_validation_and_the_runtime_refuses_invalid_programs() {
    let mut p = sample();
    p.params.z_min_m = 3.0;
    let json = p.to_json_pretty().unwrap();
    assert!(matches!(Program::from_json(&json), Err(ProgramError::Invalid(_))));
    assert!(matches!(Runtime::new(p, experiments()), Err(RuntimeError::Program(_))));
}
