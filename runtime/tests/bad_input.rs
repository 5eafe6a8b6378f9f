//! Bad input gets a clear error or is dropped and counted; nothing panics.

mod common;

use common::*;
use runtime::frame::{Frame, FrameObject, GridSource, Overrider, ParamOverrides, ParamValue, Pose};
use runtime::program::{Kind, Mode, Side};
use runtime::{GridSpec, Runtime, RuntimeConfig, TickError};

fn runtime() -> Runtime {
    Runtime::new(car_program(Mode::Default), RuntimeConfig::default()).unwrap()
}

fn frame_with(objects: Vec<FrameObject>, points: Vec<[f64; 3]>) -> Frame {
    Frame {
        grid: GridSource::Fixed(grid_10m()),
        objects,
        points,
        ..Frame::default()
    }
}

fn car(bbox: [f64; 4]) -> FrameObject {
    FrameObject {
        label: "car".into(),
        bbox,
        score: None,
    }
}

/// A runtime whose only class is a region with a side rule: traversable without points,
/// so its box is never enlarged (the box geometry alone).
fn lane_runtime() -> Runtime {
    let params = runtime::program::Params::default();
    let lane = rule("lane", Kind::Region, None, Some(Side::Left), None);
    let p = program(params, vec![entry("lane", Kind::Region, &[])], vec![lane]);
    Runtime::new(p, RuntimeConfig::default()).unwrap()
}

fn lane(bbox: [f64; 4]) -> FrameObject {
    FrameObject {
        label: "lane".into(),
        bbox,
        score: None,
    }
}

#[test]
fn non_finite_points_are_dropped_and_counted() {
    let points = vec![
        [f64::NAN, 0.0, 0.5],
        [0.0, f64::INFINITY, 0.5],
        [0.0, 0.0, f64::NAN],
        [0.0, 0.0, f64::NEG_INFINITY],
        [0.1, 0.1, 0.5],
        [50.0, 0.0, 0.5],
        [-5.01, 0.0, 0.5],
        [0.2, 0.2, 0.01],
        [0.2, 0.2, 1.5],
    ];
    let mut rt = runtime();
    let l = rt.tick(&frame_with(vec![], points)).unwrap();
    let s = l.stats;
    assert_eq!((s.points_total, s.points_non_finite, s.points_off_grid), (9, 4, 2));
    assert_eq!((s.points_out_of_height, s.points_obstacle), (2, 1));
    assert_eq!(l.geo.as_slice().iter().filter(|v| **v == 255).count(), 1);
    let (ix, iy) = cell_at(l.geo.spec(), 0.1, 0.1);
    assert_eq!(l.geo.get(ix, iy), Some(255));
}

#[test]
fn boxes_partly_off_the_grid_are_clipped() {
    let mut rt = lane_runtime();
    let l = rt.tick(&frame_with(vec![lane([4.0, 4.0, 9.0, 9.0])], vec![])).unwrap();
    // Columns and rows with centres in [4.0, 5.0]: 20 x 20.
    assert_eq!(l.objects[0].cells, 400);
    let masked = l.dir_mask.as_slice().iter().filter(|m| **m).count();
    assert_eq!(masked, 400, "a traversable region, not enlarged, clipped at the edge");
    assert_eq!(l.dir_mask.get(199, 199), Some(true));
}

#[test]
fn boxes_fully_off_the_grid_cover_nothing() {
    let mut rt = runtime();
    let l = rt
        .tick(&frame_with(vec![car([20.0, 20.0, 21.0, 21.0])], vec![]))
        .unwrap();
    assert_eq!(l.objects[0].cells, 0);
    assert_eq!(l.objects[0].mean_geo, None);
    assert_eq!(l.stats.objects_empty_box, 1);
    assert!(l.dir_mask.as_slice().iter().all(|m| !*m));
    assert!(l.spat.as_slice().iter().all(|v| *v == 100));
}

#[test]
fn inverted_boxes_are_errors_naming_the_object() {
    let mut rt = runtime();
    let objects = vec![car([0.0, 0.0, 1.0, 1.0]), car([2.0, 0.0, 1.0, 1.0])];
    let err = rt.tick(&frame_with(objects, vec![])).unwrap_err();
    assert!(matches!(err, TickError::InvertedBox { index: 1, .. }), "{err:?}");
    let message = err.to_string();
    assert!(
        message.contains("object 1") && message.contains("`car`") && message.contains("inverted"),
        "{message}"
    );
    let err = rt
        .tick(&frame_with(vec![car([0.0, 1.0, 1.0, 0.5])], vec![]))
        .unwrap_err();
    assert!(matches!(err, TickError::InvertedBox { index: 0, .. }));
}

#[test]
fn nan_boxes_are_errors_naming_the_object() {
    let mut rt = runtime();
    let err = rt
        .tick(&frame_with(vec![car([0.0, f64::NAN, 1.0, 1.0])], vec![]))
        .unwrap_err();
    assert!(matches!(err, TickError::NonFiniteBox { index: 0, .. }));
    assert!(err.to_string().contains("object 0 (`car`)"), "{err}");
}

#[test]
fn a_failed_tick_keeps_the_previous_layers() {
    let mut rt = runtime();
    rt.tick(&car_frame()).unwrap();
    let before = rt.layers().unwrap().clone();
    assert!(rt.tick(&frame_with(vec![car([3.0, 0.0, 1.0, 1.0])], vec![])).is_err());
    assert_eq!(rt.layers(), Some(&before));
}

#[test]
fn zero_area_boxes_cover_only_centres_they_contain() {
    let mut rt = lane_runtime();
    // A point box on no cell centre covers nothing; a zero-width box through centres covers a column.
    let c = grid_10m().cell_center(100, 100).unwrap();
    let objects = vec![lane([0.01, 0.01, 0.01, 0.01]), lane([c.x, -0.1, c.x, 0.1])];
    let l = rt.tick(&frame_with(objects, vec![])).unwrap();
    assert_eq!(l.objects[0].cells, 0);
    assert_eq!(l.objects[1].cells, 4);
    assert_eq!(l.stats.objects_empty_box, 1);
    assert_eq!(
        l.dir_mask.as_slice().iter().filter(|m| **m).count(),
        4,
        "only the column's cells"
    );
}

#[test]
fn a_degenerate_directional_box_gets_floor_mid() {
    let mut rt = lane_runtime();
    let c = grid_10m().cell_center(100, 100).unwrap();
    let l = rt.tick(&frame_with(vec![lane([c.x, c.y, c.x, c.y])], vec![])).unwrap();
    assert_eq!(l.dir.get(100, 100), Some(127));
    assert_eq!(l.dir_mask.as_slice().iter().filter(|m| **m).count(), 1);
}

#[test]
fn unknown_labels_are_ignored_and_counted() {
    let mut rt = runtime();
    let objects = vec![
        FrameObject {
            label: "giraffe".into(),
            bbox: [0.0, 0.0, 1.0, 1.0],
            score: Some(0.4),
        },
        FrameObject {
            label: "  CARS ".into(),
            bbox: [0.0, 0.0, 1.0, 1.0],
            score: None,
        },
    ];
    let l = rt.tick(&frame_with(objects, vec![])).unwrap();
    assert_eq!(l.stats.objects_unknown_label, 1);
    assert_eq!(l.stats.objects_total, 2);
    assert_eq!(l.objects.len(), 1);
    assert_eq!((l.objects[0].index, l.objects[0].class.as_str()), (1, "car"));
}

#[test]
fn an_empty_frame_gives_free_space_in_the_default_window() {
    let mut rt = runtime();
    rt.tick(&Frame::default()).unwrap();
    let l = rt.plan().unwrap();
    let spec = *l.geo.spec();
    assert_eq!((spec.width, spec.height, spec.resolution), (200, 200, 0.05));
    assert_eq!(spec.origin, [-5.0, -5.0]);
    assert!(l.spat.as_slice().iter().all(|v| *v == 100));
    assert!(l.blocked.as_ref().unwrap().as_slice().iter().all(|b| !*b));
    assert_eq!(l.stats, runtime::TickStats::default());
    let empty_json: Frame = serde_json::from_str("{}").unwrap();
    assert_eq!(empty_json, Frame::default());
}

#[test]
fn unusable_grids_and_poses_are_errors() {
    let mut rt = runtime();
    let bad = GridSpec {
        resolution: 0.0,
        ..grid_10m()
    };
    let err = rt
        .tick(&Frame {
            grid: GridSource::Fixed(bad),
            ..Frame::default()
        })
        .unwrap_err();
    assert!(matches!(err, TickError::Grid(_)), "{err}");
    let none = GridSpec { width: 0, ..grid_10m() };
    assert!(matches!(
        rt.tick(&Frame {
            grid: GridSource::Fixed(none),
            ..Frame::default()
        }),
        Err(TickError::Grid(_))
    ));
    let pose = Pose {
        x: f64::NAN,
        y: 0.0,
        yaw: 0.0,
    };
    assert!(matches!(
        rt.tick(&Frame {
            robot: pose,
            ..Frame::default()
        }),
        Err(TickError::Pose(_))
    ));
}

#[test]
fn invalid_parameter_overrides_are_errors() {
    let mut frame_params = ParamOverrides::default();
    let err = frame_params
        .set("alpha", ParamValue::Number(-1.0), Overrider::Frame)
        .unwrap_err();
    assert!(err.to_string().contains("alpha"), "{err}");
    // Each override is in range, but together with the program's h_max they break a relation.
    frame_params
        .set("z_min", ParamValue::Number(2.0), Overrider::Frame)
        .unwrap();
    let mut rt = runtime();
    let frame = Frame {
        params: frame_params.clone(),
        ..Frame::default()
    };
    let err = rt.tick(&frame).unwrap_err();
    assert!(matches!(err, TickError::Params(_)));
    assert!(err.to_string().contains("z_min"), "{err}");
    let config = RuntimeConfig {
        params: frame_params,
        ..Default::default()
    };
    let err = Runtime::new(car_program(Mode::Default), config).unwrap_err();
    assert!(err.to_string().contains("z_min"), "{err}");
}

#[test]
fn a_frame_may_not_change_the_mode_or_set_an_out_of_range_value() {
    for (text, expected) in [
        (r#"{"params": {"mode": "paper"}}"#, "a frame may not set `mode`"),
        (r#"{"params": {"tau": 1e9}}"#, "`tau` must be between 0 and 255"),
        (r#"{"params": {"tau": -1}}"#, "`tau` must be between 0 and 255"),
        (r#"{"params": {"c_max": 10}}"#, "a frame may not set `c_max`"),
        (r#"{"params": {"tua": 1}}"#, "did you mean `tau`?"),
    ] {
        let err = serde_json::from_str::<Frame>(text).unwrap_err().to_string();
        assert!(err.contains(expected), "{text}: {err}");
    }
    let ok: Frame = serde_json::from_str(r#"{"params": {"margin_m": 0.3, "tau": 140}}"#).unwrap();
    assert_eq!(ok.params.get("margin"), Some(ParamValue::Number(0.3)));
}
