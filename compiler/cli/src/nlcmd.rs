//! The natural-language verbs: instruction files through the offline parser or an LLM.

use crate::args::{Cli, Emit, FileArgs, ParseArgs};
use crate::io::{read_source, write_output, CliError, ExitStatus};
use crate::lang::{context, is_natural_language, report, serialise, Outcome};
use compiler::model::{Context, Source};
use nl::llm::{LlmArgs, LlmBackend};
use nl::offline::{OfflineParser, PhraseBook};
use nl::pipeline::{self, Output};
use nl::{emit, Backend};

/// Returns the back end the flags ask for: an LLM when `--llm` (or a replay/cache flag) is given, else the offline parser.
fn backend(cli: &Cli, args: &LlmArgs, ctx: &Context) -> Result<Box<dyn Backend>, ExitStatus> {
    if args.combined && !args.wants_llm() {
        let e = CliError::new("`--combined` needs an LLM: give `--llm URL` (or `--llm-config`, `--replay`)");
        return Err(e.report());
    }
    if !args.wants_llm() {
        let book = lexicon(cli).map_err(|e| e.report())?;
        return Ok(Box::new(OfflineParser::with_lexicon(&ctx.ontology, book)));
    }
    match LlmBackend::from_args(args) {
        Ok(llm) if args.combined => {
            let book = lexicon(cli).map_err(|e| e.report())?;
            let offline = OfflineParser::with_lexicon(&ctx.ontology, book);
            Ok(Box::new(nl::combined::Combined::new(offline, llm)))
        }
        Ok(b) => Ok(Box::new(b)),
        Err(diagnostic) => {
            report(cli, std::slice::from_ref(&diagnostic), &Source::new("normc", ""));
            Err(ExitStatus::Usage)
        }
    }
}

/// Returns the offline parser's phrases: `--lexicon FILE`, else the embedded lexicon.
fn lexicon(cli: &Cli) -> Result<PhraseBook, CliError> {
    match &cli.lexicon {
        None => Ok(PhraseBook::embedded()),
        Some(path) => {
            let text = crate::io::read_text(path, crate::io::Input::Data)?;
            PhraseBook::from_yaml(&text).map_err(|e| CliError::new(format!("`{}`: {e}", path.display())))
        }
    }
}

/// Runs the pipeline on an instruction file and prints its diagnostics.
fn run(cli: &Cli, args: &FileArgs, ctx: &Context, source: &Source) -> Result<(Output, ExitStatus), ExitStatus> {
    let mut backend = backend(cli, &args.llm, ctx)?;
    let output = pipeline::run(source, backend.as_mut(), ctx);
    let status = report(cli, &output.diagnostics, source);
    Ok((output, status))
}

/// Compiles an instruction file into a program.
pub fn compile_instructions(cli: &Cli, args: &FileArgs, ctx: &Context, source: Source) -> Outcome {
    match run(cli, args, ctx, &source) {
        Ok((output, status)) => Outcome {
            program: output.program().cloned(),
            diagnostics: output.diagnostics.clone(),
            status,
        },
        Err(status) => Outcome {
            program: None,
            diagnostics: Vec::new(),
            status,
        },
    }
}

/// `normc compile --emit dsl|tuples`: the front end's view of an instruction file.
pub fn emit_front_end(
    cli: &Cli,
    args: &FileArgs,
    what: Emit,
    output: Option<&std::path::Path>,
) -> Result<ExitStatus, CliError> {
    if !is_natural_language(&args.file, args.input) {
        return Err(
            CliError::new(format!("`--emit {}` is for instruction files", emit_name(what))).with_help(
                "for a `.norm` file use `--emit json` or `--emit yaml`, or `normc fmt` for its canonical form",
            ),
        );
    }
    let ctx = context(cli, args.mode)?;
    let source = read_source(&args.file, crate::io::Input::Rules)?;
    let (out, status) = match run(cli, args, &ctx, &source) {
        Ok(x) => x,
        Err(status) => return Ok(status),
    };
    if status == ExitStatus::Failure {
        if let Some(path) = output {
            crate::io::errln(format_args!(
                "note: `{}` left unchanged because the instructions do not compile; \
                 drop `-o` to see what the front end made of them",
                path.display()
            ));
            return Ok(status);
        }
    }
    let text = match what {
        Emit::Tuples => emit::tuples(&out.results),
        Emit::Dsl => vocab::text::visible(&out.accepted_dsl()).into_owned(),
        Emit::Json | Emit::Yaml => match out.program() {
            Some(p) => serialise(p, what)?,
            None => return Ok(ExitStatus::Failure),
        },
    };
    write_output(output, &text)?;
    Ok(status)
}

fn emit_name(what: Emit) -> &'static str {
    match what {
        Emit::Json => "json",
        Emit::Yaml => "yaml",
        Emit::Dsl => "dsl",
        Emit::Tuples => "tuples",
    }
}

/// `normc parse FILE --emit tuples|dsl|json|yaml`.
pub fn parse(cli: &Cli, args: &ParseArgs) -> Result<ExitStatus, CliError> {
    let file = FileArgs {
        input: Some(crate::args::InputKind::Nl),
        ..args.file.clone()
    };
    if let Some(out) = &args.output {
        crate::io::refuse_input_as_output(out, &crate::lang::inputs(cli, &[file.file.as_str()]))?;
    }
    emit_front_end(cli, &file, args.emit, args.output.as_deref())
}

/// `normc explain rules.txt`: sentence -> rule -> layers.
pub fn explain_instructions(cli: &Cli, args: &FileArgs) -> Result<ExitStatus, CliError> {
    let ctx = context(cli, args.mode)?;
    let source = read_source(&args.file, crate::io::Input::Rules)?;
    let (out, status) = match run(cli, args, &ctx, &source) {
        Ok(x) => x,
        Err(status) => return Ok(status),
    };
    let text = nl::explain::explain_sentences(&source, &out.results, &out.compilation);
    crate::io::out(&vocab::text::visible(&text))?;
    Ok(status)
}
