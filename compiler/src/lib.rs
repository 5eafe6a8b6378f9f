//! normc's library: name resolution against the ontology, type checks, lints,
//! explain, lowering to the layer program and the natural-language front end.

pub mod check;
pub mod cli;
pub mod codes;
pub mod compile;
pub mod explain;
pub mod lints;
pub mod lower;
pub mod model;
pub mod nl;
pub mod ontology;
pub mod render;
