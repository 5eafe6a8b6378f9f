//! Names of the exported layers and uniform access to their cells.

use crate::grid::{Grid, GridSpec};
use crate::output::Layers;
use std::fmt;
use std::str::FromStr;

/// One layer of a tick, by the name used in file names and on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LayerName {
    /// Geometric layer `C_geo`.
    Geo,
    /// Semantic layer `C_sem`.
    Sem,
    /// Geometry fused with semantics, `I`.
    Fused,
    /// Directional layer `C_dir`.
    Dir,
    /// Velocity layer `C_vel`.
    Vel,
    /// Spatial behavioural costmap `C_spat`.
    Spat,
    /// Kinematic behavioural costmap `C_kin`.
    Kin,
    /// "Has a directional rule" mask.
    DirMask,
    /// "Has a speed rule" mask.
    VelMask,
    /// Planning space: cells within the robot radius of a lethal cell.
    Blocked,
}

/// How a layer's values read, which decides its colour map and statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LayerKind {
    /// Costs 0..=254 with 255 lethal.
    Cost,
    /// Speed classes: `c_min` slow, `floor(mid)` normal, `c_max` fast.
    Speed,
    /// Semantic values 0, 1, 2.
    Semantic,
    /// A boolean mask.
    Mask,
}

impl LayerName {
    /// Every layer, in export order.
    pub const ALL: [LayerName; 10] = [
        Self::Geo,
        Self::Sem,
        Self::Fused,
        Self::Dir,
        Self::Vel,
        Self::Spat,
        Self::Kin,
        Self::DirMask,
        Self::VelMask,
        Self::Blocked,
    ];

    /// Returns the layer's file and command-line name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Geo => "geo",
            Self::Sem => "sem",
            Self::Fused => "fused",
            Self::Dir => "dir",
            Self::Vel => "vel",
            Self::Spat => "spat",
            Self::Kin => "kin",
            Self::DirMask => "dir_mask",
            Self::VelMask => "vel_mask",
            Self::Blocked => "blocked",
        }
    }

    /// Returns a short description for legends.
    pub fn description(self) -> &'static str {
        match self {
            Self::Geo => "geometric layer",
            Self::Sem => "semantic layer",
            Self::Fused => "geometry + semantics",
            Self::Dir => "directional layer",
            Self::Vel => "velocity layer",
            Self::Spat => "spatial costmap",
            Self::Kin => "kinematic costmap",
            Self::DirMask => "has a side rule",
            Self::VelMask => "has a speed rule",
            Self::Blocked => "planning space",
        }
    }

    /// Returns how the layer's values read.
    pub fn kind(self) -> LayerKind {
        match self {
            Self::Geo | Self::Fused | Self::Dir | Self::Spat => LayerKind::Cost,
            Self::Vel | Self::Kin => LayerKind::Speed,
            Self::Sem => LayerKind::Semantic,
            Self::DirMask | Self::VelMask | Self::Blocked => LayerKind::Mask,
        }
    }

    /// Returns the layer's grid geometry, or `None` for a planning space not computed.
    pub fn spec(self, layers: &Layers) -> Option<&GridSpec> {
        match self.grid(layers)? {
            LayerGrid::Bytes(g) => Some(g.spec()),
            LayerGrid::Mask(g) => Some(g.spec()),
        }
    }

    /// Returns the layer's grid, or `None` for the planning space before `Runtime::plan`.
    pub fn grid(self, layers: &Layers) -> Option<LayerGrid<'_>> {
        let grid = match self {
            Self::Geo => LayerGrid::Bytes(&layers.geo),
            Self::Sem => LayerGrid::Bytes(&layers.sem),
            Self::Fused => LayerGrid::Bytes(&layers.fused),
            Self::Dir => LayerGrid::Bytes(&layers.dir),
            Self::Vel => LayerGrid::Bytes(&layers.vel),
            Self::Spat => LayerGrid::Bytes(&layers.spat),
            Self::Kin => LayerGrid::Bytes(&layers.kin),
            Self::DirMask => LayerGrid::Mask(&layers.dir_mask),
            Self::VelMask => LayerGrid::Mask(&layers.vel_mask),
            Self::Blocked => LayerGrid::Mask(layers.blocked.as_ref()?),
        };
        Some(grid)
    }

    /// Returns the mask that says where the layer's values mean something (`dir`, `vel`, `kin`).
    pub fn rule_mask(self, layers: &Layers) -> Option<&Grid<bool>> {
        match self {
            Self::Dir => Some(&layers.dir_mask),
            Self::Vel | Self::Kin => Some(&layers.vel_mask),
            _ => None,
        }
    }

    /// Returns the cells as bytes, row-major bottom row first (masks become 0/1), or `None`
    /// for a planning space not computed.
    pub fn raw_bytes(self, layers: &Layers) -> Option<Vec<u8>> {
        Some(match self.grid(layers)? {
            LayerGrid::Bytes(g) => g.as_slice().to_vec(),
            LayerGrid::Mask(g) => g.as_slice().iter().map(|&b| u8::from(b)).collect(),
        })
    }
}

/// A layer's grid: bytes or a boolean mask.
#[derive(Debug, Clone, Copy)]
pub enum LayerGrid<'a> {
    /// An 8-bit layer.
    Bytes(&'a Grid<u8>),
    /// A boolean mask.
    Mask(&'a Grid<bool>),
}

impl LayerGrid<'_> {
    /// Returns a cell as a byte (masks as 0/1), or `None` outside the grid.
    pub fn get(&self, ix: usize, iy: usize) -> Option<u8> {
        match self {
            Self::Bytes(g) => g.get(ix, iy),
            Self::Mask(g) => g.get(ix, iy).map(u8::from),
        }
    }
}

impl fmt::Display for LayerName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A layer name that is not one of [`LayerName::ALL`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseLayerNameError {
    /// The name as given.
    pub given: String,
    /// The closest known name, when one is close.
    pub suggestion: Option<LayerName>,
}

impl fmt::Display for ParseLayerNameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = LayerName::ALL.iter().map(|l| l.as_str()).collect();
        write!(
            f,
            "unknown layer `{}`: expected one of {}",
            self.given,
            names.join(", ")
        )?;
        match self.suggestion {
            Some(s) => write!(f, " (did you mean `{s}`?)"),
            None => Ok(()),
        }
    }
}

impl std::error::Error for ParseLayerNameError {}

impl FromStr for LayerName {
    type Err = ParseLayerNameError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase().replace('-', "_");
        let found = Self::ALL.iter().copied().find(|l| l.as_str() == norm);
        found.ok_or_else(|| ParseLayerNameError {
            given: s.to_string(),
            suggestion: closest(&norm),
        })
    }
}

/// Returns the layer name within edit distance 2 of `s`, the closest first.
fn closest(s: &str) -> Option<LayerName> {
    let scored = LayerName::ALL.iter().map(|l| (edit_distance(s, l.as_str()), *l));
    scored.filter(|(d, _)| *d <= 2).min_by_key(|(d, _)| *d).map(|(_, l)| l)
}

/// Returns the Levenshtein distance between two strings.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut row = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev.get(j).copied().unwrap_or(0) + usize::from(ca != *cb);
            let del = prev.get(j + 1).copied().unwrap_or(0) + 1;
            let ins = row.get(j).copied().unwrap_or(0) + 1;
            row.push(sub.min(del).min(ins));
        }
        prev = row;
    }
    prev.last().copied().unwrap_or(0)
}
