//! Source text for epigraph's file loaders: where every RON value was written, bounded file
//! reading with an optional in-memory bundle, and errors that carry `file:line:column`.
//!
//! serde does not say where a value was written, so [`SourceMap::build`] walks the RON text a
//! second time and records the 1-based line and column of every value by its path
//! (`passes[2].uses[0]`); a check that runs after deserialisation reports an [`Error`] there.
//! [`read_text`] reads only regular files up to [`MAX_FILE_BYTES`], and falls back to the
//! files registered with [`set_bundle`] for relative paths that are not on disk;
//! [`write_atomically`] writes through a temporary file so a failure leaves no truncated one.

#![warn(missing_docs)]

mod cursor;
mod error;
mod location;
mod map;
mod parse;
mod path;
mod read;
mod walk;
mod write;

pub use error::{Error, Errors};
pub use location::Location;
pub use map::{DuplicateKey, SourceMap};
pub use parse::{load_ron, parse_ron, ron_options};
pub use path::{PathDisplay, PathSeg};
pub use read::{bundled_paths, file_exists, read_text, set_bundle, MAX_FILE_BYTES};
pub use write::write_atomically;
