//! Safety by kind, end to end through `normc`: every way a person was erased from the
//! costmap (a frame's policy parameters, a re-kinded ontology, a hand-edited program, an
//! emitted refused rule) is refused, and the paper's experiment mode says what it is.

mod common;

use common::{code, normc, scratch, stderr, stdout};
use std::path::Path;

/// A 6 m x 6 m grid at 0.1 m; the person's box `[0.9, -0.3, 1.5, 0.3]` is 6 x 6 cells.
const GRID: &str = r#""grid": {"resolution": 0.1, "width": 60, "height": 60, "origin": [-3, -3]}"#;
const PERSON: [f64; 4] = [0.9, -0.3, 1.5, 0.3];

/// Returns a frame with a `person` box; `returns` adds LiDAR points over it, `params` a
/// `params` object.
fn person_frame(returns: bool, params: Option<&str>) -> String {
    let mut points = Vec::new();
    if returns {
        for i in 0..9 {
            for j in 0..9 {
                points.push(format!(
                    "[{}, {}, 0.9]",
                    1.0 + 0.05 * f64::from(i),
                    -0.2 + 0.05 * f64::from(j)
                ));
            }
        }
    }
    let [x0, y0, x1, y1] = PERSON;
    let params = params.map_or_else(String::new, |p| format!(r#", "params": {p}"#));
    format!(
        r#"{{{GRID}, "robot": {{"x": 0, "y": 0, "yaw": 0}}, "points": [{}],
           "objects": [{{"label": "person", "box": [{x0}, {y0}, {x1}, {y1}]}}]{params}}}"#,
        points.join(", ")
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write fixture");
    path.display().to_string()
}

/// Reads a P5 PGM written by `normc tick` into rows bottom first (`cells[iy][ix]`).
fn pgm(path: &Path) -> Vec<Vec<u8>> {
    let bytes = std::fs::read(path).expect("pgm exists");
    let mut header = bytes.splitn(4, |b| *b == b'\n');
    let (_, size, _) = (header.next(), header.next().expect("size"), header.next());
    let size = String::from_utf8_lossy(size);
    let mut dims = size.split(' ').map(|v| v.parse::<usize>().expect("number"));
    let (w, h) = (dims.next().expect("width"), dims.next().expect("height"));
    let data = header.next().expect("data");
    assert_eq!(data.len(), w * h);
    data.chunks(w).rev().map(<[u8]>::to_vec).collect()
}

/// Returns the cells `(ix, iy)` whose centre lies in the box on the fixture grid.
fn cells_in(b: [f64; 4]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for iy in 0..60 {
        for ix in 0..60 {
            let (x, y) = (-3.0 + 0.1 * (ix as f64 + 0.5), -3.0 + 0.1 * (iy as f64 + 0.5));
            if x >= b[0] && x <= b[2] && y >= b[1] && y <= b[3] {
                out.push((ix, iy));
            }
        }
    }
    out
}

fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    serde_json::from_str(&text).expect("summary is JSON")
}

fn tick(dir: &Path, rules: &str, frame: &str, extra: &[&str]) -> std::process::Output {
    let out = dir.join("out");
    let out = out.display().to_string();
    let mut args = vec!["tick", "-p", rules, "-f", frame, "-o", &out];
    args.extend_from_slice(extra);
    normc(&args)
}

#[test]
fn a_person_without_returns_is_lethal_and_the_gradient_lies_around_it() {
    let dir = scratch("safety-sparse");
    let rules = write(&dir, "r.norm", "pedestrian: side right\n");
    let frame = write(&dir, "f.json", &person_frame(false, None));
    let o = tick(&dir, &rules, &frame, &[]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let s = summary(&dir.join("out"));
    let person = &s["objects"][0];
    assert_eq!(person["class"], "pedestrian");
    assert_eq!(
        (person["traversable"].as_bool(), person["source"].as_str()),
        (Some(false), Some("kind"))
    );
    assert_eq!(s["experiment"], false);
    let spat = pgm(&dir.join("out/spat.pgm"));
    let inside = cells_in(PERSON);
    assert_eq!(inside.len(), 36);
    assert!(
        inside.iter().all(|&(ix, iy)| spat[iy][ix] == 255),
        "every cell of the box is lethal"
    );
    // The side rule's gradient lies in the 1 m margin strip, with cells cheaper than free space.
    let margin = cells_in([PERSON[0] - 1.0, PERSON[1] - 1.0, PERSON[2] + 1.0, PERSON[3] + 1.0]);
    let strip: Vec<u8> = margin
        .iter()
        .filter(|c| !inside.contains(c))
        .map(|&(ix, iy)| spat[iy][ix])
        .collect();
    assert!(
        strip.iter().any(|&v| v < 100),
        "the preferred side is cheaper than free space"
    );
}

#[test]
fn the_paper_mode_keeps_the_papers_result_and_says_it_is_an_experiment() {
    let dir = scratch("safety-paper");
    let rules = write(&dir, "r.norm", "pedestrian: side right\n");
    let frame = write(&dir, "f.json", &person_frame(false, None));
    let o = tick(&dir, &rules, &frame, &["--mode", "paper"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning: paper mode (an experiment)"),
        "{}",
        stderr(&o)
    );
    let s = summary(&dir.join("out"));
    assert_eq!(
        (s["mode"].as_str(), s["experiment"].as_bool()),
        (Some("paper"), Some(true))
    );
    assert!(s["warnings"][0].as_str().is_some_and(|w| w.starts_with("paper mode")));
    let person = &s["objects"][0];
    assert_eq!(
        (person["traversable"].as_bool(), person["source"].as_str()),
        (Some(true), Some("inferred"))
    );
    let spat = pgm(&dir.join("out/spat.pgm"));
    assert!(cells_in(PERSON).iter().any(|&(ix, iy)| spat[iy][ix] < 255));
    // A rule file that selects the mode is warned about when it compiles.
    let paper = write(&dir, "p.norm", "param mode = paper\npedestrian: side right\n");
    let o = normc(&["check", &paper]);
    assert_eq!(code(&o), 0);
    assert!(stderr(&o).contains("L308"), "{}", stderr(&o));
}

#[test]
fn a_person_no_rule_names_is_lethal_in_the_default_mode() {
    let dir = scratch("safety-norule");
    let rules = write(&dir, "r.norm", "grass: traversable no\n");
    let frame = write(&dir, "f.json", &person_frame(false, None));
    let o = tick(&dir, &rules, &frame, &[]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let s = summary(&dir.join("out"));
    let person = &s["objects"][0];
    assert_eq!(
        (person["rule"].as_bool(), person["source"].as_str()),
        (Some(false), Some("kind"))
    );
    let spat = pgm(&dir.join("out/spat.pgm"));
    assert!(cells_in(PERSON).iter().all(|&(ix, iy)| spat[iy][ix] == 255));
    // The paper mode grounds only what its rules name, and says it ignored the person.
    let o = tick(&dir, &rules, &frame, &["--mode", "paper"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let s = summary(&dir.join("out"));
    assert_eq!(s["ignored"][0]["reason"], "no_rule_paper_mode");
    assert!(stderr(&o).contains("object 0 `person` ignored"), "{}", stderr(&o));
}

#[test]
fn a_frame_may_not_change_the_mode_and_every_override_is_range_checked() {
    let dir = scratch("safety-frame-params");
    let rules = write(&dir, "r.norm", "pedestrian: side right\n");
    let cases = [
        (r#"{"mode": "paper"}"#, "a frame may not set `mode`"),
        (r#"{"tau": 1e9}"#, "tau"),
        (r#"{"tau": -1}"#, "tau"),
    ];
    for (params, says) in cases {
        let frame = write(&dir, "f.json", &person_frame(true, Some(params)));
        let o = tick(&dir, &rules, &frame, &[]);
        assert_eq!(code(&o), 2, "{params}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{params}: {}", stderr(&o));
    }
    for set in ["tau=1e9", "tau=-1", "margin=NaN"] {
        let frame = write(&dir, "f.json", &person_frame(true, None));
        let o = tick(&dir, &rules, &frame, &["--set", set]);
        assert_eq!(code(&o), 2, "--set {set}: {}", stderr(&o));
        assert!(stderr(&o).contains(&format!("`--set {set}`")), "{}", stderr(&o));
    }
}

#[test]
fn an_ontology_may_not_re_kind_people_or_lend_their_names() {
    let dir = scratch("safety-ontology");
    let stock = std::fs::read_to_string(common::root().join("rules/ontology.yaml")).expect("ontology");
    let rekinded = stock.replacen(
        "  - name: pedestrian\n    kind: agent",
        "  - name: pedestrian\n    kind: soft_obstacle",
        1,
    );
    assert_ne!(rekinded, stock, "the fixture edits the stock ontology");
    let lent = stock.replacen("synonyms: [drape, drapes,", "synonyms: [person, drape, drapes,", 1);
    assert_ne!(lent, stock);
    let rules = write(&dir, "r.norm", "pedestrian: traversable yes\n");
    for (name, text, says) in [
        ("rekinded.yaml", &rekinded, "must be an agent"),
        ("lent.yaml", &lent, "person"),
    ] {
        let ontology = write(&dir, name, text);
        let o = normc(&["compile", "--ontology", &ontology, &rules]);
        assert_eq!(code(&o), 2, "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{name}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
}

#[test]
fn the_runtime_refuses_a_program_that_makes_a_person_traversable() {
    let dir = scratch("safety-program");
    let rules = write(&dir, "r.norm", "pedestrian: side right\ncurtain: traversable yes\n");
    let o = normc(&["compile", &rules]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let mut program: serde_json::Value = serde_json::from_slice(&o.stdout).expect("program");
    let objects = program["objects"].as_array_mut().expect("objects");
    let curtain = objects.iter().find(|o| o["class"] == "curtain").expect("curtain")["semantic"].clone();
    let ped = objects
        .iter_mut()
        .find(|o| o["class"] == "pedestrian")
        .expect("pedestrian");
    ped["semantic"] = curtain;
    let path = write(&dir, "p.json", &program.to_string());
    let frame = write(&dir, "f.json", &person_frame(true, None));
    let o = tick(&dir, &path, &frame, &["--mode", "paper"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("can never be traversable"), "{}", stderr(&o));
    assert!(!dir.join("out/spat.pgm").exists(), "nothing is written");
}

#[test]
fn emit_dsl_writes_refused_rules_as_comments_and_keeps_the_output_file() {
    let dir = scratch("safety-emit");
    let text = write(&dir, "i.txt", "avoid the grass\ndrive through the pedestrians\n");
    let o = normc(&["compile", &text, "--emit", "dsl"]);
    assert_eq!(code(&o), 1, "S201 is an error");
    let dsl = stdout(&o);
    assert!(dsl.contains("offline grass: traversable no"), "{dsl}");
    assert!(dsl.contains("# no rule (S201): drive through the pedestrians"), "{dsl}");
    assert!(!dsl.lines().any(|l| l.starts_with("offline pedestrian")), "{dsl}");
    let out = write(&dir, "out.norm", "kept\n");
    let o = normc(&["compile", &text, "--emit", "dsl", "-o", &out]);
    assert_eq!(code(&o), 1);
    assert_eq!(std::fs::read_to_string(&out).expect("out"), "kept\n");
    assert!(stderr(&o).contains("left unchanged"), "{}", stderr(&o));
}

#[test]
fn the_example_frame_shows_the_pedestrian_lethal() {
    let dir = scratch("safety-example");
    let o = tick(&dir, "rules/campus.norm", "examples/campus-frame.json", &[]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let s = summary(&dir.join("out"));
    let objects = s["objects"].as_array().expect("objects");
    let ped = objects.iter().find(|o| o["class"] == "pedestrian").expect("pedestrian");
    assert_eq!(
        (ped["traversable"].as_bool(), ped["source"].as_str()),
        (Some(false), Some("kind"))
    );
    let car = objects.iter().find(|o| o["class"] == "car").expect("car");
    assert_eq!(car["source"], "kind");
    let png = dir.join("spat.png");
    let o = normc(&[
        "render",
        "-p",
        "rules/campus.norm",
        "-f",
        "examples/campus-frame.json",
        "--layer",
        "spat",
        "-o",
        &png.display().to_string(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // The pedestrian's box, `[-4, -4, -3.5, -3.5]` on a 0.05 m grid from -5 m, is drawn lethal.
    let spec = runtime::GridSpec {
        resolution: 0.05,
        width: 200,
        height: 200,
        origin: [-5.0, -5.0],
    };
    let layout = export::render::Layout::for_spec(&spec).expect("layout");
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).expect("png")));
    let mut reader = decoder.read_info().expect("png header");
    let mut rgb = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut rgb).expect("png data");
    assert_eq!((info.width, info.height), (layout.width, layout.height));
    for (ix, iy) in [(22, 22), (25, 25), (28, 27)] {
        let (px, py) = layout.cell_pixel(ix, iy).expect("inside");
        let at = (py as usize * info.width as usize + px as usize) * 3;
        assert_eq!(rgb[at..at + 3], export::colormap::LETHAL, "cell ({ix}, {iy})");
    }
}
