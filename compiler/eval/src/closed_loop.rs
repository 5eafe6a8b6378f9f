//! The closed loop of one run, through the real components at 10 Hz of simulated time:
//! the simulated LiDAR and camera feed the grounding pipeline, the runtime builds the
//! layers in a rolling window, A* replans from the robot's pose, the speed profile comes
//! from the kinematic costmap, and the tracker and command limiter drive the
//! differential-drive model at 50 Hz, the footprint checked against every solid thing.
//!
//! Only the sensors and the collision check read the world. The operator (who gives an
//! online instruction when the robot comes near something) reads it too, as a person
//! watching the robot would; the robot is told the goal, as in the paper.

use crate::methods::Method;
use crate::program::{Compiled, Compiler};
use nalgebra::Point2;
use runtime::command::{Platform, Twist};
use runtime::drive::{DriveConfig, Follower};
use runtime::frame::{Pose, RollingWindow};
use runtime::planner::escape::DEFAULT_MAX_ESCAPE_M;
use runtime::planner::{InflationCost, OffMapGoal, PlanError, PlanRequest, PlannedPath, Planner};
use runtime::profile::{speed_profile, ProfileConfig, SpeedProfile};
use runtime::velocity::SpeedSource;
use runtime::{Layers, Runtime, RuntimeConfig};
use serde::Serialize;
use sim::geometry::distance;
use sim::grounding::Grounding;
use sim::robot::footprint_at;
use sim::scenario::{Scenario, Trigger};
use sim::sensors::{Rig, RigConfig};
use sim::trajectory::Sample;
use sim::world::World;

/// The planner's inflation costs for every method: cells within 0.3 m of a blocked or
/// lethal cell cost more (Nav2's cost scaling, 3 per metre), so a path keeps the
/// SCOUT 2.0's corners, which reach 0.58 m from its centre against the 0.35 m radius
/// the planning space removes, off walls and forbidden regions where there is room.
pub const PLANNER_INFLATION: InflationCost = InflationCost {
    radius_m: 0.3,
    scaling: 3.0,
};

/// Ticks per second (perception, costmaps, replanning).
pub const TICK_HZ: f64 = 10.0;
/// Control steps per tick (50 Hz, the SCOUT's command rate).
pub const CONTROL_STEPS: usize = 5;
/// A robot that moves less than this in [`STUCK_S`] has given up, m.
pub const STUCK_M: f64 = 0.3;
/// See [`STUCK_M`], s.
pub const STUCK_S: f64 = 15.0;
/// The paper's rolling window: 10 m x 10 m at 5 cm.
pub const WINDOW: RollingWindow = RollingWindow {
    resolution: 0.05,
    size_x: 10.0,
    size_y: 10.0,
};

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "end", rename_all = "snake_case")]
pub enum End {
    /// The robot stopped at the end of a path that ends at the goal.
    Arrived,
    /// The footprint touched a solid thing.
    Collided {
        /// What it touched.
        with: String,
        /// Where.
        at: [f64; 2],
    },
    /// The time limit passed.
    TimedOut,
    /// It moved less than 0.3 m in 15 s.
    Stuck,
}

/// What one tick shows a [`TickObserver`], borrowed from the loop (nothing is copied).
#[derive(Debug, Clone, Copy)]
pub struct TickView<'t> {
    /// The tick's index, from 0.
    pub index: usize,
    /// Simulated time at the tick, s.
    pub t: f64,
    /// The layers of the tick (the spatial costmap `spat` and the kinematic one `kin`),
    /// in the rolling window around the robot, in the world frame.
    pub layers: &'t Layers,
    /// The path planned at the tick (`None`: no path was found; the robot halts).
    pub path: Option<&'t PlannedPath>,
    /// The robot's pose the tick perceived and planned from.
    pub pose: Pose,
    /// The translational speed commanded at the tick's first control step, m/s.
    pub commanded_mps: f64,
    /// The speed profile's limit at the robot at that step, m/s (0 without a path): the
    /// kinematic limit of `results.json`'s speed series.
    pub profile_limit_mps: f64,
    /// The velocity limiter's limit at the robot's cell (the kinematic costmap, the
    /// robot-wide rule or the platform's maximum), m/s.
    pub cell_limit_mps: f64,
    /// Whether a speed rule sets [`Self::cell_limit_mps`] (else it is the platform's maximum).
    pub cell_limit_ruled: bool,
}

/// Hears every tick of a run once its control steps are done (`normc eval --record`).
/// A run without an observer pays nothing for the possibility.
pub trait TickObserver {
    /// Called once per tick, in order; an error ends the run with that error.
    fn tick(&mut self, tick: &TickView<'_>) -> Result<(), String>;
}

/// Everything a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// One sample per control step.
    pub samples: Vec<Sample>,
    /// The kinematic limit at the robot's progress, per sample, m/s.
    pub limits: Vec<f64>,
    /// How it ended.
    pub end: End,
    /// Ticks run.
    pub ticks: usize,
    /// Ticks whose planning found no path.
    pub no_path_ticks: usize,
    /// The spatial costmap over the world, each cell as last seen.
    pub mosaic: Mosaic,
    /// The programs driven with: `(time, rule file)`, a new entry at each online instruction.
    pub programs: Vec<(f64, String)>,
    /// The front end's and checker's diagnostics, without repeats.
    pub diagnostics: Vec<String>,
    /// Whether an instruction had no recorded LLM answer (the run drives with the rules
    /// the other answers gave; the diagnostic, M514, is in `results.json`).
    pub missing_answers: bool,
    /// The speed rules of the programs driven with (`class: speed`, `robot: speed` for a
    /// robot-wide rule), without repeats, in the order they first appeared.
    pub speed_rules: Vec<String>,
}

/// The settings of a run.
#[derive(Debug, Clone)]
pub struct RunConfig {
    /// The sensors.
    pub rig: RigConfig,
    /// Seed of the sensor noise.
    pub seed: u64,
}

/// The runtime, the grounding and the program of the current instructions.
struct Stack {
    runtime: Runtime,
    grounding: Grounding,
    robot: runtime::program::RobotRule,
}

impl Stack {
    fn new(compiled: &Compiled, method: &Method, rig: &Rig) -> Result<Self, String> {
        let config = RuntimeConfig {
            params: method.overrides()?,
            allow_paper_mode: true,
            rolling_window: Some(WINDOW),
            ..RuntimeConfig::default()
        };
        let runtime = Runtime::new(compiled.program.clone(), config).map_err(|e| e.to_string())?;
        let grounding = Grounding::new(rig.calibration().clone(), &compiled.program, WINDOW)?;
        Ok(Self {
            robot: compiled.program.robot.clone(),
            runtime,
            grounding,
        })
    }
}

/// What the loop carries from tick to tick.
struct State {
    stack: Stack,
    follower: Follower,
    planner: Planner,
    pose: Pose,
    v: f64,
}

/// What a tick planned for its control steps.
struct Course {
    ends_at_goal: bool,
    polyline: Vec<Point2<f64>>,
    profile: Option<SpeedProfile>,
}

/// One run of a method on a scenario.
pub struct Run<'a> {
    scenario: &'a Scenario,
    world: &'a World,
    method: &'a Method,
    compiler: &'a Compiler,
    rig: Rig,
    observer: Option<&'a mut dyn TickObserver>,
    active: Vec<bool>,
    out: RunOutput,
}

impl<'a> Run<'a> {
    /// Prepares a run.
    pub fn new(
        scenario: &'a Scenario,
        world: &'a World,
        method: &'a Method,
        compiler: &'a Compiler,
        config: &RunConfig,
    ) -> Result<Self, String> {
        let rig = Rig::new(config.rig.clone(), config.seed)?;
        let active = scenario
            .instructions
            .online
            .iter()
            .map(|i| i.when == Trigger::Start)
            .collect();
        Ok(Self {
            scenario,
            world,
            method,
            compiler,
            rig,
            observer: None,
            active,
            out: RunOutput {
                samples: Vec::new(),
                limits: Vec::new(),
                end: End::TimedOut,
                ticks: 0,
                no_path_ticks: 0,
                mosaic: Mosaic::new(world),
                programs: Vec::new(),
                diagnostics: Vec::new(),
                missing_answers: false,
                speed_rules: Vec::new(),
            },
        })
    }

    /// Lets `observer` hear every tick of the run.
    pub fn observe(mut self, observer: &'a mut dyn TickObserver) -> Self {
        self.observer = Some(observer);
        self
    }

    /// Runs the loop to its end.
    pub fn run(mut self) -> Result<RunOutput, String> {
        let stack = self.stack(0.0)?;
        let drive = DriveConfig {
            platform: Platform::SCOUT_2_0.with_decel(stack.runtime.params().decel),
            ..DriveConfig::default()
        };
        let mut state = State {
            stack,
            follower: Follower::new(&drive).map_err(|e| e.to_string())?,
            planner: Planner::with_inflation(PLANNER_INFLATION)?,
            pose: self.scenario.start_pose(),
            v: 0.0,
        };
        let limit_s = self.scenario.time_limit();
        for k in 0.. {
            let t = k as f64 / TICK_HZ;
            if t > limit_s {
                self.out.end = End::TimedOut;
                break;
            }
            if let Some(end) = self.tick(&mut state, t)? {
                self.out.end = end;
                break;
            }
        }
        Ok(self.out)
    }

    /// One tick: instructions, perception, costmaps, a plan and its profile, then the
    /// control steps until the next tick. Returns how the run ended, if it did.
    fn tick(&mut self, state: &mut State, t: f64) -> Result<Option<End>, String> {
        if self.trigger(&state.pose) {
            state.stack = self.stack(t)?;
        }
        self.perceive(&mut state.stack, &state.pose)?;
        let pose = state.pose;
        let stack = &state.stack;
        let layers = stack.runtime.layers().ok_or("the tick produced no layers")?;
        let params = stack.runtime.params();
        let plan = plan(&mut state.planner, layers, params, &pose, self.scenario.robot.goal);
        let profile = match &plan {
            Some(path) => Some(profile_of(layers, params, &stack.robot, path, state.v)?),
            None => None,
        };
        self.out.mosaic.paint(&layers.spat);
        self.out.ticks += 1;
        self.out.no_path_ticks += usize::from(plan.is_none());
        state.follower.new_path();
        let course = Course {
            ends_at_goal: plan.as_ref().is_some_and(|p| !p.goal_projected),
            polyline: plan.as_ref().map(PlannedPath::polyline).unwrap_or_default(),
            profile,
        };
        let first_step = self.out.samples.len();
        let mut end = None;
        for j in 0..CONTROL_STEPS {
            let tc = t + j as f64 / (TICK_HZ * CONTROL_STEPS as f64);
            end = self.control(state, &course, t, tc)?;
            if end.is_some() {
                break;
            }
        }
        if let Some(observer) = self.observer.as_deref_mut() {
            let runtime = &state.stack.runtime;
            let cell_limit = runtime.speed_limit_at_robot();
            let view = TickView {
                index: self.out.ticks - 1,
                t,
                layers: runtime.layers().ok_or("the tick produced no layers")?,
                path: plan.as_ref(),
                pose,
                // Every tick runs at least one control step, which pushes its sample first.
                commanded_mps: self.out.samples.get(first_step).map_or(0.0, |s| s.v),
                profile_limit_mps: self.out.limits.get(first_step).copied().unwrap_or(0.0),
                cell_limit_mps: cell_limit.map_or(runtime.params().max_speed_mps, |l| l.mps),
                cell_limit_ruled: cell_limit.is_some_and(|l| !matches!(l.source, SpeedSource::MaxSpeed)),
            };
            observer.tick(&view)?;
        }
        if end.is_some() {
            return Ok(end);
        }
        Ok(self.stuck(t).then_some(End::Stuck))
    }

    /// One control step at time `tc` along the course planned at `t`.
    fn control(&mut self, state: &mut State, course: &Course, t: f64, tc: f64) -> Result<Option<End>, String> {
        let pose = state.pose;
        let (command, limit, arrived) = match &course.profile {
            Some(profile) => {
                let c = state
                    .follower
                    .step(tc, &pose, &course.polyline, profile, t)
                    .map_err(|e| e.to_string())?;
                (c.command, c.limit_mps, c.arrived)
            }
            None => (state.follower.halt(tc).map_err(|e| e.to_string())?, 0.0, false),
        };
        self.out.samples.push(Sample {
            t: tc,
            x: pose.x,
            y: pose.y,
            yaw: pose.yaw,
            v: command.v,
        });
        self.out.limits.push(limit);
        if let Some(solid) = self.world.collision(&footprint_at(pose.x, pose.y, pose.yaw)) {
            return Ok(Some(End::Collided {
                with: solid.describe(self.scenario),
                at: [pose.x, pose.y],
            }));
        }
        let near = distance([pose.x, pose.y], self.scenario.robot.goal) <= GOAL_STOP_M;
        if arrived && course.ends_at_goal && near && command == Twist::STOP {
            return Ok(Some(End::Arrived));
        }
        state.v = command.v;
        state.pose = runtime::tracker::drive(&pose, command, 1.0 / (TICK_HZ * CONTROL_STEPS as f64));
        Ok(None)
    }

    /// Compiles the active instructions and builds the stack for them.
    fn stack(&mut self, t: f64) -> Result<Stack, String> {
        let compiled = self.compiler.compile(self.scenario, self.method, &self.active)?;
        self.out.missing_answers |= compiled.missing_answers;
        for d in &compiled.diagnostics {
            if !self.out.diagnostics.contains(d) {
                self.out.diagnostics.push(d.clone());
            }
        }
        self.out.programs.push((t, compiled.rules.clone()));
        for rule in speed_rules(&compiled.program) {
            if !self.out.speed_rules.contains(&rule) {
                self.out.speed_rules.push(rule);
            }
        }
        Stack::new(&compiled, self.method, &self.rig)
    }

    /// Activates the online instructions whose condition holds; whether any did.
    fn trigger(&mut self, pose: &Pose) -> bool {
        let p = [pose.x, pose.y];
        let mut changed = false;
        for (i, instruction) in self.scenario.instructions.online.iter().enumerate() {
            let Trigger::Near { name, within_m } = &instruction.when else {
                continue;
            };
            if self.active[i] {
                continue;
            }
            let d = match (self.scenario.object(name), self.scenario.region(name)) {
                (Some(o), _) => o.aabb().distance(p),
                (None, Some(r)) => r.polygon().distance(p),
                (None, None) => f64::INFINITY,
            };
            if d <= *within_m {
                self.active[i] = true;
                changed = true;
            }
        }
        changed
    }

    /// Senses, grounds, ticks the runtime and computes the planning space.
    fn perceive(&mut self, stack: &mut Stack, pose: &Pose) -> Result<(), String> {
        let cloud = self.rig.lidar(self.world, pose);
        let detections = match self.method.camera {
            true => {
                let g = &stack.grounding;
                self.rig.camera(self.world, pose, &|class| g.answer(class))
            }
            false => Vec::new(),
        };
        let frame = stack.grounding.process(&cloud, &detections, *pose)?;
        stack.runtime.tick(&frame).map_err(|e| e.to_string())?;
        stack
            .runtime
            .plan()
            .map(|_| ())
            .ok_or_else(|| "the tick produced no layers".to_string())
    }

    /// Whether the robot moved less than [`STUCK_M`] over the last [`STUCK_S`].
    fn stuck(&self, t: f64) -> bool {
        if t < STUCK_S {
            return false;
        }
        let Some(last) = self.out.samples.last() else {
            return false;
        };
        let recent = self.out.samples.iter().rev().take_while(|s| s.t >= t - STUCK_S);
        recent
            .map(|s| distance([s.x, s.y], [last.x, last.y]))
            .fold(0.0, f64::max)
            < STUCK_M
    }
}

/// A robot stopped this near the goal at the end of a path to it has arrived, m.
pub const GOAL_STOP_M: f64 = 0.25;

/// Plans from the robot to the goal (projected onto the window when outside it). When
/// the goal's cell is blocked or cannot be reached inside the window (the goal lies
/// behind a wall the window cuts), to the reachable free cell of the window's border
/// nearest the goal: the candidates are tried nearest first, at most
/// [`BORDER_TRIES`] of them at least [`BORDER_SPACING_M`] apart.
fn plan(
    planner: &mut Planner,
    layers: &Layers,
    params: &runtime::program::Params,
    pose: &Pose,
    goal: [f64; 2],
) -> Option<PlannedPath> {
    let request = PlanRequest {
        start: Point2::new(pose.x, pose.y),
        goal: Point2::new(goal[0], goal[1]),
        off_map_goal: OffMapGoal::Project,
    };
    match planner.plan_layers(layers, params, &request) {
        Ok(path) => Some(path),
        Err(PlanError::GoalBlocked { .. } | PlanError::NoConnection { .. }) => {
            let reached = reachable(layers, [pose.x, pose.y]);
            let candidates = border_candidates(layers, goal).into_iter();
            for border in candidates.filter(|b| reached(b)) {
                if let Ok(mut path) = planner.plan_layers(
                    layers,
                    params,
                    &PlanRequest {
                        goal: border,
                        ..request
                    },
                ) {
                    path.goal_projected = true;
                    return Some(path);
                }
            }
            None
        }
        // A rule or an obstacle appeared under or beside the robot: leave by the
        // shortest way (`Planner::escape`), then on to the goal from the free cell.
        Err(PlanError::StartBlocked { .. }) => {
            let way = planner
                .escape_path(layers, params, request.start, DEFAULT_MAX_ESCAPE_M)
                .ok()?;
            let &[x, y] = way.points.last()?;
            // The way ends on a free cell, so this plan does not come back here.
            let from = Pose { x, y, ..*pose };
            match plan(planner, layers, params, &from, goal) {
                Some(rest) => Some(way.then(rest)),
                None => Some(way),
            }
        }
        Err(_) => None,
    }
}

/// Which cells the planner can reach from `start`: a flood fill over the cells that are
/// neither blocked nor lethal, 4-connected as A* without corner cutting is. A border
/// cell out of reach is not searched for (a failed search visits every reachable cell).
fn reachable(layers: &Layers, start: [f64; 2]) -> impl Fn(&Point2<f64>) -> bool {
    let spec = *layers.spat.spec();
    let (w, h) = (spec.width, spec.height);
    let mut seen = vec![false; w * h];
    let free = |x: usize, y: usize| {
        let clear = layers.blocked.as_ref().is_some_and(|b| b.get(x, y) == Some(false));
        clear && layers.spat.get(x, y).is_some_and(|c| c < 255)
    };
    if let Some((sx, sy)) = spec.cell_of(Point2::new(start[0], start[1])) {
        let mut stack = vec![(sx, sy)];
        seen[sy * w + sx] = true;
        while let Some((x, y)) = stack.pop() {
            for (nx, ny) in [(x.wrapping_sub(1), y), (x + 1, y), (x, y.wrapping_sub(1)), (x, y + 1)] {
                if nx < w && ny < h && !seen[ny * w + nx] && free(nx, ny) {
                    seen[ny * w + nx] = true;
                    stack.push((nx, ny));
                }
            }
        }
    }
    move |p: &Point2<f64>| spec.cell_of(*p).is_some_and(|(x, y)| seen[y * w + x])
}

/// Border cells tried when the goal cannot be reached.
pub const BORDER_TRIES: usize = 8;
/// Least distance between two border cells tried, m.
pub const BORDER_SPACING_M: f64 = 1.0;

/// The centres of the window's free border cells, nearest `goal` first, spaced out.
fn border_candidates(layers: &Layers, goal: [f64; 2]) -> Vec<Point2<f64>> {
    let Some(blocked) = layers.blocked.as_ref() else {
        return Vec::new();
    };
    let spec = *layers.spat.spec();
    let (w, h) = (spec.width, spec.height);
    let ring = (0..w)
        .flat_map(|x| [(x, 0), (x, h - 1)])
        .chain((0..h).flat_map(|y| [(0, y), (w - 1, y)]));
    let mut free: Vec<Point2<f64>> = ring
        .filter(|&(x, y)| blocked.get(x, y) == Some(false) && layers.spat.get(x, y).is_some_and(|c| c < 255))
        .filter_map(|(x, y)| spec.cell_center(x, y))
        .collect();
    free.sort_by(|a, b| distance([a.x, a.y], goal).total_cmp(&distance([b.x, b.y], goal)));
    let mut chosen: Vec<Point2<f64>> = Vec::new();
    for p in free {
        if chosen.len() == BORDER_TRIES {
            break;
        }
        if chosen
            .iter()
            .all(|c| distance([c.x, c.y], [p.x, p.y]) >= BORDER_SPACING_M)
        {
            chosen.push(p);
        }
    }
    chosen
}

fn profile_of(
    layers: &Layers,
    params: &runtime::program::Params,
    robot: &runtime::program::RobotRule,
    path: &PlannedPath,
    v: f64,
) -> Result<SpeedProfile, String> {
    let config = ProfileConfig {
        start_mps: v.max(0.0),
        ..ProfileConfig::from_params(params)
    };
    speed_profile(layers, params, robot, &path.grid, &path.polyline(), config).map_err(|e| e.to_string())
}

/// The speed rules of a program: `class: speed` per object rule with a speed, then
/// `robot: speed` for the robot-wide rule.
pub fn speed_rules(program: &runtime::Program) -> Vec<String> {
    let objects = program
        .objects
        .iter()
        .filter_map(|o| o.velocity.as_ref().map(|v| format!("{}: {}", o.class, v.speed)));
    let robot = program.robot.velocity.as_ref().map(|v| format!("robot: {}", v.speed));
    objects.chain(robot).collect()
}

/// The spatial costmap over the whole world, each cell as the robot last saw it
/// (`None`: never in the window).
#[derive(Debug, Clone)]
pub struct Mosaic {
    /// The grid over the world's extent.
    pub spec: runtime::GridSpec,
    /// One value per cell, row-major from `iy = 0`.
    pub cells: Vec<Option<u8>>,
}

impl Mosaic {
    fn new(world: &World) -> Self {
        let r = WINDOW.resolution;
        let e = world.extent;
        let spec = runtime::GridSpec {
            resolution: r,
            width: ((e.max[0] - e.min[0]) / r).ceil() as usize,
            height: ((e.max[1] - e.min[1]) / r).ceil() as usize,
            origin: e.min,
        };
        Self {
            cells: vec![None; spec.width * spec.height],
            spec,
        }
    }

    fn paint(&mut self, spat: &runtime::Grid<u8>) {
        let s = *spat.spec();
        let r = self.spec.resolution;
        let dx = ((s.origin[0] - self.spec.origin[0]) / r).round() as i64;
        let dy = ((s.origin[1] - self.spec.origin[1]) / r).round() as i64;
        let (w, h) = (self.spec.width as i64, self.spec.height as i64);
        for iy in 0..s.height {
            let my = iy as i64 + dy;
            if !(0..h).contains(&my) {
                continue;
            }
            for ix in 0..s.width {
                let mx = ix as i64 + dx;
                if (0..w).contains(&mx) {
                    self.cells[(my * w + mx) as usize] = spat.get(ix, iy);
                }
            }
        }
    }
}
