//! [`Perception`]: a calibration, a cloud and a frame's detections into a runtime
//! [`Frame`] (obstacle points, object boxes and the pose), with the tracks kept across
//! ticks. A robot loop and a simulator call the same [`Perception::process`].
//!
//! Per tick:
//! 1. every finite LiDAR point goes to the base frame, and to the pixel it projects to
//!    (in front of the camera and inside the image only);
//! 2. the ground is fitted ([`crate::ground`]) and every point gets its height above it;
//!    points with `z_min < height < h_max` (the program's parameters) are the obstacles;
//! 3. each detection scoring at least `score_threshold` whose class the program names
//!    selects the points in its mask: for classes other than regions, points at ground
//!    height (`height <= z_min`) are left out, so the road seen through a car's mask
//!    does not join the car; a region (road, grass) is ground and keeps them;
//! 4. DBSCAN clusters the selected points (costmap x and y, height); every cluster is
//!    an instance, so two cars in one mask that stand more than `eps` apart become two
//!    objects. The camera and the LiDAR see from different places, so a mask also
//!    catches points of what its object hides from the camera (the car behind a cone);
//!    such background is noise or a small cluster, and clusters with fewer points than
//!    `min_cluster_fraction` of the mask's largest are dropped (`instances: largest`
//!    keeps only the largest);
//! 5. instances update the tracks ([`crate::track`]), whose window boxes are the objects.

use crate::calib::{Calibration, Pixel};
use crate::classes::Classes;
use crate::dbscan::{Dbscan, DbscanParams, NOISE};
use crate::ground::{fit_ground, Ground, GroundConfig};
use crate::mask::Mask;
use crate::segment::{Detection, EncodedImage, SegmentError, Segmenter};
use crate::track::{Instance, TrackConfig, TrackStats, Tracker};
use runtime::frame::{FrameObject, GridSource, Pose};
use runtime::program::{Kind, Program};
use runtime::Frame;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Which clusters of one mask become objects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InstancePolicy {
    /// Every cluster is an object (the default).
    #[default]
    Each,
    /// Only the cluster with the most points.
    Largest,
}

/// Perception's settings (the heights come from the program's parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PerceptionConfig {
    /// Detections scoring below this are dropped (default 0.3; unscored ones are kept).
    pub score_threshold: f64,
    /// Clustering.
    pub dbscan: DbscanParams,
    /// Aggregation and tracking.
    pub track: TrackConfig,
    /// Ground estimation.
    pub ground: GroundConfig,
    /// Which clusters become objects.
    pub instances: InstancePolicy,
    /// Clusters of one mask with fewer points than this fraction of its largest are
    /// dropped as background seen past the object's outline (default 0.2).
    pub min_cluster_fraction: f64,
    /// The grid of the frames produced (default: the runtime's rolling window).
    pub grid: GridSource,
}

impl Default for PerceptionConfig {
    fn default() -> Self {
        Self {
            score_threshold: 0.3,
            dbscan: DbscanParams::default(),
            track: TrackConfig::default(),
            ground: GroundConfig::default(),
            instances: InstancePolicy::default(),
            min_cluster_fraction: 0.2,
            grid: GridSource::default(),
        }
    }
}

impl PerceptionConfig {
    /// Checks every setting.
    pub fn validate(&self) -> Result<(), String> {
        if !self.score_threshold.is_finite() {
            return Err(format!(
                "score_threshold must be a number, found {}",
                self.score_threshold
            ));
        }
        if !(0.0..=1.0).contains(&self.min_cluster_fraction) {
            return Err(format!(
                "min_cluster_fraction must lie in [0, 1], found {}",
                self.min_cluster_fraction
            ));
        }
        self.dbscan.validate()?;
        self.track.validate()?;
        self.ground.validate()
    }
}

/// Why perception cannot process a frame (nothing of its state changes then).
#[derive(Debug, Clone, PartialEq)]
pub enum PerceptionError {
    /// The settings or the program's heights are unusable.
    Config(String),
    /// The pose has a NaN or infinite component.
    Pose(Pose),
    /// A detection's mask is not the calibrated image's size.
    MaskSize {
        /// Index of the detection.
        index: usize,
        /// Its class name.
        class_name: String,
        /// The mask's `(width, height)`.
        mask: (u32, u32),
        /// The calibration's `(width, height)`.
        image: (u32, u32),
    },
    /// The segmenter failed.
    Segmenter(SegmentError),
}

impl fmt::Display for PerceptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Config(m) => write!(f, "invalid perception settings: {m}"),
            Self::Pose(p) => write!(f, "pose (x {}, y {}, yaw {}) is not finite", p.x, p.y, p.yaw),
            Self::MaskSize {
                index,
                class_name,
                mask,
                image,
            } => write!(
                f,
                "detection {index} (`{class_name}`): mask is {} x {} pixels but the calibrated image is {} x {}",
                mask.0, mask.1, image.0, image.1
            ),
            Self::Segmenter(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for PerceptionError {}

/// What one tick saw and dropped.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrameStats {
    /// Points in the cloud.
    pub points: usize,
    /// Points with a NaN or infinite coordinate, dropped.
    pub non_finite: usize,
    /// Points that project into the image.
    pub in_image: usize,
    /// Points in front of the camera but outside the image, or behind it.
    pub outside_image: usize,
    /// The ground used.
    pub ground: Option<Ground>,
    /// Obstacle points (`z_min < height < h_max`).
    pub obstacles: usize,
    /// Detections given.
    pub detections: usize,
    /// Detections scoring below the threshold.
    pub weak: usize,
    /// Detections whose class the program does not name.
    pub unknown_class: usize,
    /// Detections with an empty mask.
    pub empty_masks: usize,
    /// Detections whose mask holds no usable point.
    pub no_points: usize,
    /// Instances found (clusters kept).
    pub instances: usize,
    /// Selected points DBSCAN called noise.
    pub noise: usize,
    /// What the tracker did.
    pub tracks: TrackStats,
}

/// The cloud of one tick in the base and costmap frames, with each point's pixel.
#[derive(Debug, Clone, Default)]
pub struct Projection {
    /// Finite points in the base frame.
    pub base: Vec<[f64; 3]>,
    /// The same points in the costmap frame, z being the height above the ground.
    pub grid: Vec<[f64; 3]>,
    /// Each point's pixel as a mask bit index (`col * height + row`), or `u32::MAX`.
    pub pixel: Vec<u32>,
}

/// A pixel index meaning "not in the image".
const NO_PIXEL: u32 = u32::MAX;

impl Projection {
    /// Projects a LiDAR cloud; returns the number of non-finite points dropped. The
    /// costmap points get heights above the base's `z = 0` until [`Projection::place`].
    pub fn project(&mut self, calib: &Calibration, cloud: &[[f64; 3]]) -> usize {
        self.base.clear();
        self.pixel.clear();
        let base_from_lidar = calib.base_from_lidar();
        // As a matrix and a vector: cheaper per point than the quaternion.
        let rotation = base_from_lidar.rotation.to_rotation_matrix().into_inner();
        let translation = base_from_lidar.translation.vector;
        let (_, height) = calib.image_size();
        let finite = cloud.iter().filter(|p| p.iter().all(|v| v.is_finite()));
        for p in finite {
            self.base
                .push((rotation * nalgebra::Vector3::from(*p) + translation).into());
            let pixel = calib
                .pixel_of_lidar(*p)
                .map_or(NO_PIXEL, |Pixel { col, row }| col * height + row);
            self.pixel.push(pixel);
        }
        cloud.len() - self.base.len()
    }

    /// Places the points in the costmap frame at `pose`, with heights above `ground`.
    pub fn place(&mut self, pose: &Pose, ground: &Ground) {
        let (sin, cos) = pose.yaw.sin_cos();
        self.grid.clear();
        self.grid.extend(self.base.iter().map(|p| {
            let x = pose.x + cos * p[0] - sin * p[1];
            let y = pose.y + sin * p[0] + cos * p[1];
            [x, y, ground.height(p)]
        }));
    }

    /// Appends to `out` the costmap points whose pixel is in `mask` and whose height is
    /// above `min_height` (use `f64::NEG_INFINITY` for every height).
    pub fn select(&self, mask: &Mask, min_height: f64, out: &mut Vec<[f64; 3]>) {
        for (&pixel, p) in self.pixel.iter().zip(&self.grid) {
            if pixel != NO_PIXEL && mask.get_index(pixel) && p[2] > min_height {
                out.push(*p);
            }
        }
    }
}

/// Grounding across ticks: calibration, classes, heights, tracks and reused buffers.
#[derive(Debug, Clone)]
pub struct Perception {
    calib: Calibration,
    config: PerceptionConfig,
    classes: Classes,
    z_min: f64,
    h_max: f64,
    tracker: Tracker,
    tick: u64,
    projection: Projection,
    dbscan: Dbscan,
    selected: Vec<[f64; 3]>,
    instances: Vec<Instance>,
    stats: FrameStats,
}

impl Perception {
    /// Perception for a program (its vocabulary, prompt and `z_min`, `h_max`), or for
    /// any class name with the default parameters when `program` is `None`.
    pub fn new(
        calib: Calibration,
        program: Option<&Program>,
        config: PerceptionConfig,
    ) -> Result<Self, PerceptionError> {
        config.validate().map_err(PerceptionError::Config)?;
        let params = program.map(|p| p.params.clone()).unwrap_or_default();
        params.validate().map_err(|e| PerceptionError::Config(e.to_string()))?;
        let classes = program.map_or_else(Classes::open, Classes::from_program);
        Ok(Self {
            calib,
            tracker: Tracker::new(config.track),
            config,
            classes,
            z_min: params.z_min_m,
            h_max: params.h_max_m,
            tick: 0,
            projection: Projection::default(),
            dbscan: Dbscan::default(),
            selected: Vec::new(),
            instances: Vec::new(),
            stats: FrameStats::default(),
        })
    }

    /// The Grounded-SAM-2 prompt: every class the program names.
    pub fn prompt(&self) -> &str {
        self.classes.prompt()
    }

    /// The calibration.
    pub fn calibration(&self) -> &Calibration {
        &self.calib
    }

    /// The settings.
    pub fn config(&self) -> &PerceptionConfig {
        &self.config
    }

    /// What the last tick saw.
    pub fn stats(&self) -> &FrameStats {
        &self.stats
    }

    /// The live tracks with their class names.
    pub fn tracks(&self) -> impl Iterator<Item = (&str, &crate::track::Track)> {
        self.tracker.tracks().iter().map(|t| (self.classes.name(t.class), t))
    }

    /// The instances the last tick found.
    pub fn instances(&self) -> &[Instance] {
        &self.instances
    }

    /// The name of a class index (of an instance or a track).
    pub fn class_name(&self, class: usize) -> &str {
        self.classes.name(class)
    }

    /// Segments an image with the program's prompt, then processes the frame.
    pub fn segment_and_process(
        &mut self,
        segmenter: &mut dyn Segmenter,
        image: &EncodedImage,
        cloud: &[[f64; 3]],
        pose: Pose,
    ) -> Result<Frame, PerceptionError> {
        let detections = segmenter
            .segment(image, self.classes.prompt())
            .map_err(PerceptionError::Segmenter)?;
        self.process(cloud, &detections, pose)
    }

    /// One tick: a LiDAR cloud (LiDAR frame), the image's detections and the base's
    /// odometry pose in the costmap frame, into a frame for `Runtime::tick`.
    pub fn process(
        &mut self,
        cloud: &[[f64; 3]],
        detections: &[Detection],
        pose: Pose,
    ) -> Result<Frame, PerceptionError> {
        self.check(detections, &pose)?;
        let mut stats = FrameStats {
            points: cloud.len(),
            detections: detections.len(),
            ..FrameStats::default()
        };
        stats.non_finite = self.projection.project(&self.calib, cloud);
        stats.in_image = self.projection.pixel.iter().filter(|&&p| p != NO_PIXEL).count();
        stats.outside_image = self.projection.pixel.len() - stats.in_image;
        let ground = fit_ground(&self.projection.base, &self.config.ground);
        stats.ground = Some(ground);
        self.projection.place(&pose, &ground);
        let points = self.obstacles();
        stats.obstacles = points.len();
        self.find_instances(detections, &mut stats);
        let classes = &self.classes;
        let region = |class| classes.kind(class) == Some(Kind::Region);
        stats.tracks = self.tracker.update_with(self.tick, &self.instances, region);
        self.tick += 1;
        self.stats = stats;
        Ok(Frame {
            grid: self.config.grid,
            robot: pose,
            points,
            objects: self.objects(),
            params: Default::default(),
        })
    }

    /// Refuses a frame before anything changes.
    fn check(&self, detections: &[Detection], pose: &Pose) -> Result<(), PerceptionError> {
        if ![pose.x, pose.y, pose.yaw].iter().all(|v| v.is_finite()) {
            return Err(PerceptionError::Pose(*pose));
        }
        let image = self.calib.image_size();
        for (index, d) in detections.iter().enumerate() {
            let mask = (d.mask.width(), d.mask.height());
            if mask != image {
                return Err(PerceptionError::MaskSize {
                    index,
                    class_name: d.class_name.clone(),
                    mask,
                    image,
                });
            }
        }
        Ok(())
    }

    fn obstacles(&self) -> Vec<[f64; 3]> {
        let (lo, hi) = (self.z_min, self.h_max);
        self.projection
            .grid
            .iter()
            .filter(|p| lo < p[2] && p[2] < hi)
            .copied()
            .collect()
    }

    /// Selects, clusters and keeps the instances of every usable detection.
    fn find_instances(&mut self, detections: &[Detection], stats: &mut FrameStats) {
        self.instances.clear();
        for d in detections {
            if d.score.is_some_and(|s| s.is_nan() || s < self.config.score_threshold) {
                stats.weak += 1;
                continue;
            }
            let Some(class) = self.classes.resolve(&d.class_name) else {
                stats.unknown_class += 1;
                continue;
            };
            if d.mask.is_empty() {
                stats.empty_masks += 1;
                continue;
            }
            let region = self.classes.kind(class) == Some(Kind::Region);
            let min_height = if region { f64::NEG_INFINITY } else { self.z_min };
            self.selected.clear();
            self.projection.select(&d.mask, min_height, &mut self.selected);
            if self.selected.is_empty() {
                stats.no_points += 1;
                continue;
            }
            let before = self.instances.len();
            stats.noise += cluster_instances(
                &mut self.dbscan,
                &self.selected,
                &self.config,
                (class, d.score),
                &mut self.instances,
            );
            stats.instances += self.instances.len() - before;
        }
    }

    fn objects(&self) -> Vec<FrameObject> {
        let tracks = self.tracker.tracks().iter();
        tracks
            .filter_map(|t| {
                Some(FrameObject {
                    label: self.classes.name(t.class).to_string(),
                    bbox: t.bbox()?,
                    score: t.score,
                })
            })
            .collect()
    }

    /// Forgets every track, as after a relocalisation.
    pub fn reset(&mut self) {
        self.tracker.clear();
    }
}

/// Clusters one detection's points and appends its instances; returns the noise count.
pub fn cluster_instances(
    dbscan: &mut Dbscan,
    points: &[[f64; 3]],
    config: &PerceptionConfig,
    (class, score): (usize, Option<f64>),
    out: &mut Vec<Instance>,
) -> usize {
    let clusters = dbscan.run(points, &config.dbscan);
    let labels = dbscan.labels();
    let mut boxes: Vec<([f64; 4], usize)> =
        vec![([f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY], 0); clusters];
    let mut noise = 0;
    for (p, &label) in points.iter().zip(labels) {
        match boxes.get_mut(label as usize).filter(|_| label != NOISE) {
            Some((b, n)) => {
                *b = [b[0].min(p[0]), b[1].min(p[1]), b[2].max(p[0]), b[3].max(p[1])];
                *n += 1;
            }
            None => noise += 1,
        }
    }
    let largest = boxes
        .iter()
        .enumerate()
        .max_by_key(|(i, (_, n))| (*n, std::cmp::Reverse(*i)));
    let (largest, most) = largest.map_or((0, 0), |(i, &(_, n))| (i, n));
    match config.instances {
        InstancePolicy::Largest => boxes = boxes.get(largest).copied().into_iter().collect(),
        InstancePolicy::Each => boxes.retain(|&(_, n)| n as f64 >= config.min_cluster_fraction * most as f64),
    }
    out.extend(boxes.into_iter().map(|(bbox, points)| Instance {
        class,
        bbox,
        points,
        score,
    }));
    noise
}
