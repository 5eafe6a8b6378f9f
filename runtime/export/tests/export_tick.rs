//! The exports of a real tick: the spec's worked-check scene through `Runtime::tick`.

mod export_common;

use export::{nav2, render_png_with_params, write_layers_with_params, LayerName};
use export_common as fx;
use runtime::engine::{Runtime, RuntimeConfig};
use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::GridSpec;

/// The worked check: a car box full of LiDAR points, robot at the origin facing +x, margin 0.3 m.
fn tick() -> (Runtime, Frame) {
    let mut program = fx::program(None);
    program.params.margin_m = 0.3;
    let spec = GridSpec {
        resolution: 0.05,
        width: 100,
        height: 60,
        origin: [-1.0, -1.5],
    };
    let mut points = Vec::new();
    for i in 0..20 {
        for j in 0..20 {
            points.push([1.025 + 0.05 * f64::from(i), -0.475 + 0.05 * f64::from(j), 0.5]);
        }
    }
    let frame = Frame {
        grid: GridSource::Fixed(spec),
        robot: Pose {
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        },
        points,
        objects: vec![
            FrameObject {
                label: "car".into(),
                bbox: [1.0, -0.5, 2.0, 0.5],
                score: None,
            },
            FrameObject {
                label: "grass".into(),
                bbox: [-0.5, -1.0, 0.5, 1.0],
                score: None,
            },
        ],
        ..Frame::default()
    };
    let mut rt = Runtime::new(program, RuntimeConfig::default()).unwrap();
    rt.tick(&frame).unwrap();
    (rt, frame)
}

#[test]
fn exports_ask_for_the_planning_space_until_it_is_computed() {
    let (mut rt, frame) = tick();
    let dir = fx::out_dir("tick-unplanned");
    let layers = rt.layers().unwrap();
    assert!(layers.blocked.is_none());
    let err = write_layers_with_params(layers, &frame, rt.program(), rt.params(), &dir).unwrap_err();
    assert_eq!(
        err.to_string(),
        "layer `blocked` was not computed for this tick (the planning space needs `Runtime::plan`)"
    );
    rt.plan().unwrap();
    let layers = rt.layers().unwrap();
    assert!(layers.blocked.as_ref().is_some_and(|b| b.as_slice().iter().any(|c| *c)));
    write_layers_with_params(layers, &frame, rt.program(), rt.params(), &dir).unwrap();
}

#[test]
fn a_real_tick_exports_consistent_files() {
    let (mut rt, frame) = tick();
    rt.plan().unwrap();
    let layers = rt.layers().unwrap();
    let dir = fx::out_dir("tick");
    write_layers_with_params(layers, &frame, rt.program(), rt.params(), &dir).unwrap();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(
        summary["speed_limit"]["source"], "object_rule",
        "the robot stands on the slow grass"
    );
    assert_eq!(summary["speed_limit"]["mps"], 0.3);
    let car = summary["objects"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["class"] == "car")
        .unwrap();
    assert_eq!(car["traversable"], false);
    assert_eq!(car["source"], "kind", "a car is never traversable, whatever LiDAR saw");

    let (ix, iy) = layers.spat.spec().cell_of(nalgebra::Point2::new(1.5, 0.0)).unwrap();
    let occ = std::fs::read(dir.join("spat_occupancy.pgm")).unwrap();
    let px = fx::pgm_pixels(&occ, 100, 60);
    assert_eq!(
        fx::pixel_of_cell(px, 100, 60, ix, iy),
        nav2::scale_pixel(100),
        "inside the car: lethal"
    );
    let keepout = std::fs::read(dir.join("keepout_mask.pgm")).unwrap();
    let px = fx::pgm_pixels(&keepout, 100, 60);
    assert_eq!(fx::pixel_of_cell(px, 100, 60, ix, iy), 0, "inside the car: keepout");
    // Preferred (left) margin strip: cheaper than free space in the occupancy map.
    let (lx, ly) = layers.spat.spec().cell_of(nalgebra::Point2::new(1.5, 0.775)).unwrap();
    let spat = layers.spat.get(lx, ly).unwrap();
    assert!(spat < 100, "left strip cost {spat}");
    assert!(nav2::occupancy_of_cost(spat) < nav2::occupancy_of_cost(100));
}

#[test]
fn a_real_tick_renders() {
    let (rt, frame) = tick();
    let dir = fx::out_dir("tick-render");
    let path = [[0.0, 0.0], [0.6, 0.0], [1.5, 0.9], [2.6, 0.9]];
    for layer in [LayerName::Spat, LayerName::Kin] {
        let out = dir.join(format!("{layer}.png"));
        render_png_with_params(layer, rt.layers().unwrap(), &frame, rt.params(), Some(&path), &out).unwrap();
        assert!(std::fs::metadata(&out).unwrap().len() > 1000);
    }
}
