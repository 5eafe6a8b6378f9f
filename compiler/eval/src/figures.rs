//! The figures of a suite run, in `figures/` beside the table, each a PNG with a CSV of
//! exactly the numbers it plots:
//!
//! - the alpha sweep (`alpha_sweep.png`, `alpha_sweep.csv`): BFA and SR per task
//!   category and over every task against the side gradient's exponent alpha in
//!   [`ALPHAS`], from the table's rows of the methods [`ALPHA_NAMES`] (`normnav` is
//!   alpha 3); written when at least two of those methods ran;
//! - speed over distance (`speed/<scenario>.png`, `.csv`): for every scenario whose
//!   compiled program has a speed rule, the commanded speed and the speed profile's limit
//!   every 0.25 m of the `normnav` run (or, without one, of the first method whose
//!   program kept the rule), with the human reference's speed;
//! - the speed experiment (`speed-experiment/<family>.png`, `.csv`): scenarios of that
//!   kind that share one scene (the same world, start and goal) and differ in their
//!   instructions, such as slow / normal / fast, their runs in one plot.

use crate::bench::{RunResult, SuiteScenario};
use crate::chart::{self, Axis, Chart, Series, Stroke, PAPER};
use crate::methods::{ALPHAS, ALPHA_NAMES, NORMNAV};
use crate::report::{field, number, Row};
use export::colormap::Rgb;
use export::draw::Canvas;
use export::render::{write_png, Image};
use sim::scenario::{Category, Scenario};
use std::fmt::Write as _;
use std::path::Path;

/// One point of the sweep: a cell of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The exponent.
    pub alpha: f64,
    /// The method run with it.
    pub method: String,
    /// Runs in the cell.
    pub runs: usize,
    /// Success rate, 0 to 1.
    pub sr: f64,
    /// Mean BFA, 0 to 1 (`None`: the robot never moved).
    pub bfa: Option<f64>,
}

/// The sweep of one task category (`None`: every task).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSeries {
    /// The task.
    pub task: Option<Category>,
    /// One point per alpha run, in increasing alpha.
    pub points: Vec<SweepPoint>,
}

/// The alpha sweep: one series per task category run, then every task.
#[derive(Debug, Clone, PartialEq)]
pub struct AlphaSweep {
    /// The series.
    pub series: Vec<SweepSeries>,
}

/// The sweep from the table's rows; `None` when fewer than two of its methods ran.
pub fn alpha_sweep(rows: &[Row]) -> Option<AlphaSweep> {
    let ran: Vec<(f64, &str)> = ALPHAS
        .into_iter()
        .zip(ALPHA_NAMES)
        .filter(|(_, name)| rows.iter().any(|r| r.method == *name))
        .collect();
    if ran.len() < 2 {
        return None;
    }
    let tasks = Category::ALL.iter().map(|c| Some(*c)).chain([None]);
    let series = tasks
        .map(|task| SweepSeries {
            task,
            points: ran
                .iter()
                .filter_map(|(alpha, name)| {
                    let row = rows.iter().find(|r| r.task == task && r.method == *name)?;
                    Some(SweepPoint {
                        alpha: *alpha,
                        method: row.method.clone(),
                        runs: row.runs,
                        sr: row.sr,
                        bfa: row.bfa,
                    })
                })
                .collect(),
        })
        .filter(|s| !s.points.is_empty())
        .collect();
    Some(AlphaSweep { series })
}

fn task_name(task: Option<Category>) -> &'static str {
    task.map_or("all", Category::as_str)
}

fn task_title(task: Option<Category>) -> &'static str {
    task.map_or("All tasks", Category::title)
}

/// The sweep's numbers: `task,alpha,method,runs,sr,bfa` (fractions, as `summary.csv`).
pub fn sweep_csv(sweep: &AlphaSweep) -> String {
    let mut text = String::from("task,alpha,method,runs,sr,bfa\n");
    for s in &sweep.series {
        for p in &s.points {
            let _ = writeln!(
                text,
                "{},{},{},{},{},{}",
                task_name(s.task),
                p.alpha,
                field(&p.method),
                p.runs,
                number(Some(p.sr)),
                number(p.bfa)
            );
        }
    }
    text
}

/// Okabe-Ito colours (told apart with every common colour-vision deficiency).
const PALETTE: [Rgb; 6] = [
    [0, 114, 178],
    [230, 159, 0],
    [0, 158, 115],
    [213, 94, 0],
    [204, 121, 167],
    [86, 180, 233],
];
/// The "every task" line.
const ALL_TASKS: Rgb = [20, 20, 20];
/// The human reference.
const HUMAN: Rgb = [150, 150, 150];

fn task_colour(task: Option<Category>) -> Rgb {
    match task {
        None => ALL_TASKS,
        Some(c) => {
            let k = Category::ALL.iter().position(|x| *x == c).unwrap_or(0);
            PALETTE[k % PALETTE.len()]
        }
    }
}

fn alpha_axis() -> Axis {
    Axis {
        lo: 0.0,
        hi: 5.5,
        ticks: ALPHAS.iter().map(|a| (*a, format!("{a}"))).collect(),
        label: "alpha (side gradient exponent)".to_string(),
    }
}

fn percent_axis(label: &str) -> Axis {
    Axis {
        lo: 0.0,
        hi: 100.0,
        ticks: (0..=5).map(|k| (k as f64 * 20.0, format!("{}%", k * 20))).collect(),
        label: label.to_string(),
    }
}

/// The two charts of the sweep: BFA, then SR, in percent against alpha.
pub fn sweep_charts(sweep: &AlphaSweep) -> [Chart; 2] {
    let chart = |title: &str, y: &str, value: &dyn Fn(&SweepPoint) -> f64| Chart {
        title: title.to_string(),
        x: alpha_axis(),
        y: percent_axis(y),
        series: sweep
            .series
            .iter()
            .map(|s| Series {
                label: task_title(s.task).to_string(),
                colour: task_colour(s.task),
                points: s.points.iter().map(|p| [p.alpha, value(p)]).collect(),
                stroke: Stroke::Solid,
                width: if s.task.is_none() { 4 } else { 2 },
                markers: true,
            })
            .collect(),
    };
    [
        chart("BFA against alpha", "BFA", &|p| p.bfa.map_or(f64::NAN, |b| b * 100.0)),
        chart("SR against alpha", "SR", &|p| p.sr * 100.0),
    ]
}

/// The size of one chart of a figure, pixels.
const CHART_W: i64 = 620;
const CHART_H: i64 = 460;

/// The sweep's picture: the two charts side by side and their legend.
pub fn render_sweep(sweep: &AlphaSweep) -> Image {
    let charts = sweep_charts(sweep);
    let entries: Vec<&Series> = charts[0].series.iter().collect();
    let legend_w = chart::legend_width(&entries) + 30;
    let w = 2 * CHART_W + legend_w;
    let mut canvas = Canvas::new(w as u32, CHART_H as u32, PAPER);
    for (k, c) in charts.iter().enumerate() {
        c.draw(&mut canvas, k as i64 * CHART_W, 0, CHART_W, CHART_H);
    }
    chart::legend(&mut canvas, 2 * CHART_W + 10, chart::MARGIN_TOP, &entries);
    image(canvas)
}

fn image(canvas: Canvas) -> Image {
    Image {
        width: canvas.width,
        height: canvas.height,
        rgb: canvas.rgb,
    }
}

/// One run in a speed plot.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedLine {
    /// The scenario.
    pub scenario: String,
    /// The method.
    pub method: String,
    /// Its program's speed rules.
    pub rules: Vec<String>,
    /// `[s_m, commanded_mps, limit_mps]` every 0.25 m (`RunResult::speed`).
    pub points: Vec<[f64; 3]>,
    /// The human reference's speed over its own length, `[s_m, speed_mps]`.
    pub human: Vec<[f64; 2]>,
}

/// A speed-over-distance plot: one scenario, or a family sharing a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedPlot {
    /// Its file name (without extension).
    pub name: String,
    /// The runs, in the order drawn.
    pub lines: Vec<SpeedLine>,
}

/// The run of a scenario its speed plot shows: `normnav`'s when it has a speed rule,
/// else, without a `normnav` run, the first run whose program kept a speed rule.
fn plotted_run<'r>(runs: &'r [RunResult], id: &str) -> Option<&'r RunResult> {
    let mut of_scenario = runs.iter().filter(|r| r.scenario == id);
    match of_scenario.clone().find(|r| r.method == NORMNAV) {
        Some(r) => (!r.speed_rules.is_empty()).then_some(r),
        None => of_scenario.find(|r| !r.speed_rules.is_empty()),
    }
}

/// The human reference path's speed over its length.
pub fn human_speed(s: &Scenario) -> Vec<[f64; 2]> {
    let mut d = 0.0;
    let mut out = Vec::with_capacity(s.human_path.len());
    for (k, w) in s.human_path.iter().enumerate() {
        if k > 0 {
            let p = s.human_path[k - 1];
            d += (w[0] - p[0]).hypot(w[1] - p[1]);
        }
        out.push([d, w[2]]);
    }
    out
}

/// The speed plots: one per scenario with a speed rule, in suite order.
pub fn speed_plots(suite: &[SuiteScenario], runs: &[RunResult]) -> Vec<SpeedPlot> {
    suite
        .iter()
        .filter_map(|item| {
            let s = &item.scenario;
            let run = plotted_run(runs, &s.id)?;
            Some(SpeedPlot {
                name: s.id.clone(),
                lines: vec![SpeedLine {
                    scenario: s.id.clone(),
                    method: run.method.clone(),
                    rules: run.speed_rules.clone(),
                    points: run.speed.clone(),
                    human: human_speed(s),
                }],
            })
        })
        .collect()
}

/// The slowest speed class a run's rules name (0 slow, 1 normal, 2 fast; 3 for none).
fn speed_rank(line: &SpeedLine) -> usize {
    let class = |rule: &String| {
        let word = rule.rsplit(": ").next().unwrap_or("");
        vocab::Speed::from_word(word).map(|s| s.class().position)
    };
    let lowest = line.rules.iter().filter_map(class).fold(f64::INFINITY, f64::min);
    if lowest.is_finite() {
        (lowest * 2.0).round() as usize
    } else {
        3
    }
}

/// The speed experiments: the plotted scenarios that share their world, start and goal
/// with another (at least two, whose instructions differ), slowest rule first. Each is
/// named by its scenarios' common id prefix (or their ids joined by `+`).
pub fn speed_experiments(suite: &[SuiteScenario], plots: &[SpeedPlot]) -> Vec<SpeedPlot> {
    let scenario = |id: &str| suite.iter().map(|i| &i.scenario).find(|s| s.id == id);
    let mut families: Vec<Vec<&SpeedLine>> = Vec::new();
    for line in plots.iter().flat_map(|p| &p.lines) {
        let Some(s) = scenario(&line.scenario) else { continue };
        let same =
            |other: &&SpeedLine| scenario(&other.scenario).is_some_and(|o| o.world == s.world && o.robot == s.robot);
        match families.iter_mut().find(|f| f.first().is_some_and(same)) {
            Some(family) => family.push(line),
            None => families.push(vec![line]),
        }
    }
    families
        .into_iter()
        .filter(|f| f.len() >= 2)
        .filter(|f| {
            let first = scenario(&f[0].scenario).map(|s| &s.instructions);
            f.iter()
                .any(|l| scenario(&l.scenario).map(|s| &s.instructions) != first)
        })
        .map(|family| {
            let mut lines: Vec<SpeedLine> = family.into_iter().cloned().collect();
            lines.sort_by_key(speed_rank);
            SpeedPlot {
                name: family_name(&lines),
                lines,
            }
        })
        .collect()
}

fn family_name(lines: &[SpeedLine]) -> String {
    let ids: Vec<&str> = lines.iter().map(|l| l.scenario.as_str()).collect();
    let first = ids[0];
    let common = ids.iter().fold(first.len(), |n, id| {
        first
            .bytes()
            .zip(id.bytes())
            .take(n)
            .take_while(|(a, b)| a == b)
            .count()
    });
    let prefix = first[..common].trim_end_matches(['-', '_']);
    if prefix.is_empty() {
        ids.join("+")
    } else {
        prefix.to_string()
    }
}

/// A plot's numbers: `scenario,method,rules,s_m,commanded_mps,limit_mps`, then the human
/// reference of each scenario as method `human` (its speed as `commanded_mps`, no limit).
pub fn speed_csv(plot: &SpeedPlot) -> String {
    let mut text = String::from("scenario,method,rules,s_m,commanded_mps,limit_mps\n");
    for l in &plot.lines {
        let rules = field(&l.rules.join("; "));
        for p in &l.points {
            let _ = writeln!(
                text,
                "{},{},{rules},{:.4},{:.4},{:.4}",
                field(&l.scenario),
                field(&l.method),
                p[0],
                p[1],
                p[2]
            );
        }
    }
    for l in &plot.lines {
        for p in &l.human {
            let _ = writeln!(text, "{},human,,{:.4},{:.4},", field(&l.scenario), p[0], p[1]);
        }
    }
    text
}

/// The chart of a speed plot. One run: its commanded speed (solid), the profile's limit
/// (dashed) and the human reference (grey). Several: each run's commanded speed and
/// limit in its colour.
pub fn speed_chart(plot: &SpeedPlot) -> Chart {
    let one = plot.lines.len() == 1;
    let mut series = Vec::new();
    let mut s_max: f64 = 1.0;
    let mut v_max: f64 = 1.0;
    for (k, l) in plot.lines.iter().enumerate() {
        let rules = l.rules.join("; ");
        let colour = PALETTE[k % PALETTE.len()];
        let (limit_colour, speed_label) = match one {
            true => (PALETTE[1], format!("{} commanded", l.method)),
            false => (colour, format!("{rules}: commanded")),
        };
        for p in &l.points {
            s_max = s_max.max(p[0]);
            v_max = v_max.max(p[1]).max(p[2]);
        }
        if one {
            for p in &l.human {
                s_max = s_max.max(p[0]);
                v_max = v_max.max(p[1]);
            }
            series.push(Series {
                label: "human reference".into(),
                colour: HUMAN,
                points: l.human.clone(),
                stroke: Stroke::Solid,
                width: 2,
                markers: false,
            });
        }
        series.push(Series {
            label: if one {
                format!("{} limit", l.method)
            } else {
                format!("{rules}: limit")
            },
            colour: limit_colour,
            points: l.points.iter().map(|p| [p[0], p[2]]).collect(),
            stroke: Stroke::Dashed,
            width: 2,
            markers: false,
        });
        series.push(Series {
            label: speed_label,
            colour,
            points: l.points.iter().map(|p| [p[0], p[1]]).collect(),
            stroke: Stroke::Solid,
            width: 3,
            markers: false,
        });
    }
    let title = match plot.lines.as_slice() {
        [l] => format!("{} / {} ({})", l.scenario, l.method, l.rules.join("; ")),
        lines => format!(
            "{}: {}",
            plot.name,
            lines.iter().map(|l| l.scenario.as_str()).collect::<Vec<_>>().join(", ")
        ),
    };
    Chart {
        title,
        x: Axis::nice_from_zero(s_max, 8, "distance driven (m)"),
        y: Axis::nice_from_zero(v_max, 6, "speed (m/s)"),
        series,
    }
}

/// A speed plot's picture: the chart and its legend.
pub fn render_speed(plot: &SpeedPlot) -> Image {
    let chart = speed_chart(plot);
    let entries: Vec<&Series> = chart.series.iter().collect();
    let legend_w = chart::legend_width(&entries) + 30;
    let title_w = i64::from(export::font::text_width(&chart.title)) * i64::from(chart::TEXT_SCALE) + 40;
    let chart_w = (2 * CHART_W).max(title_w);
    let mut canvas = Canvas::new((chart_w + legend_w) as u32, CHART_H as u32, PAPER);
    chart.draw(&mut canvas, 0, 0, chart_w, CHART_H);
    chart::legend(&mut canvas, chart_w + 10, chart::MARGIN_TOP, &entries);
    image(canvas)
}

/// Writes every figure into `dir` and returns their paths relative to it.
pub fn write(dir: &Path, suite: &[SuiteScenario], runs: &[RunResult], rows: &[Row]) -> Result<Vec<String>, String> {
    let mut written = Vec::new();
    let mut emit = |rel: String, png: Image, csv: String| -> Result<(), String> {
        let path = dir.join(&rel);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("cannot create `{}`: {e}", parent.display()))?;
        }
        write_png(&png, &path).map_err(|e| e.to_string())?;
        let csv_path = path.with_extension("csv");
        export::fs::write_atomic(&csv_path, csv.as_bytes())
            .map_err(|e| format!("cannot write `{}`: {e}", csv_path.display()))?;
        written.push(rel.replace(".png", ".csv"));
        written.push(rel);
        Ok(())
    };
    if let Some(sweep) = alpha_sweep(rows) {
        emit("alpha_sweep.png".into(), render_sweep(&sweep), sweep_csv(&sweep))?;
    }
    let plots = speed_plots(suite, runs);
    for plot in &plots {
        emit(format!("speed/{}.png", plot.name), render_speed(plot), speed_csv(plot))?;
    }
    for family in speed_experiments(suite, &plots) {
        let rel = format!("speed-experiment/{}.png", family.name);
        emit(rel, render_speed(&family), speed_csv(&family))?;
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::End;
    use crate::methods;
    use crate::score::Score;
    use sim::predicates::Evaluation;

    fn rows() -> Vec<Row> {
        let ms = methods::select(Some(&ALPHA_NAMES.map(String::from))).unwrap();
        let mut rows = Vec::new();
        // Distinct numbers per task and alpha, so every marker has its own pixel.
        for (t, task) in [Some(Category::RegionFollowing), Some(Category::Combined), None]
            .into_iter()
            .enumerate()
        {
            for (k, m) in ms.iter().enumerate() {
                rows.push(Row {
                    task,
                    method: m.name.to_string(),
                    title: m.title.to_string(),
                    runs: 10,
                    sr: 0.1 * k as f64 + 0.03 * t as f64,
                    spl: 0.0,
                    fd_m: Some(1.0),
                    bfa: if t == 1 && k == 2 {
                        None
                    } else {
                        Some(0.5 + 0.08 * k as f64 + 0.02 * t as f64)
                    },
                });
            }
        }
        rows
    }

    #[test]
    fn the_sweep_holds_the_tables_numbers_per_task_and_alpha() {
        let rows = rows();
        let sweep = alpha_sweep(&rows).unwrap();
        let tasks: Vec<Option<Category>> = sweep.series.iter().map(|s| s.task).collect();
        assert_eq!(tasks, [Some(Category::RegionFollowing), Some(Category::Combined), None]);
        for s in &sweep.series {
            let alphas: Vec<f64> = s.points.iter().map(|p| p.alpha).collect();
            assert_eq!(alphas, ALPHAS);
            for p in &s.points {
                let row = rows.iter().find(|r| r.task == s.task && r.method == p.method).unwrap();
                assert_eq!((p.sr, p.bfa, p.runs), (row.sr, row.bfa, row.runs));
            }
        }
        // alpha 3 is the `normnav` method itself.
        assert_eq!(sweep.series[0].points[3].method, NORMNAV);
        let csv = sweep_csv(&sweep);
        assert!(csv.starts_with("task,alpha,method,runs,sr,bfa\n"));
        assert!(csv.contains("\nregion_following,3,normnav,10,0.3000,0.7400\n"), "{csv}");
        assert!(csv.contains("\ncombined,2,normnav-alpha-2,10,0.2300,\n"), "{csv}");
        assert!(csv.contains("\nall,0.5,normnav-alpha-0.5,10,0.0600,0.5400\n"), "{csv}");
    }

    #[test]
    fn no_sweep_without_two_of_its_methods() {
        let only: Vec<Row> = rows().into_iter().filter(|r| r.method == NORMNAV).collect();
        assert!(alpha_sweep(&only).is_none());
        let two: Vec<Row> = rows()
            .into_iter()
            .filter(|r| r.method == NORMNAV || r.method == "normnav-alpha-5")
            .collect();
        let sweep = alpha_sweep(&two).unwrap();
        assert!(sweep
            .series
            .iter()
            .all(|s| s.points.len() == 2 && s.points[1].alpha == 5.0));
    }

    #[test]
    fn the_sweep_figure_plots_the_tables_numbers_where_the_axes_put_them() {
        let rows = rows();
        let sweep = alpha_sweep(&rows).unwrap();
        let [bfa, sr] = sweep_charts(&sweep);
        assert_eq!((bfa.y.lo, bfa.y.hi, bfa.x.lo, bfa.x.hi), (0.0, 100.0, 0.0, 5.5));
        for (chart, k) in [(&bfa, 0), (&sr, 1)] {
            for (series, s) in chart.series.iter().zip(&sweep.series) {
                for (point, p) in series.points.iter().zip(&s.points) {
                    let want = match k {
                        0 => p.bfa.map_or(f64::NAN, |b| b * 100.0),
                        _ => p.sr * 100.0,
                    };
                    assert_eq!(point[0], p.alpha);
                    assert!(point[1] == want || (point[1].is_nan() && want.is_nan()));
                }
            }
        }
        // The rendered picture has each series' marker at the pixel its value maps to.
        let image = render_sweep(&sweep);
        for (k, chart) in [&bfa, &sr].into_iter().enumerate() {
            let area = Chart::area(k as i64 * CHART_W, 0, CHART_W, CHART_H);
            for series in &chart.series {
                for p in series.points.iter().filter(|p| p[1].is_finite()) {
                    let (x, y) = chart.pixel(&area, *p);
                    let i = (y.round() as usize * image.width as usize + x.round() as usize) * 3;
                    assert_eq!(image.rgb[i..i + 3], series.colour, "{} at {p:?}", series.label);
                }
            }
        }
    }

    fn scenario(id: &str, instruction: &str) -> SuiteScenario {
        let text = format!(
            "format: normnav-scenario
version: 1
id: {id}
category: region_following
world:
  extent: [-1, -3, 9, 3]
  regions:
    - {{class: carpet, polygon: [[3, -2], [6, -2], [6, 2], [3, 2]]}}
robot:
  start: {{x: 0, y: 0}}
  goal: [8, 0]
instructions:
  offline: [{instruction}]
human_path: [[0, 0, 0], [3, 0, 0.8], [6, 0, 0.3], [8, 0, 0]]
"
        );
        crate::suite::load(&[(format!("{id}.yaml"), text)]).unwrap().remove(0)
    }

    fn run(id: &str, method: &str, rules: &[&str], top: f64) -> RunResult {
        RunResult {
            scenario: id.to_string(),
            file: format!("{id}.yaml"),
            category: Category::RegionFollowing,
            method: method.to_string(),
            seed: 1,
            end: End::Arrived,
            time_s: 10.0,
            ticks: 100,
            score: Score {
                success: true,
                spl: 1.0,
                frechet_m: Some(0.1),
                bfa: Some(1.0),
                driven_m: 8.0,
                shortest_m: 8.0,
                evaluation: Evaluation {
                    outcomes: Vec::new(),
                    length_m: 8.0,
                    compliant_m: 8.0,
                    all_held: true,
                },
            },
            programs: Vec::new(),
            diagnostics: Vec::new(),
            picture: None,
            speed: (0..=32)
                .map(|k| [k as f64 * 0.25, top * (k as f64 / 32.0), 1.5])
                .collect(),
            speed_rules: rules.iter().map(|r| r.to_string()).collect(),
        }
    }

    #[test]
    fn a_speed_plot_is_drawn_for_scenarios_whose_program_has_a_speed_rule() {
        let suite = [
            scenario("hall-slow", "Move slowly on the carpet."),
            scenario("hall-side", "Keep right on the carpet."),
            scenario("hall-fast", "Move fast on the carpet."),
        ];
        let runs = [
            run("hall-slow", "geometric", &[], 1.5),
            run("hall-slow", NORMNAV, &["carpet: slow"], 0.4),
            run("hall-side", NORMNAV, &[], 1.5),
            // No `normnav` run: the first method that kept the rule.
            run("hall-fast", "geometric", &[], 1.5),
            run("hall-fast", "behav", &["carpet: fast"], 1.5),
        ];
        let plots = speed_plots(&suite, &runs);
        let names: Vec<&str> = plots.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["hall-slow", "hall-fast"]);
        assert_eq!(plots[0].lines[0].method, NORMNAV);
        assert_eq!(plots[0].lines[0].points, runs[1].speed, "the series of results.json");
        assert_eq!(plots[1].lines[0].method, "behav");
        // The human reference: its length along the waypoints and its speeds.
        assert_eq!(
            plots[0].lines[0].human,
            [[0.0, 0.0], [3.0, 0.8], [6.0, 0.3], [8.0, 0.0]]
        );
        let chart = speed_chart(&plots[0]);
        assert!(chart.x.hi >= 8.0 && chart.x.hi < 10.0, "{:?}", chart.x);
        assert_eq!(chart.y.hi, 1.5);
        let commanded = chart.series.iter().find(|s| s.label == "normnav commanded").unwrap();
        assert_eq!(
            commanded.points,
            runs[1].speed.iter().map(|p| [p[0], p[1]]).collect::<Vec<_>>()
        );
        let csv = speed_csv(&plots[0]);
        assert!(csv.starts_with("scenario,method,rules,s_m,commanded_mps,limit_mps\n"));
        assert!(
            csv.contains("\nhall-slow,normnav,carpet: slow,8.0000,0.4000,1.5000\n"),
            "{csv}"
        );
        assert!(csv.contains("\nhall-slow,human,,3.0000,0.8000,\n"), "{csv}");
    }

    #[test]
    fn scenarios_sharing_a_scene_make_one_speed_experiment_slowest_first() {
        let suite = [
            scenario("hall-fast", "Move fast on the carpet."),
            scenario("hall-normal", "Move at normal speed on the carpet."),
            scenario("hall-slow", "Move slowly on the carpet."),
        ];
        let mut other = scenario("yard-slow", "Move slowly on the carpet.");
        other.scenario.robot.goal = [7.0, 0.0];
        let mut suite = suite.to_vec();
        suite.push(other);
        let runs = [
            run("hall-fast", NORMNAV, &["carpet: fast"], 1.5),
            run("hall-normal", NORMNAV, &["carpet: normal"], 0.8),
            run("hall-slow", NORMNAV, &["carpet: slow"], 0.3),
            run("yard-slow", NORMNAV, &["carpet: slow"], 0.3),
        ];
        let plots = speed_plots(&suite, &runs);
        assert_eq!(plots.len(), 4);
        let families = speed_experiments(&suite, &plots);
        assert_eq!(families.len(), 1, "the yard has another goal");
        let f = &families[0];
        assert_eq!(f.name, "hall");
        let order: Vec<&str> = f.lines.iter().map(|l| l.scenario.as_str()).collect();
        assert_eq!(order, ["hall-slow", "hall-normal", "hall-fast"]);
        let chart = speed_chart(f);
        let labels: Vec<&str> = chart.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "carpet: slow: limit",
                "carpet: slow: commanded",
                "carpet: normal: limit",
                "carpet: normal: commanded",
                "carpet: fast: limit",
                "carpet: fast: commanded"
            ]
        );
        assert_eq!(family_name(&f.lines[..1]), "hall-slow");
        let mut unrelated = f.lines.clone();
        unrelated[1].scenario = "atrium".into();
        assert_eq!(family_name(&unrelated), "hall-slow+atrium+hall-fast");
    }

    #[test]
    fn figures_are_written_with_their_csv() {
        let dir = std::env::temp_dir().join(format!("normnav-figures-{}", std::process::id()));
        let suite = [scenario("hall-slow", "Move slowly on the carpet.")];
        let runs = [run("hall-slow", NORMNAV, &["carpet: slow"], 0.3)];
        let written = write(&dir, &suite, &runs, &rows()).unwrap();
        assert_eq!(
            written,
            [
                "alpha_sweep.csv",
                "alpha_sweep.png",
                "speed/hall-slow.csv",
                "speed/hall-slow.png"
            ]
        );
        for f in &written {
            assert!(dir.join(f).is_file(), "{f}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
