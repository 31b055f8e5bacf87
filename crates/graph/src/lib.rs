//! epigraph's render-graph description and compiler: RON in, a validated [`plan::Plan`] out.
//! Pure data: nothing here touches a GPU.

pub mod desc;
pub mod expr;
pub mod error;
pub mod plan;
pub mod source;

pub use error::{Errors, GraphError};
