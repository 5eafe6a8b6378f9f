//! The parser's vocabulary: the ontology's object forms plus the lexicon's phrases,
//! indexed for longest-match lookup, with verb lemmas and a conservative spelling
//! corrector.

use super::phrases::PhraseBook;
use super::tokens::Token;
use compiler::ontology::Ontology;
use std::collections::{HashMap, HashSet};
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

/// The spellings of `your` (`keep the bins on ur left`): what follows it is where a thing
/// is as the robot sees it (the ego frame).
pub(crate) const YOUR: &[&str] = &["your", "ur", "yer"];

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
    /// `it`, `them`, `those`: an object named elsewhere (a determiner before a noun).
    Pronoun,
    /// A preposition of place that introduces an object (`near`, `past`, `beside`).
    Prep,
    /// A noun with no object of its own (`area`, `zone`); the head of an unknown noun phrase.
    Generic,
    /// `is`, `are`, `should`: what follows a subject.
    Copula,
    /// What an object is (`soft obstacle`, `region`), for a new object's class declaration.
    Class(vocab::Kind),
    /// `for now`, `this time`: the rule holds for the current situation (online).
    ScopeCue,
    /// A time or weather (`at night`, `in the rain`): a condition no rule can express.
    Situation,
    /// A word the parser does not know.
    Unknown,
}

impl Kind {
    /// Returns whether a word of this meaning has inflected forms the lemmas reach
    /// (`slowing`, `avoided`, `crossing`): verbs and the words of values, never function
    /// words (`thing` is not a form of `the`).
    pub(crate) fn inflects(self) -> bool {
        !matches!(
            self,
            Kind::Det
                | Kind::Neg
                | Kind::Sep(_)
                | Kind::Side(_)
                | Kind::Part
                | Kind::Pronoun
                | Kind::Prep
                | Kind::Copula
                | Kind::Generic
                | Kind::Class(_)
                | Kind::Subordinator
                | Kind::Quantifier
                | Kind::ScopeCue
                | Kind::Situation
                | Kind::Locative
        )
    }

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

impl Unit {
    /// Returns whether the unit is a verb in `-ing`, one the lexicon reads as a verb or does
    /// not know (`queueing`, `lining`): what a noun before it is doing.
    pub(crate) fn is_ing_verb(&self) -> bool {
        self.text.ends_with("ing") && matches!(self.kind, Kind::Unknown | Kind::Unsupported | Kind::Goal | Kind::Motion)
    }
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
    plurals: HashMap<String, String>,
    takes_object: HashSet<String>,
    real_words: HashSet<String>,
    homophones: HashMap<String, String>,
    dialect: HashMap<String, String>,
    adjectives: HashSet<String>,
    /// Pairs of words that follow each other in some phrase (`manhole cover`).
    bigrams: HashSet<(String, String)>,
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
            plurals: book.plurals.clone(),
            takes_object: book.takes_object.iter().cloned().collect(),
            real_words: book.real_words.iter().map(|w| w.to_lowercase()).collect(),
            homophones: book.homophones.clone(),
            dialect: book.dialect.clone(),
            adjectives: book.adjectives.iter().map(|w| w.to_lowercase()).collect(),
            bigrams: HashSet::new(),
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
        let parts: Vec<&str> = key.split(' ').collect();
        for pair in parts.windows(2) {
            if let [a, b] = pair {
                self.bigrams.insert(((*a).to_string(), (*b).to_string()));
            }
        }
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

    /// Returns the kind of an ontology class.
    pub(crate) fn kind(&self, class: usize) -> Option<ObjectKind> {
        self.kinds.get(class).copied()
    }

    /// Returns whether a class is a region.
    pub(crate) fn is_region(&self, class: usize) -> bool {
        self.kinds.get(class) == Some(&ObjectKind::Region)
    }

    /// Returns the meaning of a single word or phrase, if known.
    pub(crate) fn lookup(&self, key: &str) -> Option<Kind> {
        self.phrases.get(key).copied()
    }

    /// Returns the meaning of a word as written, or else of its lemma (`drove` is `drive`).
    pub(crate) fn kind_of(&self, word: &str) -> Option<Kind> {
        self.lookup(word).or_else(|| self.lookup(&self.lemma(word)))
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
        // A verb known only as the first word of a phrase (`set` of `set a wheel on`) is a
        // lemma too, so `setting a wheel on` reads as the phrase.
        let opens_phrase = |c: &str| self.lookup(c).is_none() && self.starts.get(c).is_some_and(|&n| n > 1);
        let fits = |c: &String, glue: bool| match self.phrases.get(c.as_str()) {
            // A noun's only form is its plural (`cares` is not a form of `car`).
            Some(Kind::Object(_)) => !glue && self.singular(word) == *c,
            Some(Kind::Glue) => glue,
            Some(k) => !glue && k.inflects(),
            None => !glue && opens_phrase(c),
        };
        // A word of meaning before glue: `used` is `use`, not `us`.
        let candidates = lemma_candidates(word);
        candidates
            .iter()
            .find(|c| fits(c, false))
            .or_else(|| candidates.iter().find(|c| fits(c, true)))
            .cloned()
            .unwrap_or_else(|| word.to_string())
    }

    /// Returns the number of ontology classes (object ids at or past it are unknown names).
    pub(crate) fn class_count(&self) -> usize {
        self.names.len()
    }

    /// Returns whether a motion verb (by lemma) takes an object without a determiner (`pass cars`).
    pub(crate) fn takes_object(&self, lemma: &str) -> bool {
        self.takes_object.contains(lemma)
    }

    /// Returns the standard words a dialect word stands for (`pon`: `on`; empty for a
    /// particle), if it is one.
    pub(crate) fn dialect(&self, word: &str) -> Option<&str> {
        self.dialect.get(word).map(String::as_str)
    }

    /// Returns the word a homophone is typed for (`threw` for `through`), if it is one.
    pub(crate) fn homophone(&self, word: &str) -> Option<&str> {
        self.homophones.get(word).map(String::as_str)
    }

    /// Returns whether two words follow each other in some phrase.
    pub(crate) fn in_phrase(&self, a: &str, b: &str) -> bool {
        self.bigrams.contains(&(a.to_string(), b.to_string()))
    }

    /// Returns the singular of an English noun: irregular plurals from the lexicon, then the
    /// regular rules (`-ies` -> `-y`; `-uses` after a consonant -> `-us`; `-ches` / `-shes` /
    /// `-sses` / `-xes` / `-zzes` drop `-es`; `-kis`, `-wis`, `-pis`, `-zis`, `-chis` drop
    /// `-s`; other `-s` dropped except after `s`, `u` and `i`).
    pub(crate) fn singular(&self, word: &str) -> String {
        if let Some(one) = self.plurals.get(word) {
            return one.clone();
        }
        if !word.is_ascii() || word.len() <= 3 {
            return word.to_string();
        }
        if let Some(stem) = word.strip_suffix("ies").filter(|s| s.len() >= 2) {
            return format!("{stem}y");
        }
        // `buses`, `walruses`, `campuses`; `houses` and `causes` keep their `-use`.
        if let Some(stem) = word.strip_suffix("uses") {
            if stem.ends_with(|c: char| !"aeiou".contains(c)) {
                return format!("{stem}us");
            }
        }
        for suffix in ["ches", "shes", "sses", "xes", "zzes"] {
            if word.ends_with(suffix) {
                return word.get(..word.len() - 2).unwrap_or(word).to_string();
            }
        }
        // `skis`, `kiwis`, `tipis`, `mariachis`: no singular noun ends so (`tennis`, `axis`,
        // `trellis` and `mantis` do).
        if ["kis", "wis", "pis", "zis", "chis"].iter().any(|e| word.ends_with(e)) {
            return word.get(..word.len() - 1).unwrap_or(word).to_string();
        }
        if word.ends_with('s') && !["ss", "us", "is"].iter().any(|e| word.ends_with(e)) {
            return word.get(..word.len() - 1).unwrap_or(word).to_string();
        }
        word.to_string()
    }

    /// Returns whether a word is a descriptive adjective (`wet`, `plastic`): part of a new
    /// object's name, ignored before a known one.
    pub(crate) fn is_adjective(&self, word: &str) -> bool {
        self.adjectives.contains(word)
    }

    /// Returns whether spelling correction must leave a word alone (a real English word, or
    /// the plural of one: `boats`).
    pub(crate) fn is_real_word(&self, word: &str) -> bool {
        self.real_words.contains(word) || self.real_words.contains(&self.singular(word))
    }

    /// Returns the known words closest to an unknown one (all at the same, smallest
    /// distance), within the distance its length allows: two edits from 8 letters, one
    /// from 5, and for 3 or 4 letters one swap, one missing or one extra letter. A single
    /// replaced letter counts only from 5 letters and only when the two letters are
    /// neighbours on the keyboard (`rigjt`), so `lines` never becomes `lanes`. Candidates
    /// start with the same letter.
    pub(crate) fn candidates(&self, word: &str) -> Vec<String> {
        let len = word.chars().count();
        if len < 3 || !word.chars().all(|c| c.is_ascii_alphabetic()) || self.is_real_word(word) {
            return Vec::new();
        }
        let limit = match len {
            8.. => 2,
            _ => 1,
        };
        let Some(first) = word.chars().next() else {
            return Vec::new();
        };
        let mut best: Option<usize> = None;
        let mut out: Vec<String> = Vec::new();
        for candidate in self
            .vocab
            .iter()
            .filter(|v| v.starts_with(first) && v.len().abs_diff(len) <= limit)
        {
            let d = vocab::suggest::distance(word, candidate);
            if d == 0 || d > limit {
                continue;
            }
            match best {
                Some(b) if d > b => {}
                Some(b) if d == b => out.push(candidate.clone()),
                _ => {
                    best = Some(d);
                    out = vec![candidate.clone()];
                }
            }
        }
        out
    }

    /// Returns whether `c`, one of the closest known words to `word`, is an edit a typist
    /// makes: a swap, a missing or an extra letter, or a replaced one on a neighbouring key
    /// in a long enough word; never a negation, nor a shorter reading of another noun.
    pub(crate) fn likely_typo(&self, word: &str, c: &str) -> bool {
        let len = word.chars().count();
        let n = c.chars().count();
        let d = vocab::suggest::distance(word, c);
        let replaced = n == len && d == 1;
        let slip = !replaced || len >= 8 || (len > 4 && (is_slip(word, c) || sounds_alike(word, c)));
        // Two replaced letters are another word (`sleeping`, not `speeding`) unless
        // both are slips of the finger.
        // Two letters swapped across a third (`bycicles`) are one slip of the mind.
        let two_replaced = n == len && d == 2 && !is_swap(word, c) && !swapped_at(word, c, 2);
        let slip = slip && (!two_replaced || all_slips(word, c));
        // A short word one letter longer than an object's name is more likely another
        // noun (`bend`, `brush`) than a typo of `bed` or `bush`.
        // Two extra letters make another word (`streamers`, not `streams`).
        let two_extra = n + 2 == len;
        let slip = slip && !two_extra;
        let object = matches!(self.lookup(c), Some(Kind::Object(_)));
        // (A doubled letter, `kidss`, `lawwn`, is read before candidates: `tokens::doubled`.)
        let longer_noun = object && n < len && len <= 6;
        // A three-letter word with a vowel one letter short of an object's name is more
        // likely a word of its own (`ski`, `mic`) than `skid` or `mice` mistyped.
        let shorter_word = object && n > len && len == 3 && has_vowel(word);
        // A word one letter longer than a word of no meaning is more likely a noun
        // (`cows`, not `cos`): read as glue, it would vanish from the rule.
        let longer_glue = n < len && matches!(self.lookup(c), Some(Kind::Glue));
        slip && !longer_noun
            && !shorter_word
            && !longer_glue
            && !matches!(self.lookup(c), Some(Kind::Neg | Kind::Forbid))
    }

    /// Of the closest known words, returns the one a typo most likely meant: a single swap
    /// of two letters wins; otherwise the one candidate, if its edit is a likely typo. A
    /// second word as close makes the reading ambiguous (`neer` is one edit from `near` and
    /// from `never`), and a negation is reached only by a swap, so no correction flips a
    /// sentence's meaning.
    pub(crate) fn likeliest(&self, word: &str, close: Vec<String>) -> Vec<String> {
        let swaps: Vec<&String> = close.iter().filter(|c| is_swap(word, c)).collect();
        if let [one] = swaps.as_slice() {
            return vec![(*one).clone()];
        }
        let likely = |c: &String| self.likely_typo(word, c);
        // Several as close that all mean the same (`slowy`: `slow`, `slowly`) are one reading.
        let one_meaning = close
            .first()
            .and_then(|c| self.kind_of(c))
            .is_some_and(|k| close.iter().all(|c| self.kind_of(c) == Some(k)));
        let likely_ones: Vec<&String> = close.iter().filter(|c| likely(c)).collect();
        match (close.as_slice(), likely_ones.as_slice()) {
            ([one], _) if likely(one) => close,
            ([_, _, ..], _) if one_meaning && close.iter().all(likely) => close,
            // A word with no vowel is no English word but one typed without them (`frm`):
            // an edit no typist makes (`fam`, a replaced letter in a short word) leaves the
            // one likely candidate (`from`) unrivalled. A word with vowels may be a real
            // word the lexicon does not know (`skis` is not `skids`).
            ([_, _, ..], [one]) if !has_vowel(word) => vec![(*one).clone()],
            _ => Vec::new(),
        }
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
            let (kind, mut n) = self.match_at(tokens, i);
            // `speed through the site`, `blast through`: a speed phrase that ends in a word of
            // traversal says both, so that word is read on its own too.
            // A negated one keeps its words together (`don't speed through the beds` asks
            // for a speed, not a way through).
            let last = n.checked_sub(1).and_then(|k| tokens.get(i + k));
            let negated = units.last().is_some_and(|u: &Unit| u.kind == Kind::Neg);
            if matches!(kind, Kind::Speed(_))
                && !negated
                && n >= 2
                && last.is_some_and(|t| matches!(self.lookup(&t.norm), Some(Kind::Trav(_))))
            {
                n -= 1;
            }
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
                (Some(Kind::Object(_)), Some(verb)) if n == 1 && self.verb_reading(tokens, i) => return (verb, 1),
                (Some(kind), _) | (None, Some(kind)) => return (kind, n),
                (None, None) => {}
            }
        }
        (Kind::Unknown, 1)
    }

    /// Returns whether the object word at `i` reads as a verb: a noun phrase starts after
    /// it, and no determiner stands before it (`give the steps a wide berth` names stairs).
    fn verb_reading(&self, tokens: &[Token], i: usize) -> bool {
        let is_det = |t: &Token| t.punct.is_none() && matches!(self.lookup(&t.norm), Some(Kind::Det));
        let after_det = i.checked_sub(1).and_then(|p| tokens.get(p)).is_some_and(is_det);
        !after_det
            && tokens.get(i + 1).is_some_and(|t| {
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

/// QWERTY rows, for telling a slip of the finger from another word.
const KEY_ROWS: [&str; 3] = ["qwertyuiop", "asdfghjkl", "zxcvbnm"];

/// Returns the row and column of a letter on the keyboard.
fn key(c: char) -> Option<(usize, usize)> {
    KEY_ROWS
        .iter()
        .enumerate()
        .find_map(|(r, row)| row.find(c).map(|k| (r, k)))
}

/// Returns whether two letters are neighbouring keys: beside each other in a row, or in
/// rows next to each other, where each row sits half a key to the right of the one above
/// (`k` touches `i` and `o`; `l` touches `o` and `p` but not `i`).
fn neighbouring_keys(x: char, y: char) -> bool {
    let (Some((r1, c1)), Some((r2, c2))) = (key(x), key(y)) else {
        return false;
    };
    if r1 == r2 {
        return c1.abs_diff(c2) == 1;
    }
    let (upper, lower) = if r1 < r2 { (c1, c2) } else { (c2, c1) };
    r1.abs_diff(r2) == 1 && (upper == lower || upper == lower + 1)
}

/// Returns whether two words of one length differ in one letter, and those letters are
/// neighbours on the keyboard ([`neighbouring_keys`]).
fn is_slip(a: &str, b: &str) -> bool {
    matches!(differing(a, b).as_slice(), [(x, y)] if neighbouring_keys(*x, *y))
}

/// The pairs of letters, position by position, in which two words differ.
fn differing(a: &str, b: &str) -> Vec<(char, char)> {
    a.chars().zip(b.chars()).filter(|(x, y)| x != y).collect()
}

/// Returns whether two words of one length differ in one letter that sounds the same in
/// the other spelling (`plastik` for `plastic`, `realise` for `realize`): `c` and `k`, `s`
/// and `z`.
fn sounds_alike(a: &str, b: &str) -> bool {
    matches!(
        differing(a, b).as_slice(),
        [('c', 'k') | ('k', 'c') | ('s', 'z') | ('z', 's')]
    )
}

/// Returns whether every letter two words of one length differ in is a neighbouring key.
fn all_slips(a: &str, b: &str) -> bool {
    differing(a, b).into_iter().all(|(x, y)| neighbouring_keys(x, y))
}

/// Returns whether a word has a vowel (`y` counting as one): a word without is typed
/// without them (`frm`), not an English word.
fn has_vowel(word: &str) -> bool {
    word.contains(['a', 'e', 'i', 'o', 'u', 'y'])
}

/// Returns whether two words differ by one swap of adjacent letters.
fn is_swap(a: &str, b: &str) -> bool {
    swapped_at(a, b, 1)
}

/// Returns whether two words differ by one swap of two letters `gap` apart (`bycicle`
/// for `bicycle` is a swap across one letter).
fn swapped_at(a: &str, b: &str, gap: usize) -> bool {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if a.len() != b.len() {
        return false;
    }
    let diffs: Vec<usize> = (0..a.len()).filter(|&k| a.get(k) != b.get(k)).collect();
    match diffs.as_slice() {
        [x, y] if *y == x + gap => a.get(*x) == b.get(*y) && a.get(*y) == b.get(*x),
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

    fn best(lex: &Lexicon, word: &str) -> Vec<String> {
        lex.likeliest(word, lex.candidates(word))
    }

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
        assert_eq!(lex.lemma("thing"), "thing", "not a form of `the`");
    }

    #[test]
    fn candidates_are_close_and_short_words_are_never_replaced_letters() {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        assert_eq!(best(&lex, "curtian"), ["curtain"]);
        assert_eq!(best(&lex, "pedestrains"), ["pedestrians"]);
        assert_eq!(best(&lex, "teh"), ["the"]);
        assert_eq!(best(&lex, "lfet"), ["left"]);
        assert_eq!(best(&lex, "slwo"), ["slow"]);
        assert!(best(&lex, "gazebo").is_empty());
        assert!(best(&lex, "bright").is_empty());
        assert!(
            best(&lex, "bat").is_empty(),
            "a replaced letter in a short word is no typo"
        );
        assert_eq!(best(&lex, "rigjt"), ["right"], "a neighbouring key");
        assert!(best(&lex, "lines").is_empty(), "`i` and `a` are not neighbours");
        assert_eq!(best(&lex, "rigt"), ["right"]);
        assert!(
            best(&lex, "neer").is_empty(),
            "`near` and `never` are both one edit away"
        );
        assert!(best(&lex, "nevr").is_empty(), "a negation only by a swap");
        assert_eq!(best(&lex, "nveer"), ["never"]);
        assert!(best(&lex, "bend").is_empty(), "a noun of its own, not `bed`");
        assert!(best(&lex, "sleeping").is_empty(), "two replaced letters: another word");
    }

    #[test]
    fn singulars_follow_the_regular_rules_and_the_lexicon() {
        let lex = Lexicon::new(&Ontology::embedded(), &PhraseBook::embedded());
        assert_eq!(lex.singular("cobblestones"), "cobblestone");
        assert_eq!(lex.singular("batteries"), "battery");
        assert_eq!(lex.singular("boxes"), "box");
        assert_eq!(lex.singular("glass"), "glass");
        assert_eq!(lex.singular("cactus"), "cactus");
        assert_eq!(lex.singular("walruses"), "walrus");
        assert_eq!(lex.singular("kiwis"), "kiwi");
        assert_eq!(lex.singular("tennis"), "tennis");
        assert_eq!(lex.singular("minibuses"), "minibus");
        assert_eq!(lex.singular("warehouses"), "warehouse");
        assert_eq!(lex.singular("fuses"), "fuse", "an exception in the lexicon");
        assert_eq!(lex.singular("menus"), "menu", "an exception in the lexicon");
        assert_eq!(lex.singular("knives"), "knife");
        assert_eq!(lex.singular("men"), "man");
    }

    #[test]
    fn swaps_are_adjacent_transpositions() {
        assert!(is_swap("rigth", "right"));
        assert!(!is_swap("right", "right"));
        assert!(is_swap("rihgt", "right"));
        assert!(!is_swap("rghit", "right"));
    }
}
