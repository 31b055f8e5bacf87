//! Errors of graph, parameter and profile files: the positioned errors of `epigraph-source`
//! under the names graph users know.

pub use epigraph_source::{Error as GraphError, Errors};
