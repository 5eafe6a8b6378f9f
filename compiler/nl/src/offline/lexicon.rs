//! The parser's vocabulary: the ontology's object forms plus the lexicon's phrases,
//! indexed for longest-match lookup, with verb lemmas and a conservative spelling
//! corrector.

use super::phrases::PhraseBook;
use super::tokens::Token;
use compiler::ontology::Ontology;
use std::collections::{HashMap, HashSet};
use vocab::suggest::distance as edit_distance;
use vocab::Kind as ObjectKind;
pub(crate) use vocab::{Side, Speed};

/// A word or punctuation mark that separates clauses (the words are in the lexicon file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum SepWord {
    And,
    Or,
    But,
    Then,
    Comma,
    Semicolon,
    Colon,
    Stop,
    Dash,
}

/// What a word or phrase means to the parser.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// An ontology class, by index.
    Object(usize),
    Side(Side),
    Speed(Speed),
    /// Stated traversability (`through`, `traversable`, `impassable`).
    Trav(bool),
    /// Going around instead of over (`avoid`, `bypass`, `stay off`).
    Avoid,
    /// Using the object (`cross`, `enter`, `use`).
    Use,
    /// `follow`: using a region, unsupported for anything else.
    Follow,
    /// A preposition that puts the robot on the object (`on`, `along`, `over`).
    Locative,
    /// Getting close (`approach`); negated, it keeps the robot off.
    Approach,
    /// A motion verb with no value of its own (`walk`, `pass`).
    Motion,
    /// Staying somewhere (`stay`, `hug`).
    Stay,
    /// `keep`: staying, or holding an object on one side.
    Keep,
    /// Holding an object on one side (`have`, `leave`, `with`).
    Holder,
    Neg,
    /// `forbidden`, `off limits`: negates the nearest cue, or forbids the object.
    Forbid,
    /// Determiners, possessives and neutral adjectives.
    Det,
    /// Parts of a region (`side`, `edge`).
    Part,
    Glue,
    Sep(SepWord),
    Subordinator,
    Unsupported,
    Goal,
    ToolVerb,
    ToolNoun,
    ToolPhrase,
    Quantifier,
    /// A word the parser does not know.
    Unknown,
}

impl Kind {
    /// Returns whether the unit carries or shapes a constraint value.
    pub(crate) fn is_cue(self) -> bool {
        matches!(
            self,
            Kind::Side(_)
                | Kind::Speed(_)
                | Kind::Trav(_)
                | Kind::Avoid
                | Kind::Use
                | Kind::Follow
                | Kind::Approach
                | Kind::Forbid
        )
    }
}

/// What a run of Chinese characters stands for.
#[derive(Debug, Clone)]
pub(crate) enum Cjk {
    /// English words (empty for a particle).
    Words(String),
    /// An ontology form written in Chinese.
    Form,
}

/// One matched word or phrase with its byte range in the sentence.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Unit {
    /// The meaning.
    pub kind: Kind,
    /// First byte in the sentence.
    pub start: usize,
    /// One past the last byte in the sentence.
    pub end: usize,
    /// The normalised words.
    pub text: String,
}

/// The vocabulary of one ontology.
#[derive(Debug, Clone)]
pub(crate) struct Lexicon {
    phrases: HashMap<String, Kind>,
    /// Longest phrase (in words) starting with each word.
    starts: HashMap<String, usize>,
    words: HashSet<String>,
    vocab: Vec<String>,
    chinese: HashMap<String, Cjk>,
    max_cjk: usize,
    names: Vec<String>,
    kinds: Vec<ObjectKind>,
    irregular: HashMap<String, String>,
}

impl Lexicon {
    /// Builds the vocabulary of an ontology and a phrase book. The book's phrases go in
    /// first, so they win over ontology forms spelt the same.
    pub(crate) fn new(ontology: &Ontology, book: &PhraseBook) -> Self {
        let mut lex = Self {
            phrases: HashMap::new(),
            starts: HashMap::new(),
            words: HashSet::new(),
            vocab: Vec::new(),
            chinese: HashMap::new(),
            max_cjk: 1,
            names: ontology.classes().iter().map(|c| c.name.clone()).collect(),
            kinds: ontology.classes().iter().map(|c| c.kind).collect(),
            irregular: book.irregular.clone(),
        };
        for (phrase, kind) in &book.english {
            lex.insert(phrase, *kind);
        }
        lex.add_objects(ontology);
        lex.add_chinese(book);
        lex.vocab = lex
            .words
            .iter()
            .filter(|w| w.len() >= 3 && w.chars().all(|c| c.is_ascii_alphabetic()))
            .cloned()
            .collect();
        lex.vocab.sort();
        lex
    }

    fn insert(&mut self, phrase: &str, kind: Kind) {
        let key = compiler::ontology::normalize(phrase);
        if self.phrases.contains_key(&key) {
            return;
        }
        let count = key.split(' ').count();
        let first = key.split(' ').next().unwrap_or("").to_string();
        let longest = self.starts.entry(first).or_insert(1);
        *longest = (*longest).max(count);
        self.words.extend(key.split(' ').map(str::to_string));
        self.phrases.insert(key, kind);
    }

    fn add_objects(&mut self, ontology: &Ontology) {
        let index: HashMap<&str, usize> = self.names.iter().enumerate().map(|(i, n)| (n.as_str(), i)).collect();
        let forms: Vec<(String, usize)> = ontology
            .forms()
            .filter_map(|(form, class, _)| index.get(class.name.as_str()).map(|i| (form.to_string(), *i)))
            .collect();
        for (form, id) in forms {
            if form.chars().any(is_cjk) {
                self.chinese.insert(form.clone(), Cjk::Form);
                self.max_cjk = self.max_cjk.max(form.chars().count());
            }
            self.insert(&form, Kind::Object(id));
        }
    }

    fn add_chinese(&mut self, book: &PhraseBook) {
        for (zh, en) in &book.chinese {
            self.chinese.entry(zh.clone()).or_insert_with(|| Cjk::Words(en.clone()));
            self.max_cjk = self.max_cjk.max(zh.chars().count());
        }
    }

    /// Returns the canonical name of a class.
    pub(crate) fn name(&self, class: usize) -> &str {
        self.names.get(class).map_or("", String::as_str)
    }

    /// Returns whether a class is a region.
    pub(crate) fn is_region(&self, class: usize) -> bool {
        self.kinds.get(class) == Some(&ObjectKind::Region)
    }

    /// Returns the meaning of a single word or phrase, if known.
    pub(crate) fn lookup(&self, key: &str) -> Option<Kind> {
        self.phrases.get(key).copied()
    }

    /// Returns whether a word occurs in any known phrase.
    pub(crate) fn knows(&self, word: &str) -> bool {
        self.words.contains(word)
    }

    /// Returns the Chinese entry for a run of characters, if known.
    pub(crate) fn chinese(&self, text: &str) -> Option<&Cjk> {
        self.chinese.get(text)
    }

    /// Returns the longest Chinese key length in characters.
    pub(crate) fn max_cjk(&self) -> usize {
        self.max_cjk
    }

    /// Returns the verb lemma of a word (`driven` -> `drive`), or the word itself.
    pub(crate) fn lemma(&self, word: &str) -> String {
        if let Some(lemma) = self.irregular.get(word) {
            return lemma.clone();
        }
        let object = matches!(self.phrases.get(word), Some(Kind::Object(_)));
        if (self.phrases.contains_key(word) && !object) || !word.is_ascii() {
            return word.to_string();
        }
        lemma_candidates(word)
            .into_iter()
            .find(|c| self.phrases.contains_key(c.as_str()))
            .unwrap_or_else(|| word.to_string())
    }

    /// Returns the known word closest to an unknown one, when the match is close and unique.
    pub(crate) fn correct(&self, word: &str) -> Option<String> {
        let len = word.chars().count();
        if len < 5 || !word.chars().all(|c| c.is_ascii_alphabetic()) {
            return None;
        }
        let limit = if len >= 8 { 2 } else { 1 };
        let first = word.chars().next()?;
        let mut best: Option<(usize, &str)> = None;
        let mut tie = false;
        for candidate in self
            .vocab
            .iter()
            .filter(|v| v.starts_with(first) && v.len().abs_diff(len) <= limit)
        {
            let d = if is_swap(word, candidate) {
                1
            } else {
                edit_distance(word, candidate)
            };
            match best {
                _ if d > limit => {}
                Some((b, _)) if d > b => {}
                Some((b, _)) if d == b => tie = true,
                _ => {
                    best = Some((d, candidate));
                    tie = false;
                }
            }
        }
        best.filter(|_| !tie).map(|(_, w)| w.to_string())
    }

    /// Matches tokens to units by longest match over surface words and lemmas.
    pub(crate) fn units(&self, tokens: &[Token]) -> Vec<Unit> {
        let mut units = Vec::new();
        let mut i = 0;
        while let Some(token) = tokens.get(i) {
            if let Some(sep) = token.punct {
                units.push(unit(Kind::Sep(sep), tokens, i, 1));
                i += 1;
                continue;
            }
            let (kind, n) = self.match_at(tokens, i);
            units.push(unit(kind, tokens, i, n));
            i += n;
        }
        units
    }

    fn match_at(&self, tokens: &[Token], i: usize) -> (Kind, usize) {
        let longest = |w: &str| self.starts.get(w).copied().unwrap_or(1);
        let first = tokens.get(i).map_or(1, |t| longest(&t.norm).max(longest(&t.lemma)));
        let limit = first.min(tokens.len().saturating_sub(i));
        for n in (1..=limit).rev() {
            let Some(window) = tokens.get(i..i + n) else { continue };
            if window.iter().any(|t| t.punct.is_some()) {
                continue;
            }
            let surface = join(window, |t| &t.norm);
            let lemmas = join(window, |t| &t.lemma);
            let surface_kind = self.lookup(&surface);
            let lemma_kind = if lemmas == surface { None } else { self.lookup(&lemmas) };
            match (surface_kind, lemma_kind) {
                (Some(Kind::Object(_)), Some(verb)) if n == 1 && self.verb_reading(tokens, i + 1) => return (verb, 1),
                (Some(kind), _) | (None, Some(kind)) => return (kind, n),
                (None, None) => {}
            }
        }
        (Kind::Unknown, 1)
    }

    /// Returns whether the token at `next` starts a noun phrase, so the word before it reads as a verb.
    fn verb_reading(&self, tokens: &[Token], next: usize) -> bool {
        tokens.get(next).is_some_and(|t| {
            t.punct.is_none() && matches!(self.lookup(&t.norm), Some(Kind::Det) | Some(Kind::Object(_)))
        })
    }
}

fn unit(kind: Kind, tokens: &[Token], i: usize, n: usize) -> Unit {
    let window = tokens.get(i..i + n).unwrap_or(&[]);
    Unit {
        kind,
        start: window.first().map_or(0, |t| t.start),
        end: window.last().map_or(0, |t| t.end),
        text: join(window, |t| &t.norm),
    }
}

fn join<'a>(tokens: &'a [Token], part: impl Fn(&'a Token) -> &'a String) -> String {
    let mut out = String::new();
    for (k, t) in tokens.iter().enumerate() {
        if k > 0 {
            out.push(' ');
        }
        out.push_str(part(t));
    }
    out
}

/// Returns possible lemmas of an inflected English verb, most likely first.
fn lemma_candidates(word: &str) -> Vec<String> {
    let mut out = Vec::new();
    let strip = |suffix: &str| word.strip_suffix(suffix).filter(|s| s.len() >= 2).map(str::to_string);
    if let Some(base) = strip("ies").or_else(|| strip("ied")) {
        out.push(format!("{base}y"));
    }
    for suffix in ["ing", "ed"] {
        if let Some(base) = strip(suffix) {
            out.push(base.clone());
            out.push(format!("{base}e"));
            if let Some(undoubled) = undouble(&base) {
                out.push(undoubled);
            }
        }
    }
    if let Some(base) = strip("d") {
        out.push(base);
    }
    if let Some(base) = strip("es") {
        out.push(base);
    }
    if let Some(base) = strip("s") {
        out.push(base);
    }
    out
}

fn undouble(base: &str) -> Option<String> {
    let mut chars = base.chars().rev();
    let (last, before) = (chars.next()?, chars.next()?);
    (last == before).then(|| base.chars().take(base.chars().count() - 1).collect())
}

/// Returns whether two words differ by one swap of adjacent letters.
fn is_swap(a: &str, b: &str) -> bool {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if a.len() != b.len() {
        return false;
    }
    let diffs: Vec<usize> = (0..a.len()).filter(|&k| a.get(k) != b.get(k)).collect();
    match diffs.as_slice() {
        [x, y] if *y == x + 1 => a.get(*x) == b.get(*y) && a.get(*y) == b.get(*x),
        _ => false,
    }
}

/// Returns whether a character is a CJK ideograph.
pub(crate) fn is_cjk(c: char) -> bool {
    matches!(c, '\u{4e00}'..='\u{9fff}' | '\u{3400}'..='\u{4dbf}' | '\u{f900}'..='\u{faff}')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lemmas_reach_known_verbs() {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        assert_eq!(lex.lemma("driven"), "drive");
        assert_eq!(lex.lemma("walking"), "walk");
        assert_eq!(lex.lemma("passed"), "pass");
        assert_eq!(lex.lemma("moved"), "move");
        assert_eq!(lex.lemma("hurries"), "hurry");
        assert_eq!(lex.lemma("left"), "left");
        assert_eq!(lex.lemma("crossing"), "cross");
    }

    #[test]
    fn corrects_only_long_close_unique_words() {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        assert_eq!(lex.correct("curtian").as_deref(), Some("curtain"));
        assert_eq!(lex.correct("pedestrains").as_deref(), Some("pedestrians"));
        assert_eq!(lex.correct("gras"), None);
        assert_eq!(lex.correct("gazebo"), None);
        assert_eq!(lex.correct("bright"), None);
    }

    #[test]
    fn swaps_are_adjacent_transpositions() {
        assert!(is_swap("rigth", "right"));
        assert!(!is_swap("right", "right"));
        assert!(is_swap("rihgt", "right"));
        assert!(!is_swap("rghit", "right"));
    }
}
