//! Files of a planned path: `path.json`, `path.csv`, `speed_profile.csv`, the picture of
//! the spatial costmap with the path and the planning space (`plan.png`), the speed
//! profile's plot (`speed_profile.png`) and the plan's entry in `summary.json`.
//!
//! - `path.json`: the runtime's `PlannedPath` (grid, requested goal, whether it was
//!   projected, cells, points, cost, fixed-point cost, length, expansions, cost model)
//!   plus `smoothed`, the smoothed points, when asked for.
//! - `path.csv`: `index,ix,iy,x,y,spat` per cell of the path.
//! - `speed_profile.csv`: `s_m,x,y,limit_mps,speed_mps,source` per path point, `source`
//!   one of `rule`, `robot_default`, `max_speed`.

use crate::colormap::{self, Rgb};
use crate::draw::Canvas;
use crate::layer::LayerName;
use crate::render::{render_image, write_png, Image, Layout};
use crate::{checked_spec, write_file, ExportError};
use runtime::frame::Frame;
use runtime::output::Layers;
use runtime::planner::PlannedPath;
use runtime::profile::SpeedProfile;
use runtime::program::Params;
use runtime::velocity::SpeedSource;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Hatching of cells the planning space blocks (that are not lethal themselves).
const HATCH: Rgb = [20, 20, 20];
/// The speed profile's line.
const SPEED: Rgb = colormap::PATH;
/// The kinematic limit's line.
const LIMIT: Rgb = [120, 180, 255];

/// The plan's entry in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanSummary {
    /// First point of the path, m.
    pub start: Option<[f64; 2]>,
    /// Last point of the path (the goal's cell centre), m.
    pub goal: Option<[f64; 2]>,
    /// The goal as requested, m.
    pub requested_goal: [f64; 2],
    /// Whether the goal was projected onto the rolling window's edge.
    pub goal_projected: bool,
    /// The model's cost.
    pub cost: f64,
    /// The fixed-point cost the search minimised.
    pub cost_fixed: u64,
    /// Length, m.
    pub length_m: f64,
    /// Cells on the path.
    pub cells: usize,
    /// Cells the search expanded.
    pub expansions: usize,
    /// The cost model: neutral cost per metre.
    pub neutral_cost: f64,
    /// The cost model: weight of `C_spat`.
    pub cost_factor: f64,
    /// The planner's inflation radius, m (0: none).
    pub inflation_m: f64,
    /// Cells of the path whose spatial cost is below free space (100): the preferred side.
    pub cells_below_free: usize,
    /// Slowest planned speed before the final stop, m/s.
    pub min_speed_mps: Option<f64>,
    /// Fastest planned speed, m/s.
    pub max_speed_mps: Option<f64>,
}

/// Returns the summary entry of a path and its profile.
pub fn plan_summary(path: &PlannedPath, layers: &Layers, profile: &SpeedProfile) -> PlanSummary {
    let speeds = profile.points.iter().map(|p| p.speed_mps);
    let interior = profile.points.len().saturating_sub(1);
    let moving = profile.points.iter().take(interior).skip(1).map(|p| p.speed_mps);
    PlanSummary {
        start: path.points.first().copied(),
        goal: path.points.last().copied(),
        requested_goal: path.requested_goal,
        goal_projected: path.goal_projected,
        cost: path.cost,
        cost_fixed: path.cost_fixed,
        length_m: path.length_m,
        cells: path.cells.len(),
        expansions: path.expansions,
        neutral_cost: path.neutral_cost,
        cost_factor: path.cost_factor,
        inflation_m: path.inflation_m,
        cells_below_free: path
            .cells
            .iter()
            .filter(|&&[x, y]| layers.spat.get(x, y).is_some_and(|c| c < 100))
            .count(),
        min_speed_mps: moving.reduce(f64::min),
        max_speed_mps: speeds.reduce(f64::max),
    }
}

/// `path.json`: the path and, when given, its smoothed points.
#[derive(Serialize)]
struct PathFile<'a> {
    format: &'static str,
    version: u32,
    #[serde(flatten)]
    path: &'a PlannedPath,
    #[serde(skip_serializing_if = "Option::is_none")]
    smoothed: Option<&'a [[f64; 2]]>,
}

/// Writes `path.json` and `path.csv` into `dir` and returns their paths.
pub fn write_path(
    path: &PlannedPath,
    smoothed: Option<&[[f64; 2]]>,
    layers: &Layers,
    dir: &Path,
) -> Result<Vec<PathBuf>, ExportError> {
    let file = PathFile {
        format: "normnav-path",
        version: 1,
        path,
        smoothed,
    };
    let json = serde_json::to_string_pretty(&file).map_err(|e| ExportError::Json(e.to_string()))? + "\n";
    let json_path = dir.join("path.json");
    write_file(&json_path, json.as_bytes())?;
    let mut csv = String::from("index,ix,iy,x,y,spat\n");
    for (i, (&[ix, iy], &[x, y])) in path.cells.iter().zip(&path.points).enumerate() {
        let spat = layers.spat.get(ix, iy).map_or(String::new(), |c| c.to_string());
        // Writing to a String cannot fail.
        let _ = writeln!(csv, "{i},{ix},{iy},{x},{y},{spat}");
    }
    let csv_path = dir.join("path.csv");
    write_file(&csv_path, csv.as_bytes())?;
    Ok(vec![json_path, csv_path])
}

/// Writes `speed_profile.csv` into `dir` and returns its path.
pub fn write_profile_csv(profile: &SpeedProfile, dir: &Path) -> Result<PathBuf, ExportError> {
    let mut csv = String::from("s_m,x,y,limit_mps,speed_mps,source\n");
    for p in &profile.points {
        let source = match p.source {
            SpeedSource::Rule { .. } => "rule",
            SpeedSource::RobotDefault { .. } => "robot_default",
            SpeedSource::MaxSpeed => "max_speed",
        };
        let _ = writeln!(
            csv,
            "{:.4},{},{},{},{},{source}",
            p.s_m, p.x, p.y, p.limit_mps, p.speed_mps
        );
    }
    let out = dir.join("speed_profile.csv");
    write_file(&out, csv.as_bytes())?;
    Ok(out)
}

/// Writes `plan.png`: the spatial costmap with the path (and the smoothed path, thinner,
/// in white) and the planning space's blocked cells hatched.
pub fn render_plan_png(
    layers: &Layers,
    frame: &Frame,
    params: &Params,
    path: &PlannedPath,
    smoothed: Option<&[[f64; 2]]>,
    out: &Path,
) -> Result<(), ExportError> {
    let spec = checked_spec(layers)?;
    let blocked = layers
        .blocked
        .as_ref()
        .ok_or(ExportError::NotComputed(LayerName::Blocked))?;
    let image = render_image(LayerName::Spat, layers, frame, params, Some(&path.points))?;
    let layout = Layout::for_spec(&spec)?;
    let mut canvas = Canvas {
        width: image.width,
        height: image.height,
        rgb: image.rgb,
    };
    let s = i64::from(layout.scale);
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let hatched = blocked.get(ix, iy) == Some(true) && layers.spat.get(ix, iy) != Some(255);
            if let (true, Some((cx, cy))) = (hatched, layout.cell_pixel(ix, iy)) {
                let (x0, y0) = (i64::from(cx) - s / 2, i64::from(cy) - s / 2);
                hatch(&mut canvas, x0, y0, s);
            }
        }
    }
    if let Some(points) = smoothed {
        let px: Vec<(f64, f64)> = points.iter().map(|&[x, y]| layout.world_pixel(x, y)).collect();
        for pair in px.windows(2) {
            if let [a, b] = pair {
                canvas.line(*a, *b, 1, colormap::WHITE);
            }
        }
    }
    let x = i64::from(layout.map_width) + 12;
    let y = i64::from(canvas.height) - 60;
    canvas.fill_rect(x, y, 24, 14, colormap::WHITE);
    hatch(&mut canvas, x, y, 14);
    canvas.text(x + 32, y, "blocked (radius)", 2, colormap::WHITE);
    let summary = format!("cost {:.1}, {:.2} m", path.cost, path.length_m);
    canvas.text(x, y + 24, &summary, 2, colormap::WHITE);
    write_png(
        &Image {
            width: canvas.width,
            height: canvas.height,
            rgb: canvas.rgb,
        },
        out,
    )
}

/// Hatches an `s x s` block with diagonal lines.
fn hatch(canvas: &mut Canvas, x0: i64, y0: i64, s: i64) {
    for dy in 0..s {
        for dx in 0..s {
            if (dx + dy) % 4 == 0 {
                canvas.set(x0 + dx, y0 + dy, HATCH);
            }
        }
    }
}

/// Plot size, pixels.
const PLOT_W: u32 = 900;
const PLOT_H: u32 = 420;
const MARGIN: i64 = 60;

/// Writes `speed_profile.png`: speed against distance along the path, the kinematic
/// limit of each cell in blue and the planned speed in orange.
pub fn render_profile_png(profile: &SpeedProfile, out: &Path) -> Result<(), ExportError> {
    let mut canvas = Canvas::new(PLOT_W, PLOT_H, colormap::PANEL);
    let length = profile.points.last().map_or(0.0, |p| p.s_m).max(1e-6);
    let top = profile
        .points
        .iter()
        .map(|p| p.limit_mps.max(p.speed_mps))
        .fold(0.1, f64::max)
        * 1.1;
    let (w, h) = (
        f64::from(PLOT_W) - 2.0 * MARGIN as f64,
        f64::from(PLOT_H) - 2.0 * MARGIN as f64,
    );
    let at = |s: f64, v: f64| (MARGIN as f64 + s / length * w, MARGIN as f64 + h - v / top * h);
    canvas.line(at(0.0, 0.0), at(length, 0.0), 1, colormap::WHITE);
    canvas.line(at(0.0, 0.0), at(0.0, top), 1, colormap::WHITE);
    for (pick, colour) in [(0usize, LIMIT), (1, SPEED)] {
        let value = |p: &runtime::profile::ProfilePoint| if pick == 0 { p.limit_mps } else { p.speed_mps };
        for pair in profile.points.windows(2) {
            if let [a, b] = pair {
                canvas.line(at(a.s_m, value(a)), at(b.s_m, value(b)), 2, colour);
            }
        }
    }
    canvas.text(
        MARGIN,
        16,
        "speed profile (m/s against m along the path)",
        2,
        colormap::WHITE,
    );
    canvas.text(
        MARGIN,
        i64::from(PLOT_H) - 40,
        &format!("0 m .. {length:.2} m"),
        2,
        colormap::WHITE,
    );
    canvas.text(8, MARGIN - 8, &format!("{top:.2}"), 1, colormap::WHITE);
    let legend_x = i64::from(PLOT_W) - 300;
    canvas.fill_rect(legend_x, 40, 24, 3, LIMIT);
    canvas.text(legend_x + 32, 34, "limit of the cell", 2, colormap::WHITE);
    canvas.fill_rect(legend_x, 62, 24, 3, SPEED);
    canvas.text(legend_x + 32, 56, "planned speed", 2, colormap::WHITE);
    write_png(
        &Image {
            width: canvas.width,
            height: canvas.height,
            rgb: canvas.rgb,
        },
        out,
    )
}
