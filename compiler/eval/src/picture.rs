//! One picture per run: the spatial costmap as the robot saw it over the whole world
//! (grey where it never looked), the world's outlines, the human path (white), the
//! executed path (orange), and a red ring where each predicate breach began.

use crate::closed_loop::RunOutput;
use crate::methods::Method;
use crate::score::Score;
use export::colormap::{color_of, Rgb, BLACK, PATH, WHITE};
use export::draw::Canvas;
use export::layer::LayerKind;
use export::render::{write_png, Image};
use sim::scenario::Scenario;
use std::path::Path;

/// Never seen.
const UNSEEN: Rgb = [200, 200, 200];
/// Region outlines.
const REGION: Rgb = [90, 90, 90];
/// Breach rings.
const BREACH: Rgb = [230, 20, 20];
/// The goal.
const GOAL: Rgb = [40, 200, 60];
/// The largest side of a picture, pixels.
const MAX_SIDE: f64 = 900.0;

/// Maps world metres to pixels.
struct View {
    origin: [f64; 2],
    scale: f64,
    height: u32,
}

impl View {
    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        let x = (p[0] - self.origin[0]) * self.scale;
        let y = f64::from(self.height) - (p[1] - self.origin[1]) * self.scale;
        (x, y)
    }
}

/// Renders the picture of a run and writes it to `path` (its folder created).
pub fn write(path: &Path, s: &Scenario, out: &RunOutput, score: &Score, method: &Method) -> Result<(), String> {
    let image = render(s, out, score, method);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    }
    write_png(&image, path).map_err(|e| e.to_string())
}

/// Renders the picture of a run.
pub fn render(s: &Scenario, out: &RunOutput, score: &Score, method: &Method) -> Image {
    let [x0, y0, x1, y1] = s.world.extent;
    let scale = (MAX_SIDE / (x1 - x0).max(y1 - y0)).clamp(5.0, 40.0);
    let (w, h) = (((x1 - x0) * scale).ceil() as u32, ((y1 - y0) * scale).ceil() as u32);
    let view = View {
        origin: [x0, y0],
        scale,
        height: h,
    };
    let mut canvas = Canvas::new(w, h, UNSEEN);
    draw_mosaic(&mut canvas, &view, out);
    draw_world(&mut canvas, &view, s);
    let human: Vec<[f64; 2]> = s.human_path.iter().map(|p| [p[0], p[1]]).collect();
    polyline(&mut canvas, &view, &human, WHITE);
    let executed: Vec<[f64; 2]> = out.samples.iter().map(|p| [p.x, p.y]).collect();
    polyline(&mut canvas, &view, &executed, PATH);
    for outcome in &score.evaluation.outcomes {
        for b in &outcome.breaches {
            canvas.circle(view.px(b.at), 6.0, BREACH);
            canvas.circle(view.px(b.at), 7.0, BREACH);
        }
    }
    canvas.circle(view.px(s.robot.goal), 8.0, GOAL);
    let bfa = score.bfa.map_or("-".to_string(), |b| format!("{:.0}%", b * 100.0));
    let title = format!(
        "{} / {}: {} BFA {bfa}",
        s.id,
        method.name,
        if score.success { "success" } else { "failure" }
    );
    canvas.label(4, 4, &title, 2, WHITE, BLACK);
    Image {
        width: canvas.width,
        height: canvas.height,
        rgb: canvas.rgb,
    }
}

fn draw_mosaic(canvas: &mut Canvas, view: &View, out: &RunOutput) {
    let m = &out.mosaic;
    let r = m.spec.resolution;
    let side = (r * view.scale).ceil() as i64;
    for iy in 0..m.spec.height {
        for ix in 0..m.spec.width {
            let Some(Some(v)) = m.cells.get(iy * m.spec.width + ix) else {
                continue;
            };
            let corner = [m.spec.origin[0] + ix as f64 * r, m.spec.origin[1] + (iy + 1) as f64 * r];
            let (px, py) = view.px(corner);
            // One pixel of overlap, so rounding leaves no gap between cells.
            let (x, y) = (px.floor() as i64, py.floor() as i64);
            canvas.fill_rect(x, y, side + 1, side + 1, color_of(LayerKind::Cost, *v, true));
        }
    }
}

fn draw_world(canvas: &mut Canvas, view: &View, s: &Scenario) {
    for r in &s.world.regions {
        ring(canvas, view, &r.polygon, REGION);
    }
    for wall in &s.world.walls {
        ring(canvas, view, &wall.polygon, BLACK);
    }
    for o in &s.world.objects {
        let colour = if o.traversable { GOAL } else { BLACK };
        ring(canvas, view, &o.aabb().corners(), colour);
    }
}

fn ring(canvas: &mut Canvas, view: &View, points: &[[f64; 2]], colour: Rgb) {
    let mut closed = points.to_vec();
    if let Some(first) = points.first() {
        closed.push(*first);
    }
    polyline(canvas, view, &closed, colour);
}

fn polyline(canvas: &mut Canvas, view: &View, points: &[[f64; 2]], colour: Rgb) {
    for pair in points.windows(2) {
        canvas.line(view.px(pair[0]), view.px(pair[1]), 2, colour);
    }
}
