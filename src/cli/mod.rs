//! Subcommands and what they share.

pub mod describe;
pub mod dot;
pub mod frame_setup;
pub mod graph_args;
pub mod memory_table;
pub mod plan;
pub mod plan_json;
pub mod render;
