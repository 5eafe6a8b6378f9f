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
    /// Run one runtime tick on a frame and write every layer as map files.
    Tick(TickArgs),
    /// Run one tick and render a layer as a PNG picture.
    Render(RenderArgs),
    /// Measure the runtime.
    Bench(BenchArgs),
}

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
