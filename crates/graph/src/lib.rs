//! epigraph's render-graph description and compiler: RON in, a validated [`plan::Plan`] out.
//! Pure data: nothing here touches a GPU.

pub mod desc;
pub mod plan;
