//! The paper-style table (task x method x SR / SPL / FD / BFA) and the files of a suite
//! run: Markdown, CSV and JSON.
//!
//! SR and SPL are means over every run of a cell; FD and BFA are means over the runs in
//! which the robot moved (a robot that never moves has no trajectory to compare).

use crate::bench::RunResult;
use crate::methods::Method;
use serde::Serialize;
use sim::metrics::mean;
use sim::scenario::Category;
use std::fmt::Write as _;

/// One cell row of the table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// The task category (`None`: every task).
    pub task: Option<Category>,
    /// The method's name.
    pub method: String,
    /// Its title.
    pub title: String,
    /// Runs in the cell.
    pub runs: usize,
    /// Success rate, 0 to 1.
    pub sr: f64,
    /// Mean SPL, 0 to 1.
    pub spl: f64,
    /// Mean Fréchet distance, m.
    pub fd_m: Option<f64>,
    /// Mean BFA, 0 to 1.
    pub bfa: Option<f64>,
}

/// The rows: per task then method, then every task per method.
pub fn table(runs: &[RunResult], methods: &[Method]) -> Vec<Row> {
    let tasks = Category::ALL.iter().map(|c| Some(*c)).chain([None]);
    let mut rows = Vec::new();
    for task in tasks {
        for m in methods {
            let cell: Vec<&RunResult> = runs
                .iter()
                .filter(|r| r.method == m.name && task.is_none_or(|t| r.category == t))
                .collect();
            if !cell.is_empty() {
                rows.push(row(task, m, &cell));
            }
        }
    }
    rows
}

fn row(task: Option<Category>, m: &Method, cell: &[&RunResult]) -> Row {
    Row {
        task,
        method: m.name.to_string(),
        title: m.title.to_string(),
        runs: cell.len(),
        sr: mean(cell.iter().map(|r| f64::from(u8::from(r.score.success)))).unwrap_or(0.0),
        spl: mean(cell.iter().map(|r| r.score.spl)).unwrap_or(0.0),
        fd_m: mean(cell.iter().filter_map(|r| r.score.frechet_m)),
        bfa: mean(cell.iter().filter_map(|r| r.score.bfa)),
    }
}

fn task_title(task: Option<Category>) -> &'static str {
    task.map_or("All tasks", Category::title)
}

fn percent(v: f64) -> String {
    format!("{:.1}%", v * 100.0)
}

fn optional(v: Option<f64>, show: impl Fn(f64) -> String) -> String {
    v.map_or("-".to_string(), show)
}

/// The table as Markdown (also what the terminal shows).
pub fn markdown(rows: &[Row]) -> String {
    let mut text =
        String::from("| Task | Method | Runs | SR | SPL | FD (m) | BFA |\n|---|---|---:|---:|---:|---:|---:|\n");
    for r in rows {
        let _ = writeln!(
            text,
            "| {} | {} | {} | {} | {} | {} | {} |",
            task_title(r.task),
            r.title,
            r.runs,
            percent(r.sr),
            percent(r.spl),
            optional(r.fd_m, |v| format!("{v:.2}")),
            optional(r.bfa, percent),
        );
    }
    text
}

/// Quotes a CSV field when it needs it.
pub fn field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// A number of a CSV file: four decimals, empty for `None`.
pub fn number(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v:.4}"))
}

/// The table as CSV (fractions, not percentages).
pub fn summary_csv(rows: &[Row]) -> String {
    let mut text = String::from("task,method,runs,sr,spl,fd_m,bfa\n");
    for r in rows {
        let task = r.task.map_or("all", Category::as_str);
        let values = [number(Some(r.sr)), number(Some(r.spl)), number(r.fd_m), number(r.bfa)];
        let _ = writeln!(text, "{task},{},{},{}", r.method, r.runs, values.join(","));
    }
    text
}

/// One line per run.
pub fn runs_csv(runs: &[RunResult]) -> String {
    let mut text = String::from(
        "scenario,file,category,method,seed,end,success,spl,fd_m,bfa,driven_m,shortest_m,time_s,broken,picture\n",
    );
    for r in runs {
        let s = &r.score;
        let broken: Vec<&str> = s
            .evaluation
            .outcomes
            .iter()
            .filter(|o| !o.held)
            .map(|o| o.predicate.as_str())
            .collect();
        let cells = [
            field(&r.scenario),
            field(&r.file),
            r.category.as_str().to_string(),
            field(&r.method),
            r.seed.to_string(),
            field(&end_text(r)),
            s.success.to_string(),
            number(Some(s.spl)),
            number(s.frechet_m),
            number(s.bfa),
            number(Some(s.driven_m)),
            number(Some(s.shortest_m)),
            number(Some(r.time_s)),
            field(&broken.join("; ")),
            field(r.picture.as_deref().unwrap_or("")),
        ];
        let _ = writeln!(text, "{}", cells.join(","));
    }
    text
}

/// How a run ended, in a few words.
pub fn end_text(r: &RunResult) -> String {
    match &r.end {
        crate::closed_loop::End::Arrived => "arrived".to_string(),
        crate::closed_loop::End::Collided { with, .. } => format!("collided with {with}"),
        crate::closed_loop::End::TimedOut => "timed out".to_string(),
        crate::closed_loop::End::Stuck => "stuck".to_string(),
    }
}

/// Everything, as JSON.
#[derive(Debug, Serialize)]
pub struct Document<'a> {
    /// The suite seed.
    pub seed: u64,
    /// The methods, in table order.
    pub methods: &'a [Method],
    /// The table.
    pub table: &'a [Row],
    /// Every run.
    pub runs: &'a [RunResult],
}
