//! Grounding benchmarks on a synthetic scene: a 20,000-point cloud and a 1280 x 720
//! image with 5 masks (two cars, a person, a cone, a bench).
//!
//! - `project+select+dbscan`: projecting every point, selecting each mask's points and
//!   clustering them (the ground is taken as the base's z = 0 plane);
//! - `frame`: `Perception::process`, which adds the ground fit, the obstacle points
//!   and the tracks;
//! - `dbscan/2000`: DBSCAN alone on 2,000 object points of the same scene.
//!
//! `cargo bench -p normnav-perception --bench grounding`

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use perception::dbscan::Dbscan;
use perception::ground::Ground;
use perception::pipeline::{cluster_instances, Projection};
use perception::synth::{lidar_to_world, paper_calibration, Cuboid, ScanPattern, Scene};
use perception::{Calibration, Detection, Perception, PerceptionConfig};
use runtime::frame::Pose;

struct Bench {
    calib: Calibration,
    cloud: Vec<[f64; 3]>,
    masks: Vec<Detection>,
    objects: Vec<[f64; 3]>,
}

fn scene() -> Scene {
    let mut car = Cuboid::on_ground("car", 9.0, -3.0, [4.2, 1.8, 1.5]);
    car.yaw = 0.3;
    Scene {
        cuboids: vec![
            car,
            Cuboid::on_ground("car", 12.0, 4.0, [4.2, 1.8, 1.5]),
            Cuboid::on_ground("person", 5.0, 0.8, [0.5, 0.5, 1.7]),
            Cuboid::on_ground("traffic cone", 4.0, -1.2, [0.4, 0.4, 0.7]),
            Cuboid::on_ground("bench", 7.0, 2.5, [1.6, 0.5, 0.8]),
        ],
        ground_label: None,
    }
}

fn setup() -> Bench {
    let calib = paper_calibration(1280, 720, 87.0).expect("a valid calibration");
    let scene = scene();
    // 80 rings x 250 azimuths, every ray towards the ground: exactly 20,000 returns.
    let pattern = ScanPattern {
        elevation: (-5.0, 14.75, 0.25),
        azimuth: (-31.125, 31.125, 0.25),
        max_range: 1000.0,
    };
    let pose = Pose::default();
    let cloud = scene.lidar_scan(&calib, &pose, &pattern);
    assert_eq!(cloud.len(), 20_000);
    let masks = scene.render_masks(&calib, &pose);
    assert_eq!(
        masks.len(),
        5,
        "{:?}",
        masks
            .iter()
            .map(|m| (&m.class_name, m.mask.count()))
            .collect::<Vec<_>>()
    );
    let world = lidar_to_world(&calib, &pose, &cloud);
    let objects: Vec<[f64; 3]> = world.into_iter().filter(|p| p[2] > 0.05).take(2_000).collect();
    assert_eq!(objects.len(), 2_000);
    Bench {
        calib,
        cloud,
        masks,
        objects,
    }
}

fn benches(c: &mut Criterion) {
    let b = setup();
    let config = PerceptionConfig::default();
    let mut projection = Projection::default();
    let mut dbscan = Dbscan::default();
    let (mut selected, mut instances) = (Vec::new(), Vec::new());
    c.bench_function("project+select+dbscan/20000 points, 1280x720, 5 masks", |bench| {
        bench.iter(|| {
            projection.project(&b.calib, black_box(&b.cloud));
            projection.place(&Pose::default(), &Ground::flat());
            instances.clear();
            for (class, d) in b.masks.iter().enumerate() {
                selected.clear();
                projection.select(&d.mask, 0.05, &mut selected);
                cluster_instances(&mut dbscan, &selected, &config, (class, d.score), &mut instances);
            }
            black_box(instances.len())
        })
    });
    let mut perception = Perception::new(b.calib.clone(), None, config.clone()).expect("valid settings");
    c.bench_function("frame/20000 points, 1280x720, 5 masks", |bench| {
        bench.iter(|| {
            perception
                .process(black_box(&b.cloud), &b.masks, Pose::default())
                .map(|f| f.objects.len())
        })
    });
    c.bench_function("dbscan/2000 points", |bench| {
        bench.iter(|| dbscan.run(black_box(&b.objects), &config.dbscan))
    });
}

criterion_group!(grounding, benches);
criterion_main!(grounding);
