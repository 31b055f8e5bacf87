//! The shipped graphs, scenes, profiles and shaders, embedded at build time (`build.rs`):
//! the page's only files.

include!(concat!(env!("OUT_DIR"), "/bundle.rs"));
