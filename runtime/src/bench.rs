//! Synthetic frames and a tick timer, for `normc bench tick` and the criterion benchmark.
//!
//! [`synthetic_frame`] builds a program and a frame from a seed with a small xorshift
//! generator: one class per object (kinds cycling solid, agent, soft, region), every
//! second class with a side rule (left, right, middle in turn), every third with a
//! speed rule, some soft obstacles stated traversable and some agents stated not.
//! Points fall 60% inside object boxes at obstacle height, 20% on the ground, 10% above
//! the robot and 10% anywhere. The robot's heading is arbitrary (not axis-aligned).

use crate::engine::{Runtime, RuntimeConfig, RuntimeError, TickError};
use crate::frame::{Frame, FrameObject, GridSource, ParamOverrides, Pose};
use crate::grid::GridSpec;
use crate::program::{
    DirectionalOp, Enlarge, ObjectKind, ObjectRule, Origin, Params, Program, RobotRule, Scope, SemanticOp, Side, Speed,
    VelocityOp, Vocabulary, VocabularyEntry, PROGRAM_FORMAT, PROGRAM_VERSION,
};
use crate::velocity::{speed_cost, speed_mps};
use std::fmt;
use std::time::{Duration, Instant};

/// Resolution of synthetic grids, m.
pub const RESOLUTION: f64 = 0.05;
/// Untimed ticks before timing starts.
pub const WARMUP_TICKS: usize = 20;

/// A xorshift64* generator: deterministic, no dependency.
#[derive(Debug, Clone)]
pub struct XorShift(u64);

impl XorShift {
    /// Seeds a generator (a zero seed is replaced by a fixed odd constant).
    pub fn new(seed: u64) -> Self {
        Self(if seed == 0 { 0x9e37_79b9_7f4a_7c15 } else { seed })
    }

    /// Returns the next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Returns a number uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    /// Returns an index uniform in `0..n` (0 when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            return 0;
        }
        (self.next_u64() % n as u64) as usize
    }
}

const KINDS: [ObjectKind; 4] = [
    ObjectKind::SolidObstacle,
    ObjectKind::Agent,
    ObjectKind::SoftObstacle,
    ObjectKind::Region,
];
const SIDES: [Side; 3] = [Side::Left, Side::Right, Side::Middle];
const SPEEDS: [Speed; 3] = [Speed::Slow, Speed::Normal, Speed::Fast];

/// Returns a synthetic program and frame: a square fixed grid of `cells_per_side` cells
/// at 0.05 m centred on the origin, `points` points and `objects` objects.
pub fn synthetic_frame(cells_per_side: usize, points: usize, objects: usize, seed: u64) -> (Program, Frame) {
    let mut rng = XorShift::new(seed);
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
        yaw: rng.range(-std::f64::consts::PI, std::f64::consts::PI),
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

fn synthetic_object(rng: &mut XorShift, i: usize, half: f64) -> FrameObject {
    let inner = (half - 0.5).max(0.0);
    let (cx, cy) = (rng.range(-inner, inner), rng.range(-inner, inner));
    let (hx, hy) = (rng.range(0.15, 1.0), rng.range(0.15, 1.0));
    FrameObject {
        label: format!("Thing  {i}"),
        bbox: [cx - hx, cy - hy, cx + hx, cy + hy],
        score: Some(0.9),
    }
}

fn synthetic_point(rng: &mut XorShift, boxes: &[FrameObject], half: f64) -> [f64; 3] {
    let roll = rng.below(10);
    let anywhere = |rng: &mut XorShift| [rng.range(-half, half), rng.range(-half, half)];
    let [x, y] = match boxes.get(rng.below(boxes.len())) {
        Some(o) if roll < 6 => [rng.range(o.bbox[0], o.bbox[2]), rng.range(o.bbox[1], o.bbox[3])],
        _ => anywhere(rng),
    };
    let z = match roll {
        0..=5 => rng.range(0.1, 1.0),
        6 | 7 => rng.range(0.0, 0.04),
        8 => rng.range(1.3, 2.0),
        _ => rng.range(0.0, 1.5),
    };
    [x, y, z]
}

/// Returns the synthetic program of `objects` classes.
pub fn synthetic_program(objects: usize) -> Program {
    let params = Params::default();
    let classes = (0..objects)
        .map(|i| VocabularyEntry {
            name: format!("class{i}"),
            kind: KINDS.get(i % KINDS.len()).copied().unwrap_or(ObjectKind::SolidObstacle),
            prompt: format!("thing {i}."),
            labels: vec![format!("class{i}"), format!("thing {i}")],
        })
        .collect::<Vec<_>>();
    let rules = classes
        .iter()
        .enumerate()
        .map(|(i, c)| synthetic_rule(i, c.kind, &params))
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

fn synthetic_rule(i: usize, kind: ObjectKind, params: &Params) -> ObjectRule {
    let semantic = match kind {
        ObjectKind::SoftObstacle if i % 8 == 2 => SemanticOp::Stated {
            value: true,
            origin: origin(i),
        },
        ObjectKind::Agent if i % 8 == 5 => SemanticOp::Stated {
            value: false,
            origin: origin(i),
        },
        _ => SemanticOp::Infer,
    };
    let enlarge = match &semantic {
        SemanticOp::Stated { value: true, .. } => Enlarge::Never,
        SemanticOp::Stated { value: false, .. } => Enlarge::Always,
        SemanticOp::Infer => Enlarge::IfNonTraversable,
    };
    let directional = i.is_multiple_of(2).then(|| {
        let side = SIDES.get((i / 2) % SIDES.len()).copied().unwrap_or(Side::Left);
        DirectionalOp::new(side, params, enlarge, origin(i))
    });
    let velocity = i.is_multiple_of(3).then(|| {
        let speed = SPEEDS.get((i / 3) % SPEEDS.len()).copied().unwrap_or(Speed::Slow);
        let (cost, target_mps) = (speed_cost(speed, params), speed_mps(speed, params));
        VelocityOp {
            speed,
            cost,
            target_mps,
            origin: origin(i),
        }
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
    let rank = |p: f64| {
        let i = ((p * times.len() as f64).ceil() as usize).saturating_sub(1);
        times.get(i).copied().unwrap_or_default()
    };
    Ok(BenchStats {
        cells,
        points,
        objects,
        ticks: iterations,
        plan,
        median: rank(0.5),
        p90: rank(0.9),
        p99: rank(0.99),
        min: times.first().copied().unwrap_or_default(),
        max: times.last().copied().unwrap_or_default(),
    })
}
