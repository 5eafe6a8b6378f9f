//! Synthetic scenes and a tick timer, for `normc bench tick`, the criterion benchmark and
//! the runtime's tests. Not part of the robot-side runtime.
//!
//! [`synthetic_frame`] builds a program and a frame from a seed (`fastrand`): one class
//! per object (kinds cycling solid, agent, soft, region), every second class with a side
//! rule (left, right, middle in turn), every third with a speed rule, some soft
//! obstacles stated traversable and some agents stated not. Points fall 60% inside
//! object boxes at obstacle height, 20% on the ground, 10% above the robot and 10%
//! anywhere. The robot's heading is arbitrary (not axis-aligned).

mod plan_scene;

pub use plan_scene::{plan_scene, PlanScene, SCENE_ROBOT_RADIUS};

use fastrand::Rng;
use runtime::frame::{Frame, FrameObject, GridSource, ParamOverrides, Pose};
use runtime::program::{
    DirectionalOp, Kind, ObjectRule, Origin, Params, Program, RobotRule, Scope, SemanticOp, Side, Speed, VelocityOp,
    Vocabulary, VocabularyEntry, PROGRAM_FORMAT, PROGRAM_VERSION,
};
use runtime::{GridSpec, Runtime, RuntimeConfig, RuntimeError, TickError};
use std::fmt;
use std::time::{Duration, Instant};

/// Resolution of synthetic grids, m.
pub const RESOLUTION: f64 = 0.05;
/// Untimed ticks before timing starts.
pub const WARMUP_TICKS: usize = 20;

/// Returns a number uniform in `[lo, hi)`.
fn range(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.f64()
}

const KINDS: [Kind; 4] = [Kind::SolidObstacle, Kind::Agent, Kind::SoftObstacle, Kind::Region];
const SIDES: [Side; 3] = [Side::Left, Side::Right, Side::Middle];
const SPEEDS: [Speed; 3] = [Speed::Slow, Speed::Normal, Speed::Fast];

/// Returns a synthetic program and frame: a square fixed grid of `cells_per_side` cells
/// at 0.05 m centred on the origin, `points` points and `objects` objects.
pub fn synthetic_frame(cells_per_side: usize, points: usize, objects: usize, seed: u64) -> (Program, Frame) {
    let mut rng = Rng::with_seed(seed);
    let program = synthetic_program(objects);
    let half = cells_per_side as f64 * RESOLUTION / 2.0;
    let spec = GridSpec {
        resolution: RESOLUTION,
        width: cells_per_side,
        height: cells_per_side,
        origin: [-half, -half],
    };
    let boxes: Vec<FrameObject> = (0..objects).map(|i| synthetic_object(&mut rng, i, half)).collect();
    let cloud = (0..points).map(|_| synthetic_point(&mut rng, &boxes, half)).collect();
    let robot = Pose {
        x: 0.1,
        y: -0.2,
        yaw: range(&mut rng, -std::f64::consts::PI, std::f64::consts::PI),
    };
    let frame = Frame {
        grid: GridSource::Fixed(spec),
        robot,
        points: cloud,
        objects: boxes,
        params: ParamOverrides::default(),
    };
    (program, frame)
}

fn synthetic_object(rng: &mut Rng, i: usize, half: f64) -> FrameObject {
    let inner = (half - 0.5).max(0.0);
    let (cx, cy) = (range(rng, -inner, inner), range(rng, -inner, inner));
    let (hx, hy) = (range(rng, 0.15, 1.0), range(rng, 0.15, 1.0));
    FrameObject {
        label: format!("Thing  {i}"),
        bbox: [cx - hx, cy - hy, cx + hx, cy + hy],
        score: Some(0.9),
    }
}

fn synthetic_point(rng: &mut Rng, boxes: &[FrameObject], half: f64) -> [f64; 3] {
    let roll = rng.usize(0..10);
    let anywhere = |rng: &mut Rng| [range(rng, -half, half), range(rng, -half, half)];
    let pick = if boxes.is_empty() {
        None
    } else {
        boxes.get(rng.usize(0..boxes.len()))
    };
    let [x, y] = match pick {
        Some(o) if roll < 6 => [range(rng, o.bbox[0], o.bbox[2]), range(rng, o.bbox[1], o.bbox[3])],
        _ => anywhere(rng),
    };
    let z = match roll {
        0..=5 => range(rng, 0.1, 1.0),
        6 | 7 => range(rng, 0.0, 0.04),
        8 => range(rng, 1.3, 2.0),
        _ => range(rng, 0.0, 1.5),
    };
    [x, y, z]
}

/// Returns the synthetic program of `objects` classes.
pub fn synthetic_program(objects: usize) -> Program {
    let params = Params::default();
    let classes = (0..objects)
        .map(|i| VocabularyEntry {
            name: format!("class{i}"),
            kind: KINDS[i % KINDS.len()],
            prompt: format!("thing {i}."),
            labels: vec![format!("class{i}"), format!("thing {i}")],
            named: true,
        })
        .collect::<Vec<_>>();
    let rules = classes
        .iter()
        .enumerate()
        .map(|(i, c)| synthetic_rule(i, c.kind))
        .collect();
    let prompt = classes.iter().map(|c| c.prompt.as_str()).collect::<Vec<_>>().join(" ");
    Program {
        format: PROGRAM_FORMAT.to_string(),
        version: PROGRAM_VERSION,
        params,
        vocabulary: Vocabulary { prompt, classes },
        objects: rules,
        robot: RobotRule::default(),
    }
}

fn origin(i: usize) -> Origin {
    Origin {
        scope: Scope::Online,
        file: "synthetic".into(),
        line: u32::try_from(i + 1).unwrap_or(u32::MAX),
        rule: format!("class{i}: synthetic"),
        sentence: None,
        overrides: Vec::new(),
    }
}

fn synthetic_rule(i: usize, kind: Kind) -> ObjectRule {
    let semantic = match kind {
        Kind::SoftObstacle if i % 8 == 2 => SemanticOp::Stated {
            value: true,
            origin: origin(i),
        },
        Kind::Agent if i % 8 == 5 => SemanticOp::Stated {
            value: false,
            origin: origin(i),
        },
        _ => SemanticOp::Infer,
    };
    let directional = i.is_multiple_of(2).then(|| DirectionalOp {
        side: SIDES[(i / 2) % SIDES.len()],
        origin: origin(i),
    });
    let velocity = i.is_multiple_of(3).then(|| VelocityOp {
        speed: SPEEDS[(i / 3) % SPEEDS.len()],
        origin: origin(i),
    });
    ObjectRule {
        class: format!("class{i}"),
        kind,
        semantic,
        directional,
        velocity,
    }
}

/// Per-tick timing of a benchmark run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BenchStats {
    /// Grid cells per side.
    pub cells: usize,
    /// Points per frame.
    pub points: usize,
    /// Objects per frame.
    pub objects: usize,
    /// Timed ticks.
    pub ticks: usize,
    /// Whether each timed tick also computed the planning space.
    pub plan: bool,
    /// Median tick time.
    pub median: Duration,
    /// 90th percentile (nearest rank).
    pub p90: Duration,
    /// 99th percentile (nearest rank).
    pub p99: Duration,
    /// Fastest tick.
    pub min: Duration,
    /// Slowest tick.
    pub max: Duration,
}

impl fmt::Display for BenchStats {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let us = |d: Duration| d.as_secs_f64() * 1e6;
        let what = if self.plan { "tick + planning space" } else { "tick" };
        writeln!(
            f,
            "{what}: {0} x {0} cells, {1} points, {2} objects, {3} ticks",
            self.cells, self.points, self.objects, self.ticks
        )?;
        write!(
            f,
            "median {:.1} µs  p90 {:.1} µs  p99 {:.1} µs  min {:.1} µs  max {:.1} µs",
            us(self.median),
            us(self.p90),
            us(self.p99),
            us(self.min),
            us(self.max)
        )
    }
}

/// Why a benchmark could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum BenchError {
    /// The synthetic program was rejected.
    Runtime(RuntimeError),
    /// A tick failed.
    Tick(TickError),
    /// Nothing to time.
    NoTicks,
}

impl fmt::Display for BenchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Runtime(e) => write!(f, "{e}"),
            Self::Tick(e) => write!(f, "{e}"),
            Self::NoTicks => write!(f, "the benchmark needs at least one tick"),
        }
    }
}

impl std::error::Error for BenchError {}

/// Times `iterations` ticks of one synthetic frame (seed 1) after a short warm-up, each
/// followed by [`Runtime::plan`] when `plan` is set.
pub fn run_bench(
    cells: usize,
    points: usize,
    objects: usize,
    iterations: usize,
    plan: bool,
) -> Result<BenchStats, BenchError> {
    if iterations == 0 {
        return Err(BenchError::NoTicks);
    }
    let (program, frame) = synthetic_frame(cells, points, objects, 1);
    let mut runtime = Runtime::new(program, RuntimeConfig::default()).map_err(BenchError::Runtime)?;
    let step = |runtime: &mut Runtime| -> Result<(), BenchError> {
        runtime.tick(&frame).map_err(BenchError::Tick)?;
        if plan {
            runtime.plan();
        }
        Ok(())
    };
    for _ in 0..WARMUP_TICKS.min(iterations) {
        step(&mut runtime)?;
    }
    let mut times = Vec::with_capacity(iterations);
    for _ in 0..iterations {
        let start = Instant::now();
        step(&mut runtime)?;
        times.push(start.elapsed());
    }
    times.sort_unstable();
    // `times` holds `iterations >= 1` entries, so every rank indexes it.
    let rank = |p: f64| times[((p * times.len() as f64).ceil() as usize).saturating_sub(1)];
    Ok(BenchStats {
        cells,
        points,
        objects,
        ticks: iterations,
        plan,
        median: rank(0.5),
        p90: rank(0.9),
        p99: rank(0.99),
        min: times[0],
        max: times[times.len() - 1],
    })
}
