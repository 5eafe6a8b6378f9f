//! Detections (a class name, a score and a mask per object), the [`Segmenter`] trait a
//! live service implements, and Grounded-SAM-2's result files.
//!
//! A Grounded-SAM-2 result (the JSON its demo scripts dump) is
//! `{"annotations": [{"class_name", "bbox": [x0, y0, x1, y1], "segmentation": {"size":
//! [h, w], "counts": "..."}, "score"}], "box_format": "xyxy", "img_width", "img_height"}`;
//! `score` is a number or a list of one number (SAM's mask score). Other keys are
//! ignored.

use crate::mask::{Mask, MaskError, Rle};
use serde::Deserialize;
use std::fmt;

/// One segmented object of one image.
#[derive(Debug, Clone, PartialEq)]
pub struct Detection {
    /// The class name the segmenter gave (a phrase of the prompt).
    pub class_name: String,
    /// The segmenter's score, if it gives one.
    pub score: Option<f64>,
    /// The detector's box `[x0, y0, x1, y1]` in pixels, if it gives one (reported only).
    pub bbox: Option<[f64; 4]>,
    /// The object's pixels.
    pub mask: Mask,
}

/// An encoded image (PNG or JPEG bytes) for a segmenter.
#[derive(Debug, Clone, PartialEq)]
pub struct EncodedImage {
    /// The file's bytes.
    pub bytes: Vec<u8>,
    /// Its media type, such as `image/png` or `image/jpeg`.
    pub media_type: String,
}

impl EncodedImage {
    /// Wraps bytes, taking the media type from a file name's extension (JPEG unless `.png`).
    pub fn from_file_bytes(bytes: Vec<u8>, name: &str) -> Self {
        let png = name.to_ascii_lowercase().ends_with(".png");
        Self {
            bytes,
            media_type: if png { "image/png" } else { "image/jpeg" }.into(),
        }
    }
}

/// Why a segmenter gave no detections.
#[derive(Debug, Clone, PartialEq)]
pub enum SegmentError {
    /// The service cannot be reached or did not answer in time.
    Transport(String),
    /// The service answered with an HTTP error.
    Status {
        /// The HTTP status code.
        code: u16,
        /// The start of the body.
        body: String,
    },
    /// The answer is not a Grounded-SAM-2 result.
    Response(ResultError),
}

impl fmt::Display for SegmentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Transport(m) => write!(f, "segmenter unreachable: {m}"),
            Self::Status { code, body } => write!(f, "segmenter answered HTTP {code}: {body}"),
            Self::Response(e) => write!(f, "segmenter answer: {e}"),
        }
    }
}

impl std::error::Error for SegmentError {}

/// Anything that turns an image and a text prompt into detections: a live
/// Grounded-SAM-2 service, a recorded sequence, a simulator.
pub trait Segmenter {
    /// Segments `image` for the classes of `prompt` (`"car. grass. person."`).
    fn segment(&mut self, image: &EncodedImage, prompt: &str) -> Result<Vec<Detection>, SegmentError>;
}

/// Why a Grounded-SAM-2 result cannot be read.
#[derive(Debug, Clone, PartialEq)]
pub enum ResultError {
    /// Not JSON of the result's shape.
    Syntax(String),
    /// `box_format` is not `xyxy`.
    BoxFormat(String),
    /// An annotation's mask cannot be decoded.
    Mask {
        /// Index of the annotation.
        index: usize,
        /// Its class name.
        class_name: String,
        /// Why.
        error: MaskError,
    },
    /// An annotation's mask size differs from the result's `img_width` x `img_height`.
    ImageSize {
        /// Index of the annotation.
        index: usize,
        /// The mask's `(width, height)`.
        mask: (u32, u32),
        /// The result's `(img_width, img_height)`.
        image: (u32, u32),
    },
}

impl fmt::Display for ResultError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax(m) => write!(f, "not a Grounded-SAM-2 result: {m}"),
            Self::BoxFormat(b) => write!(f, "box_format `{b}` is not supported; Grounded-SAM-2 writes `xyxy`"),
            Self::Mask {
                index,
                class_name,
                error,
            } => {
                write!(f, "annotation {index} (`{class_name}`): {error}")
            }
            Self::ImageSize { index, mask, image } => write!(
                f,
                "annotation {index}: mask is {} x {} pixels but the image is {} x {}",
                mask.0, mask.1, image.0, image.1
            ),
        }
    }
}

impl std::error::Error for ResultError {}

/// Writes detections as a Grounded-SAM-2 result for an image of `(width, height)`.
pub fn write_gsam2(detections: &[Detection], (width, height): (u32, u32)) -> String {
    let annotations: Vec<serde_json::Value> = detections
        .iter()
        .map(|d| {
            serde_json::json!({
                "class_name": d.class_name,
                "bbox": d.bbox,
                "segmentation": d.mask.to_rle(),
                "score": d.score,
            })
        })
        .collect();
    let result = serde_json::json!({
        "annotations": annotations,
        "box_format": "xyxy",
        "img_width": width,
        "img_height": height,
    });
    format!("{result:#}\n")
}

#[derive(Deserialize)]
struct RawResult {
    annotations: Vec<RawAnnotation>,
    box_format: Option<String>,
    img_width: Option<u32>,
    img_height: Option<u32>,
}

#[derive(Deserialize)]
struct RawAnnotation {
    class_name: String,
    bbox: Option<[f64; 4]>,
    segmentation: Rle,
    score: Option<Score>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Score {
    One(f64),
    List(Vec<f64>),
}

/// Reads a Grounded-SAM-2 result file's detections.
pub fn read_gsam2(json: &str) -> Result<Vec<Detection>, ResultError> {
    let raw: RawResult = serde_json::from_str(json).map_err(|e| ResultError::Syntax(e.to_string()))?;
    if let Some(format) = raw.box_format.filter(|f| f != "xyxy") {
        return Err(ResultError::BoxFormat(format));
    }
    let image = raw.img_width.zip(raw.img_height);
    raw.annotations
        .into_iter()
        .enumerate()
        .map(|(index, a)| {
            let mask = Mask::from_rle(&a.segmentation).map_err(|error| ResultError::Mask {
                index,
                class_name: a.class_name.clone(),
                error,
            })?;
            let size = (mask.width(), mask.height());
            if let Some(image) = image.filter(|&i| i != size) {
                return Err(ResultError::ImageSize {
                    index,
                    mask: size,
                    image,
                });
            }
            let score = match a.score {
                Some(Score::One(s)) => Some(s),
                Some(Score::List(list)) => list.into_iter().reduce(f64::max),
                None => None,
            };
            Ok(Detection {
                class_name: a.class_name,
                score,
                bbox: a.bbox,
                mask,
            })
        })
        .collect()
}
