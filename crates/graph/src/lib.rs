//! epigraph's render-graph description and compiler: RON in, a validated [`plan::Plan`] out.
//! Pure data: nothing here touches a GPU.
//!
//! [`schema`] mirrors one graph file as written (the RON schema). [`load`] reads a graph file,
//! includes its subgraphs and inlines them into one [`flat`] graph, a [`GraphDesc`] whose
//! names are full names and whose items carry their positions. [`compile`] turns it, under a
//! [`ParamSet`], into a [`plan::Plan`]: order, culling, lifetimes, usage flags, load/store,
//! aliasing and a memory report. Every error is a [`GraphError`] at `file:line:column`.

#![warn(missing_docs)]

pub mod accounting;
mod alias;
mod compile;
mod counts;
mod error;
mod expr;
mod fit;
pub mod flat;
pub mod formats;
mod limits;
mod limits_file;
mod load;
mod names;
mod order;
mod params;
pub mod plan;
mod ranges;
mod rects;
mod resolve;
pub mod schema;

/// Source positions, RON parsing and bounded file reading, shared with the scene loader.
pub use epigraph_source as source;

pub use compile::{
    compile, compile_with, load_and_compile, load_and_compile_with, ARENA_ALIGNMENT,
};
pub use error::{Errors, GraphError};
pub use flat::GraphDesc;
pub use limits::Limits;
pub use limits_file::LIMIT_SETS;
pub use load::{load, load_str};
pub use params::ParamSet;
pub use resolve::vertex_format_name;
