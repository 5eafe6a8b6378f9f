//! A hand-built tick for the export tests: a 40 x 30 grid at 0.1 m with a car (lethal,
//! keep left around it), a slow grass region, a fast lane and one LiDAR point in cell (0, 0).

#![allow(dead_code)]

use runtime::frame::{Frame, GridSource, Pose};
use runtime::output::{IgnoredObject, IgnoredReason, Layers, ObjectReport, TickStats, TraversabilitySource};
use runtime::program::{
    DirectionalOp, Kind, ObjectRule, Origin, Params, Program, RobotRule, Scope, SemanticOp, Side, Speed, VelocityOp,
    Vocabulary, VocabularyEntry, PROGRAM_FORMAT, PROGRAM_VERSION,
};
use runtime::{Grid, GridSpec};
use std::path::PathBuf;

pub const CAR: [f64; 4] = [0.5, -0.5, 1.5, 0.5];
pub const CAR_DIR: [f64; 4] = [0.2, -0.8, 1.8, 0.8];
pub const GRASS: [f64; 4] = [-1.5, -1.0, -0.5, 1.0];
pub const LANE: [f64; 4] = [-2.0, 1.1, 0.0, 1.5];

pub fn spec() -> GridSpec {
    GridSpec {
        resolution: 0.1,
        width: 40,
        height: 30,
        origin: [-2.0, -1.5],
    }
}

fn inside(b: [f64; 4], x: f64, y: f64) -> bool {
    x >= b[0] && x <= b[2] && y >= b[1] && y <= b[3]
}

/// Returns the layers of the fixture tick.
pub fn layers() -> Layers {
    let s = spec();
    let mut l = Layers {
        geo: Grid::filled(s, 100),
        sem: Grid::filled(s, 0),
        fused: Grid::filled(s, 100),
        dir: Grid::filled(s, 0),
        dir_mask: Grid::filled(s, false),
        vel: Grid::filled(s, 0),
        vel_mask: Grid::filled(s, false),
        spat: Grid::filled(s, 100),
        kin: Grid::filled(s, 0),
        blocked: Some(Grid::filled(s, false)),
        objects: objects(),
        ignored: vec![IgnoredObject {
            index: 2,
            label: "unicorn".into(),
            reason: IgnoredReason::UnknownLabel,
        }],
        stats: TickStats {
            points_total: 110,
            points_non_finite: 3,
            points_off_grid: 2,
            points_out_of_height: 5,
            points_obstacle: 100,
            objects_total: 3,
            objects_unknown_label: 1,
            objects_empty_box: 0,
            objects_without_rule: 0,
        },
    };
    for iy in 0..s.height {
        for ix in 0..s.width {
            let c = s.cell_center(ix, iy).unwrap();
            paint(&mut l, ix, iy, c.x, c.y);
        }
    }
    // One LiDAR point in cell (0, 0).
    for g in [&mut l.geo, &mut l.fused, &mut l.spat] {
        *g.get_mut(0, 0).unwrap() = 255;
    }
    *l.blocked.as_mut().unwrap().get_mut(0, 0).unwrap() = true;
    l
}

fn paint(l: &mut Layers, ix: usize, iy: usize, x: f64, y: f64) {
    let set = |g: &mut Grid<u8>, v: u8| *g.get_mut(ix, iy).unwrap() = v;
    if inside(CAR, x, y) {
        set(&mut l.geo, 255);
        set(&mut l.sem, 2);
        set(&mut l.fused, 255);
        set(&mut l.spat, 255);
    }
    if inside(CAR_DIR, x, y) {
        let t = ((0.8 - y) / 1.6).clamp(0.0, 1.0);
        let d = if t <= 0.5 {
            127.5 * (2.0 * t).powi(3)
        } else {
            127.5 + 127.5 * (2.0 * t - 1.0).powi(3)
        };
        set(&mut l.dir, d.floor() as u8);
        *l.dir_mask.get_mut(ix, iy).unwrap() = true;
        if !inside(CAR, x, y) {
            set(&mut l.spat, d.floor() as u8);
        }
    }
    let near_car = inside([CAR[0] - 0.3, CAR[1] - 0.3, CAR[2] + 0.3, CAR[3] + 0.3], x, y);
    *l.blocked.as_mut().unwrap().get_mut(ix, iy).unwrap() = near_car;
    for (b, v) in [(GRASS, 0u8), (LANE, 255u8)] {
        if inside(b, x, y) {
            set(&mut l.vel, v);
            set(&mut l.kin, v);
            *l.vel_mask.get_mut(ix, iy).unwrap() = true;
        }
    }
}

fn objects() -> Vec<ObjectReport> {
    vec![
        ObjectReport {
            index: 0,
            label: "car".into(),
            class: "car".into(),
            rule: true,
            bbox: CAR,
            cells: 100,
            mean_geo: Some(255.0),
            traversable: false,
            source: TraversabilitySource::Kind,
        },
        ObjectReport {
            index: 1,
            label: "lawn".into(),
            class: "grass".into(),
            rule: true,
            bbox: GRASS,
            cells: 200,
            mean_geo: Some(100.0),
            traversable: true,
            source: TraversabilitySource::Inferred,
        },
    ]
}

fn origin(line: u32, rule: &str) -> Origin {
    Origin {
        scope: Scope::Offline,
        file: "campus.norm".into(),
        line,
        rule: rule.into(),
        sentence: None,
        overrides: vec![],
    }
}

fn velocity(speed: Speed, line: u32, rule: &str) -> VelocityOp {
    VelocityOp {
        speed,
        origin: origin(line, rule),
    }
}

/// Returns the fixture program; `robot_speed` adds a robot-wide speed rule.
pub fn program(robot_speed: Option<Speed>) -> Program {
    let car = ObjectRule {
        class: "car".into(),
        kind: Kind::SolidObstacle,
        semantic: SemanticOp::Infer,
        directional: Some(DirectionalOp {
            side: Side::Left,
            origin: origin(2, "car: side left"),
        }),
        velocity: None,
    };
    let grass = ObjectRule {
        class: "grass".into(),
        kind: Kind::Region,
        semantic: SemanticOp::Infer,
        directional: None,
        velocity: Some(velocity(Speed::Slow, 3, "grass: speed slow")),
    };
    let entry = |name: &str, kind| VocabularyEntry {
        name: name.into(),
        kind,
        named: true,
        prompt: format!("{name}."),
        labels: vec![name.into()],
    };
    let robot = RobotRule {
        velocity: robot_speed.map(|s| velocity(s, 4, "robot: speed")),
    };
    Program {
        format: PROGRAM_FORMAT.into(),
        version: PROGRAM_VERSION,
        params: Params::default(),
        vocabulary: Vocabulary {
            prompt: "car. grass.".into(),
            classes: vec![entry("car", Kind::SolidObstacle), entry("grass", Kind::Region)],
        },
        objects: vec![car, grass],
        robot,
    }
}

/// Returns a frame with the fixture's fixed grid and the robot at `(x, y, yaw)`.
pub fn frame(x: f64, y: f64, yaw: f64) -> Frame {
    Frame {
        grid: GridSource::Fixed(spec()),
        robot: Pose { x, y, yaw },
        ..Frame::default()
    }
}

/// A fresh, empty directory for one test, removed when dropped (kept when
/// `NORMNAV_KEEP_TEST_OUTPUT` is set, to look at the files).
pub struct OutDir(PathBuf);

impl std::ops::Deref for OutDir {
    type Target = std::path::Path;

    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for OutDir {
    fn drop(&mut self) {
        if std::env::var_os("NORMNAV_KEEP_TEST_OUTPUT").is_none() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// Returns a fresh, empty directory for one test.
pub fn out_dir(name: &str) -> OutDir {
    let dir = std::env::temp_dir().join(format!("normnav-export-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    OutDir(dir)
}

/// Returns the pixels of a P5 file (after its `P5\nW H\n255\n` header), top row first.
pub fn pgm_pixels(bytes: &[u8], width: usize, height: usize) -> &[u8] {
    let header = format!("P5\n{width} {height}\n255\n");
    assert!(bytes.starts_with(header.as_bytes()), "bad PGM header");
    let pixels = &bytes[header.len()..];
    assert_eq!(pixels.len(), width * height);
    pixels
}

/// Returns the pixel of cell `(ix, iy)` in a top-row-first image.
pub fn pixel_of_cell(pixels: &[u8], width: usize, height: usize, ix: usize, iy: usize) -> u8 {
    pixels[(height - 1 - iy) * width + ix]
}
