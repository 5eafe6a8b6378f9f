//! The runtime verbs: tick, render and bench.

use super::args::{BenchArgs, BenchWhat, Cli, FileArgs, ModeArg, RenderArgs, TickArgs};
use super::io::{read_text, CliError, ExitStatus};
use runtime::frame::{Frame, ParamOverrides};
use runtime::{Program, Runtime, RuntimeConfig};
use std::path::Path;

/// Loads a layer program, compiling it first when given a rule or instruction file.
fn load_program(cli: &Cli, path: &str, mode: Option<ModeArg>) -> Result<Program, CliError> {
    let is_program = path.ends_with(".json") || path.ends_with(".yaml") || path.ends_with(".yml");
    if !is_program {
        let args = FileArgs {
            file: path.to_string(),
            input: None,
            mode,
            llm: Default::default(),
        };
        let outcome = super::lang::compile_file(cli, &args)?;
        return match outcome.program {
            Some(p) if outcome.status == ExitStatus::Clean => Ok(p),
            _ => Err(CliError::new(format!(
                "`{path}` does not compile; see the diagnostics above"
            ))),
        };
    }
    let text = read_text(Path::new(path))?;
    Program::from_str_auto(&text).map_err(|e| CliError::new(format!("`{path}`: {e}")))
}

/// Loads a frame from JSON or YAML.
fn load_frame(path: &Path) -> Result<Frame, CliError> {
    let text = read_text(path)?;
    let parsed = if text.trim_start().starts_with('{') {
        serde_json::from_str(&text).map_err(|e| e.to_string())
    } else {
        serde_yaml::from_str(&text).map_err(|e| e.to_string())
    };
    parsed.map_err(|e| CliError::new(format!("`{}` is not a frame: {e}", path.display())))
}

/// Parses `--set NAME=VALUE` overrides of runtime parameters.
fn overrides(set: &[String]) -> Result<ParamOverrides, CliError> {
    let mut o = ParamOverrides::default();
    for item in set {
        let (name, value) = item.split_once('=').ok_or_else(|| {
            CliError::new(format!("`--set {item}` is not `NAME=VALUE`")).with_help("for example `--set alpha=2`")
        })?;
        let number: f64 = value
            .trim()
            .parse()
            .map_err(|_| CliError::new(format!("`--set {item}`: `{}` is not a number", value.trim())))?;
        *override_slot(&mut o, name.trim())? = Some(number);
    }
    Ok(o)
}

/// Returns the override a `--set` name addresses.
fn override_slot<'a>(o: &'a mut ParamOverrides, name: &str) -> Result<&'a mut Option<f64>, CliError> {
    Ok(match name {
        "alpha" => &mut o.alpha,
        "margin" => &mut o.margin_m,
        "tau" => &mut o.tau,
        "z_min" => &mut o.z_min_m,
        "h_max" => &mut o.h_max_m,
        "robot_radius" => &mut o.robot_radius_m,
        other => {
            return Err(CliError::new(format!("`{other}` cannot be overridden per run"))
                .with_help("use one of alpha, margin, tau, z_min, h_max, robot_radius"))
        }
    })
}

/// Builds a runtime and runs one tick.
fn run_tick(
    cli: &Cli,
    program: &str,
    frame_path: &Path,
    mode: Option<ModeArg>,
    set: &[String],
) -> Result<(Runtime, Frame), CliError> {
    let params = overrides(set)?;
    let program = load_program(cli, program, mode)?;
    let frame = load_frame(frame_path)?;
    let config = RuntimeConfig {
        mode: mode.map(Into::into),
        params,
        ..RuntimeConfig::default()
    };
    let mut rt = Runtime::new(program, config).map_err(|e| CliError::new(e.to_string()))?;
    rt.tick(&frame)
        .map_err(|e| CliError::new(format!("`{}`: {e}", frame_path.display())))?;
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
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::new(format!("cannot create `{}`: {e}", args.out.display())))?;
    let written = runtime::export::write_layers_with_params(layers, &frame, rt.program(), rt.params(), &args.out)
        .map_err(|e| CliError::new(e.to_string()))?;
    for path in written {
        println!("{}", path.display());
    }
    report_stats(layers);
    Ok(ExitStatus::Clean)
}

fn report_stats(layers: &runtime::Layers) {
    let s = &layers.stats;
    if s.points_non_finite > 0 || s.points_off_grid > 0 || s.objects_unknown_label > 0 {
        eprintln!(
            "note: dropped {} non-finite and {} off-grid points; ignored {} objects with labels the program does not know",
            s.points_non_finite, s.points_off_grid, s.objects_unknown_label
        );
    }
}

/// `normc render`: one tick, one layer as a PNG.
pub fn render(cli: &Cli, args: &RenderArgs) -> Result<ExitStatus, CliError> {
    let layer: runtime::export::LayerName = args
        .layer
        .parse()
        .map_err(|e: runtime::export::ParseLayerNameError| CliError::new(e.to_string()))?;
    let path = match &args.path {
        Some(p) => Some(load_path(p)?),
        None => None,
    };
    let (rt, frame) = run_tick(cli, &args.program, &args.frame, args.mode, &args.set)?;
    let layers = rt
        .layers()
        .ok_or_else(|| CliError::new("the tick produced no layers"))?;
    runtime::export::render::render_png_with_params(layer, layers, &frame, rt.params(), path.as_deref(), &args.output)
        .map_err(|e| CliError::new(e.to_string()))?;
    println!("{}", args.output.display());
    Ok(ExitStatus::Clean)
}

fn load_path(path: &Path) -> Result<Vec<[f64; 2]>, CliError> {
    let text = read_text(path)?;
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
    if a.cells == 0 || a.iterations == 0 {
        return Err(CliError::new("`--cells` and `--iterations` must be at least 1"));
    }
    // The tick (every layer and both fused maps), then with the planner's planning space.
    for plan in [false, true] {
        let stats = runtime::bench::run_bench(a.cells, a.points, a.objects, a.iterations, plan)
            .map_err(|e| CliError::new(e.to_string()))?;
        println!("{stats}");
    }
    Ok(ExitStatus::Clean)
}
