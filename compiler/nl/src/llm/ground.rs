//! Holding each value of the model's rules to the words of the sentence, after the
//! checker accepted them.
//!
//! A small model spreads values: it answers `pass the forklifts on the left` with a
//! `speed slow` nobody asked for, gives both rules of `keep right in the corridor and
//! slow down near the patients` the speed of the second clause, and reads `keep the bins
//! on your right` as `side right` although the bins being on the robot's right means the
//! robot passes them on their left (meaning convention 1). The corrections, each from
//! where the sentence states values as the offline parser's lexicon reads them
//! ([`crate::offline::cues`]):
//! - **unstated**: a side, speed or traversability when the sentence has no word for it
//!   at all is dropped (for traversability, an unknown word may be one: `go thrugh`);
//! - **another clause's**: in an answer with several rules, a side, speed or
//!   traversability of a rule
//!   whose object's clauses state some value but not this one is dropped when every
//!   clause that does state it names another rule's object and not this one;
//! - **going around on a side**: a side with `traversable no` is read as convention 3
//!   reads it: negated (`don't pass the truck on the left`) the other side, going around
//!   (`avoid the puddle on the left`) the side alone, a side part of a region avoided
//!   (`avoid the right side of the street`) the other part;
//! - **staying on a region**: a region's only value that would be dropped so is
//!   `traversable yes` (convention 4: `stay on the tarmac` answered with a side);
//! - **unstated use**: a `traversable yes` beside another value, in clauses with no
//!   traversability word or use, is dropped (convention 4: `crawl along the dock`);
//! - **stated speed**: a speed other than the one every speed word of the object's
//!   clauses gives (`walking pace` is slow) becomes that one, unless a clause is negated;
//! - **going around**: a lone rule's `traversable yes` for a sentence whose only such
//!   words go around (`if there's a spill, go around it`) is `no`;
//! - **one rule per object**: rules for the same object that do not conflict merge
//!   (convention 7);
//! - **moved value**: a rule whose only value is a side or traversability the sentence
//!   never states, while its clauses state a speed, takes that speed (`crawl past the
//!   cement mixers`);
//! - **ego frame**: a side right after `your` is where the object named last before it
//!   is; a rule for that object (not a region: a region's side is the part the robot keeps
//!   to) with the very side is flipped.
//!
//! Before the checker runs, [`filled`] gives a rule that sets no field what its clause
//! says, and after it [`respelled`] renames a misspelt unknown object to its class.
//! A correction never empties a rule (a rule keeps its only value), adds a value only
//! in place of one (staying on a region, a moved value), and the corrected rules are compiled again by the same checker. Each is reported (M523).

use super::answer::RawRule;
use super::check::off_sentence;
use crate::offline::{cues, ClauseCues, Cues};
use crate::Tuple;
use compiler::ontology::Ontology;
use vocab::{Kind, Side};

/// A value the correction is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Field {
    Side,
    Speed,
    Trav,
}

impl Field {
    fn name(self) -> &'static str {
        match self {
            Field::Side => "side",
            Field::Speed => "speed",
            Field::Trav => "traversability",
        }
    }

    /// Whether a clause may state this field; for traversability a word the lexicon does
    /// not know may (`go thrugh`).
    fn stated_in(self, clause: &ClauseCues) -> bool {
        match self {
            Field::Side => clause.side,
            Field::Speed => clause.speed,
            Field::Trav => clause.trav || clause.unknown(),
        }
    }

    fn is_set(self, tuple: &Tuple) -> bool {
        match self {
            Field::Side => tuple.side.is_some(),
            Field::Speed => tuple.speed.is_some(),
            Field::Trav => tuple.traversable.is_some(),
        }
    }

    fn clear(self, tuple: &mut Tuple) {
        match self {
            Field::Side => tuple.side = None,
            Field::Speed => tuple.speed = None,
            Field::Trav => tuple.traversable = None,
        }
    }
}

/// Returns the rules with values the sentence does not state dropped and ego-frame sides
/// flipped, and one line per correction (see the module documentation).
pub fn grounded(mut tuples: Vec<Tuple>, sentence: &str, ontology: &Ontology) -> (Vec<Tuple>, Vec<String>) {
    let cues = named_words_known(cues(sentence), &tuples);
    let mut notes = Vec::new();
    for field in [Field::Side, Field::Speed, Field::Trav] {
        let stated = cues.clauses.iter().any(|c| field.stated_in(c));
        for k in 0..tuples.len() {
            let why = if stated {
                other_clauses(field, k, &tuples, &cues, sentence, ontology)
            } else {
                Some("the instruction says nothing of it")
            };
            let Some(why) = why else { continue };
            let Some(tuple) = tuples.get_mut(k).filter(|t| field.is_set(t)) else {
                continue;
            };
            if keeps_a_value(field, tuple) {
                notes.push(format!(
                    "dropped the model's {} for {}: {why}",
                    field.name(),
                    name(tuple)
                ));
                field.clear(tuple);
            } else if field != Field::Trav && stays_on(tuple, &cues, sentence, ontology) {
                notes.push(format!(
                    "took the model's {} for {} as `traversable yes`: {why}, and staying on a region uses it",
                    field.name(),
                    name(tuple)
                ));
                field.clear(tuple);
                tuple.traversable = Some(vocab::Traversable::Yes);
            }
        }
    }
    for tuple in &mut tuples {
        let own = tuple
            .object
            .clone()
            .map(|o| own_clauses(&o, &cues, sentence, ontology))
            .unwrap_or_default();
        notes.extend(unstated_use(tuple, &own));
        notes.extend(stated_speed(tuple, &own));
        notes.extend(moved_to_speed(tuple, &own));
    }
    if let [tuple] = tuples.as_mut_slice() {
        notes.extend(gone_around(tuple, &cues));
    }
    notes.extend(merged(&mut tuples));
    let mut ego: Vec<Option<Side>> = vec![None; tuples.len()];
    for &(at, side) in &cues.ego_sides {
        if let Some(slot) = named_last_before(at, &tuples, sentence, ontology).and_then(|k| ego.get_mut(k)) {
            *slot = Some(side);
        }
    }
    for (tuple, ego) in tuples.iter_mut().zip(ego.iter_mut()) {
        if let Some(note) = around_on_a_side(tuple, *ego, &cues, sentence, ontology) {
            notes.push(note);
            *ego = None;
        }
    }
    for (tuple, ego) in tuples.iter_mut().zip(ego) {
        let Some(side) = ego else { continue };
        if tuple.side == Some(side) && !is_region(tuple, ontology) && !negated(tuple, &cues, sentence, ontology) {
            if let Some(other) = opposite(side) {
                notes.push(format!(
                    "took the model's `side {side}` for {} as the side the robot passes on: `your {side}` is where the object is, so the robot passes it on its {other}",
                    name(tuple)
                ));
                tuple.side = Some(other);
            }
        }
    }
    (tuples, notes)
}

/// Why rule `k`'s value of `field` belongs to another clause, if it does.
fn other_clauses(
    field: Field,
    k: usize,
    tuples: &[Tuple],
    cues: &Cues,
    sentence: &str,
    ontology: &Ontology,
) -> Option<&'static str> {
    let object = tuples.get(k)?.object.as_deref()?;
    if tuples.len() < 2 {
        return None;
    }
    let names = |c: &ClauseCues, o: &str| names(c, o, sentence, ontology);
    let own = own_clauses(object, cues, sentence, ontology);
    let says_something = own.iter().any(|c| c.cue || c.trav);
    if !says_something || own.iter().any(|c| field.stated_in(c)) {
        return None;
    }
    let others = tuples
        .iter()
        .enumerate()
        .filter(|(j, _)| *j != k)
        .filter_map(|(_, t)| t.object.as_deref())
        .filter(|o| *o != object)
        .collect::<Vec<_>>();
    let elsewhere = cues
        .clauses
        .iter()
        .filter(|c| field.stated_in(c))
        .all(|c| !names(c, object) && others.iter().any(|o| names(c, o)));
    elsewhere.then_some("the instruction gives it in a clause about another object")
}

/// Reads a rule with a side and `traversable no` as convention 3 does: negated (`don't
/// pass the truck on the left`, `avoid passing it on the left`) the robot passes on the
/// other side; going around on a side (`avoid the puddle on the left`, `bypass the cones
/// from the right`) gives only the side; avoiding a side of a region (`avoid the right side
/// of the street`) keeps to the other part. Negated, a side after `your` is the side the
/// robot passes on (`don't keep the trolleys on your right`: `side right`). Returns what
/// was corrected.
fn around_on_a_side(
    tuple: &mut Tuple,
    ego: Option<Side>,
    cues: &Cues,
    sentence: &str,
    ontology: &Ontology,
) -> Option<String> {
    let side = tuple.side?;
    let other = opposite(side)?;
    if tuple.traversable != Some(vocab::Traversable::No) {
        return None;
    }
    let object = tuple.object.clone()?;
    let own = own_clauses(&object, cues, sentence, ontology);
    let (negated, avoid, part) = (
        own.iter().any(|c| c.negated),
        own.iter().any(|c| c.avoid),
        own.iter().any(|c| c.side_part),
    );
    let why = if let Some(ego) = ego.filter(|_| negated) {
        tuple.side = Some(ego);
        format!("not keeping it on your {ego} passes it on its {ego}")
    } else if negated {
        tuple.side = Some(other);
        format!("not on the {side} is on the {other}")
    } else if avoid && part {
        tuple.side = Some(other);
        format!("keeping off its {side} part keeps to its {other}")
    } else if avoid {
        format!("going around on the {side} gives only the side")
    } else {
        return None;
    };
    tuple.traversable = None;
    Some(format!(
        "took the model's `side {side}` and `traversable no` for `{object}` as `side {}`: {why}",
        tuple.side.unwrap_or(side)
    ))
}

/// Whether a region's rule whose only value the sentence does not state is staying on
/// the region (convention 4): `stay on the tarmac` answered with `road: side right`, or
/// `stay on the road ... and go slowly near the pickers` with the pickers' speed for the
/// road, is `road: traversable yes`. Not when a clause about it is negated or goes around.
fn stays_on(tuple: &Tuple, cues: &Cues, sentence: &str, ontology: &Ontology) -> bool {
    let Some(object) = tuple.object.as_deref() else {
        return false;
    };
    let own = own_clauses(object, cues, sentence, ontology);
    let plain = !own.is_empty() && own.iter().all(|c| !c.negated && !c.avoid) && own.iter().any(|c| c.trav);
    plain && is_region(tuple, ontology)
}

/// Drops a `traversable yes` the sentence does not state when it says something else of
/// the object (convention 4: `crawl along the loading dock` gives only the speed); a
/// traversability word or a use (`through`, `passable`, `use`, `follow`) states it, and a
/// word the lexicon does not know may (`thrugh`).
fn unstated_use(tuple: &mut Tuple, own: &[&ClauseCues]) -> Option<String> {
    let other_value = tuple.side.is_some() || tuple.speed.is_some();
    let stated = own.iter().any(|c| c.uses || c.unknown());
    if tuple.traversable != Some(vocab::Traversable::Yes) || !other_value || own.is_empty() || stated {
        return None;
    }
    tuple.traversable = None;
    Some(format!(
        "dropped the model's `traversable yes` for {}: the instruction does not say it may be crossed, and says something else of it",
        name(tuple)
    ))
}

/// Gives a rule the speed its object's clauses state when the model gave another: every
/// speed word there agrees (`walking pace` is slow, `pick up the pace` fast, by the
/// lexicon) and no clause is negated.
fn stated_speed(tuple: &mut Tuple, own: &[&ClauseCues]) -> Option<String> {
    let given = tuple.speed?;
    let words = own_speed(own)?;
    // Negated, the words give the other speed (`do not go slow` is normal, `don't go
    // thundering past` slow), as the offline parser reads them.
    let first = if own.iter().any(|c| c.negated) {
        crate::offline::negated_speed(words)?
    } else {
        words
    };
    // Every clause with speed words gives one speed (none mixes two).
    let each = own.iter().filter(|c| c.speed).all(|c| c.speed_value.is_some());
    if !each || first == given {
        return None;
    }
    tuple.speed = Some(first);
    Some(format!(
        "took the model's `speed {given}` for {} as `speed {first}`: that is what the instruction's speed words say",
        name(tuple)
    ))
}

/// Reads a rule whose only value is a side or a traversability its own clauses never
/// state, while they state a speed, as that speed: `crawl past the cement mixers`
/// answered with `traversable yes` is `speed slow`.
fn moved_to_speed(tuple: &mut Tuple, own: &[&ClauseCues]) -> Option<String> {
    let field = match (tuple.side, tuple.speed, tuple.traversable) {
        (Some(_), None, None) => Field::Side,
        (None, None, Some(_)) => Field::Trav,
        _ => return None,
    };
    // Stated in the object's own clauses: another clause's value is no evidence for it
    // (`use the footpath, not the lawn, and go slowly past the bike sheds`).
    let stated = own.iter().any(|c| field.stated_in(c));
    let speed = own_speed(own)?;
    if stated || own.iter().any(|c| c.negated) {
        return None;
    }
    field.clear(tuple);
    tuple.speed = Some(speed);
    Some(format!(
        "took the model's {} for {} as `speed {speed}`: the instruction states no {} but a speed",
        field.name(),
        name(tuple),
        field.name()
    ))
}

/// A lone rule's `traversable yes` for a sentence whose only traversability words go
/// around (`if there's a spill, go around it`, `绕开`) and that is not negated is `no`:
/// going around is never going through.
fn gone_around(tuple: &mut Tuple, cues: &Cues) -> Option<String> {
    let around = cues.clauses.iter().any(|c| c.avoid);
    let through = cues.clauses.iter().any(|c| c.uses || c.negated || c.unknown());
    if tuple.traversable != Some(vocab::Traversable::Yes) || !around || through {
        return None;
    }
    tuple.traversable = Some(vocab::Traversable::No);
    Some(format!(
        "took the model's `traversable yes` for {} as `traversable no`: the instruction says to go around it",
        name(tuple)
    ))
}

/// Merges rules for the same object whose values do not conflict (convention 7: one rule
/// per object), the first one's place kept.
fn merged(tuples: &mut Vec<Tuple>) -> Option<String> {
    let mut out: Vec<Tuple> = Vec::with_capacity(tuples.len());
    let mut merged_any = false;
    for tuple in tuples.drain(..) {
        let same = out
            .iter_mut()
            .find(|t| t.object == tuple.object && t.scope == tuple.scope);
        match same {
            Some(t)
                if fits(t.side, tuple.side) && fits(t.speed, tuple.speed) && fits(t.traversable, tuple.traversable) =>
            {
                t.side = t.side.or(tuple.side);
                t.speed = t.speed.or(tuple.speed);
                t.traversable = t.traversable.or(tuple.traversable);
                t.kind = t.kind.or(tuple.kind);
                merged_any = true;
            }
            _ => out.push(tuple),
        }
    }
    *tuples = out;
    merged_any.then(|| "merged the model's rules for the same object into one".to_string())
}

/// Whether two optional values can merge (equal, or one missing).
fn fits<T: PartialEq>(a: Option<T>, b: Option<T>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => a == b,
        _ => true,
    }
}

/// Fills a rule of the model's that sets no field from its object's clauses: a clause
/// that only uses it gives `traversable yes` (`make sure you use the crossing`), one that
/// only keeps off it `no`, agreeing speed words their speed (not when the clause names
/// another of the rules' objects or a side); a rule still empty for something the sentence
/// does not name is dropped when another rule sets something (`kindly ...` read as an
/// object `kind`). Returns the rules and one line per correction.
pub fn filled(rules: &[RawRule], sentence: &str, ontology: &Ontology) -> (Vec<RawRule>, Vec<String>) {
    let cues = cues(sentence);
    let mut notes = Vec::new();
    let mut out: Vec<RawRule> = rules.to_vec();
    let objects: Vec<String> = rules.iter().filter_map(|r| r.object.clone()).collect();
    for rule in out.iter_mut().filter(|r| r.is_empty()) {
        let Some(object) = rule.object.clone() else { continue };
        let own = own_clauses(&object, &cues, sentence, ontology);
        // A clause that names another of the rules' objects, or states a side, says
        // something the fill cannot tell (`avoid the bin next to the bench`).
        let shared = objects
            .iter()
            .filter(|o| **o != object)
            .any(|o| own.iter().any(|c| names(c, o, sentence, ontology)));
        if shared || own.iter().any(|c| c.side) {
            continue;
        }
        let (uses, keeps_off) = (own.iter().any(|c| c.uses_only), own.iter().any(|c| c.keeps_off));
        if uses != keeps_off {
            rule.traversable = Some(if uses { "yes" } else { "no" }.to_string());
        }
        if let Some(speed) = own_speed(&own).filter(|_| !own.iter().any(|c| c.negated)) {
            rule.speed = Some(speed.to_string());
        }
        if !rule.is_empty() {
            notes.push(format!(
                "gave the model's rule for `{object}`, which set no field, what the instruction's words say of it"
            ));
        }
    }
    // An empty rule for something the sentence does not name says nothing; one for a
    // thing it names is left for the checker (the answer goes back to the model).
    let stray = |r: &RawRule| r.is_empty() && off_sentence(r.object.as_deref(), sentence, ontology).is_some();
    if out.iter().any(|r| !r.is_empty()) {
        for dropped in out.iter().filter(|r| stray(r)) {
            let object = dropped.object.as_deref().unwrap_or("robot");
            notes.push(format!(
                "dropped the model's rule for `{object}`: it sets no field, and the instruction does not name it"
            ));
        }
        out.retain(|r| !stray(r));
    }
    (out, notes)
}

/// Returns the rules with each object the ontology does not know renamed to the class
/// its name is, read with the offline parser's spelling correction (`kdis` is `child`),
/// and one line per rename.
pub fn respelled(mut tuples: Vec<Tuple>, ontology: &Ontology) -> (Vec<Tuple>, Vec<String>) {
    let mut notes = Vec::new();
    for tuple in &mut tuples {
        let Some(object) = tuple.object.clone().filter(|o| ontology.class(o).is_none()) else {
            continue;
        };
        let read = crate::offline::respelled(&object);
        if read == object {
            continue;
        }
        if let Some((class, _)) = ontology.resolve(&read) {
            notes.push(format!(
                "read the model's object `{object}` as `{}` (`{read}`)",
                class.name
            ));
            tuple.object = Some(class.name.clone());
            tuple.kind = None;
        }
    }
    (tuples, notes)
}

/// Whether a clause mentions `object` (by the sentence check's mention rules).
fn names(clause: &ClauseCues, object: &str, sentence: &str, ontology: &Ontology) -> bool {
    sentence
        .get(clause.range.clone())
        .is_some_and(|t| off_sentence(Some(object), t, ontology).is_none())
}

/// The clauses that name `object`.
fn own_clauses<'c>(object: &str, cues: &'c Cues, sentence: &str, ontology: &Ontology) -> Vec<&'c ClauseCues> {
    cues.clauses
        .iter()
        .filter(|c| names(c, object, sentence, ontology))
        .collect()
}

/// The speed the speed words of some clauses give, when every one that gives a single
/// speed gives the same.
fn own_speed(clauses: &[&ClauseCues]) -> Option<vocab::Speed> {
    let mut speeds = clauses.iter().filter(|c| c.speed).filter_map(|c| c.speed_value);
    let first = speeds.next()?;
    speeds.all(|s| s == first).then_some(first)
}

/// Whether a clause that names the rule's object is negated.
fn negated(tuple: &Tuple, cues: &Cues, sentence: &str, ontology: &Ontology) -> bool {
    let Some(object) = tuple.object.as_deref() else {
        return false;
    };
    own_clauses(object, cues, sentence, ontology).iter().any(|c| c.negated)
}

/// Counts the words of the rules' object names as known: only another unknown word (a
/// misspelling, `thrugh`) may state something.
fn named_words_known(mut cues: Cues, tuples: &[Tuple]) -> Cues {
    let names: Vec<String> = tuples
        .iter()
        .filter_map(|t| t.object.as_deref())
        .flat_map(|o| o.split(' '))
        .map(str::to_string)
        .collect();
    let named = |w: &String| names.contains(w) || names.contains(&crate::offline::singular(w));
    for clause in &mut cues.clauses {
        clause.unknown_words.retain(|w| !named(w));
    }
    cues
}

/// Whether the rule keeps a value when `field` is dropped.
fn keeps_a_value(field: Field, tuple: &Tuple) -> bool {
    let values = [tuple.side.is_some(), tuple.speed.is_some(), tuple.traversable.is_some()];
    values.iter().filter(|v| **v).count() > usize::from(field.is_set(tuple))
}

/// The rule whose object the sentence names last before byte `at` (none on a tie).
fn named_last_before(at: usize, tuples: &[Tuple], sentence: &str, ontology: &Ontology) -> Option<usize> {
    let before = sentence.get(..at)?;
    let starts: Vec<usize> = word_starts(before);
    let last_mention = |object: &str| {
        starts
            .iter()
            .rev()
            .find(|&&s| {
                before
                    .get(s..)
                    .is_some_and(|t| off_sentence(Some(object), t, ontology).is_none())
            })
            .copied()
    };
    let mut best: Option<(usize, usize)> = None;
    let mut tie = false;
    for (k, tuple) in tuples.iter().enumerate() {
        let Some(start) = tuple.object.as_deref().and_then(last_mention) else {
            continue;
        };
        match best {
            Some((_, s)) if s == start => tie = true,
            Some((_, s)) if s > start => {}
            _ => {
                best = Some((k, start));
                tie = false;
            }
        }
    }
    best.filter(|_| !tie).map(|(k, _)| k)
}

/// Byte offsets where words start (a letter or digit after anything else).
fn word_starts(text: &str) -> Vec<usize> {
    let mut out = Vec::new();
    let mut prev_word = false;
    for (i, c) in text.char_indices() {
        let word = c.is_alphanumeric();
        if word && (!prev_word || !c.is_ascii()) {
            out.push(i);
        }
        prev_word = word;
    }
    out
}

fn is_region(tuple: &Tuple, ontology: &Ontology) -> bool {
    let known = tuple.object.as_deref().and_then(|o| ontology.class(o)).map(|c| c.kind);
    known.or(tuple.kind) == Some(Kind::Region)
}

fn opposite(side: Side) -> Option<Side> {
    match side {
        Side::Left => Some(Side::Right),
        Side::Right => Some(Side::Left),
        Side::Middle => None,
    }
}

fn name(tuple: &Tuple) -> String {
    match &tuple.object {
        Some(object) => format!("`{object}`"),
        None => "the robot".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vocab::{Scope, Speed, Traversable};

    fn rule(object: &str, side: Option<Side>, speed: Option<Speed>) -> Tuple {
        Tuple {
            object: Some(object.to_string()),
            side,
            speed,
            traversable: None,
            scope: Scope::Offline,
            kind: None,
        }
    }

    fn ground(sentence: &str, tuples: Vec<Tuple>) -> Vec<Tuple> {
        grounded(tuples, sentence, &Ontology::embedded()).0
    }

    #[test]
    fn a_speed_the_sentence_never_states_is_dropped() {
        let got = ground(
            "Pass the forklifts on the left.",
            vec![rule("forklift", Some(Side::Left), Some(Speed::Slow))],
        );
        assert_eq!(got, vec![rule("forklift", Some(Side::Left), None)]);
        let kept = ground(
            "Pass the forklifts on the left, gently.",
            vec![rule("forklift", Some(Side::Left), Some(Speed::Slow))],
        );
        assert_eq!(kept, vec![rule("forklift", Some(Side::Left), Some(Speed::Slow))]);
    }

    #[test]
    fn a_rule_keeps_its_only_value() {
        let only = vec![rule("bench", None, Some(Speed::Slow))];
        assert_eq!(ground("Mind the bench.", only.clone()), only);
        let only = vec![rule("bench", Some(Side::Right), None)];
        assert_eq!(ground("Pass the bench.", only.clone()), only);
    }

    #[test]
    fn a_value_of_another_clause_is_dropped() {
        let got = ground(
            "Keep right in the corridor and slow down near the patients.",
            vec![
                rule("corridor", Some(Side::Right), Some(Speed::Slow)),
                rule("pedestrian", None, Some(Speed::Slow)),
            ],
        );
        assert_eq!(
            got,
            vec![
                rule("corridor", Some(Side::Right), None),
                rule("pedestrian", None, Some(Speed::Slow)),
            ]
        );
    }

    #[test]
    fn a_value_stays_when_its_clause_names_the_object_or_no_object() {
        let both = vec![
            rule("corridor", Some(Side::Right), Some(Speed::Slow)),
            rule("pedestrian", None, Some(Speed::Slow)),
        ];
        let sentence = "Keep right and go slowly in the corridor, and slow down near the patients.";
        assert_eq!(ground(sentence, both.clone()), both);
        let pronoun = vec![
            rule("cyclist", Some(Side::Right), Some(Speed::Slow)),
            rule("pallet", None, Some(Speed::Slow)),
        ];
        let sentence = "When you see cyclists, keep them on your left and go slowly past the pallets.";
        assert_eq!(ground(sentence, pronoun.clone()), pronoun);
    }

    #[test]
    fn a_side_after_your_is_where_the_object_is() {
        let got = ground(
            "Keep the bollards on your right.",
            vec![rule("pole", Some(Side::Right), None)],
        );
        assert_eq!(got, vec![rule("pole", Some(Side::Left), None)]);
        let got = ground(
            "Pass the shelf so that it stays on your left.",
            vec![rule("shelf", Some(Side::Left), None)],
        );
        assert_eq!(got, vec![rule("shelf", Some(Side::Right), None)]);
        let texted = ground(
            "keep the crates on ur left",
            vec![rule("crate", Some(Side::Left), None)],
        );
        assert_eq!(texted, vec![rule("crate", Some(Side::Right), None)]);
        let right_already = vec![rule("bed", Some(Side::Right), None)];
        assert_eq!(
            ground("Keep the beds on your left.", right_already.clone()),
            right_already
        );
    }

    #[test]
    fn the_ego_side_flips_only_the_object_named_last_and_never_a_region() {
        let got = ground(
            "Pass the car on the right and keep the bins on your right.",
            vec![
                rule("car", Some(Side::Right), None),
                rule("trash can", Some(Side::Right), None),
            ],
        );
        assert_eq!(
            got,
            vec![
                rule("car", Some(Side::Right), None),
                rule("trash can", Some(Side::Left), None)
            ]
        );
        let region = vec![rule("road", Some(Side::Right), None)];
        assert_eq!(ground("On the road, keep to your right.", region.clone()), region);
    }

    fn avoided(object: &str, side: Side) -> Tuple {
        Tuple {
            traversable: Some(Traversable::No),
            ..rule(object, Some(side), None)
        }
    }

    #[test]
    fn a_negated_side_is_the_other_side() {
        let got = ground(
            "Don't pass the lorry on the right.",
            vec![avoided("truck", Side::Right)],
        );
        assert_eq!(got, vec![rule("truck", Some(Side::Left), None)]);
        let got = ground("Avoid passing the beds on the left.", vec![avoided("bed", Side::Left)]);
        assert_eq!(got, vec![rule("bed", Some(Side::Right), None)]);
        let got = ground(
            "Please don't keep to the left on the ramp.",
            vec![avoided("ramp", Side::Left)],
        );
        assert_eq!(got, vec![rule("ramp", Some(Side::Right), None)]);
        let kept = vec![rule("cart", Some(Side::Right), None)];
        assert_eq!(ground("Don't keep the trolleys on your right.", kept.clone()), kept);
        for model in [Side::Left, Side::Right] {
            let got = ground("Don't keep the trolleys on your right.", vec![avoided("cart", model)]);
            assert_eq!(got, vec![rule("cart", Some(Side::Right), None)]);
        }
    }

    #[test]
    fn going_around_on_a_side_gives_only_the_side() {
        let got = ground("Avoid the puddle on the left.", vec![avoided("puddle", Side::Left)]);
        assert_eq!(got, vec![rule("puddle", Some(Side::Left), None)]);
        let got = ground("Bypass the trees from the right.", vec![avoided("tree", Side::Right)]);
        assert_eq!(got, vec![rule("tree", Some(Side::Right), None)]);
        let got = ground(
            "Avoid the right side of the street.",
            vec![avoided("road", Side::Right)],
        );
        assert_eq!(got, vec![rule("road", Some(Side::Left), None)]);
        let unchanged = vec![avoided("fence", Side::Left)];
        assert_eq!(
            ground("The fence on the left is off limits.", unchanged.clone()),
            unchanged
        );
    }

    fn trav(object: &str, side: Option<Side>, speed: Option<Speed>, yes: bool) -> Tuple {
        Tuple {
            traversable: Some(if yes { Traversable::Yes } else { Traversable::No }),
            ..rule(object, side, speed)
        }
    }

    #[test]
    fn a_side_with_no_side_word_on_a_region_is_staying_on_it() {
        let got = ground("Stay on the tarmac.", vec![rule("road", Some(Side::Right), None)]);
        assert_eq!(got, vec![trav("road", None, None, true)]);
        let object = vec![rule("bench", Some(Side::Right), None)];
        assert_eq!(ground("Pass the bench.", object.clone()), object);
        let negated = vec![rule("road", Some(Side::Right), None)];
        assert_eq!(ground("Don't go on the road.", negated.clone()), negated);
    }

    #[test]
    fn an_unstated_use_beside_another_value_is_dropped() {
        let got = ground(
            "Crawl along the loading dock.",
            vec![trav("loading bay", None, Some(Speed::Slow), true)],
        );
        assert_eq!(got, vec![rule("loading bay", None, Some(Speed::Slow))]);
        let through = vec![trav("parking lot", None, Some(Speed::Slow), true)];
        assert_eq!(ground("Drive slowly through the car park.", through.clone()), through);
        let only = vec![trav("sidewalk", None, None, true)];
        assert_eq!(ground("Stay on the footpath.", only.clone()), only);
    }

    #[test]
    fn a_speed_the_words_state_otherwise_is_theirs() {
        let got = ground(
            "Keep to a walking pace around the patients.",
            vec![rule("pedestrian", None, Some(Speed::Normal))],
        );
        assert_eq!(got, vec![rule("pedestrian", None, Some(Speed::Slow))]);
        // Negated, the words give the other speed: not slow is normal (convention 2).
        let negated = ground(
            "Don't go slow on the ramp.",
            vec![rule("ramp", None, Some(Speed::Fast))],
        );
        assert_eq!(negated, vec![rule("ramp", None, Some(Speed::Normal))]);
        let kept = vec![rule("child", None, Some(Speed::Slow))];
        assert_eq!(ground("Don't rush past the kids.", kept.clone()), kept);
        // A negation in a reason, after a bracket or `because`, negates no speed word.
        for reason in [
            "Go really slowly near the children (they never look where they're going).",
            "Go really slowly near the children because they never look where they're going.",
        ] {
            assert_eq!(ground(reason, kept.clone()), kept, "{reason}");
        }
        // A negation before the reason word still negates: not fast is slow.
        let got = ground(
            "Don't go fast because of the forklifts.",
            vec![rule("forklift", None, Some(Speed::Fast))],
        );
        assert_eq!(got, vec![rule("forklift", None, Some(Speed::Slow))]);
    }

    #[test]
    fn going_around_is_never_going_through() {
        let got = ground(
            "If there's a spill, go around it.",
            vec![trav("puddle", None, None, true)],
        );
        assert_eq!(got, vec![trav("puddle", None, None, false)]);
        let through = vec![trav("curtain", None, None, true)];
        assert_eq!(
            ground("Go around the bins and through the curtain.", through.clone()),
            through
        );
    }

    #[test]
    fn rules_for_one_object_merge_when_they_agree() {
        let got = ground(
            "Use the zebra crossing and slow down on it.",
            vec![
                trav("crosswalk", None, None, true),
                rule("crosswalk", None, Some(Speed::Slow)),
            ],
        );
        assert_eq!(got, vec![trav("crosswalk", None, Some(Speed::Slow), true)]);
        let conflict = vec![
            rule("crosswalk", None, Some(Speed::Fast)),
            rule("crosswalk", None, Some(Speed::Slow)),
        ];
        assert_eq!(
            ground("Cross fast, then slowly, on the crosswalk.", conflict.clone()),
            conflict
        );
    }

    #[test]
    fn a_traversability_of_another_clause_is_dropped() {
        let got = ground(
            "Slow down near the kids and keep off the playground.",
            vec![
                trav("child", None, Some(Speed::Slow), false),
                trav("playground", None, None, false),
            ],
        );
        assert_eq!(
            got,
            vec![
                rule("child", None, Some(Speed::Slow)),
                trav("playground", None, None, false)
            ]
        );
    }

    #[test]
    fn an_unstated_only_value_beside_a_stated_speed_is_that_speed() {
        let got = ground(
            "Crawl past the cement mixers.",
            vec![trav("cement mixer", None, None, true)],
        );
        assert_eq!(got, vec![rule("cement mixer", None, Some(Speed::Slow))]);
        // Only the object's own clauses count: the lawn's `not` says nothing of the sheds.
        let got = ground(
            "Keep off the lawn and crawl past the bike sheds.",
            vec![trav("grass", None, None, false), trav("bike shed", None, None, false)],
        );
        assert_eq!(
            got,
            vec![
                trav("grass", None, None, false),
                rule("bike shed", None, Some(Speed::Slow))
            ]
        );
    }

    #[test]
    fn a_speed_word_inside_a_name_states_no_speed() {
        // `barrel` alone is fast; in `the beer barrels` it is part of a name.
        let kept = vec![rule("beer barrel", None, Some(Speed::Slow))];
        assert_eq!(ground("Near the beer barrels, go slowly.", kept.clone()), kept);
    }

    fn raw(object: &str) -> RawRule {
        RawRule {
            object: Some(object.to_string()),
            side: None,
            speed: None,
            traversable: None,
            scope: None,
            kind: None,
        }
    }

    #[test]
    fn an_empty_rule_takes_what_its_clause_says() {
        let o = Ontology::embedded();
        let (got, notes) = filled(&[raw("crosswalk")], "Make sure you use the crossing.", &o);
        assert_eq!(got.first().and_then(|r| r.traversable.as_deref()), Some("yes"));
        assert_eq!(notes.len(), 1);
        let (got, _) = filled(&[raw("pigeon")], "Go slowly past the pigeons.", &o);
        assert_eq!(got.first().and_then(|r| r.speed.as_deref()), Some("slow"));
        // A clause naming another of the rules' objects cannot tell.
        let mut bin = raw("trash can");
        bin.traversable = Some("no".into());
        let (got, _) = filled(&[bin.clone(), raw("bench")], "Avoid the bin next to the bench.", &o);
        assert_eq!(got, vec![bin.clone(), raw("bench")]);
        // An empty rule for something the sentence does not name goes.
        let (got, _) = filled(&[bin.clone(), raw("kind")], "Kindly avoid the bins.", &o);
        assert_eq!(got, vec![bin]);
    }

    #[test]
    fn a_misspelt_unknown_object_is_the_class_it_spells() {
        let (got, notes) = respelled(vec![rule("kdis", None, Some(Speed::Slow))], &Ontology::embedded());
        assert_eq!(got, vec![rule("child", None, Some(Speed::Slow))]);
        assert_eq!(notes.len(), 1);
        let unknown = vec![rule("cement mixer", None, Some(Speed::Slow))];
        assert_eq!(respelled(unknown.clone(), &Ontology::embedded()).0, unknown);
    }

    #[test]
    fn notes_say_what_was_corrected() {
        let (_, notes) = grounded(
            vec![Tuple {
                traversable: Some(Traversable::No),
                ..rule("puddle", None, Some(Speed::Slow))
            }],
            "Avoid the puddles.",
            &Ontology::embedded(),
        );
        assert_eq!(
            notes,
            ["dropped the model's speed for `puddle`: the instruction says nothing of it"]
        );
    }
}
