//! `normc ground`: a calibration, LiDAR clouds and masks into frame files for `tick`.
//!
//! The output is a complete frame (grid, robot pose, obstacle points, object boxes), so
//! `normc tick --frame` reads it as it is. A sequence runs one `Perception` over every
//! frame, so objects aggregate and keep their identity across frames.

use crate::args::{Cli, GroundArgs};
use crate::io::{errln, outln, read_structured, read_text, write_output, CliError, ExitStatus, Input};
use perception::cloud::read_cloud_file;
use perception::http::GroundedSam2Http;
use perception::pngmask::read_mask_legend;
use perception::segment::read_gsam2;
use perception::{Calibration, Detection, EncodedImage, Perception, PerceptionConfig, Segmenter};
use runtime::frame::Pose;
use runtime::Frame;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// `normc ground`.
pub fn ground(cli: &Cli, args: &GroundArgs) -> Result<ExitStatus, CliError> {
    let program = match &args.program {
        Some(p) => Some(crate::run::load_program(cli, p, None)?),
        None => None,
    };
    if args.print_prompt {
        let prompt = program.as_ref().map_or("", |p| p.vocabulary.prompt.as_str());
        outln(prompt)?;
        return Ok(ExitStatus::Clean);
    }
    let calib_path = args
        .calib
        .as_deref()
        .ok_or_else(|| CliError::new("`--calib` is required"))?;
    let calib = load_calibration(calib_path)?;
    let config = settings(args)?;
    let mut perception = Perception::new(calib, program.as_ref(), config).map_err(|e| CliError::new(e.to_string()))?;
    let out = args
        .out
        .as_deref()
        .ok_or_else(|| CliError::new("`--out` is required"))?;
    match &args.sequence {
        Some(dir) => sequence(&mut perception, dir, out),
        None => single(&mut perception, args, out),
    }
}

fn load_calibration(path: &Path) -> Result<Calibration, CliError> {
    let text = read_structured(path, Input::Data)?;
    Calibration::from_yaml(&text).map_err(|e| CliError::new(format!("`{}`: {e}", path.display())))
}

/// The settings file, then the flags.
fn settings(args: &GroundArgs) -> Result<PerceptionConfig, CliError> {
    let mut config = match &args.config {
        Some(path) => {
            let text = read_structured(path, Input::Data)?;
            serde_yaml::from_str(&text)
                .map_err(|e| CliError::new(format!("`{}` is not a perception settings file: {e}", path.display())))?
        }
        None => PerceptionConfig::default(),
    };
    if let Some(eps) = args.eps {
        config.dbscan.eps = eps;
    }
    if let Some(n) = args.min_points {
        config.dbscan.min_points = n;
    }
    if let Some(t) = args.window {
        config.track.window = t;
    }
    if let Some(s) = args.score_threshold {
        config.score_threshold = s;
    }
    Ok(config)
}

/// Parses `x,y,yaw`.
fn parse_pose(text: &str) -> Result<Pose, CliError> {
    let values: Result<Vec<f64>, _> = text.split(',').map(|v| v.trim().parse::<f64>()).collect();
    match values.as_deref() {
        Ok(&[x, y, yaw]) if [x, y, yaw].iter().all(|v| v.is_finite()) => Ok(Pose { x, y, yaw }),
        _ => Err(CliError::new(format!(
            "pose `{text}` is not `x,y,yaw` (three finite numbers)"
        ))),
    }
}

fn read_cloud(path: &Path) -> Result<Vec<[f64; 3]>, CliError> {
    read_cloud_file(path).map_err(|e| CliError::new(format!("`{}`: {e}", path.display())))
}

/// Reads a Grounded-SAM-2 result or a PNG mask legend, told apart by their keys.
fn read_masks(path: &Path) -> Result<Vec<Detection>, CliError> {
    let text = read_structured(path, Input::Frame)?;
    let shown = path.display();
    let doc: serde_yaml::Value =
        serde_yaml::from_str(&text).map_err(|e| CliError::new(format!("`{shown}` is not JSON or YAML: {e}")))?;
    if doc.get("annotations").is_some() {
        return read_gsam2(&text).map_err(|e| CliError::new(format!("`{shown}`: {e}")));
    }
    if doc.get("masks").is_some() {
        return read_mask_legend(path).map_err(|e| CliError::new(format!("`{shown}`: {e}")));
    }
    Err(CliError::new(format!(
        "`{shown}` is neither a Grounded-SAM-2 result (`annotations`) nor a mask legend (`masks`)"
    )))
}

fn segment(args: &GroundArgs, prompt: &str) -> Result<Vec<Detection>, CliError> {
    let (Some(image), Some(url)) = (&args.image, &args.segmenter) else {
        return Err(CliError::new(
            "give `--masks FILE`, or `--image FILE` with `--segmenter URL`",
        ));
    };
    if !(args.timeout.is_finite() && args.timeout > 0.0) {
        return Err(CliError::new("`--timeout` must be a positive number of seconds"));
    }
    let bytes = std::fs::read(image).map_err(|e| CliError::new(format!("cannot read `{}`: {e}", image.display())))?;
    let image = EncodedImage::from_file_bytes(bytes, &image.display().to_string());
    let mut client =
        GroundedSam2Http::new(url, Duration::from_secs_f64(args.timeout)).map_err(|e| CliError::new(e.to_string()))?;
    client.segment(&image, prompt).map_err(|e| CliError::new(e.to_string()))
}

fn single(perception: &mut Perception, args: &GroundArgs, out: &Path) -> Result<ExitStatus, CliError> {
    let cloud_path = args
        .cloud
        .as_deref()
        .ok_or_else(|| CliError::new("`--cloud` is required"))?;
    let cloud = read_cloud(cloud_path)?;
    let detections = match &args.masks {
        Some(path) => read_masks(path)?,
        None => segment(args, perception.prompt())?,
    };
    let pose = args.pose.as_deref().map(parse_pose).transpose()?.unwrap_or_default();
    let frame = process(perception, &cloud, &detections, pose, cloud_path)?;
    write_frame(&frame, out)?;
    outln(out.display())?;
    Ok(ExitStatus::Clean)
}

fn process(
    perception: &mut Perception,
    cloud: &[[f64; 3]],
    detections: &[Detection],
    pose: Pose,
    name: &Path,
) -> Result<Frame, CliError> {
    let frame = perception
        .process(cloud, detections, pose)
        .map_err(|e| CliError::new(format!("`{}`: {e}", name.display())))?;
    report(perception, &frame, name);
    Ok(frame)
}

/// One line per frame on standard error, with what was dropped.
fn report(perception: &Perception, frame: &Frame, name: &Path) {
    let s = perception.stats();
    let labels: Vec<&str> = frame.objects.iter().map(|o| o.label.as_str()).collect();
    errln(format!(
        "{}: {} objects [{}], {} obstacle points of {} ({} in the image)",
        name.display(),
        frame.objects.len(),
        labels.join(", "),
        s.obstacles,
        s.points,
        s.in_image
    ));
    let dropped = [
        (s.non_finite, "non-finite points"),
        (s.weak, "detections below the score threshold"),
        (s.unknown_class, "detections of classes the program does not name"),
        (s.empty_masks, "empty masks"),
        (s.no_points, "masks holding no LiDAR point"),
    ];
    let notes: Vec<String> = dropped
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, what)| format!("{n} {what}"))
        .collect();
    if !notes.is_empty() {
        errln(format!("note: dropped {}", notes.join(", ")));
    }
    if s.ground.is_some_and(|g| !g.fitted) {
        errln("note: no ground plane found; heights are measured from the base's z = 0");
    }
}

fn write_frame(frame: &Frame, path: &Path) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(frame).map_err(|e| CliError::new(e.to_string()))?;
    write_output(Some(path), &(text + "\n"))
}

/// One line of `frames.csv`.
struct SequenceFrame {
    cloud: PathBuf,
    masks: PathBuf,
    pose: Pose,
}

/// Reads `frames.csv`: `cloud,masks,x,y,yaw` per line (a header line and `#` comments allowed).
fn read_sequence(dir: &Path) -> Result<Vec<SequenceFrame>, CliError> {
    let list = dir.join("frames.csv");
    let text = read_text(&list, Input::Data)?;
    let mut frames = Vec::new();
    for (number, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with("cloud,") {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let [cloud, masks, x, y, yaw] = fields.as_slice() else {
            return Err(CliError::new(format!(
                "`{}` line {}: expected `cloud,masks,x,y,yaw`, found {} fields",
                list.display(),
                number + 1,
                fields.len()
            )));
        };
        let pose = parse_pose(&format!("{x},{y},{yaw}"))
            .map_err(|e| CliError::new(format!("`{}` line {}: {}", list.display(), number + 1, e.message())))?;
        frames.push(SequenceFrame {
            cloud: dir.join(cloud),
            masks: dir.join(masks),
            pose,
        });
    }
    if frames.is_empty() {
        return Err(CliError::new(format!("`{}` lists no frame", list.display())));
    }
    Ok(frames)
}

fn sequence(perception: &mut Perception, dir: &Path, out: &Path) -> Result<ExitStatus, CliError> {
    let frames = read_sequence(dir)?;
    std::fs::create_dir_all(out).map_err(|e| CliError::new(format!("cannot create `{}`: {e}", out.display())))?;
    for f in &frames {
        let cloud = read_cloud(&f.cloud)?;
        let detections = read_masks(&f.masks)?;
        let frame = process(perception, &cloud, &detections, f.pose, &f.cloud)?;
        let stem = f
            .cloud
            .file_stem()
            .map_or_else(|| "frame".into(), |s| s.to_string_lossy().into_owned());
        let path = out.join(format!("{stem}.json"));
        write_frame(&frame, &path)?;
        outln(path.display())?;
    }
    Ok(ExitStatus::Clean)
}
