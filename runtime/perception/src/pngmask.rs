//! PNG masks: one file per object, or a label image whose pixel values name objects,
//! listed by a legend file.
//!
//! A pixel's value is its grey level (any bit depth), its palette index, or `0xRRGGBB`
//! for colour images (alpha is ignored). A legend entry without `value` takes every
//! non-zero pixel of its file; with `value`, the pixels equal to it. The legend (YAML or
//! JSON), its files relative to it:
//!
//! ```yaml
//! masks:
//!   - {file: car_0.png, class: car, score: 0.92}
//!   - {file: labels.png, value: 1, class: person}
//!   - {file: labels.png, value: 2, class: grass}
//! ```

use crate::mask::{Mask, MaskError, MAX_PIXELS};
use crate::segment::Detection;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

/// Why PNG masks cannot be read.
#[derive(Debug, Clone, PartialEq)]
pub enum PngMaskError {
    /// A file cannot be read.
    Io {
        /// The file.
        path: String,
        /// What the system said.
        message: String,
    },
    /// The legend is not of the legend's shape.
    Legend(String),
    /// A file is not a PNG image this reader decodes.
    Decode {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The image is too large or empty.
    Size(MaskError),
}

impl fmt::Display for PngMaskError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, message } => write!(f, "cannot read `{path}`: {message}"),
            Self::Legend(m) => write!(f, "not a mask legend: {m}"),
            Self::Decode { path, message } => write!(f, "`{path}` is not a usable PNG mask: {message}"),
            Self::Size(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for PngMaskError {}

/// A decoded image: one value per pixel, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct ValueImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major pixel values.
    pub values: Vec<u32>,
}

impl ValueImage {
    /// The mask of the pixels whose value `value` selects (non-zero when `None`).
    pub fn mask(&self, value: Option<u32>) -> Result<Mask, MaskError> {
        let mut mask = Mask::new(self.width, self.height)?;
        let rows = self.values.chunks_exact(self.width.max(1) as usize);
        for (row, line) in (0u32..).zip(rows) {
            for (col, &v) in (0u32..).zip(line) {
                if value.map_or(v != 0, |want| v == want) {
                    mask.set(col, row);
                }
            }
        }
        Ok(mask)
    }
}

/// Decodes a PNG into pixel values (see the module's documentation).
pub fn decode_png(bytes: &[u8], path: &str) -> Result<ValueImage, PngMaskError> {
    let error = |message: String| PngMaskError::Decode {
        path: path.to_string(),
        message,
    };
    let mut decoder = png::Decoder::new(bytes);
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| error(e.to_string()))?;
    let (width, height) = (reader.info().width, reader.info().height);
    if u64::from(width) * u64::from(height) > MAX_PIXELS || width == 0 || height == 0 {
        return Err(PngMaskError::Size(MaskError::Size {
            width: width.into(),
            height: height.into(),
        }));
    }
    let mut buf = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut buf).map_err(|e| error(e.to_string()))?;
    let channels = match frame.color_type {
        png::ColorType::Grayscale | png::ColorType::Indexed => 1,
        png::ColorType::GrayscaleAlpha => 2,
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
    };
    let colour = matches!(frame.color_type, png::ColorType::Rgb | png::ColorType::Rgba);
    let depth = frame.bit_depth as usize;
    let mut values = Vec::with_capacity(width as usize * height as usize);
    for line in buf.chunks_exact(frame.line_size.max(1)).take(height as usize) {
        for col in 0..width as usize {
            let sample = |channel: usize| sample(line, (col * channels + channel) * depth, depth);
            let value = if colour {
                let byte = |c: usize| if depth == 16 { sample(c) >> 8 } else { sample(c) };
                (byte(0) << 16) | (byte(1) << 8) | byte(2)
            } else {
                sample(0)
            };
            values.push(value);
        }
    }
    if values.len() != width as usize * height as usize {
        return Err(error("the image data is shorter than its size".into()));
    }
    Ok(ValueImage { width, height, values })
}

/// The sample of `depth` bits starting at bit `bit` of a row (most significant first).
fn sample(line: &[u8], bit: usize, depth: usize) -> u32 {
    let byte = |i: usize| u32::from(line.get(i).copied().unwrap_or(0));
    match depth {
        16 => (byte(bit / 8) << 8) | byte(bit / 8 + 1),
        8 => byte(bit / 8),
        _ => (byte(bit / 8) >> (8 - depth - bit % 8)) & ((1 << depth) - 1),
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Legend {
    masks: Vec<LegendEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LegendEntry {
    file: PathBuf,
    class: String,
    value: Option<u32>,
    score: Option<f64>,
}

/// Reads the masks a legend file lists; each file is decoded once.
pub fn read_mask_legend(legend: &Path) -> Result<Vec<Detection>, PngMaskError> {
    let text = read(legend)?;
    let text = String::from_utf8(text).map_err(|_| PngMaskError::Legend("the legend is not UTF-8 text".into()))?;
    let legend_doc: Legend = serde_yaml::from_str(&text).map_err(|e| PngMaskError::Legend(e.to_string()))?;
    let dir = legend.parent().unwrap_or(Path::new("."));
    let mut images: BTreeMap<PathBuf, ValueImage> = BTreeMap::new();
    let mut detections = Vec::with_capacity(legend_doc.masks.len());
    for entry in legend_doc.masks {
        let path = dir.join(&entry.file);
        if !images.contains_key(&path) {
            let bytes = read(&path)?;
            let image = decode_png(&bytes, &path.display().to_string())?;
            images.insert(path.clone(), image);
        }
        let mask = match images.get(&path) {
            Some(image) => image.mask(entry.value).map_err(PngMaskError::Size)?,
            None => continue,
        };
        detections.push(Detection {
            class_name: entry.class,
            score: entry.score,
            bbox: None,
            mask,
        });
    }
    Ok(detections)
}

fn read(path: &Path) -> Result<Vec<u8>, PngMaskError> {
    std::fs::read(path).map_err(|e| PngMaskError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}
