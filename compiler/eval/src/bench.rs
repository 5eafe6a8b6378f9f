//! A suite run: every scenario with every method, in parallel over the runs (rayon),
//! deterministic for a seed (each run's sensor noise is seeded from the suite seed and
//! the scenario's id, the same for every method, whatever the order the runs finish in).

use crate::closed_loop::{End, Run, RunConfig, RunOutput};
use crate::methods::Method;
use crate::picture;
use crate::program::Compiler;
use crate::record::{self, RunInfo};
use crate::score::{score, Score};
use rayon::prelude::*;
use serde::Serialize;
use sim::robot::shortest_path_length;
use sim::scenario::{Category, Scenario};
use sim::sensors::RigConfig;
use sim::world::World;
use std::path::PathBuf;

/// A scenario of a suite and the file it came from.
#[derive(Debug, Clone)]
pub struct SuiteScenario {
    /// The file, relative to the suite's folder.
    pub file: String,
    /// The scenario.
    pub scenario: Scenario,
}

/// The settings of a suite run.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The suite seed.
    pub seed: u64,
    /// Runs at once (0: one per core).
    pub jobs: usize,
    /// The sensors.
    pub rig: RigConfig,
    /// Folder of recorded LLM answers (the `normnav-llm` ablation).
    pub llm_replay: Option<PathBuf>,
    /// Where to write one picture per run (`<id>/<method>.png`), if anywhere.
    pub pictures: Option<PathBuf>,
    /// Where to record every tick of the run as MCAP (`record` module), if anywhere: only
    /// for a selection of exactly one run (one scenario, one method).
    pub record: Option<PathBuf>,
}

/// The result of one run.
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    /// The scenario's id.
    pub scenario: String,
    /// Its file.
    pub file: String,
    /// Its category.
    pub category: Category,
    /// The method's name.
    pub method: String,
    /// The sensor seed of the run.
    pub seed: u64,
    /// How the run ended.
    pub end: End,
    /// Simulated seconds driven.
    pub time_s: f64,
    /// Ticks run.
    pub ticks: usize,
    /// The metrics.
    pub score: Score,
    /// The rule files driven with, `(time, rules)`.
    pub programs: Vec<(f64, String)>,
    /// Diagnostics of the front end and the checker.
    pub diagnostics: Vec<String>,
    /// The picture, relative to the pictures' folder.
    pub picture: Option<String>,
    /// Speed over distance: `(s_m, speed_mps, limit_mps)` every 0.25 m.
    pub speed: Vec<[f64; 3]>,
    /// The speed rules of the programs driven with (`class: speed`, `robot: speed`).
    pub speed_rules: Vec<String>,
}

/// Prepared once per scenario.
struct Prepared<'a> {
    item: &'a SuiteScenario,
    world: World,
    compiler: Compiler,
    shortest_m: f64,
    seed: u64,
}

/// Runs every scenario with every method; `progress` hears of each finished run.
pub fn run_suite(
    suite: &[SuiteScenario],
    methods: &[Method],
    settings: &Settings,
    progress: &(dyn Fn(&RunResult) + Sync),
) -> Result<Vec<RunResult>, String> {
    if let Some(path) = &settings.record {
        check_one_run(suite.len(), methods.len(), path)?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(settings.jobs)
        .build()
        .map_err(|e| format!("cannot start the worker threads: {e}"))?;
    pool.install(|| {
        let prepared: Vec<Prepared> = suite
            .par_iter()
            .map(|item| prepare(item, settings))
            .collect::<Result<_, _>>()?;
        let pairs: Vec<(&Prepared, &Method)> = prepared
            .iter()
            .flat_map(|p| methods.iter().map(move |m| (p, m)))
            .collect();
        pairs
            .par_iter()
            .map(|(p, m)| {
                let result = run_one(p, m, settings)?;
                progress(&result);
                Ok(result)
            })
            .collect()
    })
}

fn prepare<'a>(item: &'a SuiteScenario, settings: &Settings) -> Result<Prepared<'a>, String> {
    let s = &item.scenario;
    let world = World::new(s);
    let start = [s.robot.start.x, s.robot.start.y];
    let shortest_m = shortest_path_length(&world, start, s.robot.goal).ok_or_else(|| {
        format!(
            "{}: no collision-free path for the robot's footprint joins robot.start and robot.goal",
            item.file
        )
    })?;
    let compiler = Compiler::new(s, settings.llm_replay.clone()).map_err(|e| format!("{}: {e}", item.file))?;
    Ok(Prepared {
        item,
        world,
        compiler,
        shortest_m,
        seed: run_seed(settings.seed, &s.id),
    })
}

/// A recording holds one run: refuses any other selection, before anything runs.
pub fn check_one_run(scenarios: usize, methods: usize, path: &std::path::Path) -> Result<(), String> {
    if scenarios == 1 && methods == 1 {
        return Ok(());
    }
    Err(format!(
        "`--record {}` records one run, and this selection has {} ({scenarios} scenario{} x {methods} method{}): \
         give one scenario file and one method (`--methods NAME`)",
        path.display(),
        scenarios * methods,
        if scenarios == 1 { "" } else { "s" },
        if methods == 1 { "" } else { "s" },
    ))
}

/// The sensor seed of a scenario's runs: the suite seed mixed with the id (FNV-1a).
pub fn run_seed(seed: u64, id: &str) -> u64 {
    id.bytes().fold(seed ^ 0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    })
}

fn run_one(p: &Prepared, method: &Method, settings: &Settings) -> Result<RunResult, String> {
    let s = &p.item.scenario;
    let config = RunConfig {
        rig: settings.rig.clone(),
        seed: p.seed,
    };
    let fault = |e: String| format!("{} with method `{}`: {e}", p.item.file, method.name);
    let run = Run::new(s, &p.world, method, &p.compiler, &config).map_err(fault)?;
    let out = match &settings.record {
        None => run.run(),
        Some(path) => {
            let info = RunInfo {
                scenario: s.id.clone(),
                file: p.item.file.clone(),
                method: method.name.to_string(),
                seed: p.seed,
            };
            let mut recorder = record::create(path, info).map_err(fault)?;
            let out = run.observe(&mut recorder).run();
            let sink = recorder.finish().map_err(fault)?;
            sink.into_inner()
                .map_err(|e| format!("cannot write `{}`: {}", path.display(), e.error()))
                .map_err(fault)?;
            out
        }
    }
    .map_err(fault)?;
    let score = score(s, &p.world, &out, p.shortest_m);
    let picture = match &settings.pictures {
        Some(dir) => {
            let rel = format!("{}/{}.png", s.id, method.name);
            picture::write(&dir.join(&rel), s, &out, &score, method).map_err(fault)?;
            Some(rel)
        }
        None => None,
    };
    Ok(RunResult {
        scenario: s.id.clone(),
        file: p.item.file.clone(),
        category: s.category,
        method: method.name.to_string(),
        seed: p.seed,
        time_s: out.samples.last().map_or(0.0, |x| x.t),
        end: out.end.clone(),
        ticks: out.ticks,
        speed: speed_over_distance(&out),
        score,
        programs: out.programs,
        diagnostics: out.diagnostics,
        speed_rules: out.speed_rules,
        picture,
    })
}

/// The step of the speed-over-distance series, m.
pub const SPEED_STEP_M: f64 = 0.25;

/// `(s, commanded speed, kinematic limit)` at the first sample past every [`SPEED_STEP_M`].
fn speed_over_distance(out: &RunOutput) -> Vec<[f64; 3]> {
    let mut series = Vec::new();
    let (mut s, mut next) = (0.0, 0.0);
    let mut prev: Option<[f64; 2]> = None;
    for (sample, limit) in out.samples.iter().zip(&out.limits) {
        let p = [sample.x, sample.y];
        s += prev.map_or(0.0, |q| sim::geometry::distance(p, q));
        prev = Some(p);
        if s >= next {
            series.push([s, sample.v, *limit]);
            next += SPEED_STEP_M;
        }
    }
    series
}
