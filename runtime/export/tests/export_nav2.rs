//! Nav2 files: the scale-mode occupancy map, the keepout and speed masks, and filter info.

mod export_common;

use export::map_yaml::{MapMode, MapYaml};
use export::nav2::{self, FilterInfo, FilterType};
use export::write_layers;
use export_common as fx;
use runtime::program::{Params, Speed};

/// map_server's scale-mode formula (nav2_map_server map_io.cpp), written out independently:
/// occ = 1 - pixel / 255 (negate 0); occ > occupied -> 100; occ < free -> 0; else rint(...).
fn map_server_scale(pixel: u8, occupied: f64, free: f64) -> i8 {
    let occ = 1.0 - f64::from(pixel) / 255.0;
    if occupied < occ {
        100
    } else if occ < free {
        0
    } else {
        ((occ - free) / (occupied - free) * 100.0).round_ties_even() as i8
    }
}

#[test]
fn every_cost_round_trips_through_scale_mode() {
    let yaml = MapYaml::new(&fx::spec(), "spat_occupancy.pgm", MapMode::Scale);
    assert_eq!((yaml.occupied_thresh, yaml.free_thresh, yaml.negate), (1.0, 0.0, 0));
    let mut last = 0;
    for c in 0..=255u8 {
        let o = nav2::occupancy_of_cost(c);
        let pixel = nav2::scale_pixel(o);
        let read = map_server_scale(pixel, yaml.occupied_thresh, yaml.free_thresh);
        assert_eq!(read, o as i8, "cost {c}: occupancy {o}, pixel {pixel}");
        assert_eq!(yaml.occupancy_of_pixel(pixel), read);
        assert!(o >= last, "monotone at {c}");
        last = o;
    }
}

#[test]
fn every_occupancy_value_is_reachable_in_scale_mode() {
    for o in 0..=100u8 {
        assert_eq!(map_server_scale(nav2::scale_pixel(o), 1.0, 0.0), o as i8);
    }
}

#[test]
fn costs_map_to_nav2_costs_keeping_order_and_lethal_only_at_255() {
    let table = [
        (0u8, 0u8, 0u8),
        (100, 39, 99),
        (127, 49, 124),
        (200, 77, 195),
        (254, 98, 248),
        (255, 100, 254),
    ];
    for (cost, occupancy, nav2_cost) in table {
        assert_eq!(nav2::occupancy_of_cost(cost), occupancy, "occupancy of {cost}");
        assert_eq!(
            nav2::static_layer_cost(occupancy as i8),
            nav2_cost,
            "Nav2 cost of {cost}"
        );
    }
    for c in 0..255u8 {
        let n = nav2::static_layer_cost(nav2::occupancy_of_cost(c) as i8);
        assert!(n < 253, "cost {c} must stay below inscribed (253), got {n}");
    }
    assert_eq!(nav2::static_layer_cost(-1), 255);
}

#[test]
fn written_occupancy_map_reads_back_as_nav2_would() {
    let dir = fx::out_dir("occupancy");
    let layers = fx::layers();
    write_layers(&layers, &fx::frame(-1.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    let yaml: MapYaml =
        serde_yaml::from_str(&std::fs::read_to_string(dir.join("spat_occupancy.yaml")).unwrap()).unwrap();
    assert_eq!(yaml.mode, MapMode::Scale);
    assert_eq!(yaml.image, "spat_occupancy.pgm");
    let bytes = std::fs::read(dir.join("spat_occupancy.pgm")).unwrap();
    let px = fx::pgm_pixels(&bytes, 40, 30);
    for iy in 0..30 {
        for ix in 0..40 {
            let c = layers.spat.get(ix, iy).unwrap();
            let o = map_server_scale(fx::pixel_of_cell(px, 40, 30, ix, iy), 1.0, 0.0);
            assert_eq!(o, nav2::occupancy_of_cost(c) as i8);
            assert_eq!(o == 100, c == 255, "lethal exactly where C_spat is 255 at ({ix}, {iy})");
        }
    }
}

#[test]
fn keepout_mask_is_lethal_exactly_where_the_semantic_layer_is_2() {
    let dir = fx::out_dir("keepout");
    let layers = fx::layers();
    write_layers(&layers, &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    let bytes = std::fs::read(dir.join("keepout_mask.pgm")).unwrap();
    let px = fx::pgm_pixels(&bytes, 40, 30);
    for iy in 0..30 {
        for ix in 0..40 {
            let o = map_server_scale(fx::pixel_of_cell(px, 40, 30, ix, iy), 1.0, 0.0);
            let want = if layers.sem.get(ix, iy) == Some(2) { 100 } else { 0 };
            assert_eq!(o, want, "({ix}, {iy})");
        }
    }
    // The LiDAR-only obstacle in cell (0, 0) is left to Nav2's obstacle layer.
    assert_eq!(fx::pixel_of_cell(px, 40, 30, 0, 0), 255);
    assert_eq!(
        nav2::mask_cost(100),
        254,
        "Nav2 turns occupancy 100 into LETHAL_OBSTACLE"
    );
    let info = filter_params(&dir, "keepout_filter_info.yaml");
    assert_eq!(info["type"].as_i64(), Some(0));
    assert_eq!(info["base"].as_f64(), Some(0.0));
    assert_eq!(info["multiplier"].as_f64(), Some(1.0));
    assert_eq!(info["mask_topic"].as_str(), Some("/keepout_filter_mask"));
}

/// Returns `costmap_filter_info_server.ros__parameters` and checks the mask server's file exists.
fn filter_params(dir: &std::path::Path, name: &str) -> serde_yaml::Value {
    let doc: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(dir.join(name)).unwrap()).unwrap();
    let mask = &doc["filter_mask_server"]["ros__parameters"];
    let mask_yaml = std::path::Path::new(mask["yaml_filename"].as_str().unwrap());
    assert!(mask_yaml.is_absolute() && mask_yaml.is_file(), "{mask_yaml:?}");
    assert_eq!(
        mask["topic_name"],
        doc["costmap_filter_info_server"]["ros__parameters"]["mask_topic"]
    );
    doc["costmap_filter_info_server"]["ros__parameters"].clone()
}

#[test]
fn absolute_speed_filter_decodes_to_the_class_targets() {
    let p = Params::default();
    let info = FilterInfo::speed_absolute(p.max_speed_mps).unwrap();
    assert_eq!(info.filter_type.code(), 2);
    assert_eq!((info.base, info.multiplier), (0.0, 0.02));
    for (target, mask) in [
        (p.speed_slow_mps, 15u8),
        (p.speed_normal_mps, 40),
        (p.speed_fast_mps, 75),
    ] {
        let v = info.encode_speed(target, p.max_speed_mps);
        assert_eq!(v, mask, "mask value for {target} m/s");
        let limit = info.base + info.multiplier * f64::from(v);
        assert!((limit - target).abs() < 1e-9, "{limit} != {target}");
    }
}

#[test]
fn percent_speed_filter_decodes_to_the_class_targets() {
    let p = Params::default();
    let info = FilterInfo::speed_percent(p.max_speed_mps).unwrap();
    assert_eq!(info.filter_type, FilterType::SpeedPercent);
    assert_eq!(info.filter_type.code(), 1);
    for (target, mask) in [
        (p.speed_slow_mps, 20u8),
        (p.speed_normal_mps, 53),
        (p.speed_fast_mps, 100),
    ] {
        let v = info.encode_speed(target, p.max_speed_mps);
        assert_eq!(v, mask, "mask value for {target} m/s");
        let percent = info.base + info.multiplier * f64::from(v);
        let mps = percent / 100.0 * p.max_speed_mps;
        assert!(
            mps <= target + 1e-9 && target - mps < 0.01 * p.max_speed_mps,
            "{mps} vs {target}"
        );
    }
}

#[test]
fn limits_never_exceed_the_target_speed() {
    for max in [0.7, 1.5, 2.2] {
        let info = FilterInfo::speed_absolute(max).unwrap();
        for k in 1..=100 {
            let target = max * f64::from(k) / 100.0;
            let limit = info.decode(info.encode_speed(target, max)).unwrap();
            if target < info.multiplier {
                assert_eq!(
                    limit, info.multiplier,
                    "below one step: the smallest limit Nav2 can hold"
                );
                continue;
            }
            assert!(
                limit <= target + 1e-9 && target - limit < info.multiplier + 1e-9,
                "{target} -> {limit}"
            );
        }
    }
}

#[test]
fn slow_never_encodes_to_zero_which_nav2_reads_as_no_limit() {
    for slow in [0.0, 1e-6, 0.004, 0.3] {
        for max in [0.5, 1.5, 3.0, 250.0] {
            for info in [
                FilterInfo::speed_absolute(max).unwrap(),
                FilterInfo::speed_percent(max).unwrap(),
            ] {
                let v = info.encode_speed(slow, max);
                assert!(v >= 1, "slow {slow} m/s, max {max}: mask {v}");
                let limit = info.decode(v).unwrap();
                assert!(limit > 0.0, "slow {slow} m/s decodes to a real limit, got {limit}");
                let mps = if info.filter_type == FilterType::SpeedPercent {
                    limit / 100.0 * max
                } else {
                    limit
                };
                let step = if info.filter_type == FilterType::SpeedPercent {
                    max / 100.0
                } else {
                    info.multiplier
                };
                assert!(
                    mps <= slow.max(step) + 1e-9,
                    "never faster than slow or one step: {mps}"
                );
            }
        }
    }
    assert_eq!(FilterInfo::speed_absolute(1.5).unwrap().decode(0), None);
    assert!(FilterInfo::speed_absolute(0.0).is_err());
    assert!(FilterInfo::speed_percent(f64::NAN).is_err());
}

#[test]
fn speed_masks_hold_the_rule_speeds_and_zero_elsewhere() {
    let dir = fx::out_dir("speed");
    let layers = fx::layers();
    write_layers(&layers, &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    let info = filter_params(&dir, "speed_filter_info.yaml");
    assert_eq!(info["type"].as_i64(), Some(2));
    let (base, mult) = (info["base"].as_f64().unwrap(), info["multiplier"].as_f64().unwrap());
    let bytes = std::fs::read(dir.join("speed_mask.pgm")).unwrap();
    let px = fx::pgm_pixels(&bytes, 40, 30);
    let spec = fx::spec();
    let at = |x: f64, y: f64| {
        let (ix, iy) = spec.cell_of(nalgebra::Point2::new(x, y)).unwrap();
        map_server_scale(fx::pixel_of_cell(px, 40, 30, ix, iy), 1.0, 0.0)
    };
    let grass = at(-1.0, 0.0);
    assert!(
        (base + mult * f64::from(grass) - 0.3).abs() < 1e-9,
        "grass is slow: mask {grass}"
    );
    let lane = at(-1.0, 1.3);
    assert!(
        (base + mult * f64::from(lane) - 1.5).abs() < 1e-9,
        "lane is fast: mask {lane}"
    );
    assert_eq!(at(1.0, 0.0), 0, "no speed rule: no limit");

    let percent = filter_params(&dir, "speed_percent_filter_info.yaml");
    assert_eq!(percent["type"].as_i64(), Some(1));
    let bytes = std::fs::read(dir.join("speed_percent_mask.pgm")).unwrap();
    let px = fx::pgm_pixels(&bytes, 40, 30);
    let (ix, iy) = spec.cell_of(nalgebra::Point2::new(-1.0, 0.0)).unwrap();
    assert_eq!(map_server_scale(fx::pixel_of_cell(px, 40, 30, ix, iy), 1.0, 0.0), 20);
}

#[test]
fn a_robot_wide_speed_fills_cells_without_an_object_rule() {
    let dir = fx::out_dir("robot-speed");
    write_layers(
        &fx::layers(),
        &fx::frame(0.0, 0.0, 0.0),
        &fx::program(Some(Speed::Normal)),
        &dir,
    )
    .unwrap();
    let bytes = std::fs::read(dir.join("speed_mask.pgm")).unwrap();
    let px = fx::pgm_pixels(&bytes, 40, 30);
    let (ix, iy) = fx::spec().cell_of(nalgebra::Point2::new(1.0, 0.0)).unwrap();
    assert_eq!(
        map_server_scale(fx::pixel_of_cell(px, 40, 30, ix, iy), 1.0, 0.0),
        40,
        "normal 0.8 m/s"
    );
    let (ix, iy) = fx::spec().cell_of(nalgebra::Point2::new(-1.0, 0.0)).unwrap();
    assert_eq!(
        map_server_scale(fx::pixel_of_cell(px, 40, 30, ix, iy), 1.0, 0.0),
        15,
        "the object rule wins"
    );
}
