//! A position in a text file.

use std::fmt;
use std::path::PathBuf;

/// Where something was written: file, 1-based line and column.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Location {
    /// File path as given to the loader.
    pub file: PathBuf,
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters.
    pub column: u32,
}

impl Location {
    /// The start of `file`, where errors about the file as a whole are reported.
    pub fn file_start(file: impl Into<PathBuf>) -> Self {
        Location {
            file: file.into(),
            line: 1,
            column: 1,
        }
    }
}

/// `file:line:column`, the form editors and terminals jump to.
impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn displays_as_file_line_column() {
        let at = Location {
            file: PathBuf::from("graphs/frame.ron"),
            line: 12,
            column: 7,
        };
        assert_eq!(at.to_string(), "graphs/frame.ron:12:7");
        assert_eq!(Location::file_start("a.ron").to_string(), "a.ron:1:1");
    }
}
