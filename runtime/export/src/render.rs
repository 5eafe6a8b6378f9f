//! PNG pictures of a layer: colour map, legend (colour bar with values, layer name, scale
//! in metres), object boxes with their class, the robot pose and an optional path.
//!
//! The map is drawn with +y up (the top row of pixels is the grid's highest `iy`), each
//! cell as an `s x s` block with `s` chosen so the map is at least 600 px on its longer
//! side. The legend panel sits to the right of the map.

use crate::colormap::{self, Rgb};
use crate::draw::Canvas;
use crate::font;
use crate::layer::{LayerGrid, LayerKind, LayerName};
use crate::{checked_spec, io_error, ExportError};
use runtime::frame::{Frame, Pose};
use runtime::grid::GridSpec;
use runtime::output::{Layers, ObjectReport, TraversabilitySource};
use runtime::program::{Mode, Params, Program};
use std::path::Path;

/// The map's longer side is upscaled to at least this many pixels.
pub const MIN_MAP_PX: usize = 600;
/// The most points a path to draw may have: a plan over the largest grid has a few
/// thousand, and every point costs a line to draw.
pub const MAX_PATH_POINTS: usize = 100_000;

/// Width of the legend panel in pixels.
pub const PANEL_W: u32 = 290;
/// Height of the canvas at least (the legend needs it).
pub const MIN_HEIGHT: u32 = 600;
/// Largest picture rendered, in pixels.
pub const MAX_PIXELS: u64 = 64 * 1024 * 1024;

/// Where the map lies in the picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// Pixels per cell along each axis.
    pub scale: u32,
    /// Map width in pixels.
    pub map_width: u32,
    /// Map height in pixels.
    pub map_height: u32,
    /// Picture width in pixels (map and legend).
    pub width: u32,
    /// Picture height in pixels.
    pub height: u32,
    spec: GridSpec,
}

impl Layout {
    /// Returns the layout of a grid's picture, or an error when it would be too large.
    pub fn for_spec(spec: &GridSpec) -> Result<Self, ExportError> {
        let longest = spec.width.max(spec.height).max(1);
        let scale = MIN_MAP_PX.div_ceil(longest).max(1) as u64;
        let (mw, mh) = (spec.width as u64 * scale, spec.height as u64 * scale);
        let (w, h) = (mw + u64::from(PANEL_W), mh.max(u64::from(MIN_HEIGHT)));
        if w.saturating_mul(h) > MAX_PIXELS {
            return Err(ExportError::ImageTooLarge { width: w, height: h });
        }
        Ok(Self {
            scale: scale as u32,
            map_width: mw as u32,
            map_height: mh as u32,
            width: w as u32,
            height: h as u32,
            spec: *spec,
        })
    }

    /// Returns the pixel at the centre of a cell (`x` right, `y` down), or `None` outside the grid.
    pub fn cell_pixel(&self, ix: usize, iy: usize) -> Option<(u32, u32)> {
        let (w, h) = (self.spec.width, self.spec.height);
        (ix < w && iy < h).then(|| {
            let s = self.scale;
            (ix as u32 * s + s / 2, (h - 1 - iy) as u32 * s + s / 2)
        })
    }

    /// Returns the (fractional) pixel position of a point in the grid frame.
    pub fn world_pixel(&self, x: f64, y: f64) -> (f64, f64) {
        let (r, s) = (self.spec.resolution, f64::from(self.scale));
        let [x0, y0] = self.spec.origin;
        let px = (x - x0) / r * s;
        let py = f64::from(self.map_height) - (y - y0) / r * s;
        (px, py)
    }

    /// Returns a length in metres as pixels.
    fn metres(&self, m: f64) -> f64 {
        m / self.spec.resolution * f64::from(self.scale)
    }
}

/// An RGB picture, row-major from the top row.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 3` bytes.
    pub rgb: Vec<u8>,
}

/// Writes a PNG picture of one layer to `out` (parameters: the program's with the frame's overrides).
pub fn render_png(
    layer: LayerName,
    layers: &Layers,
    frame: &Frame,
    program: &Program,
    path: Option<&[[f64; 2]]>,
    out: &Path,
) -> Result<(), ExportError> {
    let params = crate::effective_params(frame, program);
    render_png_with_params(layer, layers, frame, &params, path, out)
}

/// Writes a PNG picture of one layer with the tick's effective parameters (`Runtime::params()`).
pub fn render_png_with_params(
    layer: LayerName,
    layers: &Layers,
    frame: &Frame,
    params: &Params,
    path: Option<&[[f64; 2]]>,
    out: &Path,
) -> Result<(), ExportError> {
    let image = render_image(layer, layers, frame, params, path)?;
    write_png(&image, out)
}

/// Returns the picture of one layer.
pub fn render_image(
    layer: LayerName,
    layers: &Layers,
    frame: &Frame,
    params: &Params,
    path: Option<&[[f64; 2]]>,
) -> Result<Image, ExportError> {
    let spec = checked_spec(layers)?;
    if let Some(points) = path.map(<[[f64; 2]]>::len).filter(|n| *n > MAX_PATH_POINTS) {
        return Err(ExportError::PathTooLong { points });
    }
    let grid = layer.grid(layers).ok_or(ExportError::NotComputed(layer))?;
    let layout = Layout::for_spec(&spec)?;
    let mut canvas = Canvas::new(layout.width, layout.height, colormap::PANEL);
    draw_cells(&mut canvas, &layout, layer, grid, layers);
    if let Some(points) = path {
        draw_path(&mut canvas, &layout, points);
    }
    let boxes: Vec<_> = layers
        .objects
        .iter()
        .filter_map(|o| draw_object(&mut canvas, &layout, o))
        .collect();
    let mut placed = Vec::with_capacity(boxes.len());
    for (object, at) in layers.objects.iter().zip(boxes) {
        draw_label(&mut canvas, &layout, object, at, &mut placed);
    }
    draw_robot(&mut canvas, &layout, &frame.robot, params.robot_radius_m);
    draw_legend(&mut canvas, &layout, layer, params, path.is_some());
    Ok(Image {
        width: canvas.width,
        height: canvas.height,
        rgb: canvas.rgb,
    })
}

/// Encodes a picture as an 8-bit RGB PNG file.
pub fn write_png(image: &Image, out: &Path) -> Result<(), ExportError> {
    let bytes = encode_png(image, out)?;
    crate::fs::write_atomic(out, &bytes).map_err(|e| io_error(out, e))
}

/// Encodes a picture as PNG bytes (`out` names it in errors).
fn encode_png(image: &Image, out: &Path) -> Result<Vec<u8>, ExportError> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, image.width, image.height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let png_error = |e: png::EncodingError| ExportError::Png {
        path: out.to_path_buf(),
        message: e.to_string(),
    };
    let mut writer = encoder.write_header().map_err(png_error)?;
    writer.write_image_data(&image.rgb).map_err(png_error)?;
    writer.finish().map_err(png_error)?;
    Ok(bytes)
}

/// Paints every cell as a block of its colour.
fn draw_cells(canvas: &mut Canvas, layout: &Layout, layer: LayerName, grid: LayerGrid<'_>, layers: &Layers) {
    let mask = layer.rule_mask(layers);
    let s = i64::from(layout.scale);
    let (w, h) = (layout.spec.width, layout.spec.height);
    for iy in 0..h {
        for ix in 0..w {
            // The layout is the layer's own grid, so every cell is in it.
            let Some(value) = grid.get(ix, iy) else { continue };
            let ruled = mask.is_none_or(|m| m.get(ix, iy) == Some(true));
            let c = colormap::color_of(layer.kind(), value, ruled);
            canvas.fill_rect(ix as i64 * s, (h - 1 - iy) as i64 * s, s, s, c);
        }
    }
}

/// Outlines an object's box (white between black) and writes its class and traversability above it.
fn draw_object(canvas: &mut Canvas, layout: &Layout, object: &ObjectReport) -> Option<PixelRect> {
    let [xmin, ymin, xmax, ymax] = object.bbox;
    let (x0, y0) = layout.world_pixel(xmin.min(xmax), ymin.max(ymax));
    let (x1, y1) = layout.world_pixel(xmin.max(xmax), ymin.min(ymax));
    if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) {
        return None;
    }
    let (x, y) = (x0.round() as i64, y0.round() as i64);
    let (w, h) = (((x1 - x0).round() as i64).max(1), ((y1 - y0).round() as i64).max(1));
    canvas.rect_outline(x - 2, y - 2, w + 4, h + 4, 5, colormap::BLACK);
    canvas.rect_outline(x - 1, y - 1, w + 2, h + 2, 3, colormap::WHITE);
    Some(PixelRect { x, y, w, h })
}

/// A rectangle of pixels: left, top, width, height.
#[derive(Debug, Clone, Copy)]
struct PixelRect {
    x: i64,
    y: i64,
    w: i64,
    h: i64,
}

impl PixelRect {
    fn overlaps(&self, o: &PixelRect) -> bool {
        self.x < o.x + o.w && o.x < self.x + self.w && self.y < o.y + o.h && o.y < self.y + self.h
    }
}

/// Writes an object's class and traversability above its box (or below, or lower still,
/// where labels already drawn are in the way), kept on the map.
fn draw_label(canvas: &mut Canvas, layout: &Layout, object: &ObjectReport, at: PixelRect, placed: &mut Vec<PixelRect>) {
    let pass = if object.traversable { "passable" } else { "not passable" };
    let why = match object.source {
        TraversabilitySource::Stated => "stated",
        TraversabilitySource::Inferred => "from LiDAR",
        TraversabilitySource::Kind => "by its kind",
        TraversabilitySource::NoRule => "no rule",
    };
    let text = format!("{} ({pass}, {why})", object.class);
    let th = 2 * i64::from(font::GLYPH_H) + 4;
    let tw = 2 * i64::from(font::ADVANCE) * text.chars().count() as i64;
    let tx = at.x.min(i64::from(layout.map_width) - tw - 2).max(0);
    let max_y = i64::from(layout.map_height) - th;
    let candidates = [at.y - th - 4, at.y + at.h + 6]
        .into_iter()
        .chain((0..8).map(|k| at.y + at.h + 6 + (k + 1) * th))
        .filter(|&ty| (0..=max_y).contains(&ty));
    let fits = |ty: i64| {
        let r = PixelRect {
            x: tx,
            y: ty,
            w: tw,
            h: th,
        };
        !placed.iter().any(|p| p.overlaps(&r))
    };
    let ty = candidates
        .clone()
        .find(|&ty| fits(ty))
        .or_else(|| candidates.clone().next())
        .unwrap_or(0);
    placed.push(PixelRect {
        x: tx,
        y: ty,
        w: tw,
        h: th,
    });
    canvas.label(tx, ty + 2, &text, 2, colormap::WHITE, colormap::BLACK);
}

/// Draws the path as an orange polyline with a black border.
fn draw_path(canvas: &mut Canvas, layout: &Layout, points: &[[f64; 2]]) {
    let px: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.iter().all(|v| v.is_finite()))
        .map(|&[x, y]| layout.world_pixel(x, y))
        .collect();
    for (t, c) in [(5, colormap::BLACK), (3, colormap::PATH)] {
        for pair in px.windows(2) {
            if let [a, b] = pair {
                canvas.line(*a, *b, t, c);
            }
        }
    }
}

/// Draws the robot as a magenta triangle pointing along its yaw, inside a circle of its radius.
fn draw_robot(canvas: &mut Canvas, layout: &Layout, pose: &Pose, radius_m: f64) {
    if !(pose.x.is_finite() && pose.y.is_finite() && pose.yaw.is_finite()) {
        return;
    }
    let c = layout.world_pixel(pose.x, pose.y);
    let r = layout.metres(radius_m.max(0.0));
    let len = (1.6 * r).max(24.0);
    let (dx, dy) = (pose.yaw.cos(), -pose.yaw.sin());
    let at = |along: f64, across: f64| (c.0 + dx * along - dy * across, c.1 + dy * along + dx * across);
    let tri = [
        at(0.6 * len, 0.0),
        at(-0.4 * len, 0.35 * len),
        at(-0.4 * len, -0.35 * len),
    ];
    let [a, b, d] = tri;
    for (p, q) in [(a, b), (b, d), (d, a)] {
        canvas.line(p, q, 3, colormap::BLACK);
    }
    canvas.fill_triangle(tri, colormap::ROBOT);
    if r >= 3.0 {
        canvas.circle(c, r, colormap::ROBOT);
    }
}

/// Draws the legend panel: title, colour key, overlay key, scale bar and grid facts.
fn draw_legend(canvas: &mut Canvas, layout: &Layout, layer: LayerName, params: &Params, has_path: bool) {
    let x = i64::from(layout.map_width) + 12;
    canvas.text(x, 12, layer.as_str(), 3, colormap::WHITE);
    canvas.text(x, 42, layer.description(), 2, colormap::WHITE);
    let mut y = 70;
    y = match layer.kind() {
        LayerKind::Cost => cost_key(canvas, x, y, layer == LayerName::Dir),
        LayerKind::Speed => speed_key(canvas, x, y, params),
        LayerKind::Semantic => swatches(canvas, x, y, &SEMANTIC_KEY),
        LayerKind::Mask => swatches(canvas, x, y, &MASK_KEY),
    };
    y = overlay_key(canvas, x, y + 12, has_path);
    y = scale_bar(canvas, layout, x, y + 12);
    let spec = &layout.spec;
    let facts = format!("{} x {} cells, {} m", spec.width, spec.height, spec.resolution);
    canvas.text(x, y + 8, &facts, 1, colormap::WHITE);
    let mode = params.mode.word();
    canvas.text(x, y + 20, &format!("+y up, +x right; mode {mode}"), 1, colormap::WHITE);
    if params.mode == Mode::Paper {
        canvas.text(x, y + 36, "PAPER MODE (experiment)", 2, colormap::LETHAL);
        canvas.text(x, y + 56, "people may read as passable", 1, colormap::LETHAL);
    }
}

/// Semantic legend entries.
const SEMANTIC_KEY: [(Rgb, &str); 3] = [
    (colormap::EMPTY, "0 geometry"),
    (colormap::FORCED_FREE, "1 forced free"),
    (colormap::LETHAL, "2 forced lethal"),
];

/// Mask legend entries.
const MASK_KEY: [(Rgb, &str); 2] = [(colormap::MASK_SET, "1 set"), (colormap::EMPTY, "0 not set")];

/// Draws colour swatches with labels, one per line; returns the y below them.
fn swatches(canvas: &mut Canvas, x: i64, y: i64, key: &[(Rgb, &str)]) -> i64 {
    let mut y = y;
    for (c, text) in key {
        canvas.fill_rect(x - 1, y - 1, 26, 16, colormap::WHITE);
        canvas.fill_rect(x, y, 24, 14, *c);
        canvas.text(x + 32, y, text, 2, colormap::WHITE);
        y += 22;
    }
    y
}

/// Draws a vertical viridis bar over `lo..=hi` (top = `hi`), one pixel per value.
fn colour_bar(canvas: &mut Canvas, x: i64, y: i64, hi: u8, kind: LayerKind) {
    canvas.fill_rect(x - 1, y - 1, 26, i64::from(hi) + 3, colormap::WHITE);
    for v in 0..=hi {
        let c = colormap::color_of(kind, v, true);
        canvas.fill_rect(x, y + i64::from(hi - v), 24, 1, c);
    }
}

/// Draws a tick and its label at value `v` of a bar whose top is value `hi`.
fn tick(canvas: &mut Canvas, x: i64, y: i64, hi: u8, v: u8, text: &str) {
    let ty = y + i64::from(hi.saturating_sub(v));
    canvas.fill_rect(x + 24, ty, 6, 1, colormap::WHITE);
    canvas.text(x + 34, ty - 7, text, 2, colormap::WHITE);
}

/// Draws the key of a cost layer: bar 0..254, lethal swatch, and "no rule" for `dir`.
fn cost_key(canvas: &mut Canvas, x: i64, y: i64, no_rule: bool) -> i64 {
    colour_bar(canvas, x, y, 254, LayerKind::Cost);
    for v in [0u8, 50, 100, 150, 200, 254] {
        let text = if v == 100 {
            "100 free".to_string()
        } else {
            v.to_string()
        };
        tick(canvas, x, y, 254, v, &text);
    }
    let mut key = vec![(colormap::LETHAL, "255 lethal")];
    if no_rule {
        key.push((colormap::NO_RULE, "no side rule"));
    }
    swatches(canvas, x, y + 266, &key)
}

/// Draws the key of a speed layer: bar 0..255 with the three classes and "no rule".
fn speed_key(canvas: &mut Canvas, x: i64, y: i64, params: &Params) -> i64 {
    colour_bar(canvas, x, y, 255, LayerKind::Speed);
    let mid = ((params.c_min + params.c_max) / 2.0).floor();
    let classes = [(params.c_min, "slow"), (mid, "normal"), (params.c_max, "fast")];
    let speeds = [params.speed_slow_mps, params.speed_normal_mps, params.speed_fast_mps];
    for ((v, name), mps) in classes.iter().zip(speeds) {
        let v = v.clamp(0.0, 255.0) as u8;
        tick(canvas, x, y, 255, v, &format!("{v} {name} {mps} m/s"));
    }
    swatches(canvas, x, y + 266, &[(colormap::NO_RULE, "no speed rule")])
}

/// Draws the key of the overlays (robot, object boxes, path); returns the y below it.
fn overlay_key(canvas: &mut Canvas, x: i64, y: i64, has_path: bool) -> i64 {
    canvas.fill_triangle(
        [(x, y + 14), (x + 24, y + 7), (x, y)].map(|(a, b)| (a as f64, b as f64)),
        colormap::ROBOT,
    );
    canvas.text(x + 32, y, "robot", 2, colormap::WHITE);
    canvas.rect_outline(x, y + 22, 24, 14, 2, colormap::WHITE);
    canvas.text(x + 32, y + 22, "object box", 2, colormap::WHITE);
    if !has_path {
        return y + 44;
    }
    canvas.fill_rect(x, y + 50, 24, 3, colormap::PATH);
    canvas.text(x + 32, y + 44, "path", 2, colormap::WHITE);
    y + 66
}

/// Draws a scale bar of a round length in metres; returns the y below it.
fn scale_bar(canvas: &mut Canvas, layout: &Layout, x: i64, y: i64) -> i64 {
    let metres = nice_length(|m| layout.metres(m) <= 200.0);
    let px = layout.metres(metres).round() as i64;
    canvas.fill_rect(x, y + 6, px.max(1), 4, colormap::WHITE);
    canvas.fill_rect(x, y, 2, 16, colormap::WHITE);
    canvas.fill_rect(x + px.max(1) - 2, y, 2, 16, colormap::WHITE);
    canvas.text(x, y + 22, &format_metres(metres), 2, colormap::WHITE);
    y + 40
}

/// Returns the largest of 1, 2, 5 times a power of ten (0.001 m .. 10 km) that fits.
fn nice_length(fits: impl Fn(f64) -> bool) -> f64 {
    let all =
        (-3i32..=4).flat_map(|k| [1.0, 2.0, 5.0].map(|m| if k < 0 { m / 10f64.powi(-k) } else { m * 10f64.powi(k) }));
    all.filter(|&m| fits(m)).last().unwrap_or(0.001)
}

/// Returns a length as text: centimetres below a metre, else metres.
fn format_metres(m: f64) -> String {
    if m < 1.0 {
        format!("{} cm", (m * 100.0 * 10.0).round() / 10.0)
    } else {
        format!("{m} m")
    }
}
