//! Per-layer PGM/YAML files: header, byte layout (top row = highest iy), map_server keys.

mod export_common;

use export::map_yaml::{MapMode, MapYaml};
use export::{pgm, write_layers, ExportError, LayerName};
use export_common as fx;
use runtime::{Grid, GridSpec};
use std::collections::BTreeSet;

#[test]
fn pgm_header_and_top_row_is_highest_iy() {
    let spec = GridSpec {
        resolution: 0.5,
        width: 3,
        height: 2,
        origin: [0.0, 0.0],
    };
    let mut g = Grid::filled(spec, 0u8);
    *g.get_mut(0, 0).unwrap() = 7;
    *g.get_mut(2, 1).unwrap() = 9;
    let bytes = pgm::encode(&spec, g.as_slice()).unwrap();
    assert_eq!(&bytes[..11], b"P5\n3 2\n255\n");
    // Top row of the file is iy = 1, so (2, 1) is the third byte; (0, 0) starts the last row.
    assert_eq!(&bytes[11..], &[0, 0, 9, 7, 0, 0]);
}

#[test]
fn every_layer_is_written_with_the_marker_in_the_last_row() {
    let dir = fx::out_dir("layers");
    let layers = fx::layers();
    let written = write_layers(&layers, &fx::frame(-1.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    for layer in LayerName::ALL {
        let bytes = std::fs::read(dir.join(format!("{layer}.pgm"))).unwrap();
        let px = fx::pgm_pixels(&bytes, 40, 30);
        for iy in 0..30 {
            for ix in 0..40 {
                let want = layer.grid(&layers).unwrap().get(ix, iy).unwrap();
                assert_eq!(fx::pixel_of_cell(px, 40, 30, ix, iy), want, "{layer} ({ix}, {iy})");
            }
        }
        assert!(written.contains(&dir.join(format!("{layer}.yaml"))));
    }
    let geo = std::fs::read(dir.join("geo.pgm")).unwrap();
    let px = fx::pgm_pixels(&geo, 40, 30);
    assert_eq!(px[29 * 40], 255, "cell (0, 0) is the first pixel of the last row");
    assert_eq!(px[0], 100, "cell (0, H-1) is the first pixel of the file");
}

#[test]
fn masks_are_written_as_zero_and_one() {
    let dir = fx::out_dir("masks");
    let layers = fx::layers();
    write_layers(&layers, &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    for name in ["dir_mask", "vel_mask", "blocked"] {
        let bytes = std::fs::read(dir.join(format!("{name}.pgm"))).unwrap();
        let values: BTreeSet<u8> = fx::pgm_pixels(&bytes, 40, 30).iter().copied().collect();
        assert_eq!(values, BTreeSet::from([0, 1]), "{name}");
    }
}

#[test]
fn yaml_has_exactly_the_map_server_keys() {
    let dir = fx::out_dir("yaml");
    write_layers(&fx::layers(), &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    let text = std::fs::read_to_string(dir.join("spat.yaml")).unwrap();
    let doc: serde_yaml::Mapping = serde_yaml::from_str(&text).unwrap();
    let keys: BTreeSet<&str> = doc.keys().map(|k| k.as_str().unwrap()).collect();
    let want = [
        "image",
        "mode",
        "resolution",
        "origin",
        "negate",
        "occupied_thresh",
        "free_thresh",
    ];
    assert_eq!(keys, want.into_iter().collect());
    assert_eq!(doc["image"].as_str(), Some("spat.pgm"));
    assert_eq!(doc["mode"].as_str(), Some("raw"));
    assert_eq!(doc["resolution"].as_f64(), Some(0.1));
    assert_eq!(doc["negate"].as_i64(), Some(0));
    let origin: Vec<f64> = doc["origin"]
        .as_sequence()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(origin, vec![-2.0, -1.5, 0.0]);
    assert!(doc["occupied_thresh"].as_f64().unwrap() > doc["free_thresh"].as_f64().unwrap());
    let parsed: MapYaml = serde_yaml::from_str(&text).unwrap();
    assert_eq!(parsed, MapYaml::new(&fx::spec(), "spat.pgm", MapMode::Raw));
}

#[test]
fn raw_mode_reads_values_up_to_100_and_unknown_above() {
    let yaml = MapYaml::new(&fx::spec(), "x.pgm", MapMode::Raw);
    assert_eq!(yaml.occupancy_of_pixel(0), 0);
    assert_eq!(yaml.occupancy_of_pixel(100), 100);
    assert_eq!(yaml.occupancy_of_pixel(101), -1);
    assert_eq!(yaml.occupancy_of_pixel(255), -1);
}

#[test]
fn all_files_are_listed_and_exist() {
    let dir = fx::out_dir("list");
    let written = write_layers(&fx::layers(), &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap();
    let names: Vec<String> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    for extra in [
        "spat_occupancy.pgm",
        "spat_occupancy.yaml",
        "keepout_mask.pgm",
        "keepout_mask.yaml",
        "keepout_filter_info.yaml",
        "speed_mask.pgm",
        "speed_mask.yaml",
        "speed_filter_info.yaml",
        "speed_percent_mask.pgm",
        "speed_percent_mask.yaml",
        "speed_percent_filter_info.yaml",
        "summary.json",
    ] {
        assert!(names.iter().any(|n| n == extra), "{extra} missing from {names:?}");
    }
    assert_eq!(names.len(), 20 + 12);
    assert!(written.iter().all(|p| p.is_file()));
}

#[test]
fn empty_and_inconsistent_grids_are_errors() {
    let mut layers = fx::layers();
    let empty = GridSpec { width: 0, ..fx::spec() };
    layers.geo = Grid::filled(empty, 100);
    let dir = fx::out_dir("bad");
    let err = write_layers(&layers, &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap_err();
    assert!(matches!(err, ExportError::EmptyGrid { width: 0, height: 30 }), "{err}");

    let mut layers = fx::layers();
    layers.kin = Grid::filled(
        GridSpec {
            width: 41,
            ..fx::spec()
        },
        0,
    );
    let err = write_layers(&layers, &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap_err();
    assert!(matches!(err, ExportError::MismatchedGrid(LayerName::Kin)), "{err}");

    let mut layers = fx::layers();
    let nan = GridSpec {
        resolution: f64::NAN,
        ..fx::spec()
    };
    layers.geo = Grid::filled(nan, 100);
    let err = write_layers(&layers, &fx::frame(0.0, 0.0, 0.0), &fx::program(None), &dir).unwrap_err();
    assert!(err.to_string().contains("resolution"), "{err}");
}

#[test]
fn layer_names_parse_and_explain_mistakes() {
    for &layer in LayerName::ALL {
        assert_eq!(layer.as_str().parse::<LayerName>().unwrap(), layer);
    }
    let err = "spatt".parse::<LayerName>().unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.starts_with("unknown layer `spatt`: expected `geo`, `sem`, `fused`, `dir`, `vel`, `spat`, `kin`"),
        "{msg}"
    );
    assert!(msg.contains("did you mean `spat`?"), "{msg}");
    assert!(!"zzzzzzz"
        .parse::<LayerName>()
        .unwrap_err()
        .to_string()
        .contains("did you mean"));
}
