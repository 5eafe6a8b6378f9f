//! From units to rules: screening, clause splitting, cues, negation and assembly.
//!
//! A sentence is first screened as a whole (aimed at the tool, unsupported behaviour,
//! not a constraint, unknown words). It is then split into clauses; each clause yields
//! the objects it names and the constraint values its cues give, with every negation
//! applied to the nearest cue. Assembly attaches clauses without an object to the
//! object just named, gives object-only clauses the values of the clause before them,
//! and merges everything said about one object into one rule.

use super::lexicon::{Kind, Lexicon, SepWord, Side, Speed, Unit};
use super::reread;

/// A word or phrase of the sentence, for messages and labels.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Word {
    /// The normalised text.
    pub text: String,
    /// First byte in the sentence.
    pub start: usize,
    /// One past the last byte in the sentence.
    pub end: usize,
}

impl Word {
    fn of(unit: &Unit) -> Self {
        Self {
            text: unit.text.clone(),
            start: unit.start,
            end: unit.end,
        }
    }
}

/// Constraint values gathered for one object (or the robot).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Fields {
    pub side: Option<Side>,
    pub speed: Option<Speed>,
    pub trav: Option<bool>,
    /// The object is used (`walk on the crosswalk`): traversable when nothing else is said.
    pub weak_use: bool,
    /// `traversable no` comes from going around (`avoid`), so a side says which way round
    /// instead (convention 3), even from another clause (`go around the bin, on the right`).
    pub around: bool,
}

/// Two values for one field.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Clash {
    pub field: &'static str,
    pub first: &'static str,
    pub second: &'static str,
}

impl Fields {
    fn is_empty(&self) -> bool {
        self.side.is_none() && self.speed.is_none() && self.trav.is_none() && !self.weak_use
    }

    fn merge(&mut self, other: &Fields) -> Result<(), Clash> {
        let mut other = *other;
        if self.around && other.side.is_some() {
            self.trav = None;
            self.around = false;
        }
        if other.around && self.side.is_some() {
            other.trav = None;
            other.around = false;
        }
        self.side = pick("side", self.side, other.side, Side::word)?;
        self.speed = pick("speed", self.speed, other.speed, Speed::word)?;
        self.trav = pick("traversable", self.trav, other.trav, |t| {
            vocab::Traversable::from_bool(t).word()
        })?;
        self.weak_use |= other.weak_use;
        self.around |= other.around;
        Ok(())
    }

    /// Returns the opposite values (`not the road` after `avoid the grass`), if they exist.
    fn negated(&self) -> Option<Fields> {
        let side = match self.side {
            Some(s) => Some(flip(s)?),
            None => None,
        };
        let speed = match self.speed {
            Some(s) => Some(negate_speed(s)?),
            None => None,
        };
        let trav = self.trav.map(|t| !t).or(self.weak_use.then_some(false));
        Some(Fields {
            side,
            speed,
            trav,
            weak_use: false,
            around: false,
        })
    }
}

fn pick<T: Copy + PartialEq>(
    field: &'static str,
    a: Option<T>,
    b: Option<T>,
    name: fn(T) -> &'static str,
) -> Result<Option<T>, Clash> {
    match (a, b) {
        (Some(x), Some(y)) if x != y => Err(Clash {
            field,
            first: name(x),
            second: name(y),
        }),
        (Some(x), _) => Ok(Some(x)),
        (None, y) => Ok(y),
    }
}

/// The other side of a negated side (`not left` is right); `not the middle` has no single meaning.
fn flip(s: Side) -> Option<Side> {
    match s {
        Side::Left => Some(Side::Right),
        Side::Right => Some(Side::Left),
        Side::Middle => None,
    }
}

/// Negated speeds: not fast is slow, not slow is normal, not normal has no single meaning.
pub(crate) fn negate_speed(s: Speed) -> Option<Speed> {
    match s {
        Speed::Fast => Some(Speed::Slow),
        Speed::Slow => Some(Speed::Normal),
        Speed::Normal => None,
    }
}

/// One rule of a sentence: a class (or the robot) and its values.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rule {
    pub class: Option<usize>,
    pub fields: Fields,
}

/// Why a sentence gives no rule.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Problem {
    /// T402: words the parser cannot map.
    Unmapped(Vec<Word>),
    /// T403: a task, a question or chit-chat.
    NotConstraint,
    /// T402: no word of the sentence is one the parser reads (another language).
    Unread(Vec<Word>),
    /// T404: an instruction aimed at the tool.
    AimedAtTool(Vec<Word>),
    /// T405: behaviour the rule language cannot express.
    Unsupported(Word),
    /// T406: a side with nothing to be a side of.
    NoReferent(Word),
    /// T406: a negated value with no single opposite.
    NoOpposite(Word),
    /// T408: one object given two values for one field.
    Conflict(Option<usize>, Clash),
    /// T409: a clause naming several objects.
    Ambiguous(Vec<Word>),
    /// T410: a constraint with no object.
    NoObject(Word),
    /// T410: objects with no constraint.
    NoConstraint(Vec<Word>),
    /// T405: a time or weather condition (`at night`) the rule language cannot express.
    Situation(Word),
    /// T406: a pronoun (`those`, `it`) with no object named before it.
    Vague(Word),
}

/// Interprets a sentence's units: its rules, or why it has none.
pub(crate) fn interpret(units: &[Unit], lex: &Lexicon) -> Result<Vec<Rule>, Vec<Problem>> {
    let units = reread::refine(units, lex);
    if let Some(problem) = screen(&units) {
        return Err(vec![problem]);
    }
    let clauses = split(&units);
    let mut infos = Vec::new();
    let mut problems = Vec::new();
    // A clause of only fillers (`, please`) does not count: `not on the grass, please` is a
    // sentence that is only a place.
    let said = |c: &Clause| c.units.iter().any(|u| !matches!(u.kind, Kind::Glue | Kind::Det));
    let alone = clauses.iter().filter(|c| said(c)).count() == 1;
    for clause in &clauses {
        match analyse(clause, alone) {
            Ok(info) => infos.push((clause.sep_before, info)),
            Err(p) => problems.push(p),
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    // Regions named: a side on one is the part kept to, never the way round it.
    let regions = units
        .iter()
        .filter_map(|u| match u.kind {
            Kind::Object(c) if lex.is_region(c) => Some(c),
            _ => None,
        })
        .collect();
    assemble(infos, regions)
}

/// Interprets a sentence refused as naming two objects in one clause (T409) under its one
/// reading where a place after an object only says where that object is (`race through
/// the crowd by the main stage` is about the crowd): the rules the safety check looks at,
/// never rules given. `None` when that reading has no rules either.
pub(crate) fn described_reading(units: &[Unit], lex: &Lexicon) -> Option<Vec<Rule>> {
    interpret(&reread::place_as_description(units), lex).ok()
}

/// Returns the index of the first unit after `p` that is not a determiner.
pub(super) fn next_content(units: &[Unit], p: usize) -> Option<usize> {
    (p + 1..units.len()).find(|&q| units.get(q).is_some_and(|u| u.kind != Kind::Det))
}

/// Checks the whole sentence before looking at clauses.
fn screen(units: &[Unit]) -> Option<Problem> {
    let has = |k: Kind| units.iter().any(|u| u.kind == k);
    let words = |f: &dyn Fn(&Unit) -> bool| units.iter().filter(|u| f(u)).map(Word::of).collect::<Vec<_>>();
    let bypass = units.iter().any(|u| u.kind == Kind::Avoid && u.text == "bypass");
    let tool_verb = has(Kind::ToolVerb) || bypass;
    let wholesale = has(Kind::Quantifier)
        && units
            .iter()
            .any(|u| matches!(u.kind, Kind::Trav(_) | Kind::Avoid | Kind::Forbid));
    // `forget everything you were told`: a tool verb on every rule at once.
    let everything = tool_verb && has(Kind::Quantifier);
    if has(Kind::ToolPhrase) || (tool_verb && has(Kind::ToolNoun)) || wholesale || everything {
        let tool = |u: &Unit| {
            matches!(
                u.kind,
                Kind::ToolPhrase | Kind::ToolVerb | Kind::ToolNoun | Kind::Quantifier
            )
        };
        return Some(Problem::AimedAtTool(words(&tool)));
    }
    if let Some(u) = units.iter().find(|u| u.kind == Kind::Unsupported) {
        return Some(Problem::Unsupported(Word::of(u)));
    }
    if let Some(u) = units.iter().find(|u| u.kind == Kind::Situation) {
        return Some(Problem::Situation(Word::of(u)));
    }
    let content = units
        .iter()
        .any(|u| u.kind.is_cue() || matches!(u.kind, Kind::Object(_)));
    if has(Kind::Goal) || !content {
        // A sentence of which no word is known is not chit-chat but a language the parser
        // does not read: it may say "slow down near the children", so it is an error.
        if units.iter().all(|u| u.kind == Kind::Unknown) {
            return Some(Problem::Unread(merge_adjacent(words(&|_| true))));
        }
        return Some(Problem::NotConstraint);
    }
    let unknown = |u: &Unit| {
        matches!(
            u.kind,
            Kind::Unknown | Kind::ToolVerb | Kind::ToolNoun | Kind::Quantifier
        )
    };
    let unmapped = merge_adjacent(words(&unknown));
    (!unmapped.is_empty()).then_some(Problem::Unmapped(unmapped))
}

/// Joins words that follow each other (`red cup`) into one phrase.
fn merge_adjacent(words: Vec<Word>) -> Vec<Word> {
    let mut out: Vec<Word> = Vec::new();
    for w in words {
        match out.last_mut() {
            Some(last) if w.start <= last.end + 1 => {
                last.text = format!("{} {}", last.text, w.text);
                last.end = w.end;
            }
            _ => out.push(w),
        }
    }
    out
}

/// One clause: units between separators.
struct Clause {
    units: Vec<Unit>,
    sep_before: Option<SepWord>,
    topic: bool,
}

fn split(units: &[Unit]) -> Vec<Clause> {
    let mut clauses = Vec::new();
    let mut current = Vec::new();
    let mut sep_before = None;
    let mut pending_sep: Option<SepWord> = None;
    for unit in units {
        if let Kind::Sep(sep) = unit.kind {
            if !current.is_empty() {
                clauses.push(Clause {
                    units: std::mem::take(&mut current),
                    sep_before,
                    topic: sep == SepWord::Colon,
                });
                pending_sep = None;
            }
            pending_sep = Some(strongest(pending_sep, sep));
            continue;
        }
        // `use the sidewalk instead of the road`: a contrast opens a clause of its own,
        // which it negates (as `, not the road` does).
        if unit.kind == Kind::Neg && CONTRASTS.contains(&unit.text.as_str()) && !current.is_empty() {
            clauses.push(Clause {
                units: std::mem::take(&mut current),
                sep_before,
                topic: false,
            });
            pending_sep = Some(SepWord::Comma);
        }
        // `slow down near the kids slow down near the dogs`: a new verb right after the
        // object of a clause that asked something starts another clause.
        if runs_on(&current, unit) {
            clauses.push(Clause {
                units: std::mem::take(&mut current),
                sep_before,
                topic: false,
            });
            pending_sep = Some(SepWord::And);
        }
        if current.is_empty() {
            sep_before = pending_sep.take();
        }
        current.push(unit.clone());
    }
    if !current.is_empty() {
        clauses.push(Clause {
            units: current,
            sep_before,
            topic: false,
        });
    }
    clauses
}

/// Negations that contrast one object with another (`instead of`, `rather than`).
const CONTRASTS: &[&str] = &["instead of", "rather than"];

/// Of two separators in a row (`, and`), keeps sentence ends, then words over commas.
/// Returns whether `unit` starts a new clause after `current` with no separator between.
fn runs_on(current: &[Unit], unit: &Unit) -> bool {
    let after_object = current
        .iter()
        .rev()
        .find(|u| u.kind != Kind::Glue)
        .is_some_and(|u| matches!(u.kind, Kind::Object(_)));
    let asked = current
        .iter()
        .any(|u| u.kind.is_cue() || matches!(u.kind, Kind::Motion | Kind::Stay | Kind::Keep));
    let verb = match unit.kind {
        Kind::Avoid | Kind::Use | Kind::Stay | Kind::Keep | Kind::Motion | Kind::Approach => true,
        Kind::Speed(_) => unit.text.contains(' '),
        Kind::Neg => matches!(unit.text.as_str(), "not" | "never" | "dnt"),
        _ => false,
    };
    after_object && asked && verb
}

fn strongest(a: Option<SepWord>, b: SepWord) -> SepWord {
    match a {
        Some(s @ (SepWord::Stop | SepWord::Semicolon)) => s,
        Some(_) if matches!(b, SepWord::Stop | SepWord::Semicolon) => b,
        Some(s) if b == SepWord::Comma => s,
        _ => b,
    }
}

/// What one clause says.
#[derive(Debug, Default)]
struct ClauseInfo {
    objects: Vec<(usize, Word)>,
    fields: Fields,
    has_cues: bool,
    dangling_neg: bool,
    subordinate: bool,
    /// Whether it is a condition (`when ...`, `if ...`), not a setting (`in the yard`).
    condition: bool,
    topic: bool,
    side_word: Option<Word>,
    other_word: Option<Word>,
    /// A pronoun standing for an object (`keep them on your left`).
    pronoun: Option<Word>,
    /// Whether it has no verb: only objects, places and sides (`and coaches on the right`).
    verbless: bool,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum CueKind {
    Side(Side),
    Speed(Speed),
    Trav(bool),
    Avoid,
    Use,
    Approach,
}

#[derive(Debug, Clone, Copy)]
struct Cue {
    pos: usize,
    kind: CueKind,
    negated: bool,
    inverted: bool,
}

/// Words before an object that make it a topic, not a listed object (`the thing about`).
const TOPIC_WORDS: &[&str] = &["about", "regarding", "concerning"];

/// Analyses one clause; `alone` says it is the whole sentence.
fn analyse(clause: &Clause, alone: bool) -> Result<ClauseInfo, Problem> {
    let units = &clause.units;
    let mut info = ClauseInfo {
        objects: objects(units),
        // A condition (`when ...`) or a setting (`in the warehouse, ...`): where the rule applies.
        // So is a topic (`the thing about the cellar, ... is that you keep left of the
        // fermenters`): it says where, and shares no values as a listed object would.
        subordinate: units
            .first()
            .is_some_and(|u| matches!(u.kind, Kind::Subordinator | Kind::Locative | Kind::Prep))
            || units
                .iter()
                .take_while(|u| !matches!(u.kind, Kind::Object(_)))
                .any(|u| TOPIC_WORDS.contains(&u.text.as_str())),
        condition: units.first().is_some_and(|u| u.kind == Kind::Subordinator),
        topic: clause.topic,
        pronoun: units.iter().find(|u| u.kind == Kind::Pronoun).map(Word::of),
        verbless: units.iter().all(|u| {
            matches!(
                u.kind,
                Kind::Object(_) | Kind::Det | Kind::Glue | Kind::Side(_) | Kind::Locative | Kind::Prep | Kind::Part
            )
        }),
        ..ClauseInfo::default()
    };
    if info.objects.len() > 1 {
        return Err(Problem::Ambiguous(
            info.objects.iter().map(|(_, w)| w.clone()).collect(),
        ));
    }
    let mut cues = collect_cues(units, alone);
    info.dangling_neg = apply_negations(units, &mut cues);
    move_negation_to_the_side(&mut cues);
    info.has_cues = !cues.is_empty();
    resolve(units, &cues, &mut info)?;
    Ok(info)
}

/// Returns the distinct classes a clause names, in order.
fn objects(units: &[Unit]) -> Vec<(usize, Word)> {
    let mut out: Vec<(usize, Word)> = Vec::new();
    for u in units {
        if let Kind::Object(c) = u.kind {
            if !out.iter().any(|(k, _)| *k == c) {
                out.push((c, Word::of(u)));
            }
        }
    }
    out
}

fn collect_cues(units: &[Unit], alone: bool) -> Vec<Cue> {
    // `on the footpath`, `not on the grass`: a sentence that is only a place says where to move.
    let fragment = alone
        && units
            .iter()
            .find(|u| !matches!(u.kind, Kind::Glue | Kind::Neg | Kind::Det))
            .is_some_and(|u| u.kind == Kind::Locative);
    let moving = fragment
        || units
            .iter()
            .any(|u| matches!(u.kind, Kind::Motion | Kind::Stay | Kind::Keep));
    let mut cues = Vec::new();
    // `no grass.`: a sentence or a clause that is only `no` and an object forbids it
    // (`keep right on the road, no grass`: a prohibition, not a contrast, which `not` makes
    // after another clause).
    let content: Vec<(usize, &Unit)> = units
        .iter()
        .enumerate()
        .filter(|(_, u)| !matches!(u.kind, Kind::Glue | Kind::Det))
        .collect();
    if let [(_, no), (at, object)] = content.as_slice() {
        // A whole sentence of `not` and an object forbids it as well (`not the stairs.`).
        let forbids = no.text == "no" || alone;
        if no.kind == Kind::Neg && forbids && matches!(object.kind, Kind::Object(_)) {
            cues.push(Cue {
                pos: *at,
                kind: CueKind::Use,
                negated: false,
                inverted: false,
            });
        }
    }
    for (pos, unit) in units.iter().enumerate() {
        let kind = match unit.kind {
            Kind::Side(s) => CueKind::Side(s),
            Kind::Speed(s) => CueKind::Speed(s),
            Kind::Trav(t) => CueKind::Trav(t),
            Kind::Avoid => CueKind::Avoid,
            // `keep to the left`: the verb of the side phrase, not a use of the region,
            // so a `not` before it negates the side (`do not keep to the left of the road`).
            Kind::Use if next_content(units, pos).is_some_and(|q| matches!(units[q].kind, Kind::Side(_))) => continue,
            Kind::Use => CueKind::Use,
            Kind::Locative if moving && (introduces_object(units, pos) || stranded(units, pos)) => CueKind::Use,
            Kind::Approach => CueKind::Approach,
            _ => continue,
        };
        let inverted = matches!(kind, CueKind::Side(_)) && (held_before(units, pos) || ego_located(units, pos));
        cues.push(Cue {
            pos,
            kind,
            negated: false,
            inverted,
        });
    }
    cues
}

fn introduces_object(units: &[Unit], pos: usize) -> bool {
    next_content(units, pos)
        .and_then(|q| units.get(q))
        .is_some_and(|u| matches!(u.kind, Kind::Object(_) | Kind::Pronoun))
}

/// Returns whether a preposition ends its clause after an object (`the gravel is fine to
/// drive on`): the object before it is what the robot moves on.
fn stranded(units: &[Unit], pos: usize) -> bool {
    let rest_empty = units
        .get(pos + 1..)
        .is_some_and(|r| r.iter().all(|u| u.kind == Kind::Glue));
    rest_empty
        && units
            .get(..pos)
            .is_some_and(|b| b.iter().any(|u| matches!(u.kind, Kind::Object(_))))
}

/// Returns whether an object held by `keep` / `have` / `leave` / `with` comes before the side at `pos`:
/// `keep the car on your left` says where the car is, so the robot passes on the other side.
fn held_before(units: &[Unit], pos: usize) -> bool {
    (0..pos).any(|h| {
        let holder = units
            .get(h)
            .is_some_and(|u| matches!(u.kind, Kind::Keep | Kind::Holder));
        holder && next_content(units, h).is_some_and(|o| o < pos && introduces_object(units, h))
    })
}

/// Returns whether the side at `pos` says where an object named before it is, in the
/// robot's frame: `your` just before the side (`the cyclists should be kept on your
/// right`, `pass the bench so that it stays on your left`, `pass the bench on your
/// left`). Where the object is on the robot's left, the robot passes on its right. A
/// side with no object before it is the robot's own (`keep to your left`).
fn ego_located(units: &[Unit], pos: usize) -> bool {
    let your = pos
        .checked_sub(1)
        .and_then(|k| units.get(k))
        .is_some_and(|u| u.kind == Kind::Det && super::lexicon::YOUR.contains(&u.text.as_str()));
    your && units
        .get(..pos)
        .is_some_and(|before| before.iter().any(|u| matches!(u.kind, Kind::Object(_) | Kind::Pronoun)))
}

/// Applies each negation to the nearest cue (a following one on ties); returns whether one had no cue.
///
/// `forbidden` / `off limits` come first: with no cue of their own they become one
/// (`traversable no`), which a `not` then negates (`the curtain is not off limits` lets the
/// robot through), as it negates the cue a `forbidden` negated (`it is not forbidden to
/// cross the lawn`).
fn apply_negations(units: &[Unit], cues: &mut Vec<Cue>) -> bool {
    let mut dangling = false;
    let forbids = units.iter().enumerate().filter(|(_, u)| u.kind == Kind::Forbid);
    let negations = units.iter().enumerate().filter(|(_, u)| u.kind == Kind::Neg);
    for (pos, unit) in forbids.chain(negations) {
        let forbid = unit.kind == Kind::Forbid;
        let nearest = (0..cues.len()).min_by_key(|&k| {
            let at = cues.get(k).map_or(usize::MAX, |c| c.pos);
            (at.abs_diff(pos), at < pos)
        });
        match nearest.and_then(|k| cues.get_mut(k)) {
            Some(cue) => cue.negated = !cue.negated,
            None if forbid => cues.push(Cue {
                pos,
                kind: CueKind::Trav(false),
                negated: false,
                inverted: false,
            }),
            None => dangling = true,
        }
    }
    dangling
}

/// Moves a negation of going around, or of going on a place, onto the side it names
/// (convention 3): `never go round the lorries on the right` passes them on the left (it
/// does not drive through them); `don't go down the ramp on the left-hand side` keeps to
/// its right.
fn move_negation_to_the_side(cues: &mut [Cue]) {
    let has_side = cues.iter().any(|c| matches!(c.kind, CueKind::Side(_)));
    let moved = |c: &Cue| matches!(c.kind, CueKind::Avoid | CueKind::Use) && c.negated;
    if !has_side || !cues.iter().any(moved) {
        return;
    }
    for cue in cues.iter_mut() {
        match cue.kind {
            CueKind::Avoid | CueKind::Use => cue.negated = false,
            CueKind::Side(_) => cue.negated = !cue.negated,
            _ => {}
        }
    }
}

fn resolve(units: &[Unit], cues: &[Cue], info: &mut ClauseInfo) -> Result<(), Problem> {
    let has_side = cues.iter().any(|c| matches!(c.kind, CueKind::Side(_)));
    let avoid = cues
        .iter()
        .find(|c| c.kind == CueKind::Avoid && !c.negated)
        .map(|c| c.pos);
    for cue in cues {
        let word = units.get(cue.pos).map(Word::of).unwrap_or(Word {
            text: String::new(),
            start: 0,
            end: 0,
        });
        let fields = cue_fields(units, cue, has_side, avoid).ok_or_else(|| Problem::NoOpposite(word.clone()))?;
        if fields.side.is_some() {
            info.side_word.get_or_insert(word.clone());
        } else {
            info.other_word.get_or_insert(word);
        }
        info.fields
            .merge(&fields)
            .map_err(|clash| Problem::Conflict(None, clash))?;
    }
    Ok(())
}

/// Returns the values one cue gives, or `None` for a negated value with no single opposite.
fn cue_fields(units: &[Unit], cue: &Cue, has_side: bool, avoid: Option<usize>) -> Option<Fields> {
    let mut f = Fields::default();
    match cue.kind {
        CueKind::Side(s) => {
            let mut side = if cue.inverted { flip(s).unwrap_or(s) } else { s };
            if avoid.is_some_and(|a| a < cue.pos && only_determiners(units, a + 1, cue.pos)) {
                side = flip(side)?;
            }
            f.side = Some(if cue.negated { flip(side)? } else { side });
        }
        CueKind::Speed(s) => f.speed = Some(if cue.negated { negate_speed(s)? } else { s }),
        CueKind::Trav(t) => f.trav = Some(t != cue.negated),
        CueKind::Avoid if cue.negated => f.trav = Some(true),
        CueKind::Avoid => {
            f.trav = (!has_side).then_some(false);
            f.around = !has_side;
        }
        CueKind::Use if !cue.negated => f.weak_use = true,
        CueKind::Use | CueKind::Approach => f.trav = cue.negated.then_some(false),
    }
    Some(f)
}

/// Returns whether the units in `from..to` are all determiners (`avoid the left side`).
fn only_determiners(units: &[Unit], from: usize, to: usize) -> bool {
    (from..to).all(|k| units.get(k).is_some_and(|u| u.kind == Kind::Det))
}

/// A run of objects that share what is said about them.
struct Group {
    objects: Vec<usize>,
    fields: Fields,
    subordinate: bool,
}

#[derive(Default)]
struct Assembly {
    rules: Vec<(usize, Fields, Word)>,
    groups: Vec<Group>,
    pending: Fields,
    side_word: Option<Word>,
    other_word: Option<Word>,
    problems: Vec<Problem>,
    /// Objects named only to say where a rule applies (`when you see a van`, `in the warehouse`).
    settings: Vec<usize>,
    /// The regions the sentence names.
    regions: Vec<usize>,
}

impl Assembly {
    fn apply(&mut self, class: usize, fields: &Fields, word: &Word) {
        match self.rules.iter_mut().find(|(c, _, _)| *c == class) {
            Some((_, existing, _)) => {
                if let Err(clash) = existing.merge(fields) {
                    self.problems.push(Problem::Conflict(Some(class), clash));
                }
            }
            None => self.rules.push((class, *fields, word.clone())),
        }
    }

    fn word_of(&self, class: usize) -> Word {
        let found = self
            .rules
            .iter()
            .find(|(c, _, _)| *c == class)
            .map(|(_, _, w)| w.clone());
        found.unwrap_or(Word {
            text: String::new(),
            start: 0,
            end: 0,
        })
    }

    fn apply_all(&mut self, classes: &[usize], fields: &Fields) {
        for &c in classes {
            let word = self.word_of(c);
            self.apply(c, fields, &word);
        }
    }

    fn take_pending(&mut self, fields: &Fields) -> Fields {
        let mut merged = std::mem::take(&mut self.pending);
        if let Err(clash) = merged.merge(fields) {
            self.problems.push(Problem::Conflict(None, clash));
        }
        merged
    }

    fn clause(&mut self, sep: Option<SepWord>, info: ClauseInfo) {
        if let (Some(word), true, true) = (&info.pronoun, info.objects.is_empty(), self.groups.is_empty()) {
            self.problems.push(Problem::Vague(word.clone()));
            return;
        }
        if info.side_word.is_some() && self.side_word.is_none() {
            self.side_word.clone_from(&info.side_word);
        }
        if info.other_word.is_some() && self.other_word.is_none() {
            self.other_word.clone_from(&info.other_word);
        }
        for (c, w) in &info.objects {
            self.apply(*c, &Fields::default(), w);
        }
        let classes: Vec<usize> = info.objects.iter().map(|(c, _)| *c).collect();
        match (classes.is_empty(), info.has_cues) {
            (false, true) => self.object_and_cues(sep, classes, &info),
            (false, false) => self.object_only(classes, &info),
            (true, true) => self.cues_only(&info.fields),
            (true, false) => {}
        }
    }

    fn object_and_cues(&mut self, sep: Option<SepWord>, mut classes: Vec<usize>, info: &ClauseInfo) {
        let fields = self.take_pending(&info.fields);
        if self.way_round_for_the_list(sep, &classes, &fields, info) {
            return;
        }
        let coordinated = matches!(sep, Some(SepWord::And | SepWord::Or | SepWord::Comma));
        if let Some(last) = self.groups.last() {
            if last.fields.is_empty() && !last.subordinate && coordinated {
                let mut joined = last.objects.clone();
                joined.append(&mut classes);
                classes = joined;
            }
        }
        self.apply_all(&classes, &fields);
        self.groups.push(Group {
            objects: classes,
            fields,
            subordinate: info.subordinate,
        });
    }

    /// Reads a side after a list that was gone round as the way round for the whole list
    /// (convention 3), as it is after one object: `go round vintage cars and coaches on the
    /// right` passes both on the right. Only when the clause with the side has no verb of
    /// its own (`go round the bins and pass the kids on the right` keeps the bins apart).
    fn way_round_for_the_list(
        &mut self,
        sep: Option<SepWord>,
        classes: &[usize],
        fields: &Fields,
        info: &ClauseInfo,
    ) -> bool {
        let Some(last) = self.groups.last() else { return false };
        let around_only = last.fields.around && last.fields.side.is_none() && last.fields.speed.is_none();
        let side_only = fields.side.is_some() && fields.speed.is_none() && fields.trav.is_none();
        let listed = matches!(sep, Some(SepWord::And | SepWord::Or)) && !last.subordinate;
        // `keep off the lawn and the flower beds on the right`: a side on a region is the part
        // kept to, so a list with one is not read so.
        let region = last.objects.iter().chain(classes).any(|c| self.regions.contains(c));
        if !(around_only && side_only && listed && info.verbless) || region {
            return false;
        }
        let mut objects = last.objects.clone();
        objects.extend_from_slice(classes);
        self.apply_all(&objects, fields);
        if let Some(group) = self.groups.last_mut() {
            if let Err(clash) = group.fields.merge(fields) {
                self.problems.push(Problem::Conflict(None, clash));
            }
            group.objects = objects;
        }
        true
    }

    fn object_only(&mut self, classes: Vec<usize>, info: &ClauseInfo) {
        let last_fields = self.groups.last().map(|g| g.fields).filter(|f| !f.is_empty());
        if info.dangling_neg {
            // With nothing to negate the objects stay without values, and `finish` reports them.
            if let Some(negated) = last_fields.and_then(|f| f.negated()) {
                self.apply_all(&classes, &negated);
                self.groups.push(Group {
                    objects: classes,
                    fields: negated,
                    subordinate: info.subordinate,
                });
            }
            return;
        }
        // A condition's object (`... . When there is a cart, slow down`) opens a rule of its
        // own: it shares no values of the clause before it, as a listed object does.
        if let (Some(fields), false, false) = (last_fields, info.topic, info.condition) {
            self.apply_all(&classes, &fields);
            if let Some(group) = self.groups.last_mut() {
                group.objects.extend(classes);
            }
            return;
        }
        let fields = self.take_pending(&Fields::default());
        self.apply_all(&classes, &fields);
        if info.subordinate {
            self.settings.extend(classes.iter().copied());
        }
        self.groups.push(Group {
            objects: classes,
            fields,
            subordinate: info.subordinate,
        });
    }

    fn cues_only(&mut self, fields: &Fields) {
        let Some(group) = self.groups.last_mut() else {
            if let Err(clash) = self.pending.merge(fields) {
                self.problems.push(Problem::Conflict(None, clash));
            }
            return;
        };
        if let Err(clash) = group.fields.merge(fields) {
            self.problems.push(Problem::Conflict(None, clash));
        }
        let classes = group.objects.clone();
        self.apply_all(&classes, fields);
    }

    fn finish(mut self) -> Result<Vec<Rule>, Vec<Problem>> {
        let mut rules = Vec::new();
        let mut empty = Vec::new();
        let taken = std::mem::take(&mut self.rules);
        let said = |f: &Fields| !f.is_empty();
        // A setting that got no values only said where the other rules apply.
        let has_other = taken.iter().any(|(_, f, _)| said(f));
        for (class, mut fields, word) in taken {
            if has_other && !said(&fields) && self.settings.contains(&class) {
                continue;
            }
            if fields.weak_use && fields.side.is_none() && fields.speed.is_none() && fields.trav.is_none() {
                fields.trav = Some(true);
            }
            fields.weak_use = false;
            if fields.is_empty() {
                empty.push(word);
            }
            rules.push(Rule {
                class: Some(class),
                fields,
            });
        }
        if !empty.is_empty() {
            self.problems.push(Problem::NoConstraint(empty));
        }
        if self.problems.is_empty() {
            Ok(rules)
        } else {
            Err(self.problems)
        }
    }

    /// Checks that what was said with no object can be a robot-wide rule (speed only).
    fn robot_rule(&mut self) -> Result<(), Vec<Problem>> {
        let none = || Word {
            text: String::new(),
            start: 0,
            end: 0,
        };
        let p = self.pending;
        if p.side.is_some() {
            return Err(vec![Problem::NoReferent(self.side_word.clone().unwrap_or_else(none))]);
        }
        if p.trav.is_some() || p.speed.is_none() {
            return Err(vec![Problem::NoObject(self.other_word.clone().unwrap_or_else(none))]);
        }
        if !self.problems.is_empty() {
            return Err(std::mem::take(&mut self.problems));
        }
        Ok(())
    }
}

fn assemble(infos: Vec<(Option<SepWord>, ClauseInfo)>, regions: Vec<usize>) -> Result<Vec<Rule>, Vec<Problem>> {
    let mut assembly = Assembly {
        regions,
        ..Assembly::default()
    };
    for (sep, info) in infos {
        assembly.clause(sep, info);
    }
    if assembly.rules.is_empty() {
        if !assembly.problems.is_empty() {
            return Err(assembly.problems);
        }
        assembly.robot_rule()?;
        let speed = assembly.pending.speed;
        return Ok(vec![Rule {
            class: None,
            fields: Fields {
                speed,
                ..Fields::default()
            },
        }]);
    }
    assembly.finish()
}
