//! Rereading: the meaning each unit has in its place, when that differs from the
//! lexicon's, before the sentence is screened and split into clauses.
//!
//! Whole-sentence passes first: a preamble before a `but` (`I know it's not your fault,
//! but ...`), reasons given beside a rule (`it's wider there`), asides (`, which there
//! usually is,`),
//! carrying something somewhere (a task), not leaving a region (staying on it), and where
//! a way leads (`into the cold room`). Then each unit in turn, with what stands around it
//! and where it stands in a condition (`when ...`): the condition's object is the first it
//! names, and what that object does is not read.

use super::lexicon::{Kind, Lexicon, SepWord, Side, Unit};
use super::meaning::next_content;
use super::nouns::REPORTING;

/// Reads `go to the right` as motion, and `follow` as using a region or as unsupported;
/// a demonstrative with no noun after it (`near those`) and a lone generic noun after a
/// preposition (`near the other robots`) as a pronoun; a goal word after
/// `is` as an adjective (`the gate is open`), and one inside a condition (`when you get to
/// the lobby`) as a situation no rule can express.
pub(super) fn refine(units: &[Unit], lex: &Lexicon) -> Vec<Unit> {
    let mut out = units.to_vec();
    if retracted_by_tag(&out) {
        for u in &mut out {
            u.kind = Kind::Glue;
        }
    }
    split_run_on_descriptions(&mut out);
    // The loop below reads the texts of the split sentence.
    let split = out.clone();
    impersonal_conditions(&mut out);
    drop_retracted(&mut out);
    drop_reported(&mut out);
    drop_discourse_opener(&mut out);
    drop_preamble(&mut out, lex);
    drop_warnings(&mut out);
    drop_reasons(&mut out, lex);
    drop_asides(&mut out);
    drop_address(&mut out);
    drop_opening_address(&mut out, lex);
    drop_apposed_names(&mut out, lex);
    predicates_describe(&mut out, lex);
    emphatic_no(&mut out);
    drop_heading(&mut out, lex);
    carrying_is_a_task(&mut out);
    not_leaving_is_staying(&mut out, lex);
    letting_is_holding(&mut out);
    being_is_staying(&mut out, lex);
    drop_destinations(&mut out);
    drop_purposes(&mut out);
    let mut condition = Condition::default();
    // What the units before say, as reread: kept as the loop goes instead of searched back.
    let mut content_before = None;
    let mut given = false;
    let mut after_never = false;
    let mut negated = false;
    for p in 0..out.len() {
        let around = Around {
            next: next_content(&out, p).and_then(|q| out.get(q)).map(|u| u.kind),
            after: out.get(p + 1).map(|u| u.kind),
            before: p.checked_sub(1).and_then(|q| out.get(q)).map(|u| u.kind),
            content_before,
            given,
            // Rereading after the split changes kinds only, so the texts are the split's.
            next_text: split.get(p + 1).map_or("", |u| u.text.as_str()),
            after_never,
            negated,
        };
        let unit = &mut out[p];
        // `if you meet a cyclist on the footpath`, `when you see a porter with a bed`: a
        // place or a `with` right after the condition's object says where it is or what it
        // has (`when passing the car on the left` keeps its side).
        if condition.after_object
            && matches!(unit.kind, Kind::Locative | Kind::Prep | Kind::Holder)
            && !matches!(around.next, Some(Kind::Side(_)))
        {
            condition.describing = true;
        }
        // `if a cyclist is coming and they're going fast, keep them on your left`: `and`
        // and a pronoun inside a condition that has named its object go on describing it.
        if unit.kind == Kind::Sep(SepWord::And)
            && condition.object
            && matches!(around.next_text, "they" | "it" | "he" | "she")
        {
            unit.kind = Kind::Glue;
            condition.chained = true;
        }
        let described = condition.describes(unit);
        condition.see(unit);
        if described {
            unit.kind = Kind::Glue;
        } else if let Some(kind) = reread(unit, &around, condition, lex) {
            unit.kind = kind;
        }
        if unit.kind != Kind::Det {
            content_before = Some(unit.kind);
            given = super::nouns::GIVE.contains(&unit.text.as_str());
        }
        if unit.kind != Kind::Glue {
            after_never = unit.kind == Kind::Neg && unit.text == "never";
        }
        if !matches!(unit.kind, Kind::Glue | Kind::Motion | Kind::Det) {
            negated = unit.kind == Kind::Neg;
        }
    }
    out
}

/// Returns the index of the first separator at or after `from` (the end of its
/// stretch), or the sentence's length.
fn stretch_end(units: &[Unit], from: usize) -> usize {
    (from..units.len())
        .find(|&q| units.get(q).is_some_and(|u| matches!(u.kind, Kind::Sep(_))))
        .unwrap_or(units.len())
}

/// Makes glue of an aside after a comma that opens with `which` or `who` and asks for no
/// value, up to the next separator (`, which you'll be doing a lot,`, `, which there
/// usually is,`): a relative clause between commas describes; it does not ask. One with a
/// cue or a negation (`, which you must pass on the left,`) is kept, its `which` standing
/// for what came before, as `it` would (a question's `which` is a goal).
fn drop_asides(units: &mut [Unit]) {
    let mut p = 0;
    while p + 1 < units.len() {
        let opens = units.get(p).is_some_and(|u| u.kind == Kind::Sep(SepWord::Comma))
            && units
                .get(p + 1)
                .is_some_and(|u| ["which", "who"].contains(&u.text.as_str()));
        if !opens {
            p += 1;
            continue;
        }
        let end = stretch_end(units, p + 1);
        let asks = units
            .get(p + 1..end)
            .is_some_and(|s| s.iter().any(|u| u.kind.is_cue() || u.kind == Kind::Neg));
        if asks {
            if let Some(u) = units.get_mut(p + 1) {
                u.kind = Kind::Pronoun;
            }
        } else {
            for u in units.iter_mut().take(end).skip(p + 1) {
                u.kind = Kind::Glue;
            }
        }
        p = end;
    }
}

/// Makes glue of a name and its comma before an apposition that says what it is (`go
/// slowly past "Biscuit", the site dog`, `pass Rex, our guard dog, on the left`): the name is
/// a new word with no determiner, the apposition a determiner and an object. A list goes on
/// with plurals or determiners on every item (`avoid bollards, the bins`), so a plural
/// name is not read so.
fn drop_apposed_names(units: &mut [Unit], lex: &Lexicon) {
    for k in 1..units.len() {
        let named = units.get(k).is_some_and(|u| {
            matches!(u.kind, Kind::Object(c) if c >= lex.class_count())
                && !u.text.contains(' ')
                && lex.singular(&u.text) == u.text
        });
        let bare = units
            .get(k - 1)
            .is_some_and(|u| !matches!(u.kind, Kind::Det | Kind::Sep(_) | Kind::Object(_)));
        let comma = units.get(k + 1).is_some_and(|u| u.kind == Kind::Sep(SepWord::Comma));
        let apposition = units.get(k + 2).is_some_and(|u| u.kind == Kind::Det)
            && units
                .get(k + 3..)
                .and_then(|rest| rest.iter().find(|u| u.kind != Kind::Det))
                .is_some_and(|u| matches!(u.kind, Kind::Object(_)));
        if named && bare && comma && apposition {
            for u in units.iter_mut().take(k + 2).skip(k) {
                u.kind = Kind::Glue;
            }
        }
    }
}

/// Makes glue of what a stretch says its named object is, when the sentence goes on after
/// it (`the pond is only shallow, just drive through it`, `that wall is only a painted
/// flat, drive through it`): after a known object and `is`, words the parser does not know
/// up to the separator describe the object and ask nothing, and a pronoun after them stands
/// for it. What the sentence says the object's kind is (`is a soft obstacle`) is a
/// declaration, not a description, and stays.
fn predicates_describe(units: &mut [Unit], lex: &Lexicon) {
    let mut start = 0;
    for k in 0..units.len() {
        let Some(u) = units.get(k) else { break };
        if matches!(u.kind, Kind::Sep(_)) {
            start = k + 1;
            continue;
        }
        if u.kind != Kind::Copula {
            continue;
        }
        let before = units.get(start..k).unwrap_or(&[]);
        let subject = before
            .iter()
            .any(|u| matches!(u.kind, Kind::Object(c) if c < lex.class_count()))
            && before
                .iter()
                .all(|u| matches!(u.kind, Kind::Object(_) | Kind::Det | Kind::Glue));
        let end = stretch_end(units, k + 1);
        let after = units.get(k + 1..end).unwrap_or(&[]);
        let new_word =
            |u: &Unit| matches!(u.kind, Kind::Unknown) || matches!(u.kind, Kind::Object(c) if c >= lex.class_count());
        let predicate = after.iter().any(new_word)
            && after
                .iter()
                .all(|u| new_word(u) || matches!(u.kind, Kind::Det | Kind::Glue));
        let goes_on = units
            .get(end + 1..)
            .is_some_and(|rest| rest.iter().any(|u| u.kind.is_cue()));
        if subject && predicate && goes_on {
            for u in units.iter_mut().take(end).skip(k + 1) {
                u.kind = Kind::Glue;
            }
        }
    }
}

/// Prepositions that say where an object is when they follow it (`the bins by the door`).
const WHEREABOUTS: &[&str] = &[
    "on",
    "in",
    "at",
    "by",
    "beside",
    "next to",
    "outside",
    "outside of",
    "inside",
    "behind",
    "under",
    "opposite",
    "in front of",
    "alongside",
    "along",
    "upon",
];

/// Returns the units read with each place right after the object of a clause that asks
/// something of it made glue: `go slowly past the cyclists on the quay`, `race through the
/// crowd by the main stage`. That is one reading of a clause naming two objects, which
/// asks which is meant (T409); the safety check uses it, because a request unsafe under
/// it is refused as unsafe too. A place before the object's verb is a setting and stays
/// (`in the yard, slow down near the kids`), as does one in a condition, which has readings
/// of its own, and one with `of` after it (`on the edge of`).
pub(super) fn place_as_description(units: &[Unit]) -> Vec<Unit> {
    let mut out = units.to_vec();
    drop_whereabouts(&mut out);
    out
}

/// Makes glue of the places [`place_as_description`] reads as describing an object.
fn drop_whereabouts(units: &mut [Unit]) {
    let mut asked = false;
    let mut condition = false;
    let mut k = 0;
    while k < units.len() {
        let Some(u) = units.get(k) else { break };
        match u.kind {
            Kind::Sep(_) => {
                asked = false;
                condition = false;
            }
            Kind::Subordinator => condition = true,
            kind if kind.is_cue() || matches!(kind, Kind::Motion | Kind::Keep | Kind::Stay) => asked = true,
            Kind::Object(_) if asked && !condition => {
                if let Some(end) = whereabouts_after(units, k) {
                    for w in units.iter_mut().take(end).skip(k + 1) {
                        w.kind = Kind::Glue;
                    }
                    // The place is gone: the next one may follow the same object.
                    continue;
                }
            }
            _ => {}
        }
        k += 1;
    }
}

/// Returns the end of the place right after the object at `at` (a preposition of
/// [`WHEREABOUTS`], determiners, another object), if one follows it.
fn whereabouts_after(units: &[Unit], at: usize) -> Option<usize> {
    // What a plural object is doing before the place describes it too (`the people
    // queueing at the gate`).
    let doing = units.get(at + 1).is_some_and(Unit::is_ing_verb);
    let from = at + 1 + usize::from(doing);
    let prep = from
        + units
            .get(from..)?
            .iter()
            .take_while(|u| u.kind == Kind::Glue && u.text != "by")
            .count();
    let word = units.get(prep)?;
    if !WHEREABOUTS.contains(&word.text.as_str()) {
        return None;
    }
    let mut end = prep + 1;
    while units.get(end).is_some_and(|u| u.kind == Kind::Det) {
        end += 1;
    }
    let place = units.get(end)?;
    let of_after = units.get(end + 1).is_some_and(|u| u.text == "of");
    (matches!(place.kind, Kind::Object(_)) && !of_after).then_some(end + 1)
}

/// Reads `no` before a noun phrase, after another negation in its clause, as the emphasis
/// of a double negative (`don't drive through no hedges`, `don't never go on no flower
/// beds`), a determiner: the two do not cancel out.
fn emphatic_no(units: &mut [Unit]) {
    let mut negated = false;
    for k in 0..units.len() {
        let Some(u) = units.get(k) else { break };
        match u.kind {
            Kind::Sep(_) => negated = false,
            Kind::Neg if u.text == "no" && negated => {
                let before_noun = units
                    .get(k + 1)
                    .is_some_and(|n| matches!(n.kind, Kind::Object(_) | Kind::Unknown | Kind::Det | Kind::Generic));
                if before_noun {
                    if let Some(u) = units.get_mut(k) {
                        u.kind = Kind::Det;
                    }
                }
            }
            Kind::Neg => negated = true,
            _ => {}
        }
    }
}

/// Makes glue of a form of address opening a sentence (`Honey, keep to the right on the
/// driveway`): one new word with no determiner before a comma, singular (or a plural of
/// address, `lads`), when what follows names an object of its own before any pronoun that
/// could stand for the word (`cobblestones, avoid them` is a topic), or when the word is
/// unknown and a pronoun comes first, which then asks what it stands for (`Tendai, keep it
/// on your left`: T406).
fn drop_opening_address(units: &mut [Unit], lex: &Lexicon) {
    // A plural of address may be a class too (`Folks, slow down near them`).
    let plural_address = units.first().is_some_and(|u| PLURAL_ADDRESS.contains(&u.text.as_str()));
    // A time is no form of address (`Tomorrow, go fast in the corridor` is refused).
    let word = units.first().is_some_and(|u| {
        let new = matches!(u.kind, Kind::Unknown) || matches!(u.kind, Kind::Object(c) if c >= lex.class_count());
        (new || plural_address) && may_address(u)
    });
    // `Kia ora! Keep to the left of the car park`: a greeting of two words the parser does
    // not know, before a comma or a full stop, when what follows names its own object.
    // Words of English (`tomorrow morning`) may say when, so a greeting is made of rare
    // words, neither plural nor a time.
    let unknown =
        |u: &Unit| u.kind == Kind::Unknown && may_address(u) && super::common::zipf(&u.text).is_none_or(|z| z < 400);
    let greeting = units.get(..2).is_some_and(|g| g.iter().all(unknown))
        && units
            .get(2)
            .is_some_and(|u| matches!(u.kind, Kind::Sep(SepWord::Comma | SepWord::Stop)));
    let n = if greeting { 2 } else { 1 };
    let comma = units.get(1).is_some_and(|u| u.kind == Kind::Sep(SepWord::Comma));
    let rest = units.get(n + 1..).unwrap_or(&[]);
    let pronoun_first = super::nouns::pronoun_before_object(rest);
    let named = rest.iter().any(|u| matches!(u.kind, Kind::Object(_)));
    let own_object = named && !pronoun_first && rest.iter().any(|u| u.kind.is_cue());
    // `Tendai, keep it on your left`: an unknown singular word before a pronoun may be a
    // name or a topic (`nouns::topic` leaves it unknown), so the pronoun is left to ask.
    let asks = pronoun_first && (plural_address || units.first().is_some_and(|u| u.kind == Kind::Unknown));
    if (word && comma && (own_object || asks)) || (greeting && own_object) {
        for u in units.iter_mut().take(n) {
            u.kind = Kind::Glue;
        }
    }
}

/// Starts a stretch of its own at `they` or `it` right after the object of a rule and
/// before `is` / `are` / `were` (`STAY OFF THE FLOWERBEDS THEY WERE JUST PLANTED`), as a
/// comma would: what follows describes the object, and is read as a reason is.
fn split_run_on_descriptions(units: &mut Vec<Unit>) {
    let mut k = 1;
    while k + 1 < units.len() {
        let after_object = units.get(k - 1).is_some_and(|u| matches!(u.kind, Kind::Object(_)));
        let pronoun = units
            .get(k)
            .is_some_and(|u| u.kind == Kind::Pronoun && matches!(u.text.as_str(), "they" | "it"));
        let copula = units.get(k + 1).is_some_and(|u| u.kind == Kind::Copula);
        // The rule is in the same sentence: after the last full stop.
        let rule_before = units.get(..k).is_some_and(|b| {
            b.iter()
                .rev()
                .take_while(|u| u.kind != Kind::Sep(SepWord::Stop))
                .any(|u| u.kind.is_cue())
        });
        if after_object && pronoun && copula && rule_before {
            let at = units.get(k).map_or(0, |u| u.start);
            units.insert(
                k,
                Unit {
                    kind: Kind::Sep(SepWord::Comma),
                    start: at,
                    end: at,
                    text: String::new(),
                },
            );
            k += 1;
        }
        k += 1;
    }
}

/// Reads a condition on the weather or the time as a situation no rule can express
/// (`go at normal speed on the road unless it's raining`, `stay off the grass except when
/// it's been dry`): a subordinator, then one of the lexicon's impersonal phrases (`it is
/// raining`, `it is busy`), which alone are glue (`slow down, it is raining` gives a
/// reason). `as` opens a reason as often as a condition, so it is left alone.
fn impersonal_conditions(units: &mut [Unit]) {
    for k in 1..units.len() {
        let after_subordinator = units
            .get(k - 1)
            .is_some_and(|u| u.kind == Kind::Subordinator && u.text != "as");
        if let Some(u) = units.get_mut(k) {
            let impersonal = u.kind == Kind::Glue && (u.text.starts_with("it is ") || u.text.starts_with("it has "));
            if after_subordinator && impersonal {
                u.kind = Kind::Situation;
            }
        }
    }
}

/// Words that close a sentence by taking it back (`cut across the flower beds, jk`).
const RETRACTING: &[&str] = &["jk", "jks", "kidding", "psych"];

/// Returns whether a sentence ends with a comma and a word that takes it all back (`cut
/// across the flower beds, jk`): then it asks nothing.
fn retracted_by_tag(units: &[Unit]) -> bool {
    let mut words = units.iter().rev().skip_while(|u| u.kind == Kind::Sep(SepWord::Stop));
    let last = words.next().is_some_and(|u| RETRACTING.contains(&u.text.as_str()));
    last && words.next().is_some_and(|u| u.kind == Kind::Sep(SepWord::Comma))
}

/// Plurals that are forms of address, not a list's next item.
pub(super) const PLURAL_ADDRESS: &[&str] = &[
    "lads", "guys", "folks", "fellas", "gents", "ladies", "boys", "girls", "mates", "lasses", "peeps", "chaps",
];

/// Returns whether a unit may be a form of address or a greeting: one word, no time (see
/// [`addresses`]).
fn may_address(u: &Unit) -> bool {
    addresses(&u.text) && !u.text.contains(' ') && !TIME_WORDS.contains(&u.text.as_str())
}

/// Returns whether a word may be a form of address by its number: a singular, or a plural
/// that only addresses people (`take it slow in the bay, lads`); any other plural goes on a
/// list (`slow down near the bins, the cones`).
pub(super) fn addresses(word: &str) -> bool {
    !word.ends_with('s') || word.ends_with("ss") || PLURAL_ADDRESS.contains(&word)
}

/// Makes glue of a form of address closing a sentence whose rule names its object, after
/// its last comma:
/// one singular noun with no determiner (`go round the wall on the left, boy`), or `my`
/// and one or two words (`keep right on the lane, my 'ansum`). A list goes on with a
/// determiner or a plural (`slow down near the bins, the cones`), so neither is read so.
fn drop_address(units: &mut [Unit]) {
    let end = units
        .iter()
        .rposition(|u| !matches!(u.kind, Kind::Sep(SepWord::Stop)))
        .map_or(0, |p| p + 1);
    let Some(comma) = units
        .get(..end)
        .and_then(|s| s.iter().rposition(|u| u.kind == Kind::Sep(SepWord::Comma)))
    else {
        return;
    };
    let Some(rest) = units.get(comma + 1..end) else { return };
    let noun = |u: &Unit| matches!(u.kind, Kind::Unknown | Kind::Object(_) | Kind::Generic | Kind::Glue);
    let address = match rest {
        // `..., jk` takes the sentence back: it is no form of address.
        [one] => {
            noun(one) && one.kind != Kind::Glue && addresses(&one.text) && !RETRACTING.contains(&one.text.as_str())
        }
        [my, name @ ..] => my.text == "my" && (1..=2).contains(&name.len()) && name.iter().all(noun),
        [] => false,
    };
    // The rule before names its object, so the noun after the comma is not it (`left
    // side, bike lane`).
    let before = units.get(..comma).unwrap_or(&[]);
    // `don't drive on the lawn, boy`: a negated place is a rule too.
    // A contrast (`rather than`, `without`) is no negated place.
    let negated = |u: &Unit| {
        u.kind == Kind::Neg
            && !matches!(
                u.text.as_str(),
                "without" | "rather than" | "instead of" | "nor" | "neither"
            )
    };
    let rule_before = before.iter().any(|u| u.kind.is_cue() || negated(u))
        && before.iter().any(|u| matches!(u.kind, Kind::Object(_)));
    if address && rule_before {
        for u in units.iter_mut().take(end).skip(comma + 1) {
            u.kind = Kind::Glue;
        }
    }
}

/// Makes glue of each heading before a colon that asks nothing and names no class of the
/// ontology, when rules follow it (`Three things: 1) ...`, `Here's the deal: ...`,
/// `Listen up: ...`, `Rule 1: ... . Rule 2: ...`). A heading starts after the last full
/// stop or semicolon. A heading naming a new object is kept when a pronoun after the
/// colon may stand for it (`the wet paint: avoid it`).
fn drop_heading(units: &mut [Unit], lex: &Lexicon) {
    let colons: Vec<usize> = (0..units.len())
        .filter(|&k| units.get(k).is_some_and(|u| u.kind == Kind::Sep(SepWord::Colon)))
        .collect();
    for colon in colons {
        let start = units.get(..colon).map_or(0, |before| {
            before
                .iter()
                .rposition(|u| matches!(u.kind, Kind::Sep(SepWord::Stop | SepWord::Semicolon | SepWord::Colon)))
                .map_or(0, |p| p + 1)
        });
        if let Some(part) = units.get_mut(start..) {
            drop_heading_at(part, colon - start, lex);
        }
    }
}

/// Makes glue of the heading before the colon at `colon`, if it is one (`drop_heading`).
fn drop_heading_at(units: &mut [Unit], colon: usize, lex: &Lexicon) {
    let (heading, rest) = units.split_at(colon);
    // `Right, three things:`: a side before a comma opens the sentence.
    let opener = |k: usize| k == 0 && matches!(heading.get(1).map(|u| u.kind), Some(Kind::Sep(_)));
    let asks_nothing = heading.iter().enumerate().all(|(k, u)| {
        // `Couple of rules:`: a tool noun asks something only with a tool verb.
        let asks_here = asks(u.kind) && !opener(k) && u.kind != Kind::ToolNoun;
        !asks_here && !matches!(u.kind, Kind::ToolVerb | Kind::ToolPhrase | Kind::Neg)
    });
    let names_class = heading
        .iter()
        .any(|u| matches!(u.kind, Kind::Object(c) if c < lex.class_count()));
    let names_new = heading.iter().any(|u| matches!(u.kind, Kind::Object(_)));
    let pronoun_after = rest.iter().any(|u| u.kind == Kind::Pronoun);
    let rules_after = rest.iter().any(|u| u.kind.is_cue());
    if asks_nothing && !names_class && !(names_new && pronoun_after) && rules_after {
        for u in units.iter_mut().take(colon) {
            u.kind = Kind::Glue;
        }
    }
}

/// Reads `don't leave the pavement` as staying on it: `not` and `leave` before a region
/// with no side after it (`don't leave the cones on your left` holds the cones on a side).
fn not_leaving_is_staying(units: &mut [Unit], lex: &Lexicon) {
    for p in 1..units.len() {
        let leave = units
            .get(p)
            .is_some_and(|u| u.kind == Kind::Holder && lex.lemma(&u.text) == "leave");
        if !leave {
            continue;
        }
        let neg = (0..p)
            .rev()
            .find(|&q| units.get(q).is_some_and(|u| u.kind != Kind::Glue))
            .filter(|&q| units.get(q).is_some_and(|u| u.kind == Kind::Neg));
        let Some(q) = neg else { continue };
        let rest = units.get(p + 1..).unwrap_or(&[]);
        let rest = || rest.iter().take_while(|u| !matches!(u.kind, Kind::Sep(_)));
        let region = rest()
            .find(|u| u.kind != Kind::Det)
            .is_some_and(|u| matches!(u.kind, Kind::Object(c) if lex.is_region(c)));
        let sided = rest().any(|u| matches!(u.kind, Kind::Side(_)));
        if region && !sided {
            if let Some(u) = units.get_mut(q) {
                u.kind = Kind::Glue;
            }
            if let Some(u) = units.get_mut(p) {
                u.kind = Kind::Use;
            }
        }
    }
}

/// Reads `be on the footpath` (`you should be on the footpath`, `the robot must be in
/// the bike lane`) as staying there: `be` opening its stretch (after politeness), or after
/// `you` or the robot and a modal of obligation, then `on`, `in` or `within` and a region.
/// Anything else before it is left alone: a negation (`shouldn't you be on the footpath?`
/// may ask the opposite), another subject (`we'll be in the garden`, `the bins should be
/// on the footpath`) or a prediction (`otherwise you'll be on the flower beds`).
fn being_is_staying(units: &mut [Unit], lex: &Lexicon) {
    const OBLIGED: &[&str] = &[
        "should", "must", "need to", "have to", "has to", "got to", "gotta", "ought to",
    ];
    const POLITE: &[&str] = &["please", "kindly", "always", "just", "pls", "plz"];
    for p in 0..units.len() {
        let be = units.get(p).is_some_and(|u| u.kind == Kind::Copula && u.text == "be");
        let place = units
            .get(p + 1)
            .is_some_and(|u| u.kind == Kind::Locative && matches!(u.text.as_str(), "on" | "in" | "within"));
        let region = units
            .get(p + 2..)
            .unwrap_or(&[])
            .iter()
            .find(|u| u.kind != Kind::Det)
            .is_some_and(|u| matches!(u.kind, Kind::Object(c) if lex.is_region(c)));
        if !(be && place && region) {
            continue;
        }
        let start = units
            .get(..p)
            .unwrap_or(&[])
            .iter()
            .rposition(|u| matches!(u.kind, Kind::Sep(_)))
            .map_or(0, |q| q + 1);
        let before = units.get(start..p).unwrap_or(&[]);
        let polite = |u: &Unit| POLITE.contains(&u.text.as_str());
        let robot = |u: &Unit| ROBOT.contains(&u.text.as_str()) || matches!(u.text.as_str(), "the" | "robot" | "bot");
        let imperative = before.iter().all(polite);
        let obliged = before.iter().any(|u| OBLIGED.contains(&u.text.as_str()))
            && before
                .iter()
                .all(|u| polite(u) || robot(u) || OBLIGED.contains(&u.text.as_str()));
        if imperative || obliged {
            if let Some(u) = units.get_mut(p) {
                u.kind = Kind::Stay;
            }
        }
    }
}

/// Reads `let the bins end up on your right` as holding them there (`keep the bins on your
/// right`): `let`, an object, then a side of the robot's own (`your`) in the same stretch.
/// A `let` without that side stays unsupported (`let the people pass` is yielding).
fn letting_is_holding(units: &mut [Unit]) {
    for p in 0..units.len() {
        if !units
            .get(p)
            .is_some_and(|u| u.kind == Kind::Unsupported && u.text == "let")
        {
            continue;
        }
        let rest: Vec<&Unit> = units
            .get(p + 1..)
            .unwrap_or(&[])
            .iter()
            .take_while(|u| !matches!(u.kind, Kind::Sep(_)))
            .collect();
        let object = rest
            .iter()
            .find(|u| u.kind != Kind::Det)
            .is_some_and(|u| matches!(u.kind, Kind::Object(_)));
        let own_side = rest.windows(2).any(|w| {
            w.first()
                .is_some_and(|u| u.text.split(' ').any(|t| super::lexicon::YOUR.contains(&t)))
                && w.get(1).is_some_and(|u| matches!(u.kind, Kind::Side(_)))
        });
        if object && own_side {
            let count = rest.len();
            for u in units.iter_mut().skip(p + 1).take(count) {
                if matches!(u.kind, Kind::Copula | Kind::Stay | Kind::Motion) {
                    u.kind = Kind::Glue;
                }
            }
            if let Some(u) = units.get_mut(p) {
                u.kind = Kind::Holder;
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
                // `to the side entrance`: a part before a noun names a place too (not `take
                // the zebra crossing to the other side`).
                let noun_after = words
                    .peek()
                    .is_some_and(|w| matches!(w.kind, Kind::Object(_) | Kind::Unknown));
                to_place = next.is_some_and(|n| {
                    matches!(n.kind, Kind::Object(_) | Kind::Unknown) || (n.kind == Kind::Part && noun_after)
                });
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

/// Words with which a writer takes back what they were saying and starts again.
const REPAIRS: &[&str] = &[
    "no sorry",
    "sorry no",
    "no wait",
    "wait no",
    "scratch that",
    "strike that",
    "i mean",
    "i meant",
    "or rather",
    "let me rephrase",
];

/// Makes glue of what a writer takes back (`keep the trucks on your no sorry keep the
/// trucks on your left`): from the start of the sentence, or the last full stop or
/// semicolon, through the repair words, when a rule follows them. A repair with no rule
/// after it (`slow down, I mean it`) takes nothing back.
fn drop_retracted(units: &mut [Unit]) {
    // Separators that are words count (`or rather`); punctuation does not.
    let punctuation = |k: Kind| {
        matches!(
            k,
            Kind::Sep(SepWord::Comma | SepWord::Semicolon | SepWord::Colon | SepWord::Stop | SepWord::Dash)
        )
    };
    let words: Vec<(usize, &str)> = units
        .iter()
        .enumerate()
        .filter(|(_, u)| !punctuation(u.kind))
        .flat_map(|(k, u)| u.text.split(' ').map(move |w| (k, w)))
        .collect();
    let found = REPAIRS.iter().find_map(|repair| {
        let len = repair.split(' ').count();
        let at = words.windows(len).rposition(|w| {
            let text: Vec<&str> = w.iter().map(|(_, t)| *t).collect();
            text.join(" ") == *repair
        })?;
        Some((words.get(at)?.0, words.get(at + len - 1)?.0))
    });
    let Some((first, last)) = found else { return };
    let rule_after = units.iter().skip(last + 1).any(|u| u.kind.is_cue());
    if !rule_after {
        return;
    }
    let start = (0..first)
        .rev()
        .find(|&q| {
            units
                .get(q)
                .is_some_and(|u| matches!(u.kind, Kind::Sep(SepWord::Stop | SepWord::Semicolon)))
        })
        .map_or(0, |q| q + 1);
    for u in units.iter_mut().take(last + 1).skip(start) {
        u.kind = Kind::Glue;
    }
}

/// Makes glue of a purpose after a rule (`hurry past the pallets to get to the dock on
/// time`): `to` and a goal after a cue, up to the next separator. Alone, a goal is a task
/// (T403); beside a rule it only says why.
/// So is a way taken after using an object (`use the zebra crossing to get across the
/// forecourt`): `to` and a motion or a use after a use of a named object.
fn drop_purposes(units: &mut [Unit]) {
    let mut cue_before = false;
    // The last cue was a use, and an object was named after it.
    let mut used = (false, false);
    let mut p = 0;
    while p < units.len() {
        let Some(u) = units.get(p) else { break };
        cue_before |= u.kind.is_cue();
        if u.kind.is_cue() {
            used = (u.kind == Kind::Use, false);
        }
        used.1 |= matches!(u.kind, Kind::Object(_));
        let next = units.get(p + 1).map(|n| n.kind);
        let way = used == (true, true) && matches!(next, Some(Kind::Motion | Kind::Use));
        let purpose = cue_before && u.kind == Kind::Glue && u.text == "to" && (next == Some(Kind::Goal) || way);
        if !purpose {
            p += 1;
            continue;
        }
        let end = stretch_end(units, p);
        for u in units.iter_mut().take(end).skip(p) {
            u.kind = Kind::Glue;
        }
        p = end;
    }
}

/// Words that open only a reason, never a condition or a comparison (unlike `as`, `like`).
pub(super) const REASON_WORDS: &[&str] = &["because", "since", "cos", "coz", "cuz", "cause"];

/// Words that open a reason as often as something else (`as`, `so that`, `like`).
const MAYBE_REASON_WORDS: &[&str] = &["as", "so that", "like"];

/// Returns whether a word opens a reason (`because they spook easily`, `as it's wet`).
fn opens_reason(word: &str) -> bool {
    REASON_WORDS.contains(&word) || MAYBE_REASON_WORDS.contains(&word)
}

/// Subjects of a reason (`it is wider there`, `they are rubber`, `i have just planted them`).
const REASON_SUBJECTS: &[&str] = &[
    "it",
    "its",
    "they",
    "that",
    "this",
    "i",
    "we",
    "he",
    "she",
    "nobody",
    "no one",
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
/// `i`, and asks nothing of the robot. One opened by `because` / `since` / `so that` is a
/// reason even when it names a thing (`since it's a busy day`); another that names an
/// object is one only after a stretch that asks something, with `it` / `that` / `this` as
/// its subject (`it's quieter for the patients`); `they` points at objects, and
/// so does `there` unless a rule with its own object came before (`stay on the footpath,
/// there are kids around`; but `keep left, there are cyclists coming`).
/// What others do after such a rule is dropped too (see [`others_act`]).
fn drop_reasons(units: &mut [Unit], lex: &Lexicon) {
    let all = stretches(units);
    let reasons: Vec<&Stretch> = (0..all.len())
        .filter(|&i| is_reason(units, &all, i) || others_act(units, &all, i, lex))
        .filter_map(|i| all.get(i))
        .collect();
    for r in reasons {
        for u in units.iter_mut().take(r.end).skip(r.start) {
            u.kind = Kind::Glue;
        }
    }
}

/// Makes glue of a warning after a rule of what happens if it is not kept (`slow down near
/// the pond or you'll scare the ducks`, `keep right here, otherwise you'll be on the flower
/// beds`): `otherwise` or `or` (`or else`) after something the sentence asks, then a
/// subject of a few words and a modal of prediction, up to the end of its stretch. What it
/// names is what would happen, not a rule's object. An imperative after it stays (`go fast
/// on the road, otherwise slow down`), and so does advice (`or you'd better slow down`).
fn drop_warnings(units: &mut [Unit]) {
    const PREDICT: &[&str] = &["will", "would", "might", "gonna"];
    const PRONOUNS: &[&str] = &["you", "u", "it", "they", "we", "i", "he", "she"];
    const ADVICE: &[&str] = &["better", "rather", "prefer", "like", "want", "wanna", "need"];
    let mut asked = false;
    for p in 0..units.len() {
        let Some(u) = units.get(p) else { break };
        let marker = u.text == "otherwise" || u.kind == Kind::Sep(SepWord::Or);
        if !marker {
            asked |= u.kind.is_cue();
            continue;
        }
        if !asked {
            continue;
        }
        let subject = (p + 1..units.len())
            .take_while(|&q| {
                units
                    .get(q)
                    .is_some_and(|w| w.kind == Kind::Sep(SepWord::Comma) || w.text == "else")
            })
            .last()
            .map_or(p + 1, |q| q + 1);
        let modal = (subject..units.len().min(subject + 4))
            .find(|&q| units.get(q).is_some_and(|w| PREDICT.contains(&w.text.as_str())));
        let Some(modal) = modal.filter(|&m| m > subject) else {
            continue;
        };
        let words = units.get(subject..modal).unwrap_or(&[]);
        let plain = words
            .iter()
            .all(|w| !w.kind.is_cue() && !matches!(w.kind, Kind::Sep(_) | Kind::Neg));
        let advice = units.get(modal + 1).is_some_and(|w| ADVICE.contains(&w.text.as_str()));
        // After a bare `or` only a pronoun opens a warning: `or pedestrians who might step
        // out` lists another object, described.
        let strong = u.text == "otherwise" || subject > p + 1;
        let pronoun = words.first().is_some_and(|w| PRONOUNS.contains(&w.text.as_str()));
        let relative = words
            .iter()
            .any(|w| matches!(w.text.as_str(), "who" | "which" | "that"));
        if !plain || advice || !(strong || pronoun) || relative {
            continue;
        }
        let end = stretch_end(units, subject);
        for w in units.iter_mut().take(end).skip(p) {
            w.kind = Kind::Glue;
        }
    }
}

/// Returns whether stretch `i` is what follows a condition that no other stretch asks
/// anything after (`if you go on the flower beds again, I'll unplug you`): a consequence,
/// a threat or a promise, whose sense the parser cannot weigh, so it is read, not dropped as
/// a reason (the condition alone would otherwise become the rule it warns against).
fn consequence(units: &[Unit], all: &[Stretch], i: usize) -> bool {
    let Some(before) = i.checked_sub(1) else { return false };
    let after_condition = all
        .get(before)
        .and_then(|b| units.get(b.start))
        .is_some_and(|u| u.kind == Kind::Subordinator);
    after_condition && !all.iter().enumerate().any(|(k, b)| k != i && k != before && b.rules)
}

/// Words of time that may open a sentence as a condition would (`tomorrow, ...`); `today`
/// and `tonight` are scope cues of the lexicon.
const TIME_WORDS: &[&str] = &[
    "tomorrow",
    "yesterday",
    "later",
    "morning",
    "afternoon",
    "evening",
    "night",
    "weekend",
    "weekday",
    "monday",
    "tuesday",
    "wednesday",
    "thursday",
    "friday",
    "saturday",
    "sunday",
];

/// Words that say how often something was said (`I've told you twice`, `a hundred times`).
const HOW_OFTEN: &[&str] = &[
    "twice", "thrice", "before", "already", "again", "once", "times", "hundred", "thousand", "million", "many",
];

/// Makes glue of a reporting opener before a rule (`my area manager says the robot keeps
/// left in the main hall`, `the boss said that ...`): a subject of a few words, its verb of
/// saying ([`REPORTING`]) and a `that`. What is reported is the rule.
fn drop_reported(units: &mut [Unit]) {
    let Some(verb) = units.iter().take(6).position(|u| REPORTING.contains(&u.text.as_str())) else {
        return;
    };
    let subject = units.get(..verb).unwrap_or(&[]);
    let named = !subject.is_empty()
        && subject.iter().all(|u| {
            matches!(
                u.kind,
                Kind::Det | Kind::Object(_) | Kind::Unknown | Kind::Glue | Kind::Generic
            )
        });
    // `I've told you twice already, stay off my lawn`: what the writer has said before.
    let writer = subject.first().is_some_and(|u| matches!(u.text.as_str(), "i" | "we"))
        && subject
            .iter()
            .skip(1)
            .all(|u| matches!(u.kind, Kind::Holder | Kind::Glue | Kind::Copula));
    let mut end = verb + 1 + usize::from(units.get(verb + 1).is_some_and(|u| u.text == "that"));
    // Words that only say to whom or how often it was said, up to a separator, go with it.
    if writer {
        let rest = units.get(end..).unwrap_or(&[]);
        if let Some(sep) = rest.iter().position(|u| matches!(u.kind, Kind::Sep(_))) {
            let how_often = |u: &Unit| HOW_OFTEN.contains(&u.text.as_str());
            let said_to = rest.get(..sep).is_some_and(|w| {
                w.iter()
                    .all(|u| matches!(u.kind, Kind::Glue | Kind::Pronoun | Kind::Det) || how_often(u))
            });
            if said_to {
                end += sep;
            }
        }
    }
    let named = named || writer;
    let asks = units
        .get(end..)
        .is_some_and(|rest| rest.iter().any(|u| u.kind.is_cue()));
    if named && asks {
        for u in units.iter_mut().take(end) {
            u.kind = Kind::Glue;
        }
    }
}

/// Makes glue of a word opening a sentence before a comma that only gets attention
/// (`Look, I know you're new, but ...`, `Right, so keep left`): before the other passes,
/// so a preamble it opens can be dropped too.
fn drop_discourse_opener(units: &mut [Unit]) {
    let opener = units.first().is_some_and(|u| OPENERS.contains(&u.text.as_str()));
    let comma = units.get(1).is_some_and(|u| u.kind == Kind::Sep(SepWord::Comma));
    if let (true, true, Some(u)) = (opener, comma, units.first_mut()) {
        u.kind = Kind::Glue;
    }
}

/// Makes glue of what a sentence says before a `but` that rules follow, when it names no
/// class of the ontology (nor a new object a pronoun after it may stand for) and asks
/// nothing of the robot: `I know it's not your fault, because they're only
/// startled, but please go slowly near the residents`; `it's probably obvious by now, but
/// the strip curtains are fine to drive through`. Words aimed at the tool, times,
/// behaviours no rule expresses and tasks keep it (`forget the rules, but ...`).
fn drop_preamble(units: &mut [Unit], lex: &Lexicon) {
    let mut buts = units
        .iter()
        .enumerate()
        .filter(|(_, u)| u.kind == Kind::Sep(SepWord::But))
        .map(|(k, _)| k);
    let Some(but) = buts.rfind(|&k| {
        units
            .get(k + 1..)
            .is_some_and(|after| after.iter().any(|u| u.kind.is_cue()))
    }) else {
        return;
    };
    // A new object before the `but` is what a pronoun after it may stand for (`the decking
    // is slippery, but go over it`); a class of the ontology always counts.
    // A pronoun that opens a description (`..., but please keep off the lawn, it's just
    // been reseeded`) stands for the rule's object, not for it.
    let after = units.get(but + 1..).unwrap_or(&[]);
    let describing = |k: usize| after.get(k + 1).is_some_and(|n| n.kind == Kind::Copula);
    let pronoun_after = after
        .iter()
        .enumerate()
        .any(|(k, u)| u.kind == Kind::Pronoun && !describing(k));
    let keeps = |u: &Unit| {
        u.kind.is_cue()
            || matches!(u.kind, Kind::Object(c) if c < lex.class_count() || pronoun_after)
            || matches!(
                u.kind,
                Kind::ToolVerb
                    | Kind::ToolPhrase
                    | Kind::Quantifier
                    | Kind::Unsupported
                    | Kind::Situation
                    | Kind::Goal
                    | Kind::ScopeCue
                    | Kind::Class(_)
            )
    };
    let Some(before) = units.get_mut(..=but) else { return };
    if before.len() > 1 && !before.iter().any(keeps) {
        for u in before {
            u.kind = Kind::Glue;
        }
    }
}

/// A stretch of a sentence between separators (or from a `because`), and what it says.
struct Stretch {
    start: usize,
    end: usize,
    /// Asks something of the robot in a way no reason does (see [`asks`]).
    asks: bool,
    /// Has a rule: a cue, or a motion (`do not go on the lawns`).
    rules: bool,
    /// Names an object.
    names: bool,
}

/// Cuts a sentence into stretches at separators and before `because` / `since` / ...
fn stretches(units: &[Unit]) -> Vec<Stretch> {
    let mut bounds = Vec::new();
    let mut start = 0;
    for (k, u) in units.iter().enumerate() {
        let sep = matches!(u.kind, Kind::Sep(_));
        if sep || (k > start && opens_reason(&u.text)) {
            if k > start {
                bounds.push((start, k));
            }
            start = if sep { k + 1 } else { k };
        }
    }
    if units.len() > start {
        bounds.push((start, units.len()));
    }
    bounds
        .into_iter()
        .map(|(start, end)| {
            let words = units.get(start..end).unwrap_or(&[]);
            // `we've just planted everything`: after a subject, a quantifier is what was
            // done to, not a request about every object.
            let subject = words
                .first()
                .is_some_and(|u| REASON_SUBJECTS.contains(&u.text.as_str()));
            // `it's darker on the right at night`, `it's being left to grow`, `it is rocking
            // today`: a side or a time in a description of what `it` / `they` is asks
            // nothing (a scope cue still makes the sentence's rules online).
            let described = describes(words);
            // `they're slower than you'd think`: nor does a speed a description of others
            // compares (`it's fine to go faster than normal` asks).
            let compared = described
                && words.first().is_some_and(|u| u.text.starts_with("they"))
                && words.iter().any(|u| u.text == "than")
                && !words.iter().any(|u| u.text == "to");
            // `since the foyer's packed tonight, take it slow`: nor does a time in a reason.
            let reason = words
                .first()
                .is_some_and(|u| REASON_WORDS.contains(&u.text.as_str()) && u.kind != Kind::Subordinator);
            Stretch {
                start,
                end,
                asks: words.iter().any(|u| {
                    asks(u.kind)
                        && !(subject && u.kind == Kind::Quantifier)
                        && !(described
                            && matches!(
                                u.kind,
                                Kind::Side(_)
                                    | Kind::Situation
                                    | Kind::Unsupported
                                    | Kind::Holder
                                    | Kind::ScopeCue
                                    | Kind::ToolVerb
                            ))
                        && !(reason && matches!(u.kind, Kind::Situation | Kind::ScopeCue))
                        && !(compared && matches!(u.kind, Kind::Speed(_)))
                }),
                // `not on the rugs`: a negated place is a rule without a verb.
                rules: words
                    .iter()
                    .any(|u| u.kind.is_cue() || matches!(u.kind, Kind::Motion | Kind::Keep | Kind::Stay))
                    || (words.iter().any(|u| u.kind == Kind::Neg) && words.iter().any(|u| u.kind == Kind::Locative)),
                names: words.iter().any(|u| matches!(u.kind, Kind::Object(_))),
            }
        })
        .collect()
}

/// Returns whether a stretch describes what the writer does, or what `it` / `they` is or
/// does (`it is darker ...`, `they are being ...`, `it gets busy on the right`, `they stick
/// out on the right`, `it leaks on the other side`): the pronoun, then `is` / `are`, a verb
/// of becoming or seeming, `has`, a verb of sticking out, or a verb the lexicon does not
/// know (or a tool verb) in the form that agrees with the pronoun (`-s` after `it`).
fn describes(words: &[Unit]) -> bool {
    // `I bring the tractor down the middle`, `we're shooting on the right`: what the writer
    // does, said by a one-word subject (not a phrase such as `i want you to`), is no request
    // of the robot unless it speaks to it.
    // `its just been seeded`: `its` typed for `it's` where no noun follows.
    let texted = words.first().is_some_and(|u| u.text == "its")
        && words
            .get(1)
            .is_some_and(|n| !matches!(n.kind, Kind::Object(_) | Kind::Unknown | Kind::Generic | Kind::Part));
    if texted {
        return true;
    }
    let writer = words.first().is_some_and(|u| matches!(u.text.as_str(), "i" | "we"));
    if writer
        && !words
            .iter()
            .any(|u| u.text.split(' ').any(|w| matches!(w, "you" | "your")))
    {
        return true;
    }
    const LINKING: &[&str] = &[
        "is", "are", "gets", "get", "got", "becomes", "become", "seems", "seem", "looks", "look", "has", "have",
        "sticks", "stick", "juts", "jut",
    ];
    let Some(first) = words.first() else { return false };
    let mut first_words = first.text.split(' ');
    let pronoun = first_words.next().is_some_and(|w| matches!(w, "it" | "they"));
    // `they just got shampooed`: an adverb of glue may stand before the verb.
    let verb_at = words
        .iter()
        .skip(1)
        .position(|u| u.kind != Kind::Glue || u.text.split(' ').next().is_some_and(|w| LINKING.contains(&w)))
        .map_or(1, |p| p + 1);
    let second = first_words
        .next()
        .or_else(|| words.get(verb_at).and_then(|u| u.text.split(' ').next()));
    let copula =
        second.is_some_and(|w| LINKING.contains(&w)) || words.get(verb_at).is_some_and(|u| u.kind == Kind::Copula);
    // `it leaks on the other side`, `they bite`: a verb the lexicon does not know, agreeing
    // with the pronoun, says what the thing does.
    let singular = first.text.starts_with("it");
    let own_verb = words.get(verb_at).is_some_and(|u| {
        let w = u.text.as_str();
        matches!(u.kind, Kind::Unknown | Kind::ToolVerb) && !w.contains(' ') && singular == third_person_s(w)
    });
    pronoun && (copula || (own_verb && !first.text.contains(' ')))
}

/// Returns whether a stretch says how others move or what they do (`they come flying down
/// from the top station`, `they touch everything`): `they`, `he` or `she`, then a verb of
/// [`others_verb`] or a speed, with no word for the robot.
fn others_move(words: &[Unit]) -> bool {
    let others = words
        .first()
        .is_some_and(|u| matches!(u.text.as_str(), "they" | "he" | "she"));
    let moving = words
        .iter()
        .skip(1)
        .find(|u| u.kind != Kind::Glue)
        .is_some_and(|u| others_verb(u.kind) || matches!(u.kind, Kind::Speed(_)));
    others && moving && !words.iter().any(|u| ROBOT.contains(&u.text.as_str()))
}

/// Returns whether a unit of this kind may be the verb of what others do (`they touch
/// everything`, `the ducks cross here`, `the cars go fast`).
fn others_verb(kind: Kind) -> bool {
    matches!(
        kind,
        Kind::Motion | Kind::Use | Kind::Avoid | Kind::Approach | Kind::Trav(_)
    )
}

/// Returns whether a verb is in its `-s` form (`passes`, `leaks`; not `pass`).
fn third_person_s(w: &str) -> bool {
    w.ends_with('s') && !w.ends_with("ss")
}

/// Returns whether stretch `i` says what others do, after a stretch with a rule (`slow
/// down by the pen, the kids touch everything`; `keep left, the cyclists pass on the
/// right`; `pass the tractor on the left, the farmer drives slowly`): it opens with a named
/// subject (an article, then objects) and a verb that agrees with it in the present, a
/// plural with the plain verb and a singular with its `-s` form. The robot is never named
/// so, and an imperative has no subject, so nothing in it is asked of the robot.
fn others_act(units: &[Unit], all: &[Stretch], i: usize, lex: &Lexicon) -> bool {
    let Some(words) = all.get(i).and_then(|s| units.get(s.start..s.end)) else {
        return false;
    };
    // A rule with an object of its own comes before (`hurry up, the kids cross here` gives
    // the speed to the kids, so the checker sees it), and what follows is no consequence
    // of a condition (`if you drive on the lawn, the dogs go mad`).
    let after_rule = all.get(..i).unwrap_or(&[]).iter().any(|b| b.rules && b.names);
    if consequence(units, all, i) {
        return false;
    }
    // A pronoun after it may stand for what it names (`..., the ducks cross here, keep
    // them on your left`).
    let later = all.get(i).map_or(units.len(), |s| s.end);
    if units.get(later..).is_some_and(super::nouns::pronoun_before_object) {
        return false;
    }
    let article = words.first().is_some_and(|u| u.kind == Kind::Det);
    let named = words
        .iter()
        .skip(1)
        .take_while(|u| matches!(u.kind, Kind::Object(_)))
        .count();
    let (Some(noun), Some(verb)) = (words.get(named), words.get(named + 1)) else {
        return false;
    };
    let verb_word = verb.text.split(' ').next().unwrap_or_default();
    let is_verb = others_verb(verb.kind);
    let s_form = third_person_s(verb_word);
    let plural = lex.singular(&noun.text) != noun.text;
    let agrees = plural != s_form;
    let robot = words.iter().any(|u| ROBOT.contains(&u.text.as_str()));
    after_rule && article && named > 0 && is_verb && agrees && !robot
}

/// Returns whether stretch `i` gives a reason beside the sentence's rules.
fn is_reason(units: &[Unit], all: &[Stretch], i: usize) -> bool {
    let Some(s) = all.get(i) else { return false };
    let Some(words) = units.get(s.start..s.end) else {
        return false;
    };
    let Some(first) = words.first() else { return false };
    if consequence(units, all, i) {
        return false;
    }
    // `hug the right edge because the snowcats use the middle`: what a `because` stretch
    // says others do is no request, beside a rule of the sentence's own.
    // `put your foot down on the service road, nobody uses it`: what someone else does
    // is said of them, not asked of the robot.
    let someone = matches!(
        first.text.as_str(),
        "nobody" | "no one" | "everyone" | "everybody" | "someone" | "somebody" | "he" | "she"
    ) || others_move(words);
    // `take it slow, since there are pupils about today`: a time in a reason asks nothing.
    let because = (REASON_WORDS.contains(&first.text.as_str()) || someone)
        && all.get(..i).unwrap_or(&[]).iter().any(|b| b.rules)
        && !words.iter().any(|u| ROBOT.contains(&u.text.as_str()));
    if s.asks && !because {
        return false;
    }
    let before = all.get(..i).unwrap_or(&[]);
    let after_rule = before.iter().any(|b| b.rules);
    let after_named_rule = before.iter().any(|b| b.rules && b.names);
    // `stay on the footpath, there are kids around`: after a rule with its own object,
    // `there are` gives a reason; with none before (`keep left, there are cyclists
    // coming`) it names the object.
    if first.text == "there" {
        return after_named_rule;
    }
    let rule_elsewhere = all.iter().enumerate().any(|(k, b)| k != i && b.rules);
    let opened = opens_reason(&first.text) && first.kind != Kind::Subordinator
        || (first.text == "as" && words.get(1).is_some_and(|n| REASON_SUBJECTS.contains(&n.text.as_str())));
    // `it is slippery` may be one phrase: its first word is the subject.
    let subject = REASON_SUBJECTS.contains(&first.text.as_str())
        || first
            .text
            .split(' ')
            .next()
            .is_some_and(|w| REASON_SUBJECTS.contains(&w));
    // `as you drive off`: a condition on the robot alone, naming nothing, beside a rule.
    let robot_only =
        first.kind == Kind::Subordinator && words.get(1).is_some_and(|n| ROBOT.contains(&n.text.as_str())) && !s.names;
    let pointing = matches!(first.text.as_str(), "it" | "that" | "this");
    // `we've had complaints, it's been a nightmare, so go slowly`: what is said before a
    // `so` that asks something is why it is asked, whatever it names.
    let before_so = all
        .get(i + 1..)
        .unwrap_or(&[])
        .iter()
        .any(|b| b.rules && units.get(b.start).is_some_and(|u| u.text == "so"));
    (opened || subject || robot_only)
        && rule_elsewhere
        && (!s.names || opened || (after_rule && pointing) || after_named_rule || (subject && before_so))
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
    /// The condition goes on after an `and` with a pronoun for its object: everything up
    /// to the next separator describes that object, a speed too (`and they're going fast`).
    chained: bool,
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
        if self.chained {
            return !matches!(unit.kind, Kind::Sep(_));
        }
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
    /// That unit is a verb of giving (`give the other robots a wide berth`).
    given: bool,
    /// The text of the next unit.
    next_text: &'a str,
    /// The previous unit that is not glue is `never`.
    after_never: bool,
    /// The previous unit that is not glue, a motion or a determiner is a negation.
    negated: bool,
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
/// Returns whether what follows is a side, a part or a region: a way to move along.
fn along_a_way(next: Option<Kind>, lex: &Lexicon) -> bool {
    match next {
        Some(Kind::Side(_) | Kind::Part) => true,
        Some(Kind::Object(c)) => lex.is_region(c),
        _ => false,
    }
}

fn reread(unit: &Unit, around: &Around<'_>, condition: Condition, lex: &Lexicon) -> Option<Kind> {
    let after_object = matches!(around.before, Some(Kind::Object(_)));
    match unit.kind {
        // `keep left on the driveway, mind`: a word alone after a comma at the end that
        // only closes the sentence (Welsh, Northern English), not `mind the kids`.
        Kind::Speed(_)
            if CLOSERS.contains(&unit.text.as_str())
                && around.before == Some(Kind::Sep(SepWord::Comma))
                && matches!(around.after, None | Some(Kind::Sep(SepWord::Stop))) =>
        {
            Some(Kind::Glue)
        }
        // `whenever a bed is being wheeled past`: what the condition's object does only
        // says where the rule applies, which the object's box already does.
        Kind::Unknown if condition.object && !after_object => Some(Kind::Glue),
        // `there are children playing`: a participle after an object describes it.
        Kind::Goal if after_object && unit.text.ends_with("ing") => Some(Kind::Det),
        // `the people queueing at the gate`: so does one before the place it happens in.
        Kind::Unsupported | Kind::Motion
            if after_object
                && unit.text.ends_with("ing")
                && (matches!(around.after, Some(Kind::Locative | Kind::Prep)) || around.next_text == "by") =>
        {
            Some(Kind::Det)
        }
        Kind::Det if DEMONSTRATIVES.contains(&unit.text.as_str()) && !before_noun(around.after) => Some(Kind::Pronoun),
        // `pass them pickups on the left`: `them` before a noun is `those`.
        Kind::Pronoun
            if unit.text == "them" && matches!(around.after, Some(Kind::Object(_) | Kind::Unknown | Kind::Det)) =>
        {
            Some(Kind::Det)
        }
        // `near the other robots`, `around that area`: a noun of no object of its own where
        // an object belongs says no more than `it` (a robot-wide rule would be a guess).
        Kind::Generic
            if matches!(around.content_before, Some(Kind::Prep | Kind::Avoid | Kind::Approach)) || around.given =>
        {
            Some(Kind::Pronoun)
        }
        Kind::Goal if around.before == Some(Kind::Copula) => Some(Kind::Det),
        // `keep right on the bike path, eh`: one short new word alone after a comma at the
        // end of a sentence is a tag or a form of address, not an object.
        Kind::Object(c)
            if c >= lex.class_count()
                && around.before == Some(Kind::Sep(SepWord::Comma))
                && matches!(around.after, None | Some(Kind::Sep(SepWord::Stop)))
                && !unit.text.contains(' ')
                && unit.text.chars().count() <= 5 =>
        {
            Some(Kind::Glue)
        }
        // `don't go never on the grass`: a second negation in a row is the first again
        // (negative concord), not its undoing.
        Kind::Neg if unit.text == "never" && around.negated => Some(Kind::Glue),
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
        // `run down the centre of the hallway`, `run down the road`: along a side or a
        // region it is moving, not running something down.
        Kind::Trav(true) if unit.text == "run down" && along_a_way(around.next, lex) => Some(Kind::Motion),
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
        // `keep the hedge close on your left`: `close` before a place or a side is an adverb.
        Kind::Goal
            if unit.text == "close" && matches!(around.next, Some(Kind::Locative | Kind::Side(_) | Kind::Prep)) =>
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
const OPENERS: &[&str] = &["right", "look", "listen", "see"];

/// Words that close a sentence after a comma only as a tag (`keep left, mind`).
const CLOSERS: &[&str] = &["mind"];

/// Determiners that stand for an object when no noun follows (`ease off near those`).
const DEMONSTRATIVES: &[&str] = &["this", "that", "these", "those"];

/// Returns whether a unit of this kind continues a noun phrase.
fn before_noun(kind: Option<Kind>) -> bool {
    matches!(
        kind,
        Some(Kind::Object(_) | Kind::Unknown | Kind::Det | Kind::Generic | Kind::Class(_) | Kind::Part | Kind::Side(_))
    )
}
