//! Loading layer programs: JSON, YAML, format and version first, then validation.

mod common;

use common::*;
use runtime::program::{Mode, ObjectKind, Params, Side, Speed};
use runtime::{Program, ProgramError, Runtime, RuntimeConfig, RuntimeError};

fn sample() -> Program {
    let params = Params::default();
    let car = rule(
        "car",
        ObjectKind::SolidObstacle,
        None,
        Some(Side::Left),
        Some(Speed::Slow),
        &params,
    );
    let curtain = rule("curtain", ObjectKind::SoftObstacle, Some(true), None, None, &params);
    let classes = vec![
        entry("car", ObjectKind::SolidObstacle, &["car", "cars"]),
        entry("curtain", ObjectKind::SoftObstacle, &[]),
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
    value["version"] = 2.into();
    value["params"]["new_knob"] = 1.into();
    value["layers_v2"] = serde_json::json!({"anything": true});
    let err = Program::from_json(&value.to_string()).unwrap_err();
    assert_eq!(err, ProgramError::Version(2));
    assert!(err.to_string().contains("version 2 is not supported"), "{err}");
    let yaml = serde_yaml::to_string(&value).unwrap();
    assert_eq!(Program::from_yaml(&yaml).unwrap_err(), ProgramError::Version(2));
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
    assert!(invalid(p).contains("`robot_radius` must be at most 20 m"));
    let mut p = sample();
    p.params.c_min = 200.0;
    p.params.c_max = 100.0;
    assert!(invalid(p).contains("c_min"));
    let mut p = sample();
    p.params.c_max = 300.0;
    assert!(invalid(p).contains("c_max"));
    let mut p = sample();
    p.params.speed_slow_mps = -0.3;
    assert!(invalid(p).contains("speeds"));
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
    p.objects[0].directional.as_mut().unwrap().mode = Mode::Paper;
    assert!(invalid(p).contains("mode"));
    let mut p = sample();
    p.objects[0].velocity.as_mut().unwrap().cost = 200;
    assert!(invalid(p).contains("velocity cost"));
    let mut p = sample();
    p.objects[0].kind = ObjectKind::Agent;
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
    assert!(matches!(
        Runtime::new(p, RuntimeConfig::default()),
        Err(RuntimeError::Program(_))
    ));
}
