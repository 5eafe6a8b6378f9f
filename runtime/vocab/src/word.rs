//! The [`Word`] trait of the language's closed sets, and the macro that declares them.

/// A closed set of values, each written as one word.
///
/// Implemented by [`word_enum!`] from one declaration per value (its variant, its word
/// and its documentation), which also gives `Display`, `FromStr` and serde as that word.
pub trait Word: Copy + Eq + std::fmt::Debug + 'static {
    /// What the set is, for messages: `side`, `speed`, `mode`, ...
    const NOUN: &'static str;
    /// Every value, in canonical order.
    const ALL: &'static [Self];
    /// Every value's word, in the order of [`Word::ALL`].
    const WORDS: &'static [&'static str];

    /// Returns the value's word as files and flags spell it.
    fn word(self) -> &'static str;

    /// Returns one line describing the value.
    fn doc(self) -> &'static str;

    /// Returns the value a word names (exactly, case-sensitive), if any.
    fn from_word(word: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|v| v.word() == word)
    }
}

/// The error of parsing a word that names no value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownWord {
    /// What kind of word was expected.
    pub noun: &'static str,
    /// The word as given.
    pub found: String,
    /// The words that are allowed.
    pub expected: &'static [&'static str],
}

impl std::fmt::Display for UnknownWord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown {} `{}`: expected {}",
            self.noun,
            self.found,
            crate::suggest::one_of(self.expected)
        )?;
        if let Some(best) = crate::suggest::closest(&self.found, self.expected.iter().copied()) {
            write!(f, " (did you mean `{best}`?)")?;
        }
        Ok(())
    }
}

impl std::error::Error for UnknownWord {}

/// Declares a closed set of words: the enum, [`Word`], `Display`, `FromStr` and serde.
///
/// ```ignore
/// word_enum! {
///     /// Which way.
///     pub enum Side: "side" {
///         /// Keep to the left.
///         Left = "left",
///     }
/// }
/// ```
#[macro_export]
macro_rules! word_enum {
    (
        $(#[$meta:meta])*
        pub enum $name:ident : $noun:literal {
            $( $(#[doc = $doc:literal])* $variant:ident = $word:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $( $(#[doc = $doc])* $variant ),+
        }

        impl $name {
            /// Every value, in canonical order.
            pub const ALL: &'static [Self] = &[$(Self::$variant),+];
            /// Every value's word, in the order of `ALL`.
            pub const WORDS: &'static [&'static str] = &[$($word),+];

            /// Returns the value's word as files and flags spell it.
            pub fn word(self) -> &'static str {
                match self { $(Self::$variant => $word),+ }
            }

            /// Returns one line describing the value.
            pub fn doc(self) -> &'static str {
                match self { $(Self::$variant => concat!($($doc),*).trim_ascii()),+ }
            }

            /// Returns the value a word names (exactly), if any.
            pub fn from_word(word: &str) -> Option<Self> {
                Self::ALL.iter().copied().find(|v| v.word() == word)
            }
        }

        impl $crate::Word for $name {
            const NOUN: &'static str = $noun;
            const ALL: &'static [Self] = $name::ALL;
            const WORDS: &'static [&'static str] = $name::WORDS;

            fn word(self) -> &'static str {
                $name::word(self)
            }

            fn doc(self) -> &'static str {
                $name::doc(self)
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str($crate::Word::word(*self))
            }
        }

        impl ::std::str::FromStr for $name {
            type Err = $crate::word::UnknownWord;

            fn from_str(s: &str) -> Result<Self, Self::Err> {
                <Self as $crate::Word>::from_word(s).ok_or_else(|| $crate::word::UnknownWord {
                    noun: $noun,
                    found: s.to_string(),
                    expected: <Self as $crate::Word>::WORDS,
                })
            }
        }

        impl ::serde::Serialize for $name {
            fn serialize<S: ::serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                serializer.serialize_str($crate::Word::word(*self))
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $name {
            fn deserialize<D: ::serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                struct Visitor;
                impl ::serde::de::Visitor<'_> for Visitor {
                    type Value = $name;
                    fn expecting(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                        write!(f, "a {}: {}", $noun, $crate::suggest::one_of(<$name as $crate::Word>::WORDS))
                    }
                    fn visit_str<E: ::serde::de::Error>(self, v: &str) -> Result<$name, E> {
                        <$name as $crate::Word>::from_word(v)
                            .ok_or_else(|| E::unknown_variant(v, <$name as $crate::Word>::WORDS))
                    }
                }
                deserializer.deserialize_str(Visitor)
            }
        }
    };
}
