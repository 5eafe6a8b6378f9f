//! The `normc` binary: see `normc --help`.

fn main() -> std::process::ExitCode {
    compiler::cli::main().into()
}
