//! Binary PGM (P5) images as ROS map_server reads them.
//!
//! The header is `P5\n<width> <height>\n255\n`, then one byte per cell. The first row of
//! the file is the grid's top row (`iy = H - 1`): map_server stores image row `y` at
//! map row `H - y - 1` (nav2_map_server `map_io.cpp`, `loadMapFromFile`).

use crate::ExportError;
use runtime::grid::GridSpec;

/// Returns a P5 image of `cells` (row-major `[iy][ix]`, bottom row first), top row first.
pub fn encode(spec: &GridSpec, cells: &[u8]) -> Result<Vec<u8>, ExportError> {
    if spec.is_empty() || cells.len() != spec.len() {
        return Err(ExportError::EmptyGrid {
            width: spec.width,
            height: spec.height,
        });
    }
    let header = header(spec.width, spec.height);
    let mut out = Vec::with_capacity(header.len() + cells.len());
    out.extend_from_slice(header.as_bytes());
    for row in cells.chunks(spec.width).rev() {
        out.extend_from_slice(row);
    }
    Ok(out)
}

/// Returns the P5 header for an 8-bit image.
pub fn header(width: usize, height: usize) -> String {
    format!("P5\n{width} {height}\n255\n")
}
