//! Shared test helpers: programs built by hand (as the compiler lowers them) and a naive,
//! cell-by-cell reference implementation of the costmap conventions.
#![allow(dead_code)]
// The reference is deliberately naive: plain index loops over every cell.
#![allow(clippy::needless_range_loop, clippy::collapsible_if)]

use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::gradient::{degenerate_cost, directional_cost};
use runtime::program::*;
use runtime::{GridSpec, Layers};

/// A configuration that also runs the paper mode (the tests compare both modes).
pub fn experiments() -> runtime::RuntimeConfig {
    runtime::RuntimeConfig {
        allow_paper_mode: true,
        ..runtime::RuntimeConfig::default()
    }
}

pub fn origin() -> Origin {
    Origin {
        scope: Scope::Online,
        file: "test.norm".into(),
        line: 1,
        rule: "test".into(),
        sentence: None,
        overrides: vec![],
    }
}

/// A vocabulary entry of a class a rule names.
pub fn entry(name: &str, kind: Kind, labels: &[&str]) -> VocabularyEntry {
    VocabularyEntry {
        name: name.into(),
        kind,
        prompt: format!("{name}."),
        labels: labels.iter().map(|s| s.to_string()).collect(),
        named: true,
    }
}

/// A vocabulary entry of a class no rule names (known for its kind).
pub fn unnamed_entry(name: &str, kind: Kind, labels: &[&str]) -> VocabularyEntry {
    VocabularyEntry {
        named: false,
        ..entry(name, kind, labels)
    }
}

pub fn side_op(side: Side) -> DirectionalOp {
    DirectionalOp { side, origin: origin() }
}

pub fn speed_op(speed: Speed) -> VelocityOp {
    VelocityOp {
        speed,
        origin: origin(),
    }
}

/// A rule as the compiler lowers it.
pub fn rule(class: &str, kind: Kind, stated: Option<bool>, side: Option<Side>, speed: Option<Speed>) -> ObjectRule {
    let semantic = match stated {
        None => SemanticOp::Infer,
        Some(value) => SemanticOp::Stated {
            value,
            origin: origin(),
        },
    };
    ObjectRule {
        class: class.into(),
        kind,
        semantic,
        directional: side.map(side_op),
        velocity: speed.map(speed_op),
    }
}

pub fn program(params: Params, classes: Vec<VocabularyEntry>, objects: Vec<ObjectRule>) -> Program {
    let prompt = classes.iter().map(|c| c.prompt.clone()).collect::<Vec<_>>().join(" ");
    Program {
        format: PROGRAM_FORMAT.into(),
        version: PROGRAM_VERSION,
        params,
        vocabulary: Vocabulary { prompt, classes },
        objects,
        robot: RobotRule::default(),
    }
}

/// The spec's worked check: a car with `side left`, margin 0.3 m.
pub fn car_program(mode: Mode) -> Program {
    let params = Params {
        margin_m: 0.3,
        mode,
        ..Params::default()
    };
    let car = rule("car", Kind::SolidObstacle, None, Some(Side::Left), None);
    program(
        params,
        vec![entry("car", Kind::SolidObstacle, &["car", "cars"])],
        vec![car],
    )
}

pub fn grid_10m() -> GridSpec {
    GridSpec {
        resolution: 0.05,
        width: 200,
        height: 200,
        origin: [-5.0, -5.0],
    }
}

/// One point per cell centre inside a box, at height `z`.
pub fn fill_box(spec: &GridSpec, bbox: [f64; 4], z: f64) -> Vec<[f64; 3]> {
    let mut pts = vec![];
    for iy in 0..spec.height {
        for ix in 0..spec.width {
            let c = spec.cell_center(ix, iy).unwrap();
            if c.x >= bbox[0] && c.x <= bbox[2] && c.y >= bbox[1] && c.y <= bbox[3] {
                pts.push([c.x, c.y, z]);
            }
        }
    }
    pts
}

pub fn car_frame() -> Frame {
    let spec = grid_10m();
    let bbox = [1.0, -0.5, 2.0, 0.5];
    Frame {
        grid: GridSource::Fixed(spec),
        robot: Pose {
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        },
        points: fill_box(&spec, bbox, 0.5),
        objects: vec![FrameObject {
            label: "car".into(),
            bbox,
            score: None,
        }],
        params: Default::default(),
    }
}

/// The cell whose centre is nearest a point.
pub fn cell_at(spec: &GridSpec, x: f64, y: f64) -> (usize, usize) {
    spec.cell_of(nalgebra::Point2::new(x, y)).unwrap()
}

/// Every layer computed naively, straight from the conventions.
pub struct Reference {
    pub geo: Vec<u8>,
    pub sem: Vec<u8>,
    pub fused: Vec<u8>,
    pub dir: Vec<u8>,
    pub dir_mask: Vec<bool>,
    pub vel: Vec<u8>,
    pub vel_mask: Vec<bool>,
    pub spat: Vec<u8>,
    pub blocked: Vec<bool>,
}

fn inside(c: (f64, f64), b: [f64; 4]) -> bool {
    c.0 >= b[0] && c.0 <= b[2] && c.1 >= b[1] && c.1 <= b[3]
}

/// Labels match ignoring case, with `_`, `-` and runs of white space alike (the spec's rule).
fn fold(s: &str) -> String {
    s.replace(['_', '-'], " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase()
}

/// The reference implementation (params as given; the frame's grid must be fixed).
pub fn reference(program: &Program, params: &Params, frame: &Frame) -> Reference {
    // The runtime adds the people floor to every program; so does the reference.
    let program = &program.clone().with_people_floor();
    let GridSource::Fixed(spec) = frame.grid else {
        panic!("reference needs a fixed grid")
    };
    let (w, h, r) = (spec.width, spec.height, spec.resolution);
    let n = w * h;
    let centre = |i: usize| {
        let c = spec.cell_center(i % w, i / w).unwrap();
        (c.x, c.y)
    };
    let mut geo = vec![100u8; n];
    for p in &frame.points {
        if p.iter().all(|v| v.is_finite()) && p[2] > params.z_min_m && p[2] < params.h_max_m {
            if let Some((ix, iy)) = spec.cell_of(nalgebra::Point2::new(p[0], p[1])) {
                geo[iy * w + ix] = 255;
            }
        }
    }
    // (rule, box, traversable); a class no rule names has no rule: its box is lethal when
    // its kind is solid or an agent (default mode), else it has no effect.
    let mut matched: Vec<(Option<&ObjectRule>, [f64; 4], bool)> = vec![];
    for o in &frame.objects {
        let entry = program.vocabulary.classes.iter().find(|e| {
            std::iter::once(&e.name)
                .chain(e.labels.iter())
                .any(|l| fold(l) == fold(&o.label))
        });
        let Some(entry) = entry else { continue };
        let rule = program.objects.iter().find(|r| r.class == entry.name);
        if rule.is_none() && params.mode == Mode::Paper {
            continue;
        }
        let cells: Vec<usize> = (0..n).filter(|i| inside(centre(*i), o.bbox)).collect();
        let inferred = || {
            cells.is_empty() || cells.iter().map(|i| f64::from(geo[*i])).sum::<f64>() / cells.len() as f64 <= params.tau
        };
        let solid = matches!(entry.kind, Kind::SolidObstacle | Kind::Agent);
        let trav = match rule.map(|r| &r.semantic) {
            Some(SemanticOp::Stated { value, .. }) => *value,
            _ if params.mode == Mode::Default && solid => false,
            Some(SemanticOp::Infer) => inferred(),
            None => true,
        };
        matched.push((rule, o.bbox, trav));
    }
    let mut sem = vec![0u8; n];
    for (rule, bbox, trav) in &matched {
        let v = match rule {
            _ if !trav => 2,
            None => 0,
            Some(rule)
                if params.mode == Mode::Paper
                    || (matches!(rule.semantic, SemanticOp::Stated { value: true, .. })
                        && rule.kind == Kind::SoftObstacle) =>
            {
                1
            }
            Some(_) => 0,
        };
        for i in 0..n {
            if inside(centre(i), *bbox) {
                sem[i] = sem[i].max(v);
            }
        }
    }
    let fused: Vec<u8> = (0..n).map(|i| [geo[i], 100, 255][sem[i] as usize]).collect();
    let mut dir = vec![0u8; n];
    let mut dir_mask = vec![false; n];
    let yaw = frame.robot.yaw;
    for (rule, bbox, trav) in &matched {
        let Some(op) = rule.and_then(|r| r.directional.as_ref()) else {
            continue;
        };
        let d = if *trav { 0.0 } else { params.margin_m };
        let b = [bbox[0] - d, bbox[1] - d, bbox[2] + d, bbox[3] + d];
        let c = ((b[0] + b[2]) / 2.0, (b[1] + b[3]) / 2.0);
        let left = (-yaw.sin(), yaw.cos());
        let s = |p: (f64, f64)| (p.0 - c.0) * left.0 + (p.1 - c.1) * left.1;
        let corners = [(b[0], b[1]), (b[2], b[1]), (b[0], b[3]), (b[2], b[3])];
        let u1 = corners.iter().map(|q| s(*q)).fold(f64::NEG_INFINITY, f64::max);
        let u3 = corners.iter().map(|q| s(*q)).fold(f64::INFINITY, f64::min);
        for i in 0..n {
            let p = centre(i);
            if !inside(p, b) {
                continue;
            }
            let cost = if u1 - u3 < 1e-9 {
                degenerate_cost(params.c_min, params.c_max)
            } else {
                let alpha = params.alpha;
                directional_cost(
                    op.side,
                    params.mode,
                    (u1 - s(p)) / (u1 - u3),
                    alpha,
                    params.c_min,
                    params.c_max,
                )
            };
            dir[i] = dir[i].max(cost);
            dir_mask[i] = true;
        }
    }
    let mut vel = vec![0u8; n];
    let mut vel_mask = vec![false; n];
    for (rule, bbox, _) in &matched {
        let Some(op) = rule.and_then(|r| r.velocity.as_ref()) else {
            continue;
        };
        let v = runtime::velocity::speed_cost(op.speed, params);
        for i in 0..n {
            if inside(centre(i), *bbox) {
                vel[i] = if vel_mask[i] { vel[i].min(v) } else { v };
                vel_mask[i] = true;
            }
        }
    }
    let spat: Vec<u8> = (0..n)
        .map(|i| {
            let take_dir = match params.mode {
                Mode::Default => dir_mask[i],
                Mode::Paper => dir[i] > 0,
            };
            if fused[i] == 255 {
                255
            } else if take_dir {
                dir[i]
            } else {
                fused[i]
            }
        })
        .collect();
    let lethal: Vec<usize> = (0..n).filter(|i| spat[*i] == 255).collect();
    let radius = params.robot_radius_m + 1e-9;
    let reach = (radius / r).floor() as i64 + 1;
    let mut blocked = vec![false; n];
    for &l in &lethal {
        let (lx, ly) = ((l % w) as i64, (l / w) as i64);
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                let (x, y) = (lx + dx, ly + dy);
                if x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h {
                    if ((dx as f64) * r).hypot((dy as f64) * r) <= radius {
                        blocked[y as usize * w + x as usize] = true;
                    }
                }
            }
        }
    }
    Reference {
        geo,
        sem,
        fused,
        dir,
        dir_mask,
        vel,
        vel_mask,
        spat,
        blocked,
    }
}

/// Asserts that every layer equals the reference, naming the first differing cell.
pub fn assert_matches_reference(layers: &Layers, reference: &Reference) {
    let w = layers.geo.spec().width;
    let check = |name: &str, got: &[u8], want: &[u8]| {
        assert_eq!(got.len(), want.len(), "{name}: size");
        if let Some(i) = (0..got.len()).find(|i| got[*i] != want[*i]) {
            panic!(
                "{name} differs at cell ({}, {}): runtime {} reference {}",
                i % w,
                i / w,
                got[i],
                want[i]
            );
        }
    };
    let bools = |v: &[bool]| v.iter().map(|b| u8::from(*b)).collect::<Vec<_>>();
    check("geo", layers.geo.as_slice(), &reference.geo);
    check("sem", layers.sem.as_slice(), &reference.sem);
    check("fused", layers.fused.as_slice(), &reference.fused);
    check("dir", layers.dir.as_slice(), &reference.dir);
    check(
        "dir_mask",
        &bools(layers.dir_mask.as_slice()),
        &bools(&reference.dir_mask),
    );
    check("vel", layers.vel.as_slice(), &reference.vel);
    check(
        "vel_mask",
        &bools(layers.vel_mask.as_slice()),
        &bools(&reference.vel_mask),
    );
    check("spat", layers.spat.as_slice(), &reference.spat);
    check("kin", layers.kin.as_slice(), &reference.vel);
    match &layers.blocked {
        Some(blocked) => check("blocked", &bools(blocked.as_slice()), &bools(&reference.blocked)),
        None => panic!("the planning space was not computed (call Runtime::plan)"),
    }
}
