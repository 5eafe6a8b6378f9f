//! Nav2 files: the spatial costmap as an occupancy map for the StaticLayer, and
//! costmap-filter masks (keepout, speed) with the parameters `costmap_filter_info_server`
//! serves beside them.
//!
//! All three masks and the occupancy map are written in map_server `mode: scale` with
//! `occupied_thresh: 1.0`, `free_thresh: 0.0`, `negate: 0` (as the Nav2 speed-mask demo does),
//! so map_server's value is `rint((1 - pixel / 255) * 100)`: an occupancy value `o` is
//! written as the pixel `255 - round(o * 2.55)` and reads back exactly. No cell is unknown
//! (scale mode marks unknown only with transparent pixels, which PGM cannot hold).

use crate::map_yaml::{float, MapMode, MapYaml};
use crate::{io_error, speed, write_file, write_map, ExportError};
use runtime::grid::GridSpec;
use runtime::output::Layers;
use runtime::program::{Params, Program};
use std::path::{Path, PathBuf};

/// Occupancy value of a lethal spatial cell.
pub const OCCUPANCY_LETHAL: u8 = 100;
/// Highest occupancy value of a non-lethal spatial cell (99 is "inscribed" in recent Nav2).
pub const OCCUPANCY_MAX_NON_LETHAL: u8 = 98;

/// Returns the occupancy value (0..=100) of a spatial cost: 255 is 100, else `round(c * 98 / 254)`.
pub fn occupancy_of_cost(cost: u8) -> u8 {
    if cost == 255 {
        OCCUPANCY_LETHAL
    } else {
        let o = (f64::from(cost) * f64::from(OCCUPANCY_MAX_NON_LETHAL) / 254.0).round();
        o.clamp(0.0, f64::from(OCCUPANCY_MAX_NON_LETHAL)) as u8
    }
}

/// Returns the scale-mode pixel (thresholds 1.0 / 0.0, negate 0) that map_server reads as `occupancy`.
pub fn scale_pixel(occupancy: u8) -> u8 {
    let o = f64::from(occupancy.min(100));
    255 - (o * 2.55).round().clamp(0.0, 255.0) as u8
}

/// Returns the cost Nav2's StaticLayer gives an occupancy value with `trinary_costmap: false`
/// and the default `lethal_cost_threshold: 100`, `unknown_cost_value: 255`,
/// `inscribed_obstacle_cost_value: 99`, `track_unknown_space: true` (-1 is 255, no information).
pub fn static_layer_cost(occupancy: i8) -> u8 {
    let value = occupancy as u8;
    match value {
        255 => 255,
        99 => 253,
        v if v >= 100 => 254,
        v => (f64::from(v) / 100.0 * 254.0) as u8,
    }
}

/// Returns the cost a filter mask cell has once Nav2 turns the mask into a `Costmap2D`
/// (`round(o * 254 / 100)`, -1 is 255): the keepout filter raises the master cost to it.
pub fn mask_cost(occupancy: i8) -> u8 {
    if occupancy < 0 {
        255
    } else {
        (f64::from(occupancy.min(100)) * 254.0 / 100.0).round() as u8
    }
}

/// The costmap-filter type Nav2 reads from `CostmapFilterInfo.type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterType {
    /// Keepout filter (type 0).
    Keepout,
    /// Speed filter, limit in percent of the maximum speed (type 1).
    SpeedPercent,
    /// Speed filter, limit in m/s (type 2).
    SpeedAbsolute,
}

impl FilterType {
    /// Returns the `type` parameter value.
    pub fn code(self) -> u8 {
        match self {
            Self::Keepout => 0,
            Self::SpeedPercent => 1,
            Self::SpeedAbsolute => 2,
        }
    }
}

/// How a filter mask value maps to a quantity: `base + multiplier * value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterInfo {
    /// Filter type.
    pub filter_type: FilterType,
    /// `base` parameter.
    pub base: f64,
    /// `multiplier` parameter.
    pub multiplier: f64,
}

impl FilterInfo {
    /// Returns the keepout filter info (Nav2 requires base 0 and multiplier 1).
    pub fn keepout() -> Self {
        Self {
            filter_type: FilterType::Keepout,
            base: 0.0,
            multiplier: 1.0,
        }
    }

    /// Returns the speed filter in m/s: base 0, multiplier the smallest 1-2-5 step that fits the maximum speed in 100 steps.
    pub fn speed_absolute(max_speed_mps: f64) -> Result<Self, ExportError> {
        let multiplier = step_for(max_speed_mps)?;
        Ok(Self {
            filter_type: FilterType::SpeedAbsolute,
            base: 0.0,
            multiplier,
        })
    }

    /// Returns the speed filter in percent of the maximum speed: base 0, multiplier 1.
    pub fn speed_percent(max_speed_mps: f64) -> Result<Self, ExportError> {
        check_max_speed(max_speed_mps)?;
        Ok(Self {
            filter_type: FilterType::SpeedPercent,
            base: 0.0,
            multiplier: 1.0,
        })
    }

    /// Returns the mask value for a speed: rounded down so the limit never exceeds the speed,
    /// but at least 1, because Nav2 reads 0 as "no limit".
    pub fn encode_speed(&self, speed_mps: f64, max_speed_mps: f64) -> u8 {
        let target = match self.filter_type {
            FilterType::SpeedPercent => speed_mps / max_speed_mps * 100.0,
            FilterType::SpeedAbsolute | FilterType::Keepout => speed_mps,
        };
        let v = ((target - self.base) / self.multiplier + 1e-6).floor();
        if v.is_finite() {
            v.clamp(1.0, 100.0) as u8
        } else {
            1
        }
    }

    /// Returns what Nav2's speed filter computes for a mask value: `None` for 0 (no limit).
    pub fn decode(&self, value: u8) -> Option<f64> {
        (value != 0).then(|| self.base + self.multiplier * f64::from(value))
    }
}

/// Returns an error unless the maximum speed is a positive finite number.
fn check_max_speed(max_speed_mps: f64) -> Result<(), ExportError> {
    if max_speed_mps.is_finite() && max_speed_mps > 0.0 {
        Ok(())
    } else {
        Err(ExportError::BadParams(format!(
            "max_speed `{max_speed_mps}` m/s must be a positive number to encode a speed mask"
        )))
    }
}

/// Returns the smallest step of 1, 2 or 5 times a power of ten with `max / step <= 100`.
fn step_for(max_speed_mps: f64) -> Result<f64, ExportError> {
    check_max_speed(max_speed_mps)?;
    let candidates = (-4i32..=4).flat_map(|k| [1.0, 2.0, 5.0].map(|m| scaled(m, k)));
    let mut steps = candidates.filter(|s| max_speed_mps / s <= 100.0 + 1e-9);
    steps
        .next()
        .ok_or_else(|| ExportError::BadParams(format!("max_speed `{max_speed_mps}` m/s is too large for a speed mask")))
}

/// Returns `m * 10^k`, dividing for negative `k` so that e.g. 0.02 is the nearest double.
fn scaled(m: f64, k: i32) -> f64 {
    if k < 0 {
        m / 10f64.powi(-k)
    } else {
        m * 10f64.powi(k)
    }
}

/// Returns the keepout mask as occupancy values: 100 where the semantic layer is 2, else 0.
pub fn keepout_occupancy(layers: &Layers) -> Vec<u8> {
    let cells = layers.sem.as_slice().iter();
    cells.map(|&s| if s == 2 { OCCUPANCY_LETHAL } else { 0 }).collect()
}

/// Returns the speed at every cell: the kinematic value where a speed rule covers it,
/// else the robot-wide default, else `None` (no limit).
pub fn speed_per_cell(layers: &Layers, program: &Program, params: &Params) -> Vec<Option<f64>> {
    let default = speed::robot_default(program, params);
    let kin = layers.kin.as_slice().iter();
    let cells = kin.zip(layers.vel_mask.as_slice().iter());
    cells
        .map(|(&c, &m)| {
            if m {
                Some(speed::speed_of_cost(params, c))
            } else {
                default
            }
        })
        .collect()
}

/// Returns a speed mask as occupancy values (0 = no limit).
pub fn speed_occupancy(speeds: &[Option<f64>], info: &FilterInfo, params: &Params) -> Vec<u8> {
    let encode = |s: f64| info.encode_speed(s, params.max_speed_mps);
    speeds.iter().map(|s| s.map_or(0, encode)).collect()
}

/// Returns the P5 image of occupancy values in scale mode.
fn scale_image(spec: &GridSpec, occupancy: &[u8]) -> Result<Vec<u8>, ExportError> {
    let pixels: Vec<u8> = occupancy.iter().map(|&o| scale_pixel(o)).collect();
    crate::pgm::encode(spec, &pixels)
}

/// Writes a scale-mode occupancy image and its YAML as `<stem>.pgm/.yaml`.
fn write_scale_map(dir: &Path, stem: &str, spec: &GridSpec, occupancy: &[u8]) -> Result<[PathBuf; 2], ExportError> {
    let bytes = scale_image(spec, occupancy)?;
    write_map(
        dir,
        stem,
        &bytes,
        &MapYaml::new(spec, &format!("{stem}.pgm"), MapMode::Scale),
    )
}

/// Names of one filter's topics and files.
struct FilterFiles<'a> {
    stem: &'a str,
    info_topic: &'a str,
    mask_topic: &'a str,
    comment: String,
}

/// Returns the ROS 2 parameters file for `costmap_filter_info_server` and the mask's map server.
pub fn filter_info_yaml(
    info: &FilterInfo,
    info_topic: &str,
    mask_topic: &str,
    mask_yaml: &str,
    comment: &str,
) -> String {
    let mut out = String::new();
    for line in comment.lines() {
        out.push_str(&format!("# {line}\n"));
    }
    out.push_str(&format!(
        "costmap_filter_info_server:\n  ros__parameters:\n    type: {}\n    filter_info_topic: \"{info_topic}\"\n    \
         mask_topic: \"{mask_topic}\"\n    base: {}\n    multiplier: {}\n",
        info.filter_type.code(),
        float(info.base),
        float(info.multiplier)
    ));
    out.push_str(&format!(
        "filter_mask_server:\n  ros__parameters:\n    frame_id: \"map\"\n    topic_name: \"{mask_topic}\"\n    \
         yaml_filename: \"{mask_yaml}\"\n"
    ));
    out
}

/// Writes one filter's mask, mask YAML and filter-info parameters; returns the three paths.
fn write_filter(
    dir: &Path,
    read_from: &Path,
    spec: &GridSpec,
    occ: &[u8],
    info: &FilterInfo,
    files: &FilterFiles,
) -> Result<Vec<PathBuf>, ExportError> {
    let [pgm, yaml] = write_scale_map(dir, files.stem, spec, occ)?;
    let name = yaml.file_name().unwrap_or_default();
    let yaml_abs = std::path::absolute(read_from.join(name)).map_err(|e| io_error(&yaml, e))?;
    let text = filter_info_yaml(
        info,
        files.info_topic,
        files.mask_topic,
        &yaml_abs.to_string_lossy(),
        &files.comment,
    );
    let info_path = dir.join(format!("{}_filter_info.yaml", files.stem.trim_end_matches("_mask")));
    write_file(&info_path, text.as_bytes())?;
    Ok(vec![pgm, yaml, info_path])
}

/// Returns the comment of a speed filter-info file: the formula and each class's encoding.
fn speed_comment(info: &FilterInfo, params: &Params) -> String {
    let unit = if info.filter_type == FilterType::SpeedPercent {
        "% of max_speed"
    } else {
        "m/s"
    };
    let mut c = format!(
        "normnav speed mask: speed_limit = base + multiplier * mask ({unit}); mask 0 = no limit.\n\
         max_speed = {} m/s (set the controller's maximum speed to it).",
        params.max_speed_mps
    );
    let classes = [
        ("slow", params.speed_slow_mps),
        ("normal", params.speed_normal_mps),
        ("fast", params.speed_fast_mps),
    ];
    for (name, mps) in classes {
        let v = info.encode_speed(mps.min(params.max_speed_mps), params.max_speed_mps);
        let limit = info.decode(v).unwrap_or(0.0);
        c.push_str(&format!(
            "\n{name} {mps} m/s -> mask {v} -> limit {} {unit}",
            float(limit)
        ));
    }
    c
}

/// Writes the occupancy map and the keepout and speed filters into `dir`; returns the
/// paths written. The filter-info files name the masks by absolute path in `read_from`,
/// the directory the mask servers will read (`dir` itself, or where `dir` is moved to).
pub fn write_nav2(
    layers: &Layers,
    program: &Program,
    params: &Params,
    dir: &Path,
    read_from: &Path,
) -> Result<Vec<PathBuf>, ExportError> {
    let spec = crate::checked_spec(layers)?;
    let spat: Vec<u8> = layers.spat.as_slice().iter().map(|&c| occupancy_of_cost(c)).collect();
    let mut written = write_scale_map(dir, "spat_occupancy", &spec, &spat)?.to_vec();
    let keepout = FilterFiles {
        stem: "keepout_mask",
        info_topic: "/keepout_filter_info",
        mask_topic: "/keepout_filter_mask",
        comment: "normnav keepout mask: lethal (100) where the semantic layer is 2 (non-traversable objects).".into(),
    };
    written.extend(write_filter(
        dir,
        read_from,
        &spec,
        &keepout_occupancy(layers),
        &FilterInfo::keepout(),
        &keepout,
    )?);
    let speeds = speed_per_cell(layers, program, params);
    for (stem, info) in [
        ("speed_mask", FilterInfo::speed_absolute(params.max_speed_mps)?),
        ("speed_percent_mask", FilterInfo::speed_percent(params.max_speed_mps)?),
    ] {
        let files = FilterFiles {
            stem,
            info_topic: "/speed_filter_info",
            mask_topic: "/speed_filter_mask",
            comment: speed_comment(&info, params),
        };
        written.extend(write_filter(
            dir,
            read_from,
            &spec,
            &speed_occupancy(&speeds, &info, params),
            &info,
            &files,
        )?);
    }
    Ok(written)
}
