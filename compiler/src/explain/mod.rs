//! `normc explain`: code pages for diagnostic codes, and what a rule file does to the layers.
//!
//! [`explain_code`] and [`list_codes`] print the pages of `compiler/docs/codes`;
//! [`explain_program`] tells, per object, which lines set which field, what each layer
//! writes with its numbers (the gradient across the box from the runtime's own curve),
//! what overrides what, and the parameters in force. The natural-language crate adds the
//! sentence -> rule step for instruction files (`nl::explain`).

mod code;
pub mod profile;
mod program;

pub use code::{explain_code, list_codes, suggest_code};
pub use program::{explain_parts, explain_program};
