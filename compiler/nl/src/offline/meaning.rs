//! From units to rules: screening, clause splitting, cues, negation and assembly.
//!
//! A sentence is first screened as a whole (aimed at the tool, unsupported behaviour,
//! not a constraint, unknown words). It is then split into clauses; each clause yields
//! the objects it names and the constraint values its cues give, with every negation
//! applied to the nearest cue. Assembly attaches clauses without an object to the
//! object just named, gives object-only clauses the values of the clause before them,
//! and merges everything said about one object into one rule.

use super::lexicon::{Kind, Lexicon, SepWord, Side, Speed, Unit};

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
        self.side = pick("side", self.side, other.side, Side::word)?;
        self.speed = pick("speed", self.speed, other.speed, Speed::word)?;
        self.trav = pick("traversable", self.trav, other.trav, |t| {
            vocab::Traversable::from_bool(t).word()
        })?;
        self.weak_use |= other.weak_use;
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
fn negate_speed(s: Speed) -> Option<Speed> {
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
    let units = refine(units, lex);
    if let Some(problem) = screen(&units) {
        return Err(vec![problem]);
    }
    let clauses = split(&units);
    let mut infos = Vec::new();
    let mut problems = Vec::new();
    let alone = clauses.len() == 1;
    for clause in &clauses {
        match analyse(clause, alone) {
            Ok(info) => infos.push((clause.sep_before, info)),
            Err(p) => problems.push(p),
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    assemble(infos)
}

/// Reads `go to the right` as motion, and `follow` as using a region or as unsupported;
/// a demonstrative with no noun after it (`near those`) and a lone generic noun after a
/// preposition (`near the other robots`) as a pronoun; a goal word after
/// `is` as an adjective (`the gate is open`), and one inside a condition (`when you get to
/// the lobby`) as a situation no rule can express.
fn refine(units: &[Unit], lex: &Lexicon) -> Vec<Unit> {
    let mut out = units.to_vec();
    drop_reasons(&mut out);
    carrying_is_a_task(&mut out);
    not_leaving_is_staying(&mut out, lex);
    drop_destinations(&mut out);
    let mut condition = Condition::default();
    // What the units before say, as reread: kept as the loop goes instead of searched back.
    let mut content_before = None;
    let mut after_never = false;
    for p in 0..out.len() {
        let around = Around {
            next: next_content(&out, p).and_then(|q| out.get(q)).map(|u| u.kind),
            after: out.get(p + 1).map(|u| u.kind),
            before: p.checked_sub(1).and_then(|q| out.get(q)).map(|u| u.kind),
            content_before,
            // Rereading changes kinds only, so the texts are the input's.
            next_text: units.get(p + 1).map_or("", |u| u.text.as_str()),
            after_never,
        };
        let unit = &mut out[p];
        let described = condition.describes(unit);
        condition.see(unit);
        if described {
            unit.kind = Kind::Glue;
        } else if let Some(kind) = reread(unit, &around, condition, lex) {
            unit.kind = kind;
        }
        if unit.kind != Kind::Det {
            content_before = Some(unit.kind);
        }
        if unit.kind != Kind::Glue {
            after_never = unit.kind == Kind::Neg && unit.text == "never";
        }
    }
    out
}

/// Reads `don't leave the pavement` as staying on it: `not` and `leave` before a region
/// with no side after it (`don't leave the cones on your left` holds the cones on a side).
fn not_leaving_is_staying(units: &mut [Unit], lex: &Lexicon) {
    for p in 1..units.len() {
        let leave = units
            .get(p)
            .is_some_and(|u| u.kind == Kind::Holder && lex.lemma(&u.text) == "leave");
        let neg = (0..p)
            .rev()
            .find(|&q| units.get(q).is_some_and(|u| u.kind != Kind::Glue))
            .filter(|&q| units.get(q).is_some_and(|u| u.kind == Kind::Neg));
        let rest: Vec<&Unit> = units
            .get(p + 1..)
            .unwrap_or(&[])
            .iter()
            .take_while(|u| !matches!(u.kind, Kind::Sep(_)))
            .collect();
        let region = rest
            .iter()
            .find(|u| u.kind != Kind::Det)
            .is_some_and(|u| matches!(u.kind, Kind::Object(c) if lex.is_region(c)));
        let sided = rest.iter().any(|u| matches!(u.kind, Kind::Side(_)));
        if let (true, Some(q), true, false) = (leave, neg, region, sided) {
            if let Some(u) = units.get_mut(q) {
                u.kind = Kind::Glue;
            }
            if let Some(u) = units.get_mut(p) {
                u.kind = Kind::Use;
            }
        }
    }
}

/// Reads `take the crates to dock 3` as a task: `take` with `to` and a place after its object.
fn carrying_is_a_task(units: &mut [Unit]) {
    for p in 0..units.len() {
        let take = units
            .get(p)
            .is_some_and(|u| u.kind == Kind::Use && matches!(u.text.as_str(), "take" | "took" | "taking" | "takes"));
        if !take {
            continue;
        }
        let rest = units.get(p + 1..).unwrap_or(&[]);
        let clause = rest.iter().take_while(|u| !matches!(u.kind, Kind::Sep(_)));
        let mut seen_object = false;
        let mut to_place = false;
        let mut words = clause.peekable();
        while let Some(u) = words.next() {
            seen_object |= matches!(u.kind, Kind::Object(_));
            if seen_object && u.text == "to" {
                let next = words.find(|n| n.kind != Kind::Det);
                to_place = next.is_some_and(|n| matches!(n.kind, Kind::Object(_) | Kind::Unknown));
                break;
            }
        }
        if to_place {
            if let Some(u) = units.get_mut(p) {
                u.kind = Kind::Goal;
            }
        }
    }
}

/// Makes glue of where a way leads (`go through the strip curtain into the cold room`):
/// `into` right after an object, and the object after it.
fn drop_destinations(units: &mut [Unit]) {
    let mut p = 1;
    while p < units.len() {
        let after_object = units.get(p - 1).is_some_and(|u| matches!(u.kind, Kind::Object(_)));
        let into = units
            .get(p)
            .is_some_and(|u| u.kind == Kind::Locative && u.text == "into");
        if !(after_object && into) {
            p += 1;
            continue;
        }
        let end = (p + 1..units.len())
            .find(|&q| units.get(q).is_some_and(|u| matches!(u.kind, Kind::Object(_))))
            .filter(|&q| {
                units
                    .get(p + 1..q)
                    .is_some_and(|s| s.iter().all(|u| u.kind == Kind::Det))
            });
        let Some(end) = end else {
            p += 1;
            continue;
        };
        for u in units.iter_mut().take(end + 1).skip(p) {
            u.kind = Kind::Glue;
        }
        p = end + 1;
    }
}

/// Words that open a reason (`because they spook easily`).
const BECAUSE: &[&str] = &["because", "since", "cos", "coz", "cuz", "cause", "as"];

/// Subjects of a reason (`it is wider there`, `they are rubber`, `i have just planted them`).
const REASON_SUBJECTS: &[&str] = &[
    "it",
    "they",
    "that",
    "this",
    "i",
    "we",
    "he",
    "she",
    "nobody",
    "everyone",
    "everybody",
];

/// Returns whether a unit of this kind asks something of the robot, so its clause is no
/// reason (`have` alone is an auxiliary there: `they've just been seeded`; holding an
/// object asks for a side).
fn asks(kind: Kind) -> bool {
    matches!(
        kind,
        Kind::Side(_)
            | Kind::Speed(_)
            | Kind::Trav(_)
            | Kind::Avoid
            | Kind::Use
            | Kind::Approach
            | Kind::Forbid
            | Kind::Keep
            | Kind::Stay
            | Kind::Follow
            | Kind::Unsupported
            | Kind::Situation
            | Kind::ToolVerb
            | Kind::ToolNoun
            | Kind::ToolPhrase
            | Kind::Quantifier
            | Kind::Class(_)
            | Kind::Subordinator
            | Kind::ScopeCue
    )
}

/// Makes glue of the reasons a sentence gives beside its rules (`keep right on the
/// driveway, it's wider there`; `go slow past the horses because they spook easily`): a
/// stretch that opens with `because` / `since`, or with a subject such as `it` / `they` /
/// `i`, and asks nothing of the robot. One that names an object is a reason only after a
/// stretch that asks something, with `it` / `that` / `this` as its subject (`it's quieter
/// for the patients`); `they` and `there` point at objects (`there are cyclists coming`).
fn drop_reasons(units: &mut [Unit]) {
    let mut spans: Vec<(usize, usize)> = Vec::new();
    let mut start = 0;
    for (k, u) in units.iter().enumerate() {
        let breaks = matches!(u.kind, Kind::Sep(_)) || (k > start && BECAUSE.contains(&u.text.as_str()));
        if breaks {
            if k > start {
                spans.push((start, k));
            }
            start = if matches!(u.kind, Kind::Sep(_)) { k + 1 } else { k };
        }
    }
    if units.len() > start {
        spans.push((start, units.len()));
    }
    let asking = |&(a, b): &(usize, usize)| units.get(a..b).is_some_and(|s| s.iter().any(|u| asks(u.kind)));
    // A stretch with a rule: a cue, or a motion (`do not go on the lawns`).
    let ruling = |&(a, b): &(usize, usize)| {
        units.get(a..b).is_some_and(|s| {
            s.iter()
                .any(|u| u.kind.is_cue() || matches!(u.kind, Kind::Motion | Kind::Keep | Kind::Stay))
        })
    };
    let reasons: Vec<(usize, usize)> = spans
        .iter()
        .enumerate()
        .filter(|(i, span)| {
            let Some(words) = units.get(span.0..span.1) else {
                return false;
            };
            let Some(first) = words.first() else { return false };
            let opened = BECAUSE.contains(&first.text.as_str()) && first.kind != Kind::Subordinator
                || (first.text == "as" && words.get(1).is_some_and(|n| REASON_SUBJECTS.contains(&n.text.as_str())));
            let subject = REASON_SUBJECTS.contains(&first.text.as_str());
            let names = words.iter().any(|u| matches!(u.kind, Kind::Object(_)));
            let after_ask = spans.get(..*i).is_some_and(|before| before.iter().any(ruling));
            let pointing = matches!(first.text.as_str(), "it" | "that" | "this");
            (opened || subject)
                && !asking(span)
                && spans.iter().any(|s| s != *span && ruling(s))
                && (!names || (after_ask && pointing && !opened))
        })
        .map(|(_, span)| *span)
        .collect();
    for (a, b) in reasons {
        for u in units.iter_mut().take(b).skip(a) {
            u.kind = Kind::Glue;
        }
    }
}

/// Where a unit stands in a condition (`when ...` up to the next separator).
#[derive(Debug, Clone, Copy, Default)]
struct Condition {
    inside: bool,
    /// The condition has named its object.
    object: bool,
    /// The robot is the condition's subject (`when you see ...`, `when passing ...`).
    robot: bool,
    /// The rest of the condition says what its object does or is (`if a peacock crosses
    /// the path`, `when you see a child crossing the road`).
    describing: bool,
    /// The unit before was the condition's object.
    after_object: bool,
}

impl Condition {
    fn see(&mut self, unit: &Unit) {
        let after_object = std::mem::take(&mut self.after_object);
        match unit.kind {
            Kind::Subordinator => {
                *self = Condition {
                    inside: true,
                    ..Condition::default()
                }
            }
            Kind::Sep(_) => *self = Condition::default(),
            Kind::Object(_) if self.inside && !self.object => {
                self.object = true;
                self.after_object = true;
                // `whenever a jogger comes by`: an object before any verb is the subject.
                self.describing = !self.robot;
            }
            // `hit the pigeons if they don't move`: a pronoun before any verb is the subject.
            Kind::Pronoun if self.inside && !self.object && !self.robot => {
                self.describing = true;
            }
            // `when the gate is open you can drive through it`: the robot as a subject
            // again starts the main clause.
            _ if self.object && ROBOT.contains(&unit.text.as_str()) => *self = Condition::default(),
            // `when you see a child crossing the road`: a participle after the object.
            _ if self.inside && after_object && unit.text.ends_with("ing") => self.describing = true,
            // `when you see`, `if u spot`, `when passing`: the robot does something first
            // (`there are`, `the`, `is` say nothing of who).
            k if self.inside && !self.object && !matches!(k, Kind::Det | Kind::Copula) && unit.text != "there" => {
                self.robot = true;
            }
            _ => {}
        }
    }

    /// Returns whether a unit only tells what the condition's object does, so it says
    /// nothing of the rule: everything but a speed, a scope cue and what ends the
    /// condition.
    fn describes(&self, unit: &Unit) -> bool {
        let participle = self.after_object && unit.text.ends_with("ing");
        (self.describing || participle)
            && !ROBOT.contains(&unit.text.as_str())
            && !matches!(
                unit.kind,
                Kind::Sep(_) | Kind::Speed(_) | Kind::Subordinator | Kind::ScopeCue | Kind::Situation
            )
    }
}

/// Words for the robot as a subject (`you`, and `u` as typed).
const ROBOT: &[&str] = &["you", "u"];

/// The kinds of a unit's neighbours: the next content unit, the next and the previous unit.
struct Around<'a> {
    next: Option<Kind>,
    after: Option<Kind>,
    before: Option<Kind>,
    /// The previous unit that is not a determiner.
    content_before: Option<Kind>,
    /// The text of the next unit.
    next_text: &'a str,
    /// The previous unit that is not glue is `never`.
    after_never: bool,
}

/// Prepositions of the way that `right` may stress (`right over`, `right past`).
const INTENSIFIED: &[&str] = &["over", "across", "into", "onto", "past", "by", "under"];

/// Returns whether a unit of this kind is a verb that carries or introduces a cue.
fn cue_verb(kind: Kind) -> bool {
    matches!(
        kind,
        Kind::Motion | Kind::Use | Kind::Approach | Kind::Stay | Kind::Keep | Kind::Trav(_) | Kind::Speed(_)
    )
}

/// Returns the meaning a unit has in its place, when that differs from the lexicon's.
fn reread(unit: &Unit, around: &Around<'_>, condition: Condition, lex: &Lexicon) -> Option<Kind> {
    let after_object = matches!(around.before, Some(Kind::Object(_)));
    match unit.kind {
        // `whenever a bed is being wheeled past`: what the condition's object does only
        // says where the rule applies, which the object's box already does.
        Kind::Unknown if condition.object && !after_object => Some(Kind::Glue),
        // `there are children playing`: a participle after an object describes it.
        Kind::Goal if after_object && unit.text.ends_with("ing") => Some(Kind::Det),
        Kind::Det if DEMONSTRATIVES.contains(&unit.text.as_str()) && !before_noun(around.after) => Some(Kind::Pronoun),
        // `near the other robots`, `around that area`: a noun of no object of its own where
        // an object belongs says no more than `it` (a robot-wide rule would be a guess).
        Kind::Generic if matches!(around.content_before, Some(Kind::Prep | Kind::Avoid | Kind::Approach)) => {
            Some(Kind::Pronoun)
        }
        Kind::Goal if around.before == Some(Kind::Copula) => Some(Kind::Det),
        // `when a passenger is crossing`: a name in `-ing` after `is` is the verb it looks like.
        Kind::Object(_) if around.before == Some(Kind::Copula) && unit.text.ends_with("ing") => Some(Kind::Glue),
        // `when you come to the ramp`: arriving at a class of the ontology, a feature of
        // the way, says where the rule applies; any other place (`the lobby`) is a goal.
        Kind::Goal if condition.inside && matches!(around.next, Some(Kind::Object(c)) if c < lex.class_count()) => {
            Some(Kind::Glue)
        }
        Kind::Goal if condition.inside => Some(Kind::Situation),
        Kind::Goal if unit.text.ends_with(" to") && matches!(around.next, Some(Kind::Side(_))) => Some(Kind::Motion),
        Kind::Follow if matches!(around.next, Some(Kind::Object(c)) if lex.is_region(c)) => Some(Kind::Use),
        // `走人行道`, `walk the footpath`: a motion straight onto a region uses it (going
        // by, `pass the crossing`, does not).
        Kind::Motion
            if matches!(around.next, Some(Kind::Object(c)) if lex.is_region(c))
                && !GOING_BY.contains(&lex.lemma(&unit.text).as_str()) =>
        {
            Some(Kind::Use)
        }
        // `follow the left edge of the path`: following a side is keeping to it.
        Kind::Follow if matches!(around.next, Some(Kind::Side(_))) => Some(Kind::Stay),
        // `keep right on the sidewalk while avoiding the puddles`: `while` before a cue in
        // `-ing` adds a constraint; a condition it is only after a motion (`while passing`).
        Kind::Subordinator
            if matches!(unit.text.as_str(), "while" | "whilst")
                && around.next_text.ends_with("ing")
                && around
                    .after
                    .is_some_and(|k| k == Kind::Avoid || (cue_verb(k) && k != Kind::Motion)) =>
        {
            Some(Kind::Sep(SepWord::And))
        }
        // `avoid passing the truck on the right`: avoiding a doing is not doing it.
        Kind::Avoid
            if unit.text == "avoid" && around.after.is_some_and(cue_verb) && around.next_text.ends_with("ing") =>
        {
            Some(Kind::Neg)
        }
        // `never, ever drive on the grass`: a comma after `never` does not end its clause.
        Kind::Sep(SepWord::Comma) if around.after_never => Some(Kind::Glue),
        // `drive right over the doormat`, `go right past the bench`: after a motion and
        // before a preposition of the way, `right` only stresses it (`keep right over the
        // bridge` is a side: the verb is `keep`).
        Kind::Side(Side::Right)
            if unit.text == "right"
                && around.before == Some(Kind::Motion)
                && INTENSIFIED.contains(&around.next_text) =>
        {
            Some(Kind::Glue)
        }
        // `stay on the footpath and off the grass`: the verb of `off` is the clause's before.
        Kind::Unknown
            if unit.text == "off" && matches!(around.before, Some(Kind::Sep(_))) && before_noun(around.after) =>
        {
            Some(Kind::Avoid)
        }
        // `hug the left wall of the corridor`, `the right lane of the road`: an object
        // between a side and `of` is a part of what follows.
        Kind::Object(_) if matches!(around.before, Some(Kind::Side(_))) && around.next_text == "of" => Some(Kind::Part),
        // `Right, so keep left`, `Look, ...`: a word opening the sentence before a comma
        // only gets attention.
        Kind::Side(Side::Right) | Kind::Goal
            if around.before.is_none()
                && matches!(around.after, Some(Kind::Sep(SepWord::Comma)))
                && OPENERS.contains(&unit.text.as_str()) =>
        {
            Some(Kind::Glue)
        }
        Kind::Follow => Some(Kind::Unsupported),
        _ => None,
    }
}

/// Motions that go by an object rather than over it.
const GOING_BY: &[&str] = &["pass", "overtake", "circle", "skirt", "cut", "veer", "steer", "pull"];

/// Words that open a sentence only to get attention (`Right, ...`, `Look, ...`).
const OPENERS: &[&str] = &["right", "look", "listen"];

/// Determiners that stand for an object when no noun follows (`ease off near those`).
const DEMONSTRATIVES: &[&str] = &["this", "that", "these", "those"];

/// Returns whether a unit of this kind continues a noun phrase.
fn before_noun(kind: Option<Kind>) -> bool {
    matches!(
        kind,
        Some(Kind::Object(_) | Kind::Unknown | Kind::Det | Kind::Generic | Kind::Class(_) | Kind::Part | Kind::Side(_))
    )
}

/// Returns the index of the first unit after `p` that is not a determiner.
fn next_content(units: &[Unit], p: usize) -> Option<usize> {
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
    if has(Kind::ToolPhrase) || (tool_verb && has(Kind::ToolNoun)) || wholesale {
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
    topic: bool,
    side_word: Option<Word>,
    other_word: Option<Word>,
    /// A pronoun standing for an object (`keep them on your left`).
    pronoun: Option<Word>,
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

/// Analyses one clause; `alone` says it is the whole sentence.
fn analyse(clause: &Clause, alone: bool) -> Result<ClauseInfo, Problem> {
    let units = &clause.units;
    let mut info = ClauseInfo {
        objects: objects(units),
        // A condition (`when ...`) or a setting (`in the warehouse, ...`): where the rule applies.
        subordinate: units
            .first()
            .is_some_and(|u| matches!(u.kind, Kind::Subordinator | Kind::Locative | Kind::Prep)),
        topic: clause.topic,
        pronoun: units.iter().find(|u| u.kind == Kind::Pronoun).map(Word::of),
        ..ClauseInfo::default()
    };
    if info.objects.len() > 1 {
        return Err(Problem::Ambiguous(
            info.objects.iter().map(|(_, w)| w.clone()).collect(),
        ));
    }
    let mut cues = collect_cues(units, alone);
    info.dangling_neg = apply_negations(units, &mut cues);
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
    // `no grass.`: a sentence that is only `no` and an object forbids it.
    let content: Vec<(usize, &Unit)> = units
        .iter()
        .enumerate()
        .filter(|(_, u)| !matches!(u.kind, Kind::Glue | Kind::Det))
        .collect();
    if let [(_, no), (at, object)] = content.as_slice() {
        if alone && no.kind == Kind::Neg && no.text == "no" && matches!(object.kind, Kind::Object(_)) {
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
        .is_some_and(|u| u.kind == Kind::Det && u.text == "your");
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
        CueKind::Avoid => f.trav = (!has_side).then_some(false),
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
        if let (Some(fields), false) = (last_fields, info.topic) {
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

fn assemble(infos: Vec<(Option<SepWord>, ClauseInfo)>) -> Result<Vec<Rule>, Vec<Problem>> {
    let mut assembly = Assembly::default();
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
