//! Point-cloud files: PCD v0.7 (ascii, binary, binary_compressed) and KITTI `.bin`.
//!
//! Every reader returns the points as `[x, y, z]` in the sensor's frame, in the order of
//! the file. Points with a NaN or infinite coordinate (an organised cloud's missing
//! returns) are kept: the pipeline drops and counts them. Readers never trust a count
//! in a header: every size is checked against the data before anything is allocated.

mod lzf;
mod pcd;

pub use lzf::LzfError;
pub use pcd::read_pcd;

use std::fmt;
use std::path::Path;

/// Why a cloud file cannot be read.
#[derive(Debug, Clone, PartialEq)]
pub enum CloudError {
    /// The file cannot be read.
    Io {
        /// The file.
        path: String,
        /// What the system said.
        message: String,
    },
    /// The file's extension names no format this crate reads.
    Extension {
        /// The file.
        path: String,
    },
    /// A PCD header line is malformed.
    Header {
        /// 1-based line of the header.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The header's FIELDS, SIZE, TYPE and COUNT do not describe one consistent record.
    Fields(String),
    /// The data holds fewer points than the header announces.
    Truncated {
        /// What the header announces (bytes or lines, see `unit`).
        expected: usize,
        /// What the data holds.
        found: usize,
        /// `bytes` or `lines`.
        unit: &'static str,
    },
    /// A line of ascii data is malformed.
    Ascii {
        /// 1-based line of the file.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// `binary_compressed` data is corrupt.
    Compressed(String),
    /// A KITTI `.bin` file's length is not a multiple of 16 bytes (four float32 per point).
    KittiLength {
        /// The file's length in bytes.
        len: usize,
    },
}

impl fmt::Display for CloudError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, message } => write!(f, "cannot read `{path}`: {message}"),
            Self::Extension { path } => write!(
                f,
                "`{path}`: unknown cloud format; expected a `.pcd` file or a KITTI `.bin` file"
            ),
            Self::Header { line, message } => write!(f, "PCD header, line {line}: {message}"),
            Self::Fields(m) => write!(f, "PCD fields: {m}"),
            Self::Truncated { expected, found, unit } => write!(
                f,
                "cloud data is truncated: the header announces {expected} {unit} of points, the file holds {found}"
            ),
            Self::Ascii { line, message } => write!(f, "PCD ascii data, line {line}: {message}"),
            Self::Compressed(m) => write!(f, "PCD binary_compressed data: {m}"),
            Self::KittiLength { len } => write!(
                f,
                "KITTI cloud: {len} bytes is not a whole number of points (16 bytes each: x, y, z, intensity as float32)"
            ),
        }
    }
}

impl std::error::Error for CloudError {}

/// Reads a KITTI-style `.bin` cloud: little-endian float32 `x, y, z, intensity` per point.
pub fn read_kitti(bytes: &[u8]) -> Result<Vec<[f64; 3]>, CloudError> {
    if !bytes.len().is_multiple_of(16) {
        return Err(CloudError::KittiLength { len: bytes.len() });
    }
    let float = |b: &[u8]| b.try_into().map(f32::from_le_bytes).map_or(f64::NAN, f64::from);
    let points = bytes
        .chunks_exact(16)
        .map(|p| [float(&p[0..4]), float(&p[4..8]), float(&p[8..12])])
        .collect();
    Ok(points)
}

/// Writes points as a binary PCD v0.7 file of float32 `x y z` (an unorganised cloud).
pub fn write_pcd(points: &[[f64; 3]]) -> Vec<u8> {
    let n = points.len();
    let header = format!(
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n\
         WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary\n"
    );
    let mut bytes = header.into_bytes();
    for p in points {
        for v in p {
            bytes.extend_from_slice(&(*v as f32).to_le_bytes());
        }
    }
    bytes
}

/// A reader of one cloud format.
type Reader = fn(&[u8]) -> Result<Vec<[f64; 3]>, CloudError>;

/// Reads a cloud file, choosing the format by its extension (`.pcd` or `.bin`).
pub fn read_cloud_file(path: &Path) -> Result<Vec<[f64; 3]>, CloudError> {
    let shown = path.display().to_string();
    let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let reader: Reader = match extension.as_deref() {
        Some("pcd") => read_pcd,
        Some("bin") => read_kitti,
        _ => return Err(CloudError::Extension { path: shown }),
    };
    let bytes = std::fs::read(path).map_err(|e| CloudError::Io {
        path: shown,
        message: e.to_string(),
    })?;
    reader(&bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kitti_points_are_read_and_a_partial_point_is_an_error() {
        let mut bytes = Vec::new();
        for v in [1.0f32, 2.0, 3.0, 0.5, -1.0, 0.0, f32::NAN, 0.1] {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
        let points = read_kitti(&bytes).unwrap();
        assert_eq!(points.len(), 2);
        assert_eq!(points[0], [1.0, 2.0, 3.0]);
        assert!(points[1][2].is_nan());
        assert_eq!(read_kitti(&bytes[..20]), Err(CloudError::KittiLength { len: 20 }));
    }

    #[test]
    fn written_pcd_reads_back() {
        let points = vec![[1.5, -2.25, 0.125], [f64::NAN, 0.0, 3.0]];
        let back = read_pcd(&write_pcd(&points)).unwrap();
        assert_eq!(back[0], points[0]);
        assert!(back[1][0].is_nan() && back[1][2] == 3.0);
    }

    #[test]
    fn unknown_extensions_are_refused() {
        assert!(matches!(
            read_cloud_file(Path::new("scan.las")),
            Err(CloudError::Extension { .. })
        ));
    }
}
