//! The simulated sensors, on `perception::synth`'s ray caster: a MID-360-like LiDAR
//! (360 degrees, -7 to 52 degrees of elevation, mounted 0.8 m up and tilted 20 degrees
//! towards the ground, range noise, a range limit, the pattern shifted every frame as
//! the real sensor's non-repeating scan is) and a pinhole camera whose label masks are
//! what Grounded-SAM-2 would return for the grounding prompt.
//!
//! Both cull the world's boxes before casting: the LiDAR by azimuth sector in its own
//! frame (a box's bounding cone), the camera by its field of view; a culled box is one
//! no ray of that sector or image could hit, so culling changes no return.

use crate::world::{Body, World};
use nalgebra::{Isometry3, Point3, Vector3};
use perception::calib::Calibration;
use perception::mask::Mask;
use perception::synth::{rig_calibration, world_from_base, ScanPattern, Scene};
use perception::Detection;
use runtime::frame::Pose;
use std::f64::consts::PI;

/// The sensors' settings.
#[derive(Debug, Clone, PartialEq)]
pub struct RigConfig {
    /// Lowest and highest elevation in the LiDAR frame, degrees.
    pub elevation_deg: (f64, f64),
    /// Elevation step, degrees.
    pub elevation_step_deg: f64,
    /// Azimuth step, degrees (over 360).
    pub azimuth_step_deg: f64,
    /// Returns beyond this are lost, m.
    pub max_range_m: f64,
    /// Standard deviation of the range noise, m.
    pub range_noise_m: f64,
    /// Image width and height, pixels.
    pub image: (u32, u32),
    /// Horizontal field of view, degrees.
    pub fov_deg: f64,
    /// Camera height, m.
    pub camera_height_m: f64,
    /// Camera pitch towards the ground, degrees.
    pub camera_pitch_deg: f64,
    /// The camera sees no farther, m.
    pub camera_range_m: f64,
}

impl Default for RigConfig {
    /// MID-360: -7 to 52 degrees; rays every 1.5 degrees of azimuth and 2 of elevation (a
    /// tenth of a second of the real sensor's 200,000 points per second, spread
    /// evenly); 2 cm range noise (its 1-sigma figure); 40 m range. A D455-like camera:
    /// 87 degrees wide, 96 x 64 pixels, 0.9 m up, pitched 10 degrees down.
    fn default() -> Self {
        Self {
            elevation_deg: (-7.0, 52.0),
            elevation_step_deg: 2.0,
            azimuth_step_deg: 1.5,
            max_range_m: 40.0,
            range_noise_m: 0.02,
            image: (96, 64),
            fov_deg: 87.0,
            camera_height_m: 0.9,
            camera_pitch_deg: 10.0,
            camera_range_m: 15.0,
        }
    }
}

/// Azimuth sectors of one scan.
const SECTORS: usize = 12;

/// The sensors of one run, with their noise generator.
#[derive(Debug, Clone)]
pub struct Rig {
    config: RigConfig,
    calib: Calibration,
    rng: fastrand::Rng,
}

impl Rig {
    /// The rig of `config` (the paper's LiDAR mount, `perception::synth::rig_calibration`),
    /// its noise seeded with `seed`.
    pub fn new(config: RigConfig, seed: u64) -> Result<Self, String> {
        let (w, h) = config.image;
        let calib = rig_calibration(w, h, config.fov_deg, config.camera_height_m, config.camera_pitch_deg)
            .map_err(|e| e.to_string())?;
        Ok(Self {
            config,
            calib,
            rng: fastrand::Rng::with_seed(seed),
        })
    }

    /// The calibration both sensors share.
    pub fn calibration(&self) -> &Calibration {
        &self.calib
    }

    /// One LiDAR frame at `pose`: points in the LiDAR frame.
    pub fn lidar(&mut self, world: &World, pose: &Pose) -> Vec<[f64; 3]> {
        let c = &self.config;
        // The real scan never repeats: each frame starts at another fraction of a step.
        let (de, da) = (
            self.rng.f64() * c.elevation_step_deg,
            self.rng.f64() * c.azimuth_step_deg,
        );
        let lidar_from_world = (world_from_base(pose) * self.calib.base_from_lidar()).inverse();
        let width = 360.0 / SECTORS as f64;
        let mut points = Vec::new();
        for k in 0..SECTORS {
            let first = -180.0 + k as f64 * width + da;
            let last = first + width - c.azimuth_step_deg * 0.5;
            let (lo, hi) = (first.to_radians(), last.to_radians());
            let cuboids = world
                .lidar
                .iter()
                .filter(|b| in_sector(b, &lidar_from_world, (lo, hi), c.max_range_m))
                .map(|b| b.cuboid.clone())
                .collect();
            let scene = Scene {
                cuboids,
                ground_label: None,
            };
            let pattern = ScanPattern {
                elevation: (c.elevation_deg.0 + de, c.elevation_deg.1, c.elevation_step_deg),
                azimuth: (first, last, c.azimuth_step_deg),
                max_range: c.max_range_m,
            };
            points.extend(scene.lidar_scan(&self.calib, pose, &pattern));
        }
        self.add_noise(&mut points);
        points
    }

    /// Moves every return along its ray by Gaussian noise.
    fn add_noise(&mut self, points: &mut [[f64; 3]]) {
        let sigma = self.config.range_noise_m;
        if sigma <= 0.0 {
            return;
        }
        for p in points.iter_mut() {
            let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            if r > 1e-9 {
                let scale = (r + sigma * gaussian(&mut self.rng)) / r;
                *p = [p[0] * scale, p[1] * scale, p[2] * scale];
            }
        }
    }

    /// The masks a segmenter prompted with `prompt` returns at `pose`: one per visible
    /// thing whose class `answers` maps to a phrase of the prompt, named by that phrase.
    pub fn camera(&self, world: &World, pose: &Pose, answers: &dyn Fn(&str) -> Option<String>) -> Vec<Detection> {
        let world_from_camera =
            world_from_base(pose) * self.calib.base_from_lidar() * self.calib.camera_from_lidar().inverse();
        let camera_from_world = world_from_camera.inverse();
        let cuboids = world
            .camera
            .iter()
            .filter(|b| in_view(b, &camera_from_world, self.config.fov_deg, self.config.camera_range_m))
            .map(|b| b.cuboid.clone())
            .collect();
        let scene = Scene {
            cuboids,
            ground_label: Some(GROUND.to_string()),
        };
        let mut detections = Vec::new();
        for d in scene.render_masks(&self.calib, pose) {
            if d.class_name == GROUND {
                detections.extend(self.ground_masks(world, &world_from_camera, &d.mask, answers));
            } else if let Some(phrase) = answers(&d.class_name) {
                detections.push(Detection {
                    class_name: phrase,
                    ..d
                });
            }
        }
        detections
    }

    /// Splits the visible ground into one mask per region (regions may overlap).
    fn ground_masks(
        &self,
        world: &World,
        world_from_camera: &Isometry3<f64>,
        ground: &Mask,
        answers: &dyn Fn(&str) -> Option<String>,
    ) -> Vec<Detection> {
        let asked: Vec<(usize, String)> = world
            .ground
            .iter()
            .enumerate()
            .filter_map(|(i, r)| answers(&r.class).map(|p| (i, p)))
            .collect();
        if asked.is_empty() {
            return Vec::new();
        }
        let Ok(blank) = Mask::new(ground.width(), ground.height()) else {
            return Vec::new();
        };
        let mut masks: Vec<Option<Mask>> = vec![None; asked.len()];
        let origin = world_from_camera.translation.vector;
        for row in 0..ground.height() {
            for col in 0..ground.width() {
                if !ground.get(col, row) {
                    continue;
                }
                let Some(p) = self.ground_point(world_from_camera, &origin, col, row) else {
                    continue;
                };
                for (slot, (i, _)) in asked.iter().enumerate() {
                    let region = &world.ground[*i];
                    if region.bbox.contains(p) && region.polygon.contains(p) {
                        masks[slot].get_or_insert_with(|| blank.clone()).set(col, row);
                    }
                }
            }
        }
        asked
            .into_iter()
            .zip(masks)
            .filter_map(|((_, phrase), mask)| {
                Some(Detection {
                    class_name: phrase,
                    score: Some(1.0),
                    bbox: None,
                    mask: mask?,
                })
            })
            .collect()
    }

    /// Where the ray through a pixel meets the ground, if it does.
    fn ground_point(
        &self,
        world_from_camera: &Isometry3<f64>,
        origin: &Vector3<f64>,
        col: u32,
        row: u32,
    ) -> Option<[f64; 2]> {
        let ray = self.calib.ray_through(f64::from(col), f64::from(row))?;
        let dir = world_from_camera.rotation * Vector3::from(ray);
        if dir.z >= -1e-12 {
            return None;
        }
        let t = -origin.z / dir.z;
        Some([origin.x + t * dir.x, origin.y + t * dir.y])
    }
}

/// The class name of the visible ground before it is split into regions.
const GROUND: &str = "\u{0}ground";

/// A standard normal draw (Box-Muller).
fn gaussian(rng: &mut fastrand::Rng) -> f64 {
    let u = rng.f64().max(1e-300);
    let v = rng.f64();
    (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
}

/// Whether a ray of the azimuth interval `[lo, hi]` (LiDAR frame, radians) within `range`
/// could hit the body: its bounding sphere's cone of directions meets the sector.
fn in_sector(body: &Body, lidar_from_world: &Isometry3<f64>, (lo, hi): (f64, f64), range: f64) -> bool {
    let c = lidar_from_world * Point3::from(body.cuboid.center);
    let d = c.coords.norm();
    if d <= body.radius {
        return true;
    }
    if d - body.radius > range {
        return false;
    }
    let rho = (body.radius / d).asin();
    let elevation = (c.z / d).asin();
    let cos_e = elevation.cos();
    if elevation.abs() + rho >= PI / 2.0 || rho.sin() >= cos_e {
        return true;
    }
    let half = (rho.sin() / cos_e).asin();
    let azimuth = c.y.atan2(c.x);
    let gap = |a: f64| {
        let centre = (lo + hi) / 2.0;
        runtime::tracker::wrap(a - centre).abs()
    };
    gap(azimuth) <= (hi - lo) / 2.0 + half + 1e-9
}

/// Whether the body can appear in the image: in front of the camera, within range, and
/// its bounding sphere within the field of view's cone.
fn in_view(body: &Body, camera_from_world: &Isometry3<f64>, fov_deg: f64, range: f64) -> bool {
    let c = camera_from_world * Point3::from(body.cuboid.center);
    let d = c.coords.norm();
    if d <= body.radius {
        return true;
    }
    if d - body.radius > range || c.z < -body.radius {
        return false;
    }
    // The image's corners lie at most this far off the optical axis (a generous cone).
    let half_diagonal = (fov_deg.to_radians() / 2.0).tan() * 1.5;
    let off_axis = (c.z / d).clamp(-1.0, 1.0).acos();
    off_axis - (body.radius / d).asin() <= half_diagonal.atan()
}
