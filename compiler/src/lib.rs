//! normc's library: name resolution against the ontology, type checks, lints,
//! explain and lowering to the layer program. The natural-language front end (`nl`)
//! and the `normc` command line (`normnav-cli`) are crates of their own.

pub mod check;
pub mod codes;
pub mod compile;
pub mod explain;
pub mod lints;
pub mod lower;
pub mod model;
pub mod ontology;
pub mod render;
