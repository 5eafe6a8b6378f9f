//! Calibration files and projection: OpenCV's projectPoints as the reference for
//! distortion, ROS CameraInfo keys, and points behind the camera or outside the image.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use perception::calib::{optical_from_body, CalibError, Calibration, Distortion, Intrinsics, Pixel};
use std::path::Path;

fn fixture(name: &str) -> serde_json::Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name);
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn projection_matches_opencv_with_both_distortion_models() {
    let data = fixture("projection_cv.json");
    let k = numbers(&data["k"]);
    let intrinsics = Intrinsics {
        fx: k[0],
        fy: k[4],
        cx: k[2],
        cy: k[5],
        skew: k[1],
    };
    for case in data["cases"].as_array().unwrap() {
        let d = Distortion::from_coefficients(&numbers(&case["d"])).unwrap();
        let calib = Calibration::new((1280, 720), intrinsics, d, Isometry3::identity(), Isometry3::identity()).unwrap();
        let uvs = case["uv"].as_array().unwrap();
        for (p, uv) in data["points"].as_array().unwrap().iter().zip(uvs) {
            let p = numbers(p);
            let uv = numbers(uv);
            let got = calib.project_camera([p[0], p[1], p[2]]).unwrap();
            assert!(
                (got[0] - uv[0]).abs() < 1e-6 && (got[1] - uv[1]).abs() < 1e-6,
                "{}: {p:?} -> {got:?}, OpenCV {uv:?}",
                case["model"]
            );
            // The inverse (used to render synthetic masks) comes back to the same ray.
            let ray = calib.ray_through(got[0], got[1]).unwrap();
            assert!((ray[0] - p[0] / p[2]).abs() < 1e-9 && (ray[1] - p[1] / p[2]).abs() < 1e-9);
        }
    }
}

fn pinhole() -> Calibration {
    let intrinsics = Intrinsics {
        fx: 500.0,
        fy: 500.0,
        cx: 319.5,
        cy: 239.5,
        skew: 0.0,
    };
    Calibration::new(
        (640, 480),
        intrinsics,
        None,
        Isometry3::identity(),
        Isometry3::identity(),
    )
    .unwrap()
}

#[test]
fn only_points_in_front_and_inside_the_image_get_a_pixel() {
    let calib = pinhole();
    assert_eq!(
        calib.pixel_of_lidar([0.0, 0.0, 2.0]),
        Some(Pixel { col: 320, row: 240 })
    );
    assert_eq!(calib.pixel_of_lidar([0.0, 0.0, -2.0]), None, "behind the camera");
    assert_eq!(calib.pixel_of_lidar([0.0, 0.0, 0.0]), None, "at the camera");
    assert_eq!(calib.pixel_of_lidar([5.0, 0.0, 1.0]), None, "right of the image");
    assert_eq!(calib.pixel_of_lidar([f64::NAN, 0.0, 1.0]), None);
    // Pixel i spans [i - 0.5, i + 0.5): the image's edges are at -0.5 and width - 0.5.
    assert_eq!(calib.pixel_at(-0.5, -0.5), Some(Pixel { col: 0, row: 0 }));
    assert_eq!(calib.pixel_at(-0.51, 0.0), None);
    assert_eq!(calib.pixel_at(639.49, 479.49), Some(Pixel { col: 639, row: 479 }));
    assert_eq!(calib.pixel_at(639.5, 0.0), None);
}

#[test]
fn strong_distortion_does_not_fold_far_points_into_the_image() {
    // Barrel distortion whose r * radial(r) peaks near r = 0.82 and then falls back.
    let d = Distortion::from_coefficients(&[-0.5, 0.0, 0.0, 0.0, 0.0]).unwrap();
    let k = Intrinsics {
        fx: 300.0,
        fy: 300.0,
        cx: 319.5,
        cy: 239.5,
        skew: 0.0,
    };
    let calib = Calibration::new((640, 480), k, d, Isometry3::identity(), Isometry3::identity()).unwrap();
    // At normalised radius 1.5 the polynomial maps the point to 1.5 * (1 - 1.125) < 0: folded.
    assert_eq!(calib.project_camera([1.5, 0.0, 1.0]), None);
    assert!(calib.project_camera([0.5, 0.0, 1.0]).is_some());
}

const ROS_YAML: &str = "\
image_width: 1280
image_height: 720
camera_name: d455
camera_matrix:
  rows: 3
  cols: 3
  data: [640.5, 0.0, 639.5, 0.0, 641.0, 359.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.05, 0.07, 0.0004, -0.0007, -0.02]
rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
projection_matrix: {rows: 3, cols: 4, data: [640.5, 0, 639.5, 0, 0, 641, 359.5, 0, 0, 0, 1, 0]}
camera_from_lidar:
  translation: [0.05, 0.2, -0.05]
  quaternion: [0.5, -0.5, 0.5, 0.5]
base_from_lidar:
  translation: [0.2, 0.0, 0.8]
  rpy_deg: [0, 20, 0]
";

#[test]
fn a_ros_camera_info_file_with_transforms_loads() {
    let calib = Calibration::from_yaml(ROS_YAML).unwrap();
    assert_eq!(calib.image_size(), (1280, 720));
    assert_eq!(
        calib.intrinsics(),
        Intrinsics {
            fx: 640.5,
            fy: 641.0,
            cx: 639.5,
            cy: 359.5,
            skew: 0.0
        }
    );
    let d = calib.distortion().unwrap();
    assert_eq!((d.k, d.p), ([-0.05, 0.07, -0.02, 0.0, 0.0, 0.0], [0.0004, -0.0007]));
    // The quaternion is optical_from_body: the LiDAR's x axis is the camera's z axis.
    let forward = calib.camera_from_lidar().rotation * Vector3::x();
    assert!((forward - Vector3::z()).norm() < 1e-12);
    let expected = UnitQuaternion::from_euler_angles(0.0, 20f64.to_radians(), 0.0);
    assert!(calib.base_from_lidar().rotation.angle_to(&expected) < 1e-12);
    assert!((optical_from_body().angle_to(&calib.camera_from_lidar().rotation)) < 1e-9);
}

#[test]
fn a_plain_file_with_matrices_loads_and_ros2_keys_are_accepted() {
    let plain = "\
width: 640
height: 480
fx: 500
fy: 500
cx: 319.5
cy: 239.5
camera_from_lidar:
  matrix: [[0, -1, 0, 0.1], [0, 0, -1, 0.2], [1, 0, 0, 0.3], [0, 0, 0, 1]]
base_from_lidar: {translation: [0, 0, 1]}
";
    let calib = Calibration::from_yaml(plain).unwrap();
    let t = calib.camera_from_lidar().translation.vector;
    assert_eq!([t.x, t.y, t.z], [0.1, 0.2, 0.3]);
    assert!(calib.distortion().is_none());
    let ros2 = "width: 640\nheight: 480\nk: [500, 0, 319.5, 0, 500, 239.5, 0, 0, 1]\nd: [0, 0, 0, 0, 0]\n\
                distortion_model: plumb_bob\ncamera_from_lidar: {rpy: [0, 0, 0]}\nbase_from_lidar: {}\n";
    assert_eq!(Calibration::from_yaml(ros2).unwrap().intrinsics().fx, 500.0);
}

#[test]
fn bad_calibrations_say_what_is_wrong() {
    let base = "width: 640\nheight: 480\nfx: 500\nfy: 500\ncx: 319.5\ncy: 239.5\nbase_from_lidar: {}\n";
    let cases = [
        (
            format!("{base}camera_from_lidar: {{quaternion: [0, 0, 0, 2]}}\n"),
            "has norm 2, expected 1",
        ),
        (
            format!("{base}camera_from_lidar: {{matrix: [[1, 0, 0], [0, 2, 0], [0, 0, 1]]}}\n"),
            "is not a rotation",
        ),
        (
            format!("{base}camera_from_lidar: {{rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}}\n"),
            "give one rotation",
        ),
        (
            format!("{base}camera_from_lidar: {{}}\ndistortion_model: equidistant\n"),
            "`equidistant` is not supported",
        ),
        (
            format!("{base}camera_from_lidar: {{}}\nd: [0.1, 0.2]\n"),
            "2 distortion coefficients",
        ),
        (
            format!("{base}camera_from_lidar: {{}}\ncamera_matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"),
            "give the intrinsics once",
        ),
        (
            base.replace("fx: 500", "fx: -1") + "camera_from_lidar: {}\n",
            "focal lengths must be finite and positive",
        ),
        (
            base.replace("width: 640", "width: 0") + "camera_from_lidar: {}\n",
            "image size 0 x 480 is empty",
        ),
        (
            base.replace("cy: 239.5\n", "") + "camera_from_lidar: {}\n",
            "need fx, fy, cx and cy",
        ),
    ];
    for (text, message) in cases {
        let e = Calibration::from_yaml(&text).unwrap_err();
        assert!(e.to_string().contains(message), "{text}: {e}");
    }
    assert!(matches!(
        Calibration::from_yaml("width: [1]"),
        Err(CalibError::Syntax(_))
    ));
}

#[test]
fn a_lidar_point_reaches_the_pixel_its_chain_of_transforms_gives() {
    // Camera 0.1 m left of the LiDAR, looking along the LiDAR's x axis.
    let lidar_from_camera_body = Isometry3::from_parts(Translation3::new(0.0, 0.1, 0.0), UnitQuaternion::identity());
    let camera_from_lidar =
        Isometry3::from_parts(Translation3::identity(), optical_from_body()) * lidar_from_camera_body.inverse();
    let k = Intrinsics {
        fx: 400.0,
        fy: 400.0,
        cx: 319.5,
        cy: 239.5,
        skew: 0.0,
    };
    let calib = Calibration::new((640, 480), k, None, camera_from_lidar, Isometry3::identity()).unwrap();
    // 4 m ahead, level with the LiDAR: 0.1 m right of the camera, so u = cx + 400 * 0.1 / 4.
    let uv = calib
        .project_camera(perception::calib::transform(&camera_from_lidar, [4.0, 0.0, 0.0]))
        .unwrap();
    assert!((uv[0] - 329.5).abs() < 1e-9 && (uv[1] - 239.5).abs() < 1e-9, "{uv:?}");
    // 1 m above the LiDAR appears above the centre (smaller v).
    let up = calib
        .project_camera(perception::calib::transform(&camera_from_lidar, [4.0, 0.0, 1.0]))
        .unwrap();
    assert!((up[1] - (239.5 - 100.0)).abs() < 1e-9);
}

#[test]
fn a_written_calibration_reads_back() {
    let calib = Calibration::from_yaml(ROS_YAML).unwrap();
    let back = Calibration::from_yaml(&calib.to_yaml()).unwrap();
    assert_eq!(back.image_size(), calib.image_size());
    assert_eq!(back.intrinsics(), calib.intrinsics());
    assert_eq!(back.distortion(), calib.distortion());
    for (a, b) in [
        (back.camera_from_lidar(), calib.camera_from_lidar()),
        (back.base_from_lidar(), calib.base_from_lidar()),
    ] {
        assert!(a.rotation.angle_to(&b.rotation) < 1e-12);
        assert!((a.translation.vector - b.translation.vector).norm() < 1e-12);
    }
}
