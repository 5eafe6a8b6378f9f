//! Grounding for normnav: a camera's object masks and a LiDAR's cloud into the object
//! boxes and obstacle points a runtime tick reads.
//!
//! [`Perception`] owns the state across ticks (tracks, buffers); each
//! [`Perception::process`] takes a cloud in the LiDAR frame, the image's
//! [`Detection`]s (from a Grounded-SAM-2 result file, PNG masks, or a live
//! [`Segmenter`]) and the odometry pose, and returns a `runtime::Frame`. The crate's
//! README documents the formats, the calibration file and the algorithms.

pub mod calib;
pub mod classes;
pub mod cloud;
pub mod dbscan;
pub mod ground;
#[cfg(feature = "http")]
pub mod http;
pub mod mask;
pub mod pipeline;
#[cfg(feature = "png")]
pub mod pngmask;
pub mod segment;
pub mod synth;
pub mod track;

pub use calib::{CalibError, Calibration};
pub use cloud::CloudError;
pub use pipeline::{FrameStats, Perception, PerceptionConfig, PerceptionError};
pub use segment::{Detection, EncodedImage, SegmentError, Segmenter};
