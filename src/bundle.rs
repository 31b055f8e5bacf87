//! The shipped graphs, scenes, profiles and shaders, embedded at build time (`build.rs`), so
//! that the binary renders its default scene from any directory. A file on disk at the same
//! relative path wins, so edits in a checkout take effect without a rebuild.

include!(concat!(env!("OUT_DIR"), "/bundle.rs"));
