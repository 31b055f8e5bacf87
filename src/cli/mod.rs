//! Subcommands and what they share.

pub mod bench;
pub mod bench_charts;
pub mod bench_measure;
pub mod bench_report;
pub mod console;
pub mod debug_views;
pub mod describe;
pub mod dot;
pub mod export;
pub mod frame_files;
pub mod frame_setup;
pub mod graph_args;
pub mod limit_args;
pub mod memory_table;
pub mod numbers;
pub mod output;
pub mod pixel_check;
pub mod plan;
pub mod plan_json;
pub mod render;
pub mod stability;
pub mod view;
