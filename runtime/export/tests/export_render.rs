//! PNG pictures: size, +y up, lethal and "no rule" colours, the robot marker, the path.

mod export_common;

use export::colormap;
use export::render::{render_png, Layout};
use export::LayerName;
use export_common as fx;
use std::path::Path;

/// Returns (width, height, RGB bytes) of a PNG file, decoded with the png crate.
fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

fn rgb(buf: &[u8], width: u32, (x, y): (u32, u32)) -> [u8; 3] {
    let i = ((y * width + x) * 3) as usize;
    [buf[i], buf[i + 1], buf[i + 2]]
}

fn render(layer: LayerName, path: Option<&[[f64; 2]]>, name: &str) -> (Layout, Vec<u8>) {
    let dir = fx::out_dir(name);
    let out = dir.join(format!("{layer}.png"));
    render_png(
        layer,
        &fx::layers(),
        &fx::frame(-1.0, -0.6, 0.8),
        &fx::program(None),
        path,
        &out,
    )
    .unwrap();
    let (w, h, buf) = decode(&out);
    let layout = Layout::for_spec(&fx::spec()).unwrap();
    assert_eq!((w, h), (layout.width, layout.height));
    (layout, buf)
}

#[test]
fn spatial_picture_has_the_size_the_colours_and_the_robot() {
    let path = [[-1.0, -0.6], [-0.2, -1.2], [1.9, -1.2]];
    let (layout, buf) = render(LayerName::Spat, Some(&path), "spat");
    assert_eq!(layout.scale, 15, "40 cells upscaled to 600 px");
    assert_eq!((layout.map_width, layout.map_height), (600, 450));
    assert!(layout.width > layout.map_width, "legend to the right");
    // Cell (0, 0) holds a LiDAR obstacle: lethal, drawn at the bottom-left (+y up).
    let (x, y) = layout.cell_pixel(0, 0).unwrap();
    assert_eq!(y, 450 - 8, "cell (0, 0) is in the bottom row of the map");
    assert_eq!(rgb(&buf, layout.width, (x, y)), colormap::LETHAL);
    // Free space is viridis at 100 / 254.
    let free = layout.cell_pixel(20, 27).unwrap();
    assert_eq!(rgb(&buf, layout.width, free), colormap::viridis(100.0 / 254.0));
    // The robot marker sits on the pose.
    let (rx, ry) = layout.world_pixel(-1.0, -0.6);
    assert_eq!(rgb(&buf, layout.width, (rx as u32, ry as u32)), colormap::ROBOT);
    // The path passes through (1.9, -1.2) at its end; its middle segment is orange.
    let (px, py) = layout.world_pixel(1.0, -1.2);
    assert_eq!(
        rgb(&buf, layout.width, (px.round() as u32, py.round() as u32)),
        colormap::PATH
    );
}

#[test]
fn directional_picture_marks_cells_without_a_side_rule() {
    let (layout, buf) = render(LayerName::Dir, None, "dir");
    let outside = layout.cell_pixel(30, 3).unwrap();
    assert_eq!(rgb(&buf, layout.width, outside), colormap::NO_RULE);
    let (ix, iy) = fx::spec().cell_of(nalgebra::Point2::new(1.75, 0.75)).unwrap();
    let inside = layout.cell_pixel(ix, iy).unwrap();
    assert_eq!(
        rgb(&buf, layout.width, inside),
        colormap::viridis(0.0),
        "preferred edge: cost 0"
    );
}

#[test]
fn every_layer_renders() {
    for &layer in LayerName::ALL {
        let (layout, buf) = render(layer, None, &format!("all-{layer}"));
        assert_eq!(buf.len() as u32, layout.width * layout.height * 3);
    }
}

#[test]
fn semantic_and_mask_pictures_use_their_categorical_colours() {
    let (layout, buf) = render(LayerName::Sem, None, "sem");
    let (ix, iy) = fx::spec().cell_of(nalgebra::Point2::new(1.0, 0.0)).unwrap();
    assert_eq!(
        rgb(&buf, layout.width, layout.cell_pixel(ix, iy).unwrap()),
        colormap::LETHAL
    );
    let (layout, buf) = render(LayerName::VelMask, None, "velmask");
    let (ix, iy) = fx::spec().cell_of(nalgebra::Point2::new(-1.0, 0.5)).unwrap();
    assert_eq!(
        rgb(&buf, layout.width, layout.cell_pixel(ix, iy).unwrap()),
        colormap::MASK_SET
    );
}

#[test]
fn large_grids_are_not_upscaled_and_huge_ones_are_refused() {
    let big = runtime::GridSpec {
        resolution: 0.05,
        width: 800,
        height: 800,
        origin: [0.0, 0.0],
    };
    assert_eq!(Layout::for_spec(&big).unwrap().scale, 1);
    let huge = runtime::GridSpec {
        width: 20_000,
        height: 20_000,
        ..big
    };
    assert!(Layout::for_spec(&huge).is_err());
}
