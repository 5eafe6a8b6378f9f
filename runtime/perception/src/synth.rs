//! Synthetic sensor data with exact geometry: boxes standing on a flat ground, seen by a
//! ray-cast LiDAR and a pinhole camera. Tests, benchmarks and simulators use it to make
//! clouds and masks whose true answer is known.

use crate::calib::{transform, Calibration};
use crate::mask::Mask;
use crate::segment::Detection;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use runtime::frame::Pose;

/// A box standing in the scene, in the costmap frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Cuboid {
    /// Class name its mask is given.
    pub label: String,
    /// Centre `[x, y, z]`; a box on the ground has `z = size[2] / 2`.
    pub center: [f64; 3],
    /// Edge lengths along its own x, y, z.
    pub size: [f64; 3],
    /// Heading about z, radians.
    pub yaw: f64,
}

impl Cuboid {
    /// A box of `size` standing on the ground at `(x, y)`, axis-aligned.
    pub fn on_ground(label: &str, x: f64, y: f64, size: [f64; 3]) -> Self {
        Self {
            label: label.to_string(),
            center: [x, y, size[2] / 2.0],
            size,
            yaw: 0.0,
        }
    }

    /// The distance along a ray (in multiples of `dir`) to the box, if it is hit in front.
    fn hit(&self, origin: &[f64; 3], dir: &[f64; 3]) -> Option<f64> {
        // Into the box's frame: translate by -center, rotate by -yaw about z.
        let (sin, cos) = self.yaw.sin_cos();
        let rel = [
            origin[0] - self.center[0],
            origin[1] - self.center[1],
            origin[2] - self.center[2],
        ];
        let o = [cos * rel[0] + sin * rel[1], -sin * rel[0] + cos * rel[1], rel[2]];
        let d = [cos * dir[0] + sin * dir[1], -sin * dir[0] + cos * dir[1], dir[2]];
        let (mut near, mut far) = (f64::NEG_INFINITY, f64::INFINITY);
        for ((o, d), size) in o.iter().zip(&d).zip(&self.size) {
            let half = size / 2.0;
            if d.abs() < 1e-15 {
                if o.abs() > half {
                    return None;
                }
                continue;
            }
            let (a, b) = ((-half - o) / d, (half - o) / d);
            near = near.max(a.min(b));
            far = far.min(a.max(b));
        }
        (near <= far && near > 1e-9).then_some(near)
    }
}

/// A scene: boxes on the `z = 0` ground.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// The boxes.
    pub cuboids: Vec<Cuboid>,
    /// When set, the ground is a region with this class name and gets a mask too.
    pub ground_label: Option<String>,
}

/// A LiDAR's rays: elevations and azimuths in degrees in the LiDAR frame, inclusive ranges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanPattern {
    /// `(lowest, highest, step)` elevation, degrees (positive up).
    pub elevation: (f64, f64, f64),
    /// `(first, last, step)` azimuth, degrees (positive to the left).
    pub azimuth: (f64, f64, f64),
    /// Returns beyond this are missing, metres.
    pub max_range: f64,
}

/// The base's pose in the costmap frame as a 3-D isometry (the base on the ground).
pub fn world_from_base(pose: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(pose.x, pose.y, 0.0),
        UnitQuaternion::from_euler_angles(0.0, 0.0, pose.yaw),
    )
}

fn steps((first, last, step): (f64, f64, f64)) -> impl Iterator<Item = f64> {
    let n = if step > 0.0 && last >= first {
        ((last - first) / step + 1e-9).floor() as usize + 1
    } else {
        0
    };
    (0..n).map(move |i| (first + step * i as f64).to_radians())
}

/// What a ray hits first: `(distance, Some(box index))` or the ground `(distance, None)`.
type Hit = (f64, Option<usize>);

impl Scene {
    /// The first thing a world-frame ray hits.
    fn cast(&self, origin: &[f64; 3], dir: &[f64; 3]) -> Option<Hit> {
        let ground = (dir[2] < 0.0 && origin[2] > 0.0).then(|| (-origin[2] / dir[2], None));
        let boxes = self
            .cuboids
            .iter()
            .enumerate()
            .filter_map(|(i, c)| c.hit(origin, dir).map(|t| (t, Some(i))));
        ground.into_iter().chain(boxes).min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// The points a LiDAR at `pose` returns, in the LiDAR frame.
    pub fn lidar_scan(&self, calib: &Calibration, pose: &Pose, pattern: &ScanPattern) -> Vec<[f64; 3]> {
        let world_from_lidar = world_from_base(pose) * calib.base_from_lidar();
        let origin = world_from_lidar.translation.vector.into();
        let rotation = world_from_lidar.rotation.to_rotation_matrix().into_inner();
        let mut points = Vec::new();
        // Each azimuth's sine and cosine once per scan, not once per ray.
        let azimuths: Vec<(f64, f64)> = steps(pattern.azimuth).map(|a| (a.cos(), a.sin())).collect();
        for elevation in steps(pattern.elevation) {
            let (cos_e, sin_e) = (elevation.cos(), elevation.sin());
            for &(cos_a, sin_a) in &azimuths {
                let local = Vector3::new(cos_e * cos_a, cos_e * sin_a, sin_e);
                let dir = (rotation * local).into();
                if let Some((t, _)) = self.cast(&origin, &dir).filter(|h| h.0 <= pattern.max_range) {
                    points.push((local * t).into());
                }
            }
        }
        points
    }

    /// One mask per box (and for the ground when it has a label), rendered at pixel
    /// centres with occlusion; boxes out of view get no detection.
    pub fn render_masks(&self, calib: &Calibration, pose: &Pose) -> Vec<Detection> {
        let (width, height) = calib.image_size();
        let world_from_camera = world_from_base(pose) * calib.base_from_lidar() * calib.camera_from_lidar().inverse();
        let origin = world_from_camera.translation.vector.into();
        let rotation = world_from_camera.rotation.to_rotation_matrix().into_inner();
        let Ok(blank) = Mask::new(width, height) else {
            return Vec::new();
        };
        let mut masks: Vec<Option<Mask>> = vec![None; self.cuboids.len() + 1];
        for row in 0..height {
            for col in 0..width {
                let Some(ray) = calib.ray_through(f64::from(col), f64::from(row)) else {
                    continue;
                };
                let dir = (rotation * Vector3::from(ray)).into();
                let Some((_, hit)) = self.cast(&origin, &dir) else {
                    continue;
                };
                let slot = hit.unwrap_or(self.cuboids.len());
                if let Some(entry) = masks.get_mut(slot) {
                    entry.get_or_insert_with(|| blank.clone()).set(col, row);
                }
            }
        }
        let names = self
            .cuboids
            .iter()
            .map(|c| Some(c.label.clone()))
            .chain([self.ground_label.clone()]);
        names
            .zip(masks)
            .filter_map(|(name, mask)| {
                Some(Detection {
                    class_name: name?,
                    score: Some(1.0),
                    bbox: None,
                    mask: mask?,
                })
            })
            .collect()
    }
}

/// A calibration like the paper's robot: a camera looking forward from 0.6 m and a
/// LiDAR at 0.8 m tilted 20 degrees towards the ground, both at the front of the base;
/// `fov_deg` is the horizontal field of view.
pub fn paper_calibration(width: u32, height: u32, fov_deg: f64) -> Result<Calibration, crate::calib::CalibError> {
    rig_calibration(width, height, fov_deg, 0.6, 0.0)
}

/// The paper's LiDAR mount with a camera at `camera_height` metres, pitched down by
/// `pitch_deg`, 0.25 m ahead of the base and 0.05 m to its left.
pub fn rig_calibration(
    width: u32,
    height: u32,
    fov_deg: f64,
    camera_height: f64,
    pitch_deg: f64,
) -> Result<Calibration, crate::calib::CalibError> {
    let f = f64::from(width) / 2.0 / (fov_deg.to_radians() / 2.0).tan();
    let intrinsics = crate::calib::Intrinsics {
        fx: f,
        fy: f,
        cx: (f64::from(width) - 1.0) / 2.0,
        cy: (f64::from(height) - 1.0) / 2.0,
        skew: 0.0,
    };
    let base_from_lidar = Isometry3::from_parts(
        Translation3::new(0.2, 0.0, 0.8),
        UnitQuaternion::from_euler_angles(0.0, 20f64.to_radians(), 0.0),
    );
    let base_from_camera_body = Isometry3::from_parts(
        Translation3::new(0.25, 0.05, camera_height),
        UnitQuaternion::from_euler_angles(0.0, pitch_deg.to_radians(), 0.0),
    );
    let camera_from_base = Isometry3::from_parts(Translation3::identity(), crate::calib::optical_from_body())
        * base_from_camera_body.inverse();
    let camera_from_lidar = camera_from_base * base_from_lidar;
    Calibration::new((width, height), intrinsics, None, camera_from_lidar, base_from_lidar)
}

/// Applies the LiDAR's pose at `pose` to LiDAR points, giving costmap-frame points.
pub fn lidar_to_world(calib: &Calibration, pose: &Pose, points: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let world_from_lidar = world_from_base(pose) * calib.base_from_lidar();
    points.iter().map(|p| transform(&world_from_lidar, *p)).collect()
}

/// Records a drive through a scene as `normc ground --sequence` reads it: `calib.yaml`,
/// per pose `frame_NNN.pcd` (the LiDAR cloud) and `frame_NNN.json` (a Grounded-SAM-2
/// result), and `frames.csv` listing them with the poses.
pub fn record(
    scene: &Scene,
    calib: &Calibration,
    poses: &[Pose],
    pattern: &ScanPattern,
    dir: &std::path::Path,
) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(dir.join("calib.yaml"), calib.to_yaml())?;
    let mut list = String::from("cloud,masks,x,y,yaw\n");
    for (k, pose) in poses.iter().enumerate() {
        let (cloud, masks) = (format!("frame_{k:03}.pcd"), format!("frame_{k:03}.json"));
        let points = scene.lidar_scan(calib, pose, pattern);
        std::fs::write(dir.join(&cloud), crate::cloud::write_pcd(&points))?;
        let detections = scene.render_masks(calib, pose);
        std::fs::write(
            dir.join(&masks),
            crate::segment::write_gsam2(&detections, calib.image_size()),
        )?;
        list += &format!("{cloud},{masks},{},{},{}\n", pose.x, pose.y, pose.yaw);
    }
    std::fs::write(dir.join("frames.csv"), list)
}

/// A street for demonstrations: a parked car on the right, a person on the left, a
/// traffic cone ahead, on a road.
pub fn demo_street() -> (Scene, ScanPattern) {
    let mut car = Cuboid::on_ground("car", 7.0, -2.0, [4.2, 1.8, 1.5]);
    car.yaw = 0.1;
    let scene = Scene {
        cuboids: vec![
            car,
            Cuboid::on_ground("person", 5.0, 1.5, [0.5, 0.5, 1.7]),
            Cuboid::on_ground("traffic cone", 4.0, 0.3, [0.4, 0.4, 0.5]),
        ],
        ground_label: Some("road".into()),
    };
    let pattern = ScanPattern {
        elevation: (-2.0, 19.0, 0.2),
        azimuth: (-45.0, 45.0, 0.3),
        max_range: 40.0,
    };
    (scene, pattern)
}
