//! `normc eval`: a benchmark suite through the whole pipeline, the paper-style table and
//! the result files.

use crate::args::EvalArgs;
use crate::io::{errln, outln, read_text, CliError, ExitStatus, Input};
use eval::bench::{run_suite, RunResult, Settings};
use eval::methods::{self, Method, Parser};
use eval::report::{self, Document};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `normc eval`.
pub fn eval(args: &EvalArgs) -> Result<ExitStatus, CliError> {
    if args.print_schema {
        crate::io::out(&sim::schema::scenario_schema())?;
        return Ok(ExitStatus::Clean);
    }
    let methods = choose_methods(args)?;
    if args.list_methods {
        for m in &methods::all() {
            outln(format_args!("{:<20} {}", m.name, m.summary))?;
        }
        return Ok(ExitStatus::Clean);
    }
    let (Some(suite_path), Some(out)) = (&args.suite, &args.out) else {
        return Err(CliError::new("give a SUITE and `--out DIR`"));
    };
    let suite = match load_suite(suite_path)? {
        Ok(suite) => suite,
        Err(errors) => {
            for e in &errors {
                errln(format_args!("error: {e}"));
            }
            return Ok(ExitStatus::Failure);
        }
    };
    if let Some(record) = &args.record {
        eval::bench::check_one_run(suite.len(), methods.len(), record).map_err(|e| {
            CliError::new(e).with_help(format!(
                "for example `normc eval SCENARIO.yaml --methods normnav --record {} --out DIR`",
                record.display()
            ))
        })?;
    }
    std::fs::create_dir_all(out).map_err(|e| CliError::new(format!("cannot create `{}`: {e}", out.display())))?;
    let settings = Settings {
        seed: args.seed,
        jobs: args.jobs,
        rig: Default::default(),
        llm_replay: args.llm_replay.clone(),
        pictures: (!args.no_pictures).then(|| out.join("pictures")),
        record: args.record.clone(),
    };
    let progress = Progress::new(suite.len() * methods.len());
    let runs = run_suite(&suite, &methods, &settings, &|r| progress.done(r)).map_err(CliError::new)?;
    progress.finish();
    let rows = report::table(&runs, &methods);
    let table = report::markdown(&rows);
    write_results(out, args.seed, &methods, &rows, &runs, &table)?;
    eval::figures::write(&out.join("figures"), &suite, &runs, &rows).map_err(CliError::new)?;
    outln(table.trim_end())?;
    Ok(ExitStatus::Clean)
}

/// The methods asked for; by default every one, the LLM ablation only with recorded answers.
fn choose_methods(args: &EvalArgs) -> Result<Vec<Method>, CliError> {
    let mut chosen = methods::select(args.methods.as_deref()).map_err(CliError::new)?;
    if args.methods.is_none() && args.llm_replay.is_none() {
        chosen.retain(|m| m.parser != Parser::LlmReplay);
    }
    if args.llm_replay.is_none() && chosen.iter().any(|m| m.parser == Parser::LlmReplay) {
        return Err(CliError::new(
            "the `normnav-llm` method needs `--llm-replay DIR` (the recorded answers)",
        ));
    }
    Ok(chosen)
}

type Loaded = Result<Vec<eval::bench::SuiteScenario>, Vec<sim::ScenarioError>>;

/// Reads every scenario file of the suite (each within the data input limit).
fn load_suite(path: &Path) -> Result<Loaded, CliError> {
    let files = eval::suite::scenario_files(path).map_err(CliError::new)?;
    let base = if path.is_dir() {
        path
    } else {
        path.parent().unwrap_or(path)
    };
    let mut texts = Vec::with_capacity(files.len());
    for file in &files {
        let name = file.strip_prefix(base).unwrap_or(file).display().to_string();
        texts.push((name, read_text(file, Input::Data)?));
    }
    Ok(eval::suite::load(&texts))
}

fn write_results(
    out: &Path,
    seed: u64,
    methods: &[Method],
    rows: &[report::Row],
    runs: &[RunResult],
    table: &str,
) -> Result<(), CliError> {
    let document = Document {
        seed,
        methods,
        table: rows,
        runs,
    };
    let json = serde_json::to_string_pretty(&document).map_err(|e| CliError::new(e.to_string()))?;
    let files = [
        ("table.md", table.to_string()),
        ("summary.csv", report::summary_csv(rows)),
        ("runs.csv", report::runs_csv(runs)),
        ("results.json", json + "\n"),
    ];
    for (name, text) in files {
        let path = out.join(name);
        export::fs::write_atomic(&path, text.as_bytes())
            .map_err(|e| CliError::new(format!("cannot write `{}`: {e}", path.display())))?;
    }
    Ok(())
}

/// A progress bar on a terminal, one plain line per run otherwise (both on standard error).
struct Progress {
    bar: Option<ProgressBar>,
    total: usize,
    finished: AtomicUsize,
}

impl Progress {
    fn new(total: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total as u64);
            let style = ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar
        });
        Self {
            bar,
            total,
            finished: AtomicUsize::new(0),
        }
    }

    fn done(&self, r: &RunResult) {
        let k = self.finished.fetch_add(1, Ordering::Relaxed) + 1;
        let verdict = if r.score.success { "success" } else { "failure" };
        let line = format!("{} / {}: {verdict} ({})", r.scenario, r.method, report::end_text(r));
        match &self.bar {
            Some(bar) => {
                bar.set_message(line);
                bar.inc(1);
            }
            None => errln(format_args!("[{k}/{}] {line}", self.total)),
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
