//! From rule text to a path: the costmap conventions' worked scene (a car box full of
//! LiDAR points ahead of the robot), compiled, ticked and planned, keeps to the side the
//! rule names; a slow zone's speed holds along the path's speed profile.

use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use nalgebra::Point2;
use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::planner::{OffMapGoal, PlanRequest, PlannedPath, Planner};
use runtime::profile::{speed_profile, ProfileConfig};
use runtime::{GridSpec, Runtime, RuntimeConfig};

fn grid() -> GridSpec {
    GridSpec {
        resolution: 0.05,
        width: 200,
        height: 200,
        origin: [-5.0, -5.0],
    }
}

/// The worked check's frame: the car box `[1.0, -0.5, 2.0, 0.5]` full of points at 0.5 m,
/// and optionally a crosswalk region.
fn frame(crosswalk: Option<[f64; 4]>) -> Frame {
    let spec = grid();
    let mut points = Vec::new();
    for ix in 0..spec.width {
        for iy in 0..spec.height {
            let c = spec.cell_center(ix, iy).unwrap();
            if (1.0..=2.0).contains(&c.x) && (-0.5..=0.5).contains(&c.y) {
                points.push([c.x, c.y, 0.5]);
            }
        }
    }
    let mut objects = vec![FrameObject {
        label: "car".into(),
        bbox: [1.0, -0.5, 2.0, 0.5],
        score: None,
    }];
    objects.extend(crosswalk.map(|bbox| FrameObject {
        label: "crosswalk".into(),
        bbox,
        score: None,
    }));
    Frame {
        grid: GridSource::Fixed(spec),
        robot: Pose {
            x: -3.0,
            y: 0.0,
            yaw: 0.0,
        },
        points,
        objects,
        ..Frame::default()
    }
}

fn runtime_of(rules: &str) -> Runtime {
    let context = Context {
        ontology: Ontology::embedded(),
        options: Options::default(),
    };
    let c = compiler::compile::compile(&Source::new("plan.norm", rules.to_string()), &context);
    let program = c.program.unwrap_or_else(|| panic!("compiles: {:?}", c.diagnostics));
    Runtime::new(program, RuntimeConfig::default()).expect("runtime")
}

fn plan(rt: &mut Runtime, frame: &Frame) -> PlannedPath {
    rt.tick(frame).expect("tick");
    let params = rt.params().clone();
    let layers = rt.plan().expect("planning space");
    let request = PlanRequest {
        start: Point2::new(-3.0, 0.0),
        goal: Point2::new(4.0, 0.0),
        off_map_goal: OffMapGoal::Refuse,
    };
    Planner::new().plan_layers(layers, &params, &request).expect("a path")
}

/// The lateral offsets of the path where it passes the car.
fn beside_car(path: &PlannedPath) -> Vec<f64> {
    path.points
        .iter()
        .filter(|p| (1.0..=2.0).contains(&p[0]))
        .map(|p| p[1])
        .collect()
}

#[test]
fn the_path_keeps_to_the_instructed_side_of_the_car() {
    for (rule, left) in [("car: side left", true), ("car: side right", false)] {
        let mut rt = runtime_of(&format!("{rule} from \"pass the car\"\n"));
        let path = plan(&mut rt, &frame(None));
        let beside = beside_car(&path);
        assert!(!beside.is_empty(), "{rule}");
        // Outside the car box and its inflation by the robot radius (0.35 m), on the named side.
        if left {
            assert!(beside.iter().all(|&y| y > 0.85), "{rule}: {beside:?}");
        } else {
            assert!(beside.iter().all(|&y| y < -0.85), "{rule}: {beside:?}");
        }
        let layers = rt.layers().unwrap();
        let blocked = layers.blocked.as_ref().unwrap();
        assert!(path
            .cells
            .iter()
            .all(|&[x, y]| blocked.get(x, y) == Some(false) && layers.spat.get(x, y) != Some(255)));
        // The preferred side's margin is cheaper than free floor, and the path uses it.
        assert!(
            path.cells
                .iter()
                .any(|&[x, y]| layers.spat.get(x, y).is_some_and(|c| c < 100)),
            "{rule}"
        );
    }
}

#[test]
fn the_speed_profile_obeys_a_slow_zone_on_the_path() {
    let mut rt = runtime_of("car: side left\ncrosswalk: speed slow\n");
    let frame = frame(Some([-2.0, -3.0, -1.0, 3.0]));
    let path = plan(&mut rt, &frame);
    let params = rt.params().clone();
    let layers = rt.layers().unwrap();
    let profile = speed_profile(
        layers,
        &params,
        &rt.program().robot,
        &path.grid,
        &path.polyline(),
        ProfileConfig::from_params(&params),
    )
    .expect("profile");
    let inside: Vec<f64> = profile
        .points
        .iter()
        .filter(|p| (-2.0..=-1.0).contains(&p.x))
        .map(|p| p.speed_mps)
        .collect();
    assert!(
        !inside.is_empty() && inside.iter().all(|&v| v <= params.speed_slow_mps + 1e-12),
        "{inside:?}"
    );
    let fastest = profile.points.iter().map(|p| p.speed_mps).fold(0.0, f64::max);
    assert!(
        fastest > params.speed_normal_mps,
        "the robot speeds up after the zone: {fastest}"
    );
}
