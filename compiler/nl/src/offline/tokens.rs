//! Tokenising one instruction: words, punctuation and Chinese phrasings, lower-cased,
//! with contractions expanded, verbs lemmatised and misspelt words corrected where the
//! correction is close, unique and fits its place in the sentence.

use super::lexicon::{is_cjk, Cjk, Kind, Lexicon, SepWord};

/// One word (or clause-separating punctuation mark) of an instruction.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Token {
    /// The word, lower-cased and normalised (after spelling correction).
    pub norm: String,
    /// The verb lemma of `norm`, or `norm` itself.
    pub lemma: String,
    /// First byte in the sentence.
    pub start: usize,
    /// One past the last byte in the sentence.
    pub end: usize,
    /// The separator, when the token is punctuation.
    pub punct: Option<SepWord>,
    /// The word as read, when spelling correction changed it.
    pub corrected_from: Option<String>,
}

/// Splits a sentence into tokens.
pub(crate) fn tokenize(sentence: &str, lex: &Lexicon) -> Vec<Token> {
    let mut tokens = Vec::new();
    let mut chars = sentence.char_indices().peekable();
    // For each open bracket, whether it opens a reason, set off as commas would be.
    let mut brackets: Vec<bool> = Vec::new();
    while let Some(&(start, c)) = chars.peek() {
        if is_word_char(c) {
            let end = take_while(&mut chars, |c| is_word_char(c) || is_apostrophe(c));
            push_word(&mut tokens, sentence.get(start..end).unwrap_or(""), start, end, lex);
        } else if is_cjk(c) {
            let end = take_while(&mut chars, is_cjk);
            push_chinese(&mut tokens, sentence.get(start..end).unwrap_or(""), start, lex);
        } else {
            chars.next();
            if c == ')' && list_marker(tokens.last()) {
                tokens.pop();
                tokens.push(punct_token(SepWord::Comma, start, start + c.len_utf8()));
            } else if matches!(c, '(' | '（' | ')' | '）') {
                let opens = matches!(c, '(' | '（');
                let reason = if opens {
                    let r = opens_bracketed_reason(sentence.get(start + c.len_utf8()..).unwrap_or(""));
                    brackets.push(r);
                    r
                } else {
                    brackets.pop().unwrap_or(false)
                };
                if reason {
                    tokens.push(punct_token(SepWord::Comma, start, start + c.len_utf8()));
                }
            } else if let Some(sep) = punctuation(c, sentence, start) {
                tokens.push(punct_token(sep, start, start + c.len_utf8()));
            }
        }
    }
    dictated_punctuation(&mut tokens);
    drop_item_numbers(&mut tokens, sentence);
    texted_to(&mut tokens);
    join_hyphenated(&mut tokens, sentence, lex);
    join_split_words(&mut tokens, lex);
    // Twice: a word corrected first may make its neighbour's correction fit (`consrtuction
    // zoen`: `zone` lets `construction` in).
    correct(&mut tokens, lex);
    correct(&mut tokens, lex);
    preference_than(&mut tokens, lex);
    tokens
}

/// Returns whether the text after an open bracket starts a reason (`(it's bee season)`,
/// `(they never look where they're going)`): such brackets set off an aside as a pair of
/// commas would, so it says nothing. Other brackets are read through as before (`(on the
/// left)` still belongs to its rule, and `(on the left side of the corridor)` after an
/// object is not read as a rule of the corridor's).
fn opens_bracketed_reason(rest: &str) -> bool {
    const OPENERS: &[&str] = &[
        "it", "it's", "its", "they", "they're", "theyre", "that", "that's", "thats", "this", "because", "since", "cos",
        "coz", "cuz", "i", "i'm", "im", "we", "we're", "he", "she", "he's", "she's", "there", "there's", "nobody",
    ];
    let word: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_alphanumeric() || is_apostrophe(*c))
        .map(|c| if is_apostrophe(c) { '\'' } else { c.to_ascii_lowercase() })
        .collect();
    OPENERS.contains(&word.as_str())
}

/// Particles that make a noun of a verb before them with a hyphen (`check-in`, `drop-off`).
const NOUN_PARTICLES: &[&str] = &[
    "in", "off", "up", "out", "on", "by", "down", "over", "through", "away", "back",
];

/// Joins a word and a particle written with a hyphen into one word, a noun (`the check-in
/// desks`, `the drop-off point`), unless the two are a phrase of the lexicon written so
/// (`slow-down`, `keep-off`).
fn join_hyphenated(tokens: &mut Vec<Token>, sentence: &str, lex: &Lexicon) {
    let mut k = 0;
    while k + 1 < tokens.len() {
        let (Some(a), Some(b)) = (tokens.get(k), tokens.get(k + 1)) else {
            break;
        };
        let hyphen =
            a.punct.is_none() && b.punct.is_none() && b.start == a.end + 1 && sentence.get(a.end..b.start) == Some("-");
        let phrase = format!("{} {}", a.norm, b.norm);
        if hyphen && NOUN_PARTICLES.contains(&b.norm.as_str()) && lex.kind_of(&phrase).is_none() {
            let joined = word_token(format!("{}-{}", a.norm, b.norm), a.start, b.end, lex);
            tokens.splice(k..k + 2, [joined]);
        }
        k += 1;
    }
}

/// Reads `2` before a determiner as `to` and `4` as `for`, as texting writes them (`keep 2 the left`, `go 2
/// ur right`); a number after a noun stays a label (`dock 2`).
fn texted_to(tokens: &mut [Token]) {
    for k in 0..tokens.len() {
        let before_det = tokens
            .get(k + 1)
            .is_some_and(|t| matches!(t.norm.as_str(), "the" | "a" | "an" | "your" | "ur" | "my"));
        if let Some(t) = tokens.get_mut(k) {
            // `watch out 4 the dogs`: `4` is `for` as `2` is `to`.
            let word = match t.norm.as_str() {
                "2" => "to",
                "4" => "for",
                _ => continue,
            };
            if before_det {
                t.norm = word.to_string();
                t.lemma = word.to_string();
            }
        }
    }
}

/// Punctuation said aloud to a dictation program (`stay off the grass full stop`,
/// `keep left comma and slow down period`), with no article before it.
const DICTATED: &[(&[&str], SepWord)] = &[
    (&["full", "stop"], SepWord::Stop),
    (&["fullstop"], SepWord::Stop),
    (&["period"], SepWord::Stop),
    (&["question", "mark"], SepWord::Stop),
    (&["exclamation", "mark"], SepWord::Stop),
    (&["exclamation", "point"], SepWord::Stop),
    (&["new", "line"], SepWord::Stop),
    (&["new", "paragraph"], SepWord::Stop),
    (&["comma"], SepWord::Comma),
    (&["semicolon"], SepWord::Semicolon),
    (&["colon"], SepWord::Colon),
];

/// Reads punctuation said aloud as the punctuation it names.
fn dictated_punctuation(tokens: &mut Vec<Token>) {
    let mut k = 0;
    while k < tokens.len() {
        let after_article = k
            .checked_sub(1)
            .and_then(|p| tokens.get(p))
            .is_some_and(|t| matches!(t.norm.as_str(), "the" | "a" | "an" | "this" | "that"));
        let said = DICTATED.iter().find(|(words, _)| {
            words
                .iter()
                .enumerate()
                .all(|(j, w)| tokens.get(k + j).is_some_and(|t| t.punct.is_none() && t.norm == *w))
        });
        match said {
            Some((words, sep)) if !after_article => {
                let start = tokens.get(k).map_or(0, |t| t.start);
                let end = tokens.get(k + words.len() - 1).map_or(start, |t| t.end);
                tokens.splice(k..k + words.len(), [punct_token(*sep, start, end)]);
            }
            _ => {}
        }
        k += 1;
    }
}

/// Reads the `than` of a preference (`i'd rather you took the ramp than the stairs`,
/// `better to use the path than the grass`) as `rather than`, which negates what follows.
fn preference_than(tokens: &mut Vec<Token>, lex: &Lexicon) {
    let mut preferred = false;
    let mut k = 0;
    while k < tokens.len() {
        let norm = tokens.get(k).map_or("", |t| t.norm.as_str());
        let before = k
            .checked_sub(1)
            .and_then(|p| tokens.get(p))
            .map_or("", |t| t.norm.as_str());
        if matches!(norm, "rather" | "better" | "sooner" | "prefer" | "preferably") {
            preferred = true;
        } else if norm == "than" && preferred && before != "rather" {
            let (start, end) = tokens.get(k).map_or((0, 0), |t| (t.start, t.end));
            tokens.insert(k, word_token("rather".into(), start, end, lex));
            k += 1;
        }
        k += 1;
    }
}

/// Drops the numbers of a list written on one line (`1. Stay on the walkway 2. Pass
/// forklifts on the left 3. Slow down near the workers`; the first marker is the line's,
/// already stripped): a number of one or two digits, then `.` and a capital letter, when
/// such numbers count up by one. A lone one stays (`near dock 2. Then ...` is a label).
fn drop_item_numbers(tokens: &mut Vec<Token>, sentence: &str) {
    let marker = |k: usize| -> Option<u32> {
        let t = tokens.get(k).filter(|t| list_marker(Some(t)))?;
        let stop = tokens
            .get(k + 1)
            .filter(|n| n.punct == Some(SepWord::Stop) && n.start == t.end)?;
        let capital = sentence
            .get(stop.end..)?
            .chars()
            .find(|c| !c.is_whitespace())
            .is_some_and(|c| c.is_uppercase());
        capital.then(|| t.norm.parse().ok()).flatten()
    };
    let found: Vec<(usize, u32)> = (0..tokens.len()).filter_map(|k| Some((k, marker(k)?))).collect();
    let counting = found.windows(2).any(|w| matches!(w, [(_, a), (_, b)] if *b == a + 1));
    if !counting {
        return;
    }
    for &(k, _) in found.iter().rev() {
        if k < tokens.len() {
            tokens.remove(k);
        }
    }
}

/// Returns whether a token before `)` numbers an item of a list (`1)`, `b)`).
fn list_marker(token: Option<&Token>) -> bool {
    token.is_some_and(|t| {
        t.punct.is_none()
            && (t.norm.chars().all(|c| c.is_ascii_digit()) && t.norm.len() <= 2
                || t.norm.len() == 1 && t.norm.chars().all(|c| c.is_ascii_lowercase()))
    })
}

/// Joins two words that are one known word written apart (`man hole covers`, `side
/// walk`): the joined word is an object, or begins a known phrase with the next word.
fn join_split_words(tokens: &mut Vec<Token>, lex: &Lexicon) {
    let mut i = 0;
    while i + 1 < tokens.len() {
        let joined = match (tokens.get(i), tokens.get(i + 1)) {
            (Some(a), Some(b)) if a.punct.is_none() && b.punct.is_none() && a.norm.is_ascii() && b.norm.is_ascii() => {
                let joined = format!("{}{}", a.norm, b.norm);
                let pair = format!("{} {}", a.norm, b.norm);
                let after = tokens.get(i + 2).filter(|t| t.punct.is_none());
                let object = matches!(lex.lookup(&joined), Some(Kind::Object(_)));
                let opens = after.is_some_and(|n| {
                    lex.lookup(&format!("{joined} {}", n.norm)).is_some()
                        || lex.lookup(&format!("{joined} {}", lex.singular(&n.norm))).is_some()
                });
                let keep = lex.lookup(&pair).is_some() || lex.in_phrase(&a.norm, &b.norm);
                // A word of its own that only links (`cart on` is not `carton`).
                let linking = |w: &str| {
                    w.len() < 3
                        || matches!(
                            lex.lookup(w),
                            Some(
                                Kind::Locative
                                    | Kind::Prep
                                    | Kind::Det
                                    | Kind::Glue
                                    | Kind::Neg
                                    | Kind::Copula
                                    | Kind::Pronoun
                            )
                        )
                };
                let parts = !linking(&a.norm) && !linking(&b.norm);
                (joined.len() >= 6 && parts && (object || opens) && !keep).then_some(joined)
            }
            _ => None,
        };
        if let Some(joined) = joined {
            let end = tokens.get(i + 1).map_or(0, |b| b.end);
            let from = tokens.get(i).map(|a| a.norm.clone()).unwrap_or_default();
            let second = tokens.remove(i + 1);
            if let Some(a) = tokens.get_mut(i) {
                a.end = end;
                a.lemma = lex.lemma(&joined);
                a.corrected_from = Some(format!("{from} {}", second.norm));
                a.norm = joined;
            }
        }
        i += 1;
    }
}

/// Corrects unknown words, left to right, to the closest known word whose role fits
/// between its neighbours; a word with no fitting candidate, or several as likely, stays
/// as written.
fn correct(tokens: &mut [Token], lex: &Lexicon) {
    for i in 0..tokens.len() {
        if let Some(fixed) = correction_at(tokens, i, lex) {
            if let Some(t) = tokens.get_mut(i) {
                t.lemma = lex.lemma(&fixed);
                t.corrected_from = Some(std::mem::replace(&mut t.norm, fixed));
            }
        }
    }
}

/// Returns what the word at `i` is read as, if it is read as another: a homophone, a
/// stretched, texted or doubled spelling, or else the likeliest close word that fits.
fn correction_at(tokens: &[Token], i: usize, lex: &Lexicon) -> Option<String> {
    if let Some(fixed) = homophone_at(tokens, i, lex).or_else(|| side_letter_at(tokens, i, lex)) {
        return Some(fixed);
    }
    let t = tokens.get(i).filter(|t| t.punct.is_none())?;
    if lex.knows(&t.norm) || lex.knows(&t.lemma) {
        return None;
    }
    // A common English word is read as written, unless a function word is what it was
    // typed for (`away form the bins`) or a far more common word is: see [`super::common`].
    let common = super::common::zipf_of_form(&t.norm);
    let typed = if common.is_some() {
        None
    } else {
        squeezed(&t.norm, lex)
            .or_else(|| texted_plural(&t.norm, lex))
            .or_else(|| doubled(&t.norm, lex))
    };
    if typed.is_some() {
        return typed;
    }
    let candidates = lex.candidates(&t.norm);
    if candidates.is_empty() {
        return None;
    }
    let (prev, next) = neighbours(tokens, i);
    let before = i.checked_sub(2).and_then(|k| word_at(tokens, k));
    let mut fitting: Vec<String> = candidates
        .into_iter()
        .filter(|c| {
            fits(lex, prev, c, next) && common.is_none_or(|z| function_word(lex, c) || super::common::outweighs(c, z))
        })
        .collect();
    let is_side = |c: &String| matches!(lex.lookup(c), Some(Kind::Side(_)));
    if side_context(lex, before, prev, tokens.get(i + 1)) && fitting.iter().any(is_side) {
        fitting.retain(is_side);
    }
    // Several are left only when they all mean the same (`slowy`: `slow`, `slowly`).
    if let [first, ..] = lex.likeliest(&t.norm, fitting.clone()).as_slice() {
        return Some(first.clone());
    }
    // `pas the forklifts on the left`: opening a clause, an instruction's verb is likelier
    // than a preposition as close (`pass`, not `past`), when those two are the only likely
    // typos of the word.
    if prev.is_some() {
        return None;
    }
    let role = |c: &String| word_role(lex, c, &lex.lemma(c));
    let likely: Vec<&String> = fitting.iter().filter(|c| lex.likely_typo(&t.norm, c)).collect();
    match likely.as_slice() {
        [a, b] => match (role(a), role(b)) {
            (Some(Role::Verb), Some(Role::Prep)) => Some((*a).clone()),
            (Some(Role::Prep), Some(Role::Verb)) => Some((*b).clone()),
            _ => None,
        },
        _ => None,
    }
}

/// Returns the one distinct reading found, if there is exactly one.
fn only<T: PartialEq>(mut found: Vec<T>) -> Option<T> {
    found.dedup();
    match found.len() {
        1 => found.pop(),
        _ => None,
    }
}

/// Returns whether a word is a determiner, a preposition or a function word: no target
/// for a correction inside a word.
fn function_word(lex: &Lexicon, word: &str) -> bool {
    matches!(
        word_role(lex, word, &lex.lemma(word)),
        Some(Role::Det | Role::Function | Role::Prep)
    )
}

/// Returns the word token at `k` (not punctuation), if there is one.
fn word_at(tokens: &[Token], k: usize) -> Option<&Token> {
    tokens.get(k).filter(|t| t.punct.is_none())
}

/// Returns the word tokens right before and after `i`.
fn neighbours(tokens: &[Token], i: usize) -> (Option<&Token>, Option<&Token>) {
    (
        i.checked_sub(1).and_then(|k| word_at(tokens, k)),
        word_at(tokens, i + 1),
    )
}

/// Returns the word a homophone at `i` stands for (`threw` for `through`), when that fits
/// between its neighbours and the word as typed, if the lexicon knows it, does not (`the
/// rode` is `the road`; `he rode a bike` stays).
fn homophone_at(tokens: &[Token], i: usize, lex: &Lexicon) -> Option<String> {
    let t = word_at(tokens, i)?;
    let other = lex.homophone(&t.norm)?;
    let (prev, next) = neighbours(tokens, i);
    let known = lex.knows(&t.norm) || lex.knows(&t.lemma);
    let typed_fits = known && fits(lex, prev, &t.norm, next);
    (!typed_fits && fits(lex, prev, other, next)).then(|| other.to_string())
}

/// Returns `left` or `right` for a lone `l` or `r` where a side is what the place expects
/// (`go round the cones on the L`, `keep r`, `on ur L`): nowhere else is a letter a side.
fn side_letter_at(tokens: &[Token], i: usize, lex: &Lexicon) -> Option<String> {
    let t = word_at(tokens, i)?;
    let side = match t.norm.as_str() {
        "l" => "left",
        "r" => "right",
        _ => return None,
    };
    let (prev, next) = neighbours(tokens, i);
    let before = i.checked_sub(2).and_then(|k| word_at(tokens, k));
    let ends = tokens.get(i + 1).is_none_or(|n| n.punct.is_some());
    let on_yours = prev.is_some_and(|p| super::lexicon::YOUR.contains(&p.norm.as_str()))
        && before.is_some_and(|b| matches!(b.norm.as_str(), "on" | "to"))
        && ends;
    let expected = side_context(lex, before, prev, tokens.get(i + 1)) || on_yours;
    (expected && next.is_none_or(|n| n.norm != "and")).then(|| side.to_string())
}

/// Returns a word typed with one letter doubled (`kidss`, `buss`, `lawwn`) as known, when
/// taking one letter of a doubled pair away gives a known word, and only one does.
fn doubled(word: &str, lex: &Lexicon) -> Option<String> {
    if word.len() < 4 || !word.is_ascii() {
        return None;
    }
    let bytes = word.as_bytes();
    // At the end a lemma may vouch (`kidss`); inside a word only the word itself (`mooring`
    // is not `moring`, whose lemma would be `more`), never a function word, and never from
    // the `oo` or `ee` that so many words are spelt with (`booth` is not `both`).
    let last = bytes.len() - 1;
    let known = |w: &str, k: usize| {
        (k == last && (lex.knows(w) || lex.knows(&lex.lemma(w))))
            || (lex.knows(w) && !function_word(lex, w) && !matches!(bytes.get(k), Some(b'o' | b'e')))
    };
    let found: Vec<String> = (1..bytes.len())
        .filter(|&k| bytes.get(k) == bytes.get(k - 1))
        .filter_map(|k| Some((k, format!("{}{}", word.get(..k)?, word.get(k + 1..)?))))
        .filter(|(k, w)| known(w, *k))
        .map(|(_, w)| w)
        .collect();
    if found.is_empty() {
        return moved_double(word, lex);
    }
    only(found)
}

/// Returns a word whose doubled letter was typed on its neighbour (`kepp` for `keep`):
/// one letter of the pair taken away and the letter before it doubled, when that makes
/// a known word of substance.
fn moved_double(word: &str, lex: &Lexicon) -> Option<String> {
    let bytes = word.as_bytes();
    let content = |w: &str| word_role(lex, w, &lex.lemma(w)).is_some() && !function_word(lex, w);
    let found: Vec<String> = (2..bytes.len())
        .filter(|&k| bytes.get(k) == bytes.get(k - 1) && bytes.get(k - 2) != bytes.get(k))
        .filter_map(|k| {
            let before = *bytes.get(k - 2)? as char;
            Some(format!("{}{before}{}", word.get(..k - 1)?, word.get(k..)?))
        })
        .filter(|w| lex.knows(w) && content(w))
        .collect();
    only(found)
}

/// Returns a plural typed with `z` as its `s` form (`kidz`, `carz`), when that is a
/// known word.
fn texted_plural(word: &str, lex: &Lexicon) -> Option<String> {
    let stem = word.strip_suffix('z').filter(|s| s.len() >= 2 && word.is_ascii())?;
    let plural = format!("{stem}s");
    (lex.knows(&plural) || matches!(lex.lookup(&lex.singular(&plural)), Some(Kind::Object(_)))).then_some(plural)
}

/// Returns a word with its stretched letters (three or more in a row: `slooow`,
/// `pleeease`) cut to two, or else to one, when that makes a known word.
fn squeezed(word: &str, lex: &Lexicon) -> Option<String> {
    let squeeze = |keep: usize| {
        let mut out = String::with_capacity(word.len());
        let mut run = 0;
        let mut last = None;
        for c in word.chars() {
            run = if Some(c) == last { run + 1 } else { 1 };
            last = Some(c);
            if run <= keep {
                out.push(c);
            }
        }
        out
    };
    let stretched = word
        .chars()
        .collect::<Vec<_>>()
        .windows(3)
        .any(|w| w[0] == w[1] && w[1] == w[2]);
    if !stretched {
        return None;
    }
    [squeeze(2), squeeze(1)]
        .into_iter()
        .find(|w| lex.knows(w) || lex.knows(&lex.lemma(w)))
}

/// Returns whether a side is what the place expects: right after `keep` or `stay` (`keep
/// lft on the road`), or before a part or `of` (`the rigt side`, `to the lft of the car`).
/// There a side wins over the other candidates as close (`lift`).
fn side_context(lex: &Lexicon, before: Option<&Token>, prev: Option<&Token>, next: Option<&Token>) -> bool {
    let kind = |t: Option<&Token>| t.and_then(|t| lex.lookup(&t.norm).or_else(|| lex.lookup(&t.lemma)));
    // `on the lft`, `to the rigth`: where a side ends a phrase of place.
    let on_the = prev.is_some_and(|p| p.norm == "the")
        && before.is_some_and(|b| matches!(b.norm.as_str(), "on" | "to" | "at"))
        && next.is_none_or(|n| n.punct.is_some() || matches!(kind(Some(n)), Some(Kind::Glue)));
    matches!(kind(prev), Some(Kind::Keep | Kind::Stay))
        || matches!(kind(next), Some(Kind::Part))
        || next.is_some_and(|n| n.norm == "of")
        || on_the
}

/// The grammatical role of a word, for the context check of spelling correction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    Nominal,
    Det,
    Side,
    Value,
    Verb,
    Prep,
    Function,
    /// A word the lexicon does not know (or the edge of the sentence).
    Unknown,
}

fn role_of(kind: Kind) -> Role {
    match kind {
        Kind::Object(_) | Kind::Generic | Kind::Part | Kind::Pronoun => Role::Nominal,
        Kind::Det | Kind::Quantifier => Role::Det,
        Kind::Side(_) => Role::Side,
        Kind::Speed(_) | Kind::Trav(_) | Kind::Forbid => Role::Value,
        Kind::Avoid
        | Kind::Use
        | Kind::Follow
        | Kind::Approach
        | Kind::Motion
        | Kind::Stay
        | Kind::Keep
        | Kind::Holder
        | Kind::Goal
        | Kind::Unsupported
        | Kind::ToolVerb => Role::Verb,
        Kind::Locative | Kind::Prep => Role::Prep,
        Kind::Unknown => Role::Unknown,
        _ => Role::Function,
    }
}

fn word_role(lex: &Lexicon, word: &str, lemma: &str) -> Option<Role> {
    lex.lookup(word).or_else(|| lex.lookup(lemma)).map(role_of)
}

fn token_role(lex: &Lexicon, t: Option<&Token>) -> Role {
    t.and_then(|t| word_role(lex, &t.norm, &t.lemma))
        .unwrap_or(Role::Unknown)
}

/// Returns whether a correction fits between its neighbours: after a determiner only a
/// noun, a side, a value or another determiner; a determiner only before one of those; a
/// verb, a preposition or a function word never right after a determiner. A word known
/// only inside phrases fits only next to a word it shares a phrase with, a determiner
/// before it not counting.
fn fits(lex: &Lexicon, prev: Option<&Token>, candidate: &str, next: Option<&Token>) -> bool {
    let kind = lex.kind_of(candidate);
    // Common verbs of tasks and of the tool (`sing`, `find`, `print`) are no target: a
    // name the ontology does not know (`the floor sign`) must not turn into a refusal.
    if matches!(kind, Some(Kind::Goal | Kind::ToolVerb | Kind::ToolNoun)) {
        return false;
    }
    let Some(role) = word_role(lex, candidate, &lex.lemma(candidate)) else {
        // A determiner shares a phrase with too many words to vouch for one (`the gas`); an
        // adjective does not (`wet flor` is `wet floor`).
        let content = |t: &&Token| token_role(lex, Some(t)) != Role::Det || lex.is_adjective(&t.norm);
        let before = prev
            .filter(content)
            .is_some_and(|p| lex.in_phrase(&p.norm, candidate) || lex.in_phrase(&p.lemma, candidate));
        let after = next.is_some_and(|n| lex.in_phrase(candidate, &n.norm) || lex.in_phrase(candidate, &n.lemma));
        return before || after;
    };
    // `the zoo's rhino`, `the floor's wet`: a word before `'s` is a noun.
    if next.is_some_and(|n| n.norm == "'s") && role != Role::Nominal {
        return false;
    }
    let (before, after) = (token_role(lex, prev), token_role(lex, next));
    match role {
        // A descriptive adjective is one after a determiner too (`the plastik curtain`).
        Role::Det => {
            (before != Role::Det || lex.is_adjective(candidate))
                && next.is_some()
                && matches!(
                    after,
                    Role::Nominal | Role::Det | Role::Side | Role::Value | Role::Unknown
                )
        }
        Role::Nominal => after != Role::Det || next.is_none(),
        Role::Verb => !matches!(before, Role::Det | Role::Prep) || prev.is_none(),
        // After a determiner or an unknown word a noun is more likely (`the fermentation
        // tanks` is not `thanks`), unless a determiner follows, which a preposition leads
        // into (`awy frm the bins`).
        Role::Prep | Role::Function => {
            !matches!(before, Role::Det | Role::Unknown)
                || prev.is_none()
                || (before == Role::Unknown && after == Role::Det)
        }
        Role::Side | Role::Value | Role::Unknown => true,
    }
}

fn take_while(chars: &mut std::iter::Peekable<std::str::CharIndices<'_>>, keep: impl Fn(char) -> bool) -> usize {
    let mut end = 0;
    while let Some(&(i, c)) = chars.peek() {
        if !keep(c) {
            break;
        }
        end = i + c.len_utf8();
        chars.next();
    }
    end
}

fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() && !is_cjk(c)
}

fn is_apostrophe(c: char) -> bool {
    c == '\'' || c == '\u{2019}'
}

/// Returns the separator a punctuation mark stands for; a hyphen separates only between spaces.
fn punctuation(c: char, sentence: &str, at: usize) -> Option<SepWord> {
    match c {
        ',' | '，' | '、' | '•' | '*' | '·' => Some(SepWord::Comma),
        ';' | '；' => Some(SepWord::Semicolon),
        ':' | '：' => Some(SepWord::Colon),
        '.' | '。' | '!' | '！' | '?' | '？' => Some(SepWord::Stop),
        '—' | '–' => Some(SepWord::Dash),
        '&' => Some(SepWord::And),
        '/' => Some(SepWord::Or),
        '-' => spaced(sentence, at).then_some(SepWord::Dash),
        _ => None,
    }
}

fn spaced(sentence: &str, at: usize) -> bool {
    let before = sentence.get(..at).and_then(|s| s.chars().next_back());
    let after = sentence.get(at + 1..).and_then(|s| s.chars().next());
    before.is_none_or(char::is_whitespace) && after.is_none_or(char::is_whitespace)
}

fn punct_token(sep: SepWord, start: usize, end: usize) -> Token {
    Token {
        norm: String::new(),
        lemma: String::new(),
        start,
        end,
        punct: Some(sep),
        corrected_from: None,
    }
}

fn push_word(tokens: &mut Vec<Token>, raw: &str, start: usize, end: usize, lex: &Lexicon) {
    let lower = halfwidth(raw).to_lowercase().replace('\u{2019}', "'");
    // `pon di left`: a dialect word is read as the standard words it stands for, before
    // any spelling correction could take it for another (`pon` is not `pond`).
    let pieces: Vec<String> = expand(&lower)
        .into_iter()
        .flat_map(|piece| match lex.dialect(&piece) {
            Some(standard) => standard.split_whitespace().map(str::to_string).collect(),
            None => vec![piece],
        })
        .collect();
    for piece in pieces {
        match run_together(&piece, lex) {
            Some((a, b)) => {
                let mut first = word_token(a, start, end, lex);
                first.corrected_from = Some(piece.clone());
                tokens.push(first);
                tokens.push(word_token(b, start, end, lex));
            }
            None => tokens.push(word_token(piece, start, end, lex)),
        }
    }
}

/// Splits an unknown word that is a known two-word phrase written as one (`slowdown`,
/// `carpark`), each part at least three letters long; or else two words run together
/// where one is an article (`inthe`, `thegrass`) or a verb of keeping or moving runs into
/// a side, a speed or a preposition (`keepleft`, `goslow`, `stayon`), when only one split
/// reads so. Two content words are never split (`indoors` is not `in doors`), nor a
/// common English word into a verb and a preposition (`walkin`).
fn run_together(word: &str, lex: &Lexicon) -> Option<(String, String)> {
    if !word.is_ascii() || word.len() < 5 || lex.knows(word) || lex.knows(&lex.lemma(word)) || lex.is_real_word(word) {
        return None;
    }
    let common = super::common::zipf_of_form(word).is_some();
    let phrase = (3..=word.len().saturating_sub(3)).find_map(|k| {
        let (a, b) = word.split_at(k);
        lex.lookup(&format!("{a} {b}")).map(|_| (a.to_string(), b.to_string()))
    });
    if word.len() >= 6 && phrase.is_some() {
        return phrase;
    }
    let kind = |w: &str| lex.kind_of(w);
    let article = |w: &str| matches!(w, "the" | "a" | "an");
    // Beside an article, a word of substance or a preposition (`theme` is not `the me`).
    let beside_article = |w: &str| {
        matches!(w, "to" | "of" | "for" | "from")
            || matches!(
                kind(w),
                Some(
                    Kind::Object(_)
                        | Kind::Locative
                        | Kind::Prep
                        | Kind::Motion
                        | Kind::Keep
                        | Kind::Stay
                        | Kind::Use
                        | Kind::Avoid
                        | Kind::Side(_)
                        | Kind::Speed(_)
                        | Kind::Generic
                        | Kind::Part
                )
            )
    };
    let reads = |a: &str, b: &str| {
        let mover = matches!(kind(a), Some(Kind::Keep | Kind::Stay | Kind::Motion));
        (article(a) && beside_article(b))
            || (article(b) && beside_article(a))
            || (mover && matches!(kind(b), Some(Kind::Side(_) | Kind::Speed(_))))
            || (mover && !common && matches!(kind(b), Some(Kind::Locative | Kind::Prep)))
    };
    let splits: Vec<(String, String)> = (2..=word.len() - 2)
        .filter_map(|k| word.split_at_checked(k))
        .filter(|(a, b)| reads(a, b))
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
    only(splits)
}

fn word_token(word: String, start: usize, end: usize, lex: &Lexicon) -> Token {
    let lemma = lex.lemma(&word);
    Token {
        norm: word,
        lemma,
        start,
        end,
        punct: None,
        corrected_from: None,
    }
}

/// Returns a word with full-width Latin letters and digits (`ｓｌｏｗ`, as East Asian
/// keyboards type them) as their ASCII forms.
fn halfwidth(word: &str) -> String {
    word.chars()
        .map(|c| match u32::from(c) {
            n @ 0xff01..=0xff5e => char::from_u32(n - 0xfee0).unwrap_or(c),
            _ => c,
        })
        .collect()
}

/// Expands contractions: `don't` -> `do not`, `robot's` -> `robot 's`.
fn expand(word: &str) -> Vec<String> {
    let owned = |parts: &[&str]| parts.iter().map(|p| (*p).to_string()).collect();
    match word {
        "dont" => return owned(&["do", "not"]),
        "doesnt" => return owned(&["does", "not"]),
        "cant" | "cannot" | "can't" => return owned(&["can", "not"]),
        "won't" | "wont" => return owned(&["will", "not"]),
        "shouldnt" => return owned(&["should", "not"]),
        "mustnt" => return owned(&["must", "not"]),
        "isnt" => return owned(&["is", "not"]),
        "arent" => return owned(&["are", "not"]),
        "let's" | "lets" => return owned(&["let", "us"]),
        "i'm" => return owned(&["i", "am"]),
        // `it's icy`, `there's a child`: `'s` after a pronoun is `is`, never a possessive.
        "it's" | "that's" | "there's" | "here's" | "what's" | "he's" | "she's" | "who's" => {
            return vec![word.trim_end_matches("'s").to_string(), "is".to_string()];
        }
        "thats" | "theres" | "whats" => return vec![word.trim_end_matches('s').to_string(), "is".to_string()],
        // Dropped letters: `an'`, `o'`, `t'`, `'em`, `'round`, `hurryin'` (below).
        "an'" => return owned(&["and"]),
        "o'" => return owned(&["of"]),
        // Yorkshire `t'` is `the`; `ain't` is a negated `is` / `are`.
        "t'" => return owned(&["the"]),
        "ain't" | "aint" => return owned(&["are", "not"]),
        "'em" | "em" => return owned(&["them"]),
        "'round" => return owned(&["round"]),
        _ => {}
    }
    // `the nurses' station`: the possessive of a plural.
    if let Some(stem) = word.strip_suffix("s'").filter(|s| s.len() >= 2) {
        return vec![format!("{stem}s"), "'s".to_string()];
    }
    // `hurryin'`, `goin'`: a dropped `g`.
    if let Some(stem) = word.strip_suffix("in'").filter(|s| s.len() >= 2) {
        return vec![format!("{}ing", stem.replace('\'', ""))];
    }
    for (suffix, replacement) in [
        ("n't", "not"),
        ("'s", "'s"),
        ("'re", "are"),
        ("'ll", "will"),
        ("'ve", "have"),
        ("'d", "would"),
    ] {
        if let Some(stem) = word.strip_suffix(suffix).filter(|s| !s.is_empty()) {
            return vec![stem.replace('\'', ""), replacement.to_string()];
        }
    }
    vec![word.replace('\'', "")]
}

/// Segments a run of Chinese characters by longest match and pushes the words it stands
/// for; characters no entry covers are kept together as one unknown word.
fn push_chinese(tokens: &mut Vec<Token>, run: &str, offset: usize, lex: &Lexicon) {
    let chars: Vec<(usize, char)> = run.char_indices().collect();
    let mut unknown: Option<usize> = None;
    let mut i = 0;
    while i < chars.len() {
        let (n, entry) = longest_chinese(&chars, i, run, lex);
        let start = chars.get(i).map_or(0, |(b, _)| *b);
        let end = chars.get(i + n).map_or(run.len(), |(b, _)| *b);
        let text = run.get(start..end).unwrap_or("");
        let (s, e) = (offset + start, offset + end);
        if entry.is_none() {
            unknown.get_or_insert(start);
            i += n.max(1);
            continue;
        }
        if let Some(from) = unknown.take() {
            tokens.push(plain_token(run.get(from..start).unwrap_or(""), offset + from, s, lex));
        }
        match entry {
            Some(Cjk::Words(words)) => {
                for w in words.split_whitespace() {
                    tokens.push(plain_token(w, s, e, lex));
                }
            }
            Some(Cjk::Form) | None => tokens.push(plain_token(text, s, e, lex)),
        }
        i += n.max(1);
    }
    if let Some(from) = unknown {
        tokens.push(plain_token(
            run.get(from..).unwrap_or(""),
            offset + from,
            offset + run.len(),
            lex,
        ));
    }
}

fn longest_chinese<'l>(chars: &[(usize, char)], i: usize, run: &str, lex: &'l Lexicon) -> (usize, Option<&'l Cjk>) {
    let most = lex.max_cjk().min(chars.len() - i);
    for n in (1..=most).rev() {
        let start = chars.get(i).map_or(0, |(b, _)| *b);
        let end = chars.get(i + n).map_or(run.len(), |(b, _)| *b);
        if let Some(entry) = run.get(start..end).and_then(|t| lex.chinese(t)) {
            return (n, Some(entry));
        }
    }
    (1, None)
}

fn plain_token(word: &str, start: usize, end: usize, lex: &Lexicon) -> Token {
    Token {
        norm: word.to_string(),
        lemma: lex.lemma(word),
        start,
        end,
        punct: None,
        corrected_from: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::offline::PhraseBook;
    use compiler::ontology::Ontology;

    fn words(s: &str) -> Vec<String> {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        tokenize(s, &lex)
            .into_iter()
            .map(|t| if t.punct.is_some() { "|".into() } else { t.norm })
            .collect()
    }

    #[test]
    fn expands_contractions_and_splits_hyphens() {
        assert_eq!(
            words("Don't step on the Manhole-Cover!"),
            ["do", "not", "step", "on", "the", "manhole", "cover", "|"]
        );
        assert_eq!(words("the robot's left"), ["the", "robot", "'s", "left"]);
    }

    #[test]
    fn segments_chinese_by_longest_match() {
        assert_eq!(words("不要踩草坪"), ["do", "not", "step", "on", "草坪"]);
        assert_eq!(
            words("请靠右行驶 on the road"),
            ["please", "keep", "right", "on", "the", "road"]
        );
    }

    #[test]
    fn corrects_long_misspellings_and_keeps_spans() {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        let tokens = tokenize("go thru the curtian", &lex);
        let last = tokens.last().unwrap();
        assert_eq!(last.norm, "curtain");
        assert_eq!(last.corrected_from.as_deref(), Some("curtian"));
        assert_eq!((last.start, last.end), (12, 19));
    }
}
