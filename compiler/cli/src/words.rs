//! Possible values of word-valued flags, read from the vocabulary's closed sets.
//!
//! `--mode`, `--error-format`, `--layer` and friends take a value of a set declared
//! once (a [`vocab::Word`]); clap lists the set's words with their documentation in
//! `--help` and suggests the closest on a typo, so no flag parses or spells its own
//! values. Case and `-` for `_` are forgiven.

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use std::marker::PhantomData;
use vocab::Word;

/// A clap value parser for the words of one closed set.
#[derive(Debug)]
pub struct WordParser<T>(PhantomData<T>);

impl<T> Clone for WordParser<T> {
    fn clone(&self) -> Self {
        Self(PhantomData)
    }
}

/// Returns the value parser of a closed set.
pub fn word<T: Word + Send + Sync>() -> WordParser<T> {
    WordParser(PhantomData)
}

impl<T: Word + Send + Sync + Clone> TypedValueParser for WordParser<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<T, clap::Error> {
        // Case and `-` for `_` are forgiven (`--layer DIR-MASK`).
        let lenient = value.to_str().map(|v| v.to_lowercase().replace('-', "_"));
        if let Some(found) = lenient.as_deref().and_then(T::from_word) {
            return Ok(found);
        }
        // clap's own parser reports unknown words with the possible values and a suggestion.
        let word = PossibleValuesParser::new(T::WORDS.iter().copied()).parse_ref(cmd, arg, value)?;
        T::from_word(&word).ok_or_else(|| clap::Error::new(clap::error::ErrorKind::InvalidValue).with_cmd(cmd))
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        // clap's convention: help lines without a final full stop.
        let values = T::ALL
            .iter()
            .map(|v| PossibleValue::new(v.word()).help(v.doc().trim_end_matches('.')));
        Some(Box::new(values))
    }
}
