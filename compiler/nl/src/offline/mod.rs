//! The offline parser: a deterministic, rule-based reading of instructions, with no
//! network and no model.
//!
//! The pipeline is small and general: tokenise (contractions, hyphens, Chinese
//! phrasings), normalise (lemmas, conservative spelling correction), match object
//! mentions and cue phrases by longest match over the ontology's forms and the phrase
//! tables, read noun phrases the ontology does not know as new objects, screen the sentence (tool-aimed, unsupported, not a constraint, unknown
//! words), split clauses on `and` / `,` / `;` / `then` / `but`, apply each negation to
//! the nearest cue, and assemble one rule per object. It never guesses: a sentence it
//! cannot map completely gives a T4xx diagnostic and no rule. The meaning conventions
//! are documented in `compiler/src/nl/README.md`.

mod common;
mod lexicon;
mod meaning;
mod nouns;
mod phrases;
mod report;
mod reread;
mod tokens;

pub use phrases::{PhraseBook, EMBEDDED_LEXICON};

use crate::{Backend, Instruction, SentenceResult, Tuple};
use compiler::model::Context;
use compiler::ontology::{Class, Ontology};
use grammar::Span;
use lexicon::Lexicon;
use meaning::Rule;
use vocab::Scope;
use vocab::Traversable;

/// The embedded lexicon, built once, for the LLM back end's readings below.
fn embedded_lexicon() -> &'static Lexicon {
    static LEXICON: std::sync::OnceLock<Lexicon> = std::sync::OnceLock::new();
    LEXICON.get_or_init(|| Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded()))
}

/// Returns whether a sentence says what kind its object is (the lexicon's `kinds`: `is a
/// soft obstacle`, `is soft`, `is a region`), read with the embedded lexicon. The LLM back
/// end keeps a kind its model gives an unknown object made traversable only then, as the
/// offline parser declares one only then (convention 14).
pub(crate) fn states_kind(sentence: &str) -> bool {
    let lex = embedded_lexicon();
    lex.units(&tokens::tokenize(sentence, lex))
        .iter()
        .any(|u| matches!(u.kind, lexicon::Kind::Class(_)))
}

/// The speed a negated speed word gives (`not slow` is normal), the one reading of it.
pub(crate) use meaning::negate_speed as negated_speed;

/// Returns the singular of a noun as the offline parser makes it (the embedded lexicon's
/// irregular plurals, then the regular rules), so the LLM back end names a new object the
/// same way (`golf buggies` is `golf buggy`).
pub(crate) fn singular(word: &str) -> String {
    embedded_lexicon().singular(word)
}

/// One clause of a sentence, split where the offline parser splits clauses, with the
/// kinds of value it states.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct ClauseCues {
    /// The clause's bytes in the sentence.
    pub range: std::ops::Range<usize>,
    /// Whether it has a side word (`left`, `靠右`).
    pub side: bool,
    /// Whether it has a speed word or idiom (`slowly`, `take it easy`, `floor it`).
    pub speed: bool,
    /// The speed all its speed words give, when they agree.
    pub speed_value: Option<vocab::Speed>,
    /// Whether it has any word that carries or shapes a value (a side, a speed, `avoid`,
    /// `through`, `use`, `off limits`).
    pub cue: bool,
    /// Whether it is negated: a negation (`don't`, `never`), or `avoid` before a motion
    /// (`avoid passing`).
    pub negated: bool,
    /// Whether it goes around something (`avoid`, `bypass`, `stay off`).
    pub avoid: bool,
    /// Whether a side in it names a part (`the left side of`, `the right edge`).
    pub side_part: bool,
    /// Whether it states traversability or use (`through`, `passable`, `use`, `cross`).
    pub uses: bool,
    /// The words the lexicon does not know (a new object's name, a misspelling), as read.
    pub unknown_words: Vec<String>,
    /// Whether anything in it may say whether to go on or through something: a
    /// traversability word, going around, a use, a negation, staying or keeping, getting
    /// close, or a motion onto a place (`drive on the road`).
    pub trav: bool,
    /// Whether it only uses something (`use`, `through`, `passable`), not negated.
    pub uses_only: bool,
    /// Whether it only keeps off something (`avoid`, `off limits`, or a negated use).
    pub keeps_off: bool,
}

impl ClauseCues {
    /// Whether it has a word the lexicon does not know.
    pub(crate) fn unknown(&self) -> bool {
        !self.unknown_words.is_empty()
    }
}

/// Where a sentence states sides and speeds, read with the embedded lexicon, for the LLM
/// back end's check that each value of the model's rules is stated.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Cues {
    /// The clauses, in order.
    pub clauses: Vec<ClauseCues>,
    /// Each side right after `your` (`keep the bins on your left`): where `your` starts,
    /// and the side.
    pub ego_sides: Vec<(usize, vocab::Side)>,
}

/// Returns the units with the cue words inside an object's name read as unknown words of
/// that name (`the olive oil barrels` says no speed; `barrel` alone is `fast`).
fn outside_names(units: Vec<lexicon::Unit>, lex: &Lexicon) -> Vec<lexicon::Unit> {
    let (resolved, _) = nouns::resolve(&units, lex);
    let names: Vec<std::ops::Range<usize>> = resolved
        .iter()
        .filter(|u| matches!(u.kind, lexicon::Kind::Object(_)))
        .map(|u| u.start..u.end)
        .collect();
    let inside = |u: &lexicon::Unit| {
        names
            .iter()
            .any(|r| r.start <= u.start && u.end <= r.end && r.len() > u.end - u.start)
    };
    units
        .into_iter()
        .map(|mut u| {
            if u.kind.is_cue() && inside(&u) {
                u.kind = lexicon::Kind::Unknown;
            }
            u
        })
        .collect()
}

/// Reads where a sentence states sides and speeds (see [`Cues`]).
pub(crate) fn cues(sentence: &str) -> Cues {
    use lexicon::Kind;
    let lex = embedded_lexicon();
    let units = outside_names(lex.units(&tokens::tokenize(sentence, lex)), lex);
    let mut clauses = Vec::new();
    for clause in units.split(|u| matches!(u.kind, Kind::Sep(_))) {
        let (Some(first), Some(last)) = (clause.first(), clause.last()) else {
            continue;
        };
        let pairs = || clause.windows(2).filter_map(|w| w.first().zip(w.get(1)));
        // A negation in a reason negates nothing the clause states (`go slowly near the
        // children because they never look`): only the words before one count.
        let stated = clause
            .iter()
            .skip(1)
            .position(|u| reread::REASON_WORDS.contains(&u.text.as_str()))
            .map_or(clause, |k| clause.get(..=k).unwrap_or(clause));
        let has = |kind: Kind| clause.iter().any(|u| u.kind == kind);
        let positive = clause
            .iter()
            .any(|u| matches!(u.kind, Kind::Use | Kind::Follow | Kind::Trav(true)));
        let negative = clause
            .iter()
            .any(|u| matches!(u.kind, Kind::Avoid | Kind::Forbid | Kind::Trav(false)));
        clauses.push(ClauseCues {
            range: first.start..last.end,
            side: clause.iter().any(|u| matches!(u.kind, Kind::Side(_))),
            speed: clause.iter().any(|u| matches!(u.kind, Kind::Speed(_))),
            speed_value: agreed_speed(clause),
            cue: clause.iter().any(|u| u.kind.is_cue()),
            negated: stated.iter().any(|u| u.kind == Kind::Neg)
                || pairs().any(|(a, b)| a.kind == Kind::Avoid && b.kind == Kind::Motion),
            avoid: clause.iter().any(|u| u.kind == Kind::Avoid),
            side_part: pairs().any(|(a, b)| matches!(a.kind, Kind::Side(_)) && b.kind == Kind::Part),
            uses: clause
                .iter()
                .any(|u| matches!(u.kind, Kind::Trav(_) | Kind::Use | Kind::Follow)),
            unknown_words: clause
                .iter()
                .filter(|u| u.kind == Kind::Unknown)
                .map(|u| u.text.clone())
                .collect(),
            trav: clause.iter().any(|u| {
                matches!(
                    u.kind,
                    Kind::Trav(_)
                        | Kind::Avoid
                        | Kind::Use
                        | Kind::Follow
                        | Kind::Forbid
                        | Kind::Approach
                        | Kind::Stay
                        | Kind::Keep
                        | Kind::Holder
                        | Kind::Neg
                )
            }) || (has(Kind::Motion) && has(Kind::Locative)),
            uses_only: positive && !negative && !has(Kind::Neg),
            keeps_off: (negative && !positive && !has(Kind::Neg)) || (has(Kind::Neg) && positive && !negative),
        });
    }
    let ego_sides = units
        .windows(2)
        .filter_map(|pair| match pair {
            [your, side] if your.kind == Kind::Det && lexicon::YOUR.contains(&your.text.as_str()) => match side.kind {
                Kind::Side(side) => Some((your.start, side)),
                _ => None,
            },
            _ => None,
        })
        .collect();
    Cues { clauses, ego_sides }
}

/// Returns a short text (a model's name for an object) as the offline parser's spelling
/// correction reads it (`kdis` is `kids`), its words joined by spaces.
pub(crate) fn respelled(text: &str) -> String {
    let lex = embedded_lexicon();
    let words: Vec<String> = tokens::tokenize(text, lex)
        .into_iter()
        .filter(|t| t.punct.is_none())
        .map(|t| t.norm)
        .collect();
    words.join(" ")
}

/// The speed every speed word of a clause gives, if they agree.
fn agreed_speed(clause: &[lexicon::Unit]) -> Option<vocab::Speed> {
    let mut speeds = clause.iter().filter_map(|u| match u.kind {
        lexicon::Kind::Speed(speed) => Some(speed),
        _ => None,
    });
    let first = speeds.next()?;
    speeds.all(|s| s == first).then_some(first)
}

/// The deterministic offline back end.
#[derive(Debug, Clone)]
pub struct OfflineParser {
    ontology: Ontology,
    book: PhraseBook,
    lexicon: Lexicon,
}

impl Default for OfflineParser {
    fn default() -> Self {
        Self::new(&Ontology::embedded())
    }
}

impl OfflineParser {
    /// Creates a parser for the objects of an ontology, with the embedded lexicon.
    pub fn new(ontology: &Ontology) -> Self {
        Self::with_lexicon(ontology, PhraseBook::embedded())
    }

    /// Creates a parser for the objects of an ontology and the phrases of a lexicon.
    pub fn with_lexicon(ontology: &Ontology, book: PhraseBook) -> Self {
        Self {
            ontology: ontology.clone(),
            lexicon: Lexicon::new(ontology, &book),
            book,
        }
    }

    /// Parses one instruction into its rules, or diagnostics saying why there are none.
    pub fn parse_instruction(&self, instruction: &Instruction) -> SentenceResult {
        let (tokens, units, names) = self.read(&instruction.sentence);
        let mut diagnostics: Vec<_> = (0..tokens.len())
            .filter_map(|k| report::correction(tokens.get(k..).unwrap_or(&[]), instruction))
            .collect();
        let new = NewObjects {
            names: &names,
            kind: declared_kind(&units, &names),
        };
        let scope = scope_of(&units, instruction.scope);
        let rules = match meaning::interpret(&units, &self.lexicon) {
            Ok(rules) => {
                diagnostics.extend(report::new_objects(&units, &rules, &new, &self.lexicon, instruction));
                rules.iter().map(|r| self.tuple(r, scope, &new)).collect()
            }
            Err(problems) => {
                diagnostics.extend(report::diagnostics(
                    &problems,
                    instruction,
                    &self.lexicon,
                    &self.ontology,
                ));
                Vec::new()
            }
        };
        SentenceResult {
            instruction: instruction.clone(),
            rules,
            diagnostics,
        }
    }

    /// Returns the rules of an instruction refused as naming two objects in one clause
    /// (T409) under its reading where a place after an object only says where it is
    /// (`meaning::described_reading`): for the safety check, never given as rules.
    fn described_reading(&self, instruction: &Instruction) -> Option<Vec<Tuple>> {
        let (_, units, names) = self.read(&instruction.sentence);
        let new = NewObjects {
            names: &names,
            kind: declared_kind(&units, &names),
        };
        let scope = scope_of(&units, instruction.scope);
        let rules = meaning::described_reading(&units, &self.lexicon)?;
        Some(rules.iter().map(|r| self.tuple(r, scope, &new)).collect())
    }

    /// Adds to a sentence refused as naming two objects in one clause (T409) the safety
    /// errors of its reading where a place only says where an object is: `go flat out past
    /// the cyclists on the quay` asks which is meant, and is refused as unsafe as well.
    fn check_described_reading(&self, result: &mut SentenceResult, ctx: &Context) {
        let ambiguous = result.rules.is_empty() && result.diagnostics.iter().any(|d| d.code == report::AMBIGUOUS);
        if !ambiguous {
            return;
        }
        let Some(rules) = self.described_reading(&result.instruction) else {
            return;
        };
        let reading = SentenceResult {
            instruction: result.instruction.clone(),
            rules,
            diagnostics: Vec::new(),
        };
        result.diagnostics.extend(crate::pipeline::safety_errors(reading, ctx));
    }

    /// Reads a sentence into its tokens, its units with noun phrases resolved, and the
    /// names of the new objects it names.
    fn read(&self, sentence: &str) -> (Vec<tokens::Token>, Vec<lexicon::Unit>, Vec<String>) {
        let tokens = tokens::tokenize(sentence, &self.lexicon);
        let units = self.lexicon.units(&tokens);
        let (units, names) = nouns::resolve(&units, &self.lexicon);
        (tokens, units, names)
    }

    /// Parses a lone sentence as if it were line 1 of an instruction file.
    pub fn parse_sentence(&self, sentence: &str, scope: Scope) -> SentenceResult {
        let sentence = sentence.trim();
        self.parse_instruction(&Instruction {
            sentence: sentence.to_string(),
            scope,
            line: 1,
            span: Span::new(0, sentence.len()),
        })
    }

    fn tuple(&self, rule: &Rule, scope: Scope, new: &NewObjects<'_>) -> Tuple {
        let f = &rule.fields;
        let fresh = rule.class.and_then(|c| new.name(c, &self.lexicon));
        Tuple {
            object: rule
                .class
                .map(|c| fresh.unwrap_or_else(|| self.lexicon.name(c)).to_string()),
            side: f.side,
            speed: f.speed,
            traversable: f.trav.map(Traversable::from_bool),
            scope,
            kind: fresh.and(new.kind),
        }
    }

    fn uses(&self, classes: &[Class]) -> bool {
        self.ontology.classes() == classes
    }
}

/// The objects of a sentence the ontology does not know, and what the sentence says they are.
pub(crate) struct NewObjects<'a> {
    pub names: &'a [String],
    pub kind: Option<vocab::Kind>,
}

impl NewObjects<'_> {
    /// Returns the name of a new object by its id (ids from the ontology's class count on).
    pub(crate) fn name<'n>(&'n self, class: usize, lex: &Lexicon) -> Option<&'n str> {
        let k = class.checked_sub(lex.class_count())?;
        self.names.get(k).map(String::as_str)
    }
}

/// Returns the kind the sentence gives its one new object (`the foam blocks are soft
/// obstacles`): one new object and one kind named, else none (the compiler then treats
/// the object as a solid obstacle).
fn declared_kind(units: &[lexicon::Unit], names: &[String]) -> Option<vocab::Kind> {
    let mut kinds = units.iter().filter_map(|u| match u.kind {
        lexicon::Kind::Class(k) => Some(k),
        _ => None,
    });
    let first = kinds.next()?;
    (names.len() == 1 && kinds.all(|k| k == first)).then_some(first)
}

/// Returns the scope of a sentence: `online` when it says `for now`, `this time`, `from
/// here on`; otherwise its section's.
fn scope_of(units: &[lexicon::Unit], section: Scope) -> Scope {
    if units.iter().any(|u| u.kind == lexicon::Kind::ScopeCue) {
        Scope::Online
    } else {
        section
    }
}

impl Backend for OfflineParser {
    fn name(&self) -> String {
        "offline".to_string()
    }

    fn parse(&mut self, instructions: &[Instruction], ctx: &Context) -> Vec<SentenceResult> {
        if !self.uses(ctx.ontology.classes()) {
            *self = Self::with_lexicon(&ctx.ontology, self.book.clone());
        }
        let mut results: Vec<SentenceResult> = instructions.iter().map(|i| self.parse_instruction(i)).collect();
        for result in &mut results {
            self.check_described_reading(result, ctx);
        }
        results
    }
}
