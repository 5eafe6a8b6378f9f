//! Command-line arguments of every verb.

use crate::words::word;
use clap::{Args, Parser, Subcommand, ValueEnum};
use compiler::render::ErrorFormat;
use export::LayerName;
use nl::llm::LlmArgs;
use std::path::PathBuf;
use vocab::Mode;

/// normc: the normnav rule compiler. Checks behavioural navigation rules, written in the
/// rule language or in plain language, and compiles them into layer programs that the
/// normnav runtime turns into costmaps.
#[derive(Debug, Parser)]
#[command(name = "normc", version, propagate_version = true, max_term_width = 100)]
#[command(after_help = "Exit codes: 0 clean, 1 errors (or warnings under --deny-warnings), 2 usage or I/O problems.")]
pub struct Cli {
    /// How diagnostics are printed.
    #[arg(long, value_parser = word::<ErrorFormat>(), default_value = "human", global = true)]
    pub error_format: ErrorFormat,
    /// When to colour human diagnostics.
    #[arg(long, value_enum, default_value_t = Color::Auto, global = true)]
    pub color: Color,
    /// Treat warnings as errors (exit code 1).
    #[arg(long, global = true)]
    pub deny_warnings: bool,
    /// Make unknown objects errors instead of warnings.
    #[arg(long, global = true)]
    pub strict: bool,
    /// Use this ontology instead of the embedded one.
    #[arg(long, value_name = "FILE", global = true)]
    pub ontology: Option<PathBuf>,
    /// Use this lexicon (the offline parser's phrases) instead of the embedded one.
    #[arg(long, value_name = "FILE", global = true)]
    pub lexicon: Option<PathBuf>,
    /// Read inputs up to this size (such as `1GiB`) instead of the limit of each kind:
    /// 16 MiB for rule, instruction, path, ontology and lexicon files, 64 MiB for
    /// programs, 256 MiB for frames.
    #[arg(long, value_name = "SIZE", value_parser = crate::io::parse_size, global = true)]
    pub max_input: Option<u64>,
    /// The largest grid a frame may ask for, in cells (default 4194304, 2048 x 2048).
    #[arg(long, value_name = "N", value_parser = bounded(1, 1 << 30), global = true)]
    pub max_cells: Option<usize>,
    /// The verb.
    #[command(subcommand)]
    pub command: Command,
}

/// When to use colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Color {
    /// When standard error is a terminal and NO_COLOR is unset.
    Auto,
    /// Always.
    Always,
    /// Never.
    Never,
}

/// The verbs.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Compile rules (`.norm`) or instructions (any other file) into a layer program.
    Compile(CompileArgs),
    /// Report every diagnostic, produce nothing.
    Check(FileArgs),
    /// Run the lints; any warning fails (exit 1). `--list` lists the lints.
    Lint(LintArgs),
    /// Explain a rule file (layers, costs, overrides) or a diagnostic code such as `E102`.
    Explain(ExplainArgs),
    /// Print the canonical form of a rule file (`--write` rewrites it, `--check` only checks).
    Fmt(FmtArgs),
    /// Parse natural-language instructions and print tuples, rules or the program.
    Parse(ParseArgs),
    /// Ground objects: a calibration, LiDAR clouds and masks into frames `tick` reads.
    Ground(GroundArgs),
    /// Run one runtime tick on a frame and write every layer as map files.
    Tick(TickArgs),
    /// Run one tick and render a layer as a PNG picture.
    Render(RenderArgs),
    /// Run one tick and plan a path to a goal, with its speed profile.
    #[command(long_about = PLAN_HELP)]
    Plan(PlanArgs),
    /// Plan, then follow the path: also the SCOUT 2.0 CAN log and the SpeedLimit messages.
    #[command(long_about = DRIVE_HELP)]
    Drive(DriveArgs),
    /// Measure the runtime.
    Bench(BenchArgs),
    /// Run a benchmark suite: every scenario with every method, through the whole pipeline.
    #[command(long_about = EVAL_HELP)]
    Eval(EvalArgs),
}

/// The long help of `eval`.
const EVAL_HELP: &str = "Run a benchmark suite: every scenario (YAML, see the simulator's README and \
rules/scenarios/schema.json) with every method, each a configuration of the same stack, in closed loop at 10 Hz \
of simulated time: instructions, offline parser, compiler, simulated LiDAR and camera, grounding, runtime, A*, \
speed profile, tracker and the SCOUT 2.0 model.

Prints the table (task x method: SR, SPL, FD, BFA) and writes into --out: table.md, summary.csv, runs.csv, \
results.json, and pictures/<scenario>/<method>.png (the costmap as seen, the human path in white, the executed \
path in orange, red rings where a predicate broke), and figures/: alpha_sweep.png (BFA and SR against the \
side gradient's alpha, when two or more of normnav-alpha-* and normnav ran), speed/<scenario>.png for every \
scenario whose program has a speed rule, speed-experiment/<family>.png for scenarios that share a scene (the \
slow / normal / fast experiment), each with a CSV of the numbers plotted. --record FILE.mcap writes every tick \
of a one-run selection (one scenario, one method) for Foxglove. The same seed gives the same numbers, \
whatever --jobs.";

/// The long help of `plan`.
const PLAN_HELP: &str = "Run one tick on a frame, then plan a path from the robot (or --start) to --goal \
over the spatial costmap and its planning space, and the speed profile along it from the kinematic costmap.

Cost model (Nav2 NavFn's): 8-connected moves, no corner cutting past a blocked cell; a move costs its length \
in metres x (neutral_cost + cost_factor x C_spat of the cell entered), defaults 50 and 0.8 (--set \
neutral_cost=60 --set cost_factor=1). Free floor (100) costs 130 per metre, a preferred side down to 50, so \
the path is drawn to the preferred side, and lethal (255) or blocked cells are never entered. The search is \
A* with an admissible octile heuristic and is exactly optimal in fixed-point costs.

A goal off a rolling window is projected onto the window's edge (the grid cell nearest the goal); off a \
fixed map it is an error. Speed profile: the kinematic limit of each cell, the robot already slow entering a \
slow zone (deceleration `decel`, default 0.5 m/s^2); --robot-cell gives the paper's robot-cell-only limit.

Writes into --out: path.json, path.csv (index,ix,iy,x,y,spat), plan.png, speed_profile.csv \
(s_m,x,y,limit_mps,speed_mps,source), speed_profile.png and summary.json with a `plan` entry.";

/// The long help of `drive`.
const DRIVE_HELP: &str = "Plan as `normc plan` does, then follow the path with the pure-pursuit tracker on a \
differential-drive model at --rate Hz (50 or more), the commands clamped to the SCOUT 2.0 (1.5 m/s, \
0.5235 rad/s) and ramped at its acceleration limits.

Also writes: scout.log, the AgileX protocol v2 CAN frames as candump log lines (control mode 421#01, then \
one motion command 111#VVVVWWWW00000000 per step: linear mm/s and angular 0.001 rad/s, int16 big-endian), \
which `canplayer -I scout.log` replays (bring the bus up with `ip link set can0 up type can bitrate 500000`); \
speed_limits.jsonl, the nav2_msgs/SpeedLimit messages (`percentage`, `speed_limit`) each time the limit \
changes, a real limit never 0 (0 means no limit in Nav2); trajectory.csv (t,x,y,yaw,v,w,planned_mps).";

/// What kind of text the input is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputKind {
    /// Natural-language instructions.
    Nl,
    /// The rule language.
    Dsl,
}

/// What `compile` and `parse` print.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Emit {
    /// The layer program as JSON.
    Json,
    /// The layer program as YAML.
    Yaml,
    /// The rule file generated from instructions (for review and commit).
    Dsl,
    /// One JSON line per sentence with its tuples and diagnostics.
    Tuples,
}

/// A single input file.
#[derive(Debug, Clone, Args)]
pub struct FileArgs {
    /// The input file; `-` reads standard input.
    pub file: String,
    /// How to read the input (guessed from the extension: `.norm` is the rule language).
    #[arg(long, value_enum)]
    pub input: Option<InputKind>,
    /// Override the program's mode.
    #[arg(long, value_parser = word::<Mode>())]
    pub mode: Option<Mode>,
    /// Natural-language back end (offline parser unless `--llm` is given).
    #[command(flatten)]
    pub llm: LlmArgs,
}

/// Arguments of `compile`.
#[derive(Debug, Args)]
pub struct CompileArgs {
    /// Input and back end.
    #[command(flatten)]
    pub file: FileArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Emit::Json)]
    pub emit: Emit,
    /// Write the output here instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Arguments of `parse`.
#[derive(Debug, Args)]
pub struct ParseArgs {
    /// Input and back end.
    #[command(flatten)]
    pub file: FileArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Emit::Tuples)]
    pub emit: Emit,
    /// Write the output here instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Arguments of `lint`.
#[derive(Debug, Args)]
pub struct LintArgs {
    /// The input file (rule language or instructions); `-` reads standard input.
    #[arg(required_unless_present = "list")]
    pub file: Option<String>,
    /// List every lint with its code.
    #[arg(long)]
    pub list: bool,
    /// How to read the input.
    #[arg(long, value_enum)]
    pub input: Option<InputKind>,
    /// Natural-language back end.
    #[command(flatten)]
    pub llm: LlmArgs,
}

/// Arguments of `explain`.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    /// A rule or instruction file, or a diagnostic code such as `E102`.
    #[arg(required_unless_present = "list")]
    pub target: Option<String>,
    /// List every diagnostic code.
    #[arg(long)]
    pub list: bool,
    /// How to read the input.
    #[arg(long, value_enum)]
    pub input: Option<InputKind>,
    /// Override the program's mode.
    #[arg(long, value_parser = word::<Mode>())]
    pub mode: Option<Mode>,
    /// Natural-language back end.
    #[command(flatten)]
    pub llm: LlmArgs,
}

/// Arguments of `fmt`.
#[derive(Debug, Args)]
pub struct FmtArgs {
    /// The rule file; `-` reads standard input.
    pub file: String,
    /// Exit 1 when the file is not in canonical form; print nothing else.
    #[arg(long, conflicts_with = "write")]
    pub check: bool,
    /// Rewrite the file in place.
    #[arg(long)]
    pub write: bool,
}

/// Arguments of `tick`.
#[derive(Debug, Args)]
pub struct TickArgs {
    /// The layer program (JSON or YAML), or a rule file to compile first.
    #[arg(long, short)]
    pub program: String,
    /// The frame (JSON or YAML).
    #[arg(long, short)]
    pub frame: PathBuf,
    /// Directory for the map files (created when missing).
    #[arg(long, short)]
    pub out: PathBuf,
    /// Override a runtime parameter for this run: `--set alpha=2 --set margin=50cm`
    /// (alpha, margin, tau, z_min, h_max, robot_radius; SI units unless one is given).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Override the program's mode.
    #[arg(long, value_parser = word::<Mode>())]
    pub mode: Option<Mode>,
}

/// Arguments of `ground`.
#[derive(Debug, Args)]
#[command(
    after_help = "One frame: --cloud with --masks (or --image with --segmenter), written to --out as a frame file.\n\
Sequence: --sequence DIR holding frames.csv (columns cloud,masks,x,y,yaw; paths relative to DIR),\n\
one frame file per line written into the directory --out, objects tracked across the frames."
)]
pub struct GroundArgs {
    /// The calibration file (YAML; ROS CameraInfo keys accepted).
    #[arg(long, value_name = "FILE", required_unless_present = "print_prompt")]
    pub calib: Option<PathBuf>,
    /// The layer program (JSON or YAML) or a rule file: its classes, prompt, z_min and h_max.
    #[arg(long, short, value_name = "FILE")]
    pub program: Option<String>,
    /// The LiDAR cloud of one frame: `.pcd` (PCD v0.7) or `.bin` (KITTI).
    #[arg(long, value_name = "FILE", conflicts_with = "sequence", required_unless_present_any = ["sequence", "print_prompt"])]
    pub cloud: Option<PathBuf>,
    /// The frame's masks: a Grounded-SAM-2 result (JSON) or a legend of PNG masks (YAML or JSON).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["sequence", "image"])]
    pub masks: Option<PathBuf>,
    /// The frame's camera image, segmented by the service at `--segmenter`.
    #[arg(long, value_name = "FILE", requires = "segmenter", conflicts_with = "sequence")]
    pub image: Option<PathBuf>,
    /// A Grounded-SAM-2 HTTP service (POST of the image, the prompt as a query parameter).
    #[arg(long, value_name = "URL", requires = "image")]
    pub segmenter: Option<String>,
    /// Seconds to wait for the segmenter.
    #[arg(long, default_value_t = 30.0, value_name = "SECONDS")]
    pub timeout: f64,
    /// The base's odometry pose in the costmap frame: `x,y,yaw` (metres, radians).
    #[arg(long, value_name = "X,Y,YAW", allow_hyphen_values = true)]
    pub pose: Option<String>,
    /// A folder of frames with poses (see below).
    #[arg(long, value_name = "DIR")]
    pub sequence: Option<PathBuf>,
    /// Where to write: the frame file, or the folder of frame files in sequence mode.
    #[arg(long, short, value_name = "PATH", required_unless_present = "print_prompt")]
    pub out: Option<PathBuf>,
    /// Perception settings (YAML: score_threshold, dbscan, track, ground, instances, grid).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// DBSCAN radius, metres (default 0.2).
    #[arg(long)]
    pub eps: Option<f64>,
    /// DBSCAN core points (default 20).
    #[arg(long)]
    pub min_points: Option<usize>,
    /// Frames aggregated per object (default 10).
    #[arg(long)]
    pub window: Option<usize>,
    /// Detections scoring below this are dropped (default 0.3).
    #[arg(long)]
    pub score_threshold: Option<f64>,
    /// Print the Grounded-SAM-2 prompt of the program and exit.
    #[arg(long, requires = "program")]
    pub print_prompt: bool,
}

/// Arguments of `render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The layer program (JSON or YAML), or a rule file to compile first.
    #[arg(long, short)]
    pub program: String,
    /// The frame (JSON or YAML).
    #[arg(long, short)]
    pub frame: PathBuf,
    /// The layer to draw.
    #[arg(long, short, value_parser = word::<LayerName>(), default_value = "spat")]
    pub layer: LayerName,
    /// A path to draw: JSON or YAML list of `[x, y]` points.
    #[arg(long)]
    pub path: Option<PathBuf>,
    /// The PNG to write.
    #[arg(long, short)]
    pub output: PathBuf,
    /// Override a runtime parameter for this run: `--set alpha=2 --set margin=50cm`
    /// (alpha, margin, tau, z_min, h_max, robot_radius; SI units unless one is given).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Override the program's mode.
    #[arg(long, value_parser = word::<Mode>())]
    pub mode: Option<Mode>,
}

/// Arguments of `plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// The layer program (JSON or YAML), or a rule file to compile first.
    #[arg(long, short)]
    pub program: String,
    /// The frame (JSON or YAML).
    #[arg(long, short)]
    pub frame: PathBuf,
    /// The goal, `x,y` in metres in the grid frame.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    pub goal: String,
    /// The start, `x,y` in metres (default: the frame's robot pose).
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    pub start: Option<String>,
    /// Directory for the output files (created when missing).
    #[arg(long, short)]
    pub out: PathBuf,
    /// Also write the smoothed path (for tracking) into path.json and plan.png.
    #[arg(long)]
    pub smooth: bool,
    /// Price cells within M metres of an impassable cell higher, falling off as Nav2's
    /// inflation layer does (cost scaling 3 per metre), so the path keeps off walls and
    /// obstacles where there is room; 0 (the default) plans with the cost model alone.
    #[arg(long, value_name = "M", default_value_t = 0.0)]
    pub inflation: f64,
    /// Limit speeds by the robot's cell only, as the paper does (no look-ahead).
    #[arg(long)]
    pub robot_cell: bool,
    /// Override a parameter for this run: `--set neutral_cost=60 --set decel=0.3`
    /// (also alpha, margin, tau, z_min, h_max, robot_radius, cost_factor).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Override the program's mode.
    #[arg(long, value_parser = word::<Mode>())]
    pub mode: Option<Mode>,
}

/// Arguments of `drive`.
#[derive(Debug, Args)]
pub struct DriveArgs {
    /// What to plan.
    #[command(flatten)]
    pub plan: PlanArgs,
    /// Command rate, Hz (the SCOUT 2.0 needs 50 or more).
    #[arg(long, default_value_t = 50.0)]
    pub rate: f64,
    /// The CAN interface named in the log.
    #[arg(long, default_value = "can0")]
    pub interface: String,
    /// The tracker's look-ahead distance, m.
    #[arg(long, default_value_t = 0.6)]
    pub lookahead: f64,
}

/// Arguments of `eval`.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// A folder of scenario files (`*.yaml`, searched recursively) or one scenario file.
    #[arg(required_unless_present_any = ["list_methods", "print_schema"])]
    pub suite: Option<PathBuf>,
    /// The methods to run, comma-separated (default: every method and ablation; the LLM
    /// ablation only with --llm-replay).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    pub methods: Option<Vec<String>>,
    /// Runs at once (default: one per core).
    #[arg(long, short, default_value_t = 0, value_parser = bounded(0, 256))]
    pub jobs: usize,
    /// The seed of the sensor noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The folder to write the results into (created).
    #[arg(long, short, value_name = "DIR", required_unless_present_any = ["list_methods", "print_schema"])]
    pub out: Option<PathBuf>,
    /// A folder of recorded LLM answers, for the `normnav-llm` ablation.
    #[arg(long, value_name = "DIR")]
    pub llm_replay: Option<PathBuf>,
    /// Write no pictures.
    #[arg(long)]
    pub no_pictures: bool,
    /// Record every tick of the run (costmaps, path, pose, speeds) as an MCAP file; the
    /// selection must be one run: one scenario file and one method.
    #[arg(long, value_name = "FILE.mcap")]
    pub record: Option<PathBuf>,
    /// List the methods and exit.
    #[arg(long)]
    pub list_methods: bool,
    /// Print the JSON Schema of scenario files and exit.
    #[arg(long)]
    pub print_schema: bool,
}

/// Arguments of `bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// What to measure.
    #[command(subcommand)]
    pub what: BenchWhat,
}

/// Benchmarks.
#[derive(Debug, Subcommand)]
pub enum BenchWhat {
    /// Time runtime ticks on a synthetic frame, alone and with the planning space.
    Tick(BenchTickArgs),
}

/// Arguments of `bench tick`.
#[derive(Debug, Args)]
pub struct BenchTickArgs {
    /// Grid cells per side (1 to 2048).
    #[arg(long, default_value_t = 200, value_parser = bounded(1, 2048))]
    pub cells: usize,
    /// Obstacle points per frame (up to ten million).
    #[arg(long, default_value_t = 20_000, value_parser = bounded(0, 10_000_000))]
    pub points: usize,
    /// Grounded objects per frame, half with side rules (up to 10,000).
    #[arg(long, default_value_t = 20, value_parser = bounded(0, 10_000))]
    pub objects: usize,
    /// Timed ticks (1 to 1,000,000).
    #[arg(long, default_value_t = 2_000, value_parser = bounded(1, 1_000_000))]
    pub iterations: usize,
}

/// A count between two bounds, inclusive (clap says which bound a value breaks).
fn bounded(lo: u64, hi: u64) -> clap::builder::RangedU64ValueParser<usize> {
    clap::builder::RangedU64ValueParser::<usize>::new().range(lo..=hi)
}
