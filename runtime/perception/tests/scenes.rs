//! The pipeline on synthetic scenes with exact geometry: boxes on a flat ground, a
//! ray-cast LiDAR tilted 20 degrees towards the ground, masks rendered by the camera.

use perception::mask::Mask;
use perception::pipeline::{InstancePolicy, PerceptionError};
use perception::synth::{lidar_to_world, rig_calibration, Cuboid, ScanPattern, Scene};
use perception::track::TrackConfig;
use perception::{Calibration, Detection, Perception, PerceptionConfig};
use runtime::frame::Pose;
use runtime::{Program, Runtime, RuntimeConfig};
use std::path::Path;

const CELL: f64 = 0.05;

fn campus() -> Program {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden/campus.json");
    Program::from_str_auto(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A camera 1 m up, pitched 25 degrees down, so box tops span several pixels.
fn calib() -> Calibration {
    rig_calibration(320, 240, 60.0, 1.0, 25.0).unwrap()
}

/// Fine rays over the LiDAR's lower view: enough to resolve a box's edges to a cell.
fn fine_scan() -> ScanPattern {
    ScanPattern {
        elevation: (0.0, 19.0, 0.05),
        azimuth: (-35.0, 35.0, 0.1),
        max_range: 30.0,
    }
}

fn within_a_cell(got: [f64; 4], want: [f64; 4]) -> bool {
    got.iter().zip(&want).all(|(g, w)| (g - w).abs() <= CELL)
}

fn frame_of(scene: &Scene, calib: &Calibration, pose: Pose) -> (Vec<[f64; 3]>, Vec<Detection>) {
    (
        scene.lidar_scan(calib, &pose, &fine_scan()),
        scene.render_masks(calib, &pose),
    )
}

#[test]
fn a_cube_seen_by_camera_and_lidar_gives_back_its_footprint_within_a_cell() {
    let calib = calib();
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 3.0, 0.0, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let (cloud, masks) = frame_of(&scene, &calib, Pose::default());
    assert_eq!(masks.len(), 1);
    let mut p = Perception::new(calib, Some(&campus()), PerceptionConfig::default()).unwrap();
    let frame = p.process(&cloud, &masks, Pose::default()).unwrap();
    assert_eq!(frame.objects.len(), 1, "{:?}", p.stats());
    let car = &frame.objects[0];
    assert_eq!(car.label, "car");
    assert!(within_a_cell(car.bbox, [2.5, -0.5, 3.5, 0.5]), "{:?}", car.bbox);
    // Every obstacle point is a box point: the flat ground is fitted and removed.
    let ground = p.stats().ground.unwrap();
    // The box's lowest centimetres support the plane too: a few millimetres of bias at most.
    assert!(
        ground.fitted && ground.normal.z > 1.0 - 1e-6 && ground.offset.abs() < 5e-3,
        "{ground:?}"
    );
    assert!(!frame.points.is_empty());
    for q in &frame.points {
        assert!(
            (2.5 - 1e-6..=3.5 + 1e-6).contains(&q[0]) && q[2] > 0.05 && q[2] <= 0.3 + 5e-3,
            "{q:?}"
        );
    }
}

#[test]
fn the_same_cube_at_a_turned_pose_lands_at_the_same_place() {
    let calib = calib();
    // The robot at (1, 2) heading 30 degrees; the cube 3 m ahead of it in the costmap frame.
    let pose = Pose {
        x: 1.0,
        y: 2.0,
        yaw: 30f64.to_radians(),
    };
    let (c, s) = (pose.yaw.cos(), pose.yaw.sin());
    let (x, y) = (pose.x + 3.0 * c, pose.y + 3.0 * s);
    let mut cube = Cuboid::on_ground("car", x, y, [1.0, 1.0, 0.3]);
    cube.yaw = pose.yaw;
    let scene = Scene {
        cuboids: vec![cube],
        ground_label: None,
    };
    let (cloud, masks) = frame_of(&scene, &calib, pose);
    let mut p = Perception::new(calib, Some(&campus()), PerceptionConfig::default()).unwrap();
    let frame = p.process(&cloud, &masks, pose).unwrap();
    // The turned square's axis-aligned footprint.
    let half = 0.5 * (c + s);
    assert_eq!(frame.objects.len(), 1);
    assert!(
        within_a_cell(frame.objects[0].bbox, [x - half, y - half, x + half, y + half]),
        "{:?}",
        frame.objects[0].bbox
    );
    assert_eq!(frame.robot, pose);
}

fn union_mask(a: &Mask, b: &Mask) -> Mask {
    let mut m = a.clone();
    for col in 0..a.width() {
        for row in 0..a.height() {
            if b.get(col, row) {
                m.set(col, row);
            }
        }
    }
    m
}

#[test]
fn two_cars_in_one_mask_become_two_objects() {
    let calib = calib();
    let scene = Scene {
        cuboids: vec![
            Cuboid::on_ground("car", 3.0, -0.7, [1.0, 0.8, 0.3]),
            Cuboid::on_ground("car", 3.0, 0.7, [1.0, 0.8, 0.3]),
        ],
        ground_label: None,
    };
    let (cloud, masks) = frame_of(&scene, &calib, Pose::default());
    let one = Detection {
        mask: union_mask(&masks[0].mask, &masks[1].mask),
        ..masks[0].clone()
    };
    let mut p = Perception::new(calib.clone(), Some(&campus()), PerceptionConfig::default()).unwrap();
    let mut boxes: Vec<[f64; 4]> = p
        .process(&cloud, std::slice::from_ref(&one), Pose::default())
        .unwrap()
        .objects
        .iter()
        .map(|o| o.bbox)
        .collect();
    boxes.sort_by(|a, b| a[1].total_cmp(&b[1]));
    assert_eq!(boxes.len(), 2, "{boxes:?}");
    assert!(within_a_cell(boxes[0], [2.5, -1.1, 3.5, -0.3]), "{boxes:?}");
    assert!(within_a_cell(boxes[1], [2.5, 0.3, 3.5, 1.1]), "{boxes:?}");
    // With `instances: largest`, one mask gives one object.
    let config = PerceptionConfig {
        instances: InstancePolicy::Largest,
        ..PerceptionConfig::default()
    };
    let mut p = Perception::new(calib, Some(&campus()), config).unwrap();
    assert_eq!(p.process(&cloud, &[one], Pose::default()).unwrap().objects.len(), 1);
}

fn inside(got: [f64; 4], footprint: [f64; 4]) -> bool {
    let e = 1e-6;
    got[0] >= footprint[0] - e && got[1] >= footprint[1] - e && got[2] <= footprint[2] + e && got[3] <= footprint[3] + e
}

#[test]
fn frames_aggregate_with_their_poses_and_a_parked_car_keeps_its_identity() {
    let calib = calib();
    let footprint = [3.5, 0.0, 4.5, 1.0];
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 4.0, 0.5, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let config = PerceptionConfig {
        track: TrackConfig {
            window: 3,
            expire_after: 2,
            iou_threshold: 0.1,
            ..TrackConfig::default()
        },
        ..PerceptionConfig::default()
    };
    let mut p = Perception::new(calib.clone(), Some(&campus()), config).unwrap();
    let (mut ids, mut last) = (Vec::new(), None);
    for k in 0..4u32 {
        // The robot drives towards the car and turns a little each frame.
        let k = f64::from(k);
        let pose = Pose {
            x: 0.4 * k,
            y: 0.1 * k,
            yaw: 0.05 * k,
        };
        let (cloud, masks) = frame_of(&scene, &calib, pose);
        let frame = p.process(&cloud, &masks, pose).unwrap();
        assert_eq!(frame.objects.len(), 1, "frame {k}");
        let bbox = frame.objects[0].bbox;
        // Every frame's points land on the car, so the union stays inside its footprint.
        assert!(inside(bbox, footprint), "frame {k}: {bbox:?}");
        let (_, track) = p.tracks().next().unwrap();
        ids.push(track.id);
        assert_eq!(track.frames(), (k as usize + 1).min(3));
        last = Some(bbox);
    }
    assert_eq!(ids, [1, 1, 1, 1]);
    assert!(within_a_cell(last.unwrap(), footprint), "{last:?}");
    // Out of sight: kept for `expire_after` ticks, then gone.
    let pose = Pose::default();
    assert_eq!(p.process(&[], &[], pose).unwrap().objects.len(), 1);
    assert!(p.process(&[], &[], pose).unwrap().objects.is_empty());
    assert_eq!(p.stats().tracks.expired, 1);
}

#[test]
fn each_frame_is_placed_with_its_own_pose() {
    // Without the pose, the second frame's points would land 1 m further on.
    let calib = calib();
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 4.0, 0.0, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let mut p = Perception::new(calib.clone(), Some(&campus()), PerceptionConfig::default()).unwrap();
    for x in [0.0, 1.0] {
        let pose = Pose { x, y: 0.0, yaw: 0.0 };
        let (cloud, masks) = frame_of(&scene, &calib, pose);
        let frame = p.process(&cloud, &masks, pose).unwrap();
        assert!(
            within_a_cell(frame.objects[0].bbox, [3.5, -0.5, 4.5, 0.5]),
            "x {x}: {:?}",
            frame.objects[0].bbox
        );
        // The obstacle points are the LiDAR points in the costmap frame, in order, with
        // their heights above the fitted ground (a few millimetres from the true z = 0 at most).
        let world = lidar_to_world(&calib, &pose, &cloud);
        let mut rest = world.iter();
        for q in &frame.points {
            let found = rest.find(|w| (w[0] - q[0]).abs() < 1e-9 && (w[1] - q[1]).abs() < 1e-9);
            assert!(found.is_some_and(|w| (w[2] - q[2]).abs() < 5e-3), "{q:?}");
        }
        let band = |lo: f64, hi: f64| world.iter().filter(|w| lo < w[2] && w[2] < hi).count();
        assert!((band(0.055, 1.195)..=band(0.045, 1.205)).contains(&frame.points.len()));
    }
}

#[test]
fn a_region_keeps_its_ground_points_and_unknown_classes_are_dropped() {
    let calib = calib();
    let scene = Scene {
        cuboids: vec![
            Cuboid::on_ground("car", 3.0, 0.0, [1.0, 1.0, 0.3]),
            Cuboid::on_ground("banana", 3.0, 2.0, [1.0, 1.0, 0.3]),
        ],
        ground_label: Some("lawn".into()),
    };
    let (cloud, masks) = frame_of(&scene, &calib, Pose::default());
    assert_eq!(masks.len(), 3);
    let mut p = Perception::new(calib, Some(&campus()), PerceptionConfig::default()).unwrap();
    let frame = p.process(&cloud, &masks, Pose::default()).unwrap();
    let labels: Vec<&str> = frame.objects.iter().map(|o| o.label.as_str()).collect();
    // `lawn` is a label of grass; `banana` is not in the program. The far ground is sparse,
    // so DBSCAN may cut the lawn into several pieces.
    assert_eq!(labels[0], "car");
    assert!(
        labels.len() > 1 && labels[1..].iter().all(|&l| l == "grass"),
        "{labels:?}"
    );
    assert_eq!(p.stats().unknown_class, 1);
    let grass = frame.objects[1].bbox;
    // The lawn's points are ground points: a region keeps them.
    assert!(grass[2] - grass[0] > 1.0, "{grass:?}");
}

#[test]
fn the_prompt_names_every_class_and_phrases_come_back() {
    let mut program = campus();
    program.vocabulary.classes.push(runtime::program::VocabularyEntry {
        name: "hay bale".into(),
        kind: runtime::program::Kind::SolidObstacle,
        prompt: "hay bale.".into(),
        labels: vec!["hay bale".into()],
        named: true,
    });
    program.vocabulary.prompt.push_str(" hay bale.");
    let calib = calib();
    let mut p = Perception::new(calib.clone(), Some(&program), PerceptionConfig::default()).unwrap();
    assert!(
        p.prompt().ends_with("strip curtain. tall grass. hay bale."),
        "{}",
        p.prompt()
    );
    let scene = Scene {
        cuboids: vec![
            Cuboid::on_ground("hay bale.", 3.0, -1.0, [0.8, 0.8, 0.3]),
            Cuboid::on_ground("person", 3.0, 1.0, [0.8, 0.8, 0.3]),
        ],
        ground_label: None,
    };
    let (cloud, masks) = frame_of(&scene, &calib, Pose::default());
    let frame = p.process(&cloud, &masks, Pose::default()).unwrap();
    let labels: Vec<&str> = frame.objects.iter().map(|o| o.label.as_str()).collect();
    assert_eq!(
        labels,
        ["hay bale", "pedestrian"],
        "an open-vocabulary class and a prompt phrase"
    );
}

#[test]
fn a_frame_from_perception_ticks_the_runtime() {
    let calib = calib();
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 3.0, 0.0, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let (cloud, masks) = frame_of(&scene, &calib, Pose::default());
    let program = campus();
    let mut p = Perception::new(calib, Some(&program), PerceptionConfig::default()).unwrap();
    let frame = p.process(&cloud, &masks, Pose::default()).unwrap();
    let text = serde_json::to_string(&frame).unwrap();
    let read: runtime::Frame = serde_json::from_str(&text).unwrap();
    let mut rt = Runtime::new(program, RuntimeConfig::default()).unwrap();
    let layers = rt.tick(&read).unwrap();
    assert_eq!(layers.stats.objects_unknown_label, 0);
    assert_eq!(
        layers.geo.at_point(nalgebra::Point2::new(3.0, 0.0)),
        Some(255),
        "the cube's top is an obstacle"
    );
    assert_eq!(
        layers.sem.at_point(nalgebra::Point2::new(3.0, 0.0)),
        Some(2),
        "a car is not traversable"
    );
}

#[test]
fn bad_frames_are_refused_before_anything_changes() {
    let calib = calib();
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 3.0, 0.0, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let (cloud, masks) = frame_of(&scene, &calib, Pose::default());
    let mut p = Perception::new(calib, Some(&campus()), PerceptionConfig::default()).unwrap();
    p.process(&cloud, &masks, Pose::default()).unwrap();
    let wrong = Detection {
        mask: Mask::new(640, 480).unwrap(),
        ..masks[0].clone()
    };
    let e = p.process(&cloud, &[wrong], Pose::default()).unwrap_err();
    assert!(matches!(
        e,
        PerceptionError::MaskSize {
            index: 0,
            mask: (640, 480),
            image: (320, 240),
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        "detection 0 (`car`): mask is 640 x 480 pixels but the calibrated image is 320 x 240"
    );
    let nan_pose = Pose {
        x: f64::NAN,
        y: 0.0,
        yaw: 0.0,
    };
    assert!(matches!(
        p.process(&cloud, &masks, nan_pose),
        Err(PerceptionError::Pose(_))
    ));
    assert_eq!(
        p.tracks().next().unwrap().1.frames(),
        1,
        "the refused frames changed nothing"
    );
}

#[test]
fn odd_inputs_are_counted_not_fatal() {
    let calib = calib();
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 3.0, 0.0, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let (mut cloud, masks) = frame_of(&scene, &calib, Pose::default());
    let mut p = Perception::new(calib.clone(), Some(&campus()), PerceptionConfig::default()).unwrap();
    // NaN points are dropped and counted.
    cloud.push([f64::NAN, 0.0, 0.0]);
    cloud.push([1.0, f64::INFINITY, 0.0]);
    let frame = p.process(&cloud, &masks, Pose::default()).unwrap();
    assert_eq!(p.stats().non_finite, 2);
    assert_eq!(frame.objects.len(), 1);
    // Points behind the camera get no pixel and select nothing.
    let behind: Vec<[f64; 3]> = cloud
        .iter()
        .filter(|q| q[0].is_finite() && q[1].is_finite())
        .map(|q| [-q[0], q[1], q[2]])
        .collect();
    let mut fresh = Perception::new(calib.clone(), Some(&campus()), PerceptionConfig::default()).unwrap();
    let frame = fresh.process(&behind, &masks, Pose::default()).unwrap();
    assert!(frame.objects.is_empty());
    assert_eq!(fresh.stats().in_image, 0);
    assert_eq!(fresh.stats().no_points, 1);
    // An empty mask and a weak detection are skipped and counted.
    let empty = Detection {
        mask: Mask::new(320, 240).unwrap(),
        ..masks[0].clone()
    };
    let weak = Detection {
        score: Some(0.1),
        ..masks[0].clone()
    };
    let mut fresh = Perception::new(calib, Some(&campus()), PerceptionConfig::default()).unwrap();
    let frame = fresh.process(&cloud, &[empty, weak], Pose::default()).unwrap();
    assert!(frame.objects.is_empty());
    assert_eq!((fresh.stats().empty_masks, fresh.stats().weak), (1, 1));
}

#[test]
fn settings_are_checked() {
    let bad = PerceptionConfig {
        dbscan: perception::dbscan::DbscanParams {
            eps: -1.0,
            min_points: 20,
        },
        ..PerceptionConfig::default()
    };
    let e = Perception::new(calib(), None, bad).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid perception settings: DBSCAN eps must be a length of at least 1e-3 m, found -1"
    );
    let window = PerceptionConfig {
        track: TrackConfig {
            window: 0,
            ..TrackConfig::default()
        },
        ..PerceptionConfig::default()
    };
    assert!(Perception::new(calib(), None, window).is_err());
}
