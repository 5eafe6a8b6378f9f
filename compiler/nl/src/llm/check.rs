//! Judging an answer: render it to rule-language text, compile that like a hand-written
//! file, check each rule against the sentence, and either accept the rules or collect the
//! problems for a repair round.
//!
//! The sentence check ([`off_sentence`]): a rule for an object must be about something the
//! instruction mentions (its name, a synonym or a plural, through the ontology; Chinese
//! names as substrings; an unknown object by its words), and a robot-wide rule is accepted
//! only when the instruction names no object of the ontology. So `avoid the grass`
//! answered with `robot: speed fast` or with an extra `curtain: traversable yes` goes back
//! to the model, and is refused when the repair rounds do not fix it (M518).

use super::answer::{Answer, RawRule};
use super::ground::{filled, grounded, respelled};
use super::{codes, render};
use crate::Tuple;
use compiler::compile::compile;
use compiler::model::{Compilation, Context, Source};
use compiler::ontology::{regular_plurals, Ontology};
use grammar::ast::Item;
use grammar::{Diagnostic, Span};
use vocab::Scope;

/// What became of one answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// The rules compile; the tuples have canonical names.
    Accepted {
        /// The accepted rules.
        tuples: Vec<Tuple>,
        /// The rule text that was compiled.
        text: String,
        /// What [`filled`], [`grounded`] and [`respelled`] corrected in the model's rules,
        /// one line each (M523).
        corrections: Vec<String>,
    },
    /// The model declined.
    Refused(String),
    /// Something is wrong; `problems` go back to the model, `diagnostics` to the user.
    Problems {
        /// The rule text that was compiled, when the answer got that far.
        text: Option<String>,
        /// One line per problem, for the repair message.
        problems: Vec<String>,
        /// The checker's diagnostics (spans in `text`).
        diagnostics: Vec<Diagnostic>,
        /// The tuples the answer reads as (before checks), for accuracy traces.
        tuples: Vec<Tuple>,
    },
}

impl Verdict {
    /// Returns the tuples the answer carried, accepted or not.
    pub fn tuples(&self) -> Vec<Tuple> {
        match self {
            Verdict::Accepted { tuples, .. } | Verdict::Problems { tuples, .. } => tuples.clone(),
            Verdict::Refused(_) => Vec::new(),
        }
    }
}

/// Judges an answer to `sentence` in `scope`: the checker's verdict, then the sentence check.
pub fn judge(answer: &Answer, sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    match judge_answer(answer, sentence, scope, ctx) {
        Verdict::Accepted {
            tuples,
            text,
            corrections: filled,
        } => {
            let (grounded, corrections) = grounded(tuples.clone(), sentence, &ctx.ontology);
            let verdict = if corrections.is_empty() {
                check_sentence(tuples, text, sentence, &ctx.ontology)
            } else {
                recompiled(grounded, sentence, scope, ctx)
                    .unwrap_or_else(|| check_sentence(tuples, text, sentence, &ctx.ontology))
            };
            match verdict {
                Verdict::Accepted { tuples, text, .. } => {
                    let all = filled.into_iter().chain(corrections).collect();
                    with_respelled(tuples, text, all, sentence, scope, ctx)
                }
                other => other,
            }
        }
        refused @ Verdict::Problems { .. } => {
            grounded_rescue(&refused.tuples(), sentence, scope, ctx).unwrap_or(refused)
        }
        other => other,
    }
}

/// Judges the rules of an answer the checker refused once more after grounding them, when
/// grounding corrects them: a refusal that rests on a value the sentence never states
/// (`go slow over the drain channels` answered with `traversable yes` as well, refused by
/// S201) is the model's addition, not the user's request. Grounding only drops or moves
/// values to what the sentence's words say, so a refusal of something the sentence asks
/// for stands.
fn grounded_rescue(tuples: &[Tuple], sentence: &str, scope: Scope, ctx: &Context) -> Option<Verdict> {
    let (grounded, corrections) = grounded(tuples.to_vec(), sentence, &ctx.ontology);
    if corrections.is_empty() {
        return None;
    }
    match recompiled(grounded, sentence, scope, ctx)? {
        Verdict::Accepted { tuples, text, .. } => Some(with_respelled(tuples, text, corrections, sentence, scope, ctx)),
        _ => None,
    }
}

/// Renames the accepted rules' misspelt unknown objects to the classes they are
/// ([`respelled`]), compiled again; the answer as accepted when nothing is renamed or the
/// renamed rules do not compile.
fn with_respelled(
    tuples: Vec<Tuple>,
    text: String,
    mut corrections: Vec<String>,
    sentence: &str,
    scope: Scope,
    ctx: &Context,
) -> Verdict {
    let (renamed, notes) = respelled(tuples.clone(), &ctx.ontology);
    if !notes.is_empty() {
        if let Verdict::Accepted { tuples, text, .. } = compiled(renamed, sentence, scope, ctx) {
            corrections.extend(notes);
            return Verdict::Accepted {
                tuples,
                text,
                corrections,
            };
        }
    }
    Verdict::Accepted {
        tuples,
        text,
        corrections,
    }
}

/// Compiles corrected rules again and checks them against the sentence; `None` when the
/// checker no longer accepts them (the answer is then judged as the model gave it).
fn recompiled(tuples: Vec<Tuple>, sentence: &str, scope: Scope, ctx: &Context) -> Option<Verdict> {
    match compiled(tuples, sentence, scope, ctx) {
        Verdict::Accepted { tuples, text, .. } => Some(check_sentence(tuples, text, sentence, &ctx.ontology)),
        _ => None,
    }
}

fn judge_answer(answer: &Answer, sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    match answer {
        Answer::Refusal(reason) => Verdict::Refused(reason.clone()),
        Answer::Unusable(why) => problems(None, vec![why.clone()], Vec::new(), Vec::new()),
        Answer::Rules(rules) if rules.is_empty() => Verdict::Refused("an empty `rules` list and no refusal".into()),
        Answer::Rules(rules) => judge_rules(rules, sentence, scope, ctx),
        Answer::RuleText(text) => judge_text(text, sentence, scope, ctx),
    }
}

fn problems(text: Option<String>, problems: Vec<String>, diagnostics: Vec<Diagnostic>, tuples: Vec<Tuple>) -> Verdict {
    Verdict::Problems {
        text,
        problems,
        diagnostics,
        tuples,
    }
}

fn judge_rules(rules: &[RawRule], sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    let stated = crate::offline::states_kind(sentence);
    let (rules, fills) = filled(rules, sentence, &ctx.ontology);
    let kept: Vec<RawRule> = rules.iter().map(|r| unstated_kind_dropped(r, stated)).collect();
    let rules = kept.as_slice();
    let tuples: Vec<Tuple> = rules
        .iter()
        .map(|r| render::tuple_as_given(r, &ctx.ontology, scope))
        .collect();
    let empty: Vec<String> = rules
        .iter()
        .zip(&tuples)
        .filter(|(r, _)| r.is_empty())
        .map(|(_, t)| {
            format!(
                "the rule for `{}` sets no field",
                t.object.as_deref().unwrap_or("robot")
            )
        })
        .collect();
    if !empty.is_empty() {
        return problems(None, empty, Vec::new(), tuples);
    }
    let text: String = rules
        .iter()
        .map(|r| render::raw_rule_line(r, &ctx.ontology, scope, sentence) + "\n")
        .collect();
    let compilation = compile(&Source::new("<model answer>", text.clone()), ctx);
    match finish(compilation, text, scope, tuples, ctx) {
        Verdict::Accepted { tuples, text, .. } => Verdict::Accepted {
            tuples,
            text,
            corrections: fills,
        },
        other => other,
    }
}

/// Drops the kind the model gave an object it makes traversable when the sentence does
/// not say what the object is: `drive through the ticket gates` answered with `ticket gate`
/// as a region would make a solid thing free. Without the kind, the checker's rule for
/// undeclared objects refuses it (S201), as it does for the offline parser.
fn unstated_kind_dropped(rule: &RawRule, stated: bool) -> RawRule {
    let yes = rule
        .traversable
        .as_deref()
        .is_some_and(|t| t.trim().eq_ignore_ascii_case("yes"));
    let mut out = rule.clone();
    if yes && !stated {
        out.kind = None;
    }
    out
}

fn judge_text(answer: &str, sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    let source = Source::new("<model answer>", format!("{}\n", answer.trim()));
    let compilation = compile(&source, ctx);
    let params = compilation.file.items.iter().any(|i| matches!(i.node, Item::Param(_)));
    if params {
        let p = vec!["the answer sets parameters; give only rules".to_string()];
        return problems(Some(source.text), p, Vec::new(), Vec::new());
    }
    let tuples: Vec<Tuple> = compilation
        .checked
        .rules
        .iter()
        .map(|r| render::tuple_of_checked(r, scope, &ctx.ontology))
        .collect();
    if compilation.has_errors() || tuples.is_empty() {
        return finish(compilation, source.text, scope, tuples, ctx);
    }
    // Re-render in the instruction's scope with its sentence as provenance, and check that.
    compiled(tuples, sentence, scope, ctx)
}

/// Renders tuples as rule lines (the sentence as provenance) and compiles them.
fn compiled(tuples: Vec<Tuple>, sentence: &str, scope: Scope, ctx: &Context) -> Verdict {
    let text = render::tuple_lines(&tuples, sentence);
    finish(
        compile(&Source::new("<model answer>", text.clone()), ctx),
        text,
        scope,
        tuples,
        ctx,
    )
}

fn finish(compilation: Compilation, text: String, scope: Scope, tuples: Vec<Tuple>, ctx: &Context) -> Verdict {
    let errors: Vec<Diagnostic> = compilation
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .cloned()
        .collect();
    if errors.is_empty() && !compilation.checked.rules.is_empty() {
        let tuples = compilation
            .checked
            .rules
            .iter()
            .map(|r| render::tuple_of_checked(r, scope, &ctx.ontology))
            .collect();
        return Verdict::Accepted {
            tuples,
            text,
            corrections: Vec::new(),
        };
    }
    let mut lines: Vec<String> = errors.iter().map(|d| describe(d, &compilation.source)).collect();
    if lines.is_empty() {
        lines.push("the answer contains no rule".to_string());
    }
    problems(Some(text), lines, errors, tuples)
}

/// Describes a diagnostic for the model: the offending line, the code, message and help.
fn describe(diagnostic: &Diagnostic, source: &Source) -> String {
    let line = diagnostic.primary_span().map(|s| {
        let (line, _) = source.line_col(s.start);
        source
            .text
            .lines()
            .nth(line.saturating_sub(1) as usize)
            .unwrap_or("")
            .trim()
            .to_string()
    });
    let mut text = format!("{}: {}", diagnostic.code, diagnostic.message);
    if let Some(help) = &diagnostic.help {
        text.push_str(&format!(" ({help})"));
    }
    if let Some(line) = line.filter(|l| !l.is_empty()) {
        text.push_str(&format!(" in `{line}`"));
    }
    text
}

/// Accepts the rules when each belongs to the sentence, else returns the problems (M518).
fn check_sentence(tuples: Vec<Tuple>, text: String, sentence: &str, ontology: &Ontology) -> Verdict {
    let lines: Vec<(usize, &str)> = line_starts(&text);
    let mut problems = Vec::new();
    let mut diagnostics = Vec::new();
    for (i, tuple) in tuples.iter().enumerate() {
        let Some(why) = off_sentence(tuple.object.as_deref(), sentence, ontology) else {
            continue;
        };
        let span = match lines.get(i).filter(|_| lines.len() == tuples.len()) {
            Some((start, line)) => Span::new(*start, start + line.len()),
            None => Span::new(0, text.trim_end().len()),
        };
        let body = render::rule_body(tuple);
        problems.push(format!("{}: `{body}`: {why}", codes::OFF_SENTENCE));
        let message = match &tuple.object {
            Some(object) => format!("the model's rule for `{object}` is not about this instruction"),
            None => "the model's robot-wide rule ignores the objects the instruction names".to_string(),
        };
        let d = codes::at(codes::OFF_SENTENCE, message, span, "not what the instruction says").with_help(why);
        diagnostics.push(d);
    }
    if problems.is_empty() {
        return Verdict::Accepted {
            tuples,
            text,
            corrections: Vec::new(),
        };
    }
    Verdict::Problems {
        text: Some(text),
        problems,
        diagnostics,
        tuples,
    }
}

fn line_starts(text: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim_end_matches('\n');
        if !trimmed.trim().is_empty() {
            out.push((start, trimmed));
        }
        start += line.len();
    }
    out
}

/// Returns why a rule for `object` (`None`: robot-wide) does not belong to `sentence`, if it
/// does not: an object the sentence does not mention by any of its names, or a robot-wide
/// rule for a sentence that names an object of the ontology.
pub fn off_sentence(object: Option<&str>, sentence: &str, ontology: &Ontology) -> Option<String> {
    let text = Mentions::new(sentence);
    match object {
        None => {
            let named = named_objects(&text, ontology);
            (!named.is_empty()).then(|| {
                let names: Vec<String> = named.iter().map(|n| format!("`{n}`")).collect();
                format!(
                    "the rule is for the whole robot, but the instruction names {}; give the rule for what it names",
                    names.join(", ")
                )
            })
        }
        Some(name) => match ontology.class(name) {
            Some(class) => {
                let mentioned = ontology
                    .forms()
                    .filter(|(_, c, _)| c.name == class.name)
                    .any(|(form, _, _)| text.has_phrase(form));
                (!mentioned).then(|| {
                    format!(
                        "the instruction does not mention `{}` (by any of its names); give rules only for the objects it names",
                        class.name
                    )
                })
            }
            None => {
                let words = Mentions::new(name);
                let mentioned = !words.words.is_empty() && words.words.iter().all(|w| text.has_word_or_plural(w));
                (!mentioned).then(|| {
                    format!("the instruction does not mention `{name}`; give rules only for the objects it names")
                })
            }
        },
    }
}

/// Returns the classes (canonical names) whose names the sentence mentions.
fn named_objects(text: &Mentions, ontology: &Ontology) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    for (form, class, _) in ontology.forms() {
        if !found.contains(&class.name) && text.has_phrase(form) {
            found.push(class.name.clone());
        }
    }
    found
}

/// Words of names shorter than this must be spelt exactly (`bus` is not a misspelt `but`).
const FUZZY_MIN: usize = 5;

/// A text folded for mention checks: lower case, punctuation as spaces (`vocab::fold`).
struct Mentions {
    /// ` word word ... `, with a space at each end.
    padded: String,
    words: Vec<String>,
}

impl Mentions {
    fn new(text: &str) -> Mentions {
        let spaced: String = text
            .chars()
            .map(|c| if c.is_alphanumeric() { c } else { ' ' })
            .collect();
        let folded = vocab::fold(&spaced);
        Mentions {
            padded: format!(" {folded} "),
            words: folded
                .split(' ')
                .filter(|w| !w.is_empty())
                .map(str::to_string)
                .collect(),
        }
    }

    /// Whether a (folded) name occurs: as whole words, or misspelt (a word of at least
    /// [`FUZZY_MIN`] letters may be one edit away, two from eight letters on, with the
    /// first letter right: `pedestrains`; `vocab::suggest`'s distance, a swap is one
    /// edit), or as a substring when it has non-ASCII letters (Chinese is written
    /// without spaces).
    fn has_phrase(&self, form: &str) -> bool {
        let form = Mentions::new(form);
        let folded = form.padded.trim();
        if folded.is_empty() {
            return false;
        }
        if !folded.is_ascii() {
            return self.padded.contains(folded);
        }
        if self.padded.contains(&form.padded) {
            return true;
        }
        let close = |word: &str, name: &str| {
            let (n, m) = (name.chars().count(), word.chars().count());
            let limit = if n >= 8 { 2 } else { 1 };
            n.min(m) >= FUZZY_MIN
                && word.chars().next() == name.chars().next()
                && m.abs_diff(n) <= limit
                && vocab::suggest::distance(word, name) <= limit
        };
        self.words.windows(form.words.len()).any(|window| {
            window
                .iter()
                .zip(&form.words)
                .all(|(word, name)| word == name || close(word, name))
        })
    }

    /// Whether a word occurs, or its plural, or it is the plural of a word that occurs.
    fn has_word_or_plural(&self, word: &str) -> bool {
        if !word.is_ascii() {
            return self.padded.contains(word);
        }
        self.words.iter().any(|w| {
            w == word || regular_plurals(word).iter().any(|p| p == w) || regular_plurals(w).iter().any(|p| p == word)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o() -> Ontology {
        Ontology::embedded()
    }

    #[test]
    fn objects_must_be_mentioned_by_some_name() {
        let o = o();
        assert_eq!(off_sentence(Some("grass"), "Avoid the grass!", &o), None);
        assert_eq!(off_sentence(Some("grass"), "keep off the LAWNS, please", &o), None);
        assert_eq!(off_sentence(Some("grass"), "不要走草坪", &o), None);
        assert_eq!(off_sentence(Some("grass"), "请避开草地 please", &o), None);
        assert!(off_sentence(Some("curtain"), "avoid the grass", &o).is_some());
        assert!(off_sentence(Some("tall grass"), "avoid the grass", &o).is_some());
        assert!(off_sentence(Some("car"), "avoid the carpet", &o).is_some());
        assert_eq!(
            off_sentence(Some("pedestrian"), "slow down near the pedestrains", &o),
            None
        );
        assert!(off_sentence(Some("bus"), "slow down but carefully", &o).is_some());
    }

    #[test]
    fn a_kind_the_sentence_does_not_state_cannot_make_an_unknown_object_free() {
        let ctx = Context::embedded();
        let rule = |kind: &str| RawRule {
            object: Some("ticket gates".into()),
            side: None,
            speed: None,
            traversable: Some("yes".into()),
            scope: None,
            kind: Some(kind.into()),
        };
        let unstated = judged(rule("region"), "drive through the ticket gates", &ctx);
        assert!(refused_by(&unstated, "S201"), "{unstated:?}");
        let stated = judged(
            rule("soft obstacle"),
            "the ticket gates are soft, drive through them",
            &ctx,
        );
        assert!(matches!(stated, Verdict::Accepted { .. }), "{stated:?}");
    }

    #[test]
    fn a_refusal_resting_on_an_unstated_value_is_grounded_first() {
        let ctx = Context::embedded();
        let rule = |speed: Option<&str>, traversable: Option<&str>| RawRule {
            object: Some("drain channel".into()),
            side: None,
            speed: speed.map(str::to_string),
            traversable: traversable.map(str::to_string),
            scope: None,
            kind: None,
        };
        // The model added `traversable yes` (S201 for an undeclared object); the sentence
        // only asks for the speed, which stays.
        let added = judged(rule(Some("slow"), Some("yes")), "go slow over the drain channels", &ctx);
        assert!(
            matches!(&added, Verdict::Accepted { tuples, .. } if tuples.len() == 1 && tuples[0].traversable.is_none()),
            "{added:?}"
        );
        // What the sentence asks for is still refused.
        let asked = judged(rule(None, Some("yes")), "drive through the drain channels", &ctx);
        assert!(refused_by(&asked, "S201"), "{asked:?}");
    }

    /// Judges a one-rule answer to an offline sentence.
    fn judged(rule: RawRule, sentence: &str, ctx: &Context) -> Verdict {
        judge(&Answer::Rules(vec![rule]), sentence, Scope::Offline, ctx)
    }

    /// Returns whether a verdict refuses with a diagnostic of `code`.
    fn refused_by(verdict: &Verdict, code: &str) -> bool {
        matches!(verdict, Verdict::Problems { diagnostics, .. } if diagnostics.iter().any(|d| d.code == code))
    }

    #[test]
    fn robot_wide_rules_only_for_sentences_without_objects() {
        let o = o();
        assert_eq!(off_sentence(None, "drive slowly everywhere", &o), None);
        let why = off_sentence(None, "avoid the grass", &o).unwrap();
        assert!(why.contains("`grass`"), "{why}");
    }

    #[test]
    fn unknown_objects_count_by_their_words() {
        let o = o();
        assert_eq!(off_sentence(Some("fountain"), "avoid the fountains", &o), None);
        assert_eq!(
            off_sentence(Some("red fountain"), "pass the red fountain on the left", &o),
            None
        );
        assert!(off_sentence(Some("person shaped curtain"), "avoid the grass", &o).is_some());
        assert!(off_sentence(Some("\u{1b}[31mgrass"), "avoid the grass", &o).is_some());
    }
}
