//! `normc plan` and `normc drive`: a tick, a path over its costmaps, the speed profile,
//! and a simulated drive with its SCOUT 2.0 CAN log and Nav2 SpeedLimit messages.

use crate::args::{Cli, DriveArgs, PlanArgs};
use crate::io::{errln, outln};
use crate::io::{CliError, ExitStatus};
use crate::run::{report_warnings, run_tick};
use nalgebra::Point2;
use runtime::command::{Platform, SpeedLimitMsg, Twist};
use runtime::drive::{simulate, DriveConfig, DriveRun};
use runtime::frame::{Frame, GridSource, Pose};
use runtime::planner::smooth::smooth;
use runtime::planner::{InflationCost, OffMapGoal, PlanRequest, PlannedPath, Planner};
use runtime::profile::{speed_profile, Lookahead, ProfileConfig, SpeedProfile};
use runtime::scout::{control_mode_frame, motion_frame, CandumpLog};
use runtime::tracker::PurePursuit;
use runtime::Runtime;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What a plan produced.
struct Planned {
    rt: Runtime,
    frame: Frame,
    path: PlannedPath,
    smoothed: Option<Vec<[f64; 2]>>,
    profile: SpeedProfile,
}

/// `normc plan`.
pub fn plan(cli: &Cli, args: &PlanArgs) -> Result<ExitStatus, CliError> {
    let planned = make_plan(cli, args)?;
    let written = write_out(&args.out, |dir| write_plan(&planned, dir))?;
    for path in written {
        outln(path.display())?;
    }
    report(&planned);
    Ok(ExitStatus::Clean)
}

/// Writes every file of a command into `out` as a whole (see `export::fs::replace_dir`).
fn write_out(out: &Path, fill: impl FnOnce(&Path) -> Result<Vec<PathBuf>, CliError>) -> Result<Vec<PathBuf>, CliError> {
    let io = |p: &Path, e: std::io::Error| CliError::new(format!("cannot write `{}`: {e}", p.display()));
    export::fs::replace_dir(out, io, fill)
}

/// `normc drive`.
pub fn drive(cli: &Cli, args: &DriveArgs) -> Result<ExitStatus, CliError> {
    let planned = make_plan(cli, &args.plan)?;
    let params = planned.rt.params();
    let config = DriveConfig {
        platform: Platform::SCOUT_2_0.with_decel(params.decel),
        rate_hz: args.rate,
        tracker: PurePursuit::with_lookahead(args.lookahead),
        ..DriveConfig::default()
    };
    // The tracker follows the smoothed path when there is one, resampled at the grid's
    // resolution so that its profile sees every cell it crosses.
    let (polyline, profile) = match &planned.smoothed {
        Some(points) => {
            let dense = densify(points, planned.path.grid.resolution);
            let profile = profile_for(&planned, &dense, &args.plan)?;
            (dense, profile)
        }
        None => (planned.path.polyline(), planned.profile.clone()),
    };
    let start = start_pose(&planned, &polyline);
    let run = simulate(start, &polyline, &profile, &config).map_err(|e| CliError::new(e.to_string()))?;
    let written = write_out(&args.plan.out, |dir| {
        let mut written = write_plan(&planned, dir)?;
        written.extend(write_drive(&run, &args.interface, params.max_speed_mps, dir)?);
        Ok(written)
    })?;
    for path in written {
        outln(path.display())?;
    }
    report(&planned);
    let last = run.steps.last().map(|s| s.pose).unwrap_or(start);
    errln(format_args!(
        "drive: {} in {:.2} s, ends at ({:.3}, {:.3})",
        if run.arrived { "arrived" } else { "did not arrive" },
        run.steps.len() as f64 / args.rate,
        last.x,
        last.y
    ));
    Ok(if run.arrived {
        ExitStatus::Clean
    } else {
        ExitStatus::Failure
    })
}

/// Ticks the frame, plans and builds the speed profile.
fn make_plan(cli: &Cli, args: &PlanArgs) -> Result<Planned, CliError> {
    let goal = parse_point(&args.goal, "--goal")?;
    let start = args.start.as_deref().map(|s| parse_point(s, "--start")).transpose()?;
    let (mut rt, frame) = run_tick(cli, &args.program, &args.frame, args.mode, &args.set)?;
    let start = start.unwrap_or(Point2::new(frame.robot.x, frame.robot.y));
    let request = PlanRequest {
        start,
        goal,
        off_map_goal: match frame.grid {
            GridSource::Rolling { .. } => OffMapGoal::Project,
            GridSource::Fixed(_) => OffMapGoal::Refuse,
        },
    };
    let params = rt.params().clone();
    let robot = rt.program().robot.clone();
    let layers = rt.plan().ok_or_else(|| CliError::new("the tick produced no layers"))?;
    let inflation = InflationCost {
        radius_m: args.inflation,
        ..InflationCost::default()
    };
    let path = Planner::with_inflation(inflation)
        .map_err(|e| CliError::new(format!("--inflation: {e}")))?
        .plan_layers(layers, &params, &request)
        .map_err(|e| CliError::new(format!("no path: {e}")))?;
    let smoothed = match (&layers.blocked, args.smooth) {
        (Some(blocked), true) => Some(smooth(&path, &layers.spat, blocked)),
        _ => None,
    };
    let config = profile_config(&params, args);
    let profile = speed_profile(layers, &params, &robot, &path.grid, &path.polyline(), config)
        .map_err(|e| CliError::new(e.to_string()))?;
    Ok(Planned {
        rt,
        frame,
        path,
        smoothed,
        profile,
    })
}

fn profile_config(params: &runtime::program::Params, args: &PlanArgs) -> ProfileConfig {
    ProfileConfig {
        lookahead: if args.robot_cell {
            Lookahead::RobotCell
        } else {
            Lookahead::Path
        },
        ..ProfileConfig::from_params(params)
    }
}

/// Builds the profile of another polyline on the planned tick (the smoothed track).
fn profile_for(planned: &Planned, polyline: &[Point2<f64>], args: &PlanArgs) -> Result<SpeedProfile, CliError> {
    let layers = planned
        .rt
        .layers()
        .ok_or_else(|| CliError::new("the tick produced no layers"))?;
    let params = planned.rt.params();
    speed_profile(
        layers,
        params,
        &planned.rt.program().robot,
        &planned.path.grid,
        polyline,
        profile_config(params, args),
    )
    .map_err(|e| CliError::new(e.to_string()))
}

/// Returns a polyline resampled so that no two points are more than `step` apart.
fn densify(points: &[[f64; 2]], step: f64) -> Vec<Point2<f64>> {
    let points: Vec<Point2<f64>> = points.iter().map(|&[x, y]| Point2::new(x, y)).collect();
    let mut dense = Vec::new();
    for pair in points.windows(2) {
        if let [a, b] = pair {
            let n = ((b - a).norm() / step).ceil().clamp(1.0, 1e6) as usize;
            dense.extend((0..n).map(|k| a + (b - a) * (k as f64 / n as f64)));
        }
    }
    dense.extend(points.last().copied());
    dense
}

/// The robot starts at the path's first point, facing its second.
fn start_pose(planned: &Planned, polyline: &[Point2<f64>]) -> Pose {
    let robot = planned.frame.robot;
    match polyline {
        [a, b, ..] if (a.x - robot.x).hypot(a.y - robot.y) > 0.1 => Pose {
            x: a.x,
            y: a.y,
            yaw: (b.y - a.y).atan2(b.x - a.x),
        },
        _ => robot,
    }
}

/// Writes the plan's files and the summary; returns their paths.
fn write_plan(planned: &Planned, dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let e = |e: export::ExportError| CliError::new(e.to_string());
    let layers = planned
        .rt
        .layers()
        .ok_or_else(|| CliError::new("the tick produced no layers"))?;
    let params = planned.rt.params();
    let smoothed = planned.smoothed.as_deref();
    let mut written = export::plan::write_path(&planned.path, smoothed, layers, dir).map_err(e)?;
    let picture = dir.join("plan.png");
    export::plan::render_plan_png(layers, &planned.frame, params, &planned.path, smoothed, &picture).map_err(e)?;
    written.push(picture);
    written.push(export::plan::write_profile_csv(&planned.profile, dir).map_err(e)?);
    let plot = dir.join("speed_profile.png");
    export::plan::render_profile_png(&planned.profile, &plot).map_err(e)?;
    written.push(plot);
    let mut summary = export::summary(layers, &planned.frame, planned.rt.program(), params);
    summary.plan = Some(export::plan::plan_summary(&planned.path, layers, &planned.profile));
    written.push(export::summary::write_summary(&summary, dir).map_err(e)?);
    Ok(written)
}

/// Writes `scout.log`, `speed_limits.jsonl` and `trajectory.csv`; returns their paths.
fn write_drive(run: &DriveRun, interface: &str, max_speed: f64, dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let fail = |e: &dyn std::fmt::Display| CliError::new(e.to_string());
    let mut log = CandumpLog::new(Vec::new(), interface).map_err(|e| fail(&e))?;
    log.write(0.0, &control_mode_frame()).map_err(|e| fail(&e))?;
    let mut limits = String::new();
    let mut trajectory = String::from("t,x,y,yaw,v,w,planned_mps\n");
    let mut last: Option<SpeedLimitMsg> = None;
    for s in &run.steps {
        // The control-mode frame goes out first; each motion command 1 ms into its step.
        log.write(s.t + 0.001, &motion_frame(s.command)).map_err(|e| fail(&e))?;
        let msg = if s.limit_mps >= max_speed {
            SpeedLimitMsg::NO_LIMIT
        } else {
            SpeedLimitMsg::absolute(s.limit_mps).map_err(|e| fail(&e))?
        };
        if last != Some(msg) {
            let line = serde_json::json!({"t": s.t, "percentage": msg.percentage, "speed_limit": msg.speed_limit});
            let _ = writeln!(limits, "{line}");
            last = Some(msg);
        }
        let Twist { v, w } = s.command;
        let p = s.pose;
        let _ = writeln!(
            trajectory,
            "{:.3},{:.4},{:.4},{:.4},{v:.4},{w:.4},{:.4}",
            s.t, p.x, p.y, p.yaw, s.planned_mps
        );
    }
    let bytes = log.finish().map_err(|e| fail(&e))?;
    let files = [
        ("scout.log", bytes),
        ("speed_limits.jsonl", limits.into_bytes()),
        ("trajectory.csv", trajectory.into_bytes()),
    ];
    let mut written = Vec::new();
    for (name, content) in files {
        let path = dir.join(name);
        export::fs::write_atomic(&path, &content)
            .map_err(|e| CliError::new(format!("cannot write `{}`: {e}", path.display())))?;
        written.push(path);
    }
    Ok(written)
}

/// Parses `x,y` into a point; each must be a finite number.
fn parse_point(text: &str, flag: &str) -> Result<Point2<f64>, CliError> {
    let bad = || CliError::new(format!("`{flag} {text}`: expected `x,y` in metres, such as `3.5,-1`"));
    let (x, y) = text.split_once(',').ok_or_else(bad)?;
    let x: f64 = x.trim().parse().map_err(|_| bad())?;
    let y: f64 = y.trim().parse().map_err(|_| bad())?;
    if !(x.is_finite() && y.is_finite()) {
        return Err(CliError::new(format!("`{flag} {text}`: the point must be finite")));
    }
    Ok(Point2::new(x, y))
}

fn report(planned: &Planned) {
    report_warnings(&planned.rt);
    let path = &planned.path;
    errln(format_args!(
        "plan: cost {:.2}, {:.2} m, {} cells, {} expansions{}",
        path.cost,
        path.length_m,
        path.cells.len(),
        path.expansions,
        if path.goal_projected {
            "; the goal was projected onto the window's edge"
        } else {
            ""
        }
    ));
}
