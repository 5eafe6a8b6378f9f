//! The vocabulary of the normnav rule language, in one place.
//!
//! Every closed set of values the language has ([`Side`], [`Speed`], [`Scope`],
//! [`Mode`], [`Kind`], [`Field`], [`Traversable`], [`Unit`]) is declared once here with
//! its spellings and a line of documentation, and every other crate reads it from here:
//! the grammar's help text, the checker, lowering, the runtime's program schema, the
//! command line's possible values, `explain`, the LLM's JSON schema and GBNF grammar, and
//! the natural-language front end. The same holds for the parameters ([`params`]): one
//! table gives each its name, unit, default, range, and whether a frame or a run may
//! override it. [`fold`] is the one rule for matching names and detector labels, and
//! [`suggest::closest`] the one fuzzy matcher behind every "did you mean".
//!
//! The crate depends on nothing of the project, so the grammar, the compiler and the
//! runtime can all read it.

mod fold;
pub mod params;
pub mod people;
pub mod suggest;
pub mod text;
mod units;
mod values;
pub mod word;

pub use fold::{fold, fold_chars, is_folded};
pub use params::{ParamOverrides, ParamSpec, ParamValue, Params, Quantity, PARAMS};
pub use units::{Dimension, Unit};
pub use values::{Field, FieldValue, Kind, Mode, Scope, Side, Speed, SpeedClass, Traversable, SPEED_CLASSES};
pub use word::Word;
