//! Instructions to a layer program for one method: the scenario's instructions that are
//! active become an instruction file (offline lines, then an `[online]` section), go
//! through the NL front end (the offline parser, or the LLM back end replaying recorded
//! answers), keep the fields the method keeps, and are compiled by the real compiler.
//!
//! A sentence the back end cannot read, or whose rules the checker refuses, gives no
//! rule; the robot drives with what was understood (the checker's accepted rules) and
//! the run reports every diagnostic, as a robot would warn its operator.

use crate::methods::{Keep, Method, Parser};
use compiler::model::{Context, Options, Source};
use compiler::ontology::{Ontology, EMBEDDED_ONTOLOGY};
use nl::llm::{LlmBackend, LlmConfig, Mode as LlmMode, Preset};
use nl::{Backend, Instruction, OfflineParser, SentenceResult};
use runtime::Program;
use sim::scenario::{ClassDecl, Scenario};
use std::path::PathBuf;

/// The model and preset the replayed answers were recorded with.
pub const LLM_MODEL: &str = "qwen2.5-coder-1.5b-instruct";

/// What a compile produced.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The program the robot runs.
    pub program: Program,
    /// The rule file it was compiled from.
    pub rules: String,
    /// Every diagnostic, one line each (`code: message`).
    pub diagnostics: Vec<String>,
    /// Whether some instruction gave no rule because no recorded LLM answer matched it.
    pub missing_answers: bool,
}

/// Compiles instructions for the methods of one scenario.
pub struct Compiler {
    ctx: Context,
    llm_replay: Option<PathBuf>,
}

impl Compiler {
    /// The compiler of a scenario: the embedded ontology plus the scenario's classes.
    pub fn new(scenario: &Scenario, llm_replay: Option<PathBuf>) -> Result<Self, String> {
        let ontology = ontology(&scenario.classes)?;
        Ok(Self {
            ctx: Context {
                ontology,
                options: Options::default(),
            },
            llm_replay,
        })
    }

    /// Compiles the offline instructions and the online ones flagged in `active`.
    pub fn compile(&self, scenario: &Scenario, method: &Method, active: &[bool]) -> Result<Compiled, String> {
        let text = instruction_file(scenario, active);
        let source = Source::new(format!("{} instructions", scenario.id), text);
        let mut backend = self.backend(method)?;
        let mut filtered = Filtered {
            inner: backend.as_mut(),
            keep: method.keep,
        };
        let output = nl::pipeline::run(&source, &mut filtered, &self.ctx);
        let diagnostics: Vec<String> = output
            .diagnostics
            .iter()
            .map(|d| format!("{}: {}", d.code, d.message))
            .collect();
        let missing_answers = output.diagnostics.iter().any(|d| d.code == "M514" || d.code == "M513");
        if let Some(program) = output.program() {
            return Ok(Compiled {
                program: program.clone(),
                rules: output.dsl.text.clone(),
                diagnostics,
                missing_answers,
            });
        }
        let accepted = output.accepted_dsl();
        let generated = Source::new(format!("{} (accepted rules)", scenario.id), accepted.clone());
        let compilation = compiler::compile::compile(&generated, &self.ctx);
        let program = compilation
            .program
            .ok_or_else(|| format!("the accepted rules do not compile: {}", diagnostics.join("; ")))?;
        Ok(Compiled {
            program,
            rules: accepted,
            diagnostics,
            missing_answers,
        })
    }

    fn backend(&self, method: &Method) -> Result<Box<dyn Backend>, String> {
        match method.parser {
            Parser::Offline => Ok(Box::new(OfflineParser::new(&self.ctx.ontology))),
            Parser::LlmReplay => {
                let dir = self
                    .llm_replay
                    .clone()
                    .ok_or("no directory of recorded LLM answers was given")?;
                let mut config = LlmConfig::new("http://127.0.0.1:8765/v1", LLM_MODEL, Preset::LlamaCpp);
                config.mode = LlmMode::Replay(dir);
                // The suite's exchanges were recorded with the fixed prompt alone.
                config.examples = 0;
                let backend = LlmBackend::new(config).map_err(|d| d.message)?;
                Ok(Box::new(backend))
            }
        }
    }
}

/// The instruction file of the active instructions.
pub fn instruction_file(scenario: &Scenario, active: &[bool]) -> String {
    let mut text = String::new();
    for line in &scenario.instructions.offline {
        text.push_str(line.trim());
        text.push_str("\n\n");
    }
    let online: Vec<&str> = scenario
        .instructions
        .online
        .iter()
        .zip(active)
        .filter(|(_, on)| **on)
        .map(|(i, _)| i.text.trim())
        .collect();
    if !online.is_empty() {
        text.push_str("[online]\n");
        for line in online {
            text.push_str(line);
            text.push_str("\n\n");
        }
    }
    text
}

/// The embedded ontology with the scenario's own classes added.
fn ontology(classes: &[ClassDecl]) -> Result<Ontology, String> {
    if classes.is_empty() {
        return Ok(Ontology::embedded());
    }
    let mut doc: serde_yaml::Value = serde_yaml::from_str(EMBEDDED_ONTOLOGY).map_err(|e| e.to_string())?;
    let list = doc
        .get_mut("classes")
        .and_then(|c| c.as_sequence_mut())
        .ok_or("the embedded ontology has no class list")?;
    for c in classes {
        let mut entry = serde_yaml::Mapping::new();
        let name = vocab::fold(&c.name);
        entry.insert("name".into(), name.clone().into());
        entry.insert("kind".into(), c.kind.to_string().into());
        entry.insert("prompt".into(), format!("{name}.").into());
        let synonyms: Vec<serde_yaml::Value> = c.synonyms.iter().map(|s| vocab::fold(s).into()).collect();
        entry.insert("synonyms".into(), synonyms.into());
        list.push(entry.into());
    }
    let text = serde_yaml::to_string(&doc).map_err(|e| e.to_string())?;
    Ontology::from_yaml(&text).map_err(|e| format!("the scenario's `classes`: {e}"))
}

/// A back end whose rules keep only a method's fields.
struct Filtered<'a> {
    inner: &'a mut dyn Backend,
    keep: Keep,
}

impl Backend for Filtered<'_> {
    fn name(&self) -> String {
        self.inner.name()
    }

    fn parse(&mut self, instructions: &[Instruction], ctx: &Context) -> Vec<SentenceResult> {
        let mut results = self.inner.parse(instructions, ctx);
        for r in &mut results {
            let rules = std::mem::take(&mut r.rules);
            r.rules = rules.into_iter().filter_map(|t| self.keep.apply(t)).collect();
        }
        results
    }
}
