//! `normc ground` end to end: a recorded synthetic drive (calibration, PCD clouds,
//! Grounded-SAM-2 results) through `ground` into frames that `tick` turns into costmaps.

use perception::synth::{demo_street, paper_calibration, record};
use runtime::frame::Pose;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn normc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_normc"))
        .args(args)
        .current_dir(root())
        .env("NO_COLOR", "1")
        .output()
        .expect("normc runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("normc-ground-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// Two frames of the demonstration street, the robot 0.3 m further on in the second.
fn drive(dir: &Path) {
    let calib = paper_calibration(320, 240, 87.0).unwrap();
    let (scene, pattern) = demo_street();
    let poses = [
        Pose::default(),
        Pose {
            x: 0.3,
            y: 0.0,
            yaw: 0.0,
        },
    ];
    record(&scene, &calib, &poses, &pattern, dir).unwrap();
}

fn frame(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn object<'a>(frame: &'a serde_json::Value, label: &str) -> Option<&'a serde_json::Value> {
    frame["objects"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["label"] == label)
}

fn text(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn a_frame_goes_through_ground_into_tick() {
    let dir = scratch("single");
    drive(&dir);
    let out = dir.join("frame.json");
    let o = normc(&[
        "ground",
        "--calib",
        text(&dir.join("calib.yaml")),
        "--cloud",
        text(&dir.join("frame_001.pcd")),
        "--masks",
        text(&dir.join("frame_001.json")),
        "--pose",
        "0.3,0,0",
        "--program",
        "rules/campus.norm",
        "--out",
        text(&out),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{stderr}");
    // No rule names the traffic cone, but the program knows every class's kind: a detected
    // solid obstacle is kept (and lethal), not dropped.
    assert!(
        stderr.contains("4 objects [car, pedestrian, traffic cone, road]"),
        "{stderr}"
    );
    assert!(!stderr.contains("dropped"), "{stderr}");
    let f = frame(&out);
    assert_eq!(f["robot"]["x"], 0.3);
    assert!(!f["points"].as_array().unwrap().is_empty());
    let car = object(&f, "car").expect("a car");
    let b: Vec<f64> = car["box"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    // The parked car stands at (7, -2), 4.2 m x 1.8 m, turned 0.1 rad.
    assert!(b[0] > 4.7 && b[1] > -3.2 && b[2] < 9.2 && b[3] < -0.8, "{b:?}");
    let maps = dir.join("maps");
    let o = normc(&["tick", "-p", "rules/campus.norm", "-f", text(&out), "-o", text(&maps)]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = std::fs::read_to_string(maps.join("summary.json")).unwrap();
    assert!(
        summary.contains("\"car\"") && summary.contains("\"pedestrian\""),
        "{summary}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sequence_tracks_objects_across_frames() {
    let dir = scratch("sequence");
    drive(&dir);
    let out = dir.join("out");
    let o = normc(&[
        "ground",
        "--calib",
        text(&dir.join("calib.yaml")),
        "--sequence",
        text(&dir),
        "-p",
        "rules/campus.norm",
        "--out",
        text(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let (first, second) = (frame(&out.join("frame_000.json")), frame(&out.join("frame_001.json")));
    assert_eq!(second["robot"]["x"], 0.3);
    // The second frame's car box is the union over both frames: it holds the first's.
    let boxes = |f: &serde_json::Value| -> Vec<f64> {
        let car = object(f, "car").expect("a car");
        car["box"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let (a, b) = (boxes(&first), boxes(&second));
    assert!(
        b[0] <= a[0] && b[1] <= a[1] && b[2] >= a[2] && b[3] >= a[3],
        "{a:?} {b:?}"
    );
    assert_eq!(
        first["objects"].as_array().unwrap().len(),
        second["objects"].as_array().unwrap().len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_prompt_comes_from_the_program() {
    let o = normc(&["ground", "--print-prompt", "-p", "rules/campus.norm"]);
    assert_eq!(o.status.code(), Some(0));
    let prompt = String::from_utf8_lossy(&o.stdout);
    assert!(
        prompt.starts_with("car. ") && prompt.contains(" person. ") && prompt.trim_end().ends_with('.'),
        "{prompt}"
    );
}

#[test]
fn bad_inputs_are_usage_errors_with_a_message() {
    let dir = scratch("bad");
    drive(&dir);
    let calib = dir.join("calib.yaml");
    let run = |cloud: &Path, masks: &Path, pose: &str| {
        let out = dir.join("out.json");
        let o = normc(&[
            "ground",
            "--calib",
            text(&calib),
            "--cloud",
            text(cloud),
            "--masks",
            text(masks),
            "--pose",
            pose,
            "--out",
            text(&out),
        ]);
        (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (cloud, masks) = (dir.join("frame_000.pcd"), dir.join("frame_000.json"));
    let (code, err) = run(&cloud, &masks, "1,2");
    assert_eq!(code, Some(2));
    assert!(err.contains("pose `1,2` is not `x,y,yaw`"), "{err}");
    let corrupt = dir.join("corrupt.pcd");
    std::fs::write(
        &corrupt,
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
    )
    .unwrap();
    let (code, err) = run(&corrupt, &masks, "0,0,0");
    assert_eq!(code, Some(2));
    assert!(err.contains("3 fields are named but SIZE gives 2 values"), "{err}");
    // Masks of a 640 x 480 image against a 320 x 240 calibration.
    let big = paper_calibration(640, 480, 87.0).unwrap();
    let (scene, _) = demo_street();
    let detections = scene.render_masks(&big, &Pose::default());
    let wrong = dir.join("wrong.json");
    std::fs::write(&wrong, perception::segment::write_gsam2(&detections, (640, 480))).unwrap();
    let (code, err) = run(&cloud, &wrong, "0,0,0");
    assert_eq!(code, Some(2));
    assert!(err.contains("pixels but the calibrated image is 320 x 240"), "{err}");
    let neither = dir.join("neither.json");
    std::fs::write(&neither, "{\"frames\": []}").unwrap();
    let (_, err) = run(&cloud, &neither, "0,0,0");
    assert!(err.contains("neither a Grounded-SAM-2 result"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
