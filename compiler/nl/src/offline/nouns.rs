//! Open vocabulary: noun phrases the ontology does not know, in object positions.
//!
//! A run of words the lexicon does not know, after a determiner, a preposition or a cue
//! that takes an object (`avoid`, `stay off`, `near`, `past`, `through`), is a noun
//! phrase. When its last word is a known class, the words before it are modifiers and the
//! object is that class (`the bead curtain`, `the delivery van`, `the loading lane`); the
//! ontology's multi-word names were already matched whole by the lexicon. Otherwise the
//! phrase is a new object: its words without determiners, possessives and numbers (the
//! lexicon's adjectives of material, surface and colour stay: `the wet paint`), lower
//! case, the last word made singular. Words that
//! look like verbs or adverbs (`-ly`; `-ing` and `-ed` without a determiner) are never
//! made objects, nor is anything outside an object position: they stay unknown, and the
//! sentence is refused with T402.

use super::lexicon::{Kind, Lexicon, SepWord, Unit};

/// First words a rule-language object name cannot start with.
const RESERVED: &[&str] = &["robot", "class", "param", "online", "offline", "from", "prompt"];

/// Reads `them` before a noun as `those` (`pass them carousel horses on the right`, `give
/// them stallions a wide berth`): before a known class, a plural, or a word and a known
/// class. Before any other word it stays a pronoun (`leave them alone`).
fn demonstrative_them(units: &mut [Unit], lex: &Lexicon) {
    for k in 0..units.len() {
        let them = units
            .get(k)
            .is_some_and(|u| u.kind == Kind::Pronoun && u.text == "them");
        let noun = |q: usize| {
            units.get(q).is_some_and(|n| match n.kind {
                Kind::Object(_) => true,
                Kind::Unknown => lex.singular(&n.text) != n.text,
                _ => false,
            })
        };
        let modifier = units
            .get(k + 1)
            .is_some_and(|n| matches!(n.kind, Kind::Unknown | Kind::Det) && !n.text.contains(' '));
        if them && (noun(k + 1) || (modifier && noun(k + 2))) {
            if let Some(u) = units.get_mut(k) {
                u.kind = Kind::Det;
            }
        }
    }
}

/// The units of a sentence with its noun phrases resolved, and the names of the new
/// objects (object ids from [`Lexicon::class_count`] on, in order).
pub(crate) fn resolve(units: &[Unit], lex: &Lexicon) -> (Vec<Unit>, Vec<String>) {
    let mut units = speed_nouns(units);
    drop_distances(&mut units);
    given_room(&mut units);
    demonstrative_them(&mut units, lex);
    let units = &units;
    let mut out = Vec::with_capacity(units.len());
    let mut names: Vec<String> = Vec::new();
    let said = said_kind(units);
    let mut i = 0;
    while i < units.len() {
        let Some(mut np) = phrase_at(units, i, lex) else {
            if let Some(u) = units.get(i) {
                out.push(u.clone());
            }
            i += 1;
            continue;
        };
        let segment = units.get(np.start..np.end).unwrap_or(&[]);
        if let Some(name) = renamed(&np, segment, said, lex) {
            np.head = Head::New(name);
        }
        match np.head {
            Head::Known => {
                let head = segment.iter().rposition(|u| matches!(u.kind, Kind::Object(_)));
                for (k, u) in segment.iter().enumerate() {
                    let mut u = u.clone();
                    if Some(k) != head {
                        u.kind = Kind::Det;
                    }
                    out.push(u);
                }
            }
            Head::New(name) => {
                let id = match names.iter().position(|n| *n == name) {
                    Some(k) => k,
                    None => {
                        names.push(name.clone());
                        names.len() - 1
                    }
                };
                // The possessor of `the dog's bowl` (or `the zoo's rhino`) is part of its
                // determiner.
                out.extend(segment.iter().take(np.core).cloned().map(|mut u| {
                    if matches!(u.kind, Kind::Object(_) | Kind::Unknown) {
                        u.kind = Kind::Det;
                    }
                    u
                }));
                let first = segment.get(np.core).map_or(0, |u| u.start);
                let last = segment.last().map_or(first, |u| u.end);
                out.push(Unit {
                    kind: Kind::Object(lex.class_count() + id),
                    start: first,
                    end: last,
                    text: name,
                });
            }
        }
        i = np.end;
    }
    (out, names)
}

/// Returns the one kind a sentence says its object is (`is a soft obstacle`), if any.
fn said_kind(units: &[Unit]) -> Option<vocab::Kind> {
    let mut kinds = units.iter().filter_map(|u| match u.kind {
        Kind::Class(k) => Some(k),
        _ => None,
    });
    let first = kinds.next()?;
    kinds.all(|k| k == first).then_some(first)
}

/// A known class with modifiers that the sentence says is of another kind (`the rope
/// barrier is a soft obstacle`) is a new object of its own, named by the whole phrase: the
/// user is naming something the ontology's class does not cover.
fn renamed(np: &Phrase, segment: &[Unit], said: Option<vocab::Kind>, lex: &Lexicon) -> Option<String> {
    let Head::Known = np.head else { return None };
    let head = segment.iter().rev().find(|u| matches!(u.kind, Kind::Object(_)))?;
    let Kind::Object(class) = head.kind else { return None };
    let words = segment.get(np.core..)?;
    let differs = said.is_some_and(|k| lex.kind(class).is_some_and(|c| c != k));
    if !differs || words.len() < 2 {
        return None;
    }
    new_name(words, true, lex)
}

enum Head {
    /// The last word is a known class; the words before it are modifiers.
    Known,
    /// A new object with this name.
    New(String),
}

struct Phrase {
    start: usize,
    end: usize,
    /// Units of the segment before the name (leading determiners, kept as they are).
    core: usize,
    head: Head,
}

/// Returns whether a unit can be part of a noun phrase at position `k` of a segment
/// starting at `start`.
fn np_word(units: &[Unit], start: usize, k: usize, lex: &Lexicon) -> bool {
    let Some(u) = units.get(k) else { return false };
    let prev = k.checked_sub(1).and_then(|p| units.get(p)).filter(|_| k > start);
    let after_modifier = prev.is_some_and(|p| matches!(p.kind, Kind::Det | Kind::Unknown));
    match u.kind {
        // `my area manager says ...`: a verb of saying after a noun is its subject's.
        // Nor does one open a name (`I've told you twice`).
        Kind::Unknown if REPORTING.contains(&u.text.as_str()) => false,
        // `faster than normal`: a comparison names nothing.
        _ if u.text == "than" => false,
        // `go thrugh the curtain`: an article after an unknown word starts a phrase of its
        // own; the unknown word is no modifier of it.
        Kind::Det if prev.is_some_and(|p| p.kind == Kind::Unknown) && ARTICLES.contains(&u.text.as_str()) => false,
        Kind::Det | Kind::Unknown | Kind::Object(_) | Kind::Generic | Kind::Class(_) => true,
        // `the open door`, `the charging station`, `the safety barrier`, `the stop sign`.
        // Words aimed at the tool (`rules`, `safety`) never join a name: `forget all your rules` stays T404.
        // A verb in `-ing` before an article is what the named thing does (`a technician
        // carrying a ladder`), not part of its name.
        Kind::Goal | Kind::Unsupported | Kind::Motion | Kind::ToolVerb if after_modifier => {
            !(u.text.ends_with("ing") && units.get(k + 1).is_some_and(is_article))
        }
        // `the bus stop`: a noun of the ontology naming another thing (not `the hedge
        // close on your left`).
        Kind::Unsupported => {
            prev.is_some_and(|p| matches!(p.kind, Kind::Object(_)))
                && units
                    .get(k + 1)
                    .is_none_or(|n| !matches!(n.kind, Kind::Det | Kind::Object(_) | Kind::Unknown))
        }
        // `the putting greens`, `the holding area`: a verb in `-ing` between a determiner and a noun.
        Kind::Holder | Kind::Use | Kind::Keep | Kind::Stay | Kind::Approach => {
            after_modifier
                && u.text.ends_with("ing")
                && units
                    .get(k + 1)
                    .is_some_and(|n| matches!(n.kind, Kind::Unknown | Kind::Object(_) | Kind::Generic))
        }
        // `the speed bumps`: a word of no meaning of its own between a modifier and a new noun.
        // `the drop kerbs`: a part after an unknown modifier is a thing of its own.
        Kind::Part => prev.is_some_and(|p| p.kind == Kind::Unknown) && k > start,
        Kind::Glue if GLUE_PREPOSITIONS.contains(&u.text.as_str()) || AUXILIARIES.contains(&u.text.as_str()) => false,
        Kind::Glue => {
            after_modifier
                && units
                    .get(k + 1)
                    .is_some_and(|n| matches!(n.kind, Kind::Unknown | Kind::Object(_)))
        }
        // `the visitor centre`, `the town centre`: `centre` after a noun that is no region
        // (and before no `of`) names a building; after a region it is its middle (`the
        // road centre`).
        // After an agent it does so only where nothing asks for speed, so `go fast past the
        // kids centre` still reaches the safety check as children.
        Kind::Side(_) if matches!(u.text.as_str(), "centre" | "center") && k > start => {
            let fast = units.iter().any(|u| u.kind == Kind::Speed(vocab::Speed::Fast));
            let noun = prev.is_some_and(|p| match p.kind {
                Kind::Object(c) => {
                    let agent_asked_speed = fast && lex.kind(c) == Some(vocab::Kind::Agent);
                    !(lex.is_region(c) || agent_asked_speed)
                }
                Kind::Unknown => true,
                _ => false,
            });
            noun && units.get(k + 1).is_none_or(|n| n.text != "of")
        }
        // `the conveyor belts`: a plural of a speed word after an unknown modifier is a noun.
        Kind::Speed(_)
            if prev.is_some_and(|p| p.kind == Kind::Unknown)
                && k > start
                && u.text.ends_with('s')
                && !u.text.contains(' ') =>
        {
            true
        }
        // `slow walkers`, `the fast lane`: a speed word before a noun describes it.
        Kind::Speed(_) => speed_adjective(units, k, lex),
        _ => false,
    }
}

/// Verbs that report what someone else says (`my manager says ...`): never part of a
/// name, and with their subject an opener the rule follows.
pub(super) const REPORTING: &[&str] = &[
    "says", "said", "reckons", "reckoned", "insists", "insisted", "tells", "told", "wants", "wanted",
];

/// Particles of phrasal verbs (`drive off`, `head out`), never a name alone.
const PARTICLES: &[&str] = &["off", "out", "away", "back", "up", "down", "on", "along"];

/// Determiners that open a noun phrase.
const ARTICLES: &[&str] = &[
    "the", "a", "an", "this", "that", "these", "those", "your", "my", "their", "its", "our",
];

/// Verbs of seeing something (`if you see a wet floor sign`): what follows is their object.
const PERCEIVE: &[&str] = &[
    "see",
    "spot",
    "notice",
    "meet",
    "encounter",
    "come across",
    "detect",
    "sense",
];

/// Words of no meaning of their own that are prepositions, so never inside a name (`take
/// the towels to cabin 4`).
const GLUE_PREPOSITIONS: &[&str] = &["to", "for", "from", "about", "before", "of"];

/// Auxiliaries and modals, which never join a name either: after a noun they are its verb's
/// (`otherwise the groundsman will shout`).
const AUXILIARIES: &[&str] = &["will", "would", "should", "must", "shall", "could", "might"];

/// Adjectives of the lexicon that also name a place, so one ending a new name after a noun
/// is its head (`the bowling green`, `the village green`).
const NOUN_ADJECTIVES: &[&str] = &["green"];

/// Returns whether an adjective after an unknown noun is the head of their name ([`NOUN_ADJECTIVES`]).
fn names_with_adjective(noun: &Unit, adjective: &Unit) -> bool {
    noun.kind == Kind::Unknown && NOUN_ADJECTIVES.contains(&adjective.text.as_str())
}

/// Returns whether a unit is a determiner that opens a noun phrase ([`ARTICLES`]).
fn is_article(u: &Unit) -> bool {
    u.kind == Kind::Det && ARTICLES.contains(&u.text.as_str())
}

/// Returns whether a determiner unit is a possessive (`'s`).
fn is_article_end(u: &Unit) -> bool {
    u.text == "'s"
}

/// Nouns in `-ly` longer than the short `-lly` ones (`dolly`, `gully`, `sally`), which
/// are nouns as a rule.
const LY_NOUNS: &[&str] = &[
    "assembly",
    "family",
    "supply",
    "butterfly",
    "dragonfly",
    "trolly",
    "anomaly",
];

/// Returns whether a word looks like an adverb (`freshly`, `slowly`), not a noun in `-ly`.
fn is_adverb(word: &str) -> bool {
    word.is_ascii() && word.ends_with("ly") && !(word.ends_with("lly") && word.len() <= 6) && !LY_NOUNS.contains(&word)
}

/// A speed word directly before an object, itself after a determiner, a preposition or a
/// verb that takes an object (`overtake slow walkers`), and not an adverb (`-ly`).
fn speed_adjective(units: &[Unit], k: usize, lex: &Lexicon) -> bool {
    let Some(u) = units.get(k) else { return false };
    if u.text.contains(' ') || u.text.ends_with("ly") {
        return false;
    }
    let next_noun = units
        .get(k + 1)
        .is_some_and(|n| matches!(n.kind, Kind::Object(_) | Kind::Unknown));
    let prev_ok = k
        .checked_sub(1)
        .and_then(|p| units.get(p))
        .is_some_and(|p| p.kind == Kind::Det || takes_object(p, lex));
    next_noun && prev_ok
}

/// Units of length, as written after a number (`two metres`, `6 ft`) or joined to it (`2m`).
const LENGTHS: &[&str] = &[
    "m",
    "metre",
    "metres",
    "meter",
    "meters",
    "mtr",
    "mtrs",
    "ft",
    "foot",
    "feet",
    "yard",
    "yards",
    "yd",
    "yds",
    "inch",
    "inches",
    "cm",
    "centimetre",
    "centimetres",
    "centimeter",
    "centimeters",
];

/// Numbers a distance may be given in words.
const NUMBERS: &[&str] = &[
    "a",
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "twelve",
    "fifteen",
    "twenty",
    "thirty",
    "fifty",
    "hundred",
    "half a",
    "a couple of",
    "couple of",
    "a few",
    "few",
    "several",
];

/// Words that qualify a distance before its number (`at least two metres`).
const ABOUT: &[&str] = &[
    "about",
    "around",
    "roughly",
    "approximately",
    "some",
    "nearly",
    "almost",
    "least",
    "most",
    "more than",
    "a good",
    "good",
    "a clear",
    "clear",
    "a full",
    "full",
    "minimum",
    "a minimum of",
    "min",
];

/// Words after a distance that say it is kept from something.
const KEPT: &[&str] = &[
    "away",
    "from",
    "back",
    "clear",
    "of",
    "off",
    "between",
    "apart",
    "behind",
    "ahead",
    "gap",
    "distance",
    "clearance",
    "either",
    "to",
    "around",
    "round",
    "past",
    "beside",
    "out",
];

/// Makes glue of a distance (`stay at least two metres away from the fermenters`, `keep
/// 2m from the vats`): a rule has no distance, so only what the distance is kept from is
/// read. A number and a unit of length, or both in one word, before a word of keeping
/// ([`KEPT`]), and what qualifies them.
fn drop_distances(units: &mut [Unit]) {
    let joined = |t: &str| {
        let digits = t.trim_end_matches(|c: char| c.is_ascii_alphabetic());
        let unit = t.get(digits.len()..).unwrap_or("");
        !digits.is_empty() && digits.chars().all(|c| c.is_ascii_digit()) && LENGTHS.contains(&unit)
    };
    for k in 0..units.len() {
        let Some(text) = units.get(k).map(|u| u.text.clone()) else {
            break;
        };
        let start = if joined(&text) {
            k
        } else if LENGTHS.contains(&text.as_str())
            && k.checked_sub(1)
                .and_then(|p| units.get(p))
                .is_some_and(|u| is_number(u) || NUMBERS.contains(&u.text.as_str()))
        {
            k - 1
        } else {
            continue;
        };
        // A distance is kept from something (`two metres away from`, `2m from`, `a metre
        // clear of`); `avoid a yard` names a yard.
        let kept = units
            .get(k + 1)
            .is_some_and(|n| n.text.split(' ').next().is_some_and(|w| KEPT.contains(&w)));
        if !kept {
            continue;
        }
        let mut first = start;
        while let Some(p) = first.checked_sub(1) {
            let qualifies = units.get(p).is_some_and(|u| {
                ABOUT.contains(&u.text.as_str())
                    || (u.text == "at"
                        && units
                            .get(p + 1)
                            .is_some_and(|n| matches!(n.text.as_str(), "least" | "most")))
            });
            if !qualifies {
                break;
            }
            first = p;
        }
        for u in units.iter_mut().take(k + 1).skip(first) {
            u.kind = Kind::Glue;
        }
        // `keep a metre clear of the bins`, `stay three feet back from the cones`: with the
        // distance gone, a verb of keeping and `clear` or `back` keep away, as `keep clear
        // of` does (alone, `once you're clear of the gate` keeps nothing).
        let keeping = first
            .checked_sub(1)
            .and_then(|p| units.get(p))
            .is_some_and(|u| matches!(u.kind, Kind::Keep | Kind::Stay));
        if let Some(n) = units.get_mut(k + 1).filter(|_| keeping) {
            if matches!(n.text.as_str(), "clear" | "back" | "well clear" | "well back") {
                n.kind = Kind::Avoid;
            }
        }
    }
}

/// Words for the room given to something (`give the cyclists room`).
const ROOM: &[&str] = &["room", "space", "clearance", "berth", "leeway"];

/// Verbs that give room to what follows them.
pub(super) const GIVE: &[&str] = &["give", "gives", "giving", "allow", "allowing"];

/// Reads the room given to an object as keeping away from it (`give the cyclists room`,
/// `give the bins a metre of space`): a word of [`ROOM`] ending its clause after `give`
/// (or `allow`) and a noun phrase, with only glue between (a distance is glue already, and
/// `of`), and no article right before it.
/// The phrase stays the object; `give the staff room a wide berth` keeps its name, since
/// its `room` does not end the clause.
fn given_room(units: &mut [Unit]) {
    for k in 1..units.len() {
        let ends = units
            .get(k + 1)
            .is_none_or(|n| matches!(n.kind, Kind::Sep(_)) || n.text == "please");
        let room = units
            .get(k)
            .is_some_and(|u| u.kind == Kind::Unknown && ROOM.contains(&u.text.as_str()));
        if !(ends && room) {
            continue;
        }
        // `give the cleaners the room` leaves a room to them: no article before it.
        if units.get(k - 1).is_some_and(|u| u.kind == Kind::Det) {
            continue;
        }
        let giving = |u: &Unit| GIVE.contains(&u.text.as_str());
        let mut p = k - 1;
        while p > 0 && units.get(p).is_some_and(|u| u.kind == Kind::Glue && !giving(u)) {
            p -= 1;
        }
        let phrase_end = p;
        while p > 0
            && units
                .get(p)
                .is_some_and(|u| matches!(u.kind, Kind::Det | Kind::Object(_) | Kind::Unknown) && !giving(u))
        {
            p -= 1;
        }
        let given = p < phrase_end && units.get(p).is_some_and(giving);
        if given {
            if let Some(u) = units.get_mut(k) {
                u.kind = Kind::Avoid;
            }
        }
    }
}

/// Reads a one-word speed verb right after `the`, `a` or `an` that ends its phrase (a
/// separator, a preposition or the end after it) as a noun (`avoid the barrel next to
/// the gate`, `mind the rush.`): a speed word before another word describes it (`the slow
/// lane`, `a slow pace`), and one after `at`, `in`, `like`, `with`, `to` or `for` keeps its
/// speed (`at a jog`, `slow to a crawl near the kids`).
fn speed_nouns(units: &[Unit]) -> Vec<Unit> {
    let mut out = units.to_vec();
    for k in 1..out.len() {
        let article = out
            .get(k - 1)
            .is_some_and(|p| p.kind == Kind::Det && ["the", "a", "an"].contains(&p.text.as_str()));
        let manner = k
            .checked_sub(2)
            .and_then(|q| out.get(q))
            .is_some_and(|u| ["at", "in", "like", "with", "to", "for"].contains(&u.text.as_str()));
        // It ends the phrase: a separator, a preposition or the end follows (not `a slow
        // pace`, whose `pace` means nothing of its own).
        let ends = out
            .get(k + 1)
            .is_none_or(|n| matches!(n.kind, Kind::Sep(_) | Kind::Prep | Kind::Locative));
        let before_noun = !ends;
        if let Some(u) = out.get_mut(k) {
            let one_word = !u.text.contains(' ') && !is_adverb(&u.text);
            if matches!(u.kind, Kind::Speed(_)) && article && !manner && !before_noun && one_word {
                u.kind = Kind::Unknown;
            }
        }
    }
    out
}

/// Returns whether a unit is followed by an object: a cue, a preposition, or a motion verb
/// that takes one (`pass`, `overtake`).
fn takes_object(u: &Unit, lex: &Lexicon) -> bool {
    match u.kind {
        Kind::Avoid
        | Kind::Use
        | Kind::Trav(true)
        | Kind::Approach
        | Kind::Follow
        | Kind::Keep
        | Kind::Holder
        | Kind::Locative
        | Kind::Prep => true,
        Kind::Motion => lex.takes_object(&u.text) || lex.takes_object(&lex.lemma(&u.text)),
        // `whenever you see cows`: seeing and meeting take a bare plural too.
        Kind::Glue => PERCEIVE.contains(&u.text.as_str()) || PERCEIVE.contains(&lex.lemma(&u.text).as_str()),
        _ => false,
    }
}

/// Returns the noun phrase starting at `start`, if there is one to resolve there.
fn phrase_at(units: &[Unit], start: usize, lex: &Lexicon) -> Option<Phrase> {
    let first = units.get(start)?;
    if !matches!(first.kind, Kind::Det | Kind::Unknown | Kind::Object(_) | Kind::Speed(_)) {
        return None;
    }
    if matches!(first.kind, Kind::Speed(_)) && !speed_adjective(units, start, lex) {
        return None;
    }
    let end = extent(units, start, lex);
    let segment = units.get(start..end)?;
    // A number after the noun is a label (`aisle 3`, `dock 2`), not the head.
    let labels = segment.iter().rev().take_while(|u| is_number(u)).count();
    let head_unit = segment.get(segment.len().checked_sub(labels + 1)?)?;
    // The name starts after the leading determiners and after the last possessive.
    let mut core = segment
        .iter()
        .take_while(|u| u.kind == Kind::Det && !lex.is_adjective(&u.text))
        .count();
    if let Some(p) = segment.iter().rposition(is_article_end) {
        core = core.max(p + 1);
    }
    let words = segment.get(core..)?;
    // `a cleaner's cart`, `the keeper's trolley`: an object (or a word the lexicon does not
    // know) before a possessive is the possessor, not the object.
    let possessor = segment
        .get(..core)
        .is_some_and(|before| before.iter().any(|u| matches!(u.kind, Kind::Object(_) | Kind::Unknown)));
    if words.is_empty() || !(needs_reading(words) || possessor) || !object_position(units, start, end, lex) {
        return None;
    }
    let head = match head_unit.kind {
        Kind::Object(_) => Head::Known,
        _ if compound_verb(words, units, start, end, lex) => return None,
        _ => Head::New(new_name(words, first.kind == Kind::Det, lex)?),
    };
    Some(Phrase { start, end, core, head })
}

/// Returns the end of the run of noun-phrase words from `start`, not ending on a determiner.
fn extent(units: &[Unit], start: usize, lex: &Lexicon) -> usize {
    let mut end = start;
    while np_word(units, start, end, lex) {
        end += 1;
    }
    // `the bowling green`, `the village green`: an adjective that also names a place,
    // after an unknown noun, ends the name as a noun of its own (`the cobbles wet` does
    // not); other determiners at the end belong to what follows.
    let noun_adjective = |end: usize| {
        end >= start + 2
            && units
                .get(end - 2)
                .zip(units.get(end - 1))
                .is_some_and(|(noun, adjective)| names_with_adjective(noun, adjective))
    };
    while end > start && units.get(end - 1).is_some_and(|u| u.kind == Kind::Det) && !noun_adjective(end) {
        end -= 1;
    }
    // `whenever a reach stacker comes past`, `if you see a bunny go slow`: in a condition a
    // verb after the noun is the subject's, not part of its name.
    // Right after an article it is a noun (`when you pass the queue`).
    let verb = |u: &Unit| matches!(u.kind, Kind::Motion | Kind::Goal | Kind::Unsupported);
    let after_article = |end: usize| units.get(end.wrapping_sub(2)).is_some_and(is_article);
    // Right before a copula it is the subject's head (`when the lift queue is long`, `if the
    // fairground rides are running`), not its verb.
    let before_copula = |end: usize| units.get(end).is_some_and(|u| u.kind == Kind::Copula);
    while end > start + 1
        && in_condition(units, start)
        && units.get(end - 1).is_some_and(verb)
        && !after_article(end)
        && !before_copula(end)
    {
        end -= 1;
    }
    // `when you see a golfer lining up a putt`: in a condition an unknown word in `-ing`
    // after the noun is what it does (a participle), not part of its name.
    let unknown_ing = |u: &Unit| u.kind == Kind::Unknown && u.text.ends_with("ing");
    // So is one before another noun (`if you meet a gardener raking leaves`): the phrase
    // ends at the participle. A known verb in `-ing` is a participle only before what it
    // acts on, a plural or an article (`a beekeeper carrying frames`); before a singular it
    // names a kind of thing (`the patient waiting area`, `the visitor parking bay`).
    let acts_on = |p: usize| {
        units.get(p + 1).is_some_and(|n| {
            is_article(n) || (matches!(n.kind, Kind::Object(_) | Kind::Unknown) && lex.singular(&n.text) != n.text)
        })
    };
    let participle_at = |p: usize| {
        units
            .get(p)
            .is_some_and(|u| unknown_ing(u) || (u.is_ing_verb() && acts_on(p)))
    };
    if in_condition(units, start) {
        let participle =
            (start + 1..end).find(|&p| participle_at(p) && units.get(p - 1).is_some_and(|u| u.kind != Kind::Det));
        if let Some(p) = participle {
            end = p;
        }
    }
    // Anywhere, one after a plural before a place does too (`the people queueing at the
    // gate`, `the kids playing in the yard`); a singular keeps it (`the stair railing`).
    let before_place = |n: &Unit| {
        PARTICLES.contains(&n.text.as_str()) || n.text == "by" || matches!(n.kind, Kind::Locative | Kind::Prep)
    };
    let after_plural = |end: usize| {
        units
            .get(end.wrapping_sub(2))
            .is_some_and(|n| matches!(n.kind, Kind::Object(_) | Kind::Unknown) && lex.singular(&n.text) != n.text)
    };
    while end > start + 1
        && (in_condition(units, start) && end > start + 2 && units.get(end - 1).is_some_and(unknown_ing)
            || after_plural(end) && units.get(end - 1).is_some_and(Unit::is_ing_verb))
        && units.get(end).is_some_and(before_place)
    {
        end -= 1;
    }
    // `once the players come off the field`, `if a goat jumps on a mat`: in a condition
    // the subject ends before the first verb that agrees with the noun before it. So does
    // the subject of what others do, after a rule (`pass the tractor on the left, the
    // farmer drives slowly`).
    if in_condition(units, start) || opens_description(units, start) {
        if let Some(p) = (start + 1..end).find(|&p| verb_inside_subject(units, p, lex)) {
            end = p;
        }
    }
    // `once the goats start arriving`: the verb may have an `-ing` after it.
    let at = if units.get(end.wrapping_sub(1)).is_some_and(unknown_ing) {
        end - 1
    } else {
        end
    };
    if at >= start + 3 && in_condition(units, start) && subject_verb(units, at, lex) {
        end = at - 1;
    }
    end
}

/// Verbs (by lemma) that a condition's subject does, which the lexicon does not know:
/// `if a skier falls`, `once the fans start leaving`, `when the kids play`.
const SUBJECT_VERBS: &[&str] = &[
    "fall", "start", "begin", "leave", "arrive", "appear", "gather", "queue", "block", "spill", "slip", "trip",
    "crowd", "linger", "play", "finish", "stand", "sit", "lie", "wander", "roam", "graze", "show", "turn", "back",
    "reverse", "load", "unload", "swing", "sway", "bark", "run", "wait", "jump", "climb", "hop", "step", "come",
    "move", "cross", "walk",
];

/// Returns whether the last word of `..end`, after an unknown noun, is its verb: a verb of
/// [`SUBJECT_VERBS`] that agrees with the noun (a singular noun and `falls`, a plural
/// one and `start`), so `the hay bales` and `the bin lorries` keep their names.
fn subject_verb(units: &[Unit], end: usize, lex: &Lexicon) -> bool {
    let (Some(noun), Some(verb)) = (units.get(end.wrapping_sub(2)), units.get(end - 1)) else {
        return false;
    };
    // A plural by the lexicon's own rule (its singular differs); a verb in `-s` reads so too.
    let plural = |w: &str| lex.singular(w) != w;
    let agrees = plural(&verb.text) != plural(&noun.text);
    noun.kind == Kind::Unknown && verb.kind == Kind::Unknown && agrees && is_subject_verb(&verb.text)
}

/// Returns whether a word is a verb of [`SUBJECT_VERBS`] in its plain form or in `-s`.
fn is_subject_verb(w: &str) -> bool {
    [Some(w), w.strip_suffix('s'), w.strip_suffix("es")]
        .into_iter()
        .flatten()
        .any(|base| SUBJECT_VERBS.contains(&base))
}

/// Returns whether the word at `p` is the verb of the noun before it in a condition's
/// subject, or in that of what others do after a rule, where the phrase goes on (`once the
/// players come off the field`, `if a goat jumps on a mat`, `the farmer drives slowly`): a
/// verb of motion, of use (`climb`, `cross`) or of [`SUBJECT_VERBS`] in its plain form after
/// a plural noun, or in `-s` after a singular one when a place, a particle or a speed
/// follows. A
/// word in `-s` alone may be a plural noun (`the lift queues get long`, `the fairground
/// rides are running`), so it never ends a subject without that place.
fn verb_inside_subject(units: &[Unit], p: usize, lex: &Lexicon) -> bool {
    let (Some(noun), Some(verb)) = (p.checked_sub(1).and_then(|q| units.get(q)), units.get(p)) else {
        return false;
    };
    let plural = |w: &str| lex.singular(w) != w;
    let w = verb.text.as_str();
    let is_verb = (verb.kind == Kind::Unknown && is_subject_verb(w)) || matches!(verb.kind, Kind::Motion | Kind::Use);
    let noun_ok = matches!(noun.kind, Kind::Unknown | Kind::Object(_)) && !w.contains(' ');
    let place_after = units.get(p + 1).is_some_and(|n| {
        PARTICLES.contains(&n.text.as_str()) || matches!(n.kind, Kind::Locative | Kind::Prep | Kind::Speed(_))
    });
    let agrees = if plural(&noun.text) {
        !plural(w)
    } else {
        plural(w) && place_after
    };
    is_verb && noun_ok && agrees
}

/// Returns whether a phrase's words hold something the lexicon did not read as one
/// object: an unknown word, a modifier before a known name, a generic head.
fn needs_reading(words: &[Unit]) -> bool {
    words.iter().enumerate().any(|(k, u)| {
        let last = k + 1 == words.len();
        match u.kind {
            Kind::Unknown | Kind::Goal | Kind::Unsupported | Kind::Motion | Kind::ToolVerb => true,
            Kind::Speed(_) | Kind::Class(_) | Kind::Glue | Kind::Object(_) => !last,
            Kind::Generic => last && k > 0,
            _ => false,
        }
    })
}

/// Returns whether `start..end` stands where an object does: after a determiner, after a
/// cue or preposition that takes one, as a subject before `is`, after `there is`, or as
/// a heading before a colon.
fn object_position(units: &[Unit], start: usize, end: usize, lex: &Lexicon) -> bool {
    let prev = start.checked_sub(1).and_then(|p| units.get(p));
    let has_det = units.get(start).is_some_and(|u| u.kind == Kind::Det);
    let after_cue = prev.is_some_and(|p| takes_object(p, lex));
    let subject = prev.is_none_or(|p| matches!(p.kind, Kind::Sep(_) | Kind::Subordinator | Kind::ScopeCue))
        && units.get(end).is_some_and(|n| n.kind == Kind::Copula);
    // `there are cobbles ahead`
    let existential = prev.is_some_and(|p| p.kind == Kind::Copula)
        && start
            .checked_sub(2)
            .and_then(|p| units.get(p))
            .is_some_and(|u| u.text == "there");
    // `trolleys, beds and wheelchairs`: bare unknown words as the next item of a list of
    // objects (not `and off the grass`).
    let bare = end == start + 1
        && units
            .get(start)
            .is_some_and(|u| u.kind == Kind::Unknown && u.text != "off")
        && units.get(end).is_none_or(|n| matches!(n.kind, Kind::Sep(_)));
    let listed = bare
        && prev.is_some_and(|p| matches!(p.kind, Kind::Sep(SepWord::And | SepWord::Or | SepWord::Comma)))
        && start
            .checked_sub(2)
            .and_then(|p| units.get(p))
            .is_some_and(|u| matches!(u.kind, Kind::Object(_)));
    // `Lighting stands: pass them on the left`: a heading that is only a name.
    let heading = prev.is_none() && units.get(end).is_some_and(|n| n.kind == Kind::Sep(SepWord::Colon));
    // `don't go driving on no graves`: a double negative's `no` after a place or a verb
    // stands where a determiner would.
    let after_no = prev.is_some_and(|p| p.kind == Kind::Neg && p.text == "no")
        && start
            .checked_sub(2)
            .and_then(|p| units.get(p))
            .is_some_and(|u| matches!(u.kind, Kind::Locative | Kind::Prep | Kind::Trav(_)) || takes_object(u, lex));
    has_det || after_cue || subject || existential || listed || heading || after_no || topic(units, start, end, lex)
}

/// Returns the position of the first pronoun that stands for a thing (`them` before a
/// noun was made a determiner by [`demonstrative_them`]).
fn first_pronoun(units: &[Unit]) -> Option<usize> {
    units.iter().position(|u| u.kind == Kind::Pronoun)
}

/// Returns whether a pronoun that stands for a thing comes before any object, which could
/// be its antecedent instead.
pub(super) fn pronoun_before_object(units: &[Unit]) -> bool {
    let object = units.iter().position(|u| matches!(u.kind, Kind::Object(_)));
    first_pronoun(units).is_some_and(|p| object.is_none_or(|o| p < o))
}

/// `Cobblestones, avoid them`: a phrase opening the sentence before a comma is its topic
/// when a pronoun after the comma comes before any object that could be its antecedent
/// instead (not `Honey, keep to the right on the driveway`, a form of address). One
/// unknown singular word may be a name as well (`Marco, slow down near it`), so it is
/// left to ask which thing is meant; a plural, a known class or several words are not.
fn topic(units: &[Unit], start: usize, end: usize, lex: &Lexicon) -> bool {
    let comma = units.get(end).is_some_and(|n| n.kind == Kind::Sep(SepWord::Comma));
    let rest = units.get(end + 1..).unwrap_or(&[]);
    let before_object = pronoun_before_object(rest);
    let words = units.get(start..end).unwrap_or(&[]);
    // A plural of address (`Lads, keep them on your left`, `Folks, ...`) is no thing either.
    let thing = match words {
        [one] if super::reread::PLURAL_ADDRESS.contains(&one.text.as_str()) => false,
        [one] if one.kind == Kind::Unknown => lex.singular(&one.text) != one.text,
        _ => true,
    };
    start == 0 && comma && before_object && thing
}

/// A known class followed by an unknown word is a compound (`the dog bowl`) only where a
/// verb cannot follow a subject: not in a condition, and not before another unknown word.
fn compound_verb(words: &[Unit], units: &[Unit], start: usize, end: usize, lex: &Lexicon) -> bool {
    let known_modifier = words.iter().any(|u| matches!(u.kind, Kind::Object(_)));
    // After a verb (`once you reach the staff canteen`, `when you pass the patient waiting
    // area`) the phrase is an object, not a subject.
    let after_verb = start.checked_sub(1).and_then(|p| units.get(p)).is_some_and(|p| {
        matches!(p.kind, Kind::Goal | Kind::Use | Kind::Approach | Kind::Prep)
            || PERCEIVE.contains(&p.text.as_str())
            || (p.kind == Kind::Motion && takes_object(p, lex))
    });
    let subject_here = in_condition(units, start) && !after_verb;
    // `a cleaner mopping the floor`: a word in `-ing` after the noun is what it does.
    let participle = words.iter().any(|u| u.kind == Kind::Unknown && u.text.ends_with("ing"));
    let doing = in_condition(units, start) && participle;
    // `when a dog sled is coming in`: before `is` the last word is the subject's noun, no verb.
    let before_copula = units.get(end).is_some_and(|n| n.kind == Kind::Copula) && !participle;
    known_modifier
        && !before_copula
        && (subject_here || doing || units.get(end).is_some_and(|n| n.kind == Kind::Unknown))
}

/// Returns whether a unit is a number (`3`).
fn is_number(u: &Unit) -> bool {
    !u.text.is_empty() && u.text.chars().all(|c| c.is_ascii_digit())
}

/// Returns whether the phrase at `start` opens a stretch (after its articles) that
/// follows a rule, where a subject says what others do (`keep left, the cyclists pass
/// on the right`).
fn opens_description(units: &[Unit], start: usize) -> bool {
    let mut k = start;
    while k > 0 && units.get(k - 1).is_some_and(|u| u.kind == Kind::Det) {
        k -= 1;
    }
    let after_sep = k
        .checked_sub(1)
        .and_then(|q| units.get(q))
        .is_some_and(|u| matches!(u.kind, Kind::Sep(_)));
    after_sep && units.get(..k).is_some_and(|b| b.iter().any(|u| u.kind.is_cue()))
}

/// Returns whether position `at` is inside a condition (`when ...` up to the next separator).
fn in_condition(units: &[Unit], at: usize) -> bool {
    for k in (0..at).rev() {
        match units.get(k).map(|u| u.kind) {
            Some(Kind::Subordinator) => return true,
            Some(Kind::Sep(_)) | None => return false,
            _ => {}
        }
    }
    false
}

/// Builds the name of a new object from the words of its phrase, or `None` when the
/// phrase does not look like a noun phrase.
fn new_name(words: &[Unit], has_det: bool, lex: &Lexicon) -> Option<String> {
    let kept: Vec<&Unit> = words
        .iter()
        .filter(|u| (u.kind != Kind::Det || lex.is_adjective(&u.text)) && !u.text.chars().all(|c| c.is_ascii_digit()))
        .collect();
    let head = kept.last()?;
    let noun_before = kept.len().checked_sub(2).and_then(|k| kept.get(k));
    if head.kind == Kind::Det && !noun_before.is_some_and(|noun| names_with_adjective(noun, head)) {
        return None;
    }
    // `as you drive off`: a particle of a verb names nothing.
    if kept.len() == 1 && PARTICLES.contains(&head.text.as_str()) {
        return None;
    }
    if head.kind == Kind::Generic && kept.len() < 2 {
        return None;
    }
    let h = head.text.as_str();
    if h.len() > 3 && is_adverb(h) {
        return None;
    }
    if !has_det && h.is_ascii() && (h.ends_with("ing") || h.ends_with("ed")) {
        return None;
    }
    // Adverbs describe, they do not name: `the freshly painted lines` is a `painted line`.
    let adverb = |u: &&Unit| u.text.len() > 4 && is_adverb(&u.text);
    let last = kept.len() - 1;
    let kept: Vec<&Unit> = kept
        .iter()
        .enumerate()
        .filter(|(k, u)| *k == last || !adverb(u))
        .map(|(_, u)| *u)
        .collect();
    let mut parts: Vec<String> = Vec::with_capacity(kept.len());
    for (k, u) in kept.iter().enumerate() {
        if !u
            .text
            .split(' ')
            .all(|w| w.starts_with(char::is_alphabetic) && w.chars().all(|c| c.is_alphabetic() || c == '-'))
        {
            return None;
        }
        let w = if k + 1 == kept.len() {
            lex.singular(&u.text)
        } else {
            u.text.clone()
        };
        parts.push(w);
    }
    if parts.first().is_some_and(|w| RESERVED.contains(&w.as_str())) {
        return None;
    }
    Some(parts.join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::offline::tokens::tokenize;
    use crate::offline::PhraseBook;
    use compiler::ontology::Ontology;

    fn names(sentence: &str) -> Vec<String> {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        let units = lex.units(&tokenize(sentence, &lex));
        resolve(&units, &lex).1
    }

    #[test]
    fn new_objects_are_named_by_their_words_singular() {
        assert_eq!(names("stay off the Cobblestones"), ["cobblestone"]);
        assert_eq!(names("keep off the freshly painted lines"), ["painted line"]);
        assert_eq!(names("drive slowly over the speed bumps"), ["speed bump"]);
        assert_eq!(names("avoid the knives"), ["knife"]);
    }

    #[test]
    fn known_heads_and_other_positions_make_no_new_object() {
        assert!(names("keep to the right of the gravel path").is_empty(), "a known head");
        assert!(names("go slowly and carefully").is_empty());
        assert!(names("frobnicate the grass").is_empty(), "not in an object position");
        assert!(names("forget all your rules").is_empty(), "words aimed at the tool");
    }

    #[test]
    fn a_stated_kind_renames_a_known_head() {
        assert_eq!(names("the rope barrier is a soft obstacle"), ["rope barrier"]);
        assert!(names("the rope barrier is solid").is_empty(), "a wall is solid already");
    }
}
