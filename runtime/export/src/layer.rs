//! Names of the exported layers and uniform access to their cells.

use runtime::grid::{Grid, GridSpec};
use runtime::output::Layers;

vocab::word_enum! {
    /// One layer of a tick, by the name used in file names and on the command line.
    pub enum LayerName: "layer" {
        /// Geometric layer `C_geo`.
        Geo = "geo",
        /// Semantic layer `C_sem`.
        Sem = "sem",
        /// Geometry fused with semantics, `I`.
        Fused = "fused",
        /// Directional layer `C_dir`.
        Dir = "dir",
        /// Velocity layer `C_vel`.
        Vel = "vel",
        /// Spatial behavioural costmap `C_spat`.
        Spat = "spat",
        /// Kinematic behavioural costmap `C_kin`.
        Kin = "kin",
        /// "Has a directional rule" mask.
        DirMask = "dir_mask",
        /// "Has a speed rule" mask.
        VelMask = "vel_mask",
        /// Planning space: cells within the robot radius of a lethal cell.
        Blocked = "blocked",
    }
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
    /// Returns the layer's file and command-line name.
    pub fn as_str(self) -> &'static str {
        self.word()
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
