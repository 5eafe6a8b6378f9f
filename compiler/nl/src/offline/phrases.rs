//! The offline parser's phrase book: `rules/lexicon.yaml` (embedded) or another file of
//! the same shape (`normc --lexicon FILE`), deserialised into typed entries.
//!
//! Every phrase has one meaning; a phrase listed under two meanings is an error, so the
//! file's order never decides what a phrase means.

use super::lexicon::{Kind, SepWord};
use serde::Deserialize;
use std::collections::{BTreeMap, HashMap};
use vocab::{Side, Speed, Traversable};

/// The lexicon shipped with normc.
pub const EMBEDDED_LEXICON: &str = include_str!("../../../../rules/lexicon.yaml");

/// The phrases of a lexicon file, by meaning.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct PhraseLists {
    side: BTreeMap<Side, Vec<String>>,
    speed: BTreeMap<Speed, Vec<String>>,
    traversable: BTreeMap<Traversable, Vec<String>>,
    avoid: Vec<String>,
    #[serde(rename = "use")]
    use_: Vec<String>,
    follow: Vec<String>,
    locative: Vec<String>,
    approach: Vec<String>,
    motion: Vec<String>,
    stay: Vec<String>,
    keep: Vec<String>,
    holder: Vec<String>,
    negation: Vec<String>,
    forbid: Vec<String>,
    determiner: Vec<String>,
    part: Vec<String>,
    subordinator: Vec<String>,
    unsupported: Vec<String>,
    goal: Vec<String>,
    tool_verb: Vec<String>,
    tool_noun: Vec<String>,
    tool_phrase: Vec<String>,
    quantifier: Vec<String>,
    separator: BTreeMap<SepWord, Vec<String>>,
    glue: Vec<String>,
    #[serde(default)]
    pronoun: Vec<String>,
    #[serde(default)]
    preposition: Vec<String>,
    #[serde(default)]
    generic: Vec<String>,
    #[serde(default)]
    copula: Vec<String>,
    #[serde(default)]
    scope: Vec<String>,
    #[serde(default)]
    situation: Vec<String>,
    #[serde(default)]
    adjective: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct LexiconFile {
    version: u32,
    phrases: PhraseLists,
    chinese: BTreeMap<String, String>,
    irregular: BTreeMap<String, String>,
    #[serde(default)]
    kinds: BTreeMap<String, Vec<String>>,
    #[serde(default)]
    plurals: BTreeMap<String, String>,
    #[serde(default)]
    takes_object: Vec<String>,
    #[serde(default)]
    real_words: Vec<String>,
    #[serde(default)]
    homophones: BTreeMap<String, String>,
    #[serde(default)]
    dialect: BTreeMap<String, String>,
}

/// A loaded phrase book: every English phrase with its meaning, the Chinese phrasings
/// with the English words they stand for, irregular verb forms with their lemmas,
/// irregular plurals with their singulars, the motion verbs that take an object, real
/// English words that spelling correction must leave alone, homophones, and the
/// descriptive adjectives.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PhraseBook {
    pub(crate) english: Vec<(String, Kind)>,
    pub(crate) chinese: Vec<(String, String)>,
    pub(crate) irregular: HashMap<String, String>,
    pub(crate) plurals: HashMap<String, String>,
    pub(crate) takes_object: Vec<String>,
    pub(crate) real_words: Vec<String>,
    /// Words typed or dictated for another that sounds the same (`write` for `right`).
    pub(crate) homophones: HashMap<String, String>,
    /// Dialect and eye-dialect words and the standard words they stand for (`pon`: `on`;
    /// an empty string is a particle).
    pub(crate) dialect: HashMap<String, String>,
    /// Descriptive adjectives: part of a new object's name, ignored before a known one.
    pub(crate) adjectives: Vec<String>,
}

impl PhraseBook {
    /// Returns the embedded lexicon (checked by a test, so it always loads).
    pub fn embedded() -> Self {
        Self::from_yaml(EMBEDDED_LEXICON).unwrap_or_default()
    }

    /// Parses a lexicon file, refusing an unknown version and a phrase with two meanings.
    pub fn from_yaml(text: &str) -> Result<Self, String> {
        runtime::input::check_nesting(text, runtime::input::MAX_NESTING)
            .map_err(|e| format!("invalid lexicon: {e}"))?;
        let file: LexiconFile = serde_yaml::from_str(text).map_err(|e| format!("invalid lexicon: {e}"))?;
        if file.version != 1 {
            return Err(format!(
                "lexicon version {} is not supported (expected 1)",
                file.version
            ));
        }
        let adjectives = file.phrases.adjective.clone();
        let mut english = english(file.phrases)?;
        english.extend(kind_phrases(file.kinds)?);
        refuse_duplicates(&english)?;
        Ok(Self {
            english,
            chinese: file.chinese.into_iter().collect(),
            irregular: file.irregular.into_iter().collect(),
            plurals: file.plurals.into_iter().collect(),
            takes_object: file.takes_object,
            real_words: file.real_words,
            homophones: file.homophones.into_iter().collect(),
            dialect: file.dialect.into_iter().collect(),
            adjectives,
        })
    }

    /// Returns the number of English phrases.
    pub fn len(&self) -> usize {
        self.english.len()
    }

    /// Returns whether the book has no English phrase.
    pub fn is_empty(&self) -> bool {
        self.english.is_empty()
    }
}

/// Flattens the lists into `(phrase, meaning)`, refusing a phrase listed twice.
fn english(p: PhraseLists) -> Result<Vec<(String, Kind)>, String> {
    let mut out: Vec<(String, Kind)> = Vec::new();
    let mut add = |phrases: Vec<String>, kind: Kind| out.extend(phrases.into_iter().map(|s| (s, kind)));
    p.side.into_iter().for_each(|(v, ps)| add(ps, Kind::Side(v)));
    p.speed.into_iter().for_each(|(v, ps)| add(ps, Kind::Speed(v)));
    p.traversable
        .into_iter()
        .for_each(|(v, ps)| add(ps, Kind::Trav(v.as_bool())));
    let lists = [
        (p.avoid, Kind::Avoid),
        (p.use_, Kind::Use),
        (p.follow, Kind::Follow),
        (p.locative, Kind::Locative),
        (p.approach, Kind::Approach),
        (p.motion, Kind::Motion),
        (p.stay, Kind::Stay),
        (p.keep, Kind::Keep),
        (p.holder, Kind::Holder),
        (p.negation, Kind::Neg),
        (p.forbid, Kind::Forbid),
        (p.determiner, Kind::Det),
        (p.adjective, Kind::Det),
        (p.part, Kind::Part),
        (p.subordinator, Kind::Subordinator),
        (p.unsupported, Kind::Unsupported),
        (p.goal, Kind::Goal),
        (p.tool_verb, Kind::ToolVerb),
        (p.tool_noun, Kind::ToolNoun),
        (p.tool_phrase, Kind::ToolPhrase),
        (p.quantifier, Kind::Quantifier),
        (p.glue, Kind::Glue),
        (p.pronoun, Kind::Pronoun),
        (p.preposition, Kind::Prep),
        (p.generic, Kind::Generic),
        (p.copula, Kind::Copula),
        (p.scope, Kind::ScopeCue),
        (p.situation, Kind::Situation),
    ];
    lists.into_iter().for_each(|(ps, kind)| add(ps, kind));
    p.separator.into_iter().for_each(|(v, ps)| add(ps, Kind::Sep(v)));
    Ok(out)
}

/// Reads the `kinds` section: what an object is (`soft obstacle`), for class declarations.
fn kind_phrases(kinds: BTreeMap<String, Vec<String>>) -> Result<Vec<(String, Kind)>, String> {
    let mut out = Vec::new();
    for (name, phrases) in kinds {
        let kind = vocab::Kind::from_phrase(&name).ok_or_else(|| {
            format!(
                "invalid lexicon: `{name}` under `kinds` is not a kind (region, soft obstacle, solid obstacle, agent)"
            )
        })?;
        out.extend(phrases.into_iter().map(|p| (p, Kind::Class(kind))));
    }
    Ok(out)
}

/// Refuses a phrase listed under two meanings.
fn refuse_duplicates(out: &[(String, Kind)]) -> Result<(), String> {
    let mut seen: HashMap<String, Kind> = HashMap::with_capacity(out.len());
    for (phrase, kind) in out {
        let key = vocab::fold(phrase);
        if let Some(first) = seen.insert(key, *kind) {
            return Err(format!(
                "`{phrase}` is listed twice ({first:?} and {kind:?}); a phrase has one meaning"
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_lexicon_loads() {
        let book = PhraseBook::from_yaml(EMBEDDED_LEXICON).expect("embedded lexicon");
        assert!(book.len() > 600, "{} phrases", book.len());
        assert!(book.chinese.iter().any(|(zh, en)| zh == "靠右" && en == "keep right"));
        assert_eq!(book.irregular.get("drove").map(String::as_str), Some("drive"));
    }

    #[test]
    fn a_phrase_with_two_meanings_is_refused() {
        let text = EMBEDDED_LEXICON.replacen("avoid: [avoid,", "avoid: [avoid, slowly,", 1);
        let err = PhraseBook::from_yaml(&text).unwrap_err();
        assert!(err.contains("`slowly` is listed twice"), "{err}");
        assert!(PhraseBook::from_yaml("version: 2\n").is_err());
        assert!(PhraseBook::from_yaml(&EMBEDDED_LEXICON.replace("follow:", "folow:")).is_err());
    }
}
