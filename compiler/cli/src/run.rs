//! The runtime verbs: tick, render and bench.

use crate::args::{BenchArgs, BenchWhat, Cli, FileArgs, RenderArgs, TickArgs};
use crate::io::{read_text, CliError, ExitStatus, Input};
use runtime::frame::{Frame, Overrider, ParamOverrides, ParamValue};
use runtime::{Program, Runtime, RuntimeConfig};
use std::path::Path;
use vocab::Mode;

/// Loads a layer program, compiling it first when given a rule or instruction file.
pub(crate) fn load_program(cli: &Cli, path: &str, mode: Option<Mode>) -> Result<Program, CliError> {
    let is_program = path.ends_with(".json") || path.ends_with(".yaml") || path.ends_with(".yml");
    if !is_program {
        let args = FileArgs {
            file: path.to_string(),
            input: None,
            mode,
            llm: Default::default(),
        };
        let outcome = crate::lang::compile_file(cli, &args)?;
        return match outcome.program {
            Some(p) if outcome.status == ExitStatus::Clean => Ok(p),
            _ => Err(CliError::new(format!(
                "`{path}` does not compile; see the diagnostics above"
            ))),
        };
    }
    let text = read_text(Path::new(path), Input::Program)?;
    Program::from_str_auto(&text).map_err(|e| CliError::new(format!("`{path}`: {e}")))
}

/// Loads a frame from JSON or YAML.
pub(crate) fn load_frame(path: &Path) -> Result<Frame, CliError> {
    let text = read_text(path, Input::Frame)?;
    Frame::from_str_auto(&text).map_err(|e| CliError::new(format!("`{}` is not a frame: {e}", path.display())))
}

/// Parses `--set NAME=VALUE` and `--mode`, checked against the parameter table as the
/// compiler checks the rule file's `param` lines.
pub(crate) fn overrides(set: &[String], mode: Option<Mode>) -> Result<ParamOverrides, CliError> {
    let mut o = ParamOverrides::default();
    for item in set {
        o.set_assignment(item, Overrider::Run).map_err(|e| {
            let runs: Vec<&str> = vocab::PARAMS.iter().filter(|p| p.run).map(|p| p.name).collect();
            CliError::new(format!("`--set {item}`: {e}"))
                .with_help(format!("a run may set {}, in SI units or with a unit", runs.join(", ")))
        })?;
    }
    if let Some(mode) = mode {
        o.set("mode", ParamValue::Mode(mode), Overrider::Run)
            .map_err(|e| CliError::new(e.to_string()))?;
    }
    Ok(o)
}

/// Builds a runtime and runs one tick.
pub(crate) fn run_tick(
    cli: &Cli,
    program: &str,
    frame_path: &Path,
    mode: Option<Mode>,
    set: &[String],
) -> Result<(Runtime, Frame), CliError> {
    let params = overrides(set, mode)?;
    let program = load_program(cli, program, mode)?;
    let frame = load_frame(frame_path)?;
    // The CLI is where people try the paper's equations; each tick warns on stderr and in
    // `summary.json` (see `report_warnings`), and a robot binary keeps the refusal.
    let config = RuntimeConfig {
        params,
        allow_paper_mode: true,
        max_cells: cli.max_cells,
        ..RuntimeConfig::default()
    };
    let mut rt = Runtime::new(program, config).map_err(|e| CliError::new(e.to_string()))?;
    rt.tick(&frame).map_err(|e| {
        let e = e.to_string();
        let error = CliError::new(format!("`{}`: {e}", frame_path.display()));
        match e.contains("than the limit of") {
            true => error.with_help("`--max-cells N` raises the limit, if the machine has the memory"),
            false => error,
        }
    })?;
    // The files and pictures include the planning space, which a tick leaves to `plan`.
    rt.plan();
    Ok((rt, frame))
}

/// `normc tick`: one tick, every layer written as map files.
pub fn tick(cli: &Cli, args: &TickArgs) -> Result<ExitStatus, CliError> {
    let (rt, frame) = run_tick(cli, &args.program, &args.frame, args.mode, &args.set)?;
    let layers = rt
        .layers()
        .ok_or_else(|| CliError::new("the tick produced no layers"))?;
    let written = export::write_layers_with_params(layers, &frame, rt.program(), rt.params(), &args.out)
        .map_err(|e| CliError::new(e.to_string()))?;
    for path in written {
        crate::io::outln(path.display())?;
    }
    report_warnings(&rt);
    Ok(ExitStatus::Clean)
}

/// Prints the tick's warnings on stderr, the same sentences `summary.json` lists.
pub(crate) fn report_warnings(rt: &Runtime) {
    let Some(layers) = rt.layers() else { return };
    for w in runtime::output::tick_warnings(layers, rt.params().mode) {
        crate::io::errln(format_args!("warning: {}", vocab::text::visible(&w)));
    }
}

/// `normc render`: one tick, one layer as a PNG.
pub fn render(cli: &Cli, args: &RenderArgs) -> Result<ExitStatus, CliError> {
    let layer = args.layer;
    let frame_file = args.frame.to_string_lossy();
    let mut files = vec![args.program.as_str(), frame_file.as_ref()];
    let path_file = args.path.as_ref().map(|p| p.to_string_lossy());
    files.extend(path_file.as_deref());
    crate::io::refuse_input_as_output(&args.output, &crate::lang::inputs(cli, &files))?;
    let path = match &args.path {
        Some(p) => Some(load_path(p)?),
        None => None,
    };
    let (rt, frame) = run_tick(cli, &args.program, &args.frame, args.mode, &args.set)?;
    let layers = rt
        .layers()
        .ok_or_else(|| CliError::new("the tick produced no layers"))?;
    export::render::render_png_with_params(layer, layers, &frame, rt.params(), path.as_deref(), &args.output)
        .map_err(|e| CliError::new(e.to_string()))?;
    crate::io::outln(args.output.display())?;
    report_warnings(&rt);
    Ok(ExitStatus::Clean)
}

fn load_path(path: &Path) -> Result<Vec<[f64; 2]>, CliError> {
    let text = crate::io::read_structured(path, Input::Path)?;
    let parsed: Result<Vec<[f64; 2]>, String> = if text.trim_start().starts_with('[') {
        serde_json::from_str(&text).map_err(|e| e.to_string())
    } else {
        serde_yaml::from_str(&text).map_err(|e| e.to_string())
    };
    parsed.map_err(|e| CliError::new(format!("`{}` is not a list of [x, y] points: {e}", path.display())))
}

/// `normc bench tick`.
pub fn bench(args: &BenchArgs) -> Result<ExitStatus, CliError> {
    let BenchWhat::Tick(a) = &args.what;
    // The tick (every layer and both fused maps), then with the planner's planning space.
    for plan in [false, true] {
        let stats = testkit::run_bench(a.cells, a.points, a.objects, a.iterations, plan)
            .map_err(|e| CliError::new(e.to_string()))?;
        crate::io::outln(stats)?;
    }
    Ok(ExitStatus::Clean)
}
