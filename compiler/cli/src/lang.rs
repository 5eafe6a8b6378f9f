//! The language verbs: compile, check, lint, explain and fmt.

use crate::args::{Cli, Color, CompileArgs, Emit, ExplainArgs, FileArgs, FmtArgs, InputKind, LintArgs};
use crate::io::{read_source, write_output, CliError, ExitStatus};
use crate::nlcmd;
use compiler::model::{Context, Options, Source};
use compiler::ontology::Ontology;
use compiler::render::{explain_hint, render, stderr_wants_color, summary, ErrorFormat};
use grammar::{Diagnostic, Severity};

/// Returns the files a command reads: the given ones, and the ontology and lexicon flags.
pub fn inputs<'a>(cli: &'a Cli, files: &[&'a str]) -> Vec<&'a std::path::Path> {
    let mut out: Vec<&std::path::Path> = files
        .iter()
        .filter(|f| **f != "-")
        .map(|f| std::path::Path::new(*f))
        .collect();
    out.extend(cli.ontology.as_deref());
    out.extend(cli.lexicon.as_deref());
    out
}

/// Builds the compile context from the global flags.
pub fn context(cli: &Cli, mode: Option<vocab::Mode>) -> Result<Context, CliError> {
    let ontology = match &cli.ontology {
        None => Ontology::embedded(),
        Some(path) => {
            let text = crate::io::read_text(path, crate::io::Input::Data)?;
            Ontology::from_yaml(&text).map_err(|e| CliError::new(format!("`{}`: {e}", path.display())))?
        }
    };
    let options = Options {
        strict: cli.strict,
        mode,
    };
    Ok(Context { ontology, options })
}

/// Returns whether the input is instructions rather than rule language.
pub fn is_natural_language(file: &str, input: Option<InputKind>) -> bool {
    match input {
        Some(kind) => kind == InputKind::Nl,
        None => !file.ends_with(".norm"),
    }
}

/// Prints diagnostics to standard error and returns the exit status they imply.
pub fn report(cli: &Cli, diagnostics: &[Diagnostic], source: &Source) -> ExitStatus {
    let color = use_color(cli);
    let text = render(diagnostics, source, cli.error_format, color);
    crate::io::err(&text);
    if cli.error_format != ErrorFormat::Json {
        for line in [summary(diagnostics), explain_hint(diagnostics)].into_iter().flatten() {
            crate::io::errln(line);
        }
    }
    status_of(cli, diagnostics)
}

/// Returns 1 for errors (or warnings under `--deny-warnings`), else 0.
pub fn status_of(cli: &Cli, diagnostics: &[Diagnostic]) -> ExitStatus {
    let errors = diagnostics.iter().any(Diagnostic::is_error);
    let warnings = diagnostics.iter().any(|d| d.severity == Severity::Warning);
    if errors || (cli.deny_warnings && warnings) {
        ExitStatus::Failure
    } else {
        ExitStatus::Clean
    }
}

fn use_color(cli: &Cli) -> bool {
    match cli.color {
        Color::Always => true,
        Color::Never => false,
        Color::Auto => stderr_wants_color(),
    }
}

/// What compiling one input gave.
#[derive(Debug)]
pub struct Outcome {
    /// The program, when there is no error.
    pub program: Option<runtime::Program>,
    /// Every diagnostic (already printed).
    pub diagnostics: Vec<Diagnostic>,
    /// The exit status the diagnostics imply.
    pub status: ExitStatus,
}

/// Compiles a rule file (or instructions, through the NL front end) and prints its diagnostics.
pub fn compile_file(cli: &Cli, args: &FileArgs) -> Result<Outcome, CliError> {
    let ctx = context(cli, args.mode)?;
    let source = read_source(&args.file, crate::io::Input::Rules)?;
    if is_natural_language(&args.file, args.input) {
        return Ok(nlcmd::compile_instructions(cli, args, &ctx, source));
    }
    let compilation = compiler::compile::compile(&source, &ctx);
    let status = report(cli, &compilation.diagnostics, &compilation.source);
    Ok(Outcome {
        program: compilation.program,
        diagnostics: compilation.diagnostics,
        status,
    })
}

/// `normc compile FILE`.
pub fn compile(cli: &Cli, args: &CompileArgs) -> Result<ExitStatus, CliError> {
    if let Some(out) = &args.output {
        crate::io::refuse_input_as_output(out, &inputs(cli, &[args.file.file.as_str()]))?;
    }
    if matches!(args.emit, Emit::Dsl | Emit::Tuples) {
        return nlcmd::emit_front_end(cli, &args.file, args.emit, args.output.as_deref());
    }
    let outcome = compile_file(cli, &args.file)?;
    if outcome.status != ExitStatus::Clean {
        return Ok(outcome.status);
    }
    let Some(program) = &outcome.program else {
        return Ok(ExitStatus::Failure);
    };
    let text = serialise(program, args.emit)?;
    write_output(args.output.as_deref(), &text)?;
    Ok(outcome.status)
}

/// Serialises a program as JSON (pretty, trailing newline) or YAML.
pub fn serialise(program: &runtime::Program, emit: Emit) -> Result<String, CliError> {
    let text = match emit {
        Emit::Yaml => program.to_yaml(),
        _ => program.to_json_pretty().map(|s| s + "\n"),
    };
    text.map_err(|e| CliError::new(format!("cannot serialise the program: {e}")))
}

/// `normc check FILE`, and the diagnostics half of `lint`.
pub fn check(cli: &Cli, args: &FileArgs) -> Result<ExitStatus, CliError> {
    compile_file(cli, args).map(|o| o.status)
}

/// `normc lint FILE`: warnings fail.
pub fn lint(cli: &Cli, args: &LintArgs) -> Result<ExitStatus, CliError> {
    if args.list {
        crate::io::out(&lint_list())?;
        return Ok(ExitStatus::Clean);
    }
    let file = args.file.clone().unwrap_or_else(|| "-".into());
    let file_args = FileArgs {
        file,
        input: args.input,
        mode: None,
        llm: args.llm.clone(),
    };
    let outcome = compile_file(cli, &file_args)?;
    let warned = outcome.diagnostics.iter().any(|d| d.severity == Severity::Warning);
    Ok(if warned && outcome.status == ExitStatus::Clean {
        ExitStatus::Failure
    } else {
        outcome.status
    })
}

fn lint_list() -> String {
    compiler::lints::all()
        .iter()
        .map(|l| format!("{}  {:<24} {}\n", l.code, l.name, l.summary))
        .collect()
}

/// `normc explain FILE|CODE`.
pub fn explain(cli: &Cli, args: &ExplainArgs) -> Result<ExitStatus, CliError> {
    if args.list {
        crate::io::out(&compiler::explain::list_codes())?;
        return Ok(ExitStatus::Clean);
    }
    let target = args.target.clone().unwrap_or_default();
    if looks_like_code(&target) && !std::path::Path::new(&target).exists() {
        return explain_code(&target);
    }
    let file_args = FileArgs {
        file: target,
        input: args.input,
        mode: args.mode,
        llm: args.llm.clone(),
    };
    if is_natural_language(&file_args.file, file_args.input) {
        return nlcmd::explain_instructions(cli, &file_args);
    }
    let ctx = context(cli, file_args.mode)?;
    let source = read_source(&file_args.file, crate::io::Input::Rules)?;
    let compilation = compiler::compile::compile(&source, &ctx);
    let status = report(cli, &compilation.diagnostics, &compilation.source);
    if compilation.program.is_some() {
        let text = compiler::explain::explain_program(&compilation);
        crate::io::out(&vocab::text::visible(&text))?;
    }
    Ok(status)
}

fn looks_like_code(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic()) && s.len() == 4 && chars.all(|c| c.is_ascii_digit())
}

fn explain_code(code: &str) -> Result<ExitStatus, CliError> {
    if let Some(page) = compiler::explain::explain_code(code) {
        crate::io::out(&page)?;
        return Ok(ExitStatus::Clean);
    }
    let err = CliError::new(format!("no diagnostic has the code `{code}`"));
    Err(match compiler::explain::suggest_code(code) {
        Some(s) => err.with_help(format!("did you mean `{s}`? `normc explain --list` lists every code")),
        None => err.with_help("`normc explain --list` lists every code"),
    })
}

/// `normc fmt [--check | --write] FILE`.
pub fn fmt(cli: &Cli, args: &FmtArgs) -> Result<ExitStatus, CliError> {
    let source = read_source(&args.file, crate::io::Input::Rules)?;
    let formatted = match grammar::format::format_source(&source.text) {
        Ok(text) => text,
        Err(diagnostics) => return Ok(report(cli, &diagnostics, &source)),
    };
    if args.check {
        let same = formatted == source.text;
        if !same {
            crate::io::errln(format_args!(
                "`{}` is not in canonical form; run `normc fmt --write {}`",
                args.file, args.file
            ));
        }
        return Ok(if same { ExitStatus::Clean } else { ExitStatus::Failure });
    }
    if args.write && args.file != "-" {
        if formatted != source.text {
            write_output(Some(std::path::Path::new(&args.file)), &formatted)?;
        }
        return Ok(ExitStatus::Clean);
    }
    write_output(None, &formatted).map(|()| ExitStatus::Clean)
}
