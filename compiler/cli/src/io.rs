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
        errln(format_args!("error: {}", vocab::text::visible(&self.message)));
        if let Some(help) = &self.help {
            errln(format_args!("  help: {}", vocab::text::visible(help)));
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

/// What normc reads, each with the largest size it reads unless `--max-input` says more.
///
/// The limits keep a wrong file (a disk image, `/dev/zero`, a generated blob) from taking
/// the machine's memory: normc needs a few times an input's size in memory while it works.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// A rule file or an instruction file: 16 MiB (some 300,000 rules).
    Rules,
    /// A frame: 256 MiB (some six million points).
    Frame,
    /// A layer program: 64 MiB.
    Program,
    /// A path for `render --path`: 16 MiB.
    Path,
    /// An ontology or a lexicon: 16 MiB.
    Data,
}

impl Input {
    /// Returns the default limit in bytes.
    pub fn limit(self) -> u64 {
        const MIB: u64 = 1024 * 1024;
        match self {
            Self::Rules | Self::Path | Self::Data => 16 * MIB,
            Self::Frame => 256 * MIB,
            Self::Program => 64 * MIB,
        }
    }

    fn noun(self) -> &'static str {
        match self {
            Self::Rules => "rule and instruction files",
            Self::Frame => "frames",
            Self::Program => "layer programs",
            Self::Path => "paths",
            Self::Data => "ontologies and lexicons",
        }
    }
}

/// `--max-input`, when given: the one limit for every input.
static MAX_INPUT: std::sync::OnceLock<u64> = std::sync::OnceLock::new();

/// Sets the limit `--max-input` gives (once, at start-up).
pub fn set_max_input(bytes: u64) {
    let _ = MAX_INPUT.set(bytes);
}

fn limit_of(kind: Input) -> u64 {
    MAX_INPUT.get().copied().unwrap_or_else(|| kind.limit())
}

/// Parses a size such as `64MiB`, `1.5 GB`, `500k` or `1048576` (bytes).
pub fn parse_size(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let split = t.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let value: f64 = number
        .parse()
        .map_err(|_| format!("`{text}` is not a size such as `64MiB` or `1GB`"))?;
    let scale: f64 = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => 1.0,
        "k" | "kb" => 1e3,
        "kib" => 1024.0,
        "m" | "mb" => 1e6,
        "mib" => 1024.0 * 1024.0,
        "g" | "gb" => 1e9,
        "gib" => 1024.0 * 1024.0 * 1024.0,
        other => {
            return Err(format!(
                "unknown size unit `{other}`: use B, kB, MB, GB, KiB, MiB or GiB"
            ))
        }
    };
    let bytes = value * scale;
    if !(1.0..=1e15).contains(&bytes) {
        return Err(format!("`{text}` is out of range: give between 1 byte and 1 PB"));
    }
    Ok(bytes as u64)
}

/// Reads a file, or standard input for `-`.
pub fn read_source(path: &str, kind: Input) -> Result<Source, CliError> {
    let text = if path == "-" {
        decode(
            read_limited(std::io::stdin().lock(), kind, "standard input")?,
            "standard input",
        )?
    } else {
        read_text(Path::new(path), kind)?
    };
    Ok(Source::new(path, text))
}

/// Reads a UTF-8 text file, at most the limit of its kind, with a clear message on failure.
pub fn read_text(path: &Path, kind: Input) -> Result<String, CliError> {
    let name = format!("`{}`", path.display());
    let file = std::fs::File::open(path).map_err(|e| CliError::new(format!("cannot read {name}: {e}")))?;
    if file.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(CliError::new(format!("cannot read {name}: it is a directory")));
    }
    decode(read_limited(file, kind, &name)?, &name)
}

/// Reads a YAML or JSON file as [`read_text`] does, refusing nesting no input of normnav
/// needs before any parser sees it (the YAML parser's time is quadratic in the depth).
pub fn read_structured(path: &Path, kind: Input) -> Result<String, CliError> {
    let text = read_text(path, kind)?;
    runtime::input::check_nesting(&text, runtime::input::MAX_NESTING)
        .map_err(|e| CliError::new(format!("`{}`: {e}", path.display())))?;
    Ok(text)
}

/// Reads at most the limit of `kind`, and fails past it.
fn read_limited(reader: impl Read, kind: Input, name: &str) -> Result<Vec<u8>, CliError> {
    let limit = limit_of(kind);
    let mut bytes = Vec::new();
    reader
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::new(format!("cannot read {name}: {e}")))?;
    if bytes.len() as u64 > limit {
        return Err(CliError::new(format!(
            "{name} is larger than {} bytes, the limit for {}",
            limit,
            kind.noun()
        ))
        .with_help("`--max-input SIZE` (such as `--max-input 1GiB`) raises the limit"));
    }
    Ok(bytes)
}

fn decode(bytes: Vec<u8>, name: &str) -> Result<String, CliError> {
    String::from_utf8(bytes).map_err(|e| {
        CliError::new(format!("{name} is not UTF-8 text")).with_help(format!(
            "the first invalid byte is at offset {}",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Writes text to a file, or to standard output when no file is given.
pub fn write_output(path: Option<&Path>, text: &str) -> Result<(), CliError> {
    match path {
        Some(p) => export::fs::write_atomic(p, text.as_bytes())
            .map_err(|e| CliError::new(format!("cannot write `{}`: {e}", p.display()))),
        None => out(text),
    }
}

/// Refuses an output file that is one of the inputs (`compile x.norm -o x.norm` would
/// replace the rules with their program).
pub fn refuse_input_as_output(output: &Path, inputs: &[&Path]) -> Result<(), CliError> {
    let Ok(out) = std::fs::canonicalize(output) else {
        return Ok(()); // It does not exist yet, so it is no input.
    };
    for input in inputs {
        if std::fs::canonicalize(input).is_ok_and(|i| i == out) {
            return Err(CliError::new(format!(
                "`{}` is an input of this command; writing to it would replace it",
                output.display()
            ))
            .with_help("give another output file"));
        }
    }
    Ok(())
}

/// Writes to standard output: every verb's one way out. A closed pipe (`normc ... | head -1`)
/// is a normal end of the output, not an error.
pub fn out(text: &str) -> Result<(), CliError> {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(text.as_bytes()).and_then(|()| stdout.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(CliError::new(format!("cannot write to standard output: {e}")))
        }
        _ => Ok(()),
    }
}

/// Writes a line to standard output (see [`out`]).
pub fn outln(line: impl std::fmt::Display) -> Result<(), CliError> {
    out(&format!("{line}\n"))
}

/// Writes to standard error; a closed or failing standard error is ignored (there is
/// nowhere left to report it).
pub fn err(text: &str) {
    let mut stderr = std::io::stderr().lock();
    let _ = stderr.write_all(text.as_bytes()).and_then(|()| stderr.flush());
}

/// Writes a line to standard error (see [`err`]).
pub fn errln(line: impl std::fmt::Display) {
    err(&format!("{line}\n"));
}
