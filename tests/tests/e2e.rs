//! End to end: rule files compile to programs the runtime loads and executes.

use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::{GridSpec, Program, Runtime, RuntimeConfig};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn context() -> Context {
    Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    }
}

/// Compiles a file given relative to the repository root, as a user would name it.
fn compile_file(relative: &str) -> compiler::model::Compilation {
    let text = std::fs::read_to_string(root().join(relative)).expect("readable");
    compiler::compile::compile(&Source::new(relative, text), &context())
}

fn rule_files() -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(root().join("rules"))
        .expect("rules/")
        .flatten()
        .filter_map(|e| e.file_name().to_str().map(str::to_string))
        .filter(|n| n.ends_with(".norm"))
        .map(|n| format!("rules/{n}"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_rule_file_compiles_without_errors_and_is_snapshotted() {
    let files = rule_files();
    assert!(files.len() >= 10, "one example per paper instruction");
    for file in files {
        let c = compile_file(&file);
        let errors: Vec<_> = c.diagnostics.iter().filter(|d| d.is_error()).collect();
        assert!(errors.is_empty(), "{file}: {errors:?}");
        let program = c.program.expect("a program");
        let name = file.trim_start_matches("rules/").trim_end_matches(".norm").to_string();
        insta::assert_yaml_snapshot!(format!("program_{name}"), program);
    }
}

#[test]
fn programs_round_trip_through_the_runtime_loader() {
    for file in rule_files() {
        let program = compile_file(&file).program.expect("a program");
        let json = program.to_json_pretty().expect("json");
        let loaded = Program::from_json(&json).expect("runtime loads json");
        assert_eq!(loaded, program, "{file}: json round trip");
        let yaml = program.to_yaml().expect("yaml");
        assert_eq!(
            Program::from_yaml(&yaml).expect("runtime loads yaml"),
            program,
            "{file}: yaml round trip"
        );
    }
}

/// The golden files guard the serialised format: a change here is a schema change.
#[test]
fn golden_programs_are_byte_identical() {
    let bless = std::env::var_os("NORMNAV_BLESS").is_some();
    for name in ["campus", "pass-car-on-left", "go-through-curtain"] {
        let program = compile_file(&format!("rules/{name}.norm")).program.expect("a program");
        let json = program.to_json_pretty().expect("json") + "\n";
        let golden = root().join("tests/golden").join(format!("{name}.json"));
        if bless {
            std::fs::write(&golden, &json).expect("write golden");
        }
        let expected = std::fs::read_to_string(&golden).expect("golden file (NORMNAV_BLESS=1 writes it)");
        assert_eq!(json, expected, "{name}: output differs from {}", golden.display());
        let reloaded = Program::from_json(&expected)
            .expect("golden loads")
            .to_json_pretty()
            .expect("json")
            + "\n";
        assert_eq!(reloaded, expected, "{name}: golden re-serialises identically");
    }
}

#[test]
fn a_program_of_another_version_is_refused_clearly() {
    let program = compile_file("rules/pass-car-on-left.norm").program.expect("a program");
    let json = program
        .to_json_pretty()
        .expect("json")
        .replacen("\"version\": 2", "\"version\": 3", 1);
    let err = Program::from_json(&json).expect_err("version 3 is refused");
    assert!(err.to_string().contains("version 3"), "{err}");
    // A version 1 program (derived costs beside the facts) says to recompile.
    let old = program
        .to_json_pretty()
        .expect("json")
        .replacen("\"version\": 2", "\"version\": 1", 1);
    let err = Program::from_json(&old).expect_err("version 1 is refused");
    assert!(err.to_string().contains("recompile the rules with this normc"), "{err}");
}

fn worked_check_frame() -> Frame {
    let spec = GridSpec {
        resolution: 0.05,
        width: 200,
        height: 200,
        origin: [-5.0, -5.0],
    };
    let mut points = Vec::new();
    for ix in 0..200 {
        for iy in 0..200 {
            let (x, y) = (-5.0 + (ix as f64 + 0.5) * 0.05, -5.0 + (iy as f64 + 0.5) * 0.05);
            if (1.0..=2.0).contains(&x) && (-0.5..=0.5).contains(&y) {
                points.push([x, y, 0.5]);
            }
        }
    }
    let car = FrameObject {
        label: "vehicle".into(),
        bbox: [1.0, -0.5, 2.0, 0.5],
        score: None,
    };
    Frame {
        grid: GridSource::Fixed(spec),
        robot: Pose::default(),
        points,
        objects: vec![car],
        ..Frame::default()
    }
}

/// The costmap conventions' worked check, from a hand-written rule file to the cells.
#[test]
fn worked_check_from_rule_text_to_cells() {
    for (mode, left_strip_floor) in [("default", 0u8), ("paper", 100u8)] {
        let text = format!("param margin = 0.3 m\nparam mode = {mode}\ncar: side left\n");
        let c = compiler::compile::compile(&Source::new("worked.norm", text), &context());
        let program = c.program.expect("compiles");
        let config = RuntimeConfig {
            allow_paper_mode: true,
            ..RuntimeConfig::default()
        };
        let mut rt = Runtime::new(program, config).expect("runtime");
        let layers = rt.tick(&worked_check_frame()).expect("tick");
        let iy_of = |y: f64| ((y + 5.0) / 0.05 - 0.5).round() as usize;
        let ix = 130; // x = 1.525, inside the box
        assert_eq!(layers.dir.get(ix, iy_of(0.775)), Some(0), "{mode}");
        assert_eq!(layers.dir.get(ix, iy_of(0.025)), Some(115), "{mode}");
        assert_eq!(layers.dir.get(ix, iy_of(-0.775)), Some(243), "{mode}");
        assert_eq!(layers.spat.get(ix, iy_of(0.025)), Some(255), "{mode}: inside the box");
        assert_eq!(
            layers.spat.get(ix, iy_of(0.775)),
            Some(left_strip_floor),
            "{mode}: preferred edge"
        );
        assert_eq!(layers.spat.get(ix, iy_of(-0.775)), Some(243), "{mode}: far edge");
        assert!(
            layers.objects.first().is_some_and(|o| !o.traversable),
            "inferred non-traversable"
        );
    }
}
