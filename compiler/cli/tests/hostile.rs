//! Hostile and careless input through `normc`: no panic, no hang, no lost file, and a
//! clear message for each. Inputs are sized so the former code took minutes (or panicked)
//! and this code takes well under a second in a release build; no test asserts a time.

mod common;

use common::{code, normc, normc_stdin, scratch, stderr, stdout};
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write fixture");
    path.display().to_string()
}

fn no_panic(o: &std::process::Output) {
    assert_ne!(code(o), 101, "normc panicked: {}", stderr(o));
    assert!(!stderr(o).contains("panicked"), "{}", stderr(o));
}

#[test]
fn a_label_past_column_65535_renders_without_a_panic() {
    let dir = scratch("hostile-longline");
    let long = write(&dir, "long.norm", &format!("car: side{}fast\n", " ".repeat(60_000)));
    let fields = write(
        &dir,
        "fields.norm",
        &format!("car: {}\n", vec!["side lfet"; 6_000].join(", ")),
    );
    let nl = write(&dir, "long.txt", &format!("avoid the {}\n", "grassy ".repeat(20_000)));
    for (file, verb) in [(&long, "check"), (&fields, "check"), (&nl, "compile")] {
        let o = normc(&[verb, file]);
        no_panic(&o);
        assert_eq!(code(&o), 1, "{file}: {}", stderr(&o));
        // Lines too long to draw are reported in the plain format.
        assert!(
            stderr(&o).contains(":1:"),
            "{}",
            &stderr(&o)[..stderr(&o).len().min(400)]
        );
    }
}

#[test]
fn a_closed_pipe_ends_every_verb_quietly() {
    for args in [
        &[
            "bench",
            "tick",
            "--cells",
            "20",
            "--points",
            "10",
            "--objects",
            "2",
            "--iterations",
            "2",
        ][..],
        &["explain", "rules/campus.norm"],
        &["explain", "--list"],
        &["lint", "--list"],
        &["compile", "rules/campus.norm"],
        &["parse", "--emit", "tuples", "rules/paper-instructions.txt"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_normc"))
            .args(args)
            .current_dir(common::root())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("normc runs");
        drop(child.stdout.take()); // the reader goes away, as `| head -0` does
        let mut err = String::new();
        child
            .stderr
            .take()
            .expect("stderr")
            .read_to_string(&mut err)
            .expect("stderr");
        let status = child.wait().expect("normc ends");
        assert_ne!(status.code(), Some(101), "{args:?}: {err}");
        assert!(
            !err.contains("panicked") && !err.contains("Broken pipe"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn many_diagnostics_cost_linear_time_in_every_format() {
    let dir = scratch("hostile-many");
    let dup = write(&dir, "dup.norm", &"car: side left\n".repeat(20_000));
    for (format, each) in [("plain", "warning[L303]"), ("json", r#""code":"L303""#)] {
        let o = normc(&["check", "--error-format", format, &dup]);
        assert_eq!(code(&o), 0, "duplicates are warnings");
        assert_eq!(stderr(&o).matches(each).count(), 19_999);
    }
    let human = write(&dir, "dup-human.norm", &"car: side left\n".repeat(10_000));
    let o = normc(&["check", &human]);
    assert!(stderr(&o).contains("warning: 9999 warnings emitted"));
    let nl = write(&dir, "many.txt", &"avoid the grass\n".repeat(20_000));
    let o = normc(&["compile", "--error-format", "plain", &nl]);
    assert_eq!(code(&o), 0, "{}", &stderr(&o)[..300]);
    assert_eq!(stderr(&o).matches("warning[L303]").count(), 19_999);
}

#[test]
fn huge_lines_and_names_are_refused_without_lexing_them() {
    let dir = scratch("hostile-huge");
    let at = write(&dir, "at.norm", &"@".repeat(2_000_000));
    let ident = write(&dir, "ident.norm", &format!("c{}: side left\n", "a".repeat(2_000_000)));
    for file in [&at, &ident] {
        let o = normc(&["check", "--error-format", "plain", file]);
        assert_eq!(code(&o), 1);
        assert!(stderr(&o).contains("error[P019]: line too long"), "{}", stderr(&o));
    }
    // A long name within the line limit still gets its did-you-mean quickly.
    let name = write(&dir, "name.norm", &format!("c{}: side left\n", "a".repeat(60_000)));
    let o = normc(&["check", "--error-format", "plain", &name]);
    assert_eq!(code(&o), 0);
    assert!(stderr(&o).contains("L301"));
}

#[test]
fn inputs_have_documented_size_limits_and_a_flag_to_raise_them() {
    let o = normc(&["compile", "/dev/zero"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("is larger than 16777216 bytes, the limit for rule and instruction files"));
    assert!(stderr(&o).contains("--max-input"));
    let o = normc(&["--max-input", "1kB", "check", "rules/campus.norm"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let o = normc(&["--max-input", "2MiB", "check", "rules/campus.norm"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = normc(&["--max-input", "lots", "check", "rules/campus.norm"]);
    assert_eq!(code(&o), 2);
    let o = normc(&["bench", "tick", "--points", "1000000000"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("is not in 0..=10000000"), "{}", stderr(&o));
}

#[test]
fn deep_nesting_is_refused_before_parsing() {
    let dir = scratch("hostile-deep");
    let deep = format!("points: {}{}\n", "[".repeat(100_000), "]".repeat(100_000));
    let frame = write(&dir, "deep.yaml", &deep);
    let out = dir.join("out").display().to_string();
    let o = normc(&["tick", "-p", "rules/campus.norm", "-f", &frame, "-o", &out]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("nesting deeper than 64 levels"), "{}", stderr(&o));
    let program = write(
        &dir,
        "deep.json",
        &format!("{}{}", "[".repeat(100_000), "]".repeat(100_000)),
    );
    let o = normc(&["tick", "-p", &program, "-f", "examples/campus-frame.json", "-o", &out]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("nesting deeper"), "{}", stderr(&o));
    let ontology = write(&dir, "deep-ontology.yaml", &deep);
    let o = normc(&["--ontology", &ontology, "check", "rules/campus.norm"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("nesting deeper"), "{}", stderr(&o));
}

#[test]
fn frames_that_ask_too_much_are_refused_with_the_reason() {
    let dir = scratch("hostile-grid");
    let out = dir.join("out").display().to_string();
    let cases = [
        (
            r#"{"grid": {"resolution": 0.05, "width": 8192, "height": 8192, "origin": [0, 0]}}"#,
            "grid of 8192 x 8192 cells (67108864 cells) is larger than the limit of 4194304 cells",
        ),
        (
            r#"{"grid": {"rolling": {"resolution": 0.05, "size_x": 1e9, "size_y": 1e9}}}"#,
            "is 20000000000 x 20000000000 cells, more than the limit",
        ),
        (
            r#"{"grid": {"rolling": {}}, "robot": {"x": 1e17, "y": 0}}"#,
            "cell indices lose precision",
        ),
        (
            r#"{"grid": {"resolution": 0.1, "width": 10, "height": 10, "origin": [0, 0], "rolling": {}}}"#,
            "`grid` has both `rolling` and `resolution`",
        ),
        (
            r#"{"grid": {"resolution": 0.1, "width": 10}}"#,
            "`grid` lacks `height`, `origin`",
        ),
        (
            r#"{"points": [[1, 2, 3, 4]]}"#,
            "points[0]: a point is [x, y, z], found 4 numbers",
        ),
        (
            r#"{"points": [[0, 0, 0], [1, 2]]}"#,
            "points[1]: a point is [x, y, z], found 2 numbers",
        ),
    ];
    for (frame, says) in cases {
        let path = write(&dir, "f.json", frame);
        let o = normc(&["tick", "-p", "rules/campus.norm", "-f", &path, "-o", &out]);
        assert_eq!(code(&o), 2, "{frame}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{frame}: {}", stderr(&o));
    }
    let big = write(&dir, "big.json", cases[0].0);
    let o = normc(&["tick", "-p", "rules/campus.norm", "-f", &big, "-o", &out]);
    assert!(
        stderr(&o).contains("`--max-cells N` raises the limit"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_planning_space_of_a_grid_at_a_micrometre_is_computed_at_once() {
    let dir = scratch("hostile-inflate");
    let frame = r#"{"grid": {"resolution": 1e-06, "width": 200, "height": 200, "origin": [0, 0]},
        "points": [[0.0001, 0.0001, 0.5]]}"#;
    let path = write(&dir, "f.json", frame);
    let out = dir.join("out");
    let o = normc(&[
        "tick",
        "-p",
        "rules/campus.norm",
        "-f",
        &path,
        "-o",
        &out.display().to_string(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("json");
    assert_eq!(
        summary["layers"]["blocked"]["set"], 40_000,
        "the robot's radius covers the whole grid"
    );
}

#[test]
fn a_path_to_draw_is_bounded_and_far_segments_are_clipped() {
    let dir = scratch("hostile-path");
    let png = dir.join("p.png").display().to_string();
    let render = |path: &str| {
        normc(&[
            "render",
            "-p",
            "rules/campus.norm",
            "-f",
            "examples/campus-frame.json",
            "--path",
            path,
            "-o",
            &png,
        ])
    };
    let many: Vec<String> = (0..100_001).map(|i| format!("[{i}, 0]")).collect();
    let o = render(&write(&dir, "many.json", &format!("[{}]", many.join(","))));
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("a path of 100001 points is more than a picture shows"),
        "{}",
        stderr(&o)
    );
    let far: Vec<String> = (0..2_000)
        .map(|i| format!("[{}, {}]", 1e12 * f64::from(i % 2 * 2 - 1), i))
        .collect();
    let o = render(&write(&dir, "far.json", &format!("[{}]", far.join(","))));
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[test]
fn outputs_are_written_whole_and_never_over_an_input() {
    let dir = scratch("hostile-files");
    let rules = write(&dir, "x.norm", "car: side left\n");
    let o = normc(&["compile", &rules, "-o", &rules]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("is an input of this command"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&rules).expect("rules"), "car: side left\n");
    let frame = write(&dir, "f.json", "{}");
    let o = normc(&["render", "-p", &rules, "-f", &frame, "-o", &frame]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    // `fmt --write` replaces the file through a rename: the result is whole and nothing is left beside it.
    let messy = write(&dir, "m.norm", "car:side left\n");
    let o = normc(&["fmt", "--write", &messy]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&messy).expect("m"), "car: side left\n");
    // `tick --out` replaces the directory as a whole: files of an earlier tick do not linger.
    let out = dir.join("maps");
    std::fs::create_dir_all(&out).expect("out");
    std::fs::write(out.join("stale.pgm"), "old").expect("stale");
    let o = normc(&[
        "tick",
        "-p",
        &rules,
        "-f",
        "examples/campus-frame.json",
        "-o",
        &out.display().to_string(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(out.join("summary.json").is_file() && !out.join("stale.pgm").exists());
    let entries: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert!(
        entries.iter().all(|n| !n.to_string_lossy().starts_with('.')),
        "no staging or temporary left: {entries:?}"
    );
    // The mask servers' YAML names the final directory, not the staging one.
    let info = std::fs::read_to_string(out.join("keepout_filter_info.yaml")).expect("info");
    assert!(
        info.contains(&out.join("keepout_mask.yaml").display().to_string()),
        "{info}"
    );
    let file = write(&dir, "afile", "x");
    let o = normc(&["tick", "-p", &rules, "-f", "examples/campus-frame.json", "-o", &file]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("it exists and is not a directory"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn an_instruction_in_another_language_is_an_error_not_a_silent_drop() {
    let text = "langsam fahren bei Kindern\nmantente alejado de los peatones\nпроезжай медленно возле детей\n\
                子供の近くでは徐行\nslow down near the children\n";
    let o = normc_stdin(&["compile", "--input", "nl", "-"], Some(text));
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert_eq!(
        stderr(&o).matches("cannot read this instruction").count(),
        4,
        "{}",
        stderr(&o)
    );
    // English chit-chat stays a warning.
    let o = normc_stdin(
        &["compile", "--input", "nl", "-"],
        Some("hello\nslow down near the children\n"),
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("T403"));
    // Full-width Latin is read as ASCII.
    let o = normc_stdin(
        &["parse", "--emit", "tuples", "-"],
        Some("ｓｌｏｗ ｄｏｗｎ ｎｅａｒ ｔｈｅ ｃａｒ\n"),
    );
    assert!(
        stdout(&o).contains(r#""object":"car","side":null,"speed":"slow""#),
        "{}",
        stdout(&o)
    );
}

#[test]
fn a_negated_prohibition_permits() {
    for sentence in [
        "the curtain is not off limits",
        "the curtain is not forbidden",
        "the curtain is not a no-go area",
    ] {
        let o = normc_stdin(&["parse", "--emit", "tuples", "-"], Some(sentence));
        assert!(
            stdout(&o).contains(r#""traversable":"yes""#),
            "{sentence}: {}",
            stdout(&o)
        );
    }
    let o = normc_stdin(&["parse", "--emit", "tuples", "-"], Some("the curtain is off limits"));
    assert!(stdout(&o).contains(r#""traversable":"no""#), "{}", stdout(&o));
}

#[test]
fn careless_files_get_clear_messages() {
    let dir = scratch("hostile-careless");
    // Speeds out of order are the compiler's error, not only the runtime's.
    let speeds = write(
        &dir,
        "s.norm",
        "param speed.slow = 1.0 m/s\nparam speed.normal = 0.5 m/s\ncar: side left\n",
    );
    let o = normc(&["compile", &speeds]);
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("E114"));
    // Empty rule files and frames are warned about.
    let empty = write(&dir, "e.norm", "");
    let o = normc(&["check", &empty]);
    assert_eq!(code(&o), 0);
    assert!(stderr(&o).contains("L309"));
    let frame = write(&dir, "e.json", "");
    let out = dir.join("out").display().to_string();
    let o = normc(&["tick", "-p", "rules/go-through-curtain.norm", "-f", &frame, "-o", &out]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning: the frame has no points and no objects"),
        "{}",
        stderr(&o)
    );
    // Lone carriage returns end lines, with a warning.
    let cr = write(&dir, "cr.norm", "car: side left\rgrass: traversable no\r");
    let o = normc(&["check", "--error-format", "plain", &cr]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("warning[P018]"));
    // Invisible characters are named, look-alike letters too.
    let nul = write(&dir, "nul.norm", "\u{0}car: side left\n");
    let o = normc(&["check", "--error-format", "plain", &nul]);
    assert!(stderr(&o).contains("unexpected character `<U+0000>`"), "{}", stderr(&o));
    let cyrillic = write(&dir, "cyr.norm", "cаr: side left\n");
    let o = normc(&["check", "--error-format", "plain", &cyrillic]);
    assert!(
        stderr(&o).contains("contains the Cyrillic letter а (U+0430)"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("did you mean `car`?"), "{}", stderr(&o));
}

#[test]
fn terminal_escapes_in_a_rule_file_never_reach_the_terminal() {
    let dir = scratch("hostile-escapes");
    let rules = write(
        &dir,
        "esc.norm",
        "car: side left from \"\u{1b}[2J\u{1b}]0;owned\u{7}\"\ncar: side lfet\n",
    );
    for args in [
        vec!["explain", &rules],
        vec!["check", &rules],
        vec!["check", "--error-format", "plain", &rules],
    ] {
        let o = normc(&args);
        for bytes in [&o.stdout, &o.stderr] {
            assert!(!bytes.contains(&0x1b) && !bytes.contains(&0x07), "{args:?}");
        }
    }
    let clean = write(
        &dir,
        "clean.norm",
        "car: side left from \"\u{1b}[2J\u{1b}]0;owned\u{7}\"\n",
    );
    let o = normc(&["explain", &clean]);
    assert!(!o.stdout.contains(&0x1b) && !o.stdout.contains(&0x07));
    assert!(stdout(&o).contains("<U+001B>[2J"), "{}", stdout(&o));
}
