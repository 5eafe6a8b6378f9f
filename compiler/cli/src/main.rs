//! `normc`, the normnav command line: argument parsing, dispatch and exit codes.

mod args;
mod evalcmd;
mod ground;
mod io;
mod lang;
mod nlcmd;
mod plancmd;
mod run;
mod words;

use args::Cli;
use io::ExitStatus;

use clap::Parser;

fn main() -> std::process::ExitCode {
    run().into()
}

/// Runs normc with the process arguments and returns its exit status.
fn run() -> ExitStatus {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return io::clap_error(e),
    };
    if let Some(bytes) = cli.max_input {
        io::set_max_input(bytes);
    }
    dispatch(&cli)
}

/// Runs one parsed command line.
fn dispatch(cli: &Cli) -> ExitStatus {
    let result = match &cli.command {
        args::Command::Compile(a) => lang::compile(cli, a),
        args::Command::Check(a) => lang::check(cli, a),
        args::Command::Lint(a) => lang::lint(cli, a),
        args::Command::Explain(a) => lang::explain(cli, a),
        args::Command::Fmt(a) => lang::fmt(cli, a),
        args::Command::Parse(a) => nlcmd::parse(cli, a),
        args::Command::Ground(a) => ground::ground(cli, a),
        args::Command::Tick(a) => run::tick(cli, a),
        args::Command::Render(a) => run::render(cli, a),
        args::Command::Plan(a) => plancmd::plan(cli, a),
        args::Command::Drive(a) => plancmd::drive(cli, a),
        args::Command::Bench(a) => run::bench(a),
        args::Command::Eval(a) => evalcmd::eval(a),
    };
    result.unwrap_or_else(|e| e.report())
}
