//! The costmap conventions' worked check, cell by cell, in both modes.

mod common;

use common::*;
use runtime::program::Mode;
use runtime::Runtime;

fn column_values(mode: Mode) -> (runtime::Layers, runtime::GridSpec) {
    let mut rt = Runtime::new(car_program(mode), experiments()).unwrap();
    rt.tick(&car_frame()).unwrap();
    let layers = rt.plan().unwrap().clone();
    let spec = *layers.geo.spec();
    (layers, spec)
}

#[test]
fn car_is_inferred_non_traversable_and_lethal_inside() {
    let (l, spec) = column_values(Mode::Default);
    let report = &l.objects[0];
    assert_eq!(report.cells, 20 * 20);
    assert_eq!(report.mean_geo, Some(255.0));
    assert!(!report.traversable);
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let c = spec.cell_center(ix, iy).unwrap();
            let in_car = (1.0..=2.0).contains(&c.x) && (-0.5..=0.5).contains(&c.y);
            assert_eq!(l.geo.get(ix, iy) == Some(255), in_car, "geo at {c}");
            assert_eq!(l.sem.get(ix, iy), Some(if in_car { 2 } else { 0 }));
            if in_car {
                assert_eq!(l.spat.get(ix, iy), Some(255), "spat at {c}");
            }
        }
    }
}

#[test]
fn listed_values_of_the_worked_check() {
    for mode in [Mode::Default, Mode::Paper] {
        let (l, spec) = column_values(mode);
        for (y, want) in [(0.775, 0), (0.025, 115), (-0.775, 243)] {
            let (ix, iy) = cell_at(&spec, 0.725, y);
            assert_eq!(l.dir.get(ix, iy), Some(want), "{mode:?} C_dir at y = {y}");
            assert_eq!(l.dir_mask.get(ix, iy), Some(true));
        }
        // Enlarged box [0.7, -0.8, 2.3, 0.8]: columns 0.725 ..= 2.275, rows -0.775 ..= 0.775.
        let covered = l.dir_mask.as_slice().iter().filter(|m| **m).count();
        assert_eq!(covered, 32 * 32, "{mode:?}");
    }
}

#[test]
fn left_margin_strip_runs_from_5_down_to_0_in_dir_and_spat() {
    let (l, spec) = column_values(Mode::Default);
    let rows = [0.525, 0.575, 0.625, 0.675, 0.725, 0.775];
    for x in [0.725, 1.525, 2.275] {
        let dir: Vec<u8> = rows
            .iter()
            .map(|y| l.dir.get(cell_at(&spec, x, *y).0, cell_at(&spec, x, *y).1).unwrap())
            .collect();
        let spat: Vec<u8> = rows
            .iter()
            .map(|y| l.spat.get(cell_at(&spec, x, *y).0, cell_at(&spec, x, *y).1).unwrap())
            .collect();
        assert_eq!(dir[0], 5);
        assert_eq!(*dir.last().unwrap(), 0);
        assert!(dir.windows(2).all(|w| w[0] >= w[1]), "{dir:?}");
        assert_eq!(spat, dir, "default mode keeps the cheap cells of the preferred side");
    }
}

#[test]
fn paper_mode_falls_back_to_free_space_where_dir_floors_to_zero() {
    let (l, spec) = column_values(Mode::Paper);
    let mut zeros = 0;
    for y in [0.525, 0.575, 0.625, 0.675, 0.725, 0.775] {
        let (ix, iy) = cell_at(&spec, 1.5, y);
        let (d, s) = (l.dir.get(ix, iy).unwrap(), l.spat.get(ix, iy).unwrap());
        if d == 0 {
            zeros += 1;
            assert_eq!(s, 100, "y = {y}");
        } else {
            assert_eq!(s, d, "y = {y}");
        }
    }
    assert!(zeros >= 1);
}

#[test]
fn right_margin_strip_rises_from_163_to_243() {
    for mode in [Mode::Default, Mode::Paper] {
        let (l, spec) = column_values(mode);
        let rows = [-0.525, -0.575, -0.625, -0.675, -0.725, -0.775];
        let dir: Vec<u8> = rows
            .iter()
            .map(|y| {
                let (ix, iy) = cell_at(&spec, 2.275, *y);
                l.dir.get(ix, iy).unwrap()
            })
            .collect();
        assert_eq!(dir[0], 163, "{mode:?}");
        assert_eq!(dir[5], 243, "{mode:?}");
        assert!(dir.windows(2).all(|w| w[0] < w[1]), "{dir:?}");
        for (y, d) in rows.iter().zip(&dir) {
            let (ix, iy) = cell_at(&spec, 2.275, *y);
            assert_eq!(l.spat.get(ix, iy), Some(*d));
        }
    }
}

#[test]
fn every_layer_matches_the_reference_implementation() {
    for mode in [Mode::Default, Mode::Paper] {
        let program = car_program(mode);
        let frame = car_frame();
        let mut rt = Runtime::new(program.clone(), experiments()).unwrap();
        rt.tick(&frame).unwrap();
        let layers = rt.plan().unwrap();
        assert_matches_reference(layers, &reference(&program, &program.params, &frame));
    }
}

#[test]
fn planning_space_blocks_the_robot_radius_around_the_car() {
    let (l, spec) = column_values(Mode::Default);
    // 0.35 m = 7 cells left of the car's first column (x = 1.025) is blocked, 8 is not.
    let (ix, iy) = cell_at(&spec, 1.025, 0.025);
    let blocked = l.blocked.as_ref().unwrap();
    assert_eq!(blocked.get(ix - 7, iy), Some(true));
    assert_eq!(blocked.get(ix - 8, iy), Some(false));
    assert_eq!(blocked.get(ix, iy), Some(true));
}
