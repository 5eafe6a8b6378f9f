//! End-to-end tests of the `normc` binary: exit codes, output formats and every verb.

mod common;

use common::{code, normc, normc_stdin, root, scratch, stderr, stdout};

#[test]
fn help_lists_every_verb_and_the_exit_codes() {
    let o = normc(&["--help"]);
    assert_eq!(code(&o), 0);
    insta::assert_snapshot!("help", stdout(&o));
    for verb in [
        "compile", "check", "lint", "explain", "fmt", "parse", "tick", "render", "bench", "eval",
    ] {
        let o = normc(&[verb, "--help"]);
        assert_eq!(code(&o), 0, "{verb} --help");
        assert!(stdout(&o).contains("Usage: normc"), "{verb} --help prints usage");
    }
    insta::assert_snapshot!("help_compile", stdout(&normc(&["compile", "--help"])));
}

#[test]
fn compile_campus_is_clean_and_deterministic() {
    let a = normc(&["compile", "rules/campus.norm"]);
    assert_eq!(code(&a), 0, "{}", stderr(&a));
    let b = normc(&["compile", "rules/campus.norm"]);
    assert_eq!(a.stdout, b.stdout, "byte-identical output for identical input");
    let program = runtime::Program::from_json(&stdout(&a)).expect("the runtime loads what normc emits");
    assert!(!program.objects.is_empty());
}

#[test]
fn compile_emits_yaml_and_writes_files() {
    let dir = scratch("emit");
    let out = dir.join("campus.yaml");
    let o = normc(&[
        "compile",
        "rules/campus.norm",
        "--emit",
        "yaml",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).is_empty(), "-o keeps standard output empty");
    let text = std::fs::read_to_string(&out).unwrap();
    runtime::Program::from_yaml(&text).expect("YAML program loads");
}

#[test]
fn errors_exit_one_in_every_format() {
    let file = "tests/fixtures/invalid/conflicts.norm";
    for format in ["human", "plain", "json"] {
        let o = normc(&["check", file, "--error-format", format]);
        assert_eq!(code(&o), 1, "{format}");
        assert!(stdout(&o).is_empty(), "diagnostics go to standard error");
    }
    let o = normc(&["check", file, "--error-format", "json"]);
    for line in stderr(&o).lines() {
        let v: serde_json::Value = serde_json::from_str(line).expect("one JSON object per line");
        for key in ["code", "severity", "message", "file", "line", "column", "span", "help"] {
            assert!(v.get(key).is_some(), "json diagnostic has `{key}`: {line}");
        }
    }
    insta::assert_snapshot!(
        "check_plain",
        stderr(&normc(&["check", file, "--error-format", "plain"]))
    );
}

#[test]
fn warnings_pass_unless_denied() {
    let text = "cra: side left\n";
    let o = normc_stdin(&["check", "--input", "dsl", "-"], Some(text));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("did you mean"), "{}", stderr(&o));
    let o = normc_stdin(&["check", "--input", "dsl", "--deny-warnings", "-"], Some(text));
    assert_eq!(code(&o), 1);
    let o = normc_stdin(&["check", "--input", "dsl", "--strict", "-"], Some(text));
    assert_eq!(code(&o), 1, "unknown objects are errors under --strict");
}

#[test]
fn lint_fails_on_warnings_and_lists_lints() {
    let o = normc_stdin(
        &["lint", "--input", "dsl", "-"],
        Some("car: side left\ncars: side left\n"),
    );
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("L303"), "{}", stderr(&o));
    let o = normc(&["lint", "--list"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("L301"));
    let o = normc_stdin(&["lint", "--input", "dsl", "-"], Some("car: side left\n"));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[test]
fn usage_and_io_problems_exit_two() {
    assert_eq!(code(&normc(&["check", "no/such/file.norm"])), 2);
    assert_eq!(code(&normc(&["frobnicate"])), 2);
    assert_eq!(code(&normc(&["compile"])), 2);
    let o = normc(&["explain", "E10"]);
    assert_eq!(code(&o), 2);
    let o = normc(&["explain", "E999"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("normc explain --list"), "{}", stderr(&o));
}

#[test]
fn explain_prints_code_pages_and_rule_files() {
    let o = normc(&["explain", "S201"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("S201"));
    let o = normc(&["explain", "--list"]);
    assert!(stdout(&o).contains("P001") && stdout(&o).contains("E102"));
    let o = normc(&["explain", "rules/pass-car-on-left.norm"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).contains("car"), "{}", stdout(&o));
}

#[test]
fn fmt_checks_writes_and_reads_stdin() {
    let messy = "car:side left,speed slow   #  comment\n\n\n\ngrass :traversable no\n";
    let o = normc_stdin(&["fmt", "-"], Some(messy));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let canonical = stdout(&o);
    insta::assert_snapshot!("fmt_stdin", canonical);
    let o = normc_stdin(&["fmt", "-"], Some(&canonical));
    assert_eq!(stdout(&o), canonical, "idempotent");
    let dir = scratch("fmt");
    let file = dir.join("messy.norm");
    std::fs::write(&file, messy).unwrap();
    let path = file.to_str().unwrap();
    assert_eq!(code(&normc(&["fmt", "--check", path])), 1);
    assert_eq!(code(&normc(&["fmt", "--write", path])), 0);
    assert_eq!(code(&normc(&["fmt", "--check", path])), 0);
    assert_eq!(std::fs::read_to_string(&file).unwrap(), canonical);
    let o = normc_stdin(&["fmt", "-"], Some("car: side\n"));
    assert_eq!(code(&o), 1, "a file with syntax errors is not formatted");
}

#[test]
fn instructions_compile_through_the_offline_parser() {
    let text = "[offline]\nKeep to the right side of the road.\nAvoid the grass.\n[online]\nPass the car on the left, slowly.\n";
    let o = normc_stdin(&["parse", "-", "--emit", "tuples"], Some(text));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    insta::assert_snapshot!("parse_tuples", stdout(&o));
    let o = normc_stdin(&["compile", "--input", "nl", "-", "--emit", "dsl"], Some(text));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let dsl = stdout(&o);
    let o = normc_stdin(&["compile", "--input", "nl", "-"], Some(text));
    let from_nl = stdout(&o);
    let o = normc_stdin(&["compile", "--input", "dsl", "-"], Some(&dsl));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let strip = |s: &str| {
        let p = runtime::Program::from_json(s).unwrap();
        (
            p.params,
            p.vocabulary,
            p.objects.len(),
            p.robot.velocity.map(|v| v.speed),
        )
    };
    assert_eq!(
        strip(&from_nl),
        strip(&stdout(&o)),
        "NL and its reviewed DSL give the same program"
    );
}

#[test]
fn unsafe_instructions_are_refused() {
    let o = normc_stdin(
        &["compile", "--input", "nl", "-"],
        Some("drive through the pedestrians\n"),
    );
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("S201"), "{}", stderr(&o));
    assert!(stdout(&o).is_empty(), "no program for an unsafe request");
}

#[test]
fn tick_writes_map_files_and_render_writes_a_png() {
    let dir = scratch("tick");
    let out = dir.join("maps");
    let o = normc(&[
        "tick",
        "--program",
        "rules/campus.norm",
        "--frame",
        "examples/campus-frame.json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    for file in [
        "geo.pgm",
        "spat.yaml",
        "kin.pgm",
        "spat_occupancy.yaml",
        "speed_filter_info.yaml",
        "summary.json",
    ] {
        assert!(out.join(file).is_file(), "{file} written");
    }
    let png = dir.join("spat.png");
    let o = normc(&[
        "render",
        "--program",
        "rules/campus.norm",
        "--frame",
        "examples/campus-frame.json",
        "--layer",
        "dir",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(bytes.get(1..4), Some(&b"PNG"[..]));
    let o = normc(&[
        "render",
        "-p",
        "rules/campus.norm",
        "-f",
        "examples/campus-frame.json",
        "-l",
        "spatt",
        "-o",
        "x.png",
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("a similar value exists: 'spat'"), "{}", stderr(&o));
}

#[test]
fn tick_reports_bad_frames_clearly() {
    let dir = scratch("badframe");
    let frame = dir.join("frame.json");
    std::fs::write(
        &frame,
        r#"{"objects": [{"label": "car", "box": [2.0, 0.0, 1.0, 1.0]}]}"#,
    )
    .unwrap();
    let o = normc(&[
        "tick",
        "--program",
        "rules/pass-car-on-left.norm",
        "--frame",
        frame.to_str().unwrap(),
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("car"), "the error names the object: {}", stderr(&o));
    std::fs::write(&frame, "{not json").unwrap();
    let o = normc(&[
        "tick",
        "-p",
        "rules/campus.norm",
        "-f",
        frame.to_str().unwrap(),
        "-o",
        "unused",
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("is not a frame"), "{}", stderr(&o));
}

#[test]
fn bench_tick_prints_percentiles() {
    let o = normc(&[
        "bench",
        "tick",
        "--cells",
        "40",
        "--points",
        "500",
        "--objects",
        "4",
        "--iterations",
        "20",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).contains("median"), "{}", stdout(&o));
}

#[test]
fn tick_parameters_can_be_overridden_per_run() {
    let dir = scratch("set");
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let mut args = vec![
            "tick",
            "-p",
            "rules/campus.norm",
            "-f",
            "examples/campus-frame.json",
            "-o",
        ];
        args.push(out.to_str().unwrap());
        args.extend_from_slice(extra);
        let o = normc(&args);
        (
            code(&o),
            std::fs::read(out.join("dir.pgm")).unwrap_or_default(),
            stderr(&o),
        )
    };
    let (c, default, _) = run("default", &[]);
    assert_eq!(c, 0);
    let (c, linear, _) = run("linear", &["--set", "alpha=1"]);
    assert_eq!(c, 0);
    assert_ne!(default, linear, "alpha = 1 changes the directional layer");
    let (c, same, _) = run("same", &["--set", "alpha=3"]);
    assert_eq!((c, same), (0, default), "the program's own alpha changes nothing");
    let (c, _, err) = run("bad", &["--set", "beta=1"]);
    assert_eq!(c, 2);
    assert!(err.contains("alpha, margin, tau"), "{err}");
}

#[test]
fn run_overrides_are_range_checked_like_the_rule_file() {
    let dir = scratch("set-range");
    let out = dir.join("o");
    let tick = |extra: &[&str]| {
        let mut args = vec![
            "tick",
            "-p",
            "rules/campus.norm",
            "-f",
            "examples/campus-frame.json",
            "-o",
        ];
        args.push(out.to_str().unwrap());
        args.extend_from_slice(extra);
        normc(&args)
    };
    for (set, expected) in [
        ("tau=1e9", "`tau` must be between 0 and 255"),
        ("tau=-1", "`tau` must be between 0 and 255"),
        ("alpha=0", "`alpha` must be greater than 0"),
        ("c_max=200", "`c_max` cannot be overridden by a run"),
        ("margin=1 m/s", "`margin` is a length, not a speed"),
    ] {
        let o = tick(&["--set", set]);
        assert_eq!(code(&o), 2, "--set {set}");
        assert!(stderr(&o).contains(expected), "--set {set}: {}", stderr(&o));
    }
    let o = tick(&["--set", "margin=50cm"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[test]
fn word_flags_forgive_case_and_dashes() {
    let dir = scratch("words");
    let png = dir.join("mask.png");
    let o = normc(&[
        "render",
        "-p",
        "rules/campus.norm",
        "-f",
        "examples/campus-frame.json",
        "-l",
        "DIR-MASK",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = normc(&["check", "--error-format", "PLAIN", "rules/campus.norm"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[test]
fn a_lexicon_file_extends_the_offline_parser() {
    let dir = scratch("lexicon");
    let embedded = std::fs::read_to_string(root().join("rules/lexicon.yaml")).unwrap();
    let grown = embedded.replacen("slow: [slow,", "slow: [slow, lollygag,", 1);
    let lexicon = dir.join("lexicon.yaml");
    std::fs::write(&lexicon, grown).unwrap();
    let sentence = "lollygag near the car\n";
    let o = normc_stdin(&["parse", "--input", "nl", "-"], Some(sentence));
    assert!(!stdout(&o).contains("\"speed\":\"slow\""), "{}", stdout(&o));
    let o = normc_stdin(
        &["parse", "--input", "nl", "--lexicon", lexicon.to_str().unwrap(), "-"],
        Some(sentence),
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).contains(r#""object":"car","side":null,"speed":"slow""#),
        "{}",
        stdout(&o)
    );
    std::fs::write(
        &lexicon,
        embedded.replacen("avoid: [avoid,", "avoid: [avoid, slowly,", 1),
    )
    .unwrap();
    let o = normc_stdin(
        &["parse", "--input", "nl", "--lexicon", lexicon.to_str().unwrap(), "-"],
        Some(sentence),
    );
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("`slowly` is listed twice"), "{}", stderr(&o));
}

#[test]
fn plan_and_drive_write_the_path_profile_pictures_can_log_and_speed_limits() {
    let dir = scratch("plan");
    let out = dir.join("drive");
    let o = normc(&[
        "drive",
        "--program",
        "rules/campus.norm",
        "--frame",
        "examples/campus-frame.json",
        "--goal",
        "4.5,-1.5",
        "--smooth",
        "--set",
        "neutral_cost=60",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    for file in [
        "path.json",
        "path.csv",
        "plan.png",
        "speed_profile.csv",
        "speed_profile.png",
        "summary.json",
        "scout.log",
        "speed_limits.jsonl",
        "trajectory.csv",
    ] {
        assert!(out.join(file).is_file(), "{file} written");
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["plan"]["neutral_cost"], 60.0);
    let path: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("path.json")).unwrap()).unwrap();
    assert_eq!(path["format"], "normnav-path");
    assert!(path["smoothed"].as_array().is_some_and(|s| s.len() >= 2));
    let log = std::fs::read_to_string(out.join("scout.log")).unwrap();
    let mut lines = log.lines();
    assert_eq!(lines.next(), Some("(0000000000.000000) can0 421#01"));
    assert!(lines.all(|l| l.contains(" can0 111#") && l.len() == "(0000000000.001000) can0 111#".len() + 16));
    for line in std::fs::read_to_string(out.join("speed_limits.jsonl")).unwrap().lines() {
        let m: serde_json::Value = serde_json::from_str(line).unwrap();
        assert!(m["percentage"].is_boolean() && m["speed_limit"].is_number(), "{line}");
    }
}

#[test]
fn plan_reports_bad_goals_and_starts_clearly() {
    let dir = scratch("plan-bad");
    let out = dir.join("out");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "plan",
            "--program",
            "rules/campus.norm",
            "--frame",
            "examples/campus-frame.json",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        normc(&args)
    };
    for (extra, message) in [
        (&["--goal", "50,0"][..], "outside the fixed map"),
        (&["--goal", "1,nan"][..], "must be finite"),
        (&["--goal", "1;2"][..], "expected `x,y`"),
        (
            &["--goal", "1,1", "--start", "-40,0"][..],
            "the start (-40, 0) lies outside the grid",
        ),
        (&["--goal", "2.5,0.7"][..], "is lethal or within the robot radius"),
        (
            &["--goal", "1,1", "--set", "neutral_cost=0"][..],
            "`neutral_cost` must be greater than 0",
        ),
    ] {
        let o = run(extra);
        assert_eq!(code(&o), 2, "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(message), "{extra:?}: {}", stderr(&o));
    }
}
