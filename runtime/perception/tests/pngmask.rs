//! PNG masks: one file per object, a label image with a legend, every colour type and
//! bit depth, and broken files.
#![cfg(feature = "png")]

use perception::pngmask::{decode_png, read_mask_legend, PngMaskError};
use std::path::{Path, PathBuf};

fn encode(width: u32, height: u32, colour: png::ColorType, depth: png::BitDepth, data: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(colour);
    encoder.set_depth(depth);
    if colour == png::ColorType::Indexed {
        encoder.set_palette(vec![0u8; 3 * 16]);
    }
    let mut writer = encoder.write_header().unwrap();
    writer.write_image_data(data).unwrap();
    writer.finish().unwrap();
    out
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("perception-png-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_colour_type_and_depth_gives_the_pixel_values() {
    use png::{BitDepth as D, ColorType as C};
    // 3 x 2 images whose values are 0, 1, 2 / 3, 0, 1 (row-major).
    let want = [0, 1, 2, 3, 0, 1];
    let cases: Vec<(C, D, Vec<u8>)> = vec![
        (C::Grayscale, D::Eight, vec![0, 1, 2, 3, 0, 1]),
        (C::Grayscale, D::Sixteen, vec![0, 0, 0, 1, 0, 2, 0, 3, 0, 0, 0, 1]),
        (C::Grayscale, D::Two, vec![0b0001_1000, 0b1100_0100]),
        (C::Indexed, D::Four, vec![0x01, 0x20, 0x30, 0x10]),
        (
            C::GrayscaleAlpha,
            D::Eight,
            vec![0, 255, 1, 255, 2, 0, 3, 9, 0, 9, 1, 9],
        ),
    ];
    for (colour, depth, data) in cases {
        let image = decode_png(&encode(3, 2, colour, depth, &data), "t.png").unwrap();
        assert_eq!((image.width, image.height), (3, 2));
        assert_eq!(image.values, want, "{colour:?} {depth:?}");
    }
    let rgb = encode(2, 1, C::Rgb, D::Eight, &[0, 0, 0, 0x12, 0x34, 0x56]);
    assert_eq!(decode_png(&rgb, "rgb.png").unwrap().values, [0, 0x12_3456]);
}

#[test]
fn a_label_image_and_single_masks_read_through_a_legend() {
    let dir = scratch("legend");
    // A 4 x 3 label image: 1 = person, 2 = grass.
    let labels = [0, 1, 1, 0, 2, 2, 1, 0, 2, 2, 2, 2];
    std::fs::write(
        dir.join("labels.png"),
        encode(4, 3, png::ColorType::Grayscale, png::BitDepth::Eight, &labels),
    )
    .unwrap();
    let car = [0, 0, 0, 0, 255, 255, 0, 0, 0, 0, 0, 0];
    std::fs::write(
        dir.join("car_0.png"),
        encode(4, 3, png::ColorType::Grayscale, png::BitDepth::Eight, &car),
    )
    .unwrap();
    let legend = dir.join("masks.yaml");
    std::fs::write(
        &legend,
        "masks:\n  - {file: car_0.png, class: car, score: 0.9}\n  - {file: labels.png, value: 1, class: person}\n  - {file: labels.png, value: 2, class: grass}\n",
    )
    .unwrap();
    let detections = read_mask_legend(&legend).unwrap();
    let names: Vec<&str> = detections.iter().map(|d| d.class_name.as_str()).collect();
    assert_eq!(names, ["car", "person", "grass"]);
    assert_eq!(detections[0].score, Some(0.9));
    let pixels = |i: usize| -> Vec<(u32, u32)> {
        let m = &detections[i].mask;
        (0..3)
            .flat_map(|r| (0..4).map(move |c| (c, r)))
            .filter(|&(c, r)| m.get(c, r))
            .collect()
    };
    assert_eq!(pixels(0), [(0, 1), (1, 1)]);
    assert_eq!(pixels(1), [(1, 0), (2, 0), (2, 1)]);
    assert_eq!(pixels(2), [(0, 1), (1, 1), (0, 2), (1, 2), (2, 2), (3, 2)]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn broken_files_and_legends_are_errors() {
    let dir = scratch("broken");
    std::fs::write(dir.join("bad.png"), b"not a png").unwrap();
    let legend = dir.join("masks.yaml");
    std::fs::write(&legend, "masks:\n  - {file: bad.png, class: car}\n").unwrap();
    assert!(matches!(read_mask_legend(&legend), Err(PngMaskError::Decode { .. })));
    std::fs::write(&legend, "masks:\n  - {file: missing.png, class: car}\n").unwrap();
    assert!(matches!(read_mask_legend(&legend), Err(PngMaskError::Io { .. })));
    std::fs::write(&legend, "masks:\n  - {file: a.png, klass: car}\n").unwrap();
    let e = read_mask_legend(&legend).unwrap_err();
    assert!(e.to_string().starts_with("not a mask legend:"), "{e}");
    assert!(matches!(
        read_mask_legend(Path::new("/nonexistent/masks.yaml")),
        Err(PngMaskError::Io { .. })
    ));
    let _ = std::fs::remove_dir_all(&dir);
}
