//! The sensor calibration: the camera's image size, pinhole intrinsics and optional
//! Brown-Conrady distortion, and where the camera and the base sit relative to the LiDAR.
//!
//! Frames follow REP-103 and REP-105: the LiDAR and the base are x forward, y left,
//! z up; the camera's optical frame is z forward, x right, y down. Transforms are named
//! `x_from_y`: `camera_from_lidar * p_lidar` is the point in the camera frame. The file
//! format (YAML, accepting ROS CameraInfo keys) is documented in the crate's README.

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;
use std::fmt;

/// Why a calibration cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub enum CalibError {
    /// The text is not YAML of the calibration's shape.
    Syntax(String),
    /// A value is missing, out of range, or given twice.
    Invalid(String),
}

impl fmt::Display for CalibError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax(m) => write!(f, "not a calibration file: {m}"),
            Self::Invalid(m) => write!(f, "invalid calibration: {m}"),
        }
    }
}

impl std::error::Error for CalibError {}

fn invalid(message: impl Into<String>) -> CalibError {
    CalibError::Invalid(message.into())
}

/// Pinhole intrinsics in pixels; pixel centres sit at whole coordinates (OpenCV, ROS).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intrinsics {
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels.
    pub cx: f64,
    /// Principal point y, pixels.
    pub cy: f64,
    /// Skew (`K[0][1]`), usually 0.
    pub skew: f64,
}

/// Brown-Conrady distortion as OpenCV computes it (ROS `plumb_bob` and `rational_polynomial`).
///
/// For normalised coordinates `(x, y)` with `r2 = x^2 + y^2`:
/// `radial = (1 + k1 r2 + k2 r2^2 + k3 r2^3) / (1 + k4 r2 + k5 r2^2 + k6 r2^3)`,
/// `x' = x radial + 2 p1 x y + p2 (r2 + 2 x^2)`, `y' = y radial + p1 (r2 + 2 y^2) + 2 p2 x y`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Distortion {
    /// Radial coefficients `k1..k6` (`k4..k6` are the rational model's denominator).
    pub k: [f64; 6],
    /// Tangential coefficients `p1, p2`.
    pub p: [f64; 2],
}

impl Distortion {
    /// Reads OpenCV's coefficient order: `k1, k2, p1, p2[, k3[, k4, k5, k6]]`.
    pub fn from_coefficients(d: &[f64]) -> Result<Option<Self>, CalibError> {
        if !matches!(d.len(), 0 | 4 | 5 | 8) {
            return Err(invalid(format!(
                "{} distortion coefficients; expected 4 or 5 (plumb_bob: k1 k2 p1 p2 k3) or 8 (rational_polynomial)",
                d.len()
            )));
        }
        if let Some(v) = d.iter().find(|v| !v.is_finite()) {
            return Err(invalid(format!("distortion coefficient {v} is not finite")));
        }
        if d.iter().all(|&v| v == 0.0) {
            return Ok(None);
        }
        let at = |i: usize| d.get(i).copied().unwrap_or(0.0);
        Ok(Some(Self {
            k: [at(0), at(1), at(4), at(5), at(6), at(7)],
            p: [at(2), at(3)],
        }))
    }

    /// The radial factor at `r2`.
    fn radial(&self, r2: f64) -> f64 {
        let [k1, k2, k3, k4, k5, k6] = self.k;
        (1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1.0 + r2 * (k4 + r2 * (k5 + r2 * k6)))
    }

    /// Distorts normalised coordinates.
    pub fn apply(&self, x: f64, y: f64) -> (f64, f64) {
        let r2 = x * x + y * y;
        let radial = self.radial(r2);
        let [p1, p2] = self.p;
        let xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
        let yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
        (xd, yd)
    }

    /// Inverts [`Distortion::apply`] by fixed-point iteration; `None` when it does not converge.
    pub fn remove(&self, xd: f64, yd: f64) -> Option<(f64, f64)> {
        let (mut x, mut y) = (xd, yd);
        for _ in 0..100 {
            let (dx, dy) = self.apply(x, y);
            let (ex, ey) = (dx - xd, dy - yd);
            if ex.abs() < 1e-14 && ey.abs() < 1e-14 {
                return Some((x, y));
            }
            x -= ex;
            y -= ey;
        }
        None
    }

    /// The normalised radius up to which `r * radial(r)` grows, so that a projection
    /// cannot fold a point from far outside the view back into the image.
    fn monotone_radius(&self) -> f64 {
        const STEP: f64 = 1e-3;
        const LIMIT: f64 = 10.0;
        let f = |r: f64| r * self.radial(r * r);
        let mut r = 0.0;
        let mut last = 0.0;
        while r < LIMIT {
            let next = f(r + STEP);
            if !next.is_finite() || next <= last {
                return r;
            }
            last = next;
            r += STEP;
        }
        f64::INFINITY
    }
}

/// A pixel of the image: column and row from the top-left corner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pixel {
    /// Column, `0..width`.
    pub col: u32,
    /// Row, `0..height`.
    pub row: u32,
}

/// A checked calibration with what projection needs precomputed.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    width: u32,
    height: u32,
    intrinsics: Intrinsics,
    distortion: Option<Distortion>,
    camera_from_lidar: Isometry3<f64>,
    base_from_lidar: Isometry3<f64>,
    /// `camera_from_lidar` as a matrix and a translation, for the per-point loop.
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
    /// Squared normalised radius beyond which a distorted projection could fold.
    max_r2: f64,
}

/// Points closer than this along the optical axis (metres) are not projected.
pub const MIN_DEPTH_M: f64 = 1e-3;

impl Calibration {
    /// Checks the values and builds a calibration.
    pub fn new(
        (width, height): (u32, u32),
        intrinsics: Intrinsics,
        distortion: Option<Distortion>,
        camera_from_lidar: Isometry3<f64>,
        base_from_lidar: Isometry3<f64>,
    ) -> Result<Self, CalibError> {
        let pixels = u64::from(width) * u64::from(height);
        if pixels == 0 || pixels > crate::mask::MAX_PIXELS {
            return Err(invalid(format!(
                "image size {width} x {height} is empty or larger than {} pixels",
                crate::mask::MAX_PIXELS
            )));
        }
        let Intrinsics { fx, fy, cx, cy, skew } = intrinsics;
        if [fx, fy, cx, cy, skew].iter().any(|v| !v.is_finite()) || fx <= 0.0 || fy <= 0.0 {
            return Err(invalid(format!(
                "intrinsics fx {fx}, fy {fy}, cx {cx}, cy {cy}, skew {skew}: focal lengths must be finite and positive"
            )));
        }
        for (name, iso) in [
            ("camera_from_lidar", &camera_from_lidar),
            ("base_from_lidar", &base_from_lidar),
        ] {
            let finite = iso
                .translation
                .vector
                .iter()
                .chain(iso.rotation.coords.iter())
                .all(|v| v.is_finite());
            if !finite {
                return Err(invalid(format!("{name} is not finite")));
            }
        }
        let max_r = distortion.map_or(f64::INFINITY, |d| d.monotone_radius());
        Ok(Self {
            width,
            height,
            intrinsics,
            distortion,
            rotation: camera_from_lidar.rotation.to_rotation_matrix().into_inner(),
            translation: camera_from_lidar.translation.vector,
            camera_from_lidar,
            base_from_lidar,
            max_r2: max_r * max_r,
        })
    }

    /// Reads a calibration file (YAML, or JSON, which is YAML).
    pub fn from_yaml(text: &str) -> Result<Self, CalibError> {
        let raw: RawCalibration = serde_yaml::from_str(text).map_err(|e| CalibError::Syntax(e.to_string()))?;
        raw.resolve()
    }

    /// The calibration as a file [`Calibration::from_yaml`] reads (transforms as
    /// translations and `[x, y, z, w]` quaternions).
    pub fn to_yaml(&self) -> String {
        let k = &self.intrinsics;
        let transform = |name: &str, iso: &Isometry3<f64>| {
            let t = iso.translation.vector;
            let q = iso.rotation.coords;
            format!(
                "{name}:\n  translation: [{}, {}, {}]\n  quaternion: [{}, {}, {}, {}]\n",
                t.x, t.y, t.z, q.x, q.y, q.z, q.w
            )
        };
        let mut text = format!(
            "image_width: {}\nimage_height: {}\ncamera_matrix: [{}, {}, {}, 0, {}, {}, 0, 0, 1]\n",
            self.width, self.height, k.fx, k.skew, k.cx, k.fy, k.cy
        );
        if let Some(d) = &self.distortion {
            let [k1, k2, k3, k4, k5, k6] = d.k;
            let [p1, p2] = d.p;
            text += &format!("distortion_coefficients: [{k1}, {k2}, {p1}, {p2}, {k3}, {k4}, {k5}, {k6}]\n");
        }
        text += &transform("camera_from_lidar", &self.camera_from_lidar);
        text += &transform("base_from_lidar", &self.base_from_lidar);
        text
    }

    /// Image size `(width, height)` in pixels.
    pub fn image_size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The pinhole intrinsics.
    pub fn intrinsics(&self) -> Intrinsics {
        self.intrinsics
    }

    /// The distortion, if any.
    pub fn distortion(&self) -> Option<Distortion> {
        self.distortion
    }

    /// The LiDAR's pose in the camera's optical frame.
    pub fn camera_from_lidar(&self) -> Isometry3<f64> {
        self.camera_from_lidar
    }

    /// The LiDAR's pose in the robot's base frame.
    pub fn base_from_lidar(&self) -> Isometry3<f64> {
        self.base_from_lidar
    }

    /// Projects a point of the camera's optical frame to image coordinates `(u, v)`;
    /// `None` behind the camera, or where distortion would fold the point into view.
    pub fn project_camera(&self, p: [f64; 3]) -> Option<[f64; 2]> {
        let [x, y, z] = p;
        if z.is_nan() || z <= MIN_DEPTH_M {
            return None;
        }
        let (mut xn, mut yn) = (x / z, y / z);
        if let Some(d) = &self.distortion {
            if xn * xn + yn * yn > self.max_r2 {
                return None;
            }
            (xn, yn) = d.apply(xn, yn);
        }
        let k = &self.intrinsics;
        Some([k.fx * xn + k.skew * yn + k.cx, k.fy * yn + k.cy])
    }

    /// The pixel a LiDAR point lands on, if it is in front of the camera and inside the image.
    pub fn pixel_of_lidar(&self, p: [f64; 3]) -> Option<Pixel> {
        let c = self.rotation * Vector3::from(p) + self.translation;
        let [u, v] = self.project_camera([c.x, c.y, c.z])?;
        self.pixel_at(u, v)
    }

    /// The pixel holding image coordinates `(u, v)`: pixel `i` spans `[i - 0.5, i + 0.5)`.
    pub fn pixel_at(&self, u: f64, v: f64) -> Option<Pixel> {
        let (col, row) = (u + 0.5, v + 0.5);
        let inside = col >= 0.0 && row >= 0.0 && col < f64::from(self.width) && row < f64::from(self.height);
        // Inside the image both are non-negative, so truncation is the floor.
        inside.then_some(Pixel {
            col: col as u32,
            row: row as u32,
        })
    }

    /// The ray through image coordinates `(u, v)` as a direction in the optical frame with z = 1.
    pub fn ray_through(&self, u: f64, v: f64) -> Option<[f64; 3]> {
        let k = &self.intrinsics;
        let yd = (v - k.cy) / k.fy;
        let xd = (u - k.cx - k.skew * yd) / k.fx;
        let (x, y) = match &self.distortion {
            Some(d) => d.remove(xd, yd)?,
            None => (xd, yd),
        };
        Some([x, y, 1.0])
    }
}

/// The calibration file as written; [`RawCalibration::resolve`] checks it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCalibration {
    #[serde(alias = "width")]
    image_width: u32,
    #[serde(alias = "height")]
    image_height: u32,
    fx: Option<f64>,
    fy: Option<f64>,
    cx: Option<f64>,
    cy: Option<f64>,
    #[serde(alias = "K", alias = "k")]
    camera_matrix: Option<RosMatrix>,
    distortion_model: Option<String>,
    #[serde(alias = "D", alias = "d", alias = "distortion")]
    distortion_coefficients: Option<RosMatrix>,
    camera_from_lidar: RawTransform,
    base_from_lidar: RawTransform,
    // ROS CameraInfo keys this crate does not need; accepted so the file can be shared.
    #[allow(dead_code)]
    camera_name: Option<serde_yaml::Value>,
    #[allow(dead_code)]
    #[serde(alias = "R", alias = "r")]
    rectification_matrix: Option<serde_yaml::Value>,
    #[allow(dead_code)]
    #[serde(alias = "P", alias = "p")]
    projection_matrix: Option<serde_yaml::Value>,
}

/// A ROS matrix: `{rows, cols, data}` or a plain list.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RosMatrix {
    Ros { rows: usize, cols: usize, data: Vec<f64> },
    List(Vec<f64>),
}

impl RosMatrix {
    fn data(&self, name: &str) -> Result<&[f64], CalibError> {
        match self {
            Self::Ros { rows, cols, data } if rows * cols != data.len() => Err(invalid(format!(
                "{name}: rows {rows} x cols {cols} does not match {} values",
                data.len()
            ))),
            Self::Ros { data, .. } | Self::List(data) => Ok(data),
        }
    }
}

impl RawCalibration {
    fn resolve(self) -> Result<Calibration, CalibError> {
        let intrinsics = self.intrinsics()?;
        let distortion = self.distortion()?;
        let camera_from_lidar = self.camera_from_lidar.resolve("camera_from_lidar")?;
        let base_from_lidar = self.base_from_lidar.resolve("base_from_lidar")?;
        Calibration::new(
            (self.image_width, self.image_height),
            intrinsics,
            distortion,
            camera_from_lidar,
            base_from_lidar,
        )
    }

    fn intrinsics(&self) -> Result<Intrinsics, CalibError> {
        let named = [self.fx, self.fy, self.cx, self.cy];
        match (&self.camera_matrix, named) {
            (Some(_), named) if named.iter().any(Option::is_some) => Err(invalid(
                "give the intrinsics once: either fx, fy, cx, cy or camera_matrix",
            )),
            (Some(m), _) => match *m.data("camera_matrix")? {
                [fx, skew, cx, a, fy, cy, b, c, d] if [a, b, c, d] == [0.0, 0.0, 0.0, 1.0] => {
                    Ok(Intrinsics { fx, fy, cx, cy, skew })
                }
                ref other => Err(invalid(format!(
                    "camera_matrix must be [fx, s, cx, 0, fy, cy, 0, 0, 1], found {other:?}"
                ))),
            },
            (None, [Some(fx), Some(fy), Some(cx), Some(cy)]) => Ok(Intrinsics {
                fx,
                fy,
                cx,
                cy,
                skew: 0.0,
            }),
            (None, _) => Err(invalid("the intrinsics need fx, fy, cx and cy (or camera_matrix)")),
        }
    }

    fn distortion(&self) -> Result<Option<Distortion>, CalibError> {
        let coefficients = match &self.distortion_coefficients {
            Some(m) => m.data("distortion_coefficients")?,
            None => &[],
        };
        match self.distortion_model.as_deref() {
            None | Some("plumb_bob" | "rational_polynomial") => Distortion::from_coefficients(coefficients),
            Some("none") if coefficients.iter().all(|&v| v == 0.0) => Ok(None),
            Some(other) => Err(invalid(format!(
                "distortion_model `{other}` is not supported; use plumb_bob or rational_polynomial (Brown-Conrady)"
            ))),
        }
    }
}

/// A rigid transform as written: a translation and one rotation.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTransform {
    translation: Option<[f64; 3]>,
    /// `[x, y, z, w]`, the order of ROS messages.
    quaternion: Option<[f64; 4]>,
    /// Roll, pitch, yaw in radians about the fixed x, y, z axes (ROS tf).
    rpy: Option<[f64; 3]>,
    /// Roll, pitch, yaw in degrees.
    rpy_deg: Option<[f64; 3]>,
    /// A 3 x 3 rotation or a 4 x 4 homogeneous matrix, as rows.
    matrix: Option<Vec<Vec<f64>>>,
}

impl RawTransform {
    fn resolve(&self, name: &str) -> Result<Isometry3<f64>, CalibError> {
        let given = [
            self.quaternion.is_some(),
            self.rpy.is_some(),
            self.rpy_deg.is_some(),
            self.matrix.is_some(),
        ];
        if given.iter().filter(|&&g| g).count() > 1 {
            return Err(invalid(format!(
                "{name}: give one rotation (quaternion, rpy, rpy_deg or matrix)"
            )));
        }
        let (rotation, matrix_translation) = self.rotation(name)?;
        let translation = match (self.translation, matrix_translation) {
            (Some(_), Some(_)) => {
                return Err(invalid(format!(
                    "{name}: a 4 x 4 matrix holds the translation; do not give `translation` too"
                )))
            }
            (Some(t), None) | (None, Some(t)) => t,
            (None, None) => [0.0; 3],
        };
        if translation.iter().any(|v| !v.is_finite()) {
            return Err(invalid(format!("{name}: translation {translation:?} is not finite")));
        }
        Ok(Isometry3::from_parts(
            Translation3::from(Vector3::from(translation)),
            rotation,
        ))
    }

    fn rotation(&self, name: &str) -> Result<(UnitQuaternion<f64>, Option<[f64; 3]>), CalibError> {
        if let Some([x, y, z, w]) = self.quaternion {
            let q = nalgebra::Quaternion::new(w, x, y, z);
            let norm = q.norm();
            if !norm.is_finite() || (norm - 1.0).abs() > 1e-3 {
                return Err(invalid(format!(
                    "{name}: quaternion [x, y, z, w] = [{x}, {y}, {z}, {w}] has norm {norm}, expected 1"
                )));
            }
            return Ok((UnitQuaternion::from_quaternion(q), None));
        }
        let rpy = match (self.rpy, self.rpy_deg) {
            (Some(r), _) => Some(r),
            (None, Some(d)) => Some(d.map(f64::to_radians)),
            (None, None) => None,
        };
        if let Some([roll, pitch, yaw]) = rpy {
            if ![roll, pitch, yaw].iter().all(|v| v.is_finite()) {
                return Err(invalid(format!("{name}: rpy is not finite")));
            }
            return Ok((UnitQuaternion::from_euler_angles(roll, pitch, yaw), None));
        }
        match &self.matrix {
            Some(rows) => matrix_rotation(name, rows),
            None => Ok((UnitQuaternion::identity(), None)),
        }
    }
}

fn matrix_rotation(name: &str, rows: &[Vec<f64>]) -> Result<(UnitQuaternion<f64>, Option<[f64; 3]>), CalibError> {
    let shape: Vec<usize> = rows.iter().map(Vec::len).collect();
    let translation = match shape.as_slice() {
        [3, 3, 3] => None,
        [4, 4, 4, 4] => {
            let last = rows.get(3).map(Vec::as_slice);
            if last != Some(&[0.0, 0.0, 0.0, 1.0][..]) {
                return Err(invalid(format!(
                    "{name}: the last row of a 4 x 4 matrix must be [0, 0, 0, 1]"
                )));
            }
            let t = |r: usize| rows.get(r).and_then(|row| row.get(3)).copied().unwrap_or(f64::NAN);
            Some([t(0), t(1), t(2)])
        }
        _ => {
            return Err(invalid(format!(
                "{name}: matrix must be 3 x 3 or 4 x 4 rows, found rows of {shape:?}"
            )))
        }
    };
    let m = Matrix3::from_fn(|r, c| rows.get(r).and_then(|row| row.get(c)).copied().unwrap_or(f64::NAN));
    let orthonormal = (m.transpose() * m - Matrix3::identity()).abs().max() < 1e-6 && m.determinant() > 0.0;
    if !orthonormal {
        return Err(invalid(format!(
            "{name}: the matrix's rotation part is not a rotation (orthonormal with determinant 1)"
        )));
    }
    let rotation = Rotation3::from_matrix_unchecked(m);
    Ok((UnitQuaternion::from_rotation_matrix(&rotation), translation))
}

/// The rotation from a body frame (x forward, y left, z up) to a camera's optical frame
/// (z forward, x right, y down): `optical_from_body`.
pub fn optical_from_body() -> UnitQuaternion<f64> {
    let m = Matrix3::new(0.0, -1.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 0.0);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m))
}

/// Applies an isometry to a point given as an array.
pub fn transform(iso: &Isometry3<f64>, p: [f64; 3]) -> [f64; 3] {
    let q = iso * Point3::from(p);
    [q.x, q.y, q.z]
}
