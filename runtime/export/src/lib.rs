//! Files a robotics user can load: map_server PGM/YAML per layer, the Nav2 occupancy map,
//! Nav2 costmap-filter masks with their filter-info parameters, `summary.json`, and PNG
//! pictures of any layer.
//!
//! Every image follows ROS map_server: the first row of the file is the grid's top row
//! (`iy = H - 1`), so a picture looks like the map seen from above with +y up. The Nav2
//! conventions used here, and the Nav2 source they come from, are listed in
//! `runtime/export/README.md`.
//!
//! [`write_layers`] writes, into one directory (replaced as a whole, see [`fs::replace_dir`],
//! so a reader never sees files of two ticks side by side):
//! - `<layer>.pgm` + `<layer>.yaml` for every [`LayerName`] (raw 8-bit values, `mode: raw`;
//!   boolean masks as 0/1);
//! - `spat_occupancy.pgm/.yaml`: the spatial costmap as an occupancy map (`mode: scale`);
//! - `keepout_mask.pgm/.yaml` + `keepout_filter_info.yaml` (Nav2 keepout filter, type 0);
//! - `speed_mask.pgm/.yaml` + `speed_filter_info.yaml` (Nav2 speed filter, type 2, m/s);
//! - `speed_percent_mask.pgm/.yaml` + `speed_percent_filter_info.yaml` (type 1, percent);
//! - `summary.json` (see [`summary::summary`]).
//!
//! [`plan`] writes the files of a planned path: `path.json`, `path.csv`,
//! `speed_profile.csv`, `plan.png` and `speed_profile.png`.

pub mod colormap;
pub mod draw;
pub mod font;
pub mod fs;
pub mod layer;
pub mod map_yaml;
pub mod nav2;
pub mod pgm;
pub mod plan;
pub mod render;
pub mod speed;
pub mod summary;

pub use layer::LayerName;
pub use render::{render_png, render_png_with_params};
pub use summary::{summary, Summary};

use map_yaml::{MapMode, MapYaml};
use runtime::frame::Frame;
use runtime::grid::GridSpec;
use runtime::output::Layers;
use runtime::program::{Params, Program};
use std::fmt;
use std::path::{Path, PathBuf};

/// Why an export failed.
#[derive(Debug)]
pub enum ExportError {
    /// A file or directory could not be written.
    Io {
        /// The path that failed.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The PNG encoder failed.
    Png {
        /// The image being written.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
    /// The grid has no cell, which no map file can hold.
    EmptyGrid {
        /// Width in cells.
        width: usize,
        /// Height in cells.
        height: usize,
    },
    /// The grid's resolution or origin is not a finite (positive) number.
    BadGeometry(String),
    /// A layer's grid differs from the geometric layer's grid.
    MismatchedGrid(LayerName),
    /// A layer computed on demand (the planning space) was not computed for this tick.
    NotComputed(LayerName),
    /// The program's parameters cannot be encoded (e.g. a non-positive maximum speed).
    BadParams(String),
    /// The picture would be too large to render.
    ImageTooLarge {
        /// Width in pixels.
        width: u64,
        /// Height in pixels.
        height: u64,
    },
    /// `summary.json` could not be serialised.
    Json(String),
    /// A path to draw has more points than a picture shows.
    PathTooLong {
        /// Points given.
        points: usize,
    },
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } => write!(f, "cannot write `{}`: {source}", path.display()),
            Self::Png { path, message } => write!(f, "cannot encode PNG `{}`: {message}", path.display()),
            Self::EmptyGrid { width, height } => {
                write!(
                    f,
                    "the grid is {width} x {height} cells: a map file needs at least one cell"
                )
            }
            Self::BadGeometry(m) => write!(f, "bad grid geometry: {m}"),
            Self::MismatchedGrid(l) => write!(f, "layer `{l}` has a different grid from the geometric layer"),
            Self::NotComputed(l) => write!(
                f,
                "layer `{l}` was not computed for this tick (the planning space needs `Runtime::plan`)"
            ),
            Self::BadParams(m) => write!(f, "cannot encode the program's parameters: {m}"),
            Self::ImageTooLarge { width, height } => {
                write!(f, "a {width} x {height} px picture is too large to render")
            }
            Self::Json(m) => write!(f, "cannot serialise the summary: {m}"),
            Self::PathTooLong { points } => write!(
                f,
                "a path of {points} points is more than a picture shows (at most {})",
                render::MAX_PATH_POINTS
            ),
        }
    }
}

impl std::error::Error for ExportError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// Returns an I/O error tagged with its path.
pub(crate) fn io_error(path: &Path, source: std::io::Error) -> ExportError {
    ExportError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Returns the grid shared by every layer, checked to be non-empty, finite and consistent.
pub fn checked_spec(layers: &Layers) -> Result<GridSpec, ExportError> {
    let spec = *layers.geo.spec();
    if spec.is_empty() {
        return Err(ExportError::EmptyGrid {
            width: spec.width,
            height: spec.height,
        });
    }
    if !(spec.resolution.is_finite() && spec.resolution > 0.0) {
        return Err(ExportError::BadGeometry(format!(
            "resolution {} is not a positive number",
            spec.resolution
        )));
    }
    if !spec.origin.iter().all(|v| v.is_finite()) {
        return Err(ExportError::BadGeometry(format!(
            "origin {:?} is not finite",
            spec.origin
        )));
    }
    match LayerName::ALL
        .iter()
        .find(|l| l.spec(layers).is_some_and(|s| s != &spec))
    {
        Some(l) => Err(ExportError::MismatchedGrid(*l)),
        None => Ok(spec),
    }
}

/// Writes every export file of one tick into `dir` (created if missing) and returns their paths;
/// the parameters are the program's with the frame's overrides.
pub fn write_layers(
    layers: &Layers,
    frame: &Frame,
    program: &Program,
    dir: &Path,
) -> Result<Vec<PathBuf>, ExportError> {
    write_layers_with_params(layers, frame, program, &effective_params(frame, program), dir)
}

/// Writes every export file of one tick with the tick's effective parameters
/// (`Runtime::params()` after the tick, which include configuration overrides such as `--mode`).
pub fn write_layers_with_params(
    layers: &Layers,
    frame: &Frame,
    program: &Program,
    params: &Params,
    dir: &Path,
) -> Result<Vec<PathBuf>, ExportError> {
    let spec = checked_spec(layers)?;
    fs::replace_dir(dir, io_error, |staging| {
        write_set(layers, frame, program, params, &spec, staging, dir)
    })
}

/// Writes every file of [`write_layers_with_params`] into `dir`.
fn write_set(
    layers: &Layers,
    frame: &Frame,
    program: &Program,
    params: &Params,
    spec: &GridSpec,
    dir: &Path,
    read_from: &Path,
) -> Result<Vec<PathBuf>, ExportError> {
    let spec = *spec;
    let mut written = Vec::new();
    for &layer in LayerName::ALL {
        let raw = layer.raw_bytes(layers).ok_or(ExportError::NotComputed(layer))?;
        let bytes = pgm::encode(&spec, &raw)?;
        let yaml = MapYaml::new(&spec, &format!("{layer}.pgm"), MapMode::Raw);
        written.extend(write_map(dir, layer.as_str(), &bytes, &yaml)?);
    }
    written.extend(nav2::write_nav2(layers, program, params, dir, read_from)?);
    let summary = summary::summary(layers, frame, program, params);
    written.push(summary::write_summary(&summary, dir)?);
    Ok(written)
}

/// Returns the program's parameters with the frame's overrides applied.
pub fn effective_params(frame: &Frame, program: &Program) -> Params {
    frame.params.apply(&program.params)
}

/// Writes `<stem>.pgm` and `<stem>.yaml` and returns both paths.
pub(crate) fn write_map(dir: &Path, stem: &str, pgm_bytes: &[u8], yaml: &MapYaml) -> Result<[PathBuf; 2], ExportError> {
    let pgm_path = dir.join(format!("{stem}.pgm"));
    write_file(&pgm_path, pgm_bytes)?;
    let yaml_path = dir.join(format!("{stem}.yaml"));
    write_file(&yaml_path, yaml.to_yaml().as_bytes())?;
    Ok([pgm_path, yaml_path])
}

/// Writes bytes to a file, tagging any error with the path.
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> Result<(), ExportError> {
    fs::write_atomic(path, bytes).map_err(|e| io_error(path, e))
}
