//! Reading inputs, writing outputs, and the exit-code contract.

use compiler::model::Source;
use std::io::{Read, Write};
use std::path::Path;
use std::process::ExitCode;

/// normc's exit codes: 0 clean, 1 errors (or warnings under `--deny-warnings`), 2 usage or I/O problems.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExitStatus {
    /// Nothing to report, or warnings only.
    Clean = 0,
    /// Errors in the input (or warnings under `--deny-warnings`, or `fmt --check` found changes).
    Failure = 1,
    /// Bad usage, unreadable input, unwritable output.
    Usage = 2,
}

impl From<ExitStatus> for ExitCode {
    fn from(s: ExitStatus) -> Self {
        ExitCode::from(s as u8)
    }
}

/// A usage or I/O problem: printed as `error: ...` and exit code 2.
#[derive(Debug)]
pub struct CliError {
    message: String,
    help: Option<String>,
}

impl CliError {
    /// Creates an error with a message.
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            help: None,
        }
    }

    /// The message, without the help.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// Adds help text.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Prints the error to standard error and returns exit code 2.
    pub fn report(&self) -> ExitStatus {
        eprintln!("error: {}", self.message);
        if let Some(help) = &self.help {
            eprintln!("  help: {help}");
        }
        ExitStatus::Usage
    }
}

/// Prints a clap error (help and version go to stdout with exit 0) and maps it to an exit status.
pub fn clap_error(e: clap::Error) -> ExitStatus {
    let _ = e.print();
    match e.kind() {
        clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => ExitStatus::Clean,
        _ => ExitStatus::Usage,
    }
}

/// Reads a file, or standard input for `-`.
pub fn read_source(path: &str) -> Result<Source, CliError> {
    let text = if path == "-" {
        let mut s = String::new();
        std::io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| CliError::new(format!("cannot read standard input: {e}")))?;
        s
    } else {
        read_text(Path::new(path))?
    };
    Ok(Source::new(path, text))
}

/// Reads a UTF-8 text file with a clear message on failure.
pub fn read_text(path: &Path) -> Result<String, CliError> {
    let bytes = std::fs::read(path).map_err(|e| CliError::new(format!("cannot read `{}`: {e}", path.display())))?;
    String::from_utf8(bytes).map_err(|e| {
        CliError::new(format!("`{}` is not UTF-8 text", path.display())).with_help(format!(
            "the first invalid byte is at offset {}",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Writes text to a file, or to standard output when no file is given.
pub fn write_output(path: Option<&Path>, text: &str) -> Result<(), CliError> {
    match path {
        Some(p) => std::fs::write(p, text).map_err(|e| CliError::new(format!("cannot write `{}`: {e}", p.display()))),
        None => {
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes())
                .and_then(|()| out.flush())
                .map_err(|e| CliError::new(format!("cannot write to standard output: {e}")))
        }
    }
}
