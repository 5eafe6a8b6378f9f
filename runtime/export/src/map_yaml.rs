//! The map_server YAML that sits beside each image.
//!
//! Keys as nav2_map_server's `loadMapYaml` reads them (`map_io.cpp`): `image` (relative to
//! the YAML file), `resolution`, `origin` (exactly three numbers `[x, y, yaw]`),
//! `occupied_thresh`, `free_thresh` (both required in every mode), `negate` (int or bool)
//! and `mode` (`trinary`, `scale` or `raw`, lower case; `trinary` when absent). Keys are
//! written in the order `map_saver` writes them.

use runtime::grid::GridSpec;
use serde::{Deserialize, Serialize};

/// How map_server turns pixels into occupancy values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapMode {
    /// Occupied (100), free (0) or unknown (-1) by the two thresholds.
    Trinary,
    /// Linear between the thresholds: 0..=100, transparent pixels unknown.
    Scale,
    /// The pixel value itself when 0..=100, else unknown.
    Raw,
}

impl MapMode {
    /// Returns the mode's name as map_server spells it.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Trinary => "trinary",
            Self::Scale => "scale",
            Self::Raw => "raw",
        }
    }
}

/// The metadata of one map image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapYaml {
    /// Image file name, relative to the YAML file.
    pub image: String,
    /// Pixel interpretation.
    pub mode: MapMode,
    /// Metres per pixel.
    pub resolution: f64,
    /// `[x, y, yaw]` of the lower-left pixel's outer corner.
    pub origin: [f64; 3],
    /// 0: dark pixels are occupied.
    pub negate: u8,
    /// Occupancy probability above which a pixel is occupied.
    pub occupied_thresh: f64,
    /// Occupancy probability below which a pixel is free.
    pub free_thresh: f64,
}

/// `map_saver`'s default occupied threshold.
pub const DEFAULT_OCCUPIED_THRESH: f64 = 0.65;
/// `map_saver`'s default free threshold.
pub const DEFAULT_FREE_THRESH: f64 = 0.25;

impl MapYaml {
    /// Returns the metadata for a grid; `scale` maps use thresholds 1.0 and 0.0 (linear over the whole range).
    pub fn new(spec: &GridSpec, image: &str, mode: MapMode) -> Self {
        let (occupied_thresh, free_thresh) = match mode {
            MapMode::Scale => (1.0, 0.0),
            MapMode::Trinary | MapMode::Raw => (DEFAULT_OCCUPIED_THRESH, DEFAULT_FREE_THRESH),
        };
        let [x0, y0] = spec.origin;
        Self {
            image: image.to_string(),
            mode,
            resolution: spec.resolution,
            origin: [x0, y0, 0.0],
            negate: 0,
            occupied_thresh,
            free_thresh,
        }
    }

    /// Returns the YAML text, keys in `map_saver` order.
    pub fn to_yaml(&self) -> String {
        let [x, y, yaw] = self.origin;
        format!(
            "image: {}\nmode: {}\nresolution: {}\norigin: [{}, {}, {}]\nnegate: {}\noccupied_thresh: {}\nfree_thresh: {}\n",
            self.image,
            self.mode.as_str(),
            float(self.resolution),
            float(x),
            float(y),
            float(yaw),
            self.negate,
            float(self.occupied_thresh),
            float(self.free_thresh),
        )
    }

    /// Returns the occupancy value map_server computes for an opaque grey pixel (-1 unknown).
    pub fn occupancy_of_pixel(&self, pixel: u8) -> i8 {
        let shade = f64::from(pixel) / 255.0;
        let occ = if self.negate != 0 { shade } else { 1.0 - shade };
        match self.mode {
            MapMode::Trinary => trinary(occ, self.occupied_thresh, self.free_thresh),
            MapMode::Scale => scale(occ, self.occupied_thresh, self.free_thresh),
            MapMode::Raw => raw(shade),
        }
    }
}

/// Returns map_server's trinary value.
fn trinary(occ: f64, occupied: f64, free: f64) -> i8 {
    if occupied < occ {
        100
    } else if occ < free {
        0
    } else {
        -1
    }
}

/// Returns map_server's scale value: `rint((occ - free) / (occupied - free) * 100)` between the thresholds.
fn scale(occ: f64, occupied: f64, free: f64) -> i8 {
    if occupied < occ {
        100
    } else if occ < free {
        0
    } else {
        ((occ - free) / (occupied - free) * 100.0)
            .round_ties_even()
            .clamp(-1.0, 100.0) as i8
    }
}

/// Returns map_server's raw value: the pixel itself when 0..=100, else unknown.
fn raw(shade: f64) -> i8 {
    let v = (shade * 255.0).round();
    if (0.0..=100.0).contains(&v) {
        v as i8
    } else {
        -1
    }
}

/// Returns a float as YAML reads it back as a float (always with a decimal point).
pub fn float(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'E']) || !v.is_finite() {
        s
    } else {
        format!("{s}.0")
    }
}
